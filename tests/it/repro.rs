//! End-to-end tests of the reproduction (`cargo xtask repro`): the paper scenario of NOTES 22
//! run once per controller and shared by the assertions, the golden metrics, the sampling, the
//! determinism and the handling of a diverging run.
//!
//! Where one of the paper's claims does not hold in our run, the test asserts what we actually
//! get (and REPORT.md says so). Nothing here is tuned toward the paper.

use std::sync::OnceLock;
use tethys_repro::golden::GoldenFile;
use tethys_repro::sweep::{Sensitivity, Setting, run_sweep, sweep_file};
use tethys_repro::{
    ClaimId, Experiment, Verdict, judge, reproduction_scenario, run_experiment, workspace_root,
};
use tethys_scenario::{ControllerKind, RunOptions, Scenario, run_all_with, run_controller};
use tethys_sim::{Sample, StopReason};

/// The reproduction scenario, all four controllers, with traces: computed once.
fn paper() -> &'static (Experiment, Vec<Vec<Sample<2>>>) {
    static RUN: OnceLock<(Experiment, Vec<Vec<Sample<2>>>)> = OnceLock::new();
    RUN.get_or_init(|| run_experiment(&reproduction_scenario(), true).unwrap())
}

fn verdict(id: ClaimId) -> Verdict {
    judge(&paper().0)
        .into_iter()
        .find(|c| c.id == id)
        .map(|c| c.verdict)
        .unwrap()
}

#[track_caller]
fn result(kind: ControllerKind) -> &'static tethys_repro::ControllerResult {
    paper().0.find(kind, None).unwrap()
}

const BASELINES: [ControllerKind; 3] = [
    ControllerKind::Smc,
    ControllerKind::Nsm,
    ControllerKind::Nftsm,
];

#[test]
fn every_run_of_the_paper_scenario_completes_with_2000_samples() {
    let (exp, traces) = paper();
    assert_eq!(exp.results.len(), 4);
    for (r, t) in exp.results.iter().zip(traces) {
        assert!(r.completed(), "{}: {}", r.name, r.outcome.stop);
        assert_eq!(r.metrics.samples, 2000);
        assert_eq!(t.len(), 2000);
    }
}

/// The claims that hold in our run, and the two that only partly do: the ECI percentages (3 of
/// 6 within 5 points of the printed ones) and the fastest reaching (NFTSM reaches link 1's
/// 10 % band at 0.86 s, the proposed controller at 0.88 s).
#[test]
fn the_claims_judge_as_we_found_them() {
    for id in [
        ClaimId::LowestIae,
        ClaimId::LowestRmse,
        ClaimId::LowestEci,
        ClaimId::SmcWorstIae,
        ClaimId::SteadyAmplitude,
        ClaimId::ObserverOverlap,
        ClaimId::ChatteringFree,
    ] {
        assert_eq!(verdict(id), Verdict::Holds, "{id:?}");
    }
    assert_eq!(verdict(ClaimId::EciPercentages), Verdict::Partly);
    assert_eq!(verdict(ClaimId::FastestReaching), Verdict::Partly);
}

/// The ordering of Table 2 in our run: on both links, IAE and RMSE fall from Controller 1 to
/// 2 to 3 to the proposed controller, and the proposed ECI is the lowest.
#[test]
fn table_2_ordering() {
    let order = [
        ControllerKind::Smc,
        ControllerKind::Nsm,
        ControllerKind::Nftsm,
        ControllerKind::CnftAsta,
    ];
    for link in 0..2 {
        for w in order.windows(2) {
            let (a, b) = (&result(w[0]).metrics, &result(w[1]).metrics);
            assert!(a.iae[link] > b.iae[link], "IAE link {link}: {:?}", w);
            assert!(a.rmse[link] > b.rmse[link], "RMSE link {link}: {:?}", w);
        }
        let proposed = result(ControllerKind::CnftAsta).metrics.eci[link];
        for b in BASELINES {
            assert!(
                proposed < 0.6 * result(b).metrics.eci[link],
                "ECI link {link} vs {b}"
            );
        }
    }
}

