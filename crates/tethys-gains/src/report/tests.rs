//! Unit tests of the report: JSON fields, text, summary and errors.

use super::*;

/// The report as JSON, as the binaries write it (feature `serde`).
fn json(report: &Report) -> serde_json::Value {
    serde_json::to_value(report).unwrap()
}

fn notes18() -> Report {
    check(
        &GainBounds::new(1.0, 1.5, 0.2).unwrap(),
        &Gains::new(1.0, 25.0, 1.0, 100.0).unwrap(),
    )
    .unwrap()
}

/// The JSON has the promised fields with the promised types.
#[test]
fn json_fields() {
    for report in [
        notes18(),
        check(
            &GainBounds::new(1.0, 1.0, 1.0).unwrap(),
            &Gains::table1_start(),
        )
        .unwrap(),
    ] {
        let v: serde_json::Value = json(&report);
        for key in ["conditions_10", "conditions_11"] {
            let list = v[key].as_array().unwrap();
            assert!(!list.is_empty());
            for c in list {
                assert!(c["name"].is_string() && c["holds"].is_boolean());
                assert!(c["lhs"].is_number());
                assert!(c["threshold"].is_number() || c["threshold"].is_null());
            }
        }
        for key in ["omega_pd", "psi_pd", "q_pd", "all_hold"] {
            assert!(v[key].is_boolean(), "{key}");
        }
        for key in ["omega_min_eig", "psi_min_eig"] {
            assert!(v[key].is_number() || v[key].is_null(), "{key}");
        }
        assert_eq!(v["all_hold"].as_bool().unwrap(), report.all_hold);
        assert_eq!(v["caveats"].as_array().unwrap().len(), CAVEATS.len());
    }
    let v: serde_json::Value = json(&notes18());
    assert_eq!(v["all_hold"], true);
    assert!(v["omega_min_eig"].as_f64().unwrap() > 0.0);
    assert_eq!(v["bounds"]["lambda_M"], 1.5);
    assert!(v["rates"]["rho1"].as_f64().unwrap() > 0.0);
}

/// An undefined threshold is +∞ in the report and `null` in JSON.
#[test]
fn infinite_threshold_is_null_in_json() {
    let r = check(
        &GainBounds::new(1.0, 1.5, 0.2).unwrap(),
        &Gains::new(1.0, 25.0, 0.5, 100.0).unwrap(),
    )
    .unwrap();
    assert!(r.conditions_11[4].threshold.is_infinite());
    let v: serde_json::Value = json(&r);
    assert!(v["conditions_11"][4]["threshold"].is_null());
    assert!(r.summary.iter().any(|l| l.contains("k1 must grow first")));
}

/// The text shows every part, and the rates with their provenance.
#[test]
fn text_sections() {
    let text = notes18().render_text();
    for needle in [
        "Values used",
        "lambda_m = 1, lambda_M = 1.5",
        "Conditions (10), sufficient for Omega > 0: holds",
        "Conditions (11), sufficient for Psi > 0: holds",
        "Omega (after (19))",
        "Psi (after (19))",
        "Q of (22)-(23)",
        "follows from (22)-(24), NOTES 18",
        "(does not follow)",
        "Minimal gains for alpha = 1",
        "Summary",
        "Caveats",
        "Frozen gains",
    ] {
        assert!(text.contains(needle), "missing {needle:?} in\n{text}");
    }
    assert_eq!(text, notes18().to_string());
}

/// The certified case: rates exist and are ordered rho1 <= rho1_sharp; the printed rho1 differs
/// from NOTES 18's by the factor 1/√λ_min(Ω).
#[test]
fn rates_relations() {
    let r = notes18();
    let rates = r.rates.unwrap();
    let omega = r.omega_min_eig.unwrap();
    assert!(rates.rho1 > 0.0 && rates.rho1 <= rates.rho1_sharp);
    assert!((rates.rho1_printed / rates.rho1 - 1.0 / omega.sqrt()).abs() < 1e-12 / omega.sqrt());
    assert!(rates.rho2 > 0.0);
    assert!((rates.settling_time_bound(4.0) - 4.0 / rates.rho1).abs() < 1e-12 / rates.rho1);
}

