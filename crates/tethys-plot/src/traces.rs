//! Figures built from closed-loop traces: labelled runs of [`Sample`]s in, a [`Figure`] out.
//!
//! Each builder makes one panel per joint (for the gains: one for `α`, one for `β`) and, when
//! the options ask for a zoom, a second row showing the same quantity up close, where the
//! paper's point is only visible there: the reaching phase of the tracking, a short window of
//! the torques (chattering), the tracking errors after the transient and the observer's error.

use crate::error::PlotError;
use crate::figure::{Curve, Figure, LegendPosition, Panel};
use crate::style::{Rgb, controller_color};
use tethys_core::Vector;
use tethys_sim::{Sample, state_names};

/// A labelled trace: the samples of one run, in order of time.
#[derive(Clone, Copy, Debug)]
pub struct Run<'a, const N: usize> {
    /// The legend name (for the paper's controllers, their scenario names or the paper's).
    pub label: &'a str,
    /// The samples.
    pub samples: &'a [Sample<N>],
    /// A colour; `None`: [`controller_color`] of the label and the run's position.
    pub color: Option<Rgb>,
}

impl<'a, const N: usize> Run<'a, N> {
    /// A run with the default colour of its label.
    #[must_use]
    pub fn new(label: &'a str, samples: &'a [Sample<N>]) -> Self {
        Self {
            label,
            samples,
            color: None,
        }
    }

    /// The same run drawn in `color`.
    #[must_use]
    pub fn with_color(mut self, color: Rgb) -> Self {
        self.color = Some(color);
        self
    }

    fn color_at(&self, index: usize) -> Rgb {
        self.color
            .unwrap_or_else(|| controller_color(self.label, index))
    }
}

/// Which part of the time axis a zoomed row shows. The window is clamped to the data.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Zoom {
    /// No zoomed row.
    None,
    /// `[start, end]`, s.
    Window {
        /// Start, s.
        start: f64,
        /// End, s.
        end: f64,
    },
    /// From `start` to the end of the data, s (for example the steady state after 2 s).
    After(f64),
    /// A window of this width, s, centred in the middle of the data.
    Middle(f64),
}

/// The five figures of the paper (Figures 3–7).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum FigureKind {
    /// Figure 3: `q` against `q_d`, per joint.
    Tracking,
    /// Figure 4: the control torques `τ`, per joint.
    Torque,
    /// Figure 5: the tracking errors `e = q − q_d`, per joint.
    Error,
    /// Figure 6: the disturbance estimate `Δ̂` against the true lumped disturbance `Δ`.
    Disturbance,
    /// Figure 7: the adaptive gains `α` and `β`.
    Gains,
}

impl FigureKind {
    /// All five, in the paper's order.
    pub const ALL: [Self; 5] = [
        Self::Tracking,
        Self::Torque,
        Self::Error,
        Self::Disturbance,
        Self::Gains,
    ];

    /// The zoomed row that makes the paper's point visible: the first 3 s of tracking (the
    /// reaching speed), a 0.5 s window of torque in the middle of the run (chattering), the
    /// errors from 2 s on (steady state), the observer's error from 2 s on, and a 1 s window of
    /// the gains in the middle of the run (where an adaptation that hovers around `α_m` shows).
    #[must_use]
    pub const fn default_zoom(self) -> Zoom {
        match self {
            Self::Tracking => Zoom::Window {
                start: 0.0,
                end: 3.0,
            },
            Self::Torque => Zoom::Middle(0.5),
            Self::Error | Self::Disturbance => Zoom::After(2.0),
            Self::Gains => Zoom::Middle(1.0),
        }
    }

    /// The paper's caption.
    #[must_use]
    pub const fn default_title(self) -> &'static str {
        match self {
            Self::Tracking => "Position tracking performance with disturbances",
            Self::Torque => "Control inputs with disturbances",
            Self::Error => "Tracking errors with disturbances",
            Self::Disturbance => "Disturbance estimations",
            Self::Gains => "Adaptation gains with disturbances",
        }
    }

    /// A short file-name stem: `tracking`, `control`, `errors`, `disturbance`, `gains`.
    #[must_use]
    pub const fn stem(self) -> &'static str {
        match self {
            Self::Tracking => "tracking",
            Self::Torque => "control",
            Self::Error => "errors",
            Self::Disturbance => "disturbance",
            Self::Gains => "gains",
        }
    }
}

