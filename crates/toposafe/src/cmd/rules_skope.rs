//! `toposafe rules skope` (not implemented yet).

/// Arguments of `toposafe rules skope`.
#[derive(clap::Args)]
pub struct Args {}

pub fn run(_args: Args) -> anyhow::Result<()> {
    anyhow::bail!("toposafe rules skope is not implemented yet")
}
