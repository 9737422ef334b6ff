//! One run's time history (`latdyn simulate --timeseries FILE`) as Parquet or CSV.

use crate::error::{Error, Result};
use crate::model::dynamics::WHEEL_NAMES;
use crate::model::simulate::TraceSample;
use arrow::array::{ArrayRef, Float64Array, RecordBatch};
use arrow::datatypes::{DataType, Field, Schema};
use std::io::Write;
use std::path::Path;
use std::sync::Arc;

/// Column names and values of a time history, sample by sample.
fn columns(trace: &[TraceSample]) -> Vec<(String, Vec<f64>)> {
    let mut cols: Vec<(String, Vec<f64>)> = Vec::new();
    let mut col = |name: String, f: &dyn Fn(&TraceSample) -> f64| cols.push((name, trace.iter().map(f).collect()));
    let ev = |s: &TraceSample| s.eval.expect("every sample is evaluated");
    col("t_s".into(), &|s| s.t_s);
    col("vy_mps".into(), &|s| s.vy_mps);
    col("yaw_rate_radps".into(), &|s| s.yaw_rate_radps);
    col("forward_speed_mps".into(), &|s| ev(s).forward_speed_mps);
    col("vy_dot_mps2".into(), &|s| ev(s).vy_dot_mps2);
    col("lateral_accel_mps2".into(), &|s| s.lateral_accel_mps2().unwrap_or(f64::NAN));
    col("yaw_accel_radps2".into(), &|s| ev(s).yaw_accel_radps2);
    col("load_transfer_accel_mps2".into(), &|s| ev(s).load_transfer_accel_mps2);
    for (k, w) in WHEEL_NAMES.iter().enumerate() {
        col(format!("normal_load_{w}_n"), &move |s| ev(s).normal_load_n[k]);
        col(format!("friction_{w}"), &move |s| ev(s).friction[k]);
        col(format!("normalized_slip_{w}"), &move |s| ev(s).normalized_slip[k]);
        col(format!("normalized_force_{w}"), &move |s| ev(s).normalized_force[k]);
    }
    cols
}

/// Writes `trace` to `path`, as Parquet for `.parquet` and CSV for `.csv`.
pub fn write(path: &Path, trace: &[TraceSample]) -> Result<()> {
    let cols = columns(trace);
    let ext = path.extension().and_then(|e| e.to_str()).unwrap_or("");
    match ext {
        "parquet" => super::atomic::write_with(path, |f| {
            let schema = Arc::new(Schema::new(
                cols.iter().map(|(n, _)| Field::new(n, DataType::Float64, false)).collect::<Vec<_>>(),
            ));
            let arrays: Vec<ArrayRef> =
                cols.iter().map(|(_, v)| Arc::new(Float64Array::from(v.clone())) as ArrayRef).collect();
            let batch = RecordBatch::try_new(schema.clone(), arrays).map_err(|e| Error::data(path, e))?;
            let mut w = parquet::arrow::ArrowWriter::try_new(f, schema, None).map_err(|e| Error::data(path, e))?;
            w.write(&batch).map_err(|e| Error::data(path, e))?;
            w.close().map_err(|e| Error::data(path, e))?;
            Ok(())
        }),
        "csv" => super::atomic::write_with(path, |f| {
            let mut out = std::io::BufWriter::new(f);
            let header: Vec<&str> = cols.iter().map(|(n, _)| n.as_str()).collect();
            writeln!(out, "{}", header.join(",")).map_err(|e| Error::io(path, e))?;
            for i in 0..trace.len() {
                let row: Vec<String> = cols.iter().map(|(_, v)| v[i].to_string()).collect();
                writeln!(out, "{}", row.join(",")).map_err(|e| Error::io(path, e))?;
            }
            out.flush().map_err(|e| Error::io(path, e))
        }),
        _ => Err(Error::Usage(format!("--timeseries {}: the file name must end in .parquet or .csv", path.display()))),
    }
}
