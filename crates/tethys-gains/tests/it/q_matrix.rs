//! Property 2: `Q` of (22)–(23) and the range of `P`.
//!
//! What is true (proved in the notes, `docs/paper-notes.md`): with `β > 0` and `k2 > 0`,
//! `Q(P) > 0` for every `P ∈ (0, 2λ_M]`, whatever `α ≥ 0` and `k1 ≥ 0` are: the upper-left block
//! `A = (λ_M/2) u uᵀ + diag(2β, k2)`, `u = (α, k1)`, has `uᵀA⁻¹u < 2/λ_M`, so the Schur complement
//! `P − P² uᵀA⁻¹u/4 > P (1 − P/(2λ_M)) ≥ 0`. Neither `α` nor `k1` matters. As `P → 0`,
//! `λ_min(Q(P)) ≤ P → 0`: no uniform bound survives an operating range that reaches `ė = 0`.

use crate::common::{self, decades, exact_minors, exact_pd};
use proptest::prelude::*;
use tethys_gains::{GainBounds, Gains, QRange, check_positive_definite, q_matrix, rows};

fn config() -> ProptestConfig {
    ProptestConfig {
        cases: common::cases(256),
        failure_persistence: None,
        ..ProptestConfig::default()
    }
}

fn alpha_or_k1() -> impl Strategy<Value = f64> {
    prop_oneof![Just(0.0), decades(-3.0, 3.0)]
}

proptest! {
    #![proptest_config(config())]

    /// `Q(P) > 0` on `(0, 2 λ_M]` for `β, k2 > 0`, any `α, k1 ≥ 0` (exact minors and f64 verdict).
    #[test]
    fn q_is_positive_definite_for_every_p_up_to_twice_lambda_max(
        lmax in decades(-3.0, 3.0),
        alpha in alpha_or_k1(),
        k1 in alpha_or_k1(),
        beta in decades(-3.0, 6.0),
        k2 in decades(-3.0, 6.0),
        frac in prop_oneof![decades(-6.0, 0.0), 1.0..=2.0f64],
    ) {
        let bounds = GainBounds::new(lmax, lmax, 1.0).unwrap();
        let gains = Gains::new(alpha, beta, k1, k2).unwrap();
        let p = lmax * frac;
        let q = q_matrix(&bounds, &gains, p);
        let minors = exact_minors(&rows(&q));
        prop_assert!(exact_pd(minors), "Q({p}) not positive definite: {minors:?}");
        prop_assert!(check_positive_definite(&q).positive_definite);
    }

    /// `λ_min(Q(P))` is concave in `P` (Q is affine in P), so the endpoints of `[λ_m, λ_M]` give
    /// its minimum and `λ_max` its maximum: a 65-point grid never goes below / above them.
    #[test]
    fn q_min_eig_is_concave_in_p(
        lm in decades(-3.0, 2.0),
        ratio in decades(0.0, 3.0),
        alpha in alpha_or_k1(),
        k1 in alpha_or_k1(),
        beta in decades(-3.0, 4.0),
        k2 in decades(-3.0, 4.0),
    ) {
        let bounds = GainBounds::new(lm, lm * ratio, 1.0).unwrap();
        let gains = Gains::new(alpha, beta, k1, k2).unwrap();
        let range = QRange::new(&bounds, &gains);
        prop_assert!(range.positive_definite);
        let lo = range.min_eig.unwrap();
        let hi = range.max_eig;
        for i in 0..=64 {
            let p = lm + (lm * ratio - lm) * f64::from(i) / 64.0;
            let d = check_positive_definite(&q_matrix(&bounds, &gains, p));
            let m = d.min_eig.unwrap();
            prop_assert!(m >= lo * (1.0 - 1e-9), "grid min {m} below endpoint min {lo} at P = {p}");
            prop_assert!(d.max_eig <= hi * (1.0 + 1e-12));
        }
    }
}

/// `λ_min(Q(P)) → 0` as `P → 0`, like `P` itself: `λ_min(Q(P))/P → 1`.
#[test]
fn q_min_eig_vanishes_with_p() {
    let bounds = GainBounds::new(1.0, 1.0, 1.0).unwrap();
    let gains = Gains::new(0.5, 0.5, 15.0, 0.1).unwrap();
    let mut last_ratio = 0.0;
    for k in 1..=12 {
        let p = 10f64.powi(-k);
        let m = check_positive_definite(&q_matrix(&bounds, &gains, p))
            .min_eig
            .unwrap();
        let ratio = m / p;
        assert!(
            ratio > 0.0 && ratio <= 1.0 + 1e-12,
            "P = {p}: lambda_min/P = {ratio}"
        );
        assert!(
            ratio >= last_ratio - 1e-12,
            "lambda_min/P should grow towards 1 as P -> 0"
        );
        last_ratio = ratio;
    }
    assert!(
        (last_ratio - 1.0).abs() < 1e-6,
        "lambda_min/P -> {last_ratio}"
    );
}

/// The range matters: beyond `1/(wᵀA⁻¹w)` (here a few `λ_M`), `Q(P)` is indefinite.
#[test]
fn q_is_indefinite_for_p_far_above_lambda_max() {
    let bounds = GainBounds::new(1.0, 1.0, 1.0).unwrap();
    let gains = Gains::new(1.0, 1e-3, 1.0, 1e-3).unwrap();
    assert!(check_positive_definite(&q_matrix(&bounds, &gains, 2.0)).positive_definite);
    let q = q_matrix(&bounds, &gains, 5.0);
    assert!(!exact_pd(exact_minors(&rows(&q))));
    assert!(!check_positive_definite(&q).positive_definite);
}

/// `α = β = 0`: `Q11 = 0`, so `Q` is only semi-definite.
#[test]
fn q_is_not_definite_at_the_adaptation_start() {
    let bounds = GainBounds::new(1.0, 2.0, 1.0).unwrap();
    let q = QRange::new(&bounds, &Gains::table1_start());
    assert!(!q.positive_definite);
    assert!(q.min_eig.is_none());
}

/// `β = 0` alone does not break `Q > 0` when `α > 0` and `k2 > 0` (and likewise `k2 = 0` with
/// `k1 > 0`, `β > 0`): only the upper-left block `A` must be definite.
#[test]
fn q_needs_only_its_upper_block_definite() {
    let bounds = GainBounds::new(1.0, 1.0, 1.0).unwrap();
    for gains in [
        Gains::new(1.0, 0.0, 1.0, 1.0).unwrap(),
        Gains::new(1.0, 1.0, 1.0, 0.0).unwrap(),
    ] {
        let q = q_matrix(&bounds, &gains, 1.0);
        assert!(exact_pd(exact_minors(&rows(&q))), "{gains:?}");
    }
    // α = 0 and β = 0 leave Q11 = 0.
    let q = q_matrix(&bounds, &Gains::new(0.0, 0.0, 1.0, 1.0).unwrap(), 1.0);
    assert!(!exact_pd(exact_minors(&rows(&q))));
}
