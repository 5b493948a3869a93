//! Speed that changes (`docs/model.md#varying-speed`): the vehicle's own acceleration in every
//! body point's `a_x` and in the ISO results, and the pitch moment of braking and accelerating,
//! checked against hand-computed load transfer, an independent integrator of the documented
//! equations and an independent Wd filter.

use escooter::model::snapshot::{Decoder, Encoder};
use escooter::model::{Inputs, Outputs, Params, Simulator};
use nalgebra::{Matrix3, Vector3};

/// A flat built-in road, so the mechanics see only the vehicle acceleration.
fn flat(liftoff: bool) -> Params {
    let mut p = Params::default();
    p.road.phi0 = 0.0;
    p.tire_liftoff = liftoff;
    p
}

fn ramp(speed: f64, rate: f64) -> Inputs {
    Inputs {
        speed,
        speed_rate: rate,
        ..Default::default()
    }
}

/// The pitch moment per unit acceleration, from the documentation: every mass's inertial force
/// times its height above the road (wheel centres at the tyre radius).
fn moment_per_accel(p: &Params) -> f64 {
    let m = p.frame_mass + p.rider_mass;
    m * (p.z_cg + p.tire_radius) + 2.0 * p.tire_mass * p.tire_radius
}

/// Static rear tyre load, from the documentation.
fn rear_preload(p: &Params) -> f64 {
    let m = p.frame_mass + p.rider_mass;
    let (lb, lf) = (p.wheelbase / 2.0 + p.x_cg, p.wheelbase / 2.0 - p.x_cg);
    m * p.g * lf / (lf + lb) + p.tire_mass * p.g
}

/// Rides `secs` seconds in steps of `dt` after `inputs` were applied; outputs at every point.
fn ride(sim: &mut Simulator, inputs: Inputs, dt: f64, secs: f64) -> Vec<Outputs> {
    sim.set_inputs(inputs).unwrap();
    let n = (secs / dt).round() as usize;
    (0..n)
        .map(|_| {
            sim.advance(dt).unwrap();
            Outputs::of(sim)
        })
        .collect()
}

#[test]
fn steady_braking_moves_the_hand_computed_load_from_the_rear_tyre_to_the_front() {
    let p = flat(false);
    let a = -1.2;
    let mut sim = Simulator::new(&p, ramp(10.0, 0.0), 0.0).unwrap();
    let before = ride(&mut sim, ramp(10.0, 0.0), 1e-3, 0.5);
    // Long enough for the slowest mode (about 1/s) to settle to 1e-5.
    let braking = ride(&mut sim, ramp(10.0, a), 1e-3, 7.5);
    let end = braking.last().unwrap();
    let start = before.last().unwrap();
    // Quasi-static: the moment a * sum(m h) is taken by the tyres a wheelbase apart.
    let transfer = moment_per_accel(&p) * a / p.wheelbase;
    let rear = end.tire_rear_force - start.tire_rear_force;
    let front = end.tire_front_force - start.tire_front_force;
    println!("load transfer {transfer:.4} N: rear {rear:.4} N, front {front:.4} N");
    assert!(
        (rear - transfer).abs() < 1e-5 * transfer.abs(),
        "rear {rear} vs {transfer}"
    );
    assert!(
        (front + transfer).abs() < 1e-5 * transfer.abs(),
        "front {front} vs {}",
        -transfer
    );
    assert!(end.body_pitch < 0.0, "braking pitches the nose down");
    // Settled: no pitch acceleration is left, so every point feels just the vehicle's.
    assert!((end.feet_a_x - a).abs() < 1e-5, "feet.a_x {}", end.feet_a_x);
    assert!(
        (end.hands_a_x - a).abs() < 1e-5,
        "hands.a_x {}",
        end.hands_a_x
    );
    assert_eq!(end.vehicle_a_x, a);
    assert_eq!(
        start.feet_a_x, 0.0,
        "nothing at constant speed on a flat road"
    );
}

