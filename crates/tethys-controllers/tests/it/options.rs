//! The paper's parameters (NOTES 10), the options (disturbance compensation, torque limit with
//! conditional integration), input validation, the order within a period (NOTES 21), reset and
//! telemetry.

use crate::models::{ConstantMass, Weight, arm, paper_controllers};
use tethys_controllers::{
    AdaptiveSuperTwisting, CnftAsta, CnftAstaParams, ControlContext, Controller, Error,
    ExponentialReaching, ExponentialReachingSmc, Nftsmc, Nsmc, ReachingParams, Smc, Telemetry,
};
use tethys_core::{JointState, Reference, Vector, normalized_pow};
use tethys_plant::Dynamics;
use tethys_surfaces::{Linear, Nftsm, Nsm};

fn context(q: Vector<2>, qd: Vector<2>, disturbance: Option<Vector<2>>) -> ControlContext<2> {
    ControlContext {
        t: 0.0,
        ts: 1e-3,
        state: JointState::new(q, qd),
        reference: Reference::new(
            Vector::<2>::new(0.2, -0.3),
            Vector::<2>::new(0.1, 0.0),
            Vector::<2>::new(0.0, 0.4),
        ),
        disturbance,
    }
}

/// NOTES 10: all three baselines use k = 20, γ = 2, η = 0.1; Controller 3 uses the surface (6).
#[test]
fn paper_constructors_use_table_1() {
    let p = ReachingParams::paper();
    assert_eq!((p.k, p.gamma, p.eta), (20.0, 2.0, 0.1));
    let smc = Smc::paper(arm());
    let nsm = Nsmc::paper(arm());
    let nftsm = Nftsmc::paper(arm());
    assert_eq!((*smc.params(), *nsm.params(), *nftsm.params()), (p, p, p));
    assert_eq!(
        (*smc.surface(), *nsm.surface(), *nftsm.surface()),
        (Linear::paper(), Nsm::paper(), Nftsm::paper())
    );
    let cnft = CnftAsta::paper(arm());
    assert_eq!(*cnft.params(), CnftAstaParams::paper());
    assert_eq!(*cnft.surface(), Nftsm::paper());
    assert_eq!(cnft.torque_limit(), None);
}

#[test]
fn reaching_gains_are_validated() {
    for (name, params) in [
        (
            "k",
            ReachingParams {
                k: -1.0,
                ..ReachingParams::paper()
            },
        ),
        (
            "gamma",
            ReachingParams {
                gamma: f64::NAN,
                ..ReachingParams::paper()
            },
        ),
        (
            "eta",
            ReachingParams {
                eta: 0.0,
                ..ReachingParams::paper()
            },
        ),
    ] {
        let err = ExponentialReaching::new(params).unwrap_err();
        assert!(
            matches!(err, Error::InvalidParameter { name: n, .. } if n == name),
            "{err:?}"
        );
    }
    // A pure switching law (k = 0, γ = 0) is allowed.
    assert!(
        ExponentialReaching::new(ReachingParams {
            k: 0.0,
            gamma: 0.0,
            eta: 1.0
        })
        .is_ok()
    );
}

/// CNFT-ASTA subtracts Δ̂ inside the bracket by default (τ changes by −M0 Δ̂); the baselines
/// ignore it by default; the option switches either way.
#[test]
fn disturbance_compensation_defaults_and_option() {
    let q = Vector::<2>::new(0.3, -0.1);
    let qd = Vector::<2>::new(0.2, 0.5);
    let d = Vector::<2>::new(0.7, -1.3);
    let m0d = arm().mass_matrix(&q) * d;
    let shift = |c: &mut dyn Controller<2>| {
        let with = c.step(&context(q, qd, Some(d))).unwrap();
        c.reset();
        let without = c.step(&context(q, qd, None)).unwrap();
        c.reset();
        with - without
    };
    for (name, mut c) in paper_controllers(arm()) {
        let expected = if name == "CNFT-ASTA" {
            -m0d
        } else {
            Vector::<2>::zeros()
        };
        assert!(
            (shift(c.as_mut()) - expected).amax() < 1e-12,
            "{name} default"
        );
    }
    let mut baseline = Nftsmc::paper(arm()).with_disturbance_compensation(true);
    assert!(baseline.compensates_disturbance());
    assert!((shift(&mut baseline) + m0d).amax() < 1e-12);
    let mut uncompensated = CnftAsta::paper(arm()).with_disturbance_compensation(false);
    assert!(shift(&mut uncompensated).amax() < 1e-12);
}

