//! A small, seeded, platform-independent pseudo-random generator (SplitMix64) and Box–Muller
//! normal deviates, for the noise models of this crate.
//!
//! The sequence depends only on the seed: the same seed gives the same numbers on every machine
//! (integer arithmetic, and `libm` for the transcendental functions of Box–Muller).

use core::f64::consts::TAU;
use tethys_core::math;

/// The SplitMix64 generator (Steele, Lea and Flood, 2014; the seeding generator of the xoshiro
/// family). 64 bits of state, period 2^64, good enough for noise models, not for cryptography.
///
/// ```
/// use tethys_sim::SplitMix64;
/// let mut a = SplitMix64::new(42);
/// let mut b = SplitMix64::new(42);
/// assert_eq!(a.next_u64(), b.next_u64());
/// let u = a.next_f64();
/// assert!((0.0..1.0).contains(&u));
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct SplitMix64 {
    state: u64,
}

impl SplitMix64 {
    /// A generator started from `seed`.
    #[must_use]
    pub const fn new(seed: u64) -> Self {
        Self { state: seed }
    }

    /// The next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        self.state = self.state.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.state;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// A uniform deviate in `[0, 1)`, with 53 random bits.
    #[allow(clippy::cast_precision_loss)] // a 53-bit integer is exact in f64
    pub fn next_f64(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 * (1.0 / 9_007_199_254_740_992.0)
    }

    /// Two independent standard normal deviates, by the Box–Muller transform.
    pub fn next_normal_pair(&mut self) -> (f64, f64) {
        // u1 in (0, 1], so ln(u1) is finite.
        let u1 = 1.0 - self.next_f64();
        let u2 = self.next_f64();
        let r = math::sqrt(-2.0 * libm::log(u1));
        let (s, c) = math::sin_cos(TAU * u2);
        (r * c, r * s)
    }
}

#[cfg(test)]
mod tests;
