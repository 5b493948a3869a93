//! Hand-arm vibration at the handlebar (`docs/model.md#hand-arm`) and the daily exposure
//! outputs (`docs/model.md#daily-exposure`): the Wh weighting against the weighting factors
//! tabulated in ISO 5349-1, the ride's Wh r.m.s. against a frequency-domain reference that
//! does not use the filters' realisation, and the exposure outputs against their formulas.
//!
//! Run with `cargo test --release --test hand_arm -- --nocapture` for the numbers.

use escooter::model::dynamics::Axis;
use escooter::model::exposure::NEVER;
use escooter::model::frequency::FrequencyModel;
use escooter::model::iso2631::EIGHT_HOURS;
use escooter::model::plant::Plant;
use escooter::model::road::RoadProfile;
use escooter::model::weighting::{magnitude, response, state_space, Weighting};
use escooter::model::{Inputs, Outputs, Params, Simulator};
use std::f64::consts::PI;

/// ISO 5349-1:2001, Annex A, Table A.2: the frequency weighting factors `W_hi` of Wh for the
/// one-third-octave bands from 6.3 Hz to 1250 Hz (band number n, nominal centre frequency,
/// factor). The factors are those of the exact band centres `10^(n/10)` Hz.
const TABLE_A2: [(i32, f64, f64); 24] = [
    (8, 6.3, 0.727),
    (9, 8.0, 0.873),
    (10, 10.0, 0.951),
    (11, 12.5, 0.958),
    (12, 16.0, 0.896),
    (13, 20.0, 0.782),
    (14, 25.0, 0.647),
    (15, 31.5, 0.519),
    (16, 40.0, 0.411),
    (17, 50.0, 0.324),
    (18, 63.0, 0.256),
    (19, 80.0, 0.202),
    (20, 100.0, 0.160),
    (21, 125.0, 0.127),
    (22, 160.0, 0.101),
    (23, 200.0, 0.0799),
    (24, 250.0, 0.0634),
    (25, 315.0, 0.0503),
    (26, 400.0, 0.0398),
    (27, 500.0, 0.0314),
    (28, 630.0, 0.0245),
    (29, 800.0, 0.0186),
    (30, 1000.0, 0.0135),
    (31, 1250.0, 0.00894),
];

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

#[test]
fn wh_matches_the_tabulated_weighting_factors() {
    let ss = state_space(Weighting::Wh);
    let mut worst = (0.0f64, 0.0);
    for (n, nominal, factor) in TABLE_A2 {
        let f = 10f64.powf(n as f64 / 10.0);
        assert!(
            rel(f, nominal) < 0.03,
            "band {n}: {f} Hz vs nominal {nominal}"
        );
        let (analytic, realised) = (magnitude(Weighting::Wh, f), ss.frequency_response(f).norm());
        let e = rel(analytic, factor);
        println!(
            "Wh {nominal:7} Hz: |H| = {analytic:.5}, table {factor}, {:.3} %",
            100.0 * e
        );
        assert!(e < 0.02, "Wh at {nominal} Hz: {analytic} vs table {factor}");
        assert!(
            rel(realised, analytic) < 1e-10,
            "{nominal} Hz: {realised} vs {analytic}"
        );
        if e > worst.0 {
            worst = (e, nominal);
        }
    }
    println!(
        "worst Wh error vs ISO 5349-1 Table A.2: {:.3} % at {} Hz",
        100.0 * worst.0,
        worst.1
    );
}

/// `sqrt(sum_i A_i^2 |Wh(f_i) a_i|^2 / 2)` of the handlebar acceleration `a_i` on `axis` at
/// every road harmonic, weighted with the analytic Wh (not the filters of the coupled state).
fn hands_wh_rms(plant: &Plant, road: &RoadProfile, speed: f64, axis: Axis) -> f64 {
    let model = FrequencyModel::new(plant);
    let sum: f64 = road
        .harmonics()
        .iter()
        .map(|h| {
            let r = model.road_harmonic(h.omega, speed);
            let f = h.omega * speed / (2.0 * PI);
            let a = r.acceleration(plant.params.hands, axis) * response(Weighting::Wh, f);
            0.5 * h.amplitude * h.amplitude * a.norm_sqr()
        })
        .sum();
    sum.sqrt()
}

