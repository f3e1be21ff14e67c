//! Manifests: where the rows of a sweep or of one shard come from.
//!
//! Beside every runs file (`runs.csv`, `runs.shard-I-of-N.csv`) `tethys sweep` writes
//! `runs.manifest.json` (`runs.shard-I-of-N.manifest.json`). Its **identity** says which
//! sweep the rows belong to: the SHA-256 of the sweep file, of the resolved scenario (the
//! sweep's scenario with its `[set]` table and every `--set` override, written out as
//! `tethys run` writes `scenario.toml`, with the paths of the files it reads left out) and of
//! the content of every file the scenario reads (URDFs, hydro files), the seed, the run count, the controllers and the tool version.
//! Two shards belong to one sweep exactly when their identities are equal; `tethys sweep
//! merge` refuses anything else, naming the first difference. The rest of the manifest says
//! which shard it is and whether it is complete: the shard's run and row counts, and, once
//! complete, the SHA-256 of its runs file (so a truncated or edited file is caught too).
//!
//! A manifest is written before the first row (incomplete, with the host and process that
//! runs the shard), again when a signal stops the shard, and last when the runs file is in
//! place (complete). Each write replaces the file with one `rename`.

use crate::cli::Shard;
use crate::error::CliError;
use serde_json::{Value, json};
use sha2::{Digest, Sha256};
use std::path::{Path, PathBuf};

/// The value of the manifest's `format` key.
pub(crate) const FORMAT: &str = "tethys-sweep-manifest/1";

/// The SHA-256 of `bytes`, in lowercase hex.
pub(crate) fn sha256(bytes: &[u8]) -> String {
    format!("{:x}", Sha256::digest(bytes))
}

/// The scenario with the paths of the files it reads replaced by their roles (`/plant.urdf`,
/// …; absolute, as the TOML form writes paths absolute against the working folder), so that its hash depends on what the scenario says and not on where the files lie or
/// how the path to them was written; the files' contents are hashed on their own.
fn located_nowhere(scenario: &tethys_scenario::Scenario) -> tethys_scenario::Scenario {
    let mut s = scenario.clone();
    if let Some(u) = &mut s.plant.urdf {
        u.urdf = PathBuf::from("/plant.urdf");
        if let Some(h) = &mut u.hydro_file {
            *h = PathBuf::from("/plant.hydro_file");
        }
    }
    if let Some(n) = &mut s.nominal.urdf {
        *n = PathBuf::from("/nominal.urdf");
    }
    s
}

/// Which sweep a set of rows belongs to. Equal identities, and only those, merge.
#[derive(Clone, Debug, PartialEq, Eq)]
pub(crate) struct Identity {
    /// `tethys <version>`.
    pub(crate) tool: String,
    /// The sweep's name (informative).
    pub(crate) sweep: String,
    /// The sweep file as given (informative).
    pub(crate) sweep_file: String,
    /// The SHA-256 of the sweep file.
    pub(crate) sweep_file_sha256: String,
    /// The SHA-256 of the resolved scenario's TOML.
    pub(crate) scenario_sha256: String,
    /// The `--set` overrides as given (informative: their effect is in `scenario_sha256`).
    pub(crate) overrides: Vec<String>,
    /// Every file the scenario reads, with its SHA-256.
    pub(crate) files: Vec<(String, String)>,
    /// The seed of the Monte Carlo draws.
    pub(crate) seed: u64,
    /// The number of runs of the whole sweep.
    pub(crate) runs_total: u64,
    /// The controllers that run, by name.
    pub(crate) controllers: Vec<String>,
}

