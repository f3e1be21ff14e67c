//! The [`Controller`] trait, its input [`ControlContext`] and its [`Telemetry`].

use crate::Error;
use tethys_core::{JointState, Reference, Vector};

/// Everything a controller sees at the sampling instant `t_k`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ControlContext<const N: usize> {
    /// The sampling instant `t_k = k·Ts`, s.
    pub t: f64,
    /// The sample period `Ts`, s, over which the torque is held and the controller's own states
    /// advance.
    pub ts: f64,
    /// The state used for feedback (measured or estimated).
    pub state: JointState<N>,
    /// The reference `(q_d, q̇_d, q̈_d)` at `t_k`.
    pub reference: Reference<N>,
    /// The observer's lumped-disturbance estimate `Δ̂` at `t_k`, rad/s², if there is one.
    pub disturbance: Option<Vector<N>>,
}

/// The most named internal states one [`Telemetry`] can carry.
pub const MAX_NAMED_STATES: usize = 4;

/// A controller's named internal states at `t_k` (adaptive gains, integrals, …), each a vector
/// with one entry per joint, for recorders, traces and plots.
///
/// A controller reports the same names, in the same order, at every step; CNFT-ASTA reports
/// `alpha` and `beta`, its adaptive gains `α` and `β` of eq. (9), and the baselines report none.
/// At most [`MAX_NAMED_STATES`] states fit, checked when the program is compiled, so building
/// one never allocates or fails.
///
/// ```
/// use tethys_controllers::NamedStates;
/// use tethys_core::Vector;
///
/// let states = NamedStates::new(&["alpha", "beta"], [Vector::<2>::new(0.1, 0.2), Vector::<2>::zeros()]);
/// assert_eq!(states.names(), ["alpha", "beta"]);
/// assert_eq!(states.get("alpha"), Some(Vector::<2>::new(0.1, 0.2)));
/// assert_eq!(states.get("gamma"), None);
/// assert!(NamedStates::<2>::none().is_empty());
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct NamedStates<const N: usize> {
    /// At most `MAX_NAMED_STATES` names; `values[names.len()..]` are zero.
    names: &'static [&'static str],
    values: [Vector<N>; MAX_NAMED_STATES],
}

impl<const N: usize> NamedStates<N> {
    /// No named states.
    #[must_use]
    pub fn none() -> Self {
        Self {
            names: &[],
            values: [Vector::zeros(); MAX_NAMED_STATES],
        }
    }

    /// The states `values[i]` named `names[i]`; `K` must be at most [`MAX_NAMED_STATES`] (a
    /// compile-time check).
    #[must_use]
    pub fn new<const K: usize>(names: &'static [&'static str; K], values: [Vector<N>; K]) -> Self {
        const {
            assert!(
                K <= MAX_NAMED_STATES,
                "at most MAX_NAMED_STATES named states"
            )
        };
        let mut all = [Vector::zeros(); MAX_NAMED_STATES];
        all[..K].copy_from_slice(&values);
        Self { names, values: all }
    }

    /// `self`'s names with other values, for combining per-joint states; `values` beyond
    /// `names.len()` must be zero.
    pub(crate) fn with_values<const M: usize>(
        &self,
        values: [Vector<M>; MAX_NAMED_STATES],
    ) -> NamedStates<M> {
        NamedStates {
            names: self.names,
            values,
        }
    }

    /// The names, in the controller's order.
    #[must_use]
    pub fn names(&self) -> &'static [&'static str] {
        self.names
    }

    /// The values, in the order of [`names`](Self::names).
    #[must_use]
    pub fn values(&self) -> &[Vector<N>] {
        &self.values[..self.names.len()]
    }

    /// The number of states.
    #[must_use]
    pub fn len(&self) -> usize {
        self.names.len()
    }

    /// `true` if there are no states.
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.names.is_empty()
    }

    /// The state called `name`, if there is one.
    #[must_use]
    pub fn get(&self, name: &str) -> Option<Vector<N>> {
        self.iter().find(|(n, _)| *n == name).map(|(_, v)| v)
    }

    /// `(name, value)` pairs, in order.
    pub fn iter(&self) -> impl Iterator<Item = (&'static str, Vector<N>)> + '_ {
        self.names.iter().copied().zip(self.values.iter().copied())
    }

    /// The same names with each value mapped by `f` (to another joint count, say).
    #[must_use]
    pub fn map<const M: usize>(
        &self,
        mut f: impl FnMut(&Vector<N>) -> Vector<M>,
    ) -> NamedStates<M> {
        let mut values = [Vector::<M>::zeros(); MAX_NAMED_STATES];
        for (out, v) in values.iter_mut().zip(self.values()) {
            *out = f(v);
        }
        self.with_values(values)
    }

    /// `self`'s names, with `f(self_i, other_i)` for the `i`-th values (paired by position;
    /// `other`'s names are not looked at): the elementwise minimum of two samples' states, say.
    #[must_use]
    pub fn zip_map(
        &self,
        other: &Self,
        mut f: impl FnMut(&Vector<N>, &Vector<N>) -> Vector<N>,
    ) -> Self {
        let mut values = [Vector::<N>::zeros(); MAX_NAMED_STATES];
        for ((out, a), b) in values.iter_mut().zip(self.values()).zip(&other.values) {
            *out = f(a, b);
        }
        self.with_values(values)
    }
}

