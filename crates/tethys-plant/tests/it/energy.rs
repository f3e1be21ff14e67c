//! Energy balance along unactuated trajectories, with a classical RK4 written in the test.
//!
//! - The rigid arm in air conserves `E = ½ q̇ᵀ M q̇ + U` (point masses at the tips).
//! - The submerged arm without drag conserves `½ q̇ᵀ M q̇ + (1 − ρ_f/ρ_m) U`: buoyancy is a
//!   conservative, reduced gravity (NOTES 4).
//! - The submerged arm with drag and `g = 0` never gains kinetic energy: `dT/dt = −q̇ᵀ τ_D ≤ 0`
//!   (NOTES 6).
//!
//! Step and horizon: `h = 1e-4` s over 5 s (50 000 steps). The fastest motion has joint rates of a
//! few rad/s and `M⁻¹` is well conditioned, so RK4's local energy error, `O((ω h)⁵)` with
//! `ω h ≈ 1e-3`, is near 1e-15 per step and the drift is dominated by rounding, about
//! `√(steps) · ε ≈ 1e-13` relative. The bound `1e-9` leaves a wide margin over both and is still
//! seven orders of magnitude below what a sign error in `C` or `G` produces.

use tethys_core::Vector;
use tethys_plant::{Dynamics, TwoLinkArm, TwoLinkParams, UnderwaterTwoLink};

/// RK4 step, s.
const STEP: f64 = 1e-4;
/// Horizon, s.
const HORIZON: f64 = 5.0;
/// Allowed `max |E(t) − E(0)|`, relative to the energy scale of the motion.
const ENERGY_DRIFT_TOL: f64 = 1e-9;
/// Allowed per-step kinetic-energy increase with drag, relative to the current kinetic energy
/// (rounding in evaluating `½ q̇ᵀ M q̇` is a few ε).
const KINETIC_RISE_TOL: f64 = 1e-12;

/// One classical RK4 step of the unactuated dynamics `q̈ = M⁻¹ (−h(q, q̇))`.
fn rk4_step<D: Dynamics<2>>(
    d: &D,
    q: &Vector<2>,
    qd: &Vector<2>,
    h: f64,
) -> (Vector<2>, Vector<2>) {
    let zero = Vector::<2>::zeros();
    let acc = |q: &Vector<2>, qd: &Vector<2>| d.forward_dynamics(q, qd, &zero).unwrap();
    let (k1q, k1v) = (*qd, acc(q, qd));
    let (q2, v2) = (q + k1q * (h / 2.0), qd + k1v * (h / 2.0));
    let (k2q, k2v) = (v2, acc(&q2, &v2));
    let (q3, v3) = (q + k2q * (h / 2.0), qd + k2v * (h / 2.0));
    let (k3q, k3v) = (v3, acc(&q3, &v3));
    let (q4, v4) = (q + k3q * h, qd + k3v * h);
    let (k4q, k4v) = (v4, acc(&q4, &v4));
    (
        q + (k1q + k2q * 2.0 + k3q * 2.0 + k4q) * (h / 6.0),
        qd + (k1v + k2v * 2.0 + k3v * 2.0 + k4v) * (h / 6.0),
    )
}

fn kinetic<D: Dynamics<2>>(d: &D, q: &Vector<2>, qd: &Vector<2>) -> f64 {
    0.5 * qd.dot(&(d.mass_matrix(q) * qd))
}

/// `U = g (m1 y1 + m2 y2)`, point masses at the tips, angles from the horizontal.
fn potential(p: &TwoLinkParams, q: &Vector<2>) -> f64 {
    let y1 = p.l1 * q[0].sin();
    let y2 = y1 + p.l2 * (q[0] + q[1]).sin();
    p.g * (p.m1 * y1 + p.m2 * y2)
}

