//! Reports of a study: regression tables (Markdown and CSV laid out like the dissertation's, and
//! aligned text for the terminal) and figures (PNG and SVG), deterministic byte for byte.
//!
//! ```
//! let rows = vec![vec!["a".to_string(), "bb".to_string()], vec!["ccc".to_string(), "d".to_string()]];
//! assert_eq!(latdyn_report::aligned(&rows), "a    bb\nccc  d\n");
//! ```

mod bars;
mod derivatives;
mod diagram;
mod figures;
mod frequency;
mod handling;
mod lane_change;
mod sensitivity;
mod tables;
mod text;
mod vehicles;

pub use figures::{
    variation_figure, write_chart, Chart, Curve, HPos, Marker, Note, Pos, RGBColor, Series, VPos, PALETTE,
};
pub use handling::HandlingReport;
pub use tables::{index_text, no_measurable_effect, sig, term_label, INDEX_RESOLUTION};
pub use text::aligned;
pub use vehicles::VehiclesReport;

use latdyn_analysis::Analysed;
use latdyn_core::{Error, Result};
use latdyn_study::Study;
use std::path::Path;

/// Writes `report/<analysis>.md` and `.csv` of every analysis block of `study` into `dir`, and
/// for sensitivity blocks a bar chart per vehicle and response (`<analysis>-<vehicle>-<response>.png/.svg`).
pub fn write_block_tables(study: &Study, analysed: &Analysed, dir: &Path) -> Result<()> {
    let report = dir.join("report");
    std::fs::create_dir_all(&report).map_err(|e| Error::io(&report, e))?;
    for spec in &study.analysis {
        let (md, csv) = if spec.kind.is_sensitivity() {
            let rows: Vec<_> = analysed.indices.rows.iter().filter(|r| r.analysis == spec.name).collect();
            let conv: Vec<_> = analysed.indices.convergence.iter().filter(|r| r.analysis == spec.name).collect();
            for vehicle in &spec.vehicles {
                for &response in &spec.responses {
                    let label = format!("{} ({})", study.name, study.model.label());
                    let chart = sensitivity::chart(&label, spec, vehicle, response, &rows);
                    let stem = report.join(format!("{}-{vehicle}-{}", spec.name, response.name()));
                    bars::write_bar_chart(&stem, &chart)?;
                }
            }
            (sensitivity::markdown(spec, &rows, &conv), sensitivity::csv(&rows))
        } else if spec.kind == latdyn_study::AnalysisKind::FrequencyResponse {
            frequency::tables(&study.name, spec, &analysed.frequency.0, &analysed.frequency.1)
        } else if spec.kind == latdyn_study::AnalysisKind::Derivatives {
            derivatives::tables(&study.name, spec, &analysed.derivatives)
        } else {
            let mine: Vec<_> = analysed.models.iter().enumerate().filter(|(_, m)| m.analysis == spec.name).collect();
            let models: Vec<_> = mine.iter().map(|(_, m)| *m).collect();
            let (mut md, csv) = tables::block_tables(spec, &models);
            if spec.kind == latdyn_study::AnalysisKind::Quadratic {
                let points: Vec<_> = mine.iter().map(|(i, m)| (*m, analysed.stationary_of(*i))).collect();
                md.push_str(&tables::stationary_section(&points));
            }
            (md, csv)
        };
        latdyn_store::atomic::write_bytes(&report.join(format!("{}.md", spec.name)), md.as_bytes())?;
        latdyn_store::atomic::write_bytes(&report.join(format!("{}.csv", spec.name)), csv.as_bytes())?;
    }
    Ok(())
}
