//! Golden rides: a handful of rides through the exported C functions, with every output read
//! at every communication point and the exact bits hashed (SHA-256). The digests were
//! recorded once; a change of any output bit in any of these rides fails here. Refactoring
//! must leave them as they are; a deliberate change of the model must record them again.
//! The rides with tyre lift-off were recorded again when contact changes became events
//! located inside their pieces, and again when the contact screen began to find changes that
//! begin and end inside one piece (`docs/model.md#contact-events`); the linear-tyre ride kept
//! its digest.
//!
//! The outputs are named in a fixed list below, so that a new output does not change the
//! digests of the old ones.

mod common;

use common::{vr, Fmu};
use escooter::fmi2::abi::*;
use escooter::fmi2::ffi::*;
use sha2::{Digest, Sha256};

/// Outputs hashed, with their base type, in a fixed order.
const OUTPUTS: &[(&str, char)] = &[
    ("feet.a_z", 'r'),
    ("feet.a_x", 'r'),
    ("seat.a_z", 'r'),
    ("seat.a_x", 'r'),
    ("hands.a_z", 'r'),
    ("hands.a_x", 'r'),
    ("feet.awz", 'r'),
    ("feet.awx", 'r'),
    ("feet.awz_rms", 'r'),
    ("feet.awx_rms", 'r'),
    ("feet.a_v", 'r'),
    ("feet.vdv_z", 'r'),
    ("feet.vdv_x", 'r'),
    ("feet.mtvv_z", 'r'),
    ("feet.mtvv_x", 'r'),
    ("feet.crest_z", 'r'),
    ("feet.crest_x", 'r'),
    ("seat.awz", 'r'),
    ("seat.awx", 'r'),
    ("seat.awz_rms", 'r'),
    ("seat.awx_rms", 'r'),
    ("seat.a_v", 'r'),
    ("seat.vdv_z", 'r'),
    ("seat.vdv_x", 'r'),
    ("seat.mtvv_z", 'r'),
    ("seat.mtvv_x", 'r'),
    ("seat.crest_z", 'r'),
    ("seat.crest_x", 'r'),
    ("comfort.index", 'r'),
    ("comfort.category", 'i'),
    ("health.index", 'r'),
    ("health.zone", 'i'),
    ("health.lower", 'r'),
    ("health.upper", 'r'),
    ("body.z", 'r'),
    ("body.pitch", 'r'),
    ("body.vz", 'r'),
    ("body.pitch_rate", 'r'),
    ("wheel_front.z", 'r'),
    ("wheel_front.vz", 'r'),
    ("tire.front_force", 'r'),
    ("tire.rear_force", 'r'),
    ("tire.front_contact", 'b'),
    ("tire.rear_contact", 'b'),
    ("suspension.force", 'r'),
    ("fork.horizontal_force", 'r'),
    ("distance", 'r'),
    ("road.front", 'r'),
    ("road.rear", 'r'),
];

/// The ISO 5349-1 hand-arm outputs and the daily exposure (issue #18), hashed in rides of their
/// own so that the digests above stay those of the whole-body model.
const HANDS: &[(&str, char)] = &[
    ("hands.ahw_x", 'r'),
    ("hands.ahw_z", 'r'),
    ("hands.ahw_x_rms", 'r'),
    ("hands.ahw_z_rms", 'r'),
    ("hands.a_hv", 'r'),
    ("exposure.wbv_a8", 'r'),
    ("exposure.wbv_vdv", 'r'),
    ("exposure.hav_a8", 'r'),
    ("exposure.wbv_zone", 'i'),
    ("exposure.hav_zone", 'i'),
    ("exposure.wbv_time_to_action", 'r'),
    ("exposure.wbv_time_to_limit", 'r'),
    ("exposure.hav_time_to_action", 'r'),
    ("exposure.hav_time_to_limit", 'r'),
];

/// Outputs that follow from the inputs' kinematics alone: the distance and the road under the
/// wheels, not the scooter's motion.
const KINEMATIC: &[(&str, char)] = &[("distance", 'r'), ("road.front", 'r'), ("road.rear", 'r')];

