//! Sweep files, the one description of an experiment over many runs: which scenario, which keys
//! to vary and how (a grid, Monte Carlo draws, or both), the seed, and the controllers. The
//! `tethys sweep` command (shards, merge, job scripts) and the reproduction's sensitivity sweep
//! both run what this module plans: [`SweepSpec::runs`] runs, the values of run `r`
//! ([`SweepSpec::values`]) and its scenario ([`SweepSpec::scenario`]).
//!
//! ```
//! use std::path::Path;
//! use tethys_scenario::sweep;
//! let text = r#"
//! scenario = "../paper.toml"
//! [grid]
//! "timing.T" = [10.0, 20.0]
//! "initial.q0" = [0.1, 0.15, 0.2]
//! "#;
//! // The file's name and folder: its default name, and where `scenario` is looked up.
//! let file = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../scenarios/sweeps/demo.toml");
//! let spec = sweep::parse(text, &file)?;
//! assert_eq!(spec.name, "demo");
//! assert_eq!(spec.runs(), 6);
//! assert_eq!(spec.parameters(), ["timing.t_end", "initial.q0"]);
//! assert_eq!(spec.values(4), [20.0, 0.15]); // the last key varies fastest
//! let run = spec.scenario(4, &spec.values(4))?;
//! assert_eq!(run.timing.t_end, 20.0);
//! # Ok::<(), tethys_scenario::ScenarioError>(())
//! ```
//!
//! The format, key by key:
//!
//! ```toml
//! name = "sweep-mass"                 # optional; default: the file name
//! scenario = "paper.toml"             # relative to this file; or an inline [scenario] table
//! seed = 42                           # optional (default 0): the Monte Carlo draws
//! controllers = ["nftsm", "cnft-asta"] # optional; default: every controller of the scenario
//!
//! [set]                               # fixed overrides, applied first
//! "timing.t_end" = 2.0
//!
//! [grid]                              # every combination; the last key varies fastest
//! "nominal.mass_factor" = [0.6, 0.8, 1.0, 1.2]
//! "controllers[1].k1" = { linspace = [5.0, 25.0, 3] }
//!
//! [monte_carlo]                       # `runs` draws at every grid point
//! runs = 8
//! "plant.drag_coeff" = { uniform = [0.3, 0.9] }
//! "initial.q0[0]" = { normal = [0.15, 0.05] }
//! "plant.m2" = { log_uniform = [2.0, 5.0] }
//! ```
//!
//! Runs are numbered from 0: run `r` is grid point `r / runs` and draw `r mod runs`. The draws
//! of run `r` come from a SplitMix64 generator seeded with a hash of `(seed, r mod runs)`, so
//! they depend on neither the thread that runs them nor the shard, and every grid point sees
//! the same draws (common random numbers: differences between grid points are not blurred by
//! different random draws).

use crate::error::ScenarioError;
use crate::overrides::canonical_path;
use crate::path::KeyPath;
use crate::schema::Scenario;
use crate::text::{did_you_mean, line_and_column, suggest};
use core::ops::Range;
use doc::{Entry, Item, Node};
use std::path::{Path, PathBuf};
use tethys_sim::SplitMix64;

mod doc;

/// The largest number of runs a sweep may have.
pub const MAX_RUNS: u64 = 100_000_000;

const TOP_KEYS: [&str; 8] = [
    "name",
    "description",
    "scenario",
    "seed",
    "controllers",
    "set",
    "grid",
    "monte_carlo",
];

const DISTRIBUTIONS: [&str; 3] = ["uniform", "normal", "log_uniform"];

/// A distribution of a Monte Carlo parameter.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Distribution {
    /// Uniform on `[lo, hi)`.
    Uniform {
        /// Lower end.
        lo: f64,
        /// Upper end.
        hi: f64,
    },
    /// Normal with mean and standard deviation.
    Normal {
        /// Mean.
        mean: f64,
        /// Standard deviation.
        sd: f64,
    },
    /// `exp` of a uniform on `[ln lo, ln hi)`.
    LogUniform {
        /// Lower end, > 0.
        lo: f64,
        /// Upper end.
        hi: f64,
    },
}

