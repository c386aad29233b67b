//! `toposafe import navground`: a navground recording (data.h5) into a toposafe runs table
//! (the method lives in `pipeline::import`).

use crate::progress::StageBars;
use anyhow::Result;
use std::path::PathBuf;

/// Arguments of `toposafe import`.
#[derive(clap::Args)]
pub struct Args {
    #[command(subcommand)]
    pub source: Source,
}

/// What to import.
#[derive(clap::Subcommand)]
pub enum Source {
    /// A navground 0.7 recording: `data.h5` of an experiment run with a `save_directory`
    /// (record_pose: true; record_world: true for the sampled parameters; record_collisions and
    /// record_deadlocks for the labels), or its experiment folder.
    Navground(NavgroundArgs),
}

/// Arguments of `toposafe import navground`.
#[derive(clap::Args)]
pub struct NavgroundArgs {
    /// data.h5, its experiment folder, or a save_directory holding one experiment.
    #[arg(value_name = "DIR|FILE")]
    pub source: PathBuf,
    /// Output folder: runs.csv, runs.parquet, import.json.
    #[arg(long, value_name = "DIR")]
    pub out: PathBuf,
    /// Replace an earlier result in --out (only toposafe's own files).
    #[arg(long)]
    pub force: bool,
    /// Worker threads (0 = one per CPU). Output does not depend on it.
    #[arg(long, default_value_t = 0)]
    pub threads: usize,
}

pub fn run(args: Args) -> Result<()> {
    match args.source {
        Source::Navground(a) => navground(a),
    }
}

fn navground(a: NavgroundArgs) -> Result<()> {
    let pool = super::args::thread_pool(a.threads)?;
    let bars = StageBars::new();
    let s =
        pool.install(|| pipeline::import::import_navground(&a.source, &a.out, a.force, &bars))?;
    let m = &s.manifest;
    if s.already_complete {
        crate::progress::info(&format!(
            "import: {} already holds this import (same data.h5, SHA-256 {}): nothing to do",
            a.out.display(),
            &m.source_sha256[..12]
        ));
        return Ok(());
    }
    for note in &m.notes {
        eprintln!("warning: {}: {note}", m.source.display());
    }
    crate::progress::info(&format!(
        "import: {} runs of {} agents ({} / {}), parameters [{}] -> {}",
        m.runs,
        m.agents,
        m.scenario.as_deref().unwrap_or("scenario unknown"),
        m.behavior.as_deref().unwrap_or("behaviour unknown"),
        m.parameters.join(", "),
        a.out.display()
    ));
    Ok(())
}
