//! The tidy test: the rules of `docs/ARCHITECTURE.md` that the manifests and the file tree can
//! show, checked on every `cargo test --workspace` (they are unit tests of xtask).
//!
//! - **Dependency directions.** Each crate depends only on the internal crates that [`ALLOWED`]
//!   gives it (the table of the crate map), and every crate is in the table.
//! - **no_std component crates.** The crates of [`NO_STD`] say `no_std` without their `std`
//!   feature, and their dependencies keep it so: internal ones and the no_std-capable ones of
//!   [`NO_STD_CAPABLE`] with their default features off and without a `std` feature of their
//!   own; the std-only ones of [`STD_ONLY`] only as optional dependencies, behind features that
//!   turn on `std`; any other crate must first be classified here.
//! - **One integration binary per crate.** A crate's `tests/` holds `it/` (with `main.rs`),
//!   data folders ([`TEST_DATA_DIRS`]) and files that are not Rust; every `[[test]]` is
//!   `tests/it/main.rs`. The exceptions, with their reasons, are [`OWN_BINARIES`].
//! - **No file written below the binaries (A7).** Outside the crates of [`WRITERS`], no library
//!   source (unit-test files `tests.rs` aside) calls a file-writing function of [`WRITE_CALLS`].
//!
//! The checks are functions from manifests to violations, so that the unit tests below can show
//! that each of them fails on a manifest that breaks its rule.

use std::collections::BTreeSet;
use std::fs;
use std::path::{Path, PathBuf};

use toml::{Table, Value};

/// The internal crates each crate may depend on: `(crate, [dependencies], extra
/// [dev-dependencies])`. Keep it equal to "Dependency directions" in `docs/ARCHITECTURE.md`.
pub(crate) const ALLOWED: &[(&str, &[&str], &[&str])] = &[
    ("tethys-core", &[], &[]),
    ("tethys-plant", &["tethys-core"], &[]),
    ("tethys-surfaces", &["tethys-core"], &[]),
    ("tethys-observers", &["tethys-core", "tethys-plant"], &[]),
    (
        "tethys-controllers",
        &["tethys-core", "tethys-plant", "tethys-surfaces"],
        &[],
    ),
    (
        "tethys-gains",
        &["tethys-core", "tethys-surfaces", "tethys-controllers"],
        &[],
    ),
    (
        "tethys-sim",
        &[
            "tethys-core",
            "tethys-plant",
            "tethys-observers",
            "tethys-controllers",
        ],
        &["tethys-surfaces"],
    ),
    (
        "tethys-scenario",
        &[
            "tethys-core",
            "tethys-plant",
            "tethys-observers",
            "tethys-surfaces",
            "tethys-controllers",
            "tethys-sim",
        ],
        &[],
    ),
    (
        "tethys-plot",
        &["tethys-core", "tethys-sim"],
        &["tethys-controllers"],
    ),
    (
        "tethys-repro",
        &[
            "tethys-core",
            "tethys-sim",
            "tethys-scenario",
            "tethys-gains",
            "tethys-plot",
        ],
        &["tethys-controllers"],
    ),
    (
        "tethys-cli",
        &[
            "tethys-core",
            "tethys-sim",
            "tethys-scenario",
            "tethys-gains",
            "tethys-plot",
        ],
        &[],
    ),
    (
        "tethys",
        &[
            "tethys-core",
            "tethys-plant",
            "tethys-observers",
            "tethys-surfaces",
            "tethys-controllers",
        ],
        &["tethys-sim", "tethys-scenario", "tethys-repro"],
    ),
    ("xtask", &[], &[]),
    (
        "tethys-py",
        &[
            "tethys-core",
            "tethys-plant",
            "tethys-observers",
            "tethys-surfaces",
            "tethys-controllers",
            "tethys-sim",
            "tethys-scenario",
            "tethys-gains",
        ],
        &[],
    ),
    (
        "tethys-fuzz",
        &[
            "tethys-core",
            "tethys-plant",
            "tethys-gains",
            "tethys-scenario",
            "tethys-cli",
        ],
        &[],
    ),
];

/// The component crates that build without std.
pub(crate) const NO_STD: &[&str] = &[
    "tethys-core",
    "tethys-plant",
    "tethys-observers",
    "tethys-surfaces",
    "tethys-controllers",
];

/// External crates a no_std crate may use, and whether their default features must be off
/// (`nalgebra`, `thiserror` and `serde` turn on std by default; `libm` has no std).
pub(crate) const NO_STD_CAPABLE: &[(&str, bool)] = &[
    ("libm", false),
    ("nalgebra", true),
    ("thiserror", true),
    ("serde", true),
];

