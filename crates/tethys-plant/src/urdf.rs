//! The URDF loader (feature `urdf`, std only): a robot description and a chain of it, from a root
//! link to a tip link, as a [`SerialChain`].
//!
//! [`Urdf::parse`] reads the XML (with `roxmltree`) into links and joints and checks that they
//! form one tree; [`Urdf::chain`] picks the chain from a root link to a tip link and turns it into
//! a [`ChainDescription`], whose length is known at run time; [`ChainDescription::build`] makes
//! the `SerialChain<N>` once the caller has chosen `N`.
//!
//! # What is read
//!
//! - `<link>`: its `<inertial>` (`<origin xyz rpy>` places the centre of mass and rotates the
//!   inertia tensor, `<mass value>`, `<inertia ixx ixy ixz iyy iyz izz>`, all required). A link
//!   without `<inertial>` is a massless frame (`world`, `tool0`); a point mass (zero inertia
//!   tensor) is valid. `<visual>` and `<collision>` (and their `package://` meshes) are ignored.
//! - `<joint>`: `type` (`revolute`, `continuous`, `prismatic`, `fixed`), `<parent link>`,
//!   `<child link>`, `<origin xyz rpy>` (URDF's convention, [`Placement::from_xyz_rpy`]),
//!   `<axis xyz>` (default `1 0 0`, normalised), `<limit effort velocity lower upper>` (each
//!   optional, kept in [`JointLimits`]; a `continuous` joint has no position limits) and
//!   `<dynamics damping friction>` (into [`JointFriction`], applied only after
//!   [`SerialChain::with_friction`]`(true)`). `floating` and `planar` joints, and `<mimic>`
//!   joints that are not locked, are rejected where the chain needs them (a locked `mimic`
//!   joint is fixed like any other).
//! - Everything else (`<material>`, `<gazebo>`, `<transmission>`, …) is ignored.
//!
//! xacro is not supported: expand it first, `xacro model.urdf.xacro > model.urdf`.
//!
//! # How a chain is made
//!
//! The path from the root link to the tip link must hold exactly `N` movable joints (revolute,
//! continuous or prismatic, and not locked). Then:
//! - the links before the first movable joint are the fixed base: their inertia and
//!   hydrodynamics are ignored, their placements compose into the first movable joint's
//!   placement, and whatever hangs off them is ignored too, movable joints included (another
//!   arm of the robot: it does not move this chain);
//! - each movable joint moves one chain link: its child link with everything attached to it by
//!   fixed joints (the following links of the path up to the next movable joint, side branches,
//!   and below the tip everything), merged with [`RigidInertia::transformed`] and
//!   [`RigidInertia::merged`]. A movable joint on such a branch is an error
//!   ([`Error::UrdfBranch`]) unless it is locked;
//! - a locked joint ([`ChainOptions::locked_joints`], a gripper's jaws) counts as fixed, with the
//!   placement `origin ∘ motion(q_lock)`;
//! - the root link's frame is the world frame of the chain.
//!
//! Mass factors ([`ChainOptions::mass_factor`], [`ChainOptions::link_mass_factors`]) scale a
//! link's mass and inertia tensor before the links are merged; they do not scale the
//! hydrodynamics.
//!
//! # Hydrodynamics
//!
//! URDF cannot carry them, so they live beside it in a TOML file, per URDF link name
//! ([`HydroDescription`]):
//!
//! ```toml
//! [[hydro]]
//! link = "link_2"                         # a URDF link name
//! volume = 0.0008                         # m³, optional (default: its cylinders' volume)
//! center_of_buoyancy = [0.0, 0.0, 0.05]   # link frame, optional (default: their centroid)
//! [[hydro.cylinders]]
//! origin = [0.0, 0.0, 0.0]
//! axis = [0.0, 0.0, 1.0]
//! length = 0.15
//! diameter = 0.04
//! drag_coeff = 1.0
//! added_mass_coeff = 1.0                  # optional, default 1
//! axial_added_mass = 0.0                  # optional, default 0 (kg)
//! ```
//!
//! The hydrodynamics of a link merged into its parent move with it (the cylinders' origins and
//! axes are transformed, the volumes added, the centres of buoyancy volume-weighted). An entry for
//! a link of the fixed base is accepted and has no effect.
//!
//! # Example
//!
//! ```
//! use tethys_core::Vector;
//! use tethys_plant::Dynamics;
//! use tethys_plant::chain::Environment;
//! use tethys_plant::urdf::{ChainOptions, HydroDescription, Urdf};
//!
//! let urdf = Urdf::parse(
//!     r#"<robot name="pendulum">
//!          <link name="world"/>
//!          <joint name="shoulder" type="revolute">
//!            <parent link="world"/> <child link="arm"/>
//!            <axis xyz="0 0 1"/>
//!            <limit effort="50" velocity="2" lower="-1.5" upper="1.5"/>
//!            <dynamics damping="0.1"/>
//!          </joint>
//!          <link name="arm">
//!            <inertial>
//!              <origin xyz="0.5 0 0"/>
//!              <mass value="2"/>
//!              <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/>
//!            </inertial>
//!          </link>
//!          <joint name="flange" type="fixed">
//!            <parent link="arm"/> <child link="tool0"/>
//!            <origin xyz="1 0 0"/>
//!          </joint>
//!          <link name="tool0"/>
//!        </robot>"#,
//! )?;
//! let hydro = HydroDescription::from_toml_str(
//!     r#"
//!     [[hydro]]
//!     link = "arm"
//!     [[hydro.cylinders]]
//!     origin = [0.0, 0.0, 0.0]
//!     axis = [1.0, 0.0, 0.0]
//!     length = 1.0
//!     diameter = 0.05
//!     drag_coeff = 1.0
//!     "#,
//! )?;
//! let description = urdf.chain(&ChainOptions { hydro, ..ChainOptions::new("tool0") })?;
//! assert_eq!(description.joint_names, ["shoulder"]);
//! assert_eq!(description.limits[0].effort, Some(50.0));
//!
//! let chain = description.build::<1>(Environment::water(1000.0))?;
//! let q = Vector::<1>::new(0.0);
//! // The point mass and the cylinder's strip-theory added mass ρ π (D/2)² L · L²/3.
//! let added = 1000.0 * core::f64::consts::PI * 0.025 * 0.025 / 3.0;
//! assert!((chain.mass_matrix(&q)[0] - (2.0 * 0.25 + added)).abs() < 1e-12);
//! # Ok::<(), tethys_plant::Error>(())
//! ```

