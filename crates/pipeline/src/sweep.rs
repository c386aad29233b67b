//! Sweeps that survive clusters and crashes: shards, manifests, resumable chunks and merging.
//!
//! A sweep is `runs` consecutive seeds starting at `run_index` (navground's convention: run i uses
//! seed run_index + i). Shard I of K (1-based) takes the contiguous block
//! `[S + floor((I-1)N/K), S + floor(IN/K))`.
//!
//! An output directory holds `manifest.json` from the moment a run starts. While it runs, finished
//! blocks of rows go to `chunks/<first seed>.csv` (each written atomically), so a killed run can be
//! resumed: a rerun with the same manifest skips the seeds already in chunks. At the end `runs.csv`
//! (header + rows sorted by seed) and `runs.parquet` are written atomically, streamed from the
//! chunks (memory does not grow with the runs), the manifest is marked complete with the row count
//! and the SHA-256 of `runs.csv`, and the chunks are removed.
//!
//! A directory is written under its lock (`.<name>.lock` beside it, [`crate::outdir::Lock`]), so a
//! second process on it is refused. `--force` on an existing directory never removes it first: the
//! new run is built, with the same chunks and resume, in its staging folder (`.<name>.staging`,
//! [`crate::outdir::Staging`]), which replaces it only once complete ([`open_run_dir`]).

use crate::bail;
use crate::error::{Context, Error, Result};
use sha2::{Digest, Sha256};
use std::collections::BTreeSet;
use std::fs;
use std::io::Write;
use std::path::{Path, PathBuf};

mod chunks;
mod manifest;
mod merge;
use chunks::read_chunks;
pub use chunks::{Rows, chunk_rows, write_chunk};
pub use manifest::{MANIFEST, Manifest, ShardSpec};
pub use merge::{Merged, merge_dirs};

/// Top-level entries a run directory may hold (what `--force` may replace).
pub const RUN_DIR_ENTRIES: [&str; 6] = [
    MANIFEST,
    CHUNKS,
    "runs.csv",
    "runs.parquet",
    "config.yaml",
    "positions",
];

const CHUNKS: &str = "chunks";

/// SHA-256 of `bytes`, lower-case hex.
///
/// ```
/// use pipeline::sweep::sha256_hex;
///
/// // FIPS 180-2 test vectors.
/// assert_eq!(sha256_hex(b"abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
/// assert_eq!(sha256_hex(b""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
/// ```
pub fn sha256_hex(bytes: &[u8]) -> String {
    crate::output::hex(&Sha256::digest(bytes))
}

/// The bytes of `dir/runs.csv` when `manifest` (that directory's) is complete and records their
/// SHA-256, i.e. a finished run that can be reused as it is; `None` otherwise.
///
/// ```
/// use pipeline::sweep::{Manifest, ShardSpec, sha256_hex, verified_runs_csv};
/// let dir = tempfile::tempdir().unwrap();
/// let text = b"seed\n0\n";
/// std::fs::write(dir.path().join("runs.csv"), text).unwrap();
/// let mut m = Manifest::new("cfg".into(), 0, 1, ShardSpec::WHOLE);
/// assert!(verified_runs_csv(dir.path(), &m).is_none()); // not complete
/// m.complete = true;
/// m.runs_csv_sha256 = Some(sha256_hex(text));
/// assert_eq!(verified_runs_csv(dir.path(), &m).unwrap(), text);
/// std::fs::write(dir.path().join("runs.csv"), b"seed\n1\n").unwrap(); // edited
/// assert!(verified_runs_csv(dir.path(), &m).is_none());
/// ```
pub fn verified_runs_csv(dir: &Path, manifest: &Manifest) -> Option<Vec<u8>> {
    if !manifest.complete {
        return None;
    }
    let bytes = fs::read(dir.join("runs.csv")).ok()?;
    (manifest.runs_csv_sha256.as_deref() == Some(sha256_hex(&bytes).as_str())).then_some(bytes)
}

