//! A per-instance cache of the step matrices: steps of whole parts of the internal step in
//! every contact mode, found in O(1), and other partial steps in a small cache.

use std::collections::HashMap;

use super::discretize::{discretize, discretize_ladder_exp};
use super::dynamics::ContactMode;
use super::hand_arm::HandStep;
use super::layout::{step_matrices, StepMatrices};
use super::plant::Plant;

/// The matrices of one step: the coupled state's, and the hand-arm chain's rows
/// (`docs/model.md#hand-arm`), from its own discretisation of the same length.
#[derive(Clone, Debug)]
pub struct Step {
    /// The coupled state's step.
    pub main: StepMatrices,
    /// The hand-arm filters' rows.
    pub hands: HandStep,
}

/// Steps of `k / PARTS` of the internal step (`k = 1..=PARTS`) have their own cache entries,
/// found in O(1): contact changes located within an internal step, and communication steps
/// of a half, a quarter... of it, with their bisections.
pub const PARTS: u32 = 256;

/// Resolution of step lengths, per internal step (see [`StepCache::get`]): 0.12 ns at 2 ms.
pub const TICKS: f64 = (1u64 << 24) as f64;

/// Exact discretisation of `plant` in `mode` over a step `h`.
pub fn step(plant: &Plant, mode: ContactMode, h: f64) -> Step {
    let sys = plant.system(mode);
    Step {
        main: step_matrices(
            plant,
            mode,
            &discretize(&sys.a, &sys.b, &sys.bd, &sys.bc, h),
        ),
        hands: plant.hands.step(mode, h),
    }
}

/// The exact discretisations over `h, h/2, ..., h/2^levels`, in that order, from one
/// matrix exponential ([`discretize_ladder`]).
///
/// The hand-arm chain's rows come from the same exponentials ([`super::hand_arm::ChainPlant`]).
pub fn ladder(plant: &Plant, mode: ContactMode, h: f64, levels: u32) -> Vec<Step> {
    let sys = plant.system(mode);
    let (main, exps): (Vec<_>, Vec<_>) =
        discretize_ladder_exp(&sys.a, &sys.b, &sys.bd, &sys.bc, h, levels)
            .into_iter()
            .unzip();
    let hands = plant.hands.ladder(mode, h, levels, &exps, plant.states());
    main.iter()
        .zip(hands)
        .map(|(d, hands)| Step {
            main: step_matrices(plant, mode, d),
            hands,
        })
        .collect()
}
/// Lazily built step matrices of one instance: steps of whole parts of the internal step in
/// every contact mode, and other partial steps (communication points off the grid) in a small
/// cache.
#[derive(Clone, Debug)]
pub struct StepCache {
    /// `[mode * (PARTS + 1) + k]`: a step of `k / PARTS` of the internal step.
    parts: Vec<Option<Box<Step>>>,
    partial: Vec<(ContactMode, u64, Box<Step>)>,
    /// Where each entry of `partial` is, by mode and length in ticks.
    index: HashMap<(ContactMode, u64), usize>,
    /// The entry of `partial` replaced next once it is full (oldest first).
    evict: usize,
    /// Index in `partial` of the last hit: a master with a fixed off-grid step asks for the
    /// same few lengths in turn.
    last_hit: usize,
}

/// Other partial steps remembered: the lengths a master with a fixed off-grid step cycles
/// through, and their bisections. A 0.37 ms step against the 2 ms grid repeats after 37 cells,
/// and with lift-off on a rough road each of its pieces is bisected in up to four modes: some
/// two thousand lengths, which must all stay, or nearly every piece recomputes its matrices.
const PARTIAL_CACHE: usize = 4096;

impl Default for StepCache {
    fn default() -> Self {
        Self::new()
    }
}

impl StepCache {
    /// An empty cache (no matrices computed yet).
    pub fn new() -> Self {
        StepCache {
            parts: std::iter::repeat_with(|| None)
                .take(ContactMode::COUNT * (PARTS as usize + 1))
                .collect(),
            partial: Vec::new(),
            index: HashMap::new(),
            evict: 0,
            last_hit: 0,
        }
    }

    /// Matrices of a step of length `h` in `mode`.
    ///
    /// Lengths are resolved to `step / TICKS` (0.12 ns at the default 2 ms step; `h` at least
    /// half of that): lengths that
    /// differ by the rounding of absolute times (1.8e-12 s at 10^4 s) share one entry, so a
    /// master's fixed off-grid step reuses the same few matrices however long the ride. The
    /// matrices are those of the resolved length itself, so they never depend on which of the
    /// nearly equal lengths came first (a restored state continues bit-identically).
    #[inline(always)]
    pub fn get(&mut self, plant: &Plant, mode: ContactMode, h: f64) -> &Step {
        // The internal step itself, made: found at once.
        let at = mode.index() * (PARTS as usize + 1) + PARTS as usize;
        if h == plant.params.step && self.parts[at].is_some() {
            return self.parts[at].as_deref().expect("checked");
        }
        self.get_other(plant, mode, h)
    }

