//! `tethys sweep`: grid and Monte Carlo sweeps over scenario parameters, in parallel, with
//! shards for job arrays, and `tethys sweep merge`.
//!
//! Before any simulation, every run's scenario is built and validated (a drawn value that
//! makes an invalid scenario stops the sweep with a message naming the run, unless
//! `--skip-invalid`). Runs then go in chunks of [`CHUNK`] runs: each chunk runs in parallel
//! (runs and their controllers), and its rows are written in run order, so the output depends
//! on neither the thread count nor the scheduling.

pub(crate) mod manifest;
pub(crate) mod plan;
pub(crate) mod resume;
pub(crate) mod spec;
pub(crate) mod status;
pub(crate) mod table;

use crate::cli::{MergeArgs, Shard, ShardArg, SweepArgs, SweepOptions};
use crate::error::CliError;
use crate::interrupt;
use crate::load;
use crate::outdir::Staging;
use crate::report;
use crate::ui::Ui;
use manifest::{Identity, Manifest};
use rayon::prelude::*;
use spec::SweepSpec;
use std::collections::{BTreeMap, HashSet};
use std::path::{Path, PathBuf};
use std::sync::{Arc, Mutex};
use table::{Layout, Summary};
use tethys_scenario::{RunOptions, Scenario, run_controller_n, with_joint_count};

/// Runs per chunk: the unit of parallel work between two writes of the runs file.
pub(crate) const CHUNK: usize = 256;

/// The file name of the runs of a sweep, or of one shard: `runs.csv`, `runs.shard-I-of-N.csv`.
pub(crate) fn runs_file_name(shard: Option<Shard>) -> String {
    match shard {
        None => "runs.csv".to_owned(),
        Some(s) => format!("runs.shard-{}-of-{}.csv", s.index, s.count),
    }
}

/// The file an interrupted sweep keeps its finished rows in: `runs.partial.csv`,
/// `runs.shard-I-of-N.partial.csv`.
pub(crate) fn partial_runs_file_name(runs_name: &str) -> String {
    let stem = runs_name.strip_suffix(".csv").unwrap_or(runs_name);
    format!("{stem}.partial.csv")
}

/// The rows of a sweep being written: the partial runs file (appended to, every run's rows in
/// one `write` of whole lines), the records of finished runs that wait for an earlier run,
/// and the summary of the rows written.
struct Rows {
    file: Option<std::fs::File>,
    /// The runs still to write, in run order, and how many of them are written.
    order: Vec<u64>,
    next: usize,
    pending: BTreeMap<u64, Vec<Vec<String>>>,
    /// The rows in the file (kept ones included).
    rows: u64,
    summary: Summary,
    layout: Layout,
    /// The first write error.
    error: Option<String>,
}

impl Rows {
    /// Appends the finished runs that come next in run order.
    fn flush(&mut self) {
        while let Some(run) = self.order.get(self.next).copied() {
            let Some(records) = self.pending.remove(&run) else {
                break;
            };
            let Some(file) = self.file.as_mut() else {
                return;
            };
            if let Err(e) = resume::append(file, &records) {
                self.error.get_or_insert(e.to_string());
                self.file = None;
                return;
            }
            for r in &records {
                self.summary.add(&self.layout, r);
            }
            self.rows += records.len() as u64;
            self.next += 1;
        }
    }
}

/// The rows, even after a worker panicked while holding them.
fn lock(rows: &Mutex<Rows>) -> std::sync::MutexGuard<'_, Rows> {
    rows.lock()
        .unwrap_or_else(std::sync::PoisonError::into_inner)
}

/// What a sweep does on SIGINT or SIGTERM ([`interrupt`]): flush the partial runs file (its
/// rows are whole lines of finished runs, in run order; a run still running has none) and
/// record the count in the manifest, so that a shard stopped by Slurm keeps its rows and the
/// same command resumes it.
fn salvage_hook(
    rows: Arc<Mutex<Rows>>,
    manifest: Manifest,
    manifest_path: PathBuf,
    partial: PathBuf,
) -> interrupt::Salvage {
    Box::new(move || {
        let mut rows = lock(&rows);
        let file = rows.file.take()?;
        file.sync_all().ok()?;
        let mut m = manifest.clone();
        m.rows = rows.rows;
        m.owner = None;
        m.write(&manifest_path).ok()?;
        Some(format!(
            "the {} finished rows are in `{}` (the same command resumes the sweep)",
            rows.rows,
            partial.display()
        ))
    })
}

