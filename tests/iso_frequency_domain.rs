//! Accuracy claim of `docs/model.md#numerics`: with `tire.liftoff = false`, over one full road
//! period, the time-domain `feet.a_v`, `feet.awz_rms` and `feet.awx_rms` are within 2 % of the
//! frequency-domain values `sqrt(sum_i A_i^2 |H_i|^2 / 2)` of `model::frequency`.
//!
//! Run with `cargo test --release --test iso_frequency_domain -- --nocapture` for the numbers.

use escooter::model::frequency::feet_iso_rms;
use escooter::model::plant::Plant;
use escooter::model::road::RoadProfile;
use escooter::model::{Inputs, Outputs, Params, Simulator};

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

/// Rides `periods` road periods at constant `speed` with a 0.1 s communication step and
/// returns the outputs at the end of each period.
fn ride(p: &Params, speed: f64, periods: usize) -> Vec<Outputs> {
    let inputs = Inputs {
        speed,
        ..Inputs::default()
    };
    let mut sim = Simulator::new(p, inputs, 0.0).unwrap();
    let period = p.road.length / speed;
    let dt = 0.1;
    let per = (period / dt).round() as usize;
    assert!(
        (per as f64 * dt - period).abs() < 1e-9,
        "0.1 s divides the period"
    );
    (0..periods)
        .map(|_| {
            for _ in 0..per {
                sim.advance(dt).unwrap();
            }
            Outputs::of(&sim)
        })
        .collect()
}

#[test]
fn feet_iso_values_match_frequency_domain_over_one_period() {
    let p = Params {
        tire_liftoff: false,
        ..Params::default()
    };
    let speed = 20.0 / 3.6;
    let road = RoadProfile::new(&p.road).unwrap();
    assert_eq!(road.harmonics().len(), 2991);
    let plant = Plant::new(&p);
    let (fz, fx, fv) = feet_iso_rms(&plant, &road, speed);

    let out = ride(&p, speed, 2);
    let period = p.road.length / speed;
    for (k, o) in out.iter().enumerate() {
        assert!(rel(o.distance, (k + 1) as f64 * p.road.length) < 1e-12);
    }
    let one = &out[0];
    let (ez, ex, ev) = (
        rel(one.feet.awz_rms, fz),
        rel(one.feet.awx_rms, fx),
        rel(one.feet.a_v, fv),
    );
    eprintln!(
        "frequency domain: awz_rms {fz:.6}, awx_rms {fx:.6}, a_v {fv:.6} m/s2\n\
         one period (1 km, {period:.1} s, start transient included): awz_rms {:.6} ({:.3} %), \
         awx_rms {:.6} ({:.3} %), a_v {:.6} ({:.3} %)",
        one.feet.awz_rms,
        100.0 * ez,
        one.feet.awx_rms,
        100.0 * ex,
        one.feet.a_v,
        100.0 * ev
    );

    // Two periods, and the second period alone (mean squares are additive over time).
    let two = &out[1];
    let second = |rms1: f64, rms2: f64| (2.0 * rms2 * rms2 - rms1 * rms1).sqrt();
    let (sz, sx) = (
        second(one.feet.awz_rms, two.feet.awz_rms),
        second(one.feet.awx_rms, two.feet.awx_rms),
    );
    let sv = sz.hypot(sx);
    eprintln!(
        "two periods: awz_rms {:.3} %, awx_rms {:.3} %, a_v {:.3} %; second period alone \
         (no start transient): awz_rms {:.2e}, awx_rms {:.2e}, a_v {:.2e} relative",
        100.0 * rel(two.feet.awz_rms, fz),
        100.0 * rel(two.feet.awx_rms, fx),
        100.0 * rel(two.feet.a_v, fv),
        rel(sz, fz),
        rel(sx, fx),
        rel(sv, fv)
    );

    assert!(ev < 0.02, "feet.a_v {} vs {fv}: {ev}", one.feet.a_v);
    assert!(ez < 0.02, "feet.awz_rms {} vs {fz}: {ez}", one.feet.awz_rms);
    assert!(ex < 0.02, "feet.awx_rms {} vs {fx}: {ex}", one.feet.awx_rms);
    // Without the start transient the periodic steady state is reproduced much more tightly.
    for (name, e) in [
        ("awz", rel(sz, fz)),
        ("awx", rel(sx, fx)),
        ("a_v", rel(sv, fv)),
    ] {
        assert!(e < 1e-4, "second period {name}: {e}");
    }
}
