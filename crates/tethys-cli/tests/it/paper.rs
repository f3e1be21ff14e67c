//! `tethys run scenarios/paper.toml` and `tethys compare` compute exactly what the scenario
//! crate computes for `Scenario::paper()`. `cargo xtask repro` builds its runs with the same
//! scenario code (`tethys_scenario::run_all_with`), so the command line and the reproduction
//! report the same numbers for the paper's scenario.

use crate::common::{json, scenario, temp_dir, tethys_in};
use serde_json::Value;
use tethys_scenario::{RunOptions, Scenario, run_controller_with};

/// The JSON numbers of metric `name` of `m`.
fn values(m: &Value, name: &str) -> Vec<f64> {
    m[name]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.as_f64().unwrap())
        .collect()
}

#[track_caller]
fn assert_same_metrics(json: &Value, expected: &tethys_sim::Metrics<2>) {
    // JSON numbers are written with round-trip precision: equality is exact.
    assert_eq!(values(json, "IAE"), expected.iae.as_slice());
    assert_eq!(values(json, "RMSE"), expected.rmse.as_slice());
    assert_eq!(values(json, "ECI"), expected.eci.as_slice());
    assert_eq!(
        values(json, "int_abs_e"),
        expected.integral_abs_error.as_slice()
    );
    assert_eq!(
        values(json, "int_tau_sq"),
        expected.integral_torque_sq.as_slice()
    );
    assert_eq!(
        values(json, "tau_total_variation"),
        expected.torque_total_variation.as_slice()
    );
    assert_eq!(
        values(json, "max_abs_e_after_transient"),
        expected.max_abs_error_after_transient.unwrap().as_slice()
    );
    assert_eq!(
        values(json, "observer_error_rms"),
        expected.observer_error_rms.unwrap().as_slice()
    );
    let reversals: Vec<u64> = json["tau_sign_reversals"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.as_u64().unwrap())
        .collect();
    assert_eq!(reversals, expected.torque_sign_reversals);
    assert_eq!(json["samples"], expected.samples);
}

#[test]
fn run_on_paper_toml_matches_the_scenario_crate() {
    let dir = temp_dir("paper-run");
    let file = scenario("paper.toml");
    tethys_in(
        &dir,
        &[
            "run",
            file.to_str().unwrap(),
            "-c",
            "cnft-asta",
            "--out",
            "o",
            "--no-plots",
            "-q",
        ],
    )
    .ok();
    let m = json(&dir.join("o/metrics.json"));
    let expected = run_controller_with(&Scenario::paper(), 3, &RunOptions::metrics_only()).unwrap();
    assert_eq!(m["metrics"]["samples"], 2000);
    assert_same_metrics(&m["metrics"], &expected.metrics);
    assert_eq!(m["outcome"]["status"], "completed");
    assert_eq!(
        m["resolved_scenario"],
        serde_json::to_value(Scenario::paper()).unwrap()
    );
}

#[test]
fn compare_on_paper_toml_matches_the_scenario_crate_for_every_controller() {
    let dir = temp_dir("paper-compare");
    let file = scenario("paper.toml");
    tethys_in(
        &dir,
        &[
            "compare",
            file.to_str().unwrap(),
            "--out",
            "o",
            "--no-plots",
            "-q",
        ],
    )
    .ok();
    let c = json(&dir.join("o/compare.json"));
    let paper = Scenario::paper();
    for (i, name) in ["smc", "nsm", "nftsm", "cnft-asta"].iter().enumerate() {
        let expected = run_controller_with(&paper, i, &RunOptions::metrics_only()).unwrap();
        assert_eq!(c["runs"][i]["name"], *name);
        assert_same_metrics(&c["runs"][i]["metrics"], &expected.metrics);
    }
}
