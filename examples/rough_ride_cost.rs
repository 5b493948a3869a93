//! What rough-road rides with lift-off cost (`docs/chaos.md#cost`): per road class, 60 s at
//! 20 km/h in one step, the contact changes located per second and the simulated seconds per
//! CPU second, with lift-off and with the linear tyre side by side in one run.
use escooter::model::{Inputs, Params, Simulator};

const ROADS: [(&str, f64); 5] = [
    ("AB", 2e-6),
    ("BC", 8e-6),
    ("CD", 32e-6),
    ("DE", 128e-6),
    ("EF", 512e-6),
];

fn ride(phi0: f64, liftoff: bool, seconds: f64) -> (f64, usize) {
    let mut p = Params::default();
    p.road.phi0 = phi0;
    p.tire_liftoff = liftoff;
    let inputs = Inputs {
        speed: 20.0 / 3.6,
        ..Default::default()
    };
    let mut sim = Simulator::new(&p, inputs, 0.0).unwrap();
    sim.log_contact_changes();
    let t = std::time::Instant::now();
    sim.advance(seconds).unwrap();
    (t.elapsed().as_secs_f64(), sim.contact_changes().len())
}

fn main() {
    let seconds: f64 = std::env::args()
        .nth(1)
        .and_then(|s| s.parse().ok())
        .unwrap_or(60.0);
    println!(
        "| road | contact changes 1/s | lift-off: simulated s per CPU s | linear tyre | ratio |"
    );
    println!("|---|---:|---:|---:|---:|");
    for (name, phi0) in ROADS {
        let (wall, changes) = ride(phi0, true, seconds);
        let (linear, _) = ride(phi0, false, seconds);
        println!(
            "| {name} | {:.1} | {:.0} | {:.0} | {:.2} |",
            changes as f64 / seconds,
            seconds / wall,
            seconds / linear,
            wall / linear
        );
    }
}
