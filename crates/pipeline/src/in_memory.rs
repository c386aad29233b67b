//! The stages on in-memory data, for front ends that hold arrays rather than files (the Python
//! package): a sweep whose rows stay in memory, the runs table as typed columns, persistent
//! entropy of a batch of clouds given as one flat coordinate buffer, and the features of a
//! positions array. Each is the same code the file-based commands run, so the numbers are the
//! same bytes as `runs.csv`, `toposafe entropy` and `toposafe features`.

use crate::error::{Error, Result};
use crate::progress::{self, Progress};
use crate::runs::{CHUNK_RUNS, RunRow, simulate_one};
use navsim::positions::Positions;
use navsim::{ExperimentConfig, Semantics};
use rayon::prelude::*;
use topo::EntropyOptions;

/// One column of the runs table: the integer columns (`seed`, `steps`, `collisions`,
/// `deadlocks`) as i64, every other one as f64, in the same values `runs.csv` writes (the f32
/// behaviour parameters converted exactly).
#[derive(Debug, Clone, PartialEq)]
pub enum Column {
    /// An integer column.
    Int(Vec<i64>),
    /// A floating-point column (parameters in m or s, entropy statistics in nats).
    Float(Vec<f64>),
}

/// The runs table of `rows` as named columns in [`vocab::schema::RUNS_COLUMNS`] order.
///
/// ```
/// use pipeline::in_memory::{Column, runs_columns};
/// use pipeline::runs::simulate_one;
///
/// let mut cfg = navsim::ExperimentConfig::paper_collision();
/// cfg.steps = 10;
/// let (row, _) = simulate_one(&cfg, 7, navsim::Semantics::default(), false).unwrap();
/// let cols = runs_columns(std::slice::from_ref(&row));
/// assert_eq!(cols.len(), 19);
/// assert_eq!(cols[0], ("seed", Column::Int(vec![7])));
/// // Every cell is the number runs.csv writes in the same place.
/// let line = row.csv_line();
/// for ((name, col), text) in cols.iter().zip(line.split(',')) {
///     match col {
///         Column::Int(v) => assert_eq!(v[0], text.parse::<i64>().unwrap(), "{name}"),
///         Column::Float(v) => assert_eq!(v[0].to_bits(), text.parse::<f64>().unwrap().to_bits(), "{name}"),
///     }
/// }
/// ```
pub fn runs_columns(rows: &[RunRow]) -> Vec<(&'static str, Column)> {
    let ints = |f: fn(&RunRow) -> i64| Column::Int(rows.iter().map(f).collect());
    let floats = |f: fn(&RunRow) -> f64| Column::Float(rows.iter().map(f).collect());
    let cols = [
        ints(|r| r.outcome.seed as i64),
        floats(|r| r.outcome.params.safety_margin as f64),
        floats(|r| r.outcome.params.eta as f64),
        floats(|r| r.outcome.params.tau as f64),
        ints(|r| r.outcome.steps as i64),
        ints(|r| r.outcome.collisions.len() as i64),
        ints(|r| r.outcome.deadlocks as i64),
        floats(|r| r.stats.mean),
        floats(|r| r.stats.median),
        floats(|r| r.stats.std),
        floats(|r| r.stats.iqr),
        floats(|r| r.stats.range),
        floats(|r| r.stats.p10),
        floats(|r| r.stats.p25),
        floats(|r| r.stats.p75),
        floats(|r| r.stats.p90),
        floats(|r| r.stats.kurtosis),
        floats(|r| r.stats.skewness),
        floats(|r| r.stats.acf1),
    ];
    vocab::schema::RUNS_COLUMNS.into_iter().zip(cols).collect()
}

