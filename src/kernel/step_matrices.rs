//! Discretised step matrices in a fixed, column-major layout for the hot loop, and a
//! per-instance cache of them.
//!
//! The coupled transition matrix is block lower triangular: the mechanics evolve on their own,
//! each weighting filter sees the mechanics and itself. Each block is stored on its own, padded
//! to [`LANES`] rows, so every inner loop is a fixed-length `axpy` the compiler vectorises.

use std::sync::Arc;

use crate::model::discretize::discretize;
use crate::model::dynamics::{ContactMode, MECH};
use crate::model::plant::Plant;

/// Number of Hermite road values per step: (height, rate) x (start, end) x (front, rear).
pub const HERMITE: usize = 8;
/// Rows of a filter block after padding (the largest weighting filter has 8 states).
pub const LANES: usize = 8;

type Column = [f64; LANES];

/// One filter block's rows of the transition: from the mechanics, from itself, from the road.
#[derive(Clone, Debug)]
struct FilterStep {
    start: usize,
    len: usize,
    from_mech: [Column; MECH],
    from_self: [Column; LANES],
    from_road: [Column; HERMITE],
    constant: Column,
}

/// `x(h) = phi x(0) + g hermite + gc` for the coupled state.
#[derive(Clone, Debug)]
pub struct StepMatrices {
    mech_phi: [[f64; MECH]; MECH],
    mech_g: [[f64; MECH]; HERMITE],
    mech_c: [f64; MECH],
    filters: Vec<FilterStep>,
    /// The CPU has 256-bit vectors (AVX2): run the same arithmetic on them.
    wide: bool,
}

impl StepMatrices {
    /// Exact discretisation of `plant` in `mode` over a step `h`.
    pub fn new(plant: &Plant, mode: ContactMode, h: f64) -> Self {
        let sys = &plant.systems[mode.0 as usize];
        let d = discretize(&sys.a, &sys.b, &sys.bd, &sys.bc, h);
        // discretize() orders the road columns per input [u0, du0, u1, du1], inputs front, rear,
        // which is the order of the Hermite vector.
        let mut m = StepMatrices {
            mech_phi: [[0.0; MECH]; MECH],
            mech_g: [[0.0; MECH]; HERMITE],
            mech_c: [0.0; MECH],
            filters: Vec::with_capacity(plant.filters.len()),
            wide: wide_vectors(),
        };
        for r in 0..MECH {
            for c in 0..MECH {
                m.mech_phi[c][r] = d.phi[(r, c)];
            }
            for j in 0..HERMITE {
                m.mech_g[j][r] = d.g[(r, j)];
            }
            m.mech_c[r] = d.gc[r];
        }
        for block in &plant.filters {
            let (start, len) = (block.start, block.c.len());
            assert!(len <= LANES, "filter blocks fit the padded layout");
            let mut f = FilterStep {
                start,
                len,
                from_mech: [[0.0; LANES]; MECH],
                from_self: [[0.0; LANES]; LANES],
                from_road: [[0.0; LANES]; HERMITE],
                constant: [0.0; LANES],
            };
            for i in 0..len {
                let r = start + i;
                for c in 0..MECH {
                    f.from_mech[c][i] = d.phi[(r, c)];
                }
                for c in 0..len {
                    f.from_self[c][i] = d.phi[(r, start + c)];
                }
                for j in 0..HERMITE {
                    f.from_road[j][i] = d.g[(r, j)];
                }
                f.constant[i] = d.gc[r];
            }
            m.filters.push(f);
        }
        m
    }

    /// `out = phi x + g hermite + gc`, skipping the structurally zero blocks.
    pub fn apply(&self, x: &[f64], hermite: &[f64; HERMITE], out: &mut [f64]) {
        #[cfg(target_arch = "x86_64")]
        if self.wide {
            // SAFETY: `wide` is set only when the CPU reports AVX2 (see `wide_vectors`).
            return unsafe { apply_avx2(self, x, hermite, out) };
        }
        apply_body(self, x, hermite, out)
    }
}

/// True when the CPU has AVX2. The arithmetic is the same element-wise multiply and add in the
/// same order (no fused multiply-add), so results are bit-identical with or without it.
fn wide_vectors() -> bool {
    #[cfg(target_arch = "x86_64")]
    {
        std::arch::is_x86_feature_detected!("avx2")
    }
    #[cfg(not(target_arch = "x86_64"))]
    {
        false
    }
}

