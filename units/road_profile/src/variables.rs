//! The road profile's variable table: it drives modelDescription.xml and get/set by value
//! reference.

use escooter::fmi2::description::{self, ModelInfo, ScalarVariable, Unit};
use escooter::fmi2::table::{Role, Row};
use escooter::fmi2::value::{Kind, Type, Value};

use crate::model::Data;

/// Value reference of the input `distance`.
pub const DISTANCE_VR: u32 = 50;
/// Value reference of `road_height`.
pub const ROAD_HEIGHT_VR: u32 = 100;
/// Value reference of `road_slope`.
pub const ROAD_SLOPE_VR: u32 = 101;

fn real(v: Value) -> f64 {
    match v {
        Value::Real(x) => x,
        Value::Integer(i) => i as f64,
        Value::Boolean(b) => b as i32 as f64,
    }
}

/// Every variable of the road profile.
pub static VARIABLES: &[Row<Data>] = &[
    Row {
        name: "profile.file",
        vr: 1,
        kind: Type::String,
        role: Role::Text {
            get: |d| &d.params.file,
            set: |d, v| d.params.file = v.to_string(),
        },
        unit: None,
        min: None,
        max: None,
        description: "CSV resource distance,height (m, m), interpolated by a natural cubic spline",
    },
    Row {
        name: "profile.scale",
        vr: 2,
        kind: Type::Scalar(Kind::Real),
        role: Role::Parameter {
            get: |d| Value::Real(d.params.scale),
            set: |d, v| d.params.scale = real(v),
        },
        unit: Some("1"),
        min: None,
        max: None,
        description: "Factor on every height of the profile",
    },
    Row {
        name: "distance",
        vr: DISTANCE_VR,
        kind: Type::Scalar(Kind::Real),
        role: Role::Input {
            get: |d| d.distance,
            set: |d, v| d.distance = v,
        },
        unit: Some("m"),
        min: None,
        max: None,
        description: "Distance along the profile",
    },
    Row {
        name: "road_height",
        vr: ROAD_HEIGHT_VR,
        kind: Type::Scalar(Kind::Real),
        role: Role::Output {
            get: |d| Value::Real(d.eval().0),
            dependencies: &[DISTANCE_VR],
        },
        unit: Some("m"),
        min: None,
        max: None,
        description: "Road height at distance (the end's height beyond the ends)",
    },
    Row {
        name: "road_slope",
        vr: ROAD_SLOPE_VR,
        kind: Type::Scalar(Kind::Real),
        role: Role::Output {
            get: |d| Value::Real(d.eval().1),
            dependencies: &[DISTANCE_VR],
        },
        unit: Some("1"),
        min: None,
        max: None,
        description: "Road slope d(road_height)/d(distance) (0 beyond the ends)",
    },
];

/// Units used by the table.
pub static UNITS: &[Unit] = &[
    ("1", Some([0, 0, 0, 0]), &[]),
    ("m", Some([0, 1, 0, 0]), &[]),
];

/// modelIdentifier.
pub const MODEL_IDENTIFIER: &str = "road_profile";

/// The header of modelDescription.xml.
pub const INFO: ModelInfo = ModelInfo {
    model_name: "road_profile",
    model_identifier: MODEL_IDENTIFIER,
    description: "Road profile: the height and slope of a measured or generated distance,height \
                  CSV resource at the input distance (natural cubic spline, flat beyond the ends)",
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