/// Simulates the runs of `cfg` (seeds `run_index .. run_index + runs`) on the current rayon pool
/// and returns their rows in seed order, with each run's positions when `keep_positions`. The
/// rows are those [`crate::runs::run_sweep`] writes (the same function per seed); nothing is
/// written to disk. Checks `progress` for cancellation between blocks of
/// [`CHUNK_RUNS`] runs and refuses up front a sweep that would not fit in memory.
///
/// ```
/// use pipeline::in_memory::simulate_runs;
/// let mut cfg = navsim::ExperimentConfig::paper_collision();
/// (cfg.runs, cfg.run_index, cfg.steps) = (3, 10, 20);
/// let runs = simulate_runs(&cfg, navsim::Semantics::default(), true, &pipeline::Silent).unwrap();
/// let seeds: Vec<u32> = runs.iter().map(|(r, _)| r.outcome.seed).collect();
/// assert_eq!(seeds, [10, 11, 12]);
/// assert_eq!(runs[0].1.as_ref().unwrap().steps(), 20);
/// ```
pub fn simulate_runs(
    cfg: &ExperimentConfig,
    sem: Semantics,
    keep_positions: bool,
    progress: &dyn Progress,
) -> Result<Vec<(RunRow, Option<Positions>)>> {
    let n = cfg.runs as u64;
    crate::limits::check_memory(
        &format!(
            "{n} runs of {} agents and {} steps",
            cfg.agents(),
            cfg.steps
        ),
        crate::limits::sweep_bytes(
            n,
            cfg.agents() as u64,
            cfg.steps as u64,
            if keep_positions {
                n
            } else {
                rayon::current_num_threads() as u64
            },
            keep_positions,
        ),
    )?;
    // Seeds run_index + i: the last may be u32::MAX, so no exclusive end is formed.
    let seeds = (0..cfg.runs).map(|i| cfg.run_index + i);
    per_seed("simulate", seeds, progress, |seed| {
        simulate_one(cfg, seed, sem, keep_positions)
    })
}

/// `run(seed)` for every seed, in parallel on the current rayon pool, results in seed order: a
/// unit named `stage` on `progress`, one step per seed, cancellation checked before each seed
/// (and between blocks of [`CHUNK_RUNS`] seeds); the first error in seed order is returned
/// (whatever the thread count).
///
/// ```
/// let squares = pipeline::in_memory::per_seed("square", 0..5, &pipeline::Silent, |s| Ok(s * s)).unwrap();
/// assert_eq!(squares, [0, 1, 4, 9, 16]);
/// ```
pub fn per_seed<T: Send>(
    stage: &str,
    seeds: impl IntoIterator<Item = u32>,
    progress: &dyn Progress,
    run: impl Fn(u32) -> Result<T> + Sync,
) -> Result<Vec<T>> {
    let seeds: Vec<u32> = seeds.into_iter().collect();
    progress.start(stage, seeds.len() as u64);
    let mut out = Vec::with_capacity(seeds.len());
    for block in seeds.chunks(CHUNK_RUNS) {
        progress::check(progress)?;
        let done: Vec<Result<T>> = block
            .par_iter()
            .map(|&seed| {
                // Also per seed, so a cancel waits only for the runs under way, not the block.
                progress::check(progress)?;
                let r = run(seed);
                progress.inc(1);
                r
            })
            .collect();
        for r in done {
            out.push(r?);
        }
    }
    progress.finish("ok");
    Ok(out)
}

