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
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Isa {
    /// Baseline SSE2 (or the target's portable code).
    Portable,
    /// 256-bit vectors with fused multiply-add (AVX2 + FMA).
    Avx2,
    /// 512-bit vectors with fused multiply-add (AVX-512F + FMA).
    Avx512,
}

impl Isa {
    /// The widest vectors this CPU offers.
    pub fn detect() -> Isa {
        #[cfg(target_arch = "x86_64")]
        {
            if !std::arch::is_x86_feature_detected!("fma") {
                return Isa::Portable;
            }
            if std::arch::is_x86_feature_detected!("avx512f") {
                return Isa::Avx512;
            }
            if std::arch::is_x86_feature_detected!("avx2") {
                return Isa::Avx2;
            }
        }
        Isa::Portable
    }
}
