//! Shared test helpers: exact arithmetic on f64 inputs (Shewchuk's floating-point expansions),
//! exact Sylvester minors of Ω and Ψ, and proptest strategies for log-uniform samples.
//!
//! An expansion is a list of f64 components, non-overlapping and sorted by increasing magnitude,
//! whose exact sum is the represented value. Sums and products of f64 values are then exact as
//! long as nothing overflows and no error term underflows; [`Exact::check`] panics if either could
//! have happened, so a test can never pass on a silently wrong exact value.

#![allow(dead_code, unreachable_pub)]

use proptest::prelude::*;

fn two_sum(a: f64, b: f64) -> (f64, f64) {
    let s = a + b;
    let bb = s - a;
    let e = (a - (s - bb)) + (b - bb);
    (s, e)
}

fn two_prod(a: f64, b: f64) -> (f64, f64) {
    let p = a * b;
    let e = a.mul_add(b, -p);
    assert!(p.is_finite(), "overflow in an exact product");
    assert!(
        p == 0.0 || p.abs() > 1e-290,
        "exact product too close to underflow: {p:e}"
    );
    (p, e)
}

/// An exact real number, the sum of a floating-point expansion.
#[derive(Clone, Debug, PartialEq)]
pub struct Exact(Vec<f64>);

impl Exact {
    /// `x` exactly.
    pub fn from(x: f64) -> Self {
        assert!(x.is_finite());
        if x == 0.0 {
            Self(Vec::new())
        } else {
            Self(vec![x])
        }
    }

    fn grow(components: &[f64], b: f64) -> Vec<f64> {
        let mut q = b;
        let mut out = Vec::with_capacity(components.len() + 1);
        for &e in components {
            let (s, h) = two_sum(q, e);
            if h != 0.0 {
                out.push(h);
            }
            q = s;
        }
        if q != 0.0 {
            out.push(q);
        }
        out
    }

    /// `self + other`, exactly.
    pub fn add(&self, other: &Self) -> Self {
        let mut acc = self.0.clone();
        for &b in &other.0 {
            acc = Self::grow(&acc, b);
        }
        let r = Self(acc);
        r.check();
        r
    }

    /// `−self`.
    pub fn neg(&self) -> Self {
        Self(self.0.iter().map(|x| -x).collect())
    }

    /// `self − other`, exactly.
    pub fn sub(&self, other: &Self) -> Self {
        self.add(&other.neg())
    }

    /// `self · b` for an f64 `b`, exactly.
    pub fn scale(&self, b: f64) -> Self {
        let mut acc = Vec::new();
        for &e in &self.0 {
            let (p, err) = two_prod(e, b);
            acc = Self::grow(&acc, err);
            acc = Self::grow(&acc, p);
        }
        let r = Self(acc);
        r.check();
        r
    }

    /// `self · other`, exactly.
    pub fn mul(&self, other: &Self) -> Self {
        let mut acc = Self(Vec::new());
        for &f in &other.0 {
            acc = acc.add(&self.scale(f));
        }
        acc
    }

    /// The product of f64 factors, exactly.
    pub fn product(factors: &[f64]) -> Self {
        let mut acc = Self::from(1.0);
        for &f in factors {
            acc = acc.scale(f);
        }
        acc
    }

    /// −1, 0 or 1: the sign of the exact value (that of its largest component).
    pub fn signum(&self) -> i32 {
        match self.0.last() {
            None => 0,
            Some(x) if *x > 0.0 => 1,
            Some(_) => -1,
        }
    }

    /// The value rounded to f64 (approximately: the sum of the components).
    pub fn approx(&self) -> f64 {
        self.0.iter().rev().sum()
    }

    /// Panics if a component is not finite or close to underflow.
    pub fn check(&self) {
        for &x in &self.0 {
            assert!(x.is_finite(), "overflow in exact arithmetic");
            assert!(
                x.abs() > 1e-300,
                "underflow risk in exact arithmetic: {x:e}"
            );
        }
    }
}

/// The exact leading minors `(a11, a11 a22, det)` of a symmetric matrix with `a12 = 0`, given by
/// its exact entries `a11, a13, a22, a23, a33`.
pub fn exact_minors_arrow(
    a11: &Exact,
    a13: &Exact,
    a22: &Exact,
    a23: &Exact,
    a33: &Exact,
) -> [i32; 3] {
    let m2 = a11.mul(a22);
    let m3 = m2
        .mul(a33)
        .sub(&a11.mul(&a23.mul(a23)))
        .sub(&a22.mul(&a13.mul(a13)));
    [a11.signum(), m2.signum(), m3.signum()]
}

