//! A minimal FMI 2.0 Co-Simulation master built on the Rust `fmi` crate (0.8).
//!
//! ```text
//! cargo run --release --example fmi_master -- <fmu> <stop_time> <step> <out.csv>
//!     [--outputs a,b,c] [--input inputs.csv] [--no-stop-time] [name=value ...]
//! ```
//!
//! * `name=value` sets a parameter or an input before initialization (Real, Integer or
//!   Boolean, looked up in the FMU's modelDescription.xml).
//! * `--input inputs.csv` gives input signals: a header `time,<input>,...` and one row per
//!   sample; the master sets the linearly interpolated value at every communication point
//!   (exact at the sample times), also at the start time during initialization mode.
//! * `--outputs` lists the variables written to `out.csv` (default: [`DEFAULT_OUTPUTS`]).
//! * `--no-stop-time` calls `fmi2SetupExperiment` without a stop time.
//!
//! Communication points follow fmpy's `simulate_fmu`: `t_n = n * step`, the last step cut
//! short to land exactly on `stop_time`. One CSV row is written after initialization and one
//! after every step, reals with full precision (`{:.17e}`).

use std::{error::Error, fmt::Write as _, path::Path};

use fmi::{
    fmi2::{
        import::Fmi2Import,
        instance::{CoSimulation, Common, InstanceCS},
        schema::{Fmi2ModelDescription, ScalarVariableElement},
    },
    traits::FmiImport,
};

/// Outputs written when `--outputs` is not given.
pub const DEFAULT_OUTPUTS: &[&str] = &[
    "distance",
    "feet.a_z",
    "feet.a_x",
    "feet.awz_rms",
    "feet.awx_rms",
    "comfort.index",
    "comfort.category",
    "health.index",
    "health.zone",
    "body.z",
    "tire.front_contact",
];

/// Result type of the master.
pub type Res<T> = Result<T, Box<dyn Error>>;

/// FMI base type of a variable.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    /// fmi2Real
    Real,
    /// fmi2Integer (also enumerations)
    Integer,
    /// fmi2Boolean
    Boolean,
}

/// A variable of the FMU: name, value reference and type.
#[derive(Debug, Clone)]
pub struct Var {
    /// FMI variable name
    pub name: String,
    /// value reference
    pub vr: u32,
    /// base type
    pub kind: Kind,
}

/// Look a variable up by name in the model description.
pub fn lookup(md: &Fmi2ModelDescription, name: &str) -> Res<Var> {
    let sv = md
        .model_variable_by_name(name)
        .map_err(|_| format!("no variable named '{name}' in the FMU"))?;
    let kind = match sv.elem {
        ScalarVariableElement::Real(_) => Kind::Real,
        ScalarVariableElement::Integer(_) | ScalarVariableElement::Enumeration => Kind::Integer,
        ScalarVariableElement::Boolean(_) => Kind::Boolean,
        ScalarVariableElement::String => return Err(format!("'{name}' is a String").into()),
    };
    Ok(Var {
        name: name.to_owned(),
        vr: sv.value_reference,
        kind,
    })
}

/// Set one variable from a value given as f64 (Booleans: nonzero is true).
pub fn set_value(inst: &mut InstanceCS, var: &Var, value: f64) -> Res<()> {
    match var.kind {
        Kind::Real => inst.set_real(&[var.vr], &[value])?,
        Kind::Integer => inst.set_integer(&[var.vr], &[value as i32])?,
        Kind::Boolean => inst.set_boolean(&[var.vr], &[(value != 0.0) as i32])?,
    };
    Ok(())
}

/// Read one variable as f64 (Booleans as 0/1).
pub fn get_value(inst: &mut InstanceCS, var: &Var) -> Res<f64> {
    Ok(match var.kind {
        Kind::Real => {
            let mut v = [0.0];
            inst.get_real(&[var.vr], &mut v)?;
            v[0]
        }
        Kind::Integer => {
            let mut v = [0];
            inst.get_integer(&[var.vr], &mut v)?;
            f64::from(v[0])
        }
        Kind::Boolean => {
            let mut v = [0];
            inst.get_boolean(&[var.vr], &mut v)?;
            f64::from(u8::from(v[0] != 0))
        }
    })
}

/// Parse a `name=value` text for a variable of the given kind into f64.
pub fn parse_value(var: &Var, text: &str) -> Res<f64> {
    let t = text.trim();
    Ok(match (var.kind, t) {
        (Kind::Boolean, "true" | "True") => 1.0,
        (Kind::Boolean, "false" | "False") => 0.0,
        (Kind::Integer, _) => f64::from(t.parse::<i32>()?),
        _ => t.parse::<f64>()?,
    })
}

