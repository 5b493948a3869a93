//! The bodies of the exported functions: decode C arguments and call the instance.

use std::ffi::CStr;

use super::ffi::*;
use super::guard::{out, slice, slice_mut, slice_mut_up_to, slice_up_to, worst};
use super::logging::Logger;
use super::slave::{file_uri_path, CallResult, Failure, Instance, Slave};
use super::state_machine::Interface;
use super::value::{Kind, Value};

/// The Real in a value read from a Real variable.
pub fn real_of(v: Value) -> fmi2Real {
    match v {
        Value::Real(x) => x,
        _ => unreachable!("Real variables hold reals"),
    }
}

/// The Integer in a value read from an Integer variable.
pub fn integer_of(v: Value) -> fmi2Integer {
    match v {
        Value::Integer(i) => i,
        _ => unreachable!("Integer variables hold integers"),
    }
}

/// The Boolean in a value read from a Boolean variable.
pub fn boolean_of(v: Value) -> fmi2Boolean {
    match v {
        Value::Boolean(b) => b as fmi2Boolean,
        _ => unreachable!("Boolean variables hold booleans"),
    }
}

/// Marks FMU-state boxes handed to the master.
pub const STATE_MAGIC: u64 = 0x73_74_61_74_65_5f_65_73; // "state_es"

/// An FMU state as handed to the master; `magic` leads so that checking a foreign pointer reads
/// no more than its first word.
#[repr(C)]
pub struct StateBox<M: Slave> {
    magic: u64,
    snapshot: M::Snapshot,
}

/// A string argument, or None if null or not UTF-8.
///
/// # Safety
/// `s` must be null or a NUL-terminated string.
pub unsafe fn string_arg<'a>(s: fmi2String) -> Option<&'a str> {
    if s.is_null() {
        None
    } else {
        // SAFETY: non-null and NUL-terminated (the caller's contract).
        unsafe { CStr::from_ptr(s) }.to_str().ok()
    }
}

/// fmi2Instantiate: validates every argument before allocating.
///
/// # Safety
/// Pointer arguments must be null or valid as the FMI standard describes.
pub unsafe fn instantiate<M: Slave>(
    name: fmi2String,
    fmu_type: fmi2Type,
    fmu_guid: fmi2String,
    resource_location: fmi2String,
    functions: *const fmi2CallbackFunctions,
    logging_on: fmi2Boolean,
) -> fmi2Component {
    // SAFETY: `functions` is null or points to the master's callback struct (FMI 2.0).
    let Some(functions) = (unsafe { functions.as_ref() }) else {
        return std::ptr::null_mut();
    };
    // SAFETY: `name` is null or a NUL-terminated string (FMI 2.0).
    let given_name = unsafe { string_arg(name) }.unwrap_or("");
    let logger = Logger::new(
        functions.logger,
        functions.componentEnvironment,
        if given_name.is_empty() {
            M::MODEL_IDENTIFIER
        } else {
            given_name
        },
        logging_on != fmi2False,
    );
    let refuse = |why: String| {
        logger.log(fmi2Error, &format!("fmi2Instantiate: {why}"));
        std::ptr::null_mut()
    };
    if given_name.is_empty() {
        return refuse("instanceName must be a non-empty UTF-8 string".into());
    }
    let interface = match fmu_type {
        fmi2CoSimulation => Interface::CoSimulation,
        fmi2ModelExchange if M::MODEL_EXCHANGE => Interface::ModelExchange,
        fmi2ModelExchange => {
            return refuse(format!(
                "fmuType {fmu_type} (fmi2ModelExchange) is not supported: this FMU is Co-Simulation only (fmi2CoSimulation = 1)"
            ))
        }
        _ => {
            return refuse(format!(
                "fmuType {fmu_type} is not an FMI 2.0 interface (fmi2ModelExchange = 0, fmi2CoSimulation = 1)"
            ))
        }
    };
    // SAFETY: `fmu_guid` is null or a NUL-terminated string (FMI 2.0).
    match unsafe { string_arg(fmu_guid) } {
        Some(g) if g == M::guid() => {}
        g => {
            return refuse(format!(
                "GUID {:?} does not match this binary's {} (modelDescription.xml and binary from different builds?)",
                g.unwrap_or("(null)"),
                M::guid()
            ))
        }
    }
    // SAFETY: `resource_location` is null or a NUL-terminated string (FMI 2.0).
    let resources = unsafe { string_arg(resource_location) }.and_then(file_uri_path);
    logger.log(fmi2OK, "fmi2Instantiate: instance created");
    let instance = Instance::<M>::new(logger, resources.as_deref(), interface);
    Box::into_raw(Box::new(instance)) as fmi2Component
}

