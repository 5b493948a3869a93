//! escooter: ride-vibration model of an electric kick-scooter (Cano-Moreno et al., 2021),
//! shipped as an FMI 2.0 FMU and an FMI 3.0 FMU, each with Co-Simulation and Model Exchange.
//!
//! Three layers, each using only the ones below it: `fmi2` (and `fmi3`) `-> model -> kernel`.
//!
//! - [`fmi2`]: the FMI 2.0 plumbing. The exported C functions, the one guard every call passes
//!   through, the state machine, and the variable table that drives modelDescription.xml,
//!   get/set by value reference, the documentation page and the GUID. All `unsafe` of the C
//!   ABI lives here and in [`fmi3`].
//! - [`fmi3`]: the same models through FMI 3.0 Co-Simulation and Model Exchange, sharing the
//!   version-neutral pieces of [`fmi2`] (variable table, value checks, FMU states and their
//!   bytes, logger, a model's Model Exchange side); the scooter's FMI 3.0 library is
//!   `units/escooter_fmi3`.
//! - [`model`]: the physics in pure Rust (no FFI, no `unsafe`): parameters and their limits,
//!   the linear dynamics per tyre contact mode, its exact discretisation, the ISO 8608 road,
//!   the ISO 2631-1 evaluation, and the step driver. It owns the state layout the kernels
//!   work on and the cache of step matrices.
//! - [`kernel`]: the hot loop over plain fixed-size arrays (a block lower triangular step on a
//!   padded state, linear outputs of it) in a portable and an AVX2 build with identical bits.
//!   It knows nothing of the model.
//!
//! [`fmi2`] is generic over a model ([`fmi2::slave::Slave`]): the scooter is the model of this
//! crate's own library (feature `scooter-abi`, on by default), and the unit FMUs of the
//! workspace (`units/drive_cycle`, `units/road_profile`) export theirs through the same
//! plumbing with [`export_fmi2!`]. [`packaging`] writes any of their archives.
#![warn(missing_docs)]

pub mod fmi2;
pub mod fmi3;
pub mod kernel;
pub mod model;
pub mod packaging;
