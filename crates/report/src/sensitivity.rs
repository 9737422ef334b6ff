//! Sensitivity tables (Markdown and CSV) and bar charts: Sobol' S1, ST and S2 with their
//! intervals, the interaction share ST − S1, a convergence table, and Morris μ, μ*, σ.

use crate::bars::{Bar, BarChart};
use crate::tables::{csv_num, csv_text, index_text, no_measurable_effect, response_label, sig, INDEX_RESOLUTION};
use latdyn_analysis::IndexRow;
use latdyn_core::Named;
use latdyn_model::{Param, Response};
use latdyn_study::{AnalysisKind, AnalysisSpec};
use std::fmt::Write;

/// Marks an index whose interval contains 0.
pub(crate) const CONTAINS_ZERO: &str = "†";

fn find<'a>(rows: &[&'a IndexRow], index: &str, f: Param, f2: Option<Param>) -> Option<&'a IndexRow> {
    rows.iter().copied().find(|r| r.index == index && r.factor == f && r.factor_2 == f2)
}

/// Whether an index row shows no measurable effect at `scale` (see [`no_measurable_effect`]).
fn negligible(r: &IndexRow, scale: f64) -> bool {
    r.estimate.is_some_and(|e| no_measurable_effect(e, r.ci_low.zip(r.ci_high), scale))
}

/// An index row's estimate alone, `0` where it shows no measurable effect at `scale`.
fn estimate_text(r: Option<&IndexRow>, scale: f64, digits: usize) -> String {
    r.and_then(|r| Some(index_text(r.estimate?, r.ci_low.zip(r.ci_high), scale, digits))).unwrap_or_else(|| "–".into())
}

/// `estimate [lo, hi]`, with † where the interval contains 0; `0` alone where the index shows
/// no measurable effect at `scale` (1 for Sobol' indices).
pub(crate) fn with_interval(r: Option<&IndexRow>, scale: f64) -> String {
    let Some(r) = r else { return "–".to_string() };
    let Some(e) = r.estimate else { return "–".to_string() };
    if negligible(r, scale) {
        return "0".to_string();
    }
    let mark = if r.interval_contains_zero() == Some(true) { CONTAINS_ZERO } else { "" };
    match (r.ci_low, r.ci_high) {
        (Some(l), Some(h)) => format!("{}{mark} [{}, {}]", sig(e, 3), sig(l, 3), sig(h, 3)),
        _ => sig(e, 4),
    }
}

/// Each distinct value of `key` over `rows`, in order of first appearance.
fn distinct<T: PartialEq>(rows: &[&IndexRow], key: impl Fn(&IndexRow) -> T) -> Vec<T> {
    let mut out: Vec<T> = Vec::new();
    for r in rows {
        let k = key(r);
        if !out.contains(&k) {
            out.push(k);
        }
    }
    out
}

fn factors_of(rows: &[&IndexRow]) -> Vec<Param> {
    distinct(rows, |r| r.factor)
}

fn responses_of(rows: &[&IndexRow]) -> Vec<Response> {
    distinct(rows, |r| r.response)
}

/// The CSV of index rows (the Parquet table's columns).
pub(crate) fn csv(rows: &[&IndexRow]) -> String {
    let mut out = String::from(
        "analysis,vehicle,response,method,index,factor,factor_2,estimate,ci_low,ci_high,confidence,interval_contains_zero,n_runs,n_samples,notes\n",
    );
    for r in rows {
        let _ = writeln!(
            out,
            "{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}",
            csv_text(&r.analysis),
            csv_text(&r.vehicle),
            r.response,
            r.method,
            r.index,
            r.factor.name(),
            r.factor_2.map_or("", |p| p.name()),
            csv_num(r.estimate),
            csv_num(r.ci_low),
            csv_num(r.ci_high),
            csv_num(r.confidence),
            r.interval_contains_zero().map_or(String::new(), |b| b.to_string()),
            r.n_runs,
            r.n_samples,
            csv_text(&r.notes)
        );
    }
    out
}

