//! The bodies of the exported functions: decode C arguments and call the instance.

use std::ffi::CStr;

use super::ffi::*;
use super::guard::{out, slice, slice_mut, slice_mut_up_to, slice_up_to, worst};
use super::instance::{CallResult, Failure, Instance, Snapshot};
use super::logging::Logger;
use super::model_description::guid;
use super::serialize::{deserialize, serialize};
use super::variables::{Kind, Value};

/// Marks FMU-state boxes handed to the master.
pub const STATE_MAGIC: u64 = 0x73_74_61_74_65_5f_65_73; // "state_es"

/// An FMU state as handed to the master; `magic` leads so that checking a foreign pointer reads
/// no more than its first word.
#[repr(C)]
pub struct StateBox {
    magic: u64,
    snapshot: Snapshot,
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
pub unsafe fn instantiate(
    name: fmi2String,
    fmu_type: fmi2Type,
    fmu_guid: fmi2String,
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
            "escooter"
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
    if fmu_type != fmi2CoSimulation {
        return refuse(format!(
            "fmuType {fmu_type} is not supported: this FMU is Co-Simulation only (fmi2CoSimulation = 1)"
        ));
    }
    // SAFETY: `fmu_guid` is null or a NUL-terminated string (FMI 2.0).
    match unsafe { string_arg(fmu_guid) } {
        Some(g) if g == guid() => {}
        g => {
            return refuse(format!(
                "GUID {:?} does not match this binary's {} (modelDescription.xml and binary from different builds?)",
                g.unwrap_or("(null)"),
                guid()
            ))
        }
    }
    logger.log(fmi2OK, "fmi2Instantiate: instance created");
    Box::into_raw(Box::new(Instance::new(logger))) as fmi2Component
}

/// fmi2SetDebugLogging.
///
/// # Safety
/// `categories` must point to `n` strings when not null.
pub unsafe fn set_debug_logging(
    i: &mut Instance,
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
pub fn setup_experiment(
    i: &mut Instance,
    _tolerance_defined: fmi2Boolean,
    _tolerance: f64,
    start: f64,
    stop_defined: fmi2Boolean,
    stop: f64,
) -> CallResult {
    // The grid is exact to the model's own accuracy: a requested tolerance changes nothing.
    i.setup_experiment(start, (stop_defined != fmi2False).then_some(stop))
}

/// fmi2GetReal/Integer/Boolean: reads each value reference.
///
/// # Safety
/// `vr` and `out` must hold `n` elements when not null.
pub unsafe fn get<T>(
    i: &mut Instance,
    kind: Kind,
    vr: *const fmi2ValueReference,
    n: usize,
    out: *mut T,
    convert: fn(Value) -> T,
) -> CallResult {
    // SAFETY: `vr` and `out` hold `n` elements when not null (the caller's contract).
    let (vrs, out) = unsafe { (slice(vr, n, "vr")?, slice_mut(out, n, "value")?) };
    for (o, &r) in out.iter_mut().zip(vrs) {
        *o = convert(i.get(kind, r)?);
    }
    Ok(fmi2OK)
}

/// fmi2SetReal/Integer/Boolean: writes each value; stops at the first rejected one.
///
/// # Safety
/// `vr` and `values` must hold `n` elements when not null.
pub unsafe fn set<T: Copy>(
    i: &mut Instance,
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
        status = worst(status, i.set(kind, r, convert(v))?);
    }
    Ok(status)
}

/// fmi2GetString/fmi2SetString: the model has no String variables.
///
/// # Safety
/// `vr` must hold `n` elements when not null.
pub unsafe fn strings(vr: *const fmi2ValueReference, n: usize) -> CallResult {
    // SAFETY: `vr` holds `n` elements when not null (the caller's contract).
    match unsafe { slice(vr, n, "vr") }?.first() {
        None => Ok(fmi2OK),
        Some(r) => Err(Failure::error(format!(
            "no String variable has value reference {r}"
        ))),
    }
}

/// fmi2SetRealInputDerivatives.
///
/// # Safety
/// Arrays must hold `n` elements when not null.
pub unsafe fn set_input_derivatives(
    i: &mut Instance,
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
        i.set_input_derivative(vrs[k], orders[k], values[k])?;
    }
    Ok(fmi2OK)
}

/// fmi2DoStep.
pub fn do_step(i: &mut Instance, current: f64, step: f64) -> CallResult {
    i.do_step(current, step)
}

/// fmi2GetFMUstate: allocates a new state or overwrites the one given.
///
/// # Safety
/// `state` must be a valid pointer to a state slot.
pub unsafe fn get_state(i: &mut Instance, state: *mut fmi2FMUstate) -> CallResult {
    // SAFETY: `state` is a valid slot pointer (the caller's contract).
    let slot = unsafe { out(state, "FMUstate pointer") }?;
    let snapshot = i.snapshot();
    // SAFETY: the slot holds null or a state the master got from this FMU (FMI 2.0).
    unsafe { store(slot, snapshot) }
}

