//! The resolved scenario model: what a scenario file means once defaults are filled in and
//! alternatives are resolved. Every value here is concrete; [`Scenario::paper`] builds the
//! reproduction scenario of NOTES 22 directly.

use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use std::path::PathBuf;
use tethys_controllers::{
    AdaptiveSuperTwisting, CnftAstaParams, ExponentialReaching, ReachingLaw, ReachingParams,
};
use tethys_observers::{DisturbanceOutput, HostdoGains};
use tethys_plant::TwoLinkParams;
use tethys_plant::chain::Environment;
use tethys_plant::urdf::LinkHydroSpec;
use tethys_surfaces::{Exponent, Linear, Nftsm, Nsm};

// Every default below that a component also has is read from the component (`paper()`,
// `Default`), so that each value is written once; `tests/it/defaults.rs` checks that a minimal
// scenario builds exactly the components' defaults.

/// A full experiment on the 2-DOF underwater arm: the true plant, the nominal model the
/// controllers and the observer believe in, the observer, the controllers to compare, the
/// reference, the external disturbance, the sensor, the timing and the initial state.
///
/// Parse one with [`Scenario::from_toml_str`] or [`Scenario::from_file`]; write one with
/// [`Scenario::to_toml_string`]; run it with [`run_all`](crate::run_all).
#[derive(Clone, Debug, PartialEq)]
pub struct Scenario {
    /// A short name (for reports and file names), if given.
    pub name: Option<String>,
    /// A free-text description, if given.
    pub description: Option<String>,
    /// The true plant.
    pub plant: PlantSpec,
    /// The nominal model used by the controllers, the observer and the `Δ_true` record.
    pub nominal: NominalSpec,
    /// The disturbance observer shared by every run.
    pub observer: ObserverSpec,
    /// The controllers to compare, each run in its own closed loop.
    pub controllers: Vec<ControllerSpec>,
    /// The desired trajectory `q_d(t)`.
    pub reference: Signal,
    /// The external torque `τ_edis(t)` of eq. (1), N·m.
    pub disturbance: Signal,
    /// Horizon, sample period and integration substeps.
    pub timing: TimingSpec,
    /// The initial state of the true plant.
    pub initial: InitialSpec,
    /// Global actuator limits (a controller's own `torque_limit` takes precedence).
    pub limits: LimitsSpec,
    /// What the controllers and the observer measure.
    pub sensor: SensorSpec,
    /// Settings of the summary metrics.
    pub metrics: MetricsSpec,
}

impl Scenario {
    /// The reproduction scenario for Table 2 (NOTES 22): T = 20 s, Ts = 0.01 s, h = Ts/10,
    /// q(0) = (0.15, 0.15) rad, q̇(0) = 0, the nominal model equal to the true one, Table 1 gains,
    /// the paper's reference and disturbance, and the four controllers in the order SMC, NSM,
    /// NFTSM, CNFT-ASTA, only the last one compensating with the HOSTDO estimate.
    #[must_use]
    pub fn paper() -> Self {
        Self {
            name: Some("paper".to_owned()),
            description: Some(
                "Reproduction of Table 2: the settings of NOTES 22 (chosen, not stated in the paper)"
                    .to_owned(),
            ),
            plant: PlantSpec::default(),
            nominal: NominalSpec::default(),
            observer: ObserverSpec::Hostdo(HostdoSpec::default()),
            controllers: vec![
                ControllerSpec::paper(ControllerKind::Smc),
                ControllerSpec::paper(ControllerKind::Nsm),
                ControllerSpec::paper(ControllerKind::Nftsm),
                ControllerSpec::paper(ControllerKind::CnftAsta),
            ],
            reference: Signal::Paper,
            disturbance: Signal::Paper,
            timing: TimingSpec {
                t_end: 20.0,
                ts: 0.01,
                substeps: TimingSpec::DEFAULT_SUBSTEPS,
            },
            initial: InitialSpec {
                q0: JointValues::pair(0.15, 0.15),
                qd0: JointValues::pair(0.0, 0.0),
            },
            limits: LimitsSpec::default(),
            sensor: SensorSpec::Perfect,
            metrics: MetricsSpec::default(),
        }
    }

