//! The bodies of the exported FMI 3.0 functions: decode the C arguments, check what FMI 3.0
//! adds (array lengths, the FMI 3.0 type of each value reference, the step's output
//! arguments) and call the instance. FMU states are the FMI 2.0 plumbing's.

use std::path::Path;

use super::ffi::*;
use super::guard::{out, slice, slice_mut};
use super::slave::{Fmi3Slave, Type3};
use crate::fmi2::calls::string_arg;
use crate::fmi2::guard::worst;
use crate::fmi2::logging::Logger;
use crate::fmi2::slave::{CallResult, Failure, Instance};
use crate::fmi2::state_machine::Interface;
use crate::fmi2::value::Value;
use crate::fmi2::wording::article;

/// fmi3InstantiateCoSimulation: validates every argument before allocating.
///
/// # Safety
/// String arguments must be null or NUL-terminated; the callback, if given, must be callable
/// with `environment` for the instance's life.
#[allow(clippy::too_many_arguments)]
pub unsafe fn instantiate<M: Fmi3Slave>(
    name: fmi3String,
    token: fmi3String,
    resource_path: fmi3String,
    event_mode_used: bool,
    n_required_intermediate: usize,
    environment: fmi3InstanceEnvironment,
    log_message: fmi3LogMessageCallback,
    logging_on: bool,
) -> fmi3Instance {
    let cs_arguments = || {
        if event_mode_used {
            return Err(
                "eventModeUsed = true, but this FMU has no Event Mode in Co-Simulation (hasEventMode = false)"
                    .into(),
            );
        }
        if n_required_intermediate > 0 {
            return Err(format!(
                "{n_required_intermediate} requiredIntermediateVariables given, but this FMU offers no intermediate update (providesIntermediateUpdate = false)"
            ));
        }
        Ok(())
    };
    let callbacks = Callbacks {
        environment,
        log_message,
        logging_on,
    };
    // SAFETY: the caller's contract is that of `new_instance`.
    unsafe {
        new_instance::<M>(
            "fmi3InstantiateCoSimulation",
            Interface::CoSimulation,
            [name, token, resource_path],
            callbacks,
            cs_arguments,
        )
    }
}

/// The master's logger callback of an instance about to be created.
pub struct Callbacks {
    /// Passed back with every message.
    pub environment: fmi3InstanceEnvironment,
    /// The master's logger, if any.
    pub log_message: fmi3LogMessageCallback,
    /// The instantiation's loggingOn.
    pub logging_on: bool,
}

/// What every instantiation function checks before allocating (a non-empty name, this
/// binary's instantiation token, the interface's own arguments in `check`), then a new
/// instance of `interface`; NULL, with the reason logged, if anything is wrong.
///
/// # Safety
/// `strings` (instanceName, instantiationToken, resourcePath) must be null or NUL-terminated;
/// the callback, if given, must be callable with the environment for the instance's life.
pub unsafe fn new_instance<M: Fmi3Slave>(
    function: &str,
    interface: Interface,
    strings: [fmi3String; 3],
    callbacks: Callbacks,
    check: impl FnOnce() -> Result<(), String>,
) -> fmi3Instance {
    let [name, token, resource_path] = strings;
    // SAFETY: `name` is null or a NUL-terminated string (FMI 3.0).
    let given_name = unsafe { string_arg(name) }.unwrap_or("");
    let shown = if given_name.is_empty() {
        M::MODEL_IDENTIFIER
    } else {
        given_name
    };
    let logger = Logger::fmi3(
        callbacks.log_message,
        callbacks.environment,
        shown,
        callbacks.logging_on,
    );
    let refuse = |why: String| {
        logger.log(fmi3Error, &format!("{function}: {why}"));
        std::ptr::null_mut()
    };
    if given_name.is_empty() {
        return refuse("instanceName must be a non-empty UTF-8 string".into());
    }
    // SAFETY: `token` is null or a NUL-terminated string (FMI 3.0).
    match unsafe { string_arg(token) } {
        Some(t) if t == M::instantiation_token() => {}
        t => {
            return refuse(format!(
                "instantiationToken {:?} does not match this binary's {} (modelDescription.xml and binary from different builds?)",
                t.unwrap_or("(null)"),
                M::instantiation_token()
            ))
        }
    }
    if interface == Interface::ModelExchange && !M::MODEL_EXCHANGE {
        return refuse("this FMU implements FMI 3.0 Co-Simulation only".into());
    }
    if let Err(why) = check() {
        return refuse(why);
    }
    // SAFETY: `resource_path` is null or a NUL-terminated string (FMI 3.0): a directory path.
    let resources = unsafe { string_arg(resource_path) }.map(Path::new);
    logger.log(fmi3OK, &format!("{function}: instance created"));
    Box::into_raw(Box::new(Instance::<M>::new(logger, resources, interface))) as fmi3Instance
}

