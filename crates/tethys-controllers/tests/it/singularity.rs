//! NOTES 13: every controller gives a finite torque for every finite input, including exact zeros
//! of any error component, tiny (±1e-300) and large (±1e6) values, and s = 0, with and without
//! Δ̂.

use crate::models::{arm, paper_controllers};
use proptest::prelude::*;
use tethys_controllers::{
    AdaptiveSuperTwisting, CnftAsta, CnftAstaParams, ControlContext, Controller,
};
use tethys_core::{JointState, Reference, Vector, sig, sig_vec};
use tethys_surfaces::Nftsm;

const SPECIAL: [f64; 9] = [
    0.0,
    -0.0,
    1e-300,
    -1e-300,
    f64::MIN_POSITIVE,
    5e-324,
    -5e-324,
    1e6,
    -1e6,
];

fn component() -> impl Strategy<Value = f64> + Clone {
    prop_oneof![
        prop::sample::select(SPECIAL.to_vec()),
        -10.0f64..10.0,
        -1e6f64..1e6
    ]
}

fn pair(c: impl Strategy<Value = f64> + Clone) -> impl Strategy<Value = Vector<2>> {
    (c.clone(), c).prop_map(|(a, b)| Vector::<2>::new(a, b))
}

/// Which velocity error to pair with `e`: a free one, or the one that puts `(e, ė)` on the
/// linear, NSM or NFTSM surface of Table 1 (s = 0).
#[derive(Clone, Copy, Debug)]
enum Velocity {
    Free(Vector<2>),
    OnLinear,
    OnNsm,
    OnNftsm,
}

impl Velocity {
    fn resolve(self, e: &Vector<2>) -> Vector<2> {
        let r_inv = 7.0 / 9.0;
        match self {
            Self::Free(ed) => ed,
            Self::OnLinear => -e,
            Self::OnNsm => sig_vec(&(-e), r_inv),
            Self::OnNftsm => sig_vec(&(-e.map(|x| x + sig(x, 1.3))), r_inv),
        }
    }
}

fn velocity() -> impl Strategy<Value = Velocity> {
    prop_oneof![
        2 => pair(component()).prop_map(Velocity::Free),
        1 => Just(Velocity::OnLinear),
        1 => Just(Velocity::OnNsm),
        1 => Just(Velocity::OnNftsm),
    ]
}

/// A reference that is exactly zero (so that tiny errors survive `q − q_d`) or random.
fn reference() -> impl Strategy<Value = Reference<2>> {
    let moderate = -3.0f64..3.0;
    prop_oneof![
        Just(Reference::hold(Vector::<2>::zeros())),
        (
            pair(moderate.clone()),
            pair(moderate.clone()),
            pair(moderate)
        )
            .prop_map(|(q, qd, qdd)| Reference::new(q, qd, qdd)),
    ]
}

fn context(
    e: Vector<2>,
    ed: Vector<2>,
    reference: Reference<2>,
    disturbance: Option<Vector<2>>,
) -> ControlContext<2> {
    ControlContext {
        t: 0.0,
        ts: 1e-3,
        state: JointState::new(reference.q + e, reference.qd + ed),
        reference,
        disturbance,
    }
}

fn finite(v: &Vector<2>) -> bool {
    v.iter().all(|x| x.is_finite())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]

    #[test]
    fn every_controller_output_is_finite(
        e in pair(component()),
        velocity in velocity(),
        reference in reference(),
        disturbance in prop::option::of(pair(component())),
        compensate in any::<bool>(),
        alpha0 in prop_oneof![Just(0.0), 0.0f64..5.0],
    ) {
        let ed = velocity.resolve(&e);
        prop_assume!(finite(&ed));
        let ctx = context(e, ed, reference, disturbance);
        let params = CnftAstaParams { alpha0, beta0: 2.0 * alpha0, ..CnftAstaParams::paper() };
        let extra: Box<dyn Controller<2>> = Box::new(
            CnftAsta::new(arm(), Nftsm::paper(), AdaptiveSuperTwisting::new(params).unwrap())
                .with_disturbance_compensation(compensate),
        );
        let all = paper_controllers(arm()).into_iter().chain([("CNFT-ASTA(alpha0)", extra)]);
        for (name, mut controller) in all {
            // Twice: the second step also uses the integrals and gains the first one advanced.
            for _ in 0..2 {
                let tau = controller.step(&ctx);
                prop_assert!(matches!(tau, Ok(t) if finite(&t)), "{name} at {ctx:?}: {tau:?}");
                let tm = controller.telemetry();
                prop_assert!(finite(&tm.s) && finite(&tm.tau_eq) && finite(&tm.tau_re), "{name}: {tm:?}");
                for (_, gain) in tm.states.iter() {
                    prop_assert!(finite(&gain) && gain.min() >= 0.0);
                }
            }
        }
    }
}

/// Inputs whose true outputs overflow f64 give a typed error, not a NaN, and leave the state as
/// it was.
#[test]
fn overflowing_input_is_an_error_not_a_nan() {
    let mut controller = CnftAsta::paper(arm());
    let ok = context(
        Vector::<2>::new(0.1, 0.1),
        Vector::<2>::zeros(),
        Reference::hold(Vector::<2>::zeros()),
        None,
    );
    controller.step(&ok).unwrap();
    let before = (
        controller.alpha(),
        controller.integral_s(),
        controller.telemetry(),
    );
    let huge = context(
        Vector::<2>::zeros(),
        Vector::<2>::new(1e300, 0.0),
        Reference::hold(Vector::<2>::zeros()),
        None,
    );
    let err = controller.step(&huge).unwrap_err();
    assert_eq!(
        err,
        tethys_controllers::Error::NonFiniteOutput {
            what: "sliding variable"
        }
    );
    // s ≈ 1e206 is finite, the drag torque ∝ q̇² is not.
    let drag = context(
        Vector::<2>::zeros(),
        Vector::<2>::new(0.0, 1e160),
        Reference::hold(Vector::<2>::zeros()),
        None,
    );
    assert_eq!(
        controller.step(&drag).unwrap_err(),
        tethys_controllers::Error::NonFiniteOutput { what: "torque" }
    );
    assert_eq!(
        (
            controller.alpha(),
            controller.integral_s(),
            controller.telemetry()
        ),
        before
    );
}
