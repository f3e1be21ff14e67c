//! The printed gain conditions (10) and (11) of the paper, one [`Inequality`] per line, and their
//! thresholds as functions.
//!
//! (10) is the paper's sufficient condition for `Ω > 0` (repeated as (20)) and (11) for `Ψ > 0`
//! (repeated as (21)). The `max{…}` in (11)'s `k1` bound is split into its two inequalities.
//! Every inequality is strict.

use tethys_core::math::sqrt;

use crate::bounds::{GainBounds, Gains};

/// Which printed condition an inequality belongs to.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub enum Condition {
    /// Condition (10) = (20), sufficient for `Ω > 0`.
    #[cfg_attr(feature = "serde", serde(rename = "(10)"))]
    Ten,
    /// Condition (11) = (21), sufficient for `Ψ > 0`.
    #[cfg_attr(feature = "serde", serde(rename = "(11)"))]
    Eleven,
}

impl Condition {
    /// `"(10)"` or `"(11)"`.
    #[must_use]
    pub fn label(self) -> &'static str {
        match self {
            Self::Ten => "(10)",
            Self::Eleven => "(11)",
        }
    }
}

/// One strict inequality `gain > threshold` of (10) or (11), evaluated.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct Inequality {
    /// The inequality as printed, in ASCII, for example
    /// `"beta > 4 alpha^2 lambda_M^4 / lambda_m^3"`.
    pub name: &'static str,
    /// The condition it belongs to.
    pub condition: Condition,
    /// The gain on the left: `"alpha"`, `"beta"`, `"k1"` or `"k2"`.
    pub gain: &'static str,
    /// The left side: the gain's value.
    pub lhs: f64,
    /// The right side. `+∞` (JSON `null`) where it is undefined: (11)'s `k2` bound when
    /// `k1 λ_m ≤ 2 λ_M δ`, so that no `k2` can satisfy it.
    pub threshold: f64,
    /// `lhs > threshold`.
    pub holds: bool,
}

impl Inequality {
    fn new(
        condition: Condition,
        gain: &'static str,
        name: &'static str,
        lhs: f64,
        threshold: f64,
    ) -> Self {
        Self {
            name,
            condition,
            gain,
            lhs,
            threshold,
            holds: lhs > threshold,
        }
    }

    /// `threshold / lhs`, the factor by which the gain falls short, when the inequality fails
    /// with a positive gain and a finite threshold; `None` otherwise.
    #[must_use]
    pub fn shortfall_factor(&self) -> Option<f64> {
        (!self.holds && self.lhs > 0.0 && self.threshold.is_finite())
            .then(|| self.threshold / self.lhs)
    }
}

/// The names of the inequalities, as printed (ASCII).
pub mod names {
    /// `α > 0`, in (10) and (11).
    pub const ALPHA: &str = "alpha > 0";
    /// `β > 4α² λ_M⁴/λ_m³`, (10).
    pub const BETA_10: &str = "beta > 4 alpha^2 lambda_M^4 / lambda_m^3";
    /// `k1 > (3/5)(λ_M/λ_m) δ`, (10).
    pub const K1_10: &str = "k1 > (3/5) (lambda_M / lambda_m) delta";
    /// `k2 > 16 k1² λ_M⁴/λ_m³`, (10).
    pub const K2_10: &str = "k2 > 16 k1^2 lambda_M^4 / lambda_m^3";
    /// `β > 0`, (11).
    pub const BETA_11: &str = "beta > 0";
    /// `k1 > 2 (λ_M/λ_m) δ`, the first term of (11)'s `max`.
    pub const K1_11_RATIO: &str = "k1 > 2 (lambda_M / lambda_m) delta";
    /// `k1 > δ √((9/14) λ_M³/λ_m³)`, the second term of (11)'s `max`.
    pub const K1_11_SQRT: &str = "k1 > delta sqrt((9/14) lambda_M^3 / lambda_m^3)";
    /// (11)'s `k2` bound.
    pub const K2_11: &str = "k2 > (3 k1^2 lambda_M^4 delta + (1/2) k1 lambda_M^4 delta^2 \
                             + k1^3 lambda_M (2 lambda_M^3 - lambda_m^3)) \
                             / (lambda_m^2 (k1 lambda_m - 2 lambda_M delta))";
}

/// `4 α² λ_M⁴/λ_m³`, (10)'s bound on `β`.
#[must_use]
pub fn beta_threshold_10(bounds: &GainBounds, alpha: f64) -> f64 {
    4.0 * alpha * alpha * bounds.lambda_ratio_43()
}

/// `(3/5)(λ_M/λ_m) δ`, (10)'s bound on `k1`.
#[must_use]
pub fn k1_threshold_10(bounds: &GainBounds) -> f64 {
    0.6 * bounds.ratio() * bounds.delta()
}

