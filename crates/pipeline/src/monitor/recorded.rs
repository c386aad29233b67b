//! Recorded runs for the monitor: a `toposafe simulate --record-positions` run directory
//! (`runs.csv`, `config.yaml`, `positions/run_<seed>.{csv,bin}` and `run_<seed>.events.json`)
//! read back as [`MonitoredRun`]s, so `monitor fit --dataset` and `monitor eval --dataset` work
//! on runs recorded once (on a cluster, say) instead of simulating them again. The per-step
//! entropy is recomputed from the positions with the simulator's own code and options; the
//! positions of a toposafe run are f32 values, so CSV coordinates (written as the shortest f32
//! decimal) are rounded back to f32 before use, which recovers them exactly.

use super::data::{MonitoredRun, events, min_pair_distance};
use crate::error::{Error, Result};
use crate::progress::Progress;
use navsim::{CollisionRecord, ExperimentConfig, RunOutcome, SampledParams, Semantics};
use std::path::{Path, PathBuf};
use vocab::Outcome;

/// A recorded run directory: its experiment and its runs in seed order.
#[derive(Debug, Clone)]
pub struct Recorded {
    /// The experiment's YAML as `simulate` recorded it (without its header comment).
    pub experiment_yaml: String,
    /// The experiment, `steps` set to the run length used.
    pub config: ExperimentConfig,
    /// Semantics the runs were simulated with.
    pub semantics: Semantics,
    /// The runs, labelled for the label asked.
    pub runs: Vec<MonitoredRun>,
}

fn bad(path: &Path, what: impl std::fmt::Display) -> Error {
    Error::BadInput(format!("{}: {what}", path.display()))
}

/// A recorded run directory checked and indexed (its experiment and seeds), before its runs are
/// read: what [`RecordedDir::load`] will read.
#[derive(Debug, Clone)]
pub struct RecordedDir {
    dir: PathBuf,
    /// The experiment's YAML (without `simulate`'s header comment).
    pub experiment_yaml: String,
    /// The experiment, `steps` set to the run length used.
    pub config: ExperimentConfig,
    /// Semantics of the runs.
    pub semantics: Semantics,
    /// The runs' seeds, in runs.csv's order.
    pub seeds: Vec<u32>,
}

/// Reads `dir` (see the module documentation), labelling each run's event for `label`.
pub fn load_recorded(dir: &Path, label: Outcome, progress: &dyn Progress) -> Result<Recorded> {
    open_recorded(dir)?.load(label, progress)
}

/// Checks and indexes `dir`: runs.csv's seeds, config.yaml's experiment and semantics, and that
/// every run's positions and events files exist (each a clear error naming the file).
pub fn open_recorded(dir: &Path) -> Result<RecordedDir> {
    let runs_csv = dir.join("runs.csv");
    if !runs_csv.is_file() {
        return Err(bad(
            dir,
            "no runs.csv; expected a complete `toposafe simulate --record-positions` run directory",
        ));
    }
    let seeds: Vec<u32> = crate::runs::dir::runs_rows(dir)?
        .into_iter()
        .map(|(seed, _)| seed)
        .collect();
    let (config, semantics, yaml) = crate::runs::dir::simulate_config(dir)?;
    // Every run's files are there before any work starts (a missing one is one clear line).
    for &seed in &seeds {
        positions_path(dir, seed)?;
        let ev = dir
            .join("positions")
            .join(format!("run_{seed}.events.json"));
        if !ev.is_file() {
            return Err(bad(
                &ev,
                "missing: the events of a recorded run (`simulate --record-positions` writes them)",
            ));
        }
    }
    Ok(RecordedDir {
        dir: dir.to_path_buf(),
        experiment_yaml: yaml,
        config,
        semantics,
        seeds,
    })
}

impl RecordedDir {
    /// Reads every run (in parallel, in seed order), labelling its event for `label`.
    pub fn load(self, label: Outcome, progress: &dyn Progress) -> Result<Recorded> {
        let (dir, config) = (&self.dir, &self.config);
        let runs = crate::in_memory::per_seed(
            "read runs",
            self.seeds.iter().copied(),
            progress,
            |seed| load_run(dir, seed, config, label),
        )?;
        Ok(Recorded {
            experiment_yaml: self.experiment_yaml,
            config: self.config,
            semantics: self.semantics,
            runs,
        })
    }
}

