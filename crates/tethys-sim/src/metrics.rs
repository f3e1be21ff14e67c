//! The performance metrics of eq. (32) and the chattering and observer indices (NOTES 23).

use crate::config::SimConfig;
use crate::recorder::Recorder;
use crate::sample::Sample;
use tethys_controllers::NamedStates;
use tethys_core::{Vector, math};

/// The reaching band of [`Metrics::reaching_time`]: joint `i` has reached the reference once
/// `|e_i| ≤ REACHING_FRACTION·|e_i(0)|`.
pub const REACHING_FRACTION: f64 = 0.1;

/// The moving-average window, s, that separates a torque's slow part from its high-frequency
/// part in [`Metrics::torque_hf_ratio`].
pub const SMOOTHING_WINDOW: f64 = 0.1;

/// The metric names of [`Metrics::rows`], in its order.
pub const METRIC_NAMES: [&str; 13] = [
    "IAE",
    "RMSE",
    "ECI",
    "int_abs_e",
    "int_tau_sq",
    "max_abs_e_after_transient",
    "tau_total_variation",
    "tau_sign_reversals",
    "observer_error_rms",
    "observer_relative_error",
    "disturbance_rms",
    "tau_hf_ratio",
    "reaching_time",
];

/// The metrics of one run, per joint, over the `N` controller samples `k = 0, …, N − 1`.
///
/// With `e_i(k) = q_i(t_k) − q_d,i(t_k)` (true state) and `τ_i(k)` the torque held on
/// `[t_k, t_{k+1})`:
/// - eq. (32): `IAE_i = Σ_k |e_i(k)|`, `RMSE_i = √(Σ_k e_i(k)² / N)`, `ECI_i = Σ_k τ_i(k)²`.
///   IAE and ECI scale with `1/Ts`; the sample-invariant integrals `∫|e_i| dt ≈ Ts·IAE_i` and
///   `∫τ_i² dt = Ts·ECI_i` (exact for the held torque) are reported beside them;
/// - the largest `|e_i(k)|` over the samples with `t_k ≥ transient`;
/// - chattering: the total variation `Σ_k |τ_i(k+1) − τ_i(k)|` and the number of sign reversals
///   of `Δτ_i(k) = τ_i(k+1) − τ_i(k)`. Exactly-zero increments are skipped: each non-zero
///   increment is compared with the previous non-zero one, so `+, 0, −` counts one reversal;
/// - the RMS of the observer error `Δ̂_i − Δ_true,i` over the samples with `t_k ≥ transient`
///   that have a `Δ̂`, and relative to the RMS of `Δ_true,i` over `t_k ≥ transient`;
/// - the high-frequency share of the torque, `rms(τ_i − τ̄_i) / rms(τ_i)` with `τ̄` the centred
///   moving average over [`SMOOTHING_WINDOW`] (`2h + 1` samples, `h = round(SMOOTHING_WINDOW /
///   2Ts)` at least 1; over the interior samples `k = h … N − 1 − h`; 0 with no interior sample
///   or a zero torque);
/// - the reaching time, the first `t_k` with `|e_i(k)| ≤ REACHING_FRACTION·|e_i(0)|`;
/// - the range (minimum and maximum) of the controller's named states over `t_k ≥ transient`
///   (CNFT-ASTA's adaptive gains `α`, `β`).
///
/// With no samples every sum and the RMSE are 0.
#[derive(Clone, Debug, PartialEq)]
pub struct Metrics<const N: usize> {
    /// The number of samples `N` the metrics cover.
    pub samples: u64,
    /// The sample period `Ts`, s, used for the integrals.
    pub ts: f64,
    /// The start of the steady-state window, s.
    pub transient: f64,
    /// `IAE_i = Σ|e_i(k)|`, rad (eq. (32)).
    pub iae: Vector<N>,
    /// `RMSE_i = √(mean e_i²)`, rad (eq. (32)).
    pub rmse: Vector<N>,
    /// `ECI_i = Σ τ_i(k)²`, N²·m² (eq. (32)).
    pub eci: Vector<N>,
    /// `Ts·IAE_i ≈ ∫|e_i| dt`, rad·s.
    pub integral_abs_error: Vector<N>,
    /// `Ts·ECI_i = ∫τ_i² dt`, N²·m²·s.
    pub integral_torque_sq: Vector<N>,
    /// `max |e_i(k)|` over `t_k ≥ transient`, rad; `None` if no sample is that late.
    pub max_abs_error_after_transient: Option<Vector<N>>,
    /// `Σ|τ_i(k+1) − τ_i(k)|`, N·m.
    pub torque_total_variation: Vector<N>,
    /// The number of sign reversals of `Δτ_i`.
    pub torque_sign_reversals: [u64; N],
    /// `√(mean (Δ̂_i − Δ_true,i)²)` over `t_k ≥ transient`, rad/s²; `None` without `Δ̂`.
    pub observer_error_rms: Option<Vector<N>>,
    /// `√(mean Δ_true,i²)` over `t_k ≥ transient`, rad/s² (0 if no sample is that late).
    pub disturbance_rms: Vector<N>,
    /// `observer_error_rms_i / disturbance_rms_i` (∞ where `disturbance_rms_i = 0`); `None`
    /// without `Δ̂`.
    pub observer_relative_error: Option<Vector<N>>,
    /// `rms(τ_i − τ̄_i) / rms(τ_i)` over the interior samples, with `τ̄` the centred moving
    /// average over [`SMOOTHING_WINDOW`]: the share of high-frequency content in the torque.
    pub torque_hf_ratio: Vector<N>,
    /// `|e_i(0)|`, rad (0 with no samples).
    pub initial_abs_error: Vector<N>,
    /// The first `t_k` with `|e_i(k)| ≤ REACHING_FRACTION·|e_i(0)|`, s; `None` if never, or if
    /// `e_i(0) = 0` (nothing to reach).
    pub reaching_time: [Option<f64>; N],
    /// The elementwise minimum of the controller's named states over `t_k ≥ transient`; no
    /// states if the controller names none (or no sample is that late).
    pub state_min: NamedStates<N>,
    /// The elementwise maximum, as [`state_min`](Self::state_min).
    pub state_max: NamedStates<N>,
}

