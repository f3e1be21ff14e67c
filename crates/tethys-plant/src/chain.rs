//! Serial chains of `N` joints with full rigid inertias, added mass, buoyancy, Morison drag and a
//! current: [`SerialChain`], the plant model of a real underwater arm.
//!
//! # The model
//!
//! Each link is moved by one revolute or prismatic joint with an arbitrary axis and placement,
//! and carries a rigid inertia (mass, centre of mass, 3 × 3 inertia) and, optionally,
//! hydrodynamics ([`LinkHydrodynamics`]). The equations of motion are those of eq. (1), with the
//! hydrodynamic torque on the left-hand side as for the paper's arm:
//!
//! ```text
//! (M_RB(q) + M_A(q)) q̈ + C(q, q̇) q̇ + G(q) + τ_B(q) + τ_D(q, q̇) + τ_f(q̇) = τ + τ_edis
//! ```
//!
//! - **Rigid body and added mass.** The kinetic energy is `½ Σ νᵢᵀ (I_RB,i + I_A,i) νᵢ` over the
//!   links' spatial velocities `νᵢ`. Each cylinder contributes, about its centre and in its own
//!   axes, the strip-theory added mass: `m⊥ = C_a ρ π (D/2)² L` for translation normal to the axis,
//!   `m⊥ L²/12` for rotation about the normal axes, the optional axial added mass for translation
//!   along the axis, and nothing for rotation about it. The Newton–Euler equation of a link is then
//!   Kirchhoff's, `f = I a + ν ×* (I ν)`, so added mass enters `M(q)` and `C(q, q̇)` exactly as
//!   rigid inertia does, with the absolute (not the relative) velocity.
//! - **Gravity and buoyancy.** Added mass has no weight: `G(q)` is the gradient of the rigid
//!   masses' potential energy `−Σ mᵢ g⃗·cᵢ`, and the buoyancy `τ_B(q)`, the force `−ρ Vᵢ g⃗` at the
//!   centre of buoyancy `bᵢ`, is the gradient of `+Σ ρ Vᵢ g⃗·bᵢ`.
//! - **Drag** (Morison, normal component, strip theory; eq. (A1) for the paper's arm). On a
//!   cylinder, `u(s)` is the component normal to the axis of the velocity of the point `s` minus
//!   the current, and the force per unit length on the left-hand side is `½ ρ C_D D |u| u`. `u` is
//!   affine in `s`, and the integral is evaluated to a few ulps (see the drag module's notes):
//!   for a planar arm in a planar flow it is the paper's piecewise formula (NOTES 5).
//! - **Current.** A uniform, steady current `V_c` (world frame) enters the drag only, through the
//!   relative velocity. **Left out:** the Froude–Krylov force of an accelerating or non-uniform
//!   flow, and the added-mass terms of the relative velocity (`M_A` acts on the absolute
//!   acceleration and velocity). For a steady uniform current and slender links these are small;
//!   a model that needs them is outside this one.
//! - **Friction** (URDF `<dynamics damping friction>`), `τ_f = b q̇ + f_c sign(q̇)`, applied only
//!   after [`SerialChain::with_friction`]`(true)`.
//!
//! With `ρ = 0` ([`Environment::air`]) the hydrodynamics are off whatever the links carry.
//!
//! # The algorithms
//!
//! All in Plücker coordinates with world axes about the first joint (so a base far from the
//! world origin costs no precision), with static sizes and no allocation:
//! - `M(q)` by the composite-rigid-body algorithm;
//! - the bias `C(q, q̇) q̇ + G + τ_B + τ_D + τ_f` and [`Dynamics::inverse_dynamics`] by the
//!   recursive Newton–Euler algorithm (not the trait's default `M q̈ + h`);
//! - `C(q, q̇)` itself as the Christoffel-consistent matrix `C_ij = Σ_k Γ_ijk q̇_k`, by the body-level
//!   factorisation of Echeandia and Wensing (2021, arXiv 2010.01033, Algorithm 1); `Ṁ − 2C` is
//!   skew-symmetric;
//! - [`Dynamics::forward_dynamics`] as `M⁻¹ (τ − h)` by Cholesky, with the kinematics and the
//!   world-frame inertias shared between `M` and `h`.
//!
//! # Example
//!
//! The paper's arm as a chain equals [`UnderwaterTwoLink`](crate::UnderwaterTwoLink):
//!
//! ```
//! use tethys_core::Vector;
//! use tethys_plant::{Dynamics, SerialChain, TwoLinkParams, UnderwaterTwoLink};
//!
//! let chain = SerialChain::<2>::two_link_paper(&TwoLinkParams::paper(), true)?;
//! let arm = UnderwaterTwoLink::paper();
//! let (q, qd) = (Vector::<2>::new(0.3, -0.7), Vector::<2>::new(0.8, -1.1));
//! let tau = Vector::<2>::new(5.0, -2.0);
//! let a = chain.forward_dynamics(&q, &qd, &tau)?;
//! let b = arm.forward_dynamics(&q, &qd, &tau)?;
//! assert!((a - b).amax() < 1e-12 * b.amax());
//! # Ok::<(), tethys_plant::Error>(())
//! ```

