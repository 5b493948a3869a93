//! Numerical kernels of the hot loop, over plain fixed-size arrays: a block lower triangular
//! step `x(h) = phi x(0) + g u + gc` on a padded state, linear outputs of that state, and the
//! choice of vector width. A leaf: it knows nothing of the model whose matrices it applies.
//! The only `unsafe` outside the FMI layer lives here: calling a build of a kernel for wider
//! vectors after the CPU has reported them.
//!
//! Every build does the same fused multiply-adds (one rounding each, IEEE 754) in the same
//! order, so results are bit-identical on every CPU. Where the CPU has no FMA unit (x86-64
//! before AVX2) the portable build still rounds once per operation, through a slower software
//! `fma`.

pub mod affine;
pub mod step_matrices;
pub mod weighted;

/// Values per block of a padded state: one 512-bit or two 256-bit vectors.
pub const LANES: usize = 8;

/// One block of a padded state.
pub type Lanes = [f64; LANES];

/// Vector instructions a kernel may use, as reported by the CPU at run time.
///
/// 512-bit vectors are deliberately not used: 512-bit instructions slow the core down for
/// everything else it runs, the master included, so the AVX2 build is the faster one even on
/// AVX-512 machines (measurements: `docs/architecture.md`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Isa {
    /// Baseline SSE2 (or the target's portable code).
    Portable,
    /// 256-bit vectors with fused multiply-add (AVX2 + FMA).
    Avx2,
}

impl Isa {
    /// Every vector width a kernel is built for.
    pub const ALL: [Isa; 2] = [Isa::Portable, Isa::Avx2];

    /// Whether this CPU can run kernels built for `self`.
    pub fn is_available(self) -> bool {
        match self {
            Isa::Portable => true,
            Isa::Avx2 => Isa::detect() == Isa::Avx2,
        }
    }

    /// AVX2 with FMA where the CPU has both, else portable code.
    pub fn detect() -> Isa {
        #[cfg(target_arch = "x86_64")]
        {
            if std::arch::is_x86_feature_detected!("fma")
                && std::arch::is_x86_feature_detected!("avx2")
            {
                return Isa::Avx2;
            }
        }
        Isa::Portable
    }
}