/// A run directory opened for writing by [`open_run_dir`], with the lock of its `--out` (see
/// [`crate::outdir::Lock`]): either `--out` itself (a new run, or an interrupted one resumed in
/// place), or, for `--force` on an existing `--out`, its staging folder, which replaces it only
/// when the run is complete ([`RunDir::finish`]); an interrupted `--force` leaves `--out` as it
/// was, and the same request resumes the staging folder.
///
/// ```
/// use pipeline::sweep::{Manifest, ShardSpec, open_run_dir, write_chunk};
///
/// let tmp = tempfile::tempdir().unwrap();
/// let out = tmp.path().join("runs");
/// let wanted = Manifest::new("c0ffee".into(), 0, 2, ShardSpec::WHOLE);
/// // A new run is written in place, under `out`'s lock.
/// let (run, done) = open_run_dir(&out, &wanted, false, &mut Vec::new()).unwrap();
/// assert!(done.is_empty());
/// assert_eq!((run.dir(), run.staged(), run.resumed_staging()), (out.as_path(), false, false));
/// assert!(tmp.path().join(".runs.lock").is_file());
/// write_chunk(run.dir(), &[(0, "0,1".into()), (1, "1,2".into())]).unwrap();
/// run.finish(&wanted, "seed,x").unwrap();
/// assert!(!tmp.path().join(".runs.lock").exists());
/// ```
#[derive(Debug)]
pub struct RunDir {
    dir: PathBuf,
    hold: Hold,
}

#[derive(Debug)]
enum Hold {
    InPlace(crate::outdir::Lock),
    Staged(crate::outdir::Staging),
}

impl RunDir {
    /// Where the run is written (chunks, positions, `config.yaml`, then the tables).
    ///
    /// ```
    /// use pipeline::sweep::{Manifest, ShardSpec, open_run_dir};
    ///
    /// let tmp = tempfile::tempdir().unwrap();
    /// let out = tmp.path().join("runs");
    /// let wanted = Manifest::new("c0ffee".into(), 0, 1, ShardSpec::WHOLE);
    /// let (run, _) = open_run_dir(&out, &wanted, false, &mut Vec::new()).unwrap();
    /// // A fresh run directory: its manifest and an empty chunks folder.
    /// assert_eq!(run.dir(), out);
    /// assert!(run.dir().join("manifest.json").is_file() && run.dir().join("chunks").is_dir());
    /// ```
    pub fn dir(&self) -> &Path {
        &self.dir
    }

    /// True when the run is built in the staging folder (`--force` on an existing `--out`).
    ///
    /// ```
    /// use pipeline::sweep::{Manifest, ShardSpec, open_run_dir, write_chunk};
    ///
    /// let tmp = tempfile::tempdir().unwrap();
    /// let out = tmp.path().join("runs");
    /// let wanted = Manifest::new("c0ffee".into(), 0, 1, ShardSpec::WHOLE);
    /// let (run, _) = open_run_dir(&out, &wanted, false, &mut Vec::new()).unwrap();
    /// write_chunk(run.dir(), &[(0, "0,1".into())]).unwrap();
    /// run.finish(&wanted, "seed,x").unwrap();
    /// // --force on the complete directory: the new run is built in `.runs.staging`.
    /// let (run, _) = open_run_dir(&out, &wanted, true, &mut Vec::new()).unwrap();
    /// assert!(run.staged());
    /// assert_eq!(run.dir(), tmp.path().join(".runs.staging"));
    /// ```
    pub fn staged(&self) -> bool {
        matches!(self.hold, Hold::Staged(_))
    }

    /// True when the staging folder was left by an interrupted `--force` of the same request.
    ///
    /// ```
    /// use pipeline::sweep::{Manifest, ShardSpec, open_run_dir, write_chunk};
    ///
    /// let tmp = tempfile::tempdir().unwrap();
    /// let out = tmp.path().join("runs");
    /// let wanted = Manifest::new("c0ffee".into(), 0, 2, ShardSpec::WHOLE);
    /// let (run, _) = open_run_dir(&out, &wanted, false, &mut Vec::new()).unwrap();
    /// write_chunk(run.dir(), &[(0, "0,1".into()), (1, "1,2".into())]).unwrap();
    /// run.finish(&wanted, "seed,x").unwrap();
    /// let (run, _) = open_run_dir(&out, &wanted, true, &mut Vec::new()).unwrap();
    /// assert!(!run.resumed_staging());
    /// write_chunk(run.dir(), &[(0, "0,3".into())]).unwrap();
    /// drop(run); // the --force run is interrupted
    /// // The same request resumes the staging folder, with the chunk it had written.
    /// let (run, done) = open_run_dir(&out, &wanted, true, &mut Vec::new()).unwrap();
    /// assert!(run.resumed_staging());
    /// assert_eq!(done.into_iter().collect::<Vec<_>>(), [0]);
    /// ```
    pub fn resumed_staging(&self) -> bool {
        matches!(&self.hold, Hold::Staged(s) if s.resumed)
    }

