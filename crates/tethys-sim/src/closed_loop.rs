//! [`ClosedLoop`]: the true plant, the nominal model for the record of `Δ`, the observer, the
//! controller, the external disturbance and the sensor, run with the paper's sampling semantics.

use crate::config::{SimConfig, sample_time};
use crate::disturbance::{Disturbance, NoDisturbance};
use crate::error::SimError;
use crate::integrate::{StageFailure, TorqueMemo, acceleration, rk4_step_from};
use crate::recorder::Recorder;
use crate::sample::Sample;
use crate::sensor::{PerfectSensor, Sensor};
use crate::trajectory::Trajectory;
use core::fmt;
use tethys_controllers::{ControlContext, Controller};
use tethys_core::{JointState, Vector};
use tethys_observers::Observer;
use tethys_plant::{Dynamics, TrigAnchor};

/// Why a run left the admissible set.
#[derive(Clone, Copy, Debug, PartialEq)]
#[non_exhaustive]
pub enum DivergenceReason {
    /// The true state became NaN or infinite (or a stage of the integrator was).
    NonFiniteState,
    /// Some `|q_i|` or `|q̇_i|` exceeded the divergence limit; `value` is the largest.
    StateLimitExceeded {
        /// The offending absolute value.
        value: f64,
    },
    /// The controller returned a NaN or infinite torque.
    NonFiniteTorque,
    /// The sensor returned a NaN or infinite measurement.
    NonFiniteMeasurement,
    /// The observer's disturbance estimate `Δ̂` was NaN or infinite.
    NonFiniteEstimate,
    /// The external disturbance was NaN or infinite at `(t_k, x_k)`.
    NonFiniteDisturbance,
}

impl fmt::Display for DivergenceReason {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::NonFiniteState => write!(f, "non-finite state"),
            Self::StateLimitExceeded { value } => {
                write!(f, "state beyond the divergence limit (|x| = {value})")
            }
            Self::NonFiniteTorque => write!(f, "non-finite torque"),
            Self::NonFiniteMeasurement => write!(f, "non-finite measurement"),
            Self::NonFiniteEstimate => write!(f, "non-finite disturbance estimate"),
            Self::NonFiniteDisturbance => write!(f, "non-finite external disturbance"),
        }
    }
}

/// How a run ended.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum StopReason {
    /// All `N` samples ran.
    Completed,
    /// The run left the admissible set at time `t`.
    Diverged {
        /// When: `t_k` for a problem found at a sample (torque, measurement, estimate,
        /// disturbance); the end of the RK4 substep in which the state left the admissible set
        /// otherwise.
        t: f64,
        /// What.
        reason: DivergenceReason,
    },
}

impl fmt::Display for StopReason {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Completed => write!(f, "completed"),
            Self::Diverged { t, reason } => write!(f, "diverged at t = {t} s: {reason}"),
        }
    }
}

/// The result of a run that did not fail.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Outcome<const N: usize> {
    /// Completed, or diverged (when and why).
    pub stop: StopReason,
    /// The number of samples whose record was produced (and offered to the recorder subject to
    /// `record_every`): `N` when completed; `k + 1` when the state diverged while integrating
    /// period `k`; `k` when sample `k` itself was not admissible.
    pub samples: u64,
    /// The last state that passed the checks: `x_N` when completed.
    pub final_state: JointState<N>,
    /// The time of `final_state`: `N·Ts` when completed.
    pub final_time: f64,
}

impl<const N: usize> Outcome<N> {
    /// `true` if the run completed.
    #[must_use]
    pub fn is_completed(&self) -> bool {
        self.stop == StopReason::Completed
    }
}

