//! `tethys sweep` and `tethys sweep merge`: rows, reproducibility, shards, and bad input.

use crate::common::{SHORT, TempDir, entries, temp_dir, tethys_in, write};
use std::path::Path;

/// A sweep of the short scenario: 3 grid points × 4 draws = 12 runs, 2 controllers.
const SWEEP: &str = r#"
scenario = "short.toml"
seed = 11

[set]
"timing.T" = 0.1

[grid]
"nominal.mass_factor" = [0.8, 1.0, 1.2]

[monte_carlo]
runs = 4
"plant.drag_coeff" = { uniform = [0.3, 0.9] }
"initial.q0[1]" = { normal = [0.15, 0.02] }
"#;

fn setup(name: &str) -> (TempDir, String) {
    let dir = temp_dir(name);
    write(&dir, "short.toml", SHORT);
    let sweep = write(&dir, "sweep.toml", SWEEP);
    (dir, sweep)
}

fn read(dir: &Path, file: &str) -> String {
    std::fs::read_to_string(dir.join(file)).unwrap()
}

#[test]
fn a_sweep_writes_one_row_per_run_and_controller_and_a_summary() {
    let (dir, sweep) = setup("sweep");
    let r = tethys_in(&dir, &["sweep", &sweep]).ok();
    let out = dir.join("tethys-out/sweep");
    assert_eq!(
        entries(&out),
        [
            "runs.csv",
            "runs.manifest.json",
            "summary.csv",
            "summary.md"
        ]
    );
    let runs = read(&out, "runs.csv");
    let lines: Vec<&str> = runs.lines().collect();
    assert_eq!(lines.len(), 1 + 12 * 2);
    assert!(lines[0].starts_with(
        "run,controller,kind,compensate,nominal.mass_factor,plant.drag_coeff,initial.q0[1],status,stop_time,samples,IAE_1,"
    ), "{}", lines[0]);
    assert!(lines[0].ends_with(",message"));
    assert!(
        lines[1].starts_with("0,nftsm,nftsm,false,0.8,"),
        "{}",
        lines[1]
    );
    assert!(
        lines[2].starts_with("0,cnft-asta,cnft-asta,true,0.8,"),
        "{}",
        lines[2]
    );
    assert!(
        lines[24].starts_with("11,cnft-asta,cnft-asta,true,1.2,"),
        "{}",
        lines[24]
    );
    assert!(
        lines[1..].iter().all(|l| l.contains(",completed,0.1,10,")),
        "{runs}"
    );
    let summary = read(&out, "summary.csv");
    assert!(
        summary.starts_with("controller,metric,n,mean,sd,min,p5,p50,p95,max\nnftsm,IAE_1,12,"),
        "{summary}"
    );
    let md = read(&out, "summary.md");
    assert!(md.contains("| `nftsm` | 12 | 12 | 0 | 0 | 0 |"), "{md}");
    assert!(r.stdout.contains("completed runs"), "{}", r.stdout);
}

#[test]
fn the_same_seed_gives_the_same_rows_whatever_the_threads() {
    let (dir, sweep) = setup("seed");
    tethys_in(
        &dir,
        &["sweep", &sweep, "--out", "a", "--threads", "1", "-q"],
    )
    .ok();
    tethys_in(
        &dir,
        &["sweep", &sweep, "--out", "b", "--threads", "3", "-q"],
    )
    .ok();
    tethys_in(&dir, &["sweep", &sweep, "--out", "c", "--seed", "12", "-q"]).ok();
    assert_eq!(read(&dir, "a/runs.csv"), read(&dir, "b/runs.csv"));
    assert_eq!(read(&dir, "a/summary.csv"), read(&dir, "b/summary.csv"));
    assert_ne!(read(&dir, "a/runs.csv"), read(&dir, "c/runs.csv"));
}

