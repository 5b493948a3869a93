//! `road_profile`: writes the built-in ISO 8608 road of the escooter FMU (`docs/model.md#road`) as
//! CSV, either against distance or, with `--speed`, as an fmpy input signal against time.

use std::fs::File;
use std::io::{self, BufWriter, Write};
use std::process::ExitCode;

use escooter::model::road::{AmplitudeConvention, RoadParams, RoadProfile};

const HELP: &str = "\
road_profile: write the escooter FMU's built-in ISO 8608 road (docs/model.md#road) as CSV.

USAGE:
    road_profile [OPTIONS]

ROAD (the FMU's road.* parameters; defaults as in the FMU):
    --phi0 <m3>          PSD at Omega0 = 1 rad/m [default: 2e-6, the AB class boundary;
                         BC 8e-6, CD 32e-6, DE 128e-6, EF 512e-6]; 0 = flat
    --seed <u64>         phase seed [default: 1]
    --amplitude <conv>   iso | paper (or 1 | 2) [default: iso]
    --length <m>         road period [default: 1000]
    --omega-min <rad/m>  lowest harmonic [default: 0.02*pi]
    --omega-max <rad/m>  highest harmonic [default: 6*pi]
    --waviness <w>       PSD exponent [default: 2]

OUTPUT:
    --step <m>           distance between rows [default: 0.01]
    --distance <m>       last distance written [default: --length]; rows run from 0 to it
    --slope              add the slope column (dz/ds [1], or dz/dt [m/s] with --speed)
    --speed <m/s>        write `time,road_height` instead of `distance,height`, with
                         time = distance/speed [s] (a ride at constant speed)
    --out <file>         output file [default: standard output]
    -h, --help           print this help

CSV:
    default:        distance,height[,slope]              [m], [m], [1]
    with --speed:   time,road_height[,road_height_rate]  [s], [m], [m/s]

The --speed form is an fmpy input file (header of names, first column `time`) for the FMU's
`road_height` input: time = distance/speed, so simulate with the same constant `speed` input.
The FMU adds `road_height` to its own built-in road: set road.phi0 = 0 in the FMU so the road
is not counted twice. fmpy may refuse the extra `road_height_rate` column (not an FMU input),
so leave out --slope for fmpy's input=. fmpy interpolates the rows linearly at each
communication point and sets the value there; the FMU holds it over the step (a staircase with
no rate for the tyre damper). Use rows well below the shortest wavelength (2*pi/omega_max =
0.33 m by default), e.g. 0.01 m, and communication steps of 1 ms or less: the comfort index is
then within about 1 % of the built-in road's, within 0.1 % with the rate given as the input's
derivative (FMI 2.0; docs/inputs.md#road-sampling).
";

/// Parsed command line.
struct Options {
    road: RoadParams,
    step: f64,
    distance: Option<f64>,
    slope: bool,
    speed: Option<f64>,
    out: Option<String>,
}

/// Upper bound on the rows written, so a typo cannot fill the disk.
const MAX_ROWS: f64 = 1e8;

fn parse_f64(flag: &str, value: &str) -> Result<f64, String> {
    let v: f64 = value
        .trim()
        .parse()
        .map_err(|_| format!("{flag}: `{value}` is not a number"))?;
    if v.is_finite() {
        Ok(v)
    } else {
        Err(format!("{flag}: `{value}` is not finite"))
    }
}

fn parse_amplitude(value: &str) -> Result<AmplitudeConvention, String> {
    match value.trim().to_ascii_lowercase().as_str() {
        "iso" | "1" => Ok(AmplitudeConvention::Iso),
        "paper" | "2" => Ok(AmplitudeConvention::Paper),
        _ => Err(format!(
            "--amplitude: `{value}` is neither iso (1) nor paper (2)"
        )),
    }
}

/// `Ok(None)` when help was asked for.
fn parse_args(args: impl Iterator<Item = String>) -> Result<Option<Options>, String> {
    let mut o = Options {
        road: RoadParams::default(),
        step: 0.01,
        distance: None,
        slope: false,
        speed: None,
        out: None,
    };
    let mut args = args.peekable();
    while let Some(arg) = args.next() {
        // Accept both `--flag value` and `--flag=value`.
        let (flag, inline) = match arg.split_once('=') {
            Some((f, v)) if f.starts_with("--") => (f.to_string(), Some(v.to_string())),
            _ => (arg.clone(), None),
        };
        let mut value = || -> Result<String, String> {
            match inline.clone() {
                Some(v) => Ok(v),
                None => args
                    .next()
                    .ok_or_else(|| format!("{flag} needs a value (see --help)")),
            }
        };
        match flag.as_str() {
            "-h" | "--help" => return Ok(None),
            "--phi0" => o.road.phi0 = parse_f64(&flag, &value()?)?,
            "--seed" => {
                let v = value()?;
                o.road.seed = v
                    .trim()
                    .parse()
                    .map_err(|_| format!("--seed: `{v}` is not an integer in 0..=2^64-1"))?;
            }
            "--amplitude" => o.road.amplitude = parse_amplitude(&value()?)?,
            "--length" => o.road.length = parse_f64(&flag, &value()?)?,
            "--omega-min" => o.road.omega_min = parse_f64(&flag, &value()?)?,
            "--omega-max" => o.road.omega_max = parse_f64(&flag, &value()?)?,
            "--waviness" => o.road.waviness = parse_f64(&flag, &value()?)?,
            "--step" => o.step = parse_f64(&flag, &value()?)?,
            "--distance" => o.distance = Some(parse_f64(&flag, &value()?)?),
            "--speed" => o.speed = Some(parse_f64(&flag, &value()?)?),
            "--out" => o.out = Some(value()?),
            "--slope" if inline.is_none() => o.slope = true,
            _ => return Err(format!("unknown argument `{arg}` (see --help)")),
        }
    }
    if o.step <= 0.0 {
        return Err(format!("--step must be > 0 m, got {}", o.step));
    }
    if let Some(v) = o.speed {
        if v <= 0.0 {
            return Err(format!("--speed must be > 0 m/s, got {v}"));
        }
    }
    if let Some(d) = o.distance {
        if d < 0.0 {
            return Err(format!("--distance must be >= 0 m, got {d}"));
        }
    }
    Ok(Some(o))
}

/// Shortest round-trip form, but without the `0.30000000000000004` noise of `k*step`.
fn fmt_coordinate(x: f64) -> String {
    let s = format!("{x:.12}");
    let s = s.trim_end_matches('0');
    s.strip_suffix('.').unwrap_or(s).to_string()
}

fn write_csv(o: &Options, road: &RoadProfile, out: &mut dyn Write) -> io::Result<()> {
    let distance = o.distance.unwrap_or(o.road.length);
    // Include the end point when it lies on the step grid (up to rounding).
    let rows = (distance / o.step * (1.0 + 1e-12)).floor() as u64 + 1;
    match (o.speed, o.slope) {
        (None, false) => writeln!(out, "distance,height")?,
        (None, true) => writeln!(out, "distance,height,slope")?,
        (Some(_), false) => writeln!(out, "time,road_height")?,
        (Some(_), true) => writeln!(out, "time,road_height,road_height_rate")?,
    }
    for k in 0..rows {
        let s = k as f64 * o.step;
        let (z, dz) = road.height_and_slope(s);
        // Heights in shortest round-trip scientific notation: lossless.
        match o.speed {
            None if o.slope => writeln!(out, "{},{z:e},{dz:e}", fmt_coordinate(s))?,
            None => writeln!(out, "{},{z:e}", fmt_coordinate(s))?,
            Some(v) if o.slope => writeln!(out, "{},{z:e},{:e}", fmt_coordinate(s / v), dz * v)?,
            Some(v) => writeln!(out, "{},{z:e}", fmt_coordinate(s / v))?,
        }
    }
    out.flush()
}

fn run() -> Result<(), String> {
    let Some(o) = parse_args(std::env::args().skip(1))? else {
        print!("{HELP}");
        return Ok(());
    };
    let distance = o.distance.unwrap_or(o.road.length);
    if distance / o.step > MAX_ROWS {
        return Err(format!(
            "{distance} m at a step of {} m is more than {MAX_ROWS:e} rows",
            o.step
        ));
    }
    let road = RoadProfile::new(&o.road)?;
    let result = match &o.out {
        Some(path) if path != "-" => {
            let file = File::create(path).map_err(|e| format!("cannot create `{path}`: {e}"))?;
            write_csv(&o, &road, &mut BufWriter::new(file))
                .map_err(|e| format!("cannot write `{path}`: {e}"))
        }
        _ => {
            let stdout = io::stdout();
            write_csv(&o, &road, &mut BufWriter::new(stdout.lock()))
                .map_err(|e| format!("cannot write to standard output: {e}"))
        }
    };
    if result.is_ok() && o.out.as_deref().is_some_and(|p| p != "-") {
        eprintln!(
            "road_profile: phi0 = {:e} m3, {} harmonics, {} nodes, r.m.s. {:.4e} m",
            o.road.phi0,
            road.harmonics().len(),
            road.grid_len(),
            road.variance().sqrt()
        );
    }
    result
}

fn main() -> ExitCode {
    match run() {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("road_profile: error: {e}");
            ExitCode::from(2)
        }
    }
}
