//! Misuse of the FMI 3.0 C API: every function in every state of a Co-Simulation and of a
//! Model Exchange instance, every function with bad instance pointers, and bad arguments.
//! Each case runs in a process of its own (this test binary re-executed with the case's
//! name), so a crash or a hang fails that case instead of ending the run.

#[path = "fmi3/misuse_arguments.rs"]
mod arguments;
#[path = "fmi3/common.rs"]
mod fmi3_common;
#[path = "fmi3/misuse_functions.rs"]
mod functions;

use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

use escooter::fmi2::instance::Instance;
use escooter::fmi3::ffi::*;
use escooter::fmi3::state_machine::{allowed_in, Call, Interface, State};
use fmi3_common::*;
use functions::{error, Ctx, Expect, Function, FUNCTIONS};

const CASE_VAR: &str = "ESCOOTER_FMI3_MISUSE_CASE";
const DONE_MARK: &str = "misuse case passed:";
/// Far above any case (tens of milliseconds): only a hang gets near it.
const TIMEOUT: Duration = Duration::from_secs(60);

/// The states an FMI 3.0 Co-Simulation instance of this FMU can be in.
const STATES: [State; 5] = [
    State::Instantiated,
    State::InitializationMode,
    State::StepComplete,
    State::Terminated,
    State::Error,
];

/// The states an FMI 3.0 Model Exchange instance of this FMU can be in.
const ME_STATES: [State; 6] = [
    State::Instantiated,
    State::InitializationMode,
    State::EventMode,
    State::ContinuousTimeMode,
    State::Terminated,
    State::Error,
];

fn states_of(interface: Interface) -> &'static [State] {
    match interface {
        Interface::CoSimulation => &STATES,
        Interface::ModelExchange => &ME_STATES,
    }
}

/// Every function of fmi3Functions.h (FMI 3.0.1), in its order.
const STANDARD: &[&str] = &[
    "fmi3GetVersion",
    "fmi3SetDebugLogging",
    "fmi3InstantiateModelExchange",
    "fmi3InstantiateCoSimulation",
    "fmi3InstantiateScheduledExecution",
    "fmi3FreeInstance",
    "fmi3EnterInitializationMode",
    "fmi3ExitInitializationMode",
    "fmi3EnterEventMode",
    "fmi3Terminate",
    "fmi3Reset",
    "fmi3GetFloat32",
    "fmi3GetFloat64",
    "fmi3GetInt8",
    "fmi3GetUInt8",
    "fmi3GetInt16",
    "fmi3GetUInt16",
    "fmi3GetInt32",
    "fmi3GetUInt32",
    "fmi3GetInt64",
    "fmi3GetUInt64",
    "fmi3GetBoolean",
    "fmi3GetString",
    "fmi3GetBinary",
    "fmi3GetClock",
    "fmi3SetFloat32",
    "fmi3SetFloat64",
    "fmi3SetInt8",
    "fmi3SetUInt8",
    "fmi3SetInt16",
    "fmi3SetUInt16",
    "fmi3SetInt32",
    "fmi3SetUInt32",
    "fmi3SetInt64",
    "fmi3SetUInt64",
    "fmi3SetBoolean",
    "fmi3SetString",
    "fmi3SetBinary",
    "fmi3SetClock",
    "fmi3GetNumberOfVariableDependencies",
    "fmi3GetVariableDependencies",
    "fmi3GetFMUState",
    "fmi3SetFMUState",
    "fmi3FreeFMUState",
    "fmi3SerializedFMUStateSize",
    "fmi3SerializeFMUState",
    "fmi3DeserializeFMUState",
    "fmi3GetDirectionalDerivative",
    "fmi3GetAdjointDerivative",
    "fmi3EnterConfigurationMode",
    "fmi3ExitConfigurationMode",
    "fmi3GetIntervalDecimal",
    "fmi3GetIntervalFraction",
    "fmi3GetShiftDecimal",
    "fmi3GetShiftFraction",
    "fmi3SetIntervalDecimal",
    "fmi3SetIntervalFraction",
    "fmi3SetShiftDecimal",
    "fmi3SetShiftFraction",
    "fmi3EvaluateDiscreteStates",
    "fmi3UpdateDiscreteStates",
    "fmi3EnterContinuousTimeMode",
    "fmi3CompletedIntegratorStep",
    "fmi3SetTime",
    "fmi3SetContinuousStates",
    "fmi3GetContinuousStateDerivatives",
    "fmi3GetEventIndicators",
    "fmi3GetContinuousStates",
    "fmi3GetNominalsOfContinuousStates",
    "fmi3GetNumberOfEventIndicators",
    "fmi3GetNumberOfContinuousStates",
    "fmi3EnterStepMode",
    "fmi3GetOutputDerivatives",
    "fmi3DoStep",
    "fmi3ActivateModelPartition",
];

