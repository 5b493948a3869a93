//! The one table of FMI variables: it drives modelDescription.xml, get/set by value
//! reference and the documentation page.

use crate::model::continuous::{ACCEL_FILTER, INT2, INT4, STATES};
use crate::model::iso2631::HealthEquation;
use crate::model::limits::{self, Range};
use crate::model::outputs::Part;
use crate::model::road::AmplitudeConvention;
use crate::model::{Inputs, Outputs, Params};

pub use super::value::{Kind, Value};

/// How a variable is read or written, which fixes its causality.
#[derive(Clone, Copy)]
pub enum Access {
    /// A fixed parameter, set before initialisation.
    Parameter {
        /// Reads the value.
        get: fn(&Params) -> Value,
        /// Writes a value that passed the range check.
        set: fn(&mut Params, Value),
    },
    /// A parameter computed from the others.
    Calculated(fn(&Params) -> Value),
    /// A continuous input.
    Input {
        /// Reads the value.
        get: fn(&Inputs) -> f64,
        /// Writes the value.
        set: fn(&mut Inputs, f64),
    },
    /// An output, in the part of [`Outputs`] that computes it, with the value references of
    /// the inputs it depends on directly (without stepping; ModelStructure/Outputs).
    Output(Part, fn(&Outputs) -> Value, &'static [u32]),
    /// A continuous state of Model Exchange that is no output, by its index in
    /// [`crate::model::continuous::states`].
    State(usize),
    /// The time derivative of the continuous state with this index.
    Derivative(usize),
    /// The event indicator of Model Exchange with this index
    /// ([`crate::model::continuous::indicators`]).
    EventIndicator(usize),
}

/// One row of the table.
#[derive(Clone, Copy)]
pub struct Variable {
    /// Structured FMI name.
    pub name: &'static str,
    /// Value reference (stable across versions).
    pub vr: u32,
    /// Base type.
    pub kind: Kind,
    /// Read/write access, which fixes the causality.
    pub access: Access,
    /// Unit (declared in UnitDefinitions), if any.
    pub unit: Option<&'static str>,
    /// Display unit, if any.
    pub display_unit: Option<&'static str>,
    /// Allowed values.
    pub range: Range,
    /// One-line description.
    pub description: &'static str,
}

impl Variable {
    /// FMI causality attribute.
    pub fn causality(&self) -> &'static str {
        match self.access {
            Access::Parameter { .. } => "parameter",
            Access::Calculated(_) => "calculatedParameter",
            Access::Input { .. } => "input",
            Access::Output(..) => "output",
            Access::State(_) | Access::Derivative(_) | Access::EventIndicator(_) => "local",
        }
    }
    /// FMI variability attribute.
    pub fn variability(&self) -> &'static str {
        match (self.access, self.kind) {
            (Access::Parameter { .. } | Access::Calculated(_), _) => "fixed",
            (_, Kind::Real) => "continuous",
            _ => "discrete",
        }
    }
    /// FMI initial attribute (None where the standard forbids it, i.e. inputs).
    pub fn initial(&self) -> Option<&'static str> {
        match self.access {
            Access::Parameter { .. } => Some("exact"),
            Access::Calculated(_) | Access::Output(..) => Some("calculated"),
            Access::State(_) | Access::Derivative(_) | Access::EventIndicator(_) => {
                Some("calculated")
            }
            Access::Input { .. } => None,
        }
    }
    /// Start value: parameters and inputs only (calculated variables have none).
    pub fn start(&self) -> Option<Value> {
        let (params, inputs) = (Params::default(), default_inputs());
        match self.access {
            Access::Parameter { get, .. } => Some(get(&params)),
            Access::Input { get, .. } => Some(Value::Real(get(&inputs))),
            _ => None,
        }
    }
    /// Checks a value against the variable's type and range.
    pub fn check(&self, value: Value) -> Result<(), String> {
        let x = match value {
            Value::Real(x) => x,
            Value::Integer(i) => i as f64,
            Value::Boolean(_) => return Ok(()),
        };
        self.range.check(self.name, x)
    }
}

/// Inputs at instantiation: flat external road, 20 km/h.
pub fn default_inputs() -> Inputs {
    Inputs {
        speed: 20.0 / 3.6,
        ..Inputs::default()
    }
}

fn real(v: Value) -> f64 {
    match v {
        Value::Real(x) => x,
        Value::Integer(i) => i as f64,
        Value::Boolean(b) => b as i32 as f64,
    }
}
fn int(v: Value) -> i32 {
    match v {
        Value::Integer(i) => i,
        Value::Real(x) => x as i32,
        Value::Boolean(b) => b as i32,
    }
}
fn boolean(v: Value) -> bool {
    matches!(v, Value::Boolean(true))
}

macro_rules! param_real {
    ($limit:expr, $vr:literal, $unit:expr, $disp:expr, $field:ident $(. $sub:ident)*, $desc:literal) => {
        Variable {
            name: $limit.name,
            vr: $vr,
            kind: Kind::Real,
            access: Access::Parameter {
                get: |p| Value::Real(p.$field$(.$sub)*),
                set: |p, v| p.$field$(.$sub)* = real(v),
            },
            unit: $unit,
            display_unit: $disp,
            range: $limit.range,
            description: $desc,
        }
    };
}

