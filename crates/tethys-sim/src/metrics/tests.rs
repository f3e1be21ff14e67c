//! Tests of the metrics: a hand-computed example for each, and the laws they obey.

use super::{Metrics, MetricsAccumulator};
use crate::{Recorder, Sample};
use proptest::prelude::*;
use tethys_controllers::{NamedStates, Telemetry};
use tethys_core::{JointState, Reference, Vector};

/// A sample with error `e` (reference 0), torque `tau`, and optional Δ̂ against Δ_true = 0.
pub(crate) fn sample<const N: usize>(
    k: u64,
    t: f64,
    e: Vector<N>,
    tau: Vector<N>,
    dhat: Option<Vector<N>>,
) -> Sample<N> {
    Sample {
        k,
        t,
        state: JointState::new(e, Vector::zeros()),
        measured: JointState::new(e, Vector::zeros()),
        reference: Reference::hold(Vector::zeros()),
        tau,
        telemetry: Telemetry::default(),
        dhat,
        dtrue: Vector::zeros(),
        tau_ext: Vector::zeros(),
    }
}

fn hand_example() -> Vec<Sample<2>> {
    let e = [0.1, -0.2, 0.3, 0.0, -0.4];
    let tau = [1.0, 3.0, 3.0, 2.0, 4.0];
    let obs = [9.0, 9.0, 0.1, -0.2, 0.2];
    (0..5)
        .map(|k| {
            sample(
                k as u64,
                0.5 * k as f64,
                Vector::<2>::new(e[k], 2.0 * e[k]),
                Vector::<2>::new(tau[k], -tau[k]),
                Some(Vector::<2>::new(obs[k], 0.0)),
            )
        })
        .collect()
}

#[test]
fn hand_computed_metrics() {
    let m = Metrics::from_samples(&hand_example(), 0.5, 1.0);
    let close = |a: f64, b: f64| (a - b).abs() < 1e-12;
    assert_eq!(m.samples, 5);
    assert!(close(m.iae[0], 1.0) && close(m.iae[1], 2.0));
    assert!(close(m.rmse[0], 0.06_f64.sqrt()) && close(m.rmse[1], 2.0 * 0.06_f64.sqrt()));
    assert!(close(m.eci[0], 39.0) && close(m.eci[1], 39.0));
    assert!(close(m.integral_abs_error[0], 0.5) && close(m.integral_abs_error[1], 1.0));
    assert!(close(m.integral_torque_sq[0], 19.5));
    // t ≥ 1 keeps k = 2, 3, 4: |e| = 0.3, 0, 0.4.
    let max = m.max_abs_error_after_transient.unwrap();
    assert!(close(max[0], 0.4) && close(max[1], 0.8));
    // Δτ = 2, 0, −1, 2: variation 5; the zero is skipped, so two reversals.
    assert!(close(m.torque_total_variation[0], 5.0) && close(m.torque_total_variation[1], 5.0));
    assert_eq!(m.torque_sign_reversals, [2, 2]);
    // Observer error over k = 2, 3, 4: 0.1, −0.2, 0.2.
    let obs = m.observer_error_rms.unwrap();
    assert!(close(obs[0], 0.03_f64.sqrt()) && close(obs[1], 0.0));
}

#[test]
fn accumulator_equals_from_samples_and_rows_list_every_metric() {
    let samples = hand_example();
    let mut acc = MetricsAccumulator::new(0.5, 1.0);
    for s in &samples {
        acc.record(s);
    }
    assert_eq!(acc.samples(), 5);
    let m = acc.finish();
    assert_eq!(m, Metrics::from_samples(&samples, 0.5, 1.0));
    let rows = m.rows();
    // 12 metrics on both joints, and the reaching time (e = 0 at t = 1.5 s) on both.
    assert_eq!(rows.len(), 12 * 2 + 2);
    let names: Vec<&str> = rows.iter().map(|r| r.name).collect();
    let mut listed = super::METRIC_NAMES.to_vec();
    listed.retain(|n| names.contains(n));
    assert_eq!(listed, super::METRIC_NAMES, "every metric has a row");
    let find = |name: &str, joint: usize| {
        rows.iter()
            .find(|r| r.name == name && r.joint == joint)
            .map(|r| r.value)
    };
    assert_eq!(find("IAE", 2), Some(m.iae[1]));
    assert_eq!(find("tau_sign_reversals", 1), Some(2.0));
    assert_eq!(
        find("observer_error_rms", 1),
        Some(m.observer_error_rms.unwrap()[0])
    );
    assert_eq!(find("IAE", 3), None);
    assert_eq!(find("reaching_time", 2), Some(1.5));
}

#[test]
fn missing_quantities_give_none() {
    let samples: Vec<Sample<1>> = (0..3)
        .map(|k| {
            sample(
                k,
                k as f64,
                Vector::<1>::new(0.1),
                Vector::<1>::new(1.0),
                None,
            )
        })
        .collect();
    let m = Metrics::from_samples(&samples, 1.0, 10.0);
    assert_eq!(m.observer_error_rms, None);
    assert_eq!(m.max_abs_error_after_transient, None);
    assert_eq!(m.torque_total_variation[0], 0.0);
    assert_eq!(m.torque_sign_reversals, [0]);
    assert_eq!(m.observer_relative_error, None);
    assert_eq!(m.reaching_time, [None]);
    assert_eq!(m.rows().len(), 9);
    let empty = Metrics::<1>::from_samples(&[], 1.0, 0.0);
    assert_eq!(empty.samples, 0);
    assert_eq!(empty.rmse[0], 0.0);
}

