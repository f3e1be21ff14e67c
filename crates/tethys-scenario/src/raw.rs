//! The file layer: serde structures that mirror a scenario file key for key (every key optional,
//! so that missing ones get our own messages), and the conversions between them and the resolved
//! [`Scenario`] model.
//!
//! Tables that come in several kinds (`[[controllers]]`, `[reference]`, `[disturbance]`,
//! `[sensor]`, `[observer]`) are read as one flat table holding the keys of every kind, and then
//! checked against the keys of the kind given. This keeps serde's own error positions exact (no
//! buffering of internally tagged enums) and lets us say "`k1` is not a parameter of `smc`".
//!
//! Writing goes through the TOML serializer only (`to_toml_string`, and the value tree of
//! overrides), which leaves out a field that is `None`: no field needs `skip_serializing_if`.

use crate::error::ScenarioError;
use crate::path::KeyPath;
use crate::schema::MAX_JOINTS;
use crate::schema::{
    CnftAstaSpec, ControlLaw, ControllerKind, ControllerSpec, ExponentSpec, HostdoSpec,
    InitialSpec, JointValues, LimitsSpec, LinearSurfaceSpec, MetricsSpec, NftsmSurfaceSpec,
    NoisySensorSpec, NominalSpec, NsmSurfaceSpec, ObserverSpec, PlantModel, PlantSpec,
    ReachingSpec, Scenario, SensorSpec, Signal, SineTermSpec, SurfaceSpec, TimingSpec,
    TorqueLimitSpec, UrdfSpec,
};
use crate::text::suggest;
use serde::de::{self, SeqAccess, Visitor};
use serde::{Deserialize, Deserializer, Serialize, Serializer};
use std::collections::BTreeMap;
use std::path::PathBuf;
use tethys_plant::TwoLinkParams;
use tethys_plant::urdf::LinkHydroSpec;

/// The default number of sines in band-limited noise (the simulator has no default of its own).
pub(crate) const DEFAULT_NOISE_COMPONENTS: usize = 64;
/// Relative tolerance for "Ts is a multiple of h".
const MULTIPLE_TOLERANCE: f64 = 1e-9;

// ---------------------------------------------------------------------------------------------
// JointValues: a number or [j1, …, jN].

impl Serialize for JointValues {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        if self.is_broadcast() {
            serializer.serialize_f64(self.get(0))
        } else {
            self.as_slice().serialize(serializer)
        }
    }
}

/// Reads a number (every joint) or an array of 1 ..= `MAX_JOINTS` numbers.
struct JointValuesVisitor;

impl<'de> Visitor<'de> for JointValuesVisitor {
    type Value = JointValues;
    fn expecting(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        write!(
            f,
            "a number (every joint) or an array of one number per joint (at most {MAX_JOINTS})"
        )
    }
    fn visit_f64<E: de::Error>(self, v: f64) -> Result<JointValues, E> {
        Ok(JointValues::all(v))
    }
    #[allow(clippy::cast_precision_loss)]
    fn visit_i64<E: de::Error>(self, v: i64) -> Result<JointValues, E> {
        Ok(JointValues::all(v as f64))
    }
    #[allow(clippy::cast_precision_loss)]
    fn visit_u64<E: de::Error>(self, v: u64) -> Result<JointValues, E> {
        Ok(JointValues::all(v as f64))
    }
    fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<JointValues, A::Error> {
        let mut values = [0.0; MAX_JOINTS];
        let mut len = 0usize;
        while let Some(v) = seq.next_element::<f64>()? {
            if let Some(slot) = values.get_mut(len) {
                *slot = v;
            }
            len += 1;
        }
        if len > MAX_JOINTS {
            return Err(de::Error::custom(format!(
                "got an array of {len} values, but an arm has at most {MAX_JOINTS} joints (give \
                 one number for every joint, or one per joint)"
            )));
        }
        JointValues::from_slice(&values[..len]).ok_or_else(|| {
            de::Error::custom(
                "got an empty array; give one number for every joint, or one per joint",
            )
        })
    }
}

impl<'de> Deserialize<'de> for JointValues {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        deserializer.deserialize_any(JointValuesVisitor)
    }
}

/// `[limits] torque`: joint values or `"urdf"`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct RawTorque(pub(crate) TorqueLimitSpec);

impl Serialize for RawTorque {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        match self.0 {
            TorqueLimitSpec::Values(v) => v.serialize(serializer),
            TorqueLimitSpec::Urdf => serializer.serialize_str("urdf"),
        }
    }
}

impl<'de> Deserialize<'de> for RawTorque {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        struct V;
        impl<'de> Visitor<'de> for V {
            type Value = RawTorque;
            fn expecting(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
                f.write_str(
                    "a number (every joint), an array of one number per joint, or \"urdf\" \
                     (the URDF's effort limits)",
                )
            }
            fn visit_str<E: de::Error>(self, v: &str) -> Result<RawTorque, E> {
                if v == "urdf" {
                    Ok(RawTorque(TorqueLimitSpec::Urdf))
                } else {
                    Err(de::Error::unknown_variant(v, &["urdf"]))
                }
            }
            fn visit_f64<E: de::Error>(self, v: f64) -> Result<RawTorque, E> {
                JointValuesVisitor
                    .visit_f64(v)
                    .map(|j| RawTorque(TorqueLimitSpec::Values(j)))
            }
            fn visit_i64<E: de::Error>(self, v: i64) -> Result<RawTorque, E> {
                JointValuesVisitor
                    .visit_i64(v)
                    .map(|j| RawTorque(TorqueLimitSpec::Values(j)))
            }
            fn visit_u64<E: de::Error>(self, v: u64) -> Result<RawTorque, E> {
                JointValuesVisitor
                    .visit_u64(v)
                    .map(|j| RawTorque(TorqueLimitSpec::Values(j)))
            }
            fn visit_seq<A: SeqAccess<'de>>(self, seq: A) -> Result<RawTorque, A::Error> {
                JointValuesVisitor
                    .visit_seq(seq)
                    .map(|j| RawTorque(TorqueLimitSpec::Values(j)))
            }
        }
        deserializer.deserialize_any(V)
    }
}

