//! Contact changes located inside a piece (`docs/model.md#contact-events`).
//!
//! The bisection of [`super::simulator`] narrows a contact change down to a cell of
//! `step / 2^MAX_BISECTIONS`; inside that cell the change is located where the linear contact
//! force crosses zero, on the piece's own exact solution. The cell is short (7.8 us at the
//! default step, a few hundredths of a radian of the fastest mode), so the solution is its
//! Taylor series, summed to rounding: the state's series follows from
//! `x' = A x + B u + Bd u' + bc + ba a` with the cubic road of the cell as a polynomial input.
//! The contact force is linear in the mechanical state, so its series is a polynomial whose
//! first sign change is bracketed by sampling and solved to rounding. The cell is then stepped
//! to the change in the old mode and on in the new one, by the same series.

use nalgebra::{DMatrix, DVector};

use super::dynamics::{ContactMode, LinearSystem, Mechanics, RoadSample, MECH};
use crate::kernel::LANES;

/// Most contact changes located in one cell; any further one waits for the cell's end.
pub const MAX_CHANGES: usize = 4;
/// Samples of the contact force polynomial that bracket its first sign change in a cell.
const SAMPLES: usize = 8;
/// Longest Taylor series summed.
const MAX_TERMS: usize = 40;
/// A series ends at the first term (past the road's cubic) below this part of the largest.
const TERM_TOLERANCE: f64 = 1e-17;

/// Inputs over a cell: the cubic road under each wheel (front, rear) as monomial
/// coefficients in the time since the cell's start.
pub type Road = [[f64; 4]; 2];

/// The road polynomials of a piece of length `len` with Hermite vector `hermite`
/// (`[front, front rate] x (start, end)`, then the same for the rear).
pub fn road_of(hermite: &[f64; 8], len: f64) -> Road {
    let cubic = |y0: f64, d0: f64, y1: f64, d1: f64| {
        let (h2, h3) = (len * len, len * len * len);
        [
            y0,
            d0,
            (3.0 * (y1 - y0) - (2.0 * d0 + d1) * len) / h2,
            (2.0 * (y0 - y1) + (d0 + d1) * len) / h3,
        ]
    };
    [
        cubic(hermite[0], hermite[1], hermite[2], hermite[3]),
        cubic(hermite[4], hermite[5], hermite[6], hermite[7]),
    ]
}

/// The same road seen from `s` seconds later.
pub fn shift(road: &Road, s: f64) -> Road {
    road.map(|c| {
        [
            c[0] + s * (c[1] + s * (c[2] + s * c[3])),
            c[1] + s * (2.0 * c[2] + s * 3.0 * c[3]),
            c[2] + 3.0 * s * c[3],
            c[3],
        ]
    })
}

/// Height and rate of a road polynomial at `s`.
fn value_rate(c: &[f64; 4], s: f64) -> (f64, f64) {
    (
        c[0] + s * (c[1] + s * (c[2] + s * c[3])),
        c[1] + s * (2.0 * c[2] + s * 3.0 * c[3]),
    )
}

/// The Hermite vector of the piece `[0, len]` of `road`.
pub fn hermite_of(road: &Road, len: f64) -> [f64; 8] {
    let (f0, r0) = (value_rate(&road[0], 0.0), value_rate(&road[1], 0.0));
    let (f1, r1) = (value_rate(&road[0], len), value_rate(&road[1], len));
    [f0.0, f0.1, f1.0, f1.1, r0.0, r0.1, r1.0, r1.1]
}

/// The road sample at `s`.
pub fn sample(road: &Road, s: f64) -> RoadSample {
    let (f, r) = (value_rate(&road[0], s), value_rate(&road[1], s));
    RoadSample {
        front: f.0,
        front_rate: f.1,
        rear: r.0,
        rear_rate: r.1,
    }
}

/// One contact mode's continuous system in a padded layout of `P` values, by columns: the
/// mechanics drive every state, each filter block only itself (checked when built).
#[derive(Clone, Debug)]
pub struct DenseSystem<const P: usize> {
    /// Columns of the mechanical states.
    mech: [[f64; P]; MECH],
    /// Each filter block's own transition, in 2-state sections (parallel form): lane `i` sees
    /// itself (`[0]`) and its section partner `i ^ 1` (`[1]`).
    blocks: Box<[[[f64; LANES]; 2]]>,
    /// Road height and height-rate columns, front then rear.
    b: [[f64; P]; 2],
    bd: [[f64; P]; 2],
    bc: [f64; P],
    /// Column of the vehicle acceleration.
    ba: [f64; P],
}

