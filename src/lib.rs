//! latdyn: parametric studies of road-vehicle lateral dynamics after Grau (2002).
//!
//! A run flows through crates that Cargo keeps in order: `model` (vehicle, tire, dynamics,
//! integrators, response data) → `study` (YAML spec, grid, runner) → `store` (Parquet, manifest)
//! → `analysis` (regression) → `report` (tables, figures); `grau2002` is one client of them.
//! This crate re-exports them, runs a study from its runs to its report in one call
//! ([`run_study`], with the list of suite reports [`REPORTS`]) and holds the command line.
//!
//! ```
//! use latdyn::model::{simulate, ModelConfig, Preset};
//! let printed = simulate(&Preset::Medium.params(), &ModelConfig::THESIS).unwrap();
//! assert!((printed.response.steady_vy_mps.unwrap() + 0.479171894084).abs() < 1e-12);
//! ```

mod cli;
mod pipeline;

pub use cli::{run as run_cli, Cli, Command};
pub use pipeline::{build_report, fit_and_report, load_suite, lock_folder, run_study, StudyOutcome, REPORTS};

pub use grau2002;
pub use latdyn_analysis as analysis;
pub use latdyn_core::{error, Error, Result};
pub use latdyn_model as model;
pub use latdyn_report as report;
pub use latdyn_sensitivity as sensitivity;
pub use latdyn_store as store;
pub use latdyn_study as study;
