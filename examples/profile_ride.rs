//! Rides 1000 simulated seconds for profiling (`perf record` or callgrind).
use escooter::model::{Inputs, Params, Simulator};
fn main() {
    let seconds: f64 = std::env::args()
        .nth(1)
        .and_then(|s| s.parse().ok())
        .unwrap_or(1000.0);
    let inputs = Inputs {
        speed: 20.0 / 3.6,
        ..Default::default()
    };
    let mut sim = Simulator::new(&Params::default(), inputs, 0.0).unwrap();
    let t = std::time::Instant::now();
    sim.advance(seconds).unwrap();
    let wall = t.elapsed().as_secs_f64();
    println!(
        "{seconds} s simulated in {wall:.3} s: {:.0}x real time",
        seconds / wall
    );
}