impl<const P: usize> DenseSystem<P> {
    /// The system `s` with the vehicle acceleration column `ba`, its state `i` placed at
    /// `index[i]` of the padded layout.
    pub fn new(s: &LinearSystem, ba: &DVector<f64>, index: &[usize]) -> Self {
        let n = s.a.nrows();
        assert_eq!(index.len(), n, "one padded index per state");
        let mut mech = [[0.0; P]; MECH];
        let mut blocks = vec![[[0.0; LANES]; 2]; P / LANES - 1].into_boxed_slice();
        for i in 0..n {
            for j in 0..n {
                let (r, c) = (index[i], index[j]);
                let v = s.a[(i, j)];
                if c < MECH {
                    mech[c][r] = v;
                } else if r >= LANES && r / LANES == c / LANES && (r ^ c) < 2 {
                    blocks[r / LANES - 1][(r ^ c) % 2][r % LANES] = v;
                } else {
                    assert!(
                        v == 0.0,
                        "state {i} depends on state {j} outside its section"
                    );
                }
            }
        }
        let column = |m: &DMatrix<f64>, j: usize| {
            let mut c = [0.0; P];
            for i in 0..n {
                c[index[i]] = m[(i, j)];
            }
            c
        };
        let vector = |v: &DVector<f64>| {
            let mut c = [0.0; P];
            for i in 0..n {
                c[index[i]] = v[i];
            }
            c
        };
        DenseSystem {
            mech,
            blocks,
            b: [column(&s.b, 0), column(&s.b, 1)],
            bd: [column(&s.bd, 0), column(&s.bd, 1)],
            bc: vector(&s.bc),
            ba: vector(ba),
        }
    }

    /// The next Taylor coefficient `t_{j+1}` of the first `rows` states from `t_j` (`x(s) =
    /// sum t_j s^j`), the road `u` as polynomials and the constant forcing in `t_1` only.
    #[inline(always)]
    fn next_term<const ROWS: usize>(
        &self,
        t: &[f64; P],
        j: usize,
        u: &Road,
        accel: f64,
    ) -> [f64; P] {
        let rows = ROWS;
        let mut out = [0.0; P];
        for (col, &tc) in self.mech.iter().zip(t) {
            for (o, a) in out[..rows].iter_mut().zip(col) {
                *o += a * tc;
            }
        }
        for (b, block) in self.blocks.iter().enumerate() {
            let base = (b + 1) * LANES;
            if base >= rows {
                break;
            }
            let (o, x) = (&mut out[base..base + LANES], &t[base..base + LANES]);
            for i in 0..LANES {
                o[i] += block[0][i] * x[i] + block[1][i] * x[i ^ 1];
            }
        }
        let mut input = |col: &[f64; P], v: f64| {
            for (o, a) in out[..rows].iter_mut().zip(col) {
                *o += a * v;
            }
        };
        if j < 4 {
            input(&self.b[0], u[0][j]);
            input(&self.b[1], u[1][j]);
        }
        if j < 3 {
            input(&self.bd[0], (j + 1) as f64 * u[0][j + 1]);
            input(&self.bd[1], (j + 1) as f64 * u[1][j + 1]);
        }
        if j == 0 {
            input(&self.bc, 1.0);
            if accel != 0.0 {
                input(&self.ba, accel);
            }
        }
        let inv = 1.0 / (j + 1) as f64;
        for o in &mut out[..rows] {
            *o *= inv;
        }
        out
    }

    /// Sums the Taylor series of the first `rows` states over `len` until its terms are below
    /// rounding, handing each term `t_j` (of `x(s) = sum t_j s^j`) to `each` with `j`.
    #[inline(always)]
    fn series<const ROWS: usize>(
        &self,
        x: &[f64; P],
        u: &Road,
        accel: f64,
        len: f64,
        mut each: impl FnMut(usize, &[f64; P]),
    ) {
        let size = |t: &[f64; P]| t[..ROWS].iter().fold(0.0f64, |m, v| m.max(v.abs()));
        let mut t = *x;
        each(0, &t);
        let mut scale = size(&t);
        let mut power = 1.0;
        for j in 0..MAX_TERMS - 1 {
            t = self.next_term::<ROWS>(&t, j, u, accel);
            each(j + 1, &t);
            power *= len;
            let term = size(&t) * power;
            scale = scale.max(term);
            if j >= 3 && term <= TERM_TOLERANCE * scale {
                return;
            }
        }
    }

