//! The URDF loader: the paper's arm from `scenarios/arms/`, fixed-joint merging, locked joints,
//! inertial origins, limits and friction, massless frames, the fixed base, mass factors, and one
//! test per error naming its element.

use super::*;
use crate::{Dynamics, TwoLinkParams, UnderwaterTwoLink};
use nalgebra::SMatrix;
use tethys_core::Vector;

// ---------------------------------------------------------------------------------------------
// Helpers: URDF text, states and comparisons.

/// A link with an `<inertial>`: mass, `<origin xyz rpy>` and `ixx ixy ixz iyy iyz izz`.
fn mass_link(name: &str, mass: f64, xyz: [f64; 3], rpy: [f64; 3], i: [f64; 6]) -> String {
    format!(
        r#"<link name="{name}"><inertial><origin xyz="{} {} {}" rpy="{} {} {}"/><mass value="{mass}"/><inertia ixx="{}" ixy="{}" ixz="{}" iyy="{}" iyz="{}" izz="{}"/></inertial>
           <visual><geometry><mesh filename="package://arm/meshes/{name}.dae"/></geometry></visual>
           <collision><geometry><cylinder radius="0.02" length="0.3"/></geometry></collision></link>"#,
        xyz[0], xyz[1], xyz[2], rpy[0], rpy[1], rpy[2], i[0], i[1], i[2], i[3], i[4], i[5]
    )
}

fn point_link(name: &str, mass: f64, xyz: [f64; 3]) -> String {
    mass_link(name, mass, xyz, [0.0; 3], [0.0; 6])
}

