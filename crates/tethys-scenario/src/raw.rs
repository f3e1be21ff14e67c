//! The file layer: serde structures that mirror a scenario file key for key (every key optional,
//! so that missing ones get our own messages), and the conversions between them and the resolved
//! [`Scenario`] model.
//!
//! Tables that come in several kinds are read in one of two ways. A controller (with its
//! `surface`) and the observer are read whole ([`Entry`]): the keys every kind has are taken
//! out, and the rest is read into the kind's own parameters, the schema's `…Spec` structs
//! (`deny_unknown_fields`, Table 1 for a missing key), so that those structs are the one list of
//! their keys. Their serde errors carry no position; the key path they name finds it in the
//! file. `[plant]`, `[reference]`, `[disturbance]` and `[sensor]`, whose required keys have
//! messages of their own, are read as one flat table holding the keys of every kind, and then
//! checked against the keys of the kind given. Either way an unknown key is reported as
//! "`k1` is not a parameter of `smc`", with the kind's keys.
//!
//! Writing goes through the TOML serializer only (`to_toml_string`, and the value tree of
//! overrides), which leaves out a field that is `None`: no field needs `skip_serializing_if`.

use crate::error::ScenarioError;
use crate::path::{KeyPath, Segment};
use crate::schema::MAX_JOINTS;
use crate::schema::{
    CnftAstaSpec, ControlLaw, ControllerKind, ControllerSpec, ExponentSpec, HostdoSpec,
    InitialSpec, JointValues, LimitsSpec, MetricsSpec, NftsmSurfaceSpec, NoisySensorSpec,
    NominalSpec, NsmSurfaceSpec, ObserverSpec, PlantModel, PlantSpec, ReachingSpec, Scenario,
    SensorSpec, Signal, SineTermSpec, SurfaceSpec, TimingSpec, TorqueLimitSpec, UrdfSpec,
};
use crate::text::suggest;
use serde::de::DeserializeOwned;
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
    pub(crate) observer: Option<Entry<ObserverSpec>>,
    pub(crate) reference: Option<RawSignal>,
    pub(crate) disturbance: Option<RawSignal>,
    pub(crate) timing: Option<RawTiming>,
    pub(crate) initial: Option<InitialSpec>,
    pub(crate) limits: Option<RawLimits>,
    pub(crate) sensor: Option<RawSensor>,
    pub(crate) metrics: Option<MetricsSpec>,
    pub(crate) controllers: Option<Vec<Entry<ControllerSpec>>>,
}

/// Lists the keys of `$self` that are present, as `&'static str`.
macro_rules! present_keys {
    ($self:ident; $($field:ident => $key:literal),* $(,)?) => {{
        let mut keys: Vec<&'static str> = Vec::new();
        $( if $self.$field.is_some() { keys.push($key); } )*
        keys
    }};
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
    Err(ScenarioError::UnknownKey {
        path: path.key(key).render(),
        reason: Some(kind_has(what, kind_name, allowed)),
        line: None,
        column: None,
        suggestion: suggest(key, allowed.iter().copied()).map(|s| path.key(s).render()),
        expected: Vec::new(),
    })
}