macro_rules! output {
    ($part:ident, [$($input:ident),*], $name:literal, $vr:literal, $kind:ident, $unit:expr, |$o:ident| $get:expr, $desc:literal) => {
        Variable {
            name: $name,
            vr: $vr,
            kind: Kind::$kind,
            access: Access::Output(Part::$part, |$o| Value::$kind($get), &[$($input),*]),
            unit: $unit,
            display_unit: None,
            range: Range::Any,
            description: $desc,
        }
    };
}

macro_rules! state {
    ($name:literal, $vr:literal, $index:expr, $unit:literal, $desc:literal) => {
        Variable {
            name: $name,
            vr: $vr,
            kind: Kind::Real,
            access: Access::State($index),
            unit: Some($unit),
            display_unit: None,
            range: Range::Any,
            description: concat!($desc, " (a continuous state of Model Exchange)"),
        }
    };
}

macro_rules! indicator {
    ($name:literal, $vr:literal, $index:expr, $desc:literal) => {
        Variable {
            name: $name,
            vr: $vr,
            kind: Kind::Real,
            access: Access::EventIndicator($index),
            unit: Some("N"),
            display_unit: None,
            range: Range::Any,
            description: $desc,
        }
    };
}

macro_rules! derivative {
    ($of:literal, $index:expr, $unit:literal) => {
        Variable {
            name: concat!("der(", $of, ")"),
            vr: 700 + $index as u32,
            kind: Kind::Real,
            access: Access::Derivative($index),
            unit: Some($unit),
            display_unit: None,
            range: Range::Any,
            description: concat!("Time derivative of ", $of),
        }
    };
}

/// Value reference of the input `road_height`.
pub const ROAD_HEIGHT_VR: u32 = 1;
/// Value reference of the input `speed`.
pub const SPEED_VR: u32 = 2;

const M: Option<&str> = Some("m");
const MS2: Option<&str> = Some("m/s2");
const N: Option<&str> = Some("N");
const NONE: Option<&str> = None;

