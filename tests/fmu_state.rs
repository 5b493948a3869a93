//! FMU state: rollback, serialisation round trips into a fresh instance, corrupt bytes refused.

mod common;

use common::Fmu;
use escooter::fmi2::abi::*;
use escooter::fmi2::ffi::*;

const WATCH: [&str; 6] = [
    "feet.a_z",
    "feet.awz_rms",
    "seat.vdv_z",
    "feet.mtvv_x",
    "distance",
    "road.rear",
];

fn watch(f: &Fmu) -> Vec<u64> {
    WATCH.iter().map(|n| f.real(n).to_bits()).collect()
}

fn ride(f: &Fmu, from: f64, steps: usize, h: f64) -> Vec<Vec<u64>> {
    (0..steps)
        .map(|k| {
            let t = from + k as f64 * h;
            assert_eq!(f.set_real("road_height", 0.01 * (3.0 * t).sin()), fmi2OK);
            assert_eq!(f.step(t, h), fmi2OK);
            watch(f)
        })
        .collect()
}

fn serialized(f: &Fmu, state: fmi2FMUstate) -> Vec<u8> {
    let mut size = 0;
    assert_eq!(
        unsafe { fmi2SerializedFMUstateSize(f.c, state, &mut size) },
        fmi2OK
    );
    let mut bytes = vec![0u8; size];
    assert_eq!(
        unsafe { fmi2SerializeFMUstate(f.c, state, bytes.as_mut_ptr() as *mut fmi2Byte, size) },
        fmi2OK
    );
    bytes
}

fn deserialize(f: &Fmu, bytes: &[u8]) -> (fmi2Status, fmi2FMUstate) {
    let mut s: fmi2FMUstate = std::ptr::null_mut();
    let status = unsafe {
        fmi2DeSerializeFMUstate(f.c, bytes.as_ptr() as *const fmi2Byte, bytes.len(), &mut s)
    };
    (status, s)
}

fn prepared(name: &str) -> Fmu {
    let f = Fmu::new(name);
    assert_eq!(f.set_real("road.phi0", 8e-6), fmi2OK);
    assert_eq!(f.set_integer("road.seed", 7), fmi2OK);
    f.init(0.0, Some(10.0));
    ride(&f, 0.0, 123, 0.0103); // off-grid communication points on purpose
    f
}

#[test]
fn save_step_restore_step_is_bit_identical() {
    let f = prepared("rollback");
    let t = 123.0 * 0.0103;
    let mut s: fmi2FMUstate = std::ptr::null_mut();
    assert_eq!(unsafe { fmi2GetFMUstate(f.c, &mut s) }, fmi2OK);
    let first = ride(&f, t, 50, 0.02);
    assert_eq!(unsafe { fmi2SetFMUstate(f.c, s) }, fmi2OK);
    assert_eq!(ride(&f, t, 50, 0.02), first);
    // Getting into an existing state overwrites it.
    assert_eq!(unsafe { fmi2GetFMUstate(f.c, &mut s) }, fmi2OK);
    assert_eq!(unsafe { fmi2FreeFMUstate(f.c, &mut s) }, fmi2OK);
}

#[test]
fn serialized_state_continues_identically_in_a_fresh_instance() {
    let f = prepared("source");
    let t = 123.0 * 0.0103;
    let mut s: fmi2FMUstate = std::ptr::null_mut();
    assert_eq!(unsafe { fmi2GetFMUstate(f.c, &mut s) }, fmi2OK);
    let bytes = serialized(&f, s);
    assert_eq!(unsafe { fmi2FreeFMUstate(f.c, &mut s) }, fmi2OK);
    let expected = ride(&f, t, 60, 0.02);
    drop(f);

    let g = Fmu::new("target");
    let (status, s) = deserialize(&g, &bytes);
    assert_eq!(status, fmi2OK, "{}", g.last_message());
    assert_eq!(unsafe { fmi2SetFMUstate(g.c, s) }, fmi2OK);
    assert_eq!(g.real("road.phi0"), 8e-6);
    assert_eq!(g.integer("road.seed"), 7);
    assert_eq!(ride(&g, t, 60, 0.02), expected);
    let mut s = s;
    assert_eq!(unsafe { fmi2FreeFMUstate(g.c, &mut s) }, fmi2OK);
    // The stop time travelled with the state.
    assert_eq!(g.step(t + 1.2, 100.0), fmi2Error);
}

#[test]
fn corrupt_truncated_or_foreign_bytes_are_refused() {
    let f = prepared("corrupt");
    let mut s: fmi2FMUstate = std::ptr::null_mut();
    assert_eq!(unsafe { fmi2GetFMUstate(f.c, &mut s) }, fmi2OK);
    let bytes = serialized(&f, s);
    let g = Fmu::new("victim");
    for (what, bad) in [
        ("flipped byte", {
            let mut b = bytes.clone();
            let mid = b.len() / 2;
            b[mid] ^= 0x40;
            b
        }),
        ("truncated", bytes[..bytes.len() - 9].to_vec()),
        ("empty", vec![]),
        ("other version", {
            let mut b = bytes.clone();
            b[8] = 99;
            b
        }),
        (
            "not ours",
            b"hello, this is not a state at all, just some text".to_vec(),
        ),
    ] {
        let (status, state) = deserialize(&g, &bad);
        assert_eq!(status, fmi2Error, "{what}");
        assert!(state.is_null(), "{what}");
        assert!(!g.last_message().is_empty());
    }
    assert!(g.last_message().contains("state"));
    // A buffer too small is refused too.
    let mut small = [0 as fmi2Byte; 8];
    assert_eq!(
        unsafe { fmi2SerializeFMUstate(f.c, s, small.as_mut_ptr(), 8) },
        fmi2Error
    );
    assert_eq!(unsafe { fmi2FreeFMUstate(f.c, &mut s) }, fmi2OK);
}

#[test]
fn states_larger_than_any_value_array_still_serialize() {
    // solver.step = 1e-5 keeps 4 x 1e5 MTVV window samples: a state of about 3 MB, more than
    // the MAX_ARRAY elements any vr/value array may announce.
    let f = Fmu::new("fine");
    assert_eq!(f.set_real("solver.step", 1e-5), fmi2OK);
    assert_eq!(f.set_real("road.length", 10.0), fmi2OK);
    f.init(0.0, None);
    ride(&f, 0.0, 5, 0.01);
    let mut s: fmi2FMUstate = std::ptr::null_mut();
    assert_eq!(unsafe { fmi2GetFMUstate(f.c, &mut s) }, fmi2OK);
    let bytes = serialized(&f, s);
    assert!(bytes.len() > escooter::fmi2::guard::MAX_ARRAY);
    assert_eq!(unsafe { fmi2FreeFMUstate(f.c, &mut s) }, fmi2OK);
    let g = Fmu::new("fine copy");
    let (status, mut copy) = deserialize(&g, &bytes);
    assert_eq!(status, fmi2OK, "{}", g.last_message());
    assert_eq!(unsafe { fmi2SetFMUstate(g.c, copy) }, fmi2OK);
    assert_eq!(unsafe { fmi2FreeFMUstate(g.c, &mut copy) }, fmi2OK);
    assert_eq!(ride(&g, 0.05, 3, 0.01), ride(&f, 0.05, 3, 0.01));
}
