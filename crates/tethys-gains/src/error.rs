//! The error type of the gain checker: invalid or too extreme inputs.

/// Errors of the gain checker.
///
/// Only bad input is an error: gains that fail the conditions produce a [`Report`](crate::Report)
/// that says so, not an `Err`.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum Error {
    /// An input is outside its admissible range. `name` is the input as a user writes it
    /// (for example `lambda_M`, `delta`, `lp` or `k2`), `rule` the rule it breaks.
    #[error("invalid `{name}` = {}: {rule}", tethys_core::Number(*.value))]
    InvalidParameter {
        /// The input's name.
        name: &'static str,
        /// The rejected value.
        value: f64,
        /// The rule that was broken, in words.
        rule: &'static str,
    },
    /// A lower bound exceeds its upper bound (`lambda_m > lambda_M`, or `edot_min > edot_max`).
    #[error(
        "`{lower_name}` = {lower} exceeds `{upper_name}` = {upper}: the lower bound must not exceed the upper bound"
    )]
    InvertedRange {
        /// The lower bound's name.
        lower_name: &'static str,
        /// The lower bound.
        lower: f64,
        /// The upper bound's name.
        upper_name: &'static str,
        /// The upper bound.
        upper: f64,
    },
    /// The inputs are finite but so extreme that a matrix entry of the certificate overflows f64.
    #[error("the inputs are too extreme: {what} is not finite in f64")]
    NonFinite {
        /// What overflowed (for example `an entry of Omega`).
        what: &'static str,
    },
    /// The inputs are so small (or so unevenly scaled) that a term of `Ω`, `Ψ` or `Q` underflows
    /// f64, below `f64::MIN_POSITIVE ≈ 2.2e-308`: a verdict computed from it would be rounding
    /// noise, so none is given.
    #[error(
        "the inputs are too extreme: {what} is about 1e{exponent}, which underflows f64 (below 2.2e-308); rescale the inputs"
    )]
    Underflow {
        /// The term, with the entry it belongs to (for example `alpha lambda_m^2 / 2 (Omega33)`).
        what: &'static str,
        /// Its decimal exponent: the term is about `10^exponent`.
        exponent: i32,
    },
}

/// `value` if it is finite and strictly positive, an [`Error::InvalidParameter`] otherwise.
pub(crate) fn check_positive(name: &'static str, value: f64) -> Result<f64, Error> {
    tethys_core::Error::check_positive(name, value).map_err(|_| Error::InvalidParameter {
        name,
        value,
        rule: "must be positive and finite",
    })
}

/// `value` if it is finite and not negative, an [`Error::InvalidParameter`] otherwise.
pub(crate) fn check_non_negative(name: &'static str, value: f64) -> Result<f64, Error> {
    tethys_core::Error::check_non_negative(name, value).map_err(|_| Error::InvalidParameter {
        name,
        value,
        rule: "must be non-negative and finite",
    })
}
