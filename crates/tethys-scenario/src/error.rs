//! [`ScenarioError`]: every way a scenario can be rejected, each with the key path and, where the
//! scenario came from a file, the line and column, so that the one-line message says what to fix
//! and where.

use core::fmt::Write as _;

/// Why a scenario could not be parsed, validated, overridden or run.
///
/// `Display` gives one line, starting with `line L, column C:` when the position is known.
/// Paths are written as in [`Scenario::with_override`](crate::Scenario::with_override), for
/// example `controllers[1].surface.lp` (indices from 0).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum ScenarioError {
    /// The text is not valid TOML.
    #[error("line {line}, column {column}: invalid TOML: {message}")]
    Syntax {
        /// Line of the offending character, from 1.
        line: u32,
        /// Column of the offending character, from 1 (in characters).
        column: u32,
        /// The TOML parser's description.
        message: String,
    },
    /// A key that the schema does not know, for example a misspelling.
    #[error("{}unknown key `{path}`{}{}", at(*.line, *.column), note(.reason.as_deref()), hint(.suggestion.as_deref(), if .reason.is_some() { &[] } else { .expected.as_slice() }))]
    UnknownKey {
        /// Full path of the unknown key.
        path: String,
        /// Why the key is unknown there, when it is a valid key elsewhere (for example a
        /// parameter of another controller kind).
        reason: Option<String>,
        /// Line of the key, from 1, when known.
        line: Option<u32>,
        /// Column of the key, from 1, when known.
        column: Option<u32>,
        /// The nearest valid key (full path), when one is close enough to be a likely typo.
        suggestion: Option<String>,
        /// The valid keys at that place.
        expected: Vec<String>,
    },
    /// A string that is not one of the allowed choices, for example `kind = "smcc"`.
    #[error("{}`{path}` = \"{value}\" is not a valid choice{}", at(*.line, *.column), hint(.suggestion.as_deref(), .expected))]
    UnknownValue {
        /// Full path of the key.
        path: String,
        /// The rejected value.
        value: String,
        /// Line of the value, from 1, when known.
        line: Option<u32>,
        /// Column of the value, from 1, when known.
        column: Option<u32>,
        /// The nearest valid choice, when one is close enough to be a likely typo.
        suggestion: Option<String>,
        /// The valid choices.
        expected: Vec<String>,
    },
    /// A value of the wrong type, for example a string where a number is expected.
    #[error("{}`{path}`: {message}", at(*.line, *.column))]
    WrongType {
        /// Full path of the key (empty for the document itself).
        path: String,
        /// Line of the value, from 1, when known.
        line: Option<u32>,
        /// Column of the value, from 1, when known.
        column: Option<u32>,
        /// What was found and what was expected.
        message: String,
    },
    /// A required key or table is missing.
    #[error("{}missing key `{path}`: {message}", at(*.line, *.column))]
    MissingKey {
        /// Full path of the missing key.
        path: String,
        /// Line of the enclosing table, from 1, when known.
        line: Option<u32>,
        /// Column of the enclosing table, from 1, when known.
        column: Option<u32>,
        /// What the key is for.
        message: String,
    },
    /// A value outside its admissible range, or values that contradict each other.
    #[error("{}`{path}`: {message}", at(*.line, *.column))]
    Invalid {
        /// Full path of the offending key.
        path: String,
        /// Line of the value, from 1, when known.
        line: Option<u32>,
        /// Column of the value, from 1, when known.
        column: Option<u32>,
        /// The rule that was broken (and the rejected value).
        message: String,
    },
    /// [`Scenario::with_override`](crate::Scenario::with_override) was given a path that does
    /// not name a numeric key of the scenario.
    #[error("cannot override `{path}`: {message}")]
    UnknownPath {
        /// The path as given.
        path: String,
        /// Why it does not name a numeric key (with a suggestion where one is close).
        message: String,
    },
    /// A controller index beyond the scenario's list.
    #[error("no controller {index}: the scenario has {count} (indices from 0)")]
    NoSuchController {
        /// The requested index.
        index: usize,
        /// How many controllers the scenario has.
        count: usize,
    },
    /// A run for `N` joints was asked of a scenario whose arm has another number of joints.
    #[error(
        "the scenario's arm has N = {found} joints, but the run was asked for N = {requested} \
         (dispatch on `Scenario::joint_count` with `with_joint_count!`)"
    )]
    JointCount {
        /// The `N` of the call.
        requested: usize,
        /// The arm's joint count.
        found: usize,
    },
    /// The simulation of one controller failed (for example a singular mass matrix).
    #[error("controller `{controller}`: simulation failed: {message}")]
    Simulation {
        /// The controller's name.
        controller: String,
        /// The simulator's error.
        message: String,
    },
    /// A scenario text longer than [`MAX_FILE_BYTES`](crate::MAX_FILE_BYTES): no scenario is
    /// that long, and parsing megabytes of keys only to refuse them takes seconds and gigabytes.
    #[error(
        "the scenario is {} bytes; a scenario file is at most {} bytes (1 MiB)",
        .bytes, crate::MAX_FILE_BYTES
    )]
    TooLarge {
        /// The length of the text, bytes.
        bytes: usize,
    },
    /// A scenario or sweep file that cannot be read ([`text::read_file`](crate::text::read_file)),
    /// or a sweep file that does not check ([`sweep`](crate::sweep)); the message gives the line
    /// and column where known.
    #[error("{file}: {message}")]
    File {
        /// The file (for a sweep, the scenario file it names when that one is at fault).
        file: String,
        /// What is wrong.
        message: String,
    },
    /// A run of a sweep whose swept value makes an invalid scenario
    /// ([`SweepSpec::scenario`](crate::sweep::SweepSpec::scenario)).
    #[error("{}run {run} sets {path} = {}: {message}", at(*.line, *.column), tethys_core::Number(*.value))]
    InvalidRun {
        /// The run, from 0.
        run: u64,
        /// The swept key.
        path: String,
        /// Its value in this run.
        value: f64,
        /// Line of the key in the sweep file, from 1, when known.
        line: Option<u32>,
        /// Column of the key in the sweep file, from 1, when known.
        column: Option<u32>,
        /// Why the scenario rejects the value.
        message: String,
    },
}

