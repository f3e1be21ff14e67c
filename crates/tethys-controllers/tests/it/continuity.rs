//! The CNFT-ASTA torque is continuous in (e, ė): it has no sgn term.
//!
//! On a model with a constant mass matrix `M0` and no bias, with the reference at rest at 0 and the
//! law's states fixed, `τ = M0 (ë_eq(e, ė) − a_re(s))`. For a change of at most `δ` in every
//! component of `e` and `ė` (with `r = l/p`, `c = 1/(σ2 r)`, `ē = |e_i| + δ`, `ē' = |ė_i| + δ`):
//! - `|Δs_i| ≤ b_s,i = δ (1 + σ1 φ ē^{φ−1}) + σ2 r ē'^{r−1} δ` (mean value theorem);
//! - `|Δë_eq,i| ≤ b_eq,i = c [(1 + σ1 φ ē^{φ−1}) 2^{r−1} δ^{2−r} + σ1 φ δ^{φ−1} ē'^{2−r}]`
//!   (`sig(·, a)` is Hölder-a with constant `2^{1−a}`, `|·|^b` Hölder-b with constant 1);
//! - `‖Δ(s/‖s‖^{1/2})‖ ≤ √2 ‖Δs‖^{1/2}` (Hölder-1/2 at s = 0; the constant √2 is attained at
//!   `Δs = −2s`).
//!
//! So `‖Δτ‖ ≤ ω(δ) = ‖M0‖ (‖b_eq‖ + max α · √2 ‖b_s‖^{1/2} + k1 ‖b_s‖)`, a modulus of order
//! `δ^{0.3}` at `e = 0`, `δ^{5/7}` at `ė = 0` and `δ^{1/2}` at `s = 0`, which tends to 0 with δ.

use crate::models::ConstantMass;
use proptest::prelude::*;
use tethys_controllers::{
    AdaptiveSuperTwisting, CnftAsta, CnftAstaParams, ControlContext, Controller, Nftsmc,
};
use tethys_core::{JointState, Reference, Vector, sig};
use tethys_surfaces::Nftsm;

const SQRT_2: f64 = core::f64::consts::SQRT_2;

/// `ω(δ)` for the paper's NFTSM surface (σ1 = σ2 = 1, φ = 1.3, r = 9/7).
fn modulus(e: &Vector<2>, ed: &Vector<2>, delta: f64, alpha_max: f64, k1: f64, m_norm: f64) -> f64 {
    let (sigma1, sigma2, phi, r) = (1.0, 1.0, 1.3, 9.0 / 7.0);
    let c = 1.0 / (sigma2 * r);
    let mut b_s = Vector::<2>::zeros();
    let mut b_eq = Vector::<2>::zeros();
    for i in 0..2 {
        let (ea, eda) = (e[i].abs() + delta, ed[i].abs() + delta);
        let slope = 1.0 + sigma1 * phi * ea.powf(phi - 1.0);
        b_s[i] = delta * slope + sigma2 * r * eda.powf(r - 1.0) * delta;
        b_eq[i] = c
            * (slope * 2f64.powf(r - 1.0) * delta.powf(2.0 - r)
                + sigma1 * phi * delta.powf(phi - 1.0) * eda.powf(2.0 - r));
    }
    m_norm * (b_eq.norm() + alpha_max * SQRT_2 * b_s.norm().sqrt() + k1 * b_s.norm())
}

fn context(e: Vector<2>, ed: Vector<2>) -> ControlContext<2> {
    ControlContext {
        t: 0.0,
        ts: 1e-3,
        state: JointState::new(e, ed),
        reference: Reference::hold(Vector::<2>::zeros()),
        disturbance: None,
    }
}

/// `max ‖τ(x + Δ) − τ(x)‖ / ω(δ)` over the given perturbations, with the controller's states
/// frozen (each evaluation on a fresh clone).
fn worst_ratio<C: Controller<2> + Clone>(
    controller: &C,
    e: Vector<2>,
    ed: Vector<2>,
    delta: f64,
    directions: &[(Vector<2>, Vector<2>)],
    alpha_max: f64,
    k1: f64,
) -> f64 {
    let model = ConstantMass::coupled();
    let m_norm = model.0.norm();
    let tau0 = controller.clone().step(&context(e, ed)).unwrap();
    let bound = modulus(&e, &ed, delta, alpha_max, k1, m_norm) + 1e-12 * (1.0 + tau0.norm());
    directions
        .iter()
        .map(|(de, ded)| {
            let tau = controller
                .clone()
                .step(&context(e + delta * de, ed + delta * ded))
                .unwrap();
            (tau - tau0).norm() / bound
        })
        .fold(0.0, f64::max)
}

fn unit_pair() -> impl Strategy<Value = (Vector<2>, Vector<2>)> {
    let c = -1.0f64..=1.0;
    (c.clone(), c.clone(), c.clone(), c)
        .prop_map(|(a, b, c, d)| (Vector::<2>::new(a, b), Vector::<2>::new(c, d)))
}

/// A base point: random, with exact zeros, or on the surface (s = 0) up to a tiny offset.
fn base_point() -> impl Strategy<Value = (Vector<2>, Vector<2>)> {
    let e = prop_oneof![Just(0.0), -1.0f64..1.0, -1e-6f64..1e-6];
    let e = (e.clone(), e).prop_map(|(a, b)| Vector::<2>::new(a, b));
    let offset = prop_oneof![Just(0.0), -1e-9f64..1e-9, -1.0f64..1.0];
    (e, offset.clone(), offset).prop_map(|(e, o1, o2)| {
        let on_surface = e.map(|x| sig(-(x + sig(x, 1.3)), 7.0 / 9.0));
        (e, on_surface + Vector::<2>::new(o1, o2))
    })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(128))]

    #[test]
    fn cnft_asta_torque_is_continuous(
        (e, ed) in base_point(),
        warm_up in unit_pair(),
        alpha0 in prop_oneof![Just(0.0), 0.0f64..5.0],
        log_delta in -12.0f64..-3.0,
        directions in prop::collection::vec(unit_pair(), 4),
    ) {
        let params = CnftAstaParams { alpha0, beta0: alpha0, ..CnftAstaParams::paper() };
        let law = AdaptiveSuperTwisting::new(params).unwrap();
        let mut controller = CnftAsta::new(ConstantMass::coupled(), Nftsm::paper(), law);
        // One step elsewhere, so that the integrals and gains are not at their initial values.
        controller.step(&context(warm_up.0, warm_up.1)).unwrap();
        let alpha_max = controller.alpha().amax();
        let ratio = worst_ratio(&controller, e, ed, 10f64.powf(log_delta), &directions, alpha_max, params.k1);
        prop_assert!(ratio <= 1.0, "‖Δτ‖ / ω(δ) = {ratio} at e = {e}, ė = {ed}");
    }
}

/// The same check rejects a controller with a sgn term: crossing s1 = 0 the NFTSM baseline jumps
/// by about ‖M0 (γ + η) 2 e1‖ whatever δ is.
#[test]
fn the_continuity_check_catches_the_switching_baseline() {
    let controller = Nftsmc::paper(ConstantMass::coupled());
    let e = Vector::<2>::new(0.1, 0.0);
    let ed = e.map(|x| sig(-(x + sig(x, 1.3)), 7.0 / 9.0)) + Vector::<2>::new(1e-12, 0.0);
    let across = [(Vector::<2>::zeros(), Vector::<2>::new(-1.0, 0.0))];
    let ratio = worst_ratio(&controller, e, ed, 1e-9, &across, 0.0, 20.0);
    assert!(ratio > 100.0, "ratio {ratio}");
}
