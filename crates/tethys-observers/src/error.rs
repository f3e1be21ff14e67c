//! The error type of the observers crate.

/// Errors of observers: invalid gains, invalid sample periods, non-finite input and failures of
/// the nominal model.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum Error {
    /// An observer parameter is outside its admissible range.
    #[error("invalid observer parameter `{name}` = {value}: {reason}")]
    InvalidParameter {
        /// The parameter's name (for example `zeta4` or `ts`).
        name: &'static str,
        /// The rejected value.
        value: f64,
        /// The rule that was broken.
        reason: &'static str,
    },
    /// The observer was given a NaN or an infinity.
    #[error("non-finite {what} given to the observer")]
    NonFinite {
        /// What was not finite.
        what: &'static str,
    },
    /// The nominal model failed.
    #[error("nominal model: {0}")]
    Plant(#[from] tethys_plant::Error),
}
