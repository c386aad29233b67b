//! `toposafe merge` (not implemented yet).

/// Arguments of `toposafe merge`.
#[derive(clap::Args)]
pub struct Args {}

pub fn run(_args: Args) -> anyhow::Result<()> {
    anyhow::bail!("toposafe merge is not implemented yet")
}
