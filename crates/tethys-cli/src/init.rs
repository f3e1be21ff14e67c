//! `tethys scenario init`: write the commented template or the paper's scenario.

use crate::cli::InitArgs;
use crate::error::CliError;
use crate::ui::Ui;
use std::path::{Path, PathBuf};
use tethys_scenario::examples;

/// Writes `text` to `path` through a temporary file in the same folder and a rename, creating
/// the folder if needed; refuses to replace an existing file unless `force`.
pub(crate) fn write_new_file(path: &Path, text: &str, force: bool) -> Result<(), CliError> {
    if path.is_dir() {
        return Err(CliError::input(format!(
            "`{}` is a folder; give a file name",
            path.display()
        )));
    }
    if path.exists() && !force {
        return Err(CliError::input(format!(
            "`{}` exists; use --force to overwrite it",
            path.display()
        )));
    }
    let dir = match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
        _ => PathBuf::from("."),
    };
    std::fs::create_dir_all(&dir)
        .map_err(|e| CliError::io("cannot create the folder", &dir, &e))?;
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .ok_or_else(|| CliError::input(format!("`{}` is not a file name", path.display())))?;
    let partial = dir.join(format!(".{name}.partial-{}", std::process::id()));
    std::fs::write(&partial, text).map_err(|e| CliError::io("cannot write", path, &e))?;
    std::fs::rename(&partial, path).map_err(|e| {
        let _ = std::fs::remove_file(&partial);
        CliError::io("cannot write", path, &e)
    })
}

/// `tethys scenario init`.
///
/// # Errors
/// An existing file without `--force`, or a write that fails.
pub(crate) fn init(args: &InitArgs, ui: Ui) -> Result<(), CliError> {
    let (text, default, what) = if args.paper {
        (
            examples::PAPER,
            "paper.toml",
            "the paper's reproduction scenario (NOTES 22: T = 20 s, four controllers)",
        )
    } else {
        (
            examples::TEMPLATE,
            "scenario.toml",
            "the commented template (every key with its default; the paper's setup with T = 5 s)",
        )
    };
    let out = args.out.clone().unwrap_or_else(|| PathBuf::from(default));
    if out.as_os_str() == "-" {
        ui.print(text);
        return Ok(());
    }
    write_new_file(&out, text, args.force)?;
    ui.print(&format!(
        "wrote {}: {what}\nnext: edit it, then `tethys check {0}` and `tethys run {0}`\n",
        out.display()
    ));
    Ok(())
}
