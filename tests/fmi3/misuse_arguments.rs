//! Bad arguments to the FMI 3.0 functions, each refused with a reason and without effect on
//! the instance.

use std::ffi::{c_void, CString};

use crate::fmi3_common::*;
use crate::functions::{error, Ctx, Expect, OK};
use escooter::fmi3::ffi::*;
use escooter::fmi3::scooter::token;
use escooter::fmi3::state_machine::{Interface, State};

pub struct Argument {
    pub function: &'static str,
    pub what: &'static str,
    pub interface: Interface,
    pub state: State,
    pub call: fn(&mut Ctx, &Slave3) -> Option<fmi3Status>,
    pub expect: Expect,
}

const fn a(
    function: &'static str,
    what: &'static str,
    state: State,
    call: fn(&mut Ctx, &Slave3) -> Option<fmi3Status>,
    expect: Expect,
) -> Argument {
    Argument {
        function,
        what,
        interface: Interface::CoSimulation,
        state,
        call,
        expect,
    }
}

/// A case on a Model Exchange instance.
const fn me(
    function: &'static str,
    what: &'static str,
    state: State,
    call: fn(&mut Ctx, &Slave3) -> Option<fmi3Status>,
    expect: Expect,
) -> Argument {
    Argument {
        interface: Interface::ModelExchange,
        ..a(function, what, state, call, expect)
    }
}

const STEP: State = State::StepComplete;
const EVENT: State = State::EventMode;
const CONT: State = State::ContinuousTimeMode;
const NX: usize = crate::functions::NX;
const NZ: usize = crate::functions::NZ;
const BIG: usize = usize::MAX;
const INIT: State = State::InitializationMode;
const INST: State = State::Instantiated;
const TERM: State = State::Terminated;
const F64: u32 = 500; // feet.a_z

fn discard(reason: &'static str) -> Expect {
    Expect {
        status: Some(fmi3Discard),
        reason,
    }
}

/// fmi3DoStep with one of its output pointers NULL.
fn step_without(k: usize, s: &Slave3) -> fmi3Status {
    let (mut a, mut b, mut d, mut t) = (0u8, 0u8, 0u8, 0.0);
    let mut p: [*mut u8; 3] = [&mut a, &mut b, &mut d];
    let mut last: *mut f64 = &mut t;
    if k < 3 {
        p[k] = std::ptr::null_mut();
    } else {
        last = std::ptr::null_mut();
    }
    let status = unsafe { fmi3DoStep(s.c, 0.0, 0.01, fmi3True, p[0], p[1], p[2], last) };
    assert_eq!(
        s.get_f64("distance"),
        0.0,
        "a refused step does not advance"
    );
    status
}

/// A pointer one byte past an aligned buffer: misaligned for anything wider than a byte.
fn misaligned<T>() -> *mut T {
    let buf: &'static mut [u64; 8] = Box::leak(Box::new([0; 8]));
    (buf.as_mut_ptr() as usize + 1) as *mut T
}

/// fmi3UpdateDiscreteStates with output `k` NULL (or misaligned for `k` = 6): refused before
/// anything changes, every other output left as it was.
fn update_without(k: usize, s: &Slave3) -> fmi3Status {
    let mut flags = [7u8; 5];
    let mut next = 7.0;
    let mut p: Vec<*mut u8> = flags.iter_mut().map(|f| f as *mut u8).collect();
    let mut t: *mut f64 = &mut next;
    match k {
        0..=4 => p[k] = std::ptr::null_mut(),
        5 => t = std::ptr::null_mut(),
        _ => t = misaligned(),
    }
    let status = unsafe { fmi3UpdateDiscreteStates(s.c, p[0], p[1], p[2], p[3], p[4], t) };
    assert_eq!(
        (flags, next),
        ([7; 5], 7.0),
        "a refused call writes nothing"
    );
    status
}