#[test]
fn shards_merged_equal_the_unsharded_sweep() {
    let (dir, sweep) = setup("shards");
    tethys_in(&dir, &["sweep", &sweep, "--out", "all", "-q"]).ok();
    for i in 0..3 {
        let shard = format!("{i}/3");
        tethys_in(
            &dir,
            &[
                "sweep",
                &sweep,
                "--out",
                "parts",
                "--shard",
                &shard,
                "--threads",
                "2",
                "-q",
            ],
        )
        .ok();
    }
    assert_eq!(
        entries(&dir.join("parts")),
        [
            "runs.shard-0-of-3.csv",
            "runs.shard-0-of-3.manifest.json",
            "runs.shard-1-of-3.csv",
            "runs.shard-1-of-3.manifest.json",
            "runs.shard-2-of-3.csv",
            "runs.shard-2-of-3.manifest.json"
        ]
    );
    // Shard 1 holds runs 1, 4, 7, 10.
    let shard1 = read(&dir, "parts/runs.shard-1-of-3.csv");
    let runs: Vec<&str> = shard1
        .lines()
        .skip(1)
        .map(|l| l.split(',').next().unwrap())
        .collect();
    assert_eq!(runs, ["1", "1", "4", "4", "7", "7", "10", "10"]);
    // Merge in a scrambled order.
    let r = tethys_in(
        &dir,
        &[
            "sweep",
            "merge",
            "parts/runs.shard-2-of-3.csv",
            "parts/runs.shard-0-of-3.csv",
            "parts/runs.shard-1-of-3.csv",
            "--out",
            "merged/runs.csv",
            "--runs",
            "12",
        ],
    )
    .ok();
    assert!(
        r.stdout.contains("merged 24 rows (12 runs) from 3 files"),
        "{}",
        r.stdout
    );
    assert_eq!(read(&dir, "merged/runs.csv"), read(&dir, "all/runs.csv"));
    assert_eq!(
        read(&dir, "merged/summary.csv"),
        read(&dir, "all/summary.csv")
    );
}

#[test]
fn merge_rejects_missing_duplicate_and_foreign_files() {
    let (dir, sweep) = setup("merge-bad");
    for i in 0..2 {
        let shard = format!("{i}/2");
        tethys_in(
            &dir,
            &["sweep", &sweep, "--out", "p", "--shard", &shard, "-q"],
        )
        .ok();
    }
    let s0 = "p/runs.shard-0-of-2.csv";
    let s1 = "p/runs.shard-1-of-2.csv";
    let merge = |files: &[&str]| {
        let mut args = vec!["sweep", "merge"];
        args.extend_from_slice(files);
        args.extend(["--out", "m/runs.csv"]);
        tethys_in(&dir, &args)
    };
    merge(&[s0]).fails(1, &["shard 1 of 2 is missing (runs.shard-1-of-2.csv)"]);
    merge(&[s0, s0, s1]).fails(1, &["shard 0 of 2 is given 2 times"]);
    // A copy without its manifest is not a shard.
    std::fs::copy(dir.join(s0), dir.join("p/a.csv")).unwrap();
    merge(&["p/a.csv", s1]).fails(
        1,
        &["p/a.csv: it is not a shard of `tethys sweep`: there is no manifest `p/a.manifest.json`"],
    );
    // With its manifest, a renamed copy is the same shard: given twice.
    std::fs::copy(
        dir.join("p/runs.shard-0-of-2.manifest.json"),
        dir.join("p/a.manifest.json"),
    )
    .unwrap();
    merge(&["p/a.csv", s0, s1]).fails(1, &["shard 0 of 2 is given 2 times"]);
    // An edited shard no longer matches its manifest.
    let edited = read(&dir, s0).replacen(",completed,", ",diverged,", 1);
    write(&dir, "p/a.csv", &edited);
    merge(&["p/a.csv", s1]).fails(1, &["p/a.csv: its rows are not those its manifest"]);
    // Not a runs file at all.
    write(&dir, "junk.csv", "a,b\n1,2\n");
    merge(&["junk.csv"]).fails(1, &["junk.csv: it is not a shard of `tethys sweep`"]);
    merge(&["nope.csv"]).fails(1, &["nope.csv: cannot read the file"]);
    assert!(!dir.join("m").exists() || entries(&dir.join("m")).is_empty());
}

