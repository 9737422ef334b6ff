//! `manifest.json` (written last, when a run is complete) and `.progress.json` (the parts
//! completed so far, with checksums, for `--resume`).

use latdyn_core::{Error, Result};
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use std::path::Path;

pub const MANIFEST: &str = "manifest.json";
/// A shard's manifest, inside its `runs/shard-K-of-N/` folder; hidden, so that readers of the
/// `runs/` folder (pandas, pyarrow, DuckDB globs) see only Parquet files.
pub const SHARD_MANIFEST: &str = ".manifest.json";
pub const PROGRESS: &str = ".progress.json";

/// One complete Parquet file of the runs table.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FileEntry {
    /// Path relative to the output folder.
    pub path: String,
    pub first_run_id: u64,
    pub runs: u64,
    pub bytes: u64,
    pub sha256: String,
    pub runs_by_status: BTreeMap<String, u64>,
}

/// A block of run_ids computed by one process (the whole grid when not sharded).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub struct ShardInfo {
    pub index: u32,
    pub count: u32,
    pub first_run_id: u64,
    pub end_run_id: u64,
}

/// What a run wrote: the manifest's content, also the progress journal's.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Manifest {
    pub latdyn_version: String,
    pub study: String,
    pub study_sha256: String,
    pub runs_total: u64,
    pub runs_by_status: BTreeMap<String, u64>,
    pub wall_time_s: f64,
    pub threads: usize,
    pub shard: Option<ShardInfo>,
    pub files: Vec<FileEntry>,
}

impl Manifest {
    pub fn read(path: &Path) -> Result<Manifest> {
        let text = std::fs::read_to_string(path).map_err(|e| Error::io(path, e))?;
        serde_json::from_str(&text).map_err(|e| Error::data(path, format!("not a latdyn manifest: {e}")))
    }

    pub fn write(&self, path: &Path) -> Result<()> {
        let mut text = serde_json::to_string_pretty(self).expect("a manifest serializes");
        text.push('\n');
        super::atomic::write_bytes(path, text.as_bytes())
    }
}

/// SHA-256 of a file, hex.
pub fn sha256_file(path: &Path) -> Result<String> {
    use sha2::{Digest, Sha256};
    use std::io::Read;
    let mut f = std::fs::File::open(path).map_err(|e| Error::io(path, e))?;
    let mut h = Sha256::new();
    let mut buf = vec![0u8; 1 << 20];
    loop {
        let n = f.read(&mut buf).map_err(|e| Error::io(path, e))?;
        if n == 0 {
            break;
        }
        h.update(&buf[..n]);
    }
    Ok(h.finalize().iter().map(|b| format!("{b:02x}")).collect())
}
