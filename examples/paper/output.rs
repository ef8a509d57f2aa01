//! Output that is complete or absent, and never lands where it must not.
//!
//! A directory is filled in a temporary sibling and renamed into place, replacing an
//! earlier one ([`write_dir_atomically`]); a file is streamed to a temporary sibling and
//! renamed ([`write_file_atomically`]). Before anything is written, the target is checked
//! ([`check_replaceable`], [`check_file_target`]): it is never one of the run's inputs (same
//! file by identity, or a directory holding one), never a symbolic link (nothing is written
//! through one), never a device, FIFO or other non-regular file, and never read-only.
//!
//! Temporary names are short whatever the target's length (at most 48 characters of its
//! name and a hash: `.NAME~HASH.slidemode-tmp`, `.slidemode-old` for the previous copy of
//! a directory) and fixed per target, so what a killed run (`kill -9`) leaves behind is
//! found and removed by the next run on the same target (a directory's previous copy is
//! put back if the kill came between the two renames). Writers of one parent directory
//! take an exclusive lock on it (`flock`, Unix) for the write, so two runs never share a
//! temporary name; elsewhere, or where the file system refuses `flock`, it is skipped.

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
}

/// Why an output was refused or could not be written; the target is left as it was.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum OutputError {
    /// A file-system operation failed.
    #[error(transparent)]
    Io(#[from] IoError),
    /// The output path has no final name (e.g. `/` or `..`).
    #[error("{}: the output path has no final name", .0.display())]
    NoName(PathBuf),
    /// The output is one of the inputs (the same file, by identity).
    #[error("{}: the output is the input {}; not overwritten", output.display(), input.display())]
    IsInput {
        /// The output path.
        output: PathBuf,
        /// The input it is.
        input: PathBuf,
    },
    /// The output directory holds one of the inputs, which replacing it would delete.
    #[error("{}: the output directory holds the input {}; not replaced", output.display(), input.display())]
    ContainsInput {
        /// The output directory.
        output: PathBuf,
        /// The input inside it.
        input: PathBuf,
    },
    /// The output is a symbolic link: nothing is written through one.
    #[error("{}: is a symbolic link; nothing is written through it", .0.display())]
    Symlink(PathBuf),
    /// The output exists and is a device, FIFO, socket or directory where a regular file
    /// is written.
    #[error("{}: exists and is not a regular file (a device, FIFO, socket or directory); not replaced", .0.display())]
    NotRegular(PathBuf),
    /// The output directory's path exists and is not a directory.
    #[error("{}: exists and is not a directory; not replaced", .0.display())]
    NotADirectory(PathBuf),
    /// The output is read-only (no write permission bit): it is not replaced.
    #[error("{}: is read-only; not replaced", .0.display())]
    ReadOnly(PathBuf),
    /// The output directory is neither empty nor an earlier output.
    #[error("{}: a non-empty directory without {marker}, so not an earlier output; not replaced", path.display())]
    NotAnOutput {
        /// The directory.
        path: PathBuf,
        /// The file an earlier output holds.
        marker: String,
    },
}

/// The parent directory of `target` (`.` for a bare name) and its final name.
fn split(target: &Path) -> Result<(PathBuf, String), OutputError> {
    let name = target
        .file_name()
        .ok_or_else(|| OutputError::NoName(target.to_path_buf()))?
        .to_string_lossy()
        .into_owned();
    let parent = match target.parent() {
        Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
        _ => PathBuf::from("."),
    };
    Ok((parent, name))
}

/// FNV-1a, 64 bits: a stable hash of the target's name for its temporary names.
fn fnv1a(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325, |h, &b| {
        (h ^ u64::from(b)).wrapping_mul(0x0000_0100_0000_01b3)
    })
}

/// The temporary sibling of `target` with `suffix` (`tmp` or `old`): at most 48
/// characters of the name, then a hash of the whole name, so the name stays under 255
/// bytes whatever the target's length, and is the same on every run.
pub fn temp_path(target: &Path, suffix: &str) -> Result<PathBuf, OutputError> {
    let (parent, name) = split(target)?;
    let short: String = name.chars().take(48).collect();
    let hash = fnv1a(name.as_bytes());
    Ok(parent.join(format!(".{short}~{hash:016x}.slidemode-{suffix}")))
}

/// An exclusive lock on a directory, released when dropped.
struct DirLock {
    #[cfg(unix)]
    _file: fs::File,
}

