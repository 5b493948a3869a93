//! A trivial FMI 2.0 Co-Simulation FMU (modelIdentifier `null`): one Real input `u`
//! (value reference 0), one Real output `y` (value reference 1) equal to `u`, and a doStep that
//! does nothing and returns fmi2OK. tools/bench-e2e runs the same master loop on it and on the
//! escooter FMU, so the difference is what the escooter FMU itself costs.
//!
//! Every function of the FMI 2.0 common and Co-Simulation API is exported (fmpy binds them all);
//! the optional ones (FMU state, directional derivatives, status queries) return fmi2Error.

#![allow(non_snake_case, clippy::missing_safety_doc)]

use std::ffi::{c_char, c_int, c_uint, c_void};
use std::ptr;

type Component = *mut c_void;
type Status = c_int;
type ValueReference = c_uint;

const OK: Status = 0;
const ERROR: Status = 3;

/// The whole state of an instance.
struct Instance {
    u: f64,
    y: f64,
}

unsafe fn instance<'a>(c: Component) -> Option<&'a mut Instance> {
    (c as *mut Instance).as_mut()
}

/// `vr`/`value` as slices; `None` for null pointers with `n > 0`.
unsafe fn slices<'a, T, U>(
    vr: *const ValueReference,
    n: usize,
    value: *mut T,
) -> Option<(&'a [ValueReference], &'a mut [U])> {
    if n == 0 {
        return Some((&[], &mut []));
    }
    if vr.is_null() || value.is_null() {
        return None;
    }
    Some((
        std::slice::from_raw_parts(vr, n),
        std::slice::from_raw_parts_mut(value as *mut U, n),
    ))
}

#[no_mangle]
pub extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
    c"default".as_ptr()
}

#[no_mangle]
pub extern "C" fn fmi2GetVersion() -> *const c_char {
    c"2.0".as_ptr()
}

#[no_mangle]
pub extern "C" fn fmi2SetDebugLogging(
    c: Component,
    _on: c_int,
    _n: usize,
    _cats: *const *const c_char,
) -> Status {
    if c.is_null() {
        ERROR
    } else {
        OK
    }
}

#[no_mangle]
pub extern "C" fn fmi2Instantiate(
    _name: *const c_char,
    fmu_type: c_int,
    _guid: *const c_char,
    _resources: *const c_char,
    _functions: *const c_void,
    _visible: c_int,
    _logging_on: c_int,
) -> Component {
    if fmu_type != 1 {
        return ptr::null_mut(); // Co-Simulation only
    }
    Box::into_raw(Box::new(Instance { u: 0.0, y: 0.0 })) as Component
}

#[no_mangle]
pub unsafe extern "C" fn fmi2FreeInstance(c: Component) {
    if !c.is_null() {
        drop(Box::from_raw(c as *mut Instance));
    }
}

#[no_mangle]
pub extern "C" fn fmi2SetupExperiment(
    c: Component,
    _tol_def: c_int,
    _tol: f64,
    _start: f64,
    _stop_def: c_int,
    _stop: f64,
) -> Status {
    if c.is_null() {
        ERROR
    } else {
        OK
    }
}

#[no_mangle]
pub extern "C" fn fmi2EnterInitializationMode(c: Component) -> Status {
    if c.is_null() {
        ERROR
    } else {
        OK
    }
}

#[no_mangle]
pub extern "C" fn fmi2ExitInitializationMode(c: Component) -> Status {
    if c.is_null() {
        ERROR
    } else {
        OK
    }
}

