//! `cargo xtask repro`: the paper's Table 2 and Figures 3–7 (not yet implemented).

use std::process::ExitCode;

pub(crate) fn main(_args: &[String]) -> ExitCode {
    eprintln!("cargo xtask repro: not implemented yet");
    ExitCode::from(2)
}