// ---------------------------------------------------------------------------------------------
// The raw tables.

/// The whole file.
#[derive(Debug, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawScenario {
    pub(crate) name: Option<String>,
    pub(crate) description: Option<String>,
    pub(crate) plant: Option<RawPlant>,
    pub(crate) nominal: Option<NominalSpec>,
    pub(crate) observer: Option<RawObserver>,
    pub(crate) reference: Option<RawSignal>,
    pub(crate) disturbance: Option<RawSignal>,
    pub(crate) timing: Option<RawTiming>,
    pub(crate) initial: Option<InitialSpec>,
    pub(crate) limits: Option<RawLimits>,
    pub(crate) sensor: Option<RawSensor>,
    pub(crate) metrics: Option<MetricsSpec>,
    pub(crate) controllers: Option<Vec<RawController>>,
}

/// Lists the keys of `$self` that are present, as `&'static str`.
macro_rules! present_keys {
    ($self:ident; $($field:ident => $key:literal),* $(,)?) => {{
        let mut keys: Vec<&'static str> = Vec::new();
        $( if $self.$field.is_some() { keys.push($key); } )*
        keys
    }};
}

/// `[observer]`.
#[derive(Debug, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawObserver {
    pub(crate) kind: Option<ObserverKind>,
    pub(crate) zeta1: Option<JointValues>,
    pub(crate) zeta2: Option<JointValues>,
    pub(crate) zeta3: Option<JointValues>,
    pub(crate) zeta4: Option<JointValues>,
    pub(crate) output: Option<tethys_observers::DisturbanceOutput>,
}

/// `kind` of `[observer]`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub(crate) enum ObserverKind {
    None,
    Hostdo,
}

/// `[reference]`, `[disturbance]` and the entries of their `joints`.
#[derive(Debug, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawSignal {
    pub(crate) kind: Option<SignalKind>,
    pub(crate) value: Option<JointValues>,
    pub(crate) initial: Option<JointValues>,
    pub(crate) target: Option<JointValues>,
    pub(crate) time: Option<f64>,
    pub(crate) offset: Option<JointValues>,
    pub(crate) amplitude: Option<JointValues>,
    pub(crate) omega: Option<JointValues>,
    pub(crate) phase: Option<JointValues>,
    pub(crate) rms: Option<JointValues>,
    pub(crate) omega_cutoff: Option<f64>,
    pub(crate) components: Option<usize>,
    pub(crate) seed: Option<u64>,
    pub(crate) terms: Option<Vec<RawSineTerm>>,
    pub(crate) joints: Option<Vec<RawSignal>>,
}

/// `kind` of a signal.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub(crate) enum SignalKind {
    Paper,
    None,
    Constant,
    Step,
    Sine,
    Sines,
    Noise,
    PerJoint,
}

impl SignalKind {
    fn as_str(self) -> &'static str {
        match self {
            Self::Paper => "paper",
            Self::None => "none",
            Self::Constant => "constant",
            Self::Step => "step",
            Self::Sine => "sine",
            Self::Sines => "sines",
            Self::Noise => "noise",
            Self::PerJoint => "per-joint",
        }
    }

    fn keys(self) -> &'static [&'static str] {
        match self {
            Self::Paper | Self::None => &[],
            Self::Constant => &["value"],
            Self::Step => &["initial", "target", "time"],
            Self::Sine => &["offset", "amplitude", "omega", "phase"],
            Self::Sines => &["offset", "terms"],
            Self::Noise => &["rms", "omega_cutoff", "components", "seed"],
            Self::PerJoint => &["joints"],
        }
    }
}

/// One entry of `terms`.
#[derive(Debug, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawSineTerm {
    pub(crate) amplitude: Option<JointValues>,
    pub(crate) omega: Option<JointValues>,
    pub(crate) phase: Option<JointValues>,
}

/// `[timing]`.
#[derive(Debug, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawTiming {
    pub(crate) t_end: Option<f64>,
    pub(crate) ts: Option<f64>,
    pub(crate) substeps: Option<u64>,
    pub(crate) h: Option<f64>,
}

/// The most RK4 substeps per sample period a scenario may ask for (h = Ts/10⁶). More would take
/// hours per simulated second and give nothing RK4 at Ts/10 does not.
pub(crate) const MAX_SUBSTEPS: u32 = 1_000_000;

/// `[limits]`.
#[derive(Debug, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawLimits {
    pub(crate) torque: Option<RawTorque>,
}

/// `[plant]`: the keys of every model, checked against the model given.
#[derive(Debug, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawPlant {
    pub(crate) model: Option<PlantModel>,
    pub(crate) m1: Option<f64>,
    pub(crate) m2: Option<f64>,
    pub(crate) l1: Option<f64>,
    pub(crate) l2: Option<f64>,
    pub(crate) d1: Option<f64>,
    pub(crate) d2: Option<f64>,
    pub(crate) rho_fluid: Option<f64>,
    pub(crate) rho_arm: Option<f64>,
    pub(crate) drag_coeff: Option<f64>,
    pub(crate) g: Option<f64>,
    pub(crate) urdf: Option<PathBuf>,
    pub(crate) root_link: Option<String>,
    pub(crate) tip_link: Option<String>,
    pub(crate) locked_joints: Option<BTreeMap<String, f64>>,
    pub(crate) gravity: Option<[f64; 3]>,
    pub(crate) current: Option<[f64; 3]>,
    pub(crate) friction: Option<bool>,
    pub(crate) hydro_file: Option<PathBuf>,
    pub(crate) hydro: Option<Vec<LinkHydroSpec>>,
}

const TWO_LINK_KEYS: &[&str] = &[
    "m1",
    "m2",
    "l1",
    "l2",
    "d1",
    "d2",
    "rho_fluid",
    "rho_arm",
    "drag_coeff",
    "g",
];
const URDF_KEYS: &[&str] = &[
    "urdf",
    "root_link",
    "tip_link",
    "locked_joints",
    "gravity",
    "rho_fluid",
    "current",
    "friction",
    "hydro_file",
    "hydro",
];

