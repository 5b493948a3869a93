//! The continuous core of Model Exchange (`escooter::model::continuous`) against independent
//! results: its Jacobian against central differences of its own derivatives, and a fine
//! fixed-step integration of its derivatives against the Co-Simulation ride.

use escooter::model::continuous::{
    nominals, ContinuousRide, Known, StateVector, DISTANCE, INT2, PLANT_STATES, STATES,
};
use escooter::model::dynamics::ContactMode;
use escooter::model::{Inputs, Outputs, Params, Simulator};

fn inputs() -> Inputs {
    Inputs {
        speed: 20.0 / 3.6,
        road_height: 0.003,
        ..Inputs::default()
    }
}

/// A state off equilibrium, every entry of its nominal size, at a distance on the road.
fn scrambled(ride: &ContinuousRide) -> StateVector {
    let n = nominals();
    let mut x = *ride.state();
    for (i, v) in x.iter_mut().enumerate() {
        *v += n[i] * (1.7 * i as f64 + 0.3).sin();
    }
    x[DISTANCE] = 37.25;
    x
}

/// Every column of the Jacobian, in every contact mode, with respect to every state and both
/// inputs, agrees with central differences of the derivatives.
#[test]
fn jacobian_matches_finite_differences() {
    let params = Params {
        road: escooter::model::road::RoadParams {
            phi0: 32e-6,
            ..Default::default()
        },
        ..Params::default()
    };
    let mut ride = ContinuousRide::new(&params, inputs(), 0.0).unwrap();
    let x = scrambled(&ride);
    ride.set_state(&x).unwrap();
    let n = nominals();
    let mut worst = 0.0f64;
    for mode in ContactMode::ALL {
        let mut r = ride.clone();
        r.force_mode(mode);
        let knowns = (0..STATES)
            .map(Known::State)
            .chain([Known::RoadHeight, Known::Speed]);
        for known in knowns {
            let mut exact = [0.0; STATES];
            r.directional(&[(known, 1.0)], &mut exact);
            let h = match known {
                Known::State(j) => 1e-5 * n[j],
                Known::RoadHeight => 1e-8,
                Known::Speed => 1e-6,
            };
            let eval = |delta: f64| {
                let mut p = r.clone();
                match known {
                    Known::State(j) => {
                        let mut y = x;
                        y[j] += delta;
                        p.set_state(&y).unwrap();
                    }
                    Known::RoadHeight => {
                        let mut i = p.inputs();
                        i.road_height += delta;
                        p.set_inputs(i).unwrap();
                    }
                    Known::Speed => {
                        let mut i = p.inputs();
                        i.speed += delta;
                        p.set_inputs(i).unwrap();
                    }
                }
                let mut dx = [0.0; STATES];
                p.derivatives(&mut dx);
                dx
            };
            let (plus, minus) = (eval(h), eval(-h));
            let scale = exact.iter().fold(1.0f64, |m, v| m.max(v.abs()));
            for i in 0..STATES {
                let fd = (plus[i] - minus[i]) / (2.0 * h);
                let err = (fd - exact[i]).abs() / scale;
                worst = worst.max(err);
                assert!(
                    err < 1e-6,
                    "{mode:?} d(dx[{i}])/d{known:?}: exact {} vs differences {fd}",
                    exact[i]
                );
            }
        }
    }
    println!("Jacobian vs central differences: worst {worst:e} of the column's scale");
}

