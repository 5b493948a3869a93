//! The FMI 3.0 modelDescription.xml: its checked-in copy equals the generated one, and it
//! declares the FMI 2.0 description's variables (names, value references, causality,
//! variability, units, ranges, starts) with FMI 3.0 types, the two integer choices as
//! enumerations whose items the model accepts, the FMI 2.0 description's dependencies, and
//! both interfaces with Model Exchange's states, derivatives and event indicators.

use std::collections::BTreeMap;

use escooter::fmi2::model_description::{guid, model_description as fmi2_description};
use escooter::fmi3::scooter::{model_description, token};
use escooter::model::iso2631::HealthEquation;
use escooter::model::road::AmplitudeConvention;
use quick_xml::events::{BytesStart, Event};
use quick_xml::Reader;

type Attrs = BTreeMap<String, String>;

fn attrs(e: &BytesStart) -> Attrs {
    e.attributes()
        .map(|a| {
            let a = a.unwrap();
            (
                String::from_utf8(a.key.as_ref().to_vec()).unwrap(),
                a.unescape_value().unwrap().into_owned(),
            )
        })
        .collect()
}

/// Every element with its attributes and its parent's name, in document order.
fn elements(xml: &str) -> Vec<(String, String, Attrs)> {
    let mut r = Reader::from_str(xml);
    let (mut stack, mut out) = (vec![String::new()], Vec::new());
    loop {
        match r.read_event().unwrap() {
            Event::Start(e) => {
                let name = String::from_utf8(e.name().as_ref().to_vec()).unwrap();
                out.push((name.clone(), stack.last().unwrap().clone(), attrs(&e)));
                stack.push(name);
            }
            Event::Empty(e) => {
                let name = String::from_utf8(e.name().as_ref().to_vec()).unwrap();
                out.push((name, stack.last().unwrap().clone(), attrs(&e)));
            }
            Event::End(_) => {
                stack.pop();
            }
            Event::Eof => return out,
            _ => {}
        }
    }
}

/// FMI 2.0 ScalarVariables: the variable's attributes merged with its type element's, and
/// the type's name.
fn fmi2_variables() -> Vec<(String, Attrs)> {
    let mut vars: Vec<(String, Attrs)> = Vec::new();
    for (name, parent, a) in elements(&fmi2_description()) {
        if name == "ScalarVariable" {
            vars.push((String::new(), a));
        } else if parent == "ScalarVariable" {
            let (kind, merged) = vars.last_mut().unwrap();
            *kind = name;
            merged.extend(a);
        }
    }
    vars
}

/// FMI 3.0 variables, with the unit and display unit of their Float64Type filled in.
fn fmi3_variables() -> Vec<(String, Attrs)> {
    let all = elements(&model_description());
    let float_types: BTreeMap<String, Attrs> = all
        .iter()
        .filter(|(name, parent, _)| name == "Float64Type" && parent == "TypeDefinitions")
        .map(|(_, _, a)| (a["name"].clone(), a.clone()))
        .collect();
    all.into_iter()
        .filter(|(_, parent, _)| parent == "ModelVariables")
        .map(|(name, _, mut a)| {
            assert!(!a.contains_key("unit"), "units come with the declared type");
            if let Some(t) = a.get("declaredType").and_then(|t| float_types.get(t)) {
                for key in ["unit", "displayUnit"] {
                    if let Some(x) = t.get(key) {
                        a.insert(key.to_string(), x.clone());
                    }
                }
            }
            (name, a)
        })
        .collect()
}

#[test]
fn checked_in_copy_equals_the_generated_one() {
    let checked_in = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/modelDescription/fmi3.xml"
    ))
    .expect("modelDescription/fmi3.xml is checked in");
    assert!(
        checked_in == model_description(),
        "modelDescription/fmi3.xml is stale: run tools/build-fmu and commit it"
    );
}