/// "a controller of kind `smc` has: k, gamma, eta", or "… takes no parameters": why a key is
/// not one of the kind's.
fn kind_has(what: &str, kind: &str, keys: &[impl AsRef<str>]) -> String {
    if keys.is_empty() {
        format!("{what} `{kind}` takes no parameters")
    } else {
        let keys: Vec<&str> = keys.iter().map(AsRef::as_ref).collect();
        format!("{what} `{kind}` has: {}", keys.join(", "))
    }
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
        // The tables read whole first: their unknown keys before any missing table.
        let observer = observer(
            self.observer.map(Entry::read).unwrap_or_default(),
            &root.key("observer"),
        )?;
        let controllers = self.controllers.ok_or_else(|| {
            ScenarioError::missing(
                "controllers",
                "a scenario needs at least one `[[controllers]]` table",
            )
        })?;
        let controllers = controllers
            .into_iter()
            .enumerate()
            .map(|(i, c)| controller(c.read(), &root.key("controllers").index(i)))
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
            observer,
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
            observer: Some(Entry::Written(s.observer)),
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
            controllers: Some(s.controllers.iter().cloned().map(Entry::Written).collect()),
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

/// Keys that are alternatives to each other in one table: setting one by an override removes
/// the others (`h` replaces `substeps`, `lp` replaces `l` and `p`).
pub(crate) const ALTERNATIVES: &[(&str, &[&str])] = &[
    ("h", &["substeps"]),
    ("substeps", &["h"]),
    ("lp", &["l", "p"]),
    ("l", &["lp"]),
    ("p", &["lp"]),
];

// ---------------------------------------------------------------------------------------------
// Tables read whole: a controller, its surface and the observer. Their keys depend on their
// kind, so the table is read as it is, the keys every kind has are taken out, and the rest is
// read into the kind's own parameters (`deny_unknown_fields`, Table 1 where a key is missing).

/// A table whose keys depend on its kind: read as a whole table (checked when it is resolved),
/// or written from the resolved value.
#[derive(Debug)]
pub(crate) enum Entry<T> {
    /// As read from a file or a value tree.
    Read(toml::Table),
    /// The resolved value, to be written.
    Written(T),
}

impl<T> Entry<T> {
    /// The table read (empty for a written value, which is never resolved again).
    fn read(self) -> toml::Table {
        match self {
            Self::Read(t) => t,
            Self::Written(_) => toml::Table::new(),
        }
    }
}

impl<'de, T> Deserialize<'de> for Entry<T> {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        toml::Table::deserialize(deserializer).map(Self::Read)
    }
}

impl Serialize for Entry<ControllerSpec> {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        match self {
            Self::Read(t) => t.serialize(serializer),
            Self::Written(c) => ControllerOut::of(c).serialize(serializer),
        }
    }
}

impl Serialize for Entry<ObserverSpec> {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        #[derive(Serialize)]
        struct Out<'a> {
            kind: ObserverKind,
            #[serde(flatten)]
            gains: Option<&'a HostdoSpec>,
        }
        match self {
            Self::Read(t) => t.serialize(serializer),
            Self::Written(ObserverSpec::None) => Out {
                kind: ObserverKind::None,
                gains: None,
            }
            .serialize(serializer),
            Self::Written(ObserverSpec::Hostdo(h)) => Out {
                kind: ObserverKind::Hostdo,
                gains: Some(h),
            }
            .serialize(serializer),
        }
    }
}

/// A controller as the file writes it: the law's and the surface's keys in their structs' order.
#[derive(Serialize)]
struct ControllerOut<'a> {
    kind: ControllerKind,
    name: &'a str,
    compensate: bool,
    // Left out when `None`, as the TOML serializer does, so that JSON reads back too.
    #[serde(skip_serializing_if = "Option::is_none")]
    torque_limit: Option<RawTorque>,
    #[serde(flatten)]
    law: LawOut<'a>,
    surface: SurfaceOut,
}

