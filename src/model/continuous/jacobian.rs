//! The exact Jacobian of the derivatives in one contact mode, with respect to the states and
//! the two inputs. The plant is linear in its states; the road under the wheels depends on
//! the distance through the profile's slope and curvature; the ISO integrands are `a_w^2` and
//! `a_w^4` of a linear `a_w`.

use super::derivatives::Rhs;
use super::states::{StateVector, ACCEL_FILTER, DISTANCE, INT2, INT4, PLANT_STATES, STATES};
use crate::model::dynamics::{ContactMode, CHANNEL_COUNT};
use crate::model::vehicle_accel::WD_ORDER;

/// A variable the derivatives are differentiated with respect to.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Known {
    /// Continuous state `i`.
    State(usize),
    /// The external road height under the front wheel.
    RoadHeight,
    /// The forward speed.
    Speed,
}

/// How the road inputs `u = [front, rear]` and their rates `u'` move with the distance and the
/// speed at one instant.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct RoadPartials {
    /// `du/ds`: the slopes under both wheels.
    pub du_ds: [f64; 2],
    /// `du'/ds`: the speed times the curvatures.
    pub drate_ds: [f64; 2],
    /// `du'/dv`: the slopes again (the rates are speed times slope).
    pub drate_dv: [f64; 2],
}

impl Rhs {
    /// Column `known` of the Jacobian of [`Rhs::eval`] in `mode` at state `x`.
    pub fn jacobian_column(
        &self,
        mode: ContactMode,
        x: &StateVector,
        road: &RoadPartials,
        known: Known,
        out: &mut StateVector,
    ) {
        out.fill(0.0);
        let sys = &self.modes[mode.index()];
        match known {
            Known::State(j) if j < PLANT_STATES => {
                for (i, o) in out[..PLANT_STATES].iter_mut().enumerate() {
                    *o = sys.a[i * PLANT_STATES + j];
                }
                self.integrand_column(x, j, out);
            }
            Known::State(j) if j >= ACCEL_FILTER => {
                let k = j - ACCEL_FILTER;
                for (i, o) in out[ACCEL_FILTER..].iter_mut().enumerate() {
                    *o = self.accel_a[i * WD_ORDER + k];
                }
                self.integrand_column(x, j, out);
            }
            Known::State(DISTANCE) => {
                for (i, o) in out[..PLANT_STATES].iter_mut().enumerate() {
                    let (b, bd) = (sys.b[i], sys.bd[i]);
                    *o = b[0] * road.du_ds[0]
                        + b[1] * road.du_ds[1]
                        + bd[0] * road.drate_ds[0]
                        + bd[1] * road.drate_ds[1];
                }
            }
            // The integrals appear in no derivative.
            Known::State(_) => {}
            Known::RoadHeight => {
                for (i, o) in out[..PLANT_STATES].iter_mut().enumerate() {
                    *o = sys.b[i][0];
                }
            }
            Known::Speed => {
                for (i, o) in out[..PLANT_STATES].iter_mut().enumerate() {
                    let bd = sys.bd[i];
                    *o = bd[0] * road.drate_dv[0] + bd[1] * road.drate_dv[1];
                }
                out[DISTANCE] = 1.0;
            }
        }
    }

    /// The integrands' column of state `j`: `2 a_w w` and `4 a_w^3 w`, `w` its weight in `a_w`.
    fn integrand_column(&self, x: &StateVector, j: usize, out: &mut StateVector) {
        let aw = self.weighted(x);
        for c in 0..CHANNEL_COUNT {
            let w = self.weight(c, j);
            out[INT2 + c] = 2.0 * aw[c] * w;
            out[INT4 + c] = 4.0 * aw[c] * aw[c] * aw[c] * w;
        }
    }

    /// The directional derivative `sum_k J[:, knowns[k]] * seed[k]` of every derivative.
    pub fn directional(
        &self,
        mode: ContactMode,
        x: &StateVector,
        road: &RoadPartials,
        knowns: &[(Known, f64)],
        out: &mut StateVector,
    ) {
        out.fill(0.0);
        let mut column = [0.0; STATES];
        for &(known, seed) in knowns {
            self.jacobian_column(mode, x, road, known, &mut column);
            for (o, c) in out.iter_mut().zip(&column) {
                *o += c * seed;
            }
        }
    }
}