#[test]
fn header_and_capabilities() {
    let all = elements(&model_description());
    let root = &all[0].2;
    assert_eq!(all[0].0, "fmiModelDescription");
    assert_eq!(root["fmiVersion"], "3.0");
    assert_eq!(root["instantiationToken"], token());
    assert_eq!(
        root["generationTool"],
        concat!("escooter-fmu ", env!("CARGO_PKG_VERSION"))
    );
    assert_ne!(token(), guid(), "a token of its own: the interfaces differ");
    let cs = &all
        .iter()
        .find(|e| e.0 == "CoSimulation")
        .expect("CoSimulation")
        .2;
    assert_eq!(cs["modelIdentifier"], "escooter");
    for (flag, value) in [
        ("canHandleVariableCommunicationStepSize", "true"),
        ("canGetAndSetFMUState", "true"),
        ("canSerializeFMUState", "true"),
        ("providesIntermediateUpdate", "false"),
        ("mightReturnEarlyFromDoStep", "false"),
        ("hasEventMode", "false"),
        ("providesDirectionalDerivatives", "false"),
    ] {
        assert_eq!(cs[flag], value, "{flag}");
    }
    let names: Vec<&str> = all.iter().map(|e| e.0.as_str()).collect();
    let (me_at, cs_at) = (
        names.iter().position(|n| *n == "ModelExchange"),
        names.iter().position(|n| *n == "CoSimulation"),
    );
    assert!(
        me_at.expect("ModelExchange") < cs_at.unwrap(),
        "the schema's order"
    );
    let me = &all[me_at.unwrap()].2;
    assert_eq!(me["modelIdentifier"], "escooter");
    for (flag, value) in [
        // As FMI 2.0's Model Exchange: no FMU states, directional derivatives, completed
        // steps needed (MTVV is sampled there).
        ("canGetAndSetFMUState", "false"),
        ("canSerializeFMUState", "false"),
        ("providesDirectionalDerivatives", "true"),
        ("providesAdjointDerivatives", "true"),
        ("needsCompletedIntegratorStep", "true"),
        ("providesEvaluateDiscreteStates", "false"),
        ("providesPerElementDependencies", "false"),
    ] {
        assert_eq!(me[flag], value, "{flag}");
    }
}

/// Model Exchange over FMI 2.0's states, derivatives and event indicators: each derivative
/// names its state by value reference, ContinuousStateDerivative lists them in FMI 2.0's
/// Derivatives order, and the EventIndicator elements name the indicator variables.
#[test]
fn model_exchange_states_and_event_indicators() {
    let (v2, v3) = (fmi2_variables(), fmi3_variables());
    let vr_of = |index: &str| v2[index.parse::<usize>().unwrap() - 1].1["valueReference"].clone();
    let by_vr = |vr: &str| v3.iter().find(|v| v.1["valueReference"] == vr).unwrap();
    let mut derivatives = 0;
    for (_, a2) in &v2 {
        let Some(index) = a2.get("derivative") else {
            continue;
        };
        let (_, a3) = by_vr(&a2["valueReference"]);
        assert_eq!(a3["derivative"], vr_of(index), "{}", a2["name"]);
        derivatives += 1;
    }
    assert_eq!(derivatives, escooter::model::continuous::STATES);
    assert_eq!(
        v3.iter().filter(|v| v.1.contains_key("derivative")).count(),
        escooter::model::continuous::STATES
    );
    let (xml2, xml3) = (fmi2_description(), model_description());
    let listed2: Vec<String> = elements(&xml2)
        .into_iter()
        .filter(|(name, parent, _)| name == "Unknown" && parent == "Derivatives")
        .map(|(_, _, a)| vr_of(&a["index"]))
        .collect();
    let listed3: Vec<String> = elements(&xml3)
        .into_iter()
        .filter(|(name, _, _)| name == "ContinuousStateDerivative")
        .map(|(_, _, a)| a["valueReference"].clone())
        .collect();
    assert_eq!(listed3, listed2);
    let indicators: Vec<String> = elements(&xml3)
        .into_iter()
        .filter(|(name, _, _)| name == "EventIndicator")
        .map(|(_, _, a)| by_vr(&a["valueReference"]).1["name"].clone())
        .collect();
    assert_eq!(indicators, ["tire.front_indicator", "tire.rear_indicator"]);
    let root2 = &elements(&xml2)[0].2;
    assert_eq!(
        root2["numberOfEventIndicators"],
        indicators.len().to_string()
    );
    for name in &indicators {
        let (kind, a) = v3.iter().find(|v| &v.1["name"] == name).unwrap();
        assert_eq!(kind, "Float64");
        assert_eq!(
            (a["causality"].as_str(), a["variability"].as_str()),
            ("local", "continuous")
        );
    }
}

