//! One run's time history (`latdyn simulate --timeseries FILE`) as Parquet or CSV, from named
//! columns of equal length.

use latdyn_core::{Error, Result};
use std::io::Write;
use std::path::Path;

/// Writes `cols` to `path`, as Parquet for `.parquet` and CSV for `.csv`.
pub fn write(path: &Path, cols: &[(String, Vec<f64>)]) -> Result<()> {
    let ext = path.extension().and_then(|e| e.to_str()).unwrap_or("");
    match ext {
        "parquet" => {
            let columns: Vec<crate::table::Column> = cols
                .iter()
                .map(|(n, v)| {
                    crate::table::Column::new(n, false, crate::table::Values::F64(v.iter().map(|x| Some(*x)).collect()))
                })
                .collect();
            crate::table::write_table(path, &columns)
        }
        "csv" => crate::atomic::write_with(path, |f| {
            let mut out = std::io::BufWriter::new(f);
            let header: Vec<&str> = cols.iter().map(|(n, _)| n.as_str()).collect();
            writeln!(out, "{}", header.join(",")).map_err(|e| Error::io(path, e))?;
            let rows = cols.first().map_or(0, |(_, v)| v.len());
            for i in 0..rows {
                let row: Vec<String> = cols.iter().map(|(_, v)| v[i].to_string()).collect();
                writeln!(out, "{}", row.join(",")).map_err(|e| Error::io(path, e))?;
            }
            out.flush().map_err(|e| Error::io(path, e))
        }),
        _ => Err(Error::Usage(format!("--timeseries {}: the file name must end in .parquet or .csv", path.display()))),
    }
}
