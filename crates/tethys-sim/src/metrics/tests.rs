//! Tests of the metrics: a hand-computed example for each, and the laws they obey.

use super::{Metrics, MetricsAccumulator};
use crate::{Recorder, Sample};
use proptest::prelude::*;
use tethys_controllers::Telemetry;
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
    assert_eq!(rows.len(), 9 * 2);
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
    assert_eq!(m.rows().len(), 7);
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