#[test]
fn the_fmi2_variables_with_fmi3_types() {
    let (v2, v3) = (fmi2_variables(), fmi3_variables());
    assert_eq!(v3[0].0, "Float64");
    assert_eq!(v3[0].1["name"], "time");
    assert_eq!(v3[0].1["causality"], "independent");
    assert_eq!(v3[0].1["unit"], "s");
    assert_eq!(
        v2.len() + 1,
        v3.len(),
        "the independent variable and the table"
    );
    let enumerations = ["road.amplitude", "health.equation"];
    for ((kind2, a2), (kind3, a3)) in v2.iter().zip(&v3[1..]) {
        let name = &a2["name"];
        let want = match kind2.as_str() {
            "Real" => "Float64",
            "Integer" if enumerations.contains(&name.as_str()) => "Enumeration",
            "Integer" => "Int32",
            "Boolean" => "Boolean",
            other => panic!("{name}: FMI 2.0 type {other}"),
        };
        assert_eq!(kind3, want, "{name}");
        for key in [
            "name",
            "valueReference",
            "description",
            "causality",
            "variability",
            "initial",
            "unit",
            "displayUnit",
            "start",
        ] {
            assert_eq!(a2.get(key), a3.get(key), "{name}: {key}");
        }
        if want != "Enumeration" {
            assert_eq!(a2.get("min"), a3.get("min"), "{name}: min");
            assert_eq!(a2.get("max"), a3.get("max"), "{name}: max");
        }
    }
}

#[test]
fn enumerations_list_exactly_the_codes_the_model_accepts() {
    let all = elements(&model_description());
    let items = |ty: &str| -> Vec<i32> {
        let mut in_type = false;
        let mut values = Vec::new();
        for (name, parent, a) in &all {
            if name == "EnumerationType" {
                in_type = a["name"] == ty;
            } else if name == "Item" && parent == "EnumerationType" && in_type {
                values.push(a["value"].parse().unwrap());
            }
        }
        values
    };
    let declared = |var: &str| -> String {
        let v = fmi3_variables()
            .into_iter()
            .find(|v| v.1["name"] == var)
            .unwrap();
        assert_eq!(v.0, "Enumeration", "{var}");
        v.1["declaredType"].clone()
    };
    let amplitude = items(&declared("road.amplitude"));
    let health = items(&declared("health.equation"));
    assert_eq!(amplitude, vec![1, 2]);
    assert_eq!(health, vec![1, 2]);
    for code in -3..10 {
        assert_eq!(
            AmplitudeConvention::from_code(code).is_some(),
            amplitude.contains(&code),
            "road.amplitude {code}"
        );
        assert_eq!(
            HealthEquation::from_code(code).is_some(),
            health.contains(&code),
            "health.equation {code}"
        );
    }
}

#[test]
fn model_structure_is_fmi2s_by_value_reference() {
    // FMI 2.0 names variables by 1-based index, FMI 3.0 by value reference.
    let v2 = fmi2_variables();
    let vr_of = |index: &str| v2[index.parse::<usize>().unwrap() - 1].1["valueReference"].clone();
    let structure = |xml: &str, tag: &str, by_index: bool| -> Vec<(String, Vec<String>)> {
        elements(xml)
            .into_iter()
            .filter(|(name, parent, _)| {
                if by_index {
                    name == "Unknown" && parent == tag
                } else {
                    name == tag
                }
            })
            .map(|(_, _, a)| {
                let key = if by_index {
                    vr_of(&a["index"])
                } else {
                    a["valueReference"].clone()
                };
                let deps = a
                    .get("dependencies")
                    .map(|d| {
                        d.split_whitespace()
                            .map(|x| if by_index { vr_of(x) } else { x.to_string() })
                            .collect()
                    })
                    .unwrap_or_default();
                (key, deps)
            })
            .collect()
    };
    let (xml2, xml3) = (fmi2_description(), model_description());
    let outputs2 = structure(&xml2, "Outputs", true);
    assert!(!outputs2.is_empty());
    assert_eq!(outputs2, structure(&xml3, "Output", false));
    // Both lists have the outputs, the calculated parameters and Model Exchange's states and
    // derivatives.
    let initial2 = structure(&xml2, "InitialUnknowns", true);
    assert!(initial2.len() > outputs2.len() + 2 * 37 - 10);
    assert_eq!(initial2, structure(&xml3, "InitialUnknown", false));
}
