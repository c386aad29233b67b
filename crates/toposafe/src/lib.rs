//! toposafe's command layer as a library: the subcommands, error reporting, crash-safe output and
//! sweep bookkeeping. The `toposafe` binary is a thin `main` over it; fuzz targets and integration
//! tests call the readers here directly.

// The argument structs' doc comments are clap's --help text, where `<exp>` means a placeholder,
// not an HTML tag.
#![allow(rustdoc::invalid_html_tags)]

pub mod cmd;
pub mod exit;
pub mod progress;
pub mod rerun;
pub use pipeline::{output, published, runs_parquet, sweep};