/// Every variable, in modelDescription order (inputs, parameters, calculated parameters,
/// outputs, the continuous states that are no outputs, the event indicators, the state
/// derivatives).
pub static VARIABLES: &[Variable] = &[
    Variable {
        name: limits::ROAD_HEIGHT.name,
        vr: ROAD_HEIGHT_VR,
        kind: Kind::Real,
        access: Access::Input {
            get: |i| i.road_height,
            set: |i, v| i.road_height = v,
        },
        unit: M,
        display_unit: None,
        range: limits::ROAD_HEIGHT.range,
        description: "External road elevation under the front wheel, added to the built-in road",
    },
    Variable {
        name: limits::SPEED.name,
        vr: SPEED_VR,
        kind: Kind::Real,
        access: Access::Input {
            get: |i| i.speed,
            set: |i, v| i.speed = v,
        },
        unit: Some("m/s"),
        display_unit: Some("km/h"),
        range: limits::SPEED.range,
        description: "Forward speed",
    },
    param_real!(limits::FRAME_MASS, 100, Some("kg"), NONE, frame_mass, "Scooter frame mass"),
    param_real!(limits::RIDER_MASS, 101, Some("kg"), NONE, rider_mass, "Standing rider mass (rigid with the frame)"),
    param_real!(limits::TIRE_MASS, 102, Some("kg"), NONE, tire_mass, "Mass of each wheel (point mass)"),
    param_real!(limits::WHEELBASE, 103, M, NONE, wheelbase, "Distance between the wheel centres"),
    param_real!(limits::X_CG, 104, M, NONE, x_cg, "Longitudinal position of the main body's centre of gravity (x forward, origin midway between the wheels)"),
    param_real!(limits::Z_CG, 105, M, NONE, z_cg, "Height of the main body's centre of gravity"),
    param_real!(limits::I_PITCH, 106, Some("kg.m2"), NONE, i_pitch, "Pitch inertia of frame + rider about their common centre of gravity (project estimate)"),
    param_real!(limits::ALPHA0, 107, Some("rad"), Some("deg"), alpha0, "Steering column angle from vertical (project estimate)"),
    param_real!(limits::TIRE_K, 108, Some("N/m"), NONE, tire_k, "Tyre-road contact stiffness"),
    param_real!(limits::TIRE_D, 109, Some("N.s/m"), NONE, tire_d, "Tyre-road contact damping"),
    param_real!(limits::TIRE_RADIUS, 140, M, NONE, tire_radius, "Tyre outer radius: wheel centre height above the road, arm of braking and accelerating forces (pneumatic tyre of the paper, 25 cm diameter)"),
    param_real!(limits::VEHICLE_A_MAX, 141, MS2, NONE, vehicle_a_max, "Bound of the vehicle acceleration the rider feels: a faster change of speed is felt at this bound, the rest taken as an unfelt jump (logged as a warning)"),
    Variable {
        name: "tire.liftoff",
        vr: 110,
        kind: Kind::Boolean,
        access: Access::Parameter {
            get: |p| Value::Boolean(p.tire_liftoff),
            set: |p, v| p.tire_liftoff = boolean(v),
        },
        unit: None,
        display_unit: None,
        range: Range::Any,
        description: "Tyres may leave the road (force max(0, F_c)); false = the paper's linear model",
    },
    param_real!(limits::SUSPENSION_K, 111, Some("N/m"), NONE, suspension_k, "Front suspension stiffness"),
    param_real!(limits::SUSPENSION_ZETA, 112, Some("1"), NONE, suspension_zeta, "Front suspension damping ratio (paper eq. 11)"),
    param_real!(limits::FEET_X, 113, M, NONE, feet.x, "Feet point, longitudinal position (deck top)"),
    param_real!(limits::FEET_Z, 114, M, NONE, feet.z, "Feet point, height (deck top)"),
    param_real!(limits::SEAT_X, 115, M, NONE, seat.x, "Seat point, longitudinal position"),
    param_real!(limits::SEAT_Z, 116, M, NONE, seat.z, "Seat point, height"),
    param_real!(limits::HANDS_X, 117, M, NONE, hands.x, "Handlebar point, longitudinal position"),
    param_real!(limits::HANDS_Z, 118, M, NONE, hands.z, "Handlebar point, height"),
    param_real!(limits::G, 119, MS2, NONE, g, "Gravitational acceleration"),
    param_real!(limits::ROAD_PHI0, 120, Some("m3"), NONE, road.phi0, "ISO 8608 road PSD Phi(Omega0) at Omega0 = 1 rad/m (AB 2e-6, BC 8e-6, CD 32e-6, DE 128e-6, EF 512e-6); 0 = flat built-in road"),
    Variable {
        name: limits::ROAD_SEED.name,
        vr: 121,
        kind: Kind::Integer,
        access: Access::Parameter {
            get: |p| Value::Integer(p.road.seed as i32),
            set: |p, v| p.road.seed = int(v) as u64,
        },
        unit: None,
        display_unit: None,
        range: limits::ROAD_SEED.range,
        description: "Seed of the road phases (ChaCha20): the same seed gives the same road everywhere",
    },
    Variable {
        name: limits::ROAD_AMPLITUDE.name,
        vr: 122,
        kind: Kind::Integer,
        access: Access::Parameter {
            get: |p| Value::Integer(p.road.amplitude as i32),
            set: |p, v| {
                p.road.amplitude = AmplitudeConvention::from_code(int(v)).unwrap_or(p.road.amplitude)
            },
        },
        unit: None,
        display_unit: None,
        range: limits::ROAD_AMPLITUDE.range,
        description: "Amplitude convention: 1 = iso A_i = sqrt(2 Phi dOmega); 2 = paper eq. 18 A_i = sqrt(Phi dOmega/pi)",
    },
    param_real!(limits::ROAD_LENGTH, 123, M, NONE, road.length, "Road period: harmonics on the grid dOmega = 2 pi/length"),
    param_real!(limits::ROAD_OMEGA_MIN, 124, Some("rad/m"), NONE, road.omega_min, "Lowest angular spatial frequency of the road"),
    param_real!(limits::ROAD_OMEGA_MAX, 125, Some("rad/m"), NONE, road.omega_max, "Highest angular spatial frequency of the road"),
    param_real!(limits::ROAD_WAVINESS, 126, Some("1"), NONE, road.waviness, "ISO 8608 waviness w in Phi = phi0 (Omega/Omega0)^-w"),
    param_real!(limits::HEALTH_EXPOSURE, 127, Some("s"), NONE, health_exposure, "Exposure duration for the health zone; 0 = the elapsed ride time"),
    param_real!(limits::HEALTH_LOWER_8H, 128, MS2, NONE, health.lower_8h, "Lower bound of the ISO 2631-1 Annex B caution zone for 8 h"),
    param_real!(limits::HEALTH_UPPER_8H, 129, MS2, NONE, health.upper_8h, "Upper bound of the ISO 2631-1 Annex B caution zone for 8 h"),
    Variable {
        name: limits::HEALTH_EQUATION.name,
        vr: 130,
        kind: Kind::Integer,
        access: Access::Parameter {
            get: |p| Value::Integer(p.health.equation.code()),
            set: |p, v| p.health.equation = HealthEquation::from_code(int(v)).unwrap_or(p.health.equation),
        },
        unit: None,
        display_unit: None,
        range: limits::HEALTH_EQUATION.range,
        description: "Caution zone scaling with exposure: 1 = eq. B.1 (T^-1/2), 2 = eq. B.2 (T^-1/4)",
    },
    param_real!(limits::STEP, 131, Some("s"), NONE, step, "Fixed internal time step, aligned to absolute time; must divide 1 s"),
    param_real!(limits::SAMPLE_PERIOD, 139, Some("s"), NONE, sample_period, "Model Exchange: period of the sample clock (time events at which the hand-arm chain and the vehicle acceleration are updated); 0 for the longest halving of solver.step on which forward Euler is stable (0.5 ms with the defaults); longer periods cost implicit masters that restart at every event less"),
    param_real!(limits::EXPOSURE_DAILY, 132, Some("s"), NONE, exposure.daily, "Riding time per day for the daily exposure (default 2 h)"),
    param_real!(limits::WBV_A8_ACTION, 133, MS2, NONE, exposure.wbv_a8_action, "Whole-body exposure action value A(8) (Directive 2002/44/EC)"),
    param_real!(limits::WBV_A8_LIMIT, 134, MS2, NONE, exposure.wbv_a8_limit, "Whole-body exposure limit value A(8) (Directive 2002/44/EC)"),
    param_real!(limits::WBV_VDV_ACTION, 135, Some("m/s1.75"), NONE, exposure.wbv_vdv_action, "Whole-body exposure action value VDV (Directive 2002/44/EC)"),
    param_real!(limits::WBV_VDV_LIMIT, 136, Some("m/s1.75"), NONE, exposure.wbv_vdv_limit, "Whole-body exposure limit value VDV (Directive 2002/44/EC)"),
    param_real!(limits::HAV_ACTION, 137, MS2, NONE, exposure.hav_action, "Hand-arm exposure action value A(8) (Directive 2002/44/EC)"),
    param_real!(limits::HAV_LIMIT, 138, MS2, NONE, exposure.hav_limit, "Hand-arm exposure limit value A(8) (Directive 2002/44/EC)"),
    Variable {
        name: "suspension.d",
        vr: 300,
        kind: Kind::Real,
        access: Access::Calculated(|p| Value::Real(p.suspension_d())),
        unit: Some("N.s/m"),
        display_unit: None,
        range: Range::Any,
        description: "Front suspension damping 2 zeta sqrt(k M/2) (paper eq. 11)",
    },
    Variable {
        name: "body.mass",
        vr: 301,
        kind: Kind::Real,
        access: Access::Calculated(|p| Value::Real(p.body_mass())),
        unit: Some("kg"),
        display_unit: None,
        range: Range::Any,
        description: "Main body mass, frame + rider",
    },
    output!(Motion, [SPEED_VR], "feet.a_z", 500, Real, MS2, |o| o.feet_a_z, "Vertical acceleration at the feet (unweighted)"),
    output!(Motion, [SPEED_VR], "feet.a_x", 501, Real, MS2, |o| o.feet_a_x, "Longitudinal acceleration at the feet (unweighted)"),
    output!(Motion, [SPEED_VR], "seat.a_z", 502, Real, MS2, |o| o.seat_a_z, "Vertical acceleration at the seat (unweighted)"),
    output!(Motion, [SPEED_VR], "seat.a_x", 503, Real, MS2, |o| o.seat_a_x, "Longitudinal acceleration at the seat (unweighted)"),
    output!(Motion, [SPEED_VR], "hands.a_z", 504, Real, MS2, |o| o.hands_a_z, "Vertical acceleration at the handlebar (unweighted)"),
    output!(Motion, [SPEED_VR], "hands.a_x", 505, Real, MS2, |o| o.hands_a_x, "Longitudinal acceleration at the handlebar (unweighted)"),
    output!(Iso, [], "feet.awz", 510, Real, MS2, |o| o.feet.awz, "Wk-weighted vertical acceleration at the feet"),
    output!(Iso, [], "feet.awx", 511, Real, MS2, |o| o.feet.awx, "Wd-weighted longitudinal acceleration at the feet"),
    output!(Iso, [], "feet.awz_rms", 512, Real, MS2, |o| o.feet.awz_rms, "r.m.s. of feet.awz since the start"),
    output!(Iso, [], "feet.awx_rms", 513, Real, MS2, |o| o.feet.awx_rms, "r.m.s. of feet.awx since the start"),
    output!(Iso, [], "feet.a_v", 514, Real, MS2, |o| o.feet.a_v, "Total value sqrt(awx_rms^2 + awz_rms^2) at the feet"),
    output!(Iso, [], "feet.vdv_z", 515, Real, Some("m/s1.75"), |o| o.feet.vdv_z, "Vibration dose value of feet.awz"),
    output!(Iso, [], "feet.vdv_x", 516, Real, Some("m/s1.75"), |o| o.feet.vdv_x, "Vibration dose value of feet.awx"),
    output!(Iso, [], "feet.mtvv_z", 517, Real, MS2, |o| o.feet.mtvv_z, "Maximum 1 s running r.m.s. of feet.awz"),
    output!(Iso, [], "feet.mtvv_x", 518, Real, MS2, |o| o.feet.mtvv_x, "Maximum 1 s running r.m.s. of feet.awx"),
    output!(Iso, [], "feet.crest_z", 519, Real, Some("1"), |o| o.feet.crest_z, "Crest factor of feet.awz"),
    output!(Iso, [], "feet.crest_x", 520, Real, Some("1"), |o| o.feet.crest_x, "Crest factor of feet.awx"),
    output!(Iso, [], "seat.awz", 530, Real, MS2, |o| o.seat.awz, "Wk-weighted vertical acceleration at the seat"),
    output!(Iso, [], "seat.awx", 531, Real, MS2, |o| o.seat.awx, "Wd-weighted longitudinal acceleration at the seat"),
    output!(Iso, [], "seat.awz_rms", 532, Real, MS2, |o| o.seat.awz_rms, "r.m.s. of seat.awz since the start"),
    output!(Iso, [], "seat.awx_rms", 533, Real, MS2, |o| o.seat.awx_rms, "r.m.s. of seat.awx since the start"),
    output!(Iso, [], "seat.a_v", 534, Real, MS2, |o| o.seat.a_v, "Total value sqrt(awx_rms^2 + awz_rms^2) at the seat"),
    output!(Iso, [], "seat.vdv_z", 535, Real, Some("m/s1.75"), |o| o.seat.vdv_z, "Vibration dose value of seat.awz"),
    output!(Iso, [], "seat.vdv_x", 536, Real, Some("m/s1.75"), |o| o.seat.vdv_x, "Vibration dose value of seat.awx"),
    output!(Iso, [], "seat.mtvv_z", 537, Real, MS2, |o| o.seat.mtvv_z, "Maximum 1 s running r.m.s. of seat.awz"),
    output!(Iso, [], "seat.mtvv_x", 538, Real, MS2, |o| o.seat.mtvv_x, "Maximum 1 s running r.m.s. of seat.awx"),
    output!(Iso, [], "seat.crest_z", 539, Real, Some("1"), |o| o.seat.crest_z, "Crest factor of seat.awz"),
    output!(Iso, [], "seat.crest_x", 540, Real, Some("1"), |o| o.seat.crest_x, "Crest factor of seat.awx"),
    output!(Iso, [], "comfort.index", 550, Real, MS2, |o| o.comfort_index, "Comfort index = feet.a_v"),
    output!(Iso, [], "comfort.category", 551, Integer, NONE, |o| o.comfort_category, "ISO 2631-1 Annex C: 0 not uncomfortable, 1 a little, 2 fairly, 3 uncomfortable, 4 very, 5 extremely uncomfortable (highest band reached)"),
    output!(Iso, [], "health.index", 552, Real, MS2, |o| o.health_index, "Health index max(feet.awz_rms, 1.4 feet.awx_rms) (applied at the feet of a standing rider)"),
    output!(Iso, [], "health.zone", 553, Integer, NONE, |o| o.health_zone, "ISO 2631-1 Annex B caution zone: 0 below, 1 inside, 2 above"),
    output!(Iso, [], "health.lower", 554, Real, MS2, |o| o.health_lower, "Lower bound of the caution zone for the exposure"),
    output!(Iso, [], "health.upper", 555, Real, MS2, |o| o.health_upper, "Upper bound of the caution zone for the exposure"),
    output!(Motion, [], "body.z", 560, Real, M, |o| o.body_z, "Main body vertical displacement from static equilibrium"),
    output!(Motion, [], "body.pitch", 561, Real, Some("rad"), |o| o.body_pitch, "Main body pitch, nose up"),
    output!(Motion, [], "body.vz", 562, Real, Some("m/s"), |o| o.body_vz, "Main body vertical velocity"),
    output!(Motion, [], "body.pitch_rate", 563, Real, Some("rad/s"), |o| o.body_pitch_rate, "Main body pitch rate"),
    output!(Motion, [], "wheel_front.z", 564, Real, M, |o| o.wheel_front_z, "Front wheel vertical displacement from static equilibrium"),
    output!(Motion, [], "wheel_front.vz", 565, Real, Some("m/s"), |o| o.wheel_front_vz, "Front wheel vertical velocity"),
    output!(Motion, [ROAD_HEIGHT_VR, SPEED_VR], "tire.front_force", 566, Real, N, |o| o.tire_front_force, "Front tyre contact force, compression positive"),
    output!(Motion, [SPEED_VR], "tire.rear_force", 567, Real, N, |o| o.tire_rear_force, "Rear tyre contact force, compression positive"),
    output!(Motion, [ROAD_HEIGHT_VR, SPEED_VR], "tire.front_contact", 568, Boolean, NONE, |o| o.tire_front_contact, "Front tyre on the road (linear contact force > 0)"),
    output!(Motion, [SPEED_VR], "tire.rear_contact", 569, Boolean, NONE, |o| o.tire_rear_contact, "Rear tyre on the road (linear contact force > 0)"),
    output!(Motion, [], "suspension.force", 570, Real, N, |o| o.suspension_force, "Front suspension force (vertical component), tension positive"),
    output!(Motion, [], "fork.horizontal_force", 571, Real, N, |o| o.fork_horizontal_force, "Horizontal fork force F_s tan(alpha0) (paper eq. 8)"),
    output!(Motion, [], "distance", 572, Real, M, |o| o.distance, "Distance travelled"),
    output!(Motion, [ROAD_HEIGHT_VR], "road.front", 573, Real, M, |o| o.road_front, "Road height under the front wheel (built-in + external)"),
    output!(Motion, [], "road.rear", 574, Real, M, |o| o.road_rear, "Road height under the rear wheel (the front wheel's road one wheelbase later)"),
    output!(Motion, [], "vehicle.a_x", 575, Real, MS2, |o| o.vehicle_a_x, "The vehicle's own longitudinal acceleration over the last step (from the speed input's derivative and changes)"),
    output!(Hands, [], "hands.ahw_x", 580, Real, MS2, |o| o.hands.ahw_x, "Wh-weighted longitudinal acceleration at the handlebar (ISO 5349-1)"),
    output!(Hands, [], "hands.ahw_z", 581, Real, MS2, |o| o.hands.ahw_z, "Wh-weighted vertical acceleration at the handlebar (ISO 5349-1)"),
    output!(Hands, [], "hands.ahw_x_rms", 582, Real, MS2, |o| o.hands.ahw_x_rms, "r.m.s. of hands.ahw_x since the start"),
    output!(Hands, [], "hands.ahw_z_rms", 583, Real, MS2, |o| o.hands.ahw_z_rms, "r.m.s. of hands.ahw_z since the start"),
    output!(Hands, [], "hands.a_hv", 584, Real, MS2, |o| o.hands.a_hv, "Vibration total value sqrt(ahw_x_rms^2 + ahw_z_rms^2) over the modelled axes (x, z)"),
    output!(Hands, [], "exposure.wbv_a8", 590, Real, MS2, |o| o.exposure.wbv_a8, "Whole-body daily exposure A(8) = max(1.4 feet.awx_rms, feet.awz_rms) sqrt(exposure.daily/8 h)"),
    output!(Hands, [], "exposure.wbv_vdv", 591, Real, Some("m/s1.75"), |o| o.exposure.wbv_vdv, "Whole-body daily VDV = max(1.4 feet.vdv_x, feet.vdv_z) (exposure.daily/T)^(1/4)"),
    output!(Hands, [], "exposure.hav_a8", 592, Real, MS2, |o| o.exposure.hav_a8, "Hand-arm daily exposure A(8) = hands.a_hv sqrt(exposure.daily/8 h)"),
    output!(Hands, [], "exposure.wbv_zone", 593, Integer, NONE, |o| o.exposure.wbv_zone, "Whole body: 0 below the action value, 1 from action to limit, 2 above the limit value (worse of A(8) and VDV)"),
    output!(Hands, [], "exposure.hav_zone", 594, Integer, NONE, |o| o.exposure.hav_zone, "Hand-arm: 0 below the action value, 1 from action to limit, 2 above the limit value"),
    output!(Hands, [], "exposure.wbv_time_to_action", 595, Real, Some("s"), |o| o.exposure.wbv_time_to_action, "Riding time per day that reaches the whole-body action value (1e9 s if never)"),
    output!(Hands, [], "exposure.wbv_time_to_limit", 596, Real, Some("s"), |o| o.exposure.wbv_time_to_limit, "Riding time per day that reaches the whole-body limit value (1e9 s if never)"),
    output!(Hands, [], "exposure.hav_time_to_action", 597, Real, Some("s"), |o| o.exposure.hav_time_to_action, "Riding time per day that reaches the hand-arm action value (1e9 s if never)"),
    output!(Hands, [], "exposure.hav_time_to_limit", 598, Real, Some("s"), |o| o.exposure.hav_time_to_limit, "Riding time per day that reaches the hand-arm limit value (1e9 s if never)"),
    state!("filter.wk_heave[1]", 600, 6, "m/s2", "Wk filter of the body heave acceleration, state 1"),
    state!("filter.wk_heave[2]", 601, 7, "m/s2", "Wk filter of the body heave acceleration, state 2"),
    state!("filter.wk_heave[3]", 602, 8, "m/s2", "Wk filter of the body heave acceleration, state 3"),
    state!("filter.wk_heave[4]", 603, 9, "m/s2", "Wk filter of the body heave acceleration, state 4"),
    state!("filter.wk_heave[5]", 604, 10, "m/s2", "Wk filter of the body heave acceleration, state 5"),
    state!("filter.wk_heave[6]", 605, 11, "m/s2", "Wk filter of the body heave acceleration, state 6"),
    state!("filter.wk_heave[7]", 606, 12, "m/s2", "Wk filter of the body heave acceleration, state 7"),
    state!("filter.wk_heave[8]", 607, 13, "m/s2", "Wk filter of the body heave acceleration, state 8"),
    state!("filter.wk_pitch[1]", 610, 14, "rad/s2", "Wk filter of the body pitch acceleration, state 1"),
    state!("filter.wk_pitch[2]", 611, 15, "rad/s2", "Wk filter of the body pitch acceleration, state 2"),
    state!("filter.wk_pitch[3]", 612, 16, "rad/s2", "Wk filter of the body pitch acceleration, state 3"),
    state!("filter.wk_pitch[4]", 613, 17, "rad/s2", "Wk filter of the body pitch acceleration, state 4"),
    state!("filter.wk_pitch[5]", 614, 18, "rad/s2", "Wk filter of the body pitch acceleration, state 5"),
    state!("filter.wk_pitch[6]", 615, 19, "rad/s2", "Wk filter of the body pitch acceleration, state 6"),
    state!("filter.wk_pitch[7]", 616, 20, "rad/s2", "Wk filter of the body pitch acceleration, state 7"),
    state!("filter.wk_pitch[8]", 617, 21, "rad/s2", "Wk filter of the body pitch acceleration, state 8"),
    state!("filter.wd_pitch[1]", 620, 22, "rad/s2", "Wd filter of the body pitch acceleration, state 1"),
    state!("filter.wd_pitch[2]", 621, 23, "rad/s2", "Wd filter of the body pitch acceleration, state 2"),
    state!("filter.wd_pitch[3]", 622, 24, "rad/s2", "Wd filter of the body pitch acceleration, state 3"),
    state!("filter.wd_pitch[4]", 623, 25, "rad/s2", "Wd filter of the body pitch acceleration, state 4"),
    state!("filter.wd_pitch[5]", 624, 26, "rad/s2", "Wd filter of the body pitch acceleration, state 5"),
    state!("filter.wd_pitch[6]", 625, 27, "rad/s2", "Wd filter of the body pitch acceleration, state 6"),
    state!("feet.awz_int2", 630, INT2, "m2/s3", "Integral of feet.awz^2 since the start"),
    state!("feet.awx_int2", 631, INT2 + 1, "m2/s3", "Integral of feet.awx^2 since the start"),
    state!("seat.awz_int2", 632, INT2 + 2, "m2/s3", "Integral of seat.awz^2 since the start"),
    state!("seat.awx_int2", 633, INT2 + 3, "m2/s3", "Integral of seat.awx^2 since the start"),
    state!("feet.awz_int4", 640, INT4, "m4/s7", "Integral of feet.awz^4 since the start"),
    state!("feet.awx_int4", 641, INT4 + 1, "m4/s7", "Integral of feet.awx^4 since the start"),
    state!("seat.awz_int4", 642, INT4 + 2, "m4/s7", "Integral of seat.awz^4 since the start"),
    state!("seat.awx_int4", 643, INT4 + 3, "m4/s7", "Integral of seat.awx^4 since the start"),
    state!("filter.wd_accel[1]", 660, ACCEL_FILTER, "m/s2", "Wd filter of the vehicle acceleration, state 1"),
    state!("filter.wd_accel[2]", 661, ACCEL_FILTER + 1, "m/s2", "Wd filter of the vehicle acceleration, state 2"),
    state!("filter.wd_accel[3]", 662, ACCEL_FILTER + 2, "m/s2", "Wd filter of the vehicle acceleration, state 3"),
    state!("filter.wd_accel[4]", 663, ACCEL_FILTER + 3, "m/s2", "Wd filter of the vehicle acceleration, state 4"),
    state!("filter.wd_accel[5]", 664, ACCEL_FILTER + 4, "m/s2", "Wd filter of the vehicle acceleration, state 5"),
    state!("filter.wd_accel[6]", 665, ACCEL_FILTER + 5, "m/s2", "Wd filter of the vehicle acceleration, state 6"),
    indicator!("tire.front_indicator", 650, 0, "Event indicator of the front tyre in Model Exchange: its linear contact force (negative off the road) with tire.liftoff, its static preload without"),
    indicator!("tire.rear_indicator", 651, 1, "Event indicator of the rear tyre in Model Exchange: its linear contact force (negative off the road) with tire.liftoff, its static preload without"),
    derivative!("body.z", 0, "m/s"),
    derivative!("body.pitch", 1, "rad/s"),
    derivative!("wheel_front.z", 2, "m/s"),
    derivative!("body.vz", 3, "m/s2"),
    derivative!("body.pitch_rate", 4, "rad/s2"),
    derivative!("wheel_front.vz", 5, "m/s2"),
    derivative!("filter.wk_heave[1]", 6, "m/s3"),
    derivative!("filter.wk_heave[2]", 7, "m/s3"),
    derivative!("filter.wk_heave[3]", 8, "m/s3"),
    derivative!("filter.wk_heave[4]", 9, "m/s3"),
    derivative!("filter.wk_heave[5]", 10, "m/s3"),
    derivative!("filter.wk_heave[6]", 11, "m/s3"),
    derivative!("filter.wk_heave[7]", 12, "m/s3"),
    derivative!("filter.wk_heave[8]", 13, "m/s3"),
    derivative!("filter.wk_pitch[1]", 14, "rad/s3"),
    derivative!("filter.wk_pitch[2]", 15, "rad/s3"),
    derivative!("filter.wk_pitch[3]", 16, "rad/s3"),
    derivative!("filter.wk_pitch[4]", 17, "rad/s3"),
    derivative!("filter.wk_pitch[5]", 18, "rad/s3"),
    derivative!("filter.wk_pitch[6]", 19, "rad/s3"),
    derivative!("filter.wk_pitch[7]", 20, "rad/s3"),
    derivative!("filter.wk_pitch[8]", 21, "rad/s3"),
    derivative!("filter.wd_pitch[1]", 22, "rad/s3"),
    derivative!("filter.wd_pitch[2]", 23, "rad/s3"),
    derivative!("filter.wd_pitch[3]", 24, "rad/s3"),
    derivative!("filter.wd_pitch[4]", 25, "rad/s3"),
    derivative!("filter.wd_pitch[5]", 26, "rad/s3"),
    derivative!("filter.wd_pitch[6]", 27, "rad/s3"),
    derivative!("feet.awz_int2", 28, "m2/s4"),
    derivative!("feet.awx_int2", 29, "m2/s4"),
    derivative!("seat.awz_int2", 30, "m2/s4"),
    derivative!("seat.awx_int2", 31, "m2/s4"),
    derivative!("feet.awz_int4", 32, "m4/s8"),
    derivative!("feet.awx_int4", 33, "m4/s8"),
    derivative!("seat.awz_int4", 34, "m4/s8"),
    derivative!("seat.awx_int4", 35, "m4/s8"),
    derivative!("distance", 36, "m/s"),
    derivative!("filter.wd_accel[1]", 37, "m/s3"),
    derivative!("filter.wd_accel[2]", 38, "m/s3"),
    derivative!("filter.wd_accel[3]", 39, "m/s3"),
    derivative!("filter.wd_accel[4]", 40, "m/s3"),
    derivative!("filter.wd_accel[5]", 41, "m/s3"),
    derivative!("filter.wd_accel[6]", 42, "m/s3"),
];

