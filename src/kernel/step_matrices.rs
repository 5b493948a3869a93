//! The discretised step `x(h) = phi x(0) + g u + gc` of a block lower triangular system, in a
//! fixed column-major layout for the hot loop.
//!
//! The state is split into a leading block (the mechanics, which evolve on their own) and `B`
//! further blocks (the weighting filters), each of which sees the leading block and itself.
//! The kernel works on a padded state in which every block fills [`LANES`] values (zeros after
//! its real states), so every inner loop is a fixed-length `axpy` on whole vectors and every
//! block is read and written in one piece. Where the blocks sit in an unpadded state is the
//! caller's business: it hands over each block's rows by a function of (row, column).

use super::{Isa, Lanes, LANES};

/// One block's rows of the transition: from the leading block, from the inputs, from itself
/// (zero for the leading block, which `from_lead` covers), and the constant.
///
/// A trailing block is realised in parallel form (2-state sections), so its own part of the
/// transition is block diagonal with 2x2 blocks: lane `i` sees itself (`self_diag`) and its
/// section partner `i ^ 1` (`self_pair`) only.
#[derive(Clone, Debug)]
#[repr(align(64))]
struct BlockStep<const M: usize, const U: usize, const N: usize = LANES> {
    from_lead: [[f64; N]; M],
    from_input: [[f64; N]; U],
    self_diag: [f64; N],
    self_pair: [f64; N],
    constant: [f64; N],
}

impl<const M: usize, const U: usize, const N: usize> BlockStep<M, U, N> {
    /// The rows `rows` of a dense discretisation at lanes `at..at + rows.len` (the others
    /// left as they are); `own`: with the block's own 2x2 sections.
    fn fill(&mut self, d: &impl Dense, rows: Rows, at: usize, own: bool) {
        assert!(at + rows.len <= N, "blocks fit the layout");
        assert!(
            !own || (rows.len.is_multiple_of(2) && at.is_multiple_of(2)),
            "trailing blocks are made of 2-state sections"
        );
        for i in 0..rows.len {
            let (r, lane) = (rows.start + i, at + i);
            for c in 0..M {
                self.from_lead[c][lane] = d.phi(r, c);
            }
            if own {
                self.self_diag[lane] = d.phi(r, r);
                self.self_pair[lane] = d.phi(r, rows.start + (i ^ 1));
            }
            for j in 0..U {
                self.from_input[j][lane] = d.g(r, j);
            }
            self.constant[lane] = d.gc(r);
        }
    }

    fn zero() -> Self {
        BlockStep {
            from_lead: [[0.0; N]; M],
            from_input: [[0.0; N]; U],
            self_diag: [0.0; N],
            self_pair: [0.0; N],
            constant: [0.0; N],
        }
    }
}

/// Where a block's rows are in the caller's dense matrices: first row and number of rows.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Rows {
    /// First row (and, for a trailing block, first column) of the block.
    pub start: usize,
    /// Rows in the block, at most [`LANES`].
    pub len: usize,
}

/// A dense discretisation handed to [`StepMatrices::new`]: `phi(r, c)`, `g(r, j)`, `gc(r)`.
pub trait Dense {
    /// Transition matrix entry.
    fn phi(&self, r: usize, c: usize) -> f64;
    /// Input matrix entry.
    fn g(&self, r: usize, j: usize) -> f64;
    /// Constant forcing entry.
    fn gc(&self, r: usize) -> f64;
}

/// `x(h) = phi x(0) + g u + gc` over a padded state of `P = LANES * (1 + B)` values: a
/// leading block of `M` states, `U` inputs, `B` trailing blocks.
#[derive(Clone, Debug)]
pub struct StepMatrices<const M: usize, const U: usize, const B: usize, const P: usize> {
    lead: BlockStep<M, U>,
    blocks: [BlockStep<M, U>; B],
    isa: Isa,
}

impl<const M: usize, const U: usize, const B: usize, const P: usize> StepMatrices<M, U, B, P> {
    const LAYOUT: () = assert!(P == LANES * (1 + B) && M <= LANES, "padded layout");

