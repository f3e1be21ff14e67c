//! The sensitivity sweep over the settings the paper does not state (NOTES 22): the horizon T,
//! the sample period Ts, the initial position q(0) (both joints) and the nominal masses as a
//! factor of the true ones. Each setting runs all four controllers and judges every claim.
//!
//! Settings run in parallel (rayon); results come back in grid order, so the sweep's output does
//! not depend on the number of threads.

use crate::claims::{ClaimId, ClaimResult, Verdict, judge};
use crate::error::ReproError;
use crate::experiment::{Experiment, run_experiment};
use indicatif::{ProgressBar, ProgressStyle};
use rayon::prelude::*;
use std::io::IsTerminal as _;
use tethys_scenario::Scenario;

/// Horizons T, s.
pub const HORIZONS: [f64; 3] = [10.0, 20.0, 30.0];
/// Sample periods Ts, s (h = Ts/10).
pub const SAMPLE_PERIODS: [f64; 3] = [1e-3, 5e-3, 1e-2];
/// Initial positions q1(0) = q2(0), rad.
pub const INITIAL_POSITIONS: [f64; 5] = [0.0, 0.05, 0.1, 0.15, 0.2];
/// Nominal masses as a factor of the true ones.
pub const MASS_FACTORS: [f64; 3] = [0.8, 0.9, 1.0];

/// One setting of the sweep.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Setting {
    /// T, s.
    pub t_end: f64,
    /// Ts, s.
    pub ts: f64,
    /// q1(0) = q2(0), rad.
    pub q0: f64,
    /// Nominal masses = factor × true masses.
    pub mass_factor: f64,
}

impl Setting {
    /// The scenario `base` with this setting applied (validated like a file).
    ///
    /// # Errors
    ///
    /// [`ReproError::Scenario`] if an override is rejected.
    pub fn apply(&self, base: &Scenario) -> Result<Scenario, ReproError> {
        Ok(base.with_overrides([
            ("timing.t_end", self.t_end),
            ("timing.ts", self.ts),
            ("initial.q0[0]", self.q0),
            ("initial.q0[1]", self.q0),
            ("nominal.mass_factor", self.mass_factor),
        ])?)
    }

    /// `true` for the reproduction scenario's own setting (NOTES 22).
    #[must_use]
    pub fn is_reproduction(&self) -> bool {
        self.t_end == 20.0 && self.ts == 0.01 && self.q0 == 0.15 && self.mass_factor == 1.0
    }
}

/// The full grid, 3 × 3 × 5 × 3 = 135 settings, T slowest and the mass factor fastest.
#[must_use]
pub fn grid() -> Vec<Setting> {
    let mut out = Vec::with_capacity(135);
    for t_end in HORIZONS {
        for ts in SAMPLE_PERIODS {
            for q0 in INITIAL_POSITIONS {
                for mass_factor in MASS_FACTORS {
                    out.push(Setting {
                        t_end,
                        ts,
                        q0,
                        mass_factor,
                    });
                }
            }
        }
    }
    out
}

/// One setting's outcome.
#[derive(Clone, Debug, PartialEq)]
pub struct SweepRow {
    /// The setting.
    pub setting: Setting,
    /// The four controllers' results (without samples).
    pub experiment: Experiment,
    /// Every claim's verdict.
    pub claims: Vec<ClaimResult>,
}

impl SweepRow {
    /// The verdict on `id`.
    #[must_use]
    pub fn verdict(&self, id: ClaimId) -> Verdict {
        self.claims
            .iter()
            .find(|c| c.id == id)
            .map_or(Verdict::NotApplicable, |c| c.verdict)
    }
}

/// Runs every setting of `settings` on `base`, in parallel, with a progress bar on stderr when
/// it is a terminal and `progress` is set.
///
/// # Errors
///
/// The first setting's error, in grid order.
pub fn run_sweep(
    base: &Scenario,
    settings: &[Setting],
    progress: bool,
) -> Result<Vec<SweepRow>, ReproError> {
    let bar = if progress && std::io::stderr().is_terminal() {
        let bar = ProgressBar::new(settings.len() as u64);
        if let Ok(style) = ProgressStyle::with_template(
            "sweep [{bar:40}] {pos}/{len} settings × 4 controllers ({elapsed}, eta {eta})",
        ) {
            bar.set_style(style.progress_chars("=> "));
        }
        bar
    } else {
        ProgressBar::hidden()
    };
    let rows = settings
        .par_iter()
        .map(|setting| {
            let scenario = setting.apply(base)?;
            let (experiment, _) = run_experiment(&scenario, false)?;
            let claims = judge(&experiment);
            bar.inc(1);
            Ok(SweepRow {
                setting: *setting,
                experiment,
                claims,
            })
        })
        .collect::<Result<Vec<_>, ReproError>>();
    bar.finish_and_clear();
    rows
}

/// How often a claim got each verdict over a set of rows.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Tally {
    /// Holds.
    pub holds: usize,
    /// Partly.
    pub partly: usize,
    /// Does not hold.
    pub does_not_hold: usize,
    /// Not applicable.
    pub not_applicable: usize,
}

impl Tally {
    /// The tally of `id` over `rows`.
    #[must_use]
    pub fn of<'a>(id: ClaimId, rows: impl IntoIterator<Item = &'a SweepRow>) -> Self {
        let mut t = Self::default();
        for row in rows {
            match row.verdict(id) {
                Verdict::Holds => t.holds += 1,
                Verdict::Partly => t.partly += 1,
                Verdict::DoesNotHold => t.does_not_hold += 1,
                Verdict::NotApplicable => t.not_applicable += 1,
            }
        }
        t
    }

    /// The number of rows counted.
    #[must_use]
    pub fn total(&self) -> usize {
        self.holds + self.partly + self.does_not_hold + self.not_applicable
    }
}
