//! What latdyn may remove from an output folder, and one writer per folder.
//!
//! A folder is latdyn's when its manifest or a resume journal says so. latdyn removes only the
//! files it writes there (runs parts, journals, manifests, fits, the report tables of the
//! study's analysis blocks, sbatch scripts and logs), never a whole directory, and refuses a
//! non-empty folder that is not its own. Writers take an advisory lock (`flock`) on a lock file
//! in the folder, which the kernel releases if the process dies.

use latdyn_core::{Error, Result};
use latdyn_store::manifest::{MANIFEST, PROGRESS, SHARD_MANIFEST};
use std::fs::File;
use std::io::{Read, Seek, Write};
use std::path::{Path, PathBuf};

/// The lock file a writer holds in the folder it writes.
pub(crate) const LOCK: &str = ".latdyn.lock";

/// Whether `name` is `part-NNNNN.parquet` or its temporary `.part-NNNNN.parquet.partial`.
fn is_part(name: &str) -> bool {
    let stem = name.strip_prefix('.').and_then(|n| n.strip_suffix(".partial")).unwrap_or(name);
    stem.strip_prefix("part-")
        .and_then(|r| r.strip_suffix(".parquet"))
        .is_some_and(|n| n.len() == 5 && n.bytes().all(|b| b.is_ascii_digit()))
}

/// Whether `name` is `shard-K-of-N`.
fn is_shard_dir(name: &str) -> bool {
    let num = |s: &str| !s.is_empty() && s.bytes().all(|b| b.is_ascii_digit());
    name.strip_prefix("shard-").and_then(|r| r.split_once("-of-")).is_some_and(|(k, n)| num(k) && num(n))
}

/// Whether `name` is `file` or the temporary name latdyn writes it under.
fn is_or_temp(name: &str, file: &str) -> bool {
    name == file || name == format!(".{file}.partial")
}

/// Whether the file at `rel` (relative to the output folder) is one latdyn writes there;
/// `analyses` are the analysis blocks whose report tables may be in `report/`.
pub(crate) fn is_latdyn_file(rel: &Path, analyses: &[String]) -> bool {
    let parts: Vec<&str> = rel.iter().filter_map(|c| c.to_str()).collect();
    let journal = |n: &str| is_or_temp(n, PROGRESS) || is_or_temp(n, SHARD_MANIFEST) || n == LOCK || is_part(n);
    match parts.as_slice() {
        [n] => *n == LOCK || is_or_temp(n, MANIFEST),
        ["runs", n] => journal(n),
        ["runs", shard, n] => is_shard_dir(shard) && journal(n),
        ["fits", n] => [
            "models.parquet",
            "terms.parquet",
            "frequency_response.parquet",
            "frequency_response_fits.parquet",
            "derivatives.parquet",
        ]
        .iter()
        .any(|f| is_or_temp(n, f)),
        ["report", n] => {
            analyses.iter().any(|a| is_or_temp(n, &format!("{a}.md")) || is_or_temp(n, &format!("{a}.csv")))
        }
        ["slurm", n] => n.ends_with(".sbatch") || n.ends_with(".out") || n.ends_with(".sbatch.partial"),
        _ => false,
    }
}

/// Every file below `dir`, relative to `root`, sorted.
fn files_below(root: &Path, dir: &Path, out: &mut Vec<PathBuf>) -> Result<()> {
    let entries = match std::fs::read_dir(dir) {
        Ok(e) => e,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(()),
        Err(e) => return Err(Error::io(dir, e)),
    };
    let mut paths: Vec<PathBuf> = entries.flatten().map(|e| e.path()).collect();
    paths.sort();
    for p in paths {
        if p.is_dir() && !p.is_symlink() {
            files_below(root, &p, out)?;
        } else {
            out.push(p.strip_prefix(root).unwrap_or(&p).to_path_buf());
        }
    }
    Ok(())
}

