//! Tethys: robust, chattering-free, finite-time control of underwater manipulators and of any
//! Euler–Lagrange arm.
//!
//! This facade re-exports the component crates under short names, so that an application can
//! depend on one crate. Each component is also usable on its own, and each is `no_std`-capable.
//!
//! One sample of the paper's proposed controller on the paper's arm, with the HOSTDO beside it:
//!
//! ```
//! use tethys::controllers::{CnftAsta, ControlContext, Controller};
//! use tethys::core::{JointState, Reference, Vector};
//! use tethys::observers::{Hostdo, HostdoGains, Observer};
//! use tethys::plant::UnderwaterTwoLink;
//!
//! let nominal = UnderwaterTwoLink::paper();
//! let mut controller = CnftAsta::paper(nominal);
//! let mut observer = Hostdo::new(nominal, HostdoGains::paper());
//!
//! let x = JointState::new(Vector::<2>::new(0.15, 0.15), Vector::<2>::zeros());
//! observer.reset(&x);
//! let ctx = ControlContext {
//!     t: 0.0,
//!     ts: 0.01,
//!     state: x,
//!     reference: Reference::hold(Vector::<2>::zeros()),
//!     disturbance: observer.disturbance(),
//! };
//! let tau = controller.step(&ctx).unwrap();
//! observer.update(&x, &tau, ctx.ts).unwrap();
//! assert!(tau.iter().all(|t| t.is_finite()));
//! ```
#![deny(missing_docs)]

pub use tethys_controllers as controllers;
pub use tethys_core as core;
pub use tethys_observers as observers;
pub use tethys_plant as plant;
pub use tethys_surfaces as surfaces;
