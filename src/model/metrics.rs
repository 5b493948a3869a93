//! Running ISO 2631-1 metrics of one weighted-acceleration channel on a fixed time grid
//! (SPEC §3): r.m.s. since the start, VDV, MTVV (1 s linear running r.m.s., ISO 2631-1 eq. 6),
//! peak and crest factor.
//!
//! The simulator pushes one sample per grid point `t_k = k h`, starting with `t = 0`. Integrals
//! use the trapezoid rule between consecutive samples, so a signal sampled at grid points gives
//! results that depend only on the grid, never on how the master groups its steps. For
//! communication points between grid points the `*_with_tail` methods add a not-yet-committed
//! partial segment without changing the state.

use super::snapshot::{Decoder, Encoder};

/// Largest accepted ring buffer (`window / h` segments), to refuse absurd allocations.
const MAX_WINDOW_SEGMENTS: f64 = 1e8;

/// One weighted-acceleration channel: r.m.s. since start, VDV, MTVV, peak, crest factor.
///
/// MTVV is the maximum over grid times `t` of `sqrt(1/window * integral_{t-window}^{t} a^2 dt)`.
/// For `t < window` the integral starts at 0 but is still divided by the full window (the
/// signal is taken as zero before the ride starts), so the start-up does not inflate MTVV.
#[derive(Clone, Debug)]
pub struct Channel {
    h: f64,
    window: f64,
    /// Trapezoid integrals of a^2 over the last `ring.len()` segments (zeros before the start).
    ring: Vec<f64>,
    /// Next ring slot to overwrite (the oldest segment).
    pos: usize,
    /// Running sum of `ring`, updated by add/subtract.
    win_sum: f64,
    /// Direct sum of the slots written since `pos` last wrapped to 0; at the wrap it replaces
    /// `win_sum`, so add/subtract round-off never accumulates beyond one window.
    cycle_sum: f64,
    /// Largest `win_sum` seen at a grid time.
    max_win_sum: f64,
    samples: u64,
    last: f64,
    /// Trapezoid integrals of a^2 and a^4. Plain sums: 10^7 positive terms lose at most
    /// ~1e-9 relative, far below what the evaluation needs.
    int2: f64,
    int4: f64,
    peak: f64,
}

impl Channel {
    /// A channel on the grid of spacing `h` [s] with MTVV window `window` [s] (1 s for ISO
    /// 2631-1). `window / h` must be an integer within 1e-9; the ring buffer is allocated here.
    pub fn new(h: f64, window: f64) -> Result<Self, String> {
        if !(h.is_finite() && h > 0.0) {
            return Err(format!("metrics: step h = {h} must be finite and > 0"));
        }
        if !(window.is_finite() && window > 0.0) {
            return Err(format!("metrics: window = {window} must be finite and > 0"));
        }
        let ratio = window / h;
        let n = ratio.round();
        if (ratio - n).abs() > 1e-9 || n < 1.0 {
            return Err(format!(
                "metrics: window / h = {window} / {h} = {ratio} is not a positive integer"
            ));
        }
        if n > MAX_WINDOW_SEGMENTS {
            return Err(format!(
                "metrics: window / h = {n} exceeds {MAX_WINDOW_SEGMENTS:e} segments"
            ));
        }
        Ok(Channel {
            h,
            window,
            ring: vec![0.0; n as usize],
            pos: 0,
            win_sum: 0.0,
            cycle_sum: 0.0,
            max_win_sum: 0.0,
            samples: 0,
            last: 0.0,
            int2: 0.0,
            int4: 0.0,
            peak: 0.0,
        })
    }

    /// Commit the sample at the next grid point. O(1), no allocation.
    pub fn push(&mut self, a_w: f64) {
        let a2 = a_w * a_w;
        if self.samples > 0 {
            let l2 = self.last * self.last;
            let s2 = 0.5 * self.h * (l2 + a2);
            self.int2 += s2;
            self.int4 += 0.5 * self.h * (l2 * l2 + a2 * a2);

            let slot = &mut self.ring[self.pos];
            self.win_sum += s2 - *slot;
            *slot = s2;
            self.cycle_sum += s2;
            self.pos += 1;
            if self.pos == self.ring.len() {
                // The ring now holds exactly the segments summed directly in cycle_sum.
                self.pos = 0;
                self.win_sum = self.cycle_sum;
                self.cycle_sum = 0.0;
            }
            self.max_win_sum = self.max_win_sum.max(self.win_sum);
        }
        self.samples += 1;
        self.last = a_w;
        self.peak = self.peak.max(a_w.abs());
    }