/// Overflowing inputs are an error, not a report full of infinities.
#[test]
fn overflow_is_an_error() {
    let err = check(
        &GainBounds::new(1.0, 1.0, 1.0).unwrap(),
        &Gains::new(1e200, 1e200, 1e200, 1e200).unwrap(),
    )
    .unwrap_err();
    assert!(matches!(err, Error::NonFinite { .. }), "{err}");
    assert!(
        Report::new(
            GainBounds::new(1.0, 1.0, 1.0).unwrap(),
            None,
            Gains::table1_switch(),
            0.0
        )
        .is_err()
    );
}

#[test]
fn number_formatting() {
    assert_eq!(num(0.5), "0.5");
    assert_eq!(num(15.0), "15");
    assert_eq!(num(9.0 / 7.0), "1.285714");
    assert_eq!(num(1.616e25), "1.616e+25");
    assert_eq!(num(0.0), "0");
    assert_eq!(num(f64::INFINITY), "inf");
    assert_eq!(sci(3.2e9), "3.20e+09");
    assert_eq!(sci(2.7777e-5), "2.78e-05");
    assert_eq!(sci(0.0), "0");
}

/// Issue 16: inputs so small that a term of Omega underflows are an error, like overflowing
/// ones, never a report (they used to certify with a NaN eigenvalue, or to say that (10)-(11)
/// hold and that Omega is not positive definite).
#[test]
fn issue_16_underflowing_inputs_are_an_error() {
    let g = Gains::table1_switch();
    for sigma2 in [1e-160, 1e-200] {
        let range = OperatingRange::new(sigma2, 9.0 / 7.0, 0.01, 1.0).unwrap();
        let err = Report::for_operating_range(range, 1.0, g, DEFAULT_MARGIN).unwrap_err();
        assert!(matches!(err, Error::Underflow { .. }), "{sigma2:e}: {err}");
    }
    let err = check(&GainBounds::new(1e-200, 1e-200, 1.0).unwrap(), &g).unwrap_err();
    assert!(matches!(err, Error::Underflow { .. }), "{err}");
}

/// Issue 16: with sigma2 = 1e-130 every matrix entry is normal and positive definite, but rho1
/// underflows to 0: the verdict is "cannot decide", with the reason, not a certificate.
#[test]
fn issue_16_underflowing_rate_cannot_decide() {
    let range = OperatingRange::new(1e-130, 9.0 / 7.0, 0.01, 1.0).unwrap();
    let r =
        Report::for_operating_range(range, 1.0, Gains::table1_switch(), DEFAULT_MARGIN).unwrap();
    assert_eq!(r.verdict, Verdict::CannotDecide);
    assert!(!r.certified && r.rates.is_none());
    let reason = r.undecided_reason.as_deref().unwrap();
    assert!(reason.contains("rho1"), "{reason}");
    let text = r.render_text();
    assert!(text.contains("Cannot decide"), "{text}");
    assert!(!text.contains("Frozen-gain certificate:"), "{text}");
    let json: serde_json::Value = json(&r);
    assert_eq!(json["certified"], false);
    assert_eq!(json["verdict"], "cannot_decide");
    assert!(json["undecided_reason"].as_str().unwrap().contains("rho1"));
    // The paper's values are decided as before.
    let r = Report::for_operating_range(
        OperatingRange::paper_default(),
        1.0,
        Gains::table1_switch(),
        DEFAULT_MARGIN,
    )
    .unwrap();
    assert_eq!(r.verdict, Verdict::NotCertified);
    assert!(r.undecided_reason.is_none());
    let r = check(
        &GainBounds::new(1.0, 1.5, 0.2).unwrap(),
        &Gains::new(1.0, 25.0, 1.0, 100.0).unwrap(),
    )
    .unwrap();
    assert_eq!(r.verdict, Verdict::Certified);
}