    /// The controller names, in order.
    #[must_use]
    pub fn controller_names(&self) -> Vec<&str> {
        self.controllers.iter().map(|c| c.name.as_str()).collect()
    }

    /// The index of the controller called `name`, if any.
    #[must_use]
    pub fn controller_index(&self, name: &str) -> Option<usize> {
        self.controllers.iter().position(|c| c.name == name)
    }
}

/// Which physics the plant (or the nominal model) has.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum PlantModel {
    /// The rigid arm of eq. (31) plus drag and buoyancy (Appendix A).
    #[default]
    Underwater,
    /// The rigid arm of eq. (31) alone (no drag, no buoyancy).
    Rigid,
    /// A serial chain read from a URDF ([`UrdfSpec`]), with the hydrodynamics of its
    /// `[[plant.hydro]]` tables; N is the chain's number of movable joints.
    Urdf,
}

/// The true plant: its physics and the arm parameters (Table 1 by default).
///
/// The two-link parameters ([`arm`](Self::arm), the keys `m1` … `g`) belong to the paper's arm
/// (`underwater`, `rigid`); a `urdf` plant takes its masses and geometry from the URDF
/// ([`urdf`](Self::urdf)) and shares only `rho_fluid`.
#[derive(Clone, Debug, PartialEq)]
pub struct PlantSpec {
    /// `underwater` (default), `rigid` or `urdf`.
    pub model: PlantModel,
    /// The two-link arm's parameters, one field a key (documented on [`TwoLinkParams`]). Only
    /// `rho_fluid` applies to every model: its default is Table 1's, so a URDF arm is in fresh
    /// water unless the file says otherwise (the chain's own [`Environment::air`] has 0).
    pub arm: TwoLinkParams,
    /// The chain of a `urdf` plant (`None` for the two-link models).
    pub urdf: Option<UrdfSpec>,
}

/// A serial chain from a URDF file: which part of the robot, which joints are locked, the
/// environment and the links' hydrodynamics.
#[derive(Clone, Debug, PartialEq)]
pub struct UrdfSpec {
    /// The URDF file (a relative path is relative to the scenario file's folder, resolved by
    /// [`Scenario::from_file`]).
    pub urdf: PathBuf,
    /// The root link, whose frame is the world frame (`None`: the URDF's root).
    pub root_link: Option<String>,
    /// The tip link.
    pub tip_link: String,
    /// Movable joints held fixed, at these positions (rad or m).
    pub locked_joints: BTreeMap<String, f64>,
    /// Gravity in the world (root link) frame, m/s².
    pub gravity: [f64; 3],
    /// A uniform steady current in the world frame, m/s.
    pub current: [f64; 3],
    /// The links' hydrodynamics, `[[plant.hydro]]` (added to those of `hydro_file`).
    pub hydro: Vec<LinkHydroSpec>,
    /// A hydrodynamics TOML file (`[[hydro]]` tables) read beside the URDF, if given.
    pub hydro_file: Option<PathBuf>,
    /// Joint friction from the URDF's `<dynamics damping friction>` (default off).
    pub friction: bool,
}

impl UrdfSpec {
    /// The default gravity, `(0, 0, −9.81)` m/s²: that of [`Environment::air`].
    #[must_use]
    pub fn default_gravity() -> [f64; 3] {
        let g = Environment::air().gravity;
        [g.x, g.y, g.z]
    }

    /// The default current, none: that of [`Environment::air`].
    #[must_use]
    pub fn default_current() -> [f64; 3] {
        let c = Environment::air().current;
        [c.x, c.y, c.z]
    }
}

impl Default for PlantSpec {
    /// The underwater arm with the parameters of Table 1.
    fn default() -> Self {
        Self::from_params(PlantModel::Underwater, &TwoLinkParams::paper())
    }
}