mod drag;
mod model;
pub(crate) mod spatial;

pub use model::{
    ChainLink, Cylinder, Environment, Joint, JointFriction, JointKind, LinkHydrodynamics,
    MAX_CYLINDERS_PER_LINK, Mat3, Placement, RigidInertia, Vec3,
};

use crate::{Dynamics, Error, TwoLinkParams};
use spatial::{
    Force, Inertia, Motion, force_cross_bar_matrix, force_cross_matrix, motion_cross_matrix, skew,
};
use tethys_core::{Matrix, Vector, math};

/// One cylinder as the drag evaluation uses it.
#[derive(Clone, Copy, Debug, PartialEq)]
struct DragStrip {
    /// `½ ρ C_D D`.
    k: f64,
    origin: Vec3,
    axis: Vec3,
    length: f64,
}

/// What the recursions need of one link, precomputed once in [`SerialChain::new`].
#[derive(Clone, Copy, Debug, PartialEq)]
struct LinkData {
    kind: JointKind,
    /// The joint placement in the parent frame.
    rotation: Mat3,
    translation: Vec3,
    /// The unit axis in the joint frame.
    axis: Vec3,
    /// `a aᵀ` and `[a]×` of the axis, for Rodrigues' formula.
    axis_outer: Mat3,
    axis_skew: Mat3,
    /// The rigid mass, its first moment `m c` and the rotational inertia about the centre.
    mass: f64,
    first_moment: Vec3,
    inertia_com: Mat3,
    /// The added-mass inertia about the link origin, in the link frame (`None`: no added mass).
    added: Option<Inertia>,
    /// `ρ V` and the centre of buoyancy.
    buoyant_mass: f64,
    center_of_buoyancy: Vec3,
    strips: [DragStrip; MAX_CYLINDERS_PER_LINK],
    strip_count: usize,
    friction: JointFriction,
}

/// A fixed-base serial chain of `N` revolute or prismatic joints, with full rigid inertias and
/// optional hydrodynamics (added mass, buoyancy, Morison drag, a uniform current) and joint
/// friction. See the [module documentation](self) for the model and the algorithms.
///
/// Build one from `N` [`ChainLink`]s and an [`Environment`] with [`new`](Self::new), which
/// validates every field once; evaluations never allocate and never panic. The URDF loader
/// (`tethys_plant::urdf`, feature `urdf`) builds one from a robot description.
///
/// ```
/// use tethys_core::Vector;
/// use tethys_plant::chain::{ChainLink, Environment, Joint, Placement, RigidInertia, Vec3};
/// use tethys_plant::{Dynamics, SerialChain};
///
/// // A 1-joint pendulum: a 2 kg point mass 0.5 m along x, rotating about z, gravity along −y.
/// let link = ChainLink::new(
///     Joint::revolute(Placement::identity(), Vec3::z()),
///     RigidInertia::point_mass(2.0, Vec3::new(0.5, 0.0, 0.0)),
/// );
/// let env = Environment { gravity: Vec3::new(0.0, -9.81, 0.0), ..Environment::air() };
/// let pendulum = SerialChain::new([link], env)?;
/// let q = Vector::<1>::new(0.0);
/// assert!((pendulum.mass_matrix(&q)[0] - 0.5).abs() < 1e-15); // m l²
/// assert!((pendulum.gravity(&q)[0] - 2.0 * 9.81 * 0.5).abs() < 1e-12); // m g l cos q
/// # Ok::<(), tethys_plant::Error>(())
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct SerialChain<const N: usize> {
    links: [ChainLink; N],
    data: [LinkData; N],
    env: Environment,
    /// Whether ρ > 0 and some link carries hydrodynamics.
    hydro_on: bool,
    friction_on: bool,
    /// The world position of the first joint. The recursions work about that point (the joint
    /// space dynamics of a fixed base do not depend on where it is, gravity and current being
    /// uniform), so that a base far from the world origin costs no precision.
    base_offset: Vec3,
}

/// The configuration-dependent quantities of one evaluation: link poses, joint axes in the world
/// and world-frame inertias.
struct Kinematics<const N: usize> {
    rot: [Mat3; N],
    pos: [Vec3; N],
    /// The joint motion subspaces `Sᵢ` in world coordinates.
    axes: [Motion; N],
}

/// Whether a new chain applies its joints' friction: no. A URDF's `<dynamics damping
/// friction>` values are read, and act only once [`SerialChain::with_friction`] switches them
/// on (a scenario's `plant.friction`).
pub const FRICTION_BY_DEFAULT: bool = false;

