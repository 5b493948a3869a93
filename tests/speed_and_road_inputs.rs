//! What a master sets as `speed` and `road_height` in Co-Simulation, through both C interfaces
//! (`docs/inputs.md`): a speed set before the first step is where the ride starts; a change
//! faster than `vehicle.a_max` is felt at that bound and logged as a warning naming the time,
//! the jump and the implied acceleration; the road behind the start is level at the initial
//! road height, so a change at distance 0 reaches the rear wheel one wheelbase later.

mod common;
#[path = "fmi3/common.rs"]
mod fmi3_common;

use escooter::fmi2::ffi::{fmi2OK, fmi2Warning};
use escooter::fmi3::ffi::*;
use escooter::model::{Inputs, Outputs, Params, Simulator};
use fmi3_common::{fmi3DoStep, fmi3ExitInitializationMode};

/// One Co-Simulation instance of either dialect, driven by name.
trait Cs {
    fn set(&self, name: &str, x: f64) -> i32;
    fn get(&self, name: &str) -> f64;
    /// setup/enter and exit initialisation from t = 0.
    fn initialise(&self);
    fn enter_only(&self);
    fn exit_only(&self);
    fn step(&self, t: f64, h: f64) -> i32;
    /// (status, message) of everything logged so far.
    fn log(&self) -> Vec<(i32, String)>;
    /// The prefix of this dialect's function names.
    fn dialect(&self) -> &'static str;
}

impl Cs for common::Fmu {
    fn set(&self, name: &str, x: f64) -> i32 {
        self.set_real(name, x)
    }
    fn get(&self, name: &str) -> f64 {
        self.real(name)
    }
    fn initialise(&self) {
        self.init(0.0, None);
    }
    fn enter_only(&self) {
        assert_eq!(self.setup(0.0, None), fmi2OK);
        assert_eq!(
            unsafe { escooter::fmi2::abi::fmi2EnterInitializationMode(self.c) },
            fmi2OK
        );
    }
    fn exit_only(&self) {
        assert_eq!(
            unsafe { escooter::fmi2::abi::fmi2ExitInitializationMode(self.c) },
            fmi2OK
        );
    }
    fn step(&self, t: f64, h: f64) -> i32 {
        common::Fmu::step(self, t, h)
    }
    fn log(&self) -> Vec<(i32, String)> {
        self.messages().into_iter().map(|m| (m.0, m.2)).collect()
    }
    fn dialect(&self) -> &'static str {
        "fmi2"
    }
}

impl Cs for fmi3_common::Slave3 {
    fn set(&self, name: &str, x: f64) -> i32 {
        self.set_f64(name, x)
    }
    fn get(&self, name: &str) -> f64 {
        self.get_f64(name)
    }
    fn initialise(&self) {
        self.init(0.0, None);
    }
    fn enter_only(&self) {
        assert_eq!(self.enter(0.0, None), fmi3OK);
    }
    fn exit_only(&self) {
        assert_eq!(unsafe { fmi3ExitInitializationMode(self.c) }, fmi3OK);
    }
    fn step(&self, t: f64, h: f64) -> i32 {
        let (mut event, mut terminate, mut early, mut last) = (9u8, 9u8, 9u8, f64::NAN);
        unsafe {
            fmi3DoStep(
                self.c,
                t,
                h,
                fmi3True,
                &mut event,
                &mut terminate,
                &mut early,
                &mut last,
            )
        }
    }
    fn log(&self) -> Vec<(i32, String)> {
        self.messages().into_iter().map(|m| (m.0, m.2)).collect()
    }
    fn dialect(&self) -> &'static str {
        "fmi3"
    }
}

fn both() -> [Box<dyn Cs>; 2] {
    [
        Box::new(common::Fmu::new("speed-fmi2")),
        Box::new(fmi3_common::Slave3::new()),
    ]
}

/// Steps of `h` from `t0` to `t1`; every step must return `want`.
fn ride(f: &dyn Cs, t0: f64, t1: f64, h: f64, want: i32) {
    let n = ((t1 - t0) / h).round() as usize;
    for k in 0..n {
        let t = t0 + k as f64 * h;
        assert_eq!(f.step(t, h), want, "{} step at {t}", f.dialect());
    }
}

fn warnings(f: &dyn Cs) -> Vec<String> {
    f.log()
        .into_iter()
        .filter(|(s, _)| *s == fmi2Warning)
        .map(|(_, m)| m)
        .collect()
}

