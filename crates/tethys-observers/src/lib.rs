//! Observers for Tethys: the [`Observer`] trait, [`NoObserver`] and HOSTDO.
//!
//! (Module documentation with a compiling example: to be completed by the observer work.)
#![cfg_attr(not(feature = "std"), no_std)]
#![deny(missing_docs)]

mod error;
mod observer;

pub use error::Error;
pub use observer::{NoObserver, Observer};