/// Non-positive or non-finite Ts and non-finite inputs are typed errors and change no state.
#[test]
fn invalid_context_is_a_typed_error_and_changes_nothing() {
    let mut c = CnftAsta::paper(arm());
    let good = context(Vector::<2>::new(0.3, 0.0), Vector::<2>::zeros(), None);
    c.step(&good).unwrap();
    let before = (
        c.alpha(),
        c.beta(),
        c.integral_s(),
        c.integral_normalized(),
        c.telemetry(),
    );
    for ts in [0.0, -1e-3, f64::NAN, f64::INFINITY] {
        let err = c.step(&ControlContext { ts, ..good }).unwrap_err();
        assert!(
            matches!(err, Error::InvalidParameter { name: "ts", .. }),
            "{err:?}"
        );
    }
    let nan = Vector::<2>::new(f64::NAN, 0.0);
    let mut bad_reference = good;
    bad_reference.reference.qdd = nan;
    for (ctx, what) in [
        (
            ControlContext {
                t: f64::NAN,
                ..good
            },
            "time",
        ),
        (
            ControlContext {
                state: JointState::new(nan, Vector::<2>::zeros()),
                ..good
            },
            "joint state",
        ),
        (
            ControlContext {
                state: JointState::new(Vector::<2>::zeros(), -nan),
                ..good
            },
            "joint state",
        ),
        (bad_reference, "reference"),
        (
            ControlContext {
                disturbance: Some(nan),
                ..good
            },
            "disturbance estimate",
        ),
    ] {
        assert_eq!(c.step(&ctx).unwrap_err(), Error::NonFinite { what });
    }
    assert_eq!(
        (
            c.alpha(),
            c.beta(),
            c.integral_s(),
            c.integral_normalized(),
            c.telemetry()
        ),
        before
    );
}

/// NOTES 21: τ_k uses the α, β and integrals from before step k; then they advance with s_k, so
/// the integrals are Σ_{j<k} Ts g(s_j).
#[test]
fn torque_uses_current_states_then_states_advance() {
    let model = arm();
    let p = CnftAstaParams {
        alpha0: 0.3,
        beta0: 0.2,
        ..CnftAstaParams::paper()
    };
    let mut c = CnftAsta::new(
        model,
        Nftsm::paper(),
        AdaptiveSuperTwisting::new(p).unwrap(),
    );
    let ts = 1e-3;
    let (mut sum_s, mut sum_unit) = (Vector::<2>::zeros(), Vector::<2>::zeros());
    for k in 0..50 {
        let x = k as f64;
        let ctx = ControlContext {
            t: x * ts,
            ts,
            ..context(
                Vector::<2>::new(0.3 * x.sin(), 0.1 * x.cos()),
                Vector::<2>::new(0.2 * (0.5 * x).cos(), -0.4),
                None,
            )
        };
        let (alpha, beta, i_unit, i_s) =
            (c.alpha(), c.beta(), c.integral_normalized(), c.integral_s());
        assert!((i_s - sum_s).amax() < 1e-15 && (i_unit - sum_unit).amax() < 1e-15);
        let tau = c.step(&ctx).unwrap();
        let tm = c.telemetry();
        assert_eq!(tm.states.names(), ["alpha", "beta"]);
        assert_eq!(tm.states.values(), [alpha, beta]);
        let m0 = model.mass_matrix(&ctx.state.q);
        let a_re = alpha.component_mul(&normalized_pow(&tm.s, 0.5))
            + p.k1 * tm.s
            + beta.component_mul(&i_unit)
            + p.k2 * i_s;
        assert!((tm.tau_re + m0 * a_re).amax() < 1e-10, "k = {k}");
        assert!((tau - tm.tau_eq - tm.tau_re).amax() < 1e-12);
        sum_s += ts * tm.s;
        sum_unit += ts * normalized_pow(&tm.s, 1.0);
    }
}

