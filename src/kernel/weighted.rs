//! Linear outputs of the trailing blocks of a padded state (see [`super::step_matrices`]):
//! `y = sum over blocks b, lanes i of rows[b][i] * x[b][i]`, one vector holding every output.

use super::{Isa, Lanes, LANES};

/// Per trailing block and lane, the contribution of that state to each of `W` outputs.
#[derive(Clone, Debug)]
pub struct WeightedOutputs<const W: usize, const B: usize, const P: usize> {
    rows: [[[f64; W]; LANES]; B],
    isa: Isa,
}

impl<const W: usize, const B: usize, const P: usize> WeightedOutputs<W, B, P> {
    const LAYOUT: () = assert!(P == LANES * (1 + B), "padded layout");

    /// Outputs with `rows[b][i][w]` the weight of lane `i` of block `b` in output `w`.
    pub fn new(rows: [[[f64; W]; LANES]; B]) -> Self {
        let () = Self::LAYOUT;
        WeightedOutputs {
            rows,
            isa: Isa::detect(),
        }
    }

    /// The same weights applied with the vector instructions of `isa` (which the CPU must
    /// have: see [`Isa::is_available`]).
    pub fn with_isa(mut self, isa: Isa) -> Self {
        assert!(isa.is_available(), "{isa:?} is not available");
        self.isa = isa;
        self
    }

    /// The outputs of a padded state.
    #[inline]
    pub fn of(&self, x: &[f64; P]) -> [f64; W] {
        #[cfg(target_arch = "x86_64")]
        match self.isa {
            // SAFETY: `isa` is `Isa::detect()` or was checked by `with_isa`: the CPU has
            // AVX2 and FMA.
            Isa::Avx2 => return unsafe { of_avx2(self, x) },
            Isa::Portable => {}
        }
        of_body(self, x)
    }
}

/// [`of_body`] compiled for 256-bit vectors (one vector holds every output).
///
/// # Safety
/// The CPU must support AVX2 and FMA.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
unsafe fn of_avx2<const W: usize, const B: usize, const P: usize>(
    w: &WeightedOutputs<W, B, P>,
    x: &[f64; P],
) -> [f64; W] {
    of_body(w, x)
}

/// One partial sum per block, added at the end (short dependency chains).
#[inline(always)]
fn of_body<const W: usize, const B: usize, const P: usize>(
    w: &WeightedOutputs<W, B, P>,
    x: &[f64; P],
) -> [f64; W] {
    let mut parts = [[0.0; W]; B];
    for (b, (part, rows)) in parts.iter_mut().zip(&w.rows).enumerate() {
        let start = LANES * (1 + b);
        let own: &Lanes = x[start..start + LANES].try_into().expect("padded block");
        for (row, &xc) in rows.iter().zip(own) {
            for (p, r) in part.iter_mut().zip(row) {
                *p = r.mul_add(xc, *p);
            }
        }
    }
    let mut total = [0.0; W];
    for part in &parts {
        for (t, p) in total.iter_mut().zip(part) {
            *t += p;
        }
    }
    total
}

/// Linear outputs of trailing blocks packed side by side without padding (see
/// [`super::step_matrices::PackedBlocks`]): `T` lanes, a multiple of four. Each output is
/// summed in four partial sums (lane `i` into `i % 4`: one 256-bit vector), added pairwise at
/// the end, in every build.
#[derive(Clone, Debug)]
pub struct PackedOutputs<const W: usize, const T: usize> {
    /// Per output, the weight of every lane.
    weights: [[f64; T]; W],
    isa: Isa,
}

impl<const W: usize, const T: usize> PackedOutputs<W, T> {
    const LAYOUT: () = assert!(T.is_multiple_of(4), "whole 256-bit vectors");

    /// Outputs with `weights[w][i]` the weight of lane `i` in output `w`.
    pub fn new(weights: [[f64; T]; W]) -> Self {
        let () = Self::LAYOUT;
        PackedOutputs {
            weights,
            isa: Isa::detect(),
        }
    }

    /// The same weights applied with the vector instructions of `isa` (which the CPU must
    /// have: see [`Isa::is_available`]).
    pub fn with_isa(mut self, isa: Isa) -> Self {
        assert!(isa.is_available(), "{isa:?} is not available");
        self.isa = isa;
        self
    }