/// fmi2SetDebugLogging.
///
/// # Safety
/// `categories` must point to `n` strings when not null.
pub unsafe fn set_debug_logging<M: Slave>(
    i: &mut Instance<M>,
    on: fmi2Boolean,
    n: usize,
    categories: *const fmi2String,
) -> CallResult {
    // SAFETY: `categories` holds `n` strings when not null (the caller's contract).
    let cats = unsafe { slice(categories, n, "categories") }?;
    let names = cats
        .iter()
        .map(|&c| {
            // SAFETY: each category is null or a NUL-terminated string (FMI 2.0).
            unsafe { string_arg(c) }
                .map(str::to_string)
                .ok_or_else(|| Failure::error("a category name is NULL or not UTF-8"))
        })
        .collect::<Result<Vec<_>, _>>()?;
    let which = if n == 0 { None } else { Some(names.as_slice()) };
    i.logger
        .set_categories(on != fmi2False, which)
        .map_err(Failure::error)?;
    Ok(fmi2OK)
}

/// fmi2SetupExperiment.
pub fn setup_experiment<M: Slave>(
    i: &mut Instance<M>,
    _tolerance_defined: fmi2Boolean,
    _tolerance: f64,
    start: f64,
    stop_defined: fmi2Boolean,
    stop: f64,
) -> CallResult {
    // The grid is exact to the model's own accuracy: a requested tolerance changes nothing.
    i.model
        .setup_experiment(start, (stop_defined != fmi2False).then_some(stop))
}

/// fmi2GetReal/Integer/Boolean: reads each value reference.
///
/// # Safety
/// `vr` and `out` must hold `n` elements when not null.
pub unsafe fn get<M: Slave, T>(
    i: &mut Instance<M>,
    kind: Kind,
    vr: *const fmi2ValueReference,
    n: usize,
    out: *mut T,
    convert: fn(Value) -> T,
) -> CallResult {
    // SAFETY: `vr` and `out` hold `n` elements when not null (the caller's contract).
    let (vrs, out) = unsafe { (slice(vr, n, "vr")?, slice_mut(out, n, "value")?) };
    for (o, &r) in out.iter_mut().zip(vrs) {
        *o = convert(i.model.get(kind, r)?);
    }
    Ok(fmi2OK)
}

/// fmi2SetReal/Integer/Boolean: writes each value; stops at the first rejected one.
///
/// # Safety
/// `vr` and `values` must hold `n` elements when not null.
pub unsafe fn set<M: Slave, T: Copy>(
    i: &mut Instance<M>,
    kind: Kind,
    vr: *const fmi2ValueReference,
    n: usize,
    values: *const T,
    convert: fn(T) -> Value,
) -> CallResult {
    // SAFETY: `vr` and `values` hold `n` elements when not null (the caller's contract).
    let (vrs, values) = unsafe { (slice(vr, n, "vr")?, slice(values, n, "value")?) };
    let mut status = fmi2OK;
    for (&r, &v) in vrs.iter().zip(values) {
        status = worst(status, i.model.set(kind, r, convert(v))?);
    }
    Ok(status)
}