impl ScenarioError {
    /// The key path the error refers to, if any.
    #[must_use]
    pub fn path(&self) -> Option<&str> {
        match self {
            Self::UnknownKey { path, .. }
            | Self::UnknownValue { path, .. }
            | Self::WrongType { path, .. }
            | Self::MissingKey { path, .. }
            | Self::Invalid { path, .. }
            | Self::UnknownPath { path, .. } => Some(path),
            _ => None,
        }
    }

    /// The `(line, column)` of the error in the scenario file, from 1, if known.
    #[must_use]
    pub fn position(&self) -> Option<(u32, u32)> {
        match self {
            Self::Syntax { line, column, .. } => Some((*line, *column)),
            Self::UnknownKey { line, column, .. }
            | Self::UnknownValue { line, column, .. }
            | Self::WrongType { line, column, .. }
            | Self::MissingKey { line, column, .. }
            | Self::Invalid { line, column, .. } => line.zip(*column),
            _ => None,
        }
    }

    /// A validation error at `path`.
    pub(crate) fn invalid(path: impl Into<String>, message: impl Into<String>) -> Self {
        Self::Invalid {
            path: path.into(),
            line: None,
            column: None,
            message: message.into(),
        }
    }

    /// A missing-key error at `path`.
    pub(crate) fn missing(path: impl Into<String>, message: impl Into<String>) -> Self {
        Self::MissingKey {
            path: path.into(),
            line: None,
            column: None,
            message: message.into(),
        }
    }

    /// A range error from a constructor: `path: got value; rule`.
    pub(crate) fn out_of_range(path: impl Into<String>, value: f64, rule: &str) -> Self {
        Self::invalid(path, format!("got {}; {rule}", tethys_core::Number(value)))
    }

    /// The line and column fields of the variants that carry a position.
    fn position_mut(&mut self) -> Option<(&mut Option<u32>, &mut Option<u32>)> {
        match self {
            Self::UnknownKey { line, column, .. }
            | Self::UnknownValue { line, column, .. }
            | Self::WrongType { line, column, .. }
            | Self::MissingKey { line, column, .. }
            | Self::Invalid { line, column, .. } => Some((line, column)),
            _ => None,
        }
    }

    /// Sets the position, if the variant carries one and it is not set yet.
    pub(crate) fn with_position(mut self, pos: Option<(u32, u32)>) -> Self {
        if let (Some((line, column)), Some((l, c))) = (self.position_mut(), pos)
            && line.is_none()
        {
            (*line, *column) = (Some(l), Some(c));
        }
        self
    }

    /// The same error at the line and column `pos` of another text (a scenario inlined in a
    /// sweep file, say), or with no position (`None`, for an error in generated text, where
    /// the position means nothing). Variants without a position are returned as they are.
    ///
    /// ```
    /// use tethys_scenario::Scenario;
    /// let e = Scenario::from_toml_str("[timing]\nt_edn = 1.0\n").unwrap_err();
    /// assert!(e.to_string().contains("line 2"), "{e}");
    /// assert!(e.clone().relocated(Some((7, 3))).to_string().contains("line 7, column 3"));
    /// assert!(!e.relocated(None).to_string().contains("line"));
    /// ```
    #[must_use]
    pub fn relocated(mut self, pos: Option<(u32, u32)>) -> Self {
        if let Some((line, column)) = self.position_mut() {
            (*line, *column) = pos.unzip();
        }
        self
    }
}

/// `"line L, column C: "` or nothing.
fn at(line: Option<u32>, column: Option<u32>) -> String {
    match (line, column) {
        (Some(l), Some(c)) => format!("line {l}, column {c}: "),
        _ => String::new(),
    }
}

/// `" (reason)"` or nothing.
fn note(reason: Option<&str>) -> String {
    reason.map_or_else(String::new, |r| format!(" ({r})"))
}

/// `", did you mean `x`?"`, or the list of valid choices.
fn hint(suggestion: Option<&str>, expected: &[String]) -> String {
    crate::text::did_you_mean(suggestion, || {
        if expected.is_empty() {
            return String::new();
        }
        let mut out = String::from(" (expected one of: ");
        for (i, e) in expected.iter().enumerate() {
            if i > 0 {
                out.push_str(", ");
            }
            let _ = write!(out, "`{e}`");
        }
        out.push(')');
        out
    })
}
