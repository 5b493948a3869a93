//! The hand-arm chain (`docs/model.md#hand-arm`): the ISO 5349-1 `Wh` filters on the body heave
//! and pitch accelerations, which give the weighted handlebar accelerations, and their running
//! metrics on the internal grid.
//!
//! The chain sees the mechanics but the mechanics never see it, so it is kept out of the main
//! coupled state: its own exact discretisation (the mechanics with the two `Wh` filters after
//! them, [`coupled_with`]) is applied to what drove each internal piece of the ride, recorded
//! as the ride goes (the mechanical state at the piece start, the road's Hermite vector, the
//! contact mode and the length). The recorded pieces are run through the chain in order when a
//! hand-arm output is read or when the record is full. Each piece gets the same arithmetic
//! whenever it is run, so the results never depend on when they are read (tested), and a
//! master that reads no hand-arm output pays only for the record.

use std::collections::HashMap;

use super::contact_events::{self, DenseSystem};
use super::discretize::{discretize, discretize_ladder};
use super::dynamics::{
    coupled_accel_column_with, coupled_with, ContactMode, FilterInput, LinearSystem, MECH,
};
use super::iso2631::total_value;
use super::layout::HERMITE;
use super::outputs::HandsIso;
use super::plant::Plant;
use super::snapshot::{Decoder, Encoder};
use super::step_cache::{PARTS, TICKS};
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
/// Length of the chain's padded state: the mechanics, then each filter, [`LANES`] values each.
const PADDED: usize = LANES * (1 + BLOCKS);
/// The weighted channels: handlebar z, then x.
const CHANNELS: usize = 2;
/// Index of the vertical channel.
const Z: usize = 0;
/// Index of the longitudinal channel.
const X: usize = 1;

type Padded = [f64; PADDED];
type Matrices = step_matrices::StepMatrices<MECH, HERMITE, BLOCKS, PADDED>;
type Weights = weighted::WeightedOutputs<CHANNELS, BLOCKS, PADDED>;

/// Pieces recorded before they are run through the chain (128 bytes each): 1024 internal steps,
/// about 2 s of ride at the default step.
pub const RECORD: usize = 1024;

/// Step matrices held at once; beyond, the cache starts again (matrices are functions of the
/// mode and length alone, so recomputing one gives the same bits).
const CACHE: usize = 4096;

/// What drove one internal piece, and whether a grid point ends it.
#[derive(Clone, Copy, Debug)]
struct Drive {
    mech: [f64; MECH],
    hermite: [f64; HERMITE],
    /// Length [s]; 0 for a grid point reached without a step.
    len: f64,
    /// The vehicle's acceleration over the piece [m/s2] (`docs/model.md#varying-speed`).
    accel: f64,
    mode: ContactMode,
    grid: bool,
    /// A piece of a located contact change: stepped by its Taylor series, not by matrices.
    exact: bool,
}

/// The chain's continuous systems, one per contact mode, and where its filters sit.
#[derive(Debug)]
struct ChainPlant {
    systems: [LinearSystem; ContactMode::COUNT],
    rows: [step_matrices::Rows; BLOCKS],
    step: f64,
    /// The chain's column of the vehicle acceleration, and `Wh` of `a` itself (its part of
    /// the handlebar's `a_x`).
    accel_column: nalgebra::DVector<f64>,
    wh: StateSpace,
    /// Every mode's system, dense in the padded layout, for the pieces of a contact change.
    dense: [DenseSystem<PADDED>; ContactMode::COUNT],
}