fn positions_path(dir: &Path, seed: u32) -> Result<PathBuf> {
    for ext in ["bin", "npy", "csv"] {
        let p = dir.join("positions").join(format!("run_{seed}.{ext}"));
        if p.is_file() {
            return Ok(p);
        }
    }
    Err(bad(
        &dir.join("positions"),
        format!(
            "no run_{seed}.bin, .npy or .csv; record the runs with `simulate --record-positions`"
        ),
    ))
}

fn load_run(dir: &Path, seed: u32, cfg: &ExperimentConfig, label: Outcome) -> Result<MonitoredRun> {
    let ev_path = dir
        .join("positions")
        .join(format!("run_{seed}.events.json"));
    let text =
        crate::inputs::read_text(&ev_path, crate::inputs::InputKind::Binary).map_err(|e| {
            Error::BadInput(format!(
                "{e} (the events of a recorded run; `simulate --record-positions` writes them)"
            ))
        })?;
    let v: serde_json::Value =
        serde_json::from_str(&text).map_err(|e| bad(&ev_path, format!("not JSON: {e}")))?;
    if v["format"].as_str() != Some(crate::runs::EVENTS_FORMAT) || v["version"].as_u64() != Some(1)
    {
        return Err(bad(
            &ev_path,
            format!(
                "expected a {} file of version 1",
                crate::runs::EVENTS_FORMAT
            ),
        ));
    }
    let ev: crate::runs::RunEvents = serde_json::from_value(v).map_err(|e| {
        bad(
            &ev_path,
            format!("{e}; expected params [sigma, eta, tau], collisions [[step, i, j], ...] and stuck_since [s, ...]"),
        )
    })?;
    if ev.seed != seed {
        return Err(bad(&ev_path, format!("seed {}: expected {seed}", ev.seed)));
    }
    if ev.time_step != cfg.time_step as f64 || ev.max_steps != cfg.steps {
        return Err(bad(
            &ev_path,
            format!(
                "time_step {} / max_steps {}: expected {} / {} as in config.yaml",
                ev.time_step, ev.max_steps, cfg.time_step, cfg.steps
            ),
        ));
    }
    let collisions: Option<Vec<CollisionRecord>> = ev
        .collisions
        .iter()
        .map(|&[step, i, j]| {
            Some(CollisionRecord {
                step,
                i: i.try_into().ok()?,
                j: j.try_into().ok()?,
            })
        })
        .collect();
    let Some(collisions) = collisions else {
        return Err(bad(&ev_path, "collisions: an agent index above 65535"));
    };
    let stuck_since: Vec<f32> = ev.stuck_since.iter().map(|&t| t as f32).collect();
    let [sm, eta, tau] = ev.params;
    let pos_path = positions_path(dir, seed)?;
    let steps = crate::features::load_positions(&pos_path)?;
    if steps.first().map(Vec::len) != Some(stuck_since.len()) {
        return Err(bad(
            &pos_path,
            format!(
                "{} agents per step; expected {} as in {}",
                steps.first().map_or(0, Vec::len),
                stuck_since.len(),
                ev_path.display()
            ),
        ));
    }
    let outcome = RunOutcome {
        seed,
        params: SampledParams {
            safety_margin: sm as f32,
            eta: eta as f32,
            tau: tau as f32,
        },
        steps: steps.len() as u32,
        collisions,
        stuck_since,
        deadlocks: 0,
    };
    let opts = topo::EntropyOptions::paper();
    let mut ws = topo::EntropyWorkspace::new();
    let mut series = Vec::with_capacity(steps.len());
    let mut min_distance = Vec::with_capacity(steps.len());
    let mut f32s = Vec::new();
    let mut f64s = Vec::new();
    for step in &steps {
        f32s.clear();
        f32s.extend(step.iter().map(|p| [p[0] as f32, p[1] as f32]));
        f64s.clear();
        f64s.extend(f32s.iter().map(|p| [p[0] as f64, p[1] as f64]));
        series.push(ws.persistent_entropy(&f64s, &opts));
        min_distance.push(min_pair_distance(&f32s));
    }
    let dt = cfg.time_step as f64;
    Ok(MonitoredRun {
        seed,
        series,
        min_distance,
        params: [sm, eta, tau],
        time_step: dt,
        event: events(&outcome, label, dt, cfg.steps),
    })
}
