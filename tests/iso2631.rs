//! ISO 2631-1 evaluation (`docs/model.md#iso-weighting`, `docs/model.md#iso-metrics`): weightings
//! against the check values, analytically and in the time domain through the exact discretisation;
//! metrics of known signals; verdicts.

use escooter::model::discretize::discretize;
use escooter::model::iso2631::{
    comfort_category, comfort_label, health_index, total_value, vdv_zone, HealthEquation,
    HealthGuidance, EIGHT_HOURS, VDV_CAUTION,
};
use escooter::model::metrics::Channel;
use escooter::model::weighting::{magnitude, state_space, Weighting};
use nalgebra::{DMatrix, DVector};
use std::f64::consts::{FRAC_1_SQRT_2, PI, SQRT_2};

/// Check values (`docs/model.md#iso-weighting`) |H| (ISO 2631-1 Table 3 / ISO 8041-1 Annex B).
const CHECKS: [(Weighting, f64, f64); 11] = [
    (Weighting::Wk, 1.0, 0.482),
    (Weighting::Wk, 2.0, 0.531),
    (Weighting::Wk, 4.0, 0.967),
    (Weighting::Wk, 6.3, 1.054),
    (Weighting::Wk, 8.0, 1.036),
    (Weighting::Wk, 16.0, 0.768),
    (Weighting::Wd, 1.0, 1.011),
    (Weighting::Wd, 2.0, 0.890),
    (Weighting::Wd, 4.0, 0.512),
    (Weighting::Wd, 8.0, 0.253),
    (Weighting::Wd, 16.0, 0.125),
];

const SINE_FREQS: [f64; 10] = [0.5, 1.0, 2.0, 4.0, 6.3, 8.0, 16.0, 31.5, 63.0, 80.0];

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

fn check_value(w: Weighting, f: f64) -> Option<f64> {
    CHECKS
        .iter()
        .find(|&&(cw, cf, _)| cw == w && cf == f)
        .map(|&(_, _, v)| v)
}

#[test]
fn analytic_magnitude_matches_check_values() {
    let mut worst = 0.0f64;
    for (w, f, v) in CHECKS {
        let e = rel(magnitude(w, f), v);
        println!(
            "{w:?} {f:5} Hz: |H| = {:.4}, check {v}, err {:.3} %",
            magnitude(w, f),
            100.0 * e
        );
        assert!(e < 0.02, "{w:?} at {f} Hz: {} vs {v}", magnitude(w, f));
        worst = worst.max(e);
    }
    println!(
        "worst analytic error vs check values: {:.3} %",
        100.0 * worst
    );
}

/// Output/input r.m.s. ratio of `w` driven by `sin(2 pi f t)` on a grid of spacing `h`, after
/// `settle` seconds, measured over `span` seconds (an integer number of periods).
fn time_domain_gain(w: Weighting, f: f64, h: f64, settle: f64, span: f64) -> f64 {
    let ss = state_space(w);
    let n = ss.order();
    let b = DMatrix::from_column_slice(n, 1, ss.b.as_slice());
    let d = discretize(&ss.a, &b, &DMatrix::zeros(n, 1), &DVector::zeros(n), h);
    let om = 2.0 * PI * f;
    let (u, du) = (|t: f64| (om * t).sin(), |t: f64| om * (om * t).cos());
    let k0 = (settle / h).round() as usize;
    let k1 = k0 + (span / h).round() as usize;
    let mut cin = Channel::new(h, 1.0).unwrap();
    let mut cout = Channel::new(h, 1.0).unwrap();
    let mut x = DVector::zeros(n);
    let mut herm = DVector::zeros(4);
    for k in 0..=k1 {
        let t = k as f64 * h;
        if k >= k0 {
            cin.push([u(t)]);
            cout.push([(ss.c.clone() * &x)[0]]);
        }
        let t1 = (k + 1) as f64 * h;
        herm.copy_from_slice(&[u(t), du(t), u(t1), du(t1)]);
        x = &d.phi * &x + &d.g * &herm;
    }
    assert!((cout.duration() - span).abs() < 1e-9);
    cout.rms()[0] / cin.rms()[0]
}