/// Issue 15: shards of different sweeps (another seed, another `--set`, another sweep file
/// over the same keys) are refused, naming the difference, and nothing is written.
#[test]
fn issue_15_merge_refuses_shards_of_different_sweeps() {
    let (dir, sweep) = setup("merge-mixed");
    let shard = |extra: &[&str], i: u32, out: &str| {
        let s = format!("{i}/2");
        let mut args = vec!["sweep", sweep.as_str(), "--shard", &s, "--out", out, "-q"];
        args.extend_from_slice(extra);
        tethys_in(&dir, &args).ok();
    };
    shard(&["--seed", "42"], 0, "a");
    shard(&["--seed", "42"], 1, "a");
    shard(&["--seed", "7"], 1, "seed7");
    shard(&["--seed", "42", "--set", "timing.t_end=0.3"], 1, "set");
    // Another sweep file over the same keys and values, with another scenario default.
    let other = write(
        &dir,
        "other.toml",
        &SWEEP.replace(
            "\"timing.T\" = 0.1",
            "\"timing.T\" = 0.1\n\"metrics.transient\" = 0.05",
        ),
    );
    tethys_in(
        &dir,
        &[
            "sweep", &other, "--seed", "42", "--shard", "1/2", "--out", "other", "-q",
        ],
    )
    .ok();
    let merge = |second: &str| {
        tethys_in(
            &dir,
            &[
                "sweep",
                "merge",
                "a/runs.shard-0-of-2.csv",
                &format!("{second}/runs.shard-1-of-2.csv"),
                "--out",
                "m/runs.csv",
            ],
        )
    };
    merge("seed7").fails(
        1,
        &["seed7/runs.shard-1-of-2.csv: it is a shard of another sweep than `a/runs.shard-0-of-2.csv`: seed 7 instead of 42"],
    );
    merge("set").fails(
        1,
        &["another scenario: overrides `timing.t_end=0.3` instead of none"],
    );
    merge("other").fails(1, &["another sweep file: `", "other.toml` (sha256 "]);
    assert!(!dir.join("m").exists());
    merge("a").ok();
    assert_eq!(
        entries(&dir.join("m")),
        ["runs.csv", "summary.csv", "summary.md"]
    );
    // A folder of mixed shards is refused by status and merge alike.
    std::fs::copy(
        dir.join("seed7/runs.shard-1-of-2.csv"),
        dir.join("a/runs.shard-1-of-2.csv"),
    )
    .unwrap();
    std::fs::copy(
        dir.join("seed7/runs.shard-1-of-2.manifest.json"),
        dir.join("a/runs.shard-1-of-2.manifest.json"),
    )
    .unwrap();
    for cmd in [["sweep", "status", "a"], ["sweep", "merge", "a"]] {
        tethys_in(&dir, &cmd).fails(1, &["seed 7 instead of 42"]);
    }
}

/// Issue 15: more shards than runs give empty shards, which are complete and say so; the
/// folder merges to the unsharded file.
#[test]
fn issue_15_empty_shards_are_legitimate() {
    let (dir, sweep) = setup("merge-empty");
    tethys_in(&dir, &["sweep", &sweep, "--out", "all", "-q"]).ok();
    for i in 0..14 {
        let s = format!("{i}/14");
        tethys_in(&dir, &["sweep", &sweep, "--shard", &s, "--out", "p", "-q"]).ok();
    }
    let m13 = read(&dir, "p/runs.shard-13-of-14.manifest.json");
    assert!(m13.contains("\"shard_runs\": 0"), "{m13}");
    assert!(
        m13.contains("this shard has no runs: the sweep has 12 runs and 14 shards"),
        "{m13}"
    );
    assert!(m13.contains("\"complete\": true"), "{m13}");
    assert_eq!(read(&dir, "p/runs.shard-13-of-14.csv").lines().count(), 1);
    let st = tethys_in(&dir, &["sweep", "status", "p"]).ok();
    assert!(
        st.stdout.contains("complete       14  0-13"),
        "{}",
        st.stdout
    );
    tethys_in(&dir, &["sweep", "merge", "p", "-q"]).ok();
    assert_eq!(read(&dir, "p/runs.csv"), read(&dir, "all/runs.csv"));
}

