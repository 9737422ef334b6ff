//! Sobol' and Morris indices of a study's responses, estimated on its runs in run_id order (the
//! layout SALib's analyzers take), with the design's structure checked first: a base sample or
//! trajectory with a run that lacks the response is never silently dropped.

use super::data::{self, Runs};
use latdyn_core::{Error, Result};
use latdyn_model::{Param, Response};
use latdyn_sensitivity::morris_indices::{self, MorrisIndices};
use latdyn_sensitivity::sobol_indices::{self, Bootstrap, Estimate, SobolIndices};
use latdyn_study::{AnalysisKind, AnalysisSpec, Built, Grid, Method, Sampled, Study};
use rayon::prelude::*;
use std::path::Path;

/// One index of one response: a row of `fits/sensitivity.parquet`.
#[derive(Debug, Clone, PartialEq)]
pub struct IndexRow {
    pub analysis: String,
    pub vehicle: String,
    pub response: Response,
    /// `sobol` or `morris`.
    pub method: &'static str,
    /// `S1`, `ST`, `S2`, `mu`, `mu_star` or `sigma`.
    pub index: &'static str,
    pub factor: Param,
    /// The second factor of an `S2`.
    pub factor_2: Option<Param>,
    pub estimate: Option<f64>,
    pub ci_low: Option<f64>,
    pub ci_high: Option<f64>,
    /// The intervals' confidence level, where the index has one.
    pub confidence: Option<f64>,
    /// Runs the estimate used.
    pub n_runs: u64,
    /// Base samples (sobol) or trajectories (morris) the estimate used.
    pub n_samples: u64,
    pub notes: String,
}

impl IndexRow {
    /// An interval that contains 0: the index is not distinguishable from no influence.
    pub fn interval_contains_zero(&self) -> Option<bool> {
        Some(self.ci_low? <= 0.0 && 0.0 <= self.ci_high?)
    }
}

/// The indices of every sobol and morris block of `study`, and the sobol convergence rows
/// (the same estimators on the first quarter and half of the base samples).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Indices {
    pub rows: Vec<IndexRow>,
    pub convergence: Vec<IndexRow>,
}

/// Estimates every sensitivity block of `study` on the runs in `dir`.
pub(crate) fn estimate_study(study: &Study, dir: &Path) -> Result<Indices> {
    let mut out = Indices::default();
    let Some(design) = study.design.sampled() else { return Ok(out) };
    let grid = Grid::new(study);
    for spec in study.analysis.iter().filter(|a| a.kind.is_sensitivity()) {
        for vehicle in &spec.vehicles {
            let runs = data::load(dir, vehicle, &[], &spec.responses)?;
            let expected = grid.built().map_or(0, Built::len);
            if runs.len() as u64 != expected {
                return Err(Error::data(
                    dir.join("runs"),
                    format!(
                        "vehicle `{vehicle}` has {} runs, the `{}` design {expected}: the analysis needs every run of the design",
                        runs.len(),
                        design.method.kind()
                    ),
                ));
            }
            // responses in parallel (the bootstrap dominates), collected in their order
            let per_response: Vec<Indices> = spec
                .responses
                .par_iter()
                .map(|&response| {
                    let y = response_values(spec, &runs, response);
                    let ctx = Context { spec, vehicle, response, design };
                    let mut one = Indices::default();
                    match (spec.kind, grid.built()) {
                        (AnalysisKind::Sobol, Some(Built::Saltelli(_))) => sobol(&ctx, &y, &mut one),
                        (AnalysisKind::Morris, Some(Built::Morris(m))) => morris(&ctx, m, &y, &mut one),
                        _ => unreachable!("the study file validation pairs the analysis with its design"),
                    }
                    one
                })
                .collect();
            for one in per_response {
                out.rows.extend(one.rows);
                out.convergence.extend(one.convergence);
            }
        }
    }
    Ok(out)
}

/// A run's response where its status is included, `missing_as` where it has none, else None.
fn response_values(spec: &AnalysisSpec, runs: &Runs, response: Response) -> Vec<Option<f64>> {
    let values = runs.response(response);
    (0..runs.len())
        .map(|i| {
            if !spec.include_status.contains(&runs.status[i]) {
                return None;
            }
            values[i].or(spec.missing_as).filter(|v| v.is_finite())
        })
        .collect()
}

