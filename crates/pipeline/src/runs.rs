//! Simulated runs: one navground experiment run -> one row of the runs table (the schema is
//! [`vocab::schema`]), the experiment config from a file or a preset, per-run positions files, and
//! whole sweeps in a resumable run directory (see [`crate::sweep`]).

use crate::error::{Error, Result};
use crate::progress::{self, Progress};
use crate::sweep::{self, ShardSpec};
use navsim::positions::{self, Positions};
use navsim::{ExperimentConfig, Semantics};
use rayon::prelude::*;
use std::fmt::Write as _;
use std::path::Path;

pub use vocab::schema::RUNS_HEADER;

pub(crate) mod dir;
mod experiment;
pub use experiment::{ConfigSource, Experiment, Overrides, Preset, load_experiment};

/// One run's row: its outcome (seed, sampled parameters, steps, collision records, deadlocks) and
/// the statistics of its per-step entropy series.
///
/// ```
/// use navsim::{RunOutcome, SampledParams};
/// use pipeline::runs::RunRow;
///
/// let row = RunRow {
///     outcome: RunOutcome {
///         seed: 0,
///         params: SampledParams { safety_margin: 0.1, eta: 0.5, tau: 0.25 },
///         steps: 2000,
///         collisions: Vec::new(),
///         stuck_since: vec![-1.0; 20],
///         deadlocks: 0,
///     },
///     // Entropies 1 and 3 nats: mean 2, std 1, kurtosis 1 / 1 - 3 = -2, acf1 = -1 / 2.
///     stats: topo::series_stats(&[1.0, 3.0]),
/// };
/// let line = row.csv_line();
/// // 0.1f32 is written as its exact value, 0.10000000149011612.
/// assert!(line.starts_with("0,0.10000000149011612,0.5,0.25,2000,0,0,2,2,1,1,2,"), "{line}");
/// assert!(line.ends_with(",-2,0,-0.5"), "{line}");
/// ```
#[derive(Debug, Clone)]
pub struct RunRow {
    /// What the simulation produced.
    pub outcome: navsim::RunOutcome,
    /// Statistics of the per-step persistent entropy (nats).
    pub stats: topo::SeriesStats,
}

impl RunRow {
    /// The CSV line (no newline), in [`vocab::schema::RUNS_COLUMNS`] order. f32 parameters are
    /// written as their exact f64 value in shortest round-trip form (as the paper's dataset.csv),
    /// f64 statistics in shortest round-trip form.
    ///
    /// ```
    /// use pipeline::runs::{RUNS_HEADER, simulate_one};
    ///
    /// let mut cfg = navsim::ExperimentConfig::paper_collision();
    /// cfg.steps = 10;
    /// let (row, _) = simulate_one(&cfg, 4, navsim::Semantics::default(), false).unwrap();
    /// let line = row.csv_line();
    /// let fields: Vec<&str> = line.split(',').collect();
    /// assert_eq!(fields.len(), RUNS_HEADER.split(',').count());
    /// assert_eq!(fields[0], "4");
    /// // The parameters read back as the very f32 values the run drew.
    /// assert_eq!(fields[1].parse::<f32>().unwrap(), row.outcome.params.safety_margin);
    /// ```
    pub fn csv_line(&self) -> String {
        let o = &self.outcome;
        let s = &self.stats;
        let mut l = String::with_capacity(256);
        let _ = write!(
            l,
            "{},{},{},{},{},{},{}",
            o.seed,
            o.params.safety_margin as f64,
            o.params.eta as f64,
            o.params.tau as f64,
            o.steps,
            o.collisions.len(),
            o.deadlocks
        );
        for v in s.values() {
            let _ = write!(l, ",{v}");
        }
        l
    }
}

