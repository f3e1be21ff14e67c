//! The [`ReachingLaw`] trait and the exponential reaching law `k s + (γ + η) sgn(s)` of the
//! baselines (A2), (A3) and (A6).

use crate::error::Error;
use crate::error::{check_non_negative, check_positive};
use crate::{MAX_NAMED_STATES, NamedStates};
use tethys_core::{Vector, sign_vec};

/// The reaching part of a sliding-mode law, in acceleration units: the controller applies
/// `τ_re = −M0(q) a_re(s)`.
///
/// A law may have memory (integrals, adaptive gains). The controller calls
/// [`acceleration`](ReachingLaw::acceleration) with the current states, and only then
/// [`advance`](ReachingLaw::advance), which moves the states one forward-Euler step of `Ts` using
/// `s_k` (NOTES 21).
///
/// # Example
///
/// A linear reaching law `a_re = 3 s`, stateless:
///
/// ```
/// use tethys_controllers::ReachingLaw;
/// use tethys_core::Vector;
///
/// struct Proportional;
/// impl<const N: usize> ReachingLaw<N> for Proportional {
///     fn acceleration(&self, s: &Vector<N>) -> Vector<N> {
///         3.0 * s
///     }
/// }
///
/// let a = ReachingLaw::<2>::acceleration(&Proportional, &Vector::<2>::new(1.0, -2.0));
/// assert_eq!(a, Vector::<2>::new(3.0, -6.0));
/// ```
pub trait ReachingLaw<const N: usize> {
    /// The reaching acceleration `a_re(s_k)` from the current states, rad/s².
    fn acceleration(&self, s: &Vector<N>) -> Vector<N>;

    /// Advances the law's states by one forward-Euler step of `ts` (> 0) using `s_k`.
    ///
    /// `clipped[i]` is `+1` where the torque of joint `i` was clipped at its upper limit, `−1` at
    /// its lower limit and `0` where it was not, so that a law with integrals can stop them from
    /// winding up. Default: stateless.
    fn advance(&mut self, s: &Vector<N>, ts: f64, clipped: &Vector<N>) {
        let _ = (s, ts, clipped);
    }

    /// Clears the states back to their initial values. Default: stateless.
    fn reset(&mut self) {}

    /// The law's named internal states as used by the next
    /// [`acceleration`](Self::acceleration) (for [`AdaptiveSuperTwisting`](crate::AdaptiveSuperTwisting)
    /// its adaptive gains `alpha` and `beta`), reported in the controller's [`Telemetry`](crate::Telemetry).
    /// Default: none.
    fn states(&self) -> NamedStates<N> {
        NamedStates::none()
    }

    /// Whether a controller built on this law subtracts the observer's `Δ̂` by default.
    /// Default: no (the baselines of Appendix B).
    fn compensates_disturbance_by_default(&self) -> bool {
        false
    }
}

/// The gains of the exponential reaching law `k s + (γ + η) sgn(s)` of (A2), (A3) and (A6).
///
/// Table 1 names them differently per controller (`k'0, k''0, k0`, …); all three baselines use
/// the same values (NOTES 10), [`ReachingParams::paper`].
///
/// Each gain has the type `G`: `f64` for the law, or what a caller keeps per joint (the scenario
/// files' "a number, or one per joint"; [`PerJointLaw`](crate::PerJointLaw) runs one law per
/// joint); [`map`](Self::map) converts, and [`Default`] is [`paper`](Self::paper) for any
/// `G: From<f64>`. With the `serde` feature a missing field reads as Table 1's and an unknown one
/// is an error.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(
    feature = "serde",
    serde(
        default,
        deny_unknown_fields,
        bound(deserialize = "G: serde::Deserialize<'de> + From<f64>")
    )
)]
pub struct ReachingParams<G = f64> {
    /// The proportional gain `k`, 1/s. Non-negative.
    pub k: G,
    /// `γ`, the assumed bound of the lumped disturbance, rad/s². Non-negative.
    pub gamma: G,
    /// `η`, the reaching margin, rad/s². Positive: it is what makes `s` reach zero in finite time
    /// when `γ` bounds the disturbance.
    pub eta: G,
}

impl<G> ReachingParams<G> {
    /// The same gains with `f` applied to each.
    #[must_use]
    pub fn map<H>(self, mut f: impl FnMut(G) -> H) -> ReachingParams<H> {
        ReachingParams {
            k: f(self.k),
            gamma: f(self.gamma),
            eta: f(self.eta),
        }
    }
}

impl<G: From<f64>> Default for ReachingParams<G> {
    /// [`ReachingParams::paper`], each gain made a `G`.
    fn default() -> Self {
        ReachingParams::paper().map(G::from)
    }
}

impl ReachingParams {
    /// Table 1 and NOTES 10: `k = 20`, `γ = 2`, `η = 0.1`.
    #[must_use]
    pub fn paper() -> Self {
        Self {
            k: 20.0,
            gamma: 2.0,
            eta: 0.1,
        }
    }
}

