//! Property 3: numerical robustness of the definiteness verdict (NOTES 19).
//!
//! On badly scaled matrices (diagonal entries spread over up to 240 binary orders of magnitude)
//! the verdict of [`check_positive_definite`] must agree with the exact signs of the leading
//! principal minors, computed with exact floating-point expansions on the very f64 matrix. The
//! paper-scale example `λ_m = 1, λ_M = 1000, δ = 1, α = 1, β = 4.04e12, k1 = 1e5, k2 = 1.616e25`
//! is pinned, together with what nalgebra's raw `SymmetricEigen` says about it.

use crate::common::{
    self, Exact, decades, exact_minors, exact_minors_arrow, exact_omega, exact_pd,
};
use nalgebra::{Matrix3, SymmetricEigen};
use proptest::prelude::*;
use tethys_gains::{GainBounds, Gains, OmegaEntries, check, check_positive_definite, rows};

fn config() -> ProptestConfig {
    ProptestConfig {
        cases: common::cases(256),
        failure_persistence: None,
        ..ProptestConfig::default()
    }
}

/// A symmetric matrix `A = S H S` with `S = diag(2^e_i · m_i)` and a unit-diagonal `H` whose
/// determinant is `±t`, rounded to f64 entry by entry (so `A` is an arbitrary f64 matrix; its
/// exact minors are computed afterwards, on the rounded entries).
fn scaled_matrix() -> impl Strategy<Value = Matrix3<f64>> {
    (
        prop::array::uniform3(-80i32..=80),
        prop::array::uniform3(1.0..2.0f64),
        -0.95..0.95f64,
        -0.95..0.95f64,
        prop_oneof![Just(0.0), -0.5..0.5f64],
        prop_oneof![decades(-10.0, -1.0), decades(-10.0, -1.0).prop_map(|t| -t)],
        any::<bool>(),
    )
        .prop_filter_map(
            "no unit-diagonal matrix with this determinant",
            |(exps, mant, h13, sign23, h12, t, swap)| {
                // det H = (1 − h12²)(1 − h23²) − (h13 − h12 h23)² = t; solve for h23 by a scan is
                // overkill: take h12 = 0 or small and solve the quadratic in h23 numerically.
                let f = |h23: f64| {
                    (1.0 - h12 * h12) * (1.0 - h23 * h23) - (h13 - h12 * h23).powi(2) - t
                };
                // Bisection on [0, 1) or (−1, 0] depending on the sign choice.
                let (mut lo, mut hi) = if sign23 >= 0.0 {
                    (0.0, 1.0)
                } else {
                    (-1.0, 0.0)
                };
                let (flo, fhi) = (f(lo), f(hi));
                if flo.signum() == fhi.signum() {
                    return None;
                }
                for _ in 0..200 {
                    let mid = 0.5 * (lo + hi);
                    if f(mid).signum() == flo.signum() {
                        lo = mid;
                    } else {
                        hi = mid;
                    }
                }
                let h23 = 0.5 * (lo + hi);
                let s = [
                    mant[0] * 2f64.powi(exps[0]),
                    mant[1] * 2f64.powi(exps[1]),
                    mant[2] * 2f64.powi(exps[2]),
                ];
                let mut h = Matrix3::new(1.0, h12, h13, h12, 1.0, h23, h13, h23, 1.0);
                if swap {
                    h.swap_rows(0, 2);
                    h.swap_columns(0, 2);
                }
                Some(Matrix3::from_fn(|i, j| h[(i, j)] * s[i] * s[j]))
            },
        )
}

proptest! {
    #![proptest_config(config())]

    /// The robust verdict agrees with the exact minors on badly scaled matrices whose scaled
    /// determinant is at least 1e-10 away from 0 (before rounding the entries).
    #[test]
    fn verdict_agrees_with_exact_minors(a in scaled_matrix()) {
        let exact = exact_pd(exact_minors(&rows(&a)));
        let d = check_positive_definite(&a);
        prop_assert_eq!(d.positive_definite, exact, "matrix {:?}, verdict {:?}", a, d);
        // The scaled smallest eigenvalue has the same sign as the verdict.
        prop_assert_eq!(d.scaled_min_eig.unwrap() > 0.0, exact);
        if exact {
            // λ_min(A) from the inverse is accurate: A − λ_min I is singular to working accuracy,
            // and λ_min ≤ every diagonal entry.
            let m = d.min_eig.unwrap();
            prop_assert!(m > 0.0);
            prop_assert!(m <= a[(0, 0)].min(a[(1, 1)]).min(a[(2, 2)]) * (1.0 + 1e-12));
        }
    }
}

fn paper_example() -> (GainBounds, Gains) {
    (
        GainBounds::new(1.0, 1000.0, 1.0).unwrap(),
        Gains::new(1.0, 4.04e12, 1e5, 1.616e25).unwrap(),
    )
}