/// fmi2GetString: reads each value reference; the strings live until the next call.
///
/// # Safety
/// `vr` and `out` must hold `n` elements when not null.
pub unsafe fn get_strings<M: Slave>(
    i: &mut Instance<M>,
    vr: *const fmi2ValueReference,
    n: usize,
    out: *mut fmi2String,
) -> CallResult {
    // SAFETY: `vr` holds `n` elements when not null (the caller's contract).
    let vrs = unsafe { slice(vr, n, "vr") }?;
    if vrs.is_empty() {
        return Ok(fmi2OK);
    }
    // The texts are read before `out` is checked, so a model without String variables names
    // the value reference rather than the array.
    let mut texts = Vec::with_capacity(n);
    for &r in vrs {
        texts.push(i.model.get_string(r)?.as_ptr());
    }
    // SAFETY: `out` holds `n` elements when not null (the caller's contract).
    let out = unsafe { slice_mut(out, n, "value") }?;
    out.copy_from_slice(&texts);
    Ok(fmi2OK)
}

/// fmi2SetString: writes each value; stops at the first rejected one.
///
/// # Safety
/// `vr` and `values` must hold `n` elements when not null, each value null or a
/// NUL-terminated string.
pub unsafe fn set_strings<M: Slave>(
    i: &mut Instance<M>,
    vr: *const fmi2ValueReference,
    n: usize,
    values: *const fmi2String,
) -> CallResult {
    // SAFETY: `vr` holds `n` elements when not null (the caller's contract).
    let vrs = unsafe { slice(vr, n, "vr") }?;
    if vrs.is_empty() {
        return Ok(fmi2OK);
    }
    // SAFETY: `values` holds `n` elements when not null (the caller's contract).
    let values = unsafe { slice(values, n, "value") }?;
    let mut status = fmi2OK;
    for (&r, &v) in vrs.iter().zip(values) {
        // SAFETY: each value is null or a NUL-terminated string (FMI 2.0).
        let text = unsafe { string_arg(v) }
            .ok_or_else(|| Failure::error(format!("value for {r} is NULL or not UTF-8")))?;
        status = worst(status, i.model.set_string(r, text)?);
    }
    Ok(status)
}

/// fmi2SetRealInputDerivatives.
///
/// # Safety
/// Arrays must hold `n` elements when not null.
pub unsafe fn set_input_derivatives<M: Slave>(
    i: &mut Instance<M>,
    vr: *const fmi2ValueReference,
    n: usize,
    order: *const fmi2Integer,
    value: *const fmi2Real,
) -> CallResult {
    // SAFETY: the arrays hold `n` elements when not null (the caller's contract).
    let (vrs, orders, values) = unsafe {
        (
            slice(vr, n, "vr")?,
            slice(order, n, "order")?,
            slice(value, n, "value")?,
        )
    };
    for k in 0..n {
        i.model.set_input_derivative(vrs[k], orders[k], values[k])?;
    }
    Ok(fmi2OK)
}

/// fmi2DoStep.
pub fn do_step<M: Slave>(i: &mut Instance<M>, current: f64, step: f64) -> CallResult {
    i.model.do_step(current, step)
}

/// fmi2GetFMUstate: allocates a new state or overwrites the one given.
///
/// # Safety
/// `state` must be a valid pointer to a state slot.
pub unsafe fn get_state<M: Slave>(i: &mut Instance<M>, state: *mut fmi2FMUstate) -> CallResult {
    // SAFETY: `state` is a valid slot pointer (the caller's contract).
    let slot = unsafe { out(state, "FMUstate pointer") }?;
    let snapshot = i.model.snapshot();
    // SAFETY: the slot holds null or a state the master got from this FMU (FMI 2.0).
    unsafe { store::<M>(slot, snapshot) }
}

