//! Every example in scenarios/ runs (shortened with `--set timing.T=…`), so the examples
//! shipped to users keep working.

use crate::common::{entries, json, root, temp_dir, tethys_in};

#[test]
fn every_example_scenario_compares_with_t_shortened() {
    let dir = temp_dir("examples");
    let mut names: Vec<String> = entries(&root().join("scenarios"))
        .into_iter()
        .filter(|n| n.ends_with(".toml"))
        .collect();
    names.sort();
    assert!(names.len() >= 6, "{names:?}");
    for name in &names {
        let file = root().join("scenarios").join(name);
        let out = dir.join(name.trim_end_matches(".toml"));
        let r = tethys_in(
            &dir,
            &[
                "compare",
                file.to_str().unwrap(),
                "--set",
                "timing.T=0.3",
                "--out",
                out.to_str().unwrap(),
                "-q",
            ],
        );
        let r = r.ok();
        assert!(!r.stderr.contains("warning"), "{name}: {}", r.stderr);
        let c = json(&out.join("compare.json"));
        for run in c["runs"].as_array().unwrap() {
            assert_eq!(
                run["outcome"]["status"], "completed",
                "{name}: {}",
                run["name"]
            );
        }
        assert!(out.join("tracking.svg").exists(), "{name}");
        // And each file checks.
        tethys_in(&dir, &["check", file.to_str().unwrap()]).ok();
    }
}

#[test]
fn every_example_sweep_runs_with_t_shortened() {
    let dir = temp_dir("example-sweeps");
    let sweeps = root().join("scenarios/sweeps");
    let names: Vec<String> = entries(&sweeps)
        .into_iter()
        .filter(|n| n.ends_with(".toml"))
        .collect();
    assert!(!names.is_empty());
    for name in &names {
        let file = sweeps.join(name);
        // The reproduction's sensitivity sweep varies T itself (135 settings up to 30 s): it
        // runs in `cargo xtask repro`; here every one of its runs' scenarios is checked.
        if tethys_scenario::sweep::read(&file)
            .unwrap()
            .sweeps("timing.t_end")
        {
            tethys_in(&dir, &["check", file.to_str().unwrap()]).ok();
            continue;
        }
        let out = dir.join(name.trim_end_matches(".toml"));
        tethys_in(
            &dir,
            &[
                "sweep",
                file.to_str().unwrap(),
                "--set",
                "timing.T=0.2",
                "--out",
                out.to_str().unwrap(),
                "-q",
            ],
        )
        .ok();
        assert!(out.join("summary.md").exists(), "{name}");
        tethys_in(&dir, &["check", file.to_str().unwrap()]).ok();
    }
}
