//! Step invariance in distribution (`docs/chaos.md#step-invariance-in-distribution`): with tyre
//! lift-off on rough roads one ride is a sample of a chaotic system, so the communication step
//! may move it inside its distribution but must not move the distribution. Seeded, so
//! deterministic; `tools/step-ensembles` is the larger report (400 rides of 180 s).

use escooter::model::{Inputs, Outputs, Params, Simulator};

/// Rides per road and step, and their length [s].
const RIDES: u64 = 64;
const SECONDS: f64 = 60.0;
/// Communication steps [s]; `None` is one step for the whole ride.
const STEPS: [Option<f64>; 5] = [None, Some(5e-3), Some(2e-3), Some(1e-3), Some(0.37e-3)];
/// Road classes by `road.phi0` [m3].
const ROADS: [(&str, f64); 3] = [("BC", 8e-6), ("CD", 32e-6), ("DE", 128e-6)];

/// The comfort index of one ride on road seed `seed` at communication step `comm`.
fn comfort_index(phi0: f64, seed: u64, comm: Option<f64>) -> f64 {
    let mut p = Params::default();
    p.road.phi0 = phi0;
    p.road.seed = seed;
    let inputs = Inputs {
        speed: 20.0 / 3.6,
        ..Default::default()
    };
    let mut sim = Simulator::new(&p, inputs, 0.0).unwrap();
    match comm {
        None => {
            sim.advance(SECONDS).unwrap();
        }
        Some(dt) => {
            let n = (SECONDS / dt).round() as u64;
            for k in 1..=n {
                // Communication points from step counts, as a master computes them.
                let t = (k as f64 * dt).min(SECONDS);
                sim.advance(t - sim.time()).unwrap();
            }
            if sim.time() < SECONDS {
                sim.advance(SECONDS - sim.time()).unwrap();
            }
        }
    }
    Outputs::of(&sim).comfort_index
}

/// Mean and standard error of the mean.
fn mean_se(x: &[f64]) -> (f64, f64) {
    let n = x.len() as f64;
    let mean = x.iter().sum::<f64>() / n;
    let var = x.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / (n - 1.0);
    (mean, (var / n).sqrt())
}

/// Comfort indices of every seed at every step, on two threads.
fn ensembles(phi0: f64) -> Vec<Vec<f64>> {
    STEPS
        .iter()
        .map(|&comm| {
            std::thread::scope(|s| {
                let halves: Vec<_> = (0..2u64)
                    .map(|part| {
                        s.spawn(move || {
                            (1..=RIDES)
                                .filter(|seed| seed % 2 == part)
                                .map(|seed| comfort_index(phi0, seed, comm))
                                .collect::<Vec<_>>()
                        })
                    })
                    .collect();
                halves.into_iter().flat_map(|h| h.join().unwrap()).collect()
            })
        })
        .collect()
}

#[test]
fn mean_comfort_index_does_not_depend_on_the_communication_step() {
    for (name, phi0) in ROADS {
        let rides = ensembles(phi0);
        let stats: Vec<(f64, f64)> = rides.iter().map(|r| mean_se(r)).collect();
        for (i, (m, se)) in stats.iter().enumerate() {
            println!("{name} {:?}: {m:.5} ± {se:.5} m/s2", STEPS[i]);
            // An ensemble whose rides were all the same would make the test toothless.
            assert!(*se > 1e-3 * m, "{name}: no spread over seeds");
        }
        let mut differs = 0;
        for a in 0..STEPS.len() {
            for b in a + 1..STEPS.len() {
                let ((ma, sa), (mb, sb)) = (stats[a], stats[b]);
                let z = (ma - mb) / (sa * sa + sb * sb).sqrt();
                println!(
                    "{name} {:?} vs {:?}: {z:+.2} combined s.e.",
                    STEPS[a], STEPS[b]
                );
                assert!(
                    z.abs() < 3.0,
                    "{name}: {:?} vs {:?} differ by {z:.2} combined s.e.",
                    STEPS[a],
                    STEPS[b]
                );
                differs += rides[a].iter().zip(&rides[b]).any(|(x, y)| x != y) as usize;
            }
        }
        // The steps do change single rides (lift-off on rough roads is chaotic): the agreement
        // is one of distributions, not of trajectories.
        assert!(differs > 0, "{name}: every step gave identical rides");
    }
}
