//! `cargo xtask gains [FLAGS]`: the Lyapunov gain-condition checker, which is `tethys gains`.
//!
//! xtask stays small: it runs the `tethys` binary (`$CARGO run -p tethys-cli --bin tethys --
//! gains <args>`) from the workspace root, so the flags, defaults and output are the command
//! line's, parsed in one place (`tethys_cli::gains::GainsArgs`). The exit status is passed on:
//! 0 whether or not the gains pass, 2 for bad input.

use std::path::Path;
use std::process::{Command, ExitCode};

pub(crate) fn main(args: &[String]) -> ExitCode {
    let cargo = std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into());
    let status = Command::new(&cargo)
        .current_dir(crate::workspace_root())
        .args([
            "run",
            "--quiet",
            "-p",
            "tethys-cli",
            "--bin",
            "tethys",
            "--",
            "gains",
        ])
        .args(args)
        .status();
    match status {
        Ok(status) => ExitCode::from(
            status
                .code()
                .and_then(|c| u8::try_from(c).ok())
                .unwrap_or(2),
        ),
        Err(e) => {
            eprintln!(
                "cargo xtask gains: cannot run {}: {e}",
                Path::new(&cargo).display()
            );
            ExitCode::from(2)
        }
    }
}
