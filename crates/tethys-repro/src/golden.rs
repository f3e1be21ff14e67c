//! The golden-metrics file: our own metrics of the reproduction scenario, as the code produced
//! them, committed at `tests/golden/repro-metrics.json`. A normal run compares against it; a
//! `--bless` run rewrites it.
//!
//! Tolerance: numbers must agree to a relative [`RELATIVE_TOLERANCE`] of 1e-9; counts (samples,
//! sign reversals) and the trace hash must agree exactly. Nothing in the workspace uses fast-math
//! or fused multiply-adds, and all transcendental functions come from `libm`, so the dev and
//! release profiles give bit-identical traces (the trace hashes agree exactly): the tolerance
//! only absorbs the JSON's decimal round trip, where serde_json's default float parser (without
//! its `float_roundtrip` feature) can land one ulp away from the written value. A hash mismatch
//! with matching
//! metrics means the trace changed below the metrics' resolution: still a change, so still a
//! mismatch.

use crate::error::ReproError;
use crate::experiment::{ControllerResult, Experiment};
use serde::{Deserialize, Serialize};
use std::path::Path;

/// Relative tolerance for every real number of the golden file.
pub const RELATIVE_TOLERANCE: f64 = 1e-9;

/// The golden file.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct GoldenFile {
    /// What the file is.
    pub description: String,
    /// The scenario the metrics belong to.
    pub scenario: String,
    /// The relative tolerance the comparison uses.
    pub relative_tolerance: f64,
    /// One entry per controller, in the scenario's order.
    pub controllers: Vec<GoldenController>,
}

/// The golden metrics of one controller.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct GoldenController {
    /// The controller's name.
    pub name: String,
    /// Whether it compensated with `Δ̂`.
    pub compensate: bool,
    /// The number of samples N.
    pub samples: u64,
    /// IAE per link (eq. (32)).
    pub iae: [f64; 2],
    /// RMSE per link.
    pub rmse: [f64; 2],
    /// ECI per link.
    pub eci: [f64; 2],
    /// ∫|e| dt per link.
    pub int_abs_e: [f64; 2],
    /// ∫τ² dt per link.
    pub int_tau_sq: [f64; 2],
    /// max |e| over t ≥ transient, per link.
    pub max_abs_e_after_transient: Option<[f64; 2]>,
    /// Σ|Δτ| per joint.
    pub tau_total_variation: [f64; 2],
    /// Sign reversals of Δτ per joint.
    pub tau_sign_reversals: [u64; 2],
    /// rms(Δ̂ − Δ) over t ≥ transient, per joint.
    pub observer_error_rms: Option<[f64; 2]>,
    /// The FNV-1a hash of the whole trace, as `0x…` hex.
    pub trace_hash: String,
}

fn pair(v: &tethys_core::Vector<2>) -> [f64; 2] {
    [v[0], v[1]]
}

impl GoldenController {
    /// The golden entry of one result.
    #[must_use]
    pub fn of(r: &ControllerResult) -> Self {
        let m = &r.metrics;
        Self {
            name: r.name.clone(),
            compensate: r.compensate,
            samples: m.samples,
            iae: pair(&m.iae),
            rmse: pair(&m.rmse),
            eci: pair(&m.eci),
            int_abs_e: pair(&m.integral_abs_error),
            int_tau_sq: pair(&m.integral_torque_sq),
            max_abs_e_after_transient: m.max_abs_error_after_transient.as_ref().map(pair),
            tau_total_variation: pair(&m.torque_total_variation),
            tau_sign_reversals: m.torque_sign_reversals,
            observer_error_rms: m.observer_error_rms.as_ref().map(pair),
            trace_hash: format!("{:#018x}", r.trace_hash),
        }
    }
}

impl GoldenFile {
    /// The golden file of the reproduction experiment.
    #[must_use]
    pub fn of(experiment: &Experiment) -> Self {
        Self {
            description: "Golden metrics of the Tethys reproduction scenario, written by \
                          `cargo xtask repro --bless` from the code's own output (not the paper's numbers)."
                .to_owned(),
            scenario: "tethys_scenario::Scenario::paper() (NOTES 22)".to_owned(),
            relative_tolerance: RELATIVE_TOLERANCE,
            controllers: experiment.results.iter().map(GoldenController::of).collect(),
        }
    }

    /// Reads a golden file.
    ///
    /// # Errors
    ///
    /// [`ReproError::Io`] if it cannot be read, [`ReproError::Golden`] if it does not parse.
    pub fn read(path: &Path) -> Result<Self, ReproError> {
        let text = std::fs::read_to_string(path).map_err(ReproError::io(path))?;
        serde_json::from_str(&text).map_err(|e| ReproError::Golden {
            path: path.to_path_buf(),
            message: e.to_string(),
        })
    }

    /// Writes the golden file (pretty JSON, newline-terminated), creating its folder.
    ///
    /// # Errors
    ///
    /// [`ReproError::Io`] or [`ReproError::Golden`].
    pub fn write(&self, path: &Path) -> Result<(), ReproError> {
        if let Some(dir) = path.parent() {
            std::fs::create_dir_all(dir).map_err(ReproError::io(dir))?;
        }
        let mut text = serde_json::to_string_pretty(self).map_err(|e| ReproError::Golden {
            path: path.to_path_buf(),
            message: e.to_string(),
        })?;
        text.push('\n');
        std::fs::write(path, text).map_err(ReproError::io(path))
    }

