//! Strict CSV inputs: a header that must match exactly, every row complete, numbers finite.
//! Errors are bad input, one line naming the file and line (and column).

use crate::error::{Error, Result};
use std::collections::HashMap;
use std::path::Path;

/// One data row of a CSV file: its 1-based line number and its fields (trimmed, UTF-8 checked).
///
/// ```
/// let rows = pipeline::inputs::parse_csv("pts.csv", b"cloud,x,y\n a , 0,1\nb,2 ,3\n", &["cloud", "x", "y"]).unwrap();
/// // Line numbers count the header as line 1; fields are trimmed.
/// assert_eq!((rows[0].line, rows[1].line), (2, 3));
/// assert_eq!(rows[0].fields, ["a", "0", "1"]);
/// assert_eq!(rows[1].fields, ["b", "2", "3"]);
/// ```
pub struct Row {
    /// 1-based line number in the file.
    pub line: u64,
    /// The fields, trimmed.
    pub fields: Vec<String>,
}

/// How [`read_input`] bounds a file (see [`vocab::bounded`]).
///
/// ```
/// use pipeline::inputs::{InputKind, read_input};
///
/// let dir = tempfile::tempdir().unwrap();
/// let path = dir.path().join("one-line.json");
/// // One line of 1 MiB + 1 byte: too long a line for a text table, fine as one-line JSON.
/// std::fs::write(&path, vec![b' '; (1 << 20) + 1]).unwrap();
/// assert!(read_input(&path, InputKind::Text).unwrap_err().to_string().contains("longer than 1048576 bytes"));
/// assert_eq!(read_input(&path, InputKind::Binary).unwrap().len(), (1 << 20) + 1);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum InputKind {
    /// Text read line by line (CSV, rule files): lines of at most 1 MiB.
    Text,
    /// Binary or one-line text (positions, JSON): only the total size is bounded.
    Binary,
}

/// Reads a user's input file whole, bounded (a quarter of the available memory; for text, lines
/// of at most 1 MiB), so that `/dev/zero` or an endless pipe is refused instead of exhausting
/// the memory. Errors are bad input naming the file.
///
/// ```
/// use pipeline::inputs::{InputKind, read_input};
/// let err = read_input(std::path::Path::new("/dev/zero"), InputKind::Text).unwrap_err();
/// assert_eq!(err.to_string(), "/dev/zero: cannot read: line 1 is longer than 1048576 bytes: not a text table");
/// assert!(read_input(std::path::Path::new("/no/such/file"), InputKind::Binary).is_err());
/// ```
pub fn read_input(path: &Path, kind: InputKind) -> Result<Vec<u8>> {
    use std::io::Read;
    let err = |e: std::io::Error| Error::BadInput(format!("{}: cannot read: {e}", path.display()));
    let file = std::fs::File::open(path).map_err(err)?;
    let mut bytes = Vec::new();
    match kind {
        InputKind::Text => vocab::bounded::Bounded::text_default(file).read_to_end(&mut bytes),
        InputKind::Binary => vocab::bounded::Bounded::binary_default(file).read_to_end(&mut bytes),
    }
    .map_err(err)?;
    Ok(bytes)
}

/// [`read_input`] as UTF-8 text.
///
/// ```
/// let dir = tempfile::tempdir().unwrap();
/// let path = dir.path().join("rules.txt");
/// std::fs::write(&path, "x <= 1\n").unwrap();
/// let text = pipeline::inputs::read_text(&path, pipeline::inputs::InputKind::Text).unwrap();
/// assert_eq!(text, "x <= 1\n");
/// ```
pub fn read_text(path: &Path, kind: InputKind) -> Result<String> {
    String::from_utf8(read_input(path, kind)?).map_err(|e| {
        Error::BadInput(format!(
            "{}: byte {}: not valid UTF-8",
            path.display(),
            e.utf8_error().valid_up_to()
        ))
    })
}

/// Reads `path` as CSV whose header must be exactly `header`; every data row must have
/// `header.len()` fields. Errors are bad input, one line naming the file and line (and column).
///
/// ```
/// use pipeline::inputs::read_csv;
///
/// let dir = tempfile::tempdir().unwrap();
/// let path = dir.path().join("pts.csv");
/// std::fs::write(&path, "cloud,x,y\na,0,1\na,2\n").unwrap();
/// let Err(e) = read_csv(&path, &["cloud", "x", "y"]) else { panic!("line 3 is short") };
/// assert!(e.is_bad_input());
/// assert_eq!(e.to_string(), format!("{}: line 3: expected 3 fields (cloud,x,y), found 2", path.display()));
/// let Err(e) = read_csv(&path, &["id", "x", "y"]) else { panic!("the header differs") };
/// assert!(e.to_string().ends_with("line 1: expected header `id,x,y`, found `cloud,x,y`"));
/// ```
pub fn read_csv(path: &Path, header: &[&str]) -> Result<Vec<Row>> {
    let file = path.display().to_string();
    let bytes = read_input(path, InputKind::Text)?;
    parse_csv(&file, &bytes, header)
}