const ISO: [&str; 4] = [
    "feet.awz_rms",
    "feet.awx_rms",
    "comfort.index",
    "body.pitch",
];

/// The README's loop: speed set after initialisation, before the first step, gives the ride
/// that set it before initialisation, bit for bit (it was a -139 m/s2 pulse).
#[test]
fn a_speed_set_before_the_first_step_is_where_the_ride_starts() {
    for (before, after) in both().into_iter().zip(both()) {
        assert_eq!(before.set("speed", 15.0 / 3.6), fmi2OK);
        before.initialise();
        after.initialise();
        assert_eq!(after.set("speed", 15.0 / 3.6), fmi2OK);
        for f in [&before, &after] {
            ride(f.as_ref(), 0.0, 2.0, 0.01, fmi2OK);
            assert_eq!(f.get("vehicle.a_x"), 0.0);
        }
        for name in ISO {
            assert_eq!(before.get(name), after.get(name), "{name}");
        }
        assert!(warnings(after.as_ref()).is_empty());
        let index = after.get("comfort.index");
        assert!(index > 0.5 && index < 5.0, "comfort.index {index}");
    }
}

/// Standing still from the start: speed 0 set after initialisation, then a 10 ms step (it gave
/// vehicle.a_x = -555.6 m/s2 and comfort.index 90).
#[test]
fn a_standing_start_set_after_initialisation_feels_no_braking() {
    for f in both() {
        f.set("road.phi0", 0.0);
        f.initialise();
        assert_eq!(f.set("speed", 0.0), fmi2OK);
        assert_eq!(f.step(0.0, 0.01), fmi2OK);
        assert_eq!(f.get("vehicle.a_x"), 0.0);
        assert!(f.get("comfort.index") < 1e-9);
        assert_eq!(f.get("distance"), 0.0);
    }
}

/// A speed set in Initialization Mode, twice, and once more before the first step: only the
/// last counts, and it is no acceleration.
#[test]
fn every_speed_set_before_the_first_step_is_the_initial_condition() {
    for (f, reference) in both().into_iter().zip(both()) {
        f.enter_only();
        f.set("speed", 3.0);
        f.set("speed", 9.0);
        f.exit_only();
        f.set("speed", 1.0);
        f.set("speed", 5.0);
        reference.set("speed", 5.0);
        reference.initialise();
        for g in [&f, &reference] {
            // A step of zero length does not start the ride.
            assert_eq!(g.step(0.0, 0.0), fmi2OK);
            ride(g.as_ref(), 0.0, 1.0, 0.01, fmi2OK);
        }
        for name in ISO {
            assert_eq!(f.get(name), reference.get(name), "{name}");
        }
        assert!(warnings(f.as_ref()).is_empty());
    }
}

/// The input table t = [0, 1, 1, 3], v = [0, 0, 6.94, 6.94] at 10 ms steps: the jump at
/// t = 1 s is felt at vehicle.a_max for one step and logged, naming the time, the jump and the
/// implied acceleration (694 m/s2); before, a_x was 694 m/s2 and comfort.index 40.
#[test]
fn a_jump_of_speed_is_felt_at_a_max_and_logged() {
    for f in both() {
        f.set("speed", 0.0);
        f.set("road.phi0", 0.0);
        f.initialise();
        ride(f.as_ref(), 0.0, 1.0, 0.01, fmi2OK);
        assert_eq!(f.set("speed", 6.94), fmi2OK);
        // Logged as a warning; the step itself is OK (fmusim stops at a Warning status).
        assert_eq!(f.step(1.0, 0.01), fmi2OK, "{}", f.dialect());
        assert_eq!(f.get("vehicle.a_x"), 10.0, "felt at the default bound");
        let w = warnings(f.as_ref());
        assert_eq!(w.len(), 1, "{w:?}");
        let m = &w[0];
        assert!(m.starts_with(&format!("{}DoStep: ", f.dialect())), "{m}");
        for part in ["6.94 m/s", "t = 1 s", "694", "vehicle.a_max = 10 m/s2"] {
            assert!(m.contains(part), "{part:?} not in {m}");
        }
        assert!(m.len() <= 200, "{} characters: {m}", m.len());
        ride(f.as_ref(), 1.01, 3.0, 0.01, fmi2OK);
        assert_eq!(f.get("vehicle.a_x"), 0.0);
        // The speed is the master's: 2 s at 6.94 m/s (and one step of it before).
        let distance = f.get("distance");
        assert!((distance - 6.94 * 2.0).abs() < 1e-9, "distance {distance}");
        // The ride of one 10 ms step at 10 m/s2 given as the speed's derivative (on a flat
        // road the distance changes nothing else).
        let want = felt_pulse();
        for (name, want) in [
            ("comfort.index", want.comfort_index),
            ("feet.awx_rms", want.feet.awx_rms),
            ("body.pitch", want.body_pitch),
            ("tire.rear_force", want.tire_rear_force),
        ] {
            let got = f.get(name);
            assert!(
                (got - want).abs() <= 1e-12 * want.abs().max(1e-3),
                "{name}: {got} vs {want}"
            );
        }
        assert!(want.comfort_index < 2.0, "{}", want.comfort_index);
    }
}

