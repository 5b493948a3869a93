//! The FMI 2.0.4 calling sequence for Co-Simulation (§4.2.4, table "Calling Sequence of
//! Co-Simulation C Functions"), transcribed from the standard independently of
//! `src/fmi2/state_machine.rs`.

use escooter::fmi2::state_machine::State;

/// Columns of the standard's table, in its order.
const COLUMNS: [&str; 10] = [
    "startEnd",
    "instantiated",
    "initializationMode",
    "stepComplete",
    "stepInProgress",
    "stepFailed",
    "stepCanceled",
    "terminated",
    "error",
    "fatal",
];

/// `x` allowed; `r` allowed for some variables only (the table's footnotes: which variables may
/// be set or read in that state, checked per variable by the FMU); `d` allowed, but the
/// values are for debugging only (footnotes 7 and 8); `.` not allowed.
const TABLE: &str = "
fmi2GetTypesPlatform          x x x x x x x x x x
fmi2GetVersion                x x x x x x x x x x
fmi2SetDebugLogging           . x x x x x x x x .
fmi2Instantiate               x . . . . . . . . .
fmi2FreeInstance              . x x x . x x x x .
fmi2SetupExperiment           . x . . . . . . . .
fmi2EnterInitializationMode   . x . . . . . . . .
fmi2ExitInitializationMode    . . x . . . . . . .
fmi2Terminate                 . . . x . x . . . .
fmi2Reset                     . x x x . x x x x .
fmi2GetReal                   . . r x . d d x d .
fmi2GetInteger                . . r x . d d x d .
fmi2GetBoolean                . . r x . d d x d .
fmi2GetString                 . . r x . d d x d .
fmi2SetReal                   . r r r . . . . . .
fmi2SetInteger                . r r r . . . . . .
fmi2SetBoolean                . r r r . . . . . .
fmi2SetString                 . r r r . . . . . .
fmi2GetFMUstate               . x x x . d d x d .
fmi2SetFMUstate               . x x x . x x x d .
fmi2FreeFMUstate              . x x x . x d x d .
fmi2SerializedFMUstateSize    . x x x . x d x d .
fmi2SerializeFMUstate         . x x x . d d x d .
fmi2DeSerializeFMUstate       . x x x . x x x d .
fmi2GetDirectionalDerivative  . . x x . d d x d .
fmi2SetRealInputDerivatives   . x x x . . . . . .
fmi2GetRealOutputDerivatives  . . . x . d x x d .
fmi2DoStep                    . . . x . . . . . .
fmi2CancelStep                . . . . x . . . . .
fmi2GetStatus                 . . . x x x . x . .
fmi2GetRealStatus             . . . x x x . x . .
fmi2GetIntegerStatus          . . . x x x . x . .
fmi2GetBooleanStatus          . . . x x x . x . .
fmi2GetStringStatus           . . . x x x . x . .
";

/// The standard's column for one of this FMU's states.
pub fn column(state: State) -> &'static str {
    match state {
        State::Instantiated => "instantiated",
        State::InitializationMode => "initializationMode",
        State::StepComplete => "stepComplete",
        State::StepFailed => "stepFailed",
        State::Terminated => "terminated",
        State::Error => "error",
    }
}

/// The table entry for a function in a state.
pub fn entry(function: &str, state: State) -> char {
    let col = COLUMNS
        .iter()
        .position(|c| *c == column(state))
        .expect("a column");
    let row = TABLE
        .lines()
        .map(|l| l.split_whitespace().collect::<Vec<_>>())
        .find(|cells| cells.first() == Some(&function))
        .unwrap_or_else(|| panic!("{function} has no row in the standard's table"));
    assert_eq!(row.len(), COLUMNS.len() + 1, "row of {function}");
    row[col + 1].chars().next().expect("one character")
}

/// Every function the standard lists, in table order.
pub fn functions() -> Vec<&'static str> {
    TABLE
        .lines()
        .filter_map(|l| l.split_whitespace().next())
        .collect()
}

/// True if the standard allows the call at all in that state.
pub fn allows(function: &str, state: State) -> bool {
    entry(function, state) != '.'
}

/// What this FMU is documented to do differently: after an internal fault it refuses what
/// the standard allows "for debugging only", since its data may be corrupt.
pub fn fmu_allows(function: &str, state: State) -> bool {
    match entry(function, state) {
        '.' => false,
        'd' => state != State::Error,
        _ => true,
    }
}
