//! The C ABI as a master drives it, for profiling (`perf record` or callgrind):
//! `profile_fmi [steps] [step_s]` does `steps` x (fmi2DoStep + fmi2GetReal of feet.a_z,
//! comfort.index, distance) at 20 km/h, like `tools/bench-e2e` part b under fmpy.
use escooter::fmi2::abi::*;
use escooter::fmi2::ffi::*;
use escooter::fmi2::model_description::guid;
use escooter::fmi2::variables::VARIABLES;

fn vr(name: &str) -> fmi2ValueReference {
    VARIABLES.iter().find(|v| v.name == name).expect(name).vr
}

fn main() {
    let mut args = std::env::args().skip(1);
    let steps: u64 = args.next().and_then(|s| s.parse().ok()).unwrap_or(180_000);
    let h: f64 = args.next().and_then(|s| s.parse().ok()).unwrap_or(1e-3);
    let functions = fmi2CallbackFunctions {
        logger: None,
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: std::ptr::null_mut(),
    };
    let g = std::ffi::CString::new(guid()).unwrap();
    let t = std::time::Instant::now();
    // SAFETY: valid arguments per the FMI 2.0 standard; the instance is freed at the end.
    unsafe {
        let c = fmi2Instantiate(
            c"profile".as_ptr(),
            fmi2CoSimulation,
            g.as_ptr(),
            std::ptr::null(),
            &functions,
            fmi2False,
            fmi2False,
        );
        assert!(!c.is_null());
        let speed = [vr("speed")];
        assert_eq!(fmi2SetReal(c, speed.as_ptr(), 1, &(20.0 / 3.6)), fmi2OK);
        assert_eq!(
            fmi2SetupExperiment(c, 0, 0.0, 0.0, 1, steps as f64 * h),
            fmi2OK
        );
        assert_eq!(fmi2EnterInitializationMode(c), fmi2OK);
        assert_eq!(fmi2ExitInitializationMode(c), fmi2OK);
        let read = [vr("feet.a_z"), vr("comfort.index"), vr("distance")];
        let mut values = [0.0; 3];
        for k in 0..steps {
            assert_eq!(fmi2DoStep(c, k as f64 * h, h, fmi2True), fmi2OK);
            assert_eq!(
                fmi2GetReal(c, read.as_ptr(), 3, values.as_mut_ptr()),
                fmi2OK
            );
        }
        fmi2FreeInstance(c);
        let wall = t.elapsed().as_secs_f64();
        println!(
            "{steps} x (doStep {h} s + getReal of 3): {wall:.3} s, {:.0} ns per step; distance {}",
            wall / steps as f64 * 1e9,
            values[2]
        );
    }
}
