//! Laws of the submerged arm: the worked example of NOTES 6b, exact drag against an independent
//! virtual-work quadrature (NOTES 5), dissipation (NOTES 6), buoyancy (NOTES 4), the lumped
//! disturbance of eq. (2) (NOTES 7) and the fast paths against the defaults.

use super::*;
use crate::testkit::{
    Q_MAX, QD_MAX, angles, check_fast_paths, check_mass_matrix_spd, check_skew_symmetry, close,
    config, drag_by_quadrature, rates, torques,
};
use core::f64::consts::PI;
use proptest::prelude::*;

/// Agreement required between the exact drag and the quadrature, relative to `1 + |τ_D|`.
const QUADRATURE_TOL: f64 = 1e-9;

/// The worked-example point of NOTES 6b.
fn example_point() -> (Vector<2>, Vector<2>) {
    (Vector::<2>::new(0.3, -0.7), Vector::<2>::new(0.8, -1.1))
}

#[track_caller]
fn assert_abs<const R: usize, const C: usize>(
    got: &nalgebra::SMatrix<f64, R, C>,
    want: &nalgebra::SMatrix<f64, R, C>,
    what: &str,
) {
    let err = (got - want).amax();
    assert!(err < 1e-9, "{what}: got {got}, want {want}, error {err:e}");
}

/// NOTES 6b, computed independently of this crate.
#[test]
fn worked_example_notes_6b() {
    let arm = UnderwaterTwoLink::paper();
    let (q, qd) = example_point();
    assert_abs(
        &arm.mass_matrix(&q),
        &Matrix::<2>::new(15.355_630_029_8, 5.982_815_014_9, 5.982_815_014_9, 3.39),
        "M",
    );
    assert_abs(
        &arm.coriolis_matrix(&q, &qd),
        &Matrix::<2>::new(-2.402_287_755_7, -0.655_169_387_9, -1.747_118_367_8, 0.0),
        "C",
    );
    assert_abs(
        &arm.gravity(&q),
        &Vector::<2>::new(94.075_866_026_2, 30.599_488_342_8),
        "G",
    );
    assert_abs(
        &arm.drag_torque(&q, &qd),
        &Vector::<2>::new(4.994_616_894_4, 1.047_839_914_8),
        "τ_D",
    );
    assert_abs(
        &arm.buoyancy_torque(&q),
        &Vector::<2>::new(-34.842_913_343_0, -11.333_143_830_7),
        "τ_B",
    );
    let qdd = arm
        .forward_dynamics(&q, &qd, &Vector::<2>::zeros())
        .unwrap();
    assert_abs(
        &qdd,
        &Vector::<2>::new(-6.179_359_879_6, 5.325_509_539_0),
        "q̈",
    );
    // The dry arm shares M, C and G.
    assert_eq!(arm.arm().mass_matrix(&q), arm.mass_matrix(&q));
    assert_eq!(arm.arm().gravity(&q), arm.gravity(&q));
    assert_eq!(arm.params(), arm.arm().params());
}

/// NOTES 5: `q̇1 + q̇2 = 0` makes `v_n` constant along link 2; handled exactly, no division.
#[test]
fn drag_with_constant_velocity_on_link_2() {
    let arm = UnderwaterTwoLink::paper();
    let p = arm.params();
    let q = Vector::<2>::new(0.4, 1.1);
    let qd = Vector::<2>::new(1.3, -1.3);
    let tau = arm.drag_torque(&q, &qd);
    assert!(tau.iter().all(|x| x.is_finite()));
    // Closed form: v = L1 q̇1 c2 on the whole of link 2.
    let k1 = 0.5 * p.rho_fluid * p.drag_coeff * p.d1;
    let k2 = 0.5 * p.rho_fluid * p.drag_coeff * p.d2;
    let v = p.l1 * qd[0] * q[1].cos();
    let f = k2 * v * v.abs();
    let own1 = k1 * qd[0] * qd[0].abs() * p.l1.powi(4) / 4.0;
    let want = Vector::<2>::new(
        own1 + f * (p.l1 * q[1].cos() * p.l2 + p.l2 * p.l2 / 2.0),
        f * p.l2 * p.l2 / 2.0,
    );
    close(&tau, &want, 1e-13, "τ_D with q̇1 + q̇2 = 0").unwrap();
    close(
        &tau,
        &drag_by_quadrature(p, &q, &qd),
        QUADRATURE_TOL,
        "quadrature",
    )
    .unwrap();
}

