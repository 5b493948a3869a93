//! The screen that finds contact changes hidden inside a piece (`docs/model.md#contact-events`).
//!
//! A tyre may leave the road and meet it again within one piece, which then ends in the mode
//! it started in. The screen looks at each tyre's linear contact force with its rate at both
//! ends of every piece: their cubic Hermite interpolant follows the force to a remainder of
//! `h^4 / 384` times its fourth derivative, bounded from the fastest mechanical mode and the
//! rates. A piece whose interpolant comes within that margin of zero is bisected like one that
//! ends in another mode, and the change located inside its last cell.

use crate::kernel::affine::Affine4;

use crate::kernel::LANES;

use super::dynamics::{ContactMode, LinearSystem, Mechanics, RoadSample, MECH};

/// How many times the estimated remainder of the cubic a force must stay clear of zero by.
const SAFETY: f64 = 8.0;

/// An affine map of the mechanical state, the road and its acceleration under both wheels, and
/// the vehicle acceleration.
#[derive(Clone, Copy, Debug, Default)]
struct Affine {
    x: [f64; MECH],
    /// Over the road's front height and rate, rear height and rate.
    road: [f64; 4],
    /// Over the road's front and rear vertical acceleration.
    road_accel: [f64; 2],
    constant: f64,
    accel: f64,
}

/// Inputs of a [`Lanes`] map: the mechanical state, the road's front height and rate, rear
/// height and rate, one, and the vehicle acceleration.
const INPUTS: usize = MECH + 6;

/// Columns of an affine map to four lanes: both tyres' contact forces, then their rates
/// without the road-acceleration part.
type Lanes = Affine4<INPUTS>;

/// Where the step matrices leave each tyre's force rate (without its road-acceleration part)
/// in the padded state: the leading block's lanes after the mechanics, which no state reads.
pub const RATES: usize = MECH;

/// Each tyre's contact force and its rate in every mode, and the fastest mechanical rate of
/// every mode.
#[derive(Clone, Debug)]
pub struct ContactScreen {
    mech: Mechanics,
    /// Per mode: forces and rates by columns.
    maps: [Lanes; ContactMode::COUNT],
    /// Per mode and tyre: the rate.
    rates: [[Affine; 2]; ContactMode::COUNT],
    /// Per tyre: the rate's coefficient of the road's vertical acceleration under it.
    road_accel: [f64; 2],
    fastest: [f64; ContactMode::COUNT],
}

impl ContactScreen {
    /// The screen of the mechanics `mech` with the vehicle acceleration's mechanical column
    /// `accel_column`.
    pub fn new(mech: &Mechanics, accel_column: &[f64]) -> Self {
        let forces = force_maps(mech);
        let rates = ContactMode::ALL.map(|m| {
            let sys = mech.system(m);
            [0, 1].map(|w| rate_map(&forces[w], &sys, accel_column))
        });
        let maps = rates.map(|r| {
            let mut lanes = [[0.0; 4]; INPUTS];
            for (lane, map) in [&forces[0], &forces[1], &r[0], &r[1]]
                .into_iter()
                .enumerate()
            {
                for (col, v) in lanes.iter_mut().zip(map.columns()) {
                    col[lane] = v;
                }
            }
            Affine4::new(lanes)
        });
        let fastest = ContactMode::ALL.map(|m| {
            let a = mech.system(m).a;
            a.complex_eigenvalues()
                .iter()
                .fold(0.0f64, |r, e| r.max(e.norm()))
        });
        ContactScreen {
            mech: mech.clone(),
            maps,
            road_accel: [rates[3][0].road_accel[0], rates[3][1].road_accel[1]],
            rates,
            fastest,
        }
    }

    /// The forces and rates (without the road acceleration's part) of `mode` at `x` under
    /// `road`.
    #[inline(always)]
    fn lanes(&self, mode: ContactMode, x: &[f64], road: &RoadSample, accel: f64) -> [f64; 4] {
        let mut inputs = [0.0; INPUTS];
        inputs[..MECH].copy_from_slice(&x[..MECH]);
        inputs[MECH..].copy_from_slice(&[
            road.front,
            road.front_rate,
            road.rear,
            road.rear_rate,
            1.0,
            accel,
        ]);
        self.maps[mode.index()].of(&inputs)
    }

