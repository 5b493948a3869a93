//! The scooter's modelDescription.xml, generated from its variable table, and its GUID.

use std::sync::OnceLock;

use super::description::{self, ExchangeInfo, ModelInfo, ScalarVariable, Start};
use super::value::Kind;
use super::variables::{direct_dependencies, Access, Variable, STATE_VRS, UNITS, VARIABLES};
use crate::model::continuous::{
    ACCEL_FILTER, DISTANCE, EVENT_INDICATORS, INT2, PLANT_STATES, STATES,
};
use crate::model::dynamics::MECH;
use crate::model::outputs::Part;

/// FMI model identifier (name of the shared library).
pub const MODEL_IDENTIFIER: &str = "escooter";

/// The scooter's header of modelDescription.xml.
pub const INFO: ModelInfo = ModelInfo {
    model_name: "escooter",
    model_identifier: MODEL_IDENTIFIER,
    description: "E-scooter ride vibration (Cano-Moreno et al. 2021): 3-DOF frame+rider, front \
                  suspension, tyres with lift-off, built-in ISO 8608 road, ISO 2631-1 comfort \
                  and health evaluation",
    generation_tool: concat!("escooter-fmu ", env!("CARGO_PKG_VERSION")),
    can_interpolate_inputs: true,
    default_experiment: ["0", "180", "0.01"],
    // the distance starts at 0 whatever the inputs: no initialization loop through a road unit
    independent_at_start: &[STATE_VRS[DISTANCE]],
};

fn scalar(v: &Variable) -> ScalarVariable {
    let (min, max) = v.range.bounds();
    ScalarVariable {
        name: v.name,
        vr: v.vr,
        kind: v.kind.into(),
        causality: v.causality(),
        variability: v.variability(),
        initial: v.initial(),
        unit: v.unit,
        display_unit: v.display_unit,
        min,
        max,
        start: v.start().map(Start::Value),
        description: v.description,
        dependencies: direct_dependencies(v)
            .map(|input| input.vr)
            .chain(state_dependencies(v).into_iter().map(|i| STATE_VRS[i]))
            .collect(),
    }
}

/// The continuous states an output depends on (knowns of Model Exchange): the distance on
/// itself, the rest of the motion on the mechanics and, through the road, the distance; the ISO
/// results on the filters and the integrals (the longitudinal channels on the filter of the
/// vehicle acceleration too).
fn state_dependencies(v: &Variable) -> Vec<usize> {
    match v.access {
        _ if v.kind == Kind::Real && v.vr == STATE_VRS[DISTANCE] => vec![DISTANCE],
        Access::Output(Part::Motion, ..) => (0..MECH).chain(DISTANCE..DISTANCE + 1).collect(),
        Access::Output(Part::Iso, ..) => (MECH..PLANT_STATES)
            .chain(INT2..DISTANCE)
            .chain(ACCEL_FILTER..STATES)
            .collect(),
        _ => Vec::new(),
    }
}

/// Model Exchange: the contact forces as event indicators, and every state with its
/// derivative.
pub fn exchange_info() -> ExchangeInfo {
    let derivatives = VARIABLES.iter().filter_map(|v| match v.access {
        Access::Derivative(i) => Some((i, v.vr)),
        _ => None,
    });
    let mut states: Vec<(usize, u32)> = derivatives.collect();
    states.sort_unstable();
    assert_eq!(states.len(), STATES, "one derivative per state");
    ExchangeInfo {
        event_indicators: EVENT_INDICATORS,
        states: states.into_iter().map(|(i, d)| (STATE_VRS[i], d)).collect(),
    }
}

/// The table as ModelVariables entries.
pub fn scalar_variables() -> Vec<ScalarVariable> {
    VARIABLES.iter().map(scalar).collect()
}

/// GUID derived from the interface (see [`description::guid`]).
pub fn guid() -> &'static str {
    static GUID: OnceLock<String> = OnceLock::new();
    GUID.get_or_init(|| {
        description::guid_with(&INFO, Some(&exchange_info()), UNITS, &scalar_variables())
    })
}

/// The complete modelDescription.xml.
pub fn model_description() -> String {
    let me = exchange_info();
    description::render_with(&INFO, Some(&me), UNITS, &scalar_variables(), guid())
}
