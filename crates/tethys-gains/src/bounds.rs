//! The inputs of the certificate: the bounds `λ_m ≤ λ_M` on the gain matrix `P` (Assumption 3),
//! the disturbance bound `δ` (Assumption 4), or the operating range of `|ė_i|` they come from
//! (NOTES 17), and the gains `α, β, k1, k2`.

use tethys_controllers::CnftAstaParams;
use tethys_core::math::powf;
use tethys_surfaces::Nftsm;

use crate::error::{Error, check_non_negative, check_positive};

/// The bounds that Theorem 1 takes as known: `λ_m ≤ λ_M` on the eigenvalues of the gain matrix
/// `P` of eq. (13) (Assumption 3) and `δ` with `‖D‖ ≤ δ‖s‖` (Assumption 4).
///
/// Validated once, here: `0 < λ_m ≤ λ_M` and `δ > 0`, all finite.
///
/// ```
/// use tethys_gains::GainBounds;
/// let b = GainBounds::new(1.0, 1.5, 0.2)?;
/// assert_eq!((b.lambda_min(), b.lambda_max(), b.delta()), (1.0, 1.5, 0.2));
/// assert!(GainBounds::new(2.0, 1.0, 0.2).is_err()); // λ_m > λ_M
/// assert!(GainBounds::new(0.0, 1.0, 0.2).is_err()); // Assumption 3 needs λ_m > 0
/// # Ok::<(), tethys_gains::Error>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct GainBounds {
    #[cfg_attr(feature = "serde", serde(rename = "lambda_m"))]
    lambda_min: f64,
    #[cfg_attr(feature = "serde", serde(rename = "lambda_M"))]
    lambda_max: f64,
    delta: f64,
}

impl GainBounds {
    /// Bounds from `λ_m`, `λ_M` and `δ`.
    ///
    /// # Errors
    /// [`Error::InvalidParameter`] naming `lambda_m`, `lambda_M` or `delta` if one is not positive
    /// and finite; [`Error::InvertedRange`] if `λ_m > λ_M`.
    pub fn new(lambda_min: f64, lambda_max: f64, delta: f64) -> Result<Self, Error> {
        check_positive("lambda_m", lambda_min)?;
        check_positive("lambda_M", lambda_max)?;
        check_positive("delta", delta)?;
        if lambda_min > lambda_max {
            return Err(Error::InvertedRange {
                lower_name: "lambda_m",
                lower: lambda_min,
                upper_name: "lambda_M",
                upper: lambda_max,
            });
        }
        Ok(Self {
            lambda_min,
            lambda_max,
            delta,
        })
    }

    /// `λ_m`, the lower bound on the eigenvalues of `P` (Assumption 3).
    #[must_use]
    pub fn lambda_min(&self) -> f64 {
        self.lambda_min
    }

    /// `λ_M`, the upper bound on the eigenvalues of `P` (Assumption 3).
    #[must_use]
    pub fn lambda_max(&self) -> f64 {
        self.lambda_max
    }

    /// `δ`, the bound `‖D‖ ≤ δ‖s‖` on the observer's estimation error (Assumption 4).
    #[must_use]
    pub fn delta(&self) -> f64 {
        self.delta
    }

    /// `λ_M / λ_m ≥ 1`.
    #[must_use]
    pub fn ratio(&self) -> f64 {
        self.lambda_max / self.lambda_min
    }

    /// `λ_M⁴ / λ_m³`, the factor of the `β` and `k2` thresholds of (10), computed as
    /// `λ_M (λ_M/λ_m)³` so that it does not overflow early. It is at least `λ_M`.
    #[must_use]
    pub fn lambda_ratio_43(&self) -> f64 {
        let r = self.ratio();
        self.lambda_max * r * r * r
    }
}

