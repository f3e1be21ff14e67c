//! The matrices of the proof of Theorem 1: `Ω` and `Ψ` of (19), whose definiteness gives
//! `V̇1 < 0`, and `Q` of (22)–(23), with `V1 = ζ̄ᵀ Q ζ̄`.

use crate::bounds::{GainBounds, Gains};
use nalgebra::Matrix3;

/// The five distinct entries of `Ω`, exactly as printed after (19) (`Ω12 = 0`):
///
/// - `Ω11 = λ_m (αβ + α³ λ_M / 2)`
/// - `Ω13 = −α² λ_M²`
/// - `Ω22 = λ_m (α k2 + (5/2) α k1² λ_M) − (3/2) α k1 λ_M² δ`
/// - `Ω23 = −2 α k1 λ_M²`
/// - `Ω33 = (α/2) λ_m²`
///
/// `Ω` multiplies `1/‖s‖^{1/2}` in (19): `V̇1 ≤ −ζᵀΩζ/‖s‖^{1/2} − ζᵀΨζ`, `ζ = (‖s‖^{1/2}, ‖s‖, ‖v‖)`.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct OmegaEntries {
    /// `Ω11`.
    pub omega11: f64,
    /// `Ω13 = Ω31`.
    pub omega13: f64,
    /// `Ω22`.
    pub omega22: f64,
    /// `Ω23 = Ω32`.
    pub omega23: f64,
    /// `Ω33`.
    pub omega33: f64,
}

impl OmegaEntries {
    /// The entries for the given bounds and gains.
    #[must_use]
    pub fn new(bounds: &GainBounds, gains: &Gains) -> Self {
        let (lm, lmax, d) = (bounds.lambda_min(), bounds.lambda_max(), bounds.delta());
        let (a, b, k1, k2) = (gains.alpha(), gains.beta(), gains.k1(), gains.k2());
        // Factored forms, algebraically identical to the printed entries, with the differences
        // of products evaluated by `diff_of_products` so that nothing cancels catastrophically
        // near the thresholds (for example k1 λ_m ≈ 2 λ_M δ in ψ11 and ψ22).
        Self {
            omega11: lm * a * (b + a * a / 2.0 * lmax),
            omega13: -a * a * lmax * lmax,
            omega22: a * (lm * k2 + k1 * lmax * diff_of_products(2.5 * k1, lm, 1.5 * lmax, d)),
            omega23: -2.0 * a * k1 * lmax * lmax,
            omega33: a / 2.0 * lm * lm,
        }
    }

    /// The symmetric 3×3 matrix `Ω`.
    #[must_use]
    pub fn matrix(&self) -> Matrix3<f64> {
        Matrix3::new(
            self.omega11,
            0.0,
            self.omega13,
            0.0,
            self.omega22,
            self.omega23,
            self.omega13,
            self.omega23,
            self.omega33,
        )
    }
}

/// The five distinct entries of `Ψ`, exactly as printed after (19) (`ψ12 = 0`):
///
/// - `ψ11 = λ_m (k1 β + 2 α² k1 λ_M) − λ_M (2β + α² λ_M / 2) δ`
/// - `ψ13 = −(3/4) α λ_M² δ`
/// - `ψ22 = λ_m (k1 k2 + k1³ λ_M) − λ_M (k1² λ_M + 2 k2) δ`
/// - `ψ23 = −k1² λ_M² − (k1/2) λ_M² δ`
/// - `ψ33 = k1 λ_m²`
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct PsiEntries {
    /// `ψ11`.
    pub psi11: f64,
    /// `ψ13 = ψ31`.
    pub psi13: f64,
    /// `ψ22`.
    pub psi22: f64,
    /// `ψ23 = ψ32`.
    pub psi23: f64,
    /// `ψ33`.
    pub psi33: f64,
}