/// Reads the sweep file `file` with the command line's seed and overrides: the sweep and the
/// joint count of its arm.
pub(crate) fn read_spec(
    file: &Path,
    options: &SweepOptions,
) -> Result<(SweepSpec, usize), CliError> {
    let spec = spec::read(file, &options.set.set, options.seed)?;
    let joints = spec
        .base
        .joint_count()
        .map_err(|e| CliError::in_file(file, e))?;
    Ok((spec, joints))
}

/// A sweep's output folder without `--out`: `tethys-out/<sweep>/`.
pub(crate) fn default_out(spec: &SweepSpec) -> PathBuf {
    PathBuf::from("tethys-out").join(load::file_safe(&spec.name))
}

/// A pool of `threads` worker threads (one per core without).
pub(crate) fn thread_pool(threads: Option<u16>) -> Result<rayon::ThreadPool, CliError> {
    let mut b = rayon::ThreadPoolBuilder::new();
    if let Some(n) = threads {
        b = b.num_threads(usize::from(n));
    }
    b.build()
        .map_err(|e| CliError::input(format!("cannot start the worker threads: {e}")))
}

/// The runs among `runs` whose scenario is invalid, each with its message, in run order; and
/// the first message with the count of the others (`… (3 more invalid runs)`).
pub(crate) fn invalid_runs(
    spec: &SweepSpec,
    runs: impl IntoParallelIterator<Item = u64>,
) -> (Vec<(u64, String)>, Option<String>) {
    let invalid: Vec<(u64, String)> = runs
        .into_par_iter()
        .filter_map(|r| {
            spec.scenario(r, &spec.values(r))
                .err()
                .map(|e| (r, e.to_string()))
        })
        .collect();
    let first = invalid.first().map(|(_, first)| match invalid.len() {
        1 => first.clone(),
        n => format!("{first} ({} more invalid runs)", n - 1),
    });
    (invalid, first)
}

/// Phase 1 of a sweep: every run's scenario must be valid. Returns the invalid runs (with
/// `skip_invalid`; without, the first is an error).
pub(crate) fn check_runs(
    spec: &SweepSpec,
    runs: &[u64],
    skip_invalid: bool,
    pool: &rayon::ThreadPool,
    ui: Ui,
    file: &Path,
) -> Result<Vec<(u64, String)>, CliError> {
    let (invalid, first) = pool.install(|| invalid_runs(spec, runs.par_iter().copied()));
    match (first, invalid.first()) {
        (Some(_), Some((_, one))) if skip_invalid => ui.warn(&format!(
            "{} of {} runs make an invalid scenario and are recorded as `invalid` rows; the first: {one}",
            invalid.len(),
            runs.len()
        )),
        (Some(first), _) => {
            return Err(CliError::in_file(
                file,
                format!(
                    "{first}; nothing was run (--skip-invalid records such runs as `invalid` rows)"
                ),
            ));
        }
        _ => {}
    }
    Ok(invalid)
}

/// `I` and `N` of a file named `….shard-I-of-N.csv`.
pub(crate) fn shard_of_file(path: &Path) -> Option<Shard> {
    let name = path.file_name()?.to_str()?;
    let stem = name.strip_suffix(".csv")?;
    let (_, tail) = stem.rsplit_once(".shard-")?;
    let (i, n) = tail.split_once("-of-")?;
    let (index, count) = (i.parse().ok()?, n.parse().ok()?);
    (index < count).then_some(Shard { index, count })
}

/// The records of one run: one per controller.
pub(crate) fn run_records(spec: &SweepSpec, run: u64, joints: usize) -> Vec<Vec<String>> {
    let values = spec.values(run);
    let scenario = spec.scenario(run, &values);
    let lead = |c: &tethys_scenario::ControllerSpec| {
        let mut r = vec![
            run.to_string(),
            c.name.clone(),
            c.kind().as_str().to_owned(),
            c.compensate.to_string(),
        ];
        r.extend(values.iter().map(|v| report::cell(Some(*v))));
        r
    };
    let blank = report::metric_columns_for(joints).len() + 2;
    match scenario {
        Err(message) => spec
            .controllers
            .iter()
            .filter_map(|i| spec.base.controllers.get(*i))
            .map(|c| {
                let mut r = lead(c);
                r.push("invalid".to_owned());
                r.extend(std::iter::repeat_n(String::new(), blank));
                r.push(message.to_string());
                r
            })
            .collect(),
        Ok(s) => spec
            .controllers
            .par_iter()
            .filter_map(|i| s.controllers.get(*i).map(|c| (*i, c)))
            .map(|(i, c)| {
                with_joint_count!(joints, N => run_record::<N>(&s, i, lead(c)), else {
                    let mut r = lead(c);
                    r.push("failed".to_owned());
                    r.extend(std::iter::repeat_n(String::new(), blank));
                    r.push(format!("the arm has N = {joints} joints; tethys supports 1 to 7"));
                    r
                })
            })
            .collect(),
    }
}

