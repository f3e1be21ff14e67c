//! The adaptive super-twisting reaching law of the proposed controller: `u_re` of eq. (8) with the
//! adaptive gains of eq. (9).

use crate::error::{check_non_negative, check_positive};
use crate::{Error, NamedStates, ReachingLaw};
use tethys_core::math::{norm, sqrt};
use tethys_core::{Vector, normalized_pow, sign};

/// How the adaptive gains `α`, `β` of eq. (9) are indexed (NOTES 11).
///
/// Eq. (9) is written for a scalar `α` but is driven by `sign(|s_i| − ρ0)`, with an index `i`.
///
/// With the `serde` feature it is written `"per-joint"` or `"scalar"`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "kebab-case"))]
pub enum Adaptation {
    /// One pair `(α_i, β_i)` per joint, each driven by its own `|s_i|`. The default.
    #[default]
    PerJoint,
    /// One pair `(α, β)` for all joints, driven by `‖s‖`. Reported as vectors with equal entries.
    Scalar,
}

/// Where `β` stands in the super-twisting integral of eq. (8) (NOTES 12).
///
/// With the `serde` feature it is written `"outside-integral"` or `"inside-integral"`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "kebab-case"))]
pub enum BetaPlacement {
    /// As printed in eq. (8): `β(t) ∫₀ᵗ s/‖s‖ dτ`. The default.
    #[default]
    OutsideIntegral,
    /// The form the proof uses in (14): `∫₀ᵗ β(τ) s/‖s‖ dτ`, so that `v̇ = −β s/‖s‖ − k2 s`.
    InsideIntegral,
}

/// The parameters of the CNFT-ASTA reaching law, eq. (8)–(9) and Table 1.
///
/// `ω2` and `Φ2` are never given in the paper and are not needed: eq. (9) only uses their ratio
/// through `κ` (NOTES 11).
///
/// The gains that may differ per joint (`k1`, `k2`, `α0`, `β0`, see [`AstaJointGains`]) have the
/// type `G`: `f64` for the law, or what a caller keeps per joint (the scenario files' "a number,
/// or one per joint"); [`map_joint_gains`](Self::map_joint_gains) converts between them, and
/// [`Default`] is [`paper`](Self::paper) for any `G: From<f64>`. With the `serde` feature a
/// missing field reads as Table 1's and an unknown one is an error.
///
/// ```
/// use tethys_controllers::CnftAstaParams;
/// let per_joint: CnftAstaParams<[f64; 2]> = CnftAstaParams::paper().map_joint_gains(|g| [g, 2.0 * g]);
/// assert_eq!(per_joint.k1, [15.0, 30.0]);
/// assert_eq!(per_joint.map_joint_gains(|g| g[0]), CnftAstaParams::paper());
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(
    feature = "serde",
    serde(
        default,
        deny_unknown_fields,
        bound(deserialize = "G: serde::Deserialize<'de> + From<f64>")
    )
)]
pub struct CnftAstaParams<G = f64> {
    /// `k1`, the gain of `s`, 1/s. Non-negative (positive in the paper).
    pub k1: G,
    /// `k2`, the gain of `∫ s dt`, 1/s². Non-negative (positive in the paper).
    pub k2: G,
    /// `ω1` of eq. (9). Positive.
    pub omega1: f64,
    /// `Φ1` of eq. (9). Positive.
    pub phi1: f64,
    /// `α_m`, the threshold below which `α` grows at `r0`. Non-negative.
    pub alpha_m: f64,
    /// `r0`, the growth rate of `α` while `α ≤ α_m`. Positive.
    pub r0: f64,
    /// `ρ0`, the width of the band `|s_i| < ρ0` in which `α` decreases. Positive.
    pub rho0: f64,
    /// `κ`, with `β̇ = 2κ α̇`. Positive.
    pub kappa: f64,
    /// `α(0)`. Non-negative.
    pub alpha0: G,
    /// `β(0)`. Non-negative.
    pub beta0: G,
    /// Per-joint or scalar gains (NOTES 11).
    pub adaptation: Adaptation,
    /// `β` outside or inside the integral (NOTES 12).
    pub beta_placement: BetaPlacement,
}

impl<G> CnftAstaParams<G> {
    /// The same parameters with `f` applied to each per-joint gain (`k1`, `k2`, `α0`, `β0`).
    #[must_use]
    pub fn map_joint_gains<H>(self, mut f: impl FnMut(G) -> H) -> CnftAstaParams<H> {
        CnftAstaParams {
            k1: f(self.k1),
            k2: f(self.k2),
            omega1: self.omega1,
            phi1: self.phi1,
            alpha_m: self.alpha_m,
            r0: self.r0,
            rho0: self.rho0,
            kappa: self.kappa,
            alpha0: f(self.alpha0),
            beta0: f(self.beta0),
            adaptation: self.adaptation,
            beta_placement: self.beta_placement,
        }
    }
}

