//! One instance through the C ABI, with a logger that reads every message the way a C master
//! would (so a bad pointer in a log call is caught by the sanitizer).

use std::ffi::{c_char, c_void, CStr, CString};

use escooter::fmi2::abi::*;
use escooter::fmi2::ffi::*;
use escooter::fmi2::model_description::guid;
use escooter::fmi2::variables::VARIABLES;

unsafe extern "C" fn logger(
    _env: fmi2ComponentEnvironment,
    name: fmi2String,
    status: fmi2Status,
    category: fmi2String,
    format: fmi2String,
    message: *const c_char,
) {
    assert!(
        (fmi2OK..=fmi2Fatal).contains(&status),
        "log status {status}"
    );
    for s in [name, category, format, message] {
        assert!(!s.is_null());
        let _ = CStr::from_ptr(s).to_bytes().len();
    }
    assert_eq!(CStr::from_ptr(format), c"%s");
}

type Variadic = unsafe extern "C" fn(
    fmi2ComponentEnvironment,
    fmi2String,
    fmi2Status,
    fmi2String,
    fmi2String,
    ...
);

type Fixed = unsafe extern "C" fn(
    fmi2ComponentEnvironment,
    fmi2String,
    fmi2Status,
    fmi2String,
    fmi2String,
    *const c_char,
);

/// Callbacks for an instance (the FMU copies them); `logger` takes the first six arguments,
/// as the variadic call passes them in the same registers on x86-64.
pub fn callbacks() -> fmi2CallbackFunctions {
    fmi2CallbackFunctions {
        // SAFETY: see above.
        logger: Some(unsafe { std::mem::transmute::<Fixed, Variadic>(logger) }),
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: std::ptr::null_mut::<c_void>(),
    }
}

/// A status any FMI 2.0 function may return synchronously.
pub fn valid(status: fmi2Status) -> fmi2Status {
    assert!(
        [fmi2OK, fmi2Warning, fmi2Discard, fmi2Error].contains(&status),
        "status {status}"
    );
    status
}

pub fn vr(name: &str) -> u32 {
    VARIABLES
        .iter()
        .find(|v| v.name == name)
        .expect("variable")
        .vr
}

/// A new instance on a short road (quick to initialise); null if refused.
pub fn instantiate(kind: fmi2Type, g: &str) -> fmi2Component {
    let g = CString::new(g).unwrap_or_default();
    let c = unsafe {
        fmi2Instantiate(
            c"fuzz".as_ptr(),
            kind,
            g.as_ptr(),
            std::ptr::null(),
            &callbacks(),
            fmi2False,
            fmi2True,
        )
    };
    if !c.is_null() {
        assert_eq!(
            unsafe { fmi2SetReal(c, &vr("road.length"), 1, &10.0) },
            fmi2OK
        );
    }
    c
}

pub fn new_instance() -> fmi2Component {
    let c = instantiate(fmi2CoSimulation, guid());
    assert!(!c.is_null());
    c
}

/// The bytes of an FMU state.
pub fn serialize(c: fmi2Component, state: fmi2FMUstate) -> Option<Vec<u8>> {
    let mut size = 0;
    if valid(unsafe { fmi2SerializedFMUstateSize(c, state, &mut size) }) != fmi2OK {
        return None;
    }
    let mut bytes = vec![0u8; size];
    let status = unsafe { fmi2SerializeFMUstate(c, state, bytes.as_mut_ptr().cast(), size) };
    (valid(status) == fmi2OK).then_some(bytes)
}

/// A new FMU state from bytes, if accepted.
pub fn deserialize(c: fmi2Component, bytes: &[u8]) -> Option<fmi2FMUstate> {
    let mut state: fmi2FMUstate = std::ptr::null_mut();
    let status =
        unsafe { fmi2DeSerializeFMUstate(c, bytes.as_ptr().cast(), bytes.len(), &mut state) };
    assert_eq!(valid(status) == fmi2OK, !state.is_null());
    (!state.is_null()).then_some(state)
}

pub fn free_state(c: fmi2Component, mut state: fmi2FMUstate) {
    assert_eq!(unsafe { fmi2FreeFMUstate(c, &mut state) }, fmi2OK);
}

/// A state accepted once must come back in a stable form: bytes that load and save to the
/// same bytes again (nothing lost, nothing invented).
pub fn assert_round_trip(c: fmi2Component, state: fmi2FMUstate) {
    let first = serialize(c, state).expect("an accepted state serializes");
    let again = deserialize(c, &first).expect("its own bytes load");
    let second = serialize(c, again).expect("and serialize");
    free_state(c, again);
    assert!(
        first == second,
        "serialize(deserialize(bytes)) changed the bytes"
    );
}