impl<const N: usize> SerialChain<N> {
    /// A chain of the given links in the given environment.
    ///
    /// # Errors
    ///
    /// - [`Error::InvalidLink`] naming the link and the field: a placement that is not a rigid
    ///   transform, an axis that is not a unit vector (to `1e-6`; it is then normalised), an
    ///   inertia that is not physical ([`RigidInertia::physical_error`]), a negative or non-finite
    ///   volume, cylinder dimension or coefficient, a cylinder axis that is not a unit vector, or a
    ///   negative friction coefficient;
    /// - [`Error::InvalidParameter`] for a non-finite gravity or current, or a negative fluid
    ///   density;
    /// - [`Error::JointMovesNoMass`] when a joint moves no inertia about its axis at `q = 0`
    ///   (`M(0)` would be singular).
    pub fn new(links: [ChainLink; N], env: Environment) -> Result<Self, Error> {
        validate_environment(&env)?;
        let mut data = [LinkData::placeholder(); N];
        for (i, link) in links.iter().enumerate() {
            data[i] = LinkData::new(i, link, &env)?;
        }
        let base_offset = data.first().map_or(Vec3::zeros(), |d| d.translation);
        if let Some(first) = data.first_mut() {
            first.translation = Vec3::zeros();
        }
        let hydro_on = data
            .iter()
            .any(|d| d.added.is_some() || d.buoyant_mass != 0.0 || d.strip_count > 0);
        let chain = Self {
            links,
            data,
            env,
            hydro_on,
            friction_on: FRICTION_BY_DEFAULT,
            base_offset,
        };
        chain.check_moves_mass()?;
        Ok(chain)
    }

    /// The paper's two-link arm (Section 4, Table 1) as a chain: point masses at the link tips,
    /// joint axes along z, gravity `(0, −g, 0)`, the buoyancy `V = m/ρ_m` at each tip, and one
    /// drag cylinder along each link with its diameter, `C_D` and `C_a = 0` (no added mass, as
    /// in Remark 2). `submerged = false` gives the arm in air.
    ///
    /// It equals [`UnderwaterTwoLink`](crate::UnderwaterTwoLink) (or
    /// [`TwoLinkArm`](crate::TwoLinkArm) in air) to rounding.
    ///
    /// # Errors
    ///
    /// As [`TwoLinkParams::validate`], and as [`new`](Self::new).
    pub fn two_link_paper(p: &TwoLinkParams, submerged: bool) -> Result<SerialChain<2>, Error> {
        p.validate()?;
        let link = |placement: Placement, mass: f64, len: f64, diameter: f64| {
            let mut hydro = LinkHydrodynamics::buoyancy(mass / p.rho_arm, Vec3::new(len, 0.0, 0.0));
            let mut cylinder = Cylinder::new(Vec3::zeros(), Vec3::x(), len, diameter, p.drag_coeff);
            cylinder.added_mass_coeff = 0.0;
            hydro.add_cylinder(cylinder)?;
            Ok::<_, Error>(
                ChainLink::new(
                    Joint::revolute(placement, Vec3::z()),
                    RigidInertia::point_mass(mass, Vec3::new(len, 0.0, 0.0)),
                )
                .with_hydro(hydro),
            )
        };
        let links = [
            link(Placement::identity(), p.m1, p.l1, p.d1)?,
            link(Placement::translation(p.l1, 0.0, 0.0), p.m2, p.l2, p.d2)?,
        ];
        let env = Environment {
            gravity: Vec3::new(0.0, -p.g, 0.0),
            rho_fluid: if submerged { p.rho_fluid } else { 0.0 },
            current: Vec3::zeros(),
        };
        SerialChain::new(links, env)
    }

    /// The same chain with joint friction applied (`true`) or not (`false`, the default).
    #[must_use]
    pub fn with_friction(mut self, on: bool) -> Self {
        self.friction_on = on;
        self
    }

    /// The same chain in another environment (gravity, fluid density, current).
    ///
    /// # Errors
    ///
    /// As [`new`](Self::new).
    pub fn with_environment(&self, env: Environment) -> Result<Self, Error> {
        let chain = Self::new(self.links, env)?;
        Ok(chain.with_friction(self.friction_on))
    }

    /// The same chain without hydrodynamics (`ρ = 0`, no current): the rigid arm in air, with
    /// the same gravity.
    ///
    /// # Errors
    ///
    /// [`Error::JointMovesNoMass`] when a joint moved only added mass (a massless link carrying a
    /// cylinder), so that the rigid chain's `M` would be singular.
    pub fn rigid(&self) -> Result<Self, Error> {
        self.with_environment(Environment {
            rho_fluid: 0.0,
            current: Vec3::zeros(),
            ..self.env
        })
    }

    /// The links as given.
    #[must_use]
    pub fn links(&self) -> &[ChainLink; N] {
        &self.links
    }

    /// The environment.
    #[must_use]
    pub fn environment(&self) -> &Environment {
        &self.env
    }

    /// Whether joint friction is applied.
    #[must_use]
    pub fn friction_enabled(&self) -> bool {
        self.friction_on
    }

