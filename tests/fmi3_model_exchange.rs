//! FMI 3.0 Model Exchange through the C ABI, in process: a master integrating the continuous states
//! with classical Runge-Kutta and handling the contact changes as state events at the end of
//! the step that saw an indicator change sign. The same master over FMI 2.0 Model Exchange
//! gives the same outputs at every step (issue #17: within 1e-9); against Co-Simulation the
//! ride agrees as FMI 2.0's does; the directional and adjoint derivatives are the exact
//! Jacobian's.

mod common;
#[path = "fmi3/common.rs"]
mod fmi3_common;

use common::Fmu;
use escooter::fmi2::abi::*;
use escooter::fmi2::ffi::*;
use escooter::fmi2::model_description::guid;
use escooter::fmi2::value::Kind;
use escooter::fmi2::variables::{Access, VARIABLES};
use escooter::fmi3::ffi::*;
use escooter::fmi3::state_machine::{Interface, State};
use fmi3_common::*;

const NX: usize = escooter::model::continuous::STATES;
const NZ: usize = 2;

/// What a Model Exchange master needs of an instance in Continuous-Time Mode.
trait Exchange {
    fn set_time(&self, t: f64);
    fn set_states(&self, x: &[f64]);
    fn states(&self) -> Vec<f64>;
    fn derivatives(&self) -> Vec<f64>;
    fn indicators(&self) -> [f64; NZ];
    /// fmi*CompletedIntegratorStep: true if the FMU asks for an event.
    fn completed_step(&self) -> bool;
    /// Event Mode, the discrete update (which must not move the states), back to
    /// Continuous-Time Mode.
    fn event(&self);
    fn reals(&self, vrs: &[u32]) -> Vec<f64>;
}

impl Exchange for Fmu {
    fn set_time(&self, t: f64) {
        assert_eq!(unsafe { fmi2SetTime(self.c, t) }, fmi2OK);
    }
    fn set_states(&self, x: &[f64]) {
        assert_eq!(
            unsafe { fmi2SetContinuousStates(self.c, x.as_ptr(), x.len()) },
            fmi2OK
        );
    }
    fn states(&self) -> Vec<f64> {
        let mut x = vec![f64::NAN; NX];
        assert_eq!(
            unsafe { fmi2GetContinuousStates(self.c, x.as_mut_ptr(), NX) },
            fmi2OK
        );
        x
    }
    fn derivatives(&self) -> Vec<f64> {
        let mut dx = vec![f64::NAN; NX];
        assert_eq!(
            unsafe { fmi2GetDerivatives(self.c, dx.as_mut_ptr(), NX) },
            fmi2OK
        );
        dx
    }
    fn indicators(&self) -> [f64; NZ] {
        let mut z = [f64::NAN; NZ];
        assert_eq!(
            unsafe { fmi2GetEventIndicators(self.c, z.as_mut_ptr(), NZ) },
            fmi2OK
        );
        z
    }
    fn completed_step(&self) -> bool {
        let (mut enter, mut stop) = (9, 9);
        assert_eq!(
            unsafe { fmi2CompletedIntegratorStep(self.c, fmi2True, &mut enter, &mut stop) },
            fmi2OK
        );
        assert_eq!(stop, fmi2False);
        enter != fmi2False
    }
    fn event(&self) {
        assert_eq!(unsafe { fmi2EnterEventMode(self.c) }, fmi2OK);
        let mut info = fmi2EventInfo::default();
        assert_eq!(unsafe { fmi2NewDiscreteStates(self.c, &mut info) }, fmi2OK);
        assert_eq!(
            info.nextEventTimeDefined, fmi2True,
            "the sample clock's next tick"
        );
        assert_eq!(unsafe { fmi2EnterContinuousTimeMode(self.c) }, fmi2OK);
    }
    fn reals(&self, vrs: &[u32]) -> Vec<f64> {
        let mut v = vec![f64::NAN; vrs.len()];
        assert_eq!(
            unsafe { fmi2GetReal(self.c, vrs.as_ptr(), vrs.len(), v.as_mut_ptr()) },
            fmi2OK
        );
        v
    }
}

