//! Shared vocabulary of the Tethys workspace.
//!
//! Every other Tethys crate speaks in these terms: statically sized joint-space vectors and
//! matrices ([`Vector`], [`Matrix`]), the joint state `(q, q̇)` ([`JointState`]), the desired
//! trajectory sample `(q_d, q̇_d, q̈_d)` ([`Reference`]), the tracking error `(e, ė)`
//! ([`TrackingError`]), the signed power of Definition 1 of the paper,
//! `sig(x, r) = |x|^r sign(x)` ([`sig`], [`sig_vec`]), the safe normalisation `s / ‖s‖^r`
//! ([`normalized_pow`]) and the base error type ([`Error`]).
//!
//! The crate is `no_std` (disable the default `std` feature). All transcendental maths goes through
//! [`math`], which is backed by `libm` in every build, so results are the same with and without
//! `std`. All quantities are SI: rad, rad/s, rad/s², N·m, s.
//!
//! # Example
//!
//! ```
//! use tethys_core::{sig, sig_vec, normalized_pow, JointState, Reference, TrackingError, Vector};
//!
//! // Definition 1: sig(x, r) = |x|^r sign(x), with sign(0) = 0.
//! assert_eq!(sig(-4.0, 0.5), -2.0);
//! assert_eq!(sig(0.0, 0.5), 0.0);
//! assert_eq!(sig_vec(&Vector::<2>::new(4.0, -9.0), 0.5), Vector::<2>::new(2.0, -3.0));
//!
//! // s / ‖s‖^{1/2} is defined as 0 at s = 0 (no division by zero).
//! assert_eq!(normalized_pow(&Vector::<2>::zeros(), 0.5), Vector::<2>::zeros());
//!
//! // e = q − q_d, ė = q̇ − q̇_d.
//! let x = JointState::new(Vector::<2>::new(0.15, 0.15), Vector::<2>::zeros());
//! let r = Reference::new(Vector::<2>::zeros(), Vector::<2>::new(0.5, 0.5), Vector::<2>::zeros());
//! let err = TrackingError::between(&x, &r);
//! assert_eq!(err.e, Vector::<2>::new(0.15, 0.15));
//! assert_eq!(err.ed, Vector::<2>::new(-0.5, -0.5));
//! ```
#![cfg_attr(not(feature = "std"), no_std)]
#![deny(missing_docs)]

mod error;
pub mod math;
mod number;
#[cfg(feature = "std")]
mod read;
mod state;

pub use error::Error;
pub use math::{normalized_pow, sig, sig_vec, sign, sign_vec};
pub use number::Number;
#[cfg(feature = "std")]
pub use read::{ReadTextError, read_text_at_most};
pub use state::{JointState, Reference, TrackingError};

/// A statically sized joint-space vector, `SVector<f64, N>`.
///
/// **Because this is an alias**, not all its methods are listed here. See
/// [`nalgebra::Matrix`] for the full list.
pub type Vector<const N: usize> = nalgebra::SVector<f64, N>;

/// A statically sized `N × N` joint-space matrix, `SMatrix<f64, N, N>`.
///
/// **Because this is an alias**, not all its methods are listed here. See
/// [`nalgebra::Matrix`] for the full list.
pub type Matrix<const N: usize> = nalgebra::SMatrix<f64, N, N>;
