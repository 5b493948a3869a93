//! The documentation page inside each archive and the variable lists, from `docs/` and the
//! variable table: `docs/fmu-page.md` and `docs/inputs.md` for the archive's FMI version
//! (blocks marked `<!-- only fmi2 -->`, `<!-- only fmi3 -->` or `<!-- only docs -->` up to
//! `<!-- end -->` belong to one of them; the FMI 3.0 page names fmi3 functions), then the
//! variables.

use super::markdown::{escape, to_html};
use super::variables::{Access, Value, Variable, VARIABLES};
use crate::fmi3::dialect::fmi3_names;
use crate::model::limits::Short;

/// The page's prose.
const PAGE: &str = include_str!("../../docs/fmu-page.md");
/// What the inputs mean, what is refused, what sampling a road input needs.
const INPUTS: &str = include_str!("../../docs/inputs.md");

/// The archive a page is for.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Archive {
    /// `escooter.fmu`: FMI 2.0.
    Fmi2,
    /// `escooter-fmi3.fmu`: FMI 3.0.
    Fmi3,
}

impl Archive {
    /// The FMI version.
    pub fn version(self) -> &'static str {
        match self {
            Archive::Fmi2 => "2.0",
            Archive::Fmi3 => "3.0",
        }
    }

    /// The archive's file name under `target/fmu/`.
    pub fn file(self) -> &'static str {
        match self {
            Archive::Fmi2 => "escooter.fmu",
            Archive::Fmi3 => "escooter-fmi3.fmu",
        }
    }

    /// The binaries' platform folder.
    pub fn platform(self) -> &'static str {
        match self {
            Archive::Fmi2 => "linux64",
            Archive::Fmi3 => "x86_64-linux",
        }
    }

    fn marker(self) -> &'static str {
        match self {
            Archive::Fmi2 => "fmi2",
            Archive::Fmi3 => "fmi3",
        }
    }
}

/// `markdown` for `archive`: the other archive's and the docs-only blocks dropped, the
/// placeholders filled in, function names in the archive's dialect.
pub fn for_archive(markdown: &str, archive: Archive) -> String {
    let mut keep = true;
    let mut out = String::new();
    for line in markdown.lines() {
        let t = line.trim();
        if let Some(which) = t
            .strip_prefix("<!-- only ")
            .and_then(|r| r.strip_suffix(" -->"))
        {
            keep = which == archive.marker();
            continue;
        }
        if t == "<!-- end -->" {
            keep = true;
            continue;
        }
        if keep {
            out += line;
            out += "\n";
        }
    }
    let out = out
        .replace("{version}", archive.version())
        .replace("{archive}", archive.file())
        .replace("{platform}", archive.platform());
    match archive {
        Archive::Fmi2 => out,
        Archive::Fmi3 => fmi3_names(&out).into_owned(),
    }
}

/// Markdown with every heading one level lower (a page included as a section).
fn demoted(markdown: &str) -> String {
    markdown
        .lines()
        .map(|l| {
            if l.starts_with('#') {
                format!("#{l}\n")
            } else {
                format!("{l}\n")
            }
        })
        .collect()
}

/// The page's title.
pub fn title(archive: Archive) -> String {
    format!(
        "escooter: e-scooter ride vibration, FMI {} Co-Simulation and Model Exchange",
        archive.version()
    )
}

/// The body of the documentation page of `archive`: the prose, the inputs, the variables.
pub fn page(archive: Archive) -> String {
    let prose = to_html(&for_archive(PAGE, archive));
    let inputs = to_html(&demoted(&for_archive(INPUTS, archive)));
    format!(
        "{prose}<h2>Inputs</h2>\n{inputs}<h2>Variables</h2>\n{}",
        variables_html()
    )
}

/// The archive's `documentation/index.html` from its template (`fmu/documentation`).
pub fn fill(archive: Archive, template: &str) -> String {
    template
        .replace("<!-- TITLE -->", &escape(&title(archive)))
        .replace("<!-- PAGE -->", &page(archive))
}

fn start_text(v: &Variable) -> String {
    match v.start() {
        Some(Value::Real(x)) => format!("{x:?}"),
        Some(Value::Integer(i)) => i.to_string(),
        Some(Value::Boolean(b)) => b.to_string(),
        None => String::new(),
    }
}

/// An HTML table of every variable.
pub fn variables_html() -> String {
    let mut out = String::from(
        "<table>\n<tr><th>name</th><th>causality</th><th>type</th><th>unit</th><th>start</th><th>description</th></tr>\n",
    );
    for v in VARIABLES {
        out += &format!(
            "<tr><td><code>{}</code></td><td>{}</td><td>{:?}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
            v.name,
            v.causality(),
            v.kind,
            v.unit.unwrap_or(""),
            start_text(v),
            escape(v.description)
        );
    }
    out + "</table>\n"
}

/// A Markdown table of every variable.
pub fn variables_markdown() -> String {
    let mut out = String::from(
        "| name | causality | type | unit | start | description |\n|---|---|---|---|---|---|\n",
    );
    for v in VARIABLES {
        out += &format!(
            "| `{}` | {} | {:?} | {} | {} | {} |\n",
            v.name,
            v.causality(),
            v.kind,
            v.unit.unwrap_or(""),
            start_text(v),
            v.description.replace('|', "\\|")
        );
    }
    out
}

/// A Markdown table of the range of every input and parameter (`docs/inputs.md#ranges`).
pub fn ranges_markdown() -> String {
    let mut out = String::from("| variable | unit | min | max | start |\n|---|---|---|---|---|\n");
    for v in VARIABLES {
        if !matches!(v.access, Access::Input { .. } | Access::Parameter { .. }) {
            continue;
        }
        let (lo, hi) = v.range.bounds();
        let (lo, hi) = match (lo, hi) {
            (Some(lo), Some(hi)) => (Short(lo).to_string(), Short(hi).to_string()),
            _ => ("false".to_string(), "true".to_string()),
        };
        out += &format!(
            "| `{}` | {} | {} | {} | {} |\n",
            v.name,
            v.unit.unwrap_or(""),
            lo,
            hi,
            start_text(v)
        );
    }
    out
}