/// fmi3InstantiateScheduledExecution: logs why not and returns NULL.
///
/// # Safety
/// As for [`instantiate`].
pub unsafe fn refuse_instantiation<M: Fmi3Slave>(
    function: &str,
    name: fmi3String,
    environment: fmi3InstanceEnvironment,
    log_message: fmi3LogMessageCallback,
) -> fmi3Instance {
    // SAFETY: `name` is null or a NUL-terminated string (FMI 3.0).
    let name = unsafe { string_arg(name) }.unwrap_or(M::MODEL_IDENTIFIER);
    Logger::fmi3(log_message, environment, name, false).log(
        fmi3Error,
        &format!(
            "{function}: this FMU implements FMI 3.0 Co-Simulation and Model Exchange only (use fmi3InstantiateCoSimulation or fmi3InstantiateModelExchange)"
        ),
    );
    std::ptr::null_mut()
}

/// fmi3EnterInitializationMode: the experiment of FMI 2.0's fmi2SetupExperiment, then
/// Initialization Mode.
pub fn enter_initialization<M: Fmi3Slave>(
    i: &mut Instance<M>,
    start: f64,
    stop_defined: bool,
    stop: f64,
) -> CallResult {
    // The grid is exact to the model's own accuracy: a requested tolerance changes nothing.
    i.model
        .setup_experiment(start, stop_defined.then_some(stop))?;
    i.enter_initialization()
}

/// Refuses arrays whose two lengths differ: every variable of this FMU is a scalar.
fn check_lengths(n_vr: usize, n_values: usize) -> Result<(), Failure> {
    if n_vr == n_values {
        return Ok(());
    }
    Err(Failure::error(format!(
        "nValues = {n_values} but nValueReferences = {n_vr}: every variable is a scalar, so they must be equal"
    )))
}

/// Refuses a value reference that is not a variable of type `want`.
fn check_type<M: Fmi3Slave>(vr: u32, want: Type3) -> Result<(), Failure> {
    let found = if vr == M::TIME_VR {
        Some(Type3::Float64)
    } else {
        M::type_of(vr)
    };
    match found {
        Some(t) if t == want => Ok(()),
        Some(t) => Err(Failure::error(format!(
            "value reference {vr} is {} {} variable, not {} {} (use fmi3{}{})",
            article(t.tag()),
            t.tag(),
            article(want.tag()),
            want.tag(),
            "Get/Set",
            t.accessor()
        ))),
        None => Err(Failure::error(format!(
            "no {} variable has value reference {vr}",
            want.tag()
        ))),
    }
}

