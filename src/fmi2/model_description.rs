//! modelDescription.xml generated from the variable table, and the GUID derived from it.

use std::io::Cursor;
use std::sync::OnceLock;

use quick_xml::events::{BytesDecl, BytesEnd, BytesStart, Event};
use quick_xml::Writer;
use sha2::{Digest, Sha256};

use super::logging::Category;
use super::variables::{direct_dependencies, Access, Value, Variable, UNITS, VARIABLES};

/// FMI model identifier (name of the shared library).
pub const MODEL_IDENTIFIER: &str = "escooter";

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

/// The XML with a given GUID.
fn render(guid: &str) -> String {
    let mut w = Writer::new_with_indent(Cursor::new(Vec::new()), b' ', 2);
    let mut write = |ev: Event| w.write_event(ev).expect("writing to memory cannot fail");
    write(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)));
    let root = element(
        "fmiModelDescription",
        &[
            ("fmiVersion", "2.0".into()),
            ("modelName", "escooter".into()),
            ("guid", guid.into()),
            (
                "description",
                "E-scooter ride vibration (Cano-Moreno et al. 2021): 3-DOF frame+rider, front suspension, \
                 tyres with lift-off, built-in ISO 8608 road, ISO 2631-1 comfort and health evaluation"
                    .into(),
            ),
            ("version", env!("CARGO_PKG_VERSION").into()),
            ("generationTool", concat!("escooter-fmu ", env!("CARGO_PKG_VERSION")).into()),
            ("variableNamingConvention", "structured".into()),
            ("numberOfEventIndicators", "0".into()),
        ],
    );
    write(Event::Start(root));
    write(Event::Empty(element(
        "CoSimulation",
        &[
            ("modelIdentifier", MODEL_IDENTIFIER.into()),
            ("needsExecutionTool", "false".into()),
            ("canHandleVariableCommunicationStepSize", "true".into()),
            ("canInterpolateInputs", "true".into()),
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
    for (name, exponents, displays) in UNITS {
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
    write(Event::Empty(element(
        "DefaultExperiment",
        &[
            ("startTime", "0".into()),
            ("stopTime", "180".into()),
            ("stepSize", "0.01".into()),
        ],
    )));
    write(Event::Start(BytesStart::new("ModelVariables")));
    for v in VARIABLES {
        let mut attrs = vec![
            ("name", v.name.to_string()),
            ("valueReference", v.vr.to_string()),
            ("description", v.description.to_string()),
            ("causality", v.causality().to_string()),
            ("variability", v.variability().to_string()),
        ];
        if let Some(initial) = v.initial() {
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
        let (min, max) = v.range.bounds();
        if let Some(lo) = min {
            typed.push(("min", range_bound(v, lo)));
        }
        if let Some(hi) = max {
            typed.push(("max", range_bound(v, hi)));
        }
        if let Some(start) = v.start() {
            typed.push((
                "start",
                match start {
                    Value::Real(x) => format_real(x),
                    Value::Integer(i) => i.to_string(),
                    Value::Boolean(b) => b.to_string(),
                },
            ));
        }
        let tag = match v.kind {
            super::variables::Kind::Real => "Real",
            super::variables::Kind::Integer => "Integer",
            super::variables::Kind::Boolean => "Boolean",
        };
        write(Event::Empty(element(tag, &typed)));
        write(Event::End(BytesEnd::new("ScalarVariable")));
    }
    write(Event::End(BytesEnd::new("ModelVariables")));
    write(Event::Start(BytesStart::new("ModelStructure")));
    let index_of = |pred: fn(&Access) -> bool| -> Vec<usize> {
        VARIABLES
            .iter()
            .enumerate()
            .filter(|(_, v)| pred(&v.access))
            .map(|(i, _)| i + 1)
            .collect()
    };
    let outputs = index_of(|a| matches!(a, Access::Output(..)));
    write(Event::Start(BytesStart::new("Outputs")));
    for i in &outputs {
        let deps: Vec<String> = direct_dependencies(&VARIABLES[i - 1])
            .map(|input| position_of(input).to_string())
            .collect();
        write(Event::Empty(element(
            "Unknown",
            &[("index", i.to_string()), ("dependencies", deps.join(" "))],
        )));
    }
    write(Event::End(BytesEnd::new("Outputs")));
    // Outputs and calculated parameters are initial unknowns; no `dependencies` attribute means
    // "depends on all knowns", which is always true.
    let initial = index_of(|a| matches!(a, Access::Output(..) | Access::Calculated(_)));
    write(Event::Start(BytesStart::new("InitialUnknowns")));
    for i in &initial {
        write(Event::Empty(element(
            "Unknown",
            &[("index", i.to_string())],
        )));
    }
    write(Event::End(BytesEnd::new("InitialUnknowns")));
    write(Event::End(BytesEnd::new("ModelStructure")));
    write(Event::End(BytesEnd::new("fmiModelDescription")));
    let mut xml = String::from_utf8(w.into_inner().into_inner()).expect("XML is UTF-8");
    xml.push('\n');
    xml
}

/// 1-based index of a variable of the table in ModelVariables.
fn position_of(v: &Variable) -> usize {
    1 + VARIABLES
        .iter()
        .position(|w| w.vr == v.vr && w.kind == v.kind)
        .expect("a variable of the table")
}

fn range_bound(v: &super::variables::Variable, x: f64) -> String {
    match v.kind {
        // A bound at zero is written as the integer 0 for every type.
        _ if x == 0.0 => "0".into(),
        super::variables::Kind::Integer => (x as i64).to_string(),
        _ => format_real(x),
    }
}

/// GUID derived from the interface: a hash of the description rendered without a GUID, so it
/// is stable from build to build and changes with any change of the interface.
pub fn guid() -> &'static str {
    static GUID: OnceLock<String> = OnceLock::new();
    GUID.get_or_init(|| {
        let digest = Sha256::digest(render("").as_bytes());
        let h: String = digest.iter().take(16).map(|b| format!("{b:02x}")).collect();
        format!(
            "{{{}-{}-{}-{}-{}}}",
            &h[0..8],
            &h[8..12],
            &h[12..16],
            &h[16..20],
            &h[20..32]
        )
    })
}

/// The complete modelDescription.xml.
pub fn model_description() -> String {
    render(guid())
}