/// An operating range `|ė_i| ∈ [a, b]`, `0 < a ≤ b`, of the NFTSM surface (6) with `σ2` and
/// `l/p ∈ (1, 2)`. On it, `P = σ2 (l/p) |ė|^{l/p − 1}` of eq. (13) is increasing in `|ė|`, so
/// `λ_m = σ2 (l/p) a^{l/p−1}` and `λ_M = σ2 (l/p) b^{l/p−1}` (NOTES 17).
///
/// `P` vanishes at `ė_i = 0`, so no bound `λ_m > 0` holds there: the certificate never covers a
/// neighbourhood of `ė_i = 0`.
///
/// ```
/// use tethys_gains::OperatingRange;
/// let r = OperatingRange::new(1.0, 9.0 / 7.0, 0.01, 1.0)?;
/// let b = r.bounds(1.0)?;
/// assert!((b.lambda_max() - 9.0 / 7.0).abs() < 1e-15);
/// assert!((b.lambda_min() - 9.0 / 7.0 * 0.01f64.powf(2.0 / 7.0)).abs() < 1e-12);
/// assert!(OperatingRange::new(1.0, 7.0 / 9.0, 0.01, 1.0).is_err()); // l/p must be in (1, 2)
/// # Ok::<(), tethys_gains::Error>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct OperatingRange {
    sigma2: f64,
    lp: f64,
    edot_min: f64,
    edot_max: f64,
}

impl OperatingRange {
    /// An operating range from `σ2 > 0`, `l/p ∈ (1, 2)` and `0 < edot_min ≤ edot_max` (rad/s).
    ///
    /// # Errors
    /// [`Error::InvalidParameter`] naming `sigma2`, `lp`, `edot_min` or `edot_max`;
    /// [`Error::InvertedRange`] if `edot_min > edot_max`.
    pub fn new(sigma2: f64, lp: f64, edot_min: f64, edot_max: f64) -> Result<Self, Error> {
        check_positive("sigma2", sigma2)?;
        if !(lp.is_finite() && lp > 1.0 && lp < 2.0) {
            return Err(Error::InvalidParameter {
                name: "lp",
                value: lp,
                rule: "l/p must lie in (1, 2), for example 9/7 (NOTES 8)",
            });
        }
        check_positive("edot_min", edot_min)?;
        check_positive("edot_max", edot_max)?;
        if edot_min > edot_max {
            return Err(Error::InvertedRange {
                lower_name: "edot_min",
                lower: edot_min,
                upper_name: "edot_max",
                upper: edot_max,
            });
        }
        Ok(Self {
            sigma2,
            lp,
            edot_min,
            edot_max,
        })
    }

    /// The documented default: Table 1's `σ2 = 1`, `l/p = 9/7` (NOTES 8), read from
    /// [`Nftsm::paper`], and `|ė_i| ∈ [0.01, 1]` rad/s, a plausible range for the paper's
    /// reference trajectory, whose velocity never exceeds 0.65 rad/s (the range is this
    /// checker's own choice, not a parameter of the paper).
    #[must_use]
    pub fn paper_default() -> Self {
        let surface = Nftsm::paper();
        Self {
            sigma2: surface.sigma2(),
            lp: surface.exponent().ratio(),
            edot_min: 0.01,
            edot_max: 1.0,
        }
    }

    /// `σ2` of the surface (6).
    #[must_use]
    pub fn sigma2(&self) -> f64 {
        self.sigma2
    }

    /// `l/p` of the surface (6).
    #[must_use]
    pub fn lp(&self) -> f64 {
        self.lp
    }

    /// The lower end `a` of `|ė_i| ∈ [a, b]`, rad/s.
    #[must_use]
    pub fn edot_min(&self) -> f64 {
        self.edot_min
    }

    /// The upper end `b` of `|ė_i| ∈ [a, b]`, rad/s.
    #[must_use]
    pub fn edot_max(&self) -> f64 {
        self.edot_max
    }

    /// The diagonal entry `P_ii = σ2 (l/p) |ė_i|^{l/p − 1}` of eq. (13) at `|ė_i| = edot_abs`.
    #[must_use]
    pub fn gain_at(&self, edot_abs: f64) -> f64 {
        self.sigma2 * self.lp * powf(edot_abs.abs(), self.lp - 1.0)
    }

