//! URDF plants in scenario files: runs at N = 3, 4 (the Reach Alpha 5) and 6 (a UR5-class arm)
//! with every controller, with and without the HOSTDO; the paper's arm given as a URDF against
//! the two-link model; the written scenario; and the errors of bad inputs, one line each,
//! naming the key.

use std::path::{Path, PathBuf};
use tethys_scenario::{
    ControllerKind, JointValues, RunOptions, RunOutput, Scenario, ScenarioError, run_all,
    run_all_n, run_all_with, run_controller_n, with_joint_count,
};

fn fixtures() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures")
}

fn arms() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../scenarios/arms")
}

/// The 3-joint test arm in water with one drag cylinder, T = 0.5 s, the four controllers.
const ARM3: &str = r#"
name = "arm3"

[plant]
model = "urdf"
urdf = "arm3.urdf"
tip_link = "tool0"
rho_fluid = 1000.0
current = [0.2, 0.0, 0.0]

[[plant.hydro]]
link = "link_2"
[[plant.hydro.cylinders]]
origin = [0.0, 0.0, 0.0]
axis = [1.0, 0.0, 0.0]
length = 0.3
diameter = 0.05
drag_coeff = 1.0

[nominal]
mass_factor = 0.9

[reference]
kind = "sine"
offset = [0.1, 0.4, -0.6]
amplitude = [0.2, 0.1, 0.1]
omega = 1.0

[disturbance]
kind = "sine"
amplitude = 0.05
omega = 2.0

[limits]
torque = "urdf"

[timing]
t_end = 0.5
ts = 0.01

[initial]
q0 = [0.1, 0.4, -0.6]

[[controllers]]
kind = "smc"

[[controllers]]
kind = "nsm"

[[controllers]]
kind = "nftsm"

[[controllers]]
kind = "cnft-asta"
"#;

fn arm3(text: &str) -> Result<Scenario, ScenarioError> {
    Scenario::from_toml_str_in(text, &fixtures())
}

/// Checks a run: completed, `samples` samples of finite metrics and torques within `limit`.
#[track_caller]
fn check_run<const N: usize>(r: &RunOutput<N>, samples: u64, limit: Option<f64>) {
    assert!(r.outcome.is_completed(), "{}: {}", r.name, r.outcome.stop);
    assert_eq!(r.metrics.samples, samples, "{}", r.name);
    for v in r
        .metrics
        .iae
        .iter()
        .chain(r.metrics.rmse.iter())
        .chain(r.metrics.eci.iter())
    {
        assert!(v.is_finite() && *v >= 0.0, "{}: {v}", r.name);
    }
    if let Some(limit) = limit {
        for s in &r.samples {
            assert!(s.tau.amax() <= limit + 1e-12, "{}: τ = {}", r.name, s.tau);
        }
    }
}

#[test]
fn a_three_joint_urdf_scenario_runs_every_controller_with_and_without_the_hostdo() {
    let s = arm3(ARM3).unwrap();
    assert_eq!(s.joint_count().unwrap(), 3);
    assert_eq!(s.joint_names().unwrap(), ["yaw", "shoulder", "elbow"]);
    let with = run_all_n::<3>(&s, &RunOptions::default()).unwrap();
    let names: Vec<_> = with.iter().map(|r| r.name.as_str()).collect();
    assert_eq!(names, ["smc", "nsm", "nftsm", "cnft-asta"]);
    for r in &with {
        // The elbow's effort limit is 20 N·m, the others 40.
        check_run(r, 50, Some(40.0));
        assert!(r.samples.iter().all(|x| x.tau[2].abs() <= 20.0));
        assert!(r.samples.iter().all(|x| x.dhat.is_some()), "{}", r.name);
    }
    assert!(with[3].compensate);
    assert!(with[3].samples[10].telemetry.states.get("alpha").is_some());

    let without = arm3(&ARM3.replace(
        "[[controllers]]\nkind = \"cnft-asta\"",
        "[[controllers]]\nkind = \"cnft-asta\"\ncompensate = false\n\n[observer]\nkind = \"none\"",
    ))
    .unwrap();
    let runs = run_all_n::<3>(&without, &RunOptions::default()).unwrap();
    for (r, w) in runs.iter().zip(&with) {
        check_run(r, 50, Some(40.0));
        assert!(r.samples.iter().all(|x| x.dhat.is_none()), "{}", r.name);
        // The baselines do not compensate, so the observer changes nothing in their loops.
        if r.kind != ControllerKind::CnftAsta {
            assert_eq!(r.metrics, w.metrics, "{}", r.name);
        }
    }
    // Without compensation the proposed controller runs another loop.
    assert_ne!(runs[3].metrics, with[3].metrics);
}

