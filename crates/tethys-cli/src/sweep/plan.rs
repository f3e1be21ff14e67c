//! `tethys sweep plan`: a ready-to-submit folder for a sharded sweep, and its cost.
//!
//! `--emit slurm` writes `OUT/slurm/`: `shards.sbatch` (a job array, `--array=0-(N−1)`, each
//! task `tethys sweep … --shard auto/N --out OUT`, its log in `logs/`), `merge.sbatch`
//! (`tethys sweep merge OUT`, which fails with the missing or incomplete shards and the
//! command that resubmits exactly those), `submit.sh` (both jobs, the merge with
//! `--dependency=afterany:<array>`; `submit.sh 1,3` resubmits shards 1 and 3 and a new merge),
//! `README.md` and `plan.json`. `--emit parallel` writes `OUT/parallel/` for GNU parallel in
//! one allocation (`--joblog`, `--resume`).
//!
//! **Quoting.** Every path, name and argument written into a script is quoted for the shell
//! ([`shell_quote`]): single quotes, with `'` written `'\''`. Text that goes into `#SBATCH`
//! lines or comments, which the shell does not read but Slurm does, is limited to safe
//! characters (names) or checked (`--mem`, `--time`, `--partition`, `--account`), so no
//! sweep, scenario or folder name can run a command or add a line.

use super::spec;
use crate::cli::{Emit, PlanArgs};
use crate::error::CliError;
use crate::ui::Ui;
use std::fmt::Write as _;
use std::path::Path;

/// `text` as one shell word: as is when it has only characters no shell treats specially,
/// else in single quotes (a `'` inside becomes `'\''`).
pub(crate) fn shell_quote(text: &str) -> String {
    let plain = !text.is_empty()
        && text
            .chars()
            .all(|c| c.is_ascii_alphanumeric() || "_-./:=@%+,".contains(c));
    if plain {
        text.to_owned()
    } else {
        format!("'{}'", text.replace('\'', r"'\''"))
    }
}

/// A time limit as sbatch takes it (`M`, `M:S`, `H:M:S`, `D-H`, `D-H:M`, `D-H:M:S`), in
/// seconds.
///
/// # Errors
/// A message saying which forms are accepted.
pub(crate) fn parse_slurm_time(text: &str) -> Result<u64, String> {
    let bad = || {
        format!(
            "`{text}` is not a Slurm time limit (minutes, MM:SS, HH:MM:SS, D-HH, D-HH:MM or \
             D-HH:MM:SS)"
        )
    };
    let number = |t: &str| -> Result<u64, String> {
        if t.is_empty() || !t.chars().all(|c| c.is_ascii_digit()) {
            return Err(bad());
        }
        t.parse().map_err(|_| bad())
    };
    let (days, rest) = match text.split_once('-') {
        Some((d, r)) => (Some(number(d)?), r),
        None => (None, text),
    };
    let parts: Vec<u64> = rest.split(':').map(number).collect::<Result<_, _>>()?;
    let seconds = match (days, parts.as_slice()) {
        (None, [m]) => m * 60,
        (None, [m, s]) => m * 60 + s,
        (None, [h, m, s]) | (Some(0), [h, m, s]) => h * 3600 + m * 60 + s,
        (Some(d), [h]) => d * 86_400 + h * 3600,
        (Some(d), [h, m]) => d * 86_400 + h * 3600 + m * 60,
        (Some(d), [h, m, s]) => d * 86_400 + h * 3600 + m * 60 + s,
        _ => return Err(bad()),
    };
    if seconds == 0 {
        return Err(format!("`{text}`: the time limit must be positive"));
    }
    Ok(seconds)
}

