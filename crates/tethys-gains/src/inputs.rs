//! The checker's inputs as a front end takes them (`tethys gains`, `cargo xtask gains`, Python's
//! `tethys.check_gains`), with their defaults in one place. The front ends parse flags or keyword
//! arguments into [`CheckInputs`]; this crate validates them and builds the [`Report`].
//!
//! Defaults (all printed under "Values used" in the report):
//!
//! | input | default | why |
//! |---|---|---|
//! | `edot_min`, `edot_max` | 0.01, 1 rad/s | an operating range of `\|ė_i\|` that excludes `ė_i = 0` (NOTES 17); the paper's reference moves at up to 0.65 rad/s ([`OperatingRange::paper_default`]) |
//! | `sigma2`, `lp` | 1, 9/7 | Table 1 (`l/p` read as 9/7, NOTES 8) |
//! | `delta` | 1 | the paper gives no `δ`; 1 is a neutral unit bound `‖D‖ ≤ ‖s‖` ([`DEFAULT_DELTA`]) |
//! | `alpha`, `beta` | 0.5, 0.5 | where the adaptation (9) switches: `α = α_m = 0.5` and `β = 2κα = 0.5` with `κ = 0.5` ([`Gains::table1_switch`]). At the adaptation start `α = β = 0` nothing can be definite |
//! | `k1`, `k2` | 15, 0.1 | Table 1 |
//! | `margin` | 0.01 | relative margin of the suggested minimal gains ([`DEFAULT_MARGIN`]) |
//!
//! `lambda = Some((λ_m, λ_M))` replaces the operating range: `edot_min`, `edot_max`, `sigma2`
//! and `lp` are then not used (the command line refuses them together).

use crate::bounds::{GainBounds, Gains, OperatingRange};
use crate::error::Error;
use crate::minimal::DEFAULT_MARGIN;
use crate::report::Report;

/// Default `δ` of Assumption 4.
pub const DEFAULT_DELTA: f64 = 1.0;

/// The inputs of one check, unvalidated; [`Default`] gives the defaults of the module docs.
///
/// ```
/// use tethys_gains::CheckInputs;
/// let inputs = CheckInputs {
///     lambda: Some((1.0, 1.5)),
///     delta: 0.2,
///     alpha: 1.0,
///     beta: 25.0,
///     k1: 1.0,
///     k2: 100.0,
///     ..CheckInputs::default()
/// };
/// assert!(inputs.report()?.all_hold);
/// assert!(!CheckInputs::default().report()?.all_hold); // Table 1 fails (10), NOTES 16
/// # Ok::<(), tethys_gains::Error>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CheckInputs {
    /// Bounds `(λ_m, λ_M)` of the eigenvalues of `P` (Assumption 3); when given, they replace
    /// the operating range.
    pub lambda: Option<(f64, f64)>,
    /// Lower end of the operating range `|ė_i| ∈ [edot_min, edot_max]`, rad/s.
    pub edot_min: f64,
    /// Upper end of the operating range, rad/s.
    pub edot_max: f64,
    /// `σ2` of the surface (6), for the operating range.
    pub sigma2: f64,
    /// `l/p` of the surface (6), in `(1, 2)`, for the operating range.
    pub lp: f64,
    /// `δ > 0` of Assumption 4, `‖D‖ ≤ δ‖s‖`.
    pub delta: f64,
    /// `α ≥ 0`.
    pub alpha: f64,
    /// `β ≥ 0`.
    pub beta: f64,
    /// `k1 ≥ 0`.
    pub k1: f64,
    /// `k2 ≥ 0`.
    pub k2: f64,
    /// Relative margin of the suggested minimal gains above their thresholds.
    pub margin: f64,
}

impl Default for CheckInputs {
    /// Table 1 at the switching value of the adaptation, on the default operating range.
    fn default() -> Self {
        let range = OperatingRange::paper_default();
        let gains = Gains::table1_switch();
        Self {
            lambda: None,
            edot_min: range.edot_min(),
            edot_max: range.edot_max(),
            sigma2: range.sigma2(),
            lp: range.lp(),
            delta: DEFAULT_DELTA,
            alpha: gains.alpha(),
            beta: gains.beta(),
            k1: gains.k1(),
            k2: gains.k2(),
            margin: DEFAULT_MARGIN,
        }
    }
}

impl CheckInputs {
    /// The validated inputs: bounds, the operating range they come from (if any), and gains.
    ///
    /// # Errors
    /// [`Error::InvalidParameter`] or [`Error::InvertedRange`] naming the offending input.
    pub fn validate(&self) -> Result<(GainBounds, Option<OperatingRange>, Gains), Error> {
        let gains = Gains::new(self.alpha, self.beta, self.k1, self.k2)?;
        match self.lambda {
            Some((lm, lmax)) => Ok((GainBounds::new(lm, lmax, self.delta)?, None, gains)),
            None => {
                let range =
                    OperatingRange::new(self.sigma2, self.lp, self.edot_min, self.edot_max)?;
                Ok((range.bounds(self.delta)?, Some(range), gains))
            }
        }
    }

    /// The report for these inputs.
    ///
    /// # Errors
    /// As [`validate`](Self::validate) and [`Report::new`].
    pub fn report(&self) -> Result<Report, Error> {
        let (bounds, range, gains) = self.validate()?;
        Report::new(bounds, range, gains, self.margin)
    }
}

#[cfg(test)]
mod tests;
