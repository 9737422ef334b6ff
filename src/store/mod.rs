//! Storage: the runs table in Parquet, the manifest, atomic file writes, time histories.

pub mod atomic;
pub mod manifest;
pub mod runs;
pub mod timeseries;
