//! Unit tests of the minimal gains.

use super::*;
use crate::conditions::{conditions_10, conditions_11};

fn bounds() -> Vec<GainBounds> {
    [
        (1.0, 1.5, 0.2),
        (1.0, 1.0, 1.0),
        (0.345, 1.2857, 1.0),
        (1e-3, 1.0, 1e-2),
        (2.0, 30.0, 5.0),
    ]
    .iter()
    .map(|&(a, b, d)| GainBounds::new(a, b, d).unwrap())
    .collect()
}

/// The suggested gains satisfy (10) and (11); the thresholds themselves do not (strict).
#[test]
fn suggestions_pass_and_thresholds_fail() {
    for b in bounds() {
        for alpha in [1e-2, 0.5, 3.0] {
            let m = minimal_gains(&b, alpha, DEFAULT_MARGIN).unwrap();
            let g = m.suggested().unwrap();
            assert!(conditions_10(&b, &g).iter().all(|c| c.holds), "{b:?} {g:?}");
            assert!(conditions_11(&b, &g).iter().all(|c| c.holds), "{b:?} {g:?}");
            // At the thresholds (with the suggested k1), the strict inequalities fail.
            let at = Gains::new(
                alpha,
                m.beta.strictly_greater_than,
                m.k1.suggested,
                m.k2.strictly_greater_than,
            )
            .unwrap();
            assert!(!conditions_10(&b, &at).iter().all(|c| c.holds));
            let k1_at = Gains::new(alpha, g.beta(), m.k1.strictly_greater_than, g.k2()).unwrap();
            assert!(!conditions_11(&b, &k1_at).iter().all(|c| c.holds));
            assert!(
                m.k1.suggested
                    >= m.k1.strictly_greater_than * (1.0 + DEFAULT_MARGIN) * (1.0 - 1e-12)
            );
        }
    }
}

/// The suggested k1 (locally) minimises the k2 threshold over admissible k1.
#[test]
fn suggested_k1_minimises_the_k2_threshold() {
    for b in bounds() {
        let m = minimal_gains(&b, 1.0, DEFAULT_MARGIN).unwrap();
        let k1 = m.k1.suggested;
        let best = k2_threshold(&b, k1);
        let low = m.k1.strictly_greater_than * (1.0 + DEFAULT_MARGIN);
        for f in [0.9, 0.99, 0.999, 1.001, 1.01, 1.1, 2.0] {
            let other = k1 * f;
            if other >= low {
                assert!(
                    k2_threshold(&b, other) >= best * (1.0 - 1e-9),
                    "{b:?}: k1 {other}"
                );
            }
        }
        assert_eq!(m.k2.strictly_greater_than, best);
    }
}

#[test]
fn rejects_bad_alpha_and_margin() {
    let b = GainBounds::new(1.0, 1.5, 0.2).unwrap();
    assert!(matches!(
        minimal_gains(&b, 0.0, 0.01),
        Err(Error::InvalidParameter { name: "alpha", .. })
    ));
    assert!(matches!(
        minimal_gains(&b, 1.0, -0.01),
        Err(Error::InvalidParameter { name: "margin", .. })
    ));
}
