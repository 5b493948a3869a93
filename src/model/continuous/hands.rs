//! The hand-arm chain of a Model Exchange ride (`docs/model.md#model-exchange`): the ISO 5349-1
//! `Wh` filters are no continuous states (their 1250 Hz band limit would make any explicit
//! master diverge), but discrete states stepped at the ride's discrete instants, the ticks of
//! the sample clock and the contact changes. Each piece between two instants is the chain's
//! exact discretisation (the mechanics with the two `Wh` filters after them, as in
//! Co-Simulation) from the master's mechanical state at the piece's start, under the cubic
//! Hermite road through the road and its rates at both ends.

use nalgebra::{DMatrix, DVector};

use crate::model::discretize::{discretize, Discrete};
use crate::model::dynamics::{ContactMode, RoadSample, MECH};
use crate::model::iso2631::total_value;
use crate::model::outputs::HandsIso;
use crate::model::plant::Plant;
use crate::model::weighting::{state_space, Weighting};

/// States of each `Wh` filter.
const ORDER: usize = 6;
/// The chain's filter states: `Wh` of the heave, then of the pitch acceleration.
const FILTERS: usize = 2 * ORDER;
/// Handlebar channels: z, then x.
const CHANNELS: usize = 2;

/// One piece's transitions: the chain (mechanics and filters) with its response to a unit
/// vehicle acceleration, and `Wh` of the vehicle acceleration itself.
#[derive(Clone, Debug)]
struct PieceStep {
    chain: Discrete,
    /// The chain's response to a unit vehicle acceleration held over the piece.
    chain_accel: DVector<f64>,
    /// `Wh` of the vehicle acceleration: transition and response to a unit acceleration.
    accel_phi: DMatrix<f64>,
    accel_gamma: DVector<f64>,
}

impl PieceStep {
    fn new(plant: &Plant, mode: ContactMode, len: f64) -> Self {
        let s = plant.hands.system(mode);
        let chain = discretize(&s.a, &s.b, &s.bd, &s.bc, len);
        let chain_accel = discretize(&s.a, &s.b, &s.bd, plant.hands.accel_column(), len).gc;
        let wh = state_space(Weighting::Wh);
        let none = DMatrix::zeros(ORDER, 1);
        let accel = discretize(&wh.a, &none, &none, &wh.b, len);
        PieceStep {
            chain,
            chain_accel,
            accel_phi: accel.phi,
            accel_gamma: accel.gc,
        }
    }
}

/// Where the current piece started.
#[derive(Clone, Debug)]
struct PieceStart {
    elapsed: f64,
    mech: [f64; MECH],
    road: RoadSample,
    mode: ContactMode,
}

/// The hand-arm chain and its running r.m.s. of one Model Exchange ride.
#[derive(Clone, Debug)]
pub struct SampledHands {
    /// Steps of one clock period, per mode (every other length is made when it occurs).
    period: f64,
    period_steps: Vec<PieceStep>,
    filters: [f64; FILTERS],
    accel_filter: [f64; ORDER],
    /// Output rows of the channels over the filter states, and of `Wh` of `a`.
    weights: [[f64; FILTERS]; CHANNELS],
    wh_c: [f64; ORDER],
    from: PieceStart,
    /// Trapezoid integrals of `a_hw^2` over the instants so far, and the last sample.
    int2: [f64; CHANNELS],
    last: [f64; CHANNELS],
}

impl SampledHands {
    /// The chain at rest at the start of a ride; pieces of `period` seconds reuse their
    /// matrices. The first piece starts where [`SampledHands::start`] says.
    pub fn new(plant: &Plant, period: f64) -> Self {
        let p = &plant.params;
        let c = state_space(Weighting::Wh).c;
        let mut weights = [[0.0; FILTERS]; CHANNELS];
        for i in 0..ORDER {
            weights[0][i] = c[i];
            weights[0][ORDER + i] = (p.hands.x - p.x_cg) * c[i];
            weights[1][ORDER + i] = -(p.hands.z - p.z_cg) * c[i];
        }
        SampledHands {
            period,
            period_steps: ContactMode::ALL
                .iter()
                .map(|&m| PieceStep::new(plant, m, period))
                .collect(),
            filters: [0.0; FILTERS],
            accel_filter: [0.0; ORDER],
            weights,
            wh_c: std::array::from_fn(|i| c[i]),
            from: PieceStart {
                elapsed: 0.0,
                mech: [0.0; MECH],
                road: RoadSample::default(),
                mode: ContactMode::BOTH,
            },
            int2: [0.0; CHANNELS],
            last: [0.0; CHANNELS],
        }
    }

