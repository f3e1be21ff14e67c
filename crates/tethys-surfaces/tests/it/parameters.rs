//! Parameter rules: NOTES 8 (exponent in (1, 2), φ > l/p), positive coefficients, Table 1 values.

use tethys_surfaces::{Error, Exponent, Linear, Nftsm, Nsm};

#[track_caller]
fn assert_rejected(result: Result<impl core::fmt::Debug, Error>, name: &str, rule_part: &str) {
    match result {
        Err(Error::InvalidParameter { name: n, rule, .. }) => {
            assert_eq!(n, name);
            assert!(
                rule.contains(rule_part),
                "rule {rule:?} lacks {rule_part:?}"
            );
        }
        other => panic!("expected InvalidParameter `{name}`, got {other:?}"),
    }
}

/// NOTES 8: Table 1's literal l = 7, p = 9 gives 7/9 < 1; the message points to 9/7.
#[test]
fn table_1_literal_exponent_is_rejected_and_points_to_9_over_7() {
    let err = Exponent::from_odd(7, 9).unwrap_err();
    assert_rejected(Err::<(), _>(err.clone()), "lp", "(1, 2)");
    let msg = err.to_string();
    assert!(msg.contains("7/9") && msg.contains("9/7"), "{msg}");
    // The same value given as a ratio gets the same hint.
    assert!(
        Exponent::from_ratio(7.0 / 9.0)
            .unwrap_err()
            .to_string()
            .contains("9/7")
    );
    // The reading 9/7 is accepted and is the paper's exponent.
    assert_eq!(Exponent::from_odd(9, 7).unwrap(), Exponent::paper());
}

/// NOTES 8: l and p positive odd, 1 < l/p < 2.
#[test]
fn exponent_rules_name_the_rule_that_failed() {
    assert_rejected(Exponent::from_odd(8, 7), "l", "odd");
    assert_rejected(Exponent::from_odd(0, 7), "l", "odd");
    assert_rejected(Exponent::from_odd(9, 6), "p", "odd");
    assert_rejected(Exponent::from_odd(7, 7), "lp", "(1, 2)");
    assert_rejected(Exponent::from_odd(15, 7), "lp", "(1, 2)");
    assert_rejected(Exponent::from_odd(5, 7), "lp", "reciprocal");
    assert_rejected(Exponent::from_odd(u32::MAX, 1), "lp", "(1, 2)");
    for r in [1.0, 2.0, 0.5, -1.5, f64::NAN, f64::INFINITY] {
        assert_rejected(Exponent::from_ratio(r), "lp", "(1, 2)");
    }
    let r = Exponent::from_odd(5, 3).unwrap();
    assert_eq!(r.odd_pair(), Some((5, 3)));
    assert!((r.minus_one() - 2.0 / 3.0).abs() < 1e-16);
    assert!((r.two_minus() - 1.0 / 3.0).abs() < 1e-16);
    assert_eq!(Exponent::from_ratio(1.5).unwrap().odd_pair(), None);
}

/// NOTES 8: φ must exceed l/p.
#[test]
fn nftsm_rejects_phi_not_above_lp() {
    let r = Exponent::paper();
    assert_rejected(Nftsm::new(1.0, 1.0, 9.0 / 7.0, r), "phi", "exceed l/p");
    assert_rejected(Nftsm::new(1.0, 1.0, 1.2, r), "phi", "exceed l/p");
    assert_rejected(Nftsm::new(1.0, 1.0, f64::NAN, r), "phi", "exceed l/p");
    assert!(Nftsm::new(1.0, 1.0, 1.29, r).is_ok());
}

#[test]
fn coefficients_must_be_positive_and_finite() {
    let r = Exponent::paper();
    for bad in [0.0, -1.0, f64::NAN, f64::INFINITY] {
        assert_rejected(Linear::new(bad), "sigma0", "positive");
        assert_rejected(Nsm::new(bad, r), "sigma", "positive");
        assert_rejected(Nftsm::new(bad, 1.0, 1.3, r), "sigma1", "positive");
        assert_rejected(Nftsm::new(1.0, bad, 1.3, r), "sigma2", "positive");
    }
}

/// Table 1, read with NOTES 8: σ0 = σ'0 = σ1 = σ2 = 1, φ = 1.3, l/p = l'/p' = 9/7.
#[test]
fn paper_parameters_match_table_1() {
    assert_eq!(Linear::paper(), Linear::new(1.0).unwrap());
    assert_eq!(
        Nsm::paper(),
        Nsm::new(1.0, Exponent::from_odd(9, 7).unwrap()).unwrap()
    );
    let nftsm = Nftsm::paper();
    assert_eq!(
        nftsm,
        Nftsm::new(1.0, 1.0, 1.3, Exponent::from_odd(9, 7).unwrap()).unwrap()
    );
    assert_eq!(
        (nftsm.sigma1(), nftsm.sigma2(), nftsm.phi()),
        (1.0, 1.0, 1.3)
    );
    assert_eq!(nftsm.exponent().odd_pair(), Some((9, 7)));
    assert_eq!(Nsm::paper().sigma(), 1.0);
    assert_eq!(Linear::paper().sigma0(), 1.0);
}
