//! The variable list for the documentation page and docs/variables.md, from the variable table.

use super::variables::{Value, Variable, VARIABLES};

fn start_text(v: &Variable) -> String {
    match v.start() {
        Some(Value::Real(x)) => format!("{x:?}"),
        Some(Value::Integer(i)) => i.to_string(),
        Some(Value::Boolean(b)) => b.to_string(),
        None => String::new(),
    }
}

fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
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