    /// Both tyres' force rates in `mode` at `x` under `road` (without the road acceleration's
    /// part), as the step matrices leave them at [`RATES`].
    #[inline(always)]
    pub fn rates(&self, mode: ContactMode, x: &[f64], road: &RoadSample, accel: f64) -> [f64; 2] {
        let v = self.lanes(mode, x, road, accel);
        [v[2], v[3]]
    }

    /// The rate of tyre `w`'s force in `mode` (for the step matrices' rows at [`RATES`]):
    /// coefficients of the mechanical state, of the road's front height and rate and rear
    /// height and rate, and the constant.
    pub fn rate_row(&self, mode: ContactMode, w: usize) -> ([f64; MECH], [f64; 4], f64) {
        let r = &self.rates[mode.index()][w];
        (r.x, r.road, r.constant)
    }

    /// Whether a tyre's contact force may cross zero and come back within the piece of length
    /// `len` from the padded state `x0` under `road_a` to `x1` under `road_b` (`hermite` the
    /// road's Hermite vector), in `mode` at both ends; both states carry their force rates at
    /// [`RATES`].
    #[inline(always)]
    #[allow(clippy::too_many_arguments)]
    pub fn may_hide_change(
        &self,
        mode: ContactMode,
        x0: &[f64; LANES],
        x1: &[f64; LANES],
        road_a: &RoadSample,
        road_b: &RoadSample,
        hermite: &[f64; 8],
        len: f64,
    ) -> bool {
        // Rates times the piece's length, so that nothing below divides.
        let (acc0, acc1) = road_accelerations_times(hermite, len);
        let f0 = self.mech.contact_forces(&x0[0..3], &x0[3..MECH], road_a);
        let f1 = self.mech.contact_forces(&x1[0..3], &x1[3..MECH], road_b);
        let rh = self.fastest[mode.index()] * len;
        let scale = SAFETY / 384.0 * rh * rh;
        let g = [(f0.0, f1.0), (f0.1, f1.1)];
        let touches = [mode.front(), mode.rear()];
        let mut near = false;
        for w in 0..2 {
            let c = self.road_accel[w];
            let (mut g0, mut g1) = g[w];
            let mut d0 = len * x0[RATES + w] + c * acc0[w];
            let mut d1 = len * x1[RATES + w] + c * acc1[w];
            if !touches[w] {
                (g0, g1, d0, d1) = (-g0, -g1, -d0, -d1);
            }
            let (a0, a1) = (d0.abs(), d1.abs());
            let steepest = if a0 > a1 { a0 } else { a1 };
            let margin = scale * (rh * steepest + (d1 - d0).abs());
            // The interpolant is the chord plus at most 4/27 of each end's rate off the
            // chord's.
            let chord = g1 - g0;
            let bow = 4.0 / 27.0 * ((d0 - chord).abs() + (d1 - chord).abs());
            let low = if g0 < g1 { g0 } else { g1 };
            if low - bow <= margin {
                near |= dips_within(g0, d0, g1, d1, margin);
            }
        }
        near
    }
}

impl Affine {
    /// The map's columns in [`Lanes`] order (the road acceleration's apart).
    fn columns(&self) -> impl Iterator<Item = f64> + '_ {
        self.x
            .iter()
            .chain(&self.road)
            .copied()
            .chain([self.constant, self.accel])
    }
}

/// The road's vertical accelerations (front, rear) at the start and the end of a piece of
/// length `len`, times `len`, from its cubic Hermite vector.
#[inline(always)]
fn road_accelerations_times(h: &[f64; 8], len: f64) -> ([f64; 2], [f64; 2]) {
    let inv = 1.0 / len;
    let at = |y0: f64, d0: f64, y1: f64, d1: f64| {
        let rise = 6.0 * (y1 - y0) * inv;
        (rise - (4.0 * d0 + 2.0 * d1), (2.0 * d0 + 4.0 * d1) - rise)
    };
    let (f0, f1) = at(h[0], h[1], h[2], h[3]);
    let (r0, r1) = at(h[4], h[5], h[6], h[7]);
    ([f0, r0], [f1, r1])
}