impl ChainPlant {
    fn new(plant: &Plant) -> Self {
        let mut start = MECH;
        let rows = FILTERS.map(|(w, _)| {
            let len = state_space(w).order();
            let rows = step_matrices::Rows { start, len };
            start += len;
            rows
        });
        let systems = ContactMode::ALL.map(|m| coupled_with(&plant.mech, m, &FILTERS));
        let accel_column = coupled_accel_column_with(&plant.mech, &FILTERS);
        let mut index: Vec<usize> = (0..MECH).collect();
        for (b, r) in rows.iter().enumerate() {
            index.extend((0..r.len).map(|i| LANES * (1 + b) + i));
        }
        let dense = systems
            .each_ref()
            .map(|s| DenseSystem::new(s, &accel_column, &index));
        ChainPlant {
            systems,
            rows,
            step: plant.params.step,
            accel_column,
            wh: state_space(Weighting::Wh),
            dense,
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
        let mut blocks = [0.0; PADDED];
        for (b, r) in self.rows.iter().enumerate() {
            let at = LANES * (1 + b);
            blocks[at..at + r.len].copy_from_slice(&d.coupled.as_slice()[r.start..r.start + r.len]);
        }
        ChainAccel {
            blocks,
            filter: d.filter,
        }
    }

    /// Matrices of a step of `key` ticks: the internal step and its halvings from one ladder
    /// (as in the main step cache), any other length on its own.
    fn matrices(&self, mode: ContactMode, key: u64) -> Vec<(u64, Matrices)> {
        let s = &self.systems[mode.index()];
        let levels = PARTS.trailing_zeros();
        let full = TICKS as u64;
        if key.is_power_of_two() && key <= full && key >= full >> levels {
            let ladder = discretize_ladder(&s.a, &s.b, &s.bd, &s.bc, self.step, levels);
            return (0..=levels)
                .zip(ladder)
                .map(|(d, m)| (full >> d, Matrices::new(&m, &self.rows)))
                .collect();
        }
        let h = key as f64 / TICKS * self.step;
        let d = discretize(&s.a, &s.b, &s.bd, &s.bc, h);
        vec![(key, Matrices::new(&d, &self.rows))]
    }
}

/// The weights of the two filters' outputs in the handlebar z and x channels.
fn weights(plant: &Plant) -> Weights {
    let p = &plant.params;
    let channel = [[1.0, p.hands.x - p.x_cg], [0.0, -(p.hands.z - p.z_cg)]];
    let mut rows = [[[0.0; CHANNELS]; LANES]; BLOCKS];
    for (b, (w, _)) in FILTERS.iter().enumerate() {
        let c = state_space(*w).c;
        for (i, &c) in c.iter().enumerate() {
            for (ch, weights) in channel.iter().enumerate() {
                rows[b][i][ch] = weights[b] * c;
            }
        }
    }
    Weights::new(rows)
}

/// What a piece adds per unit vehicle acceleration: to the filter blocks, and the step of `Wh`
/// of `a` itself.
#[derive(Clone, Debug)]
struct ChainAccel {
    blocks: Padded,
    filter: FilterStep,
}

/// The chain's step matrices: the internal step in every mode at hand, other lengths by key.
#[derive(Clone, Debug, Default)]
struct ChainCache {
    full: [Option<Box<Matrices>>; ContactMode::COUNT],
    other: HashMap<(ContactMode, u64), Box<Matrices>>,
    accel: HashMap<(ContactMode, u64), Box<ChainAccel>>,
}

impl ChainCache {
    /// Matrices of a step of `key` ticks in `mode`.
    #[inline(always)]
    fn get(&mut self, chain: &ChainPlant, mode: ContactMode, key: u64) -> &Matrices {
        if key == TICKS as u64 && self.full[mode.index()].is_some() {
            return self.full[mode.index()].as_deref().expect("checked");
        }
        self.get_slow(chain, mode, key)
    }

    #[inline(never)]
    fn get_slow(&mut self, chain: &ChainPlant, mode: ContactMode, key: u64) -> &Matrices {
        if !self.other.contains_key(&(mode, key)) {
            if self.other.len() >= CACHE {
                self.other.clear();
            }
            for (k, m) in chain.matrices(mode, key) {
                if k == TICKS as u64 {
                    self.full[mode.index()] = Some(Box::new(m.clone()));
                }
                self.other.insert((mode, k), Box::new(m));
            }
        }
        &self.other[&(mode, key)]
    }