/// Locks `dir` (blocking until another writer of it is done). On Unix `flock` on the
/// directory itself; elsewhere no lock. A file system without `flock` (some cluster file
/// systems refuse it) leaves the directory unlocked rather than failing the run: only two
/// runs writing the same target at the same moment could then clash.
fn lock_dir(dir: &Path) -> Result<DirLock, IoError> {
    #[cfg(unix)]
    {
        let file =
            fs::File::open(dir).map_err(|e| IoError::new("open the output directory", dir, e))?;
        // Best effort: a refused lock is not worth failing the output for.
        let _ = file.lock();
        Ok(DirLock { _file: file })
    }
    #[cfg(not(unix))]
    {
        let _ = dir;
        Ok(DirLock {})
    }
}

/// Whether `a` and `b` are the same file (device and inode on Unix, else canonical
/// paths).
fn same_file(a: &fs::Metadata, a_path: &Path, b: &fs::Metadata, b_path: &Path) -> bool {
    #[cfg(unix)]
    {
        use std::os::unix::fs::MetadataExt;
        let _ = (a_path, b_path);
        a.dev() == b.dev() && a.ino() == b.ino()
    }
    #[cfg(not(unix))]
    {
        let _ = (a, b);
        matches!((fs::canonicalize(a_path), fs::canonicalize(b_path)), (Ok(x), Ok(y)) if x == y)
    }
}

/// Whether a regular file may be written at `target`: it is absent, or a regular,
/// writable file that is none of `inputs`. Call it early to fail before expensive work;
/// [`write_file_atomically`] checks again.
pub fn check_file_target(target: &Path, inputs: &[&Path]) -> Result<(), OutputError> {
    split(target)?;
    let meta = match fs::symlink_metadata(target) {
        Ok(m) => m,
        Err(e) if e.kind() == io::ErrorKind::NotFound => return Ok(()),
        Err(e) => return Err(IoError::new("inspect", target, e).into()),
    };
    let path = || target.to_path_buf();
    if meta.file_type().is_symlink() {
        return Err(OutputError::Symlink(path()));
    }
    if !meta.is_file() {
        return Err(OutputError::NotRegular(path()));
    }
    for input in inputs {
        if let Ok(m) = fs::metadata(input)
            && same_file(&meta, target, &m, input)
        {
            return Err(OutputError::IsInput {
                output: path(),
                input: input.to_path_buf(),
            });
        }
    }
    if meta.permissions().readonly() {
        return Err(OutputError::ReadOnly(path()));
    }
    Ok(())
}

/// Whether [`write_dir_atomically`] may replace `target`: it is absent, or a writable
/// directory (not a symbolic link) that holds none of `inputs` and is empty or holds a
/// file named `marker` (an earlier output), so a mistyped `--out` cannot delete unrelated
/// data. Call it early to fail before expensive work.
pub fn check_replaceable(target: &Path, marker: &str, inputs: &[&Path]) -> Result<(), OutputError> {
    split(target)?;
    let meta = match fs::symlink_metadata(target) {
        Ok(m) => m,
        Err(e) if e.kind() == io::ErrorKind::NotFound => return Ok(()),
        Err(e) => return Err(IoError::new("inspect", target, e).into()),
    };
    let path = || target.to_path_buf();
    if meta.file_type().is_symlink() {
        return Err(OutputError::Symlink(path()));
    }
    if !meta.is_dir() {
        return Err(OutputError::NotADirectory(path()));
    }
    let dir = fs::canonicalize(target).map_err(|e| IoError::new("inspect", target, e))?;
    for input in inputs {
        if let Ok(p) = fs::canonicalize(input)
            && p.starts_with(&dir)
        {
            return Err(OutputError::ContainsInput {
                output: path(),
                input: input.to_path_buf(),
            });
        }
    }
    if meta.permissions().readonly() {
        return Err(OutputError::ReadOnly(path()));
    }
    let empty = fs::read_dir(target)
        .map_err(|e| IoError::new("read", target, e))?
        .next()
        .is_none();
    if empty || target.join(marker).is_file() {
        Ok(())
    } else {
        Err(OutputError::NotAnOutput {
            path: path(),
            marker: marker.to_string(),
        })
    }
}

/// Removes what is at `path` (a file, a link or a directory tree), if anything.
fn remove_any(path: &Path) -> Result<(), IoError> {
    let meta = match fs::symlink_metadata(path) {
        Ok(m) => m,
        Err(e) if e.kind() == io::ErrorKind::NotFound => return Ok(()),
        Err(e) => return Err(IoError::new("inspect", path, e)),
    };
    // `remove_dir_all` does not follow a symbolic link: it removes the link.
    if meta.is_dir() {
        fs::remove_dir_all(path)
    } else {
        fs::remove_file(path)
    }
    .map_err(|e| IoError::new("remove", path, e))
}