/// A closed loop: the parts of an experiment, run by [`run`](ClosedLoop::run).
///
/// - `P`, the **true plant** ([`Dynamics`]), integrated with the external disturbance `D`;
/// - `M`, a **nominal model** ([`Dynamics`]) used *only* to record the true lumped disturbance
///   `Δ_true = fd_P(x_k, τ_k + τ_edis) − fd_M(x_k, τ_k)` (NOTES 7); the controller and the
///   observer own their own nominal models;
/// - `O`, the observer ([`Observer`]), whose `Δ̂` the loop passes to the controller;
/// - `C`, the controller ([`Controller`]);
/// - `D`, the external disturbance `τ_edis` ([`Disturbance`], default [`NoDisturbance`]);
/// - `S`, the sensor ([`Sensor`], default [`PerfectSensor`]).
///
/// The loop is generic (no `dyn` in the hot path). All parts are also usable by reference or
/// boxed (`&P`, `&mut C`, `Box<dyn Controller<N>>`, … implement the traits). The controller's
/// feedback is the measured state `y_k`; of the observer the loop reads only `Δ̂`
/// ([`Observer::disturbance`]).
#[derive(Clone, Debug)]
pub struct ClosedLoop<P, M, O, C, D = NoDisturbance, S = PerfectSensor> {
    plant: P,
    nominal: M,
    observer: O,
    controller: C,
    disturbance: D,
    sensor: S,
}

impl<P, M, O, C> ClosedLoop<P, M, O, C> {
    /// A loop with no external disturbance and a perfect sensor.
    #[must_use]
    pub fn new(plant: P, nominal: M, observer: O, controller: C) -> Self {
        Self {
            plant,
            nominal,
            observer,
            controller,
            disturbance: NoDisturbance,
            sensor: PerfectSensor,
        }
    }
}

impl<P, M, O, C, D, S> ClosedLoop<P, M, O, C, D, S> {
    /// The same loop with the external disturbance `disturbance`.
    #[must_use]
    pub fn with_disturbance<D2>(self, disturbance: D2) -> ClosedLoop<P, M, O, C, D2, S> {
        ClosedLoop {
            plant: self.plant,
            nominal: self.nominal,
            observer: self.observer,
            controller: self.controller,
            disturbance,
            sensor: self.sensor,
        }
    }

    /// The same loop with the sensor `sensor`.
    #[must_use]
    pub fn with_sensor<S2>(self, sensor: S2) -> ClosedLoop<P, M, O, C, D, S2> {
        ClosedLoop {
            plant: self.plant,
            nominal: self.nominal,
            observer: self.observer,
            controller: self.controller,
            disturbance: self.disturbance,
            sensor,
        }
    }

    /// The true plant.
    #[must_use]
    pub fn plant(&self) -> &P {
        &self.plant
    }
    /// The true plant, mutably.
    pub fn plant_mut(&mut self) -> &mut P {
        &mut self.plant
    }
    /// The nominal model used for `Δ_true`.
    #[must_use]
    pub fn nominal(&self) -> &M {
        &self.nominal
    }
    /// The nominal model, mutably.
    pub fn nominal_mut(&mut self) -> &mut M {
        &mut self.nominal
    }
    /// The observer (after a run: its final state).
    #[must_use]
    pub fn observer(&self) -> &O {
        &self.observer
    }
    /// The observer, mutably.
    pub fn observer_mut(&mut self) -> &mut O {
        &mut self.observer
    }
    /// The controller (after a run: its final state).
    #[must_use]
    pub fn controller(&self) -> &C {
        &self.controller
    }
    /// The controller, mutably.
    pub fn controller_mut(&mut self) -> &mut C {
        &mut self.controller
    }
    /// The external disturbance.
    #[must_use]
    pub fn disturbance(&self) -> &D {
        &self.disturbance
    }
    /// The external disturbance, mutably.
    pub fn disturbance_mut(&mut self) -> &mut D {
        &mut self.disturbance
    }
    /// The sensor.
    #[must_use]
    pub fn sensor(&self) -> &S {
        &self.sensor
    }
    /// The sensor, mutably.
    pub fn sensor_mut(&mut self) -> &mut S {
        &mut self.sensor
    }
    /// The parts `(plant, nominal, observer, controller, disturbance, sensor)`.
    #[must_use]
    pub fn into_parts(self) -> (P, M, O, C, D, S) {
        (
            self.plant,
            self.nominal,
            self.observer,
            self.controller,
            self.disturbance,
            self.sensor,
        )
    }

