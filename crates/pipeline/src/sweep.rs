//! Sweeps that survive clusters and crashes: shards, manifests, resumable chunks and merging.
//!
//! A sweep is `runs` consecutive seeds starting at `run_index` (navground's convention: run i uses
//! seed run_index + i). Shard I of K (1-based) takes the contiguous block
//! `[S + floor((I-1)N/K), S + floor(IN/K))`.
//!
//! An output directory holds `manifest.json` from the moment a run starts. While it runs, finished
//! blocks of rows go to `chunks/<first seed>.csv` (each written atomically), so a killed run can be
//! resumed: a rerun with the same manifest skips the seeds already in chunks. At the end `runs.csv`
//! (header + rows sorted by seed) and `runs.parquet` are written atomically, the manifest is marked
//! complete with the row count and the SHA-256 of `runs.csv`, and the chunks are removed.

use crate::bail;
use crate::error::{Context, Error, Result};
use serde::{Deserialize, Serialize};
use sha2::{Digest, Sha256};
use std::collections::BTreeMap;
use std::fs;
use std::ops::Range;
use std::path::{Path, PathBuf};

/// Top-level entries a run directory may hold (what `--force` may replace).
pub const RUN_DIR_ENTRIES: [&str; 6] = [
    MANIFEST,
    CHUNKS,
    "runs.csv",
    "runs.parquet",
    "config.yaml",
    "positions",
];

/// Name of the manifest file inside an output directory.
pub const MANIFEST: &str = "manifest.json";
const CHUNKS: &str = "chunks";
const FORMAT: &str = "toposafe-runs/1";

/// Shard I of K, 1-based.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct ShardSpec {
    /// I, 1-based.
    pub index: u64,
    /// K.
    pub count: u64,
}

impl ShardSpec {
    /// The whole sweep as one shard.
    pub const WHOLE: ShardSpec = ShardSpec { index: 1, count: 1 };

    /// Parses `I/K` with 1 <= I <= K.
    pub fn parse(text: &str) -> Result<Self, String> {
        let (i, k) = text
            .split_once('/')
            .ok_or_else(|| format!("--shard '{text}': expected I/K, e.g. 3/16"))?;
        let parse = |s: &str, what: &str| {
            s.trim()
                .parse::<u64>()
                .map_err(|_| format!("--shard '{text}': {what} '{s}' is not a positive integer"))
        };
        let (index, count) = (parse(i, "index")?, parse(k, "count")?);
        if count == 0 || index == 0 || index > count {
            return Err(format!("--shard '{text}': need 1 <= I <= K"));
        }
        Ok(ShardSpec { index, count })
    }

    /// Seeds of this shard within the sweep `[start, start + runs)`.
    pub fn seeds(&self, start: u64, runs: u64) -> Range<u64> {
        let bound = |i: u64| start + ((i as u128 * runs as u128) / self.count as u128) as u64;
        bound(self.index - 1)..bound(self.index)
    }
}

/// What a directory of runs holds; compared field by field before resuming or merging.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Manifest {
    /// `toposafe-runs/1`.
    pub format: String,
    /// The version that wrote it.
    pub toposafe_version: String,
    /// SHA-256 of the effective experiment (config after command-line overrides), hex.
    pub config_sha256: String,
    /// First seed and number of runs of the whole sweep.
    pub sweep_run_index: u64,
    /// Runs of the whole sweep.
    pub sweep_runs: u64,
    /// This directory's shard.
    pub shard: ShardSpec,
    /// This directory's seeds, `[seed_start, seed_end)`.
    pub seed_start: u64,
    /// End (exclusive) of this directory's seeds.
    pub seed_end: u64,
    /// Filled in when the directory is complete.
    pub complete: bool,
    /// Rows of `runs.csv`, once complete.
    pub rows: Option<u64>,
    /// SHA-256 of `runs.csv`, once complete.
    pub runs_csv_sha256: Option<String>,
    /// The output options that change what the directory holds (simulator semantics, steps per
    /// run, positions format), readable; a resume with other options is refused, naming them.
    #[serde(default)]
    pub outputs: Option<String>,
}

impl Manifest {
    /// The manifest of a new (incomplete) run.
    pub fn new(config_sha256: String, run_index: u64, runs: u64, shard: ShardSpec) -> Self {
        let seeds = shard.seeds(run_index, runs);
        Manifest {
            format: FORMAT.into(),
            toposafe_version: env!("CARGO_PKG_VERSION").into(),
            config_sha256,
            sweep_run_index: run_index,
            sweep_runs: runs,
            shard,
            seed_start: seeds.start,
            seed_end: seeds.end,
            complete: false,
            rows: None,
            runs_csv_sha256: None,
            outputs: None,
        }
    }

