//! Per-joint gains: [`PerJointLaw`] for the decoupled exponential law and
//! [`AdaptiveSuperTwisting::with_joint_gains`] for CNFT-ASTA. Uniform per-joint gains are the
//! shared gains to the bit; different gains act on their own joint only.

use proptest::prelude::*;
use tethys_controllers::{
    Adaptation, AdaptiveSuperTwisting, AstaJointGains, CnftAstaParams, Error, ExponentialReaching,
    PerJointLaw, ReachingLaw, ReachingParams,
};
use tethys_core::Vector;

fn bits<const N: usize>(v: &Vector<N>) -> [u64; N] {
    core::array::from_fn(|i| v[i].to_bits())
}

/// A sequence of sliding variables, some exactly zero, some inside ρ0, some large.
fn s_sequence() -> impl Strategy<Value = Vec<Vector<3>>> {
    let c = prop_oneof![Just(0.0), -0.04f64..0.04, -3.0f64..3.0];
    prop::collection::vec(
        (c.clone(), c.clone(), c).prop_map(|(a, b, d)| Vector::<3>::new(a, b, d)),
        1..60,
    )
}

fn clip() -> impl Strategy<Value = Vector<3>> {
    let c = prop::sample::select(vec![-1.0, 0.0, 0.0, 1.0]);
    (c.clone(), c.clone(), c).prop_map(|(a, b, d)| Vector::<3>::new(a, b, d))
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    /// Three equal exponential laws per joint are the one law, to the bit.
    #[test]
    fn uniform_exponential_laws_are_the_shared_law(
        k in 0.0f64..50.0, gamma in 0.0f64..5.0, eta in 0.01f64..1.0, ss in s_sequence(),
    ) {
        let law = ExponentialReaching::new(ReachingParams { k, gamma, eta }).unwrap();
        let per_joint = PerJointLaw::new([law; 3]);
        for s in &ss {
            prop_assert_eq!(bits(&per_joint.acceleration(s)), bits(&ReachingLaw::<3>::acceleration(&law, s)));
        }
    }

    /// CNFT-ASTA with uniform joint gains follows the shared law to the bit, through adaptation,
    /// clipping and a reset, for both adaptation modes.
    #[test]
    fn uniform_asta_joint_gains_are_the_shared_gains(
        k1 in 0.0f64..30.0, k2 in 0.0f64..2.0, alpha0 in 0.0f64..2.0, beta0 in 0.0f64..2.0,
        scalar in any::<bool>(), ss in s_sequence(), clipped in clip(),
    ) {
        let params = CnftAstaParams {
            k1, k2, alpha0, beta0,
            adaptation: if scalar { Adaptation::Scalar } else { Adaptation::PerJoint },
            ..CnftAstaParams::paper()
        };
        let mut shared = AdaptiveSuperTwisting::<3>::new(params).unwrap();
        let mut per_joint =
            AdaptiveSuperTwisting::with_joint_gains(params, AstaJointGains::uniform(&params)).unwrap();
        for round in 0..2 {
            for s in &ss {
                prop_assert_eq!(bits(&per_joint.acceleration(s)), bits(&shared.acceleration(s)), "round {}", round);
                shared.advance(s, 1e-3, &clipped);
                per_joint.advance(s, 1e-3, &clipped);
            }
            shared.reset();
            per_joint.reset();
        }
    }

    /// A joint's own k1, k2, α0, β0 change its output and leave the other joints' outputs
    /// exactly as with the shared gains (per-joint adaptation; eq. (8) couples the joints only
    /// through ‖s‖, which the gains do not change).
    #[test]
    fn a_joint_gain_acts_on_its_joint_only(
        k1 in 0.0f64..30.0, alpha0 in 0.1f64..2.0, beta0 in 0.1f64..2.0, ss in s_sequence(),
    ) {
        let params = CnftAstaParams { alpha0: 0.3, beta0: 0.2, ..CnftAstaParams::paper() };
        let mut gains = AstaJointGains::<3>::uniform(&params);
        gains.k1[1] = k1;
        gains.k2[1] = 0.7;
        gains.alpha0[1] = alpha0;
        gains.beta0[1] = beta0;
        let mut shared = AdaptiveSuperTwisting::<3>::new(params).unwrap();
        let mut own = AdaptiveSuperTwisting::with_joint_gains(params, gains).unwrap();
        for s in &ss {
            let (a, b) = (own.acceleration(s), shared.acceleration(s));
            prop_assert_eq!(a[0].to_bits(), b[0].to_bits());
            prop_assert_eq!(a[2].to_bits(), b[2].to_bits());
            let norm = s.norm();
            let unit = if norm > 0.0 { s[1] / norm.sqrt() } else { 0.0 };
            let expected = own.alpha()[1] * unit + k1 * s[1]
                + own.beta()[1] * own.integral_normalized()[1] + 0.7 * own.integral_s()[1];
            prop_assert!((a[1] - expected).abs() <= 1e-12 * (1.0 + expected.abs()), "{} vs {}", a[1], expected);
            own.advance(s, 1e-3, &Vector::zeros());
            shared.advance(s, 1e-3, &Vector::zeros());
        }
        own.reset();
        prop_assert_eq!(own.alpha(), gains.alpha0);
        prop_assert_eq!(own.beta(), gains.beta0);
    }
}