struct Context<'a> {
    spec: &'a AnalysisSpec,
    vehicle: &'a str,
    response: Response,
    design: &'a Sampled,
}

impl Context<'_> {
    fn row(&self, method: &'static str, index: &'static str, factor: Param) -> IndexRow {
        IndexRow {
            analysis: self.spec.name.clone(),
            vehicle: self.vehicle.to_string(),
            response: self.response,
            method,
            index,
            factor,
            factor_2: None,
            estimate: None,
            ci_low: None,
            ci_high: None,
            confidence: None,
            n_runs: 0,
            n_samples: 0,
            notes: String::new(),
        }
    }

    /// One row per factor and index without an estimate, carrying why.
    fn unestimated(&self, method: &'static str, indices: &[&'static str], notes: &str, out: &mut Vec<IndexRow>) {
        for f in &self.design.factors {
            for &index in indices {
                let mut r = self.row(method, index, f.param);
                r.notes = notes.to_string();
                out.push(r);
            }
        }
    }

    fn boot(&self) -> Bootstrap {
        let b = self.spec.bootstrap;
        Bootstrap { resamples: b.resamples, confidence: b.confidence, seed: b.seed }
    }

    fn with(&self, mut row: IndexRow, e: &Estimate, n_runs: u64, n_samples: u64, notes: &str) -> IndexRow {
        row.estimate = Some(e.estimate);
        row.ci_low = Some(e.ci_low);
        row.ci_high = Some(e.ci_high);
        row.confidence = Some(self.spec.bootstrap.confidence);
        row.n_runs = n_runs;
        row.n_samples = n_samples;
        row.notes = notes.to_string();
        row
    }
}

/// Which base samples (or trajectories) of `rows`-row blocks are complete, and a sentence on
/// the incomplete ones naming the blocks their missing runs sit in.
fn completeness(
    y: &[Option<f64>],
    rows: usize,
    block_of: &dyn Fn(usize) -> String,
    what: &str,
) -> (Vec<usize>, String) {
    let mut complete = Vec::new();
    // (block, first row position in the sample, missing runs), listed in the layout's order
    let mut missing_by_block: Vec<(String, usize, usize)> = Vec::new();
    for (s, chunk) in y.chunks(rows).enumerate() {
        if chunk.iter().all(Option::is_some) {
            complete.push(s);
            continue;
        }
        for (k, v) in chunk.iter().enumerate() {
            if v.is_none() {
                let b = block_of(k);
                match missing_by_block.iter_mut().find(|(x, _, _)| *x == b) {
                    Some(e) => {
                        e.1 = e.1.min(k);
                        e.2 += 1;
                    }
                    None => missing_by_block.push((b, k, 1)),
                }
            }
        }
    }
    missing_by_block.sort_by_key(|b| b.1);
    let total = y.len() / rows;
    let broken = total - complete.len();
    if broken == 0 {
        return (complete, String::new());
    }
    let runs: usize = missing_by_block.iter().map(|b| b.2).sum();
    let blocks: Vec<String> = missing_by_block.iter().map(|(b, _, n)| format!("{b}: {n}")).collect();
    let note = format!(
        "{broken} of {total} {what} have a run that is not ok or lacks the response ({runs} runs; by block {})",
        blocks.join(", ")
    );
    (complete, note)
}

