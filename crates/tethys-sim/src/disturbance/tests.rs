//! Tests of the disturbances.

use super::{
    BandLimitedNoise, ConstantDisturbance, Disturbance, NoDisturbance, PaperDisturbance,
    SinusoidalDisturbance,
};
use crate::{SimError, SineSeries, SineTerm};
use tethys_core::{JointState, Vector};

#[test]
fn simple_disturbances() {
    let x = JointState::<2>::zeros();
    assert_eq!(NoDisturbance.torque(3.0, &x), Vector::<2>::zeros());
    let t = 1.3_f64;
    let p = PaperDisturbance.torque(t, &x);
    assert!((p[0] - (0.5 + 1.5 * t.sin())).abs() < 1e-15);
    assert_eq!(p[0].to_bits(), p[1].to_bits());
    let c = ConstantDisturbance(Vector::<2>::new(1.0, -2.0));
    assert_eq!(c.torque(9.0, &x), Vector::<2>::new(1.0, -2.0));
    let s = SinusoidalDisturbance::<2>::new([
        SineSeries::new(0.5, vec![SineTerm::new(1.5, 1.0, 0.0)]).unwrap(),
        SineSeries::constant(-1.0).unwrap(),
    ]);
    let v = s.torque(t, &x);
    assert!((v[0] - p[0]).abs() < 1e-15);
    assert_eq!(v[1], -1.0);
    let by_ref: &dyn Disturbance<2> = &c;
    assert_eq!((&by_ref).torque(0.0, &x), c.0);
}

#[test]
fn band_limited_noise_has_the_requested_rms_and_band() {
    let rms = Vector::<2>::new(0.3, 1.2);
    let cutoff = 10.0;
    let k = 32;
    let noise = BandLimitedNoise::new(11, rms, cutoff, k).unwrap();
    for (series, r) in noise.joints().iter().zip(rms.iter()) {
        assert_eq!(series.terms().len(), k);
        let mean_square: f64 = series
            .terms()
            .iter()
            .map(|t| t.amplitude * t.amplitude / 2.0)
            .sum();
        assert!((mean_square - r * r).abs() < 1e-12 * r * r);
        for term in series.terms() {
            assert!(term.omega >= 0.0 && term.omega < cutoff);
            assert!(term.phase >= 0.0 && term.phase < core::f64::consts::TAU);
        }
    }
    // The time average over a long horizon approaches the requested RMS.
    let x = JointState::zeros();
    let (dt, n) = (0.05, 80_000);
    let mut sum_sq = Vector::<2>::zeros();
    let mut sum = Vector::<2>::zeros();
    for i in 0..n {
        let tau = noise.torque(f64::from(i) * dt, &x);
        sum += tau;
        sum_sq += tau.component_mul(&tau);
    }
    let n = f64::from(n);
    for j in 0..2 {
        let measured = (sum_sq[j] / n).sqrt();
        assert!(
            (measured / rms[j] - 1.0).abs() < 0.1,
            "joint {j}: rms {measured}"
        );
        assert!(
            (sum[j] / n).abs() < 0.1 * rms[j],
            "joint {j}: mean {}",
            sum[j] / n
        );
    }
}

#[test]
fn band_limited_noise_is_deterministic_and_seed_dependent() {
    let rms = Vector::<2>::new(0.3, 0.3);
    let a = BandLimitedNoise::new(5, rms, 20.0, 8).unwrap();
    let b = BandLimitedNoise::new(5, rms, 20.0, 8).unwrap();
    let c = BandLimitedNoise::new(6, rms, 20.0, 8).unwrap();
    assert_eq!(a, b);
    assert_eq!(a.seed(), 5);
    assert_ne!(a, c);
    let x = JointState::zeros();
    assert_eq!(
        a.torque(0.7, &x)[0].to_bits(),
        b.torque(0.7, &x)[0].to_bits()
    );
    // The two joints get different draws.
    assert_ne!(a.joints()[0], a.joints()[1]);
}

#[test]
fn band_limited_noise_rejects_bad_parameters() {
    let bad = |r: Result<BandLimitedNoise<1>, SimError>| match r {
        Err(SimError::InvalidParameter { name, .. }) => name,
        other => panic!("{other:?}"),
    };
    let one = Vector::<1>::new(1.0);
    assert_eq!(
        bad(BandLimitedNoise::new(0, Vector::<1>::new(-1.0), 1.0, 4)),
        "rms"
    );
    assert_eq!(bad(BandLimitedNoise::new(0, one, 0.0, 4)), "omega_cutoff");
    assert_eq!(
        bad(BandLimitedNoise::new(0, one, f64::NAN, 4)),
        "omega_cutoff"
    );
    assert_eq!(bad(BandLimitedNoise::new(0, one, 1.0, 0)), "components");
    assert_eq!(bad(BandLimitedNoise::new(0, one, 1.0, 5000)), "components");
}