/// Sampled input signals: linear interpolation in time, held before/after the samples.
#[derive(Debug, Clone, Default)]
pub struct InputTable {
    /// the input variables, one per column after `time`
    pub vars: Vec<Var>,
    /// sample times, ascending
    pub time: Vec<f64>,
    /// `values[k][j]`: value of `vars[j]` at `time[k]`
    pub values: Vec<Vec<f64>>,
}

impl InputTable {
    /// Read `time,<name>,...` CSV.
    pub fn from_csv(md: &Fmi2ModelDescription, text: &str) -> Res<Self> {
        let mut lines = text.lines().filter(|l| !l.trim().is_empty());
        let header = lines.next().ok_or("input CSV is empty")?;
        let mut names = header.split(',').map(str::trim);
        if names.next() != Some("time") {
            return Err("input CSV: the first column must be 'time'".into());
        }
        let vars = names.map(|n| lookup(md, n)).collect::<Res<Vec<_>>>()?;
        let mut table = Self {
            vars,
            ..Self::default()
        };
        for line in lines {
            let row = line
                .split(',')
                .map(|c| c.trim().parse::<f64>())
                .collect::<Result<Vec<_>, _>>()?;
            if row.len() != table.vars.len() + 1 {
                return Err(format!("input CSV: bad row '{line}'").into());
            }
            table.time.push(row[0]);
            table.values.push(row[1..].to_vec());
        }
        Ok(table)
    }

    /// Interpolated values at time `t`.
    pub fn at(&self, t: f64) -> Vec<f64> {
        let n = self.time.len();
        if n == 0 {
            return Vec::new();
        }
        let k = self.time.partition_point(|&ti| ti <= t);
        if k == 0 {
            return self.values[0].clone();
        }
        if k == n || self.time[k - 1] == t {
            return self.values[k - 1].clone();
        }
        let (t0, t1) = (self.time[k - 1], self.time[k]);
        let w = (t - t0) / (t1 - t0);
        self.values[k - 1]
            .iter()
            .zip(&self.values[k])
            .map(|(a, b)| a + w * (b - a))
            .collect()
    }

    /// Set every input to its value at `t`.
    pub fn apply(&self, inst: &mut InstanceCS, t: f64) -> Res<()> {
        for (var, value) in self.vars.iter().zip(self.at(t)) {
            set_value(inst, var, value)?;
        }
        Ok(())
    }
}

/// What to run.
#[derive(Debug, Clone)]
pub struct Ride {
    /// end of the simulation [s]
    pub stop_time: f64,
    /// communication step [s]
    pub step: f64,
    /// pass `stop_time` to fmi2SetupExperiment
    pub set_stop_time: bool,
    /// parameters and inputs set before initialization
    pub start_values: Vec<(Var, f64)>,
    /// input signals set at every communication point
    pub inputs: InputTable,
    /// variables recorded at every communication point
    pub outputs: Vec<Var>,
}

/// An imported FMU and one Co-Simulation instance of it.
pub struct Master {
    /// the instance (declared first: dropped before the extracted FMU it loads from)
    pub inst: InstanceCS,
    /// the imported FMU (owns the temporary directory with the shared library)
    pub import: Fmi2Import,
}

/// `math.isclose` with its default relative tolerance, as fmpy uses it.
fn isclose(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-9 * a.abs().max(b.abs())
}

impl Master {
    /// Import the FMU at `path` and instantiate it for Co-Simulation.
    pub fn new(path: impl AsRef<Path>) -> Res<Self> {
        let import: Fmi2Import = fmi::import::from_path(path.as_ref())?;
        let inst = import.instantiate_cs("escooter", false, false)?;
        Ok(Self { inst, import })
    }

    /// The FMU's model description.
    pub fn md(&self) -> &Fmi2ModelDescription {
        self.import.model_description()
    }

    /// Look a variable up by name.
    pub fn var(&self, name: &str) -> Res<Var> {
        lookup(self.md(), name)
    }

