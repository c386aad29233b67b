//! `toposafe entropy`: persistent entropy (H0 Vietoris-Rips) of point clouds given as CSV
//! `cloud,x,y`; prints `cloud,n,entropy` on stdout, one row per cloud in order of first appearance.

use anyhow::Result;
use pipeline::EntropyOptions;
use pipeline::inputs::load_clouds;
use std::io::Write;
use std::path::PathBuf;

use super::args::InfiniteBarArg;

/// Arguments of `toposafe entropy`.
#[derive(clap::Args)]
pub struct Args {
    /// CSV with header `cloud,x,y`: one point per row; rows with the same cloud id form one cloud
    /// wherever they appear.
    #[arg(long, value_name = "FILE.csv")]
    pub points: PathBuf,
    /// Cap the infinite bar at the cloud's diameter, or drop it.
    #[arg(long, value_enum, default_value = "cap")]
    pub infinite_bar: InfiniteBarArg,
    /// Round each entropy to K decimals (numpy's rule); default: full precision.
    #[arg(long, value_name = "K", value_parser = clap::value_parser!(u32).range(0..=15))]
    pub round: Option<u32>,
}

pub fn run(args: Args) -> Result<()> {
    let clouds = load_clouds(&args.points)?;
    let opts = EntropyOptions {
        infinite_bar: args.infinite_bar.into(),
        round: args.round,
    };
    let bytes = pipeline::features::entropy_table(&clouds, &opts)?;
    let mut stdout = std::io::stdout().lock();
    stdout.write_all(&bytes)?;
    stdout.flush()?;
    Ok(())
}
