//! The fast evaluation paths of the two-link models against the plain path, [`Plain`]: the
//! trait's default methods over the same terms of eq. (1) (`C q̇ + G + τ_w`, then Cholesky).
//!
//! Every fast path (the shared trigonometry, the explicit 2 × 2 solve, gravity and buoyancy as
//! one term, the velocity torque as a quadratic form, and `forward_dynamics_near`'s trigonometry
//! by angle addition from a `TrigAnchor`) must agree with the plain path to 1e-13, relative to
//! the largest entry of the plain result, over random states.

use proptest::prelude::*;
use std::f64::consts::PI;
use tethys_core::{Matrix, Vector};
use tethys_plant::{Dynamics, Plain, TrigAnchor, TwoLinkArm, TwoLinkParams, UnderwaterTwoLink};

/// The tolerance: largest absolute difference over largest absolute entry.
const TOL: f64 = 1e-13;

/// `max |a − b| / max |b|` (0 when both are 0).
fn relative<const R: usize, const C: usize>(
    a: &nalgebra::SMatrix<f64, R, C>,
    b: &nalgebra::SMatrix<f64, R, C>,
) -> f64 {
    let scale = b.amax();
    let diff = (a - b).amax();
    if diff == 0.0 { 0.0 } else { diff / scale }
}

fn check<const R: usize, const C: usize>(
    what: &str,
    fast: &nalgebra::SMatrix<f64, R, C>,
    plain: &nalgebra::SMatrix<f64, R, C>,
) -> Result<(), TestCaseError> {
    let r = relative(fast, plain);
    prop_assert!(
        r <= TOL,
        "{what}: fast {fast} vs plain {plain}: relative {r:e}"
    );
    Ok(())
}

/// Every evaluation of `model` against `Plain(model)` at one state, with an anchor at
/// `q − offset`.
fn compare<D: Dynamics<2> + Copy>(
    model: D,
    q: Vector<2>,
    qd: Vector<2>,
    tau: Vector<2>,
    offset: Vector<2>,
) -> Result<(), TestCaseError> {
    let plain = Plain(model);
    let (m_fast, h_fast) = model.mass_and_bias(&q, &qd);
    let (m_plain, h_plain) = plain.mass_and_bias(&q, &qd);
    check::<2, 2>("mass_and_bias: M", &m_fast, &m_plain)?;
    check::<2, 1>("mass_and_bias: h", &h_fast, &h_plain)?;
    check::<2, 1>("bias", &model.bias(&q, &qd), &plain.bias(&q, &qd))?;
    check::<2, 1>(
        "inverse_dynamics",
        &model.inverse_dynamics(&q, &qd, &tau),
        &plain.inverse_dynamics(&q, &qd, &tau),
    )?;
    let fd_plain = plain.forward_dynamics(&q, &qd, &tau).unwrap();
    check::<2, 1>(
        "forward_dynamics",
        &model.forward_dynamics(&q, &qd, &tau).unwrap(),
        &fd_plain,
    )?;
    let anchor = TrigAnchor::new(&(q - offset));
    check::<2, 1>(
        "forward_dynamics_near",
        &model.forward_dynamics_near(&anchor, &q, &qd, &tau).unwrap(),
        &fd_plain,
    )?;
    // The plain path ignores the anchor.
    prop_assert_eq!(
        plain.forward_dynamics_near(&anchor, &q, &qd, &tau).unwrap(),
        fd_plain
    );
    Ok(())
}

fn angles() -> impl Strategy<Value = Vector<2>> {
    (-PI..=PI, -PI..=PI).prop_map(|(a, b)| Vector::<2>::new(a, b))
}

fn rates() -> impl Strategy<Value = Vector<2>> {
    (-5.0..=5.0, -5.0..=5.0).prop_map(|(a, b)| Vector::<2>::new(a, b))
}

fn torques() -> impl Strategy<Value = Vector<2>> {
    (-200.0..=200.0, -200.0..=200.0).prop_map(|(a, b)| Vector::<2>::new(a, b))
}