/// fmi3InstantiateModelExchange with one argument wrong: NULL and a logged reason.
fn instantiate_me(name: Option<&str>, token: &str, reason: &str) {
    let log = Box::new(Log::default());
    let name = name.map(|n| CString::new(n).unwrap());
    let token = CString::new(token).unwrap();
    let c = unsafe {
        fmi3InstantiateModelExchange(
            name.as_ref().map_or(std::ptr::null(), |n| n.as_ptr()),
            token.as_ptr(),
            std::ptr::null(),
            0,
            1,
            &*log as *const Log as *mut c_void,
            Some(record),
        )
    };
    assert!(c.is_null(), "instantiated despite a bad argument");
    let messages = log.messages.lock().unwrap();
    assert!(
        messages.iter().any(|m| m.0 == fmi3Error
            && m.2.starts_with("fmi3InstantiateModelExchange")
            && m.2.contains(reason)),
        "{messages:?}"
    );
}

/// fmi3InstantiateCoSimulation with one argument wrong: NULL and a logged reason.
fn instantiate(name: Option<&str>, token: &str, event_mode: u8, n_required: usize) {
    let log = Box::new(Log::default());
    let name = name.map(|n| CString::new(n).unwrap());
    let token = CString::new(token).unwrap();
    let required = [1u32];
    let c = unsafe {
        fmi3InstantiateCoSimulation(
            name.as_ref().map_or(std::ptr::null(), |n| n.as_ptr()),
            token.as_ptr(),
            std::ptr::null(),
            0,
            1,
            event_mode,
            0,
            required.as_ptr(),
            n_required,
            &*log as *const Log as *mut c_void,
            Some(record),
            None,
        )
    };
    assert!(c.is_null(), "instantiated despite a bad argument");
    let messages = log.messages.lock().unwrap();
    assert!(
        messages
            .iter()
            .any(|m| m.0 == fmi3Error && m.2.starts_with("fmi3InstantiateCoSimulation")),
        "{messages:?}"
    );
}

