//! Reading and writing scenario files: TOML text → [`Scenario`] with errors that carry the key
//! path and the line and column, and [`Scenario`] → TOML text.

use crate::error::ScenarioError;
use crate::path::{KeyPath, Segment};
use crate::raw::RawScenario;
use crate::schema::Scenario;
use crate::text::{line_and_column, suggest};
use core::ops::Range;
use std::path::Path;
use toml::de::{DeTable, DeValue};

impl Scenario {
    /// Parses and validates a scenario file.
    ///
    /// # Errors
    ///
    /// [`ScenarioError::Syntax`] for invalid TOML, [`ScenarioError::UnknownKey`] (with the
    /// nearest valid key), [`ScenarioError::UnknownValue`], [`ScenarioError::WrongType`] and
    /// [`ScenarioError::MissingKey`] for schema violations, and [`ScenarioError::Invalid`] for
    /// values out of range; each with the key path and the line and column.
    pub fn from_toml_str(text: &str) -> Result<Self, ScenarioError> {
        Self::parse_in(text, None)
    }

    /// Parses and validates the text of a scenario file that lives in the folder `dir`: its
    /// relative file paths (`plant.urdf`, `plant.hydro_file`, `nominal.urdf`) are relative to
    /// `dir`, as for [`from_file`](Self::from_file).
    ///
    /// # Errors
    ///
    /// As [`from_toml_str`](Self::from_toml_str).
    pub fn from_toml_str_in(text: &str, dir: &Path) -> Result<Self, ScenarioError> {
        Self::parse_in(text, Some(dir))
    }

    /// Parses and validates a scenario, resolving its relative file paths (`plant.urdf`,
    /// `plant.hydro_file`, `nominal.urdf`) against `dir` when given (else against the working
    /// directory).
    fn parse_in(text: &str, dir: Option<&Path>) -> Result<Self, ScenarioError> {
        if text.len() > crate::MAX_FILE_BYTES {
            return Err(ScenarioError::TooLarge { bytes: text.len() });
        }
        let tree = DeTable::parse(text).map_err(|e| syntax_error(text, &e))?;
        let locate = |err: ScenarioError| {
            let pos = err
                .path()
                .and_then(|p| {
                    KeyPath::parse(p)
                        .or_else(|_| KeyPath::parse_any_keys(p))
                        .ok()
                })
                .and_then(|p| {
                    let at_key = matches!(err, ScenarioError::UnknownKey { .. });
                    locate(text, tree.get_ref(), &p, at_key)
                })
                .map(|span| line_and_column(text, span.start));
            err.with_position(pos)
        };
        let raw: RawScenario =
            toml::from_str(text).map_err(|e| serde_error(text, tree.get_ref(), &e))?;
        let mut scenario = raw.resolve().map_err(locate)?;
        if let Some(dir) = dir {
            scenario.resolve_paths(dir);
        }
        scenario.validate().map_err(locate)?;
        Ok(scenario)
    }

    /// Joins the relative file paths of the scenario (`plant.urdf`, `plant.hydro_file`,
    /// `nominal.urdf`) to `dir`, the folder of the scenario file. [`from_file`](Self::from_file)
    /// does this; call it on a scenario parsed from text that belongs to a folder.
    pub fn resolve_paths(&mut self, dir: &Path) {
        let join = |p: &mut std::path::PathBuf| {
            if p.is_relative() {
                *p = dir.join(&*p);
            }
        };
        if let Some(u) = &mut self.plant.urdf {
            join(&mut u.urdf);
            if let Some(h) = &mut u.hydro_file {
                join(h);
            }
        }
        if let Some(n) = &mut self.nominal.urdf {
            join(n);
        }
    }

    /// Reads, parses and validates a scenario file. Relative file paths in it (`plant.urdf`,
    /// `plant.hydro_file`, `nominal.urdf`) are relative to the file's folder.
    ///
    /// # Errors
    ///
    /// [`ScenarioError::File`] if the file cannot be read or is over 1 MiB
    /// ([`text::read_file`](crate::text::read_file)), otherwise as
    /// [`from_toml_str`](Self::from_toml_str).
    pub fn from_file(path: impl AsRef<Path>) -> Result<Self, ScenarioError> {
        let path = path.as_ref();
        let text = crate::text::read_file(path)?;
        let dir = path.parent().unwrap_or_else(|| Path::new(""));
        Self::parse_in(&text, Some(dir))
    }

    /// The scenario as a TOML document with every value written out (defaults included), which
    /// [`from_toml_str`](Self::from_toml_str) reads back to an equal scenario.
    #[must_use]
    pub fn to_toml_string(&self) -> String {
        let raw = RawScenario::from_scenario(self);
        toml::to_string(&raw)
            .unwrap_or_else(|e| format!("# this scenario could not be written as TOML: {e}\n"))
    }

