//! The general figure model ([`Figure`], [`Panel`], [`Curve`]) and its SVG rendering with
//! plotters.
//!
//! A figure is a grid of rows of panels; each panel is a Cartesian chart with its own title,
//! axis labels (with units), optional fixed axis ranges and a legend of its labelled curves.
//! Everything outside a panel's ranges is clipped in data coordinates, and curves longer than
//! [`Figure::max_points_per_curve`] are decimated by min–max buckets, so that a zoomed row and
//! chattering stay faithful.

use crate::clip::{Bounds, clip_polyline, decimate_min_max};
use crate::error::PlotError;
use crate::style::{LineKind, Rgb};
use plotters::coord::Shift;
use plotters::prelude::*;

/// One line of a panel.
#[derive(Clone, Debug, PartialEq)]
pub struct Curve {
    /// The legend entry; `None` draws the curve without one.
    pub label: Option<String>,
    /// The colour.
    pub color: Rgb,
    /// Solid or dashed.
    pub line: LineKind,
    /// The stroke width, px.
    pub width: u32,
    /// The points `(x, y)`, in order. Non-finite points break the line.
    pub points: Vec<(f64, f64)>,
}

impl Curve {
    /// A solid, 2 px curve.
    #[must_use]
    pub fn new(label: impl Into<String>, color: Rgb, points: Vec<(f64, f64)>) -> Self {
        Self {
            label: Some(label.into()),
            color,
            line: LineKind::Solid,
            width: 2,
            points,
        }
    }

    /// The same curve, dashed.
    #[must_use]
    pub fn dashed(mut self) -> Self {
        self.line = LineKind::Dashed;
        self
    }

    /// The same curve with the stroke width `width` px.
    #[must_use]
    pub fn with_width(mut self, width: u32) -> Self {
        self.width = width;
        self
    }
}

/// Where a panel's legend sits.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum LegendPosition {
    /// Top right (default).
    #[default]
    UpperRight,
    /// Top left.
    UpperLeft,
    /// Bottom right.
    LowerRight,
    /// Bottom left.
    LowerLeft,
    /// No legend.
    Hidden,
}

/// One chart of a figure.
#[derive(Clone, Debug, PartialEq)]
pub struct Panel {
    /// The caption above the chart, for example `(a) Link 1`.
    pub title: String,
    /// The x-axis label, with its unit, for example `t (s)`.
    pub x_label: String,
    /// The y-axis label, with its unit, for example `q (rad)`.
    pub y_label: String,
    /// The curves.
    pub curves: Vec<Curve>,
    /// A fixed x range; `None`: the range of the data.
    pub x_range: Option<(f64, f64)>,
    /// A fixed y range; `None`: the range of the data inside the x range, padded by 5 %.
    pub y_range: Option<(f64, f64)>,
    /// Where the legend goes.
    pub legend: LegendPosition,
}

impl Panel {
    /// A panel with automatic ranges and the legend at the top right.
    #[must_use]
    pub fn new(
        title: impl Into<String>,
        x_label: impl Into<String>,
        y_label: impl Into<String>,
        curves: Vec<Curve>,
    ) -> Self {
        Self {
            title: title.into(),
            x_label: x_label.into(),
            y_label: y_label.into(),
            curves,
            x_range: None,
            y_range: None,
            legend: LegendPosition::UpperRight,
        }
    }

    /// The same panel with the x range fixed to `[low, high]`.
    #[must_use]
    pub fn with_x_range(mut self, low: f64, high: f64) -> Self {
        self.x_range = Some((low, high));
        self
    }

    /// The same panel with the y range fixed to `[low, high]`.
    #[must_use]
    pub fn with_y_range(mut self, low: f64, high: f64) -> Self {
        self.y_range = Some((low, high));
        self
    }

    /// The same panel with its legend at `legend`.
    #[must_use]
    pub fn with_legend(mut self, legend: LegendPosition) -> Self {
        self.legend = legend;
        self
    }
}

