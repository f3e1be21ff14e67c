//! The error type of the plant crate.

/// Errors of plant models: invalid parameters and failed factorisations.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum Error {
    /// A model parameter is outside its admissible range. `field` names the parameter.
    #[error("invalid plant parameter `{field}` = {value}: {reason}")]
    InvalidParameter {
        /// The field of the parameter struct (for example `m1` or `drag_coeff`).
        field: &'static str,
        /// The rejected value.
        value: f64,
        /// The rule that was broken.
        reason: &'static str,
    },
    /// `M(q)` is not positive definite, so `forward_dynamics` cannot solve for `q̈`.
    #[error("the mass matrix is not positive definite")]
    MassMatrixNotPositiveDefinite,
}

impl From<Error> for tethys_core::Error {
    fn from(e: Error) -> Self {
        match e {
            Error::InvalidParameter {
                field,
                value,
                reason,
            } => tethys_core::Error::InvalidParameter {
                name: field,
                value,
                reason,
            },
            Error::MassMatrixNotPositiveDefinite => {
                tethys_core::Error::MassMatrixNotPositiveDefinite
            }
        }
    }
}
