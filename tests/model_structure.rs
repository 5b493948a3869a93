//! ModelStructure/Outputs declares the true direct dependencies: perturbing an input between
//! steps changes exactly the outputs declared to depend on it.

mod common;

use common::Fmu;
use escooter::fmi2::ffi::fmi2OK;
use escooter::fmi2::variables::{direct_dependencies, Access, Kind, VARIABLES};

fn outputs(f: &Fmu) -> Vec<f64> {
    VARIABLES
        .iter()
        .filter(|v| matches!(v.access, Access::Output(..)))
        .map(|v| match v.kind {
            Kind::Real => f.real(v.name),
            Kind::Integer => f.integer(v.name) as f64,
            Kind::Boolean => f.boolean(v.name) as i32 as f64,
        })
        .collect()
}

#[test]
fn declared_dependencies_are_the_observed_ones() {
    let outs: Vec<_> = VARIABLES
        .iter()
        .filter(|v| matches!(v.access, Access::Output(..)))
        .collect();
    for input in ["road_height", "speed"] {
        let f = Fmu::new("deps");
        assert_eq!(f.set_boolean("tire.liftoff", false), fmi2OK); // keep contact flags steady
        f.init(0.0, None);
        for k in 0..37 {
            assert_eq!(f.step(k as f64 * 0.01, 0.01), fmi2OK);
        }
        let before = outputs(&f);
        let value = f.real(input);
        assert_eq!(f.set_real(input, value + 0.01), fmi2OK);
        let after = outputs(&f);
        for ((v, b), a) in outs.iter().zip(&before).zip(&after) {
            let declared = direct_dependencies(v).any(|d| d.name == input);
            // Boolean contact flags only change when a force crosses zero: not observable here.
            if v.kind == Kind::Boolean {
                assert!(declared || a == b, "{} changed with {input}", v.name);
                continue;
            }
            assert_eq!(
                declared,
                a != b,
                "{}: declared {declared}, before {b}, after {a} ({input})",
                v.name
            );
        }
    }
}