/// Whether a manifest or a resume journal says that latdyn wrote `out`.
pub(crate) fn is_latdyn_folder(out: &Path) -> bool {
    let runs = out.join("runs");
    let shard_journal = std::fs::read_dir(&runs).into_iter().flatten().flatten().any(|e| {
        let p = e.path();
        e.file_name().to_str().is_some_and(is_shard_dir)
            && (p.join(PROGRESS).exists() || p.join(SHARD_MANIFEST).exists())
    });
    out.join(MANIFEST).exists() || runs.join(PROGRESS).exists() || shard_journal
}

/// The files below `out` that latdyn did not write, relative to `out`.
pub(crate) fn foreign_files(out: &Path, analyses: &[String]) -> Result<Vec<PathBuf>> {
    let mut all = Vec::new();
    files_below(out, out, &mut all)?;
    Ok(all.into_iter().filter(|f| !is_latdyn_file(f, analyses)).collect())
}

/// Refuses (exit 2) an output folder that holds files but is not latdyn's, naming the first.
pub fn check_owned(out: &Path, analyses: &[String]) -> Result<()> {
    if is_latdyn_folder(out) {
        return Ok(());
    }
    match foreign_files(out, analyses)?.first() {
        None => Ok(()),
        Some(f) => Err(Error::Usage(format!(
            "{}: not a latdyn output folder (no manifest.json or resume journal says latdyn wrote it) and it holds `{}`; \
             latdyn removes only what it wrote: choose an empty or new --out",
            out.display(),
            f.display()
        ))),
    }
}

/// Removes latdyn's files below `dir` (inside output folder `out`), then the directories left
/// empty; returns the foreign files left in place, relative to `out`. The `slurm/` folder (job
/// scripts and logs, which outlive a run) is left as it is.
pub(crate) fn clear(out: &Path, dir: &Path, analyses: &[String]) -> Result<Vec<PathBuf>> {
    let mut files = Vec::new();
    files_below(out, dir, &mut files)?;
    let mut foreign = Vec::new();
    for rel in files {
        if rel.starts_with("slurm") {
            continue;
        }
        if !is_latdyn_file(&rel, analyses) {
            foreign.push(rel);
        } else if rel.file_name().is_some_and(|n| n != LOCK) {
            remove_file(&out.join(&rel))?;
        }
    }
    remove_empty_dirs(dir, dir == out)?;
    Ok(foreign)
}

/// Removes a file; one that is already gone is fine.
pub(crate) fn remove_file(p: &Path) -> Result<()> {
    match std::fs::remove_file(p) {
        Err(e) if e.kind() != std::io::ErrorKind::NotFound => Err(Error::io(p, e)),
        _ => Ok(()),
    }
}

/// Removes the empty directories below `dir` (and `dir` itself unless `keep`).
fn remove_empty_dirs(dir: &Path, keep: bool) -> Result<()> {
    let Ok(entries) = std::fs::read_dir(dir) else { return Ok(()) };
    for e in entries.flatten() {
        if e.path().is_dir() && !e.path().is_symlink() {
            remove_empty_dirs(&e.path(), false)?;
        }
    }
    if !keep && std::fs::read_dir(dir).is_ok_and(|mut d| d.next().is_none()) {
        std::fs::remove_dir(dir).map_err(|e| Error::io(dir, e))?;
    }
    Ok(())
}

/// An advisory lock on a folder, held until dropped (or the process dies). The lock file holds
/// the holder's pid while it is held and is emptied on release: it stays in the folder, as the
/// `flock` protocol needs one file that every writer opens (a removed file would let a writer
/// that opened it lock a file the next one no longer finds).
#[derive(Debug)]
pub struct FolderLock {
    file: File,
}

impl Drop for FolderLock {
    fn drop(&mut self) {
        // still held here: no other writer reads or writes the file until it is closed
        let _ = self.file.set_len(0);
    }
}

