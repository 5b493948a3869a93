//! Discretised step matrices in a fixed, column-major layout for the hot loop, and a
//! per-instance cache of them.
//!
//! The coupled transition matrix is block lower triangular: the mechanics evolve on their own,
//! each weighting filter sees the mechanics and itself. The kernels work on the [`Padded`]
//! state, where the mechanics and every filter block each fill [`LANES`] values (zeros after
//! the real states), so every inner loop is a fixed-length `axpy` on whole vectors and every
//! block is read and written in one piece.

use crate::model::discretize::{discretize, discretize_ladder, Discrete};
use crate::model::dynamics::{ContactMode, FILTERS, MECH};
use crate::model::plant::Plant;

use super::Isa;

/// Number of Hermite road values per step: (height, rate) x (start, end) x (front, rear).
pub const HERMITE: usize = 8;
/// Values per block of the padded state (the largest weighting filter has 8 states).
pub const LANES: usize = 8;
const BLOCKS: usize = FILTERS.len();
/// Length of the padded state: the mechanics, then each filter, [`LANES`] values each.
pub const PADDED: usize = LANES * (1 + BLOCKS);

/// The coupled state in the kernels' layout: mechanics in `0..MECH`, filter block `b` from
/// `LANES * (1 + b)`, zeros elsewhere.
pub type Padded = [f64; PADDED];

type Column = [f64; LANES];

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

/// One block's rows of the transition: from the mechanics, from the road, from itself (zero
/// for the mechanics, which `from_mech` covers), and the constant.
///
/// A weighting filter is realised in parallel form (2-state sections, see
/// [`crate::model::weighting::state_space`]), so its own part of the transition is block
/// diagonal with 2x2 blocks: lane `i` sees itself (`self_diag`) and its section partner
/// `i ^ 1` (`self_pair`) only.
#[derive(Clone, Debug)]
struct BlockStep {
    from_mech: [Column; MECH],
    from_road: [Column; HERMITE],
    self_diag: Column,
    self_pair: Column,
    constant: Column,
}

/// `x(h) = phi x(0) + g hermite + gc` for the coupled state.
#[derive(Clone, Debug)]
pub struct StepMatrices {
    mech: BlockStep,
    filters: [BlockStep; BLOCKS],
    isa: Isa,
}

impl StepMatrices {
    /// Exact discretisation of `plant` in `mode` over a step `h`.
    pub fn new(plant: &Plant, mode: ContactMode, h: f64) -> Self {
        let sys = &plant.systems[mode.0 as usize];
        Self::of(plant, &discretize(&sys.a, &sys.b, &sys.bd, &sys.bc, h))
    }

    /// The exact discretisations over `h, h/2, ..., h/2^levels`, in that order, from one
    /// matrix exponential ([`discretize_ladder`]).
    pub fn ladder(plant: &Plant, mode: ContactMode, h: f64, levels: u32) -> Vec<Self> {
        let sys = &plant.systems[mode.0 as usize];
        discretize_ladder(&sys.a, &sys.b, &sys.bd, &sys.bc, h, levels)
            .iter()
            .map(|d| Self::of(plant, d))
            .collect()
    }

    /// The kernel layout of a discretisation of `plant`.
    fn of(plant: &Plant, d: &Discrete) -> Self {
        // discretize() orders the road columns per input [u0, du0, u1, du1], inputs front, rear,
        // which is the order of the Hermite vector.
        let block = |start: usize, len: usize, own: bool| {
            assert!(len <= LANES, "blocks fit the padded layout");
            assert!(
                !own || len.is_multiple_of(2),
                "filters are made of 2-state sections"
            );
            let mut f = BlockStep {
                from_mech: [[0.0; LANES]; MECH],
                from_road: [[0.0; LANES]; HERMITE],
                self_diag: [0.0; LANES],
                self_pair: [0.0; LANES],
                constant: [0.0; LANES],
            };
            for i in 0..len {
                let r = start + i;
                for c in 0..MECH {
                    f.from_mech[c][i] = d.phi[(r, c)];
                }
                if own {
                    // Entries outside the 2x2 sections are zeros up to the exponential's
                    // rounding (test `filter_transitions_are_block_diagonal`): dropped.
                    f.self_diag[i] = d.phi[(r, r)];
                    f.self_pair[i] = d.phi[(r, start + (i ^ 1))];
                }
                for j in 0..HERMITE {
                    f.from_road[j][i] = d.g[(r, j)];
                }
                f.constant[i] = d.gc[r];
            }
            f
        };
        let filters = std::array::from_fn(|b| {
            let f = &plant.filters[b];
            block(f.start, f.c.len(), true)
        });
        StepMatrices {
            mech: block(0, MECH, false),
            filters,
            isa: Isa::detect(),
        }
    }