/// Anchor offsets in each range of `sin_cos_near`: both joints within `2⁻¹⁰` (the vector path),
/// within `2⁻⁶` and `1/16` (the longer series), and beyond (the `libm` fallback).
fn offsets() -> impl Strategy<Value = Vector<2>> {
    let range = prop_oneof![
        Just(0.000_976_562_5),
        Just(0.015_625),
        Just(0.0625),
        Just(0.3)
    ];
    (range, -1.0..=1.0, -1.0..=1.0)
        .prop_map(|(r, a, b): (f64, f64, f64)| Vector::<2>::new(r * a, r * b))
}

/// The paper's parameters with the masses scaled and link 2's length and diameter varied.
fn params() -> impl Strategy<Value = TwoLinkParams> {
    (0.5..2.0, 0.3..2.0, 0.01..0.2).prop_map(|(f, l2, d2)| TwoLinkParams {
        l2,
        d2,
        ..TwoLinkParams::paper().with_mass_factor(f)
    })
}

fn config() -> ProptestConfig {
    let cases = std::env::var("PROPTEST_CASES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(256);
    ProptestConfig::with_cases(cases)
}

proptest! {
    #![proptest_config(config())]

    #[test]
    fn underwater_fast_paths_match_the_plain_path(
        p in params(), q in angles(), qd in rates(), tau in torques(), offset in offsets()
    ) {
        compare(UnderwaterTwoLink::new(p).unwrap(), q, qd, tau, offset)?;
    }

    #[test]
    fn paper_arm_fast_paths_match_the_plain_path(
        q in angles(), qd in rates(), tau in torques(), offset in offsets()
    ) {
        compare(UnderwaterTwoLink::paper(), q, qd, tau, offset)?;
    }

    #[test]
    fn rigid_fast_paths_match_the_plain_path(
        p in params(), q in angles(), qd in rates(), tau in torques(), offset in offsets()
    ) {
        compare(TwoLinkArm::new(p).unwrap(), q, qd, tau, offset)?;
    }
}

/// The branches of the drag's quadratic form at their boundaries: a joint at rest, link 2's
/// normal velocity zero at joint 2 (`q̇1 = 0` or `cos q2 = 0`), constant along the link
/// (`q̇1 + q̇2 = 0`), zero at the tip, and changing sign inside the link.
#[test]
fn quadratic_form_branches_match_the_plain_path() {
    let arm = UnderwaterTwoLink::paper();
    let tau = Vector::<2>::new(7.0, -3.0);
    let qs = [
        Vector::<2>::new(0.3, -0.7),
        Vector::<2>::new(1.0, PI / 2.0),
        Vector::<2>::new(-2.0, 0.0),
        // cos q2 < 0: with a tiny q̇1, v_n changes sign on the link while q̇1 + q̇2 is tiny too.
        Vector::<2>::new(0.0, 9.51386902237913),
    ];
    let rates = [
        (0.0, 0.0),
        (0.0, 1.3),
        (1.3, 0.0),
        (0.8, -0.8),
        (-0.8, 0.8),
        // a + b L2 = 0 at the paper's L1 = L2 = 1 and cos q2 = 1: a tip at rest.
        (1.0, -2.0),
        (0.8, -2.0),
        (-0.8, 2.0),
        (2.0, -0.5),
        (1e-300, -1e-300),
        (1e-300, 0.0),
        (-1e-300, 0.0),
        (1e-300, -2e-300),
        (5e-324, 0.0),
    ];
    for q in qs {
        for (w1, w2) in rates {
            let qd = Vector::<2>::new(w1, w2);
            let fast = arm.forward_dynamics(&q, &qd, &tau).unwrap();
            let plain = Plain(arm).forward_dynamics(&q, &qd, &tau).unwrap();
            assert!(
                fast.iter().all(|x| x.is_finite()),
                "q = {q}, q̇ = {qd}: {fast}"
            );
            assert!(
                relative(&fast, &plain) <= TOL,
                "q = {q}, q̇ = {qd}: {fast} vs {plain}"
            );
            let (m, h) = arm.mass_and_bias(&q, &qd);
            let (mp, hp) = Plain(arm).mass_and_bias(&q, &qd);
            assert!(relative::<2, 2>(&m, &mp) <= TOL);
            assert!(relative::<2, 1>(&h, &hp) <= TOL, "h at q = {q}, q̇ = {qd}");
        }
    }
}

/// Non-finite input: the fast paths fail or return non-finite values as the plain path does,
/// and never panic.
#[test]
fn non_finite_input_does_not_panic() {
    let arm = UnderwaterTwoLink::paper();
    let anchor = TrigAnchor::new(&Vector::<2>::new(0.1, 0.2));
    let ok = Vector::<2>::new(0.1, 0.2);
    for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY, 1e308] {
        let v = Vector::<2>::new(bad, bad);
        for (q, qd) in [(v, ok), (ok, v), (v, v)] {
            let fast = arm.forward_dynamics_near(&anchor, &q, &qd, &ok);
            let plain = Plain(arm).forward_dynamics(&q, &qd, &ok);
            match (fast, plain) {
                (Ok(a), Ok(b)) => assert!(
                    a.iter().chain(b.iter()).all(|x| !x.is_finite()) || relative(&a, &b) <= TOL
                ),
                (Err(_), _) | (_, Err(_)) => {}
            }
            let _ = arm.mass_and_bias(&q, &qd);
        }
    }
    let _: Matrix<2> = arm.mass_matrix(&ok);
}

