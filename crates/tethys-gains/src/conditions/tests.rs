//! Unit tests of the printed conditions (10) and (11).

use super::*;

fn notes18() -> (GainBounds, Gains) {
    (
        GainBounds::new(1.0, 1.5, 0.2).unwrap(),
        Gains::new(1.0, 25.0, 1.0, 100.0).unwrap(),
    )
}

/// The thresholds of NOTES 18's example, by hand.
#[test]
fn thresholds_by_hand() {
    let (b, g) = notes18();
    let close = |x: f64, y: f64| (x - y).abs() <= 1e-12 * y.abs().max(1.0);
    assert!(close(beta_threshold_10(&b, 1.0), 4.0 * 1.5f64.powi(4))); // 20.25
    assert!(close(k1_threshold_10(&b), 0.6 * 1.5 * 0.2)); // 0.18
    assert!(close(k2_threshold_10(&b, 1.0), 16.0 * 1.5f64.powi(4))); // 81
    assert!(close(k1_threshold_11_ratio(&b), 0.6));
    assert!(close(
        k1_threshold_11_sqrt(&b),
        0.2 * (9.0 / 14.0 * 3.375f64).sqrt()
    ));
    // (3·5.0625·0.2 + ½·5.0625·0.04 + 1.5·(2·3.375 − 1)) / (1 − 0.6) = 29.409375
    assert!(close(k2_threshold_11(&b, 1.0), 29.409375));
    assert!(conditions_10(&b, &g).iter().all(|c| c.holds));
    assert!(conditions_11(&b, &g).iter().all(|c| c.holds));
}

/// (11)'s k2 bound, rewritten with ratios, equals the printed expression.
#[test]
fn k2_threshold_11_equals_the_printed_expression() {
    for &(lm, lmax, d, k1) in &[
        (1.0, 1.5, 0.2, 1.0),
        (0.3, 7.0, 0.01, 3.0),
        (2e-3, 5e-3, 1e-3, 0.5),
        (10.0, 10.0, 3.0, 7.0),
    ] {
        let b = GainBounds::new(lm, lmax, d).unwrap();
        let printed = (3.0 * k1 * k1 * lmax.powi(4) * d
            + 0.5 * k1 * lmax.powi(4) * d * d
            + k1.powi(3) * lmax * (2.0 * lmax.powi(3) - lm.powi(3)))
            / (lm * lm * (k1 * lm - 2.0 * lmax * d));
        let ours = k2_threshold_11(&b, k1);
        assert!(
            (ours - printed).abs() <= 1e-12 * printed,
            "{ours} vs {printed}"
        );
    }
}

/// Below (11)'s k1 bound the k2 bound is undefined (+∞), so (11) fails whatever k2 is.
#[test]
fn k2_threshold_11_is_infinite_below_the_k1_bound() {
    let b = GainBounds::new(1.0, 1.5, 0.2).unwrap();
    assert_eq!(k2_threshold_11(&b, 0.6), f64::INFINITY);
    assert_eq!(k2_threshold_11(&b, 0.1), f64::INFINITY);
    assert!(k2_threshold_11(&b, 0.6000001).is_finite());
    let g = Gains::new(1.0, 25.0, 0.5, 1e300).unwrap();
    let c = conditions_11(&b, &g);
    assert!(!c[4].holds && c[4].threshold.is_infinite());
}

/// Every inequality is strict: a gain exactly at its threshold fails.
#[test]
fn inequalities_are_strict() {
    let b = GainBounds::new(1.0, 1.0, 0.5).unwrap();
    // k1 = 1 = 2 r δ exactly, β = 4α²r = 4, k2 = 16 k1² = 16.
    let g = Gains::new(1.0, 4.0, 1.0, 16.0).unwrap();
    let c10 = conditions_10(&b, &g);
    assert!(!c10[1].holds && c10[1].lhs == c10[1].threshold);
    assert!(!c10[3].holds && c10[3].lhs == c10[3].threshold);
    let c11 = conditions_11(&b, &g);
    assert!(!c11[2].holds && c11[2].lhs == c11[2].threshold);
    let zero = Gains::new(0.0, 0.0, 1.0, 1.0).unwrap();
    assert!(!conditions_10(&b, &zero)[0].holds);
    assert!(!conditions_11(&b, &zero)[1].holds);
}

/// The names are the printed inequalities, and each carries its condition and gain.
#[test]
fn names_and_labels() {
    let (b, g) = notes18();
    let c10 = conditions_10(&b, &g);
    assert_eq!(c10[1].name, "beta > 4 alpha^2 lambda_M^4 / lambda_m^3");
    assert_eq!(c10[3].name, "k2 > 16 k1^2 lambda_M^4 / lambda_m^3");
    assert!(c10.iter().all(|c| c.condition == Condition::Ten));
    let c11 = conditions_11(&b, &g);
    assert_eq!(
        c11.iter().map(|c| c.gain).collect::<Vec<_>>(),
        ["alpha", "beta", "k1", "k1", "k2"]
    );
    assert!(c11[4].name.starts_with("k2 > (3 k1^2 lambda_M^4 delta"));
    assert_eq!(Condition::Eleven.label(), "(11)");
}

/// The shortfall factor is threshold / gain for failing inequalities, `None` otherwise.
#[test]
fn shortfall_factor() {
    let b = GainBounds::new(1.0, 1.0, 1.0).unwrap();
    let g = Gains::new(1.0, 4.0, 15.0, 0.1).unwrap();
    let k2 = conditions_10(&b, &g)[3];
    assert!((k2.shortfall_factor().unwrap() - 3600.0 / 0.1).abs() < 1e-6);
    assert_eq!(conditions_10(&b, &g)[0].shortfall_factor(), None);
}