    /// The kernel layout of a dense discretisation whose leading block is rows `0..M` and
    /// whose trailing blocks are `blocks`; entries of a trailing block's own rows outside its
    /// 2x2 sections are dropped (they must be zeros up to rounding).
    pub fn new(d: &impl Dense, blocks: &[Rows; B]) -> Self {
        Self::with_outputs(d, Rows { start: 0, len: 0 }, blocks)
    }

    /// [`StepMatrices::new`] with the rows `outputs` of `d` as outputs of the step in the
    /// leading block's lanes after its `M` states (which no state reads).
    pub fn with_outputs(d: &impl Dense, outputs: Rows, blocks: &[Rows; B]) -> Self {
        let () = Self::LAYOUT;
        let block = |rows: Rows, own: bool| {
            let mut f = BlockStep::zero();
            f.fill(d, rows, 0, own);
            f
        };
        let mut lead = block(Rows { start: 0, len: M }, false);
        lead.fill(d, outputs, M, false);
        StepMatrices {
            lead,
            blocks: blocks.map(|rows| block(rows, true)),
            isa: Isa::detect(),
        }
    }

    /// The same matrices applied with the vector instructions of `isa` (which the CPU must
    /// have: see [`Isa::is_available`]).
    pub fn with_isa(mut self, isa: Isa) -> Self {
        assert!(isa.is_available(), "{isa:?} is not available");
        self.isa = isa;
        self
    }

    /// `out = phi x + g u + gc`, skipping the structurally zero blocks; every value of `out`
    /// is written, the padding with zeros. A dispatch only, so that it inlines into the step
    /// driver whatever else the driver does.
    #[inline(always)]
    pub fn apply(&self, x: &[f64; P], u: &[f64; U], out: &mut [f64; P]) {
        #[cfg(target_arch = "x86_64")]
        match self.isa {
            // SAFETY: `isa` is `Isa::detect()` or was checked by `with_isa`: the CPU has
            // AVX2 and FMA.
            Isa::Avx2 => unsafe { apply_avx2(self, x, u, out) },
            Isa::Portable => apply_portable(self, x, u, out),
        }
        #[cfg(not(target_arch = "x86_64"))]
        apply_body(self, x, u, out);
    }

    /// [`StepMatrices::apply`], and `packed` applied to the leading block of `x` as
    /// [`PackedBlocks::apply`] does (`packed_x` to `packed_out`, returning the outputs of
    /// `packed_x`), in one go: each gives the same bits as alone, and the inputs are loaded
    /// once for both.
    #[inline(always)]
    pub fn apply_with<const T: usize, const W: usize>(
        &self,
        packed: &PackedBlocks<M, U, T, W>,
        x: &[f64; P],
        u: &[f64; U],
        out: &mut [f64; P],
        packed_x: &[f64; T],
        packed_out: &mut [f64; T],
    ) -> [f64; W] {
        #[cfg(target_arch = "x86_64")]
        match self.isa {
            // SAFETY: as in `apply` (every build of `packed` gives the same bits).
            Isa::Avx2 => unsafe { apply_with_avx2(self, packed, x, u, out, packed_x, packed_out) },
            Isa::Portable => {
                apply_portable(self, x, u, out);
                let xm: &[f64; M] = x[..M].try_into().expect("leading block");
                packed_portable(packed, xm, packed_x, u, packed_out)
            }
        }
        #[cfg(not(target_arch = "x86_64"))]
        {
            apply_body(self, x, u, out);
            let xm: &[f64; M] = x[..M].try_into().expect("leading block");
            packed_portable(packed, xm, packed_x, u, packed_out)
        }
    }

    /// The trailing blocks' rows of [`StepMatrices::apply`] alone, with the same bits: for a
    /// chain driven by a leading block computed elsewhere. The leading block of `out` is left
    /// as it is.
    #[inline]
    pub fn apply_blocks(&self, x: &[f64; P], u: &[f64; U], out: &mut [f64; P]) {
        #[cfg(target_arch = "x86_64")]
        match self.isa {
            // SAFETY: as in `apply`.
            Isa::Avx2 => unsafe { blocks_avx2(self, x, u, out) },
            Isa::Portable => blocks_body(self, x, u, out),
        }
        #[cfg(not(target_arch = "x86_64"))]
        blocks_body(self, x, u, out);
    }

