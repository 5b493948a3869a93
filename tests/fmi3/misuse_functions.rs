//! Every FMI 3.0 function with one well-formed call, so that a case can vary just the state
//! or just the instance pointer; and the standard's table of where each is legal.

use std::ffi::c_void;

use crate::fmi3_common::*;
use escooter::fmi3::ffi::*;
use escooter::fmi3::scooter::token;
use escooter::fmi3::state_machine::{Call, Interface, State};

/// What a well-formed call should give where the state allows it: a status and, unless OK,
/// a word of the logged reason.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Expect {
    pub status: Option<fmi3Status>,
    pub reason: &'static str,
}

pub const OK: Expect = Expect {
    status: Some(fmi3OK),
    reason: "",
};
/// Functions returning void or a pointer: checked inside the call.
pub const DONE: Expect = Expect {
    status: None,
    reason: "",
};
pub const fn error(reason: &'static str) -> Expect {
    Expect {
        status: Some(fmi3Error),
        reason,
    }
}

/// An FMU state and its bytes, made by a second instance so that they exist whatever the
/// state of the one under test.
pub struct Ctx {
    pub helper: Slave3,
    pub state: fmi3FMUState,
    pub bytes: Vec<u8>,
}

impl Ctx {
    pub fn new() -> Ctx {
        let helper = Slave3::in_state(State::StepComplete);
        let mut state: fmi3FMUState = std::ptr::null_mut();
        assert_eq!(unsafe { fmi3GetFMUState(helper.c, &mut state) }, fmi3OK);
        let mut size = 0;
        assert_eq!(
            unsafe { fmi3SerializedFMUStateSize(helper.c, state, &mut size) },
            fmi3OK
        );
        let mut bytes = vec![0u8; size];
        assert_eq!(
            unsafe { fmi3SerializeFMUState(helper.c, state, bytes.as_mut_ptr(), size) },
            fmi3OK
        );
        Ctx {
            helper,
            state,
            bytes,
        }
    }

    /// Frees a state some call handed out.
    pub fn release(&self, mut state: fmi3FMUState) {
        if !state.is_null() {
            assert_eq!(
                unsafe { fmi3FreeFMUState(self.helper.c, &mut state) },
                fmi3OK
            );
        }
    }
}

impl Drop for Ctx {
    fn drop(&mut self) {
        self.release(self.state);
    }
}

/// One exported function.
pub struct Function {
    pub name: &'static str,
    /// The row of the FMU's own state table the function goes through (None: no instance).
    pub call: Option<Call>,
    /// A well-formed call on instance `c` (None for functions without a status).
    pub exemplar: fn(&mut Ctx, fmi3Instance) -> Option<fmi3Status>,
    /// Its result where the state allows it.
    pub legal: fn(State) -> Expect,
    /// The call frees the instance.
    pub frees: bool,
}

const fn f(
    name: &'static str,
    call: Option<Call>,
    exemplar: fn(&mut Ctx, fmi3Instance) -> Option<fmi3Status>,
    legal: fn(State) -> Expect,
) -> Function {
    Function {
        name,
        call,
        exemplar,
        legal,
        frees: false,
    }
}

fn ok(_: State) -> Expect {
    OK
}
fn done(_: State) -> Expect {
    DONE
}
fn unsupported(_: State) -> Expect {
    error("not supported")
}
fn no_variable(_: State) -> Expect {
    error("this FMU has no")
}
fn not_string(_: State) -> Expect {
    error("not a String")
}
/// Setting a fixed parameter is only legal until the end of initialisation.
fn fixed(state: State) -> Expect {
    if matches!(state, State::StepComplete | State::EventMode) {
        error("fixed parameter")
    } else {
        OK
    }
}

fn instantiate_checked(_: &mut Ctx, _: fmi3Instance) -> Option<fmi3Status> {
    let s = Slave3::new();
    assert!(!s.c.is_null());
    None
}