#[test]
fn a_hard_brake_lifts_the_rear_wheel_and_a_gentle_one_does_not() {
    let p = flat(true);
    // Beyond this deceleration the moment exceeds what the rear preload can hold.
    let critical = rear_preload(&p) * p.wheelbase / moment_per_accel(&p);
    let lifted = |a: f64| {
        let mut sim = Simulator::new(&p, ramp(12.0, 0.0), 0.0).unwrap();
        ride(&mut sim, ramp(12.0, -a), 1e-3, 0.4)
            .iter()
            .any(|o| !o.tire_rear_contact)
    };
    println!("critical deceleration {critical:.3} m/s2");
    assert!(
        lifted(1.2 * critical),
        "a brake at 1.2 x critical lifts the rear wheel"
    );
    assert!(
        !lifted(0.4 * critical),
        "a brake at 0.4 x critical keeps it down"
    );
}

/// The documented equations of motion with the pitch moment of the vehicle acceleration,
/// written from `docs/model.md` (not from `src/model`), integrated by RK4 on a flat road.
struct Reference {
    p: Params,
    mass_inv: Matrix3<f64>,
}

impl Reference {
    fn new(p: &Params) -> Self {
        let (m, mt) = (p.frame_mass + p.rider_mass, p.tire_mass);
        let lb = p.wheelbase / 2.0 + p.x_cg;
        let mass = Matrix3::new(
            m + mt,
            -mt * lb,
            0.0,
            -mt * lb,
            p.i_pitch + mt * lb * lb,
            0.0,
            0.0,
            0.0,
            mt,
        );
        Reference {
            p: p.clone(),
            mass_inv: mass.try_inverse().unwrap(),
        }
    }

    /// Generalised accelerations of positions `q`, velocities `v` at vehicle acceleration `a`.
    fn ddq(&self, q: &Vector3<f64>, v: &Vector3<f64>, a: f64) -> Vector3<f64> {
        let p = &self.p;
        let (lb, lf) = (p.wheelbase / 2.0 + p.x_cg, p.wheelbase / 2.0 - p.x_cg);
        let d_fs =
            2.0 * p.suspension_zeta * (p.suspension_k * (p.frame_mass + p.rider_mass) / 2.0).sqrt();
        let c = p.alpha0.cos();
        let f_s =
            c * (p.suspension_k * (q[0] + lf * q[1] - q[2]) + d_fs * (v[0] + lf * v[1] - v[2]));
        let df_f = -p.tire_k * q[2] - p.tire_d * v[2];
        let df_r = -p.tire_k * (q[0] - lb * q[1]) - p.tire_d * (v[0] - lb * v[1]);
        let forces = Vector3::new(
            -f_s + df_r,
            -lf * f_s - lb * df_r + moment_per_accel(p) * a,
            f_s + df_f,
        );
        self.mass_inv * forces
    }

    /// RK4 over `[0, secs]` with `sub` substeps per `dt`, acceleration `a(t)`; returns
    /// `(pitch, feet a_x)` at every `dt`.
    fn ride(&self, a: impl Fn(f64) -> f64, dt: f64, secs: f64, sub: usize) -> Vec<(f64, f64)> {
        let (mut q, mut v) = (Vector3::zeros(), Vector3::zeros());
        let h = dt / sub as f64;
        let n = (secs / dt).round() as usize;
        let mut out = Vec::with_capacity(n);
        for k in 0..n {
            // The acceleration is constant over each communication step.
            let acc = a(k as f64 * dt);
            for _ in 0..sub {
                let f = |q: &Vector3<f64>, v: &Vector3<f64>| (*v, self.ddq(q, v, acc));
                let (k1q, k1v) = f(&q, &v);
                let (k2q, k2v) = f(&(q + k1q * (h / 2.0)), &(v + k1v * (h / 2.0)));
                let (k3q, k3v) = f(&(q + k2q * (h / 2.0)), &(v + k2v * (h / 2.0)));
                let (k4q, k4v) = f(&(q + k3q * h), &(v + k3v * h));
                q += (k1q + k2q * 2.0 + k3q * 2.0 + k4q) * (h / 6.0);
                v += (k1v + k2v * 2.0 + k3v * 2.0 + k4v) * (h / 6.0);
            }
            let ddq = self.ddq(&q, &v, acc);
            out.push((q[1], acc - (self.p.feet.z - self.p.z_cg) * ddq[1]));
        }
        out
    }
}

