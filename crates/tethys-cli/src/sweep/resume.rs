//! Resumable sweeps: the partial runs file and taking it over.
//!
//! While a sweep or a shard runs, its rows go to `runs.partial.csv`
//! (`runs.shard-I-of-N.partial.csv`) in the output folder: the header first, then the rows of
//! each finished run, in run order, each run's rows in one `write` of whole lines to a file
//! opened for appending. A signal (SIGTERM from Slurm's time limit, pre-emption or `scancel`)
//! or a kill stops the writes between two runs, so the file holds the rows of a prefix of the
//! shard's runs; what a crash mid-write could leave (a line without its end, a run with only
//! some of its controllers' rows) is cut off when the file is taken over.
//!
//! Run again with the same command, the sweep takes the file over ([`take_over`]) when its
//! manifest has the same [identity](super::manifest::Identity): the finished runs are kept,
//! not recomputed, and the sweep runs the others, appending to the same file. The final file
//! is byte for byte that of an uninterrupted run. The file is refused when it belongs to
//! another sweep (the message names the difference) or when the manifest says that a live
//! process on this host is writing it; a process of another host is assumed gone (a job
//! array runs each index once at a time).

use super::manifest::Manifest;
use crate::error::CliError;
use std::io::Write as _;
use std::path::Path;

/// What an earlier run left that this one keeps.
#[derive(Debug, Default)]
pub(crate) struct Kept {
    /// The rows of the kept runs, in file order.
    pub(crate) records: Vec<Vec<String>>,
    /// How many of the shard's runs (a prefix) are kept.
    pub(crate) runs: usize,
    /// The length of the file's kept part (header included), 0 for a fresh file.
    pub(crate) bytes: u64,
}

/// Checks the partial runs file at `partial` (and the manifest at `manifest_path`) of an
/// earlier run, and returns the rows to keep: the longest prefix of `runs` whose rows are all
/// there, whole, one per controller of `controllers`, in order.
///
/// # Errors
/// Rows of another sweep or without a manifest, a live writer on this host, an unreadable
/// file.
pub(crate) fn take_over(
    partial: &Path,
    manifest_path: &Path,
    mine: &Manifest,
    header: &[String],
    runs: &[u64],
    controllers: &[&str],
) -> Result<Kept, CliError> {
    let old = Manifest::read(manifest_path)?;
    if let Some(pid) = old.as_ref().and_then(Manifest::live_writer)
        && pid != std::process::id()
    {
        return Err(CliError::input(format!(
            "`{}` is being written by process {pid} of this host, which runs the same shard: \
             wait for it to end, or stop it (it keeps its finished rows)",
            partial.display()
        )));
    }
    if !partial.exists() {
        return Ok(Kept::default());
    }
    let Some(old) = old else {
        return Err(CliError::in_file(
            partial,
            format!(
                "it holds rows without a manifest (`{}`), so nothing tells which sweep they \
                 are of; remove it to run this shard afresh, or give another --out",
                manifest_path.display()
            ),
        ));
    };
    let another = mine
        .identity
        .difference(&old.identity)
        .or_else(|| (old.shard != mine.shard).then(|| "another shard".to_owned()));
    if let Some(d) = another {
        return Err(CliError::in_file(
            partial,
            format!(
                "its rows are of another sweep than this command's ({d}); remove it and `{}` \
                 to run this shard afresh, or give another --out",
                manifest_path.display()
            ),
        ));
    }
    let bytes = std::fs::read(partial).map_err(|e| CliError::io("cannot read", partial, &e))?;
    Ok(kept_rows(&bytes, header, runs, controllers))
}

/// The rows of `bytes` to keep (see [`take_over`]).
fn kept_rows(bytes: &[u8], header: &[String], runs: &[u64], controllers: &[&str]) -> Kept {
    // Only whole lines: a write cut short leaves a line without its end.
    let end = bytes.iter().rposition(|b| *b == b'\n').map_or(0, |i| i + 1);
    let mut reader = csv::ReaderBuilder::new()
        .has_headers(false)
        .flexible(true)
        .from_reader(&bytes[..end]);
    let mut record = csv::StringRecord::new();
    match reader.read_record(&mut record) {
        Ok(true) if record.iter().eq(header.iter().map(String::as_str)) => {}
        // No header, or another one: the file starts afresh.
        _ => return Kept::default(),
    }
    let mut kept = Kept {
        bytes: reader.position().byte(),
        ..Kept::default()
    };
    let mut run_rows: Vec<Vec<String>> = Vec::new();
    while let Ok(true) = reader.read_record(&mut record) {
        let Some(run) = runs.get(kept.runs) else {
            break;
        };
        let expected_controller = controllers.get(run_rows.len()).copied();
        if record.len() != header.len()
            || record.get(0) != Some(run.to_string().as_str())
            || record.get(1) != expected_controller
        {
            break;
        }
        run_rows.push(record.iter().map(str::to_owned).collect());
        if run_rows.len() == controllers.len() {
            kept.records.append(&mut run_rows);
            kept.runs += 1;
            kept.bytes = reader.position().byte();
        }
    }
    kept
}

/// Opens the partial runs file for appending: cut to `keep` bytes, or (for 0) made afresh
/// with `header`.
///
/// # Errors
/// The I/O error.
pub(crate) fn open(path: &Path, header: &[String], keep: u64) -> std::io::Result<std::fs::File> {
    let mut file = std::fs::OpenOptions::new()
        .create(true)
        .append(true)
        .open(path)?;
    file.set_len(keep)?;
    if keep == 0 {
        append(&mut file, &[header.to_vec()])?;
    }
    Ok(file)
}

/// Appends the rows of one run (or the header) in a single write of whole lines.
///
/// # Errors
/// The I/O error.
pub(crate) fn append(file: &mut std::fs::File, records: &[Vec<String>]) -> std::io::Result<()> {
    let mut w = super::table::csv_writer(Vec::new());
    for r in records {
        w.write_record(r).map_err(std::io::Error::other)?;
    }
    let bytes = w
        .into_inner()
        .map_err(|e| std::io::Error::other(e.to_string()))?;
    file.write_all(&bytes)
}

/// `runs 1, 5, 9` (the first 20, then `…`), or `none`.
pub(crate) fn runs_list(runs: &[u64]) -> String {
    if runs.is_empty() {
        return "none".to_owned();
    }
    let shown: Vec<String> = runs.iter().take(20).map(u64::to_string).collect();
    let more = if runs.len() > 20 { ", …" } else { "" };
    format!("runs {}{more}", shown.join(", "))
}

#[cfg(test)]
mod tests;