/// Every output of `outputs`, read in one call per base type, into the hash.
fn absorb(f: &Fmu, outputs: &[(&str, char)], hash: &mut Sha256) {
    for &(name, kind) in outputs {
        let r = vr(name);
        match kind {
            'r' => {
                let mut v = f64::NAN;
                assert_eq!(unsafe { fmi2GetReal(f.c, &r, 1, &mut v) }, fmi2OK, "{name}");
                hash.update(v.to_bits().to_le_bytes());
            }
            'i' => {
                let mut v = -1;
                assert_eq!(
                    unsafe { fmi2GetInteger(f.c, &r, 1, &mut v) },
                    fmi2OK,
                    "{name}"
                );
                hash.update(v.to_le_bytes());
            }
            _ => {
                let mut v = -1;
                assert_eq!(
                    unsafe { fmi2GetBoolean(f.c, &r, 1, &mut v) },
                    fmi2OK,
                    "{name}"
                );
                hash.update(v.to_le_bytes());
            }
        }
    }
}

fn hex(hash: Sha256) -> String {
    hash.finalize().iter().map(|b| format!("{b:02x}")).collect()
}

/// Runs `steps` communication steps of length `h` from 0, hashing [`OUTPUTS`] after the
/// initialisation and after each step; `before_step(f, t)` may set inputs at `t`.
fn ride(f: &Fmu, h: f64, steps: usize, before_step: impl FnMut(&Fmu, f64)) -> String {
    ride_hashing(f, OUTPUTS, h, steps, before_step)
}

/// [`ride`], hashing `outputs`.
fn ride_hashing(
    f: &Fmu,
    outputs: &[(&str, char)],
    h: f64,
    steps: usize,
    mut before_step: impl FnMut(&Fmu, f64),
) -> String {
    f.init(0.0, Some(h * steps as f64));
    let mut hash = Sha256::new();
    absorb(f, outputs, &mut hash);
    for k in 0..steps {
        let t = k as f64 * h;
        before_step(f, t);
        assert_eq!(f.step(t, h), fmi2OK, "{}", f.last_message());
        absorb(f, outputs, &mut hash);
    }
    assert_eq!(unsafe { fmi2Terminate(f.c) }, fmi2OK);
    hex(hash)
}

fn set(f: &Fmu, name: &str, value: f64) {
    assert_eq!(f.set_real(name, value), fmi2OK, "{name}");
}

#[test]
fn default_ab_road_20_s_at_1_ms() {
    let f = Fmu::new("golden_ab");
    let digest = ride(&f, 1e-3, 20_000, |_, _| {});
    assert_eq!(
        digest,
        "9bb8ddb610ffbd77d9a5f438f5627894677bd7841199f7258b1291101c81a906"
    );
}

#[test]
fn cd_road_with_lift_off_10_s_at_0_37_ms() {
    let f = Fmu::new("golden_cd");
    set(&f, "road.phi0", 32e-6);
    assert_eq!(f.set_boolean("tire.liftoff", true), fmi2OK);
    let digest = ride(&f, 0.37e-3, 27_027, |_, _| {});
    assert_eq!(
        digest,
        "88e9acc85652e89b9eb9e888a489fe13c5e153fe189875f41165a51f0f41751c"
    );
}

#[test]
fn bc_road_linear_tyre_one_20_s_step() {
    let f = Fmu::new("golden_bc");
    set(&f, "road.phi0", 8e-6);
    assert_eq!(f.set_boolean("tire.liftoff", false), fmi2OK);
    let digest = ride(&f, 20.0, 1, |_, _| {});
    assert_eq!(
        digest,
        "169a43150b1c243c8244deb796b74965a579a88bd63d985dc6425ad7f05f0524"
    );
}

/// Sets a 3 Hz bump train on a ride accelerating from 3 to 8 m/s and back, with derivatives.
fn bumps_at_varying_speed(f: &Fmu, t: f64) {
    let (height, speed) = (vr("road_height"), vr("speed"));
    let order = 1;
    let (w, a) = (2.0 * std::f64::consts::PI * 3.0, 0.004);
    let v = 5.5 - 2.5 * (0.3 * t).cos();
    let (y, dy) = (a * (w * t).sin(), a * w * (w * t).cos());
    let dv = 2.5 * 0.3 * (0.3 * t).sin();
    assert_eq!(unsafe { fmi2SetReal(f.c, &height, 1, &y) }, fmi2OK);
    assert_eq!(unsafe { fmi2SetReal(f.c, &speed, 1, &v) }, fmi2OK);
    assert_eq!(
        unsafe { fmi2SetRealInputDerivatives(f.c, &height, 1, &order, &dy) },
        fmi2OK
    );
    assert_eq!(
        unsafe { fmi2SetRealInputDerivatives(f.c, &speed, 1, &order, &dv) },
        fmi2OK
    );
}

