//! FMI 3.0 modelDescription.xml of any model, rendered from the same [`ScalarVariable`]s as
//! FMI 2.0's (with each variable's FMI 3.0 type, and Model Exchange's states and event
//! indicators when the model has them), and the instantiation token derived from it.

use std::io::Cursor;

use quick_xml::events::{BytesDecl, BytesEnd, BytesStart, Event};
use quick_xml::Writer;

use super::slave::Type3;
use crate::fmi2::description::{ModelInfo, ScalarVariable, Start, Unit};
use crate::fmi2::logging::Category;
use crate::fmi2::value::Value;

/// An enumeration type: name, description and its items (name, value, description).
#[derive(Clone, Debug)]
pub struct EnumerationType {
    /// Type name, the variables' declaredType.
    pub name: &'static str,
    /// One-line description.
    pub description: &'static str,
    /// Items: name, value, description.
    pub items: &'static [(&'static str, i32, &'static str)],
}

/// One ModelVariables entry of FMI 3.0.
#[derive(Clone, Debug)]
pub struct Variable3 {
    /// The variable as FMI 2.0 declares it.
    pub base: ScalarVariable,
    /// Its FMI 3.0 type.
    pub type3: Type3,
    /// The enumeration type of an Enumeration.
    pub declared_type: Option<&'static str>,
}

fn format_real(x: f64) -> String {
    // Shortest representation that reads back to the same f64.
    format!("{x:?}")
}

fn element<'a>(name: &'a str, attrs: &[(&str, String)]) -> BytesStart<'a> {
    let mut e = BytesStart::new(name);
    for (k, v) in attrs {
        e.push_attribute((*k, v.as_str()));
    }
    e
}

fn bound(type3: Type3, x: f64) -> String {
    match type3 {
        _ if x == 0.0 => "0".into(),
        Type3::Int32 | Type3::Enumeration => (x as i64).to_string(),
        _ => format_real(x),
    }
}

/// What Model Exchange adds to a description: the continuous states and the event indicators.
#[derive(Clone, Debug)]
pub struct Exchange3 {
    /// The continuous states in order: value references of each state and of its derivative.
    pub states: Vec<(u32, u32)>,
    /// Value references of the event indicators, in order.
    pub event_indicators: Vec<u32>,
}

/// The ModelExchange element's capability flags: as FMI 2.0's (no FMU states, directional
/// derivatives, a completed-step call the model needs for MTVV), and adjoint derivatives
/// from the same Jacobian.
const MODEL_EXCHANGE: &[(&str, &str)] = &[
    ("needsExecutionTool", "false"),
    ("canBeInstantiatedOnlyOncePerProcess", "false"),
    ("canGetAndSetFMUState", "false"),
    ("canSerializeFMUState", "false"),
    ("providesDirectionalDerivatives", "true"),
    ("providesAdjointDerivatives", "true"),
    ("providesPerElementDependencies", "false"),
    ("needsCompletedIntegratorStep", "true"),
    ("providesEvaluateDiscreteStates", "false"),
];

/// The CoSimulation element's capability flags.
const CO_SIMULATION: &[(&str, &str)] = &[
    ("needsExecutionTool", "false"),
    ("canBeInstantiatedOnlyOncePerProcess", "false"),
    ("canGetAndSetFMUState", "true"),
    ("canSerializeFMUState", "true"),
    ("providesDirectionalDerivatives", "false"),
    ("providesAdjointDerivatives", "false"),
    ("providesPerElementDependencies", "false"),
    ("canHandleVariableCommunicationStepSize", "true"),
    ("maxOutputDerivativeOrder", "0"),
    ("providesIntermediateUpdate", "false"),
    ("mightReturnEarlyFromDoStep", "false"),
    ("canReturnEarlyAfterIntermediateUpdate", "false"),
    ("hasEventMode", "false"),
    ("providesEvaluateDiscreteStates", "false"),
];

