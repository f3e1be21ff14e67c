//! Small mock components: a 2-DOF arm-like model, a 1-DOF oscillator, PD controllers, a crude
//! difference observer, and faulty components.

use tethys_controllers::{ControlContext, Controller, Error as ControlError, Telemetry};
use tethys_core::{JointState, Matrix, Vector};
use tethys_observers::{Error as ObserverError, Observer};
use tethys_plant::Dynamics;

/// A 2-DOF arm-like model: configuration-dependent SPD inertia, gravity-like and viscous terms.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Arm2 {
    pub(crate) mass: f64,
    pub(crate) damping: f64,
}

impl Arm2 {
    pub(crate) fn new() -> Self {
        Self {
            mass: 1.0,
            damping: 0.3,
        }
    }
}

impl Dynamics<2> for Arm2 {
    fn mass_matrix(&self, q: &Vector<2>) -> Matrix<2> {
        let c = q[1].cos();
        self.mass * Matrix::<2>::new(2.0 + c, 0.5 + 0.5 * c, 0.5 + 0.5 * c, 1.0)
    }
    fn coriolis_matrix(&self, _q: &Vector<2>, _qd: &Vector<2>) -> Matrix<2> {
        Matrix::<2>::zeros()
    }
    fn gravity(&self, q: &Vector<2>) -> Vector<2> {
        self.mass * 9.8 * Vector::<2>::new(q[0].cos(), 0.5 * (q[0] + q[1]).cos())
    }
    fn hydrodynamics(&self, _q: &Vector<2>, qd: &Vector<2>) -> Vector<2> {
        self.damping * qd
    }
}

/// `m q̈ + k q = τ`: a harmonic oscillator. With `cubic = true`, `m q̈ − q³ = τ` instead, which
/// blows up in finite time.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Oscillator {
    pub(crate) m: f64,
    pub(crate) k: f64,
    pub(crate) cubic: bool,
}

impl Dynamics<1> for Oscillator {
    fn mass_matrix(&self, _q: &Vector<1>) -> Matrix<1> {
        Matrix::<1>::new(self.m)
    }
    fn coriolis_matrix(&self, _q: &Vector<1>, _qd: &Vector<1>) -> Matrix<1> {
        Matrix::<1>::zeros()
    }
    fn gravity(&self, q: &Vector<1>) -> Vector<1> {
        if self.cubic {
            Vector::<1>::new(-q[0] * q[0] * q[0])
        } else {
            self.k * q
        }
    }
}

/// A model whose inertia is not positive definite for q > 0.5 (a faulty plant).
#[derive(Clone, Copy, Debug)]
pub(crate) struct BadInertia;

impl Dynamics<1> for BadInertia {
    fn mass_matrix(&self, q: &Vector<1>) -> Matrix<1> {
        Matrix::<1>::new(0.5 - q[0])
    }
    fn coriolis_matrix(&self, _q: &Vector<1>, _qd: &Vector<1>) -> Matrix<1> {
        Matrix::<1>::zeros()
    }
    fn gravity(&self, _q: &Vector<1>) -> Vector<1> {
        Vector::<1>::zeros()
    }
}

/// `τ = M0(q) (q̈_d − kp e − kd ė − Δ̂) + h0(q, q̇)`: computed torque with optional Δ̂
/// compensation. A negative `kp` makes it unstable.
#[derive(Clone, Debug)]
pub(crate) struct ComputedTorque<P> {
    pub(crate) nominal: P,
    pub(crate) kp: f64,
    pub(crate) kd: f64,
    pub(crate) last_s: Vector<2>,
}

impl<P: Dynamics<2>> ComputedTorque<P> {
    pub(crate) fn new(nominal: P, kp: f64, kd: f64) -> Self {
        Self {
            nominal,
            kp,
            kd,
            last_s: Vector::zeros(),
        }
    }
}

impl<P: Dynamics<2>> Controller<2> for ComputedTorque<P> {
    fn step(&mut self, ctx: &ControlContext<2>) -> Result<Vector<2>, ControlError> {
        let e = ctx.state.q - ctx.reference.q;
        let ed = ctx.state.qd - ctx.reference.qd;
        self.last_s = ed + e;
        let dhat = ctx.disturbance.unwrap_or_else(Vector::zeros);
        let v = ctx.reference.qdd - self.kp * e - self.kd * ed - dhat;
        Ok(self
            .nominal
            .inverse_dynamics(&ctx.state.q, &ctx.state.qd, &v))
    }
    fn reset(&mut self) {
        self.last_s = Vector::zeros();
    }
    fn telemetry(&self) -> Telemetry<2> {
        Telemetry {
            s: self.last_s,
            ..Telemetry::default()
        }
    }
}

