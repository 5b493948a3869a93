//! ISO 2631-1 verdicts from the weighted metrics (`docs/model.md#comfort`, `docs/model.md#health`):
//! total value, comfort category (Annex C), health index and the Annex B health guidance caution
//! zone. Pure functions.
//!
//! ISO gives health guidance for seated people; like the paper, the FMU applies it at the feet.

use super::limits::{self, Short};

/// Total vibration value `sqrt(awx^2 + awz^2)` with k = 1 on both axes (standing person).
pub fn total_value(awx_rms: f64, awz_rms: f64) -> f64 {
    // No overflow to guard against (accelerations), so not the slower `hypot`.
    (awx_rms * awx_rms + awz_rms * awz_rms).sqrt()
}

/// Lower edges [m/s^2] of the Annex C comfort bands 1..=5 (the bands overlap; the upper edges
/// 0.63, 1, 1.6, 2.5 are not needed when reporting the highest band reached).
pub const COMFORT_EDGES: [f64; 5] = [0.315, 0.5, 0.8, 1.25, 2.0];

/// Annex C comfort category 0..=5: the highest band whose lower edge `a_v` reaches (a value
/// exactly on an edge belongs to the higher band). NaN gives 0.
pub fn comfort_category(a_v: f64) -> i32 {
    COMFORT_EDGES.iter().filter(|&&e| a_v >= e).count() as i32
}

/// Annex C wording of a comfort category; out-of-range categories give `"invalid"`.
pub fn comfort_label(category: i32) -> &'static str {
    match category {
        0 => "not uncomfortable",
        1 => "a little uncomfortable",
        2 => "fairly uncomfortable",
        3 => "uncomfortable",
        4 => "very uncomfortable",
        5 => "extremely uncomfortable",
        _ => "invalid",
    }
}

/// Health index `max(awz, 1.4 * awx)` (clause 7: worst axis, k = 1.4 horizontally).
pub fn health_index(awx_rms: f64, awz_rms: f64) -> f64 {
    awz_rms.max(1.4 * awx_rms)
}

/// Eight hours [s], the reference exposure of the Annex B caution zone.
pub const EIGHT_HOURS: f64 = 8.0 * 3600.0;

/// Which Annex B equation scales the 8 h caution zone to the exposure duration.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum HealthEquation {
    /// Eq. B.1: `a_w * T^(1/2)` constant.
    B1 = 1,
    /// Eq. B.2: `a_w * T^(1/4)` constant.
    B2 = 2,
}

impl HealthEquation {
    /// The equation with FMI parameter code 1 (B.1) or 2 (B.2); `None` otherwise.
    pub fn from_code(code: i32) -> Option<Self> {
        match code {
            1 => Some(HealthEquation::B1),
            2 => Some(HealthEquation::B2),
            _ => None,
        }
    }

    /// The FMI parameter code (1 or 2).
    pub fn code(self) -> i32 {
        self as i32
    }
}

/// Annex B health guidance caution zone for 8 h, and the equation that scales it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HealthGuidance {
    /// Lower edge of the caution zone at 8 h [m/s^2] (0.45).
    pub lower_8h: f64,
    /// Upper edge of the caution zone at 8 h [m/s^2] (0.90).
    pub upper_8h: f64,
    /// Duration scaling (B.1 by default).
    pub equation: HealthEquation,
}

impl Default for HealthGuidance {
    fn default() -> Self {
        HealthGuidance {
            lower_8h: 0.45,
            upper_8h: 0.90,
            equation: HealthEquation::B1,
        }
    }
}

impl HealthGuidance {
    /// Caution zone `(lower, upper)` [m/s^2] for an exposure of `exposure_s` seconds:
    /// B.1 `[lo, hi] * sqrt(8 h / T)`, B.2 `[lo, hi] * (8 h / T)^(1/4)`.
    /// `T <= 0` (or NaN) gives `(inf, inf)`: no exposure yet, nothing is a risk.
    pub fn bounds(&self, exposure_s: f64) -> (f64, f64) {
        if exposure_s.is_nan() || exposure_s <= 0.0 {
            return (f64::INFINITY, f64::INFINITY);
        }
        let r = EIGHT_HOURS / exposure_s;
        let g = match self.equation {
            HealthEquation::B1 => r.sqrt(),
            HealthEquation::B2 => r.sqrt().sqrt(),
        };
        (self.lower_8h * g, self.upper_8h * g)
    }

    /// Zone of a health index: 0 below the caution zone, 1 inside `[lower, upper]`, 2 above.
    pub fn zone(&self, index: f64, exposure_s: f64) -> i32 {
        let (lo, hi) = self.bounds(exposure_s);
        zone(index, lo, hi)
    }

    /// Check that `0 < lower_8h <= upper_8h`, both finite.
    pub fn validate(&self) -> Result<(), String> {
        let (lo, hi) = (self.lower_8h, self.upper_8h);
        limits::HEALTH_LOWER_8H.check(lo)?;
        limits::HEALTH_UPPER_8H.check(hi)?;
        if lo <= hi {
            Ok(())
        } else {
            Err(format!(
                "health.lower_8h ({}) must not exceed health.upper_8h ({})",
                Short(lo),
                Short(hi)
            ))
        }
    }
}

/// Annex B caution zone in VDV terms [m/s^1.75].
pub const VDV_CAUTION: (f64, f64) = (8.5, 17.0);

/// Zone of a VDV: 0 below [`VDV_CAUTION`], 1 inside, 2 above.
pub fn vdv_zone(vdv: f64) -> i32 {
    zone(vdv, VDV_CAUTION.0, VDV_CAUTION.1)
}

/// 0 below `lo`, 1 in `[lo, hi]`, 2 above `hi` (NaN gives 0).
pub fn zone(x: f64, lo: f64, hi: f64) -> i32 {
    if x > hi {
        2
    } else if x >= lo {
        1
    } else {
        0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn total_and_health_index() {
        assert!((total_value(0.3, 0.4) - 0.5).abs() < 1e-15);
        assert_eq!(health_index(0.5, 0.6), 0.7);
        assert_eq!(health_index(0.1, 0.6), 0.6);
    }

    #[test]
    fn labels_and_codes() {
        assert_eq!(comfort_label(0), "not uncomfortable");
        assert_eq!(comfort_label(5), "extremely uncomfortable");
        assert_eq!(comfort_label(6), "invalid");
        assert_eq!(HealthEquation::from_code(2), Some(HealthEquation::B2));
        assert_eq!(HealthEquation::from_code(0), None);
        assert_eq!(HealthEquation::B1.code(), 1);
        assert!(HealthGuidance::default().validate().is_ok());
        let bad = HealthGuidance {
            lower_8h: 1.0,
            upper_8h: 0.5,
            ..Default::default()
        };
        assert!(bad.validate().is_err());
    }

    #[test]
    fn nan_is_lowest() {
        assert_eq!(comfort_category(f64::NAN), 0);
        assert_eq!(vdv_zone(f64::NAN), 0);
        assert_eq!(HealthGuidance::default().bounds(f64::NAN).0, f64::INFINITY);
    }
}