/// The badly scaled example: Ω is positive definite (exactly), the robust verdict says so, and
/// λ_min(Ω) ≈ 0.25 (Schur complement 0.5 − 1e12/4.04e12 − 4e22/1.616e25).
#[test]
fn badly_scaled_example_is_positive_definite() {
    let (bounds, gains) = paper_example();
    let [o11, o13, o22, o23, o33] = exact_omega(1.0, 1000.0, 1.0, 1.0, 4.04e12, 1e5, 1.616e25);
    assert!(exact_pd(exact_minors_arrow(&o11, &o13, &o22, &o23, &o33)));
    let omega = OmegaEntries::new(&bounds, &gains).matrix();
    assert!(exact_pd(exact_minors(&rows(&omega))));
    let d = check_positive_definite(&omega);
    assert!(d.positive_definite);
    let m = d.min_eig.unwrap();
    assert!((m - 0.25).abs() < 0.01, "lambda_min(Omega) = {m}");
    // The scaled matrix is well conditioned: its smallest eigenvalue is of order 1.
    assert!(d.scaled_min_eig.unwrap() > 0.2);
    let report = check(&bounds, &gains).unwrap();
    assert!(report.omega_pd && report.holds_10);
}

/// What raw f64 eigenvalues say about the same Ω. The absolute error of a backward-stable
/// symmetric eigensolver is about `ε‖Ω‖ ≈ 2.2e-16 · 1.6e25 ≈ 3.6e9`, far above the true
/// `λ_min ≈ 0.25`, so nothing guarantees even its sign. This test pins what nalgebra 0.35 actually
/// returns: `≈ −0.2501`, the right magnitude with the wrong sign, so it calls Ω indefinite.
#[test]
fn raw_eigenvalues_misjudge_the_badly_scaled_example() {
    let (bounds, gains) = paper_example();
    let omega = OmegaEntries::new(&bounds, &gains).matrix();
    let raw = SymmetricEigen::new(omega).eigenvalues;
    let d = check_positive_definite(&omega);
    assert_eq!(d.raw_min_eig, raw.min());
    assert!(
        raw.min() < 0.0,
        "nalgebra's raw eigenvalues of Omega are {raw:?}; the claim that they wrongly call \
         Omega indefinite no longer holds"
    );
    assert!(!d.positive_definite || raw.min() < 0.0);
    // The robust value is positive and close to the magnitude nalgebra returns.
    let robust = d.min_eig.unwrap();
    assert!(robust > 0.0);
    assert!(
        (robust + raw.min()).abs() < 1e-3 * robust,
        "robust {robust}, raw {raw:?}"
    );
}

#[test]
fn exact_arithmetic_sees_what_f64_rounds_away() {
    // (1e16 + 1) − 1e16 = 1 exactly, although 1e16 + 1 rounds to 1e16 in f64.
    let big = Exact::from(1e16);
    let x = big.add(&Exact::from(1.0)).sub(&big);
    assert_eq!(x.signum(), 1);
    assert_eq!(x.approx(), 1.0);
    // (1 + 2^-52)² − 1 − 2^-51 = 2^-104 > 0 exactly.
    let e = 2f64.powi(-52);
    let y = Exact::from(1.0 + e)
        .mul(&Exact::from(1.0 + e))
        .sub(&Exact::from(1.0))
        .sub(&Exact::from(2.0 * e));
    assert_eq!(y.signum(), 1);
    assert_eq!(y.approx(), 2f64.powi(-104));
    // A determinant that f64 gets wrong: [[1, 1], [1, 1 + 2^-52]] has det 2^-52 > 0.
    let m = [[1.0, 1.0, 0.0], [1.0, 1.0 + e, 0.0], [0.0, 0.0, 1.0]];
    assert_eq!(exact_minors(&m), [1, 1, 1]);
    let m_neg = [[1.0, 1.0, 0.0], [1.0, 1.0 - e, 0.0], [0.0, 0.0, 1.0]];
    assert_eq!(exact_minors(&m_neg), [1, -1, -1]);
}

/// Scaling by powers of two changes no minor's sign, and changes the verdict in no way.
#[test]
fn verdict_is_invariant_under_binary_diagonal_scaling() {
    let a = Matrix3::new(2.0, 0.3, -1.1, 0.3, 1.0, 0.2, -1.1, 0.2, 0.7);
    let base = check_positive_definite(&a);
    for (e0, e1, e2) in [(100, -100, 0), (-300, 200, 300), (60, 0, -60)] {
        let s = [2f64.powi(e0 / 2), 2f64.powi(e1 / 2), 2f64.powi(e2 / 2)];
        let b = Matrix3::from_fn(|i, j| a[(i, j)] * s[i] * s[j]);
        let d = check_positive_definite(&b);
        assert_eq!(d.positive_definite, base.positive_definite);
        assert_eq!(d.scaled_minors, base.scaled_minors);
    }
}