/// The notes to estimate with, or None (with the refusal written as unestimated rows) when
/// incomplete samples may not be dropped.
fn refuse_or_drop(
    ctx: &Context,
    note: &str,
    complete: &[usize],
    method: &'static str,
    indices: &[&'static str],
    out: &mut Vec<IndexRow>,
) -> Option<String> {
    if note.is_empty() {
        return Some(String::new());
    }
    if !ctx.spec.drop_incomplete {
        let why = format!("{note}: not estimated, since leaving them out could bias the indices (set `drop_incomplete: true` to accept that, or `missing_as`)");
        ctx.unestimated(method, indices, &why, out);
        return None;
    }
    Some(format!(
        "{note}; they are left out whole (`drop_incomplete`), {} kept: the indices describe the region where every run succeeded and may be biased",
        complete.len()
    ))
}

fn sobol(ctx: &Context, y: &[Option<f64>], out: &mut Indices) {
    let Method::Sobol { second_order, .. } = ctx.design.method else { unreachable!("a sobol design") };
    let d = ctx.design.factors.len();
    let rows = if second_order { 2 * d + 2 } else { d + 2 };
    let block_of = |k: usize| {
        match k {
            0 => "A",
            k if k <= d => "AB",
            k if k < rows - 1 => "BA",
            _ => "B",
        }
        .to_string()
    };
    let (complete, note) = completeness(y, rows, &block_of, "base samples");
    let factors: Vec<Param> = ctx.design.factors.iter().map(|f| f.param).collect();
    let Some(notes) = refuse_or_drop(ctx, &note, &complete, "sobol", &["S1", "ST"], &mut out.rows) else {
        return;
    };
    let values: Vec<f64> =
        complete.iter().flat_map(|&s| y[s * rows..(s + 1) * rows].iter().map(|v| v.expect("complete"))).collect();
    let n = complete.len() as u64;
    let push = |target: &mut Vec<IndexRow>, s: &SobolIndices, notes: &str| {
        let n = s.base_samples as u64;
        for (j, &f) in factors.iter().enumerate() {
            target.push(ctx.with(ctx.row("sobol", "S1", f), &s.first[j], n * rows as u64, n, notes));
            target.push(ctx.with(ctx.row("sobol", "ST", f), &s.total[j], n * rows as u64, n, notes));
        }
        for (j, k, e) in &s.second {
            let mut r = ctx.row("sobol", "S2", factors[*j]);
            r.factor_2 = Some(factors[*k]);
            target.push(ctx.with(r, e, n * rows as u64, n, notes));
        }
    };
    match sobol_indices::sobol(&values, d, second_order, &ctx.boot()) {
        Ok(s) => push(&mut out.rows, &s, &notes),
        Err(e) => {
            ctx.unestimated("sobol", &["S1", "ST"], &format!("not estimated: {e}"), &mut out.rows);
            return;
        }
    }
    if n.is_multiple_of(4) && n >= 8 {
        if let Ok(steps) = sobol_indices::sobol_convergence(&values, d, second_order, &ctx.boot()) {
            for s in &steps {
                push(&mut out.convergence, s, &notes);
            }
        }
    }
}

fn morris(ctx: &Context, m: &latdyn_sensitivity::morris::MorrisDesign, y: &[Option<f64>], out: &mut Indices) {
    let d = ctx.design.factors.len();
    let rows = d + 1;
    let (complete, note) = completeness(y, rows, &|k| format!("step {k}"), "trajectories");
    let factors: Vec<Param> = ctx.design.factors.iter().map(|f| f.param).collect();
    let Some(notes) = refuse_or_drop(ctx, &note, &complete, "morris", &["mu", "mu_star", "sigma"], &mut out.rows)
    else {
        return;
    };
    let mut x = Vec::with_capacity(complete.len() * rows * d);
    let mut values = Vec::with_capacity(complete.len() * rows);
    for &t in &complete {
        for k in 0..rows {
            let r = (t * rows + k) as u64;
            x.extend_from_slice(m.run(r).0);
            values.push(y[r as usize].expect("complete"));
        }
    }
    let result: MorrisIndices = match morris_indices::morris(&x, &values, d, m.levels(), &ctx.boot()) {
        Ok(r) => r,
        Err(e) => {
            ctx.unestimated("morris", &["mu", "mu_star", "sigma"], &format!("not estimated: {e}"), &mut out.rows);
            return;
        }
    };
    let (n, runs) = (complete.len() as u64, (complete.len() * rows) as u64);
    for (j, &f) in factors.iter().enumerate() {
        let mut mu = ctx.row("morris", "mu", f);
        mu.estimate = Some(result.mu[j]);
        let mut sigma = ctx.row("morris", "sigma", f);
        sigma.estimate = Some(result.sigma[j]);
        for r in [&mut mu, &mut sigma] {
            r.n_runs = runs;
            r.n_samples = n;
            r.notes = notes.clone();
        }
        out.rows.push(mu);
        out.rows.push(ctx.with(ctx.row("morris", "mu_star", f), &result.mu_star[j], runs, n, &notes));
        out.rows.push(sigma);
    }
}
