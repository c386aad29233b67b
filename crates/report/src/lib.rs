//! `report`: the presentation layer of toposafe. It turns plain result data (numbers, labels, rules)
//! into tables (CSV, Markdown, HTML), figures (PNG + SVG, drawn with plotters and an embedded
//! DejaVu Sans font, so no system fonts are needed) and one self-contained report
//! (`report.html`, `report.md`, `tables/*.csv`, `figures/*.png|svg`, `provenance.json`).
//!
//! The crate only reads results; it never runs an analysis. Values that a pipeline stage could not
//! produce are carried as [`Measured::NotRun`] with a reason and shown as `"not run: <reason>"`,
//! never as a number. Convention everywhere: +1 is the good outcome (safe / efficient / compliant).
//! Rates in tables are percentages; a rate whose denominator is 0 is shown as "n/a" (a NaN
//! [`Cell::Num`]), never as 0.
//!
//! See [`Report`] for building a report with a [`Table`] and writing it as HTML, Markdown and
//! files; [`plots`] draws the figures.

#![warn(missing_docs)]

mod compare;
pub mod design;
mod document;
mod error;
mod escape;
mod figure;
mod font;
mod html;
mod markdown;
pub mod monitor_figures;
mod output;
pub mod paper;
pub mod plots;
mod provenance;
mod table;
mod table_parquet;

pub use compare::{ComparisonTable, Measured};
pub use document::{Block, Report, Section};
pub use error::Error;
pub use figure::Figure;
pub use output::OutputFile;
pub use provenance::{Provenance, RunInfo, StageTiming, git_commit};
pub use table::{Cell, Table};
pub mod reproduce_figures;
pub mod reproduction;
pub use pipeline::results;