/// One row of a metrics table: `(name, joint, value)`, joints numbered from 1 like the paper's
/// links.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MetricRow {
    /// The metric's name, one of [`METRIC_NAMES`].
    pub name: &'static str,
    /// The joint, from 1.
    pub joint: usize,
    /// The value (counts as `f64`).
    pub value: f64,
}

impl<const N: usize> Metrics<N> {
    /// The metrics of `samples`, which must be all the samples of a run, in order of `k`.
    /// Equal, bit for bit, to what a [`MetricsAccumulator`] fed the same samples gives.
    #[must_use]
    pub fn from_samples(samples: &[Sample<N>], ts: f64, transient: f64) -> Self {
        let mut acc = MetricsAccumulator::new(ts, transient);
        for s in samples {
            acc.record(s);
        }
        acc.finish()
    }

    /// The metrics as `(name, joint, value)` rows, metric by metric ([`METRIC_NAMES`]), joint
    /// by joint; the optional metrics are left out when absent (a joint's reaching time alone).
    #[must_use]
    pub fn rows(&self) -> Vec<MetricRow> {
        let mut rows = Vec::with_capacity(METRIC_NAMES.len() * N);
        let mut push = |name: &'static str, v: &Vector<N>| {
            for (i, value) in v.iter().enumerate() {
                rows.push(MetricRow {
                    name,
                    joint: i + 1,
                    value: *value,
                });
            }
        };
        push("IAE", &self.iae);
        push("RMSE", &self.rmse);
        push("ECI", &self.eci);
        push("int_abs_e", &self.integral_abs_error);
        push("int_tau_sq", &self.integral_torque_sq);
        if let Some(v) = &self.max_abs_error_after_transient {
            push("max_abs_e_after_transient", v);
        }
        push("tau_total_variation", &self.torque_total_variation);
        #[allow(clippy::cast_precision_loss)] // counts far below 2^53
        let reversals = Vector::<N>::from_fn(|i, _| {
            self.torque_sign_reversals.get(i).copied().unwrap_or(0) as f64
        });
        push("tau_sign_reversals", &reversals);
        if let Some(v) = &self.observer_error_rms {
            push("observer_error_rms", v);
        }
        if let Some(v) = &self.observer_relative_error {
            push("observer_relative_error", v);
        }
        push("disturbance_rms", &self.disturbance_rms);
        push("tau_hf_ratio", &self.torque_hf_ratio);
        for (i, t) in self.reaching_time.iter().enumerate() {
            if let Some(t) = t {
                rows.push(MetricRow {
                    name: "reaching_time",
                    joint: i + 1,
                    value: *t,
                });
            }
        }
        rows
    }
}

