//! The [`Disturbance`] trait (the external torque `τ_edis` of eq. (1)) and its implementations.

use crate::error::{SimError, check_non_negative, check_positive};
use crate::rng::SplitMix64;
use crate::sines::{SineSeries, SineTerm};
use core::f64::consts::TAU;
use tethys_core::{JointState, Vector, math};
use tethys_plant::TrigAnchor;

/// The external torque `τ_edis(t, x)` of eq. (1), N·m, applied to the true plant only.
///
/// The loop uses its value at every RK4 stage time and stage state (NOTES 20), and at
/// `(t_k, x_k)` for the record; that value is reused as the first stage of the period.
/// Implementations must therefore be **pure**: randomness is drawn at construction from an
/// explicit seed, never in [`torque`](Disturbance::torque), which must not allocate either.
/// The trait is dyn-compatible.
///
/// A disturbance that depends on time only says so with
/// [`is_state_independent`](Disturbance::is_state_independent); the integrator then evaluates
/// it once per distinct stage time (bit for bit) instead of once per stage: the two middle
/// stages of an RK4 step share `t + h/2`, and the last stage of a step usually shares its time
/// with the first stage of the next. Since `torque` is pure, the trajectory is bit-identical
/// either way.
///
/// A disturbance made of `sin t` and `cos t` may also take them from a [`TrigAnchor`] of a
/// nearby time ([`torque_near`](Disturbance::torque_near)): the loop builds one at each sample
/// time `t_k` for a disturbance that [uses it](Disturbance::uses_time_anchor), and every stage
/// time of the period lies within `Ts` of `t_k`.
pub trait Disturbance<const N: usize> {
    /// `τ_edis` at time `t` (s) and true state `x`.
    fn torque(&self, t: f64, x: &JointState<N>) -> Vector<N>;

    /// `true` only if [`torque`](Disturbance::torque) does not depend on the state `x`, so that
    /// a value computed at `(t, x)` may be reused at `(t, x')` for the same `t` (same bits).
    /// Default: `false` (every stage is evaluated).
    fn is_state_independent(&self) -> bool {
        false
    }

    /// Whether [`torque_near`](Disturbance::torque_near) uses its anchor; the loop builds one
    /// only for a disturbance that does. Default: `false`.
    fn uses_time_anchor(&self) -> bool {
        false
    }

    /// [`torque`](Disturbance::torque) at `(t, x)`, where `anchor` holds `sin t0` and `cos t0`
    /// of a nearby time `t0` (its coordinate 0; the loop's `t_k`), from which `sin t` and
    /// `cos t` follow by angle addition ([`TrigAnchor::sin_cos`]). The result must equal
    /// `torque(t, x)` to rounding. The default ignores the anchor.
    fn torque_near(&self, anchor: &TrigAnchor<1>, t: f64, x: &JointState<N>) -> Vector<N> {
        let _ = anchor;
        self.torque(t, x)
    }
}

/// Implements [`Disturbance`] for pointer types by forwarding every method to the pointee.
macro_rules! forward_disturbance {
    ($($pointer:ty),+) => {$(
        impl<const N: usize, T: Disturbance<N> + ?Sized> Disturbance<N> for $pointer {
            fn torque(&self, t: f64, x: &JointState<N>) -> Vector<N> {
                (**self).torque(t, x)
            }
            fn is_state_independent(&self) -> bool {
                (**self).is_state_independent()
            }
            fn uses_time_anchor(&self) -> bool {
                (**self).uses_time_anchor()
            }
            fn torque_near(&self, anchor: &TrigAnchor<1>, t: f64, x: &JointState<N>) -> Vector<N> {
                (**self).torque_near(anchor, t, x)
            }
        }
    )+};
}

forward_disturbance!(&T, Box<T>);

/// No external torque.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct NoDisturbance;

impl<const N: usize> Disturbance<N> for NoDisturbance {
    fn torque(&self, _t: f64, _x: &JointState<N>) -> Vector<N> {
        Vector::zeros()
    }
    fn is_state_independent(&self) -> bool {
        true
    }
}

/// The paper's disturbance (Section 4): `τ_edis,i = 0.5 + 1.5 sin t` on every joint, N·m.
///
/// ```
/// use tethys_core::JointState;
/// use tethys_sim::{Disturbance, PaperDisturbance};
/// let tau = Disturbance::<2>::torque(&PaperDisturbance, 0.0, &JointState::zeros());
/// assert_eq!(tau[0], 0.5);
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct PaperDisturbance;

impl<const N: usize> Disturbance<N> for PaperDisturbance {
    fn torque(&self, t: f64, _x: &JointState<N>) -> Vector<N> {
        Vector::from_element(0.5 + 1.5 * math::sin(t))
    }
    fn is_state_independent(&self) -> bool {
        true
    }
    fn uses_time_anchor(&self) -> bool {
        true
    }
    /// `0.5 + 1.5 sin t` with `sin t` by angle addition from the anchor's `sin t0`, `cos t0`.
    #[inline]
    fn torque_near(&self, anchor: &TrigAnchor<1>, t: f64, _x: &JointState<N>) -> Vector<N> {
        Vector::from_element(0.5 + 1.5 * anchor.sin_cos(0, t).0)
    }
}

/// A constant external torque, N·m.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ConstantDisturbance<const N: usize>(pub Vector<N>);