    /// The vehicle acceleration's part of a step of `key` ticks in `mode` (rides at varying
    /// speed only).
    #[inline(never)]
    fn accel(&mut self, chain: &ChainPlant, mode: ContactMode, key: u64) -> &ChainAccel {
        if self.accel.len() >= CACHE && !self.accel.contains_key(&(mode, key)) {
            self.accel.clear();
        }
        self.accel
            .entry((mode, key))
            .or_insert_with(|| Box::new(chain.accel(mode, key)))
    }
}

/// The hand-arm chain of one ride: its state and metrics as far as the pieces run so far, and
/// the record of the pieces since.
#[derive(Clone, Debug)]
pub struct HandChain {
    /// Made when the first piece is run.
    plant: Option<std::sync::Arc<ChainPlant>>,
    cache: ChainCache,
    weights: Weights,
    /// The chain's state in the kernel's layout (the mechanics part is the piece's start).
    x: Box<Padded>,
    next: Box<Padded>,
    rms: Rms,
    /// State of `Wh` of the vehicle acceleration, and whether it is not zero.
    accel_filter: [f64; WD_ORDER],
    accel_active: bool,
    /// Output row of `Wh`.
    wh_c: [f64; WD_ORDER],
    record: Vec<Drive>,
    /// The last recorded piece belongs to the internal step in progress.
    open: bool,
}

impl HandChain {
    /// The chain of a ride starting at rest (filters at zero), its first grid sample taken.
    pub fn new(plant: &Plant) -> Self {
        let mut rms = Rms::new(plant.params.step);
        rms.push([0.0; CHANNELS]);
        HandChain {
            plant: None,
            cache: ChainCache::default(),
            weights: weights(plant),
            x: Box::new([0.0; PADDED]),
            next: Box::new([0.0; PADDED]),
            rms,
            accel_filter: [0.0; WD_ORDER],
            accel_active: false,
            wh_c: std::array::from_fn(|i| state_space(Weighting::Wh).c[i]),
            record: Vec::with_capacity(RECORD),
            open: false,
        }
    }

    /// Records a piece of length `len` in `mode` from the mechanical state `mech` with the road
    /// `hermite`; runs the record through the chain first if it is full.
    #[inline(always)]
    pub fn record(
        &mut self,
        plant: &Plant,
        mech: &[f64],
        hermite: &[f64; HERMITE],
        accel: f64,
        mode: ContactMode,
        len: f64,
    ) {
        self.push(plant, mech, hermite, accel, mode, len, false);
    }

    /// Records a piece of a located contact change (any length: stepped by its series).
    pub fn record_exact(
        &mut self,
        plant: &Plant,
        mech: &[f64],
        hermite: &[f64; HERMITE],
        accel: f64,
        mode: ContactMode,
        len: f64,
    ) {
        self.push(plant, mech, hermite, accel, mode, len, true);
    }

    #[inline(always)]
    #[allow(clippy::too_many_arguments)]
    fn push(
        &mut self,
        plant: &Plant,
        mech: &[f64],
        hermite: &[f64; HERMITE],
        accel: f64,
        mode: ContactMode,
        len: f64,
        exact: bool,
    ) {
        if self.record.len() == RECORD {
            self.run(plant);
        }
        self.record.push(Drive {
            mech: mech[..MECH].try_into().expect("mechanical state"),
            hermite: *hermite,
            len,
            accel,
            mode,
            grid: false,
            exact,
        });
        self.open = true;
    }

    /// The internal step in progress ends on a grid point: a sample of the chain's channels
    /// is taken there.
    #[inline(always)]
    pub fn grid_point(&mut self, plant: &Plant) {
        match self.record.last_mut() {
            Some(last) if self.open => last.grid = true,
            _ => {
                if self.record.len() == RECORD {
                    self.run(plant);
                }
                self.record.push(Drive {
                    mech: [0.0; MECH],
                    hermite: [0.0; HERMITE],
                    len: 0.0,
                    accel: 0.0,
                    mode: ContactMode::BOTH,
                    grid: true,
                    exact: false,
                });
            }
        }
        self.open = false;
    }

    /// Runs every recorded piece through the chain, in order, and empties the record.
    #[inline(never)]
    pub fn run(&mut self, plant: &Plant) {
        let chain = self
            .plant
            .get_or_insert_with(|| std::sync::Arc::new(ChainPlant::new(plant)))
            .clone();
        let HandChain {
            cache,
            weights,
            x,
            next,
            rms,
            record,
            accel_filter,
            accel_active,
            wh_c,
            ..
        } = self;
        for d in record.iter() {
            if d.len > 0.0 {
                // The key of the main step cache (`step_cache::StepCache::get`), without a
                // division for the internal step itself.
                let key = if d.len == chain.step {
                    TICKS as u64
                } else {
                    (d.len / chain.step * TICKS + 0.5) as u64
                };
                x[..MECH].copy_from_slice(&d.mech);
                if d.exact {
                    let road = contact_events::road_of(&d.hermite, d.len);
                    **next = chain.dense[d.mode.index()].advance(x, &road, d.accel, d.len);
                } else {
                    cache.get(&chain, d.mode, key).apply_blocks(x, &d.hermite, next);
                }
                if d.accel != 0.0 || *accel_active {
                    let s = cache.accel(&chain, d.mode, key);
                    if d.accel != 0.0 && !d.exact {
                        for (x, g) in next[LANES..].iter_mut().zip(&s.blocks[LANES..]) {
                            *x += g * d.accel;
                        }
                    }
                    *accel_active = s.filter.advance(accel_filter, d.accel);
                }
                std::mem::swap(x, next);
            }
            if d.grid {
                rms.push(channels(weights, x, *accel_active, wh_c, accel_filter));
            }
        }
        record.clear();
        self.open = false;
    }

