//! `with_override`: numeric keys by dotted path, validated like a file.

use tethys_scenario::{
    ControlLaw, ExponentSpec, JointValues, Scenario, ScenarioError, Signal, examples,
};

#[test]
fn overrides_set_the_named_key_and_nothing_else() {
    let paper = Scenario::paper();
    let s = paper.with_override("plant.m1", 4.0).unwrap();
    assert_eq!(s.plant.arm.m1, 4.0);
    let mut expected = paper.clone();
    expected.plant.arm.m1 = 4.0;
    assert_eq!(s, expected);

    let s = paper.with_override("nominal.mass_factor", 0.8).unwrap();
    assert_eq!(s.nominal.mass_factor, Some(0.8));

    let s = paper.with_override("initial.q0[0]", -0.2).unwrap();
    assert_eq!(s.initial.q0, JointValues::pair(-0.2, 0.15));

    let s = paper.with_override("controllers[3].k1", 7.5).unwrap();
    let ControlLaw::CnftAsta { params, .. } = &s.controllers[3].law else {
        panic!("controller 3 is cnft-asta")
    };
    assert_eq!(params.k1, JointValues::all(7.5));

    let s = paper.with_override("timing.t_end", 0.5).unwrap();
    assert_eq!(s.timing.t_end, 0.5);
}

#[test]
fn integral_values_work_for_integer_keys() {
    let s = Scenario::paper()
        .with_override("timing.substeps", 4.0)
        .unwrap();
    assert_eq!(s.timing.substeps, 4);
    let s = Scenario::paper()
        .with_override("controllers[1].surface.l", 11.0)
        .unwrap();
    let ControlLaw::Nsm { surface, .. } = &s.controllers[1].law else {
        panic!("controller 1 is nsm")
    };
    assert_eq!(surface.exponent, ExponentSpec::Odd { l: 11, p: 7 });
}

#[test]
fn alternatives_replace_each_other() {
    let s = Scenario::paper().with_override("timing.h", 0.002).unwrap();
    assert_eq!(s.timing.substeps, 5);
    let s = Scenario::paper()
        .with_override("controllers[2].surface.lp", 1.25)
        .unwrap();
    let ControlLaw::Nftsm { surface, .. } = &s.controllers[2].law else {
        panic!("controller 2 is nftsm")
    };
    assert_eq!(surface.exponent, ExponentSpec::Ratio(1.25));
}

#[test]
fn disturbance_amplitude_of_a_sine() {
    let s = Scenario::from_toml_str(examples::STEP_SETPOINT).unwrap();
    let s = s.with_override("disturbance.amplitude", 2.0).unwrap();
    let Signal::Sine { amplitude, .. } = s.disturbance else {
        panic!("the example's disturbance is a sine")
    };
    assert_eq!(amplitude, JointValues::all(2.0));
    let s = s.with_override("disturbance.amplitude[1]", 0.5).unwrap();
    let Signal::Sine { amplitude, .. } = s.disturbance else {
        panic!("still a sine")
    };
    assert_eq!(amplitude, JointValues::pair(2.0, 0.5));
}

#[test]
fn unknown_paths_are_reported_with_a_suggestion() {
    let paper = Scenario::paper();
    let e = paper.with_override("plant.mass", 1.0).unwrap_err();
    assert!(matches!(e, ScenarioError::UnknownPath { .. }), "{e:?}");
    assert_eq!(e.path(), Some("plant.mass"));
    let e = paper.with_override("plant.m11", 1.0).unwrap_err();
    assert!(e.to_string().contains("did you mean `plant.m1`?"), "{e}");
    let e = paper.with_override("contrllers[0].k", 1.0).unwrap_err();
    assert!(e.to_string().contains("did you mean `controllers`?"), "{e}");
    // Index beyond the list.
    let e = paper.with_override("controllers[7].k", 1.0).unwrap_err();
    assert!(e.to_string().contains("has 4 entries"), "{e}");
    // A key of another kind.
    let e = paper.with_override("controllers[0].k1", 1.0).unwrap_err();
    assert!(matches!(e, ScenarioError::UnknownPath { .. }), "{e:?}");
    // The paper disturbance has no parameters.
    let e = paper
        .with_override("disturbance.amplitude", 1.0)
        .unwrap_err();
    assert!(matches!(e, ScenarioError::UnknownPath { .. }), "{e:?}");
    // Not a number.
    let e = paper.with_override("controllers[0].name", 1.0).unwrap_err();
    assert!(e.to_string().contains("a string, not a number"), "{e}");
    let e = paper.with_override("plant", 1.0).unwrap_err();
    assert!(e.to_string().contains("a table, not a number"), "{e}");
    // Malformed paths.
    for bad in ["", "plant..m1", "[0]", "plant.m1[", "plant.m 1"] {
        let e = paper.with_override(bad, 1.0).unwrap_err();
        assert!(
            matches!(e, ScenarioError::UnknownPath { .. }),
            "{bad}: {e:?}"
        );
    }
}

#[test]
fn overridden_values_are_validated_like_a_file() {
    let e = Scenario::paper()
        .with_override("controllers[2].surface.lp", 0.778)
        .unwrap_err();
    assert!(matches!(e, ScenarioError::Invalid { .. }), "{e:?}");
    assert_eq!(e.path(), Some("controllers[2].surface.lp"));
    assert_eq!(e.position(), None);
    let e = Scenario::paper()
        .with_override("timing.h", 0.003)
        .unwrap_err();
    assert_eq!(e.path(), Some("timing.h"));
    let e = Scenario::paper()
        .with_override("timing.t_end", 0.001)
        .unwrap_err();
    assert_eq!(e.path(), Some("timing.t_end"));
    let e = Scenario::paper()
        .with_override("timing.substeps", -1.0)
        .unwrap_err();
    assert_eq!(e.path(), Some("timing.substeps"));
}

#[test]
fn several_overrides_apply_in_order() {
    let s = Scenario::paper()
        .with_overrides([("plant.m1", 4.0), ("plant.m1", 5.0), ("plant.m2", 1.0)])
        .unwrap();
    assert_eq!((s.plant.arm.m1, s.plant.arm.m2), (5.0, 1.0));
}
