//! Reports of a study: regression tables (Markdown and CSV laid out like the dissertation's, and
//! aligned text for the terminal) and figures (PNG and SVG), deterministic byte for byte.
//!
//! ```
//! let rows = vec![vec!["a".to_string(), "bb".to_string()], vec!["ccc".to_string(), "d".to_string()]];
//! assert_eq!(latdyn_report::text::aligned(&rows), "a    bb\nccc  d\n");
//! ```

pub mod figures;
pub mod tables;
pub mod text;

use latdyn_analysis::models::ModelResult;
use latdyn_core::{Error, Result};
use latdyn_study::Study;
use std::path::Path;

/// Writes `report/<analysis>.md` and `.csv` of every analysis block of `study` into `dir`.
pub fn write_block_tables(study: &Study, models: &[ModelResult], dir: &Path) -> Result<()> {
    let report = dir.join("report");
    std::fs::create_dir_all(&report).map_err(|e| Error::io(&report, e))?;
    for spec in &study.analysis {
        let mine: Vec<_> = models.iter().filter(|m| m.analysis == spec.name).collect();
        let (md, csv) = tables::block_tables(spec, &mine);
        latdyn_store::atomic::write_bytes(&report.join(format!("{}.md", spec.name)), md.as_bytes())?;
        latdyn_store::atomic::write_bytes(&report.join(format!("{}.csv", spec.name)), csv.as_bytes())?;
    }
    Ok(())
}
