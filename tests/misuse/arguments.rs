//! Bad arguments, one row each: null pointers, implausible lengths, unknown value references,
//! NaN and infinite values, out-of-range parameters, foreign FMU states, wrong GUID or type.

// `row!` wraps every body in `unsafe`, and some bodies are safe.
#![allow(unused_unsafe)]

use std::ffi::CString;

use crate::common::{callbacks, vr, Log};
use crate::functions::{discard, error, Ctx, Expect, DONE, NX, NZ, OK};
use crate::slave::Slave;
use escooter::fmi2::abi::*;
use escooter::fmi2::ffi::*;
use escooter::fmi2::guard::MAX_ARRAY;
use escooter::fmi2::model_description::guid;
use escooter::fmi2::state_machine::{Interface, State};

pub struct ArgCase {
    pub function: &'static str,
    pub interface: Interface,
    pub state: State,
    pub what: &'static str,
    pub call: fn(&mut Ctx, &Slave) -> Option<fmi2Status>,
    pub expect: Expect,
}

macro_rules! row {
    ($f:literal, $state:ident, $what:literal, $expect:expr, |$ctx:pat_param, $s:pat_param| $body:expr) => {
        ArgCase {
            function: $f,
            interface: Interface::CoSimulation,
            state: State::$state,
            what: $what,
            expect: $expect,
            call: |$ctx, $s| Some(unsafe { $body }),
        }
    };
}

/// A row on a Model Exchange instance.
macro_rules! me_row {
    ($f:literal, $state:ident, $what:literal, $expect:expr, |$ctx:pat_param, $s:pat_param| $body:expr) => {
        ArgCase {
            function: $f,
            interface: Interface::ModelExchange,
            state: State::$state,
            what: $what,
            expect: $expect,
            call: |$ctx, $s| Some(unsafe { $body }),
        }
    };
}

/// A row for fmi2Instantiate, which needs no instance of its own.
macro_rules! instantiate {
    ($what:literal, $expect:expr, $body:expr) => {
        ArgCase {
            function: "fmi2Instantiate",
            interface: Interface::CoSimulation,
            state: State::Instantiated,
            what: $what,
            expect: $expect,
            call: |_, _| $body,
        }
    };
}

/// A pointer one byte past an aligned buffer: misaligned for anything wider than a byte.
fn misaligned<T>() -> *mut T {
    let buf: &'static mut [u64; 8] = Box::leak(Box::new([0; 8]));
    (buf.as_mut_ptr() as usize + 1) as *mut T
}

/// A zeroed block the size of an FMU state box: right size, wrong content.
fn zeroed_state() -> fmi2FMUstate {
    Box::leak(Box::new([0u64; 8])).as_mut_ptr().cast()
}

/// A state that was freed; reading its memory is only a best-effort check, which is why every
/// case runs in a process of its own.
fn freed_state(ctx: &mut Ctx) -> fmi2FMUstate {
    let mut s: fmi2FMUstate = std::ptr::null_mut();
    assert_eq!(unsafe { fmi2GetFMUstate(ctx.helper.c, &mut s) }, fmi2OK);
    let stale = s;
    assert_eq!(unsafe { fmi2FreeFMUstate(ctx.helper.c, &mut s) }, fmi2OK);
    stale
}

fn deserialize(ctx: &Ctx, s: &Slave, bytes: &[u8]) -> fmi2Status {
    let mut state: fmi2FMUstate = std::ptr::null_mut();
    let status =
        unsafe { fmi2DeSerializeFMUstate(s.c, bytes.as_ptr().cast(), bytes.len(), &mut state) };
    assert_eq!(status == fmi2OK, !state.is_null());
    ctx.release(state);
    status
}

fn mutated(ctx: &Ctx, change: fn(&mut Vec<u8>)) -> Vec<u8> {
    let mut b = ctx.bytes.clone();
    change(&mut b);
    b
}

/// fmi2Instantiate with the given arguments and a recording logger: the result and the log.
fn instantiate(
    name: Option<&[u8]>,
    kind: fmi2Type,
    g: Option<&str>,
    with_callbacks: bool,
) -> (fmi2Component, Vec<(fmi2Status, String, String)>) {
    let log = Box::new(Log::default());
    let functions = callbacks(&log);
    let name = name.map(|n| CString::new(n).unwrap());
    let g = g.map(|g| CString::new(g).unwrap());
    let c = unsafe {
        fmi2Instantiate(
            name.as_ref().map_or(std::ptr::null(), |n| n.as_ptr()),
            kind,
            g.as_ref().map_or(std::ptr::null(), |g| g.as_ptr()),
            std::ptr::null(),
            if with_callbacks {
                &*functions
            } else {
                std::ptr::null()
            },
            fmi2False,
            fmi2False,
        )
    };
    let messages = log.messages.lock().unwrap().clone();
    if !c.is_null() {
        unsafe { fmi2FreeInstance(c) };
    }
    (c, messages)
}

/// Instantiation must be refused with an fmi2Error logged that mentions `reason`.
fn refused(
    name: Option<&[u8]>,
    kind: fmi2Type,
    g: Option<&str>,
    reason: &str,
) -> Option<fmi2Status> {
    let (c, log) = instantiate(name, kind, g, true);
    assert!(c.is_null(), "instantiated despite: {reason}");
    assert!(
        log.iter().any(|m| m.0 == fmi2Error
            && m.2.starts_with("fmi2Instantiate")
            && m.2.contains(reason)),
        "no logged reason containing {reason:?}: {log:?}"
    );
    None
}