    /// The world-frame pose `(rotation, origin)` of every link frame at `q`.
    #[must_use]
    pub fn link_poses(&self, q: &Vector<N>) -> [(Mat3, Vec3); N] {
        let k = self.kinematics(q);
        core::array::from_fn(|i| (k.rot[i], k.pos[i] + self.base_offset))
    }

    /// The rigid bodies' potential energy `−Σ mᵢ g⃗·cᵢ`, J; [`Dynamics::gravity`] is its
    /// gradient.
    #[must_use]
    pub fn gravity_potential(&self, q: &Vector<N>) -> f64 {
        let k = self.kinematics(q);
        (0..N)
            .map(|i| {
                let d = &self.data[i];
                let h = k.rot[i] * d.first_moment + (k.pos[i] + self.base_offset) * d.mass;
                -self.env.gravity.dot(&h)
            })
            .sum()
    }

    /// The buoyancy's potential energy `+Σ ρ Vᵢ g⃗·bᵢ`, J; [`buoyancy_torque`](Self::buoyancy_torque)
    /// is its gradient.
    #[must_use]
    pub fn buoyancy_potential(&self, q: &Vector<N>) -> f64 {
        if !self.hydro_on {
            return 0.0;
        }
        let k = self.kinematics(q);
        (0..N)
            .map(|i| {
                let d = &self.data[i];
                let b = k.rot[i] * d.center_of_buoyancy + k.pos[i] + self.base_offset;
                d.buoyant_mass * self.env.gravity.dot(&b)
            })
            .sum()
    }

    /// The kinetic energy `½ q̇ᵀ M(q) q̇`, added mass included, J.
    #[must_use]
    pub fn kinetic_energy(&self, q: &Vector<N>, qd: &Vector<N>) -> f64 {
        0.5 * qd.dot(&(self.mass_matrix(q) * qd))
    }

    /// The buoyancy torque `τ_B(q)` on the left-hand side of eq. (1), N·m: `−G` of point masses
    /// `ρ Vᵢ` at the centres of buoyancy.
    #[must_use]
    pub fn buoyancy_torque(&self, q: &Vector<N>) -> Vector<N> {
        if !self.hydro_on {
            return Vector::zeros();
        }
        let k = self.kinematics(q);
        let wrenches: [Force; N] = core::array::from_fn(|i| self.buoyancy_wrench(&k, i));
        project(&k, &wrenches)
    }

    /// The drag torque `τ_D(q, q̇)` on the left-hand side of eq. (1), N·m. With no current,
    /// `q̇ᵀ τ_D ≥ 0`.
    #[must_use]
    pub fn drag_torque(&self, q: &Vector<N>, qd: &Vector<N>) -> Vector<N> {
        if !self.hydro_on {
            return Vector::zeros();
        }
        let k = self.kinematics(q);
        let nu = velocities(&k, qd);
        let wrenches: [Force; N] = core::array::from_fn(|i| self.drag_wrench(&k, i, &nu[i]));
        project(&k, &wrenches)
    }

    /// The Coriolis and centrifugal torque `C(q, q̇) q̇`, N·m, by the RNEA (cheaper than forming
    /// `C`).
    #[must_use]
    pub fn coriolis_torque(&self, q: &Vector<N>, qd: &Vector<N>) -> Vector<N> {
        let k = self.kinematics(q);
        let inertia = self.world_inertias(&k);
        self.rnea(&k, &inertia, qd, None, false)
    }

    /// Checks that every joint moves inertia about its axis at `q = 0`. (`M(q)` can still be
    /// singular at other configurations, for example when a point mass passes through the axis of
    /// the only joint that moves it; [`Dynamics::forward_dynamics`] then returns
    /// [`Error::MassMatrixNotPositiveDefinite`].)
    fn check_moves_mass(&self) -> Result<(), Error> {
        let m = self.mass_matrix(&Vector::zeros());
        let scale = m.diagonal().amax();
        for i in 0..N {
            if !(m[(i, i)] > 1e-12 * scale && m[(i, i)].is_finite()) || scale <= 0.0 {
                return Err(Error::JointMovesNoMass { joint: i });
            }
        }
        // Every joint moves something, but maybe not independently (two joints with the same
        // effect): report the first joint whose pivot of the Cholesky factorisation fails.
        if let Some(joint) = first_failing_pivot(&m) {
            return Err(Error::JointMovesNoMass { joint });
        }
        Ok(())
    }

