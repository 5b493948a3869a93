//! The built FMU (`target/fmu/escooter.fmu`, made by `tools/build-fmu`) imported for Model
//! Exchange by the Rust `fmi` crate, integrated here with classical Runge-Kutta and events
//! handled at the end of the step that saw an indicator change sign, against the same ride
//! in Co-Simulation through the same crate.

#[allow(dead_code)]
#[path = "../examples/fmi_master.rs"]
mod fmi_master;

use std::path::PathBuf;

use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common, InstanceME, ModelExchange};
use fmi::traits::FmiImport;
use fmi::EventFlags;
use fmi_master::lookup;

fn fmu() -> Fmi2Import {
    let path = std::env::var_os("ESCOOTER_FMU")
        .map(PathBuf::from)
        .unwrap_or_else(|| {
            PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("target/fmu/escooter.fmu")
        });
    assert!(
        path.is_file(),
        "{} is missing: run tools/build-fmu",
        path.display()
    );
    fmi::import::from_path(&path).expect("import the FMU")
}

fn vr(import: &Fmi2Import, name: &str) -> u32 {
    lookup(import.model_description(), name).expect(name).vr
}

/// A Model Exchange ride: RK4 at `h`, outputs read every `every` steps.
struct MeRide {
    inst: InstanceME,
    nx: usize,
    events: usize,
}

impl MeRide {
    fn new(import: &Fmi2Import, phi0: f64, liftoff: bool) -> MeRide {
        let mut inst = import
            .instantiate_me("me", false, false)
            .expect("instantiate");
        let nx = import.model_description().num_states();
        inst.setup_experiment(None, 0.0, None).unwrap();
        inst.enter_initialization_mode().unwrap();
        inst.set_real(&[vr(import, "road.phi0")], &[phi0]).unwrap();
        inst.set_boolean(&[vr(import, "tire.liftoff")], &[liftoff as i32])
            .unwrap();
        inst.exit_initialization_mode().unwrap();
        let mut flags = EventFlags::default();
        inst.new_discrete_states(&mut flags).unwrap();
        assert!(!flags.discrete_states_need_update && !flags.terminate_simulation);
        inst.enter_continuous_time_mode().unwrap();
        MeRide {
            inst,
            nx,
            events: 0,
        }
    }

    fn derivatives(&mut self, t: f64, x: &[f64]) -> Vec<f64> {
        self.inst.set_time(t).unwrap();
        self.inst.set_continuous_states(x).unwrap();
        let mut dx = vec![0.0; self.nx];
        self.inst.get_derivatives(&mut dx).unwrap();
        dx
    }

    fn indicators(&mut self) -> [f64; 2] {
        let mut z = [0.0; 2];
        assert!(self.inst.get_event_indicators(&mut z).unwrap());
        z
    }

    /// One RK4 step from `t`; an event at its end if an indicator changed sign.
    fn step(&mut self, t: f64, h: f64) {
        let mut x = vec![0.0; self.nx];
        self.inst.get_continuous_states(&mut x).unwrap();
        let before = self.indicators();
        let k1 = self.derivatives(t, &x);
        let at = |k: &[f64], c: f64| x.iter().zip(k).map(|(a, b)| a + c * h * b).collect();
        let x2: Vec<f64> = at(&k1, 0.5);
        let k2 = self.derivatives(t + 0.5 * h, &x2);
        let x3: Vec<f64> = at(&k2, 0.5);
        let k3 = self.derivatives(t + 0.5 * h, &x3);
        let x4: Vec<f64> = at(&k3, 1.0);
        let k4 = self.derivatives(t + h, &x4);
        let next: Vec<f64> = (0..self.nx)
            .map(|i| x[i] + h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]))
            .collect();
        self.inst.set_time(t + h).unwrap();
        self.inst.set_continuous_states(&next).unwrap();
        let (mut enter, mut stop) = (false, false);
        self.inst
            .completed_integrator_step(true, &mut enter, &mut stop)
            .unwrap();
        assert!(!stop);
        let after = self.indicators();
        // A step event is a tick of the sample clock; a sign change a contact change.
        let contact = before
            .iter()
            .zip(&after)
            .any(|(a, b)| (a > &0.0) != (b > &0.0));
        self.events += usize::from(contact);
        if contact || enter {
            self.inst.enter_event_mode().unwrap();
            let mut flags = EventFlags::default();
            self.inst.new_discrete_states(&mut flags).unwrap();
            assert!(
                flags.next_event_time.is_some(),
                "the sample clock's next tick"
            );
            self.inst.enter_continuous_time_mode().unwrap();
        }
    }

    fn real(&mut self, import: &Fmi2Import, name: &str) -> f64 {
        let mut v = [0.0];
        self.inst.get_real(&[vr(import, name)], &mut v).unwrap();
        v[0]
    }
}

