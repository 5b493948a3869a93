//! Integration tests of the built-in ISO 8608 road (`docs/model.md#road`) against independent
//! results: the pinned harmonic grid, a reference implementation of the phase generator, the direct
//! harmonic sum, and an FFT periodogram computed here.

use std::f64::consts::{PI, TAU};

use escooter::model::road::{AmplitudeConvention, RoadParams, RoadProfile};
use rand_chacha::ChaCha20Rng;
use rand_core::{RngCore, SeedableRng};
use rustfft::num_complex::Complex;
use rustfft::FftPlanner;

fn default_road() -> RoadProfile {
    RoadProfile::new(&RoadParams::default()).expect("default road builds")
}

/// Uniform distances in `[lo, hi)` from a fixed stream, independent of the road's own seed.
fn distances(count: usize, lo: f64, hi: f64, seed: u64) -> Vec<f64> {
    let mut rng = ChaCha20Rng::seed_from_u64(seed);
    (0..count)
        .map(|_| lo + (hi - lo) * ((rng.next_u64() >> 11) as f64 / (1u64 << 53) as f64))
        .collect()
}

/// Analytic r.m.s. slope `sqrt(sum(A^2*Omega^2/2))`, like `variance` for the height.
fn slope_rms(road: &RoadProfile) -> f64 {
    road.harmonics()
        .iter()
        .map(|h| 0.5 * (h.amplitude * h.omega).powi(2))
        .sum::<f64>()
        .sqrt()
}

/// Max over `s` of |fast - direct| relative to the r.m.s. of height and of slope.
fn interpolation_error(road: &RoadProfile, s: &[f64]) -> (f64, f64) {
    let rms_z = road.variance().sqrt();
    let rms_dz = slope_rms(road);
    s.iter().fold((0.0_f64, 0.0_f64), |(ez, edz), &s| {
        let (z, dz) = road.height_and_slope(s);
        let (zd, dzd) = road.direct_height_and_slope(s);
        (
            ez.max((z - zd).abs() / rms_z),
            edz.max((dz - dzd).abs() / rms_dz),
        )
    })
}

/// `m` heights sampled uniformly over exactly one period, off the interpolation nodes.
fn sample_period(road: &RoadProfile, length: f64, m: usize) -> Vec<f64> {
    let ds = length / m as f64;
    (0..m)
        .map(|n| road.height_and_slope((n as f64 + 0.37) * ds).0)
        .collect()
}

/// One-sided PSD estimate per bin k = 0..m/2 [m^3]: `2|X_k|^2/(m^2*dOmega)`.
fn periodogram(z: &[f64], d_omega: f64) -> Vec<f64> {
    let m = z.len();
    let mut x: Vec<Complex<f64>> = z.iter().map(|&v| Complex::new(v, 0.0)).collect();
    FftPlanner::new().plan_fft_forward(m).process(&mut x);
    x[..m / 2]
        .iter()
        .map(|c| 2.0 * c.norm_sqr() / (m as f64 * m as f64) / d_omega)
        .collect()
}

#[test]
fn defaults_match_spec() {
    let p = RoadParams::default();
    assert_eq!(p.phi0, 2e-6);
    assert_eq!(p.seed, 1);
    assert_eq!(p.amplitude, AmplitudeConvention::Iso);
    assert_eq!(p.length, 1000.0);
    assert_eq!(p.omega_min, 0.02 * PI);
    assert_eq!(p.omega_max, 6.0 * PI);
    assert_eq!(p.waviness, 2.0);
    assert_eq!(p.validate(), Ok(()));
}

#[test]
fn amplitude_codes_are_pinned() {
    assert_eq!(
        AmplitudeConvention::from_code(1),
        Some(AmplitudeConvention::Iso)
    );
    assert_eq!(
        AmplitudeConvention::from_code(2),
        Some(AmplitudeConvention::Paper)
    );
    assert_eq!(AmplitudeConvention::from_code(0), None);
    assert_eq!(AmplitudeConvention::from_code(3), None);
    assert_eq!(AmplitudeConvention::Iso as i32, 1);
    assert_eq!(AmplitudeConvention::Paper.code(), 2);
}

