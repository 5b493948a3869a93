//! escooter: ride-vibration model of an electric kick-scooter (Cano-Moreno et al., 2021),
//! shipped as an FMI 2.0 Co-Simulation FMU.
//!
//! [`model`] is the physics in pure Rust (no FFI, no `unsafe`); [`fmi2`] is the thin FMI 2.0
//! plumbing that exposes it through the C ABI.
#![warn(missing_docs)]

pub mod fmi2;
pub mod kernel;
pub mod model;
