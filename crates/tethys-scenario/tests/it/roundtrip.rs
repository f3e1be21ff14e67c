//! `to_toml_string` writes a document that reads back to an equal scenario.

use tethys_scenario::{Scenario, examples};

#[test]
fn every_example_round_trips_through_toml() {
    for (name, text) in examples::ALL {
        let s = Scenario::from_toml_str(text).unwrap();
        let written = s.to_toml_string();
        let back =
            Scenario::from_toml_str(&written).unwrap_or_else(|e| panic!("{name}: {e}\n{written}"));
        assert_eq!(back, s, "{name}");
    }
}

/// The `Serialize` form (the file form, embedded in other documents such as `tethys run`'s
/// `metrics.json`) reads back through `Deserialize` from JSON too, with a controller of every
/// kind and CNFT-ASTA on every surface, and has a key only where the controller's kind has it.
#[test]
fn every_example_round_trips_through_json() {
    let surfaces = "[[controllers]]\nkind = \"cnft-asta\"\nname = \"on-linear\"\ncompensate = false\n[controllers.surface]\n\
                    kind = \"linear\"\n[[controllers]]\nkind = \"cnft-asta\"\nname = \"on-nsm\"\ncompensate = false\n\
                    [controllers.surface]\nkind = \"nsm\"\nlp = 1.4\n[observer]\nkind = \"none\"\n";
    let extra = format!(
        "[timing]\nt_end = 1.0\nts = 0.01\n[reference]\nkind = \"paper\"\n[[controllers]]\n\
         kind = \"nsm\"\n{surfaces}"
    );
    for (name, text) in examples::ALL
        .into_iter()
        .chain([("surfaces", extra.as_str())])
    {
        let s = Scenario::from_toml_str(text).unwrap();
        let json = serde_json::to_string(&s).unwrap();
        let back: Scenario =
            serde_json::from_str(&json).unwrap_or_else(|e| panic!("{name}: {e}\n{json}"));
        assert_eq!(back, s, "{name}");
        let value: serde_json::Value = serde_json::from_str(&json).unwrap();
        for c in value["controllers"].as_array().unwrap() {
            let cnft = c["kind"] == "cnft-asta";
            assert_eq!(c.get("k1").is_some(), cnft, "{name}: {c}");
            assert_eq!(c.get("k").is_some(), !cnft, "{name}: {c}");
        }
    }
}

#[test]
fn paper_document_spells_out_table_1() {
    let text = Scenario::paper().to_toml_string();
    for needle in [
        "m1 = 3.39",
        "zeta2 = 22.0",
        "k1 = 15.0",
        "phi = 1.3",
        "l = 9",
        "p = 7",
        "t_end = 20.0",
        "q0 = [0.15, 0.15]",
    ] {
        assert!(text.contains(needle), "missing `{needle}` in\n{text}");
    }
}

#[test]
fn serde_round_trip_through_a_value_tree() {
    use serde::Deserialize as _;
    let s = Scenario::from_toml_str(examples::CUSTOM_ARM).unwrap();
    let tree = toml::Value::try_from(&s).unwrap();
    let back = Scenario::deserialize(tree).unwrap();
    assert_eq!(back, s);
    assert_eq!(s.controller_index("cnft-asta-tuned"), Some(1));
    assert_eq!(s.controller_index("smc"), None);
    // Deserializing validates.
    let mut bad = toml::Value::try_from(s.clone()).unwrap();
    bad["plant"]["m1"] = toml::Value::Float(-1.0);
    let e = Scenario::deserialize(bad).unwrap_err();
    assert!(e.to_string().contains("plant.m1"), "{e}");
}
