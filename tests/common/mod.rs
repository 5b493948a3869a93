//! A minimal in-process master over the exported C functions, with a logger that records what
//! the FMU says.
#![allow(dead_code)]

use std::ffi::{c_char, c_void, CStr, CString};
use std::sync::Mutex;

use escooter::fmi2::abi::*;
use escooter::fmi2::ffi::*;
use escooter::fmi2::model_description::guid;
use escooter::fmi2::variables::VARIABLES;

/// Messages received by the logger of one instance.
#[derive(Default, Debug)]
pub struct Log {
    pub messages: Mutex<Vec<(fmi2Status, String, String)>>,
}

/// Receives the FMU's "%s" + message calls. Defined with a fixed argument list: on x86-64
/// System V a variadic call passes the first six arguments in the same registers.
unsafe extern "C" fn record(
    env: fmi2ComponentEnvironment,
    _name: fmi2String,
    status: fmi2Status,
    category: fmi2String,
    format: fmi2String,
    message: *const c_char,
) {
    let log = &*(env as *const Log);
    let format = CStr::from_ptr(format).to_string_lossy();
    assert_eq!(format, "%s", "the FMU must log with the format \"%s\"");
    let category = CStr::from_ptr(category).to_string_lossy().into_owned();
    let message = CStr::from_ptr(message).to_string_lossy().into_owned();
    log.messages
        .lock()
        .unwrap()
        .push((status, category, message));
}

type VariadicLogger = unsafe extern "C" fn(
    fmi2ComponentEnvironment,
    fmi2String,
    fmi2Status,
    fmi2String,
    fmi2String,
    ...
);

pub struct Fmu {
    pub c: fmi2Component,
    pub log: Box<Log>,
    _functions: Box<fmi2CallbackFunctions>,
}

pub fn callbacks(log: &Log) -> Box<fmi2CallbackFunctions> {
    Box::new(fmi2CallbackFunctions {
        // SAFETY: see `record`.
        logger: Some(unsafe {
            std::mem::transmute::<*const (), VariadicLogger>(record as *const ())
        }),
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: log as *const Log as *mut c_void,
    })
}

pub fn vr(name: &str) -> u32 {
    VARIABLES
        .iter()
        .find(|v| v.name == name)
        .unwrap_or_else(|| panic!("no variable {name}"))
        .vr
}

impl Fmu {
    /// Instantiates with the right GUID; panics if that fails.
    pub fn new(name: &str) -> Fmu {
        Self::try_new(name, fmi2CoSimulation, guid()).expect("instantiate")
    }

    pub fn try_new(name: &str, kind: fmi2Type, g: &str) -> Result<Fmu, Box<Log>> {
        let log = Box::new(Log::default());
        let functions = callbacks(&log);
        let name = CString::new(name).unwrap();
        let g = CString::new(g).unwrap();
        let c = unsafe {
            fmi2Instantiate(
                name.as_ptr(),
                kind,
                g.as_ptr(),
                std::ptr::null(),
                &*functions,
                fmi2False,
                fmi2False,
            )
        };
        if c.is_null() {
            return Err(log);
        }
        Ok(Fmu {
            c,
            log,
            _functions: functions,
        })
    }

    pub fn messages(&self) -> Vec<(fmi2Status, String, String)> {
        self.log.messages.lock().unwrap().clone()
    }

    pub fn last_message(&self) -> String {
        self.messages()
            .last()
            .map(|m| m.2.clone())
            .unwrap_or_default()
    }

    pub fn setup(&self, start: f64, stop: Option<f64>) -> fmi2Status {
        unsafe {
            fmi2SetupExperiment(
                self.c,
                fmi2False,
                0.0,
                start,
                stop.is_some() as fmi2Boolean,
                stop.unwrap_or(0.0),
            )
        }
    }

    /// setup + enter + exit initialisation.
    pub fn init(&self, start: f64, stop: Option<f64>) {
        assert_eq!(self.setup(start, stop), fmi2OK);
        assert_eq!(unsafe { fmi2EnterInitializationMode(self.c) }, fmi2OK);
        assert_eq!(
            unsafe { fmi2ExitInitializationMode(self.c) },
            fmi2OK,
            "{}",
            self.last_message()
        );
    }

    pub fn set_real(&self, name: &str, value: f64) -> fmi2Status {
        unsafe { fmi2SetReal(self.c, &vr(name), 1, &value) }
    }
    pub fn set_integer(&self, name: &str, value: i32) -> fmi2Status {
        unsafe { fmi2SetInteger(self.c, &vr(name), 1, &value) }
    }
    pub fn set_boolean(&self, name: &str, value: bool) -> fmi2Status {
        unsafe { fmi2SetBoolean(self.c, &vr(name), 1, &(value as fmi2Boolean)) }
    }
    pub fn real(&self, name: &str) -> f64 {
        let mut v = f64::NAN;
        let s = unsafe { fmi2GetReal(self.c, &vr(name), 1, &mut v) };
        assert_eq!(s, fmi2OK, "get {name}: {}", self.last_message());
        v
    }
    pub fn integer(&self, name: &str) -> i32 {
        let mut v = -1;
        assert_eq!(
            unsafe { fmi2GetInteger(self.c, &vr(name), 1, &mut v) },
            fmi2OK
        );
        v
    }
    pub fn boolean(&self, name: &str) -> bool {
        let mut v = -1;
        assert_eq!(
            unsafe { fmi2GetBoolean(self.c, &vr(name), 1, &mut v) },
            fmi2OK
        );
        v != 0
    }
    pub fn step(&self, t: f64, h: f64) -> fmi2Status {
        unsafe { fmi2DoStep(self.c, t, h, fmi2True) }
    }
}

impl Drop for Fmu {
    fn drop(&mut self) {
        unsafe { fmi2FreeInstance(self.c) }
    }
}
