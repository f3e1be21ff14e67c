//! Unit tests of the key-path parser: its messages, and the one difference of its two forms.

use super::{KeyPath, Segment};

#[test]
fn paths_read_back_as_written() {
    for text in [
        "timing.t_end",
        "controllers[1].surface.k1",
        "initial.q0[0]",
        "a[1][2].b-c",
    ] {
        assert_eq!(KeyPath::parse(text).unwrap().render(), text);
        assert_eq!(KeyPath::parse_any_keys(text).unwrap().render(), text);
    }
}

#[test]
fn bad_paths_say_what_is_wrong() {
    let err = |text: &str| KeyPath::parse(text).unwrap_err();
    assert_eq!(err("  "), "the path is empty");
    assert_eq!(err("[0].a"), "a path starts with a key, not an index");
    assert_eq!(err("a[1"), "an index `[` is not closed by `]`");
    assert_eq!(err("a[x]"), "`[x]` is not an index (0, 1, 2, …)");
    assert_eq!(err("a[1]b"), "expected `.` or `[` before `b`");
    assert_eq!(err("a..b"), "`` is not a key name");
    assert_eq!(err("a."), "`` is not a key name");
    assert_eq!(err("plant.m 1"), "`m 1` is not a key name");
}

#[test]
fn any_keys_differ_only_in_what_a_key_is() {
    let path = KeyPath::parse_any_keys(" a b.é[2]").unwrap();
    assert_eq!(
        path.segments(),
        [
            Segment::Key(" a b".into()),
            Segment::Key("é".into()),
            Segment::Index(2)
        ]
    );
    for bad in ["", "[0]", "a[1", "a[x]", "a[1]b", "a..b", "a."] {
        assert!(KeyPath::parse_any_keys(bad).is_err(), "{bad}");
    }
}
