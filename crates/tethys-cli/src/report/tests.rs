//! Tests of the report helpers.

use super::*;

#[test]
fn metric_columns_cover_every_metric_per_joint() {
    let cols = metric_columns();
    assert_eq!(cols.len(), metric_names().len() * JOINTS);
    assert_eq!(&cols[..4], ["IAE_1", "IAE_2", "RMSE_1", "RMSE_2"]);
    assert!(cols.contains(&"observer_error_rms_2".to_owned()));
    assert!(cols.contains(&"tau_sign_reversals_1".to_owned()));
}

#[test]
fn absent_metrics_are_empty_cells() {
    let mut m = all_metrics();
    m.observer_error_rms = None;
    m.iae = Vector::<JOINTS>::new(1.5, 2.5);
    let cells = metric_cells(&m);
    let cols = metric_columns();
    let at = |c: &str| cells[cols.iter().position(|x| x == c).unwrap()];
    assert_eq!(at("IAE_2"), Some(2.5));
    assert_eq!(at("observer_error_rms_1"), None);
    let json = metrics_json(&m);
    assert_eq!(json["IAE"], json!([1.5, 2.5]));
    assert!(json["observer_error_rms"].is_null());
}

#[test]
fn numbers_are_readable() {
    assert_eq!(num(0.0), "0");
    assert_eq!(num(18.12), "18.12");
    assert_eq!(num(0.022718), "0.022718");
    assert_eq!(num(4.1162e6), "4.1162e6");
    assert_eq!(num(1.0 / 3.0), "0.33333");
    assert_eq!(num(-2.5e-5), "-2.5000e-5");
    assert_eq!(num(f64::NAN), "NaN");
}

#[test]
fn tables_align() {
    let t = text_table(
        &["a".to_owned(), "bb".to_owned()],
        &[vec!["xyz".to_owned(), "1".to_owned()]],
    );
    assert_eq!(t, "a    bb\n---  --\nxyz   1\n");
    let m = markdown_table(&["a".to_owned()], &[vec!["x|y".to_owned()]]);
    assert_eq!(m, "| a |\n| --- |\n| x\\|y |\n");
}
