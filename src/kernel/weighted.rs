//! The weighted accelerations of every ISO channel from the padded coupled state: each
//! channel is a fixed combination of the weighting filters' outputs, folded here into one
//! matrix over the filter states.

use crate::model::dynamics::{CHANNELS, FILTERS};
use crate::model::plant::Plant;

use super::step_matrices::{block_start, Padded, LANES};
use super::Isa;

const BLOCKS: usize = FILTERS.len();
/// Number of weighted channels.
pub const WEIGHTED: usize = CHANNELS.len();

/// Per filter block and state, the contribution of that state to every channel.
#[derive(Clone, Debug)]
pub struct WeightedOutputs {
    rows: [[[f64; WEIGHTED]; LANES]; BLOCKS],
    isa: Isa,
}

impl WeightedOutputs {
    /// The output matrix of `plant`.
    pub fn new(plant: &Plant) -> Self {
        let mut rows = [[[0.0; WEIGHTED]; LANES]; BLOCKS];
        for (b, block) in plant.filters.iter().enumerate() {
            for (i, &c) in block.c.iter().enumerate() {
                for (ch, w) in plant.channel_weights.iter().enumerate() {
                    rows[b][i][ch] = w[b] * c;
                }
            }
        }
        WeightedOutputs {
            rows,
            isa: Isa::detect(),
        }
    }

    /// Weighted accelerations in [`CHANNELS`] order.
    #[inline]
    pub fn of(&self, x: &Padded) -> [f64; WEIGHTED] {
        #[cfg(target_arch = "x86_64")]
        match self.isa {
            // SAFETY: `isa` comes from `Isa::detect`, which saw these features on this CPU.
            Isa::Avx2 => return unsafe { of_avx2(self, x) },
            Isa::Portable => {}
        }
        of_body(self, x)
    }
}

/// [`of_body`] compiled for 256-bit vectors (one vector holds every channel).
///
/// # Safety
/// The CPU must support AVX2 and FMA.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
unsafe fn of_avx2(w: &WeightedOutputs, x: &Padded) -> [f64; WEIGHTED] {
    of_body(w, x)
}

/// One partial sum per filter block, added at the end (short dependency chains).
#[inline(always)]
fn of_body(w: &WeightedOutputs, x: &Padded) -> [f64; WEIGHTED] {
    let mut parts = [[0.0; WEIGHTED]; BLOCKS];
    for (b, (part, rows)) in parts.iter_mut().zip(&w.rows).enumerate() {
        let start = block_start(b);
        let own: &[f64; LANES] = x[start..start + LANES]
            .try_into()
            .expect("padded filter block");
        for (row, &xc) in rows.iter().zip(own) {
            for (p, r) in part.iter_mut().zip(row) {
                *p = r.mul_add(xc, *p);
            }
        }
    }
    let mut total = [0.0; WEIGHTED];
    for part in &parts {
        for (t, p) in total.iter_mut().zip(part) {
            *t += p;
        }
    }
    total
}

#[cfg(test)]
mod tests {
    use super::super::step_matrices::pad;
    use super::*;
    use crate::model::Params;

    /// Agrees with filter outputs combined channel by channel, in every vector build.
    #[test]
    fn matches_filter_outputs_combined() {
        let plant = Plant::new(&Params::default());
        let x: Vec<f64> = (0..plant.states())
            .map(|i| (i as f64 * 0.91).sin())
            .collect();
        let filtered: Vec<f64> = plant
            .filters
            .iter()
            .map(|f| {
                f.c.iter()
                    .zip(&x[f.start..f.end()])
                    .map(|(c, x)| c * x)
                    .sum()
            })
            .collect();
        let w = WeightedOutputs::new(&plant);
        let portable = of_body(&w, &pad(&plant, &x));
        assert_eq!(portable, w.of(&pad(&plant, &x)), "{:?}", w.isa);
        for (ch, weights) in plant.channel_weights.iter().enumerate() {
            let expected: f64 = weights.iter().zip(&filtered).map(|(w, y)| w * y).sum();
            assert!(
                (portable[ch] - expected).abs() <= 1e-12 * expected.abs().max(1e-9),
                "channel {ch}: {} vs {expected}",
                portable[ch]
            );
        }
    }
}