#[test]
fn default_grid_is_2991_harmonics_i_10_to_3000() {
    let road = default_road();
    let h = road.harmonics();
    assert_eq!(h.len(), 2991);
    let d_omega = 2.0 * PI / 1000.0;
    for (k, harmonic) in h.iter().enumerate() {
        let i = 10 + k;
        assert_eq!(harmonic.omega, i as f64 * d_omega, "harmonic index {i}");
        assert!((0.0..TAU).contains(&harmonic.phase));
        let phi = 2e-6 * harmonic.omega.powi(-2);
        let expected = (2.0 * phi * d_omega).sqrt();
        assert!((harmonic.amplitude - expected).abs() <= 1e-14 * expected);
    }
    assert!((h[0].omega - 0.02 * PI).abs() < 1e-12);
    assert!((h[2990].omega - 6.0 * PI).abs() < 1e-12);
    assert_eq!(road.period(), Some(1000.0));
}

#[test]
fn grid_ends_are_inclusive_and_exclusive_off_grid() {
    let d_omega = 2.0 * PI / 100.0;
    let count = |omega_min: f64, omega_max: f64| {
        let p = RoadParams {
            length: 100.0,
            omega_min,
            omega_max,
            ..RoadParams::default()
        };
        RoadProfile::new(&p).map(|r| {
            let h = r.harmonics();
            (
                h.len(),
                h[0].omega / d_omega,
                h[h.len() - 1].omega / d_omega,
            )
        })
    };
    // 0.02*pi/(2*pi/100) is 1 up to rounding; both ends on the grid are included.
    let (n, lo, hi) = count(0.02 * PI, 6.0 * PI).unwrap();
    assert_eq!((n, lo.round(), hi.round()), (300, 1.0, 300.0));
    // Off-grid ends round inwards.
    let (n, lo, hi) = count(2.5 * d_omega, 7.5 * d_omega).unwrap();
    assert_eq!((n, lo.round(), hi.round()), (5, 3.0, 7.0));
    // A single harmonic exactly on both ends.
    let (n, _, _) = count(4.0 * d_omega, 4.0 * d_omega).unwrap();
    assert_eq!(n, 1);
    // No grid point inside the band: rejected with phi0 > 0.
    assert!(count(4.2 * d_omega, 4.8 * d_omega).is_err());
}

/// Reference values from an independent Python implementation of PCG32 (rand_core 0.6
/// `seed_from_u64`), ChaCha20 (checked against the published all-zero-key keystream), the phase
/// formula of `docs/model.md#road-amplitude` and an exactly rounded (`math.fsum`) harmonic sum.
#[test]
fn seed_1_is_pinned() {
    let road = default_road();
    let expected_phases = [
        3.887430991974691,
        0.961354107810041,
        3.4351337289051433,
        2.7078853879929157,
        5.799343007062788,
    ];
    for (h, expected) in road.harmonics().iter().zip(expected_phases) {
        assert!(
            (h.phase - expected).abs() <= 1e-15,
            "{} vs {expected}",
            h.phase
        );
    }
    let expected = [
        (0.0, 0.00926576937699072, 0.0021469601140590698),
        (1.0, 0.0017323794676798448, -0.0077940308603203804),
        (12.345, -0.00904876615187747, 0.006878149956195807),
        (500.0, -0.01055642815601164, 7.648482582350326e-05),
        (999.99, 0.009242148117517545, 0.0025715426011261025),
    ];
    let rms = road.variance().sqrt();
    let rms_dz = slope_rms(&road);
    assert!((road.variance() - 3.33693987277268e-05).abs() < 1e-12 * road.variance());
    for (s, z, dz) in expected {
        let (zd, dzd) = road.direct_height_and_slope(s);
        assert!((zd - z).abs() < 1e-12 * rms, "direct z({s}) = {zd} vs {z}");
        assert!(
            (dzd - dz).abs() < 1e-11 * rms,
            "direct dz({s}) = {dzd} vs {dz}"
        );
        let (zf, dzf) = road.height_and_slope(s);
        assert!((zf - z).abs() < 1e-7 * rms, "z({s}) = {zf} vs {z}");
        assert!((dzf - dz).abs() < 1e-6 * rms_dz, "dz({s}) = {dzf} vs {dz}");
    }
}

