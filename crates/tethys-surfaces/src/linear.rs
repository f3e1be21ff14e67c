//! The linear surface `s = ė + σ0 e` of the conventional sliding-mode controller (A2).

use crate::{Error, SlidingSurface};
use tethys_core::{TrackingError, Vector};

/// The linear sliding surface `s = ė + σ0 e` of Controller 1, Appendix B (A2).
///
/// Its derivative is `ṡ = ë + σ0 ė`, so `gain = 1` and `ë_eq = −σ0 ė`, the `−σ0 ė` term of (A2).
///
/// ```
/// use tethys_core::{TrackingError, Vector};
/// use tethys_surfaces::{Linear, SlidingSurface};
///
/// let surface = Linear::new(2.0).unwrap();
/// let err = TrackingError::new(Vector::<2>::new(0.5, 0.0), Vector::<2>::new(-1.0, 1.0));
/// let v = surface.evaluate(&err);
/// assert_eq!(v.s, Vector::<2>::new(0.0, 1.0));
/// assert_eq!(v.gain, Vector::<2>::new(1.0, 1.0));
/// assert_eq!(v.equivalent_acceleration, Vector::<2>::new(2.0, -2.0));
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Linear {
    sigma0: f64,
}

impl Linear {
    /// The surface `s = ė + σ0 e`.
    ///
    /// # Errors
    ///
    /// [`Error::InvalidParameter`] named `sigma0` unless `σ0` is positive and finite.
    pub fn new(sigma0: f64) -> Result<Self, Error> {
        Ok(Self {
            sigma0: crate::check_positive("sigma0", sigma0)?,
        })
    }

    /// Table 1: `σ0 = 1`.
    #[must_use]
    pub fn paper() -> Self {
        Self { sigma0: 1.0 }
    }

    /// The slope `σ0`, 1/s.
    #[must_use]
    pub fn sigma0(&self) -> f64 {
        self.sigma0
    }
}

impl<const N: usize> SlidingSurface<N> for Linear {
    fn value(&self, err: &TrackingError<N>) -> Vector<N> {
        err.ed + self.sigma0 * err.e
    }

    fn gain(&self, _err: &TrackingError<N>) -> Vector<N> {
        Vector::repeat(1.0)
    }

    fn equivalent_acceleration(&self, err: &TrackingError<N>) -> Vector<N> {
        -self.sigma0 * err.ed
    }
}
