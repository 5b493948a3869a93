//! The FMI 3.0 counterpart of `lifecycle_cycles`: instantiate / initialise / step / get /
//! serialize / deserialize / free, many times over, through the fmi3* C ABI (the one line of
//! units/escooter_fmi3 compiled in), and a Model Exchange life beside each (events, Euler
//! steps, partial derivatives, refused calls); `tools/leakcheck` runs it under valgrind too.
//!
//! `cargo run --release --example lifecycle_cycles_fmi3 -- [CYCLES=1000]`

use std::ffi::CString;

use escooter::fmi2::variables::VARIABLES;
use escooter::fmi3::ffi::*;
use escooter::fmi3::scooter::token;

escooter::export_fmi3!(escooter::fmi2::instance::Scooter);

unsafe extern "C" fn logger(
    _env: fmi3InstanceEnvironment,
    _status: fmi3Status,
    _category: fmi3String,
    _message: fmi3String,
) {
}

fn vr(name: &str) -> u32 {
    VARIABLES
        .iter()
        .find(|v| v.name == name)
        .expect("variable")
        .vr
}

fn ok(status: fmi3Status, what: &str) {
    assert_eq!(status, fmi3OK, "{what}");
}

/// One full life of an instance; returns a value read at the end so nothing is optimised out.
unsafe fn cycle(k: usize, token: &CString) -> f64 {
    let c = fmi3InstantiateCoSimulation(
        c"cycle".as_ptr(),
        token.as_ptr(),
        std::ptr::null(),
        fmi3False,
        // Logging on for every other cycle, so message formatting is exercised too.
        (k % 2) as fmi3Boolean,
        fmi3False,
        fmi3False,
        std::ptr::null(),
        0,
        std::ptr::null_mut(),
        Some(logger),
        None,
    );
    assert!(!c.is_null());
    ok(
        fmi3SetFloat64(c, &vr("road.length"), 1, &10.0, 1),
        "road.length",
    );
    ok(
        fmi3SetInt32(c, &vr("road.seed"), 1, &(k as i32), 1),
        "road.seed",
    );
    ok(
        fmi3SetInt64(c, &vr("road.amplitude"), 1, &2, 1),
        "road.amplitude",
    );
    ok(
        fmi3EnterInitializationMode(c, fmi3False, 0.0, 0.0, fmi3True, 1.0),
        "enter",
    );
    ok(fmi3ExitInitializationMode(c), "exit");
    let (mut t, mut event, mut terminate, mut early, mut last) = (0.0, 0, 0, 0, 0.0);
    for _ in 0..3 {
        ok(
            fmi3SetFloat64(c, &vr("road_height"), 1, &(0.001 * t), 1),
            "input",
        );
        ok(
            fmi3DoStep(
                c,
                t,
                0.01,
                fmi3True,
                &mut event,
                &mut terminate,
                &mut early,
                &mut last,
            ),
            "step",
        );
        t += 0.01;
    }
    let mut out = [0.0; 2];
    let vrs = [vr("feet.a_z"), vr("distance")];
    ok(
        fmi3GetFloat64(c, vrs.as_ptr(), 2, out.as_mut_ptr(), 2),
        "get",
    );
    // Refused calls allocate their messages too.
    assert_eq!(
        fmi3SetFloat64(c, &vr("speed"), 1, &f64::NAN, 1),
        fmi3Discard
    );
    assert_eq!(fmi3EnterEventMode(c), fmi3Error);

    let mut state: fmi3FMUState = std::ptr::null_mut();
    ok(fmi3GetFMUState(c, &mut state), "get state");
    let mut size = 0;
    ok(fmi3SerializedFMUStateSize(c, state, &mut size), "size");
    let mut bytes = vec![0u8; size];
    ok(
        fmi3SerializeFMUState(c, state, bytes.as_mut_ptr(), size),
        "serialize",
    );
    let mut copy: fmi3FMUState = std::ptr::null_mut();
    ok(
        fmi3DeserializeFMUState(c, bytes.as_ptr(), size, &mut copy),
        "deserialize",
    );
    ok(
        fmi3DoStep(
            c,
            t,
            0.01,
            fmi3True,
            &mut event,
            &mut terminate,
            &mut early,
            &mut last,
        ),
        "step",
    );
    ok(fmi3SetFMUState(c, copy), "set state");
    ok(fmi3FreeFMUState(c, &mut state), "free state");
    ok(fmi3FreeFMUState(c, &mut copy), "free copy");
    ok(fmi3Terminate(c), "terminate");
    ok(fmi3Reset(c), "reset");
    fmi3FreeInstance(c);
    out[0] + out[1]
}