fn instantiate_me_checked(_: &mut Ctx, _: fmi3Instance) -> Option<fmi3Status> {
    let s = Slave3::of(Interface::ModelExchange);
    assert!(!s.c.is_null());
    assert_eq!(s.interface(), Interface::ModelExchange);
    None
}

/// A Scheduled Execution instantiation: NULL, with the reason logged.
fn refused_instantiation() {
    let log = Box::new(Log::default());
    let env = &*log as *const Log as *mut c_void;
    let token = std::ffi::CString::new(token()).unwrap();
    let c = unsafe {
        fmi3InstantiateScheduledExecution(
            c"se".as_ptr(),
            token.as_ptr(),
            std::ptr::null(),
            0,
            1,
            env,
            Some(record),
            None,
            None,
            None,
        )
    };
    assert!(c.is_null());
    let messages = log.messages.lock().unwrap();
    assert!(
        messages
            .iter()
            .any(|m| m.0 == fmi3Error && m.2.contains("Co-Simulation and Model Exchange only")),
        "{messages:?}"
    );
}

/// The numbers of continuous states and event indicators.
pub const NX: usize = escooter::model::continuous::STATES;
pub const NZ: usize = 2;

const F64: u32 = 500; // feet.a_z
const SPEED: u32 = 2;
const DER_BODY_VZ: u32 = 703;

