//! The [`SlidingSurface`] trait.

use tethys_core::{TrackingError, Vector};

/// The value of a sliding surface and the parts of its time derivative.
///
/// Every surface of Tethys is decoupled per joint, with a time derivative of the form
/// `ṡ = gain ⊙ (ë − ë_eq)`: `gain` is the diagonal of `∂ṡ/∂ë` (the matrix `P` of eq. (13) for the
/// NFTSM surface) and `ë_eq` is the error acceleration that keeps `ṡ = 0`, written in a form that
/// is finite everywhere (the equivalent-control terms of eq. (8) and (A2)–(A5)).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SurfaceValue<const N: usize> {
    /// The sliding variable `s`.
    pub s: Vector<N>,
    /// The diagonal of `∂ṡ/∂ë`, never negative.
    pub gain: Vector<N>,
    /// The error acceleration `ë_eq` for which `ṡ = 0`, rad/s².
    pub equivalent_acceleration: Vector<N>,
}

/// A sliding surface `s(e, ė)`, pure and validated at construction.
///
/// A controller computes its equivalent control from
/// [`equivalent_acceleration`](SlidingSurface::equivalent_acceleration), so it need not know
/// which surface it holds. Implementations must return finite values for every finite input.
///
/// # Example
///
/// A linear surface `s = ė + 2e`:
///
/// ```
/// use tethys_core::{TrackingError, Vector};
/// use tethys_surfaces::SlidingSurface;
///
/// struct TwoE;
/// impl SlidingSurface<1> for TwoE {
///     fn value(&self, err: &TrackingError<1>) -> Vector<1> { err.ed + 2.0 * err.e }
///     fn gain(&self, _err: &TrackingError<1>) -> Vector<1> { Vector::<1>::new(1.0) }
///     fn equivalent_acceleration(&self, err: &TrackingError<1>) -> Vector<1> { -2.0 * err.ed }
/// }
///
/// let err = TrackingError::new(Vector::<1>::new(0.5), Vector::<1>::new(-1.0));
/// let v = TwoE.evaluate(&err);
/// assert_eq!(v.s[0], 0.0);
/// assert_eq!(v.equivalent_acceleration[0], 2.0);
/// ```
pub trait SlidingSurface<const N: usize> {
    /// The sliding variable `s(e, ė)`.
    fn value(&self, err: &TrackingError<N>) -> Vector<N>;

    /// The diagonal of `∂ṡ/∂ë` at `(e, ė)`.
    fn gain(&self, err: &TrackingError<N>) -> Vector<N>;

    /// The error acceleration `ë_eq` for which `ṡ = 0`, in a nonsingular form.
    fn equivalent_acceleration(&self, err: &TrackingError<N>) -> Vector<N>;

    /// All three at once. Implementations may override it to share work.
    fn evaluate(&self, err: &TrackingError<N>) -> SurfaceValue<N> {
        SurfaceValue {
            s: self.value(err),
            gain: self.gain(err),
            equivalent_acceleration: self.equivalent_acceleration(err),
        }
    }
}

/// Implements [`SlidingSurface`] for pointer types by forwarding every method to the pointee.
macro_rules! forward_surface {
    ($($pointer:ty),+) => {$(
        impl<const N: usize, T: SlidingSurface<N> + ?Sized> SlidingSurface<N> for $pointer {
            fn value(&self, err: &TrackingError<N>) -> Vector<N> {
                (**self).value(err)
            }
            fn gain(&self, err: &TrackingError<N>) -> Vector<N> {
                (**self).gain(err)
            }
            fn equivalent_acceleration(&self, err: &TrackingError<N>) -> Vector<N> {
                (**self).equivalent_acceleration(err)
            }
            fn evaluate(&self, err: &TrackingError<N>) -> SurfaceValue<N> {
                (**self).evaluate(err)
            }
        }
    )+};
}

forward_surface!(&T);
#[cfg(feature = "alloc")]
forward_surface!(alloc::boxed::Box<T>);
