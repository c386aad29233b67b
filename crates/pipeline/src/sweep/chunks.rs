//! The chunk files of a run directory (`chunks/<first seed, 20 digits>.csv`, each with the
//! SHA-256 of its text beside it, written after it): storing a finished block of rows, listing and
//! verifying them on resume, and reading the rows back in seed order for the final tables.

use super::{CHUNKS, sha256_hex};
use crate::error::{Context, Error, Result};
use std::collections::{BTreeMap, BTreeSet};
use std::fs;
use std::ops::Range;
use std::path::{Path, PathBuf};

/// The seeds already stored in `dir`'s chunks (all within `seeds`); a chunk whose checksum does
/// not match is removed and named in `redo`, its runs to be simulated again.
pub(super) fn read_chunks(
    dir: &Path,
    seeds: &Range<u64>,
    redo: &mut Vec<String>,
) -> Result<BTreeSet<u64>> {
    let mut done = BTreeSet::new();
    let chunk_dir = dir.join(CHUNKS);
    fs::create_dir_all(&chunk_dir).with_context(|| format!("creating {}", chunk_dir.display()))?;
    for path in chunk_files(dir)? {
        let Some(text) = verified_chunk_text(&path)? else {
            // Ours and unverifiable: dropped, and its runs are simulated again.
            redo.push(path.display().to_string());
            let _ = fs::remove_file(&path);
            let _ = fs::remove_file(path.with_extension("sha256"));
            continue;
        };
        for (n, (seed, _)) in chunk_lines(&path, &text)?.into_iter().enumerate() {
            if !seeds.contains(&seed) {
                return Err(Error::BadInput(format!(
                    "{} line {}: seed {seed} outside this run's seeds {}..{}",
                    path.display(),
                    n + 1,
                    seeds.start,
                    seeds.end
                )));
            }
            done.insert(seed);
        }
    }
    Ok(done)
}

/// The chunk files of run directory `dir`, sorted by name (= by first seed: 20 digits); the
/// temporary files of interrupted writes are left out.
fn chunk_files(dir: &Path) -> Result<Vec<PathBuf>> {
    let chunk_dir = dir.join(CHUNKS);
    let reading = || format!("reading {}", chunk_dir.display());
    let mut paths = Vec::new();
    for entry in fs::read_dir(&chunk_dir).with_context(reading)? {
        let path = entry.with_context(reading)?.path();
        let name = path
            .file_name()
            .and_then(|n| n.to_str())
            .unwrap_or_default();
        if name.ends_with(".csv") && !name.starts_with('.') {
            paths.push(path);
        }
    }
    paths.sort();
    Ok(paths)
}

/// A chunk's text when its checksum (written after it) matches; `None` when it is missing or
/// does not (an interrupted write, or an edit).
fn verified_chunk_text(path: &Path) -> Result<Option<String>> {
    let bytes = fs::read(path).with_context(|| format!("reading {}", path.display()))?;
    let recorded = fs::read_to_string(path.with_extension("sha256")).unwrap_or_default();
    Ok(String::from_utf8(bytes)
        .ok()
        .filter(|t| recorded.trim() == sha256_hex(t.as_bytes())))
}

/// A chunk's rows, `(seed, line)`; a line without a seed is bad input naming it.
fn chunk_lines(path: &Path, text: &str) -> Result<Vec<(u64, String)>> {
    text.lines()
        .enumerate()
        .map(
            |(n, line)| match line.split(',').next().and_then(|s| s.parse().ok()) {
                Some(seed) => Ok((seed, line.to_owned())),
                None => Err(Error::BadInput(format!(
                    "{} line {}: no seed",
                    path.display(),
                    n + 1
                ))),
            },
        )
        .collect()
}