/// The title and zoom of a figure built from traces.
#[derive(Clone, Debug, PartialEq)]
pub struct FigureOptions {
    /// The title above the panels.
    pub title: String,
    /// The zoomed second row.
    pub zoom: Zoom,
    /// The width, px.
    pub width: u32,
    /// The height of one row, px.
    pub row_height: u32,
}

impl FigureOptions {
    /// Options with a title, no zoom and the default size.
    #[must_use]
    pub fn new(title: impl Into<String>) -> Self {
        Self {
            title: title.into(),
            zoom: Zoom::None,
            width: Figure::DEFAULT_WIDTH,
            row_height: Figure::DEFAULT_ROW_HEIGHT,
        }
    }

    /// The paper's caption and the default zoom of `kind`.
    #[must_use]
    pub fn paper(kind: FigureKind) -> Self {
        Self::new(kind.default_title()).with_zoom(kind.default_zoom())
    }

    /// The same options with the zoom `zoom`.
    #[must_use]
    pub fn with_zoom(mut self, zoom: Zoom) -> Self {
        self.zoom = zoom;
        self
    }
}

/// The figure of `kind` for `runs`.
///
/// # Errors
///
/// Those of the builder of `kind` ([`tracking_figure`], [`torque_figure`], [`error_figure`],
/// [`disturbance_figure`], [`gains_figure`]).
pub fn figure<const N: usize>(
    kind: FigureKind,
    runs: &[Run<'_, N>],
    options: &FigureOptions,
) -> Result<Figure, PlotError> {
    match kind {
        FigureKind::Tracking => tracking_figure(runs, options),
        FigureKind::Torque => torque_figure(runs, options),
        FigureKind::Error => error_figure(runs, options),
        FigureKind::Disturbance => disturbance_figure(runs, options),
        FigureKind::Gains => gains_figure(runs, options),
    }
}

/// Figure 3: `q_i` of every run against the reference `q_d,i` (of the first run, dashed black,
/// drawn on top),
/// one panel per joint; the zoom row shows the same in the zoom window.
///
/// # Errors
///
/// [`PlotError::NoRuns`], [`PlotError::EmptyTrace`], [`PlotError::InvalidRange`] for a bad zoom
/// window.
pub fn tracking_figure<const N: usize>(
    runs: &[Run<'_, N>],
    options: &FigureOptions,
) -> Result<Figure, PlotError> {
    check_runs(runs)?;
    let reference = runs.first().map(|r| r.samples).unwrap_or(&[]);
    // The reference is drawn last, on top of the runs, so that it stays visible.
    let curves = |i: usize| {
        let mut curves = run_curves(runs, |s| Some(s.state.q), i, "");
        curves.push(
            Curve::new(
                "q_d (reference)",
                Rgb::BLACK,
                series(reference, |s| s.reference.q, i),
            )
            .dashed(),
        );
        curves
    };
    per_joint_figure(runs, options, "q (rad)", curves, LegendPosition::LowerLeft)
}

/// Figure 4: the torque `τ_i` of every run, one panel per joint; the zoom row (by default a
/// 0.5 s window) shows the chattering.
///
/// # Errors
///
/// As [`tracking_figure`].
pub fn torque_figure<const N: usize>(
    runs: &[Run<'_, N>],
    options: &FigureOptions,
) -> Result<Figure, PlotError> {
    check_runs(runs)?;
    let curves = |i: usize| run_curves(runs, |s| Some(s.tau), i, "");
    per_joint_figure(runs, options, "τ (N·m)", curves, LegendPosition::UpperRight)
}

/// Figure 5: the tracking error `e_i = q_i − q_d,i` of every run, one panel per joint; the zoom
/// row (by default `t ≥ 2 s`) scales the y axis to the steady state.
///
/// # Errors
///
/// As [`tracking_figure`].
pub fn error_figure<const N: usize>(
    runs: &[Run<'_, N>],
    options: &FigureOptions,
) -> Result<Figure, PlotError> {
    check_runs(runs)?;
    let curves = |i: usize| run_curves(runs, |s| Some(s.state.q - s.reference.q), i, "");
    per_joint_figure(
        runs,
        options,
        "e = q − q_d (rad)",
        curves,
        LegendPosition::UpperRight,
    )
}

/// Figure 6: the disturbance estimate `Δ̂_i` of every run that has one, against its true lumped
/// disturbance `Δ_i` (dashed), one panel per joint; the zoom row shows the estimation error
/// `Δ̂_i − Δ_i` in the zoom window. Runs without `Δ̂` are left out.
///
/// # Errors
///
/// As [`tracking_figure`], and [`PlotError::MissingQuantity`] if no run has a `Δ̂`.
pub fn disturbance_figure<const N: usize>(
    runs: &[Run<'_, N>],
    options: &FigureOptions,
) -> Result<Figure, PlotError> {
    check_runs(runs)?;
    let with_dhat: Vec<(usize, &Run<'_, N>)> = runs
        .iter()
        .enumerate()
        .filter(|(_, r)| r.samples.iter().any(|s| s.dhat.is_some()))
        .collect();
    if with_dhat.is_empty() {
        return Err(PlotError::MissingQuantity {
            quantity: "a disturbance estimate Δ̂",
        });
    }
    let single = with_dhat.len() == 1;
    let main = |i: usize| {
        let mut curves = Vec::new();
        for (index, run) in &with_dhat {
            let color = run.color_at(*index);
            let (true_label, true_color) = if single {
                ("Δ (true)".to_owned(), Rgb::BLACK)
            } else {
                (format!("{} Δ (true)", run.label), color)
            };
            curves.push(
                Curve::new(true_label, true_color, series(run.samples, |s| s.dtrue, i)).dashed(),
            );
            curves.push(Curve::new(
                format!("{} Δ̂ (estimate)", run.label),
                color,
                optional_series(run.samples, |s| s.dhat, i),
            ));
        }
        curves
    };
    let zoomed = |i: usize| {
        with_dhat
            .iter()
            .map(|(index, run)| {
                Curve::new(
                    format!("{} Δ̂ − Δ", run.label),
                    run.color_at(*index),
                    optional_series(run.samples, |s| s.dhat.map(|d| d - s.dtrue), i),
                )
            })
            .collect()
    };
    let runs_with: Vec<Run<'_, N>> = with_dhat.iter().map(|(_, r)| **r).collect();
    let mut figure = joint_rows::<N>(options, "Δ (rad/s²)", main, LegendPosition::UpperRight);
    if let Some((start, end)) = zoom_window(&runs_with, options.zoom)? {
        figure.rows.extend(wrap_joints(
            (0..N)
                .map(|i| {
                    Panel::new(
                        format!(
                            "({}) Link {}: Δ̂ − Δ, t ∈ [{}, {}] s",
                            letter(N + i),
                            i + 1,
                            window_label(start),
                            window_label(end)
                        ),
                        "t (s)",
                        "estimation error Δ̂ − Δ (rad/s²)",
                        zoomed(i),
                    )
                    .with_x_range(start, end)
                })
                .collect(),
        ));
    }
    Ok(resized(figure, options))
}

/// How a controller's named state is shown: CNFT-ASTA's `alpha` and `beta` as the paper's `α`
/// and `β` (adaptive gains), any other by its name. Returns the symbol and the axis label.
fn state_label(name: &str) -> (&str, String) {
    match name {
        "alpha" => ("α", "α (adaptive gain)".to_owned()),
        "beta" => ("β", "β (adaptive gain)".to_owned()),
        other => (other, other.to_owned()),
    }
}

/// Figure 7: the controllers' named internal states (for CNFT-ASTA its adaptive gains, `α` in
/// the first panel and `β` in the second) of every run that has any, one panel per state name
/// in the order the runs name them, one solid (joint 1) or dashed (joint 2, …) line per joint.
/// The zoom row, if any, shows them all in the zoom window.
///
/// # Errors
///
/// As [`tracking_figure`], and [`PlotError::MissingQuantity`] if no run has a named state.
pub fn gains_figure<const N: usize>(
    runs: &[Run<'_, N>],
    options: &FigureOptions,
) -> Result<Figure, PlotError> {
    check_runs(runs)?;
    let with_gains: Vec<(usize, &Run<'_, N>)> = runs
        .iter()
        .enumerate()
        .filter(|(_, r)| !state_names(r.samples).is_empty())
        .collect();
    let mut names: Vec<&'static str> = Vec::new();
    for (_, run) in &with_gains {
        for name in state_names(run.samples) {
            if !names.contains(name) {
                names.push(name);
            }
        }
    }
    if names.is_empty() {
        return Err(PlotError::MissingQuantity {
            quantity: "adaptive gains α, β",
        });
    }
    let state_curves = |state: &str| {
        let (symbol, _) = state_label(state);
        let mut curves = Vec::new();
        for (index, run) in &with_gains {
            for i in 0..N {
                let label = if N == 1 {
                    format!("{} {symbol}", run.label)
                } else {
                    format!("{} {symbol}{}", run.label, i + 1)
                };
                let curve = Curve::new(
                    label,
                    run.color_at(*index),
                    optional_series(run.samples, |s| s.telemetry.states.get(state), i),
                );
                curves.push(if i == 0 { curve } else { curve.dashed() });
            }
        }
        curves
    };
    let panels = |row: usize, range: Option<(f64, f64)>| -> Vec<Panel> {
        names
            .iter()
            .enumerate()
            .map(|(j, state)| {
                let (symbol, axis) = state_label(state);
                let letter = letter(row * names.len() + j);
                let title = match range {
                    None => format!("({letter}) {symbol}"),
                    Some((a, b)) => format!(
                        "({letter}) {symbol}, t ∈ [{}, {}] s",
                        window_label(a),
                        window_label(b)
                    ),
                };
                let legend = if range.is_some() {
                    LegendPosition::Hidden
                } else {
                    LegendPosition::LowerRight
                };
                let panel =
                    Panel::new(title, "t (s)", axis, state_curves(state)).with_legend(legend);
                match range {
                    Some((a, b)) => panel.with_x_range(a, b),
                    None => panel,
                }
            })
            .collect()
    };
    let runs_with: Vec<Run<'_, N>> = with_gains.iter().map(|(_, r)| **r).collect();
    let mut rows = vec![panels(0, None)];
    if let Some(range) = zoom_window(&runs_with, options.zoom)? {
        rows.push(panels(1, Some(range)));
    }
    Ok(resized(Figure::new(options.title.clone(), rows), options))
}

fn check_runs<const N: usize>(runs: &[Run<'_, N>]) -> Result<(), PlotError> {
    if runs.is_empty() {
        return Err(PlotError::NoRuns);
    }
    for run in runs {
        if run.samples.is_empty() {
            return Err(PlotError::EmptyTrace {
                label: run.label.to_owned(),
            });
        }
    }
    Ok(())
}

/// One row with a panel per joint, then the same curves in the zoom window.
fn per_joint_figure<const N: usize>(
    runs: &[Run<'_, N>],
    options: &FigureOptions,
    y_label: &str,
    curves: impl Fn(usize) -> Vec<Curve>,
    legend: LegendPosition,
) -> Result<Figure, PlotError> {
    let mut figure = joint_rows::<N>(options, y_label, &curves, legend);
    if let Some((start, end)) = zoom_window(runs, options.zoom)? {
        figure.rows.extend(wrap_joints(
            (0..N)
                .map(|i| {
                    Panel::new(
                        format!(
                            "({}) Link {}, t ∈ [{}, {}] s",
                            letter(N + i),
                            i + 1,
                            window_label(start),
                            window_label(end)
                        ),
                        "t (s)",
                        y_label,
                        curves(i),
                    )
                    .with_x_range(start, end)
                    .with_legend(LegendPosition::Hidden)
                })
                .collect(),
        ));
    }
    Ok(resized(figure, options))
}

fn joint_rows<const N: usize>(
    options: &FigureOptions,
    y_label: &str,
    curves: impl Fn(usize) -> Vec<Curve>,
    legend: LegendPosition,
) -> Figure {
    let row = (0..N)
        .map(|i| {
            Panel::new(
                format!("({}) Link {}", letter(i), i + 1),
                "t (s)",
                y_label,
                curves(i),
            )
            .with_legend(legend)
        })
        .collect();
    Figure::new(options.title.clone(), wrap_joints(row))
}

/// Panels per row for `n` joint panels: all in one row up to 3 joints, else a grid of rows of
/// at most 3 (4 for 7 joints), so that each panel keeps a readable width.
pub(crate) fn joint_columns(n: usize) -> usize {
    match n {
        0..=3 => n.max(1),
        4 => 2,
        5 | 6 => 3,
        _ => 4,
    }
}

/// One panel per joint, wrapped into rows of [`joint_columns`].
fn wrap_joints(panels: Vec<Panel>) -> Vec<Vec<Panel>> {
    let columns = joint_columns(panels.len());
    let mut rows = Vec::new();
    let mut row = Vec::with_capacity(columns);
    for p in panels {
        row.push(p);
        if row.len() == columns {
            rows.push(core::mem::take(&mut row));
        }
    }
    if !row.is_empty() {
        rows.push(row);
    }
    rows
}

fn resized(mut figure: Figure, options: &FigureOptions) -> Figure {
    let rows = u32::try_from(figure.rows.len()).unwrap_or(u32::MAX).max(1);
    figure.width = options.width;
    figure.height = options.row_height.saturating_mul(rows).saturating_add(40);
    figure
}

/// The zoom window in seconds, clamped to the time span of the runs; `None` for no zoom.
fn zoom_window<const N: usize>(
    runs: &[Run<'_, N>],
    zoom: Zoom,
) -> Result<Option<(f64, f64)>, PlotError> {
    let t_min = runs
        .iter()
        .filter_map(|r| r.samples.first())
        .map(|s| s.t)
        .fold(f64::INFINITY, f64::min);
    let t_max = runs
        .iter()
        .filter_map(|r| r.samples.last())
        .map(|s| s.t)
        .fold(f64::NEG_INFINITY, f64::max);
    let (start, end) = match zoom {
        Zoom::None => return Ok(None),
        Zoom::Window { start, end } => (start, end),
        Zoom::After(start) => (start, t_max),
        Zoom::Middle(width) => {
            let mid = 0.5 * (t_min + t_max);
            (mid - 0.5 * width, mid + 0.5 * width)
        }
    };
    if !(start.is_finite() && end.is_finite() && start < end) {
        return Err(PlotError::InvalidRange {
            what: "time window",
            low: start,
            high: end,
        });
    }
    let (start, end) = (start.max(t_min), end.min(t_max));
    if start < end {
        Ok(Some((start, end)))
    } else {
        Err(PlotError::InvalidRange {
            what: "time window (outside the data)",
            low: start,
            high: end,
        })
    }
}

/// `(t, value_i)` of every sample.
fn series<const N: usize>(
    samples: &[Sample<N>],
    value: impl Fn(&Sample<N>) -> Vector<N>,
    i: usize,
) -> Vec<(f64, f64)> {
    samples
        .iter()
        .map(|s| (s.t, value(s).get(i).copied().unwrap_or(f64::NAN)))
        .collect()
}

/// `(t, value_i)` of the samples that have the value; a missing one breaks the line.
fn optional_series<const N: usize>(
    samples: &[Sample<N>],
    value: impl Fn(&Sample<N>) -> Option<Vector<N>>,
    i: usize,
) -> Vec<(f64, f64)> {
    samples
        .iter()
        .map(|s| {
            (
                s.t,
                value(s).and_then(|v| v.get(i).copied()).unwrap_or(f64::NAN),
            )
        })
        .collect()
}

fn run_curves<const N: usize>(
    runs: &[Run<'_, N>],
    value: impl Fn(&Sample<N>) -> Option<Vector<N>>,
    i: usize,
    suffix: &str,
) -> Vec<Curve> {
    runs.iter()
        .enumerate()
        .map(|(index, run)| {
            Curve::new(
                format!("{}{suffix}", run.label),
                run.color_at(index),
                optional_series(run.samples, &value, i),
            )
        })
        .collect()
}

/// A time for a caption: at most 3 decimals, trailing zeros dropped.
fn window_label(t: f64) -> String {
    let s = format!("{t:.3}");
    let s = s.trim_end_matches('0').trim_end_matches('.');
    if s == "-0" {
        "0".to_owned()
    } else {
        s.to_owned()
    }
}

/// `a`, `b`, … for panel captions.
fn letter(i: usize) -> char {
    u8::try_from(i % 26).map_or('?', |i| char::from(b'a' + i))
}

#[cfg(test)]
mod tests;