impl PlantSpec {
    /// A two-link plant specification from a model and a parameter set.
    #[must_use]
    pub fn from_params(model: PlantModel, p: &TwoLinkParams) -> Self {
        Self {
            model,
            arm: *p,
            urdf: None,
        }
    }
}

/// The nominal model `M0, f` of eq. (2), as changes to the true plant: every parameter that is
/// not given equals the true one. Factors multiply the true values; a factor and an explicit
/// value of the same parameter cannot both be given.
///
/// For a `urdf` plant the two-link keys (`m1` … `g`) do not apply; `model = "rigid"` drops the
/// hydrodynamics, `urdf` reads another URDF (with the plant's root, tip, locks and
/// hydrodynamics), `mass_factor` and `link_mass_factor` scale link masses and inertias,
/// `drag_factor` the cylinders' drag coefficients, and `rho_fluid`, `gravity` and `current`
/// replace the plant's environment.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
#[allow(missing_docs)] // the parameter fields mirror `PlantSpec`, documented there
pub struct NominalSpec {
    /// The nominal physics; default: the plant's.
    pub model: Option<PlantModel>,
    /// Multiplies both true masses (`m1`, `m2`), for example 0.8 for a 20 % underestimate; for
    /// a URDF plant, every link's mass and inertia.
    pub mass_factor: Option<f64>,
    /// Multiplies the true drag coefficient (for a URDF plant, every cylinder's).
    pub drag_factor: Option<f64>,
    pub m1: Option<f64>,
    pub m2: Option<f64>,
    pub l1: Option<f64>,
    pub l2: Option<f64>,
    pub d1: Option<f64>,
    pub d2: Option<f64>,
    pub rho_fluid: Option<f64>,
    pub rho_arm: Option<f64>,
    pub drag_coeff: Option<f64>,
    pub g: Option<f64>,
    /// URDF plants: another URDF file for the nominal model (same root, tip, locks and
    /// hydrodynamics as the plant).
    pub urdf: Option<PathBuf>,
    /// URDF plants: factors on single links' mass and inertia, by URDF link name, applied
    /// before fixed joints are merged (on top of `mass_factor`).
    #[serde(skip_serializing_if = "BTreeMap::is_empty")]
    pub link_mass_factor: BTreeMap<String, f64>,
    /// URDF plants: the gravity the controllers believe in (default: the plant's), m/s².
    pub gravity: Option<[f64; 3]>,
    /// URDF plants: the current the controllers believe in (default: the plant's); `[0, 0, 0]`
    /// makes them unaware of it, m/s.
    pub current: Option<[f64; 3]>,
}

impl NominalSpec {
    /// The nominal physics and two-link parameters for the true plant `plant`.
    ///
    /// Factors apply to the true values; [`validate`](Scenario::validate) rejects a factor given
    /// together with an explicit value of the same parameter. For a URDF plant the parameters
    /// are meaningless (see the chain built by the runner).
    #[must_use]
    pub fn resolve(&self, plant: &PlantSpec) -> (PlantModel, TwoLinkParams) {
        let t = plant.arm;
        let mass_factor = self.mass_factor.unwrap_or(1.0);
        let drag_factor = self.drag_factor.unwrap_or(1.0);
        let p = TwoLinkParams {
            m1: self.m1.unwrap_or(t.m1 * mass_factor),
            m2: self.m2.unwrap_or(t.m2 * mass_factor),
            l1: self.l1.unwrap_or(t.l1),
            l2: self.l2.unwrap_or(t.l2),
            d1: self.d1.unwrap_or(t.d1),
            d2: self.d2.unwrap_or(t.d2),
            rho_fluid: self.rho_fluid.unwrap_or(t.rho_fluid),
            rho_arm: self.rho_arm.unwrap_or(t.rho_arm),
            drag_coeff: self.drag_coeff.unwrap_or(t.drag_coeff * drag_factor),
            g: self.g.unwrap_or(t.g),
        };
        (self.model.unwrap_or(plant.model), p)
    }
}