/// Simulates one run and its entropy statistics; with `keep_positions` also returns its positions.
/// Entropy per step: H0 Vietoris-Rips persistent entropy of the agents' (x, y), each f32
/// coordinate converted exactly to f64, with the paper's options (capped infinite bar, rounded
/// to 4 decimals). A position that overflows f32 (config values too large together) is bad input
/// naming the run, step and agent.
///
/// ```
/// let mut cfg = navsim::ExperimentConfig::paper_collision();
/// cfg.steps = 20;
/// let (row, _) = pipeline::runs::simulate_one(&cfg, 0, navsim::Semantics::default(), false).unwrap();
/// assert_eq!(row.outcome.seed, 0);
/// assert!(row.csv_line().starts_with("0,"));
/// ```
pub fn simulate_one(
    cfg: &ExperimentConfig,
    seed: u32,
    sem: Semantics,
    keep_positions: bool,
) -> Result<(RunRow, Option<Positions>)> {
    let (outcome, series, pos) = simulate_series(cfg, seed, sem, keep_positions)?;
    let stats = topo::series_stats(&series);
    Ok((RunRow { outcome, stats }, pos))
}

/// [`simulate_one`] before the statistics: the run's outcome, its per-step entropy series (nats,
/// one value per recorded step, the paper's options) and, with `keep_positions`, its positions.
///
/// ```
/// let mut cfg = navsim::ExperimentConfig::paper_collision();
/// cfg.steps = 20;
/// let (outcome, series, _) = pipeline::runs::simulate_series(&cfg, 0, navsim::Semantics::default(), false).unwrap();
/// assert_eq!((outcome.steps as usize, series.len()), (20, 20));
/// ```
pub fn simulate_series(
    cfg: &ExperimentConfig,
    seed: u32,
    sem: Semantics,
    keep_positions: bool,
) -> Result<(navsim::RunOutcome, Vec<f64>, Option<Positions>)> {
    simulate_observed(cfg, seed, sem, keep_positions, |_| {})
}

/// [`simulate_series`] that also hands `observe` the world after every update (recorded step
/// 0 = after the first update), e.g. to record the full poses.
pub(crate) fn simulate_observed(
    cfg: &ExperimentConfig,
    seed: u32,
    sem: Semantics,
    keep_positions: bool,
    mut observe: impl FnMut(&navsim::World),
) -> Result<(navsim::RunOutcome, Vec<f64>, Option<Positions>)> {
    let n = cfg.agents();
    let opts = topo::EntropyOptions::paper();
    let mut ws = topo::EntropyWorkspace::new();
    let mut points = vec![[0.0f64; 2]; n];
    let mut series = Vec::with_capacity(cfg.steps as usize);
    let mut pos = keep_positions.then(|| Positions::new(n));
    // (step, agent) of the first position that overflowed f32: values that each pass the
    // config's checks can still overflow together (a huge radius times 20 agents).
    let mut overflow: Option<(usize, usize)> = None;
    let outcome = navsim::run_with(cfg, seed, sem, |_, w| {
        for (i, (p, a)) in points.iter_mut().zip(&w.agents).enumerate() {
            *p = [a.pos[0] as f64, a.pos[1] as f64];
            if overflow.is_none() && !(p[0].is_finite() && p[1].is_finite()) {
                overflow = Some((series.len(), i));
            }
        }
        series.push(ws.persistent_entropy(&points, &opts));
        if let Some(pos) = pos.as_mut() {
            pos.push_step(w.agents.iter().map(|a| a.pos));
        }
        observe(w);
    });
    if let Some((step, agent)) = overflow {
        return Err(Error::BadInput(format!(
            "run {seed}: step {step}: agent {agent}'s position is not a finite 32-bit number; the config's sizes, speeds or time step are too large together (scale them down)"
        )));
    }
    Ok((outcome, series, pos))
}

/// Per-run positions file format.
///
/// ```
/// use pipeline::runs::{PositionsFormat, simulate_one, write_positions};
///
/// let mut cfg = navsim::ExperimentConfig::paper_collision();
/// cfg.steps = 5;
/// let (_, pos) = simulate_one(&cfg, 3, navsim::Semantics::default(), true).unwrap();
/// let dir = tempfile::tempdir().unwrap();
/// write_positions(dir.path(), 3, PositionsFormat::Bin, &pos.unwrap()).unwrap();
/// let bytes = std::fs::read(dir.path().join("positions/run_3.bin")).unwrap();
/// // 16 header bytes, then 5 steps x 20 agents x (x, y) as f32: 16 + 5 * 20 * 8 = 816 bytes.
/// assert_eq!((&bytes[..8], bytes.len()), (&b"NAVPOS1\0"[..], 816));
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PositionsFormat {
    /// `step,agent,x,y` CSV.
    Csv,
    /// The compact binary (`NAVPOS1\0` magic, see docs/simulator.md).
    Bin,
    /// numpy's `.npy`: float32 (steps, agents, 2), for `np.load`.
    Npy,
}