/// Without callbacks there is nobody to tell: refused silently.
fn no_callbacks() -> Option<fmi2Status> {
    assert!(
        instantiate(Some(b"x"), fmi2CoSimulation, Some(guid()), false)
            .0
            .is_null()
    );
    None
}

/// A NULL logger is allowed; errors are still errors, and nothing crashes.
fn quiet_instance() -> Option<fmi2Status> {
    let functions = fmi2CallbackFunctions {
        logger: None,
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: std::ptr::null_mut(),
    };
    let g = CString::new(guid()).unwrap();
    unsafe {
        let c = fmi2Instantiate(
            c"quiet".as_ptr(),
            fmi2CoSimulation,
            g.as_ptr(),
            std::ptr::null(),
            &functions,
            0,
            1,
        );
        assert!(!c.is_null());
        assert_eq!(fmi2DoStep(c, 0.0, 0.1, 1), fmi2Error);
        let status = fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0);
        fmi2FreeInstance(c);
        Some(status)
    }
}

const BIG: usize = usize::MAX;
const JUST_TOO_MANY: usize = MAX_ARRAY + 1;

#[rustfmt::skip]
pub fn cases() -> Vec<ArgCase> {
    vec![
        // fmi2Instantiate
        instantiate!("wrong GUID", DONE, refused(Some(b"x"), fmi2CoSimulation, Some("{00000000-0000-0000-0000-000000000000}"), "GUID")),
        instantiate!("GUID NULL", DONE, refused(Some(b"x"), fmi2CoSimulation, None, "GUID")),
        instantiate!("GUID with trailing space", DONE, refused(Some(b"x"), fmi2CoSimulation, Some(&format!("{} ", guid())), "GUID")),
        instantiate!("fmuType 7", DONE, refused(Some(b"x"), 7, Some(guid()), "not an FMI 2.0 interface")),
        instantiate!("fmuType -1", DONE, refused(Some(b"x"), -1, Some(guid()), "not an FMI 2.0 interface")),
        instantiate!("ModelExchange, wrong GUID", DONE, refused(Some(b"x"), fmi2ModelExchange, Some("{00000000-0000-0000-0000-000000000000}"), "GUID")),
        instantiate!("ModelExchange, instanceName empty", DONE, refused(Some(b""), fmi2ModelExchange, Some(guid()), "instanceName")),
        instantiate!("instanceName NULL", DONE, refused(None, fmi2CoSimulation, Some(guid()), "instanceName")),
        instantiate!("instanceName empty", DONE, refused(Some(b""), fmi2CoSimulation, Some(guid()), "instanceName")),
        instantiate!("instanceName not UTF-8", DONE, refused(Some(b"\xff\xfe"), fmi2CoSimulation, Some(guid()), "instanceName")),
        instantiate!("callback functions NULL", DONE, no_callbacks()),
        instantiate!("logger NULL is allowed", OK, quiet_instance()),
        // fmi2SetDebugLogging
        row!("fmi2SetDebugLogging", StepComplete, "categories NULL, n 1", error("NULL"), |_, s| fmi2SetDebugLogging(s.c, fmi2True, 1, std::ptr::null())),
        row!("fmi2SetDebugLogging", StepComplete, "n usize::MAX", error("plausible"), |_, s| fmi2SetDebugLogging(s.c, fmi2True, BIG, &c"logAll".as_ptr())),
        row!("fmi2SetDebugLogging", StepComplete, "unknown category", error("noSuchCategory"), |_, s| fmi2SetDebugLogging(s.c, fmi2True, 1, &c"noSuchCategory".as_ptr())),
        row!("fmi2SetDebugLogging", StepComplete, "a NULL category", error("NULL"), |_, s| fmi2SetDebugLogging(s.c, fmi2True, 2, [c"logAll".as_ptr(), std::ptr::null()].as_ptr())),
        row!("fmi2SetDebugLogging", StepComplete, "misaligned categories", error("aligned"), |_, s| fmi2SetDebugLogging(s.c, fmi2True, 1, misaligned())),
        row!("fmi2SetDebugLogging", StepComplete, "n 0 means every category", OK, |_, s| fmi2SetDebugLogging(s.c, fmi2False, 0, std::ptr::null())),
        // fmi2SetupExperiment
        row!("fmi2SetupExperiment", Instantiated, "start NaN", error("start time"), |_, s| fmi2SetupExperiment(s.c, 0, 0.0, f64::NAN, 0, 0.0)),
        row!("fmi2SetupExperiment", Instantiated, "start +inf", error("start time"), |_, s| fmi2SetupExperiment(s.c, 0, 0.0, f64::INFINITY, 0, 0.0)),
        row!("fmi2SetupExperiment", Instantiated, "start -inf", error("start time"), |_, s| fmi2SetupExperiment(s.c, 0, 0.0, f64::NEG_INFINITY, 0, 0.0)),
        row!("fmi2SetupExperiment", Instantiated, "stop NaN", error("stop time"), |_, s| fmi2SetupExperiment(s.c, 0, 0.0, 0.0, 1, f64::NAN)),
        row!("fmi2SetupExperiment", Instantiated, "stop +inf", error("stop time"), |_, s| fmi2SetupExperiment(s.c, 0, 0.0, 0.0, 1, f64::INFINITY)),
        row!("fmi2SetupExperiment", Instantiated, "stop before start", error("stop time"), |_, s| fmi2SetupExperiment(s.c, 0, 0.0, 1.0, 1, 0.5)),
        // The grid is exact to the model's accuracy: a tolerance, even NaN, is not used.
        row!("fmi2SetupExperiment", Instantiated, "tolerance NaN is ignored", OK, |_, s| fmi2SetupExperiment(s.c, 1, f64::NAN, 0.0, 0, f64::NAN)),
        // fmi2ExitInitializationMode
        row!("fmi2ExitInitializationMode", InitializationMode, "inconsistent parameters", error("omega"), |_, s| { assert_eq!(s.set_real("road.omega_min", 10.0), fmi2OK); assert_eq!(s.set_real("road.omega_max", 1.0), fmi2OK); fmi2ExitInitializationMode(s.c) }),
        // A mass below its min (masses small enough for the mass matrix to underflow) is
        // refused when it is set.
        row!("fmi2SetReal", InitializationMode, "a tiny mass", discard("frame.mass = 1.000e-200 refused"), |_, s| fmi2SetReal(s.c, &vr("frame.mass"), 1, &1e-200)),
        // fmi2GetReal / Integer / Boolean / String
        row!("fmi2GetReal", StepComplete, "vr NULL, nvr 1", error("NULL"), |_, s| fmi2GetReal(s.c, std::ptr::null(), 1, &mut 0.0)),
        row!("fmi2GetReal", StepComplete, "value NULL, nvr 1", error("NULL"), |_, s| fmi2GetReal(s.c, &vr("speed"), 1, std::ptr::null_mut())),
        row!("fmi2GetReal", StepComplete, "nvr usize::MAX, 1-element arrays", error("plausible"), |_, s| fmi2GetReal(s.c, &vr("speed"), BIG, &mut 0.0)),
        row!("fmi2GetReal", StepComplete, "nvr MAX_ARRAY+1, 1-element arrays", error("plausible"), |_, s| fmi2GetReal(s.c, &vr("speed"), JUST_TOO_MANY, &mut 0.0)),
        row!("fmi2GetReal", StepComplete, "nvr 0, NULL arrays", OK, |_, s| fmi2GetReal(s.c, std::ptr::null(), 0, std::ptr::null_mut())),
        row!("fmi2GetReal", StepComplete, "unknown vr", error("9999"), |_, s| fmi2GetReal(s.c, &9999, 1, &mut 0.0)),
        row!("fmi2GetReal", StepComplete, "unknown vr after a good one", error("9999"), |_, s| fmi2GetReal(s.c, [vr("speed"), 9999].as_ptr(), 2, [0.0; 2].as_mut_ptr())),
        row!("fmi2GetReal", StepComplete, "vr of an Integer variable", error("no Real variable"), |_, s| fmi2GetReal(s.c, &vr("road.seed"), 1, &mut 0.0)),
        row!("fmi2GetReal", StepComplete, "misaligned value array", error("aligned"), |_, s| fmi2GetReal(s.c, &vr("speed"), 1, misaligned())),
        row!("fmi2GetReal", StepComplete, "misaligned vr array", error("aligned"), |_, s| fmi2GetReal(s.c, misaligned(), 1, &mut 0.0)),
        row!("fmi2GetInteger", StepComplete, "vr NULL, nvr 1", error("NULL"), |_, s| fmi2GetInteger(s.c, std::ptr::null(), 1, &mut 0)),
        row!("fmi2GetInteger", StepComplete, "nvr usize::MAX", error("plausible"), |_, s| fmi2GetInteger(s.c, &vr("road.seed"), BIG, &mut 0)),
        row!("fmi2GetInteger", StepComplete, "vr of a Real variable", error("no Integer variable"), |_, s| fmi2GetInteger(s.c, &vr("speed"), 1, &mut 0)),
        row!("fmi2GetBoolean", StepComplete, "value NULL", error("NULL"), |_, s| fmi2GetBoolean(s.c, &vr("tire.liftoff"), 1, std::ptr::null_mut())),
        row!("fmi2GetBoolean", StepComplete, "nvr usize::MAX", error("plausible"), |_, s| fmi2GetBoolean(s.c, &vr("tire.liftoff"), BIG, &mut 0)),
        row!("fmi2GetBoolean", StepComplete, "vr of an Integer variable", error("no Boolean variable"), |_, s| fmi2GetBoolean(s.c, &vr("road.seed"), 1, &mut 0)),
        row!("fmi2GetString", StepComplete, "vr NULL, nvr 1", error("NULL"), |_, s| fmi2GetString(s.c, std::ptr::null(), 1, &mut std::ptr::null())),
        row!("fmi2GetString", StepComplete, "nvr usize::MAX", error("plausible"), |_, s| fmi2GetString(s.c, &1, BIG, &mut std::ptr::null())),
        row!("fmi2GetString", StepComplete, "no String variables", error("no String variable"), |_, s| fmi2GetString(s.c, &1, 1, &mut std::ptr::null())),
        // fmi2SetReal: inputs
        row!("fmi2SetReal", StepComplete, "speed NaN", discard("speed"), |_, s| fmi2SetReal(s.c, &vr("speed"), 1, &f64::NAN)),
        row!("fmi2SetReal", StepComplete, "speed +inf", discard("speed"), |_, s| fmi2SetReal(s.c, &vr("speed"), 1, &f64::INFINITY)),
        row!("fmi2SetReal", StepComplete, "speed negative", discard("speed"), |_, s| fmi2SetReal(s.c, &vr("speed"), 1, &-1.0)),
        row!("fmi2SetReal", StepComplete, "road_height NaN", discard("road_height"), |_, s| fmi2SetReal(s.c, &vr("road_height"), 1, &f64::NAN)),
        row!("fmi2SetReal", StepComplete, "road_height -inf", discard("road_height"), |_, s| fmi2SetReal(s.c, &vr("road_height"), 1, &f64::NEG_INFINITY)),
        row!("fmi2SetReal", Instantiated, "speed NaN before initialisation", discard("speed"), |_, s| fmi2SetReal(s.c, &vr("speed"), 1, &f64::NAN)),
        // fmi2SetReal: parameters
        row!("fmi2SetReal", Instantiated, "frame.mass negative", discard("frame.mass"), |_, s| fmi2SetReal(s.c, &vr("frame.mass"), 1, &-1.0)),
        row!("fmi2SetReal", Instantiated, "frame.mass zero", discard("frame.mass"), |_, s| fmi2SetReal(s.c, &vr("frame.mass"), 1, &0.0)),
        row!("fmi2SetReal", Instantiated, "tire.k NaN", discard("tire.k"), |_, s| fmi2SetReal(s.c, &vr("tire.k"), 1, &f64::NAN)),
        row!("fmi2SetReal", Instantiated, "tire.d +inf", discard("tire.d"), |_, s| fmi2SetReal(s.c, &vr("tire.d"), 1, &f64::INFINITY)),
        row!("fmi2SetReal", Instantiated, "road.length -inf", discard("road.length"), |_, s| fmi2SetReal(s.c, &vr("road.length"), 1, &f64::NEG_INFINITY)),
        row!("fmi2SetReal", Instantiated, "solver.step above its range", discard("solver.step"), |_, s| fmi2SetReal(s.c, &vr("solver.step"), 1, &1.0)),
        row!("fmi2SetReal", Instantiated, "solver.step below its range", discard("solver.step"), |_, s| fmi2SetReal(s.c, &vr("solver.step"), 1, &1e-9)),
        row!("fmi2SetReal", Instantiated, "fork.alpha0 out of range", discard("fork.alpha0"), |_, s| fmi2SetReal(s.c, &vr("fork.alpha0"), 1, &2.0)),
        row!("fmi2SetReal", InitializationMode, "road.phi0 negative", discard("road.phi0"), |_, s| fmi2SetReal(s.c, &vr("road.phi0"), 1, &-1e-6)),
        row!("fmi2SetReal", StepComplete, "fixed parameter after initialisation", error("fixed parameter"), |_, s| fmi2SetReal(s.c, &vr("tire.k"), 1, &2e5)),
        row!("fmi2SetReal", Instantiated, "an output", error("output"), |_, s| fmi2SetReal(s.c, &vr("feet.a_z"), 1, &1.0)),
        row!("fmi2SetReal", Instantiated, "a calculated parameter", error("calculatedParameter"), |_, s| fmi2SetReal(s.c, &vr("suspension.d"), 1, &1.0)),
        row!("fmi2SetReal", StepComplete, "unknown vr", error("9999"), |_, s| fmi2SetReal(s.c, &9999, 1, &1.0)),
        row!("fmi2SetReal", StepComplete, "vr of a Boolean variable", error("no Real variable"), |_, s| fmi2SetReal(s.c, &vr("tire.liftoff"), 1, &1.0)),
        row!("fmi2SetReal", StepComplete, "vr NULL, nvr 1", error("NULL"), |_, s| fmi2SetReal(s.c, std::ptr::null(), 1, &1.0)),
        row!("fmi2SetReal", StepComplete, "value NULL, nvr 1", error("NULL"), |_, s| fmi2SetReal(s.c, &vr("speed"), 1, std::ptr::null())),
        row!("fmi2SetReal", StepComplete, "nvr usize::MAX, 1-element arrays", error("plausible"), |_, s| fmi2SetReal(s.c, &vr("speed"), BIG, &1.0)),
        row!("fmi2SetReal", StepComplete, "misaligned value array", error("aligned"), |_, s| fmi2SetReal(s.c, &vr("speed"), 1, misaligned())),
        // fmi2SetInteger / Boolean / String
        row!("fmi2SetInteger", Instantiated, "road.amplitude 3", discard("road.amplitude"), |_, s| fmi2SetInteger(s.c, &vr("road.amplitude"), 1, &3)),
        row!("fmi2SetInteger", Instantiated, "road.amplitude i32::MIN", discard("road.amplitude"), |_, s| fmi2SetInteger(s.c, &vr("road.amplitude"), 1, &i32::MIN)),
        row!("fmi2SetInteger", Instantiated, "road.seed negative", discard("road.seed"), |_, s| fmi2SetInteger(s.c, &vr("road.seed"), 1, &-1)),
        row!("fmi2SetInteger", Instantiated, "health.equation 0", discard("health.equation"), |_, s| fmi2SetInteger(s.c, &vr("health.equation"), 1, &0)),
        row!("fmi2SetInteger", StepComplete, "an output", error("output"), |_, s| fmi2SetInteger(s.c, &vr("comfort.category"), 1, &1)),
        row!("fmi2SetInteger", Instantiated, "vr of a Real variable", error("no Integer variable"), |_, s| fmi2SetInteger(s.c, &vr("speed"), 1, &1)),
        row!("fmi2SetInteger", Instantiated, "nvr usize::MAX", error("plausible"), |_, s| fmi2SetInteger(s.c, &vr("road.seed"), BIG, &1)),
        row!("fmi2SetBoolean", StepComplete, "an output", error("output"), |_, s| fmi2SetBoolean(s.c, &vr("tire.front_contact"), 1, &fmi2True)),
        // C convention: any non-zero fmi2Boolean is true.
        row!("fmi2SetBoolean", Instantiated, "value 2 is true", OK, |_, s| fmi2SetBoolean(s.c, &vr("tire.liftoff"), 1, &2)),
        row!("fmi2SetBoolean", Instantiated, "nvr usize::MAX", error("plausible"), |_, s| fmi2SetBoolean(s.c, &vr("tire.liftoff"), BIG, &1)),
        row!("fmi2SetString", Instantiated, "no String variables", error("no String variable"), |_, s| fmi2SetString(s.c, &1, 1, &c"x".as_ptr())),
        row!("fmi2SetString", Instantiated, "vr NULL, nvr 1", error("NULL"), |_, s| fmi2SetString(s.c, std::ptr::null(), 1, &c"x".as_ptr())),
        row!("fmi2SetString", Instantiated, "nvr usize::MAX", error("plausible"), |_, s| fmi2SetString(s.c, &1, BIG, &c"x".as_ptr())),
        // fmi2SetRealInputDerivatives
        row!("fmi2SetRealInputDerivatives", StepComplete, "order 2", error("order"), |_, s| fmi2SetRealInputDerivatives(s.c, &vr("speed"), 1, &2, &1.0)),
        row!("fmi2SetRealInputDerivatives", StepComplete, "order 0", error("order"), |_, s| fmi2SetRealInputDerivatives(s.c, &vr("speed"), 1, &0, &1.0)),
        row!("fmi2SetRealInputDerivatives", StepComplete, "derivative NaN", discard("refused: must be in [-100, 100]"), |_, s| fmi2SetRealInputDerivatives(s.c, &vr("road_height"), 1, &1, &f64::NAN)),
        row!("fmi2SetRealInputDerivatives", StepComplete, "derivative -inf", discard("refused: must be in [-100, 100]"), |_, s| fmi2SetRealInputDerivatives(s.c, &vr("speed"), 1, &1, &f64::NEG_INFINITY)),
        row!("fmi2SetRealInputDerivatives", StepComplete, "a parameter", error("not an input"), |_, s| fmi2SetRealInputDerivatives(s.c, &vr("tire.k"), 1, &1, &1.0)),
        row!("fmi2SetRealInputDerivatives", StepComplete, "unknown vr", error("9999"), |_, s| fmi2SetRealInputDerivatives(s.c, &9999, 1, &1, &1.0)),
        row!("fmi2SetRealInputDerivatives", StepComplete, "order NULL", error("NULL"), |_, s| fmi2SetRealInputDerivatives(s.c, &vr("speed"), 1, std::ptr::null(), &1.0)),
        row!("fmi2SetRealInputDerivatives", StepComplete, "nvr usize::MAX", error("plausible"), |_, s| fmi2SetRealInputDerivatives(s.c, &vr("speed"), BIG, &1, &1.0)),
        // Unsupported functions stay unsupported whatever the arguments.
        row!("fmi2GetDirectionalDerivative", StepComplete, "NULL arrays, huge lengths", error("not supported"), |_, s| fmi2GetDirectionalDerivative(s.c, std::ptr::null(), BIG, std::ptr::null(), BIG, std::ptr::null(), std::ptr::null_mut())),
        row!("fmi2GetRealOutputDerivatives", StepComplete, "NULL arrays, huge length", error("not supported"), |_, s| fmi2GetRealOutputDerivatives(s.c, std::ptr::null(), BIG, std::ptr::null(), std::ptr::null_mut())),
        // Model Exchange: arrays checked against the model's sizes, values for finiteness.
        me_row!("fmi2SetContinuousStates", ContinuousTimeMode, "x NULL", error("NULL"), |_, s| fmi2SetContinuousStates(s.c, std::ptr::null(), NX)),
        me_row!("fmi2SetContinuousStates", ContinuousTimeMode, "nx one short", error("announced"), |_, s| fmi2SetContinuousStates(s.c, [0.0; NX].as_ptr(), NX - 1)),
        me_row!("fmi2SetContinuousStates", ContinuousTimeMode, "nx usize::MAX", error("announced"), |_, s| fmi2SetContinuousStates(s.c, [0.0; NX].as_ptr(), BIG)),
        me_row!("fmi2SetContinuousStates", ContinuousTimeMode, "nx 0", error("announced"), |_, s| fmi2SetContinuousStates(s.c, std::ptr::null(), 0)),
        me_row!("fmi2SetContinuousStates", ContinuousTimeMode, "a NaN state", error("not finite"), |_, s| { let mut x = [0.0; NX]; x[3] = f64::NAN; fmi2SetContinuousStates(s.c, x.as_ptr(), NX) }),
        me_row!("fmi2SetContinuousStates", ContinuousTimeMode, "an infinite state", error("not finite"), |_, s| { let mut x = [0.0; NX]; x[NX - 1] = f64::INFINITY; fmi2SetContinuousStates(s.c, x.as_ptr(), NX) }),
        me_row!("fmi2SetContinuousStates", ContinuousTimeMode, "misaligned x", error("aligned"), |_, s| fmi2SetContinuousStates(s.c, misaligned(), NX)),
        me_row!("fmi2GetContinuousStates", EventMode, "x NULL", error("NULL"), |_, s| fmi2GetContinuousStates(s.c, std::ptr::null_mut(), NX)),
        me_row!("fmi2GetContinuousStates", EventMode, "nx one too many", error("announced"), |_, s| fmi2GetContinuousStates(s.c, [0.0; NX + 1].as_mut_ptr(), NX + 1)),
        me_row!("fmi2GetContinuousStates", InitializationMode, "misaligned x", error("aligned"), |_, s| fmi2GetContinuousStates(s.c, misaligned(), NX)),
        me_row!("fmi2GetDerivatives", ContinuousTimeMode, "derivatives NULL", error("NULL"), |_, s| fmi2GetDerivatives(s.c, std::ptr::null_mut(), NX)),
        me_row!("fmi2GetDerivatives", ContinuousTimeMode, "nx usize::MAX", error("announced"), |_, s| fmi2GetDerivatives(s.c, [0.0; NX].as_mut_ptr(), BIG)),
        me_row!("fmi2GetDerivatives", EventMode, "nx 1", error("announced"), |_, s| fmi2GetDerivatives(s.c, [0.0; NX].as_mut_ptr(), 1)),
        me_row!("fmi2GetEventIndicators", ContinuousTimeMode, "indicators NULL", error("NULL"), |_, s| fmi2GetEventIndicators(s.c, std::ptr::null_mut(), NZ)),
        me_row!("fmi2GetEventIndicators", ContinuousTimeMode, "ni 3", error("announced"), |_, s| fmi2GetEventIndicators(s.c, [0.0; 3].as_mut_ptr(), 3)),
        me_row!("fmi2GetEventIndicators", InitializationMode, "misaligned", error("aligned"), |_, s| fmi2GetEventIndicators(s.c, misaligned(), NZ)),
        me_row!("fmi2GetNominalsOfContinuousStates", Instantiated, "nominals NULL", error("NULL"), |_, s| fmi2GetNominalsOfContinuousStates(s.c, std::ptr::null_mut(), NX)),
        me_row!("fmi2GetNominalsOfContinuousStates", EventMode, "nx 0", error("announced"), |_, s| fmi2GetNominalsOfContinuousStates(s.c, std::ptr::null_mut(), 0)),
        me_row!("fmi2SetTime", ContinuousTimeMode, "time NaN", error("not finite"), |_, s| fmi2SetTime(s.c, f64::NAN)),
        me_row!("fmi2SetTime", EventMode, "time -inf", error("not finite"), |_, s| fmi2SetTime(s.c, f64::NEG_INFINITY)),
        me_row!("fmi2NewDiscreteStates", EventMode, "eventInfo NULL", error("NULL"), |_, s| fmi2NewDiscreteStates(s.c, std::ptr::null_mut())),
        me_row!("fmi2NewDiscreteStates", EventMode, "eventInfo misaligned", error("aligned"), |_, s| fmi2NewDiscreteStates(s.c, misaligned())),
        me_row!("fmi2CompletedIntegratorStep", ContinuousTimeMode, "enterEventMode NULL", error("NULL"), |_, s| fmi2CompletedIntegratorStep(s.c, fmi2True, std::ptr::null_mut(), &mut 0)),
        me_row!("fmi2CompletedIntegratorStep", ContinuousTimeMode, "terminateSimulation NULL", error("NULL"), |_, s| fmi2CompletedIntegratorStep(s.c, fmi2True, &mut 0, std::ptr::null_mut())),
        me_row!("fmi2CompletedIntegratorStep", ContinuousTimeMode, "misaligned flags", error("aligned"), |_, s| fmi2CompletedIntegratorStep(s.c, fmi2True, misaligned(), misaligned())),
        me_row!("fmi2GetDirectionalDerivative", EventMode, "unknown an output", error("no state derivative"), |_, s| fmi2GetDirectionalDerivative(s.c, &vr("feet.a_z"), 1, &vr("speed"), 1, &1.0, &mut 0.0)),
        me_row!("fmi2GetDirectionalDerivative", EventMode, "known a parameter", error("neither"), |_, s| fmi2GetDirectionalDerivative(s.c, &vr("der(body.vz)"), 1, &vr("tire.k"), 1, &1.0, &mut 0.0)),
        me_row!("fmi2GetDirectionalDerivative", EventMode, "unknown vr", error("9999"), |_, s| fmi2GetDirectionalDerivative(s.c, &9999, 1, &vr("speed"), 1, &1.0, &mut 0.0)),
        me_row!("fmi2GetDirectionalDerivative", ContinuousTimeMode, "NULL arrays, length 1", error("NULL"), |_, s| fmi2GetDirectionalDerivative(s.c, std::ptr::null(), 1, std::ptr::null(), 1, std::ptr::null(), std::ptr::null_mut())),
        me_row!("fmi2GetDirectionalDerivative", ContinuousTimeMode, "n_knowns usize::MAX", error("plausible"), |_, s| fmi2GetDirectionalDerivative(s.c, &vr("der(body.vz)"), 1, &vr("speed"), BIG, &1.0, &mut 0.0)),
        me_row!("fmi2GetDirectionalDerivative", ContinuousTimeMode, "nothing asked", OK, |_, s| fmi2GetDirectionalDerivative(s.c, std::ptr::null(), 0, std::ptr::null(), 0, std::ptr::null(), std::ptr::null_mut())),
        me_row!("fmi2SetReal", ContinuousTimeMode, "speed NaN in continuous-time mode", discard("speed"), |_, s| fmi2SetReal(s.c, &vr("speed"), 1, &f64::NAN)),
        me_row!("fmi2SetReal", ContinuousTimeMode, "a fixed parameter", error("fixed parameter"), |_, s| fmi2SetReal(s.c, &vr("tire.k"), 1, &2e5)),
        me_row!("fmi2SetReal", EventMode, "a state", error("local"), |_, s| fmi2SetReal(s.c, &vr("filter.wk_heave[1]"), 1, &1.0)),
        me_row!("fmi2GetReal", InitializationMode, "a state derivative", OK, |_, s| fmi2GetReal(s.c, &vr("der(distance)"), 1, &mut 0.0)),
        // fmi2DoStep
        row!("fmi2DoStep", StepComplete, "step NaN", error("step size"), |_, s| fmi2DoStep(s.c, 0.0, f64::NAN, 1)),
        row!("fmi2DoStep", StepComplete, "step +inf", error("step size"), |_, s| fmi2DoStep(s.c, 0.0, f64::INFINITY, 1)),
        row!("fmi2DoStep", StepComplete, "step negative", error("step size"), |_, s| fmi2DoStep(s.c, 0.0, -0.01, 1)),
        row!("fmi2DoStep", StepComplete, "step f64::MAX", error("internal steps"), |_, s| fmi2DoStep(s.c, 0.0, f64::MAX, 1)),
        row!("fmi2DoStep", StepComplete, "step of 1e12 s", error("internal steps"), |_, s| fmi2DoStep(s.c, 0.0, 1e12, 1)),
        row!("fmi2DoStep", StepComplete, "step 0", OK, |_, s| fmi2DoStep(s.c, 0.0, 0.0, 1)),
        row!("fmi2DoStep", StepComplete, "tiny step", OK, |_, s| fmi2DoStep(s.c, 0.0, 1e-300, 1)),
        row!("fmi2DoStep", StepComplete, "current NaN", error("currentCommunicationPoint"), |_, s| fmi2DoStep(s.c, f64::NAN, 0.01, 1)),
        row!("fmi2DoStep", StepComplete, "current -inf", error("currentCommunicationPoint"), |_, s| fmi2DoStep(s.c, f64::NEG_INFINITY, 0.01, 1)),
        row!("fmi2DoStep", StepComplete, "current not the instance's time", error("does not match"), |_, s| fmi2DoStep(s.c, 1.0, 0.01, 1)),
        row!("fmi2DoStep", Instantiated, "past the stop time", error("stop time"), |_, s| { assert_eq!(fmi2SetupExperiment(s.c, 0, 0.0, 0.0, 1, 0.5), fmi2OK); assert_eq!(fmi2EnterInitializationMode(s.c), fmi2OK); assert_eq!(fmi2ExitInitializationMode(s.c), fmi2OK); fmi2DoStep(s.c, 0.0, 1.0, 1) }),
        // fmi2Get*Status
        row!("fmi2GetStatus", StepComplete, "value NULL", error("NULL"), |_, s| fmi2GetStatus(s.c, fmi2DoStepStatus, std::ptr::null_mut())),
        row!("fmi2GetStatus", StepComplete, "misaligned value", error("aligned"), |_, s| fmi2GetStatus(s.c, fmi2DoStepStatus, misaligned())),
        row!("fmi2GetStatus", StepComplete, "unknown kind 99", discard("not available"), |_, s| fmi2GetStatus(s.c, 99, &mut 0)),
        row!("fmi2GetStatus", StepComplete, "kind -1", discard("not available"), |_, s| fmi2GetStatus(s.c, -1, &mut 0)),
        row!("fmi2GetStatus", StepComplete, "pending status of a synchronous FMU", discard("not available"), |_, s| fmi2GetStatus(s.c, fmi2PendingStatus, &mut 0)),
        row!("fmi2GetRealStatus", StepComplete, "value NULL", error("NULL"), |_, s| fmi2GetRealStatus(s.c, fmi2LastSuccessfulTime, std::ptr::null_mut())),
        row!("fmi2GetRealStatus", StepComplete, "kind without a Real", discard("not available"), |_, s| fmi2GetRealStatus(s.c, fmi2DoStepStatus, &mut 0.0)),
        row!("fmi2GetIntegerStatus", StepComplete, "value NULL", error("NULL"), |_, s| fmi2GetIntegerStatus(s.c, fmi2DoStepStatus, std::ptr::null_mut())),
        row!("fmi2GetBooleanStatus", StepComplete, "value NULL", error("NULL"), |_, s| fmi2GetBooleanStatus(s.c, fmi2Terminated, std::ptr::null_mut())),
        row!("fmi2GetBooleanStatus", StepComplete, "unknown kind", discard("not available"), |_, s| fmi2GetBooleanStatus(s.c, 42, &mut 0)),
        row!("fmi2GetStringStatus", StepComplete, "value NULL", error("NULL"), |_, s| fmi2GetStringStatus(s.c, fmi2PendingStatus, std::ptr::null_mut())),
        // FMU states
        row!("fmi2GetFMUstate", StepComplete, "slot NULL", error("NULL"), |_, s| fmi2GetFMUstate(s.c, std::ptr::null_mut())),
        row!("fmi2GetFMUstate", StepComplete, "slot misaligned", error("aligned"), |_, s| fmi2GetFMUstate(s.c, misaligned())),
        row!("fmi2GetFMUstate", StepComplete, "slot holds a foreign pointer", error("not a state"), |_, s| fmi2GetFMUstate(s.c, &mut zeroed_state())),
        row!("fmi2GetFMUstate", StepComplete, "overwrites a state it made", OK, |ctx, s| fmi2GetFMUstate(s.c, &mut ctx.state)),
        row!("fmi2SetFMUstate", StepComplete, "state NULL", error("NULL"), |_, s| fmi2SetFMUstate(s.c, std::ptr::null_mut())),
        row!("fmi2SetFMUstate", StepComplete, "zeroed buffer", error("not a state"), |_, s| fmi2SetFMUstate(s.c, zeroed_state())),
        row!("fmi2SetFMUstate", StepComplete, "pointer to a small foreign value", error("not a state"), |_, s| fmi2SetFMUstate(s.c, (&mut 7u64 as *mut u64).cast())),
        row!("fmi2SetFMUstate", StepComplete, "misaligned state", error("not a state"), |ctx, s| fmi2SetFMUstate(s.c, (ctx.state as usize + 1) as fmi2FMUstate)),
        row!("fmi2SetFMUstate", StepComplete, "freed state (best effort)", error("not a state"), |ctx, s| fmi2SetFMUstate(s.c, freed_state(ctx))),
        row!("fmi2FreeFMUstate", StepComplete, "slot NULL", error("NULL"), |_, s| fmi2FreeFMUstate(s.c, std::ptr::null_mut())),
        row!("fmi2FreeFMUstate", StepComplete, "slot holds NULL: nothing to do", OK, |_, s| fmi2FreeFMUstate(s.c, &mut std::ptr::null_mut())),
        row!("fmi2FreeFMUstate", StepComplete, "slot holds a foreign pointer", error("not a state"), |_, s| fmi2FreeFMUstate(s.c, &mut zeroed_state())),
        row!("fmi2FreeFMUstate", StepComplete, "double free through a copy (best effort)", error("not a state"), |ctx, s| fmi2FreeFMUstate(s.c, &mut freed_state(ctx))),
        row!("fmi2SerializedFMUstateSize", StepComplete, "state NULL", error("NULL"), |_, s| fmi2SerializedFMUstateSize(s.c, std::ptr::null_mut(), &mut 0)),
        row!("fmi2SerializedFMUstateSize", StepComplete, "size NULL", error("NULL"), |ctx, s| fmi2SerializedFMUstateSize(s.c, ctx.state, std::ptr::null_mut())),
        row!("fmi2SerializedFMUstateSize", StepComplete, "size misaligned", error("aligned"), |ctx, s| fmi2SerializedFMUstateSize(s.c, ctx.state, misaligned())),
        row!("fmi2SerializedFMUstateSize", StepComplete, "foreign state", error("not a state"), |_, s| fmi2SerializedFMUstateSize(s.c, zeroed_state(), &mut 0)),
        row!("fmi2SerializeFMUstate", StepComplete, "buffer too small", error("too small"), |ctx, s| fmi2SerializeFMUstate(s.c, ctx.state, [0; 8].as_mut_ptr(), 8)),
        row!("fmi2SerializeFMUstate", StepComplete, "size 0, buffer NULL", error("too small"), |ctx, s| fmi2SerializeFMUstate(s.c, ctx.state, std::ptr::null_mut(), 0)),
        row!("fmi2SerializeFMUstate", StepComplete, "buffer NULL, size usize::MAX", error("NULL"), |ctx, s| fmi2SerializeFMUstate(s.c, ctx.state, std::ptr::null_mut(), BIG)),
        row!("fmi2SerializeFMUstate", StepComplete, "state NULL", error("NULL"), |_, s| fmi2SerializeFMUstate(s.c, std::ptr::null_mut(), [0; 8].as_mut_ptr(), 8)),
        row!("fmi2DeSerializeFMUstate", StepComplete, "bytes NULL, size 100", error("NULL"), |_, s| fmi2DeSerializeFMUstate(s.c, std::ptr::null(), 100, &mut std::ptr::null_mut())),
        row!("fmi2DeSerializeFMUstate", StepComplete, "size usize::MAX, 1-byte buffer", error("plausible"), |_, s| fmi2DeSerializeFMUstate(s.c, &0, BIG, &mut std::ptr::null_mut())),
        row!("fmi2DeSerializeFMUstate", StepComplete, "slot NULL", error("NULL"), |ctx, s| fmi2DeSerializeFMUstate(s.c, ctx.bytes.as_ptr().cast(), ctx.bytes.len(), std::ptr::null_mut())),
        row!("fmi2DeSerializeFMUstate", StepComplete, "slot holds a foreign pointer", error("not a state"), |ctx, s| fmi2DeSerializeFMUstate(s.c, ctx.bytes.as_ptr().cast(), ctx.bytes.len(), &mut zeroed_state())),
        row!("fmi2DeSerializeFMUstate", StepComplete, "overwrites a state it made", OK, |ctx, s| fmi2DeSerializeFMUstate(s.c, ctx.bytes.as_ptr().cast(), ctx.bytes.len(), &mut ctx.state)),
        row!("fmi2DeSerializeFMUstate", StepComplete, "empty", error("header"), |ctx, s| deserialize(ctx, s, &[])),
        row!("fmi2DeSerializeFMUstate", StepComplete, "not a state", error("header"), |ctx, s| deserialize(ctx, s, b"hello, this is not a state at all")),
        row!("fmi2DeSerializeFMUstate", StepComplete, "flipped byte", error("checksum"), |ctx, s| deserialize(ctx, s, &mutated(ctx, |b| { let m = b.len() / 2; b[m] ^= 1 }))),
        row!("fmi2DeSerializeFMUstate", StepComplete, "truncated", error("announces"), |ctx, s| deserialize(ctx, s, &mutated(ctx, |b| b.truncate(b.len() - 1)))),
        row!("fmi2DeSerializeFMUstate", StepComplete, "trailing byte", error("announces"), |ctx, s| deserialize(ctx, s, &mutated(ctx, |b| b.push(0)))),
        row!("fmi2DeSerializeFMUstate", StepComplete, "other format version", error("version"), |ctx, s| deserialize(ctx, s, &mutated(ctx, |b| b[8] = 99))),
        row!("fmi2DeSerializeFMUstate", StepComplete, "length field u64::MAX", error("announces"), |ctx, s| deserialize(ctx, s, &mutated(ctx, |b| b[12..20].fill(0xff)))),
    ]
}
