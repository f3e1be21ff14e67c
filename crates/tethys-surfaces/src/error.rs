//! The error type of the surfaces crate.

/// Errors of sliding surfaces: parameters outside their admissible range.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum Error {
    /// A surface parameter is outside its admissible range. `rule` says which rule failed.
    #[error("invalid surface parameter `{name}` = {value}: {rule}")]
    InvalidParameter {
        /// The parameter's name (for example `sigma1`, `lp` or `phi`).
        name: &'static str,
        /// The rejected value.
        value: f64,
        /// The rule that was broken, in words.
        rule: &'static str,
    },
}