#[test]
fn sign_reversals_of_a_known_sequence() {
    // τ = 0, 1, 0, 1, 1, 1, 0, −1, −1, 2: Δτ = 1, −1, 1, 0, 0, −1, −1, 0, 3.
    // Non-zero directions: +, −, +, −, −, + → 4 reversals. Total variation 8.
    let tau = [0.0, 1.0, 0.0, 1.0, 1.0, 1.0, 0.0, -1.0, -1.0, 2.0];
    let samples: Vec<Sample<1>> = tau
        .iter()
        .enumerate()
        .map(|(k, t)| {
            sample(
                k as u64,
                k as f64,
                Vector::<1>::zeros(),
                Vector::<1>::new(*t),
                None,
            )
        })
        .collect();
    let m = Metrics::from_samples(&samples, 1.0, 0.0);
    assert_eq!(m.torque_sign_reversals, [4]);
    assert_eq!(m.torque_total_variation[0], 8.0);
}

#[test]
fn integrals_are_sample_invariant_while_sums_are_not() {
    // e(t) = sin t on [0, 10): ∫|e| dt and ∫τ² dt with τ = e do not depend on Ts, IAE and ECI do.
    let metrics = |ts: f64| {
        let n = (10.0 / ts).round() as u64;
        let samples: Vec<Sample<1>> = (0..n)
            .map(|k| {
                let t = k as f64 * ts;
                let v = Vector::<1>::new(t.sin());
                sample(k, t, v, v, None)
            })
            .collect();
        Metrics::from_samples(&samples, ts, 0.0)
    };
    let (a, b) = (metrics(0.01), metrics(0.005));
    assert!((b.iae[0] / a.iae[0] - 2.0).abs() < 1e-2);
    assert!((b.eci[0] / a.eci[0] - 2.0).abs() < 1e-2);
    let exact_abs = 6.0 + (1.0 - (10.0_f64 - 3.0 * std::f64::consts::PI).cos());
    let exact_sq = 5.0 - (20.0_f64).sin() / 4.0;
    assert!((a.integral_abs_error[0] - exact_abs).abs() < 1e-3 * exact_abs);
    assert!((b.integral_abs_error[0] - exact_abs).abs() < 1e-3 * exact_abs);
    assert!((a.integral_torque_sq[0] - exact_sq).abs() < 1e-3 * exact_sq);
    assert!((b.integral_torque_sq[0] - exact_sq).abs() < 1e-3 * exact_sq);
    assert_eq!(a.integral_abs_error[0], 0.01 * a.iae[0]);
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    /// Laws: scaling the torque by c > 0 scales its total variation by c, keeps the reversal count,
    /// and the count is at most the number of increments minus one.
    #[test]
    fn chattering_index_laws(tau in prop::collection::vec(-10.0..10.0f64, 2..40), c in 0.1..10.0f64) {
        let build = |scale: f64| -> Vec<Sample<1>> {
            tau.iter().enumerate().map(|(k, t)| {
                sample(k as u64, k as f64, Vector::<1>::zeros(), Vector::<1>::new(scale * t), None)
            }).collect()
        };
        let (m1, mc) = (Metrics::from_samples(&build(1.0), 1.0, 0.0), Metrics::from_samples(&build(c), 1.0, 0.0));
        prop_assert!((mc.torque_total_variation[0] - c * m1.torque_total_variation[0]).abs()
            <= 1e-9 * (1.0 + mc.torque_total_variation[0]));
        prop_assert_eq!(m1.torque_sign_reversals, mc.torque_sign_reversals);
        prop_assert!(m1.torque_sign_reversals[0] as usize <= tau.len() - 2);
        let first_to_last = (tau[tau.len() - 1] - tau[0]).abs();
        prop_assert!(m1.torque_total_variation[0] >= first_to_last - 1e-9);
    }
}

/// 1000 samples at Ts = 0.01 s with error `e(t)`, torque `tau(k)`, Δ = 1 and Δ̂ = 1 + `bias`.
fn long_trace(e: impl Fn(f64) -> f64, tau: impl Fn(u32) -> f64, bias: f64) -> Vec<Sample<2>> {
    (0..1000_u32)
        .map(|k| {
            let t = f64::from(k) * 0.01;
            let mut s = sample(
                u64::from(k),
                t,
                Vector::from_element(e(t)),
                Vector::from_element(tau(k)),
                Some(Vector::from_element(1.0 + bias)),
            );
            s.dtrue = Vector::from_element(1.0);
            s
        })
        .collect()
}

