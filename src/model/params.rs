//! Model parameters with their defaults (`docs/model.md#parameters`), and the quantities derived
//! from them.

use super::exposure::ExposureParams;
use super::iso2631::HealthGuidance;
use super::limits::{self, Limit, Short};
use super::road::RoadParams;

/// A point of the main body, in the frame of `docs/model.md#frame` (x forward, z up, origin midway
/// between the wheel centres).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Point {
    /// Longitudinal position [m].
    pub x: f64,
    /// Height [m].
    pub z: f64,
}

/// Every parameter of the model (`docs/model.md#parameters`), in SI units.
#[derive(Clone, Debug, PartialEq)]
pub struct Params {
    /// Scooter frame mass [kg] (default 10.741).
    pub frame_mass: f64,
    /// Rider mass [kg] (default 71).
    pub rider_mass: f64,
    /// Mass of each wheel [kg] (default 1).
    pub tire_mass: f64,
    /// Distance between the wheel centres [m] (default 1.083).
    pub wheelbase: f64,
    /// Longitudinal position of the main body's centre of gravity [m] (default 0.0198).
    pub x_cg: f64,
    /// Height of the main body's centre of gravity [m] (default 0.6726).
    pub z_cg: f64,
    /// Pitch inertia of the main body about its centre of gravity [kg m2] (default 17.2).
    pub i_pitch: f64,
    /// Steering column angle from vertical [rad] (default 15 deg).
    pub alpha0: f64,
    /// Tyre–road contact stiffness [N/m] (default 1.3e5).
    pub tire_k: f64,
    /// Tyre–road contact damping [N s/m] (default 100).
    pub tire_d: f64,
    /// Tyre outer radius [m] (default 0.125): the wheel centres' height above the road, the
    /// arm of the braking and accelerating forces (`docs/model.md#varying-speed`).
    pub tire_radius: f64,
    /// Whether a tyre may leave the road (force `max(0, F_c)`); false is the paper's linear model.
    pub tire_liftoff: bool,
    /// Front suspension stiffness [N/m] (default 2.4e5).
    pub suspension_k: f64,
    /// Front suspension damping ratio [1] (default 0.25, paper eq. 11).
    pub suspension_zeta: f64,
    /// Where the rider's feet stand (deck top).
    pub feet: Point,
    /// Seat point, for seated scooters.
    pub seat: Point,
    /// Handlebar grip.
    pub hands: Point,
    /// Gravitational acceleration [m/s2] (default 9.81).
    pub g: f64,
    /// Built-in ISO 8608 road.
    pub road: RoadParams,
    /// ISO 2631-1 Annex B health guidance zone bounds.
    pub health: HealthGuidance,
    /// Exposure duration for the health zone [s]; 0 means the elapsed ride time.
    pub health_exposure: f64,
    /// Daily riding time and the Directive 2002/44/EC action and limit values.
    pub exposure: ExposureParams,
    /// Fixed internal time step [s], aligned to absolute time (default 2 ms).
    pub step: f64,
    /// Period of Model Exchange's sample clock [s] (`docs/model.md#model-exchange`): 0 (the
    /// default) for the longest halving of `step` on which forward Euler is stable, else
    /// `step / 2^k` for `k` in 0..=10.
    pub sample_period: f64,
    /// Bound of the vehicle acceleration the rider feels [m/s2] (default 10, about 1 g): a
    /// faster speed change is felt at this bound and the rest taken as an unfelt jump
    /// (`docs/inputs.md#speed`).
    pub vehicle_a_max: f64,
}

impl Default for Params {
    fn default() -> Self {
        Params {
            frame_mass: 10.741,
            rider_mass: 71.0,
            tire_mass: 1.0,
            wheelbase: 1.083,
            x_cg: 0.0198,
            z_cg: 0.6726,
            i_pitch: 17.2,
            alpha0: 15f64.to_radians(),
            tire_k: 1.3e5,
            tire_d: 100.0,
            tire_radius: 0.125,
            tire_liftoff: true,
            suspension_k: 2.4e5,
            suspension_zeta: 0.25,
            feet: Point { x: 0.0, z: 0.025 },
            seat: Point { x: -0.25, z: 0.60 },
            hands: Point { x: 0.45, z: 1.194 },
            g: 9.81,
            road: RoadParams::default(),
            health: HealthGuidance::default(),
            health_exposure: 0.0,
            exposure: ExposureParams::default(),
            step: 2e-3,
            sample_period: 0.0,
            vehicle_a_max: 10.0,
        }
    }
}

