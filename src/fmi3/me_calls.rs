//! The bodies of the FMI 3.0 Model Exchange functions: what FMI 3.0 changes about them (the
//! instantiation, the six outputs of fmi3UpdateDiscreteStates, the counts, the seed and
//! sensitivity lengths of the partial derivatives, the adjoint) over the model's
//! [`Exchange`](crate::fmi2::me::Exchange) side. Where FMI 3.0 means what FMI 2.0 means (event
//! and continuous-time mode, time, states, derivatives, event indicators, nominals), the
//! exported functions call the FMI 2.0 bodies of [`crate::fmi2::me_calls`] directly.

use super::calls::{new_instance, Callbacks};
use super::ffi::*;
use super::guard::{out, slice, slice_mut};
use super::slave::Fmi3Slave;
use crate::fmi2::ffi::fmi2EventInfo;
use crate::fmi2::slave::{CallResult, Failure, Instance, Slave};
use crate::fmi2::state_machine::Interface;

/// fmi3InstantiateModelExchange: the checks of every instantiation, then an instance in
/// Model Exchange (NULL, with the reason logged, if the model has none).
///
/// # Safety
/// As for [`super::calls::instantiate`].
pub unsafe fn instantiate<M: Fmi3Slave>(
    name: fmi3String,
    token: fmi3String,
    resource_path: fmi3String,
    environment: fmi3InstanceEnvironment,
    log_message: fmi3LogMessageCallback,
    logging_on: bool,
) -> fmi3Instance {
    let callbacks = Callbacks {
        environment,
        log_message,
        logging_on,
    };
    // SAFETY: the caller's contract is that of `new_instance`.
    unsafe {
        new_instance::<M>(
            "fmi3InstantiateModelExchange",
            Interface::ModelExchange,
            [name, token, resource_path],
            callbacks,
            || Ok(()),
        )
    }
}

/// fmi3UpdateDiscreteStates: every output argument is checked before the update and set
/// after it.
///
/// # Safety
/// The six pointers must be null or writable.
pub unsafe fn update_discrete_states<M: Slave>(
    i: &mut Instance<M>,
    need_update: *mut fmi3Boolean,
    terminate: *mut fmi3Boolean,
    nominals_changed: *mut fmi3Boolean,
    values_changed: *mut fmi3Boolean,
    next_defined: *mut fmi3Boolean,
    next_time: *mut fmi3Float64,
) -> CallResult {
    // SAFETY: each pointer is null or writable (the caller's contract); `out` refuses null
    // and misaligned ones before anything changes.
    let (need, stop, nominals, values, defined, next) = unsafe {
        (
            out(need_update, "discreteStatesNeedUpdate")?,
            out(terminate, "terminateSimulation")?,
            out(nominals_changed, "nominalsOfContinuousStatesChanged")?,
            out(values_changed, "valuesOfContinuousStatesChanged")?,
            out(next_defined, "nextEventTimeDefined")?,
            out(next_time, "nextEventTime")?,
        )
    };
    let mut info = fmi2EventInfo::default();
    i.exchange()?.new_discrete_states(&mut info)?;
    *need = u8::from(info.newDiscreteStatesNeeded != 0);
    *stop = u8::from(info.terminateSimulation != 0);
    *nominals = u8::from(info.nominalsOfContinuousStatesChanged != 0);
    *values = u8::from(info.valuesOfContinuousStatesChanged != 0);
    *defined = u8::from(info.nextEventTimeDefined != 0);
    // Meaningless unless defined; set all the same, so that no output is left as it was.
    *next = if info.nextEventTimeDefined != 0 {
        info.nextEventTime
    } else {
        0.0
    };
    Ok(fmi3OK)
}

/// fmi3CompletedIntegratorStep: the FMI 2.0 body, with C `bool`s.
///
/// # Safety
/// `enter_event` and `terminate` must be null or writable.
pub unsafe fn completed_integrator_step<M: Slave>(
    i: &mut Instance<M>,
    enter_event: *mut fmi3Boolean,
    terminate: *mut fmi3Boolean,
) -> CallResult {
    // SAFETY: both are null or writable (the caller's contract); `out` checks them.
    let (enter_event, terminate) = unsafe {
        (
            out(enter_event, "enterEventMode")?,
            out(terminate, "terminateSimulation")?,
        )
    };
    let event = i.exchange()?.completed_integrator_step()?;
    *enter_event = u8::from(event);
    *terminate = fmi3False;
    Ok(fmi3OK)
}