/// Classical Runge-Kutta on the continuous derivatives at 0.1 ms, sampled every 10 ms, rides
/// 3 s of the AB road without lift-off as the Co-Simulation ride does: the same motion, the
/// same weighted accelerations and the same r.m.s.
#[test]
fn fine_integration_of_the_derivatives_matches_co_simulation() {
    let params = Params {
        tire_liftoff: false,
        ..Params::default()
    };
    let inputs = Inputs {
        speed: 20.0 / 3.6,
        ..Inputs::default()
    };
    let mut ride = ContinuousRide::new(&params, inputs, 0.0).unwrap();
    let mut sim = Simulator::new(&params, inputs, 0.0).unwrap();
    assert_eq!(ride.state()[..PLANT_STATES], sim.state()[..]);
    let h = 1e-4;
    let mut t = 0.0;
    let mut worst = [0.0f64; 3];
    for k in 1..=300 {
        for _ in 0..100 {
            rk4(&mut ride, t, h);
            t += h;
        }
        ride.set_time(k as f64 * 0.01).unwrap();
        ride.completed_step();
        sim.advance(0.01).unwrap();
        let (me, cs) = (Outputs::of(&ride), Outputs::of(&sim));
        let pairs = [
            (me.feet_a_z, cs.feet_a_z, 1.0),
            (me.feet.awz, cs.feet.awz, 1.0),
            (me.distance, cs.distance, cs.distance),
        ];
        for (w, (a, b, scale)) in worst.iter_mut().zip(pairs) {
            *w = w.max((a - b).abs() / scale);
        }
    }
    println!("RK4 at 0.1 ms vs Co-Simulation over 3 s: {worst:?}");
    assert!(worst[0] < 1e-5, "feet.a_z differs by {:e} m/s2", worst[0]);
    assert!(worst[1] < 1e-5, "feet.awz differs by {:e} m/s2", worst[1]);
    assert!(worst[2] < 1e-12, "distance differs by {:e}", worst[2]);
    let (me, cs) = (Outputs::of(&ride), Outputs::of(&sim));
    let rel = |a: f64, b: f64| (a - b).abs() / b.abs();
    assert!(
        rel(me.feet.awz_rms, cs.feet.awz_rms) < 1e-4,
        "{me:?}\n{cs:?}"
    );
    assert!(rel(me.comfort_index, cs.comfort_index) < 1e-4);
    assert!(ride.state()[INT2] > 0.0);
}

fn rk4(ride: &mut ContinuousRide, t: f64, h: f64) {
    let x0 = *ride.state();
    let mut k = [[0.0; STATES]; 4];
    let stages = [(0.0, 0.0), (0.5, 0.5), (0.5, 0.5), (1.0, 1.0)];
    for s in 0..4 {
        let (ct, cx) = stages[s];
        let mut y = x0;
        if s > 0 {
            for i in 0..STATES {
                y[i] += cx * h * k[s - 1][i];
            }
        }
        ride.set_time(t + ct * h).unwrap();
        ride.set_state(&y).unwrap();
        let mut dx = [0.0; STATES];
        ride.derivatives(&mut dx);
        k[s] = dx;
    }
    let mut x = x0;
    for i in 0..STATES {
        x[i] += h / 6.0 * (k[0][i] + 2.0 * k[1][i] + 2.0 * k[2][i] + k[3][i]);
    }
    ride.set_time(t + h).unwrap();
    ride.set_state(&x).unwrap();
}