/// Checks a memory size as sbatch takes it: a whole number with an optional unit K, M, G or T.
fn check_mem(text: &str) -> Result<(), String> {
    let digits = text.trim_end_matches(['K', 'M', 'G', 'T', 'k', 'm', 'g', 't']);
    let unit = &text[digits.len()..];
    if digits.is_empty()
        || !digits.chars().all(|c| c.is_ascii_digit())
        || unit.len() > 1
        || digits.trim_start_matches('0').is_empty()
    {
        return Err(format!(
            "--mem `{text}` is not a memory size as sbatch takes it (a whole number of \
             megabytes, or with a unit: 500M, 2G)"
        ));
    }
    Ok(())
}

/// Checks a partition or account name (it goes into an `#SBATCH` line).
fn check_name(flag: &str, text: &str) -> Result<(), String> {
    if text.is_empty()
        || !text
            .chars()
            .all(|c| c.is_ascii_alphanumeric() || "_-.,+".contains(c))
    {
        return Err(format!(
            "{flag} `{text}`: a Slurm name has letters, digits and _ - . , + only"
        ));
    }
    Ok(())
}

/// A duration for people: `4.2 ms`, `1.42 s`, `12 min`, `3.5 h`.
fn duration(seconds: f64) -> String {
    if seconds < 1.0 {
        format!("{:.1} ms", seconds * 1000.0)
    } else if seconds < 120.0 {
        format!("{seconds:.2} s")
    } else if seconds < 7200.0 {
        format!("{:.0} min", seconds / 60.0)
    } else {
        format!("{:.1} h", seconds / 3600.0)
    }
}

/// Times up to three runs (first, middle, last) on one thread, for at most about 20 s.
/// Returns the runs timed and the mean seconds per run (all controllers).
fn probe(spec: &spec::SweepSpec, joints: usize) -> Result<(usize, f64), CliError> {
    let total = spec.runs();
    let mut picks = vec![0, total / 2, total.saturating_sub(1)];
    picks.dedup();
    let pool = super::thread_pool(Some(1))?;
    let start = std::time::Instant::now();
    let mut done = 0;
    for r in picks.into_iter().filter(|r| *r < total) {
        pool.install(|| super::run_records(spec, r, joints));
        done += 1;
        if start.elapsed().as_secs_f64() > 20.0 {
            break;
        }
    }
    let each = if done == 0 {
        0.0
    } else {
        start.elapsed().as_secs_f64() / done as f64
    };
    Ok((done, each))
}

/// A path made absolute (against the working folder) and as UTF-8 text for a script.
fn script_path(p: &Path, what: &str) -> Result<String, CliError> {
    let abs = std::path::absolute(p)
        .map_err(|e| CliError::io(&format!("cannot locate {what}"), p, &e))?;
    abs.to_str().map(str::to_owned).ok_or_else(|| {
        CliError::input(format!(
            "{what} `{}` is not valid UTF-8, which a script cannot hold safely",
            abs.display()
        ))
    })
}