/// fmi2SetFMUstate.
///
/// # Safety
/// `state` must be null or a state from fmi2GetFMUstate.
pub unsafe fn set_state(i: &mut Instance, state: fmi2FMUstate) -> CallResult {
    // SAFETY: `state` is null or a state from fmi2GetFMUstate (the caller's contract).
    let b = unsafe { state_box(state) }
        .ok_or_else(|| Failure::error("FMUstate is NULL or not a state of this FMU"))?;
    i.restore(&b.snapshot);
    Ok(fmi2OK)
}

/// fmi2FreeFMUstate.
///
/// # Safety
/// `state` must be a valid pointer to a state slot.
pub unsafe fn free_state(state: *mut fmi2FMUstate) -> CallResult {
    // SAFETY: `state` is a valid slot pointer (the caller's contract).
    let slot = unsafe { out(state, "FMUstate pointer") }?;
    if slot.is_null() {
        return Ok(fmi2OK);
    }
    // SAFETY: a non-null slot holds a state the master got from this FMU (FMI 2.0).
    let b = unsafe { state_box(*slot) }
        .ok_or_else(|| Failure::error("FMUstate is not a state of this FMU"))?;
    b.magic = 0;
    // SAFETY: `b` came from `Box::into_raw` in `store` and is freed once: its magic is
    // cleared and the master's slot set to null.
    drop(unsafe { Box::from_raw(b as *mut StateBox) });
    *slot = std::ptr::null_mut();
    Ok(fmi2OK)
}

/// fmi2SerializedFMUstateSize.
///
/// # Safety
/// `size` must be a valid pointer; `state` null or a state from this FMU.
pub unsafe fn serialized_size(state: fmi2FMUstate, size: *mut usize) -> CallResult {
    // SAFETY: `state` is null or a state from this FMU (the caller's contract).
    let b = unsafe { state_box(state) }
        .ok_or_else(|| Failure::error("FMUstate is NULL or not a state of this FMU"))?;
    // SAFETY: `size` is a valid pointer (the caller's contract).
    let size = unsafe { out(size, "size pointer") }?;
    *size = serialize(&b.snapshot).len();
    Ok(fmi2OK)
}

/// fmi2SerializeFMUstate.
///
/// # Safety
/// `bytes` must hold `size` bytes; `state` null or a state from this FMU.
pub unsafe fn serialize_state(
    state: fmi2FMUstate,
    bytes: *mut fmi2Byte,
    size: usize,
) -> CallResult {
    // SAFETY: `state` is null or a state from this FMU (the caller's contract).
    let b = unsafe { state_box(state) }
        .ok_or_else(|| Failure::error("FMUstate is NULL or not a state of this FMU"))?;
    let data = serialize(&b.snapshot);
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
pub unsafe fn deserialize_state(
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
    let snapshot = deserialize(data).map_err(Failure::error)?;
    // SAFETY: the slot holds null or a state the master got from this FMU (FMI 2.0).
    unsafe { store(slot, snapshot) }
}

/// Puts a snapshot into the master's slot: a new state if the slot is null, else the state it
/// holds is overwritten (FMI 2.0 lets the master reuse a state).
///
/// # Safety
/// `*slot` must be null or a pointer the master got from this FMU.
unsafe fn store(slot: &mut fmi2FMUstate, snapshot: Snapshot) -> CallResult {
    // SAFETY: `*slot` is null or a pointer the master got from this FMU (the caller's
    // contract).
    match unsafe { state_box(*slot) } {
        Some(existing) => existing.snapshot = snapshot,
        None if slot.is_null() => {
            *slot = Box::into_raw(Box::new(StateBox {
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

unsafe fn state_box<'a>(state: fmi2FMUstate) -> Option<&'a mut StateBox> {
    if state.is_null() || !(state as usize).is_multiple_of(std::mem::align_of::<StateBox>()) {
        return None;
    }
    let b = state as *mut StateBox;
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

/// fmi2FreeInstance.
///
/// # Safety
/// `c` must be null or an instance pointer.
pub unsafe fn free_instance(c: fmi2Component) {
    // SAFETY: `c` is null or an instance pointer (the caller's contract).
    if let Some(i) = unsafe { super::guard::instance(c) } {
        i.logger.log(fmi2OK, "fmi2FreeInstance: instance freed");
        i.magic = 0;
        // SAFETY: `i` came from `Box::into_raw` in `instantiate` and is freed once: its magic
        // is cleared first, so a second fmi2FreeInstance finds no instance.
        drop(unsafe { Box::from_raw(i as *mut Instance) });
    }
}

/// Static strings returned by fmi2GetTypesPlatform and fmi2GetVersion.
pub fn static_str(s: &'static CStr) -> *const fmi2Char {
    s.as_ptr()
}
