//! An independent reference for rides with tyre lift-off: the equations of motion of
//! `docs/model.md` (written from the documentation, not from `src/model`), integrated by an
//! adaptive Dormand–Prince 5(4) method with every contact change located as an event and the
//! integrator restarted there.
//!
//! The road is a function of time given by the test: the FMU's road table itself
//! ([`TableRoad`]), or that table sampled where the FMU samples it and joined by cubic Hermite
//! pieces in time ([`SampledRoad`]), which is the road the FMU's exact discretisation rides.

#![allow(dead_code)]

use escooter::model::road::RoadProfile;
use escooter::model::Params;
use nalgebra::{Matrix3, Vector3};

/// Road heights and rates under the wheels: `[front, front rate, rear, rear rate]`.
pub type RoadAt = [f64; 4];

/// A road as the reference sees it: smooth between its knots.
pub trait Road {
    /// Heights and rates at time `t`.
    fn at(&self, t: f64) -> RoadAt;
    /// The first knot after `t` (where the road's derivatives may jump), or infinity.
    fn next_knot(&self, t: f64) -> f64;
}

/// The built-in road's table at constant speed, rear wheel one wheelbase behind.
pub struct TableRoad {
    pub profile: RoadProfile,
    pub speed: f64,
    pub wheelbase: f64,
}

impl TableRoad {
    pub fn new(p: &Params, speed: f64) -> Self {
        TableRoad {
            profile: RoadProfile::new(&p.road).expect("road"),
            speed,
            wheelbase: p.wheelbase,
        }
    }
}

impl Road for TableRoad {
    fn at(&self, t: f64) -> RoadAt {
        let s = self.speed * t;
        let (zf, sf) = self.profile.height_and_slope(s);
        let (zr, sr) = self.profile.height_and_slope(s - self.wheelbase);
        [zf, self.speed * sf, zr, self.speed * sr]
    }
    fn next_knot(&self, _t: f64) -> f64 {
        f64::INFINITY
    }
}

/// A road sampled at `knots` (increasing times) and joined by cubic Hermite pieces in time
/// through the sampled heights and rates.
pub struct SampledRoad {
    knots: Vec<f64>,
    samples: Vec<RoadAt>,
}

impl SampledRoad {
    pub fn new(road: &dyn Road, mut knots: Vec<f64>) -> Self {
        knots.sort_by(f64::total_cmp);
        knots.dedup_by(|a, b| (*a - *b).abs() < 1e-13);
        let samples = knots.iter().map(|&t| road.at(t)).collect();
        SampledRoad { knots, samples }
    }
}

impl Road for SampledRoad {
    fn at(&self, t: f64) -> RoadAt {
        let i = match self.knots.partition_point(|&k| k <= t) {
            0 => 0,
            i if i >= self.knots.len() => self.knots.len() - 2,
            i => i - 1,
        };
        let (t0, t1) = (self.knots[i], self.knots[i + 1]);
        let h = t1 - t0;
        let s = (t - t0) / h;
        let (a, b) = (&self.samples[i], &self.samples[i + 1]);
        let mut out = [0.0; 4];
        for w in 0..2 {
            let (y0, d0, y1, d1) = (a[2 * w], a[2 * w + 1] * h, b[2 * w], b[2 * w + 1] * h);
            let (s2, s3) = (s * s, s * s * s);
            out[2 * w] = (2.0 * s3 - 3.0 * s2 + 1.0) * y0
                + (s3 - 2.0 * s2 + s) * d0
                + (-2.0 * s3 + 3.0 * s2) * y1
                + (s3 - s2) * d1;
            out[2 * w + 1] = ((6.0 * s2 - 6.0 * s) * y0
                + (3.0 * s2 - 4.0 * s + 1.0) * d0
                + (-6.0 * s2 + 6.0 * s) * y1
                + (3.0 * s2 - 2.0 * s) * d1)
                / h;
        }
        out
    }
    fn next_knot(&self, t: f64) -> f64 {
        let i = self.knots.partition_point(|&k| k <= t + 1e-15);
        self.knots.get(i).copied().unwrap_or(f64::INFINITY)
    }
}

