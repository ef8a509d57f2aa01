//! Output that is complete or absent: a directory filled in a temporary sibling and
//! renamed into place, replacing an earlier one.

use std::fs;
use std::io;
use std::path::{Path, PathBuf};

/// A file-system operation that failed, with the path it failed on.
#[derive(Debug, thiserror::Error)]
#[error("cannot {op} {}: {source}", path.display())]
pub struct IoError {
    /// What was attempted, e.g. "create", "write", "rename".
    pub op: &'static str,
    /// The path it was attempted on.
    pub path: PathBuf,
    /// The operating system's error.
    #[source]
    pub source: io::Error,
}

impl IoError {
    /// Wraps `source` with the operation and the path.
    pub fn new(op: &'static str, path: &Path, source: io::Error) -> Self {
        Self {
            op,
            path: path.to_path_buf(),
            source,
        }
    }

    fn other(op: &'static str, path: &Path, message: &str) -> Self {
        Self::new(op, path, io::Error::other(message.to_string()))
    }
}

/// Creates `target` with the files `fill` writes, completely or not at all.
///
/// `fill` writes into a fresh temporary directory `.NAME.tmp-PID` beside `target`;
/// when it succeeds, the temporary directory is renamed to `target` (an existing
/// `target` is first moved aside, then deleted). When `fill` or a rename fails, the
/// temporary directory is removed, an existing `target` is left as it was, and the error
/// is returned.
///
/// Guard: an existing `target` is replaced only if it is a directory that is empty or
/// holds a file named `marker` (an earlier output), so a mistyped `--out` cannot delete
/// unrelated data.
pub fn write_dir_atomically<E: From<IoError>>(
    target: &Path,
    marker: &str,
    fill: impl FnOnce(&Path) -> Result<(), E>,
) -> Result<(), E> {
    let name = target
        .file_name()
        .ok_or_else(|| IoError::other("use", target, "the output path has no final name"))?
        .to_string_lossy()
        .into_owned();
    let parent = match target.parent() {
        Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
        _ => PathBuf::from("."),
    };
    check_replaceable(target, marker)?;
    fs::create_dir_all(&parent).map_err(|e| IoError::new("create", &parent, e))?;
    let pid = std::process::id();
    let tmp = parent.join(format!(".{name}.tmp-{pid}"));
    if tmp.exists() {
        // Left by an earlier process with the same id that was killed mid-write.
        fs::remove_dir_all(&tmp).map_err(|e| IoError::new("remove", &tmp, e))?;
    }
    fs::create_dir(&tmp).map_err(|e| IoError::new("create", &tmp, e))?;
    let result =
        fill(&tmp).and_then(|()| replace(&tmp, target, &parent, &name, pid).map_err(E::from));
    if result.is_err() {
        // Best effort: the original error is the one worth reporting.
        let _ = fs::remove_dir_all(&tmp);
    }
    result
}

/// Whether [`write_dir_atomically`] may replace `target`: it is absent, or a directory
/// that is empty or holds `marker`. Call it early to fail before expensive work.
pub fn check_replaceable(target: &Path, marker: &str) -> Result<(), IoError> {
    let meta = match fs::symlink_metadata(target) {
        Ok(m) => m,
        Err(e) if e.kind() == io::ErrorKind::NotFound => return Ok(()),
        Err(e) => return Err(IoError::new("inspect", target, e)),
    };
    if !meta.is_dir() {
        return Err(IoError::other(
            "replace",
            target,
            "it exists and is not a directory",
        ));
    }
    let empty = fs::read_dir(target)
        .map_err(|e| IoError::new("read", target, e))?
        .next()
        .is_none();
    if empty || target.join(marker).is_file() {
        Ok(())
    } else {
        Err(IoError::new(
            "replace",
            target,
            io::Error::other(format!(
                "it is a non-empty directory without {marker}, so not an earlier output"
            )),
        ))
    }
}

fn replace(tmp: &Path, target: &Path, parent: &Path, name: &str, pid: u32) -> Result<(), IoError> {
    if fs::symlink_metadata(target).is_err() {
        return fs::rename(tmp, target).map_err(|e| IoError::new("rename", tmp, e));
    }
    // A non-empty directory cannot be renamed over: move the old one aside first.
    let old = parent.join(format!(".{name}.old-{pid}"));
    if old.exists() {
        fs::remove_dir_all(&old).map_err(|e| IoError::new("remove", &old, e))?;
    }
    fs::rename(target, &old).map_err(|e| IoError::new("rename", target, e))?;
    if let Err(e) = fs::rename(tmp, target) {
        // Put the old output back so the target is never missing after a failure.
        let _ = fs::rename(&old, target);
        return Err(IoError::new("rename", tmp, e));
    }
    // The new output is complete and in place; a leftover old copy is only clutter.
    let _ = fs::remove_dir_all(&old);
    Ok(())
}

/// Writes `bytes` to `dir/name`.
pub fn write_file(dir: &Path, name: &str, bytes: &[u8]) -> Result<PathBuf, IoError> {
    let path = dir.join(name);
    fs::write(&path, bytes).map_err(|e| IoError::new("write", &path, e))?;
    Ok(path)
}

/// Writes the file `target` with what `fill` writes, completely or not at all.
///
/// `fill` writes (buffered) into a temporary file beside `target`; when it succeeds the
/// file is flushed, synced and renamed over `target` (atomic on one file system). When
/// `fill` or a write fails, the temporary file is removed and `target` is left as it was.
#[allow(dead_code)] // `slidemode dynamics`'s; the examples write directories only
pub fn write_file_atomically<E: From<IoError>>(
    target: &Path,
    fill: impl FnOnce(&mut dyn io::Write) -> Result<(), E>,
) -> Result<(), E> {
    let name = target
        .file_name()
        .ok_or_else(|| IoError::other("use", target, "the output path has no file name"))?
        .to_string_lossy()
        .into_owned();
    let parent = match target.parent() {
        Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
        _ => PathBuf::from("."),
    };
    let tmp = parent.join(format!(".{name}.tmp-{}", std::process::id()));
    let file = fs::File::create(&tmp).map_err(|e| IoError::new("create", &tmp, e))?;
    let mut w = io::BufWriter::new(file);
    let result = fill(&mut w).and_then(|()| {
        let file = w
            .into_inner()
            .map_err(|e| IoError::new("write", &tmp, e.into_error()))?;
        file.sync_all().map_err(|e| IoError::new("sync", &tmp, e))?;
        drop(file);
        fs::rename(&tmp, target).map_err(|e| E::from(IoError::new("rename", &tmp, e)))
    });
    if result.is_err() {
        let _ = fs::remove_file(&tmp);
    }
    result
}
