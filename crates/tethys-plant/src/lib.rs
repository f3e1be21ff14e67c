//! Plant models for Tethys: the [`Dynamics`] trait, the paper's 2-DOF underwater arm, and
//! N-joint serial chains with added mass, buoyancy, drag and a current ([`SerialChain`]), loaded
//! from URDF by [`urdf`] (feature `urdf`, std only; see `docs/chains.md`).
//!
//! The plant is the true system that the simulation integrates, and the nominal model
//! (Assumption 1) that controllers and observers use: both are values of a [`Dynamics`] type, the
//! nominal one with other parameters (for example [`TwoLinkParams::with_mass_factor`]). Every
//! model is an Euler–Lagrange arm in joint space, eq. (1):
//!
//! ```text
//! M(q) q̈ + C(q, q̇) q̇ + G(q) + τ_w(q, q̇) = τ + τ_edis,     τ_w = τ_D + τ_B,
//! ```
//!
//! with the hydrodynamic torque `τ_w` on the left-hand side, so that the drag dissipates,
//! `q̇ᵀ τ_D ≥ 0`. The external disturbance `τ_edis` is not part of the plant; the simulation adds it.
//!
//! The models of Section 4 (eq. (31), Appendix A, Table 1) are:
//! - [`TwoLinkArm`], the rigid arm in air, with point masses at the link tips and angles from the
//!   horizontal; `G1` uses `cos q1` (the printed `cos q2` is a typo);
//! - [`UnderwaterTwoLink`], the same arm submerged: buoyancy `τ_B = −(ρ_f/ρ_m) G(q)` and the normal
//!   drag of slender cylinders, integrated exactly along each link.
//!
//! Any other arm is a [`SerialChain<N>`](SerialChain): `N` revolute or prismatic joints with
//! full rigid inertias and per-link hydrodynamics, evaluated by the CRBA and the RNEA
//! ([`chain`]); the paper's arm as a chain equals [`UnderwaterTwoLink`] to rounding.
//!
//! The two-link models are built from [`TwoLinkParams`] (Table 1 is [`TwoLinkParams::paper`]) and validate it once,
//! in their constructors. The evaluation paths used by integrators, [`Dynamics::mass_and_bias`] and
//! [`Dynamics::forward_dynamics`], compute each sine and cosine once and solve the 2 × 2 system
//! explicitly; [`Dynamics::forward_dynamics_near`] takes the sines and cosines from a
//! [`TrigAnchor`] of a nearby configuration by angle addition. They do not allocate and do not
//! panic, and they agree with the plain path of the trait's default methods, [`Plain`], to
//! rounding (a test holds them to 1e-13).
//!
//! The crate is `no_std` with `default-features = false` (the default features `std` and `urdf`,
//! the std-only loader, are then off); all trigonometry goes through
//! [`tethys_core::math`]. Without std, `alloc` adds [`Dynamics`] for `Box<T>`, and `serde`
//! (Serialize, Deserialize) covers [`TwoLinkParams`] and the chain's description types.
//!
//! # Example
//!
//! The paper's submerged arm at `q = (0.3, −0.7)` rad, `q̇ = (0.8, −1.1)` rad/s, unactuated
//! (the worked example of the project's notes):
//!
//! ```
//! use tethys_core::Vector;
//! use tethys_plant::{Dynamics, UnderwaterTwoLink};
//!
//! let arm = UnderwaterTwoLink::paper();
//! let q = Vector::<2>::new(0.3, -0.7);
//! let qd = Vector::<2>::new(0.8, -1.1);
//!
//! let g = arm.gravity(&q);
//! assert!((g - Vector::<2>::new(94.0758660262, 30.5994883428)).amax() < 1e-9);
//! let drag = arm.drag_torque(&q, &qd);
//! assert!((drag - Vector::<2>::new(4.9946168944, 1.0478399148)).amax() < 1e-9);
//! assert!(qd.dot(&drag) > 0.0); // drag dissipates
//!
//! let qdd = arm.forward_dynamics(&q, &qd, &Vector::<2>::zeros())?;
//! assert!((qdd - Vector::<2>::new(-6.1793598796, 5.3255095390)).amax() < 1e-9);
//!
//! // The torque that produces this acceleration is zero again.
//! assert!(arm.inverse_dynamics(&q, &qd, &qdd).amax() < 1e-12);
//! # Ok::<(), tethys_plant::Error>(())
//! ```
#![cfg_attr(not(feature = "std"), no_std)]
#![deny(missing_docs)]

#[cfg(feature = "alloc")]
extern crate alloc;

mod anchor;
pub mod chain;
mod dynamics;
mod error;
mod params;
mod plain;
#[cfg(test)]
mod testkit;
mod two_link;
mod underwater;
#[cfg(feature = "urdf")]
pub mod urdf;

pub use anchor::TrigAnchor;
pub use chain::SerialChain;
pub use dynamics::Dynamics;
pub use error::Error;
pub use params::TwoLinkParams;
pub use plain::Plain;
pub use two_link::TwoLinkArm;
pub use underwater::UnderwaterTwoLink;
