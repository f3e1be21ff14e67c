//! Rendering the general figure model, and its errors.

use super::tick_label;
use crate::{Curve, Figure, LegendPosition, Panel, PlotError, Rgb};

fn ramp() -> Vec<(f64, f64)> {
    (0..100)
        .map(|k| (f64::from(k) * 0.1, f64::from(k) * 0.01))
        .collect()
}

fn panel() -> Panel {
    Panel::new(
        "(a) Link 1",
        "t (s)",
        "q (rad)",
        vec![
            Curve::new("first", Rgb::SMC, ramp()),
            Curve::new("second", Rgb::PROPOSED, ramp()).dashed(),
        ],
    )
}

#[test]
fn a_figure_renders_titles_axis_labels_legend_and_colours() {
    let figure = Figure::new("The title", vec![vec![panel(), panel()], vec![panel()]]);
    let svg = figure.to_svg().unwrap();
    assert!(svg.starts_with("<svg"));
    for text in [
        "The title",
        "(a) Link 1",
        "t (s)",
        "q (rad)",
        "first",
        "second",
    ] {
        assert!(svg.contains(text), "missing {text}");
    }
    // plotters writes colours as #RRGGBB.
    assert!(svg.contains("#1F77B4"), "SMC blue");
    assert!(svg.contains("#D62728"), "proposed red");
}

#[test]
fn a_hidden_legend_draws_no_label() {
    let figure = Figure::new("", vec![vec![panel().with_legend(LegendPosition::Hidden)]]);
    let svg = figure.to_svg().unwrap();
    assert!(!svg.contains(">first<"));
}

#[test]
fn empty_figures_and_panels_are_errors() {
    assert!(matches!(
        Figure::new("none", vec![]).to_svg(),
        Err(PlotError::EmptyFigure { .. })
    ));
    let empty = Panel::new(
        "empty",
        "t (s)",
        "y",
        vec![Curve::new("c", Rgb::SMC, vec![])],
    );
    assert!(matches!(
        Figure::new("", vec![vec![empty]]).to_svg(),
        Err(PlotError::EmptyPanel { .. })
    ));
    let nan = Panel::new(
        "nan",
        "t",
        "y",
        vec![Curve::new("c", Rgb::SMC, vec![(0.0, f64::NAN)])],
    );
    assert!(matches!(
        Figure::new("", vec![vec![nan]]).to_svg(),
        Err(PlotError::EmptyPanel { .. })
    ));
    let outside = panel().with_x_range(50.0, 60.0);
    assert!(matches!(
        Figure::new("", vec![vec![outside]]).to_svg(),
        Err(PlotError::EmptyPanel { .. })
    ));
}

#[test]
fn bad_ranges_and_sizes_are_errors() {
    for (low, high) in [
        (1.0, 1.0),
        (2.0, 1.0),
        (f64::NAN, 1.0),
        (0.0, f64::INFINITY),
    ] {
        let figure = Figure::new("", vec![vec![panel().with_y_range(low, high)]]);
        assert!(
            matches!(figure.to_svg(), Err(PlotError::InvalidRange { .. })),
            "[{low}, {high}]"
        );
    }
    let figure = Figure::new("", vec![vec![panel()]]).with_size(0, 100);
    assert!(matches!(
        figure.to_svg(),
        Err(PlotError::InvalidSize { .. })
    ));
}

#[test]
fn a_flat_curve_gets_a_non_empty_y_range() {
    let flat = Panel::new(
        "flat",
        "t",
        "y",
        vec![Curve::new("c", Rgb::SMC, vec![(0.0, 2.0), (1.0, 2.0)])],
    );
    assert!(Figure::new("", vec![vec![flat]]).to_svg().is_ok());
    let zero = Panel::new(
        "zero",
        "t",
        "y",
        vec![Curve::new("c", Rgb::SMC, vec![(0.0, 0.0), (1.0, 0.0)])],
    );
    assert!(Figure::new("", vec![vec![zero]]).to_svg().is_ok());
}

#[test]
fn rounding_noise_at_zero_is_labelled_zero() {
    assert_eq!(tick_label(super::snap(6.94e-18, 0.12)), "0");
    assert_eq!(tick_label(super::snap(0.02, 0.12)), "0.02");
}

#[test]
fn tick_labels_are_short() {
    assert_eq!(tick_label(0.0), "0");
    assert_eq!(tick_label(-0.0), "0");
    assert_eq!(tick_label(2.0), "2");
    assert_eq!(tick_label(0.25), "0.25");
    assert_eq!(tick_label(-1.5), "-1.5");
    assert_eq!(tick_label(12.3456), "12.35");
    assert_eq!(tick_label(0.0001), "1.00e-4");
    assert_eq!(tick_label(2.5e6), "2.50e6");
}