/// fmi3Get{Float64, Int32, Int64, Boolean}: reads each value reference.
///
/// # Safety
/// `vr` must hold `n_vr` and `values` `n_values` elements when not null.
pub unsafe fn get<M: Fmi3Slave, T>(
    i: &mut Instance<M>,
    want: Type3,
    vr: *const fmi3ValueReference,
    n_vr: usize,
    values: *mut T,
    n_values: usize,
    convert: fn(Value) -> T,
) -> CallResult {
    check_lengths(n_vr, n_values)?;
    let kind = want.kind().expect("scalar types only");
    // SAFETY: the arrays hold `n_vr` = `n_values` elements when not null (the caller's
    // contract).
    let (vrs, values) = unsafe {
        (
            slice(vr, n_vr, "valueReferences")?,
            slice_mut(values, n_values, "values")?,
        )
    };
    for (v, &r) in values.iter_mut().zip(vrs) {
        check_type::<M>(r, want)?;
        *v = convert(if r == M::TIME_VR {
            Value::Real(i.time())
        } else {
            i.model.get(kind, r)?
        });
    }
    Ok(fmi3OK)
}

/// fmi3Set{Float64, Int32, Int64, Boolean}: writes each value; stops at the first rejected
/// one.
///
/// # Safety
/// `vr` must hold `n_vr` and `values` `n_values` elements when not null.
pub unsafe fn set<M: Fmi3Slave, T: Copy>(
    i: &mut Instance<M>,
    want: Type3,
    vr: *const fmi3ValueReference,
    n_vr: usize,
    values: *const T,
    n_values: usize,
    convert: fn(T) -> Result<Value, String>,
) -> CallResult {
    check_lengths(n_vr, n_values)?;
    let kind = want.kind().expect("scalar types only");
    // SAFETY: as in `get`.
    let (vrs, values) = unsafe {
        (
            slice(vr, n_vr, "valueReferences")?,
            slice(values, n_values, "values")?,
        )
    };
    let mut status = fmi3OK;
    for (&r, &v) in vrs.iter().zip(values) {
        check_type::<M>(r, want)?;
        if r == M::TIME_VR {
            return Err(Failure::error(
                "time is the independent variable: the master sets it through fmi3DoStep or fmi3SetTime",
            ));
        }
        let value =
            convert(v).map_err(|why| Failure::discard(format!("value reference {r}: {why}")))?;
        status = worst(status, i.model.set(kind, r, value)?);
    }
    Ok(status)
}

/// fmi3GetString: reads each value reference; the strings live until the next call.
///
/// # Safety
/// As for [`get`].
pub unsafe fn get_strings<M: Fmi3Slave>(
    i: &mut Instance<M>,
    vr: *const fmi3ValueReference,
    n_vr: usize,
    values: *mut fmi3String,
    n_values: usize,
) -> CallResult {
    check_lengths(n_vr, n_values)?;
    // SAFETY: `vr` holds `n_vr` elements when not null (the caller's contract).
    for &r in unsafe { slice(vr, n_vr, "valueReferences") }? {
        check_type::<M>(r, Type3::String)?;
    }
    // SAFETY: the caller's contract is that of the FMI 2.0 body.
    unsafe { crate::fmi2::calls::get_strings(i, vr, n_vr, values) }
}

/// fmi3SetString: writes each value; stops at the first rejected one.
///
/// # Safety
/// As for [`set`]; each value null or a NUL-terminated string.
pub unsafe fn set_strings<M: Fmi3Slave>(
    i: &mut Instance<M>,
    vr: *const fmi3ValueReference,
    n_vr: usize,
    values: *const fmi3String,
    n_values: usize,
) -> CallResult {
    check_lengths(n_vr, n_values)?;
    // SAFETY: `vr` holds `n_vr` elements when not null (the caller's contract).
    for &r in unsafe { slice(vr, n_vr, "valueReferences") }? {
        check_type::<M>(r, Type3::String)?;
    }
    // SAFETY: the caller's contract is that of the FMI 2.0 body.
    unsafe { crate::fmi2::calls::set_strings(i, vr, n_vr, values) }
}