    /// The leading block's rows of [`StepMatrices::apply`] alone, with the same bits.
    #[inline(always)]
    pub fn apply_lead(&self, x: &[f64; P], u: &[f64; U]) -> Lanes {
        #[cfg(target_arch = "x86_64")]
        match self.isa {
            // SAFETY: as in `apply`.
            Isa::Avx2 => unsafe { lead_avx2(self, x, u) },
            Isa::Portable => lead_portable(self, x, u),
        }
        #[cfg(not(target_arch = "x86_64"))]
        lead_body(self, x, u)
    }
}

/// [`apply_body`] compiled for 256-bit vectors.
///
/// # Safety
/// The CPU must support AVX2 and FMA.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
unsafe fn apply_avx2<const M: usize, const U: usize, const B: usize, const P: usize>(
    m: &StepMatrices<M, U, B, P>,
    x: &[f64; P],
    u: &[f64; U],
    out: &mut [f64; P],
) {
    apply_body(m, x, u, out)
}

/// [`StepMatrices::apply_with`] compiled for 256-bit vectors.
///
/// # Safety
/// The CPU must support AVX2 and FMA.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
unsafe fn apply_with_avx2<
    const M: usize,
    const U: usize,
    const B: usize,
    const P: usize,
    const T: usize,
    const W: usize,
>(
    m: &StepMatrices<M, U, B, P>,
    packed: &PackedBlocks<M, U, T, W>,
    x: &[f64; P],
    u: &[f64; U],
    out: &mut [f64; P],
    packed_x: &[f64; T],
    packed_out: &mut [f64; T],
) -> [f64; W] {
    apply_body(m, x, u, out);
    let xm: &[f64; M] = x[..M].try_into().expect("leading block");
    // SAFETY: as this function's.
    unsafe { packed_avx2(packed, xm, packed_x, u, packed_out) }
}

/// [`lead_body`] compiled for 256-bit vectors.
///
/// # Safety
/// The CPU must support AVX2 and FMA.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
unsafe fn lead_avx2<const M: usize, const U: usize, const B: usize, const P: usize>(
    m: &StepMatrices<M, U, B, P>,
    x: &[f64; P],
    u: &[f64; U],
) -> Lanes {
    lead_body(m, x, u)
}

/// [`blocks_body`] compiled for 256-bit vectors.
///
/// # Safety
/// The CPU must support AVX2 and FMA.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
unsafe fn blocks_avx2<const M: usize, const U: usize, const B: usize, const P: usize>(
    m: &StepMatrices<M, U, B, P>,
    x: &[f64; P],
    u: &[f64; U],
    out: &mut [f64; P],
) {
    blocks_body(m, x, u, out)
}

/// The portable build of [`StepMatrices::apply`], out of line like the vector builds.
#[inline(never)]
fn apply_portable<const M: usize, const U: usize, const B: usize, const P: usize>(
    m: &StepMatrices<M, U, B, P>,
    x: &[f64; P],
    u: &[f64; U],
    out: &mut [f64; P],
) {
    apply_body(m, x, u, out)
}

/// The portable build of [`StepMatrices::apply_lead`].
#[inline(never)]
fn lead_portable<const M: usize, const U: usize, const B: usize, const P: usize>(
    m: &StepMatrices<M, U, B, P>,
    x: &[f64; P],
    u: &[f64; U],
) -> Lanes {
    lead_body(m, x, u)
}

#[inline(always)]
fn lead_body<const M: usize, const U: usize, const B: usize, const P: usize>(
    m: &StepMatrices<M, U, B, P>,
    x: &[f64; P],
    u: &[f64; U],
) -> Lanes {
    let xm: &[f64; M] = x[..M].try_into().expect("leading block");
    block_rows(&m.lead, xm, None, u)
}

#[inline(always)]
fn apply_body<const M: usize, const U: usize, const B: usize, const P: usize>(
    m: &StepMatrices<M, U, B, P>,
    x: &[f64; P],
    u: &[f64; U],
    out: &mut [f64; P],
) {
    let lead_out: &mut Lanes = (&mut out[..LANES]).try_into().expect("one block");
    *lead_out = lead_body(m, x, u);
    blocks_body(m, x, u, out);
}