const TYPES: [&str; 13] = [
    "Float32", "Float64", "Int8", "UInt8", "Int16", "UInt16", "Int32", "UInt32", "Int64", "UInt64",
    "Boolean", "String", "Binary",
];

/// The FMU-state functions (FMI 3.0 §2.2.7), which need canGetAndSetFMUState.
const FMU_STATE: [&str; 6] = [
    "fmi3GetFMUState",
    "fmi3SetFMUState",
    "fmi3FreeFMUState",
    "fmi3SerializedFMUStateSize",
    "fmi3SerializeFMUState",
    "fmi3DeserializeFMUState",
];

/// Where the FMI 3.0 standard allows a function for a Co-Simulation instance without event
/// mode, clocks or configuration (§4.2's state table restricted to the states entered here);
/// None for a capability the FMU refuses everywhere. Functions of Model Exchange alone, and
/// those for capabilities the CoSimulation element declares false but Model Exchange has
/// (event mode, partial derivatives), are legal nowhere.
fn cs_standard_allows(name: &str, state: State) -> Option<bool> {
    use State::*;
    let typed = |prefix: &str| {
        name.strip_prefix(prefix)
            .is_some_and(|t| TYPES.contains(&t))
    };
    let (getter, setter) = (typed("fmi3Get"), typed("fmi3Set"));
    let states: &[State] = match name {
        "fmi3SetDebugLogging" | "fmi3Reset" | "fmi3FreeInstance" => {
            &[Instantiated, InitializationMode, StepComplete, Terminated]
        }
        "fmi3EnterInitializationMode" => &[Instantiated],
        "fmi3ExitInitializationMode" => &[InitializationMode],
        "fmi3Terminate" | "fmi3DoStep" => &[StepComplete],
        // Only from Event Mode and configuration modes, never entered.
        "fmi3EnterStepMode" | "fmi3ExitConfigurationMode" => &[],
        // hasEventMode = false and providesDirectionalDerivatives/providesAdjointDerivatives
        // = false in the CoSimulation element.
        "fmi3EnterEventMode"
        | "fmi3UpdateDiscreteStates"
        | "fmi3GetDirectionalDerivative"
        | "fmi3GetAdjointDerivative" => &[],
        _ if model_exchange_only(name) => &[],
        _ if FMU_STATE.contains(&name) => {
            &[Instantiated, InitializationMode, StepComplete, Terminated]
        }
        _ if getter => &[InitializationMode, StepComplete, Terminated],
        _ if setter => &[Instantiated, InitializationMode, StepComplete],
        _ => return None,
    };
    Some(states.contains(&state))
}

/// The functions of §3.2 that "can only be called in Model Exchange".
fn model_exchange_only(name: &str) -> bool {
    matches!(
        name,
        "fmi3EnterContinuousTimeMode"
            | "fmi3CompletedIntegratorStep"
            | "fmi3SetTime"
            | "fmi3SetContinuousStates"
            | "fmi3GetContinuousStateDerivatives"
            | "fmi3GetEventIndicators"
            | "fmi3GetContinuousStates"
            | "fmi3GetNominalsOfContinuousStates"
            | "fmi3GetNumberOfEventIndicators"
            | "fmi3GetNumberOfContinuousStates"
    )
}