/// The model ridden directly: still for 1 s, 10 m/s2 for 10 ms, then at constant speed to
/// 3 s, flat road, 10 ms steps.
fn felt_pulse() -> Outputs {
    let mut p = Params::default();
    p.road.phi0 = 0.0;
    let at = |speed, speed_rate| Inputs {
        speed,
        speed_rate,
        ..Inputs::default()
    };
    let mut sim = Simulator::new(&p, at(0.0, 0.0), 0.0).unwrap();
    let steps = |sim: &mut Simulator, n: usize| {
        for _ in 0..n {
            assert_eq!(sim.advance(0.01).unwrap(), None);
        }
    };
    steps(&mut sim, 100);
    sim.set_inputs(at(0.0, 10.0)).unwrap();
    steps(&mut sim, 1);
    sim.set_inputs(at(0.1, 0.0)).unwrap();
    steps(&mut sim, 199);
    Outputs::of(&sim)
}

/// With vehicle.a_max raised above the jump's acceleration it is felt in full, without a
/// warning: the bound is the parameter's.
#[test]
fn vehicle_a_max_is_the_bound() {
    for f in both() {
        f.set("road.phi0", 0.0);
        assert_eq!(f.set("vehicle.a_max", 100.0), fmi2OK);
        f.initialise();
        ride(f.as_ref(), 0.0, 0.5, 0.01, fmi2OK);
        let v = f.get("speed");
        assert_eq!(f.set("speed", v - 0.5), fmi2OK);
        assert_eq!(f.step(0.5, 0.01), fmi2OK);
        let a = f.get("vehicle.a_x");
        assert!((a + 50.0).abs() < 1e-9, "a_x {a}");
        // Just above the bound: clipped.
        assert_eq!(f.set("speed", v - 0.5 - 1.01), fmi2OK);
        assert_eq!(f.step(0.51, 0.01), fmi2OK);
        assert_eq!(f.get("vehicle.a_x"), -100.0);
        assert!(warnings(f.as_ref())[0].contains("101"));
    }
}

/// Standing at distance 0, a change of road_height reaches the front wheel at once and the
/// rear wheel only when it has travelled a wheelbase (it raised road.rear at once).
#[test]
fn a_road_change_at_the_start_reaches_the_rear_wheel_a_wheelbase_later() {
    for f in both() {
        f.set("road.phi0", 0.0);
        f.set("speed", 0.0);
        f.set("road_height", 0.01);
        f.initialise();
        // Before the first step, and again while standing still after it.
        assert_eq!(f.set("road_height", 0.03), fmi2OK);
        ride(f.as_ref(), 0.0, 0.5, 0.01, fmi2OK);
        assert_eq!(f.set("road_height", 0.02), fmi2OK);
        ride(f.as_ref(), 0.5, 1.0, 0.01, fmi2OK);
        assert_eq!(f.get("road.front"), 0.02);
        assert_eq!(f.get("road.rear"), 0.01, "the level road behind the start");
        // Ride on, speeding up at 1 m/s2 to 1 m/s: the rear wheel meets the change after one
        // wheelbase.
        let wheelbase = f.get("geometry.wheelbase");
        let h = 0.01;
        let mut met = 0;
        for k in 0..300 {
            let t = 1.0 + k as f64 * h;
            assert_eq!(f.set("speed", (k as f64 * h).min(1.0)), fmi2OK);
            assert_eq!(f.step(t, h), fmi2OK, "step at {t}");
            let (rear, s) = (f.get("road.rear"), f.get("distance"));
            let want = if s >= wheelbase { 0.02 } else { 0.01 };
            assert_eq!(rear, want, "road.rear at distance {s}");
            met += usize::from(s >= wheelbase);
        }
        assert!(met > 10, "the rear wheel reached the change");
    }
}