    /// The weights, per output.
    pub fn weights(&self) -> &[[f64; T]; W] {
        &self.weights
    }

    /// The outputs of a packed state.
    #[inline]
    pub fn of(&self, x: &[f64; T]) -> [f64; W] {
        #[cfg(target_arch = "x86_64")]
        match self.isa {
            // SAFETY: `isa` is `Isa::detect()` or was checked by `with_isa`: the CPU has
            // AVX2 and FMA.
            Isa::Avx2 => return unsafe { packed_of_avx2(&self.weights, x) },
            Isa::Portable => {}
        }
        packed_body(&self.weights, x)
    }
}

/// [`packed_avx2`] out of line.
///
/// # Safety
/// The CPU must support AVX2 and FMA.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
unsafe fn packed_of_avx2<const W: usize, const T: usize>(
    weights: &[[f64; T]; W],
    x: &[f64; T],
) -> [f64; W] {
    // SAFETY: as this function's.
    unsafe { packed_avx2(weights, x) }
}

/// [`packed_body`] in 256-bit vectors: one vector of partial sums per output (written out: the
/// compiler's own vectorisation runs across the outputs instead, which costs shuffles).
///
/// # Safety
/// The CPU must support AVX2 and FMA.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
#[inline]
pub(crate) unsafe fn packed_avx2<const W: usize, const T: usize>(
    weights: &[[f64; T]; W],
    x: &[f64; T],
) -> [f64; W] {
    use std::arch::x86_64::*;
    let mut parts = [_mm256_setzero_pd(); W];
    for (k, v) in x.chunks_exact(4).enumerate() {
        // SAFETY: `v` and each weights' `4 * k..4 * k + 4` are four values in bounds.
        let v = unsafe { _mm256_loadu_pd(v.as_ptr()) };
        for (part, weights) in parts.iter_mut().zip(weights) {
            let c = unsafe { _mm256_loadu_pd(weights[4 * k..4 * k + 4].as_ptr()) };
            *part = _mm256_fmadd_pd(c, v, *part);
        }
    }
    parts.map(|p| {
        // (p0 + p2) + (p1 + p3)
        let s = _mm_add_pd(_mm256_castpd256_pd128(p), _mm256_extractf128_pd::<1>(p));
        _mm_cvtsd_f64(_mm_add_sd(s, _mm_unpackhi_pd(s, s)))
    })
}

/// Four partial sums per output, lane `i` into `i % 4`, added pairwise.
#[inline(always)]
pub(crate) fn packed_body<const W: usize, const T: usize>(
    weights: &[[f64; T]; W],
    x: &[f64; T],
) -> [f64; W] {
    weights.map(|weights| {
        let mut part = [0.0; 4];
        for (c, v) in weights.chunks_exact(4).zip(x.chunks_exact(4)) {
            for ((p, c), v) in part.iter_mut().zip(c).zip(v) {
                *p = c.mul_add(*v, *p);
            }
        }
        (part[0] + part[2]) + (part[1] + part[3])
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    const W: usize = 4;
    const B: usize = 3;
    const P: usize = LANES * (1 + B);

    /// The weighted sum, bit-identical in every vector build.
    #[test]
    fn weighted_sum_in_every_vector_build() {
        let rows = std::array::from_fn(|b| {
            std::array::from_fn(|i| std::array::from_fn(|w| ((b * 64 + i * 8 + w) as f64).sin()))
        });
        let x: [f64; P] = std::array::from_fn(|i| (i as f64 * 0.91).cos());
        let w = WeightedOutputs::<W, B, P>::new(rows);
        let portable = of_body(&w, &x);
        for isa in Isa::ALL.into_iter().filter(|i| i.is_available()) {
            let got = w.clone().with_isa(isa).of(&x);
            assert_eq!(got.map(f64::to_bits), portable.map(f64::to_bits), "{isa:?}");
        }
        for (k, got) in portable.iter().enumerate() {
            let want: f64 = (0..B)
                .flat_map(|b| (0..LANES).map(move |i| (b, i)))
                .map(|(b, i)| rows[b][i][k] * x[LANES * (1 + b) + i])
                .sum();
            assert!(
                (got - want).abs() <= 1e-12 * want.abs().max(1.0),
                "output {k}"
            );
        }
    }
}
