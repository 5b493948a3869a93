//! The scooter through FMI 3.0: its enumeration types, the FMI 3.0 type of each variable of
//! the one table, Model Exchange's states and event indicators from the same table, its
//! modelDescription.xml and instantiation token.

use std::sync::OnceLock;

use super::description::{self, EnumerationType, Exchange3, Variable3};
use super::slave::{Fmi3Slave, Type3};
use crate::fmi2::description::ScalarVariable;
use crate::fmi2::instance::Scooter;
use crate::fmi2::model_description::{exchange_info, scalar_variables, INFO};
use crate::fmi2::value::{Kind, Type};
use crate::fmi2::variables::{find, Access, UNITS, VARIABLES};

/// The Integer parameters that are enumerations in FMI 3.0, by value reference, with their
/// types; the values are the FMI 2.0 codes.
pub const ENUMERATIONS: &[(u32, EnumerationType)] = &[
    (
        122,
        EnumerationType {
            name: "AmplitudeConvention",
            description: "Amplitude convention of the built-in road",
            items: &[
                (
                    "iso",
                    1,
                    "A_i = sqrt(2 Phi dOmega): the profile's one-sided PSD is Phi",
                ),
                (
                    "paper",
                    2,
                    "A_i = sqrt(Phi dOmega/pi), the paper's eq. 18 as printed",
                ),
            ],
        },
    ),
    (
        130,
        EnumerationType {
            name: "HealthEquation",
            description: "ISO 2631-1 Annex B scaling of the caution zone with exposure",
            items: &[
                ("B1", 1, "Eq. B.1: a_w T^(1/2) constant"),
                ("B2", 2, "Eq. B.2: a_w T^(1/4) constant"),
            ],
        },
    ),
];

fn enumeration(vr: u32) -> Option<&'static EnumerationType> {
    ENUMERATIONS.iter().find(|(r, _)| *r == vr).map(|(_, t)| t)
}

impl Fmi3Slave for Scooter {
    fn instantiation_token() -> &'static str {
        token()
    }

    fn type_of(vr: u32) -> Option<Type3> {
        let kind = [Kind::Real, Kind::Integer, Kind::Boolean]
            .into_iter()
            .find(|&k| find(k, vr).is_some())?;
        Some(match kind {
            Kind::Real => Type3::Float64,
            Kind::Integer if enumeration(vr).is_some() => Type3::Enumeration,
            Kind::Integer => Type3::Int32,
            Kind::Boolean => Type3::Boolean,
        })
    }
}

/// The independent variable FMI 3.0 declares first.
fn time() -> Variable3 {
    Variable3 {
        base: ScalarVariable {
            name: "time",
            vr: Scooter::TIME_VR,
            kind: Type::Scalar(Kind::Real),
            causality: "independent",
            variability: "continuous",
            initial: None,
            unit: Some("s"),
            display_unit: None,
            min: None,
            max: None,
            start: None,
            description: "Simulation time",
            dependencies: Vec::new(),
        },
        type3: Type3::Float64,
        declared_type: None,
    }
}

/// The table as FMI 3.0 ModelVariables entries, after the independent variable.
pub fn variables() -> Vec<Variable3> {
    let table = scalar_variables().into_iter().map(|base| Variable3 {
        type3: Scooter::type_of(base.vr).expect("every table row has a type"),
        declared_type: enumeration(base.vr).map(|t| t.name),
        base,
    });
    std::iter::once(time()).chain(table).collect()
}

fn types() -> Vec<EnumerationType> {
    ENUMERATIONS.iter().map(|(_, t)| t.clone()).collect()
}

/// Model Exchange: the states and derivatives of FMI 2.0's Model Exchange, and the event
/// indicator variables in the order of their index.
pub fn exchange() -> Exchange3 {
    let mut indicators: Vec<(usize, u32)> = VARIABLES
        .iter()
        .filter_map(|v| match v.access {
            Access::EventIndicator(i) => Some((i, v.vr)),
            _ => None,
        })
        .collect();
    indicators.sort_unstable();
    let me = exchange_info();
    assert_eq!(
        indicators.len(),
        me.event_indicators,
        "one variable per event indicator"
    );
    Exchange3 {
        states: me.states,
        event_indicators: indicators.into_iter().map(|(_, vr)| vr).collect(),
    }
}

/// instantiationToken derived from the interface (see [`description::token`]).
pub fn token() -> &'static str {
    static TOKEN: OnceLock<String> = OnceLock::new();
    TOKEN
        .get_or_init(|| description::token(&INFO, UNITS, &types(), &variables(), Some(&exchange())))
}

/// The complete FMI 3.0 modelDescription.xml.
pub fn model_description() -> String {
    let me = exchange();
    description::render(&INFO, UNITS, &types(), &variables(), Some(&me), token())
}