impl<G: From<f64>> Default for CnftAstaParams<G> {
    /// [`CnftAstaParams::paper`], each per-joint gain made a `G`.
    fn default() -> Self {
        CnftAstaParams::paper().map_joint_gains(G::from)
    }
}

impl CnftAstaParams {
    /// Table 1: `k1 = 15`, `k2 = 0.1`, `ω1 = 5`, `Φ1 = 2`, `α_m = 0.5`, `r0 = 0.5`, `ρ0 = 0.05`,
    /// `κ = 0.5`; `α0 = β0 = 0` (the proof's choice), per-joint gains and `β` outside the integral
    /// (NOTES 11–12).
    #[must_use]
    pub fn paper() -> Self {
        Self {
            k1: 15.0,
            k2: 0.1,
            omega1: 5.0,
            phi1: 2.0,
            alpha_m: 0.5,
            r0: 0.5,
            rho0: 0.05,
            kappa: 0.5,
            alpha0: 0.0,
            beta0: 0.0,
            adaptation: Adaptation::PerJoint,
            beta_placement: BetaPlacement::OutsideIntegral,
        }
    }

    /// Checks every rule stated on the fields.
    ///
    /// # Errors
    ///
    /// [`Error::InvalidParameter`] naming the first field that breaks its rule.
    pub fn validate(&self) -> Result<(), Error> {
        check_non_negative("k1", self.k1)?;
        check_non_negative("k2", self.k2)?;
        check_positive("omega1", self.omega1)?;
        check_positive("phi1", self.phi1)?;
        check_non_negative("alpha_m", self.alpha_m)?;
        check_positive("r0", self.r0)?;
        check_positive("rho0", self.rho0)?;
        check_positive("kappa", self.kappa)?;
        check_non_negative("alpha0", self.alpha0)?;
        check_non_negative("beta0", self.beta0)?;
        Ok(())
    }
}

/// Per-joint values of the CNFT-ASTA gains that multiply a per-joint quantity in eq. (8)–(9):
/// `k1`, `k2`, and the initial adaptive gains `α(0)`, `β(0)`.
///
/// [`AdaptiveSuperTwisting::with_joint_gains`] takes them. The adaptation parameters (`ω1`, `Φ1`,
/// `α_m`, `r0`, `ρ0`, `κ`) stay shared: they shape how every `α_i` moves, and `ρ0` is compared
/// with `|s_i|` in the same units on every joint.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AstaJointGains<const N: usize> {
    /// `k1` per joint, 1/s. Non-negative.
    pub k1: Vector<N>,
    /// `k2` per joint, 1/s². Non-negative.
    pub k2: Vector<N>,
    /// `α_i(0)`. Non-negative.
    pub alpha0: Vector<N>,
    /// `β_i(0)`. Non-negative.
    pub beta0: Vector<N>,
}

impl<const N: usize> AstaJointGains<N> {
    /// The shared values of `params` on every joint.
    #[must_use]
    pub fn uniform(params: &CnftAstaParams) -> Self {
        Self {
            k1: Vector::repeat(params.k1),
            k2: Vector::repeat(params.k2),
            alpha0: Vector::repeat(params.alpha0),
            beta0: Vector::repeat(params.beta0),
        }
    }

    /// Checks every component by the rule of the shared field of the same name.
    ///
    /// # Errors
    ///
    /// [`Error::InvalidParameter`] naming the first field with a component that breaks its rule.
    pub fn validate(&self) -> Result<(), Error> {
        for (name, v) in [
            ("k1", &self.k1),
            ("k2", &self.k2),
            ("alpha0", &self.alpha0),
            ("beta0", &self.beta0),
        ] {
            for x in v.iter() {
                check_non_negative(name, *x)?;
            }
        }
        Ok(())
    }
}