#[test]
fn psd_octave_bands_match_phi() {
    for (convention, scale) in [
        (AmplitudeConvention::Iso, 1.0),
        (AmplitudeConvention::Paper, 1.0 / TAU),
    ] {
        let params = RoadParams {
            amplitude: convention,
            ..RoadParams::default()
        };
        let road = RoadProfile::new(&params).unwrap();
        let d_omega = params.d_omega();
        let psd = periodogram(&sample_period(&road, params.length, 1 << 17), d_omega);
        let phi = |omega: f64| params.phi0 * omega.powf(-params.waviness);
        let mut lo = params.omega_min;
        let mut worst = 0.0_f64;
        while 2.0 * lo <= params.omega_max * (1.0 + 1e-9) {
            let bins: Vec<usize> = (1..psd.len())
                .filter(|&k| {
                    let w = k as f64 * d_omega;
                    w >= lo * (1.0 - 1e-9) && w < 2.0 * lo * (1.0 - 1e-9)
                })
                .collect();
            let measured = bins.iter().map(|&k| psd[k]).sum::<f64>() / bins.len() as f64;
            let target = bins
                .iter()
                .map(|&k| scale * phi(k as f64 * d_omega))
                .sum::<f64>()
                / bins.len() as f64;
            let err = (measured / target - 1.0).abs();
            eprintln!(
                "{convention:?} band [{lo:.4}, {:.4}) rad/m, {} bins: PSD {measured:.6e} vs \
                 {target:.6e}, error {err:.2e}",
                2.0 * lo,
                bins.len()
            );
            assert!(err < 0.10);
            worst = worst.max(err);
            lo *= 2.0;
        }
        eprintln!("{convention:?}: worst octave-band PSD error {worst:.2e}");
        // Nothing outside the band but interpolation noise.
        let in_band = |k: usize| (10..=3000).contains(&k);
        let outside: f64 = (1..psd.len())
            .filter(|&k| !in_band(k))
            .map(|k| psd[k] * d_omega)
            .sum();
        assert!(
            outside < 1e-10 * road.variance(),
            "out-of-band power {outside:e}"
        );
    }
}

#[test]
fn sample_variance_equals_analytic() {
    let params = RoadParams::default();
    let road = RoadProfile::new(&params).unwrap();
    let z = sample_period(&road, params.length, 1 << 17);
    let mean = z.iter().sum::<f64>() / z.len() as f64;
    let var = z.iter().map(|v| v * v).sum::<f64>() / z.len() as f64;
    let analytic = road.variance();
    eprintln!(
        "sample variance {var:.12e}, analytic {analytic:.12e}, rel {:.2e}",
        var / analytic - 1.0
    );
    assert!((var / analytic - 1.0).abs() < 1e-6);
    assert!(mean.abs() < 1e-6 * analytic.sqrt());
}

#[test]
fn iso_paper_ratio_is_sqrt_2pi() {
    let iso = default_road();
    let paper = RoadProfile::new(&RoadParams {
        amplitude: AmplitudeConvention::Paper,
        ..RoadParams::default()
    })
    .unwrap();
    let ratio = (2.0 * PI).sqrt();
    for (a, b) in iso.harmonics().iter().zip(paper.harmonics()) {
        assert_eq!(a.omega, b.omega);
        assert_eq!(a.phase, b.phase);
        assert!((a.amplitude / b.amplitude / ratio - 1.0).abs() < 1e-12);
    }
    assert!((iso.variance() / paper.variance() / (2.0 * PI) - 1.0).abs() < 1e-12);
}

/// A short, rough road with paper amplitudes and many harmonics per metre.
fn rough_road() -> RoadParams {
    RoadParams {
        phi0: 512e-6,
        seed: 7,
        amplitude: AmplitudeConvention::Paper,
        length: 250.0,
        omega_min: 0.1,
        omega_max: 20.0,
        waviness: 1.5,
    }
}

