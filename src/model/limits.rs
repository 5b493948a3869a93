//! Allowed values of every parameter, defined once: the variable table declares them in
//! modelDescription.xml and checks them on every set, and [`super::Params::validate`] checks
//! them again for parameters given in code.

/// Allowed values of a scalar (always finite).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Range {
    /// Any finite value.
    Any,
    /// `>= 0`.
    NonNegative,
    /// `> 0`.
    Positive,
    /// `lo <= value <= hi`.
    Between(f64, f64),
}

impl Range {
    /// Whether `x` is finite and allowed.
    pub fn contains(self, x: f64) -> bool {
        x.is_finite()
            && match self {
                Range::Any => true,
                Range::NonNegative => x >= 0.0,
                Range::Positive => x > 0.0,
                Range::Between(lo, hi) => (lo..=hi).contains(&x),
            }
    }

    /// The smallest and largest allowed value, where there is one (`min`/`max` in
    /// modelDescription.xml; `> 0` is declared as `min = 0`).
    pub fn bounds(self) -> (Option<f64>, Option<f64>) {
        match self {
            Range::Any => (None, None),
            Range::NonNegative | Range::Positive => (Some(0.0), None),
            Range::Between(lo, hi) => (Some(lo), Some(hi)),
        }
    }

    /// What an allowed value is, for messages.
    pub fn wanted(self) -> String {
        match self {
            Range::Any => "a finite number".to_string(),
            Range::NonNegative => "a finite number >= 0".to_string(),
            Range::Positive => "a finite number > 0".to_string(),
            Range::Between(lo, hi) => format!("between {lo} and {hi}"),
        }
    }
}

/// A parameter's FMI name, allowed values, and the least value that is still physical.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Limit {
    /// Structured FMI name.
    pub name: &'static str,
    /// Allowed values, declared in modelDescription.xml and checked on every set.
    pub range: Range,
    /// Checked when the model is built only: a value below it is allowed alone (a master may
    /// set parameters in any order) but refused at initialisation.
    pub least: Option<f64>,
}

impl Limit {
    /// `Ok` if `x` is allowed, else a message naming the parameter.
    pub fn check(&self, x: f64) -> Result<(), String> {
        if self.range.contains(x) {
            Ok(())
        } else {
            Err(format!(
                "{} = {x} rejected: must be {}",
                self.name,
                self.range.wanted()
            ))
        }
    }

    /// `Ok` if `x` is at least [`Limit::least`], else a message naming the parameter.
    pub fn check_physical(&self, x: f64) -> Result<(), String> {
        match self.least {
            Some(min) if x < min => Err(format!(
                "{} = {x} is not physical: it must be at least {min}",
                self.name
            )),
            _ => Ok(()),
        }
    }
}

const fn limit(name: &'static str, range: Range) -> Limit {
    Limit {
        name,
        range,
        least: None,
    }
}

/// A limit whose values below `least` are refused when the model is built.
const fn physical(name: &'static str, range: Range, least: f64) -> Limit {
    Limit {
        name,
        range,
        least: Some(least),
    }
}

/// External road height [m].
pub const ROAD_HEIGHT: Limit = limit("road_height", Range::Any);
/// Forward speed [m/s]: the model rides forwards only.
pub const SPEED: Limit = limit("speed", Range::NonNegative);

