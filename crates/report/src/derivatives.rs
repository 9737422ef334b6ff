//! The report of a `derivatives` block: per vehicle, the elasticities ∂y/∂p·p/y of its first run
//! (the nominal point of a one-at-a-time or centred design) as a response × parameter table (the
//! Markdown); every run's derivatives and elasticities as the CSV.

use crate::tables::{csv_num, csv_text, sig};
use latdyn_analysis::DerivativeRow;
use latdyn_core::Named;
use latdyn_study::AnalysisSpec;
use std::fmt::Write;

/// Markdown and CSV of one `derivatives` block.
pub(crate) fn tables(study: &str, spec: &AnalysisSpec, rows: &[DerivativeRow]) -> (String, String) {
    let rows: Vec<&DerivativeRow> = rows.iter().filter(|r| r.analysis == spec.name).collect();
    let mut md = String::new();
    let _ = writeln!(md, "# {} (exact derivatives and elasticities)\n", spec.name);
    let _ = writeln!(
        md,
        "Study `{study}`: ∂y/∂p of each run's responses by dual numbers through the same simulation, and the \
elasticity ∂y/∂p·p/y (the % change of y per 1 % change of p, at the run's point). – marks a response without a \
derivative: its definition reports a sample's time picked by a comparison (a step function of the parameters), or y = 0. \
Every run's values are in the CSV and `fits/derivatives.parquet`.\n"
    );
    for vehicle in &spec.vehicles {
        let mine: Vec<&&DerivativeRow> = rows.iter().filter(|r| &r.vehicle == vehicle).collect();
        let Some(first) = mine.first().map(|r| r.run_id) else {
            let _ = writeln!(md, "## Vehicle: {vehicle}\n\nNo run of this vehicle has the included statuses.\n");
            continue;
        };
        let _ = writeln!(md, "## Vehicle: {vehicle}, run {first}: elasticities\n");
        let mut head = String::from("| response | value |");
        for p in &spec.parameters {
            let _ = write!(head, " {} |", p.name());
        }
        let _ = writeln!(md, "{head}\n|---|---:|{}", "---:|".repeat(spec.parameters.len()));
        for r in &spec.responses {
            let cells: Vec<&&&DerivativeRow> = mine.iter().filter(|x| x.run_id == first && x.response == *r).collect();
            let Some(v) = cells.first() else { continue };
            let mut line = format!("| {} | {} |", r.name(), sig(v.value, 5));
            for p in &spec.parameters {
                let e = cells.iter().find(|x| x.parameter == *p).and_then(|x| x.elasticity);
                let _ = write!(line, " {} |", e.map_or_else(|| "–".to_string(), |e| sig(e, 4)));
            }
            let _ = writeln!(md, "{line}");
        }
        md.push('\n');
    }
    let mut csv = String::from("analysis,run_id,vehicle,response,parameter,value,derivative,elasticity\n");
    for r in &rows {
        let _ = writeln!(
            csv,
            "{},{},{},{},{},{},{},{}",
            csv_text(&r.analysis),
            r.run_id,
            csv_text(&r.vehicle),
            r.response.name(),
            r.parameter.name(),
            csv_num(Some(r.value)),
            csv_num(r.derivative),
            csv_num(r.elasticity)
        );
    }
    (md, csv)
}
