//! `toposafe export navground`: a `simulate` run directory as navground's data.h5 (the method
//! lives in `pipeline::export`).

use crate::progress::StageBars;
use anyhow::Result;
use std::path::PathBuf;

/// Arguments of `toposafe export`.
#[derive(clap::Args)]
pub struct Args {
    #[command(subcommand)]
    pub target: Target,
}

/// What to export to.
#[derive(clap::Subcommand)]
pub enum Target {
    /// navground 0.7's recording format (data.h5), read by `navground.sim.RecordedExperiment`:
    /// the runs are simulated again from the directory's config and checked against its runs.csv.
    Navground(NavgroundArgs),
}

/// Arguments of `toposafe export navground`.
#[derive(clap::Args)]
pub struct NavgroundArgs {
    /// A `toposafe simulate` output directory (runs.csv, config.yaml).
    #[arg(value_name = "RUN_DIR")]
    pub run_dir: PathBuf,
    /// The data.h5 to write.
    #[arg(long, value_name = "FILE")]
    pub out: PathBuf,
    /// Replace an earlier export at --out (only a file toposafe exported).
    #[arg(long)]
    pub force: bool,
    /// Worker threads (0 = one per CPU). Output does not depend on it.
    #[arg(long, default_value_t = 0)]
    pub threads: usize,
}

pub fn run(args: Args) -> Result<()> {
    match args.target {
        Target::Navground(a) => navground(a),
    }
}

/// `toposafe export navground` (also what `simulate --navground-h5` runs once complete).
pub fn navground(a: NavgroundArgs) -> Result<()> {
    let pool = super::args::thread_pool(a.threads)?;
    let bars = StageBars::new();
    let s =
        pool.install(|| pipeline::export::export_navground(&a.run_dir, &a.out, a.force, &bars))?;
    if s.already_complete {
        crate::progress::info(&format!(
            "export: {} already is the export of {} (same runs.csv and config.yaml): nothing to do",
            a.out.display(),
            a.run_dir.display()
        ));
        return Ok(());
    }
    crate::progress::info(&format!(
        "export: {} runs -> {} ({} bytes, navground data.h5)",
        s.runs,
        a.out.display(),
        s.bytes
    ));
    Ok(())
}
