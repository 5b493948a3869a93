//! Allowed values of every input and parameter, defined once: the variable table declares them
//! as `min`/`max` in modelDescription.xml (both archives) and checks them on every set, and
//! [`super::Params::validate`] checks them again for parameters given in code. The bounds are
//! generous for an e-scooter with a standing rider; outside them the model is not meant to be
//! used, and values there are refused rather than ridden on (`docs/inputs.md#ranges`).

use std::fmt;

/// Allowed values of a scalar (always finite).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Range {
    /// Any finite value (outputs and calculated parameters only).
    Any,
    /// `lo <= value <= hi`.
    Between(f64, f64),
}

impl Range {
    /// Whether `x` is finite and allowed.
    pub fn contains(self, x: f64) -> bool {
        x.is_finite()
            && match self {
                Range::Any => true,
                Range::Between(lo, hi) => (lo..=hi).contains(&x),
            }
    }

    /// The smallest and largest allowed value, where there is one (`min`/`max` in
    /// modelDescription.xml).
    pub fn bounds(self) -> (Option<f64>, Option<f64>) {
        match self {
            Range::Any => (None, None),
            Range::Between(lo, hi) => (Some(lo), Some(hi)),
        }
    }

    /// What an allowed value is, for messages.
    pub fn wanted(self) -> String {
        match self {
            Range::Any => "a finite number".to_string(),
            Range::Between(lo, hi) => format!("in [{}, {}]", Short(lo), Short(hi)),
        }
    }

    /// `Ok` if `x` is allowed, else a short message naming `name`.
    pub fn check(self, name: &str, x: f64) -> Result<(), String> {
        if self.contains(x) {
            Ok(())
        } else {
            Err(format!(
                "{name} = {} refused: must be {}",
                Short(x),
                self.wanted()
            ))
        }
    }
}

/// A number for a message, in at most 11 characters: as written when that is short, else
/// with four significant digits (`694.4`, `1.000e300`, `-1.000e-300`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Short(pub f64);

impl fmt::Display for Short {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let x = self.0;
        let plain = x.to_string();
        if plain.len() <= 10 {
            return f.write_str(&plain);
        }
        let a = x.abs();
        if !(1e-3..1e6).contains(&a) {
            return write!(f, "{x:.3e}");
        }
        let decimals = (3 - a.log10().floor() as i32).max(0) as usize;
        let fixed = format!("{x:.decimals$}");
        let fixed = if fixed.contains('.') {
            fixed.trim_end_matches('0').trim_end_matches('.')
        } else {
            &fixed
        };
        f.write_str(fixed)
    }
}

/// A parameter's or input's FMI name and allowed values.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Limit {
    /// Structured FMI name.
    pub name: &'static str,
    /// Allowed values, declared in modelDescription.xml and checked on every set.
    pub range: Range,
}

impl Limit {
    /// `Ok` if `x` is allowed, else a message naming the variable.
    pub fn check(&self, x: f64) -> Result<(), String> {
        self.range.check(self.name, x)
    }

    /// The smallest allowed value.
    pub const fn min(&self) -> f64 {
        match self.range {
            Range::Between(lo, _) => lo,
            Range::Any => f64::NEG_INFINITY,
        }
    }

    /// The largest allowed value.
    pub const fn max(&self) -> f64 {
        match self.range {
            Range::Between(_, hi) => hi,
            Range::Any => f64::INFINITY,
        }
    }
}

const fn between(name: &'static str, lo: f64, hi: f64) -> Limit {
    Limit {
        name,
        range: Range::Between(lo, hi),
    }
}

// Inputs. A road fed from a measured profile is its height relative to the start (subtract
// the start's altitude): the model has no slope, only the rise and fall under the wheels.
/// External road height [m].
pub const ROAD_HEIGHT: Limit = between("road_height", -10.0, 10.0);
/// Forward speed [m/s]: forwards only, up to 144 km/h.
pub const SPEED: Limit = between("speed", 0.0, 40.0);
/// Derivative of `road_height` given with it [m/s].
pub const ROAD_HEIGHT_RATE: Limit = between("derivative of road_height", -100.0, 100.0);
/// Derivative of `speed` given with it [m/s2]: about 10 g.
pub const SPEED_RATE: Limit = between("derivative of speed", -100.0, 100.0);