/// Relative r.m.s. difference of `x` from `reference`.
fn rel_rms(x: &[f64], reference: &[f64]) -> f64 {
    let diff: f64 = x.iter().zip(reference).map(|(a, b)| (a - b).powi(2)).sum();
    let scale: f64 = reference.iter().map(|b| b * b).sum();
    (diff / scale).sqrt()
}

#[test]
fn braking_transient_matches_an_independent_integrator() {
    let p = flat(false);
    let (dt, a) = (1e-3, -3.0);
    // Brake for 0.8 s, then ride on at the lower constant speed: a pulse of deceleration.
    let accel = |t: f64| {
        if (0.2..1.0).contains(&(t + 1e-9)) {
            a
        } else {
            0.0
        }
    };
    let mut sim = Simulator::new(&p, ramp(8.0, 0.0), 0.0).unwrap();
    let mut fmu = ride(&mut sim, ramp(8.0, 0.0), dt, 0.2);
    fmu.extend(ride(&mut sim, ramp(8.0, a), dt, 0.8));
    fmu.extend(ride(&mut sim, ramp(8.0 + 0.8 * a, 0.0), dt, 1.0));
    // Outputs after a step at time t belong to t + dt; the reference reports the same way.
    let reference = Reference::new(&p).ride(accel, dt, 2.0, 50);
    let pitch: Vec<f64> = fmu.iter().map(|o| o.body_pitch).collect();
    let feet: Vec<f64> = fmu.iter().map(|o| o.feet_a_x).collect();
    let ref_pitch: Vec<f64> = reference.iter().map(|r| r.0).collect();
    // The reference's a_x at the end of each step with the step's own acceleration, like the
    // FMU's (the acceleration of the step that ended there).
    let ref_feet: Vec<f64> = reference.iter().map(|r| r.1).collect();
    let (e_pitch, e_feet) = (rel_rms(&pitch, &ref_pitch), rel_rms(&feet, &ref_feet));
    println!("relative r.m.s. difference: pitch {e_pitch:.2e}, feet.a_x {e_feet:.2e}");
    assert!(e_pitch < 1e-9, "pitch {e_pitch}");
    assert!(e_feet < 1e-9, "feet.a_x {e_feet}");
}

#[test]
fn a_speed_change_without_derivative_is_an_impulse_spread_over_the_next_step() {
    let p = flat(false);
    let (dt, dv) = (0.01, -0.06);
    let mut jump = Simulator::new(&p, ramp(6.0, 0.0), 0.0).unwrap();
    let mut explicit = jump.clone();
    ride(&mut jump, ramp(6.0, 0.0), dt, 0.5);
    ride(&mut explicit, ramp(6.0, 0.0), dt, 0.5);
    // The same velocity change, as a jump of the value or as a derivative over one step.
    let a = ride(&mut jump, ramp(6.0 + dv, 0.0), dt, 1.0);
    let mut b = ride(&mut explicit, ramp(6.0, dv / dt), dt, dt);
    b.extend(ride(&mut explicit, ramp(6.0 + dv, 0.0), dt, 1.0 - dt));
    assert!((a[0].vehicle_a_x - dv / dt).abs() < 1e-12 * (dv / dt).abs());
    assert_eq!(a[1].vehicle_a_x, 0.0, "spread over one step only");
    let impulse: f64 = a.iter().map(|o| o.vehicle_a_x * dt).sum();
    assert!((impulse - dv).abs() < 1e-12, "impulse {impulse} vs {dv}");
    for (k, (x, y)) in a.iter().zip(&b).enumerate() {
        let tol = 1e-12 * (1.0 + y.feet_a_x.abs());
        assert!(
            (x.body_pitch - y.body_pitch).abs() < 1e-15,
            "pitch at step {k}"
        );
        assert!(
            (x.feet_a_x - y.feet_a_x).abs() < tol,
            "feet.a_x at step {k}"
        );
        assert!(
            (x.feet.awx - y.feet.awx).abs() < tol,
            "feet.awx at step {k}"
        );
    }
}

