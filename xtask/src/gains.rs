//! `cargo xtask gains`: the Lyapunov gain-condition checker of `tethys-gains`.
//!
//! The arguments are parsed by [`tethys_gains::cli::GainsArgs`], the same struct the `tethys`
//! command line embeds. The exit status is 0 whether or not the gains pass, 2 for bad input.

use std::process::ExitCode;

use clap::Parser;
use tethys_gains::cli::GainsArgs;

pub(crate) fn main(args: &[String]) -> ExitCode {
    let argv = std::iter::once("cargo xtask gains".to_owned()).chain(args.iter().cloned());
    let parsed = match GainsArgs::try_parse_from(argv) {
        Ok(parsed) => parsed,
        Err(e) => {
            // `--help` and `--version` also arrive here, with exit code 0.
            let _ = e.print();
            return ExitCode::from(u8::try_from(e.exit_code()).unwrap_or(2));
        }
    };
    match parsed.run(&mut std::io::stdout().lock()) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("cargo xtask gains: error: {e}");
            ExitCode::from(2)
        }
    }
}