impl Identity {
    /// The identity of the sweep `spec`, read from `file` with the command line's overrides.
    pub(crate) fn of(
        spec: &super::spec::SweepSpec,
        file: &Path,
        overrides: &[crate::overrides::Override],
    ) -> Self {
        let hash_file =
            |p: &Path| std::fs::read(p).map_or_else(|e| format!("unreadable: {e}"), |b| sha256(&b));
        // The scenario file's meaning is in `scenario_sha256` (its bytes are not: a comment
        // or the spelling of a path does not make another sweep); the files it points to are
        // hashed by content.
        let mut paths: Vec<PathBuf> = Vec::new();
        if let Some(u) = &spec.base.plant.urdf {
            paths.push(u.urdf.clone());
            if let Some(h) = &u.hydro_file {
                paths.push(h.clone());
            }
        }
        if let Some(n) = &spec.base.nominal.urdf {
            paths.push(n.clone());
        }
        let files = paths
            .iter()
            .map(|p| (p.display().to_string(), hash_file(p)))
            .collect();
        Self {
            tool: format!("tethys {}", env!("CARGO_PKG_VERSION")),
            sweep: spec.name.clone(),
            sweep_file: file.display().to_string(),
            sweep_file_sha256: hash_file(file),
            scenario_sha256: sha256(located_nowhere(&spec.base).to_toml_string().as_bytes()),
            overrides: overrides.iter().map(|o| o.given.clone()).collect(),
            files,
            seed: spec.seed,
            runs_total: spec.runs(),
            controllers: spec
                .controller_names()
                .into_iter()
                .map(str::to_owned)
                .collect(),
        }
    }

    /// The first way `other` differs from `self`, as `<other's> instead of <self's>`, or
    /// `None` when both are the same sweep.
    pub(crate) fn difference(&self, other: &Self) -> Option<String> {
        let short = |h: &str| h.chars().take(12).collect::<String>();
        let list = |v: &[String]| {
            if v.is_empty() {
                "none".to_owned()
            } else {
                v.iter()
                    .map(|o| format!("`{o}`"))
                    .collect::<Vec<_>>()
                    .join(", ")
            }
        };
        if self.tool != other.tool {
            return Some(format!("made by {} instead of {}", other.tool, self.tool));
        }
        if self.sweep_file_sha256 != other.sweep_file_sha256 {
            return Some(format!(
                "another sweep file: `{}` (sha256 {}…) instead of `{}` ({}…)",
                other.sweep_file,
                short(&other.sweep_file_sha256),
                self.sweep_file,
                short(&self.sweep_file_sha256)
            ));
        }
        if self.seed != other.seed {
            return Some(format!("seed {} instead of {}", other.seed, self.seed));
        }
        if self.scenario_sha256 != other.scenario_sha256 {
            return Some(if self.overrides == other.overrides {
                format!(
                    "another scenario (sha256 {}… instead of {}…) with the same overrides ({}): \
                     was the scenario file edited between the shards?",
                    short(&other.scenario_sha256),
                    short(&self.scenario_sha256),
                    list(&self.overrides)
                )
            } else {
                format!(
                    "another scenario: overrides {} instead of {}",
                    list(&other.overrides),
                    list(&self.overrides)
                )
            });
        }
        // Files by content, in order: the same files read from another folder are the same.
        let hashes = |f: &[(String, String)]| f.iter().map(|(_, h)| h.clone()).collect::<Vec<_>>();
        if hashes(&self.files) != hashes(&other.files) {
            let at = self
                .files
                .iter()
                .zip(&other.files)
                .position(|(a, b)| a.1 != b.1);
            return Some(match at.and_then(|i| other.files.get(i)) {
                Some((path, _)) => {
                    format!("the file `{path}` differs (it was edited between the shards)")
                }
                None => format!(
                    "the scenario reads {} files instead of {}",
                    other.files.len(),
                    self.files.len()
                ),
            });
        }
        if self.runs_total != other.runs_total {
            return Some(format!(
                "{} runs instead of {}",
                other.runs_total, self.runs_total
            ));
        }
        if self.controllers != other.controllers {
            return Some(format!(
                "controllers {} instead of {}",
                list(&other.controllers),
                list(&self.controllers)
            ));
        }
        None
    }
}