/// A biquad from an analog second-order section by the bilinear transform at `fs`.
fn biquad(b: [f64; 3], a: [f64; 3], fs: f64) -> ([f64; 3], [f64; 3]) {
    let k = 2.0 * fs;
    let z = |c: [f64; 3]| {
        [
            c[2] * k * k + c[1] * k + c[0],
            2.0 * (c[0] - c[2] * k * k),
            c[2] * k * k - c[1] * k + c[0],
        ]
    };
    let (bz, az) = (z(b), z(a));
    (bz.map(|v| v / az[0]), az.map(|v| v / az[0]))
}

/// ISO 2631-1 Wd (band limits 0.4 and 100 Hz, a-v transition at 2 Hz, Q 0.63) as three
/// biquads, written from the standard's formulas.
fn wd_filter(x: &[f64], fs: f64) -> Vec<f64> {
    let w = |f: f64| 2.0 * std::f64::consts::PI * f;
    let q = std::f64::consts::FRAC_1_SQRT_2;
    let (w1, w2, w3, w4, q4) = (w(0.4), w(100.0), w(2.0), w(2.0), 0.63);
    let sections = [
        // s^2 / (s^2 + w1/Q s + w1^2)
        biquad([0.0, 0.0, 1.0], [w1 * w1, w1 / q, 1.0], fs),
        // 1 / (1 + s/(Q w2) + s^2/w2^2)
        biquad([1.0, 0.0, 0.0], [1.0, 1.0 / (q * w2), 1.0 / (w2 * w2)], fs),
        // (1 + s/w3) / (1 + s/(Q4 w4) + s^2/w4^2)
        biquad(
            [1.0, 1.0 / w3, 0.0],
            [1.0, 1.0 / (q4 * w4), 1.0 / (w4 * w4)],
            fs,
        ),
    ];
    cascade(x, &sections)
}

/// `x` through biquad sections in turn.
fn cascade(x: &[f64], sections: &[([f64; 3], [f64; 3])]) -> Vec<f64> {
    let mut y = x.to_vec();
    for &(b, a) in sections {
        let (mut x1, mut x2, mut y1, mut y2) = (0.0, 0.0, 0.0, 0.0);
        for v in y.iter_mut() {
            let out = b[0] * *v + b[1] * x1 + b[2] * x2 - a[1] * y1 - a[2] * y2;
            (x2, x1, y2, y1) = (x1, *v, y1, out);
            *v = out;
        }
    }
    y
}

/// Difference of the FMU's `feet.awx` from an independent Wd of its `feet.a_x`, at steps `dt`,
/// over a ride that brakes at 2 m/s2 for 2 s; and the ride's last outputs.
fn awx_vs_independent_wd(dt: f64) -> (f64, Outputs) {
    let p = flat(false);
    let mut sim = Simulator::new(&p, ramp(9.0, 0.0), 0.0).unwrap();
    let mut o = ride(&mut sim, ramp(9.0, 0.0), dt, 0.5);
    o.extend(ride(&mut sim, ramp(9.0, -2.0), dt, 2.0));
    o.extend(ride(&mut sim, ramp(5.0, 0.0), dt, 1.5));
    let a_x: Vec<f64> = std::iter::once(0.0)
        .chain(o.iter().map(|o| o.feet_a_x))
        .collect();
    let reference = wd_filter(&a_x, 1.0 / dt);
    let awx: Vec<f64> = o.iter().map(|o| o.feet.awx).collect();
    (rel_rms(&awx, &reference[1..]), *o.last().unwrap())
}

#[test]
fn weighted_longitudinal_acceleration_is_wd_of_the_full_a_x() {
    // The bilinear reference sees the braking's step of `a` only at samples: its error is
    // first order in the step, so the difference must halve with it.
    let (coarse, _) = awx_vs_independent_wd(2e-4);
    let (fine, end) = awx_vs_independent_wd(1e-4);
    println!("feet.awx vs independent Wd: {coarse:.2e} at 0.2 ms, {fine:.2e} at 0.1 ms");
    assert!(fine < 1.5e-3, "{fine}");
    assert!(
        fine < 0.6 * coarse,
        "{fine} vs {coarse}: not the reference's own error"
    );
    assert!(end.feet.awx_rms > 0.05, "braking shows in the ISO results");
    assert!(end.comfort_index > 0.05);
}

