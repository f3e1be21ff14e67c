//! The paper's Figures 3–7 from the reproduction traces, drawn by `tethys-plot`.

use crate::error::ReproError;
use crate::experiment::Experiment;
use crate::tables::display_name;
use std::path::{Path, PathBuf};
use tethys_plot::{FigureKind, FigureOptions, Run, figure};
use tethys_scenario::ControllerKind;
use tethys_sim::Sample;

/// The figure files, with the paper's figure numbers: `fig3_tracking.svg`, `fig4_control.svg`,
/// `fig5_errors.svg`, `fig6_disturbance.svg`, `fig7_gains.svg`.
pub const FIGURES: [(FigureKind, &str); 5] = [
    (FigureKind::Tracking, "fig3_tracking.svg"),
    (FigureKind::Torque, "fig4_control.svg"),
    (FigureKind::Error, "fig5_errors.svg"),
    (FigureKind::Disturbance, "fig6_disturbance.svg"),
    (FigureKind::Gains, "fig7_gains.svg"),
];

/// Writes Figures 3–7 into `dir`. Figures 3–5 show all four controllers; Figures 6 and 7 show
/// the proposed controller only, as in the paper (the baselines have no adaptive gains, and do
/// not use the estimate). Returns the files written.
///
/// # Errors
///
/// [`ReproError::Plot`] if a figure cannot be drawn, [`ReproError::Io`] if it cannot be written.
pub fn write_figures(
    dir: &Path,
    experiment: &Experiment,
    traces: &[Vec<Sample<2>>],
) -> Result<Vec<PathBuf>, ReproError> {
    let names: Vec<String> = experiment.results.iter().map(display_name).collect();
    let all: Vec<Run<'_, 2>> = names
        .iter()
        .zip(traces)
        .map(|(name, samples)| Run::new(name, samples))
        .collect();
    let proposed: Vec<Run<'_, 2>> = experiment
        .results
        .iter()
        .zip(&all)
        .filter(|(r, _)| r.kind == ControllerKind::CnftAsta && r.compensate)
        .map(|(_, run)| *run)
        .collect();
    let mut written = Vec::new();
    for (kind, file) in FIGURES {
        let runs = match kind {
            FigureKind::Disturbance | FigureKind::Gains => &proposed,
            _ => &all,
        };
        let title = format!(
            "Figure {}: {} (reproduction, NOTES 22 scenario)",
            figure_number(kind),
            kind.default_title()
        );
        let options = FigureOptions::paper(kind);
        let options = FigureOptions { title, ..options };
        let path = dir.join(file);
        let svg = figure(kind, runs, &options)?.to_svg()?;
        std::fs::write(&path, svg).map_err(ReproError::io(&path))?;
        written.push(path);
    }
    Ok(written)
}

fn figure_number(kind: FigureKind) -> u8 {
    match kind {
        FigureKind::Tracking => 3,
        FigureKind::Torque => 4,
        FigureKind::Error => 5,
        FigureKind::Disturbance => 6,
        FigureKind::Gains => 7,
    }
}