/// The disturbance observer of every run.
#[derive(Clone, Copy, Debug, PartialEq)]
#[allow(clippy::large_enum_variant)] // a configuration value, read once per run, never in a loop
pub enum ObserverSpec {
    /// No observer: no `Δ̂` (a controller cannot compensate).
    None,
    /// The HOSTDO of Section 3.1, eqs. (4)–(5).
    Hostdo(HostdoSpec),
}

/// Gains and output of the HOSTDO, eq. (4); Table 1 by default.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct HostdoSpec {
    /// ζ1, on ε1^[3/4].
    pub zeta1: JointValues,
    /// ζ2, on ε1^[1/2].
    pub zeta2: JointValues,
    /// ζ3, on ε1^[1/4].
    pub zeta3: JointValues,
    /// ζ4, on sgn(ε1).
    pub zeta4: JointValues,
    /// Which quantity is reported as `Δ̂` (NOTES 14).
    pub output: DisturbanceOutput,
}

impl Default for HostdoSpec {
    /// Table 1: [`HostdoGains::paper`], ζ = (8, 22, 8, 2), on every joint, and the observer's
    /// default output `Δ̂ = x̂3`.
    fn default() -> Self {
        let g = HostdoGains::paper();
        Self {
            zeta1: JointValues::all(g.zeta1()),
            zeta2: JointValues::all(g.zeta2()),
            zeta3: JointValues::all(g.zeta3()),
            zeta4: JointValues::all(g.zeta4()),
            output: DisturbanceOutput::default(),
        }
    }
}

/// The largest number of joints a scenario supports (the dispatch over `N` covers 1 ..= 7).
pub const MAX_JOINTS: usize = 7;

/// Per-joint values for up to [`MAX_JOINTS`] joints. In a file, a number means the same value
/// for every joint, and an array `[j1, j2, …]` gives one per joint (it must have N entries once
/// the arm's joint count N is known, which [`JointValues::vector`] checks).
///
/// `count() == 0` means one number broadcast to every joint; otherwise `count()` values are given.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct JointValues {
    values: [f64; MAX_JOINTS],
    len: usize,
}

impl Default for JointValues {
    /// Zero on every joint.
    fn default() -> Self {
        Self::all(0.0)
    }
}

impl From<f64> for JointValues {
    /// The value on every joint, [`JointValues::all`].
    fn from(v: f64) -> Self {
        Self::all(v)
    }
}

impl JointValues {
    /// The same value on every joint.
    #[must_use]
    pub const fn all(v: f64) -> Self {
        let mut values = [0.0; MAX_JOINTS];
        values[0] = v;
        Self { values, len: 0 }
    }

    /// The same value on every joint (the old two-joint name of [`all`](Self::all)).
    #[deprecated(note = "use `JointValues::all`")]
    #[must_use]
    pub const fn both(v: f64) -> Self {
        Self::all(v)
    }

    /// Two values, joint 1 and joint 2.
    #[must_use]
    pub const fn pair(a: f64, b: f64) -> Self {
        let mut values = [0.0; MAX_JOINTS];
        values[0] = a;
        values[1] = b;
        Self { values, len: 2 }
    }

    /// One value per joint, or `None` for an empty slice or more than [`MAX_JOINTS`] values.
    #[must_use]
    pub fn from_slice(v: &[f64]) -> Option<Self> {
        if v.is_empty() || v.len() > MAX_JOINTS {
            return None;
        }
        let mut values = [0.0; MAX_JOINTS];
        values[..v.len()].copy_from_slice(v);
        Some(Self {
            values,
            len: v.len(),
        })
    }

    /// How many values were given: 0 for one number broadcast to every joint.
    #[must_use]
    pub const fn count(&self) -> usize {
        self.len
    }

    /// Whether this is one number for every joint (no per-joint array).
    #[must_use]
    pub const fn is_broadcast(&self) -> bool {
        self.len == 0
    }