/// Outputs after `duration` seconds at constant `speed` in steps of 0.1 s.
fn ride(p: &Params, speed: f64, duration: f64) -> Outputs {
    let inputs = Inputs {
        speed,
        ..Inputs::default()
    };
    let mut sim = Simulator::new(p, inputs, 0.0).unwrap();
    let steps = (duration / 0.1).round() as usize;
    assert!((steps as f64 * 0.1 - duration).abs() < 1e-9);
    for _ in 0..steps {
        sim.advance(0.1).unwrap();
    }
    Outputs::of(&sim)
}

#[test]
fn hands_wh_rms_matches_frequency_domain_over_one_period() {
    let p = Params {
        tire_liftoff: false,
        ..Params::default()
    };
    let speed = 20.0 / 3.6;
    let road = RoadProfile::new(&p.road).unwrap();
    let plant = Plant::new(&p);
    let (fx, fz) = (
        hands_wh_rms(&plant, &road, speed, Axis::X),
        hands_wh_rms(&plant, &road, speed, Axis::Z),
    );
    let fv = fx.hypot(fz);
    let o = ride(&p, speed, p.road.length / speed);
    let h = &o.hands;
    let (ex, ez, ev) = (rel(h.ahw_x_rms, fx), rel(h.ahw_z_rms, fz), rel(h.a_hv, fv));
    println!(
        "frequency domain: ahw_x_rms {fx:.6}, ahw_z_rms {fz:.6}, a_hv {fv:.6} m/s2; one period: \
         {:.6} ({:.3} %), {:.6} ({:.3} %), {:.6} ({:.3} %)",
        h.ahw_x_rms,
        100.0 * ex,
        h.ahw_z_rms,
        100.0 * ez,
        h.a_hv,
        100.0 * ev
    );
    assert!(fx > 0.0 && fz > 0.0);
    for (name, e) in [("ahw_x_rms", ex), ("ahw_z_rms", ez), ("a_hv", ev)] {
        assert!(e < 0.02, "hands.{name}: {e}");
    }
}

