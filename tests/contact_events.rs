//! Rides with tyre lift-off against the independent event-locating reference of
//! `tests/reference` (`docs/model.md#contact-events`).

mod reference;

use escooter::model::simulator::ContactChange;
use escooter::model::{Inputs, Outputs, Params, Simulator};
use reference::{ride, SampledRoad, Scooter, TableRoad, Tolerance};

/// Road classes by `road.phi0` [m3].
const BC: f64 = 8e-6;
const CD: f64 = 32e-6;
const DE: f64 = 128e-6;
const EF: f64 = 512e-6;

/// Communication steps [s]; `None` is one step for the whole ride.
const STEPS: [Option<f64>; 5] = [Some(0.37e-3), Some(1e-3), Some(2e-3), Some(5e-3), None];

fn params(phi0: f64) -> Params {
    let mut p = Params::default();
    p.road.phi0 = phi0;
    p
}

/// Communication points of a ride of `secs` in steps of `comm` (from step counts, as a master
/// computes them).
fn points(comm: Option<f64>, secs: f64) -> Vec<f64> {
    match comm {
        None => vec![secs],
        Some(dt) => {
            let n = (secs / dt).round() as usize;
            (1..=n).map(|k| k as f64 * dt).collect()
        }
    }
}

/// The FMU's outputs at `times`, and the contact changes it located.
fn fmu(p: &Params, speed: f64, times: &[f64]) -> (Vec<Outputs>, Vec<ContactChange>) {
    let inputs = Inputs {
        speed,
        ..Default::default()
    };
    let mut sim = Simulator::new(p, inputs, 0.0).unwrap();
    sim.log_contact_changes();
    let out = times
        .iter()
        .map(|&t| {
            sim.advance(t - sim.time()).unwrap();
            Outputs::of(&sim)
        })
        .collect();
    (out, sim.contact_changes().to_vec())
}

/// Largest time between a reference contact change and the FMU's of the same tyre and kind.
fn change_error(fmu: &[ContactChange], reference: &[reference::ContactChange]) -> f64 {
    let mut worst = 0.0f64;
    for r in reference {
        let touches = |c: &ContactChange| {
            if r.wheel == 0 {
                c.mode.front()
            } else {
                c.mode.rear()
            }
        };
        let nearest = fmu
            .iter()
            .filter(|c| touches(c) == r.touches)
            .map(|c| (c.time - r.t).abs())
            .fold(f64::INFINITY, f64::min);
        worst = worst.max(nearest);
    }
    worst
}

/// Largest of the r.m.s. differences of `feet.a_z` and `feet.a_x` relative to the r.m.s. of
/// the reference's `scale` (its samples over the whole ride).
fn feet_error(fmu: &[Outputs], reference: &[(f64, f64)], scale: &[(f64, f64)]) -> f64 {
    let rms = |v: &mut dyn Iterator<Item = f64>, n: usize| {
        (v.map(|x| x * x).sum::<f64>() / n as f64).sqrt()
    };
    let (n, m) = (fmu.len(), scale.len());
    let ez = rms(
        &mut fmu.iter().zip(reference).map(|(o, r)| o.feet_a_z - r.0),
        n,
    );
    let ex = rms(
        &mut fmu.iter().zip(reference).map(|(o, r)| o.feet_a_x - r.1),
        n,
    );
    let sz = rms(&mut scale.iter().map(|r| r.0), m);
    let sx = rms(&mut scale.iter().map(|r| r.1), m);
    (ez / sz).max(ex / sx)
}

/// The knots where the FMU samples the road: its grid and the communication points.
fn knots(p: &Params, times: &[f64]) -> Vec<f64> {
    let secs = *times.last().unwrap();
    let cells = (secs / p.step).round() as usize;
    let mut k: Vec<f64> = (0..=cells).map(|n| n as f64 * p.step).collect();
    k.extend_from_slice(times);
    k
}