#[test]
fn the_two_joint_entry_points_refuse_another_joint_count() {
    let s = arm3(ARM3).unwrap();
    let e = run_all(&s).unwrap_err();
    assert_eq!(
        e,
        ScenarioError::JointCount {
            requested: 2,
            found: 3
        }
    );
    assert!(e.to_string().contains("N = 3 joints"), "{e}");
    // The dispatch picks the right N.
    let n = s.joint_count().unwrap();
    let samples = with_joint_count!(n, N => {
        run_all_n::<N>(&s, &RunOptions::metrics_only()).map(|r| r[0].metrics.samples)
    }, else Ok(0))
    .unwrap();
    assert_eq!(samples, 50);
}

#[test]
fn a_six_joint_ur5_runs_every_controller() {
    let text = format!(
        r#"
[plant]
model = "urdf"
urdf = "ur5.urdf"
hydro_file = "ur5.hydro.toml"
tip_link = "tool0"
rho_fluid = 1000.0

[reference]
kind = "sine"
offset = [0.0, -1.2, 1.2, -1.5, -1.5, 0.0]
amplitude = 0.1
omega = 1.0

[timing]
t_end = 0.3
ts = 0.01

[initial]
q0 = [0.0, -1.2, 1.2, -1.5, -1.5, 0.0]

{}
"#,
        CONTROLLERS
    );
    let s = Scenario::from_toml_str_in(&text, &arms()).unwrap();
    assert_eq!(s.joint_count().unwrap(), 6);
    let runs = run_all_n::<6>(&s, &RunOptions::default()).unwrap();
    assert_eq!(runs.len(), 4);
    for r in &runs {
        check_run(r, 30, None);
    }
}

const CONTROLLERS: &str = r#"
[[controllers]]
kind = "smc"
[[controllers]]
kind = "nsm"
[[controllers]]
kind = "nftsm"
[[controllers]]
kind = "cnft-asta"
"#;

#[test]
fn the_alpha5_example_runs_at_four_joints() {
    let file = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../scenarios/alpha5-tracking.toml");
    let s = Scenario::from_file(&file)
        .unwrap()
        .with_override("timing.t_end", 0.5)
        .unwrap();
    assert_eq!(s.joint_count().unwrap(), 4);
    assert_eq!(
        s.joint_names().unwrap(),
        [
            "alpha_axis_e",
            "alpha_axis_d",
            "alpha_axis_c",
            "alpha_axis_b"
        ]
    );
    let runs = run_all_n::<4>(&s, &RunOptions::default()).unwrap();
    for r in &runs {
        check_run(r, 50, Some(9.0));
    }
    // The nominal model's wrist is 20 % light, so the proposed controller's observer sees a
    // lumped disturbance on the joints.
    let last = runs[3].samples.last().unwrap();
    assert!(last.dtrue.amax() > 0.0);
}