#[test]
fn time_domain_gain_matches_analytic_and_check_values() {
    // Slowest pole: the 0.4 Hz high-pass, decay 2 pi 0.4 / sqrt 2 = 1.8 /s -> 15 s is < 1e-11.
    // 10 s holds an integer number of periods of every test frequency.
    let (settle, span) = (15.0, 10.0);
    for h in [1e-3, 2e-3] {
        let (mut worst_an, mut worst_chk) = ((0.0f64, Weighting::Wk, 0.0), 0.0f64);
        for w in [Weighting::Wk, Weighting::Wd] {
            for f in SINE_FREQS {
                let g = time_domain_gain(w, f, h, settle, span);
                let e_an = rel(g, magnitude(w, f));
                if e_an > worst_an.0 {
                    worst_an = (e_an, w, f);
                }
                assert!(
                    e_an < 0.02,
                    "h={h} {w:?} {f} Hz: {g} vs |H| {}",
                    magnitude(w, f)
                );
                if let Some(v) = check_value(w, f) {
                    let e = rel(g, v);
                    worst_chk = worst_chk.max(e);
                    assert!(e < 0.02, "h={h} {w:?} {f} Hz: {g} vs check {v}");
                }
            }
        }
        println!(
            "h = {h:e}: worst time-domain error vs analytic |H| {:.2e} % ({:?} {} Hz), \
             vs check values {:.3} %",
            100.0 * worst_an.0,
            worst_an.1,
            worst_an.2,
            100.0 * worst_chk
        );
    }
}

#[test]
fn unit_sine_metrics() {
    let (h, f): (f64, f64) = (1e-3, 5.0);
    let n = (20.0 / h).round() as usize; // 20 s, 100 whole periods
    let mut c = Channel::new(h, 1.0).unwrap();
    for k in 0..=n {
        c.push([(2.0 * PI * f * k as f64 * h).sin()]);
        if k >= 1000 {
            assert!((c.mtvv()[0] - FRAC_1_SQRT_2).abs() < 1e-9, "MTVV past 1 s");
        }
    }
    let t = c.duration();
    assert!((c.rms()[0] - FRAC_1_SQRT_2).abs() < 1e-6);
    assert!(rel(c.vdv()[0], (3.0 * t / 8.0).powf(0.25)) < 1e-6);
    assert!((c.mtvv()[0] - c.rms()[0]).abs() < 1e-9);
    assert!((c.crest()[0] - SQRT_2).abs() < 1e-6);

    // Off-grid frequency: the sampled peak is within (pi f h)^2 / 2 of 1.
    let mut c = Channel::new(h, 1.0).unwrap();
    let f = 7.3;
    for k in 0..=(f64::round(100.0 / f / h) as usize) {
        c.push([(2.0 * PI * f * k as f64 * h).sin()]);
    }
    let sampling = (PI * f * h).powi(2) / 2.0;
    assert!(
        (c.crest()[0] - SQRT_2).abs() < SQRT_2 * (sampling + 1e-4),
        "{}",
        c.crest()[0]
    );

    let mut c = Channel::new(h, 1.0).unwrap();
    for _ in 0..3000 {
        c.push([0.8]);
    }
    assert!((c.crest()[0] - 1.0).abs() < 1e-12);
}