#[test]
fn torque_limit_clips_and_rejects_bad_limits() {
    for bad in [0.0, -1.0, f64::NAN] {
        let err = Smc::paper(arm())
            .with_torque_limit(Vector::<2>::new(10.0, bad))
            .unwrap_err();
        assert!(
            matches!(
                err,
                Error::InvalidParameter {
                    name: "torque_limit",
                    ..
                }
            ),
            "{err:?}"
        );
    }
    // Joint 1 limited to 5 N·m, joint 2 unlimited.
    let limit = Vector::<2>::new(5.0, f64::INFINITY);
    let q = Vector::<2>::new(1.0, -1.0);
    let mut c = Nsmc::paper(arm()).with_torque_limit(limit).unwrap();
    let tau = c.step(&context(q, Vector::<2>::zeros(), None)).unwrap();
    let tm = c.telemetry();
    let unclipped = tm.tau_eq + tm.tau_re;
    assert!(
        unclipped[0].abs() > 5.0,
        "the test needs joint 1 beyond its limit: {unclipped}"
    );
    assert_eq!(
        tau,
        Vector::<2>::new(5.0 * unclipped[0].signum(), unclipped[1])
    );
    assert_eq!(c.torque_limit(), Some(limit));
}

/// Anti-windup (conditional integration): while a joint is clipped and its integrands would push
/// it further into the limit, its integrals and the growth of its gains stop; otherwise they run.
#[test]
fn clipped_joints_do_not_wind_up() {
    let ts = 1e-3;
    // Constant weight torques ±100 N·m against limits of 10 N·m: both joints stay clipped,
    // joint 1 at +10, joint 2 at −10.
    let model = Weight(Vector::<2>::new(100.0, -100.0));
    let limit = Vector::<2>::repeat(10.0);
    let at = |q: Vector<2>| ControlContext {
        t: 0.0,
        ts,
        state: JointState::new(q, Vector::<2>::zeros()),
        reference: Reference::hold(Vector::<2>::zeros()),
        disturbance: None,
    };
    let build = |alpha0: f64| {
        let p = CnftAstaParams {
            alpha0,
            beta0: alpha0,
            ..CnftAstaParams::paper()
        };
        CnftAsta::new(
            model,
            Nftsm::paper(),
            AdaptiveSuperTwisting::new(p).unwrap(),
        )
    };

    // s = (−, +): the integrands push joint 1 up and joint 2 down, into their limits: frozen.
    let pushing = at(Vector::<2>::new(-0.2, 0.2));
    let mut limited = build(0.0).with_torque_limit(limit).unwrap();
    for _ in 0..100 {
        assert_eq!(
            limited.step(&pushing).unwrap(),
            Vector::<2>::new(10.0, -10.0)
        );
    }
    assert_eq!(limited.integral_s(), Vector::<2>::zeros());
    assert_eq!(limited.integral_normalized(), Vector::<2>::zeros());
    assert_eq!(limited.alpha(), Vector::<2>::zeros());
    // Without a limit the same steps integrate.
    let mut free = build(0.0);
    for _ in 0..100 {
        free.step(&pushing).unwrap();
    }
    let s = free.telemetry().s;
    assert!((free.integral_s() - 100.0 * ts * s).amax() < 1e-12);
    assert!((free.alpha() - Vector::<2>::repeat(100.0 * 0.5 * ts)).amax() < 1e-12);

    // s = (+, −): still clipped, but the integrands pull out of the limits: they run.
    let releasing = at(Vector::<2>::new(0.2, -0.2));
    let mut limited = build(0.0).with_torque_limit(limit).unwrap();
    limited.step(&releasing).unwrap();
    let s = limited.telemetry().s;
    assert!(s[0] > 0.0 && s[1] < 0.0);
    assert!((limited.integral_s() - ts * s).amax() < 1e-15);
    assert_eq!(limited.alpha(), Vector::<2>::repeat(0.5 * ts));

    // Frozen gains may still decrease: α > α_m and |s_i| < ρ0 while pushing into the limits.
    let mut limited = build(1.0).with_torque_limit(limit).unwrap();
    limited.step(&at(Vector::<2>::new(-1e-3, 1e-3))).unwrap();
    assert!((limited.alpha() - Vector::<2>::repeat(1.0 - 5.0 * ts)).amax() < 1e-15);
}