/// The largest `|E(t) − E(0)|` over the run, divided by the energy scale
/// `max(T(0), (m1 + m2) g L1 + m2 g L2)`.
fn max_relative_drift<D: Dynamics<2>>(
    d: &D,
    energy: impl Fn(&Vector<2>, &Vector<2>) -> f64,
    scale: f64,
    q0: Vector<2>,
    qd0: Vector<2>,
) -> f64 {
    let (mut q, mut qd) = (q0, qd0);
    let e0 = energy(&q, &qd);
    let steps = (HORIZON / STEP).round() as usize;
    let mut worst = 0.0f64;
    for _ in 0..steps {
        (q, qd) = rk4_step(d, &q, &qd, STEP);
        worst = worst.max((energy(&q, &qd) - e0).abs());
    }
    assert!(q.iter().chain(qd.iter()).all(|x| x.is_finite()));
    worst / scale
}

fn energy_scale(p: &TwoLinkParams, t0: f64) -> f64 {
    t0.max((p.m1 + p.m2) * p.g * p.l1 + p.m2 * p.g * p.l2)
}

#[test]
fn unactuated_arm_conserves_energy() {
    let arm = TwoLinkArm::paper();
    let p = *arm.params();
    let (q0, qd0) = (Vector::<2>::new(0.3, -0.7), Vector::<2>::new(0.8, -1.1));
    let scale = energy_scale(&p, kinetic(&arm, &q0, &qd0));
    let drift = max_relative_drift(
        &arm,
        |q, qd| kinetic(&arm, q, qd) + potential(&p, q),
        scale,
        q0,
        qd0,
    );
    println!("rigid arm: max relative energy drift {drift:e}");
    assert!(drift < ENERGY_DRIFT_TOL, "relative energy drift {drift:e}");
}

#[test]
fn submerged_arm_without_drag_conserves_reduced_energy() {
    let p = TwoLinkParams {
        drag_coeff: 0.0,
        ..TwoLinkParams::paper()
    };
    let arm = UnderwaterTwoLink::new(p).unwrap();
    let reduced = 1.0 - p.rho_fluid / p.rho_arm;
    let (q0, qd0) = (Vector::<2>::new(-1.0, 2.0), Vector::<2>::new(2.0, -3.0));
    let scale = energy_scale(&p, kinetic(&arm, &q0, &qd0));
    let drift = max_relative_drift(
        &arm,
        |q, qd| kinetic(&arm, q, qd) + reduced * potential(&p, q),
        scale,
        q0,
        qd0,
    );
    println!("submerged arm, no drag: max relative energy drift {drift:e}");
    assert!(drift < ENERGY_DRIFT_TOL, "relative energy drift {drift:e}");
}

#[test]
fn drag_never_increases_kinetic_energy() {
    let p = TwoLinkParams {
        g: 0.0,
        ..TwoLinkParams::paper()
    };
    let arm = UnderwaterTwoLink::new(p).unwrap();
    // A start where v_n changes sign along link 2, so the split of the drag integral is exercised.
    let (mut q, mut qd) = (Vector::<2>::new(0.2, 1.2), Vector::<2>::new(3.0, -4.5));
    let v_joint2 = p.l1 * qd[0] * q[1].cos();
    let v_tip = v_joint2 + (qd[0] + qd[1]) * p.l2;
    assert!(
        v_joint2 * v_tip < 0.0,
        "v_n = {v_joint2} at joint 2, {v_tip} at the tip"
    );
    let t0 = kinetic(&arm, &q, &qd);
    let mut t_prev = t0;
    let mut worst_rise = 0.0f64;
    let steps = (HORIZON / STEP).round() as usize;
    for k in 0..steps {
        (q, qd) = rk4_step(&arm, &q, &qd, STEP);
        let t = kinetic(&arm, &q, &qd);
        let rise = (t - t_prev) / t_prev;
        worst_rise = worst_rise.max(rise);
        assert!(
            rise <= KINETIC_RISE_TOL,
            "kinetic energy rose by {rise:e} (relative) at step {k}: {t_prev} -> {t}"
        );
        t_prev = t;
    }
    println!("drag, g = 0: T(0) = {t0}, T(5 s) = {t_prev}, worst relative rise {worst_rise:e}");
    // The drag does remove energy.
    assert!(t_prev < 0.5 * t0, "T(0) = {t0}, T(end) = {t_prev}");
}