#[test]
fn the_paper_arm_as_a_urdf_reproduces_the_two_link_model() {
    let text = format!(
        r#"
[plant]
model = "urdf"
urdf = "paper-2link.urdf"
hydro_file = "paper-2link.hydro.toml"
tip_link = "tool0"
gravity = [0.0, -9.8, 0.0]
rho_fluid = 1000.0

[reference]
kind = "paper"

[disturbance]
kind = "paper"

[timing]
t_end = 20.0
ts = 0.01

[initial]
q0 = [0.15, 0.15]

{CONTROLLERS}
"#
    );
    let urdf = Scenario::from_toml_str_in(&text, &arms()).unwrap();
    assert_eq!(urdf.joint_count().unwrap(), 2);
    let chain = run_all_with(&urdf, &RunOptions::metrics_only()).unwrap();
    let two_link = run_all_with(&Scenario::paper(), &RunOptions::metrics_only()).unwrap();
    assert_eq!(chain.len(), 4);
    let close = |a: f64, b: f64| (a - b).abs() <= 1e-6 * a.abs().max(b.abs()).max(1e-12);
    for (c, t) in chain.iter().zip(&two_link) {
        assert_eq!(c.name, t.name);
        assert!(c.outcome.is_completed() && t.outcome.is_completed());
        assert_eq!(c.metrics.samples, 2000);
        for (name, a, b) in [
            ("IAE", c.metrics.iae, t.metrics.iae),
            ("RMSE", c.metrics.rmse, t.metrics.rmse),
            ("ECI", c.metrics.eci, t.metrics.eci),
            (
                "∫τ² dt",
                c.metrics.integral_torque_sq,
                t.metrics.integral_torque_sq,
            ),
        ] {
            for j in 0..2 {
                assert!(
                    close(a[j], b[j]),
                    "{} {name}[{j}]: chain {} vs two-link {}",
                    c.name,
                    a[j],
                    b[j]
                );
            }
        }
    }
}

#[test]
fn the_written_scenario_runs_from_anywhere_and_overrides_reach_the_hydrodynamics() {
    let s = arm3(ARM3).unwrap();
    let text = s.to_toml_string();
    let urdf = s.plant.urdf.as_ref().unwrap();
    assert!(urdf.urdf.is_absolute());
    // Read back without a folder: the URDF path is absolute.
    let back = Scenario::from_toml_str(&text).unwrap();
    assert_eq!(back.joint_count().unwrap(), 3);
    assert_eq!(
        back.initial.q0,
        JointValues::from_slice(&[0.1, 0.4, -0.6]).unwrap()
    );
    let a = run_all_n::<3>(&s, &RunOptions::metrics_only()).unwrap();
    let b = run_all_n::<3>(&back, &RunOptions::metrics_only()).unwrap();
    assert_eq!(a, b);
    // A hydrodynamic key and the current can be overridden (for sweeps).
    let more_drag = s
        .with_override("plant.hydro[0].cylinders[0].drag_coeff", 3.0)
        .unwrap();
    assert_eq!(
        more_drag.plant.urdf.as_ref().unwrap().hydro[0].cylinders[0].drag_coeff,
        3.0
    );
    let c = run_all_n::<3>(&more_drag, &RunOptions::metrics_only()).unwrap();
    assert_ne!(a[0].metrics, c[0].metrics);
    let current = s.with_override("plant.current[1]", 0.5).unwrap();
    assert_eq!(
        current.plant.urdf.as_ref().unwrap().current,
        [0.2, 0.5, 0.0]
    );
    // A per-joint number written once splits into N values.
    let split = s.with_override("reference.omega[2]", 2.0).unwrap();
    let tethys_scenario::Signal::Sine { omega, .. } = split.reference else {
        panic!("{:?}", split.reference)
    };
    assert_eq!(omega, JointValues::from_slice(&[1.0, 1.0, 2.0]).unwrap());
}

/// The message of a scenario that must fail, checked to be one line naming `path`.
#[track_caller]
fn error_of(text: &str, path: &str) -> String {
    let e = arm3(text).unwrap_err();
    assert_eq!(e.path(), Some(path), "{e}");
    let message = e.to_string();
    assert!(!message.contains('\n'), "{message}");
    message
}