/// Co-Simulation values of `names` after `stop` seconds in steps of `step`.
fn cs_values(import: &Fmi2Import, phi0: f64, liftoff: bool, stop: f64, names: &[&str]) -> Vec<f64> {
    let mut inst = import.instantiate_cs("cs", false, false).unwrap();
    inst.setup_experiment(None, 0.0, None).unwrap();
    inst.enter_initialization_mode().unwrap();
    inst.set_real(&[vr(import, "road.phi0")], &[phi0]).unwrap();
    inst.set_boolean(&[vr(import, "tire.liftoff")], &[liftoff as i32])
        .unwrap();
    inst.exit_initialization_mode().unwrap();
    let n = (stop / 0.01).round() as usize;
    for k in 0..n {
        inst.do_step(k as f64 * 0.01, 0.01, true).unwrap();
    }
    names
        .iter()
        .map(|name| {
            let mut v = [0.0];
            inst.get_real(&[vr(import, name)], &mut v).unwrap();
            v[0]
        })
        .collect()
}

const NAMES: [&str; 4] = ["comfort.index", "feet.awz_rms", "health.index", "distance"];

#[test]
fn rk4_through_the_fmi_crate_matches_co_simulation() {
    let import = fmu();
    assert_eq!(
        import.model_description().num_states(),
        escooter::model::continuous::STATES
    );
    let mut me = MeRide::new(&import, 2e-6, false);
    let h = 1e-4;
    for k in 0..20_000 {
        me.step(k as f64 * h, h);
    }
    assert_eq!(me.events, 0, "no contact change without lift-off");
    let cs = cs_values(&import, 2e-6, false, 2.0, &NAMES);
    for (name, c) in NAMES.iter().zip(cs) {
        let m = me.real(&import, name);
        assert!((m - c).abs() <= 1e-5 * c.abs(), "{name}: ME {m} vs CS {c}");
    }
    me.inst.terminate().unwrap();
}

/// With lift-off on the rough CD road, the crate's master meets the contact changes as events
/// and the ride still agrees with Co-Simulation.
#[test]
fn events_through_the_fmi_crate() {
    let import = fmu();
    let mut me = MeRide::new(&import, 32e-6, true);
    let h = 5e-5;
    for k in 0..10_000 {
        me.step(k as f64 * h, h);
    }
    assert!(me.events >= 4, "{} events on the CD road", me.events);
    let cs = cs_values(&import, 32e-6, true, 0.5, &NAMES);
    for (name, c) in NAMES.iter().zip(cs) {
        let m = me.real(&import, name);
        assert!((m - c).abs() <= 1e-3 * c.abs(), "{name}: ME {m} vs CS {c}");
    }
}

/// fmi2GetDirectionalDerivative through the crate: the column of body.z of the Jacobian
/// against central differences of fmi2GetDerivatives.
#[test]
fn directional_derivative_through_the_fmi_crate() {
    let import = fmu();
    let mut me = MeRide::new(&import, 32e-6, true);
    for k in 0..100 {
        me.step(k as f64 * 1e-4, 1e-4);
    }
    let mut x = vec![0.0; me.nx];
    me.inst.get_continuous_states(&mut x).unwrap();
    let md = import.model_description();
    let var = |index: u32| &md.model_variables.variables[index as usize - 1];
    let derivatives: Vec<u32> = md
        .model_structure
        .derivatives
        .unknowns
        .iter()
        .map(|u| var(u.index).value_reference)
        .collect();
    let names = |vrs: &[u32]| -> Vec<String> {
        vrs.iter()
            .map(|&r| {
                md.get_model_variables()
                    .find(|v| v.value_reference == r)
                    .unwrap()
                    .name
                    .clone()
            })
            .collect()
    };
    let states: Vec<u32> = names(&derivatives)
        .iter()
        .map(|d| vr(&import, &d[4..d.len() - 1]))
        .collect();
    assert_eq!(names(&states)[0], "body.z");
    // Every state as a known, seeded along body.z alone (the crate wants as many knowns as
    // unknowns).
    let mut seed = vec![0.0; me.nx];
    seed[0] = 1.0;
    let mut exact = vec![0.0; me.nx];
    me.inst
        .get_directional_derivative(&derivatives, &states, &seed, &mut exact)
        .unwrap();
    let d = 1e-7;
    let t = 0.01;
    let mut plus = x.clone();
    plus[0] += d;
    let mut minus = x.clone();
    minus[0] -= d;
    let (fp, fm) = (me.derivatives(t, &plus), me.derivatives(t, &minus));
    let scale = exact.iter().fold(1.0f64, |m, v| m.max(v.abs()));
    for i in 0..me.nx {
        let fd = (fp[i] - fm[i]) / (2.0 * d);
        assert!(
            (fd - exact[i]).abs() < 1e-6 * scale,
            "row {i}: {} vs {fd}",
            exact[i]
        );
    }
    assert!(exact[3].abs() > 1.0, "body.z moves the heave acceleration");
}
