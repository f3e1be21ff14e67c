//! `tethys sweep status`: the shards of an output folder, from their manifests and the plan.
//!
//! A shard is **complete** when its manifest says so and its runs file is there,
//! **incomplete** when it has a manifest but is not complete (stopped by a signal or a kill,
//! or still running), and **missing** when it has none (it never started). The shard count
//! comes from the manifests, or from the plan (`slurm/plan.json`, `parallel/plan.json`) when
//! no shard has started. The resubmit command is the plan's (`bash …/slurm/submit.sh 1,3`), or
//! the shards' own command lines with the index put in.

use super::manifest::Manifest;
use super::plan::shell_quote;
use super::{runs_file_name, shard_of_file};
use crate::cli::{Shard, StatusArgs};
use crate::error::CliError;
use crate::ui::Ui;
use std::path::{Path, PathBuf};

/// Where one shard stands.
#[derive(Clone, Debug, PartialEq, Eq)]
pub(crate) enum State {
    /// Complete, with this many rows.
    Complete,
    /// Started but not complete: the rows in its partial file, and whether a live process
    /// of this host is writing it.
    Incomplete {
        /// The data lines of its partial runs file.
        rows: u64,
        /// The rows it has when complete.
        of: u64,
        /// A live process of this host is writing it.
        running: bool,
    },
    /// Never started (no manifest).
    Missing,
}

/// The shards of one output folder.
#[derive(Debug)]
pub(crate) struct Folder {
    dir: PathBuf,
    count: u64,
    /// The manifest of each shard that has one, and its state, by index.
    shards: Vec<(State, Option<Manifest>)>,
    /// `slurm/submit.sh` or `parallel/run.sh`, when a plan wrote one.
    plan_script: Option<(PathBuf, &'static str)>,
}

/// The shard count of a plan folder's `plan.json`.
fn plan_count(dir: &Path) -> Option<(u64, PathBuf, &'static str)> {
    for (sub, script, kind) in [
        ("slurm", "submit.sh", "slurm"),
        ("parallel", "run.sh", "parallel"),
    ] {
        let Ok(text) = std::fs::read_to_string(dir.join(sub).join("plan.json")) else {
            continue;
        };
        let v: Option<serde_json::Value> = serde_json::from_str(&text).ok();
        if let Some(n) = v.and_then(|v| v.get("shards").and_then(serde_json::Value::as_u64)) {
            return Some((n, dir.join(sub).join(script), kind));
        }
    }
    None
}

/// Reads the shards of `dir`.
///
/// # Errors
/// No shards and no plan, shards of different counts or of different sweeps, an unreadable
/// manifest.
pub(crate) fn scan(dir: &Path) -> Result<Folder, CliError> {
    let read = |e: std::io::Error| CliError::io("cannot read the folder", dir, &e);
    let mut found: Vec<(Shard, Manifest, PathBuf)> = Vec::new();
    for e in std::fs::read_dir(dir).map_err(read)? {
        let name = e.map_err(read)?.file_name().to_string_lossy().into_owned();
        let Some(stem) = name.strip_suffix(".manifest.json") else {
            continue;
        };
        let Some(shard) = shard_of_file(Path::new(&format!("{stem}.csv"))) else {
            continue;
        };
        let path = dir.join(&name);
        let Some(m) = Manifest::read(&path)? else {
            continue;
        };
        if m.shard != Some(shard) {
            return Err(CliError::in_file(
                &path,
                "its name and the shard it records differ (was it renamed?)",
            ));
        }
        found.push((shard, m, path));
    }
    found.sort_by_key(|(s, _, _)| (s.count, s.index));
    let plan = plan_count(dir);
    let mut counts: Vec<u64> = found.iter().map(|(s, _, _)| s.count).collect();
    counts.extend(plan.as_ref().map(|(n, _, _)| *n));
    counts.sort_unstable();
    counts.dedup();
    let count = match counts.as_slice() {
        [] => {
            return Err(CliError::input(format!(
                "`{}` holds no shards of `tethys sweep` (no runs.shard-I-of-N.manifest.json) and no plan",
                dir.display()
            )));
        }
        [n] => *n,
        many => {
            let list: Vec<String> = many.iter().map(u64::to_string).collect();
            return Err(CliError::input(format!(
                "`{}` holds shards of different shard counts ({}): one sweep's shards have one \
                 count; move the others to another folder",
                dir.display(),
                list.join(" and ")
            )));
        }
    };
    if let Some((_, first, first_path)) = found.first() {
        for (_, m, path) in &found[1..] {
            if let Some(d) = first.identity.difference(&m.identity) {
                return Err(CliError::in_file(
                    path,
                    format!(
                        "it is a shard of another sweep than `{}`: {d}; one folder holds one \
                         sweep's shards",
                        first_path.display()
                    ),
                ));
            }
        }
    }
    let mut shards: Vec<(State, Option<Manifest>)> = Vec::new();
    for index in 0..count {
        let shard = Shard { index, count };
        let Some((_, m, _)) = found.iter().find(|(s, _, _)| *s == shard) else {
            shards.push((State::Missing, None));
            continue;
        };
        let runs_file = dir.join(runs_file_name(Some(shard)));
        let state = if m.complete && runs_file.is_file() {
            State::Complete
        } else {
            let partial = dir.join(super::partial_runs_file_name(&runs_file_name(Some(shard))));
            let rows = std::fs::read(&partial).map_or(0, |b| {
                (b.iter().filter(|c| **c == b'\n').count() as u64).saturating_sub(1)
            });
            let running = m.live_writer().is_some();
            State::Incomplete {
                rows,
                of: m.rows_expected,
                running,
            }
        };
        shards.push((state, Some(m.clone())));
    }
    Ok(Folder {
        dir: dir.to_path_buf(),
        count,
        shards,
        plan_script: plan.map(|(_, s, k)| (s, k)),
    })
}

/// `1,3,5-9`: Slurm's array index list.
pub(crate) fn index_list(indices: &[u64]) -> String {
    let mut parts: Vec<String> = Vec::new();
    let mut i = 0;
    while i < indices.len() {
        let start = indices[i];
        let mut end = start;
        while i + 1 < indices.len() && indices[i + 1] == end + 1 {
            i += 1;
            end += 1;
        }
        parts.push(if end == start {
            start.to_string()
        } else {
            format!("{start}-{end}")
        });
        i += 1;
    }
    parts.join(",")
}

impl Folder {
    /// Whether every shard is complete.
    pub(crate) fn all_complete(&self) -> bool {
        self.shards.iter().all(|(s, _)| *s == State::Complete)
    }

