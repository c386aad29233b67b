//! `report`: the presentation layer of toposafe. It turns plain result data (numbers, labels, rules)
//! into tables (CSV, Markdown, HTML), figures (PNG + SVG, drawn with plotters and an embedded
//! DejaVu Sans font, so no system fonts are needed) and one self-contained report
//! (`report.html`, `report.md`, `tables/*.csv`, `figures/*.png|svg`, `provenance.json`).
//!
//! The crate only reads results; it never runs an analysis. Values that a pipeline stage could not
//! produce are carried as [`Measured::NotRun`] with a reason and shown as "not run: <reason>",
//! never as a number. Convention everywhere: +1 is the good outcome (safe / efficient / compliant).

mod compare;
mod document;
mod error;
mod escape;
mod figure;
mod font;
mod html;
mod markdown;
pub mod paper;
pub mod plots;
mod provenance;
mod table;

pub use compare::{ComparisonTable, Measured};
pub use document::{Block, OutputFile, Report, Section};
pub use error::Error;
pub use figure::Figure;
pub use provenance::{Provenance, StageTiming};
pub use table::{Cell, Table};
pub mod reproduce_figures;
pub mod reproduction;
pub use pipeline::results;