    /// Link poses (relative to the first joint's position, `base_offset`) and joint axes at `q`.
    #[inline]
    fn kinematics(&self, q: &Vector<N>) -> Kinematics<N> {
        let mut rot = [Mat3::identity(); N];
        let mut pos = [Vec3::zeros(); N];
        let mut axes = [Motion::zero(); N];
        let mut parent_rot = Mat3::identity();
        let mut parent_pos = Vec3::zeros();
        for i in 0..N {
            let d = &self.data[i];
            let joint_rot = parent_rot * d.rotation;
            let joint_pos = parent_pos + parent_rot * d.translation;
            let z = joint_rot * d.axis;
            match d.kind {
                JointKind::Revolute => {
                    let (s, c) = math::sin_cos(q[i]);
                    // Rodrigues: Rot(a, q) = c 1 + s [a]× + (1 − c) a aᵀ.
                    let local =
                        Mat3::from_diagonal_element(c) + d.axis_skew * s + d.axis_outer * (1.0 - c);
                    rot[i] = joint_rot * local;
                    pos[i] = joint_pos;
                    axes[i] = Motion {
                        ang: z,
                        lin: joint_pos.cross(&z),
                    };
                }
                JointKind::Prismatic => {
                    rot[i] = joint_rot;
                    pos[i] = joint_pos + z * q[i];
                    axes[i] = Motion {
                        ang: Vec3::zeros(),
                        lin: z,
                    };
                }
            }
            parent_rot = rot[i];
            parent_pos = pos[i];
        }
        Kinematics { rot, pos, axes }
    }

    /// Every link's spatial inertia (rigid plus added) about the world origin in world axes.
    #[inline]
    fn world_inertias(&self, k: &Kinematics<N>) -> [Inertia; N] {
        core::array::from_fn(|i| {
            let d = &self.data[i];
            let r = &k.rot[i];
            let p = &k.pos[i];
            // Rigid part: first moment h = m c_w and the rotational inertia about the world
            // origin, I_o = R I_c Rᵀ + m [c_w]×[c_w]×ᵀ.
            let c_rel = r * d.first_moment;
            let h = c_rel + p * d.mass;
            let mut i_o = r * d.inertia_com * r.transpose();
            if d.mass > 0.0 {
                let cw = h / d.mass;
                let cx = skew(&cw);
                i_o += cx * cx.transpose() * d.mass;
            }
            let rigid = Inertia::rigid(d.mass, &h, i_o);
            match (&d.added, self.hydro_on) {
                (Some(added), true) => rigid.plus(&added.expressed_in_world(r, p)),
                _ => rigid,
            }
        })
    }

    /// The gravity wrench of link `i` on the left-hand side: `(−h × g⃗, −m g⃗)`.
    #[inline(always)]
    fn gravity_wrench(&self, k: &Kinematics<N>, i: usize) -> Force {
        let d = &self.data[i];
        let g = &self.env.gravity;
        let h = k.rot[i] * d.first_moment + k.pos[i] * d.mass;
        Force {
            ang: -h.cross(g),
            lin: -g * d.mass,
        }
    }

    /// The buoyancy wrench of link `i` on the left-hand side: `(ρV b × g⃗, ρV g⃗)`.
    #[inline(always)]
    fn buoyancy_wrench(&self, k: &Kinematics<N>, i: usize) -> Force {
        let d = &self.data[i];
        if d.buoyant_mass == 0.0 {
            return Force::zero();
        }
        let g = &self.env.gravity;
        let b = (k.rot[i] * d.center_of_buoyancy + k.pos[i]) * d.buoyant_mass;
        Force {
            ang: b.cross(g),
            lin: g * d.buoyant_mass,
        }
    }

    /// The drag wrench of link `i` on the left-hand side, given its spatial velocity.
    #[inline(always)]
    fn drag_wrench(&self, k: &Kinematics<N>, i: usize, nu: &Motion) -> Force {
        let d = &self.data[i];
        let mut total = Force::zero();
        if d.strip_count == 0 {
            return total;
        }
        // The velocity of the body point at the world origin, relative to the fluid.
        let rel = nu.lin - self.env.current;
        for strip in &d.strips[..d.strip_count] {
            let origin = k.rot[i] * strip.origin + k.pos[i];
            let axis = k.rot[i] * strip.axis;
            let (moment, force) =
                drag::cylinder_wrench(strip.k, &origin, &axis, strip.length, &nu.ang, &rel);
            total.ang += moment;
            total.lin += force;
        }
        total
    }

    /// The RNEA: `M q̈ + C q̇` (with `qdd`, or `C q̇` alone), plus the gravity, hydrodynamic and
    /// friction terms when `external` is set.
    #[inline]
    fn rnea(
        &self,
        k: &Kinematics<N>,
        inertia: &[Inertia; N],
        qd: &Vector<N>,
        qdd: Option<&Vector<N>>,
        external: bool,
    ) -> Vector<N> {
        let mut forces = [Force::zero(); N];
        let mut nu = Motion::zero();
        let mut acc = Motion::zero();
        for i in 0..N {
            let s = &k.axes[i];
            let s_dot = nu.cross_motion(s);
            nu = nu.plus(&s.scaled(qd[i]));
            acc = acc.plus(&s_dot.scaled(qd[i]));
            if let Some(qdd) = qdd {
                acc = acc.plus(&s.scaled(qdd[i]));
            }
            let momentum = inertia[i].mul(&nu);
            let mut f = inertia[i].mul(&acc).plus(&nu.cross_force(&momentum));
            if external {
                f = f.plus(&self.gravity_wrench(k, i));
                if self.hydro_on {
                    f = f
                        .plus(&self.buoyancy_wrench(k, i))
                        .plus(&self.drag_wrench(k, i, &nu));
                }
            }
            forces[i] = f;
        }
        let mut tau = project(k, &forces);
        if external && self.friction_on {
            tau += self.friction_torque(qd);
        }
        tau
    }

