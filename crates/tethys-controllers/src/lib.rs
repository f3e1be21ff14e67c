//! Controllers for Tethys: the [`Controller`] trait, the proposed CNFT-ASTA controller (eq. (8)–(9))
//! and the SMC, NSM and NFTSM baselines of Appendix B ((A2)–(A6)).
//!
//! All four controllers share one structure, [`SlidingModeController`]: a nominal model
//! `D: Dynamics<N>`, a sliding surface `S: SlidingSurface<N>` and a [`ReachingLaw`] `L`,
//!
//! `τ = M0(q) [ë_eq + q̈_d − f − Δ̂] − M0(q) a_re(s)`,  with `M0 (−f) = h0(q, q̇)`.
//!
//! The baselines use the [`ExponentialReaching`] law `k s + (γ + η) sgn(s)` and are named [`Smc`]
//! (Controller 1), [`Nsmc`] (Controller 2) and [`Nftsmc`] (Controller 3); the proposed controller
//! [`CnftAsta`] uses the continuous [`AdaptiveSuperTwisting`] law, with per-joint or scalar
//! adaptation ([`Adaptation`], NOTES 11) and `β` outside or inside its integral ([`BetaPlacement`],
//! NOTES 12). Every controller can compensate the observer's `Δ̂` and clip its torque, with
//! conditional integration against windup.
//!
//! Within a sample period the order is fixed (NOTES 21): `τ_k` is computed from `x_k` and the
//! current integrals and gains, and only then do they advance by one forward-Euler step of `Ts`
//! using `s_k`. Nothing allocates, and every output is finite or a typed [`Error`]. The crate is
//! `no_std` (disable the default `std` feature); `alloc` (on with `std`) adds [`Controller`] for
//! `Box<T>`, and `serde` (Serialize, Deserialize, no_std) covers [`CnftAstaParams`],
//! [`ReachingParams`], [`Adaptation`] and [`BetaPlacement`], spelled as in scenario files.
//!
//! # Example
//!
//! CNFT-ASTA with Table 1's parameters, on a unit-mass double integrator per joint:
//!
//! ```
//! use tethys_controllers::{CnftAsta, ControlContext, Controller};
//! use tethys_core::{JointState, Matrix, Reference, Vector};
//! use tethys_plant::Dynamics;
//!
//! struct UnitMasses;
//! impl Dynamics<2> for UnitMasses {
//!     fn mass_matrix(&self, _q: &Vector<2>) -> Matrix<2> { Matrix::<2>::identity() }
//!     fn coriolis_matrix(&self, _q: &Vector<2>, _qd: &Vector<2>) -> Matrix<2> { Matrix::<2>::zeros() }
//!     fn gravity(&self, _q: &Vector<2>) -> Vector<2> { Vector::<2>::zeros() }
//! }
//!
//! let mut controller = CnftAsta::paper(UnitMasses);
//! let ts = 1e-3;
//! let mut state = JointState::new(Vector::<2>::new(0.15, -0.1), Vector::<2>::zeros());
//! for k in 0..5 {
//!     let ctx = ControlContext {
//!         t: k as f64 * ts,
//!         ts,
//!         state,
//!         reference: Reference::hold(Vector::<2>::zeros()),
//!         disturbance: Some(Vector::<2>::zeros()),
//!     };
//!     let tau = controller.step(&ctx)?;
//!     // α is reported as used at t_k; it starts at α0 = 0 and grows at r0 = 0.5 while α ≤ α_m.
//!     let alpha = controller.telemetry().states.get("alpha").unwrap();
//!     assert!((alpha[0] - 0.5 * ts * k as f64).abs() < 1e-15);
//!     // Semi-implicit Euler for the unit masses (q̈ = τ).
//!     state.qd += ts * tau;
//!     state.q += ts * state.qd;
//! }
//! assert!(state.q[0] < 0.15 && state.q[1] > -0.1); // moving towards the reference
//! # Ok::<(), tethys_controllers::Error>(())
//! ```
#![cfg_attr(not(feature = "std"), no_std)]
#![deny(missing_docs)]

#[cfg(feature = "alloc")]
extern crate alloc;

mod asta;
mod controller;
mod error;
mod reaching;
mod sliding_mode;

pub use asta::{Adaptation, AdaptiveSuperTwisting, AstaJointGains, BetaPlacement, CnftAstaParams};
pub use controller::{ControlContext, Controller, MAX_NAMED_STATES, NamedStates, Telemetry};
pub use error::Error;
pub use reaching::{ExponentialReaching, PerJointLaw, ReachingLaw, ReachingParams};
pub use sliding_mode::{
    CnftAsta, ExponentialReachingSmc, Nftsmc, Nsmc, SlidingModeController, Smc,
};

/// Controller 2 (A3) under the paper's short name: the same type as [`Nsmc`]. Its surface is
/// `tethys_surfaces::Nsm`; within code that imports both crates, `Nsmc` reads unambiguously.
pub type Nsm<D, const N: usize> = Nsmc<D, N>;

/// Controller 3 (A4)–(A6) under the paper's short name: the same type as [`Nftsmc`]. Its surface
/// is `tethys_surfaces::Nftsm`; within code that imports both crates, `Nftsmc` reads
/// unambiguously.
pub type Nftsm<D, const N: usize> = Nftsmc<D, N>;