/// Creates `target` with the files `fill` writes, completely or not at all.
///
/// Under the parent directory's lock: what a killed earlier run left is cleaned up (its
/// temporary directory removed, a previous copy put back if `target` is missing), the
/// target is checked ([`check_replaceable`]), `fill` writes into a fresh temporary
/// directory beside `target`, and the temporary directory is renamed to `target` (an
/// existing `target` is first moved aside, then deleted). When `fill` or a rename fails,
/// the temporary directory is removed, an existing `target` is left as it was, and the
/// error is returned.
pub fn write_dir_atomically<E: From<OutputError>>(
    target: &Path,
    marker: &str,
    inputs: &[&Path],
    fill: impl FnOnce(&Path) -> Result<(), E>,
) -> Result<(), E> {
    let (parent, _) = split(target)?;
    check_replaceable(target, marker, inputs)?;
    fs::create_dir_all(&parent)
        .map_err(|e| OutputError::from(IoError::new("create", &parent, e)))?;
    let _lock = lock_dir(&parent).map_err(OutputError::from)?;
    let tmp = temp_path(target, "tmp")?;
    let old = temp_path(target, "old")?;
    recover(target, &tmp, &old).map_err(OutputError::from)?;
    check_replaceable(target, marker, inputs)?;
    fs::create_dir(&tmp).map_err(|e| OutputError::from(IoError::new("create", &tmp, e)))?;
    let result =
        fill(&tmp).and_then(|()| replace(&tmp, target, &old).map_err(|e| E::from(e.into())));
    if result.is_err() {
        // Best effort: the original error is the one worth reporting.
        let _ = fs::remove_dir_all(&tmp);
    }
    result
}

/// Cleans up after a run killed while writing `target`.
fn recover(target: &Path, tmp: &Path, old: &Path) -> Result<(), IoError> {
    remove_any(tmp)?;
    if fs::symlink_metadata(old).is_ok() {
        let old_is_dir = fs::symlink_metadata(old).is_ok_and(|m| m.is_dir());
        if old_is_dir && fs::symlink_metadata(target).is_err() {
            // Killed between moving the old output aside and renaming the new one in.
            fs::rename(old, target).map_err(|e| IoError::new("restore", old, e))?;
        } else {
            remove_any(old)?;
        }
    }
    Ok(())
}

fn replace(tmp: &Path, target: &Path, old: &Path) -> Result<(), IoError> {
    if fs::symlink_metadata(target).is_err() {
        return fs::rename(tmp, target).map_err(|e| IoError::new("rename", tmp, e));
    }
    // A non-empty directory cannot be renamed over: move the old one aside first.
    fs::rename(target, old).map_err(|e| IoError::new("rename", target, e))?;
    if let Err(e) = fs::rename(tmp, target) {
        // Put the old output back so the target is never missing after a failure.
        let _ = fs::rename(old, target);
        return Err(IoError::new("rename", tmp, e));
    }
    // The new output is complete and in place; a leftover old copy is only clutter.
    let _ = fs::remove_dir_all(old);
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
/// Under the parent directory's lock: the target is checked ([`check_file_target`]), a
/// temporary file a killed earlier run left is removed, `fill` writes (buffered) into a
/// new temporary file beside `target`, which is flushed, synced and renamed over
/// `target` (atomic on one file system). When `fill` or a write fails, the temporary file
/// is removed and `target` is left as it was.
#[allow(dead_code)] // the binary's; the examples write directories only
pub fn write_file_atomically<E: From<OutputError>>(
    target: &Path,
    inputs: &[&Path],
    fill: impl FnOnce(&mut dyn io::Write) -> Result<(), E>,
) -> Result<(), E> {
    let (parent, _) = split(target)?;
    check_file_target(target, inputs)?;
    let _lock = lock_dir(&parent).map_err(OutputError::from)?;
    check_file_target(target, inputs)?;
    let tmp = temp_path(target, "tmp")?;
    remove_any(&tmp).map_err(OutputError::from)?;
    // `create_new` fails on anything already there, a symbolic link included.
    let file = fs::File::create_new(&tmp)
        .map_err(|e| OutputError::from(IoError::new("create", &tmp, e)))?;
    let mut w = io::BufWriter::new(file);
    let result = fill(&mut w).and_then(|()| {
        let io = |op, e| E::from(OutputError::from(IoError::new(op, &tmp, e)));
        let file = w.into_inner().map_err(|e| io("write", e.into_error()))?;
        file.sync_all().map_err(|e| io("sync", e))?;
        drop(file);
        fs::rename(&tmp, target).map_err(|e| io("rename", e))
    });
    if result.is_err() {
        let _ = fs::remove_file(&tmp);
    }
    result
}