fn run_record<const N: usize>(s: &Scenario, index: usize, mut record: Vec<String>) -> Vec<String> {
    match run_controller_n::<N>(s, index, &RunOptions::metrics_only()) {
        Ok(out) => {
            record.push(report::status(&out.outcome).to_owned());
            record.push(report::cell(Some(report::stop_time(&out.outcome))));
            record.push(out.outcome.samples.to_string());
            record.extend(
                report::metric_cells(&out.metrics)
                    .into_iter()
                    .map(report::cell),
            );
            let message = match out.outcome.stop {
                tethys_sim::StopReason::Completed => String::new(),
                stop => stop.to_string(),
            };
            record.push(message);
        }
        Err(e) => {
            record.push("failed".to_owned());
            record.extend(std::iter::repeat_n(
                String::new(),
                report::metric_columns::<N>().len() + 2,
            ));
            record.push(e.to_string());
        }
    }
    record
}

/// `tethys sweep <SWEEP.toml>`.
///
/// # Errors
/// A bad sweep file, an unwritable output folder, an invalid run (without `--skip-invalid`),
/// `--shard auto/N` outside a job array, partial rows of another sweep in the folder.
pub(crate) fn run(args: &SweepArgs, ui: Ui) -> Result<(), CliError> {
    let Some(file) = args.sweep.as_deref() else {
        return Err(CliError::usage(
            "tethys sweep needs a sweep file (or `merge`, `plan`, `status`)",
        ));
    };
    let shard = args.shard.map(ShardArg::resolve).transpose()?;
    let (spec, joints) = read_spec(file, &args.options)?;
    let total = spec.runs();
    let runs = spec.runs_of(shard);
    let out = args.out.clone().unwrap_or_else(|| default_out(&spec));
    let identity = Identity::of(&spec, file, &args.options.set.set);
    let mut staging = Staging::create(&out)?;
    let pool = thread_pool(args.threads)?;
    let started = std::time::Instant::now();
    let controllers = spec.controllers.len();
    let shard_note = shard.map_or_else(String::new, |s| {
        format!(
            ", shard {}/{} (0-based): {} of them",
            s.index,
            s.count,
            runs.len()
        )
    });
    ui.note(&format!(
        "sweep `{}`: {total} runs × {controllers} controllers{shard_note}, seed {}",
        spec.name, spec.seed
    ));
    let invalid = check_runs(&spec, &runs, args.options.skip_invalid, &pool, ui, file)?;

    // Phase 2: take over the rows of an interrupted run of the same sweep, then run the
    // others, appending their rows in run order.
    let parameters = spec.parameters();
    let header = table::header(&parameters, joints);
    let layout = Layout::of(&header).map_err(CliError::input)?;
    let runs_name = runs_file_name(shard);
    let partial_path = out.join(partial_runs_file_name(&runs_name));
    let manifest_name = manifest::manifest_file_name(&runs_name);
    let manifest_path = out.join(&manifest_name);
    let write_error = |e: &dyn std::fmt::Display| {
        CliError::input(format!("cannot write `{}`: {e}", partial_path.display()))
    };
    let per_run = controllers as u64;
    let mut manifest = Manifest {
        identity,
        shard,
        shard_runs: runs.len() as u64,
        rows_expected: runs.len() as u64 * per_run,
        complete: false,
        rows: 0,
        runs_file: runs_name.clone(),
        runs_sha256: None,
        owner: Some((crate::outdir::host(), std::process::id())),
        argv: std::env::args_os()
            .map(|a| a.to_string_lossy().into_owned())
            .collect(),
    };
    let names = spec.controller_names();
    let kept = resume::take_over(
        &partial_path,
        &manifest_path,
        &manifest,
        &header,
        &runs,
        &names,
    )?;
    manifest.rows = kept.records.len() as u64;
    manifest.write(&manifest_path)?;
    let partial_file =
        resume::open(&partial_path, &header, kept.bytes).map_err(|e| write_error(&e))?;
    let to_run = &runs[kept.runs..];
    if kept.runs > 0 {
        let what = shard.map_or_else(
            || "the sweep".to_owned(),
            |s| format!("shard {}/{}", s.index, s.count),
        );
        ui.note(&format!(
            "resuming {what}: kept the {} finished run{} in `{}` ({}); running the other {} ({})",
            kept.runs,
            if kept.runs == 1 { "" } else { "s" },
            partial_path.display(),
            resume::runs_list(&runs[..kept.runs]),
            to_run.len(),
            resume::runs_list(to_run),
        ));
    }
    let mut summary = Summary::new(&layout);
    for r in &kept.records {
        summary.add(&layout, r);
    }
    let rows = Arc::new(Mutex::new(Rows {
        file: Some(partial_file),
        order: to_run.to_vec(),
        next: 0,
        pending: BTreeMap::new(),
        rows: manifest.rows,
        summary,
        layout,
        error: None,
    }));
    let salvage = interrupt::register_salvage(salvage_hook(
        Arc::clone(&rows),
        manifest.clone(),
        manifest_path.clone(),
        partial_path.clone(),
    ));
    let bar = ui.progress(
        u64::try_from(runs.len() * controllers).unwrap_or(u64::MAX),
        "runs × controllers",
    );
    bar.inc(manifest.rows);
    for chunk in to_run.chunks(CHUNK) {
        pool.install(|| {
            chunk.par_iter().for_each(|&r| {
                let recs = run_records(&spec, r, joints);
                bar.inc(u64::try_from(recs.len()).unwrap_or(0));
                let mut rows = lock(&rows);
                rows.pending.insert(r, recs);
                rows.flush();
            });
        });
        if let Some(e) = lock(&rows).error.clone() {
            return Err(write_error(&e));
        }
    }
    bar.finish_and_clear();
    let (partial_file, summary, written_rows) = {
        let mut rows = lock(&rows);
        let summary = Summary::new(&rows.layout);
        (
            rows.file.take(),
            std::mem::replace(&mut rows.summary, summary),
            rows.rows,
        )
    };
    drop(salvage);
    let Some(partial_file) = partial_file else {
        return Err(write_error(&"interrupted"));
    };
    partial_file.sync_all().map_err(|e| write_error(&e))?;
    drop(partial_file);

    // The runs file moves into place, then its manifest says it is complete.
    let runs_path = out.join(&runs_name);
    {
        let _hold = interrupt::hold();
        let bytes = std::fs::read(&partial_path).map_err(|e| write_error(&e))?;
        manifest.runs_sha256 = Some(manifest::sha256(&bytes));
        manifest.complete = true;
        manifest.rows = written_rows;
        manifest.owner = None;
        std::fs::rename(&partial_path, &runs_path)
            .map_err(|e| CliError::io("cannot move the output into place:", &runs_path, &e))?;
        manifest.write(&manifest_path)?;
    }

    let mut written = vec![runs_path, manifest_path];
    if shard.is_none() {
        let csv = summary
            .to_csv()
            .map_err(|e| CliError::input(format!("cannot write the summary: {e}")))?;
        staging.write("summary.csv", &csv)?;
        let about = format!(
            "Sweep `{}` of {} (sweep file `{}`), seed {}: {total} runs ({}), controllers: {}.",
            spec.name,
            spec.scenario_file.as_ref().map_or_else(
                || "an inline scenario".to_owned(),
                |p| format!("`{}`", p.display())
            ),
            file.display(),
            spec.seed,
            describe_runs(&spec),
            spec.controller_names().join(", "),
        );
        staging.write(
            "summary.md",
            summary.to_markdown("Sweep summary", &about).as_bytes(),
        )?;
    }
    written.extend(staging.commit(&["summary.md"])?);
    let elapsed = started.elapsed().as_secs_f64();
    if shard.is_none() {
        ui.print(&summary.to_text());
    }
    ui.print(&format!(
        "{} runs × {controllers} controllers in {} s; wrote {}\n",
        to_run.len(),
        report::seconds(elapsed),
        list(&out, &written)
    ));
    if !invalid.is_empty() {
        ui.warn(&format!(
            "{} runs were invalid (status `invalid`)",
            invalid.len()
        ));
    }
    Ok(())
}

