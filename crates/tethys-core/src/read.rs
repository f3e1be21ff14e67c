//! Reading a text file of bounded size (with `std`): the one reader of the scenario, sweep, URDF
//! and hydrodynamics files, so that none of them holds a huge file in memory.

use std::io::Read as _;
use std::path::Path;

/// Why [`read_text_at_most`] gave no text.
#[derive(Debug)]
pub enum ReadTextError {
    /// The file has more than the limit's bytes (`bytes` is its size, or the limit + 1 for a
    /// pipe or a device, whose size is not known before reading).
    TooLarge {
        /// The file's size, bytes.
        bytes: u64,
    },
    /// The file could not be opened or read, or is not UTF-8.
    Io(std::io::Error),
}

/// The text of the file `path` if it has at most `limit` bytes.
///
/// A regular file's size is looked at before it is opened; at most `limit + 1` bytes are ever
/// read, so that a pipe or `/dev/zero` ends too.
///
/// ```
/// use tethys_core::{ReadTextError, read_text_at_most};
/// let file = std::env::temp_dir().join(format!("tethys-read-doc-{}", std::process::id()));
/// std::fs::write(&file, "m1 = 2.0\n").unwrap();
/// assert_eq!(read_text_at_most(&file, 9).unwrap(), "m1 = 2.0\n");
/// assert!(matches!(read_text_at_most(&file, 8), Err(ReadTextError::TooLarge { bytes: 9 })));
/// # std::fs::remove_file(&file).unwrap();
/// ```
///
/// # Errors
///
/// [`ReadTextError::TooLarge`] beyond `limit` bytes, [`ReadTextError::Io`] if the file cannot be
/// read.
pub fn read_text_at_most(path: &Path, limit: u64) -> Result<String, ReadTextError> {
    if let Ok(meta) = std::fs::metadata(path)
        && meta.is_file()
        && meta.len() > limit
    {
        return Err(ReadTextError::TooLarge { bytes: meta.len() });
    }
    let mut text = String::new();
    std::fs::File::open(path)
        .and_then(|f| f.take(limit.saturating_add(1)).read_to_string(&mut text))
        .map_err(ReadTextError::Io)?;
    let bytes = text.len() as u64;
    if bytes > limit {
        return Err(ReadTextError::TooLarge { bytes });
    }
    Ok(text)
}
