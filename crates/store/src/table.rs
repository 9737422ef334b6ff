//! Parquet tables from plain columns: a streaming writer (one row group per call, Snappy, file
//! metadata in the footer, no timestamps) and the few readers latdyn itself needs.

use arrow::array::{Array, ArrayRef, BooleanArray, Float64Array, Int32Array, Int64Array, RecordBatch, StringArray};
use arrow::datatypes::{DataType, Field, Schema, SchemaRef};
use latdyn_core::{Error, Result};
use parquet::arrow::ArrowWriter;
use parquet::basic::Compression;
use parquet::file::metadata::KeyValue;
use parquet::file::properties::{EnabledStatistics, WriterProperties};
use parquet::file::reader::FileReader;
use std::fs::File;
use std::path::{Path, PathBuf};
use std::sync::Arc;

/// The values of one column; `None` is a null.
#[derive(Debug, Clone, PartialEq)]
pub enum Values {
    I64(Vec<Option<i64>>),
    I32(Vec<Option<i32>>),
    F64(Vec<Option<f64>>),
    Str(Vec<Option<String>>),
    Bool(Vec<Option<bool>>),
}

impl Values {
    fn data_type(&self) -> DataType {
        match self {
            Values::I64(_) => DataType::Int64,
            Values::I32(_) => DataType::Int32,
            Values::F64(_) => DataType::Float64,
            Values::Str(_) => DataType::Utf8,
            Values::Bool(_) => DataType::Boolean,
        }
    }

    fn into_array(self) -> ArrayRef {
        match self {
            Values::I64(v) => Arc::new(Int64Array::from(v)),
            Values::I32(v) => Arc::new(Int32Array::from(v)),
            Values::F64(v) => Arc::new(Float64Array::from(v)),
            Values::Str(v) => Arc::new(StringArray::from(v)),
            Values::Bool(v) => Arc::new(BooleanArray::from(v)),
        }
    }
}

/// A named column.
#[derive(Debug, Clone, PartialEq)]
pub struct Column {
    pub name: String,
    pub nullable: bool,
    pub values: Values,
}

impl Column {
    pub fn new(name: impl Into<String>, nullable: bool, values: Values) -> Self {
        Column { name: name.into(), nullable, values }
    }
}

/// How a table file is written.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct WriteOptions {
    /// Rows per row group at most (the writer's default when `None`).
    pub row_group_rows: Option<usize>,
    /// Column statistics per chunk only (not per page).
    pub chunk_statistics: bool,
    /// Key-value metadata in the file footer.
    pub metadata: Vec<(String, String)>,
}

fn properties(opts: &WriteOptions) -> WriterProperties {
    let mut b = WriterProperties::builder()
        .set_compression(Compression::SNAPPY)
        .set_created_by(format!("latdyn {}", env!("CARGO_PKG_VERSION")));
    if let Some(n) = opts.row_group_rows {
        b = b.set_max_row_group_row_count(Some(n));
    }
    if opts.chunk_statistics {
        b = b.set_statistics_enabled(EnabledStatistics::Chunk);
    }
    if !opts.metadata.is_empty() {
        b = b.set_key_value_metadata(Some(
            opts.metadata.iter().map(|(k, v)| KeyValue::new(k.clone(), v.clone())).collect(),
        ));
    }
    b.build()
}

fn schema_of(columns: &[Column]) -> SchemaRef {
    Arc::new(Schema::new(
        columns.iter().map(|c| Field::new(&c.name, c.values.data_type(), c.nullable)).collect::<Vec<_>>(),
    ))
}

/// One table file being written under its temporary name, renamed into place by `finish`.
pub struct TableWriter {
    path: PathBuf,
    tmp: PathBuf,
    schema: Option<SchemaRef>,
    props: WriterProperties,
    writer: Option<ArrowWriter<File>>,
    rows: u64,
}

impl TableWriter {
    pub fn create(path: &Path, opts: &WriteOptions) -> Result<Self> {
        let tmp = crate::atomic::temp_path(path);
        Ok(TableWriter { path: path.to_path_buf(), tmp, schema: None, props: properties(opts), writer: None, rows: 0 })
    }

