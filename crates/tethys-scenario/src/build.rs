//! From a [`Scenario`] to validated components: every range check is the component
//! constructor's own, and its typed error is reported against the scenario key it came from.
//! [`Scenario::validate`] builds everything once and throws it away; the runner builds the same
//! parts again and wires them into a closed loop.

use crate::error::ScenarioError;
use crate::path::KeyPath;
use crate::schema::{
    AdaptationSpec, BetaPlacementSpec, CnftAstaSpec, ControlLaw, ExponentSpec, JointValues,
    ObserverOutput, ObserverSpec, PlantModel, Scenario, SensorSpec, Signal,
};
use std::collections::HashMap;
use tethys_controllers::{
    Adaptation, AdaptiveSuperTwisting, BetaPlacement, CnftAstaParams, ExponentialReaching,
    ReachingParams, Smc,
};
use tethys_core::{JointState, Reference, Vector};
use tethys_observers::{DisturbanceOutput, HostdoGains};
use tethys_plant::{TwoLinkArm, TwoLinkParams};
use tethys_sim::{
    BandLimitedNoise, ConstantDisturbance, ConstantReference, Disturbance, NoDisturbance,
    NoisySensor, PaperDisturbance, PaperTrajectory, PerfectSensor, Sensor, SimConfig, SineSeries,
    SineTerm, SinusoidalDisturbance, StepReference, SumOfSines, Trajectory,
};
use tethys_surfaces::{Exponent, Linear, Nftsm, Nsm};

// ---------------------------------------------------------------------------------------------
// Error mapping: component errors → scenario key paths.

fn surface_error(
    path: &KeyPath,
    exponent: ExponentSpec,
    e: &tethys_surfaces::Error,
) -> ScenarioError {
    match e {
        tethys_surfaces::Error::InvalidParameter { name, value, rule } => {
            // The exponent's error is named `lp`; point at `l` when the file gave `l` and `p`.
            let key = match (*name, exponent) {
                ("lp", ExponentSpec::Odd { l, p }) => {
                    return ScenarioError::invalid(
                        path.key("l").render(),
                        format!("l = {l}, p = {p} give l/p = {value}; {rule}"),
                    );
                }
                (name, _) => name,
            };
            ScenarioError::out_of_range(path.key(key).render(), *value, rule)
        }
        other => ScenarioError::invalid(path.render(), other.to_string()),
    }
}

/// A component error that may name a parameter: `(name, value, rule)`.
trait ParameterError: core::fmt::Display {
    fn parameter(&self) -> Option<(&'static str, f64, &'static str)>;
}

macro_rules! parameter_error {
    ($($error:path => $name:ident, $rule:ident;)*) => {$(
        impl ParameterError for $error {
            fn parameter(&self) -> Option<(&'static str, f64, &'static str)> {
                match self {
                    Self::InvalidParameter { $name, value, $rule } => Some((*$name, *value, *$rule)),
                    _ => None,
                }
            }
        }
    )*};
}

parameter_error! {
    tethys_plant::Error => field, reason;
    tethys_controllers::Error => name, reason;
    tethys_observers::Error => name, reason;
    tethys_sim::SimError => name, reason;
}

/// A component error at the table `path`: a named parameter becomes `path.<key>`, where `keys`
/// maps the constructor's parameter names to ours (unlisted names are kept).
fn component_error(path: &KeyPath, keys: &[(&str, &str)], e: &dyn ParameterError) -> ScenarioError {
    match e.parameter() {
        Some((name, value, rule)) => {
            let key = keys
                .iter()
                .find(|(theirs, _)| *theirs == name)
                .map_or(name, |(_, ours)| *ours);
            ScenarioError::out_of_range(path.key(key).render(), value, rule)
        }
        None => ScenarioError::invalid(path.render(), e.to_string()),
    }
}

fn plant_error(prefix: &str, e: &tethys_plant::Error) -> ScenarioError {
    component_error(&KeyPath::root().key(prefix), &[], e)
}

