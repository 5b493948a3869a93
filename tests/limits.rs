//! Each parameter's limits are defined once: values just outside the range a parameter's row
//! declares (in modelDescription.xml and on every set) are also refused by `Params::validate`,
//! which checks parameters given in code, with a message naming the parameter; every input and
//! parameter has both bounds.

use escooter::fmi2::variables::{Access, Kind, Value, VARIABLES};
use escooter::model::limits::Range;
use escooter::model::Params;

/// Values just outside `range`.
fn outside(range: Range) -> Vec<f64> {
    let below = |x: f64| {
        if x == 0.0 {
            -1e-300
        } else {
            x - x.abs() * 1e-9
        }
    };
    let above = |x: f64| x + x.abs() * 1e-9;
    let mut v = vec![f64::NAN, f64::INFINITY];
    match range {
        Range::Any => panic!("every parameter has a range"),
        Range::Between(lo, hi) => v.extend([below(lo), above(hi), 1e300, -1e300]),
    }
    v
}

#[test]
fn validation_refuses_what_the_variable_table_refuses() {
    assert_eq!(Params::default().validate(), Ok(()));
    let mut checked = 0;
    for var in VARIABLES.iter().filter(|v| v.kind == Kind::Real) {
        let Access::Parameter { set, .. } = var.access else {
            continue;
        };
        for x in outside(var.range) {
            assert!(
                var.check(Value::Real(x)).is_err(),
                "{} = {x} passes the table",
                var.name
            );
            let mut p = Params::default();
            set(&mut p, Value::Real(x));
            let err = p
                .validate()
                .expect_err(&format!("{} = {x} passes Params::validate", var.name));
            assert!(err.contains(var.name), "{} = {x}: {err}", var.name);
            checked += 1;
        }
    }
    assert!(checked > 60, "{checked} values checked");
}

#[test]
fn the_column_angle_and_the_step_have_one_range() {
    let range = |name: &str| VARIABLES.iter().find(|v| v.name == name).unwrap().range;
    assert_eq!(range("fork.alpha0"), Range::Between(-1.5, 1.5));
    assert_eq!(range("solver.step"), Range::Between(1e-5, 0.01));
    let at = |alpha0: f64| Params {
        alpha0,
        ..Params::default()
    };
    assert_eq!(at(1.5).validate(), Ok(()));
    assert!(at(1.5 + 1e-9).validate().is_err());
}

#[test]
fn every_input_and_parameter_has_a_min_and_a_max_that_params_validate_accepts() {
    let mut checked = 0;
    for var in VARIABLES {
        let settable = matches!(var.access, Access::Parameter { .. } | Access::Input { .. });
        if !settable || var.kind == Kind::Boolean {
            continue;
        }
        let (Some(lo), Some(hi)) = var.range.bounds() else {
            panic!("{} has no min/max", var.name);
        };
        assert!(lo < hi, "{}", var.name);
        if let Access::Parameter { set, .. } = var.access {
            for x in [lo, hi] {
                let mut p = Params::default();
                set(&mut p, Value::Real(x));
                // At a bound, a parameter passes the range check (a combination may still be
                // refused: x_cg beyond the axles, a road band without harmonics).
                if let Err(e) = p.validate() {
                    assert!(!e.contains("refused"), "{} = {x}: {e}", var.name);
                }
            }
        }
        checked += 1;
    }
    assert!(checked >= 40, "{checked} variables");
}
