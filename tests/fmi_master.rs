//! Loads the built FMU (`target/fmu/escooter.fmu`, made by `tools/build-fmu`) with the Rust
//! `fmi` crate master of `examples/fmi_master.rs` and rides 10 s of the default road.

#[allow(dead_code)]
#[path = "../examples/fmi_master.rs"]
mod fmi_master;

use std::path::PathBuf;

use fmi_master::{InputTable, Master, Ride};

fn fmu_path() -> PathBuf {
    let path = std::env::var_os("ESCOOTER_FMU")
        .map(PathBuf::from)
        .unwrap_or_else(|| {
            PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("target/fmu/escooter.fmu")
        });
    assert!(
        path.is_file(),
        "{} is missing: build the FMU first with tools/build-fmu",
        path.display()
    );
    path
}

fn ten_second_ride(master: &Master) -> Ride {
    let outputs = master
        .md()
        .get_model_variables()
        .filter(|v| v.causality.to_string() == "output")
        .map(|v| master.var(&v.name).expect("output variable"))
        .collect::<Vec<_>>();
    assert!(!outputs.is_empty(), "the FMU declares no outputs");
    Ride {
        stop_time: 10.0,
        step: 0.01,
        set_stop_time: true,
        start_values: Vec::new(),
        inputs: InputTable::default(),
        outputs,
    }
}

#[test]
fn ten_seconds_at_default_speed() {
    let mut master = Master::new(fmu_path()).expect("import and instantiate the FMU");
    let ride = ten_second_ride(&master);
    let rows = master.run(&ride).expect("ride");
    assert_eq!(rows.len(), 1001, "one row per communication point");

    let col = |name: &str| 1 + ride.outputs.iter().position(|v| v.name == name).unwrap();
    let distance = col("distance");
    let speed = 20.0 / 3.6;
    for row in &rows {
        let (t, d) = (row[0], row[distance]);
        assert!(
            (d - speed * t).abs() <= 1e-12 * (speed * t).max(1.0),
            "distance {d} at t = {t}, expected {}",
            speed * t
        );
        // At t = 0 (no exposure yet) the health caution-zone bounds sqrt(8 h / T) are
        // legitimately infinite; NaN is never acceptable.
        for (var, value) in ride.outputs.iter().zip(&row[1..]) {
            assert!(
                value.is_finite() || (t == 0.0 && value.is_infinite()),
                "{} = {value} at t = {t}",
                var.name
            );
        }
    }
    let az = col("feet.a_z");
    assert!(
        rows.iter().any(|r| r[az] != 0.0),
        "feet.a_z is zero over the whole ride on the default road"
    );
}

#[test]
fn reset_then_run_again_is_identical() {
    let mut master = Master::new(fmu_path()).expect("import and instantiate the FMU");
    let mut ride = ten_second_ride(&master);
    ride.stop_time = 2.0;
    let first = master.run(&ride).expect("first ride");
    master.reset().expect("fmi2Reset");
    let second = master.run(&ride).expect("second ride");
    assert_eq!(first, second);
}