/// A figure: a title above rows of panels (rows may have different numbers of panels).
#[derive(Clone, Debug, PartialEq)]
pub struct Figure {
    /// The title above everything; empty for none.
    pub title: String,
    /// The width, px.
    pub width: u32,
    /// The height, px.
    pub height: u32,
    /// The rows, top to bottom; each row's panels left to right.
    pub rows: Vec<Vec<Panel>>,
    /// Curves with more points (after clipping) are decimated by min–max buckets.
    pub max_points_per_curve: usize,
}

impl Figure {
    /// The default width of a figure, px.
    pub const DEFAULT_WIDTH: u32 = 1200;
    /// The default height of one row of panels, px.
    pub const DEFAULT_ROW_HEIGHT: u32 = 420;
    /// The default decimation threshold.
    pub const DEFAULT_MAX_POINTS: usize = 4000;

    /// A figure of the given rows, [`DEFAULT_WIDTH`](Self::DEFAULT_WIDTH) wide and
    /// [`DEFAULT_ROW_HEIGHT`](Self::DEFAULT_ROW_HEIGHT) per row (plus the title).
    #[must_use]
    pub fn new(title: impl Into<String>, rows: Vec<Vec<Panel>>) -> Self {
        let n = u32::try_from(rows.len()).unwrap_or(u32::MAX).max(1);
        Self {
            title: title.into(),
            width: Self::DEFAULT_WIDTH,
            height: Self::DEFAULT_ROW_HEIGHT
                .saturating_mul(n)
                .saturating_add(40),
            rows,
            max_points_per_curve: Self::DEFAULT_MAX_POINTS,
        }
    }

    /// The same figure with the size `width × height` px.
    #[must_use]
    pub fn with_size(mut self, width: u32, height: u32) -> Self {
        self.width = width;
        self.height = height;
        self
    }

    /// The figure as an SVG document.
    ///
    /// # Errors
    ///
    /// - [`PlotError::EmptyFigure`] if there is no panel;
    /// - [`PlotError::InvalidSize`] for a zero width or height;
    /// - [`PlotError::InvalidRange`] for a fixed range that is not finite and increasing;
    /// - [`PlotError::EmptyPanel`] if a panel has no finite point inside its ranges;
    /// - [`PlotError::Render`] if plotters fails.
    pub fn to_svg(&self) -> Result<String, PlotError> {
        if self.rows.iter().all(Vec::is_empty) {
            return Err(PlotError::EmptyFigure {
                title: self.title.clone(),
            });
        }
        if self.width == 0 || self.height == 0 {
            return Err(PlotError::InvalidSize {
                width: self.width,
                height: self.height,
            });
        }
        let prepared: Vec<Vec<Prepared<'_>>> = self
            .rows
            .iter()
            .filter(|row| !row.is_empty())
            .map(|row| {
                row.iter()
                    .map(|p| prepare(p, self.max_points_per_curve))
                    .collect()
            })
            .collect::<Result<_, _>>()?;

        let mut svg = String::new();
        {
            let root =
                SVGBackend::with_string(&mut svg, (self.width, self.height)).into_drawing_area();
            root.fill(&WHITE).map_err(PlotError::render)?;
            let body = if self.title.is_empty() {
                root.clone()
            } else {
                root.titled(&self.title, ("sans-serif", 22))
                    .map_err(PlotError::render)?
            };
            let rows = body.split_evenly((prepared.len(), 1));
            for (area, row) in rows.iter().zip(&prepared) {
                let cells = area.split_evenly((1, row.len()));
                for (cell, panel) in cells.iter().zip(row) {
                    draw_panel(cell, panel)?;
                }
            }
            root.present().map_err(PlotError::render)?;
        }
        Ok(svg)
    }
}

/// A panel with its ranges resolved and its curves clipped and decimated.
struct Prepared<'a> {
    panel: &'a Panel,
    bounds: Bounds,
    pieces: Vec<Vec<Vec<(f64, f64)>>>,
}

