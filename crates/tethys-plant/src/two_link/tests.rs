//! Laws of the rigid arm: `M` SPD and from the point-mass kinetic energy, `Ṁ − 2C` skew,
//! `C q̇` from the Lagrangian, `G = ∂U/∂q` (NOTES 1), and the fast paths against the defaults.

use super::*;
use crate::testkit::{
    angles, check_fast_paths, check_mass_matrix_spd, check_skew_symmetry, close, config, gradient,
    mass_matrix_rate, point_mass_kinetic_energy, potential_energy, rates, torques,
};
use proptest::prelude::*;

/// NOTES 1: at a point where `cos q1 ≠ cos q2`, `G1` has the `cos q1` form, which is the gradient
/// of the potential energy; the printed `cos q2` form is not.
#[test]
fn gravity_uses_cos_q1() {
    let arm = TwoLinkArm::paper();
    let p = *arm.params();
    let q = Vector::<2>::new(0.3, -0.7);
    assert!((q[0].cos() - q[1].cos()).abs() > 0.15);
    let g = arm.gravity(&q);
    let c12 = (q[0] + q[1]).cos();
    let corrected = (p.m1 + p.m2) * p.l1 * p.g * q[0].cos() + p.m2 * p.l2 * p.g * c12;
    let printed = (p.m1 + p.m2) * p.l1 * p.g * q[1].cos() + p.m2 * p.l2 * p.g * c12;
    assert!(
        (g[0] - corrected).abs() < 1e-12,
        "G1 = {}, cos q1 form {corrected}",
        g[0]
    );
    assert!((g[1] - p.m2 * p.l2 * p.g * c12).abs() < 1e-12);
    let grad = gradient(|q| potential_energy(&p, q), &q);
    assert!((g - grad).norm() < 1e-7, "G = {g}, ∂U/∂q = {grad}");
    assert!(
        (printed - grad[0]).abs() > 10.0,
        "the printed form should differ"
    );
}

#[test]
fn arm_in_air_has_no_hydrodynamics() {
    let arm = TwoLinkArm::paper();
    let q = Vector::<2>::new(0.3, -0.7);
    let qd = Vector::<2>::new(0.8, -1.1);
    assert_eq!(arm.hydrodynamics(&q, &qd), Vector::<2>::zeros());
}

#[test]
fn gravity_vanishes_without_g() {
    let arm = TwoLinkArm::new(TwoLinkParams {
        g: 0.0,
        ..TwoLinkParams::paper()
    })
    .unwrap();
    assert_eq!(
        arm.gravity(&Vector::<2>::new(0.3, -0.7)),
        Vector::<2>::zeros()
    );
}

/// A non-finite `q2` makes `M(q)` fail Sylvester's test: the typed error, never a panic. `M` does
/// not depend on `q1`, so a non-finite `q1` gives a non-finite `q̈`, exactly as the Cholesky default.
#[test]
fn forward_dynamics_rejects_non_finite_q2() {
    let arm = TwoLinkArm::paper();
    let zero = Vector::<2>::zeros();
    for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        let q = Vector::<2>::new(0.0, bad);
        assert_eq!(
            arm.forward_dynamics(&q, &zero, &zero),
            Err(Error::MassMatrixNotPositiveDefinite),
            "q = {q}"
        );
        assert!(arm.mass_matrix(&q).cholesky().is_none());
        let q = Vector::<2>::new(bad, 0.0);
        let qdd = arm.forward_dynamics(&q, &zero, &zero).unwrap();
        assert!(qdd.iter().all(|x| x.is_nan()), "q̈ = {qdd}");
    }
}

proptest! {
    #![proptest_config(config())]

    #[test]
    fn mass_matrix_is_symmetric_positive_definite(q in angles()) {
        check_mass_matrix_spd(&TwoLinkArm::paper(), &q)?;
    }

    /// NOTES 3: `½ q̇ᵀ M q̇` is the kinetic energy of point masses at the link tips.
    #[test]
    fn mass_matrix_is_point_mass_kinetic_energy(q in angles(), qd in rates()) {
        let arm = TwoLinkArm::paper();
        let t = 0.5 * qd.dot(&(arm.mass_matrix(&q) * qd));
        let expected = point_mass_kinetic_energy(arm.params(), &q, &qd);
        prop_assert!((t - expected).abs() <= 1e-12 * (1.0 + expected), "{t} vs {expected}");
    }

    /// NOTES 2: `C` is a 2 × 2 matrix with `ξᵀ (Ṁ − 2C) ξ = 0`.
    #[test]
    fn mdot_minus_2c_is_skew_symmetric(q in angles(), qd in rates(), xi in rates()) {
        check_skew_symmetry(&TwoLinkArm::paper(), &q, &qd, &xi)?;
    }

    /// `C q̇ = Ṁ q̇ − ∂(½ q̇ᵀ M q̇)/∂q`, the Euler–Lagrange velocity terms.
    #[test]
    fn coriolis_torque_matches_lagrangian(q in angles(), qd in rates()) {
        let arm = TwoLinkArm::paper();
        let grad_t = gradient(|q| 0.5 * qd.dot(&(arm.mass_matrix(q) * qd)), &q);
        let expected = mass_matrix_rate(&arm, &q, &qd) * qd - grad_t;
        let c_qd = arm.coriolis_matrix(&q, &qd) * qd;
        close(&c_qd, &expected, 1e-7, "C q̇")?;
    }

    /// NOTES 1: `G = ∂U/∂q` for point masses at the tips, angles from the horizontal.
    #[test]
    fn gravity_is_gradient_of_potential(q in angles()) {
        let arm = TwoLinkArm::paper();
        let grad = gradient(|q| potential_energy(arm.params(), q), &q);
        close(&arm.gravity(&q), &grad, 1e-8, "G vs ∂U/∂q")?;
    }

    #[test]
    fn fast_paths_match_defaults(q in angles(), qd in rates(), tau in torques()) {
        check_fast_paths(&TwoLinkArm::paper(), &q, &qd, &tau)?;
    }
}