/// `tethys sweep plan`.
///
/// # Errors
/// A bad sweep file or invalid run, a bad flag, more shards than Slurm's array size, an
/// unwritable folder.
pub(crate) fn plan(args: &PlanArgs, ui: Ui) -> Result<(), CliError> {
    let usage = CliError::usage;
    let time = parse_slurm_time(&args.time).map_err(|e| usage(format!("--time {e}")))?;
    let target = match &args.target_wall {
        Some(t) => parse_slurm_time(t).map_err(|e| usage(format!("--target-wall {e}")))?,
        None => (time / 2).max(1),
    };
    check_mem(&args.mem).map_err(usage)?;
    if let Some(p) = &args.partition {
        check_name("--partition", p).map_err(usage)?;
    }
    if let Some(a) = &args.account {
        check_name("--account", a).map_err(usage)?;
    }
    if args.emit == Emit::Slurm && args.shards > args.max_array_size {
        return Err(usage(format!(
            "--shards {} is beyond Slurm's MaxArraySize ({}: array indices 0 to {}), so sbatch \
             would refuse the array; use at most {} shards (each shard then runs more runs), or, \
             if your cluster's slurm.conf sets a larger MaxArraySize, pass it as \
             --max-array-size (`scontrol show config | grep MaxArraySize` tells)",
            args.shards,
            args.max_array_size,
            args.max_array_size.saturating_sub(1),
            args.max_array_size
        )));
    }
    let options = &args.options;
    let (spec, joints) = super::read_spec(&args.sweep, options)?;
    let total = spec.runs();
    let pool = super::thread_pool(None)?;
    let all: Vec<u64> = (0..total).collect();
    super::check_runs(&spec, &all, options.skip_invalid, &pool, ui, &args.sweep)?;
    let controllers = spec.controllers.len();

    let out = args
        .out
        .clone()
        .unwrap_or_else(|| super::default_out(&spec));
    let tethys = match &args.tethys {
        Some(t) => t.clone(),
        None => std::env::current_exe()
            .map_err(|e| CliError::input(format!("cannot locate this tethys executable: {e}")))?,
    };
    let words = Words {
        tethys: script_path(&tethys, "the tethys executable")?,
        sweep: script_path(&args.sweep, "the sweep file")?,
        out: script_path(&out, "the output folder")?,
        seed: spec.seed,
        skip_invalid: options.skip_invalid,
        sets: options.set.set.iter().map(|o| o.given.clone()).collect(),
    };
    let (sub, files) = match args.emit {
        Emit::Slurm => ("slurm", slurm_files(args, &spec.name, &words)),
        Emit::Parallel => ("parallel", parallel_files(args, &spec.name, &words)),
    };
    let dir = out.join(sub);
    std::fs::create_dir_all(dir.join("logs"))
        .map_err(|e| CliError::io("cannot create the plan folder", &dir, &e))?;
    let mut names = Vec::new();
    for (name, text) in &files {
        let path = dir.join(name);
        std::fs::write(&path, text).map_err(|e| CliError::io("cannot write", &path, &e))?;
        names.push(*name);
    }

    // The cost.
    let shards = args.shards;
    let per_shard_runs = total.div_ceil(shards);
    let mut text = format!(
        "plan for sweep `{}`: {total} runs × {controllers} controllers in {shards} shards \
         ({per_shard_runs} runs or fewer each; run r goes to shard r mod {shards})\n",
        spec.name
    );
    if shards > total {
        let _ = writeln!(
            text,
            "note: {} of the shards have no runs (more shards than runs); they complete at once",
            shards - total
        );
    }
    if args.no_probe || total == 0 {
        text.push_str("probe: skipped (--no-probe)\n");
    } else {
        let (probed, each) = probe(&spec, joints)?;
        let cpu = each * total as f64;
        let cpus = f64::from(args.cpus_per_task);
        let shard_wall = each * per_shard_runs as f64 / cpus;
        let suggested = ((cpu / (target as f64 * cpus)).ceil() as u64)
            .clamp(1, total.max(1))
            .min(args.max_array_size);
        let _ = writeln!(
            text,
            "probe: {probed} runs in {} on one thread: about {} per run, {} of CPU time for \
             the whole sweep",
            duration(each * probed as f64),
            duration(each),
            duration(cpu)
        );
        let _ = writeln!(
            text,
            "each shard: about {} on {} CPU{} (--time {})",
            duration(shard_wall),
            args.cpus_per_task,
            if args.cpus_per_task == 1 { "" } else { "s" },
            args.time
        );
        let _ = writeln!(
            text,
            "suggested: {suggested} shard{} keep{} each within {} (--target-wall); {shards} asked",
            if suggested == 1 { "" } else { "s" },
            if suggested == 1 { "s" } else { "" },
            duration(target as f64)
        );
        if shard_wall > time as f64 {
            ui.warn(&format!(
                "a shard would take about {}, beyond --time {}: Slurm would stop it (it resumes \
                 when resubmitted); raise --time or use at least {} shards",
                duration(shard_wall),
                args.time,
                ((cpu / (time as f64 * cpus)).ceil() as u64).max(1)
            ));
        }
    }
    let _ = writeln!(text, "wrote {}/: {}", dir.display(), names.join(", "));
    let run = match args.emit {
        Emit::Slurm => format!(
            "submit with: bash {}",
            shell_quote(&format!("{}/{sub}/submit.sh", words.out))
        ),
        Emit::Parallel => format!(
            "run with: bash {}",
            shell_quote(&format!("{}/{sub}/run.sh", words.out))
        ),
    };
    let _ = writeln!(text, "{run}");
    ui.print(&text);
    Ok(())
}

