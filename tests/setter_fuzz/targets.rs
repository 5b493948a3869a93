//! The four ways a master holds the scooter (FMI 2.0 and FMI 3.0, Co-Simulation and Model
//! Exchange) behind one interface of raw C calls, each instance with a logger that records
//! what it is told.

use std::ffi::{c_void, CString};

use crate::common::{callbacks, Log};
use crate::fmi3_common;
use escooter::fmi2::abi::*;
use escooter::fmi2::ffi::*;
use escooter::fmi2::model_description::guid;
use escooter::fmi3::ffi::*;
use escooter::fmi3::scooter::token;
use fmi3_common::*;

/// FMI 2.0 or FMI 3.0.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Dialect {
    Fmi2,
    Fmi3,
}

/// Co-Simulation or Model Exchange.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Face {
    Cs,
    Me,
}

/// Continuous states of Model Exchange.
pub const STATES: usize = escooter::model::continuous::STATES;

/// One live instance.
pub struct Target {
    pub dialect: Dialect,
    pub face: Face,
    c: *mut c_void,
    log2: Option<Box<Log>>,
    log3: Option<Box<fmi3_common::Log>>,
    _functions: Option<Box<fmi2CallbackFunctions>>,
    time: f64,
}

impl Target {
    /// A new instance with logging on; panics if instantiation fails.
    pub fn new(dialect: Dialect, face: Face) -> Target {
        let name = CString::new("fuzz").unwrap();
        let mut t = Target {
            dialect,
            face,
            c: std::ptr::null_mut(),
            log2: None,
            log3: None,
            _functions: None,
            time: 0.0,
        };
        match dialect {
            Dialect::Fmi2 => {
                let log = Box::new(Log::default());
                let functions = callbacks(&log);
                let g = CString::new(guid()).unwrap();
                let kind = match face {
                    Face::Cs => fmi2CoSimulation,
                    Face::Me => fmi2ModelExchange,
                };
                t.c = unsafe {
                    fmi2Instantiate(
                        name.as_ptr(),
                        kind,
                        g.as_ptr(),
                        std::ptr::null(),
                        &*functions,
                        fmi2False,
                        fmi2True,
                    )
                };
                t.log2 = Some(log);
                t._functions = Some(functions);
            }
            Dialect::Fmi3 => {
                let log = Box::new(fmi3_common::Log::default());
                let env = &*log as *const fmi3_common::Log as *mut c_void;
                let tok = CString::new(token()).unwrap();
                t.c = unsafe {
                    match face {
                        Face::Cs => fmi3InstantiateCoSimulation(
                            name.as_ptr(),
                            tok.as_ptr(),
                            std::ptr::null(),
                            fmi3False,
                            fmi3True,
                            fmi3False,
                            fmi3False,
                            std::ptr::null(),
                            0,
                            env,
                            Some(record),
                            None,
                        ),
                        Face::Me => fmi3InstantiateModelExchange(
                            name.as_ptr(),
                            tok.as_ptr(),
                            std::ptr::null(),
                            fmi3False,
                            fmi3True,
                            env,
                            Some(record),
                        ),
                    }
                };
                t.log3 = Some(log);
            }
        }
        assert!(!t.c.is_null(), "instantiate {dialect:?} {face:?}");
        t
    }

    /// Everything logged so far: (status, message).
    pub fn messages(&self) -> Vec<(i32, String)> {
        match (&self.log2, &self.log3) {
            (Some(l), _) => l
                .messages
                .lock()
                .unwrap()
                .iter()
                .map(|m| (m.0, m.2.clone()))
                .collect(),
            (_, Some(l)) => l
                .messages
                .lock()
                .unwrap()
                .iter()
                .map(|m| (m.0, m.2.clone()))
                .collect(),
            _ => Vec::new(),
        }
    }

    pub fn set_real(&self, vr: u32, x: f64) -> i32 {
        unsafe {
            match self.dialect {
                Dialect::Fmi2 => fmi2SetReal(self.c, &vr, 1, &x),
                Dialect::Fmi3 => fmi3SetFloat64(self.c, &vr, 1, &x, 1),
            }
        }
    }

