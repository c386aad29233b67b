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
use arrow_schema::SchemaRef;
use arrow_schema::{DataType, Field, Schema};
use parquet::arrow::ArrowWriter;
use parquet::basic::{Compression, ZstdLevel};
use parquet::file::properties::WriterProperties;
use std::io::Write;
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
    let mut lines = csv_text.lines();
    let mut out = Vec::new();
    let mut w = RunsParquetWriter::new(lines.next().unwrap_or_default(), &mut out)?;
    for line in lines {
        w.push(line)?;
    }
    w.finish()?;
    Ok(out)
}

/// Rows per record batch handed to the Parquet writer. A multiple of the writer's mini-batch
/// (1,024 values, after which it checks its page and dictionary limits), so the file is the
/// same, byte for byte, as one batch of all rows would make it (tested on 70,000 rows).
pub const BATCH_ROWS: usize = 8 * 1024;

/// Rows per Parquet row group. The writer holds a row group's encoded pages until it is complete
/// (about 85 bytes a row), so this bounds its memory (~6 MB); a table of at most this many rows is
/// one row group, as before streaming.
pub const ROW_GROUP_ROWS: usize = 64 * 1024;

/// The runs table written to Parquet a line at a time, holding at most [`BATCH_ROWS`] parsed rows
/// and one row group of [`ROW_GROUP_ROWS`] encoded (the sweep's tables are streamed, so memory
/// does not grow with the runs).
///
/// ```
/// use pipeline::runs_parquet::{RunsParquetWriter, runs_parquet_bytes};
/// let mut out = Vec::new();
/// let mut w = RunsParquetWriter::new("seed,mean_entropy", &mut out).unwrap();
/// w.push("0,2.5").unwrap();
/// w.push("1,0.125").unwrap();
/// w.finish().unwrap();
/// assert_eq!(out, runs_parquet_bytes("seed,mean_entropy\n0,2.5\n1,0.125\n").unwrap());
/// ```
pub struct RunsParquetWriter<W: Write + Send> {
    header: Vec<String>,
    is_int: Vec<bool>,
    ints: Vec<Vec<i64>>,
    floats: Vec<Vec<f64>>,
    rows: usize,
    line: usize,
    schema: SchemaRef,
    writer: ArrowWriter<W>,
}

impl<W: Write + Send> RunsParquetWriter<W> {
    /// A writer of the columns named by `header` (the CSV header line) into `out`.
    pub fn new(header: &str, out: W) -> Result<Self> {
        let header: Vec<String> = header.split(',').map(str::to_owned).collect();
        let is_int: Vec<bool> = header
            .iter()
            .map(|h| vocab::schema::is_integer_column(h))
            .collect();
        let fields: Vec<Field> = header
            .iter()
            .zip(&is_int)
            .map(|(h, &int)| {
                let ty = if int {
                    DataType::Int64
                } else {
                    DataType::Float64
                };
                Field::new(h, ty, false)
            })
            .collect();
        let schema = Arc::new(Schema::new(fields));
        let props = WriterProperties::builder()
            .set_compression(Compression::ZSTD(ZstdLevel::default()))
            .set_max_row_group_row_count(Some(ROW_GROUP_ROWS))
            .build();
        let writer = ArrowWriter::try_new(out, schema.clone(), Some(props))?;
        Ok(RunsParquetWriter {
            ints: vec![Vec::new(); header.len()],
            floats: vec![Vec::new(); header.len()],
            header,
            is_int,
            rows: 0,
            line: 1,
            schema,
            writer,
        })
    }

    /// Appends one row (a CSV line without its newline). A wrong field count or a value that
    /// does not parse is an error naming the table's line and the column.
    pub fn push(&mut self, line: &str) -> Result<()> {
        self.line += 1;
        let n = line.split(',').count();
        if n != self.header.len() {
            bail!(
                "runs table line {}: {n} fields, expected {}",
                self.line,
                self.header.len()
            );
        }
        for (c, field) in line.split(',').enumerate() {
            let what = || format!("runs table line {}, column {}", self.line, self.header[c]);
            if self.is_int[c] {
                self.ints[c].push(field.parse().with_context(what)?);
            } else {
                self.floats[c].push(field.parse().with_context(what)?);
            }
        }
        self.rows += 1;
        if self.rows == BATCH_ROWS {
            self.flush()?;
        }
        Ok(())
    }

