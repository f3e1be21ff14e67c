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

/// The candidate nearest to `word` when it is close enough to be a typo (at most one edit per
/// three characters), for "did you mean" hints.
pub(crate) fn suggest<'a>(
    word: &str,
    candidates: impl IntoIterator<Item = &'a str>,
) -> Option<&'a str> {
    let mut best: Option<(usize, &str)> = None;
    for c in candidates {
        let d = edit_distance(&word.to_lowercase(), &c.to_lowercase());
        if best.is_none_or(|(bd, _)| d < bd) {
            best = Some((d, c));
        }
    }
    let (d, c) = best?;
    let limit = (word.chars().count().max(c.chars().count()) / 3).max(1);
    (d <= limit).then_some(c)
}

/// The Levenshtein distance with adjacent transpositions.
fn edit_distance(a: &str, b: &str) -> usize {
    let a: Vec<char> = a.chars().collect();
    let b: Vec<char> = b.chars().collect();
    let mut prev2: Vec<usize> = vec![0; b.len() + 1];
    let mut prev: Vec<usize> = (0..=b.len()).collect();
    let mut cur: Vec<usize> = vec![0; b.len() + 1];
    for i in 1..=a.len() {
        cur[0] = i;
        for j in 1..=b.len() {
            let cost = usize::from(a[i - 1] != b[j - 1]);
            let mut best = (prev[j] + 1).min(cur[j - 1] + 1).min(prev[j - 1] + cost);
            if i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1] {
                best = best.min(prev2[j - 2] + 1);
            }
            cur[j] = best;
        }
        core::mem::swap(&mut prev2, &mut prev);
        core::mem::swap(&mut prev, &mut cur);
    }
    prev[b.len()]
}

#[cfg(test)]
mod tests;
