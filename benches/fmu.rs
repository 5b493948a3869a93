//! Cost of the model and of the C ABI: one simulated second at the default settings (built-in
//! AB road, 20 km/h, ISO evaluation on), one fmi2DoStep of 1 ms, and setting up an instance.

use criterion::{criterion_group, criterion_main, Criterion};
use escooter::fmi2::abi::*;
use escooter::fmi2::ffi::*;
use escooter::fmi2::model_description::guid;
use escooter::model::{Inputs, Params, Simulator};

fn default_inputs() -> Inputs {
    Inputs {
        speed: 20.0 / 3.6,
        ..Inputs::default()
    }
}

fn model(c: &mut Criterion) {
    let params = Params::default();
    let mut sim = Simulator::new(&params, default_inputs(), 0.0).unwrap();
    c.bench_function("model/simulated_second_default", |b| {
        b.iter(|| sim.advance(1.0).unwrap())
    });
    c.bench_function("model/instance_setup_default", |b| {
        b.iter(|| Simulator::new(&params, default_inputs(), 0.0).unwrap())
    });
}

fn abi(c: &mut Criterion) {
    let functions = fmi2CallbackFunctions {
        logger: None,
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: std::ptr::null_mut(),
    };
    let g = std::ffi::CString::new(guid()).unwrap();
    let comp = unsafe {
        fmi2Instantiate(
            c"bench".as_ptr(),
            fmi2CoSimulation,
            g.as_ptr(),
            std::ptr::null(),
            &functions,
            fmi2False,
            fmi2False,
        )
    };
    assert!(!comp.is_null());
    unsafe {
        assert_eq!(fmi2SetupExperiment(comp, 0, 0.0, 0.0, 0, 0.0), fmi2OK);
        assert_eq!(fmi2EnterInitializationMode(comp), fmi2OK);
        assert_eq!(fmi2ExitInitializationMode(comp), fmi2OK);
    }
    let mut t = 0u64;
    c.bench_function("fmi/do_step_1ms", |b| {
        b.iter(|| {
            let status = unsafe { fmi2DoStep(comp, t as f64 * 1e-3, 1e-3, fmi2True) };
            t += 1;
            status
        })
    });
    let vr = 500; // feet.a_z
    let mut x = 0.0;
    c.bench_function("fmi/do_step_1ms_and_get_output", |b| {
        b.iter(|| unsafe {
            fmi2DoStep(comp, t as f64 * 1e-3, 1e-3, fmi2True);
            t += 1;
            fmi2GetReal(comp, &vr, 1, &mut x);
            x
        })
    });
    unsafe { fmi2FreeInstance(comp) };
}

criterion_group!(benches, model, abi);
criterion_main!(benches);