/// The words of the shard command, as text for scripts.
struct Words {
    tethys: String,
    sweep: String,
    out: String,
    seed: u64,
    skip_invalid: bool,
    sets: Vec<String>,
}

impl Words {
    /// `tethys sweep SWEEP --shard SHARD --out OUT --threads THREADS --seed S [--set …]`, with
    /// `shard` and `threads` inserted as they are (they may hold `"$1"` or `${…}`).
    fn shard_command(&self, shard: &str, threads: &str) -> String {
        let mut c = format!(
            "{} sweep {} --shard {shard} --out {} --threads {threads} --seed {}",
            shell_quote(&self.tethys),
            shell_quote(&self.sweep),
            shell_quote(&self.out),
            self.seed
        );
        if self.skip_invalid {
            c.push_str(" --skip-invalid");
        }
        for s in &self.sets {
            let _ = write!(c, " --set {}", shell_quote(s));
        }
        c
    }

    fn merge_command(&self) -> String {
        format!(
            "{} sweep merge {} --out {}",
            shell_quote(&self.tethys),
            shell_quote(&self.out),
            shell_quote(&format!("{}/runs.csv", self.out))
        )
    }
}

/// `tethys-<sweep>` for `#SBATCH --job-name`, from [`safe_name`].
fn job_name(sweep: &str) -> String {
    format!("tethys-{}", safe_name(sweep))
}

/// The sweep's name for `#SBATCH` lines and comments: [`file_safe`](crate::load::file_safe)
/// (letters, digits, `-`, `_`, `.` only), at most 48 characters, so that it can neither end a
/// line nor be read as anything but a name.
fn safe_name(sweep: &str) -> String {
    crate::load::file_safe(sweep).chars().take(48).collect()
}

fn plan_json(args: &PlanArgs, sweep: &str, w: &Words, kind: &str) -> String {
    let v = serde_json::json!({
        "format": "tethys-sweep-plan/1",
        "emit": kind,
        "sweep": sweep,
        "shards": args.shards,
        "sweep_file": w.sweep,
        "out": w.out,
        "tethys": w.tethys,
        "seed": w.seed,
        "overrides": w.sets,
    });
    let mut t = serde_json::to_string_pretty(&v).unwrap_or_default();
    t.push('\n');
    t
}