/// Markdown of one sobol or morris block.
pub(crate) fn markdown(spec: &AnalysisSpec, rows: &[&IndexRow], convergence: &[&IndexRow]) -> String {
    let mut md = String::new();
    let conf = spec.bootstrap.confidence * 100.0;
    match spec.kind {
        AnalysisKind::Sobol => {
            let _ = writeln!(
                md,
                "# {} (Sobol' indices)\n\nFirst-order S1 (Saltelli 2010) and total ST (Jansen 1999) indices, estimated as SALib 1.6 does \
                 on the output standardised over all runs; S2 (Saltelli 2002) where the design has the BA blocks. Intervals: \
                 {conf} % normal bootstrap ({} resamples, seed {}). {CONTAINS_ZERO} marks an interval that contains 0: \
                 the index is not distinguishable from no influence at this sample size. An index shown as 0 has no \
                 measurable effect: it and its interval lie within ±{} of the response's variance (the Parquet keeps the \
                 estimate). ST − S1 is the share of the variance the factor takes part in only through interactions.\n",
                spec.name, spec.bootstrap.resamples, spec.bootstrap.seed, sig(INDEX_RESOLUTION, 1)
            );
        }
        _ => {
            let _ = writeln!(
                md,
                "# {} (Morris screening)\n\nElementary effects per unit of the factor's range step: μ their mean, μ* the mean \
                 of their absolute values (Campolongo 2007, the ranking measure), σ their standard deviation (nonlinearity \
                 or interaction). μ* intervals: {conf} % normal bootstrap ({} resamples, seed {}). A measure shown as 0 \
                 has no measurable effect: it (and its interval) lie within ±{} of the response's largest μ*.\n",
                spec.name, spec.bootstrap.resamples, spec.bootstrap.seed, sig(INDEX_RESOLUTION, 1)
            );
        }
    }
    for vehicle in &spec.vehicles {
        let mine: Vec<&IndexRow> = rows.iter().copied().filter(|r| &r.vehicle == vehicle).collect();
        let factors = factors_of(&mine);
        let _ = writeln!(md, "## Vehicle: {vehicle}\n");
        if spec.kind == AnalysisKind::Sobol {
            summary_matrix(&mut md, &mine, &factors);
        }
        for response in responses_of(&mine) {
            let of: Vec<&IndexRow> = mine.iter().copied().filter(|r| r.response == response).collect();
            let (title, symbol) = response_label(response);
            let _ = writeln!(md, "### {title}{} (`{response}`)\n", symbol.map_or(String::new(), |s| format!(", {s}")));
            if let Some(r) = of.first() {
                let _ = writeln!(md, "{} runs, {} samples.\n", r.n_runs, r.n_samples);
            }
            if spec.kind == AnalysisKind::Sobol {
                let _ = writeln!(md, "| factor | S1 | ST | ST − S1 |\n|---|---|---|---:|");
                for &f in &factors {
                    let (s1, st) = (find(&of, "S1", f, None), find(&of, "ST", f, None));
                    let inter = match (s1.and_then(|r| r.estimate), st.and_then(|r| r.estimate)) {
                        (Some(a), Some(b)) => index_text(b - a, None, 1.0, 3),
                        _ => "–".to_string(),
                    };
                    let _ = writeln!(
                        md,
                        "| {} | {} | {} | {inter} |",
                        f.name(),
                        with_interval(s1, 1.0),
                        with_interval(st, 1.0)
                    );
                }
                let s2: Vec<&&IndexRow> = of.iter().filter(|r| r.index == "S2").collect();
                if !s2.is_empty() {
                    let _ = writeln!(md, "\n| pair | S2 |\n|---|---|");
                    for r in s2 {
                        let pair = format!("{} × {}", r.factor.name(), r.factor_2.map_or("", |p| p.name()));
                        let _ = writeln!(md, "| {pair} | {} |", with_interval(Some(r), 1.0));
                    }
                }
                convergence_table(&mut md, convergence, vehicle, response, &factors);
            } else {
                let _ = writeln!(md, "| factor | μ | μ* | σ |\n|---|---:|---|---:|");
                let scale = of
                    .iter()
                    .filter(|r| r.index == "mu_star")
                    .filter_map(|r| r.estimate)
                    .fold(0.0f64, |m, v| m.max(v.abs()));
                for &f in &factors {
                    let val = |i: &str| estimate_text(find(&of, i, f, None), scale, 4);
                    let _ = writeln!(
                        md,
                        "| {} | {} | {} | {} |",
                        f.name(),
                        val("mu"),
                        with_interval(find(&of, "mu_star", f, None), scale),
                        val("sigma")
                    );
                }
            }
            if let Some(note) = of.iter().map(|r| r.notes.as_str()).find(|n| !n.is_empty()) {
                let _ = writeln!(md, "\nNotes: {note}");
            }
            md.push('\n');
        }
    }
    md
}