    /// Runs the loop from the true initial state `x0` for `config.n_samples()` samples,
    /// tracking `reference`, and offers every `config.record_every()`-th sample to `recorder`.
    ///
    /// At the start, the sensor and the controller are reset; the observer is reset with the
    /// first measurement `y_0` (for a perfect sensor, `x0`). Then, for `k = 0, …, N − 1`, with
    /// `t_k = k·Ts` from the counter (NOTES 20, 21):
    /// 1. `y_k = sensor.measure(k, x_k)`;
    /// 2. `τ_k = controller.step(ctx)` with `ctx = { t_k, Ts, y_k, reference(t_k),
    ///    observer.disturbance() }` (the controller advances its own states after computing
    ///    `τ_k`);
    /// 3. `observer.update(y_k, τ_k, Ts)`;
    /// 4. the plant is integrated over `[t_k, t_k + Ts)` by `substeps` RK4 steps of
    ///    `h = Ts/substeps`, `τ_k` held, `τ_edis` at every stage time and stage state
    ///    (substep `j` starts at `t_k + j·h`);
    /// 5. the sample of `t_k` is offered to the recorder if `k % record_every == 0`.
    ///
    /// No allocation happens in the loop itself; a [`Discard`](crate::Discard) recorder keeps
    /// the run allocation-free if the components are.
    ///
    /// # Divergence and errors
    ///
    /// A run that leaves the admissible set returns `Ok` with [`StopReason::Diverged`], after
    /// recording every admissible sample: a non-finite measurement, `Δ̂`, torque or `τ_edis(t_k)`
    /// stops the run at `t_k` before sample `k` is recorded; a non-finite state, or a `|q_i|` or
    /// `|q̇_i|` above the divergence limit, found after any RK4 substep (or a plant failure on a
    /// non-finite stage state) stops it after sample `k` is recorded.
    ///
    /// # Errors
    ///
    /// - [`SimError::InvalidInitialState`] if `x0` is not finite or exceeds the divergence limit;
    /// - [`SimError::Controller`], [`SimError::Observer`], [`SimError::Plant`],
    ///   [`SimError::NominalModel`] if a component reports its own error on finite input. The
    ///   recorder then holds the samples before the failing one.
    pub fn run<const N: usize, R, Rec>(
        &mut self,
        reference: &R,
        x0: JointState<N>,
        config: &SimConfig,
        recorder: &mut Rec,
    ) -> Result<Outcome<N>, SimError>
    where
        P: Dynamics<N>,
        M: Dynamics<N>,
        O: Observer<N>,
        C: Controller<N>,
        D: Disturbance<N>,
        S: Sensor<N>,
        R: Trajectory<N> + ?Sized,
        Rec: Recorder<N> + ?Sized,
    {
        let limit = config.divergence_limit();
        if !x0.is_finite() {
            return Err(SimError::InvalidInitialState {
                reason: "the initial state is not finite",
            });
        }
        if largest_beyond(&x0, limit).is_some() {
            return Err(SimError::InvalidInitialState {
                reason: "the initial state exceeds the divergence limit",
            });
        }
        let ts = config.ts();
        let n = config.n_samples();
        let every = u64::from(config.record_every());

        self.sensor.reset();
        self.controller.reset();

        let mut x = x0;
        // τ_edis of a state-independent disturbance, reused at equal stage times (bit for bit).
        let mut memo = TorqueMemo::new(&self.disturbance);
        for k in 0..n {
            let t = sample_time(k, ts);
            let stop_at_sample = |reason| Outcome {
                stop: StopReason::Diverged { t, reason },
                samples: k,
                final_state: x,
                final_time: t,
            };

            // (1) Measure.
            let measured = self.sensor.measure(k, &x);
            if !measured.is_finite() {
                return Ok(stop_at_sample(DivergenceReason::NonFiniteMeasurement));
            }
            if k == 0 {
                self.observer.reset(&measured);
            }

            // (2) The controller computes τ_k from the observer's current Δ̂.
            let dhat = self.observer.disturbance();
            if dhat.is_some_and(|d| !all_finite(&d)) {
                return Ok(stop_at_sample(DivergenceReason::NonFiniteEstimate));
            }
            let ctx = ControlContext {
                t,
                ts,
                state: measured,
                reference: reference.sample(t),
                disturbance: dhat,
            };
            // A controller whose own arithmetic overflows on finite input reports it as an error;
            // in a closed loop that is divergence, not a failure of the set-up.
            let tau = match self.controller.step(&ctx) {
                Err(tethys_controllers::Error::NonFiniteOutput { .. }) => {
                    return Ok(stop_at_sample(DivergenceReason::NonFiniteTorque));
                }
                other => other?,
            };
            if !all_finite(&tau) {
                return Ok(stop_at_sample(DivergenceReason::NonFiniteTorque));
            }
            let telemetry = self.controller.telemetry();

            // (3) The observer advances with y_k and τ_k.
            match self.observer.update(&measured, &tau, ts) {
                Err(tethys_observers::Error::NonFiniteResult { .. }) => {
                    return Ok(stop_at_sample(DivergenceReason::NonFiniteEstimate));
                }
                other => other?,
            }

            // The record of Δ_true (NOTES 7); the true acceleration is RK4's first stage.
            memo.anchor_at(t);
            let tau_ext = memo.torque(&self.disturbance, t, &x);
            if !all_finite(&tau_ext) {
                return Ok(stop_at_sample(DivergenceReason::NonFiniteDisturbance));
            }
            // The trigonometry of q_k, shared by the two models and the stages of the period
            // (for models that use it, see `Dynamics::forward_dynamics_near`).
            let anchor = (self.plant.uses_trig_anchor() || self.nominal.uses_trig_anchor())
                .then(|| TrigAnchor::new(&x.q));
            let anchor = anchor.as_ref();
            let a_true = match anchor {
                Some(anchor) => {
                    self.plant
                        .forward_dynamics_near(anchor, &x.q, &x.qd, &(tau + tau_ext))?
                }
                None => self.plant.forward_dynamics(&x.q, &x.qd, &(tau + tau_ext))?,
            };
            let a_nominal = match anchor {
                Some(anchor) => self
                    .nominal
                    .forward_dynamics_near(anchor, &x.q, &x.qd, &tau),
                None => self.nominal.forward_dynamics(&x.q, &x.qd, &tau),
            }
            .map_err(SimError::NominalModel)?;

            // (4) Integrate over [t_k, t_k + Ts) with τ_k held.
            let anchor = anchor.filter(|_| self.plant.uses_trig_anchor());
            let integration = self.integrate_period(t, x, &tau, a_true, config, &mut memo, anchor);

            // (5) Record the sample of t_k.
            if k % every == 0 {
                recorder.record(&Sample {
                    k,
                    t,
                    state: x,
                    measured,
                    reference: ctx.reference,
                    tau,
                    telemetry,
                    dhat,
                    dtrue: a_true - a_nominal,
                    tau_ext,
                });
            }

            match integration {
                Ok(next) => x = next,
                Err(Interrupted::Diverged {
                    t: t_div,
                    reason,
                    last,
                    t_last,
                }) => {
                    return Ok(Outcome {
                        stop: StopReason::Diverged { t: t_div, reason },
                        samples: k + 1,
                        final_state: last,
                        final_time: t_last,
                    });
                }
                Err(Interrupted::Failed(e)) => return Err(SimError::Plant(e)),
            }
        }
        Ok(Outcome {
            stop: StopReason::Completed,
            samples: n,
            final_state: x,
            final_time: sample_time(n, ts),
        })
    }