/// External crates that need std: a no_std crate has them only as optional dependencies.
pub(crate) const STD_ONLY: &[&str] = &[
    "serde_json",
    "toml",
    "csv",
    "clap",
    "plotters",
    "roxmltree",
    "rayon",
    "sha2",
    "indicatif",
    "signal-hook",
    "criterion",
    "proptest",
    "approx",
    "pyo3",
    "numpy",
];

/// Folders of data beside `tests/it/`.
pub(crate) const TEST_DATA_DIRS: &[&str] = &["fixtures", "golden", "data", "proptest-regressions"];

/// Test files that are a binary of their own: `(crate, path, why)`.
pub(crate) const OWN_BINARIES: &[(&str, &str, &str)] = &[(
    "tethys-sim",
    "tests/alloc.rs",
    "installs a counting global allocator, which needs a process of its own",
)];

/// The crates that write files: the binaries' crates (A7).
pub(crate) const WRITERS: &[&str] = &["tethys-cli", "tethys-repro", "xtask", "tethys-fuzz"];

/// What writes, creates, moves or removes files.
pub(crate) const WRITE_CALLS: &[&str] = &[
    "fs::write",
    "File::create",
    "fs::create_dir",
    "fs::copy",
    "fs::rename",
    "fs::remove_",
    "OpenOptions",
];

/// The lines of one source file (`path` relative to its crate) that write files, outside
/// comments.
pub(crate) fn write_violations(name: &str, path: &str, text: &str) -> Vec<String> {
    text.lines()
        .enumerate()
        .filter(|(_, line)| !line.trim_start().starts_with("//"))
        .filter_map(|(i, line)| {
            let call = WRITE_CALLS.iter().find(|c| line.contains(*c))?;
            Some(format!(
                "{name}: {path}:{}: `{call}`: no I/O below the binaries (A7); return the text \
                 and let tethys-cli or tethys-repro write it",
                i + 1
            ))
        })
        .collect()
}

/// The lines of one source file that open a unit-test module inline (`mod tests { … }`):
/// unit tests sit in `src/<module>/tests.rs`, so that a module's file is its code alone.
pub(crate) fn inline_test_violations(name: &str, path: &str, text: &str) -> Vec<String> {
    text.lines()
        .enumerate()
        .filter(|(_, line)| {
            let line = line.trim_start();
            line.starts_with("mod tests {") || line.starts_with("pub(crate) mod tests {")
        })
        .map(|(i, _)| {
            format!(
                "{name}: {path}:{}: an inline `mod tests {{`: move it to the module's tests.rs \
                 (`#[cfg(test)] mod tests;`)",
                i + 1
            )
        })
        .collect()
}

pub(crate) fn rust_sources(dir: &Path, out: &mut Vec<PathBuf>) {
    let Ok(entries) = fs::read_dir(dir) else {
        return;
    };
    for e in entries {
        let path = e.expect("src entry").path();
        if path.is_dir() {
            rust_sources(&path, out);
        } else if path.extension().is_some_and(|x| x == "rs") {
            out.push(path);
        }
    }
}

/// A crate's manifest and folder.
pub(crate) struct Crate {
    pub(crate) name: String,
    pub(crate) dir: PathBuf,
    pub(crate) manifest: Table,
}

