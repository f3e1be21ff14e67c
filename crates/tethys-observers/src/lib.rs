//! Observers for Tethys: the [`Observer`] trait, [`NoObserver`] and the higher-order
//! super-twisting disturbance observer [`Hostdo`] of Section 3.1.
//!
//! An observer runs once per sample period, after the controller has read its estimate `Δ̂`
//! (NOTES 21); the controller's feedback is the measured state, never the observer's. It sees
//! only the measured state, the applied torque and its own nominal model, never the true plant.
//! The crate is `no_std` (disable the default `std` feature); `alloc` (on with `std`) adds
//! [`Observer`] for `Box<T>`, and `serde` covers [`DisturbanceOutput`] (`"x3"`, `"x3+z2"`).
//!
//! # HOSTDO, eq. (4)–(5)
//!
//! The plant is written as eq. (2), `ẋ1 = x2`, `ẋ2 = M0⁻¹(x1) u + f(x1, x2) + Δ`, with
//! `f = M0⁻¹(−C0 x2 − G0 − τ_w0)` from the nominal model and `Δ` whatever is left over
//! (NOTES 7). With `x3 = Δ`, `x4 = Δ̇` and `ε1 = x1 − x̂1`, the observer is
//!
//! ```text
//! x̂1' = x̂2 + ζ1 ε1^[3/4]
//! x̂2' = x̂3 + M0⁻¹(x1) u + f(x1, x2) + ζ2 ε1^[1/2]
//! x̂3' = x̂4 + ζ3 ε1^[1/4]
//! x̂4' = ζ4 sgn(ε1)
//! ```
//!
//! where `v^[r] = |v|^r sign(v)` per component, with `sign(0) = 0` (NOTES 13). Since `f` and
//! `M0⁻¹u` are evaluated at the measured `(q, q̇)` (NOTES 15), the errors `εi = xi − x̂i` obey
//! eq. (5) exactly: a third-order super-twisting (Levant) differentiator error system, driven by
//! `Δ̈`, that converges in finite time when `ζ4` exceeds `|Δ̈|` and the gains are suitably spaced.
//! The reported estimate is `Δ̂ = x̂3` (NOTES 14); [`DisturbanceOutput`] selects the alternative
//! `x̂3 + ζ2 ε1^[1/2]`. The paper's printed `Δ̂ = −ζ2 ε1^[1/2] + v1` is the negative of that
//! alternative, and is not offered.
//!
//! # Accuracy of the sampled observer
//!
//! [`Hostdo::update`](Observer::update) takes one forward-Euler step of `Ts` (NOTES 21). What the
//! sampled observer converges to follows from two facts.
//!
//! 1. **The Euler reference.** With `q_k` the samples of the true motion, `A_k = q̈(t_k)` and
//!    `a_k = M0⁻¹u_k + f(x_k)` the model's acceleration, the sequence
//!    `x̂1* = q_k`, `x̂2* = (q_{k+1} − q_k)/Ts`, `x̂3* = (q_{k+2} − 2q_{k+1} + q_k)/Ts² − a_k`,
//!    `x̂4* = (x̂3*_{k+1} − x̂3*_k)/Ts` satisfies the Euler recursion exactly, with zero
//!    `z1..z3` and `w_k = (x̂4*_{k+1} − x̂4*_k)/Ts → Δ̈` in place of `z4`. The errors
//!    `e_i = x̂i* − x̂i` (so `e1 = ε1`) obey the Euler discretisation of eq. (5),
//!    `e1⁺ = e1 + Ts(e2 − ζ1 e1^[3/4])`, …, `e4⁺ = e4 + Ts(w_k − ζ4 sgn(e1))`.
//! 2. **Homogeneity.** The substitution `e_i = Ts^{5−i} η_i` removes `Ts` from that map. Hence if
//!    the `Ts`-free map has the attractor `|η_i| ≤ μ_i(ζ, L)` for `|w| ≤ L`, then
//!    `|e_i| ≤ μ_i Ts^{5−i}`: `|q − x̂1| ≤ μ1 Ts⁴`, and `x̂3` sits within `μ3 Ts²` of `x̂3*`.
//!
//! Since `x̂3*_k − Δ_k = A_{k+1} − A_k + Ts² Ä/12 + …` (for a plant input continuous in time),
//! after the transient
//!
//! ```text
//! |q_k − x̂1,k| ≤ μ1 Ts⁴,
//! |Δ̂_k − Δ_k − (A_{k+1} − A_k)| ≤ (μ3 + |Ä|/12) Ts²,   so   |Δ̂_k − Δ_k| ≤ Ts·sup|q⃛| + O(Ts²).
//! ```
//!
//! The disturbance estimate is thus first order in `Ts`: `x̂3` estimates `Δ` plus one sample's
//! change of the total acceleration. A torque held over the period (zero-order hold) adds
//! `M0⁻¹(u_{k+1} − u_k)/2` to that lag.
//!
//! For the paper's gains `ζ = (8, 22, 8, 2)` and `|w| ≤ 1.5`, the `Ts`-free map gives
//! `μ1 ≈ 65–82` and `μ3 ≈ 40–160`: a discretisation limit cycle that persists even at `w = 0`. The
//! tests use `μ1 = 100` and `μ3 = 250`, with a factor 2 of margin.
//!
//! The precondition is on `w`, not only on `Δ̈`. Expanding the reference gives
//! `w ≈ Δ̈ + Ts·a⃛`, with `a⃛` the third derivative of the model acceleration along the motion. So a
//! fast motion can break the sliding regime of the sampled observer even when `|Δ̈| < ζ4`, and more
//! easily at larger `Ts`. From `x̂3 = 0`, the transient lasts longer for a larger `|Δ(0)|`
//! (like `√|Δ(0)|`, by homogeneity).

