//! Unit tests of the edit distance and the suggestion rule.

use super::{edit_distance, suggest};

#[test]
fn edit_distance_counts_single_edits_and_transpositions() {
    assert_eq!(edit_distance("controllers", "controllers"), 0);
    assert_eq!(edit_distance("contrllers", "controllers"), 1); // deletion
    assert_eq!(edit_distance("controlers", "controllers"), 1);
    assert_eq!(edit_distance("tiimng", "timing"), 1); // transposition
    assert_eq!(edit_distance("", "abc"), 3);
    assert_eq!(edit_distance("kitten", "sitting"), 3);
}

#[test]
fn suggestion_needs_a_plausible_typo() {
    let keys = ["plant", "nominal", "controllers", "timing"];
    assert_eq!(suggest("contrllers", keys).as_deref(), Some("controllers"));
    assert_eq!(suggest("Timing", keys).as_deref(), Some("timing"));
    assert_eq!(suggest("zzzzzz", keys), None);
    assert_eq!(suggest("x", ["k"]).as_deref(), Some("k"));
}