/// State: `[z_body, pitch, z_wheel_front, and their rates]`, deviations from static equilibrium.
pub type State = [f64; 6];

/// The scooter's equations of motion with tyres that push and never pull.
pub struct Scooter {
    p: Params,
    mass_inv: Matrix3<f64>,
    lb: f64,
    lf: f64,
    d_fs: f64,
    n0: [f64; 2],
}

/// Which tyre touches the road: `[front, rear]`.
pub type Contact = [bool; 2];

impl Scooter {
    pub fn new(p: &Params) -> Self {
        let (m, mt) = (p.frame_mass + p.rider_mass, p.tire_mass);
        let lb = p.wheelbase / 2.0 + p.x_cg;
        let lf = p.wheelbase / 2.0 - p.x_cg;
        #[rustfmt::skip]
        let mass = Matrix3::new(
            m + mt, -mt * lb, 0.0,
            -mt * lb, p.i_pitch + mt * lb * lb, 0.0,
            0.0, 0.0, mt,
        );
        let n0 = [
            m * p.g * lb / (lf + lb) + mt * p.g,
            m * p.g * lf / (lf + lb) + mt * p.g,
        ];
        Scooter {
            p: p.clone(),
            mass_inv: mass.try_inverse().expect("mass matrix"),
            lb,
            lf,
            d_fs: 2.0 * p.suspension_zeta * (p.suspension_k * m / 2.0).sqrt(),
            n0,
        }
    }

    /// Static equilibrium on the road `r`, at rest.
    pub fn equilibrium(&self, r: &RoadAt) -> State {
        let pitch = (r[0] - r[2]) / (self.lf + self.lb);
        [r[2] + self.lb * pitch, pitch, r[0], 0.0, 0.0, 0.0]
    }

    /// The linear contact forces `F_c` (compression positive, preload included), whatever the
    /// contact: `[front, rear]`.
    pub fn contact_forces(&self, y: &State, r: &RoadAt) -> [f64; 2] {
        let (k, d) = (self.p.tire_k, self.p.tire_d);
        let z_rear = y[0] - self.lb * y[1];
        let v_rear = y[3] - self.lb * y[4];
        [
            self.n0[0] - k * (y[2] - r[0]) - d * (y[5] - r[1]),
            self.n0[1] - k * (z_rear - r[2]) - d * (v_rear - r[3]),
        ]
    }

    /// The contact that the forces give (`max(0, F_c)`: a tyre touches while `F_c > 0`).
    pub fn contact_of(&self, y: &State, r: &RoadAt) -> Contact {
        let f = self.contact_forces(y, r);
        if self.p.tire_liftoff {
            [f[0] > 0.0, f[1] > 0.0]
        } else {
            [true, true]
        }
    }

    /// Generalised accelerations in contact `c`.
    pub fn ddq(&self, y: &State, r: &RoadAt, c: Contact) -> Vector3<f64> {
        let p = &self.p;
        let f_c = self.contact_forces(y, r);
        let df = [0, 1].map(|w| if c[w] { f_c[w] } else { 0.0 } - self.n0[w]);
        let f_s = p.alpha0.cos()
            * (p.suspension_k * (y[0] + self.lf * y[1] - y[2])
                + self.d_fs * (y[3] + self.lf * y[4] - y[5]));
        let forces = Vector3::new(-f_s + df[1], -self.lf * f_s - self.lb * df[1], f_s + df[0]);
        self.mass_inv * forces
    }

    fn rhs(&self, y: &State, r: &RoadAt, c: Contact) -> State {
        let a = self.ddq(y, r, c);
        [y[3], y[4], y[5], a[0], a[1], a[2]]
    }