// Masses, inertia and stiffnesses far below any scooter are not physical: refused when the
// model is built, they keep the mass and stiffness matrices well conditioned.
/// Scooter frame mass [kg].
pub const FRAME_MASS: Limit = physical("frame.mass", Range::Positive, 1e-3);
/// Rider mass [kg].
pub const RIDER_MASS: Limit = physical("rider.mass", Range::Positive, 1e-3);
/// Mass of each wheel [kg].
pub const TIRE_MASS: Limit = physical("tire.mass", Range::Positive, 1e-3);
/// Wheelbase [m].
pub const WHEELBASE: Limit = limit("geometry.wheelbase", Range::Positive);
/// Centre of gravity, longitudinal [m] (between the axles: checked with the wheelbase).
pub const X_CG: Limit = limit("body.x_cg", Range::Any);
/// Centre of gravity, height [m].
pub const Z_CG: Limit = limit("body.z_cg", Range::Any);
/// Pitch inertia [kg m2].
pub const I_PITCH: Limit = physical("body.I_pitch", Range::Positive, 1e-6);
/// Steering column angle [rad]: below 90 deg from vertical, with a margin.
pub const ALPHA0: Limit = limit("fork.alpha0", Range::Between(-1.5, 1.5));
/// Tyre stiffness [N/m].
pub const TIRE_K: Limit = physical("tire.k", Range::Positive, 1.0);
/// Tyre damping [N s/m].
pub const TIRE_D: Limit = limit("tire.d", Range::NonNegative);
/// Tyre outer radius [m].
pub const TIRE_RADIUS: Limit = limit("tire.radius", Range::Positive);
/// Front suspension stiffness [N/m]: without a front spring the body would pivot freely about
/// the rear axle.
pub const SUSPENSION_K: Limit = physical("suspension.k", Range::NonNegative, 1.0);
/// Front suspension damping ratio [1].
pub const SUSPENSION_ZETA: Limit = limit("suspension.zeta", Range::NonNegative);
/// Feet point, longitudinal [m].
pub const FEET_X: Limit = limit("feet.x", Range::Any);
/// Feet point, height [m].
pub const FEET_Z: Limit = limit("feet.z", Range::Any);
/// Seat point, longitudinal [m].
pub const SEAT_X: Limit = limit("seat.x", Range::Any);
/// Seat point, height [m].
pub const SEAT_Z: Limit = limit("seat.z", Range::Any);
/// Handlebar point, longitudinal [m].
pub const HANDS_X: Limit = limit("hands.x", Range::Any);
/// Handlebar point, height [m].
pub const HANDS_Z: Limit = limit("hands.z", Range::Any);
/// Gravitational acceleration [m/s2].
pub const G: Limit = limit("g", Range::NonNegative);
/// Road PSD level [m3].
pub const ROAD_PHI0: Limit = limit("road.phi0", Range::NonNegative);
/// Road seed.
pub const ROAD_SEED: Limit = limit("road.seed", Range::NonNegative);
/// Road amplitude convention code.
pub const ROAD_AMPLITUDE: Limit = limit("road.amplitude", Range::Between(1.0, 2.0));
/// Road period [m].
pub const ROAD_LENGTH: Limit = limit("road.length", Range::Positive);
/// Lowest road frequency [rad/m].
pub const ROAD_OMEGA_MIN: Limit = limit("road.omega_min", Range::Positive);
/// Highest road frequency [rad/m].
pub const ROAD_OMEGA_MAX: Limit = limit("road.omega_max", Range::Positive);
/// Road waviness [1].
pub const ROAD_WAVINESS: Limit = limit("road.waviness", Range::Any);
/// Health exposure [s].
pub const HEALTH_EXPOSURE: Limit = limit("health.exposure", Range::NonNegative);
/// Lower 8 h caution bound [m/s2].
pub const HEALTH_LOWER_8H: Limit = limit("health.lower_8h", Range::Positive);
/// Upper 8 h caution bound [m/s2].
pub const HEALTH_UPPER_8H: Limit = limit("health.upper_8h", Range::Positive);
/// Health equation code.
pub const HEALTH_EQUATION: Limit = limit("health.equation", Range::Between(1.0, 2.0));
/// Internal step [s] (it must also divide 1 s: checked by `Params::validate`).
pub const STEP: Limit = limit("solver.step", Range::Between(1e-5, 0.01));
/// Period of Model Exchange's sample clock [s] (0: automatic; else a halving of the internal
/// step: checked by `Params::validate`).
pub const SAMPLE_PERIOD: Limit = limit("solver.sample_period", Range::Between(0.0, 0.01));
/// Daily riding time [s].
pub const EXPOSURE_DAILY: Limit = limit("exposure.daily", Range::NonNegative);
/// Whole-body A(8) action value [m/s2].
pub const WBV_A8_ACTION: Limit = limit("exposure.wbv_a8_action", Range::Positive);
/// Whole-body A(8) limit value [m/s2].
pub const WBV_A8_LIMIT: Limit = limit("exposure.wbv_a8_limit", Range::Positive);
/// Whole-body VDV action value [m/s^1.75].
pub const WBV_VDV_ACTION: Limit = limit("exposure.wbv_vdv_action", Range::Positive);
/// Whole-body VDV limit value [m/s^1.75].
pub const WBV_VDV_LIMIT: Limit = limit("exposure.wbv_vdv_limit", Range::Positive);
/// Hand-arm A(8) action value [m/s2].
pub const HAV_ACTION: Limit = limit("exposure.hav_action", Range::Positive);
/// Hand-arm A(8) limit value [m/s2].
pub const HAV_LIMIT: Limit = limit("exposure.hav_limit", Range::Positive);
