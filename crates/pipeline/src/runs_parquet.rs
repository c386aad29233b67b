//! The runs table as Parquet (the only module that touches the parquet/arrow API, which changes with
//! every major release).
//!
//! Column types follow the runs-table schema: the integer columns `seed`, `steps`, `collisions` and
//! `deadlocks` are `Int64`; every other column is `Float64`. Values are parsed from the runs table's
//! CSV text, whose floats are written in shortest round-trip form, so the Parquet file holds exactly
//! the same numbers as `runs.csv`.

use crate::bail;
use crate::error::{Context, Result};
use arrow_array::{ArrayRef, Float64Array, Int64Array, RecordBatch};
use arrow_schema::{DataType, Field, Schema};
use parquet::arrow::ArrowWriter;
use parquet::basic::{Compression, ZstdLevel};
use parquet::file::properties::WriterProperties;
use std::path::Path;
use std::sync::Arc;

/// Writes `csv_text` (a runs table with a header line) to `path` as Parquet, atomically. A value
/// that does not parse is an error naming `path`, the line and the column.
///
/// ```
/// use pipeline::runs_parquet::write_runs_parquet;
/// let dir = tempfile::tempdir().unwrap();
/// let path = dir.path().join("runs.parquet");
/// write_runs_parquet("seed,mean_entropy\n0,2.5\n", &path).unwrap();
/// assert!(path.is_file());
/// let e = write_runs_parquet("seed,mean_entropy\n0,x\n", &path).unwrap_err().to_string();
/// assert!(e.contains("runs.parquet") && e.contains("mean_entropy"), "{e}");
/// ```
pub fn write_runs_parquet(csv_text: &str, path: &Path) -> Result<()> {
    let bytes =
        runs_parquet_bytes(csv_text).with_context(|| format!("writing {}", path.display()))?;
    crate::output::write_atomic(path, &bytes)
}

/// [`write_runs_parquet`]'s file contents, in memory.
///
/// ```
/// let bytes = pipeline::runs_parquet::runs_parquet_bytes("seed,mean_entropy\n0,2.5\n").unwrap();
/// assert_eq!(&bytes[..4], b"PAR1");
/// ```
pub fn runs_parquet_bytes(csv_text: &str) -> Result<Vec<u8>> {
    let batch = runs_batch(csv_text)?;
    let props = WriterProperties::builder()
        .set_compression(Compression::ZSTD(ZstdLevel::default()))
        .build();
    let mut out = Vec::new();
    let mut writer = ArrowWriter::try_new(&mut out, batch.schema(), Some(props))?;
    writer.write(&batch)?;
    writer.close()?;
    Ok(out)
}

fn runs_batch(csv_text: &str) -> Result<RecordBatch> {
    let mut reader = csv::ReaderBuilder::new().from_reader(csv_text.as_bytes());
    let header: Vec<String> = reader.headers()?.iter().map(str::to_owned).collect();
    let mut ints: Vec<Vec<i64>> = vec![Vec::new(); header.len()];
    let mut floats: Vec<Vec<f64>> = vec![Vec::new(); header.len()];
    let is_int: Vec<bool> = header
        .iter()
        .map(|h| vocab::schema::is_integer_column(h))
        .collect();
    for (line, record) in reader.records().enumerate() {
        let record = record?;
        if record.len() != header.len() {
            bail!(
                "runs table line {}: {} fields, expected {}",
                line + 2,
                record.len(),
                header.len()
            );
        }
        for (c, field) in record.iter().enumerate() {
            let what = || format!("runs table line {}, column {}", line + 2, header[c]);
            if is_int[c] {
                ints[c].push(field.parse().with_context(what)?);
            } else {
                floats[c].push(field.parse().with_context(what)?);
            }
        }
    }
    let fields: Vec<Field> = header
        .iter()
        .zip(&is_int)
        .map(|(h, &int)| {
            Field::new(
                h,
                if int {
                    DataType::Int64
                } else {
                    DataType::Float64
                },
                false,
            )
        })
        .collect();
    let columns: Vec<ArrayRef> = (0..header.len())
        .map(|c| -> ArrayRef {
            if is_int[c] {
                Arc::new(Int64Array::from(std::mem::take(&mut ints[c])))
            } else {
                Arc::new(Float64Array::from(std::mem::take(&mut floats[c])))
            }
        })
        .collect();
    Ok(RecordBatch::try_new(
        Arc::new(Schema::new(fields)),
        columns,
    )?)
}
