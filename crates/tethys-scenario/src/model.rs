//! The plant and nominal models of a scenario for an arm of `N` joints: the paper's two-link
//! arms (`N = 2` only) or a serial chain read from a URDF, behind one enum that implements
//! [`Dynamics<N>`], so that a run is one monomorphic loop per `N`.

use crate::error::ScenarioError;
use crate::path::KeyPath;
use crate::schema::{PlantModel, Scenario, UrdfSpec};
use std::path::Path;
use tethys_core::{Matrix, Vector};
use tethys_plant::chain::{Environment, Vec3};
use tethys_plant::urdf::{ChainDescription, ChainOptions, HydroDescription, Urdf};
use tethys_plant::{Dynamics, SerialChain, TrigAnchor, TwoLinkArm, UnderwaterTwoLink};

/// The dynamics of a plant or nominal model for `N` joints. The two-link variants exist only
/// for `N = 2` (the builders check it); their vectors are copied between `Vector<N>` and
/// `Vector<2>` exactly, so the results are bit-identical to the arms' own.
#[derive(Clone, Debug)]
pub(crate) enum Model<const N: usize> {
    /// The paper's arm with drag and buoyancy.
    Underwater(UnderwaterTwoLink),
    /// The paper's rigid arm.
    Rigid(TwoLinkArm),
    /// A serial chain (boxed: up to 7 links with inline cylinders).
    Chain(Box<SerialChain<N>>),
}

fn down<const N: usize>(v: &Vector<N>) -> Vector<2> {
    Vector::<2>::from_fn(|i, _| v.get(i).copied().unwrap_or(0.0))
}

fn up<const N: usize>(v: Vector<2>) -> Vector<N> {
    Vector::<N>::from_fn(|i, _| v.get(i).copied().unwrap_or(0.0))
}

fn up_matrix<const N: usize>(m: Matrix<2>) -> Matrix<N> {
    Matrix::<N>::from_fn(|i, j| m.get((i, j)).copied().unwrap_or(0.0))
}

macro_rules! each_model {
    ($self:expr, $a:ident => $two:expr, $c:ident => $chain:expr) => {
        match $self {
            Model::Underwater($a) => $two,
            Model::Rigid($a) => $two,
            Model::Chain($c) => $chain,
        }
    };
}

impl<const N: usize> Dynamics<N> for Model<N> {
    fn mass_matrix(&self, q: &Vector<N>) -> Matrix<N> {
        each_model!(self, a => up_matrix(a.mass_matrix(&down(q))), c => c.mass_matrix(q))
    }

    fn coriolis_matrix(&self, q: &Vector<N>, qd: &Vector<N>) -> Matrix<N> {
        each_model!(self,
            a => up_matrix(a.coriolis_matrix(&down(q), &down(qd))),
            c => c.coriolis_matrix(q, qd))
    }

    fn gravity(&self, q: &Vector<N>) -> Vector<N> {
        each_model!(self, a => up(a.gravity(&down(q))), c => c.gravity(q))
    }

    fn hydrodynamics(&self, q: &Vector<N>, qd: &Vector<N>) -> Vector<N> {
        each_model!(self,
            a => up(a.hydrodynamics(&down(q), &down(qd))),
            c => c.hydrodynamics(q, qd))
    }

    fn friction(&self, q: &Vector<N>, qd: &Vector<N>) -> Vector<N> {
        each_model!(self, a => up(a.friction(&down(q), &down(qd))), c => c.friction(q, qd))
    }

    fn bias(&self, q: &Vector<N>, qd: &Vector<N>) -> Vector<N> {
        each_model!(self, a => up(a.bias(&down(q), &down(qd))), c => c.bias(q, qd))
    }

    fn mass_and_bias(&self, q: &Vector<N>, qd: &Vector<N>) -> (Matrix<N>, Vector<N>) {
        each_model!(self,
            a => {
                let (m, h) = a.mass_and_bias(&down(q), &down(qd));
                (up_matrix(m), up(h))
            },
            c => c.mass_and_bias(q, qd))
    }

    fn inverse_dynamics(&self, q: &Vector<N>, qd: &Vector<N>, qdd: &Vector<N>) -> Vector<N> {
        each_model!(self,
            a => up(a.inverse_dynamics(&down(q), &down(qd), &down(qdd))),
            c => c.inverse_dynamics(q, qd, qdd))
    }

    fn forward_dynamics(
        &self,
        q: &Vector<N>,
        qd: &Vector<N>,
        tau: &Vector<N>,
    ) -> Result<Vector<N>, tethys_plant::Error> {
        each_model!(self,
            a => a.forward_dynamics(&down(q), &down(qd), &down(tau)).map(up),
            c => c.forward_dynamics(q, qd, tau))
    }
    // The models' own fast paths (the reproduction's golden metrics were made with them).
    fn uses_trig_anchor(&self) -> bool {
        each_model!(self, a => a.uses_trig_anchor(), c => c.uses_trig_anchor())
    }

