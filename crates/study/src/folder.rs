//! An output folder as `latdyn run` leaves it: which study it holds, read from its runs files'
//! footer and checked against its manifest.

use crate::runs_table::META_YAML;
use crate::spec::{parse_stored, Study};
use latdyn_core::{Error, Result};
use latdyn_store::manifest::{Manifest, MANIFEST, SHARD_MANIFEST};
use std::path::{Path, PathBuf};

/// The study a runs file was written for, from its `latdyn.study_yaml` metadata.
pub fn study_of_runs_file(path: &Path) -> Result<Study> {
    let yaml = latdyn_store::table::read_metadata(path, META_YAML)?
        .ok_or_else(|| Error::data(path, format!("no `{META_YAML}` metadata: not written by latdyn")))?;
    parse_stored(path, &yaml)
}

/// The study an output folder was run with, from its runs files' metadata, checked against
/// the manifest (the folder's, or a shard's before merging).
pub fn study_of(dir: &Path) -> Result<Study> {
    if !dir.is_dir() {
        let what = if dir.exists() { "is not a folder" } else { "does not exist" };
        return Err(Error::Usage(format!("{}: {what}: give an output folder that `latdyn run` wrote", dir.display())));
    }
    let mut manifests = vec![dir.join(MANIFEST)];
    if let Ok(rd) = std::fs::read_dir(dir.join("runs")) {
        let mut shards: Vec<PathBuf> =
            rd.flatten().map(|e| e.path().join(SHARD_MANIFEST)).filter(|p| p.exists()).collect();
        shards.sort();
        manifests.extend(shards);
    }
    let path = manifests.iter().find(|p| p.exists()).ok_or_else(|| {
        Error::Usage(format!(
            "{}: no manifest.json and no finished runs/shard-K-of-N/: not a latdyn output folder, or nothing in it has finished",
            dir.display()
        ))
    })?;
    let manifest = Manifest::read(path)?;
    let first = manifest.files.first().ok_or_else(|| Error::data(path, "lists no runs files"))?;
    let study = study_of_runs_file(&dir.join(&first.path))?;
    if study.sha256() != manifest.study_sha256 {
        return Err(Error::data(
            dir.join(&first.path),
            "the study in the runs file does not match the manifest's study_sha256",
        ));
    }
    Ok(study)
}
