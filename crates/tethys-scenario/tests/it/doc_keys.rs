//! `docs/scenarios.md` documents every key the scenario schema accepts, and no key it doesn't.
//!
//! The accepted keys come from the parser itself: a key `zz_probe` put into a table is refused
//! with the list of the keys that table has (serde's own field list, and the keys common to
//! every kind for a table whose keys depend on its `kind`), and a key is a table of its own when
//! a probe inside it is refused the same way. Where a table needs a `kind`, the probe is made
//! with each kind the parser names for `kind = "zz_probe"`, and the table's keys are those of
//! all its kinds. The documented keys are the
//! backticked names in the first column of the `| key | … |` tables of the page, under the
//! heading that names their table (`` ## `[plant]` ``, `` ### `[[plant.hydro]]` ``; "Top level"
//! for the file's own keys; a heading without a table belongs to the one above it). A key
//! written as a table, `` `[controllers.surface]` ``, is the key `surface` of `controllers`.

use std::collections::{BTreeMap, BTreeSet};
use tethys_scenario::{Scenario, ScenarioError};

const PROBE: &str = "zz_probe";

/// One step of a key path: a key, holding a table or an array of tables, of a given `kind`.
#[derive(Clone, Debug)]
struct Step {
    key: String,
    array: bool,
    kind: Option<String>,
}

/// The TOML document with the probe in the table at `path`.
fn probe_document(path: &[Step]) -> String {
    let mut inner = format!("{PROBE} = 1");
    for step in path.iter().rev() {
        let body = match &step.kind {
            Some(kind) => format!("kind = \"{kind}\", {inner}"),
            None => inner,
        };
        let table = format!("{{ {body} }}");
        let value = if step.array {
            format!("[{table}]")
        } else {
            table
        };
        inner = format!("{} = {value}", step.key);
    }
    format!("{inner}\n")
}

/// The key path of the table at `path[..=last]` as errors write it (`controllers[0].surface`).
fn rendered(path: &[Step], last: usize) -> String {
    path[..=last]
        .iter()
        .map(|s| format!("{}{}", s.key, if s.array { "[0]" } else { "" }))
        .collect::<Vec<_>>()
        .join(".")
}

/// The keys of the table at `path`, or `None` if there is no table there. Where a table on the
/// way needs a `kind`, the keys of every kind.
fn keys_at(path: &[Step]) -> Option<BTreeSet<String>> {
    match Scenario::from_toml_str(&probe_document(path)) {
        Err(ScenarioError::UnknownKey { path, expected, .. })
            if path.ends_with(PROBE) && !expected.is_empty() =>
        {
            Some(expected.into_iter().collect())
        }
        Err(ScenarioError::MissingKey { path: missing, .. }) => {
            let at = (0..path.len()).find(|&j| missing == format!("{}.kind", rendered(path, j)))?;
            let mut with_kind = path.to_vec();
            with_kind[at].kind = Some(PROBE.to_owned());
            let Err(ScenarioError::UnknownValue {
                expected: kinds, ..
            }) = Scenario::from_toml_str(&probe_document(&with_kind))
            else {
                return None;
            };
            let mut keys: Option<BTreeSet<String>> = None;
            for kind in kinds {
                with_kind[at].kind = Some(kind);
                if let Some(k) = keys_at(&with_kind) {
                    keys.get_or_insert_default().extend(k);
                }
            }
            keys
        }
        _ => None,
    }
}

/// `plant.hydro.cylinders`: a table's name as the page writes it, without indices.
fn name(path: &[Step]) -> String {
    path.iter()
        .map(|s| s.key.as_str())
        .collect::<Vec<_>>()
        .join(".")
}

/// Every table of the schema with its keys. A table with the keys of one that contains it
/// (`reference.joints`: each entry is a signal) is that table again and is not listed.
fn accepted(
    path: &mut Vec<Step>,
    ancestors: &mut Vec<BTreeSet<String>>,
    out: &mut BTreeMap<String, BTreeSet<String>>,
) {
    let keys = keys_at(path).unwrap_or_else(|| panic!("no table at `{}`", name(path)));
    if ancestors.contains(&keys) {
        return;
    }
    out.insert(name(path), keys.clone());
    ancestors.push(keys.clone());
    for key in &keys {
        for array in [false, true] {
            path.push(Step {
                key: key.clone(),
                array,
                kind: None,
            });
            let is_table = keys_at(path).is_some();
            if is_table {
                accepted(path, ancestors, out);
            }
            path.pop();
            if is_table {
                break;
            }
        }
    }
    ancestors.pop();
}

fn schema_keys() -> BTreeMap<String, BTreeSet<String>> {
    let mut out = BTreeMap::new();
    accepted(&mut Vec::new(), &mut Vec::new(), &mut out);
    out
}

/// The backticked words of `text`.
fn backticked(text: &str) -> impl Iterator<Item = &str> {
    text.split('`').skip(1).step_by(2)
}

/// The tables a heading names: its backticked `[a.b]` or `[[a.b]]`, `""` for "Top level".
fn heading_tables(heading: &str) -> Vec<String> {
    if heading == "Top level" {
        return vec![String::new()];
    }
    backticked(heading)
        .filter(|w| w.starts_with('['))
        .map(|w| w.trim_matches(|c| c == '[' || c == ']').to_owned())
        .collect()
}