// Parameters. The lower bounds of masses, inertia and stiffnesses keep the mass and
// stiffness matrices well conditioned; every bound keeps the fastest mode resolvable by the
// matrix exponential at the longest internal step.
/// Scooter frame mass [kg].
pub const FRAME_MASS: Limit = between("frame.mass", 0.1, 500.0);
/// Rider mass [kg].
pub const RIDER_MASS: Limit = between("rider.mass", 0.1, 500.0);
/// Mass of each wheel [kg].
pub const TIRE_MASS: Limit = between("tire.mass", 0.01, 50.0);
/// Wheelbase [m].
pub const WHEELBASE: Limit = between("geometry.wheelbase", 0.2, 5.0);
/// Centre of gravity, longitudinal [m] (between the axles: checked with the wheelbase).
pub const X_CG: Limit = between("body.x_cg", -2.5, 2.5);
/// Centre of gravity, height [m].
pub const Z_CG: Limit = between("body.z_cg", -1.0, 3.0);
/// Pitch inertia [kg m2].
pub const I_PITCH: Limit = between("body.I_pitch", 1e-3, 1e4);
/// Steering column angle [rad]: below 90 deg from vertical, with a margin.
pub const ALPHA0: Limit = between("fork.alpha0", -1.5, 1.5);
/// Tyre stiffness [N/m].
pub const TIRE_K: Limit = between("tire.k", 10.0, 1e8);
/// Tyre damping [N s/m].
pub const TIRE_D: Limit = between("tire.d", 0.0, 1e5);
/// Tyre outer radius [m].
pub const TIRE_RADIUS: Limit = between("tire.radius", 0.01, 1.0);
/// Front suspension stiffness [N/m]: without a front spring the body would pivot freely about
/// the rear axle.
pub const SUSPENSION_K: Limit = between("suspension.k", 1.0, 1e8);
/// Front suspension damping ratio [1].
pub const SUSPENSION_ZETA: Limit = between("suspension.zeta", 0.0, 10.0);
/// Feet point, longitudinal [m].
pub const FEET_X: Limit = between("feet.x", -5.0, 5.0);
/// Feet point, height [m].
pub const FEET_Z: Limit = between("feet.z", -5.0, 5.0);
/// Seat point, longitudinal [m].
pub const SEAT_X: Limit = between("seat.x", -5.0, 5.0);
/// Seat point, height [m].
pub const SEAT_Z: Limit = between("seat.z", -5.0, 5.0);
/// Handlebar point, longitudinal [m].
pub const HANDS_X: Limit = between("hands.x", -5.0, 5.0);
/// Handlebar point, height [m].
pub const HANDS_Z: Limit = between("hands.z", -5.0, 5.0);
/// Gravitational acceleration [m/s2].
pub const G: Limit = between("g", 0.0, 50.0);
/// Bound of the felt vehicle acceleration [m/s2] (`docs/inputs.md#speed`).
pub const VEHICLE_A_MAX: Limit = between("vehicle.a_max", 0.1, 100.0);
/// Road PSD level [m3] (ISO 8608 class H ends at 0.033).
pub const ROAD_PHI0: Limit = between("road.phi0", 0.0, 0.1);
/// Road seed.
pub const ROAD_SEED: Limit = between("road.seed", 0.0, 2_147_483_647.0);
/// Road amplitude convention code.
pub const ROAD_AMPLITUDE: Limit = between("road.amplitude", 1.0, 2.0);
/// Road period [m].
pub const ROAD_LENGTH: Limit = between("road.length", 0.01, 1e9);
/// Lowest road frequency [rad/m].
pub const ROAD_OMEGA_MIN: Limit = between("road.omega_min", 1e-6, 1e3);
/// Highest road frequency [rad/m].
pub const ROAD_OMEGA_MAX: Limit = between("road.omega_max", 1e-6, 1e3);
/// Road waviness [1].
pub const ROAD_WAVINESS: Limit = between("road.waviness", 0.0, 10.0);
/// Health exposure [s] (0: the ride's own length).
pub const HEALTH_EXPOSURE: Limit = between("health.exposure", 0.0, 1e6);
/// Lower 8 h caution bound [m/s2].
pub const HEALTH_LOWER_8H: Limit = between("health.lower_8h", 1e-3, 100.0);
/// Upper 8 h caution bound [m/s2].
pub const HEALTH_UPPER_8H: Limit = between("health.upper_8h", 1e-3, 100.0);
/// Health equation code.
pub const HEALTH_EQUATION: Limit = between("health.equation", 1.0, 2.0);
/// Internal step [s] (it must also divide 1 s: checked by `Params::validate`).
pub const STEP: Limit = between("solver.step", 1e-5, 0.01);
/// Period of Model Exchange's sample clock [s] (0: automatic; else a halving of the internal
/// step: checked by `Params::validate`).
pub const SAMPLE_PERIOD: Limit = between("solver.sample_period", 0.0, 0.01);
/// Daily riding time [s]: at most a day.
pub const EXPOSURE_DAILY: Limit = between("exposure.daily", 0.0, 86_400.0);
/// Whole-body A(8) action value [m/s2].
pub const WBV_A8_ACTION: Limit = between("exposure.wbv_a8_action", 1e-3, 1e3);
/// Whole-body A(8) limit value [m/s2].
pub const WBV_A8_LIMIT: Limit = between("exposure.wbv_a8_limit", 1e-3, 1e3);
/// Whole-body VDV action value [m/s^1.75].
pub const WBV_VDV_ACTION: Limit = between("exposure.wbv_vdv_action", 1e-3, 1e3);
/// Whole-body VDV limit value [m/s^1.75].
pub const WBV_VDV_LIMIT: Limit = between("exposure.wbv_vdv_limit", 1e-3, 1e3);
/// Hand-arm A(8) action value [m/s2].
pub const HAV_ACTION: Limit = between("exposure.hav_action", 1e-3, 1e3);
/// Hand-arm A(8) limit value [m/s2].
pub const HAV_LIMIT: Limit = between("exposure.hav_limit", 1e-3, 1e3);

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_in_messages_are_short() {
        assert_eq!(Short(0.0).to_string(), "0");
        assert_eq!(Short(40.0).to_string(), "40");
        assert_eq!(Short(0.0198).to_string(), "0.0198");
        assert_eq!(Short(-1e-300).to_string(), "-1.000e-300");
        assert_eq!(Short(1e300).to_string(), "1.000e300");
        assert_eq!(Short(f64::NAN).to_string(), "NaN");
        assert_eq!(Short(694.0000000000001).to_string(), "694");
        assert_eq!(Short(-694.4444444).to_string(), "-694.4");
        assert_eq!(Short(1.0000000000000002).to_string(), "1");
        assert_eq!(Short(0.0012345678).to_string(), "0.001235");
        assert_eq!(Short(2_147_483_647.0).to_string(), "2147483647");
        let m = SPEED.check(-1e-300).unwrap_err();
        assert_eq!(m, "speed = -1.000e-300 refused: must be in [0, 40]");
    }
}