/// The exponential reaching law `a_re = k s + (γ + η) sgn(s)`, with `sgn(0) = 0`. Stateless.
///
/// ```
/// use tethys_controllers::{ExponentialReaching, ReachingLaw, ReachingParams};
/// use tethys_core::Vector;
///
/// let law = ExponentialReaching::new(ReachingParams::paper())?;
/// let a = ReachingLaw::<2>::acceleration(&law, &Vector::<2>::new(0.1, 0.0));
/// assert!((a - Vector::<2>::new(20.0 * 0.1 + 2.1, 0.0)).norm() < 1e-15);
/// # Ok::<(), tethys_controllers::Error>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ExponentialReaching {
    params: ReachingParams,
}

impl ExponentialReaching {
    /// The law with validated gains.
    ///
    /// # Errors
    ///
    /// [`Error::InvalidParameter`] named `k` or `gamma` unless non-negative and finite, and named
    /// `eta` unless positive and finite.
    pub fn new(params: ReachingParams) -> Result<Self, Error> {
        check_non_negative("k", params.k)?;
        check_non_negative("gamma", params.gamma)?;
        check_positive("eta", params.eta)?;
        Ok(Self { params })
    }

    /// The law with [`ReachingParams::paper`].
    #[must_use]
    pub fn paper() -> Self {
        Self {
            params: ReachingParams::paper(),
        }
    }

    /// The gains.
    #[must_use]
    pub fn params(&self) -> &ReachingParams {
        &self.params
    }
}

impl<const N: usize> ReachingLaw<N> for ExponentialReaching {
    fn acceleration(&self, s: &Vector<N>) -> Vector<N> {
        let p = &self.params;
        p.k * s + (p.gamma + p.eta) * sign_vec(s)
    }
}

/// One reaching law per joint, for laws that are decoupled per joint: joint `i` follows `laws[i]`
/// on its own `s_i` (and its own clip flag), so each joint can have gains of its own.
///
/// [`ExponentialReaching`] is decoupled, and `PerJointLaw` of `N` equal copies gives the same
/// accelerations, bit for bit, as the one law on all joints. [`AdaptiveSuperTwisting`] is *not*:
/// eq. (8) couples the joints through `‖s‖` (NOTES 11), and wrapping it here would replace `‖s‖`
/// by `|s_i|`; give it per-joint gains with
/// [`AdaptiveSuperTwisting::with_joint_gains`] instead.
///
/// [`AdaptiveSuperTwisting`]: crate::AdaptiveSuperTwisting
/// [`AdaptiveSuperTwisting::with_joint_gains`]: crate::AdaptiveSuperTwisting::with_joint_gains
///
/// ```
/// use tethys_controllers::{ExponentialReaching, PerJointLaw, ReachingLaw, ReachingParams};
/// use tethys_core::Vector;
///
/// let law = |k: f64| ExponentialReaching::new(ReachingParams { k, gamma: 0.0, eta: 0.1 });
/// let per_joint = PerJointLaw::new([law(20.0)?, law(5.0)?]);
/// let a = per_joint.acceleration(&Vector::<2>::new(0.1, 0.1));
/// assert_eq!(a, Vector::<2>::new(20.0 * 0.1 + 0.1, 5.0 * 0.1 + 0.1));
/// # Ok::<(), tethys_controllers::Error>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PerJointLaw<L, const N: usize> {
    laws: [L; N],
}

impl<L, const N: usize> PerJointLaw<L, N> {
    /// Joint `i` on `laws[i]`.
    #[must_use]
    pub const fn new(laws: [L; N]) -> Self {
        Self { laws }
    }

    /// The laws, joint by joint.
    #[must_use]
    pub const fn laws(&self) -> &[L; N] {
        &self.laws
    }
}

impl<L: ReachingLaw<1>, const N: usize> ReachingLaw<N> for PerJointLaw<L, N> {
    fn acceleration(&self, s: &Vector<N>) -> Vector<N> {
        Vector::<N>::from_fn(|i, _| self.laws[i].acceleration(&Vector::<1>::new(s[i]))[0])
    }

    fn advance(&mut self, s: &Vector<N>, ts: f64, clipped: &Vector<N>) {
        for (i, law) in self.laws.iter_mut().enumerate() {
            law.advance(&Vector::<1>::new(s[i]), ts, &Vector::<1>::new(clipped[i]));
        }
    }

    fn reset(&mut self) {
        for law in &mut self.laws {
            law.reset();
        }
    }

    /// The laws' gains gathered joint by joint, if every law has them.
    /// The first law's names; joint `i` of each state is law `i`'s value (all `N` laws are of
    /// one type, so they name the same states).
    fn states(&self) -> NamedStates<N> {
        let Some(first) = self.laws.first() else {
            return NamedStates::none();
        };
        let mut values = [Vector::<N>::zeros(); MAX_NAMED_STATES];
        for (i, law) in self.laws.iter().enumerate() {
            for (value, joint) in values.iter_mut().zip(law.states().values()) {
                value[i] = joint[0];
            }
        }
        first.states().with_values(values)
    }

    /// The first law's default (`false` for `N = 0`).
    fn compensates_disturbance_by_default(&self) -> bool {
        self.laws
            .first()
            .is_some_and(ReachingLaw::<1>::compensates_disturbance_by_default)
    }
}