    /// `out = phi x + g hermite + gc`, skipping the structurally zero blocks; every value of
    /// `out` is written, the padding with zeros.
    #[inline]
    pub fn apply(&self, x: &Padded, hermite: &[f64; HERMITE], out: &mut Padded) {
        #[cfg(target_arch = "x86_64")]
        match self.isa {
            // SAFETY: `isa` comes from `Isa::detect`, which saw these features on this CPU.
            Isa::Avx2 => unsafe { apply_avx2(self, x, hermite, out) },
            Isa::Portable => apply_body(self, x, hermite, out),
        }
        #[cfg(not(target_arch = "x86_64"))]
        apply_body(self, x, hermite, out);
    }

    /// The mechanical rows of [`StepMatrices::apply`] alone, with the same bits: enough to
    /// tell the contact mode at the end of a step.
    #[inline]
    pub fn apply_mech(&self, x: &Padded, hermite: &[f64; HERMITE]) -> [f64; LANES] {
        #[cfg(target_arch = "x86_64")]
        match self.isa {
            // SAFETY: `isa` comes from `Isa::detect`, which saw these features on this CPU.
            Isa::Avx2 => unsafe { mech_avx2(self, x, hermite) },
            Isa::Portable => mech_body(self, x, hermite),
        }
        #[cfg(not(target_arch = "x86_64"))]
        mech_body(self, x, hermite)
    }
}

/// [`apply_body`] compiled for 256-bit vectors.
///
/// # Safety
/// The CPU must support AVX2 and FMA.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
unsafe fn apply_avx2(m: &StepMatrices, x: &Padded, hermite: &[f64; HERMITE], out: &mut Padded) {
    apply_body(m, x, hermite, out)
}

/// [`mech_body`] compiled for 256-bit vectors.
///
/// # Safety
/// The CPU must support AVX2 and FMA.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
unsafe fn mech_avx2(m: &StepMatrices, x: &Padded, hermite: &[f64; HERMITE]) -> Column {
    mech_body(m, x, hermite)
}

#[inline(always)]
fn mech_body(m: &StepMatrices, x: &Padded, hermite: &[f64; HERMITE]) -> Column {
    let xm: &[f64; MECH] = x[..MECH].try_into().expect("mechanical state");
    block_rows(&m.mech, xm, None, hermite)
}

#[inline(always)]
fn apply_body(m: &StepMatrices, x: &Padded, hermite: &[f64; HERMITE], out: &mut Padded) {
    let xm: &[f64; MECH] = x[..MECH].try_into().expect("mechanical state");
    let (mech_out, filters_out) = out.split_at_mut(LANES);
    let mech_out: &mut Column = mech_out.try_into().expect("one block");
    *mech_out = mech_body(m, x, hermite);
    for (b, (f, dst)) in m
        .filters
        .iter()
        .zip(filters_out.chunks_exact_mut(LANES))
        .enumerate()
    {
        let start = block_start(b);
        let own: &Column = x[start..start + LANES].try_into().expect("one block");
        let dst: &mut Column = dst.try_into().expect("one block");
        *dst = block_rows(f, xm, Some(own), hermite);
    }
}

/// One block's new values, summed in three independent parts (mechanics with the constant,
/// the road, the block's own states) added at the end: short dependency chains.
#[inline(always)]
fn block_rows(
    f: &BlockStep,
    xm: &[f64; MECH],
    own: Option<&Column>,
    hermite: &[f64; HERMITE],
) -> Column {
    let mut from_mech = f.constant;
    let mut from_road = [0.0; LANES];
    for (col, &xc) in f.from_mech.iter().zip(xm) {
        axpy(&mut from_mech, col, xc);
    }
    for (col, &u) in f.from_road.iter().zip(hermite) {
        axpy(&mut from_road, col, u);
    }
    let mut sum = [0.0; LANES];
    if let Some(own) = own {
        // Each 2-state section: itself and its partner lane.
        let partner: Column = std::array::from_fn(|i| own[i ^ 1]);
        for (i, s) in sum.iter_mut().enumerate() {
            *s = f.self_diag[i].mul_add(own[i], f.self_pair[i] * partner[i]);
        }
    }
    for ((s, a), b) in sum.iter_mut().zip(&from_mech).zip(&from_road) {
        *s += a + b;
    }
    sum
}

/// `acc += col * x` with one rounding per element (a fused multiply-add, the same bits on every
/// CPU).
#[inline(always)]
fn axpy<const N: usize>(acc: &mut [f64; N], col: &[f64; N], x: f64) {
    for (a, c) in acc.iter_mut().zip(col) {
        *a = c.mul_add(x, *a);
    }
}

/// Steps of `k / PARTS` of the internal step (`k = 1..=PARTS`) have their own cache entries,
/// found in O(1): contact changes located within an internal step, and communication steps
/// of a half, a quarter... of it, with their bisections.
pub const PARTS: u32 = 256;

/// Resolution of step lengths, per internal step (see [`StepCache::get`]): 0.12 ns at 2 ms.
pub const TICKS: f64 = (1u64 << 24) as f64;