    /// Writes the tables from the chunks ([`chunk_rows`], [`finish_run_dir`]) and completes the
    /// manifest; a staged run then replaces `--out` as a whole. The lock is released. The chunks
    /// must hold exactly the manifest's seeds.
    ///
    /// ```
    /// use pipeline::sweep::{Manifest, ShardSpec, open_run_dir, write_chunk};
    ///
    /// let tmp = tempfile::tempdir().unwrap();
    /// let out = tmp.path().join("runs");
    /// let wanted = Manifest::new("c0ffee".into(), 0, 2, ShardSpec::WHOLE);
    /// let (run, _) = open_run_dir(&out, &wanted, false, &mut Vec::new()).unwrap();
    /// write_chunk(run.dir(), &[(1, "1,2".into())]).unwrap();
    /// write_chunk(run.dir(), &[(0, "0,1".into())]).unwrap();
    /// run.finish(&wanted, "seed,x").unwrap();
    /// let old = std::fs::read_to_string(out.join("runs.csv")).unwrap();
    /// assert_eq!(old, "seed,x\n0,1\n1,2\n");
    /// // A staged (--force) run replaces the whole directory only when it finishes.
    /// let (run, _) = open_run_dir(&out, &wanted, true, &mut Vec::new()).unwrap();
    /// assert_eq!(std::fs::read_to_string(out.join("runs.csv")).unwrap(), old);
    /// write_chunk(run.dir(), &[(0, "0,5".into()), (1, "1,6".into())]).unwrap();
    /// run.finish(&wanted, "seed,x").unwrap();
    /// assert_eq!(std::fs::read_to_string(out.join("runs.csv")).unwrap(), "seed,x\n0,5\n1,6\n");
    /// assert!(!tmp.path().join(".runs.staging").exists());
    /// ```
    pub fn finish(self, manifest: &Manifest, header: &str) -> Result<()> {
        finish_run_dir(&self.dir, manifest, header, chunk_rows(&self.dir)?)?;
        match self.hold {
            Hold::InPlace(lock) => drop(lock),
            Hold::Staged(staging) => staging.publish()?,
        }
        Ok(())
    }
}

