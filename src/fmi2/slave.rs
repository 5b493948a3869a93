//! What a model provides to the FMI 2.0 plumbing ([`Slave`]), and one instance of it as the
//! master holds it ([`Instance`]): the model behind the magic word and the master's logger.

use std::ffi::CStr;
use std::path::{Path, PathBuf};

use super::ffi::{fmi2Discard, fmi2Error, fmi2OK, fmi2Status};
use super::logging::Logger;
use super::me::Exchange;
use super::state_machine::{Interface, State};
use super::value::{Kind, Type, Value};

/// A refused or failed call: the status to return and why.
#[derive(Debug, Clone, PartialEq)]
pub struct Failure {
    /// fmi2Discard or fmi2Error.
    pub status: fmi2Status,
    /// What went wrong, for the master's log.
    pub message: String,
}

impl Failure {
    /// A call that had no effect because something about it was wrong.
    pub fn error(message: impl Into<String>) -> Self {
        Failure {
            status: fmi2Error,
            message: message.into(),
        }
    }
    /// A value that was rejected; the instance keeps its last good state.
    pub fn discard(message: impl Into<String>) -> Self {
        Failure {
            status: fmi2Discard,
            message: message.into(),
        }
    }
}

/// Result of an API call body.
pub type CallResult = Result<fmi2Status, Failure>;

/// The failure for a value reference the model does not have.
pub fn unknown(kind: impl Into<Type>, vr: u32) -> Failure {
    let name = match kind.into() {
        Type::Scalar(k) => format!("{k:?}"),
        Type::String => "String".into(),
    };
    Failure::error(format!("no {name} variable has value reference {vr}"))
}

/// A model behind the generic FMI 2.0 Co-Simulation plumbing. The plumbing checks pointers,
/// the state machine and array arguments, contains panics and logs; the model holds its state
/// (including the state-machine state, which it saves with its snapshots) and its variables.
pub trait Slave: Sized + 'static {
    /// Everything fmi2GetFMUstate saves.
    type Snapshot: Clone;
    /// modelIdentifier: the shared library's name and the default instance name.
    const MODEL_IDENTIFIER: &'static str;
    /// Whether the model also provides Model Exchange ([`Slave::exchange`]).
    const MODEL_EXCHANGE: bool = false;

    /// The GUID of this model's modelDescription.xml.
    fn guid() -> &'static str;
    /// A new model in the Instantiated state; `resources` is the archive's resources folder
    /// when the master gave a usable file URI.
    fn new(resources: Option<&Path>) -> Self;

    /// State-machine state.
    fn state(&self) -> State;
    /// Enters a state-machine state.
    fn set_state(&mut self, state: State);

    /// fmi2SetupExperiment.
    fn setup_experiment(&mut self, start: f64, stop: Option<f64>) -> CallResult;
    /// fmi2ExitInitializationMode: checks the parameters together and builds the model.
    fn exit_initialization(&mut self) -> CallResult;
    /// fmi2Reset: as just instantiated.
    fn reset(&mut self);
    /// Drops whatever a caught panic may have left half-updated.
    fn poison(&mut self) {}
    /// What the last call found worth a warning although it did what was asked: logged under
    /// logStatusWarning by the guard, the call still returning its own status (a master that
    /// stops at a Warning status, as fmusim does, rides on).
    fn take_warnings(&mut self) -> Vec<String> {
        Vec::new()
    }

    /// Reads one Real, Integer or Boolean variable.
    fn get(&mut self, kind: Kind, vr: u32) -> Result<Value, Failure>;
    /// Writes one Real, Integer or Boolean variable; a rejected value changes nothing.
    fn set(&mut self, kind: Kind, vr: u32, value: Value) -> CallResult;
    /// Reads one String variable; the text lives until the next call on the instance.
    fn get_string(&mut self, vr: u32) -> Result<&CStr, Failure> {
        Err(unknown(Type::String, vr))
    }
    /// Writes one String variable.
    fn set_string(&mut self, vr: u32, _value: &str) -> CallResult {
        Err(unknown(Type::String, vr))
    }
    /// fmi2SetRealInputDerivatives for one input.
    fn set_input_derivative(&mut self, vr: u32, _order: i32, _value: f64) -> CallResult {
        Err(Failure::error(format!(
            "value reference {vr}: input derivatives are not supported (canInterpolateInputs = false)"
        )))
    }

    /// The model's Model Exchange side, if it has one.
    fn exchange(&mut self) -> Option<&mut dyn Exchange> {
        None
    }

    /// fmi2DoStep.
    fn do_step(&mut self, current: f64, step: f64) -> CallResult;
    /// Time of the last completed step.
    fn time(&self) -> f64;

    /// fmi2GetFMUstate.
    fn snapshot(&self) -> Self::Snapshot;
    /// fmi2SetFMUstate.
    fn restore(&mut self, snapshot: &Self::Snapshot);
    /// The bytes of a snapshot.
    fn serialize(snapshot: &Self::Snapshot) -> Vec<u8>;
    /// A snapshot from bytes, refusing anything corrupt.
    fn deserialize(bytes: &[u8]) -> Result<Self::Snapshot, String>;
}

