//! Project automation for Tethys: `cargo xtask repro` and `cargo xtask gains`.
//!
//! xtask itself stays small and builds in debug; the numerics run in the binaries it spawns
//! (`tethys-repro` in release mode, `tethys gains`). Its unit tests hold the tidy test
//! (`tidy`): the rules of `docs/ARCHITECTURE.md` that the manifests and the file tree can show.

use std::path::{Path, PathBuf};
use std::process::ExitCode;

mod gains;
mod repro;
#[cfg(test)]
mod tidy;

/// The workspace root: the parent of this crate's manifest folder.
fn workspace_root() -> PathBuf {
    let manifest = Path::new(env!("CARGO_MANIFEST_DIR"));
    manifest.parent().unwrap_or(manifest).to_path_buf()
}

fn main() -> ExitCode {
    let mut args = std::env::args().skip(1);
    let cmd = args.next();
    let rest: Vec<String> = args.collect();
    match cmd.as_deref() {
        Some("repro") => repro::main(&rest),
        Some("gains") => gains::main(&rest),
        _ => {
            eprintln!("usage: cargo xtask <repro|gains> [OPTIONS]");
            eprintln!(
                "  repro   regenerate the paper's Table 2 and Figures 3-7 into target/repro/"
            );
            eprintln!("  gains   check the Lyapunov gain conditions (10)-(11)");
            ExitCode::from(2)
        }
    }
}
