//! `cargo xtask repro [--out DIR] [--quick] [--bless] [--docs]`: the paper's Table 2 and
//! Figures 3–7, regenerated and set beside the paper's numbers.
//!
//! xtask stays small: it runs the `tethys-repro` binary in release mode
//! (`$CARGO run --release -p tethys-repro -- <args>`) from the workspace root, so it works from
//! any directory inside the repository, and passes its exit status on (0: done and the golden
//! metrics match; 1: the golden metrics differ or are missing, fix with `--bless`; 2: usage;
//! 3: the reproduction failed). A relative `--out DIR` is taken relative to the directory
//! `cargo xtask` was started from.

use std::path::Path;
use std::process::{Command, ExitCode};

/// The arguments with relative paths after `--out` and `--golden` made absolute against the
/// caller's directory (the child runs in the workspace root).
fn absolutize(args: &[String]) -> Vec<String> {
    let cwd = std::env::current_dir().ok();
    let mut out = Vec::with_capacity(args.len());
    let mut takes_path = false;
    for arg in args {
        if takes_path {
            let path = Path::new(arg);
            let absolute = match &cwd {
                Some(cwd) if path.is_relative() => cwd.join(path).display().to_string(),
                _ => arg.clone(),
            };
            out.push(absolute);
            takes_path = false;
        } else {
            takes_path = arg == "--out" || arg == "--golden";
            out.push(arg.clone());
        }
    }
    out
}

pub(crate) fn main(args: &[String]) -> ExitCode {
    let cargo = std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into());
    let root = crate::workspace_root();
    let status = Command::new(&cargo)
        .current_dir(&root)
        .args(["run", "--release", "--quiet", "-p", "tethys-repro", "--"])
        .args(absolutize(args))
        .status();
    match status {
        Ok(status) if status.success() => ExitCode::SUCCESS,
        Ok(status) => {
            let code = status
                .code()
                .and_then(|c| u8::try_from(c).ok())
                .unwrap_or(1);
            if code == 1 {
                eprintln!(
                    "cargo xtask repro: the golden metrics differ or are missing; if the change is \
                     intended, run `cargo xtask repro --bless` and commit tests/golden/repro-metrics.json"
                );
            }
            ExitCode::from(code.max(1))
        }
        Err(e) => {
            eprintln!(
                "cargo xtask repro: cannot run {}: {e}",
                Path::new(&cargo).display()
            );
            ExitCode::from(3)
        }
    }
}
