//! The sample clock of a Model Exchange ride (`docs/model.md#model-exchange`): time events on a
//! fixed grid, at which the discrete part of the ride (the hand-arm chain, the vehicle
//! acceleration) is updated.
//!
//! The period is the longest halving of the internal step `solver.step` on which forward Euler
//! is stable for the continuous states in every contact mode, so that a fixed-step explicit
//! master, which must stop at every time event, cannot diverge whatever its own step. Tick
//! times come from the tick count, never accumulated.

use nalgebra::DMatrix;

use crate::model::dynamics::ContactMode;
use crate::model::plant::Plant;

/// Most halvings of the internal step tried for the period.
const MAX_HALVINGS: u32 = 10;
/// A time within this fraction of the period before a tick has reached it (a master's stop
/// time rounded to just below the tick).
const REACHED: f64 = 1e-6;
/// Growth rate [1/s] that Euler may add to a mode: a free flight's double eigenvalue at zero
/// comes out of the eigenvalue solver about 1e-5 off it, which grows no faster than this.
const SLACK: f64 = 1e-3;

/// Ticks at `start + n * period`.
#[derive(Clone, Debug)]
pub struct SampleClock {
    start: f64,
    period: f64,
    /// Ticks taken so far (the start itself is tick 0).
    ticks: u64,
}

impl SampleClock {
    /// The clock of a ride starting at `start`, its period chosen for the plant's systems
    /// together with the extra continuous `blocks` (each a system matrix of its own).
    pub fn new(plant: &Plant, blocks: &[&DMatrix<f64>], start: f64) -> Self {
        let period = match plant.params.sample_period {
            p if p > 0.0 => p,
            _ => stable_period(plant, blocks),
        };
        SampleClock {
            start,
            period,
            ticks: 0,
        }
    }

    /// Seconds between ticks.
    pub fn period(&self) -> f64 {
        self.period
    }

    /// Time of the next tick.
    pub fn next(&self) -> f64 {
        self.start + (self.ticks + 1) as f64 * self.period
    }

    /// Whether `time` has reached the next tick.
    pub fn due(&self, time: f64) -> bool {
        time >= self.next() - REACHED * self.period
    }

    /// The next tick is taken.
    pub fn tick(&mut self) {
        self.ticks += 1;
    }
}

/// The longest `step / 2^k` on which forward Euler is stable for every mode of the plant and
/// for every extra block: `|1 + h lambda| <= 1 + h SLACK` for each eigenvalue `lambda`.
fn stable_period(plant: &Plant, blocks: &[&DMatrix<f64>]) -> f64 {
    let mut eigenvalues = Vec::new();
    for mode in ContactMode::ALL {
        eigenvalues.extend(plant.system(mode).a.complex_eigenvalues().iter().copied());
    }
    for b in blocks {
        eigenvalues.extend(b.complex_eigenvalues().iter().copied());
    }
    let step = plant.params.step;
    (0..=MAX_HALVINGS)
        .map(|k| step / f64::from(1u32 << k))
        .find(|&h| {
            eigenvalues.iter().all(|l| {
                let (re, im) = (1.0 + h * l.re, h * l.im);
                (re * re + im * im).sqrt() <= 1.0 + h * SLACK
            })
        })
        .unwrap_or(step / f64::from(1u32 << MAX_HALVINGS))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::Params;

    #[test]
    fn default_period_is_half_a_millisecond() {
        let clock = SampleClock::new(&Plant::new(&Params::default()), &[], 0.0);
        assert_eq!(clock.period(), 5e-4);
        assert_eq!(clock.next(), 5e-4);
    }

    #[test]
    fn a_chosen_period_is_kept() {
        let params = Params {
            sample_period: 2e-3,
            ..Params::default()
        };
        let clock = SampleClock::new(&Plant::new(&params), &[], 0.0);
        assert_eq!(clock.period(), 2e-3);
    }

    #[test]
    fn ticks_come_from_their_count() {
        let mut clock = SampleClock::new(&Plant::new(&Params::default()), &[], 10.0);
        for _ in 0..1_000_000 {
            clock.tick();
        }
        assert_eq!(clock.next(), 10.0 + 1_000_001.0 * 5e-4);
        assert!(clock.due(clock.next() - 1e-12));
        assert!(!clock.due(clock.next() - 1e-6));
    }
}
