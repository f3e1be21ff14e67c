//! The sweep file of `tethys sweep` and `tethys check`: [`tethys_scenario::sweep`], then the
//! command line's `--set` overrides (which may not name a swept key) and `--seed`.

use crate::error::CliError;
use crate::overrides::{self, Override};
use std::path::Path;
pub(crate) use tethys_scenario::sweep::{SweepSpec, is_sweep};

/// Reads and checks the sweep file `file`, then applies `extra` and `seed`.
///
/// # Errors
/// A one-line message starting with the file name (and the line and column where known).
pub(crate) fn read(
    file: &Path,
    extra: &[Override],
    seed: Option<u64>,
) -> Result<SweepSpec, CliError> {
    let spec = tethys_scenario::sweep::read(file).map_err(|e| CliError::input(e.to_string()))?;
    with_command_line(spec, file, extra, seed)
}

/// [`read`] of a text already read (`file` names it in messages and anchors a relative
/// scenario path).
///
/// # Errors
/// As [`read`].
pub(crate) fn parse(
    text: &str,
    file: &Path,
    extra: &[Override],
    seed: Option<u64>,
) -> Result<SweepSpec, CliError> {
    let spec =
        tethys_scenario::sweep::parse(text, file).map_err(|e| CliError::input(e.to_string()))?;
    with_command_line(spec, file, extra, seed)
}

fn with_command_line(
    mut spec: SweepSpec,
    file: &Path,
    extra: &[Override],
    seed: Option<u64>,
) -> Result<SweepSpec, CliError> {
    if let Some(o) = extra.iter().find(|o| spec.sweeps(&o.path)) {
        return Err(CliError::in_file(
            file,
            format!("--set {}: `{}` is swept by this file", o.given, o.path),
        ));
    }
    spec.base = overrides::apply(spec.base, extra, file)?;
    if let Some(seed) = seed {
        spec.seed = seed;
    }
    Ok(spec)
}
