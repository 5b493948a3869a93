//! The scooter's FMI 3.0 functions compiled into this test binary (the one line of
//! units/escooter_fmi3), and a minimal in-process master over them (Co-Simulation or Model
//! Exchange) with a logger that records what the FMU says.
#![allow(dead_code)]

use std::ffi::{c_void, CStr, CString};
use std::sync::Mutex;

use escooter::fmi2::guard;
use escooter::fmi2::instance::Scooter;
use escooter::fmi2::variables::VARIABLES;
use escooter::fmi3::ffi::*;
use escooter::fmi3::scooter::token;
use escooter::fmi3::state_machine::{Interface, State};

escooter::export_fmi3!(escooter::fmi2::instance::Scooter);

/// A logged message: status, category, text.
pub type Message = (fmi3Status, String, String);

/// Messages received by the logger of one instance.
#[derive(Default, Debug)]
pub struct Log {
    pub messages: Mutex<Vec<Message>>,
}

/// FMI 3.0's logger: the message itself, no format.
pub unsafe extern "C" fn record(
    env: fmi3InstanceEnvironment,
    status: fmi3Status,
    category: fmi3String,
    message: fmi3String,
) {
    let log = &*(env as *const Log);
    let category = CStr::from_ptr(category).to_string_lossy().into_owned();
    let message = CStr::from_ptr(message).to_string_lossy().into_owned();
    log.messages
        .lock()
        .unwrap()
        .push((status, category, message));
}

pub fn vr(name: &str) -> u32 {
    VARIABLES
        .iter()
        .find(|v| v.name == name)
        .unwrap_or_else(|| panic!("no variable {name}"))
        .vr
}

/// An FMI 3.0 instance under test, created with logging on.
pub struct Slave3 {
    pub c: fmi3Instance,
    log: Box<Log>,
}

impl Slave3 {
    /// Instantiates a Co-Simulation instance with the given token; the log if that fails.
    pub fn try_new(name: &str, token: &str) -> Result<Slave3, Box<Log>> {
        Self::try_new_of(Interface::CoSimulation, name, token)
    }

