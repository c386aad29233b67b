//! `toposafe export navground`: a `toposafe simulate` run directory as navground's own recording,
//! `data.h5`, so navground's tools and notebooks (`navground.sim.RecordedExperiment`) read
//! toposafe runs.
//!
//! Every run is a pure function of its seed, so the export simulates the directory's runs again
//! (its `config.yaml`: experiment, semantics, steps; its `runs.csv`: the seeds) and records what
//! navground records, checking each run's row against `runs.csv` byte for byte (an edited
//! directory, or one from another toposafe version, is refused naming the seed). Layout written,
//! navground 0.7's: root attributes `experiment` (the YAML), `begin_time` (the epoch: not
//! recorded), `duration_ns` (0),
//! `toposafe_export` (format tag), `toposafe_source` (SHA-256 of the directory's runs.csv and
//! config.yaml: exporting the same directory again is a no-op); per run, group `run_<seed>` with attributes `seed`, `steps`,
//! `maximal_steps`, `time_step` (s, f32), `final_sim_time` (s, f32), `duration_ns` (0: not
//! measured), and datasets `poses` (steps x agents x 3, f32: x, y in m, orientation in rad, the
//! state after each update), `collisions` (n x 3, u32: step, agent, agent) and `deadlocks`
//! (agents, f32: -1 or the stuck-since time in s). No `world` attribute: toposafe does not write
//! navground's world YAML (navground's reader warns about it). The file is built in memory
//! (about steps x agents x 12 bytes per run) and written atomically.

use crate::error::{Error, Result};
use crate::progress::Progress;
use hdf5_pure::{AttrValue, FileBuilder};
use std::path::Path;

/// Format tag of the root attribute `toposafe_export`, which also marks the file as toposafe's
/// own (`--force` replaces only such a file).
pub const EXPORT_FORMAT: &str = "toposafe-navground-h5/1";

/// `begin_time`: toposafe records no wall-clock time (an export is a pure function of the run
/// directory), so the epoch, in navground's format.
const BEGIN_TIME: &str = "1970-01-01_00:00:00";

/// One run as navground records it.
struct RunRecord {
    seed: u32,
    steps: u32,
    poses: Vec<f32>,
    agents: usize,
    collisions: Vec<u32>,
    stuck_since: Vec<f32>,
}

/// What an export wrote.
#[derive(Debug, Clone, PartialEq)]
pub struct ExportSummary {
    /// Runs written.
    pub runs: usize,
    /// Bytes of the data.h5.
    pub bytes: u64,
    /// True when `out` already was the export of this run directory (same runs.csv and
    /// config.yaml, root attribute `toposafe_source`): nothing was written.
    pub already_complete: bool,
}

