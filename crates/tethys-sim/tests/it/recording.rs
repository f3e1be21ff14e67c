//! Recording: decimation by the configuration and by `EveryKth`, metrics over all samples with a
//! decimated stored trace, and the recorder combinators.

use crate::mocks::{Arm2, ComputedTorque, DifferenceObserver, sample_bits};
use tethys_controllers::Controller;
use tethys_core::{JointState, Vector};
use tethys_observers::Observer;
use tethys_plant::Dynamics;
use tethys_sim::{
    ClosedLoop, Discard, Disturbance, EveryKth, Metrics, MetricsAccumulator, NoisySensor,
    PaperDisturbance, PaperTrajectory, Recorder, Sample, Sensor, SimConfig, TraceHash, Trajectory,
};

fn paper_like()
-> ClosedLoop<Arm2, Arm2, DifferenceObserver<Arm2>, ComputedTorque<Arm2>, PaperDisturbance> {
    let arm = Arm2::new();
    ClosedLoop::new(
        arm,
        arm,
        DifferenceObserver::new(arm),
        ComputedTorque::new(arm, 100.0, 20.0),
    )
    .with_disturbance(PaperDisturbance)
}

const X0: JointState<2> = JointState::new(
    nalgebra::Vector2::new(0.15, 0.15),
    nalgebra::Vector2::new(0.0, 0.0),
);

#[test]
fn metrics_over_all_samples_with_a_decimated_trace() {
    let config = SimConfig::new(2.0, 0.01, 5).unwrap();
    let mut sim = paper_like();
    let mut full: Vec<Sample<2>> = Vec::with_capacity(200);
    sim.run(&PaperTrajectory, X0, &config, &mut full).unwrap();

    let mut rec = (
        MetricsAccumulator::for_config(&config, 0.5),
        EveryKth::new(10, Vec::<Sample<2>>::new()).unwrap(),
    );
    let outcome = sim.run(&PaperTrajectory, X0, &config, &mut rec).unwrap();
    assert_eq!(outcome.samples, 200);
    let metrics = rec.0.finish();
    assert_eq!(metrics, Metrics::from_samples(&full, 0.01, 0.5));
    assert_eq!(metrics.samples, 200);
    let decimated = rec.1.into_inner();
    assert_eq!(decimated.len(), 20);
    for (d, f) in decimated.iter().zip(full.iter().step_by(10)) {
        assert_eq!(sample_bits(d), sample_bits(f));
    }
    // The observer error exists with the difference observer.
    assert!(metrics.observer_error_rms.is_some());
}

#[test]
fn config_decimation_offers_every_kth_sample() {
    let config = SimConfig::new(0.1, 0.01, 2)
        .unwrap()
        .with_record_every(3)
        .unwrap();
    let mut trace: Vec<Sample<2>> = Vec::new();
    let outcome = paper_like()
        .run(&PaperTrajectory, X0, &config, &mut trace)
        .unwrap();
    assert_eq!(outcome.samples, 10);
    assert_eq!(
        trace.iter().map(|s| s.k).collect::<Vec<_>>(),
        vec![0, 3, 6, 9]
    );
}

#[test]
fn recorders_compose_and_discard_changes_nothing() {
    let config = SimConfig::new(0.5, 0.01, 2).unwrap();
    let mut sim = paper_like();
    let a = sim
        .run(&PaperTrajectory, X0, &config, &mut Discard)
        .unwrap();
    let mut hash = TraceHash::new();
    let mut both = (&mut hash, Vec::<Sample<2>>::new());
    let b = sim.run(&PaperTrajectory, X0, &config, &mut both).unwrap();
    assert_eq!(a, b);
    assert_eq!(both.1.len(), 50);
    let mut rehash = TraceHash::new();
    for s in &both.1 {
        rehash.record(s);
    }
    assert_eq!(hash, rehash);
    // A recorder behind `dyn` works too.
    let mut v: Vec<Sample<2>> = Vec::new();
    let dyn_rec: &mut dyn Recorder<2> = &mut v;
    sim.run(&PaperTrajectory, X0, &config, dyn_rec).unwrap();
    assert_eq!(v.len(), 50);
    let _ = Vector::<2>::zeros();
}

/// Every part of a loop may be boxed (`Box<dyn …>`): the run is the unboxed run, bit for bit.
#[test]
fn a_loop_of_boxed_parts_is_the_same_loop() {
    let config = SimConfig::new(0.5, 0.01, 2).unwrap();
    let sensor =
        || NoisySensor::new(3, Vector::<2>::from_element(1e-3), Vector::<2>::zeros()).unwrap();
    let mut direct = TraceHash::new();
    paper_like()
        .with_sensor(sensor())
        .run(&PaperTrajectory, X0, &config, &mut direct)
        .unwrap();

    let arm = Arm2::new();
    let plant: Box<dyn Dynamics<2>> = Box::new(arm);
    let nominal: Box<dyn Dynamics<2>> = Box::new(arm);
    let observer: Box<dyn Observer<2>> = Box::new(DifferenceObserver::new(arm));
    let controller: Box<dyn Controller<2>> = Box::new(ComputedTorque::new(arm, 100.0, 20.0));
    let disturbance: Box<dyn Disturbance<2>> = Box::new(PaperDisturbance);
    let sensor: Box<dyn Sensor<2>> = Box::new(sensor());
    let trajectory: Box<dyn Trajectory<2>> = Box::new(PaperTrajectory);
    let mut boxed_loop = ClosedLoop::new(plant, nominal, observer, controller)
        .with_disturbance(disturbance)
        .with_sensor(sensor);
    let mut hash_again = TraceHash::new();
    let mut recorder: Box<dyn Recorder<2> + '_> = Box::new(&mut hash_again);
    boxed_loop
        .run(&trajectory, X0, &config, &mut recorder)
        .unwrap();
    drop(recorder);
    assert_eq!(hash_again, direct);
    assert_eq!(hash_again.samples(), 50);
}
