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
    assert_eq!(entries(&out), ["runs.csv", "summary.csv", "summary.md"]);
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
            "runs.shard-1-of-3.csv",
            "runs.shard-2-of-3.csv"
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
    // Renamed copies lose the shard check; the duplicate rows are still caught.
    std::fs::copy(dir.join(s0), dir.join("p/a.csv")).unwrap();
    std::fs::copy(dir.join(s0), dir.join("p/b.csv")).unwrap();
    merge(&["p/a.csv", "p/b.csv"]).fails(1, &["run 0, controller `nftsm` appears twice"]);
    merge(&["p/a.csv"]).fails(1, &["runs are missing (the first is run 1)"]);
    // A file of another sweep (other parameter columns).
    let other = SWEEP
        .replace("\"plant.drag_coeff\"", "\"plant.m1\"")
        .replace("[0.3, 0.9]", "[3.0, 3.5]");
    let other = write(&dir, "other.toml", &other);
    tethys_in(&dir, &["sweep", &other, "--out", "o", "-q"]).ok();
    merge(&["p/a.csv", "o/runs.csv"]).fails(1, &["o/runs.csv: its header differs from that of `p/a.csv` at column 6: `plant.m1` instead of `plant.drag_coeff`"]);
    // Not a runs file at all.
    write(&dir, "junk.csv", "a,b\n1,2\n");
    merge(&["junk.csv"]).fails(1, &["junk.csv: it is not a runs file of `tethys sweep`"]);
    merge(&["nope.csv"]).fails(1, &["nope.csv: cannot read the file"]);
    assert!(!dir.join("m").exists() || entries(&dir.join("m")).is_empty());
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
            "nothing was run",
        ],
    );
    assert!(line.contains("`nominal.mass_factor`"), "{line}");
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