/// Whether the cubic Hermite interpolant over `[0, 1]` of values `g0, g1` and rates `d0, d1`
/// (rates of a piece times its length) comes within `margin` of zero after the start; `g1 >
/// 0`, `g0` at most a rounding below zero. Out of line: few pieces get this far.
#[inline(never)]
fn dips_within(g0: f64, d0: f64, g1: f64, d1: f64, margin: f64) -> bool {
    // H(s) = a + b s + c s^2 + e s^3.
    let (a, b) = (g0, d0);
    let c = 3.0 * (g1 - g0) - (2.0 * d0 + d1);
    let e = 2.0 * (g0 - g1) + (d0 + d1);
    let value = |s: f64| a + s * (b + s * (c + s * e));
    let mut low = g1;
    // Roots of H'(s) = b + 2 c s + 3 e s^2.
    let (qa, qb, qc) = (3.0 * e, 2.0 * c, b);
    let disc = qb * qb - 4.0 * qa * qc;
    if qa.abs() <= 1e-12 * (qb.abs() + qc.abs()) {
        if qb != 0.0 {
            let s = -qc / qb;
            if s > 0.0 && s < 1.0 {
                low = low.min(value(s));
            }
        }
    } else if disc >= 0.0 {
        let q = -0.5 * (qb + qb.signum() * disc.sqrt());
        for s in [q / qa, if q != 0.0 { qc / q } else { 0.0 }] {
            if s > 0.0 && s < 1.0 {
                low = low.min(value(s));
            }
        }
    }
    low <= margin
}

/// The linear contact forces `(front, rear)` as affine maps (`Mechanics::contact_forces`).
fn force_maps(mech: &Mechanics) -> [Affine; 2] {
    let at = |x: &[f64; MECH], road: &RoadSample| {
        let (f, r) = mech.contact_forces(&x[0..3], &x[3..MECH], road);
        [f, r]
    };
    let zero_road = RoadSample {
        front: 0.0,
        front_rate: 0.0,
        rear: 0.0,
        rear_rate: 0.0,
    };
    let base = at(&[0.0; MECH], &zero_road);
    let mut maps = [Affine::default(); 2];
    for (w, m) in maps.iter_mut().enumerate() {
        m.constant = base[w];
    }
    for j in 0..MECH {
        let mut x = [0.0; MECH];
        x[j] = 1.0;
        let v = at(&x, &zero_road);
        for (w, m) in maps.iter_mut().enumerate() {
            m.x[j] = v[w] - base[w];
        }
    }
    for k in 0..4 {
        let mut u = [0.0; 4];
        u[k] = 1.0;
        let road = RoadSample {
            front: u[0],
            front_rate: u[1],
            rear: u[2],
            rear_rate: u[3],
        };
        let v = at(&[0.0; MECH], &road);
        for (w, m) in maps.iter_mut().enumerate() {
            m.road[k] = v[w] - base[w];
        }
    }
    maps
}