    /// The ISO 5349-1 results now, `off_grid` seconds after the last grid point (runs the
    /// record first).
    pub fn results(&mut self, plant: &Plant, off_grid: f64) -> HandsIso {
        self.run(plant);
        let aw = channels(
            &self.weights,
            &self.x,
            self.accel_active,
            &self.wh_c,
            &self.accel_filter,
        );
        let rms = self.rms.rms_with_tail(aw, off_grid);
        HandsIso {
            ahw_x: aw[X],
            ahw_z: aw[Z],
            ahw_x_rms: rms[X],
            ahw_z_rms: rms[Z],
            a_hv: total_value(rms[X], rms[Z]),
        }
    }

    /// Writes the chain's state (the record run first): the filters' states, then the metrics.
    pub fn save(&mut self, plant: &Plant, e: &mut Encoder) {
        self.run(plant);
        e.f64s(&self.x[LANES..]);
        self.rms.save(e);
        e.f64s(&self.accel_filter);
    }

    /// Reads a state written by [`HandChain::save`].
    pub fn load(&mut self, d: &mut Decoder) -> Result<(), String> {
        let filters = d.f64s(PADDED)?;
        let orders = FILTERS.map(|(w, _)| state_space(w).order());
        let padding = |b: usize| b * LANES + orders[b]..(b + 1) * LANES;
        if filters.len() != PADDED - LANES
            || !filters.iter().all(|v| v.is_finite())
            || !(0..BLOCKS).all(|b| filters[padding(b)].iter().all(|v| *v == 0.0))
        {
            return Err("FMU state: hand-arm filters do not fit this model".into());
        }
        self.x[LANES..].copy_from_slice(&filters);
        self.rms.load(d)?;
        let accel = d.f64s(WD_ORDER)?;
        if accel.len() != WD_ORDER || !accel.iter().all(|v| v.is_finite()) {
            return Err(
                "FMU state: hand-arm filter of the vehicle acceleration does not fit".into(),
            );
        }
        self.accel_filter.copy_from_slice(&accel);
        self.accel_active = accel.iter().any(|v| *v != 0.0);
        self.record.clear();
        self.open = false;
        Ok(())
    }
}

/// The weighted handlebar channels of a chain state, with `Wh` of the vehicle acceleration in
/// the longitudinal one while it is not zero (skipped otherwise: adding zeros could turn a
/// -0.0 into +0.0).
#[inline(always)]
fn channels(
    weights: &Weights,
    x: &Padded,
    accel_active: bool,
    wh_c: &[f64; WD_ORDER],
    accel_filter: &[f64; WD_ORDER],
) -> [f64; CHANNELS] {
    let mut aw = weights.of(x);
    if accel_active {
        aw[X] += wh_c
            .iter()
            .zip(accel_filter)
            .map(|(c, y)| c * y)
            .sum::<f64>();
    }
    aw
}

/// The r.m.s. since the start of the two channels sampled on the grid: the trapezoid rule
/// between samples, with exactly the arithmetic of the whole-body channels'
/// ([`super::metrics::Channels`]), and nothing else (ISO 5349-1 asks for no VDV or MTVV).
#[derive(Clone, Debug)]
struct Rms {
    h: f64,
    samples: u64,
    last: [f64; CHANNELS],
    int2: [f64; CHANNELS],
}

impl Rms {
    fn new(h: f64) -> Self {
        Rms {
            h,
            samples: 0,
            last: [0.0; CHANNELS],
            int2: [0.0; CHANNELS],
        }
    }

    #[inline(always)]
    fn push(&mut self, a: [f64; CHANNELS]) {
        if self.samples > 0 {
            let half = 0.5 * self.h;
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
