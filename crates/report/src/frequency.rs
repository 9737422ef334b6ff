//! The report of a `frequency_response` block: per vehicle, the ISO 7401 characteristic values
//! of each group of runs, and the one-at-a-time regressions on them (the Markdown); the values
//! per group as the CSV. The regressions' full statistics are in `fits/frequency_response*.parquet`.

use crate::tables::{csv_num, csv_text, sig};
use latdyn_analysis::{GroupRow, ValueFit, FREQUENCY_VALUES};
use latdyn_core::Named;
use latdyn_study::AnalysisSpec;
use std::fmt::Write;

fn cell(x: Option<f64>) -> String {
    x.map_or_else(|| "–".to_string(), |v| sig(v, 5))
}

/// Markdown and CSV of one `frequency_response` block.
pub(crate) fn tables(study: &str, spec: &AnalysisSpec, rows: &[GroupRow], fits: &[ValueFit]) -> (String, String) {
    let rows: Vec<&GroupRow> = rows.iter().filter(|r| r.analysis == spec.name).collect();
    let fits: Vec<&ValueFit> = fits.iter().filter(|f| f.analysis == spec.name).collect();
    let mut md = String::new();
    let _ = writeln!(md, "# {} (frequency response, ISO 7401 characteristic values)\n", spec.name);
    let _ = writeln!(
        md,
        "Study `{study}`: the sine-steer runs of each vehicle grouped by every factor but `frequency_hz`; per group the \
yaw-rate gain at 0 Hz, the resonance frequency and its peak/0 Hz gain ratio, the yaw-rate and lateral-acceleration phase \
lags at 1 Hz and the lateral-acceleration gain at 0 Hz (– where a group has none, e.g. no resonance).\n"
    );
    let factors: Vec<&str> = spec.terms.iter().map(|p| p.name()).collect();
    let mut csv = String::from("analysis,vehicle");
    for f in factors.iter().copied().chain(["n_frequencies"]).chain(FREQUENCY_VALUES) {
        let _ = write!(csv, ",{f}");
    }
    csv.push('\n');
    for vehicle in &spec.vehicles {
        let _ = writeln!(md, "## Vehicle: {vehicle}\n");
        let mut head = String::from("|");
        for f in factors.iter().copied().chain(["frequencies"]).chain(FREQUENCY_VALUES) {
            let _ = write!(head, " {f} |");
        }
        let _ = writeln!(md, "{head}\n|{}", "---:|".repeat(factors.len() + 1 + FREQUENCY_VALUES.len()));
        for r in rows.iter().filter(|r| &r.vehicle == vehicle) {
            let mut line = String::from("|");
            let _ = write!(csv, "{},{}", csv_text(&r.analysis), csv_text(&r.vehicle));
            for (_, v) in &r.factors {
                let _ = write!(line, " {} |", sig(*v, 5));
                let _ = write!(csv, ",{}", csv_num(Some(*v)));
            }
            let _ = write!(line, " {} |", r.n_frequencies);
            let _ = write!(csv, ",{}", r.n_frequencies);
            for v in r.values {
                let _ = write!(line, " {} |", cell(v));
                let _ = write!(csv, ",{}", csv_num(v));
            }
            let _ = writeln!(md, "{line}");
            csv.push('\n');
        }
        md.push('\n');
        let mine: Vec<&&ValueFit> = fits.iter().filter(|f| &f.vehicle == vehicle).collect();
        if mine.is_empty() {
            continue;
        }
        md.push_str(
            "### One-at-a-time regressions (Table 5.1's form)\n\n100·value/nominal value on the factor's % variation, \
linear (`simple`) and semi-log; the slope is % of the nominal value (semi-log: of its logarithm) per %.\n\n\
| value | factor | model | nominal value | intercept | slope | R² | notes |\n|---|---|---|---:|---:|---:|---:|---|\n",
        );
        for f in mine {
            let _ = writeln!(
                md,
                "| {} | {} | {} | {} | {} | {} | {} | {} |",
                f.value,
                f.factor.name(),
                f.model,
                cell(f.nominal_value),
                cell(f.intercept()),
                cell(f.slope()),
                cell(f.r_squared()),
                f.skipped.as_deref().unwrap_or("")
            );
        }
        md.push('\n');
    }
    (md, csv)
}