    /// fmi2SetInteger, fmi3SetInt32 or (enumerations) fmi3SetInt64.
    pub fn set_integer(&self, vr: u32, x: i64, enumeration: bool) -> i32 {
        unsafe {
            match self.dialect {
                Dialect::Fmi2 => fmi2SetInteger(self.c, &vr, 1, &(x as i32)),
                Dialect::Fmi3 if enumeration => fmi3SetInt64(self.c, &vr, 1, &x, 1),
                Dialect::Fmi3 => fmi3SetInt32(self.c, &vr, 1, &(x as i32), 1),
            }
        }
    }

    /// `x` as fmi2Boolean, or its low byte as fmi3Boolean.
    pub fn set_boolean(&self, vr: u32, x: i32) -> i32 {
        unsafe {
            match self.dialect {
                Dialect::Fmi2 => fmi2SetBoolean(self.c, &vr, 1, &x),
                Dialect::Fmi3 => fmi3SetBoolean(self.c, &vr, 1, &(x as u8), 1),
            }
        }
    }

    /// fmi2SetRealInputDerivatives (FMI 2.0 Co-Simulation only).
    pub fn set_derivative(&self, vr: u32, x: f64) -> i32 {
        assert_eq!((self.dialect, self.face), (Dialect::Fmi2, Face::Cs));
        unsafe { fmi2SetRealInputDerivatives(self.c, &vr, 1, &1, &x) }
    }

    /// fmiXSetTime (Model Exchange).
    pub fn set_time(&mut self, t: f64) -> i32 {
        let s = unsafe {
            match self.dialect {
                Dialect::Fmi2 => fmi2SetTime(self.c, t),
                Dialect::Fmi3 => fmi3SetTime(self.c, t),
            }
        };
        if s == fmi2OK {
            self.time = t;
        }
        s
    }

    /// fmiXSetContinuousStates (Model Exchange).
    pub fn set_states(&self, x: &[f64; STATES]) -> i32 {
        unsafe {
            match self.dialect {
                Dialect::Fmi2 => fmi2SetContinuousStates(self.c, x.as_ptr(), STATES),
                Dialect::Fmi3 => fmi3SetContinuousStates(self.c, x.as_ptr(), STATES),
            }
        }
    }

    pub fn states(&self) -> ([f64; STATES], i32) {
        let mut x = [f64::NAN; STATES];
        let s = unsafe {
            match self.dialect {
                Dialect::Fmi2 => fmi2GetContinuousStates(self.c, x.as_mut_ptr(), STATES),
                Dialect::Fmi3 => fmi3GetContinuousStates(self.c, x.as_mut_ptr(), STATES),
            }
        };
        (x, s)
    }

    fn derivatives(&self) -> ([f64; STATES], i32) {
        let mut dx = [f64::NAN; STATES];
        let s = unsafe {
            match self.dialect {
                Dialect::Fmi2 => fmi2GetDerivatives(self.c, dx.as_mut_ptr(), STATES),
                Dialect::Fmi3 => fmi3GetContinuousStateDerivatives(self.c, dx.as_mut_ptr(), STATES),
            }
        };
        (dx, s)
    }

    /// setupExperiment (FMI 2.0) and enterInitializationMode from t = 0.
    pub fn enter(&self) -> Vec<i32> {
        unsafe {
            match self.dialect {
                Dialect::Fmi2 => vec![
                    fmi2SetupExperiment(self.c, fmi2False, 0.0, 0.0, fmi2False, 0.0),
                    fmi2EnterInitializationMode(self.c),
                ],
                Dialect::Fmi3 => vec![fmi3EnterInitializationMode(
                    self.c, fmi3False, 0.0, 0.0, fmi3False, 0.0,
                )],
            }
        }
    }