    /// Initialize at t = 0 and step to `ride.stop_time`; returns one row per communication
    /// point: time, then the outputs.
    pub fn run(&mut self, ride: &Ride) -> Res<Vec<Vec<f64>>> {
        let inst = &mut self.inst;
        let stop = ride.set_stop_time.then_some(ride.stop_time);
        inst.setup_experiment(None, 0.0, stop)?;
        for (var, value) in &ride.start_values {
            set_value(inst, var, *value)?;
        }
        Common::enter_initialization_mode(inst)?;
        ride.inputs.apply(inst, 0.0)?;
        Common::exit_initialization_mode(inst)?;
        let mut rows = vec![Self::sample(inst, 0.0, &ride.outputs)?];
        let mut time = 0.0;
        let mut n = 0u64;
        while !(time > ride.stop_time || isclose(time, ride.stop_time)) {
            let mut next = (n + 1) as f64 * ride.step;
            if next > ride.stop_time && !isclose(next, ride.stop_time) {
                next = ride.stop_time;
            }
            ride.inputs.apply(inst, time)?;
            inst.do_step(time, next - time, true)?;
            time = next;
            n += 1;
            rows.push(Self::sample(inst, time, &ride.outputs)?);
        }
        Common::terminate(inst)?;
        Ok(rows)
    }

    /// Reset the instance (fmi2Reset) so that [`Master::run`] can be called again.
    pub fn reset(&mut self) -> Res<()> {
        Common::reset(&mut self.inst)?;
        Ok(())
    }

    fn sample(inst: &mut InstanceCS, time: f64, outputs: &[Var]) -> Res<Vec<f64>> {
        let mut row = Vec::with_capacity(outputs.len() + 1);
        row.push(time);
        for var in outputs {
            row.push(get_value(inst, var)?);
        }
        Ok(row)
    }
}

/// Format rows as CSV: reals `{:.17e}`, Integer and Boolean columns as integers.
pub fn to_csv(outputs: &[Var], rows: &[Vec<f64>]) -> String {
    let mut out = String::from("time");
    for var in outputs {
        out.push(',');
        out.push_str(&var.name);
    }
    out.push('\n');
    for row in rows {
        let _ = write!(out, "{:.17e}", row[0]);
        for (var, value) in outputs.iter().zip(&row[1..]) {
            let _ = match var.kind {
                Kind::Real => write!(out, ",{value:.17e}"),
                Kind::Integer | Kind::Boolean => write!(out, ",{}", *value as i64),
            };
        }
        out.push('\n');
    }
    out
}

const USAGE: &str = "usage: fmi_master <fmu> <stop_time> <step> <out.csv> \
[--outputs a,b,c] [--input inputs.csv] [--no-stop-time] [name=value ...]";

fn parse_args(master: &Master, args: &[String]) -> Res<(Ride, String)> {
    if args.len() < 4 {
        return Err(USAGE.into());
    }
    let mut ride = Ride {
        stop_time: args[1].parse()?,
        step: args[2].parse()?,
        set_stop_time: true,
        start_values: Vec::new(),
        inputs: InputTable::default(),
        outputs: Vec::new(),
    };
    if !(ride.stop_time > 0.0 && ride.step > 0.0) {
        return Err("stop_time and step must be > 0".into());
    }
    let out_path = args[3].clone();
    let mut outputs: Vec<String> = DEFAULT_OUTPUTS.iter().map(|s| s.to_string()).collect();
    let mut rest = args[4..].iter();
    while let Some(arg) = rest.next() {
        match arg.as_str() {
            "--outputs" => {
                let list = rest.next().ok_or("--outputs needs a value")?;
                outputs = list.split(',').map(|s| s.trim().to_owned()).collect();
            }
            "--input" => {
                let path = rest.next().ok_or("--input needs a file")?;
                let text = std::fs::read_to_string(path)?;
                ride.inputs = InputTable::from_csv(master.md(), &text)?;
            }
            "--no-stop-time" => ride.set_stop_time = false,
            _ => {
                let (name, value) = arg
                    .split_once('=')
                    .ok_or_else(|| format!("unexpected argument '{arg}'\n{USAGE}"))?;
                let var = master.var(name)?;
                let value = parse_value(&var, value)?;
                ride.start_values.push((var, value));
            }
        }
    }
    ride.outputs = outputs.iter().map(|n| master.var(n)).collect::<Res<_>>()?;
    Ok((ride, out_path))
}

fn run_cli(args: &[String]) -> Res<()> {
    let fmu = args.first().ok_or(USAGE)?;
    let mut master = Master::new(fmu)?;
    let (ride, out_path) = parse_args(&master, args)?;
    let rows = master.run(&ride)?;
    std::fs::write(&out_path, to_csv(&ride.outputs, &rows))?;
    Ok(())
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    if let Err(e) = run_cli(&args) {
        eprintln!("fmi_master: {e}");
        std::process::exit(1);
    }
}
