//! `toposafe simulate`: runs a navground experiment (Cross / HL / 2WDiff) with navsim, computes each
//! run's persistent-entropy series on the fly and writes the runs table (`runs.csv`,
//! `runs.parquet`, one row per run sorted by seed) and optionally per-run positions.
//!
//! The output directory is a resumable run directory (see `crate::sweep`): `manifest.json` from the
//! start, finished blocks of runs as chunks, and `runs.csv` / `runs.parquet` written atomically only
//! when every run is done. A killed command leaves no `runs.csv`; rerunning it continues where it
//! stopped. `--force` on an existing directory builds the new run in `.DIR.staging` beside it and
//! swaps it in only when complete (a killed `--force` leaves DIR as it was; rerunning it resumes).
//! The directory is locked while the command runs (`.DIR.lock`: a second process is refused with
//! the holder's pid). Bad input is detected before the directory is created.

use crate::progress::RunsBar;
use anyhow::Result;
use pipeline::Semantics;
use pipeline::runs::{self, ConfigSource, Experiment, Overrides, SweepRequest};
use std::path::PathBuf;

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
    /// Also write per-run positions to DIR/positions/run_<seed>.csv (`step,agent,x,y`), .bin
    /// (compact binary, see docs/simulator.md) or .npy (numpy's format: np.load gives a float32
    /// array of shape (steps, agents, 2)).
    #[arg(long, value_enum)]
    pub record_positions: Option<PositionsFormat>,
    /// Also write the runs as navground's own recording, FILE (data.h5: poses with orientation,
    /// collisions, deadlocks; read by `navground.sim.RecordedExperiment`), once the run directory
    /// is complete: `toposafe export navground DIR --out FILE` (the runs simulated again and
    /// checked against runs.csv). With --force an earlier export at FILE is replaced.
    #[arg(long, value_name = "FILE", conflicts_with = "shard")]
    pub navground_h5: Option<PathBuf>,
    /// Output run directory: new or empty starts the run; an interrupted run of the same experiment
    /// and seeds is resumed; anything else is refused unless --force.
    #[arg(long)]
    pub out: PathBuf,
    /// Run a config with keys that change the experiment but that toposafe does not implement
    /// (obstacles, initial poses, accelerations, ...) without them; the ignored keys are recorded
    /// in manifest.json. Refused by default.
    #[arg(long)]
    pub allow_unsupported: bool,
    /// Replace an existing output directory (another run's or a complete one; only a run
    /// directory's own entries): the new run is built beside it and replaces it when complete.
    #[arg(long)]
    pub force: bool,
    /// Run only shard I of K (1-based) of the sweep's seeds, in a resumable run directory
    /// (manifest.json + chunks; rerun the same command to resume), merged by `toposafe merge`.
    #[arg(long, value_parser = pipeline::sweep::ShardSpec::parse)]
    pub shard: Option<pipeline::sweep::ShardSpec>,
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
    Npy,
}

fn load_config(args: &Args) -> Result<Experiment> {
    let source = match (&args.config, args.preset) {
        (Some(path), _) => ConfigSource::File(path.clone()),
        (None, Some(Preset::Deadlock)) => ConfigSource::Preset(runs::Preset::Deadlock),
        (None, _) => ConfigSource::Preset(runs::Preset::Collision),
    };
    let e = runs::load_experiment(
        &source,
        Overrides {
            runs: args.runs,
            run_index: args.run_index,
            steps: args.steps,
            allow_unsupported: args.allow_unsupported,
        },
    )?;
    for (path, message) in &e.warnings {
        eprintln!("warning: {}: key `{path}`: {message}", e.name);
    }
    Ok(e)
}

fn run_resumable(
    args: &Args,
    experiment: &Experiment,
    sem: Semantics,
    shard: pipeline::sweep::ShardSpec,
) -> Result<()> {
    let pool = super::args::thread_pool(args.threads)?;
    let bar = RunsBar::new();
    let req = SweepRequest {
        experiment,
        semantics: sem,
        shard,
        out: &args.out,
        force: args.force,
        positions: args.record_positions.map(|f| match f {
            PositionsFormat::Csv => runs::PositionsFormat::Csv,
            PositionsFormat::Bin => runs::PositionsFormat::Bin,
            PositionsFormat::Npy => runs::PositionsFormat::Npy,
        }),
    };
    let out = &args.out;
    let summary = pool.install(|| runs::run_sweep(&req, &bar.for_dir(out)))?;
    let m = &summary.manifest;
    if summary.already_complete {
        crate::progress::info(&format!(
            "simulate: {} already holds this complete run (same experiment, seeds and options; runs.csv verified against its manifest): nothing to do",
            args.out.display()
        ));
        return Ok(());
    }
    crate::progress::info(&format!(
        "simulate: shard {}/{} seeds {}..{} ({sem}) -> {}",
        shard.index,
        shard.count,
        m.seed_start,
        m.seed_end,
        args.out.display()
    ));
    Ok(())
}

pub fn run(args: Args) -> Result<()> {
    let experiment = load_config(&args)?;
    let sem = args
        .semantics
        .or(experiment.config.semantics)
        .unwrap_or_default();
    // Bad --out paths (a file, a path under a file, the working directory...) are refused by
    // `run_sweep` before any simulation, as is an --out another process is writing.
    let shard = args.shard.unwrap_or(pipeline::sweep::ShardSpec::WHOLE);
    if let Some(h5) = &args.navground_h5 {
        pipeline::export::refuse_foreign(h5)?;
    }
    run_resumable(&args, &experiment, sem, shard)?;
    if let Some(h5) = &args.navground_h5 {
        super::export::navground(super::export::NavgroundArgs {
            run_dir: args.out.clone(),
            out: h5.clone(),
            force: args.force,
            threads: args.threads,
        })?;
    }
    Ok(())
}
