//! [`CliError`]: a one-line message and the exit status it maps to.
//!
//! Exit statuses: 0 success; 1 bad input (a scenario or sweep file, an override that does not
//! fit the scenario, an output folder that cannot be written, a failed run); 2 a malformed
//! command line (clap's own errors, and bad `tethys gains` flags, as in `cargo xtask gains`).

use core::fmt;
use std::path::Path;

/// Exit status for bad input and failed runs.
pub(crate) const EXIT_INPUT: u8 = 1;
/// Exit status for a malformed command line.
pub(crate) const EXIT_USAGE: u8 = 2;

/// An error to print as `error: <message>` on stderr, with its exit status.
#[derive(Clone, Debug, PartialEq, Eq)]
pub(crate) struct CliError {
    /// The message, one line, without the `error: ` prefix.
    pub(crate) message: String,
    /// The process exit status.
    pub(crate) code: u8,
}

impl CliError {
    /// Bad input (exit status 1).
    pub(crate) fn input(message: impl Into<String>) -> Self {
        Self {
            message: one_line(&message.into()),
            code: EXIT_INPUT,
        }
    }

    /// A malformed command line (exit status 2).
    pub(crate) fn usage(message: impl Into<String>) -> Self {
        Self {
            message: one_line(&message.into()),
            code: EXIT_USAGE,
        }
    }

    /// Bad input in `file`: `<file>: <message>`.
    pub(crate) fn in_file(file: &Path, message: impl fmt::Display) -> Self {
        Self::input(format!("{}: {message}", file.display()))
    }

    /// An I/O failure on `path` while doing `what` (for example "cannot write").
    pub(crate) fn io(what: &str, path: &Path, e: &std::io::Error) -> Self {
        Self::input(format!("{what} `{}`: {e}", path.display()))
    }
}

impl fmt::Display for CliError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.message)
    }
}

impl std::error::Error for CliError {}

/// Joins the lines of a message, so that every error stays on one line.
fn one_line(message: &str) -> String {
    let mut lines = message.lines().map(str::trim).filter(|l| !l.is_empty());
    let mut out = lines.next().unwrap_or_default().to_owned();
    for l in lines {
        out.push_str("; ");
        out.push_str(l);
    }
    out
}

#[cfg(test)]
mod tests;
