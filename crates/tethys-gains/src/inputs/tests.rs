//! Unit tests of the checker's inputs.

use super::*;

/// The defaults: Table 1 at the switching value on the default operating range.
#[test]
fn defaults() {
    let a = CheckInputs::default();
    assert_eq!((a.alpha, a.beta, a.k1, a.k2), (0.5, 0.5, 15.0, 0.1));
    assert_eq!((a.edot_min, a.edot_max, a.sigma2), (0.01, 1.0, 1.0));
    assert!((a.lp - 9.0 / 7.0).abs() < 1e-15);
    assert_eq!(
        (a.delta, a.margin, a.lambda),
        (DEFAULT_DELTA, DEFAULT_MARGIN, None)
    );
    let (b, range, g) = a.validate().unwrap();
    assert_eq!(range, Some(OperatingRange::paper_default()));
    assert_eq!(g, Gains::table1_switch());
    assert!((b.lambda_max() - 9.0 / 7.0).abs() < 1e-15);
}

/// `lambda` replaces the operating range.
#[test]
fn lambda_replaces_the_range() {
    let a = CheckInputs {
        lambda: Some((1.0, 1.5)),
        edot_min: -1.0,
        ..CheckInputs::default()
    };
    let (b, range, _) = a.validate().unwrap();
    assert_eq!((b.lambda_min(), b.lambda_max(), range), (1.0, 1.5, None));
}

/// Bad values are validation errors that name the input.
#[test]
fn validation_names_the_input() {
    let name = |a: CheckInputs| match a.report() {
        Err(Error::InvalidParameter { name, .. }) => name,
        Err(Error::InvertedRange { lower_name, .. }) => lower_name,
        other => panic!("expected an input error, got {other:?}"),
    };
    let d = CheckInputs::default();
    assert_eq!(name(CheckInputs { k2: -1.0, ..d }), "k2");
    assert_eq!(name(CheckInputs { alpha: -0.5, ..d }), "alpha");
    assert_eq!(name(CheckInputs { lp: 7.0 / 9.0, ..d }), "lp");
    assert_eq!(name(CheckInputs { delta: 0.0, ..d }), "delta");
    assert_eq!(name(CheckInputs { edot_min: 0.0, ..d }), "edot_min");
    let inverted = CheckInputs {
        edot_min: 2.0,
        edot_max: 1.0,
        ..d
    };
    assert_eq!(name(inverted), "edot_min");
    let lambda = |lm, lmax| CheckInputs {
        lambda: Some((lm, lmax)),
        ..d
    };
    assert_eq!(name(lambda(2.0, 1.0)), "lambda_m");
    assert_eq!(name(lambda(0.0, 1.0)), "lambda_m");
    assert_eq!(name(CheckInputs { margin: 0.0, ..d }), "margin");
    let msg = CheckInputs { lp: 7.0 / 9.0, ..d }
        .report()
        .unwrap_err()
        .to_string();
    assert!(msg.contains("`lp`") && msg.contains("(1, 2)"), "{msg}");
}