/// A [`Recorder`] that accumulates [`Metrics`] sample by sample, without storing the samples.
///
/// It keeps the last `2h + 1` torques for the moving average of
/// [`Metrics::torque_hf_ratio`]: [`for_config`](Self::for_config) reserves them up front
/// (at most one per sample of the run), so that recording never allocates; [`new`](Self::new),
/// which does not know the run's length, grows them during the first `2h + 1` samples.
///
/// Give it **every** sample (`record_every = 1`); wrap a trace store in
/// [`EveryKth`](crate::EveryKth) to decimate only the stored trace.
///
/// ```
/// use tethys_sim::MetricsAccumulator;
/// let acc = MetricsAccumulator::<2>::new(0.01, 10.0);
/// let m = acc.finish();
/// assert_eq!(m.samples, 0);
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct MetricsAccumulator<const N: usize> {
    ts: f64,
    transient: f64,
    samples: u64,
    sum_abs_e: Vector<N>,
    sum_sq_e: Vector<N>,
    sum_sq_tau: Vector<N>,
    max_abs_e: Option<Vector<N>>,
    previous_tau: Option<Vector<N>>,
    total_variation: Vector<N>,
    last_direction: [i8; N],
    reversals: [u64; N],
    observer_sq: Vector<N>,
    observer_samples: u64,
    steady_samples: u64,
    disturbance_sq: Vector<N>,
    initial_abs_e: Option<Vector<N>>,
    reaching_time: [Option<f64>; N],
    state_range: Option<(NamedStates<N>, NamedStates<N>)>,
    smoothing: Smoothing<N>,
}

/// The centred moving average of the torque over `2·half + 1` samples and the sums of
/// [`Metrics::torque_hf_ratio`], from a ring of the last `2·half + 1` torques.
#[derive(Clone, Debug, PartialEq)]
struct Smoothing<const N: usize> {
    half: usize,
    /// `2·half + 1`, the window's length in samples.
    width: usize,
    /// The last torques; torque `j` at `j % width` once full.
    ring: Vec<Vector<N>>,
    /// The torques seen.
    seen: usize,
    /// The sum of the torques in the ring.
    window: Vector<N>,
    /// `Σ (τ_k − τ̄_k)²` and `Σ τ_k²` over the centres `k` so far.
    high_frequency: Vector<N>,
    total: Vector<N>,
}

impl<const N: usize> Smoothing<N> {
    fn new(ts: f64, capacity: usize) -> Self {
        #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)] // saturating
        let half = ((SMOOTHING_WINDOW / ts / 2.0).round() as usize).max(1);
        let width = half.saturating_mul(2).saturating_add(1);
        Self {
            half,
            width,
            ring: Vec::with_capacity(capacity.min(width)),
            seen: 0,
            window: Vector::zeros(),
            high_frequency: Vector::zeros(),
            total: Vector::zeros(),
        }
    }

    fn record(&mut self, tau: &Vector<N>) {
        let width = self.width;
        let j = self.seen;
        self.seen = self.seen.saturating_add(1);
        if j < width {
            self.ring.push(*tau);
            self.window += tau;
            if j + 1 < width {
                return;
            }
        } else {
            let slot = &mut self.ring[j % width];
            self.window += tau - *slot;
            *slot = *tau;
        }
        // The window now holds torques j − 2h ..= j, centred on k = j − h.
        let centre = self.ring[(j - self.half) % width];
        #[allow(clippy::cast_precision_loss)]
        let mean = self.window / width as f64;
        self.high_frequency += (centre - mean).map(|d| d * d);
        self.total += centre.map(|t| t * t);
    }

    fn ratio(&self) -> Vector<N> {
        self.high_frequency.zip_map(&self.total, |hf, total| {
            if total > 0.0 {
                math::sqrt(hf / total)
            } else {
                0.0
            }
        })
    }
}

impl<const N: usize> MetricsAccumulator<N> {
    /// An empty accumulator for the sample period `ts` (s, scales the integrals only) and the
    /// steady-state window `t ≥ transient` (s).
    #[must_use]
    pub fn new(ts: f64, transient: f64) -> Self {
        Self {
            ts,
            transient,
            samples: 0,
            sum_abs_e: Vector::zeros(),
            sum_sq_e: Vector::zeros(),
            sum_sq_tau: Vector::zeros(),
            max_abs_e: None,
            previous_tau: None,
            total_variation: Vector::zeros(),
            last_direction: [0; N],
            reversals: [0; N],
            observer_sq: Vector::zeros(),
            observer_samples: 0,
            steady_samples: 0,
            disturbance_sq: Vector::zeros(),
            initial_abs_e: None,
            reaching_time: [None; N],
            state_range: None,
            smoothing: Smoothing::new(ts, 0),
        }
    }

