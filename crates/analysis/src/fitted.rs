//! Fitted models and terms read back from an output folder's `fits/` Parquet files, so reports
//! show exactly what `latdyn fit` wrote.

use latdyn_core::{Error, Result};
use polars::prelude::*;
use std::path::Path;

/// One row of `fits/models.parquet` (the fields reports use).
#[derive(Debug, Clone, PartialEq)]
pub struct ModelRow {
    pub model_id: i64,
    pub analysis: String,
    pub kind: String,
    pub response: String,
    pub vehicle: String,
    pub parameter: Option<String>,
    pub n_obs: Option<i64>,
    pub df_resid: Option<i64>,
    pub r_squared: Option<f64>,
    pub residual_std_error: Option<f64>,
    pub f_statistic: Option<f64>,
    pub slope: Option<f64>,
    pub semi_log_a: Option<f64>,
    pub semi_log_k: Option<f64>,
    /// `simple` and `semi_log`: the response at the nominal run, the 100 % of the fit.
    pub nominal_response: Option<f64>,
    pub notes: String,
}

/// One row of `fits/terms.parquet`.
#[derive(Debug, Clone, PartialEq)]
pub struct TermRow {
    pub model_id: i64,
    pub term: String,
    pub estimate: Option<f64>,
    pub std_error: Option<f64>,
    pub t_value: Option<f64>,
}

/// All fits of one output folder.
#[derive(Debug, Clone, Default)]
pub struct Fits {
    pub models: Vec<ModelRow>,
    pub terms: Vec<TermRow>,
}

impl Fits {
    /// The model of `analysis` for `response` (and `vehicle`, `parameter` where given).
    pub fn model(&self, analysis: &str, vehicle: &str, response: &str, parameter: Option<&str>) -> Option<&ModelRow> {
        self.models.iter().find(|m| {
            m.analysis == analysis
                && m.vehicle == vehicle
                && m.response == response
                && (parameter.is_none() || m.parameter.as_deref() == parameter)
        })
    }

    pub fn term(&self, model: &ModelRow, term: &str) -> Option<&TermRow> {
        self.terms.iter().find(|t| t.model_id == model.model_id && t.term == term)
    }
}

fn read(path: &Path) -> Result<DataFrame> {
    let file = std::fs::File::open(path).map_err(|e| Error::io(path, e))?;
    ParquetReader::new(file).finish().map_err(|e| Error::data(path, e))
}

fn strings(df: &DataFrame, name: &str, path: &Path) -> Result<Vec<Option<String>>> {
    let c = df.column(name).map_err(|e| Error::data(path, e))?;
    Ok(c.str().map_err(|e| Error::data(path, e))?.iter().map(|v| v.map(str::to_string)).collect())
}

fn floats(df: &DataFrame, name: &str, path: &Path) -> Result<Vec<Option<f64>>> {
    let c = df.column(name).map_err(|e| Error::data(path, e))?;
    Ok(c.f64().map_err(|e| Error::data(path, e))?.iter().collect())
}

fn ints(df: &DataFrame, name: &str, path: &Path) -> Result<Vec<Option<i64>>> {
    let c = df.column(name).map_err(|e| Error::data(path, e))?;
    Ok(c.i64().map_err(|e| Error::data(path, e))?.iter().collect())
}

