//! Loading the runs an analysis needs, with polars: only the files the manifest lists, only the
//! columns asked for, filtered by vehicle.

use crate::error::{Error, Result};
use crate::model::Param;
use crate::store::manifest::Manifest;
use polars::prelude::*;
use std::path::Path;

/// Columns of one vehicle's runs, in run_id order.
#[derive(Debug, Clone, Default)]
pub struct Runs {
    pub status: Vec<String>,
    pub varied_parameter: Vec<Option<String>>,
    pub variation_pct: Vec<Option<f64>>,
    params: Vec<(Param, Vec<f64>)>,
    responses: Vec<(String, Vec<Option<f64>>)>,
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

    pub fn response(&self, name: &str) -> &[Option<f64>] {
        &self.responses.iter().find(|(r, _)| r == name).expect("loaded response").1
    }
}

fn polars_err(dir: &Path) -> impl Fn(PolarsError) -> Error + '_ {
    move |e| Error::data(dir.join("runs"), format!("reading the runs table: {e}"))
}

/// The runs files of an output folder, as its manifest lists them.
pub fn runs_files(dir: &Path) -> Result<Vec<std::path::PathBuf>> {
    let manifest = Manifest::read(&dir.join(crate::store::manifest::MANIFEST))?;
    Ok(manifest.files.iter().map(|f| dir.join(&f.path)).collect())
}

/// Loads one vehicle's runs with the given parameter and response columns.
pub fn load(dir: &Path, vehicle: &str, params: &[Param], responses: &[String]) -> Result<Runs> {
    let files = runs_files(dir)?;
    let paths: Vec<PlRefPath> =
        files.iter().map(|f| PlRefPath::try_from_path(f).map_err(polars_err(dir))).collect::<Result<_>>()?;
    let mut cols: Vec<Expr> = vec![col("run_id"), col("status"), col("varied_parameter"), col("variation_pct")];
    cols.extend(params.iter().map(|p| col(p.name())));
    cols.extend(responses.iter().map(|r| col(r.as_str())));
    let df = LazyFrame::scan_parquet_files(paths.into_iter().collect(), ScanArgsParquet::default())
        .map_err(polars_err(dir))?
        .filter(col("vehicle").eq(lit(vehicle)))
        .select(cols)
        .sort(["run_id"], SortMultipleOptions::default())
        .collect()
        .map_err(polars_err(dir))?;
    let strings = |name: &str| -> Result<Vec<Option<String>>> {
        let c = df.column(name).map_err(polars_err(dir))?;
        let s = c.str().map_err(polars_err(dir))?;
        Ok(s.iter().map(|v| v.map(str::to_string)).collect())
    };
    let floats = |name: &str| -> Result<Vec<Option<f64>>> {
        let c = df.column(name).map_err(polars_err(dir))?;
        let s = c.f64().map_err(polars_err(dir))?;
        Ok(s.iter().collect())
    };
    Ok(Runs {
        status: strings("status")?.into_iter().map(Option::unwrap_or_default).collect(),
        varied_parameter: strings("varied_parameter")?,
        variation_pct: floats("variation_pct")?,
        params: params
            .iter()
            .map(|p| Ok((*p, floats(p.name())?.into_iter().map(|v| v.unwrap_or(f64::NAN)).collect())))
            .collect::<Result<_>>()?,
        responses: responses.iter().map(|r| Ok((r.clone(), floats(r)?))).collect::<Result<_>>()?,
    })
}