/// Chattering: the proposed torque's total variation is below 1 % of every baseline's (we see
/// 0.3–0.5 %), its sign reversals of Δτ below 10 % (we see 6–9 %), and its high-frequency share
/// below 1 % while every baseline's is above 50 %.
#[test]
fn chattering_index_ratios() {
    let p = result(ControllerKind::CnftAsta);
    for j in 0..2 {
        for b in BASELINES.map(result) {
            let tv = p.metrics.torque_total_variation[j] / b.metrics.torque_total_variation[j];
            assert!(tv < 0.01, "joint {j} vs {}: {tv}", b.name);
            let rev = p.metrics.torque_sign_reversals[j] as f64
                / b.metrics.torque_sign_reversals[j] as f64;
            assert!(rev < 0.10, "joint {j} vs {}: {rev}", b.name);
            assert!(b.metrics.torque_hf_ratio[j] > 0.5, "{}", b.name);
        }
        assert!(p.metrics.torque_hf_ratio[j] < 0.01);
    }
}

/// The HOSTDO on the proposed controller's run, after 2 s: rms(Δ̂ − Δ) below 0.05 rad/s² and
/// below 10 % of rms(Δ) on each joint (we see 0.010 and 0.025 rad/s², 7.7 % and 4.9 %).
#[test]
fn observer_error_after_two_seconds_is_below_the_stated_bound() {
    let p = result(ControllerKind::CnftAsta);
    let abs = p.metrics.observer_error_rms.unwrap();
    let rel = p.metrics.observer_relative_error.unwrap();
    for j in 0..2 {
        assert!(abs[j] < 0.05, "joint {j}: {}", abs[j]);
        assert!(rel[j] < 0.10, "joint {j}: {}", rel[j]);
    }
}

/// The metrics recomputed here (dev profile) equal the committed golden file, written by the
/// release binary: relative 1e-9 for reals (only the JSON round trip can differ, by an ulp),
/// exact for counts and trace hashes. Fix after an intended change: `cargo xtask repro --bless`.
#[test]
fn golden_metrics_match() {
    let path = workspace_root().join("tests/golden/repro-metrics.json");
    let golden = GoldenFile::read(&path).unwrap();
    let computed = GoldenFile::of(&paper().0);
    let diff = computed.differences(&golden);
    assert!(
        diff.is_empty(),
        "the metrics differ from {} (run `cargo xtask repro --bless` if intended):\n{}",
        path.display(),
        diff.join("\n")
    );
}

/// Halving the RK4 step (substeps 10 → 20, h = 1 ms → 0.5 ms) changes the proposed
/// controller's IAE, RMSE and ECI by less than 1e-6 relative (we see at most 4e-8): the
/// metrics are those of the sampled-data loop, not of the integrator.
#[test]
fn halving_the_rk4_step_barely_changes_the_metrics() {
    let base = reproduction_scenario();
    let mut only_proposed = base.clone();
    only_proposed
        .controllers
        .retain(|c| c.kind() == ControllerKind::CnftAsta);
    let fine = only_proposed
        .with_override("timing.substeps", 20.0)
        .unwrap();
    let a = &result(ControllerKind::CnftAsta).metrics;
    let b = &run_all_with(&fine, &RunOptions::metrics_only()).unwrap()[0].metrics;
    for (name, x, y) in [
        ("IAE", a.iae, b.iae),
        ("RMSE", a.rmse, b.rmse),
        ("ECI", a.eci, b.eci),
    ] {
        for j in 0..2 {
            let rel = ((x[j] - y[j]) / x[j]).abs();
            assert!(
                rel < 1e-6,
                "{name} link {j}: {} vs {} ({rel:e})",
                x[j],
                y[j]
            );
        }
    }
}

/// Two runs of the same controller are bitwise equal, sample by sample.
#[test]
fn two_runs_are_bitwise_equal() {
    let scenario = reproduction_scenario();
    let index = scenario
        .controllers
        .iter()
        .position(|c| c.kind() == ControllerKind::CnftAsta)
        .unwrap();
    let again = run_controller(&scenario, index).unwrap();
    let first = &paper().1[index];
    assert_eq!(again.samples.len(), first.len());
    for (a, b) in again.samples.iter().zip(first) {
        assert_eq!(a.tau[0].to_bits(), b.tau[0].to_bits(), "k = {}", a.k);
        assert_eq!(a.tau[1].to_bits(), b.tau[1].to_bits(), "k = {}", a.k);
        assert_eq!(a, b);
    }
}

