//! From a [`Scenario`] to validated components: every range check is the component
//! constructor's own, and its typed error is reported against the scenario key it came from.
//! [`Scenario::validate`] builds everything once and throws it away; the runner builds the same
//! parts again and wires them into a closed loop.

use crate::error::ScenarioError;
use crate::model;
use crate::path::KeyPath;
use crate::schema::{
    CnftAstaSpec, ControlLaw, ExponentSpec, JointValues, ObserverSpec, PlantModel, PlantSpec,
    Scenario, SensorSpec, Signal, SurfaceSpec, TorqueLimitSpec,
};
use std::collections::HashMap;
use tethys_controllers::{
    AdaptiveSuperTwisting, AstaJointGains, ExponentialReaching, NamedStates, PerJointLaw,
    ReachingLaw,
};
use tethys_core::{JointState, Reference, TrackingError, Vector};
use tethys_observers::{DisturbanceOutput, HostdoGains};
use tethys_plant::TwoLinkParams;
use tethys_sim::{
    BandLimitedNoise, ConstantDisturbance, ConstantReference, Disturbance, NoDisturbance,
    NoisySensor, PaperDisturbance, PaperTrajectory, PerfectSensor, Sensor, SimConfig, SineSeries,
    SineTerm, SinusoidalDisturbance, StepReference, SumOfSines, Trajectory,
};
use tethys_surfaces::{Exponent, Linear, Nftsm, Nsm, PerJoint, SlidingSurface, SurfaceValue};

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

/// The ranges of a plausible two-link arm, beyond the model's own rules (positive, finite):
/// `(field, lower, upper, rule)`. They keep a scenario file away from values that no arm has and
/// that overflow the dynamics (a 1e308 m diameter, a 1e-308 m link).
const PLAUSIBLE: [(&str, f64, f64, &str); 10] = [
    ("m1", 0.0, 1e6, "a link mass must lie in (0, 1e6] kg"),
    ("m2", 0.0, 1e6, "a link mass must lie in (0, 1e6] kg"),
    ("l1", 1e-3, 100.0, "a link length must lie in [1e-3, 100] m"),
    ("l2", 1e-3, 100.0, "a link length must lie in [1e-3, 100] m"),
    ("d1", 1e-4, 10.0, "a link diameter must lie in [1e-4, 10] m"),
    ("d2", 1e-4, 10.0, "a link diameter must lie in [1e-4, 10] m"),
    (
        "rho_fluid",
        0.0,
        2e4,
        "a fluid density must lie in (0, 2e4] kg/m³",
    ),
    (
        "rho_arm",
        0.0,
        1e5,
        "an arm density must lie in (0, 1e5] kg/m³",
    ),
    (
        "drag_coeff",
        0.0,
        100.0,
        "a drag coefficient must lie in [0, 100]",
    ),
    ("g", 0.0, 1e3, "gravity must lie in [0, 1000] m/s²"),
];

/// The model's own rules, then the [`PLAUSIBLE`] ranges.
fn check_two_link(p: &TwoLinkParams) -> Result<(), tethys_plant::Error> {
    p.validate()?;
    let values = [
        p.m1,
        p.m2,
        p.l1,
        p.l2,
        p.d1,
        p.d2,
        p.rho_fluid,
        p.rho_arm,
        p.drag_coeff,
        p.g,
    ];
    for ((field, lower, upper, reason), value) in PLAUSIBLE.into_iter().zip(values) {
        if !(value >= lower && value <= upper) {
            return Err(tethys_plant::Error::InvalidParameter {
                field,
                value,
                reason,
            });
        }
    }
    Ok(())
}

