//! `fits/models.parquet` (one row per model) and `fits/terms.parquet` (one row per term).

use crate::models::ModelResult;
use latdyn_core::{Error, Named, Result};
use latdyn_store::table::{write_table, Column, Values};
use std::path::Path;

fn f64s(v: impl IntoIterator<Item = Option<f64>>) -> Values {
    Values::F64(v.into_iter().collect())
}

fn strs<S: AsRef<str>>(v: impl IntoIterator<Item = Option<S>>) -> Values {
    Values::Str(v.into_iter().map(|s| s.map(|s| s.as_ref().to_string())).collect())
}

fn i64s(v: impl IntoIterator<Item = Option<i64>>) -> Values {
    Values::I64(v.into_iter().collect())
}

/// Every column nullable except the keys `model_id` and `analysis`.
fn write(path: &Path, cols: Vec<(&str, Values)>) -> Result<()> {
    let columns: Vec<Column> =
        cols.into_iter().map(|(n, v)| Column::new(n, n != "model_id" && n != "analysis", v)).collect();
    write_table(path, &columns)
}

/// Writes both tables into `dir` (the `fits/` folder).
pub(crate) fn write_fits(dir: &Path, models: &[ModelResult]) -> Result<()> {
    std::fs::create_dir_all(dir).map_err(|e| Error::io(dir, e))?;
    let id = |i: usize| Some(i as i64);
    let fit = |m: &ModelResult| m.fit.clone();
    write(
        &dir.join("models.parquet"),
        vec![
            ("model_id", i64s((0..models.len()).map(id))),
            ("analysis", strs(models.iter().map(|m| Some(&m.analysis)))),
            ("kind", strs(models.iter().map(|m| Some(m.kind.name())))),
            ("response", strs(models.iter().map(|m| Some(m.response.name())))),
            ("vehicle", strs(models.iter().map(|m| Some(&m.vehicle)))),
            ("parameter", strs(models.iter().map(|m| m.parameter.map(|p| p.name())))),
            ("n_obs", i64s(models.iter().map(|m| fit(m).map(|f| f.n_obs as i64)))),
            ("n_excluded", i64s(models.iter().map(|m| Some(m.n_excluded as i64)))),
            ("df_model", i64s(models.iter().map(|m| fit(m).map(|f| f.df_model as i64)))),
            ("df_resid", i64s(models.iter().map(|m| fit(m).map(|f| f.df_resid as i64)))),
            ("rank", i64s(models.iter().map(|m| fit(m).map(|f| f.rank as i64)))),
            ("r_squared", f64s(models.iter().map(|m| fit(m).and_then(|f| f.r_squared)))),
            ("adj_r_squared", f64s(models.iter().map(|m| fit(m).and_then(|f| f.adj_r_squared)))),
            ("f_statistic", f64s(models.iter().map(|m| fit(m).and_then(|f| f.f_statistic)))),
            ("f_p_value", f64s(models.iter().map(|m| fit(m).and_then(|f| f.f_p_value)))),
            ("residual_std_error", f64s(models.iter().map(|m| fit(m).and_then(|f| f.residual_std_error)))),
            ("condition_number", f64s(models.iter().map(|m| fit(m).and_then(|f| f.condition_number)))),
            ("slope", f64s(models.iter().map(|m| m.slope()))),
            ("intercept", f64s(models.iter().map(|m| m.intercept()))),
            ("semi_log_a", f64s(models.iter().map(|m| m.semi_log().map(|s| s.0)))),
            ("semi_log_k", f64s(models.iter().map(|m| m.semi_log().map(|s| s.1)))),
            ("nominal_response", f64s(models.iter().map(|m| m.nominal_response))),
            ("notes", strs(models.iter().map(|m| Some(m.notes())))),
        ],
    )?;
    let mut rows: Vec<(usize, &ModelResult, &crate::ols::TermFit)> = Vec::new();
    for (i, m) in models.iter().enumerate() {
        if let Some(f) = &m.fit {
            rows.extend(f.terms.iter().map(|t| (i, m, t)));
        }
    }
    write(
        &dir.join("terms.parquet"),
        vec![
            ("model_id", i64s(rows.iter().map(|r| id(r.0)))),
            ("analysis", strs(rows.iter().map(|r| Some(&r.1.analysis)))),
            ("kind", strs(rows.iter().map(|r| Some(r.1.kind.name())))),
            ("response", strs(rows.iter().map(|r| Some(r.1.response.name())))),
            ("vehicle", strs(rows.iter().map(|r| Some(&r.1.vehicle)))),
            ("parameter", strs(rows.iter().map(|r| r.1.parameter.map(|p| p.name())))),
            ("term", strs(rows.iter().map(|r| Some(&r.2.term)))),
            ("estimate", f64s(rows.iter().map(|r| r.2.estimate))),
            ("std_error", f64s(rows.iter().map(|r| r.2.std_error))),
            ("t_value", f64s(rows.iter().map(|r| r.2.t_value))),
            ("p_value", f64s(rows.iter().map(|r| r.2.p_value))),
            ("ci_low", f64s(rows.iter().map(|r| r.2.ci_low))),
            ("ci_high", f64s(rows.iter().map(|r| r.2.ci_high))),
        ],
    )
}