impl PositionsFormat {
    /// The file extension (and the manifest's name of the format).
    pub fn ext(self) -> &'static str {
        match self {
            PositionsFormat::Csv => "csv",
            PositionsFormat::Bin => "bin",
            PositionsFormat::Npy => "npy",
        }
    }
}

/// Writes `p` to `dir/positions/run_<seed>.csv|bin|npy`, atomically.
///
/// ```
/// use pipeline::runs::{PositionsFormat, simulate_one, write_positions};
/// let mut cfg = navsim::ExperimentConfig::paper_collision();
/// cfg.steps = 5;
/// let (_, pos) = simulate_one(&cfg, 3, navsim::Semantics::default(), true).unwrap();
/// let dir = tempfile::tempdir().unwrap();
/// write_positions(dir.path(), 3, PositionsFormat::Csv, &pos.unwrap()).unwrap();
/// let text = std::fs::read_to_string(dir.path().join("positions/run_3.csv")).unwrap();
/// assert!(text.starts_with("step,agent,x,y"));
/// ```
pub fn write_positions(dir: &Path, seed: u32, fmt: PositionsFormat, p: &Positions) -> Result<()> {
    let path = dir
        .join("positions")
        .join(format!("run_{seed}.{}", fmt.ext()));
    crate::output::write_atomic_with(&path, |w| {
        match fmt {
            PositionsFormat::Csv => positions::write_csv(w, p)?,
            PositionsFormat::Bin => positions::write_compact(w, p)?,
            PositionsFormat::Npy => positions::write_npy(w, p)?,
        }
        Ok(())
    })
}

/// `format` of a run's events file.
pub const EVENTS_FORMAT: &str = "toposafe-run-events";

/// Writes a run's events next to its positions, `dir/positions/run_<seed>.events.json`
/// (atomically): what the monitor needs to label a recorded run, in navground's own terms
/// (`collisions`: one `[step, i, j]` per overlapping pair per step, step = world updates done;
/// `stuck_since`: per agent, s, -1 = not stuck; as navground's `run.collisions` /
/// `run.deadlocks`), with the sampled parameters (σ m, η s, τ s), the time step (s) and the
/// maximal steps (T_max / time step).
///
/// ```
/// use pipeline::runs::{simulate_one, write_events};
/// let mut cfg = navsim::ExperimentConfig::paper_collision();
/// cfg.steps = 5;
/// let (row, _) = simulate_one(&cfg, 3, navsim::Semantics::default(), false).unwrap();
/// let dir = tempfile::tempdir().unwrap();
/// write_events(dir.path(), &row.outcome, &cfg).unwrap();
/// let text = std::fs::read_to_string(dir.path().join("positions/run_3.events.json")).unwrap();
/// let v: serde_json::Value = serde_json::from_str(&text).unwrap();
/// assert_eq!((v["seed"].as_u64(), v["max_steps"].as_u64()), (Some(3), Some(5)));
/// assert_eq!(v["stuck_since"].as_array().unwrap().len(), 20);
/// ```
pub fn write_events(dir: &Path, o: &navsim::RunOutcome, cfg: &ExperimentConfig) -> Result<()> {
    let p = &o.params;
    let events = RunEvents {
        collisions: o
            .collisions
            .iter()
            .map(|c| [c.step, c.i as u32, c.j as u32])
            .collect(),
        format: EVENTS_FORMAT.into(),
        max_steps: cfg.steps,
        params: [p.safety_margin as f64, p.eta as f64, p.tau as f64],
        seed: o.seed,
        steps: o.steps,
        stuck_since: o.stuck_since.iter().map(|&t| t as f64).collect(),
        time_step: cfg.time_step as f64,
        version: 1,
    };
    let path = dir
        .join("positions")
        .join(format!("run_{}.events.json", o.seed));
    let mut text = serde_json::to_string(&events)?;
    text.push('\n');
    crate::output::write_atomic(&path, text.as_bytes())
}

