//! Runs built from scenarios: the right loops, the record of Δ_true against the nominal model,
//! and the options.

use tethys_scenario::{
    ControllerKind, RunOptions, Scenario, ScenarioError, run_all, run_controller,
    run_controller_with,
};

fn short_paper() -> Scenario {
    Scenario::paper()
        .with_override("timing.t_end", 0.3)
        .unwrap()
}

#[test]
fn run_all_gives_one_output_per_controller_in_order() {
    let runs = run_all(&short_paper()).unwrap();
    let names: Vec<_> = runs.iter().map(|r| r.name.as_str()).collect();
    assert_eq!(names, ["smc", "nsm", "nftsm", "cnft-asta"]);
    let kinds: Vec<_> = runs.iter().map(|r| r.kind).collect();
    assert_eq!(kinds, ControllerKind::ALL);
    for r in &runs {
        assert_eq!(r.samples.len(), 30);
        assert_eq!(r.metrics.samples, 30);
        assert_eq!(r.metrics.transient, 2.0);
        assert!(r.outcome.is_completed());
        // The first sample is at t = 0 from q(0).
        assert_eq!(r.samples[0].t, 0.0);
        assert_eq!(r.samples[0].state.q[0], 0.15);
    }
    // Only the proposed controller has adaptive gains.
    assert!(runs[3].samples[5].telemetry.states.get("alpha").is_some());
    assert!(runs[0].samples[5].telemetry.states.get("alpha").is_none());
}

#[test]
fn a_single_run_equals_the_same_run_within_run_all() {
    let s = short_paper();
    let all = run_all(&s).unwrap();
    let one = run_controller(&s, 2).unwrap();
    assert_eq!(one, all[2]);
}

#[test]
fn metrics_only_keeps_the_same_metrics() {
    let s = short_paper();
    let full = run_controller(&s, 3).unwrap();
    let lean = run_controller_with(&s, 3, &RunOptions::metrics_only()).unwrap();
    assert!(lean.samples.is_empty());
    assert_eq!(lean.metrics, full.metrics);
    assert_eq!(lean.outcome, full.outcome);
    let shifted = run_controller_with(
        &s,
        3,
        &RunOptions {
            keep_samples: false,
            transient: Some(0.1),
        },
    )
    .unwrap();
    assert_eq!(shifted.metrics.transient, 0.1);
    assert_eq!(shifted.metrics.iae, full.metrics.iae);
}

#[test]
fn compensation_changes_only_the_compensating_run() {
    let s = short_paper();
    let base = run_controller(&s, 2).unwrap();
    let mut s2 = s.clone();
    s2.controllers[2].compensate = true;
    let compensated = run_controller(&s2, 2).unwrap();
    assert!(compensated.compensate && !base.compensate);
    // Same first torque (Δ̂ = 0 at k = 0), different later ones.
    assert_eq!(compensated.samples[0].tau, base.samples[0].tau);
    assert_ne!(compensated.samples[20].tau, base.samples[20].tau);
}

#[test]
fn delta_true_is_recorded_against_the_nominal_model() {
    // With the nominal model equal to the plant, Δ_true at k = 0 is M⁻¹ τ_edis(0) (the only
    // mismatch is the external torque); with lighter nominal masses it is not.
    let s = short_paper();
    let exact = run_controller(&s, 0).unwrap();
    let wrong = run_controller(&s.with_override("nominal.mass_factor", 0.8).unwrap(), 0).unwrap();
    assert_ne!(exact.samples[0].dtrue, wrong.samples[0].dtrue);
    let rigid_nominal = s.with_override("nominal.drag_factor", 2.0).unwrap();
    let rigid = run_controller(&rigid_nominal, 0).unwrap();
    assert_ne!(exact.samples[10].dtrue, rigid.samples[10].dtrue);
}

#[test]
fn torque_limits_are_applied() {
    let s = short_paper()
        .with_override("controllers[0].torque_limit", 5.0)
        .unwrap();
    let r = run_controller(&s, 0).unwrap();
    assert!(
        r.samples
            .iter()
            .all(|x| x.tau.iter().all(|t| t.abs() <= 5.0))
    );
    assert!(
        r.samples
            .iter()
            .any(|x| x.tau.iter().any(|t| t.abs() == 5.0))
    );
    let g = short_paper().with_override("limits.torque", 5.0).unwrap();
    let r2 = run_controller(&g, 0).unwrap();
    assert_eq!(r2.samples, r.samples);
}

