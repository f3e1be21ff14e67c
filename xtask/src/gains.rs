//! `cargo xtask gains`: the gain-condition checker (not yet implemented).

use std::process::ExitCode;

pub(crate) fn main(_args: &[String]) -> ExitCode {
    eprintln!("cargo xtask gains: not implemented yet");
    ExitCode::from(2)
}
