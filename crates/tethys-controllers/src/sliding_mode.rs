//! [`SlidingModeController`]: the one structure shared by all four controllers of the paper,
//! `τ = M0[ë_eq + q̈_d − f − Δ̂] − M0 a_re(s)`, and the names of the four controllers.

use crate::{
    AdaptiveSuperTwisting, CnftAstaParams, ControlContext, Controller, Error, ExponentialReaching,
    ReachingLaw, ReachingParams, Telemetry,
};
use tethys_core::{TrackingError, Vector};
use tethys_plant::Dynamics;
use tethys_surfaces::{Linear, Nftsm, Nsm, SlidingSurface};

/// A sliding-mode controller built from a nominal model `D`, a surface `S` and a reaching law `L`:
///
/// `τ = τ_eq + τ_re`,
/// `τ_eq = M0(q) [ë_eq(e, ė) + q̈_d − f(q, q̇) − Δ̂] = M0 (ë_eq + q̈_d − Δ̂) + h0(q, q̇)`,
/// `τ_re = −M0(q) a_re(s)`,
///
/// with `f = −M0⁻¹ h0` of eq. (2), `ë_eq` from the surface and `a_re` from the law. The four
/// controllers of the paper are this structure with different parts:
///
/// | name | surface | reaching law | paper |
/// |---|---|---|---|
/// | [`Smc`] | [`Linear`] | [`ExponentialReaching`] | Controller 1, (A2) |
/// | [`Nsmc`] | [`Nsm`] | [`ExponentialReaching`] | Controller 2, (A3) with NOTES 9 |
/// | [`Nftsmc`] | [`Nftsm`] | [`ExponentialReaching`] | Controller 3, (A4)–(A6) |
/// | [`CnftAsta`] | any, [`Nftsm`] in the paper | [`AdaptiveSuperTwisting`] | proposed, (8)–(9) |
///
/// # Options
///
/// - **Disturbance compensation**: `Δ̂` (`ctx.disturbance`, rad/s²) is subtracted inside the
///   bracket when the option is on and an estimate is given. It is on by default for CNFT-ASTA
///   (eq. (8)) and off for the baselines (Appendix B); any controller can be switched with
///   [`with_disturbance_compensation`](Self::with_disturbance_compensation) for ablations.
/// - **Torque limit**: [`with_torque_limit`](Self::with_torque_limit) clips each joint's torque to
///   `[−limit_i, limit_i]` (off by default). The law is told which joints were clipped and in which
///   direction, so that integral states do not wind up (see [`AdaptiveSuperTwisting`]).
///
/// # Discrete time (NOTES 21)
///
/// [`step`](Controller::step) computes `τ_k` from `x_k`, `Δ̂_k` and the law's current states, then
/// advances the law by one forward-Euler step of `ctx.ts` using `s_k`. An invalid context or a
/// non-finite torque returns an error and leaves every state untouched.
///
/// # Example
///
/// ```
/// use tethys_controllers::{ControlContext, Controller, Smc};
/// use tethys_core::{JointState, Matrix, Reference, Vector};
/// use tethys_plant::Dynamics;
///
/// // A unit point mass on a line, no gravity.
/// struct Mass;
/// impl Dynamics<1> for Mass {
///     fn mass_matrix(&self, _q: &Vector<1>) -> Matrix<1> { Matrix::<1>::new(1.0) }
///     fn coriolis_matrix(&self, _q: &Vector<1>, _qd: &Vector<1>) -> Matrix<1> { Matrix::<1>::zeros() }
///     fn gravity(&self, _q: &Vector<1>) -> Vector<1> { Vector::<1>::zeros() }
/// }
///
/// let mut smc = Smc::paper(Mass);
/// let ctx = ControlContext {
///     t: 0.0,
///     ts: 1e-3,
///     state: JointState::new(Vector::<1>::new(0.1), Vector::<1>::zeros()),
///     reference: Reference::hold(Vector::<1>::zeros()),
///     disturbance: None,
/// };
/// // s = ė + σ0 e = 0.1: τ = −σ0 ė − k s − (γ + η) = −2 − 2.1.
/// let tau = smc.step(&ctx)?;
/// assert!((tau[0] + 4.1).abs() < 1e-12);
/// assert!(smc.telemetry().states.is_empty());
/// # Ok::<(), tethys_controllers::Error>(())
/// ```
#[derive(Clone, Debug)]
pub struct SlidingModeController<D, S, L, const N: usize> {
    model: D,
    surface: S,
    law: L,
    compensate_disturbance: bool,
    torque_limit: Option<Vector<N>>,
    telemetry: Telemetry<N>,
}

/// A controller with the exponential reaching law `k s + (γ + η) sgn(s)` on any surface: the
/// common form of the baselines (A2), (A3), (A4)–(A6).
pub type ExponentialReachingSmc<D, S, const N: usize> =
    SlidingModeController<D, S, ExponentialReaching, N>;