fn read_toml(path: &Path) -> Table {
    let text = fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    toml::from_str(&text).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

fn package_name(manifest: &Table) -> Option<String> {
    Some(manifest.get("package")?.get("name")?.as_str()?.to_owned())
}

/// The root crate, every `crates/*` crate (the excluded `tethys-py` too), xtask and `fuzz/`.
pub(crate) fn crates(root: &Path) -> Vec<Crate> {
    let mut dirs = vec![root.to_path_buf(), root.join("xtask"), root.join("fuzz")];
    let mut members: Vec<PathBuf> = fs::read_dir(root.join("crates"))
        .expect("crates/")
        .map(|e| e.expect("crates/ entry").path())
        .filter(|p| p.join("Cargo.toml").is_file())
        .collect();
    members.sort();
    dirs.extend(members);
    dirs.into_iter()
        .filter(|d| d.join("Cargo.toml").is_file())
        .map(|dir| {
            let manifest = read_toml(&dir.join("Cargo.toml"));
            let name = package_name(&manifest)
                .unwrap_or_else(|| panic!("{}: no package name", dir.display()));
            Crate {
                name,
                dir,
                manifest,
            }
        })
        .collect()
}

/// One dependency of a manifest, with `workspace = true` resolved.
#[derive(Debug)]
pub(crate) struct Dep {
    /// `dependencies`, `dev-dependencies`, `build-dependencies`, or a `target.…` one.
    pub(crate) section: String,
    /// The key in the manifest.
    pub(crate) key: String,
    /// The package (the key, or its `package = …`).
    pub(crate) package: String,
    pub(crate) optional: bool,
    pub(crate) default_features: bool,
    pub(crate) features: Vec<String>,
}

impl Dep {
    fn is_dev(&self) -> bool {
        self.section.ends_with("dev-dependencies")
    }

    fn is_normal(&self) -> bool {
        self.section.ends_with("dependencies")
            && !self.is_dev()
            && !self.section.ends_with("build-dependencies")
    }
}

fn strings(v: Option<&Value>) -> Vec<String> {
    v.and_then(Value::as_array)
        .map(|a| {
            a.iter()
                .filter_map(|x| x.as_str().map(str::to_owned))
                .collect()
        })
        .unwrap_or_default()
}

/// Every dependency of `manifest`; `workspace` is the root manifest's `[workspace.dependencies]`.
pub(crate) fn dependencies(manifest: &Table, workspace: &Table) -> Vec<Dep> {
    let mut sections: Vec<(String, &Table)> = Vec::new();
    for s in ["dependencies", "dev-dependencies", "build-dependencies"] {
        if let Some(t) = manifest.get(s).and_then(Value::as_table) {
            sections.push((s.to_owned(), t));
        }
    }
    if let Some(targets) = manifest.get("target").and_then(Value::as_table) {
        for (target, t) in targets {
            for s in ["dependencies", "dev-dependencies", "build-dependencies"] {
                if let Some(d) = t.get(s).and_then(Value::as_table) {
                    sections.push((format!("target.{target}.{s}"), d));
                }
            }
        }
    }
    let mut out = Vec::new();
    for (section, table) in sections {
        for (key, spec) in table {
            let inline = spec.as_table();
            let from_workspace = inline
                .and_then(|t| t.get("workspace"))
                .and_then(Value::as_bool)
                .unwrap_or(false);
            let base = if from_workspace {
                workspace.get(key)
            } else {
                Some(spec)
            };
            let base_table = base.and_then(Value::as_table);
            let get_bool = |t: Option<&Table>, k: &str| t.and_then(|t| t.get(k)?.as_bool());
            let package = base_table
                .and_then(|t| t.get("package")?.as_str())
                .or_else(|| inline.and_then(|t| t.get("package")?.as_str()))
                .unwrap_or(key)
                .to_owned();
            let mut features = strings(base_table.and_then(|t| t.get("features")));
            if from_workspace {
                features.extend(strings(inline.and_then(|t| t.get("features"))));
            }
            out.push(Dep {
                section: section.clone(),
                key: key.clone(),
                package,
                optional: get_bool(inline, "optional").unwrap_or(false),
                // Cargo takes the workspace's `default-features`; an inline `false` cannot
                // turn off defaults the workspace turns on.
                default_features: get_bool(base_table, "default-features").unwrap_or(true),
                features,
            });
        }
    }
    out
}

fn is_internal(package: &str) -> bool {
    package == "tethys" || package.starts_with("tethys-") || package == "xtask"
}

/// Dependencies on internal crates that [`ALLOWED`] does not give `name`.
pub(crate) fn direction_violations(name: &str, deps: &[Dep]) -> Vec<String> {
    let Some((_, normal, dev)) = ALLOWED.iter().find(|(c, _, _)| *c == name) else {
        return vec![format!(
            "{name} is not in the tidy test's table ALLOWED: add it with the crates it may \
             depend on, and to the crate map of docs/ARCHITECTURE.md"
        )];
    };
    deps.iter()
        .filter(|d| is_internal(&d.package) && d.package != name)
        .filter(|d| {
            !(normal.contains(&d.package.as_str())
                || d.is_dev() && dev.contains(&d.package.as_str()))
        })
        .map(|d| {
            format!(
                "{name} depends on {} ([{}]), which the dependency directions of \
                 docs/ARCHITECTURE.md do not allow (tidy table ALLOWED)",
                d.package, d.section
            )
        })
        .collect()
}

/// The features `feature` turns on in its own crate, itself included.
fn feature_closure(features: &Table, feature: &str) -> BTreeSet<String> {
    let mut seen = BTreeSet::new();
    let mut todo = vec![feature.to_owned()];
    while let Some(f) = todo.pop() {
        if !seen.insert(f.clone()) {
            continue;
        }
        for item in strings(features.get(&f)) {
            if features.contains_key(&item) {
                todo.push(item);
            }
        }
    }
    seen
}

/// Whether the feature item `item` (`dep:x`, `x`, `x/f`, `x?/f`) turns on the dependency `key`.
fn enables(item: &str, key: &str) -> bool {
    let name = item.strip_prefix("dep:").unwrap_or(item);
    let name = name.split('/').next().unwrap_or(name);
    name.trim_end_matches('?') == key && !item.contains("?/")
}

/// What in a no_std crate's manifest (and its `src/lib.rs`, if given) would make it need std.
pub(crate) fn no_std_violations(
    name: &str,
    manifest: &Table,
    deps: &[Dep],
    lib_rs: Option<&str>,
) -> Vec<String> {
    let mut out = Vec::new();
    let empty = Table::new();
    let features = manifest
        .get("features")
        .and_then(Value::as_table)
        .unwrap_or(&empty);
    if !features.contains_key("std") {
        out.push(format!("{name} is no_std but has no `std` feature"));
    }
    if let Some(lib) = lib_rs
        && !lib.contains("#![cfg_attr(not(feature = \"std\"), no_std)]")
        && !lib.contains("#![no_std]")
    {
        out.push(format!(
            "{name}/src/lib.rs does not say `#![cfg_attr(not(feature = \"std\"), no_std)]`"
        ));
    }
    for d in deps.iter().filter(|d| d.is_normal()) {
        let what = format!("{name}: [{}] {}", d.section, d.key);
        let std_feature = d.features.iter().any(|f| f == "std");
        if is_internal(&d.package) || NO_STD_CAPABLE.iter().any(|(c, _)| *c == d.package) {
            let must_disable = is_internal(&d.package)
                || NO_STD_CAPABLE
                    .iter()
                    .any(|(c, off)| *c == d.package && *off);
            if must_disable && d.default_features && !d.optional {
                out.push(format!(
                    "{what} keeps its default features (std): give it `default-features = false` \
                     (in [workspace.dependencies] for `workspace = true`)"
                ));
            }
            if std_feature && !d.optional {
                out.push(format!(
                    "{what} turns on its `std` feature: do it from this crate's `std` feature \
                     (`\"{}/std\"`) instead",
                    d.key
                ));
            }
        } else if STD_ONLY.contains(&d.package.as_str()) {
            if !d.optional {
                out.push(format!(
                    "{what} needs std: make it `optional = true`, behind a feature that turns on `std`"
                ));
                continue;
            }
            for (feature, items) in features {
                let turns_on = strings(Some(items)).iter().any(|i| enables(i, &d.key));
                if turns_on && !feature_closure(features, feature).contains("std") {
                    out.push(format!(
                        "{what} needs std, but feature `{feature}` turns it on without `std`"
                    ));
                }
            }
        } else {
            out.push(format!(
                "{what}: {} is not classified; add it to NO_STD_CAPABLE or STD_ONLY in the tidy test",
                d.package
            ));
        }
    }
    out
}

/// Integration-test binaries other than `tests/it/main.rs` (and [`OWN_BINARIES`]).
pub(crate) fn test_layout_violations(krate: &Crate) -> Vec<String> {
    let name = &krate.name;
    let own = |path: &str| OWN_BINARIES.iter().any(|(c, p, _)| c == name && *p == path);
    let mut out = Vec::new();
    for t in krate
        .manifest
        .get("test")
        .and_then(Value::as_array)
        .into_iter()
        .flatten()
    {
        let path = t.get("path").and_then(Value::as_str).unwrap_or("(no path)");
        if path != "tests/it/main.rs" && !own(path) {
            out.push(format!(
                "{name}: [[test]] {path} is a second integration binary: make it a module of \
                 tests/it/main.rs"
            ));
        }
    }
    let tests = krate.dir.join("tests");
    let Ok(entries) = fs::read_dir(&tests) else {
        return out;
    };
    let mut entries: Vec<_> = entries.map(|e| e.expect("tests/ entry").path()).collect();
    entries.sort();
    for path in entries {
        let file = path
            .file_name()
            .and_then(|f| f.to_str())
            .unwrap_or_default()
            .to_owned();
        let rel = format!("tests/{file}");
        if path.is_dir() {
            if file == "it" {
                if !path.join("main.rs").is_file() {
                    out.push(format!("{name}: tests/it/ has no main.rs"));
                }
            } else if !TEST_DATA_DIRS.contains(&file.as_str()) {
                let what = if path.join("main.rs").is_file() {
                    "is a second integration binary (it has a main.rs)"
                } else {
                    "is neither it/ nor a data folder"
                };
                out.push(format!(
                    "{name}: {rel}/ {what}: move its tests into tests/it/ (data folders: {TEST_DATA_DIRS:?})"
                ));
            }
        } else if file.ends_with(".rs") && !own(&rel) {
            out.push(format!(
                "{name}: {rel} is a second integration binary: make it a module of tests/it/main.rs"
            ));
        }
    }
    out
}

#[cfg(test)]
mod tests;
