//! The hand-arm chain (`docs/model.md#hand-arm`): the ISO 5349-1 `Wh` filters on the body heave
//! and pitch accelerations, which give the weighted handlebar accelerations, and their running
//! metrics on the internal grid.
//!
//! The chain sees the mechanics but the mechanics never see it, so it is kept out of the main
//! coupled state and its discretisation: its own exact discretisation (the mechanics with the
//! two `Wh` filters after them, [`coupled_with`]) gives the filters' rows, which the step cache
//! holds beside the main step's matrices ([`HandStep`], made with them) and which each accepted
//! piece applies to the mechanical state at its start, right after the main step: the filters
//! advance with the ride like the ISO 2631-1 ones, the r.m.s. integrals are updated on the grid,
//! and the outputs are computed when read.

use std::collections::HashMap;

use super::contact_events::{self, DenseSystem};
use super::discretize::{discretize, discretize_ladder, downstream_ladder};
use super::dynamics::{
    coupled_accel_column_with, coupled_with, ContactMode, FilterInput, LinearSystem, Mechanics,
    MECH,
};
use super::iso2631::total_value;
use super::layout::{Padded, StepMatrices, HERMITE};
use super::outputs::HandsIso;
use super::params::Params;
use super::plant::Plant;
use super::snapshot::{Decoder, Encoder};
use super::step_cache::TICKS;
use super::vehicle_accel::{AccelDiscrete, FilterStep, WD_ORDER};
use super::weighting::{state_space, StateSpace, Weighting};
use crate::kernel::{step_matrices, weighted, LANES};

/// The chain's filters, after the mechanics in its state: `Wh` on the heave and on the pitch
/// acceleration. As for the whole body, every handlebar acceleration is a combination of the
/// two (`docs/model.md#point-kinematics`):
/// `Wh[a_z] = Wh[ddz] + (x_h - x_cg) Wh[ddpitch]`, `Wh[a_x] = -(z_h - z_cg) Wh[ddpitch]`.
pub const FILTERS: [(Weighting, FilterInput); BLOCKS] = [
    (Weighting::Wh, FilterInput::Heave),
    (Weighting::Wh, FilterInput::Pitch),
];

/// Filter blocks of the chain.
const BLOCKS: usize = 2;
/// States of each `Wh` filter.
const ORDER: usize = 6;
/// The chain's state: the two filters side by side (three 256-bit vectors).
pub const STATES: usize = BLOCKS * ORDER;
/// The weighted channels: handlebar z, then x.
const CHANNELS: usize = 2;
/// Index of the vertical channel.
const Z: usize = 0;
/// Index of the longitudinal channel.
const X: usize = 1;

type Packed = [f64; STATES];
/// Values of the input chain of the discretisation's augmented matrix (four levels of the two
/// road inputs, their rates and the constant: `discretize`).
const INPUT_CHAIN: usize = 4 * (2 * 2 + 1);
/// The chain's rows of one step, in its packed layout.
pub type HandStep = step_matrices::PackedBlocks<MECH, HERMITE, STATES, CHANNELS>;
type Weights = weighted::PackedOutputs<CHANNELS, STATES>;

/// Step lengths whose vehicle-acceleration part is held at once (rides at varying speed);
/// beyond, the map starts again (a function of the mode and length alone: the same bits).
const CACHE: usize = 4096;

/// The chain's continuous systems, one per contact mode, and where its filters sit.
#[derive(Clone, Debug)]
pub struct ChainPlant {
    systems: [LinearSystem; ContactMode::COUNT],
    rows: [step_matrices::Rows; BLOCKS],
    step: f64,
    /// The chain's column of the vehicle acceleration, and `Wh` of `a` itself (its part of
    /// the handlebar's `a_x`).
    accel_column: nalgebra::DVector<f64>,
    wh: StateSpace,
    /// Every mode's system, dense in a padded layout (mechanics, then each filter, [`LANES`]
    /// values each), for the pieces of a located contact change.
    dense: [DenseSystem<DENSE>; ContactMode::COUNT],
    /// The channels' weights.
    weights: Weights,
}

/// Length of the chain's padded layout for [`DenseSystem`].
const DENSE: usize = LANES * (1 + BLOCKS);