/// Get and set functions of a type the FMU has no variable of: an empty call does nothing,
/// any value reference is unknown.
///
/// # Safety
/// `vr` must hold `n_vr` elements when not null.
pub unsafe fn no_such_type(
    type_name: &str,
    vr: *const fmi3ValueReference,
    n_vr: usize,
) -> CallResult {
    // SAFETY: `vr` holds `n_vr` elements when not null (the caller's contract).
    match unsafe { slice(vr, n_vr, "valueReferences") }?.first() {
        None => Ok(fmi3OK),
        Some(r) => Err(Failure::error(format!(
            "no {type_name} variable has value reference {r} (this FMU has no {type_name} variables)"
        ))),
    }
}

/// fmi3DoStep: every output argument is set whatever the outcome. Steps always run to their
/// end (no early return, no event handling); an error leaves the instance at its last time.
///
/// # Safety
/// The four output pointers must be null or writable.
#[allow(clippy::too_many_arguments)]
pub unsafe fn do_step<M: Fmi3Slave>(
    i: &mut Instance<M>,
    current: f64,
    step: f64,
    event_handling_needed: *mut fmi3Boolean,
    terminate_simulation: *mut fmi3Boolean,
    early_return: *mut fmi3Boolean,
    last_successful_time: *mut fmi3Float64,
) -> CallResult {
    // SAFETY: each pointer is null or writable (the caller's contract); `out` refuses null
    // and misaligned ones before the step.
    let (event, terminate, early, last) = unsafe {
        (
            out(event_handling_needed, "eventHandlingNeeded")?,
            out(terminate_simulation, "terminateSimulation")?,
            out(early_return, "earlyReturn")?,
            out(last_successful_time, "lastSuccessfulTime")?,
        )
    };
    let result = i.model.do_step(current, step);
    *event = fmi3False;
    *early = fmi3False;
    // The model never discards a step; should it, it could not continue the ride.
    *terminate = u8::from(matches!(&result, Err(f) if f.status == fmi3Discard));
    *last = i.time();
    result
}

/// fmi3SetDebugLogging.
///
/// # Safety
/// `categories` must point to `n` strings when not null.
pub unsafe fn set_debug_logging<M: Fmi3Slave>(
    i: &mut Instance<M>,
    on: fmi3Boolean,
    n: usize,
    categories: *const fmi3String,
) -> CallResult {
    // SAFETY: the caller's contract is that of the FMI 2.0 body.
    unsafe { crate::fmi2::calls::set_debug_logging(i, i32::from(on != 0), n, categories) }
}

/// Capabilities this FMU declares false answer with a clear error.
pub fn unsupported(what: &str) -> CallResult {
    Err(Failure::error(format!(
        "{what} is not supported (see the capability flags in modelDescription.xml)"
    )))
}

/// A Float64 read.
pub fn float64_of(v: Value) -> fmi3Float64 {
    crate::fmi2::calls::real_of(v)
}

/// An Int32 read.
pub fn int32_of(v: Value) -> fmi3Int32 {
    crate::fmi2::calls::integer_of(v)
}

/// An enumeration read as Int64.
pub fn int64_of(v: Value) -> fmi3Int64 {
    i64::from(crate::fmi2::calls::integer_of(v))
}

/// A Boolean read, as the byte of a C `bool`.
pub fn boolean_of(v: Value) -> fmi3Boolean {
    u8::from(matches!(v, Value::Boolean(true)))
}

/// A Float64 to write.
pub fn float64(x: fmi3Float64) -> Result<Value, String> {
    Ok(Value::Real(x))
}

/// An Int32 to write.
pub fn int32(x: fmi3Int32) -> Result<Value, String> {
    Ok(Value::Integer(x))
}

/// An enumeration value to write, given as Int64.
pub fn int64(x: fmi3Int64) -> Result<Value, String> {
    i32::try_from(x)
        .map(Value::Integer)
        .map_err(|_| format!("{x} is not a value of the enumeration"))
}

/// A Boolean to write: any byte but 0 is true, as C reads a `bool`.
pub fn boolean(x: fmi3Boolean) -> Result<Value, String> {
    Ok(Value::Boolean(x != 0))
}
