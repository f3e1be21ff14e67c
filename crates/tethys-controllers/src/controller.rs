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

/// What a controller computed at the last sample, for recording and plotting.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Telemetry<const N: usize> {
    /// The sliding variable `s_k`.
    pub s: Vector<N>,
    /// The equivalent-control torque `τ_eq`, N·m.
    pub tau_eq: Vector<N>,
    /// The reaching-law torque `τ_re`, N·m.
    pub tau_re: Vector<N>,
    /// The adaptive gain `α` used at `t_k`, per joint, where the controller has one.
    pub alpha: Option<Vector<N>>,
    /// The adaptive gain `β` used at `t_k`, per joint, where the controller has one.
    pub beta: Option<Vector<N>>,
}

impl<const N: usize> Default for Telemetry<N> {
    fn default() -> Self {
        Self {
            s: Vector::zeros(),
            tau_eq: Vector::zeros(),
            tau_re: Vector::zeros(),
            alpha: None,
            beta: None,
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

    /// What the last [`step`](Controller::step) computed. Default: zeros and no gains.
    fn telemetry(&self) -> Telemetry<N> {
        Telemetry::default()
    }
}

impl<const N: usize, T: Controller<N> + ?Sized> Controller<N> for &mut T {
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
