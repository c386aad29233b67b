//! `toposafe merge`: one dataset from the shard directories of a sweep.

use std::path::PathBuf;

/// Arguments of `toposafe merge`.
#[derive(clap::Args)]
pub struct Args {
    /// Shard directories written by `toposafe simulate --shard I/K` (any order).
    #[arg(required = true)]
    pub dirs: Vec<PathBuf>,
    /// Output directory: runs.csv (byte-identical to an unsharded run's), runs.parquet, manifest.json.
    #[arg(long)]
    pub out: PathBuf,
    /// Replace an existing non-empty output directory.
    #[arg(long)]
    pub force: bool,
}

pub fn run(args: Args) -> anyhow::Result<()> {
    let done = crate::sweep::merge_dirs(&args.dirs, &args.out, args.force)?;
    let merged = &done.manifest;
    if done.already_complete {
        crate::progress::info(&format!(
            "merge: {} already holds this merge (same sweep, runs.csv verified): nothing to do",
            args.out.display()
        ));
        return Ok(());
    }
    crate::progress::info(&format!(
        "merged {} shard(s): seeds {}..{} -> {}",
        args.dirs.len(),
        merged.seed_start,
        merged.seed_end,
        args.out.display()
    ));
    Ok(())
}
