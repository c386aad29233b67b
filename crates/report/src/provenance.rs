//! Where a report came from: tool version, git commit, configuration, seeds, threads, timings.

use serde::Serialize;

pub use pipeline::results::StageTiming;

/// The provenance block of a report (also written as `provenance.json`).
#[derive(Debug, Clone, Serialize)]
pub struct Provenance {
    /// Program name.
    pub tool: String,
    /// Program version.
    pub version: String,
    /// `git rev-parse HEAD` at run time, or "unknown".
    pub git_commit: String,
    /// The command line as invoked.
    pub command: String,
    /// The run's configuration (flags, input paths, compat mode), as JSON.
    pub config: serde_json::Value,
    /// How the seeds were chosen (e.g. "run i uses seed i, i = 0..9999").
    pub seeds: String,
    /// Worker threads used.
    pub threads: usize,
    /// Seconds since the Unix epoch when the run started.
    pub started_unix: u64,
    /// Every stage, in run order.
    pub stages: Vec<StageTiming>,
    /// Whole run, seconds.
    pub wall_time_s: f64,
}

impl Provenance {
    /// Pretty JSON.
    pub fn to_json(&self) -> Result<String, serde_json::Error> {
        serde_json::to_string_pretty(self)
    }
}