impl Exchange for Slave3 {
    fn set_time(&self, t: f64) {
        assert_eq!(unsafe { fmi3SetTime(self.c, t) }, fmi3OK);
    }
    fn set_states(&self, x: &[f64]) {
        assert_eq!(
            unsafe { fmi3SetContinuousStates(self.c, x.as_ptr(), x.len()) },
            fmi3OK
        );
    }
    fn states(&self) -> Vec<f64> {
        let mut x = vec![f64::NAN; NX];
        assert_eq!(
            unsafe { fmi3GetContinuousStates(self.c, x.as_mut_ptr(), NX) },
            fmi3OK
        );
        x
    }
    fn derivatives(&self) -> Vec<f64> {
        let mut dx = vec![f64::NAN; NX];
        assert_eq!(
            unsafe { fmi3GetContinuousStateDerivatives(self.c, dx.as_mut_ptr(), NX) },
            fmi3OK
        );
        dx
    }
    fn indicators(&self) -> [f64; NZ] {
        let mut z = [f64::NAN; NZ];
        assert_eq!(
            unsafe { fmi3GetEventIndicators(self.c, z.as_mut_ptr(), NZ) },
            fmi3OK
        );
        z
    }
    fn completed_step(&self) -> bool {
        let (mut enter, mut stop) = (9u8, 9u8);
        assert_eq!(
            unsafe { fmi3CompletedIntegratorStep(self.c, fmi3True, &mut enter, &mut stop) },
            fmi3OK
        );
        assert_eq!(stop, fmi3False);
        enter != fmi3False
    }
    fn event(&self) {
        assert_eq!(unsafe { fmi3EnterEventMode(self.c) }, fmi3OK);
        self.update_discrete_states();
        assert_eq!(unsafe { fmi3EnterContinuousTimeMode(self.c) }, fmi3OK);
    }
    fn reals(&self, vrs: &[u32]) -> Vec<f64> {
        let mut v = vec![f64::NAN; vrs.len()];
        let status =
            unsafe { fmi3GetFloat64(self.c, vrs.as_ptr(), vrs.len(), v.as_mut_ptr(), vrs.len()) };
        assert_eq!(status, fmi3OK);
        v
    }
}

/// A ride's settings: road roughness, lift-off, road seed.
#[derive(Clone, Copy)]
struct Road {
    phi0: f64,
    liftoff: bool,
    seed: i32,
}

/// An FMI 2.0 Model Exchange instance on `road`, in Continuous-Time Mode at t = 0.
fn fmi2_me(road: Road) -> Fmu {
    let f = Fmu::try_new("fmi2-me", fmi2ModelExchange, guid()).expect("instantiate");
    assert_eq!(f.set_real("road.phi0", road.phi0), fmi2OK);
    assert_eq!(f.set_boolean("tire.liftoff", road.liftoff), fmi2OK);
    assert_eq!(f.set_integer("road.seed", road.seed), fmi2OK);
    f.init(0.0, None);
    let mut info = fmi2EventInfo::default();
    assert_eq!(unsafe { fmi2NewDiscreteStates(f.c, &mut info) }, fmi2OK);
    assert_eq!(unsafe { fmi2EnterContinuousTimeMode(f.c) }, fmi2OK);
    f
}

/// An FMI 3.0 Model Exchange instance on `road`, in Continuous-Time Mode at t = 0.
fn fmi3_me(road: Road) -> Slave3 {
    let s = Slave3::of(Interface::ModelExchange);
    let (mut nx, mut nz) = (0, 0);
    assert_eq!(
        unsafe { fmi3GetNumberOfContinuousStates(s.c, &mut nx) },
        fmi3OK
    );
    assert_eq!(
        unsafe { fmi3GetNumberOfEventIndicators(s.c, &mut nz) },
        fmi3OK
    );
    assert_eq!((nx, nz), (NX, NZ));
    assert_eq!(s.set_f64("road.phi0", road.phi0), fmi3OK);
    let liftoff = u8::from(road.liftoff);
    assert_eq!(
        unsafe { fmi3SetBoolean(s.c, &vr("tire.liftoff"), 1, &liftoff, 1) },
        fmi3OK
    );
    assert_eq!(
        unsafe { fmi3SetInt32(s.c, &vr("road.seed"), 1, &road.seed, 1) },
        fmi3OK
    );
    s.init(0.0, None);
    assert_eq!(s.state(), State::EventMode);
    s.update_discrete_states();
    assert_eq!(unsafe { fmi3EnterContinuousTimeMode(s.c) }, fmi3OK);
    s
}