use crate::Error;
use crate::SerialChain;
use crate::chain::{
    ChainLink, Cylinder, Environment, Joint, JointFriction, JointKind, LinkHydrodynamics,
    MAX_CYLINDERS_PER_LINK, Mat3, Placement, RigidInertia, Vec3,
};
use std::collections::BTreeMap;
use std::path::Path;

/// A parsed URDF: its links and joints, checked to form one tree.
#[derive(Clone, Debug, PartialEq)]
pub struct Urdf {
    name: String,
    links: Vec<UrdfLink>,
    joints: Vec<UrdfJoint>,
    link_index: BTreeMap<String, usize>,
    joint_index: BTreeMap<String, usize>,
    /// The joint whose child each link is (`None` for the root).
    parent_joint: Vec<Option<usize>>,
    /// The joints whose parent each link is, in document order.
    child_joints: Vec<Vec<usize>>,
    root: usize,
}

#[derive(Clone, Debug, PartialEq)]
struct UrdfLink {
    name: String,
    /// In the link frame (the `<inertial><origin>` applied).
    inertia: RigidInertia,
}

#[derive(Clone, Debug, PartialEq)]
enum UrdfJointType {
    Movable {
        kind: JointKind,
        continuous: bool,
    },
    Fixed,
    /// `floating`, `planar` or an unknown type, as written.
    Unsupported(String),
}

#[derive(Clone, Debug, PartialEq)]
struct UrdfJoint {
    name: String,
    kind: UrdfJointType,
    mimic: bool,
    parent: usize,
    child: usize,
    origin: Placement,
    /// The unit axis (movable joints only).
    axis: Vec3,
    limits: JointLimits,
    friction: JointFriction,
}

/// What the chain makes of one joint.
enum Effective {
    /// A fixed placement of the child in the parent (fixed and locked joints).
    Fixed(Placement),
    Movable(JointKind),
    /// The type, or `mimic`.
    Unsupported(String),
}

/// How to cut a chain out of a [`Urdf`].
#[derive(Clone, Debug, PartialEq)]
pub struct ChainOptions {
    /// The root link, whose frame is the world frame of the chain (`None`: the URDF's root link).
    pub root_link: Option<String>,
    /// The tip link (for example `tool0`).
    pub tip_link: String,
    /// Movable joints to hold at the given position (rad or m); they count as fixed.
    pub locked_joints: BTreeMap<String, f64>,
    /// A factor on every link's mass and inertia tensor (1 by default).
    pub mass_factor: f64,
    /// Factors on the mass and inertia tensor of single links, by URDF link name, applied (on
    /// top of `mass_factor`) before fixed joints are merged.
    pub link_mass_factors: BTreeMap<String, f64>,
    /// The links' hydrodynamics (none by default).
    pub hydro: HydroDescription,
}

impl ChainOptions {
    /// From the URDF's root link to `tip_link`, nothing locked, the URDF's masses, no
    /// hydrodynamics.
    #[must_use]
    pub fn new(tip_link: impl Into<String>) -> Self {
        Self {
            root_link: None,
            tip_link: tip_link.into(),
            locked_joints: BTreeMap::new(),
            mass_factor: 1.0,
            link_mass_factors: BTreeMap::new(),
            hydro: HydroDescription::default(),
        }
    }
}

impl Default for ChainOptions {
    /// As [`new`](Self::new) with an empty tip link name (which [`Urdf::chain`] rejects until it
    /// is set).
    fn default() -> Self {
        Self::new(String::new())
    }
}

/// The `<limit>` of one joint, as far as the URDF gives it.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct JointLimits {
    /// The effort limit `effort`, N·m (N for a prismatic joint).
    pub effort: Option<f64>,
    /// The velocity limit `velocity`, rad/s (m/s).
    pub velocity: Option<f64>,
    /// The lower position limit `lower`, rad (m); `None` for a `continuous` joint.
    pub lower: Option<f64>,
    /// The upper position limit `upper`, rad (m); `None` for a `continuous` joint.
    pub upper: Option<f64>,
}

