//! Studies: the YAML definition, its expansion into runs, and the parallel runner.

pub mod grid;
pub mod runner;
pub mod shards;
pub mod spec;
pub mod suite;
pub mod yaml;

pub use grid::{Grid, RunPoint};
pub use spec::{load, parse, Study};