#[test]
fn bad_urdf_inputs_name_their_key() {
    let m = error_of(
        &ARM3.replace("q0 = [0.1, 0.4, -0.6]", "q0 = [0.1, 0.4]"),
        "initial.q0",
    );
    assert!(
        m.ends_with(
            "`initial.q0`: got 2 values, but the arm has N = 3 joints (give one number for \
             every joint, or 3)"
        ),
        "{m}"
    );
    let m = error_of(
        &ARM3.replace(
            "amplitude = [0.2, 0.1, 0.1]",
            "amplitude = [0.2, 0.1, 0.1, 0.3]",
        ),
        "reference.amplitude",
    );
    assert!(
        m.contains("got 4 values, but the arm has N = 3 joints"),
        "{m}"
    );
    let m = error_of(
        &ARM3.replace("link = \"link_2\"", "link = \"link_9\""),
        "plant.hydro[0]",
    );
    assert!(m.contains("no link `link_9`"), "{m}");
    error_of(
        &ARM3.replace("tip_link = \"tool0\"\n", ""),
        "plant.tip_link",
    );
    let m = error_of(
        &ARM3.replace("tip_link = \"tool0\"", "tip_link = \"tool1\""),
        "plant.tip_link",
    );
    assert!(m.contains("no link `tool1`"), "{m}");
    let m = error_of(
        &ARM3.replace("arm3.urdf", "arm3-no-effort.urdf"),
        "limits.torque",
    );
    assert!(
        m.contains("joint `elbow` has no positive `<limit effort>`"),
        "{m}"
    );
    let m = error_of(
        &ARM3.replace("model = \"urdf\"", "model = \"urdf\"\nm1 = 2.0"),
        "plant.m1",
    );
    assert!(m.contains("two-link arm"), "{m}");
    let m = error_of(&ARM3.replace("arm3.urdf", "missing.urdf"), "plant.urdf");
    assert!(m.contains("missing.urdf"), "{m}");
    let m = error_of(
        &ARM3.replace("[nominal]\n", "[nominal]\nm2 = 1.0\n"),
        "nominal.m2",
    );
    assert!(m.contains("two-link arm"), "{m}");
    let m = error_of(
        &ARM3.replace(
            "[nominal]\n",
            "[nominal.link_mass_factor]\nlink_7 = 0.8\n[nominal]\n",
        ),
        "nominal.link_mass_factor.link_7",
    );
    assert!(m.contains("no link `link_7`"), "{m}");
    let m = error_of(
        &ARM3.replace(
            "[disturbance]\nkind = \"sine\"\namplitude = 0.05\nomega = 2.0",
            "[disturbance]\nkind = \"per-joint\"\n[[disturbance.joints]]\nkind = \"none\"\n\
             [[disturbance.joints]]\nkind = \"none\"",
        ),
        "disturbance.joints",
    );
    assert!(
        m.contains("got 2 entries, but the arm has N = 3 joints"),
        "{m}"
    );
    let m = error_of(
        &ARM3.replace(
            "tip_link = \"tool0\"",
            "tip_link = \"tool0\"\nlocked_joints = { wrist = 0.0 }",
        ),
        "plant.locked_joints.wrist",
    );
    assert!(m.contains("cannot lock joint `wrist`"), "{m}");
}

#[test]
fn urdf_only_keys_are_errors_on_the_two_link_arm() {
    let base = "[reference]\nkind = \"paper\"\n[timing]\nt_end = 0.1\nts = 0.01\n\
                [[controllers]]\nkind = \"smc\"\n";
    let e = Scenario::from_toml_str(&format!("{base}[plant]\ntip_link = \"tool0\"\n")).unwrap_err();
    assert_eq!(e.path(), Some("plant.tip_link"), "{e}");
    assert!(
        e.to_string()
            .contains("a key of a URDF arm: set `model = \"urdf\"`"),
        "{e}"
    );
    let e = Scenario::from_toml_str(&format!("{base}[limits]\ntorque = \"urdf\"\n")).unwrap_err();
    assert_eq!(e.path(), Some("limits.torque"), "{e}");
    let e = Scenario::from_toml_str(&format!("{base}[nominal]\ncurrent = [0.1, 0.0, 0.0]\n"))
        .unwrap_err();
    assert_eq!(e.path(), Some("nominal.current"), "{e}");
    let e = Scenario::from_toml_str(&format!("{base}[limits]\ntorque = \"urdff\"\n")).unwrap_err();
    assert_eq!(e.path(), Some("limits.torque"), "{e}");
}

