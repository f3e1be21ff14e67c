//! Running a scenario's controllers. The quantities the paper's claims are about beyond
//! eq. (32) (how well `Δ̂` overlaps `Δ`, how much high-frequency content the torque has, how
//! fast each joint reaches the reference, the adaptive gains' ranges) are
//! [`Metrics`](tethys_sim::Metrics), as for every other run.

use crate::error::ReproError;
use tethys_scenario::{ControllerKind, RunOptions, RunOutput, Scenario, run_all_with};
use tethys_sim::{Metrics, Outcome, Recorder, Sample, TraceHash};

/// One controller's result: the scenario runner's output, minus the samples, plus the trace's
/// hash.
#[derive(Clone, Debug, PartialEq)]
pub struct ControllerResult {
    /// The controller's name in the scenario.
    pub name: String,
    /// Its family.
    pub kind: ControllerKind,
    /// Whether it compensated with `Δ̂`.
    pub compensate: bool,
    /// Eq. (32), the chattering and observer indices, the reaching times and the adaptive
    /// gains' ranges ([`Metrics`]).
    pub metrics: Metrics<2>,
    /// Completed or diverged.
    pub outcome: Outcome<2>,
    /// The FNV-1a hash of every recorded bit of the trace ([`TraceHash`]).
    pub trace_hash: u64,
}

impl ControllerResult {
    /// `true` if the run completed.
    #[must_use]
    pub fn completed(&self) -> bool {
        self.outcome.is_completed()
    }
}

/// Every controller of one scenario.
#[derive(Clone, Debug, PartialEq)]
pub struct Experiment {
    /// The results, in the scenario's order.
    pub results: Vec<ControllerResult>,
    /// The sample period, s.
    pub ts: f64,
    /// The horizon, s.
    pub t_end: f64,
}

impl Experiment {
    /// The result of the first controller of family `kind` that compensates (`Some(true)`),
    /// does not (`Some(false)`), or either (`None`).
    #[must_use]
    pub fn find(
        &self,
        kind: ControllerKind,
        compensate: Option<bool>,
    ) -> Option<&ControllerResult> {
        self.results
            .iter()
            .find(|r| r.kind == kind && compensate.is_none_or(|c| r.compensate == c))
    }

    /// The result named `name`.
    #[must_use]
    pub fn named(&self, name: &str) -> Option<&ControllerResult> {
        self.results.iter().find(|r| r.name == name)
    }
}

/// Runs every controller of `scenario`; returns the experiment and, if `keep_samples`, every
/// trace (otherwise empty vectors). Samples are always collected for the trace hash, then
/// dropped unless kept.
///
/// # Errors
///
/// [`ReproError::Scenario`] if the scenario is invalid or a component fails.
pub fn run_experiment(
    scenario: &Scenario,
    keep_samples: bool,
) -> Result<(Experiment, Vec<Vec<Sample<2>>>), ReproError> {
    let outputs = run_all_with(scenario, &RunOptions::default())?;
    let ts = scenario.timing.ts;
    let mut results = Vec::with_capacity(outputs.len());
    let mut traces = Vec::with_capacity(outputs.len());
    for out in outputs {
        let RunOutput {
            name,
            kind,
            compensate,
            samples,
            metrics,
            outcome,
        } = out;
        let mut hash = TraceHash::new();
        for s in &samples {
            hash.record(s);
        }
        results.push(ControllerResult {
            name,
            kind,
            compensate,
            metrics,
            outcome,
            trace_hash: hash.value(),
        });
        traces.push(if keep_samples { samples } else { Vec::new() });
    }
    Ok((
        Experiment {
            results,
            ts,
            t_end: scenario.timing.t_end,
        },
        traces,
    ))
}