/// A manifest: the identity, the shard, and how far it got.
#[derive(Clone, Debug, PartialEq, Eq)]
pub(crate) struct Manifest {
    /// Which sweep.
    pub(crate) identity: Identity,
    /// Which shard (`None`: the whole sweep, unsharded).
    pub(crate) shard: Option<Shard>,
    /// The runs of this shard.
    pub(crate) shard_runs: u64,
    /// The rows of this shard when complete (runs × controllers).
    pub(crate) rows_expected: u64,
    /// Whether the runs file is complete and in place.
    pub(crate) complete: bool,
    /// The rows written so far (all of them once complete).
    pub(crate) rows: u64,
    /// The name of the runs file (in the manifest's folder).
    pub(crate) runs_file: String,
    /// The SHA-256 of the complete runs file.
    pub(crate) runs_sha256: Option<String>,
    /// While incomplete: the host and process id that runs the shard.
    pub(crate) owner: Option<(String, u32)>,
    /// The command line that runs this shard (program first).
    pub(crate) argv: Vec<String>,
}

impl Manifest {
    /// The shard, with the unsharded sweep as shard 0 of 1.
    pub(crate) fn shard_or_whole(&self) -> Shard {
        self.shard.unwrap_or(Shard { index: 0, count: 1 })
    }

    /// The process of this host that is writing the shard, when the manifest is incomplete and
    /// names one that is alive.
    pub(crate) fn live_writer(&self) -> Option<u32> {
        let (host, pid) = self.owner.as_ref()?;
        (!self.complete && *host == crate::outdir::host() && crate::outdir::alive(*pid))
            .then_some(*pid)
    }

    /// The manifest as JSON (pretty, with a trailing newline).
    pub(crate) fn to_json(&self) -> String {
        let id = &self.identity;
        let files: Vec<Value> = id
            .files
            .iter()
            .map(|(p, h)| json!({"path": p, "sha256": h}))
            .collect();
        let note = match self.shard {
            Some(s) if self.shard_runs == 0 => Value::String(format!(
                "this shard has no runs: the sweep has {} runs and {} shards, and run r is in \
                 shard r mod {}",
                id.runs_total, s.count, s.count
            )),
            _ => Value::Null,
        };
        let v = json!({
            "format": FORMAT,
            "tool": id.tool,
            "sweep": id.sweep,
            "sweep_file": id.sweep_file,
            "sweep_file_sha256": id.sweep_file_sha256,
            "scenario_sha256": id.scenario_sha256,
            "overrides": id.overrides,
            "files_sha256": files,
            "seed": id.seed,
            "runs_total": id.runs_total,
            "controllers": id.controllers,
            "shard_index": self.shard.map(|s| s.index),
            "shard_count": self.shard.map(|s| s.count),
            "shard_runs": self.shard_runs,
            "rows_expected": self.rows_expected,
            "complete": self.complete,
            "rows": self.rows,
            "runs_file": self.runs_file,
            "runs_sha256": self.runs_sha256,
            "owner": self.owner.as_ref().map(|(h, p)| json!({"host": h, "pid": p})),
            "argv": self.argv,
            "note": note,
        });
        let mut text = serde_json::to_string_pretty(&v).unwrap_or_default();
        text.push('\n');
        text
    }