    /// The same manifest recording `outputs` (see [`Manifest::outputs`]).
    pub fn with_outputs(mut self, outputs: String) -> Self {
        self.outputs = Some(outputs);
        self
    }

    /// This directory's seeds.
    pub fn seeds(&self) -> Range<u64> {
        self.seed_start..self.seed_end
    }

    /// Reads `dir/manifest.json`; `Ok(None)` when there is none.
    pub fn load(dir: &Path) -> Result<Option<Self>> {
        let path = dir.join(MANIFEST);
        if !path.exists() {
            return Ok(None);
        }
        let text =
            fs::read_to_string(&path).with_context(|| format!("reading {}", path.display()))?;
        let manifest: Manifest = serde_json::from_str(&text).map_err(|e| {
            Error::BadInput(format!("{}: not a toposafe manifest: {e}", path.display()))
        })?;
        if manifest.format != FORMAT {
            return Err(Error::BadInput(format!(
                "{}: format '{}', expected '{FORMAT}'",
                path.display(),
                manifest.format
            )));
        }
        Ok(Some(manifest))
    }

    /// Writes `dir/manifest.json` atomically.
    pub fn save(&self, dir: &Path) -> Result<()> {
        let text = serde_json::to_string_pretty(self)?;
        crate::output::write_atomic(&dir.join(MANIFEST), text.as_bytes())
    }

    /// The first difference that forbids resuming `self` from `other`, as `field: a vs b`.
    pub fn difference(&self, other: &Manifest) -> Option<String> {
        let pairs = [
            (
                "output options",
                self.outputs.clone().unwrap_or_default(),
                other.outputs.clone().unwrap_or_default(),
            ),
            (
                "config_sha256",
                self.config_sha256.clone(),
                other.config_sha256.clone(),
            ),
            (
                "sweep run_index",
                self.sweep_run_index.to_string(),
                other.sweep_run_index.to_string(),
            ),
            (
                "sweep runs",
                self.sweep_runs.to_string(),
                other.sweep_runs.to_string(),
            ),
            (
                "shard",
                format!("{}/{}", self.shard.index, self.shard.count),
                format!("{}/{}", other.shard.index, other.shard.count),
            ),
        ];
        pairs
            .into_iter()
            .find(|(_, a, b)| a != b)
            .map(|(field, a, b)| format!("{field}: {a} (directory) vs {b} (this run)"))
    }
}

/// SHA-256 of `bytes`, lower-case hex.
pub fn sha256_hex(bytes: &[u8]) -> String {
    Sha256::digest(bytes)
        .iter()
        .map(|b| format!("{b:02x}"))
        .collect()
}

/// Opens `dir` for a run described by `wanted`: creates it with an incomplete manifest, or resumes
/// an incomplete run of the same sweep. Returns the rows already done, keyed by seed (each a CSV
/// line without its newline). Refuses a directory of a different run, a complete one (unless
/// `force`), and a non-empty directory without a manifest.
///
/// A chunk whose checksum (written after its data) is missing or does not match is dropped and its
/// runs are done again; its path is added to `redo`.
pub fn open_run_dir(
    dir: &Path,
    wanted: &Manifest,
    force: bool,
    redo: &mut Vec<String>,
) -> Result<BTreeMap<u64, String>> {
    crate::outdir::check_out_path(dir)?;
    if force && dir.exists() {
        // --force replaces only a run directory's own entries, never a user's file.
        crate::outdir::check_replaceable(dir, true, &RUN_DIR_ENTRIES)?;
        fs::remove_dir_all(dir).with_context(|| format!("removing {}", dir.display()))?;
    }
    match Manifest::load(dir)? {
        Some(found) => {
            if let Some(diff) = found.difference(wanted) {
                return Err(Error::BadInput(format!(
                    "{} holds a different run ({diff}); choose another --out or pass --force",
                    dir.display()
                )));
            }
            if found.complete {
                return Err(Error::BadInput(format!(
                    "{} already holds this complete run; pass --force to redo it",
                    dir.display()
                )));
            }
            read_chunks(dir, &wanted.seeds(), redo)
        }
        None => {
            if dir.exists() && fs::read_dir(dir)?.next().is_some() {
                return Err(Error::BadInput(format!(
                    "{} exists and is not a toposafe run directory; choose another --out or pass --force",
                    dir.display()
                )));
            }
            fs::create_dir_all(dir.join(CHUNKS))
                .with_context(|| format!("creating {}", dir.display()))?;
            wanted.save(dir)?;
            Ok(BTreeMap::new())
        }
    }
}

