//! The claim checks on hand-made experiments: each verdict can go either way, and the stated
//! thresholds are where the verdicts flip.

use super::*;
use crate::experiment::{ControllerResult, Experiment};
use tethys_controllers::NamedStates;
use tethys_core::{JointState, Vector};
use tethys_scenario::ControllerKind;
use tethys_sim::{DivergenceReason, Metrics, Outcome, StopReason};

/// A result whose metrics are all `value` (per link), with the given compensation.
fn result(kind: ControllerKind, compensate: bool, value: f64) -> ControllerResult {
    let v = Vector::<2>::from_element(value);
    ControllerResult {
        name: kind.as_str().to_owned(),
        kind,
        compensate,
        metrics: Metrics {
            samples: 2000,
            ts: 0.01,
            transient: 2.0,
            iae: v,
            rmse: v,
            eci: v,
            integral_abs_error: v * 0.01,
            integral_torque_sq: v * 0.01,
            max_abs_error_after_transient: Some(v),
            torque_total_variation: v,
            torque_sign_reversals: [1000, 1000],
            observer_error_rms: Some(Vector::from_element(0.01)),
            disturbance_rms: Vector::from_element(1.0),
            observer_relative_error: Some(Vector::from_element(0.05)),
            torque_hf_ratio: Vector::from_element(0.5),
            initial_abs_error: Vector::from_element(0.15),
            reaching_time: [Some(value), Some(value)],
            state_min: NamedStates::none(),
            state_max: NamedStates::none(),
        },
        outcome: Outcome {
            stop: StopReason::Completed,
            samples: 2000,
            final_state: JointState::zeros(),
            final_time: 20.0,
        },
        trace_hash: 0,
    }
}

/// The paper's four controllers: baselines at `baseline`, the proposed at `proposed`.
fn experiment(baseline: f64, proposed: f64) -> Experiment {
    let mut results: Vec<ControllerResult> = [
        ControllerKind::Smc,
        ControllerKind::Nsm,
        ControllerKind::Nftsm,
    ]
    .into_iter()
    .map(|k| result(k, false, baseline))
    .collect();
    let mut p = result(ControllerKind::CnftAsta, true, proposed);
    p.metrics.torque_sign_reversals = [10, 10];
    results.push(p);
    Experiment {
        results,
        ts: 0.01,
        t_end: 20.0,
    }
}

fn verdict(exp: &Experiment, id: ClaimId) -> Verdict {
    judge(exp).into_iter().find(|c| c.id == id).unwrap().verdict
}

fn proposed_mut(exp: &mut Experiment) -> &mut ControllerResult {
    exp.results
        .iter_mut()
        .find(|r| r.kind == ControllerKind::CnftAsta)
        .unwrap()
}

#[test]
fn verdicts_count_the_passed_checks() {
    let check = |passed| Check {
        description: String::new(),
        passed,
    };
    assert_eq!(Verdict::of(&[check(true), check(true)]), Verdict::Holds);
    assert_eq!(Verdict::of(&[check(true), check(false)]), Verdict::Partly);
    assert_eq!(Verdict::of(&[check(false)]), Verdict::DoesNotHold);
    assert_eq!(Verdict::of(&[]), Verdict::NotApplicable);
}

#[test]
fn lowest_metric_claims_follow_the_numbers() {
    let better = experiment(10.0, 5.0);
    let worse = experiment(5.0, 10.0);
    for id in [ClaimId::LowestIae, ClaimId::LowestRmse, ClaimId::LowestEci] {
        assert_eq!(verdict(&better, id), Verdict::Holds, "{id:?}");
        assert_eq!(verdict(&worse, id), Verdict::DoesNotHold, "{id:?}");
    }
    // Worse than one baseline on one link: partly.
    let mut mixed = experiment(10.0, 5.0);
    mixed.results[2].metrics.iae[1] = 4.0;
    assert_eq!(verdict(&mixed, ClaimId::LowestIae), Verdict::Partly);
    // A tie is not "lower".
    assert_eq!(
        verdict(&experiment(5.0, 5.0), ClaimId::LowestIae),
        Verdict::DoesNotHold
    );
}

#[test]
fn smc_worst_iae_needs_controller_1_above_all_others() {
    let mut exp = experiment(10.0, 5.0);
    exp.results[0].metrics.iae = Vector::from_element(20.0);
    assert_eq!(verdict(&exp, ClaimId::SmcWorstIae), Verdict::Holds);
    exp.results[1].metrics.iae[0] = 30.0;
    assert_eq!(verdict(&exp, ClaimId::SmcWorstIae), Verdict::Partly);
}

