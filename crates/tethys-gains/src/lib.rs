//! The Lyapunov gain-condition checker of Tethys: does a set of gains `(α, β, k1, k2)` satisfy the
//! conditions (10)–(11) of the paper's Theorem 1, and does the Lyapunov certificate behind them,
//! the proof (12)–(30), actually exist?
//!
//! The crate evaluates, for bounds `λ_m ≤ λ_M` on the gain matrix `P` of eq. (13) and `δ` of
//! Assumption 4 (or an operating range `|ė_i| ∈ [a, b]` that gives them, NOTES 17):
//!
//! - every printed inequality of (10) and (11) ([`conditions_10`], [`conditions_11`]);
//! - the matrices `Ω`, `Ψ` of (19) ([`OmegaEntries`], [`PsiEntries`]) and `Q` of (22)–(23) over all
//!   `P ∈ [λ_m, λ_M]` ([`QRange`]), with positive-definiteness verdicts taken robustly, on the
//!   diagonally scaled matrix ([`check_positive_definite`], NOTES 19);
//! - the rates `ρ1`, `ρ2` of (25) ([`Rates`]), `ρ1` both as printed and as it follows from
//!   (22)–(24) (NOTES 18);
//! - the smallest gains for given bounds and `α` ([`minimal_gains`]);
//! - a plain-language summary and the caveats, as text, or serialisable with the optional
//!   `serde` feature ([`Report`]).
//!
//! [`CheckInputs`] holds the inputs of the front ends (`tethys gains`, `cargo xtask gains`,
//! Python's `check_gains`) and their defaults; the front ends parse their flags into it and
//! write the report, as text or as JSON through `serde`. This crate does no I/O.
//! [`ReducedSystem`] is the reduced sliding dynamics (14) with `V1` of (16), for checking the
//! certificate along trajectories.
//!
//! # What the conditions certify, and what they do not
//!
//! Theorem 1's proof substitutes the control (8) into the surface derivative to get (14),
//! `ṡ = P(−α s/‖s‖^{1/2} − k1 s + v + D)`, `v̇ = −β s/‖s‖ − k2 s`, and shows
//! `V̇1 ≤ −ζᵀΩζ/‖s‖^{1/2} − ζᵀΨζ` (19). If `Ω > 0`, `Ψ > 0` and `Q > 0`, then
//! `V̇1 ≤ −ρ1 V1^{1/2} − ρ2 V1` (25), so `(s, v)` reaches 0 in a time at most `2 V1(0)^{1/2}/ρ1`.
//! (10) is sufficient for `Ω > 0` and (11) for `Ψ > 0`; `Q > 0` holds on `(0, 2λ_M]` whenever
//! `β > 0` and `k2 > 0`.
//!
//! - **Frozen gains only.** The derivative of `V1` omits `Ṗ`, `α̇` and `β̇`. The certificate is for
//!   `P`, `α`, `β` held constant; `P = σ2 (l/p)|ė|^{l/p−1}` moves with `ė` in closed loop, and
//!   `α`, `β` adapt (NOTES 18).
//! - **Not at `ė_i = 0`.** `P` vanishes there, so `λ_m > 0` needs an operating range
//!   `|ė_i| ≥ a > 0`, and `λ_min(Q) ≤ λ_m → 0` as `a → 0` (NOTES 17).
//! - **Sufficient, not necessary.** Gains can fail (10)–(11) and still make `Ω`, `Ψ`, `Q` definite;
//!   the report gives both verdicts (NOTES 19).
//! - **Not at the adaptation start.** At `α = β = 0`, `Ω = 0` and `ψ11 = 0` (NOTES 18).
//! - **Table 1 fails (10)** on every operating range a manipulator could have: `k2 = 0.1`,
//!   `k1 = 15` need `λ_M < k2/(16 k1²) ≈ 2.8e-5`, that is `|ė| < 4.7e-17` rad/s (NOTES 16).
//!
//! # Example
//!
//! ```
//! use tethys_gains::{check, GainBounds, Gains, OperatingRange, Report};
//!
//! // NOTES 18's example: (10) and (11) hold, and the certificate exists.
//! let bounds = GainBounds::new(1.0, 1.5, 0.2)?;
//! let report = check(&bounds, &Gains::new(1.0, 25.0, 1.0, 100.0)?)?;
//! assert!(report.all_hold && report.omega_pd && report.psi_pd && report.q_pd);
//! let rates = report.rates.expect("certified");
//! assert!(rates.rho1 > 0.0 && rates.rho1 <= rates.rho1_sharp);
//!
//! // Table 1 (k1 = 15, k2 = 0.1) at the switching value alpha = beta = 0.5, on |edot| in [0.01, 1].
//! let table1 = Report::for_operating_range(
//!     OperatingRange::paper_default(), 1.0, Gains::table1_switch(), 0.01)?;
//! assert!(!table1.holds_10);
//! assert!(table1.summary.iter().any(|line| line.contains("k2 = 0.1 is below the threshold")));
//! assert_eq!(table1, tethys_gains::CheckInputs::default().report()?);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
#![deny(missing_docs)]

mod bounds;
mod certificate;
mod conditions;
mod definiteness;
mod error;
mod inputs;
mod matrices;
mod minimal;
mod reduced;
mod report;
mod scale;

pub use bounds::{GainBounds, Gains, OperatingRange};
pub use certificate::{QRange, Rates};
pub use conditions::{
    Condition, Inequality, beta_threshold_10, conditions_10, conditions_11, k1_threshold,
    k1_threshold_10, k1_threshold_11_ratio, k1_threshold_11_sqrt, k2_threshold, k2_threshold_10,
    k2_threshold_11, names,
};
pub use definiteness::{Definiteness, check_positive_definite};
pub use error::Error;
pub use inputs::{CheckInputs, DEFAULT_DELTA};
pub use matrices::{OmegaEntries, PsiEntries, q_matrix, rows};
pub use minimal::{DEFAULT_MARGIN, MinimalGains, Threshold, minimal_gains};
pub use reduced::{ReducedSystem, zeta};
pub use report::{CAVEATS, MatrixCheck, Report, Verdict, check, num, sci};
