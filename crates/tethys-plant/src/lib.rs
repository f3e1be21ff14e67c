//! Plant models for Tethys: the [`Dynamics`] trait and the paper's 2-DOF underwater arm.
//!
//! (Module documentation with a compiling example: to be completed by the plant work.)
#![cfg_attr(not(feature = "std"), no_std)]
#![deny(missing_docs)]

mod dynamics;
mod error;

pub use dynamics::Dynamics;
pub use error::Error;
