//! Sliding surfaces for Tethys: the [`SlidingSurface`] trait and the three surfaces of the paper,
//! [`Linear`] (Controller 1, (A2)), [`Nsm`] (Controller 2, (A3)) and [`Nftsm`] (eq. (6), used by
//! Controller 3 and the proposed CNFT-ASTA controller).
//!
//! Every surface is decoupled per joint and reports, besides `s`, the two parts of its derivative
//! along the motion,
//!
//! `ṡ = gain ⊙ (ë − ë_eq)`,  with `ë = q̈ − q̈_d`,
//!
//! where `gain` is the diagonal of `∂ṡ/∂ë` (the matrix `P` of eq. (13) for NFTSM) and `ë_eq` is the
//! error acceleration that holds `ṡ = 0`. A controller builds its equivalent control from `ë_eq`
//! alone, so it never divides by `gain`, which vanishes at `ė_i = 0` for the terminal surfaces:
//! that is what makes them nonsingular. Every output is finite for every finite input whose true
//! value is representable (NOTES 13).
//!
//! [`PerJoint`] puts a different surface on each joint (per-joint coefficients).
//!
//! Parameters are validated once, in the constructors: the exponent [`Exponent`] must satisfy
//! `1 < l/p < 2`, and NFTSM needs `φ > l/p`. Table 1's literal `l = 7, p = 9` is rejected with a
//! message that points to `9/7` (NOTES 8). The crate is `no_std` (disable the default `std`
//! feature); `alloc` (on with `std`) adds [`SlidingSurface`] for `Box<T>`.
//!
//! # Example
//!
//! ```
//! use tethys_core::{TrackingError, Vector};
//! use tethys_surfaces::{Exponent, Nftsm, SlidingSurface};
//!
//! // Eq. (6) with Table 1's parameters, read with l/p = 9/7.
//! let surface = Nftsm::new(1.0, 1.0, 1.3, Exponent::from_odd(9, 7)?)?;
//! assert_eq!(surface, Nftsm::paper());
//!
//! let err = TrackingError::new(Vector::<2>::new(0.15, -0.1), Vector::<2>::new(0.0, 0.4));
//! let v = surface.evaluate(&err);
//! // ṡ = gain ⊙ (ë − ë_eq): with ë = ë_eq the surface does not move.
//! assert!(v.gain[0] == 0.0 && v.gain[1] > 0.0);
//! assert!(v.s.iter().chain(v.equivalent_acceleration.iter()).all(|x| x.is_finite()));
//!
//! // Table 1 as printed (l = 7, p = 9) breaks 1 < l/p < 2.
//! let printed = Exponent::from_odd(7, 9).unwrap_err();
//! assert!(printed.to_string().contains("9/7"));
//! // φ must exceed l/p.
//! assert!(Nftsm::new(1.0, 1.0, 1.2, Exponent::paper()).is_err());
//! # Ok::<(), tethys_surfaces::Error>(())
//! ```
#![cfg_attr(not(feature = "std"), no_std)]
#![deny(missing_docs)]

#[cfg(feature = "alloc")]
extern crate alloc;

mod error;
mod exponent;
mod linear;
mod per_joint;
mod surface;
mod terminal;

pub use error::Error;
pub(crate) use error::check_positive;
pub use exponent::Exponent;
pub use linear::Linear;
pub use per_joint::PerJoint;
pub use surface::{SlidingSurface, SurfaceValue};
pub use terminal::{Nftsm, Nsm};