/// A chain from a URDF, with its length known at run time: [`build`](Self::build) makes the
/// [`SerialChain`] once `N` is chosen. Entry `k` of every vector belongs to the `k`-th movable
/// joint from the base.
#[derive(Clone, Debug, PartialEq)]
pub struct ChainDescription {
    /// The movable joints' URDF names.
    pub joint_names: Vec<String>,
    /// The URDF names of the links they move (each with its fixed children merged into it).
    pub link_names: Vec<String>,
    /// The chain links, ready for [`SerialChain::new`].
    pub links: Vec<ChainLink>,
    /// The joints' limits.
    pub limits: Vec<JointLimits>,
    /// The tip link's frame in the frame of the last chain link.
    pub tip_placement: Placement,
}

impl ChainDescription {
    /// The number of movable joints.
    #[must_use]
    pub fn dof(&self) -> usize {
        self.links.len()
    }

    /// The chain as a `SerialChain<N>` in `env` (friction off, as for every chain; switch it on
    /// with [`SerialChain::with_friction`]).
    ///
    /// # Errors
    ///
    /// - [`Error::UrdfJointCount`] when the chain does not have `N` movable joints;
    /// - [`Error::UrdfJointMovesNoMass`] naming the URDF joint, [`Error::UrdfInvalidLink`]
    ///   naming the URDF link, or [`Error::InvalidParameter`] for the environment, as
    ///   [`SerialChain::new`].
    pub fn build<const N: usize>(&self, env: Environment) -> Result<SerialChain<N>, Error> {
        let links: [ChainLink; N] =
            self.links
                .as_slice()
                .try_into()
                .map_err(|_| Error::UrdfJointCount {
                    expected: N,
                    found: self.dof(),
                })?;
        SerialChain::new(links, env).map_err(|e| match e {
            Error::JointMovesNoMass { joint } => Error::UrdfJointMovesNoMass {
                joint: self.joint_names[joint].clone(),
            },
            Error::InvalidLink {
                link,
                field,
                reason,
            } => Error::UrdfInvalidLink {
                link: self.link_names[link].clone(),
                field,
                reason,
            },
            other => other,
        })
    }
}

/// The hydrodynamics of a robot's links, by URDF link name: a TOML file of `[[hydro]]` tables
/// (see the [module documentation](self)).
#[derive(Clone, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct HydroDescription {
    /// One entry per link.
    #[serde(default)]
    pub hydro: Vec<LinkHydroSpec>,
}

/// The hydrodynamics of one URDF link, in its frame.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LinkHydroSpec {
    /// The URDF link name.
    pub link: String,
    /// The displaced volume, m³ (default: the volume of the cylinders).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub volume: Option<f64>,
    /// The centre of buoyancy in the link frame, m (default: the volume-weighted centroid of the
    /// cylinders, or the link origin without cylinders).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub center_of_buoyancy: Option<[f64; 3]>,
    /// Drag and added-mass cylinders, at most [`MAX_CYLINDERS_PER_LINK`] (after merging fixed
    /// children).
    #[serde(default)]
    pub cylinders: Vec<CylinderSpec>,
}

/// One cylinder of a link ([`Cylinder`]), in the link frame.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CylinderSpec {
    /// One end of the axis, m.
    pub origin: [f64; 3],
    /// The axis direction (normalised when loaded).
    pub axis: [f64; 3],
    /// Length, m.
    pub length: f64,
    /// Diameter, m.
    pub diameter: f64,
    /// Normal drag coefficient `C_D`.
    pub drag_coeff: f64,
    /// Added-mass coefficient `C_a` (default 1).
    #[serde(default = "one")]
    pub added_mass_coeff: f64,
    /// Added mass along the axis, kg (default 0).
    #[serde(default)]
    pub axial_added_mass: f64,
}

fn one() -> f64 {
    1.0
}

impl HydroDescription {
    /// Parses a TOML text of `[[hydro]]` tables.
    ///
    /// # Errors
    ///
    /// [`Error::HydroToml`] for invalid TOML, unknown keys or missing required keys. The values
    /// and link names are checked by [`Urdf::chain`].
    pub fn from_toml_str(text: &str) -> Result<Self, Error> {
        toml::from_str(text).map_err(|e| Error::HydroToml {
            message: e.to_string(),
        })
    }

    /// Reads and parses a TOML file.
    ///
    /// # Errors
    ///
    /// [`Error::Io`] when the file cannot be read, else as
    /// [`from_toml_str`](Self::from_toml_str).
    pub fn from_file(path: &Path) -> Result<Self, Error> {
        Self::from_toml_str(&read(path)?)
    }
}

/// The largest URDF or hydrodynamics file read, in bytes (64 MiB): real robot descriptions are
/// kilobytes to a few megabytes (meshes live in files of their own), and a larger file is
/// refused before it is read rather than held in memory.
pub const MAX_FILE_BYTES: u64 = 64 << 20;

fn read(path: &Path) -> Result<String, Error> {
    let message = match tethys_core::read_text_at_most(path, MAX_FILE_BYTES) {
        Ok(text) => return Ok(text),
        Err(tethys_core::ReadTextError::TooLarge { bytes }) => format!(
            "the file is {bytes} bytes; a URDF or hydrodynamics file is at most {MAX_FILE_BYTES} \
             bytes (64 MiB)"
        ),
        Err(tethys_core::ReadTextError::Io(e)) => e.to_string(),
    };
    Err(Error::Io {
        path: path.display().to_string(),
        message,
    })
}

/// The hydrodynamics of one link in its own frame, validated.
#[derive(Clone, Debug)]
struct LinkHydro {
    volume: f64,
    center_of_buoyancy: Vec3,
    cylinders: Vec<Cylinder>,
}