    /// Appends rows as one row group; every call must give the same columns.
    pub fn write(&mut self, columns: Vec<Column>) -> Result<()> {
        let schema = self.schema.get_or_insert_with(|| schema_of(&columns)).clone();
        let arrays: Vec<ArrayRef> = columns.into_iter().map(|c| c.values.into_array()).collect();
        let batch = RecordBatch::try_new(schema.clone(), arrays).map_err(|e| Error::data(&self.tmp, e))?;
        if self.writer.is_none() {
            let file = File::create(&self.tmp).map_err(|e| Error::io(&self.tmp, e))?;
            let w =
                ArrowWriter::try_new(file, schema, Some(self.props.clone())).map_err(|e| Error::data(&self.tmp, e))?;
            self.writer = Some(w);
        }
        let w = self.writer.as_mut().expect("created above");
        w.write(&batch).map_err(|e| Error::data(&self.tmp, e))?;
        w.flush().map_err(|e| Error::data(&self.tmp, e))?;
        self.rows += batch.num_rows() as u64;
        Ok(())
    }

    /// Finishes the footer and renames the file into place; returns its row count.
    /// On failure the temporary file is removed.
    pub fn finish(self) -> Result<u64> {
        let w = self.writer.ok_or_else(|| Error::data(&self.path, "a table needs at least one row group"))?;
        if let Err(e) = w.close() {
            let _ = std::fs::remove_file(&self.tmp);
            return Err(Error::data(&self.tmp, e));
        }
        crate::atomic::commit(&self.tmp, &self.path)?;
        Ok(self.rows)
    }

    /// Removes the temporary file of a table that will not be finished.
    pub fn abandon(self) {
        drop(self.writer);
        let _ = std::fs::remove_file(&self.tmp);
    }
}

/// Writes `columns` as one table file (one row group), atomically.
pub fn write_table(path: &Path, columns: &[Column]) -> Result<()> {
    write_table_with(path, columns, &WriteOptions::default())
}

/// [`write_table`] with options.
pub fn write_table_with(path: &Path, columns: &[Column], opts: &WriteOptions) -> Result<()> {
    let schema = schema_of(columns);
    let arrays: Vec<ArrayRef> = columns.iter().map(|c| c.values.clone().into_array()).collect();
    let batch = RecordBatch::try_new(schema.clone(), arrays).map_err(|e| Error::data(path, e))?;
    crate::atomic::write_with(path, |f| {
        let mut w = ArrowWriter::try_new(f, schema, Some(properties(opts))).map_err(|e| Error::data(path, e))?;
        w.write(&batch).map_err(|e| Error::data(path, e))?;
        w.close().map_err(|e| Error::data(path, e))?;
        Ok(())
    })
}

/// The value of footer metadata `key` of a Parquet file, if present.
pub fn read_metadata(path: &Path, key: &str) -> Result<Option<String>> {
    let file = File::open(path).map_err(|e| Error::io(path, e))?;
    let reader = parquet::file::serialized_reader::SerializedFileReader::new(file).map_err(|e| Error::data(path, e))?;
    Ok(reader
        .metadata()
        .file_metadata()
        .key_value_metadata()
        .and_then(|kv| kv.iter().find(|k| k.key == key).and_then(|k| k.value.clone())))
}

/// Every value of int64 column `name` of a Parquet file, in row order (nulls refused).
pub fn read_i64_column(path: &Path, name: &str) -> Result<Vec<i64>> {
    let file = File::open(path).map_err(|e| Error::io(path, e))?;
    let reader = parquet::arrow::arrow_reader::ParquetRecordBatchReaderBuilder::try_new(file)
        .and_then(|b| b.build())
        .map_err(|e| Error::data(path, e))?;
    let mut out = Vec::new();
    for batch in reader {
        let batch = batch.map_err(|e| Error::data(path, e))?;
        let ids = batch
            .column_by_name(name)
            .and_then(|c| c.as_any().downcast_ref::<Int64Array>().cloned())
            .ok_or_else(|| Error::data(path, format!("no int64 {name} column")))?;
        if ids.null_count() > 0 {
            return Err(Error::data(path, format!("column {name} has nulls")));
        }
        out.extend(ids.values().iter().copied());
    }
    Ok(out)
}