    /// exitInitializationMode, and for Model Exchange the event iteration and Continuous-Time
    /// Mode; the status of each call.
    pub fn exit(&self) -> Vec<i32> {
        let mut out = vec![unsafe {
            match self.dialect {
                Dialect::Fmi2 => fmi2ExitInitializationMode(self.c),
                Dialect::Fmi3 => fmi3ExitInitializationMode(self.c),
            }
        }];
        if self.face == Face::Me && out[0] == fmi2OK {
            unsafe {
                match self.dialect {
                    Dialect::Fmi2 => {
                        let mut info = fmi2EventInfo::default();
                        out.push(fmi2NewDiscreteStates(self.c, &mut info));
                        out.push(fmi2EnterContinuousTimeMode(self.c));
                    }
                    Dialect::Fmi3 => {
                        let (mut a, mut b, mut c, mut d, mut e, mut t) =
                            (0u8, 0u8, 0u8, 0u8, 0u8, 0.0);
                        out.push(fmi3UpdateDiscreteStates(
                            self.c, &mut a, &mut b, &mut c, &mut d, &mut e, &mut t,
                        ));
                        out.push(fmi3EnterContinuousTimeMode(self.c));
                    }
                }
            }
        }
        out
    }

    /// One communication step of `h` (Co-Simulation) or one explicit Euler step of the states
    /// (Model Exchange); the status of each call.
    pub fn advance(&mut self, h: f64) -> Vec<i32> {
        let t = self.time;
        match self.face {
            Face::Cs => {
                let s = unsafe {
                    match self.dialect {
                        Dialect::Fmi2 => fmi2DoStep(self.c, t, h, fmi2True),
                        Dialect::Fmi3 => {
                            let (mut a, mut b, mut c, mut last) = (0u8, 0u8, 0u8, 0.0);
                            fmi3DoStep(self.c, t, h, fmi3True, &mut a, &mut b, &mut c, &mut last)
                        }
                    }
                };
                if s <= fmi2Warning {
                    self.time = t + h;
                }
                vec![s]
            }
            Face::Me => {
                let (x, s1) = self.states();
                let (dx, s2) = self.derivatives();
                let mut next = [0.0; STATES];
                for i in 0..STATES {
                    next[i] = x[i] + h * dx[i];
                }
                let s3 = self.set_time(t + h);
                let s4 = self.set_states(&next);
                let mut z = [0.0; 2];
                let (mut enter, mut terminate) = (0, 0);
                let (s5, s6) = unsafe {
                    match self.dialect {
                        Dialect::Fmi2 => (
                            fmi2GetEventIndicators(self.c, z.as_mut_ptr(), 2),
                            fmi2CompletedIntegratorStep(
                                self.c,
                                fmi2True,
                                &mut enter,
                                &mut terminate,
                            ),
                        ),
                        Dialect::Fmi3 => {
                            let (mut e, mut t) = (0u8, 0u8);
                            (
                                fmi3GetEventIndicators(self.c, z.as_mut_ptr(), 2),
                                fmi3CompletedIntegratorStep(self.c, fmi3True, &mut e, &mut t),
                            )
                        }
                    }
                };
                vec![s1, s2, s3, s4, s5, s6]
            }
        }
    }

    /// Reads every Real output; the status and the values.
    pub fn outputs(&self, vrs: &[u32]) -> (i32, Vec<f64>) {
        let mut v = vec![f64::NAN; vrs.len()];
        let s = unsafe {
            match self.dialect {
                Dialect::Fmi2 => fmi2GetReal(self.c, vrs.as_ptr(), vrs.len(), v.as_mut_ptr()),
                Dialect::Fmi3 => {
                    fmi3GetFloat64(self.c, vrs.as_ptr(), vrs.len(), v.as_mut_ptr(), vrs.len())
                }
            }
        };
        (s, v)
    }

    /// Frees the instance; what it logged, including the message of the free itself.
    pub fn free(mut self) -> Vec<(i32, String)> {
        unsafe {
            match self.dialect {
                Dialect::Fmi2 => fmi2FreeInstance(self.c),
                Dialect::Fmi3 => fmi3FreeInstance(self.c),
            }
        }
        self.c = std::ptr::null_mut();
        self.messages()
    }
}

impl Drop for Target {
    fn drop(&mut self) {
        if !self.c.is_null() {
            unsafe {
                match self.dialect {
                    Dialect::Fmi2 => fmi2FreeInstance(self.c),
                    Dialect::Fmi3 => fmi3FreeInstance(self.c),
                }
            }
        }
    }
}
