//! The [`Dynamics`] trait: an Euler–Lagrange arm in joint space, eq. (1).

use crate::{Error, TrigAnchor};
use tethys_core::{Matrix, Vector};

/// Joint-space dynamics of an `N`-joint arm in the form of eq. (1):
///
/// `M(q) q̈ + C(q, q̇) q̇ + G(q) + τ_w(q, q̇) = τ + τ_edis`.
///
/// Implementations are pure (`&self`): integrators evaluate them several times per step.
/// External disturbances `τ_edis` are not part of the plant; the simulation adds them.
///
/// The laws every implementation must satisfy, and which the property tests check:
/// - `mass_matrix` is symmetric positive definite;
/// - `Ṁ − 2C` is skew-symmetric;
/// - `gravity` is the gradient of a potential energy;
/// - the drag part of `hydrodynamics` is dissipative, `q̇ᵀ τ_D ≥ 0`.
///
/// A nominal model (Assumption 1) is simply another value of a `Dynamics` type, with other
/// parameters.
///
/// # Example
///
/// A frictionless pendulum of mass `m` at distance `l`, angle from the horizontal:
///
/// ```
/// use tethys_core::{Matrix, Vector};
/// use tethys_plant::Dynamics;
///
/// struct Pendulum { m: f64, l: f64, g: f64 }
///
/// impl Dynamics<1> for Pendulum {
///     fn mass_matrix(&self, _q: &Vector<1>) -> Matrix<1> {
///         Matrix::<1>::new(self.m * self.l * self.l)
///     }
///     fn coriolis_matrix(&self, _q: &Vector<1>, _qd: &Vector<1>) -> Matrix<1> {
///         Matrix::<1>::zeros()
///     }
///     fn gravity(&self, q: &Vector<1>) -> Vector<1> {
///         Vector::<1>::new(self.m * self.g * self.l * q[0].cos())
///     }
/// }
///
/// let p = Pendulum { m: 1.0, l: 1.0, g: 9.8 };
/// let q = Vector::<1>::new(0.0);
/// let qd = Vector::<1>::new(0.0);
/// // Holding the pendulum horizontal takes τ = m g l.
/// let tau = p.inverse_dynamics(&q, &qd, &Vector::<1>::zeros());
/// assert!((tau[0] - 9.8).abs() < 1e-12);
/// let qdd = p.forward_dynamics(&q, &qd, &Vector::<1>::zeros()).unwrap();
/// assert!((qdd[0] + 9.8).abs() < 1e-12);
/// ```
pub trait Dynamics<const N: usize> {
    /// The inertia matrix `M(q)`, kg·m².
    fn mass_matrix(&self, q: &Vector<N>) -> Matrix<N>;

    /// The Coriolis and centrifugal matrix `C(q, q̇)`, `N × N` (NOTES 2), chosen so that
    /// `Ṁ − 2C` is skew-symmetric.
    fn coriolis_matrix(&self, q: &Vector<N>, qd: &Vector<N>) -> Matrix<N>;

    /// The rigid-body gravity torque `G(q)`, N·m, without buoyancy.
    fn gravity(&self, q: &Vector<N>) -> Vector<N>;

    /// The hydrodynamic torque `τ_w = τ_D + τ_B` on the left-hand side of eq. (1), N·m.
    /// Defaults to zero (an arm in air).
    fn hydrodynamics(&self, q: &Vector<N>, qd: &Vector<N>) -> Vector<N> {
        let _ = (q, qd);
        Vector::zeros()
    }

    /// Joint friction `τ_f(q, q̇)` on the left-hand side of eq. (1), N·m (the paper's arm has
    /// none). Defaults to zero.
    fn friction(&self, q: &Vector<N>, qd: &Vector<N>) -> Vector<N> {
        let _ = (q, qd);
        Vector::zeros()
    }

    /// The bias torque `h(q, q̇) = C(q, q̇) q̇ + G(q) + τ_w(q, q̇) + τ_f(q, q̇)`, N·m.
    fn bias(&self, q: &Vector<N>, qd: &Vector<N>) -> Vector<N> {
        self.coriolis_matrix(q, qd) * qd
            + self.gravity(q)
            + self.hydrodynamics(q, qd)
            + self.friction(q, qd)
    }

    /// `M(q)` and `h(q, q̇)` together. Implementations may override it to share trigonometry
    /// between the terms; the result must equal `(mass_matrix(q), bias(q, qd))`.
    fn mass_and_bias(&self, q: &Vector<N>, qd: &Vector<N>) -> (Matrix<N>, Vector<N>) {
        (self.mass_matrix(q), self.bias(q, qd))
    }