/// The adaptive super-twisting reaching law of eq. (8)–(9), in acceleration units
/// (`τ_re = −M0 a_re`):
///
/// `a_re = α ⊙ s/‖s‖^{1/2} + k1 s + β ⊙ ∫ s/‖s‖ dt + k2 ∫ s dt`,
///
/// where component `i` uses `α_i`, `β_i` and the vector norm `‖s‖` (NOTES 11), and
/// `s/‖s‖^{1/2}` and `s/‖s‖` are 0 at `s = 0` (NOTES 13). With
/// [`BetaPlacement::InsideIntegral`] the third term is `∫ β ⊙ s/‖s‖ dt` instead.
///
/// # Adaptation, eq. (9)
///
/// `α̇_i = ω1 √(Φ1/2) sign(|s_i| − ρ0)` if `α_i > α_m`, `α̇_i = r0` if `α_i ≤ α_m`, and
/// `β̇_i = 2κ α̇_i` ([`Adaptation::Scalar`]: one `α` driven by `‖s‖`).
///
/// # Discrete time (NOTES 21)
///
/// [`acceleration`](ReachingLaw::acceleration) uses the current `α`, `β` and integrals; then
/// [`advance`](ReachingLaw::advance) moves them one forward-Euler step of `Ts` with `s_k`, so the
/// integrals are `Σ_{j<k} Ts g(s_j)` (with `β_j` inside the sum for `InsideIntegral`).
///
/// # Clamping at zero
///
/// `α` and `β` never go negative. An Euler step that would take `α` below zero stops at zero, and
/// `β` moves by `2κ` times the step `α` actually took, also stopped at zero. This can only bite
/// when `α_m < ω1 √(Φ1/2) Ts` (the decrease phase overshoots zero) or when `β0 < 2κ α0`; otherwise
/// the clamps are never active and the law is eq. (9) exactly.
///
/// # Anti-windup
///
/// Where the controller clipped the torque of joint `i` and the integrands of joint `i` would push
/// its torque further into the limit (`clipped_i · s_i < 0`: the integrals grow with `s_i` and the
/// torque moves against them through the positive diagonal of `M0`), the two integrals of joint
/// `i` are frozen for that step (conditional integration), and so is any growth of `α_i`, `β_i`
/// (they may still decrease). With [`Adaptation::Scalar`] the growth of the shared gains is frozen
/// when any joint is. Without a torque limit nothing is ever frozen.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AdaptiveSuperTwisting<const N: usize> {
    params: CnftAstaParams,
    gains: AstaJointGains<N>,
    /// `ω1 √(Φ1/2)`.
    adaptation_rate: f64,
    alpha: Vector<N>,
    beta: Vector<N>,
    integral_normalized: Vector<N>,
    integral_s: Vector<N>,
}

impl<const N: usize> AdaptiveSuperTwisting<N> {
    /// The law at its initial state: `α = α0`, `β = β0`, integrals 0.
    ///
    /// # Errors
    ///
    /// [`Error::InvalidParameter`] from [`CnftAstaParams::validate`].
    pub fn new(params: CnftAstaParams) -> Result<Self, Error> {
        params.validate()?;
        Ok(Self::from_valid(params))
    }

    /// The law with [`CnftAstaParams::paper`] (which pass validation, as a test pins).
    #[must_use]
    pub fn paper() -> Self {
        Self::from_valid(CnftAstaParams::paper())
    }

    /// The law with the gains `k1`, `k2`, `α(0)`, `β(0)` of `gains`, joint by joint; the other
    /// parameters, and the shared `k1`, `k2`, `alpha0`, `beta0`, come from `params` (which must
    /// still pass validation, although its four shared gains are then unused).
    ///
    /// ```
    /// use tethys_controllers::{AdaptiveSuperTwisting, AstaJointGains, CnftAstaParams, ReachingLaw};
    /// use tethys_core::Vector;
    ///
    /// let params = CnftAstaParams::paper();
    /// let mut gains = AstaJointGains::<2>::uniform(&params);
    /// gains.k1 = Vector::<2>::new(15.0, 5.0); // a softer second joint
    /// let law = AdaptiveSuperTwisting::with_joint_gains(params, gains)?;
    /// // At the start α = β = 0 and the integrals are 0, so a_re = k1 ⊙ s.
    /// let a = law.acceleration(&Vector::<2>::new(0.1, 0.1));
    /// assert_eq!(a, Vector::<2>::new(15.0 * 0.1, 5.0 * 0.1));
    /// # Ok::<(), tethys_controllers::Error>(())
    /// ```
    ///
    /// # Errors
    ///
    /// [`Error::InvalidParameter`] from [`CnftAstaParams::validate`] or
    /// [`AstaJointGains::validate`].
    pub fn with_joint_gains(
        params: CnftAstaParams,
        gains: AstaJointGains<N>,
    ) -> Result<Self, Error> {
        params.validate()?;
        gains.validate()?;
        Ok(Self {
            gains,
            alpha: gains.alpha0,
            beta: gains.beta0,
            ..Self::from_valid(params)
        })
    }

    fn from_valid(params: CnftAstaParams) -> Self {
        Self {
            params,
            gains: AstaJointGains::uniform(&params),
            adaptation_rate: params.omega1 * sqrt(0.5 * params.phi1),
            alpha: Vector::repeat(params.alpha0),
            beta: Vector::repeat(params.beta0),
            integral_normalized: Vector::zeros(),
            integral_s: Vector::zeros(),
        }
    }

    /// The parameters.
    #[must_use]
    pub fn params(&self) -> &CnftAstaParams {
        &self.params
    }

