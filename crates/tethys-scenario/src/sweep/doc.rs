//! A TOML document as an ordered tree with spans: the values of `toml` and the positions (and
//! file order) of its spanned parser, walked together, so that sweep-file errors can say
//! `line L, column C` and parameters keep the order in which the file lists them.

use crate::text::line_and_column;
use crate::{KeyPath, Segment};
use core::ops::Range;
use toml::de::{DeTable, DeValue};
use toml::{Spanned, Value};

/// A value with the byte range it came from.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Item {
    /// The value.
    pub(crate) node: Node,
    /// Its byte range in the text.
    pub(crate) span: Range<usize>,
}

/// A key of a table with its value.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Entry {
    /// The key as written (unquoted).
    pub(crate) key: String,
    /// The key's byte range.
    pub(crate) key_span: Range<usize>,
    /// The value.
    pub(crate) item: Item,
}

/// A TOML value; tables keep their entries in file order.
#[derive(Clone, Debug, PartialEq)]
pub(crate) enum Node {
    /// An integer.
    Integer(i64),
    /// A float.
    Float(f64),
    /// A string.
    String(String),
    /// A boolean.
    Boolean(bool),
    /// A date or time.
    Datetime,
    /// An array.
    Array(Vec<Item>),
    /// A table, entries in file order.
    Table(Vec<Entry>),
}

impl Node {
    /// What the value is, in words (for messages).
    pub(crate) fn describe(&self) -> &'static str {
        match self {
            Self::Float(f) if f.is_nan() => "nan (not a number)",
            Self::Float(f) if f.is_infinite() => "an infinite number",
            Self::Integer(_) | Self::Float(_) => "a number",
            Self::String(_) => "a string",
            Self::Boolean(_) => "a boolean",
            Self::Datetime => "a date",
            Self::Array(_) => "an array",
            Self::Table(_) => "a table",
        }
    }

    /// The number, if this is an integer or a float.
    #[allow(clippy::cast_precision_loss)] // integers in scenario files are small
    pub(crate) fn as_f64(&self) -> Option<f64> {
        match self {
            Self::Integer(i) => Some(*i as f64),
            Self::Float(f) => Some(*f),
            _ => None,
        }
    }
}

/// A parsed document: the plain value tree and the ordered tree with spans.
#[derive(Clone, Debug)]
pub(crate) struct Document {
    /// The plain value tree (for handing sub-tables to other parsers).
    pub(crate) value: toml::Table,
    /// The ordered tree with spans.
    pub(crate) root: Vec<Entry>,
}

/// Parses `text`; the error is `(line, column, message)`.
pub(crate) fn parse(text: &str) -> Result<Document, (u32, u32, String)> {
    let syntax = |e: toml::de::Error| {
        let (line, column) = e.span().map_or((1, 1), |s| line_and_column(text, s.start));
        let message = e
            .message()
            .lines()
            .next()
            .unwrap_or_default()
            .trim()
            .to_owned();
        let message = if message.contains("value was too large") {
            format!(
                "an integer must lie in {} ..= {} (TOML's integers are 64-bit signed)",
                i64::MIN,
                i64::MAX
            )
        } else {
            message
        };
        (line, column, format!("invalid TOML: {message}"))
    };
    let de = DeTable::parse(text).map_err(syntax)?;
    let value: toml::Table = text.parse().map_err(syntax)?;
    let root = table(de.get_ref(), &value);
    Ok(Document { value, root })
}

fn table(de: &DeTable<'_>, value: &toml::Table) -> Vec<Entry> {
    let mut entries: Vec<Entry> = de
        .iter()
        .filter_map(|(k, v)| {
            let key: &str = k.get_ref();
            value.get(key).map(|val| Entry {
                key: key.to_owned(),
                key_span: k.span(),
                item: item(v, val),
            })
        })
        .collect();
    entries.sort_by_key(|e| e.key_span.start);
    entries
}

fn item(de: &Spanned<DeValue<'_>>, value: &Value) -> Item {
    let node = match (de.get_ref(), value) {
        (DeValue::Table(t), Value::Table(v)) => Node::Table(table(t, v)),
        (DeValue::Array(a), Value::Array(v)) => {
            Node::Array(a.iter().zip(v).map(|(d, v)| item(d, v)).collect())
        }
        _ => return plain(value, de.span()),
    };
    Item {
        node,
        span: de.span(),
    }
}

/// A value whose parts all get `span`: scalars, and anything on whose shape the two parsers
/// might disagree.
fn plain(value: &Value, span: Range<usize>) -> Item {
    let node = match value {
        Value::Integer(i) => Node::Integer(*i),
        Value::Float(f) => Node::Float(*f),
        Value::String(s) => Node::String(s.clone()),
        Value::Boolean(b) => Node::Boolean(*b),
        Value::Datetime(_) => Node::Datetime,
        Value::Array(a) => Node::Array(a.iter().map(|x| plain(x, span.clone())).collect()),
        Value::Table(t) => Node::Table(
            t.iter()
                .map(|(k, v)| Entry {
                    key: k.clone(),
                    key_span: span.clone(),
                    item: plain(v, span.clone()),
                })
                .collect(),
        ),
    };
    Item { node, span }
}

/// The byte range of the deepest part of `path` (a key path under the table `entries`) that
/// the document has: a scalar's value, or the key of a table or array (or of the last key
/// found, with `at_key`). The scenario crate's parser does the same on toml's own tree.
pub(crate) fn locate(entries: &[Entry], path: &KeyPath, at_key: bool) -> Option<Range<usize>> {
    let mut best = None;
    let mut table = entries;
    let mut array: Option<&[Item]> = None;
    for segment in path.segments() {
        let found: &Item = match (segment, array) {
            (Segment::Key(k), None) => {
                let Some(e) = table.iter().find(|e| &e.key == k) else {
                    return best;
                };
                best = Some(match e.item.node {
                    Node::Table(_) | Node::Array(_) => e.key_span.clone(),
                    _ if at_key => e.key_span.clone(),
                    _ => e.item.span.clone(),
                });
                &e.item
            }
            (Segment::Index(i), Some(items)) => {
                let Some(it) = items.get(*i) else {
                    return best;
                };
                best = Some(it.span.clone());
                it
            }
            _ => return best,
        };
        match &found.node {
            Node::Table(t) => {
                table = t;
                array = None;
            }
            Node::Array(a) => array = Some(a),
            _ => {
                table = &[];
                array = None;
            }
        }
    }
    best
}

#[cfg(test)]
mod tests;
