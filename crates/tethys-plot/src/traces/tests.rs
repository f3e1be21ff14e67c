//! Figures from traces: panels per joint, zoom rows, colours, and the errors.

use crate::{
    FigureKind, FigureOptions, PlotError, Rgb, Run, Zoom, disturbance_figure, error_figure, figure,
    gains_figure, torque_figure, tracking_figure,
};
use tethys_controllers::{NamedStates, Telemetry};
use tethys_core::{JointState, Reference, Vector};
use tethys_sim::Sample;

/// A synthetic 2-joint trace over [0, 5) s at Ts = 0.01 s; `adaptive` adds Δ̂, α and β.
fn trace(offset: f64, adaptive: bool) -> Vec<Sample<2>> {
    (0..500_u32)
        .map(|k| {
            let t = f64::from(k) * 0.01;
            let qd = Vector::<2>::from_element(t.sin());
            let q = qd + Vector::<2>::new(offset * (-t).exp(), -offset * (-t).exp());
            let tau = Vector::<2>::new(t.cos() + offset, if k % 2 == 0 { 1.0 } else { -1.0 });
            let dtrue = Vector::<2>::from_element(0.5 + 1.5 * t.sin());
            Sample {
                k: u64::from(k),
                t,
                state: JointState {
                    q,
                    qd: Vector::zeros(),
                },
                measured: JointState {
                    q,
                    qd: Vector::zeros(),
                },
                reference: Reference::new(qd, Vector::zeros(), Vector::zeros()),
                tau,
                telemetry: Telemetry {
                    states: if adaptive {
                        let gain = Vector::from_element(0.5 * t);
                        NamedStates::new(&["alpha", "beta"], [gain, gain])
                    } else {
                        NamedStates::none()
                    },
                    ..Telemetry::default()
                },
                dhat: adaptive.then(|| dtrue * 0.99),
                dtrue,
                tau_ext: Vector::zeros(),
            }
        })
        .collect()
}

fn svg_of(figure: Result<crate::Figure, PlotError>) -> String {
    figure.unwrap().to_svg().unwrap()
}

#[test]
fn every_builder_draws_one_panel_per_joint_and_a_zoom_row() {
    let smc = trace(0.3, false);
    let proposed = trace(0.1, true);
    let runs = [Run::new("smc", &smc), Run::new("cnft-asta", &proposed)];
    for kind in FigureKind::ALL {
        let fig = figure(kind, &runs, &FigureOptions::paper(kind)).unwrap();
        let expected_rows = if kind.default_zoom() == Zoom::None {
            1
        } else {
            2
        };
        assert_eq!(fig.rows.len(), expected_rows, "{kind:?}");
        assert!(fig.rows.iter().all(|row| row.len() == 2), "{kind:?}");
        let svg = fig.to_svg().unwrap();
        assert!(svg.contains(kind.default_title()), "{kind:?}");
        assert!(svg.contains("t (s)"), "{kind:?}");
    }
}

#[test]
fn the_tracking_figure_draws_the_reference_and_every_run_in_its_colour() {
    let smc = trace(0.3, false);
    let proposed = trace(0.1, true);
    // The proposed controller comes first here, and keeps its red.
    let runs = [Run::new("cnft-asta", &proposed), Run::new("smc", &smc)];
    let svg = svg_of(tracking_figure(&runs, &FigureOptions::new("T")));
    for text in [
        "q_d (reference)",
        "cnft-asta",
        "smc",
        "q (rad)",
        "(a) Link 1",
        "(b) Link 2",
    ] {
        assert!(svg.contains(text), "missing {text}");
    }
    assert!(svg.contains("#D62728") && svg.contains("#1F77B4"));
    let custom = [Run::new("mine", &smc).with_color(Rgb(1, 2, 3))];
    assert!(svg_of(torque_figure(&custom, &FigureOptions::new("T"))).contains("#010203"));
}

#[test]
fn the_zoom_row_is_labelled_with_its_window() {
    let proposed = trace(0.1, true);
    let runs = [Run::new("cnft-asta", &proposed)];
    let options = FigureOptions::new("E").with_zoom(Zoom::After(2.0));
    let fig = error_figure(&runs, &options).unwrap();
    assert_eq!(fig.rows[1][0].x_range, Some((2.0, 4.99)));
    assert!(fig.to_svg().unwrap().contains("t ∈ [2, 4.99] s"));
    let middle =
        torque_figure(&runs, &FigureOptions::new("U").with_zoom(Zoom::Middle(0.5))).unwrap();
    let (a, b) = middle.rows[1][0].x_range.unwrap();
    assert!(
        (a - 2.245).abs() < 1e-12 && (b - 2.745).abs() < 1e-12,
        "[{a}, {b}]"
    );
}

