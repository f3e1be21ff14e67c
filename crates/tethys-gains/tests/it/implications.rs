//! Property 1: the printed conditions imply the definiteness they are meant to give,
//! (10) ⇒ Ω > 0 and (11) ⇒ Ψ > 0, decided by exact Sylvester minors (NOTES 19).
//!
//! Bounds and `α` are sampled log-uniformly over many decades; the gains sit either just above
//! their thresholds (factor `1 + 1e-9 … 1 + 1e-3`) or far above (`×10 … ×1e3`). The entries of Ω
//! and Ψ are evaluated exactly, from the printed formulas, for the sampled f64 inputs, and the
//! library's f64 verdict must agree with the exact one.

use crate::common::{
    self, above_one, decades, exact_minors_arrow, exact_omega, exact_pd, exact_psi,
};
use proptest::prelude::*;
use tethys_gains::{
    GainBounds, Gains, OmegaEntries, PsiEntries, beta_threshold_10, check_positive_definite,
    conditions_10, conditions_11, k1_threshold, k1_threshold_10, k2_threshold_10, k2_threshold_11,
};

fn config() -> ProptestConfig {
    ProptestConfig {
        cases: common::cases(256),
        failure_persistence: None,
        ..ProptestConfig::default()
    }
}

proptest! {
    #![proptest_config(config())]

    /// (10) ⇒ Ω > 0, exactly.
    #[test]
    fn condition_10_implies_omega_positive_definite(
        lm in decades(-3.0, 3.0),
        ratio in prop_oneof![Just(1.0), decades(0.0, 3.0)],
        delta in decades(-3.0, 3.0),
        alpha in decades(-3.0, 3.0),
        f_beta in above_one(),
        f_k1 in above_one(),
        f_k2 in above_one(),
    ) {
        let bounds = GainBounds::new(lm, lm * ratio, delta).unwrap();
        let beta = beta_threshold_10(&bounds, alpha) * f_beta;
        let k1 = k1_threshold_10(&bounds) * f_k1;
        let k2 = k2_threshold_10(&bounds, k1) * f_k2;
        let gains = Gains::new(alpha, beta, k1, k2).unwrap();
        prop_assert!(conditions_10(&bounds, &gains).iter().all(|c| c.holds));

        let [o11, o13, o22, o23, o33] =
            exact_omega(lm, bounds.lambda_max(), delta, alpha, beta, k1, k2);
        let minors = exact_minors_arrow(&o11, &o13, &o22, &o23, &o33);
        prop_assert!(exact_pd(minors), "Omega not positive definite: exact minor signs {minors:?}");

        let verdict = check_positive_definite(&OmegaEntries::new(&bounds, &gains).matrix());
        prop_assert!(verdict.positive_definite, "f64 verdict disagrees: {verdict:?}");
        prop_assert!(verdict.min_eig.unwrap() > 0.0);
    }

    /// (11) ⇒ Ψ > 0, exactly.
    #[test]
    fn condition_11_implies_psi_positive_definite(
        lm in decades(-3.0, 3.0),
        ratio in prop_oneof![Just(1.0), decades(0.0, 3.0)],
        delta in decades(-3.0, 3.0),
        alpha in decades(-3.0, 3.0),
        beta in decades(-6.0, 6.0),
        f_k1 in above_one(),
        f_k2 in above_one(),
    ) {
        let bounds = GainBounds::new(lm, lm * ratio, delta).unwrap();
        // (11)'s k1 bound makes k1 λ_m > 2 λ_M δ, so its k2 bound is finite.
        let k1 = k1_threshold(&bounds) * f_k1;
        let k2 = k2_threshold_11(&bounds, k1) * f_k2;
        prop_assert!(k2.is_finite());
        let gains = Gains::new(alpha, beta, k1, k2).unwrap();
        prop_assert!(conditions_11(&bounds, &gains).iter().all(|c| c.holds));

        let [s11, s13, s22, s23, s33] =
            exact_psi(lm, bounds.lambda_max(), delta, alpha, beta, k1, k2);
        let minors = exact_minors_arrow(&s11, &s13, &s22, &s23, &s33);
        prop_assert!(exact_pd(minors), "Psi not positive definite: exact minor signs {minors:?}");

        let verdict = check_positive_definite(&PsiEntries::new(&bounds, &gains).matrix());
        prop_assert!(verdict.positive_definite, "f64 verdict disagrees: {verdict:?}");
        prop_assert!(verdict.min_eig.unwrap() > 0.0);
    }

    /// The f64 entries agree with the exact printed formulas to a few ulps of the largest term,
    /// so the factored evaluation in the library is the printed matrix.
    #[test]
    fn f64_entries_match_the_printed_formulas(
        lm in decades(-2.0, 2.0),
        ratio in decades(0.0, 2.0),
        delta in decades(-2.0, 2.0),
        alpha in decades(-2.0, 2.0),
        beta in decades(-2.0, 4.0),
        k1 in decades(-2.0, 4.0),
        k2 in decades(-2.0, 6.0),
    ) {
        let bounds = GainBounds::new(lm, lm * ratio, delta).unwrap();
        let gains = Gains::new(alpha, beta, k1, k2).unwrap();
        let o = OmegaEntries::new(&bounds, &gains);
        let p = PsiEntries::new(&bounds, &gains);
        let lmax = bounds.lambda_max();
        let eo = exact_omega(lm, lmax, delta, alpha, beta, k1, k2);
        let ep = exact_psi(lm, lmax, delta, alpha, beta, k1, k2);
        let got = [o.omega11, o.omega13, o.omega22, o.omega23, o.omega33,
                   p.psi11, p.psi13, p.psi22, p.psi23, p.psi33];
        // Scale of the terms of each entry (for a cancellation-aware tolerance).
        let scale = [
            lm * alpha * (beta + alpha * alpha * lmax),
            alpha * alpha * lmax * lmax,
            lm * alpha * (k2 + 2.5 * k1 * k1 * lmax) + 1.5 * alpha * k1 * lmax * lmax * delta,
            2.0 * alpha * k1 * lmax * lmax,
            alpha * lm * lm,
            lm * k1 * (beta + 2.0 * alpha * alpha * lmax) + lmax * (2.0 * beta + alpha * alpha * lmax) * delta,
            alpha * lmax * lmax * delta,
            lm * k1 * (k2 + k1 * k1 * lmax) + lmax * (k1 * k1 * lmax + 2.0 * k2) * delta,
            k1 * lmax * lmax * (k1 + delta),
            k1 * lm * lm,
        ];
        for (i, e) in eo.iter().chain(ep.iter()).enumerate() {
            let want = e.approx();
            prop_assert!((got[i] - want).abs() <= 1e-14 * scale[i],
                "entry {i}: f64 {} vs exact {want}", got[i]);
        }
    }
}