/// Where the FMI 3.0 standard allows a function for a Model Exchange instance without clocks
/// or configuration: the "Allowed Function Calls" of the states Instantiated (§2.3.3),
/// Initialization Mode (§2.3.4), the super state Initialized, Event Mode (§2.3.5),
/// Continuous-Time Mode (§3.2.1) and Terminated (§2.3.9), and of the super state FMU State
/// Setable for the functions allowed everywhere; None for a capability the FMU refuses
/// everywhere.
fn me_standard_allows(name: &str, state: State) -> Option<bool> {
    use State::*;
    let typed = |prefix: &str| {
        name.strip_prefix(prefix)
            .is_some_and(|t| TYPES.contains(&t))
    };
    let (getter, setter) = (typed("fmi3Get"), typed("fmi3Set"));
    let evaluated: &[State] = &[
        InitializationMode,
        EventMode,
        ContinuousTimeMode,
        Terminated,
    ];
    let states: &[State] = match name {
        "fmi3SetDebugLogging" | "fmi3Reset" | "fmi3FreeInstance" => &[
            Instantiated,
            InitializationMode,
            EventMode,
            ContinuousTimeMode,
            Terminated,
        ],
        "fmi3EnterInitializationMode" => &[Instantiated],
        "fmi3ExitInitializationMode" => &[InitializationMode],
        "fmi3Terminate" => &[EventMode, ContinuousTimeMode],
        "fmi3EnterEventMode"
        | "fmi3CompletedIntegratorStep"
        | "fmi3SetTime"
        | "fmi3SetContinuousStates" => &[ContinuousTimeMode],
        "fmi3UpdateDiscreteStates" | "fmi3EnterContinuousTimeMode" => &[EventMode],
        "fmi3GetContinuousStateDerivatives"
        | "fmi3GetContinuousStates"
        | "fmi3GetEventIndicators"
        | "fmi3GetNominalsOfContinuousStates"
        | "fmi3GetDirectionalDerivative"
        | "fmi3GetAdjointDerivative" => evaluated,
        "fmi3GetNumberOfContinuousStates" | "fmi3GetNumberOfEventIndicators" => {
            &[Instantiated, EventMode]
        }
        // Co-Simulation's.
        "fmi3DoStep" | "fmi3EnterStepMode" => &[],
        "fmi3ExitConfigurationMode" => &[],
        // canGetAndSetFMUState = false in the ModelExchange element.
        _ if FMU_STATE.contains(&name) => &[],
        _ if getter => evaluated,
        // Continuous-Time Mode: continuous inputs only, which are Float variables.
        "fmi3SetFloat64" | "fmi3SetFloat32" => &[
            Instantiated,
            InitializationMode,
            EventMode,
            ContinuousTimeMode,
        ],
        _ if setter => &[Instantiated, InitializationMode, EventMode],
        _ => return None,
    };
    Some(states.contains(&state))
}

fn standard_allows(interface: Interface, name: &str, state: State) -> Option<bool> {
    match interface {
        Interface::CoSimulation => cs_standard_allows(name, state),
        Interface::ModelExchange => me_standard_allows(name, state),
    }
}

/// The FMU's own documented deviation: after an internal fault only logging, reset and free.
fn fmu_allows(f: &Function, interface: Interface, state: State) -> bool {
    if standard_allows(interface, f.name, state).is_none() {
        // Refused everywhere, with the reason rather than the state.
        return true;
    }
    if state == State::Error {
        return matches!(
            f.name,
            "fmi3SetDebugLogging" | "fmi3Reset" | "fmi3FreeInstance"
        );
    }
    standard_allows(interface, f.name, state) == Some(true)
}

/// The child side: runs the one case named in the environment; does nothing in a normal run.
#[test]
fn misuse_case() {
    let Ok(name) = std::env::var(CASE_VAR) else {
        return;
    };
    let case = all()
        .into_iter()
        .find(|c| c.name == name)
        .unwrap_or_else(|| panic!("no misuse case {name:?}"));
    (case.run)();
    println!("{DONE_MARK} {name}");
}

struct Case {
    name: String,
    run: Box<dyn Fn()>,
}

#[derive(Clone, Copy, Debug)]
enum BadInstance {
    Null,
    /// A zeroed buffer the size of an instance.
    Zeroed,
    /// A pointer to some small value of the master's.
    Foreign,
    /// A live instance's address plus one.
    Misaligned,
    /// An instance already freed (best effort: its memory is read).
    Freed,
}