/// A URDF of `n` revolute joints (axes z, y, x in turn, 0.2 m links of 0.5 kg) in a fresh
/// folder; returns the folder.
fn chain_urdf(n: usize) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("tethys-scenario-chain{n}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let mut xml = String::from("<robot name=\"chain\">\n<link name=\"base_link\"/>\n");
    for i in 1..=n {
        let parent = if i == 1 {
            "base_link".to_owned()
        } else {
            format!("link_{}", i - 1)
        };
        let axis = ["0 0 1", "0 1 0", "1 0 0"][(i - 1) % 3];
        let x = if i == 1 { 0.0 } else { 0.2 };
        xml.push_str(&format!(
            "<joint name=\"j{i}\" type=\"revolute\"><parent link=\"{parent}\"/>\
             <child link=\"link_{i}\"/><origin xyz=\"{x} 0 0\" rpy=\"0 0 0\"/>\
             <axis xyz=\"{axis}\"/><limit effort=\"50\" velocity=\"2\" lower=\"-3\" upper=\"3\"/></joint>\n\
             <link name=\"link_{i}\"><inertial><origin xyz=\"0.1 0 0\" rpy=\"0 0 0\"/>\
             <mass value=\"0.5\"/><inertia ixx=\"0.001\" ixy=\"0\" ixz=\"0\" iyy=\"0.002\" iyz=\"0\" \
             izz=\"0.002\"/></inertial></link>\n"
        ));
    }
    xml.push_str("</robot>\n");
    std::fs::write(dir.join("chain.urdf"), xml).unwrap();
    dir
}

fn chain_scenario(n: usize) -> Result<Scenario, ScenarioError> {
    let text = format!(
        "[plant]\nmodel = \"urdf\"\nurdf = \"chain.urdf\"\ntip_link = \"link_{n}\"\n\
         rho_fluid = 0.0\n[nominal]\nmass_factor = 0.9\n\
         [reference]\nkind = \"sine\"\namplitude = 0.1\nomega = 1.0\n\
         [disturbance]\nkind = \"paper\"\n[limits]\ntorque = \"urdf\"\n\
         [timing]\nt_end = 0.2\nts = 0.01\n{CONTROLLERS}"
    );
    Scenario::from_toml_str_in(&text, &chain_urdf(n))
}

#[test]
fn every_joint_count_from_one_to_seven_runs_every_controller() {
    for n in [1, 2, 3, 4, 5, 6, 7] {
        let s = chain_scenario(n).unwrap();
        assert_eq!(s.joint_count().unwrap(), n);
        let runs: Vec<(bool, u64, bool)> = with_joint_count!(n, N => {
            run_all_n::<N>(&s, &RunOptions::default())
                .unwrap()
                .iter()
                .map(|r| {
                    check_run(r, 20, Some(50.0));
                    (r.compensate, r.metrics.samples, r.samples[5].dhat.is_some())
                })
                .collect()
        }, else Vec::new());
        assert_eq!(
            runs,
            [
                (false, 20, true),
                (false, 20, true),
                (false, 20, true),
                (true, 20, true)
            ],
            "N = {n}"
        );
        remove_chain(&s);
    }
}

/// Removes the folder of a [`chain_urdf`].
fn remove_chain(s: &Scenario) {
    if let Some(dir) = s.plant.urdf.as_ref().and_then(|u| u.urdf.parent()) {
        let _ = std::fs::remove_dir_all(dir);
    }
}

#[test]
fn more_than_seven_joints_is_an_error_naming_the_tip() {
    let e = chain_scenario(8).unwrap_err();
    let _ = std::fs::remove_dir_all(chain_urdf(8));
    assert_eq!(e.path(), Some("plant.tip_link"), "{e}");
    assert!(
        e.to_string().contains("the chain has 8 movable joints"),
        "{e}"
    );
}

