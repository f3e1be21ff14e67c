//! Project automation for Tethys: `cargo xtask repro` and `cargo xtask gains`.
//!
//! xtask itself stays small and builds in debug; the numerics run in release mode through the
//! crates it calls.

use std::process::ExitCode;

mod gains;
mod repro;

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