    fn forward_dynamics_near(
        &self,
        anchor: &TrigAnchor<N>,
        q: &Vector<N>,
        qd: &Vector<N>,
        tau: &Vector<N>,
    ) -> Result<Vector<N>, tethys_plant::Error> {
        each_model!(self,
            // The anchor of the same configuration, as two joints: the same sines and cosines.
            a => a
                .forward_dynamics_near(&TrigAnchor::new(&down(anchor.q())), &down(q), &down(qd), &down(tau))
                .map(up),
            c => c.forward_dynamics_near(anchor, q, qd, tau))
    }
}

/// The terms of eq. (1) of a model at one state (`tethys inspect`).
#[derive(Clone, Debug, PartialEq)]
pub struct DynamicsTerms<const N: usize> {
    /// The joint names (`joint_1`, … for the two-link arm; the URDF's for a chain).
    pub joint_names: Vec<String>,
    /// `M(q)`, added mass included.
    pub mass_matrix: Matrix<N>,
    /// `C(q, q̇)`.
    pub coriolis_matrix: Matrix<N>,
    /// `C(q, q̇) q̇`.
    pub coriolis_torque: Vector<N>,
    /// `G(q)` of the rigid masses.
    pub gravity: Vector<N>,
    /// The buoyancy torque `τ_B(q)`.
    pub buoyancy: Vector<N>,
    /// The drag torque `τ_D(q, q̇)`.
    pub drag: Vector<N>,
    /// `τ_B + τ_D`.
    pub hydrodynamics: Vector<N>,
    /// The whole bias `h(q, q̇) = C q̇ + G + τ_B + τ_D + τ_f`.
    pub bias: Vector<N>,
    /// The forward dynamics at `τ = 0` without `τ_edis`, `None` if `M(q)` is not positive definite.
    pub qdd: Option<Vector<N>>,
}

impl<const N: usize> Model<N> {
    /// The terms of eq. (1) at `(q, q̇)`.
    pub(crate) fn terms(
        &self,
        joint_names: Vec<String>,
        q: &Vector<N>,
        qd: &Vector<N>,
    ) -> DynamicsTerms<N> {
        let (buoyancy, drag) = match self {
            Self::Underwater(a) => (
                up(a.buoyancy_torque(&down(q))),
                up(a.drag_torque(&down(q), &down(qd))),
            ),
            Self::Rigid(_) => (Vector::zeros(), Vector::zeros()),
            Self::Chain(c) => (c.buoyancy_torque(q), c.drag_torque(q, qd)),
        };
        let coriolis_matrix = self.coriolis_matrix(q, qd);
        let coriolis_torque = match self {
            Self::Chain(c) => c.coriolis_torque(q, qd),
            _ => coriolis_matrix * qd,
        };
        DynamicsTerms {
            joint_names,
            mass_matrix: self.mass_matrix(q),
            coriolis_matrix,
            coriolis_torque,
            gravity: self.gravity(q),
            buoyancy,
            drag,
            hydrodynamics: buoyancy + drag,
            bias: self.bias(q, qd),
            qdd: self.forward_dynamics(q, qd, &Vector::zeros()).ok(),
        }
    }
}

// ---------------------------------------------------------------------------------------------
// URDF chains.

/// Which model a chain is built for.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Role {
    Plant,
    Nominal,
}

/// The plant's URDF description, or an error if the plant is not a URDF plant.
fn urdf_spec(s: &Scenario) -> Result<&UrdfSpec, ScenarioError> {
    s.plant.urdf.as_ref().ok_or_else(|| {
        ScenarioError::missing(
            "plant.urdf",
            "a `model = \"urdf\"` plant needs `urdf` and `tip_link`",
        )
    })
}