fn all() -> Vec<Case> {
    let mut cases = Vec::new();
    for f in FUNCTIONS {
        for state in STATES {
            cases.push(Case {
                name: format!("state/{}/{state:?}", f.name),
                run: Box::new(move || in_state(f, Interface::CoSimulation, state)),
            });
        }
        for state in ME_STATES {
            cases.push(Case {
                name: format!("me-state/{}/{state:?}", f.name),
                run: Box::new(move || in_state(f, Interface::ModelExchange, state)),
            });
        }
        if f.call.is_some() {
            use BadInstance::*;
            for bad in [Null, Zeroed, Foreign, Misaligned, Freed] {
                cases.push(Case {
                    name: format!("instance/{}/{bad:?}", f.name),
                    run: Box::new(move || with_instance(f, bad)),
                });
            }
        }
    }
    for (k, a) in arguments::cases().into_iter().enumerate() {
        cases.push(Case {
            name: format!("argument/{}/{}", a.function, a.what),
            run: Box::new(move || {
                let a = &arguments::cases()[k];
                let slave = Slave3::in_state_of(a.interface, a.state);
                let mut ctx = Ctx::new();
                let before = slave.messages().len();
                let got = (a.call)(&mut ctx, &slave);
                judge(&slave.messages()[before..], a.function, got, a.expect);
                still_usable(&slave);
            }),
        });
    }
    cases
}

fn expected(f: &Function, interface: Interface, state: State) -> Expect {
    if f.call.is_none() || fmu_allows(f, interface, state) {
        (f.legal)(state)
    } else {
        error("illegal call in state")
    }
}

fn in_state(f: &'static Function, interface: Interface, state: State) {
    let slave = Slave3::in_state_of(interface, state);
    let mut ctx = Ctx::new();
    let want = expected(f, interface, state);
    let before = slave.messages().len();
    let got = (f.exemplar)(&mut ctx, slave.c);
    let messages = slave.messages();
    judge(&messages[before..], f.name, got, want);
    if f.frees {
        assert!(messages[before..].iter().any(|m| m.2.contains("freed")));
        slave.forget();
        return;
    }
    if want.reason == "illegal call in state" || want.status == Some(fmi3Error) {
        assert_eq!(slave.state(), state, "a refused call changes nothing");
    }
    still_usable(&slave);
}

fn with_instance(f: &'static Function, bad: BadInstance) {
    let live = Slave3::in_state(State::StepComplete);
    let mut ctx = Ctx::new();
    let zeroed = vec![0u64; std::mem::size_of::<Instance>() / 8 + 1];
    let mut foreign = 0x1234_5678_u64;
    let c: fmi3Instance = match bad {
        BadInstance::Null => std::ptr::null_mut(),
        BadInstance::Zeroed => zeroed.as_ptr() as fmi3Instance,
        BadInstance::Foreign => (&mut foreign as *mut u64).cast(),
        BadInstance::Misaligned => (live.c as usize + 1) as fmi3Instance,
        BadInstance::Freed => {
            let gone = Slave3::new();
            let c = gone.c;
            unsafe { fmi3FreeInstance(c) };
            gone.forget();
            c
        }
    };
    let before = live.messages().len();
    let got = (f.exemplar)(&mut ctx, c);
    // No instance, so no logger to tell: only the status says it.
    let want = if f.frees { None } else { Some(fmi3Error) };
    assert_eq!(got, want, "{} with a {bad:?} instance", f.name);
    assert_eq!(
        live.messages().len(),
        before,
        "another instance was touched"
    );
    assert_eq!(live.state(), State::StepComplete);
    still_usable(&live);
}

/// The status is the expected one and, unless OK, a message of that status from that function
/// says why; an OK call logs no problem.
fn judge(new: &[Message], function: &str, got: Option<fmi3Status>, want: Expect) {
    assert_eq!(got, want.status, "{function}: status (log {new:?})");
    match want.status {
        Some(s) if s != fmi3OK => {
            let reason = new
                .iter()
                .find(|m| m.0 == s && m.2.starts_with(function))
                .unwrap_or_else(|| panic!("{function}: no reason logged with status {s}: {new:?}"));
            assert!(
                reason.2.contains(want.reason),
                "{function}: reason {:?} does not mention {:?}",
                reason.2,
                want.reason
            );
        }
        _ => assert!(
            new.iter().all(|m| m.0 == fmi3OK),
            "{function}: a good call logged a problem: {new:?}"
        ),
    }
}

