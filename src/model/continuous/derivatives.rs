//! The time derivative of the continuous state in one contact mode:
//! `x' = A x + B u + Bd u' + bc` for the plant (`docs/model.md#mechanics`), `a_w^2` and `a_w^4`
//! for the ISO integrals of each channel, and the speed for the distance.

use super::states::{StateVector, ACCEL_FILTER, DISTANCE, INT2, INT4, PLANT_STATES};
use crate::model::dynamics::{Axis, ContactMode, RoadSample, CHANNELS, CHANNEL_COUNT};
use crate::model::plant::Plant;
use crate::model::vehicle_accel::WD_ORDER;

/// The plant's system of one contact mode, row-major over the plant's states.
#[derive(Clone, Debug)]
pub(super) struct ModeSystem {
    /// `A[i][j]` at `i * PLANT_STATES + j`.
    pub a: Vec<f64>,
    /// Road height columns (front, rear) per row.
    pub b: Vec<[f64; 2]>,
    /// Road height-rate columns (front, rear) per row.
    pub bd: Vec<[f64; 2]>,
    /// Constant forcing per row.
    pub bc: Vec<f64>,
    /// The vehicle-acceleration column per row (`x' = ... + ba a`).
    pub ba: Vec<f64>,
}

/// How the vehicle moves along the road.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Drive {
    /// Forward speed [m/s].
    pub speed: f64,
    /// Longitudinal acceleration [m/s2], held between ticks of the sample clock: it enters
    /// the plant through its column `ba` and feeds the Wd filter of its own part of `a_x`.
    pub acceleration: f64,
}

/// Right-hand side of the continuous system, built once per parameter set.
#[derive(Clone, Debug)]
pub struct Rhs {
    pub(super) modes: Vec<ModeSystem>,
    /// Per channel, the weighted acceleration as a row over the plant's states.
    pub(super) weighted: [[f64; PLANT_STATES]; CHANNEL_COUNT],
    /// Wd of the vehicle acceleration, `y' = A y + b a`, row-major.
    pub(super) accel_a: [f64; WD_ORDER * WD_ORDER],
    pub(super) accel_b: [f64; WD_ORDER],
    /// Its output row, and per channel its weight (1 for the longitudinal ones).
    pub(super) accel_c: [f64; WD_ORDER],
    pub(super) accel_weight: [f64; CHANNEL_COUNT],
}

impl Rhs {
    /// The derivatives of `plant`, in every contact mode.
    pub fn new(plant: &Plant) -> Self {
        assert_eq!(plant.states(), PLANT_STATES, "plant state layout");
        let modes = ContactMode::ALL
            .iter()
            .map(|&m| {
                let sys = plant.system(m);
                let n = PLANT_STATES;
                ModeSystem {
                    a: (0..n * n).map(|k| sys.a[(k / n, k % n)]).collect(),
                    b: (0..n).map(|i| [sys.b[(i, 0)], sys.b[(i, 1)]]).collect(),
                    bd: (0..n).map(|i| [sys.bd[(i, 0)], sys.bd[(i, 1)]]).collect(),
                    bc: (0..n).map(|i| sys.bc[i]).collect(),
                    ba: (0..n).map(|i| plant.accel_column[i]).collect(),
                }
            })
            .collect();
        let mut weighted = [[0.0; PLANT_STATES]; CHANNEL_COUNT];
        for (row, w) in weighted.iter_mut().zip(&plant.channel_weights) {
            for (f, block) in plant.filters.iter().enumerate() {
                for (k, c) in block.c.iter().enumerate() {
                    row[block.start + k] += w[f] * c;
                }
            }
        }
        let f = &plant.accel_filter;
        Rhs {
            modes,
            weighted,
            accel_a: std::array::from_fn(|k| f.a[(k / WD_ORDER, k % WD_ORDER)]),
            accel_b: std::array::from_fn(|i| f.b[i]),
            accel_c: std::array::from_fn(|i| f.c[i]),
            accel_weight: CHANNELS.map(|(_, axis)| if axis == Axis::X { 1.0 } else { 0.0 }),
        }
    }

    /// The weighted acceleration of every ISO channel in state `x`.
    pub fn weighted(&self, x: &StateVector) -> [f64; CHANNEL_COUNT] {
        let wa: f64 = self
            .accel_c
            .iter()
            .zip(&x[ACCEL_FILTER..])
            .map(|(c, y)| c * y)
            .sum();
        let mut aw = self
            .weighted
            .map(|row| row.iter().zip(&x[..PLANT_STATES]).map(|(r, v)| r * v).sum());
        for (aw, w) in aw.iter_mut().zip(self.accel_weight) {
            *aw += w * wa;
        }
        aw
    }

    /// The weight of state `j` in the weighted acceleration of channel `c`.
    pub(super) fn weight(&self, c: usize, j: usize) -> f64 {
        if j < PLANT_STATES {
            self.weighted[c][j]
        } else if j >= ACCEL_FILTER {
            self.accel_weight[c] * self.accel_c[j - ACCEL_FILTER]
        } else {
            0.0
        }
    }

    /// `dx/dt` in `mode` with the road `road` under the wheels.
    pub fn eval(
        &self,
        mode: ContactMode,
        x: &StateVector,
        road: &RoadSample,
        drive: Drive,
        out: &mut StateVector,
    ) {
        let sys = &self.modes[mode.index()];
        let a = drive.acceleration;
        let u = [road.front, road.rear];
        let du = [road.front_rate, road.rear_rate];
        for (i, o) in out[..PLANT_STATES].iter_mut().enumerate() {
            let row = &sys.a[i * PLANT_STATES..(i + 1) * PLANT_STATES];
            let ax: f64 = row.iter().zip(&x[..PLANT_STATES]).map(|(a, v)| a * v).sum();
            let (b, bd) = (sys.b[i], sys.bd[i]);
            let forcing = b[0] * u[0] + b[1] * u[1] + bd[0] * du[0] + bd[1] * du[1];
            *o = ax + forcing + sys.bc[i] + sys.ba[i] * a;
        }
        for (c, aw) in self.weighted(x).into_iter().enumerate() {
            let aw2 = aw * aw;
            out[INT2 + c] = aw2;
            out[INT4 + c] = aw2 * aw2;
        }
        out[DISTANCE] = drive.speed;
        for (i, o) in out[ACCEL_FILTER..].iter_mut().enumerate() {
            let row = &self.accel_a[i * WD_ORDER..(i + 1) * WD_ORDER];
            let ay: f64 = row.iter().zip(&x[ACCEL_FILTER..]).map(|(a, y)| a * y).sum();
            *o = ay + self.accel_b[i] * a;
        }
    }
}