/// Issue 15: `--shard auto/N` reads the index from the scheduler, and outside one exits 2.
#[test]
fn issue_15_auto_shards_come_from_the_job_array() {
    let (dir, sweep) = setup("auto");
    let auto = |env: &[(&str, &str)]| {
        let mut c = std::process::Command::new(env!("CARGO_BIN_EXE_tethys"));
        c.current_dir(&*dir)
            .args(["sweep", &sweep, "--shard", "auto/3", "--out", "p", "-q"]);
        for v in ["SLURM_ARRAY_TASK_ID", "HQ_TASK_ID", "PBS_ARRAY_INDEX"] {
            c.env_remove(v);
        }
        for (k, v) in env {
            c.env(k, v);
        }
        c.output().unwrap()
    };
    let out = auto(&[]);
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("not running under a scheduler"), "{err}");
    assert!(!dir.join("p").exists());
    assert!(auto(&[("SLURM_ARRAY_TASK_ID", "2")]).status.success());
    assert!(auto(&[("HQ_TASK_ID", "0")]).status.success());
    assert!(auto(&[("PBS_ARRAY_INDEX", "1")]).status.success());
    let manifest = read(&dir, "p/runs.shard-2-of-3.manifest.json");
    assert!(manifest.contains("\"shard_index\": 2"), "{manifest}");
    tethys_in(&dir, &["sweep", "merge", "p", "-q"]).ok();
    tethys_in(&dir, &["sweep", &sweep, "--out", "all", "-q"]).ok();
    assert_eq!(read(&dir, "p/runs.csv"), read(&dir, "all/runs.csv"));
}

/// Issue 15: a shard stopped part way resumes: the finished runs are kept, not recomputed
/// (a kept row altered on purpose stays altered), a half-written line is cut off, and the
/// file ends as an uninterrupted run's.
#[test]
fn issue_15_a_stopped_shard_resumes_without_recomputing() {
    let (dir, sweep) = setup("resume");
    let run = || {
        tethys_in(
            &dir,
            &[
                "sweep",
                &sweep,
                "--shard",
                "1/3",
                "--threads",
                "1",
                "--out",
                "p",
            ],
        )
    };
    run().ok();
    let full = read(&dir, "p/runs.shard-1-of-3.csv");
    let manifest = read(&dir, "p/runs.shard-1-of-3.manifest.json");
    // What a stop after runs 1 and 4 leaves: their rows, then a line cut short, and an
    // incomplete manifest. Run 4's smc row carries a marker no simulation writes.
    let lines: Vec<&str> = full.lines().collect();
    let marked = lines[3].replacen(",completed,", ",completed-kept,", 1);
    let partial = format!(
        "{}\n{}\n{}\n{}\n{}\n{}",
        lines[0],
        lines[1],
        lines[2],
        marked,
        lines[4],
        &lines[5][..10]
    );
    std::fs::remove_file(dir.join("p/runs.shard-1-of-3.csv")).unwrap();
    write(&dir, "p/runs.shard-1-of-3.partial.csv", &partial);
    let incomplete = manifest
        .replace("\"complete\": true", "\"complete\": false")
        .replace("\"rows\": 8", "\"rows\": 4");
    assert_ne!(incomplete, manifest);
    write(&dir, "p/runs.shard-1-of-3.manifest.json", &incomplete);
    let st = tethys_in(&dir, &["sweep", "status", "p"]);
    assert_eq!(st.code, 1);
    assert!(
        st.stdout.contains("incomplete      1  1 (1: 4 of 8 rows)"),
        "{}",
        st.stdout
    );
    let r = run().ok();
    assert!(
        r.stderr.contains(
            "resuming shard 1/3: kept the 2 finished runs in `p/runs.shard-1-of-3.partial.csv` \
             (runs 1, 4); running the other 2 (runs 7, 10)"
        ),
        "{}",
        r.stderr
    );
    let resumed = read(&dir, "p/runs.shard-1-of-3.csv");
    assert_eq!(resumed, full.replacen(lines[3], &marked, 1));
    assert!(!dir.join("p/runs.shard-1-of-3.partial.csv").exists());
    // Resumed again from the marked file, nothing more runs: a partial with every run.
    std::fs::rename(
        dir.join("p/runs.shard-1-of-3.csv"),
        dir.join("p/runs.shard-1-of-3.partial.csv"),
    )
    .unwrap();
    write(&dir, "p/runs.shard-1-of-3.manifest.json", &incomplete);
    let r = run().ok();
    assert!(
        r.stderr.contains("running the other 0 (none)"),
        "{}",
        r.stderr
    );
    // Rows of another sweep are not taken over.
    std::fs::rename(
        dir.join("p/runs.shard-1-of-3.csv"),
        dir.join("p/runs.shard-1-of-3.partial.csv"),
    )
    .unwrap();
    write(&dir, "p/runs.shard-1-of-3.manifest.json", &incomplete);
    tethys_in(
        &dir,
        &[
            "sweep", &sweep, "--shard", "1/3", "--seed", "5", "--out", "p",
        ],
    )
    .fails(
        1,
        &["its rows are of another sweep than this command's (seed 11 instead of 5)"],
    );
}