#[test]
fn interpolation_matches_direct_sum() {
    let rough = rough_road();
    let tiny = RoadParams {
        length: 1.0,
        omega_min: TAU,
        omega_max: 3.0 * TAU,
        ..RoadParams::default()
    };
    for (name, params) in [
        ("default", RoadParams::default()),
        ("rough", rough),
        ("tiny", tiny),
    ] {
        let road = RoadProfile::new(&params).unwrap();
        let l = params.length;
        let mut s = distances(3000, -3.0 * l, 5.0 * l, 42);
        s.extend([
            0.0,
            -0.0,
            l,
            -l,
            1e-300,
            -1e-300,
            123_456.789,
            -98_765.432_1,
        ]);
        let (ez, edz) = interpolation_error(&road, &s);
        eprintln!(
            "{name}: N = {} nodes (step {:.3e} m), max error / rms: height {ez:.2e}, slope {edz:.2e}",
            road.grid_len(),
            road.grid_step()
        );
        assert!(ez < 1e-7, "height error ratio {ez:e}");
        // The nodes are exact to rounding (the direct sum itself carries ~1e-12: omega*s reaches
        // 2e4 rad).
        let step = road.grid_step();
        let nodes: Vec<f64> = (0..road.grid_len())
            .step_by((road.grid_len() / 500).max(1))
            .map(|k| k as f64 * step)
            .collect();
        let (nz, ndz) = interpolation_error(&road, &nodes);
        eprintln!("{name}: node error / rms: height {nz:.2e}, slope {ndz:.2e}");
        assert!(nz < 1e-10 && ndz < 1e-10);
        assert!(edz < 1e-6, "slope error ratio {edz:e}");
    }
}

/// The returned slope is the derivative of the returned height (a fourth-order central
/// difference, accurate to ~1e-10 of the slope r.m.s.), not a separate interpolation, whose
/// mismatch would be of the order of the interpolation error (~1e-7 here); and height and slope
/// are continuous across the nodes.
#[test]
fn slope_is_derivative_of_interpolated_height() {
    let rough = rough_road();
    for (name, params) in [("default", RoadParams::default()), ("rough", rough)] {
        let road = RoadProfile::new(&params).unwrap();
        let (rms_z, rms_dz) = (road.variance().sqrt(), slope_rms(&road));
        let z = |s: f64| road.height_and_slope(s).0;
        // A power-of-two offset about 1e-3 of a step and s on a 2^-20 m grid, so that the
        // stencil points are exact.
        let d = 2.0_f64.powf((1e-3 * road.grid_step()).log2().floor());
        let l = params.length;
        let mut worst = 0.0_f64;
        for s in distances(3000, -l, 2.0 * l, 11) {
            let s = (s * 1_048_576.0).round() / 1_048_576.0;
            let fd = (8.0 * (z(s + d) - z(s - d)) - (z(s + 2.0 * d) - z(s - 2.0 * d))) / (12.0 * d);
            worst = worst.max((fd - road.height_and_slope(s).1).abs() / rms_dz);
        }
        eprintln!("{name}: max |finite difference of height - slope| / slope rms {worst:.2e}");
        assert!(worst < 1e-9, "{name}: {worst:e}");
        // Either side of a node, 1e-11 of a step away (near s = 0, where that is well above
        // the rounding of s), height and slope agree.
        let step = road.grid_step();
        let e = 1e-11 * step;
        let mut jump = (0.0_f64, 0.0_f64);
        for k in 1..=256 {
            let s = k as f64 * step;
            let (zl, dzl) = road.height_and_slope(s - e);
            let (zr, dzr) = road.height_and_slope(s + e);
            jump.0 = jump.0.max((zr - zl - 2.0 * e * dzl).abs() / rms_z);
            jump.1 = jump.1.max((dzr - dzl).abs() / rms_dz);
        }
        eprintln!(
            "{name}: max jump across nodes / rms: height {:.2e}, slope {:.2e}",
            jump.0, jump.1
        );
        assert!(jump.0 < 1e-13 && jump.1 < 1e-10, "{name}: {jump:?}");
    }
}

/// Hundreds of instances run side by side: one default profile (height, slope and curvature,
/// 3 x 8 bytes per node) must stay within 3.2 MiB, on a power-of-two grid of at least 8 nodes
/// per shortest wavelength (harmonic index 3000).
#[test]
fn default_profile_memory_is_bounded() {
    let road = default_road();
    let n = road.grid_len();
    let bytes = n * 3 * 8;
    eprintln!(
        "default: N = {n} nodes, {bytes} bytes = {:.2} MiB",
        bytes as f64 / (1 << 20) as f64
    );
    assert!(bytes as f64 <= 3.2 * (1 << 20) as f64, "{bytes} bytes");
    assert!(n.is_power_of_two() && n >= 8 * 3000, "N = {n}");
    assert_eq!(road.grid_step(), 1000.0 / n as f64);
}

