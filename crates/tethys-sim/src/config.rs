//! [`SimConfig`]: the horizon, the sample period, the integration substeps and the recording
//! and divergence settings of one run.

use crate::error::{SimError, check_positive};

/// The largest number of controller samples: beyond 2^53, `k as f64` is no longer exact and
/// `t_k = k·Ts` would lose its meaning.
const MAX_SAMPLES: f64 = 9_007_199_254_740_992.0;

/// The settings of one run (NOTES 20).
///
/// - The controller runs at the sample period `Ts`, at the instants `t_k = k·Ts`,
///   `k = 0, …, N − 1`, computed from the integer counter `k` (never by accumulating `t += Ts`).
/// - `N = round(t_end / Ts)` ([`n_samples`](SimConfig::n_samples)); the run ends at `N·Ts`.
/// - Between two samples the plant is integrated by classical RK4 in `substeps` steps of
///   `h = Ts / substeps` ([`h`](SimConfig::h)). Since `h` is derived from `Ts`, "`Ts` is a
///   multiple of `h`" holds by construction here; a layer that lets users give `h` must check it.
///
/// ```
/// use tethys_sim::SimConfig;
/// let config = SimConfig::new(20.0, 0.01, 10).unwrap();
/// assert_eq!(config.n_samples(), 2000);
/// assert_eq!(config.h(), 0.01 / 10.0);
/// assert!(SimConfig::new(20.0, 0.0, 10).is_err());
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SimConfig {
    t_end: f64,
    ts: f64,
    substeps: u32,
    record_every: u32,
    divergence_limit: f64,
    n_samples: u64,
}

impl SimConfig {
    /// The default bound on every `|q_i|` (rad) and `|q̇_i|` (rad/s) beyond which a run counts
    /// as diverged.
    pub const DEFAULT_DIVERGENCE_LIMIT: f64 = 1e6;

    /// A configuration for the horizon `t_end` (s), sample period `ts` (s) and `substeps` RK4
    /// steps per period. Records every sample; divergence limit
    /// [`DEFAULT_DIVERGENCE_LIMIT`](Self::DEFAULT_DIVERGENCE_LIMIT).
    ///
    /// # Errors
    ///
    /// [`SimError::InvalidParameter`] unless `ts > 0` is finite, `t_end ≥ ts` is finite,
    /// `substeps ≥ 1` and `t_end / ts ≤ 2^53`.
    pub fn new(t_end: f64, ts: f64, substeps: u32) -> Result<Self, SimError> {
        let ts = check_positive("ts", ts)?;
        if !t_end.is_finite() || t_end < ts {
            return Err(SimError::invalid(
                "t_end",
                t_end,
                "must be finite and at least one sample period ts",
            ));
        }
        if substeps == 0 {
            return Err(SimError::invalid("substeps", 0.0, "must be at least 1"));
        }
        let ratio = (t_end / ts).round();
        if ratio > MAX_SAMPLES {
            return Err(SimError::invalid(
                "t_end",
                t_end,
                "gives more than 2^53 samples of ts",
            ));
        }
        // `ratio` is an integer in [1, 2^53], so the conversion is exact.
        #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)]
        let n_samples = ratio as u64;
        Ok(Self {
            t_end,
            ts,
            substeps,
            record_every: 1,
            divergence_limit: Self::DEFAULT_DIVERGENCE_LIMIT,
            n_samples,
        })
    }

    /// Offers only every `every`-th sample (`k % every == 0`) to the recorder.
    ///
    /// This decimates *everything* the recorder sees, metrics included. To compute metrics over
    /// all samples while storing a decimated trace, keep `every = 1` here and wrap the trace
    /// store in [`EveryKth`](crate::EveryKth) instead.
    ///
    /// # Errors
    ///
    /// [`SimError::InvalidParameter`] if `every` is 0.
    pub fn with_record_every(mut self, every: u32) -> Result<Self, SimError> {
        if every == 0 {
            return Err(SimError::invalid("record_every", 0.0, "must be at least 1"));
        }
        self.record_every = every;
        Ok(self)
    }

    /// Sets the bound on every `|q_i|` and `|q̇_i|` beyond which the run stops as diverged.
    /// `f64::INFINITY` disables the bound (non-finite states still stop the run).
    ///
    /// # Errors
    ///
    /// [`SimError::InvalidParameter`] unless `limit > 0` (NaN is rejected).
    pub fn with_divergence_limit(mut self, limit: f64) -> Result<Self, SimError> {
        if limit.is_nan() || limit <= 0.0 {
            return Err(SimError::invalid(
                "divergence_limit",
                limit,
                "must be positive (infinity disables it)",
            ));
        }
        self.divergence_limit = limit;
        Ok(self)
    }

    /// The requested horizon `t_end`, s. The run itself ends at `n_samples() · ts()`.
    #[must_use]
    pub fn t_end(&self) -> f64 {
        self.t_end
    }

    /// The sample period `Ts`, s.
    #[must_use]
    pub fn ts(&self) -> f64 {
        self.ts
    }

    /// The number of RK4 steps per sample period.
    #[must_use]
    pub fn substeps(&self) -> u32 {
        self.substeps
    }

    /// The RK4 step `h = Ts / substeps`, s.
    #[must_use]
    pub fn h(&self) -> f64 {
        self.ts / f64::from(self.substeps)
    }

    /// The recording decimation (1 records every sample).
    #[must_use]
    pub fn record_every(&self) -> u32 {
        self.record_every
    }

    /// The divergence bound on `|q_i|` and `|q̇_i|`.
    #[must_use]
    pub fn divergence_limit(&self) -> f64 {
        self.divergence_limit
    }

    /// The number of controller samples `N = round(t_end / Ts)`; samples are `k = 0, …, N − 1`.
    #[must_use]
    pub fn n_samples(&self) -> u64 {
        self.n_samples
    }

    /// The sampling instant `t_k = k·Ts`, from the integer counter.
    #[must_use]
    pub fn sample_time(&self, k: u64) -> f64 {
        sample_time(k, self.ts)
    }
}

/// `t_k = k·Ts` computed from the counter. The one place the loop turns `k` into a time.
#[allow(clippy::cast_precision_loss)] // exact for k ≤ 2^53, which `SimConfig::new` enforces
pub(crate) fn sample_time(k: u64, ts: f64) -> f64 {
    k as f64 * ts
}

#[cfg(test)]
mod tests;