fn check_range(what: &'static str, (low, high): (f64, f64)) -> Result<(f64, f64), PlotError> {
    if low.is_finite() && high.is_finite() && low < high {
        Ok((low, high))
    } else {
        Err(PlotError::InvalidRange { what, low, high })
    }
}

/// `[low, high]` widened so that it is never empty: a flat range `v` becomes `v ± max(|v|/10, 1e-12)`…
/// or `±1` around 0.
fn widen((low, high): (f64, f64), pad_fraction: f64) -> (f64, f64) {
    let span = high - low;
    if span > 0.0 {
        let pad = span * pad_fraction;
        (low - pad, high + pad)
    } else {
        let pad = if low == 0.0 { 1.0 } else { low.abs() * 0.1 };
        (low - pad, high + pad)
    }
}

fn prepare(panel: &Panel, max_points: usize) -> Result<Prepared<'_>, PlotError> {
    let finite = |p: &&(f64, f64)| p.0.is_finite() && p.1.is_finite();
    let all = || {
        panel
            .curves
            .iter()
            .flat_map(|c| c.points.iter())
            .filter(finite)
    };

    let (x0, x1) = match panel.x_range {
        Some(r) => check_range("x range", r)?,
        None => {
            let mut lo = f64::INFINITY;
            let mut hi = f64::NEG_INFINITY;
            for p in all() {
                lo = lo.min(p.0);
                hi = hi.max(p.0);
            }
            if lo > hi {
                return Err(PlotError::EmptyPanel {
                    title: panel.title.clone(),
                });
            }
            widen((lo, hi), 0.0)
        }
    };
    let (y0, y1) = match panel.y_range {
        Some(r) => check_range("y range", r)?,
        None => {
            let mut lo = f64::INFINITY;
            let mut hi = f64::NEG_INFINITY;
            for p in all().filter(|p| p.0 >= x0 && p.0 <= x1) {
                lo = lo.min(p.1);
                hi = hi.max(p.1);
            }
            if lo > hi {
                return Err(PlotError::EmptyPanel {
                    title: panel.title.clone(),
                });
            }
            widen((lo, hi), 0.05)
        }
    };
    let bounds = Bounds { x0, x1, y0, y1 };
    let pieces: Vec<Vec<Vec<(f64, f64)>>> = panel
        .curves
        .iter()
        .map(|c| {
            clip_polyline(&c.points, &bounds)
                .into_iter()
                .map(|piece| decimate_min_max(piece, max_points))
                .collect()
        })
        .collect();
    if pieces
        .iter()
        .all(|c: &Vec<Vec<_>>| c.iter().all(Vec::is_empty))
    {
        return Err(PlotError::EmptyPanel {
            title: panel.title.clone(),
        });
    }
    Ok(Prepared {
        panel,
        bounds,
        pieces,
    })
}

/// The most dashes a dashed piece of a curve is drawn with (8 px dash, 5 px gap); a longer path
/// is drawn solid.
const MAX_DASHES: f64 = 3000.0;

