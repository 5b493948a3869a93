//! Exact discretisation of a linear system driven by cubic Hermite inputs.
//!
//! Over one step of length `h` the system `x' = A x + B u(t) + Bd u'(t) + bc` is integrated
//! exactly when every input `u_j` is the cubic Hermite interpolant of its values and slopes at
//! both ends of the step. The road under a wheel is known with its slope, so this is exact up to
//! the O(h^4) interpolation error of the road itself, and stiff modes cost nothing extra.

use nalgebra::linalg::balancing::balance_parlett_reinsch;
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
    discretize_ladder_exp(a, b, bd, bc, h, levels)
        .into_iter()
        .map(|(d, _)| d)
        .collect()
}

/// [`discretize_ladder`] with each level's exponential of the augmented matrix (unbalanced)
/// alongside its discretisation: the exponential of any part of the system that the rest does
/// not drive is part of it, for [`downstream_ladder`].
pub fn discretize_ladder_exp(
    a: &DMatrix<f64>,
    b: &DMatrix<f64>,
    bd: &DMatrix<f64>,
    bc: &DVector<f64>,
    h: f64,
    levels: u32,
) -> Vec<(Discrete, DMatrix<f64>)> {
    assert!(h > 0.0 && levels <= 30);
    let aug = Augmented::new(a, b, bd, bc);
    // M' = D^-1 M D (Parlett and Reinsch, radix 2) and exp(M t) = D exp(M' t) D^-1: powers of
    // two, so exact both ways.
    let mut scaled = aug.matrix.clone();
    let d = balance_parlett_reinsch(&mut scaled);
    // nalgebra's `unbalance` on a copy, entry by entry the same product (a power of two), in
    // one pass.
    let inverse: Vec<f64> = d.iter().map(|d| 1.0 / d).collect();
    let unscaled = |e: &DMatrix<f64>| {
        let rows = e.nrows();
        let mut out = Vec::with_capacity(rows * e.ncols());
        for (col, inv) in e.as_slice().chunks_exact(rows).zip(&inverse) {
            out.extend(col.iter().zip(d.as_slice()).map(|(v, d)| v * (d * inv)));
        }
        DMatrix::from_vec(rows, e.ncols(), out)
    };
    let mut len = h / (1u64 << levels) as f64;
    let mut e = (&scaled * len).exp();
    let level = |e: &DMatrix<f64>, len: f64| {
        let e = unscaled(e);
        (aug.discrete(&e, len), e)
    };
    let mut out = vec![level(&e, len)];
    for _ in 0..levels {
        e = &e * &e;
        len *= 2.0;
        out.push(level(&e, len));
    }
    out.reverse();
    out
}