    /// The state `len` seconds on from `x`, with the road `u` (polynomials from now).
    pub fn advance(&self, x: &[f64; P], u: &Road, accel: f64, len: f64) -> [f64; P] {
        let mut sum = [0.0; P];
        let mut power = 1.0;
        self.series::<P>(x, u, accel, len, |_, t| {
            for (s, v) in sum.iter_mut().zip(t) {
                *s += v * power;
            }
            power *= len;
        });
        sum
    }
}

/// The contact changes of a cell: the dense systems of every mode, and the mechanics for the
/// contact forces.
#[derive(Clone, Debug)]
pub struct Locator<const P: usize> {
    systems: [DenseSystem<P>; ContactMode::COUNT],
    mech: Mechanics,
}

/// A contact change found in a cell.
#[derive(Clone, Copy, Debug)]
pub struct Change {
    /// Seconds after the start of the search.
    pub after: f64,
    /// The contact mode from then on.
    pub mode: ContactMode,
}

impl<const P: usize> Locator<P> {
    /// The locator of `systems` (in [`ContactMode::ALL`] order).
    pub fn new(systems: [DenseSystem<P>; ContactMode::COUNT], mech: &Mechanics) -> Self {
        Locator {
            systems,
            mech: mech.clone(),
        }
    }

    /// The system of `mode`.
    pub fn system(&self, mode: ContactMode) -> &DenseSystem<P> {
        &self.systems[mode.index()]
    }

    /// The first contact change within `len` seconds of state `x` in `mode` under the road
    /// `u`, if the sampled contact forces show one.
    pub fn first_change(
        &self,
        x: &[f64; P],
        u: &Road,
        accel: f64,
        mode: ContactMode,
        len: f64,
    ) -> Option<Change> {
        // The contact forces are affine in the mechanical state and the road: their series
        // are the forces of the state's terms (the preload in the first one only).
        let preload = self.mech.preload();
        let mut forces = [[0.0; 2]; MAX_TERMS];
        let mut n = 0;
        self.system(mode).series::<MECH>(x, u, accel, len, |j, t| {
            let coef = |c: &[f64; 4], k: usize| if k < 4 { c[k] } else { 0.0 };
            let road = RoadSample {
                front: coef(&u[0], j),
                front_rate: (j + 1) as f64 * coef(&u[0], j + 1),
                rear: coef(&u[1], j),
                rear_rate: (j + 1) as f64 * coef(&u[1], j + 1),
            };
            let (f, r) = self.mech.contact_forces(&t[0..3], &t[3..MECH], &road);
            forces[j] = if j == 0 {
                [f, r]
            } else {
                [f - preload.0, r - preload.1]
            };
            n = j + 1;
        });
        let forces = &forces[..n];
        let force = |s: f64, w: usize| forces.iter().rev().fold(0.0, |g, c| g * s + c[w]);
        let rate = |s: f64, w: usize| {
            (1..n)
                .rev()
                .fold(0.0, |g, j| g * s + j as f64 * forces[j][w])
        };
        let mode_at = |s: f64| ContactMode::new(force(s, 0) > 0.0, force(s, 1) > 0.0);
        let touches = [mode.front(), mode.rear()];
        let side = touches.map(|t| if t { 1.0 } else { -1.0 });
        // Both forces and their rates at `s`, in one Horner pass.
        let at = |s: f64| {
            let (mut v, mut d) = ([0.0; 2], [0.0; 2]);
            for c in forces.iter().rev() {
                for w in 0..2 {
                    d[w] = d[w] * s + v[w];
                    v[w] = v[w] * s + c[w];
                }
            }
            (v, d)
        };
        // The start is in `mode` (a tyre that just changed has a force a rounding from zero).
        let mut lo = 0.0;
        let mut rate_lo = at(0.0).1;
        let mut hi = None;
        'samples: for k in 1..=SAMPLES {
            let s = len * k as f64 / SAMPLES as f64;
            let (v, d) = at(s);
            if ContactMode::new(v[0] > 0.0, v[1] > 0.0) != mode {
                hi = Some(s);
                break;
            }
            // A force on its side at both samples that turns back towards zero between them
            // and away again has its extremum there: past zero, the change is before it.
            for w in 0..2 {
                if side[w] * rate_lo[w] < 0.0 && side[w] * d[w] > 0.0 {
                    let turn = crossing(|t| side[w] * rate(t, w), false, lo, s);
                    if side[w] * force(turn, w) <= 0.0 {
                        hi = Some(turn);
                        break 'samples;
                    }
                }
            }
            lo = s;
            rate_lo = d;
        }
        let hi = hi?;
        let mut first = hi;
        for (w, &touching) in touches.iter().enumerate() {
            if (force(hi, w) > 0.0) != touching {
                first = first.min(crossing(|s| force(s, w), touching, lo, hi));
            }
        }
        let hi = first;
        Some(Change {
            after: hi,
            mode: mode_at(hi),
        })
    }
}