fn controller_error(path: &KeyPath, e: &tethys_controllers::Error) -> ScenarioError {
    component_error(path, &[], e)
}

fn observer_error(path: &KeyPath, e: &tethys_observers::Error) -> ScenarioError {
    component_error(path, &[], e)
}

fn sim_error(path: &KeyPath, keys: &[(&str, &str)], e: &tethys_sim::SimError) -> ScenarioError {
    component_error(path, keys, e)
}

// ---------------------------------------------------------------------------------------------
// Plant, nominal model, observer.

/// The true plant's physics and parameters.
pub(crate) fn plant(s: &Scenario) -> Result<(PlantModel, TwoLinkParams), ScenarioError> {
    let p = s.plant.params();
    p.validate().map_err(|e| plant_error("plant", &e))?;
    Ok((s.plant.model, p))
}

/// The nominal model's physics and parameters.
pub(crate) fn nominal(s: &Scenario) -> Result<(PlantModel, TwoLinkParams), ScenarioError> {
    let n = &s.nominal;
    type Conflict<'a> = (&'a str, Option<f64>, &'a [(&'a str, Option<f64>)]);
    let conflicts: [Conflict<'_>; 2] = [
        ("mass_factor", n.mass_factor, &[("m1", n.m1), ("m2", n.m2)]),
        (
            "drag_factor",
            n.drag_factor,
            &[("drag_coeff", n.drag_coeff)],
        ),
    ];
    for (factor, value, explicit) in conflicts {
        let Some(v) = value else { continue };
        if !(v.is_finite() && v > 0.0) {
            return Err(ScenarioError::out_of_range(
                format!("nominal.{factor}"),
                v,
                "a factor must be positive and finite",
            ));
        }
        if let Some((key, _)) = explicit.iter().find(|(_, x)| x.is_some()) {
            return Err(ScenarioError::invalid(
                format!("nominal.{factor}"),
                format!("give either `{factor}` or an explicit `{key}`, not both"),
            ));
        }
    }
    let (model, p) = n.resolve(&s.plant);
    p.validate().map_err(|e| {
        let tethys_plant::Error::InvalidParameter { field, .. } = &e else {
            return plant_error("nominal", &e);
        };
        let from_factor = match *field {
            "m1" | "m2" if n.mass_factor.is_some() => Some("mass_factor"),
            "drag_coeff" if n.drag_factor.is_some() => Some("drag_factor"),
            _ => None,
        };
        match from_factor {
            Some(factor) => ScenarioError::invalid(
                format!("nominal.{factor}"),
                format!("gives an invalid nominal `{field}`: {e}"),
            ),
            None => plant_error("nominal", &e),
        }
    })?;
    Ok((model, p))
}

/// The HOSTDO's gains and output, or `None` without an observer.
pub(crate) fn observer(
    s: &Scenario,
) -> Result<Option<(HostdoGains, DisturbanceOutput)>, ScenarioError> {
    match &s.observer {
        ObserverSpec::None => Ok(None),
        ObserverSpec::Hostdo(h) => {
            let gains = HostdoGains::new(h.zeta1, h.zeta2, h.zeta3, h.zeta4)
                .map_err(|e| observer_error(&KeyPath::root().key("observer"), &e))?;
            let output = match h.output {
                ObserverOutput::ThirdState => DisturbanceOutput::ThirdState,
                ObserverOutput::ThirdStatePlusCorrection => {
                    DisturbanceOutput::ThirdStatePlusCorrection
                }
            };
            Ok(Some((gains, output)))
        }
    }
}

// ---------------------------------------------------------------------------------------------
// Controllers.

/// The sliding surface of a controller.
#[derive(Clone, Copy, Debug)]
pub(crate) enum SurfaceChoice {
    Linear(Linear),
    Nsm(Nsm),
    Nftsm(Nftsm),
}