/// The rows of the states `up..n` of a system whose states `0..up` evolve on their own (the
/// rest sees them, they never see the rest), over `h, h/2, ..., h/2^levels` (in that order),
/// from the exponentials of a larger system that contains the upstream part (`upstream[d]`, as
/// [`discretize_ladder_exp`] gives them for the same lengths, its states `0..up` the same
/// states with the same equations, `upstream_n` states in all, and the same inputs).
///
/// In the augmented matrix ordered as (upstream states and input chain `U`, the rest `D`),
/// `[[P, 0], [Q, R]]`, the exponential is `[[F, 0], [X, G]]` with `F = exp(P t)` (the
/// upstream's own, taken from `upstream`), `G = exp(R t)` and `X` the solution of
/// `X' = R X + Q F`. The shortest length comes from Taylor series of both, summed until two
/// terms in a row are below 2^-60 of every entry they add to (at most [`MAX_TERMS`]: else the
/// step is too long for this and the result `None`), the others from `exp(2t) = exp(t)^2`:
/// `X(2t) = X(t) F(t) + G(t) X(t)`, `G(2t) = G(t)^2`. Every product skips the exact zeros of
/// its sparse factor (`P`, `R`, `G`, `F`: the input chain, the 2-state sections). The same
/// discretisation as [`discretize_ladder`] of the whole system (tested to 1e-12), for a
/// fraction of the work: no exponential of the whole augmented matrix, and squarings of the
/// downstream rows only.
///
/// `D` is the number of downstream states (2-state sections that see only themselves), `U`
/// the number of upstream states and input chain values.
#[allow(clippy::too_many_arguments)]
pub fn downstream_ladder<const D: usize, const U: usize>(
    a: &DMatrix<f64>,
    b: &DMatrix<f64>,
    bd: &DMatrix<f64>,
    bc: &DVector<f64>,
    up: usize,
    h: f64,
    levels: u32,
    upstream: &[DMatrix<f64>],
    upstream_n: usize,
) -> Option<Vec<Rows>> {
    assert!(h > 0.0 && levels <= 30 && upstream.len() == levels as usize + 1);
    let aug = Augmented::new(a, b, bd, bc);
    let (n, size) = (aug.n, aug.matrix.nrows());
    let chain = size - n;
    assert!(up + chain == U && n - up == D && D.is_multiple_of(2));
    assert!(upstream.iter().all(|e| e.nrows() == upstream_n + chain));
    // U: the upstream states, then the input chain; D: the downstream states. Index in the
    // augmented matrix of U's entry i, and in the upstream system's.
    let u_of: [usize; U] = std::array::from_fn(|i| if i < up { i } else { n + i - up });
    let u_up: [usize; U] = std::array::from_fn(|i| if i < up { i } else { upstream_n + i - up });
    let m = &aug.matrix;
    let p = Columns::of(m, &u_of);
    let r = Sections::<D>::of(|i, j| m[(up + i, up + j)]);
    let q: Block<D, U> = std::array::from_fn(|j| std::array::from_fn(|i| m[(up + i, u_of[j])]));
    let t0 = h / (1u64 << levels) as f64;
    // S_k = t^k/k! L_k with L_{k+1} = Q P^k + R L_k, and V_k = t^k/k! Q P^k; T_k = (R t)^k/k!.
    let mut x = [[0.0; D]; U];
    let mut s = [[0.0; D]; U];
    let mut v = q;
    let mut g = Sections::<D>::identity();
    let mut t = Sections::<D>::identity();
    // Entrywise, the largest term so far: the scale of the rounding of the sum.
    let mut s_big = [[0.0; D]; U];
    let mut t_big = Sections::<D>::identity();
    let mut small = 0;
    for k in 0.. {
        if k == MAX_TERMS {
            return None;
        }
        let f = t0 / (k + 1) as f64;
        let rs = r.times(&s);
        for ((s, rs), v) in s.iter_mut().zip(&rs).zip(&v) {
            for ((s, rs), v) in s.iter_mut().zip(rs).zip(v) {
                *s = (rs + v) * f;
            }
        }
        for (x, s) in x.as_flattened_mut().iter_mut().zip(s.as_flattened()) {
            *x += s;
        }
        v = p.right_of(&v);
        for v in v.as_flattened_mut() {
            *v *= f;
        }
        t = t.then(&r, f);
        for (g, t) in g.0.as_flattened_mut().iter_mut().zip(t.0.as_flattened()) {
            *g += t;
        }
        // (The first terms are the largest: no need to look.)
        if k >= 4 {
            let s_small = negligible(s.as_flattened(), s_big.as_flattened_mut());
            let t_small = negligible(t.0.as_flattened(), t_big.0.as_flattened_mut());
            small = if s_small && t_small { small + 1 } else { 0 };
            if small == 2 {
                break;
            }
        } else {
            for (b, s) in s_big.as_flattened_mut().iter_mut().zip(s.as_flattened()) {
                *b = b.max(s.abs());
            }
            for (b, t) in t_big
                .0
                .as_flattened_mut()
                .iter_mut()
                .zip(t.0.as_flattened())
            {
                *b = b.max(t.abs());
            }
        }
    }
    let mut len = t0;
    let mut out = Vec::with_capacity(levels as usize + 1);
    for d in (0..=levels).rev() {
        if d < levels {
            let mut next = right_of_submatrix(&x, &upstream[d as usize + 1], &u_up);
            let gx = g.times(&x);
            for (n, gx) in next.as_flattened_mut().iter_mut().zip(gx.as_flattened()) {
                *n += gx;
            }
            x = next;
            g = g.then(&g, 1.0);
            len *= 2.0;
        }
        out.push(aug.downstream_rows(&x, &g, up, len));
    }
    out.reverse();
    Some(out)
}

/// Taylor terms [`downstream_ladder`] tries before it gives up on a step.
pub const MAX_TERMS: usize = 24;

/// `D` rows by `U` columns, column-major.
type Block<const D: usize, const U: usize> = [[f64; D]; U];

