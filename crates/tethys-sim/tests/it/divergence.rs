//! Divergence handling: unstable or faulty loops stop with a typed reason or error, never a panic.

use crate::mocks::{
    Arm2, BadInertia, ComputedTorque, Fault, Faulty, NanObserver, Oscillator, Pd1, Zero,
};
use tethys_core::{JointState, Vector};
use tethys_observers::NoObserver;
use tethys_sim::{
    ClosedLoop, ConstantDisturbance, ConstantReference, DivergenceReason, PaperTrajectory, Sample,
    Sensor, SimConfig, SimError, StopReason,
};

fn cubic() -> Oscillator {
    Oscillator {
        m: 1.0,
        k: 0.0,
        cubic: true,
    }
}

#[test]
fn positive_feedback_stops_at_the_state_limit() {
    let config = SimConfig::new(20.0, 0.01, 10).unwrap();
    // kp < 0: positive position feedback.
    let mut sim = ClosedLoop::new(
        Arm2::new(),
        Arm2::new(),
        NoObserver::<2>::new(),
        ComputedTorque::new(Arm2::new(), -50.0, 0.0),
    );
    let mut trace: Vec<Sample<2>> = Vec::new();
    let x0 = JointState::new(Vector::<2>::new(0.15, 0.15), Vector::zeros());
    let outcome = sim.run(&PaperTrajectory, x0, &config, &mut trace).unwrap();
    let StopReason::Diverged { t, reason } = outcome.stop else {
        panic!("expected divergence, got {:?}", outcome.stop);
    };
    let DivergenceReason::StateLimitExceeded { value } = reason else {
        panic!("expected the state limit, got {reason:?}");
    };
    assert!(value > 1e6 && value.is_finite());
    assert!(t > 0.0 && t < 20.0);
    assert_eq!(outcome.samples, trace.len() as u64);
    let last = trace.last().unwrap();
    assert!(last.t < t && t <= last.t + 0.01 + 1e-12);
    assert!(trace.iter().all(|s| s.state.is_finite()));
    assert!(outcome.final_state.is_finite());
    assert!(outcome.final_time >= last.t && outcome.final_time < t);
}

#[test]
fn finite_time_blow_up_without_a_limit_gives_a_non_finite_state() {
    let config = SimConfig::new(5.0, 0.01, 4)
        .unwrap()
        .with_divergence_limit(f64::INFINITY)
        .unwrap();
    let mut sim = ClosedLoop::new(cubic(), cubic(), NoObserver::<1>::new(), Zero);
    let x0 = JointState::new(Vector::<1>::new(1.0), Vector::zeros());
    let mut trace: Vec<Sample<1>> = Vec::new();
    let outcome = sim
        .run(&ConstantReference(Vector::zeros()), x0, &config, &mut trace)
        .unwrap();
    match outcome.stop {
        // q̈ = q³ from q = 1 at rest blows up at t = ∫ dq / √((q⁴ − 1)/2) ≈ 1.85 s.
        StopReason::Diverged {
            t,
            reason: DivergenceReason::NonFiniteState,
        } => assert!(t > 1.0 && t < 2.5, "t = {t}"),
        other => panic!("expected a non-finite state, got {other:?}"),
    }
    assert!(trace.iter().all(|s| s.state.is_finite()));
}

#[test]
fn a_nan_torque_stops_the_run_at_that_sample() {
    let config = SimConfig::new(1.0, 0.01, 2).unwrap();
    let faulty = Faulty {
        from_k: 5,
        fault: Fault::Nan,
        k: 0,
    };
    let osc = Oscillator {
        m: 1.0,
        k: 1.0,
        cubic: false,
    };
    let mut sim = ClosedLoop::new(osc, osc, NoObserver::<1>::new(), faulty);
    let mut trace: Vec<Sample<1>> = Vec::new();
    let x0 = JointState::new(Vector::<1>::new(0.1), Vector::zeros());
    let reference = ConstantReference(Vector::zeros());
    let outcome = sim.run(&reference, x0, &config, &mut trace).unwrap();
    assert_eq!(
        outcome.stop,
        StopReason::Diverged {
            t: 5.0 * 0.01,
            reason: DivergenceReason::NonFiniteTorque
        }
    );
    assert_eq!(outcome.samples, 5);
    assert_eq!(trace.len(), 5);
    assert_eq!(outcome.final_time, 5.0 * 0.01);

    // The same run again: the controller's counter is reset, so it stops at the same place.
    let again = sim.run(&reference, x0, &config, &mut Vec::new()).unwrap();
    assert_eq!(again, outcome);
}

#[test]
fn a_controller_error_is_an_err_with_the_samples_before_it() {
    let config = SimConfig::new(1.0, 0.01, 2).unwrap();
    let faulty = Faulty {
        from_k: 3,
        fault: Fault::Error,
        k: 0,
    };
    let osc = Oscillator {
        m: 1.0,
        k: 1.0,
        cubic: false,
    };
    let mut sim = ClosedLoop::new(osc, osc, NoObserver::<1>::new(), faulty);
    let mut trace: Vec<Sample<1>> = Vec::new();
    let result = sim.run(
        &ConstantReference(Vector::zeros()),
        JointState::zeros(),
        &config,
        &mut trace,
    );
    assert!(matches!(result, Err(SimError::Controller(_))), "{result:?}");
    assert_eq!(trace.len(), 3);
}