    /// The differences of `self` (the freshly computed metrics) from `expected` (the committed
    /// file), one line each; empty if they agree within the tolerance.
    #[must_use]
    pub fn differences(&self, expected: &Self) -> Vec<String> {
        let mut out = Vec::new();
        let tol = RELATIVE_TOLERANCE;
        let names = |f: &Self| {
            f.controllers
                .iter()
                .map(|c| c.name.clone())
                .collect::<Vec<_>>()
        };
        if names(self) != names(expected) {
            out.push(format!(
                "controllers: computed {:?}, golden {:?}",
                names(self),
                names(expected)
            ));
        }
        for ours in &self.controllers {
            let Some(theirs) = expected.controllers.iter().find(|c| c.name == ours.name) else {
                continue;
            };
            let n = &ours.name;
            let real = |out: &mut Vec<String>, field: &str, a: &[f64], b: &[f64]| {
                for (i, (x, y)) in a.iter().zip(b).enumerate() {
                    if !close(*x, *y, tol) {
                        out.push(format!(
                            "{n}.{field}[{i}]: computed {x:e}, golden {y:e} (relative difference {:.3e} > {tol:e})",
                            rel(*x, *y)
                        ));
                    }
                }
            };
            real(&mut out, "iae", &ours.iae, &theirs.iae);
            real(&mut out, "rmse", &ours.rmse, &theirs.rmse);
            real(&mut out, "eci", &ours.eci, &theirs.eci);
            real(&mut out, "int_abs_e", &ours.int_abs_e, &theirs.int_abs_e);
            real(&mut out, "int_tau_sq", &ours.int_tau_sq, &theirs.int_tau_sq);
            real(
                &mut out,
                "tau_total_variation",
                &ours.tau_total_variation,
                &theirs.tau_total_variation,
            );
            match (
                &ours.max_abs_e_after_transient,
                &theirs.max_abs_e_after_transient,
            ) {
                (Some(a), Some(b)) => real(&mut out, "max_abs_e_after_transient", a, b),
                (None, None) => {}
                _ => out.push(format!(
                    "{n}.max_abs_e_after_transient: present in one file only"
                )),
            }
            match (&ours.observer_error_rms, &theirs.observer_error_rms) {
                (Some(a), Some(b)) => real(&mut out, "observer_error_rms", a, b),
                (None, None) => {}
                _ => out.push(format!("{n}.observer_error_rms: present in one file only")),
            }
            if ours.samples != theirs.samples {
                out.push(format!(
                    "{n}.samples: computed {}, golden {}",
                    ours.samples, theirs.samples
                ));
            }
            if ours.compensate != theirs.compensate {
                out.push(format!(
                    "{n}.compensate: computed {}, golden {}",
                    ours.compensate, theirs.compensate
                ));
            }
            if ours.tau_sign_reversals != theirs.tau_sign_reversals {
                out.push(format!(
                    "{n}.tau_sign_reversals: computed {:?}, golden {:?}",
                    ours.tau_sign_reversals, theirs.tau_sign_reversals
                ));
            }
            if ours.trace_hash != theirs.trace_hash {
                out.push(format!(
                    "{n}.trace_hash: computed {}, golden {}",
                    ours.trace_hash, theirs.trace_hash
                ));
            }
        }
        out
    }
}

fn rel(a: f64, b: f64) -> f64 {
    let scale = a.abs().max(b.abs());
    if scale == 0.0 {
        0.0
    } else {
        (a - b).abs() / scale
    }
}

fn close(a: f64, b: f64, tol: f64) -> bool {
    a == b || rel(a, b) <= tol
}

/// The result of comparing the computed metrics with the golden file.
#[derive(Clone, Debug, PartialEq)]
pub enum GoldenCheck {
    /// They agree within the tolerance.
    Match,
    /// They differ; one line per difference.
    Mismatch(Vec<String>),
    /// There is no golden file yet.
    Missing,
    /// The golden file was (re)written.
    Blessed,
}

impl GoldenCheck {
    /// `true` unless the metrics differ or the file is missing.
    #[must_use]
    pub fn is_ok(&self) -> bool {
        matches!(self, Self::Match | Self::Blessed)
    }
}

/// Compares `experiment` with the golden file at `path`, or rewrites the file if `bless`.
///
/// # Errors
///
/// [`ReproError::Io`] or [`ReproError::Golden`] if the file exists but cannot be read or parsed,
/// or cannot be written when blessing.
pub fn check_or_bless(
    experiment: &Experiment,
    path: &Path,
    bless: bool,
) -> Result<GoldenCheck, ReproError> {
    let computed = GoldenFile::of(experiment);
    if bless {
        computed.write(path)?;
        return Ok(GoldenCheck::Blessed);
    }
    if !path.exists() {
        return Ok(GoldenCheck::Missing);
    }
    let expected = GoldenFile::read(path)?;
    let diff = computed.differences(&expected);
    Ok(if diff.is_empty() {
        GoldenCheck::Match
    } else {
        GoldenCheck::Mismatch(diff)
    })
}

#[cfg(test)]
mod tests;