/// Whether every entry of a series' term is below 2^-56 of the largest term of that entry so
/// far (`big`, updated): what the sum's rounding leaves of it.
fn negligible(term: &[f64], big: &mut [f64]) -> bool {
    let eps = 2f64.powi(-56);
    let mut all = true;
    for (t, b) in term.iter().zip(big) {
        let t = t.abs();
        *b = b.max(t);
        all &= t <= eps * *b;
    }
    all
}

/// `a * m[index, index]`, skipping the zeros of `m`.
fn right_of_submatrix<const D: usize, const U: usize>(
    a: &Block<D, U>,
    m: &DMatrix<f64>,
    index: &[usize; U],
) -> Block<D, U> {
    let rows = m.nrows();
    let all = m.as_slice();
    std::array::from_fn(|j| {
        let col = &all[index[j] * rows..(index[j] + 1) * rows];
        let mut out = [0.0; D];
        for (a, &r) in a.iter().zip(index) {
            let p = col[r];
            if p != 0.0 {
                for (o, x) in out.iter_mut().zip(a) {
                    *o += x * p;
                }
            }
        }
        out
    })
}

/// The nonzeros of a square matrix by column, to multiply with from the right.
#[derive(Clone, Debug)]
struct Columns {
    /// Where each column's entries start in `entries`, and where the last ends.
    start: Vec<usize>,
    /// (row, value).
    entries: Vec<(usize, f64)>,
}

impl Columns {
    /// The submatrix of `m` on the rows and columns `index`.
    fn of(m: &DMatrix<f64>, index: &[usize]) -> Self {
        let mut start = Vec::with_capacity(index.len() + 1);
        let mut entries = Vec::with_capacity(index.len() * index.len());
        for &j in index {
            start.push(entries.len());
            let col = m.column(j);
            for (i, &r) in index.iter().enumerate() {
                let v = col[r];
                if v != 0.0 {
                    entries.push((i, v));
                }
            }
        }
        start.push(entries.len());
        Columns { start, entries }
    }

    /// `a * self`.
    fn right_of<const D: usize, const U: usize>(&self, a: &Block<D, U>) -> Block<D, U> {
        assert_eq!(self.start.len(), U + 1);
        std::array::from_fn(|j| {
            let mut col = [0.0; D];
            for &(i, p) in &self.entries[self.start[j]..self.start[j + 1]] {
                for (o, x) in col.iter_mut().zip(&a[i]) {
                    *o += x * p;
                }
            }
            col
        })
    }
}

/// A block diagonal matrix of 2x2 sections (the filters' own transitions, in parallel form):
/// row `i` holds its entries in the columns of its section, `2 (i / 2)` and `2 (i / 2) + 1`.
#[derive(Clone, Debug)]
struct Sections<const D: usize>([[f64; 2]; D]);

impl<const D: usize> Sections<D> {
    /// The sections of the `D x D` matrix `f`, which must be zero outside them.
    fn of(f: impl Fn(usize, usize) -> f64) -> Self {
        for i in 0..D {
            for j in 0..D {
                assert!(i / 2 == j / 2 || f(i, j) == 0.0, "2-state sections");
            }
        }
        Sections(std::array::from_fn(|i| {
            let o = i & !1;
            [f(i, o), f(i, o + 1)]
        }))
    }

    fn identity() -> Self {
        Sections(std::array::from_fn(|i| {
            if i % 2 == 0 {
                [1.0, 0.0]
            } else {
                [0.0, 1.0]
            }
        }))
    }

    fn at(&self, i: usize, j: usize) -> f64 {
        if i / 2 == j / 2 {
            self.0[i][j % 2]
        } else {
            0.0
        }
    }

    /// `self * o * f`.
    fn then(&self, o: &Sections<D>, f: f64) -> Sections<D> {
        Sections(std::array::from_fn(|i| {
            let (a, lo, hi) = (self.0[i], o.0[i & !1], o.0[i | 1]);
            [
                (a[0] * lo[0] + a[1] * hi[0]) * f,
                (a[0] * lo[1] + a[1] * hi[1]) * f,
            ]
        }))
    }

    /// `self * a`.
    fn times<const U: usize>(&self, a: &Block<D, U>) -> Block<D, U> {
        a.map(|col| std::array::from_fn(|i| self.0[i][0] * col[i & !1] + self.0[i][1] * col[i | 1]))
    }
}