/// The instance still answers: it can be reset, initialised and stepped (or integrated).
fn still_usable(s: &Slave3) {
    assert_eq!(unsafe { fmi3Reset(s.c) }, fmi3OK, "reset after misuse");
    assert_eq!(s.state(), State::Instantiated);
    assert_eq!(s.set_f64("road.length", 10.0), fmi3OK);
    s.init(0.0, None);
    match s.interface() {
        Interface::CoSimulation => s.step(0.0, 0.01),
        Interface::ModelExchange => {
            s.update_discrete_states();
            assert_eq!(unsafe { fmi3EnterContinuousTimeMode(s.c) }, fmi3OK);
            assert_eq!(unsafe { fmi3SetTime(s.c, 0.01) }, fmi3OK);
            let mut dx = [f64::NAN; escooter::model::continuous::STATES];
            let status =
                unsafe { fmi3GetContinuousStateDerivatives(s.c, dx.as_mut_ptr(), dx.len()) };
            assert_eq!(status, fmi3OK, "{}", s.last_message());
            assert!(dx.iter().all(|d| d.is_finite()));
        }
    }
}

fn spawn(name: &str) -> Child {
    Command::new(std::env::current_exe().expect("test binary"))
        .args(["--exact", "misuse_case", "--nocapture", "--test-threads=1"])
        .env(CASE_VAR, name)
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("spawn the test binary")
}

/// What went wrong with a finished or hung child, if anything.
fn verdict(name: &str, mut child: Child, hung: bool) -> Option<String> {
    if hung {
        let _ = child.kill();
    }
    let out = child.wait_with_output().expect("child output");
    let stdout = String::from_utf8_lossy(&out.stdout);
    let ran = stdout.contains(&format!("{DONE_MARK} {name}\n"));
    if !hung && out.status.success() && ran {
        return None;
    }
    let why = if hung {
        format!("hung for more than {TIMEOUT:?}")
    } else {
        format!("exited with {}", out.status)
    };
    Some(format!(
        "{name}: {why}\n{stdout}{}",
        String::from_utf8_lossy(&out.stderr)
    ))
}

#[test]
fn every_misuse_case_in_its_own_process() {
    if std::env::var(CASE_VAR).is_ok() {
        return;
    }
    let names: Vec<String> = all().into_iter().map(|c| c.name).collect();
    let workers = std::thread::available_parallelism().map_or(2, |n| n.get());
    let (mut pending, mut running, mut failures) = (names.iter(), Vec::new(), Vec::new());
    loop {
        while running.len() < workers {
            let Some(name) = pending.next() else { break };
            running.push((name, spawn(name), Instant::now()));
        }
        if running.is_empty() {
            break;
        }
        let mut k = 0;
        while k < running.len() {
            let hung = running[k].2.elapsed() > TIMEOUT;
            if hung || running[k].1.try_wait().expect("try_wait").is_some() {
                let (name, child, _) = running.swap_remove(k);
                failures.extend(verdict(name, child, hung));
            } else {
                k += 1;
            }
        }
        std::thread::sleep(Duration::from_millis(2));
    }
    println!(
        "fmi3 misuse: {} cases, {} failing",
        names.len(),
        failures.len()
    );
    assert!(failures.is_empty(), "{}", failures.join("\n\n"));
}

/// Every function of the standard is exported once, and the FMU's state table agrees with
/// the standard's, function by function, state by state and interface by interface.
#[test]
fn state_table_agrees_with_the_standard() {
    let listed: Vec<_> = FUNCTIONS.iter().map(|f| f.name).collect();
    assert_eq!(
        listed, STANDARD,
        "every function of the standard, once, in order"
    );
    for f in FUNCTIONS {
        let Some(call) = f.call else { continue };
        for interface in [Interface::CoSimulation, Interface::ModelExchange] {
            for &state in states_of(interface) {
                match standard_allows(interface, f.name, state) {
                    Some(_) => assert_eq!(
                        allowed_in(call, interface, state),
                        fmu_allows(f, interface, state),
                        "{} in {state:?} ({interface:?}): state_machine.rs vs the standard",
                        f.name
                    ),
                    // A refused capability is refused in every state, with its reason.
                    None => assert_eq!(call, Call::Unsupported, "{}", f.name),
                }
            }
        }
    }
}

#[test]
fn case_names_are_unique() {
    let mut names: Vec<_> = all().into_iter().map(|c| c.name).collect();
    let n = names.len();
    names.sort();
    names.dedup();
    assert_eq!(names.len(), n);
}