#[test]
fn same_scenario_same_run_bit_for_bit() {
    let s = Scenario::from_toml_str(tethys_scenario::examples::NOISY_SENSOR)
        .unwrap()
        .with_override("timing.t_end", 0.2)
        .unwrap();
    let a = run_controller(&s, 1).unwrap();
    let b = run_controller(&s, 1).unwrap();
    assert_eq!(a, b);
    let c = run_controller(&s.with_override("sensor.seed", 43.0).unwrap(), 1).unwrap();
    assert_ne!(a.samples[3].state, c.samples[3].state);
}

#[test]
fn index_beyond_the_list() {
    let e = run_controller(&short_paper(), 4).unwrap_err();
    assert_eq!(e, ScenarioError::NoSuchController { index: 4, count: 4 });
}

#[test]
fn paper_scenario_runs_to_the_end_for_all_four_controllers() {
    let runs = run_all(&Scenario::paper()).unwrap();
    assert_eq!(runs.len(), 4);
    for r in &runs {
        assert!(r.outcome.is_completed(), "{}: {}", r.name, r.outcome.stop);
        assert_eq!(r.samples.len(), 2000, "{}", r.name);
        let last = r.samples.last().unwrap();
        assert!((last.t - 19.99).abs() < 1e-9, "{}", r.name);
    }
}

#[test]
fn the_adaptive_law_runs_on_every_surface() {
    let text = |surface: &str| {
        format!(
            "[reference]\nkind = \"paper\"\n[disturbance]\nkind = \"paper\"\n\
             [timing]\nt_end = 0.5\nts = 0.01\n[initial]\nq0 = [0.15, 0.15]\n\
             [[controllers]]\nkind = \"cnft-asta\"\n[controllers.surface]\n{surface}\n"
        )
    };
    let mut iae = Vec::new();
    for surface in [
        "kind = \"linear\"\nsigma0 = 2.0",
        "kind = \"nsm\"\nsigma = 1.0\nlp = 1.4",
        "kind = \"nftsm\"",
        "",
    ] {
        let s = Scenario::from_toml_str(&text(surface)).unwrap();
        // The written scenario keeps the surface.
        assert_eq!(Scenario::from_toml_str(&s.to_toml_string()).unwrap(), s);
        let r = run_controller(&s, 0).unwrap();
        assert!(r.outcome.is_completed(), "{surface}");
        assert!(
            r.samples[10].telemetry.states.get("alpha").is_some(),
            "{surface}"
        );
        iae.push(r.metrics.iae);
    }
    // Different surfaces, different loops; no `kind` is the NFTSM surface.
    assert_ne!(iae[0], iae[2]);
    assert_ne!(iae[1], iae[2]);
    assert_eq!(iae[2], iae[3]);
    // A surface key of another kind, and a baseline on a surface that is not its own.
    let e = Scenario::from_toml_str(&text("kind = \"linear\"\nphi = 1.3")).unwrap_err();
    assert_eq!(e.path(), Some("controllers[0].surface.phi"), "{e}");
    let e = Scenario::from_toml_str(
        &text("kind = \"nftsm\"").replace("kind = \"cnft-asta\"", "kind = \"smc\""),
    )
    .unwrap_err();
    assert_eq!(e.path(), Some("controllers[0].surface.kind"), "{e}");
    assert!(
        e.to_string().contains("`cnft-asta` takes any surface"),
        "{e}"
    );
}

/// Issue 16, case 4: a horizon whose samples would not fit in memory is refused before time
/// starts, with the figure and what to do; keeping only the metrics is not limited.
#[test]
fn a_trace_too_large_for_memory_is_refused_before_running() {
    let huge = Scenario::paper()
        .with_override("timing.t_end", 1e9)
        .unwrap();
    // Before the check this run grew without bound; now it is refused before time starts.
    let e = run_controller(&huge, 0).unwrap_err();
    assert_eq!(e.path(), Some("timing.t_end"), "{e}");
    let m = e.to_string();
    assert!(
        m.contains("100000000000 samples") && m.contains("GiB"),
        "{m}"
    );
    assert!(m.contains("metrics"), "{m}");
    // The limit is on what is kept: a long run that fits is accepted.
    let per_sample = std::mem::size_of::<tethys_sim::Sample<2>>() as u64;
    let fits = tethys_scenario::MAX_TRACE_BYTES / per_sample;
    assert!(fits > 1_000_000, "{fits}");
}