/// ```
/// use pipeline::sweep::{Manifest, ShardSpec, open_run_dir, write_chunk};
/// let tmp = tempfile::tempdir().unwrap();
/// let out = tmp.path().join("runs");
/// let wanted = Manifest::new("c0ffee".into(), 0, 3, ShardSpec::WHOLE);
/// let (run, done) = open_run_dir(&out, &wanted, false, &mut Vec::new()).unwrap();
/// assert!(done.is_empty() && !run.staged());
/// write_chunk(run.dir(), &[(0, "0,0.5".into()), (1, "1,1.5".into())]).unwrap();
/// // A second process on the same --out is refused while this one holds it.
/// let busy = open_run_dir(&out, &wanted, false, &mut Vec::new()).unwrap_err();
/// assert!(busy.to_string().contains("in use by pid"), "{busy}");
/// drop(run); // interrupted
/// let (run, done) = open_run_dir(&out, &wanted, false, &mut Vec::new()).unwrap();
/// assert_eq!(done.iter().copied().collect::<Vec<_>>(), vec![0, 1]); // resumed
/// write_chunk(run.dir(), &[(2, "2,2.5".into())]).unwrap();
/// run.finish(&wanted, "seed,x").unwrap();
/// assert_eq!(std::fs::read_to_string(out.join("runs.csv")).unwrap(), "seed,x\n0,0.5\n1,1.5\n2,2.5\n");
/// // --force on the complete directory builds the new run beside it.
/// let (run, _) = open_run_dir(&out, &wanted, true, &mut Vec::new()).unwrap();
/// assert!(run.staged() && out.join("runs.csv").is_file());
/// ```
///
/// Opens `out` for a run described by `wanted`, holding `out`'s lock (a second process is
/// refused, "in use by pid N"). Without `force`: creates it with an incomplete manifest, or
/// resumes an incomplete run of the same sweep in place; refuses a directory of a different run,
/// a complete one, and a non-empty directory without a manifest. With `force` on a non-empty
/// `out` (only a run directory's own entries; a foreign file is refused, naming it): the run is
/// built in `out`'s staging folder, resumed there when an interrupted `--force` of the same
/// request left it, and `out` is untouched until [`RunDir::finish`]. Returns the seeds already
/// done (their rows are in the directory's chunks).
///
/// A chunk whose checksum (written after its data) is missing or does not match is dropped and its
/// runs are done again; its path is added to `redo`.
pub fn open_run_dir(
    out: &Path,
    wanted: &Manifest,
    force: bool,
    redo: &mut Vec<String>,
) -> Result<(RunDir, BTreeSet<u64>)> {
    crate::outdir::check_out_path(out)?;
    let lock = crate::outdir::Lock::acquire(out)?;
    let non_empty = is_non_empty(out)?;
    if force && (non_empty || crate::outdir::staging_path(out).exists()) {
        // --force replaces only a run directory's own entries, never a user's file.
        crate::outdir::check_replaceable(out, true, &RUN_DIR_ENTRIES)?;
        let request = format!(
            "toposafe simulate --force\n{}",
            serde_json::to_string(wanted)?
        );
        let staging = crate::outdir::Staging::open_with(lock, &request)?;
        let dir = staging.dir().to_path_buf();
        let rows = if staging.resumed {
            resume_staged(&dir, wanted, redo)?
        } else {
            create_run_dir(&dir, wanted)?
        };
        let hold = Hold::Staged(staging);
        return Ok((RunDir { dir, hold }, rows));
    }
    let rows = match Manifest::load(out)? {
        Some(found) => {
            if let Some(diff) = found.difference(wanted) {
                return Err(Error::BadInput(format!(
                    "{} holds a different run ({diff}); choose another --out or pass --force",
                    out.display()
                )));
            }
            if found.complete {
                return Err(Error::BadInput(format!(
                    "{} already holds this complete run; pass --force to redo it",
                    out.display()
                )));
            }
            read_chunks(out, &wanted.seeds(), redo)?
        }
        None if non_empty => {
            return Err(Error::BadInput(format!(
                "{} exists and is not a toposafe run directory; choose another --out or pass --force",
                out.display()
            )));
        }
        None => create_run_dir(out, wanted)?,
    };
    let dir = out.to_path_buf();
    Ok((
        RunDir {
            dir,
            hold: Hold::InPlace(lock),
        },
        rows,
    ))
}

fn is_non_empty(dir: &Path) -> Result<bool> {
    match fs::read_dir(dir) {
        Ok(mut d) => Ok(d.next().is_some()),
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => Ok(false),
        Err(e) => Err(e).with_context(|| format!("reading {}", dir.display())),
    }
}

fn create_run_dir(dir: &Path, wanted: &Manifest) -> Result<BTreeSet<u64>> {
    let chunks = dir.join(CHUNKS);
    fs::create_dir_all(&chunks).with_context(|| format!("creating {}", chunks.display()))?;
    wanted.save(dir)?;
    Ok(BTreeSet::new())
}

/// The seeds done in a staging folder left by an interrupted `--force` of the same request: its
/// chunks, or, when it was interrupted after completing but before replacing `--out`, its intact
/// `runs.csv` (stored back as one chunk, the form [`RunDir::finish`] reads). Anything else found
/// there is started afresh.
fn resume_staged(dir: &Path, wanted: &Manifest, redo: &mut Vec<String>) -> Result<BTreeSet<u64>> {
    let found = Manifest::load(dir).ok().flatten();
    let Some(found) = found.filter(|f| f.difference(wanted).is_none()) else {
        return create_run_dir(dir, wanted);
    };
    if !found.complete {
        return read_chunks(dir, &wanted.seeds(), redo);
    }
    let Some(text) = verified_runs_csv(dir, &found).and_then(|b| String::from_utf8(b).ok()) else {
        return create_run_dir(dir, wanted);
    };
    let mut rows = Vec::new();
    for line in text.lines().skip(1) {
        let seed = line.split(',').next().and_then(|s| s.parse().ok());
        match seed {
            Some(seed) if wanted.seeds().contains(&seed) => rows.push((seed, line.to_owned())),
            _ => return create_run_dir(dir, wanted),
        };
    }
    write_chunk(dir, &rows)?;
    Ok(rows.into_iter().map(|(seed, _)| seed).collect())
}