/// Every Real output, in table order.
fn real_outputs() -> Vec<u32> {
    VARIABLES
        .iter()
        .filter(|v| v.causality() == "output" && v.kind == Kind::Real)
        .map(|v| v.vr)
        .collect()
}

/// A fixed-step RK4 master; events at the end of the step that saw an indicator change sign.
struct Rk4<'a> {
    me: &'a dyn Exchange,
    events: usize,
}

impl Rk4<'_> {
    fn eval(&self, t: f64, x: &[f64]) -> Vec<f64> {
        self.me.set_time(t);
        self.me.set_states(x);
        self.me.derivatives()
    }

    fn step(&mut self, t: f64, h: f64) {
        let x = self.me.states();
        let before = self.me.indicators();
        let at = |k: &[f64], c: f64| -> Vec<f64> {
            x.iter().zip(k).map(|(a, b)| a + c * h * b).collect()
        };
        let k1 = self.eval(t, &x);
        let k2 = self.eval(t + 0.5 * h, &at(&k1, 0.5));
        let k3 = self.eval(t + 0.5 * h, &at(&k2, 0.5));
        let k4 = self.eval(t + h, &at(&k3, 1.0));
        let next: Vec<f64> = (0..NX)
            .map(|i| x[i] + h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]))
            .collect();
        self.me.set_time(t + h);
        self.me.set_states(&next);
        // A step event is a tick of the sample clock; a sign change of an indicator a contact
        // change.
        let tick = self.me.completed_step();
        let after = self.me.indicators();
        let contact = before
            .iter()
            .zip(&after)
            .any(|(a, b)| (*a > 0.0) != (*b > 0.0));
        self.events += usize::from(contact);
        if contact || tick {
            self.me.event();
        }
    }
}

/// `n` steps of `h`; every Real output every `every` steps.
fn ride(me: &dyn Exchange, h: f64, n: usize, every: usize) -> (Vec<Vec<f64>>, usize) {
    let vrs = real_outputs();
    let mut master = Rk4 { me, events: 0 };
    let mut rows = Vec::new();
    for k in 0..n {
        master.step(k as f64 * h, h);
        if (k + 1) % every == 0 {
            rows.push(me.reals(&vrs));
        }
    }
    (rows, master.events)
}

/// Largest difference between two rides' outputs, relative to max(1, |value|).
fn max_difference(a: &[Vec<f64>], b: &[Vec<f64>]) -> f64 {
    assert_eq!(a.len(), b.len());
    a.iter()
        .zip(b)
        .flat_map(|(x, y)| x.iter().zip(y))
        .map(|(x, y)| (x - y).abs() / y.abs().max(1.0))
        .fold(0.0, f64::max)
}

/// Issue #17, point 5: under the same solver (RK4, 50 microseconds, events at step ends) the
/// FMI 3.0 Model Exchange ride gives the FMI 2.0 one's outputs within 1e-9, on a rough road
/// with lift-off (contact changes as events) and on a smooth one.
#[test]
fn fmi3_model_exchange_matches_fmi2_model_exchange() {
    for (road, n) in [
        (
            Road {
                phi0: 32e-6,
                liftoff: true,
                seed: 3,
            },
            10_000,
        ),
        (
            Road {
                phi0: 2e-6,
                liftoff: false,
                seed: 1,
            },
            4_000,
        ),
    ] {
        let (f2, s3) = (fmi2_me(road), fmi3_me(road));
        let (rows2, events2) = ride(&f2, 5e-5, n, 50);
        let (rows3, events3) = ride(&s3, 5e-5, n, 50);
        assert_eq!(events3, events2, "the same contact changes");
        if road.liftoff {
            assert!(events3 >= 4, "{events3} events on the CD road");
        }
        let diff = max_difference(&rows3, &rows2);
        println!(
            "FMI 3.0 ME vs FMI 2.0 ME, phi0 {:e}, lift-off {}: {} rows of {} outputs, \
             {events3} events, max difference {diff:e}",
            road.phi0,
            road.liftoff,
            rows3.len(),
            rows3[0].len()
        );
        assert!(diff <= 1e-9, "max difference {diff:e}");
        assert_eq!(s3.states(), f2.states(), "the same states at the end");
    }
}