    /// [`StepCache::get`] for every other length, and the internal step the first time.
    #[inline(never)]
    fn get_other(&mut self, plant: &Plant, mode: ContactMode, h: f64) -> &Step {
        // The internal step and its halvings compare exactly (scaling by 2 is exact): no
        // division on the common paths.
        let mut halved = plant.params.step;
        for d in 0..=PARTS.trailing_zeros() {
            if h == halved {
                return self.part(plant, mode, PARTS >> d);
            }
            halved *= 0.5;
        }
        let ticks = h / plant.params.step * TICKS;
        // h > 0: adding 1/2 and truncating rounds (floor/round are library calls on x86-64).
        let key = (ticks + 0.5) as u64;
        const TICKS_PER_PART: u64 = TICKS as u64 / PARTS as u64;
        if key.is_multiple_of(TICKS_PER_PART)
            && (1..=PARTS as u64).contains(&(key / TICKS_PER_PART))
        {
            return self.part(plant, mode, (key / TICKS_PER_PART) as u32);
        }
        self.partial(plant, mode, key)
    }

    /// Matrices of a step of `k / PARTS` of the internal step, `1 <= k <= PARTS`.
    ///
    /// The internal step and its halvings (`k` a power of two) are all made at once, the
    /// first time one is needed in a mode ([`ladder`]): a bisected step uses
    /// several, and so each of them always comes from the same computation.
    #[inline(always)]
    pub fn part(&mut self, plant: &Plant, mode: ContactMode, k: u32) -> &Step {
        assert!(
            (1..=PARTS).contains(&k),
            "a whole number of parts of a step"
        );
        let at = mode.index() * (PARTS as usize + 1) + k as usize;
        if self.parts[at].is_none() {
            self.make_part(plant, mode, k);
        }
        self.parts[at].as_deref().expect("computed above")
    }

    /// Computes the matrices of [`StepCache::part`] (out of line: once per mode and length).
    #[inline(never)]
    fn make_part(&mut self, plant: &Plant, mode: ContactMode, k: u32) {
        let row = mode.index() * (PARTS as usize + 1);
        let step = plant.params.step;
        if k.is_power_of_two() {
            let levels = PARTS.trailing_zeros();
            let ladder = ladder(plant, mode, step, levels);
            for (d, m) in (0..=levels).zip(ladder) {
                self.parts[row + (PARTS >> d) as usize] = Some(Box::new(m));
            }
        } else {
            let h = k as f64 / PARTS as f64 * step;
            self.parts[row + k as usize] = Some(Box::new(self::step(plant, mode, h)));
        }
    }

    /// How many step matrices have been computed and are held.
    pub fn len(&self) -> usize {
        self.parts.iter().flatten().count() + self.partial.len()
    }