    /// The largest `|ė|` at which `P_ii ≤ p`, that is `(p / (σ2 l/p))^{1/(l/p − 1)}`: the inverse
    /// of [`gain_at`](Self::gain_at).
    #[must_use]
    pub fn edot_at_gain(&self, p: f64) -> f64 {
        powf(p / (self.sigma2 * self.lp), 1.0 / (self.lp - 1.0))
    }

    /// The bounds `λ_m = P(a)`, `λ_M = P(b)` on this range, with the disturbance bound `δ`.
    ///
    /// # Errors
    /// As [`GainBounds::new`], for example if `δ ≤ 0` or if `P(a)` underflows to 0.
    pub fn bounds(&self, delta: f64) -> Result<GainBounds, Error> {
        GainBounds::new(
            self.gain_at(self.edot_min),
            self.gain_at(self.edot_max),
            delta,
        )
    }
}

/// The gains of the super-twisting reaching law (8): the adaptive `α`, `β` of (9), frozen at the
/// values to be checked, and the constants `k1`, `k2`.
///
/// All four must be finite and non-negative. `α = β = 0` is allowed, so that the start of the
/// adaptation (NOTES 11) can be reported; it satisfies neither (10) nor (11).
///
/// ```
/// use tethys_gains::Gains;
/// let g = Gains::new(1.0, 25.0, 1.0, 100.0)?;
/// assert_eq!(g.beta(), 25.0);
/// assert_eq!(Gains::table1_switch(), Gains::new(0.5, 0.5, 15.0, 0.1)?);
/// assert!(Gains::new(-1.0, 0.0, 1.0, 1.0).is_err());
/// # Ok::<(), tethys_gains::Error>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct Gains {
    alpha: f64,
    beta: f64,
    k1: f64,
    k2: f64,
}

impl Gains {
    /// Gains from `α, β, k1, k2`.
    ///
    /// # Errors
    /// [`Error::InvalidParameter`] naming `alpha`, `beta`, `k1` or `k2` if one is negative or not
    /// finite.
    pub fn new(alpha: f64, beta: f64, k1: f64, k2: f64) -> Result<Self, Error> {
        Ok(Self {
            alpha: check_non_negative("alpha", alpha)?,
            beta: check_non_negative("beta", beta)?,
            k1: check_non_negative("k1", k1)?,
            k2: check_non_negative("k2", k2)?,
        })
    }

    /// Table 1 at the start of the adaptation: `α = α0 = 0`, `β = β0 = 0` (NOTES 11),
    /// `k1 = 15`, `k2 = 0.1`, read from [`CnftAstaParams::paper`].
    #[must_use]
    pub fn table1_start() -> Self {
        let p = CnftAstaParams::paper();
        Self {
            alpha: p.alpha0,
            beta: p.beta0,
            k1: p.k1,
            k2: p.k2,
        }
    }

    /// Table 1 where the adaptation law (9) switches: `α = α_m = 0.5` and
    /// `β = β0 + 2κ(α_m − α0) = 0.5` (`κ = 0.5`: `β̇ = 2κα̇` throughout the ramp from
    /// `α0 = β0 = 0`), `k1 = 15`, `k2 = 0.1`, read from [`CnftAstaParams::paper`].
    #[must_use]
    pub fn table1_switch() -> Self {
        let p = CnftAstaParams::paper();
        Self {
            alpha: p.alpha_m,
            beta: p.beta0 + 2.0 * p.kappa * (p.alpha_m - p.alpha0),
            k1: p.k1,
            k2: p.k2,
        }
    }

    /// `α`.
    #[must_use]
    pub fn alpha(&self) -> f64 {
        self.alpha
    }

    /// `β`.
    #[must_use]
    pub fn beta(&self) -> f64 {
        self.beta
    }

    /// `k1`.
    #[must_use]
    pub fn k1(&self) -> f64 {
        self.k1
    }

    /// `k2`.
    #[must_use]
    pub fn k2(&self) -> f64 {
        self.k2
    }
}