impl<const N: usize> Disturbance<N> for ConstantDisturbance<N> {
    fn torque(&self, _t: f64, _x: &JointState<N>) -> Vector<N> {
        self.0
    }
    fn is_state_independent(&self) -> bool {
        true
    }
}

/// One sum of sines per joint: `τ_edis,i(t) = offset_i + Σ_j a_ij sin(ω_ij t + φ_ij)`, N·m.
#[derive(Clone, Debug, PartialEq)]
pub struct SinusoidalDisturbance<const N: usize> {
    joints: [SineSeries; N],
}

impl<const N: usize> SinusoidalDisturbance<N> {
    /// A disturbance with one series per joint.
    #[must_use]
    pub fn new(joints: [SineSeries; N]) -> Self {
        Self { joints }
    }

    /// The same series on every joint.
    #[must_use]
    pub fn uniform(series: SineSeries) -> Self {
        Self::new(core::array::from_fn(|_| series.clone()))
    }

    /// The series of each joint.
    #[must_use]
    pub fn joints(&self) -> &[SineSeries; N] {
        &self.joints
    }
}

impl<const N: usize> Disturbance<N> for SinusoidalDisturbance<N> {
    fn torque(&self, t: f64, _x: &JointState<N>) -> Vector<N> {
        let mut tau = Vector::<N>::zeros();
        for (out, series) in tau.iter_mut().zip(self.joints.iter()) {
            *out = series.value(t);
        }
        tau
    }
    fn is_state_independent(&self) -> bool {
        true
    }
}

/// Seeded, band-limited, zero-mean noise torque: per joint, a sum of `K` sines with random
/// phases and frequencies up to a cutoff, scaled to a given RMS.
///
/// At construction, for joint `i` and component `j = 0, …, K − 1`, the generator
/// ([`SplitMix64`] seeded with `seed`, drawn joint by joint, component by component) gives
/// - the frequency `ω_ij = ω_c (j + u) / K` with `u` uniform in `[0, 1)` (jittered stratified
///   sampling of `[0, ω_c)`, so the spectrum is spread over the whole band), then
/// - the phase `φ_ij` uniform in `[0, 2π)`,
///
/// and every amplitude is `rms_i √(2 / K)`, so that the long-time mean square is
/// `Σ_j a²/2 = rms_i²`. [`torque`](Disturbance::torque) only evaluates the stored sums: it is
/// pure and does not allocate.
///
/// ```
/// use tethys_core::{JointState, Vector};
/// use tethys_sim::{BandLimitedNoise, Disturbance};
/// let noise = BandLimitedNoise::new(7, Vector::<2>::new(0.3, 0.1), 20.0, 16).unwrap();
/// let x = JointState::zeros();
/// assert_eq!(noise.torque(1.0, &x), noise.torque(1.0, &x)); // pure
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct BandLimitedNoise<const N: usize> {
    seed: u64,
    /// The drawn sums of sines, evaluated as any other sinusoidal disturbance.
    signal: SinusoidalDisturbance<N>,
}

impl<const N: usize> BandLimitedNoise<N> {
    /// The largest number of components per joint.
    pub const MAX_COMPONENTS: usize = 4096;

    /// Noise with the given per-joint `rms` (N·m), cutoff angular frequency `omega_cutoff`
    /// (rad/s) and number of sine components per joint.
    ///
    /// # Errors
    ///
    /// [`SimError::InvalidParameter`] unless every `rms_i ≥ 0` is finite, `omega_cutoff > 0` is
    /// finite and `1 ≤ components ≤ MAX_COMPONENTS`.
    pub fn new(
        seed: u64,
        rms: Vector<N>,
        omega_cutoff: f64,
        components: usize,
    ) -> Result<Self, SimError> {
        for r in rms.iter() {
            check_non_negative("rms", *r)?;
        }
        check_positive("omega_cutoff", omega_cutoff)?;
        if components == 0 || components > Self::MAX_COMPONENTS {
            #[allow(clippy::cast_precision_loss)]
            return Err(SimError::invalid(
                "components",
                components as f64,
                "must be between 1 and 4096",
            ));
        }
        #[allow(clippy::cast_precision_loss)] // components ≤ 4096
        let k = components as f64;
        let mut rng = SplitMix64::new(seed);
        let mut joints: [SineSeries; N] = core::array::from_fn(|_| SineSeries::zero());
        for (series, rms_i) in joints.iter_mut().zip(rms.iter()) {
            let amplitude = rms_i * math::sqrt(2.0 / k);
            let mut terms = Vec::with_capacity(components);
            for j in 0..components {
                #[allow(clippy::cast_precision_loss)]
                let omega = omega_cutoff * (j as f64 + rng.next_f64()) / k;
                let phase = TAU * rng.next_f64();
                terms.push(SineTerm::new(amplitude, omega, phase));
            }
            *series = SineSeries::new(0.0, terms)?;
        }
        Ok(Self {
            seed,
            signal: SinusoidalDisturbance::new(joints),
        })
    }

    /// The seed the noise was drawn from.
    #[must_use]
    pub fn seed(&self) -> u64 {
        self.seed
    }

    /// The drawn series of each joint.
    #[must_use]
    pub fn joints(&self) -> &[SineSeries; N] {
        self.signal.joints()
    }
}

impl<const N: usize> Disturbance<N> for BandLimitedNoise<N> {
    fn torque(&self, t: f64, x: &JointState<N>) -> Vector<N> {
        self.signal.torque(t, x)
    }
    fn is_state_independent(&self) -> bool {
        true
    }
}

#[cfg(test)]
mod tests;
