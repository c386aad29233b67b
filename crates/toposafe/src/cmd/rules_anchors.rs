//! `toposafe rules anchors` (not implemented yet).

/// Arguments of `toposafe rules anchors`.
#[derive(clap::Args)]
pub struct Args {}

pub fn run(_args: Args) -> anyhow::Result<()> {
    anyhow::bail!("toposafe rules anchors is not implemented yet")
}