    /// True before the first step.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Matrices of a step of `key` ticks, not a whole number of parts.
    #[inline(never)]
    fn partial(&mut self, plant: &Plant, mode: ContactMode, key: u64) -> &Step {
        let last = self.partial.get(self.last_hit);
        let hit = match last {
            Some(e) if e.0 == mode && e.1 == key => Some(self.last_hit),
            _ => self.index.get(&(mode, key)).copied(),
        };
        let index = match hit {
            Some(i) => i,
            None => {
                let h = key as f64 / TICKS * plant.params.step;
                let entry = (mode, key, Box::new(self::step(plant, mode, h)));
                let i = if self.partial.len() < PARTIAL_CACHE {
                    self.partial.push(entry);
                    self.partial.len() - 1
                } else {
                    let i = self.evict;
                    self.evict = (i + 1) % PARTIAL_CACHE;
                    let old = std::mem::replace(&mut self.partial[i], entry);
                    self.index.remove(&(old.0, old.1));
                    i
                };
                self.index.insert((mode, key), i);
                i
            }
        };
        self.last_hit = index;
        &self.partial[index].2
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::kernel::Isa;
    use crate::model::contact_screen::RATES;
    use crate::model::discretize::discretize_ladder;
    use crate::model::layout::{pad, unpad, Padded, HERMITE, PADDED};
    use crate::model::Params;

    fn test_state(plant: &Plant) -> Padded {
        let x: Vec<f64> = (0..plant.states())
            .map(|i| (i as f64 * 0.731).sin() * 1e-2)
            .collect();
        pad(plant, &x)
    }

    const U: [f64; HERMITE] = [1e-3, -2e-2, 3e-3, 4e-2, -1e-3, 5e-3, 2e-3, -7e-3];

    /// Every vector build does the same fused multiply-adds in the same order on the model's
    /// own matrices: identical bits, and the padding stays zero.
    #[test]
    fn wide_and_portable_kernels_agree_to_the_bit() {
        let plant = Plant::new(&Params::default());
        let m = step(&plant, ContactMode::BOTH, 2e-3).main;
        let x = test_state(&plant);
        let mut portable = [1.0; PADDED];
        m.clone()
            .with_isa(Isa::Portable)
            .apply(&x, &U, &mut portable);
        let bits = |v: &Padded| v.map(f64::to_bits);
        for isa in Isa::ALL.into_iter().filter(|i| i.is_available()) {
            let wide = m.clone().with_isa(isa);
            let mut out = [2.0; PADDED];
            wide.apply(&x, &U, &mut out);
            assert_eq!(bits(&portable), bits(&out), "{isa:?}");
            let mech = wide.apply_lead(&x, &U).map(f64::to_bits);
            assert_eq!(
                mech,
                bits(&portable)[..crate::kernel::LANES],
                "mechanics alone"
            );
        }
        assert!(portable.iter().any(|v| *v != 0.0));
        // The leading block's lanes after the mechanics are the tyres' force rates.
        let mut state = portable;
        state[RATES..RATES + 2].fill(0.0);
        assert_eq!(
            pad(&plant, &unpad(&plant, &portable)),
            state,
            "padding stays zero"
        );
    }

    /// A filter's own part of every step matrix the cache makes (all modes, the ladder and an
    /// odd length) is block diagonal: what the kernel drops is below 1e-12 of what it keeps
    /// (zero, measured), also with the stiffest tyre and suspension the study uses.
    #[test]
    fn filter_transitions_are_block_diagonal() {
        let stiff = Params {
            tire_k: 1e6,
            suspension_k: 1e6,
            ..Params::default()
        };
        let mut worst = 0.0_f64;
        for params in [Params::default(), stiff] {
            let plant = Plant::new(&params);
            for mode in ContactMode::ALL {
                let sys = plant.system(mode);
                let (a, b, bd, bc) = (&sys.a, &sys.b, &sys.bd, &sys.bc);
                let mut all = discretize_ladder(a, b, bd, bc, params.step, PARTS.trailing_zeros());
                all.push(discretize(a, b, bd, bc, 0.37 * params.step));
                for d in &all {
                    for f in &plant.filters {
                        let (mut inside, mut outside) = (0.0_f64, 0.0_f64);
                        for i in 0..f.c.len() {
                            for j in 0..f.c.len() {
                                let v = d.phi[(f.start + i, f.start + j)].abs();
                                if i / 2 == j / 2 {
                                    inside = inside.max(v);
                                } else {
                                    outside = outside.max(v);
                                }
                            }
                        }
                        worst = worst.max(outside / inside);
                    }
                }
            }
        }
        eprintln!("largest dropped off-section entry: {worst:e} of the kept ones");
        assert!(worst < 1e-12, "{worst:e}");
    }

    /// The padded kernel computes the dense product of the discretisation.
    #[test]
    fn kernel_matches_dense_discretisation() {
        let plant = Plant::new(&Params::default());
        for mode in ContactMode::ALL {
            let h = 1.3e-3;
            let m = step(&plant, mode, h).main;
            let sys = plant.system(mode);
            let d = discretize(&sys.a, &sys.b, &sys.bd, &sys.bc, h);
            let n = plant.states();
            let p = test_state(&plant);
            let x = unpad(&plant, &p);
            let mut out = [0.0; PADDED];
            m.apply(&p, &U, &mut out);
            let out = unpad(&plant, &out);
            for (r, got) in out.iter().enumerate() {
                let dense: f64 = (0..n).map(|c| d.phi[(r, c)] * x[c]).sum::<f64>()
                    + (0..HERMITE).map(|j| d.g[(r, j)] * U[j]).sum::<f64>()
                    + d.gc[r];
                let scale = dense.abs().max(1e-6);
                assert!(
                    (got - dense).abs() <= 1e-12 * scale,
                    "mode {mode:?} row {r}: {got} vs {dense}"
                );
            }
        }
    }

    /// Every partial length up to the capacity stays cached (no recomputation when a master's
    /// step pattern cycles through many lengths), and beyond it the oldest ones give way.
    #[test]
    fn partial_lengths_stay_cached_up_to_the_capacity() {
        let plant = Plant::new(&Params::default());
        let mut cache = StepCache::new();
        let h = plant.params.step;
        // Lengths off the k/PARTS grid: 1/PARTS of a step plus a tick per entry.
        let length = |i: usize| (1.0 + (i + 1) as f64 / (TICKS / PARTS as f64)) / PARTS as f64 * h;
        let key = |c: &StepCache, i: usize| {
            c.index.contains_key(&(ContactMode::BOTH, {
                let ticks = length(i) / h * TICKS;
                (ticks + 0.5) as u64
            }))
        };
        for i in 0..PARTIAL_CACHE {
            cache.get(&plant, ContactMode::BOTH, length(i));
        }
        assert_eq!(cache.len(), PARTIAL_CACHE);
        assert!((0..PARTIAL_CACHE).all(|i| key(&cache, i)));
        for i in (0..PARTIAL_CACHE).rev() {
            cache.get(&plant, ContactMode::BOTH, length(i));
        }
        assert_eq!(
            cache.len(),
            PARTIAL_CACHE,
            "a cached length was computed again"
        );
        cache.get(&plant, ContactMode::BOTH, length(PARTIAL_CACHE));
        assert_eq!(cache.len(), PARTIAL_CACHE);
        assert!(!key(&cache, 0), "the oldest entry gives way");
        assert!(key(&cache, 1) && key(&cache, PARTIAL_CACHE));
    }
}
