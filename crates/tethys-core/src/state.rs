//! Joint-space value types: the state `(q, q̇)`, the reference `(q_d, q̇_d, q̈_d)` and the
//! tracking error `(e, ė)`.

use crate::Vector;

/// The joint state `x = (x1, x2) = (q, q̇)` of eq. (2), in rad and rad/s.
///
/// It is kept as two vectors, since stable Rust cannot express `SVector<f64, {2 * N}>`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct JointState<const N: usize> {
    /// Joint positions `q`, rad.
    pub q: Vector<N>,
    /// Joint velocities `q̇`, rad/s.
    pub qd: Vector<N>,
}

impl<const N: usize> JointState<N> {
    /// A state from positions and velocities.
    #[must_use]
    pub const fn new(q: Vector<N>, qd: Vector<N>) -> Self {
        Self { q, qd }
    }

    /// The state at rest at the origin.
    #[must_use]
    pub fn zeros() -> Self {
        Self::new(Vector::zeros(), Vector::zeros())
    }

    /// `true` if every component is finite.
    #[must_use]
    pub fn is_finite(&self) -> bool {
        self.q.iter().chain(self.qd.iter()).all(|x| x.is_finite())
    }
}

/// One sample of the desired trajectory `(q_d, q̇_d, q̈_d)` (Assumption 2).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Reference<const N: usize> {
    /// Desired positions `q_d`, rad.
    pub q: Vector<N>,
    /// Desired velocities `q̇_d`, rad/s.
    pub qd: Vector<N>,
    /// Desired accelerations `q̈_d`, rad/s².
    pub qdd: Vector<N>,
}

impl<const N: usize> Reference<N> {
    /// A reference sample from its three derivatives.
    #[must_use]
    pub const fn new(q: Vector<N>, qd: Vector<N>, qdd: Vector<N>) -> Self {
        Self { q, qd, qdd }
    }

    /// A set point at `q`, at rest.
    #[must_use]
    pub fn hold(q: Vector<N>) -> Self {
        Self::new(q, Vector::zeros(), Vector::zeros())
    }
}

/// The tracking error `e = q − q_d`, `ė = q̇ − q̇_d` (Section 3.2).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TrackingError<const N: usize> {
    /// Position error `e`, rad.
    pub e: Vector<N>,
    /// Velocity error `ė`, rad/s.
    pub ed: Vector<N>,
}

impl<const N: usize> TrackingError<N> {
    /// A tracking error from its two parts.
    #[must_use]
    pub const fn new(e: Vector<N>, ed: Vector<N>) -> Self {
        Self { e, ed }
    }

    /// `e = q − q_d` and `ė = q̇ − q̇_d`.
    #[must_use]
    pub fn between(state: &JointState<N>, reference: &Reference<N>) -> Self {
        Self::new(state.q - reference.q, state.qd - reference.qd)
    }
}