/// `5 grid points × 8 draws` and the like.
fn describe_runs(spec: &SweepSpec) -> String {
    let grid: Vec<String> = spec
        .grid
        .iter()
        .map(|a| format!("{} ({} values)", a.path, a.values.len()))
        .collect();
    let random: Vec<&str> = spec.random.iter().map(|r| r.path.as_str()).collect();
    let mut parts = Vec::new();
    if !grid.is_empty() {
        parts.push(format!("grid over {}", grid.join(" × ")));
    }
    if spec.runs_per_point > 1 || !random.is_empty() {
        let over = if random.is_empty() {
            String::new()
        } else {
            format!(" of {}", random.join(", "))
        };
        parts.push(format!("{} Monte Carlo draws{over}", spec.runs_per_point));
        if !grid.is_empty() {
            parts.push("at every grid point".to_owned());
        }
    }
    parts.join(", ")
}

/// `DIR/: a, b, c`.
pub(crate) fn list(dir: &Path, written: &[PathBuf]) -> String {
    let names: Vec<String> = written
        .iter()
        .filter_map(|p| p.file_name())
        .map(|n| n.to_string_lossy().into_owned())
        .collect();
    format!(
        "{}/: {}",
        dir.display().to_string().trim_end_matches('/'),
        names.join(", ")
    )
}