    /// Grid spacing h [s].
    pub fn h(&self) -> f64 {
        self.h
    }

    /// MTVV window [s].
    pub fn window(&self) -> f64 {
        self.window
    }

    /// Number of samples pushed since the start (or the last reset).
    pub fn samples(&self) -> u64 {
        self.samples
    }

    /// The last committed sample (0 before the first push).
    pub fn last(&self) -> f64 {
        self.last
    }

    /// Elapsed time covered by the committed samples, `h * (samples - 1)` [s] (0 if none).
    pub fn duration(&self) -> f64 {
        self.h * self.samples.saturating_sub(1) as f64
    }

    /// r.m.s. since the start, `sqrt(1/T * integral a^2 dt)`; 0 at duration 0.
    pub fn rms(&self) -> f64 {
        let t = self.duration();
        if t > 0.0 {
            (self.int2 / t).sqrt()
        } else {
            0.0
        }
    }

    /// Vibration dose value `(integral a^4 dt)^(1/4)` [m/s^1.75]; 0 at duration 0.
    pub fn vdv(&self) -> f64 {
        self.int4.max(0.0).sqrt().sqrt()
    }

    /// Running r.m.s. over the last window at the last grid time (see the type docs for
    /// `t < window`).
    pub fn window_rms(&self) -> f64 {
        // Clamp: add/subtract round-off can leave a tiny negative sum when a burst leaves.
        (self.win_sum.max(0.0) / self.window).sqrt()
    }

    /// Maximum transient vibration value: the largest [`Channel::window_rms`] over grid times.
    pub fn mtvv(&self) -> f64 {
        (self.max_win_sum / self.window).sqrt()
    }

    /// Largest `|a_w|` of the committed samples.
    pub fn peak(&self) -> f64 {
        self.peak
    }

    /// Crest factor `peak / rms` (0 if rms is 0).
    pub fn crest(&self) -> f64 {
        crest(self.peak(), self.rms())
    }

    /// Tail integrals of a^2 and a^4 by the trapezoid from the last sample to `a_tail` over
    /// `dt` (0 if there is no committed sample to start from, or `dt <= 0`).
    fn tail(&self, a_tail: f64, dt: f64) -> (f64, f64, f64) {
        if self.samples == 0 || dt.is_nan() || dt <= 0.0 {
            return (0.0, 0.0, 0.0);
        }
        let (l2, t2) = (self.last * self.last, a_tail * a_tail);
        (dt, 0.5 * dt * (l2 + t2), 0.5 * dt * (l2 * l2 + t2 * t2))
    }

    /// [`Channel::rms`] as if the partial segment from the last sample to `a_tail` at `dt`
    /// later were included (state unchanged). With `dt = h` it equals `rms()` after `push(a_tail)`.
    pub fn rms_with_tail(&self, a_tail: f64, dt: f64) -> f64 {
        let (dt, i2, _) = self.tail(a_tail, dt);
        let t = self.duration() + dt;
        if t > 0.0 {
            ((self.int2 + i2) / t).sqrt()
        } else {
            0.0
        }
    }

    /// [`Channel::vdv`] including the partial tail segment (state unchanged).
    pub fn vdv_with_tail(&self, a_tail: f64, dt: f64) -> f64 {
        let (_, _, i4) = self.tail(a_tail, dt);
        (self.int4 + i4).max(0.0).sqrt().sqrt()
    }

    /// [`Channel::peak`] including the tail value `|a_tail|`.
    pub fn peak_with_tail(&self, a_tail: f64) -> f64 {
        self.peak.max(a_tail.abs())
    }

    /// [`Channel::crest`] including the partial tail segment (state unchanged).
    pub fn crest_with_tail(&self, a_tail: f64, dt: f64) -> f64 {
        crest(self.peak_with_tail(a_tail), self.rms_with_tail(a_tail, dt))
    }

