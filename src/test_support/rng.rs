//! The tests' random numbers: xorshift64* (Vigna 2016), seeded, the same sequence on every
//! platform. No crate paths here: `tests/` includes this file too (`#[path]`).

/// A seeded xorshift64* generator. The seed must not be 0.
#[derive(Clone, Debug)]
pub struct Rng(pub u64);

#[allow(dead_code)] // each test crate uses a part
impl Rng {
    /// The next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_f491_4f6c_dd1d)
    }
    /// Uniform in [0, 1).
    pub fn next(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }
    /// Uniform in [lo, hi).
    pub fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.next()
    }
    /// −1 or +1, equally likely.
    pub fn sign(&mut self) -> f64 {
        if self.next() < 0.5 { -1.0 } else { 1.0 }
    }
    /// One of 0..n, equally likely (n > 0).
    pub fn pick(&mut self, n: u64) -> u64 {
        self.next_u64() % n
    }
    /// Three values uniform in [−m, m).
    pub fn vec3(&mut self, m: f64) -> [f64; 3] {
        [
            self.uniform(-m, m),
            self.uniform(-m, m),
            self.uniform(-m, m),
        ]
    }
}
