//! The FMI 3.0 state machines of Co-Simulation (FMI 3.0 §4.2) and Model Exchange (§3.2) over
//! the states the model keeps: which call is legal in which state, as one table with a column
//! per interface.
//!
//! This FMU has no clocks, no structural parameters, no intermediate update and no event mode
//! in Co-Simulation, so of FMI 3.0's Co-Simulation states only Instantiated, Initialization
//! Mode, Step Mode and Terminated are ever entered, and of Model Exchange's Instantiated,
//! Initialization Mode, Event Mode, Continuous-Time Mode and Terminated; [`State::Error`] is
//! the instance after an internal fault. The states are those of the FMI 2.0 table (Step Mode
//! is `StepComplete`), so an FMU state means the same in both archives.

pub use crate::fmi2::state_machine::{Interface, State};

/// The FMI 3.0 functions that take an instance, grouped by the states they are legal in.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[allow(missing_docs)]
pub enum Call {
    SetDebugLogging,
    FreeInstance,
    EnterInitializationMode,
    ExitInitializationMode,
    Terminate,
    Reset,
    /// fmi3Get{Float64, Int32, Int64, Boolean, String} and the types the model has none of.
    Get,
    /// fmi3Set{Float64, Float32}: in Model Exchange also in Continuous-Time Mode (continuous
    /// inputs). Which variable may be set when is the model's check (fixed parameters before
    /// the end of initialisation only).
    Set,
    /// fmi3Set of the other types, which hold no continuous-time variable: not in
    /// Continuous-Time Mode.
    SetDiscrete,
    FmuState,
    DoStep,
    /// fmi3EnterStepMode: only from Event Mode of Co-Simulation, which this FMU never enters.
    EnterStepMode,
    /// fmi3ExitConfigurationMode: only from a configuration mode, never entered.
    ExitConfigurationMode,
    EnterEventMode,
    UpdateDiscreteStates,
    EnterContinuousTimeMode,
    CompletedIntegratorStep,
    SetTime,
    SetContinuousStates,
    GetContinuousStateDerivatives,
    GetEventIndicators,
    GetContinuousStates,
    GetNominals,
    /// fmi3GetNumberOfContinuousStates and fmi3GetNumberOfEventIndicators.
    GetNumber,
    /// fmi3GetDirectionalDerivative and fmi3GetAdjointDerivative (Model Exchange only).
    Derivative,
    /// A function for a capability this FMU does not have (other types' clocks, output
    /// derivatives, dependencies at run time, configuration, Scheduled Execution): refused in
    /// every state, with the reason.
    Unsupported,
}

const INST: u16 = State::Instantiated as u16;
const INIT: u16 = State::InitializationMode as u16;
const STEP: u16 = State::StepComplete as u16;
const TERM: u16 = State::Terminated as u16;
const ERR: u16 = State::Error as u16;
const EVENT: u16 = State::EventMode as u16;
const CONT: u16 = State::ContinuousTimeMode as u16;
/// The states of a Co-Simulation instance but the fault state.
const CS: u16 = INST | INIT | STEP | TERM;
/// The states of a Model Exchange instance but the fault state.
const ME: u16 = INST | INIT | EVENT | CONT | TERM;
/// Model Exchange from Initialization Mode on: where the model equations can be evaluated.
const EVALUATED: u16 = INIT | EVENT | CONT | TERM;

/// Legal states per call: in Co-Simulation, in Model Exchange. Getting and setting the FMU
/// state is allowed in every state but the fault state, whose data may be corrupt; Model
/// Exchange declares no FMU states (canGetAndSetFMUState = false in its element), as in FMI
/// 2.0. Variables are read from initialisation on.
const TABLE: &[(Call, u16, u16)] = &[
    (Call::SetDebugLogging, CS | ERR, ME | ERR),
    (Call::FreeInstance, CS | ERR, ME | ERR),
    (Call::EnterInitializationMode, INST, INST),
    (Call::ExitInitializationMode, INIT, INIT),
    (Call::Terminate, STEP, EVENT | CONT),
    (Call::Reset, CS | ERR, ME | ERR),
    (Call::Get, INIT | STEP | TERM, EVALUATED),
    (Call::Set, INST | INIT | STEP, INST | INIT | EVENT | CONT),
    (Call::SetDiscrete, INST | INIT | STEP, INST | INIT | EVENT),
    (Call::FmuState, CS, 0),
    (Call::DoStep, STEP, 0),
    (Call::EnterStepMode, 0, 0),
    (Call::ExitConfigurationMode, 0, 0),
    (Call::EnterEventMode, 0, CONT),
    (Call::UpdateDiscreteStates, 0, EVENT),
    (Call::EnterContinuousTimeMode, 0, EVENT),
    (Call::CompletedIntegratorStep, 0, CONT),
    (Call::SetTime, 0, CONT),
    (Call::SetContinuousStates, 0, CONT),
    (Call::GetContinuousStateDerivatives, 0, EVALUATED),
    (Call::GetEventIndicators, 0, EVALUATED),
    (Call::GetContinuousStates, 0, EVALUATED),
    (Call::GetNominals, 0, EVALUATED),
    (Call::GetNumber, 0, INST | EVENT),
    (Call::Derivative, 0, EVALUATED),
    (Call::Unsupported, CS | ERR, ME | ERR),
];