    /// Integrates one sample period from `(t_k, x_k)`; `a1` is the true acceleration at
    /// `(t_k, x_k)`, the first stage of the first substep; `anchor`, if any, the trigonometry of
    /// `q_k` for every stage of the period.
    #[allow(clippy::too_many_arguments)]
    fn integrate_period<const N: usize>(
        &self,
        t_k: f64,
        x_k: JointState<N>,
        tau: &Vector<N>,
        a1: Vector<N>,
        config: &SimConfig,
        memo: &mut TorqueMemo<N>,
        anchor: Option<&TrigAnchor<N>>,
    ) -> Result<JointState<N>, Interrupted<N>>
    where
        P: Dynamics<N>,
        D: Disturbance<N>,
    {
        let h = config.h();
        let limit = config.divergence_limit();
        // `|v| ≤ bound` holds exactly for the finite values within the limit (the limit may be
        // infinite).
        let bound = limit.min(f64::MAX);
        let mut x = x_k;
        let mut a_first = a1;
        for j in 0..config.substeps() {
            let t_s = t_k + f64::from(j) * h;
            let t_end = t_s + h;
            if j > 0 {
                a_first = acceleration(&self.plant, &self.disturbance, memo, anchor, t_s, &x, tau)
                    .map_err(|f| Interrupted::from_stage(f, t_end, x, t_s))?;
            }
            let next = rk4_step_from(
                &self.plant,
                &self.disturbance,
                memo,
                anchor,
                t_s,
                &x,
                tau,
                h,
                &a_first,
            )
            .map_err(|f| Interrupted::from_stage(f, t_end, x, t_s))?;
            // One comparison per component on the admissible path; the reason is sorted out
            // only when a component fails it.
            if !within(&next, bound) {
                if !next.is_finite() {
                    return Err(Interrupted::diverged(
                        t_end,
                        DivergenceReason::NonFiniteState,
                        x,
                        t_s,
                    ));
                }
                if let Some(value) = largest_beyond(&next, limit) {
                    return Err(Interrupted::diverged(
                        t_end,
                        DivergenceReason::StateLimitExceeded { value },
                        x,
                        t_s,
                    ));
                }
            }
            x = next;
        }
        Ok(x)
    }
}

