//! Determinism: the same scenario, with seeded sensor noise and seeded band-limited disturbance,
//! gives bit-identical records, run after run.

use crate::mocks::{Arm2, ComputedTorque, DifferenceObserver, sample_bits};
use tethys_core::{JointState, Vector};
use tethys_sim::{
    BandLimitedNoise, ClosedLoop, NoisySensor, PaperTrajectory, Sample, SimConfig, TraceHash,
};

fn noisy_loop(
    sensor_seed: u64,
) -> ClosedLoop<
    Arm2,
    Arm2,
    DifferenceObserver<Arm2>,
    ComputedTorque<Arm2>,
    BandLimitedNoise<2>,
    NoisySensor<2>,
> {
    let plant = Arm2::new();
    let nominal = Arm2 {
        mass: 0.9,
        ..Arm2::new()
    };
    let noise = BandLimitedNoise::new(17, Vector::<2>::new(0.5, 0.2), 30.0, 16).unwrap();
    let sensor = NoisySensor::new(
        sensor_seed,
        Vector::from_element(1e-4),
        Vector::from_element(1e-3),
    )
    .unwrap();
    ClosedLoop::new(
        plant,
        nominal,
        DifferenceObserver::new(nominal),
        ComputedTorque::new(nominal, 100.0, 20.0),
    )
    .with_disturbance(noise)
    .with_sensor(sensor)
}

fn run(sim: &mut impl FnMut(&mut (Vec<Sample<2>>, TraceHash))) -> (Vec<Sample<2>>, TraceHash) {
    let mut rec = (Vec::new(), TraceHash::new());
    sim(&mut rec);
    rec
}

#[test]
fn repeated_runs_are_bit_identical() {
    let config = SimConfig::new(2.0, 0.01, 5).unwrap();
    let x0 = JointState::new(Vector::<2>::new(0.15, 0.15), Vector::zeros());
    let mut sim = noisy_loop(3);
    let mut go = |rec: &mut (Vec<Sample<2>>, TraceHash)| {
        let outcome = sim.run(&PaperTrajectory, x0, &config, rec).unwrap();
        assert!(outcome.is_completed());
    };
    // The same loop object twice (the run resets sensor, observer and controller) ...
    let (a, hash_a) = run(&mut go);
    let (b, hash_b) = run(&mut go);
    // ... and a freshly built one.
    let mut fresh = noisy_loop(3);
    let mut rec_c = (Vec::new(), TraceHash::new());
    fresh
        .run(&PaperTrajectory, x0, &config, &mut rec_c)
        .unwrap();
    let (c, hash_c) = rec_c;

    assert_eq!(a.len(), 200);
    for ((sa, sb), sc) in a.iter().zip(&b).zip(&c) {
        assert_eq!(sample_bits(sa), sample_bits(sb), "k = {}", sa.k);
        assert_eq!(sample_bits(sa), sample_bits(sc), "k = {}", sa.k);
    }
    assert_eq!(hash_a, hash_b);
    assert_eq!(hash_a, hash_c);
    assert_eq!(hash_a.samples(), 200);

    // The noise is really there: the measurement differs from the state, and Δ̂ exists.
    assert!(a.iter().any(|s| s.measured != s.state));
    assert!(a.iter().all(|s| s.dhat.is_some()));

    // Another sensor seed gives another trace, so the comparison above can fail.
    let mut other = noisy_loop(4);
    let mut rec_d = (Vec::new(), TraceHash::new());
    other
        .run(&PaperTrajectory, x0, &config, &mut rec_d)
        .unwrap();
    assert_ne!(rec_d.1, hash_a);
}