impl ChainPlant {
    /// The chain of the mechanics `mech` with the parameters `params`.
    pub fn new(mech: &Mechanics, params: &Params) -> Self {
        let mut start = MECH;
        let rows = FILTERS.map(|(w, _)| {
            let len = state_space(w).order();
            assert_eq!(len, ORDER, "order of Wh");
            let rows = step_matrices::Rows { start, len };
            start += len;
            rows
        });
        let systems = ContactMode::ALL.map(|m| coupled_with(mech, m, &FILTERS));
        let accel_column = coupled_accel_column_with(mech, &FILTERS);
        let mut index: Vec<usize> = (0..MECH).collect();
        for b in 0..BLOCKS {
            index.extend((0..ORDER).map(|i| LANES * (1 + b) + i));
        }
        let dense = systems
            .each_ref()
            .map(|s| DenseSystem::new(s, &accel_column, &index));
        ChainPlant {
            systems,
            rows,
            step: params.step,
            accel_column,
            wh: state_space(Weighting::Wh),
            dense,
            weights: weights(params),
        }
    }

    /// The response to a unit vehicle acceleration over a step of `key` ticks in `mode`.
    fn accel(&self, mode: ContactMode, key: u64) -> ChainAccel {
        let h = key as f64 / TICKS * self.step;
        let d = AccelDiscrete::new(
            &self.systems[mode.index()].a,
            &self.accel_column,
            &self.wh,
            h,
        );
        let mut blocks = [0.0; STATES];
        let mut at = 0;
        for r in &self.rows {
            blocks[at..at + r.len].copy_from_slice(&d.coupled.as_slice()[r.start..r.start + r.len]);
            at += r.len;
        }
        ChainAccel {
            blocks,
            filter: d.filter,
        }
    }

    /// The chain's rows of the internal step `h` in `mode` and of its halvings, `h, h/2, ...,
    /// h/2^levels`, from the main step cache's ladder of the same lengths: `main[d]` the
    /// exponential of the main coupled system's augmented matrix over `h/2^d`
    /// ([`discretize_ladder_exp`], `main_n` states), whose mechanics are the chain's
    /// ([`downstream_ladder`]; a ladder of its own if the step is too long for it).
    pub fn ladder(
        &self,
        mode: ContactMode,
        h: f64,
        levels: u32,
        main: &[nalgebra::DMatrix<f64>],
        main_n: usize,
    ) -> Vec<HandStep> {
        let s = &self.systems[mode.index()];
        let rows = downstream_ladder::<STATES, { MECH + INPUT_CHAIN }>(
            &s.a, &s.b, &s.bd, &s.bc, MECH, h, levels, main, main_n,
        );
        match rows {
            Some(rows) => rows
                .iter()
                .map(|d| HandStep::new(d, &self.rows, &self.weights))
                .collect(),
            None => discretize_ladder(&s.a, &s.b, &s.bd, &s.bc, h, levels)
                .iter()
                .map(|d| HandStep::new(d, &self.rows, &self.weights))
                .collect(),
        }
    }

    /// The chain's continuous system in `mode` (mechanics, then the two `Wh` filters).
    pub fn system(&self, mode: ContactMode) -> &LinearSystem {
        &self.systems[mode.index()]
    }

    /// The chain's column of the vehicle acceleration (`x' = ... + ba a`).
    pub fn accel_column(&self) -> &nalgebra::DVector<f64> {
        &self.accel_column
    }

    /// The chain's rows of a step of length `h` in `mode`.
    pub fn step(&self, mode: ContactMode, h: f64) -> HandStep {
        let s = &self.systems[mode.index()];
        HandStep::new(
            &discretize(&s.a, &s.b, &s.bd, &s.bc, h),
            &self.rows,
            &self.weights,
        )
    }
}

/// The weights of the two filters' outputs in the handlebar z and x channels, per lane.
fn weights(p: &Params) -> Weights {
    let channel = [[1.0, p.hands.x - p.x_cg], [0.0, -(p.hands.z - p.z_cg)]];
    let mut rows = [[0.0; STATES]; CHANNELS];
    for (b, (w, _)) in FILTERS.iter().enumerate() {
        let c = state_space(*w).c;
        for (i, &c) in c.iter().enumerate() {
            for (ch, weights) in channel.iter().enumerate() {
                rows[ch][b * ORDER + i] = weights[b] * c;
            }
        }
    }
    Weights::new(rows)
}

/// What a piece adds per unit vehicle acceleration: to the filter blocks, and the step of `Wh`
/// of `a` itself.
#[derive(Clone, Debug)]
struct ChainAccel {
    blocks: Packed,
    filter: FilterStep,
}