/// What one shard file holds.
struct ShardFile {
    path: PathBuf,
    manifest: Manifest,
    header: Vec<String>,
    records: Vec<(u64, Vec<String>)>,
}

/// Reads the shard file `path` and its manifest: it must be a complete shard, its bytes those
/// the manifest records.
fn read_shard(path: &Path) -> Result<ShardFile, CliError> {
    let manifest_path = manifest::manifest_path(path);
    let bytes = std::fs::read(path)
        .map_err(|e| CliError::in_file(path, format!("cannot read the file: {e}")))?;
    let Some(manifest) = Manifest::read(&manifest_path)? else {
        return Err(CliError::in_file(
            path,
            format!(
                "it is not a shard of `tethys sweep`: there is no manifest `{}` beside it \
                 (every shard and runs file has one; keep it with the file when you move it)",
                manifest_path.display()
            ),
        ));
    };
    let s = manifest.shard_or_whole();
    if !manifest.complete {
        return Err(CliError::in_file(
            path,
            format!(
                "shard {} of {} is incomplete ({} of {} rows; it was stopped, or is still \
                 running): run it again with the same command to complete it",
                s.index, s.count, manifest.rows, manifest.rows_expected
            ),
        ));
    }
    if manifest.runs_sha256.as_deref() != Some(manifest::sha256(&bytes).as_str()) {
        return Err(CliError::in_file(
            path,
            format!(
                "its rows are not those its manifest `{}` records (the file was truncated, \
                 edited, or replaced); run shard {} of {} again",
                manifest_path.display(),
                s.index,
                s.count
            ),
        ));
    }
    let mut reader = csv::ReaderBuilder::new()
        .has_headers(true)
        .from_reader(bytes.as_slice());
    let header: Vec<String> = reader
        .headers()
        .map_err(|e| CliError::in_file(path, format!("cannot read the header: {e}")))?
        .iter()
        .map(str::to_owned)
        .collect();
    Layout::of(&header).map_err(|e| CliError::in_file(path, e))?;
    let mut records = Vec::new();
    for (line, rec) in reader.records().enumerate() {
        let rec = rec.map_err(|e| CliError::in_file(path, format!("line {}: {e}", line + 2)))?;
        let run: u64 = rec.get(0).unwrap_or_default().parse().map_err(|_| {
            CliError::in_file(
                path,
                format!(
                    "line {}: the run index `{}` is not a number",
                    line + 2,
                    rec.get(0).unwrap_or_default()
                ),
            )
        })?;
        records.push((run, rec.iter().map(str::to_owned).collect()));
    }
    Ok(ShardFile {
        path: path.to_path_buf(),
        manifest,
        header,
        records,
    })
}

