//! The built FMI 3.0 archive (`target/fmu/escooter-fmi3.fmu`, made by `tools/build-fmu`)
//! imported for Model Exchange by the Rust `fmi` crate (0.8, feature `fmi3`: `instantiate_me`),
//! integrated here with classical Runge-Kutta and events at the end of the step that saw an
//! indicator change sign; the FMI 2.0 archive through the crate's fmi2 side under the same
//! master gives the same outputs (issue #17: within 1e-9).

use std::path::PathBuf;

use escooter::fmi2::value::Kind;
use escooter::fmi2::variables::VARIABLES;
use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{Common as _, InstanceME as Instance2, ModelExchange as _};
use fmi::fmi3::import::Fmi3Import;
use fmi::fmi3::{Common as _, Fmi3Model as _, GetSet as _, ModelExchange as _};
use fmi::traits::FmiImport;
use fmi::EventFlags;

use fmi::fmi3::instance::InstanceME as Instance3;

const NX: usize = escooter::model::continuous::STATES;
const NZ: usize = 2;

fn archive(name: &str) -> PathBuf {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("target/fmu")
        .join(name);
    assert!(
        path.is_file(),
        "{} is missing: build the FMUs first with tools/build-fmu",
        path.display()
    );
    path
}

fn vr(name: &str) -> u32 {
    VARIABLES.iter().find(|v| v.name == name).expect(name).vr
}

/// What the master needs of either instance.
trait Me {
    fn eval(&mut self, t: f64, x: &[f64]) -> Vec<f64>;
    fn states(&mut self) -> Vec<f64>;
    /// Completes a step; true if the FMU asks for an event (a tick of its sample clock).
    fn accept(&mut self, t: f64, x: &[f64]) -> bool;
    fn indicators(&mut self) -> [f64; NZ];
    fn event(&mut self);
    fn reals(&mut self, vrs: &[u32]) -> Vec<f64>;
}

impl Me for Instance2 {
    fn eval(&mut self, t: f64, x: &[f64]) -> Vec<f64> {
        self.set_time(t).unwrap();
        self.set_continuous_states(x).unwrap();
        let mut dx = vec![0.0; NX];
        self.get_derivatives(&mut dx).unwrap();
        dx
    }
    fn states(&mut self) -> Vec<f64> {
        let mut x = vec![0.0; NX];
        self.get_continuous_states(&mut x).unwrap();
        x
    }
    fn accept(&mut self, t: f64, x: &[f64]) -> bool {
        self.set_time(t).unwrap();
        self.set_continuous_states(x).unwrap();
        let (mut enter, mut stop) = (false, false);
        self.completed_integrator_step(true, &mut enter, &mut stop)
            .unwrap();
        assert!(!stop);
        enter
    }
    fn indicators(&mut self) -> [f64; NZ] {
        let mut z = [0.0; NZ];
        assert!(self.get_event_indicators(&mut z).unwrap());
        z
    }
    fn event(&mut self) {
        self.enter_event_mode().unwrap();
        let mut flags = EventFlags::default();
        self.new_discrete_states(&mut flags).unwrap();
        assert!(
            flags.next_event_time.is_some(),
            "the sample clock's next tick"
        );
        self.enter_continuous_time_mode().unwrap();
    }
    fn reals(&mut self, vrs: &[u32]) -> Vec<f64> {
        let mut v = vec![0.0; vrs.len()];
        self.get_real(vrs, &mut v).unwrap();
        v
    }
}

impl Me for Instance3 {
    fn eval(&mut self, t: f64, x: &[f64]) -> Vec<f64> {
        self.set_time(t).unwrap();
        self.set_continuous_states(x).unwrap();
        let mut dx = vec![0.0; NX];
        self.get_continuous_state_derivatives(&mut dx).unwrap();
        dx
    }
    fn states(&mut self) -> Vec<f64> {
        let mut x = vec![0.0; NX];
        self.get_continuous_states(&mut x).unwrap();
        x
    }
    fn accept(&mut self, t: f64, x: &[f64]) -> bool {
        self.set_time(t).unwrap();
        self.set_continuous_states(x).unwrap();
        let (mut enter, mut stop) = (true, true);
        self.completed_integrator_step(true, &mut enter, &mut stop)
            .unwrap();
        assert!(!stop, "both outputs set");
        enter
    }
    fn indicators(&mut self) -> [f64; NZ] {
        let mut z = [0.0; NZ];
        assert!(self.get_event_indicators(&mut z).unwrap());
        z
    }
    fn event(&mut self) {
        self.enter_event_mode().unwrap();
        let mut flags = EventFlags::default();
        self.update_discrete_states(&mut flags).unwrap();
        assert!(!flags.discrete_states_need_update && flags.next_event_time.is_some());
        self.enter_continuous_time_mode().unwrap();
    }
    fn reals(&mut self, vrs: &[u32]) -> Vec<f64> {
        let mut v = vec![0.0; vrs.len()];
        self.get_float64(vrs, &mut v).unwrap();
        v
    }
}