    /// The first piece starts at the ride's start from `mech` under `road` in `mode`.
    pub fn start(&mut self, mech: &[f64], road: RoadSample, mode: ContactMode) {
        self.from = PieceStart {
            elapsed: 0.0,
            mech: std::array::from_fn(|i| mech[i]),
            road,
            mode,
        };
    }

    /// Ends the piece at `elapsed` seconds into the ride, under `road`, with the vehicle
    /// accelerating at `accel` over it, and starts the next from `mech` in `mode`.
    pub fn instant(
        &mut self,
        plant: &Plant,
        elapsed: f64,
        road: RoadSample,
        accel: f64,
        mech: &[f64],
        mode: ContactMode,
    ) {
        let len = elapsed - self.from.elapsed;
        if len > 0.0 {
            self.step(plant, len, &road, accel);
            let now = self.channels();
            for ((int2, last), now) in self.int2.iter_mut().zip(self.last).zip(now) {
                *int2 += 0.5 * (last * last + now * now) * len;
            }
            self.last = now;
        }
        self.from = PieceStart {
            elapsed,
            mech: std::array::from_fn(|i| mech[i]),
            road,
            mode,
        };
    }

    fn step(&mut self, plant: &Plant, len: f64, road: &RoadSample, accel: f64) {
        let made;
        let s = if (len - self.period).abs() <= 1e-9 * self.period {
            &self.period_steps[self.from.mode.index()]
        } else {
            made = PieceStep::new(plant, self.from.mode, len);
            &made
        };
        let (r0, r1) = (&self.from.road, road);
        let hermite = [
            r0.front,
            r0.front_rate,
            r1.front,
            r1.front_rate,
            r0.rear,
            r0.rear_rate,
            r1.rear,
            r1.rear_rate,
        ];
        let mut next = [0.0; FILTERS];
        for (k, n) in next.iter_mut().enumerate() {
            let row = MECH + k;
            let mut v = s.chain.gc[row] + accel * s.chain_accel[row];
            for j in 0..MECH {
                v += s.chain.phi[(row, j)] * self.from.mech[j];
            }
            for j in 0..FILTERS {
                v += s.chain.phi[(row, MECH + j)] * self.filters[j];
            }
            for (j, u) in hermite.iter().enumerate() {
                v += s.chain.g[(row, j)] * u;
            }
            *n = v;
        }
        self.filters = next;
        let mut y = [0.0; ORDER];
        for (i, y) in y.iter_mut().enumerate() {
            *y = s.accel_gamma[i] * accel
                + (0..ORDER)
                    .map(|j| s.accel_phi[(i, j)] * self.accel_filter[j])
                    .sum::<f64>();
        }
        self.accel_filter = y;
    }

    /// The weighted handlebar accelerations `[z, x]` at the last instant.
    fn channels(&self) -> [f64; CHANNELS] {
        let mut aw = self
            .weights
            .map(|w| w.iter().zip(&self.filters).map(|(w, x)| w * x).sum());
        aw[1] += self
            .wh_c
            .iter()
            .zip(&self.accel_filter)
            .map(|(c, y)| c * y)
            .sum::<f64>();
        aw
    }

    /// The ISO 5349-1 results `elapsed` seconds into the ride: the last instant's weighted
    /// accelerations, held to now in the r.m.s.
    pub fn results(&self, elapsed: f64) -> HandsIso {
        let aw = self.channels();
        let held = (elapsed - self.from.elapsed).max(0.0);
        let rms: [f64; CHANNELS] = std::array::from_fn(|c| {
            let int2 = self.int2[c] + aw[c] * aw[c] * held;
            if elapsed > 0.0 {
                (int2 / elapsed).sqrt()
            } else {
                0.0
            }
        });
        HandsIso {
            ahw_x: aw[1],
            ahw_z: aw[0],
            ahw_x_rms: rms[1],
            ahw_z_rms: rms[0],
            a_hv: total_value(rms[1], rms[0]),
        }
    }
}