/// The content of a run's events file, written by [`write_events`] and read back by the
/// monitor's recorded-run reader (one definition of the format). Fields are declared in
/// alphabetical order: the key order of the file.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct RunEvents {
    /// navground's collision records `[step, i, j]` (step = world updates done, i < j).
    pub collisions: Vec<[u32; 3]>,
    /// [`EVENTS_FORMAT`].
    pub format: String,
    /// Maximal steps (T_max / time step).
    pub max_steps: u32,
    /// The sampled σ (m), η (s), τ (s).
    pub params: [f64; 3],
    /// The run's seed.
    pub seed: u32,
    /// Recorded steps.
    pub steps: u32,
    /// Per agent, the time (s) since which it is stuck, -1 when not stuck.
    pub stuck_since: Vec<f64>,
    /// Seconds per step.
    pub time_step: f64,
    /// 1.
    pub version: u32,
}

/// A sweep to run into a resumable run directory.
///
/// ```
/// use pipeline::runs::*;
/// use pipeline::sweep::ShardSpec;
///
/// let dir = tempfile::tempdir().unwrap();
/// let out = dir.path().join("shard2");
/// let over = Overrides { runs: Some(3), steps: Some(10), ..Default::default() };
/// let experiment = load_experiment(&ConfigSource::Preset(Preset::Collision), over).unwrap();
/// // Shard 2 of 2 of seeds 0..3 is [floor(3 / 2), 3) = seeds 1 and 2.
/// let req = SweepRequest {
///     experiment: &experiment,
///     semantics: navsim::Semantics::default(),
///     shard: ShardSpec { index: 2, count: 2 },
///     out: &out,
///     force: false,
///     positions: None,
/// };
/// run_sweep(&req, &pipeline::Silent).unwrap();
/// let table = std::fs::read_to_string(out.join("runs.csv")).unwrap();
/// let seeds: Vec<&str> = table.lines().skip(1).map(|l| l.split(',').next().unwrap()).collect();
/// assert_eq!(seeds, ["1", "2"]);
/// ```
#[derive(Clone, Debug)]
pub struct SweepRequest<'a> {
    /// The experiment (its `runs`, `run_index`, `steps` define the sweep).
    pub experiment: &'a Experiment,
    /// Simulator semantics.
    pub semantics: Semantics,
    /// This directory's shard of the sweep (1/1 for all of it).
    pub shard: ShardSpec,
    /// The run directory.
    pub out: &'a Path,
    /// Replace an existing run directory (of another run, or complete): the new run is built in
    /// its staging folder and replaces it only once complete (see [`sweep::open_run_dir`]).
    pub force: bool,
    /// Also write per-run positions.
    pub positions: Option<PositionsFormat>,
}

/// What [`run_sweep`] did.
///
/// ```
/// use pipeline::Progress;
/// use pipeline::runs::*;
/// use std::sync::atomic::{AtomicU64, Ordering};
///
/// // A hook that asks to stop once CHUNK_RUNS runs are done (like a Ctrl-C).
/// struct StopAfter(AtomicU64);
/// impl Progress for StopAfter {
///     fn start(&self, _: &str, _: u64) {}
///     fn inc(&self, n: u64) {
///         self.0.fetch_add(n, Ordering::Relaxed);
///     }
///     fn finish(&self, _: &str) {}
///     fn cancelled(&self) -> bool {
///         self.0.load(Ordering::Relaxed) >= CHUNK_RUNS as u64
///     }
/// }
/// let dir = tempfile::tempdir().unwrap();
/// let out = dir.path().join("runs");
/// let over = Overrides { runs: Some(CHUNK_RUNS as u32 + 1), steps: Some(2), ..Default::default() };
/// let experiment = load_experiment(&ConfigSource::Preset(Preset::Collision), over).unwrap();
/// let req = SweepRequest {
///     experiment: &experiment,
///     semantics: navsim::Semantics::default(),
///     shard: pipeline::sweep::ShardSpec::WHOLE,
///     out: &out,
///     force: false,
///     positions: None,
/// };
/// // Stopped after the first chunk of 64 runs; the rerun resumes those 64 and does the 65th.
/// let stopped = run_sweep(&req, &StopAfter(AtomicU64::new(0)));
/// assert!(matches!(stopped, Err(pipeline::Error::Cancelled)));
/// let summary = run_sweep(&req, &pipeline::Silent).unwrap();
/// assert_eq!(summary.resumed, CHUNK_RUNS);
/// assert_eq!(summary.manifest.seeds(), 0..65);
/// let on_disk = pipeline::sweep::Manifest::load(&out).unwrap().unwrap();
/// assert!(on_disk.complete && on_disk.rows == Some(65));
/// ```
#[derive(Clone, Debug)]
pub struct SweepSummary {
    /// The directory's manifest (as requested; `manifest.json` on disk is now complete).
    pub manifest: sweep::Manifest,
    /// Runs found already done (resumed) when it started.
    pub resumed: usize,
    /// The directory already held this complete run (verified): nothing was done.
    pub already_complete: bool,
}

