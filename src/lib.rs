//! latdyn: parametric studies of road-vehicle lateral dynamics after Grau (2002).
//!
//! A run flows through `model` (vehicle, tire, dynamics, integrator, response data) →
//! `study` (YAML spec, grid expansion, runner) → `store` (Parquet, manifest) →
//! `analysis` (regression) → `report` (tables, figures).

pub mod analysis;
pub mod cli;
pub mod error;
pub mod model;
pub mod report;
pub mod store;
pub mod study;
pub mod util;

pub use error::{Error, Result};