impl PsiEntries {
    /// The entries for the given bounds and gains.
    #[must_use]
    pub fn new(bounds: &GainBounds, gains: &Gains) -> Self {
        let (lm, lmax, d) = (bounds.lambda_min(), bounds.lambda_max(), bounds.delta());
        let (a, b, k1, k2) = (gains.alpha(), gains.beta(), gains.k1(), gains.k2());
        // Factored forms, algebraically identical to the printed entries (see `OmegaEntries::new`):
        // ψ11 = β (k1 λ_m − 2 λ_M δ) + α² λ_M (2 k1 λ_m − λ_M δ / 2),
        // ψ22 = k2 (k1 λ_m − 2 λ_M δ) + k1² λ_M (k1 λ_m − λ_M δ).
        let gap = diff_of_products(k1, lm, 2.0 * lmax, d);
        Self {
            psi11: b * gap + a * a * lmax * diff_of_products(2.0 * k1, lm, 0.5 * lmax, d),
            psi13: -0.75 * a * lmax * lmax * d,
            psi22: k2 * gap + k1 * k1 * lmax * diff_of_products(k1, lm, lmax, d),
            psi23: -k1 * lmax * lmax * (k1 + d / 2.0),
            psi33: k1 * lm * lm,
        }
    }

    /// The symmetric 3×3 matrix `Ψ`.
    #[must_use]
    pub fn matrix(&self) -> Matrix3<f64> {
        Matrix3::new(
            self.psi11, 0.0, self.psi13, 0.0, self.psi22, self.psi23, self.psi13, self.psi23,
            self.psi33,
        )
    }
}

/// `Q` of (22)–(23) for one joint whose gain-matrix entry is `P_jj = p`:
///
/// ```text
/// ⎡ 2β + α²λ_M/2    α k1 λ_M/2     −α p/2  ⎤
/// ⎢ α k1 λ_M/2      k2 + k1²λ_M/2  −k1 p/2 ⎥
/// ⎣ −α p/2          −k1 p/2         p      ⎦
/// ```
///
/// `P` is diagonal, so the `3n × 3n` matrix of (22) decouples into one such block per joint, acting
/// on `(s_j/‖s‖^{1/2}, s_j, v_j)`, and `V1 = Σ_j ζ̄_jᵀ Q(P_jj) ζ̄_j`. Its entries are affine in `p`.
#[must_use]
pub fn q_matrix(bounds: &GainBounds, gains: &Gains, p: f64) -> Matrix3<f64> {
    let lmax = bounds.lambda_max();
    let (a, b, k1, k2) = (gains.alpha(), gains.beta(), gains.k1(), gains.k2());
    let q11 = 2.0 * b + a * a / 2.0 * lmax;
    let q12 = a / 2.0 * k1 * lmax;
    let q22 = k2 + k1 * k1 / 2.0 * lmax;
    Matrix3::new(
        q11,
        q12,
        -a * p / 2.0,
        q12,
        q22,
        -k1 * p / 2.0,
        -a * p / 2.0,
        -k1 * p / 2.0,
        p,
    )
}

/// `a b − c d` with an error of at most 1.5 ulps (Kahan's algorithm with fused multiply-adds), so
/// that it stays accurate when the two products nearly cancel.
#[must_use]
pub(crate) fn diff_of_products(a: f64, b: f64, c: f64, d: f64) -> f64 {
    let cd = c * d;
    let err = (-c).mul_add(d, cd);
    a.mul_add(b, -cd) + err
}

/// The rows of a 3×3 matrix, for serialisation.
#[must_use]
pub fn rows(m: &Matrix3<f64>) -> [[f64; 3]; 3] {
    [
        [m[(0, 0)], m[(0, 1)], m[(0, 2)]],
        [m[(1, 0)], m[(1, 1)], m[(1, 2)]],
        [m[(2, 0)], m[(2, 1)], m[(2, 2)]],
    ]
}

#[cfg(test)]
mod tests;
