//! Loading the runs an analysis needs, with polars' eager reader: only the files the manifest
//! lists, only the columns asked for, filtered by vehicle.

use crate::columns;
use latdyn_core::Named;
use latdyn_core::{Error, Result};
use latdyn_model::{Param, Response, RunStatus};
use latdyn_store::manifest::Manifest;
use polars::prelude::*;
use std::path::Path;

/// Columns of one vehicle's runs, in run_id order.
#[derive(Debug, Clone, Default)]
pub struct Runs {
    pub status: Vec<RunStatus>,
    /// The parameter a one-at-a-time run varies; `None` for the nominal run and other designs.
    pub varied_parameter: Vec<Option<Param>>,
    pub variation_pct: Vec<Option<f64>>,
    params: Vec<(Param, Vec<f64>)>,
    responses: Vec<(Response, Vec<Option<f64>>)>,
}

impl Runs {
    pub fn len(&self) -> usize {
        self.status.len()
    }

    pub fn is_empty(&self) -> bool {
        self.status.is_empty()
    }

    pub fn param(&self, p: Param) -> &[f64] {
        &self.params.iter().find(|(q, _)| *q == p).expect("loaded parameter").1
    }

    pub fn response(&self, r: Response) -> &[Option<f64>] {
        &self.responses.iter().find(|(q, _)| *q == r).expect("loaded response").1
    }
}

fn polars_err(dir: &Path) -> impl Fn(PolarsError) -> Error + '_ {
    move |e| Error::data(dir.join("runs"), format!("reading the runs table: {e}"))
}

/// The runs files of an output folder, as its manifest lists them.
pub(crate) fn runs_files(dir: &Path) -> Result<Vec<std::path::PathBuf>> {
    let manifest = Manifest::read(&dir.join(latdyn_store::manifest::MANIFEST))?;
    Ok(manifest.files.iter().map(|f| dir.join(&f.path)).collect())
}

/// The rows of `vehicle` in the runs files of `dir`, with `columns` (and `vehicle`), in run_id order.
pub fn load_frame(dir: &Path, vehicle: Option<&str>, columns: &[String]) -> Result<DataFrame> {
    let err = polars_err(dir);
    let mut cols: Vec<String> = columns.to_vec();
    for c in ["run_id", "vehicle"] {
        if !cols.iter().any(|x| x == c) {
            cols.push(c.to_string());
        }
    }
    let mut all: Option<DataFrame> = None;
    for f in runs_files(dir)? {
        let file = std::fs::File::open(&f).map_err(|e| Error::io(&f, e))?;
        let mut df = ParquetReader::new(file).with_columns(Some(cols.clone())).finish().map_err(&err)?;
        if let Some(v) = vehicle {
            let mask = df.column("vehicle").and_then(|c| c.str().map(|s| s.equal(v))).map_err(&err)?;
            df = df.filter(&mask).map_err(&err)?;
        }
        match &mut all {
            None => all = Some(df),
            Some(a) => {
                a.vstack_mut(&df).map_err(&err)?;
            }
        }
    }
    let df = all.ok_or_else(|| Error::data(dir.join("runs"), "the manifest lists no runs files"))?;
    df.sort(["run_id"], SortMultipleOptions::default()).map_err(&err)
}

/// Loads one vehicle's runs with the given parameter and response columns.
///
/// ```no_run
/// use latdyn_model::{Param, Response};
/// let runs = latdyn_analysis::load_runs(
///     std::path::Path::new("data/runs/factorial"), "medium", &[Param::MassKg], &[Response::SteadyYawRate],
/// ).unwrap();
/// println!("{} runs, first yaw rate {:?}", runs.len(), runs.response(Response::SteadyYawRate)[0]);
/// ```
pub fn load(dir: &Path, vehicle: &str, params: &[Param], responses: &[Response]) -> Result<Runs> {
    let mut cols: Vec<String> =
        ["run_id", "status", "varied_parameter", "variation_pct"].iter().map(|s| s.to_string()).collect();
    cols.extend(params.iter().map(|p| p.name().to_string()));
    cols.extend(responses.iter().map(|r| r.name().to_string()));
    let df = load_frame(dir, Some(vehicle), &cols)?;
    let floats = |name: &str| -> Result<Vec<Option<f64>>> {
        let c = df.column(name).map_err(polars_err(dir))?;
        let s = c.f64().map_err(polars_err(dir))?;
        Ok(s.iter().collect())
    };
    Ok(Runs {
        status: columns::run_status(&df, dir)?,
        varied_parameter: columns::run_names(&df, dir, "varied_parameter", false, columns::param)?,
        variation_pct: floats("variation_pct")?,
        params: params
            .iter()
            .map(|p| Ok((*p, floats(p.name())?.into_iter().map(|v| v.unwrap_or(f64::NAN)).collect())))
            .collect::<Result<_>>()?,
        responses: responses.iter().map(|r| Ok((*r, floats(r.name())?))).collect::<Result<_>>()?,
    })
}