/// [`read_csv`] on bytes already read; `file` names them in messages.
///
/// ```
/// let rows = pipeline::inputs::parse_csv("pts.csv", b"cloud,x,y\na,0,1\n", &["cloud", "x", "y"]).unwrap();
/// assert_eq!(rows[0].line, 2);
/// assert!(pipeline::inputs::parse_csv("pts.csv", b"id,x\n", &["cloud", "x", "y"]).is_err());
/// ```
pub fn parse_csv(file: &str, bytes: &[u8], header: &[&str]) -> Result<Vec<Row>> {
    let want = header.join(",");
    let mut rdr = csv::ReaderBuilder::new()
        .has_headers(false)
        .flexible(true)
        .trim(csv::Trim::All)
        .from_reader(bytes);
    let mut rows = Vec::new();
    let mut seen_header = false;
    for rec in rdr.byte_records() {
        let rec = rec.map_err(|e| Error::BadInput(format!("{file}: invalid CSV: {e}")))?;
        let line = rec.position().map_or(0, |p| p.line());
        let mut fields = Vec::with_capacity(rec.len());
        for (i, f) in rec.iter().enumerate() {
            let s = std::str::from_utf8(f).map_err(|_| {
                Error::BadInput(format!(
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
                return Err(Error::BadInput(format!(
                    "{file}: line {line}: expected header `{want}`, found `{}`",
                    fields.join(",")
                )));
            }
            seen_header = true;
            continue;
        }
        if fields.len() != header.len() {
            return Err(Error::BadInput(format!(
                "{file}: line {line}: expected {} fields ({want}), found {}",
                header.len(),
                fields.len()
            )));
        }
        rows.push(Row { line, fields });
    }
    if !seen_header {
        return Err(Error::BadInput(format!(
            "{file}: empty file, expected header `{want}`"
        )));
    }
    if rows.is_empty() {
        return Err(Error::BadInput(format!(
            "{file}: no data rows after the header"
        )));
    }
    Ok(rows)
}

/// Field `col` (0-based) of `row` as a finite f64; `path` names the file in messages.
///
/// ```
/// use pipeline::inputs::{Row, parse_finite};
/// use std::path::Path;
///
/// let row = Row { line: 7, fields: vec!["1.5".into(), "inf".into()] };
/// assert_eq!(parse_finite(Path::new("pts.csv"), &row, 0, "x").unwrap(), 1.5);
/// let e = parse_finite(Path::new("pts.csv"), &row, 1, "y").unwrap_err();
/// assert_eq!(e.to_string(), "pts.csv: line 7, column 2 (y): expected a finite number, found `inf`");
/// ```
pub fn parse_finite(path: &Path, row: &Row, col: usize, name: &str) -> Result<f64> {
    let s = &row.fields[col];
    match s.parse::<f64>() {
        Ok(v) if v.is_finite() => Ok(v),
        _ => Err(Error::BadInput(format!(
            "{}: line {}, column {} ({name}): expected a finite number, found `{s}`",
            path.display(),
            row.line,
            col + 1
        ))),
    }
}

/// Field `col` (0-based) of `row` as a non-negative integer; `path` names the file in messages.
///
/// ```
/// use pipeline::inputs::{Row, parse_index};
/// use std::path::Path;
///
/// let row = Row { line: 4, fields: vec!["12".into(), "-1".into()] };
/// assert_eq!(parse_index(Path::new("pos.csv"), &row, 0, "step").unwrap(), 12);
/// let e = parse_index(Path::new("pos.csv"), &row, 1, "agent").unwrap_err();
/// assert_eq!(e.to_string(), "pos.csv: line 4, column 2 (agent): expected a non-negative integer, found `-1`");
/// ```
pub fn parse_index(path: &Path, row: &Row, col: usize, name: &str) -> Result<u64> {
    let s = &row.fields[col];
    s.parse::<u64>().map_err(|_| {
        Error::BadInput(format!(
            "{}: line {}, column {} ({name}): expected a non-negative integer, found `{s}`",
            path.display(),
            row.line,
            col + 1
        ))
    })
}

/// Clouds of a `cloud,x,y` file in order of first appearance (rows with the same id form one
/// cloud wherever they appear).
///
/// ```
/// let dir = tempfile::tempdir().unwrap();
/// let path = dir.path().join("clouds.csv");
/// // Cloud `a`'s rows are not contiguous; it still comes first, with both its points.
/// std::fs::write(&path, "cloud,x,y\na,0,0\nb,5,5\na,1,0\n").unwrap();
/// let clouds = pipeline::inputs::load_clouds(&path).unwrap();
/// assert_eq!(clouds, [("a".to_string(), vec![[0.0, 0.0], [1.0, 0.0]]), ("b".to_string(), vec![[5.0, 5.0]])]);
/// std::fs::write(&path, "cloud,x,y\n,0,0\n").unwrap();
/// assert!(pipeline::inputs::load_clouds(&path).unwrap_err().to_string().ends_with("line 2, column 1 (cloud): empty cloud id"));
/// ```
pub fn load_clouds(path: &Path) -> Result<Vec<(String, Vec<[f64; 2]>)>> {
    let rows = read_csv(path, &["cloud", "x", "y"])?;
    let mut index: HashMap<String, usize> = HashMap::new();
    let mut clouds: Vec<(String, Vec<[f64; 2]>)> = Vec::new();
    for row in &rows {
        let id = &row.fields[0];
        if id.is_empty() {
            return Err(Error::BadInput(format!(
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
