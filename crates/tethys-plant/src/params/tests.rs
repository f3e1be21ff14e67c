//! Table 1, the validation rules and the perturbed copies.

use super::*;
use crate::testkit::config;
use crate::{TwoLinkArm, UnderwaterTwoLink};
use proptest::prelude::*;

/// The names of the fields, in declaration (and validation) order.
const FIELDS: [&str; 10] = [
    "m1",
    "m2",
    "l1",
    "l2",
    "d1",
    "d2",
    "rho_fluid",
    "rho_arm",
    "drag_coeff",
    "g",
];

/// The paper's parameters with field number `i` replaced by `value`.
fn with_field(i: usize, value: f64) -> TwoLinkParams {
    let mut p = TwoLinkParams::paper();
    let slot = match i {
        0 => &mut p.m1,
        1 => &mut p.m2,
        2 => &mut p.l1,
        3 => &mut p.l2,
        4 => &mut p.d1,
        5 => &mut p.d2,
        6 => &mut p.rho_fluid,
        7 => &mut p.rho_arm,
        8 => &mut p.drag_coeff,
        _ => &mut p.g,
    };
    *slot = value;
    p
}

/// Any `f64`, with NaN, the infinities, signed zeros and small values well represented.
fn any_f64() -> impl Strategy<Value = f64> {
    prop_oneof![
        proptest::num::f64::ANY,
        Just(f64::NAN),
        Just(f64::INFINITY),
        Just(f64::NEG_INFINITY),
        Just(0.0),
        Just(-0.0),
        Just(f64::MIN_POSITIVE),
        -10.0..10.0,
    ]
}

#[test]
fn paper_is_table_1_as_printed() {
    let p = TwoLinkParams::paper();
    assert_eq!(
        p,
        TwoLinkParams {
            m1: 3.39,
            m2: 3.39,
            l1: 1.0,
            l2: 1.0,
            d1: 0.04,
            d2: 0.04,
            rho_fluid: 1000.0,
            rho_arm: 2700.0,
            drag_coeff: 0.6,
            g: 9.8,
        }
    );
    assert!(p.validate().is_ok());
    assert_eq!(*TwoLinkArm::paper().params(), p);
    assert_eq!(TwoLinkArm::paper(), TwoLinkArm::new(p).unwrap());
    assert_eq!(
        UnderwaterTwoLink::paper(),
        UnderwaterTwoLink::new(p).unwrap()
    );
}

/// NOTES 3: 3.39 kg is the rounded rod mass ρ_m π (D/2)² L = 3.3929 kg; `paper()` keeps 3.39 and
/// the derived masses are a separate, named option.
#[test]
fn masses_are_printed_and_rod_masses_are_an_option() {
    let p = TwoLinkParams::paper();
    let rod = p.with_rod_masses();
    let expected = 2700.0 * core::f64::consts::PI * 0.02 * 0.02 * 1.0;
    assert!((rod.m1 - expected).abs() < 1e-12);
    assert!((rod.m2 - expected).abs() < 1e-12);
    assert!((rod.m1 - 3.392_920_065_876_977).abs() < 1e-12);
    assert_eq!((rod.m1 * 100.0).round() / 100.0, p.m1);
    assert_eq!(
        TwoLinkParams {
            m1: 3.39,
            m2: 3.39,
            ..rod
        },
        p
    );
}

#[test]
fn perturbed_copies_change_only_the_masses() {
    let p = TwoLinkParams::paper();
    let k = p.with_mass_factor(1.25);
    assert_eq!(k.m1, 3.39 * 1.25);
    assert_eq!(k.m2, 3.39 * 1.25);
    assert_eq!(
        TwoLinkParams {
            m1: p.m1,
            m2: p.m2,
            ..k
        },
        p
    );
    let w = p.with_masses(2.0, 0.5);
    assert_eq!((w.m1, w.m2), (2.0, 0.5));
    assert_eq!(
        TwoLinkParams {
            m1: p.m1,
            m2: p.m2,
            ..w
        },
        p
    );
    // Not validated by themselves; the constructors are.
    let bad = p.with_mass_factor(-1.0);
    assert!(matches!(
        TwoLinkArm::new(bad),
        Err(Error::InvalidParameter { field: "m1", .. })
    ));
}

#[test]
fn gravity_may_be_zero_but_not_negative() {
    let p = TwoLinkParams::paper();
    assert!(TwoLinkParams { g: 0.0, ..p }.validate().is_ok());
    assert!(
        TwoLinkParams {
            drag_coeff: 0.0,
            ..p
        }
        .validate()
        .is_ok()
    );
    let err = TwoLinkParams { g: -1e-300, ..p }.validate().unwrap_err();
    assert_eq!(
        err,
        Error::InvalidParameter {
            field: "g",
            value: -1e-300,
            reason: "must be non-negative and finite"
        }
    );
    let err = TwoLinkParams { d2: 0.0, ..p }.validate().unwrap_err();
    assert_eq!(
        err,
        Error::InvalidParameter {
            field: "d2",
            value: 0.0,
            reason: "must be positive and finite"
        }
    );
}

#[test]
fn buoyancy_ratio_is_density_ratio() {
    assert_eq!(TwoLinkParams::paper().buoyancy_ratio(), 1000.0 / 2700.0);
}

proptest! {
    #![proptest_config(config())]

    /// Every field is checked against its rule, the error names it and carries the value, and no
    /// constructor panics.
    #[test]
    fn invalid_parameters_name_the_field(i in 0usize..10, value in any_f64()) {
        let p = with_field(i, value);
        let admissible = if i >= 8 {
            value.is_finite() && value >= 0.0
        } else {
            value.is_finite() && value > 0.0
        };
        let results = [
            p.validate(),
            TwoLinkArm::new(p).map(|_| ()),
            UnderwaterTwoLink::new(p).map(|_| ()),
        ];
        for r in results {
            match r {
                Ok(()) => prop_assert!(admissible, "{} = {value} accepted", FIELDS[i]),
                Err(Error::InvalidParameter { field, value: v, reason }) => {
                    prop_assert!(!admissible, "{} = {value} rejected: {reason}", FIELDS[i]);
                    prop_assert_eq!(field, FIELDS[i]);
                    prop_assert_eq!(v.to_bits(), value.to_bits());
                    prop_assert!(!reason.is_empty());
                }
                Err(e) => prop_assert!(false, "unexpected error {e}"),
            }
        }
    }
}