/// The hand-arm chain of one ride: its state and metrics.
#[derive(Clone, Debug)]
pub struct HandChain {
    weights: Weights,
    /// The filters' states.
    x: Box<Packed>,
    /// Where a step writes the filters' next states; swapped with `x` (pointers only).
    next: Box<Packed>,
    /// A grid sample of the channels of `x` is due (taken by the next step, which computes
    /// them off its long path, or when read).
    pending: bool,
    rms: Rms,
    /// State of `Wh` of the vehicle acceleration, and whether it is not zero.
    accel_filter: [f64; WD_ORDER],
    accel_active: bool,
    /// Output row of `Wh`.
    wh_c: [f64; WD_ORDER],
    /// The vehicle acceleration's part of a step, by mode and length in ticks (rides at
    /// varying speed only).
    accel_steps: HashMap<(ContactMode, u64), Box<ChainAccel>>,
}

impl HandChain {
    /// The chain of a ride starting at rest (filters at zero), its first grid sample taken.
    pub fn new(plant: &Plant) -> Self {
        let mut rms = Rms::new(plant.params.step);
        rms.push([0.0; CHANNELS]);
        HandChain {
            weights: weights(&plant.params),
            x: Box::new([0.0; STATES]),
            next: Box::new([0.0; STATES]),
            pending: false,
            rms,
            accel_filter: [0.0; WD_ORDER],
            accel_active: false,
            wh_c: std::array::from_fn(|i| state_space(Weighting::Wh).c[i]),
            accel_steps: HashMap::new(),
        }
    }

    /// The coupled state's step `main` from `x` to `next`, and the filters' states after the
    /// same piece with the rows `step`, from the mechanical state at its start and the road
    /// `hermite` (taken by [`HandChain::accept`]).
    #[inline(always)]
    pub fn step(
        &mut self,
        main: &StepMatrices,
        step: &HandStep,
        x: &Padded,
        hermite: &[f64; HERMITE],
        next: &mut Padded,
    ) {
        let aw = main.apply_with(step, x, hermite, next, &self.x, &mut self.next);
        if self.pending {
            // The sample due at the grid point this piece starts from (a step rejected for a
            // contact change leaves the state, and so the sample, as it was).
            self.pending = false;
            self.rms.push(self.with_accel(aw));
        }
    }

    /// The filters' states after a piece of a located contact change (any length `len`, in
    /// `mode`, from the mechanical state `mech` under the road `road`), by the piece's Taylor
    /// series (`contact_events`); the vehicle acceleration's part is added by
    /// [`HandChain::accept`] as for any piece.
    pub fn step_exact(
        &mut self,
        plant: &Plant,
        mode: ContactMode,
        mech: &[f64],
        road: &contact_events::Road,
        len: f64,
    ) {
        if self.pending {
            self.pending = false;
            self.rms.push(self.channels());
        }
        let mut x = [0.0; DENSE];
        x[..MECH].copy_from_slice(&mech[..MECH]);
        for b in 0..BLOCKS {
            let at = LANES * (1 + b);
            x[at..at + ORDER].copy_from_slice(&self.x[b * ORDER..(b + 1) * ORDER]);
        }
        let y = plant.hands.dense[mode.index()].advance(&x, road, 0.0, len);
        for b in 0..BLOCKS {
            let at = LANES * (1 + b);
            self.next[b * ORDER..(b + 1) * ORDER].copy_from_slice(&y[at..at + ORDER]);
        }
    }

    /// Takes the states of the last [`HandChain::step`], a piece of length `len` in `mode` at
    /// the vehicle acceleration `accel`.
    #[inline(always)]
    pub fn accept(&mut self, plant: &Plant, mode: ContactMode, len: f64, accel: f64) {
        if accel != 0.0 || self.accel_active {
            self.accelerate(plant, mode, len, accel);
        }
        std::mem::swap(&mut self.x, &mut self.next);
    }

    /// The vehicle acceleration's part of a piece (rides at varying speed).
    #[inline(never)]
    fn accelerate(&mut self, plant: &Plant, mode: ContactMode, len: f64, accel: f64) {
        let chain = &plant.hands;
        // The key of the main step cache (`step_cache::StepCache::get`), without a division
        // for the internal step itself.
        let key = if len == chain.step {
            TICKS as u64
        } else {
            (len / chain.step * TICKS + 0.5) as u64
        };
        if key == 0 {
            // Shorter than step lengths resolve (a contact change at the very start of a
            // located cell): nothing to add, and no discretisation of a zero length.
            return;
        }
        if self.accel_steps.len() >= CACHE && !self.accel_steps.contains_key(&(mode, key)) {
            self.accel_steps.clear();
        }
        let s = self
            .accel_steps
            .entry((mode, key))
            .or_insert_with(|| Box::new(chain.accel(mode, key)));
        if accel != 0.0 {
            for (x, g) in self.next.iter_mut().zip(&s.blocks) {
                *x += g * accel;
            }
        }
        self.accel_active = s.filter.advance(&mut self.accel_filter, accel);
    }

