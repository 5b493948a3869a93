//! Exact discretisation of a linear system driven by cubic Hermite inputs.
//!
//! Over one step of length `h` the system `x' = A x + B u(t) + Bd u'(t) + bc` is integrated
//! exactly when every input `u_j` is the cubic Hermite interpolant of its values and slopes at
//! both ends of the step. The road under a wheel is known with its slope, so this is exact up to
//! the O(h^4) interpolation error of the road itself, and stiff modes cost nothing extra.

use nalgebra::linalg::balancing::{balance_parlett_reinsch, unbalance};
use nalgebra::{DMatrix, DVector};

/// One step's transition: `x(h) = phi * x(0) + g * hermite + gc`.
#[derive(Clone, Debug)]
pub struct Discrete {
    /// State transition `exp(A h)`.
    pub phi: DMatrix<f64>,
    /// Input map, `4 m` columns: columns `4j..4j+4` multiply `[u_j(0), u_j'(0), u_j(h), u_j'(h)]`.
    pub g: DMatrix<f64>,
    /// Response to the constant forcing `bc` over the step.
    pub gc: DVector<f64>,
}

/// Polynomial coefficients `c_0..c_3` of the cubic Hermite interpolant on `[0, h]`, as rows
/// acting on `[u(0), u'(0), u(h), u'(h)]`.
fn hermite_to_monomial(h: f64) -> [[f64; 4]; 4] {
    let (h2, h3) = (h * h, h * h * h);
    [
        [1.0, 0.0, 0.0, 0.0],
        [0.0, 1.0, 0.0, 0.0],
        [-3.0 / h2, -2.0 / h, 3.0 / h2, -1.0 / h],
        [2.0 / h3, 1.0 / h2, -2.0 / h3, 1.0 / h2],
    ]
}

/// Exact discretisation over a step `h` (see the module docs).
///
/// `a` is `n x n`, `b` and `bd` are `n x m`, `bc` has `n` rows.
pub fn discretize(
    a: &DMatrix<f64>,
    b: &DMatrix<f64>,
    bd: &DMatrix<f64>,
    bc: &DVector<f64>,
    h: f64,
) -> Discrete {
    discretize_ladder(a, b, bd, bc, h, 0).remove(0)
}

/// The discretisations over `h, h/2, ..., h/2^levels` (in that order), from one matrix
/// exponential at the shortest length squared up: `exp(M 2t) = exp(M t)^2` holds for the
/// augmented matrix `M`, inputs included, so each is the exact discretisation of its own
/// length. A step bisected to locate a contact change needs several of these: all of them
/// cost about as much as one exponential.
///
/// `M` is balanced first (a diagonal similarity by powers of two, exact both ways): unbalanced,
/// the tyre stiffness next to the integrator chain's ones made each squaring amplify rounding
/// about fourfold (1e-10 of the largest entry after eight, and nonzeros where the filters'
/// own transitions are exactly block diagonal). Balanced, every level agrees with a direct
/// exponential to 3e-13 of its largest entry, as closely as two direct methods agree with each
/// other, and zeros stay zeros (tests below and in `kernel::step_matrices`).
pub fn discretize_ladder(
    a: &DMatrix<f64>,
    b: &DMatrix<f64>,
    bd: &DMatrix<f64>,
    bc: &DVector<f64>,
    h: f64,
    levels: u32,
) -> Vec<Discrete> {
    assert!(h > 0.0 && levels <= 30);
    let aug = Augmented::new(a, b, bd, bc);
    // M' = D^-1 M D (Parlett and Reinsch, radix 2) and exp(M t) = D exp(M' t) D^-1: powers of
    // two, so exact both ways.
    let mut scaled = aug.matrix.clone();
    let d = balance_parlett_reinsch(&mut scaled);
    let unscaled = |e: &DMatrix<f64>| {
        let mut e = e.clone();
        unbalance(&mut e, &d);
        e
    };
    let mut len = h / (1u64 << levels) as f64;
    let mut e = (&scaled * len).exp();
    let mut out = vec![aug.discrete(&unscaled(&e), len)];
    for _ in 0..levels {
        e = &e * &e;
        len *= 2.0;
        out.push(aug.discrete(&unscaled(&e), len));
    }
    out.reverse();
    out
}

/// `x' = A x + B u + Bd u' + bc` with polynomial inputs as one autonomous system.
struct Augmented {
    matrix: DMatrix<f64>,
    /// States.
    n: usize,
    /// Inputs.
    m: usize,
}

