//! Files written under a temporary name and renamed into place when complete, so a killed
//! process never leaves a file that looks finished.

use latdyn_core::{Error, Result};
use std::fs::File;
use std::path::{Path, PathBuf};

/// The temporary name a file is written under before it is renamed to `path`.
pub fn temp_path(path: &Path) -> PathBuf {
    let name = path.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default();
    path.with_file_name(format!(".{name}.partial"))
}

/// Creates `path` through `write`, which receives the open temporary file.
pub fn write_with(path: &Path, write: impl FnOnce(File) -> Result<()>) -> Result<()> {
    let tmp = temp_path(path);
    let file = File::create(&tmp).map_err(|e| Error::io(&tmp, e))?;
    match write(file) {
        Ok(()) => commit(&tmp, path),
        Err(e) => {
            let _ = std::fs::remove_file(&tmp);
            Err(e)
        }
    }
}

/// Writes bytes atomically.
pub fn write_bytes(path: &Path, bytes: &[u8]) -> Result<()> {
    write_with(path, |mut f| {
        use std::io::Write;
        f.write_all(bytes).map_err(|e| Error::io(path, e))
    })
}

/// Flushes the temporary file to disk and renames it to its final name; on failure the
/// temporary file is removed.
pub fn commit(tmp: &Path, path: &Path) -> Result<()> {
    let done = File::open(tmp)
        .and_then(|f| f.sync_all())
        .map_err(|e| Error::io(tmp, e))
        .and_then(|_| std::fs::rename(tmp, path).map_err(|e| Error::io(path, e)));
    if done.is_err() {
        let _ = std::fs::remove_file(tmp);
    }
    done
}
