//! Studies: the YAML definition and its validation, the designs and their expansion into runs,
//! the runs table's columns, and the parallel runner (sharded or whole, resumable).
//!
//! ```
//! use latdyn_study::{parse, Grid};
//! let yaml = "name: t\nvehicle: medium\ndesign:\n  full_factorial:\n    m: {span_pct: 50, steps: 7}\n    iz: {span_pct: 50, steps: 7}\n";
//! let study = parse(std::path::Path::new("t.yaml"), yaml).unwrap();
//! assert_eq!(Grid::new(&study).len(), 49);
//! ```

pub mod designs;
pub mod folder;
pub mod grid;
pub mod outputs;
pub mod runner;
pub mod runs_table;
pub mod shards;
pub mod spec;
pub mod suite;
pub mod yaml;

pub use designs::{Built, Factor, FactorRange, Method, SampleTag, Sampled, SampledKind};
pub use grid::{Grid, RunPoint};
pub use spec::{
    load, parse, parse_response, AnalysisKind, AnalysisSpec, Axis, BootstrapSpec, Design, Interactions, Levels, Study,
    VehicleDef, DEFAULT_MAX_RUNS,
};