    /// `(feet.a_z, feet.a_x)` at constant speed.
    pub fn feet(&self, y: &State, r: &RoadAt, c: Contact) -> (f64, f64) {
        let a = self.ddq(y, r, c);
        let p = &self.p;
        (
            a[0] + (p.feet.x - p.x_cg) * a[1],
            -(p.feet.z - p.z_cg) * a[1],
        )
    }
}

/// A contact change: when, which tyre (0 front, 1 rear), and whether it now touches.
#[derive(Clone, Copy, Debug)]
pub struct ContactChange {
    pub t: f64,
    pub wheel: usize,
    pub touches: bool,
}

/// What the reference rode: `(feet.a_z, feet.a_x)` at each output time, and every change.
pub struct Ride {
    pub feet: Vec<(f64, f64)>,
    pub states: Vec<State>,
    pub changes: Vec<ContactChange>,
}

const C: [f64; 7] = [0.0, 0.2, 0.3, 0.8, 8.0 / 9.0, 1.0, 1.0];
#[rustfmt::skip]
const A: [[f64; 6]; 7] = [
    [0.0; 6],
    [0.2, 0.0, 0.0, 0.0, 0.0, 0.0],
    [3.0 / 40.0, 9.0 / 40.0, 0.0, 0.0, 0.0, 0.0],
    [44.0 / 45.0, -56.0 / 15.0, 32.0 / 9.0, 0.0, 0.0, 0.0],
    [19372.0 / 6561.0, -25360.0 / 2187.0, 64448.0 / 6561.0, -212.0 / 729.0, 0.0, 0.0],
    [9017.0 / 3168.0, -355.0 / 33.0, 46732.0 / 5247.0, 49.0 / 176.0, -5103.0 / 18656.0, 0.0],
    [35.0 / 384.0, 0.0, 500.0 / 1113.0, 125.0 / 192.0, -2187.0 / 6784.0, 11.0 / 84.0],
];
/// Fifth-order weights (the last row of `A`) minus the embedded fourth-order ones.
const E: [f64; 7] = [
    35.0 / 384.0 - 5179.0 / 57600.0,
    0.0,
    500.0 / 1113.0 - 7571.0 / 16695.0,
    125.0 / 192.0 - 393.0 / 640.0,
    -2187.0 / 6784.0 + 92097.0 / 339200.0,
    11.0 / 84.0 - 187.0 / 2100.0,
    -1.0 / 40.0,
];

/// Integration settings.
#[derive(Clone, Copy, Debug)]
pub struct Tolerance {
    pub rtol: f64,
    /// Absolute tolerance on positions [m, rad]; velocities get it times 100 per second.
    pub atol: f64,
    /// Longest step [s] (so a short flight is seen by the dense-output checks).
    pub max_step: f64,
}

impl Default for Tolerance {
    fn default() -> Self {
        Tolerance {
            rtol: 1e-10,
            atol: 1e-14,
            max_step: 5e-5,
        }
    }
}

struct Dp5<'a> {
    s: &'a Scooter,
    road: &'a dyn Road,
}

impl Dp5<'_> {
    /// One Dormand–Prince step: the fifth-order solution and the error estimate.
    fn step(&self, t: f64, y: &State, h: f64, c: Contact) -> (State, State) {
        let mut k = [[0.0; 6]; 7];
        for i in 0..6 {
            let mut yi = *y;
            for (j, kj) in k.iter().enumerate().take(i) {
                for n in 0..6 {
                    yi[n] += h * A[i][j] * kj[n];
                }
            }
            k[i] = self.s.rhs(&yi, &self.road.at(t + C[i] * h), c);
        }
        let mut y1 = *y;
        for (i, ki) in k.iter().enumerate().take(6) {
            for n in 0..6 {
                y1[n] += h * A[6][i] * ki[n];
            }
        }
        // The seventh stage is the derivative at the fifth-order solution (FSAL).
        k[6] = self.s.rhs(&y1, &self.road.at(t + h), c);
        let mut err = [0.0; 6];
        for (i, ki) in k.iter().enumerate() {
            for n in 0..6 {
                err[n] += h * E[i] * ki[n];
            }
        }
        (y1, err)
    }

    fn error_norm(&self, y0: &State, y1: &State, err: &State, tol: &Tolerance) -> f64 {
        let mut sum = 0.0;
        for n in 0..6 {
            let atol = if n < 3 { tol.atol } else { tol.atol * 100.0 };
            let scale = atol + tol.rtol * y0[n].abs().max(y1[n].abs());
            sum += (err[n] / scale).powi(2);
        }
        (sum / 6.0).sqrt()
    }

    /// Whether the contact at `(t, y)` contradicts `c` for some tyre.
    fn contradicts(&self, t: f64, y: &State, c: Contact) -> bool {
        self.s.contact_of(y, &self.road.at(t)) != c
    }
}