/// `16 k1² λ_M⁴/λ_m³`, (10)'s bound on `k2`.
#[must_use]
pub fn k2_threshold_10(bounds: &GainBounds, k1: f64) -> f64 {
    16.0 * k1 * k1 * bounds.lambda_ratio_43()
}

/// `2 (λ_M/λ_m) δ`, the first term of (11)'s bound on `k1`.
#[must_use]
pub fn k1_threshold_11_ratio(bounds: &GainBounds) -> f64 {
    2.0 * bounds.ratio() * bounds.delta()
}

/// `δ √((9/14) λ_M³/λ_m³)`, the second term of (11)'s bound on `k1`.
#[must_use]
pub fn k1_threshold_11_sqrt(bounds: &GainBounds) -> f64 {
    let r = bounds.ratio();
    bounds.delta() * sqrt(9.0 / 14.0 * r * r * r)
}

/// (11)'s bound on `k2`,
/// `(3 k1² λ_M⁴ δ + ½ k1 λ_M⁴ δ² + k1³ λ_M (2λ_M³ − λ_m³)) / (λ_m² (k1 λ_m − 2 λ_M δ))`.
///
/// `+∞` when `k1 λ_m ≤ 2 λ_M δ`: then the denominator is not positive and no `k2` satisfies it.
#[must_use]
pub fn k2_threshold_11(bounds: &GainBounds, k1: f64) -> f64 {
    let (lmax, d) = (bounds.lambda_max(), bounds.delta());
    // Divide through by λ_m³ so that only ratios and λ_M appear:
    // numerator / λ_m³ = λ_M r³ (3 k1² δ + ½ k1 δ²) + k1³ λ_M (2 r³ − 1),
    // denominator / λ_m³ = k1 − 2 r δ, with r = λ_M/λ_m.
    let r = bounds.ratio();
    let r3 = r * r * r;
    let gap = k1 - 2.0 * r * d;
    if gap <= 0.0 {
        return f64::INFINITY;
    }
    let numerator =
        lmax * r3 * (3.0 * k1 * k1 * d + 0.5 * k1 * d * d) + k1 * k1 * k1 * lmax * (2.0 * r3 - 1.0);
    numerator / gap
}

/// The smallest `k1` allowed by (10) and (11) together (strict):
/// `max{(3/5) r δ, 2 r δ, δ √((9/14) r³)}` with `r = λ_M/λ_m`.
#[must_use]
pub fn k1_threshold(bounds: &GainBounds) -> f64 {
    k1_threshold_10(bounds)
        .max(k1_threshold_11_ratio(bounds))
        .max(k1_threshold_11_sqrt(bounds))
}

/// The bound on `k2` from (10) and (11) together at a given `k1` (strict):
/// `max{16 k1² λ_M⁴/λ_m³, (11)'s bound}`; `+∞` when `k1 λ_m ≤ 2 λ_M δ`.
#[must_use]
pub fn k2_threshold(bounds: &GainBounds, k1: f64) -> f64 {
    k2_threshold_10(bounds, k1).max(k2_threshold_11(bounds, k1))
}

/// The four inequalities of (10), in the printed order `α, β, k1, k2`.
#[must_use]
pub fn conditions_10(bounds: &GainBounds, gains: &Gains) -> [Inequality; 4] {
    let c = Condition::Ten;
    [
        Inequality::new(c, "alpha", names::ALPHA, gains.alpha(), 0.0),
        Inequality::new(
            c,
            "beta",
            names::BETA_10,
            gains.beta(),
            beta_threshold_10(bounds, gains.alpha()),
        ),
        Inequality::new(c, "k1", names::K1_10, gains.k1(), k1_threshold_10(bounds)),
        Inequality::new(
            c,
            "k2",
            names::K2_10,
            gains.k2(),
            k2_threshold_10(bounds, gains.k1()),
        ),
    ]
}

/// The five inequalities of (11), in the printed order `α, β, k1` (both terms of the `max`), `k2`.
#[must_use]
pub fn conditions_11(bounds: &GainBounds, gains: &Gains) -> [Inequality; 5] {
    let c = Condition::Eleven;
    [
        Inequality::new(c, "alpha", names::ALPHA, gains.alpha(), 0.0),
        Inequality::new(c, "beta", names::BETA_11, gains.beta(), 0.0),
        Inequality::new(
            c,
            "k1",
            names::K1_11_RATIO,
            gains.k1(),
            k1_threshold_11_ratio(bounds),
        ),
        Inequality::new(
            c,
            "k1",
            names::K1_11_SQRT,
            gains.k1(),
            k1_threshold_11_sqrt(bounds),
        ),
        Inequality::new(
            c,
            "k2",
            names::K2_11,
            gains.k2(),
            k2_threshold_11(bounds, gains.k1()),
        ),
    ]
}

#[cfg(test)]
mod tests;