/// A massless frame.
fn frame(name: &str) -> String {
    format!(r#"<link name="{name}"/>"#)
}

/// A joint, built up.
struct J {
    name: String,
    kind: String,
    parent: String,
    child: String,
    xyz: [f64; 3],
    rpy: [f64; 3],
    axis: [f64; 3],
    extra: String,
}

impl J {
    fn new(name: &str, kind: &str, parent: &str, child: &str) -> Self {
        Self {
            name: name.into(),
            kind: kind.into(),
            parent: parent.into(),
            child: child.into(),
            xyz: [0.0; 3],
            rpy: [0.0; 3],
            axis: [0.0, 0.0, 1.0],
            extra: String::new(),
        }
    }

    fn at(self, xyz: [f64; 3], rpy: [f64; 3]) -> Self {
        Self { xyz, rpy, ..self }
    }

    fn axis(self, axis: [f64; 3]) -> Self {
        Self { axis, ..self }
    }

    fn extra(self, extra: &str) -> Self {
        Self {
            extra: extra.into(),
            ..self
        }
    }

    fn xml(&self) -> String {
        let (x, r, a) = (self.xyz, self.rpy, self.axis);
        format!(
            r#"<joint name="{}" type="{}"><parent link="{}"/><child link="{}"/><origin xyz="{} {} {}" rpy="{} {} {}"/><axis xyz="{} {} {}"/>{}</joint>"#,
            self.name,
            self.kind,
            self.parent,
            self.child,
            x[0],
            x[1],
            x[2],
            r[0],
            r[1],
            r[2],
            a[0],
            a[1],
            a[2],
            self.extra
        )
    }
}

fn robot(parts: &[String]) -> String {
    format!(
        "<?xml version=\"1.0\"?>\n<robot name=\"test\">\n{}\n<material name=\"blue\"/></robot>",
        parts.join("\n")
    )
}

fn parse(parts: &[String]) -> Urdf {
    Urdf::parse(&robot(parts)).expect("the test URDF parses")
}

fn hydro(text: &str) -> HydroDescription {
    HydroDescription::from_toml_str(text).expect("the test TOML parses")
}

/// The `rpy` of a rotation `Rz(y) Ry(p) Rx(r)` (away from the gimbal lock).
fn rpy_of(r: &Mat3) -> [f64; 3] {
    [
        r[(2, 1)].atan2(r[(2, 2)]),
        (-r[(2, 0)]).asin(),
        r[(1, 0)].atan2(r[(0, 0)]),
    ]
}

fn rot(rpy: [f64; 3]) -> Mat3 {
    Placement::from_xyz_rpy([0.0; 3], rpy).rotation
}

/// A few dozen deterministic states `(q, q̇, τ)`.
fn states<const N: usize>() -> Vec<(Vector<N>, Vector<N>, Vector<N>)> {
    (0..36)
        .map(|k| {
            let k = f64::from(k);
            let q = Vector::<N>::from_fn(|i, _| 2.5 * (0.7 * k + 1.3 * i as f64 + 0.2).sin());
            let qd = Vector::<N>::from_fn(|i, _| 3.0 * (1.1 * k + 0.4 * i as f64).cos());
            let tau = Vector::<N>::from_fn(|i, _| 20.0 * (0.37 * k + i as f64).sin());
            (q, qd, tau)
        })
        .collect()
}

/// The largest absolute difference over the largest absolute reference entry (or over 1 when
/// the reference is zero).
fn rel<const R: usize, const C: usize>(a: &SMatrix<f64, R, C>, b: &SMatrix<f64, R, C>) -> f64 {
    let scale = b.amax();
    (a - b).amax() / if scale > 0.0 { scale } else { 1.0 }
}

/// `M`, `C q̇`, `G`, the hydrodynamics and the forward dynamics agree to `tol` relative.
fn assert_same_dynamics<const N: usize>(
    a: &impl Dynamics<N>,
    b: &impl Dynamics<N>,
    tol: f64,
    what: &str,
) {
    for (q, qd, tau) in states::<N>() {
        let checks = [
            ("M", rel(&a.mass_matrix(&q), &b.mass_matrix(&q))),
            (
                "C q̇",
                rel(
                    &(a.coriolis_matrix(&q, &qd) * qd),
                    &(b.coriolis_matrix(&q, &qd) * qd),
                ),
            ),
            ("G", rel(&a.gravity(&q), &b.gravity(&q))),
            (
                "hydrodynamics",
                rel(&a.hydrodynamics(&q, &qd), &b.hydrodynamics(&q, &qd)),
            ),
            (
                "forward dynamics",
                rel(
                    &a.forward_dynamics(&q, &qd, &tau).expect("a solves"),
                    &b.forward_dynamics(&q, &qd, &tau).expect("b solves"),
                ),
            ),
        ];
        for (name, r) in checks {
            assert!(
                r <= tol,
                "{what}: {name} differs by {r:e} (relative) at q = {q}, q̇ = {qd}"
            );
        }
    }
}

fn water() -> Environment {
    Environment {
        gravity: Vec3::new(0.0, 0.0, -9.81),
        rho_fluid: 1000.0,
        current: Vec3::new(0.2, -0.1, 0.05),
    }
}

fn paper_env() -> Environment {
    Environment {
        gravity: Vec3::new(0.0, -9.8, 0.0),
        rho_fluid: 1000.0,
        current: Vec3::zeros(),
    }
}

const ARMS: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../../scenarios/arms/");

fn paper_files() -> (Urdf, HydroDescription) {
    let urdf = Urdf::from_file(Path::new(&format!("{ARMS}paper-2link.urdf"))).expect("URDF");
    let hydro = HydroDescription::from_file(Path::new(&format!("{ARMS}paper-2link.hydro.toml")))
        .expect("hydro");
    (urdf, hydro)
}

/// An inertia tensor `ixx ixy ixz iyy iyz izz` that is physical and far from diagonal.
const TENSOR: [f64; 6] = [0.03, 0.001, -0.002, 0.035, 0.0015, 0.02];

fn tensor(i: [f64; 6]) -> Mat3 {
    Mat3::new(i[0], i[1], i[2], i[1], i[3], i[4], i[2], i[4], i[5])
}

// ---------------------------------------------------------------------------------------------
// The paper's arm.

#[test]
fn paper_arm_equals_the_two_link_models() {
    let (urdf, hydro) = paper_files();
    assert_eq!(urdf.name(), "paper-2link");
    assert_eq!(urdf.root_link(), "base_link");
    let description = urdf
        .chain(&ChainOptions {
            hydro,
            ..ChainOptions::new("tool0")
        })
        .expect("chain");
    assert_eq!(description.dof(), 2);
    assert_eq!(description.joint_names, ["joint_1", "joint_2"]);
    assert_eq!(description.link_names, ["link_1", "link_2"]);
    assert_eq!(description.limits[1].effort, Some(1000.0));
    assert_eq!(
        description.tip_placement,
        Placement::translation(1.0, 0.0, 0.0)
    );
    let chain = description.build::<2>(paper_env()).expect("build");

    let reference = SerialChain::<2>::two_link_paper(&TwoLinkParams::paper(), true).expect("paper");
    assert_same_dynamics(&chain, &reference, 1e-12, "vs two_link_paper");
    assert_same_dynamics(
        &chain,
        &UnderwaterTwoLink::paper(),
        1e-12,
        "vs UnderwaterTwoLink",
    );
}

#[test]
fn global_mass_factor_scales_every_link() {
    let (urdf, _) = paper_files();
    let options = ChainOptions {
        mass_factor: 0.8,
        ..ChainOptions::new("tool0")
    };
    let env = Environment {
        rho_fluid: 0.0,
        ..paper_env()
    };
    let chain = urdf
        .chain(&options)
        .and_then(|d| d.build::<2>(env))
        .expect("chain");
    let reference =
        SerialChain::<2>::two_link_paper(&TwoLinkParams::paper().with_mass_factor(0.8), false)
            .expect("paper");
    assert_same_dynamics(&chain, &reference, 1e-12, "mass factor 0.8");
}

// ---------------------------------------------------------------------------------------------
// Merging, locking, inertial origins.

/// A 3D two-joint arm whose second link is a rod of 2 kg and 0.8 m along x, either whole or
/// split into two halves joined by a rotated fixed joint; both carry one drag and added-mass
/// cylinder per rod (half).
fn rod_arm(split: bool) -> (Urdf, HydroDescription) {
    let (m, l) = (2.0, 0.8);
    let rod = |mass: f64, len: f64| {
        [
            mass * 1e-4,
            0.0,
            0.0,
            mass * len * len / 12.0,
            0.0,
            mass * len * len / 12.0,
        ]
    };
    let mut parts = vec![
        frame("world"),
        J::new("joint_1", "revolute", "world", "link_1")
            .at([0.0, 0.0, 0.1], [0.0; 3])
            .xml(),
        mass_link("link_1", 1.5, [0.05, 0.02, 0.2], [0.0; 3], TENSOR),
        J::new("joint_2", "revolute", "link_1", "link_2")
            .at([0.0, 0.0, 0.3], [0.1, 0.0, 0.0])
            .axis([0.0, 1.0, 0.0])
            .xml(),
    ];
    let toml_link1 = r#"
        [[hydro]]
        link = "link_1"
        [[hydro.cylinders]]
        origin = [0.0, 0.0, 0.0]
        axis = [0.0, 0.0, 1.0]
        length = 0.3
        diameter = 0.08
        drag_coeff = 1.1
    "#;
    if !split {
        parts.push(mass_link(
            "link_2",
            m,
            [l / 2.0, 0.0, 0.0],
            [0.0; 3],
            rod(m, l),
        ));
        let toml = format!(
            r#"{toml_link1}
            [[hydro]]
            link = "link_2"
            [[hydro.cylinders]]
            origin = [0.0, 0.0, 0.0]
            axis = [1.0, 0.0, 0.0]
            length = {l}
            diameter = 0.05
            drag_coeff = 0.9
            "#
        );
        return (parse(&parts), hydro(&toml));
    }
    // The second half's frame sits at the middle of the rod, rotated by `r`: its com, inertia and
    // cylinder are given in that frame (the inertial origin rotates the inertia back).
    let rpy = [0.3, -0.2, 0.5];
    let rt = rot(rpy).transpose();
    let com_b = rt * Vec3::new(l / 4.0, 0.0, 0.0);
    let axis_b = rt * Vec3::x();
    parts.push(mass_link(
        "link_2",
        m / 2.0,
        [l / 4.0, 0.0, 0.0],
        [0.0; 3],
        rod(m / 2.0, l / 2.0),
    ));
    parts.push(
        J::new("split", "fixed", "link_2", "link_2b")
            .at([l / 2.0, 0.0, 0.0], rpy)
            .xml(),
    );
    parts.push(mass_link(
        "link_2b",
        m / 2.0,
        [com_b.x, com_b.y, com_b.z],
        rpy_of(&rt),
        rod(m / 2.0, l / 2.0),
    ));
    let toml = format!(
        r#"{toml_link1}
        [[hydro]]
        link = "link_2"
        [[hydro.cylinders]]
        origin = [0.0, 0.0, 0.0]
        axis = [1.0, 0.0, 0.0]
        length = {half}
        diameter = 0.05
        drag_coeff = 0.9
        [[hydro]]
        link = "link_2b"
        [[hydro.cylinders]]
        origin = [0.0, 0.0, 0.0]
        axis = [{}, {}, {}]
        length = {half}
        diameter = 0.05
        drag_coeff = 0.9
        "#,
        axis_b.x,
        axis_b.y,
        axis_b.z,
        half = l / 2.0
    );
    (parse(&parts), hydro(&toml))
}

#[test]
fn fixed_halves_merge_into_the_whole_link() {
    let build = |split| {
        let (urdf, hydro) = rod_arm(split);
        let tip = if split { "link_2b" } else { "link_2" };
        let d = urdf
            .chain(&ChainOptions {
                hydro,
                ..ChainOptions::new(tip)
            })
            .expect("chain");
        (d.clone(), d.build::<2>(water()).expect("build"))
    };
    let (whole_d, whole) = build(false);
    let (split_d, split) = build(true);
    assert_eq!(split_d.link_names, ["link_1", "link_2"]);
    assert_eq!(split_d.links[1].hydro.cylinders().len(), 2);
    let (a, b) = (split_d.links[1].inertia, whole_d.links[1].inertia);
    assert!((a.mass - b.mass).abs() < 1e-15);
    assert!((a.com - b.com).amax() < 1e-15, "com {} vs {}", a.com, b.com);
    assert!(
        (a.inertia - b.inertia).amax() < 1e-15,
        "{} vs {}",
        a.inertia,
        b.inertia
    );
    let (h, g) = (&split_d.links[1].hydro, &whole_d.links[1].hydro);
    assert!((h.volume - g.volume).abs() < 1e-18);
    assert!((h.center_of_buoyancy - g.center_of_buoyancy).amax() < 1e-15);
    // The drag integral and the strip-theory added mass are additive along a cylinder.
    assert_same_dynamics(&split, &whole, 1e-12, "split vs whole");
}

/// A three-joint arm whose third joint (`kind`, with `axis` at `xyz rpy`) is movable, or fixed
/// at `fixed_at` (its placement times the motion there), and whose third link carries mass and a
/// cylinder. Two prismatic jaws hang off the third link.
fn wrist_arm(
    kind: &str,
    xyz: [f64; 3],
    rpy: [f64; 3],
    axis: [f64; 3],
    fixed_at: Option<f64>,
) -> Urdf {
    let third = match fixed_at {
        None => J::new("joint_3", kind, "link_2", "link_3")
            .at(xyz, rpy)
            .axis(axis)
            .extra(r#"<limit effort="10" velocity="1" lower="-1" upper="1"/>"#),
        Some(q) => {
            let a = Vec3::from(axis).normalize();
            let jk = if kind == "prismatic" {
                JointKind::Prismatic
            } else {
                JointKind::Revolute
            };
            let p = Placement::from_xyz_rpy(xyz, rpy).compose(&joint_motion(jk, &a, q));
            let t = p.translation;
            J::new("joint_3", "fixed", "link_2", "link_3").at([t.x, t.y, t.z], rpy_of(&p.rotation))
        }
    };
    let jaw = |name: &str, y: f64| {
        [
            J::new(&format!("{name}_joint"), "prismatic", "link_3", name)
                .at([0.1, y, 0.0], [0.0; 3])
                .axis([0.0, y.signum(), 0.0])
                .extra(r#"<limit effort="5" velocity="0.1" lower="0" upper="0.04"/>"#)
                .xml(),
            point_link(name, 0.2, [0.03, 0.0, 0.0]),
        ]
    };
    let mut parts = vec![
        frame("world"),
        J::new("joint_1", "revolute", "world", "link_1").xml(),
        mass_link("link_1", 1.5, [0.05, 0.02, 0.2], [0.0; 3], TENSOR),
        J::new("joint_2", "continuous", "link_1", "link_2")
            .at([0.0, 0.0, 0.3], [0.0, 0.4, 0.0])
            .axis([1.0, 0.0, 0.0])
            .xml(),
        mass_link("link_2", 1.2, [0.0, 0.3, 0.0], [0.2, 0.1, 0.0], TENSOR),
        third.xml(),
        mass_link("link_3", 0.7, [0.05, 0.01, 0.02], [0.0, 0.3, -0.2], TENSOR),
        J::new("tool0_joint", "fixed", "link_3", "tool0")
            .at([0.15, 0.0, 0.0], [0.0; 3])
            .xml(),
        frame("tool0"),
    ];
    parts.extend(jaw("jaw_left", 0.02));
    parts.extend(jaw("jaw_right", -0.02));
    parse(&parts)
}

const WRIST_HYDRO: &str = r#"
    [[hydro]]
    link = "link_2"
    volume = 0.001
    [[hydro.cylinders]]
    origin = [0.0, 0.0, 0.0]
    axis = [0.0, 1.0, 0.0]
    length = 0.5
    diameter = 0.06
    drag_coeff = 1.0
    [[hydro]]
    link = "link_3"
    center_of_buoyancy = [0.05, 0.0, 0.0]
    [[hydro.cylinders]]
    origin = [0.0, 0.0, 0.0]
    axis = [1.0, 0.0, 0.0]
    length = 0.15
    diameter = 0.05
    drag_coeff = 1.2
    axial_added_mass = 0.1
    [[hydro]]
    link = "jaw_left"
    volume = 0.0001
"#;

fn jaws_locked() -> BTreeMap<String, f64> {
    BTreeMap::from([
        ("jaw_left_joint".into(), 0.01),
        ("jaw_right_joint".into(), 0.03),
    ])
}

#[test]
fn a_locked_joint_equals_a_fixed_joint_at_that_position() {
    let cases = [
        (
            "revolute",
            [0.0, 0.5, 0.0],
            [0.1, 0.2, 0.3],
            [1.0, 1.0, 0.0],
            0.7,
        ),
        (
            "continuous",
            [0.0, 0.5, 0.0],
            [0.0, 0.0, 0.0],
            [0.0, 0.0, 1.0],
            -2.1,
        ),
        (
            "prismatic",
            [0.1, 0.4, 0.0],
            [0.0, -0.3, 0.2],
            [0.0, 0.6, 0.8],
            0.12,
        ),
    ];
    for (kind, xyz, rpy, axis, q) in cases {
        let mut locked = jaws_locked();
        locked.insert("joint_3".into(), q);
        let options = ChainOptions {
            locked_joints: locked,
            hydro: hydro(WRIST_HYDRO),
            ..ChainOptions::new("tool0")
        };
        let a = wrist_arm(kind, xyz, rpy, axis, None)
            .chain(&options)
            .expect("locked");
        let b = wrist_arm(kind, xyz, rpy, axis, Some(q))
            .chain(&ChainOptions {
                locked_joints: jaws_locked(),
                ..options.clone()
            })
            .expect("fixed");
        assert_eq!(a.joint_names, ["joint_1", "joint_2"], "{kind}");
        assert!((a.tip_placement.translation - b.tip_placement.translation).amax() < 1e-15);
        let (a, b) = (
            a.build::<2>(water()).expect("a"),
            b.build::<2>(water()).expect("b"),
        );
        assert_same_dynamics(&a, &b, 1e-12, kind);
    }
}

#[test]
fn locked_jaws_merge_into_their_link_and_unlocked_ones_are_a_branch() {
    let urdf = wrist_arm("revolute", [0.0, 0.5, 0.0], [0.0; 3], [0.0, 0.0, 1.0], None);
    // Unlocked jaws hang off link_3.
    let err = urdf.chain(&ChainOptions::new("tool0")).unwrap_err();
    assert_eq!(
        err,
        Error::UrdfBranch {
            joint: "jaw_left_joint".into(),
            link: "link_3".into()
        }
    );
    let options = ChainOptions {
        locked_joints: jaws_locked(),
        hydro: hydro(WRIST_HYDRO),
        ..ChainOptions::new("tool0")
    };
    let d = urdf.chain(&options).expect("locked jaws");
    assert_eq!(d.joint_names, ["joint_1", "joint_2", "joint_3"]);
    let link3 = &d.links[2];
    // 0.7 kg link and two 0.2 kg jaws; the left jaw's volume joins the link's.
    assert!((link3.inertia.mass - 1.1).abs() < 1e-15);
    let cylinder = core::f64::consts::PI * 0.025 * 0.025 * 0.15;
    assert!((link3.hydro.volume - (cylinder + 0.0001)).abs() < 1e-18);
    // The left jaw's centre of buoyancy is its frame origin, (0.1 + 0, 0.02 + 0.01, 0).
    let expected = (Vec3::new(0.05, 0.0, 0.0) * cylinder + Vec3::new(0.1, 0.03, 0.0) * 0.0001)
        / (cylinder + 0.0001);
    assert!((link3.hydro.center_of_buoyancy - expected).amax() < 1e-15);
    assert_eq!(link3.hydro.cylinders()[0].axial_added_mass, 0.1);
    d.build::<3>(water()).expect("build");
}

#[test]
fn inertial_origin_places_the_com_and_rotates_the_tensor() {
    let rpy = [0.4, -0.3, 1.1];
    let com = [0.1, -0.05, 0.2];
    let urdf = parse(&[
        frame("world"),
        J::new("joint_1", "revolute", "world", "link_1").xml(),
        mass_link("link_1", 1.5, com, rpy, TENSOR),
        J::new("joint_2", "revolute", "link_1", "link_2")
            .at([0.2, 0.0, 0.3], [0.0, 0.0, 0.0])
            .axis([0.0, 1.0, 0.0])
            .xml(),
        mass_link("link_2", 0.9, com, rpy, TENSOR),
    ]);
    let d = urdf.chain(&ChainOptions::new("link_2")).expect("chain");
    let r = rot(rpy);
    let inertia = RigidInertia {
        mass: 1.5,
        com: Vec3::from(com),
        inertia: r * tensor(TENSOR) * r.transpose(),
    };
    let by_hand = [
        ChainLink::new(Joint::revolute(Placement::identity(), Vec3::z()), inertia),
        ChainLink::new(
            Joint::revolute(Placement::translation(0.2, 0.0, 0.3), Vec3::y()),
            RigidInertia {
                mass: 0.9,
                ..inertia
            },
        ),
    ];
    for (a, b) in d.links.iter().zip(&by_hand) {
        assert!((a.inertia.com - b.inertia.com).amax() < 1e-16);
        assert!((a.inertia.inertia - b.inertia.inertia).amax() < 1e-16);
        assert_eq!(a.inertia.mass, b.inertia.mass);
    }
    let env = Environment::air();
    let a = d.build::<2>(env).expect("urdf");
    let b = SerialChain::new(by_hand, env).expect("by hand");
    assert_same_dynamics(&a, &b, 1e-13, "inertial origin");
    // And the rotation matters: an unrotated tensor gives another M.
    let q = Vector::<2>::new(0.3, 0.9);
    let unrotated = SerialChain::new(
        by_hand.map(|mut l| {
            l.inertia.inertia = tensor(TENSOR);
            l
        }),
        env,
    )
    .expect("unrotated");
    assert!(rel(&a.mass_matrix(&q), &unrotated.mass_matrix(&q)) > 1e-3);
}

// ---------------------------------------------------------------------------------------------
// Limits, friction, massless frames, the fixed base, mass factors.

#[test]
fn limits_and_friction_are_read() {
    let urdf = parse(&[
        frame("world"),
        J::new("j1", "revolute", "world", "l1")
            .extra(
                r#"<limit effort="87" velocity="2.175" lower="-2.9" upper="2.9"/><dynamics damping="0.5" friction="0.2"/><safety_controller k_velocity="10"/>"#,
            )
            .xml(),
        point_link("l1", 1.0, [0.5, 0.0, 0.0]),
        J::new("j2", "continuous", "l1", "l2")
            .at([0.5, 0.0, 0.0], [0.0; 3])
            .extra(r#"<limit effort="12" velocity="3" lower="-1" upper="1"/><dynamics damping="0.1"/>"#)
            .xml(),
        point_link("l2", 1.0, [0.5, 0.0, 0.0]),
        J::new("j3", "prismatic", "l2", "l3")
            .axis([1.0, 0.0, 0.0])
            .extra(r#"<limit lower="0" upper="0.3"/>"#)
            .xml(),
        point_link("l3", 1.0, [0.0, 0.0, 0.0]),
        J::new("j4", "revolute", "l3", "l4").at([0.0, 0.0, 0.1], [0.0; 3]).xml(),
        point_link("l4", 1.0, [0.2, 0.0, 0.0]),
    ]);
    let d = urdf.chain(&ChainOptions::new("l4")).expect("chain");
    assert_eq!(
        d.limits,
        [
            JointLimits {
                effort: Some(87.0),
                velocity: Some(2.175),
                lower: Some(-2.9),
                upper: Some(2.9)
            },
            // A continuous joint has no position limits.
            JointLimits {
                effort: Some(12.0),
                velocity: Some(3.0),
                lower: None,
                upper: None
            },
            JointLimits {
                effort: None,
                velocity: None,
                lower: Some(0.0),
                upper: Some(0.3)
            },
            JointLimits::default(),
        ]
    );
    assert_eq!(d.links[2].joint.kind, JointKind::Prismatic);
    let friction: Vec<JointFriction> = d.links.iter().map(|l| l.friction).collect();
    assert_eq!(
        friction,
        [
            JointFriction {
                viscous: 0.5,
                coulomb: 0.2
            },
            JointFriction {
                viscous: 0.1,
                coulomb: 0.0
            },
            JointFriction::default(),
            JointFriction::default(),
        ]
    );
    let chain = d.build::<4>(Environment::air()).expect("build");
    let (q, qd) = (Vector::<4>::zeros(), Vector::<4>::new(2.0, -1.0, 0.5, 1.0));
    assert!(!chain.friction_enabled());
    assert_eq!(chain.friction(&q, &qd), Vector::<4>::zeros());
    let chain = chain.with_friction(true);
    let tau_f = chain.friction(&q, &qd);
    assert!((tau_f - Vector::<4>::new(0.5 * 2.0 + 0.2, -0.1, 0.0, 0.0)).amax() < 1e-15);
}

#[test]
fn massless_frames_and_point_masses_are_accepted() {
    // world → base_link (massless) → joint_1 → frame_1 (massless) → fixed → link_1 (point mass)
    // → joint_2 → wrist (massless) → fixed → link_2 (point mass) → fixed → tool0 (massless).
    let urdf = parse(&[
        frame("world"),
        J::new("base_joint", "fixed", "world", "base_link").xml(),
        frame("base_link"),
        J::new("joint_1", "revolute", "base_link", "frame_1").xml(),
        frame("frame_1"),
        J::new("mount_1", "fixed", "frame_1", "link_1")
            .at([0.2, 0.0, 0.0], [0.0; 3])
            .xml(),
        point_link("link_1", 1.0, [0.3, 0.0, 0.0]),
        J::new("joint_2", "revolute", "link_1", "wrist")
            .at([0.5, 0.0, 0.0], [0.0; 3])
            .axis([0.0, 1.0, 0.0])
            .xml(),
        frame("wrist"),
        J::new("mount_2", "fixed", "wrist", "link_2")
            .at([0.0, 0.0, 0.1], [0.0; 3])
            .xml(),
        point_link("link_2", 0.5, [0.2, 0.0, 0.0]),
        J::new("tool0_joint", "fixed", "link_2", "tool0")
            .at([0.4, 0.0, 0.0], [0.0; 3])
            .xml(),
        frame("tool0"),
    ]);
    let d = urdf.chain(&ChainOptions::new("tool0")).expect("chain");
    assert_eq!(d.link_names, ["frame_1", "wrist"]);
    assert_eq!(d.tip_placement.translation, Vec3::new(0.4, 0.0, 0.1));
    let by_hand = [
        ChainLink::new(
            Joint::revolute(Placement::identity(), Vec3::z()),
            RigidInertia::point_mass(1.0, Vec3::new(0.5, 0.0, 0.0)),
        ),
        ChainLink::new(
            // joint_2 sits 0.5 m along link_1, which is 0.2 m along frame_1.
            Joint::revolute(Placement::translation(0.7, 0.0, 0.0), Vec3::y()),
            RigidInertia::point_mass(0.5, Vec3::new(0.2, 0.0, 0.1)),
        ),
    ];
    assert_eq!(d.links, by_hand);
    let a = d.build::<2>(Environment::air()).expect("build");
    let b = SerialChain::new(by_hand, Environment::air()).expect("by hand");
    assert_same_dynamics(&a, &b, 0.0, "massless frames");
}

#[test]
fn the_fixed_base_is_ignored_and_its_placements_compose() {
    // A heavy pedestal, a movable camera mast on it, and hydro on the pedestal: all without
    // effect on the arm.
    let urdf = parse(&[
        frame("world"),
        J::new("world_to_pedestal", "fixed", "world", "pedestal")
            .at([0.0, 0.0, 0.5], [0.0, 0.0, core::f64::consts::FRAC_PI_2])
            .xml(),
        mass_link(
            "pedestal",
            50.0,
            [0.0, 0.0, -0.2],
            [0.0; 3],
            [1.0, 0.0, 0.0, 1.0, 0.0, 1.0],
        ),
        J::new("mast", "revolute", "pedestal", "camera").xml(),
        point_link("camera", 0.3, [0.1, 0.0, 0.0]),
        J::new("mount", "fixed", "pedestal", "mount_link")
            .at([0.1, 0.0, 0.0], [0.2, 0.0, 0.0])
            .xml(),
        point_link("mount_link", 3.0, [0.0, 0.0, 0.0]),
        J::new("joint_1", "revolute", "mount_link", "link_1")
            .at([0.0, 0.0, 0.2], [0.0; 3])
            .xml(),
        point_link("link_1", 1.0, [0.4, 0.0, 0.0]),
    ]);
    let options = ChainOptions {
        hydro: hydro(
            r#"
            [[hydro]]
            link = "pedestal"
            volume = 0.05
            "#,
        ),
        ..ChainOptions::new("link_1")
    };
    let d = urdf.chain(&options).expect("chain");
    let placement =
        Placement::from_xyz_rpy([0.0, 0.0, 0.5], [0.0, 0.0, core::f64::consts::FRAC_PI_2])
            .compose(&Placement::from_xyz_rpy([0.1, 0.0, 0.0], [0.2, 0.0, 0.0]))
            .compose(&Placement::translation(0.0, 0.0, 0.2));
    let by_hand = [ChainLink::new(
        Joint::revolute(placement, Vec3::z()),
        RigidInertia::point_mass(1.0, Vec3::new(0.4, 0.0, 0.0)),
    )];
    assert_eq!(d.links, by_hand);
    assert!(d.links[0].hydro.is_none());

    // With the mount as the root, the chain's world is the mount's frame.
    let d = urdf
        .chain(&ChainOptions {
            root_link: Some("mount_link".into()),
            ..ChainOptions::new("link_1")
        })
        .expect("chain from the mount");
    assert_eq!(
        d.links[0].joint.placement,
        Placement::translation(0.0, 0.0, 0.2)
    );
}

#[test]
fn link_mass_factors_apply_before_merging() {
    let arm = |payload_mass: f64| {
        parse(&[
            frame("world"),
            J::new("joint_1", "revolute", "world", "link_1").xml(),
            mass_link("link_1", 1.5, [0.3, 0.0, 0.0], [0.0; 3], TENSOR),
            J::new("payload_joint", "fixed", "link_1", "payload")
                .at([0.6, 0.0, 0.0], [0.0, 0.5, 0.0])
                .xml(),
            mass_link(
                "payload",
                payload_mass,
                [0.05, 0.0, 0.0],
                [0.1, 0.0, 0.0],
                TENSOR.map(|x| x * payload_mass),
            ),
        ])
    };
    let scaled = arm(1.0)
        .chain(&ChainOptions {
            link_mass_factors: BTreeMap::from([("payload".into(), 2.5)]),
            ..ChainOptions::new("payload")
        })
        .expect("scaled");
    let heavier = arm(2.5)
        .chain(&ChainOptions::new("payload"))
        .expect("heavier");
    let (a, b) = (scaled.links[0].inertia, heavier.links[0].inertia);
    assert!((a.mass - 4.0).abs() < 1e-15 && (b.mass - 4.0).abs() < 1e-15);
    assert!((a.com - b.com).amax() < 1e-15);
    assert!((a.inertia - b.inertia).amax() < 1e-15);
}

// ---------------------------------------------------------------------------------------------
// Errors, each naming its element.

fn two_link() -> Vec<String> {
    vec![
        frame("world"),
        J::new("joint_1", "revolute", "world", "link_1").xml(),
        point_link("link_1", 1.0, [0.5, 0.0, 0.0]),
        J::new("joint_2", "revolute", "link_1", "link_2")
            .at([0.5, 0.0, 0.0], [0.0; 3])
            .xml(),
        point_link("link_2", 1.0, [0.5, 0.0, 0.0]),
        J::new("tool0_joint", "fixed", "link_2", "tool0")
            .at([0.5, 0.0, 0.0], [0.0; 3])
            .xml(),
        frame("tool0"),
    ]
}

fn with(extra: &[String]) -> Vec<String> {
    let mut parts = two_link();
    parts.extend_from_slice(extra);
    parts
}

fn parse_err(parts: &[String]) -> Error {
    Urdf::parse(&robot(parts)).unwrap_err()
}

fn chain_err(parts: &[String], options: &ChainOptions) -> Error {
    parse(parts).chain(options).unwrap_err()
}

fn attribute(element: &str, attribute: &str) -> impl Fn(&Error) -> bool {
    let (e, a) = (element.to_owned(), attribute.to_owned());
    move |err| matches!(err, Error::UrdfAttribute { element, attribute, .. } if *element == e && *attribute == a)
}

#[test]
fn xml_errors_are_reported() {
    let err = Urdf::parse("<robot name='x'><link name='a'></robot>").unwrap_err();
    assert!(matches!(err, Error::UrdfXml { .. }), "{err}");
    let err = Urdf::parse("<model name='x'/>").unwrap_err();
    assert_eq!(
        err,
        Error::UrdfStructure {
            element: "<model>".into(),
            reason: "the root element must be <robot>".into()
        }
    );
    let xacro = r#"<robot name="x" xmlns:xacro="http://www.ros.org/wiki/xacro">
        <xacro:property name="l" value="1"/><link name="a"/></robot>"#;
    let err = Urdf::parse(xacro).unwrap_err();
    assert!(
        matches!(&err, Error::UrdfStructure { element, reason } if element == "<xacro:property>" && reason.contains("xacro model.urdf.xacro > model.urdf")),
        "{err}"
    );
    // A namespace declaration alone (xacro's output keeps it) is fine.
    let expanded =
        r#"<robot name="x" xmlns:xacro="http://www.ros.org/wiki/xacro"><link name="a"/></robot>"#;
    assert_eq!(Urdf::parse(expanded).expect("expanded").root_link(), "a");
}

#[test]
fn structural_errors_name_the_element() {
    let err = parse_err(&with(&[frame("link_1")]));
    assert_eq!(
        err,
        Error::UrdfStructure {
            element: "link `link_1`".into(),
            reason: "is defined twice".into()
        }
    );
    let err = parse_err(&with(&[
        J::new("joint_2", "fixed", "tool0", "extra").xml(),
        frame("extra"),
    ]));
    assert!(
        matches!(&err, Error::UrdfStructure { element, .. } if element == "joint `joint_2`"),
        "{err}"
    );
    let err = parse_err(&with(&[J::new("loose", "fixed", "tool0", "nowhere").xml()]));
    assert_eq!(
        err,
        Error::UrdfStructure {
            element: "joint `loose` > child".into(),
            reason: "names the unknown link `nowhere`".into()
        }
    );
    let err = parse_err(&with(&[J::new(
        "second_parent",
        "fixed",
        "world",
        "link_2",
    )
    .xml()]));
    assert!(
        matches!(&err, Error::UrdfStructure { element, reason } if element == "link `link_2`" && reason.contains("`joint_2` and `second_parent`")),
        "{err}"
    );
    let err = parse_err(&with(&[frame("orphan")]));
    assert!(
        matches!(&err, Error::UrdfStructure { element, reason } if element == "<robot>" && reason.contains("world, orphan")),
        "{err}"
    );
    // A cycle that leaves the root alone: a → b → a.
    let err = parse_err(&with(&[
        frame("a"),
        frame("b"),
        J::new("ab", "fixed", "a", "b").xml(),
        J::new("ba", "fixed", "b", "a").xml(),
    ]));
    assert!(
        matches!(&err, Error::UrdfStructure { reason, .. } if reason.contains("cycle")),
        "{err}"
    );
    let err = parse_err(&[J::new("j", "fixed", "a", "b").xml()]);
    assert!(
        matches!(&err, Error::UrdfStructure { reason, .. } if reason == "has no links"),
        "{err}"
    );
}

#[test]
fn missing_and_non_finite_numbers_name_the_element_and_attribute() {
    let bad_link = |inner: &str| {
        let mut parts = two_link();
        parts[4] = format!(r#"<link name="link_2"><inertial>{inner}</inertial></link>"#);
        parse_err(&parts)
    };
    let full = r#"<inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/>"#;
    let err = bad_link(full);
    assert!(
        attribute("link `link_2` > inertial > mass", "value")(&err),
        "{err}"
    );
    let err = bad_link(&format!(r#"<mass/>{full}"#));
    assert!(
        attribute("link `link_2` > inertial > mass", "value")(&err),
        "{err}"
    );
    let err = bad_link(&format!(r#"<mass value="inf"/>{full}"#));
    assert!(
        attribute("link `link_2` > inertial > mass", "value")(&err),
        "{err}"
    );
    assert!(err.to_string().contains("is not finite (`inf`)"), "{err}");
    let err = bad_link(&format!(r#"<mass value="1.0kg"/>{full}"#));
    assert!(
        err.to_string().contains("is not a number (`1.0kg`)"),
        "{err}"
    );
    let err = bad_link(r#"<mass value="1"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" izz="0"/>"#);
    assert!(
        attribute("link `link_2` > inertial > inertia", "iyz")(&err),
        "{err}"
    );
    let err = bad_link(
        r#"<mass value="1"/><inertia ixx="NaN" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/>"#,
    );
    assert!(
        attribute("link `link_2` > inertial > inertia", "ixx")(&err),
        "{err}"
    );
    let err = bad_link(&format!(r#"<origin xyz="0 1"/><mass value="1"/>{full}"#));
    assert!(
        attribute("link `link_2` > inertial > origin", "xyz")(&err),
        "{err}"
    );
    assert!(
        err.to_string().contains("must hold 3 numbers, not 2"),
        "{err}"
    );

    let bad_joint = |joint: J| {
        let mut parts = two_link();
        parts[3] = joint.xml();
        parse_err(&parts)
    };
    let j2 = || J::new("joint_2", "revolute", "link_1", "link_2");
    let err = bad_joint(j2().at([0.5, 0.0, 0.0], [0.0, f64::INFINITY, 0.0]));
    assert!(attribute("joint `joint_2` > origin", "rpy")(&err), "{err}");
    let err = bad_joint(j2().axis([0.0, 0.0, 0.0]));
    assert!(attribute("joint `joint_2` > axis", "xyz")(&err), "{err}");
    let err = bad_joint(j2().extra(r#"<limit effort="-1"/>"#));
    assert!(
        attribute("joint `joint_2` > limit", "effort")(&err),
        "{err}"
    );
    let err = bad_joint(j2().extra(r#"<limit effort="1" velocity="fast"/>"#));
    assert!(
        attribute("joint `joint_2` > limit", "velocity")(&err),
        "{err}"
    );
    let err = bad_joint(j2().extra(r#"<dynamics damping="-0.1"/>"#));
    assert!(
        attribute("joint `joint_2` > dynamics", "damping")(&err),
        "{err}"
    );
    let mut parts = two_link();
    parts[3] =
        r#"<joint name="joint_2"><parent link="link_1"/><child link="link_2"/></joint>"#.into();
    let err = parse_err(&parts);
    assert!(attribute("joint `joint_2`", "type")(&err), "{err}");
    parts[3] =
        r#"<joint type="fixed"><parent link="link_1"/><child link="link_2"/></joint>"#.into();
    let err = parse_err(&parts);
    assert!(attribute("joint", "name")(&err), "{err}");
    parts[3] = r#"<joint name="joint_2" type="fixed"><child link="link_2"/></joint>"#.into();
    let err = parse_err(&parts);
    assert!(attribute("joint `joint_2` > parent", "link")(&err), "{err}");
}

#[test]
fn root_and_tip_must_exist_and_the_tip_must_be_below_the_root() {
    let parts = with(&[
        J::new("side", "fixed", "world", "side_link").xml(),
        frame("side_link"),
    ]);
    let err = chain_err(&parts, &ChainOptions::new("gripper"));
    assert_eq!(
        err,
        Error::UrdfUnknownLink {
            link: "gripper".into(),
            role: "tip link"
        }
    );
    let err = chain_err(
        &parts,
        &ChainOptions {
            root_link: Some("base".into()),
            ..ChainOptions::new("tool0")
        },
    );
    assert_eq!(
        err,
        Error::UrdfUnknownLink {
            link: "base".into(),
            role: "root link"
        }
    );
    for (root, tip) in [
        ("link_1", "side_link"),
        ("link_2", "link_1"),
        ("link_1", "link_1"),
    ] {
        let err = chain_err(
            &parts,
            &ChainOptions {
                root_link: Some(root.into()),
                ..ChainOptions::new(tip)
            },
        );
        assert_eq!(
            err,
            Error::UrdfTipNotBelowRoot {
                root: root.into(),
                tip: tip.into()
            }
        );
    }
    let err = chain_err(&parts, &ChainOptions::new("side_link"));
    assert_eq!(
        err,
        Error::UrdfNoMovableJoint {
            root: "world".into(),
            tip: "side_link".into()
        }
    );
    // Locking every joint leaves none.
    let err = chain_err(
        &parts,
        &ChainOptions {
            locked_joints: BTreeMap::from([("joint_1".into(), 0.0), ("joint_2".into(), 0.0)]),
            ..ChainOptions::new("tool0")
        },
    );
    assert!(matches!(err, Error::UrdfNoMovableJoint { .. }), "{err}");
}

#[test]
fn a_movable_joint_on_a_branch_or_below_the_tip_is_an_error() {
    let branch = with(&[
        J::new("elbow_camera", "revolute", "link_1", "camera").xml(),
        point_link("camera", 0.1, [0.0; 3]),
    ]);
    let err = chain_err(&branch, &ChainOptions::new("tool0"));
    assert_eq!(
        err,
        Error::UrdfBranch {
            joint: "elbow_camera".into(),
            link: "link_1".into()
        }
    );
    // Locked, it merges.
    let d = parse(&branch)
        .chain(&ChainOptions {
            locked_joints: BTreeMap::from([("elbow_camera".into(), 0.3)]),
            ..ChainOptions::new("tool0")
        })
        .expect("locked");
    assert!((d.links[0].inertia.mass - 1.1).abs() < 1e-15);
    // Below the tip: with the tip at link_1, joint_2 is below it.
    let err = chain_err(&two_link(), &ChainOptions::new("link_1"));
    assert_eq!(
        err,
        Error::UrdfBranch {
            joint: "joint_2".into(),
            link: "link_1".into()
        }
    );
}

#[test]
fn unsupported_joints_name_the_joint_and_the_type() {
    for kind in ["floating", "planar", "spherical"] {
        let mut parts = two_link();
        parts[3] = J::new("joint_2", kind, "link_1", "link_2").xml();
        let err = chain_err(&parts, &ChainOptions::new("tool0"));
        assert_eq!(
            err,
            Error::UrdfUnsupportedJoint {
                joint: "joint_2".into(),
                kind: kind.into()
            }
        );
        // On a branch too.
        let parts = with(&[
            J::new("free", kind, "link_2", "float").xml(),
            frame("float"),
        ]);
        let err = chain_err(&parts, &ChainOptions::new("tool0"));
        assert_eq!(
            err,
            Error::UrdfUnsupportedJoint {
                joint: "free".into(),
                kind: kind.into()
            }
        );
        // Before the first movable joint.
        let mut parts = two_link();
        parts.push(frame("ground"));
        parts.push(J::new("to_world", kind, "ground", "world").xml());
        let err = chain_err(&parts, &ChainOptions::new("tool0"));
        assert_eq!(
            err,
            Error::UrdfUnsupportedJoint {
                joint: "to_world".into(),
                kind: kind.into()
            }
        );
    }
    let mut parts = two_link();
    parts[3] = J::new("joint_2", "revolute", "link_1", "link_2")
        .at([0.5, 0.0, 0.0], [0.0; 3])
        .extra(r#"<mimic joint="joint_1" multiplier="1"/>"#)
        .xml();
    let err = chain_err(&parts, &ChainOptions::new("tool0"));
    assert_eq!(
        err,
        Error::UrdfUnsupportedJoint {
            joint: "joint_2".into(),
            kind: "mimic".into()
        }
    );
    // A locked mimic joint is fixed.
    let d = parse(&parts)
        .chain(&ChainOptions {
            locked_joints: BTreeMap::from([("joint_2".into(), 0.0)]),
            ..ChainOptions::new("tool0")
        })
        .expect("locked mimic");
    assert_eq!(d.dof(), 1);
}

#[test]
fn locked_joints_must_exist_be_movable_and_finite() {
    let mut parts = with(&[
        J::new("free", "floating", "link_2", "float").xml(),
        frame("float"),
    ]);
    parts.push(J::new("mast", "revolute", "link_2", "mast_link").xml());
    parts.push(point_link("mast_link", 0.1, [0.0; 3]));
    let lock = |name: &str, q: f64| ChainOptions {
        locked_joints: BTreeMap::from([(name.into(), q), ("mast".into(), 0.0)]),
        ..ChainOptions::new("tool0")
    };
    for (name, q, reason) in [
        ("joint_9", 0.0, "there is no such joint"),
        (
            "tool0_joint",
            0.0,
            "only revolute, continuous and prismatic joints can be locked",
        ),
        (
            "free",
            0.0,
            "only revolute, continuous and prismatic joints can be locked",
        ),
        ("joint_2", f64::NAN, "the position must be finite"),
    ] {
        let err = chain_err(&parts, &lock(name, q));
        assert_eq!(
            err,
            Error::UrdfLockedJoint {
                joint: name.into(),
                reason
            }
        );
    }
}

#[test]
fn the_joint_count_must_be_n() {
    let d = parse(&two_link())
        .chain(&ChainOptions::new("tool0"))
        .expect("chain");
    let err = d.build::<3>(Environment::air()).unwrap_err();
    assert_eq!(
        err,
        Error::UrdfJointCount {
            expected: 3,
            found: 2
        }
    );
    assert!(d.build::<1>(Environment::air()).is_err());
}

#[test]
fn a_joint_that_moves_no_mass_is_named() {
    let mut parts = two_link();
    parts[4] = frame("link_2");
    let d = parse(&parts)
        .chain(&ChainOptions::new("tool0"))
        .expect("chain");
    let err = d.build::<2>(Environment::air()).unwrap_err();
    assert_eq!(
        err,
        Error::UrdfJointMovesNoMass {
            joint: "joint_2".into()
        }
    );
    // And an invalid field set by hand is named by its link.
    let mut d = parse(&two_link())
        .chain(&ChainOptions::new("tool0"))
        .expect("chain");
    d.links[1].friction.viscous = -1.0;
    let err = d.build::<2>(Environment::air()).unwrap_err();
    assert!(
        matches!(&err, Error::UrdfInvalidLink { link, field: "friction.viscous", .. } if link == "link_2"),
        "{err}"
    );
}

#[test]
fn an_inertia_that_is_not_physical_names_the_link() {
    // Principal moments 1, 1, 3 break the triangle inequality.
    let parts = with(&[
        J::new("payload_joint", "fixed", "link_2", "payload").xml(),
        mass_link(
            "payload",
            1.0,
            [0.0; 3],
            [0.0; 3],
            [1.0, 0.0, 0.0, 1.0, 0.0, 3.0],
        ),
    ]);
    let err = chain_err(&parts, &ChainOptions::new("tool0"));
    assert_eq!(
        err,
        Error::UrdfInertia {
            link: "payload".into(),
            reason: "the principal moments must satisfy the triangle inequality"
        }
    );
    let mut parts = two_link();
    parts[2] = point_link("link_1", -1.0, [0.5, 0.0, 0.0]);
    let err = chain_err(&parts, &ChainOptions::new("tool0"));
    assert!(
        matches!(&err, Error::UrdfInertia { link, .. } if link == "link_1"),
        "{err}"
    );
}

#[test]
fn mass_factors_must_name_links_and_be_non_negative() {
    let options = |name: &str, f: f64| ChainOptions {
        link_mass_factors: BTreeMap::from([(name.into(), f)]),
        ..ChainOptions::new("tool0")
    };
    let err = chain_err(&two_link(), &options("link_7", 1.0));
    assert_eq!(
        err,
        Error::UrdfUnknownLink {
            link: "link_7".into(),
            role: "link_mass_factors"
        }
    );
    let err = chain_err(&two_link(), &options("link_2", -0.5));
    assert_eq!(
        err,
        Error::UrdfMassFactor {
            link: "link_2".into(),
            value: -0.5
        }
    );
    let err = chain_err(
        &two_link(),
        &ChainOptions {
            mass_factor: f64::INFINITY,
            ..ChainOptions::new("tool0")
        },
    );
    assert!(
        matches!(
            err,
            Error::InvalidParameter {
                field: "mass_factor",
                ..
            }
        ),
        "{err}"
    );
}

#[test]
fn hydro_errors_name_the_link() {
    let cylinder = r#"
        [[hydro.cylinders]]
        origin = [0.0, 0.0, 0.0]
        axis = [1.0, 0.0, 0.0]
        length = 0.5
        diameter = 0.04
        drag_coeff = 1.0
    "#;
    let run = |text: &str| {
        chain_err(
            &with(&[
                J::new("payload_joint", "fixed", "link_2", "payload").xml(),
                point_link("payload", 0.2, [0.0; 3]),
            ]),
            &ChainOptions {
                hydro: hydro(text),
                ..ChainOptions::new("tool0")
            },
        )
    };
    let err = run(&format!("[[hydro]]\nlink = \"link_9\"\n{cylinder}"));
    assert_eq!(
        err,
        Error::UrdfUnknownLink {
            link: "link_9".into(),
            role: "hydrodynamics"
        }
    );
    let err = run("[[hydro]]\nlink = \"link_1\"\n[[hydro]]\nlink = \"link_1\"\nvolume = 0.1\n");
    assert_eq!(
        err,
        Error::HydroInvalid {
            link: "link_1".into(),
            reason: "the link is listed twice".into()
        }
    );
    let five = cylinder.repeat(5);
    let err = run(&format!("[[hydro]]\nlink = \"link_1\"\n{five}"));
    assert_eq!(
        err,
        Error::HydroTooManyCylinders {
            link: "link_1".into(),
            max: MAX_CYLINDERS_PER_LINK
        }
    );
    // Three on link_2 and two on its fixed child: too many for the merged link.
    let err = run(&format!(
        "[[hydro]]\nlink = \"link_2\"\n{}[[hydro]]\nlink = \"payload\"\n{}",
        cylinder.repeat(3),
        cylinder.repeat(2)
    ));
    assert_eq!(
        err,
        Error::HydroTooManyCylinders {
            link: "link_2".into(),
            max: MAX_CYLINDERS_PER_LINK
        }
    );
    let err = run(&format!(
        "[[hydro]]\nlink = \"link_2\"\n{}",
        cylinder.replace("diameter = 0.04", "diameter = -0.04")
    ));
    assert_eq!(
        err,
        Error::HydroInvalid {
            link: "link_2".into(),
            reason: "cylinders[0].diameter must be positive and finite (got -0.04)".into()
        }
    );
    let err = run(&format!(
        "[[hydro]]\nlink = \"link_2\"\n{}",
        cylinder.replace("axis = [1.0, 0.0, 0.0]", "axis = [0.0, 0.0, 0.0]")
    ));
    assert!(
        matches!(&err, Error::HydroInvalid { link, reason } if link == "link_2" && reason.starts_with("cylinders[0].axis")),
        "{err}"
    );
    let err = run("[[hydro]]\nlink = \"link_2\"\nvolume = -1.0\n");
    assert!(
        matches!(&err, Error::HydroInvalid { link, reason } if link == "link_2" && reason.starts_with("volume")),
        "{err}"
    );
    let err = run("[[hydro]]\nlink = \"link_2\"\ncenter_of_buoyancy = [0.0, nan, 0.0]\n");
    assert!(
        matches!(&err, Error::HydroInvalid { reason, .. } if reason.starts_with("center_of_buoyancy")),
        "{err}"
    );

    // The TOML itself: unknown and missing keys.
    let err = HydroDescription::from_toml_str("[[hydro]]\nlink = \"link_2\"\nvolumen = 0.1\n")
        .unwrap_err();
    assert!(
        matches!(&err, Error::HydroToml { message } if message.contains("volumen")),
        "{err}"
    );
    let err = HydroDescription::from_toml_str(&format!(
        "[[hydro]]\nlink = \"link_2\"\n{}",
        cylinder.replace("length = 0.5", "")
    ))
    .unwrap_err();
    assert!(
        matches!(&err, Error::HydroToml { message } if message.contains("length")),
        "{err}"
    );
    assert_eq!(
        HydroDescription::from_toml_str("").expect("empty"),
        HydroDescription::default()
    );
}

#[test]
fn hydro_defaults_come_from_the_cylinders() {
    let text = r#"
        [[hydro]]
        link = "link_2"
        [[hydro.cylinders]]
        origin = [0.0, 0.0, 0.0]
        axis = [2.0, 0.0, 0.0]
        length = 0.5
        diameter = 0.04
        drag_coeff = 1.0
        [[hydro.cylinders]]
        origin = [0.0, 0.1, 0.0]
        axis = [0.0, 0.0, 1.0]
        length = 0.2
        diameter = 0.1
        drag_coeff = 0.8
        added_mass_coeff = 0.5
    "#;
    let spec = hydro(text);
    assert_eq!(spec.hydro[0].cylinders[0].added_mass_coeff, 1.0);
    assert_eq!(spec.hydro[0].cylinders[0].axial_added_mass, 0.0);
    let d = parse(&two_link())
        .chain(&ChainOptions {
            hydro: spec,
            ..ChainOptions::new("tool0")
        })
        .expect("chain");
    let h = &d.links[1].hydro;
    assert_eq!(h.cylinders()[0].axis, Vec3::x());
    assert!((h.volume - h.cylinder_volume()).abs() < 1e-18);
    assert!((h.center_of_buoyancy - h.cylinder_centroid()).amax() < 1e-15);
    assert!(d.links[0].hydro.is_none());
}

#[test]
fn missing_files_are_io_errors() {
    let err = Urdf::from_file(Path::new("/nonexistent/arm.urdf")).unwrap_err();
    assert!(
        matches!(&err, Error::Io { path, .. } if path == "/nonexistent/arm.urdf"),
        "{err}"
    );
    let err = HydroDescription::from_file(Path::new("/nonexistent/arm.hydro.toml")).unwrap_err();
    assert!(matches!(err, Error::Io { .. }), "{err}");
}

// ---------------------------------------------------------------------------------------------
// Hostile input: mutated example files never panic the loader or the chain.

/// Replaces, deletes or duplicates spans of `text`, and swaps numbers for extreme values.
fn mutate(text: &str, ops: &[(u8, usize, usize)]) -> String {
    const EXTREMES: [&str; 8] = ["NaN", "inf", "-inf", "1e308", "-1e308", "0", "-0", "1e-320"];
    let mut s = text.to_owned();
    for &(op, a, b) in ops {
        if s.is_empty() {
            break;
        }
        let len = s.len();
        // Work on char boundaries only.
        let mut i = a % len;
        while !s.is_char_boundary(i) {
            i -= 1;
        }
        let mut j = (i + b % 64).min(len);
        while !s.is_char_boundary(j) {
            j -= 1;
        }
        match op % 4 {
            0 => s.replace_range(i..j, ""),
            1 => {
                let piece = s[i..j].to_owned();
                s.insert_str(i, &piece);
            }
            2 => s.insert_str(i, EXTREMES[b % EXTREMES.len()]),
            _ => {
                // Replace the next number after `i` by an extreme value.
                if let Some(k) = s[i..].find(|c: char| c.is_ascii_digit()) {
                    let start = i + k;
                    let end = s[start..]
                        .find(|c: char| !(c.is_ascii_digit() || c == '.' || c == 'e' || c == '-'))
                        .map_or(s.len(), |e| start + e);
                    s.replace_range(start..end, EXTREMES[b % EXTREMES.len()]);
                }
            }
        }
    }
    s
}

proptest::proptest! {
    #![proptest_config(crate::testkit::config())]

    /// Parsing, cutting a chain, building it and evaluating it at a state either succeed or
    /// return a typed error: never a panic, for mutated copies of the Alpha 5's URDF and hydro
    /// description.
    #[test]
    fn mutated_files_never_panic(
        ops in proptest::collection::vec((0u8..4, 0usize..20_000, 0usize..200), 1..6),
        hydro_ops in proptest::collection::vec((0u8..4, 0usize..4_000, 0usize..200), 0..3),
        q in proptest::array::uniform4(-4.0f64..4.0),
    ) {
        let urdf_text = std::fs::read_to_string(format!("{ARMS}alpha5.urdf")).unwrap();
        let hydro_text = std::fs::read_to_string(format!("{ARMS}alpha5.hydro.toml")).unwrap();
        let urdf_text = mutate(&urdf_text, &ops);
        let hydro_text = mutate(&hydro_text, &hydro_ops);
        let Ok(urdf) = Urdf::parse(&urdf_text) else { return Ok(()) };
        let hydro = HydroDescription::from_toml_str(&hydro_text).unwrap_or_default();
        let options = ChainOptions {
            root_link: Some("base_link".into()),
            locked_joints: BTreeMap::from([("alpha_axis_a".into(), 0.0)]),
            hydro,
            ..ChainOptions::new("link_ee")
        };
        let Ok(description) = urdf.chain(&options) else { return Ok(()) };
        let Ok(chain) = description.build::<4>(water()) else { return Ok(()) };
        let q = Vector::<4>::from_row_slice(&q);
        let qd = Vector::<4>::new(0.3, -0.2, 0.5, 1.0);
        let _ = chain.forward_dynamics(&q, &qd, &Vector::<4>::zeros());
        let _ = chain.coriolis_matrix(&q, &qd);
    }
}

/// A URDF or hydrodynamics file beyond `MAX_FILE_BYTES` is refused with its size, without being
/// read; one at the limit is read (and fails only as XML or TOML).
#[test]
fn files_beyond_the_size_limit_are_refused() {
    let dir = std::env::temp_dir().join(format!("tethys-urdf-size-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("huge.urdf");
    let f = std::fs::File::create(&file).unwrap();
    f.set_len(MAX_FILE_BYTES + 1).unwrap(); // sparse: no disk used
    for e in [
        Urdf::from_file(&file).unwrap_err(),
        HydroDescription::from_file(&file).unwrap_err(),
    ] {
        let message = e.to_string();
        assert!(matches!(e, Error::Io { .. }), "{message}");
        assert!(
            message.contains(&format!("the file is {} bytes", MAX_FILE_BYTES + 1)),
            "{message}"
        );
    }
    f.set_len(16).unwrap();
    let e = Urdf::from_file(&file).unwrap_err();
    assert!(!matches!(e, Error::Io { .. }), "{e}");
    std::fs::remove_dir_all(&dir).unwrap();
}