/// fmi2SetFMUstate.
///
/// # Safety
/// `state` must be null or a state from fmi2GetFMUstate.
pub unsafe fn set_state<M: Slave>(i: &mut Instance<M>, state: fmi2FMUstate) -> CallResult {
    // SAFETY: `state` is null or a state from fmi2GetFMUstate (the caller's contract).
    let b = unsafe { state_box::<M>(state) }
        .ok_or_else(|| Failure::error("FMUstate is NULL or not a state of this FMU"))?;
    let before = i.model.snapshot();
    i.model.restore(&b.snapshot);
    if !i.interface.states().contains(&i.state()) {
        let wrong = i.state();
        i.model.restore(&before);
        return Err(Failure::error(format!(
            "FMUstate is in state {wrong:?}, which a {:?} instance does not have",
            i.interface
        )));
    }
    Ok(fmi2OK)
}

/// fmi2FreeFMUstate.
///
/// # Safety
/// `state` must be a valid pointer to a state slot.
pub unsafe fn free_state<M: Slave>(state: *mut fmi2FMUstate) -> CallResult {
    // SAFETY: `state` is a valid slot pointer (the caller's contract).
    let slot = unsafe { out(state, "FMUstate pointer") }?;
    if slot.is_null() {
        return Ok(fmi2OK);
    }
    // SAFETY: a non-null slot holds a state the master got from this FMU (FMI 2.0).
    let b = unsafe { state_box::<M>(*slot) }
        .ok_or_else(|| Failure::error("FMUstate is not a state of this FMU"))?;
    b.magic = 0;
    // SAFETY: `b` came from `Box::into_raw` in `store` and is freed once: its magic is
    // cleared and the master's slot set to null.
    drop(unsafe { Box::from_raw(b as *mut StateBox<M>) });
    *slot = std::ptr::null_mut();
    Ok(fmi2OK)
}

/// fmi2SerializedFMUstateSize.
///
/// # Safety
/// `size` must be a valid pointer; `state` null or a state from this FMU.
pub unsafe fn serialized_size<M: Slave>(state: fmi2FMUstate, size: *mut usize) -> CallResult {
    // SAFETY: `state` is null or a state from this FMU (the caller's contract).
    let b = unsafe { state_box::<M>(state) }
        .ok_or_else(|| Failure::error("FMUstate is NULL or not a state of this FMU"))?;
    // SAFETY: `size` is a valid pointer (the caller's contract).
    let size = unsafe { out(size, "size pointer") }?;
    *size = M::serialize(&b.snapshot).len();
    Ok(fmi2OK)
}

/// fmi2SerializeFMUstate.
///
/// # Safety
/// `bytes` must hold `size` bytes; `state` null or a state from this FMU.
pub unsafe fn serialize_state<M: Slave>(
    state: fmi2FMUstate,
    bytes: *mut fmi2Byte,
    size: usize,
) -> CallResult {
    // SAFETY: `state` is null or a state from this FMU (the caller's contract).
    let b = unsafe { state_box::<M>(state) }
        .ok_or_else(|| Failure::error("FMUstate is NULL or not a state of this FMU"))?;
    let data = M::serialize(&b.snapshot);
    if size < data.len() {
        return Err(Failure::error(format!(
            "buffer of {size} bytes is too small for the state ({} bytes, see fmi2SerializedFMUstateSize)",
            data.len()
        )));
    }
    // States may exceed MAX_ARRAY (solver.step = 1e-5 keeps 4 x 1e5 window samples).
    // SAFETY: `bytes` holds `size >= data.len()` bytes (the caller's contract).
    let buffer = unsafe {
        slice_mut_up_to(
            bytes as *mut u8,
            data.len(),
            MAX_STATE_BYTES,
            "serializedState",
        )
    }?;
    buffer.copy_from_slice(&data);
    Ok(fmi2OK)
}