#[test]
fn eci_percentages_reproduce_within_five_points() {
    // The printed percentages lie in 45.9 … 52.7 %.
    // 50 %: within 5 points of every printed value.
    assert_eq!(
        verdict(&experiment(1.0, 0.5), ClaimId::EciPercentages),
        Verdict::Holds
    );
    // 40 %: more than 5 points below every printed value.
    assert_eq!(
        verdict(&experiment(1.0, 0.4), ClaimId::EciPercentages),
        Verdict::DoesNotHold
    );
    // 42 %: within 5 points of Controller 2's 45.9 % (link 1) only.
    assert_eq!(
        verdict(&experiment(1.0, 0.42), ClaimId::EciPercentages),
        Verdict::Partly
    );
}

#[test]
fn observer_overlap_flips_at_ten_percent() {
    let mut exp = experiment(10.0, 5.0);
    proposed_mut(&mut exp).metrics.observer_relative_error = Some(Vector::<2>::new(0.099, 0.0999));
    assert_eq!(verdict(&exp, ClaimId::ObserverOverlap), Verdict::Holds);
    proposed_mut(&mut exp).metrics.observer_relative_error = Some(Vector::<2>::new(0.099, 0.101));
    assert_eq!(verdict(&exp, ClaimId::ObserverOverlap), Verdict::Partly);
    proposed_mut(&mut exp).metrics.observer_relative_error = None;
    assert_eq!(
        verdict(&exp, ClaimId::ObserverOverlap),
        Verdict::NotApplicable
    );
}

#[test]
fn chattering_free_needs_a_tenth_of_every_baselines_variation_and_reversals() {
    // Baseline TV 10, proposed 1 (= 10 %), reversals 10 vs 1000: holds.
    let mut exp = experiment(10.0, 1.0);
    assert_eq!(verdict(&exp, ClaimId::ChatteringFree), Verdict::Holds);
    // Reversals 101 of 1000: the reversal checks fail, the variation checks pass.
    proposed_mut(&mut exp).metrics.torque_sign_reversals = [101, 101];
    assert_eq!(verdict(&exp, ClaimId::ChatteringFree), Verdict::Partly);
    // TV above a tenth too: nothing passes.
    proposed_mut(&mut exp).metrics.torque_total_variation = Vector::from_element(1.01);
    assert_eq!(verdict(&exp, ClaimId::ChatteringFree), Verdict::DoesNotHold);
}

#[test]
fn fastest_reaching_compares_reaching_times_and_skips_zero_initial_errors() {
    let mut exp = experiment(2.0, 1.0);
    assert_eq!(verdict(&exp, ClaimId::FastestReaching), Verdict::Holds);
    // A baseline that never reaches counts as slower; a proposed one that never does, as not.
    exp.results[0].metrics.reaching_time = [None, None];
    assert_eq!(verdict(&exp, ClaimId::FastestReaching), Verdict::Holds);
    proposed_mut(&mut exp).metrics.reaching_time = [None, Some(1.0)];
    assert_eq!(verdict(&exp, ClaimId::FastestReaching), Verdict::Partly);
    proposed_mut(&mut exp).metrics.initial_abs_error = Vector::zeros();
    assert_eq!(
        verdict(&exp, ClaimId::FastestReaching),
        Verdict::NotApplicable
    );
}

#[test]
fn steady_amplitude_compares_with_controllers_2_and_3_only() {
    let mut exp = experiment(10.0, 5.0);
    // Controller 1 below the proposed does not matter.
    exp.results[0].metrics.max_abs_error_after_transient = Some(Vector::from_element(1.0));
    assert_eq!(verdict(&exp, ClaimId::SteadyAmplitude), Verdict::Holds);
    exp.results[2].metrics.max_abs_error_after_transient = Some(Vector::from_element(1.0));
    assert_eq!(verdict(&exp, ClaimId::SteadyAmplitude), Verdict::Partly);
}

#[test]
fn a_missing_or_diverged_controller_makes_every_claim_not_applicable() {
    let mut missing = experiment(10.0, 5.0);
    missing.results.remove(1);
    assert!(
        judge(&missing)
            .iter()
            .all(|c| c.verdict == Verdict::NotApplicable)
    );

    let mut diverged = experiment(10.0, 5.0);
    diverged.results[0].outcome.stop = StopReason::Diverged {
        t: 1.0,
        reason: DivergenceReason::NonFiniteState,
    };
    assert!(
        judge(&diverged)
            .iter()
            .all(|c| c.verdict == Verdict::NotApplicable)
    );

    // A baseline that compensates is not the paper's baseline.
    let mut compensating = experiment(10.0, 5.0);
    compensating.results[0].compensate = true;
    assert!(
        judge(&compensating)
            .iter()
            .all(|c| c.verdict == Verdict::NotApplicable)
    );
}

#[test]
fn numbers_print_with_five_significant_digits() {
    assert_eq!(g(16.842237), "16.842");
    assert_eq!(g(0.0219122), "0.021912");
    assert_eq!(g(3_831_721.1), "3.8317e6");
    assert_eq!(g(0.0), "0");
}