fn long_metrics(samples: &[Sample<2>]) -> Metrics<2> {
    let m = Metrics::from_samples(samples, 0.01, 2.0);
    let config = crate::SimConfig::new(10.0, 0.01, 1).unwrap();
    let mut reserved = MetricsAccumulator::for_config(&config, 2.0);
    for s in samples {
        reserved.record(s);
    }
    assert_eq!(reserved.finish(), m, "for_config and new agree");
    m
}

#[test]
fn the_reaching_time_is_the_first_time_within_a_tenth_of_the_initial_error() {
    // e = 0.2 e^{-t}: 10 % at t = ln 10 = 2.3026 s, first sample at or after: 2.31 s.
    let m = long_metrics(&long_trace(|t| 0.2 * (-t).exp(), |_| 1.0, 0.0));
    assert_eq!(m.initial_abs_error, Vector::<2>::from_element(0.2));
    assert_eq!(m.reaching_time, [Some(2.31), Some(2.31)]);
    // Never within 10 %: None; no initial error: None.
    let never = long_metrics(&long_trace(|_| 0.2, |_| 1.0, 0.0));
    assert_eq!(never.reaching_time, [None, None]);
    let none = long_metrics(&long_trace(|_| 0.0, |_| 1.0, 0.0));
    assert_eq!(none.reaching_time, [None, None]);
}

#[test]
fn a_smooth_torque_has_no_high_frequency_share_and_a_chattering_one_has_much() {
    let smooth = long_metrics(&long_trace(|_| 0.0, |_| 5.0, 0.0));
    assert!(
        smooth.torque_hf_ratio.amax() < 1e-12,
        "{}",
        smooth.torque_hf_ratio
    );
    let chatter = long_metrics(&long_trace(
        |_| 0.0,
        |k| 5.0 + if k % 2 == 0 { 1.0 } else { -1.0 },
        0.0,
    ));
    // ±1 around 5, 11-sample window: τ̄ = 5 ∓ 1/11 (six samples of the other sign), so
    // |τ − τ̄| = 1 + 1/11 everywhere, while rms(τ) = √26.
    let expected = (1.0 + 1.0 / 11.0) / 26.0_f64.sqrt();
    for ratio in chatter.torque_hf_ratio.iter() {
        assert!((ratio - expected).abs() < 1e-9, "{ratio} vs {expected}");
    }
    // Fewer samples than the window: no interior sample, a share of 0; one more, one centre.
    let short = long_trace(|_| 0.0, |k| f64::from(k % 2), 0.0);
    assert_eq!(long_metrics(&short[..10]).torque_hf_ratio.amax(), 0.0);
    assert!(long_metrics(&short[..11]).torque_hf_ratio.amax() > 0.0);
}

/// Law: the streaming moving average is the direct one, `τ̄_k = mean(τ_{k−h} ..= τ_{k+h})`.
#[test]
fn the_high_frequency_share_is_that_of_the_centred_moving_average() {
    let tau = |k: u32| (0.37 * f64::from(k)).sin() + if k.is_multiple_of(3) { 0.5 } else { 0.0 };
    let samples = long_trace(|_| 0.0, tau, 0.0);
    let values: Vec<f64> = samples.iter().map(|s| s.tau[0]).collect();
    let half = 5;
    let (mut hf, mut total) = (0.0, 0.0);
    for k in half..values.len() - half {
        let mean = values[k - half..=k + half].iter().sum::<f64>() / 11.0;
        hf += (values[k] - mean).powi(2);
        total += values[k].powi(2);
    }
    let expected = (hf / total).sqrt();
    let got = long_metrics(&samples).torque_hf_ratio[0];
    assert!(
        (got - expected).abs() < 1e-12 * expected,
        "{got} vs {expected}"
    );
}

#[test]
fn the_observer_error_is_relative_to_the_true_disturbance() {
    let m = long_metrics(&long_trace(|_| 0.0, |_| 1.0, 0.05));
    assert_eq!(m.disturbance_rms, Vector::<2>::from_element(1.0));
    let rel = m.observer_relative_error.unwrap();
    assert!((rel[0] - 0.05).abs() < 1e-12, "{rel}");
    let mut calm = long_trace(|_| 0.0, |_| 1.0, 0.05);
    for s in &mut calm {
        s.dtrue = Vector::zeros();
    }
    let calm = long_metrics(&calm);
    assert_eq!(calm.observer_relative_error.unwrap()[0], f64::INFINITY);
}

#[test]
fn state_ranges_cover_the_steady_state_only() {
    let mut samples = long_trace(|_| 0.0, |_| 1.0, 0.0);
    assert!(long_metrics(&samples).state_min.is_empty());
    for s in &mut samples {
        s.telemetry.states = NamedStates::new(
            &["alpha", "beta"],
            [Vector::from_element(s.t), Vector::<2>::new(1.0, 2.0)],
        );
    }
    let m = long_metrics(&samples);
    assert_eq!(m.state_min.get("alpha"), Some(Vector::from_element(2.0)));
    assert_eq!(m.state_max.get("alpha"), Some(Vector::from_element(9.99)));
    assert_eq!(m.state_min.get("beta"), Some(Vector::<2>::new(1.0, 2.0)));
    assert_eq!(m.state_max.get("beta"), m.state_min.get("beta"));
}