/// Reads `dir/fits/models.parquet` and `dir/fits/terms.parquet`.
pub fn read_fits(dir: &Path) -> Result<Fits> {
    let mp = dir.join("fits/models.parquet");
    let m = read(&mp)?;
    let ids = ints(&m, "model_id", &mp)?;
    let (analysis, kind, response, vehicle, parameter, notes) = (
        strings(&m, "analysis", &mp)?,
        strings(&m, "kind", &mp)?,
        strings(&m, "response", &mp)?,
        strings(&m, "vehicle", &mp)?,
        strings(&m, "parameter", &mp)?,
        strings(&m, "notes", &mp)?,
    );
    let (df_resid, rse) = (ints(&m, "df_resid", &mp)?, floats(&m, "residual_std_error", &mp)?);
    let (n_obs, r2, f, slope, a, k) = (
        ints(&m, "n_obs", &mp)?,
        floats(&m, "r_squared", &mp)?,
        floats(&m, "f_statistic", &mp)?,
        floats(&m, "slope", &mp)?,
        floats(&m, "semi_log_a", &mp)?,
        floats(&m, "semi_log_k", &mp)?,
    );
    let nominal = floats(&m, "nominal_response", &mp)?;
    let models = (0..ids.len())
        .map(|i| ModelRow {
            model_id: ids[i].unwrap_or_default(),
            analysis: analysis[i].clone().unwrap_or_default(),
            kind: kind[i].clone().unwrap_or_default(),
            response: response[i].clone().unwrap_or_default(),
            vehicle: vehicle[i].clone().unwrap_or_default(),
            parameter: parameter[i].clone(),
            n_obs: n_obs[i],
            df_resid: df_resid[i],
            r_squared: r2[i],
            residual_std_error: rse[i],
            f_statistic: f[i],
            slope: slope[i],
            semi_log_a: a[i],
            semi_log_k: k[i],
            nominal_response: nominal[i],
            notes: notes[i].clone().unwrap_or_default(),
        })
        .collect();
    let tp = dir.join("fits/terms.parquet");
    let t = read(&tp)?;
    let (tid, term, est, se, tv) = (
        ints(&t, "model_id", &tp)?,
        strings(&t, "term", &tp)?,
        floats(&t, "estimate", &tp)?,
        floats(&t, "std_error", &tp)?,
        floats(&t, "t_value", &tp)?,
    );
    let terms = (0..tid.len())
        .map(|i| TermRow {
            model_id: tid[i].unwrap_or_default(),
            term: term[i].clone().unwrap_or_default(),
            estimate: est[i],
            std_error: se[i],
            t_value: tv[i],
        })
        .collect();
    Ok(Fits { models, terms })
}

/// One row of `fits/sensitivity.parquet` (the fields reports use).
#[derive(Debug, Clone, PartialEq)]
pub struct IndexEntry {
    pub analysis: String,
    pub vehicle: String,
    pub response: String,
    pub index: String,
    pub factor: String,
    pub factor_2: Option<String>,
    pub estimate: Option<f64>,
    pub ci_low: Option<f64>,
    pub ci_high: Option<f64>,
    pub interval_contains_zero: Option<bool>,
    pub n_runs: Option<i64>,
    pub notes: String,
}

/// Reads `dir/fits/sensitivity.parquet`.
pub fn read_sensitivity(dir: &Path) -> Result<Vec<IndexEntry>> {
    let p = dir.join("fits/sensitivity.parquet");
    let df = read(&p)?;
    let s = |n: &str| strings(&df, n, &p);
    let f = |n: &str| floats(&df, n, &p);
    let (analysis, vehicle, response, index, factor, factor_2, notes) =
        (s("analysis")?, s("vehicle")?, s("response")?, s("index")?, s("factor")?, s("factor_2")?, s("notes")?);
    let (estimate, ci_low, ci_high) = (f("estimate")?, f("ci_low")?, f("ci_high")?);
    let n_runs = ints(&df, "n_runs", &p)?;
    let zero: Vec<Option<bool>> = {
        let c = df.column("interval_contains_zero").map_err(|e| Error::data(&p, e))?;
        c.bool().map_err(|e| Error::data(&p, e))?.iter().collect()
    };
    Ok((0..analysis.len())
        .map(|i| IndexEntry {
            analysis: analysis[i].clone().unwrap_or_default(),
            vehicle: vehicle[i].clone().unwrap_or_default(),
            response: response[i].clone().unwrap_or_default(),
            index: index[i].clone().unwrap_or_default(),
            factor: factor[i].clone().unwrap_or_default(),
            factor_2: factor_2[i].clone(),
            estimate: estimate[i],
            ci_low: ci_low[i],
            ci_high: ci_high[i],
            interval_contains_zero: zero[i],
            n_runs: n_runs[i],
            notes: notes[i].clone().unwrap_or_default(),
        })
        .collect())
}
