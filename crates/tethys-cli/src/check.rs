//! `tethys check`: validate scenario and sweep files without simulating.

use crate::cli::CheckArgs;
use crate::error::CliError;
use crate::load;
use crate::overrides;
use crate::report;
use crate::sweep::spec;
use crate::ui::Ui;
use std::path::Path;
use tethys_scenario::Scenario;

/// Checks one file; the line to print on success.
fn check_file(file: &Path, set: &[overrides::Override]) -> Result<String, CliError> {
    let text = load::read_text(file)?;
    if spec::is_sweep(&text) {
        let sweep = spec::parse(&text, file, set, None)?;
        let runs = sweep.runs();
        if let (_, Some(first)) = crate::sweep::invalid_runs(&sweep, 0..runs) {
            return Err(CliError::in_file(file, first));
        }
        return Ok(format!(
            "ok: {}: sweep `{}`: {runs} runs × {} controllers ({}), seed {}",
            file.display(),
            sweep.name,
            sweep.controllers.len(),
            sweep.controller_names().join(", "),
            sweep.seed
        ));
    }
    let scenario = Scenario::from_toml_str_in(&text, crate::load::folder_of(file))
        .map_err(|e| load::file_error(file, &e))?;
    let scenario = overrides::apply(scenario, set, file)?;
    // What `run` and `compare` refuse before time starts.
    scenario
        .check_trace_memory()
        .map_err(|e| load::file_error(file, &e))?;
    Ok(format!(
        "ok: {}: scenario `{}`: {} controllers ({}); {}",
        file.display(),
        scenario.name.clone().unwrap_or_else(|| load::stem(file)),
        scenario.controllers.len(),
        scenario.controller_names().join(", "),
        report::timing_line(&scenario)
    ))
}

/// `tethys check`.
///
/// # Errors
/// The file's error (one file), or a count of invalid files after printing each error.
pub(crate) fn check(args: &CheckArgs, ui: Ui) -> Result<(), CliError> {
    if let [file] = args.files.as_slice() {
        let line = check_file(file, &args.set.set)?;
        ui.print(&format!("{line}\n"));
        return Ok(());
    }
    let mut failed = 0;
    for file in &args.files {
        match check_file(file, &args.set.set) {
            Ok(line) => ui.print(&format!("{line}\n")),
            Err(e) => {
                failed += 1;
                crate::print_error(&e);
            }
        }
    }
    if failed > 0 {
        let verb = if failed == 1 { "is" } else { "are" };
        return Err(CliError::input(format!(
            "{failed} of {} files {verb} invalid",
            args.files.len()
        )));
    }
    Ok(())
}