    /// Forget everything (back to the state of [`Channel::new`]); keeps the allocation.
    pub fn reset(&mut self) {
        self.ring.fill(0.0);
        self.pos = 0;
        self.win_sum = 0.0;
        self.cycle_sum = 0.0;
        self.max_win_sum = 0.0;
        self.samples = 0;
        self.last = 0.0;
        self.int2 = 0.0;
        self.int4 = 0.0;
        self.peak = 0.0;
    }

    /// Writes the accumulated state (everything but the grid and window, which come from the
    /// parameters).
    pub fn save(&self, e: &mut Encoder) {
        e.f64s(&self.ring);
        e.u64(self.pos as u64);
        for x in [
            self.win_sum,
            self.cycle_sum,
            self.max_win_sum,
            self.last,
            self.int2,
            self.int4,
            self.peak,
        ] {
            e.f64(x);
        }
        e.u64(self.samples);
    }

    /// Reads a state written by [`Channel::save`] for a channel of the same grid and window.
    pub fn load(&mut self, d: &mut Decoder) -> Result<(), String> {
        let ring = d.f64s(self.ring.len())?;
        let pos = d.u64()? as usize;
        if ring.len() != self.ring.len() || pos >= ring.len() {
            return Err("FMU state: metrics window does not match solver.step".into());
        }
        self.ring = ring;
        self.pos = pos;
        self.win_sum = d.f64()?;
        self.cycle_sum = d.f64()?;
        self.max_win_sum = d.f64()?;
        self.last = d.f64()?;
        self.int2 = d.f64()?;
        self.int4 = d.f64()?;
        self.peak = d.f64()?;
        self.samples = d.u64()?;
        Ok(())
    }
}