/// Controller 1 of the paper, the conventional SMC (A2): linear surface `s = ė + σ0 e`.
pub type Smc<D, const N: usize> = ExponentialReachingSmc<D, Linear, N>;

/// Controller 2 of the paper, the NSM controller (A3): `s = e + σ'0 ė^[l'/p']`, with the
/// equivalent coefficient `p'/(σ'0 l')` (NOTES 9).
pub type Nsmc<D, const N: usize> = ExponentialReachingSmc<D, Nsm, N>;

/// Controller 3 of the paper, the NFTSM controller (A4)–(A6): the surface (6) (NOTES 10).
pub type Nftsmc<D, const N: usize> = ExponentialReachingSmc<D, Nftsm, N>;

/// The proposed CNFT-ASTA controller, eq. (8) with the adaptive law (9), on the surface `S`
/// ([`Nftsm`] in the paper).
pub type CnftAsta<D, S, const N: usize> = SlidingModeController<D, S, AdaptiveSuperTwisting<N>, N>;

impl<D, S, L, const N: usize> SlidingModeController<D, S, L, N>
where
    D: Dynamics<N>,
    S: SlidingSurface<N>,
    L: ReachingLaw<N>,
{
    /// A controller from its nominal model, surface and reaching law, without a torque limit and
    /// with the law's default for disturbance compensation.
    #[must_use]
    pub fn new(model: D, surface: S, law: L) -> Self {
        let compensate_disturbance = law.compensates_disturbance_by_default();
        Self {
            model,
            surface,
            law,
            compensate_disturbance,
            torque_limit: None,
            telemetry: Telemetry::default(),
        }
    }

    /// Turns the subtraction of the observer's `Δ̂` on or off.
    #[must_use]
    pub fn with_disturbance_compensation(mut self, on: bool) -> Self {
        self.compensate_disturbance = on;
        self
    }

    /// Clips the torque of joint `i` to `[−limit_i, limit_i]`, N·m, with conditional integration
    /// of the law's integral states.
    ///
    /// # Errors
    ///
    /// [`Error::InvalidParameter`] named `torque_limit` unless every component is positive (an
    /// infinite component means that joint is not limited).
    pub fn with_torque_limit(mut self, limit: Vector<N>) -> Result<Self, Error> {
        if let Some(bad) = limit.iter().find(|x| x.is_nan() || **x <= 0.0) {
            return Err(Error::InvalidParameter {
                name: "torque_limit",
                value: *bad,
                reason: "every component must be positive",
            });
        }
        self.torque_limit = Some(limit);
        Ok(self)
    }

    /// The nominal model `M0`, `h0`.
    #[must_use]
    pub fn model(&self) -> &D {
        &self.model
    }

    /// The sliding surface.
    #[must_use]
    pub fn surface(&self) -> &S {
        &self.surface
    }

    /// The reaching law and its states.
    #[must_use]
    pub fn reaching_law(&self) -> &L {
        &self.law
    }

    /// Whether `Δ̂` is subtracted when given.
    #[must_use]
    pub fn compensates_disturbance(&self) -> bool {
        self.compensate_disturbance
    }

    /// The per-joint torque limit, if any, N·m.
    #[must_use]
    pub fn torque_limit(&self) -> Option<Vector<N>> {
        self.torque_limit
    }

    /// `τ_k` and the torque-limit flags (`±1` where clipped), from a validated context.
    fn torque(
        &self,
        ctx: &ControlContext<N>,
    ) -> Result<(Vector<N>, Vector<N>, Telemetry<N>), Error> {
        let err = TrackingError::between(&ctx.state, &ctx.reference);
        let surface = self.surface.evaluate(&err);
        if !all_finite(&surface.s) {
            return Err(Error::NonFiniteOutput {
                what: "sliding variable",
            });
        }
        let (m0, h0) = self.model.mass_and_bias(&ctx.state.q, &ctx.state.qd);
        let mut acceleration = surface.equivalent_acceleration + ctx.reference.qdd;
        if let (true, Some(d)) = (self.compensate_disturbance, ctx.disturbance) {
            acceleration -= d;
        }
        let tau_eq = m0 * acceleration + h0;
        let tau_re = -(m0 * self.law.acceleration(&surface.s));
        let unclipped = tau_eq + tau_re;
        if !all_finite(&unclipped) {
            return Err(Error::NonFiniteOutput { what: "torque" });
        }
        let (tau, clipped) = clip(&unclipped, self.torque_limit.as_ref());
        let telemetry = Telemetry {
            s: surface.s,
            tau_eq,
            tau_re,
            states: self.law.states(),
        };
        Ok((tau, clipped, telemetry))
    }
}