/// Finished runs are stored in chunks of this many runs; a resumed sweep redoes at most one.
pub const CHUNK_RUNS: usize = 64;

/// ```
/// use pipeline::runs::*;
/// let dir = tempfile::tempdir().unwrap();
/// let out = dir.path().join("runs");
/// let over = Overrides { runs: Some(2), steps: Some(20), ..Default::default() };
/// let experiment = load_experiment(&ConfigSource::Preset(Preset::Collision), over).unwrap();
/// let req = SweepRequest {
///     experiment: &experiment,
///     semantics: navsim::Semantics::default(),
///     shard: pipeline::sweep::ShardSpec::WHOLE,
///     out: &out,
///     force: false,
///     positions: None,
/// };
/// run_sweep(&req, &pipeline::Silent).unwrap();
/// let table = std::fs::read_to_string(out.join("runs.csv")).unwrap();
/// assert_eq!(table.lines().count(), 3); // header + seeds 0 and 1
/// ```
///
/// Runs a sweep (or one shard of it) in a resumable run directory on the current rayon pool:
/// `manifest.json` from the start, finished blocks of [`CHUNK_RUNS`] runs in `chunks/`, then
/// `runs.csv` and `runs.parquet` written atomically. Rerunning an interrupted request continues
/// where it stopped. With `force` on an existing directory the run is built beside it and swaps
/// in only when complete. The directory is locked for the whole sweep (a second process on it is
/// refused). Results do not depend on the thread count.
pub fn run_sweep(req: &SweepRequest, progress: &dyn Progress) -> Result<SweepSummary> {
    let cfg = &req.experiment.config;
    let sem = req.semantics;
    let seeds = req.shard.seeds(cfg.run_index as u64, cfg.runs as u64);
    crate::limits::check_memory(
        &format!(
            "{} runs of {} agents and {} steps",
            seeds.end - seeds.start,
            cfg.agents(),
            cfg.steps
        ),
        crate::limits::sweep_bytes(
            seeds.end - seeds.start,
            cfg.agents() as u64,
            cfg.steps as u64,
            rayon::current_num_threads() as u64,
            req.positions.is_some(),
        ),
    )?;
    let effective = format!(
        "semantics: {sem}\nsteps: {}\n---\n{}",
        cfg.steps, req.experiment.yaml
    );
    let positions = match req.positions {
        None => "none",
        Some(f) => f.ext(),
    };
    let manifest = sweep::Manifest::new(
        sweep::sha256_hex(effective.as_bytes()),
        cfg.run_index as u64,
        cfg.runs as u64,
        req.shard,
    )
    .with_outputs(format!(
        "semantics {sem}, steps {}, positions {positions}",
        cfg.steps
    ))
    .with_ignored_unsupported(req.experiment.unsupported.clone());
    if let Some(summary) = (!req.force)
        .then(|| already_complete(req, &manifest))
        .transpose()?
        .flatten()
    {
        return Ok(summary);
    }
    let mut redo = Vec::new();
    let fresh = !req.out.exists();
    let (run, done) = sweep::open_run_dir(req.out, &manifest, req.force, &mut redo)?;
    let dir = run.dir();
    if run.resumed_staging() {
        progress.note(&format!(
            "{}: resuming the interrupted --force run; {} is replaced once it is complete",
            dir.display(),
            req.out.display()
        ));
    }
    for chunk in &redo {
        progress.note(&format!(
            "{chunk}: its checksum does not match (an interrupted write or an edit); its runs are simulated again"
        ));
    }
    let resumed = done.len();
    if resumed > 0 {
        progress.resumed(resumed as u64, manifest.seed_end - manifest.seed_start);
    }
    let mut used = format!(
        "# toposafe simulate: semantics {sem}, runs {}, run_index {}, steps {}\n",
        cfg.runs, cfg.run_index, cfg.steps
    );
    used.push_str(&req.experiment.yaml);
    crate::output::write_atomic(&dir.join("config.yaml"), used.as_bytes())?;
    let todo: Vec<u32> = manifest
        .seeds()
        .filter(|s| !done.contains(s))
        .map(|s| s as u32)
        .collect();
    progress.start("simulate", todo.len() as u64);
    let simulated = (|| -> Result<()> {
        for block in todo.chunks(CHUNK_RUNS) {
            progress::check(progress)?;
            // Collected in seed order first, so that the error reported is the lowest seed's
            // whatever the thread count.
            let rows: Vec<Result<RunRow>> = block
                .par_iter()
                .map(|&seed| -> Result<RunRow> {
                    let (row, pos) = simulate_one(cfg, seed, sem, req.positions.is_some())?;
                    if let (Some(fmt), Some(pos)) = (req.positions, pos) {
                        write_positions(dir, seed, fmt, &pos)?;
                        write_events(dir, &row.outcome, cfg)?;
                    }
                    progress.inc(1);
                    Ok(row)
                })
                .collect();
            let rows: Vec<RunRow> = rows.into_iter().collect::<Result<_>>()?;
            let lines: Vec<(u64, String)> = rows
                .iter()
                .map(|r| (r.outcome.seed as u64, r.csv_line()))
                .collect();
            sweep::write_chunk(dir, &lines)?;
        }
        Ok(())
    })();
    if let Err(Error::BadInput(msg)) = simulated {
        // A config that cannot be simulated leaves no half-written output: a folder this call
        // created holds only what it wrote, so it goes (an interrupted run's folder stays).
        if fresh && !run.staged() {
            drop(run);
            let _ = std::fs::remove_dir_all(req.out);
        }
        return Err(Error::BadInput(msg));
    }
    simulated?;
    progress.finish("ok");
    run.finish(&manifest, RUNS_HEADER)?;
    Ok(SweepSummary {
        manifest,
        resumed,
        already_complete: false,
    })
}