/// The FMI 3.0 Model Exchange ride against Co-Simulation through FMI 3.0: as close as FMI 2.0
/// Model Exchange is (tests/model_exchange_fmi.rs).
#[test]
fn rk4_through_fmi3_matches_co_simulation() {
    let road = Road {
        phi0: 2e-6,
        liftoff: false,
        seed: 1,
    };
    let me = fmi3_me(road);
    let h = 1e-4;
    let (_, events) = ride(&me, h, 10_000, 10_000);
    assert_eq!(events, 0, "no contact change without lift-off");
    let cs = Slave3::new();
    assert_eq!(cs.set_f64("road.phi0", road.phi0), fmi3OK);
    let off = 0u8;
    assert_eq!(
        unsafe { fmi3SetBoolean(cs.c, &vr("tire.liftoff"), 1, &off, 1) },
        fmi3OK
    );
    cs.init(0.0, None);
    for k in 0..100 {
        cs.step(k as f64 * 0.01, 0.01);
    }
    for name in ["comfort.index", "feet.awz_rms", "health.index", "distance"] {
        let (m, c) = (me.reals(&[vr(name)])[0], cs.get_f64(name));
        assert!((m - c).abs() <= 1e-5 * c.abs(), "{name}: ME {m} vs CS {c}");
    }
    assert_eq!(unsafe { fmi3Terminate(me.c) }, fmi3OK);
    assert_eq!(me.state(), State::Terminated);
    let mut dx = [f64::NAN; NX];
    assert_eq!(
        unsafe { fmi3GetContinuousStateDerivatives(me.c, dx.as_mut_ptr(), NX) },
        fmi3OK,
        "derivatives can be read after the end"
    );
}

/// The value references of the state derivatives and of the states, in state order.
fn derivatives_and_states() -> (Vec<u32>, Vec<u32>) {
    let mut rows: Vec<(usize, u32)> = VARIABLES
        .iter()
        .filter_map(|v| match v.access {
            Access::Derivative(i) => Some((i, v.vr)),
            _ => None,
        })
        .collect();
    rows.sort_unstable();
    let states = escooter::fmi2::variables::STATE_VRS.to_vec();
    (rows.into_iter().map(|(_, vr)| vr).collect(), states)
}

fn directional(s: &Slave3, unknowns: &[u32], knowns: &[u32], seed: &[f64]) -> Vec<f64> {
    let mut out = vec![f64::NAN; unknowns.len()];
    let status = unsafe {
        fmi3GetDirectionalDerivative(
            s.c,
            unknowns.as_ptr(),
            unknowns.len(),
            knowns.as_ptr(),
            knowns.len(),
            seed.as_ptr(),
            seed.len(),
            out.as_mut_ptr(),
            out.len(),
        )
    };
    assert_eq!(status, fmi3OK, "{}", s.last_message());
    out
}

fn adjoint(s: &Slave3, unknowns: &[u32], knowns: &[u32], seed: &[f64]) -> Vec<f64> {
    let mut out = vec![f64::NAN; knowns.len()];
    let status = unsafe {
        fmi3GetAdjointDerivative(
            s.c,
            unknowns.as_ptr(),
            unknowns.len(),
            knowns.as_ptr(),
            knowns.len(),
            seed.as_ptr(),
            seed.len(),
            out.as_mut_ptr(),
            out.len(),
        )
    };
    assert_eq!(status, fmi3OK, "{}", s.last_message());
    out
}

