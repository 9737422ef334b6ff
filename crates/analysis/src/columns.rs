//! Name columns of latdyn's Parquet tables read back typed: a name latdyn does not know is an
//! error naming the file, the column and the row, never a panic or a silent default.

use latdyn_core::{Error, Named, Result};
use latdyn_model::{Param, Response, RunStatus};
use polars::prelude::*;
use std::path::Path;

/// A name column parsed by `parse`. A null where `required`, or a name `parse` refuses, is an
/// error naming `path`, the column and the row (`row(i)` says which row i is).
pub(crate) fn names<T>(
    df: &DataFrame,
    column: &str,
    path: &Path,
    required: bool,
    row: impl Fn(usize) -> String,
    parse: impl Fn(&str) -> std::result::Result<T, String>,
) -> Result<Vec<Option<T>>> {
    let c = df.column(column).map_err(|e| Error::data(path, e))?;
    let s = c.str().map_err(|e| Error::data(path, e))?;
    s.iter()
        .enumerate()
        .map(|(i, v)| {
            let at = |why: String| Error::data(path, format!("column `{column}`, {}: {why}", row(i)));
            match v {
                Some(v) => parse(v).map(Some).map_err(at),
                None if required => Err(at("null".into())),
                None => Ok(None),
            }
        })
        .collect()
}

/// A response by its canonical name (the column names of the runs table).
pub(crate) fn response(name: &str) -> std::result::Result<Response, String> {
    Response::parse(name).filter(|r| r.name() == name).ok_or_else(|| format!("`{name}` is not a response"))
}

/// A parameter by its canonical name.
pub(crate) fn param(name: &str) -> std::result::Result<Param, String> {
    Param::parse(name).filter(|p| p.name() == name).ok_or_else(|| format!("`{name}` is not a parameter"))
}

/// A name column of a runs table (`dir/runs`), its rows named by run_id.
pub(crate) fn run_names<T>(
    df: &DataFrame,
    dir: &Path,
    column: &str,
    required: bool,
    parse: impl Fn(&str) -> std::result::Result<T, String>,
) -> Result<Vec<Option<T>>> {
    let table = dir.join("runs");
    let ids = df.column("run_id").map_err(|e| Error::data(&table, e))?;
    let ids: Vec<Option<i64>> = ids.i64().map_err(|e| Error::data(&table, e))?.iter().collect();
    let run = |i: usize| format!("run_id {}", ids[i].map_or_else(|| "null".to_string(), |id| id.to_string()));
    names(df, column, &table, required, run, parse)
}

/// The `status` column of a runs table.
pub(crate) fn run_status(df: &DataFrame, dir: &Path) -> Result<Vec<RunStatus>> {
    Ok(run_names(df, dir, "status", true, RunStatus::from_name)?.into_iter().flatten().collect())
}

#[cfg(test)]
mod tests {
    use super::*;
    use latdyn_store::table::{write_table, Column, Values};

    /// A Parquet file of string columns, read back.
    fn frame(dir: &Path, cols: &[(&str, &[Option<&str>])]) -> DataFrame {
        let path = dir.join("t.parquet");
        let mut columns =
            vec![Column::new("run_id", false, Values::I64((0..cols[0].1.len() as i64).map(Some).collect()))];
        for (name, values) in cols {
            let values = values.iter().map(|v| v.map(str::to_string)).collect();
            columns.push(Column::new(*name, true, Values::Str(values)));
        }
        write_table(&path, &columns).unwrap();
        ParquetReader::new(std::fs::File::open(&path).unwrap()).finish().unwrap()
    }

    #[test]
    fn names_come_back_typed_and_an_unknown_one_is_an_error_naming_file_column_and_row() {
        let tmp = tempfile::tempdir().unwrap();
        let df =
            frame(tmp.path(), &[("response", &[Some("steady_vy_mps"), None]), ("status", &[Some("ok"), Some("okay")])]);
        let responses =
            names(&df, "response", Path::new("f.parquet"), false, |i| format!("row {i}"), response).unwrap();
        assert_eq!(responses, [Some(Response::SteadyVy), None]);
        let null = names(&df, "response", Path::new("f.parquet"), true, |i| format!("row {i}"), response).unwrap_err();
        assert_eq!(null.to_string(), "f.parquet: column `response`, row 1: null");
        let err = run_status(&df, Path::new("out")).unwrap_err();
        assert_eq!(
            err.to_string(),
            "out/runs: column `status`, run_id 1: `okay` is not one of ok, wheel_lift, two_wheel_lift, beyond_limit, not_converged, non_finite (did you mean `ok`?)"
        );
    }

    #[test]
    fn only_canonical_names_are_read() {
        assert_eq!(response("steady_vy_mps"), Ok(Response::SteadyVy));
        assert!(response("y1").unwrap_err().contains("`y1` is not a response"));
        assert_eq!(param("mass_kg"), Ok(Param::MassKg));
        assert!(param("m").is_err());
    }
}
