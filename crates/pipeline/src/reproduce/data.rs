//! The reproduction's data: the paper's published datasets and splits, or runs simulated here
//! with a seeded split.

use super::specs::{SPECS, SimSet};
use super::{Prepared, Stages};
use crate::error::{Context, Error, Result};
use crate::progress::Progress;
use crate::published::Published;
use crate::runs::{ConfigSource, Overrides, Preset, SweepRequest, load_experiment, run_sweep};
use crate::sweep::ShardSpec;
use navsim::Semantics;
use safety::{Dataset, Split, SplitData};
use std::path::Path;
use vocab::Compat;

/// Loads the published datasets and splits of every experiment; with `subset`, keeps only the
/// rows of runs 0..runs-1.
///
/// ```no_run
/// // no_run: reads every published dataset and split (10 000 runs per experiment).
/// use pipeline::published::{Published, Source};
/// use pipeline::reproduce::data::load_published;
/// let published = Published::resolve(&Source::Embedded).unwrap();
/// // A quick look: only the rows of runs 0..99.
/// let prepared = load_published(&published, vocab::Compat::Paper, 100, true, &pipeline::Silent).unwrap();
/// assert_eq!(prepared.len(), 4);
/// assert!(prepared[0].data.test.run_ids.iter().all(|&i| i < 100));
/// ```
pub fn load_published(
    data: &Published,
    compat: Compat,
    runs: u32,
    subset: bool,
    pb: &dyn Progress,
) -> Result<Vec<Prepared>> {
    let mut cache: Vec<(&str, std::sync::Arc<Dataset>, Split)> = Vec::new();
    let mut out = Vec::new();
    for spec in SPECS {
        let folder = data.folder(spec.folder).to_path_buf();
        if !cache.iter().any(|(f, _, _)| *f == spec.folder) {
            let ds = Dataset::load(&folder.join("dataset.csv")).map_err(Error::bad_input)?;
            let split = Split::from_dir(&folder, &ds).map_err(Error::bad_input)?;
            cache.push((spec.folder, std::sync::Arc::new(ds), split));
        }
        let (_, ds, split) = cache
            .iter()
            .find(|(f, _, _)| *f == spec.folder)
            .expect("just inserted");
        let mut data = SplitData::new(
            ds,
            split,
            spec.set(),
            spec.label(),
            compat.svm_labels(spec.target),
        )
        .map_err(Error::bad_input)?;
        if subset {
            for part in [&mut data.train, &mut data.test, &mut data.calib] {
                keep_runs_below(part, u64::from(runs));
            }
        }
        out.push(Prepared {
            spec,
            dataset: ds.clone(),
            data,
            source: format!(
                "published {} with its split{}",
                spec.folder,
                if subset {
                    format!(", runs 0..{} only", runs - 1)
                } else {
                    String::new()
                }
            ),
        });
        pb.inc(1);
    }
    Ok(out)
}

fn keep_runs_below(part: &mut safety::PartData, n: u64) {
    let keep: Vec<bool> = part.run_ids.iter().map(|&r| r < n).collect();
    let mut k = keep.iter();
    part.rows.retain(|_| *k.next().unwrap_or(&false));
    let mut k = keep.iter();
    part.run_ids.retain(|_| *k.next().unwrap_or(&false));
    let mut k = keep.iter();
    part.x.retain(|_| *k.next().unwrap_or(&false));
    let mut k = keep.iter();
    part.y.retain(|_| *k.next().unwrap_or(&false));
}

/// Simulated runs tables, loaded back as datasets.
///
/// Made by [`simulate_all`]; any three datasets will do, e.g. hand-made ones:
///
/// ```
/// use pipeline::reproduce::data::SimSets;
/// use std::sync::Arc;
/// let runs = "seed,safety_margin,eta,tau,collisions\n0,0.1,0.5,0.5,2\n1,0.4,0.5,0.5,0\n";
/// let ds = Arc::new(safety::Dataset::from_reader("runs.csv", runs.as_bytes()).unwrap());
/// let sets = SimSets { collision: ds.clone(), deadlock: ds.clone(), baseline: ds, baseline_steps: 2000 };
/// assert_eq!(sets.collision.len(), 2);
/// ```
pub struct SimSets {
    /// σ_max 0.1 runs.
    pub collision: std::sync::Arc<Dataset>,
    /// σ_max 0.5 runs.
    pub deadlock: std::sync::Arc<Dataset>,
    /// The behaviour baseline's runs.
    pub baseline: std::sync::Arc<Dataset>,
    /// Their steps.
    pub baseline_steps: u32,
}

