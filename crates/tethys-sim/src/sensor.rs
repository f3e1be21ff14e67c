//! The [`Sensor`] trait (what the controller and the observer get instead of the true state) and
//! its implementations.

use crate::error::{SimError, check_non_negative};
use crate::rng::SplitMix64;
use tethys_core::{JointState, Vector};

/// A sensor: turns the true state `x_k` into the measured state `y_k` at sample `k`.
///
/// `&mut self` because seeded noise carries generator state. The loop calls
/// [`reset`](Sensor::reset) at the start of every run, then [`measure`](Sensor::measure) exactly
/// once per sample, in order `k = 0, 1, …`. The trait is dyn-compatible.
pub trait Sensor<const N: usize> {
    /// The measurement of the true state `x` at sample `k`.
    fn measure(&mut self, k: u64, x: &JointState<N>) -> JointState<N>;

    /// Restores the sensor's initial state (for example its noise seed). Default: stateless.
    fn reset(&mut self) {}
}

/// Implements [`Sensor`] for pointer types by forwarding every method to the pointee.
macro_rules! forward_sensor {
    ($($pointer:ty),+) => {$(
        impl<const N: usize, T: Sensor<N> + ?Sized> Sensor<N> for $pointer {
            fn measure(&mut self, k: u64, x: &JointState<N>) -> JointState<N> {
                (**self).measure(k, x)
            }
            fn reset(&mut self) {
                (**self).reset();
            }
        }
    )+};
}

forward_sensor!(&mut T, Box<T>);

/// A perfect sensor: `y_k = x_k`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct PerfectSensor;

impl<const N: usize> Sensor<N> for PerfectSensor {
    fn measure(&mut self, _k: u64, x: &JointState<N>) -> JointState<N> {
        *x
    }
}

/// A sensor with additive, white, Gaussian noise on `q` and `q̇`:
/// `y = (q + σ_q ⊙ n_q, q̇ + σ_q̇ ⊙ n_q̇)`, with independent standard normal `n`.
///
/// The noise comes from a [`SplitMix64`] seeded with `seed`, through Box–Muller: at each
/// measurement, joint by joint, one normal pair gives `(n_q,i, n_q̇,i)`. The sequence depends only
/// on the seed and the number of measurements since the last [`reset`](Sensor::reset), which
/// restores the seed; the sample index `k` is not used.
///
/// ```
/// use tethys_core::{JointState, Vector};
/// use tethys_sim::{NoisySensor, Sensor};
/// let mut s = NoisySensor::new(1, Vector::<2>::from_element(1e-3), Vector::<2>::zeros()).unwrap();
/// let x = JointState::zeros();
/// let first = s.measure(0, &x);
/// assert_eq!(first.qd, x.qd); // σ_q̇ = 0
/// s.reset();
/// assert_eq!(s.measure(0, &x), first);
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct NoisySensor<const N: usize> {
    seed: u64,
    rng: SplitMix64,
    sigma_q: Vector<N>,
    sigma_qd: Vector<N>,
}

impl<const N: usize> NoisySensor<N> {
    /// A noisy sensor with per-joint standard deviations `sigma_q` (rad) and `sigma_qd` (rad/s).
    ///
    /// # Errors
    ///
    /// [`SimError::InvalidParameter`] unless every standard deviation is finite and `≥ 0`.
    pub fn new(seed: u64, sigma_q: Vector<N>, sigma_qd: Vector<N>) -> Result<Self, SimError> {
        for s in sigma_q.iter() {
            check_non_negative("sigma_q", *s)?;
        }
        for s in sigma_qd.iter() {
            check_non_negative("sigma_qd", *s)?;
        }
        Ok(Self {
            seed,
            rng: SplitMix64::new(seed),
            sigma_q,
            sigma_qd,
        })
    }

    /// The seed.
    #[must_use]
    pub fn seed(&self) -> u64 {
        self.seed
    }

    /// The standard deviations on `q`, rad.
    #[must_use]
    pub fn sigma_q(&self) -> Vector<N> {
        self.sigma_q
    }

    /// The standard deviations on `q̇`, rad/s.
    #[must_use]
    pub fn sigma_qd(&self) -> Vector<N> {
        self.sigma_qd
    }
}

impl<const N: usize> Sensor<N> for NoisySensor<N> {
    fn measure(&mut self, _k: u64, x: &JointState<N>) -> JointState<N> {
        let mut y = *x;
        for i in 0..N {
            let (nq, nqd) = self.rng.next_normal_pair();
            y.q[i] += self.sigma_q[i] * nq;
            y.qd[i] += self.sigma_qd[i] * nqd;
        }
        y
    }

    fn reset(&mut self) {
        self.rng = SplitMix64::new(self.seed);
    }
}

#[cfg(test)]
mod tests;