impl Distribution {
    /// One draw.
    pub fn sample(&self, rng: &mut SplitMix64) -> f64 {
        match *self {
            Self::Uniform { lo, hi } => lo + (hi - lo) * rng.next_f64(),
            Self::Normal { mean, sd } => mean + sd * rng.next_normal_pair().0,
            Self::LogUniform { lo, hi } => {
                let (a, b) = (libm::log(lo), libm::log(hi));
                libm::exp(a + (b - a) * rng.next_f64())
            }
        }
    }

    /// A value inside the distribution's range (for checking the key before the sweep).
    fn representative(&self) -> f64 {
        match *self {
            Self::Uniform { lo, hi } => 0.5 * (lo + hi),
            Self::Normal { mean, .. } => mean,
            Self::LogUniform { lo, hi } => libm::sqrt(lo * hi),
        }
    }
}

/// A grid axis.
#[derive(Clone, Debug, PartialEq)]
pub struct Axis {
    /// The override path.
    pub path: String,
    /// The values, in order.
    pub values: Vec<f64>,
}

/// A Monte Carlo parameter.
#[derive(Clone, Debug, PartialEq)]
pub struct Random {
    /// The override path.
    pub path: String,
    /// Its distribution.
    pub distribution: Distribution,
}

/// A parsed and checked sweep file.
#[derive(Clone, Debug)]
pub struct SweepSpec {
    /// The sweep's name (the `name` key, or the file stem).
    pub name: String,
    /// The scenario file, or `None` for an inline scenario.
    pub scenario_file: Option<PathBuf>,
    /// The scenario with the fixed overrides applied.
    pub base: Scenario,
    /// The seed of the Monte Carlo draws.
    pub seed: u64,
    /// The controllers to run (indices into `base.controllers`).
    pub controllers: Vec<usize>,
    /// The grid axes, in file order.
    pub grid: Vec<Axis>,
    /// Monte Carlo draws per grid point (1 without `[monte_carlo]`).
    pub runs_per_point: u64,
    /// The Monte Carlo parameters, in file order.
    pub random: Vec<Random>,
    /// Where each swept key is written (line, column), for messages.
    positions: Vec<(u32, u32)>,
}

/// Shard `index` of `count` of a sweep's runs, 0-based: the runs `r` with `r mod count = index`.
/// Interleaving spreads every part of the grid over all shards, so shards take about as long.
///
/// ```
/// use tethys_scenario::sweep::Shard;
/// let s = Shard { index: 1, count: 4 };
/// assert_eq!(s.runs(10).collect::<Vec<_>>(), [1, 5, 9]);
/// assert!(s.contains(5) && !s.contains(6));
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Shard {
    /// I, from 0 to N − 1.
    pub index: u64,
    /// N ≥ 1.
    pub count: u64,
}

impl Shard {
    /// `true` if run `run` belongs to this shard.
    #[must_use]
    pub fn contains(&self, run: u64) -> bool {
        self.count > 0 && run % self.count == self.index
    }

    /// This shard's runs among `total`, in order.
    pub fn runs(&self, total: u64) -> impl Iterator<Item = u64> {
        let step = usize::try_from(self.count.max(1)).unwrap_or(usize::MAX);
        (self.index..total).step_by(step)
    }
}

/// The seed of the draws of Monte Carlo index `draw`: a SplitMix64 hash of `(seed, draw)`.
pub fn draw_seed(seed: u64, draw: u64) -> u64 {
    SplitMix64::new(seed ^ SplitMix64::new(draw).next_u64()).next_u64()
}

impl SweepSpec {
    /// The number of runs: grid points × Monte Carlo draws.
    pub fn runs(&self) -> u64 {
        self.grid_points().saturating_mul(self.runs_per_point)
    }

    fn grid_points(&self) -> u64 {
        self.grid.iter().fold(1u64, |n, a| {
            n.saturating_mul(u64::try_from(a.values.len()).unwrap_or(u64::MAX))
        })
    }

    /// The swept keys (CSV columns): grid keys, then Monte Carlo keys.
    pub fn parameters(&self) -> Vec<&str> {
        self.grid
            .iter()
            .map(|a| a.path.as_str())
            .chain(self.random.iter().map(|r| r.path.as_str()))
            .collect()
    }