/// The sweep returns its settings in grid order and the same numbers whatever the scheduling.
#[test]
fn the_sweep_is_deterministic_and_in_order() {
    let text = r#"
scenario = "../paper.toml"
[grid]
"timing.t_end" = [10.0]
"initial.q0" = [0.1, 0.0]
"timing.ts" = [0.01]
"nominal.mass_factor" = [1.0, 0.8]
"#;
    let file = workspace_root().join("scenarios/sweeps/test.toml");
    let sweep = Sensitivity::parse(text, &file).unwrap();
    assert_eq!(sweep.len(), 4);
    let a = run_sweep(&sweep, false).unwrap();
    let b = run_sweep(&sweep, false).unwrap();
    assert_eq!(a, b);
    let setting = |q0, mass_factor| Setting {
        t_end: 10.0,
        ts: 0.01,
        q0,
        mass_factor,
    };
    assert_eq!(
        a.iter().map(|r| r.setting).collect::<Vec<_>>(),
        [
            setting(0.1, 1.0),
            setting(0.1, 0.8),
            setting(0.0, 1.0),
            setting(0.0, 0.8)
        ]
    );
    // q(0) = 0: nothing to reach.
    assert_eq!(
        a[2].verdict(ClaimId::FastestReaching),
        Verdict::NotApplicable
    );
}

/// The sensitivity sweep file is the grid of NOTES 22 on the reproduction scenario, and a sweep
/// file that does not vary exactly its four keys is refused.
#[test]
fn the_sensitivity_sweep_file_is_the_notes_grid() {
    let sweep = Sensitivity::read(&sweep_file(&workspace_root())).unwrap();
    assert_eq!(sweep.len(), 135);
    assert_eq!(sweep.axis(0), [10.0, 20.0, 30.0]);
    assert_eq!(sweep.axis(1), [1e-3, 5e-3, 1e-2]);
    assert_eq!(sweep.axis(2), [0.0, 0.05, 0.1, 0.15, 0.2]);
    assert_eq!(sweep.axis(3), [0.8, 0.9, 1.0]);
    // T slowest, the mass factor fastest.
    assert_eq!(sweep.setting(1).mass_factor, 0.9);
    assert_eq!(sweep.setting(45).t_end, 20.0);
    assert_eq!(
        (0..135)
            .filter(|r| sweep.setting(*r).is_reproduction())
            .count(),
        1
    );
    let file = workspace_root().join("scenarios/sweeps/test.toml");
    let e = Sensitivity::parse(
        "scenario = \"../paper.toml\"\n[grid]\n\"timing.t_end\" = [10.0]\n",
        &file,
    )
    .unwrap_err()
    .to_string();
    assert!(
        e.contains("exactly timing.t_end, timing.ts, initial.q0, nominal.mass_factor"),
        "{e}"
    );
}

/// An absurd but valid setting: nominal masses 20 × the true ones make every controller's
/// effective gain 20 times too high for Ts = 0.01 s, and every run diverges within 0.1 s. The
/// runs stop cleanly (no error, no NaN in the metrics), and the claims are not applicable.
#[test]
fn a_diverging_setting_stops_cleanly_and_is_not_judged() {
    let scenario: Scenario = reproduction_scenario()
        .with_overrides([("nominal.mass_factor", 20.0), ("timing.t_end", 1.0)])
        .unwrap();
    let (exp, traces) = run_experiment(&scenario, true).unwrap();
    for (r, t) in exp.results.iter().zip(&traces) {
        match r.outcome.stop {
            StopReason::Diverged { t: when, .. } => assert!(when < 0.1, "{}: {when}", r.name),
            StopReason::Completed => panic!("{} did not diverge", r.name),
        }
        assert!(r.metrics.samples < 100);
        assert_eq!(t.len() as u64, r.metrics.samples);
        assert!(r.metrics.iae.iter().all(|v| v.is_finite()));
    }
    assert!(
        judge(&exp)
            .iter()
            .all(|c| c.verdict == Verdict::NotApplicable)
    );
}
