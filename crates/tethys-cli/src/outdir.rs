//! Output folders written all at once: every file goes into a hidden staging folder inside the
//! output folder, and only when everything has been written are the files moved into place
//! (one `rename` each, the summary file last). A failed run, a failed plot or a full disk
//! leaves no partial output that looks complete; an output folder that cannot be created or
//! written fails before any simulation runs.

use crate::error::CliError;
use std::fs;
use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};

/// A staging folder inside an output folder.
#[derive(Debug)]
pub(crate) struct Staging {
    dir: PathBuf,
    stage: PathBuf,
    files: Vec<String>,
    committed: bool,
}

impl Staging {
    /// Creates `dir` (and its parents) and a fresh staging folder inside it.
    ///
    /// # Errors
    /// A [`CliError`] naming the folder if it cannot be created or written.
    pub(crate) fn create(dir: &Path) -> Result<Self, CliError> {
        if dir.exists() && !dir.is_dir() {
            return Err(CliError::input(format!(
                "cannot use `{}` as the output folder: it is a file",
                dir.display()
            )));
        }
        fs::create_dir_all(dir)
            .map_err(|e| CliError::io("cannot create the output folder", dir, &e))?;
        let nanos = std::time::SystemTime::now()
            .duration_since(std::time::UNIX_EPOCH)
            .map_or(0, |d| d.subsec_nanos());
        let stage = dir.join(format!(".tethys-partial-{}-{nanos}", std::process::id()));
        fs::create_dir(&stage)
            .map_err(|e| CliError::io("cannot write into the output folder", dir, &e))?;
        // Probe that files can be created there (a folder may allow mkdir and still be full).
        let probe = stage.join(".probe");
        fs::write(&probe, b"")
            .and_then(|()| fs::remove_file(&probe))
            .map_err(|e| CliError::io("cannot write into the output folder", dir, &e))?;
        Ok(Self {
            dir: dir.to_path_buf(),
            stage,
            files: Vec::new(),
            committed: false,
        })
    }

    /// The staging path of `name` (recorded as one of the outputs).
    pub(crate) fn path(&mut self, name: &str) -> PathBuf {
        if !self.files.iter().any(|f| f == name) {
            self.files.push(name.to_owned());
        }
        self.stage.join(name)
    }

    /// Writes `bytes` as `name`.
    pub(crate) fn write(&mut self, name: &str, bytes: &[u8]) -> Result<(), CliError> {
        let path = self.path(name);
        fs::write(&path, bytes).map_err(|e| self.error(name, &e))
    }

    /// Writes `name` through a buffered writer given to `body`.
    pub(crate) fn write_with(
        &mut self,
        name: &str,
        body: impl FnOnce(&mut BufWriter<fs::File>) -> std::io::Result<()>,
    ) -> Result<(), CliError> {
        let path = self.path(name);
        let result = fs::File::create(&path).and_then(|f| {
            let mut w = BufWriter::new(f);
            body(&mut w)?;
            w.flush()?;
            w.into_inner().map_err(|e| e.into_error())?.sync_all()
        });
        result.map_err(|e| self.error(name, &e))
    }

    fn error(&self, name: &str, e: &std::io::Error) -> CliError {
        CliError::io("cannot write", &self.dir.join(name), e)
    }

    /// Moves every output into the output folder, the files named in `last` after the others
    /// (in that order), and removes the staging folder. Returns the final paths, in order.
    pub(crate) fn commit(mut self, last: &[&str]) -> Result<Vec<PathBuf>, CliError> {
        let mut order: Vec<String> = self
            .files
            .iter()
            .filter(|f| !last.contains(&f.as_str()))
            .cloned()
            .collect();
        order.extend(
            last.iter()
                .filter(|l| self.files.iter().any(|f| f == *l))
                .map(|l| (*l).to_owned()),
        );
        let mut done = Vec::with_capacity(order.len());
        for name in &order {
            let to = self.dir.join(name);
            fs::rename(self.stage.join(name), &to)
                .map_err(|e| CliError::io("cannot move the output into place:", &to, &e))?;
            done.push(to);
        }
        self.committed = true;
        let _ = fs::remove_dir_all(&self.stage);
        Ok(done)
    }
}

impl Drop for Staging {
    fn drop(&mut self) {
        if !self.committed {
            let _ = fs::remove_dir_all(&self.stage);
        }
    }
}