/// Marks live instances so that a stale or foreign pointer is refused where it can be noticed.
pub const INSTANCE_MAGIC: u64 = 0x65_73_63_6f_6f_74_65_72; // "escooter"

/// An FMU instance; `magic` leads so that checking a foreign pointer reads no more than its
/// first word.
#[derive(Debug)]
#[repr(C)]
pub struct Instance<M> {
    /// [`INSTANCE_MAGIC`] while alive.
    pub magic: u64,
    /// The master's logger.
    pub logger: Logger,
    /// The interface the master instantiated.
    pub interface: Interface,
    /// The model.
    pub model: M,
}

impl<M: Slave> Instance<M> {
    /// A new instance in the Instantiated state; Model Exchange only if the model has it.
    pub fn new(logger: Logger, resources: Option<&Path>, interface: Interface) -> Self {
        let mut model = M::new(resources);
        if interface == Interface::ModelExchange {
            model
                .exchange()
                .expect("fmi2Instantiate checks MODEL_EXCHANGE")
                .select_model_exchange();
        }
        Instance {
            magic: INSTANCE_MAGIC,
            logger,
            interface,
            model,
        }
    }

    /// The model's Model Exchange side.
    pub fn exchange(&mut self) -> Result<&mut dyn Exchange, Failure> {
        self.model
            .exchange()
            .ok_or_else(|| Failure::error("this FMU does not provide Model Exchange"))
    }

    /// Current state.
    pub fn state(&self) -> State {
        self.model.state()
    }

    /// fmi2EnterInitializationMode.
    pub fn enter_initialization(&mut self) -> CallResult {
        self.model.set_state(State::InitializationMode);
        Ok(fmi2OK)
    }

    /// fmi2ExitInitializationMode: to stepping, or to the initial event mode.
    pub fn exit_initialization(&mut self) -> CallResult {
        match self.interface {
            Interface::CoSimulation => {
                self.model.exit_initialization()?;
                self.model.set_state(State::StepComplete);
            }
            Interface::ModelExchange => {
                self.exchange()?.exit_initialization()?;
                self.model.set_state(State::EventMode);
            }
        }
        Ok(fmi2OK)
    }

    /// fmi2Terminate.
    pub fn terminate(&mut self) -> CallResult {
        self.model.set_state(State::Terminated);
        Ok(fmi2OK)
    }

    /// fmi2Reset: as if just instantiated (the logger and its switches are kept).
    pub fn reset(&mut self) -> CallResult {
        self.model.reset();
        self.model.set_state(State::Instantiated);
        Ok(fmi2OK)
    }

    /// Marks the instance unusable after an internal fault.
    pub fn poison(&mut self) {
        self.model.poison();
        self.model.set_state(State::Error);
    }

    /// Time of the last completed step.
    pub fn time(&self) -> f64 {
        self.model.time()
    }
}

/// The folder a `file:` URI names (percent-escapes decoded), if it is one.
pub fn file_uri_path(uri: &str) -> Option<PathBuf> {
    let rest = uri
        .strip_prefix("file://")
        .or_else(|| uri.strip_prefix("file:"))?;
    // file://host/path: only the local host is usable.
    let rest = rest.strip_prefix("localhost").unwrap_or(rest);
    if !rest.starts_with('/') {
        return None;
    }
    let bytes = rest.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        if bytes[i] == b'%' && i + 2 < bytes.len() {
            let hex = std::str::from_utf8(&bytes[i + 1..i + 3]).ok()?;
            out.push(u8::from_str_radix(hex, 16).ok()?);
            i += 3;
        } else {
            out.push(bytes[i]);
            i += 1;
        }
    }
    Some(PathBuf::from(String::from_utf8(out).ok()?))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn file_uris() {
        assert_eq!(
            file_uri_path("file:///tmp/a%20b/resources"),
            Some(PathBuf::from("/tmp/a b/resources"))
        );
        assert_eq!(file_uri_path("file:/x/y"), Some(PathBuf::from("/x/y")));
        assert_eq!(
            file_uri_path("file://localhost/x"),
            Some(PathBuf::from("/x"))
        );
        assert_eq!(file_uri_path("http://x/y"), None);
        assert_eq!(file_uri_path("file:///bad%zz"), None);
    }
}
