//! `toposafe rules` (not implemented yet).

/// Arguments of `toposafe rules`.
#[derive(clap::Args)]
pub struct Args {}

pub fn run(_args: Args) -> anyhow::Result<()> {
    anyhow::bail!("toposafe rules is not implemented yet")
}