    /// The internal step in progress ends on a grid point: a sample of the chain's channels
    /// is taken there.
    #[inline(always)]
    pub fn grid_point(&mut self) {
        if self.pending {
            // Two grid points without a step between (a piece too short to take).
            self.rms.push(self.channels());
        }
        self.pending = true;
    }

    /// The r.m.s. integrals with the sample due, if any.
    fn rms_now(&self) -> Rms {
        let mut rms = self.rms.clone();
        if self.pending {
            rms.push(self.channels());
        }
        rms
    }

    /// The ISO 5349-1 results now, `off_grid` seconds after the last grid point.
    pub fn results(&self, off_grid: f64) -> HandsIso {
        let aw = self.channels();
        let rms = self.rms_now().rms_with_tail(aw, off_grid);
        HandsIso {
            ahw_x: aw[X],
            ahw_z: aw[Z],
            ahw_x_rms: rms[X],
            ahw_z_rms: rms[Z],
            a_hv: total_value(rms[X], rms[Z]),
        }
    }

    /// Writes the chain's state: the filters' states (each in [`LANES`] values, zeros after
    /// its own), then the metrics.
    pub fn save(&self, e: &mut Encoder) {
        let mut padded = [0.0; BLOCKS * LANES];
        for (b, block) in self.x.chunks_exact(ORDER).enumerate() {
            padded[b * LANES..b * LANES + ORDER].copy_from_slice(block);
        }
        e.f64s(&padded);
        self.rms_now().save(e);
        e.f64s(&self.accel_filter);
    }

    /// Reads a state written by [`HandChain::save`].
    pub fn load(&mut self, d: &mut Decoder) -> Result<(), String> {
        let filters = d.f64s(BLOCKS * LANES)?;
        let padding = |b: usize| b * LANES + ORDER..(b + 1) * LANES;
        if filters.len() != BLOCKS * LANES
            || !filters.iter().all(|v| v.is_finite())
            || !(0..BLOCKS).all(|b| filters[padding(b)].iter().all(|v| *v == 0.0))
        {
            return Err("FMU state: hand-arm filters do not fit this model".into());
        }
        for (b, block) in self.x.chunks_exact_mut(ORDER).enumerate() {
            block.copy_from_slice(&filters[b * LANES..b * LANES + ORDER]);
        }
        self.pending = false;
        self.rms.load(d)?;
        let accel = d.f64s(WD_ORDER)?;
        if accel.len() != WD_ORDER || !accel.iter().all(|v| v.is_finite()) {
            return Err(
                "FMU state: hand-arm filter of the vehicle acceleration does not fit".into(),
            );
        }
        self.accel_filter.copy_from_slice(&accel);
        self.accel_active = accel.iter().any(|v| *v != 0.0);
        Ok(())
    }

    /// The weighted handlebar channels now, with `Wh` of the vehicle acceleration in the
    /// longitudinal one while it is not zero (skipped otherwise: adding zeros could turn a
    /// -0.0 into +0.0).
    #[inline(always)]
    fn channels(&self) -> [f64; CHANNELS] {
        self.with_accel(self.weights.of(&self.x))
    }

    /// The channels `aw` of the filters' state with `Wh` of the vehicle acceleration.
    #[inline(always)]
    fn with_accel(&self, mut aw: [f64; CHANNELS]) -> [f64; CHANNELS] {
        if self.accel_active {
            aw[X] += self
                .wh_c
                .iter()
                .zip(&self.accel_filter)
                .map(|(c, y)| c * y)
                .sum::<f64>();
        }
        aw
    }
}

/// The r.m.s. since the start of the two channels sampled on the grid: the trapezoid rule
/// between samples, with exactly the arithmetic of the whole-body channels'
/// ([`super::metrics::Channels`]), and nothing else (ISO 5349-1 asks for no VDV or MTVV).
#[derive(Clone, Debug)]
struct Rms {
    h: f64,
    /// `h / 2`.
    half: f64,
    samples: u64,
    last: [f64; CHANNELS],
    int2: [f64; CHANNELS],
}

