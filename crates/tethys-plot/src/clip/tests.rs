//! Clipping and decimation: what is drawn stays inside the box, and decimation keeps extremes.

use super::{Bounds, clip_polyline, decimate_min_max};
use proptest::prelude::*;

const UNIT: Bounds = Bounds {
    x0: 0.0,
    x1: 1.0,
    y0: 0.0,
    y1: 1.0,
};

#[test]
fn a_line_inside_the_box_is_unchanged() {
    let line = vec![(0.1, 0.1), (0.5, 0.9), (0.9, 0.2)];
    assert_eq!(clip_polyline(&line, &UNIT), vec![line]);
}

#[test]
fn a_line_that_leaves_and_reenters_is_split_at_the_box_edge() {
    let line = vec![(0.1, 0.5), (0.3, 1.5), (0.5, 0.5)];
    let pieces = clip_polyline(&line, &UNIT);
    assert_eq!(pieces.len(), 2);
    assert_eq!(pieces[0], vec![(0.1, 0.5), (0.2, 1.0)]);
    assert_eq!(pieces[1].last(), Some(&(0.5, 0.5)));
    assert!((pieces[1][0].0 - 0.4).abs() < 1e-12 && pieces[1][0].1 == 1.0);
}

#[test]
fn a_non_finite_point_breaks_the_line() {
    let line = vec![
        (0.1, 0.1),
        (0.2, 0.2),
        (0.3, f64::NAN),
        (0.4, 0.4),
        (0.5, 0.5),
    ];
    let pieces = clip_polyline(&line, &UNIT);
    assert_eq!(
        pieces,
        vec![vec![(0.1, 0.1), (0.2, 0.2)], vec![(0.4, 0.4), (0.5, 0.5)]]
    );
}

#[test]
fn a_line_entirely_outside_gives_nothing() {
    assert!(clip_polyline(&[(2.0, 2.0), (3.0, 3.0)], &UNIT).is_empty());
}

#[test]
fn decimation_keeps_short_lines_and_the_envelope_of_long_ones() {
    let short = vec![(0.0, 1.0), (1.0, 2.0)];
    assert_eq!(decimate_min_max(short.clone(), 100), short);

    // A chattering signal: ±1 around a slow ramp, 10 000 points.
    let long: Vec<(f64, f64)> = (0..10_000)
        .map(|k| {
            let t = f64::from(k) * 1e-3;
            (t, t + if k % 2 == 0 { 1.0 } else { -1.0 })
        })
        .collect();
    let out = decimate_min_max(long.clone(), 400);
    assert!(out.len() <= 402, "{} points", out.len());
    assert_eq!(out.first(), long.first());
    assert_eq!(out.last(), long.last());
    let max_in = long.iter().map(|p| p.1).fold(f64::MIN, f64::max);
    let min_in = long.iter().map(|p| p.1).fold(f64::MAX, f64::min);
    let max_out = out.iter().map(|p| p.1).fold(f64::MIN, f64::max);
    let min_out = out.iter().map(|p| p.1).fold(f64::MAX, f64::min);
    assert_eq!((min_out, max_out), (min_in, max_in));
    assert!(out.windows(2).all(|w| w[0].0 <= w[1].0), "order kept");
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(128))]

    /// Every clipped point lies in the box (up to rounding of the intersection).
    #[test]
    fn clipped_points_lie_in_the_box(
        points in prop::collection::vec((-2.0..3.0_f64, -2.0..3.0_f64), 0..40)
    ) {
        for piece in clip_polyline(&points, &UNIT) {
            prop_assert!(!piece.is_empty());
            for (x, y) in piece {
                prop_assert!((-1e-12..=1.0 + 1e-12).contains(&x), "x = {x}");
                prop_assert!((-1e-12..=1.0 + 1e-12).contains(&y), "y = {y}");
            }
        }
    }

    /// A polyline inside the box is returned whole.
    #[test]
    fn lines_inside_are_kept_whole(
        points in prop::collection::vec((0.0..1.0_f64, 0.0..1.0_f64), 1..40)
    ) {
        prop_assert_eq!(clip_polyline(&points, &UNIT), vec![points]);
    }
}
