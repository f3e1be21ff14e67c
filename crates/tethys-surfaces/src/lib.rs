//! Sliding surfaces for Tethys: the [`SlidingSurface`] trait, the linear, NSM and NFTSM surfaces.
//!
//! (Module documentation with a compiling example: to be completed by the surfaces work.)
#![cfg_attr(not(feature = "std"), no_std)]
#![deny(missing_docs)]

mod error;
mod surface;

pub use error::Error;
pub use surface::{SlidingSurface, SurfaceValue};
