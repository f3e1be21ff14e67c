//! The rest of the Lyapunov certificate: `Q` of (22)–(23) over the whole range of `P`, and the
//! rates `ρ1`, `ρ2` of (25).

use tethys_core::math::sqrt;

use crate::bounds::{GainBounds, Gains};
use crate::definiteness::{Definiteness, check_positive_definite};
use crate::matrices::{q_matrix, rows};

/// `Q(P)` of (22)–(23) checked over every `P ∈ [λ_m, λ_M]`.
///
/// **Why the two endpoints suffice.** `Q(P) = Q0 + P E` is affine in `P`, so
/// `λ_min(Q(P)) = min_{‖x‖=1} xᵀ(Q0 + P E)x` is a minimum of affine functions of `P`: it is
/// concave, and its minimum over an interval is attained at an endpoint. Likewise
/// `λ_max(Q(P))` is convex and peaks at an endpoint. So `Q(P) > 0` on all of `[λ_m, λ_M]` iff it
/// is at `λ_m` and at `λ_M`, and the bounds (23) hold with
/// `λ_min(Q) = min{λ_min(Q(λ_m)), λ_min(Q(λ_M))}` and
/// `λ_max(Q) = max{λ_max(Q(λ_m)), λ_max(Q(λ_M))}`. The test `q_min_eig_is_concave_in_p` checks
/// this against a fine grid.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct QRange {
    /// `Q(λ_m)`, by rows.
    pub matrix_at_lambda_min: [[f64; 3]; 3],
    /// `Q(λ_M)`, by rows.
    pub matrix_at_lambda_max: [[f64; 3]; 3],
    /// The verdict on `Q(λ_m)`.
    pub at_lambda_min: Definiteness,
    /// The verdict on `Q(λ_M)`.
    pub at_lambda_max: Definiteness,
    /// `Q(P) > 0` for every `P ∈ [λ_m, λ_M]`.
    pub positive_definite: bool,
    /// `λ_min(Q)` over the range, when `Q > 0` on it.
    pub min_eig: Option<f64>,
    /// `λ_max(Q)` over the range.
    pub max_eig: f64,
}

impl QRange {
    /// `Q` over `[λ_m, λ_M]` for the given bounds and gains.
    #[must_use]
    pub fn new(bounds: &GainBounds, gains: &Gains) -> Self {
        let q_lo = q_matrix(bounds, gains, bounds.lambda_min());
        let q_hi = q_matrix(bounds, gains, bounds.lambda_max());
        let at_lo = check_positive_definite(&q_lo);
        let at_hi = check_positive_definite(&q_hi);
        let positive_definite = at_lo.positive_definite && at_hi.positive_definite;
        let min_eig = match (at_lo.min_eig, at_hi.min_eig) {
            (Some(a), Some(b)) if positive_definite => Some(a.min(b)),
            _ => None,
        };
        Self {
            matrix_at_lambda_min: rows(&q_lo),
            matrix_at_lambda_max: rows(&q_hi),
            at_lambda_min: at_lo,
            at_lambda_max: at_hi,
            positive_definite,
            min_eig,
            max_eig: at_lo.max_eig.max(at_hi.max_eig),
        }
    }
}

/// The rates of (25), `V̇1 ≤ −ρ1 V1^{1/2} − ρ2 V1`, defined when `Ω`, `Ψ` and `Q` are positive
/// definite.
///
/// From (22), (23) and (24), `‖ζ‖² ≥ V1/λ_max(Q)` and `1/‖s‖^{1/2} ≥ √λ_min(Q)/V1^{1/2}`, so
/// `λ_min(Ω)‖ζ‖²/‖s‖^{1/2} ≥ √λ_min(Q) λ_min(Ω)/λ_max(Q) · V1^{1/2}`: that is [`rho1`](Self::rho1)
/// (NOTES 18). The printed `ρ1 = √(λ_min(Q) λ_min(Ω))/λ_max(Q)` puts `λ_min(Ω)` under the root; it
/// does not follow, and it exceeds the supported rate whenever `λ_min(Ω) < 1`.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct Rates {
    /// `ρ1 = √λ_min(Q) · λ_min(Ω) / λ_max(Q)`: the rate that follows from (22)–(24) (NOTES 18).
    pub rho1: f64,
    /// `ρ1 = √(λ_min(Q) λ_min(Ω)) / λ_max(Q)` as printed in (25). It does not follow from
    /// (22)–(24); reported for comparison only.
    pub rho1_printed: f64,
    /// `λ_min(Ω) / √λ_max(Q) ≥ ρ1`: also valid, using `‖s‖^{1/2} ≤ ‖ζ‖` (the left half of (24))
    /// in place of the right half.
    pub rho1_sharp: f64,
    /// `ρ2 = λ_min(Ψ) / λ_max(Q)` of (25).
    pub rho2: f64,
}

impl Rates {
    /// The rates from `λ_min(Ω)`, `λ_min(Ψ)`, `λ_min(Q)` and `λ_max(Q)`.
    #[must_use]
    pub fn new(omega_min_eig: f64, psi_min_eig: f64, q_min_eig: f64, q_max_eig: f64) -> Self {
        Self {
            rho1: sqrt(q_min_eig) * omega_min_eig / q_max_eig,
            rho1_printed: sqrt(q_min_eig * omega_min_eig) / q_max_eig,
            rho1_sharp: omega_min_eig / sqrt(q_max_eig),
            rho2: psi_min_eig / q_max_eig,
        }
    }

    /// The settling-time bound of Lemma 1 for `V̇1 ≤ −ρ1 V1^{1/2}`: `T ≤ 2 V1(0)^{1/2} / ρ1`
    /// (frozen `P`, `α`, `β`).
    #[must_use]
    pub fn settling_time_bound(&self, v1_initial: f64) -> f64 {
        2.0 * sqrt(v1_initial) / self.rho1
    }
}