#[derive(Serialize)]
#[serde(untagged)]
enum LawOut<'a> {
    Reaching(&'a ReachingSpec),
    CnftAsta(&'a CnftAstaSpec),
}

/// A surface as the file writes it; its `kind` only where the controller's kind does not say it.
#[derive(Serialize)]
struct SurfaceOut {
    #[serde(skip_serializing_if = "Option::is_none")]
    kind: Option<SurfaceKind>,
    #[serde(flatten)]
    params: SurfaceSpec,
}

impl<'a> ControllerOut<'a> {
    fn of(c: &'a ControllerSpec) -> Self {
        // The surface's kind where the controller's does not say it: CNFT-ASTA's other than NFTSM.
        let (law, kind, params) = match &c.law {
            ControlLaw::Smc { reaching, surface } => (
                LawOut::Reaching(reaching),
                None,
                SurfaceSpec::Linear(*surface),
            ),
            ControlLaw::Nsm { reaching, surface } => {
                (LawOut::Reaching(reaching), None, SurfaceSpec::Nsm(*surface))
            }
            ControlLaw::Nftsm { reaching, surface } => (
                LawOut::Reaching(reaching),
                None,
                SurfaceSpec::Nftsm(*surface),
            ),
            ControlLaw::CnftAsta { params, surface } => {
                let kind = match surface {
                    SurfaceSpec::Linear(_) => Some(SurfaceKind::Linear),
                    SurfaceSpec::Nsm(_) => Some(SurfaceKind::Nsm),
                    SurfaceSpec::Nftsm(_) => None,
                };
                (LawOut::CnftAsta(params), kind, *surface)
            }
        };
        Self {
            kind: c.kind(),
            name: &c.name,
            compensate: c.compensate,
            torque_limit: c.torque_limit.map(RawTorque),
            law,
            surface: SurfaceOut { kind, params },
        }
    }
}

/// `l` and `p`, or `lp`, as keys of the surface's table.
impl Serialize for ExponentSpec {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        use serde::ser::SerializeMap;
        let mut map = serializer.serialize_map(None)?;
        match *self {
            Self::Odd { l, p } => {
                map.serialize_entry("l", &l)?;
                map.serialize_entry("p", &p)?;
            }
            Self::Ratio(r) => map.serialize_entry("lp", &r)?,
        }
        map.end()
    }
}

/// Reads a `T` from `value`, the value at `path`, with serde's error at the key it names.
fn read<T: DeserializeOwned>(value: toml::Value, path: &KeyPath) -> Result<T, ScenarioError> {
    T::deserialize(value.clone()).map_err(|e| {
        // The value deserializer names the key below `path` in a last line "in `a.b`".
        let text = e.to_string();
        let below = text
            .lines()
            .find_map(|l| l.strip_prefix("in `")?.strip_suffix('`'))
            .and_then(|p| KeyPath::parse(p).ok())
            .unwrap_or_default();
        // A wrong type in an array of numbers: name its first entry that is not a number.
        let mut at_value = Some(&value);
        for segment in &below.0 {
            at_value = match (segment, at_value) {
                (Segment::Key(k), Some(toml::Value::Table(t))) => t.get(k),
                (Segment::Index(i), Some(toml::Value::Array(a))) => a.get(*i),
                _ => None,
            };
        }
        let mut at = path.clone();
        at.0.extend(below.0);
        if e.message().starts_with("invalid type")
            && !e.message().starts_with("invalid type: sequence")
            && e.message().ends_with("expected f64")
            && let Some(toml::Value::Array(a)) = at_value
            && let Some(i) = a.iter().position(|v| !(v.is_float() || v.is_integer()))
        {
            at = at.index(i);
        }
        crate::parse::classify(at, e.message(), None)
    })
}

/// Takes `key` out of the table at `path` and reads it.
fn take<T: DeserializeOwned>(
    table: &mut toml::Table,
    key: &str,
    path: &KeyPath,
) -> Result<Option<T>, ScenarioError> {
    table
        .remove(key)
        .map(|v| read(v, &path.key(key)))
        .transpose()
}

/// Takes the `kind` out of the table at `path`: a string, and one of `T`'s names.
fn take_kind<T: DeserializeOwned>(
    table: &mut toml::Table,
    path: &KeyPath,
) -> Result<Option<T>, ScenarioError> {
    let name: Option<String> = take(table, "kind", path)?;
    name.map(|n| read(toml::Value::String(n), &path.key("kind")))
        .transpose()
}

/// Reads the parameters of kind `kind` from `rest`, the table at `path` without the keys every
/// kind has (`common`). An unknown key is refused with the kind's keys (serde's, and `own`:
/// those taken out before) and the nearest of them or of the common ones.
fn kind_params<T: DeserializeOwned>(
    rest: toml::Table,
    path: &KeyPath,
    (what, kind): (&str, &str),
    own: &[&str],
    common: &[&str],
) -> Result<T, ScenarioError> {
    read(toml::Value::Table(rest), path).map_err(|e| match e {
        ScenarioError::UnknownKey {
            path: key_path,
            line,
            column,
            expected,
            ..
        } => {
            let mut expected: Vec<String> = expected;
            expected.extend(own.iter().map(|k| (*k).to_owned()));
            let reason = kind_has(what, kind, &expected);
            expected.extend(common.iter().map(|k| (*k).to_owned()));
            let table = format!("{}.", path.render());
            let key = key_path.strip_prefix(&table).unwrap_or(&key_path);
            let suggestion =
                suggest(key, expected.iter().map(String::as_str)).map(|s| path.key(s).render());
            ScenarioError::UnknownKey {
                path: key_path,
                reason: Some(reason),
                line,
                column,
                suggestion,
                expected,
            }
        }
        other => other,
    })
}

