//! Test-only support: proptest ranges and strategies, independent reference formulas (point-mass
//! energies, virtual-work drag by Gauss–Legendre quadrature) and the generic law checks shared by
//! both arm types.

use crate::{Dynamics, TwoLinkParams};
use core::f64::consts::PI;
use proptest::prelude::*;
use proptest::test_runner::TestCaseError;
use tethys_core::{Matrix, Vector};

/// Proptest cases per property (the machine is shared). The `PROPTEST_CASES` environment variable,
/// when set, overrides it.
pub(crate) const CASES: u32 = 128;
/// Joint angles are drawn from `[−Q_MAX, Q_MAX]`, rad.
pub(crate) const Q_MAX: f64 = PI;
/// Joint rates are drawn from `[−QD_MAX, QD_MAX]`, rad/s.
pub(crate) const QD_MAX: f64 = 5.0;
/// Joint torques are drawn from `[−TAU_MAX, TAU_MAX]`, N·m.
pub(crate) const TAU_MAX: f64 = 200.0;
/// Step of the central finite differences (`O(h²)` truncation, `O(ε/h)` rounding).
pub(crate) const FD_STEP: f64 = 1e-5;

pub(crate) fn config() -> ProptestConfig {
    let cases = std::env::var("PROPTEST_CASES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(CASES);
    ProptestConfig::with_cases(cases)
}

pub(crate) fn angles() -> impl Strategy<Value = Vector<2>> {
    (-Q_MAX..=Q_MAX, -Q_MAX..=Q_MAX).prop_map(|(a, b)| Vector::<2>::new(a, b))
}

pub(crate) fn rates() -> impl Strategy<Value = Vector<2>> {
    (-QD_MAX..=QD_MAX, -QD_MAX..=QD_MAX).prop_map(|(a, b)| Vector::<2>::new(a, b))
}

pub(crate) fn torques() -> impl Strategy<Value = Vector<2>> {
    (-TAU_MAX..=TAU_MAX, -TAU_MAX..=TAU_MAX).prop_map(|(a, b)| Vector::<2>::new(a, b))
}

/// `|a − b| ≤ tol · (1 + |b|)`, element-wise, as a proptest failure with context.
pub(crate) fn close<const R: usize, const C: usize>(
    a: &nalgebra::SMatrix<f64, R, C>,
    b: &nalgebra::SMatrix<f64, R, C>,
    tol: f64,
    what: &str,
) -> Result<(), TestCaseError> {
    for (x, y) in a.iter().zip(b.iter()) {
        let within = (x - y).abs() <= tol * (1.0 + y.abs());
        if !within {
            return Err(TestCaseError::fail(format!(
                "{what}: {a} differs from {b} (tol {tol:e})"
            )));
        }
    }
    Ok(())
}

/// The potential energy of the point masses at the link tips, angles from the horizontal,
/// gravity along −y: `U = m1 g y1 + m2 g y2`.
pub(crate) fn potential_energy(p: &TwoLinkParams, q: &Vector<2>) -> f64 {
    let y1 = p.l1 * q[0].sin();
    let y2 = y1 + p.l2 * (q[0] + q[1]).sin();
    p.g * (p.m1 * y1 + p.m2 * y2)
}

/// The kinetic energy of the point masses at the link tips, from their Cartesian velocities.
pub(crate) fn point_mass_kinetic_energy(p: &TwoLinkParams, q: &Vector<2>, qd: &Vector<2>) -> f64 {
    let (a1, a12) = (q[0], q[0] + q[1]);
    let v1 = [-p.l1 * a1.sin() * qd[0], p.l1 * a1.cos() * qd[0]];
    let w = qd[0] + qd[1];
    let v2 = [v1[0] - p.l2 * a12.sin() * w, v1[1] + p.l2 * a12.cos() * w];
    0.5 * p.m1 * (v1[0] * v1[0] + v1[1] * v1[1]) + 0.5 * p.m2 * (v2[0] * v2[0] + v2[1] * v2[1])
}

/// `Ṁ = Σ ∂M/∂q_i q̇_i`, by a central difference along `q̇`.
pub(crate) fn mass_matrix_rate<D: Dynamics<2>>(d: &D, q: &Vector<2>, qd: &Vector<2>) -> Matrix<2> {
    let n = qd.norm();
    if n == 0.0 {
        return Matrix::<2>::zeros();
    }
    let dir = qd / n;
    (d.mass_matrix(&(q + dir * FD_STEP)) - d.mass_matrix(&(q - dir * FD_STEP)))
        * (n / (2.0 * FD_STEP))
}

/// `∂f/∂q` of a scalar function, by central differences.
pub(crate) fn gradient(f: impl Fn(&Vector<2>) -> f64, q: &Vector<2>) -> Vector<2> {
    let mut g = Vector::<2>::zeros();
    for i in 0..2 {
        let mut e = Vector::<2>::zeros();
        e[i] = FD_STEP;
        g[i] = (f(&(q + e)) - f(&(q - e))) / (2.0 * FD_STEP);
    }
    g
}

/// 5-point Gauss–Legendre nodes on `[−1, 1]` and their weights (exact to degree 9).
const GAUSS_5: [(f64, f64); 5] = [
    (0.0, 128.0 / 225.0),
    (-0.538_469_310_105_683_1, 0.478_628_670_499_366_5),
    (0.538_469_310_105_683_1, 0.478_628_670_499_366_5),
    (-0.906_179_845_938_664, 0.236_926_885_056_189_1),
    (0.906_179_845_938_664, 0.236_926_885_056_189_1),
];
/// Panels per piece of the composite quadrature.
const PANELS: usize = 64;

/// `∫_{x0}^{x1} f` by composite 5-point Gauss–Legendre on `PANELS` panels.
fn gauss(f: &impl Fn(f64) -> f64, x0: f64, x1: f64) -> f64 {
    let h = (x1 - x0) / PANELS as f64;
    (0..PANELS)
        .map(|k| {
            let mid = x0 + (k as f64 + 0.5) * h;
            GAUSS_5
                .iter()
                .map(|(t, w)| w * f(mid + 0.5 * h * t))
                .sum::<f64>()
                * 0.5
                * h
        })
        .sum()
}

/// The drag torque by the principle of virtual work, in world coordinates, by quadrature:
/// `τ_Dj = ∫ ½ ρ_f C_D D v_n |v_n| n · ∂p/∂q_j dx` over both links, where `p(x)` is the point of
/// the link, `n` its unit normal and `v_n = ṗ · n`. The drag force `−½ ρ_f C_D D v_n|v_n| n` does
/// virtual work `−τ_D · δq`, so `τ_D` sits on the left of eq. (1).
///
/// Each link is split where `v_n` changes sign (`v_n` is affine along a link).
pub(crate) fn drag_by_quadrature(p: &TwoLinkParams, q: &Vector<2>, qd: &Vector<2>) -> Vector<2> {
    let (a1, a12) = (q[0], q[0] + q[1]);
    let n1 = [-a1.sin(), a1.cos()];
    let n2 = [-a12.sin(), a12.cos()];
    let dot = |u: [f64; 2], v: [f64; 2]| u[0] * v[0] + u[1] * v[1];
    let kd1 = 0.5 * p.rho_fluid * p.drag_coeff * p.d1;
    let kd2 = 0.5 * p.rho_fluid * p.drag_coeff * p.d2;

    // Link 1: p = x e1, ṗ = q̇1 x n1, ∂p/∂q1 = x n1, ∂p/∂q2 = 0.
    let vn1 = |x: f64| qd[0] * x * dot(n1, n1);
    let link1 = |x: f64| {
        let v = vn1(x);
        kd1 * v * v.abs() * x * dot(n1, n1)
    };
    // Link 2: p = L1 e1 + x e2, ṗ = q̇1 L1 n1 + (q̇1 + q̇2) x n2,
    // ∂p/∂q1 = L1 n1 + x n2, ∂p/∂q2 = x n2.
    let vn2 = |x: f64| {
        let pd = [
            qd[0] * p.l1 * n1[0] + (qd[0] + qd[1]) * x * n2[0],
            qd[0] * p.l1 * n1[1] + (qd[0] + qd[1]) * x * n2[1],
        ];
        dot(pd, n2)
    };
    let link2_j1 = |x: f64| {
        let v = vn2(x);
        let dp = [p.l1 * n1[0] + x * n2[0], p.l1 * n1[1] + x * n2[1]];
        kd2 * v * v.abs() * dot(n2, dp)
    };
    let link2_j2 = |x: f64| {
        let v = vn2(x);
        kd2 * v * v.abs() * x * dot(n2, n2)
    };

    let split = |vn: &dyn Fn(f64) -> f64, len: f64| -> Vec<(f64, f64)> {
        let (v0, v1) = (vn(0.0), vn(len));
        if v0 * v1 < 0.0 {
            let root = len * v0 / (v0 - v1);
            vec![(0.0, root), (root, len)]
        } else {
            vec![(0.0, len)]
        }
    };
    let mut tau = Vector::<2>::zeros();
    for (x0, x1) in split(&vn1, p.l1) {
        tau[0] += gauss(&link1, x0, x1);
    }
    for (x0, x1) in split(&vn2, p.l2) {
        tau[0] += gauss(&link2_j1, x0, x1);
        tau[1] += gauss(&link2_j2, x0, x1);
    }
    tau
}

/// `M(q)` is symmetric positive definite: Cholesky succeeds and both eigenvalues are positive.
pub(crate) fn check_mass_matrix_spd<D: Dynamics<2>>(
    d: &D,
    q: &Vector<2>,
) -> Result<(), TestCaseError> {
    let m = d.mass_matrix(q);
    prop_assert!((m[(0, 1)] - m[(1, 0)]).abs() <= 1e-14 * m.amax(), "M = {m}");
    prop_assert!(m.cholesky().is_some(), "Cholesky failed for M = {m}");
    let eig = m.symmetric_eigenvalues();
    prop_assert!(eig.iter().all(|&l| l > 0.0), "eigenvalues {eig} of M = {m}");
    Ok(())
}

/// `ξᵀ (Ṁ − 2C) ξ = 0`, with `Ṁ` by finite differences along `q̇`.
pub(crate) fn check_skew_symmetry<D: Dynamics<2>>(
    d: &D,
    q: &Vector<2>,
    qd: &Vector<2>,
    xi: &Vector<2>,
) -> Result<(), TestCaseError> {
    let mdot = mass_matrix_rate(d, q, qd);
    let n = mdot - 2.0 * d.coriolis_matrix(q, qd);
    let form = xi.dot(&(n * xi));
    let scale = d.mass_matrix(q).amax() * (1.0 + qd.norm()) * xi.norm_squared();
    prop_assert!(
        form.abs() <= 1e-7 * scale + 1e-12,
        "ξᵀ(Ṁ − 2C)ξ = {form} (scale {scale}), Ṁ − 2C = {n}"
    );
    Ok(())
}

/// The trait-default combination `(M, C q̇ + G + τ_w)` built from the required methods.
pub(crate) fn default_mass_and_bias<D: Dynamics<2>>(
    d: &D,
    q: &Vector<2>,
    qd: &Vector<2>,
) -> (Matrix<2>, Vector<2>) {
    (
        d.mass_matrix(q),
        d.coriolis_matrix(q, qd) * qd + d.gravity(q) + d.hydrodynamics(q, qd),
    )
}

/// The overridden `mass_and_bias`, `bias` and `forward_dynamics` agree with the straightforward
/// trait defaults (Cholesky solve), and `inverse_dynamics` undoes `forward_dynamics`.
pub(crate) fn check_fast_paths<D: Dynamics<2>>(
    d: &D,
    q: &Vector<2>,
    qd: &Vector<2>,
    tau: &Vector<2>,
) -> Result<(), TestCaseError> {
    let (m0, h0) = default_mass_and_bias(d, q, qd);
    let (m, h) = d.mass_and_bias(q, qd);
    close(&m, &m0, 1e-12, "mass_and_bias M")?;
    close(&h, &h0, 1e-12, "mass_and_bias h")?;
    close(&d.bias(q, qd), &h0, 1e-12, "bias")?;

    let qdd0 = m0.cholesky().unwrap().solve(&(tau - h0));
    let qdd = d.forward_dynamics(q, qd, tau).unwrap();
    close(&qdd, &qdd0, 1e-11, "forward_dynamics vs Cholesky")?;

    let back = d.inverse_dynamics(q, qd, &qdd);
    let scale = tau.norm() + h0.norm() + m0.amax() * qdd.norm();
    prop_assert!(
        (back - tau).norm() <= 1e-13 * scale,
        "inverse(forward(τ)) = {back}, τ = {tau}"
    );
    Ok(())
}