    /// The values given: one number when broadcast, else one per joint.
    #[must_use]
    pub fn as_slice(&self) -> &[f64] {
        &self.values[..self.len.max(1)]
    }

    /// The value of joint `i` (from 0): the broadcast number, or entry `i` (0 beyond the end).
    #[must_use]
    pub fn get(&self, i: usize) -> f64 {
        if self.len == 0 {
            self.values[0]
        } else if i < self.len {
            self.values[i]
        } else {
            0.0
        }
    }

    /// The values for an arm of `N` joints.
    ///
    /// # Errors
    ///
    /// [`ScenarioError::Invalid`](crate::ScenarioError::Invalid) at `path` when an array of
    /// another length than `N` was given.
    pub fn vector<const N: usize>(
        &self,
        path: &str,
    ) -> Result<tethys_core::Vector<N>, crate::ScenarioError> {
        if self.len != 0 && self.len != N {
            return Err(crate::ScenarioError::invalid(
                path,
                format!(
                    "got {} values, but the arm has N = {N} joints (give one number for every \
                     joint, or {N})",
                    self.len
                ),
            ));
        }
        Ok(tethys_core::Vector::<N>::from_fn(|i, _| self.get(i)))
    }
}

/// A time signal per joint: the reference `q_d(t)` or the disturbance `τ_edis(t)`.
///
/// Every numeric parameter is a [`JointValues`]: a number for every joint or `[j1, …, jN]`.
#[derive(Clone, Debug, PartialEq)]
pub enum Signal {
    /// The paper's signal (Section 4): as a reference, `sin(0.5t) + cos(0.15t) − 1` rad; as a
    /// disturbance, `0.5 + 1.5 sin t` N·m, on every joint.
    Paper,
    /// Zero.
    None,
    /// A constant.
    Constant {
        /// The value (rad or N·m).
        value: JointValues,
    },
    /// A step from `initial` to `target` at `time`.
    Step {
        /// The value before the step.
        initial: JointValues,
        /// The value from `time` on.
        target: JointValues,
        /// The step time, s.
        time: f64,
    },
    /// `offset + amplitude·sin(omega·t + phase)`.
    Sine {
        /// The offset.
        offset: JointValues,
        /// The amplitude.
        amplitude: JointValues,
        /// The angular frequency, rad/s.
        omega: JointValues,
        /// The phase, rad.
        phase: JointValues,
    },
    /// `offset + Σ amplitude_j·sin(omega_j·t + phase_j)`.
    Sines {
        /// The offset.
        offset: JointValues,
        /// The terms of the sum.
        terms: Vec<SineTermSpec>,
    },
    /// Seeded band-limited noise: a sum of `components` sines with random phases and
    /// frequencies spread over `(0, omega_cutoff)`, scaled to the given RMS (disturbance only).
    Noise {
        /// The RMS value.
        rms: JointValues,
        /// The cut-off angular frequency, rad/s.
        omega_cutoff: f64,
        /// How many sines make up the noise.
        components: usize,
        /// The seed of the generator.
        seed: u64,
    },
    /// A different signal per joint: exactly N entries, joint 1 first.
    PerJoint(Vec<Signal>),
}

/// One term `amplitude·sin(omega·t + phase)` of [`Signal::Sines`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SineTermSpec {
    /// The amplitude.
    pub amplitude: JointValues,
    /// The angular frequency, rad/s.
    pub omega: JointValues,
    /// The phase, rad.
    pub phase: JointValues,
}

/// Horizon, sample period and integration step (NOTES 20).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TimingSpec {
    /// The horizon T, s.
    pub t_end: f64,
    /// The controller's sample period Ts, s.
    pub ts: f64,
    /// RK4 steps per sample period: h = Ts / substeps.
    pub substeps: u32,
}

