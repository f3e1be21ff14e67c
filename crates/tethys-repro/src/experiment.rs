//! Running a scenario's controllers and deriving, from each trace, the quantities the paper's
//! claims are about but eq. (32) does not cover: how well `Δ̂` overlaps `Δ`, how much
//! high-frequency content the torque has, and how fast each joint reaches the reference.

use crate::error::ReproError;
use tethys_scenario::{ControllerKind, RunOptions, RunOutput, Scenario, run_all_with};
use tethys_sim::{Metrics, Outcome, Recorder, Sample, TraceHash};

/// The reaching band: a joint has reached the reference once `|e_i| ≤ REACHING_FRACTION·|e_i(0)|`.
pub const REACHING_FRACTION: f64 = 0.1;

/// The moving-average window (s) that separates a torque's slow part from its high-frequency
/// part in [`Derived::torque_hf_ratio`].
pub const SMOOTHING_WINDOW: f64 = 0.1;

/// Quantities derived from one run's samples (joint by joint).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Derived {
    /// `rms(Δ_i)` over `t ≥ transient`, rad/s².
    pub dtrue_rms: [f64; 2],
    /// `rms(Δ̂_i − Δ_i) / rms(Δ_i)` over `t ≥ transient`; `None` without `Δ̂`.
    pub observer_relative_error: Option<[f64; 2]>,
    /// `rms(τ_i − τ̄_i) / rms(τ_i)`, with `τ̄` the centred moving average of `τ` over
    /// [`SMOOTHING_WINDOW`] (interior samples only): the share of high-frequency content.
    pub torque_hf_ratio: [f64; 2],
    /// The first `t_k` with `|e_i(k)| ≤ REACHING_FRACTION·|e_i(0)|`; `None` if never, or if
    /// `e_i(0) = 0` (nothing to reach).
    pub reaching_time: [Option<f64>; 2],
    /// `|e_i(0)|`, rad.
    pub initial_error: [f64; 2],
    /// `(min, max)` of `α_i` over `t ≥ transient`; `None` without adaptive gains.
    pub alpha_range: Option<[(f64, f64); 2]>,
    /// `(min, max)` of `β_i` over `t ≥ transient`; `None` without adaptive gains.
    pub beta_range: Option<[(f64, f64); 2]>,
    /// The FNV-1a hash of every recorded bit of the trace ([`TraceHash`]).
    pub trace_hash: u64,
}

impl Derived {
    /// The derived quantities of `samples` (all samples of a run, in order), with the
    /// steady-state window `t ≥ transient` and the sample period `ts`.
    #[must_use]
    pub fn from_samples(
        samples: &[Sample<2>],
        metrics: &Metrics<2>,
        ts: f64,
        transient: f64,
    ) -> Self {
        let steady: Vec<&Sample<2>> = samples.iter().filter(|s| s.t >= transient).collect();
        let rms = |values: &mut dyn Iterator<Item = f64>| {
            let (sum, n) = values.fold((0.0, 0_u32), |(s, n), v| (s + v * v, n + 1));
            if n == 0 {
                0.0
            } else {
                (sum / f64::from(n)).sqrt()
            }
        };
        let dtrue_rms = [0, 1].map(|i| rms(&mut steady.iter().map(|s| s.dtrue[i])));
        let observer_relative_error = metrics.observer_error_rms.map(|e| {
            [0, 1].map(|i| {
                if dtrue_rms[i] > 0.0 {
                    e[i] / dtrue_rms[i]
                } else {
                    f64::INFINITY
                }
            })
        });

        // High-frequency share of the torque.
        #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)]
        let half = ((SMOOTHING_WINDOW / ts / 2.0).round() as usize).max(1);
        let torque_hf_ratio = [0, 1].map(|i| {
            let tau: Vec<f64> = samples.iter().map(|s| s.tau[i]).collect();
            if tau.len() <= 2 * half {
                return 0.0;
            }
            let width = 2 * half + 1;
            let mut window: f64 = tau.iter().take(width).sum();
            let mut hf = 0.0;
            let mut total = 0.0;
            for k in half..tau.len() - half {
                if k > half {
                    window += tau[k + half] - tau[k - half - 1];
                }
                #[allow(clippy::cast_precision_loss)]
                let mean = window / width as f64;
                hf += (tau[k] - mean).powi(2);
                total += tau[k].powi(2);
            }
            if total > 0.0 {
                (hf / total).sqrt()
            } else {
                0.0
            }
        });

        let first = samples.first();
        let initial_error = [0, 1].map(|i| first.map_or(0.0, |s| s.error().e[i].abs()));
        let reaching_time = [0, 1].map(|i| {
            let e0 = initial_error[i];
            if e0 == 0.0 {
                return None;
            }
            samples
                .iter()
                .find(|s| s.error().e[i].abs() <= REACHING_FRACTION * e0)
                .map(|s| s.t)
        });

        let range = |gain: fn(&Sample<2>) -> Option<tethys_core::Vector<2>>| {
            let values: Vec<tethys_core::Vector<2>> =
                steady.iter().filter_map(|s| gain(s)).collect();
            (!values.is_empty()).then(|| {
                [0, 1].map(|i| {
                    values
                        .iter()
                        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
                            (lo.min(v[i]), hi.max(v[i]))
                        })
                })
            })
        };
        let alpha_range = range(|s| s.telemetry.alpha);
        let beta_range = range(|s| s.telemetry.beta);

        let mut hash = TraceHash::new();
        for s in samples {
            hash.record(s);
        }
        Self {
            dtrue_rms,
            observer_relative_error,
            torque_hf_ratio,
            reaching_time,
            initial_error,
            alpha_range,
            beta_range,
            trace_hash: hash.value(),
        }
    }
}

/// One controller's result: the scenario runner's output, minus the samples, plus [`Derived`].
#[derive(Clone, Debug, PartialEq)]
pub struct ControllerResult {
    /// The controller's name in the scenario.
    pub name: String,
    /// Its family.
    pub kind: ControllerKind,
    /// Whether it compensated with `Δ̂`.
    pub compensate: bool,
    /// Eq. (32) and the extra indices.
    pub metrics: Metrics<2>,
    /// Completed or diverged.
    pub outcome: Outcome<2>,
    /// What the trace adds.
    pub derived: Derived,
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
/// trace (otherwise empty vectors). Samples are always collected to derive [`Derived`], then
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
    let transient = scenario.metrics.transient;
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
        let derived = Derived::from_samples(&samples, &metrics, ts, transient);
        results.push(ControllerResult {
            name,
            kind,
            compensate,
            metrics,
            outcome,
            derived,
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

#[cfg(test)]
mod tests;