impl Augmented {
    /// `a` is `n x n`, `b` and `bd` are `n x m`, `bc` has `n` rows.
    fn new(a: &DMatrix<f64>, b: &DMatrix<f64>, bd: &DMatrix<f64>, bc: &DVector<f64>) -> Self {
        let n = a.nrows();
        let m = b.ncols();
        assert!(a.is_square() && b.nrows() == n && bd.nrows() == n && bd.ncols() == m);
        assert!(bc.nrows() == n);
        // Forcing columns W = [B | Bd | bc]; a chain of four integrators per column turns the
        // exponential of the augmented matrix into Gamma_k W / k!, Gamma_k = ∫ e^{A(h-s)} s^k ds.
        let w = 2 * m + 1;
        let size = n + 4 * w;
        let mut matrix = DMatrix::<f64>::zeros(size, size);
        matrix.view_mut((0, 0), (n, n)).copy_from(a);
        for col in 0..w {
            let forcing = if col < m {
                b.column(col).clone_owned()
            } else if col < 2 * m {
                bd.column(col - m).clone_owned()
            } else {
                bc.clone_owned()
            };
            matrix
                .view_mut((0, Self::level(n, m, 0) + col), (n, 1))
                .copy_from(&forcing);
            for k in 0..3 {
                matrix[(Self::level(n, m, k) + col, Self::level(n, m, k + 1) + col)] = 1.0;
            }
        }
        Augmented { matrix, n, m }
    }

    /// Start of the chain level holding `s^k/k!`.
    fn level(n: usize, m: usize, k: usize) -> usize {
        n + k * (2 * m + 1)
    }

