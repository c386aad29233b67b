//! Where a report came from: tool version, git commit, configuration, seeds, threads, timings.

use serde::{Deserialize, Serialize};
use std::path::Path;

pub use pipeline::results::StageTiming;

/// The provenance block of a report (also written as `provenance.json`, and read back by
/// [`crate::reproduction::rebuild`]; its numbers are exact, see `pipeline::exact`).
///
/// ```
/// let run = report::RunInfo::now("toposafe reproduce".into(), serde_json::json!({"k": 1}), "seed 0".into(), 4);
/// let p = report::Provenance::toposafe(&run, vec![]);
/// assert_eq!((p.threads, p.seeds.as_str()), (4, "seed 0"));
/// assert_eq!(p.config["k"], 1);
/// ```
#[derive(Debug, Clone, Serialize, Deserialize)]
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
    #[serde(with = "pipeline::exact")]
    pub wall_time_s: f64,
}

impl Provenance {
    /// The provenance of a run of toposafe (this crate's version, which is the workspace's, and
    /// [`git_commit`]) with its `stages` so far and the wall time since `run.started`.
    ///
    /// ```
    /// let run = report::RunInfo::now("toposafe reproduce".into(), serde_json::json!({}), "seed 0".into(), 2);
    /// let p = report::Provenance::toposafe(&run, vec![]);
    /// assert_eq!(p.tool, "toposafe");
    /// assert_eq!(p.version, env!("CARGO_PKG_VERSION"));
    /// assert!(p.wall_time_s >= 0.0);
    /// ```
    pub fn toposafe(run: &RunInfo, stages: Vec<StageTiming>) -> Provenance {
        Provenance {
            tool: "toposafe".into(),
            version: env!("CARGO_PKG_VERSION").into(),
            git_commit: git_commit(),
            command: run.command.clone(),
            config: run.config.clone(),
            seeds: run.seeds.clone(),
            threads: run.threads,
            started_unix: run.started_unix,
            stages,
            wall_time_s: run.started.elapsed().as_secs_f64(),
        }
    }

    /// Pretty JSON.
    ///
    /// ```
    /// let run = report::RunInfo::now("toposafe reproduce".into(), serde_json::Value::Null, String::new(), 2);
    /// let json = report::Provenance::toposafe(&run, vec![]).to_json().unwrap();
    /// let back: serde_json::Value = serde_json::from_str(&json).unwrap();
    /// assert_eq!(back["tool"], "toposafe");
    /// assert_eq!(back["threads"], 2);
    /// ```
    pub fn to_json(&self) -> Result<String, serde_json::Error> {
        serde_json::to_string_pretty(self)
    }
}

/// How a run was started, for its [`Provenance`].
///
/// ```
/// let run = report::RunInfo::now("toposafe reproduce".into(), serde_json::Value::Null, "seed 0".into(), 8);
/// assert_eq!((run.command.as_str(), run.threads), ("toposafe reproduce", 8));
/// ```
#[derive(Debug, Clone)]
pub struct RunInfo {
    /// The command line as invoked.
    pub command: String,
    /// The run's effective configuration, as JSON.
    pub config: serde_json::Value,
    /// How the seeds were chosen.
    pub seeds: String,
    /// Worker threads.
    pub threads: usize,
    /// Seconds since the Unix epoch at the start.
    pub started_unix: u64,
    /// The start, for the wall time.
    pub started: std::time::Instant,
}

impl RunInfo {
    /// A run starting now.
    ///
    /// ```
    /// let run = report::RunInfo::now("toposafe reproduce".into(), serde_json::Value::Null, String::new(), 1);
    /// assert!(run.started_unix > 0);
    /// ```
    pub fn now(command: String, config: serde_json::Value, seeds: String, threads: usize) -> Self {
        RunInfo {
            command,
            config,
            seeds,
            threads,
            started_unix: std::time::SystemTime::now()
                .duration_since(std::time::UNIX_EPOCH)
                .map(|d| d.as_secs())
                .unwrap_or(0),
            started: std::time::Instant::now(),
        }
    }
}

/// `git rev-parse HEAD` of the source tree this crate was built from, else of the working
/// directory, else "unknown" (an installed binary outside a checkout).
///
/// ```
/// let c = report::git_commit();
/// assert!(c == "unknown" || c.len() == 40, "{c}");
/// ```
pub fn git_commit() -> String {
    let try_dir = |dir: &Path| -> Option<String> {
        let out = std::process::Command::new("git")
            .arg("-C")
            .arg(dir)
            .args(["rev-parse", "HEAD"])
            .output()
            .ok()?;
        out.status
            .success()
            .then(|| String::from_utf8_lossy(&out.stdout).trim().to_string())
            .filter(|s| !s.is_empty())
    };
    try_dir(Path::new(env!("CARGO_MANIFEST_DIR")))
        .or_else(|| try_dir(Path::new(".")))
        .unwrap_or_else(|| "unknown".into())
}