    fn friction_torque(&self, qd: &Vector<N>) -> Vector<N> {
        Vector::from_fn(|i, _| {
            let f = &self.data[i].friction;
            f.viscous * qd[i] + f.coulomb * tethys_core::sign(qd[i])
        })
    }

    /// The CRBA: `M_ij = Sᵢ · (IC_max(i,j) S_j)`, with `IC_k` the composite inertia of links
    /// `k..N`.
    #[inline]
    fn crba(&self, k: &Kinematics<N>, inertia: &[Inertia; N]) -> Matrix<N> {
        let mut m = Matrix::<N>::zeros();
        let mut composite = Inertia::zero();
        for j in (0..N).rev() {
            composite = composite.plus(&inertia[j]);
            let f = composite.mul(&k.axes[j]);
            for i in 0..=j {
                let v = k.axes[i].dot(&f);
                m[(i, j)] = v;
                m[(j, i)] = v;
            }
        }
        m
    }
}

/// The index of the first non-positive pivot of the Cholesky factorisation of `m`, if any (a
/// relative threshold of `1e-12` of the diagonal).
fn first_failing_pivot<const N: usize>(m: &Matrix<N>) -> Option<usize> {
    let mut l = Matrix::<N>::zeros();
    for j in 0..N {
        let mut d = m[(j, j)];
        for k in 0..j {
            d -= l[(j, k)] * l[(j, k)];
        }
        if d.is_nan() || d <= 1e-12 * m[(j, j)] {
            return Some(j);
        }
        let d = math::sqrt(d);
        l[(j, j)] = d;
        for i in j + 1..N {
            let mut v = m[(i, j)];
            for k in 0..j {
                v -= l[(i, k)] * l[(j, k)];
            }
            l[(i, j)] = v / d;
        }
    }
    None
}

/// The joint torques of per-link wrenches: `τᵢ = Sᵢ · Σ_{k ≥ i} f_k`.
#[inline]
fn project<const N: usize>(k: &Kinematics<N>, wrenches: &[Force; N]) -> Vector<N> {
    let mut tau = Vector::<N>::zeros();
    let mut total = Force::zero();
    for i in (0..N).rev() {
        total = total.plus(&wrenches[i]);
        tau[i] = k.axes[i].dot(&total);
    }
    tau
}

/// The links' spatial velocities `νᵢ = Σ_{k ≤ i} S_k q̇_k`.
#[inline]
fn velocities<const N: usize>(k: &Kinematics<N>, qd: &Vector<N>) -> [Motion; N] {
    let mut nu = [Motion::zero(); N];
    let mut acc = Motion::zero();
    for i in 0..N {
        acc = acc.plus(&k.axes[i].scaled(qd[i]));
        nu[i] = acc;
    }
    nu
}

impl<const N: usize> Dynamics<N> for SerialChain<N> {
    /// `M(q)`, added mass included, by the CRBA.
    fn mass_matrix(&self, q: &Vector<N>) -> Matrix<N> {
        let k = self.kinematics(q);
        let inertia = self.world_inertias(&k);
        self.crba(&k, &inertia)
    }

    /// The Christoffel-consistent `C(q, q̇)` (Echeandia and Wensing's factorisation): in world
    /// coordinates `C_ij = Sᵢᵀ (IC_m Ṡ_j + BC_m S_j)`, `m = max(i, j)`, with `IC_m` and `BC_m` the
    /// sums over links `k ≥ m` of `I_k` and
    /// `B_k = ½ ((ν_k ×*) I_k − I_k (ν_k ×) + (I_k ν_k) ×̄*)`.
    fn coriolis_matrix(&self, q: &Vector<N>, qd: &Vector<N>) -> Matrix<N> {
        let k = self.kinematics(q);
        let inertia = self.world_inertias(&k);
        let nu = velocities(&k, qd);
        // Ṡ_j = ν_j ×ₘ S_j, and the axes as 6-vectors.
        let s: [nalgebra::Vector6<f64>; N] = core::array::from_fn(|j| k.axes[j].to_vector());
        let s_dot: [nalgebra::Vector6<f64>; N] =
            core::array::from_fn(|j| nu[j].cross_motion(&k.axes[j]).to_vector());
        let mut c = Matrix::<N>::zeros();
        let mut ic = nalgebra::Matrix6::<f64>::zeros();
        let mut bc = nalgebra::Matrix6::<f64>::zeros();
        for m in (0..N).rev() {
            let i_m = inertia[m].to_matrix();
            let momentum = inertia[m].mul(&nu[m]);
            let b_m = (force_cross_matrix(&nu[m]) * i_m - i_m * motion_cross_matrix(&nu[m])
                + force_cross_bar_matrix(&momentum))
                * 0.5;
            ic += i_m;
            bc += b_m;
            // Column m, rows i ≤ m: Sᵢᵀ (IC_m Ṡ_m + BC_m S_m).
            let w = ic * s_dot[m] + bc * s[m];
            for i in 0..=m {
                c[(i, m)] = s[i].dot(&w);
            }
            // Row m, columns j < m: S_mᵀ (IC_m Ṡ_j + BC_m S_j).
            let p = ic * s[m];
            let r = bc.tr_mul(&s[m]);
            for j in 0..m {
                c[(m, j)] = p.dot(&s_dot[j]) + r.dot(&s[j]);
            }
        }
        c
    }