    /// Reads a manifest back.
    ///
    /// # Errors
    /// A message naming the key that is missing or of the wrong type.
    pub(crate) fn from_json(text: &str) -> Result<Self, String> {
        let v: Value = serde_json::from_str(text).map_err(|e| format!("not JSON: {e}"))?;
        if v.get("format").and_then(Value::as_str) != Some(FORMAT) {
            return Err(format!(
                "not a manifest of `tethys sweep` (no \"format\": \"{FORMAT}\")"
            ));
        }
        let str_of = |k: &str| {
            v.get(k)
                .and_then(Value::as_str)
                .map(str::to_owned)
                .ok_or_else(|| format!("the key `{k}` is missing or not a string"))
        };
        let u64_of = |k: &str| {
            v.get(k)
                .and_then(Value::as_u64)
                .ok_or_else(|| format!("the key `{k}` is missing or not a whole number"))
        };
        let strings = |k: &str| -> Result<Vec<String>, String> {
            v.get(k)
                .and_then(Value::as_array)
                .and_then(|a| a.iter().map(|x| x.as_str().map(str::to_owned)).collect())
                .ok_or_else(|| format!("the key `{k}` is missing or not a list of strings"))
        };
        let files = v
            .get("files_sha256")
            .and_then(Value::as_array)
            .and_then(|a| {
                a.iter()
                    .map(|f| {
                        let p = f.get("path")?.as_str()?;
                        let h = f.get("sha256")?.as_str()?;
                        Some((p.to_owned(), h.to_owned()))
                    })
                    .collect::<Option<Vec<_>>>()
            })
            .ok_or("the key `files_sha256` is missing or not a list of {path, sha256}")?;
        let shard = match (
            v.get("shard_index").and_then(Value::as_u64),
            v.get("shard_count").and_then(Value::as_u64),
        ) {
            (Some(index), Some(count)) if index < count => Some(Shard { index, count }),
            (None, None) => None,
            _ => return Err("`shard_index` and `shard_count` do not make a shard".to_owned()),
        };
        let owner = match v.get("owner") {
            Some(Value::Object(o)) => Some((
                o.get("host")
                    .and_then(Value::as_str)
                    .unwrap_or_default()
                    .to_owned(),
                o.get("pid")
                    .and_then(Value::as_u64)
                    .and_then(|p| u32::try_from(p).ok())
                    .unwrap_or(0),
            )),
            _ => None,
        };
        Ok(Self {
            identity: Identity {
                tool: str_of("tool")?,
                sweep: str_of("sweep")?,
                sweep_file: str_of("sweep_file")?,
                sweep_file_sha256: str_of("sweep_file_sha256")?,
                scenario_sha256: str_of("scenario_sha256")?,
                overrides: strings("overrides")?,
                files,
                seed: u64_of("seed")?,
                runs_total: u64_of("runs_total")?,
                controllers: strings("controllers")?,
            },
            shard,
            shard_runs: u64_of("shard_runs")?,
            rows_expected: u64_of("rows_expected")?,
            complete: v
                .get("complete")
                .and_then(Value::as_bool)
                .ok_or("the key `complete` is missing or not true/false")?,
            rows: u64_of("rows")?,
            runs_file: str_of("runs_file")?,
            runs_sha256: v
                .get("runs_sha256")
                .and_then(Value::as_str)
                .map(str::to_owned),
            owner,
            argv: strings("argv").unwrap_or_default(),
        })
    }

    /// Writes the manifest to `path` through `path.tmp-<pid>` and one rename.
    ///
    /// # Errors
    /// A [`CliError`] naming the file.
    pub(crate) fn write(&self, path: &Path) -> Result<(), CliError> {
        let tmp = path.with_extension(format!("json.tmp-{}", std::process::id()));
        std::fs::write(&tmp, self.to_json())
            .and_then(|()| std::fs::rename(&tmp, path))
            .map_err(|e| {
                let _ = std::fs::remove_file(&tmp);
                CliError::io("cannot write", path, &e)
            })
    }

    /// Reads the manifest at `path`: `Ok(None)` if there is none.
    ///
    /// # Errors
    /// A [`CliError`] naming the file if it exists but cannot be read or is not a manifest.
    pub(crate) fn read(path: &Path) -> Result<Option<Self>, CliError> {
        match std::fs::read_to_string(path) {
            Ok(text) => Self::from_json(&text)
                .map(Some)
                .map_err(|e| CliError::in_file(path, e)),
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => Ok(None),
            Err(e) => Err(CliError::io("cannot read", path, &e)),
        }
    }
}

/// The manifest's file name for the runs file `runs_name`: `runs.csv` → `runs.manifest.json`.
pub(crate) fn manifest_file_name(runs_name: &str) -> String {
    let stem = runs_name.strip_suffix(".csv").unwrap_or(runs_name);
    format!("{stem}.manifest.json")
}

/// The manifest beside the runs file `path`.
pub(crate) fn manifest_path(path: &Path) -> PathBuf {
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    path.with_file_name(manifest_file_name(&name))
}

#[cfg(test)]
mod tests;