impl Params {
    /// Main body mass `M = m_frame + m_rider` [kg].
    pub fn body_mass(&self) -> f64 {
        self.frame_mass + self.rider_mass
    }
    /// Rear axle to centre of gravity `L_b` [m].
    pub fn l_rear(&self) -> f64 {
        self.wheelbase / 2.0 + self.x_cg
    }
    /// Centre of gravity to the front suspension anchorage `L_f` [m].
    pub fn l_front(&self) -> f64 {
        self.wheelbase / 2.0 - self.x_cg
    }
    /// Front suspension damping `d_fs = 2 zeta sqrt(k_fs M / 2)` [N s/m] (paper eq. 11).
    pub fn suspension_d(&self) -> f64 {
        2.0 * self.suspension_zeta * (self.suspension_k * self.body_mass() / 2.0).sqrt()
    }
    /// Pitch moment about the road per unit vehicle acceleration, `M (z_cg + r) + 2 m_t r`
    /// [kg m]: every mass's inertial force times its height above the road.
    pub fn accel_moment(&self) -> f64 {
        let r = self.tire_radius;
        self.body_mass() * (self.z_cg + r) + 2.0 * self.tire_mass * r
    }
    /// Static tyre loads `(N0_front, N0_rear)` [N].
    pub fn preloads(&self) -> (f64, f64) {
        let (lb, lf) = (self.l_rear(), self.l_front());
        let weight = self.body_mass() * self.g;
        let wheel = self.tire_mass * self.g;
        (
            weight * lb / (lf + lb) + wheel,
            weight * lf / (lf + lb) + wheel,
        )
    }

    /// Every real parameter with its limit, in variable-table order.
    pub fn limited(&self) -> [(Limit, f64); 31] {
        [
            (limits::FRAME_MASS, self.frame_mass),
            (limits::RIDER_MASS, self.rider_mass),
            (limits::TIRE_MASS, self.tire_mass),
            (limits::WHEELBASE, self.wheelbase),
            (limits::X_CG, self.x_cg),
            (limits::Z_CG, self.z_cg),
            (limits::I_PITCH, self.i_pitch),
            (limits::ALPHA0, self.alpha0),
            (limits::TIRE_K, self.tire_k),
            (limits::TIRE_D, self.tire_d),
            (limits::TIRE_RADIUS, self.tire_radius),
            (limits::SUSPENSION_K, self.suspension_k),
            (limits::SUSPENSION_ZETA, self.suspension_zeta),
            (limits::FEET_X, self.feet.x),
            (limits::FEET_Z, self.feet.z),
            (limits::SEAT_X, self.seat.x),
            (limits::SEAT_Z, self.seat.z),
            (limits::HANDS_X, self.hands.x),
            (limits::HANDS_Z, self.hands.z),
            (limits::G, self.g),
            (limits::VEHICLE_A_MAX, self.vehicle_a_max),
            (limits::HEALTH_EXPOSURE, self.health_exposure),
            (limits::STEP, self.step),
            (limits::SAMPLE_PERIOD, self.sample_period),
            (limits::EXPOSURE_DAILY, self.exposure.daily),
            (limits::WBV_A8_ACTION, self.exposure.wbv_a8_action),
            (limits::WBV_A8_LIMIT, self.exposure.wbv_a8_limit),
            (limits::WBV_VDV_ACTION, self.exposure.wbv_vdv_action),
            (limits::WBV_VDV_LIMIT, self.exposure.wbv_vdv_limit),
            (limits::HAV_ACTION, self.exposure.hav_action),
            (limits::HAV_LIMIT, self.exposure.hav_limit),
        ]
    }

    /// Checks every parameter against its [`limits`] and their combinations; the message
    /// names the offending parameter.
    pub fn validate(&self) -> Result<(), String> {
        for (limit, value) in self.limited() {
            limit.check(value)?;
        }
        if self.x_cg.abs() >= self.wheelbase / 2.0 {
            return Err(format!(
                "body.x_cg = {} must lie between the axles (|x_cg| < wheelbase/2 = {})",
                Short(self.x_cg),
                Short(self.wheelbase / 2.0)
            ));
        }
        let periods = 1.0 / self.step;
        if (periods - periods.round()).abs() > 1e-6 {
            return Err(format!(
                "solver.step = {} s must divide 1 s (for the 1 s MTVV window)",
                Short(self.step)
            ));
        }
        if self.sample_period != 0.0 && halvings(self.step, self.sample_period).is_none() {
            return Err(format!(
                "solver.sample_period = {:.3e} s must be 0 or solver.step / 2^k (k = 0..10)",
                self.sample_period
            ));
        }
        self.road.validate()?;
        self.health.validate()?;
        self.exposure.validate()?;
        Ok(())
    }
}

/// The `k` in `period = step / 2^k`, if there is one up to 10.
pub fn halvings(step: f64, period: f64) -> Option<u32> {
    (0..=10).find(|&k| (step / f64::from(1u32 << k) - period).abs() <= 1e-9 * period)
}