#[test]
fn the_nominal_model_of_a_urdf_plant_follows_its_keys() {
    let q = tethys_core::Vector::<3>::new(0.1, 0.4, -0.6);
    let rest = tethys_core::Vector::<3>::zeros();
    let terms = |nominal: &str, of_nominal: bool| {
        let s = arm3(&ARM3.replace("[nominal]\nmass_factor = 0.9\n", nominal)).unwrap();
        tethys_scenario::inspect::<3>(&s, of_nominal, &q, &rest).unwrap()
    };
    let plant = terms("", false);
    assert_eq!(plant.joint_names, ["yaw", "shoulder", "elbow"]);
    // Empty: the plant itself.
    assert_eq!(terms("", true), plant);
    // Another URDF file (here the same arm) with the plant's tip and hydrodynamics.
    assert_eq!(terms("[nominal]\nurdf = \"arm3.urdf\"\n", true), plant);
    // The current acts on the drag: at rest the plant feels it, an unaware nominal does not.
    assert!(plant.drag.amax() > 0.0);
    let unaware = terms("[nominal]\ncurrent = [0.0, 0.0, 0.0]\n", true);
    assert_eq!(unaware.drag, rest);
    assert_eq!(unaware.mass_matrix, plant.mass_matrix);
    // Rigid: no buoyancy, drag or added mass.
    let rigid = terms("[nominal]\nmodel = \"rigid\"\n", true);
    assert_eq!(rigid.buoyancy, rest);
    assert_eq!(rigid.drag, rest);
    assert!(rigid.mass_matrix.trace() < plant.mass_matrix.trace());
    assert_eq!(rigid.gravity, plant.gravity);
    // Mass factors: every link, or one link.
    let light = terms("[nominal]\nmass_factor = 0.9\n", true);
    assert!(light.mass_matrix.trace() < plant.mass_matrix.trace());
    assert!((light.gravity - plant.gravity * 0.9).amax() < 1e-12);
    let last = terms("[nominal.link_mass_factor]\nlink_3 = 0.5\n", true);
    assert!(last.mass_matrix[(2, 2)] < plant.mass_matrix[(2, 2)]);
    assert_eq!(last.buoyancy, plant.buoyancy);
}

