//! Four affine outputs of a short input vector, by columns (one 256-bit vector each): the
//! contact forces and their rates that the contact screen looks at on every piece.

use super::Isa;

/// Four outputs `y = sum_j cols[j] x[j]` of `N` inputs (an input fixed at one carries a
/// constant), multiplied and added without fusing, so every build gives the same bits.
#[derive(Clone, Debug)]
pub struct Affine4<const N: usize> {
    cols: [[f64; 4]; N],
    isa: Isa,
}

impl<const N: usize> Affine4<N> {
    /// The map of the columns `cols`, for this CPU's vectors.
    pub fn new(cols: [[f64; 4]; N]) -> Self {
        Affine4 {
            cols,
            isa: Isa::detect(),
        }
    }

    /// The outputs at `x`.
    #[inline(always)]
    pub fn of(&self, x: &[f64; N]) -> [f64; 4] {
        #[cfg(target_arch = "x86_64")]
        match self.isa {
            // SAFETY: `isa` is `Isa::detect()`: the CPU has AVX2 and FMA.
            Isa::Avx2 => unsafe { of_avx2(&self.cols, x) },
            Isa::Portable => of_body(&self.cols, x),
        }
        #[cfg(not(target_arch = "x86_64"))]
        of_body(&self.cols, x)
    }
}

#[inline(always)]
fn of_body<const N: usize>(cols: &[[f64; 4]; N], x: &[f64; N]) -> [f64; 4] {
    let mut y = [0.0; 4];
    for (col, &x) in cols.iter().zip(x) {
        for (y, c) in y.iter_mut().zip(col) {
            *y += c * x;
        }
    }
    y
}

/// [`of_body`] compiled for 256-bit vectors.
///
/// # Safety
/// The CPU must support AVX2 and FMA.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
unsafe fn of_avx2<const N: usize>(cols: &[[f64; 4]; N], x: &[f64; N]) -> [f64; 4] {
    of_body(cols, x)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_build_gives_the_same_bits() {
        let cols: [[f64; 4]; 5] =
            std::array::from_fn(|j| std::array::from_fn(|i| ((i * 5 + j) as f64 * 0.37).sin()));
        let x = [0.1, -2.3, 1e-3, 7.0, 1.0];
        let portable = of_body(&cols, &x);
        let expected: [f64; 4] = std::array::from_fn(|i| {
            let mut y = 0.0;
            for j in 0..5 {
                y += cols[j][i] * x[j];
            }
            y
        });
        assert_eq!(portable, expected);
        assert_eq!(Affine4::new(cols).of(&x), portable, "{:?}", Isa::detect());
    }
}
