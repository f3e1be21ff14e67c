//! RK4 correctness: fourth-order convergence on a forced harmonic oscillator with a known
//! solution, through the closed loop (so it also pins τ_edis at the stage times: a disturbance
//! held per step would give first order).

use crate::mocks::{Oscillator, Zero};
use tethys_core::{JointState, Vector};
use tethys_observers::NoObserver;
use tethys_sim::{
    ClosedLoop, ConstantReference, Discard, SimConfig, SineSeries, SineTerm, SinusoidalDisturbance,
};

const OMEGA: f64 = 2.0; // natural frequency, k = ω², m = 1
const FORCE: f64 = 1.5; // τ_edis = A sin(Ω t)
const FORCING: f64 = 1.3;
const Q0: f64 = 0.4;
const V0: f64 = -0.2;

/// q(t) of q̈ + ω² q = A sin(Ω t), q(0) = q0, q̇(0) = v0.
fn exact(t: f64) -> (f64, f64) {
    let w2 = OMEGA * OMEGA;
    let p = FORCE / (w2 - FORCING * FORCING);
    let b = (V0 - p * FORCING) / OMEGA;
    let q = Q0 * (OMEGA * t).cos() + b * (OMEGA * t).sin() + p * (FORCING * t).sin();
    let v = -Q0 * OMEGA * (OMEGA * t).sin()
        + b * OMEGA * (OMEGA * t).cos()
        + p * FORCING * (FORCING * t).cos();
    (q, v)
}

fn final_error(substeps: u32) -> f64 {
    let osc = Oscillator {
        m: 1.0,
        k: OMEGA * OMEGA,
        cubic: false,
    };
    let force = SineSeries::new(0.0, vec![SineTerm::new(FORCE, FORCING, 0.0)]).unwrap();
    let mut sim = ClosedLoop::new(osc, osc, NoObserver::<1>::new(), Zero)
        .with_disturbance(SinusoidalDisturbance::new([force]));
    let config = SimConfig::new(10.0, 0.2, substeps).unwrap();
    let x0 = JointState::new(Vector::<1>::new(Q0), Vector::<1>::new(V0));
    let outcome = sim
        .run(
            &ConstantReference(Vector::<1>::zeros()),
            x0,
            &config,
            &mut Discard,
        )
        .unwrap();
    assert!(outcome.is_completed());
    assert_eq!(outcome.final_time, 50.0 * 0.2);
    let (q, v) = exact(outcome.final_time);
    (outcome.final_state.q[0] - q)
        .abs()
        .max((outcome.final_state.qd[0] - v).abs())
}

#[test]
fn rk4_converges_at_fourth_order() {
    let errors: Vec<f64> = [1, 2, 4, 8].into_iter().map(final_error).collect();
    for pair in errors.windows(2) {
        let ratio = pair[0] / pair[1];
        assert!(
            (14.0..18.5).contains(&ratio),
            "errors {errors:?}, ratio {ratio}"
        );
    }
    assert!(errors[3] < 1e-6, "errors {errors:?}");
}