/// Lazily built step matrices of one instance: steps of whole parts of the internal step in
/// every contact mode, and other partial steps (communication points off the grid) in a small
/// cache.
#[derive(Clone, Debug)]
pub struct StepCache {
    /// `[mode * (PARTS + 1) + k]`: a step of `k / PARTS` of the internal step.
    parts: Vec<Option<Box<StepMatrices>>>,
    partial: Vec<(ContactMode, u64, Box<StepMatrices>)>,
    /// Index in `partial` of the last hit: a master with a fixed off-grid step asks for the
    /// same few lengths in turn.
    last_hit: usize,
}

/// Other partial steps remembered: the few lengths a master with a fixed off-grid step cycles
/// through, and their bisections.
const PARTIAL_CACHE: usize = 64;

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
                .take(4 * (PARTS as usize + 1))
                .collect(),
            partial: Vec::new(),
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
    #[inline]
    pub fn get(&mut self, plant: &Plant, mode: ContactMode, h: f64) -> &StepMatrices {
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
    /// first time one is needed in a mode ([`StepMatrices::ladder`]): a bisected step uses
    /// several, and so each of them always comes from the same computation.
    #[inline]
    pub fn part(&mut self, plant: &Plant, mode: ContactMode, k: u32) -> &StepMatrices {
        assert!(
            (1..=PARTS).contains(&k),
            "a whole number of parts of a step"
        );
        let row = mode.0 as usize * (PARTS as usize + 1);
        if self.parts[row + k as usize].is_none() {
            let step = plant.params.step;
            if k.is_power_of_two() {
                let levels = PARTS.trailing_zeros();
                let ladder = StepMatrices::ladder(plant, mode, step, levels);
                for (d, m) in (0..=levels).zip(ladder) {
                    self.parts[row + (PARTS >> d) as usize] = Some(Box::new(m));
                }
            } else {
                let h = k as f64 / PARTS as f64 * step;
                self.parts[row + k as usize] = Some(Box::new(StepMatrices::new(plant, mode, h)));
            }
        }
        self.parts[row + k as usize]
            .as_deref()
            .expect("computed above")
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
    fn partial(&mut self, plant: &Plant, mode: ContactMode, key: u64) -> &StepMatrices {
        let matches = |e: &(ContactMode, u64, Box<StepMatrices>)| e.0 == mode && e.1 == key;
        let hit = match self.partial.get(self.last_hit) {
            Some(e) if matches(e) => Some(self.last_hit),
            _ => self.partial.iter().position(matches),
        };
        let index = match hit {
            Some(i) => i,
            None => {
                let h = key as f64 / TICKS * plant.params.step;
                if self.partial.len() == PARTIAL_CACHE {
                    self.partial.remove(0);
                }
                let m = Box::new(StepMatrices::new(plant, mode, h));
                self.partial.push((mode, key, m));
                self.partial.len() - 1
            }
        };
        self.last_hit = index;
        &self.partial[index].2
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::Params;

    fn test_state(plant: &Plant) -> Padded {
        let x: Vec<f64> = (0..plant.states())
            .map(|i| (i as f64 * 0.731).sin() * 1e-2)
            .collect();
        pad(plant, &x)
    }

    const U: [f64; HERMITE] = [1e-3, -2e-2, 3e-3, 4e-2, -1e-3, 5e-3, 2e-3, -7e-3];

    /// Every vector build does the same fused multiply-adds in the same order: identical bits.
    #[test]
    fn wide_and_portable_kernels_agree_to_the_bit() {
        let plant = Plant::new(&Params::default());
        let m = StepMatrices::new(&plant, ContactMode::BOTH, 2e-3);
        let x = test_state(&plant);
        let mut portable = [1.0; PADDED];
        apply_body(&m, &x, &U, &mut portable);
        let bits = |v: &Padded| v.map(f64::to_bits);
        let isas = match Isa::detect() {
            Isa::Portable => vec![Isa::Portable],
            Isa::Avx2 => vec![Isa::Portable, Isa::Avx2],
        };
        for isa in isas {
            let wide = StepMatrices { isa, ..m.clone() };
            let mut out = [2.0; PADDED];
            wide.apply(&x, &U, &mut out);
            assert_eq!(bits(&portable), bits(&out), "{isa:?}");
        }
        let mech = m.apply_mech(&x, &U).map(f64::to_bits);
        assert_eq!(mech, bits(&portable)[..LANES], "mechanics alone");
        assert!(portable.iter().any(|v| *v != 0.0));
        assert_eq!(
            pad(&plant, &unpad(&plant, &portable)),
            portable,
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
            for mode in 0..4 {
                let sys = &plant.systems[mode];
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
        for mode in 0..4 {
            let mode = ContactMode(mode);
            let h = 1.3e-3;
            let m = StepMatrices::new(&plant, mode, h);
            let sys = &plant.systems[mode.0 as usize];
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
}
