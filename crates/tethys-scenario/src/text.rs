//! Small helpers for text files and messages about them, shared by the scenario parser, the
//! sweep planner and the `tethys` command line: the bounded reader of scenario and sweep files,
//! a file's default name, the nearest valid key for a "did you mean" hint, and the line and
//! column of a byte offset.
//!
//! Key paths (`controllers[1].surface.k1`) are [`KeyPath`](crate::KeyPath); numbers in files
//! are written with [`tethys_core::Number`].

/// The valid key nearest to `word`, if it is close enough to be a plausible typo: at most one
/// edit per three characters (at least one edit), where an edit inserts, deletes or replaces a
/// character or swaps two neighbours. Case does not count, and `-` and `_` count as the same
/// character (`cnft_asta` is `cnft-asta`). Among equally near keys, the first wins.
///
/// ```
/// use tethys_scenario::text::suggest;
/// let keys = ["plant", "nominal", "controllers", "timing"];
/// assert_eq!(suggest("contrllers", keys), Some("controllers"));
/// assert_eq!(suggest("Timing", keys), Some("timing"));
/// assert_eq!(suggest("zzzzzz", keys), None);
/// assert_eq!(suggest("cnft_asta", ["nftsm", "cnft-asta"]), Some("cnft-asta"));
/// ```
pub fn suggest<'a>(word: &str, candidates: impl IntoIterator<Item = &'a str>) -> Option<&'a str> {
    let fold = |s: &str| s.to_lowercase().replace('-', "_");
    let folded = fold(word);
    let mut best: Option<(usize, &str)> = None;
    for c in candidates {
        let d = edit_distance(&folded, &fold(c));
        if best.is_none_or(|(bd, _)| d < bd) {
            best = Some((d, c));
        }
    }
    let (d, c) = best?;
    let limit = (word.chars().count().max(c.chars().count()) / 3).max(1);
    (d <= limit).then_some(c)
}

/// `", did you mean `x`?"` for a suggestion `x`, else `otherwise()` (for example the list of
/// valid choices): the end of an "unknown key" or "unknown name" message.
///
/// ```
/// use tethys_scenario::text::{did_you_mean, suggest};
/// let keys = ["uniform", "normal", "log_uniform"];
/// let hint = |word: &str| did_you_mean(suggest(word, keys), || format!(" (expected one of: {})", keys.join(", ")));
/// assert_eq!(hint("unifrom"), ", did you mean `uniform`?");
/// assert_eq!(hint("beta"), " (expected one of: uniform, normal, log_uniform)");
/// ```
pub fn did_you_mean(suggestion: Option<&str>, otherwise: impl FnOnce() -> String) -> String {
    suggestion.map_or_else(otherwise, |s| format!(", did you mean `{s}`?"))
}

/// The 1-based line and column (in characters, not bytes) of byte `offset` of `text`, as in
/// `line 3, column 7:` messages. An offset past the end is the end of the text.
///
/// ```
/// use tethys_scenario::text::line_and_column;
/// let text = "a = 1\nβγ = 2\n";
/// assert_eq!(line_and_column(text, 0), (1, 1));
/// assert_eq!(line_and_column(text, 6), (2, 1));
/// assert_eq!(line_and_column(text, 10), (2, 3)); // "βγ" is 4 bytes, 2 characters
/// ```
#[must_use]
pub fn line_and_column(text: &str, offset: usize) -> (u32, u32) {
    let offset = offset.min(text.len());
    let before = text.get(..offset).unwrap_or(text);
    let line = before.matches('\n').count() + 1;
    let line_start = before.rfind('\n').map_or(0, |i| i + 1);
    let column = before.get(line_start..).unwrap_or_default().chars().count() + 1;
    let clamp = |n: usize| u32::try_from(n).unwrap_or(u32::MAX);
    (clamp(line), clamp(column))
}

/// The optimal-string-alignment edit distance (Levenshtein plus adjacent transpositions).
fn edit_distance(a: &str, b: &str) -> usize {
    let a: Vec<char> = a.chars().collect();
    let b: Vec<char> = b.chars().collect();
    let width = b.len() + 1;
    let mut d = vec![0usize; (a.len() + 1) * width];
    for (i, cell) in d.iter_mut().step_by(width).enumerate() {
        *cell = i;
    }
    for (j, cell) in d.iter_mut().take(width).enumerate() {
        *cell = j;
    }
    for i in 1..=a.len() {
        for j in 1..=b.len() {
            let cost = usize::from(a[i - 1] != b[j - 1]);
            let mut best = (d[(i - 1) * width + j] + 1)
                .min(d[i * width + j - 1] + 1)
                .min(d[(i - 1) * width + j - 1] + cost);
            if i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1] {
                best = best.min(d[(i - 2) * width + j - 2] + 1);
            }
            d[i * width + j] = best;
        }
    }
    d[a.len() * width + b.len()]
}

/// The text of a scenario or sweep file of at most [`MAX_FILE_BYTES`](crate::MAX_FILE_BYTES),
/// as the `tethys` command line and [`sweep::read`](crate::sweep::read) read them.
///
/// # Errors
/// [`ScenarioError::File`](crate::ScenarioError::File): `<file>: cannot read the file: …`, or
/// `<file>: the file is … bytes; …` for a longer file.
pub fn read_file(file: &std::path::Path) -> Result<String, crate::ScenarioError> {
    let limit = crate::MAX_FILE_BYTES;
    let error = |message: String| crate::ScenarioError::File {
        file: file.display().to_string(),
        message,
    };
    tethys_core::read_text_at_most(file, limit as u64).map_err(|e| match e {
        tethys_core::ReadTextError::TooLarge { bytes } => error(format!(
            "the file is {bytes} bytes; a scenario or sweep file is at most {limit} bytes (1 MiB)"
        )),
        tethys_core::ReadTextError::Io(e) => error(format!("cannot read the file: {e}")),
    })
}

/// The file name without its extension, the default name of a scenario or sweep (`"scenario"`
/// if it has none).
///
/// ```
/// use std::path::Path;
/// assert_eq!(tethys_scenario::text::file_stem(Path::new("dir/sweep-mass.toml")), "sweep-mass");
/// ```
#[must_use]
pub fn file_stem(file: &std::path::Path) -> String {
    file.file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .filter(|s| !s.is_empty())
        .unwrap_or_else(|| "scenario".to_owned())
}

#[cfg(test)]
mod tests;
