//! Parameters of the built-in road (`docs/model.md#road`) and their validation.

use std::f64::consts::PI;

use super::harmonics::{index_range, MAX_HARMONIC_INDEX};
use crate::model::limits::{self, Short};

/// Amplitude convention of `docs/model.md#road-amplitude` (FMI Integer values pinned: 1 = Iso, 2 =
/// Paper).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum AmplitudeConvention {
    /// `A_i = sqrt(2*Phi(Omega_i)*dOmega)`: the one-sided PSD of the profile is `Phi`.
    Iso = 1,
    /// `A_i = sqrt(Phi(Omega_i)*dOmega/pi)`, the paper's eq. 18 as printed (smaller by
    /// `sqrt(2*pi)`).
    Paper = 2,
}

impl AmplitudeConvention {
    /// The convention for an FMI `road.amplitude` code, `None` for an unknown code.
    pub fn from_code(code: i32) -> Option<Self> {
        match code {
            1 => Some(Self::Iso),
            2 => Some(Self::Paper),
            _ => None,
        }
    }

    /// The pinned FMI `road.amplitude` code of this convention.
    pub fn code(self) -> i32 {
        self as i32
    }
}

/// Parameters of the built-in ISO 8608 road, the `road.*` FMU parameters.
#[derive(Clone, Debug, PartialEq)]
pub struct RoadParams {
    /// PSD `Phi(Omega0)` at `Omega0 = 1 rad/m` [m^3]; 0 means a flat road.
    pub phi0: f64,
    /// Seed of the phase generator.
    pub seed: u64,
    /// Amplitude convention.
    pub amplitude: AmplitudeConvention,
    /// Period of the road [m]; sets the harmonic spacing `dOmega = 2*pi/length`.
    pub length: f64,
    /// Lowest angular spatial frequency [rad/m] (inclusive).
    pub omega_min: f64,
    /// Highest angular spatial frequency [rad/m] (inclusive).
    pub omega_max: f64,
    /// Waviness exponent `w` of `Phi(Omega) = phi0*(Omega/Omega0)^-w` [1].
    pub waviness: f64,
}

impl Default for RoadParams {
    /// Defaults (`docs/model.md#road`): an AB road (`phi0 = 2e-6`), seed 1, ISO amplitudes, 1 km
    /// period,
    /// `0.02*pi..=6*pi` rad/m, waviness 2.
    fn default() -> Self {
        Self {
            phi0: 2e-6,
            seed: 1,
            amplitude: AmplitudeConvention::Iso,
            length: 1000.0,
            omega_min: 0.02 * PI,
            omega_max: 6.0 * PI,
            waviness: 2.0,
        }
    }
}

impl RoadParams {
    /// Checks the parameters; the error names the offending `road.*` variable.
    pub fn validate(&self) -> Result<(), String> {
        for (limit, value) in [
            (limits::ROAD_PHI0, self.phi0),
            (limits::ROAD_LENGTH, self.length),
            (limits::ROAD_OMEGA_MIN, self.omega_min),
            (limits::ROAD_OMEGA_MAX, self.omega_max),
            (limits::ROAD_WAVINESS, self.waviness),
        ] {
            limit.check(value)?;
        }
        if self.omega_min > self.omega_max {
            return Err(format!(
                "road.omega_min ({}) must not exceed road.omega_max ({})",
                Short(self.omega_min),
                Short(self.omega_max)
            ));
        }
        if self.phi0 == 0.0 {
            // Flat road: the grid is never built, so its size does not matter.
            return Ok(());
        }
        let d_omega = self.d_omega();
        if self.omega_max / d_omega > MAX_HARMONIC_INDEX as f64 {
            return Err(format!(
                "road.length*road.omega_max/(2*pi) = {} exceeds {MAX_HARMONIC_INDEX} (too many \
                 harmonics): shorten road.length or lower road.omega_max",
                Short(self.omega_max / d_omega)
            ));
        }
        if index_range(d_omega, self.omega_min, self.omega_max).is_none() {
            return Err(format!(
                "no harmonic (spacing 2 pi/road.length = {} rad/m) in [road.omega_min, \
                 road.omega_max] = [{}, {}] rad/m: widen the band",
                Short(d_omega),
                Short(self.omega_min),
                Short(self.omega_max)
            ));
        }
        Ok(())
    }

    /// Harmonic spacing `dOmega = 2*pi/length` [rad/m].
    pub fn d_omega(&self) -> f64 {
        2.0 * PI / self.length
    }
}
