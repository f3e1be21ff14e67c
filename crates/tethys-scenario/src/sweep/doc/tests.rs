//! Tests of the spanned document.

use super::*;

const TEXT: &str = "b = 1\na = [2.5, 3]\n[t]\nz.y = \"s\"\n[[arr]]\nk = 1\n[[arr]]\nk = 2\n";

#[test]
fn entries_keep_file_order_and_values() {
    let doc = parse(TEXT).unwrap();
    let keys: Vec<&str> = doc.root.iter().map(|e| e.key.as_str()).collect();
    assert_eq!(keys, ["b", "a", "t", "arr"]);
    assert_eq!(doc.root[0].item.node, Node::Integer(1));
    let Node::Array(a) = &doc.root[1].item.node else {
        panic!("not an array")
    };
    assert_eq!(a[0].node.as_f64(), Some(2.5));
}

#[test]
fn locate_finds_keys_values_and_array_items() {
    let doc = parse(TEXT).unwrap();
    let at = |p: &str, k: bool| {
        let path = KeyPath::parse_any_keys(p).ok()?;
        locate(&doc.root, &path, k).map(|s| line_and_column(TEXT, s.start))
    };
    assert_eq!(at("b", false), Some((1, 5)));
    assert_eq!(at("b", true), Some((1, 1)));
    assert_eq!(at("a[1]", false), Some((2, 11)));
    assert_eq!(at("t.z.y", false), Some((4, 7)));
    assert_eq!(at("arr[1].k", false), Some((8, 5)));
    // The deepest part that exists.
    assert_eq!(at("t.z.nope", false), Some((4, 1)));
    assert_eq!(at("nope", false), None);
}

#[test]
fn syntax_errors_have_a_position() {
    let (line, _, message) = parse("a = 1\nb = = 2\n").unwrap_err();
    assert_eq!(line, 2);
    assert!(message.starts_with("invalid TOML"), "{message}");
}

/// Issue 16, case 8: an integer beyond TOML's range says so, not "u64 value was too large".
#[test]
fn an_integer_beyond_toml_says_its_range() {
    let (line, _, message) = parse("name = \"s\"\nseed = 18446744073709551615\n").unwrap_err();
    assert_eq!(line, 2);
    assert!(message.contains("9223372036854775807"), "{message}");
    assert!(!message.contains("u64"), "{message}");
}

/// A quoted key may hold any character, and the scenario's errors name it as written: it is
/// found all the same.
#[test]
fn locate_finds_quoted_keys() {
    let text = "[t]\n\"a b\" = 1\n\"é\" = { x = 2 }\n";
    let doc = parse(text).unwrap();
    let at = |p: &str| {
        let path = KeyPath::parse_any_keys(p).ok()?;
        locate(&doc.root, &path, true).map(|s| line_and_column(text, s.start))
    };
    assert_eq!(at("t.a b"), Some((2, 1)));
    assert_eq!(at("t.é.x"), Some((3, 9)));
}