    /// An accumulator with the sample period of `config`, which reserves what the run needs
    /// so that recording never allocates.
    #[must_use]
    pub fn for_config(config: &SimConfig, transient: f64) -> Self {
        let capacity = usize::try_from(config.n_samples()).unwrap_or(usize::MAX);
        Self {
            smoothing: Smoothing::new(config.ts(), capacity),
            ..Self::new(config.ts(), transient)
        }
    }

    /// The number of samples recorded so far.
    #[must_use]
    pub fn samples(&self) -> u64 {
        self.samples
    }

    /// The metrics of the samples recorded so far.
    #[must_use]
    pub fn finish(&self) -> Metrics<N> {
        #[allow(clippy::cast_precision_loss)] // counts far below 2^53
        let rms = |sum: &Vector<N>, n: u64| {
            if n == 0 {
                Vector::zeros()
            } else {
                sum.map(|v| math::sqrt(v / n as f64))
            }
        };
        let observer_error_rms =
            (self.observer_samples > 0).then(|| rms(&self.observer_sq, self.observer_samples));
        let disturbance_rms = rms(&self.disturbance_sq, self.steady_samples);
        let (state_min, state_max) = self.state_range.unwrap_or_default();
        Metrics {
            samples: self.samples,
            ts: self.ts,
            transient: self.transient,
            iae: self.sum_abs_e,
            rmse: rms(&self.sum_sq_e, self.samples),
            eci: self.sum_sq_tau,
            integral_abs_error: self.sum_abs_e * self.ts,
            integral_torque_sq: self.sum_sq_tau * self.ts,
            max_abs_error_after_transient: self.max_abs_e,
            torque_total_variation: self.total_variation,
            torque_sign_reversals: self.reversals,
            observer_error_rms,
            disturbance_rms,
            observer_relative_error: observer_error_rms.map(|e| {
                e.zip_map(&disturbance_rms, |e, d| {
                    if d > 0.0 { e / d } else { f64::INFINITY }
                })
            }),
            torque_hf_ratio: self.smoothing.ratio(),
            initial_abs_error: self.initial_abs_e.unwrap_or_else(Vector::zeros),
            reaching_time: self.reaching_time,
            state_min,
            state_max,
        }
    }
}

impl<const N: usize> Recorder<N> for MetricsAccumulator<N> {
    fn record(&mut self, sample: &Sample<N>) {
        self.samples += 1;
        let e = sample.state.q - sample.reference.q;
        self.sum_abs_e += e.abs();
        self.sum_sq_e += e.component_mul(&e);
        self.sum_sq_tau += sample.tau.component_mul(&sample.tau);

        let abs_e = e.abs();
        let initial = *self.initial_abs_e.get_or_insert(abs_e);
        for ((reached, e0), e) in self
            .reaching_time
            .iter_mut()
            .zip(initial.iter())
            .zip(abs_e.iter())
        {
            if reached.is_none() && *e0 != 0.0 && *e <= REACHING_FRACTION * e0 {
                *reached = Some(sample.t);
            }
        }
        self.smoothing.record(&sample.tau);

        let steady = sample.t >= self.transient;
        if steady {
            self.steady_samples += 1;
            self.disturbance_sq += sample.dtrue.component_mul(&sample.dtrue);
            let states = &sample.telemetry.states;
            if !states.is_empty() {
                self.state_range = Some(match &self.state_range {
                    Some((lo, hi)) => (
                        lo.zip_map(states, |a, b| a.zip_map(b, f64::min)),
                        hi.zip_map(states, |a, b| a.zip_map(b, f64::max)),
                    ),
                    None => (*states, *states),
                });
            }
            self.max_abs_e = Some(match self.max_abs_e {
                Some(m) => m.zip_map(&abs_e, f64::max),
                None => abs_e,
            });
            if let Some(dhat) = &sample.dhat {
                let d = dhat - sample.dtrue;
                self.observer_sq += d.component_mul(&d);
                self.observer_samples += 1;
            }
        }

        if let Some(previous) = self.previous_tau {
            let delta = sample.tau - previous;
            self.total_variation += delta.abs();
            for ((d, last), count) in delta
                .iter()
                .zip(self.last_direction.iter_mut())
                .zip(self.reversals.iter_mut())
            {
                let direction: i8 = if *d > 0.0 {
                    1
                } else if *d < 0.0 {
                    -1
                } else {
                    continue;
                };
                if *last != 0 && direction != *last {
                    *count += 1;
                }
                *last = direction;
            }
        }
        self.previous_tau = Some(sample.tau);
    }
}

#[cfg(test)]
mod tests;