impl<D, S, L, const N: usize> Controller<N> for SlidingModeController<D, S, L, N>
where
    D: Dynamics<N>,
    S: SlidingSurface<N>,
    L: ReachingLaw<N>,
{
    /// Computes `τ_k` (clipped if a limit is set), records the telemetry (`τ_eq`, `τ_re` before
    /// clipping; `α`, `β` as used), then advances the law by `ctx.ts` with `s_k`.
    fn step(&mut self, ctx: &ControlContext<N>) -> Result<Vector<N>, Error> {
        check_context(ctx)?;
        let (tau, clipped, telemetry) = self.torque(ctx)?;
        self.law.advance(&telemetry.s, ctx.ts, &clipped);
        self.telemetry = telemetry;
        Ok(tau)
    }

    fn reset(&mut self) {
        self.law.reset();
        self.telemetry = Telemetry::default();
    }

    fn telemetry(&self) -> Telemetry<N> {
        self.telemetry
    }
}

/// Defines `paper(model)` for a controller whose parts all have a `paper()`.
macro_rules! paper_constructor {
    ($alias:ident, $surface:ident, $law:ident, $what:literal) => {
        impl<D: Dynamics<N>, const N: usize> $alias<D, N> {
            #[doc = concat!($what, " with Table 1's parameters and the nominal model `model`.")]
            #[must_use]
            pub fn paper(model: D) -> Self {
                Self::new(model, $surface::paper(), $law::paper())
            }
        }
    };
}

/// [`CnftAsta`] on the paper's surface (6).
type PaperCnftAsta<D, const N: usize> = CnftAsta<D, Nftsm, N>;

paper_constructor!(Smc, Linear, ExponentialReaching, "Controller 1 (A2)");
paper_constructor!(Nsmc, Nsm, ExponentialReaching, "Controller 2 (A3)");
paper_constructor!(Nftsmc, Nftsm, ExponentialReaching, "Controller 3 (A4)–(A6)");
paper_constructor!(
    PaperCnftAsta,
    Nftsm,
    AdaptiveSuperTwisting,
    "The proposed CNFT-ASTA controller (8)–(9) on the NFTSM surface (6)"
);

impl<D, S, const N: usize> ExponentialReachingSmc<D, S, N> {
    /// The reaching-law gains `k`, `γ`, `η`.
    #[must_use]
    pub fn params(&self) -> &ReachingParams {
        self.law.params()
    }
}

impl<D, S, const N: usize> CnftAsta<D, S, N> {
    /// The CNFT-ASTA parameters.
    #[must_use]
    pub fn params(&self) -> &CnftAstaParams {
        self.law.params()
    }

    /// The current adaptive gain `α`, per joint.
    #[must_use]
    pub fn alpha(&self) -> Vector<N> {
        self.law.alpha()
    }

    /// The current adaptive gain `β`, per joint.
    #[must_use]
    pub fn beta(&self) -> Vector<N> {
        self.law.beta()
    }

    /// The current normalised integral (see [`AdaptiveSuperTwisting::integral_normalized`]).
    #[must_use]
    pub fn integral_normalized(&self) -> Vector<N> {
        self.law.integral_normalized()
    }

    /// The current integral `Σ_{j<k} Ts s_j`.
    #[must_use]
    pub fn integral_s(&self) -> Vector<N> {
        self.law.integral_s()
    }
}

fn all_finite<const N: usize>(v: &Vector<N>) -> bool {
    v.iter().all(|x| x.is_finite())
}

/// Checks `ts > 0` and that every input is finite.
fn check_context<const N: usize>(ctx: &ControlContext<N>) -> Result<(), Error> {
    if !(ctx.ts.is_finite() && ctx.ts > 0.0) {
        return Err(Error::InvalidParameter {
            name: "ts",
            value: ctx.ts,
            reason: "the sample period must be positive and finite",
        });
    }
    let checks = [
        (ctx.t.is_finite(), "time"),
        (ctx.state.is_finite(), "joint state"),
        (
            all_finite(&ctx.reference.q)
                && all_finite(&ctx.reference.qd)
                && all_finite(&ctx.reference.qdd),
            "reference",
        ),
        (
            ctx.disturbance.as_ref().is_none_or(all_finite),
            "disturbance estimate",
        ),
    ];
    match checks.iter().find(|(ok, _)| !ok) {
        Some((_, what)) => Err(Error::NonFinite { what }),
        None => Ok(()),
    }
}

/// `u` clipped to `[−limit, limit]` per joint, and `±1` where it was clipped (0 elsewhere).
fn clip<const N: usize>(u: &Vector<N>, limit: Option<&Vector<N>>) -> (Vector<N>, Vector<N>) {
    let Some(limit) = limit else {
        return (*u, Vector::zeros());
    };
    let tau = u.zip_map(limit, |x, l| x.clamp(-l, l));
    let flags = u.zip_map(limit, |x, l| {
        if x > l {
            1.0
        } else if x < -l {
            -1.0
        } else {
            0.0
        }
    });
    (tau, flags)
}
