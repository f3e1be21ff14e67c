//! The [`Observer`] trait and the trivial [`NoObserver`].

use crate::Error;
use tethys_core::{JointState, Vector};

/// A sampled estimator of the lumped disturbance `Δ` of eq. (2), run beside the controller.
///
/// Within one sample period the loop (NOTES 21) first reads [`disturbance`](Observer::disturbance)
/// for the controller, then calls [`update`](Observer::update) with the measured state `x_k` and
/// the torque `τ_k` that will be held over `[t_k, t_k + Ts)`. `update` advances the observer by
/// one forward-Euler step of `Ts`. The controller's feedback is always the measured state: an
/// observer's own state estimate (the HOSTDO's `x̂1`, `x̂2`, [`Hostdo::estimate`](crate::Hostdo::estimate))
/// is for inspection, and the loop never reads it.
///
/// The trait is dyn-compatible; `&mut T` and (feature `alloc`, on with `std`) `Box<T>` forward
/// to `T`.
///
/// # Example
///
/// An observer that takes the disturbance as the change of velocity the torque does not explain,
/// on unit masses (`q̈ = τ + Δ`):
///
/// ```
/// use tethys_core::{JointState, Vector};
/// use tethys_observers::{Error, Observer};
///
/// struct Differencing { last: Option<JointState<2>>, tau: Vector<2>, estimate: Vector<2> }
///
/// impl Observer<2> for Differencing {
///     fn reset(&mut self, x0: &JointState<2>) {
///         (self.last, self.estimate) = (Some(*x0), Vector::zeros());
///     }
///     fn update(&mut self, x: &JointState<2>, tau: &Vector<2>, ts: f64) -> Result<(), Error> {
///         if let Some(last) = self.last {
///             self.estimate = (x.qd - last.qd) / ts - self.tau;
///         }
///         (self.last, self.tau) = (Some(*x), *tau);
///         Ok(())
///     }
///     fn disturbance(&self) -> Option<Vector<2>> { Some(self.estimate) }
/// }
///
/// let mut obs = Differencing { last: None, tau: Vector::zeros(), estimate: Vector::zeros() };
/// let rest = JointState::<2>::zeros();
/// obs.reset(&rest);
/// obs.update(&rest, &Vector::<2>::new(1.0, 0.0), 0.5).unwrap();
/// let moved = JointState::new(Vector::<2>::zeros(), Vector::<2>::new(1.0, 0.5));
/// obs.update(&moved, &Vector::<2>::zeros(), 0.5).unwrap();
/// assert_eq!(obs.disturbance(), Some(Vector::<2>::new(1.0, 1.0))); // Δv/Ts − τ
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

    /// The current lumped-disturbance estimate `Δ̂`, rad/s², if the observer makes one.
    fn disturbance(&self) -> Option<Vector<N>> {
        None
    }
}

/// Implements [`Observer`] for pointer types by forwarding to the pointee.
macro_rules! forward_observer {
    ($($pointer:ty),+) => {$(
        impl<const N: usize, T: Observer<N> + ?Sized> Observer<N> for $pointer {
            fn reset(&mut self, x0: &JointState<N>) {
                (**self).reset(x0);
            }
            fn update(
                &mut self,
                measured: &JointState<N>,
                tau: &Vector<N>,
                ts: f64,
            ) -> Result<(), Error> {
                (**self).update(measured, tau, ts)
            }
            fn disturbance(&self) -> Option<Vector<N>> {
                (**self).disturbance()
            }
        }
    )+};
}

forward_observer!(&mut T);
#[cfg(feature = "alloc")]
forward_observer!(alloc::boxed::Box<T>);

/// No observer: no `Δ̂`, and nothing to remember.
///
/// Use it to run a loop without disturbance estimation.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct NoObserver<const N: usize>;

impl<const N: usize> NoObserver<N> {
    /// An observer that estimates nothing.
    #[must_use]
    pub fn new() -> Self {
        Self
    }
}

impl<const N: usize> Observer<N> for NoObserver<N> {
    fn reset(&mut self, _x0: &JointState<N>) {}
    fn update(
        &mut self,
        _measured: &JointState<N>,
        _tau: &Vector<N>,
        _ts: f64,
    ) -> Result<(), Error> {
        Ok(())
    }
}

#[cfg(test)]
mod tests;