    /// The runs files of the complete shards, by index.
    pub(crate) fn complete_files(&self) -> Vec<PathBuf> {
        (0..self.count)
            .zip(&self.shards)
            .filter(|(_, (s, _))| *s == State::Complete)
            .map(|(index, _)| {
                self.dir.join(runs_file_name(Some(Shard {
                    index,
                    count: self.count,
                })))
            })
            .collect()
    }

    fn indices(&self, keep: impl Fn(&State) -> bool) -> Vec<u64> {
        (0..self.count)
            .zip(&self.shards)
            .filter(|(_, (s, _))| keep(s))
            .map(|(i, _)| i)
            .collect()
    }

    /// The shards that are not complete.
    fn not_complete(&self) -> Vec<u64> {
        self.indices(|s| *s != State::Complete)
    }

    /// The commands that resubmit the shards `indices` (one per line).
    pub(crate) fn resubmit(&self, indices: &[u64]) -> Vec<String> {
        let absolute = |p: &Path| std::path::absolute(p).unwrap_or_else(|_| p.to_path_buf());
        match &self.plan_script {
            Some((script, "slurm")) => vec![format!(
                "bash {} {}",
                shell_quote(&absolute(script).to_string_lossy()),
                index_list(indices)
            )],
            Some((script, _)) => vec![format!(
                "bash {}",
                shell_quote(&absolute(script).to_string_lossy())
            )],
            None => {
                let Some(argv) = self
                    .shards
                    .iter()
                    .find_map(|(_, m)| m.as_ref().map(|m| m.argv.clone()))
                    .filter(|a| !a.is_empty())
                else {
                    return Vec::new();
                };
                indices
                    .iter()
                    .map(|i| {
                        let mut words = argv.clone();
                        let mut next_is_shard = false;
                        for w in &mut words {
                            if next_is_shard {
                                *w = format!("{i}/{}", self.count);
                                next_is_shard = false;
                            } else if w == "--shard" {
                                next_is_shard = true;
                            } else if w.starts_with("--shard=") {
                                *w = format!("--shard={i}/{}", self.count);
                            }
                        }
                        words
                            .iter()
                            .map(|w| shell_quote(w))
                            .collect::<Vec<_>>()
                            .join(" ")
                    })
                    .collect()
            }
        }
    }

