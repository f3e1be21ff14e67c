//! The example files: `paper.toml` is `Scenario::paper()`, and every example parses and runs.

use tethys_scenario::{
    ControllerKind, JointValues, ObserverSpec, PlantModel, RunOptions, Scenario, SensorSpec,
    Signal, examples, run_all_with,
};

#[test]
fn paper_toml_equals_scenario_paper() {
    let parsed = Scenario::from_toml_str(examples::PAPER).unwrap();
    assert_eq!(parsed, Scenario::paper());
}

#[test]
fn scenario_paper_is_the_reproduction_scenario_of_notes_22() {
    let s = Scenario::paper();
    assert_eq!(s.timing.t_end, 20.0);
    assert_eq!(s.timing.ts, 0.01);
    assert_eq!(s.timing.h(), 0.001);
    assert_eq!(s.initial.q0, JointValues::pair(0.15, 0.15));
    assert_eq!(s.initial.qd0, JointValues::pair(0.0, 0.0));
    assert_eq!(s.nominal.resolve(&s.plant), (s.plant.model, s.plant.arm));
    assert_eq!(s.plant.model, PlantModel::Underwater);
    assert_eq!(s.plant.arm, tethys_plant::TwoLinkParams::paper());
    assert_eq!(s.reference, Signal::Paper);
    assert_eq!(s.disturbance, Signal::Paper);
    assert_eq!(s.sensor, SensorSpec::Perfect);
    assert!(matches!(s.observer, ObserverSpec::Hostdo(_)));
    let kinds: Vec<_> = s.controllers.iter().map(|c| c.kind()).collect();
    assert_eq!(kinds, ControllerKind::ALL);
    let compensating: Vec<_> = s.controllers.iter().map(|c| c.compensate).collect();
    assert_eq!(compensating, [false, false, false, true]);
    assert!(s.controllers.iter().all(|c| c.torque_limit.is_none()));
    s.validate().unwrap();
}

#[test]
fn the_files_in_scenarios_are_the_compiled_in_examples() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../scenarios");
    let mut names: Vec<String> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|n| n.ends_with(".toml"))
        .collect();
    names.sort();
    let mut expected: Vec<String> = examples::ALL
        .iter()
        .chain(&examples::URDF)
        .map(|(n, _)| format!("{n}.toml"))
        .collect();
    expected.sort();
    assert_eq!(names, expected);
    for (name, text) in examples::ALL {
        let on_disk = Scenario::from_file(dir.join(format!("{name}.toml"))).unwrap();
        assert_eq!(on_disk, Scenario::from_toml_str(text).unwrap(), "{name}");
    }
    for (name, text) in examples::URDF {
        let on_disk = Scenario::from_file(dir.join(format!("{name}.toml"))).unwrap();
        assert_eq!(
            on_disk,
            Scenario::from_toml_str_in(text, &dir).unwrap(),
            "{name}"
        );
    }
}

#[test]
fn template_is_the_paper_scenario_shortened_to_5_s() {
    let t = Scenario::from_toml_str(examples::TEMPLATE).unwrap();
    let mut expected = Scenario::paper()
        .with_override("timing.t_end", 5.0)
        .unwrap();
    expected.name = t.name.clone();
    expected.description = t.description.clone();
    assert_eq!(t, expected);
}

#[test]
fn mass_mismatch_scales_only_the_nominal_masses() {
    let s = Scenario::from_toml_str(examples::MASS_MISMATCH).unwrap();
    let (_, nominal) = s.nominal.resolve(&s.plant);
    let truth = s.plant.arm;
    assert_eq!(nominal, truth.with_mass_factor(0.8));
    assert_eq!(truth, tethys_plant::TwoLinkParams::paper());
}

#[test]
fn every_example_runs_for_half_a_second() {
    for (name, text) in examples::ALL {
        let s = Scenario::from_toml_str(text)
            .unwrap()
            .with_override("timing.t_end", 0.5)
            .unwrap();
        let runs = run_all_with(&s, &RunOptions::default()).unwrap();
        assert_eq!(runs.len(), s.controllers.len(), "{name}");
        let expected_samples = (0.5 / s.timing.ts).round() as usize;
        for r in &runs {
            assert!(
                r.outcome.is_completed(),
                "{name}/{}: {}",
                r.name,
                r.outcome.stop
            );
            assert_eq!(r.samples.len(), expected_samples, "{name}/{}", r.name);
            assert!(
                r.metrics.rmse.iter().all(|v| v.is_finite()),
                "{name}/{}",
                r.name
            );
        }
    }
}
