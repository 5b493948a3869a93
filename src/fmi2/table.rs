//! A variable table for small models: one [`Row`] per variable, read and written through
//! plain functions on the model's data `D`. It gives get/set by value reference with range
//! checks and the ModelVariables entries, so a model is its rows plus its equations.

use super::description::{ScalarVariable, Start};
use super::slave::{unknown, Failure};
use super::state_machine::State;
use super::value::{Kind, Type, Value};
use super::wording::Short;

/// How a variable is read or written, which fixes its causality.
pub enum Role<D: 'static> {
    /// A fixed parameter (Real, Integer or Boolean).
    Parameter {
        /// Reads the value.
        get: fn(&D) -> Value,
        /// Writes a value that passed the range check.
        set: fn(&mut D, Value),
    },
    /// A fixed String parameter.
    Text {
        /// Reads the value.
        get: fn(&D) -> &str,
        /// Writes the value.
        set: fn(&mut D, &str),
    },
    /// A continuous Real input.
    Input {
        /// Reads the value.
        get: fn(&D) -> f64,
        /// Writes a value that passed the range check.
        set: fn(&mut D, f64),
    },
    /// An output with the value references of the inputs it depends on directly.
    Output {
        /// Reads the value.
        get: fn(&D) -> Value,
        /// Direct dependencies (ModelStructure/Outputs).
        dependencies: &'static [u32],
    },
}

/// One variable.
pub struct Row<D: 'static> {
    /// Structured name.
    pub name: &'static str,
    /// Value reference.
    pub vr: u32,
    /// Base type.
    pub kind: Type,
    /// Access.
    pub role: Role<D>,
    /// Unit, if any.
    pub unit: Option<&'static str>,
    /// Smallest allowed value, if any.
    pub min: Option<f64>,
    /// Largest allowed value, if any.
    pub max: Option<f64>,
    /// One-line description.
    pub description: &'static str,
}

impl<D> Row<D> {
    /// FMI causality attribute.
    pub fn causality(&self) -> &'static str {
        match self.role {
            Role::Parameter { .. } | Role::Text { .. } => "parameter",
            Role::Input { .. } => "input",
            Role::Output { .. } => "output",
        }
    }

    /// True for parameters, which can only be set before initialisation ends.
    pub fn is_parameter(&self) -> bool {
        matches!(self.role, Role::Parameter { .. } | Role::Text { .. })
    }

    /// Checks a value against the row's range.
    pub fn check(&self, value: Value) -> Result<(), String> {
        let x = match value {
            Value::Real(x) => x,
            Value::Integer(i) => i as f64,
            Value::Boolean(_) => return Ok(()),
        };
        let below = self.min.is_some_and(|lo| x < lo);
        let above = self.max.is_some_and(|hi| x > hi);
        if x.is_nan() || below || above {
            return Err(format!(
                "{} = {} refused: must be in [{}, {}]",
                self.name,
                Short(x),
                self.min.map_or("-inf".into(), |v| Short(v).to_string()),
                self.max.map_or("+inf".into(), |v| Short(v).to_string()),
            ));
        }
        Ok(())
    }

    /// The ModelVariables entry, with start values from `defaults`.
    pub fn scalar(&self, defaults: &D) -> ScalarVariable {
        let (variability, initial, start, dependencies) = match &self.role {
            Role::Parameter { get, .. } => (
                "fixed",
                Some("exact"),
                Some(Start::Value(get(defaults))),
                vec![],
            ),
            Role::Text { get, .. } => (
                "fixed",
                Some("exact"),
                Some(Start::Text(get(defaults).to_string())),
                vec![],
            ),
            Role::Input { get, .. } => (
                "continuous",
                None,
                Some(Start::Value(Value::Real(get(defaults)))),
                vec![],
            ),
            Role::Output { dependencies, .. } => (
                if self.kind == Type::Scalar(Kind::Real) {
                    "continuous"
                } else {
                    "discrete"
                },
                Some("calculated"),
                None,
                dependencies.to_vec(),
            ),
        };
        ScalarVariable {
            name: self.name,
            vr: self.vr,
            kind: self.kind,
            causality: self.causality(),
            variability,
            initial,
            unit: self.unit,
            display_unit: None,
            min: self.min,
            max: self.max,
            start,
            description: self.description,
            dependencies,
        }
    }
}

/// The row of a value reference and base type.
pub fn find<D>(
    rows: &'static [Row<D>],
    kind: impl Into<Type>,
    vr: u32,
) -> Result<&'static Row<D>, Failure> {
    let kind = kind.into();
    rows.iter()
        .find(|r| r.vr == vr && r.kind == kind)
        .ok_or_else(|| unknown(kind, vr))
}

/// Reads a Real, Integer or Boolean variable.
pub fn get<D>(rows: &'static [Row<D>], d: &D, kind: Kind, vr: u32) -> Result<Value, Failure> {
    let row = find(rows, kind, vr)?;
    match row.role {
        Role::Parameter { get, .. } | Role::Output { get, .. } => Ok(get(d)),
        Role::Input { get, .. } => Ok(Value::Real(get(d))),
        Role::Text { .. } => Err(unknown(kind, vr)),
    }
}

/// Reads a String variable.
pub fn get_text<'a, D>(rows: &'static [Row<D>], d: &'a D, vr: u32) -> Result<&'a str, Failure> {
    match find(rows, Type::String, vr)?.role {
        Role::Text { get, .. } => Ok(get(d)),
        _ => Err(unknown(Type::String, vr)),
    }
}

fn settable<D>(row: &Row<D>, state: State) -> Result<(), Failure> {
    match row.role {
        Role::Output { .. } => Err(Failure::error(format!(
            "{} is an output and cannot be set",
            row.name
        ))),
        _ if row.is_parameter()
            && !matches!(state, State::Instantiated | State::InitializationMode) =>
        {
            Err(Failure::error(format!(
                "{} is a fixed parameter: it can only be set before fmi2ExitInitializationMode",
                row.name
            )))
        }
        _ => Ok(()),
    }
}

/// Writes a Real, Integer or Boolean variable in `state`; a rejected value changes nothing.
/// Returns the row written.
pub fn set<D>(
    rows: &'static [Row<D>],
    d: &mut D,
    state: State,
    kind: Kind,
    vr: u32,
    value: Value,
) -> Result<&'static Row<D>, Failure> {
    let row = find(rows, kind, vr)?;
    settable(row, state)?;
    row.check(value).map_err(Failure::discard)?;
    match row.role {
        Role::Parameter { set, .. } => set(d, value),
        Role::Input { set, .. } => match value {
            Value::Real(x) => set(d, x),
            _ => return Err(unknown(kind, vr)),
        },
        Role::Text { .. } | Role::Output { .. } => return Err(unknown(kind, vr)),
    }
    Ok(row)
}

/// Writes a String variable in `state`.
pub fn set_text<D>(
    rows: &'static [Row<D>],
    d: &mut D,
    state: State,
    vr: u32,
    text: &str,
) -> Result<&'static Row<D>, Failure> {
    let row = find(rows, Type::String, vr)?;
    settable(row, state)?;
    match row.role {
        Role::Text { set, .. } => set(d, text),
        _ => return Err(unknown(Type::String, vr)),
    }
    Ok(row)
}

/// Value references that are unique across the table (checked by each model's tests).
pub fn unique_value_references<D>(rows: &[Row<D>]) -> bool {
    rows.iter().enumerate().all(|(i, r)| {
        rows[..i]
            .iter()
            .all(|s| !(s.vr == r.vr && s.kind == r.kind))
    })
}
