//! One-off synthesis of height and slope on a uniform grid over one period (inverse FFT), and
//! their O(1) cubic Hermite evaluation at any distance.

use std::sync::Arc;

use rustfft::num_complex::Complex;
use rustfft::FftPlanner;

use super::Harmonic;

/// Upper bound on the grid size: 2^22 nodes of 16 bytes, 64 MiB.
const MAX_NODES: usize = 1 << 22;

/// Nodes per period of the highest harmonic, at least (below this the estimate below is
/// no longer meaningful).
const MIN_NODES_PER_WAVELENGTH: usize = 16;

/// Target for the estimated worst-phase interpolation error, relative to the r.m.s. of height
/// (and of slope). Peaks over many random distances stay a few times above this, under 1e-6.
const ERROR_TARGET: f64 = 2e-8;

/// Exact height and slope at one grid node.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Node {
    z: f64,
    dz: f64,
}

/// Height and slope of one road period on `n` uniform nodes, with node `n` repeating node 0 so
/// that an interval never wraps.
#[derive(Clone, Debug)]
pub(super) struct Table {
    nodes: Arc<[Node]>,
    length: f64,
    step: f64,
    inv_step: f64,
}

/// Spectral moment `sum A_i^2 * Omega_i^p`.
fn moment(harmonics: &[Harmonic], p: i32) -> f64 {
    harmonics
        .iter()
        .map(|h| h.amplitude * h.amplitude * h.omega.powi(p))
        .sum()
}

/// Smallest power of two `n` (within `MAX_NODES`) whose estimated cubic Hermite error meets
/// `ERROR_TARGET`. On `[x0, x0+h]` the error is `z''''*h^4*t^2*(1-t)^2/24`, at most
/// `h^4/384*z''''`; for the slope `h^3*|2t(1-t)(1-2t)|/24*z''''`, at most `h^3/124.7*z''''`.
/// The random-phase road is near Gaussian, so r.m.s. values stand for `z''''`, `z'` and `z`.
pub(super) fn grid_size(harmonics: &[Harmonic], i_max: u64, length: f64) -> usize {
    let (m0, m2, m8) = (
        moment(harmonics, 0),
        moment(harmonics, 2),
        moment(harmonics, 8),
    );
    let height_ratio = if m0 > 0.0 { (m8 / m0).sqrt() } else { 0.0 };
    let slope_ratio = if m2 > 0.0 { (m8 / m2).sqrt() } else { 0.0 };
    let wavelength_nodes = (i_max as usize).saturating_mul(MIN_NODES_PER_WAVELENGTH);
    let mut n = wavelength_nodes.max(64).next_power_of_two().min(MAX_NODES);
    while n < MAX_NODES {
        let h = length / n as f64;
        let height_err = h.powi(4) / 384.0 * height_ratio;
        let slope_err = h.powi(3) / 124.7 * slope_ratio;
        if height_err <= ERROR_TARGET && slope_err <= ERROR_TARGET {
            break;
        }
        n *= 2;
    }
    n
}