/// One ride against the reference at every communication step: the largest relative r.m.s.
/// difference of the feet accelerations from the reference on the road the FMU samples, the
/// same from the reference on the road table itself, and the largest contact change error [s].
fn against_reference(phi0: f64, kmh: f64, secs: f64) -> Vec<(f64, f64, f64)> {
    let p = params(phi0);
    let speed = kmh / 3.6;
    let table = TableRoad::new(&p, speed);
    let s = Scooter::new(&p);
    let scale = ride(&s, &table, &points(Some(1e-4), secs), Tolerance::default()).feet;
    STEPS
        .iter()
        .map(|&comm| {
            let times = points(comm, secs);
            let (out, changes) = fmu(&p, speed, &times);
            let sampled = SampledRoad::new(&table, knots(&p, &times));
            let r = ride(&s, &sampled, &times, Tolerance::default());
            let r_table = ride(&s, &table, &times, Tolerance::default());
            let e = feet_error(&out, &r.feet, &scale);
            let e_table = feet_error(&out, &r_table.feet, &scale);
            assert_eq!(
                changes.len(),
                r.changes.len(),
                "phi0 {phi0} {kmh} km/h {comm:?}: contact changes located"
            );
            let ec = change_error(&changes, &r.changes);
            println!(
                "phi0 {phi0:.0e} {kmh} km/h comm {comm:?}: {e:.2e} (road table {e_table:.2e}), {} contact changes within {ec:.1e} s",
                r.changes.len()
            );
            (e, e_table, ec)
        })
        .collect()
}

#[test]
fn first_second_of_rough_rides_matches_the_reference() {
    for phi0 in [CD, DE, EF] {
        for kmh in [10.0, 20.0] {
            for (e, e_table, ec) in against_reference(phi0, kmh, 1.0) {
                assert!(e < 1e-5, "feet accelerations {e:.2e} from the reference");
                assert!(
                    ec < 1e-6,
                    "a contact change {ec:.1e} s from the reference's"
                );
                // The cubic road between samples, against the table itself (2 ms steps).
                assert!(e_table < 1e-4, "{e_table:.2e} from the road table's ride");
            }
        }
    }
}

#[test]
fn twenty_seconds_of_bc_match_the_reference() {
    let p = params(BC);
    let speed = 20.0 / 3.6;
    let table = TableRoad::new(&p, speed);
    let s = Scooter::new(&p);
    // The ride is not chaotic: the reference and its twin 1e-10 m/s apart stay together.
    let times = points(Some(1e-3), 20.0);
    let a = ride(&s, &table, &times, Tolerance::default()).feet;
    let b = reference::ride_perturbed(&s, &table, &times, Tolerance::default(), 1e-10).feet;
    let twins = a
        .iter()
        .zip(&b)
        .map(|(x, y)| (x.0 - y.0).abs())
        .fold(0.0, f64::max)
        / (a.iter().map(|x| x.0 * x.0).sum::<f64>() / a.len() as f64).sqrt();
    println!("BC twins: {twins:.2e}");
    assert!(
        twins < 1e-6,
        "the BC reference and its twin part by {twins:.2e}"
    );
    for (e, _, ec) in against_reference(BC, 20.0, 20.0) {
        assert!(e < 1e-4, "feet accelerations {e:.2e} from the reference");
        // Over 20 s and 363 changes the small differences move a grazing change by up to
        // 2 us (0.37 ms steps, whose lengths are resolved to 1.2e-10 s).
        assert!(
            ec < 1e-5,
            "a contact change {ec:.1e} s from the reference's"
        );
    }
}

/// Pairs of contact changes of one tyre inside one internal step (a flight or a touch that
/// begins and ends there: what a check at the pieces' ends alone would miss).
fn changes_inside_a_step(changes: &[reference::ContactChange], step: f64) -> usize {
    (0..2)
        .map(|wheel| {
            let own: Vec<_> = changes.iter().filter(|c| c.wheel == wheel).collect();
            own.windows(2)
                .filter(|w| (w[0].t / step).floor() == (w[1].t / step).floor())
                .count()
        })
        .sum()
}