impl<const N: usize> Default for NamedStates<N> {
    fn default() -> Self {
        Self::none()
    }
}

/// What a controller computed at the last sample, for recording and plotting.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Telemetry<const N: usize> {
    /// The sliding variable `s_k`.
    pub s: Vector<N>,
    /// The equivalent-control torque `τ_eq`, N·m.
    pub tau_eq: Vector<N>,
    /// The reaching-law torque `τ_re`, N·m.
    pub tau_re: Vector<N>,
    /// The controller's named internal states used at `t_k` (for CNFT-ASTA `alpha` and `beta`,
    /// the adaptive gains `α` and `β`).
    pub states: NamedStates<N>,
}

impl<const N: usize> Default for Telemetry<N> {
    /// Zeros and no named states.
    fn default() -> Self {
        Self {
            s: Vector::zeros(),
            tau_eq: Vector::zeros(),
            tau_re: Vector::zeros(),
            states: NamedStates::none(),
        }
    }
}

/// A sampled feedback law `τ_k = κ(t_k, x_k, r_k, Δ̂_k; internal state)`.
///
/// [`step`](Controller::step) computes `τ_k` from the current internal states (integrals,
/// adaptive gains), and only then advances those states by one forward-Euler step of `ctx.ts`
/// (NOTES 21). Controllers are stateful (`&mut self`); the trait is dyn-compatible.
///
/// # Example
///
/// A computed-torque-free PD law on a unit mass:
///
/// ```
/// use tethys_controllers::{ControlContext, Controller, Error, Telemetry};
/// use tethys_core::{JointState, Reference, Vector};
///
/// struct Pd { kp: f64, kd: f64 }
/// impl Controller<1> for Pd {
///     fn step(&mut self, ctx: &ControlContext<1>) -> Result<Vector<1>, Error> {
///         let e = ctx.state.q - ctx.reference.q;
///         let ed = ctx.state.qd - ctx.reference.qd;
///         Ok(-self.kp * e - self.kd * ed)
///     }
/// }
///
/// let mut pd = Pd { kp: 4.0, kd: 1.0 };
/// let ctx = ControlContext {
///     t: 0.0,
///     ts: 1e-3,
///     state: JointState::new(Vector::<1>::new(0.5), Vector::<1>::zeros()),
///     reference: Reference::hold(Vector::<1>::zeros()),
///     disturbance: None,
/// };
/// assert_eq!(pd.step(&ctx).unwrap()[0], -2.0);
/// assert_eq!(pd.telemetry(), Telemetry::default());
/// ```
pub trait Controller<const N: usize> {
    /// Computes the torque `τ_k` to hold over `[t_k, t_k + ts)`, then advances the internal
    /// states by `ts`.
    ///
    /// # Errors
    ///
    /// A typed error for a non-positive or non-finite `ts`, non-finite input, or a failure of the
    /// nominal model.
    fn step(&mut self, ctx: &ControlContext<N>) -> Result<Vector<N>, Error>;

    /// Clears the internal states (integrals, adaptive gains) back to their initial values.
    /// Default: stateless.
    fn reset(&mut self) {}

    /// What the last [`step`](Controller::step) computed. Default: zeros and no named states.
    fn telemetry(&self) -> Telemetry<N> {
        Telemetry::default()
    }
}

/// Implements [`Controller`] for pointer types by forwarding to the pointee.
macro_rules! forward_controller {
    ($($pointer:ty),+) => {$(
        impl<const N: usize, T: Controller<N> + ?Sized> Controller<N> for $pointer {
            fn step(&mut self, ctx: &ControlContext<N>) -> Result<Vector<N>, Error> {
                (**self).step(ctx)
            }
            fn reset(&mut self) {
                (**self).reset();
            }
            fn telemetry(&self) -> Telemetry<N> {
                (**self).telemetry()
            }
        }
    )+};
}

forward_controller!(&mut T);
#[cfg(feature = "alloc")]
forward_controller!(alloc::boxed::Box<T>);
