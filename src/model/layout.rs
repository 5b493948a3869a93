//! The coupled state in the kernels' padded layout: the mechanics, then each weighting
//! filter, [`LANES`] values each (zeros after the real states), and the kernels' types for
//! this model's sizes.

use super::dynamics::{ContactMode, CHANNEL_COUNT, FILTER_COUNT, MECH};
use super::plant::Plant;
use crate::kernel::{step_matrices, weighted, LANES};

/// Number of Hermite road values per step: (height, rate) x (start, end) x (front, rear).
pub const HERMITE: usize = 8;
/// Length of the padded state: the mechanics, then each filter, [`LANES`] values each.
pub const PADDED: usize = LANES * (1 + FILTER_COUNT);

/// The coupled state in the kernels' layout: mechanics in `0..MECH`, filter block `b` from
/// [`block_start`]`(b)`, zeros elsewhere.
pub type Padded = [f64; PADDED];

/// Step matrices of this model's coupled system.
pub type StepMatrices = step_matrices::StepMatrices<MECH, HERMITE, FILTER_COUNT, PADDED>;

/// The weighted accelerations of every ISO channel from the padded state.
pub type WeightedOutputs = weighted::WeightedOutputs<CHANNEL_COUNT, FILTER_COUNT, PADDED>;

/// Index in the [`Padded`] state of the first value of filter block `b`.
pub const fn block_start(b: usize) -> usize {
    LANES * (1 + b)
}

/// The padded state of a coupled state in the plant's layout.
pub fn pad(plant: &Plant, x: &[f64]) -> Padded {
    assert_eq!(x.len(), plant.states(), "coupled state size");
    let mut p = [0.0; PADDED];
    p[..MECH].copy_from_slice(&x[..MECH]);
    for (b, f) in plant.filters.iter().enumerate() {
        assert!(f.c.len() <= LANES, "filter blocks fit the padded layout");
        p[block_start(b)..block_start(b) + f.c.len()].copy_from_slice(&x[f.start..f.end()]);
    }
    p
}

/// The coupled state in the plant's layout of a padded state.
pub fn unpad(plant: &Plant, p: &Padded) -> Vec<f64> {
    let mut x = vec![0.0; plant.states()];
    x[..MECH].copy_from_slice(&p[..MECH]);
    for (b, f) in plant.filters.iter().enumerate() {
        x[f.start..f.end()].copy_from_slice(&p[block_start(b)..block_start(b) + f.c.len()]);
    }
    x
}

/// The kernel's rows of each filter block in the plant's layout.
fn filter_rows(plant: &Plant) -> [step_matrices::Rows; FILTER_COUNT] {
    std::array::from_fn(|b| step_matrices::Rows {
        start: plant.filters[b].start,
        len: plant.filters[b].c.len(),
    })
}

impl step_matrices::Dense for super::discretize::Discrete {
    fn phi(&self, r: usize, c: usize) -> f64 {
        self.phi[(r, c)]
    }
    fn g(&self, r: usize, j: usize) -> f64 {
        // discretize() orders the road columns per input [u0, du0, u1, du1], inputs front,
        // rear, which is the order of the Hermite vector.
        self.g[(r, j)]
    }
    fn gc(&self, r: usize) -> f64 {
        self.gc[r]
    }
}

/// The kernel layout of a discretisation of `plant`'s coupled system in `mode`, with both
/// tyres' force rates at the step's end as outputs at [`super::contact_screen::RATES`].
pub fn step_matrices(
    plant: &Plant,
    mode: ContactMode,
    d: &super::discretize::Discrete,
) -> StepMatrices {
    let with_rates = WithRates {
        d,
        rows: [0, 1].map(|w| plant.screen.rate_row(mode, w)),
    };
    let outputs = step_matrices::Rows {
        start: plant.states(),
        len: 2,
    };
    StepMatrices::with_outputs(&with_rates, outputs, &filter_rows(plant))
}

/// A discretisation with two more rows after its states: the tyres' force rates (state and
/// road parts) at the end of the step, composed with it.
struct WithRates<'a> {
    d: &'a super::discretize::Discrete,
    rows: [([f64; MECH], [f64; 4], f64); 2],
}

/// The Hermite vector's entries of the road at a step's end: front height and rate, rear
/// height and rate.
const ROAD_AT_END: [usize; 4] = [2, 3, 6, 7];

impl step_matrices::Dense for WithRates<'_> {
    fn phi(&self, r: usize, c: usize) -> f64 {
        match r.checked_sub(self.d.phi.nrows()) {
            Some(w) => (0..MECH)
                .map(|i| self.rows[w].0[i] * self.d.phi[(i, c)])
                .sum(),
            None => self.d.phi[(r, c)],
        }
    }
    fn g(&self, r: usize, j: usize) -> f64 {
        match r.checked_sub(self.d.phi.nrows()) {
            Some(w) => {
                let (x, road, _) = &self.rows[w];
                let direct = ROAD_AT_END
                    .iter()
                    .position(|&k| k == j)
                    .map_or(0.0, |k| road[k]);
                direct + (0..MECH).map(|i| x[i] * self.d.g[(i, j)]).sum::<f64>()
            }
            None => self.d.g[(r, j)],
        }
    }
    fn gc(&self, r: usize) -> f64 {
        match r.checked_sub(self.d.phi.nrows()) {
            Some(w) => {
                let (x, _, constant) = &self.rows[w];
                constant + (0..MECH).map(|i| x[i] * self.d.gc[i]).sum::<f64>()
            }
            None => self.d.gc[r],
        }
    }
}

/// The weighted outputs of `plant`: per filter block and state, its part of every channel.
pub fn weighted_outputs(plant: &Plant) -> WeightedOutputs {
    let mut rows = [[[0.0; CHANNEL_COUNT]; LANES]; FILTER_COUNT];
    for (b, block) in plant.filters.iter().enumerate() {
        for (i, &c) in block.c.iter().enumerate() {
            for (ch, w) in plant.channel_weights.iter().enumerate() {
                rows[b][i][ch] = w[b] * c;
            }
        }
    }
    WeightedOutputs::new(rows)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::kernel::Isa;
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
        let w = weighted_outputs(&plant);
        let portable = w.clone().with_isa(Isa::Portable).of(&pad(&plant, &x));
        assert_eq!(portable, w.of(&pad(&plant, &x)), "{:?}", Isa::detect());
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