    /// Parses the file form without validating the values (the common part of
    /// [`from_toml_str`](Self::from_toml_str) and of overrides applied to a value tree).
    pub(crate) fn from_value_tree(table: toml::Table) -> Result<Self, ScenarioError> {
        use serde::Deserialize as _;
        let raw = RawScenario::deserialize(toml::Value::Table(table))
            .map_err(|e| classify(KeyPath::root(), e.message(), None))?;
        let scenario = raw.resolve()?;
        scenario.validate()?;
        Ok(scenario)
    }
}

/// Serializes as the file form (every value written out), so a scenario can be embedded in
/// other documents (for example a JSON run summary).
impl serde::Serialize for Scenario {
    fn serialize<S: serde::Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        RawScenario::from_scenario(self).serialize(serializer)
    }
}

/// Deserializes the file form, then resolves and validates it (the error is the
/// [`ScenarioError`] message, without a position).
impl<'de> serde::Deserialize<'de> for Scenario {
    fn deserialize<D: serde::Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        let raw = RawScenario::deserialize(deserializer)?;
        let scenario = raw.resolve().map_err(serde::de::Error::custom)?;
        scenario.validate().map_err(serde::de::Error::custom)?;
        Ok(scenario)
    }
}

/// A TOML syntax error with its position.
fn syntax_error(text: &str, e: &toml::de::Error) -> ScenarioError {
    let (line, column) = e.span().map_or((1, 1), |s| line_and_column(text, s.start));
    let mut message = first_line(e.message());
    // The parser does not name a duplicate key; its span starts at the key.
    if message == "duplicate key"
        && let Some(key) = e.span().and_then(|s| key_at(text, s.start))
    {
        message = format!("duplicate key `{key}` (a key may be given once per table)");
    }
    ScenarioError::Syntax {
        line,
        column,
        message,
    }
}

/// The bare or quoted TOML key that starts at byte `at`, if any.
fn key_at(text: &str, at: usize) -> Option<String> {
    let rest = text.get(at..)?;
    let key: String = if let Some(quoted) = rest.strip_prefix('"') {
        quoted.split('"').next()?.to_owned()
    } else {
        rest.chars()
            .take_while(|c| c.is_ascii_alphanumeric() || *c == '_' || *c == '-' || *c == '.')
            .collect()
    };
    (!key.is_empty()).then_some(key)
}

/// A serde error (unknown key, wrong type, …) with its path and position.
fn serde_error(text: &str, tree: &DeTable<'_>, e: &toml::de::Error) -> ScenarioError {
    let span = e.span();
    let path = span
        .as_ref()
        .map_or_else(KeyPath::root, |s| path_at(tree, s.start));
    let pos = span.map(|s| line_and_column(text, s.start));
    classify(path, e.message(), pos)
}

/// Turns serde's message into a typed error. `path` is where the error points: the key itself
/// for unknown keys, the value for wrong types, the enclosing table for missing keys.
pub(crate) fn classify(path: KeyPath, message: &str, pos: Option<(u32, u32)>) -> ScenarioError {
    let (line, column) = pos.unzip();
    let message = first_line(message);
    if let Some(rest) = message.strip_prefix("unknown field ") {
        let key = first_quoted(rest).unwrap_or_default();
        let parent = parent_of(&path, &key);
        let expected = quoted_after_expected(rest);
        let suggestion =
            suggest(&key, expected.iter().map(String::as_str)).map(|s| parent.key(s).render());
        return ScenarioError::UnknownKey {
            path: parent.key(&key).render(),
            reason: None,
            line,
            column,
            suggestion,
            expected,
        };
    }
    if let Some(rest) = message.strip_prefix("unknown variant ") {
        let value = first_quoted(rest).unwrap_or_default();
        let expected = quoted_after_expected(rest);
        let suggestion = suggest(&value, expected.iter().map(String::as_str)).map(str::to_owned);
        return ScenarioError::UnknownValue {
            path: path.render(),
            value,
            line,
            column,
            suggestion,
            expected,
        };
    }
    if let Some(rest) = message.strip_prefix("missing field ") {
        let key = first_quoted(rest).unwrap_or_default();
        return ScenarioError::MissingKey {
            path: path.key(&key).render(),
            line,
            column,
            message: "this key is required here".to_owned(),
        };
    }
    ScenarioError::WrongType {
        path: path.render(),
        line,
        column,
        message: plain_types(&message),
    }
}

/// The parent of `path` when its last key is `key` (the span of an unknown key points at the
/// key itself), else `path`.
fn parent_of(path: &KeyPath, key: &str) -> KeyPath {
    match path.0.last() {
        Some(Segment::Key(k)) if k == key => KeyPath(path.0[..path.0.len() - 1].to_vec()),
        _ => path.clone(),
    }
}

