//! The error type of the reproduction.

use std::path::PathBuf;

/// Why the reproduction could not run to its end. A golden-file mismatch is not an error: it is
/// a result ([`GoldenCheck`](crate::GoldenCheck)) that the binary turns into a non-zero exit.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum ReproError {
    /// A scenario was invalid or a run failed.
    #[error("scenario: {0}")]
    Scenario(#[from] tethys_scenario::ScenarioError),
    /// A figure could not be drawn or written.
    #[error("figure: {0}")]
    Plot(#[from] tethys_plot::PlotError),
    /// The gain checker rejected its input.
    #[error("gain checker: {0}")]
    Gains(#[from] tethys_gains::Error),
    /// A file could not be read or written.
    #[error("{path}: {source}")]
    Io {
        /// The file or folder.
        path: PathBuf,
        /// The I/O error.
        #[source]
        source: std::io::Error,
    },
    /// The golden file could not be parsed or written.
    #[error("golden file {path}: {message}")]
    Golden {
        /// The file.
        path: PathBuf,
        /// What went wrong.
        message: String,
    },
    /// A command-line argument is wrong.
    #[error("{0}")]
    Usage(String),
}

impl ReproError {
    pub(crate) fn io(path: impl Into<PathBuf>) -> impl FnOnce(std::io::Error) -> Self {
        let path = path.into();
        move |source| Self::Io { path, source }
    }
}