/// What fmi3GetNumberOf… counts.
#[derive(Clone, Copy, Debug)]
pub enum Count {
    /// fmi3GetNumberOfContinuousStates.
    ContinuousStates,
    /// fmi3GetNumberOfEventIndicators.
    EventIndicators,
}

/// fmi3GetNumberOfContinuousStates and fmi3GetNumberOfEventIndicators: the numbers of the
/// modelDescription.xml (this FMU has no structural parameters that could change them).
///
/// # Safety
/// `n` must be null or writable.
pub unsafe fn number_of<M: Slave>(i: &mut Instance<M>, what: Count, n: *mut usize) -> CallResult {
    // SAFETY: `n` is null or writable (the caller's contract); `out` checks it.
    let n = unsafe { out(n, "the count pointer") }?;
    let me = i.exchange()?;
    *n = match what {
        Count::ContinuousStates => me.continuous_states(),
        Count::EventIndicators => me.event_indicators(),
    };
    Ok(fmi3OK)
}

/// Refuses a seed or sensitivity whose length is not that of its value references: every
/// variable of this FMU is a scalar.
fn check_len(given: usize, refs: usize, what: &str, of: &str) -> Result<(), Failure> {
    if given == refs {
        return Ok(());
    }
    Err(Failure::error(format!(
        "{what} = {given} but {of} = {refs}: every variable is a scalar, so they must be equal"
    )))
}

/// fmi3GetDirectionalDerivative: `sensitivity = J[unknowns, knowns] * seed`, the model's
/// exact Jacobian of the state derivatives with respect to states and inputs.
///
/// # Safety
/// Each array must hold its announced number of values when not null.
#[allow(clippy::too_many_arguments)]
pub unsafe fn directional_derivative<M: Slave>(
    i: &mut Instance<M>,
    unknowns: *const fmi3ValueReference,
    n_unknowns: usize,
    knowns: *const fmi3ValueReference,
    n_knowns: usize,
    seed: *const fmi3Float64,
    n_seed: usize,
    sensitivity: *mut fmi3Float64,
    n_sensitivity: usize,
) -> CallResult {
    check_len(n_seed, n_knowns, "nSeed", "nKnowns")?;
    check_len(n_sensitivity, n_unknowns, "nSensitivity", "nUnknowns")?;
    // SAFETY: the arrays hold the announced numbers of values when not null (the caller's
    // contract).
    let (unknowns, knowns, seed, sensitivity) = unsafe {
        (
            slice(unknowns, n_unknowns, "unknowns")?,
            slice(knowns, n_knowns, "knowns")?,
            slice(seed, n_seed, "seed")?,
            slice_mut(sensitivity, n_sensitivity, "sensitivity")?,
        )
    };
    i.exchange()?
        .directional_derivative(unknowns, knowns, seed, sensitivity)
}

/// fmi3GetAdjointDerivative: `sensitivity = seed^T * J[unknowns, knowns]`, one column of the
/// Jacobian per known (a directional derivative along it), so the same exact Jacobian as
/// [`directional_derivative`].
///
/// # Safety
/// As for [`directional_derivative`].
#[allow(clippy::too_many_arguments)]
pub unsafe fn adjoint_derivative<M: Slave>(
    i: &mut Instance<M>,
    unknowns: *const fmi3ValueReference,
    n_unknowns: usize,
    knowns: *const fmi3ValueReference,
    n_knowns: usize,
    seed: *const fmi3Float64,
    n_seed: usize,
    sensitivity: *mut fmi3Float64,
    n_sensitivity: usize,
) -> CallResult {
    check_len(n_seed, n_unknowns, "nSeed", "nUnknowns")?;
    check_len(n_sensitivity, n_knowns, "nSensitivity", "nKnowns")?;
    // SAFETY: as in `directional_derivative`.
    let (unknowns, knowns, seed, sensitivity) = unsafe {
        (
            slice(unknowns, n_unknowns, "unknowns")?,
            slice(knowns, n_knowns, "knowns")?,
            slice(seed, n_seed, "seed")?,
            slice_mut(sensitivity, n_sensitivity, "sensitivity")?,
        )
    };
    let me = i.exchange()?;
    let mut column = vec![0.0; unknowns.len()];
    let mut result = vec![0.0; knowns.len()];
    for (r, known) in result.iter_mut().zip(knowns) {
        me.directional_derivative(unknowns, std::slice::from_ref(known), &[1.0], &mut column)?;
        *r = column.iter().zip(seed).map(|(j, s)| j * s).sum();
    }
    // Written only once every column was computed: a refused known leaves the output as it
    // was.
    sensitivity.copy_from_slice(&result);
    Ok(fmi3OK)
}