#[test]
fn reset_restores_the_initial_state() {
    let p = CnftAstaParams {
        alpha0: 0.2,
        beta0: 0.1,
        ..CnftAstaParams::paper()
    };
    let mut c = CnftAsta::new(
        arm(),
        Nftsm::paper(),
        AdaptiveSuperTwisting::new(p).unwrap(),
    );
    let ctx = context(Vector::<2>::new(0.5, 0.5), Vector::<2>::zeros(), None);
    let first = c.step(&ctx).unwrap();
    for _ in 0..10 {
        c.step(&ctx).unwrap();
    }
    assert_ne!(c.integral_s(), Vector::<2>::zeros());
    c.reset();
    assert_eq!(c.telemetry(), Telemetry::default());
    assert_eq!(
        (c.alpha(), c.beta()),
        (Vector::<2>::repeat(0.2), Vector::<2>::repeat(0.1))
    );
    assert_eq!(
        (c.integral_s(), c.integral_normalized()),
        (Vector::<2>::zeros(), Vector::<2>::zeros())
    );
    assert_eq!(c.step(&ctx).unwrap(), first);
}

/// Telemetry: s, τ_eq, τ_re with τ = τ_eq + τ_re; α, β only for CNFT-ASTA. τ_eq of the
/// baselines is M0 (ë_eq + q̈_d) + h0, checked here on a constant-mass model for (A2).
#[test]
fn telemetry_reports_the_parts() {
    for (name, mut c) in paper_controllers(arm()) {
        let tau = c
            .step(&context(
                Vector::<2>::new(0.4, 0.1),
                Vector::<2>::new(-0.3, 0.2),
                None,
            ))
            .unwrap();
        let tm = c.telemetry();
        assert!((tau - tm.tau_eq - tm.tau_re).amax() < 1e-12, "{name}");
        assert_eq!(tm.states.get("alpha").is_some(), name == "CNFT-ASTA");
        assert_eq!(tm.states.get("beta").is_some(), name == "CNFT-ASTA");
    }
    let m = ConstantMass::coupled();
    let mut smc: ExponentialReachingSmc<_, Linear, 2> = Smc::paper(m);
    let ctx = context(
        Vector::<2>::new(0.4, 0.1),
        Vector::<2>::new(-0.3, 0.2),
        None,
    );
    smc.step(&ctx).unwrap();
    let e = ctx.state.q - ctx.reference.q;
    let ed = ctx.state.qd - ctx.reference.qd;
    let tm = smc.telemetry();
    assert_eq!(tm.s, ed + e);
    assert!((tm.tau_eq - m.0 * (-ed + ctx.reference.qdd)).amax() < 1e-14);
    let sgn = tm.s.map(f64::signum);
    assert!((tm.tau_re + m.0 * (20.0 * tm.s + 2.1 * sgn)).amax() < 1e-13);
}

#[test]
fn the_paper_short_names_are_the_same_controllers() {
    let nsm: tethys_controllers::Nsm<_, 2> = tethys_controllers::Nsm::paper(arm());
    let nftsm: tethys_controllers::Nftsm<_, 2> = tethys_controllers::Nftsm::paper(arm());
    assert_eq!(*nsm.surface(), Nsm::paper());
    assert_eq!(*nftsm.surface(), Nftsm::paper());
    assert_eq!(*nsm.params(), *Nsmc::paper(arm()).params());
    assert_eq!(*nftsm.params(), *Nftsmc::paper(arm()).params());
}

