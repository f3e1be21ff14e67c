//! Unit tests of the edit distance, the two suggestion rules, the hint and positions.

use super::{did_you_mean, edit_distance, line_and_column, suggest};

#[test]
fn edit_distance_counts_single_edits_and_transpositions() {
    assert_eq!(edit_distance("controllers", "controllers"), 0);
    assert_eq!(edit_distance("contrllers", "controllers"), 1); // deletion
    assert_eq!(edit_distance("controlers", "controllers"), 1);
    assert_eq!(edit_distance("tiimng", "timing"), 1); // transposition
    assert_eq!(edit_distance("ab", "ba"), 1);
    assert_eq!(edit_distance("", "abc"), 3);
    assert_eq!(edit_distance("abc", ""), 3);
    assert_eq!(edit_distance("kitten", "sitting"), 3);
}

#[test]
fn suggestion_needs_a_plausible_typo() {
    let keys = ["plant", "nominal", "controllers", "timing"];
    assert_eq!(suggest("contrllers", keys), Some("controllers"));
    assert_eq!(suggest("Timing", keys), Some("timing"));
    assert_eq!(suggest("zzzzzz", keys), None);
    assert_eq!(suggest("x", ["k"]), Some("k"));
    assert_eq!(suggest("x", []), None);
    // The first of equally near keys.
    assert_eq!(suggest("ab", ["ax", "ay"]), Some("ax"));
}

#[test]
fn suggestions_of_names_catch_typos_only() {
    let names = ["smc", "nsm", "nftsm", "cnft-asta"];
    assert_eq!(suggest("cnft-asat", names), Some("cnft-asta"));
    assert_eq!(suggest("NFTMS", names), Some("nftsm"));
    assert_eq!(suggest("cnft_asta", names), Some("cnft-asta"));
    assert_eq!(suggest("pid", names), None);
}

/// `-` and `_` count as one character, for keys and names alike.
#[test]
fn dashes_and_underscores_are_alike() {
    assert_eq!(suggest("a-b", ["a_c"]), Some("a_c"));
    assert_eq!(
        suggest("log-uniform", ["uniform", "log_uniform"]),
        Some("log_uniform")
    );
}

#[test]
fn hints_suggest_or_fall_back() {
    assert_eq!(
        did_you_mean(Some("k1"), String::new),
        ", did you mean `k1`?"
    );
    assert_eq!(did_you_mean(None, || " (none)".to_owned()), " (none)");
}

#[test]
fn line_and_column_count_from_one_in_characters() {
    let text = "a = 1\nβγ = 2\n";
    assert_eq!(line_and_column(text, 0), (1, 1));
    assert_eq!(line_and_column(text, 6), (2, 1));
    // "βγ" is 4 bytes; byte 10 is the space after it, the 3rd character.
    assert_eq!(line_and_column(text, 10), (2, 3));
    // Past the end: the end.
    assert_eq!(line_and_column(text, 1000), (3, 1));
}