    /// `G(q)`, the rigid masses' weight only (added mass has none).
    fn gravity(&self, q: &Vector<N>) -> Vector<N> {
        let k = self.kinematics(q);
        let wrenches: [Force; N] = core::array::from_fn(|i| self.gravity_wrench(&k, i));
        project(&k, &wrenches)
    }

    /// `τ_w = τ_B + τ_D`.
    fn hydrodynamics(&self, q: &Vector<N>, qd: &Vector<N>) -> Vector<N> {
        if !self.hydro_on {
            return Vector::zeros();
        }
        let k = self.kinematics(q);
        let nu = velocities(&k, qd);
        let wrenches: [Force; N] = core::array::from_fn(|i| {
            self.buoyancy_wrench(&k, i)
                .plus(&self.drag_wrench(&k, i, &nu[i]))
        });
        project(&k, &wrenches)
    }

    /// `τ_f = b q̇ + f_c sign(q̇)` when switched on, else zero.
    fn friction(&self, _q: &Vector<N>, qd: &Vector<N>) -> Vector<N> {
        if self.friction_on {
            self.friction_torque(qd)
        } else {
            Vector::zeros()
        }
    }

    /// `C q̇ + G + τ_B + τ_D + τ_f` in one RNEA pass.
    fn bias(&self, q: &Vector<N>, qd: &Vector<N>) -> Vector<N> {
        let k = self.kinematics(q);
        let inertia = self.world_inertias(&k);
        self.rnea(&k, &inertia, qd, None, true)
    }

    fn mass_and_bias(&self, q: &Vector<N>, qd: &Vector<N>) -> (Matrix<N>, Vector<N>) {
        let k = self.kinematics(q);
        let inertia = self.world_inertias(&k);
        (
            self.crba(&k, &inertia),
            self.rnea(&k, &inertia, qd, None, true),
        )
    }

    /// The RNEA with `q̈`: `τ = M q̈ + C q̇ + G + τ_B + τ_D + τ_f` in one pass.
    fn inverse_dynamics(&self, q: &Vector<N>, qd: &Vector<N>, qdd: &Vector<N>) -> Vector<N> {
        let k = self.kinematics(q);
        let inertia = self.world_inertias(&k);
        self.rnea(&k, &inertia, qd, Some(qdd), true)
    }
}

fn validate_environment(env: &Environment) -> Result<(), Error> {
    let bad = |field: &'static str, value: f64, reason: &'static str| {
        Err(Error::InvalidParameter {
            field,
            value,
            reason,
        })
    };
    for (field, v) in [
        ("gravity.x", env.gravity.x),
        ("gravity.y", env.gravity.y),
        ("gravity.z", env.gravity.z),
    ] {
        if !v.is_finite() {
            return bad(field, v, "must be finite");
        }
    }
    for (field, v) in [
        ("current.x", env.current.x),
        ("current.y", env.current.y),
        ("current.z", env.current.z),
    ] {
        if !v.is_finite() {
            return bad(field, v, "must be finite");
        }
    }
    if !(env.rho_fluid.is_finite() && env.rho_fluid >= 0.0) {
        return bad(
            "rho_fluid",
            env.rho_fluid,
            "must be non-negative and finite",
        );
    }
    Ok(())
}

fn is_unit(v: &Vec3) -> bool {
    v.iter().all(|x| x.is_finite()) && (v.norm() - 1.0).abs() < 1e-6
}

fn non_negative(x: f64) -> bool {
    x.is_finite() && x >= 0.0
}

impl LinkData {
    fn placeholder() -> Self {
        let blank = DragStrip {
            k: 0.0,
            origin: Vec3::zeros(),
            axis: Vec3::x(),
            length: 0.0,
        };
        Self {
            kind: JointKind::Revolute,
            rotation: Mat3::identity(),
            translation: Vec3::zeros(),
            axis: Vec3::z(),
            axis_outer: Mat3::zeros(),
            axis_skew: Mat3::zeros(),
            mass: 0.0,
            first_moment: Vec3::zeros(),
            inertia_com: Mat3::zeros(),
            added: None,
            buoyant_mass: 0.0,
            center_of_buoyancy: Vec3::zeros(),
            strips: [blank; MAX_CYLINDERS_PER_LINK],
            strip_count: 0,
            friction: JointFriction::default(),
        }
    }

