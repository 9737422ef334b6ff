//! Fitted models and terms read back from an output folder's `fits/` Parquet files, so reports
//! show exactly what `latdyn fit` wrote. Name columns come back typed; a name latdyn does not know
//! is an error naming the file, the column and the row.

use crate::columns::{names, param, response};
use crate::models::ModelKind;
use latdyn_core::{Error, Named, Result};
use latdyn_model::{Param, Response};
use polars::prelude::*;
use std::path::Path;

/// One row of `fits/models.parquet` (the fields reports use).
#[derive(Debug, Clone, PartialEq)]
pub struct ModelRow {
    pub model_id: i64,
    pub analysis: String,
    pub kind: ModelKind,
    pub response: Response,
    pub vehicle: String,
    /// The one-at-a-time parameter of a simple or semi-log fit.
    pub parameter: Option<Param>,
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
    pub fn model(
        &self,
        analysis: &str,
        vehicle: &str,
        response: Response,
        parameter: Option<Param>,
    ) -> Option<&ModelRow> {
        self.models.iter().find(|m| {
            m.analysis == analysis
                && m.vehicle == vehicle
                && m.response == response
                && (parameter.is_none() || m.parameter == parameter)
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

/// A name column without nulls, rows counted from 0.
fn required<T>(
    df: &DataFrame,
    column: &str,
    path: &Path,
    parse: impl Fn(&str) -> std::result::Result<T, String>,
) -> Result<Vec<T>> {
    Ok(names(df, column, path, true, |i| format!("row {i}"), parse)?.into_iter().flatten().collect())
}

/// A nullable name column, rows counted from 0.
fn optional<T>(
    df: &DataFrame,
    column: &str,
    path: &Path,
    parse: impl Fn(&str) -> std::result::Result<T, String>,
) -> Result<Vec<Option<T>>> {
    names(df, column, path, false, |i| format!("row {i}"), parse)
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
    let (analysis, vehicle, notes) =
        (strings(&m, "analysis", &mp)?, strings(&m, "vehicle", &mp)?, strings(&m, "notes", &mp)?);
    let kind = required(&m, "kind", &mp, ModelKind::from_name)?;
    let response_col = required(&m, "response", &mp, response)?;
    let parameter = optional(&m, "parameter", &mp, param)?;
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
            kind: kind[i],
            response: response_col[i],
            vehicle: vehicle[i].clone().unwrap_or_default(),
            parameter: parameter[i],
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
    pub response: Response,
    pub index: String,
    pub factor: Param,
    pub factor_2: Option<Param>,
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
    let (analysis, vehicle, index, notes) = (s("analysis")?, s("vehicle")?, s("index")?, s("notes")?);
    let response_col = required(&df, "response", &p, response)?;
    let factor = required(&df, "factor", &p, param)?;
    let factor_2 = optional(&df, "factor_2", &p, param)?;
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
            response: response_col[i],
            index: index[i].clone().unwrap_or_default(),
            factor: factor[i],
            factor_2: factor_2[i],
            estimate: estimate[i],
            ci_low: ci_low[i],
            ci_high: ci_high[i],
            interval_contains_zero: zero[i],
            n_runs: n_runs[i],
            notes: notes[i].clone().unwrap_or_default(),
        })
        .collect())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::models::{ModelResult, SkipReason};

    #[test]
    fn written_models_read_back_with_their_kind_response_and_parameter() {
        let tmp = tempfile::tempdir().unwrap();
        let model = |kind, response, parameter| ModelResult {
            analysis: "a".into(),
            kind,
            response,
            vehicle: "medium".into(),
            parameter,
            n_excluded: 0,
            n_excluded_status: 0,
            nominal_response: None,
            fit: None,
            skipped: Some(SkipReason::NoNominalRun),
        };
        let written = [
            model(ModelKind::SemiLog, Response::PeakTimeVy, Some(Param::CgToRearAxleM)),
            model(ModelKind::Quadratic, Response::SteadyYawRate, None),
        ];
        crate::fits::write_fits(&tmp.path().join("fits"), &written).unwrap();
        let read = read_fits(tmp.path()).unwrap();
        let keys: Vec<_> = read.models.iter().map(|m| (m.kind, m.response, m.parameter)).collect();
        assert_eq!(keys, written.iter().map(|m| (m.kind, m.response, m.parameter)).collect::<Vec<_>>());
        assert_eq!(read.model("a", "medium", Response::PeakTimeVy, Some(Param::CgToRearAxleM)), Some(&read.models[0]));
        assert_eq!(read.model("a", "medium", Response::SteadyYawRate, None), Some(&read.models[1]));
        assert_eq!(read.model("a", "medium", Response::SteadyYawRate, Some(Param::MassKg)), None);
    }
}
