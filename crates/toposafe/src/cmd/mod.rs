//! One module per subcommand; each has `Args` (clap) and `run(Args) -> anyhow::Result<()>`.

pub mod args;
pub mod design;
pub mod entropy;
pub mod export;
pub mod features;
pub mod import;
pub mod merge;
pub mod monitor;
pub mod regions;
pub mod reproduce;
pub mod rules;
pub mod rules_anchors;
pub mod rules_skope;
pub mod simulate;
