//! Controllers for Tethys: the [`Controller`] trait, CNFT-ASTA and the SMC, NSM and NFTSM
//! baselines.
//!
//! (Module documentation with a compiling example: to be completed by the controllers work.)
#![cfg_attr(not(feature = "std"), no_std)]
#![deny(missing_docs)]

mod controller;
mod error;

pub use controller::{ControlContext, Controller, Telemetry};
pub use error::Error;