/// fmi2DeSerializeFMUstate: a new state, or the given one overwritten.
///
/// # Safety
/// `bytes` must hold `size` bytes; `state` must be a valid pointer to a state slot.
pub unsafe fn deserialize_state<M: Slave>(
    bytes: *const fmi2Byte,
    size: usize,
    state: *mut fmi2FMUstate,
) -> CallResult {
    // SAFETY: `state` is a valid slot pointer and `bytes` holds `size` bytes (the caller's
    // contract).
    let (slot, data) = unsafe {
        (
            out(state, "FMUstate pointer")?,
            slice_up_to(bytes as *const u8, size, MAX_STATE_BYTES, "serializedState")?,
        )
    };
    let snapshot = M::deserialize(data).map_err(Failure::error)?;
    // SAFETY: the slot holds null or a state the master got from this FMU (FMI 2.0).
    unsafe { store::<M>(slot, snapshot) }
}

/// Puts a snapshot into the master's slot: a new state if the slot is null, else the state it
/// holds is overwritten (FMI 2.0 lets the master reuse a state).
///
/// # Safety
/// `*slot` must be null or a pointer the master got from this FMU.
unsafe fn store<M: Slave>(slot: &mut fmi2FMUstate, snapshot: M::Snapshot) -> CallResult {
    // SAFETY: `*slot` is null or a pointer the master got from this FMU (the caller's
    // contract).
    match unsafe { state_box::<M>(*slot) } {
        Some(existing) => existing.snapshot = snapshot,
        None if slot.is_null() => {
            *slot = Box::into_raw(Box::new(StateBox::<M> {
                magic: STATE_MAGIC,
                snapshot,
            })) as fmi2FMUstate
        }
        None => return Err(Failure::error("FMUstate is not a state of this FMU")),
    }
    Ok(fmi2OK)
}

/// Largest serialized state accepted (a default state is a few tens of kB).
const MAX_STATE_BYTES: usize = 1 << 28;

unsafe fn state_box<'a, M: Slave>(state: fmi2FMUstate) -> Option<&'a mut StateBox<M>> {
    if state.is_null() || !(state as usize).is_multiple_of(std::mem::align_of::<StateBox<M>>()) {
        return None;
    }
    let b = state as *mut StateBox<M>;
    // SAFETY: non-null and aligned; by the caller's contract the memory held a StateBox, whose
    // first field is the magic word: only that word is read before the memory is trusted.
    unsafe { (std::ptr::addr_of!((*b).magic).read() == STATE_MAGIC).then(|| &mut *b) }
}

/// Capabilities this FMU declares false answer with a clear error.
pub fn unsupported(what: &str) -> CallResult {
    Err(Failure::error(format!(
        "{what} is not supported (see the capability flags in modelDescription.xml)"
    )))
}

/// fmi2GetStatus / fmi2Get*Status.
///
/// # Safety
/// `value` must be a valid pointer.
pub unsafe fn status<T>(value: *mut T, answer: Option<T>, kind: fmi2StatusKind) -> CallResult {
    // SAFETY: `value` is a valid pointer (the caller's contract).
    let value = unsafe { out(value, "value pointer") }?;
    match answer {
        Some(a) => {
            *value = a;
            Ok(fmi2OK)
        }
        None => Err(Failure::discard(format!(
            "status kind {kind} is not available for this type (steps are synchronous)"
        ))),
    }
}

/// fmi2FreeInstance (or fmi3FreeInstance: `function`, for the log).
///
/// # Safety
/// `c` must be null or an instance pointer.
pub unsafe fn free_instance<M: Slave>(c: fmi2Component, function: &str) {
    // SAFETY: `c` is null or an instance pointer (the caller's contract).
    if let Some(i) = unsafe { super::guard::instance::<M>(c) } {
        i.logger.log(fmi2OK, &format!("{function}: instance freed"));
        i.magic = 0;
        // SAFETY: `i` came from `Box::into_raw` in `instantiate` and is freed once: its magic
        // is cleared first, so a second fmi2FreeInstance finds no instance.
        drop(unsafe { Box::from_raw(i as *mut Instance<M>) });
    }
}

/// Static strings returned by fmi2GetTypesPlatform and fmi2GetVersion.
pub fn static_str(s: &'static CStr) -> *const fmi2Char {
    s.as_ptr()
}