/// The exposure outputs of a ride are the documented formulas of its other outputs.
#[test]
fn exposure_outputs_follow_their_formulas() {
    let mut p = Params::default();
    p.road.phi0 = 32e-6; // CD: rough enough for the zones to matter
    let speed = 15.0 / 3.6;
    let duration = 20.0;
    let o = ride(&p, speed, duration);
    let (f, h, e, x) = (&o.feet, &o.hands, &o.exposure, &p.exposure);
    let close = |a: f64, b: f64| rel(a, b) < 1e-12;
    let daily = x.daily;
    assert_eq!(daily, 7200.0);
    let wbv = (1.4 * f.awx_rms).max(f.awz_rms);
    let vdv = (1.4 * f.vdv_x).max(f.vdv_z);
    assert!(close(e.wbv_a8, wbv * (daily / EIGHT_HOURS).sqrt()));
    assert!(close(e.wbv_vdv, vdv * (daily / duration).powf(0.25)));
    assert!(close(e.hav_a8, h.a_hv * (daily / EIGHT_HOURS).sqrt()));
    assert!(close(h.a_hv, h.ahw_x_rms.hypot(h.ahw_z_rms)));
    let zone = |v: f64, lo: f64, hi: f64| (v >= lo) as i32 + (v > hi) as i32;
    let a8_zone = zone(e.wbv_a8, x.wbv_a8_action, x.wbv_a8_limit);
    let vdv_zone = zone(e.wbv_vdv, x.wbv_vdv_action, x.wbv_vdv_limit);
    assert_eq!(e.wbv_zone, a8_zone.max(vdv_zone));
    assert_eq!(e.hav_zone, zone(e.hav_a8, x.hav_action, x.hav_limit));
    let t_a8 = |a: f64, v: f64| EIGHT_HOURS * (v / a).powi(2);
    let t_vdv = |v: f64| duration * (v / vdv).powi(4);
    assert!(close(
        e.wbv_time_to_action,
        t_a8(wbv, x.wbv_a8_action).min(t_vdv(x.wbv_vdv_action))
    ));
    assert!(close(
        e.wbv_time_to_limit,
        t_a8(wbv, x.wbv_a8_limit).min(t_vdv(x.wbv_vdv_limit))
    ));
    assert!(close(e.hav_time_to_action, t_a8(h.a_hv, x.hav_action)));
    assert!(close(e.hav_time_to_limit, t_a8(h.a_hv, x.hav_limit)));
    println!(
        "CD road, 15 km/h, 20 s: A(8) whole body {:.3} m/s2 (zone {}), VDV {:.2} m/s^1.75, \
         hand-arm A(8) {:.3} m/s2 (zone {}); time to action/limit: whole body {:.0}/{:.0} s, \
         hands {:.0}/{:.0} s",
        e.wbv_a8,
        e.wbv_zone,
        e.wbv_vdv,
        e.hav_a8,
        e.hav_zone,
        e.wbv_time_to_action,
        e.wbv_time_to_limit,
        e.hav_time_to_action,
        e.hav_time_to_limit
    );
    // A day long enough to pass the action value: exactly at the computed time the zone flips.
    let at = |daily: f64| {
        let mut q = p.clone();
        q.exposure.daily = daily;
        ride(&q, speed, duration).exposure
    };
    assert_eq!(at(0.999 * e.hav_time_to_action).hav_zone, 0);
    assert_eq!(at(1.001 * e.hav_time_to_action).hav_zone, 1);

    // Before the ride has moved, nothing is reached, and every value is finite.
    let still = Outputs::of(&Simulator::new(&p, Inputs::default(), 0.0).unwrap()).exposure;
    assert_eq!((still.wbv_zone, still.hav_zone, still.hav_a8), (0, 0, 0.0));
    assert_eq!(still.wbv_time_to_action, NEVER);
    assert_eq!(still.hav_time_to_limit, NEVER);
}

/// The hand-arm chain steps with the ride and its outputs are computed when read: reading at
/// every communication point, only at the end, or through a saved and restored state gives the
/// same bits, on a rough road with lift-off (bisected pieces) and off-grid steps.
#[test]
fn hand_results_do_not_depend_on_when_they_are_read() {
    use escooter::model::snapshot::{Decoder, Encoder};
    let mut p = Params::default();
    p.road.phi0 = 128e-6; // DE: lift-off
    let inputs = Inputs {
        speed: 20.0 / 3.6,
        ..Inputs::default()
    };
    let steps = 4 * 1024 + 37;
    let dt = 0.37e-3 * 5.0; // off the 2 ms grid
    let mut every = Simulator::new(&p, inputs, 0.0).unwrap();
    let mut end = Simulator::new(&p, inputs, 0.0).unwrap();
    let mut readings = Vec::new();
    for k in 0..steps {
        every.advance(dt).unwrap();
        end.advance(dt).unwrap();
        readings.push(every.hands());
        if k == steps / 2 {
            let mut e = Encoder::default();
            end.save(&mut e);
            end = Simulator::load(&p, &mut Decoder::new(&e.bytes)).unwrap();
        }
    }
    let (a, b) = (every.hands(), end.hands());
    let bits = |h: &escooter::model::outputs::HandsIso| {
        [h.ahw_x, h.ahw_z, h.ahw_x_rms, h.ahw_z_rms, h.a_hv].map(f64::to_bits)
    };
    assert_eq!(bits(&a), bits(&b));
    assert_eq!(bits(&a), bits(readings.last().unwrap()));
    assert!(a.a_hv > 0.0 && a.ahw_x != 0.0);
    assert!(readings.iter().any(|h| h.ahw_z_rms != a.ahw_z_rms));
    assert_eq!(Outputs::of(&every).hands, a);
}