/// The true plant's physics and parameters.
pub(crate) fn plant(s: &Scenario) -> Result<(PlantModel, TwoLinkParams), ScenarioError> {
    let p = s.plant.arm;
    check_two_link(&p).map_err(|e| plant_error("plant", &e))?;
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
    check_two_link(&p).map_err(|e| {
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

/// The HOSTDO's gains of each joint and its output, or `None` without an observer. A `ζ` given
/// as one number applies to every joint.
pub(crate) fn observer<const N: usize>(
    s: &Scenario,
) -> Result<Option<([HostdoGains; N], DisturbanceOutput)>, ScenarioError> {
    match &s.observer {
        ObserverSpec::None => Ok(None),
        ObserverSpec::Hostdo(h) => {
            let path = KeyPath::root().key("observer");
            let z1 = vector::<N>(&path.key("zeta1"), h.zeta1)?;
            let z2 = vector::<N>(&path.key("zeta2"), h.zeta2)?;
            let z3 = vector::<N>(&path.key("zeta3"), h.zeta3)?;
            let z4 = vector::<N>(&path.key("zeta4"), h.zeta4)?;
            let mut gains = [HostdoGains::paper(); N];
            let given = [
                ("zeta1", h.zeta1),
                ("zeta2", h.zeta2),
                ("zeta3", h.zeta3),
                ("zeta4", h.zeta4),
            ];
            for (i, g) in gains.iter_mut().enumerate() {
                *g = HostdoGains::new(z1[i], z2[i], z3[i], z4[i])
                    .map_err(|e| at_joint(observer_error(&path, &e), i, &given))?;
            }
            Ok(Some((gains, h.output)))
        }
    }
}

// ---------------------------------------------------------------------------------------------
// Controllers.

/// One sliding surface of any kind.
#[derive(Clone, Copy, Debug)]
pub(crate) enum OneSurface {
    Linear(Linear),
    Nsm(Nsm),
    Nftsm(Nftsm),
}

impl<const N: usize> SlidingSurface<N> for OneSurface {
    fn value(&self, err: &TrackingError<N>) -> Vector<N> {
        match self {
            Self::Linear(s) => s.value(err),
            Self::Nsm(s) => s.value(err),
            Self::Nftsm(s) => s.value(err),
        }
    }

    fn gain(&self, err: &TrackingError<N>) -> Vector<N> {
        match self {
            Self::Linear(s) => s.gain(err),
            Self::Nsm(s) => s.gain(err),
            Self::Nftsm(s) => s.gain(err),
        }
    }

    fn equivalent_acceleration(&self, err: &TrackingError<N>) -> Vector<N> {
        match self {
            Self::Linear(s) => s.equivalent_acceleration(err),
            Self::Nsm(s) => s.equivalent_acceleration(err),
            Self::Nftsm(s) => s.equivalent_acceleration(err),
        }
    }

    fn evaluate(&self, err: &TrackingError<N>) -> SurfaceValue<N> {
        match self {
            Self::Linear(s) => s.evaluate(err),
            Self::Nsm(s) => s.evaluate(err),
            Self::Nftsm(s) => s.evaluate(err),
        }
    }
}

/// The sliding surface of a controller: one for every joint, or one per joint where a coefficient
/// was given per joint.
#[derive(Clone, Copy, Debug)]
pub(crate) enum SurfaceChoice<const N: usize> {
    Shared(OneSurface),
    PerJoint(PerJoint<OneSurface, N>),
}

impl<const N: usize> SlidingSurface<N> for SurfaceChoice<N> {
    fn value(&self, err: &TrackingError<N>) -> Vector<N> {
        match self {
            Self::Shared(s) => s.value(err),
            Self::PerJoint(s) => s.value(err),
        }
    }

    fn gain(&self, err: &TrackingError<N>) -> Vector<N> {
        match self {
            Self::Shared(s) => s.gain(err),
            Self::PerJoint(s) => s.gain(err),
        }
    }

    fn equivalent_acceleration(&self, err: &TrackingError<N>) -> Vector<N> {
        match self {
            Self::Shared(s) => s.equivalent_acceleration(err),
            Self::PerJoint(s) => s.equivalent_acceleration(err),
        }
    }

    fn evaluate(&self, err: &TrackingError<N>) -> SurfaceValue<N> {
        match self {
            Self::Shared(s) => s.evaluate(err),
            Self::PerJoint(s) => s.evaluate(err),
        }
    }
}

/// The reaching law of a controller.
#[derive(Clone, Copy, Debug)]
pub(crate) enum LawChoice<const N: usize> {
    Exponential(ExponentialReaching),
    ExponentialPerJoint(PerJointLaw<ExponentialReaching, N>),
    Asta(AdaptiveSuperTwisting<N>),
}

impl<const N: usize> ReachingLaw<N> for LawChoice<N> {
    fn acceleration(&self, s: &Vector<N>) -> Vector<N> {
        match self {
            Self::Exponential(l) => ReachingLaw::<N>::acceleration(l, s),
            Self::ExponentialPerJoint(l) => l.acceleration(s),
            Self::Asta(l) => l.acceleration(s),
        }
    }

    fn advance(&mut self, s: &Vector<N>, ts: f64, clipped: &Vector<N>) {
        match self {
            Self::Exponential(l) => ReachingLaw::<N>::advance(l, s, ts, clipped),
            Self::ExponentialPerJoint(l) => l.advance(s, ts, clipped),
            Self::Asta(l) => l.advance(s, ts, clipped),
        }
    }

    fn reset(&mut self) {
        match self {
            Self::Exponential(l) => ReachingLaw::<N>::reset(l),
            Self::ExponentialPerJoint(l) => l.reset(),
            Self::Asta(l) => l.reset(),
        }
    }

    fn states(&self) -> NamedStates<N> {
        match self {
            Self::Exponential(l) => ReachingLaw::<N>::states(l),
            Self::ExponentialPerJoint(l) => l.states(),
            Self::Asta(l) => l.states(),
        }
    }

    fn compensates_disturbance_by_default(&self) -> bool {
        match self {
            Self::Exponential(l) => ReachingLaw::<N>::compensates_disturbance_by_default(l),
            Self::ExponentialPerJoint(l) => l.compensates_disturbance_by_default(),
            Self::Asta(l) => ReachingLaw::<N>::compensates_disturbance_by_default(l),
        }
    }
}

/// The validated parts of controller `index`.
#[derive(Clone, Copy, Debug)]
pub(crate) struct ControllerParts<const N: usize> {
    pub(crate) surface: SurfaceChoice<N>,
    pub(crate) law: LawChoice<N>,
    pub(crate) compensate: bool,
    pub(crate) torque_limit: Option<Vector<N>>,
}

fn exponent(spec: ExponentSpec) -> Result<Exponent, tethys_surfaces::Error> {
    match spec {
        ExponentSpec::Odd { l, p } => Exponent::from_odd(l, p),
        ExponentSpec::Ratio(r) => Exponent::from_ratio(r),
    }
}

/// CNFT-ASTA's per-joint gains `k1`, `k2`, `α0`, `β0` for `N` joints.
fn asta_joint_gains<const N: usize>(
    path: &KeyPath,
    p: &CnftAstaSpec,
) -> Result<AstaJointGains<N>, ScenarioError> {
    Ok(AstaJointGains {
        k1: vector::<N>(&path.key("k1"), p.k1)?,
        k2: vector::<N>(&path.key("k2"), p.k2)?,
        alpha0: vector::<N>(&path.key("alpha0"), p.alpha0)?,
        beta0: vector::<N>(&path.key("beta0"), p.beta0)?,
    })
}

/// The joint values at `path` for `N` joints (an array of another length is an error).
fn vector<const N: usize>(path: &KeyPath, v: JointValues) -> Result<Vector<N>, ScenarioError> {
    v.vector::<N>(&path.render())
}

/// `e` with its key made precise: where the key that failed was given per joint, the path names
/// the joint's entry (`sigma1[2]`) instead of the whole array.
fn at_joint(e: ScenarioError, joint: usize, given: &[(&str, JointValues)]) -> ScenarioError {
    match e {
        ScenarioError::Invalid {
            path,
            line,
            column,
            message,
        } => {
            let last = path.rsplit('.').next().unwrap_or_default();
            let per_joint = given
                .iter()
                .any(|(name, v)| *name == last && !v.is_broadcast());
            ScenarioError::Invalid {
                path: if per_joint {
                    format!("{path}[{joint}]")
                } else {
                    path
                },
                line,
                column,
                message,
            }
        }
        other => other,
    }
}

/// The surface of `spec` on joint `i` (its per-joint coefficients at `i`), errors at `sp`.
fn one_surface(sp: &KeyPath, spec: &SurfaceSpec, i: usize) -> Result<OneSurface, ScenarioError> {
    match spec {
        SurfaceSpec::Linear(l) => Linear::new(l.sigma0.get(i))
            .map(OneSurface::Linear)
            .map_err(|e| surface_error(sp, ExponentSpec::default(), &e)),
        SurfaceSpec::Nsm(n) => exponent(n.exponent)
            .and_then(|x| Nsm::new(n.sigma.get(i), x))
            .map(OneSurface::Nsm)
            .map_err(|e| surface_error(sp, n.exponent, &e)),
        SurfaceSpec::Nftsm(f) => exponent(f.exponent)
            .and_then(|x| Nftsm::new(f.sigma1.get(i), f.sigma2.get(i), f.phi.get(i), x))
            .map(OneSurface::Nftsm)
            .map_err(|e| surface_error(sp, f.exponent, &e)),
    }
}

/// The per-joint coefficients of a surface, by key.
fn surface_coefficients(spec: &SurfaceSpec) -> Vec<(&'static str, JointValues)> {
    match spec {
        SurfaceSpec::Linear(l) => vec![("sigma0", l.sigma0)],
        SurfaceSpec::Nsm(n) => vec![("sigma", n.sigma)],
        SurfaceSpec::Nftsm(f) => vec![("sigma1", f.sigma1), ("sigma2", f.sigma2), ("phi", f.phi)],
    }
}

/// The first joint with a CNFT-ASTA gain that breaks its rule (`k1`, `k2`, `α0`, `β0` must be
/// non-negative and finite).
fn first_bad_joint<const N: usize>(g: &AstaJointGains<N>) -> Option<usize> {
    (0..N).find(|&i| {
        [g.k1[i], g.k2[i], g.alpha0[i], g.beta0[i]]
            .iter()
            .any(|x| !(x.is_finite() && *x >= 0.0))
    })
}

/// The surface of a controller: shared when every coefficient is one number, one per joint
/// otherwise (bit-identical when the per-joint values are equal).
fn surface<const N: usize>(
    sp: &KeyPath,
    spec: &SurfaceSpec,
) -> Result<SurfaceChoice<N>, ScenarioError> {
    let given = surface_coefficients(spec);
    for (name, v) in &given {
        vector::<N>(&sp.key(name), *v)?;
    }
    if given.iter().all(|(_, v)| v.is_broadcast()) {
        return one_surface(sp, spec, 0).map(SurfaceChoice::Shared);
    }
    let mut surfaces = [OneSurface::Linear(Linear::paper()); N];
    for (i, slot) in surfaces.iter_mut().enumerate() {
        *slot = one_surface(sp, spec, i).map_err(|e| at_joint(e, i, &given))?;
    }
    Ok(SurfaceChoice::PerJoint(PerJoint::new(surfaces)))
}

/// The exponential reaching law: shared when `k`, `γ`, `η` are numbers, one per joint otherwise.
fn exponential_law<const N: usize>(
    path: &KeyPath,
    r: &crate::schema::ReachingSpec,
) -> Result<LawChoice<N>, ScenarioError> {
    let given = [("k", r.k), ("gamma", r.gamma), ("eta", r.eta)];
    for (name, v) in &given {
        vector::<N>(&path.key(name), *v)?;
    }
    let at = |i: usize| {
        ExponentialReaching::new(r.map(|v| v.get(i))).map_err(|e| controller_error(path, &e))
    };
    if given.iter().all(|(_, v)| v.is_broadcast()) {
        return at(0).map(LawChoice::Exponential);
    }
    let mut laws = [ExponentialReaching::paper(); N];
    for (i, slot) in laws.iter_mut().enumerate() {
        *slot = at(i).map_err(|e| at_joint(e, i, &given))?;
    }
    Ok(LawChoice::ExponentialPerJoint(PerJointLaw::new(laws)))
}

/// Builds and checks the surface, the reaching law and the options of controller `index`.
pub(crate) fn controller<const N: usize>(
    s: &Scenario,
    index: usize,
) -> Result<ControllerParts<N>, ScenarioError> {
    let spec = s
        .controllers
        .get(index)
        .ok_or(ScenarioError::NoSuchController {
            index,
            count: s.controllers.len(),
        })?;
    let path = KeyPath::root().key("controllers").index(index);
    let sp = path.key("surface");
    let (surface, law) = match &spec.law {
        ControlLaw::Smc {
            reaching: r,
            surface: f,
        } => (
            surface::<N>(&sp, &SurfaceSpec::Linear(*f))?,
            exponential_law(&path, r)?,
        ),
        ControlLaw::Nsm {
            reaching: r,
            surface: f,
        } => (
            surface::<N>(&sp, &SurfaceSpec::Nsm(*f))?,
            exponential_law(&path, r)?,
        ),
        ControlLaw::Nftsm {
            reaching: r,
            surface: f,
        } => (
            surface::<N>(&sp, &SurfaceSpec::Nftsm(*f))?,
            exponential_law(&path, r)?,
        ),
        ControlLaw::CnftAsta { params, surface: f } => {
            let built = surface::<N>(&sp, f)?;
            let gains = asta_joint_gains::<N>(&path, params)?;
            let given = [
                ("k1", params.k1),
                ("k2", params.k2),
                ("alpha0", params.alpha0),
                ("beta0", params.beta0),
            ];
            let law = AdaptiveSuperTwisting::with_joint_gains(
                params.map_joint_gains(|v| v.get(0)),
                gains,
            )
            .map_err(|err| {
                let e = controller_error(&path, &err);
                // Name the joint whose gain failed, where the gain was given per joint.
                match (&err, first_bad_joint(&gains)) {
                    (tethys_controllers::Error::InvalidParameter { .. }, Some(i)) => {
                        at_joint(e, i, &given)
                    }
                    _ => e,
                }
            })?;
            (built, LawChoice::Asta(law))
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
    let torque_limit = match limit {
        None => None,
        Some(TorqueLimitSpec::Values(v)) => Some(vector::<N>(&limit_path, v)?),
        Some(TorqueLimitSpec::Urdf) => {
            Some(model::urdf_effort_limits::<N>(s, &limit_path.render())?)
        }
    };
    if let Some(l) = torque_limit {
        // The rule of `SlidingModeController::with_torque_limit`.
        if let Some(bad) = l.iter().find(|x| x.is_nan() || **x <= 0.0) {
            return Err(ScenarioError::invalid(
                limit_path.render(),
                format!(
                    "got {}; every component must be positive",
                    tethys_core::Number(*bad)
                ),
            ));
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
pub(crate) enum ReferenceSignal<const N: usize> {
    Paper(PaperTrajectory),
    Constant(ConstantReference<N>),
    Step(StepReference<N>),
    Sines(SumOfSines<N>),
    /// One signal per joint (N entries); joint `i` takes component `i` of entry `i`.
    PerJoint(Box<[ReferenceSignal<N>]>),
}

impl<const N: usize> Trajectory<N> for ReferenceSignal<N> {
    fn sample(&self, t: f64) -> Reference<N> {
        match self {
            Self::Paper(r) => r.sample(t),
            Self::Constant(r) => r.sample(t),
            Self::Step(r) => r.sample(t),
            Self::Sines(r) => r.sample(t),
            Self::PerJoint(joints) => {
                let mut out = Reference::new(Vector::zeros(), Vector::zeros(), Vector::zeros());
                for (i, j) in joints.iter().enumerate().take(N) {
                    let r = j.sample(t);
                    out.q[i] = r.q[i];
                    out.qd[i] = r.qd[i];
                    out.qdd[i] = r.qdd[i];
                }
                out
            }
        }
    }
}

/// The external torque, one of the simulator's, or a different one per joint.
#[derive(Clone, Debug)]
pub(crate) enum DisturbanceSignal<const N: usize> {
    None(NoDisturbance),
    Paper(PaperDisturbance),
    Constant(ConstantDisturbance<N>),
    /// A step uses the step reference's value.
    Step(StepReference<N>),
    Sines(SinusoidalDisturbance<N>),
    Noise(BandLimitedNoise<N>),
    /// One signal per joint (N entries); joint `i` takes component `i` of entry `i`.
    PerJoint(Box<[DisturbanceSignal<N>]>),
}

impl<const N: usize> Disturbance<N> for DisturbanceSignal<N> {
    fn torque(&self, t: f64, x: &JointState<N>) -> Vector<N> {
        match self {
            Self::None(d) => d.torque(t, x),
            Self::Paper(d) => d.torque(t, x),
            Self::Constant(d) => d.torque(t, x),
            Self::Step(d) => d.sample(t).q,
            Self::Sines(d) => d.torque(t, x),
            Self::Noise(d) => d.torque(t, x),
            Self::PerJoint(joints) => {
                let mut out = Vector::<N>::zeros();
                for (i, j) in joints.iter().enumerate().take(N) {
                    out[i] = j.torque(t, x)[i];
                }
                out
            }
        }
    }

    /// Every signal a scenario file can describe is a function of time only, so the integrator
    /// may reuse a stage's torque at a repeated stage time (bit-identical results).
    fn is_state_independent(&self) -> bool {
        match self {
            Self::None(d) => Disturbance::<N>::is_state_independent(d),
            Self::Paper(d) => Disturbance::<N>::is_state_independent(d),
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
pub(crate) enum SensorChoice<const N: usize> {
    Perfect(PerfectSensor),
    Noisy(NoisySensor<N>),
}

impl<const N: usize> Sensor<N> for SensorChoice<N> {
    fn measure(&mut self, k: u64, x: &JointState<N>) -> JointState<N> {
        match self {
            Self::Perfect(s) => s.measure(k, x),
            Self::Noisy(s) => s.measure(k, x),
        }
    }

    fn reset(&mut self) {
        match self {
            Self::Perfect(s) => Sensor::<N>::reset(s),
            Self::Noisy(s) => s.reset(),
        }
    }
}

/// Checks that every joint value at `path.key` has 1 (broadcast) or `N` entries.
fn check_len<const N: usize>(
    path: &KeyPath,
    key: &str,
    v: JointValues,
) -> Result<(), ScenarioError> {
    vector::<N>(&path.key(key), v).map(|_| ())
}

/// The per-joint sine series of `offset + Σ terms`.
fn sine_series<const N: usize>(
    path: &KeyPath,
    offset: JointValues,
    terms: &[(JointValues, JointValues, JointValues)],
) -> Result<[SineSeries; N], ScenarioError> {
    check_len::<N>(path, "offset", offset)?;
    for (a, w, p) in terms {
        check_len::<N>(path, "amplitude", *a)?;
        check_len::<N>(path, "omega", *w)?;
        check_len::<N>(path, "phase", *p)?;
    }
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
    let joints = (0..N).map(joint).collect::<Result<Vec<_>, _>>()?;
    <[SineSeries; N]>::try_from(joints)
        .map_err(|_| ScenarioError::invalid(path.render(), "internal: wrong number of joints"))
}

/// The sine series of a `sine` or `sines` signal, or `None` for other kinds.
fn series_of<const N: usize>(
    path: &KeyPath,
    signal: &Signal,
) -> Result<Option<[SineSeries; N]>, ScenarioError> {
    match signal {
        Signal::Sine {
            offset,
            amplitude,
            omega,
            phase,
        } => sine_series::<N>(path, *offset, &[(*amplitude, *omega, *phase)]).map(Some),
        Signal::Sines { offset, terms } => {
            let t: Vec<_> = terms
                .iter()
                .map(|t| (t.amplitude, t.omega, t.phase))
                .collect();
            // Report a bad term against the term itself.
            for (i, term) in t.iter().enumerate() {
                sine_series::<N>(&path.key("terms").index(i), JointValues::all(0.0), &[*term])?;
            }
            sine_series::<N>(path, *offset, &t).map(Some)
        }
        _ => Ok(None),
    }
}

fn step<const N: usize>(
    path: &KeyPath,
    initial: JointValues,
    target: JointValues,
    time: f64,
) -> Result<StepReference<N>, ScenarioError> {
    let initial = vector::<N>(&path.key("initial"), initial)?;
    let target = vector::<N>(&path.key("target"), target)?;
    StepReference::new(initial, target, time)
        .map_err(|e| sim_error(path, &[("t_step", "time")], &e))
}

/// The joint values at `path.key` for `N` joints, each finite.
fn finite<const N: usize>(
    path: &KeyPath,
    key: &str,
    v: JointValues,
) -> Result<Vector<N>, ScenarioError> {
    let out = vector::<N>(&path.key(key), v)?;
    for (i, x) in out.iter().enumerate() {
        if !x.is_finite() {
            let at = if v.is_broadcast() {
                path.key(key)
            } else {
                path.key(key).index(i)
            };
            return Err(ScenarioError::out_of_range(
                at.render(),
                *x,
                "must be finite",
            ));
        }
    }
    Ok(out)
}

/// Checks that a `per-joint` signal has one entry per joint.
fn per_joint_len<const N: usize>(path: &KeyPath, len: usize) -> Result<(), ScenarioError> {
    if len == N {
        Ok(())
    } else {
        Err(ScenarioError::invalid(
            path.key("joints").render(),
            format!("got {len} entries, but the arm has N = {N} joints (one signal per joint)"),
        ))
    }
}

/// The reference trajectory.
pub(crate) fn reference<const N: usize>(s: &Scenario) -> Result<ReferenceSignal<N>, ScenarioError> {
    reference_at::<N>(&KeyPath::root().key("reference"), &s.reference)
}

fn reference_at<const N: usize>(
    path: &KeyPath,
    signal: &Signal,
) -> Result<ReferenceSignal<N>, ScenarioError> {
    if let Some(series) = series_of::<N>(path, signal)? {
        return Ok(ReferenceSignal::Sines(SumOfSines::new(series)));
    }
    Ok(match signal {
        Signal::Paper => ReferenceSignal::Paper(PaperTrajectory),
        Signal::None => ReferenceSignal::Constant(ConstantReference(Vector::zeros())),
        Signal::Constant { value } => {
            ReferenceSignal::Constant(ConstantReference(finite::<N>(path, "value", *value)?))
        }
        Signal::Step {
            initial,
            target,
            time,
        } => ReferenceSignal::Step(step::<N>(path, *initial, *target, *time)?),
        Signal::PerJoint(joints) => {
            per_joint_len::<N>(path, joints.len())?;
            let built = joints
                .iter()
                .enumerate()
                .map(|(i, j)| reference_at::<N>(&path.key("joints").index(i), j))
                .collect::<Result<Vec<_>, _>>()?;
            ReferenceSignal::PerJoint(built.into_boxed_slice())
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
pub(crate) fn disturbance<const N: usize>(
    s: &Scenario,
) -> Result<DisturbanceSignal<N>, ScenarioError> {
    disturbance_at::<N>(&KeyPath::root().key("disturbance"), &s.disturbance)
}

fn disturbance_at<const N: usize>(
    path: &KeyPath,
    signal: &Signal,
) -> Result<DisturbanceSignal<N>, ScenarioError> {
    if let Some(series) = series_of::<N>(path, signal)? {
        return Ok(DisturbanceSignal::Sines(SinusoidalDisturbance::new(series)));
    }
    Ok(match signal {
        Signal::Paper => DisturbanceSignal::Paper(PaperDisturbance),
        Signal::None => DisturbanceSignal::None(NoDisturbance),
        Signal::Constant { value } => {
            DisturbanceSignal::Constant(ConstantDisturbance(finite::<N>(path, "value", *value)?))
        }
        Signal::Step {
            initial,
            target,
            time,
        } => DisturbanceSignal::Step(step::<N>(path, *initial, *target, *time)?),
        Signal::Noise {
            rms,
            omega_cutoff,
            components,
            seed,
        } => DisturbanceSignal::Noise(
            BandLimitedNoise::new(
                *seed,
                vector::<N>(&path.key("rms"), *rms)?,
                *omega_cutoff,
                *components,
            )
            .map_err(|e| sim_error(path, &[], &e))?,
        ),
        Signal::PerJoint(joints) => {
            per_joint_len::<N>(path, joints.len())?;
            let built = joints
                .iter()
                .enumerate()
                .map(|(i, j)| disturbance_at::<N>(&path.key("joints").index(i), j))
                .collect::<Result<Vec<_>, _>>()?;
            DisturbanceSignal::PerJoint(built.into_boxed_slice())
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
pub(crate) fn sensor<const N: usize>(s: &Scenario) -> Result<SensorChoice<N>, ScenarioError> {
    match &s.sensor {
        SensorSpec::Perfect => Ok(SensorChoice::Perfect(PerfectSensor)),
        SensorSpec::Noisy(n) => {
            let path = KeyPath::root().key("sensor");
            let sigma_q = vector::<N>(&path.key("sigma_q"), n.sigma_q)?;
            let sigma_qd = vector::<N>(&path.key("sigma_qd"), n.sigma_qd)?;
            NoisySensor::new(n.seed, sigma_q, sigma_qd)
                .map(SensorChoice::Noisy)
                .map_err(|e| sim_error(&path, &[], &e))
        }
    }
}

/// The simulation settings.
pub(crate) fn config(s: &Scenario) -> Result<SimConfig, ScenarioError> {
    let t = &s.timing;
    let path = KeyPath::root().key("timing");
    SimConfig::new(t.t_end, t.ts, t.substeps).map_err(|e| sim_error(&path, &[], &e))
}

/// The initial state of the plant.
pub(crate) fn initial_state<const N: usize>(s: &Scenario) -> Result<JointState<N>, ScenarioError> {
    let path = KeyPath::root().key("initial");
    let q = finite::<N>(&path, "q0", s.initial.q0)?;
    let qd = finite::<N>(&path, "qd0", s.initial.qd0)?;
    Ok(JointState::new(q, qd))
}

// ---------------------------------------------------------------------------------------------
// Validation.

/// What the loop checks before time starts, checked here so that `check` refuses what `run`
/// would: the initial state within the divergence limit, and both models' dynamics defined and
/// finite at it (a mass matrix that is not positive definite at `q(0)`, or an overflow).
fn check_start<const N: usize>(
    s: &Scenario,
    x0: &JointState<N>,
    limit: f64,
) -> Result<(), ScenarioError> {
    let path = KeyPath::root().key("initial");
    for (key, v) in [("q0", &x0.q), ("qd0", &x0.qd)] {
        if let Some(i) = (0..N).find(|&i| v[i].abs() > limit) {
            return Err(ScenarioError::invalid(
                path.key(key).index(i).render(),
                format!(
                    "got {}; the initial state must lie within the divergence limit {} \
                     (the loop would refuse to start)",
                    tethys_core::Number(v[i]),
                    tethys_core::Number(limit)
                ),
            ));
        }
    }
    let models = [
        ("plant", "the plant", model::plant_model::<N>(s)?),
        (
            "nominal",
            "the nominal model",
            model::nominal_model::<N>(s)?,
        ),
    ];
    for (key, what, m) in models {
        let message = match tethys_plant::Dynamics::forward_dynamics(
            &m,
            &x0.q,
            &x0.qd,
            &Vector::<N>::zeros(),
        ) {
            Ok(a) if a.iter().all(|x| x.is_finite()) => continue,
            Ok(_) => "its acceleration at the initial state is not finite".to_owned(),
            Err(e) => format!("{e} at the initial state"),
        };
        return Err(ScenarioError::invalid(
            key,
            format!("{what}: {message} (check its parameters against the initial state)"),
        ));
    }
    Ok(())
}

/// The error for a joint count outside 1 ..= 7.
pub(crate) fn unsupported_n(n: usize) -> ScenarioError {
    ScenarioError::invalid(
        "plant",
        format!(
            "the arm has N = {n} joints; scenarios support 1 to {}",
            crate::MAX_JOINTS
        ),
    )
}

/// The two-link parameters that differ from Table 1 (they must not be set for a URDF plant).
fn changed_two_link_keys(p: &PlantSpec) -> Option<&'static str> {
    let (p, d) = (&p.arm, TwoLinkParams::paper());
    let pairs = [
        ("m1", p.m1, d.m1),
        ("m2", p.m2, d.m2),
        ("l1", p.l1, d.l1),
        ("l2", p.l2, d.l2),
        ("d1", p.d1, d.d1),
        ("d2", p.d2, d.d2),
        ("rho_arm", p.rho_arm, d.rho_arm),
        ("drag_coeff", p.drag_coeff, d.drag_coeff),
        ("g", p.g, d.g),
    ];
    pairs
        .iter()
        .find(|(_, a, b)| a.to_bits() != b.to_bits())
        .map(|(k, _, _)| *k)
}

/// Checks that the plant's and the nominal model's keys fit the plant's model.
fn check_models(s: &Scenario) -> Result<(), ScenarioError> {
    let n = &s.nominal;
    let urdf_plant = s.plant.model == PlantModel::Urdf;
    if urdf_plant {
        if s.plant.urdf.is_none() {
            return Err(ScenarioError::missing(
                "plant.urdf",
                "a `model = \"urdf\"` plant needs `urdf` and `tip_link`",
            ));
        }
        if let Some(key) = changed_two_link_keys(&s.plant) {
            return Err(ScenarioError::invalid(
                format!("plant.{key}"),
                "a parameter of the paper's two-link arm; a `model = \"urdf\"` plant takes its \
                 masses and geometry from the URDF",
            ));
        }
        let two_link: [(&str, bool); 9] = [
            ("m1", n.m1.is_some()),
            ("m2", n.m2.is_some()),
            ("l1", n.l1.is_some()),
            ("l2", n.l2.is_some()),
            ("d1", n.d1.is_some()),
            ("d2", n.d2.is_some()),
            ("rho_arm", n.rho_arm.is_some()),
            ("drag_coeff", n.drag_coeff.is_some()),
            ("g", n.g.is_some()),
        ];
        if let Some((key, _)) = two_link.iter().find(|(_, given)| *given) {
            return Err(ScenarioError::invalid(
                format!("nominal.{key}"),
                "a parameter of the paper's two-link arm; for a URDF plant use `mass_factor`, \
                 `[nominal.link_mass_factor]`, `drag_factor`, `urdf`, `rho_fluid`, `gravity` \
                 or `current`",
            ));
        }
        if n.model == Some(PlantModel::Underwater) {
            return Err(ScenarioError::invalid(
                "nominal.model",
                "`underwater` is the paper's two-link arm; for a URDF plant the nominal model is \
                 `urdf` (default: the plant's chain) or `rigid` (the same chain without \
                 hydrodynamics)",
            ));
        }
        for (factor, value) in [
            ("mass_factor", n.mass_factor),
            ("drag_factor", n.drag_factor),
        ] {
            if let Some(v) = value
                && !(v.is_finite() && v > 0.0)
            {
                return Err(ScenarioError::out_of_range(
                    format!("nominal.{factor}"),
                    v,
                    "a factor must be positive and finite",
                ));
            }
        }
        for (link, v) in &n.link_mass_factor {
            if !(v.is_finite() && *v > 0.0) {
                return Err(ScenarioError::out_of_range(
                    format!("nominal.link_mass_factor.{link}"),
                    *v,
                    "a factor must be positive and finite",
                ));
            }
        }
        if let Some(rho) = n.rho_fluid
            && !(rho.is_finite() && rho >= 0.0)
        {
            return Err(ScenarioError::out_of_range(
                "nominal.rho_fluid",
                rho,
                "the fluid density must be non-negative and finite (0: in air)",
            ));
        }
        return Ok(());
    }
    if s.plant.urdf.is_some() {
        return Err(ScenarioError::invalid(
            "plant.urdf",
            "a URDF needs `model = \"urdf\"`",
        ));
    }
    let urdf_only: [(&str, bool); 4] = [
        ("urdf", n.urdf.is_some()),
        ("link_mass_factor", !n.link_mass_factor.is_empty()),
        ("gravity", n.gravity.is_some()),
        ("current", n.current.is_some()),
    ];
    if let Some((key, _)) = urdf_only.iter().find(|(_, given)| *given) {
        return Err(ScenarioError::invalid(
            format!("nominal.{key}"),
            "applies to a `model = \"urdf\"` plant only (the paper's two-link arm has `m1` … `g`)",
        ));
    }
    if n.model == Some(PlantModel::Urdf) {
        return Err(ScenarioError::invalid(
            "nominal.model",
            "`urdf` needs a `model = \"urdf\"` plant",
        ));
    }
    plant(s)?;
    nominal(s)?;
    Ok(())
}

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
        check_models(self)?;
        let n = model::joint_count(self)?;
        crate::with_joint_count!(n, N => self.validate_n::<N>(), else Err(unsupported_n(n)))
    }

    /// The number of joints N of the scenario's arm: 2 for the paper's two-link models, the
    /// chain's movable joints for a `urdf` plant (which this reads from its file).
    ///
    /// # Errors
    ///
    /// The URDF loader's errors against the key they come from (`plant.urdf`,
    /// `plant.tip_link`, …), or [`ScenarioError::Invalid`] for a chain of more than
    /// [`MAX_JOINTS`](crate::MAX_JOINTS) joints.
    pub fn joint_count(&self) -> Result<usize, ScenarioError> {
        model::joint_count(self)
    }

    /// The joint names: `joint_1`, `joint_2` for the two-link arm, the URDF's movable joints
    /// for a chain.
    ///
    /// # Errors
    ///
    /// As [`joint_count`](Self::joint_count).
    pub fn joint_names(&self) -> Result<Vec<String>, ScenarioError> {
        model::joint_names(self)
    }

    /// The scenario's reference `(q_d, q̇_d, q̈_d)` at time `t`, for an arm of `N` joints (what the
    /// loop samples at `t_k`; for loops written outside the simulator).
    ///
    /// # Errors
    ///
    /// The reference's validation errors, against its keys.
    pub fn reference_at<const N: usize>(&self, t: f64) -> Result<Reference<N>, ScenarioError> {
        Ok(reference::<N>(self)?.sample(t))
    }

    /// The scenario's external torque `τ_edis(t)`, N·m, at time `t` and true state `x`, for an
    /// arm of `N` joints.
    ///
    /// # Errors
    ///
    /// The disturbance's validation errors, against its keys.
    pub fn disturbance_at<const N: usize>(
        &self,
        t: f64,
        x: &JointState<N>,
    ) -> Result<Vector<N>, ScenarioError> {
        Ok(disturbance::<N>(self)?.torque(t, x))
    }

    fn validate_n<const N: usize>(&self) -> Result<(), ScenarioError> {
        model::plant_model::<N>(self)?;
        model::nominal_model::<N>(self)?;
        observer::<N>(self)?;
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
            controller::<N>(self, i)?;
        }
        reference::<N>(self)?;
        disturbance::<N>(self)?;
        sensor::<N>(self)?;
        let timing = KeyPath::root().key("timing");
        if !(self.timing.ts.is_finite() && self.timing.ts > 0.0) {
            return Err(ScenarioError::out_of_range(
                timing.key("ts").render(),
                self.timing.ts,
                "the sample period Ts must be positive and finite",
            ));
        }
        if !self.timing.t_end.is_finite() {
            return Err(ScenarioError::out_of_range(
                timing.key("t_end").render(),
                self.timing.t_end,
                "the horizon T must be a finite number of seconds",
            ));
        }
        if self.timing.t_end < self.timing.ts {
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
        let config = config(self)?;
        let x0 = initial_state::<N>(self)?;
        check_start::<N>(self, &x0, config.divergence_limit())?;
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