    /// The table that `tethys sweep status` prints.
    pub(crate) fn report(&self) -> String {
        let mut out = String::new();
        let first = self.shards.iter().find_map(|(_, m)| m.as_ref());
        match first {
            Some(m) => out.push_str(&format!(
                "sweep `{}` (seed {}, {} runs × {} controllers) in `{}`: {} shards\n",
                m.identity.sweep,
                m.identity.seed,
                m.identity.runs_total,
                m.identity.controllers.len(),
                self.dir.display(),
                self.count
            )),
            None => out.push_str(&format!(
                "`{}`: {} shards planned, none started\n",
                self.dir.display(),
                self.count
            )),
        }
        let line = |what: &str, ids: &[u64], extra: String| {
            let list = if ids.is_empty() {
                "none".to_owned()
            } else {
                index_list(ids)
            };
            format!("  {what:<11} {:>5}  {list}{extra}\n", ids.len())
        };
        let complete = self.indices(|s| *s == State::Complete);
        let incomplete = self.indices(|s| matches!(s, State::Incomplete { .. }));
        let missing = self.indices(|s| *s == State::Missing);
        out.push_str(&line("complete", &complete, String::new()));
        let details: Vec<String> = (0..self.count)
            .zip(&self.shards)
            .filter_map(|(i, (s, _))| match s {
                State::Incomplete { rows, of, running } => Some(format!(
                    "{i}: {rows} of {of} rows{}",
                    if *running { ", running" } else { "" }
                )),
                _ => None,
            })
            .take(10)
            .collect();
        let extra = if details.is_empty() {
            String::new()
        } else {
            format!(" ({})", details.join("; "))
        };
        out.push_str(&line("incomplete", &incomplete, extra));
        out.push_str(&line("missing", &missing, String::new()));
        let todo = self.not_complete();
        if todo.is_empty() {
            out.push_str(&format!(
                "every shard is complete; merge with: tethys sweep merge {}\n",
                shell_quote(&self.dir.to_string_lossy())
            ));
        } else {
            for c in self.resubmit(&todo) {
                out.push_str(&format!("resubmit: {c}\n"));
            }
        }
        out
    }

    /// The one-line error for a folder whose shards are not all complete.
    pub(crate) fn not_complete_message(&self) -> String {
        let todo = self.not_complete();
        let incomplete = self.indices(|s| matches!(s, State::Incomplete { .. }));
        let missing = self.indices(|s| *s == State::Missing);
        let named = |what: &str, ids: &[u64]| {
            (!ids.is_empty()).then(|| format!("{what} {}", index_list(ids)))
        };
        let which: Vec<String> = [
            named("incomplete:", &incomplete),
            named("missing:", &missing),
        ]
        .into_iter()
        .flatten()
        .collect();
        let resubmit = self.resubmit(&todo);
        let how = match resubmit.as_slice() {
            [] => String::new(),
            [one] => format!("; resubmit them with: {one}"),
            many => format!("; resubmit them with: {}", many.join(" ; ")),
        };
        format!(
            "{} of the {} shards of `{}` {} not complete ({}){how}",
            todo.len(),
            self.count,
            self.dir.display(),
            if todo.len() == 1 { "is" } else { "are" },
            which.join(", ")
        )
    }
}

/// `tethys sweep status DIR`.
///
/// # Errors
/// As [`scan`], and (exit status 1) when a shard is not complete.
pub(crate) fn status(args: &StatusArgs, ui: Ui) -> Result<(), CliError> {
    let folder = scan(&args.dir)?;
    ui.print(&folder.report());
    if folder.all_complete() {
        Ok(())
    } else {
        Err(CliError::input(folder.not_complete_message()))
    }
}

#[cfg(test)]
mod tests;
