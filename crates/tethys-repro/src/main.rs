//! `tethys-repro`: the binary behind `cargo xtask repro`.
//!
//! ```text
//! tethys-repro [--out DIR] [--quick] [--bless] [--docs] [--golden FILE] [--no-progress]
//! ```
//!
//! Exit status: 0 when everything ran and the golden metrics match (or were blessed); 1 when the
//! golden metrics differ or the golden file is missing; 2 for a usage error; 3 when the
//! reproduction itself failed.

use std::path::PathBuf;
use std::process::ExitCode;
use tethys_repro::{GoldenCheck, ReproError, ReproOptions, run, workspace_root};

const USAGE: &str =
    "usage: tethys-repro [--out DIR] [--quick] [--bless] [--docs] [--golden FILE] [--no-progress]

  --out DIR       write the outputs into DIR (default: target/repro/ of the workspace)
  --quick         skip the sensitivity sweep
  --bless         rewrite the golden metrics file instead of comparing with it
  --docs          also copy table2.md, fig3 and fig5 into docs/ for the README
  --golden FILE   the golden metrics file (default: tests/golden/repro-metrics.json)
  --no-progress   no progress bar for the sweep";

fn parse(args: &[String]) -> Result<Option<ReproOptions>, ReproError> {
    let mut options = ReproOptions::new(&workspace_root());
    let mut it = args.iter();
    while let Some(arg) = it.next() {
        let mut value = |name: &str| {
            it.next()
                .map(PathBuf::from)
                .ok_or_else(|| ReproError::Usage(format!("{name} needs a value\n\n{USAGE}")))
        };
        match arg.as_str() {
            "--out" => options.out_dir = value("--out")?,
            "--golden" => options.golden_path = value("--golden")?,
            "--quick" => options.quick = true,
            "--bless" => options.bless = true,
            "--docs" => options.docs = true,
            "--no-progress" => options.progress = false,
            "-h" | "--help" => return Ok(None),
            other => {
                return Err(ReproError::Usage(format!(
                    "unknown argument `{other}`\n\n{USAGE}"
                )));
            }
        }
    }
    Ok(Some(options))
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let options = match parse(&args) {
        Ok(Some(options)) => options,
        Ok(None) => {
            println!("{USAGE}");
            return ExitCode::SUCCESS;
        }
        Err(e) => {
            eprintln!("tethys-repro: {e}");
            return ExitCode::from(2);
        }
    };
    let results = match run(&options) {
        Ok(results) => results,
        Err(e) => {
            eprintln!("tethys-repro: error: {e}");
            return ExitCode::from(3);
        }
    };
    println!(
        "tethys-repro: wrote {} files into {}",
        results.files.len(),
        options.out_dir.display()
    );
    for f in &results.files {
        println!("  {}", f.display());
    }
    for c in &results.main_claims {
        println!("  {:<18} {}", c.id.key(), c.verdict);
    }
    println!(
        "tethys-repro: wall time {:.2} s; report: {}",
        results.wall_time.as_secs_f64(),
        options.out_dir.join("REPORT.md").display()
    );
    match &results.golden {
        GoldenCheck::Match => {
            println!(
                "tethys-repro: golden metrics match {}",
                results.golden_path.display()
            );
            ExitCode::SUCCESS
        }
        GoldenCheck::Blessed => {
            println!(
                "tethys-repro: golden metrics written to {}",
                results.golden_path.display()
            );
            ExitCode::SUCCESS
        }
        GoldenCheck::Missing => {
            eprintln!(
                "tethys-repro: no golden metrics file at {}; run `cargo xtask repro --bless` to create it",
                results.golden_path.display()
            );
            ExitCode::from(1)
        }
        GoldenCheck::Mismatch(diff) => {
            eprintln!(
                "tethys-repro: the metrics differ from {} (relative tolerance {:e}):",
                results.golden_path.display(),
                tethys_repro::golden::RELATIVE_TOLERANCE
            );
            for d in diff {
                eprintln!("  {d}");
            }
            eprintln!(
                "tethys-repro: if the change is intended, run `cargo xtask repro --bless` and commit the file"
            );
            ExitCode::from(1)
        }
    }
}