/// Issue 15: `tethys sweep plan --emit slurm` writes scripts in which no name can run a
/// command: a folder and a sweep named with `$(…)`, backquotes, `;`, spaces and quotes. Run
/// as Slurm would (bash, with `$SLURM_ARRAY_TASK_ID`), the tasks and the merge give the
/// unsharded file.
#[test]
fn issue_15_plan_scripts_quote_every_name() {
    let (dir, _) = setup("plan");
    let evil = "we ird $(touch PWNED1) `touch PWNED2`; touch PWNED3 'q' \"d\"";
    std::fs::create_dir(dir.join(evil)).unwrap();
    write(&dir.join(evil), "short.toml", crate::common::SHORT);
    let sweep = write(
        &dir.join(evil),
        "s $(touch PWNED4).toml",
        &format!("name = \"n $(touch PWNED5) `touch PWNED6`\"\n{SWEEP}"),
    );
    let out = format!("{evil}/out");
    let plan = tethys_in(
        &dir,
        &[
            "sweep",
            "plan",
            &sweep,
            "--shards",
            "3",
            "--emit",
            "slurm",
            "--out",
            &out,
            "--max-concurrent",
            "2",
            "--mem",
            "100M",
            "--time",
            "10",
            "--partition",
            "debug",
        ],
    )
    .ok();
    assert!(
        plan.stdout.contains("12 runs × 2 controllers in 3 shards"),
        "{}",
        plan.stdout
    );
    assert!(plan.stdout.contains("probe: 3 runs in"), "{}", plan.stdout);
    let slurm = dir.join(&out).join("slurm");
    assert_eq!(
        entries(&slurm),
        [
            "README.md",
            "logs",
            "merge.sbatch",
            "plan.json",
            "shards.sbatch",
            "submit.sh"
        ]
    );
    let sbatch = read(&slurm, "shards.sbatch");
    for line in [
        "#SBATCH --array=0-2%2",
        "#SBATCH --mem=100M",
        "#SBATCH --time=10",
        "#SBATCH --partition=debug",
        "--shard auto/3",
    ] {
        assert!(sbatch.contains(line), "{line}: {sbatch}");
    }
    let submit = read(&slurm, "submit.sh");
    assert!(
        submit.contains("--dependency=\"afterany:$shards\""),
        "{submit}"
    );
    for i in 0..3 {
        let status = std::process::Command::new("bash")
            .arg(slurm.join("shards.sbatch"))
            .current_dir(&slurm)
            .env("SLURM_ARRAY_TASK_ID", i.to_string())
            .env_remove("SLURM_CPUS_PER_TASK")
            .output()
            .unwrap();
        assert!(
            status.status.success(),
            "{}",
            String::from_utf8_lossy(&status.stderr)
        );
    }
    let merged = std::process::Command::new("bash")
        .arg(slurm.join("merge.sbatch"))
        .current_dir(&slurm)
        .output()
        .unwrap();
    assert!(
        merged.status.success(),
        "{}",
        String::from_utf8_lossy(&merged.stderr)
    );
    let pwned: Vec<String> = walk(&dir)
        .into_iter()
        .filter(|p| p.rsplit('/').next().is_some_and(|n| n.starts_with("PWNED")))
        .collect();
    assert!(pwned.is_empty(), "a script ran a name: {pwned:?}");
    tethys_in(&dir, &["sweep", &sweep, "--out", "all", "-q"]).ok();
    assert_eq!(
        read(&dir, &format!("{out}/runs.csv")),
        read(&dir, "all/runs.csv")
    );
    // submit.sh refuses an index list that is not one.
    let bad = std::process::Command::new("bash")
        .args([slurm.join("submit.sh").to_str().unwrap(), "1;touch PWNED7"])
        .output()
        .unwrap();
    assert_eq!(bad.status.code(), Some(2));
    assert!(!dir.join(&slurm).join("PWNED7").exists());
}