/// The reaching law of a controller.
#[derive(Clone, Copy, Debug)]
pub(crate) enum LawChoice {
    Exponential(ExponentialReaching),
    Asta(AdaptiveSuperTwisting<2>),
}

/// The validated parts of controller `index`.
#[derive(Clone, Copy, Debug)]
pub(crate) struct ControllerParts {
    pub(crate) surface: SurfaceChoice,
    pub(crate) law: LawChoice,
    pub(crate) compensate: bool,
    pub(crate) torque_limit: Option<Vector<2>>,
}

fn exponent(spec: ExponentSpec) -> Result<Exponent, tethys_surfaces::Error> {
    match spec {
        ExponentSpec::Odd { l, p } => Exponent::from_odd(l, p),
        ExponentSpec::Ratio(r) => Exponent::from_ratio(r),
    }
}

fn cnft_params(p: &CnftAstaSpec) -> CnftAstaParams {
    CnftAstaParams {
        k1: p.k1,
        k2: p.k2,
        omega1: p.omega1,
        phi1: p.phi1,
        alpha_m: p.alpha_m,
        r0: p.r0,
        rho0: p.rho0,
        kappa: p.kappa,
        alpha0: p.alpha0,
        beta0: p.beta0,
        adaptation: match p.adaptation {
            AdaptationSpec::PerJoint => Adaptation::PerJoint,
            AdaptationSpec::Scalar => Adaptation::Scalar,
        },
        beta_placement: match p.beta_placement {
            BetaPlacementSpec::OutsideIntegral => BetaPlacement::OutsideIntegral,
            BetaPlacementSpec::InsideIntegral => BetaPlacement::InsideIntegral,
        },
    }
}

fn vector(v: JointValues) -> Vector<2> {
    Vector::<2>::new(v.0[0], v.0[1])
}

/// Builds and checks the surface, the reaching law and the options of controller `index`.
pub(crate) fn controller(s: &Scenario, index: usize) -> Result<ControllerParts, ScenarioError> {
    let spec = s
        .controllers
        .get(index)
        .ok_or(ScenarioError::NoSuchController {
            index,
            count: s.controllers.len(),
        })?;
    let path = KeyPath::root().key("controllers").index(index);
    let sp = path.key("surface");
    let reaching = |r: &crate::schema::ReachingSpec| {
        ExponentialReaching::new(ReachingParams {
            k: r.k,
            gamma: r.gamma,
            eta: r.eta,
        })
        .map(LawChoice::Exponential)
        .map_err(|e| controller_error(&path, &e))
    };
    let (surface, law) = match &spec.law {
        ControlLaw::Smc {
            reaching: r,
            surface,
        } => (
            SurfaceChoice::Linear(
                Linear::new(surface.sigma0)
                    .map_err(|e| surface_error(&sp, ExponentSpec::default(), &e))?,
            ),
            reaching(r)?,
        ),
        ControlLaw::Nsm {
            reaching: r,
            surface,
        } => {
            let e = surface.exponent;
            let built = exponent(e).and_then(|x| Nsm::new(surface.sigma, x));
            (
                SurfaceChoice::Nsm(built.map_err(|err| surface_error(&sp, e, &err))?),
                reaching(r)?,
            )
        }
        ControlLaw::Nftsm {
            reaching: r,
            surface,
        } => {
            let e = surface.exponent;
            let built = exponent(e)
                .and_then(|x| Nftsm::new(surface.sigma1, surface.sigma2, surface.phi, x));
            (
                SurfaceChoice::Nftsm(built.map_err(|err| surface_error(&sp, e, &err))?),
                reaching(r)?,
            )
        }
        ControlLaw::CnftAsta { params, surface } => {
            let e = surface.exponent;
            let built = exponent(e)
                .and_then(|x| Nftsm::new(surface.sigma1, surface.sigma2, surface.phi, x));
            let law = AdaptiveSuperTwisting::new(cnft_params(params))
                .map_err(|err| controller_error(&path, &err))?;
            (
                SurfaceChoice::Nftsm(built.map_err(|err| surface_error(&sp, e, &err))?),
                LawChoice::Asta(law),
            )
        }
    };
    if spec.compensate && matches!(s.observer, ObserverSpec::None) {
        return Err(ScenarioError::invalid(
            path.key("compensate").render(),
            "compensation needs a disturbance observer, but `[observer]` has `kind = \"none\"`",
        ));
    }
    let (limit, limit_path) = match (spec.torque_limit, s.limits.torque) {
        (Some(own), _) => (Some(own), path.key("torque_limit")),
        (None, Some(global)) => (Some(global), KeyPath::root().key("limits").key("torque")),
        (None, None) => (None, path.key("torque_limit")),
    };
    let torque_limit = limit.map(vector);
    if let Some(l) = torque_limit {
        // The controller's own rule, checked on a throw-away controller.
        if let Err(e) = Smc::paper(TwoLinkArm::paper()).with_torque_limit(l) {
            let message = match &e {
                tethys_controllers::Error::InvalidParameter { value, reason, .. } => {
                    format!("got {value}; {reason}")
                }
                other => other.to_string(),
            };
            return Err(ScenarioError::invalid(limit_path.render(), message));
        }
    }
    Ok(ControllerParts {
        surface,
        law,
        compensate: spec.compensate,
        torque_limit,
    })
}