    /// The parameter values of run `run`, in the order of [`parameters`](Self::parameters).
    pub fn values(&self, run: u64) -> Vec<f64> {
        let mut point = run / self.runs_per_point.max(1);
        let draw = run % self.runs_per_point.max(1);
        let mut values = vec![0.0; self.grid.len()];
        for (slot, axis) in values.iter_mut().zip(&self.grid).rev() {
            let len = u64::try_from(axis.values.len()).unwrap_or(u64::MAX).max(1);
            let i = usize::try_from(point % len).unwrap_or(0);
            *slot = axis.values.get(i).copied().unwrap_or(f64::NAN);
            point /= len;
        }
        let mut rng = SplitMix64::new(draw_seed(self.seed, draw));
        values.extend(self.random.iter().map(|r| r.distribution.sample(&mut rng)));
        values
    }

    /// The scenario of a run with these parameter values.
    ///
    /// # Errors
    /// [`ScenarioError::InvalidRun`]: the first override that does not fit, naming the run,
    /// the key, the value and where the key is written in the sweep file.
    pub fn scenario(&self, run: u64, values: &[f64]) -> Result<Scenario, ScenarioError> {
        let mut s = self.base.clone();
        for (i, (path, v)) in self.parameters().into_iter().zip(values).enumerate() {
            s = s.with_override(path, *v).map_err(|e| {
                let position = self.positions.get(i).copied();
                ScenarioError::InvalidRun {
                    run,
                    path: path.to_owned(),
                    value: *v,
                    line: position.map(|(l, _)| l),
                    column: position.map(|(_, c)| c),
                    message: e.to_string(),
                }
            })?;
        }
        Ok(s)
    }

    /// The runs of `shard`, or all of them without one, in order.
    #[must_use]
    pub fn runs_of(&self, shard: Option<Shard>) -> Vec<u64> {
        match shard {
            None => (0..self.runs()).collect(),
            Some(s) => s.runs(self.runs()).collect(),
        }
    }

    /// `true` if the file sweeps `path` (a grid or Monte Carlo key).
    #[must_use]
    pub fn sweeps(&self, path: &str) -> bool {
        self.parameters().contains(&path)
    }

    /// Which controller names run.
    pub fn controller_names(&self) -> Vec<&str> {
        self.controllers
            .iter()
            .filter_map(|i| self.base.controllers.get(*i))
            .map(|c| c.name.as_str())
            .collect()
    }
}

/// Reads and checks the sweep file `file` (at most [`MAX_FILE_BYTES`](crate::MAX_FILE_BYTES)).
///
/// # Errors
/// [`ScenarioError::File`]: a one-line message starting with the file name (and the line and
/// column where known).
pub fn read(file: &Path) -> Result<SweepSpec, ScenarioError> {
    let text = crate::text::read_file(file)?;
    parse(&text, file)
}

/// `true` if `text` looks like a sweep file (a TOML document with a top-level `scenario` key).
pub fn is_sweep(text: &str) -> bool {
    if text.len() > crate::MAX_FILE_BYTES {
        return false;
    }
    text.parse::<toml::Table>()
        .is_ok_and(|t| t.contains_key("scenario"))
}

/// An error in the sweep file `file`.
fn in_file(file: &Path, message: impl core::fmt::Display) -> ScenarioError {
    ScenarioError::File {
        file: file.display().to_string(),
        message: message.to_string(),
    }
}

struct Ctx<'a> {
    text: &'a str,
    file: &'a Path,
}

impl Ctx<'_> {
    fn at(&self, span: &Range<usize>, message: impl core::fmt::Display) -> ScenarioError {
        let (l, c) = self.pos(span);
        in_file(self.file, format!("line {l}, column {c}: {message}"))
    }

    fn pos(&self, span: &Range<usize>) -> (u32, u32) {
        line_and_column(self.text, span.start)
    }
}