/// Where `f` first leaves the side it is on at `lo` (`f > 0` for `positive`), bracketed by
/// `hi` where it has left: the Illinois variant of regula falsi, to rounding. Returns a point
/// already past the crossing.
fn crossing(f: impl Fn(f64) -> f64, positive: bool, mut lo: f64, mut hi: f64) -> f64 {
    let left = |v: f64| (v > 0.0) != positive;
    let (mut f_lo, mut f_hi) = (f(lo), f(hi));
    let mut side = 0;
    for _ in 0..100 {
        let mut s = (lo * f_hi - hi * f_lo) / (f_hi - f_lo);
        if !(s > lo && s < hi) {
            s = 0.5 * (lo + hi);
        }
        if s <= lo || s >= hi {
            break;
        }
        let v = f(s);
        if left(v) {
            hi = s;
            f_hi = v;
            if side == 1 {
                f_lo *= 0.5;
            }
            side = 1;
        } else {
            lo = s;
            f_lo = v;
            if side == -1 {
                f_hi *= 0.5;
            }
            side = -1;
        }
        if hi - lo <= 4.0 * f64::EPSILON * hi {
            break;
        }
    }
    hi
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn crossing_is_found_to_rounding_from_either_side() {
        let f = |s: f64| (s - 1.234e-5) * (1.0 + 3e4 * s);
        let s = crossing(f, false, 0.0, 3e-5);
        assert!(f(s) > 0.0 && (s - 1.234e-5).abs() < 1e-19, "{s}");
        let s = crossing(|s| -f(s), true, 0.0, 3e-5);
        assert!(-f(s) <= 0.0 && (s - 1.234e-5).abs() < 1e-19, "{s}");
    }

    #[test]
    fn shifted_road_is_the_same_polynomial() {
        let h = [1e-3, 2e-2, -3e-3, 4e-2, 5e-4, -1e-2, 2e-3, 3e-2];
        let len = 2e-3;
        let u = road_of(&h, len);
        let back = hermite_of(&u, len);
        for (a, b) in h.iter().zip(&back) {
            assert!((a - b).abs() < 1e-13 * a.abs(), "{a} {b}");
        }
        let s = shift(&u, 7e-4);
        for t in [0.0, 3e-4, 1.3e-3] {
            let (a, b) = (value_rate(&u[0], 7e-4 + t), value_rate(&s[0], t));
            assert!((a.0 - b.0).abs() < 1e-17 && (a.1 - b.1).abs() < 1e-14);
        }
    }

    /// The summed series is the exact discretisation (the matrix exponential of
    /// `discretize`), in every mode, over a bisection cell and a part of one.
    #[test]
    fn series_step_is_the_exact_discretisation() {
        use crate::model::discretize::discretize;
        use crate::model::layout::{pad, unpad};
        use crate::model::plant::Plant;
        use crate::model::Params;
        let plant = Plant::new(&Params::default());
        let n = plant.states();
        let x0: Vec<f64> = (0..n)
            .map(|i| 1e-3 * ((i * 7919 % 13) as f64 - 6.0))
            .collect();
        let x = pad(&plant, &x0);
        let h = [1e-3, 2e-2, -3e-3, 4e-2, 5e-4, -1e-2, 2e-3, 3e-2];
        for mode in ContactMode::ALL {
            for len in [2e-3 / 64.0, 1.3e-5] {
                let s = plant.system(mode);
                let d = discretize(&s.a, &s.b, &s.bd, &s.bc, len);
                let hv = nalgebra::DVector::from_row_slice(&h);
                let exact = &d.phi * nalgebra::DVector::from_vec(x0.clone()) + &d.g * hv + &d.gc;
                let series = unpad(
                    &plant,
                    &plant
                        .events
                        .system(mode)
                        .advance(&x, &road_of(&h, len), 0.0, len),
                );
                for i in 0..n {
                    let scale = exact.iter().fold(0.0f64, |m, v| m.max(v.abs()));
                    assert!(
                        (series[i] - exact[i]).abs() < 1e-12 * scale,
                        "{mode:?} {len}: state {i}: {} vs {}",
                        series[i],
                        exact[i]
                    );
                }
            }
        }
    }
}
