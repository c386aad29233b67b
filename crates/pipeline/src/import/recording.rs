//! Reading navground's own recording, `data.h5` (navground 0.7; written by an experiment with a
//! `save_directory`), with the pure-Rust `hdf5-pure` reader: no libhdf5 on the machine (the choice
//! is measured in docs/navground-import.md).
//!
//! Layout read (navground's `Experiment::save`): root attribute `experiment` (the experiment's
//! YAML, with its samplers); one group per run, `run_<i>`, with attributes `seed`, `steps`
//! (recorded steps), `maximal_steps`, `time_step` (s, f32) and, with `record_world: true`, `world`
//! (the run's initial world as YAML, holding the sampled behaviour parameters); datasets `poses`
//! (steps x agents x 3, f32: x, y in m, orientation in rad, world frame, the state after each
//! update), `collisions` (n x 3, u32: step, agent, agent) and `deadlocks` (agents, f32: -1, or
//! the time in s since which the agent is stuck).

use crate::error::{Error, Result};
use hdf5_pure::{AttrValue, File};
use std::path::{Path, PathBuf};

/// An open navground recording: its file, the experiment YAML and its run groups in run order.
pub struct Recording {
    path: PathBuf,
    file: File,
    /// The experiment's YAML (root attribute `experiment`), if recorded.
    pub experiment_yaml: Option<String>,
    /// Run groups (`run_<i>`), sorted by `i`.
    pub groups: Vec<String>,
}

/// One recorded run, as read from its group.
#[derive(Debug, Clone)]
pub struct RecordedRun {
    /// Group name, `run_<i>`.
    pub group: String,
    /// The run's seed (attribute `seed`).
    pub seed: u32,
    /// Recorded steps (attribute `steps`).
    pub steps: u32,
    /// Maximal steps of the experiment (attribute `maximal_steps`): T_max = maximal_steps x time_step.
    pub maximal_steps: u32,
    /// Time step (s, attribute `time_step`).
    pub time_step: f32,
    /// Agents per step.
    pub agents: usize,
    /// Positions, step-major then agent, `(x, y)` in m, each f32 exactly as f64.
    pub xy: Vec<f64>,
    /// Collision records (rows of `collisions`), if recorded.
    pub collisions: Option<usize>,
    /// Stuck-since time per agent (s, -1 = not stuck), if recorded.
    pub stuck_since: Option<Vec<f32>>,
    /// The run's initial world YAML (attribute `world`), if recorded.
    pub world: Option<String>,
}

impl Recording {
    /// Opens a recording: `path` is a `data.h5`, or a folder holding one (navground's experiment
    /// folder), or a `save_directory` holding exactly one `experiment_*/data.h5`.
    pub fn open(path: &Path) -> Result<Recording> {
        let path = locate(path)?;
        let shown = path.display().to_string();
        let file = File::open_streaming(&path).map_err(|e| {
            Error::BadInput(format!(
                "{shown}: not a readable HDF5 file ({e}); expected navground's data.h5"
            ))
        })?;
        let bad = |what: String| Error::BadInput(format!("{shown}: {what}"));
        let (size, eof) = (file.file_size(), file.superblock().eof_address);
        if size < eof {
            return Err(bad(format!(
                "truncated: {size} bytes, its superblock says {eof}; copy the whole data.h5"
            )));
        }
        let root = file.root();
        let attrs = root
            .attrs()
            .map_err(|e| bad(format!("cannot read the root attributes ({e})")))?;
        let experiment_yaml = attrs.get("experiment").and_then(string_of);
        let names = root
            .groups()
            .map_err(|e| bad(format!("cannot list the groups ({e})")))?;
        let mut groups: Vec<(u64, String)> = names
            .into_iter()
            .filter_map(|g| {
                let i = g.strip_prefix("run_")?.parse::<u64>().ok()?;
                Some((i, g))
            })
            .collect();
        if groups.is_empty() {
            return Err(bad(
                "no run_<i> groups; expected a navground recording (data.h5 of an experiment run with a save_directory)"
                    .into(),
            ));
        }
        groups.sort();
        Ok(Recording {
            path,
            file,
            experiment_yaml,
            groups: groups.into_iter().map(|(_, g)| g).collect(),
        })
    }