fn draw_panel<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    prepared: &Prepared<'_>,
) -> Result<(), PlotError> {
    let panel = prepared.panel;
    let b = prepared.bounds;
    let mut chart = ChartBuilder::on(area)
        .caption(&panel.title, ("sans-serif", 17))
        .margin(10)
        .x_label_area_size(42)
        .y_label_area_size(72)
        .build_cartesian_2d(b.x0..b.x1, b.y0..b.y1)
        .map_err(PlotError::render)?;
    chart
        .configure_mesh()
        .x_desc(panel.x_label.as_str())
        .y_desc(panel.y_label.as_str())
        .label_style(("sans-serif", 12))
        .axis_desc_style(("sans-serif", 14))
        .bold_line_style(RGBColor(215, 215, 215))
        .light_line_style(RGBColor(242, 242, 242))
        .x_labels(8)
        .y_labels(8)
        .y_label_formatter(&|v| tick_label(snap(*v, b.y1 - b.y0)))
        .x_label_formatter(&|v| tick_label(snap(*v, b.x1 - b.x0)))
        .draw()
        .map_err(PlotError::render)?;

    let mut labelled = false;
    for (curve, pieces) in panel.curves.iter().zip(&prepared.pieces) {
        let style = ShapeStyle {
            color: RGBColor(curve.color.0, curve.color.1, curve.color.2).to_rgba(),
            filled: false,
            stroke_width: curve.width.max(1),
        };
        for piece in pieces {
            // A dashed line along a path so long that it would take more than `MAX_DASHES`
            // dashes (a chattering signal) reads as a solid band anyway, and would make the SVG
            // tens of megabytes: it is drawn solid.
            let line = match curve.line {
                LineKind::Dashed => {
                    let length: f64 = piece
                        .windows(2)
                        .map(|w| {
                            let (a, b) = (chart.backend_coord(&w[0]), chart.backend_coord(&w[1]));
                            f64::from(a.0 - b.0).hypot(f64::from(a.1 - b.1))
                        })
                        .sum();
                    if length > MAX_DASHES * 13.0 {
                        LineKind::Solid
                    } else {
                        LineKind::Dashed
                    }
                }
                LineKind::Solid => LineKind::Solid,
            };
            match line {
                LineKind::Solid => chart
                    .draw_series(LineSeries::new(piece.iter().copied(), style))
                    .map(|_| ()),
                LineKind::Dashed => chart
                    .draw_series(DashedLineSeries::new(piece.iter().copied(), 8, 5, style))
                    .map(|_| ()),
            }
            .map_err(PlotError::render)?;
        }
        if let Some(label) = &curve.label {
            let dashed = curve.line == LineKind::Dashed;
            chart
                .draw_series(LineSeries::new(std::iter::empty::<(f64, f64)>(), style))
                .map_err(PlotError::render)?
                .label(label.as_str())
                .legend(move |(x, y)| {
                    // Two strokes; a gap between them marks a dashed curve.
                    let second_start = if dashed { 13 } else { 7 };
                    EmptyElement::at((x, y))
                        + PathElement::new(vec![(0, 0), (7, 0)], style)
                        + PathElement::new(vec![(second_start, 0), (20, 0)], style)
                });
            labelled = true;
        }
    }
    let position = match panel.legend {
        LegendPosition::UpperRight => Some(SeriesLabelPosition::UpperRight),
        LegendPosition::UpperLeft => Some(SeriesLabelPosition::UpperLeft),
        LegendPosition::LowerRight => Some(SeriesLabelPosition::LowerRight),
        LegendPosition::LowerLeft => Some(SeriesLabelPosition::LowerLeft),
        LegendPosition::Hidden => None,
    };
    if let (true, Some(position)) = (labelled, position) {
        chart
            .configure_series_labels()
            .position(position)
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK.mix(0.4))
            .label_font(("sans-serif", 12))
            .draw()
            .map_err(PlotError::render)?;
    }
    Ok(())
}

/// `v`, or 0 if it is only rounding noise on an axis spanning `span` (a tick at `1e-18` on an
/// axis from −0.04 to 0.08 is the tick at 0).
fn snap(v: f64, span: f64) -> f64 {
    if v.abs() <= span.abs() * 1e-9 { 0.0 } else { v }
}

/// A tick label: up to 4 significant digits, exponent notation for very small or large
/// magnitudes, and no `-0`.
pub(crate) fn tick_label(v: f64) -> String {
    if v == 0.0 || !v.is_finite() {
        return if v.is_finite() {
            "0".to_owned()
        } else {
            format!("{v}")
        };
    }
    let a = v.abs();
    if !(1e-3..1e5).contains(&a) {
        return format!("{v:.2e}");
    }
    let digits = 3 - a.log10().floor() as i32;
    let decimals = usize::try_from(digits.max(0)).unwrap_or(0);
    let s = format!("{v:.decimals$}");
    let s = if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_owned()
    } else {
        s
    };
    if s == "-0" { "0".to_owned() } else { s }
}

#[cfg(test)]
mod tests;
