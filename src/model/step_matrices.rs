//! Discretised step matrices in a flat layout for the hot loop, and a per-instance cache of them.

use std::sync::Arc;

use super::discretize::discretize;
use super::dynamics::{ContactMode, MECH};
use super::plant::Plant;

/// Number of Hermite road values per step: (height, rate) x (start, end) x (front, rear).
pub const HERMITE: usize = 8;

/// `x(h) = phi x(0) + g hermite + gc`, stored row-major; `phi` is block lower triangular.
#[derive(Clone, Debug)]
pub struct StepMatrices {
    n: usize,
    phi: Vec<f64>,
    g: Vec<f64>,
    gc: Vec<f64>,
    /// Per row, the extra column range (the row's own filter block) beyond the mechanics.
    own: Vec<(usize, usize)>,
}

impl StepMatrices {
    /// Exact discretisation of `plant` in `mode` over a step `h`.
    pub fn new(plant: &Plant, mode: ContactMode, h: f64) -> Self {
        let sys = &plant.systems[mode.0 as usize];
        let d = discretize(&sys.a, &sys.b, &sys.bd, &sys.bc, h);
        let n = plant.states();
        let mut phi = Vec::with_capacity(n * n);
        let mut g = Vec::with_capacity(n * HERMITE);
        for r in 0..n {
            phi.extend(d.phi.row(r).iter());
            // discretize() orders columns per input [u0, du0, u1, du1]; inputs front, rear.
            g.extend(d.g.row(r).iter());
        }
        let own = (0..n)
            .map(|r| {
                plant
                    .block_of(r)
                    .map_or((0, 0), |block| (block.start, block.end()))
            })
            .collect();
        StepMatrices {
            n,
            phi,
            g,
            gc: d.gc.iter().copied().collect(),
            own,
        }
    }

    /// `out = phi x + g hermite + gc`, skipping the structurally zero blocks.
    pub fn apply(&self, x: &[f64], hermite: &[f64; HERMITE], out: &mut [f64]) {
        let n = self.n;
        for (r, o) in out.iter_mut().enumerate().take(n) {
            let row = &self.phi[r * n..(r + 1) * n];
            let mut acc = self.gc[r];
            for c in 0..MECH {
                acc += row[c] * x[c];
            }
            let (lo, hi) = self.own[r];
            for c in lo..hi {
                acc += row[c] * x[c];
            }
            let g = &self.g[r * HERMITE..(r + 1) * HERMITE];
            for j in 0..HERMITE {
                acc += g[j] * hermite[j];
            }
            *o = acc;
        }
    }
}

/// Lazily built step matrices of one instance: the full step and the sub-step of every contact
/// mode, and a few partial steps for communication points off the internal grid.
#[derive(Clone, Debug, Default)]
pub struct StepCache {
    full: [Option<Arc<StepMatrices>>; 4],
    sub: [Option<Arc<StepMatrices>>; 4],
    partial: Vec<(ContactMode, u64, Arc<StepMatrices>)>,
}

/// Partial steps remembered; masters with a fixed off-grid step cycle through a few lengths.
const PARTIAL_CACHE: usize = 8;

impl StepCache {
    /// Matrices of a full internal step.
    pub fn full(&mut self, plant: &Plant, mode: ContactMode) -> Arc<StepMatrices> {
        let h = plant.params.step;
        self.full[mode.0 as usize]
            .get_or_insert_with(|| Arc::new(StepMatrices::new(plant, mode, h)))
            .clone()
    }

    /// Matrices of a sub-step (`step / substeps`), used while a tyre leaves or meets the road.
    pub fn sub(&mut self, plant: &Plant, mode: ContactMode, substeps: usize) -> Arc<StepMatrices> {
        let h = plant.params.step / substeps as f64;
        self.sub[mode.0 as usize]
            .get_or_insert_with(|| Arc::new(StepMatrices::new(plant, mode, h)))
            .clone()
    }

    /// Matrices of a step of arbitrary length `h`.
    pub fn partial(&mut self, plant: &Plant, mode: ContactMode, h: f64) -> Arc<StepMatrices> {
        let key = h.to_bits();
        if let Some((_, _, m)) = self
            .partial
            .iter()
            .find(|(md, k, _)| *md == mode && *k == key)
        {
            return m.clone();
        }
        let m = Arc::new(StepMatrices::new(plant, mode, h));
        if self.partial.len() == PARTIAL_CACHE {
            self.partial.remove(0);
        }
        self.partial.push((mode, key, m.clone()));
        m
    }
}
