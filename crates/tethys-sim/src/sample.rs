//! [`Sample`]: the typed record of one controller sample.

use tethys_controllers::Telemetry;
use tethys_core::{JointState, Reference, TrackingError, Vector};

/// What happened at the sampling instant `t_k` (NOTES 21, 24).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sample<const N: usize> {
    /// The sample index `k`.
    pub k: u64,
    /// `t_k = k·Ts`, s, from the integer counter.
    pub t: f64,
    /// The true state `x_k`.
    pub state: JointState<N>,
    /// The measured state `y_k` the controller and the observer were given.
    pub measured: JointState<N>,
    /// The reference `(q_d, q̇_d, q̈_d)` at `t_k`.
    pub reference: Reference<N>,
    /// The torque `τ_k`, N·m, held on `[t_k, t_{k+1})`.
    pub tau: Vector<N>,
    /// The controller's telemetry right after computing `τ_k` (`s_k`, `τ_eq`, `τ_re`, and its
    /// named states used at `t_k`, such as CNFT-ASTA's `α` and `β`).
    pub telemetry: Telemetry<N>,
    /// The disturbance estimate `Δ̂` the controller used at `t_k` (read before the observer's
    /// update at `k`), rad/s²; `None` without an estimating observer.
    pub dhat: Option<Vector<N>>,
    /// The true lumped disturbance at `t_k` (NOTES 7), rad/s²:
    /// `Δ = q̈_true − M0⁻¹ τ_k − f = fd_true(x_k, τ_k + τ_edis(t_k, x_k)) − fd_nominal(x_k, τ_k)`.
    pub dtrue: Vector<N>,
    /// The external torque `τ_edis(t_k, x_k)`, N·m.
    pub tau_ext: Vector<N>,
}

impl<const N: usize> Sample<N> {
    /// The tracking error `e = q − q_d`, `ė = q̇ − q̇_d` of the true state at `t_k`.
    #[must_use]
    pub fn error(&self) -> TrackingError<N> {
        TrackingError::between(&self.state, &self.reference)
    }
}

/// The names of the controller's named states in a run's `samples`, as the first sample gives
/// them (a controller reports the same names at every step); none for an empty run. Traces,
/// plots and the Python package all name a run's states by this.
#[must_use]
pub fn state_names<const N: usize>(samples: &[Sample<N>]) -> &'static [&'static str] {
    samples
        .first()
        .map_or(&[][..], |s| s.telemetry.states.names())
}