/// A URDF loader error as a one-line scenario error naming the key it came from.
fn urdf_error(s: &Scenario, role: Role, e: &tethys_plant::Error) -> ScenarioError {
    use tethys_plant::Error as E;
    let spec = s.plant.urdf.as_ref();
    let hydro_key = |link: &str| {
        spec.and_then(|u| u.hydro.iter().position(|h| h.link == link))
            .map_or_else(
                || "plant.hydro_file".to_owned(),
                |i| format!("plant.hydro[{i}]"),
            )
    };
    let urdf_key = if role == Role::Nominal && s.nominal.urdf.is_some() {
        "nominal.urdf"
    } else {
        "plant.urdf"
    };
    let path = match e {
        E::Io { path, .. } => {
            let is_hydro = spec
                .and_then(|u| u.hydro_file.as_deref())
                .is_some_and(|h| Path::new(path) == h);
            if is_hydro {
                "plant.hydro_file".to_owned()
            } else {
                urdf_key.to_owned()
            }
        }
        E::UrdfUnknownLink {
            link, role: what, ..
        } => match *what {
            "root link" => "plant.root_link".to_owned(),
            "tip link" => "plant.tip_link".to_owned(),
            "link_mass_factors" => format!("nominal.link_mass_factor.{link}"),
            _ => hydro_key(link),
        },
        E::UrdfTipNotBelowRoot { .. } | E::UrdfNoMovableJoint { .. } => "plant.tip_link".to_owned(),
        E::UrdfLockedJoint { joint, .. } => format!("plant.locked_joints.{joint}"),
        E::HydroInvalid { link, .. } | E::HydroTooManyCylinders { link, .. } => hydro_key(link),
        E::HydroToml { .. } => "plant.hydro_file".to_owned(),
        E::UrdfMassFactor { link, .. } => format!("nominal.link_mass_factor.{link}"),
        E::InvalidParameter { field, .. } => {
            let prefix = if role == Role::Nominal {
                "nominal"
            } else {
                "plant"
            };
            format!("{prefix}.{field}")
        }
        _ => urdf_key.to_owned(),
    };
    ScenarioError::invalid(path, e.to_string())
}

fn vec3(v: [f64; 3]) -> Vec3 {
    Vec3::new(v[0], v[1], v[2])
}

fn check_finite3(path: &str, v: [f64; 3]) -> Result<(), ScenarioError> {
    for (i, x) in v.iter().enumerate() {
        if !x.is_finite() {
            return Err(ScenarioError::out_of_range(
                KeyPath::parse(path).map_or_else(|_| path.to_owned(), |p| p.index(i).render()),
                *x,
                "must be finite",
            ));
        }
    }
    Ok(())
}

/// The chain description of the plant (`Role::Plant`) or of the nominal model, with the
/// environment it lives in, read from the URDF files.
pub(crate) fn chain_description(
    s: &Scenario,
    role: Role,
) -> Result<(ChainDescription, Environment), ScenarioError> {
    let u = urdf_spec(s)?;
    let err = |e: tethys_plant::Error| urdf_error(s, role, &e);
    let mut hydro = match &u.hydro_file {
        Some(file) => HydroDescription::from_file(file).map_err(err)?,
        None => HydroDescription::default(),
    };
    hydro.hydro.extend(u.hydro.iter().cloned());
    let mut options = ChainOptions {
        root_link: u.root_link.clone(),
        locked_joints: u.locked_joints.clone(),
        hydro,
        ..ChainOptions::new(u.tip_link.clone())
    };
    let mut file = u.urdf.as_path();
    let mut env = Environment {
        gravity: vec3(u.gravity),
        rho_fluid: s.plant.arm.rho_fluid,
        current: vec3(u.current),
    };
    check_finite3("plant.gravity", u.gravity)?;
    check_finite3("plant.current", u.current)?;
    if !(s.plant.arm.rho_fluid.is_finite() && s.plant.arm.rho_fluid >= 0.0) {
        return Err(ScenarioError::out_of_range(
            "plant.rho_fluid",
            s.plant.arm.rho_fluid,
            "the fluid density must be non-negative and finite (0: in air)",
        ));
    }
    if role == Role::Nominal {
        let n = &s.nominal;
        if let Some(f) = &n.urdf {
            file = f.as_path();
        }
        if let Some(m) = n.mass_factor {
            options.mass_factor = m;
        }
        options.link_mass_factors = n.link_mass_factor.clone();
        if let Some(d) = n.drag_factor {
            for c in options
                .hydro
                .hydro
                .iter_mut()
                .flat_map(|h| h.cylinders.iter_mut())
            {
                c.drag_coeff *= d;
            }
        }
        if let Some(rho) = n.rho_fluid {
            env.rho_fluid = rho;
        }
        if let Some(g) = n.gravity {
            check_finite3("nominal.gravity", g)?;
            env.gravity = vec3(g);
        }
        if let Some(c) = n.current {
            check_finite3("nominal.current", c)?;
            env.current = vec3(c);
        }
    }
    let urdf = Urdf::from_file(file).map_err(err)?;
    let description = urdf.chain(&options).map_err(err)?;
    Ok((description, env))
}

/// The number of joints of the scenario's arm: 2 for the two-link models, the chain's movable
/// joints for a URDF plant.
pub(crate) fn joint_count(s: &Scenario) -> Result<usize, ScenarioError> {
    match s.plant.model {
        PlantModel::Underwater | PlantModel::Rigid => Ok(2),
        PlantModel::Urdf => {
            let (d, _) = chain_description(s, Role::Plant)?;
            let n = d.dof();
            if (1..=crate::schema::MAX_JOINTS).contains(&n) {
                Ok(n)
            } else {
                Err(ScenarioError::invalid(
                    "plant.tip_link",
                    format!(
                        "the chain has {n} movable joints; scenarios support 1 to {} (lock \
                         joints with `locked_joints`, or choose another tip)",
                        crate::schema::MAX_JOINTS
                    ),
                ))
            }
        }
    }
}

