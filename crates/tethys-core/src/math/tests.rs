//! Laws of the signed powers and the safe normalisation.

use super::*;
use proptest::prelude::*;

proptest! {
    #[test]
    fn sig_is_odd_and_has_magnitude_abs_pow(x in -1e6f64..1e6, r in 0.05f64..3.0) {
        let y = sig(x, r);
        prop_assert!(y.is_finite());
        prop_assert_eq!(sig(-x, r), -y);
        let expected = x.abs().powf(r);
        prop_assert!((y.abs() - expected).abs() <= 1e-12 * expected.max(1e-300));
    }

    #[test]
    fn sqrt_chain_matches_powf(x in 1e-300f64..1e6) {
        for r in [0.25, 0.5, 0.75] {
            let fast = abs_pow(x, r);
            let slow = x.powf(r);
            prop_assert!((fast - slow).abs() <= 4.0 * f64::EPSILON * slow, "r = {r}, x = {x}");
        }
    }

    #[test]
    fn normalized_pow_has_norm_power(a in -1e6f64..1e6, b in -1e6f64..1e6, r in 0.0f64..=1.0) {
        let s = Vector::<2>::new(a, b);
        let n = s.norm();
        let v = normalized_pow(&s, r);
        prop_assert!(v.iter().all(|x| x.is_finite()));
        if n > 0.0 {
            let expected = n.powf(1.0 - r);
            prop_assert!((v.norm() - expected).abs() <= 1e-12 * expected.max(1e-300));
            // Same direction as s.
            prop_assert!(v.dot(&s) >= 0.0);
        }
    }
}

#[test]
fn exact_zeros_and_extremes_are_finite() {
    for x in [0.0, -0.0, 1e-300, -1e-300, 1e6, -1e6, f64::MIN_POSITIVE] {
        for r in [0.25, 0.5, 0.75, 9.0 / 7.0, 1.3, 2.0 - 9.0 / 7.0] {
            assert!(sig(x, r).is_finite(), "sig({x}, {r})");
        }
    }
    assert_eq!(sig(0.0, 0.25), 0.0);
    let z = normalized_pow(&Vector::<3>::zeros(), 0.5);
    assert_eq!(z, Vector::<3>::zeros());
}