/// The rerun of a finished request: `out` holds the complete run of the same experiment, seeds
/// and options, its runs.csv matches the manifest's checksum and every positions / events file
/// asked for is there -> the summary of a no-op. A complete run that fails those checks is bad
/// input naming what is wrong (`--force` redoes it); anything else is left to `open_run_dir`.
fn already_complete(req: &SweepRequest, wanted: &sweep::Manifest) -> Result<Option<SweepSummary>> {
    let Ok(Some(found)) = sweep::Manifest::load(req.out) else {
        return Ok(None);
    };
    if !found.complete || found.difference(wanted).is_some() {
        return Ok(None);
    }
    let out = req.out.display();
    if sweep::verified_runs_csv(req.out, &found).is_none() {
        return Err(Error::BadInput(format!(
            "{out}: runs.csv does not match the checksum in its manifest.json (edited or truncated); pass --force to redo the run"
        )));
    }
    if let Some(fmt) = req.positions {
        let ext = fmt.ext();
        for seed in found.seeds() {
            for name in [
                format!("run_{seed}.{ext}"),
                format!("run_{seed}.events.json"),
            ] {
                let path = req.out.join("positions").join(&name);
                if !path.is_file() {
                    return Err(Error::BadInput(format!(
                        "{}: missing from the complete run; pass --force to redo the run",
                        path.display()
                    )));
                }
            }
        }
    }
    let resumed = (found.seed_end - found.seed_start) as usize;
    Ok(Some(SweepSummary {
        manifest: found,
        resumed,
        already_complete: true,
    }))
}
