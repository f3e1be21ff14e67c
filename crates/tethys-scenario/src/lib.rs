//! Scenario files for Tethys: a TOML description of a full experiment on the paper's 2-DOF
//! underwater arm (Section 4, Table 1) or on an arm of 1 to 7 joints read from a URDF, its
//! validation with errors a user can act on, and the code that turns a scenario into runnable
//! closed loops.
//!
//! A scenario names the true plant, the nominal model the controllers believe in (the true one,
//! factors on it, or its own parameters), the HOSTDO, the controllers to compare, the reference,
//! the external disturbance, the sensor, the timing (T, Ts, RK4 substeps) and the initial
//! state. Every parameter has Table 1's value as its default, and `docs/scenarios.md` documents
//! every key. [`Scenario::paper`] is the reproduction scenario of NOTES 22, and
//! `scenarios/paper.toml` reads back to exactly that value. The `tethys` command line and
//! `cargo xtask repro` build all their runs here, so this is the single place where scenarios
//! become loops.
//!
//! The key design decision is that **validation is construction**: [`Scenario::validate`]
//! builds every component with its own constructor (surfaces, reaching laws, HOSTDO gains, plant
//! parameters, signals, sensor, [`SimConfig`](tethys_sim::SimConfig)) and reports the typed error
//! against the scenario key it came from, with the line and column when the scenario came from
//! a file. Overrides for sweeps ([`Scenario::with_override`]) edit the TOML value tree and read
//! it back, so an overridden scenario passes the very same checks. Runs are statically sized:
//! the joint count N ([`Scenario::joint_count`]) selects a monomorphised loop once, at the top
//! ([`with_joint_count!`]); within one N the plant, nominal model, surface and reaching law are
//! enums and the observer a type parameter, so no step allocates.
//!
//! The metrics of eq. (32) are computed over every controller sample, with a steady-state
//! window that starts at `metrics.transient` (2 s by default).
//!
//! # Example
//!
//! ```
//! use tethys_scenario::{run_all_with, RunOptions, Scenario, ScenarioError};
//!
//! let text = r#"
//!     [timing]
//!     t_end = 20.0
//!     ts = 0.01
//!
//!     [reference]
//!     kind = "paper"
//!
//!     [disturbance]
//!     kind = "paper"
//!
//!     [[controllers]]
//!     kind = "nftsm"
//!
//!     [[controllers]]
//!     kind = "cnft-asta"
//! "#;
//! let scenario = Scenario::from_toml_str(text)?;
//! assert_eq!(scenario.controller_names(), ["nftsm", "cnft-asta"]);
//! assert!(scenario.controllers[1].compensate); // the proposed controller uses the HOSTDO
//!
//! // A short run for the example: T = 0.2 s, metrics only.
//! let short = scenario.with_override("timing.t_end", 0.2)?;
//! let runs = run_all_with(&short, &RunOptions::metrics_only())?;
//! assert_eq!(runs.len(), 2);
//! assert!(runs.iter().all(|r| r.outcome.is_completed() && r.metrics.samples == 20));
//!
//! // Errors say what to fix, and where.
//! let err = Scenario::from_toml_str("[[contrllers]]\nkind = \"smc\"\n").unwrap_err();
//! assert_eq!(
//!     err.to_string(),
//!     "line 1, column 3: unknown key `contrllers`, did you mean `controllers`?"
//! );
//! # Ok::<(), ScenarioError>(())
//! ```
#![deny(missing_docs)]

/// Runs `body` with `N` bound to the joint count `n` as a constant (`const N: usize = n;`), for
/// `n` = 1 ..= 7, and `fallback` otherwise: the one place where a run-time joint count becomes
/// a static size.
///
/// ```
/// use tethys_scenario::with_joint_count;
/// fn zeros<const N: usize>() -> usize { tethys_core::Vector::<N>::zeros().len() }
/// assert_eq!(with_joint_count!(6, N => zeros::<N>(), else 0), 6);
/// assert_eq!(with_joint_count!(9, N => zeros::<N>(), else 0), 0);
/// ```
#[macro_export]
macro_rules! with_joint_count {
    ($n:expr, $N:ident => $body:expr, else $fallback:expr) => {
        match $n {
            1 => {
                const $N: usize = 1;
                $body
            }
            2 => {
                const $N: usize = 2;
                $body
            }
            3 => {
                const $N: usize = 3;
                $body
            }
            4 => {
                const $N: usize = 4;
                $body
            }
            5 => {
                const $N: usize = 5;
                $body
            }
            6 => {
                const $N: usize = 6;
                $body
            }
            7 => {
                const $N: usize = 7;
                $body
            }
            _ => $fallback,
        }
    };
}

mod build;
mod error;
pub mod examples;
mod model;
mod overrides;
mod parse;
mod path;
mod raw;
mod run;
mod schema;
pub mod sweep;
pub mod text;

pub use error::ScenarioError;
pub use overrides::canonical_path;
pub use path::{KeyPath, Segment};

/// The longest scenario text the parser reads, bytes (1 MiB; the example scenarios are under
/// 10 KiB, the template with every key commented about 12 KiB).
pub const MAX_FILE_BYTES: usize = 1 << 20;
pub use model::DynamicsTerms;
pub use run::{
    MAX_TRACE_BYTES, RunOptions, RunOutput, inspect, run_all, run_all_n, run_all_with,
    run_controller, run_controller_n, run_controller_with,
};
pub use schema::{
    CnftAstaSpec, ControlLaw, ControllerKind, ControllerSpec, ExponentSpec, HostdoSpec,
    InitialSpec, JointValues, LimitsSpec, LinearSurfaceSpec, MAX_JOINTS, MetricsSpec,
    NftsmSurfaceSpec, NoisySensorSpec, NominalSpec, NsmSurfaceSpec, ObserverSpec, PlantModel,
    PlantSpec, ReachingSpec, Scenario, SensorSpec, Signal, SineTermSpec, SurfaceSpec, TimingSpec,
    TorqueLimitSpec, UrdfSpec,
};