/// Simulates the paper's experiments (seeds 0..runs-1) into `staging/data/<name>/`, each a
/// resumable run directory (manifest, chunks, `runs.csv`, `runs.parquet`): an interrupted
/// reproduction continues its simulations where they stopped.
///
/// ```no_run
/// // no_run: simulates 3 × 20 runs of 2000 steps, then splits them.
/// use pipeline::reproduce::{Stages, data::{prepare_simulated, simulate_all}};
/// use vocab::Compat;
/// let staging = tempfile::tempdir().unwrap();
/// let mut stages = Stages::new(&pipeline::Silent);
/// let sets = simulate_all(&mut stages, Compat::Correct, 20, staging.path()).unwrap();
/// assert_eq!((sets.collision.len(), sets.baseline_steps), (20, 2000));
/// let prepared = prepare_simulated(&sets, Compat::Correct, 0, &pipeline::Silent).unwrap();
/// assert_eq!(prepared.len(), 4);
/// ```
pub fn simulate_all(st: &mut Stages, compat: Compat, runs: u32, staging: &Path) -> Result<SimSets> {
    let sem = Semantics::default();
    let sim = |name: &str,
               preset: Preset,
               steps: Option<u32>,
               st: &mut Stages|
     -> Result<std::sync::Arc<Dataset>> {
        let dir = staging.join("data").join(name);
        let experiment = load_experiment(
            &ConfigSource::Preset(preset),
            Overrides {
                runs: Some(runs),
                run_index: Some(0),
                steps,
                allow_unsupported: false,
            },
        )?;
        st.run(&format!("simulate {name}"), u64::from(runs), |pb| {
            // A resumed reproduction reuses a complete run directory whose runs.csv still has
            // its recorded checksum, continues an incomplete one from its verified chunks, and
            // redoes (beside it) a complete one that fails the check.
            let runs_csv = dir.join("runs.csv");
            let manifest = crate::sweep::Manifest::load(&dir).ok().flatten();
            let bytes = match manifest
                .as_ref()
                .and_then(|m| crate::sweep::verified_runs_csv(&dir, m))
            {
                Some(bytes) => {
                    pb.note(&format!(
                        "{}: complete and verified; reused",
                        runs_csv.display()
                    ));
                    bytes
                }
                None => {
                    let req = SweepRequest {
                        experiment: &experiment,
                        semantics: sem,
                        shard: ShardSpec::WHOLE,
                        out: &dir,
                        force: manifest.is_some_and(|m| m.complete),
                        positions: None,
                    };
                    run_sweep(&req, &Forward(pb))?;
                    std::fs::read(&runs_csv)
                        .with_context(|| format!("reading back {}", runs_csv.display()))?
                }
            };
            Ok(std::sync::Arc::new(
                Dataset::from_reader(&runs_csv, bytes.as_slice())
                    .context("reading back the runs table")?,
            ))
        })
    };
    let collision = sim("collision", Preset::Collision, None, st)?;
    let deadlock = sim("deadlock", Preset::Deadlock, None, st)?;
    let (baseline, baseline_steps) = if compat.is_paper() {
        (
            sim("baseline-3000-steps", Preset::Collision, Some(3000), st)?,
            3000,
        )
    } else {
        (collision.clone(), 2000)
    };
    Ok(SimSets {
        collision,
        deadlock,
        baseline,
        baseline_steps,
    })
}

/// Forwards the step counts and messages of a nested unit of work to the stage's progress (not
/// its start and finish: the stage is the unit the user sees).
struct Forward<'a>(&'a dyn Progress);

impl Progress for Forward<'_> {
    fn start(&self, _: &str, _: u64) {}
    fn inc(&self, n: u64) {
        self.0.inc(n);
    }
    fn finish(&self, _: &str) {}
    fn resumed(&self, done: u64, of: u64) {
        self.0.resumed(done, of);
    }
    fn note(&self, message: &str) {
        self.0.note(message);
    }
    fn cancelled(&self) -> bool {
        self.0.cancelled()
    }
}

/// Splits each simulated dataset (seeded 40/10/50, one split per dataset) for its experiments.
///
/// See [`simulate_all`] for the datasets:
///
/// ```no_run
/// // no_run: needs simulated datasets with entropy features (see `simulate_all`).
/// use pipeline::reproduce::{Stages, data::{prepare_simulated, simulate_all}};
/// use vocab::Compat;
/// let staging = tempfile::tempdir().unwrap();
/// let sets = simulate_all(&mut Stages::new(&pipeline::Silent), Compat::Correct, 20, staging.path()).unwrap();
/// let prepared = prepare_simulated(&sets, Compat::Correct, 42, &pipeline::Silent).unwrap();
/// // The same split seed gives the same split.
/// let again = prepare_simulated(&sets, Compat::Correct, 42, &pipeline::Silent).unwrap();
/// assert_eq!(prepared[0].data.test.run_ids, again[0].data.test.run_ids);
/// ```
pub fn prepare_simulated(
    sets: &SimSets,
    compat: Compat,
    seed: u64,
    pb: &dyn Progress,
) -> Result<Vec<Prepared>> {
    let mut out = Vec::new();
    for spec in SPECS {
        let (ds, name) = match spec.sim {
            SimSet::Collision => (
                &sets.collision,
                "collision config (σ ≤ 0.1 m, 2000 steps)".to_string(),
            ),
            SimSet::Deadlock => (
                &sets.deadlock,
                "deadlock config (σ ≤ 0.5 m, 2000 steps)".to_string(),
            ),
            SimSet::Baseline => (
                &sets.baseline,
                if sets.baseline_steps == 3000 {
                    "collision config with 3000 steps (--compat paper: the data the paper's baseline used)".to_string()
                } else {
                    "the same runs as the topological collision experiment (a fair comparison)"
                        .to_string()
                },
            ),
        };
        // One split per dataset (same seed): the baseline shares the topological experiment's
        // train/test/calibration runs when it shares its data.
        let split = Split::random(ds.len(), seed, None)?;
        let data = SplitData::new(
            ds,
            &split,
            spec.set(),
            spec.label(),
            compat.svm_labels(spec.target),
        )?;
        out.push(Prepared {
            spec,
            dataset: ds.clone(),
            data,
            source: format!("simulated, {name}"),
        });
        pb.inc(1);
    }
    Ok(out)
}