/// The exact leading minors of a general symmetric 3×3 f64 matrix `a` (row-major).
pub fn exact_minors(a: &[[f64; 3]; 3]) -> [i32; 3] {
    let e = |i: usize, j: usize| Exact::from(a[i][j]);
    let m1 = e(0, 0);
    let m2 = e(0, 0).mul(&e(1, 1)).sub(&e(0, 1).mul(&e(1, 0)));
    // det = a00 (a11 a22 − a12 a21) − a01 (a10 a22 − a12 a20) + a02 (a10 a21 − a11 a20)
    let c0 = e(1, 1).mul(&e(2, 2)).sub(&e(1, 2).mul(&e(2, 1)));
    let c1 = e(1, 0).mul(&e(2, 2)).sub(&e(1, 2).mul(&e(2, 0)));
    let c2 = e(1, 0).mul(&e(2, 1)).sub(&e(1, 1).mul(&e(2, 0)));
    let det = e(0, 0)
        .mul(&c0)
        .sub(&e(0, 1).mul(&c1))
        .add(&e(0, 2).mul(&c2));
    [m1.signum(), m2.signum(), det.signum()]
}

/// Positive definite by exact minors.
pub fn exact_pd(minors: [i32; 3]) -> bool {
    minors.iter().all(|&m| m > 0)
}

/// The exact entries `(Ω11, Ω13, Ω22, Ω23, Ω33)` of Ω, from the printed formulas, for f64 inputs.
pub fn exact_omega(lm: f64, lmax: f64, d: f64, a: f64, b: f64, k1: f64, k2: f64) -> [Exact; 5] {
    let p = Exact::product;
    // Ω11 = λm (αβ + α³ λM / 2)
    let o11 = p(&[lm, a, b]).add(&p(&[lm, a, a, a, lmax, 0.5]));
    // Ω13 = −α² λM²
    let o13 = p(&[a, a, lmax, lmax]).neg();
    // Ω22 = λm (α k2 + 5/2 α k1² λM) − 3/2 α k1 λM² δ
    let o22 = p(&[lm, a, k2])
        .add(&p(&[lm, 2.5, a, k1, k1, lmax]))
        .sub(&p(&[1.5, a, k1, lmax, lmax, d]));
    // Ω23 = −2 α k1 λM²
    let o23 = p(&[2.0, a, k1, lmax, lmax]).neg();
    // Ω33 = α/2 λm²
    let o33 = p(&[0.5, a, lm, lm]);
    [o11, o13, o22, o23, o33]
}

/// The exact entries `(ψ11, ψ13, ψ22, ψ23, ψ33)` of Ψ, from the printed formulas, for f64 inputs.
pub fn exact_psi(lm: f64, lmax: f64, d: f64, a: f64, b: f64, k1: f64, k2: f64) -> [Exact; 5] {
    let p = Exact::product;
    // ψ11 = λm (k1 β + 2 α² k1 λM) − λM (2β + α² λM / 2) δ
    let s11 = p(&[lm, k1, b])
        .add(&p(&[lm, 2.0, a, a, k1, lmax]))
        .sub(&p(&[lmax, 2.0, b, d]))
        .sub(&p(&[lmax, a, a, lmax, 0.5, d]));
    // ψ13 = −3/4 α λM² δ
    let s13 = p(&[0.75, a, lmax, lmax, d]).neg();
    // ψ22 = λm (k1 k2 + k1³ λM) − λM (k1² λM + 2 k2) δ
    let s22 = p(&[lm, k1, k2])
        .add(&p(&[lm, k1, k1, k1, lmax]))
        .sub(&p(&[lmax, k1, k1, lmax, d]))
        .sub(&p(&[lmax, 2.0, k2, d]));
    // ψ23 = −k1² λM² − k1/2 λM² δ
    let s23 = p(&[k1, k1, lmax, lmax])
        .add(&p(&[0.5, k1, lmax, lmax, d]))
        .neg();
    // ψ33 = k1 λm²
    let s33 = p(&[k1, lm, lm]);
    [s11, s13, s22, s23, s33]
}

/// The number of proptest cases: `default`, or `PROPTEST_CASES` if set (for longer local runs).
pub fn cases(default: u32) -> u32 {
    std::env::var("PROPTEST_CASES")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(default)
}

/// `10^u` for `u` uniform in `[lo, hi]`: log-uniform over decades.
pub fn decades(lo: f64, hi: f64) -> impl Strategy<Value = f64> {
    (lo..=hi).prop_map(|u: f64| 10f64.powf(u))
}

/// A factor just above 1 (`1 + 10^u`, `u ∈ [−9, −3]`) or far above (`10^u`, `u ∈ [1, 3]`).
pub fn above_one() -> impl Strategy<Value = f64> {
    prop_oneof![
        (-9.0..=-3.0f64).prop_map(|u| 1.0 + 10f64.powf(u)),
        (1.0..=3.0f64).prop_map(|u| 10f64.powf(u)),
    ]
}
