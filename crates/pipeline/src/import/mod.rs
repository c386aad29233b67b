//! `toposafe import navground`: a navground recording (`data.h5`, any behaviour and scenario) in,
//! a toposafe runs table out, so that `regions`, `rules` and the other analyses run on any
//! navground experiment.
//!
//! Per run (group `run_<i>`, in run order): `seed`; the sampled behaviour parameters from the
//! recorded world (see [`experiment_info`]: HL's `safety_margin, eta, tau`, ORCA's own, none when the
//! experiment ran without `record_world: true`, which the summary says); `steps`; `collisions`
//! (collision records, one per overlapping pair per step, navground's definition and toposafe's);
//! `deadlocks` (agents with 0 < stuck-since < T_max - 5 s, T_max = `maximal_steps` x `time_step`,
//! the paper's count); then the twelve entropy statistics of the per-step H0 persistent entropy
//! of the agents' (x, y), f32 exactly as f64, with the paper's options (the same code as
//! `simulate` and `features`). A run of toposafe's HL / Cross simulator recorded by navground
//! 0.7 imports to the very row `simulate --semantics navground-0.7` writes for its seed.
//!
//! Output: `runs.csv`, `runs.parquet`, `import.json` (the source file, its size and SHA-256, the
//! experiment's scenario, behaviour, parameter columns, keys not in the table, notes). Importing
//! the same file into a complete output again is a no-op that says so.

mod recording;
mod sampled;

pub use recording::{RecordedRun, Recording};
pub use sampled::{ExperimentInfo, experiment_info, world_parameters};

use crate::error::{Error, Result};
use crate::progress::{self, Progress};
use rayon::prelude::*;
use serde::{Deserialize, Serialize};
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// Files an import writes into its output folder.
pub const IMPORT_FILES: [&str; 3] = ["runs.csv", "runs.parquet", "import.json"];
const FORMAT: &str = "toposafe-import-navground/1";
/// Runs read and analysed together (bounded memory: about 32 x 2000 x 20 x 2 f64 per block).
const BLOCK_RUNS: usize = 32;

/// What `import.json` records: where the table came from and what it holds.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ImportManifest {
    /// Format tag, `toposafe-import-navground/1`.
    pub format: String,
    /// The `data.h5` read.
    pub source: PathBuf,
    /// Its size in bytes.
    pub source_bytes: u64,
    /// Its SHA-256 (hex).
    pub source_sha256: String,
    /// Scenario type, if the experiment YAML was recorded.
    pub scenario: Option<String>,
    /// Behaviour type of the first group.
    pub behavior: Option<String>,
    /// The table's parameter columns (between `seed` and `steps`).
    pub parameters: Vec<String>,
    /// Sampled keys not in the table.
    pub not_in_table: Vec<String>,
    /// Runs imported.
    pub runs: usize,
    /// Agents per run.
    pub agents: usize,
    /// The table's columns.
    pub columns: Vec<String>,
    /// What the recording lacked and the table therefore lacks.
    pub notes: Vec<String>,
    /// Entropy options (the paper's).
    pub entropy: String,
}

/// The result of an import.
#[derive(Debug, Clone)]
pub struct ImportSummary {
    /// What was written (or found complete).
    pub manifest: ImportManifest,
    /// True when the output already held this import, complete: nothing was written.
    pub already_complete: bool,
}

/// Imports the navground recording `source` (a `data.h5` or its folder) into the runs table
/// folder `out`. `force` replaces an earlier result (only toposafe's own files). Bad input (not
/// an HDF5 file, not navground's layout, a run without poses, a run whose agent count differs
/// from the first run's) is an error naming the file and the group; nothing is written then.
///
/// ```no_run
/// let s = pipeline::import::import_navground(
///     std::path::Path::new("experiment_1234/data.h5"),
///     std::path::Path::new("imported"),
///     false,
///     &pipeline::Silent,
/// )
/// .unwrap();
/// println!("{} runs, columns {:?}", s.manifest.runs, s.manifest.columns);
/// ```
pub fn import_navground(
    source: &Path,
    out: &Path,
    force: bool,
    progress: &dyn Progress,
) -> Result<ImportSummary> {
    crate::outdir::check_out_path(out)?;
    let recording = Recording::open(source)?;
    let sha = crate::output::file_sha256(recording.path())?;
    if let Some(done) = already_imported(out, &sha)? {
        return Ok(ImportSummary {
            manifest: done,
            already_complete: true,
        });
    }
    let mut manifest = None;
    crate::outdir::write_result(out, force, &IMPORT_FILES, || {
        let (csv, m) = import_table(&recording, sha, progress)?;
        let parquet = crate::runs_parquet::runs_parquet_bytes(&csv)?;
        let json =
            serde_json::to_string_pretty(&m).map_err(|e| Error::internal(e.to_string()))? + "\n";
        manifest = Some(m);
        Ok(vec![
            ("runs.csv", csv.into_bytes()),
            ("runs.parquet", parquet),
            ("import.json", json.into_bytes()),
        ])
    })?;
    Ok(ImportSummary {
        manifest: manifest.ok_or_else(|| Error::internal("import wrote no manifest"))?,
        already_complete: false,
    })
}

/// The manifest of a complete earlier import of the same file (same SHA-256, same format) in
/// `out`, if there is one.
fn already_imported(out: &Path, sha: &str) -> Result<Option<ImportManifest>> {
    let Ok(text) = std::fs::read_to_string(out.join("import.json")) else {
        return Ok(None);
    };
    let Ok(m) = serde_json::from_str::<ImportManifest>(&text) else {
        return Ok(None);
    };
    let complete = IMPORT_FILES.iter().all(|f| out.join(f).is_file());
    Ok((complete && m.format == FORMAT && m.source_sha256 == sha).then_some(m))
}

