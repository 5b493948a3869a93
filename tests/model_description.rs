//! The checked-in modelDescription.xml equals the generated one, and follows the FMI 2.0 rules
//! that masters and checkers trip over.

use std::collections::{BTreeMap, BTreeSet};

use escooter::fmi2::model_description::{guid, model_description};
use quick_xml::events::Event;
use quick_xml::Reader;

#[derive(Debug, Default, Clone)]
struct Var {
    attrs: BTreeMap<String, String>,
    kind: String,
    typed: BTreeMap<String, String>,
}

struct Parsed {
    root: BTreeMap<String, String>,
    units: BTreeMap<String, BTreeSet<String>>,
    vars: Vec<Var>,
    outputs: Vec<usize>,
    /// The `dependencies` attribute of each output, in the order of `outputs`.
    output_dependencies: Vec<String>,
    initial_unknowns: Vec<usize>,
    derivatives: Vec<usize>,
    model_exchange: Option<BTreeMap<String, String>>,
    categories: Vec<String>,
}

fn attrs(e: &quick_xml::events::BytesStart) -> BTreeMap<String, String> {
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

fn parse(xml: &str) -> Parsed {
    let mut r = Reader::from_str(xml);
    let mut p = Parsed {
        root: BTreeMap::new(),
        units: BTreeMap::new(),
        vars: vec![],
        outputs: vec![],
        output_dependencies: vec![],
        initial_unknowns: vec![],
        derivatives: vec![],
        model_exchange: None,
        categories: vec![],
    };
    let mut section = String::new();
    let mut unit = String::new();
    loop {
        match r.read_event().unwrap() {
            Event::Eof => break,
            Event::Start(e) | Event::Empty(e) => {
                let name = String::from_utf8(e.name().as_ref().to_vec()).unwrap();
                let a = attrs(&e);
                match name.as_str() {
                    "fmiModelDescription" => p.root = a,
                    "ModelExchange" => p.model_exchange = Some(a),
                    "Unit" => {
                        unit = a["name"].clone();
                        p.units.insert(unit.clone(), BTreeSet::new());
                    }
                    "DisplayUnit" => {
                        p.units.get_mut(&unit).unwrap().insert(a["name"].clone());
                    }
                    "Category" => p.categories.push(a["name"].clone()),
                    "ScalarVariable" => p.vars.push(Var {
                        attrs: a,
                        ..Var::default()
                    }),
                    "Real" | "Integer" | "Boolean" | "String" if section.is_empty() => {
                        let v = p.vars.last_mut().unwrap();
                        v.kind = name.clone();
                        v.typed = a;
                    }
                    "Outputs" | "InitialUnknowns" | "Derivatives" => section = name.clone(),
                    "Unknown" => {
                        let i: usize = a["index"].parse().unwrap();
                        match section.as_str() {
                            "Outputs" => {
                                p.outputs.push(i);
                                p.output_dependencies
                                    .push(a.get("dependencies").cloned().unwrap_or_default());
                            }
                            "InitialUnknowns" => p.initial_unknowns.push(i),
                            "Derivatives" => p.derivatives.push(i),
                            _ => {}
                        }
                    }
                    _ => {}
                }
            }
            _ => {}
        }
    }
    p
}

#[test]
fn checked_in_copy_equals_the_generated_one() {
    let checked_in = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/modelDescription/modelDescription.xml"
    ))
    .expect("modelDescription/modelDescription.xml is checked in");
    assert!(
        checked_in == model_description(),
        "modelDescription/modelDescription.xml is stale: run tools/build-fmu and commit it"
    );
}

#[test]
fn guid_is_derived_from_the_content() {
    let p = parse(&model_description());
    assert_eq!(p.root["guid"], guid());
    // The scooter's own generator (each unit FMU names its own).
    assert_eq!(
        p.root["generationTool"],
        concat!("escooter-fmu ", env!("CARGO_PKG_VERSION"))
    );
    assert_eq!(guid(), guid());
    let g = guid();
    assert_eq!(g.len(), 38);
    assert!(g.starts_with('{') && g.ends_with('}'));
    // The digest covers the description: editing it would change the GUID.
    let edited = model_description().replace("feet.a_z", "feet.a_zz");
    assert_ne!(
        sha_guid(&edited.replace(guid(), "")),
        sha_guid(&model_description().replace(guid(), ""))
    );
}

fn sha_guid(s: &str) -> String {
    use sha2::{Digest, Sha256};
    format!("{:x}", Sha256::digest(s.as_bytes()))
}

