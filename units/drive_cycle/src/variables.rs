//! The drive cycle's variable table: it drives modelDescription.xml and get/set by value
//! reference.

use escooter::fmi2::description::{self, ModelInfo, ScalarVariable, Unit};
use escooter::fmi2::table::{Role, Row};
use escooter::fmi2::value::{Kind, Type, Value};

use crate::model::Data;

/// Value reference of `speed`.
pub const SPEED_VR: u32 = 100;
/// Value reference of `acceleration`.
pub const ACCELERATION_VR: u32 = 101;
/// Value reference of `distance`.
pub const DISTANCE_VR: u32 = 102;

fn real(v: Value) -> f64 {
    match v {
        Value::Real(x) => x,
        Value::Integer(i) => i as f64,
        Value::Boolean(b) => b as i32 as f64,
    }
}

macro_rules! param {
    ($name:literal, $vr:literal, $unit:literal, $min:expr, $field:ident, $desc:literal) => {
        Row {
            name: $name,
            vr: $vr,
            kind: Type::Scalar(Kind::Real),
            role: Role::Parameter {
                get: |d| Value::Real(d.params.$field),
                set: |d, v| d.params.$field = real(v),
            },
            unit: Some($unit),
            min: $min,
            max: None,
            description: $desc,
        }
    };
}

macro_rules! output {
    ($name:literal, $vr:expr, $unit:literal, $field:ident, $desc:literal) => {
        Row {
            name: $name,
            vr: $vr,
            kind: Type::Scalar(Kind::Real),
            role: Role::Output {
                get: |d| Value::Real(d.sample().$field),
                dependencies: &[],
            },
            unit: Some($unit),
            min: None,
            max: None,
            description: $desc,
        }
    };
}

/// Every variable of the drive cycle.
pub static VARIABLES: &[Row<Data>] = &[
    param!(
        "cycle.v_cruise",
        1,
        "m/s",
        Some(0.0),
        v_cruise,
        "Cruise speed (> 0)"
    ),
    param!(
        "cycle.accel",
        2,
        "m/s2",
        Some(0.0),
        accel,
        "Acceleration from standstill to the cruise speed (> 0)"
    ),
    param!(
        "cycle.decel",
        3,
        "m/s2",
        Some(0.0),
        decel,
        "Deceleration when braking to a stop (> 0; 3 m/s2 is a hard brake)"
    ),
    param!(
        "cycle.t_start",
        4,
        "s",
        Some(0.0),
        t_start,
        "Standing time before the start"
    ),
    param!(
        "cycle.cruise_distance",
        5,
        "m",
        Some(0.0),
        cruise_distance,
        "Distance covered at the cruise speed"
    ),
    param!(
        "cycle.t_stop",
        6,
        "s",
        Some(0.0),
        t_stop,
        "Standing time after the stop"
    ),
    Row {
        name: "cycle.repeat",
        vr: 7,
        kind: Type::Scalar(Kind::Boolean),
        role: Role::Parameter {
            get: |d| Value::Boolean(d.params.repeat),
            set: |d, v| d.params.repeat = matches!(v, Value::Boolean(true)),
        },
        unit: None,
        min: None,
        max: None,
        description: "Start again after the standing time",
    },
    Row {
        name: "cycle.file",
        vr: 8,
        kind: Type::String,
        role: Role::Text {
            get: |d| &d.params.file,
            set: |d, v| d.params.file = v.to_string(),
        },
        unit: None,
        min: None,
        max: None,
        description:
            "CSV resource time,speed (s, m/s), linearly interpolated; empty = the parameters above",
    },
    output!("speed", SPEED_VR, "m/s", speed, "Forward speed"),
    output!(
        "acceleration",
        ACCELERATION_VR,
        "m/s2",
        acceleration,
        "Longitudinal acceleration, the derivative of speed"
    ),
    output!(
        "distance",
        DISTANCE_VR,
        "m",
        distance,
        "Distance travelled since t = 0"
    ),
];

/// Units used by the table.
pub static UNITS: &[Unit] = &[
    ("m", Some([0, 1, 0, 0]), &[]),
    ("m/s", Some([0, 1, -1, 0]), &[("km/h", 3.6)]),
    ("m/s2", Some([0, 1, -2, 0]), &[]),
    ("s", Some([0, 0, 1, 0]), &[]),
];

/// modelIdentifier.
pub const MODEL_IDENTIFIER: &str = "drive_cycle";

/// The header of modelDescription.xml.
pub const INFO: ModelInfo = ModelInfo {
    model_name: "drive_cycle",
    model_identifier: MODEL_IDENTIFIER,
    description: "Drive cycle: a speed profile (stand, accelerate, cruise, brake, stand, repeat) \
                  from parameters or a recorded time,speed CSV resource, in closed form",
    // The unit's own generator (its package_* binary), not the scooter's.
    generation_tool: concat!(env!("CARGO_PKG_NAME"), " ", env!("CARGO_PKG_VERSION")),
    can_interpolate_inputs: false,
    default_experiment: ["0", "300", "0.01"],
    independent_at_start: &[],
};

/// The table as ModelVariables entries.
pub fn scalar_variables() -> Vec<ScalarVariable> {
    let defaults = Data::default();
    VARIABLES.iter().map(|r| r.scalar(&defaults)).collect()
}

/// GUID of the interface.
pub fn guid() -> &'static str {
    static GUID: std::sync::OnceLock<String> = std::sync::OnceLock::new();
    GUID.get_or_init(|| description::guid(&INFO, UNITS, &scalar_variables()))
}

/// The complete modelDescription.xml.
pub fn model_description() -> String {
    description::render(&INFO, UNITS, &scalar_variables(), guid())
}