pub fn cases() -> Vec<Argument> {
    vec![
        a(
            "fmi3GetFloat64",
            "null value references",
            STEP,
            |_, s| {
                let mut v = [0.0];
                Some(unsafe { fmi3GetFloat64(s.c, std::ptr::null(), 1, v.as_mut_ptr(), 1) })
            },
            error("NULL"),
        ),
        a(
            "fmi3GetFloat64",
            "null values",
            STEP,
            |_, s| Some(unsafe { fmi3GetFloat64(s.c, &F64, 1, std::ptr::null_mut(), 1) }),
            error("NULL"),
        ),
        a(
            "fmi3GetFloat64",
            "nValues differs",
            STEP,
            |_, s| {
                let mut v = [0.0; 2];
                Some(unsafe { fmi3GetFloat64(s.c, &F64, 1, v.as_mut_ptr(), 2) })
            },
            error("nValues"),
        ),
        a(
            "fmi3GetFloat64",
            "misaligned values",
            STEP,
            |_, s| {
                let mut v = [0u8; 16];
                let p = unsafe { v.as_mut_ptr().add(1) } as *mut f64;
                Some(unsafe { fmi3GetFloat64(s.c, &F64, 1, p, 1) })
            },
            error("aligned"),
        ),
        a(
            "fmi3GetFloat64",
            "implausible length",
            STEP,
            |_, s| {
                let mut v = [0.0];
                Some(unsafe { fmi3GetFloat64(s.c, &F64, usize::MAX, v.as_mut_ptr(), usize::MAX) })
            },
            error("plausible"),
        ),
        a(
            "fmi3GetFloat64",
            "unknown value reference",
            STEP,
            |_, s| {
                let mut v = [0.0];
                Some(unsafe { fmi3GetFloat64(s.c, &9999, 1, v.as_mut_ptr(), 1) })
            },
            error("no Float64 variable"),
        ),
        a(
            "fmi3GetFloat64",
            "an Int32 variable",
            STEP,
            |_, s| {
                let mut v = [0.0];
                Some(unsafe { fmi3GetFloat64(s.c, &vr("road.seed"), 1, v.as_mut_ptr(), 1) })
            },
            error("Int32"),
        ),
        a(
            "fmi3GetInt32",
            "an enumeration",
            STEP,
            |_, s| {
                let mut v = [0];
                Some(unsafe { fmi3GetInt32(s.c, &vr("health.equation"), 1, v.as_mut_ptr(), 1) })
            },
            error("Int64"),
        ),
        a(
            "fmi3GetInt64",
            "an Int32 variable",
            STEP,
            |_, s| {
                let mut v = [0];
                Some(unsafe { fmi3GetInt64(s.c, &vr("road.seed"), 1, v.as_mut_ptr(), 1) })
            },
            error("Int32"),
        ),
        a(
            "fmi3GetFloat64",
            "time",
            STEP,
            |_, s| {
                let mut v = [f64::NAN];
                let status = unsafe { fmi3GetFloat64(s.c, &0, 1, v.as_mut_ptr(), 1) };
                assert_eq!(v[0], 0.0, "time after initialisation at 0");
                Some(status)
            },
            OK,
        ),
        a(
            "fmi3SetFloat64",
            "time",
            STEP,
            |_, s| Some(unsafe { fmi3SetFloat64(s.c, &0, 1, [1.0].as_ptr(), 1) }),
            error("independent"),
        ),
        a(
            "fmi3SetFloat64",
            "an output",
            STEP,
            |_, s| Some(unsafe { fmi3SetFloat64(s.c, &F64, 1, [1.0].as_ptr(), 1) }),
            error("cannot be set"),
        ),
        a(
            "fmi3SetFloat64",
            "negative speed",
            STEP,
            |_, s| {
                let status = unsafe { fmi3SetFloat64(s.c, &vr("speed"), 1, [-1.0].as_ptr(), 1) };
                assert!((s.get_f64("speed") - 20.0 / 3.6).abs() < 1e-12, "unchanged");
                Some(status)
            },
            discard("speed"),
        ),
        a(
            "fmi3SetFloat64",
            "NaN road height",
            STEP,
            |_, s| {
                Some(unsafe { fmi3SetFloat64(s.c, &vr("road_height"), 1, [f64::NAN].as_ptr(), 1) })
            },
            discard("road_height"),
        ),
        a(
            "fmi3SetFloat64",
            "null values",
            STEP,
            |_, s| Some(unsafe { fmi3SetFloat64(s.c, &vr("speed"), 1, std::ptr::null(), 1) }),
            error("NULL"),
        ),
        a(
            "fmi3SetInt64",
            "enumeration value 3",
            INST,
            |_, s| Some(unsafe { fmi3SetInt64(s.c, &vr("road.amplitude"), 1, [3].as_ptr(), 1) }),
            discard("road.amplitude"),
        ),
        a(
            "fmi3SetInt64",
            "enumeration value beyond Int32",
            INST,
            |_, s| {
                let v = [i64::MAX];
                Some(unsafe { fmi3SetInt64(s.c, &vr("health.equation"), 1, v.as_ptr(), 1) })
            },
            discard("enumeration"),
        ),
        a(
            "fmi3SetBoolean",
            "byte 2 is true",
            INST,
            |_, s| {
                let status =
                    unsafe { fmi3SetBoolean(s.c, &vr("tire.liftoff"), 1, [2u8].as_ptr(), 1) };
                assert_eq!(s.enter(0.0, None), fmi3OK);
                let mut v = [9u8];
                unsafe { fmi3GetBoolean(s.c, &vr("tire.liftoff"), 1, v.as_mut_ptr(), 1) };
                assert_eq!(v[0], 1, "read back as C true");
                Some(status)
            },
            OK,
        ),
        a(
            "fmi3SetInt32",
            "a fixed parameter in Step Mode",
            STEP,
            |_, s| Some(unsafe { fmi3SetInt32(s.c, &vr("road.seed"), 1, [2].as_ptr(), 1) }),
            error("fixed parameter"),
        ),
        a(
            "fmi3DoStep",
            "null eventHandlingNeeded",
            STEP,
            |_, s| Some(step_without(0, s)),
            error("eventHandlingNeeded"),
        ),
        a(
            "fmi3DoStep",
            "null terminateSimulation",
            STEP,
            |_, s| Some(step_without(1, s)),
            error("terminateSimulation"),
        ),
        a(
            "fmi3DoStep",
            "null earlyReturn",
            STEP,
            |_, s| Some(step_without(2, s)),
            error("earlyReturn"),
        ),
        a(
            "fmi3DoStep",
            "null lastSuccessfulTime",
            STEP,
            |_, s| Some(step_without(3, s)),
            error("lastSuccessfulTime"),
        ),
        a(
            "fmi3DoStep",
            "wrong communication point",
            STEP,
            |_, s| {
                let (mut a, mut b, mut d, mut t) = (9u8, 9u8, 9u8, f64::NAN);
                let status =
                    unsafe { fmi3DoStep(s.c, 1.0, 0.01, fmi3True, &mut a, &mut b, &mut d, &mut t) };
                assert_eq!(
                    (a, d, t),
                    (0, 0, 0.0),
                    "outputs set: no event, no early return, t = 0"
                );
                Some(status)
            },
            error("currentCommunicationPoint"),
        ),
        a(
            "fmi3DoStep",
            "negative step",
            STEP,
            |_, s| {
                let (mut a, mut b, mut d, mut t) = (9u8, 9u8, 9u8, f64::NAN);
                Some(unsafe {
                    fmi3DoStep(s.c, 0.0, -0.01, fmi3True, &mut a, &mut b, &mut d, &mut t)
                })
            },
            error("step size"),
        ),
        a(
            "fmi3DoStep",
            "past the stop time",
            INST,
            |_, s| {
                s.init(0.0, Some(0.05));
                let (mut a, mut b, mut d, mut x) = (9u8, 9u8, 9u8, f64::NAN);
                let status =
                    unsafe { fmi3DoStep(s.c, 0.0, 0.1, fmi3True, &mut a, &mut b, &mut d, &mut x) };
                assert_eq!(x, 0.0, "lastSuccessfulTime: where the instance stayed");
                assert_eq!(s.state(), STEP);
                Some(status)
            },
            error("stop time"),
        ),
        a(
            "fmi3EnterInitializationMode",
            "stop before start",
            INST,
            |_, s| Some(unsafe { fmi3EnterInitializationMode(s.c, 0, 0.0, 1.0, fmi3True, 0.5) }),
            error("stop"),
        ),
        a(
            "fmi3SetDebugLogging",
            "unknown category",
            STEP,
            |_, s| {
                let cats = [c"logNothing".as_ptr()];
                Some(unsafe { fmi3SetDebugLogging(s.c, fmi3True, 1, cats.as_ptr()) })
            },
            error("logNothing"),
        ),
        a(
            "fmi3SetDebugLogging",
            "null category",
            STEP,
            |_, s| {
                let cats = [std::ptr::null()];
                Some(unsafe { fmi3SetDebugLogging(s.c, fmi3True, 1, cats.as_ptr()) })
            },
            error("NULL"),
        ),
        a(
            "fmi3SetFMUState",
            "null state",
            STEP,
            |_, s| Some(unsafe { fmi3SetFMUState(s.c, std::ptr::null_mut()) }),
            error("FMUState"),
        ),
        a(
            "fmi3SetFMUState",
            "foreign state",
            STEP,
            |_, s| {
                let mut junk = [0u64; 8];
                Some(unsafe { fmi3SetFMUState(s.c, junk.as_mut_ptr().cast()) })
            },
            error("not a state"),
        ),
        a(
            "fmi3SerializeFMUState",
            "buffer too small",
            STEP,
            |ctx, s| {
                let mut bytes = vec![0u8; 8];
                Some(unsafe { fmi3SerializeFMUState(s.c, ctx.state, bytes.as_mut_ptr(), 8) })
            },
            error("too small"),
        ),
        a(
            "fmi3DeserializeFMUState",
            "corrupt bytes",
            STEP,
            |ctx, s| {
                let mut bytes = ctx.bytes.clone();
                let k = bytes.len() / 2;
                bytes[k] ^= 1;
                let mut st: fmi3FMUState = std::ptr::null_mut();
                let status =
                    unsafe { fmi3DeserializeFMUState(s.c, bytes.as_ptr(), bytes.len(), &mut st) };
                assert!(st.is_null());
                Some(status)
            },
            error(""),
        ),
        a(
            "fmi3DeserializeFMUState",
            "null state pointer",
            STEP,
            |ctx, s| {
                let (p, n) = (ctx.bytes.as_ptr(), ctx.bytes.len());
                Some(unsafe { fmi3DeserializeFMUState(s.c, p, n, std::ptr::null_mut()) })
            },
            error("NULL"),
        ),
        a(
            "fmi3GetFMUState",
            "null state pointer",
            INIT,
            |_, s| Some(unsafe { fmi3GetFMUState(s.c, std::ptr::null_mut()) }),
            error("NULL"),
        ),
        a(
            "fmi3InstantiateCoSimulation",
            "wrong token",
            INST,
            |_, _| {
                instantiate(Some("x"), "{00000000-0000-0000-0000-000000000000}", 0, 0);
                None
            },
            crate::functions::DONE,
        ),
        a(
            "fmi3InstantiateCoSimulation",
            "null name",
            INST,
            |_, _| {
                instantiate(None, token(), 0, 0);
                None
            },
            crate::functions::DONE,
        ),
        a(
            "fmi3InstantiateCoSimulation",
            "empty name",
            INST,
            |_, _| {
                instantiate(Some(""), token(), 0, 0);
                None
            },
            crate::functions::DONE,
        ),
        a(
            "fmi3InstantiateCoSimulation",
            "eventModeUsed",
            INST,
            |_, _| {
                instantiate(Some("x"), token(), 1, 0);
                None
            },
            crate::functions::DONE,
        ),
        a(
            "fmi3InstantiateCoSimulation",
            "required intermediate variables",
            INST,
            |_, _| {
                instantiate(Some("x"), token(), 0, 1);
                None
            },
            crate::functions::DONE,
        ),
        a(
            "fmi3InstantiateCoSimulation",
            "no logger",
            INST,
            |_, _| {
                let token = CString::new(token()).unwrap();
                let c = unsafe {
                    fmi3InstantiateCoSimulation(
                        c"quiet".as_ptr(),
                        token.as_ptr(),
                        std::ptr::null(),
                        0,
                        1,
                        0,
                        1,
                        std::ptr::null(),
                        0,
                        std::ptr::null_mut(),
                        None,
                        None,
                    )
                };
                assert!(!c.is_null(), "a logger is optional");
                let mut v = [0.0];
                // Failing calls have nobody to tell, and do not crash.
                assert_eq!(
                    unsafe { fmi3GetFloat64(c, &F64, 1, v.as_mut_ptr(), 1) },
                    fmi3Error
                );
                unsafe { fmi3FreeInstance(c) };
                None
            },
            crate::functions::DONE,
        ),
        me(
            "fmi3InstantiateModelExchange",
            "wrong token",
            INST,
            |_, _| {
                instantiate_me(
                    Some("x"),
                    "{00000000-0000-0000-0000-000000000000}",
                    "instantiationToken",
                );
                None
            },
            crate::functions::DONE,
        ),
        me(
            "fmi3InstantiateModelExchange",
            "null name",
            INST,
            |_, _| {
                instantiate_me(None, token(), "instanceName");
                None
            },
            crate::functions::DONE,
        ),
        me(
            "fmi3InstantiateModelExchange",
            "the Co-Simulation archive's FMI 2.0 GUID as token",
            INST,
            |_, _| {
                instantiate_me(
                    Some("x"),
                    escooter::fmi2::model_description::guid(),
                    "instantiationToken",
                );
                None
            },
            crate::functions::DONE,
        ),
        me(
            "fmi3UpdateDiscreteStates",
            "discreteStatesNeedUpdate NULL",
            EVENT,
            |_, s| Some(update_without(0, s)),
            error("NULL"),
        ),
        me(
            "fmi3UpdateDiscreteStates",
            "terminateSimulation NULL",
            EVENT,
            |_, s| Some(update_without(1, s)),
            error("NULL"),
        ),
        me(
            "fmi3UpdateDiscreteStates",
            "nominalsOfContinuousStatesChanged NULL",
            EVENT,
            |_, s| Some(update_without(2, s)),
            error("NULL"),
        ),
        me(
            "fmi3UpdateDiscreteStates",
            "valuesOfContinuousStatesChanged NULL",
            EVENT,
            |_, s| Some(update_without(3, s)),
            error("NULL"),
        ),
        me(
            "fmi3UpdateDiscreteStates",
            "nextEventTimeDefined NULL",
            EVENT,
            |_, s| Some(update_without(4, s)),
            error("NULL"),
        ),
        me(
            "fmi3UpdateDiscreteStates",
            "nextEventTime NULL",
            EVENT,
            |_, s| Some(update_without(5, s)),
            error("NULL"),
        ),
        me(
            "fmi3UpdateDiscreteStates",
            "nextEventTime misaligned",
            EVENT,
            |_, s| Some(update_without(6, s)),
            error("aligned"),
        ),
        me(
            "fmi3CompletedIntegratorStep",
            "enterEventMode NULL",
            CONT,
            |_, s| {
                let mut t = 7u8;
                let status = unsafe {
                    fmi3CompletedIntegratorStep(s.c, fmi3True, std::ptr::null_mut(), &mut t)
                };
                assert_eq!(t, 7, "nothing written");
                Some(status)
            },
            error("NULL"),
        ),
        me(
            "fmi3CompletedIntegratorStep",
            "terminateSimulation NULL",
            CONT,
            |_, s| {
                let mut e = 7u8;
                let status = unsafe {
                    fmi3CompletedIntegratorStep(s.c, fmi3True, &mut e, std::ptr::null_mut())
                };
                assert_eq!(e, 7, "nothing written");
                Some(status)
            },
            error("NULL"),
        ),
        me(
            "fmi3SetTime",
            "time NaN",
            CONT,
            |_, s| Some(unsafe { fmi3SetTime(s.c, f64::NAN) }),
            error("not finite"),
        ),
        me(
            "fmi3SetTime",
            "time +inf",
            CONT,
            |_, s| Some(unsafe { fmi3SetTime(s.c, f64::INFINITY) }),
            error("not finite"),
        ),
        me(
            "fmi3SetContinuousStates",
            "states NULL",
            CONT,
            |_, s| Some(unsafe { fmi3SetContinuousStates(s.c, std::ptr::null(), NX) }),
            error("NULL"),
        ),
        me(
            "fmi3SetContinuousStates",
            "one state too few",
            CONT,
            |_, s| Some(unsafe { fmi3SetContinuousStates(s.c, [0.0; NX].as_ptr(), NX - 1) }),
            error("announced"),
        ),
        me(
            "fmi3SetContinuousStates",
            "a NaN state",
            CONT,
            |_, s| {
                let mut x = [f64::NAN; NX];
                assert_eq!(
                    unsafe { fmi3GetContinuousStates(s.c, x.as_mut_ptr(), NX) },
                    fmi3OK
                );
                let before = x;
                x[4] = f64::NAN;
                let status = unsafe { fmi3SetContinuousStates(s.c, x.as_ptr(), NX) };
                let mut after = [f64::NAN; NX];
                unsafe { fmi3GetContinuousStates(s.c, after.as_mut_ptr(), NX) };
                assert_eq!(after, before, "a refused state changes nothing");
                Some(status)
            },
            error("not finite"),
        ),
        me(
            "fmi3GetContinuousStateDerivatives",
            "derivatives NULL",
            EVENT,
            |_, s| {
                Some(unsafe { fmi3GetContinuousStateDerivatives(s.c, std::ptr::null_mut(), NX) })
            },
            error("NULL"),
        ),
        me(
            "fmi3GetContinuousStateDerivatives",
            "nContinuousStates usize::MAX",
            CONT,
            |_, s| Some(unsafe { fmi3GetContinuousStateDerivatives(s.c, [0.0].as_mut_ptr(), BIG) }),
            error("announced"),
        ),
        me(
            "fmi3GetContinuousStateDerivatives",
            "misaligned",
            INIT,
            |_, s| Some(unsafe { fmi3GetContinuousStateDerivatives(s.c, misaligned(), NX) }),
            error("aligned"),
        ),
        me(
            "fmi3GetContinuousStates",
            "nContinuousStates 0",
            CONT,
            |_, s| Some(unsafe { fmi3GetContinuousStates(s.c, std::ptr::null_mut(), 0) }),
            error("announced"),
        ),
        me(
            "fmi3GetNominalsOfContinuousStates",
            "nominals NULL",
            EVENT,
            |_, s| {
                Some(unsafe { fmi3GetNominalsOfContinuousStates(s.c, std::ptr::null_mut(), NX) })
            },
            error("NULL"),
        ),
        me(
            "fmi3GetEventIndicators",
            "three asked",
            CONT,
            |_, s| Some(unsafe { fmi3GetEventIndicators(s.c, [0.0; 3].as_mut_ptr(), 3) }),
            error("announced"),
        ),
        me(
            "fmi3GetEventIndicators",
            "indicators NULL",
            INIT,
            |_, s| Some(unsafe { fmi3GetEventIndicators(s.c, std::ptr::null_mut(), NZ) }),
            error("NULL"),
        ),
        me(
            "fmi3GetNumberOfContinuousStates",
            "count NULL",
            INST,
            |_, s| Some(unsafe { fmi3GetNumberOfContinuousStates(s.c, std::ptr::null_mut()) }),
            error("NULL"),
        ),
        me(
            "fmi3GetNumberOfEventIndicators",
            "count misaligned",
            EVENT,
            |_, s| Some(unsafe { fmi3GetNumberOfEventIndicators(s.c, misaligned()) }),
            error("aligned"),
        ),
        me(
            "fmi3GetDirectionalDerivative",
            "nSeed differs from nKnowns",
            EVENT,
            |_, s| {
                let unknowns = [vr("der(body.vz)")];
                let knowns = [vr("speed")];
                let mut out = [0.0];
                Some(unsafe {
                    fmi3GetDirectionalDerivative(
                        s.c,
                        unknowns.as_ptr(),
                        1,
                        knowns.as_ptr(),
                        1,
                        [1.0, 2.0].as_ptr(),
                        2,
                        out.as_mut_ptr(),
                        1,
                    )
                })
            },
            error("nSeed"),
        ),
        me(
            "fmi3GetDirectionalDerivative",
            "nSensitivity differs from nUnknowns",
            CONT,
            |_, s| {
                let unknowns = [vr("der(body.vz)")];
                let knowns = [vr("speed")];
                let mut out = [0.0; 2];
                Some(unsafe {
                    fmi3GetDirectionalDerivative(
                        s.c,
                        unknowns.as_ptr(),
                        1,
                        knowns.as_ptr(),
                        1,
                        [1.0].as_ptr(),
                        1,
                        out.as_mut_ptr(),
                        2,
                    )
                })
            },
            error("nSensitivity"),
        ),
        me(
            "fmi3GetDirectionalDerivative",
            "an output as unknown",
            EVENT,
            |_, s| {
                let mut out = [0.0];
                Some(unsafe {
                    fmi3GetDirectionalDerivative(
                        s.c,
                        &vr("feet.a_z"),
                        1,
                        &vr("speed"),
                        1,
                        [1.0].as_ptr(),
                        1,
                        out.as_mut_ptr(),
                        1,
                    )
                })
            },
            error("no state derivative"),
        ),
        me(
            "fmi3GetDirectionalDerivative",
            "a parameter as known",
            TERM,
            |_, s| {
                let mut out = [0.0];
                Some(unsafe {
                    fmi3GetDirectionalDerivative(
                        s.c,
                        &vr("der(body.vz)"),
                        1,
                        &vr("tire.k"),
                        1,
                        [1.0].as_ptr(),
                        1,
                        out.as_mut_ptr(),
                        1,
                    )
                })
            },
            error("neither"),
        ),
        me(
            "fmi3GetDirectionalDerivative",
            "NULL arrays of length 1",
            CONT,
            |_, s| {
                Some(unsafe {
                    fmi3GetDirectionalDerivative(
                        s.c,
                        std::ptr::null(),
                        1,
                        std::ptr::null(),
                        1,
                        std::ptr::null(),
                        1,
                        std::ptr::null_mut(),
                        1,
                    )
                })
            },
            error("NULL"),
        ),
        me(
            "fmi3GetDirectionalDerivative",
            "nothing asked",
            CONT,
            |_, s| {
                Some(unsafe {
                    fmi3GetDirectionalDerivative(
                        s.c,
                        std::ptr::null(),
                        0,
                        std::ptr::null(),
                        0,
                        std::ptr::null(),
                        0,
                        std::ptr::null_mut(),
                        0,
                    )
                })
            },
            OK,
        ),
        me(
            "fmi3GetAdjointDerivative",
            "nSeed differs from nUnknowns",
            EVENT,
            |_, s| {
                let unknowns = [vr("der(body.vz)"), vr("der(body.pitch_rate)")];
                let mut out = [0.0];
                Some(unsafe {
                    fmi3GetAdjointDerivative(
                        s.c,
                        unknowns.as_ptr(),
                        2,
                        &vr("speed"),
                        1,
                        [1.0].as_ptr(),
                        1,
                        out.as_mut_ptr(),
                        1,
                    )
                })
            },
            error("nSeed"),
        ),
        me(
            "fmi3GetAdjointDerivative",
            "an unknown state as known, output untouched",
            CONT,
            |_, s| {
                let knowns = [vr("speed"), 9999];
                let mut out = [7.0; 2];
                let status = unsafe {
                    fmi3GetAdjointDerivative(
                        s.c,
                        &vr("der(body.vz)"),
                        1,
                        knowns.as_ptr(),
                        2,
                        [1.0].as_ptr(),
                        1,
                        out.as_mut_ptr(),
                        2,
                    )
                };
                assert_eq!(out, [7.0; 2], "a refused call writes nothing");
                Some(status)
            },
            error("9999"),
        ),
        me(
            "fmi3SetFloat64",
            "speed NaN in Continuous-Time Mode",
            CONT,
            |_, s| Some(unsafe { fmi3SetFloat64(s.c, &vr("speed"), 1, &f64::NAN, 1) }),
            discard("speed"),
        ),
        me(
            "fmi3SetFloat64",
            "a fixed parameter in Continuous-Time Mode",
            CONT,
            |_, s| Some(unsafe { fmi3SetFloat64(s.c, &vr("tire.k"), 1, &2e5, 1) }),
            error("fixed parameter"),
        ),
        me(
            "fmi3SetFloat64",
            "time in Continuous-Time Mode",
            CONT,
            |_, s| Some(unsafe { fmi3SetFloat64(s.c, &0, 1, &1.0, 1) }),
            error("fmi3SetTime"),
        ),
        me(
            "fmi3SetFloat64",
            "an event indicator",
            EVENT,
            |_, s| Some(unsafe { fmi3SetFloat64(s.c, &vr("tire.front_indicator"), 1, &1.0, 1) }),
            error("cannot be set"),
        ),
        me(
            "fmi3GetFloat64",
            "a state derivative in Initialization Mode",
            INIT,
            |_, s| {
                let mut v = [f64::NAN];
                let status =
                    unsafe { fmi3GetFloat64(s.c, &vr("der(distance)"), 1, v.as_mut_ptr(), 1) };
                assert_eq!(v[0], 20.0 / 3.6, "the default speed");
                Some(status)
            },
            OK,
        ),
    ]
}
