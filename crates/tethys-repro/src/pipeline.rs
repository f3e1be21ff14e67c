//! The whole reproduction, step by step: the scenarios, the runs, the files.

use crate::claims::{ClaimResult, judge};
use crate::error::ReproError;
use crate::experiment::{Experiment, run_experiment};
use crate::figures::write_figures;
use crate::golden::{GoldenCheck, check_or_bless};
use crate::report::report_markdown;
use crate::sweep::{Sensitivity, SweepResults, run_sweep, sweep_file};
use crate::tables;
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};
use tethys_scenario::{ControllerKind, ControllerSpec, Scenario};
use tethys_sim::{Sample, write_trace_csv};

/// The nominal-mass factor of the mismatch experiment.
pub const MISMATCH_MASS_FACTOR: f64 = 0.8;

/// The path of the workspace root, as this crate was compiled.
#[must_use]
pub fn workspace_root() -> PathBuf {
    let manifest = Path::new(env!("CARGO_MANIFEST_DIR"));
    manifest
        .parent()
        .and_then(Path::parent)
        .map_or_else(|| manifest.to_path_buf(), Path::to_path_buf)
}

/// What to do.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ReproOptions {
    /// Where the outputs go (default `target/repro/` of the workspace).
    pub out_dir: PathBuf,
    /// Skip the sensitivity sweep.
    pub quick: bool,
    /// Rewrite the golden file instead of comparing with it.
    pub bless: bool,
    /// Also copy `table2.md`, Figure 3 and Figure 5 into `docs_dir`.
    pub docs: bool,
    /// The golden file (default `tests/golden/repro-metrics.json` of the workspace).
    pub golden_path: PathBuf,
    /// The sensitivity sweep's file (default `scenarios/sweeps/sensitivity.toml` of the
    /// workspace).
    pub sweep_path: PathBuf,
    /// The documentation folder (default `docs/` of the workspace).
    pub docs_dir: PathBuf,
    /// Show a progress bar for the sweep (when stderr is a terminal).
    pub progress: bool,
}

impl ReproOptions {
    /// The defaults, relative to the workspace root `root`.
    #[must_use]
    pub fn new(root: &Path) -> Self {
        Self {
            out_dir: root.join("target").join("repro"),
            quick: false,
            bless: false,
            docs: false,
            golden_path: root.join("tests").join("golden").join("repro-metrics.json"),
            sweep_path: sweep_file(root),
            docs_dir: root.join("docs"),
            progress: true,
        }
    }
}

/// The reproduction scenario (NOTES 22): [`Scenario::paper`].
#[must_use]
pub fn reproduction_scenario() -> Scenario {
    Scenario::paper()
}

/// The reproduction scenario with nominal masses `factor` × the true ones.
///
/// # Errors
///
/// [`ReproError::Scenario`] if the factor is rejected.
pub fn mismatch_scenario(factor: f64) -> Result<Scenario, ReproError> {
    Ok(reproduction_scenario().with_override("nominal.mass_factor", factor)?)
}

/// `base` with the ablation's four controllers: NFTSM without and with HOSTDO compensation,
/// CNFT-ASTA without and with it.
#[must_use]
pub fn ablation_scenario(base: &Scenario) -> Scenario {
    let variant = |kind: ControllerKind, compensate: bool, name: &str| {
        let mut spec = ControllerSpec::paper(kind);
        spec.compensate = compensate;
        name.clone_into(&mut spec.name);
        spec
    };
    let mut s = base.clone();
    s.controllers = vec![
        variant(ControllerKind::Nftsm, false, "nftsm"),
        variant(ControllerKind::Nftsm, true, "nftsm-hostdo"),
        variant(ControllerKind::CnftAsta, false, "cnft-asta-no-hostdo"),
        variant(ControllerKind::CnftAsta, true, "cnft-asta"),
    ];
    s
}

/// Everything the reproduction computed.
#[derive(Clone, Debug)]
pub struct ReproResults {
    /// The reproduction scenario (Table 2).
    pub main: Experiment,
    /// Its claims.
    pub main_claims: Vec<ClaimResult>,
    /// Nominal masses × [`MISMATCH_MASS_FACTOR`].
    pub mismatch: Experiment,
    /// Its claims.
    pub mismatch_claims: Vec<ClaimResult>,
    /// The ablation on the reproduction scenario.
    pub ablation: Experiment,
    /// The ablation with the mass mismatch.
    pub ablation_mismatch: Experiment,
    /// The sweep, unless `--quick`.
    pub sweep: Option<SweepResults>,
    /// The gain-condition report for Table 1, as text.
    pub gains_text: String,
    /// Its summary lines.
    pub gains_summary: Vec<String>,
    /// The golden-file comparison.
    pub golden: GoldenCheck,
    /// The golden file's path.
    pub golden_path: PathBuf,
    /// The wall time up to writing the report.
    pub wall_time: Duration,
    /// The wall time of the sweep alone.
    pub sweep_time: Option<Duration>,
    /// Every file written, in order.
    pub files: Vec<PathBuf>,
}

/// The trace file names, in the scenario's controller order.
pub const TRACE_FILES: [(ControllerKind, &str); 4] = [
    (ControllerKind::Smc, "trace_smc.csv"),
    (ControllerKind::Nsm, "trace_nsm.csv"),
    (ControllerKind::Nftsm, "trace_nftsm.csv"),
    (ControllerKind::CnftAsta, "trace_proposed.csv"),
];