/// `&T` and `Box<T>` (also `Box<dyn Dynamics<N>>`) forward every method, fast paths included,
/// to the bit.
#[test]
fn references_and_boxes_forward_every_method() {
    fn all<D: Dynamics<2>>(d: D, anchor: &TrigAnchor<2>) -> Vec<u64> {
        let (q, qd, tau) = (
            Vector::<2>::new(0.3, -1.1),
            Vector::<2>::new(0.7, 0.2),
            Vector::<2>::new(2.0, -1.0),
        );
        let (m, b) = d.mass_and_bias(&q, &qd);
        [
            d.mass_matrix(&q).as_slice().to_vec(),
            d.coriolis_matrix(&q, &qd).as_slice().to_vec(),
            d.gravity(&q).as_slice().to_vec(),
            d.hydrodynamics(&q, &qd).as_slice().to_vec(),
            d.friction(&q, &qd).as_slice().to_vec(),
            d.bias(&q, &qd).as_slice().to_vec(),
            m.as_slice().to_vec(),
            b.as_slice().to_vec(),
            d.inverse_dynamics(&q, &qd, &tau).as_slice().to_vec(),
            d.forward_dynamics(&q, &qd, &tau)
                .unwrap()
                .as_slice()
                .to_vec(),
            d.forward_dynamics_near(anchor, &q, &qd, &tau)
                .unwrap()
                .as_slice()
                .to_vec(),
            vec![f64::from(u8::from(d.uses_trig_anchor()))],
        ]
        .concat()
        .iter()
        .map(|x| x.to_bits())
        .collect()
    }
    let arm = UnderwaterTwoLink::paper();
    let anchor = TrigAnchor::new(&Vector::<2>::new(0.25, -1.0));
    let direct = all(arm, &anchor);
    #[allow(clippy::needless_borrows_for_generic_args)] // the `&T` impl is the point
    let by_reference = all(&arm, &anchor);
    assert_eq!(by_reference, direct);
    assert_eq!(all(Box::new(arm), &anchor), direct);
    let boxed: Box<dyn Dynamics<2>> = Box::new(arm);
    assert_eq!(all(boxed, &anchor), direct);
}

/// With the `serde` feature, the two-link parameters read and write as a plain table with
/// Table 1's names.
#[cfg(feature = "serde")]
#[test]
fn two_link_parameters_read_and_write_with_serde() {
    let p = TwoLinkParams::paper();
    let json = serde_json::to_value(p).unwrap();
    assert_eq!(json["m1"], p.m1);
    assert_eq!(json["drag_coeff"], p.drag_coeff);
    assert_eq!(serde_json::from_value::<TwoLinkParams>(json).unwrap(), p);
    assert!(serde_json::from_str::<TwoLinkParams>(r#"{"m1": 1.0}"#).is_err());
}
