//! `toposafe reproduce` (not implemented yet).

/// Arguments of `toposafe reproduce`.
#[derive(clap::Args)]
pub struct Args {}

pub fn run(_args: Args) -> anyhow::Result<()> {
    anyhow::bail!("toposafe reproduce is not implemented yet")
}
