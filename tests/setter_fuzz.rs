//! No finite value reaches a panic: extreme finite values (±1e300, ±1e-300, subnormals, the
//! largest floats), each variable's bounds and the floats just inside and outside them,
//! through every setter of both archives (FMI 2.0, FMI 3.0) and both interfaces, before,
//! during and after initialisation. Every call returns a status; a value outside a variable's
//! range is refused with Discard in a short message and the instance rides on; the ride that
//! follows returns statuses (and finite outputs where it initialised); free works. A panic
//! hook counts panics, even those the FMU contains.

mod common;
#[path = "fmi3/common.rs"]
mod fmi3_common;
#[path = "setter_fuzz/targets.rs"]
mod targets;
#[path = "setter_fuzz/values.rs"]
mod values;

use std::cell::RefCell;
use std::sync::Once;

use escooter::fmi2::ffi::{fmi2Discard, fmi2Error, fmi2OK, fmi2Warning};
use escooter::fmi2::variables::{Access, Kind, Variable, VARIABLES};
use escooter::fmi3::scooter::ENUMERATIONS;
use escooter::model::limits::Range;
use targets::{Dialect, Face, Target, STATES};

/// Where in the life of an instance the value is set.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Stage {
    Instantiated,
    Initialization,
    /// After initialisation and one step.
    Running,
}

const STAGES: [Stage; 3] = [Stage::Instantiated, Stage::Initialization, Stage::Running];

