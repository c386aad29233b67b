//! Merging the complete shard directories of a sweep into one run directory.

use super::{MANIFEST, Manifest, RUN_DIR_ENTRIES, ShardSpec, finish_run_dir, is_non_empty};
use crate::error::{Context, Error, Result};
use sha2::{Digest, Sha256};
use std::fs;
use std::io::BufRead;
use std::path::{Path, PathBuf};

/// What [`merge_dirs`] did.
#[derive(Debug, Clone, PartialEq)]
pub struct Merged {
    /// The merged directory's manifest (complete).
    pub manifest: Manifest,
    /// `out` already held this very merge (same sweep, runs.csv identical to the merge of these
    /// shards and matching its manifest): nothing was written.
    pub already_complete: bool,
}

/// ```
/// use pipeline::runs::*;
/// use pipeline::sweep::{ShardSpec, merge_dirs};
/// use std::path::Path;
/// let tmp = tempfile::tempdir().unwrap();
/// let over = Overrides { runs: Some(3), steps: Some(10), ..Default::default() };
/// let experiment = load_experiment(&ConfigSource::Preset(Preset::Collision), over).unwrap();
/// let sweep = |shard, out: &Path| {
///     let semantics = navsim::Semantics::default();
///     let (experiment, force, positions) = (&experiment, false, None);
///     let req = SweepRequest { experiment, semantics, shard, out, force, positions };
///     run_sweep(&req, &pipeline::Silent).unwrap();
/// };
/// let (whole, a, b) = (tmp.path().join("whole"), tmp.path().join("a"), tmp.path().join("b"));
/// sweep(ShardSpec::WHOLE, &whole);
/// sweep(ShardSpec::parse("1/2").unwrap(), &a);
/// sweep(ShardSpec::parse("2/2").unwrap(), &b);
/// let merged = tmp.path().join("merged");
/// let m = merge_dirs(&[b.clone(), a.clone()], &merged, false).unwrap();
/// assert_eq!((m.manifest.seed_start, m.manifest.seed_end, m.manifest.complete), (0, 3, true));
/// let csv = |d: &Path| std::fs::read(d.join("runs.csv")).unwrap();
/// assert_eq!(csv(&merged), csv(&whole));
/// // The same merge again (a requeued job): a verified no-op.
/// let again = merge_dirs(&[a.clone(), b.clone()], &merged, false).unwrap();
/// assert!(again.already_complete && !m.already_complete);
/// // Shard 2/2 alone leaves seeds missing: refused as bad input.
/// assert!(merge_dirs(&[b], &tmp.path().join("m2"), false).unwrap_err().is_bad_input());
/// ```
///
/// Merges complete shard directories into `out` (runs.csv byte-identical to the unsharded run's,
/// runs.parquet, and a complete manifest of the whole sweep). Checks that every shard belongs to the
/// same sweep, is complete and intact (row count and checksum), and that together they cover the
/// sweep's seeds with no gap and no overlap. `out` is checked before any work and written under
/// its lock: refused when not empty unless `force` (and then only a run directory's own entries),
/// built in its staging folder and swapped in only once complete, so an interrupted merge leaves
/// an old `out` as it was. The shards' tables are streamed (checked, hashed and copied a line at
/// a time), so memory does not grow with the runs.
pub fn merge_dirs(inputs: &[PathBuf], out: &Path, force: bool) -> Result<Merged> {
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
        if manifest.runs_csv_sha256.as_deref()
            != Some(crate::output::file_sha256(&csv_path)?.as_str())
        {
            return Err(Error::BadInput(format!(
                "{}: checksum does not match its manifest (file changed or damaged)",
                csv_path.display()
            )));
        }
        shards.push((dir.clone(), manifest, csv_path));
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
    for (dir, _, csv_path) in &shards {
        let mut h = String::new();
        open(csv_path)?
            .read_line(&mut h)
            .with_context(|| format!("reading {}", csv_path.display()))?;
        let h = h.trim_end_matches(['\n', '\r']).to_owned();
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
    }
    let paths: Vec<PathBuf> = shards.iter().map(|(_, _, p)| p.clone()).collect();
    // Checked and written under `out`'s lock (a second process on it is refused).
    let lock = crate::outdir::Lock::acquire(out)?;
    let mut merged = Manifest::new(
        first.config_sha256.clone(),
        first.sweep_run_index,
        first.sweep_runs,
        ShardSpec::WHOLE,
    );
    merged.outputs = first.outputs.clone();
    let header = header.unwrap_or_default();
    if is_non_empty(out)? {
        if !force {
            let mut hasher = Sha256::new();
            hasher.update(header.as_bytes());
            hasher.update(b"\n");
            for row in shard_rows(&paths) {
                hasher.update(row?.1.as_bytes());
                hasher.update(b"\n");
            }
            let expected = crate::output::hex(&hasher.finalize());
            if let Ok(Some(found)) = Manifest::load(out) {
                let same = found.complete
                    && found.difference(&merged).is_none()
                    && found.runs_csv_sha256.as_deref() == Some(expected.as_str())
                    && super::verified_runs_csv(out, &found).is_some();
                if same {
                    return Ok(Merged {
                        manifest: found,
                        already_complete: true,
                    });
                }
            }
            return Err(Error::BadInput(format!(
                "{} exists and is not empty; choose another --out or pass --force",
                out.display()
            )));
        }
        crate::outdir::check_replaceable(out, true, &RUN_DIR_ENTRIES)?;
    }
    // Built in the output's staging folder; the old directory (which --force allowed) is moved
    // aside only once the new one is complete (see `outdir::Staging::publish`).
    let staging = crate::outdir::Staging::open_with(lock, "merge")?;
    finish_run_dir(staging.dir(), &merged, &header, shard_rows(&paths))?;
    staging.publish()?;
    merged.complete = true;
    merged.rows = Some(merged.seed_end - merged.seed_start);
    Ok(Merged {
        manifest: merged,
        already_complete: false,
    })
}

fn open(path: &Path) -> Result<std::io::BufReader<fs::File>> {
    let f = fs::File::open(path).with_context(|| format!("reading {}", path.display()))?;
    Ok(std::io::BufReader::new(f))
}

/// The rows of the shards' tables (without their headers), in the order given, a line at a time.
fn shard_rows(paths: &[PathBuf]) -> impl Iterator<Item = Result<(u64, String)>> + '_ {
    paths.iter().flat_map(|path| {
        let lines: Box<dyn Iterator<Item = Result<(u64, String)>>> = match open(path) {
            Err(e) => Box::new(std::iter::once(Err(e))),
            Ok(r) => Box::new(r.lines().skip(1).enumerate().map(move |(n, line)| {
                let line = line.with_context(|| format!("reading {}", path.display()))?;
                let seed = line.split(',').next().and_then(|s| s.parse().ok());
                match seed {
                    Some(seed) => Ok((seed, line)),
                    None => Err(Error::BadInput(format!(
                        "{} line {}: no seed",
                        path.display(),
                        n + 2
                    ))),
                }
            })),
        };
        lines
    })
}
