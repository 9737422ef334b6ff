//! Studies: the YAML definition and its validation, the designs and their expansion into runs,
//! the runs table's columns, and the parallel runner (sharded or whole, resumable).
//!
//! ```
//! use latdyn_study::{parse, Grid};
//! let yaml = "name: t\nvehicle: medium\ndesign:\n  full_factorial:\n    m: {span_pct: 50, steps: 7}\n    iz: {span_pct: 50, steps: 7}\n";
//! let study = parse(std::path::Path::new("t.yaml"), yaml).unwrap();
//! assert_eq!(Grid::new(&study).len(), 49);
//! ```

// folder, outputs, runner, shards and suite are the namespaces the commands call by path; the
// other modules are private, their types re-exported below.
mod designs;
pub mod folder;
mod grid;
pub mod outputs;
pub mod runner;
mod runs_table;
pub mod shards;
mod spec;
pub mod suite;
mod yaml;

pub use designs::{Built, Factor, FactorRange, Method, SampleTag, Sampled, SampledKind};
pub use grid::{Grid, RunPoint};
pub use spec::{
    load, parse, parse_response, AnalysisKind, AnalysisSpec, Axis, BootstrapSpec, Design, Interactions, Levels, Study,
    VehicleDef, DEFAULT_MAX_RUNS,
};
