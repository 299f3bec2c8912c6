//! Decoding of fuzzer bytes into lengths, buffers and doubles, and the checks
//! every target makes: a known status that is not a caught panic, never a
//! pointer status (the buffers are valid and distinct), and outputs
//! untouched (bit for bit) on every error.
use respect::ffi::respect_status;

/// A canary bit pattern no kernel computes (a NaN with a payload).
pub const CANARY: u64 = 0x7ff8_dead_beef_0001;

/// Reads the fuzzer's bytes; past the end everything reads as zero.
pub struct Bytes<'a>(pub &'a [u8]);

impl Bytes<'_> {
    pub fn u8(&mut self) -> u8 {
        match self.0.split_first() {
            Some((b, rest)) => {
                self.0 = rest;
                *b
            }
            None => 0,
        }
    }
    pub fn u64(&mut self) -> u64 {
        (0..8).fold(0u64, |a, _| (a << 8) | self.u8() as u64)
    }
    /// A length in 0..=max.
    pub fn len(&mut self, max: usize) -> usize {
        self.u8() as usize % (max + 1)
    }
    pub fn i32(&mut self) -> i32 {
        match self.u8() % 4 {
            0 => self.u64() as i32,
            _ => (self.u8() % 6) as i32 - 1,
        }
    }
    /// Any bit pattern (1 in 4), an awkward value, or a moderate number.
    pub fn f64(&mut self) -> f64 {
        const AWKWARD: [f64; 12] = [
            0.0,
            -0.0,
            1.0,
            -1.0,
            f64::NAN,
            f64::INFINITY,
            f64::NEG_INFINITY,
            5e-324,
            2.2250738585072014e-308,
            1e308,
            -1e308,
            0.5,
        ];
        match self.u8() % 8 {
            0 | 1 => f64::from_bits(self.u64()),
            2 => AWKWARD[self.u8() as usize % AWKWARD.len()],
            3 => (self.u8() as f64 - 128.0) * 16.0,
            _ => self.u8() as f64 / 64.0,
        }
    }
    pub fn vec(&mut self, n: usize) -> Vec<f64> {
        (0..n).map(|_| self.f64()).collect()
    }
    /// An increasing grid (when the fuzzer says so), else arbitrary values.
    pub fn grid(&mut self, n: usize) -> Vec<f64> {
        if self.u8().is_multiple_of(4) {
            return self.vec(n);
        }
        let mut x = self.u8() as f64 / 32.0 - 6.0;
        (0..n)
            .map(|_| {
                x += self.u8() as f64 / 64.0;
                10f64.powf(x)
            })
            .collect()
    }
}

/// A canary-filled output buffer.
pub fn out(n: usize) -> Vec<f64> {
    vec![f64::from_bits(CANARY); n]
}

pub fn untouched(v: &[f64]) -> bool {
    v.iter().all(|x| x.to_bits() == CANARY)
}

/// The status checks of every call; `outs` are the canary-filled outputs.
pub fn check(name: &str, st: respect_status, outs: &[&[f64]]) {
    use respect_status::*;
    assert!(
        !matches!(
            st,
            RESPECT_ERR_PANIC
                | RESPECT_ERR_NULL_POINTER
                | RESPECT_ERR_MISALIGNED
                | RESPECT_ERR_OVERLAP
        ),
        "{name}: status {st:?} with valid, distinct buffers"
    );
    if st != RESPECT_OK {
        for (i, o) in outs.iter().enumerate() {
            assert!(untouched(o), "{name}: output {i} written on error {st:?}");
        }
    }
}

/// A status that must be an error when an input that every entry point
/// validates is not finite.
pub fn check_nonfinite(name: &str, st: respect_status, inputs: &[&[f64]]) {
    if inputs.iter().any(|v| v.iter().any(|x| !x.is_finite())) {
        assert_ne!(
            st,
            respect_status::RESPECT_OK,
            "{name}: OK with a non-finite input"
        );
    }
}