impl TimingSpec {
    /// The default number of RK4 steps per sample period, h = Ts/10 (NOTES 20). The simulator
    /// has no default of its own ([`SimConfig::new`](tethys_sim::SimConfig::new) takes the
    /// count), so this is the one place it is written.
    pub const DEFAULT_SUBSTEPS: u32 = 10;

    /// The RK4 step h = Ts / substeps, s.
    #[must_use]
    pub fn h(&self) -> f64 {
        self.ts / f64::from(self.substeps)
    }
}

/// The initial state of the true plant. The observer starts from it (NOTES 15).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct InitialSpec {
    /// q(0), rad: a number for every joint or one per joint.
    pub q0: JointValues,
    /// q̇(0), rad/s: a number for every joint or one per joint.
    pub qd0: JointValues,
}

/// Global limits, applied to every controller that has none of its own.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct LimitsSpec {
    /// Symmetric torque limit per joint, N·m: the applied torque is clamped to `[−limit, limit]`.
    pub torque: Option<TorqueLimitSpec>,
}

/// A symmetric torque limit: given per joint, or the URDF's `<limit effort>`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum TorqueLimitSpec {
    /// The limit per joint, N·m (a number for every joint, or one per joint).
    Values(JointValues),
    /// The effort limits of the URDF's joints (`torque = "urdf"`, URDF plants only).
    Urdf,
}

/// What the controllers and the observer measure.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub enum SensorSpec {
    /// The true state.
    #[default]
    Perfect,
    /// The true state plus seeded Gaussian noise on q and q̇.
    Noisy(NoisySensorSpec),
}

/// Parameters of [`SensorSpec::Noisy`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct NoisySensorSpec {
    /// Standard deviation of the noise on q, rad.
    pub sigma_q: JointValues,
    /// Standard deviation of the noise on q̇, rad/s.
    pub sigma_qd: JointValues,
    /// The seed of the generator.
    pub seed: u64,
}

/// Settings of the summary metrics.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct MetricsSpec {
    /// Start of the steady-state window, s: the steady-state metrics ignore samples before it.
    /// Default 2 s.
    pub transient: f64,
}

impl MetricsSpec {
    /// The default start of the steady-state window, s.
    pub const DEFAULT_TRANSIENT: f64 = 2.0;
}

impl Default for MetricsSpec {
    fn default() -> Self {
        Self {
            transient: Self::DEFAULT_TRANSIENT,
        }
    }
}

/// The four controller families of the paper.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum ControllerKind {
    /// Controller 1: conventional sliding mode, (A2).
    Smc,
    /// Controller 2: nonsingular terminal sliding mode, (A3).
    Nsm,
    /// Controller 3: nonsingular fast terminal sliding mode, (A4)–(A6).
    Nftsm,
    /// The proposed CNFT control with ASTA, (8)–(9).
    CnftAsta,
}

impl ControllerKind {
    /// All kinds, in the paper's order.
    pub const ALL: [Self; 4] = [Self::Smc, Self::Nsm, Self::Nftsm, Self::CnftAsta];

    /// Whether a controller of this kind subtracts the observer's `Δ̂` unless the file says
    /// otherwise: the reaching law's own default
    /// ([`ReachingLaw::compensates_disturbance_by_default`]), true for CNFT-ASTA only.
    #[must_use]
    pub fn compensates_by_default(self) -> bool {
        match self {
            Self::CnftAsta => ReachingLaw::<1>::compensates_disturbance_by_default(
                &AdaptiveSuperTwisting::<1>::paper(),
            ),
            Self::Smc | Self::Nsm | Self::Nftsm => {
                ReachingLaw::<1>::compensates_disturbance_by_default(&ExponentialReaching::paper())
            }
        }
    }

    /// The name used in scenario files: `smc`, `nsm`, `nftsm` or `cnft-asta`.
    #[must_use]
    pub const fn as_str(self) -> &'static str {
        match self {
            Self::Smc => "smc",
            Self::Nsm => "nsm",
            Self::Nftsm => "nftsm",
            Self::CnftAsta => "cnft-asta",
        }
    }
}