// ---------------------------------------------------------------------------------------------
// Signals, sensor, timing.

/// The desired trajectory, one of the simulator's, or a different one per joint.
#[derive(Clone, Debug)]
pub(crate) enum ReferenceSignal {
    Paper(PaperTrajectory),
    Constant(ConstantReference<2>),
    Step(StepReference<2>),
    Sines(SumOfSines<2>),
    PerJoint(Box<[ReferenceSignal; 2]>),
}

impl Trajectory<2> for ReferenceSignal {
    fn sample(&self, t: f64) -> Reference<2> {
        match self {
            Self::Paper(r) => r.sample(t),
            Self::Constant(r) => r.sample(t),
            Self::Step(r) => r.sample(t),
            Self::Sines(r) => r.sample(t),
            Self::PerJoint(joints) => {
                let [a, b] = &**joints;
                let (ra, rb) = (a.sample(t), b.sample(t));
                Reference::new(
                    Vector::<2>::new(ra.q[0], rb.q[1]),
                    Vector::<2>::new(ra.qd[0], rb.qd[1]),
                    Vector::<2>::new(ra.qdd[0], rb.qdd[1]),
                )
            }
        }
    }
}

/// The external torque, one of the simulator's, or a different one per joint.
#[derive(Clone, Debug)]
pub(crate) enum DisturbanceSignal {
    None(NoDisturbance),
    Paper(PaperDisturbance),
    Constant(ConstantDisturbance<2>),
    /// A step uses the step reference's value.
    Step(StepReference<2>),
    Sines(SinusoidalDisturbance<2>),
    Noise(BandLimitedNoise<2>),
    PerJoint(Box<[DisturbanceSignal; 2]>),
}

impl Disturbance<2> for DisturbanceSignal {
    fn torque(&self, t: f64, x: &JointState<2>) -> Vector<2> {
        match self {
            Self::None(d) => d.torque(t, x),
            Self::Paper(d) => d.torque(t, x),
            Self::Constant(d) => d.torque(t, x),
            Self::Step(d) => d.sample(t).q,
            Self::Sines(d) => d.torque(t, x),
            Self::Noise(d) => d.torque(t, x),
            Self::PerJoint(joints) => {
                let [a, b] = &**joints;
                Vector::<2>::new(a.torque(t, x)[0], b.torque(t, x)[1])
            }
        }
    }