impl Urdf {
    /// Parses a URDF document.
    ///
    /// # Errors
    ///
    /// - [`Error::UrdfXml`] when it is not well-formed XML;
    /// - [`Error::UrdfStructure`] when the root element is not `<robot>`, a link or joint is
    ///   defined twice, a joint names an unknown link, a link is the child of two
    ///   joints, the links do not form one tree, or the document is xacro;
    /// - [`Error::UrdfAttribute`] for a missing name, a missing or non-finite number (naming the element and
    ///   the attribute), a vector without three numbers, a zero joint axis, or a negative
    ///   `damping`, `friction`, `effort` or `velocity`.
    pub fn parse(xml: &str) -> Result<Self, Error> {
        let doc = roxmltree::Document::parse(xml).map_err(|e| {
            let mut message = e.to_string();
            if xml.contains("xacro") {
                message.push_str(XACRO_HINT);
            }
            Error::UrdfXml { message }
        })?;
        if let Some(node) = doc.descendants().find(|n| {
            n.is_element()
                && n.tag_name()
                    .namespace()
                    .is_some_and(|ns| ns.contains("xacro"))
        }) {
            return Err(Error::UrdfStructure {
                element: format!("<xacro:{}>", node.tag_name().name()),
                reason: format!("xacro is not supported{XACRO_HINT}"),
            });
        }
        let robot = doc.root_element();
        if robot.tag_name().name() != "robot" {
            return Err(Error::UrdfStructure {
                element: format!("<{}>", robot.tag_name().name()),
                reason: "the root element must be <robot>".into(),
            });
        }
        let name = robot.attribute("name").unwrap_or_default().to_owned();

        let mut links = Vec::new();
        let mut link_index = BTreeMap::new();
        for node in robot.children().filter(|n| n.has_tag_name("link")) {
            let link = parse_link(node)?;
            if link_index.insert(link.name.clone(), links.len()).is_some() {
                return Err(Error::UrdfStructure {
                    element: format!("link `{}`", link.name),
                    reason: "is defined twice".into(),
                });
            }
            links.push(link);
        }
        if links.is_empty() {
            return Err(Error::UrdfStructure {
                element: "<robot>".into(),
                reason: "has no links".into(),
            });
        }

        let mut joints = Vec::new();
        let mut joint_index = BTreeMap::new();
        let mut parent_joint: Vec<Option<usize>> = vec![None; links.len()];
        let mut child_joints: Vec<Vec<usize>> = vec![Vec::new(); links.len()];
        for node in robot.children().filter(|n| n.has_tag_name("joint")) {
            let joint = parse_joint(node, &link_index)?;
            let id = joints.len();
            if joint_index.insert(joint.name.clone(), id).is_some() {
                return Err(Error::UrdfStructure {
                    element: format!("joint `{}`", joint.name),
                    reason: "is defined twice".into(),
                });
            }
            if let Some(other) = parent_joint[joint.child] {
                let other: &UrdfJoint = &joints[other];
                return Err(Error::UrdfStructure {
                    element: format!("link `{}`", links[joint.child].name),
                    reason: format!(
                        "is the child of two joints, `{}` and `{}`",
                        other.name, joint.name
                    ),
                });
            }
            parent_joint[joint.child] = Some(id);
            child_joints[joint.parent].push(id);
            joints.push(joint);
        }

        let roots: Vec<usize> = (0..links.len())
            .filter(|&l| parent_joint[l].is_none())
            .collect();
        let &[root] = roots.as_slice() else {
            let names: Vec<&str> = roots.iter().map(|&l| links[l].name.as_str()).collect();
            return Err(Error::UrdfStructure {
                element: "<robot>".into(),
                reason: if names.is_empty() {
                    "has no root link (the joints form a cycle)".into()
                } else {
                    format!(
                        "has {} root links ({}), expected one",
                        names.len(),
                        names.join(", ")
                    )
                },
            });
        };
        // One root and one parent per link: a link not reached from the root is on a cycle.
        let mut reached = vec![false; links.len()];
        let mut stack = vec![root];
        while let Some(l) = stack.pop() {
            reached[l] = true;
            stack.extend(child_joints[l].iter().map(|&j| joints[j].child));
        }
        if let Some(l) = reached.iter().position(|r| !r) {
            return Err(Error::UrdfStructure {
                element: format!("link `{}`", links[l].name),
                reason: format!(
                    "is not below the root link `{}` (the joints form a cycle)",
                    links[root].name
                ),
            });
        }

        Ok(Self {
            name,
            links,
            joints,
            link_index,
            joint_index,
            parent_joint,
            child_joints,
            root,
        })
    }

    /// Reads and parses a URDF file.
    ///
    /// # Errors
    ///
    /// [`Error::Io`] when the file cannot be read, else as [`parse`](Self::parse).
    pub fn from_file(path: &Path) -> Result<Self, Error> {
        Self::parse(&read(path)?)
    }

    /// The robot's name (`<robot name>`).
    #[must_use]
    pub fn name(&self) -> &str {
        &self.name
    }

    /// The root link of the tree (the link that is no joint's child).
    #[must_use]
    pub fn root_link(&self) -> &str {
        &self.links[self.root].name
    }

