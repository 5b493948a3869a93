//! Target `fmi3_call_sequence`: the input is a program of opcodes and arguments over the
//! exported FMI 3.0 API of one instance, Co-Simulation or Model Exchange (re-instantiated when
//! the program asks; the Model Exchange calls are in `fmi3_exchange`). Besides not crashing,
//! hanging or leaking, every call must return a valid status, a call the FMI 3.0 state
//! machine forbids for the instance's interface must return fmi3Error and change nothing, and
//! fmi3DoStep, fmi3UpdateDiscreteStates and fmi3CompletedIntegratorStep must set their output
//! arguments whenever they accept them.

use std::ffi::{c_char, c_void, CStr, CString};

use super::input::Input;
use escooter::fmi2::guard;
use escooter::fmi2::instance::Scooter;
use escooter::fmi2::variables::VARIABLES;
use escooter::fmi3::ffi::*;
use escooter::fmi3::scooter::token;
use escooter::fmi3::state_machine::{allowed_in, Call, Interface, State};

escooter::export_fmi3!(escooter::fmi2::instance::Scooter);

const SLOTS: usize = 4;
const CATEGORIES: [&CStr; 4] = [c"logAll", c"logEvents", c"logStatusError", c"nope"];

/// Reads every message the way a C master would.
unsafe extern "C" fn logger(
    _env: fmi3InstanceEnvironment,
    status: fmi3Status,
    category: fmi3String,
    message: fmi3String,
) {
    assert!(
        (fmi3OK..=fmi3Fatal).contains(&status),
        "log status {status}"
    );
    for s in [category, message] {
        assert!(!s.is_null());
        // SAFETY: the FMU passes NUL-terminated strings.
        let _ = unsafe { CStr::from_ptr(s as *const c_char) }
            .to_bytes()
            .len();
    }
}

pub(super) fn valid(status: fmi3Status) -> fmi3Status {
    assert!(
        [fmi3OK, fmi3Warning, fmi3Discard, fmi3Error].contains(&status),
        "status {status}"
    );
    status
}

pub(super) fn instantiate(token: &str, event_mode: u8) -> fmi3Instance {
    instantiate_of(Interface::CoSimulation, token, event_mode)
}

pub(super) fn instantiate_of(interface: Interface, token: &str, event_mode: u8) -> fmi3Instance {
    let t = CString::new(token).unwrap_or_default();
    let env = std::ptr::null_mut::<c_void>();
    let c = unsafe {
        match interface {
            Interface::CoSimulation => fmi3InstantiateCoSimulation(
                c"fuzz3".as_ptr(),
                t.as_ptr(),
                std::ptr::null(),
                0,
                1,
                event_mode,
                1,
                std::ptr::null(),
                0,
                env,
                Some(logger),
                None,
            ),
            Interface::ModelExchange => fmi3InstantiateModelExchange(
                c"fuzz3-me".as_ptr(),
                t.as_ptr(),
                std::ptr::null(),
                0,
                1,
                env,
                Some(logger),
            ),
        }
    };
    if !c.is_null() {
        let length = VARIABLES
            .iter()
            .find(|v| v.name == "road.length")
            .unwrap()
            .vr;
        assert_eq!(unsafe { fmi3SetFloat64(c, &length, 1, &10.0, 1) }, fmi3OK);
    }
    c
}

pub(super) fn state_of(c: fmi3Instance) -> State {
    unsafe { guard::instance::<Scooter>(c) }
        .expect("live")
        .state()
}

pub(super) fn interface_of(c: fmi3Instance) -> Interface {
    unsafe { guard::instance::<Scooter>(c) }
        .expect("live")
        .interface
}

/// True if `call` is legal for the instance `c` as it is now.
pub(super) fn allowed(call: Call, c: fmi3Instance) -> bool {
    allowed_in(call, interface_of(c), state_of(c))
}