/// fmi3GetDirectionalDerivative is the Jacobian of fmi3GetContinuousStateDerivatives (against
/// central differences), and fmi3GetAdjointDerivative its transpose: v' (J u) = (v' J) u for
/// seeds along states and inputs.
#[test]
fn directional_and_adjoint_derivatives_are_the_jacobian() {
    let s = fmi3_me(Road {
        phi0: 32e-6,
        liftoff: true,
        seed: 3,
    });
    let mut master = Rk4 { me: &s, events: 0 };
    for k in 0..200 {
        master.step(k as f64 * 1e-4, 1e-4);
    }
    let (derivatives, states) = derivatives_and_states();
    let x = s.states();
    // The column of body.z against central differences.
    let mut seed = vec![0.0; NX];
    seed[0] = 1.0;
    let exact = directional(&s, &derivatives, &states, &seed);
    let d = 1e-7;
    let t = 0.02;
    let (mut plus, mut minus) = (x.clone(), x.clone());
    plus[0] += d;
    minus[0] -= d;
    s.set_time(t);
    s.set_states(&plus);
    let fp = s.derivatives();
    s.set_states(&minus);
    let fm = s.derivatives();
    s.set_states(&x);
    let scale = exact.iter().fold(1.0f64, |m, v| m.max(v.abs()));
    for i in 0..NX {
        let fd = (fp[i] - fm[i]) / (2.0 * d);
        assert!(
            (fd - exact[i]).abs() < 1e-6 * scale,
            "row {i}: {} vs {fd}",
            exact[i]
        );
    }
    assert!(exact[3].abs() > 1.0, "body.z moves the heave acceleration");
    // Knowns: every state and both inputs.
    let mut knowns = states.clone();
    knowns.extend([vr("road_height"), vr("speed")]);
    let u: Vec<f64> = (0..knowns.len())
        .map(|k| ((k * 7 + 3) % 11) as f64 - 5.0)
        .collect();
    let v: Vec<f64> = (0..NX).map(|i| ((i * 5 + 1) % 13) as f64 - 6.0).collect();
    let ju = directional(&s, &derivatives, &knowns, &u);
    let vj = adjoint(&s, &derivatives, &knowns, &v);
    let left: f64 = v.iter().zip(&ju).map(|(a, b)| a * b).sum();
    let right: f64 = vj.iter().zip(&u).map(|(a, b)| a * b).sum();
    let size = v.iter().zip(&ju).map(|(a, b)| (a * b).abs()).sum::<f64>();
    assert!(
        (left - right).abs() <= 1e-12 * size,
        "v'(Ju) = {left} vs (v'J)u = {right}"
    );
    // One unknown, one known: the adjoint is the directional derivative.
    let one = [derivatives[3]];
    let speed = [vr("speed")];
    assert_eq!(
        adjoint(&s, &one, &speed, &[1.0]),
        directional(&s, &one, &speed, &[1.0])
    );
}

/// The event indicators are model variables in FMI 3.0: fmi3GetFloat64 of them gives
/// fmi3GetEventIndicators, in Model Exchange as in Co-Simulation (where they follow the
/// ride's own state).
#[test]
fn event_indicators_are_variables() {
    let s = fmi3_me(Road {
        phi0: 32e-6,
        liftoff: true,
        seed: 3,
    });
    let mut master = Rk4 { me: &s, events: 0 };
    for k in 0..300 {
        master.step(k as f64 * 1e-4, 1e-4);
    }
    let z = s.indicators();
    let vrs = [vr("tire.front_indicator"), vr("tire.rear_indicator")];
    assert_eq!(s.reals(&vrs), z.to_vec());
    let cs = Slave3::new();
    assert_eq!(cs.set_f64("road.phi0", 32e-6), fmi3OK);
    let on = 1u8;
    assert_eq!(
        unsafe { fmi3SetBoolean(cs.c, &vr("tire.liftoff"), 1, &on, 1) },
        fmi3OK
    );
    cs.init(0.0, None);
    let mut changes = 0;
    let mut last = [true; 2];
    for k in 0..100 {
        cs.step(k as f64 * 0.005, 0.005);
        let mut z = [0.0; 2];
        assert_eq!(
            unsafe { fmi3GetFloat64(cs.c, vrs.as_ptr(), 2, z.as_mut_ptr(), 2) },
            fmi3OK
        );
        let mut contact = [0u8; 2];
        let contacts = [vr("tire.front_contact"), vr("tire.rear_contact")];
        assert_eq!(
            unsafe { fmi3GetBoolean(cs.c, contacts.as_ptr(), 2, contact.as_mut_ptr(), 2) },
            fmi3OK
        );
        for w in 0..2 {
            assert_eq!(z[w] > 0.0, contact[w] != 0, "wheel {w}: {z:?}");
            changes += usize::from((z[w] > 0.0) != last[w]);
            last[w] = z[w] > 0.0;
        }
    }
    assert!(changes > 0, "the rough road lifts a tyre");
}