/// Persistent entropy (nats) of `clouds` point clouds of `points` points each, given as one
/// row-major buffer of `clouds * points * 2` coordinates (cloud, then point, then x, y), in
/// parallel on the current rayon pool. A coordinate that is not finite is bad input naming the
/// cloud, the point and the axis; the lengths must agree.
///
/// ```
/// use pipeline::in_memory::entropy_batch;
/// // Two clouds of two points, 1 m and 3 m apart: each has two equal bars (the infinite one
/// // capped at the diameter), entropy ln 2 (hand calculation), rounded to 4 decimals by `paper()`.
/// let xy = [0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 3.0];
/// let pe = entropy_batch(&xy, 2, 2, &topo::EntropyOptions::paper(), &pipeline::Silent).unwrap();
/// assert_eq!(pe, [0.6931, 0.6931]);
/// let bad = [0.0, 0.0, f64::NAN, 0.0];
/// let e = entropy_batch(&bad, 1, 2, &topo::EntropyOptions::paper(), &pipeline::Silent).unwrap_err();
/// assert_eq!(e.to_string(), "cloud 0, point 1: x is NaN; expected a finite number");
/// ```
pub fn entropy_batch(
    xy: &[f64],
    clouds: usize,
    points: usize,
    opts: &EntropyOptions,
    progress: &dyn Progress,
) -> Result<Vec<f64>> {
    entropies(xy, (clouds, points), ("cloud", "point"), opts, progress)
}

/// [`entropy_batch`] with the names its messages give the two dimensions.
fn entropies(
    xy: &[f64],
    (clouds, points): (usize, usize),
    (outer, inner): (&str, &str),
    opts: &EntropyOptions,
    progress: &dyn Progress,
) -> Result<Vec<f64>> {
    if clouds == 0 || points == 0 {
        return Err(Error::BadInput(format!(
            "{clouds} {outer}s of {points} {inner}s; expected at least one {outer} of at least one {inner}"
        )));
    }
    let per_cloud = points
        .checked_mul(2)
        .filter(|&p| clouds.checked_mul(p) == Some(xy.len()))
        .ok_or_else(|| {
            Error::BadInput(format!(
                "{} coordinates for {clouds} {outer}s of {points} {inner}s; expected {clouds} x {points} x 2",
                xy.len()
            ))
        })?;
    if let Some(i) = xy.iter().position(|v| !v.is_finite()) {
        return Err(Error::BadInput(format!(
            "{outer} {}, {inner} {}: {} is {}; expected a finite number",
            i / per_cloud,
            (i / 2) % points,
            ["x", "y"][i % 2],
            xy[i]
        )));
    }
    // Clouds between cancellation checks: enough that the check costs nothing.
    const BLOCK: usize = 4096;
    progress.start("entropy", clouds as u64);
    let mut out = Vec::with_capacity(clouds);
    for block in xy.chunks(per_cloud * BLOCK) {
        progress::check(progress)?;
        let part: Vec<f64> = block
            .par_chunks(per_cloud)
            .map_init(
                || (topo::EntropyWorkspace::new(), Vec::with_capacity(points)),
                |(ws, pts), c| {
                    pts.clear();
                    pts.extend(c.chunks_exact(2).map(|p| [p[0], p[1]]));
                    ws.persistent_entropy(pts, opts)
                },
            )
            .collect();
        progress.inc(part.len() as u64);
        out.extend(part);
    }
    progress.finish("ok");
    Ok(out)
}

/// The per-step entropy series (nats) of a positions array of `steps * agents * 2` coordinates
/// (step, then agent, then x, y) and its statistics, as `toposafe features` computes them from a
/// positions file.
///
/// ```
/// use pipeline::in_memory::features_of;
/// // Two agents 1 m apart, then 2 m apart: ln 2 both steps (hand calculation, 4 decimals).
/// let xy = [0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 2.0, 0.0];
/// let (series, stats) = features_of(&xy, 2, 2, &topo::EntropyOptions::paper()).unwrap();
/// assert_eq!(series, [0.6931, 0.6931]);
/// assert_eq!((stats.steps, stats.mean, stats.std), (2, 0.6931, 0.0));
/// ```
pub fn features_of(
    xy: &[f64],
    steps: usize,
    agents: usize,
    opts: &EntropyOptions,
) -> Result<(Vec<f64>, topo::SeriesStats)> {
    let series = entropies(xy, (steps, agents), ("step", "agent"), opts, &crate::Silent)?;
    let stats = topo::series_stats(&series);
    Ok((series, stats))
}