/// Writes `fits/sensitivity.parquet` (or the convergence table) in long form, one row per index.
pub(crate) fn write_sensitivity(path: &Path, rows: &[crate::sensitivity::IndexRow]) -> Result<()> {
    if let Some(dir) = path.parent() {
        std::fs::create_dir_all(dir).map_err(|e| Error::io(dir, e))?;
    }
    let key = |n: &str| matches!(n, "analysis" | "vehicle" | "response" | "method" | "index" | "factor");
    let cols: Vec<(&str, Values)> = vec![
        ("analysis", strs(rows.iter().map(|r| Some(&r.analysis)))),
        ("vehicle", strs(rows.iter().map(|r| Some(&r.vehicle)))),
        ("response", strs(rows.iter().map(|r| Some(r.response.name())))),
        ("method", strs(rows.iter().map(|r| Some(r.method)))),
        ("index", strs(rows.iter().map(|r| Some(r.index)))),
        ("factor", strs(rows.iter().map(|r| Some(r.factor.name())))),
        ("factor_2", strs(rows.iter().map(|r| r.factor_2.map(|p| p.name())))),
        ("estimate", f64s(rows.iter().map(|r| r.estimate))),
        ("ci_low", f64s(rows.iter().map(|r| r.ci_low))),
        ("ci_high", f64s(rows.iter().map(|r| r.ci_high))),
        ("confidence", f64s(rows.iter().map(|r| r.confidence))),
        ("interval_contains_zero", Values::Bool(rows.iter().map(|r| r.interval_contains_zero()).collect())),
        ("n_runs", i64s(rows.iter().map(|r| Some(r.n_runs as i64)))),
        ("n_samples", i64s(rows.iter().map(|r| Some(r.n_samples as i64)))),
        ("notes", strs(rows.iter().map(|r| Some(&r.notes)))),
    ];
    let columns: Vec<Column> = cols.into_iter().map(|(n, v)| Column::new(n, !key(n), v)).collect();
    write_table(path, &columns)
}

/// Writes `fits/stationary_points.parquet`: per quadratic model (its `model_id` in
/// `models.parquet`), one row per parameter, or one row without a point when B is singular.
pub(crate) fn write_stationary(path: &Path, rows: &[(usize, &ModelResult, crate::surface::Stationary)]) -> Result<()> {
    type Row<'a> = (usize, &'a ModelResult, &'a crate::surface::Stationary, Option<(latdyn_model::Param, f64)>);
    let mut flat: Vec<Row> = Vec::new();
    for (id, m, s) in rows {
        if s.point.is_empty() {
            flat.push((*id, m, s, None));
        }
        flat.extend(s.point.iter().map(|p| (*id, *m, s, Some(*p))));
    }
    write(
        path,
        vec![
            ("model_id", i64s(flat.iter().map(|r| Some(r.0 as i64)))),
            ("analysis", strs(flat.iter().map(|r| Some(&r.1.analysis)))),
            ("vehicle", strs(flat.iter().map(|r| Some(&r.1.vehicle)))),
            ("response", strs(flat.iter().map(|r| Some(r.1.response.name())))),
            ("stationary_kind", strs(flat.iter().map(|r| Some(r.2.kind.name())))),
            ("parameter", strs(flat.iter().map(|r| r.3.map(|p| p.0.name())))),
            ("value", f64s(flat.iter().map(|r| r.3.map(|p| p.1)))),
            ("response_at_point", f64s(flat.iter().map(|r| r.2.response))),
            ("inside_design_region", Values::Bool(flat.iter().map(|r| r.2.inside).collect())),
        ],
    )
}

/// Writes `fits/derivatives.parquet`, one row per run, response and parameter (a derivative and
/// an elasticity null where the response has none).
pub(crate) fn write_derivatives(path: &Path, rows: &[crate::derivatives::DerivativeRow]) -> Result<()> {
    if let Some(dir) = path.parent() {
        std::fs::create_dir_all(dir).map_err(|e| Error::io(dir, e))?;
    }
    let cols: Vec<(&str, Values)> = vec![
        ("analysis", strs(rows.iter().map(|r| Some(&r.analysis)))),
        ("run_id", i64s(rows.iter().map(|r| Some(r.run_id as i64)))),
        ("vehicle", strs(rows.iter().map(|r| Some(&r.vehicle)))),
        ("response", strs(rows.iter().map(|r| Some(r.response.name())))),
        ("parameter", strs(rows.iter().map(|r| Some(r.parameter.name())))),
        ("value", f64s(rows.iter().map(|r| Some(r.value)))),
        ("derivative", f64s(rows.iter().map(|r| r.derivative))),
        ("elasticity", f64s(rows.iter().map(|r| r.elasticity))),
    ];
    let columns: Vec<Column> =
        cols.into_iter().map(|(n, v)| Column::new(n, matches!(n, "derivative" | "elasticity"), v)).collect();
    write_table(path, &columns)
}