/// `tethys sweep merge`.
///
/// # Errors
/// Files that are not complete shards of one sweep, missing or duplicate shards, missing
/// runs, an unwritable output.
pub(crate) fn merge(args: &MergeArgs, ui: Ui) -> Result<(), CliError> {
    let (inputs, out) = match args.files.as_slice() {
        [dir] if dir.is_dir() => {
            let folder = status::scan(dir)?;
            if !folder.all_complete() {
                ui.print_err(&folder.report());
                return Err(CliError::input(folder.not_complete_message()));
            }
            let out = args.out.clone().unwrap_or_else(|| dir.join("runs.csv"));
            (folder.complete_files(), out)
        }
        files => {
            if let Some(dir) = files.iter().find(|f| f.is_dir()) {
                return Err(CliError::usage(format!(
                    "`{}` is a folder: give either one folder (every shard in it) or shard files",
                    dir.display()
                )));
            }
            let Some(out) = args.out.clone() else {
                return Err(CliError::usage(
                    "tethys sweep merge FILES… needs --out (the merged runs file)",
                ));
            };
            (files.to_vec(), out)
        }
    };
    if out.is_dir() {
        return Err(CliError::input(format!(
            "`{}` is a folder; --out takes the name of the merged runs file, for example {}/runs.csv",
            out.display(),
            out.display()
        )));
    }
    let mut files: Vec<ShardFile> = Vec::new();
    for path in &inputs {
        let f = read_shard(path)?;
        if let Some(first) = files.first() {
            if let Some(d) = first.manifest.identity.difference(&f.manifest.identity) {
                return Err(CliError::in_file(
                    path,
                    format!(
                        "it is a shard of another sweep than `{}`: {d}",
                        first.path.display()
                    ),
                ));
            }
            if first.header != f.header {
                return Err(CliError::in_file(
                    path,
                    format!(
                        "its header differs from that of `{}` (were they made by the same sweep file?)",
                        first.path.display()
                    ),
                ));
            }
        }
        files.push(f);
    }
    let Some(first) = files.first() else {
        return Err(CliError::usage(
            "tethys sweep merge needs at least one file",
        ));
    };
    let total = first.manifest.identity.runs_total;
    if let Some(n) = args.runs
        && n != total
    {
        return Err(CliError::input(format!(
            "--runs {n}, but the shards' manifests say the sweep has {total} runs"
        )));
    }
    let header = first.header.clone();
    let layout = Layout::of(&header).map_err(CliError::input)?;
    check_shards(&files)?;

    // Duplicates, then sort by run (stable: controllers stay in file order).
    let mut seen: HashSet<(u64, String)> = HashSet::new();
    let mut rows: Vec<(u64, &Vec<String>, &Path)> = Vec::new();
    for f in &files {
        for (run, rec) in &f.records {
            let controller = rec.get(1).cloned().unwrap_or_default();
            if !seen.insert((*run, controller.clone())) {
                return Err(CliError::in_file(
                    &f.path,
                    format!(
                        "run {run}, controller `{controller}` appears twice (is a shard file given twice?)"
                    ),
                ));
            }
            rows.push((*run, rec, &f.path));
        }
    }
    rows.sort_by_key(|(run, _, _)| *run);
    check_complete(&rows, Some(total))?;

    let dir = match out.parent() {
        Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
        _ => PathBuf::from("."),
    };
    let name = out
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .ok_or_else(|| CliError::input(format!("`{}` is not a file name", out.display())))?;
    if !args.no_summary && (name == "summary.csv" || name == "summary.md") {
        return Err(CliError::input(format!(
            "--out `{name}` would be overwritten by the summary written beside it; choose another name (or --no-summary)"
        )));
    }
    let mut staging = Staging::create(&dir)?;
    let mut w = table::csv_writer(Vec::new());
    let mut summary = Summary::new(&layout);
    let csv_error =
        |e: csv::Error| CliError::input(format!("cannot write `{}`: {e}", out.display()));
    w.write_record(&header).map_err(csv_error)?;
    for (_, rec, _) in &rows {
        w.write_record(*rec).map_err(csv_error)?;
        summary.add(&layout, rec);
    }
    let bytes = w
        .into_inner()
        .map_err(|e| csv_error(csv::Error::from(e.into_error())))?;
    staging.write(&name, &bytes)?;
    let mut last = vec![name.clone()];
    if !args.no_summary {
        staging.write("summary.csv", &summary.to_csv().map_err(csv_error)?)?;
        let about = format!(
            "Merged from {} files ({}): {} runs.",
            files.len(),
            files
                .iter()
                .map(|f| format!("`{}`", f.path.display()))
                .collect::<Vec<_>>()
                .join(", "),
            summary.run_count()
        );
        staging.write(
            "summary.md",
            summary.to_markdown("Sweep summary", &about).as_bytes(),
        )?;
        last.push("summary.md".to_owned());
    }
    let last: Vec<&str> = last.iter().map(String::as_str).collect();
    let written = staging.commit(&last)?;
    if !args.no_summary {
        ui.print(&summary.to_text());
    }
    ui.print(&format!(
        "merged {} rows ({} runs) from {} files; wrote {}\n",
        rows.len(),
        summary.run_count(),
        files.len(),
        list(&dir, &written)
    ));
    Ok(())
}