impl FolderLock {
    /// Takes the lock of `dir` (created if missing), or says which process holds it (exit 2).
    pub fn acquire(dir: &Path) -> Result<FolderLock> {
        std::fs::create_dir_all(dir).map_err(|e| Error::io(dir, e))?;
        let path = dir.join(LOCK);
        let mut file = std::fs::OpenOptions::new()
            .read(true)
            .write(true)
            .create(true)
            .truncate(false)
            .open(&path)
            .map_err(|e| Error::io(&path, e))?;
        match file.try_lock() {
            Ok(()) => {}
            Err(std::fs::TryLockError::WouldBlock) => {
                let mut pid = String::new();
                let _ = file.read_to_string(&mut pid);
                let pid = pid.trim();
                let who = if pid.is_empty() { String::new() } else { format!(" (pid {pid})") };
                return Err(Error::Usage(format!(
                    "{}: another latdyn process{who} is writing this folder; wait for it to finish or choose another --out",
                    dir.display()
                )));
            }
            Err(std::fs::TryLockError::Error(e)) => return Err(Error::io(&path, e)),
        }
        let id = std::process::id().to_string();
        let write = file.set_len(0).and_then(|_| file.rewind()).and_then(|_| file.write_all(id.as_bytes()));
        write.map_err(|e| Error::io(&path, e))?;
        Ok(FolderLock { file })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn latdyn_files_are_recognized_by_place_and_name_and_nothing_else() {
        let a = vec!["table-5.2".to_string()];
        for own in [
            "manifest.json",
            ".latdyn.lock",
            "runs/part-00003.parquet",
            "runs/.part-00003.parquet.partial",
            "runs/.progress.json",
            "runs/shard-2-of-4/part-00000.parquet",
            "runs/shard-2-of-4/.manifest.json",
            "fits/models.parquet",
            "report/table-5.2.md",
            "report/table-5.2.csv",
            "slurm/f-array.sbatch",
            "slurm/123_0.out",
        ] {
            assert!(is_latdyn_file(Path::new(own), &a), "{own}");
        }
        for foreign in [
            "notes.txt",
            "runs/notes.txt",
            "runs/part-3.parquet",
            "runs/mine.parquet",
            "runs/shard-x-of-4/part-00000.parquet",
            "report/thesis-draft.md",
            "fits/other.parquet",
            "report/sub/table-5.2.md",
        ] {
            assert!(!is_latdyn_file(Path::new(foreign), &a), "{foreign}");
        }
    }

    #[test]
    fn clearing_removes_only_latdyns_files_and_reports_the_others() {
        let tmp = tempfile::tempdir().unwrap();
        let out = tmp.path();
        for f in ["manifest.json", "runs/part-00000.parquet", "runs/notes.txt", "report/a.md", "report/draft.md"] {
            std::fs::create_dir_all(out.join(f).parent().unwrap()).unwrap();
            std::fs::write(out.join(f), "x").unwrap();
        }
        let left = clear(out, out, &["a".to_string()]).unwrap();
        assert_eq!(left, vec![PathBuf::from("report/draft.md"), PathBuf::from("runs/notes.txt")]);
        assert!(!out.join("manifest.json").exists() && !out.join("report/a.md").exists());
        assert!(out.join("runs/notes.txt").exists() && out.join("report/draft.md").exists());
    }

    #[test]
    fn a_second_lock_on_a_folder_is_refused_with_the_holders_pid() {
        let tmp = tempfile::tempdir().unwrap();
        let held = FolderLock::acquire(tmp.path()).unwrap();
        let e = FolderLock::acquire(tmp.path()).unwrap_err().to_string();
        assert!(e.contains(&format!("another latdyn process (pid {})", std::process::id())), "{e}");
        drop(held);
        assert_eq!(std::fs::read(tmp.path().join(LOCK)).unwrap(), b"", "no stale pid after release");
        assert!(FolderLock::acquire(tmp.path()).is_ok());
    }
}
