//! From a scenario to runs: one statically typed closed loop per controller.
//!
//! The plant model, the nominal model, the observer and the controller family each select a
//! concrete type; a chain of small generic functions picks them one at a time
//! (`plant → nominal → observer → controller → run`), so every loop is monomorphic and the
//! wiring is written once.

use crate::build::{self, ControllerParts, LawChoice, SurfaceChoice};
use crate::error::ScenarioError;
use crate::schema::{ControllerKind, PlantModel, Scenario};
use tethys_controllers::{ReachingLaw, SlidingModeController};
use tethys_observers::{DisturbanceOutput, Hostdo, HostdoGains, NoObserver, Observer};
use tethys_plant::{Dynamics, TwoLinkArm, TwoLinkParams, UnderwaterTwoLink};
use tethys_sim::{ClosedLoop, Metrics, MetricsAccumulator, Outcome, Recorder, Sample};
use tethys_surfaces::SlidingSurface;

/// What to keep from a run.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RunOptions {
    /// Keep every controller sample in [`RunOutput::samples`] (default `true`; a 20 s run at
    /// Ts = 0.01 s is 2000 samples). Sweeps set it to `false` and keep only the metrics.
    pub keep_samples: bool,
    /// Start of the steady-state window of the metrics, s; `None` (default) uses the scenario's
    /// `metrics.transient` (2 s unless the file says otherwise).
    pub transient: Option<f64>,
}

impl Default for RunOptions {
    fn default() -> Self {
        Self {
            keep_samples: true,
            transient: None,
        }
    }
}

impl RunOptions {
    /// Metrics only, no samples (for sweeps).
    #[must_use]
    pub fn metrics_only() -> Self {
        Self {
            keep_samples: false,
            transient: None,
        }
    }
}

/// The result of running one controller of a scenario, in the manner of python-control's
/// response objects: the data, the summary and how the run ended.
#[derive(Clone, Debug, PartialEq)]
pub struct RunOutput {
    /// The controller's name (unique within the scenario).
    pub name: String,
    /// The controller's family.
    pub kind: ControllerKind,
    /// Whether the controller compensated with the observer's `Δ̂`.
    pub compensate: bool,
    /// Every controller sample, in time order (empty with `keep_samples = false`).
    pub samples: Vec<Sample<2>>,
    /// The metrics of eq. (32) and the extra indices, over every recorded sample.
    pub metrics: Metrics<2>,
    /// How the run ended (completed or diverged), with the final state.
    pub outcome: Outcome<2>,
}

/// Runs controller `index` (from 0) of the scenario, keeping every sample.
///
/// # Errors
///
/// [`ScenarioError::NoSuchController`] for an index beyond the list, the validation errors of
/// [`Scenario::validate`], and [`ScenarioError::Simulation`] if a component fails. A run that
/// diverges is not an error: see [`RunOutput::outcome`].
pub fn run_controller(scenario: &Scenario, index: usize) -> Result<RunOutput, ScenarioError> {
    run_controller_with(scenario, index, &RunOptions::default())
}

/// Runs every controller of the scenario in order, keeping every sample.
///
/// # Errors
///
/// As [`run_controller`], for the first controller that fails.
pub fn run_all(scenario: &Scenario) -> Result<Vec<RunOutput>, ScenarioError> {
    run_all_with(scenario, &RunOptions::default())
}

/// Runs every controller of the scenario in order, with options.
///
/// # Errors
///
/// As [`run_controller`], for the first controller that fails.
pub fn run_all_with(
    scenario: &Scenario,
    options: &RunOptions,
) -> Result<Vec<RunOutput>, ScenarioError> {
    scenario.validate()?;
    (0..scenario.controllers.len())
        .map(|i| run_validated(scenario, i, options))
        .collect()
}

/// Runs controller `index` of the scenario, with options.
///
/// # Errors
///
/// As [`run_controller`].
pub fn run_controller_with(
    scenario: &Scenario,
    index: usize,
    options: &RunOptions,
) -> Result<RunOutput, ScenarioError> {
    if index >= scenario.controllers.len() {
        return Err(ScenarioError::NoSuchController {
            index,
            count: scenario.controllers.len(),
        });
    }
    scenario.validate()?;
    run_validated(scenario, index, options)
}

/// Everything of one run that is not a type choice.
struct Setup<'a> {
    scenario: &'a Scenario,
    index: usize,
    options: &'a RunOptions,
    parts: ControllerParts,
    nominal: (PlantModel, TwoLinkParams),
    observer: Option<(HostdoGains, DisturbanceOutput)>,
}

fn run_validated(
    scenario: &Scenario,
    index: usize,
    options: &RunOptions,
) -> Result<RunOutput, ScenarioError> {
    let setup = Setup {
        scenario,
        index,
        options,
        parts: build::controller(scenario, index)?,
        nominal: build::nominal(scenario)?,
        observer: build::observer(scenario)?,
    };
    let (model, params) = build::plant(scenario)?;
    match model {
        PlantModel::Underwater => with_plant(&setup, arm::<UnderwaterTwoLink>(&setup, params)?),
        PlantModel::Rigid => with_plant(&setup, arm::<TwoLinkArm>(&setup, params)?),
    }
}

/// The two arm models, built from their parameters.
trait Arm: Dynamics<2> + Clone + Sized {
    fn build(params: TwoLinkParams) -> Result<Self, tethys_plant::Error>;
}