#[inline(always)]
fn blocks_body<const M: usize, const U: usize, const B: usize, const P: usize>(
    m: &StepMatrices<M, U, B, P>,
    x: &[f64; P],
    u: &[f64; U],
    out: &mut [f64; P],
) {
    let xm: &[f64; M] = x[..M].try_into().expect("leading block");
    let blocks_out = &mut out[LANES..];
    for (b, (f, dst)) in m
        .blocks
        .iter()
        .zip(blocks_out.chunks_exact_mut(LANES))
        .enumerate()
    {
        let start = LANES * (1 + b);
        let own: &Lanes = x[start..start + LANES].try_into().expect("one block");
        let dst: &mut Lanes = dst.try_into().expect("one block");
        *dst = block_rows(f, xm, Some(own), u);
    }
}

/// One block's new values, summed in three independent parts (leading block with the
/// constant, the inputs, the block's own states) added at the end: short dependency chains.
#[inline(always)]
fn block_rows<const M: usize, const U: usize, const N: usize>(
    f: &BlockStep<M, U, N>,
    xm: &[f64; M],
    own: Option<&[f64; N]>,
    u: &[f64; U],
) -> [f64; N] {
    let mut from_lead = f.constant;
    let mut from_input = [0.0; N];
    for (col, &xc) in f.from_lead.iter().zip(xm) {
        axpy(&mut from_lead, col, xc);
    }
    for (col, &uj) in f.from_input.iter().zip(u) {
        axpy(&mut from_input, col, uj);
    }
    let mut sum = [0.0; N];
    if let Some(own) = own {
        // Each 2-state section: itself and its partner lane.
        let partner: [f64; N] = std::array::from_fn(|i| own[i ^ 1]);
        for (i, s) in sum.iter_mut().enumerate() {
            *s = f.self_diag[i].mul_add(own[i], f.self_pair[i] * partner[i]);
        }
    }
    for ((s, a), b) in sum.iter_mut().zip(&from_lead).zip(&from_input) {
        *s += a + b;
    }
    sum
}

/// The trailing blocks of a block lower triangular step packed side by side, without padding:
/// `T` lanes holding the blocks' rows one after the other (each block a whole number of 2-state
/// sections), and `W` linear outputs of the state a step starts from
/// ([`super::weighted::PackedOutputs`]'s sums: ready early, off the step's long path). For a
/// chain driven by a leading block computed elsewhere, whose blocks would fill few of the
/// [`LANES`] of a padded layout: it touches fewer vectors, and sums each lane in one
/// chain of fused multiply-adds (fewer registers; the same bits in every build).
#[derive(Clone, Debug)]
pub struct PackedBlocks<const M: usize, const U: usize, const T: usize, const W: usize> {
    rows: BlockStep<M, U, T>,
    outputs: [[f64; T]; W],
    isa: Isa,
}

impl<const M: usize, const U: usize, const T: usize, const W: usize> PackedBlocks<M, U, T, W> {
    const LAYOUT: () = assert!(T.is_multiple_of(4), "whole 256-bit vectors");

    /// The packed layout of the trailing blocks `blocks` of a dense discretisation, in that
    /// order from lane 0 (lanes after the last block stay zero), with the outputs `outputs`.
    pub fn new(
        d: &impl Dense,
        blocks: &[Rows],
        outputs: &super::weighted::PackedOutputs<W, T>,
    ) -> Self {
        let () = Self::LAYOUT;
        let mut rows = BlockStep::zero();
        let mut at = 0;
        for b in blocks {
            rows.fill(d, *b, at, true);
            at += b.len;
        }
        PackedBlocks {
            rows,
            outputs: *outputs.weights(),
            isa: Isa::detect(),
        }
    }

    /// The same matrices applied with the vector instructions of `isa` (which the CPU must
    /// have: see [`Isa::is_available`]).
    pub fn with_isa(mut self, isa: Isa) -> Self {
        assert!(isa.is_available(), "{isa:?} is not available");
        self.isa = isa;
        self
    }