/// A kind without parameters.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct NoParameters {}

/// `[observer]`: `kind` (HOSTDO by default) and the HOSTDO's gains.
fn observer(mut table: toml::Table, path: &KeyPath) -> Result<ObserverSpec, ScenarioError> {
    let kind = take_kind(&mut table, path)?.unwrap_or(ObserverKind::Hostdo);
    let common = ["kind"];
    Ok(match kind {
        ObserverKind::None => {
            kind_params::<NoParameters>(table, path, ("observer", "none"), &[], &common)?;
            ObserverSpec::None
        }
        ObserverKind::Hostdo => ObserverSpec::Hostdo(kind_params(
            table,
            path,
            ("observer", "hostdo"),
            &[],
            &common,
        )?),
    })
}

/// The keys of a controller of any kind.
const CONTROLLER_KEYS: [&str; 5] = ["kind", "name", "compensate", "torque_limit", "surface"];

/// One `[[controllers]]` entry.
fn controller(mut table: toml::Table, path: &KeyPath) -> Result<ControllerSpec, ScenarioError> {
    let Some(kind) = take_kind::<ControllerKind>(&mut table, path)? else {
        // Without a kind, a key that no kind has is the likelier mistake (`knd`, say).
        return Err(
            unknown_to_every_controller(&table, path).unwrap_or_else(|| {
                ScenarioError::missing(
                    path.key("kind").render(),
                    "the controller family: smc, nsm, nftsm or cnft-asta",
                )
            }),
        );
    };
    let name: Option<String> = take(&mut table, "name", path)?;
    let compensate: Option<bool> = take(&mut table, "compensate", path)?;
    let torque_limit: Option<RawTorque> = take(&mut table, "torque_limit", path)?;
    let surface_table: toml::Table = take(&mut table, "surface", path)?.unwrap_or_default();
    let what = ("a controller of kind", kind.as_str());
    // The law's keys first, then the surface's.
    let cnft = if kind == ControllerKind::CnftAsta {
        Ok(kind_params::<CnftAstaSpec>(
            table,
            path,
            what,
            &[],
            &CONTROLLER_KEYS,
        )?)
    } else {
        Err(kind_params::<ReachingSpec>(
            table,
            path,
            what,
            &[],
            &CONTROLLER_KEYS,
        )?)
    };
    let law = match (cnft, surface(surface_table, &path.key("surface"), kind)?) {
        (Ok(params), surface) => ControlLaw::CnftAsta { params, surface },
        (Err(reaching), SurfaceSpec::Linear(surface)) => ControlLaw::Smc { reaching, surface },
        (Err(reaching), SurfaceSpec::Nsm(surface)) => ControlLaw::Nsm { reaching, surface },
        (Err(reaching), SurfaceSpec::Nftsm(surface)) => ControlLaw::Nftsm { reaching, surface },
    };
    Ok(ControllerSpec {
        name: name.unwrap_or_else(|| kind.as_str().to_owned()),
        compensate: compensate.unwrap_or_else(|| kind.compensates_by_default()),
        torque_limit: torque_limit.map(|t| t.0),
        law,
    })
}