/// The joint names: the URDF's, or `joint_1`, `joint_2` for the two-link arm.
pub(crate) fn joint_names(s: &Scenario) -> Result<Vec<String>, ScenarioError> {
    match s.plant.model {
        PlantModel::Urdf => Ok(chain_description(s, Role::Plant)?.0.joint_names),
        _ => Ok(vec!["joint_1".to_owned(), "joint_2".to_owned()]),
    }
}

/// The chain of `role` as a `SerialChain<N>`.
fn chain<const N: usize>(s: &Scenario, role: Role) -> Result<SerialChain<N>, ScenarioError> {
    let (d, env) = chain_description(s, role)?;
    if d.dof() != N {
        let what = if role == Role::Nominal {
            "the nominal URDF"
        } else {
            "the URDF"
        };
        return Err(ScenarioError::invalid(
            if role == Role::Nominal && s.nominal.urdf.is_some() {
                "nominal.urdf"
            } else {
                "plant.urdf"
            },
            format!(
                "{what} chain has {} movable joints, expected N = {N}",
                d.dof()
            ),
        ));
    }
    let friction = s.plant.urdf.as_ref().is_some_and(|u| u.friction);
    d.build::<N>(env)
        .map(|c| c.with_friction(friction))
        .map_err(|e| urdf_error(s, role, &e))
}

fn two_link_only<const N: usize>(what: &str) -> Result<(), ScenarioError> {
    if N == 2 {
        Ok(())
    } else {
        Err(ScenarioError::invalid(
            what,
            format!("the paper's two-link arm has N = 2 joints, not {N}"),
        ))
    }
}

/// The true plant for `N` joints.
pub(crate) fn plant_model<const N: usize>(s: &Scenario) -> Result<Model<N>, ScenarioError> {
    match s.plant.model {
        PlantModel::Underwater => {
            two_link_only::<N>("plant.model")?;
            let (_, p) = crate::build::plant(s)?;
            UnderwaterTwoLink::new(p)
                .map(Model::Underwater)
                .map_err(|e| ScenarioError::invalid("plant", e.to_string()))
        }
        PlantModel::Rigid => {
            two_link_only::<N>("plant.model")?;
            let (_, p) = crate::build::plant(s)?;
            TwoLinkArm::new(p)
                .map(Model::Rigid)
                .map_err(|e| ScenarioError::invalid("plant", e.to_string()))
        }
        PlantModel::Urdf => Ok(Model::Chain(Box::new(chain::<N>(s, Role::Plant)?))),
    }
}

/// The nominal model for `N` joints.
pub(crate) fn nominal_model<const N: usize>(s: &Scenario) -> Result<Model<N>, ScenarioError> {
    if s.plant.model == PlantModel::Urdf {
        let c = chain::<N>(s, Role::Nominal)?;
        return Ok(Model::Chain(Box::new(match s.nominal.model {
            Some(PlantModel::Rigid) => c.rigid().map_err(|e| {
                ScenarioError::invalid(
                    "nominal.model",
                    format!("the chain without hydrodynamics is not a valid model: {e}"),
                )
            })?,
            _ => c,
        })));
    }
    two_link_only::<N>("plant.model")?;
    let (model, p) = crate::build::nominal(s)?;
    let built = match model {
        PlantModel::Underwater => UnderwaterTwoLink::new(p).map(Model::Underwater),
        _ => TwoLinkArm::new(p).map(Model::Rigid),
    };
    built.map_err(|e| ScenarioError::invalid("nominal", e.to_string()))
}

/// The URDF's effort limits, one per joint.
pub(crate) fn urdf_effort_limits<const N: usize>(
    s: &Scenario,
    path: &str,
) -> Result<Vector<N>, ScenarioError> {
    if s.plant.model != PlantModel::Urdf {
        return Err(ScenarioError::invalid(
            path,
            "`\"urdf\"` takes the effort limits of a URDF; this plant is not `model = \"urdf\"`",
        ));
    }
    let (d, _) = chain_description(s, Role::Plant)?;
    let mut out = Vector::<N>::zeros();
    for (i, slot) in out.iter_mut().enumerate() {
        let effort = d.limits.get(i).and_then(|l| l.effort);
        match effort {
            Some(e) if e.is_finite() && e > 0.0 => *slot = e,
            _ => {
                let name = d.joint_names.get(i).map_or("?", String::as_str);
                return Err(ScenarioError::invalid(
                    path,
                    format!(
                        "joint `{name}` has no positive `<limit effort>` in the URDF; give the \
                         limits as numbers instead"
                    ),
                ));
            }
        }
    }
    Ok(out)
}