    /// The blocks' new values `out` from the leading block `xm`, their own values `own` and
    /// the inputs `u`; returns the outputs of `own`.
    #[inline(always)]
    pub fn apply(
        &self,
        xm: &[f64; M],
        own: &[f64; T],
        u: &[f64; U],
        out: &mut [f64; T],
    ) -> [f64; W] {
        #[cfg(target_arch = "x86_64")]
        match self.isa {
            // SAFETY: `isa` is `Isa::detect()` or was checked by `with_isa`: the CPU has
            // AVX2 and FMA.
            Isa::Avx2 => unsafe { packed_of_avx2(self, xm, own, u, out) },
            Isa::Portable => packed_portable(self, xm, own, u, out),
        }
        #[cfg(not(target_arch = "x86_64"))]
        packed_portable(self, xm, own, u, out)
    }
}

/// [`packed_avx2`] out of line.
///
/// # Safety
/// The CPU must support AVX2 and FMA.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
unsafe fn packed_of_avx2<const M: usize, const U: usize, const T: usize, const W: usize>(
    p: &PackedBlocks<M, U, T, W>,
    xm: &[f64; M],
    own: &[f64; T],
    u: &[f64; U],
    out: &mut [f64; T],
) -> [f64; W] {
    // SAFETY: as this function's.
    unsafe { packed_avx2(p, xm, own, u, out) }
}

/// [`PackedBlocks::apply`] compiled for 256-bit vectors.
///
/// # Safety
/// The CPU must support AVX2 and FMA.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
#[inline]
unsafe fn packed_avx2<const M: usize, const U: usize, const T: usize, const W: usize>(
    p: &PackedBlocks<M, U, T, W>,
    xm: &[f64; M],
    own: &[f64; T],
    u: &[f64; U],
    out: &mut [f64; T],
) -> [f64; W] {
    // SAFETY: as this function's.
    let y = unsafe { super::weighted::packed_avx2(&p.outputs, own) };
    *out = packed_rows(p, xm, own, u);
    y
}

/// The portable build of [`PackedBlocks::apply`].
#[inline(never)]
fn packed_portable<const M: usize, const U: usize, const T: usize, const W: usize>(
    p: &PackedBlocks<M, U, T, W>,
    xm: &[f64; M],
    own: &[f64; T],
    u: &[f64; U],
    out: &mut [f64; T],
) -> [f64; W] {
    let y = super::weighted::packed_body(&p.outputs, own);
    *out = packed_rows(p, xm, own, u);
    y
}