    /// Every signal a scenario file can describe is a function of time only, so the integrator
    /// may reuse a stage's torque at a repeated stage time (bit-identical results).
    fn is_state_independent(&self) -> bool {
        match self {
            Self::None(d) => Disturbance::<2>::is_state_independent(d),
            Self::Paper(d) => Disturbance::<2>::is_state_independent(d),
            Self::Constant(d) => d.is_state_independent(),
            Self::Step(_) => true,
            Self::Sines(d) => d.is_state_independent(),
            Self::Noise(d) => d.is_state_independent(),
            Self::PerJoint(joints) => joints.iter().all(Self::is_state_independent),
        }
    }
}

/// The sensor.
#[derive(Clone, Debug)]
pub(crate) enum SensorChoice {
    Perfect(PerfectSensor),
    Noisy(NoisySensor<2>),
}

impl Sensor<2> for SensorChoice {
    fn measure(&mut self, k: u64, x: &JointState<2>) -> JointState<2> {
        match self {
            Self::Perfect(s) => s.measure(k, x),
            Self::Noisy(s) => s.measure(k, x),
        }
    }

    fn reset(&mut self) {
        match self {
            Self::Perfect(s) => Sensor::<2>::reset(s),
            Self::Noisy(s) => s.reset(),
        }
    }
}

/// The per-joint sine series of `offset + Σ terms`.
fn sine_series(
    path: &KeyPath,
    offset: JointValues,
    terms: &[(JointValues, JointValues, JointValues)],
) -> Result<[SineSeries; 2], ScenarioError> {
    let keys = [
        ("offset", "offset"),
        ("amplitude", "amplitude"),
        ("omega", "omega"),
        ("phase", "phase"),
    ];
    let joint = |i: usize| {
        let terms = terms
            .iter()
            .map(|(a, w, p)| SineTerm::new(a.get(i), w.get(i), p.get(i)))
            .collect();
        SineSeries::new(offset.get(i), terms).map_err(|e| sim_error(path, &keys, &e))
    };
    Ok([joint(0)?, joint(1)?])
}

/// The sine series of a `sine` or `sines` signal, or `None` for other kinds.
fn series_of(path: &KeyPath, signal: &Signal) -> Result<Option<[SineSeries; 2]>, ScenarioError> {
    match signal {
        Signal::Sine {
            offset,
            amplitude,
            omega,
            phase,
        } => sine_series(path, *offset, &[(*amplitude, *omega, *phase)]).map(Some),
        Signal::Sines { offset, terms } => {
            let t: Vec<_> = terms
                .iter()
                .map(|t| (t.amplitude, t.omega, t.phase))
                .collect();
            // Report a bad term against the term itself.
            for (i, term) in t.iter().enumerate() {
                sine_series(
                    &path.key("terms").index(i),
                    JointValues::both(0.0),
                    &[*term],
                )?;
            }
            sine_series(path, *offset, &t).map(Some)
        }
        _ => Ok(None),
    }
}

fn step(
    path: &KeyPath,
    initial: JointValues,
    target: JointValues,
    time: f64,
) -> Result<StepReference<2>, ScenarioError> {
    StepReference::new(vector(initial), vector(target), time)
        .map_err(|e| sim_error(path, &[("t_step", "time")], &e))
}

fn finite(path: &KeyPath, key: &str, v: JointValues) -> Result<(), ScenarioError> {
    for (i, x) in v.0.iter().enumerate() {
        if !x.is_finite() {
            return Err(ScenarioError::out_of_range(
                path.key(key).index(i).render(),
                *x,
                "must be finite",
            ));
        }
    }
    Ok(())
}

/// The reference trajectory.
pub(crate) fn reference(s: &Scenario) -> Result<ReferenceSignal, ScenarioError> {
    reference_at(&KeyPath::root().key("reference"), &s.reference)
}

