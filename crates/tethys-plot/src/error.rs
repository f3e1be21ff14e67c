//! The error type of the plotting crate.

/// Why a figure could not be built or drawn.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum PlotError {
    /// A figure needs at least one run (a labelled trace).
    #[error("no runs to plot")]
    NoRuns,
    /// A run has no samples.
    #[error("the trace of `{label}` is empty")]
    EmptyTrace {
        /// The run's label.
        label: String,
    },
    /// No run carries the quantity a figure shows (for example no run has a disturbance
    /// estimate `Δ̂`, or none has adaptive gains).
    #[error("no run has {quantity}")]
    MissingQuantity {
        /// What was missing, in words.
        quantity: &'static str,
    },
    /// A figure has no panel.
    #[error("the figure `{title}` has no panel")]
    EmptyFigure {
        /// The figure's title.
        title: String,
    },
    /// A panel has no finite point inside its axis ranges.
    #[error("the panel `{title}` has no finite point to draw")]
    EmptyPanel {
        /// The panel's title.
        title: String,
    },
    /// An axis range or a time window is not finite or not increasing.
    #[error("invalid {what}: [{low}, {high}] must be finite with {low} < {high}")]
    InvalidRange {
        /// Which range (`x range`, `y range`, `time window`).
        what: &'static str,
        /// The lower end.
        low: f64,
        /// The upper end.
        high: f64,
    },
    /// The figure's pixel size is zero.
    #[error("invalid figure size {width}×{height} px")]
    InvalidSize {
        /// Width, px.
        width: u32,
        /// Height, px.
        height: u32,
    },
    /// The drawing backend failed.
    #[error("drawing failed: {0}")]
    Render(String),
}

impl PlotError {
    pub(crate) fn render(e: impl std::fmt::Display) -> Self {
        Self::Render(e.to_string())
    }
}
