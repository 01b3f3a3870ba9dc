//! Writing outputs without losing data: the one home of every write to a file or to standard
//! output.
//!
//! - A regular file is replaced atomically: a temporary file in the same directory, written,
//!   given the old file's permissions, synced, then renamed over it — a reader sees the old
//!   contents or the new, never half of either, and a failed write leaves the old file whole.
//! - A symlink is followed (through chains of links) and its target replaced the same way; the
//!   link stays a link.
//! - Anything that is not a regular file — a named pipe, a character device, `/dev/stdout` — is
//!   written in place and never replaced: replacing `/dev/full` by a file would be data loss of
//!   another kind.
//! - A path in a missing directory is refused by [`check_output_path`] before any work.
//! - Every write is checked. A place the user cannot write to (no permission, a read-only
//!   filesystem) is bad input; a failure while writing (ENOSPC, EIO) is an internal failure.
//!   On standard output a closed pipe (`| head`) is not an error: the reader has what it wanted.

use std::io::Write;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicU64, Ordering};

use super::{Error, Result};

/// Makes sure `dir` is a directory we can write into (creating it if needed).
///
/// # Errors
/// [`Error::NotADirectory`] if `dir` is a file, [`Error::Write`] if it cannot be created.
pub fn prepare_dir(dir: &Path) -> Result<()> {
    if dir.is_file() {
        return Err(Error::NotADirectory(dir.to_path_buf()));
    }
    std::fs::create_dir_all(dir).map_err(|source| Error::Write {
        path: dir.to_path_buf(),
        source,
    })
}

/// Checks, before any work and without creating anything, that `dir` can hold a multi-file
/// output: it is a directory, or it is missing and its nearest existing ancestor is one (the
/// writer creates it then, after the work).
///
/// ```
/// use brdfnorm::report::files::check_output_dir;
/// use std::path::Path;
/// assert!(check_output_dir(Path::new("not-yet/made")).is_ok());
/// assert!(check_output_dir(Path::new("Cargo.toml")).is_err());
/// assert!(check_output_dir(Path::new("Cargo.toml/sub")).is_err());
/// ```
///
/// # Errors
/// [`Error::NotADirectory`] naming the path or the ancestor that is not a directory.
pub fn check_output_dir(dir: &Path) -> Result<()> {
    let mut at = Some(dir);
    while let Some(p) = at {
        if p.as_os_str().is_empty() {
            return Ok(());
        }
        match std::fs::metadata(p) {
            Ok(m) if m.is_dir() => return Ok(()),
            Ok(_) => return Err(Error::NotADirectory(p.to_path_buf())),
            Err(_) => at = p.parent(),
        }
    }
    Ok(())
}

/// Checks, before any work, that `path` can name an output file: its directory exists and is a
/// directory, and the path itself is not a directory.
///
/// ```
/// use brdfnorm::report::files::check_output_path;
/// assert!(check_output_path(std::path::Path::new("t.json")).is_ok());
/// assert!(check_output_path(std::path::Path::new("/no/such/dir/t.json")).is_err());
/// ```
///
/// # Errors
/// [`Error::MissingDirectory`] or [`Error::NotADirectory`] (bad input).
pub fn check_output_path(path: &Path) -> Result<()> {
    let dir = match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d,
        _ => Path::new("."),
    };
    match std::fs::metadata(dir) {
        Ok(m) if m.is_dir() => {}
        Ok(_) => return Err(Error::NotADirectory(dir.to_path_buf())),
        Err(_) => return Err(Error::MissingDirectory(dir.to_path_buf())),
    }
    if std::fs::metadata(path).is_ok_and(|m| m.is_dir()) {
        return Err(Error::NotAFile(path.to_path_buf()));
    }
    Ok(())
}

/// Writes `contents` to `dir/name` (see [`write_file`]).
///
/// # Errors
/// As [`write_file`].
pub fn write_atomic(dir: &Path, name: &str, contents: &[u8]) -> Result<PathBuf> {
    write_file(&dir.join(name), contents)
}