/// With an internal step of 10 ms some flights and touches begin and end inside one step, the
/// piece in the same mode at both ends: the screen of `contact_screen` finds every one, to
/// 1e-6 s of the reference. Communication steps of a quarter step (whole ticks) and one step.
#[test]
fn short_flights_inside_a_step_are_found() {
    let mut hidden = 0;
    let stiff = Some(3.5e5);
    for (phi0, kmh, tire_k) in [
        (BC, 20.0, stiff),
        (CD, 10.0, None),
        (CD, 25.0, stiff),
        (DE, 25.0, stiff),
    ] {
        let mut p = params(phi0);
        p.step = 1e-2;
        if let Some(k) = tire_k {
            p.tire_k = k;
        }
        let speed = kmh / 3.6;
        let table = TableRoad::new(&p, speed);
        let s = Scooter::new(&p);
        for comm in [Some(p.step / 4.0), None] {
            let times = points(comm, 2.0);
            let (out, changes) = fmu(&p, speed, &times);
            let sampled = SampledRoad::new(&table, knots(&p, &times));
            let r = ride(&s, &sampled, &times, Tolerance::default());
            let inside = changes_inside_a_step(&r.changes, p.step);
            hidden += inside;
            let ec = change_error(&changes, &r.changes);
            let e = feet_error(&out, &r.feet, &r.feet);
            println!(
                "phi0 {phi0:.0e} {kmh} km/h tyre {tire_k:?} comm {comm:?}: {} changes ({inside} \
                 in pairs inside a step), within {ec:.1e} s; feet {e:.1e}",
                r.changes.len()
            );
            assert_eq!(changes.len(), r.changes.len(), "contact changes located");
            assert!(
                ec < 1e-6,
                "a contact change {ec:.1e} s from the reference's"
            );
            assert!(e < 1e-5, "feet accelerations {e:.2e} from the reference");
        }
    }
    assert!(
        hidden >= 6,
        "only {hidden} pairs inside a step: the test sees too few"
    );
}

/// The ISO results that sum a ride up, by name.
fn iso_results(o: &Outputs) -> [(&'static str, f64); 10] {
    [
        ("feet.awz_rms", o.feet.awz_rms),
        ("feet.awx_rms", o.feet.awx_rms),
        ("comfort.index", o.comfort_index),
        ("health.index", o.health_index),
        ("feet.vdv_z", o.feet.vdv_z),
        ("feet.mtvv_z", o.feet.mtvv_z),
        ("seat.awz_rms", o.seat.awz_rms),
        ("seat.awx_rms", o.seat.awx_rms),
        ("hands.ahw_z_rms", o.hands.ahw_z_rms),
        ("hands.ahw_x_rms", o.hands.ahw_x_rms),
    ]
}

/// On rides with lift-off that are not chaotic (BC and AB at 20 km/h, the reference and its
/// twin together for 20 s), the ISO results after 20.35 s (a whole number of every step)
/// agree within 0.01 % at every communication step.
#[test]
fn iso_results_of_non_chaotic_rides_do_not_depend_on_the_step() {
    for phi0 in [2e-6, BC] {
        let p = params(phi0);
        let secs = 20.35;
        let results: Vec<_> = STEPS
            .iter()
            .map(|&comm| {
                let (out, changes) = fmu(&p, 20.0 / 3.6, &points(comm, secs));
                (comm, iso_results(out.last().unwrap()), changes.len())
            })
            .collect();
        let (_, base, _) = &results[0];
        for (comm, r, changes) in &results {
            let worst = r
                .iter()
                .zip(base)
                .map(|((name, v), (_, b))| ((v - b).abs() / b.abs(), *name))
                .fold((0.0, ""), |m, x| if x.0 > m.0 { x } else { m });
            println!(
                "phi0 {phi0:.0e} comm {comm:?}: {changes} contact changes, ISO results within \
                 {:.1e} of 0.37 ms ({})",
                worst.0, worst.1
            );
            assert!(worst.0 < 1e-4, "{} differs by {:.1e}", worst.1, worst.0);
        }
    }
}