/// ISO 5349-1 Wh (band limits 10^0.8 and 10^3.1 Hz, a-v transition at 100/(2 pi) Hz, Q 0.64)
/// as three biquads, written from the standard's formulas.
fn wh_filter(x: &[f64], fs: f64) -> Vec<f64> {
    let w = |f: f64| 2.0 * std::f64::consts::PI * f;
    let q = std::f64::consts::FRAC_1_SQRT_2;
    let (w1, w2, w4, q4) = (w(10f64.powf(0.8)), w(10f64.powf(3.1)), 100.0, 0.64);
    let sections = [
        biquad([0.0, 0.0, 1.0], [w1 * w1, w1 / q, 1.0], fs),
        biquad([1.0, 0.0, 0.0], [1.0, 1.0 / (q * w2), 1.0 / (w2 * w2)], fs),
        biquad(
            [1.0, 1.0 / w4, 0.0],
            [1.0, 1.0 / (q4 * w4), 1.0 / (w4 * w4)],
            fs,
        ),
    ];
    cascade(x, &sections)
}

/// Difference of the FMU's `hands.ahw_x` from an independent Wh of its `hands.a_x`, at steps
/// `dt`, over a ride that brakes hard for 0.3 s.
fn ahw_vs_independent_wh(dt: f64) -> f64 {
    let p = flat(false);
    let mut sim = Simulator::new(&p, ramp(9.0, 0.0), 0.0).unwrap();
    let mut o = ride(&mut sim, ramp(9.0, 0.0), dt, 0.2);
    o.extend(ride(&mut sim, ramp(9.0, -4.0), dt, 0.3));
    o.extend(ride(&mut sim, ramp(7.8, 0.0), dt, 0.5));
    let a_x: Vec<f64> = std::iter::once(0.0)
        .chain(o.iter().map(|o| o.hands_a_x))
        .collect();
    let reference = wh_filter(&a_x, 1.0 / dt);
    let ahw: Vec<f64> = o.iter().map(|o| o.hands.ahw_x).collect();
    assert!(
        o.last().unwrap().hands.ahw_x_rms > 0.01,
        "braking shows at the hands"
    );
    rel_rms(&ahw, &reference[1..])
}

#[test]
fn weighted_handlebar_acceleration_is_wh_of_the_full_a_x() {
    // As for Wd at the feet: the reference's error is first order in the step.
    let (coarse, fine) = (ahw_vs_independent_wh(4e-5), ahw_vs_independent_wh(2e-5));
    println!("hands.ahw_x vs independent Wh: {coarse:.2e} at 40 us, {fine:.2e} at 20 us");
    assert!(fine < 1e-3, "{fine}");
    assert!(
        fine < 0.6 * coarse,
        "{fine} vs {coarse}: not the reference's own error"
    );
}

#[test]
fn a_saved_state_in_the_middle_of_braking_continues_bit_identically() {
    let p = flat(true);
    let mut sim = Simulator::new(&p, ramp(8.0, 0.0), 0.0).unwrap();
    ride(&mut sim, ramp(8.0, -2.0), 1e-3, 0.3);
    // A jump not yet spread over a step travels with the state too.
    sim.set_inputs(ramp(7.0, 0.0)).unwrap();
    let mut e = Encoder::default();
    sim.save(&mut e);
    let mut restored = Simulator::load(&p, &mut Decoder::new(&e.bytes)).unwrap();
    for _ in 0..300 {
        sim.advance(1e-3).unwrap();
        restored.advance(1e-3).unwrap();
        assert_eq!(Outputs::of(&sim), Outputs::of(&restored));
    }
    assert!(Outputs::of(&sim).feet.awx_rms > 0.0);
}
