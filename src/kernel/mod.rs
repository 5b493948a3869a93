//! Numerical kernels of the hot loop: the discretised step matrices, the weighted outputs, and
//! the choice of vector width. The only `unsafe` outside the FMI layer lives here: calling a
//! build of a kernel for wider vectors after the CPU has reported them.
//!
//! Every build does the same fused multiply-adds (one rounding each, IEEE 754) in the same
//! order, so results are bit-identical on every CPU. Where the CPU has no FMA unit (x86-64
//! before AVX2) the portable build still rounds once per operation, through a slower software
//! `fma`.

pub mod step_matrices;
pub mod weighted;

/// Vector instructions a kernel may use, as reported by the CPU at run time.
///
/// 512-bit vectors are deliberately not used: on the AVX-512 machine this project is measured
/// on, the AVX2 build made the whole ride 11 % faster (22,000x against 19,800x real time) and
/// the fmpy loop with 1 ms steps gained 13 % over a null FMU instead of 20 %, because 512-bit
/// instructions slow the core down for everything else it runs, the master included.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Isa {
    /// Baseline SSE2 (or the target's portable code).
    Portable,
    /// 256-bit vectors with fused multiply-add (AVX2 + FMA).
    Avx2,
}

impl Isa {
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