    /// The `data.h5` file read.
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// Reads run group `group` (one of [`Recording::groups`]).
    pub fn read_run(&self, group: &str) -> Result<RecordedRun> {
        let bad = |what: String| {
            Error::BadInput(format!("{}: group {group}: {what}", self.path.display()))
        };
        let g = self
            .file
            .group(group)
            .map_err(|e| bad(format!("cannot open ({e})")))?;
        let attrs = g
            .attrs()
            .map_err(|e| bad(format!("cannot read its attributes ({e})")))?;
        let uint = |key: &str| -> Result<u32> {
            match attrs.get(key).and_then(uint_of) {
                Some(v) => Ok(v),
                None => Err(bad(format!(
                    "attribute `{key}` missing or not an unsigned 32-bit integer"
                ))),
            }
        };
        let seed = uint("seed")?;
        let steps = uint("steps")?;
        let maximal_steps = uint("maximal_steps")?;
        let time_step = match attrs.get("time_step") {
            Some(AttrValue::F32(v)) if v.is_finite() && *v > 0.0 => *v,
            Some(AttrValue::F64(v)) if v.is_finite() && *v > 0.0 => *v as f32,
            _ => {
                return Err(bad(
                    "attribute `time_step` missing or not a positive float".into()
                ));
            }
        };
        let datasets = g
            .datasets()
            .map_err(|e| bad(format!("cannot list its datasets ({e})")))?;
        if !datasets.iter().any(|d| d == "poses") {
            return Err(bad(
                "no `poses` dataset; record the experiment with record_pose: true".into(),
            ));
        }
        let dataset = |name: &str| {
            self.file
                .dataset(&format!("{group}/{name}"))
                .map_err(|e| bad(format!("cannot open `{name}` ({e})")))
        };
        let poses = dataset("poses")?;
        let shape = poses
            .shape()
            .map_err(|e| bad(format!("cannot read the shape of `poses` ({e})")))?;
        let [rows, agents, 3] = shape[..] else {
            return Err(bad(format!(
                "`poses` has shape {shape:?}; expected steps x agents x 3"
            )));
        };
        if rows != u64::from(steps) || agents == 0 {
            return Err(bad(format!(
                "`poses` has {rows} steps of {agents} agents; expected the {steps} steps of attribute `steps`, at least one agent"
            )));
        }
        let raw: Vec<f32> = poses
            .read::<f32>()
            .map_err(|e| bad(format!("cannot read `poses` as 32-bit floats ({e})")))?;
        let agents = agents as usize;
        if raw.len() != rows as usize * agents * 3 {
            return Err(bad(format!(
                "`poses` holds {} values; expected {rows} x {agents} x 3",
                raw.len()
            )));
        }
        let mut xy = Vec::with_capacity(rows as usize * agents * 2);
        for (k, p) in raw.chunks_exact(3).enumerate() {
            if !(p[0].is_finite() && p[1].is_finite()) {
                return Err(bad(format!(
                    "`poses` step {}, agent {}: position ({}, {}) is not finite",
                    k / agents,
                    k % agents,
                    p[0],
                    p[1]
                )));
            }
            xy.push(f64::from(p[0]));
            xy.push(f64::from(p[1]));
        }
        let collisions = if datasets.iter().any(|d| d == "collisions") {
            let shape = dataset("collisions")?
                .shape()
                .map_err(|e| bad(format!("cannot read the shape of `collisions` ({e})")))?;
            match shape[..] {
                [n, 3] => Some(n as usize),
                [0] | [] => Some(0),
                _ => {
                    return Err(bad(format!(
                        "`collisions` has shape {shape:?}; expected n x 3 (step, agent, agent)"
                    )));
                }
            }
        } else {
            None
        };
        let stuck_since = if datasets.iter().any(|d| d == "deadlocks") {
            let v: Vec<f32> = dataset("deadlocks")?
                .read::<f32>()
                .map_err(|e| bad(format!("cannot read `deadlocks` as 32-bit floats ({e})")))?;
            if v.len() != agents {
                return Err(bad(format!(
                    "`deadlocks` has {} values; expected one per agent ({agents})",
                    v.len()
                )));
            }
            Some(v)
        } else {
            None
        };
        Ok(RecordedRun {
            group: group.to_string(),
            seed,
            steps,
            maximal_steps,
            time_step,
            agents,
            xy,
            collisions,
            stuck_since,
            world: attrs.get("world").and_then(string_of),
        })
    }
}

/// The `data.h5` that `path` names (see [`Recording::open`]).
fn locate(path: &Path) -> Result<PathBuf> {
    if !path.exists() {
        return Err(Error::BadInput(format!(
            "{}: no such file or folder; expected navground's data.h5 or its experiment folder",
            path.display()
        )));
    }
    if !path.is_dir() {
        return Ok(path.to_path_buf());
    }
    let direct = path.join("data.h5");
    if direct.is_file() {
        return Ok(direct);
    }
    let mut found: Vec<PathBuf> = std::fs::read_dir(path)
        .map_err(|e| Error::BadInput(format!("{}: cannot list ({e})", path.display())))?
        .filter_map(|e| e.ok())
        .map(|e| e.path().join("data.h5"))
        .filter(|p| p.is_file())
        .collect();
    found.sort();
    match found.len() {
        1 => Ok(found.remove(0)),
        0 => Err(Error::BadInput(format!(
            "{}: no data.h5 in it or in a folder inside it; expected navground's experiment folder or save_directory",
            path.display()
        ))),
        n => Err(Error::BadInput(format!(
            "{}: {n} recordings inside ({}); name one",
            path.display(),
            found
                .iter()
                .map(|p| p.display().to_string())
                .collect::<Vec<_>>()
                .join(", ")
        ))),
    }
}

fn string_of(v: &AttrValue) -> Option<String> {
    match v {
        AttrValue::String(s) | AttrValue::VarLenString(s) | AttrValue::AsciiString(s) => {
            Some(s.clone())
        }
        _ => None,
    }
}

fn uint_of(v: &AttrValue) -> Option<u32> {
    match *v {
        AttrValue::U32(x) => Some(x),
        AttrValue::U64(x) => u32::try_from(x).ok(),
        AttrValue::U16(x) => Some(x.into()),
        AttrValue::U8(x) => Some(x.into()),
        AttrValue::I32(x) => u32::try_from(x).ok(),
        AttrValue::I64(x) => u32::try_from(x).ok(),
        _ => None,
    }
}
