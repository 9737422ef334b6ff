//! The runs table: one row per run, streamed to Parquet in run_id order, row group by row group.

use crate::error::{Error, Result};
use crate::model::{Param, RunOutcome, RESPONSE_NAMES};
use crate::study::{RunPoint, Study};
use arrow::array::{ArrayRef, Float64Builder, Int32Builder, Int64Builder, RecordBatch, StringBuilder};
use arrow::datatypes::{DataType, Field, Schema, SchemaRef};
use parquet::arrow::ArrowWriter;
use parquet::basic::Compression;
use parquet::file::metadata::KeyValue;
use parquet::file::properties::{EnabledStatistics, WriterProperties};
use std::fs::File;
use std::path::{Path, PathBuf};
use std::sync::Arc;

/// Key-value metadata keys every runs file carries.
pub const META_VERSION: &str = "latdyn.version";
pub const META_SHA256: &str = "latdyn.study_sha256";
pub const META_YAML: &str = "latdyn.study_yaml";

/// Column name of the level index of a varied parameter.
pub fn level_column(p: Param) -> String {
    format!("{}_level", p.name())
}

/// The runs table's schema for `study`.
pub fn schema(study: &Study) -> SchemaRef {
    let mut fields = vec![
        Field::new("run_id", DataType::Int64, false),
        Field::new("study", DataType::Utf8, false),
        Field::new("vehicle", DataType::Utf8, false),
        Field::new("varied_parameter", DataType::Utf8, true),
        Field::new("variation_pct", DataType::Float64, true),
    ];
    for axis in study.design.axes() {
        fields.push(Field::new(level_column(axis.param), DataType::Int32, true));
    }
    for p in Param::ALL {
        fields.push(Field::new(p.name(), DataType::Float64, false));
    }
    for m in ["formulation", "tire", "integrator", "metrics"] {
        fields.push(Field::new(m, DataType::Utf8, false));
    }
    for r in RESPONSE_NAMES {
        fields.push(Field::new(r, DataType::Float64, true));
    }
    fields.push(Field::new("status", DataType::Utf8, false));
    fields.push(Field::new("status_time_s", DataType::Float64, true));
    Arc::new(Schema::new(fields))
}

/// Builds one record batch from runs and their outcomes.
pub fn batch(study: &Study, schema: &SchemaRef, rows: &[(RunPoint, RunOutcome)]) -> Result<RecordBatch> {
    let n = rows.len();
    let mut run_id = Int64Builder::with_capacity(n);
    let mut name = StringBuilder::with_capacity(n, n * study.name.len());
    let mut vehicle = StringBuilder::with_capacity(n, n * 8);
    let mut varied = StringBuilder::with_capacity(n, n * 8);
    let mut variation = Float64Builder::with_capacity(n);
    let axes = study.design.axes();
    let mut levels: Vec<Int32Builder> = axes.iter().map(|_| Int32Builder::with_capacity(n)).collect();
    let mut params: Vec<Float64Builder> = Param::ALL.iter().map(|_| Float64Builder::with_capacity(n)).collect();
    let model = [
        study.model.formulation.name(),
        study.model.tire.name(),
        study.model.integrator.name(),
        study.model.metrics.name(),
    ];
    let mut models: Vec<StringBuilder> = model.iter().map(|m| StringBuilder::with_capacity(n, n * m.len())).collect();
    let mut responses: Vec<Float64Builder> = RESPONSE_NAMES.iter().map(|_| Float64Builder::with_capacity(n)).collect();
    let mut status = StringBuilder::with_capacity(n, n * 2);
    let mut status_time = Float64Builder::with_capacity(n);
    for (point, outcome) in rows {
        run_id.append_value(point.run_id as i64);
        name.append_value(&study.name);
        vehicle.append_value(&study.vehicles[point.vehicle].name);
        varied.append_option(point.varied.map(|p| p.name()));
        variation.append_option(point.variation_pct);
        for (b, l) in levels.iter_mut().zip(&point.levels) {
            b.append_option(*l);
        }
        for (b, p) in params.iter_mut().zip(Param::ALL) {
            b.append_value(point.params.get(p));
        }
        for (b, m) in models.iter_mut().zip(model) {
            b.append_value(m);
        }
        for (b, v) in responses.iter_mut().zip(outcome.response.values()) {
            b.append_option(v);
        }
        status.append_value(outcome.status.name());
        status_time.append_option(outcome.status_time_s);
    }
    let mut cols: Vec<ArrayRef> = vec![
        Arc::new(run_id.finish()),
        Arc::new(name.finish()),
        Arc::new(vehicle.finish()),
        Arc::new(varied.finish()),
        Arc::new(variation.finish()),
    ];
    cols.extend(levels.iter_mut().map(|b| Arc::new(b.finish()) as ArrayRef));
    cols.extend(params.iter_mut().map(|b| Arc::new(b.finish()) as ArrayRef));
    cols.extend(models.iter_mut().map(|b| Arc::new(b.finish()) as ArrayRef));
    cols.extend(responses.iter_mut().map(|b| Arc::new(b.finish()) as ArrayRef));
    cols.push(Arc::new(status.finish()));
    cols.push(Arc::new(status_time.finish()));
    RecordBatch::try_new(schema.clone(), cols).map_err(|e| Error::data("runs table", e))
}

/// Writer properties: Snappy, statistics per chunk, the study in the footer, no timestamps.
fn properties(study: &Study, row_group_rows: usize) -> WriterProperties {
    let meta = vec![
        KeyValue::new(META_VERSION.to_string(), env!("CARGO_PKG_VERSION").to_string()),
        KeyValue::new(META_SHA256.to_string(), study.sha256()),
        KeyValue::new(META_YAML.to_string(), study.canonical_yaml()),
    ];
    WriterProperties::builder()
        .set_compression(Compression::SNAPPY)
        .set_max_row_group_row_count(Some(row_group_rows))
        .set_statistics_enabled(EnabledStatistics::Chunk)
        .set_key_value_metadata(Some(meta))
        .set_created_by(format!("latdyn {}", env!("CARGO_PKG_VERSION")))
        .build()
}

/// One runs file being written under its temporary name.
pub struct RunsFileWriter {
    path: PathBuf,
    tmp: PathBuf,
    schema: SchemaRef,
    writer: ArrowWriter<File>,
    rows: u64,
}

impl RunsFileWriter {
    pub fn create(path: &Path, study: &Study, row_group_rows: usize) -> Result<Self> {
        let tmp = super::atomic::temp_path(path);
        let file = File::create(&tmp).map_err(|e| Error::io(&tmp, e))?;
        let schema = schema(study);
        let writer = ArrowWriter::try_new(file, schema.clone(), Some(properties(study, row_group_rows)))
            .map_err(|e| Error::data(&tmp, e))?;
        Ok(RunsFileWriter { path: path.to_path_buf(), tmp, schema, writer, rows: 0 })
    }

    pub fn schema(&self) -> &SchemaRef {
        &self.schema
    }

    /// Appends rows as one row group.
    pub fn write(&mut self, batch: &RecordBatch) -> Result<()> {
        self.writer.write(batch).map_err(|e| Error::data(&self.tmp, e))?;
        self.writer.flush().map_err(|e| Error::data(&self.tmp, e))?;
        self.rows += batch.num_rows() as u64;
        Ok(())
    }

    /// Finishes the footer and renames the file into place; returns its row count.
    pub fn finish(self) -> Result<u64> {
        self.writer.close().map_err(|e| Error::data(&self.tmp, e))?;
        super::atomic::commit(&self.tmp, &self.path)?;
        Ok(self.rows)
    }
}
