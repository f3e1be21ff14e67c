//! The `tethys` binary: see the library's documentation, `tethys --help`, and
//! `docs/scenarios.md`.

fn main() -> std::process::ExitCode {
    std::process::ExitCode::from(tethys_cli::run_with_args(std::env::args_os()))
}
