//! `toposafe simulate`: runs a navground experiment (Cross / HL / 2WDiff) with navsim, computes each
//! run's persistent-entropy series on the fly and writes the runs table (`runs.csv`,
//! `runs.parquet`, one row per run sorted by seed) and optionally per-run positions.
//!
//! The output directory is a resumable run directory (see `crate::sweep`): `manifest.json` from the
//! start, finished blocks of runs as chunks, and `runs.csv` / `runs.parquet` written atomically only
//! when every run is done. A killed command leaves no `runs.csv`; rerunning it continues where it
//! stopped. Bad input is detected before the directory is created.

use crate::exit::bad_input_msg;
use anyhow::{Context, Result};
use navsim::positions::{self, Positions};
use navsim::{ExperimentConfig, Semantics};
use rayon::prelude::*;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// Arguments of `toposafe simulate`.
#[derive(clap::Args, Debug)]
pub struct Args {
    /// Experiment in navground's YAML schema (default: the paper's collision config, sigma_max 0.1).
    #[arg(long, conflicts_with = "preset")]
    pub config: Option<PathBuf>,
    /// One of the paper's embedded configs: collision (sigma_max 0.1) or deadlock (sigma_max 0.5).
    #[arg(long, value_enum)]
    pub preset: Option<Preset>,
    /// Number of runs (overrides the config's `runs`).
    #[arg(long)]
    pub runs: Option<u32>,
    /// First run index = first seed (overrides `run_index`); run i uses seed run_index + i.
    #[arg(long)]
    pub run_index: Option<u32>,
    /// Worker threads (0 = one per CPU). Output does not depend on it.
    #[arg(long, default_value_t = 0)]
    pub threads: usize,
    /// Maximal steps per run (overrides `steps`; also sets T_max of the deadlock count).
    #[arg(long)]
    pub steps: Option<u32>,
    /// navground semantics: navground-0.2 (the paper's data; default) or navground-0.7.
    #[arg(long)]
    pub semantics: Option<Semantics>,
    /// Also write per-run positions to DIR/positions/run_<seed>.csv (`step,agent,x,y`) or .bin
    /// (compact binary, see docs/simulator.md).
    #[arg(long, value_enum)]
    pub record_positions: Option<PositionsFormat>,
    /// Output run directory: new or empty starts the run; an interrupted run of the same experiment
    /// and seeds is resumed; anything else is refused unless --force.
    #[arg(long)]
    pub out: PathBuf,
    /// Replace an existing output directory (another run's, a complete one, or any non-empty one).
    #[arg(long)]
    pub force: bool,
    /// No progress bar.
    #[arg(long)]
    pub quiet: bool,
    /// Run only shard I of K (1-based) of the sweep's seeds, in a resumable run directory
    /// (manifest.json + chunks; rerun the same command to resume), merged by `toposafe merge`.
    #[arg(long, value_parser = crate::sweep::ShardSpec::parse)]
    pub shard: Option<crate::sweep::ShardSpec>,
}

/// The paper's embedded experiments.
#[derive(clap::ValueEnum, Clone, Copy, Debug)]
pub enum Preset {
    Collision,
    Deadlock,
}

/// Per-run positions file format.
#[derive(clap::ValueEnum, Clone, Copy, Debug, PartialEq, Eq)]
pub enum PositionsFormat {
    Csv,
    Bin,
}

/// Header of `runs.csv`.
pub const RUNS_HEADER: &str = "seed,safety_margin,eta,tau,steps,collisions,deadlocks,\
mean_entropy,median_entropy,std_entropy,iqr_entropy,range_entropy,p10_entropy,p25_entropy,\
p75_entropy,p90_entropy,kurtosis_entropy,skewness_entropy,acf1_entropy";

/// One row of the runs table.
#[derive(Debug, Clone)]
pub struct RunRow {
    pub outcome: navsim::RunOutcome,
    pub stats: topo::SeriesStats,
}

