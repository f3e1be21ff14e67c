//! Unit tests of `status`.

use super::*;

#[test]
fn index_lists_are_slurms() {
    assert_eq!(index_list(&[]), "");
    assert_eq!(index_list(&[3]), "3");
    assert_eq!(index_list(&[1, 3, 5, 6, 7, 9]), "1,3,5-7,9");
    assert_eq!(index_list(&[0, 1, 2, 3]), "0-3");
}
