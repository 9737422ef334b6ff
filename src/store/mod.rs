//! Storage: the runs table in Parquet, fitted models, the manifest, atomic file writes, time
//! histories.

pub mod atomic;
pub mod fits;
pub mod manifest;
pub mod runs;
pub mod timeseries;