/// NOTES 19: the printed conditions are sufficient, not necessary. (1, 1, 0.1, 1, 100, 1, 6)
/// fails (10) (it asks for k2 > 16) yet Ω and Ψ are positive definite, exactly.
#[test]
fn notes19_definite_although_condition_10_fails() {
    let bounds = GainBounds::new(1.0, 1.0, 0.1).unwrap();
    let gains = Gains::new(1.0, 100.0, 1.0, 6.0).unwrap();
    let c10 = conditions_10(&bounds, &gains);
    assert!(!c10[3].holds);
    assert_eq!(c10[3].threshold, 16.0);
    let [o11, o13, o22, o23, o33] = exact_omega(1.0, 1.0, 0.1, 1.0, 100.0, 1.0, 6.0);
    assert!(exact_pd(exact_minors_arrow(&o11, &o13, &o22, &o23, &o33)));
    let [s11, s13, s22, s23, s33] = exact_psi(1.0, 1.0, 0.1, 1.0, 100.0, 1.0, 6.0);
    assert!(exact_pd(exact_minors_arrow(&s11, &s13, &s22, &s23, &s33)));
    let report = tethys_gains::check(&bounds, &gains).unwrap();
    assert!(report.omega_pd && report.psi_pd && report.q_pd && report.certified);
    assert!(!report.all_hold);
}

/// Just below a threshold the implication is no longer promised, and for the tightest
/// direction it really fails: with λ_m = λ_M, Ω's Schur complement is αλ_m²/2 − c²/a − d²/b, and
/// taking β and k2 well below (10)'s bounds makes Ω indefinite. This shows the property tests
/// above can fail.
#[test]
fn well_below_condition_10_omega_is_indefinite() {
    let bounds = GainBounds::new(1.0, 1.0, 0.1).unwrap();
    let alpha = 1.0;
    let beta = beta_threshold_10(&bounds, alpha) * 0.05;
    let k1 = 1.0;
    let k2 = k2_threshold_10(&bounds, k1) * 0.05;
    let [o11, o13, o22, o23, o33] = exact_omega(1.0, 1.0, 0.1, alpha, beta, k1, k2);
    assert!(!exact_pd(exact_minors_arrow(&o11, &o13, &o22, &o23, &o33)));
    let gains = Gains::new(alpha, beta, k1, k2).unwrap();
    assert!(
        !check_positive_definite(&OmegaEntries::new(&bounds, &gains).matrix()).positive_definite
    );
}
