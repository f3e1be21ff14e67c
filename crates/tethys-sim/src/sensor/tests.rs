//! Tests of the sensors.

use super::{NoisySensor, PerfectSensor, Sensor};
use tethys_core::{JointState, Vector};

#[test]
fn perfect_sensor_returns_the_state() {
    let x = JointState::new(Vector::<2>::new(0.1, 0.2), Vector::<2>::new(-0.3, 0.4));
    assert_eq!(PerfectSensor.measure(3, &x), x);
}

#[test]
fn noisy_sensor_has_the_requested_standard_deviations() {
    let mut s =
        NoisySensor::new(3, Vector::<2>::new(0.01, 0.0), Vector::<2>::new(0.5, 2.0)).unwrap();
    let x = JointState::new(Vector::<2>::new(1.0, -1.0), Vector::<2>::new(0.0, 3.0));
    let n = 20_000_u32;
    let mut sum_sq_q = Vector::<2>::zeros();
    let mut sum_sq_qd = Vector::<2>::zeros();
    for k in 0..n {
        let y = s.measure(u64::from(k), &x);
        let (dq, dqd) = (y.q - x.q, y.qd - x.qd);
        sum_sq_q += dq.component_mul(&dq);
        sum_sq_qd += dqd.component_mul(&dqd);
    }
    let n = f64::from(n);
    let sd = |v: f64| (v / n).sqrt();
    assert!((sd(sum_sq_q[0]) / 0.01 - 1.0).abs() < 0.03);
    assert_eq!(sum_sq_q[1], 0.0);
    assert!((sd(sum_sq_qd[0]) / 0.5 - 1.0).abs() < 0.03);
    assert!((sd(sum_sq_qd[1]) / 2.0 - 1.0).abs() < 0.03);
}

#[test]
fn reset_restores_the_noise_sequence() {
    let sigma = Vector::<2>::from_element(0.1);
    let mut s = NoisySensor::new(9, sigma, sigma).unwrap();
    let x = JointState::zeros();
    let first: Vec<_> = (0..5).map(|k| s.measure(k, &x)).collect();
    let more = s.measure(5, &x);
    assert_ne!(more, first[0]);
    s.reset();
    let again: Vec<_> = (0..5).map(|k| s.measure(k, &x)).collect();
    assert_eq!(first, again);
    let mut other = NoisySensor::new(10, sigma, sigma).unwrap();
    assert_ne!(other.measure(0, &x), first[0]);
    assert!(NoisySensor::new(0, Vector::<2>::from_element(-1.0), sigma).is_err());
    assert!(NoisySensor::new(0, sigma, Vector::<2>::from_element(f64::NAN)).is_err());
}
