//! The dissertation's report, built from the suite's outputs: comparison.md and .csv (every
//! published cell, its reproductions and their explanations), corrected.md, elasticities.md,
//! sensitivity.md and the figures.

use crate::comparison::{cells, comparison_csv, comparison_md, table_5_1_vehicle};
use crate::corrected::corrected_md;
use crate::elasticities::elasticities_md;
use crate::explain::Evidence;
use crate::figures;
use crate::global::sensitivity_md;
use crate::published::Published;
use crate::sources::Sources;
use latdyn_core::{Error, Result};
use latdyn_store::atomic::write_bytes;
use latdyn_study::{Suite, SuiteReport};
use std::path::{Path, PathBuf};

/// Builds the report into `root/report` from the suite's runs under `root` and the published
/// tables in `published_dir`; returns comparison.md's path.
pub fn build(published_dir: &Path, root: &Path) -> Result<PathBuf> {
    let published = Published::load(published_dir)?;
    let src = Sources::read(root)?;
    let report = root.join("report");
    std::fs::create_dir_all(&report).map_err(|e| Error::io(&report, e))?;
    let (vehicle, scores) = table_5_1_vehicle(&published, &src.thesis_oat);
    let mut cells = cells(&published, &src, &vehicle);
    let evidence = Evidence::new(&published, &src, &vehicle);
    for c in cells.iter_mut() {
        c.explanation = evidence.explain(c);
    }
    write_bytes(&report.join("comparison.csv"), comparison_csv(&cells, &vehicle).as_bytes())?;
    let comparison = comparison_md(&cells, &vehicle, &scores, &published, &src);
    write_bytes(&report.join("comparison.md"), comparison.as_bytes())?;
    write_bytes(&report.join("corrected.md"), corrected_md(&src, &vehicle).as_bytes())?;
    write_bytes(&report.join("elasticities.md"), elasticities_md(&src, root, &vehicle)?.as_bytes())?;
    write_bytes(&report.join("sensitivity.md"), sensitivity_md(&src).as_bytes())?;
    figures::write_all(root, &report.join("figures"))?;
    Ok(report.join("comparison.md"))
}

/// The report of `studies/grau2002`, as its suite file's `report: grau2002` names it; the suite
/// file's `published:` gives the folder of the published tables.
pub struct Grau2002Report;

impl SuiteReport for Grau2002Report {
    fn name(&self) -> &'static str {
        "grau2002"
    }

    fn check(&self, suite: &Suite) -> Result<()> {
        published_dir(suite).map(|_| ())
    }

    fn build(&self, suite: &Suite, root: &Path) -> Result<PathBuf> {
        build(published_dir(suite)?, root)
    }
}

/// The folder of the published tables a suite file's `published:` names.
fn published_dir(suite: &Suite) -> Result<&Path> {
    suite.published.as_deref().ok_or_else(|| Error::Spec {
        file: suite.file(),
        line: None,
        column: None,
        key: "published".into(),
        message: "the grau2002 report needs the folder of the published tables".into(),
    })
}