/// [`apply_body`] compiled for 256-bit vectors.
///
/// # Safety
/// The CPU must support AVX2.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
unsafe fn apply_avx2(m: &StepMatrices, x: &[f64], hermite: &[f64; HERMITE], out: &mut [f64]) {
    apply_body(m, x, hermite, out)
}

#[inline(always)]
fn apply_body(m: &StepMatrices, x: &[f64], hermite: &[f64; HERMITE], out: &mut [f64]) {
    let mut mech = m.mech_c;
    for (col, &xc) in m.mech_phi.iter().zip(&x[..MECH]) {
        axpy(&mut mech, col, xc);
    }
    for (col, &u) in m.mech_g.iter().zip(hermite) {
        axpy(&mut mech, col, u);
    }
    out[..MECH].copy_from_slice(&mech);
    for f in &m.filters {
        let mut acc = f.constant;
        for (col, &xc) in f.from_mech.iter().zip(&x[..MECH]) {
            axpy(&mut acc, col, xc);
        }
        for (col, &xc) in f.from_self.iter().zip(&x[f.start..f.start + f.len]) {
            axpy(&mut acc, col, xc);
        }
        for (col, &u) in f.from_road.iter().zip(hermite) {
            axpy(&mut acc, col, u);
        }
        out[f.start..f.start + f.len].copy_from_slice(&acc[..f.len]);
    }
}

#[inline(always)]
fn axpy<const N: usize>(acc: &mut [f64; N], col: &[f64; N], x: f64) {
    for (a, c) in acc.iter_mut().zip(col) {
        *a += c * x;
    }
}

/// Lazily built step matrices of one instance: the full step of every contact mode, and the
/// partial steps of contact-change bisections and of communication points off the grid.
#[derive(Clone, Debug, Default)]
pub struct StepCache {
    full: [Option<Arc<StepMatrices>>; 4],
    partial: Vec<(ContactMode, u64, Arc<StepMatrices>)>,
}

/// Partial steps remembered: the bisection lengths of the four modes, and the few lengths a
/// master with a fixed off-grid step cycles through.
const PARTIAL_CACHE: usize = 64;

impl StepCache {
    /// Matrices of a full internal step.
    pub fn full(&mut self, plant: &Plant, mode: ContactMode) -> Arc<StepMatrices> {
        let h = plant.params.step;
        self.full[mode.0 as usize]
            .get_or_insert_with(|| Arc::new(StepMatrices::new(plant, mode, h)))
            .clone()
    }

    /// Matrices of a step of arbitrary length `h`.
    pub fn partial(&mut self, plant: &Plant, mode: ContactMode, h: f64) -> Arc<StepMatrices> {
        // Lengths that differ by rounding only (a bisected piece computed as b - a) share one
        // entry: 2^-40 of a step is far below anything the matrices resolve.
        let scale = (1u64 << 40) as f64;
        let key = (h / plant.params.step * scale).round() as u64;
        // Discretise the quantised length itself, so the matrices never depend on which of the
        // nearly equal lengths came first (a restored state then continues bit-identically).
        let h = key as f64 / scale * plant.params.step;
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::Params;

    /// The AVX2 build does the same multiplies and adds in the same order: identical bits.
    #[test]
    fn wide_and_portable_kernels_agree_to_the_bit() {
        let plant = Plant::new(&Params::default());
        let m = StepMatrices::new(&plant, ContactMode::BOTH, 2e-3);
        let n = plant.states();
        let x: Vec<f64> = (0..n).map(|i| (i as f64 * 0.731).sin() * 1e-2).collect();
        let u = [1e-3, -2e-2, 3e-3, 4e-2, -1e-3, 5e-3, 2e-3, -7e-3];
        let mut portable = vec![0.0; n];
        apply_body(&m, &x, &u, &mut portable);
        let mut dispatched = vec![0.0; n];
        m.apply(&x, &u, &mut dispatched);
        let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
        assert_eq!(bits(&portable), bits(&dispatched), "wide = {}", m.wide);
        assert!(portable.iter().any(|v| *v != 0.0));
    }
}