impl Arm for TwoLinkArm {
    fn build(params: TwoLinkParams) -> Result<Self, tethys_plant::Error> {
        Self::new(params)
    }
}

impl Arm for UnderwaterTwoLink {
    fn build(params: TwoLinkParams) -> Result<Self, tethys_plant::Error> {
        Self::new(params)
    }
}

fn arm<A: Arm>(setup: &Setup<'_>, params: TwoLinkParams) -> Result<A, ScenarioError> {
    A::build(params).map_err(|e| simulation_error(setup, &e))
}

fn simulation_error(setup: &Setup<'_>, e: &dyn core::fmt::Display) -> ScenarioError {
    ScenarioError::Simulation {
        controller: setup
            .scenario
            .controllers
            .get(setup.index)
            .map_or_else(String::new, |c| c.name.clone()),
        message: e.to_string(),
    }
}

fn with_plant<P: Dynamics<2>>(setup: &Setup<'_>, plant: P) -> Result<RunOutput, ScenarioError> {
    let (model, params) = setup.nominal;
    match model {
        PlantModel::Underwater => {
            with_nominal(setup, plant, arm::<UnderwaterTwoLink>(setup, params)?)
        }
        PlantModel::Rigid => with_nominal(setup, plant, arm::<TwoLinkArm>(setup, params)?),
    }
}

fn with_nominal<P: Dynamics<2>, M: Dynamics<2> + Clone>(
    setup: &Setup<'_>,
    plant: P,
    nominal: M,
) -> Result<RunOutput, ScenarioError> {
    match setup.observer {
        None => with_observer(setup, plant, nominal, NoObserver::<2>::new()),
        Some((gains, output)) => {
            let observer = Hostdo::<M, 2>::new(nominal.clone(), gains).with_output(output);
            with_observer(setup, plant, nominal, observer)
        }
    }
}

fn with_observer<P: Dynamics<2>, M: Dynamics<2> + Clone, O: Observer<2>>(
    setup: &Setup<'_>,
    plant: P,
    nominal: M,
    observer: O,
) -> Result<RunOutput, ScenarioError> {
    let ControllerParts { surface, law, .. } = setup.parts;
    match (surface, law) {
        (SurfaceChoice::Linear(s), LawChoice::Exponential(l)) => {
            simulate(setup, plant, nominal, observer, s, l)
        }
        (SurfaceChoice::Nsm(s), LawChoice::Exponential(l)) => {
            simulate(setup, plant, nominal, observer, s, l)
        }
        (SurfaceChoice::Nftsm(s), LawChoice::Exponential(l)) => {
            simulate(setup, plant, nominal, observer, s, l)
        }
        (SurfaceChoice::Nftsm(s), LawChoice::Asta(l)) => {
            simulate(setup, plant, nominal, observer, s, l)
        }
        // The schema pairs the adaptive law only with the NFTSM surface.
        (SurfaceChoice::Linear(_) | SurfaceChoice::Nsm(_), LawChoice::Asta(_)) => {
            Err(simulation_error(
                setup,
                &"the adaptive super-twisting law needs the NFTSM surface",
            ))
        }
    }
}

/// The recorder of a run: optional samples plus the metrics.
struct Collect {
    samples: Option<Vec<Sample<2>>>,
    metrics: MetricsAccumulator<2>,
}

impl Recorder<2> for Collect {
    fn record(&mut self, sample: &Sample<2>) {
        if let Some(v) = &mut self.samples {
            v.push(*sample);
        }
        self.metrics.record(sample);
    }
}

fn simulate<P, M, O, S, L>(
    setup: &Setup<'_>,
    plant: P,
    nominal: M,
    observer: O,
    surface: S,
    law: L,
) -> Result<RunOutput, ScenarioError>
where
    P: Dynamics<2>,
    M: Dynamics<2> + Clone,
    O: Observer<2>,
    S: SlidingSurface<2>,
    L: ReachingLaw<2>,
{
    let s = setup.scenario;
    let parts = &setup.parts;
    let mut controller = SlidingModeController::new(nominal.clone(), surface, law)
        .with_disturbance_compensation(parts.compensate);
    if let Some(limit) = parts.torque_limit {
        controller = controller
            .with_torque_limit(limit)
            .map_err(|e| simulation_error(setup, &e))?;
    }
    let mut closed_loop = ClosedLoop::new(plant, nominal, observer, controller)
        .with_disturbance(build::disturbance(s)?)
        .with_sensor(build::sensor(s)?);
    let config = build::config(s)?;
    let transient = setup.options.transient.unwrap_or(s.metrics.transient);
    let mut recorder = Collect {
        samples: setup.options.keep_samples.then(|| {
            Vec::with_capacity(usize::try_from(config.n_samples()).map_or(0, |n| n.min(1 << 20)))
        }),
        metrics: MetricsAccumulator::for_config(&config, transient),
    };
    let outcome = closed_loop
        .run(
            &build::reference(s)?,
            build::initial_state(s)?,
            &config,
            &mut recorder,
        )
        .map_err(|e| simulation_error(setup, &e))?;
    let spec = s
        .controllers
        .get(setup.index)
        .ok_or(ScenarioError::NoSuchController {
            index: setup.index,
            count: s.controllers.len(),
        })?;
    Ok(RunOutput {
        name: spec.name.clone(),
        kind: spec.kind(),
        compensate: parts.compensate,
        samples: recorder.samples.unwrap_or_default(),
        metrics: recorder.metrics.finish(),
        outcome,
    })
}
