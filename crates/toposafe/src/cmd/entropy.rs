//! `toposafe entropy` (not implemented yet).

/// Arguments of `toposafe entropy`.
#[derive(clap::Args)]
pub struct Args {}

pub fn run(_args: Args) -> anyhow::Result<()> {
    anyhow::bail!("toposafe entropy is not implemented yet")
}