#[inline(always)]
fn packed_rows<const M: usize, const U: usize, const T: usize, const W: usize>(
    p: &PackedBlocks<M, U, T, W>,
    xm: &[f64; M],
    own: &[f64; T],
    u: &[f64; U],
) -> [f64; T] {
    // One sum per lane: the constant, the leading block, the inputs, then the lane's own
    // section (the last two on the path from one step to the next).
    let f = &p.rows;
    let mut sum = f.constant;
    for (col, &xc) in f.from_lead.iter().zip(xm) {
        axpy(&mut sum, col, xc);
    }
    for (col, &uj) in f.from_input.iter().zip(u) {
        axpy(&mut sum, col, uj);
    }
    let partner: [f64; T] = std::array::from_fn(|i| own[i ^ 1]);
    for (i, s) in sum.iter_mut().enumerate() {
        *s = f.self_pair[i].mul_add(partner[i], f.self_diag[i].mul_add(own[i], *s));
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

#[cfg(test)]
mod tests {
    use super::*;

    const M: usize = 6;
    const U: usize = 8;
    const B: usize = 3;
    const P: usize = LANES * (1 + B);
    const BLOCKS: [Rows; B] = [
        Rows { start: 6, len: 8 },
        Rows { start: 14, len: 6 },
        Rows { start: 20, len: 4 },
    ];

    /// A block lower triangular discretisation with arbitrary entries where the kernel reads
    /// them.
    struct Synthetic;
    impl Dense for Synthetic {
        fn phi(&self, r: usize, c: usize) -> f64 {
            ((r * 31 + c * 17) as f64 * 0.377).sin()
        }
        fn g(&self, r: usize, j: usize) -> f64 {
            ((r * 13 + j * 7) as f64 * 0.911).cos() * 1e-2
        }
        fn gc(&self, r: usize) -> f64 {
            (r as f64 * 0.13).sin() * 1e-3
        }
    }

    fn padded_state() -> [f64; P] {
        let mut x = [0.0; P];
        x[..M].copy_from_slice(&std::array::from_fn::<f64, M, _>(|i| (i as f64).cos()));
        for (b, rows) in BLOCKS.iter().enumerate() {
            for i in 0..rows.len {
                x[LANES * (1 + b) + i] = ((b * 8 + i) as f64 * 0.731).sin();
            }
        }
        x
    }

    const INPUT: [f64; U] = [1e-3, -2e-2, 3e-3, 4e-2, -1e-3, 5e-3, 2e-3, -7e-3];

    /// Every vector build does the same fused multiply-adds in the same order: identical bits,
    /// the leading block alone included, and zeros in the padding.
    #[test]
    fn wide_and_portable_kernels_agree_to_the_bit() {
        let m = StepMatrices::<M, U, B, P>::new(&Synthetic, &BLOCKS);
        let x = padded_state();
        let mut portable = [1.0; P];
        apply_body(&m, &x, &INPUT, &mut portable);
        let bits = |v: &[f64; P]| v.map(f64::to_bits);
        for isa in Isa::ALL.into_iter().filter(|i| i.is_available()) {
            let wide = m.clone().with_isa(isa);
            let mut out = [2.0; P];
            wide.apply(&x, &INPUT, &mut out);
            assert_eq!(bits(&portable), bits(&out), "{isa:?}");
            let lead = wide.apply_lead(&x, &INPUT).map(f64::to_bits);
            assert_eq!(
                lead,
                bits(&portable)[..LANES],
                "leading block alone, {isa:?}"
            );
            let mut blocks = [3.0; P];
            wide.apply_blocks(&x, &INPUT, &mut blocks);
            assert_eq!(
                bits(&blocks)[LANES..],
                bits(&portable)[LANES..],
                "blocks, {isa:?}"
            );
            assert!(blocks[..LANES].iter().all(|v| *v == 3.0), "lead left alone");
        }
        assert!(portable.iter().any(|v| *v != 0.0));
        let padding = (0..=B).flat_map(|b| {
            let len = if b == 0 { M } else { BLOCKS[b - 1].len };
            (LANES * b + len)..(LANES * (b + 1))
        });
        for i in padding {
            assert_eq!(portable[i].to_bits(), 0, "padding value {i} stays zero");
        }
    }

    /// The kernel computes the dense product, with each trailing block's own part reduced
    /// to its 2x2 sections.
    #[test]
    fn kernel_matches_the_dense_product_it_was_given() {
        let m = StepMatrices::<M, U, B, P>::new(&Synthetic, &BLOCKS);
        let x = padded_state();
        let mut out = [0.0; P];
        m.apply(&x, &INPUT, &mut out);
        let d = Synthetic;
        let row = |r: usize, own: Option<Rows>| {
            let mut sum: f64 = (0..M).map(|c| d.phi(r, c) * x[c]).sum::<f64>()
                + (0..U).map(|j| d.g(r, j) * INPUT[j]).sum::<f64>()
                + d.gc(r);
            if let Some((b, rows)) = own.map(|o| (BLOCKS.iter().position(|q| *q == o), o)) {
                let i = r - rows.start;
                let at = |k: usize| x[LANES * (1 + b.unwrap()) + k];
                sum += d.phi(r, r) * at(i) + d.phi(r, rows.start + (i ^ 1)) * at(i ^ 1);
            }
            sum
        };
        for (r, got) in out[..M].iter().enumerate() {
            assert!((got - row(r, None)).abs() <= 1e-12, "leading row {r}");
        }
        for (b, rows) in BLOCKS.iter().enumerate() {
            for i in 0..rows.len {
                let got = out[LANES * (1 + b) + i];
                let want = row(rows.start + i, Some(*rows));
                assert!(
                    (got - want).abs() <= 1e-12,
                    "block {b} row {i}: {got} vs {want}"
                );
            }
        }
    }
}