/// Parses a sweep file's text (`file` names it in messages and anchors a relative scenario
/// path).
///
/// # Errors
/// As [`read`].
pub fn parse(text: &str, file: &Path) -> Result<SweepSpec, ScenarioError> {
    let cx = Ctx { text, file };
    let document = doc::parse(text)
        .map_err(|(l, c, m)| in_file(file, format!("line {l}, column {c}: {m}")))?;
    let root = &document.root;
    let looks_like_a_scenario = root.iter().any(|e| e.key == "controllers" && matches!(e.item.node, Node::Array(ref a) if a.iter().any(|i| matches!(i.node, Node::Table(_)))))
        || root.iter().any(|e| ["timing", "plant", "reference"].contains(&e.key.as_str()));
    if looks_like_a_scenario && !root.iter().any(|e| e.key == "scenario") {
        return Err(in_file(
            file,
            "this is a scenario file, not a sweep file (a sweep file names its scenario with a \
             top-level `scenario` key): run it with `tethys run` or `tethys compare`, or see \
             the \"Sweeps\" section of docs/scenarios.md",
        ));
    }
    for e in root {
        if !TOP_KEYS.contains(&e.key.as_str()) {
            let hint = did_you_mean(suggest(&e.key, TOP_KEYS), || {
                format!(" (a sweep file has: {})", TOP_KEYS.join(", "))
            });
            return Err(cx.at(&e.key_span, format!("unknown key `{}`{hint}", e.key)));
        }
    }
    let get = |k: &str| root.iter().find(|e| e.key == k);

    let name = match get("name") {
        None => crate::text::file_stem(file),
        Some(e) => match &e.item.node {
            Node::String(s) if !s.trim().is_empty() => s.trim().to_owned(),
            other => {
                return Err(cx.at(
                    &e.item.span,
                    format!(
                        "`name` must be a non-empty string, not {}",
                        other.describe()
                    ),
                ));
            }
        },
    };
    if let Some(e) = get("description")
        && !matches!(e.item.node, Node::String(_))
    {
        return Err(cx.at(&e.item.span, "`description` must be a string"));
    }

    // The scenario.
    let Some(scenario_entry) = get("scenario") else {
        return Err(in_file(
            file,
            "missing key `scenario`: the scenario to sweep, a file path (relative to this file) \
             such as `scenario = \"paper.toml\"`, or an inline [scenario] table",
        ));
    };
    let (mut base, scenario_file) = match &scenario_entry.item.node {
        Node::String(path) => {
            let path = file.parent().unwrap_or(Path::new("")).join(path);
            let s = Scenario::from_file(&path).map_err(|e| match e {
                ScenarioError::File { .. } => e,
                other => in_file(&path, other),
            })?;
            (s, Some(path))
        }
        Node::Table(entries) => (inline_scenario(&cx, &document, entries)?, None),
        other => {
            return Err(cx.at(
                &scenario_entry.item.span,
                format!(
                    "`scenario` must be a file path (a string) or an inline table, not {}",
                    other.describe()
                ),
            ));
        }
    };

    // The seed.
    let seed = match get("seed") {
        None => 0,
        Some(e) => match e.item.node {
            Node::Integer(i) if i >= 0 => u64::try_from(i).unwrap_or(0),
            _ => return Err(cx.at(&e.item.span, "`seed` must be a non-negative integer")),
        },
    };

    // The controllers.
    let controllers = match get("controllers") {
        None => (0..base.controllers.len()).collect(),
        Some(e) => controllers(&cx, &base, &e.item)?,
    };

    // Every swept or fixed key, for duplicate checks: (path, position).
    let mut seen: Vec<(String, (u32, u32))> = Vec::new();
    let mut claim = |path: &str, span: &Range<usize>, cx: &Ctx<'_>| -> Result<(), ScenarioError> {
        if let Some((_, (l, c))) = seen.iter().find(|(p, _)| p == path) {
            return Err(cx.at(
                span,
                format!("`{path}` is given twice (first at line {l}, column {c})"),
            ));
        }
        seen.push((path.to_owned(), cx.pos(span)));
        Ok(())
    };

    // [set]
    if let Some(e) = get("set") {
        let entries = table_of(&cx, e, "set")?;
        let mut leaves = Vec::new();
        flatten(entries, "", &|_| false, &mut leaves);
        for (path, entry) in leaves {
            let path = canonical_path(&path);
            claim(&path, &entry.key_span, &cx)?;
            let Some(v) = entry.item.node.as_f64() else {
                return Err(cx.at(
                    &entry.item.span,
                    format!(
                        "`set.{path}` must be a number, not {}",
                        entry.item.node.describe()
                    ),
                ));
            };
            // An integer stays exact (a seed beyond 2⁵³, say), as with `--set`.
            let set = match entry.item.node {
                Node::Integer(i) => base.with_override_integer(&path, i),
                _ => base.with_override(&path, v),
            };
            base = set.map_err(|err| cx.at(&entry.key_span, err))?;
        }
    }

    // [grid]
    let mut grid = Vec::new();
    let mut positions = Vec::new();
    if let Some(e) = get("grid") {
        let entries = table_of(&cx, e, "grid")?;
        let mut leaves = Vec::new();
        flatten(entries, "", &is_parameter_table, &mut leaves);
        if leaves.is_empty() {
            return Err(cx.at(
                &e.key_span,
                "[grid] is empty: give at least one key with a list of values",
            ));
        }
        for (path, entry) in leaves {
            let path = canonical_path(&path);
            claim(&path, &entry.key_span, &cx)?;
            let values = grid_values(&cx, &path, &entry.item)?;
            for (v, span) in &values {
                base.with_override(&path, *v).map_err(|err| {
                    // An unknown key is the key's fault, a value out of range the value's.
                    let at = if matches!(err, ScenarioError::UnknownPath { .. }) {
                        &entry.key_span
                    } else {
                        span
                    };
                    cx.at(
                        at,
                        format!("[grid] {path} = {}: {}", tethys_core::Number(*v), err),
                    )
                })?;
            }
            positions.push(cx.pos(&entry.key_span));
            grid.push(Axis {
                path,
                values: values.into_iter().map(|(v, _)| v).collect(),
            });
        }
    }

    // [monte_carlo]
    let mut random = Vec::new();
    let mut runs_per_point = 1;
    if let Some(e) = get("monte_carlo") {
        let entries = table_of(&cx, e, "monte_carlo")?;
        let Some(runs) = entries.iter().find(|x| x.key == "runs") else {
            return Err(cx.at(
                &e.key_span,
                "missing key `monte_carlo.runs`: the number of draws (at every grid point)",
            ));
        };
        runs_per_point = match runs.item.node {
            Node::Integer(n) if n >= 1 => u64::try_from(n).unwrap_or(1),
            _ => return Err(cx.at(&runs.item.span, "`monte_carlo.runs` must be an integer ≥ 1")),
        };
        let rest: Vec<Entry> = entries
            .iter()
            .filter(|x| x.key != "runs")
            .cloned()
            .collect();
        let mut leaves = Vec::new();
        flatten(&rest, "", &is_parameter_table, &mut leaves);
        for (path, entry) in leaves {
            let path = canonical_path(&path);
            claim(&path, &entry.key_span, &cx)?;
            let distribution = distribution(&cx, &path, &entry.item)?;
            base.with_override(&path, distribution.representative())
                .map_err(|err| cx.at(&entry.key_span, format!("[monte_carlo] {path}: {}", err)))?;
            positions.push(cx.pos(&entry.key_span));
            random.push(Random { path, distribution });
        }
    }
    if grid.is_empty() && get("monte_carlo").is_none() {
        return Err(in_file(
            file,
            "nothing to sweep: give a [grid] table (lists of values), a [monte_carlo] table \
             (`runs` and distributions), or both",
        ));
    }

    let spec = SweepSpec {
        name,
        scenario_file,
        base,
        seed,
        controllers,
        grid,
        runs_per_point,
        random,
        positions,
    };
    if spec
        .grid_points()
        .checked_mul(spec.runs_per_point)
        .is_none_or(|n| n > MAX_RUNS)
    {
        return Err(in_file(
            file,
            format!("the sweep has more than {MAX_RUNS} runs; split it into several sweep files"),
        ));
    }
    Ok(spec)
}