/// Zero drag coefficient and zero gravity give back the dry arm exactly.
#[test]
fn no_drag_and_no_gravity_is_the_dry_arm() {
    let p = TwoLinkParams {
        drag_coeff: 0.0,
        g: 0.0,
        ..TwoLinkParams::paper()
    };
    let wet = UnderwaterTwoLink::new(p).unwrap();
    let (q, qd) = example_point();
    assert_eq!(wet.hydrodynamics(&q, &qd), Vector::<2>::zeros());
    assert_eq!(wet.bias(&q, &qd), wet.arm().bias(&q, &qd));
}

/// A strategy for states where `v_n` changes sign strictly inside link 2: `|cos q2| ≥ 1/2`,
/// `b = q̇1 + q̇2` with `0.2 ≤ |b| ≤ 1.5`, and the root at a fraction `r ∈ [0.05, 0.95]` of `L2`,
/// so that `|q̇1| ≤ 2.85` and `|q̇2| ≤ 4.35` stay inside `[−QD_MAX, QD_MAX]`.
fn sign_change_on_link_2() -> impl Strategy<Value = (Vector<2>, Vector<2>)> {
    let q2 = prop_oneof![
        -PI / 3.0..PI / 3.0,
        2.0 * PI / 3.0..PI,
        -PI..-2.0 * PI / 3.0
    ];
    let b = prop_oneof![0.2f64..1.5, -1.5f64..-0.2];
    (-Q_MAX..Q_MAX, q2, b, 0.05f64..0.95).prop_map(|(q1, q2, b, r)| {
        let p = TwoLinkParams::paper();
        // v_n(x) = L1 q̇1 c2 + b x vanishes at x = r L2.
        let qd1 = -b * r * p.l2 / (p.l1 * q2.cos());
        (Vector::<2>::new(q1, q2), Vector::<2>::new(qd1, b - qd1))
    })
}

