//! How much the comfort index of a ride moves with tyre lift-off on a given road class when
//! the speed changes by a rounding, or the communication step changes (docs/model.md's figures):
//! `liftoff_sensitivity [phi0=128e-6] [liftoff 0|1=1]`.
use escooter::model::{Inputs, Outputs, Params, Simulator};

fn comfort(params: &Params, speed: f64, seconds: f64, comm_step: f64) -> f64 {
    let inputs = Inputs {
        speed,
        ..Default::default()
    };
    let mut sim = Simulator::new(params, inputs, 0.0).expect("valid parameters");
    let steps = (seconds / comm_step).round() as u64;
    for k in 0..steps {
        // Communication points from step counts, as a master computes them.
        sim.advance((k + 1) as f64 * comm_step - sim.elapsed())
            .expect("valid step");
    }
    Outputs::of(&sim).comfort_index
}

fn main() {
    let mut args = std::env::args().skip(1);
    let mut params = Params::default();
    params.road.phi0 = args.next().and_then(|s| s.parse().ok()).unwrap_or(128e-6);
    params.tire_liftoff = args.next().map(|s| s != "0").unwrap_or(true);
    let speed = 20.0 / 3.6;
    let rel = |a: f64, b: f64| (a - b).abs() / b;
    let base = comfort(&params, speed, 180.0, 180.0);
    for eps in [1e-15, 1e-13, 1e-11, 1e-9] {
        let c = comfort(&params, speed * (1.0 + eps), 180.0, 180.0);
        println!(
            "1 km, speed x (1 + {eps:e}): comfort index moves {:.2e}",
            rel(c, base)
        );
    }
    let base = comfort(&params, speed, 20.0, 2e-3);
    for h in [1e-3, 0.5e-3] {
        let c = comfort(&params, speed, 20.0, h);
        println!(
            "20 s, communication step {h} s instead of 2 ms: moves {:.2e}",
            rel(c, base)
        );
    }
}
