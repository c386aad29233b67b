//! A report table as Parquet, next to its CSV (`tables/<id>.parquet`): a column whose values are
//! all integers is `Int64`, all numbers `Float64` (full precision, as the CSV), anything else
//! `Utf8`; a value a stage did not produce (or an empty cell) is null, and, as in the CSV, a last
//! `status` column gives the reasons when the table has missing values.

use crate::error::Error;
use crate::table::{Cell, Table};
use arrow_array::{ArrayRef, Float64Array, Int64Array, RecordBatch, StringArray};
use arrow_schema::{DataType, Field, Schema};
use parquet::arrow::ArrowWriter;
use parquet::basic::{Compression, ZstdLevel};
use parquet::file::properties::WriterProperties;
use std::sync::Arc;

fn column(rows: &[Vec<Cell>], j: usize) -> (DataType, ArrayRef) {
    let cells: Vec<&Cell> = rows.iter().map(|r| &r[j]).collect();
    let missing = |c: &Cell| matches!(c, Cell::Empty) || c.not_run_reason().is_some();
    if cells
        .iter()
        .all(|c| missing(c) || matches!(c, Cell::Int(_)))
    {
        let v: Int64Array = cells
            .iter()
            .map(|c| match c {
                Cell::Int(i) => Some(*i),
                _ => None,
            })
            .collect();
        return (DataType::Int64, Arc::new(v));
    }
    if cells
        .iter()
        .all(|c| missing(c) || matches!(c, Cell::Int(_) | Cell::Num { .. }))
    {
        let v: Float64Array = cells
            .iter()
            .map(|c| match c {
                Cell::Int(i) => Some(*i as f64),
                Cell::Num { value, .. } => Some(*value),
                _ => None,
            })
            .collect();
        return (DataType::Float64, Arc::new(v));
    }
    let v: StringArray = cells
        .iter()
        .map(|c| (!missing(c)).then(|| c.csv()))
        .collect();
    (DataType::Utf8, Arc::new(v))
}

impl Table {
    /// The table as a Parquet file (zstd), typed per column (see the module documentation).
    ///
    /// ```
    /// use report::{Cell, Table};
    /// let mut t = Table::new("t", "T", &["name", "value", "n"]);
    /// t.push(vec![Cell::text("a"), Cell::num(0.125, 1), Cell::Int(3)]).unwrap();
    /// t.push(vec![Cell::text("b"), Cell::NotRun("no SVM".into()), Cell::Int(4)]).unwrap();
    /// let bytes = t.to_parquet().unwrap();
    /// assert_eq!((&bytes[..4], &bytes[bytes.len() - 4..]), (&b"PAR1"[..], &b"PAR1"[..]));
    /// ```
    pub fn to_parquet(&self) -> Result<Vec<u8>, Error> {
        let err = |e: &dyn std::fmt::Display| Error::Parquet {
            table: self.id.clone(),
            message: e.to_string(),
        };
        let mut fields = Vec::new();
        let mut arrays: Vec<ArrayRef> = Vec::new();
        for (j, name) in self.columns.iter().enumerate() {
            let (ty, a) = column(&self.rows, j);
            fields.push(Field::new(name, ty, true));
            arrays.push(a);
        }
        let reasons: Vec<Vec<String>> = self
            .rows
            .iter()
            .map(|r| {
                r.iter()
                    .zip(&self.columns)
                    .filter_map(|(c, col)| c.not_run_reason().map(|why| format!("{col}: {why}")))
                    .collect()
            })
            .collect();
        if reasons.iter().any(|r| !r.is_empty()) {
            let status: StringArray = reasons
                .iter()
                .map(|r| {
                    Some(if r.is_empty() {
                        "ok".to_string()
                    } else {
                        format!("not run: {}", r.join("; "))
                    })
                })
                .collect();
            fields.push(Field::new("status", DataType::Utf8, false));
            arrays.push(Arc::new(status));
        }
        let batch =
            RecordBatch::try_new(Arc::new(Schema::new(fields)), arrays).map_err(|e| err(&e))?;
        let props = WriterProperties::builder()
            .set_compression(Compression::ZSTD(ZstdLevel::default()))
            .build();
        let mut out = Vec::new();
        let mut w =
            ArrowWriter::try_new(&mut out, batch.schema(), Some(props)).map_err(|e| err(&e))?;
        w.write(&batch).map_err(|e| err(&e))?;
        w.close().map_err(|e| err(&e))?;
        Ok(out)
    }
}