#[test]
fn the_disturbance_figure_shows_estimate_truth_and_their_difference() {
    let smc = trace(0.3, false);
    let proposed = trace(0.1, true);
    let runs = [Run::new("smc", &smc), Run::new("cnft-asta", &proposed)];
    let fig = disturbance_figure(&runs, &FigureOptions::paper(FigureKind::Disturbance)).unwrap();
    // Only the run with an estimate: truth and estimate per joint.
    assert_eq!(fig.rows[0][0].curves.len(), 2);
    let svg = fig.to_svg().unwrap();
    for text in ["Δ (true)", "cnft-asta Δ̂ (estimate)", "Δ̂ − Δ (rad/s²)"] {
        assert!(svg.contains(text), "missing {text}");
    }
}

#[test]
fn the_gains_figure_has_alpha_and_beta_panels() {
    let proposed = trace(0.1, true);
    let runs = [Run::new("cnft-asta", &proposed)];
    let fig = gains_figure(&runs, &FigureOptions::new("G")).unwrap();
    assert_eq!(fig.rows.len(), 1);
    assert_eq!(fig.rows[0][0].title, "(a) α");
    assert_eq!(fig.rows[0][1].title, "(b) β");
    let svg = fig.to_svg().unwrap();
    assert!(svg.contains("cnft-asta α1") && svg.contains("cnft-asta β2"));

    let zoomed = FigureOptions::new("G").with_zoom(Zoom::Middle(1.0));
    let fig = gains_figure(&runs, &zoomed).unwrap();
    assert_eq!(fig.rows.len(), 2);
    assert_eq!(fig.rows[1][0].title, "(c) α, t ∈ [1.995, 2.995] s");
}

/// Another controller's named states get a panel each, by name, in the order first named.
#[test]
fn the_gains_figure_has_a_panel_per_named_state() {
    let mut custom = trace(0.1, false);
    for s in &mut custom {
        let v = Vector::from_element(s.t);
        s.telemetry.states = NamedStates::new(&["integral", "gamma", "beta"], [v, -v, v]);
    }
    let proposed = trace(0.1, true);
    let runs = [
        Run::new("custom", &custom),
        Run::new("cnft-asta", &proposed),
    ];
    let zoomed = FigureOptions::new("G").with_zoom(Zoom::Middle(1.0));
    let fig = gains_figure(&runs, &zoomed).unwrap();
    let titles: Vec<&str> = fig
        .rows
        .iter()
        .flatten()
        .map(|p| p.title.as_str())
        .collect();
    assert_eq!(titles[..4], ["(a) integral", "(b) gamma", "(c) β", "(d) α"]);
    assert_eq!(titles[4], "(e) integral, t ∈ [1.995, 2.995] s");
    let svg = fig.to_svg().unwrap();
    assert!(svg.contains("custom integral1") && svg.contains("cnft-asta α2"));
}

#[test]
fn missing_data_is_a_typed_error() {
    let smc = trace(0.3, false);
    let options = FigureOptions::new("x");
    assert!(matches!(
        tracking_figure::<2>(&[], &options),
        Err(PlotError::NoRuns)
    ));
    assert!(matches!(
        error_figure::<2>(&[Run::new("empty", &[])], &options),
        Err(PlotError::EmptyTrace { label }) if label == "empty"
    ));
    let runs = [Run::new("smc", &smc)];
    assert!(matches!(
        disturbance_figure(&runs, &options),
        Err(PlotError::MissingQuantity { .. })
    ));
    assert!(matches!(
        gains_figure(&runs, &options),
        Err(PlotError::MissingQuantity { .. })
    ));
}

#[test]
fn a_zoom_outside_the_data_or_backwards_is_an_invalid_range() {
    let smc = trace(0.3, false);
    let runs = [Run::new("smc", &smc)];
    for zoom in [
        Zoom::Window {
            start: 10.0,
            end: 12.0,
        },
        Zoom::Window {
            start: 2.0,
            end: 1.0,
        },
        Zoom::After(f64::NAN),
        Zoom::Middle(-1.0),
    ] {
        let options = FigureOptions::new("x").with_zoom(zoom);
        assert!(
            matches!(
                tracking_figure(&runs, &options),
                Err(PlotError::InvalidRange { .. })
            ),
            "{zoom:?}"
        );
    }
}