/// Every path under `dir`, relative to it.
fn walk(dir: &Path) -> Vec<String> {
    let mut out = Vec::new();
    for name in entries(dir) {
        let p = dir.join(&name);
        out.push(name.clone());
        if p.is_dir() {
            out.extend(walk(&p).into_iter().map(|n| format!("{name}/{n}")));
        }
    }
    out
}

/// Issue 15: `sweep plan` refuses more shards than a Slurm array takes, and bad flags that
/// would reach an `#SBATCH` line.
#[test]
fn issue_15_plan_refuses_what_sbatch_would() {
    let (dir, sweep) = setup("plan-bad");
    let plan = |extra: &[&str]| {
        let mut a = vec![
            "sweep",
            "plan",
            sweep.as_str(),
            "--emit",
            "slurm",
            "--no-probe",
        ];
        a.extend_from_slice(extra);
        tethys_in(&dir, &a)
    };
    plan(&["--shards", "1002"]).fails(
        2,
        &["beyond Slurm's MaxArraySize (1001", "--max-array-size"],
    );
    plan(&[
        "--shards",
        "1002",
        "--max-array-size",
        "5000",
        "--out",
        "big",
    ])
    .ok();
    plan(&["--shards", "2", "--time", "1h"]).fails(2, &["is not a Slurm time limit"]);
    plan(&["--shards", "2", "--mem", "2G\n#SBATCH --x"]).fails(2, &["is not a memory size"]);
    plan(&["--shards", "2", "--account", "a;b"]).fails(2, &["a Slurm name has"]);
    // --emit parallel has no array size.
    let p = plan(&["--shards", "1002", "--out", "par"]);
    assert_eq!(p.code, 2);
    let ok = tethys_in(
        &dir,
        &[
            "sweep",
            "plan",
            &sweep,
            "--emit",
            "parallel",
            "--shards",
            "1002",
            "--no-probe",
            "--out",
            "par",
        ],
    )
    .ok();
    assert!(
        ok.stdout.contains("990 of the shards have no runs"),
        "{}",
        ok.stdout
    );
    let run = read(&dir.join("par/parallel"), "run.sh");
    assert!(run.contains("--joblog joblog.txt --resume"), "{run}");
    assert!(run.contains("$(seq 0 1001)"), "{run}");
}

