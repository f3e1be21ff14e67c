//! The adaptive law (9) and the options of NOTES 11–12, on the law itself.

use proptest::prelude::*;
use tethys_controllers::{
    Adaptation, AdaptiveSuperTwisting, BetaPlacement, CnftAstaParams, Error, ReachingLaw,
};
use tethys_core::{Vector, sign};

const NO_CLIPPING: Vector<2> = Vector::<2>::new(0.0, 0.0);

fn params() -> impl Strategy<Value = CnftAstaParams> {
    (
        (
            prop_oneof![Just(0.0), 0.0f64..1.0],
            0.01f64..2.0,
            0.1f64..10.0,
            0.1f64..4.0,
        ),
        (0.01f64..0.5, 0.05f64..2.0, 0.0f64..2.0, 0.0f64..2.0),
        (any::<bool>(), any::<bool>()),
    )
        .prop_map(
            |((alpha_m, r0, omega1, phi1), (rho0, kappa, alpha0, beta0), (scalar, inside))| {
                CnftAstaParams {
                    alpha_m,
                    r0,
                    omega1,
                    phi1,
                    rho0,
                    kappa,
                    alpha0,
                    beta0,
                    adaptation: if scalar {
                        Adaptation::Scalar
                    } else {
                        Adaptation::PerJoint
                    },
                    beta_placement: if inside {
                        BetaPlacement::InsideIntegral
                    } else {
                        BetaPlacement::OutsideIntegral
                    },
                    ..CnftAstaParams::paper()
                }
            },
        )
}

/// Sliding variables that often sit exactly on the thresholds 0 and ±ρ0.
fn s_sequence(rho0: f64) -> impl Strategy<Value = Vec<Vector<2>>> {
    let c = prop_oneof![
        Just(0.0),
        Just(rho0),
        Just(-rho0),
        -3.0 * rho0..3.0 * rho0,
        -1.0f64..1.0,
    ];
    prop::collection::vec((c.clone(), c).prop_map(|(a, b)| Vector::<2>::new(a, b)), 40)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(128))]

    /// Eq. (9): α ≤ α_m ⇒ α̇ = r0; α > α_m ⇒ α̇ = ω1 √(Φ1/2) sign(|s_i| − ρ0) (‖s‖ for the scalar
    /// option); β̇ = 2κ α̇; α and β never negative nor NaN (clamped at 0 where an Euler step of a
    /// large Ts would overshoot).
    #[test]
    fn adaptive_gains_follow_eq_9(
        (p, seq) in params().prop_flat_map(|p| (Just(p), s_sequence(p.rho0))),
        ts in prop_oneof![1e-4f64..1e-2, 0.01f64..0.5],
    ) {
        let mut law = AdaptiveSuperTwisting::<2>::new(p).unwrap();
        let decrease_rate = p.omega1 * (p.phi1 / 2.0).sqrt();
        for s in &seq {
            let (alpha, beta) = (law.alpha(), law.beta());
            law.advance(s, ts, &NO_CLIPPING);
            let (next_alpha, next_beta) = (law.alpha(), law.beta());
            for i in 0..2 {
                let driver = match p.adaptation {
                    Adaptation::PerJoint => s[i].abs(),
                    Adaptation::Scalar => s.norm(),
                };
                let d_alpha = next_alpha[i] - alpha[i];
                if alpha[i] <= p.alpha_m {
                    prop_assert!((d_alpha - p.r0 * ts).abs() <= 1e-12, "α̇ ≠ r0: Δα = {d_alpha}");
                } else {
                    let step = ts * decrease_rate * sign(driver - p.rho0);
                    if alpha[i] + step >= 0.0 {
                        prop_assert!((d_alpha - step).abs() <= 1e-12, "Δα = {d_alpha}, expected {step}");
                    } else {
                        prop_assert_eq!(next_alpha[i], 0.0);
                    }
                }
                let d_beta = 2.0 * p.kappa * d_alpha;
                if beta[i] + d_beta >= 0.0 {
                    prop_assert!((next_beta[i] - beta[i] - d_beta).abs() <= 1e-12, "β̇ ≠ 2κα̇");
                } else {
                    prop_assert_eq!(next_beta[i], 0.0);
                }
                prop_assert!(next_alpha[i].is_finite() && next_alpha[i] >= 0.0);
                prop_assert!(next_beta[i].is_finite() && next_beta[i] >= 0.0);
            }
            if p.adaptation == Adaptation::Scalar {
                prop_assert_eq!(next_alpha[0], next_alpha[1]);
                prop_assert_eq!(next_beta[0], next_beta[1]);
            }
        }
    }
}