/// The states `call` is legal in for `interface`, as a mask of [`State`] bits.
pub fn mask(call: Call, interface: Interface) -> u16 {
    TABLE
        .iter()
        .find(|(c, ..)| *c == call)
        .map_or(0, |&(_, cs, me)| match interface {
            Interface::CoSimulation => cs,
            Interface::ModelExchange => me,
        })
}

/// True if `call` is legal in `state` of an instance of `interface`.
pub fn allowed_in(call: Call, interface: Interface, state: State) -> bool {
    mask(call, interface) & state as u16 != 0
}

/// True if `call` is legal in `state` of a Co-Simulation instance.
pub fn allowed(call: Call, state: State) -> bool {
    allowed_in(call, Interface::CoSimulation, state)
}

/// The interface's name in the FMI 3.0 standard.
pub fn interface_name(interface: Interface) -> &'static str {
    match interface {
        Interface::CoSimulation => "Co-Simulation",
        Interface::ModelExchange => "Model Exchange",
    }
}

/// The state's name in the FMI 3.0 standard.
pub fn name(state: State) -> &'static str {
    match state {
        State::Instantiated => "Instantiated",
        State::InitializationMode => "Initialization Mode",
        State::StepComplete => "Step Mode",
        // Never entered through FMI 3.0: an FMU state saved by the FMI 2.0 archive after a
        // failed step.
        State::StepFailed => "Step Failed (FMI 2.0)",
        State::Terminated => "Terminated",
        State::Error => "Error (after an internal fault)",
        State::EventMode => "Event Mode",
        State::ContinuousTimeMode => "Continuous-Time Mode",
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const ALL: [Call; 26] = [
        Call::SetDebugLogging,
        Call::FreeInstance,
        Call::EnterInitializationMode,
        Call::ExitInitializationMode,
        Call::Terminate,
        Call::Reset,
        Call::Get,
        Call::Set,
        Call::SetDiscrete,
        Call::FmuState,
        Call::DoStep,
        Call::EnterStepMode,
        Call::ExitConfigurationMode,
        Call::EnterEventMode,
        Call::UpdateDiscreteStates,
        Call::EnterContinuousTimeMode,
        Call::CompletedIntegratorStep,
        Call::SetTime,
        Call::SetContinuousStates,
        Call::GetContinuousStateDerivatives,
        Call::GetEventIndicators,
        Call::GetContinuousStates,
        Call::GetNominals,
        Call::GetNumber,
        Call::Derivative,
        Call::Unsupported,
    ];

    #[test]
    fn every_call_has_one_row() {
        for c in ALL {
            assert_eq!(TABLE.iter().filter(|(t, ..)| *t == c).count(), 1, "{c:?}");
        }
        assert_eq!(TABLE.len(), ALL.len());
    }

    /// No call is legal in a state its interface does not have.
    #[test]
    fn each_interface_stays_in_its_states() {
        for call in ALL {
            for interface in [Interface::CoSimulation, Interface::ModelExchange] {
                for s in State::ALL {
                    if allowed_in(call, interface, s) {
                        assert!(interface.states().contains(&s), "{call:?} {s:?}");
                    }
                }
            }
        }
    }

    #[test]
    fn step_mode_only_after_initialisation() {
        assert!(!allowed(Call::DoStep, State::Instantiated));
        assert!(!allowed(Call::DoStep, State::InitializationMode));
        assert!(allowed(Call::DoStep, State::StepComplete));
        assert!(!allowed(Call::DoStep, State::Terminated));
        assert!(!allowed(Call::Terminate, State::Instantiated));
        assert!(!allowed(Call::Get, State::Instantiated));
        assert!(allowed(Call::Set, State::StepComplete));
        assert!(!allowed(Call::Set, State::Terminated));
        assert!(allowed(Call::Reset, State::Error));
        assert!(!allowed(Call::FmuState, State::Error));
        assert!(State::ALL.iter().all(|s| !allowed(Call::EnterStepMode, *s)));
    }

    #[test]
    fn model_exchange_alternates_event_and_continuous_time_mode() {
        let me = Interface::ModelExchange;
        assert!(allowed_in(Call::UpdateDiscreteStates, me, State::EventMode));
        assert!(!allowed_in(
            Call::UpdateDiscreteStates,
            me,
            State::ContinuousTimeMode
        ));
        assert!(allowed_in(
            Call::EnterEventMode,
            me,
            State::ContinuousTimeMode
        ));
        assert!(allowed_in(Call::Set, me, State::ContinuousTimeMode));
        assert!(!allowed_in(
            Call::SetDiscrete,
            me,
            State::ContinuousTimeMode
        ));
        assert!(!allowed_in(Call::DoStep, me, State::EventMode));
        assert!(!allowed_in(Call::FmuState, me, State::EventMode));
        for s in State::ALL {
            assert!(!allowed(Call::EnterContinuousTimeMode, s));
            assert!(!allowed(Call::Derivative, s));
        }
    }
}
