//! The sensitivity sweep over the settings the paper does not state (NOTES 22): the horizon T,
//! the sample period Ts, the initial position q(0) (both joints) and the nominal masses as a
//! factor of the true ones. The grid is the sweep file `scenarios/sweeps/sensitivity.toml`,
//! planned by the same engine as `tethys sweep` ([`tethys_scenario::sweep`]); each setting runs
//! all four controllers and judges every claim.
//!
//! Settings run in parallel (rayon); results come back in grid order, so the sweep's output does
//! not depend on the number of threads.

use crate::claims::{ClaimId, ClaimResult, Verdict, judge};
use crate::error::ReproError;
use crate::experiment::{Experiment, run_experiment};
use indicatif::{ProgressBar, ProgressStyle};
use rayon::prelude::*;
use std::io::IsTerminal as _;
use std::path::{Path, PathBuf};
use tethys_scenario::ScenarioError;
use tethys_scenario::sweep::SweepSpec;

/// The swept keys, in the order of [`Setting`]'s fields: T, Ts, q(0) (one number for both
/// joints) and the nominal-mass factor.
pub const KEYS: [&str; 4] = [
    "timing.t_end",
    "timing.ts",
    "initial.q0",
    "nominal.mass_factor",
];

/// The sweep file of the workspace rooted at `root`.
#[must_use]
pub fn sweep_file(root: &Path) -> PathBuf {
    root.join("scenarios")
        .join("sweeps")
        .join("sensitivity.toml")
}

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
    /// `true` for the reproduction scenario's own setting (NOTES 22).
    #[must_use]
    pub fn is_reproduction(&self) -> bool {
        self.t_end == 20.0 && self.ts == 0.01 && self.q0 == 0.15 && self.mass_factor == 1.0
    }
}

/// The sensitivity sweep: a sweep file whose grid is exactly the four [`KEYS`].
#[derive(Clone, Debug)]
pub struct Sensitivity {
    spec: SweepSpec,
    /// Where each of [`KEYS`] is among the sweep's parameters.
    columns: [usize; 4],
}

impl Sensitivity {
    /// Reads the sweep file `file`.
    ///
    /// # Errors
    ///
    /// [`ReproError::Scenario`] if the file cannot be read or checked, or if its grid is not
    /// the four [`KEYS`] (in any order) without Monte Carlo draws.
    pub fn read(file: &Path) -> Result<Self, ReproError> {
        Self::new(tethys_scenario::sweep::read(file)?, file)
    }

    /// [`read`](Self::read) of a sweep file's text (`file` anchors its scenario path).
    ///
    /// # Errors
    ///
    /// As [`read`](Self::read).
    pub fn parse(text: &str, file: &Path) -> Result<Self, ReproError> {
        Self::new(tethys_scenario::sweep::parse(text, file)?, file)
    }

    fn new(spec: SweepSpec, file: &Path) -> Result<Self, ReproError> {
        let parameters = spec.parameters();
        let columns = KEYS.map(|key| parameters.iter().position(|p| *p == key));
        match columns {
            [Some(a), Some(b), Some(c), Some(d)]
                if spec.random.is_empty() && parameters.len() == KEYS.len() =>
            {
                Ok(Self {
                    spec,
                    columns: [a, b, c, d],
                })
            }
            _ => Err(ScenarioError::File {
                file: file.display().to_string(),
                message: format!(
                    "the sensitivity sweep has a [grid] of exactly {} and no [monte_carlo] (it has: {})",
                    KEYS.join(", "),
                    parameters.join(", ")
                ),
            }
            .into()),
        }
    }

    /// The number of settings.
    #[must_use]
    pub fn len(&self) -> usize {
        usize::try_from(self.spec.runs()).unwrap_or(usize::MAX)
    }

    /// `true` if the grid has no setting (never, for a checked sweep file).
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The values of key `KEYS[i]`, in the file's order.
    #[must_use]
    pub fn axis(&self, i: usize) -> &[f64] {
        let column = self.columns.get(i).copied().unwrap_or(usize::MAX);
        self.spec
            .grid
            .get(column)
            .map_or(&[], |a| a.values.as_slice())
    }

    /// The setting of run `run`.
    #[must_use]
    pub fn setting(&self, run: u64) -> Setting {
        self.setting_of(&self.spec.values(run))
    }

    /// The setting of a run with these parameter values ([`SweepSpec::values`]).
    fn setting_of(&self, values: &[f64]) -> Setting {
        let at = |i: usize| values.get(self.columns[i]).copied().unwrap_or(f64::NAN);
        Setting {
            t_end: at(0),
            ts: at(1),
            q0: at(2),
            mass_factor: at(3),
        }
    }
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

/// Runs every setting of `sweep`, in parallel, with a progress bar on stderr when it is a
/// terminal and `progress` is set.
///
/// # Errors
///
/// The first setting's error, in grid order.
pub fn run_sweep(sweep: &Sensitivity, progress: bool) -> Result<Vec<SweepRow>, ReproError> {
    let bar = if progress && std::io::stderr().is_terminal() {
        let bar = ProgressBar::new(sweep.spec.runs());
        if let Ok(style) = ProgressStyle::with_template(
            "sweep [{bar:40}] {pos}/{len} settings × 4 controllers ({elapsed}, eta {eta})",
        ) {
            bar.set_style(style.progress_chars("=> "));
        }
        bar
    } else {
        ProgressBar::hidden()
    };
    let rows = (0..sweep.spec.runs())
        .into_par_iter()
        .map(|run| {
            let values = sweep.spec.values(run);
            let scenario = sweep.spec.scenario(run, &values)?;
            let (experiment, _) = run_experiment(&scenario, false)?;
            let claims = judge(&experiment);
            bar.inc(1);
            Ok(SweepRow {
                setting: sweep.setting_of(&values),
                experiment,
                claims,
            })
        })
        .collect::<Result<Vec<_>, ReproError>>();
    bar.finish_and_clear();
    rows
}

/// The sweep's settings and their outcomes, in grid order.
#[derive(Clone, Debug)]
pub struct SweepResults {
    /// The sweep.
    pub sweep: Sensitivity,
    /// One row per setting.
    pub rows: Vec<SweepRow>,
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
