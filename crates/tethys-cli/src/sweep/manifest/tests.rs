//! Unit tests of `manifest`.

use super::*;

fn identity() -> Identity {
    Identity {
        tool: "tethys 0.1.0".to_owned(),
        sweep: "s".to_owned(),
        sweep_file: "s.toml".to_owned(),
        sweep_file_sha256: sha256(b"sweep"),
        scenario_sha256: sha256(b"scenario"),
        overrides: vec!["timing.T=0.3".to_owned()],
        files: vec![
            ("arm.urdf".to_owned(), sha256(b"urdf")),
            ("a.toml".to_owned(), sha256(b"scenario file")),
        ],
        seed: 42,
        runs_total: 12,
        controllers: vec!["smc".to_owned(), "nftsm".to_owned()],
    }
}

#[test]
fn sha256_is_the_standard_one() {
    // FIPS 180-2's example "abc".
    assert_eq!(
        sha256(b"abc"),
        "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad"
    );
}

#[test]
fn a_manifest_reads_back_equal() {
    let m = Manifest {
        identity: identity(),
        shard: Some(Shard { index: 1, count: 4 }),
        shard_runs: 3,
        rows_expected: 6,
        complete: false,
        rows: 2,
        runs_file: "runs.shard-1-of-4.csv".to_owned(),
        runs_sha256: None,
        owner: Some(("node7".to_owned(), 4242)),
        argv: vec!["tethys".to_owned(), "sweep".to_owned()],
    };
    assert_eq!(Manifest::from_json(&m.to_json()), Ok(m.clone()));
    let whole = Manifest {
        shard: None,
        complete: true,
        runs_sha256: Some(sha256(b"rows")),
        owner: None,
        ..m
    };
    assert_eq!(Manifest::from_json(&whole.to_json()), Ok(whole));
    assert!(
        Manifest::from_json("{}")
            .unwrap_err()
            .contains("not a manifest")
    );
}

#[test]
fn every_identity_field_that_changes_the_rows_is_a_difference() {
    let a = identity();
    assert_eq!(a.difference(&a.clone()), None);
    let with = |f: &dyn Fn(&mut Identity)| {
        let mut b = a.clone();
        f(&mut b);
        a.difference(&b).expect("a difference")
    };
    assert_eq!(with(&|b| b.seed = 7), "seed 7 instead of 42");
    assert!(with(&|b| b.tool = "tethys 0.2.0".to_owned()).contains("made by tethys 0.2.0"));
    assert!(with(&|b| b.sweep_file_sha256 = sha256(b"other")).contains("another sweep file"));
    let overrides = with(&|b| {
        b.scenario_sha256 = sha256(b"x");
        b.overrides = Vec::new();
    });
    assert_eq!(
        overrides,
        "another scenario: overrides none instead of `timing.T=0.3`"
    );
    assert!(with(&|b| b.scenario_sha256 = sha256(b"x")).contains("edited"));
    assert!(with(&|b| b.files[0].1 = sha256(b"y")).contains("`arm.urdf` differs"));
    assert_eq!(with(&|b| b.runs_total = 13), "13 runs instead of 12");
    assert!(with(&|b| b.controllers.pop().map_or((), drop)).contains("controllers `smc`"));
    // The sweep's name and the files' paths alone are not a difference (a copied folder).
    let mut moved = a.clone();
    moved.sweep_file = "elsewhere/s.toml".to_owned();
    moved.files[0].0 = "elsewhere/arm.urdf".to_owned();
    moved.sweep = "renamed".to_owned();
    assert_eq!(a.difference(&moved), None);
}

#[test]
fn manifest_names_follow_the_runs_file() {
    assert_eq!(manifest_file_name("runs.csv"), "runs.manifest.json");
    assert_eq!(
        manifest_file_name("runs.shard-2-of-8.csv"),
        "runs.shard-2-of-8.manifest.json"
    );
    assert_eq!(
        manifest_path(Path::new("out/runs.shard-0-of-2.csv")),
        Path::new("out/runs.shard-0-of-2.manifest.json")
    );
}