#[test]
fn every_output_is_in_the_model_structure() {
    let p = parse(&model_description());
    let outputs: Vec<usize> = (1..=p.vars.len())
        .filter(|&i| p.vars[i - 1].attrs["causality"] == "output")
        .collect();
    assert!(!outputs.is_empty());
    assert_eq!(p.outputs, outputs);
    // Derivatives: one per continuous state, each a variable with a `derivative` attribute
    // naming its state, in the order of the state vector.
    let states: Vec<usize> = p
        .derivatives
        .iter()
        .map(|&d| p.vars[d - 1].typed["derivative"].parse().unwrap())
        .collect();
    let state_vrs: Vec<String> = states
        .iter()
        .map(|&i| p.vars[i - 1].attrs["valueReference"].clone())
        .collect();
    let expected_vrs: Vec<String> = escooter::fmi2::variables::STATE_VRS
        .iter()
        .map(|vr| vr.to_string())
        .collect();
    assert_eq!(state_vrs, expected_vrs);
    assert_eq!(p.root["numberOfEventIndicators"], "2");
    // InitialUnknowns: outputs and calculated parameters with initial calculated/approx, and
    // (Model Exchange) the states and their derivatives, ascending (FMI 2.0 §2.2.8).
    let expected: Vec<usize> = (1..=p.vars.len())
        .filter(|&i| {
            let a = &p.vars[i - 1].attrs;
            let unknown = matches!(a["causality"].as_str(), "output" | "calculatedParameter")
                || p.derivatives.contains(&i)
                || states.contains(&i);
            unknown
                && matches!(
                    a.get("initial").map(String::as_str),
                    Some("calculated" | "approx")
                )
        })
        .collect();
    assert_eq!(p.initial_unknowns, expected);
}

#[test]
fn variables_follow_the_attribute_rules() {
    let p = parse(&model_description());
    let mut names = BTreeSet::new();
    let mut vrs = BTreeSet::new();
    for v in &p.vars {
        let a = &v.attrs;
        let name = &a["name"];
        assert!(names.insert(name.clone()), "duplicate name {name}");
        assert!(
            vrs.insert((v.kind.clone(), a["valueReference"].clone())),
            "duplicate vr {name}"
        );
        assert!(!a["description"].is_empty(), "{name} has no description");
        let causality = a["causality"].as_str();
        let variability = a.get("variability").map(String::as_str);
        let initial = a.get("initial").map(String::as_str);
        let start = v.typed.get("start");
        match causality {
            "parameter" => {
                assert!(matches!(variability, Some("fixed" | "tunable")), "{name}");
                assert_eq!(initial, Some("exact"), "{name}");
                assert!(start.is_some(), "parameter {name} needs a start value");
            }
            "calculatedParameter" | "output" => {
                assert!(
                    start.is_none(),
                    "calculated {name} must not have a start value"
                );
                assert_eq!(initial, Some("calculated"), "{name}");
            }
            "input" => {
                assert!(start.is_some(), "input {name} needs a start value");
                assert!(initial.is_none(), "{name}");
            }
            "local" => {
                // The continuous states and their derivatives of Model Exchange.
                assert_eq!(variability, Some("continuous"), "{name}");
                assert_eq!(initial, Some("calculated"), "{name}");
                assert!(
                    start.is_none(),
                    "calculated {name} must not have a start value"
                );
            }
            other => panic!("unexpected causality {other} of {name}"),
        }
        if v.kind != "Real" && causality == "output" {
            assert_eq!(variability, Some("discrete"), "{name}");
        }
        if let Some(unit) = v.typed.get("unit") {
            let displays = p
                .units
                .get(unit)
                .unwrap_or_else(|| panic!("{name}: undefined unit {unit}"));
            if let Some(d) = v.typed.get("displayUnit") {
                assert!(displays.contains(d), "{name}: undefined display unit {d}");
            }
        } else {
            assert!(v.kind != "Real", "Real {name} has no unit");
        }
    }
    let speed = p.vars.iter().find(|v| v.attrs["name"] == "speed").unwrap();
    assert_eq!(speed.typed["displayUnit"], "km/h");
    let alpha = p
        .vars
        .iter()
        .find(|v| v.attrs["name"] == "fork.alpha0")
        .unwrap();
    assert_eq!(alpha.typed["displayUnit"], "deg");
}