fn reference_at(path: &KeyPath, signal: &Signal) -> Result<ReferenceSignal, ScenarioError> {
    if let Some(series) = series_of(path, signal)? {
        return Ok(ReferenceSignal::Sines(SumOfSines::new(series)));
    }
    Ok(match signal {
        Signal::Paper => ReferenceSignal::Paper(PaperTrajectory),
        Signal::None => ReferenceSignal::Constant(ConstantReference(Vector::zeros())),
        Signal::Constant { value } => {
            finite(path, "value", *value)?;
            ReferenceSignal::Constant(ConstantReference(vector(*value)))
        }
        Signal::Step {
            initial,
            target,
            time,
        } => ReferenceSignal::Step(step(path, *initial, *target, *time)?),
        Signal::PerJoint(joints) => {
            let [a, b] = &**joints;
            ReferenceSignal::PerJoint(Box::new([
                reference_at(&path.key("joints").index(0), a)?,
                reference_at(&path.key("joints").index(1), b)?,
            ]))
        }
        Signal::Noise { .. } => {
            return Err(ScenarioError::invalid(
                path.key("kind").render(),
                "a reference must be smooth: `noise` is allowed only for disturbances",
            ));
        }
        // Handled by `series_of`.
        Signal::Sine { .. } | Signal::Sines { .. } => {
            return Err(ScenarioError::invalid(
                path.render(),
                "unexpected sine signal",
            ));
        }
    })
}

/// The external disturbance.
pub(crate) fn disturbance(s: &Scenario) -> Result<DisturbanceSignal, ScenarioError> {
    disturbance_at(&KeyPath::root().key("disturbance"), &s.disturbance)
}

fn disturbance_at(path: &KeyPath, signal: &Signal) -> Result<DisturbanceSignal, ScenarioError> {
    if let Some(series) = series_of(path, signal)? {
        return Ok(DisturbanceSignal::Sines(SinusoidalDisturbance::new(series)));
    }
    Ok(match signal {
        Signal::Paper => DisturbanceSignal::Paper(PaperDisturbance),
        Signal::None => DisturbanceSignal::None(NoDisturbance),
        Signal::Constant { value } => {
            finite(path, "value", *value)?;
            DisturbanceSignal::Constant(ConstantDisturbance(vector(*value)))
        }
        Signal::Step {
            initial,
            target,
            time,
        } => DisturbanceSignal::Step(step(path, *initial, *target, *time)?),
        Signal::Noise {
            rms,
            omega_cutoff,
            components,
            seed,
        } => DisturbanceSignal::Noise(
            BandLimitedNoise::new(*seed, vector(*rms), *omega_cutoff, *components)
                .map_err(|e| sim_error(path, &[], &e))?,
        ),
        Signal::PerJoint(joints) => {
            let [a, b] = &**joints;
            DisturbanceSignal::PerJoint(Box::new([
                disturbance_at(&path.key("joints").index(0), a)?,
                disturbance_at(&path.key("joints").index(1), b)?,
            ]))
        }
        Signal::Sine { .. } | Signal::Sines { .. } => {
            return Err(ScenarioError::invalid(
                path.render(),
                "unexpected sine signal",
            ));
        }
    })
}

/// The sensor.
pub(crate) fn sensor(s: &Scenario) -> Result<SensorChoice, ScenarioError> {
    match &s.sensor {
        SensorSpec::Perfect => Ok(SensorChoice::Perfect(PerfectSensor)),
        SensorSpec::Noisy(n) => NoisySensor::new(n.seed, vector(n.sigma_q), vector(n.sigma_qd))
            .map(SensorChoice::Noisy)
            .map_err(|e| sim_error(&KeyPath::root().key("sensor"), &[], &e)),
    }
}

/// The simulation settings.
pub(crate) fn config(s: &Scenario) -> Result<SimConfig, ScenarioError> {
    let t = &s.timing;
    let path = KeyPath::root().key("timing");
    SimConfig::new(t.t_end, t.ts, t.substeps).map_err(|e| sim_error(&path, &[], &e))
}