/// Total indices of every response (rows) by factor (columns), and each response's interaction share.
fn summary_matrix(md: &mut String, rows: &[&IndexRow], factors: &[Param]) {
    let head: Vec<&str> = factors.iter().map(|f| f.name()).collect();
    let _ = writeln!(
        md,
        "Total indices ST by response (the largest in bold), Σ S1 and 1 − Σ S1, the share of the response's variance carried by interactions:\n\n| response | {} | Σ S1 | 1 − Σ S1 |\n|---|{}---:|---:|",
        head.join(" | "),
        "---:|".repeat(factors.len())
    );
    for response in responses_of(rows) {
        let of: Vec<&IndexRow> = rows.iter().copied().filter(|r| r.response == response).collect();
        let rows_st: Vec<Option<&IndexRow>> = factors.iter().map(|&f| find(&of, "ST", f, None)).collect();
        let best = rows_st.iter().flatten().filter_map(|r| r.estimate).fold(f64::NEG_INFINITY, f64::max);
        let cells: Vec<String> = rows_st
            .iter()
            .map(|r| match r.and_then(|r| r.estimate) {
                Some(v) if v == best => format!("**{}**", estimate_text(*r, 1.0, 3)),
                Some(_) => estimate_text(*r, 1.0, 3),
                None => "–".to_string(),
            })
            .collect();
        let first: Option<f64> = factors.iter().map(|&f| find(&of, "S1", f, None)?.estimate).sum();
        let _ = writeln!(
            md,
            "| `{response}` | {} | {} | {} |",
            cells.join(" | "),
            first.map_or("–".into(), |v| sig(v, 3)),
            first.map_or("–".into(), |v| sig(1.0 - v, 3))
        );
    }
    md.push('\n');
}

fn convergence_table(md: &mut String, rows: &[&IndexRow], vehicle: &str, response: Response, factors: &[Param]) {
    let mine: Vec<&IndexRow> =
        rows.iter().copied().filter(|r| r.vehicle == vehicle && r.response == response && r.index != "S2").collect();
    let mut sizes: Vec<u64> = mine.iter().map(|r| r.n_samples).collect();
    sizes.sort_unstable();
    sizes.dedup();
    if sizes.len() < 2 {
        return;
    }
    let head: Vec<String> = sizes.iter().map(|n| format!("N = {n}")).collect();
    let _ = writeln!(
        md,
        "\nConvergence (the same estimators on the first base samples):\n\n| index | {} |\n|---|{}",
        head.join(" | "),
        "---:|".repeat(sizes.len())
    );
    for &f in factors {
        for index in ["S1", "ST"] {
            let cells: Vec<String> = sizes
                .iter()
                .map(|&n| {
                    let r = mine.iter().find(|r| r.n_samples == n && r.index == index && r.factor == f);
                    estimate_text(r.copied(), 1.0, 3)
                })
                .collect();
            let _ = writeln!(md, "| {index} {} | {} |", f.name(), cells.join(" | "));
        }
    }
}

/// The bar chart of one response: S1 and ST (sobol) or μ* (morris) per factor with intervals.
/// `study` names the study and its model in the subtitle.
pub(crate) fn chart(
    study: &str,
    spec: &AnalysisSpec,
    vehicle: &str,
    response: Response,
    rows: &[&IndexRow],
) -> BarChart {
    let of: Vec<&IndexRow> = rows.iter().copied().filter(|r| r.vehicle == vehicle && r.response == response).collect();
    let factors = factors_of(&of);
    let bar = |r: Option<&IndexRow>| Bar {
        value: r.and_then(|r| r.estimate),
        interval: r.and_then(|r| Some((r.ci_low?, r.ci_high?))),
    };
    let series: Vec<(String, Vec<Bar>)> = match spec.kind {
        AnalysisKind::Sobol => ["S1", "ST"]
            .iter()
            .map(|i| (i.to_string(), factors.iter().map(|&f| bar(find(&of, i, f, None))).collect()))
            .collect(),
        _ => vec![("μ*".to_string(), factors.iter().map(|&f| bar(find(&of, "mu_star", f, None))).collect())],
    };
    let (title, _) = response_label(response);
    let method = if spec.kind == AnalysisKind::Sobol { "Sobol' indices" } else { "Morris μ*" };
    BarChart {
        title: format!("{method}: {title}"),
        subtitle: Some(format!(
            "{study} · {} · vehicle {vehicle} · {} runs · {:.0} % intervals",
            spec.name,
            of.first().map_or(0, |r| r.n_runs),
            spec.bootstrap.confidence * 100.0
        )),
        y_label: if spec.kind == AnalysisKind::Sobol { "index".into() } else { "μ* (response per range step)".into() },
        categories: factors.iter().map(|f| f.label().to_string()).collect(),
        series,
    }
}