proptest! {
    #![proptest_config(config())]

    #[test]
    fn mass_matrix_is_symmetric_positive_definite(q in angles()) {
        check_mass_matrix_spd(&UnderwaterTwoLink::paper(), &q)?;
    }

    #[test]
    fn mdot_minus_2c_is_skew_symmetric(q in angles(), qd in rates(), xi in rates()) {
        check_skew_symmetry(&UnderwaterTwoLink::paper(), &q, &qd, &xi)?;
    }

    /// The overridden `mass_and_bias`, `bias` and `forward_dynamics` (shared trigonometry,
    /// explicit 2 × 2 solve) equal the trait defaults with a Cholesky solve; also
    /// `inverse_dynamics(forward_dynamics(τ)) = τ`.
    #[test]
    fn fast_paths_match_defaults(q in angles(), qd in rates(), tau in torques()) {
        check_fast_paths(&UnderwaterTwoLink::paper(), &q, &qd, &tau)?;
    }

    #[test]
    fn drag_vanishes_at_rest(q in angles()) {
        let arm = UnderwaterTwoLink::paper();
        prop_assert_eq!(arm.drag_torque(&q, &Vector::<2>::zeros()), Vector::<2>::zeros());
    }

    /// NOTES 6: with `τ_w` on the left of eq. (1), drag dissipates, `q̇ᵀ τ_D ≥ 0`.
    #[test]
    fn drag_is_dissipative(q in angles(), qd in rates()) {
        let tau = UnderwaterTwoLink::paper().drag_torque(&q, &qd);
        let power = qd.dot(&tau);
        let scale = (qd[0] * tau[0]).abs() + (qd[1] * tau[1]).abs();
        prop_assert!(power >= -1e-14 * scale, "q̇ᵀτ_D = {power} at q = {q}, q̇ = {qd}");
    }

    /// NOTES 5: the exact piecewise integral equals a virtual-work quadrature.
    #[test]
    fn drag_matches_quadrature(q in angles(), qd in rates()) {
        let arm = UnderwaterTwoLink::paper();
        let want = drag_by_quadrature(arm.params(), &q, &qd);
        close(&arm.drag_torque(&q, &qd), &want, QUADRATURE_TOL, "τ_D vs quadrature")?;
    }

    /// NOTES 5, the split: `v_n` changes sign inside link 2.
    #[test]
    fn drag_matches_quadrature_when_link_2_velocity_changes_sign(
        (q, qd) in sign_change_on_link_2()
    ) {
        let arm = UnderwaterTwoLink::paper();
        let p = arm.params();
        prop_assert!(qd.amax() <= QD_MAX);
        let v0 = p.l1 * qd[0] * q[1].cos();
        let v_end = v0 + (qd[0] + qd[1]) * p.l2;
        prop_assert!(v0 * v_end < 0.0, "no sign change: v(0) = {v0}, v(L2) = {v_end}");
        let want = drag_by_quadrature(p, &q, &qd);
        close(&arm.drag_torque(&q, &qd), &want, QUADRATURE_TOL, "τ_D vs quadrature")?;
    }

    /// NOTES 5: `q̇1 + q̇2 = 0`, constant `v_n` along link 2.
    #[test]
    fn drag_matches_quadrature_with_opposite_rates(q in angles(), w in -QD_MAX..QD_MAX) {
        let arm = UnderwaterTwoLink::paper();
        let qd = Vector::<2>::new(w, -w);
        let want = drag_by_quadrature(arm.params(), &q, &qd);
        close(&arm.drag_torque(&q, &qd), &want, QUADRATURE_TOL, "τ_D vs quadrature")?;
    }

    /// `τ_D(q, λ q̇) = λ |λ| τ_D(q, q̇)`: the drag is a signed square of the velocity.
    #[test]
    fn drag_scales_as_signed_square(q in angles(), qd in rates(), lambda in -3.0f64..3.0) {
        let arm = UnderwaterTwoLink::paper();
        let scaled = arm.drag_torque(&q, &(qd * lambda));
        let want = arm.drag_torque(&q, &qd) * (lambda * lambda.abs());
        close(&scaled, &want, 1e-12, "τ_D(λ q̇)")?;
    }

    /// NOTES 4: `τ_B = −(ρ_f/ρ_m) G`, and `τ_w = τ_D + τ_B`.
    #[test]
    fn buoyancy_opposes_gravity(q in angles(), qd in rates()) {
        let arm = UnderwaterTwoLink::paper();
        let g = arm.gravity(&q);
        close(&arm.buoyancy_torque(&q), &(g * -(1000.0 / 2700.0)), 1e-14, "τ_B")?;
        let tau_w = arm.drag_torque(&q, &qd) + arm.buoyancy_torque(&q);
        close(&arm.hydrodynamics(&q, &qd), &tau_w, 1e-14, "τ_w")?;
    }

    /// NOTES 7: with the nominal model another value of the same type, the lumped disturbance of
    /// eq. (2) is the leftover `Δ = q̈ − M0⁻¹ u − f`, which satisfies
    /// `M0 Δ = τ_edis − M_Δ q̈ − C_Δ q̇ − G_Δ − τ_wΔ` (`M_Δ` multiplies `q̈`, not `x2`), and is
    /// `M⁻¹ τ_edis` when the nominal model is exact.
    #[test]
    fn lumped_disturbance_is_the_leftover(
        q in angles(), qd in rates(), u in torques(), tau_edis in torques(), k in 0.5f64..1.5,
    ) {
        let truth = UnderwaterTwoLink::paper();
        let nominal = UnderwaterTwoLink::new(truth.params().with_mass_factor(k)).unwrap();
        let qdd = truth.forward_dynamics(&q, &qd, &(u + tau_edis)).unwrap();
        let f = nominal.forward_dynamics(&q, &qd, &Vector::<2>::zeros()).unwrap();
        let m0_inv_u = nominal.forward_dynamics(&q, &qd, &u).unwrap() - f;
        let delta = qdd - m0_inv_u - f;

        let (m, h) = truth.mass_and_bias(&q, &qd);
        let (m0, h0) = nominal.mass_and_bias(&q, &qd);
        let rhs = tau_edis - (m - m0) * qdd - (h - h0);
        let scale = tau_edis.norm() + (m - m0).amax() * qdd.norm() + h.norm() + h0.norm();
        prop_assert!((m0 * delta - rhs).norm() <= 1e-11 * (1.0 + scale), "M0 Δ = {}, rhs {rhs}", m0 * delta);

        let exact = truth.forward_dynamics(&q, &qd, &u).unwrap();
        let delta_exact = qdd - exact;
        let want = m.cholesky().unwrap().solve(&tau_edis);
        close(&delta_exact, &want, 1e-10, "Δ with exact nominal")?;
    }
}