/// Exports the `simulate` run directory `run_dir` to the navground recording `out` (a file).
/// An `out` that already is this directory's export is left as it is (a no-op); another
/// existing `out` is refused unless `force`, and even then unless it is an export of toposafe's
/// (root attribute `toposafe_export`).
///
/// ```
/// let dir = tempfile::tempdir().unwrap();
/// let runs = dir.path().join("runs");
/// let mut e = pipeline::runs::load_experiment(
///     &pipeline::runs::ConfigSource::Preset(pipeline::runs::Preset::Collision),
///     pipeline::runs::Overrides { runs: Some(2), steps: Some(5), ..Default::default() },
/// )
/// .unwrap();
/// e.config.run_index = 0;
/// let req = pipeline::runs::SweepRequest {
///     experiment: &e,
///     semantics: pipeline::Semantics::V070,
///     shard: pipeline::sweep::ShardSpec::WHOLE,
///     out: &runs,
///     force: false,
///     positions: None,
/// };
/// pipeline::runs::run_sweep(&req, &pipeline::Silent).unwrap();
/// let h5 = dir.path().join("data.h5");
/// let s = pipeline::export::export_navground(&runs, &h5, false, &pipeline::Silent).unwrap();
/// assert_eq!((s.runs, s.already_complete), (2, false));
/// // Again: nothing to do.
/// assert!(pipeline::export::export_navground(&runs, &h5, false, &pipeline::Silent).unwrap().already_complete);
/// let rec = pipeline::import::Recording::open(&h5).unwrap();
/// assert_eq!(rec.groups, ["run_0", "run_1"]);
/// ```
pub fn export_navground(
    run_dir: &Path,
    out: &Path,
    force: bool,
    progress: &dyn Progress,
) -> Result<ExportSummary> {
    let (config, semantics, yaml) = crate::runs::dir::simulate_config(run_dir)?;
    let runs_csv = run_dir.join("runs.csv");
    let rows = crate::runs::dir::runs_rows(run_dir)?;
    let source = format!(
        "runs.csv {}, config.yaml {}",
        crate::output::file_sha256(&runs_csv)?,
        crate::output::file_sha256(&run_dir.join("config.yaml"))?
    );
    let prior = root_attrs(out);
    if let Some(AttrValue::VarLenString(s)) = prior.as_ref().and_then(|a| a.get("toposafe_source"))
        && *s == source
    {
        return Ok(ExportSummary {
            runs: rows.len(),
            bytes: std::fs::metadata(out).map(|m| m.len()).unwrap_or(0),
            already_complete: true,
        });
    }
    check_replaceable(out, prior.as_ref(), force)?;
    let stored: std::collections::HashMap<u32, String> = rows
        .iter()
        .map(|(seed, r)| (*seed, r.fields.join(",")))
        .collect();
    let records = crate::in_memory::per_seed(
        "export",
        rows.iter().map(|(seed, _)| *seed),
        progress,
        |seed| {
            let mut poses = Vec::with_capacity(config.steps as usize * config.agents() * 3);
            let (outcome, series, _) =
                crate::runs::simulate_observed(&config, seed, semantics, false, |w| {
                    for a in &w.agents {
                        poses.extend_from_slice(&[a.pos[0], a.pos[1], a.theta]);
                    }
                })?;
            let row = crate::runs::RunRow {
                stats: topo::series_stats(&series),
                outcome,
            };
            if stored.get(&seed) != Some(&row.csv_line()) {
                return Err(Error::BadInput(format!(
                    "{}: run {seed} differs from its simulation again (an edited runs.csv, or one written by another toposafe version); nothing exported",
                    runs_csv.display()
                )));
            }
            let o = row.outcome;
            Ok(RunRecord {
                seed,
                steps: o.steps,
                agents: config.agents(),
                poses,
                collisions: o
                    .collisions
                    .iter()
                    .flat_map(|c| [c.step, u32::from(c.i), u32::from(c.j)])
                    .collect(),
                stuck_since: o.stuck_since,
            })
        },
    )?;
    let mut b = FileBuilder::new();
    b.set_attr("experiment", AttrValue::VarLenString(yaml));
    b.set_attr("begin_time", AttrValue::VarLenString(BEGIN_TIME.into()));
    b.set_attr("duration_ns", AttrValue::U64(0));
    b.set_attr(
        "toposafe_export",
        AttrValue::VarLenString(EXPORT_FORMAT.into()),
    );
    b.set_attr("toposafe_source", AttrValue::VarLenString(source));
    for r in &records {
        let mut g = b.create_group(&format!("run_{}", r.seed));
        g.set_attr("seed", AttrValue::U32(r.seed));
        g.set_attr("steps", AttrValue::U32(r.steps));
        g.set_attr("maximal_steps", AttrValue::U32(config.steps));
        g.set_attr("time_step", AttrValue::F32(config.time_step));
        // navground's world time: the f32 sum of one time step per update.
        let final_time = (0..r.steps).fold(0f32, |t, _| t + config.time_step);
        g.set_attr("final_sim_time", AttrValue::F32(final_time));
        g.set_attr("duration_ns", AttrValue::U64(0));
        g.create_dataset("poses")
            .with_f32_data(&r.poses)
            .with_shape(&[u64::from(r.steps), r.agents as u64, 3]);
        g.create_dataset("collisions")
            .with_u32_data(&r.collisions)
            .with_shape(&[(r.collisions.len() / 3) as u64, 3]);
        g.create_dataset("deadlocks").with_f32_data(&r.stuck_since);
        b.add_group(g.finish());
    }
    let bytes = b
        .finish()
        .map_err(|e| Error::internal(format!("building {}: {e}", out.display())))?;
    crate::output::write_atomic(out, &bytes)?;
    Ok(ExportSummary {
        runs: records.len(),
        bytes: bytes.len() as u64,
        already_complete: false,
    })
}

/// The root attributes of `out` when it is a readable HDF5 file (read lazily: an export can be
/// hundreds of MB).
fn root_attrs(out: &Path) -> Option<std::collections::HashMap<String, AttrValue>> {
    hdf5_pure::File::open_streaming(out)
        .ok()?
        .root()
        .attrs()
        .ok()
}

/// Refuses an `out` that no export may ever write over: a folder, or an existing file that is
/// not an export of toposafe's (checked before any work, e.g. by `simulate --navground-h5`).
///
/// ```
/// let dir = tempfile::tempdir().unwrap();
/// assert!(pipeline::export::refuse_foreign(&dir.path().join("new.h5")).is_ok());
/// let notes = dir.path().join("notes.h5");
/// std::fs::write(&notes, "mine").unwrap();
/// assert!(pipeline::export::refuse_foreign(&notes).is_err());
/// assert!(pipeline::export::refuse_foreign(dir.path()).is_err());
/// ```
pub fn refuse_foreign(out: &Path) -> Result<()> {
    check_foreign(out, root_attrs(out).as_ref())
}

/// [`refuse_foreign`] with `out`'s root attributes already read.
fn check_foreign(
    out: &Path,
    attrs: Option<&std::collections::HashMap<String, AttrValue>>,
) -> Result<()> {
    if out.is_dir() {
        return Err(Error::BadInput(format!(
            "{}: a folder; expected the path of the data.h5 to write",
            out.display()
        )));
    }
    let ours = attrs.is_some_and(|a| a.contains_key("toposafe_export"));
    if out.exists() && !ours {
        return Err(Error::BadInput(format!(
            "{}: not a data.h5 that toposafe exported; --force replaces only its own files",
            out.display()
        )));
    }
    Ok(())
}

/// `out` may be written: absent, or (with `force`) an export of toposafe's.
fn check_replaceable(
    out: &Path,
    attrs: Option<&std::collections::HashMap<String, AttrValue>>,
    force: bool,
) -> Result<()> {
    check_foreign(out, attrs)?;
    if out.exists() && !force {
        return Err(Error::BadInput(format!(
            "{}: exists; pass --force to replace it",
            out.display()
        )));
    }
    Ok(())
}