/// Why the integration of a period stopped early.
enum Interrupted<const N: usize> {
    Diverged {
        t: f64,
        reason: DivergenceReason,
        last: JointState<N>,
        t_last: f64,
    },
    Failed(tethys_plant::Error),
}

impl<const N: usize> Interrupted<N> {
    fn diverged(t: f64, reason: DivergenceReason, last: JointState<N>, t_last: f64) -> Self {
        Self::Diverged {
            t,
            reason,
            last,
            t_last,
        }
    }

    fn from_stage(f: StageFailure, t: f64, last: JointState<N>, t_last: f64) -> Self {
        if f.finite_input {
            Self::Failed(f.source)
        } else {
            Self::diverged(t, DivergenceReason::NonFiniteState, last, t_last)
        }
    }
}

fn all_finite<const N: usize>(v: &Vector<N>) -> bool {
    v.iter().all(|x| x.is_finite())
}

/// `true` if every `|q_i|`, `|q̇_i|` is at most `bound` (false for NaN).
#[inline(always)]
fn within<const N: usize>(x: &JointState<N>, bound: f64) -> bool {
    x.q.iter().chain(x.qd.iter()).all(|v| v.abs() <= bound)
}

/// The largest `|q_i|`, `|q̇_i|` if it is above `limit`.
fn largest_beyond<const N: usize>(x: &JointState<N>, limit: f64) -> Option<f64> {
    let largest =
        x.q.iter()
            .chain(x.qd.iter())
            .fold(0.0_f64, |m, v| m.max(v.abs()));
    (largest > limit).then_some(largest)
}