/// The rows `first..first + k` of a discretisation (as [`Discrete`], `k` rows).
#[derive(Clone, Debug)]
pub struct Rows {
    /// Index of the first row in the whole system.
    pub first: usize,
    /// The rows' part of [`Discrete`].
    pub d: Discrete,
}

impl crate::kernel::step_matrices::Dense for Rows {
    fn phi(&self, r: usize, c: usize) -> f64 {
        self.d.phi[(r - self.first, c)]
    }
    fn g(&self, r: usize, j: usize) -> f64 {
        self.d.g[(r - self.first, j)]
    }
    fn gc(&self, r: usize) -> f64 {
        self.d.gc[r - self.first]
    }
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

    /// The rows `first..` of the step of length `h` (as [`Augmented::discrete`]), from those
    /// rows of `exp(matrix * h)`: `x` on the states `0..first` and the input chain, `g` on
    /// the rows' own states (the rest of the states: see [`downstream_ladder`]).
    fn downstream_rows<const D: usize, const U: usize>(
        &self,
        x: &Block<D, U>,
        g: &Sections<D>,
        first: usize,
        h: f64,
    ) -> Rows {
        let (n, m, k) = (self.n, self.m, D);
        let phi = DMatrix::from_fn(k, n, |i, j| {
            if j < first {
                x[j][i]
            } else {
                g.at(i, j - first)
            }
        });
        // Column `col` of level `j` of the input chain (to be taken times j!).
        let factorial = [1.0, 1.0, 2.0, 6.0];
        let gamma = |j: usize, col: usize| &x[first + Self::level(n, m, j) + col - n];
        let t = hermite_to_monomial(h);
        let mut g = DMatrix::<f64>::zeros(k, 4 * m);
        let mut per_coeff = [0.0; D];
        for j in 0..m {
            for (p, row) in t.iter().enumerate() {
                for (c, v) in per_coeff.iter_mut().zip(gamma(p, j)) {
                    *c = v * factorial[p];
                }
                if p > 0 {
                    let w = (p as f64) * factorial[p - 1];
                    for (c, v) in per_coeff.iter_mut().zip(gamma(p - 1, m + j)) {
                        *c += v * w;
                    }
                }
                for (i, &tk) in row.iter().enumerate() {
                    if tk != 0.0 {
                        for (d, c) in g.column_mut(4 * j + i).iter_mut().zip(&per_coeff) {
                            *d += tk * c;
                        }
                    }
                }
            }
        }
        let gc = DVector::from_column_slice(gamma(0, 2 * m));
        Rows {
            first,
            d: Discrete { phi, g, gc },
        }
    }

    /// The step of length `h` from `e = exp(matrix * h)`.
    fn discrete(&self, e: &DMatrix<f64>, h: f64) -> Discrete {
        let (n, m) = (self.n, self.m);
        let rows = e.nrows();
        let mut phi = Vec::with_capacity(n * n);
        for col in e.as_slice().chunks_exact(rows).take(n) {
            phi.extend_from_slice(&col[..n]);
        }
        let phi = DMatrix::from_vec(n, n, phi);
        // gamma(k, col) = Gamma_k W[:, col] = k! times the first n rows of this column.
        let factorial = [1.0, 1.0, 2.0, 6.0];
        let column = |k: usize, col: usize| {
            let at = (Self::level(n, m, k) + col) * rows;
            &e.as_slice()[at..at + n]
        };
        let t = hermite_to_monomial(h);
        let mut g = DMatrix::<f64>::zeros(n, 4 * m);
        let mut per_coeff = vec![0.0; n];
        for j in 0..m {
            // x(h) gains sum_k c_k (Gamma_k b_j + k Gamma_{k-1} bd_j).
            for (k, row) in t.iter().enumerate() {
                for (c, v) in per_coeff.iter_mut().zip(column(k, j)) {
                    *c = v * factorial[k];
                }
                if k > 0 {
                    let kf = k as f64;
                    for (c, v) in per_coeff.iter_mut().zip(column(k - 1, m + j)) {
                        *c += (v * factorial[k - 1]) * kf;
                    }
                }
                for (i, &tk) in row.iter().enumerate() {
                    if tk != 0.0 {
                        for (d, c) in g.column_mut(4 * j + i).iter_mut().zip(&per_coeff) {
                            *d += tk * c;
                        }
                    }
                }
            }
        }
        let gc = DVector::from_iterator(n, column(0, 2 * m).iter().map(|v| v * factorial[0]));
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