/// `τ = −kp q − kd q̇` for one joint (no reference).
#[derive(Clone, Copy, Debug)]
pub(crate) struct Pd1 {
    pub(crate) kp: f64,
    pub(crate) kd: f64,
}

impl Controller<1> for Pd1 {
    fn step(&mut self, ctx: &ControlContext<1>) -> Result<Vector<1>, ControlError> {
        Ok(
            -self.kp * (ctx.state.q - ctx.reference.q)
                - self.kd * (ctx.state.qd - ctx.reference.qd),
        )
    }
}

/// A crude disturbance observer: `Δ̂_k = (q̇_k − q̇_{k−1}) / Ts − fd_0(y_{k−1}, τ_{k−1})`.
#[derive(Clone, Debug)]
pub(crate) struct DifferenceObserver<P> {
    pub(crate) nominal: P,
    previous: Option<(JointState<2>, Vector<2>)>,
    dhat: Vector<2>,
}

impl<P> DifferenceObserver<P> {
    pub(crate) fn new(nominal: P) -> Self {
        Self {
            nominal,
            previous: None,
            dhat: Vector::zeros(),
        }
    }
}

impl<P: Dynamics<2>> Observer<2> for DifferenceObserver<P> {
    fn reset(&mut self, _x0: &JointState<2>) {
        self.previous = None;
        self.dhat = Vector::zeros();
    }
    fn update(&mut self, y: &JointState<2>, tau: &Vector<2>, ts: f64) -> Result<(), ObserverError> {
        if let Some((py, ptau)) = self.previous {
            let a0 = self.nominal.forward_dynamics(&py.q, &py.qd, &ptau)?;
            self.dhat = (y.qd - py.qd) / ts - a0;
        }
        self.previous = Some((*y, *tau));
        Ok(())
    }
    fn disturbance(&self) -> Option<Vector<2>> {
        Some(self.dhat)
    }
}

/// Zero torque.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Zero;

impl<const N: usize> Controller<N> for Zero {
    fn step(&mut self, _ctx: &ControlContext<N>) -> Result<Vector<N>, ControlError> {
        Ok(Vector::zeros())
    }
}

/// What a faulty controller does from sample `from_k` on.
#[derive(Clone, Copy, Debug)]
pub(crate) enum Fault {
    Nan,
    Error,
    /// The controller's own arithmetic overflows (`NonFiniteOutput`).
    Overflow,
}

/// Zero torque until `from_k`, then NaN or an error.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Faulty {
    pub(crate) from_k: u64,
    pub(crate) fault: Fault,
    pub(crate) k: u64,
}

impl<const N: usize> Controller<N> for Faulty {
    fn step(&mut self, _ctx: &ControlContext<N>) -> Result<Vector<N>, ControlError> {
        let k = self.k;
        self.k += 1;
        if k < self.from_k {
            return Ok(Vector::zeros());
        }
        match self.fault {
            Fault::Nan => Ok(Vector::from_element(f64::NAN)),
            Fault::Error => Err(ControlError::NonFinite { what: "mock" }),
            Fault::Overflow => Err(ControlError::NonFiniteOutput { what: "torque" }),
        }
    }
    fn reset(&mut self) {
        self.k = 0;
    }
}

/// An observer whose Δ̂ is NaN.
#[derive(Clone, Copy, Debug)]
pub(crate) struct NanObserver;

impl Observer<1> for NanObserver {
    fn reset(&mut self, _x0: &JointState<1>) {}
    fn update(
        &mut self,
        _y: &JointState<1>,
        _tau: &Vector<1>,
        _ts: f64,
    ) -> Result<(), ObserverError> {
        Ok(())
    }
    fn disturbance(&self) -> Option<Vector<1>> {
        Some(Vector::<1>::new(f64::NAN))
    }
}

/// The bits of every field of a sample, in a fixed order.
pub(crate) fn sample_bits<const N: usize>(s: &tethys_sim::Sample<N>) -> Vec<u64> {
    let mut bits = vec![s.k, s.t.to_bits()];
    let mut push = |v: &Vector<N>| bits.extend(v.iter().map(|x| x.to_bits()));
    for v in [
        &s.state.q,
        &s.state.qd,
        &s.measured.q,
        &s.measured.qd,
        &s.reference.q,
        &s.reference.qd,
        &s.reference.qdd,
        &s.tau,
        &s.telemetry.s,
        &s.telemetry.tau_eq,
        &s.telemetry.tau_re,
        &s.dtrue,
        &s.tau_ext,
    ] {
        push(v);
    }
    let states = &s.telemetry.states;
    for v in [&states.get("alpha"), &states.get("beta"), &s.dhat] {
        match v {
            Some(v) => {
                bits.push(1);
                bits.extend(v.iter().map(|x| x.to_bits()));
            }
            None => bits.push(0),
        }
    }
    bits
}