/// Each component of the joint gains follows the shared field's rule, named.
#[test]
fn joint_gains_are_validated_by_name() {
    let params = CnftAstaParams::paper();
    for (name, set) in [
        (
            "k1",
            (|g: &mut AstaJointGains<3>| g.k1[2] = -1.0) as fn(&mut AstaJointGains<3>),
        ),
        ("k2", |g| g.k2[0] = f64::NAN),
        ("alpha0", |g| g.alpha0[1] = f64::INFINITY),
        ("beta0", |g| g.beta0[2] = -0.5),
    ] {
        let mut gains = AstaJointGains::uniform(&params);
        set(&mut gains);
        match AdaptiveSuperTwisting::with_joint_gains(params, gains) {
            Err(Error::InvalidParameter { name: got, .. }) => assert_eq!(got, name),
            other => panic!("{name}: expected a rejection, got {other:?}"),
        }
    }
}

/// Joint `i` of a [`PerJointLaw`] sees only its own `s_i`.
#[test]
fn per_joint_exponential_laws_act_on_their_joint() {
    let law = |k: f64, gamma: f64| {
        ExponentialReaching::new(ReachingParams { k, gamma, eta: 0.1 }).unwrap()
    };
    let per_joint = PerJointLaw::new([law(20.0, 2.0), law(1.0, 0.0), law(0.0, 5.0)]);
    let s = Vector::<3>::new(0.1, -0.2, 0.0);
    let a = per_joint.acceleration(&s);
    assert_eq!(a, Vector::<3>::new(20.0 * 0.1 + 2.1, -0.2 - 0.1, 0.0));
    assert!(per_joint.states().is_empty());
}

/// A [`PerJointLaw`] of super-twisting laws reports each law's `alpha` and `beta` on its joint.
#[test]
fn per_joint_laws_report_their_named_states_joint_by_joint() {
    let law = |alpha0: f64, beta0: f64| {
        AdaptiveSuperTwisting::<1>::new(CnftAstaParams {
            alpha0,
            beta0,
            ..CnftAstaParams::paper()
        })
        .unwrap()
    };
    let per_joint = PerJointLaw::new([law(0.5, 1.0), law(0.0, 2.0), law(3.0, 0.25)]);
    let states = per_joint.states();
    assert_eq!(states.names(), ["alpha", "beta"]);
    assert_eq!(states.get("alpha"), Some(Vector::<3>::new(0.5, 0.0, 3.0)));
    assert_eq!(states.get("beta"), Some(Vector::<3>::new(1.0, 2.0, 0.25)));
}