//! # Example
//!
//! A unit inertia with viscous friction, `q̈ = τ − 0.5 q̇ + Δ`, pushed by a sine torque and a
//! constant disturbance `Δ = 0.7 rad/s²` that the nominal model does not know. After 4 s the
//! estimate `Δ̂ = x̂3` has converged to within the `Ts·sup|q⃛|` lag:
//!
//! ```
//! use tethys_core::{JointState, Matrix, Vector, math};
//! use tethys_observers::{Hostdo, HostdoGains, Observer};
//! use tethys_plant::Dynamics;
//!
//! struct Damped;
//! impl Dynamics<1> for Damped {
//!     fn mass_matrix(&self, _q: &Vector<1>) -> Matrix<1> { Matrix::<1>::identity() }
//!     fn coriolis_matrix(&self, _q: &Vector<1>, _qd: &Vector<1>) -> Matrix<1> { Matrix::<1>::zeros() }
//!     fn gravity(&self, _q: &Vector<1>) -> Vector<1> { Vector::<1>::zeros() }
//!     fn hydrodynamics(&self, _q: &Vector<1>, qd: &Vector<1>) -> Vector<1> { qd * 0.5 }
//! }
//!
//! let delta = 0.7; // rad/s², unknown to the observer
//! let ts = 1e-3;
//! let torque = |t: f64| Vector::<1>::new(math::sin(t));
//! // The true plant: the nominal model plus Δ, integrated by 10 midpoint steps per sample, with
//! // the torque held over the sample.
//! let accel = |x: &JointState<1>, tau: &Vector<1>| {
//!     Damped.forward_dynamics(&x.q, &x.qd, tau).unwrap() + Vector::<1>::new(delta)
//! };
//!
//! let mut x = JointState::new(Vector::<1>::new(0.2), Vector::<1>::zeros());
//! let mut obs = Hostdo::new(Damped, HostdoGains::paper());
//! obs.reset(&x);
//! for k in 0..4000 {
//!     let tau = torque(k as f64 * ts);
//!     obs.update(&x, &tau, ts).unwrap();
//!     let h = ts / 10.0;
//!     for _ in 0..10 {
//!         let a = accel(&x, &tau);
//!         let mid = JointState::new(x.q + x.qd * (h / 2.0), x.qd + a * (h / 2.0));
//!         let a_mid = accel(&mid, &tau);
//!         x = JointState::new(x.q + mid.qd * h, x.qd + a_mid * h);
//!     }
//! }
//! let dhat = obs.disturbance().unwrap()[0];
//! assert!((dhat - delta).abs() < 1e-2, "Δ̂ = {dhat}");
//! assert!((obs.estimate().q - x.q).norm() < 1e-3);
//! ```
#![cfg_attr(not(feature = "std"), no_std)]
#![deny(missing_docs)]

#[cfg(feature = "alloc")]
extern crate alloc;

mod error;
mod hostdo;
mod observer;

pub use error::Error;
pub use hostdo::{DisturbanceOutput, Hostdo, HostdoGains};
pub use observer::{NoObserver, Observer};
