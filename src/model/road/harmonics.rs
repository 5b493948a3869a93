//! The pinned harmonic grid, the ISO 8608 amplitudes and the portable phase generator
//! (`docs/model.md#road`).

use std::f64::consts::{PI, TAU};

use rand_chacha::ChaCha20Rng;
use rand_core::{RngCore, SeedableRng};

use super::params::{AmplitudeConvention, RoadParams};
use super::Harmonic;

/// Relative tolerance at the band ends, so that `omega_min/dOmega` computed as `10.000000000000002`
/// still admits `i = 10` (the defaults must give exactly `i = 10..=3000`).
const GRID_TOLERANCE: f64 = 1e-9;

/// Largest admitted harmonic index; keeps the synthesized table (at least 8 nodes per period of
/// the highest harmonic, some 16 for the error tolerances) within `synthesis::MAX_NODES`.
pub(super) const MAX_HARMONIC_INDEX: u64 = 1 << 18;

/// `2^-53`, the spacing of the 53-bit uniform grid in [0, 1).
const TWO_POW_MINUS_53: f64 = 1.0 / (1u64 << 53) as f64;

/// Inclusive range `i_min..=i_max` of the indices with `omega_min <= i*d_omega <= omega_max`,
/// `None` if it is empty. Index 0 (a constant) is never part of the road.
pub(super) fn index_range(d_omega: f64, omega_min: f64, omega_max: f64) -> Option<(u64, u64)> {
    let lo = (omega_min / d_omega * (1.0 - GRID_TOLERANCE))
        .ceil()
        .max(1.0);
    let hi = (omega_max / d_omega * (1.0 + GRID_TOLERANCE)).floor();
    // Both are small non-negative integers here (validated against MAX_HARMONIC_INDEX).
    (lo <= hi).then_some((lo as u64, hi as u64))
}

/// Uniform phases in [0, 2*pi) from ChaCha20 seeded with `seed_from_u64`; the float conversion
/// is written out so it cannot change with the `rand` version.
pub(super) struct PhaseSource(ChaCha20Rng);

impl PhaseSource {
    pub(super) fn new(seed: u64) -> Self {
        Self(ChaCha20Rng::seed_from_u64(seed))
    }

    pub(super) fn next_phase(&mut self) -> f64 {
        let unit = (self.0.next_u64() >> 11) as f64 * TWO_POW_MINUS_53;
        unit * TAU
    }
}

/// Harmonic amplitude `A_i` for `Phi(omega)` under `convention`.
pub(super) fn amplitude(params: &RoadParams, omega: f64, d_omega: f64) -> f64 {
    let phi = params.phi0 * omega.powf(-params.waviness);
    match params.amplitude {
        AmplitudeConvention::Iso => (2.0 * phi * d_omega).sqrt(),
        AmplitudeConvention::Paper => (phi * d_omega / PI).sqrt(),
    }
}

/// All harmonics of validated, non-flat `params`, in increasing index, with the index of the
/// first one.
pub(super) fn generate(params: &RoadParams) -> (u64, Vec<Harmonic>) {
    let d_omega = params.d_omega();
    let Some((i_min, i_max)) = index_range(d_omega, params.omega_min, params.omega_max) else {
        return (1, Vec::new());
    };
    let mut phases = PhaseSource::new(params.seed);
    let harmonics = (i_min..=i_max)
        .map(|i| {
            // i*dOmega, not an accumulated sum: the grid is exact to one rounding.
            let omega = i as f64 * d_omega;
            Harmonic {
                omega,
                amplitude: amplitude(params, omega, d_omega),
                phase: phases.next_phase(),
            }
        })
        .collect();
    (i_min, harmonics)
}