/// The XML with a given instantiation token, declaring Model Exchange too when `me` is given.
pub fn render(
    info: &ModelInfo,
    units: &[Unit],
    types: &[EnumerationType],
    vars: &[Variable3],
    me: Option<&Exchange3>,
    token: &str,
) -> String {
    let mut w = Writer::new_with_indent(Cursor::new(Vec::new()), b' ', 2);
    let mut write = |ev: Event| w.write_event(ev).expect("writing to memory cannot fail");
    write(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)));
    write(Event::Start(element(
        "fmiModelDescription",
        &[
            ("fmiVersion", "3.0".into()),
            ("modelName", info.model_name.into()),
            ("instantiationToken", token.into()),
            ("description", info.description.into()),
            ("version", env!("CARGO_PKG_VERSION").into()),
            ("generationTool", info.generation_tool.into()),
            ("variableNamingConvention", "structured".into()),
        ],
    )));
    let interface = |flags: &[(&'static str, &str)]| {
        let mut attrs = vec![("modelIdentifier", info.model_identifier.to_string())];
        attrs.extend(flags.iter().map(|(k, v)| (*k, v.to_string())));
        attrs
    };
    if me.is_some() {
        write(Event::Empty(element(
            "ModelExchange",
            &interface(MODEL_EXCHANGE),
        )));
    }
    write(Event::Empty(element(
        "CoSimulation",
        &interface(CO_SIMULATION),
    )));
    write(Event::Start(BytesStart::new("UnitDefinitions")));
    for (name, exponents, displays) in units {
        write(Event::Start(element("Unit", &[("name", name.to_string())])));
        if let Some([kg, m, s, rad]) = exponents {
            let attrs: Vec<_> = [("kg", kg), ("m", m), ("s", s), ("rad", rad)]
                .into_iter()
                .filter(|(_, e)| **e != 0)
                .map(|(k, e)| (k, e.to_string()))
                .collect();
            write(Event::Empty(element("BaseUnit", &attrs)));
        }
        for (d, factor) in *displays {
            write(Event::Empty(element(
                "DisplayUnit",
                &[("name", d.to_string()), ("factor", format_real(*factor))],
            )));
        }
        write(Event::End(BytesEnd::new("Unit")));
    }
    write(Event::End(BytesEnd::new("UnitDefinitions")));
    let float_types = float_types(vars);
    if !types.is_empty() || !float_types.is_empty() {
        write(Event::Start(BytesStart::new("TypeDefinitions")));
        for (name, unit, display) in &float_types {
            let mut attrs = vec![("name", name.clone()), ("unit", unit.to_string())];
            if let Some(d) = display {
                attrs.push(("displayUnit", d.to_string()));
            }
            write(Event::Empty(element("Float64Type", &attrs)));
        }
        for t in types {
            write(Event::Start(element(
                "EnumerationType",
                &[
                    ("name", t.name.to_string()),
                    ("description", t.description.to_string()),
                ],
            )));
            for (name, value, description) in t.items {
                write(Event::Empty(element(
                    "Item",
                    &[
                        ("name", name.to_string()),
                        ("value", value.to_string()),
                        ("description", description.to_string()),
                    ],
                )));
            }
            write(Event::End(BytesEnd::new("EnumerationType")));
        }
        write(Event::End(BytesEnd::new("TypeDefinitions")));
    }
    write(Event::Start(BytesStart::new("LogCategories")));
    for category in Category::ALL {
        write(Event::Empty(element(
            "Category",
            &[
                ("name", category.name().to_string()),
                (
                    "description",
                    category.description().replace("fmi2", "fmi3"),
                ),
            ],
        )));
    }
    write(Event::End(BytesEnd::new("LogCategories")));
    let [start, stop, step] = info.default_experiment;
    write(Event::Empty(element(
        "DefaultExperiment",
        &[
            ("startTime", start.into()),
            ("stopTime", stop.into()),
            ("stepSize", step.into()),
        ],
    )));
    write(Event::Start(BytesStart::new("ModelVariables")));
    for v in vars {
        let state = me.and_then(|m| m.states.iter().find(|(_, d)| *d == v.base.vr));
        write(Event::Empty(variable(v, state.map(|(x, _)| *x))));
    }
    write(Event::End(BytesEnd::new("ModelVariables")));
    write(Event::Start(BytesStart::new("ModelStructure")));
    for v in vars.iter().filter(|v| v.base.causality == "output") {
        let deps: Vec<String> = v.base.dependencies.iter().map(u32::to_string).collect();
        write(Event::Empty(element(
            "Output",
            &[
                ("valueReference", v.base.vr.to_string()),
                ("dependencies", deps.join(" ")),
            ],
        )));
    }
    let states = me.map_or(&[][..], |m| &m.states[..]);
    for (_, derivative) in states {
        write(Event::Empty(element(
            "ContinuousStateDerivative",
            &[("valueReference", derivative.to_string())],
        )));
    }
    // Outputs and calculated parameters are initial unknowns, and in Model Exchange the states
    // and their derivatives, in the order of ModelVariables; no `dependencies` attribute means
    // "depends on all knowns", which is always true.
    let in_states = |vr: u32| states.iter().any(|&(x, d)| x == vr || d == vr);
    for v in vars.iter().filter(|v| {
        matches!(v.base.causality, "output" | "calculatedParameter") || in_states(v.base.vr)
    }) {
        write(Event::Empty(element(
            "InitialUnknown",
            &[("valueReference", v.base.vr.to_string())],
        )));
    }
    for z in me.map_or(&[][..], |m| &m.event_indicators[..]) {
        write(Event::Empty(element(
            "EventIndicator",
            &[("valueReference", z.to_string())],
        )));
    }
    write(Event::End(BytesEnd::new("ModelStructure")));
    write(Event::End(BytesEnd::new("fmiModelDescription")));
    let mut xml = String::from_utf8(w.into_inner().into_inner()).expect("XML is UTF-8");
    xml.push('\n');
    xml
}