    /// The chain from `options.root_link` (default: the root link) to `options.tip_link`.
    ///
    /// # Errors
    ///
    /// - [`Error::UrdfUnknownLink`] for a root, tip, `link_mass_factors` or hydrodynamics link
    ///   that is not in the URDF;
    /// - [`Error::UrdfTipNotBelowRoot`], and [`Error::UrdfNoMovableJoint`] when no joint between
    ///   them moves;
    /// - [`Error::UrdfLockedJoint`] for a locked joint that does not exist or is not movable, or
    ///   a position that is not finite;
    /// - [`Error::UrdfUnsupportedJoint`] for a `floating`, `planar` or unlocked `mimic` joint on
    ///   the chain or attached to a moving link;
    /// - [`Error::UrdfBranch`] for an unlocked movable joint attached to a moving link off the
    ///   chain (or below the tip);
    /// - [`Error::UrdfInertia`] for a moving link whose inertia is not physical;
    /// - [`Error::InvalidParameter`] (`mass_factor`) and [`Error::UrdfMassFactor`] for a negative
    ///   or non-finite mass factor;
    /// - [`Error::HydroInvalid`] for a link listed twice or a hydrodynamic value out of range,
    ///   and [`Error::HydroTooManyCylinders`] for more cylinders than a link can carry.
    pub fn chain(&self, options: &ChainOptions) -> Result<ChainDescription, Error> {
        let f = options.mass_factor;
        if !(f.is_finite() && f >= 0.0) {
            return Err(Error::InvalidParameter {
                field: "mass_factor",
                value: f,
                reason: "must be non-negative and finite",
            });
        }
        let root = match &options.root_link {
            Some(name) => self.link_id(name, "root link")?,
            None => self.root,
        };
        let tip = self.link_id(&options.tip_link, "tip link")?;
        let not_below = || Error::UrdfTipNotBelowRoot {
            root: self.links[root].name.clone(),
            tip: self.links[tip].name.clone(),
        };
        // The joints from the root to the tip.
        let mut path = Vec::new();
        let mut l = tip;
        while l != root {
            let j = self.parent_joint[l].ok_or_else(not_below)?;
            path.push(j);
            l = self.joints[j].parent;
        }
        if path.is_empty() {
            return Err(not_below());
        }
        path.reverse();

        for (name, &q) in &options.locked_joints {
            let bad = |reason| {
                Err(Error::UrdfLockedJoint {
                    joint: name.clone(),
                    reason,
                })
            };
            let Some(&j) = self.joint_index.get(name) else {
                return bad("there is no such joint");
            };
            if !matches!(self.joints[j].kind, UrdfJointType::Movable { .. }) {
                return bad("only revolute, continuous and prismatic joints can be locked");
            }
            if !q.is_finite() {
                return bad("the position must be finite");
            }
        }
        let mut factors = vec![f; self.links.len()];
        for (name, &g) in &options.link_mass_factors {
            let l = self.link_id(name, "link_mass_factors")?;
            if !(g.is_finite() && g >= 0.0) {
                return Err(Error::UrdfMassFactor {
                    link: name.clone(),
                    value: g,
                });
            }
            factors[l] *= g;
        }
        let hydro = self.link_hydro(&options.hydro)?;

        // The fixed base: compose the placements up to the first movable joint.
        let effective = |j: usize| self.effective(j, &options.locked_joints);
        let mut base = Placement::identity();
        let mut first = None;
        for (pos, &j) in path.iter().enumerate() {
            match effective(j) {
                Effective::Fixed(p) => base = base.compose(&p),
                Effective::Movable(kind) => {
                    first = Some((pos, kind));
                    break;
                }
                Effective::Unsupported(kind) => return Err(self.unsupported(j, kind)),
            }
        }
        let Some((mut current, mut kind)) = first else {
            return Err(Error::UrdfNoMovableJoint {
                root: self.links[root].name.clone(),
                tip: self.links[tip].name.clone(),
            });
        };
        let mut placement = base.compose(&self.joints[path[current]].origin);

        let mut out = ChainDescription {
            joint_names: Vec::new(),
            link_names: Vec::new(),
            links: Vec::new(),
            limits: Vec::new(),
            tip_placement: Placement::identity(),
        };
        loop {
            let joint = &self.joints[path[current]];
            // The fixed path joints up to the next movable one (or the tip).
            let mut to_next = Placement::identity();
            let mut next = None;
            for (offset, &j) in path[current + 1..].iter().enumerate() {
                match effective(j) {
                    Effective::Fixed(p) => to_next = to_next.compose(&p),
                    Effective::Movable(next_kind) => {
                        next = Some((current + 1 + offset, next_kind));
                        break;
                    }
                    Effective::Unsupported(kind) => return Err(self.unsupported(j, kind)),
                }
            }
            let (inertia, hydro) = self.body(
                joint.child,
                next.map(|(n, _)| path[n]),
                &options.locked_joints,
                &factors,
                &hydro,
            )?;
            out.joint_names.push(joint.name.clone());
            out.link_names.push(self.links[joint.child].name.clone());
            out.limits.push(joint.limits);
            out.links.push(ChainLink {
                joint: Joint {
                    kind,
                    placement,
                    axis: joint.axis,
                },
                inertia,
                hydro,
                friction: joint.friction,
            });
            match next {
                Some((n, next_kind)) => {
                    placement = to_next.compose(&self.joints[path[n]].origin);
                    current = n;
                    kind = next_kind;
                }
                None => {
                    out.tip_placement = to_next;
                    break;
                }
            }
        }
        Ok(out)
    }

