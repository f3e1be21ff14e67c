//! Unit tests of positions and of the classification of serde messages.

use super::{classify, line_col};
use crate::error::ScenarioError;
use crate::path::KeyPath;

#[test]
fn line_col_counts_from_one_in_characters() {
    let text = "a = 1\nβγ = 2\n";
    assert_eq!(line_col(text, 0), (1, 1));
    assert_eq!(line_col(text, 6), (2, 1));
    // "βγ" is 4 bytes; byte 10 is the space after it, the 3rd character.
    assert_eq!(line_col(text, 10), (2, 3));
}

#[test]
fn unknown_field_message_gives_key_expected_list_and_suggestion() {
    let path = KeyPath::root().key("plant").key("mm1");
    let e = classify(
        path,
        "unknown field `mm1`, expected one of `model`, `m1`, `m2`",
        Some((3, 1)),
    );
    match e {
        ScenarioError::UnknownKey {
            path,
            suggestion,
            expected,
            ..
        } => {
            assert_eq!(path, "plant.mm1");
            assert_eq!(suggestion.as_deref(), Some("plant.m1"));
            assert_eq!(expected, ["model", "m1", "m2"]);
        }
        other => panic!("unexpected {other:?}"),
    }
}