fn slurm_files(args: &PlanArgs, sweep: &str, w: &Words) -> Vec<(&'static str, String)> {
    let n = args.shards;
    let job = job_name(sweep);
    let name = safe_name(sweep);
    let cap = args
        .max_concurrent
        .map_or_else(String::new, |k| format!("%{k}"));
    let mut common = format!(
        "#SBATCH --cpus-per-task={}\n#SBATCH --mem={}\n#SBATCH --time={}\n",
        args.cpus_per_task, args.mem, args.time
    );
    if let Some(p) = &args.partition {
        let _ = writeln!(common, "#SBATCH --partition={p}");
    }
    if let Some(a) = &args.account {
        let _ = writeln!(common, "#SBATCH --account={a}");
    }
    let shards = format!(
        "#!/bin/bash\n\
         # Written by `tethys sweep plan`: one task of the job array of the sweep {name}, {n} shards.\n\
         # Submit it with submit.sh (which also submits the merge job); the log paths below are\n\
         # relative to this folder, where submit.sh submits from.\n\
         #SBATCH --job-name={job}\n\
         #SBATCH --array=0-{last}{cap}\n\
         {common}\
         #SBATCH --output=logs/shard-%a.job%A.out\n\
         #SBATCH --open-mode=append\n\
         set -euo pipefail\n\
         # The shard index comes from $SLURM_ARRAY_TASK_ID (--shard auto/{n}). A task stopped by\n\
         # its time limit, pre-emption or scancel keeps its finished rows; resubmitted, it resumes.\n\
         exec {command}\n",
        last = n - 1,
        command = w.shard_command(
            &format!("auto/{n}"),
            &format!("\"${{SLURM_CPUS_PER_TASK:-{}}}\"", args.cpus_per_task)
        ),
    );
    let merge = format!(
        "#!/bin/bash\n\
         # Written by `tethys sweep plan`: merges the {n} shards of the sweep {name} once every task\n\
         # of the array has ended (submit.sh submits it with --dependency=afterany:<array>). If a\n\
         # shard is missing or incomplete, it fails and its log lists them with the command that\n\
         # resubmits exactly those.\n\
         #SBATCH --job-name={job}-merge\n\
         #SBATCH --cpus-per-task=1\n#SBATCH --mem={mem}\n#SBATCH --time={time}\n{extra}\
         #SBATCH --output=logs/merge.job%j.out\n\
         set -euo pipefail\n\
         exec {command}\n",
        mem = args.mem,
        time = args.time,
        extra = common
            .lines()
            .filter(|l| l.contains("--partition") || l.contains("--account"))
            .map(|l| format!("{l}\n"))
            .collect::<String>(),
        command = w.merge_command(),
    );
    let submit = format!(
        "#!/usr/bin/env bash\n\
         # Written by `tethys sweep plan`: submits the {n} shards of the sweep {name} as a Slurm job\n\
         # array, and the merge job after them.\n\
         #   bash submit.sh         every shard, 0-{last}\n\
         #   bash submit.sh 1,3     only these shards (as the merge job or `tethys sweep status`\n\
         #                          print them), and a new merge job\n\
         set -euo pipefail\n\
         cd \"$(dirname \"$0\")\"\n\
         array=\"${{1:-0-{last}}}\"\n\
         case \"$array\" in\n\
         \x20 ''|*[!0-9,-]*) echo \"submit.sh: '$array' is not a list of shard indices (0-{last}, or 1,3)\" >&2; exit 2 ;;\n\
         esac\n\
         command -v sbatch >/dev/null || {{ echo 'submit.sh: sbatch is not on PATH: run this where jobs are submitted' >&2; exit 1; }}\n\
         mkdir -p logs\n\
         shards=$(sbatch --parsable --array=\"$array{cap}\" shards.sbatch)\n\
         shards=${{shards%%;*}}\n\
         merge=$(sbatch --parsable --dependency=\"afterany:$shards\" merge.sbatch)\n\
         merge=${{merge%%;*}}\n\
         echo \"submitted: shards job $shards, merge job $merge\"\n\
         echo \"logs: $PWD/logs; status: \"{status}\n",
        last = n - 1,
        status = shell_quote(&format!(
            "{} sweep status {}",
            shell_quote(&w.tethys),
            shell_quote(&w.out)
        )),
    );
    let (tethys, out) = (shell_quote(&w.tethys), shell_quote(&w.out));
    let readme = format!(
        "# Slurm job for the sweep {name} ({n} shards)\n\n\
         Written by `tethys sweep plan`. From any folder:\n\n\
         ```sh\n\
         bash {dir}/submit.sh          # the {n} shards as a job array, and the merge job after them\n\
         {tethys} sweep status {out}   # complete, incomplete and missing shards\n\
         ```\n\n\
         - `shards.sbatch`: task I runs `tethys sweep … --shard auto/{n}` (I from\n  \
           `$SLURM_ARRAY_TASK_ID`) and writes `runs.shard-I-of-{n}.csv` and its manifest into the\n  \
           output folder. Its log is `logs/shard-I.job<array job>.out`.\n\
         - A task stopped by its time limit, pre-emption or `scancel` keeps its finished rows\n  \
           (`runs.shard-I-of-{n}.partial.csv`); resubmitted, it runs only the other runs.\n\
         - `merge.sbatch` runs once every task has ended (`--dependency=afterany`). It writes\n  \
           `runs.csv` and the summary when every shard is complete, and otherwise fails: its log\n  \
           (`logs/merge.job<job>.out`) lists the missing or incomplete shards and the command that\n  \
           resubmits exactly those, `bash submit.sh 1,3` (which submits a new merge job too).\n\
         - `plan.json` records the plan; `tethys sweep status` reads it.\n\n\
         The merged `runs.csv` is byte for byte what `tethys sweep` writes without shards.\n",
        dir = shell_quote(&format!("{}/slurm", w.out)),
    );
    vec![
        ("shards.sbatch", shards),
        ("merge.sbatch", merge),
        ("submit.sh", submit),
        ("README.md", readme),
        ("plan.json", plan_json(args, sweep, w, "slurm")),
    ]
}

