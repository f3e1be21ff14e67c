//! Key paths such as `controllers[1].surface.lp` or `initial.q0[0]`: parsing, printing and
//! extension.

use core::fmt;

/// One step of a key path: a table key or an array index.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Segment {
    /// A key of a table.
    Key(String),
    /// An index into an array, from 0.
    Index(usize),
}

/// A dotted key path with array indices from 0, as in error messages
/// ([`ScenarioError::path`](crate::ScenarioError::path)) and overrides
/// ([`Scenario::with_override`](crate::Scenario::with_override)); `Display` writes it back.
///
/// ```
/// use tethys_scenario::{KeyPath, Segment};
/// let path = KeyPath::parse("controllers[1].surface.k1").unwrap();
/// assert_eq!(
///     path.segments(),
///     [
///         Segment::Key("controllers".into()),
///         Segment::Index(1),
///         Segment::Key("surface".into()),
///         Segment::Key("k1".into()),
///     ]
/// );
/// assert_eq!(path.to_string(), "controllers[1].surface.k1");
/// assert_eq!(KeyPath::root().key("initial").key("q0").index(0).render(), "initial.q0[0]");
/// ```
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct KeyPath(pub(crate) Vec<Segment>);

impl KeyPath {
    /// The empty path (the document itself).
    #[must_use]
    pub fn root() -> Self {
        Self(Vec::new())
    }

    /// This path extended by a key.
    #[must_use]
    pub fn key(&self, key: &str) -> Self {
        let mut v = self.0.clone();
        v.push(Segment::Key(key.to_owned()));
        Self(v)
    }

    /// This path extended by an index.
    #[must_use]
    pub fn index(&self, i: usize) -> Self {
        let mut v = self.0.clone();
        v.push(Segment::Index(i));
        Self(v)
    }

    /// The keys and indices, from the top.
    #[must_use]
    pub fn segments(&self) -> &[Segment] {
        &self.0
    }

    /// The path as a string, for example `controllers[1].surface.lp`.
    #[must_use]
    pub fn render(&self) -> String {
        self.to_string()
    }

    /// Parses a path as a user writes it: `a.b[2].c`, spaces around it ignored. Keys are made of
    /// ASCII letters, digits, `_` and `-`.
    ///
    /// ```
    /// use tethys_scenario::KeyPath;
    /// assert_eq!(KeyPath::parse(" initial.q0[0] ").unwrap().render(), "initial.q0[0]");
    /// assert_eq!(KeyPath::parse("plant.m 1").unwrap_err(), "`m 1` is not a key name");
    /// assert_eq!(KeyPath::parse("[0]").unwrap_err(), "a path starts with a key, not an index");
    /// ```
    ///
    /// # Errors
    ///
    /// What is wrong with the text, in words.
    pub fn parse(text: &str) -> Result<Self, String> {
        Self::parse_with(text.trim(), |key| {
            key.chars()
                .all(|c| c.is_ascii_alphanumeric() || c == '_' || c == '-')
        })
    }

    /// Parses a path whose keys are as a TOML file may write them, for example the path of a
    /// [`ScenarioError`](crate::ScenarioError) about a quoted key: a key is any text without
    /// `.` or `[` (`"a b".c` is the path `a b.c`), and spaces are part of it. Used to find such
    /// a key in the file again.
    ///
    /// ```
    /// use tethys_scenario::{KeyPath, Segment};
    /// let path = KeyPath::parse_any_keys("plant.contrôle 1[0]").unwrap();
    /// assert_eq!(path.segments()[1], Segment::Key("contrôle 1".into()));
    /// assert_eq!(path.segments()[2], Segment::Index(0));
    /// assert!(KeyPath::parse_any_keys("plant..m1").is_err());
    /// ```
    ///
    /// # Errors
    ///
    /// As [`parse`](Self::parse), for a text that is not a path even so (an empty key, an
    /// index that is not a number or not closed).
    pub fn parse_any_keys(text: &str) -> Result<Self, String> {
        Self::parse_with(text, |_| true)
    }

    /// Parses `a.b[2].c`, where `is_key` says which non-empty texts are key names.
    fn parse_with(text: &str, is_key: impl Fn(&str) -> bool) -> Result<Self, String> {
        let mut segments = Vec::new();
        let mut rest = text;
        if rest.is_empty() {
            return Err("the path is empty".into());
        }
        let mut expect_key = true;
        while !rest.is_empty() {
            if let Some(after) = rest.strip_prefix('[') {
                let close = after
                    .find(']')
                    .ok_or_else(|| "an index `[` is not closed by `]`".to_owned())?;
                let index: usize = after[..close]
                    .trim()
                    .parse()
                    .map_err(|_| format!("`[{}]` is not an index (0, 1, 2, …)", &after[..close]))?;
                if segments.is_empty() {
                    return Err("a path starts with a key, not an index".into());
                }
                segments.push(Segment::Index(index));
                rest = &after[close + 1..];
                expect_key = false;
                continue;
            }
            if !expect_key {
                rest = rest
                    .strip_prefix('.')
                    .ok_or_else(|| format!("expected `.` or `[` before `{rest}`"))?;
            }
            let end = rest.find(['.', '[']).unwrap_or(rest.len());
            let key = &rest[..end];
            if key.is_empty() || !is_key(key) {
                return Err(format!("`{key}` is not a key name"));
            }
            segments.push(Segment::Key(key.to_owned()));
            rest = &rest[end..];
            expect_key = false;
        }
        Ok(Self(segments))
    }
}

impl fmt::Display for KeyPath {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        for (i, s) in self.0.iter().enumerate() {
            match s {
                Segment::Key(k) if i == 0 => write!(f, "{k}")?,
                Segment::Key(k) => write!(f, ".{k}")?,
                Segment::Index(n) => write!(f, "[{n}]")?,
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests;
