//! The closed-loop simulation of Tethys.
//!
//! [`ClosedLoop`] composes a true plant ([`Dynamics`](tethys_plant::Dynamics)), a nominal model
//! (only for the record of the true lumped disturbance `Δ`, NOTES 7), an
//! [`Observer`](tethys_observers::Observer), a [`Controller`](tethys_controllers::Controller),
//! an external [`Disturbance`] `τ_edis` of eq. (1) and a [`Sensor`], and runs them along a
//! [`Trajectory`] with the sampling semantics the paper leaves unstated (NOTES 20, 21):
//!
//! - the controller is sampled at `t_k = k·Ts`, `k = 0, …, N − 1`, with `t_k` computed from the
//!   integer counter, and its torque is held over `[t_k, t_k + Ts)` (zero-order hold);
//! - the true plant is integrated by classical RK4 with `h = Ts / substeps`, `τ_edis` evaluated
//!   at every stage time and stage state ([`rk4_step`]);
//! - within a period, exactly: (1) `y_k = sensor.measure(k, x_k)`; (2) `τ_k = controller.step`
//!   with the observer's current `Δ̂` (the controller advances its own integrals and adaptive
//!   gains after computing `τ_k`); (3) `observer.update(y_k, τ_k, Ts)`; (4) integrate the plant
//!   over the period with `τ_k` held; (5) record the [`Sample`] of `t_k`.
//!
//! Each sample is a typed record ([`Sample`]) offered to a [`Recorder`]: [`Discard`], a `Vec`,
//! the streaming [`MetricsAccumulator`] (eq. (32) and the chattering and observer indices,
//! [`Metrics`]), a [`TraceHash`] for golden files, [`EveryKth`] for decimation, and pairs of
//! these. [`write_trace_csv`] writes a trace in the columns of NOTES 24.
//!
//! A run that leaves the admissible set (NaN, infinity, a state beyond the divergence limit)
//! returns `Ok` with [`StopReason::Diverged`]; an invalid setup or a component's own error is an
//! `Err(`[`SimError`]`)`. Nothing in the crate panics on user input, and the loop does not
//! allocate.
//!
//! # Example
//!
//! A unit mass under a PD law, tracking the paper's reference against the paper's disturbance:
//!
//! ```
//! use tethys_controllers::{ControlContext, Controller, Error};
//! use tethys_core::{JointState, Matrix, Vector};
//! use tethys_observers::NoObserver;
//! use tethys_plant::Dynamics;
//! use tethys_sim::{
//!     ClosedLoop, EveryKth, MetricsAccumulator, PaperDisturbance, PaperTrajectory, SimConfig,
//!     write_trace_csv,
//! };
//!
//! struct UnitMass;
//! impl Dynamics<1> for UnitMass {
//!     fn mass_matrix(&self, _q: &Vector<1>) -> Matrix<1> { Matrix::<1>::identity() }
//!     fn coriolis_matrix(&self, _q: &Vector<1>, _qd: &Vector<1>) -> Matrix<1> { Matrix::<1>::zeros() }
//!     fn gravity(&self, _q: &Vector<1>) -> Vector<1> { Vector::<1>::zeros() }
//! }
//!
//! struct Pd;
//! impl Controller<1> for Pd {
//!     fn step(&mut self, ctx: &ControlContext<1>) -> Result<Vector<1>, Error> {
//!         let (e, ed) = (ctx.state.q - ctx.reference.q, ctx.state.qd - ctx.reference.qd);
//!         Ok(ctx.reference.qdd - 400.0 * e - 40.0 * ed)
//!     }
//! }
//!
//! # fn main() -> Result<(), Box<dyn std::error::Error>> {
//! let config = SimConfig::new(20.0, 0.01, 10)?;
//! let mut sim = ClosedLoop::new(UnitMass, UnitMass, NoObserver::<1>::new(), Pd)
//!     .with_disturbance(PaperDisturbance);
//!
//! // Metrics over all 2000 samples, and every 10th sample stored.
//! let mut recorder = (MetricsAccumulator::for_config(&config, 5.0), EveryKth::new(10, Vec::new())?);
//! let outcome = sim.run(&PaperTrajectory, JointState::zeros(), &config, &mut recorder)?;
//! assert!(outcome.is_completed());
//! assert_eq!(outcome.samples, 2000);
//!
//! let metrics = recorder.0.finish();
//! assert_eq!(metrics.samples, 2000);
//! assert!(metrics.max_abs_error_after_transient.unwrap()[0] < 0.01);
//! assert_eq!(metrics.integral_abs_error[0], 0.01 * metrics.iae[0]);
//!
//! let trace = recorder.1.into_inner();
//! assert_eq!(trace.len(), 200);
//! let mut csv = Vec::new();
//! write_trace_csv(&mut csv, &trace)?;
//! assert!(csv.starts_with(b"t,q1,dq1,qd,e1,u1,s1,dhat1,dtrue1,al1,be1\n"));
//! # Ok(())
//! # }
//! ```
#![deny(missing_docs)]

mod closed_loop;
mod config;
mod disturbance;
mod error;
mod integrate;
mod metrics;
mod recorder;
mod rng;
mod sample;
mod sensor;
mod sines;
mod trace;
mod trajectory;

pub use closed_loop::{ClosedLoop, DivergenceReason, Outcome, StopReason};
pub use config::SimConfig;
pub use disturbance::{
    BandLimitedNoise, ConstantDisturbance, Disturbance, NoDisturbance, PaperDisturbance,
    SinusoidalDisturbance,
};
pub use error::SimError;
pub use integrate::{integrate_period, rk4_step};
pub use metrics::{
    METRIC_NAMES, MetricRow, Metrics, MetricsAccumulator, REACHING_FRACTION, SMOOTHING_WINDOW,
};
pub use recorder::{Discard, EveryKth, Recorder};
pub use rng::SplitMix64;
pub use sample::{Sample, state_names};
pub use sensor::{NoisySensor, PerfectSensor, Sensor};
pub use sines::{SineSeries, SineTerm};
pub use trace::{TraceHash, has_shared_reference, trace_header, write_trace_csv};
pub use trajectory::{ConstantReference, PaperTrajectory, StepReference, SumOfSines, Trajectory};