/// The initial state of the plant.
pub(crate) fn initial_state(s: &Scenario) -> Result<JointState<2>, ScenarioError> {
    let path = KeyPath::root().key("initial");
    finite(&path, "q0", JointValues(s.initial.q0))?;
    finite(&path, "qd0", JointValues(s.initial.qd0))?;
    Ok(JointState::new(
        Vector::<2>::new(s.initial.q0[0], s.initial.q0[1]),
        Vector::<2>::new(s.initial.qd0[0], s.initial.qd0[1]),
    ))
}

// ---------------------------------------------------------------------------------------------
// Validation.

impl Scenario {
    /// Checks the whole scenario by building every component once with its own constructor.
    ///
    /// [`from_toml_str`](Self::from_toml_str) calls this; call it yourself on a scenario built
    /// or edited in code.
    ///
    /// # Errors
    ///
    /// [`ScenarioError::Invalid`] naming the key path and the rule that was broken, or
    /// [`ScenarioError::MissingKey`] for an empty controller list.
    pub fn validate(&self) -> Result<(), ScenarioError> {
        plant(self)?;
        nominal(self)?;
        observer(self)?;
        if self.controllers.is_empty() {
            return Err(ScenarioError::missing(
                "controllers",
                "a scenario needs at least one `[[controllers]]` table",
            ));
        }
        let mut seen: HashMap<&str, usize> = HashMap::new();
        for (i, c) in self.controllers.iter().enumerate() {
            let path = KeyPath::root().key("controllers").index(i).key("name");
            if c.name.trim().is_empty() {
                return Err(ScenarioError::invalid(
                    path.render(),
                    "a name cannot be empty",
                ));
            }
            if let Some(first) = seen.insert(c.name.as_str(), i) {
                return Err(ScenarioError::invalid(
                    path.render(),
                    format!(
                        "`{}` is already the name of controllers[{first}]; names must be unique",
                        c.name
                    ),
                ));
            }
            controller(self, i)?;
        }
        reference(self)?;
        disturbance(self)?;
        sensor(self)?;
        let timing = KeyPath::root().key("timing");
        if !(self.timing.ts.is_finite() && self.timing.ts > 0.0) {
            return Err(ScenarioError::out_of_range(
                timing.key("ts").render(),
                self.timing.ts,
                "the sample period Ts must be positive and finite",
            ));
        }
        if self.timing.t_end.is_nan() || self.timing.t_end < self.timing.ts {
            return Err(ScenarioError::invalid(
                timing.key("t_end").render(),
                format!(
                    "T = {} s is shorter than one sample period Ts = {} s",
                    self.timing.t_end, self.timing.ts
                ),
            ));
        }
        // The loop takes N = round(T/Ts) samples; a T between two multiples of Ts would silently
        // run to the nearer one, so it is rejected (a relative slack of 1e-9 absorbs decimal
        // round-off such as 0.3 / 0.01 = 29.999999999999996).
        let periods = self.timing.t_end / self.timing.ts;
        if periods.is_finite() && (periods - periods.round()).abs() > 1e-9 * periods.max(1.0) {
            return Err(ScenarioError::invalid(
                timing.key("t_end").render(),
                format!(
                    "T = {} s is not a whole number of sample periods Ts = {} s ({periods} periods); \
                     the run would end at {} s",
                    self.timing.t_end,
                    self.timing.ts,
                    periods.round() * self.timing.ts
                ),
            ));
        }
        if self.timing.substeps == 0 {
            return Err(ScenarioError::invalid(
                timing.key("substeps").render(),
                "needs at least one RK4 step per sample period",
            ));
        }
        config(self)?;
        initial_state(self)?;
        let transient = self.metrics.transient;
        if !(transient.is_finite() && transient >= 0.0) {
            return Err(ScenarioError::out_of_range(
                "metrics.transient",
                transient,
                "must be non-negative and finite (s)",
            ));
        }
        Ok(())
    }
}