#[test]
fn a_long_trace_is_decimated() {
    // 20 000 samples of ±1 chattering are decimated (the envelope is kept, see the clip tests).
    let long: Vec<Sample<2>> = (0..40)
        .flat_map(|_| trace(0.0, false))
        .enumerate()
        .map(|(k, mut s)| {
            s.k = k as u64;
            s.t = k as f64 * 1e-3;
            s
        })
        .collect();
    let fig = torque_figure(&[Run::new("smc", &long)], &FigureOptions::new("U")).unwrap();
    let decimated = fig.to_svg().unwrap();
    let mut full = fig.clone();
    full.max_points_per_curve = usize::MAX;
    let full = full.to_svg().unwrap();
    assert!(
        decimated.len() * 2 < full.len(),
        "{} vs {} bytes",
        decimated.len(),
        full.len()
    );
}

/// A 6-joint version of [`trace`]: joint `i` of every vector is joint `i mod 2` of the 2-joint
/// trace.
fn trace6(offset: f64, adaptive: bool) -> Vec<Sample<6>> {
    let widen = |v: Vector<2>| Vector::<6>::from_fn(|i, _| v[i % 2]);
    trace(offset, adaptive)
        .into_iter()
        .map(|s| Sample {
            k: s.k,
            t: s.t,
            state: JointState {
                q: widen(s.state.q),
                qd: widen(s.state.qd),
            },
            measured: JointState {
                q: widen(s.measured.q),
                qd: widen(s.measured.qd),
            },
            reference: Reference::new(
                widen(s.reference.q),
                widen(s.reference.qd),
                widen(s.reference.qdd),
            ),
            tau: widen(s.tau),
            telemetry: Telemetry {
                states: s.telemetry.states.map(|v| widen(*v)),
                ..Telemetry::default()
            },
            dhat: s.dhat.map(widen),
            dtrue: widen(s.dtrue),
            tau_ext: Vector::zeros(),
        })
        .collect()
}

#[test]
fn six_joints_are_drawn_as_a_grid_of_rows_of_three() {
    let smc = trace6(0.3, false);
    let proposed = trace6(0.1, true);
    let runs = [Run::new("smc", &smc), Run::new("cnft-asta", &proposed)];
    for kind in [
        FigureKind::Tracking,
        FigureKind::Torque,
        FigureKind::Error,
        FigureKind::Disturbance,
    ] {
        let options = FigureOptions::paper(kind);
        let fig = figure(kind, &runs, &options).unwrap();
        let zoom_rows = if kind.default_zoom() == Zoom::None {
            0
        } else {
            2
        };
        assert_eq!(fig.rows.len(), 2 + zoom_rows, "{kind:?}");
        assert!(fig.rows.iter().all(|row| row.len() == 3), "{kind:?}");
        // Every row keeps the height of a row of the 2-joint figure.
        assert_eq!(
            fig.height,
            options.row_height * u32::try_from(fig.rows.len()).unwrap() + 40
        );
        let svg = fig.to_svg().unwrap();
        for link in 1..=6 {
            assert!(
                svg.contains(&format!("Link {link}")),
                "{kind:?}: link {link}"
            );
        }
    }
}

#[test]
fn joint_panels_wrap_into_readable_rows() {
    let columns: Vec<usize> = (1..=7).map(crate::traces::joint_columns).collect();
    assert_eq!(columns, [1, 2, 3, 2, 3, 3, 4]);
}

#[test]
fn a_chattering_dashed_curve_is_drawn_solid_to_keep_the_svg_small() {
    let mut noisy = trace(0.1, true);
    for (k, s) in noisy.iter_mut().enumerate() {
        let sign = if k % 2 == 0 { 1.0 } else { -1.0 };
        s.dtrue = Vector::<2>::from_element(sign * 5.0);
    }
    let runs = [Run::new("cnft-asta", &noisy)];
    let options = FigureOptions::paper(FigureKind::Disturbance).with_zoom(Zoom::None);
    let svg = svg_of(disturbance_figure(&runs, &options));
    // Dashed, the 500 jumps across the panel would take tens of thousands of dashes, one
    // polyline each.
    let polylines = svg.matches("<polyline").count();
    assert!(polylines < 100, "{polylines} polylines");
    // A smooth dashed curve stays dashed: many short polylines.
    let smooth = trace(0.1, true);
    let runs = [Run::new("cnft-asta", &smooth)];
    let svg = svg_of(disturbance_figure(&runs, &options));
    assert!(svg.matches("<polyline").count() > 100);
}
