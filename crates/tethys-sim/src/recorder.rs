//! The [`Recorder`] trait (the sink for per-sample records) and the basic recorders.

use crate::error::SimError;
use crate::sample::Sample;

/// A sink for [`Sample`]s. The loop calls [`record`](Recorder::record) once per offered sample,
/// in order of `k` (every sample, or every `record_every`-th, see
/// [`SimConfig::with_record_every`](crate::SimConfig::with_record_every)).
///
/// Implementations:
/// - [`Discard`]: keeps nothing (and allocates nothing);
/// - `Vec<Sample<N>>`: appends (reserve `n_samples` beforehand to avoid reallocations);
/// - `&mut R`: forwards;
/// - `(A, B)`: records into both;
/// - [`EveryKth`]: forwards only samples with `k % every == 0`;
/// - [`MetricsAccumulator`](crate::MetricsAccumulator): accumulates the metrics;
/// - [`TraceHash`](crate::TraceHash): hashes every recorded bit.
///
/// For metrics over all samples and a decimated stored trace, pass
/// `&mut (MetricsAccumulator::new(ts, transient), EveryKth::new(10, Vec::new())?)`.
pub trait Recorder<const N: usize> {
    /// Records one sample.
    fn record(&mut self, sample: &Sample<N>);
}

/// Records nothing.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Discard;

impl<const N: usize> Recorder<N> for Discard {
    fn record(&mut self, _sample: &Sample<N>) {}
}

impl<const N: usize> Recorder<N> for Vec<Sample<N>> {
    fn record(&mut self, sample: &Sample<N>) {
        self.push(*sample);
    }
}

/// Implements [`Recorder`] for pointer types by forwarding every method to the pointee.
macro_rules! forward_recorder {
    ($($pointer:ty),+) => {$(
        impl<const N: usize, R: Recorder<N> + ?Sized> Recorder<N> for $pointer {
            fn record(&mut self, sample: &Sample<N>) {
                (**self).record(sample);
            }
        }
    )+};
}

forward_recorder!(&mut R, Box<R>);

impl<const N: usize, A: Recorder<N>, B: Recorder<N>> Recorder<N> for (A, B) {
    fn record(&mut self, sample: &Sample<N>) {
        self.0.record(sample);
        self.1.record(sample);
    }
}

/// Forwards to `inner` only the samples with `k % every == 0` (decimation by the sample index,
/// so it composes with the loop's own `record_every`).
#[derive(Clone, Debug, PartialEq)]
pub struct EveryKth<R> {
    every: u64,
    inner: R,
}

impl<R> EveryKth<R> {
    /// Keeps every `every`-th sample in `inner`.
    ///
    /// # Errors
    ///
    /// [`SimError::InvalidParameter`] if `every` is 0.
    pub fn new(every: u32, inner: R) -> Result<Self, SimError> {
        if every == 0 {
            return Err(SimError::invalid("every", 0.0, "must be at least 1"));
        }
        Ok(Self {
            every: u64::from(every),
            inner,
        })
    }

    /// The decimation factor.
    #[must_use]
    pub fn every(&self) -> u64 {
        self.every
    }

    /// The wrapped recorder.
    #[must_use]
    pub fn inner(&self) -> &R {
        &self.inner
    }

    /// The wrapped recorder, mutably.
    pub fn inner_mut(&mut self) -> &mut R {
        &mut self.inner
    }

    /// Unwraps the recorder.
    #[must_use]
    pub fn into_inner(self) -> R {
        self.inner
    }
}

impl<const N: usize, R: Recorder<N>> Recorder<N> for EveryKth<R> {
    fn record(&mut self, sample: &Sample<N>) {
        if sample.k.is_multiple_of(self.every) {
            self.inner.record(sample);
        }
    }
}