/// Value reference of each continuous state's variable, in state order: the mechanics (the
/// outputs `body.z`, `body.pitch`, `wheel_front.z` and their velocities), the weighting filters,
/// the integrals of `a_w^2` and `a_w^4`, and the output `distance`.
pub static STATE_VRS: [u32; STATES] = [
    560, 561, 564, 562, 563, 565, // mechanics
    600, 601, 602, 603, 604, 605, 606, 607, // Wk heave
    610, 611, 612, 613, 614, 615, 616, 617, // Wk pitch
    620, 621, 622, 623, 624, 625, // Wd pitch
    630, 631, 632, 633, // integrals of a_w^2
    640, 641, 642, 643, // integrals of a_w^4
    572, // distance
    660, 661, 662, 663, 664, 665, // Wd of the vehicle acceleration
];

/// The variable with a value reference and base type.
pub fn find(kind: Kind, vr: u32) -> Option<&'static Variable> {
    let index = *BY_VR.get(vr as usize)?;
    VARIABLES
        .get(index as usize)
        .filter(|v| v.kind == kind && v.vr == vr)
}

/// Value references are below this bound.
const VR_LIMIT: usize = 1024;

/// Index in [`VARIABLES`] of every value reference (`u16::MAX`: none), built at compile time:
/// a lookup per `fmi2Get*`/`fmi2Set*` value is one load, not a search of the table.
static BY_VR: [u16; VR_LIMIT] = index_by_vr();