    fn new(i: usize, link: &ChainLink, env: &Environment) -> Result<Self, Error> {
        let bad = |field: &'static str, reason: &'static str| {
            Err(Error::InvalidLink {
                link: i,
                field,
                reason,
            })
        };
        let joint = &link.joint;
        if !joint.placement.is_valid() {
            return bad(
                "joint.placement",
                "must be finite with an orthonormal rotation of determinant +1",
            );
        }
        if !is_unit(&joint.axis) {
            return bad("joint.axis", "must be a finite unit vector");
        }
        if let Some(reason) = link.inertia.physical_error() {
            return bad("inertia", reason);
        }
        let f = &link.friction;
        if !non_negative(f.viscous) {
            return bad("friction.viscous", "must be non-negative and finite");
        }
        if !non_negative(f.coulomb) {
            return bad("friction.coulomb", "must be non-negative and finite");
        }
        let h = &link.hydro;
        if !non_negative(h.volume) {
            return bad("hydro.volume", "must be non-negative and finite");
        }
        if !h.center_of_buoyancy.iter().all(|x| x.is_finite()) {
            return bad("hydro.center_of_buoyancy", "must be finite");
        }
        let rho = env.rho_fluid;
        let mut out = Self::placeholder();
        let mut added = Inertia::zero();
        let mut has_added = false;
        for c in h.cylinders() {
            if !c.origin.iter().all(|x| x.is_finite()) {
                return bad("hydro.cylinders.origin", "must be finite");
            }
            if !is_unit(&c.axis) {
                return bad("hydro.cylinders.axis", "must be a finite unit vector");
            }
            if !(c.length.is_finite() && c.length > 0.0) {
                return bad("hydro.cylinders.length", "must be positive and finite");
            }
            if !(c.diameter.is_finite() && c.diameter > 0.0) {
                return bad("hydro.cylinders.diameter", "must be positive and finite");
            }
            if !non_negative(c.drag_coeff) {
                return bad(
                    "hydro.cylinders.drag_coeff",
                    "must be non-negative and finite",
                );
            }
            if !non_negative(c.added_mass_coeff) {
                return bad(
                    "hydro.cylinders.added_mass_coeff",
                    "must be non-negative and finite",
                );
            }
            if !non_negative(c.axial_added_mass) {
                return bad(
                    "hydro.cylinders.axial_added_mass",
                    "must be non-negative and finite",
                );
            }
            let axis = c.axis.normalize();
            if c.drag_coeff > 0.0 && rho > 0.0 {
                out.strips[out.strip_count] = DragStrip {
                    k: 0.5 * rho * c.drag_coeff * c.diameter,
                    origin: c.origin,
                    axis,
                    length: c.length,
                };
                out.strip_count += 1;
            }
            let normal_mass = c.added_mass_coeff * rho * c.volume();
            if (normal_mass > 0.0 || c.axial_added_mass > 0.0) && rho > 0.0 {
                added = added.plus(&cylinder_added_mass(
                    normal_mass,
                    c.axial_added_mass,
                    c.length,
                    &axis,
                    &(c.origin + axis * (0.5 * c.length)),
                ));
                has_added = true;
            }
        }
        let axis = joint.axis.normalize();
        out.kind = joint.kind;
        out.rotation = joint.placement.rotation;
        out.translation = joint.placement.translation;
        out.axis = axis;
        out.axis_outer = axis * axis.transpose();
        out.axis_skew = skew(&axis);
        out.mass = link.inertia.mass;
        out.first_moment = link.inertia.com * link.inertia.mass;
        out.inertia_com = (link.inertia.inertia + link.inertia.inertia.transpose()) * 0.5;
        out.added = has_added.then_some(added);
        out.buoyant_mass = if rho > 0.0 { rho * h.volume } else { 0.0 };
        out.center_of_buoyancy = h.center_of_buoyancy;
        out.friction = *f;
        Ok(out)
    }
}

/// The strip-theory added mass of one cylinder about the link origin, in the link frame: about its
/// centre `c`, `m⊥` for translation normal to the axis, `m_ax` along it, `m⊥ L²/12` for rotation
/// about the normal axes and none about the axis.
fn cylinder_added_mass(
    normal_mass: f64,
    axial_mass: f64,
    length: f64,
    axis: &Vec3,
    center: &Vec3,
) -> Inertia {
    let aa = axis * axis.transpose();
    let normal = Mat3::identity() - aa;
    let about_center = Inertia {
        a: normal * (normal_mass * length * length / 12.0),
        b: Mat3::zeros(),
        d: normal * normal_mass + aa * axial_mass,
    };
    about_center.shifted(&Mat3::identity(), center)
}

#[cfg(test)]
mod tests;