/// The shards of the manifests: the same N, every shard exactly once, and every row in its
/// own shard.
fn check_shards(files: &[ShardFile]) -> Result<(), CliError> {
    let shards: Vec<Shard> = files.iter().map(|f| f.manifest.shard_or_whole()).collect();
    let Some(count) = shards.first().map(|s| s.count) else {
        return Ok(());
    };
    for (f, s) in files.iter().zip(&shards) {
        if s.count != count {
            return Err(CliError::in_file(
                &f.path,
                format!(
                    "it is shard {} of {}, the others are of {count}",
                    s.index, s.count
                ),
            ));
        }
        if let Some((run, _)) = f.records.iter().find(|(r, _)| !s.contains(*r)) {
            return Err(CliError::in_file(
                &f.path,
                format!(
                    "run {run} does not belong to shard {} of {count} (run mod {count} = {})",
                    s.index,
                    run % count
                ),
            ));
        }
    }
    for i in 0..count {
        let given: Vec<&ShardFile> = files
            .iter()
            .zip(&shards)
            .filter(|(_, s)| s.index == i)
            .map(|(f, _)| f)
            .collect();
        if given.is_empty() {
            return Err(CliError::input(format!(
                "shard {i} of {count} is missing (runs.shard-{i}-of-{count}.csv): give every shard, 0 … {}",
                count - 1
            )));
        }
        if given.len() > 1 {
            let paths: Vec<String> = given
                .iter()
                .map(|f| format!("`{}`", f.path.display()))
                .collect();
            return Err(CliError::input(format!(
                "shard {i} of {count} is given {} times ({})",
                given.len(),
                paths.join(", ")
            )));
        }
    }
    Ok(())
}

/// Every run from 0 to the last (or to `runs − 1`) is there, each with every controller.
fn check_complete(rows: &[(u64, &Vec<String>, &Path)], runs: Option<u64>) -> Result<(), CliError> {
    let last = rows.last().map(|(r, _, _)| *r);
    if let (Some(n), Some(last)) = (runs, last)
        && last >= n
    {
        return Err(CliError::input(format!(
            "run {last} is beyond --runs {n} (runs are numbered from 0)"
        )));
    }
    let end = runs.or(last.map(|l| l + 1)).unwrap_or(0);
    let mut controllers: Vec<&str> = Vec::new();
    let mut i = 0;
    let mut expected = 0u64;
    let mut missing: Vec<u64> = Vec::new();
    while expected < end {
        let start = i;
        while i < rows.len() && rows[i].0 == expected {
            i += 1;
        }
        let here: Vec<&str> = rows[start..i]
            .iter()
            .map(|(_, r, _)| r.get(1).map_or("", String::as_str))
            .collect();
        if here.is_empty() {
            missing.push(expected);
        } else if controllers.is_empty() {
            controllers = here;
        } else if let Some(c) = controllers.iter().find(|c| !here.contains(c)) {
            let path = rows[start].2;
            return Err(CliError::in_file(
                path,
                format!("run {expected} has no row for controller `{c}`"),
            ));
        } else if let Some(c) = here.iter().find(|c| !controllers.contains(c)) {
            let path = rows[start].2;
            return Err(CliError::in_file(
                path,
                format!(
                    "run {expected} has a row for controller `{c}`, which the other runs do not have"
                ),
            ));
        }
        expected += 1;
    }
    if let Some(first) = missing.first() {
        let shown: Vec<String> = missing.iter().take(8).map(u64::to_string).collect();
        let more = if missing.len() > 8 { ", …" } else { "" };
        return Err(CliError::input(format!(
            "{} runs are missing (the first is run {first}): {}{more}",
            missing.len(),
            shown.join(", ")
        )));
    }
    Ok(())
}

#[cfg(test)]
mod tests;