    fn link_id(&self, name: &str, role: &'static str) -> Result<usize, Error> {
        self.link_index
            .get(name)
            .copied()
            .ok_or_else(|| Error::UrdfUnknownLink {
                link: name.to_owned(),
                role,
            })
    }

    fn unsupported(&self, j: usize, kind: String) -> Error {
        Error::UrdfUnsupportedJoint {
            joint: self.joints[j].name.clone(),
            kind,
        }
    }

    fn effective(&self, j: usize, locked: &BTreeMap<String, f64>) -> Effective {
        let joint = &self.joints[j];
        match &joint.kind {
            UrdfJointType::Fixed => Effective::Fixed(joint.origin),
            UrdfJointType::Unsupported(kind) => Effective::Unsupported(kind.clone()),
            UrdfJointType::Movable { kind, .. } => match locked.get(&joint.name) {
                Some(&q) => {
                    Effective::Fixed(joint.origin.compose(&joint_motion(*kind, &joint.axis, q)))
                }
                None if joint.mimic => Effective::Unsupported("mimic".into()),
                None => Effective::Movable(*kind),
            },
        }
    }

    /// The inertia and hydrodynamics of the chain link headed by `head`: it and everything
    /// attached to it by fixed (or locked) joints, except through the joint `stop` (the next
    /// movable joint of the chain), in `head`'s frame.
    fn body(
        &self,
        head: usize,
        stop: Option<usize>,
        locked: &BTreeMap<String, f64>,
        factors: &[f64],
        hydro: &[Option<LinkHydro>],
    ) -> Result<(RigidInertia, LinkHydrodynamics), Error> {
        let mut inertia = RigidInertia::zero();
        let mut volume = 0.0;
        let mut buoyancy_moment = Vec3::zeros();
        let mut cylinders = Vec::new();
        let mut stack = vec![(head, Placement::identity())];
        while let Some((l, p)) = stack.pop() {
            let link = &self.links[l];
            if let Some(reason) = link.inertia.physical_error() {
                return Err(Error::UrdfInertia {
                    link: link.name.clone(),
                    reason,
                });
            }
            let part = RigidInertia {
                mass: link.inertia.mass * factors[l],
                com: link.inertia.com,
                inertia: link.inertia.inertia * factors[l],
            };
            inertia = accumulate(&inertia, &part.transformed(&p));
            if let Some(h) = &hydro[l] {
                volume += h.volume;
                buoyancy_moment += p.transform_point(&h.center_of_buoyancy) * h.volume;
                cylinders.extend(h.cylinders.iter().map(|c| Cylinder {
                    origin: p.transform_point(&c.origin),
                    axis: p.rotation * c.axis,
                    ..*c
                }));
            }
            let mut children = Vec::new();
            for &j in &self.child_joints[l] {
                if Some(j) == stop {
                    continue;
                }
                match self.effective(j, locked) {
                    Effective::Fixed(q) => children.push((self.joints[j].child, p.compose(&q))),
                    Effective::Movable(_) => {
                        return Err(Error::UrdfBranch {
                            joint: self.joints[j].name.clone(),
                            link: link.name.clone(),
                        });
                    }
                    Effective::Unsupported(kind) => return Err(self.unsupported(j, kind)),
                }
            }
            // In reverse, so that the depth-first order is the document order.
            stack.extend(children.into_iter().rev());
        }
        let center = if volume > 0.0 {
            buoyancy_moment / volume
        } else {
            Vec3::zeros()
        };
        let mut out = LinkHydrodynamics::buoyancy(volume, center);
        for c in cylinders {
            out.add_cylinder(c)
                .map_err(|_| Error::HydroTooManyCylinders {
                    link: self.links[head].name.clone(),
                    max: MAX_CYLINDERS_PER_LINK,
                })?;
        }
        Ok((inertia, out))
    }