fn crest(peak: f64, rms: f64) -> f64 {
    if rms > 0.0 {
        peak / rms
    } else {
        0.0
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::{PI, SQRT_2};

    const H: f64 = 1e-3;

    fn rel(a: f64, b: f64) -> f64 {
        (a - b).abs() / b.abs()
    }

    #[test]
    fn new_checks_grid() {
        assert!(Channel::new(H, 1.0).is_ok());
        assert!(Channel::new(1.0 / 3000.0, 1.0).is_ok());
        assert!(Channel::new(H, 1.0005).is_err());
        assert!(Channel::new(0.3, 1.0).is_err());
        assert!(Channel::new(2.0, 1.0).is_err());
        assert!(Channel::new(0.0, 1.0).is_err());
        assert!(Channel::new(-H, 1.0).is_err());
        assert!(Channel::new(H, f64::NAN).is_err());
        assert!(Channel::new(1e-12, 1.0).is_err());
        assert_eq!(Channel::new(H, 1.0).unwrap().ring.len(), 1000);
    }

    #[test]
    fn empty_and_single_sample() {
        let mut c = Channel::new(H, 1.0).unwrap();
        assert_eq!(
            (c.duration(), c.rms(), c.vdv(), c.mtvv(), c.crest()),
            (0.0, 0.0, 0.0, 0.0, 0.0)
        );
        assert_eq!(c.rms_with_tail(1.0, 0.5 * H), 0.0);
        c.push(3.0);
        assert_eq!(
            (c.duration(), c.rms(), c.vdv(), c.mtvv()),
            (0.0, 0.0, 0.0, 0.0)
        );
        assert_eq!((c.peak(), c.crest()), (3.0, 0.0));
    }

    #[test]
    fn unit_sine() {
        let f = 5.0;
        let periods = 50; // T = 10 s
        let n = (periods as f64 / f / H).round() as usize;
        let mut c = Channel::new(H, 1.0).unwrap();
        let mut mtvv_before_1s = 0.0;
        for k in 0..=n {
            c.push((2.0 * PI * f * k as f64 * H).sin());
            if k == 500 {
                mtvv_before_1s = c.mtvv();
            }
            if k >= 1000 {
                // Every full 1 s window holds 5 whole periods.
                assert!((c.window_rms() - 0.5f64.sqrt()).abs() < 1e-9);
            }
        }
        let t = c.duration();
        assert!((t - 10.0).abs() < 1e-12);
        assert!((c.rms() - 0.5f64.sqrt()).abs() < 1e-6, "rms {}", c.rms());
        let vdv = (3.0 * t / 8.0).powf(0.25);
        assert!(rel(c.vdv(), vdv) < 1e-6, "vdv {} vs {vdv}", c.vdv());
        assert!(
            (c.mtvv() - c.rms()).abs() < 1e-9,
            "mtvv {} rms {}",
            c.mtvv(),
            c.rms()
        );
        // Before 1 s the partial window is divided by the full second.
        assert!((mtvv_before_1s - 0.5).abs() < 1e-9, "{mtvv_before_1s}");
        // 200 samples per period hit the crest exactly.
        assert!((c.crest() - SQRT_2).abs() < 1e-6, "crest {}", c.crest());
    }

    #[test]
    fn constant_gives_crest_one() {
        let mut c = Channel::new(H, 1.0).unwrap();
        for _ in 0..5000 {
            c.push(-2.5);
        }
        assert!((c.crest() - 1.0).abs() < 1e-12);
        assert!((c.rms() - 2.5).abs() < 1e-12);
        assert!((c.mtvv() - 2.5).abs() < 1e-12);
        let t = c.duration();
        assert!(rel(c.vdv(), 2.5 * t.powf(0.25)) < 1e-12);
    }

    #[test]
    fn tail_matches_push() {
        let mut c = Channel::new(H, 1.0).unwrap();
        for k in 0..777 {
            c.push((k as f64 * 0.37).sin() * (1.0 + k as f64 * 1e-3));
        }
        let a = 1.7;
        let (r, v, p, cr) = (
            c.rms_with_tail(a, H),
            c.vdv_with_tail(a, H),
            c.peak_with_tail(a),
            c.crest_with_tail(a, H),
        );
        assert_eq!(c.rms_with_tail(a, 0.0), c.rms());
        assert_eq!(c.vdv_with_tail(a, 0.0), c.vdv());
        c.push(a);
        assert!(rel(r, c.rms()) < 1e-14);
        assert!(rel(v, c.vdv()) < 1e-14);
        assert_eq!(p, c.peak());
        assert!(rel(cr, c.crest()) < 1e-14);
    }

    #[test]
    fn reset_restarts() {
        let mut c = Channel::new(H, 1.0).unwrap();
        let mut d = Channel::new(H, 1.0).unwrap();
        for k in 0..1500 {
            c.push(k as f64);
        }
        c.reset();
        for k in 0..2345 {
            let a = (k as f64 * 0.01).cos();
            c.push(a);
            d.push(a);
        }
        assert_eq!(
            (c.rms(), c.vdv(), c.mtvv(), c.peak(), c.window_rms()),
            (d.rms(), d.vdv(), d.mtvv(), d.peak(), d.window_rms())
        );
    }

    /// xorshift64*: deterministic test data without extra dependencies.
    fn rng(state: &mut u64) -> f64 {
        *state ^= *state >> 12;
        *state ^= *state << 25;
        *state ^= *state >> 27;
        (state.wrapping_mul(0x2545_F491_4F6C_DD1D) >> 11) as f64 / (1u64 << 53) as f64
    }

    #[test]
    fn running_window_does_not_drift() {
        let mut c = Channel::new(H, 1.0).unwrap();
        let n_win = 1000;
        let mut hist = vec![0.0; n_win + 1]; // last n_win + 1 samples, ring-indexed by k
        let mut s = 0x9E37_79B9_7F4A_7C15u64;
        let total = 10_000_000 + 537; // stop mid-cycle, far from the exact re-sum at a wrap
        let mut worst = 0.0f64;
        for k in 0..total {
            // Magnitudes spread over 6 decades stress add/subtract cancellation.
            let scale = 10f64.powi((rng(&mut s) * 6.0) as i32 - 3);
            let a = (rng(&mut s) - 0.5) * scale;
            c.push(a);
            hist[k % (n_win + 1)] = a;
            if k + 1 == total || (k > 9_990_000 && k % 997 == 0) {
                let direct: f64 = (0..n_win)
                    .map(|i| {
                        let (a0, a1) =
                            (hist[(k - i - 1) % (n_win + 1)], hist[(k - i) % (n_win + 1)]);
                        0.5 * H * (a0 * a0 + a1 * a1)
                    })
                    .sum();
                worst = worst.max(rel(c.win_sum, direct));
            }
        }
        println!("window-sum drift after {total} pushes: {worst:e}");
        assert!(worst < 1e-9, "window-sum drift {worst:e}");
    }
}
