//! NOTES 13 and Section 3.2: no output of any surface is NaN or infinite for finite input,
//! including exact zeros of any component, tiny (±1e-300) and large (±1e6) values, and s = 0.

use crate::cases::{any_surface, finite, vector};
use proptest::prelude::*;
use tethys_core::TrackingError;

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]

    #[test]
    fn every_output_is_finite(case in any_surface(), e in vector(), ed in vector()) {
        let v = case.surface().evaluate(&TrackingError::new(e, ed));
        prop_assert!(finite(&v.s) && finite(&v.gain) && finite(&v.equivalent_acceleration),
            "{case:?} at e = {e}, ė = {ed}: {v:?}");
        prop_assert!(v.gain.iter().all(|g| *g >= 0.0));
    }

    /// `evaluate` shares the powers between `s`, the gain and `ë_eq`; it must give exactly what
    /// the three methods give one by one (the trait's contract). The hand-computed cases in
    /// `derivative.rs` check the values against the signed powers of Definition 1.
    #[test]
    fn evaluate_equals_the_three_parts(case in any_surface(), e in vector(), ed in vector()) {
        let err = TrackingError::new(e, ed);
        let surface = case.surface();
        let v = surface.evaluate(&err);
        prop_assert_eq!(v.s, surface.value(&err));
        prop_assert_eq!(v.gain, surface.gain(&err));
        prop_assert_eq!(v.equivalent_acceleration, surface.equivalent_acceleration(&err));
    }

    #[test]
    fn every_output_is_finite_on_the_surface(case in any_surface(), e in vector()) {
        let ed = case.on_surface_velocity(&e);
        prop_assume!(finite(&ed));
        let err = TrackingError::new(e, ed);
        let v = case.surface().evaluate(&err);
        prop_assert!(finite(&v.s) && finite(&v.gain) && finite(&v.equivalent_acceleration),
            "{case:?} at e = {e}, ė = {ed}: {v:?}");
        // On the surface up to the rounding of the position terms, which the velocity term
        // cancels.
        let position_terms = case.surface().value(&TrackingError::new(e, 0.0 * e));
        let scale = 1.0 + position_terms.amax();
        prop_assert!(v.s.amax() <= 1e-9 * scale, "s = {}", v.s);
    }
}