    /// Instantiates an instance of `interface` with the given token; the log if that fails.
    pub fn try_new_of(interface: Interface, name: &str, token: &str) -> Result<Slave3, Box<Log>> {
        let log = Box::new(Log::default());
        let name = CString::new(name).unwrap();
        let token = CString::new(token).unwrap();
        let env = &*log as *const Log as *mut c_void;
        let c = unsafe {
            match interface {
                Interface::CoSimulation => fmi3InstantiateCoSimulation(
                    name.as_ptr(),
                    token.as_ptr(),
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
                Interface::ModelExchange => fmi3InstantiateModelExchange(
                    name.as_ptr(),
                    token.as_ptr(),
                    std::ptr::null(),
                    fmi3False,
                    fmi3True,
                    env,
                    Some(record),
                ),
            }
        };
        if c.is_null() {
            return Err(log);
        }
        Ok(Slave3 { c, log })
    }

    /// A fresh Co-Simulation instance (Instantiated).
    pub fn new() -> Slave3 {
        Self::of(Interface::CoSimulation)
    }

    /// A fresh instance of `interface` (Instantiated).
    pub fn of(interface: Interface) -> Slave3 {
        Self::try_new_of(interface, "fmi3-test", token()).expect("instantiate")
    }

    /// A fresh Co-Simulation instance on a short road (quick to initialise), in `state`.
    pub fn in_state(state: State) -> Slave3 {
        Self::in_state_of(Interface::CoSimulation, state)
    }

    /// A fresh instance of `interface` on a short road, in `state`; Error is set the way the
    /// guard sets it after catching a panic.
    pub fn in_state_of(interface: Interface, state: State) -> Slave3 {
        let mut s = Slave3::of(interface);
        assert_eq!(s.set_f64("road.length", 10.0), fmi3OK);
        if state != State::Instantiated {
            assert_eq!(s.enter(0.0, None), fmi3OK, "enter");
        }
        if !matches!(state, State::Instantiated | State::InitializationMode) {
            assert_eq!(unsafe { fmi3ExitInitializationMode(s.c) }, fmi3OK, "exit");
        }
        if state == State::ContinuousTimeMode {
            s.update_discrete_states();
            assert_eq!(unsafe { fmi3EnterContinuousTimeMode(s.c) }, fmi3OK);
        }
        match state {
            State::Terminated => assert_eq!(unsafe { fmi3Terminate(s.c) }, fmi3OK),
            State::Error => s.instance().poison(),
            State::StepFailed => s.instance().model.data.state = State::StepFailed,
            _ => {}
        }
        assert_eq!(s.state(), state);
        s
    }

    pub fn interface(&self) -> Interface {
        unsafe { guard::instance::<Scooter>(self.c) }
            .expect("a live instance")
            .interface
    }

    /// fmi3UpdateDiscreteStates, which must succeed and set every output: the next time event
    /// is the sample clock's next tick, and no state jumps.
    pub fn update_discrete_states(&self) {
        let (mut a, mut b, mut c, mut d, mut e, mut t) = (9u8, 9u8, 9u8, 9u8, 9u8, f64::NAN);
        let status = unsafe {
            fmi3UpdateDiscreteStates(self.c, &mut a, &mut b, &mut c, &mut d, &mut e, &mut t)
        };
        assert_eq!(status, fmi3OK, "{}", self.last_message());
        assert_eq!((a, b, c, e), (0, 0, 0, 1));
        assert!(d <= 1, "valuesOfContinuousStatesChanged {d}");
        assert!(t.is_finite() && t > 0.0, "nextEventTime {t}: the next tick");
    }

    pub fn instance(&mut self) -> &mut escooter::fmi2::instance::Instance {
        unsafe { guard::instance::<Scooter>(self.c) }.expect("a live instance")
    }

    pub fn state(&self) -> State {
        unsafe { guard::instance::<Scooter>(self.c) }
            .expect("a live instance")
            .state()
    }

    pub fn messages(&self) -> Vec<Message> {
        self.log.messages.lock().unwrap().clone()
    }

    pub fn last_message(&self) -> String {
        self.messages()
            .last()
            .map(|m| m.2.clone())
            .unwrap_or_default()
    }

    pub fn enter(&self, start: f64, stop: Option<f64>) -> fmi3Status {
        unsafe {
            fmi3EnterInitializationMode(
                self.c,
                fmi3False,
                0.0,
                start,
                u8::from(stop.is_some()),
                stop.unwrap_or(0.0),
            )
        }
    }

    /// Enter and exit initialisation.
    pub fn init(&self, start: f64, stop: Option<f64>) {
        assert_eq!(self.enter(start, stop), fmi3OK);
        assert_eq!(
            unsafe { fmi3ExitInitializationMode(self.c) },
            fmi3OK,
            "{}",
            self.last_message()
        );
    }

    pub fn set_f64(&self, name: &str, value: f64) -> fmi3Status {
        unsafe { fmi3SetFloat64(self.c, &vr(name), 1, &value, 1) }
    }

    pub fn get_f64(&self, name: &str) -> f64 {
        let mut x = f64::NAN;
        assert_eq!(
            unsafe { fmi3GetFloat64(self.c, &vr(name), 1, &mut x, 1) },
            fmi3OK
        );
        x
    }

    /// One step; panics unless OK, checks the output arguments.
    pub fn step(&self, t: f64, h: f64) {
        let (mut event, mut terminate, mut early, mut last) = (9u8, 9u8, 9u8, f64::NAN);
        let status = unsafe {
            fmi3DoStep(
                self.c,
                t,
                h,
                fmi3True,
                &mut event,
                &mut terminate,
                &mut early,
                &mut last,
            )
        };
        assert_eq!(status, fmi3OK, "step at {t}: {}", self.last_message());
        assert_eq!((event, terminate, early), (0, 0, 0));
        let mut time = f64::NAN;
        assert_eq!(
            unsafe { fmi3GetFloat64(self.c, &0, 1, &mut time, 1) },
            fmi3OK
        );
        assert_eq!(last, time, "lastSuccessfulTime is the instance's time");
        assert!(
            (last - (t + h)).abs() <= 1e-9 * (t + h).abs().max(1.0),
            "{last} vs {}",
            t + h
        );
    }

    /// Gives up ownership after the instance was freed by the call under test.
    pub fn forget(self) {
        std::mem::forget(self);
    }
}

impl Drop for Slave3 {
    fn drop(&mut self) {
        unsafe { fmi3FreeInstance(self.c) }
    }
}