/// RK4 at 0.1 ms over `seconds`, the master's events at every tick of the sample clock, the
/// speed set before each step by `speed(t)`; Co-Simulation stepped at the ticks with the same
/// speeds. Returns both rides' outputs at the end.
fn ride_with_ticks(
    params: &Params,
    seconds: f64,
    speed: impl Fn(f64) -> f64,
) -> (Outputs, Outputs, f64) {
    let inputs = Inputs {
        speed: speed(0.0),
        ..Inputs::default()
    };
    let mut ride = ContinuousRide::new(params, inputs, 0.0).unwrap();
    let mut sim = Simulator::new(params, inputs, 0.0).unwrap();
    let period = ride.sample_period();
    let h = period / 5.0;
    let ticks = (seconds / period).round() as usize;
    let mut t = 0.0;
    let mut worst_accel = 0.0f64;
    ride.event_update();
    // Model Exchange's acceleration from the last tick on, against Co-Simulation's over the
    // same period (reported at its end).
    let mut me_accel = 0.0;
    for k in 1..=ticks {
        sim.advance(period).unwrap();
        worst_accel = worst_accel.max((sim.vehicle_acceleration() - me_accel).abs());
        for _ in 0..5 {
            rk4(&mut ride, t, h);
            t += h;
        }
        t = k as f64 * period;
        ride.set_time(t).unwrap();
        ride.completed_step();
        // The speed of the next period, set where the master's time event is.
        let v = speed(t);
        ride.set_inputs(Inputs {
            speed: v,
            ..ride.inputs()
        })
        .unwrap();
        ride.enter_event();
        ride.event_update();
        me_accel = Outputs::of(&ride).vehicle_a_x;
        sim.set_inputs(Inputs {
            speed: v,
            ..sim.inputs()
        })
        .unwrap();
    }
    (Outputs::of(&ride), Outputs::of(&sim), worst_accel)
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

/// The hand-arm chain and the daily exposure, discrete states of Model Exchange stepped at the
/// ticks, agree with Co-Simulation on a constant-speed ride.
#[test]
fn hand_arm_and_exposure_in_model_exchange_match_co_simulation() {
    let params = Params {
        tire_liftoff: false,
        ..Params::default()
    };
    let (me, cs, _) = ride_with_ticks(&params, 3.0, |_| 20.0 / 3.6);
    println!("ME {:?}\nCS {:?}", me.hands, cs.hands);
    assert!(cs.hands.a_hv > 0.1, "a real ride: {:?}", cs.hands);
    for (a, b, what) in [
        (me.hands.ahw_z_rms, cs.hands.ahw_z_rms, "hands.ahw_z_rms"),
        (me.hands.ahw_x_rms, cs.hands.ahw_x_rms, "hands.ahw_x_rms"),
        (me.hands.a_hv, cs.hands.a_hv, "hands.a_hv"),
        (me.exposure.hav_a8, cs.exposure.hav_a8, "exposure.hav_a8"),
        (me.exposure.wbv_a8, cs.exposure.wbv_a8, "exposure.wbv_a8"),
        (me.feet.awz_rms, cs.feet.awz_rms, "feet.awz_rms"),
    ] {
        assert!(rel(a, b) < 1e-4, "{what}: ME {a} vs CS {b}");
    }
    assert!((me.hands.ahw_z - cs.hands.ahw_z).abs() < 1e-4 * cs.hands.ahw_z_rms);
}

/// Braking reaches Model Exchange: the speed's change between ticks is the acceleration over
/// the next period, as in Co-Simulation stepped at the ticks, with its load transfer and its
/// Wd-weighted part of `a_x`.
#[test]
fn braking_in_model_exchange_matches_co_simulation() {
    let params = Params {
        tire_liftoff: false,
        ..Params::default()
    };
    let v0 = 20.0 / 3.6;
    let speed = |t: f64| {
        if t < 0.5 {
            v0
        } else {
            (v0 - 3.0 * (t - 0.5)).max(0.0)
        }
    };
    let (me, cs, worst_accel) = ride_with_ticks(&params, 2.0, speed);
    println!(
        "ME a_x {} rear {}; CS a_x {} rear {}",
        me.vehicle_a_x, me.tire_rear_force, cs.vehicle_a_x, cs.tire_rear_force
    );
    assert!(
        worst_accel < 1e-9,
        "vehicle.a_x differs by {worst_accel:e} m/s2"
    );
    assert!(
        (cs.vehicle_a_x + 3.0).abs() < 1e-9,
        "braking at 3 m/s2: {}",
        cs.vehicle_a_x
    );
    for (a, b, what) in [
        (me.feet.awx_rms, cs.feet.awx_rms, "feet.awx_rms"),
        (me.feet.awz_rms, cs.feet.awz_rms, "feet.awz_rms"),
        (me.tire_rear_force, cs.tire_rear_force, "tire.rear_force"),
        (me.tire_front_force, cs.tire_front_force, "tire.front_force"),
        (me.hands.ahw_x_rms, cs.hands.ahw_x_rms, "hands.ahw_x_rms"),
        (me.distance, cs.distance, "distance"),
    ] {
        assert!(rel(a, b) < 1e-4, "{what}: ME {a} vs CS {b}");
    }
}