/// The rate of the affine force `f` along the motion of `sys` (`x' = A x + B u + Bd u' + bc +
/// ba a`): its state part through `x'`, its road part one derivative up.
fn rate_map(f: &Affine, sys: &LinearSystem, accel_column: &[f64]) -> Affine {
    let mut r = Affine::default();
    for (i, &c) in f.x.iter().enumerate() {
        for j in 0..MECH {
            r.x[j] += c * sys.a[(i, j)];
        }
        for k in 0..2 {
            r.road[2 * k] += c * sys.b[(i, k)];
            r.road[2 * k + 1] += c * sys.bd[(i, k)];
        }
        r.constant += c * sys.bc[i];
        r.accel += c * accel_column[i];
    }
    for k in 0..2 {
        // d/dt of the road terms: height -> rate, rate -> acceleration.
        r.road[2 * k + 1] += f.road[2 * k];
        r.road_accel[k] += f.road[2 * k + 1];
    }
    r
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::plant::Plant;
    use crate::model::Params;

    /// The rate maps are the derivatives of the force maps along the exact motion.
    #[test]
    fn rates_are_derivatives_of_the_forces() {
        let plant = Plant::new(&Params::default());
        let screen = &plant.screen;
        let x: Vec<f64> = (0..MECH).map(|i| 1e-3 * (i as f64 - 2.5)).collect();
        let hermite = [1e-3, 2e-2, 1.5e-3, -4e-2, 5e-4, -1e-2, 2e-4, 3e-2];
        let len = 2e-3;
        let road = super::super::contact_events::road_of(&hermite, len);
        let sample = |s: f64| super::super::contact_events::sample(&road, s);
        let (acc0, _) = road_accelerations_times(&hermite, len);
        let acc0 = acc0.map(|a| a / len);
        for mode in ContactMode::ALL {
            let sys = plant.events.system(mode);
            let mut xp = [0.0; crate::model::layout::PADDED];
            xp[..MECH].copy_from_slice(&x);
            let eps = 1e-7;
            let ahead = sys.advance(&xp, &road, 0.3, eps);
            let behind = sys.advance(&xp, &road, 0.3, -eps);
            let (va, vb) = (
                screen.lanes(mode, &ahead, &sample(eps), 0.3),
                screen.lanes(mode, &behind, &sample(-eps), 0.3),
            );
            let v = screen.lanes(mode, &x, &sample(0.0), 0.3);
            assert_eq!(screen.rates(mode, &x, &sample(0.0), 0.3), [v[2], v[3]]);
            for w in 0..2 {
                let numeric = (va[w] - vb[w]) / (2.0 * eps);
                let exact = v[2 + w] + screen.road_accel[w] * acc0[w];
                assert!(
                    (numeric - exact).abs() < 1e-6 * exact.abs().max(1.0),
                    "{mode:?} tyre {w}: {numeric} vs {exact}"
                );
            }
        }
    }

    /// The step matrices leave at [`RATES`] the rates of the state they step to.
    #[test]
    fn steps_leave_the_rates_of_their_end() {
        use crate::model::layout::{pad, PADDED};
        use crate::model::step_cache::step;
        let plant = Plant::new(&Params::default());
        let x0: Vec<f64> = (0..plant.states())
            .map(|i| 1e-3 * ((i * 7919 % 13) as f64 - 6.0))
            .collect();
        let hermite = [1e-3, 2e-2, 1.5e-3, -4e-2, 5e-4, -1e-2, 2e-4, 3e-2];
        let end = RoadSample {
            front: hermite[2],
            front_rate: hermite[3],
            rear: hermite[6],
            rear_rate: hermite[7],
        };
        for mode in ContactMode::ALL {
            for len in [2e-3, 2e-3 / 64.0, 1.3e-4] {
                let mut out = [0.0; PADDED];
                step(&plant, mode, len)
                    .main
                    .apply(&pad(&plant, &x0), &hermite, &mut out);
                let direct = plant.screen.rates(mode, &out, &end, 0.0);
                for w in 0..2 {
                    let (got, want) = (out[RATES + w], direct[w]);
                    assert!(
                        (got - want).abs() < 1e-9 * want.abs().max(1.0),
                        "{mode:?} {len}: tyre {w}: {got} vs {want}"
                    );
                }
            }
        }
    }

    #[test]
    fn road_accelerations_are_the_cubics() {
        let hermite = [1e-3, 2e-2, 1.5e-3, -4e-2, 5e-4, -1e-2, 2e-4, 3e-2];
        let len = 2e-3;
        let road = super::super::contact_events::road_of(&hermite, len);
        let (a0, a1) = road_accelerations_times(&hermite, len);
        let (a0, a1) = (a0.map(|a| a / len), a1.map(|a| a / len));
        for w in 0..2 {
            let c = road[w];
            assert!((a0[w] - 2.0 * c[2]).abs() < 1e-9 * a0[w].abs());
            assert!((a1[w] - (2.0 * c[2] + 6.0 * c[3] * len)).abs() < 1e-9 * a1[w].abs());
        }
    }

    #[test]
    fn a_dip_through_zero_is_seen_and_a_clear_piece_is_not() {
        // g(s) = 1 - 2 sin(pi s) on [0, 1], seen at its ends only: 1, rates -+2 pi.
        let pi = std::f64::consts::PI;
        assert!(dips_within(1.0, -2.0 * pi, 1.0, 2.0 * pi, 0.0));
        // Far from zero with the same rates: clear.
        assert!(!dips_within(100.0, -2.0 * pi, 100.0, 2.0 * pi, 1.0));
        // Just after a change (zero at the start, moving away): clear.
        assert!(!dips_within(-1e-13, 0.1, 0.1, 0.1, 1e-6));
        // A shallow dip whose cubic stays above zero, but within the margin: seen.
        assert!(dips_within(1e-3, -2e-3, 1e-3, 2e-3, 1e-3));
        assert!(!dips_within(1e-3, -2e-3, 1e-3, 2e-3, 1e-4));
    }
}
