//! Positive definiteness of symmetric 3×3 matrices, decided robustly (NOTES 19).
//!
//! The matrices of the certificate are badly scaled: with `k2 ≈ 1e25` next to `Ω33 ≈ 0.5`, the
//! absolute error of an f64 eigensolver, about `1e-16 · ‖A‖`, swamps the smallest eigenvalue. So
//! the verdict is taken on the diagonally scaled matrix `H = D^{-1/2} A D^{-1/2}`, `D = diag(A)`,
//! which has a unit diagonal and is congruent to `A` (same inertia, Sylvester's law):
//!
//! 1. `A` must have a positive diagonal (otherwise it is not positive definite, and `D^{-1/2}` is
//!    not defined);
//! 2. `H`'s leading principal minors `1`, `1 − h12²` and `det H` must be positive
//!    (Sylvester's criterion). They are computed with absolute error of a few ulps of 1, so the
//!    verdict is right unless `det H` is within about `1e-15` of zero, where the f64 rounding
//!    of `A`'s own entries already decides it.
//!
//! The smallest eigenvalue of `A` itself, which the rates (25) need, is then computed as
//! `1 / λ_max(A⁻¹)` with `A⁻¹ = D^{-1/2} H⁻¹ D^{-1/2}`: the largest eigenvalue of a matrix has a
//! small relative error, so `λ_min(A)` has one too whenever `H` is well conditioned.

use nalgebra::Matrix3;
use tethys_core::math::sqrt;

/// The definiteness verdict on a symmetric 3×3 matrix `A`, with the numbers behind it.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct Definiteness {
    /// All diagonal entries of `A` are positive.
    pub positive_diagonal: bool,
    /// The leading principal minors `(1, 1 − h12², det H)` of the scaled matrix
    /// `H = D^{-1/2} A D^{-1/2}`; `None` without a positive diagonal.
    pub scaled_minors: Option<[f64; 3]>,
    /// The smallest eigenvalue of `H` (NOTES 19): positive iff `A > 0`, and of order 1 unless `A`
    /// is nearly singular after scaling; `None` without a positive diagonal.
    pub scaled_min_eig: Option<f64>,
    /// The smallest eigenvalue of `A`, accurate in relative terms (`1/λ_max(A⁻¹)`), when `A > 0`;
    /// `None` otherwise.
    pub min_eig: Option<f64>,
    /// The smallest eigenvalue of `A` from nalgebra's `SymmetricEigen` on `A` as it stands. Not
    /// robust: on badly scaled matrices its absolute error `≈ 1e-16 ‖A‖` can flip its sign.
    pub raw_min_eig: f64,
    /// The largest eigenvalue of `A` (from `SymmetricEigen`; accurate in relative terms).
    pub max_eig: f64,
    /// The verdict: positive diagonal and positive scaled minors, and [`decided`](Self::decided).
    pub positive_definite: bool,
    /// The numbers behind the verdict are trustworthy: none is `NaN`, and when the scaled minors
    /// are positive, `min_eig` is a positive normal number. Otherwise (an entry so small or so
    /// large that `λ_min(A)` underflows or is `NaN`) the verdict cannot be decided and
    /// `positive_definite` is `false`.
    pub decided: bool,
}

/// Decides whether the symmetric matrix `a` is positive definite, robustly (see the module docs).
/// Only the lower triangle and the diagonal of `a` are read for the scaled test; `a` is assumed
/// symmetric and finite.
///
/// ```
/// use nalgebra::Matrix3;
/// use tethys_gains::check_positive_definite;
/// let a = Matrix3::new(4e24, 0.0, -1e6, 0.0, 1.0, 1e-7, -1e6, 1e-7, 1e-12);
/// let d = check_positive_definite(&a);
/// assert!(d.positive_definite);
/// assert!(!check_positive_definite(&Matrix3::zeros()).positive_definite);
/// ```
#[must_use]
pub fn check_positive_definite(a: &Matrix3<f64>) -> Definiteness {
    let raw = a.symmetric_eigenvalues();
    let raw_min_eig = raw.min();
    let max_eig = raw.max();
    let diag = [a[(0, 0)], a[(1, 1)], a[(2, 2)]];
    let positive_diagonal = diag.iter().all(|&x| x > 0.0 && x.is_finite());
    if !positive_diagonal {
        return Definiteness {
            positive_diagonal,
            scaled_minors: None,
            scaled_min_eig: None,
            min_eig: None,
            raw_min_eig,
            max_eig,
            positive_definite: false,
            decided: !(raw_min_eig.is_nan() || max_eig.is_nan()),
        };
    }
    let sq = [sqrt(diag[0]), sqrt(diag[1]), sqrt(diag[2])];
    // Divide twice rather than by the product, which could overflow.
    let h12 = a[(1, 0)] / sq[1] / sq[0];
    let h13 = a[(2, 0)] / sq[2] / sq[0];
    let h23 = a[(2, 1)] / sq[2] / sq[1];
    let h = Matrix3::new(1.0, h12, h13, h12, 1.0, h23, h13, h23, 1.0);
    // 1 − x² as (1 − x)(1 + x), accurate near |x| = 1.
    let one_minus_sq = |x: f64| (1.0 - x) * (1.0 + x);
    let m2 = one_minus_sq(h12);
    // det H = (1 − h12²)(1 − h23²) − (h13 − h12 h23)².
    let c = h13 - h12 * h23;
    let m3 = m2 * one_minus_sq(h23) - c * c;
    let scaled_min_eig = h.symmetric_eigenvalues().min();
    let minors_positive = m2 > 0.0 && m3 > 0.0;
    let min_eig = minors_positive.then(|| {
        // H⁻¹ = adj(H) / det H, then A⁻¹ = D^{-1/2} H⁻¹ D^{-1/2}.
        let adj = Matrix3::new(
            one_minus_sq(h23),
            h13 * h23 - h12,
            h12 * h23 - h13,
            h13 * h23 - h12,
            one_minus_sq(h13),
            h12 * h13 - h23,
            h12 * h23 - h13,
            h12 * h13 - h23,
            m2,
        );
        let inv = Matrix3::from_fn(|i, j| adj[(i, j)] / m3 / sq[i] / sq[j]);
        1.0 / inv.symmetric_eigenvalues().max()
    });
    let decided = ![m2, m3, scaled_min_eig, raw_min_eig, max_eig]
        .iter()
        .any(|x| x.is_nan())
        && min_eig.is_none_or(|e| e.is_normal() && e > 0.0);
    let positive_definite = minors_positive && decided;
    let min_eig = min_eig.filter(|_| decided);
    Definiteness {
        positive_diagonal,
        scaled_minors: Some([1.0, m2, m3]),
        scaled_min_eig: Some(scaled_min_eig),
        min_eig,
        raw_min_eig,
        max_eig,
        positive_definite,
        decided,
    }
}

#[cfg(test)]
mod tests;
