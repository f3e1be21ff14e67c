//! Unit tests of `resume`.

use super::*;

fn header() -> Vec<String> {
    ["run", "controller", "x"].map(str::to_owned).to_vec()
}

const FILE: &str = "run,controller,x\n1,a,0.5\n1,b,0.6\n3,a,\"q,\"\"\"\n3,b,2\n5,a,7\n";

#[test]
fn whole_runs_of_the_prefix_are_kept() {
    let k = kept_rows(FILE.as_bytes(), &header(), &[1, 3, 5], &["a", "b"]);
    assert_eq!(k.runs, 2);
    assert_eq!(k.records.len(), 4);
    assert_eq!(k.records[2][2], "q,\"");
    // The kept bytes end after run 3's last row; run 5 lacks controller b.
    assert_eq!(
        &FILE[..usize::try_from(k.bytes).unwrap()],
        &FILE[..FILE.len() - 6]
    );
}

#[test]
fn a_cut_line_a_stranger_row_or_another_header_is_not_kept() {
    // A line cut mid-write (no end) is dropped.
    let cut = &FILE[..FILE.len() - 12];
    let k = kept_rows(cut.as_bytes(), &header(), &[1, 3, 5], &["a", "b"]);
    assert_eq!(k.runs, 1);
    // A run that is not the shard's next one ends what is kept.
    let k = kept_rows(FILE.as_bytes(), &header(), &[1, 5], &["a", "b"]);
    assert_eq!((k.runs, k.records.len()), (1, 2));
    // Another controller order.
    let k = kept_rows(FILE.as_bytes(), &header(), &[1, 3], &["b", "a"]);
    assert_eq!((k.runs, k.bytes), (0, 17));
    let other = ["run", "controller", "y"].map(str::to_owned).to_vec();
    assert_eq!(
        kept_rows(FILE.as_bytes(), &other, &[1], &["a", "b"]).bytes,
        0
    );
    assert_eq!(kept_rows(b"run,contr", &header(), &[1], &["a"]).bytes, 0);
}

#[test]
fn runs_lists_are_short() {
    assert_eq!(runs_list(&[]), "none");
    assert_eq!(runs_list(&[1, 5]), "runs 1, 5");
    let many: Vec<u64> = (0..30).collect();
    assert!(runs_list(&many).ends_with("19, …"));
}
