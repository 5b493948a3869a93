//! Numerical kernels of the hot loop: the discretised step matrices and their application.
//! The only `unsafe` outside the FMI layer lives here: calling the AVX2 build of the kernel
//! after the CPU has reported AVX2.

pub mod step_matrices;