/// A boxed controller, `Box<dyn Controller<N>>`, is a controller that forwards every call.
#[test]
fn boxed_controllers_forward_every_call() {
    fn run(c: &mut impl Controller<2>, ctx: &ControlContext<2>) -> (Vector<2>, Telemetry<2>) {
        (c.step(ctx).unwrap(), c.telemetry())
    }
    let ctx = context(
        Vector::<2>::new(0.4, 0.1),
        Vector::<2>::new(-0.3, 0.2),
        None,
    );
    let mut direct = CnftAsta::paper(arm());
    let mut boxed: Box<dyn Controller<2>> = Box::new(CnftAsta::paper(arm()));
    for _ in 0..3 {
        assert_eq!(run(&mut direct, &ctx), run(&mut boxed, &ctx));
    }
    assert_ne!(boxed.telemetry(), Telemetry::default());
    boxed.reset();
    direct.reset();
    assert_eq!(boxed.telemetry(), direct.telemetry());
    assert_eq!(run(&mut direct, &ctx), run(&mut boxed, &ctx));
}

/// With the `serde` feature (on in the workspace, where the scenario files need it), the
/// parameters read and write as plain tables, with the enums as the scenario files spell them.
#[cfg(feature = "serde")]
#[test]
fn parameters_read_and_write_with_serde() {
    use tethys_controllers::{Adaptation, BetaPlacement};
    let params = CnftAstaParams {
        adaptation: Adaptation::Scalar,
        beta_placement: BetaPlacement::InsideIntegral,
        ..CnftAstaParams::paper()
    };
    let json = serde_json::to_value(params).unwrap();
    assert_eq!(json["adaptation"], "scalar");
    assert_eq!(json["beta_placement"], "inside-integral");
    assert_eq!(json["k1"], 15.0);
    assert_eq!(
        serde_json::from_value::<CnftAstaParams>(json).unwrap(),
        params
    );
    let reaching: ReachingParams =
        serde_json::from_str(r#"{"k": 20.0, "gamma": 2.0, "eta": 0.1}"#).unwrap();
    assert_eq!(reaching, ReachingParams::paper());
    assert!(serde_json::from_str::<Adaptation>(r#""per-joint""#).is_ok());
    assert!(serde_json::from_str::<Adaptation>(r#""per_joint""#).is_err());
    // A missing field is Table 1's, for f64 and for per-joint gains alike; an unknown one fails.
    let partial: CnftAstaParams = serde_json::from_str(r#"{"k1": 3.0}"#).unwrap();
    assert_eq!(
        partial,
        CnftAstaParams {
            k1: 3.0,
            ..CnftAstaParams::paper()
        }
    );
    /// Gains per joint, as a caller might keep them: a missing one is Table 1's on one joint.
    #[derive(Debug, PartialEq, serde::Deserialize)]
    struct PerJoint(Vec<f64>);
    impl From<f64> for PerJoint {
        fn from(g: f64) -> Self {
            Self(vec![g])
        }
    }
    let per_joint: CnftAstaParams<PerJoint> =
        serde_json::from_str(r#"{"alpha0": [0.1, 0.2]}"#).unwrap();
    assert_eq!(per_joint.alpha0, PerJoint(vec![0.1, 0.2]));
    assert_eq!(per_joint.k1, PerJoint(vec![15.0]));
    assert_eq!(per_joint.omega1, CnftAstaParams::paper().omega1);
    let e = serde_json::from_str::<CnftAstaParams>(r#"{"k3": 1.0}"#).unwrap_err();
    assert!(e.to_string().contains("unknown field `k3`"), "{e}");
    let reaching: ReachingParams<PerJoint> = serde_json::from_str(r#"{"eta": [0.5]}"#).unwrap();
    assert_eq!(reaching.eta, PerJoint(vec![0.5]));
    assert_eq!(reaching.k, PerJoint(vec![ReachingParams::paper().k]));
    assert!(serde_json::from_str::<ReachingParams>(r#"{"kk": 1.0}"#).is_err());
}
