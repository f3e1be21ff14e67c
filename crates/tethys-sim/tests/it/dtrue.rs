//! The record of the true lumped disturbance Δ_true (NOTES 7).

use crate::mocks::{Arm2, ComputedTorque};
use tethys_core::{JointState, Vector};
use tethys_observers::NoObserver;
use tethys_plant::Dynamics;
use tethys_sim::{ClosedLoop, ConstantDisturbance, PaperTrajectory, Sample, SimConfig};

#[test]
fn exact_nominal_model_gives_the_inverse_inertia_times_the_external_torque() {
    let c = Vector::<2>::new(0.7, -1.3);
    let arm = Arm2::new();
    let mut sim = ClosedLoop::new(
        arm,
        arm,
        NoObserver::<2>::new(),
        ComputedTorque::new(arm, 100.0, 20.0),
    )
    .with_disturbance(ConstantDisturbance(c));
    let config = SimConfig::new(1.0, 0.01, 4).unwrap();
    let x0 = JointState::new(Vector::<2>::new(0.15, 0.15), Vector::zeros());
    let mut trace: Vec<Sample<2>> = Vec::new();
    sim.run(&PaperTrajectory, x0, &config, &mut trace).unwrap();
    assert_eq!(trace.len(), 100);
    for s in &trace {
        let expected = arm.mass_matrix(&s.state.q).try_inverse().unwrap() * c;
        assert!(
            (s.dtrue - expected).amax() < 1e-12,
            "k = {}: {} vs {expected}",
            s.k,
            s.dtrue
        );
        assert_eq!(s.tau_ext, c);
    }
}

#[test]
fn model_mismatch_is_part_of_delta() {
    // Δ = q̈_true − M0⁻¹ u − f = M⁻¹(τ − h) − M0⁻¹(τ − h0), no external torque.
    let plant = Arm2::new();
    let nominal = Arm2 {
        mass: 0.8,
        damping: 0.1,
    };
    let mut sim = ClosedLoop::new(
        plant,
        nominal,
        NoObserver::<2>::new(),
        ComputedTorque::new(nominal, 100.0, 20.0),
    );
    let config = SimConfig::new(0.5, 0.01, 4).unwrap();
    let x0 = JointState::new(Vector::<2>::new(0.15, 0.15), Vector::zeros());
    let mut trace: Vec<Sample<2>> = Vec::new();
    sim.run(&PaperTrajectory, x0, &config, &mut trace).unwrap();
    for s in &trace {
        let (q, qd) = (&s.state.q, &s.state.qd);
        let a = plant.mass_matrix(q).try_inverse().unwrap() * (s.tau - plant.bias(q, qd));
        let a0 = nominal.mass_matrix(q).try_inverse().unwrap() * (s.tau - nominal.bias(q, qd));
        assert!((s.dtrue - (a - a0)).amax() < 1e-10, "k = {}", s.k);
        assert!(s.dtrue.amax() > 1e-3);
    }
}