/// One setter call.
#[derive(Clone, Copy)]
enum Setter {
    Real(&'static Variable, f64),
    Integer(&'static Variable, i64),
    Boolean(&'static Variable, i32),
    Derivative(&'static Variable, f64),
    Time(f64),
    State(usize, f64),
}

impl std::fmt::Debug for Setter {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Setter::Real(v, x) => write!(f, "Real {} = {x:e}", v.name),
            Setter::Integer(v, x) => write!(f, "Integer {} = {x}", v.name),
            Setter::Boolean(v, x) => write!(f, "Boolean {} = {x}", v.name),
            Setter::Derivative(v, x) => write!(f, "derivative of {} = {x:e}", v.name),
            Setter::Time(x) => write!(f, "time = {x:e}"),
            Setter::State(i, x) => write!(f, "state {i} = {x:e}"),
        }
    }
}

#[derive(Clone, Copy, Debug)]
struct Case {
    dialect: Dialect,
    face: Face,
    stage: Stage,
    setter: Setter,
}

fn settable() -> impl Iterator<Item = &'static Variable> {
    VARIABLES
        .iter()
        .filter(|v| matches!(v.access, Access::Parameter { .. } | Access::Input { .. }))
}

fn is_enumeration(v: &Variable) -> bool {
    ENUMERATIONS.iter().any(|(vr, _)| *vr == v.vr)
}

/// The case table of one archive and interface.
fn cases(dialect: Dialect, face: Face) -> Vec<Case> {
    let mut out = Vec::new();
    let mut push = |stage, setter| {
        out.push(Case {
            dialect,
            face,
            stage,
            setter,
        })
    };
    for stage in STAGES {
        for v in settable() {
            match v.kind {
                Kind::Real => values::reals(v.range)
                    .into_iter()
                    .for_each(|x| push(stage, Setter::Real(v, x))),
                Kind::Integer => values::integers(v.range)
                    .into_iter()
                    .for_each(|x| push(stage, Setter::Integer(v, x))),
                Kind::Boolean => values::BOOLEANS
                    .into_iter()
                    .for_each(|x| push(stage, Setter::Boolean(v, x))),
            }
        }
        let cs2 = (dialect, face) == (Dialect::Fmi2, Face::Cs);
        for v in settable().filter(|v| cs2 && matches!(v.access, Access::Input { .. })) {
            values::reals(escooter::model::limits::SPEED_RATE.range)
                .into_iter()
                .for_each(|x| push(stage, Setter::Derivative(v, x)));
        }
    }
    if face == Face::Me {
        for x in values::EXTREMES {
            push(Stage::Running, Setter::Time(x));
            for i in 0..STATES {
                push(Stage::Running, Setter::State(i, x));
            }
        }
    }
    out
}

thread_local! {
    static PANICS: RefCell<Vec<String>> = const { RefCell::new(Vec::new()) };
}

/// Counts every panic of this thread (the FMU catches its own; they are counted all the same).
fn count_panics() {
    static HOOK: Once = Once::new();
    HOOK.call_once(|| {
        let default = std::panic::take_hook();
        std::panic::set_hook(Box::new(move |info| {
            PANICS.with(|p| p.borrow_mut().push(info.to_string()));
            if std::thread::current()
                .name()
                .is_none_or(|n| !n.contains("fuzz"))
            {
                default(info);
            }
        }));
    });
}

/// The status a variable setter must return: Error for a fixed parameter after
/// initialisation, Discard outside the range, OK inside.
fn expected(case: &Case) -> Option<i32> {
    let running = case.stage == Stage::Running;
    let (v, x) = match case.setter {
        Setter::Real(v, x) => (v, x),
        Setter::Integer(v, x) => {
            let passed = match (case.dialect, is_enumeration(v)) {
                (Dialect::Fmi3, true) => x,
                _ => i64::from(x as i32),
            };
            if i32::try_from(passed).is_err() {
                return Some(fmi2Discard);
            }
            (v, passed as f64)
        }
        Setter::Boolean(v, _) => (v, 0.0),
        Setter::Derivative(_, x) if running => {
            let range = escooter::model::limits::SPEED_RATE.range;
            return Some(if range.contains(x) {
                fmi2OK
            } else {
                fmi2Discard
            });
        }
        Setter::Derivative(..) | Setter::Time(_) | Setter::State(..) => return None,
    };
    if running && matches!(v.access, Access::Parameter { .. }) {
        return Some(fmi2Error);
    }
    Some(if v.range.contains(x) || v.kind == Kind::Boolean {
        fmi2OK
    } else {
        fmi2Discard
    })
}

fn apply(t: &mut Target, case: &Case) -> i32 {
    match case.setter {
        Setter::Real(v, x) => t.set_real(v.vr, x),
        Setter::Integer(v, x) => t.set_integer(v.vr, x, is_enumeration(v)),
        Setter::Boolean(v, x) => t.set_boolean(v.vr, x),
        Setter::Derivative(v, x) => t.set_derivative(v.vr, x),
        Setter::Time(x) => t.set_time(x),
        Setter::State(i, x) => {
            let (mut s, _) = t.states();
            s[i] = x;
            t.set_states(&s)
        }
    }
}

fn real_outputs() -> Vec<u32> {
    VARIABLES
        .iter()
        .filter(|v| v.causality() == "output" && v.kind == Kind::Real)
        .map(|v| v.vr)
        .collect()
}

/// Runs one case; what went wrong, if anything.
fn run(case: &Case) -> Result<(), String> {
    PANICS.with(|p| p.borrow_mut().clear());
    let fail = |why: String| Err(format!("{case:?}: {why}"));
    let status_ok = |s: &[i32]| s.iter().all(|s| (fmi2OK..=fmi2Error).contains(s));
    let mut t = Target::new(case.dialect, case.face);
    // A short built-in road initialises quickly (the case may set road.length again).
    assert_eq!(t.set_real(123, 10.0), fmi2OK);
    let mut calls = Vec::new();
    if case.stage != Stage::Instantiated {
        calls.extend(t.enter());
    }
    if case.stage == Stage::Running {
        calls.extend(t.exit());
        calls.extend(t.advance(0.01));
        if calls.iter().any(|&s| s != fmi2OK) {
            return fail(format!("the ride before the set failed: {calls:?}"));
        }
    }
    let status = apply(&mut t, case);
    if let Some(want) = expected(case) {
        if status != want {
            return fail(format!(
                "status {status}, want {want}: {:?}",
                t.messages().last()
            ));
        }
    }
    if !status_ok(&[status]) {
        return fail(format!("status {status}"));
    }
    let mut after = Vec::new();
    if case.stage == Stage::Instantiated {
        after.extend(t.enter());
    }
    if case.stage != Stage::Running {
        after.extend(t.exit());
    }
    let initialised = after.iter().all(|&s| s == fmi2OK);
    let outputs = real_outputs();
    for _ in 0..3 {
        let steps = t.advance(0.01);
        let (read, values) = t.outputs(&outputs);
        if !status_ok(&steps) || !status_ok(&[read]) {
            return fail(format!("statuses {steps:?} {read}"));
        }
        // A variable set (or refused) leaves a ride that rides on, with finite outputs.
        let variable = !matches!(case.setter, Setter::Time(_) | Setter::State(..));
        if initialised && variable {
            if steps.iter().any(|&s| s > fmi2Warning) || read != fmi2OK {
                return fail(format!(
                    "ride after it: {steps:?} {read}: {:?}",
                    t.messages()
                ));
            }
            if let Some(i) = values.iter().position(|v| !v.is_finite()) {
                return fail(format!("output vr {} = {}", outputs[i], values[i]));
            }
        }
    }
    let messages = t.free();
    let freed = messages
        .last()
        .is_some_and(|(s, m)| *s == fmi2OK && m.contains("FreeInstance"));
    if !freed {
        return fail(format!("no free logged: {:?}", messages.last()));
    }
    if let Some(m) = messages
        .iter()
        .map(|(_, m)| m)
        .find(|m| !short_and_in_dialect(m, case))
    {
        return fail(format!("message {m:?} ({} characters)", m.len()));
    }
    let panics = PANICS.with(|p| p.borrow().clone());
    if !panics.is_empty() {
        return fail(format!("panicked: {panics:?}"));
    }
    Ok(())
}

/// At most 200 characters, no number written out in full, and only the caller's functions.
fn short_and_in_dialect(m: &str, case: &Case) -> bool {
    let longest_digits = m
        .split(|c: char| !c.is_ascii_digit())
        .map(str::len)
        .max()
        .unwrap_or(0);
    let foreign = match case.dialect {
        Dialect::Fmi2 => "fmi3",
        Dialect::Fmi3 => "fmi2",
    };
    m.len() <= 200 && longest_digits <= 12 && !m.contains(foreign)
}

fn fuzz(dialect: Dialect, face: Face) {
    count_panics();
    let cases = cases(dialect, face);
    let failures: Vec<String> = cases.iter().filter_map(|c| run(c).err()).collect();
    println!(
        "{dialect:?} {face:?}: {} cases, {} failed",
        cases.len(),
        failures.len()
    );
    for f in failures.iter().take(15) {
        println!("{f}");
    }
    assert!(
        failures.is_empty(),
        "{} of {} cases failed, the first:\n{}",
        failures.len(),
        cases.len(),
        failures[..failures.len().min(15)].join("\n")
    );
}

fn in_fuzz_thread(f: fn()) {
    std::thread::Builder::new()
        .name("setter fuzz".into())
        .spawn(f)
        .unwrap()
        .join()
        .unwrap();
}

#[test]
fn fmi2_co_simulation() {
    in_fuzz_thread(|| fuzz(Dialect::Fmi2, Face::Cs));
}

#[test]
fn fmi2_model_exchange() {
    in_fuzz_thread(|| fuzz(Dialect::Fmi2, Face::Me));
}

#[test]
fn fmi3_co_simulation() {
    in_fuzz_thread(|| fuzz(Dialect::Fmi3, Face::Cs));
}

#[test]
fn fmi3_model_exchange() {
    in_fuzz_thread(|| fuzz(Dialect::Fmi3, Face::Me));
}

/// Every parameter at its smallest, or every one at its largest value, together: the
/// combination is refused or ridden on, never a panic.
#[test]
fn every_parameter_at_one_end_of_its_range() {
    in_fuzz_thread(|| {
        count_panics();
        for dialect in [Dialect::Fmi2, Dialect::Fmi3] {
            for face in [Face::Cs, Face::Me] {
                for end in [0, 1] {
                    PANICS.with(|p| p.borrow_mut().clear());
                    let mut t = Target::new(dialect, face);
                    for v in settable().filter(|v| matches!(v.access, Access::Parameter { .. })) {
                        let Range::Between(lo, hi) = v.range else {
                            continue;
                        };
                        let x = if end == 0 { lo } else { hi };
                        let s = match v.kind {
                            Kind::Real => t.set_real(v.vr, x),
                            Kind::Integer => t.set_integer(v.vr, x as i64, is_enumeration(v)),
                            Kind::Boolean => t.set_boolean(v.vr, end),
                        };
                        assert_eq!(s, fmi2OK, "{} = {x}", v.name);
                    }
                    let mut statuses = t.enter();
                    statuses.extend(t.exit());
                    for _ in 0..3 {
                        statuses.extend(t.advance(0.01));
                    }
                    let m = t.free();
                    assert!(
                        statuses.iter().all(|s| (fmi2OK..=fmi2Error).contains(s)),
                        "{statuses:?}"
                    );
                    let panics = PANICS.with(|p| p.borrow().clone());
                    assert!(
                        panics.is_empty(),
                        "{dialect:?} {face:?} end {end}: {panics:?} {m:?}"
                    );
                }
            }
        }
    });
}
