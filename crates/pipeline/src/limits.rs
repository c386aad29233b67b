//! Resource limits checked before any allocation: a request whose estimated memory exceeds what
//! the machine has available is refused with the estimate (instead of an allocation abort), and
//! thread counts are bounded.

use crate::error::{Error, Result};

/// The most worker threads a command accepts.
pub const MAX_THREADS: usize = 1024;

/// Bytes per run of a sweep's bookkeeping (a resumed run's set of seeds already done; the rows
/// themselves go to chunk files and are streamed from them into the tables).
const ROW_BYTES: u64 = 48;

/// Memory of the runs table's writers at the end of a sweep: the Parquet writer's row group of
/// up to 65,536 rows (20 columns' dictionaries and encoded pages; 20 MB measured at 100,000 runs).
pub const TABLE_WRITER_BYTES: u64 = 32 << 20;

/// Estimated peak memory (bytes) of a sweep of `runs` runs of `agents` agents and `steps` steps on
/// `threads` workers, with `positions` recorded: per worker, the run's entropy series (8 B a
/// step), its positions (8 B an agent a step), the world and the behaviours' neighbour lists
/// (about 64 B per agent pair); for the sweep, the seeds already done (a resumed run) and the
/// tables' writers (one Parquet row group, [`TABLE_WRITER_BYTES`]).
///
/// ```
/// let small = pipeline::limits::sweep_bytes(1000, 20, 2000, 2, false);
/// assert!(small < 64 << 20);
/// ```
pub fn sweep_bytes(runs: u64, agents: u64, steps: u64, threads: u64, positions: bool) -> u128 {
    let per_run = 8 * steps as u128
        + if positions {
            8 * steps as u128 * agents as u128
        } else {
            0
        }
        + 64 * (agents as u128) * (agents as u128)
        + 1024 * agents as u128;
    threads.max(1) as u128 * per_run + ROW_BYTES as u128 * runs as u128 + TABLE_WRITER_BYTES as u128
}

/// Bytes of memory available now (Linux `MemAvailable`), if known.
///
/// ```
/// // /proc/meminfo gives kibibytes, so a known value is a positive multiple of 1024 bytes.
/// if let Some(bytes) = pipeline::limits::available_bytes() {
///     assert!(bytes > 0 && bytes % 1024 == 0);
/// }
/// ```
pub fn available_bytes() -> Option<u128> {
    vocab::bounded::available_memory().map(u128::from)
}

fn gib(b: u128) -> String {
    format!("{:.1} GiB", b as f64 / (1u64 << 30) as f64)
}

/// Refuses a request needing more than the available memory (`what` names it in the message).
///
/// ```
/// pipeline::limits::check_memory("a tiny sweep", 1 << 20).unwrap();
/// if pipeline::limits::available_bytes().is_some() {
///     let e = pipeline::limits::check_memory("a huge sweep", u128::MAX).unwrap_err();
///     assert!(e.is_bad_input() && e.to_string().contains("a huge sweep"));
/// }
/// ```
pub fn check_memory(what: &str, needed: u128) -> Result<()> {
    if let Some(avail) = available_bytes()
        && needed > avail
    {
        return Err(Error::BadInput(format!(
            "{what} needs about {} of memory, more than the {} this machine has available; use fewer runs, steps or agents (or shard the sweep)",
            gib(needed),
            gib(avail)
        )));
    }
    Ok(())
}

/// The worker threads of a `--threads K` flag: K in 1..=[`MAX_THREADS`], or one per core when
/// absent; 0 and larger values are bad input.
///
/// ```
/// use pipeline::limits::resolve_threads;
/// assert_eq!(resolve_threads(Some(3)).unwrap(), 3);
/// assert!(resolve_threads(None).unwrap() >= 1);
/// // 0 means one per core, as everywhere in the CLI.
/// assert_eq!(resolve_threads(Some(0)).unwrap(), resolve_threads(None).unwrap());
/// assert!(resolve_threads(Some(pipeline::limits::MAX_THREADS + 1)).unwrap_err().is_bad_input());
/// ```
pub fn resolve_threads(flag: Option<usize>) -> Result<usize> {
    match flag {
        Some(k) if k > 0 => check_threads(k).map(|()| k),
        _ => Ok(std::thread::available_parallelism().map_or(1, |n| n.get())),
    }
}

/// Refuses a thread count above [`MAX_THREADS`] (0 means all cores and is accepted).
///
/// ```
/// use pipeline::limits::{MAX_THREADS, check_threads};
/// assert!(check_threads(0).is_ok() && check_threads(MAX_THREADS).is_ok());
/// assert!(check_threads(MAX_THREADS + 1).unwrap_err().is_bad_input());
/// ```
pub fn check_threads(threads: usize) -> Result<()> {
    if threads > MAX_THREADS {
        return Err(Error::BadInput(format!(
            "--threads {threads}: expected at most {MAX_THREADS} (0 = one per core)"
        )));
    }
    Ok(())
}
