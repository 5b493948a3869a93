//! Reads fuzz input as typed values; past the end every read is zero, so any input is valid.

/// Values the FMU must cope with, picked often so that the fuzzer meets them early.
const EDGES: [f64; 12] = [
    0.0,
    -0.0,
    1.0,
    -1.0,
    f64::NAN,
    f64::INFINITY,
    f64::NEG_INFINITY,
    f64::MAX,
    f64::MIN_POSITIVE,
    1e-300,
    0.01,
    1e12,
];

pub struct Input<'a> {
    bytes: &'a [u8],
}

impl<'a> Input<'a> {
    pub fn new(bytes: &'a [u8]) -> Self {
        Input { bytes }
    }
    pub fn is_empty(&self) -> bool {
        self.bytes.is_empty()
    }
    pub fn u8(&mut self) -> u8 {
        let (first, rest) = self.bytes.split_first().unwrap_or((&0, &[]));
        self.bytes = rest;
        *first
    }
    pub fn bytes<const N: usize>(&mut self) -> [u8; N] {
        std::array::from_fn(|_| self.u8())
    }
    pub fn u32(&mut self) -> u32 {
        u32::from_le_bytes(self.bytes())
    }
    pub fn i32(&mut self) -> i32 {
        i32::from_le_bytes(self.bytes())
    }
    pub fn bool(&mut self) -> bool {
        self.u8() & 1 == 1
    }
    /// An edge value for small selectors, else raw bits.
    pub fn f64(&mut self) -> f64 {
        let pick = self.u8() as usize;
        match EDGES.get(pick) {
            Some(&x) => x,
            None if pick < 128 => (pick as f64 - 64.0) * 0.25,
            None => f64::from_bits(u64::from_le_bytes(self.bytes())),
        }
    }
    /// A value in `0..n`.
    pub fn below(&mut self, n: usize) -> usize {
        self.u8() as usize % n
    }
}