#[test]
fn comfort_categories_at_edges() {
    let edges = [0.315, 0.5, 0.8, 1.25, 2.0];
    assert_eq!(comfort_category(0.0), 0);
    assert_eq!(comfort_category(100.0), 5);
    for (i, e) in edges.into_iter().enumerate() {
        let below: f64 = e - 1e-9;
        assert_eq!(comfort_category(below), i as i32, "just below {e}");
        assert_eq!(comfort_category(e), i as i32 + 1, "exactly at {e}");
        assert_eq!(comfort_category(e + 1e-9), i as i32 + 1, "just above {e}");
    }
    // Overlapping Annex C bands: 0.6 is both "a little" and "fairly": the higher one wins.
    assert_eq!(comfort_category(0.6), 2);
    assert_eq!(comfort_label(comfort_category(0.6)), "fairly uncomfortable");
    let labels: Vec<_> = (0..=5).map(comfort_label).collect();
    assert_eq!(
        labels,
        [
            "not uncomfortable",
            "a little uncomfortable",
            "fairly uncomfortable",
            "uncomfortable",
            "very uncomfortable",
            "extremely uncomfortable"
        ]
    );
}

#[test]
fn total_and_health_indices() {
    assert!((total_value(0.6, 0.8) - 1.0).abs() < 1e-15);
    assert_eq!(health_index(0.2, 0.5), 0.5);
    assert!((health_index(0.5, 0.5) - 0.7).abs() < 1e-15);
}

#[test]
fn health_bounds_and_zones() {
    let b1 = HealthGuidance::default();
    assert_eq!(b1.equation, HealthEquation::B1);
    let b2 = HealthGuidance {
        equation: HealthEquation::B2,
        ..b1
    };
    let close = |(a, b): (f64, f64), (c, d): (f64, f64)| rel(a, c) < 1e-12 && rel(b, d) < 1e-12;
    assert!(close(b1.bounds(EIGHT_HOURS), (0.45, 0.90)));
    assert!(close(b2.bounds(EIGHT_HOURS), (0.45, 0.90)));
    assert!(close(b1.bounds(2.0 * 3600.0), (0.9, 1.8)));
    assert!(close(
        b2.bounds(2.0 * 3600.0),
        (0.45 * SQRT_2, 0.90 * SQRT_2)
    ));
    // 10 min ride: factor sqrt(48) and 48^(1/4).
    assert!(close(
        b1.bounds(600.0),
        (0.45 * 48f64.sqrt(), 0.9 * 48f64.sqrt())
    ));
    assert!(close(
        b2.bounds(600.0),
        (0.45 * 48f64.powf(0.25), 0.9 * 48f64.powf(0.25))
    ));
    assert_eq!(b1.bounds(0.0), (f64::INFINITY, f64::INFINITY));
    assert_eq!(b1.bounds(-5.0), (f64::INFINITY, f64::INFINITY));

    let t = 2.0 * 3600.0;
    assert_eq!(b1.zone(0.89, t), 0);
    assert_eq!(b1.zone(0.9, t), 1);
    assert_eq!(b1.zone(1.3, t), 1);
    assert_eq!(b1.zone(1.8, t), 1);
    assert_eq!(b1.zone(1.81, t), 2);
    assert_eq!(b2.zone(0.63, t), 0);
    assert_eq!(b2.zone(0.64, t), 1);
    assert_eq!(b2.zone(1.28, t), 2);
    assert_eq!(b1.zone(50.0, 0.0), 0);

    assert_eq!(HealthEquation::from_code(1), Some(HealthEquation::B1));
    assert_eq!(HealthEquation::from_code(2), Some(HealthEquation::B2));
    assert_eq!(HealthEquation::from_code(3), None);
    assert!(b1.validate().is_ok());
    for (lo, hi) in [
        (0.0, 0.9),
        (0.9, 0.45),
        (f64::NAN, 0.9),
        (0.45, f64::INFINITY),
    ] {
        let g = HealthGuidance {
            lower_8h: lo,
            upper_8h: hi,
            ..b1
        };
        assert!(g.validate().is_err(), "({lo}, {hi}) accepted");
    }

    assert_eq!(VDV_CAUTION, (8.5, 17.0));
    assert_eq!(vdv_zone(8.4), 0);
    assert_eq!(vdv_zone(8.5), 1);
    assert_eq!(vdv_zone(17.0), 1);
    assert_eq!(vdv_zone(17.1), 2);
}
