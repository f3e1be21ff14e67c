//! Tests of [`SimConfig`](super::SimConfig).

use super::SimConfig;
use crate::SimError;

#[test]
fn paper_horizon_gives_2000_samples() {
    let c = SimConfig::new(20.0, 0.01, 10).unwrap();
    assert_eq!(c.n_samples(), 2000);
    assert_eq!(c.h().to_bits(), (0.01_f64 / 10.0).to_bits());
    assert_eq!(c.record_every(), 1);
    assert_eq!(c.divergence_limit(), SimConfig::DEFAULT_DIVERGENCE_LIMIT);
    assert_eq!(c.sample_time(1999).to_bits(), (1999.0_f64 * 0.01).to_bits());
}

#[test]
fn n_samples_rounds_the_ratio() {
    // 0.3 / 0.1 = 2.9999999999999996 in f64: rounding, not truncation, gives 3.
    assert_eq!(SimConfig::new(0.3, 0.1, 1).unwrap().n_samples(), 3);
    assert_eq!(SimConfig::new(0.1, 0.1, 1).unwrap().n_samples(), 1);
    assert_eq!(SimConfig::new(1.04, 0.1, 1).unwrap().n_samples(), 10);
}

#[test]
fn invalid_settings_are_rejected_with_their_name() {
    let name = |r: Result<SimConfig, SimError>| match r {
        Err(SimError::InvalidParameter { name, .. }) => name,
        other => panic!("expected an invalid parameter, got {other:?}"),
    };
    assert_eq!(name(SimConfig::new(1.0, 0.0, 1)), "ts");
    assert_eq!(name(SimConfig::new(1.0, -0.1, 1)), "ts");
    assert_eq!(name(SimConfig::new(1.0, f64::NAN, 1)), "ts");
    assert_eq!(name(SimConfig::new(1.0, f64::INFINITY, 1)), "ts");
    assert_eq!(name(SimConfig::new(0.001, 0.01, 1)), "t_end");
    assert_eq!(name(SimConfig::new(f64::INFINITY, 0.01, 1)), "t_end");
    assert_eq!(name(SimConfig::new(f64::NAN, 0.01, 1)), "t_end");
    assert_eq!(name(SimConfig::new(1e300, 1e-10, 1)), "t_end");
    assert_eq!(name(SimConfig::new(1.0, 0.01, 0)), "substeps");
    let c = SimConfig::new(1.0, 0.01, 1).unwrap();
    assert_eq!(name(c.with_record_every(0)), "record_every");
    assert_eq!(name(c.with_divergence_limit(0.0)), "divergence_limit");
    assert_eq!(name(c.with_divergence_limit(f64::NAN)), "divergence_limit");
    assert!(c.with_divergence_limit(f64::INFINITY).is_ok());
    assert_eq!(c.with_record_every(7).unwrap().record_every(), 7);
}