/// Writes `contents` to `path` by the rules of the module docs, and returns the path written
/// (a symlink's target).
///
/// ```
/// let dir = std::env::temp_dir().join(format!("brdfnorm-doc-{}", std::process::id()));
/// std::fs::create_dir_all(&dir).unwrap();
/// let f = dir.join("t.txt");
/// std::fs::write(&f, "old").unwrap();
/// std::os::unix::fs::symlink("t.txt", dir.join("link")).unwrap();
/// brdfnorm::report::files::write_file(&dir.join("link"), b"new").unwrap();
/// assert_eq!(std::fs::read_to_string(&f).unwrap(), "new");
/// assert!(std::fs::symlink_metadata(dir.join("link")).unwrap().file_type().is_symlink());
/// std::fs::remove_dir_all(&dir).unwrap();
/// ```
///
/// # Errors
/// [`Error::Write`] naming the path, [`Error::NotAFile`] for a directory.
pub fn write_file(path: &Path, contents: &[u8]) -> Result<PathBuf> {
    let err = |source| Error::Write {
        path: path.to_path_buf(),
        source,
    };
    let target = resolve_links(path).map_err(err)?;
    match std::fs::metadata(&target) {
        Ok(m) if m.is_dir() => Err(Error::NotAFile(path.to_path_buf())),
        Ok(m) if m.is_file() => replace(&target, contents, Some(m.permissions())).map_err(err),
        Ok(_) => {
            // A pipe or a device: written in place.
            let mut f = std::fs::OpenOptions::new()
                .write(true)
                .open(&target)
                .map_err(err)?;
            f.write_all(contents)
                .and_then(|()| f.flush())
                .map_err(err)?;
            Ok(target)
        }
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => {
            replace(&target, contents, None).map_err(err)
        }
        Err(e) => Err(err(e)),
    }
}

/// Writes `contents` to standard output. A closed pipe ends the output quietly.
///
/// # Errors
/// [`Error::Stdout`] for any other failure (a full disk behind a redirection, `/dev/full`).
pub fn write_stdout(contents: &[u8]) -> Result<()> {
    let mut out = std::io::stdout().lock();
    match out.write_all(contents).and_then(|()| out.flush()) {
        Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => Ok(()),
        Err(e) => Err(Error::Stdout(e)),
        Ok(()) => Ok(()),
    }
}

/// The path a chain of symlinks ends at (the path itself when it is not a link); relative links
/// are resolved against the link's directory. A dangling link gives the path it names, so that
/// writing creates it.
fn resolve_links(path: &Path) -> std::io::Result<PathBuf> {
    let mut p = path.to_path_buf();
    // As the kernel does (ELOOP after 40).
    for _ in 0..40 {
        match std::fs::symlink_metadata(&p) {
            Ok(m) if m.file_type().is_symlink() => {
                let to = std::fs::read_link(&p)?;
                p = match p.parent() {
                    Some(dir) if to.is_relative() => dir.join(to),
                    _ => to,
                };
            }
            _ => return Ok(p),
        }
    }
    Err(std::io::Error::other("too many levels of symbolic links"))
}

/// Replaces (or creates) the regular file `target` atomically, with `perms` if given.
fn replace(
    target: &Path,
    contents: &[u8],
    perms: Option<std::fs::Permissions>,
) -> std::io::Result<PathBuf> {
    static COUNTER: AtomicU64 = AtomicU64::new(0);
    let dir = match target.parent() {
        Some(d) if !d.as_os_str().is_empty() => d,
        _ => Path::new("."),
    };
    let name = target
        .file_name()
        .map_or_else(|| "out".into(), |n| n.to_string_lossy().into_owned());
    let tmp = dir.join(format!(
        ".{name}.tmp-{}-{}",
        std::process::id(),
        COUNTER.fetch_add(1, Ordering::Relaxed)
    ));
    let result = (|| {
        let mut f = std::fs::OpenOptions::new()
            .write(true)
            .create_new(true)
            .open(&tmp)?;
        f.write_all(contents)?;
        if let Some(p) = perms {
            f.set_permissions(p)?;
        }
        f.sync_all()?;
        std::fs::rename(&tmp, target)?;
        // The rename itself reaches the disk with the directory.
        if let Ok(d) = std::fs::File::open(dir) {
            let _ = d.sync_all();
        }
        Ok(target.to_path_buf())
    })();
    if result.is_err() {
        let _ = std::fs::remove_file(&tmp);
    }
    result
}