#[test]
fn invalid_draws_stop_the_sweep_before_any_run_unless_skipped() {
    let dir = temp_dir("invalid");
    write(&dir, "short.toml", SHORT);
    // A normal distribution of a mass factor reaches negative values.
    let text = "scenario = \"short.toml\"\n[monte_carlo]\nruns = 64\n\"nominal.mass_factor\" = { normal = [0.2, 0.5] }\n";
    let sweep = write(&dir, "sweep.toml", text);
    let line = tethys_in(&dir, &["sweep", &sweep, "--out", "o"]).fails(
        1,
        &[
            "line 4, column 1: run ",
            "sets nominal.mass_factor = -",
            "more invalid runs); nothing was run",
        ],
    );
    assert!(line.contains("`nominal.mass_factor`"), "{line}");
    // `tethys check` finds the same runs, with the same message.
    let checked = tethys_in(&dir, &["check", &sweep]).fails(1, &["more invalid runs)"]);
    let first = |l: &str| l.split(" (").next().unwrap_or_default().to_owned();
    assert_eq!(first(&checked), first(&line), "{checked}");
    assert!(
        entries(&dir.join("o")).is_empty(),
        "{:?}",
        entries(&dir.join("o"))
    );
    let r = tethys_in(
        &dir,
        &[
            "sweep",
            &sweep,
            "--out",
            "o",
            "--skip-invalid",
            "--set",
            "timing.T=0.05",
            "-q",
        ],
    )
    .ok();
    assert!(
        r.stderr.contains("runs make an invalid scenario"),
        "{}",
        r.stderr
    );
    let runs = read(&dir, "o/runs.csv");
    assert!(runs.lines().any(|l| l.contains(",invalid,")), "{runs}");
    assert!(runs.lines().any(|l| l.contains(",completed,")), "{runs}");
    let md = read(&dir, "o/summary.md");
    assert!(md.contains("invalid"), "{md}");
}

#[test]
fn sweep_file_mistakes_are_explained() {
    let (dir, _) = setup("sweep-bad");
    let fails = |text: &str, expected: &[&str]| {
        let f = write(&dir, "bad.toml", text);
        let line = tethys_in(&dir, &["sweep", &f, "--out", "o"]).fails(1, expected);
        assert!(line.starts_with(&format!("error: {f}: ")), "{line}");
    };
    fails(
        &SWEEP.replace("seed = 11", "sed = 11"),
        &["line 3, column 1: unknown key `sed`, did you mean `seed`?"],
    );
    fails(
        &SWEEP.replace("runs = 4", "runs = 0"),
        &["`monte_carlo.runs` must be an integer ≥ 1"],
    );
    fails(
        &SWEEP.replace("\"nominal.mass_factor\" = [", "\"nominal.mass_facter\" = ["),
        &[
            "cannot override `nominal.mass_facter`",
            "did you mean `nominal.mass_factor`?",
        ],
    );
    fails(
        &SWEEP.replace("uniform", "uniformm"),
        &["unknown distribution `uniformm`, did you mean `uniform`?"],
    );
    fails(
        &SWEEP.replace("[0.8, 1.0, 1.2]", "[0.8, \"x\"]"),
        &["expected a finite number, found a string"],
    );
    fails("scenario = \"short.toml\"\n", &["nothing to sweep"]);
    // A scenario file given to `sweep`, and a sweep file given to `run`.
    fails(
        SHORT,
        &["this is a scenario file, not a sweep file", "tethys run"],
    );
    let f = write(&dir, "ok.toml", SWEEP);
    tethys_in(&dir, &["run", &f]).fails(
        1,
        &[
            "unknown key",
            "this looks like a sweep file: run it with `tethys sweep",
        ],
    );
    // A broken scenario is reported against the scenario's own file.
    write(
        &dir,
        "broken.toml",
        &SHORT.replace("t_end = 0.2", "t_end = -1"),
    );
    let f = write(
        &dir,
        "bad.toml",
        &SWEEP.replace("short.toml", "broken.toml"),
    );
    tethys_in(&dir, &["sweep", &f]).fails(1, &["broken.toml: line 11, column 9: `timing.t_end`"]);
    // A missing scenario file is named with its path next to the sweep file.
    let f = write(&dir, "bad.toml", &SWEEP.replace("short.toml", "nope.toml"));
    let missing = dir.join("nope.toml");
    tethys_in(&dir, &["sweep", &f]).fails(
        1,
        &[&format!(
            "error: {}: cannot read the file",
            missing.display()
        )],
    );
    // --set of a swept key.
    let f = write(&dir, "ok.toml", SWEEP);
    tethys_in(&dir, &["sweep", &f, "--set", "nominal.mass_factor=1"])
        .fails(1, &["`nominal.mass_factor` is swept by this file"]);
    assert!(!dir.join("o").exists() && !dir.join("tethys-out").exists());
}
