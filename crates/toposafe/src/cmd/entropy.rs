//! `toposafe entropy`: persistent entropy (H0 Vietoris-Rips) of point clouds given as CSV
//! `cloud,x,y`; prints `cloud,n,entropy` on stdout, one row per cloud in order of first appearance.
//! Also home of the strict CSV reading shared with `features` (errors name file, line, column).

use crate::exit::bad_input_msg;
use anyhow::Result;
use std::collections::HashMap;
use std::io::Write;
use std::path::{Path, PathBuf};
use topo::{EntropyOptions, InfiniteBar};

/// What to do with the infinite H0 bar (`--infinite-bar`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum InfiniteBarArg {
    /// Cap it at the cloud's diameter (the paper's choice).
    Cap,
    /// Leave it out.
    Drop,
}

impl From<InfiniteBarArg> for InfiniteBar {
    fn from(a: InfiniteBarArg) -> Self {
        match a {
            InfiniteBarArg::Cap => InfiniteBar::Cap,
            InfiniteBarArg::Drop => InfiniteBar::Drop,
        }
    }
}

/// Arguments of `toposafe entropy`.
#[derive(clap::Args)]
pub struct Args {
    /// CSV with header `cloud,x,y`: one point per row; rows with the same cloud id form one cloud
    /// wherever they appear.
    #[arg(long, value_name = "FILE.csv")]
    pub points: PathBuf,
    /// Cap the infinite bar at the cloud's diameter, or drop it.
    #[arg(long, value_enum, default_value = "cap")]
    pub infinite_bar: InfiniteBarArg,
    /// Round each entropy to K decimals (numpy's rule); default: full precision.
    #[arg(long, value_name = "K", value_parser = clap::value_parser!(u32).range(0..=15))]
    pub round: Option<u32>,
}

/// One data row of a CSV file: its 1-based line number and its fields (trimmed, UTF-8 checked).
pub(crate) struct Row {
    pub line: u64,
    pub fields: Vec<String>,
}

/// Reads `path` as CSV whose header must be exactly `header`; every data row must have
/// `header.len()` fields. Errors are bad input, one line naming the file and line (and column).
pub(crate) fn read_csv(path: &Path, header: &[&str]) -> Result<Vec<Row>> {
    let file = path.display();
    let bytes =
        std::fs::read(path).map_err(|e| bad_input_msg(format!("cannot read {file}: {e}")))?;
    let want = header.join(",");
    let mut rdr = csv::ReaderBuilder::new()
        .has_headers(false)
        .flexible(true)
        .trim(csv::Trim::All)
        .from_reader(bytes.as_slice());
    let mut rows = Vec::new();
    let mut seen_header = false;
    for rec in rdr.byte_records() {
        let rec = rec.map_err(|e| bad_input_msg(format!("{file}: invalid CSV: {e}")))?;
        let line = rec.position().map_or(0, |p| p.line());
        let mut fields = Vec::with_capacity(rec.len());
        for (i, f) in rec.iter().enumerate() {
            let s = std::str::from_utf8(f).map_err(|_| {
                bad_input_msg(format!(
                    "{file}: line {line}, column {}: not valid UTF-8",
                    i + 1
                ))
            })?;
            fields.push(s.to_string());
        }
        if !seen_header {
            if let Some(first) = fields.first_mut()
                && let Some(rest) = first.strip_prefix('\u{feff}')
            {
                *first = rest.to_string();
            }
            if fields != header {
                return Err(bad_input_msg(format!(
                    "{file}: line {line}: expected header `{want}`, found `{}`",
                    fields.join(",")
                )));
            }
            seen_header = true;
            continue;
        }
        if fields.len() != header.len() {
            return Err(bad_input_msg(format!(
                "{file}: line {line}: expected {} fields ({want}), found {}",
                header.len(),
                fields.len()
            )));
        }
        rows.push(Row { line, fields });
    }
    if !seen_header {
        return Err(bad_input_msg(format!(
            "{file}: empty file, expected header `{want}`"
        )));
    }
    if rows.is_empty() {
        return Err(bad_input_msg(format!(
            "{file}: no data rows after the header"
        )));
    }
    Ok(rows)
}

/// Field `col` (0-based) of `row` as a finite f64.
pub(crate) fn parse_finite(path: &Path, row: &Row, col: usize, name: &str) -> Result<f64> {
    let s = &row.fields[col];
    match s.parse::<f64>() {
        Ok(v) if v.is_finite() => Ok(v),
        _ => Err(bad_input_msg(format!(
            "{}: line {}, column {} ({name}): expected a finite number, found `{s}`",
            path.display(),
            row.line,
            col + 1
        ))),
    }
}

/// Field `col` (0-based) of `row` as a non-negative integer.
pub(crate) fn parse_index(path: &Path, row: &Row, col: usize, name: &str) -> Result<u64> {
    let s = &row.fields[col];
    s.parse::<u64>().map_err(|_| {
        bad_input_msg(format!(
            "{}: line {}, column {} ({name}): expected a non-negative integer, found `{s}`",
            path.display(),
            row.line,
            col + 1
        ))
    })
}

/// Clouds of a `cloud,x,y` file in order of first appearance.
fn load_clouds(path: &Path) -> Result<Vec<(String, Vec<[f64; 2]>)>> {
    let rows = read_csv(path, &["cloud", "x", "y"])?;
    let mut index: HashMap<String, usize> = HashMap::new();
    let mut clouds: Vec<(String, Vec<[f64; 2]>)> = Vec::new();
    for row in &rows {
        let id = &row.fields[0];
        if id.is_empty() {
            return Err(bad_input_msg(format!(
                "{}: line {}, column 1 (cloud): empty cloud id",
                path.display(),
                row.line
            )));
        }
        let p = [
            parse_finite(path, row, 1, "x")?,
            parse_finite(path, row, 2, "y")?,
        ];
        let k = *index.entry(id.clone()).or_insert_with(|| {
            clouds.push((id.clone(), Vec::new()));
            clouds.len() - 1
        });
        clouds[k].1.push(p);
    }
    Ok(clouds)
}

pub fn run(args: Args) -> Result<()> {
    let clouds = load_clouds(&args.points)?;
    let opts = EntropyOptions {
        infinite_bar: args.infinite_bar.into(),
        round: args.round,
    };
    let mut ws = topo::EntropyWorkspace::new();
    let mut out = csv::Writer::from_writer(Vec::new());
    out.write_record(["cloud", "n", "entropy"])?;
    for (id, pts) in &clouds {
        let pe = ws.persistent_entropy(pts, &opts);
        out.write_record([id.as_str(), &pts.len().to_string(), &pe.to_string()])?;
    }
    let bytes = out.into_inner().map_err(|e| anyhow::anyhow!("{e}"))?;
    let mut stdout = std::io::stdout().lock();
    stdout.write_all(&bytes)?;
    stdout.flush()?;
    Ok(())
}