    /// The step of length `h` from `e = exp(matrix * h)`.
    fn discrete(&self, e: &DMatrix<f64>, h: f64) -> Discrete {
        let (n, m) = (self.n, self.m);
        let phi = e.view((0, 0), (n, n)).clone_owned();
        // gamma(k, col) = Gamma_k W[:, col]
        let factorial = [1.0, 1.0, 2.0, 6.0];
        let gamma =
            |k: usize, col: usize| e.column(Self::level(n, m, k) + col).rows(0, n) * factorial[k];
        let t = hermite_to_monomial(h);
        let mut g = DMatrix::<f64>::zeros(n, 4 * m);
        for j in 0..m {
            // x(h) gains sum_k c_k (Gamma_k b_j + k Gamma_{k-1} bd_j).
            for (k, row) in t.iter().enumerate() {
                let mut per_coeff = gamma(k, j);
                if k > 0 {
                    per_coeff += gamma(k - 1, m + j) * k as f64;
                }
                for (i, &tk) in row.iter().enumerate() {
                    if tk != 0.0 {
                        let mut dst = g.column_mut(4 * j + i);
                        dst.axpy(tk, &per_coeff, 1.0);
                    }
                }
            }
        }
        let gc = gamma(0, 2 * m).clone_owned();
        Discrete { phi, g, gc }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// x' = -x + u + 0.5 u' + 2 with u = sin(w t): compare with a fine RK4 reference.
    #[test]
    fn scalar_system_matches_fine_integration() {
        let a = DMatrix::from_element(1, 1, -3.0);
        let b = DMatrix::from_element(1, 1, 1.0);
        let bd = DMatrix::from_element(1, 1, 0.5);
        let bc = DVector::from_element(1, 2.0);
        let (h, w) = (0.01, 7.0);
        let d = discretize(&a, &b, &bd, &bc, h);
        let u = |t: f64| (t * w).sin();
        let du = |t: f64| w * (t * w).cos();
        let rhs = |t: f64, x: f64| -3.0 * x + u(t) + 0.5 * du(t) + 2.0;
        let (mut x_exact, mut x_ref) = (0.3, 0.3);
        let n_sub = 1000;
        for k in 0..100 {
            let t0 = k as f64 * h;
            let herm = DVector::from_vec(vec![u(t0), du(t0), u(t0 + h), du(t0 + h)]);
            x_exact = (d.phi[(0, 0)] * x_exact + (&d.g * herm)[0]) + d.gc[0];
            let dt = h / n_sub as f64;
            for i in 0..n_sub {
                let t = t0 + i as f64 * dt;
                let k1 = rhs(t, x_ref);
                let k2 = rhs(t + dt / 2.0, x_ref + dt / 2.0 * k1);
                let k3 = rhs(t + dt / 2.0, x_ref + dt / 2.0 * k2);
                let k4 = rhs(t + dt, x_ref + dt * k3);
                x_ref += dt / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
            }
        }
        // Hermite interpolation error of a 7 rad/s sine at h = 0.01 is ~ (wh)^4/384 ~ 6e-9.
        assert!((x_exact - x_ref).abs() < 1e-8, "{x_exact} vs {x_ref}");
    }

    /// A cubic input is reproduced exactly by the Hermite interpolant: no error at all.
    #[test]
    fn cubic_input_is_exact() {
        let a = DMatrix::from_row_slice(2, 2, &[0.0, 1.0, -400.0, -4.0]);
        let b = DMatrix::from_row_slice(2, 1, &[0.0, 400.0]);
        let bd = DMatrix::from_row_slice(2, 1, &[0.0, 4.0]);
        let bc = DVector::zeros(2);
        let h = 0.05;
        let d = discretize(&a, &b, &bd, &bc, h);
        let u = |t: f64| 1.0 + t - 3.0 * t * t + 5.0 * t * t * t;
        let du = |t: f64| 1.0 - 6.0 * t + 15.0 * t * t;
        let herm = DVector::from_vec(vec![u(0.0), du(0.0), u(h), du(h)]);
        let x = &d.g * herm;
        // Reference by very fine RK4.
        let mut y = [0.0, 0.0];
        let n = 200_000;
        let dt = h / n as f64;
        let f = |t: f64, y: [f64; 2]| {
            [
                y[1],
                -400.0 * y[0] - 4.0 * y[1] + 400.0 * u(t) + 4.0 * du(t),
            ]
        };
        for i in 0..n {
            let t = i as f64 * dt;
            let k1 = f(t, y);
            let k2 = f(
                t + dt / 2.0,
                [y[0] + dt / 2.0 * k1[0], y[1] + dt / 2.0 * k1[1]],
            );
            let k3 = f(
                t + dt / 2.0,
                [y[0] + dt / 2.0 * k2[0], y[1] + dt / 2.0 * k2[1]],
            );
            let k4 = f(t + dt, [y[0] + dt * k3[0], y[1] + dt * k3[1]]);
            for j in 0..2 {
                y[j] += dt / 6.0 * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j]);
            }
        }
        assert!((x[0] - y[0]).abs() < 1e-10 && (x[1] - y[1]).abs() < 1e-8);
    }

    /// A balanced, squared-up ladder holds the discretisations of their own lengths: two
    /// oscillators (one stiff, one soft), two inputs, a constant forcing.
    #[test]
    fn ladder_matches_direct_discretisations() {
        let a = DMatrix::from_row_slice(
            4,
            4,
            &[
                0.0, 1.0, 0.0, 0.0, //
                -4e5, -300.0, 2e3, 10.0, //
                0.0, 0.0, 0.0, 1.0, //
                2e3, 10.0, -900.0, -3.0,
            ],
        );
        let b = DMatrix::from_row_slice(4, 2, &[0.0, 0.0, 4e5, 0.0, 0.0, 0.0, 0.0, 50.0]);
        let bd = DMatrix::from_row_slice(4, 2, &[0.0, 0.0, 300.0, 0.0, 0.0, 0.0, 0.0, 1.0]);
        let bc = DVector::from_vec(vec![0.0, -9.81, 0.0, -9.81]);
        let h = 2e-3;
        let levels = 8;
        let ladder = discretize_ladder(&a, &b, &bd, &bc, h, levels);
        assert_eq!(ladder.len(), levels as usize + 1);
        for (d, got) in (0..=levels).zip(&ladder) {
            let len = h / (1u64 << d) as f64;
            // Independent reference: the exponential of the unbalanced augmented matrix.
            let aug = Augmented::new(&a, &b, &bd, &bc);
            let want = aug.discrete(&(&aug.matrix * len).exp(), len);
            let close = |x: &DMatrix<f64>, y: &DMatrix<f64>, what: &str| {
                let scale = y.amax();
                let err = (x - y).amax();
                assert!(err <= 1e-12 * scale, "h/2^{d} {what}: {err:e} of {scale:e}");
            };
            close(&got.phi, &want.phi, "phi");
            close(&got.g, &want.g, "g");
            let (gc, wc) = (
                DMatrix::from_column_slice(4, 1, got.gc.as_slice()),
                DMatrix::from_column_slice(4, 1, want.gc.as_slice()),
            );
            close(&gc, &wc, "gc");
        }
        // Not all the same matrix: each level is its own length.
        assert!((&ladder[0].phi - &ladder[1].phi).amax() > 1e-3);
    }
}