fn write_file(path: &Path, text: &str, files: &mut Vec<PathBuf>) -> Result<(), ReproError> {
    std::fs::write(path, text).map_err(ReproError::io(path))?;
    files.push(path.to_path_buf());
    Ok(())
}

fn write_traces(
    dir: &Path,
    experiment: &Experiment,
    traces: &[Vec<Sample<2>>],
    files: &mut Vec<PathBuf>,
) -> Result<(), ReproError> {
    for (r, samples) in experiment.results.iter().zip(traces) {
        let Some((_, file)) = TRACE_FILES.iter().find(|(k, _)| *k == r.kind) else {
            continue;
        };
        let path = dir.join(file);
        let f = std::fs::File::create(&path).map_err(ReproError::io(&path))?;
        write_trace_csv(std::io::BufWriter::new(f), samples).map_err(ReproError::io(&path))?;
        files.push(path);
    }
    Ok(())
}

/// The gain-condition report for Table 1 (NOTES 16): the default operating range
/// `|ė_i| ∈ [0.01, 1]` rad/s, δ = 1, at the switching value α = β = 0.5.
///
/// # Errors
///
/// [`ReproError::Gains`] if the checker rejects its input.
pub fn table1_gain_report() -> Result<tethys_gains::Report, ReproError> {
    Ok(tethys_gains::Report::for_operating_range(
        tethys_gains::OperatingRange::paper_default(),
        tethys_gains::DEFAULT_DELTA,
        tethys_gains::Gains::table1_switch(),
        tethys_gains::DEFAULT_MARGIN,
    )?)
}

/// Runs the whole reproduction and writes every output file.
///
/// # Errors
///
/// Any [`ReproError`]: a scenario, a figure, a file. A golden mismatch is not an error; see
/// [`ReproResults::golden`].
pub fn run(options: &ReproOptions) -> Result<ReproResults, ReproError> {
    let start = Instant::now();
    let dir = &options.out_dir;
    std::fs::create_dir_all(dir).map_err(ReproError::io(dir))?;
    let mut files = Vec::new();

    // The reproduction scenario, with traces.
    let (main, traces) = run_experiment(&reproduction_scenario(), true)?;
    let main_claims = judge(&main);
    write_traces(dir, &main, &traces, &mut files)?;
    files.extend(write_figures(dir, &main, &traces)?);
    drop(traces);

    let table2_md = format!(
        "{}\n{}",
        tables::table2_markdown(&main),
        tables::eci_percent_markdown(&main)
    );
    write_file(&dir.join("table2.md"), &table2_md, &mut files)?;
    write_file(
        &dir.join("table2.csv"),
        &tables::table2_csv(&main),
        &mut files,
    )?;

    // Mass mismatch and ablations.
    let mismatch_scn = mismatch_scenario(MISMATCH_MASS_FACTOR)?;
    let (mismatch, _) = run_experiment(&mismatch_scn, false)?;
    let mismatch_claims = judge(&mismatch);
    let (ablation, _) = run_experiment(&ablation_scenario(&reproduction_scenario()), false)?;
    let (ablation_mismatch, _) = run_experiment(&ablation_scenario(&mismatch_scn), false)?;

    // The sweep.
    let (sweep, sweep_time) = if options.quick {
        (None, None)
    } else {
        let t = Instant::now();
        let sweep = Sensitivity::read(&options.sweep_path)?;
        let rows = run_sweep(&sweep, options.progress)?;
        let elapsed = t.elapsed();
        write_file(
            &dir.join("sweep.csv"),
            &tables::sweep_csv(&rows),
            &mut files,
        )?;
        (Some(SweepResults { sweep, rows }), Some(elapsed))
    };

    // Gains, golden.
    let gains = table1_gain_report()?;
    let golden = check_or_bless(&main, &options.golden_path, options.bless)?;
    if options.bless {
        files.push(options.golden_path.clone());
    }

    let mut results = ReproResults {
        main,
        main_claims,
        mismatch,
        mismatch_claims,
        ablation,
        ablation_mismatch,
        sweep,
        gains_text: gains.render_text(),
        gains_summary: gains.summary.clone(),
        golden,
        golden_path: options.golden_path.clone(),
        wall_time: Duration::ZERO,
        sweep_time,
        files,
    };

    if options.docs {
        let figures = options.docs_dir.join("figures");
        std::fs::create_dir_all(&figures).map_err(ReproError::io(&figures))?;
        let docs_table = format!(
            "<!-- Generated by `cargo xtask repro --docs`; do not edit by hand. -->\n\n\
             # Table 2, reproduced\n\n\
             Our metrics for the reproduction scenario (NOTES 22: T = 20 s, Ts = 0.01 s, q(0) = (0.15, 0.15) rad, \
             nominal model = true model; these settings are the project's choice, the paper states none) beside the \
             paper's printed Table 2, with the ratio ours/paper. Sums run over the N = 2000 controller samples (eq. (32)).\n\n{table2_md}"
        );
        let path = options.docs_dir.join("table2.md");
        write_file(&path, &docs_table, &mut results.files)?;
        for name in ["fig3_tracking.svg", "fig5_errors.svg"] {
            let (from, to) = (dir.join(name), figures.join(name));
            std::fs::copy(&from, &to).map_err(ReproError::io(&to))?;
            results.files.push(to);
        }
    }

    results.wall_time = start.elapsed();
    let report_path = dir.join("REPORT.md");
    results.files.push(report_path.clone());
    let report = report_markdown(&results);
    std::fs::write(&report_path, report).map_err(ReproError::io(&report_path))?;
    Ok(results)
}