/// The motion at varying speed includes the vehicle's own acceleration
/// (`docs/model.md#varying-speed`); the distance and the road under both wheels are still
/// those recorded at 235733a, before it. Recorded again when the speed set before the first
/// step became the initial condition (3 m/s, no longer a jump from the 20 km/h start value):
/// the same ride as with 3 m/s set before initialisation.
#[test]
fn external_road_with_input_derivatives_and_varying_speed() {
    let want = "0d41a0a5ded3b5ce8f775f7a58703489c6fabea3c91c00c81413374533bc8194";
    let f = Fmu::new("golden_external");
    set(&f, "road.phi0", 0.0);
    assert_eq!(ride(&f, 5e-3, 2_000, bumps_at_varying_speed), want);
    let f = Fmu::new("golden_external_at_3");
    set(&f, "road.phi0", 0.0);
    set(&f, "speed", 3.0);
    assert_eq!(ride(&f, 5e-3, 2_000, bumps_at_varying_speed), want);
    let f = Fmu::new("golden_external_kinematics");
    set(&f, "road.phi0", 0.0);
    let digest = ride_hashing(&f, KINEMATIC, 5e-3, 2_000, bumps_at_varying_speed);
    assert_eq!(
        digest,
        "b8d9c91147d4561c3d7cfd3ef913c104d2c3bdc489d62a382ea0de763b01a49b"
    );
}

#[test]
fn non_default_parameters_bc_road_10_s_at_5_ms() {
    let f = Fmu::new("golden_params");
    set(&f, "road.phi0", 8e-6);
    set(&f, "seat.x", -0.1);
    set(&f, "seat.z", 0.8);
    set(&f, "hands.x", 0.5);
    set(&f, "hands.z", 1.1);
    set(&f, "tire.k", 2.0e5);
    set(&f, "solver.step", 1e-3);
    assert_eq!(f.set_integer("health.equation", 2), fmi2OK);
    assert_eq!(f.set_integer("road.seed", 7), fmi2OK);
    let digest = ride(&f, 5e-3, 2_000, |_, _| {});
    assert_eq!(
        digest,
        "bb81a0ac83bc6b7b483ab3250a1e83a60b874f53c0c04cc7b76af9b5d7d63b58"
    );
}

/// The hand-arm chain and the daily exposure over the rides above, read at every
/// communication point (the chain runs from its record at every read) and, for the first
/// two, only at the end (the record run when full).
#[test]
fn hand_arm_outputs_in_the_golden_rides() {
    let mut digests = Vec::new();
    let f = Fmu::new("golden_hands_ab");
    digests.push(ride_hashing(&f, HANDS, 1e-3, 20_000, |_, _| {}));
    let f = Fmu::new("golden_hands_ab_end");
    digests.push(ride_hashing(&f, HANDS, 20.0, 1, |_, _| {}));
    let f = Fmu::new("golden_hands_cd");
    set(&f, "road.phi0", 32e-6);
    assert_eq!(f.set_boolean("tire.liftoff", true), fmi2OK);
    digests.push(ride_hashing(&f, HANDS, 0.37e-3, 27_027, |_, _| {}));
    let f = Fmu::new("golden_hands_cd_end");
    set(&f, "road.phi0", 32e-6);
    assert_eq!(f.set_boolean("tire.liftoff", true), fmi2OK);
    digests.push(ride_hashing(&f, HANDS, 10.0, 1, |_, _| {}));
    let f = Fmu::new("golden_hands_external");
    set(&f, "road.phi0", 0.0);
    digests.push(ride_hashing(&f, HANDS, 5e-3, 2_000, bumps_at_varying_speed));
    let f = Fmu::new("golden_hands_params");
    set(&f, "road.phi0", 8e-6);
    set(&f, "hands.x", 0.5);
    set(&f, "hands.z", 1.1);
    set(&f, "tire.k", 2.0e5);
    set(&f, "solver.step", 1e-3);
    assert_eq!(f.set_integer("road.seed", 7), fmi2OK);
    digests.push(ride_hashing(&f, HANDS, 5e-3, 2_000, |_, _| {}));
    let want: [&str; 6] = [
        "d8dd325d8473e3f6459282591dc3b42b2c823afcf669f34cb55f299d48da0ed5",
        "f5c7ada50772a207dd3908fae23d912678c77485a2049fe2a2df131666eb7885",
        "538c0d18db7e20f7cc24351d523312b4c39c44cbfa1f80ceb2024b22de02a8cc",
        "a8e0652642de4d59e9bb5afc6da5b1b93bd5810b567967166dab82e937e87dea",
        "99977799ba62ba35401bed596f467341690153ea31e1e3460ce5e98a263c12bf",
        "c22d0834bc2874701cecd24af654c7e5df3b1509ec5de0e7a5372b7abebdcf77",
    ];
    assert_eq!(digests, want);
}
