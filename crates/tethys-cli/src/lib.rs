//! The `tethys` command line: try the paper's controllers (the CNFT-ASTA controller with its
//! HOSTDO, and the SMC, NSM and NFTSM baselines) on your own arm, gains, references and
//! disturbances, and compare them, without writing Rust.
//!
//! Everything is described in TOML scenario files (`docs/scenarios.md`; examples in
//! `scenarios/`), read and run by `tethys-scenario`, the same code that `cargo xtask repro`
//! uses:
//!
//! - `tethys run SCENARIO.toml [--controller NAME]`: one controller; writes `trace.csv` (the
//!   columns of NOTES 24), `metrics.json` (every metric per joint, the stop reason, timing),
//!   the scenario as run, and SVG figures; prints a summary table;
//! - `tethys compare SCENARIO.toml`: every controller under the same conditions; writes a
//!   Table-2-like `compare.md`, `compare.csv`, one trace per controller and overlay figures;
//! - `tethys sweep SWEEP.toml [--shard I/N] [--threads N]`: a grid or Monte Carlo sweep over
//!   any numeric scenario keys, in parallel, reproducible from its seed whatever the thread
//!   count or sharding; `tethys sweep merge` joins shard files;
//! - `tethys gains`: the gain-condition checker of (10)–(11) ([`gains::GainsArgs`]), which
//!   `cargo xtask gains` runs;
//! - `tethys scenario init [--paper]`: a commented template, or the paper's scenario;
//! - `tethys check FILE…`: validation only.
//!
//! The key design decision is that **bad input never produces output that looks complete**:
//! every error is one line on stderr (`error: <file>: line L, column C: …`) with exit status 1
//! (2 for a malformed command line), outputs are written into a hidden staging folder and
//! moved into place only when everything succeeded, the output folder is created before any
//! simulation runs, and a sweep validates every run's scenario before simulating any.
//!
//! # Example
//!
//! The binary's `main` is [`run_with_args`]:
//!
//! ```
//! let dir = std::env::temp_dir().join(format!("tethys-cli-doc-{}", std::process::id()));
//! let file = dir.join("paper.toml");
//! let file_arg = file.to_str().unwrap();
//! let status = tethys_cli::run_with_args(["tethys", "scenario", "init", "--paper", "--out", file_arg]);
//! assert_eq!(status, 0);
//! assert_eq!(
//!     tethys_scenario::Scenario::from_file(&file).unwrap(),
//!     tethys_scenario::Scenario::paper()
//! );
//!
//! // A second time the file exists: refused, exit status 1.
//! let status = tethys_cli::run_with_args(["tethys", "scenario", "init", "--paper", "--out", file_arg]);
//! assert_eq!(status, 1);
//! # std::fs::remove_dir_all(&dir).unwrap();
//! ```
#![deny(missing_docs)]

/// Entry points for the coverage-guided fuzzer (`fuzz/`, outside the workspace; see
/// `docs/reliability.md`). Each takes arbitrary text and must return without panicking,
/// hanging or printing; an error is a fine outcome.
#[doc(hidden)]
pub mod fuzzing {
    use std::path::Path;

    /// `--set KEY=VALUE` texts, one per line, parsed and applied in order to the paper's
    /// scenario; then the scenario is written and read back, which must give it again.
    ///
    /// # Panics
    /// When a scenario that validated does not read back equal from its own TOML.
    pub fn set_overrides(text: &str) {
        let sets: Vec<_> = text
            .lines()
            .take(8)
            .filter_map(|l| crate::overrides::parse_set(l).ok())
            .collect();
        let file = Path::new("fuzz.toml");
        if let Ok(s) = crate::overrides::apply(tethys_scenario::Scenario::paper(), &sets, file) {
            let back = tethys_scenario::Scenario::from_toml_str(&s.to_toml_string());
            assert_eq!(back.as_ref(), Ok(&s), "a valid scenario does not read back");
        }
    }
}

mod check;
mod cli;
mod compare;
mod error;
pub mod gains;
mod init;
mod inspect;
mod interrupt;
mod load;
mod outdir;
mod overrides;
mod plots;
mod report;
mod run;
mod sweep;
mod ui;

use clap::Parser;
use cli::{Cli, Command, ScenarioCommand, SweepAction};
use error::CliError;
use std::ffi::OsString;
use std::io::Write;
use ui::Ui;

/// Prints `error: <message>` on stderr.
pub(crate) fn print_error(e: &CliError) {
    let _ = writeln!(std::io::stderr().lock(), "error: {e}");
}

/// Runs the command line `args` (the first item is the program name) and returns the exit
/// status: 0 success, 1 bad input or a failed run, 2 a malformed command line.
pub fn run_with_args<I, T>(args: I) -> u8
where
    I: IntoIterator<Item = T>,
    T: Into<OsString> + Clone,
{
    let cli = match Cli::try_parse_from(args) {
        Ok(cli) => cli,
        Err(e) => {
            // --help and --version arrive here too, with status 0.
            let _ = e.print();
            return u8::try_from(e.exit_code()).unwrap_or(error::EXIT_USAGE);
        }
    };
    let ui = Ui { quiet: cli.quiet };
    match dispatch(cli.command, ui) {
        Ok(()) => 0,
        Err(e) => {
            // A signal being handled may be why the command failed (its staging folder was
            // removed): let the handler end the process with its own message.
            interrupt::settle();
            print_error(&e);
            e.code
        }
    }
}

fn dispatch(command: Command, ui: Ui) -> Result<(), CliError> {
    match command {
        Command::Run(args) => run::run(&args, ui),
        Command::Compare(args) => compare::compare(&args, ui),
        Command::Sweep(s) => match s.action {
            Some(SweepAction::Merge(args)) => sweep::merge(&args, ui),
            Some(SweepAction::Plan(args)) => sweep::plan::plan(&args, ui),
            Some(SweepAction::Status(args)) => sweep::status::status(&args, ui),
            None => sweep::run(&s.run, ui),
        },
        Command::Gains(args) => {
            let mut out = std::io::stdout().lock();
            args.run(&mut out)
                .map_err(|e| CliError::usage(format!("tethys gains: {e}")))
        }
        Command::Scenario(ScenarioCommand::Init(args)) => init::init(&args, ui),
        Command::Check(args) => check::check(&args, ui),
        Command::Inspect(args) => inspect::inspect(&args, ui),
    }
}
