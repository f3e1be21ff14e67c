//! The [`Trajectory`] trait (the desired motion `q_d(t)` of Assumption 2) and its implementations.

use crate::error::{SimError, check_finite};
use crate::sines::SineSeries;
use tethys_core::{Reference, Vector, math};

/// A desired trajectory: a pure function of time giving `(q_d, q̇_d, q̈_d)` (Assumption 2).
///
/// The loop samples it once per period, at `t_k`. Implementations must not allocate in
/// [`sample`](Trajectory::sample). The trait is dyn-compatible.
pub trait Trajectory<const N: usize> {
    /// The reference at time `t`, s.
    fn sample(&self, t: f64) -> Reference<N>;
}

/// Implements [`Trajectory`] for pointer types by forwarding every method to the pointee.
macro_rules! forward_trajectory {
    ($($pointer:ty),+) => {$(
        impl<const N: usize, T: Trajectory<N> + ?Sized> Trajectory<N> for $pointer {
            fn sample(&self, t: f64) -> Reference<N> {
                (**self).sample(t)
            }
        }
    )+};
}

forward_trajectory!(&T, Box<T>);

/// The paper's reference (Section 4), the same on every joint:
/// `q_d,i(t) = sin(0.5 t) + cos(0.15 t) − 1`, with analytic `q̇_d` and `q̈_d`.
///
/// ```
/// use tethys_sim::{PaperTrajectory, Trajectory};
/// let r = Trajectory::<2>::sample(&PaperTrajectory, 0.0);
/// assert_eq!(r.q[0], 0.0);
/// assert_eq!(r.qd[1], 0.5);
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct PaperTrajectory;

impl PaperTrajectory {
    /// `(q_d, q̇_d, q̈_d)` of one joint at `t`.
    #[must_use]
    pub fn joint(t: f64) -> (f64, f64, f64) {
        let (s1, c1) = math::sin_cos(0.5 * t);
        let (s2, c2) = math::sin_cos(0.15 * t);
        let q = s1 + c2 - 1.0;
        let qd = 0.5 * c1 - 0.15 * s2;
        let qdd = -0.25 * s1 - 0.0225 * c2;
        (q, qd, qdd)
    }
}

impl<const N: usize> Trajectory<N> for PaperTrajectory {
    fn sample(&self, t: f64) -> Reference<N> {
        let (q, qd, qdd) = Self::joint(t);
        Reference::new(
            Vector::from_element(q),
            Vector::from_element(qd),
            Vector::from_element(qdd),
        )
    }
}

/// A set point: `q_d` constant, `q̇_d = q̈_d = 0`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ConstantReference<const N: usize>(pub Vector<N>);

impl<const N: usize> Trajectory<N> for ConstantReference<N> {
    fn sample(&self, _t: f64) -> Reference<N> {
        Reference::hold(self.0)
    }
}

/// A step of the set point: `q_d = initial` for `t < t_step`, `target` from `t_step` on;
/// `q̇_d = q̈_d = 0` throughout (the step is not differentiated).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StepReference<const N: usize> {
    /// The set point before the step.
    pub initial: Vector<N>,
    /// The set point from `t_step` on (the brief's `final`, a reserved word in Rust).
    pub target: Vector<N>,
    /// The time of the step, s.
    pub t_step: f64,
}

impl<const N: usize> Trajectory<N> for StepReference<N> {
    fn sample(&self, t: f64) -> Reference<N> {
        Reference::hold(if t < self.t_step {
            self.initial
        } else {
            self.target
        })
    }
}

/// One sum of sines per joint: `q_d,i(t) = offset_i + Σ_j a_ij sin(ω_ij t + φ_ij)`, with
/// analytic derivatives.
///
/// ```
/// use tethys_sim::{SineSeries, SineTerm, SumOfSines, Trajectory};
/// let s = SineSeries::new(0.1, vec![SineTerm::new(0.2, 2.0, 0.0)]).unwrap();
/// let traj = SumOfSines::<2>::uniform(s);
/// let r = traj.sample(0.0);
/// assert_eq!(r.q[0], 0.1);
/// assert_eq!(r.qd[1], 0.4);
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct SumOfSines<const N: usize> {
    joints: [SineSeries; N],
}

impl<const N: usize> SumOfSines<N> {
    /// A trajectory with one series per joint.
    #[must_use]
    pub fn new(joints: [SineSeries; N]) -> Self {
        Self { joints }
    }

    /// The same series on every joint.
    #[must_use]
    pub fn uniform(series: SineSeries) -> Self {
        Self::new(core::array::from_fn(|_| series.clone()))
    }

    /// The series of each joint.
    #[must_use]
    pub fn joints(&self) -> &[SineSeries; N] {
        &self.joints
    }
}

impl<const N: usize> Trajectory<N> for SumOfSines<N> {
    fn sample(&self, t: f64) -> Reference<N> {
        let mut r = Reference::hold(Vector::zeros());
        for (i, series) in self.joints.iter().enumerate() {
            let (q, qd, qdd) = series.evaluate(t);
            r.q[i] = q;
            r.qd[i] = qd;
            r.qdd[i] = qdd;
        }
        r
    }
}

impl<const N: usize> StepReference<N> {
    /// A step from `initial` to `target` at `t_step`.
    ///
    /// # Errors
    ///
    /// [`SimError::InvalidParameter`] if `t_step` or any set point is not finite.
    pub fn new(initial: Vector<N>, target: Vector<N>, t_step: f64) -> Result<Self, SimError> {
        check_finite("t_step", t_step)?;
        for v in initial.iter() {
            check_finite("initial", *v)?;
        }
        for v in target.iter() {
            check_finite("target", *v)?;
        }
        Ok(Self {
            initial,
            target,
            t_step,
        })
    }
}

#[cfg(test)]
mod tests;