#[test]
fn a_controller_overflow_is_a_divergence_not_an_error() {
    let config = SimConfig::new(1.0, 0.01, 2).unwrap();
    let faulty = Faulty {
        from_k: 4,
        fault: Fault::Overflow,
        k: 0,
    };
    let osc = Oscillator {
        m: 1.0,
        k: 1.0,
        cubic: false,
    };
    let mut sim = ClosedLoop::new(osc, osc, NoObserver::<1>::new(), faulty);
    let mut trace: Vec<Sample<1>> = Vec::new();
    let outcome = sim
        .run(
            &ConstantReference(Vector::zeros()),
            JointState::zeros(),
            &config,
            &mut trace,
        )
        .unwrap();
    assert_eq!(
        outcome.stop,
        StopReason::Diverged {
            t: 4.0 * 0.01,
            reason: DivergenceReason::NonFiniteTorque
        }
    );
    assert_eq!(trace.len(), 4);
}

#[test]
fn non_finite_estimate_disturbance_and_measurement_are_typed_stops() {
    let config = SimConfig::new(1.0, 0.01, 2).unwrap();
    let osc = Oscillator {
        m: 1.0,
        k: 1.0,
        cubic: false,
    };
    let pd = Pd1 { kp: 1.0, kd: 1.0 };
    let reference = ConstantReference(Vector::<1>::zeros());
    let x0 = JointState::zeros();
    let stop_of = |outcome: tethys_sim::Outcome<1>| match outcome.stop {
        StopReason::Diverged { t, reason } => (t, reason, outcome.samples),
        StopReason::Completed => panic!("expected divergence"),
    };

    let mut sim = ClosedLoop::new(osc, osc, NanObserver, pd);
    let out = sim.run(&reference, x0, &config, &mut Vec::new()).unwrap();
    assert_eq!(stop_of(out), (0.0, DivergenceReason::NonFiniteEstimate, 0));

    let mut sim = ClosedLoop::new(osc, osc, NoObserver::<1>::new(), pd)
        .with_disturbance(ConstantDisturbance(Vector::<1>::new(f64::NAN)));
    let out = sim.run(&reference, x0, &config, &mut Vec::new()).unwrap();
    assert_eq!(
        stop_of(out),
        (0.0, DivergenceReason::NonFiniteDisturbance, 0)
    );

    struct BrokenSensor;
    impl Sensor<1> for BrokenSensor {
        fn measure(&mut self, k: u64, x: &JointState<1>) -> JointState<1> {
            if k < 2 {
                *x
            } else {
                JointState::new(Vector::<1>::new(f64::INFINITY), x.qd)
            }
        }
    }
    let mut sim = ClosedLoop::new(osc, osc, NoObserver::<1>::new(), pd).with_sensor(BrokenSensor);
    let out = sim.run(&reference, x0, &config, &mut Vec::new()).unwrap();
    assert_eq!(
        stop_of(out),
        (0.02, DivergenceReason::NonFiniteMeasurement, 2)
    );
}

#[test]
fn invalid_initial_states_and_faulty_plants_are_errors() {
    let config = SimConfig::new(1.0, 0.01, 2).unwrap();
    let osc = Oscillator {
        m: 1.0,
        k: 1.0,
        cubic: false,
    };
    let reference = ConstantReference(Vector::<1>::zeros());
    let mut sim = ClosedLoop::new(osc, osc, NoObserver::<1>::new(), Zero);
    let nan = JointState::new(Vector::<1>::new(f64::NAN), Vector::zeros());
    let r = sim.run(&reference, nan, &config, &mut Vec::new());
    assert!(
        matches!(r, Err(SimError::InvalidInitialState { .. })),
        "{r:?}"
    );
    let huge = JointState::new(Vector::<1>::new(2e6), Vector::zeros());
    let r = sim.run(&reference, huge, &config, &mut Vec::new());
    assert!(
        matches!(r, Err(SimError::InvalidInitialState { .. })),
        "{r:?}"
    );

    // A true plant whose inertia is not positive definite at a finite state.
    let x0 = JointState::new(Vector::<1>::new(1.0), Vector::zeros());
    let mut sim = ClosedLoop::new(BadInertia, osc, NoObserver::<1>::new(), Zero);
    let r = sim.run(&reference, x0, &config, &mut Vec::new());
    assert!(
        matches!(
            r,
            Err(SimError::Plant(
                tethys_plant::Error::MassMatrixNotPositiveDefinite
            ))
        ),
        "{r:?}"
    );
    // The same fault in the nominal model is reported as such.
    let mut sim = ClosedLoop::new(osc, BadInertia, NoObserver::<1>::new(), Zero);
    let r = sim.run(&reference, x0, &config, &mut Vec::new());
    assert!(matches!(r, Err(SimError::NominalModel(_))), "{r:?}");
}
