//! Tests of shard names and of the completeness checks of `merge`.

use super::*;

#[test]
fn shard_file_names_round_trip() {
    let s = Shard {
        index: 3,
        count: 10,
    };
    let name = runs_file_name(Some(s));
    assert_eq!(name, "runs.shard-3-of-10.csv");
    assert_eq!(shard_of_file(Path::new(&format!("out/{name}"))), Some(s));
    assert_eq!(shard_of_file(Path::new("runs.csv")), None);
    assert_eq!(shard_of_file(Path::new("runs.shard-3-of-3.csv")), None);
    assert_eq!(runs_file_name(None), "runs.csv");
}

fn rec(run: u64, controller: &str) -> Vec<String> {
    vec![run.to_string(), controller.to_owned()]
}

#[test]
fn complete_runs_pass_and_gaps_are_named() {
    let p = Path::new("f.csv");
    let recs = [
        rec(0, "a"),
        rec(0, "b"),
        rec(1, "a"),
        rec(1, "b"),
        rec(3, "a"),
        rec(3, "b"),
    ];
    let rows: Vec<(u64, &Vec<String>, &Path)> =
        recs.iter().map(|r| (r[0].parse().unwrap(), r, p)).collect();
    let e = check_complete(&rows, None).unwrap_err();
    assert!(
        e.message
            .contains("1 runs are missing (the first is run 2)"),
        "{}",
        e.message
    );
    assert!(check_complete(&rows[..4], None).is_ok());
    let e = check_complete(&rows[..4], Some(3)).unwrap_err();
    assert!(e.message.contains("run 2"), "{}", e.message);
    let e = check_complete(&rows[..3], None).unwrap_err();
    assert!(
        e.message.contains("run 1 has no row for controller `b`"),
        "{}",
        e.message
    );
}