/// Rust type names in serde messages, in words.
fn plain_types(message: &str) -> String {
    message
        .replace("expected f64", "expected a number")
        .replace("expected u32", "expected a non-negative integer")
        .replace("expected u64", "expected a non-negative integer")
        .replace("expected usize", "expected a non-negative integer")
        .replace("expected a boolean", "expected `true` or `false`")
}

fn first_line(message: &str) -> String {
    message.lines().next().unwrap_or_default().trim().to_owned()
}

/// The first `…`-quoted word.
fn first_quoted(s: &str) -> Option<String> {
    let start = s.find('`')? + 1;
    let len = s[start..].find('`')?;
    Some(s[start..start + len].to_owned())
}

/// All `…`-quoted words after "expected".
fn quoted_after_expected(s: &str) -> Vec<String> {
    let Some(at) = s.find("expected") else {
        return Vec::new();
    };
    s[at..]
        .split('`')
        .skip(1)
        .step_by(2)
        .map(str::to_owned)
        .collect()
}

fn contains(span: &Range<usize>, offset: usize) -> bool {
    span.start <= offset && offset < span.end.max(span.start + 1)
}

/// The path of the deepest key or value whose span contains `offset`.
fn path_at(tree: &DeTable<'_>, offset: usize) -> KeyPath {
    let mut path = KeyPath::root();
    descend_table(tree, offset, &mut path);
    path
}

fn descend_table(table: &DeTable<'_>, offset: usize, path: &mut KeyPath) -> bool {
    for (k, v) in table.iter() {
        if contains(&k.span(), offset) {
            path.0.push(Segment::Key(k.get_ref().to_string()));
            return true;
        }
        if contains(&v.span(), offset) || value_contains(v.get_ref(), offset) {
            path.0.push(Segment::Key(k.get_ref().to_string()));
            descend_value(v.get_ref(), offset, path);
            return true;
        }
    }
    false
}

fn descend_value(value: &DeValue<'_>, offset: usize, path: &mut KeyPath) -> bool {
    match value {
        DeValue::Table(t) => descend_table(t, offset, path),
        DeValue::Array(a) => {
            for (i, item) in a.iter().enumerate() {
                if contains(&item.span(), offset) || value_contains(item.get_ref(), offset) {
                    path.0.push(Segment::Index(i));
                    descend_value(item.get_ref(), offset, path);
                    return true;
                }
            }
            false
        }
        _ => false,
    }
}

/// Whether any key or value inside `value` covers `offset` (tables of arrays of tables are not
/// contiguous in the text, so their own span is not enough).
fn value_contains(value: &DeValue<'_>, offset: usize) -> bool {
    match value {
        DeValue::Table(t) => t.iter().any(|(k, v)| {
            contains(&k.span(), offset)
                || contains(&v.span(), offset)
                || value_contains(v.get_ref(), offset)
        }),
        DeValue::Array(a) => a
            .iter()
            .any(|v| contains(&v.span(), offset) || value_contains(v.get_ref(), offset)),
        _ => false,
    }
}

/// The span of the value at `path` (of its key with `at_key`), or of the deepest part of it that
/// exists in the file.
fn locate(text: &str, tree: &DeTable<'_>, path: &KeyPath, at_key: bool) -> Option<Range<usize>> {
    let mut best: Option<Range<usize>> = None;
    let mut current: Option<&DeValue<'_>> = None;
    for segment in &path.0 {
        let next = match (segment, current) {
            (Segment::Key(key), None) => find_key(text, tree, key, at_key),
            (Segment::Key(key), Some(DeValue::Table(t))) => find_key(text, t, key, at_key),
            (Segment::Index(i), Some(DeValue::Array(a))) => a.get(*i).map(|v| (v.span(), v)),
            _ => None,
        };
        let Some((span, value)) = next else { break };
        best = Some(span);
        current = Some(value.get_ref());
    }
    best
}

type Entry<'a, 'i> = (Range<usize>, &'a toml::Spanned<DeValue<'i>>);

fn find_key<'a, 'i>(
    text: &str,
    table: &'a DeTable<'i>,
    key: &str,
    at_key: bool,
) -> Option<Entry<'a, 'i>> {
    table
        .iter()
        .find(|(k, _)| k.get_ref() == key)
        .map(|(k, v)| {
            // Point at the value where it is written after its key (`k = …`, inline tables and
            // arrays included), at the key for a table or an array of tables written under
            // headers (`[plant]`, `[[controllers]]`), whose span may be the header.
            let written = text.get(v.span()).unwrap_or_default();
            let under_headers = match v.get_ref() {
                DeValue::Table(_) => !written.starts_with('{'),
                DeValue::Array(_) => written.starts_with("[["),
                _ => false,
            };
            let span = if at_key || under_headers {
                k.span()
            } else {
                v.span()
            };
            (span, v)
        })
}

#[cfg(test)]
mod tests;