/// The first key of the controller table at `path` that no kind of controller has, as an
/// unknown key with the keys of every kind.
fn unknown_to_every_controller(table: &toml::Table, path: &KeyPath) -> Option<ScenarioError> {
    // The keys of every kind when `key` is none of them: the lists their parameters refuse it with.
    let unknown = |key: &str| {
        let probe = || {
            let one = toml::Table::from_iter([(key.to_owned(), toml::Value::Boolean(true))]);
            toml::Value::Table(one)
        };
        let mut expected: Vec<String> = CONTROLLER_KEYS.iter().map(|k| (*k).to_owned()).collect();
        for e in [
            read::<ReachingSpec>(probe(), path).err(),
            read::<CnftAstaSpec>(probe(), path).err(),
        ] {
            let Some(ScenarioError::UnknownKey { expected: keys, .. }) = e else {
                return None;
            };
            expected.extend(keys);
        }
        Some(expected)
    };
    let (key, expected) = table
        .keys()
        .filter(|k| !CONTROLLER_KEYS.contains(&k.as_str()))
        .find_map(|k| Some((k, unknown(k)?)))?;
    let suggestion =
        suggest(key, expected.iter().map(String::as_str)).map(|s| path.key(s).render());
    Some(ScenarioError::UnknownKey {
        path: path.key(key).render(),
        reason: None,
        line: None,
        column: None,
        suggestion,
        expected,
    })
}

/// The `surface` table at `path` of a controller of kind `controller`: the baselines' own surface
/// (linear, NSM, NFTSM), or any for CNFT-ASTA (NFTSM by default).
fn surface(
    mut table: toml::Table,
    path: &KeyPath,
    controller: ControllerKind,
) -> Result<SurfaceSpec, ScenarioError> {
    let given: Option<SurfaceKind> = take_kind(&mut table, path)?;
    let own = match controller {
        ControllerKind::Smc => Some(SurfaceKind::Linear),
        ControllerKind::Nsm => Some(SurfaceKind::Nsm),
        ControllerKind::Nftsm => Some(SurfaceKind::Nftsm),
        ControllerKind::CnftAsta => None,
    };
    if let (Some(own), Some(given)) = (own, given)
        && own != given
    {
        return Err(ScenarioError::invalid(
            path.key("kind").render(),
            format!(
                "a `{}` controller has the {} surface; the exponential reaching law on the \
                 linear, NSM or NFTSM surface is `smc`, `nsm` or `nftsm`, and `cnft-asta` \
                 takes any surface",
                controller.as_str(),
                own.as_str()
            ),
        ));
    }
    let kind = own.or(given).unwrap_or(SurfaceKind::Nftsm);
    let name = match (controller, kind) {
        (ControllerKind::CnftAsta, SurfaceKind::Nftsm) => "cnft-asta",
        (ControllerKind::CnftAsta, k) => k.as_str(),
        (c, _) => c.as_str(),
    };
    let what = ("the surface of", name);
    Ok(match kind {
        SurfaceKind::Linear => SurfaceSpec::Linear(kind_params(table, path, what, &[], &["kind"])?),
        SurfaceKind::Nsm => {
            SurfaceSpec::Nsm(terminal(table, path, what, |s: &mut NsmSurfaceSpec, e| {
                s.exponent = e;
            })?)
        }
        SurfaceKind::Nftsm => SurfaceSpec::Nftsm(terminal(
            table,
            path,
            what,
            |s: &mut NftsmSurfaceSpec, e| {
                s.exponent = e;
            },
        )?),
    })
}

/// A terminal surface (NSM or NFTSM) in the table at `path`: its parameters and its exponent,
/// which `set` puts in place.
fn terminal<T: DeserializeOwned>(
    mut table: toml::Table,
    path: &KeyPath,
    what: (&str, &str),
    set: impl FnOnce(&mut T, ExponentSpec),
) -> Result<T, ScenarioError> {
    let exponent = exponent(&mut table, path)?;
    let mut s: T = kind_params(table, path, what, &["lp", "l", "p"], &["kind"])?;
    set(&mut s, exponent);
    Ok(s)
}

/// The exponent of a terminal surface: `lp`, or `l` and `p`, taken out of its table.
fn exponent(table: &mut toml::Table, path: &KeyPath) -> Result<ExponentSpec, ScenarioError> {
    let lp: Option<f64> = take(table, "lp", path)?;
    let l: Option<u32> = take(table, "l", path)?;
    let p: Option<u32> = take(table, "p", path)?;
    match (lp, l, p) {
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
