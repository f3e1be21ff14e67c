//! The reduced sliding dynamics (14) and the Lyapunov function `V1` of (16), for checking the
//! certificate along trajectories and pointwise.
//!
//! With `P = diag(p)` frozen and `D` the observer error of Assumption 4,
//!
//! ```text
//! ṡ = −α P s/‖s‖^{1/2} − k1 P s + P v + P D,      v̇ = −β s/‖s‖ − k2 s,            (14)
//! V1 = (2β + α²λ_M/2)‖s‖ + (k2 + k1²λ_M/2) sᵀs + vᵀPv
//!      + α k1 λ_M sᵀs/‖s‖^{1/2} − k1 sᵀPv − α vᵀPs/‖s‖^{1/2}.                      (16)
//! ```
//!
//! The terms `s/‖s‖^{1/2}` and `s/‖s‖` are taken as 0 at `s = 0` (NOTES 13); `V1` and (14) are
//! not differentiable there. Nothing here allocates.

use tethys_core::math::{norm, sqrt};
use tethys_core::{Vector, normalized_pow};

use crate::bounds::{GainBounds, Gains};

/// The reduced dynamics (14) and `V1` (16) for fixed bounds and gains, `N` joints.
///
/// ```
/// use tethys_core::Vector;
/// use tethys_gains::{GainBounds, Gains, ReducedSystem};
/// let sys = ReducedSystem::new(GainBounds::new(1.0, 1.5, 0.2)?, Gains::new(1.0, 25.0, 1.0, 100.0)?);
/// let (p, s, v) = (Vector::<2>::new(1.2, 1.4), Vector::<2>::new(0.3, -0.1), Vector::<2>::new(0.5, 2.0));
/// let d = sys.worst_disturbance(&p, &s, &v);
/// assert!((d.norm() - 0.2 * s.norm()).abs() < 1e-12); // ‖D‖ = δ‖s‖
/// assert!(sys.v1_derivative(&p, &s, &v, &d) < 0.0);
/// # Ok::<(), tethys_gains::Error>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ReducedSystem {
    bounds: GainBounds,
    gains: Gains,
}

impl ReducedSystem {
    /// The system for the given bounds (`λ_M` enters `V1`, `δ` the worst disturbance) and gains.
    #[must_use]
    pub fn new(bounds: GainBounds, gains: Gains) -> Self {
        Self { bounds, gains }
    }

    /// The bounds.
    #[must_use]
    pub fn bounds(&self) -> &GainBounds {
        &self.bounds
    }

    /// The gains.
    #[must_use]
    pub fn gains(&self) -> &Gains {
        &self.gains
    }

    fn coefficients(&self) -> (f64, f64, f64) {
        let g = &self.gains;
        let lmax = self.bounds.lambda_max();
        (
            2.0 * g.beta() + g.alpha() * g.alpha() / 2.0 * lmax,
            g.k2() + g.k1() * g.k1() / 2.0 * lmax,
            g.alpha() * g.k1() * lmax,
        )
    }

    /// `(ṡ, v̇)` of (14) with `P = diag(p)` and disturbance `d`.
    #[must_use]
    pub fn rhs<const N: usize>(
        &self,
        p: &Vector<N>,
        s: &Vector<N>,
        v: &Vector<N>,
        d: &Vector<N>,
    ) -> (Vector<N>, Vector<N>) {
        let g = &self.gains;
        let inner = -normalized_pow(s, 0.5) * g.alpha() - s * g.k1() + v + d;
        let sd = p.component_mul(&inner);
        let vd = -normalized_pow(s, 1.0) * g.beta() - s * g.k2();
        (sd, vd)
    }

    /// `V1(s, v)` of (16) with `P = diag(p)`.
    #[must_use]
    pub fn v1<const N: usize>(&self, p: &Vector<N>, s: &Vector<N>, v: &Vector<N>) -> f64 {
        let (c1, c2, c3) = self.coefficients();
        let g = &self.gains;
        let ns = norm(s);
        let pv = p.component_mul(v);
        let spv = s.dot(&pv);
        let root = sqrt(ns);
        let over_root = if ns > 0.0 { spv / root } else { 0.0 };
        c1 * ns + c2 * ns * ns + v.dot(&pv) + c3 * ns * root - g.k1() * spv - g.alpha() * over_root
    }

    /// `(∂V1/∂s, ∂V1/∂v)` at `s ≠ 0` (at `s = 0` the singular terms are dropped).
    #[must_use]
    pub fn v1_gradient<const N: usize>(
        &self,
        p: &Vector<N>,
        s: &Vector<N>,
        v: &Vector<N>,
    ) -> (Vector<N>, Vector<N>) {
        let (c1, c2, c3) = self.coefficients();
        let g = &self.gains;
        let ns = norm(s);
        let pv = p.component_mul(v);
        let ps = p.component_mul(s);
        if ns == 0.0 {
            return (-pv * g.k1(), pv * 2.0);
        }
        let root = sqrt(ns);
        let spv = s.dot(&pv);
        // ∂/∂s of vᵀPs/‖s‖^{1/2} = Pv/‖s‖^{1/2} − ½ (vᵀPs) s/‖s‖^{5/2}.
        let cross = pv / root - s * (0.5 * spv / (ns * ns * root));
        let gs = s * (c1 / ns + 2.0 * c2 + 1.5 * c3 / root) - pv * g.k1() - cross * g.alpha();
        let gv = pv * 2.0 - ps * g.k1() - ps * (g.alpha() / root);
        (gs, gv)
    }

    /// `V̇1` along (14) with disturbance `d`: `∂V1/∂s · ṡ + ∂V1/∂v · v̇` (frozen `P`).
    #[must_use]
    pub fn v1_derivative<const N: usize>(
        &self,
        p: &Vector<N>,
        s: &Vector<N>,
        v: &Vector<N>,
        d: &Vector<N>,
    ) -> f64 {
        let (gs, gv) = self.v1_gradient(p, s, v);
        let (sd, vd) = self.rhs(p, s, v, d);
        gs.dot(&sd) + gv.dot(&vd)
    }

    /// The disturbance allowed by Assumption 4 (`‖D‖ ≤ δ‖s‖`) that maximises `V̇1`:
    /// `D = δ‖s‖ P∇_sV1/‖P∇_sV1‖`, since `V̇1` is affine in `D` with slope `P∇_sV1`.
    #[must_use]
    pub fn worst_disturbance<const N: usize>(
        &self,
        p: &Vector<N>,
        s: &Vector<N>,
        v: &Vector<N>,
    ) -> Vector<N> {
        let (gs, _) = self.v1_gradient(p, s, v);
        let w = p.component_mul(&gs);
        let nw = norm(&w);
        if nw > 0.0 {
            w * (self.bounds.delta() * norm(s) / nw)
        } else {
            Vector::zeros()
        }
    }
}

/// `ζ = (‖s‖^{1/2}, ‖s‖, ‖v‖)` of the proof, with `‖ζ‖² = ‖s‖ + ‖s‖² + ‖v‖²`.
#[must_use]
pub fn zeta<const N: usize>(s: &Vector<N>, v: &Vector<N>) -> [f64; 3] {
    let ns = norm(s);
    [sqrt(ns), ns, norm(v)]
}