/// Rides from `t = 0` in equilibrium to the last of `outputs` (increasing times > 0).
pub fn ride(s: &Scooter, road: &dyn Road, outputs: &[f64], tol: Tolerance) -> Ride {
    ride_perturbed(s, road, outputs, tol, 0.0)
}

/// [`ride`] with `dv` [m/s] added to the body's vertical velocity at the start.
pub fn ride_perturbed(
    s: &Scooter,
    road: &dyn Road,
    outputs: &[f64],
    tol: Tolerance,
    dv: f64,
) -> Ride {
    let dp = Dp5 { s, road };
    let mut t = 0.0;
    let mut y = s.equilibrium(&road.at(0.0));
    y[3] += dv;
    let mut c = s.contact_of(&y, &road.at(0.0));
    let mut h = tol.max_step;
    let mut out = Ride {
        feet: Vec::with_capacity(outputs.len()),
        states: Vec::with_capacity(outputs.len()),
        changes: Vec::new(),
    };
    for &t_out in outputs {
        while t < t_out {
            let stop = t_out.min(road.next_knot(t));
            let h_try = h.min(tol.max_step).min(stop - t);
            let (y1, err) = dp.step(t, &y, h_try, c);
            let e = dp.error_norm(&y, &y1, &err, &tol);
            if e > 1.0 {
                h = h_try * (0.9 * e.powf(-0.2)).max(0.2);
                continue;
            }
            let t1 = if h_try == stop - t { stop } else { t + h_try };
            // A contact change inside the step, seen at its end or at interior points.
            let probe = (1..=4).map(|i| t + h_try * i as f64 / 4.0);
            let hit = probe
                .map(|tp| {
                    let yp = if tp == t + h_try {
                        y1
                    } else {
                        dp.step(t, &y, tp - t, c).0
                    };
                    (tp, yp)
                })
                .find(|(tp, yp)| dp.contradicts(*tp, yp, c));
            if let Some((t_hi, _)) = hit {
                let (mut lo, mut hi) = (t, t_hi);
                while hi - lo > 1e-15 * hi.max(1.0) {
                    let mid = 0.5 * (lo + hi);
                    if mid <= lo || mid >= hi {
                        break;
                    }
                    let ym = dp.step(t, &y, mid - t, c).0;
                    if dp.contradicts(mid, &ym, c) {
                        hi = mid;
                    } else {
                        lo = mid;
                    }
                }
                let y_hi = dp.step(t, &y, hi - t, c).0;
                let new = s.contact_of(&y_hi, &road.at(hi));
                for w in 0..2 {
                    if new[w] != c[w] {
                        out.changes.push(ContactChange {
                            t: hi,
                            wheel: w,
                            touches: new[w],
                        });
                    }
                }
                t = hi;
                y = y_hi;
                c = new;
                continue;
            }
            t = t1;
            y = y1;
            h = h_try * (0.9 * e.max(1e-10).powf(-0.2)).min(5.0);
        }
        let r = road.at(t);
        out.feet.push(s.feet(&y, &r, c));
        out.states.push(y);
    }
    out
}
