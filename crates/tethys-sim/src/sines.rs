//! Sums of sines: the building block of [`SumOfSines`](crate::SumOfSines),
//! [`SinusoidalDisturbance`](crate::SinusoidalDisturbance) and
//! [`BandLimitedNoise`](crate::BandLimitedNoise).

use crate::error::{SimError, check_finite};
use tethys_core::math;

/// One term `a sin(ω t + φ)`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SineTerm {
    /// The amplitude `a`.
    pub amplitude: f64,
    /// The angular frequency `ω`, rad/s.
    pub omega: f64,
    /// The phase `φ`, rad.
    pub phase: f64,
}

impl SineTerm {
    /// The term `amplitude · sin(omega · t + phase)`.
    #[must_use]
    pub const fn new(amplitude: f64, omega: f64, phase: f64) -> Self {
        Self {
            amplitude,
            omega,
            phase,
        }
    }
}

/// A scalar signal `f(t) = offset + Σ_j a_j sin(ω_j t + φ_j)` with its analytic derivatives.
///
/// The terms are stored at construction; evaluating the signal does not allocate.
///
/// ```
/// use tethys_sim::{SineSeries, SineTerm};
/// // 0.5 + 1.5 sin t, the paper's disturbance on one joint.
/// let f = SineSeries::new(0.5, vec![SineTerm::new(1.5, 1.0, 0.0)]).unwrap();
/// assert_eq!(f.value(0.0), 0.5);
/// let (v, dv, ddv) = f.evaluate(0.0);
/// assert_eq!((v, dv, ddv), (0.5, 1.5, 0.0));
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct SineSeries {
    offset: f64,
    terms: Vec<SineTerm>,
}

impl SineSeries {
    /// The signal `offset + Σ terms`.
    ///
    /// # Errors
    ///
    /// [`SimError::InvalidParameter`] if the offset or any amplitude, frequency or phase is not
    /// finite.
    pub fn new(offset: f64, terms: Vec<SineTerm>) -> Result<Self, SimError> {
        check_finite("offset", offset)?;
        for term in &terms {
            check_finite("amplitude", term.amplitude)?;
            check_finite("omega", term.omega)?;
            check_finite("phase", term.phase)?;
        }
        Ok(Self { offset, terms })
    }

    /// The constant signal `offset`.
    ///
    /// # Errors
    ///
    /// [`SimError::InvalidParameter`] if `offset` is not finite.
    pub fn constant(offset: f64) -> Result<Self, SimError> {
        Self::new(offset, Vec::new())
    }

    /// The zero signal. An empty `Vec` does not allocate.
    pub(crate) const fn zero() -> Self {
        Self {
            offset: 0.0,
            terms: Vec::new(),
        }
    }

    /// The constant part.
    #[must_use]
    pub fn offset(&self) -> f64 {
        self.offset
    }

    /// The sine terms.
    #[must_use]
    pub fn terms(&self) -> &[SineTerm] {
        &self.terms
    }

    /// `f(t)`.
    #[must_use]
    pub fn value(&self, t: f64) -> f64 {
        self.terms.iter().fold(self.offset, |acc, term| {
            acc + term.amplitude * math::sin(term.omega * t + term.phase)
        })
    }

    /// `(f(t), ḟ(t), f̈(t))`, analytically.
    #[must_use]
    pub fn evaluate(&self, t: f64) -> (f64, f64, f64) {
        let (mut f, mut df, mut ddf) = (self.offset, 0.0, 0.0);
        for term in &self.terms {
            let (s, c) = math::sin_cos(term.omega * t + term.phase);
            f += term.amplitude * s;
            df += term.amplitude * term.omega * c;
            ddf -= term.amplitude * term.omega * term.omega * s;
        }
        (f, df, ddf)
    }
}
