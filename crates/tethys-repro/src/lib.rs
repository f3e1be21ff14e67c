//! The reproduction of the paper's Section 4: Table 2 and Figures 3–7 regenerated, set beside the
//! paper's printed numbers, with every assumption stated and every claim judged. This is what
//! `cargo xtask repro` runs (through the `tethys-repro` binary, in release mode).
//!
//! The pipeline ([`run`]):
//! 1. the reproduction scenario of NOTES 22 ([`reproduction_scenario`], i.e.
//!    `tethys_scenario::Scenario::paper()`), all four controllers, with traces: the CSV traces
//!    (NOTES 24), Figures 3–7 ([`write_figures`]), Table 2 beside the paper's ([`tables`]);
//! 2. the same with nominal masses × 0.8 ([`mismatch_scenario`]);
//! 3. ablations: NFTSM with the HOSTDO's estimate, CNFT-ASTA without it ([`ablation_scenario`]);
//! 4. a sensitivity sweep over the unstated settings, in parallel ([`sweep`]);
//! 5. the gain-condition verdict for Table 1 from `tethys-gains` ([`table1_gain_report`]);
//! 6. the golden-metrics check ([`golden`]) and `REPORT.md` ([`report_markdown`]).
//!
//! The key decision: the paper's claims are turned into explicit checks with thresholds fixed in
//! [`claims`] before any comparison, and each is judged on every experiment (holds / partly /
//! does not hold), so that the report states plainly where the paper is not reproduced.
//! Nothing is tuned toward the paper's numbers.
//!
//! # Example
//!
//! ```
//! use tethys_repro::{ClaimId, Verdict, judge, reproduction_scenario, run_experiment};
//!
//! // A 2 s version of the reproduction scenario, metrics only.
//! let scenario = reproduction_scenario().with_override("timing.t_end", 2.0)?;
//! let (experiment, traces) = run_experiment(&scenario, false)?;
//! assert_eq!(experiment.results.len(), 4);
//! assert!(traces.iter().all(Vec::is_empty));
//! let claims = judge(&experiment);
//! assert_eq!(claims.len(), ClaimId::ALL.len());
//! // No sample lies in the steady-state window t ≥ 2 s of a 2 s run: nothing to judge there.
//! let observer = claims.iter().find(|c| c.id == ClaimId::ObserverOverlap).unwrap();
//! assert_eq!(observer.verdict, Verdict::NotApplicable);
//! # Ok::<(), tethys_repro::ReproError>(())
//! ```
#![deny(missing_docs)]

pub mod assumptions;
pub mod claims;
mod error;
mod experiment;
mod figures;
pub mod golden;
pub mod paper;
mod pipeline;
mod report;
pub mod sweep;
pub mod tables;

pub use claims::{Check, ClaimId, ClaimResult, Verdict, judge};
pub use error::ReproError;
pub use experiment::{ControllerResult, Experiment, run_experiment};
pub use figures::{FIGURES, write_figures};
pub use golden::{GoldenCheck, GoldenFile};
pub use pipeline::{
    MISMATCH_MASS_FACTOR, ReproOptions, ReproResults, TRACE_FILES, ablation_scenario,
    mismatch_scenario, reproduction_scenario, run, table1_gain_report, workspace_root,
};
pub use report::{DISAGREEMENT_FACTOR, report_markdown};
