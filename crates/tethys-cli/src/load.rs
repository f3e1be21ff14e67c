//! Reading a scenario file for a command: parse, validate, apply `--set` overrides, and turn
//! every failure into one line that starts with the file name.

use crate::error::CliError;
use crate::overrides::{self, Override};
use std::path::Path;
use tethys_scenario::text::{did_you_mean, suggest};
use tethys_scenario::{Scenario, ScenarioError};

/// Reads and validates the scenario in `file`, then applies `overrides` in order.
///
/// # Errors
/// `<file>: cannot read the file: …`, `<file>: line L, column C: …` for a bad file, or
/// `<file>: --set K=V: …` for an override that does not fit.
pub(crate) fn scenario(file: &Path, overrides: &[Override]) -> Result<Scenario, CliError> {
    let text = read_text(file)?;
    let scenario =
        Scenario::from_toml_str_in(&text, crate::load::folder_of(file)).map_err(|e| {
            if crate::sweep::spec::is_sweep(&text) {
                CliError::in_file(
                    file,
                    format!(
                        "{e}; this looks like a sweep file: run it with `tethys sweep {}`",
                        file.display()
                    ),
                )
            } else {
                file_error(file, &e)
            }
        })?;
    overrides::apply(scenario, overrides, file)
}

/// The folder of `file`, against which the scenario's relative paths (URDF files) resolve.
pub(crate) fn folder_of(file: &Path) -> &Path {
    file.parent().unwrap_or_else(|| Path::new(""))
}

/// The message for a scenario that could not be read or parsed.
pub(crate) fn file_error(file: &Path, e: &ScenarioError) -> CliError {
    match e {
        ScenarioError::File { message, .. } => CliError::in_file(file, message),
        other => CliError::in_file(file, other),
    }
}

/// The index of the controller called `name` in `scenario`, with a hint when it is unknown.
///
/// # Errors
/// `<file>: no controller named …` with the nearest name or the list of names.
pub(crate) fn controller_index(
    scenario: &Scenario,
    name: &str,
    file: &Path,
) -> Result<usize, CliError> {
    scenario.controller_index(name).ok_or_else(|| {
        let names = scenario.controller_names();
        let hint = did_you_mean(suggest(name, names.iter().copied()), || {
            format!(" (the scenario has: {})", names.join(", "))
        });
        CliError::in_file(file, format!("no controller named `{name}`{hint}"))
    })
}

pub(crate) use tethys_scenario::text::file_stem as stem;

/// A file-name-safe form of a controller name: ASCII letters, digits, `-`, `_` and `.` are
/// kept, anything else becomes `_`.
pub(crate) fn file_safe(name: &str) -> String {
    let s: String = name
        .chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() || matches!(c, '-' | '_' | '.') {
                c
            } else {
                '_'
            }
        })
        .collect();
    if s.is_empty() || s.starts_with('.') {
        format!("_{s}")
    } else {
        s
    }
}

/// File-name-safe names for every controller, unique (a clash gets `_<index>` appended).
pub(crate) fn file_safe_names<'a>(names: impl IntoIterator<Item = &'a str>) -> Vec<String> {
    let mut out: Vec<String> = Vec::new();
    for (i, name) in names.into_iter().enumerate() {
        let mut s = file_safe(name);
        if out.contains(&s) {
            s = format!("{s}_{i}");
        }
        out.push(s);
    }
    out
}

/// The text of a scenario or sweep file, refused unread when it is longer than
/// [`MAX_FILE_BYTES`](tethys_scenario::MAX_FILE_BYTES) (1 MiB).
///
/// # Errors
/// `<file>: cannot read the file: …`, or `<file>: the file is … bytes; …`.
pub(crate) fn read_text(file: &Path) -> Result<String, CliError> {
    tethys_scenario::text::read_file(file).map_err(|e| CliError::input(e.to_string()))
}