impl Rms {
    fn new(h: f64) -> Self {
        Rms {
            h,
            half: 0.5 * h,
            samples: 0,
            last: [0.0; CHANNELS],
            int2: [0.0; CHANNELS],
        }
    }

    #[inline(always)]
    fn push(&mut self, a: [f64; CHANNELS]) {
        if self.samples > 0 {
            let half = self.half;
            for ((s, l), a) in self.int2.iter_mut().zip(&self.last).zip(&a) {
                *s += half * (l * l + a * a);
            }
        }
        self.samples += 1;
        self.last = a;
    }

    /// The r.m.s. as if a last segment of `dt` seconds ending at `a` were included (none for
    /// `dt <= 0`); 0 before any time has passed.
    fn rms_with_tail(&self, a: [f64; CHANNELS], dt: f64) -> [f64; CHANNELS] {
        let mut t = self.h * self.samples.saturating_sub(1) as f64;
        let mut int2 = self.int2;
        if self.samples > 0 && dt > 0.0 {
            t += dt;
            for ((s, l), a) in int2.iter_mut().zip(&self.last).zip(&a) {
                *s += 0.5 * dt * (l * l + a * a);
            }
        }
        if t > 0.0 {
            int2.map(|v| (v / t).sqrt())
        } else {
            [0.0; CHANNELS]
        }
    }

    fn save(&self, e: &mut Encoder) {
        e.u64(self.samples);
        e.f64s(&self.last);
        e.f64s(&self.int2);
    }

    fn load(&mut self, d: &mut Decoder) -> Result<(), String> {
        let samples = d.u64()?;
        let (last, int2) = (d.f64s(CHANNELS)?, d.f64s(CHANNELS)?);
        if last.len() != CHANNELS || int2.len() != CHANNELS {
            return Err("FMU state: hand-arm metrics do not fit this model".into());
        }
        self.samples = samples;
        self.last.copy_from_slice(&last);
        self.int2.copy_from_slice(&int2);
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::discretize::discretize_ladder_exp;
    use crate::model::step_cache::PARTS;

    /// The chain's rows from the main ladder's exponentials are its own exact discretisation:
    /// against a ladder of the chain's own augmented matrix, every level, every contact mode,
    /// the default scooter, the stiffest tyre and suspension of the study, and other steps.
    #[test]
    fn downstream_rows_match_the_chains_own_ladder() {
        let stiff = Params {
            tire_k: 1e6,
            suspension_k: 1e6,
            ..Params::default()
        };
        let fine = Params {
            step: 1e-3,
            ..Params::default()
        };
        let coarse = Params {
            step: 5e-3,
            ..Params::default()
        };
        let levels = PARTS.trailing_zeros();
        let mut worst = 0.0_f64;
        for params in [Params::default(), stiff, fine, coarse] {
            let plant = Plant::new(&params);
            let chain = &plant.hands;
            for mode in ContactMode::ALL {
                let sys = plant.system(mode);
                let exps: Vec<_> =
                    discretize_ladder_exp(&sys.a, &sys.b, &sys.bd, &sys.bc, params.step, levels)
                        .into_iter()
                        .map(|(_, e)| e)
                        .collect();
                let s = &chain.systems[mode.index()];
                let fast = downstream_ladder::<STATES, { MECH + INPUT_CHAIN }>(
                    &s.a,
                    &s.b,
                    &s.bd,
                    &s.bc,
                    MECH,
                    params.step,
                    levels,
                    &exps,
                    plant.states(),
                )
                .expect("short enough for the series");
                let own = discretize_ladder(&s.a, &s.b, &s.bd, &s.bc, params.step, levels);
                for (f, o) in fast.iter().zip(&own) {
                    for r in MECH..s.a.nrows() {
                        let i = r - f.first;
                        let got: Vec<f64> = (f.d.phi.row(i).iter())
                            .chain(f.d.g.row(i).iter())
                            .chain(std::iter::once(&f.d.gc[i]))
                            .copied()
                            .collect();
                        let want: Vec<f64> = (o.phi.row(r).iter())
                            .chain(o.g.row(r).iter())
                            .chain(std::iter::once(&o.gc[r]))
                            .copied()
                            .collect();
                        let scale = want.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
                        let err = got
                            .iter()
                            .zip(&want)
                            .fold(0.0_f64, |m, (a, b)| m.max((a - b).abs()));
                        worst = worst.max(err / scale);
                    }
                }
            }
        }
        eprintln!("downstream rows vs the chain's own ladder: {worst:e} of each row's largest");
        assert!(worst < 1e-12, "{worst:e}");
    }
}
