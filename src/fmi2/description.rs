//! modelDescription.xml of any model, rendered from its variable table, and the GUID derived
//! from it. Each model lists its variables as [`ScalarVariable`]s; nothing here knows a model.

use std::io::Cursor;

use quick_xml::events::{BytesDecl, BytesEnd, BytesStart, Event};
use quick_xml::Writer;
use sha2::{Digest, Sha256};

use super::logging::Category;
use super::value::{Kind, Type, Value};

/// A unit: name, SI exponents (kg, m, s, rad) where they are integers, display units (name,
/// factor).
pub type Unit = (
    &'static str,
    Option<[i32; 4]>,
    &'static [(&'static str, f64)],
);

/// A start value as written in the XML.
#[derive(Clone, Debug, PartialEq)]
pub enum Start {
    /// Real, Integer or Boolean.
    Value(Value),
    /// String.
    Text(String),
}

/// One ModelVariables entry.
#[derive(Clone, Debug)]
pub struct ScalarVariable {
    /// Structured name.
    pub name: &'static str,
    /// Value reference.
    pub vr: u32,
    /// Base type.
    pub kind: Type,
    /// causality attribute.
    pub causality: &'static str,
    /// variability attribute.
    pub variability: &'static str,
    /// initial attribute, where the standard allows one.
    pub initial: Option<&'static str>,
    /// Unit, if any.
    pub unit: Option<&'static str>,
    /// Display unit, if any.
    pub display_unit: Option<&'static str>,
    /// Lower bound, if any.
    pub min: Option<f64>,
    /// Upper bound, if any.
    pub max: Option<f64>,
    /// Start value, if any.
    pub start: Option<Start>,
    /// One-line description.
    pub description: &'static str,
    /// Value references of the inputs an output depends on directly (outputs only).
    pub dependencies: Vec<u32>,
}

