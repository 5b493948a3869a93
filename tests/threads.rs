//! Instances on many threads at once (one thread per instance) share nothing: 8 threads each
//! ride 100 interleaved instances, and every result is bit-identical to the same ride alone.

mod common;

use std::sync::Barrier;
use std::time::Instant;

use common::Fmu;
use escooter::fmi2::ffi::fmi2OK;

const THREADS: usize = 8;
const PER_THREAD: usize = 100;
const STEP: f64 = 0.01;
const STEPS: usize = 50; // 0.5 s
const WATCH: [&str; 7] = [
    "feet.a_z",
    "feet.awz_rms",
    "seat.vdv_z",
    "body.pitch",
    "tire.front_force",
    "distance",
    "comfort.index",
];

/// Ride `k`: its own road seed and speed on a 50 m road.
fn start(k: usize) -> Fmu {
    let f = Fmu::new(&format!("ride{k}"));
    assert_eq!(f.set_real("road.length", 50.0), fmi2OK);
    assert_eq!(f.set_real("road.phi0", 8e-6), fmi2OK);
    assert_eq!(f.set_integer("road.seed", k as i32), fmi2OK);
    assert_eq!(f.set_real("speed", 1.0 + (k % 17) as f64 * 0.7), fmi2OK);
    f.init(0.0, None);
    f
}

fn step(f: &Fmu, k: usize, n: usize) {
    let t = n as f64 * STEP;
    let bump = 0.002 * ((k + n) as f64 * 0.3).sin();
    assert_eq!(f.set_real("road_height", bump), fmi2OK);
    assert_eq!(f.step(t, STEP), fmi2OK);
}

fn result(f: &Fmu) -> Vec<u64> {
    let mut r: Vec<u64> = WATCH.iter().map(|n| f.real(n).to_bits()).collect();
    r.push(f.integer("health.zone") as u64);
    r
}

fn alone(k: usize) -> Vec<u64> {
    let f = start(k);
    (0..STEPS).for_each(|n| step(&f, k, n));
    result(&f)
}

/// One thread's instances, all alive at once and stepped in turn.
fn interleaved(first: usize) -> Vec<Vec<u64>> {
    let rides: Vec<Fmu> = (first..first + PER_THREAD).map(start).collect();
    for n in 0..STEPS {
        for (i, f) in rides.iter().enumerate() {
            step(f, first + i, n);
        }
    }
    rides.iter().map(result).collect()
}

#[test]
fn concurrent_instances_match_serial_runs_bit_for_bit() {
    let t = Instant::now();
    let serial: Vec<Vec<u64>> = (0..THREADS * PER_THREAD).map(alone).collect();
    let serial_time = t.elapsed();

    let barrier = Barrier::new(THREADS);
    let t = Instant::now();
    let parallel: Vec<Vec<u64>> = std::thread::scope(|s| {
        let handles: Vec<_> = (0..THREADS)
            .map(|i| {
                let barrier = &barrier;
                s.spawn(move || {
                    barrier.wait();
                    interleaved(i * PER_THREAD)
                })
            })
            .collect();
        handles
            .into_iter()
            .flat_map(|h| h.join().expect("thread"))
            .collect()
    });
    let parallel_time = t.elapsed();
    println!(
        "{} rides: serial {serial_time:.2?}, {THREADS} threads {parallel_time:.2?}",
        serial.len()
    );

    for (k, (s, p)) in serial.iter().zip(&parallel).enumerate() {
        assert_eq!(s, p, "ride {k} differs when run alongside the others");
    }
    // The rides really differ from one another, so equality above means something.
    let distinct: std::collections::HashSet<_> = serial.iter().collect();
    assert!(distinct.len() > serial.len() * 9 / 10);
}
