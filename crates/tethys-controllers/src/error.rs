//! The error type of the controllers crate.

/// Errors of controllers: invalid parameters, invalid input and failures of the nominal model.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum Error {
    /// A controller parameter is outside its admissible range.
    #[error("invalid controller parameter `{name}` = {value}: {reason}")]
    InvalidParameter {
        /// The parameter's name (for example `k1` or `ts`).
        name: &'static str,
        /// The rejected value.
        value: f64,
        /// The rule that was broken.
        reason: &'static str,
    },
    /// The controller was given a NaN or an infinity.
    #[error("non-finite {what} given to the controller")]
    NonFinite {
        /// What was not finite.
        what: &'static str,
    },
    /// The sliding surface was rejected.
    #[error("surface: {0}")]
    Surface(#[from] tethys_surfaces::Error),
    /// The nominal model failed.
    #[error("nominal model: {0}")]
    Plant(#[from] tethys_plant::Error),
}
