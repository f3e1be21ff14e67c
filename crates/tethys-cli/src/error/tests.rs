//! Tests of the error helpers.

use super::*;

#[test]
fn messages_are_one_line() {
    let e = CliError::input("first\n  second\n\nthird");
    assert_eq!(e.message, "first; second; third");
    assert_eq!(e.code, EXIT_INPUT);
}

#[test]
fn suggestions_catch_typos_only() {
    let names = ["smc", "nsm", "nftsm", "cnft-asta"];
    assert_eq!(suggest("cnft-asat", names), Some("cnft-asta"));
    assert_eq!(suggest("nftms", names), Some("nftsm"));
    assert_eq!(suggest("pid", names), None);
    assert_eq!(edit_distance("abc", "abc"), 0);
    assert_eq!(edit_distance("ab", "ba"), 1);
    assert_eq!(edit_distance("", "abc"), 3);
}