    fn flush(&mut self) -> Result<()> {
        if self.rows == 0 {
            return Ok(());
        }
        let columns: Vec<ArrayRef> = (0..self.header.len())
            .map(|c| -> ArrayRef {
                if self.is_int[c] {
                    Arc::new(Int64Array::from(std::mem::take(&mut self.ints[c])))
                } else {
                    Arc::new(Float64Array::from(std::mem::take(&mut self.floats[c])))
                }
            })
            .collect();
        let batch = RecordBatch::try_new(self.schema.clone(), columns)?;
        self.writer.write(&batch)?;
        self.rows = 0;
        Ok(())
    }

    /// Writes the last rows and the file's footer.
    pub fn finish(mut self) -> Result<()> {
        self.flush()?;
        self.writer.close()?;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The streamed file (batches of BATCH_ROWS) equals, byte for byte, the one ArrowWriter
    /// makes from a single batch of all rows (the way this module wrote it before streaming), on
    /// more rows than one data page, one batch and one row group hold.
    #[test]
    fn streaming_equals_one_batch() {
        let n = 70_000u64;
        let mut text = String::from("seed,steps,mean_entropy,std_entropy\n");
        let (mut seeds, mut steps, mut a, mut b) = (vec![], vec![], vec![], vec![]);
        for i in 0..n {
            // Repeating and non-repeating values, so dictionary pages fill and fall back.
            let x = (i as f64 * 0.618_033_988_749_894_9).fract() * 3.0;
            let y = (i % 97) as f64 / 8.0;
            text.push_str(&format!("{i},{},{x},{y}\n", 2000 - (i % 3)));
            seeds.push(i as i64);
            steps.push(2000 - (i % 3) as i64);
            a.push(x);
            b.push(y);
        }
        let schema = Arc::new(Schema::new(vec![
            Field::new("seed", DataType::Int64, false),
            Field::new("steps", DataType::Int64, false),
            Field::new("mean_entropy", DataType::Float64, false),
            Field::new("std_entropy", DataType::Float64, false),
        ]));
        let batch = RecordBatch::try_new(
            schema.clone(),
            vec![
                Arc::new(Int64Array::from(seeds)),
                Arc::new(Int64Array::from(steps)),
                Arc::new(Float64Array::from(a)),
                Arc::new(Float64Array::from(b)),
            ],
        )
        .unwrap();
        let props = WriterProperties::builder()
            .set_compression(Compression::ZSTD(ZstdLevel::default()))
            .set_max_row_group_row_count(Some(ROW_GROUP_ROWS))
            .build();
        let mut whole = Vec::new();
        let mut w = ArrowWriter::try_new(&mut whole, schema, Some(props)).unwrap();
        w.write(&batch).unwrap();
        w.close().unwrap();
        let streamed = runs_parquet_bytes(&text).unwrap();
        assert!(streamed.len() > 100_000, "{}", streamed.len());
        assert!(
            streamed == whole,
            "{} vs {} bytes",
            streamed.len(),
            whole.len()
        );
        let mut file = tempfile::tempfile().unwrap();
        file.write_all(&streamed).unwrap();
        let reader = parquet::file::reader::SerializedFileReader::new(file).unwrap();
        let groups = parquet::file::reader::FileReader::metadata(&reader).num_row_groups();
        assert_eq!(groups, 2, "70,000 rows in row groups of 65,536");
    }

    #[test]
    fn bad_rows_name_line_and_column() {
        let e = runs_parquet_bytes("seed,mean_entropy\n0,1\n1\n").unwrap_err();
        assert!(
            e.to_string().contains("line 3: 1 fields, expected 2"),
            "{e}"
        );
        let e = runs_parquet_bytes("seed,mean_entropy\n0,1\nx,2\n").unwrap_err();
        assert!(e.to_string().contains("line 3, column seed"), "{e}");
    }
}
