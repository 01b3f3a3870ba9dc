//! Writing outputs safely: into the output directory through a temporary file and a rename, so
//! that no reader ever sees a half-written file, with errors that name the path.

use std::io::Write;
use std::path::{Path, PathBuf};

use crate::error::{Error, Result};

/// Makes sure `dir` is a directory we can write into (creating it if needed).
///
/// # Errors
/// [`Error::Io`] if `dir` is a file or cannot be created.
pub fn prepare_dir(dir: &Path) -> Result<()> {
    if dir.is_file() {
        return Err(Error::Io(format!(
            "cannot write into {}: it is a file, not a directory",
            dir.display()
        )));
    }
    std::fs::create_dir_all(dir)
        .map_err(|e| Error::Io(format!("cannot create {}: {e}", dir.display())))
}

/// Writes `contents` to `dir/name` atomically (temporary file in the same directory, then rename).
///
/// # Errors
/// [`Error::Io`] naming the path.
pub fn write_atomic(dir: &Path, name: &str, contents: &[u8]) -> Result<PathBuf> {
    let target = dir.join(name);
    let tmp = dir.join(format!(".{name}.tmp-{}", std::process::id()));
    let fail = |e: std::io::Error| Error::Io(format!("cannot write {}: {e}", target.display()));
    let result = (|| {
        let mut f = std::fs::File::create(&tmp)?;
        f.write_all(contents)?;
        f.sync_all()?;
        std::fs::rename(&tmp, &target)
    })();
    if let Err(e) = result {
        let _ = std::fs::remove_file(&tmp);
        return Err(fail(e));
    }
    Ok(target)
}