/// Writes the final `runs.csv` + `runs.parquet` from `rows` (in seed order, exactly the
/// manifest's seeds), streamed: one row at a time to the CSV (hashed as it is written) and in
/// batches of [`crate::runs_parquet::BATCH_ROWS`] to the Parquet file, each atomically. Then
/// completes the manifest and drops the chunks.
///
/// ```
/// use pipeline::sweep::{Manifest, ShardSpec, finish_run_dir};
/// let dir = tempfile::tempdir().unwrap();
/// let m = Manifest::new("c0ffee".into(), 5, 2, ShardSpec::WHOLE);
/// let rows = vec![Ok((5, "5,0.5".to_string())), Ok((6, "6,1.5".to_string()))];
/// finish_run_dir(dir.path(), &m, "seed,x", rows).unwrap();
/// let done = Manifest::load(dir.path()).unwrap().unwrap();
/// assert!(done.complete && done.rows == Some(2));
/// assert_eq!(std::fs::read_to_string(dir.path().join("runs.csv")).unwrap(), "seed,x\n5,0.5\n6,1.5\n");
/// assert!(dir.path().join("runs.parquet").is_file());
/// ```
pub fn finish_run_dir(
    dir: &Path,
    manifest: &Manifest,
    header: &str,
    rows: impl IntoIterator<Item = Result<(u64, String)>>,
) -> Result<()> {
    let expected = manifest.seed_end - manifest.seed_start;
    let mut hasher = Sha256::new();
    crate::output::write_atomic_with(&dir.join("runs.parquet"), |pq| {
        let mut parquet = crate::runs_parquet::RunsParquetWriter::new(header, pq)?;
        crate::output::write_atomic_with(&dir.join("runs.csv"), |w| {
            let mut put = |bytes: &[u8]| -> Result<()> {
                hasher.update(bytes);
                w.write_all(bytes)?;
                Ok(())
            };
            put(header.as_bytes())?;
            put(b"\n")?;
            let mut next = manifest.seed_start;
            for row in rows {
                let (seed, line) = row?;
                if seed != next || seed >= manifest.seed_end {
                    bail!("internal: row of seed {seed} where seed {next} was expected");
                }
                next += 1;
                put(line.as_bytes())?;
                put(b"\n")?;
                parquet.push(&line)?;
            }
            if next != manifest.seed_end {
                bail!(
                    "internal: {} rows for {expected} seeds",
                    next - manifest.seed_start
                );
            }
            Ok(())
        })?;
        parquet.finish()
    })?;
    let mut done = manifest.clone();
    done.complete = true;
    done.rows = Some(expected);
    done.runs_csv_sha256 = Some(crate::output::hex(&hasher.finalize()));
    done.save(dir)?;
    let _ = fs::remove_dir_all(dir.join(CHUNKS));
    Ok(())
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

    /// Killed after the staged run was complete but before it replaced `--out`: the rerun takes
    /// its verified runs.csv instead of simulating again, and publishes it.
    #[test]
    fn a_complete_staging_folder_is_published_by_the_rerun() {
        let tmp = tempfile::tempdir().unwrap();
        let out = tmp.path().join("runs");
        let wanted = Manifest::new("c0ffee".into(), 0, 2, ShardSpec::WHOLE);
        let rows: Vec<(u64, String)> = vec![(0, "0,0.5".into()), (1, "1,1.5".into())];
        let (run, _) = open_run_dir(&out, &wanted, false, &mut Vec::new()).unwrap();
        write_chunk(run.dir(), &rows).unwrap();
        run.finish(&wanted, "seed,x").unwrap();
        let before = fs::read(out.join("runs.csv")).unwrap();
        let (run, done) = open_run_dir(&out, &wanted, true, &mut Vec::new()).unwrap();
        assert!(run.staged() && done.is_empty());
        finish_run_dir(run.dir(), &wanted, "seed,x", rows.iter().cloned().map(Ok)).unwrap();
        drop(run); // killed before publishing
        assert_eq!(fs::read(out.join("runs.csv")).unwrap(), before);
        let (run, done) = open_run_dir(&out, &wanted, true, &mut Vec::new()).unwrap();
        assert!(run.resumed_staging());
        assert_eq!(done.into_iter().collect::<Vec<_>>(), [0, 1]);
        run.finish(&wanted, "seed,x").unwrap();
        assert_eq!(fs::read(out.join("runs.csv")).unwrap(), before);
        assert!(!crate::outdir::staging_path(&out).exists());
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