/// What a model says about itself besides its variables.
#[derive(Clone, Debug)]
pub struct ModelInfo {
    /// modelName.
    pub model_name: &'static str,
    /// modelIdentifier (name of the shared library).
    pub model_identifier: &'static str,
    /// description attribute.
    pub description: &'static str,
    /// generationTool: the generator of this model's description, with its version.
    pub generation_tool: &'static str,
    /// canInterpolateInputs.
    pub can_interpolate_inputs: bool,
    /// DefaultExperiment start, stop and step size, as written.
    pub default_experiment: [&'static str; 3],
    /// Value references of the Real initial unknowns whose start depends on no known (no input,
    /// no parameter): declared with an empty `dependencies` list, so that a master finds no
    /// initialization loop through them.
    pub independent_at_start: &'static [u32],
}

/// What a model that also provides Model Exchange declares for it.
#[derive(Clone, Debug)]
pub struct ExchangeInfo {
    /// numberOfEventIndicators.
    pub event_indicators: usize,
    /// The continuous states in order: value references of each state and of its derivative.
    pub states: Vec<(u32, u32)>,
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

/// The XML of a Co-Simulation model with a given GUID.
pub fn render(info: &ModelInfo, units: &[Unit], vars: &[ScalarVariable], guid: &str) -> String {
    render_with(info, None, units, vars, guid)
}

/// The XML with a given GUID, declaring Model Exchange too when `me` is given.
pub fn render_with(
    info: &ModelInfo,
    me: Option<&ExchangeInfo>,
    units: &[Unit],
    vars: &[ScalarVariable],
    guid: &str,
) -> String {
    let mut w = Writer::new_with_indent(Cursor::new(Vec::new()), b' ', 2);
    let mut write = |ev: Event| w.write_event(ev).expect("writing to memory cannot fail");
    write(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)));
    let root = element(
        "fmiModelDescription",
        &[
            ("fmiVersion", "2.0".into()),
            ("modelName", info.model_name.into()),
            ("guid", guid.into()),
            ("description", info.description.into()),
            ("version", env!("CARGO_PKG_VERSION").into()),
            ("generationTool", info.generation_tool.into()),
            ("variableNamingConvention", "structured".into()),
            (
                "numberOfEventIndicators",
                me.map_or(0, |m| m.event_indicators).to_string(),
            ),
        ],
    );
    write(Event::Start(root));
    if me.is_some() {
        write(Event::Empty(element(
            "ModelExchange",
            &[
                ("modelIdentifier", info.model_identifier.into()),
                ("needsExecutionTool", "false".into()),
                ("completedIntegratorStepNotNeeded", "false".into()),
                ("canBeInstantiatedOnlyOncePerProcess", "false".into()),
                ("canNotUseMemoryManagementFunctions", "true".into()),
                ("canGetAndSetFMUstate", "false".into()),
                ("canSerializeFMUstate", "false".into()),
                ("providesDirectionalDerivative", "true".into()),
            ],
        )));
    }
    write(Event::Empty(element(
        "CoSimulation",
        &[
            ("modelIdentifier", info.model_identifier.into()),
            ("needsExecutionTool", "false".into()),
            ("canHandleVariableCommunicationStepSize", "true".into()),
            (
                "canInterpolateInputs",
                info.can_interpolate_inputs.to_string(),
            ),
            ("maxOutputDerivativeOrder", "0".into()),
            ("canRunAsynchronuously", "false".into()),
            ("canBeInstantiatedOnlyOncePerProcess", "false".into()),
            ("canNotUseMemoryManagementFunctions", "true".into()),
            ("canGetAndSetFMUstate", "true".into()),
            ("canSerializeFMUstate", "true".into()),
            ("providesDirectionalDerivative", "false".into()),
        ],
    )));
    write(Event::Start(BytesStart::new("UnitDefinitions")));
    for (name, exponents, displays) in units {
        let unit = element("Unit", &[("name", name.to_string())]);
        write(Event::Start(unit));
        if let Some([kg, m, s, rad]) = exponents {
            let mut attrs = Vec::new();
            for (k, e) in [("kg", kg), ("m", m), ("s", s), ("rad", rad)] {
                if *e != 0 {
                    attrs.push((k, e.to_string()));
                }
            }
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
    write(Event::Start(BytesStart::new("LogCategories")));
    for category in Category::ALL {
        write(Event::Empty(element(
            "Category",
            &[
                ("name", category.name().to_string()),
                ("description", category.description().to_string()),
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
        let mut attrs = vec![
            ("name", v.name.to_string()),
            ("valueReference", v.vr.to_string()),
            ("description", v.description.to_string()),
            ("causality", v.causality.to_string()),
            ("variability", v.variability.to_string()),
        ];
        if let Some(initial) = v.initial {
            attrs.push(("initial", initial.to_string()));
        }
        write(Event::Start(element("ScalarVariable", &attrs)));
        let mut typed = Vec::new();
        if let Some(u) = v.unit {
            typed.push(("unit", u.to_string()));
        }
        if let Some(d) = v.display_unit {
            typed.push(("displayUnit", d.to_string()));
        }
        if let Some(lo) = v.min {
            typed.push(("min", range_bound(v.kind, lo)));
        }
        if let Some(hi) = v.max {
            typed.push(("max", range_bound(v.kind, hi)));
        }
        let state_of = me.and_then(|m| m.states.iter().find(|(_, d)| *d == v.vr));
        if let Some((state, _)) = state_of {
            typed.push(("derivative", position_of(vars, *state).to_string()));
        }
        if let Some(start) = &v.start {
            typed.push((
                "start",
                match start {
                    Start::Value(Value::Real(x)) => format_real(*x),
                    Start::Value(Value::Integer(i)) => i.to_string(),
                    Start::Value(Value::Boolean(b)) => b.to_string(),
                    Start::Text(s) => s.clone(),
                },
            ));
        }
        write(Event::Empty(element(v.kind.tag(), &typed)));
        write(Event::End(BytesEnd::new("ScalarVariable")));
    }
    write(Event::End(BytesEnd::new("ModelVariables")));
    write(Event::Start(BytesStart::new("ModelStructure")));
    let index_of = |pred: fn(&ScalarVariable) -> bool| -> Vec<usize> {
        vars.iter()
            .enumerate()
            .filter(|(_, v)| pred(v))
            .map(|(i, _)| i + 1)
            .collect()
    };
    let outputs = index_of(|v| v.causality == "output");
    write(Event::Start(BytesStart::new("Outputs")));
    for i in &outputs {
        let deps: Vec<String> = vars[i - 1]
            .dependencies
            .iter()
            .map(|&vr| position_of(vars, vr).to_string())
            .collect();
        write(Event::Empty(element(
            "Unknown",
            &[("index", i.to_string()), ("dependencies", deps.join(" "))],
        )));
    }
    write(Event::End(BytesEnd::new("Outputs")));
    // Outputs and calculated parameters are initial unknowns, and in Model Exchange the states
    // and their derivatives; no `dependencies` attribute means "depends on all knowns", which
    // is true but for `independent_at_start` (for the state derivatives too).
    let mut initial = index_of(|v| matches!(v.causality, "output" | "calculatedParameter"));
    if let Some(me) = me {
        write(Event::Start(BytesStart::new("Derivatives")));
        for &(state, derivative) in &me.states {
            let i = position_of(vars, derivative);
            write(Event::Empty(element(
                "Unknown",
                &[("index", i.to_string())],
            )));
            initial.extend([i, position_of(vars, state)]);
        }
        write(Event::End(BytesEnd::new("Derivatives")));
        initial.sort_unstable();
        initial.dedup();
    }
    write(Event::Start(BytesStart::new("InitialUnknowns")));
    for i in &initial {
        let mut attrs = vec![("index", i.to_string())];
        let v = &vars[i - 1];
        if v.kind == Type::Scalar(Kind::Real) && info.independent_at_start.contains(&v.vr) {
            attrs.push(("dependencies", String::new()));
        }
        write(Event::Empty(element("Unknown", &attrs)));
    }
    write(Event::End(BytesEnd::new("InitialUnknowns")));
    write(Event::End(BytesEnd::new("ModelStructure")));
    write(Event::End(BytesEnd::new("fmiModelDescription")));
    let mut xml = String::from_utf8(w.into_inner().into_inner()).expect("XML is UTF-8");
    xml.push('\n');
    xml
}

/// 1-based index in ModelVariables of the Real variable with value reference `vr`.
fn position_of(vars: &[ScalarVariable], vr: u32) -> usize {
    1 + vars
        .iter()
        .position(|w| w.vr == vr && w.kind == Type::Scalar(Kind::Real))
        .expect("dependencies and states are Real variables of the table")
}

fn range_bound(kind: Type, x: f64) -> String {
    match kind {
        // A bound at zero is written as the integer 0 for every type.
        _ if x == 0.0 => "0".into(),
        Type::Scalar(Kind::Integer) => (x as i64).to_string(),
        _ => format_real(x),
    }
}

/// GUID derived from the interface: a hash of the description rendered without a GUID, so it
/// is stable from build to build and changes with any change of the interface.
pub fn guid(info: &ModelInfo, units: &[Unit], vars: &[ScalarVariable]) -> String {
    guid_with(info, None, units, vars)
}

/// [`guid`] of a description that may declare Model Exchange.
pub fn guid_with(
    info: &ModelInfo,
    me: Option<&ExchangeInfo>,
    units: &[Unit],
    vars: &[ScalarVariable],
) -> String {
    guid_of(&render_with(info, me, units, vars, ""))
}

/// A GUID-shaped hash of a text (the first 128 bits of its SHA-256).
pub fn guid_of(text: &str) -> String {
    let digest = Sha256::digest(text.as_bytes());
    let h: String = digest.iter().take(16).map(|b| format!("{b:02x}")).collect();
    format!(
        "{{{}-{}-{}-{}-{}}}",
        &h[0..8],
        &h[8..12],
        &h[12..16],
        &h[16..20],
        &h[20..32]
    )
}
