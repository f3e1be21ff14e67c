//! Tests of the trajectories: analytic derivatives against central differences.

use super::{ConstantReference, PaperTrajectory, StepReference, SumOfSines, Trajectory};
use crate::{SineSeries, SineTerm};
use core::f64::consts::FRAC_PI_2;
use proptest::prelude::*;
use tethys_core::Vector;

/// Central-difference check of q̇ and q̈ of joint `i` at `t`, tolerance relative to `scale`.
fn check_derivatives<const N: usize>(traj: &impl Trajectory<N>, t: f64, scale: f64) {
    let h = 1e-4;
    let (m, c, p) = (traj.sample(t - h), traj.sample(t), traj.sample(t + h));
    for i in 0..N {
        let fd = (p.q[i] - m.q[i]) / (2.0 * h);
        let fdd = (p.q[i] - 2.0 * c.q[i] + m.q[i]) / (h * h);
        let fd_of_qd = (p.qd[i] - m.qd[i]) / (2.0 * h);
        assert!(
            (fd - c.qd[i]).abs() < 1e-7 * scale,
            "q̇ at t = {t}: {fd} vs {}",
            c.qd[i]
        );
        assert!(
            (fdd - c.qdd[i]).abs() < 1e-5 * scale,
            "q̈ at t = {t}: {fdd} vs {}",
            c.qdd[i]
        );
        assert!((fd_of_qd - c.qdd[i]).abs() < 1e-7 * scale, "q̈ at t = {t}");
    }
}

#[test]
fn paper_trajectory_values_and_derivatives() {
    let r: tethys_core::Reference<2> = PaperTrajectory.sample(0.0);
    assert_eq!(r.q, Vector::<2>::zeros());
    assert_eq!(r.qd, Vector::<2>::from_element(0.5));
    assert_eq!(r.qdd, Vector::<2>::from_element(-0.0225));
    let t = 3.0_f64;
    let r: tethys_core::Reference<2> = PaperTrajectory.sample(t);
    let expected = (0.5 * t).sin() + (0.15 * t).cos() - 1.0;
    assert!((r.q[0] - expected).abs() < 1e-15);
    assert_eq!(r.q[0].to_bits(), r.q[1].to_bits());
    for k in 0..=40 {
        check_derivatives::<2>(&PaperTrajectory, 0.5 * f64::from(k), 1.0);
    }
}

#[test]
fn sum_of_sines_reproduces_the_paper_trajectory() {
    // sin(0.5t) + cos(0.15t) − 1 = −1 + sin(0.5t) + sin(0.15t + π/2).
    let series = SineSeries::new(
        -1.0,
        vec![
            SineTerm::new(1.0, 0.5, 0.0),
            SineTerm::new(1.0, 0.15, FRAC_PI_2),
        ],
    )
    .unwrap();
    let sum = SumOfSines::<2>::uniform(series);
    for k in 0..=40 {
        let t = 0.5 * f64::from(k);
        let (a, b): (tethys_core::Reference<2>, _) = (PaperTrajectory.sample(t), sum.sample(t));
        assert!((a.q - b.q).amax() < 1e-14);
        assert!((a.qd - b.qd).amax() < 1e-14);
        assert!((a.qdd - b.qdd).amax() < 1e-14);
    }
}

#[test]
fn constant_and_step_references_are_at_rest() {
    let c = ConstantReference(Vector::<2>::new(0.1, -0.2));
    let r = c.sample(5.0);
    assert_eq!(r.q, Vector::<2>::new(0.1, -0.2));
    assert_eq!(r.qd, Vector::<2>::zeros());
    assert_eq!(r.qdd, Vector::<2>::zeros());

    let s = StepReference::new(Vector::<1>::new(0.0), Vector::<1>::new(1.0), 2.0).unwrap();
    assert_eq!(s.sample(1.999).q[0], 0.0);
    assert_eq!(s.sample(2.0).q[0], 1.0);
    assert_eq!(s.sample(2.0).qd[0], 0.0);
    assert!(StepReference::new(Vector::<1>::new(0.0), Vector::<1>::new(1.0), f64::NAN).is_err());

    // Blanket impl for references.
    let by_ref: &dyn Trajectory<2> = &c;
    assert_eq!((&by_ref).sample(0.0).q, c.0);
}

#[test]
fn non_finite_series_parameters_are_rejected() {
    assert!(SineSeries::new(f64::NAN, vec![]).is_err());
    assert!(SineSeries::new(0.0, vec![SineTerm::new(1.0, f64::INFINITY, 0.0)]).is_err());
    assert!(SineSeries::constant(2.0).is_ok());
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    /// Law: the analytic derivatives of any sum of sines match central differences.
    #[test]
    fn sum_of_sines_derivatives_match_finite_differences(
        offset in -2.0..2.0f64,
        terms in prop::collection::vec((-2.0..2.0f64, 0.0..3.0f64, -3.2..3.2f64), 0..4),
        t in 0.0..20.0f64,
    ) {
        let terms: Vec<SineTerm> = terms.into_iter().map(|(a, w, p)| SineTerm::new(a, w, p)).collect();
        let series = SineSeries::new(offset, terms).unwrap();
        let traj = SumOfSines::<1>::new([series]);
        check_derivatives::<1>(&traj, t, 20.0);
    }
}