const fn index_by_vr() -> [u16; VR_LIMIT] {
    let mut index = [u16::MAX; VR_LIMIT];
    let mut i = 0;
    while i < VARIABLES.len() {
        let vr = VARIABLES[i].vr as usize;
        assert!(vr < VR_LIMIT, "value references stay below VR_LIMIT");
        assert!(index[vr] == u16::MAX, "value references are unique");
        index[vr] = i as u16;
        i += 1;
    }
    index
}

pub use super::description::Unit;

/// Units used by the table.
pub static UNITS: &[Unit] = &[
    ("1", Some([0, 0, 0, 0]), &[]),
    ("kg", Some([1, 0, 0, 0]), &[]),
    ("kg.m2", Some([1, 2, 0, 0]), &[]),
    ("m", Some([0, 1, 0, 0]), &[]),
    ("m3", Some([0, 3, 0, 0]), &[]),
    ("m/s", Some([0, 1, -1, 0]), &[("km/h", 3.6)]),
    ("m/s2", Some([0, 1, -2, 0]), &[]),
    ("m/s3", Some([0, 1, -3, 0]), &[]),
    ("m2/s3", Some([0, 2, -3, 0]), &[]),
    ("m2/s4", Some([0, 2, -4, 0]), &[]),
    ("m4/s7", Some([0, 4, -7, 0]), &[]),
    ("m4/s8", Some([0, 4, -8, 0]), &[]),
    // VDV: s^-1.75 has no integer SI exponents.
    ("m/s1.75", None, &[]),
    ("N", Some([1, 1, -2, 0]), &[]),
    ("N/m", Some([1, 0, -2, 0]), &[]),
    ("N.s/m", Some([1, 0, -1, 0]), &[]),
    ("rad", Some([0, 0, 0, 1]), &[("deg", 57.295_779_513_082_32)]),
    ("rad/m", Some([0, -1, 0, 1]), &[]),
    ("rad/s", Some([0, 0, -1, 1]), &[]),
    ("rad/s2", Some([0, 0, -2, 1]), &[]),
    ("rad/s3", Some([0, 0, -3, 1]), &[]),
    ("s", Some([0, 0, 1, 0]), &[]),
];

/// The inputs an output depends on directly (without stepping), declared in its row: for
/// ModelStructure/Outputs.
///
/// Body accelerations feel the rear tyre, whose road rate is `speed * slope`; the front tyre
/// meets `road_height` itself. Everything else depends on the inputs only through the state.
pub fn direct_dependencies(v: &Variable) -> impl Iterator<Item = &'static Variable> {
    let inputs: &[u32] = match v.access {
        Access::Output(_, _, inputs) => inputs,
        _ => &[],
    };
    inputs
        .iter()
        .map(|&vr| find(Kind::Real, vr).expect("direct dependencies are Real inputs"))
}
