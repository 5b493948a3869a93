//! fmi2DeSerializeFMUstate on hostile bytes: random ones, and valid states mutated and then
//! (usually) resealed with a correct length and checksum so that the decoder behind the
//! checksum is reached.

use std::sync::OnceLock;

use sha2::{Digest, Sha256};

use super::input::Input;
use super::slave::*;
use escooter::fmi2::abi::*;
use escooter::fmi2::ffi::*;
use escooter::fmi2::variables::{Kind, VARIABLES};

const HEADER: usize = 8 + 4 + 8;
const CHECKSUM: usize = 8;

/// Fixes the length field and the checksum of (possibly mutated) state bytes.
pub fn reseal(bytes: &mut [u8]) {
    if bytes.len() < HEADER + CHECKSUM {
        return;
    }
    let payload = (bytes.len() - HEADER - CHECKSUM) as u64;
    bytes[12..20].copy_from_slice(&payload.to_le_bytes());
    let body = bytes.len() - CHECKSUM;
    let sum = Sha256::digest(&bytes[..body]);
    bytes[body..].copy_from_slice(&sum[..CHECKSUM]);
}

/// Valid states of an instance in each state it can save from, computed once.
pub fn base_states() -> &'static [Vec<u8>] {
    static STATES: OnceLock<Vec<Vec<u8>>> = OnceLock::new();
    STATES.get_or_init(|| {
        let c = new_instance();
        let mut out = Vec::new();
        let mut save = |c| {
            let mut s: fmi2FMUstate = std::ptr::null_mut();
            assert_eq!(unsafe { fmi2GetFMUstate(c, &mut s) }, fmi2OK);
            out.push(serialize(c, s).expect("serialize"));
            free_state(c, s);
        };
        unsafe {
            save(c);
            assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 1, 10.0), fmi2OK);
            assert_eq!(fmi2EnterInitializationMode(c), fmi2OK);
            save(c);
            assert_eq!(fmi2ExitInitializationMode(c), fmi2OK);
            let mut t = 0.0;
            for k in 0..7 {
                let h = 0.0137 * (k + 1) as f64;
                let height = 0.01 * k as f64;
                assert_eq!(fmi2SetReal(c, &vr("road_height"), 1, &height), fmi2OK);
                assert_eq!(
                    fmi2SetRealInputDerivatives(c, &vr("speed"), 1, &1, &0.5),
                    fmi2OK
                );
                assert_eq!(fmi2DoStep(c, t, h, 1), fmi2OK);
                t += h;
            }
            save(c);
            assert_eq!(fmi2Terminate(c), fmi2OK);
            save(c);
            fmi2FreeInstance(c);
        }
        out
    })
}

/// Loads the bytes into a fresh instance and, if accepted, uses the state: a state the FMU
/// accepts must be safe to ride on.
pub fn exercise(bytes: &[u8]) {
    let c = new_instance();
    if let Some(state) = deserialize(c, bytes) {
        assert_round_trip(c, state);
        valid(unsafe { fmi2SetFMUstate(c, state) });
        free_state(c, state);
        ride_a_little(c);
    }
    unsafe { fmi2FreeInstance(c) };
}

/// Reads everything, steps a few times and changes the inputs, whatever state it is in.
pub fn ride_a_little(c: fmi2Component) {
    let read_all = || {
        for v in VARIABLES {
            let status = unsafe {
                match v.kind {
                    Kind::Real => fmi2GetReal(c, &v.vr, 1, &mut 0.0),
                    Kind::Integer => fmi2GetInteger(c, &v.vr, 1, &mut 0),
                    Kind::Boolean => fmi2GetBoolean(c, &v.vr, 1, &mut 0),
                }
            };
            valid(status);
        }
    };
    read_all();
    let mut t = 0.0;
    valid(unsafe { fmi2GetRealStatus(c, fmi2LastSuccessfulTime, &mut t) });
    for h in [0.001, 0.01] {
        valid(unsafe { fmi2SetReal(c, &vr("speed"), 1, &3.0) });
        valid(unsafe { fmi2SetRealInputDerivatives(c, &vr("road_height"), 1, &1, &0.1) });
        if valid(unsafe { fmi2DoStep(c, t, h, 1) }) == fmi2OK {
            t += h;
        }
    }
    read_all();
    valid(unsafe { fmi2Terminate(c) });
    valid(unsafe { fmi2Reset(c) });
}

/// Target `deserialize_bytes`: the input is the serialized state.
pub fn deserialize_bytes(data: &[u8]) {
    exercise(data);
}

/// Target `deserialize_mutated`: byte 0 picks a valid state, byte 1 whether to reseal it;
/// then edits of 10 bytes each (operation, offset, value).
pub fn deserialize_mutated(data: &[u8]) {
    let mut input = Input::new(data);
    let bases = base_states();
    let mut bytes = bases[input.below(bases.len())].clone();
    let reseal_after = !input.u8().is_multiple_of(8);
    while !input.is_empty() && !bytes.is_empty() {
        let op = input.u8();
        let at = input.u32() as usize % bytes.len();
        let value: [u8; 8] = input.bytes();
        let word = |bytes: &mut Vec<u8>, w: [u8; 8]| {
            let end = (at + 8).min(bytes.len());
            bytes[at..end].copy_from_slice(&w[..end - at]);
        };
        match op % 8 {
            0 => bytes[at] ^= value[0],
            1 => bytes[at] = value[0],
            2 => word(&mut bytes, value),
            3 => word(&mut bytes, Input::new(&value).f64().to_le_bytes()),
            4 => bytes.truncate(at),
            5 => drop(bytes.splice(at..at, value)),
            6 => drop(bytes.drain(at..(at + 8).min(bytes.len()))),
            // Small counts and codes, for length prefixes and enum bytes.
            _ => word(&mut bytes, (value[0] as u64).to_le_bytes()),
        }
    }
    if reseal_after {
        reseal(&mut bytes);
    }
    exercise(&bytes);
}