/// The name of the Float64Type that carries a variable's unit and display unit.
fn float_type(v: &Variable3) -> Option<String> {
    let unit = v.base.unit.filter(|_| v.type3 == Type3::Float64)?;
    Some(match v.base.display_unit {
        Some(d) => format!("{unit} ({d})"),
        None => unit.to_string(),
    })
}

/// One Float64Type per unit and display unit in use, in order of first use. Variables name
/// their unit through these rather than with a `unit` attribute of their own: both are FMI
/// 3.0, and the Rust `fmi` crate (0.8) reads only the first.
fn float_types(vars: &[Variable3]) -> Vec<(String, &'static str, Option<&'static str>)> {
    let mut out: Vec<(String, &'static str, Option<&'static str>)> = Vec::new();
    for v in vars {
        if let (Some(name), Some(unit)) = (float_type(v), v.base.unit) {
            if !out.iter().any(|(n, ..)| *n == name) {
                out.push((name, unit, v.base.display_unit));
            }
        }
    }
    out
}

/// A ModelVariables element: the attributes of FMI 2.0's ScalarVariable and of its type
/// element on one element named after the FMI 3.0 type; a state derivative names its state
/// (`derivative`, by value reference in FMI 3.0).
fn variable(v: &Variable3, state: Option<u32>) -> BytesStart<'static> {
    let b = &v.base;
    let mut attrs = vec![
        ("name", b.name.to_string()),
        ("valueReference", b.vr.to_string()),
        ("description", b.description.to_string()),
        ("causality", b.causality.to_string()),
        ("variability", b.variability.to_string()),
    ];
    if let Some(initial) = b.initial {
        attrs.push(("initial", initial.to_string()));
    }
    if let Some(t) = v.declared_type {
        attrs.push(("declaredType", t.to_string()));
    } else if let Some(t) = float_type(v) {
        attrs.push(("declaredType", t));
    }
    // An enumeration's range is its items.
    if v.type3 != Type3::Enumeration {
        if let Some(lo) = b.min {
            attrs.push(("min", bound(v.type3, lo)));
        }
        if let Some(hi) = b.max {
            attrs.push(("max", bound(v.type3, hi)));
        }
    }
    if let Some(x) = state {
        attrs.push(("derivative", x.to_string()));
    }
    if let Some(start) = &b.start {
        attrs.push((
            "start",
            match start {
                Start::Value(Value::Real(x)) => format_real(*x),
                Start::Value(Value::Integer(i)) => i.to_string(),
                Start::Value(Value::Boolean(b)) => b.to_string(),
                Start::Text(s) => s.clone(),
            },
        ));
    }
    let mut e = BytesStart::new(v.type3.tag());
    for (k, value) in &attrs {
        e.push_attribute((*k, value.as_str()));
    }
    e.into_owned()
}

/// Instantiation token derived from the interface, as FMI 2.0's GUID: a hash of the
/// description rendered without a token.
pub fn token(
    info: &ModelInfo,
    units: &[Unit],
    types: &[EnumerationType],
    vars: &[Variable3],
    me: Option<&Exchange3>,
) -> String {
    crate::fmi2::description::guid_of(&render(info, units, types, vars, me, ""))
}