/// The inline `[scenario]` table, parsed by the scenario crate; its errors point into the
/// sweep file.
fn inline_scenario(
    cx: &Ctx<'_>,
    document: &doc::Document,
    entries: &[Entry],
) -> Result<Scenario, ScenarioError> {
    let table = document
        .value
        .get("scenario")
        .and_then(toml::Value::as_table)
        .cloned()
        .unwrap_or_default();
    let text = toml::to_string(&table).map_err(|e| {
        in_file(
            cx.file,
            format!("the inline [scenario] cannot be read: {e}"),
        )
    })?;
    Scenario::from_toml_str_in(&text, cx.file.parent().unwrap_or(Path::new(""))).map_err(|e| {
        let at_key = matches!(e, ScenarioError::UnknownKey { .. });
        let pos = e
            .path()
            .and_then(|p| KeyPath::parse_any_keys(p).ok())
            .and_then(|p| doc::locate(entries, &p, at_key))
            .map(|span| cx.pos(&span));
        let e = e.relocated(pos);
        let prefix = if pos.is_some() { "" } else { "in [scenario]: " };
        in_file(cx.file, format!("{prefix}{e}"))
    })
}

fn controllers(cx: &Ctx<'_>, base: &Scenario, item: &Item) -> Result<Vec<usize>, ScenarioError> {
    let Node::Array(items) = &item.node else {
        return Err(cx.at(
            &item.span,
            "`controllers` must be a list of controller names",
        ));
    };
    if items.is_empty() {
        return Err(cx.at(
            &item.span,
            "`controllers` is empty: name at least one controller",
        ));
    }
    let names = base.controller_names();
    let mut out: Vec<usize> = Vec::new();
    for it in items {
        let Node::String(name) = &it.node else {
            return Err(cx.at(
                &it.span,
                "`controllers` must be a list of controller names (strings)",
            ));
        };
        let Some(i) = base.controller_index(name) else {
            let hint = did_you_mean(suggest(name, names.iter().copied()), || {
                format!(" (the scenario has: {})", names.join(", "))
            });
            return Err(cx.at(&it.span, format!("no controller named `{name}`{hint}")));
        };
        if out.contains(&i) {
            return Err(cx.at(&it.span, format!("controller `{name}` is listed twice")));
        }
        out.push(i);
    }
    Ok(out)
}