/// NOTES 11: per-joint gains follow their own |s_i|; the scalar option follows ‖s‖.
#[test]
fn per_joint_and_scalar_adaptation_differ_as_specified() {
    let s = Vector::<2>::new(0.1, 0.01); // |s1| > ρ0 > |s2|, ‖s‖ > ρ0
    let ts = 1e-3;
    let start = CnftAstaParams {
        alpha0: 1.0,
        beta0: 1.0,
        ..CnftAstaParams::paper()
    }; // α > α_m
    let rate = 5.0 * ts; // ω1 √(Φ1/2) Ts = 5 · 1 · Ts

    let mut per_joint = AdaptiveSuperTwisting::<2>::new(start).unwrap();
    per_joint.advance(&s, ts, &NO_CLIPPING);
    assert!((per_joint.alpha() - Vector::<2>::new(1.0 + rate, 1.0 - rate)).amax() < 1e-15);
    assert!((per_joint.beta() - Vector::<2>::new(1.0 + rate, 1.0 - rate)).amax() < 1e-15); // 2κ = 1

    let scalar = CnftAstaParams {
        adaptation: Adaptation::Scalar,
        ..start
    };
    let mut scalar = AdaptiveSuperTwisting::<2>::new(scalar).unwrap();
    scalar.advance(&s, ts, &NO_CLIPPING);
    assert!((scalar.alpha() - Vector::<2>::repeat(1.0 + rate)).amax() < 1e-15);

    // Both start at α0 = 0 in the paper and grow at r0 while α ≤ α_m.
    let mut paper = AdaptiveSuperTwisting::<2>::paper();
    paper.advance(&s, ts, &NO_CLIPPING);
    assert!((paper.alpha() - Vector::<2>::repeat(0.5 * ts)).amax() < 1e-18);
}

/// NOTES 11: in u_re, component i uses α_i and the vector norm ‖s‖ in s/‖s‖^{1/2}.
#[test]
fn reaching_term_uses_per_joint_alpha_and_the_vector_norm() {
    let p = CnftAstaParams {
        alpha0: 2.0,
        k1: 0.0,
        ..CnftAstaParams::paper()
    };
    let mut law = AdaptiveSuperTwisting::<2>::new(p).unwrap();
    // Make α differ per joint: joint 1 above ρ0 (grows), joint 2 below (shrinks).
    law.advance(&Vector::<2>::new(1.0, 0.0), 0.1, &NO_CLIPPING);
    let alpha = law.alpha();
    assert!(alpha[0] > alpha[1]);
    let s = Vector::<2>::new(3.0, 4.0);
    let expected = alpha.component_mul(&s) / 5f64.sqrt()
        + law.beta().component_mul(&law.integral_normalized())
        + p.k2 * law.integral_s();
    assert!((law.acceleration(&s) - expected).amax() < 1e-14);
}

/// NOTES 12: β outside the integral (as printed) multiplies the whole integral by the current β;
/// inside (the proof's form) each sample is weighted by the β of its own time.
#[test]
fn beta_placement_options_integrate_as_specified() {
    let ts = 0.01;
    let s = Vector::<2>::new(0.3, -0.4); // s/‖s‖ = (0.6, −0.8)
    let unit = s / 0.5;
    let mut outside = AdaptiveSuperTwisting::<2>::paper();
    let inside = CnftAstaParams {
        beta_placement: BetaPlacement::InsideIntegral,
        ..CnftAstaParams::paper()
    };
    let mut inside = AdaptiveSuperTwisting::<2>::new(inside).unwrap();
    let (mut sum_unit, mut sum_weighted) = (Vector::<2>::zeros(), Vector::<2>::zeros());
    for _ in 0..20 {
        // β_k as used at t_k; both laws adapt identically.
        let beta = outside.beta();
        assert_eq!(beta, inside.beta());
        sum_unit += ts * unit;
        sum_weighted += ts * beta.component_mul(&unit);
        outside.advance(&s, ts, &NO_CLIPPING);
        inside.advance(&s, ts, &NO_CLIPPING);
    }
    assert!((outside.integral_normalized() - sum_unit).amax() < 1e-14);
    assert!((inside.integral_normalized() - sum_weighted).amax() < 1e-14);

    let zero = Vector::<2>::zeros();
    let beta = outside.beta();
    let k2_term = 0.1 * outside.integral_s();
    assert!(
        (outside.acceleration(&zero) - (beta.component_mul(&sum_unit) + k2_term)).amax() < 1e-14
    );
    assert!((inside.acceleration(&zero) - (sum_weighted + k2_term)).amax() < 1e-14);
    // β grew during the run, so the two readings differ.
    assert!((outside.acceleration(&zero) - inside.acceleration(&zero)).amax() > 1e-4);
}