/// One life of a Model Exchange instance: Euler steps with the master's bookkeeping.
unsafe fn me_cycle(k: usize, token: &CString) -> f64 {
    const NX: usize = escooter::model::continuous::STATES;
    let c = fmi3InstantiateModelExchange(
        c"me-cycle".as_ptr(),
        token.as_ptr(),
        std::ptr::null(),
        fmi3False,
        (k % 2) as fmi3Boolean,
        std::ptr::null_mut(),
        Some(logger),
    );
    assert!(!c.is_null());
    ok(
        fmi3SetFloat64(c, &vr("road.length"), 1, &10.0, 1),
        "road.length",
    );
    let (mut nx, mut nz) = (0, 0);
    ok(fmi3GetNumberOfContinuousStates(c, &mut nx), "nx");
    ok(fmi3GetNumberOfEventIndicators(c, &mut nz), "nz");
    ok(
        fmi3EnterInitializationMode(c, fmi3False, 0.0, 0.0, fmi3False, 0.0),
        "enter",
    );
    ok(fmi3ExitInitializationMode(c), "exit");
    let (mut a, mut b, mut d, mut e, mut g, mut next) = (0, 0, 0, 0, 0, 0.0);
    let mut update = || {
        ok(
            fmi3UpdateDiscreteStates(c, &mut a, &mut b, &mut d, &mut e, &mut g, &mut next),
            "event update",
        )
    };
    update();
    ok(fmi3EnterContinuousTimeMode(c), "continuous time");
    let (mut x, mut dx, mut z) = ([0.0; NX], [0.0; NX], [0.0; 2]);
    let h = 1e-4;
    for n in 0..30 {
        ok(fmi3GetContinuousStates(c, x.as_mut_ptr(), nx), "states");
        ok(
            fmi3GetContinuousStateDerivatives(c, dx.as_mut_ptr(), nx),
            "derivatives",
        );
        for (x, d) in x.iter_mut().zip(&dx) {
            *x += h * d;
        }
        ok(fmi3SetTime(c, (n + 1) as f64 * h), "time");
        ok(fmi3SetContinuousStates(c, x.as_ptr(), nx), "set states");
        ok(
            fmi3SetFloat64(c, &vr("road_height"), 1, &(1e-4 * n as f64), 1),
            "input",
        );
        let (mut event, mut stop) = (fmi3False, fmi3False);
        ok(
            fmi3CompletedIntegratorStep(c, fmi3True, &mut event, &mut stop),
            "completed",
        );
        ok(fmi3GetEventIndicators(c, z.as_mut_ptr(), nz), "indicators");
        if n % 10 == 9 {
            ok(fmi3EnterEventMode(c), "event mode");
            update();
            ok(fmi3EnterContinuousTimeMode(c), "continuous time");
        }
    }
    let (mut jv, mut vj) = ([0.0; 2], [0.0; 2]);
    let unknowns = [vr("der(body.vz)"), vr("der(distance)")];
    let knowns = [vr("body.z"), vr("speed")];
    let seed = [1.0, 1.0];
    ok(
        fmi3GetDirectionalDerivative(
            c,
            unknowns.as_ptr(),
            2,
            knowns.as_ptr(),
            2,
            seed.as_ptr(),
            2,
            jv.as_mut_ptr(),
            2,
        ),
        "directional derivative",
    );
    ok(
        fmi3GetAdjointDerivative(
            c,
            unknowns.as_ptr(),
            2,
            knowns.as_ptr(),
            2,
            seed.as_ptr(),
            2,
            vj.as_mut_ptr(),
            2,
        ),
        "adjoint derivative",
    );
    // Refused calls allocate their messages too.
    let mut state: fmi3FMUState = std::ptr::null_mut();
    assert_eq!(fmi3GetFMUState(c, &mut state), fmi3Error);
    let mut n = 0;
    assert_eq!(fmi3GetNumberOfContinuousStates(c, &mut n), fmi3Error);
    let mut out = 0.0;
    ok(fmi3GetFloat64(c, &vr("feet.mtvv_z"), 1, &mut out, 1), "get");
    ok(fmi3Terminate(c), "terminate");
    ok(fmi3Reset(c), "reset");
    fmi3FreeInstance(c);
    out + jv[0] + vj[1] + z[0]
}

fn main() {
    let cycles: usize = std::env::args()
        .nth(1)
        .map_or(1000, |s| s.parse().expect("CYCLES"));
    let token = CString::new(token()).unwrap();
    let started = std::time::Instant::now();
    let sum: f64 = (0..cycles)
        .map(|k| unsafe { cycle(k, &token) + me_cycle(k, &token) })
        .sum();
    println!(
        "{cycles} FMI 3.0 lifecycles (Co-Simulation and Model Exchange) in {:.2} s \
         (checksum {sum:.6})",
        started.elapsed().as_secs_f64()
    );
}