impl RawPlant {
    fn present(&self) -> Vec<&'static str> {
        present_keys!(self;
            m1 => "m1", m2 => "m2", l1 => "l1", l2 => "l2", d1 => "d1", d2 => "d2",
            rho_fluid => "rho_fluid", rho_arm => "rho_arm", drag_coeff => "drag_coeff", g => "g",
            urdf => "urdf", root_link => "root_link", tip_link => "tip_link",
            locked_joints => "locked_joints", gravity => "gravity", current => "current",
            friction => "friction", hydro_file => "hydro_file", hydro => "hydro")
    }

    fn resolve(self, path: &KeyPath) -> Result<PlantSpec, ScenarioError> {
        let model = self.model.unwrap_or_default();
        let present = self.present();
        let d = PlantSpec::default();
        match model {
            PlantModel::Underwater | PlantModel::Rigid => {
                let name = if model == PlantModel::Rigid {
                    "rigid"
                } else {
                    "underwater"
                };
                if let Some(key) = present
                    .iter()
                    .find(|k| URDF_KEYS.contains(k) && !TWO_LINK_KEYS.contains(k))
                {
                    return Err(ScenarioError::UnknownKey {
                        path: path.key(key).render(),
                        reason: Some(format!(
                            "a key of a URDF arm: set `model = \"urdf\"`; a plant of model \
                             `{name}` has: {}",
                            TWO_LINK_KEYS.join(", ")
                        )),
                        line: None,
                        column: None,
                        suggestion: None,
                        expected: Vec::new(),
                    });
                }
                check_kind_keys(path, "a plant of model", name, &present, TWO_LINK_KEYS)?;
                let d = d.arm;
                Ok(PlantSpec {
                    model,
                    arm: TwoLinkParams {
                        m1: self.m1.unwrap_or(d.m1),
                        m2: self.m2.unwrap_or(d.m2),
                        l1: self.l1.unwrap_or(d.l1),
                        l2: self.l2.unwrap_or(d.l2),
                        d1: self.d1.unwrap_or(d.d1),
                        d2: self.d2.unwrap_or(d.d2),
                        rho_fluid: self.rho_fluid.unwrap_or(d.rho_fluid),
                        rho_arm: self.rho_arm.unwrap_or(d.rho_arm),
                        drag_coeff: self.drag_coeff.unwrap_or(d.drag_coeff),
                        g: self.g.unwrap_or(d.g),
                    },
                    urdf: None,
                })
            }
            PlantModel::Urdf => {
                if let Some(key) = present.iter().find(|k| !URDF_KEYS.contains(k)) {
                    return Err(ScenarioError::invalid(
                        path.key(key).render(),
                        "a parameter of the paper's two-link arm; a `model = \"urdf\"` plant \
                         takes its masses and geometry from the URDF",
                    ));
                }
                let urdf = require(self.urdf, path, "urdf", "the URDF file of the arm")?;
                let tip_link = require(
                    self.tip_link,
                    path,
                    "tip_link",
                    "the URDF link at the end of the chain (for example `tool0`)",
                )?;
                Ok(PlantSpec {
                    model,
                    arm: TwoLinkParams {
                        rho_fluid: self.rho_fluid.unwrap_or(d.arm.rho_fluid),
                        ..d.arm
                    },
                    urdf: Some(UrdfSpec {
                        urdf,
                        root_link: self.root_link,
                        tip_link,
                        locked_joints: self.locked_joints.unwrap_or_default(),
                        gravity: self.gravity.unwrap_or_else(UrdfSpec::default_gravity),
                        current: self.current.unwrap_or_else(UrdfSpec::default_current),
                        hydro: self.hydro.unwrap_or_default(),
                        hydro_file: self.hydro_file,
                        friction: self
                            .friction
                            .unwrap_or(tethys_plant::chain::FRICTION_BY_DEFAULT),
                    }),
                })
            }
        }
    }

    fn from_spec(p: &PlantSpec) -> Self {
        match &p.urdf {
            Some(u) if p.model == PlantModel::Urdf => Self {
                model: Some(PlantModel::Urdf),
                rho_fluid: Some(p.arm.rho_fluid),
                urdf: Some(absolute(&u.urdf)),
                root_link: u.root_link.clone(),
                tip_link: Some(u.tip_link.clone()),
                locked_joints: (!u.locked_joints.is_empty()).then(|| u.locked_joints.clone()),
                gravity: Some(u.gravity),
                current: Some(u.current),
                friction: Some(u.friction),
                hydro_file: u.hydro_file.as_deref().map(absolute),
                hydro: (!u.hydro.is_empty()).then(|| u.hydro.clone()),
                ..Self::default()
            },
            _ => {
                let a = &p.arm;
                Self {
                    model: Some(p.model),
                    m1: Some(a.m1),
                    m2: Some(a.m2),
                    l1: Some(a.l1),
                    l2: Some(a.l2),
                    d1: Some(a.d1),
                    d2: Some(a.d2),
                    rho_fluid: Some(a.rho_fluid),
                    rho_arm: Some(a.rho_arm),
                    drag_coeff: Some(a.drag_coeff),
                    g: Some(a.g),
                    ..Self::default()
                }
            }
        }
    }
}

/// `path` made absolute (canonical where it exists), so that a written scenario runs from
/// anywhere.
pub(crate) fn absolute(path: &std::path::Path) -> PathBuf {
    std::fs::canonicalize(path).unwrap_or_else(|_| {
        std::env::current_dir()
            .map(|d| d.join(path))
            .unwrap_or_else(|_| path.to_path_buf())
    })
}

/// `[sensor]`.
#[derive(Debug, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawSensor {
    pub(crate) kind: Option<SensorKind>,
    pub(crate) sigma_q: Option<JointValues>,
    pub(crate) sigma_qd: Option<JointValues>,
    pub(crate) seed: Option<u64>,
}

/// `kind` of `[sensor]`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub(crate) enum SensorKind {
    Perfect,
    Noisy,
}