/// `torque_limit = "urdf"` on one controller applies the URDF's effort limits to that controller
/// alone, exactly as `[limits] torque = "urdf"` does for all; and it is an error on the two-link
/// arm, named by the controller's key.
#[test]
fn a_controller_takes_the_urdf_effort_limits_as_its_own() {
    // The test arm with weak actuators (1, 1 and 0.5 N·m), so that the limits act.
    let dir = std::env::temp_dir().join(format!("tethys-scenario-weak-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let xml = std::fs::read_to_string(fixtures().join("arm3.urdf"))
        .unwrap()
        .replace("effort=\"40\"", "effort=\"1\"")
        .replace("effort=\"20\"", "effort=\"0.5\"");
    let weak = dir.join("weak.urdf");
    std::fs::write(&weak, xml).unwrap();
    let file = ARM3.replace(
        "\"arm3.urdf\"",
        &format!("{:?}", weak.display().to_string()),
    );
    let global = arm3(&file).unwrap();
    let unlimited = arm3(&file.replace("[limits]\ntorque = \"urdf\"\n", "")).unwrap();
    let own = arm3(&file.replace("[limits]\ntorque = \"urdf\"\n", "").replace(
        "[[controllers]]\nkind = \"nftsm\"",
        "[[controllers]]\nkind = \"nftsm\"\ntorque_limit = \"urdf\"",
    ))
    .unwrap();
    assert!(own.limits.torque.is_none());
    // Written and read back, the choice stays `"urdf"`.
    assert!(own.to_toml_string().contains("torque_limit = \"urdf\""));
    assert_eq!(Scenario::from_toml_str(&own.to_toml_string()).unwrap(), own);

    let run = |s: &Scenario, i: usize| run_controller_n::<3>(s, i, &RunOptions::default()).unwrap();
    let limited = run(&own, 2);
    assert_eq!(limited.samples, run(&global, 2).samples);
    let within = |x: &tethys_sim::Sample<3>| x.tau[2].abs() <= 0.5 && x.tau.amax() <= 1.0;
    assert!(limited.samples.iter().all(within));
    // The limits act in this run, so the equality above says something ...
    let free = run(&unlimited, 2);
    assert!(!free.samples.iter().all(within), "the limits never acted");
    // ... and it is the NFTSM's alone: the SMC of the same file runs as without any limit.
    assert_eq!(run(&own, 0).samples, run(&unlimited, 0).samples);
    assert!(run(&global, 0).samples != run(&unlimited, 0).samples);
    std::fs::remove_dir_all(&dir).unwrap();

    let base = "[reference]\nkind = \"paper\"\n[timing]\nt_end = 0.1\nts = 0.01\n\
                [[controllers]]\nkind = \"smc\"\ntorque_limit = \"urdf\"\n";
    let e = Scenario::from_toml_str(base).unwrap_err();
    assert_eq!(e.path(), Some("controllers[0].torque_limit"), "{e}");
    let m = error_of(
        &ARM3
            .replace("arm3.urdf", "arm3-no-effort.urdf")
            .replace("[limits]\ntorque = \"urdf\"\n", "")
            .replace(
                "[[controllers]]\nkind = \"smc\"",
                "[[controllers]]\nkind = \"smc\"\ntorque_limit = \"urdf\"",
            ),
        "controllers[0].torque_limit",
    );
    assert!(m.contains("has no positive `<limit effort>`"), "{m}");
}

/// An override inside `plant.hydro` reaches the entries read from `hydro_file`: the file is
/// written out into `plant.hydro` first (its entries first), which leaves the plant as it was.
#[test]
fn overrides_reach_the_hydrodynamics_of_the_hydro_file() {
    let file = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../scenarios/alpha5-tracking.toml");
    let s = Scenario::from_file(&file)
        .unwrap()
        .with_override("timing.t_end", 0.3)
        .unwrap();
    let u = s.plant.urdf.as_ref().unwrap();
    assert!(u.hydro_file.is_some() && u.hydro.is_empty());
    let drag = "plant.hydro[1].cylinders[0].drag_coeff";

    // Set to the file's own value: the same plant, now written out in the scenario.
    let same = s.with_override(drag, 1.0).unwrap();
    let inlined = same.plant.urdf.as_ref().unwrap();
    assert!(inlined.hydro_file.is_none());
    assert_eq!(inlined.hydro[1].link, "link_2");
    assert_eq!(inlined.hydro[1].cylinders[0].drag_coeff, 1.0);
    assert_eq!(inlined.hydro.len(), 4);
    let base = run_all_n::<4>(&s, &RunOptions::metrics_only()).unwrap();
    assert_eq!(
        run_all_n::<4>(&same, &RunOptions::metrics_only()).unwrap(),
        base
    );
    // The written copy stands alone.
    let back = Scenario::from_toml_str(&same.to_toml_string()).unwrap();
    assert_eq!(back, same);

    // Another value changes the plant, and only that cylinder.
    let more = s.with_override(drag, 3.0).unwrap();
    let m = more.plant.urdf.as_ref().unwrap();
    assert_eq!(m.hydro[1].cylinders[0].drag_coeff, 3.0);
    assert_eq!(m.hydro[0], inlined.hydro[0]);
    assert!(run_all_n::<4>(&more, &RunOptions::metrics_only()).unwrap() != base);

    // An index past the file's entries is an unknown path, with the count in the message.
    let e = s.with_override("plant.hydro[9].volume", 1e-4).unwrap_err();
    assert_eq!(e.path(), Some("plant.hydro[9].volume"), "{e}");
}