fn parallel_files(args: &PlanArgs, sweep: &str, w: &Words) -> Vec<(&'static str, String)> {
    let n = args.shards;
    let name = safe_name(sweep);
    let shard = format!(
        "#!/usr/bin/env bash\n\
         # Written by `tethys sweep plan`: shard $1 of the {n} shards of the sweep {name}.\n\
         set -euo pipefail\n\
         case \"${{1:-}}\" in\n\
         \x20 ''|*[!0-9]*) echo \"shard.sh: '${{1:-}}' is not a shard index\" >&2; exit 2 ;;\n\
         esac\n\
         exec {command}\n",
        command = w.shard_command(&format!("\"$1/{n}\""), "1"),
    );
    let run = format!(
        "#!/usr/bin/env bash\n\
         # Written by `tethys sweep plan`: runs the {n} shards of the sweep {name} with GNU parallel\n\
         # (one shard per core, or JOBS at a time), then merges them. Run again after a stop:\n\
         # --joblog/--resume skip the shards that finished, and a stopped shard resumes.\n\
         #   bash run.sh\n\
         #   JOBS=8 bash run.sh\n\
         set -euo pipefail\n\
         cd \"$(dirname \"$0\")\"\n\
         command -v parallel >/dev/null || {{ echo 'run.sh: GNU parallel is not on PATH' >&2; exit 1; }}\n\
         mkdir -p logs\n\
         parallel --joblog joblog.txt --resume --resume-failed --jobs \"${{JOBS:-100%}}\" \\\n\
         \x20 'bash shard.sh {{}} >> logs/shard-{{}}.out 2>&1' ::: $(seq 0 {last})\n\
         exec {merge}\n",
        last = n - 1,
        merge = w.merge_command(),
    );
    let readme = format!(
        "# GNU parallel job for the sweep {name} ({n} shards)\n\n\
         Written by `tethys sweep plan`. Inside one allocation (or on one machine):\n\n\
         ```sh\n\
         bash {dir}/run.sh            # JOBS=8 to run 8 shards at a time\n\
         ```\n\n\
         Each shard runs on one thread and logs to `logs/shard-I.out`; `joblog.txt` records the\n\
         shards that ended, so a second `run.sh` after a stop skips them (`--resume`), reruns\n\
         the failed ones (`--resume-failed`), and a stopped shard keeps its finished rows.\n\
         The merge at the end writes `runs.csv`, byte for byte what `tethys sweep` writes\n\
         without shards.\n",
        dir = shell_quote(&format!("{}/parallel", w.out)),
    );
    vec![
        ("shard.sh", shard),
        ("run.sh", run),
        ("README.md", readme),
        ("plan.json", plan_json(args, sweep, w, "parallel")),
    ]
}

#[cfg(test)]
mod tests;