/// One `[[controllers]]` entry.
#[derive(Debug, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawController {
    pub(crate) kind: Option<ControllerKind>,
    pub(crate) name: Option<String>,
    pub(crate) compensate: Option<bool>,
    pub(crate) torque_limit: Option<RawTorque>,
    pub(crate) k: Option<JointValues>,
    pub(crate) gamma: Option<JointValues>,
    pub(crate) eta: Option<JointValues>,
    pub(crate) k1: Option<JointValues>,
    pub(crate) k2: Option<JointValues>,
    pub(crate) omega1: Option<f64>,
    pub(crate) phi1: Option<f64>,
    pub(crate) alpha_m: Option<f64>,
    pub(crate) r0: Option<f64>,
    pub(crate) rho0: Option<f64>,
    pub(crate) kappa: Option<f64>,
    pub(crate) alpha0: Option<JointValues>,
    pub(crate) beta0: Option<JointValues>,
    pub(crate) adaptation: Option<tethys_controllers::Adaptation>,
    pub(crate) beta_placement: Option<tethys_controllers::BetaPlacement>,
    pub(crate) surface: Option<RawSurface>,
}

/// `kind` of a surface.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub(crate) enum SurfaceKind {
    Linear,
    Nsm,
    Nftsm,
}

impl SurfaceKind {
    fn as_str(self) -> &'static str {
        match self {
            Self::Linear => "linear",
            Self::Nsm => "nsm",
            Self::Nftsm => "nftsm",
        }
    }
}

/// `surface` of a controller.
#[derive(Debug, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawSurface {
    pub(crate) kind: Option<SurfaceKind>,
    pub(crate) sigma0: Option<JointValues>,
    pub(crate) sigma: Option<JointValues>,
    pub(crate) sigma1: Option<JointValues>,
    pub(crate) sigma2: Option<JointValues>,
    pub(crate) phi: Option<JointValues>,
    pub(crate) lp: Option<f64>,
    pub(crate) l: Option<u32>,
    pub(crate) p: Option<u32>,
}

// ---------------------------------------------------------------------------------------------
// Raw → resolved.