    /// The validated hydrodynamics of every link, in its own frame.
    fn link_hydro(&self, description: &HydroDescription) -> Result<Vec<Option<LinkHydro>>, Error> {
        let mut out: Vec<Option<LinkHydro>> = vec![None; self.links.len()];
        for spec in &description.hydro {
            let l = self.link_id(&spec.link, "hydrodynamics")?;
            let bad = |reason: String| Error::HydroInvalid {
                link: spec.link.clone(),
                reason,
            };
            if out[l].is_some() {
                return Err(bad("the link is listed twice".into()));
            }
            if spec.cylinders.len() > MAX_CYLINDERS_PER_LINK {
                return Err(Error::HydroTooManyCylinders {
                    link: spec.link.clone(),
                    max: MAX_CYLINDERS_PER_LINK,
                });
            }
            let mut cylinders = Vec::with_capacity(spec.cylinders.len());
            for (i, c) in spec.cylinders.iter().enumerate() {
                let field = |name: &str, rule: &str, value: String| {
                    bad(format!("cylinders[{i}].{name} {rule} (got {value})"))
                };
                if !c.origin.iter().all(|x| x.is_finite()) {
                    return Err(field("origin", "must be finite", format!("{:?}", c.origin)));
                }
                let axis = Vec3::from(c.axis);
                let norm = axis.norm();
                if !(norm.is_finite() && norm > 0.0) {
                    return Err(field(
                        "axis",
                        "must be finite and non-zero",
                        format!("{:?}", c.axis),
                    ));
                }
                for (name, value, positive) in [
                    ("length", c.length, true),
                    ("diameter", c.diameter, true),
                    ("drag_coeff", c.drag_coeff, false),
                    ("added_mass_coeff", c.added_mass_coeff, false),
                    ("axial_added_mass", c.axial_added_mass, false),
                ] {
                    let ok = value.is_finite() && if positive { value > 0.0 } else { value >= 0.0 };
                    if !ok {
                        let rule = if positive {
                            "must be positive and finite"
                        } else {
                            "must be non-negative and finite"
                        };
                        return Err(field(name, rule, value.to_string()));
                    }
                }
                cylinders.push(Cylinder {
                    origin: Vec3::from(c.origin),
                    axis: axis / norm,
                    length: c.length,
                    diameter: c.diameter,
                    drag_coeff: c.drag_coeff,
                    added_mass_coeff: c.added_mass_coeff,
                    axial_added_mass: c.axial_added_mass,
                });
            }
            let cylinder_volume: f64 = cylinders.iter().map(Cylinder::volume).sum();
            let volume = match spec.volume {
                Some(v) if v.is_finite() && v >= 0.0 => v,
                Some(v) => {
                    return Err(bad(format!(
                        "volume must be non-negative and finite (got {v})"
                    )));
                }
                None => cylinder_volume,
            };
            let center_of_buoyancy = match spec.center_of_buoyancy {
                Some(b) if b.iter().all(|x| x.is_finite()) => Vec3::from(b),
                Some(b) => {
                    return Err(bad(format!(
                        "center_of_buoyancy must be finite (got {b:?})"
                    )));
                }
                None if cylinder_volume > 0.0 => {
                    cylinders
                        .iter()
                        .fold(Vec3::zeros(), |acc, c| acc + c.center() * c.volume())
                        / cylinder_volume
                }
                None => Vec3::zeros(),
            };
            out[l] = Some(LinkHydro {
                volume,
                center_of_buoyancy,
                cylinders,
            });
        }
        Ok(out)
    }
}

const XACRO_HINT: &str = " (xacro is not supported: expand it first, \
                          `xacro model.urdf.xacro > model.urdf`)";

/// `a` and `b` merged, returning the other one exactly when one of them is empty.
fn accumulate(a: &RigidInertia, b: &RigidInertia) -> RigidInertia {
    let empty = |x: &RigidInertia| x.mass == 0.0 && x.inertia == Mat3::zeros();
    if empty(b) {
        *a
    } else if empty(a) {
        *b
    } else {
        a.merged(b)
    }
}

/// The motion of a joint at `q`: the child frame in the joint frame.
fn joint_motion(kind: JointKind, axis: &Vec3, q: f64) -> Placement {
    match kind {
        JointKind::Revolute => {
            let (s, c) = tethys_core::math::sin_cos(q);
            let skew = Mat3::new(
                0.0, -axis.z, axis.y, axis.z, 0.0, -axis.x, -axis.y, axis.x, 0.0,
            );
            Placement {
                rotation: Mat3::from_diagonal_element(c)
                    + skew * s
                    + axis * axis.transpose() * (1.0 - c),
                translation: Vec3::zeros(),
            }
        }
        JointKind::Prismatic => Placement {
            rotation: Mat3::identity(),
            translation: axis * q,
        },
    }
}

// ---------------------------------------------------------------------------------------------
// XML reading.

type Node<'a, 'input> = roxmltree::Node<'a, 'input>;

fn child<'a, 'input>(node: Node<'a, 'input>, tag: &str) -> Option<Node<'a, 'input>> {
    node.children().find(|n| n.has_tag_name(tag))
}

fn attribute_error(element: &str, attribute: &str, reason: String) -> Error {
    Error::UrdfAttribute {
        element: element.to_owned(),
        attribute: attribute.to_owned(),
        reason,
    }
}

/// A required, non-empty attribute.
fn required<'a>(
    node: Option<Node<'a, '_>>,
    element: &str,
    attribute: &str,
) -> Result<&'a str, Error> {
    match node.and_then(|n| n.attribute(attribute)) {
        Some(v) if !v.trim().is_empty() => Ok(v),
        _ => Err(attribute_error(element, attribute, "is missing".into())),
    }
}

fn number(text: &str, element: &str, attribute: &str) -> Result<f64, Error> {
    let x: f64 = text.trim().parse().map_err(|_| {
        attribute_error(
            element,
            attribute,
            format!("is not a number (`{}`)", text.trim()),
        )
    })?;
    if x.is_finite() {
        Ok(x)
    } else {
        Err(attribute_error(
            element,
            attribute,
            format!("is not finite (`{}`)", text.trim()),
        ))
    }
}

/// An optional number attribute.
fn optional_number(
    node: Option<Node<'_, '_>>,
    element: &str,
    attribute: &str,
) -> Result<Option<f64>, Error> {
    node.and_then(|n| n.attribute(attribute))
        .map(|v| number(v, element, attribute))
        .transpose()
}

fn required_number(
    node: Option<Node<'_, '_>>,
    element: &str,
    attribute: &str,
) -> Result<f64, Error> {
    number(required(node, element, attribute)?, element, attribute)
}

fn non_negative(x: Option<f64>, element: &str, attribute: &str) -> Result<Option<f64>, Error> {
    match x {
        Some(v) if v < 0.0 => Err(attribute_error(
            element,
            attribute,
            format!("must be non-negative (`{v}`)"),
        )),
        _ => Ok(x),
    }
}