pub static FUNCTIONS: &[Function] = &[
    f(
        "fmi3GetVersion",
        None,
        |_, _| {
            let v = unsafe { std::ffi::CStr::from_ptr(fmi3GetVersion()) };
            assert_eq!(v.to_str().unwrap(), "3.0");
            None
        },
        done,
    ),
    f(
        "fmi3SetDebugLogging",
        Some(Call::SetDebugLogging),
        |_, c| {
            let cats = [c"logEvents".as_ptr()];
            Some(unsafe { fmi3SetDebugLogging(c, fmi3True, 1, cats.as_ptr()) })
        },
        ok,
    ),
    f(
        "fmi3InstantiateModelExchange",
        None,
        instantiate_me_checked,
        done,
    ),
    f(
        "fmi3InstantiateCoSimulation",
        None,
        instantiate_checked,
        done,
    ),
    f(
        "fmi3InstantiateScheduledExecution",
        None,
        |_, _| {
            refused_instantiation();
            None
        },
        done,
    ),
    Function {
        frees: true,
        ..f(
            "fmi3FreeInstance",
            Some(Call::FreeInstance),
            |_, c| {
                unsafe { fmi3FreeInstance(c) };
                None
            },
            done,
        )
    },
    f(
        "fmi3EnterInitializationMode",
        Some(Call::EnterInitializationMode),
        |_, c| Some(unsafe { fmi3EnterInitializationMode(c, fmi3False, 0.0, 0.0, fmi3False, 0.0) }),
        ok,
    ),
    f(
        "fmi3ExitInitializationMode",
        Some(Call::ExitInitializationMode),
        |_, c| Some(unsafe { fmi3ExitInitializationMode(c) }),
        ok,
    ),
    f(
        "fmi3EnterEventMode",
        Some(Call::EnterEventMode),
        |_, c| Some(unsafe { fmi3EnterEventMode(c) }),
        ok,
    ),
    f(
        "fmi3Terminate",
        Some(Call::Terminate),
        |_, c| Some(unsafe { fmi3Terminate(c) }),
        ok,
    ),
    f(
        "fmi3Reset",
        Some(Call::Reset),
        |_, c| Some(unsafe { fmi3Reset(c) }),
        ok,
    ),
    f(
        "fmi3GetFloat32",
        Some(Call::Get),
        |_, c| {
            let mut v = [0f32];
            Some(unsafe { fmi3GetFloat32(c, &F64, 1, v.as_mut_ptr(), 1) })
        },
        no_variable,
    ),
    f(
        "fmi3GetFloat64",
        Some(Call::Get),
        |_, c| {
            let mut v = [0f64];
            Some(unsafe { fmi3GetFloat64(c, &F64, 1, v.as_mut_ptr(), 1) })
        },
        ok,
    ),
    f(
        "fmi3GetInt8",
        Some(Call::Get),
        |_, c| {
            let mut v = [0i8];
            Some(unsafe { fmi3GetInt8(c, &F64, 1, v.as_mut_ptr(), 1) })
        },
        no_variable,
    ),
    f(
        "fmi3GetUInt8",
        Some(Call::Get),
        |_, c| {
            let mut v = [0u8];
            Some(unsafe { fmi3GetUInt8(c, &F64, 1, v.as_mut_ptr(), 1) })
        },
        no_variable,
    ),
    f(
        "fmi3GetInt16",
        Some(Call::Get),
        |_, c| {
            let mut v = [0i16];
            Some(unsafe { fmi3GetInt16(c, &F64, 1, v.as_mut_ptr(), 1) })
        },
        no_variable,
    ),
    f(
        "fmi3GetUInt16",
        Some(Call::Get),
        |_, c| {
            let mut v = [0u16];
            Some(unsafe { fmi3GetUInt16(c, &F64, 1, v.as_mut_ptr(), 1) })
        },
        no_variable,
    ),
    f(
        "fmi3GetInt32",
        Some(Call::Get),
        |_, c| {
            let mut v = [0i32];
            Some(unsafe { fmi3GetInt32(c, &vr("road.seed"), 1, v.as_mut_ptr(), 1) })
        },
        ok,
    ),
    f(
        "fmi3GetUInt32",
        Some(Call::Get),
        |_, c| {
            let mut v = [0u32];
            Some(unsafe { fmi3GetUInt32(c, &F64, 1, v.as_mut_ptr(), 1) })
        },
        no_variable,
    ),
    f(
        "fmi3GetInt64",
        Some(Call::Get),
        |_, c| {
            let mut v = [0i64];
            Some(unsafe { fmi3GetInt64(c, &vr("road.amplitude"), 1, v.as_mut_ptr(), 1) })
        },
        ok,
    ),
    f(
        "fmi3GetUInt64",
        Some(Call::Get),
        |_, c| {
            let mut v = [0u64];
            Some(unsafe { fmi3GetUInt64(c, &F64, 1, v.as_mut_ptr(), 1) })
        },
        no_variable,
    ),
    f(
        "fmi3GetBoolean",
        Some(Call::Get),
        |_, c| {
            let mut v = [0u8];
            Some(unsafe { fmi3GetBoolean(c, &vr("tire.liftoff"), 1, v.as_mut_ptr(), 1) })
        },
        ok,
    ),
    f(
        "fmi3GetString",
        Some(Call::Get),
        |_, c| {
            let mut v = [std::ptr::null(); 1];
            Some(unsafe { fmi3GetString(c, &F64, 1, v.as_mut_ptr(), 1) })
        },
        not_string,
    ),
    f(
        "fmi3GetBinary",
        Some(Call::Get),
        |_, c| {
            let (mut sizes, mut v) = ([0usize], [std::ptr::null(); 1]);
            Some(unsafe { fmi3GetBinary(c, &F64, 1, sizes.as_mut_ptr(), v.as_mut_ptr(), 1) })
        },
        no_variable,
    ),
    f(
        "fmi3GetClock",
        Some(Call::Unsupported),
        |_, c| {
            let mut v = [0u8];
            Some(unsafe { fmi3GetClock(c, &F64, 1, v.as_mut_ptr()) })
        },
        unsupported,
    ),
    f(
        "fmi3SetFloat32",
        Some(Call::Set),
        |_, c| Some(unsafe { fmi3SetFloat32(c, &SPEED, 1, [5f32].as_ptr(), 1) }),
        no_variable,
    ),
    f(
        "fmi3SetFloat64",
        Some(Call::Set),
        |_, c| Some(unsafe { fmi3SetFloat64(c, &SPEED, 1, [5.0].as_ptr(), 1) }),
        ok,
    ),
    f(
        "fmi3SetInt8",
        Some(Call::SetDiscrete),
        |_, c| Some(unsafe { fmi3SetInt8(c, &SPEED, 1, [5i8].as_ptr(), 1) }),
        no_variable,
    ),
    f(
        "fmi3SetUInt8",
        Some(Call::SetDiscrete),
        |_, c| Some(unsafe { fmi3SetUInt8(c, &SPEED, 1, [5u8].as_ptr(), 1) }),
        no_variable,
    ),
    f(
        "fmi3SetInt16",
        Some(Call::SetDiscrete),
        |_, c| Some(unsafe { fmi3SetInt16(c, &SPEED, 1, [5i16].as_ptr(), 1) }),
        no_variable,
    ),
    f(
        "fmi3SetUInt16",
        Some(Call::SetDiscrete),
        |_, c| Some(unsafe { fmi3SetUInt16(c, &SPEED, 1, [5u16].as_ptr(), 1) }),
        no_variable,
    ),
    f(
        "fmi3SetInt32",
        Some(Call::SetDiscrete),
        |_, c| Some(unsafe { fmi3SetInt32(c, &vr("road.seed"), 1, [3].as_ptr(), 1) }),
        fixed,
    ),
    f(
        "fmi3SetUInt32",
        Some(Call::SetDiscrete),
        |_, c| Some(unsafe { fmi3SetUInt32(c, &SPEED, 1, [5u32].as_ptr(), 1) }),
        no_variable,
    ),
    f(
        "fmi3SetInt64",
        Some(Call::SetDiscrete),
        |_, c| Some(unsafe { fmi3SetInt64(c, &vr("road.amplitude"), 1, [2i64].as_ptr(), 1) }),
        fixed,
    ),
    f(
        "fmi3SetUInt64",
        Some(Call::SetDiscrete),
        |_, c| Some(unsafe { fmi3SetUInt64(c, &SPEED, 1, [5u64].as_ptr(), 1) }),
        no_variable,
    ),
    f(
        "fmi3SetBoolean",
        Some(Call::SetDiscrete),
        |_, c| Some(unsafe { fmi3SetBoolean(c, &vr("tire.liftoff"), 1, [1u8].as_ptr(), 1) }),
        fixed,
    ),
    f(
        "fmi3SetString",
        Some(Call::SetDiscrete),
        |_, c| Some(unsafe { fmi3SetString(c, &SPEED, 1, [c"x".as_ptr()].as_ptr(), 1) }),
        not_string,
    ),
    f(
        "fmi3SetBinary",
        Some(Call::SetDiscrete),
        |_, c| {
            let data = [1u8];
            let (sizes, v) = ([1usize], [data.as_ptr()]);
            Some(unsafe { fmi3SetBinary(c, &SPEED, 1, sizes.as_ptr(), v.as_ptr(), 1) })
        },
        no_variable,
    ),
    f(
        "fmi3SetClock",
        Some(Call::Unsupported),
        |_, c| Some(unsafe { fmi3SetClock(c, &SPEED, 1, [1u8].as_ptr()) }),
        unsupported,
    ),
    f(
        "fmi3GetNumberOfVariableDependencies",
        Some(Call::Unsupported),
        |_, c| {
            let mut n = 0;
            Some(unsafe { fmi3GetNumberOfVariableDependencies(c, F64, &mut n) })
        },
        unsupported,
    ),
    f(
        "fmi3GetVariableDependencies",
        Some(Call::Unsupported),
        |_, c| {
            let (mut e, mut i, mut ie, mut k) = ([0usize], [0u32], [0usize], [0]);
            Some(unsafe {
                fmi3GetVariableDependencies(
                    c,
                    F64,
                    e.as_mut_ptr(),
                    i.as_mut_ptr(),
                    ie.as_mut_ptr(),
                    k.as_mut_ptr(),
                    1,
                )
            })
        },
        unsupported,
    ),
    f(
        "fmi3GetFMUState",
        Some(Call::FmuState),
        |ctx, c| {
            let mut s: fmi3FMUState = std::ptr::null_mut();
            let status = unsafe { fmi3GetFMUState(c, &mut s) };
            ctx.release(s);
            Some(status)
        },
        ok,
    ),
    f(
        "fmi3SetFMUState",
        Some(Call::FmuState),
        |ctx, c| Some(unsafe { fmi3SetFMUState(c, ctx.state) }),
        ok,
    ),
    f(
        "fmi3FreeFMUState",
        Some(Call::FmuState),
        |ctx, c| {
            let status = unsafe { fmi3FreeFMUState(c, &mut ctx.state) };
            assert_eq!(status == fmi3OK, ctx.state.is_null());
            Some(status)
        },
        ok,
    ),
    f(
        "fmi3SerializedFMUStateSize",
        Some(Call::FmuState),
        |ctx, c| {
            let mut size = 0;
            let status = unsafe { fmi3SerializedFMUStateSize(c, ctx.state, &mut size) };
            if status == fmi3OK {
                assert_eq!(size, ctx.bytes.len());
            }
            Some(status)
        },
        ok,
    ),
    f(
        "fmi3SerializeFMUState",
        Some(Call::FmuState),
        |ctx, c| {
            let mut bytes = vec![0u8; ctx.bytes.len()];
            let status =
                unsafe { fmi3SerializeFMUState(c, ctx.state, bytes.as_mut_ptr(), bytes.len()) };
            if status == fmi3OK {
                assert_eq!(bytes, ctx.bytes);
            }
            Some(status)
        },
        ok,
    ),
    f(
        "fmi3DeserializeFMUState",
        Some(Call::FmuState),
        |ctx, c| {
            let mut s: fmi3FMUState = std::ptr::null_mut();
            let status =
                unsafe { fmi3DeserializeFMUState(c, ctx.bytes.as_ptr(), ctx.bytes.len(), &mut s) };
            ctx.release(s);
            Some(status)
        },
        ok,
    ),
    f(
        "fmi3GetDirectionalDerivative",
        Some(Call::Derivative),
        |_, c| {
            let (seed, mut out) = ([1.0], [f64::NAN]);
            let status = unsafe {
                fmi3GetDirectionalDerivative(
                    c,
                    &DER_BODY_VZ,
                    1,
                    &SPEED,
                    1,
                    seed.as_ptr(),
                    1,
                    out.as_mut_ptr(),
                    1,
                )
            };
            assert!(status != fmi3OK || out[0].is_finite());
            Some(status)
        },
        ok,
    ),
    f(
        "fmi3GetAdjointDerivative",
        Some(Call::Derivative),
        |_, c| {
            let (seed, mut out) = ([1.0], [f64::NAN]);
            let status = unsafe {
                fmi3GetAdjointDerivative(
                    c,
                    &DER_BODY_VZ,
                    1,
                    &SPEED,
                    1,
                    seed.as_ptr(),
                    1,
                    out.as_mut_ptr(),
                    1,
                )
            };
            assert!(status != fmi3OK || out[0].is_finite());
            Some(status)
        },
        ok,
    ),
    f(
        "fmi3EnterConfigurationMode",
        Some(Call::Unsupported),
        |_, c| Some(unsafe { fmi3EnterConfigurationMode(c) }),
        unsupported,
    ),
    f(
        "fmi3ExitConfigurationMode",
        Some(Call::ExitConfigurationMode),
        |_, c| Some(unsafe { fmi3ExitConfigurationMode(c) }),
        ok,
    ),
    f(
        "fmi3GetIntervalDecimal",
        Some(Call::Unsupported),
        |_, c| {
            let (mut i, mut q) = ([0.0], [0]);
            Some(unsafe { fmi3GetIntervalDecimal(c, &F64, 1, i.as_mut_ptr(), q.as_mut_ptr()) })
        },
        unsupported,
    ),
    f(
        "fmi3GetIntervalFraction",
        Some(Call::Unsupported),
        |_, c| {
            let (mut a, mut b, mut q) = ([0u64], [0u64], [0]);
            Some(unsafe {
                fmi3GetIntervalFraction(c, &F64, 1, a.as_mut_ptr(), b.as_mut_ptr(), q.as_mut_ptr())
            })
        },
        unsupported,
    ),
    f(
        "fmi3GetShiftDecimal",
        Some(Call::Unsupported),
        |_, c| {
            let mut s = [0.0];
            Some(unsafe { fmi3GetShiftDecimal(c, &F64, 1, s.as_mut_ptr()) })
        },
        unsupported,
    ),
    f(
        "fmi3GetShiftFraction",
        Some(Call::Unsupported),
        |_, c| {
            let (mut a, mut b) = ([0u64], [0u64]);
            Some(unsafe { fmi3GetShiftFraction(c, &F64, 1, a.as_mut_ptr(), b.as_mut_ptr()) })
        },
        unsupported,
    ),
    f(
        "fmi3SetIntervalDecimal",
        Some(Call::Unsupported),
        |_, c| Some(unsafe { fmi3SetIntervalDecimal(c, &F64, 1, [1.0].as_ptr()) }),
        unsupported,
    ),
    f(
        "fmi3SetIntervalFraction",
        Some(Call::Unsupported),
        |_, c| {
            Some(unsafe { fmi3SetIntervalFraction(c, &F64, 1, [1u64].as_ptr(), [1u64].as_ptr()) })
        },
        unsupported,
    ),
    f(
        "fmi3SetShiftDecimal",
        Some(Call::Unsupported),
        |_, c| Some(unsafe { fmi3SetShiftDecimal(c, &F64, 1, [1.0].as_ptr()) }),
        unsupported,
    ),
    f(
        "fmi3SetShiftFraction",
        Some(Call::Unsupported),
        |_, c| Some(unsafe { fmi3SetShiftFraction(c, &F64, 1, [1u64].as_ptr(), [1u64].as_ptr()) }),
        unsupported,
    ),
    f(
        "fmi3EvaluateDiscreteStates",
        Some(Call::Unsupported),
        |_, c| Some(unsafe { fmi3EvaluateDiscreteStates(c) }),
        unsupported,
    ),
    f(
        "fmi3UpdateDiscreteStates",
        Some(Call::UpdateDiscreteStates),
        |_, c| {
            let (mut a, mut b, mut d, mut e, mut g, mut t) = (9u8, 9u8, 9u8, 9u8, 9u8, f64::NAN);
            let status = unsafe {
                fmi3UpdateDiscreteStates(c, &mut a, &mut b, &mut d, &mut e, &mut g, &mut t)
            };
            if status == fmi3OK {
                // At the start: no update needed, no jump, the sample clock's first tick next.
                assert_eq!((a, b, d, e, g), (0, 0, 0, 0, 1));
                assert!(t.is_finite() && t > 0.0, "nextEventTime {t}");
            }
            Some(status)
        },
        ok,
    ),
    f(
        "fmi3EnterContinuousTimeMode",
        Some(Call::EnterContinuousTimeMode),
        |_, c| Some(unsafe { fmi3EnterContinuousTimeMode(c) }),
        ok,
    ),
    f(
        "fmi3CompletedIntegratorStep",
        Some(Call::CompletedIntegratorStep),
        |_, c| {
            let (mut a, mut b) = (9u8, 9u8);
            let status = unsafe { fmi3CompletedIntegratorStep(c, fmi3True, &mut a, &mut b) };
            if status == fmi3OK {
                assert_eq!((a, b), (0, 0));
            }
            Some(status)
        },
        ok,
    ),
    f(
        "fmi3SetTime",
        Some(Call::SetTime),
        |_, c| Some(unsafe { fmi3SetTime(c, 0.0) }),
        ok,
    ),
    f(
        "fmi3SetContinuousStates",
        Some(Call::SetContinuousStates),
        |_, c| Some(unsafe { fmi3SetContinuousStates(c, [0.0; NX].as_ptr(), NX) }),
        ok,
    ),
    f(
        "fmi3GetContinuousStateDerivatives",
        Some(Call::GetContinuousStateDerivatives),
        |_, c| {
            let mut x = [f64::NAN; NX];
            let status = unsafe { fmi3GetContinuousStateDerivatives(c, x.as_mut_ptr(), NX) };
            assert!(status != fmi3OK || x.iter().all(|v| v.is_finite()));
            Some(status)
        },
        ok,
    ),
    f(
        "fmi3GetEventIndicators",
        Some(Call::GetEventIndicators),
        |_, c| {
            let mut z = [f64::NAN; NZ];
            let status = unsafe { fmi3GetEventIndicators(c, z.as_mut_ptr(), NZ) };
            assert!(
                status != fmi3OK || z.iter().all(|v| *v > 0.0),
                "both tyres down: {z:?}"
            );
            Some(status)
        },
        ok,
    ),
    f(
        "fmi3GetContinuousStates",
        Some(Call::GetContinuousStates),
        |_, c| {
            let mut x = [f64::NAN; NX];
            let status = unsafe { fmi3GetContinuousStates(c, x.as_mut_ptr(), NX) };
            assert!(status != fmi3OK || x.iter().all(|v| v.is_finite()));
            Some(status)
        },
        ok,
    ),
    f(
        "fmi3GetNominalsOfContinuousStates",
        Some(Call::GetNominals),
        |_, c| {
            let mut x = [f64::NAN; NX];
            let status = unsafe { fmi3GetNominalsOfContinuousStates(c, x.as_mut_ptr(), NX) };
            assert!(status != fmi3OK || x.iter().all(|v| *v > 0.0));
            Some(status)
        },
        ok,
    ),
    f(
        "fmi3GetNumberOfEventIndicators",
        Some(Call::GetNumber),
        |_, c| {
            let mut n = 99;
            let status = unsafe { fmi3GetNumberOfEventIndicators(c, &mut n) };
            assert!(status != fmi3OK || n == NZ);
            Some(status)
        },
        ok,
    ),
    f(
        "fmi3GetNumberOfContinuousStates",
        Some(Call::GetNumber),
        |_, c| {
            let mut n = 99;
            let status = unsafe { fmi3GetNumberOfContinuousStates(c, &mut n) };
            assert!(status != fmi3OK || n == NX);
            Some(status)
        },
        ok,
    ),
    f(
        "fmi3EnterStepMode",
        Some(Call::EnterStepMode),
        |_, c| Some(unsafe { fmi3EnterStepMode(c) }),
        ok,
    ),
    f(
        "fmi3GetOutputDerivatives",
        Some(Call::Unsupported),
        |_, c| {
            let mut v = [0.0];
            Some(unsafe { fmi3GetOutputDerivatives(c, &F64, 1, [1].as_ptr(), v.as_mut_ptr(), 1) })
        },
        unsupported,
    ),
    f(
        "fmi3DoStep",
        Some(Call::DoStep),
        |_, c| {
            let (mut a, mut b, mut d, mut t) = (9u8, 9u8, 9u8, f64::NAN);
            let status =
                unsafe { fmi3DoStep(c, 0.0, 0.01, fmi3True, &mut a, &mut b, &mut d, &mut t) };
            if status == fmi3OK {
                assert_eq!((a, b, d), (0, 0, 0));
                assert!((t - 0.01).abs() < 1e-12, "lastSuccessfulTime {t}");
            }
            Some(status)
        },
        ok,
    ),
    f(
        "fmi3ActivateModelPartition",
        Some(Call::Unsupported),
        |_, c| Some(unsafe { fmi3ActivateModelPartition(c, 0, 0.0) }),
        unsupported,
    ),
];