fn time_of(c: fmi3Instance) -> f64 {
    unsafe { guard::instance::<Scooter>(c) }
        .expect("live")
        .time()
}

pub(super) struct Machine {
    pub(super) c: fmi3Instance,
    slots: [fmi3FMUState; SLOTS],
    saved: Vec<Vec<u8>>,
}

impl Machine {
    pub(super) fn vr(&self, input: &mut Input) -> u32 {
        let pick = input.u8() as usize;
        match VARIABLES.get(pick) {
            Some(v) => v.vr,
            None if pick < 200 => pick as u32 - VARIABLES.len() as u32,
            None => input.u32(),
        }
    }

    /// Value references, their count and the values' count: 0 with NULL, 1, 2, a mismatch,
    /// usize::MAX, or NULL with 1.
    fn vrs(&self, input: &mut Input) -> (Vec<u32>, usize, usize, bool) {
        let list = vec![self.vr(input), self.vr(input)];
        match input.below(6) {
            0 => (list, 0, 0, true),
            1 => (list, 1, 1, false),
            2 => (list, 2, 2, false),
            3 => (list, 1, 2, false),
            4 => (list, usize::MAX, usize::MAX, false),
            _ => (list, 1, 1, true),
        }
    }

    /// A call checked against the state machine: forbidden means fmi3Error and no change.
    pub(super) fn checked(&self, call: Call, body: impl FnOnce() -> fmi3Status) -> fmi3Status {
        let before = state_of(self.c);
        let legal = allowed(call, self.c);
        let status = valid(body());
        if !legal {
            assert_eq!(status, fmi3Error, "{call:?} in {before:?}");
            assert_eq!(
                state_of(self.c),
                before,
                "{call:?} in {before:?} changed the state"
            );
        }
        status
    }

    fn serialize(&self, s: fmi3FMUState) -> Option<Vec<u8>> {
        let mut size = 0;
        if valid(unsafe { fmi3SerializedFMUStateSize(self.c, s, &mut size) }) != fmi3OK {
            return None;
        }
        let mut bytes = vec![0u8; size];
        let status = unsafe { fmi3SerializeFMUState(self.c, s, bytes.as_mut_ptr(), size) };
        (valid(status) == fmi3OK).then_some(bytes)
    }