/// An optional attribute of three numbers (`default` when absent).
fn vector(
    node: Option<Node<'_, '_>>,
    element: &str,
    attribute: &str,
    default: [f64; 3],
) -> Result<[f64; 3], Error> {
    let Some(text) = node.and_then(|n| n.attribute(attribute)) else {
        return Ok(default);
    };
    let parts: Vec<&str> = text.split_whitespace().collect();
    if parts.len() != 3 {
        return Err(attribute_error(
            element,
            attribute,
            format!("must hold 3 numbers, not {} (`{text}`)", parts.len()),
        ));
    }
    let mut out = [0.0; 3];
    for (o, p) in out.iter_mut().zip(parts) {
        *o = number(p, element, attribute)?;
    }
    Ok(out)
}

/// An optional `<origin xyz rpy>` child of `node`.
fn origin(node: Node<'_, '_>, element: &str) -> Result<Placement, Error> {
    let o = child(node, "origin");
    let element = format!("{element} > origin");
    let xyz = vector(o, &element, "xyz", [0.0; 3])?;
    let rpy = vector(o, &element, "rpy", [0.0; 3])?;
    Ok(Placement::from_xyz_rpy(xyz, rpy))
}

fn parse_link(node: Node<'_, '_>) -> Result<UrdfLink, Error> {
    let name = required(Some(node), "link", "name")?.to_owned();
    let element = format!("link `{name}`");
    let Some(inertial) = child(node, "inertial") else {
        return Ok(UrdfLink {
            name,
            inertia: RigidInertia::zero(),
        });
    };
    let element = format!("{element} > inertial");
    let placement = origin(inertial, &element)?;
    let mass = required_number(
        child(inertial, "mass"),
        &format!("{element} > mass"),
        "value",
    )?;
    let tensor = child(inertial, "inertia");
    let el = format!("{element} > inertia");
    let mut i = [0.0; 6];
    for (v, a) in i.iter_mut().zip(["ixx", "ixy", "ixz", "iyy", "iyz", "izz"]) {
        *v = required_number(tensor, &el, a)?;
    }
    let [ixx, ixy, ixz, iyy, iyz, izz] = i;
    let local = RigidInertia {
        mass,
        com: Vec3::zeros(),
        inertia: Mat3::new(ixx, ixy, ixz, ixy, iyy, iyz, ixz, iyz, izz),
    };
    Ok(UrdfLink {
        name,
        inertia: local.transformed(&placement),
    })
}

fn parse_joint(node: Node<'_, '_>, links: &BTreeMap<String, usize>) -> Result<UrdfJoint, Error> {
    let name = required(Some(node), "joint", "name")?.to_owned();
    let element = format!("joint `{name}`");
    let type_name = required(Some(node), &element, "type")?.trim();
    let kind = match type_name {
        "revolute" => UrdfJointType::Movable {
            kind: JointKind::Revolute,
            continuous: false,
        },
        "continuous" => UrdfJointType::Movable {
            kind: JointKind::Revolute,
            continuous: true,
        },
        "prismatic" => UrdfJointType::Movable {
            kind: JointKind::Prismatic,
            continuous: false,
        },
        "fixed" => UrdfJointType::Fixed,
        other => UrdfJointType::Unsupported(other.to_owned()),
    };
    let link_of = |tag: &str| -> Result<usize, Error> {
        let el = format!("{element} > {tag}");
        let link = required(child(node, tag), &el, "link")?;
        links
            .get(link)
            .copied()
            .ok_or_else(|| Error::UrdfStructure {
                element: el.clone(),
                reason: format!("names the unknown link `{link}`"),
            })
    };
    let parent = link_of("parent")?;
    let child_link = link_of("child")?;
    if parent == child_link {
        return Err(Error::UrdfStructure {
            element,
            reason: "has the same parent and child link".into(),
        });
    }
    let placement = origin(node, &element)?;

    let mut axis = Vec3::x();
    let mut limits = JointLimits::default();
    let mut friction = JointFriction::default();
    if let UrdfJointType::Movable { continuous, .. } = kind {
        let el = format!("{element} > axis");
        let a = Vec3::from(vector(child(node, "axis"), &el, "xyz", [1.0, 0.0, 0.0])?);
        let norm = a.norm();
        if !(norm > 0.0 && norm.is_finite()) {
            return Err(attribute_error(&el, "xyz", "must not be zero".into()));
        }
        axis = a / norm;

        let limit = child(node, "limit");
        let el = format!("{element} > limit");
        limits = JointLimits {
            effort: non_negative(optional_number(limit, &el, "effort")?, &el, "effort")?,
            velocity: non_negative(optional_number(limit, &el, "velocity")?, &el, "velocity")?,
            lower: optional_number(limit, &el, "lower")?,
            upper: optional_number(limit, &el, "upper")?,
        };
        if continuous {
            limits.lower = None;
            limits.upper = None;
        }

        let dynamics = child(node, "dynamics");
        let el = format!("{element} > dynamics");
        friction = JointFriction {
            viscous: non_negative(optional_number(dynamics, &el, "damping")?, &el, "damping")?
                .unwrap_or(0.0),
            coulomb: non_negative(optional_number(dynamics, &el, "friction")?, &el, "friction")?
                .unwrap_or(0.0),
        };
    }

    Ok(UrdfJoint {
        name,
        kind,
        mimic: child(node, "mimic").is_some(),
        parent,
        child: child_link,
        origin: placement,
        axis,
        limits,
        friction,
    })
}

#[cfg(test)]
mod tests;
