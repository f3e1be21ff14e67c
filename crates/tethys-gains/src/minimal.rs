//! The smallest gains that satisfy (10)–(11) for given bounds and `α`.
//!
//! `β` and `k1` have plain thresholds. `k2`'s threshold depends on `k1`: (10)'s
//! `16 k1² λ_M⁴/λ_m³` grows with `k1`, while (11)'s bound blows up as `k1 ↓ 2 λ_M δ/λ_m`. So there
//! is no simultaneous minimum; [`minimal_gains`] picks the `k1` that minimises the `k2` threshold.

use crate::bounds::{GainBounds, Gains};
use crate::conditions::{
    beta_threshold_10, k1_threshold, k1_threshold_11_ratio, k1_threshold_11_sqrt, k2_threshold,
    k2_threshold_10, k2_threshold_11,
};
use crate::error::{Error, check_positive};

/// The default relative margin of the suggested gains above their thresholds (1 %).
pub const DEFAULT_MARGIN: f64 = 0.01;

/// A strict lower bound on one gain, and a suggested value above it.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct Threshold {
    /// The gain: `"beta"`, `"k1"` or `"k2"`.
    pub gain: &'static str,
    /// The gain must be strictly greater than this value; equality fails.
    pub strictly_greater_than: f64,
    /// A value that passes: the threshold times `1 + margin` (for `k1`, the `k1` that minimises
    /// the `k2` threshold, which is at least that).
    pub suggested: f64,
    /// The inequality that sets the threshold.
    pub binding: &'static str,
}

/// The smallest `β`, `k1`, `k2` for given bounds and `α`, with suggested values.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct MinimalGains {
    /// The `α` they are computed for.
    pub alpha: f64,
    /// The relative margin of the suggestions.
    pub margin: f64,
    /// `β > 4 α² λ_M⁴/λ_m³` ((10); (11)'s `β > 0` is weaker).
    pub beta: Threshold,
    /// `k1 > max{2 (λ_M/λ_m) δ, δ √((9/14) λ_M³/λ_m³)}` ((11); (10)'s `(3/5)(λ_M/λ_m) δ` is weaker).
    pub k1: Threshold,
    /// `k2 > max{(10)'s bound, (11)'s bound}` at `k1 = k1.suggested`, which is the smallest such
    /// bound over all admissible `k1` (up to the margin).
    pub k2: Threshold,
}

impl MinimalGains {
    /// The suggested gains `(α, β, k1, k2)`: they satisfy (10) and (11).
    ///
    /// # Errors
    /// Only if a suggestion is not finite (inputs so extreme that f64 overflows).
    pub fn suggested(&self) -> Result<Gains, Error> {
        Gains::new(
            self.alpha,
            self.beta.suggested,
            self.k1.suggested,
            self.k2.suggested,
        )
    }
}

/// The smallest gains for the bounds and `α`, with suggestions `margin` above the thresholds.
///
/// ```
/// use tethys_gains::{check, minimal_gains, GainBounds};
/// let b = GainBounds::new(1.0, 1.5, 0.2)?;
/// let m = minimal_gains(&b, 1.0, 0.01)?;
/// assert!((m.beta.strictly_greater_than - 20.25).abs() < 1e-12); // 4 · 1.5⁴
/// let report = check(&b, &m.suggested()?)?;
/// assert!(report.all_hold && report.certified);
/// # Ok::<(), tethys_gains::Error>(())
/// ```
///
/// # Errors
/// [`Error::InvalidParameter`] if `alpha` or `margin` is not positive and finite ((10) and (11)
/// need `α > 0`).
pub fn minimal_gains(bounds: &GainBounds, alpha: f64, margin: f64) -> Result<MinimalGains, Error> {
    check_positive("alpha", alpha)?;
    check_positive("margin", margin)?;
    let up = 1.0 + margin;

    let beta_thr = beta_threshold_10(bounds, alpha);
    let beta = Threshold {
        gain: "beta",
        strictly_greater_than: beta_thr,
        suggested: beta_thr * up,
        binding: "(10): beta > 4 alpha^2 lambda_M^4 / lambda_m^3",
    };

    let k1_thr = k1_threshold(bounds);
    let k1_binding = if k1_threshold_11_sqrt(bounds) > k1_threshold_11_ratio(bounds) {
        "(11): k1 > delta sqrt((9/14) lambda_M^3 / lambda_m^3)"
    } else {
        "(11): k1 > 2 (lambda_M / lambda_m) delta"
    };
    let k1_design = k1_minimising_k2(bounds, k1_thr * up);
    let k1 = Threshold {
        gain: "k1",
        strictly_greater_than: k1_thr,
        suggested: k1_design,
        binding: k1_binding,
    };

    let k2_thr = k2_threshold(bounds, k1_design);
    let k2_binding = if k2_threshold_10(bounds, k1_design) >= k2_threshold_11(bounds, k1_design) {
        "(10): k2 > 16 k1^2 lambda_M^4 / lambda_m^3"
    } else {
        "(11): k2 > (3 k1^2 lambda_M^4 delta + ...) / (lambda_m^2 (k1 lambda_m - 2 lambda_M delta))"
    };
    let k2 = Threshold {
        gain: "k2",
        strictly_greater_than: k2_thr,
        suggested: k2_thr * up,
        binding: k2_binding,
    };
    Ok(MinimalGains {
        alpha,
        margin,
        beta,
        k1,
        k2,
    })
}

/// The `k1 ≥ k1_low` that minimises `k2_threshold(bounds, k1)`: a log-spaced scan of
/// `[k1_low, 1e4 k1_low]`, refined by golden-section search around the best grid point.
fn k1_minimising_k2(bounds: &GainBounds, k1_low: f64) -> f64 {
    const GRID: usize = 256;
    const DECADES: f64 = 4.0;
    let f = |log_k1: f64| k2_threshold(bounds, log_k1.exp());
    let lo = k1_low.ln();
    let step = DECADES * core::f64::consts::LN_10 / (GRID - 1) as f64;
    let mut best = 0;
    let mut best_val = f64::INFINITY;
    for i in 0..GRID {
        let val = f(lo + step * i as f64);
        if val < best_val {
            best_val = val;
            best = i;
        }
    }
    let mut a = lo + step * best.saturating_sub(1) as f64;
    let mut b = lo + step * (best + 1).min(GRID - 1) as f64;
    let inv_phi = (5f64.sqrt() - 1.0) / 2.0;
    let mut c = b - inv_phi * (b - a);
    let mut d = a + inv_phi * (b - a);
    let (mut fc, mut fd) = (f(c), f(d));
    for _ in 0..100 {
        if fc < fd {
            b = d;
            d = c;
            fd = fc;
            c = b - inv_phi * (b - a);
            fc = f(c);
        } else {
            a = c;
            c = d;
            fc = fd;
            d = a + inv_phi * (b - a);
            fd = f(d);
        }
    }
    let candidate = 0.5 * (a + b);
    // Keep the grid point if the refinement did not improve on it, and never go below k1_low.
    let chosen = if f(candidate) <= best_val {
        candidate
    } else {
        lo + step * best as f64
    };
    chosen.exp().max(k1_low)
}

#[cfg(test)]
mod tests;