fn me2(import: &Fmi2Import) -> Instance2 {
    let mut inst = import.instantiate_me("me2", false, false).unwrap();
    inst.setup_experiment(None, 0.0, None).unwrap();
    inst.enter_initialization_mode().unwrap();
    inst.set_real(&[vr("road.phi0")], &[32e-6]).unwrap();
    inst.set_boolean(&[vr("tire.liftoff")], &[1]).unwrap();
    inst.exit_initialization_mode().unwrap();
    let mut flags = EventFlags::default();
    inst.new_discrete_states(&mut flags).unwrap();
    inst.enter_continuous_time_mode().unwrap();
    inst
}

fn me3(import: &Fmi3Import) -> Instance3 {
    let mut inst = import
        .instantiate_me("me3", false, false)
        .expect("fmi3InstantiateModelExchange");
    assert_eq!(inst.get_number_of_continuous_states().unwrap(), NX);
    assert_eq!(inst.get_number_of_event_indicators().unwrap(), NZ);
    inst.enter_initialization_mode(None, 0.0, None).unwrap();
    inst.set_float64(&[vr("road.phi0")], &[32e-6]).unwrap();
    inst.set_boolean(&[vr("tire.liftoff")], &[true]).unwrap();
    inst.exit_initialization_mode().unwrap();
    let mut flags = EventFlags {
        discrete_states_need_update: true,
        ..EventFlags::default()
    };
    inst.update_discrete_states(&mut flags).unwrap();
    assert!(!flags.discrete_states_need_update && !flags.terminate_simulation);
    inst.enter_continuous_time_mode().unwrap();
    inst
}

/// `n` RK4 steps of `h` (landing on the sample clock's ticks); the Real outputs every `every`
/// steps, and the number of contact changes.
fn ride(me: &mut dyn Me, h: f64, n: usize, every: usize) -> (Vec<Vec<f64>>, usize) {
    let vrs: Vec<u32> = VARIABLES
        .iter()
        .filter(|v| v.causality() == "output" && v.kind == Kind::Real)
        .map(|v| v.vr)
        .collect();
    let (mut rows, mut events) = (Vec::new(), 0);
    for k in 0..n {
        let t = k as f64 * h;
        let x = me.states();
        let before = me.indicators();
        let k1 = me.eval(t, &x);
        let at = |k: &[f64], c: f64| -> Vec<f64> {
            x.iter().zip(k).map(|(a, b)| a + c * h * b).collect()
        };
        let k2 = me.eval(t + 0.5 * h, &at(&k1, 0.5));
        let k3 = me.eval(t + 0.5 * h, &at(&k2, 0.5));
        let k4 = me.eval(t + h, &at(&k3, 1.0));
        let next: Vec<f64> = (0..NX)
            .map(|i| x[i] + h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]))
            .collect();
        let tick = me.accept(t + h, &next);
        let after = me.indicators();
        let contact = before
            .iter()
            .zip(&after)
            .any(|(a, b)| (*a > 0.0) != (*b > 0.0));
        events += usize::from(contact);
        if contact || tick {
            me.event();
        }
        if (k + 1) % every == 0 {
            rows.push(me.reals(&vrs));
        }
    }
    (rows, events)
}

#[test]
fn fmi3_model_exchange_through_the_fmi_crate_equals_fmi2() {
    let import2: Fmi2Import = fmi::import::from_path(archive("escooter.fmu")).unwrap();
    let import3: Fmi3Import = fmi::import::from_path(archive("escooter-fmi3.fmu")).unwrap();
    assert_eq!(import3.model_description().fmi_version, "3.0");
    let (mut a, mut b) = (me2(&import2), me3(&import3));
    let (rows2, events2) = ride(&mut a, 5e-5, 6000, 100);
    let (rows3, events3) = ride(&mut b, 5e-5, 6000, 100);
    assert!(events3 >= 4, "{events3} contact changes on the CD road");
    assert_eq!(events3, events2);
    let diff = rows2
        .iter()
        .zip(&rows3)
        .flat_map(|(x, y)| x.iter().zip(y))
        .map(|(x, y)| (x - y).abs() / x.abs().max(1.0))
        .fold(0.0, f64::max);
    println!(
        "fmi crate: FMI 3.0 ME vs FMI 2.0 ME, {} rows, {events3} events, max difference {diff:e}",
        rows3.len()
    );
    assert!(diff <= 1e-9, "max difference {diff:e}");
    b.terminate().unwrap();
}