/// Rejects keys that are present but do not belong to the kind `kind_name` (at `path`).
fn check_kind_keys(
    path: &KeyPath,
    what: &str,
    kind_name: &str,
    present: &[&'static str],
    allowed: &[&'static str],
) -> Result<(), ScenarioError> {
    let Some(key) = present.iter().find(|k| !allowed.contains(k)) else {
        return Ok(());
    };
    let reason = if allowed.is_empty() {
        format!("{what} `{kind_name}` takes no parameters")
    } else {
        format!("{what} `{kind_name}` has: {}", allowed.join(", "))
    };
    Err(ScenarioError::UnknownKey {
        path: path.key(key).render(),
        reason: Some(reason),
        line: None,
        column: None,
        suggestion: suggest(key, allowed.iter().copied()).map(|s| path.key(s).render()),
        expected: Vec::new(),
    })
}

fn require<T>(value: Option<T>, path: &KeyPath, key: &str, why: &str) -> Result<T, ScenarioError> {
    value.ok_or_else(|| ScenarioError::missing(path.key(key).render(), why))
}

/// A required seed, within TOML's integers (0 ..= `i64::MAX`): a larger one could not be
/// written back into the run's `scenario.toml` nor overridden.
fn require_seed(value: Option<u64>, path: &KeyPath, why: &str) -> Result<u64, ScenarioError> {
    let seed = require(value, path, "seed", why)?;
    if i64::try_from(seed).is_err() {
        return Err(ScenarioError::invalid(
            path.key("seed").render(),
            format!(
                "got {seed}; a seed must lie in 0 ..= {} (TOML's integers are 64-bit signed)",
                i64::MAX
            ),
        ));
    }
    Ok(seed)
}

impl RawScenario {
    /// Resolves defaults and alternatives into a [`Scenario`]. Ranges are not checked here
    /// (see [`Scenario::validate`]).
    pub(crate) fn resolve(self) -> Result<Scenario, ScenarioError> {
        let root = KeyPath::root();
        let controllers = self.controllers.ok_or_else(|| {
            ScenarioError::missing(
                "controllers",
                "a scenario needs at least one `[[controllers]]` table",
            )
        })?;
        let controllers = controllers
            .into_iter()
            .enumerate()
            .map(|(i, c)| c.resolve(&root.key("controllers").index(i)))
            .collect::<Result<Vec<_>, _>>()?;
        let reference = self
            .reference
            .ok_or_else(|| {
                ScenarioError::missing(
                    "reference",
                    "the desired trajectory; for example `[reference]` with `kind = \"paper\"`",
                )
            })?
            .resolve(&root.key("reference"), Role::Reference)?;
        let disturbance = match self.disturbance {
            Some(d) => d.resolve(&root.key("disturbance"), Role::Disturbance)?,
            None => Signal::None,
        };
        let timing = self
            .timing
            .ok_or_else(|| {
                ScenarioError::missing(
                    "timing",
                    "a `[timing]` table with `t_end` and `ts` (and `substeps` or `h`)",
                )
            })?
            .resolve(&root.key("timing"))?;
        Ok(Scenario {
            name: self.name,
            description: self.description,
            plant: self.plant.unwrap_or_default().resolve(&root.key("plant"))?,
            nominal: self.nominal.unwrap_or_default(),
            observer: self
                .observer
                .unwrap_or_default()
                .resolve(&root.key("observer"))?,
            controllers,
            reference,
            disturbance,
            timing,
            initial: self.initial.unwrap_or_default(),
            limits: LimitsSpec {
                torque: self.limits.and_then(|l| l.torque).map(|t| t.0),
            },
            sensor: self
                .sensor
                .unwrap_or_default()
                .resolve(&root.key("sensor"))?,
            metrics: self.metrics.unwrap_or_default(),
        })
    }

    /// The file form of a resolved scenario: every value written out.
    pub(crate) fn from_scenario(s: &Scenario) -> Self {
        Self {
            name: s.name.clone(),
            description: s.description.clone(),
            plant: Some(RawPlant::from_spec(&s.plant)),
            nominal: Some(NominalSpec {
                urdf: s.nominal.urdf.as_deref().map(absolute),
                ..s.nominal.clone()
            }),
            observer: Some(RawObserver::from_spec(&s.observer)),
            reference: Some(RawSignal::from_signal(&s.reference)),
            disturbance: Some(RawSignal::from_signal(&s.disturbance)),
            timing: Some(RawTiming {
                t_end: Some(s.timing.t_end),
                ts: Some(s.timing.ts),
                substeps: Some(u64::from(s.timing.substeps)),
                h: None,
            }),
            initial: Some(s.initial),
            limits: Some(RawLimits {
                torque: s.limits.torque.map(RawTorque),
            }),
            sensor: Some(RawSensor::from_spec(&s.sensor)),
            metrics: Some(s.metrics),
            controllers: Some(s.controllers.iter().map(RawController::from_spec).collect()),
        }
    }
}

impl RawObserver {
    fn resolve(self, path: &KeyPath) -> Result<ObserverSpec, ScenarioError> {
        let kind = self.kind.unwrap_or(ObserverKind::Hostdo);
        let present = present_keys!(self;
            zeta1 => "zeta1", zeta2 => "zeta2", zeta3 => "zeta3", zeta4 => "zeta4",
            output => "output");
        match kind {
            ObserverKind::None => {
                check_kind_keys(path, "observer", "none", &present, &[])?;
                Ok(ObserverSpec::None)
            }
            ObserverKind::Hostdo => {
                let d = HostdoSpec::default();
                Ok(ObserverSpec::Hostdo(HostdoSpec {
                    zeta1: self.zeta1.unwrap_or(d.zeta1),
                    zeta2: self.zeta2.unwrap_or(d.zeta2),
                    zeta3: self.zeta3.unwrap_or(d.zeta3),
                    zeta4: self.zeta4.unwrap_or(d.zeta4),
                    output: self.output.unwrap_or(d.output),
                }))
            }
        }
    }

    fn from_spec(spec: &ObserverSpec) -> Self {
        match spec {
            ObserverSpec::None => Self {
                kind: Some(ObserverKind::None),
                ..Self::default()
            },
            ObserverSpec::Hostdo(h) => Self {
                kind: Some(ObserverKind::Hostdo),
                zeta1: Some(h.zeta1),
                zeta2: Some(h.zeta2),
                zeta3: Some(h.zeta3),
                zeta4: Some(h.zeta4),
                output: Some(h.output),
            },
        }
    }
}

/// What a signal is used for: it decides which kinds are allowed.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Role {
    Reference,
    Disturbance,
}

const REFERENCE_KINDS: &[&str] = &[
    "paper",
    "none",
    "constant",
    "step",
    "sine",
    "sines",
    "per-joint",
];
const DISTURBANCE_KINDS: &[&str] = &[
    "paper",
    "none",
    "constant",
    "step",
    "sine",
    "sines",
    "noise",
    "per-joint",
];

impl RawSignal {
    fn present(&self) -> Vec<&'static str> {
        present_keys!(self;
            value => "value", initial => "initial", target => "target", time => "time",
            offset => "offset", amplitude => "amplitude", omega => "omega", phase => "phase",
            rms => "rms", omega_cutoff => "omega_cutoff", components => "components",
            seed => "seed", terms => "terms", joints => "joints")
    }

    fn resolve(self, path: &KeyPath, role: Role) -> Result<Signal, ScenarioError> {
        let kinds = match role {
            Role::Reference => REFERENCE_KINDS,
            Role::Disturbance => DISTURBANCE_KINDS,
        };
        let what = match role {
            Role::Reference => "a reference",
            Role::Disturbance => "a disturbance",
        };
        let kind = self.kind.ok_or_else(|| {
            ScenarioError::missing(
                path.key("kind").render(),
                format!("the kind of signal, one of: {}", kinds.join(", ")),
            )
        })?;
        if role == Role::Reference && kind == SignalKind::Noise {
            return Err(ScenarioError::invalid(
                path.key("kind").render(),
                "a reference must be smooth: `noise` is allowed only for disturbances",
            ));
        }
        check_kind_keys(path, what, kind.as_str(), &self.present(), kind.keys())?;
        let zero = JointValues::all(0.0);
        Ok(match kind {
            SignalKind::Paper => Signal::Paper,
            SignalKind::None => Signal::None,
            SignalKind::Constant => Signal::Constant {
                value: require(self.value, path, "value", "the constant's value")?,
            },
            SignalKind::Step => Signal::Step {
                initial: self.initial.unwrap_or(zero),
                target: require(self.target, path, "target", "the value after the step")?,
                time: require(self.time, path, "time", "the step time, s")?,
            },
            SignalKind::Sine => Signal::Sine {
                offset: self.offset.unwrap_or(zero),
                amplitude: require(self.amplitude, path, "amplitude", "the sine's amplitude")?,
                omega: require(self.omega, path, "omega", "the angular frequency, rad/s")?,
                phase: self.phase.unwrap_or(zero),
            },
            SignalKind::Sines => {
                let terms = require(
                    self.terms,
                    path,
                    "terms",
                    "the list of sines, `[[...terms]]` tables with amplitude, omega and phase",
                )?;
                if terms.is_empty() {
                    return Err(ScenarioError::invalid(
                        path.key("terms").render(),
                        "needs at least one term (use `kind = \"constant\"` for a constant)",
                    ));
                }
                let terms = terms
                    .into_iter()
                    .enumerate()
                    .map(|(i, t)| {
                        let p = path.key("terms").index(i);
                        Ok(SineTermSpec {
                            amplitude: require(
                                t.amplitude,
                                &p,
                                "amplitude",
                                "the term's amplitude",
                            )?,
                            omega: require(t.omega, &p, "omega", "the angular frequency, rad/s")?,
                            phase: t.phase.unwrap_or(zero),
                        })
                    })
                    .collect::<Result<Vec<_>, ScenarioError>>()?;
                Signal::Sines {
                    offset: self.offset.unwrap_or(zero),
                    terms,
                }
            }
            SignalKind::Noise => Signal::Noise {
                rms: require(self.rms, path, "rms", "the RMS value of the noise")?,
                omega_cutoff: require(
                    self.omega_cutoff,
                    path,
                    "omega_cutoff",
                    "the cut-off angular frequency, rad/s",
                )?,
                components: self.components.unwrap_or(DEFAULT_NOISE_COMPONENTS),
                seed: require_seed(
                    self.seed,
                    path,
                    "noise needs an explicit seed so that runs are reproducible",
                )?,
            },
            SignalKind::PerJoint => {
                let joints = require(
                    self.joints,
                    path,
                    "joints",
                    "one `[[...joints]]` table per joint, each a signal",
                )?;
                if joints.is_empty() || joints.len() > MAX_JOINTS {
                    return Err(ScenarioError::invalid(
                        path.key("joints").render(),
                        format!(
                            "needs one entry per joint (1 to {MAX_JOINTS}), found {}",
                            joints.len()
                        ),
                    ));
                }
                let mut resolved = Vec::with_capacity(joints.len());
                for (i, j) in joints.into_iter().enumerate() {
                    let p = path.key("joints").index(i);
                    if j.kind == Some(SignalKind::PerJoint) {
                        return Err(ScenarioError::invalid(
                            p.key("kind").render(),
                            "a joint's signal cannot itself be `per-joint`",
                        ));
                    }
                    resolved.push(j.resolve(&p, role)?);
                }
                Signal::PerJoint(resolved)
            }
        })
    }

    fn from_signal(s: &Signal) -> Self {
        let with_kind = |kind| Self {
            kind: Some(kind),
            ..Self::default()
        };
        match s {
            Signal::Paper => with_kind(SignalKind::Paper),
            Signal::None => with_kind(SignalKind::None),
            Signal::Constant { value } => Self {
                value: Some(*value),
                ..with_kind(SignalKind::Constant)
            },
            Signal::Step {
                initial,
                target,
                time,
            } => Self {
                initial: Some(*initial),
                target: Some(*target),
                time: Some(*time),
                ..with_kind(SignalKind::Step)
            },
            Signal::Sine {
                offset,
                amplitude,
                omega,
                phase,
            } => Self {
                offset: Some(*offset),
                amplitude: Some(*amplitude),
                omega: Some(*omega),
                phase: Some(*phase),
                ..with_kind(SignalKind::Sine)
            },
            Signal::Sines { offset, terms } => Self {
                offset: Some(*offset),
                terms: Some(
                    terms
                        .iter()
                        .map(|t| RawSineTerm {
                            amplitude: Some(t.amplitude),
                            omega: Some(t.omega),
                            phase: Some(t.phase),
                        })
                        .collect(),
                ),
                ..with_kind(SignalKind::Sines)
            },
            Signal::Noise {
                rms,
                omega_cutoff,
                components,
                seed,
            } => Self {
                rms: Some(*rms),
                omega_cutoff: Some(*omega_cutoff),
                components: Some(*components),
                seed: Some(*seed),
                ..with_kind(SignalKind::Noise)
            },
            Signal::PerJoint(joints) => Self {
                joints: Some(joints.iter().map(Self::from_signal).collect()),
                ..with_kind(SignalKind::PerJoint)
            },
        }
    }
}