impl core::fmt::Display for ControllerKind {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.write_str(self.as_str())
    }
}

/// One controller to run.
#[derive(Clone, Debug, PartialEq)]
pub struct ControllerSpec {
    /// A unique name; default: the kind (`smc`, …).
    pub name: String,
    /// Whether the controller subtracts the observer's `Δ̂`; default `true` for CNFT-ASTA and
    /// `false` for the baselines, as in the paper.
    pub compensate: bool,
    /// The controller's own torque limit per joint, N·m, or the URDF's effort limits (overrides
    /// `[limits] torque`).
    pub torque_limit: Option<TorqueLimitSpec>,
    /// The control law and its parameters.
    pub law: ControlLaw,
}

impl ControllerSpec {
    /// The controller of the given kind with the parameters of Table 1, named after its kind,
    /// compensating only for CNFT-ASTA and without a torque limit.
    #[must_use]
    pub fn paper(kind: ControllerKind) -> Self {
        let law = match kind {
            ControllerKind::Smc => ControlLaw::Smc {
                reaching: ReachingSpec::default(),
                surface: LinearSurfaceSpec::default(),
            },
            ControllerKind::Nsm => ControlLaw::Nsm {
                reaching: ReachingSpec::default(),
                surface: NsmSurfaceSpec::default(),
            },
            ControllerKind::Nftsm => ControlLaw::Nftsm {
                reaching: ReachingSpec::default(),
                surface: NftsmSurfaceSpec::default(),
            },
            ControllerKind::CnftAsta => ControlLaw::CnftAsta {
                params: CnftAstaSpec::default(),
                surface: SurfaceSpec::default(),
            },
        };
        Self {
            name: kind.as_str().to_owned(),
            compensate: kind.compensates_by_default(),
            torque_limit: None,
            law,
        }
    }

    /// The controller's family.
    #[must_use]
    pub fn kind(&self) -> ControllerKind {
        self.law.kind()
    }
}

/// A control law with its parameters.
#[derive(Clone, Debug, PartialEq)]
pub enum ControlLaw {
    /// Controller 1, (A2), on the linear surface `s = ė + σ0 e`.
    Smc {
        /// Reaching-law gains.
        reaching: ReachingSpec,
        /// The surface.
        surface: LinearSurfaceSpec,
    },
    /// Controller 2, (A3), on the NSM surface `s = e + σ'0 ė^[l'/p']`.
    Nsm {
        /// Reaching-law gains.
        reaching: ReachingSpec,
        /// The surface.
        surface: NsmSurfaceSpec,
    },
    /// Controller 3, (A4)–(A6), on the NFTSM surface (6).
    Nftsm {
        /// Reaching-law gains.
        reaching: ReachingSpec,
        /// The surface.
        surface: NftsmSurfaceSpec,
    },
    /// The proposed controller, (8)–(9), on the NFTSM surface (6) by default, or on any other
    /// surface (`surface.kind`).
    CnftAsta {
        /// The ASTA parameters.
        params: CnftAstaSpec,
        /// The surface.
        surface: SurfaceSpec,
    },
}

/// A sliding surface of any kind (the adaptive super-twisting law pairs with each).
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
#[serde(untagged)]
pub enum SurfaceSpec {
    /// `s = ė + σ0 e` (`surface.kind = "linear"`).
    Linear(LinearSurfaceSpec),
    /// `s = e + σ'0 ė^[l'/p']` (`surface.kind = "nsm"`).
    Nsm(NsmSurfaceSpec),
    /// The NFTSM surface (6) (`surface.kind = "nftsm"`, the default).
    Nftsm(NftsmSurfaceSpec),
}

impl Default for SurfaceSpec {
    /// The NFTSM surface with Table 1's parameters.
    fn default() -> Self {
        Self::Nftsm(NftsmSurfaceSpec::default())
    }
}

