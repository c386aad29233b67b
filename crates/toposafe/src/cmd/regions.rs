//! `toposafe regions` (not implemented yet).

/// Arguments of `toposafe regions`.
#[derive(clap::Args)]
pub struct Args {}

pub fn run(_args: Args) -> anyhow::Result<()> {
    anyhow::bail!("toposafe regions is not implemented yet")
}