impl RawTiming {
    fn resolve(self, path: &KeyPath) -> Result<TimingSpec, ScenarioError> {
        let t_end = require(self.t_end, path, "t_end", "the horizon T, s")?;
        let ts = require(self.ts, path, "ts", "the controller's sample period Ts, s")?;
        let substeps = match (self.substeps, self.h) {
            (Some(_), Some(_)) => {
                return Err(ScenarioError::invalid(
                    path.key("h").render(),
                    "give either `substeps` or `h`, not both",
                ));
            }
            (Some(n), None) => match u32::try_from(n) {
                Ok(n) if n <= MAX_SUBSTEPS => n,
                _ => {
                    return Err(ScenarioError::invalid(
                        path.key("substeps").render(),
                        format!(
                            "got {n}; at most {MAX_SUBSTEPS} RK4 steps per sample period (the \
                             default, {}, is NOTES 20's h = Ts/{})",
                            TimingSpec::DEFAULT_SUBSTEPS,
                            TimingSpec::DEFAULT_SUBSTEPS
                        ),
                    ));
                }
            },
            (None, None) => TimingSpec::DEFAULT_SUBSTEPS,
            (None, Some(h)) => substeps_from_h(ts, h, &path.key("h"))?,
        };
        Ok(TimingSpec {
            t_end,
            ts,
            substeps,
        })
    }
}

/// `Ts / h` as an integer, or an error if `Ts` is not a multiple of `h`.
fn substeps_from_h(ts: f64, h: f64, path: &KeyPath) -> Result<u32, ScenarioError> {
    if !(h.is_finite() && h > 0.0) {
        return Err(ScenarioError::out_of_range(
            path.render(),
            h,
            "the RK4 step h must be positive and finite",
        ));
    }
    if !(ts.is_finite() && ts > 0.0) {
        // Reported against `ts` by validation.
        return Ok(TimingSpec::DEFAULT_SUBSTEPS);
    }
    let ratio = ts / h;
    let n = ratio.round();
    if n < 1.0 || (ratio - n).abs() > MULTIPLE_TOLERANCE * n || n > f64::from(MAX_SUBSTEPS) {
        return Err(ScenarioError::invalid(
            path.render(),
            format!(
                "got {h}; Ts = {ts} must be a whole multiple of h (Ts/h = {ratio}), so that the \
                 torque is held over whole RK4 steps"
            ),
        ));
    }
    #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)] // 1 ≤ n ≤ u32::MAX
    Ok(n as u32)
}

