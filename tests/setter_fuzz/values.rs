//! The values fuzzed through each setter: extremes of the floating-point line, and each
//! variable's own bounds with the numbers just inside and just outside them.

use escooter::model::limits::Range;

/// Extreme finite values, for every Real setter.
pub const EXTREMES: [f64; 12] = [
    1e300,
    -1e300,
    1e-300,
    -1e-300,
    f64::MAX,
    f64::MIN,
    f64::MIN_POSITIVE,
    // Subnormals.
    5e-324,
    -5e-324,
    1e-310,
    0.0,
    -0.0,
];

/// The next float towards minus infinity.
pub fn below(x: f64) -> f64 {
    if x == 0.0 {
        -5e-324
    } else if x > 0.0 {
        f64::from_bits(x.to_bits() - 1)
    } else {
        f64::from_bits(x.to_bits() + 1)
    }
}

/// The next float towards plus infinity.
pub fn above(x: f64) -> f64 {
    -below(-x)
}

/// Every Real value fuzzed through a variable with `range`.
pub fn reals(range: Range) -> Vec<f64> {
    let mut v = EXTREMES.to_vec();
    if let Range::Between(lo, hi) = range {
        v.extend([
            lo,
            hi,
            below(lo),
            above(hi),
            above(lo),
            below(hi),
            0.5 * (lo + hi),
        ]);
    }
    v
}

/// Every Integer value fuzzed through an Integer or enumeration variable with `range`.
pub fn integers(range: Range) -> Vec<i64> {
    let mut v = vec![i64::from(i32::MIN), i64::from(i32::MAX), -1, 0, 1, 2, 3];
    if let Range::Between(lo, hi) = range {
        v.extend([lo as i64, hi as i64, lo as i64 - 1, hi as i64 + 1]);
    }
    v
}

/// Booleans as a C caller may pass them (FMI 3.0 sees the low byte).
pub const BOOLEANS: [i32; 6] = [0, 1, 2, -1, 255, i32::MIN];

#[test]
fn neighbours_are_adjacent_floats() {
    assert_eq!(below(1.0), 1.0 - f64::EPSILON / 2.0);
    assert_eq!(above(1.0), 1.0 + f64::EPSILON);
    assert_eq!(below(-1.0), -1.0 - f64::EPSILON);
    assert!(below(0.0) < 0.0 && above(0.0) > 0.0);
}
