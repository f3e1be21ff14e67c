//! The [`Observer`] trait and the trivial [`NoObserver`].

use crate::Error;
use tethys_core::{JointState, Vector};

/// A sampled estimator of the joint state and, optionally, of the lumped disturbance `Δ` of
/// eq. (2).
///
/// Within one sample period the loop (NOTES 21) first reads [`estimate`](Observer::estimate) and
/// [`disturbance`](Observer::disturbance) for the controller, then calls
/// [`update`](Observer::update) with the measured state `x_k` and the torque `τ_k` that will be
/// held over `[t_k, t_k + Ts)`. `update` advances the estimate by one forward-Euler step of `Ts`.
///
/// The trait is dyn-compatible.
///
/// # Example
///
/// An observer that only remembers the last measurement:
///
/// ```
/// use tethys_core::{JointState, Vector};
/// use tethys_observers::{Error, Observer};
///
/// struct Last(JointState<2>);
///
/// impl Observer<2> for Last {
///     fn reset(&mut self, x0: &JointState<2>) { self.0 = *x0; }
///     fn update(&mut self, x: &JointState<2>, _tau: &Vector<2>, _ts: f64) -> Result<(), Error> {
///         self.0 = *x;
///         Ok(())
///     }
///     fn estimate(&self) -> JointState<2> { self.0 }
/// }
///
/// let mut obs = Last(JointState::zeros());
/// let x = JointState::new(Vector::<2>::new(0.1, 0.2), Vector::<2>::zeros());
/// obs.update(&x, &Vector::<2>::zeros(), 1e-3).unwrap();
/// assert_eq!(obs.estimate(), x);
/// assert_eq!(obs.disturbance(), None);
/// ```
pub trait Observer<const N: usize> {
    /// Restarts the observer from a known initial state.
    fn reset(&mut self, x0: &JointState<N>);

    /// Advances the estimate by one sample period `ts` (s), from the measured state `x_k` and the
    /// torque `τ_k` applied over `[t_k, t_k + ts)`.
    ///
    /// # Errors
    ///
    /// A typed error for a non-positive or non-finite `ts`, non-finite input, or a failure of the
    /// nominal model. Implementations should then leave their state unchanged, as [`NoObserver`]
    /// and `Hostdo` do.
    fn update(&mut self, measured: &JointState<N>, tau: &Vector<N>, ts: f64) -> Result<(), Error>;

    /// The current state estimate `(x̂1, x̂2)`.
    fn estimate(&self) -> JointState<N>;

    /// The current lumped-disturbance estimate `Δ̂`, rad/s², if the observer makes one.
    fn disturbance(&self) -> Option<Vector<N>> {
        None
    }
}

impl<const N: usize, T: Observer<N> + ?Sized> Observer<N> for &mut T {
    fn reset(&mut self, x0: &JointState<N>) {
        (**self).reset(x0);
    }
    fn update(&mut self, measured: &JointState<N>, tau: &Vector<N>, ts: f64) -> Result<(), Error> {
        (**self).update(measured, tau, ts)
    }
    fn estimate(&self) -> JointState<N> {
        (**self).estimate()
    }
    fn disturbance(&self) -> Option<Vector<N>> {
        (**self).disturbance()
    }
}

/// No observer: the estimate is the last measured state, and there is no `Δ̂`.
///
/// Use it to run a loop without disturbance estimation.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct NoObserver<const N: usize> {
    last: JointState<N>,
}

impl<const N: usize> NoObserver<N> {
    /// A pass-through observer, starting at rest at the origin.
    #[must_use]
    pub fn new() -> Self {
        Self {
            last: JointState::zeros(),
        }
    }
}

impl<const N: usize> Default for NoObserver<N> {
    fn default() -> Self {
        Self::new()
    }
}

impl<const N: usize> Observer<N> for NoObserver<N> {
    fn reset(&mut self, x0: &JointState<N>) {
        self.last = *x0;
    }
    fn update(
        &mut self,
        measured: &JointState<N>,
        _tau: &Vector<N>,
        _ts: f64,
    ) -> Result<(), Error> {
        self.last = *measured;
        Ok(())
    }
    fn estimate(&self) -> JointState<N> {
        self.last
    }
}

#[cfg(test)]
mod tests;
