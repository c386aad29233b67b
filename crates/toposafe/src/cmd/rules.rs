//! `toposafe rules`: global (SkopeRules) and local (Anchors) rules.

use clap::Subcommand;

/// Arguments of `toposafe rules`.
#[derive(clap::Args)]
pub struct Args {
    #[command(subcommand)]
    command: RulesCommand,
}

#[derive(Subcommand)]
enum RulesCommand {
    /// Global rules with SkopeRules (two models: the bad outcome and the good outcome).
    Skope(super::rules_skope::Args),
    /// Local rules with Anchors for the border points of a safety region.
    Anchors(super::rules_anchors::Args),
}

pub fn run(args: Args) -> anyhow::Result<()> {
    match args.command {
        RulesCommand::Skope(a) => super::rules_skope::run(a),
        RulesCommand::Anchors(a) => super::rules_anchors::run(a),
    }
}