#[test]
fn profile_is_periodic() {
    let road = default_road();
    let rms = road.variance().sqrt();
    for s in distances(200, 0.0, 1000.0, 3) {
        let (z0, _) = road.height_and_slope(s);
        for k in [-2.0, -1.0, 1.0, 7.0] {
            let (z, _) = road.height_and_slope(s + k * 1000.0);
            assert!((z - z0).abs() < 1e-7 * rms);
        }
    }
}

#[test]
fn zero_phi0_is_flat() {
    let road = RoadProfile::new(&RoadParams {
        phi0: 0.0,
        ..RoadParams::default()
    })
    .unwrap();
    for r in [road, RoadProfile::flat()] {
        assert!(r.is_flat());
        assert!(r.harmonics().is_empty());
        assert_eq!(r.variance(), 0.0);
        for s in [-1e6, -1.0, 0.0, 0.5, 999.0, 1e9] {
            assert_eq!(r.height_and_slope(s), (0.0, 0.0));
            assert_eq!(r.direct_height_and_slope(s), (0.0, 0.0));
        }
    }
    assert!(!default_road().is_flat());
}

#[test]
fn same_seed_is_bit_identical_and_seeds_differ() {
    let a = default_road();
    let b = default_road();
    let c = a.clone();
    assert_eq!(a.harmonics(), b.harmonics());
    let step = a.grid_step();
    let mut s: Vec<f64> = (0..=a.grid_len())
        .step_by(97)
        .map(|k| k as f64 * step)
        .collect();
    s.extend(distances(2000, -2000.0, 3000.0, 9));
    for &s in &s {
        let (za, dza) = a.height_and_slope(s);
        for r in [&b, &c] {
            let (z, dz) = r.height_and_slope(s);
            assert_eq!((z.to_bits(), dz.to_bits()), (za.to_bits(), dza.to_bits()));
        }
    }
    let other = RoadProfile::new(&RoadParams {
        seed: 2,
        ..RoadParams::default()
    })
    .unwrap();
    let same_phase = a
        .harmonics()
        .iter()
        .zip(other.harmonics())
        .filter(|(x, y)| x.phase == y.phase)
        .count();
    assert_eq!(same_phase, 0);
    assert_ne!(a.height_and_slope(10.0), other.height_and_slope(10.0));
}

#[test]
fn validate_rejects_bad_parameters() {
    let base = RoadParams::default();
    let bad = [
        RoadParams {
            phi0: f64::NAN,
            ..base.clone()
        },
        RoadParams {
            phi0: -1e-6,
            ..base.clone()
        },
        RoadParams {
            phi0: f64::INFINITY,
            ..base.clone()
        },
        RoadParams {
            length: f64::NAN,
            ..base.clone()
        },
        RoadParams {
            length: 0.0,
            ..base.clone()
        },
        RoadParams {
            length: -1000.0,
            ..base.clone()
        },
        RoadParams {
            omega_min: f64::NAN,
            ..base.clone()
        },
        RoadParams {
            omega_min: 0.0,
            ..base.clone()
        },
        RoadParams {
            omega_min: -1.0,
            ..base.clone()
        },
        RoadParams {
            omega_max: f64::NAN,
            ..base.clone()
        },
        RoadParams {
            omega_max: f64::INFINITY,
            ..base.clone()
        },
        RoadParams {
            omega_min: 10.0,
            omega_max: 1.0,
            ..base.clone()
        },
        RoadParams {
            waviness: f64::NAN,
            ..base.clone()
        },
        RoadParams {
            length: 1e9,
            ..base.clone()
        },
    ];
    for p in &bad {
        let err = p.validate().expect_err(&format!("{p:?} must be rejected"));
        assert!(err.contains("road."), "message names the variable: {err}");
        assert!(RoadProfile::new(p).is_err());
    }
    // Valid on its own, but omega^-waviness overflows.
    let overflow = RoadParams {
        waviness: 400.0,
        ..base.clone()
    };
    assert!(RoadProfile::new(&overflow)
        .unwrap_err()
        .contains("road.waviness"));
    // A flat road does not need a harmonic in the band, nor a bounded grid.
    let flat = RoadParams {
        phi0: 0.0,
        length: 1e9,
        ..base.clone()
    };
    assert!(RoadProfile::new(&flat).unwrap().is_flat());
}

#[test]
fn non_finite_distance_does_not_panic() {
    let road = default_road();
    for s in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        let (z, dz) = road.height_and_slope(s);
        assert!(z.is_nan() && dz.is_nan());
    }
}
