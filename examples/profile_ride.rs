//! Rides for profiling (`perf record` or callgrind): `profile_ride [seconds] [liftoff 0|1]`.
use escooter::model::{Inputs, Params, Simulator};
fn main() {
    let mut args = std::env::args().skip(1);
    let seconds: f64 = args.next().and_then(|s| s.parse().ok()).unwrap_or(1000.0);
    let liftoff = args.next().map(|s| s != "0").unwrap_or(true);
    let inputs = Inputs {
        speed: 20.0 / 3.6,
        ..Default::default()
    };
    let params = Params {
        tire_liftoff: liftoff,
        ..Params::default()
    };
    let mut sim = Simulator::new(&params, inputs, 0.0).unwrap();
    let t = std::time::Instant::now();
    sim.advance(seconds).unwrap();
    let wall = t.elapsed().as_secs_f64();
    println!(
        "{seconds} s simulated in {wall:.6} s: {:.0}x real time",
        seconds / wall
    );
}