fn table_of<'a>(cx: &Ctx<'_>, e: &'a Entry, name: &str) -> Result<&'a [Entry], ScenarioError> {
    match &e.item.node {
        Node::Table(t) => Ok(t),
        other => Err(cx.at(
            &e.item.span,
            format!(
                "`{name}` must be a table ([{name}]), not {}",
                other.describe()
            ),
        )),
    }
}

/// A table that holds a value other than a table is a parameter (`{ uniform = [lo, hi] }`,
/// `{ linspace = […] }`, or a misspelling of one); a table of tables is a namespace of dotted
/// keys (`plant.m1 = …`).
fn is_parameter_table(node: &Node) -> bool {
    matches!(node, Node::Table(t) if t.iter().any(|e| !matches!(e.item.node, Node::Table(_))))
}

/// The leaves of a table as `(dotted path, entry)`: every value that is not a table, and the
/// tables for which `leaf` says so.
fn flatten<'a>(
    entries: &'a [Entry],
    prefix: &str,
    leaf: &dyn Fn(&Node) -> bool,
    out: &mut Vec<(String, &'a Entry)>,
) {
    for e in entries {
        let path = if prefix.is_empty() {
            e.key.clone()
        } else {
            format!("{prefix}.{}", e.key)
        };
        match &e.item.node {
            Node::Table(t) if !leaf(&e.item.node) => flatten(t, &path, leaf, out),
            _ => out.push((path, e)),
        }
    }
}

/// The numbers of a two- or three-element array, with `what` naming it in messages.
fn numbers(cx: &Ctx<'_>, item: &Item, what: &str) -> Result<Vec<f64>, ScenarioError> {
    let Node::Array(items) = &item.node else {
        return Err(cx.at(
            &item.span,
            format!(
                "{what} must be an array of numbers, not {}",
                item.node.describe()
            ),
        ));
    };
    items
        .iter()
        .map(|it| {
            it.node.as_f64().filter(|v| v.is_finite()).ok_or_else(|| {
                cx.at(
                    &it.span,
                    format!(
                        "{what}: expected a finite number, found {}",
                        it.node.describe()
                    ),
                )
            })
        })
        .collect()
}

