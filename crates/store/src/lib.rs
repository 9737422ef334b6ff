//! Output folders on disk: Parquet tables described by their columns (no knowledge of studies),
//! the manifest and resume journal, and atomic writes so a killed process never leaves a file
//! that looks finished.
//!
//! ```
//! use latdyn_store::table::{write_table, read_i64_column, Column, Values};
//! let dir = std::env::temp_dir().join(format!("latdyn-store-doc-{}", std::process::id()));
//! std::fs::create_dir_all(&dir).unwrap();
//! let path = dir.join("t.parquet");
//! write_table(&path, &[Column::new("run_id", false, Values::I64(vec![Some(0), Some(1)]))]).unwrap();
//! assert_eq!(read_i64_column(&path, "run_id").unwrap(), vec![0, 1]);
//! # std::fs::remove_dir_all(&dir).unwrap();
//! ```

pub mod atomic;
pub mod manifest;
pub mod table;
pub mod timeseries;
