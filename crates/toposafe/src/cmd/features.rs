//! `toposafe features` (not implemented yet).

/// Arguments of `toposafe features`.
#[derive(clap::Args)]
pub struct Args {}

pub fn run(_args: Args) -> anyhow::Result<()> {
    anyhow::bail!("toposafe features is not implemented yet")
}
