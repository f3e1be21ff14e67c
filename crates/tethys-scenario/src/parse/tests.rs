//! Unit tests of the classification of serde messages.

use super::classify;
use crate::error::ScenarioError;
use crate::path::KeyPath;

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
