//! Tests of the error helpers.

use super::*;

#[test]
fn messages_are_one_line() {
    let e = CliError::input("first\n  second\n\nthird");
    assert_eq!(e.message, "first; second; third");
    assert_eq!(e.code, EXIT_INPUT);
}