impl RunRow {
    /// The CSV line (no newline). f32 parameters are written as their exact f64 value in shortest
    /// round-trip form (as the paper's dataset.csv), f64 statistics in shortest round-trip form.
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
        for v in [
            s.mean, s.median, s.std, s.iqr, s.range, s.p10, s.p25, s.p75, s.p90, s.kurtosis,
            s.skewness, s.acf1,
        ] {
            let _ = write!(l, ",{v}");
        }
        l
    }
}

/// Simulates one run and its entropy statistics; with `keep_positions` also returns its positions.
/// Entropy per step: H0 Vietoris-Rips persistent entropy of the agents' (x, y), each f32
/// coordinate converted exactly to f64, with the paper's options (capped infinite bar, rounded
/// to 4 decimals).
pub fn simulate_one(
    cfg: &ExperimentConfig,
    seed: u32,
    sem: Semantics,
    keep_positions: bool,
) -> (RunRow, Option<Positions>) {
    let n = cfg.agents();
    let opts = topo::EntropyOptions::paper();
    let mut ws = topo::EntropyWorkspace::new();
    let mut points = vec![[0.0f64; 2]; n];
    let mut series = Vec::with_capacity(cfg.steps as usize);
    let mut pos = keep_positions.then(|| Positions::new(n));
    let outcome = navsim::run_with(cfg, seed, sem, |_, w| {
        for (p, a) in points.iter_mut().zip(&w.agents) {
            *p = [a.pos[0] as f64, a.pos[1] as f64];
        }
        series.push(ws.persistent_entropy(&points, &opts));
        if let Some(pos) = pos.as_mut() {
            pos.push_step(w.agents.iter().map(|a| a.pos));
        }
    });
    let stats = topo::series_stats(&series);
    (RunRow { outcome, stats }, pos)
}

fn load_config(args: &Args) -> Result<(ExperimentConfig, String)> {
    let (text, name) = match (&args.config, args.preset) {
        (Some(path), _) => {
            let text = std::fs::read_to_string(path).map_err(|e| {
                bad_input_msg(format!("{}: cannot read config: {e}", path.display()))
            })?;
            (text, path.display().to_string())
        }
        (None, Some(Preset::Deadlock)) => (
            navsim::config::DEADLOCK_YAML.to_string(),
            "<preset deadlock>".into(),
        ),
        (None, _) => (
            navsim::config::COLLISION_YAML.to_string(),
            "<preset collision>".into(),
        ),
    };
    let (mut cfg, warnings) =
        navsim::parse(&text).map_err(|e| bad_input_msg(format!("{name}: {e}")))?;
    for w in warnings {
        eprintln!("warning: {name}: key `{}`: {}", w.path, w.message);
    }
    if let Some(r) = args.runs {
        cfg.runs = r;
    }
    if let Some(r) = args.run_index {
        cfg.run_index = r;
    }
    if let Some(s) = args.steps {
        cfg.steps = s;
    }
    if (cfg.run_index as u64) + (cfg.runs as u64) > (u32::MAX as u64) + 1 {
        return Err(bad_input_msg(format!(
            "run_index {} + runs {} exceeds the 32-bit seed range",
            cfg.run_index, cfg.runs
        )));
    }
    Ok((cfg, text))
}

fn write_positions(dir: &Path, seed: u32, fmt: PositionsFormat, p: &Positions) -> Result<()> {
    let (ext, csv) = match fmt {
        PositionsFormat::Csv => ("csv", true),
        PositionsFormat::Bin => ("bin", false),
    };
    let path = dir.join("positions").join(format!("run_{seed}.{ext}"));
    crate::output::write_atomic_with(&path, |w| {
        if csv {
            positions::write_csv(w, p)?;
        } else {
            positions::write_compact(w, p)?;
        }
        Ok(())
    })
}