impl RawSensor {
    fn resolve(self, path: &KeyPath) -> Result<SensorSpec, ScenarioError> {
        let present = present_keys!(self;
            sigma_q => "sigma_q", sigma_qd => "sigma_qd", seed => "seed");
        match self.kind.unwrap_or(SensorKind::Perfect) {
            SensorKind::Perfect => {
                check_kind_keys(path, "sensor", "perfect", &present, &[])?;
                Ok(SensorSpec::Perfect)
            }
            SensorKind::Noisy => Ok(SensorSpec::Noisy(NoisySensorSpec {
                sigma_q: self.sigma_q.unwrap_or(JointValues::all(0.0)),
                sigma_qd: self.sigma_qd.unwrap_or(JointValues::all(0.0)),
                seed: require_seed(
                    self.seed,
                    path,
                    "sensor noise needs an explicit seed so that runs are reproducible",
                )?,
            })),
        }
    }

    fn from_spec(s: &SensorSpec) -> Self {
        match s {
            SensorSpec::Perfect => Self {
                kind: Some(SensorKind::Perfect),
                ..Self::default()
            },
            SensorSpec::Noisy(n) => Self {
                kind: Some(SensorKind::Noisy),
                sigma_q: Some(n.sigma_q),
                sigma_qd: Some(n.sigma_qd),
                seed: Some(n.seed),
            },
        }
    }
}

const REACHING_KEYS: &[&str] = &["k", "gamma", "eta"];
const CNFT_KEYS: &[&str] = &[
    "k1",
    "k2",
    "omega1",
    "phi1",
    "alpha_m",
    "r0",
    "rho0",
    "kappa",
    "alpha0",
    "beta0",
    "adaptation",
    "beta_placement",
];

impl RawController {
    fn present(&self) -> Vec<&'static str> {
        present_keys!(self;
            k => "k", gamma => "gamma", eta => "eta", k1 => "k1", k2 => "k2",
            omega1 => "omega1", phi1 => "phi1", alpha_m => "alpha_m", r0 => "r0",
            rho0 => "rho0", kappa => "kappa", alpha0 => "alpha0", beta0 => "beta0",
            adaptation => "adaptation", beta_placement => "beta_placement")
    }

    fn resolve(self, path: &KeyPath) -> Result<ControllerSpec, ScenarioError> {
        let kind = self.kind.ok_or_else(|| {
            ScenarioError::missing(
                path.key("kind").render(),
                "the controller family: smc, nsm, nftsm or cnft-asta",
            )
        })?;
        let allowed = match kind {
            ControllerKind::CnftAsta => CNFT_KEYS,
            _ => REACHING_KEYS,
        };
        check_kind_keys(
            path,
            "a controller of kind",
            kind.as_str(),
            &self.present(),
            allowed,
        )?;
        let surface_path = path.key("surface");
        let surface = self.surface.unwrap_or_default();
        let reaching = || {
            let d = ReachingSpec::default();
            ReachingSpec {
                k: self.k.unwrap_or(d.k),
                gamma: self.gamma.unwrap_or(d.gamma),
                eta: self.eta.unwrap_or(d.eta),
            }
        };
        let own = match kind {
            ControllerKind::Smc => Some(SurfaceKind::Linear),
            ControllerKind::Nsm => Some(SurfaceKind::Nsm),
            ControllerKind::Nftsm => Some(SurfaceKind::Nftsm),
            ControllerKind::CnftAsta => None,
        };
        if let (Some(own), Some(given)) = (own, surface.kind)
            && own != given
        {
            return Err(ScenarioError::invalid(
                surface_path.key("kind").render(),
                format!(
                    "a `{}` controller has the {} surface; the exponential reaching law on the \
                     linear, NSM or NFTSM surface is `smc`, `nsm` or `nftsm`, and `cnft-asta` \
                     takes any surface",
                    kind.as_str(),
                    own.as_str()
                ),
            ));
        }
        let law = match kind {
            ControllerKind::Smc => ControlLaw::Smc {
                reaching: reaching(),
                surface: surface.linear(&surface_path, "smc")?,
            },
            ControllerKind::Nsm => ControlLaw::Nsm {
                reaching: reaching(),
                surface: surface.nsm(&surface_path, "nsm")?,
            },
            ControllerKind::Nftsm => ControlLaw::Nftsm {
                reaching: reaching(),
                surface: surface.nftsm(&surface_path, "nftsm")?,
            },
            ControllerKind::CnftAsta => {
                let d = CnftAstaSpec::default();
                ControlLaw::CnftAsta {
                    params: CnftAstaSpec {
                        k1: self.k1.unwrap_or(d.k1),
                        k2: self.k2.unwrap_or(d.k2),
                        omega1: self.omega1.unwrap_or(d.omega1),
                        phi1: self.phi1.unwrap_or(d.phi1),
                        alpha_m: self.alpha_m.unwrap_or(d.alpha_m),
                        r0: self.r0.unwrap_or(d.r0),
                        rho0: self.rho0.unwrap_or(d.rho0),
                        kappa: self.kappa.unwrap_or(d.kappa),
                        alpha0: self.alpha0.unwrap_or(d.alpha0),
                        beta0: self.beta0.unwrap_or(d.beta0),
                        adaptation: self.adaptation.unwrap_or(d.adaptation),
                        beta_placement: self.beta_placement.unwrap_or(d.beta_placement),
                    },
                    surface: match surface.kind.unwrap_or(SurfaceKind::Nftsm) {
                        SurfaceKind::Linear => {
                            SurfaceSpec::Linear(surface.linear(&surface_path, "linear")?)
                        }
                        SurfaceKind::Nsm => SurfaceSpec::Nsm(surface.nsm(&surface_path, "nsm")?),
                        SurfaceKind::Nftsm => {
                            SurfaceSpec::Nftsm(surface.nftsm(&surface_path, "cnft-asta")?)
                        }
                    },
                }
            }
        };
        Ok(ControllerSpec {
            name: self.name.unwrap_or_else(|| kind.as_str().to_owned()),
            compensate: self
                .compensate
                .unwrap_or_else(|| kind.compensates_by_default()),
            torque_limit: self.torque_limit.map(|t| t.0),
            law,
        })
    }

    fn from_spec(c: &ControllerSpec) -> Self {
        let mut raw = Self {
            kind: Some(c.kind()),
            name: Some(c.name.clone()),
            compensate: Some(c.compensate),
            torque_limit: c.torque_limit.map(RawTorque),
            ..Self::default()
        };
        let reaching = |raw: &mut Self, r: &ReachingSpec| {
            raw.k = Some(r.k);
            raw.gamma = Some(r.gamma);
            raw.eta = Some(r.eta);
        };
        let mut surface = RawSurface::default();
        match &c.law {
            ControlLaw::Smc {
                reaching: r,
                surface: s,
            } => {
                reaching(&mut raw, r);
                surface.sigma0 = Some(s.sigma0);
            }
            ControlLaw::Nsm {
                reaching: r,
                surface: s,
            } => {
                reaching(&mut raw, r);
                surface.sigma = Some(s.sigma);
                surface.set_exponent(s.exponent);
            }
            ControlLaw::Nftsm {
                reaching: r,
                surface: s,
            } => {
                reaching(&mut raw, r);
                surface.set_nftsm(s);
            }
            ControlLaw::CnftAsta {
                params: p,
                surface: s,
            } => {
                raw.k1 = Some(p.k1);
                raw.k2 = Some(p.k2);
                raw.omega1 = Some(p.omega1);
                raw.phi1 = Some(p.phi1);
                raw.alpha_m = Some(p.alpha_m);
                raw.r0 = Some(p.r0);
                raw.rho0 = Some(p.rho0);
                raw.kappa = Some(p.kappa);
                raw.alpha0 = Some(p.alpha0);
                raw.beta0 = Some(p.beta0);
                raw.adaptation = Some(p.adaptation);
                raw.beta_placement = Some(p.beta_placement);
                match s {
                    SurfaceSpec::Linear(l) => {
                        surface.kind = Some(SurfaceKind::Linear);
                        surface.sigma0 = Some(l.sigma0);
                    }
                    SurfaceSpec::Nsm(n) => {
                        surface.kind = Some(SurfaceKind::Nsm);
                        surface.sigma = Some(n.sigma);
                        surface.set_exponent(n.exponent);
                    }
                    SurfaceSpec::Nftsm(f) => surface.set_nftsm(f),
                }
            }
        }
        raw.surface = Some(surface);
        raw
    }
}

