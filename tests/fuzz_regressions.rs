//! Inputs saved from fuzzing (`tools/fuzz`), replayed through the same harnesses the fuzz
//! targets use: `tests/fuzz_regressions/<target>/<what it found>`.

#[path = "../fuzz/harness/mod.rs"]
mod harness;

use std::cell::Cell;
use std::path::Path;

fn saved_inputs() -> Vec<(String, String, Vec<u8>)> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fuzz_regressions");
    let mut inputs = Vec::new();
    for target in std::fs::read_dir(&root).expect("tests/fuzz_regressions") {
        let target = target.unwrap().path();
        for file in std::fs::read_dir(&target).unwrap() {
            let file = file.unwrap().path();
            inputs.push((
                target.file_name().unwrap().to_string_lossy().into_owned(),
                file.file_name().unwrap().to_string_lossy().into_owned(),
                std::fs::read(&file).unwrap(),
            ));
        }
    }
    inputs.sort();
    inputs
}

fn replay(target: &str, data: &[u8]) {
    match target {
        "deserialize_bytes" => harness::states::deserialize_bytes(data),
        "deserialize_mutated" => harness::states::deserialize_mutated(data),
        "call_sequence" => harness::sequence::call_sequence(data),
        "fmi3_call_sequence" => harness::fmi3_sequence::fmi3_call_sequence(data),
        other => panic!("no fuzz target {other}"),
    }
}

/// No saved input crashes, hangs or breaks a harness invariant (a panic inside the FMU is
/// caught there and is not counted here; see the next test).
#[test]
fn saved_fuzz_inputs_replay_cleanly() {
    let inputs = saved_inputs();
    assert!(!inputs.is_empty());
    for (target, name, data) in &inputs {
        eprintln!("replaying {target}/{name}");
        replay(target, data);
    }
}

thread_local! {
    static PANICS: Cell<usize> = const { Cell::new(0) };
}

/// Stricter: no panic at all, even one the FMU contains. Fails while the model panics on
/// parameters it accepts (singular stiffness or mass matrix).
#[test]
fn saved_fuzz_inputs_raise_no_panic() {
    let default = std::panic::take_hook();
    std::panic::set_hook(Box::new(move |info| {
        PANICS.with(|p| p.set(p.get() + 1));
        default(info);
    }));
    for (target, name, data) in saved_inputs() {
        PANICS.with(|p| p.set(0));
        replay(&target, &data);
        assert_eq!(
            PANICS.with(Cell::get),
            0,
            "{target}/{name} panicked inside the FMU"
        );
    }
}

/// The harnesses themselves work: unmodified states, every edit operation, a few programs.
#[test]
fn harnesses_run_on_simple_inputs() {
    for base in 0..4u8 {
        harness::states::deserialize_mutated(&[base, 1]);
        harness::states::deserialize_bytes(&harness::states::base_states()[base as usize]);
        for op in 0..8u8 {
            let edit = [base, 1, op, 40, 0, 0, 0, 7, 0, 0, 0, 0, 0, 0, 0];
            harness::states::deserialize_mutated(&edit);
        }
    }
    // Every opcode once, then a ride: instantiate, set up, initialise, step, save, restore.
    harness::sequence::call_sequence(&(0..28).flat_map(|op| [op, 1, 1, 1, 1]).collect::<Vec<_>>());
    harness::sequence::call_sequence(&[
        1, 0, 0, 0, 0, 0, 2, 3, 22, 0, 10, 22, 0, 10, 14, 0, 17, 0, 18, 1, 15, 1, 4, 5,
    ]);
    // The same for FMI 3.0: initialise, step, save, serialize, load, restore, reset.
    let every_fmi3_op: Vec<u8> = (0..24).flat_map(|op| [op, 1, 1, 1, 1]).collect();
    harness::fmi3_sequence::fmi3_call_sequence(&every_fmi3_op);
    harness::fmi3_sequence::fmi3_call_sequence(&[
        1, 0, 0, 0, 0, 0, 2, 20, 0, 10, 5, 20, 0, 10, 5, 15, 0, 18, 0, 19, 1, 0, 16, 1, 3, 4,
    ]);
    // FMI 3.0 Model Exchange: every opcode once on a Model Exchange instance, then a life
    // (tests/fuzz_regressions/fmi3_call_sequence/model-exchange-lifecycle).
    let every_me_op: Vec<u8> = [224, 0]
        .into_iter()
        .chain((224..=234).flat_map(|op| [op, 1, 1, 1, 1]))
        .collect();
    harness::fmi3_sequence::fmi3_call_sequence(&every_me_op);
    let life = std::fs::read(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/fuzz_regressions/fmi3_call_sequence/model-exchange-lifecycle"
    ))
    .unwrap();
    harness::fmi3_sequence::fmi3_call_sequence(&life);
}