/// The keys the page documents, by table.
fn documented_keys(page: &str) -> BTreeMap<String, BTreeSet<String>> {
    let mut out: BTreeMap<String, BTreeSet<String>> = BTreeMap::new();
    // The open headings: (level, the tables of the nearest one that names some).
    let mut headings: Vec<(usize, Vec<String>)> = Vec::new();
    let mut in_key_table = false;
    let mut in_code = false;
    for line in page.lines() {
        if line.starts_with("```") {
            in_code = !in_code;
            continue;
        }
        if in_code {
            continue;
        }
        let level = line.chars().take_while(|&c| c == '#').count();
        if level > 0 && line[level..].starts_with(' ') {
            headings.retain(|(l, _)| *l < level);
            let mut tables = heading_tables(line[level..].trim());
            if tables.is_empty() {
                tables = headings.last().map(|(_, t)| t.clone()).unwrap_or_default();
            }
            headings.push((level, tables));
            in_key_table = false;
            continue;
        }
        let Some(row) = line.trim().strip_prefix('|') else {
            in_key_table = false;
            continue;
        };
        let first = row.split('|').next().unwrap_or_default().trim();
        if first == "key" {
            in_key_table = true;
            continue;
        }
        if !in_key_table || first.starts_with("---") {
            continue;
        }
        let tables = headings
            .last()
            .map(|(_, t)| t.as_slice())
            .unwrap_or_default();
        if tables.is_empty() {
            continue; // not a section of the scenario file (the sweep file, say)
        }
        for word in backticked(first) {
            if word.starts_with('[') {
                // A table: the key of its parent, which the heading must name.
                let full = word.trim_matches(|c| c == '[' || c == ']');
                let (parent, key) = full.rsplit_once('.').unwrap_or(("", full));
                assert!(
                    tables.iter().any(|t| t == parent),
                    "`{word}` is documented under a heading of {tables:?}, not of its parent"
                );
                out.entry(parent.to_owned())
                    .or_default()
                    .insert(key.to_owned());
            } else {
                for table in tables {
                    out.entry(table.clone())
                        .or_default()
                        .insert(word.to_owned());
                }
            }
        }
    }
    out
}

fn page() -> String {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../docs/scenarios.md");
    std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

/// The differences between the schema and the page, one line each.
fn differences(
    schema: &BTreeMap<String, BTreeSet<String>>,
    docs: &BTreeMap<String, BTreeSet<String>>,
) -> Vec<String> {
    let show = |t: &str| {
        if t.is_empty() {
            "the top level".to_owned()
        } else {
            format!("`[{t}]`")
        }
    };
    let mut out = Vec::new();
    let empty = BTreeSet::new();
    for (table, keys) in schema {
        let documented = docs.get(table).unwrap_or(&empty);
        for k in keys.difference(documented) {
            out.push(format!(
                "{}: `{k}` is accepted but not documented",
                show(table)
            ));
        }
        for k in documented.difference(keys) {
            out.push(format!(
                "{}: `{k}` is documented but not accepted",
                show(table)
            ));
        }
    }
    for table in docs.keys().filter(|t| !schema.contains_key(*t)) {
        out.push(format!(
            "{} is documented but the schema has no such table",
            show(table)
        ));
    }
    out
}

#[test]
fn the_probe_finds_the_tables_of_the_schema() {
    let schema = schema_keys();
    for table in [
        "",
        "plant",
        "plant.hydro",
        "plant.hydro.cylinders",
        "nominal",
        "observer",
        "reference",
        "reference.terms",
        "disturbance",
        "timing",
        "initial",
        "limits",
        "sensor",
        "metrics",
        "controllers",
        "controllers.surface",
    ] {
        assert!(
            schema.contains_key(table),
            "`{table}` not found: {schema:?}"
        );
    }
    assert!(schema["controllers"].contains("k1"));
    assert!(schema["timing"].contains("h"));
    // Each entry of `joints` is a signal: the same table as its parent, not listed again.
    assert!(!schema.contains_key("reference.joints"));
}

#[test]
fn docs_scenarios_md_documents_every_key_and_no_other() {
    let diff = differences(&schema_keys(), &documented_keys(&page()));
    assert!(
        diff.is_empty(),
        "docs/scenarios.md and the schema disagree:\n{}",
        diff.join("\n")
    );
}

/// The check sees a key missing from the page, and a key the schema does not have.
#[test]
fn the_check_fails_for_a_missing_or_a_dead_key() {
    let schema = schema_keys();
    let page = page();
    let row = "| `omega_cutoff` |";
    assert!(
        page.contains(row),
        "the page documents `omega_cutoff` in a key table"
    );
    let missing = page.replacen(row, "| omega_cutoff |", 1);
    let diff = differences(&schema, &documented_keys(&missing));
    assert!(
        diff.iter()
            .any(|d| d.contains("`omega_cutoff` is accepted but not documented")),
        "{diff:?}"
    );
    let dead = page.replacen("| `t_end` |", "| `t_end`, `dt` |", 1);
    let diff = differences(&schema, &documented_keys(&dead));
    assert_eq!(
        diff,
        ["`[timing]`: `dt` is documented but not accepted"],
        "{diff:?}"
    );
}
