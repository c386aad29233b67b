//! `toposafe features`: per-step persistent entropy of a recorded positions file and the run's
//! statistics (the paper's topological features), in the paper's mode by default.

use super::args::InfiniteBarArg;
use anyhow::Result;
use pipeline::EntropyOptions;
use pipeline::features::render_features;
use std::path::PathBuf;

/// Arguments of `toposafe features`.
#[derive(clap::Args)]
pub struct Args {
    /// Positions file: CSV with header `step,agent,x,y`, one robot position per row; every step
    /// must hold agents 0..n-1 exactly once, steps numbered 0, 1, 2, ...
    #[arg(long, value_name = "FILE")]
    pub positions: PathBuf,
    /// Write DIR/entropy.csv (`step,entropy`) and DIR/summary.json; without it the summary JSON
    /// goes to stdout and no entropy series is written.
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
    /// Replace an earlier result in --out (only toposafe's own files).
    #[arg(long, requires = "out")]
    pub force: bool,
    /// Cap the infinite bar at the cloud's diameter (paper), or drop it.
    #[arg(long, value_enum, default_value = "cap")]
    pub infinite_bar: InfiniteBarArg,
    /// Round each per-step entropy to K decimals (numpy's rule; default 4, the paper's).
    #[arg(long, value_name = "K", value_parser = clap::value_parser!(u32).range(0..=15), conflicts_with = "no_round")]
    pub round: Option<u32>,
    /// Keep full precision per step.
    #[arg(long)]
    pub no_round: bool,
}

pub fn run(args: Args) -> Result<()> {
    let opts = EntropyOptions {
        infinite_bar: args.infinite_bar.into(),
        round: if args.no_round {
            None
        } else {
            Some(args.round.unwrap_or(4))
        },
    };
    let compute = || render_features(&args.positions, &opts);
    match &args.out {
        None => print!("{}", compute()?.0),
        Some(dir) => {
            crate::rerun::write(
                "features",
                dir,
                args.force,
                &["entropy.csv", "summary.json"],
                || {
                    let (summary, csv) = compute()?;
                    Ok(vec![
                        ("entropy.csv", csv.into_bytes()),
                        ("summary.json", summary.into_bytes()),
                    ])
                },
            )?;
        }
    }
    Ok(())
}