#[no_mangle]
pub extern "C" fn fmi2Terminate(c: Component) -> Status {
    if c.is_null() {
        ERROR
    } else {
        OK
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi2Reset(c: Component) -> Status {
    match instance(c) {
        Some(inst) => {
            *inst = Instance { u: 0.0, y: 0.0 };
            OK
        }
        None => ERROR,
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetReal(
    c: Component,
    vr: *const ValueReference,
    n: usize,
    value: *mut f64,
) -> Status {
    let (Some(inst), Some((vr, value))) = (instance(c), slices::<f64, f64>(vr, n, value)) else {
        return ERROR;
    };
    for (r, v) in vr.iter().zip(value.iter_mut()) {
        *v = match r {
            0 => inst.u,
            1 => inst.y,
            _ => return ERROR,
        };
    }
    OK
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetReal(
    c: Component,
    vr: *const ValueReference,
    n: usize,
    value: *const f64,
) -> Status {
    let (Some(inst), Some((vr, value))) =
        (instance(c), slices::<f64, f64>(vr, n, value as *mut f64))
    else {
        return ERROR;
    };
    for (r, v) in vr.iter().zip(value.iter()) {
        match r {
            0 => {
                inst.u = *v;
                inst.y = *v;
            }
            _ => return ERROR,
        }
    }
    OK
}

/// Integer, Boolean and String accessors: there are no such variables, so only `n == 0` is OK.
macro_rules! no_variables {
    ($($name:ident($t:ty)),* $(,)?) => {$(
        #[no_mangle]
        pub extern "C" fn $name(c: Component, _vr: *const ValueReference, n: usize, _value: $t) -> Status {
            if c.is_null() || n != 0 { ERROR } else { OK }
        }
    )*};
}

no_variables!(
    fmi2GetInteger(*mut c_int),
    fmi2GetBoolean(*mut c_int),
    fmi2GetString(*mut *const c_char),
    fmi2SetInteger(*const c_int),
    fmi2SetBoolean(*const c_int),
    fmi2SetString(*const *const c_char),
);

#[no_mangle]
pub extern "C" fn fmi2DoStep(c: Component, _t: f64, _h: f64, _no_set_prior: c_int) -> Status {
    if c.is_null() {
        ERROR
    } else {
        OK
    }
}

#[no_mangle]
pub extern "C" fn fmi2CancelStep(_c: Component) -> Status {
    ERROR
}

// Optional capabilities, declared unsupported in modelDescription.xml.

#[no_mangle]
pub extern "C" fn fmi2GetFMUstate(_c: Component, _state: *mut *mut c_void) -> Status {
    ERROR
}

#[no_mangle]
pub extern "C" fn fmi2SetFMUstate(_c: Component, _state: *mut c_void) -> Status {
    ERROR
}

#[no_mangle]
pub extern "C" fn fmi2FreeFMUstate(_c: Component, _state: *mut *mut c_void) -> Status {
    ERROR
}

#[no_mangle]
pub extern "C" fn fmi2SerializedFMUstateSize(
    _c: Component,
    _state: *mut c_void,
    _size: *mut usize,
) -> Status {
    ERROR
}

#[no_mangle]
pub extern "C" fn fmi2SerializeFMUstate(
    _c: Component,
    _state: *mut c_void,
    _bytes: *mut c_char,
    _size: usize,
) -> Status {
    ERROR
}

#[no_mangle]
pub extern "C" fn fmi2DeSerializeFMUstate(
    _c: Component,
    _bytes: *const c_char,
    _size: usize,
    _state: *mut *mut c_void,
) -> Status {
    ERROR
}

#[no_mangle]
pub extern "C" fn fmi2GetDirectionalDerivative(
    _c: Component,
    _unknown: *const ValueReference,
    _n_unknown: usize,
    _known: *const ValueReference,
    _n_known: usize,
    _dv_known: *const f64,
    _dv_unknown: *mut f64,
) -> Status {
    ERROR
}

#[no_mangle]
pub extern "C" fn fmi2SetRealInputDerivatives(
    _c: Component,
    _vr: *const ValueReference,
    _n: usize,
    _order: *const c_int,
    _value: *const f64,
) -> Status {
    ERROR
}

#[no_mangle]
pub extern "C" fn fmi2GetRealOutputDerivatives(
    _c: Component,
    _vr: *const ValueReference,
    _n: usize,
    _order: *const c_int,
    _value: *mut f64,
) -> Status {
    ERROR
}

#[no_mangle]
pub extern "C" fn fmi2GetStatus(_c: Component, _kind: c_int, _value: *mut Status) -> Status {
    ERROR
}

#[no_mangle]
pub extern "C" fn fmi2GetRealStatus(_c: Component, _kind: c_int, _value: *mut f64) -> Status {
    ERROR
}

#[no_mangle]
pub extern "C" fn fmi2GetIntegerStatus(_c: Component, _kind: c_int, _value: *mut c_int) -> Status {
    ERROR
}

#[no_mangle]
pub extern "C" fn fmi2GetBooleanStatus(_c: Component, _kind: c_int, _value: *mut c_int) -> Status {
    ERROR
}

#[no_mangle]
pub extern "C" fn fmi2GetStringStatus(
    _c: Component,
    _kind: c_int,
    _value: *mut *const c_char,
) -> Status {
    ERROR
}