impl RawSurface {
    fn present(&self) -> Vec<&'static str> {
        present_keys!(self;
            sigma0 => "sigma0", sigma => "sigma", sigma1 => "sigma1", sigma2 => "sigma2",
            phi => "phi", lp => "lp", l => "l", p => "p")
    }

    fn exponent(&self, path: &KeyPath) -> Result<ExponentSpec, ScenarioError> {
        match (self.lp, self.l, self.p) {
            (None, None, None) => Ok(ExponentSpec::default()),
            (Some(r), None, None) => Ok(ExponentSpec::Ratio(r)),
            (None, Some(l), Some(p)) => Ok(ExponentSpec::Odd { l, p }),
            (Some(_), _, _) => Err(ScenarioError::invalid(
                path.key("lp").render(),
                "give the exponent either as `lp` or as `l` and `p`, not both",
            )),
            (None, Some(_), None) => Err(ScenarioError::missing(
                path.key("p").render(),
                "`l` needs its denominator `p` (or give the ratio as `lp`)",
            )),
            (None, None, Some(_)) => Err(ScenarioError::missing(
                path.key("l").render(),
                "`p` needs its numerator `l` (or give the ratio as `lp`)",
            )),
        }
    }

    fn linear(&self, path: &KeyPath, kind: &str) -> Result<LinearSurfaceSpec, ScenarioError> {
        check_kind_keys(path, "the surface of", kind, &self.present(), &["sigma0"])?;
        Ok(LinearSurfaceSpec {
            sigma0: self.sigma0.unwrap_or(LinearSurfaceSpec::default().sigma0),
        })
    }

    fn nsm(&self, path: &KeyPath, kind: &str) -> Result<NsmSurfaceSpec, ScenarioError> {
        check_kind_keys(
            path,
            "the surface of",
            kind,
            &self.present(),
            &["sigma", "lp", "l", "p"],
        )?;
        Ok(NsmSurfaceSpec {
            sigma: self.sigma.unwrap_or(NsmSurfaceSpec::default().sigma),
            exponent: self.exponent(path)?,
        })
    }

    fn nftsm(&self, path: &KeyPath, kind: &str) -> Result<NftsmSurfaceSpec, ScenarioError> {
        check_kind_keys(
            path,
            "the surface of",
            kind,
            &self.present(),
            &["sigma1", "sigma2", "phi", "lp", "l", "p"],
        )?;
        let d = NftsmSurfaceSpec::default();
        Ok(NftsmSurfaceSpec {
            sigma1: self.sigma1.unwrap_or(d.sigma1),
            sigma2: self.sigma2.unwrap_or(d.sigma2),
            phi: self.phi.unwrap_or(d.phi),
            exponent: self.exponent(path)?,
        })
    }

    fn set_exponent(&mut self, e: ExponentSpec) {
        match e {
            ExponentSpec::Odd { l, p } => {
                self.l = Some(l);
                self.p = Some(p);
            }
            ExponentSpec::Ratio(r) => self.lp = Some(r),
        }
    }

    fn set_nftsm(&mut self, s: &NftsmSurfaceSpec) {
        self.sigma1 = Some(s.sigma1);
        self.sigma2 = Some(s.sigma2);
        self.phi = Some(s.phi);
        self.set_exponent(s.exponent);
    }
}

/// Keys that are alternatives to each other in one table: setting one by an override removes
/// the others (`h` replaces `substeps`, `lp` replaces `l` and `p`).
pub(crate) const ALTERNATIVES: &[(&str, &[&str])] = &[
    ("h", &["substeps"]),
    ("substeps", &["h"]),
    ("lp", &["l", "p"]),
    ("l", &["lp"]),
    ("p", &["lp"]),
];