fn read_chunks(
    dir: &Path,
    seeds: &Range<u64>,
    redo: &mut Vec<String>,
) -> Result<BTreeMap<u64, String>> {
    let mut rows = BTreeMap::new();
    let chunk_dir = dir.join(CHUNKS);
    fs::create_dir_all(&chunk_dir)?;
    for entry in fs::read_dir(&chunk_dir)? {
        let path = entry?.path();
        let name = path
            .file_name()
            .and_then(|n| n.to_str())
            .unwrap_or_default();
        if !name.ends_with(".csv") || name.starts_with('.') {
            continue; // a temporary file of a write that was interrupted
        }
        let bytes = fs::read(&path).with_context(|| format!("reading {}", path.display()))?;
        let sum_path = path.with_extension("sha256");
        let recorded = fs::read_to_string(&sum_path).unwrap_or_default();
        let text = match String::from_utf8(bytes) {
            Ok(t) if recorded.trim() == sha256_hex(t.as_bytes()) => t,
            _ => {
                // Ours and unverifiable: dropped, and its runs are simulated again.
                redo.push(path.display().to_string());
                let _ = fs::remove_file(&path);
                let _ = fs::remove_file(&sum_path);
                continue;
            }
        };
        for (n, line) in text.lines().enumerate() {
            let seed: u64 = line
                .split(',')
                .next()
                .and_then(|s| s.parse().ok())
                .ok_or_else(|| {
                    Error::BadInput(format!("{} line {}: no seed", path.display(), n + 1))
                })?;
            if !seeds.contains(&seed) {
                return Err(Error::BadInput(format!(
                    "{} line {}: seed {seed} outside this run's seeds {}..{}",
                    path.display(),
                    n + 1,
                    seeds.start,
                    seeds.end
                )));
            }
            rows.insert(seed, line.to_owned());
        }
    }
    Ok(rows)
}

/// Stores a finished block of rows (CSV lines, each starting with its seed) durably.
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

/// Writes the final `runs.csv` + `runs.parquet`, completes the manifest and drops the chunks.
pub fn finish_run_dir(
    dir: &Path,
    manifest: &Manifest,
    header: &str,
    rows: &BTreeMap<u64, String>,
) -> Result<()> {
    let expected = manifest.seed_end - manifest.seed_start;
    if rows.len() as u64 != expected || rows.keys().copied().ne(manifest.seeds()) {
        bail!("internal: {} rows for {} seeds", rows.len(), expected);
    }
    let csv = runs_csv_text(header, rows.values().map(String::as_str));
    crate::output::write_atomic(&dir.join("runs.csv"), csv.as_bytes())?;
    crate::runs_parquet::write_runs_parquet(&csv, &dir.join("runs.parquet"))?;
    let mut done = manifest.clone();
    done.complete = true;
    done.rows = Some(expected);
    done.runs_csv_sha256 = Some(sha256_hex(csv.as_bytes()));
    done.save(dir)?;
    let _ = fs::remove_dir_all(dir.join(CHUNKS));
    Ok(())
}

fn runs_csv_text<'a>(header: &str, lines: impl Iterator<Item = &'a str>) -> String {
    let mut csv = String::with_capacity(1 << 16);
    csv.push_str(header);
    csv.push('\n');
    for line in lines {
        csv.push_str(line);
        csv.push('\n');
    }
    csv
}