    fn step(&mut self, input: &mut Input) {
        let c = self.c;
        // Bytes below 224 keep the opcodes of Co-Simulation-only programs; the rest are the
        // Model Exchange calls.
        let byte = input.u8();
        if byte >= 224 {
            super::fmi3_exchange::step(self, byte - 224, input);
            return;
        }
        let op = byte % 24;
        match op {
            0 => {
                let (on, n, cat) = (input.u8(), input.below(3), input.below(CATEGORIES.len()));
                let cats = [CATEGORIES[cat].as_ptr(), CATEGORIES[0].as_ptr()];
                self.checked(Call::SetDebugLogging, || unsafe {
                    fmi3SetDebugLogging(c, on, n, cats.as_ptr())
                });
            }
            1 => {
                let (td, tol, start, sd, stop) = (
                    input.u8(),
                    input.f64(),
                    input.f64(),
                    input.u8(),
                    input.f64(),
                );
                self.checked(Call::EnterInitializationMode, || unsafe {
                    fmi3EnterInitializationMode(c, td, tol, start, sd, stop)
                });
            }
            2 => {
                self.checked(Call::ExitInitializationMode, || unsafe {
                    fmi3ExitInitializationMode(c)
                });
            }
            3 => {
                self.checked(Call::Terminate, || unsafe { fmi3Terminate(c) });
            }
            4 => {
                self.checked(Call::Reset, || unsafe { fmi3Reset(c) });
            }
            5..=9 => {
                let (vrs, n, nv, null) = self.vrs(input);
                let vr = if null { std::ptr::null() } else { vrs.as_ptr() };
                let (mut r, mut i, mut l, mut b) = ([0.0; 2], [0i32; 2], [0i64; 2], [0u8; 2]);
                let mut s = [std::ptr::null(); 2];
                self.checked(Call::Get, || unsafe {
                    match op {
                        5 => fmi3GetFloat64(c, vr, n, r.as_mut_ptr(), nv),
                        6 => fmi3GetInt32(c, vr, n, i.as_mut_ptr(), nv),
                        7 => fmi3GetInt64(c, vr, n, l.as_mut_ptr(), nv),
                        8 => fmi3GetBoolean(c, vr, n, b.as_mut_ptr(), nv),
                        _ => fmi3GetString(c, vr, n, s.as_mut_ptr(), nv),
                    }
                });
                assert!(b.iter().all(|&x| x <= 1), "a Boolean is 0 or 1");
            }
            10..=14 => {
                let (vrs, n, nv, null) = self.vrs(input);
                let vr = if null { std::ptr::null() } else { vrs.as_ptr() };
                let r = [input.f64(), input.f64()];
                let i = [input.i32(), input.i32()];
                let l = [i64::from(input.i32()) << input.below(40), 2];
                let b = [input.u8(), 1];
                let s = [c"x".as_ptr(); 2];
                let call = if op == 10 {
                    Call::Set
                } else {
                    Call::SetDiscrete
                };
                self.checked(call, || unsafe {
                    match op {
                        10 => fmi3SetFloat64(c, vr, n, r.as_ptr(), nv),
                        11 => fmi3SetInt32(c, vr, n, i.as_ptr(), nv),
                        12 => fmi3SetInt64(c, vr, n, l.as_ptr(), nv),
                        13 => fmi3SetBoolean(c, vr, n, b.as_ptr(), nv),
                        _ => fmi3SetString(c, vr, n, s.as_ptr(), nv),
                    }
                });
            }
            15 => {
                let k = input.below(SLOTS);
                let mut s = self.slots[k];
                let status = self.checked(Call::FmuState, || unsafe { fmi3GetFMUState(c, &mut s) });
                assert!(status != fmi3OK || !s.is_null());
                self.slots[k] = s;
            }
            16 => {
                let s = self.slots[input.below(SLOTS)];
                self.checked(Call::FmuState, || unsafe { fmi3SetFMUState(c, s) });
            }
            17 => {
                let k = input.below(SLOTS);
                let mut s = self.slots[k];
                if self.checked(Call::FmuState, || unsafe { fmi3FreeFMUState(c, &mut s) }) == fmi3OK
                {
                    assert!(s.is_null());
                    self.slots[k] = s;
                }
            }
            18 => {
                let s = self.slots[input.below(SLOTS)];
                if allowed(Call::FmuState, c) && !s.is_null() {
                    self.saved.extend(self.serialize(s));
                }
            }
            19 => {
                let k = input.below(SLOTS);
                if let Some(mut bytes) = self.saved.last().cloned() {
                    if input.u8() > 200 && !bytes.is_empty() {
                        let at = input.below(bytes.len());
                        bytes[at] ^= input.u8();
                    }
                    let mut s = self.slots[k];
                    let status = self.checked(Call::FmuState, || unsafe {
                        fmi3DeserializeFMUState(c, bytes.as_ptr(), bytes.len(), &mut s)
                    });
                    assert!(status != fmi3OK || !s.is_null());
                    self.slots[k] = s;
                }
            }
            20 => {
                let now = time_of(c);
                let current = if input.u8() < 200 { now } else { input.f64() };
                let mut h = input.f64();
                // A long ride is legal but slow: keep steps short unless they must be refused.
                if h.is_finite() && h > 0.1 && h < 1e12 {
                    h %= 0.1;
                }
                let (mut e, mut t, mut r, mut last) = (9u8, 9u8, 9u8, f64::NAN);
                let null = input.below(8);
                let (pe, pt, pr, pl) = (
                    if null == 0 {
                        std::ptr::null_mut()
                    } else {
                        &mut e as *mut u8
                    },
                    if null == 1 {
                        std::ptr::null_mut()
                    } else {
                        &mut t as *mut u8
                    },
                    if null == 2 {
                        std::ptr::null_mut()
                    } else {
                        &mut r as *mut u8
                    },
                    if null == 3 {
                        std::ptr::null_mut()
                    } else {
                        &mut last as *mut f64
                    },
                );
                let legal = allowed(Call::DoStep, c);
                let status = self.checked(Call::DoStep, || unsafe {
                    fmi3DoStep(c, current, h, 1, pe, pt, pr, pl)
                });
                if legal && null > 3 {
                    if status == fmi3OK {
                        assert_eq!(t, 0, "an accepted step never asks to terminate");
                    }
                    assert_eq!((e, r), (0, 0), "no event handling, no early return");
                    assert!(t <= 1);
                    assert_eq!(last, time_of(c), "lastSuccessfulTime");
                }
            }
            21 => {
                // The capabilities the FMU does not have: refused in every state of either
                // interface.
                let mut x = [0.0];
                let status = valid(unsafe {
                    match input.below(6) {
                        0 => fmi3EvaluateDiscreteStates(c),
                        1 => fmi3EnterStepMode(c),
                        2 => fmi3GetOutputDerivatives(c, &500, 1, &1, x.as_mut_ptr(), 1),
                        3 => fmi3GetClock(c, &500, 1, [0u8; 1].as_mut_ptr()),
                        4 => fmi3EnterConfigurationMode(c),
                        _ => fmi3GetFloat32(c, &500, 1, [0f32; 1].as_mut_ptr(), 1),
                    }
                });
                assert_eq!(status, fmi3Error);
            }
            22 => {
                // A fresh instance; states outlive the instance that made them.
                let t = if input.u8() < 250 {
                    token().to_string()
                } else {
                    "{bad}".into()
                };
                let fresh = instantiate(&t, u8::from(input.u8() > 250));
                if !fresh.is_null() {
                    unsafe { fmi3FreeInstance(self.c) };
                    self.c = fresh;
                }
            }
            _ => {
                // A bad instance: refused without touching the live one.
                let zeroed = [0u64; 64];
                let bad = match input.below(3) {
                    0 => std::ptr::null_mut(),
                    1 => zeroed.as_ptr() as fmi3Instance,
                    _ => (c as usize + 1) as fmi3Instance,
                };
                let before = state_of(c);
                let (mut e, mut t, mut r, mut last) = (0u8, 0u8, 0u8, 0.0);
                let step =
                    unsafe { fmi3DoStep(bad, 0.0, 0.1, 1, &mut e, &mut t, &mut r, &mut last) };
                assert_eq!(step, fmi3Error);
                assert_eq!(unsafe { fmi3Reset(bad) }, fmi3Error);
                unsafe { fmi3FreeInstance(bad) };
                assert_eq!(state_of(c), before);
            }
        }
    }
}

pub fn fmi3_call_sequence(data: &[u8]) {
    let mut input = Input::new(data);
    let mut m = Machine {
        c: instantiate(token(), 0),
        slots: [std::ptr::null_mut(); SLOTS],
        saved: Vec::new(),
    };
    assert!(!m.c.is_null());
    // Bounded: an input is at most a few hundred calls.
    for _ in 0..256 {
        if input.is_empty() {
            break;
        }
        m.step(&mut input);
    }
    // Everything made is freed, through a Co-Simulation instance (Model Exchange has no FMU
    // states): the sanitizer reports any leak.
    let keeper = instantiate(token(), 0);
    for mut s in m.slots {
        if !s.is_null() {
            assert_eq!(unsafe { fmi3FreeFMUState(keeper, &mut s) }, fmi3OK);
        }
    }
    unsafe { fmi3FreeInstance(keeper) };
    unsafe { fmi3FreeInstance(m.c) };
}