impl ControlLaw {
    /// The family of this law.
    #[must_use]
    pub fn kind(&self) -> ControllerKind {
        match self {
            Self::Smc { .. } => ControllerKind::Smc,
            Self::Nsm { .. } => ControllerKind::Nsm,
            Self::Nftsm { .. } => ControllerKind::Nftsm,
            Self::CnftAsta { .. } => ControllerKind::CnftAsta,
        }
    }
}

/// The exponential reaching law `k s + (γ + η) sgn(s)` of the baselines (NOTES 10): the gains
/// k (k0, k'0, k''0 of Table 1), γ and η, each a number or one per joint; Table 1 by default
/// ([`ReachingParams::paper`] on every joint).
pub type ReachingSpec = ReachingParams<JointValues>;

/// The linear surface `s = ė + σ0 e` of Controller 1.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct LinearSurfaceSpec {
    /// σ0 (Table 1: 1).
    pub sigma0: JointValues,
}

impl Default for LinearSurfaceSpec {
    /// [`Linear::paper`].
    fn default() -> Self {
        Self {
            sigma0: JointValues::all(Linear::paper().sigma0()),
        }
    }
}

/// The fractional exponent of a terminal surface: `l/p` as a ratio or as two odd integers.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum ExponentSpec {
    /// `l` and `p`, positive odd integers with 1 < l/p < 2.
    Odd {
        /// The numerator l.
        l: u32,
        /// The denominator p.
        p: u32,
    },
    /// The ratio l/p itself, in (1, 2).
    Ratio(f64),
}

impl Default for ExponentSpec {
    /// [`Exponent::paper`], l/p = 9/7 (NOTES 8: Table 1's 7/9 read the only way the text allows).
    fn default() -> Self {
        Exponent::paper().into()
    }
}

impl From<Exponent> for ExponentSpec {
    /// The exponent as it was given: odd integers, or the ratio.
    fn from(e: Exponent) -> Self {
        match e.odd_pair() {
            Some((l, p)) => Self::Odd { l, p },
            None => Self::Ratio(e.ratio()),
        }
    }
}

/// The NSM surface `s = e + σ'0 ė^[l'/p']` of Controller 2.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct NsmSurfaceSpec {
    /// σ'0 (Table 1: 1).
    pub sigma: JointValues,
    /// l'/p' (default 9/7).
    /// Written as `lp`, or `l` and `p`; read by the surface's table, which has both forms.
    #[serde(flatten, skip_deserializing)]
    pub exponent: ExponentSpec,
}

impl Default for NsmSurfaceSpec {
    /// [`Nsm::paper`].
    fn default() -> Self {
        let n = Nsm::paper();
        Self {
            sigma: JointValues::all(n.sigma()),
            exponent: n.exponent().into(),
        }
    }
}

/// The NFTSM surface (6), `s = e + σ1 e^[φ] + σ2 ė^[l/p]`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct NftsmSurfaceSpec {
    /// σ1 (Table 1: 1).
    pub sigma1: JointValues,
    /// σ2 (Table 1: 1).
    pub sigma2: JointValues,
    /// φ > l/p (Table 1: 1.3).
    pub phi: JointValues,
    /// l/p (default 9/7).
    /// Written as `lp`, or `l` and `p`; read by the surface's table, which has both forms.
    #[serde(flatten, skip_deserializing)]
    pub exponent: ExponentSpec,
}

impl Default for NftsmSurfaceSpec {
    /// [`Nftsm::paper`].
    fn default() -> Self {
        let n = Nftsm::paper();
        Self {
            sigma1: JointValues::all(n.sigma1()),
            sigma2: JointValues::all(n.sigma2()),
            phi: JointValues::all(n.phi()),
            exponent: n.exponent().into(),
        }
    }
}

/// Parameters of the CNFT-ASTA law (8) and the adaptive law (9), `k1`, `k2`, `α0` and `β0` each
/// a number or one per joint; Table 1 by default ([`CnftAstaParams::paper`], its per-joint gains
/// on every joint).
pub type CnftAstaSpec = CnftAstaParams<JointValues>;