fn grid_values(
    cx: &Ctx<'_>,
    path: &str,
    item: &Item,
) -> Result<Vec<(f64, Range<usize>)>, ScenarioError> {
    match &item.node {
        Node::Array(items) => {
            if items.is_empty() {
                return Err(cx.at(&item.span, format!("[grid] {path}: the list of values is empty")));
            }
            numbers(cx, item, &format!("[grid] {path}"))?;
            Ok(items
                .iter()
                .filter_map(|it| it.node.as_f64().map(|v| (v, it.span.clone())))
                .collect())
        }
        Node::Table(entries) => {
            if let Some(bad) = entries.iter().find(|e| e.key != "linspace") {
                return Err(cx.at(&bad.key_span, format!("[grid] {path}: unknown key `{}` (a grid key takes a list of values or {{ linspace = [first, last, count] }})", bad.key)));
            }
            let Some(lin) = entries.first() else {
                return Err(cx.at(&item.span, format!("[grid] {path}: empty table")));
            };
            let what = format!("[grid] {path}: linspace");
            let v = numbers(cx, &lin.item, &what)?;
            let [first, last, count] = v[..] else {
                return Err(cx.at(&lin.item.span, format!("{what} takes [first, last, count]")));
            };
            if count < 1.0 || count.fract() != 0.0 || count > 1e7 {
                return Err(cx.at(&lin.item.span, format!("{what}: the count must be a whole number ≥ 1, got {count}")));
            }
            #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)] // 1 ≤ count ≤ 1e7
            let n = count as usize;
            Ok((0..n)
                .map(|i| {
                    #[allow(clippy::cast_precision_loss)] // i < 1e7
                    let v = if i + 1 == n && n > 1 {
                        last
                    } else if n == 1 {
                        first
                    } else {
                        first + (last - first) * (i as f64) / ((n - 1) as f64)
                    };
                    (v, lin.item.span.clone())
                })
                .collect())
        }
        other => Err(cx.at(&item.span, format!("[grid] {path} must be a list of values or {{ linspace = [first, last, count] }}, not {}", other.describe()))),
    }
}

fn distribution(cx: &Ctx<'_>, path: &str, item: &Item) -> Result<Distribution, ScenarioError> {
    let expected = "a distribution: { uniform = [lo, hi] }, { normal = [mean, sd] } or { log_uniform = [lo, hi] }";
    let Node::Table(entries) = &item.node else {
        return Err(cx.at(
            &item.span,
            format!(
                "[monte_carlo] {path} must be {expected}, not {}",
                item.node.describe()
            ),
        ));
    };
    if let Some(bad) = entries
        .iter()
        .find(|e| !DISTRIBUTIONS.contains(&e.key.as_str()))
    {
        let hint = did_you_mean(suggest(&bad.key, DISTRIBUTIONS), || {
            format!(" ({path} must be {expected})")
        });
        return Err(cx.at(
            &bad.key_span,
            format!(
                "[monte_carlo] {path}: unknown distribution `{}`{hint}",
                bad.key
            ),
        ));
    }
    let [entry] = entries.as_slice() else {
        return Err(cx.at(
            &item.span,
            format!("[monte_carlo] {path}: give exactly one distribution"),
        ));
    };
    let what = format!("[monte_carlo] {path}: {}", entry.key);
    let v = numbers(cx, &entry.item, &what)?;
    let [a, b] = v[..] else {
        return Err(cx.at(&entry.item.span, format!("{what} takes two numbers")));
    };
    let bad = |m: String| Err(cx.at(&entry.item.span, format!("{what}: {m}")));
    match entry.key.as_str() {
        "uniform" if a < b => Ok(Distribution::Uniform { lo: a, hi: b }),
        "uniform" => bad(format!("[lo, hi] needs lo < hi, got [{a}, {b}]")),
        "normal" if b >= 0.0 => Ok(Distribution::Normal { mean: a, sd: b }),
        "normal" => bad(format!("[mean, sd] needs sd ≥ 0, got sd = {b}")),
        "log_uniform" if a > 0.0 && a < b => Ok(Distribution::LogUniform { lo: a, hi: b }),
        _ => bad(format!("[lo, hi] needs 0 < lo < hi, got [{a}, {b}]")),
    }
}

#[cfg(test)]
mod tests;