/// Stores a finished block of rows (CSV lines, each starting with its seed) durably.
///
/// ```
/// use pipeline::sweep::{sha256_hex, write_chunk};
///
/// let dir = tempfile::tempdir().unwrap();
/// write_chunk(dir.path(), &[(5, "5,0.5".into()), (6, "6,1.5".into())]).unwrap();
/// // Named after its first seed (20 digits), with the SHA-256 of its text beside it.
/// let chunk = dir.path().join("chunks/00000000000000000005.csv");
/// let text = std::fs::read_to_string(&chunk).unwrap();
/// assert_eq!(text, "5,0.5\n6,1.5\n");
/// let sum = std::fs::read_to_string(chunk.with_extension("sha256")).unwrap();
/// assert_eq!(sum, sha256_hex(text.as_bytes()));
/// // No rows, no chunk.
/// write_chunk(dir.path(), &[]).unwrap();
/// assert_eq!(std::fs::read_dir(dir.path().join("chunks")).unwrap().count(), 2);
/// ```
pub fn write_chunk(dir: &Path, rows: &[(u64, String)]) -> Result<()> {
    let Some((first, _)) = rows.first() else {
        return Ok(());
    };
    let mut text = String::new();
    for (_, line) in rows {
        text.push_str(line);
        text.push('\n');
    }
    // The data is synced and renamed into place first; its checksum is written after it, so a
    // chunk without a matching checksum is one whose write did not finish (or was edited).
    let path = dir.join(CHUNKS).join(format!("{first:020}.csv"));
    crate::output::write_atomic(&path, text.as_bytes())?;
    crate::output::write_atomic(
        &path.with_extension("sha256"),
        sha256_hex(text.as_bytes()).as_bytes(),
    )
}

/// A run's rows, `(seed, CSV line without its newline)`, in seed order.
pub type Rows = Box<dyn Iterator<Item = Result<(u64, String)>>>;

/// The rows stored in `dir`'s chunks, in seed order, read back one chunk at a time (each chunk's
/// checksum verified again). Chunks hold disjoint ascending runs of seeds unless a resumed run
/// redid a damaged chunk among others; then (only then) the rows are merged in memory.
///
/// ```
/// use pipeline::sweep::{chunk_rows, write_chunk};
/// let dir = tempfile::tempdir().unwrap();
/// write_chunk(dir.path(), &[(2, "2,b".into()), (3, "3,c".into())]).unwrap();
/// write_chunk(dir.path(), &[(0, "0,a".into())]).unwrap();
/// let rows: Vec<(u64, String)> = chunk_rows(dir.path()).unwrap().collect::<Result<_, _>>().unwrap();
/// assert_eq!(rows, [(0, "0,a".into()), (2, "2,b".into()), (3, "3,c".into())]);
/// // Interleaved chunks (seeds 1 and 4 in one, 2 and 3 in another) come out in seed order too.
/// write_chunk(dir.path(), &[(1, "1,x".into()), (4, "4,y".into())]).unwrap();
/// let seeds: Vec<u64> = chunk_rows(dir.path()).unwrap().map(|r| r.unwrap().0).collect();
/// assert_eq!(seeds, [0, 1, 2, 3, 4]);
/// ```
pub fn chunk_rows(dir: &Path) -> Result<Rows> {
    let paths = chunk_files(dir)?;
    let mut last: Option<u64> = None;
    let mut disjoint = true;
    for path in &paths {
        let rows = chunk_file_rows(path)?;
        if let (Some(l), Some((first, _))) = (last, rows.first())
            && *first <= l
        {
            disjoint = false;
        }
        if rows.windows(2).any(|w| w[1].0 <= w[0].0) {
            disjoint = false;
        }
        last = rows.last().map(|r| r.0).or(last);
    }
    if disjoint {
        return Ok(Box::new(paths.into_iter().flat_map(
            |path| match chunk_file_rows(&path) {
                Ok(rows) => rows.into_iter().map(Ok).collect::<Vec<_>>(),
                Err(e) => vec![Err(e)],
            },
        )));
    }
    let mut all = BTreeMap::new();
    for path in &paths {
        all.extend(chunk_file_rows(path)?);
    }
    Ok(Box::new(all.into_iter().map(Ok)))
}

/// One chunk's rows, its checksum verified.
fn chunk_file_rows(path: &Path) -> Result<Vec<(u64, String)>> {
    let Some(text) = verified_chunk_text(path)? else {
        return Err(Error::BadInput(format!(
            "{}: changed since it was written (its checksum does not match); rerun the same command to simulate its runs again",
            path.display()
        )));
    };
    chunk_lines(path, &text)
}