    /// The gains `k1`, `k2`, `α(0)`, `β(0)` in use, joint by joint.
    #[must_use]
    pub fn joint_gains(&self) -> &AstaJointGains<N> {
        &self.gains
    }

    /// The current `α`, per joint (equal entries with [`Adaptation::Scalar`]).
    #[must_use]
    pub fn alpha(&self) -> Vector<N> {
        self.alpha
    }

    /// The current `β`, per joint (equal entries with [`Adaptation::Scalar`]).
    #[must_use]
    pub fn beta(&self) -> Vector<N> {
        self.beta
    }

    /// The current normalised integral: `Σ_{j<k} Ts s_j/‖s_j‖` for
    /// [`BetaPlacement::OutsideIntegral`], `Σ_{j<k} Ts β_j ⊙ s_j/‖s_j‖` for
    /// [`BetaPlacement::InsideIntegral`].
    #[must_use]
    pub fn integral_normalized(&self) -> Vector<N> {
        self.integral_normalized
    }

    /// The current integral `Σ_{j<k} Ts s_j`.
    #[must_use]
    pub fn integral_s(&self) -> Vector<N> {
        self.integral_s
    }

    /// `α̇` of eq. (9) for the gain `alpha` driven by the magnitude `|s_i|` (or `‖s‖`).
    fn alpha_rate(&self, alpha: f64, magnitude: f64) -> f64 {
        if alpha > self.params.alpha_m {
            self.adaptation_rate * sign(magnitude - self.params.rho0)
        } else {
            self.params.r0
        }
    }

    /// One Euler step of `(α_i, β_i)` at the rate `rate`, clamped at zero; growth suppressed when
    /// `frozen`. `i < N` always (callers loop over `0..N`).
    fn step_gains(&mut self, i: usize, rate: f64, ts: f64, frozen: bool) {
        let rate = if frozen { rate.min(0.0) } else { rate };
        let alpha = self.alpha[i];
        let next_alpha = (alpha + ts * rate).max(0.0);
        self.beta[i] = (self.beta[i] + 2.0 * self.params.kappa * (next_alpha - alpha)).max(0.0);
        self.alpha[i] = next_alpha;
    }
}

impl<const N: usize> ReachingLaw<N> for AdaptiveSuperTwisting<N> {
    fn acceleration(&self, s: &Vector<N>) -> Vector<N> {
        let p = &self.params;
        let beta_term = match p.beta_placement {
            BetaPlacement::OutsideIntegral => self.beta.component_mul(&self.integral_normalized),
            BetaPlacement::InsideIntegral => self.integral_normalized,
        };
        self.alpha.component_mul(&normalized_pow(s, 0.5))
            + self.gains.k1.component_mul(s)
            + beta_term
            + self.gains.k2.component_mul(&self.integral_s)
    }

    /// One Euler step of eq. (9) and of the integrals. A step with a non-finite `s` or a `ts` that
    /// is not positive and finite is ignored, so the states can never become NaN (the controller
    /// rejects such input before it gets here).
    fn advance(&mut self, s: &Vector<N>, ts: f64, clipped: &Vector<N>) {
        if !(ts.is_finite() && ts > 0.0 && s.iter().all(|x| x.is_finite())) {
            return;
        }
        let unit = normalized_pow(s, 1.0);
        let frozen = clipped.zip_map(s, |c, si| c * si < 0.0);
        for i in 0..N {
            if frozen[i] {
                continue;
            }
            let g = match self.params.beta_placement {
                BetaPlacement::OutsideIntegral => unit[i],
                BetaPlacement::InsideIntegral => self.beta[i] * unit[i],
            };
            self.integral_normalized[i] += ts * g;
            self.integral_s[i] += ts * s[i];
        }
        match self.params.adaptation {
            Adaptation::PerJoint => {
                for i in 0..N {
                    let rate = self.alpha_rate(self.alpha[i], s[i].abs());
                    self.step_gains(i, rate, ts, frozen[i]);
                }
            }
            Adaptation::Scalar => {
                let rate = self.alpha_rate(self.alpha.amax(), norm(s));
                let any_frozen = frozen.iter().any(|f| *f);
                for i in 0..N {
                    self.step_gains(i, rate, ts, any_frozen);
                }
            }
        }
    }

    fn reset(&mut self) {
        self.alpha = self.gains.alpha0;
        self.beta = self.gains.beta0;
        self.integral_normalized = Vector::zeros();
        self.integral_s = Vector::zeros();
    }

    /// `alpha` and `beta`: `α` and `β` of eq. (9).
    fn states(&self) -> NamedStates<N> {
        NamedStates::new(&["alpha", "beta"], [self.alpha, self.beta])
    }

    fn compensates_disturbance_by_default(&self) -> bool {
        true
    }
}
