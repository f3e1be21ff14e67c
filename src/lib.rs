//! Tethys: robust, chattering-free, finite-time control of underwater manipulators and of any
//! Euler–Lagrange arm.
//!
//! This facade re-exports the component crates under short names, so that an application can
//! depend on one crate. Each component is also usable on its own, and each is `no_std`-capable.
//!
//! ```
//! use tethys::core::Vector;
//! let q: Vector<2> = Vector::new(0.15, 0.15);
//! assert_eq!(q.len(), 2);
//! ```
#![deny(missing_docs)]

pub use tethys_controllers as controllers;
pub use tethys_core as core;
pub use tethys_observers as observers;
pub use tethys_plant as plant;
pub use tethys_surfaces as surfaces;
