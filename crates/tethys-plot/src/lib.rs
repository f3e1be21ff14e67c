//! SVG figures of Tethys closed-loop traces: the paper's Figures 3–7 and the `tethys` CLI's
//! plots.
//!
//! Two layers:
//! - a general figure model, [`Figure`] (a title over rows of [`Panel`]s, each a chart of
//!   labelled [`Curve`]s with axis labels and optional fixed ranges), rendered with plotters'
//!   SVG backend into a string ([`Figure::to_svg`]); the caller writes the file (this crate does
//!   no I/O);
//! - builders from traces: labelled runs of [`tethys_sim::Sample`]s ([`Run`]) in, a figure out:
//!   [`tracking_figure`] (Figure 3, `q` against `q_d`), [`torque_figure`] (Figure 4, `τ`),
//!   [`error_figure`] (Figure 5, `e = q − q_d`), [`disturbance_figure`] (Figure 6, `Δ̂` against
//!   the true `Δ`) and [`gains_figure`] (Figure 7, `α` and `β`), or [`figure`] by
//!   [`FigureKind`].
//!
//! The key decision: the paper's points are often only visible up close (chattering, the
//! steady-state error, the observer's error), so each builder can add a second, zoomed row
//! ([`Zoom`]; [`FigureKind::default_zoom`] gives the one that makes the paper's point), and
//! every panel clips its curves to its axis box in data coordinates, so a tight range never
//! spills. Long curves are decimated by min–max buckets, which keeps the envelope. Each of the
//! paper's controllers has a fixed colour ([`controller_color`]), the same in every figure.
//! Nothing panics: an empty trace or a bad window is a [`PlotError`].
//!
//! No font files are needed: without plotters' `ttf` feature the SVG backend writes text as SVG
//! `<text>` elements and estimates their width.
//!
//! # Example
//!
//! ```
//! use tethys_plot::{Curve, Figure, Panel, Rgb};
//!
//! let t: Vec<f64> = (0..200).map(|k| f64::from(k) * 0.01).collect();
//! let sine = t.iter().map(|&t| (t, t.sin())).collect();
//! let cosine = t.iter().map(|&t| (t, t.cos())).collect();
//! let panel = Panel::new(
//!     "(a) Link 1",
//!     "t (s)",
//!     "q (rad)",
//!     vec![
//!         Curve::new("sin", Rgb::SMC, sine),
//!         Curve::new("cos", Rgb::PROPOSED, cosine).dashed(),
//!     ],
//! );
//! let figure = Figure::new("Two curves", vec![vec![panel.clone(), panel.with_x_range(0.5, 1.0)]]);
//! let svg = figure.to_svg()?;
//! assert!(svg.starts_with("<svg"));
//! assert!(svg.contains("(a) Link 1"));
//!
//! // Nothing to draw is an error, not a panic.
//! let empty = Figure::new("Empty", vec![vec![Panel::new("x", "t (s)", "y", vec![])]]);
//! assert!(empty.to_svg().is_err());
//! # Ok::<(), tethys_plot::PlotError>(())
//! ```
//!
//! From traces, `tracking_figure(&[Run::new("smc", &samples), …], &FigureOptions::paper(FigureKind::Tracking))?.to_svg()?`,
//! then `std::fs::write("fig3.svg", svg)` in the binary.
#![deny(missing_docs)]

mod clip;
mod error;
mod figure;
mod style;
mod traces;

pub use error::PlotError;
pub use figure::{Curve, Figure, LegendPosition, Panel};
pub use style::{LineKind, Rgb, controller_color};
pub use traces::{
    FigureKind, FigureOptions, Run, Zoom, disturbance_figure, error_figure, figure, gains_figure,
    torque_figure, tracking_figure,
};