#[test]
fn spec_names_are_all_there() {
    let p = parse(&model_description());
    let names: BTreeSet<_> = p.vars.iter().map(|v| v.attrs["name"].clone()).collect();
    let spec = "road_height speed frame.mass rider.mass tire.mass geometry.wheelbase body.x_cg body.z_cg \
        body.I_pitch fork.alpha0 tire.k tire.d tire.liftoff suspension.k suspension.zeta suspension.d \
        feet.x feet.z seat.x seat.z hands.x hands.z g road.phi0 road.seed road.amplitude road.length \
        road.omega_min road.omega_max road.waviness health.exposure feet.a_z feet.a_x seat.a_z seat.a_x \
        hands.a_z hands.a_x feet.awz feet.awx feet.awz_rms feet.awx_rms feet.a_v feet.vdv_z feet.vdv_x \
        feet.mtvv_z feet.mtvv_x feet.crest_z seat.awz seat.awx seat.awz_rms seat.awx_rms seat.a_v \
        seat.vdv_z seat.vdv_x seat.mtvv_z seat.mtvv_x seat.crest_z comfort.index comfort.category \
        health.index health.zone body.z body.pitch wheel_front.z tire.front_force tire.rear_force \
        tire.front_contact tire.rear_contact fork.horizontal_force distance road.front road.rear";
    for n in spec.split_whitespace() {
        assert!(names.contains(n), "documented variable {n} is missing");
    }
    assert!(p.categories.contains(&"logStatusError".to_string()));
}

#[test]
fn variables_page_is_generated_from_the_table() {
    let page =
        std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/docs/variables.md")).unwrap();
    let table = escooter::fmi2::documentation::variables_markdown();
    // The generated table is the page's end: no stale rows after it.
    assert!(
        page.ends_with(&table),
        "docs/variables.md is stale: replace its table with `package_fmu variables-markdown`"
    );
}

#[test]
fn output_dependencies_in_the_xml_name_the_inputs() {
    let p = parse(&model_description());
    // road_height and speed are variables 1 and 2.
    assert_eq!(p.vars[0].attrs["name"], "road_height");
    assert_eq!(p.vars[1].attrs["name"], "speed");
    let deps = |name: &str| -> BTreeSet<usize> {
        let k = p
            .outputs
            .iter()
            .position(|&i| p.vars[i - 1].attrs["name"] == name)
            .unwrap_or_else(|| panic!("{name} is no output"));
        p.output_dependencies[k]
            .split_whitespace()
            .map(|d| d.parse().unwrap())
            .collect()
    };
    let inputs =
        |name: &str| -> Vec<usize> { deps(name).into_iter().filter(|&i| i <= 2).collect() };
    assert_eq!(inputs("tire.front_force"), [1, 2], "depends on both inputs");
    assert_eq!(inputs("feet.a_z"), [2], "accelerations depend on speed");
    assert_eq!(
        inputs("road.front"),
        [1],
        "road.front depends on road_height"
    );
    assert_eq!(inputs("feet.awz_rms"), [0; 0], "no direct feedthrough");
    // Model Exchange: the motion depends on the mechanical states and the distance, the ISO
    // results on the filter and integral states; every listed known is an input or a state.
    let states: BTreeSet<usize> = p
        .derivatives
        .iter()
        .map(|&d| p.vars[d - 1].typed["derivative"].parse().unwrap())
        .collect();
    let index = |name: &str| 1 + p.vars.iter().position(|v| v.attrs["name"] == name).unwrap();
    for (output, state) in [
        ("feet.a_z", "body.pitch_rate"),
        ("feet.a_z", "distance"),
        ("tire.rear_force", "body.z"),
        ("feet.awz", "filter.wk_heave[3]"),
        ("feet.awz_rms", "feet.awz_int2"),
        ("health.index", "feet.awx_int2"),
    ] {
        assert!(deps(output).contains(&index(state)), "{output} on {state}");
    }
    for &i in &p.outputs {
        let name = &p.vars[i - 1].attrs["name"];
        assert!(
            deps(name).iter().all(|d| *d <= 2 || states.contains(d)),
            "{name} lists a known that is neither an input nor a state"
        );
    }
    assert!(!deps("feet.awz").contains(&index("body.z")));
}

#[test]
fn model_exchange_is_declared() {
    let p = parse(&model_description());
    let me = p.model_exchange.expect("a ModelExchange element");
    assert_eq!(me["modelIdentifier"], "escooter");
    assert_eq!(me["providesDirectionalDerivative"], "true");
    assert_eq!(me["completedIntegratorStepNotNeeded"], "false");
    assert_eq!(p.derivatives.len(), escooter::model::continuous::STATES);
    for &d in &p.derivatives {
        let v = &p.vars[d - 1];
        let state = &p.vars[v.typed["derivative"].parse::<usize>().unwrap() - 1];
        assert_eq!(v.attrs["name"], format!("der({})", state.attrs["name"]));
        assert_eq!(state.attrs["variability"], "continuous");
    }
}
