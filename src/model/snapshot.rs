//! A little-endian byte encoding of the ride's dynamic state, for FMU state serialisation.
//! Everything derivable from the parameters (matrices, road table) is rebuilt, not stored.

/// Appends values to a byte buffer.
#[derive(Debug, Default)]
pub struct Encoder {
    /// The bytes written so far.
    pub bytes: Vec<u8>,
}

impl Encoder {
    /// Appends a byte.
    pub fn u8(&mut self, x: u8) {
        self.bytes.push(x);
    }
    /// Appends a u32.
    pub fn u32(&mut self, x: u32) {
        self.bytes.extend_from_slice(&x.to_le_bytes());
    }
    /// Appends a u64.
    pub fn u64(&mut self, x: u64) {
        self.bytes.extend_from_slice(&x.to_le_bytes());
    }
    /// Appends an f64, bit-exact.
    pub fn f64(&mut self, x: f64) {
        self.u64(x.to_bits());
    }
    /// Appends a length-prefixed slice of f64.
    pub fn f64s(&mut self, xs: &[f64]) {
        self.u64(xs.len() as u64);
        xs.iter().for_each(|&x| self.f64(x));
    }
}

/// Reads values back, refusing truncated input.
#[derive(Debug)]
pub struct Decoder<'a> {
    bytes: &'a [u8],
}

impl<'a> Decoder<'a> {
    /// A decoder over `bytes`.
    pub fn new(bytes: &'a [u8]) -> Self {
        Decoder { bytes }
    }
    fn take(&mut self, n: usize) -> Result<&'a [u8], String> {
        if self.bytes.len() < n {
            return Err("FMU state is truncated".into());
        }
        let (head, rest) = self.bytes.split_at(n);
        self.bytes = rest;
        Ok(head)
    }
    /// Reads a byte.
    pub fn u8(&mut self) -> Result<u8, String> {
        Ok(self.take(1)?[0])
    }
    /// Reads a u32.
    pub fn u32(&mut self) -> Result<u32, String> {
        Ok(u32::from_le_bytes(
            self.take(4)?.try_into().expect("4 bytes"),
        ))
    }
    /// Reads a u64.
    pub fn u64(&mut self) -> Result<u64, String> {
        Ok(u64::from_le_bytes(
            self.take(8)?.try_into().expect("8 bytes"),
        ))
    }
    /// Reads an f64.
    pub fn f64(&mut self) -> Result<f64, String> {
        Ok(f64::from_bits(self.u64()?))
    }
    /// Reads a length-prefixed slice of f64 of at most `max` elements.
    pub fn f64s(&mut self, max: usize) -> Result<Vec<f64>, String> {
        let n = self.u64()? as usize;
        if n > max || n > self.bytes.len() / 8 {
            return Err(format!("FMU state holds an implausible array length {n}"));
        }
        (0..n).map(|_| self.f64()).collect()
    }
    /// True when every byte was consumed.
    pub fn is_empty(&self) -> bool {
        self.bytes.is_empty()
    }
}