/// NOTES 13: at s = 0 the terms s/‖s‖^{1/2} and s/‖s‖ are 0: the normalised integral does not move.
#[test]
fn zero_sliding_variable_adds_nothing_to_the_normalised_integral() {
    let mut law = AdaptiveSuperTwisting::<2>::new(CnftAstaParams {
        alpha0: 3.0,
        ..CnftAstaParams::paper()
    })
    .unwrap();
    let zero = Vector::<2>::zeros();
    assert_eq!(law.acceleration(&zero), zero);
    law.advance(&Vector::<2>::new(0.2, -0.1), 1e-3, &NO_CLIPPING);
    let before = law.integral_normalized();
    law.advance(&zero, 1e-3, &NO_CLIPPING);
    assert_eq!(law.integral_normalized(), before);
    assert!(law.acceleration(&zero).iter().all(|x| x.is_finite()));
}

/// Direct calls of the law with bad input change nothing (no NaN can enter the states).
#[test]
fn law_ignores_steps_with_non_finite_input() {
    let mut law = AdaptiveSuperTwisting::<2>::paper();
    law.advance(&Vector::<2>::new(0.3, -0.2), 1e-3, &NO_CLIPPING);
    let before = law;
    law.advance(&Vector::<2>::new(f64::NAN, 0.1), 1e-3, &NO_CLIPPING);
    law.advance(&Vector::<2>::new(f64::INFINITY, 0.1), 1e-3, &NO_CLIPPING);
    for ts in [0.0, -1e-3, f64::NAN, f64::INFINITY] {
        law.advance(&Vector::<2>::new(0.3, -0.2), ts, &NO_CLIPPING);
    }
    assert_eq!(law, before);
}

/// Table 1's CNFT-ASTA parameters, α0 = β0 = 0, and the field names in errors.
#[test]
fn cnft_asta_parameters_are_table_1_and_validated() {
    let p = CnftAstaParams::paper();
    assert_eq!(
        (
            p.k1, p.k2, p.omega1, p.phi1, p.alpha_m, p.r0, p.rho0, p.kappa, p.alpha0, p.beta0
        ),
        (15.0, 0.1, 5.0, 2.0, 0.5, 0.5, 0.05, 0.5, 0.0, 0.0)
    );
    assert_eq!(
        (p.adaptation, p.beta_placement),
        (Adaptation::PerJoint, BetaPlacement::OutsideIntegral)
    );
    assert_eq!(p.validate(), Ok(()));
    assert_eq!(*AdaptiveSuperTwisting::<2>::paper().params(), p);

    type Set = fn(&mut CnftAstaParams, f64);
    let fields: [(&str, Set, f64); 10] = [
        ("k1", |p, v| p.k1 = v, -1.0),
        ("k2", |p, v| p.k2 = v, -1.0),
        ("omega1", |p, v| p.omega1 = v, 0.0),
        ("phi1", |p, v| p.phi1 = v, 0.0),
        ("alpha_m", |p, v| p.alpha_m = v, -0.1),
        ("r0", |p, v| p.r0 = v, 0.0),
        ("rho0", |p, v| p.rho0 = v, 0.0),
        ("kappa", |p, v| p.kappa = v, 0.0),
        ("alpha0", |p, v| p.alpha0 = v, -1.0),
        ("beta0", |p, v| p.beta0 = v, -1.0),
    ];
    for (name, set, bad) in fields {
        for value in [bad, f64::NAN, f64::INFINITY] {
            let mut p = CnftAstaParams::paper();
            set(&mut p, value);
            let err = AdaptiveSuperTwisting::<2>::new(p).unwrap_err();
            assert!(
                matches!(err, Error::InvalidParameter { name: n, .. } if n == name),
                "{name}: {err:?}"
            );
        }
    }
}
