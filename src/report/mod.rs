//! Reports: tables (Markdown, CSV, text), figures, and the dissertation's comparison report.

pub mod consistency;
pub mod corrected;
pub mod figures;
pub mod fitted;
pub mod grau2002;
pub mod grau2002_figures;
pub mod published;
pub mod tables;
pub mod text;

use crate::error::{Error, Result};
use crate::study::suite::Suite;
use std::path::{Path, PathBuf};

/// Builds the report a suite names; returns the report's main file.
pub fn build_suite_report(report: &str, suite: &Suite, root: &Path) -> Result<PathBuf> {
    match report {
        "grau2002" => grau2002::build(suite, root),
        other => Err(Error::Usage(format!("unknown report `{other}`"))),
    }
}