/// The runs table (CSV text) of `recording` and its manifest.
pub fn import_table(
    recording: &Recording,
    source_sha256: String,
    progress: &dyn Progress,
) -> Result<(String, ImportManifest)> {
    let shown = recording.path().display().to_string();
    let info = match &recording.experiment_yaml {
        Some(yaml) => experiment_info(yaml, &shown)?,
        None => ExperimentInfo::default(),
    };
    let mut notes = Vec::new();
    if recording.experiment_yaml.is_none() {
        notes.push("no experiment YAML recorded: the sampled parameters are unknown".to_string());
    }
    let first = recording.read_run(&recording.groups[0])?;
    let parameters = if info.parameters.is_empty() || first.world.is_some() {
        info.parameters.clone()
    } else {
        notes.push(format!(
            "sampled parameters {} not in the table: the experiment ran without record_world: true",
            info.parameters.join(", ")
        ));
        Vec::new()
    };
    let with_collisions = first.collisions.is_some();
    let with_deadlocks = first.stuck_since.is_some();
    if !with_collisions {
        notes.push(
            "no collisions column: the experiment ran without record_collisions: true".into(),
        );
    }
    if !with_deadlocks {
        notes.push("no deadlocks column: the experiment ran without record_deadlocks: true".into());
    }
    let mut columns = vec!["seed".to_string()];
    columns.extend(parameters.iter().cloned());
    columns.push("steps".into());
    if with_collisions {
        columns.push(vocab::schema::COLLISIONS.into());
    }
    if with_deadlocks {
        columns.push(vocab::schema::DEADLOCKS.into());
    }
    columns.extend(vocab::schema::ENTROPY_COLUMNS.iter().map(|c| c.to_string()));
    let agents = first.agents;
    let shape = Shape {
        agents,
        parameters: &parameters,
        collisions: with_collisions,
        deadlocks: with_deadlocks,
    };
    let opts = topo::EntropyOptions::paper();
    let mut csv = columns.join(",") + "\n";
    progress.start("import", recording.groups.len() as u64);
    let mut pending = Some(first);
    for block in recording.groups.chunks(BLOCK_RUNS) {
        progress::check(progress)?;
        let runs: Vec<RecordedRun> = block
            .iter()
            .map(|g| match pending.take() {
                Some(r) => Ok(r),
                None => recording.read_run(g),
            })
            .collect::<Result<_>>()?;
        let lines: Vec<Result<String>> = runs
            .par_iter()
            .map(|run| {
                let line = row(run, &shape, &opts, &shown);
                progress.inc(1);
                line
            })
            .collect();
        for line in lines {
            csv += &line?;
            csv.push('\n');
        }
    }
    progress.finish("ok");
    let manifest = ImportManifest {
        format: FORMAT.into(),
        source: recording.path().to_path_buf(),
        source_bytes: std::fs::metadata(recording.path())
            .map(|m| m.len())
            .unwrap_or(0),
        source_sha256,
        scenario: info.scenario,
        behavior: info.behavior,
        parameters: parameters.clone(),
        not_in_table: info.not_in_table,
        runs: recording.groups.len(),
        agents,
        columns,
        notes,
        entropy: "H0 Vietoris-Rips persistent entropy of (x, y) per step, infinite bar capped at the diameter, rounded to 4 decimals (the paper's)".into(),
    };
    Ok((csv, manifest))
}

/// What every run of one table must share with the first.
struct Shape<'a> {
    agents: usize,
    parameters: &'a [String],
    collisions: bool,
    deadlocks: bool,
}

/// One run's CSV line (no newline), in the table's column order.
fn row(
    run: &RecordedRun,
    shape: &Shape,
    opts: &topo::EntropyOptions,
    file: &str,
) -> Result<String> {
    let at = format!("{file}: group {}", run.group);
    let missing = |what: &str, flag: &str| {
        Error::BadInput(format!(
            "{at}: no {what}, which the first run has; expected every run recorded alike ({flag})"
        ))
    };
    if run.agents != shape.agents {
        return Err(Error::BadInput(format!(
            "{at}: {} agents, the first run has {}; expected the same agents in every run of one table",
            run.agents, shape.agents
        )));
    }
    let mut l = String::with_capacity(256);
    let _ = write!(l, "{}", run.seed);
    if !shape.parameters.is_empty() {
        let world = run
            .world
            .as_deref()
            .ok_or_else(|| missing("recorded world", "record_world: true"))?;
        for v in world_parameters(world, shape.parameters, &at)? {
            let _ = write!(l, ",{}", f64::from(v));
        }
    }
    let _ = write!(l, ",{}", run.steps);
    if shape.collisions {
        let n = run
            .collisions
            .ok_or_else(|| missing("collisions", "record_collisions: true"))?;
        let _ = write!(l, ",{n}");
    }
    if shape.deadlocks {
        let stuck = run
            .stuck_since
            .as_ref()
            .ok_or_else(|| missing("deadlocks", "record_deadlocks: true"))?;
        let t_max = f64::from(run.maximal_steps) * f64::from(run.time_step);
        let n = stuck
            .iter()
            .filter(|&&t| navsim::is_deadlocked(t, t_max))
            .count();
        let _ = write!(l, ",{n}");
    }
    let (_, s) = crate::in_memory::features_of(&run.xy, run.steps as usize, run.agents, opts)
        .map_err(|e| Error::BadInput(format!("{at}: {e}")))?;
    for v in s.values() {
        let _ = write!(l, ",{v}");
    }
    Ok(l)
}
