//! What a model provides for Model Exchange ([`Exchange`]), beside the calls it shares with
//! Co-Simulation ([`super::slave::Slave`]): FMI 2.0's, and FMI 3.0's through `crate::fmi3`,
//! which names the calls differently but means the same by them. The plumbing has checked the
//! instance, the state machine and every array's pointer and length before these are called.

use super::ffi::fmi2EventInfo;
use super::slave::{CallResult, Failure};

/// A model the master integrates: continuous states, their derivatives, event indicators.
pub trait Exchange {
    /// Number of continuous states (numberOfContinuousStates in modelDescription.xml).
    fn continuous_states(&self) -> usize;
    /// Number of event indicators (numberOfEventIndicators).
    fn event_indicators(&self) -> usize;

    /// Called once on a new instance that the master created for Model Exchange.
    fn select_model_exchange(&mut self);
    /// fmi2ExitInitializationMode: builds the continuous ride.
    fn exit_initialization(&mut self) -> CallResult;
    /// fmi2EnterEventMode.
    fn enter_event_mode(&mut self) -> CallResult;
    /// fmi2NewDiscreteStates: updates the discrete states and says what changed.
    fn new_discrete_states(&mut self, info: &mut fmi2EventInfo) -> CallResult;
    /// fmi2CompletedIntegratorStep: true if the model wants an event now.
    fn completed_integrator_step(&mut self) -> Result<bool, Failure>;
    /// fmi2SetTime.
    fn set_time(&mut self, time: f64) -> CallResult;
    /// fmi2SetContinuousStates (`x` has [`Exchange::continuous_states`] values).
    fn set_continuous_states(&mut self, x: &[f64]) -> CallResult;
    /// fmi2GetContinuousStates.
    fn get_continuous_states(&mut self, x: &mut [f64]) -> CallResult;
    /// fmi2GetDerivatives.
    fn get_derivatives(&mut self, dx: &mut [f64]) -> CallResult;
    /// fmi2GetEventIndicators.
    fn get_event_indicators(&mut self, z: &mut [f64]) -> CallResult;
    /// fmi2GetNominalsOfContinuousStates.
    fn get_nominals(&mut self, nominals: &mut [f64]) -> CallResult;
    /// fmi2GetDirectionalDerivative: `dv_unknown = J[unknowns, knowns] * dv_known`.
    fn directional_derivative(
        &mut self,
        unknowns: &[u32],
        knowns: &[u32],
        dv_known: &[f64],
        dv_unknown: &mut [f64],
    ) -> CallResult;
}