impl Table {
    /// Synthesizes `z + i*z'` on `n` nodes (a power of two, `n >= 16*i` for every harmonic
    /// index `i`); `harmonics[k]` has index `i_min + k`.
    ///
    /// z = sum A sin(w s + p) has bins -i/2*A*e^{ip} at +i and the conjugate at -i, and
    /// z' = sum A w cos(w s + p) has A*w*e^{ip}/2 at +i and the conjugate at -i. Both are real, so
    /// the spectrum X = Z + i*Z' transforms back to exactly z + i*z'.
    ///
    /// The spectrum is sparse (the default grid is ~350 times oversampled), so instead of one
    /// size-n transform this runs `k = n/n0` small ones of size `n0 > 2*i_max`: node `m*k + r`
    /// is `sum_i X_i e^{2 pi i (i r/n)} e^{2 pi i (i m/n0)}`, i.e. bin i of transform r holds
    /// `X_i*w_i^r` with `w_i = e^{2 pi i i/n}`. Cache-sized transforms and no size-n scratch make
    /// this several times faster and lighter than the direct transform.
    pub(super) fn synthesize(harmonics: &[Harmonic], i_min: u64, n: usize, length: f64) -> Self {
        let i_min = i_min as usize;
        let i_max = i_min + harmonics.len().saturating_sub(1);
        let n0 = (4 * i_max).next_power_of_two().clamp(64, n);
        let k = n / n0;
        // Transforms per batch: four consecutive nodes fill a 64-byte cache line of the table.
        let batch = k.min(4);

        // Per harmonic: running spectral values at +i and -i, and the per-transform rotation.
        let j = Complex::new(0.0, 1.0);
        let mut state: Vec<(Complex<f64>, Complex<f64>, Complex<f64>)> = harmonics
            .iter()
            .enumerate()
            .map(|(idx, h)| {
                let (sin_p, cos_p) = h.phase.sin_cos();
                let e = Complex::new(cos_p, sin_p) * (0.5 * h.amplitude);
                let angle = std::f64::consts::TAU * (i_min + idx) as f64 / n as f64;
                let (sin_w, cos_w) = angle.sin_cos();
                (
                    j * (h.omega - 1.0) * e,
                    j * (h.omega + 1.0) * e.conj(),
                    Complex::new(cos_w, sin_w),
                )
            })
            .collect();

        let fft = FftPlanner::new().plan_fft_inverse(n0);
        let mut scratch = vec![Complex::new(0.0, 0.0); fft.get_inplace_scratch_len()];
        let mut bufs = vec![vec![Complex::new(0.0, 0.0); n0]; batch];
        // Allocated in place (TrustedLen collect), so the 16 MiB table is never copied.
        let mut nodes: Arc<[Node]> = std::iter::repeat_n(Node { z: 0.0, dz: 0.0 }, n + 1).collect();
        let Some(table) = Arc::get_mut(&mut nodes) else {
            unreachable!("a freshly collected Arc is unique")
        };
        for r0 in (0..k).step_by(batch) {
            for buf in bufs.iter_mut() {
                buf.fill(Complex::new(0.0, 0.0));
                for (idx, (pos, neg, w)) in state.iter_mut().enumerate() {
                    let i = i_min + idx;
                    buf[i] = *pos;
                    buf[n0 - i] = *neg;
                    *pos *= *w;
                    *neg *= w.conj();
                }
                fft.process_with_scratch(buf, &mut scratch);
            }
            for (m, row) in table[..n].chunks_exact_mut(k).enumerate() {
                for (node, buf) in row[r0..r0 + batch].iter_mut().zip(&bufs) {
                    *node = Node {
                        z: buf[m].re,
                        dz: buf[m].im,
                    };
                }
            }
        }
        table[n] = table[0];
        Self {
            nodes,
            length,
            step: length / n as f64,
            inv_step: n as f64 / length,
        }
    }

    /// Grid spacing [m].
    pub(super) fn step(&self) -> f64 {
        self.step
    }

    /// Period [m].
    pub(super) fn length(&self) -> f64 {
        self.length
    }

    /// Number of grid nodes over one period.
    pub(super) fn len(&self) -> usize {
        self.nodes.len() - 1
    }

    /// Height and slope at `s` by cubic Hermite interpolation; periodic, NaN for non-finite `s`.
    #[inline]
    pub(super) fn eval(&self, s: f64) -> (f64, f64) {
        // rem_euclid is exact; it may return `length` itself for tiny negative s, which lands
        // on the duplicated last node.
        let x = s.rem_euclid(self.length) * self.inv_step;
        // Truncation is floor for x >= 0; NaN gives 0 and propagates through t.
        let j = (x as usize).min(self.len() - 1);
        let t = x - j as f64;
        let (a, b) = (self.nodes[j], self.nodes[j + 1]);
        let (m0, m1) = (a.dz * self.step, b.dz * self.step);
        let d = b.z - a.z;
        let c2 = 3.0 * d - 2.0 * m0 - m1;
        let c3 = m0 + m1 - 2.0 * d;
        let z = a.z + t * (m0 + t * (c2 + t * c3));
        let dz = (m0 + t * (2.0 * c2 + t * 3.0 * c3)) * self.inv_step;
        (z, dz)
    }
}
