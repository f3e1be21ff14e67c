//! The derived indices on hand-made traces.

use super::*;
use tethys_controllers::Telemetry;
use tethys_core::{JointState, Reference, Vector};

/// 1000 samples at Ts = 0.01 s with error `e(t)`, torque `tau(k)`, Δ = 1 and Δ̂ = 1 + `bias`.
fn trace(e: impl Fn(f64) -> f64, tau: impl Fn(u32) -> f64, bias: f64) -> Vec<Sample<2>> {
    (0..1000_u32)
        .map(|k| {
            let t = f64::from(k) * 0.01;
            let q = Vector::<2>::from_element(e(t));
            Sample {
                k: u64::from(k),
                t,
                state: JointState {
                    q,
                    qd: Vector::zeros(),
                },
                measured: JointState {
                    q,
                    qd: Vector::zeros(),
                },
                reference: Reference::new(Vector::zeros(), Vector::zeros(), Vector::zeros()),
                tau: Vector::from_element(tau(k)),
                telemetry: Telemetry::default(),
                dhat: Some(Vector::from_element(1.0 + bias)),
                dtrue: Vector::from_element(1.0),
                tau_ext: Vector::zeros(),
            }
        })
        .collect()
}

fn derived(samples: &[Sample<2>]) -> Derived {
    let metrics = Metrics::from_samples(samples, 0.01, 2.0);
    Derived::from_samples(samples, &metrics, 0.01, 2.0)
}

#[test]
fn the_reaching_time_is_the_first_time_within_a_tenth_of_the_initial_error() {
    // e = 0.2 e^{-t}: 10 % at t = ln 10 = 2.3026 s, first sample at or after: 2.31 s.
    let d = derived(&trace(|t| 0.2 * (-t).exp(), |_| 1.0, 0.0));
    assert_eq!(d.initial_error, [0.2, 0.2]);
    assert_eq!(d.reaching_time, [Some(2.31), Some(2.31)]);
    // Never within 10 %: None; no initial error: None.
    assert_eq!(
        derived(&trace(|_| 0.2, |_| 1.0, 0.0)).reaching_time,
        [None, None]
    );
    assert_eq!(
        derived(&trace(|_| 0.0, |_| 1.0, 0.0)).reaching_time,
        [None, None]
    );
}

#[test]
fn a_smooth_torque_has_no_high_frequency_share_and_a_chattering_one_has_much() {
    let smooth = derived(&trace(|_| 0.0, |_| 5.0, 0.0));
    assert!(
        smooth.torque_hf_ratio[0] < 1e-12,
        "{:?}",
        smooth.torque_hf_ratio
    );
    let chatter = derived(&trace(
        |_| 0.0,
        |k| 5.0 + if k % 2 == 0 { 1.0 } else { -1.0 },
        0.0,
    ));
    // ±1 around 5, 11-sample window: τ̄ = 5 ∓ 1/11 (six samples of the other sign), so
    // |τ − τ̄| = 1 + 1/11 everywhere, while rms(τ) = √26.
    let expected = (1.0 + 1.0 / 11.0) / 26.0_f64.sqrt();
    for ratio in chatter.torque_hf_ratio {
        assert!((ratio - expected).abs() < 1e-9, "{ratio} vs {expected}");
    }
}

#[test]
fn the_observer_error_is_relative_to_the_true_disturbance() {
    let d = derived(&trace(|_| 0.0, |_| 1.0, 0.05));
    assert_eq!(d.dtrue_rms, [1.0, 1.0]);
    let rel = d.observer_relative_error.unwrap();
    assert!((rel[0] - 0.05).abs() < 1e-12, "{rel:?}");
}

#[test]
fn gain_ranges_cover_the_steady_state_only() {
    let mut samples = trace(|_| 0.0, |_| 1.0, 0.0);
    assert_eq!(derived(&samples).alpha_range, None);
    for s in &mut samples {
        s.telemetry.alpha = Some(Vector::from_element(s.t));
        s.telemetry.beta = Some(Vector::<2>::new(1.0, 2.0));
    }
    let d = derived(&samples);
    assert_eq!(d.alpha_range, Some([(2.0, 9.99), (2.0, 9.99)]));
    assert_eq!(d.beta_range, Some([(1.0, 1.0), (2.0, 2.0)]));
}

#[test]
fn the_trace_hash_sees_every_bit() {
    let a = trace(|_| 0.1, |_| 1.0, 0.0);
    let mut b = a.clone();
    b[500].tau[1] = f64::from_bits(b[500].tau[1].to_bits() + 1);
    assert_eq!(derived(&a).trace_hash, derived(&a).trace_hash);
    assert_ne!(derived(&a).trace_hash, derived(&b).trace_hash);
}