/// Merges complete shard directories into `out` (runs.csv byte-identical to the unsharded run's,
/// runs.parquet, and a complete manifest of the whole sweep). Checks that every shard belongs to the
/// same sweep, is complete and intact (row count and checksum), and that together they cover the
/// sweep's seeds with no gap and no overlap.
pub fn merge_dirs(inputs: &[PathBuf], out: &Path, force: bool) -> Result<Manifest> {
    crate::outdir::check_out_path(out)?;
    if inputs.is_empty() {
        return Err(Error::BadInput("merge: no input directories given".into()));
    }
    let mut shards = Vec::new();
    for dir in inputs {
        let manifest = Manifest::load(dir)?.ok_or_else(|| {
            Error::BadInput(format!(
                "{}: no {MANIFEST} (not a toposafe simulate output)",
                dir.display()
            ))
        })?;
        if !manifest.complete {
            return Err(Error::BadInput(format!(
                "{}: shard {}/{} is incomplete (rerun it to resume)",
                dir.display(),
                manifest.shard.index,
                manifest.shard.count
            )));
        }
        let csv_path = dir.join("runs.csv");
        let csv = fs::read(&csv_path).with_context(|| format!("reading {}", csv_path.display()))?;
        if manifest.runs_csv_sha256.as_deref() != Some(sha256_hex(&csv).as_str()) {
            return Err(Error::BadInput(format!(
                "{}: checksum does not match its manifest (file changed or damaged)",
                csv_path.display()
            )));
        }
        shards.push((dir.clone(), manifest, csv));
    }
    let first = shards[0].1.clone();
    for (dir, m, _) in &shards[1..] {
        if m.config_sha256 != first.config_sha256
            || m.sweep_run_index != first.sweep_run_index
            || m.sweep_runs != first.sweep_runs
        {
            return Err(Error::BadInput(format!(
                "{}: belongs to another sweep than {} (config or seeds differ)",
                dir.display(),
                shards[0].0.display()
            )));
        }
    }
    shards.sort_by_key(|(_, m, _)| m.seed_start);
    let mut next = first.sweep_run_index;
    for (dir, m, _) in &shards {
        if m.seed_start > next {
            return Err(Error::BadInput(format!(
                "merge: seeds {next}..{} are missing (no shard holds them)",
                m.seed_start
            )));
        }
        if m.seed_start < next {
            return Err(Error::BadInput(format!(
                "{}: seeds {}..{} overlap another shard",
                dir.display(),
                m.seed_start,
                next.min(m.seed_end)
            )));
        }
        next = m.seed_end;
    }
    let end = first.sweep_run_index + first.sweep_runs;
    if next != end {
        return Err(Error::BadInput(format!(
            "merge: seeds {next}..{end} are missing (no shard holds them)"
        )));
    }
    let mut header: Option<String> = None;
    let mut lines: Vec<String> = Vec::new();
    for (dir, _, csv) in &shards {
        let text = std::str::from_utf8(csv)
            .map_err(|_| Error::BadInput(format!("{}/runs.csv: not UTF-8", dir.display())))?;
        let mut it = text.lines();
        let h = it.next().unwrap_or_default().to_owned();
        match &header {
            None => header = Some(h),
            Some(h0) if *h0 != h => {
                return Err(Error::BadInput(format!(
                    "{}/runs.csv: columns differ from the other shards",
                    dir.display()
                )));
            }
            Some(_) => {}
        }
        lines.extend(it.map(str::to_owned));
    }
    if out.exists() && fs::read_dir(out)?.next().is_some() {
        if !force {
            return Err(Error::BadInput(format!(
                "{} exists and is not empty; choose another --out or pass --force",
                out.display()
            )));
        }
        crate::outdir::check_replaceable(out, true, &RUN_DIR_ENTRIES)?;
    }
    let mut merged = Manifest::new(
        first.config_sha256.clone(),
        first.sweep_run_index,
        first.sweep_runs,
        ShardSpec::WHOLE,
    );
    merged.outputs = first.outputs.clone();
    let rows: BTreeMap<u64, String> = lines
        .into_iter()
        .map(|l| {
            (
                l.split(',')
                    .next()
                    .and_then(|s| s.parse().ok())
                    .unwrap_or(u64::MAX),
                l,
            )
        })
        .collect();
    // Built in the output's staging folder; the old directory (which --force allowed) is moved
    // aside only once the new one is complete (see `outdir::Staging::publish`).
    let staging = crate::outdir::Staging::open(out, "merge")?;
    finish_run_dir(
        staging.dir(),
        &merged,
        header.as_deref().unwrap_or_default(),
        &rows,
    )?;
    staging.publish()?;
    merged.complete = true;
    Ok(merged)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Hand-checked: 10 seeds from 100 in 3 shards -> [100,103), [103,106), [106,110).
    #[test]
    fn shard_blocks_are_contiguous_and_cover_the_sweep() {
        let blocks: Vec<_> = (1..=3)
            .map(|i| ShardSpec { index: i, count: 3 }.seeds(100, 10))
            .collect();
        assert_eq!(blocks, vec![100..103, 103..106, 106..110]);
        assert_eq!(ShardSpec { index: 1, count: 1 }.seeds(5, 0), 5..5);
    }

    #[test]
    fn shard_parse_rejects_out_of_range() {
        assert_eq!(
            ShardSpec::parse("2/4"),
            Ok(ShardSpec { index: 2, count: 4 })
        );
        for bad in ["0/4", "5/4", "1/0", "x/2", "3", ""] {
            assert!(ShardSpec::parse(bad).is_err(), "{bad}");
        }
    }
}