/// Runs `seeds` on the pool; rows come back in the order of `seeds`.
fn run_seeds(
    pool: &rayon::ThreadPool,
    cfg: &ExperimentConfig,
    sem: Semantics,
    seeds: &[u32],
    positions_dir: &Path,
    fmt: Option<PositionsFormat>,
    bar: &indicatif::ProgressBar,
) -> Result<Vec<RunRow>> {
    pool.install(|| {
        seeds
            .par_iter()
            .map(|&seed| -> Result<RunRow> {
                let (row, pos) = simulate_one(cfg, seed, sem, fmt.is_some());
                if let (Some(fmt), Some(pos)) = (fmt, pos) {
                    write_positions(positions_dir, seed, fmt, &pos)?;
                }
                bar.inc(1);
                Ok(row)
            })
            .collect()
    })
}

fn progress_bar(quiet: bool, len: u64) -> indicatif::ProgressBar {
    let bar = if quiet {
        indicatif::ProgressBar::hidden()
    } else {
        indicatif::ProgressBar::new(len)
    };
    bar.set_style(
        indicatif::ProgressStyle::with_template(
            "{elapsed_precise} [{bar:40}] {pos}/{len} runs ({per_sec}, eta {eta})",
        )
        .expect("valid template"),
    );
    bar
}

fn thread_pool(threads: usize) -> Result<rayon::ThreadPool> {
    rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .context("building the thread pool")
}

/// Runs shard `shard` of the sweep (the whole sweep for 1/1) in a resumable run directory (see
/// `crate::sweep`); finished blocks of rows are stored as chunks, so a rerun of the same command
/// continues where it stopped.
fn run_resumable(
    args: &Args,
    cfg: &ExperimentConfig,
    yaml: &str,
    sem: Semantics,
    shard: crate::sweep::ShardSpec,
) -> Result<()> {
    use crate::sweep;
    let effective = format!("semantics: {sem}\nsteps: {}\n---\n{yaml}", cfg.steps);
    let manifest = sweep::Manifest::new(
        sweep::sha256_hex(effective.as_bytes()),
        cfg.run_index as u64,
        cfg.runs as u64,
        shard,
    );
    let mut done = sweep::open_run_dir(&args.out, &manifest, args.force)?;
    if !done.is_empty() {
        eprintln!(
            "simulate: resuming {}: {} of {} runs already done",
            args.out.display(),
            done.len(),
            manifest.seed_end - manifest.seed_start
        );
    }
    let mut used = format!(
        "# toposafe simulate: semantics {sem}, runs {}, run_index {}, steps {}\n",
        cfg.runs, cfg.run_index, cfg.steps
    );
    used.push_str(yaml);
    crate::output::write_atomic(&args.out.join("config.yaml"), used.as_bytes())?;
    let todo: Vec<u32> = manifest
        .seeds()
        .filter(|s| !done.contains_key(s))
        .map(|s| s as u32)
        .collect();
    let pool = thread_pool(args.threads)?;
    let bar = progress_bar(args.quiet, todo.len() as u64);
    const BLOCK: usize = 64;
    for block in todo.chunks(BLOCK) {
        let rows = run_seeds(
            &pool,
            cfg,
            sem,
            block,
            &args.out,
            args.record_positions,
            &bar,
        )?;
        let lines: Vec<(u64, String)> = rows
            .iter()
            .map(|r| (r.outcome.seed as u64, r.csv_line()))
            .collect();
        sweep::write_chunk(&args.out, &lines)?;
        done.extend(lines);
    }
    bar.finish_and_clear();
    sweep::finish_run_dir(&args.out, &manifest, RUNS_HEADER, &done)?;
    eprintln!(
        "simulate: shard {}/{} seeds {}..{} ({sem}) -> {}",
        shard.index,
        shard.count,
        manifest.seed_start,
        manifest.seed_end,
        args.out.display()
    );
    Ok(())
}

pub fn run(args: Args) -> Result<()> {
    let (cfg, yaml) = load_config(&args)?;
    let sem = args.semantics.or(cfg.semantics).unwrap_or_default();
    if args.out.is_file() {
        return Err(bad_input_msg(format!(
            "--out {}: is a file, expected a directory",
            args.out.display()
        )));
    }
    let shard = args.shard.unwrap_or(crate::sweep::ShardSpec::WHOLE);
    run_resumable(&args, &cfg, &yaml, sem, shard)
}