    /// The torque that produces the acceleration `q̈`: `τ = M(q) q̈ + h(q, q̇)`.
    fn inverse_dynamics(&self, q: &Vector<N>, qd: &Vector<N>, qdd: &Vector<N>) -> Vector<N> {
        let (m, h) = self.mass_and_bias(q, qd);
        m * qdd + h
    }

    /// The acceleration under the torque `τ`: `q̈ = M(q)⁻¹ (τ − h(q, q̇))`, by Cholesky.
    ///
    /// # Errors
    ///
    /// [`Error::MassMatrixNotPositiveDefinite`] when the Cholesky factorisation of `M(q)` fails,
    /// for example for non-finite `q`.
    fn forward_dynamics(
        &self,
        q: &Vector<N>,
        qd: &Vector<N>,
        tau: &Vector<N>,
    ) -> Result<Vector<N>, Error> {
        let (m, h) = self.mass_and_bias(q, qd);
        let chol = m.cholesky().ok_or(Error::MassMatrixNotPositiveDefinite)?;
        Ok(chol.solve(&(tau - h)))
    }

    /// Whether [`forward_dynamics_near`](Self::forward_dynamics_near) uses its anchor. An
    /// integrator builds a [`TrigAnchor`] only for a model that does. Defaults to `false`.
    fn uses_trig_anchor(&self) -> bool {
        false
    }

    /// [`forward_dynamics`](Self::forward_dynamics) at `q`, where `anchor` holds the sines and
    /// cosines of the joint coordinates at a nearby configuration (for an integrator, the state
    /// at the start of the sample period or step). A model whose terms need `sin q_i`, `cos q_i`
    /// may take them from the anchor by angle addition ([`TrigAnchor::sin_cos`]) instead of
    /// calling `libm`; the result must equal `forward_dynamics(q, qd, tau)` to rounding (the
    /// anchor changes the last bits, never the model). The default ignores the anchor.
    ///
    /// # Errors
    ///
    /// As [`forward_dynamics`](Self::forward_dynamics).
    fn forward_dynamics_near(
        &self,
        anchor: &TrigAnchor<N>,
        q: &Vector<N>,
        qd: &Vector<N>,
        tau: &Vector<N>,
    ) -> Result<Vector<N>, Error> {
        let _ = anchor;
        self.forward_dynamics(q, qd, tau)
    }
}

/// Implements [`Dynamics`] for pointer types by forwarding every method to the pointee.
macro_rules! forward_dynamics {
    ($($pointer:ty),+) => {$(
        impl<const N: usize, T: Dynamics<N> + ?Sized> Dynamics<N> for $pointer {
            fn mass_matrix(&self, q: &Vector<N>) -> Matrix<N> {
                (**self).mass_matrix(q)
            }
            fn coriolis_matrix(&self, q: &Vector<N>, qd: &Vector<N>) -> Matrix<N> {
                (**self).coriolis_matrix(q, qd)
            }
            fn gravity(&self, q: &Vector<N>) -> Vector<N> {
                (**self).gravity(q)
            }
            fn hydrodynamics(&self, q: &Vector<N>, qd: &Vector<N>) -> Vector<N> {
                (**self).hydrodynamics(q, qd)
            }
            fn friction(&self, q: &Vector<N>, qd: &Vector<N>) -> Vector<N> {
                (**self).friction(q, qd)
            }
            fn bias(&self, q: &Vector<N>, qd: &Vector<N>) -> Vector<N> {
                (**self).bias(q, qd)
            }
            fn mass_and_bias(&self, q: &Vector<N>, qd: &Vector<N>) -> (Matrix<N>, Vector<N>) {
                (**self).mass_and_bias(q, qd)
            }
            fn inverse_dynamics(&self, q: &Vector<N>, qd: &Vector<N>, qdd: &Vector<N>) -> Vector<N> {
                (**self).inverse_dynamics(q, qd, qdd)
            }
            fn forward_dynamics(
                &self,
                q: &Vector<N>,
                qd: &Vector<N>,
                tau: &Vector<N>,
            ) -> Result<Vector<N>, Error> {
                (**self).forward_dynamics(q, qd, tau)
            }
            fn uses_trig_anchor(&self) -> bool {
                (**self).uses_trig_anchor()
            }
            fn forward_dynamics_near(
                &self,
                anchor: &TrigAnchor<N>,
                q: &Vector<N>,
                qd: &Vector<N>,
                tau: &Vector<N>,
            ) -> Result<Vector<N>, Error> {
                (**self).forward_dynamics_near(anchor, q, qd, tau)
            }
        }
    )+};
}

forward_dynamics!(&T);
#[cfg(feature = "alloc")]
forward_dynamics!(alloc::boxed::Box<T>);
