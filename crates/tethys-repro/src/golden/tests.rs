//! The golden comparison: within the tolerance is a match, beyond it a named difference, and
//! counts and hashes must agree exactly.

use super::*;
use crate::experiment::run_experiment;
use crate::pipeline::reproduction_scenario;
use std::sync::OnceLock;

/// A 1 s version of the reproduction scenario, computed once.
fn short() -> &'static GoldenFile {
    static FILE: OnceLock<GoldenFile> = OnceLock::new();
    FILE.get_or_init(|| {
        let scenario = reproduction_scenario()
            .with_override("timing.t_end", 1.0)
            .unwrap();
        GoldenFile::of(&run_experiment(&scenario, false).unwrap().0)
    })
}

#[test]
fn a_file_matches_itself_and_survives_a_json_round_trip() {
    let file = short();
    assert!(file.differences(file).is_empty());
    let text = serde_json::to_string_pretty(file).unwrap();
    let back: GoldenFile = serde_json::from_str(&text).unwrap();
    // serde_json's default float parser may land one ulp off (no `float_roundtrip` feature):
    // far inside the tolerance.
    assert!(back.differences(file).is_empty());
    for (a, b) in back.controllers.iter().zip(&file.controllers) {
        for (x, y) in a.eci.iter().zip(&b.eci) {
            assert!((x - y).abs() <= 4.0 * f64::EPSILON * y.abs(), "{x} vs {y}");
        }
        assert_eq!(a.trace_hash, b.trace_hash);
    }
}

#[test]
fn differences_beyond_the_tolerance_are_named() {
    let file = short();
    let mut nudged = file.clone();
    nudged.controllers[0].iae[1] *= 1.0 + 1e-12;
    assert!(nudged.differences(file).is_empty(), "1e-12 is within 1e-9");

    let mut changed = file.clone();
    changed.controllers[3].eci[0] *= 1.0 + 1e-6;
    let diff = changed.differences(file);
    assert_eq!(diff.len(), 1);
    assert!(diff[0].starts_with("cnft-asta.eci[0]"), "{diff:?}");

    let mut hashed = file.clone();
    hashed.controllers[1].trace_hash = "0x0000000000000000".to_owned();
    let diff = hashed.differences(file);
    assert_eq!(diff.len(), 1);
    assert!(diff[0].contains("trace_hash"), "{diff:?}");

    let mut counted = file.clone();
    counted.controllers[2].tau_sign_reversals[0] += 1;
    assert_eq!(counted.differences(file).len(), 1);

    let mut fewer = file.clone();
    fewer.controllers.pop();
    assert!(fewer.differences(file)[0].starts_with("controllers:"));
}

#[test]
fn check_or_bless_writes_then_matches_and_reports_a_missing_file() {
    let dir = std::env::temp_dir().join(format!("tethys-repro-golden-{}", std::process::id()));
    let path = dir.join("golden.json");
    let scenario = reproduction_scenario()
        .with_override("timing.t_end", 1.0)
        .unwrap();
    let exp = run_experiment(&scenario, false).unwrap().0;
    assert_eq!(
        check_or_bless(&exp, &path, false).unwrap(),
        GoldenCheck::Missing
    );
    assert_eq!(
        check_or_bless(&exp, &path, true).unwrap(),
        GoldenCheck::Blessed
    );
    assert_eq!(
        check_or_bless(&exp, &path, false).unwrap(),
        GoldenCheck::Match
    );
    std::fs::write(&path, "{ not json").unwrap();
    assert!(matches!(
        check_or_bless(&exp, &path, false),
        Err(ReproError::Golden { .. })
    ));
    std::fs::remove_dir_all(&dir).unwrap();
}
