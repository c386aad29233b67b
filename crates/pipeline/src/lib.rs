//! toposafe's pipeline: every stage of the method as a library, shared by the `toposafe` CLI, its
//! `reproduce` command and the Python package. Runs (one simulated run -> one runs-table row),
//! sweeps (shards, resume, merge), the published data, crash-safe output, and the progress-and-
//! cancel hook. Functions return typed [`Error`]s and never print or exit.
#![warn(missing_docs)]

pub mod anchors;
pub mod border_anchors;
pub mod data;
pub mod design;
pub mod error;
pub mod estimators;
pub mod exact;
pub mod export;
pub mod features;
pub mod import;
pub mod in_memory;
pub mod inputs;
pub mod limits;
pub mod monitor;
pub mod outdir;
pub mod output;
pub mod progress;
pub mod published;
pub mod region_classifier;
pub mod regions;
pub mod reproduce;
pub mod results;
pub mod runs;
pub mod runs_parquet;
pub mod skope;
pub mod sweep;

pub use error::{Error, Result};
pub use progress::{Progress, Silent};

/// The lower crates' option types that front ends name in their flags, so that a front end
/// depends on the pipeline alone.
pub use navsim::Semantics;
pub use rules::anchors::Discretization;
pub use safety::{Method, SolverOptions, SvmParams};
pub use topo::{EntropyOptions, InfiniteBar};
