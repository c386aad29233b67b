//! `toposafe simulate` (not implemented yet).

/// Arguments of `toposafe simulate`.
#[derive(clap::Args)]
pub struct Args {}

pub fn run(_args: Args) -> anyhow::Result<()> {
    anyhow::bail!("toposafe simulate is not implemented yet")
}
