//! The paper end to end as one library call: the published datasets or simulation, features,
//! SkopeRules, SVM / PS / CP safety regions, Anchors and the compliant rule, for the paper's four
//! experiments ([`specs::SPECS`]). Front ends (the CLI's `reproduce`, the Python package) add the
//! output folder, the figures and the report (crate `report`).
//!
//! Convention: +1 = the good outcome (safe / efficient / compliant).

pub mod anchors;
pub mod compliant;
pub mod data;
pub mod figure_data;
pub mod gaps;
mod missing;
pub mod regions;
pub mod skope;
pub mod specs;

use crate::error::Result;
use crate::progress::Progress;
use crate::published::Published;
use crate::results::{
    CompliantRule, Experiment, Missing, Results, SkopeResult, Stage, StageTiming,
};
use anchors::AnchorsOut;
use navsim::Semantics;
use rayon::prelude::*;
use safety::{Dataset, KernelModel, SplitData};
use specs::{SPECS, Spec};
use std::path::Path;
use std::time::Instant;

/// The data of one experiment, ready for the models.
///
/// Built by [`data::load_published`] or [`data::prepare_simulated`], one per [`specs::SPECS`] entry,
/// in that order:
///
/// ```no_run
/// // no_run: reads the whole published data (10 000 runs per experiment).
/// use pipeline::published::{Published, Source};
/// let published = Published::resolve(&Source::Embedded).unwrap();
/// let prepared = pipeline::reproduce::data::load_published(
///     &published, vocab::Compat::Paper, 10_000, false, &pipeline::Silent,
/// ).unwrap();
/// assert_eq!(prepared.len(), pipeline::reproduce::specs::SPECS.len());
/// assert_eq!(prepared[0].spec.folder, "ExpTopologicalCollision");
/// ```
pub struct Prepared {
    /// Which experiment.
    pub spec: Spec,
    /// Its runs table.
    pub dataset: std::sync::Arc<Dataset>,
    /// Its split, features and labels.
    pub data: SplitData,
    /// Where the data come from, for the report.
    pub source: String,
}

/// A fitted region model and its calibration.
///
/// Built by [`regions::fit_regions`] from a [`Prepared`]:
///
/// ```no_run
/// // no_run: reads the whole published data and calibrates on it.
/// use pipeline::published::{Published, Source};
/// use pipeline::reproduce::{data::load_published, regions::fit_regions};
/// let published = Published::resolve(&Source::Embedded).unwrap();
/// let prepared = load_published(&published, vocab::Compat::Paper, 10_000, false, &pipeline::Silent).unwrap();
/// let (fitted, model) = fit_regions(&prepared[0], vocab::Compat::Paper, Some(published.models())).unwrap();
/// assert_eq!(fitted.regions.test_scores.len(), prepared[0].data.test.x.len());
/// println!("{model}");
/// ```
pub struct Fitted {
    /// The SVM.
    pub model: KernelModel,
    /// Its calibrated regions and test evaluation.
    pub regions: safety::RegionsResult,
}

/// Runs stages one after the other, each reported to the progress hook, and records their wall
/// times and status.
///
/// ```
/// use pipeline::reproduce::Stages;
/// let mut stages = Stages::new(&pipeline::Silent);
/// let sum = stages.run("add", 1, |pb| { pb.inc(1); Ok(2 + 2) }).unwrap();
/// assert_eq!(sum, 4);
/// let err = stages.run("fail", 0, |_| -> pipeline::Result<()> {
///     Err(pipeline::Error::BadInput("no data".into()))
/// });
/// assert!(err.is_err());
/// // Both stages are recorded, with their status.
/// assert_eq!(stages.timings[0].status, "ok");
/// assert!(stages.timings[1].status.starts_with("failed: "));
/// ```
pub struct Stages<'a> {
    progress: &'a dyn Progress,
    /// Wall time and status of every stage run so far.
    pub timings: Vec<StageTiming>,
}

impl<'a> Stages<'a> {
    /// Stages reporting to `progress`.
    ///
    /// ```
    /// let stages = pipeline::reproduce::Stages::new(&pipeline::Silent);
    /// assert!(stages.timings.is_empty());
    /// ```
    pub fn new(progress: &'a dyn Progress) -> Self {
        Stages {
            progress,
            timings: Vec::new(),
        }
    }

    /// Runs `f` as stage `name` of `len` steps, records its wall time and status.
    ///
    /// ```
    /// let mut stages = pipeline::reproduce::Stages::new(&pipeline::Silent);
    /// let n = stages.run("count", 3, |pb| { pb.inc(3); Ok(3u32) }).unwrap();
    /// assert_eq!(n, 3);
    /// assert_eq!(stages.timings[0].stage, "count");
    /// assert!(stages.timings[0].seconds >= 0.0);
    /// ```
    pub fn run<T>(
        &mut self,
        name: &str,
        len: u64,
        f: impl FnOnce(&dyn Progress) -> Result<T>,
    ) -> Result<T> {
        crate::progress::check(self.progress)?;
        self.progress.start(name, len);
        let t0 = Instant::now();
        let out = f(self.progress);
        let status = match &out {
            Ok(_) => "ok".to_string(),
            Err(e) => format!("failed: {e}"),
        };
        self.progress.finish(&status);
        self.timings.push(StageTiming {
            stage: name.to_string(),
            seconds: t0.elapsed().as_secs_f64(),
            status,
        });
        out
    }
}

/// What to reproduce.
///
/// ```
/// use pipeline::reproduce::Request;
/// let staging = std::env::temp_dir();
/// // Simulate 20 runs per experiment (not run here: see `analyse`).
/// let req = Request {
///     compat: vocab::Compat::Correct,
///     runs: 20,
///     subset: false,
///     published: None,
///     split_seed: 7,
///     staging: &staging,
/// };
/// assert_eq!(req.config_json()["split_seed"], 7);
/// ```
pub struct Request<'a> {
    /// The paper's numbers (`--compat paper`) or the correct method.
    pub compat: vocab::Compat,
    /// Runs per experiment (seeds 0..runs-1).
    pub runs: u32,
    /// With published data: keep only runs 0..runs-1 (a quick look).
    pub subset: bool,
    /// Analyse the published data instead of simulating.
    pub published: Option<&'a Published>,
    /// Seed of the 40/10/50 split of simulated data.
    pub split_seed: u64,
    /// Folder for intermediate data (the simulated runs tables, resumable).
    pub staging: &'a Path,
}

/// Everything a reproduction computed: the report's results and the data behind the figures.
///
/// Returned by [`analyse`] (see its example).
///
/// ```no_run
/// // no_run: a full reproduction on the published data.
/// use pipeline::published::{Published, Source};
/// use pipeline::reproduce::{Request, Stages, analyse};
/// let published = Published::resolve(&Source::Embedded).unwrap();
/// let staging = tempfile::tempdir().unwrap();
/// let req = Request {
///     compat: vocab::Compat::Paper,
///     runs: 10_000,
///     subset: false,
///     published: Some(&published),
///     split_seed: 0,
///     staging: staging.path(),
/// };
/// let a = analyse(&req, &mut Stages::new(&pipeline::Silent)).unwrap();
/// // One entry per experiment in every list.
/// assert_eq!(a.prepared.len(), a.fitted.len());
/// assert_eq!(a.fitted.len(), a.anchors.len());
/// ```
pub struct Analysis {
    /// The report's result tables.
    pub results: Results,
    /// The experiments' data.
    pub prepared: Vec<Prepared>,
    /// Their fitted regions (with the model's description), or why not.
    pub fitted: Vec<std::result::Result<(Fitted, String), Missing>>,
    /// Their anchors, or why not.
    pub anchors: Vec<std::result::Result<Vec<AnchorsOut>, Missing>>,
}

/// Runs the reproduction's analysis stages (data, SkopeRules, regions, Anchors, compliant rule)
/// on the current rayon pool; stage timings go to `st`.
///
/// An error that stops the whole run (bad input data, an I/O error, cancellation) is returned;
/// a per-experiment stage that cannot run is recorded in the results instead, as not run by
/// design (the data cannot support it) or failed ([`Stage`], [`Results::unfinished`]), so that the
/// report can still be written.
///
/// ```no_run
/// use pipeline::published::{Published, Source};
/// use pipeline::reproduce::{Request, Stages, analyse};
/// let published = Published::resolve(&Source::Embedded).unwrap();
/// let staging = tempfile::tempdir().unwrap();
/// let req = Request {
///     compat: vocab::Compat::Paper,
///     runs: 10_000,
///     subset: false,
///     published: Some(&published),
///     split_seed: 0,
///     staging: staging.path(),
/// };
/// let mut stages = Stages::new(&pipeline::Silent);
/// let analysis = analyse(&req, &mut stages).unwrap();
/// assert_eq!(analysis.results.experiments.len(), 4);
/// ```
pub fn analyse(req: &Request, st: &mut Stages) -> Result<Analysis> {
    let compat = req.compat;
    let runs = req.runs;
    // 1. Data: published CSVs, or simulation + features.
    let (prepared, source) = match req.published {
        Some(data) => {
            let p = st.run("load published data", SPECS.len() as u64, |pb| {
                data::load_published(data, compat, runs, req.subset, pb)
            })?;
            (
                p,
                format!(
                    "the paper's published datasets and splits ({})",
                    data.origin
                ),
            )
        }
        None => {
            let sets = data::simulate_all(st, compat, runs, req.staging)?;
            let p = st.run("datasets and splits", SPECS.len() as u64, |pb| {
                data::prepare_simulated(&sets, compat, req.split_seed, pb)
            })?;
            (
                p,
                format!(
                    "simulated here ({runs} runs per experiment, seeds 0..{}, {} semantics, split seed {})",
                    runs - 1,
                    Semantics::default().name(),
                    req.split_seed
                ),
            )
        }
    };

    // 2. SkopeRules (two models per experiment).
    let skope: Vec<Stage<SkopeResult>> = st.run("SkopeRules", prepared.len() as u64 * 2, |pb| {
        Ok(prepared
            .par_iter()
            .map(|p| Stage::from_result(skope::skope_experiment(p, compat, pb)))
            .collect())
    })?;

    // 3. SVM, PS and CP regions.
    let published_models = req.published.map(|d| d.models().to_path_buf());
    let fitted: Vec<std::result::Result<(Fitted, String), Missing>> =
        st.run("SVM / PS / CP regions", prepared.len() as u64, |pb| {
            Ok(prepared
                .par_iter()
                .map(|p| {
                    let r = regions::fit_regions(p, compat, published_models.as_deref());
                    pb.inc(1);
                    r
                })
                .collect())
        })?;

    // 4. Anchors of the border points of each PS / CP region, their unions, the compliant rule.
    let anchors: Vec<std::result::Result<Vec<AnchorsOut>, Missing>> =
        st.run("Anchors", prepared.len() as u64, |pb| {
            Ok(prepared
                .iter()
                .zip(&fitted)
                .map(|(p, fit)| {
                    let r = match fit {
                        Ok((f, _)) => anchors::anchors_experiment(p, f, compat),
                        Err(e) => Err(e.after("no SVM: ")),
                    };
                    pb.inc(1);
                    r
                })
                .collect())
        })?;
    // 5. The compliant analysis (default mode): regions with a guarantee on the deadlock
    // configuration's runs, the box rule and its calibrated versions; under --compat paper, the
    // paper's rule from the collision and deadlock anchors.
    let (compliant_rules, compliant): (Stage<Vec<CompliantRule>>, Stage<_>) = if compat.is_paper() {
        (
            anchors::compliant_rules(&prepared, &anchors),
            Stage::NotRun("--compat paper: the paper builds its compliant rule from the collision and deadlock anchors".into()),
        )
    } else {
        match prepared
            .iter()
            .find(|p| p.spec.target == crate::results::Target::Compliant)
        {
            Some(p) => {
                let a = st.run("compliant regions and box rule", 1, |pb| {
                    let a = compliant::compliant_analysis(p);
                    pb.inc(1);
                    Ok(a)
                })?;
                (compliant::rules_of(&a), Stage::Done(a))
            }
            None => {
                let why = "needs the compliant experiment".to_string();
                (Stage::NotRun(why.clone()), Stage::NotRun(why))
            }
        }
    };

    let experiments: Vec<Experiment> = prepared
        .iter()
        .zip(skope)
        .zip(&fitted)
        .zip(&anchors)
        .map(|(((p, skope), fit), anch)| Experiment {
            target: p.spec.target,
            features: p.spec.features,
            data: p.source.clone(),
            skope,
            regions: match fit {
                Ok((f, model_desc)) => Stage::Done(regions::regions_result(&f.regions, model_desc)),
                Err(e) => e.clone().into_stage(),
            },
            anchors: match anch {
                Ok(list) => Stage::Done(list.iter().map(|a| a.result.clone()).collect()),
                Err(e) => e.clone().into_stage(),
            },
        })
        .collect();
    let results = Results {
        source,
        compat_paper: compat.is_paper(),
        experiments,
        compliant_rules,
        compliant,
        gaps: gaps::gap_notes(req.published.is_some(), compat),
    };
    Ok(Analysis {
        results,
        prepared,
        fitted,
        anchors,
    })
}

/// The smallest `--runs` a reproduction accepts: a 40/10/50 split needs both classes in every
/// part.
pub const MIN_RUNS: u32 = 20;

/// Checks the number of runs per experiment (at least [`MIN_RUNS`]).
///
/// ```
/// assert!(pipeline::reproduce::check_runs(20).is_ok());
/// assert!(pipeline::reproduce::check_runs(5).unwrap_err().is_bad_input());
/// ```
pub fn check_runs(runs: u32) -> Result<()> {
    if runs < MIN_RUNS {
        return Err(crate::Error::BadInput(format!(
            "--runs {runs}: expected at least {MIN_RUNS} (a 40/10/50 split needs both classes in every part)"
        )));
    }
    Ok(())
}

/// What identifies a reproduction request for resuming it from its staging folder (see
/// [`crate::outdir::Staging::open`]): the version and every setting that changes the result.
///
/// ```
/// let a = pipeline::reproduce::fingerprint(vocab::Compat::Paper, 300, None, 0);
/// assert!(a.contains("runs 300") && a.contains("compat paper"));
/// assert_ne!(a, pipeline::reproduce::fingerprint(vocab::Compat::Paper, 300, None, 1));
/// ```
pub fn fingerprint(
    compat: vocab::Compat,
    runs: u32,
    published: Option<&Published>,
    split_seed: u64,
) -> String {
    format!(
        "toposafe {} reproduce: runs {runs}, compat {}, from_published {:?}, split_seed {split_seed}",
        env!("CARGO_PKG_VERSION"),
        compat.name(),
        published.map(|p| p.origin.clone()),
    )
}

impl Request<'_> {
    /// The effective settings, as recorded in the report's provenance.
    ///
    /// ```
    /// use pipeline::reproduce::Request;
    /// let staging = std::env::temp_dir();
    /// let req = Request {
    ///     compat: vocab::Compat::Paper,
    ///     runs: 300,
    ///     subset: false,
    ///     published: None,
    ///     split_seed: 1,
    ///     staging: &staging,
    /// };
    /// let c = req.config_json();
    /// assert_eq!(c["runs"], 300);
    /// assert_eq!(c["compat"], "paper");
    /// // The paper's behaviour baseline has 3000-step runs; no δ under --compat paper.
    /// assert_eq!(c["baseline_steps"], 3000);
    /// assert!(c["delta_ps"].is_null());
    /// ```
    pub fn config_json(&self) -> serde_json::Value {
        let compat = self.compat;
        serde_json::json!({
            "runs": self.runs,
            "from_published": self.published.map(|p| p.origin.clone()),
            "compat": if compat.is_paper() { "paper" } else { "none" },
            "epsilon": specs::EPSILON,
            "delta_ps": if compat.is_paper() { serde_json::Value::Null } else { serde_json::json!(specs::DELTA) },
            "svm": "Gaussian kernel, sigma 0.5 (gamma 2), eta 0.3, tau 0.5 (= C 0.15 both classes)",
            "split_seed": if self.published.is_some() { serde_json::Value::Null } else { serde_json::json!(self.split_seed) },
            "semantics": Semantics::default().name(),
            "collision_config": "embedded paper config, sigma_max 0.1, 2000 steps",
            "deadlock_config": "embedded paper config, sigma_max 0.5, 2000 steps",
            "baseline_steps": if compat.is_paper() { 3000 } else { 2000 },
        })
    }

    /// How every random choice was seeded, for the provenance.
    ///
    /// ```
    /// use pipeline::reproduce::Request;
    /// let staging = std::env::temp_dir();
    /// let req = Request {
    ///     compat: vocab::Compat::Correct,
    ///     runs: 20,
    ///     subset: false,
    ///     published: None,
    ///     split_seed: 3,
    ///     staging: &staging,
    /// };
    /// assert_eq!(
    ///     req.seeds_note(),
    ///     "run i uses seed i, i = 0..19; split seed 3; SkopeRules random_state 12"
    /// );
    /// ```
    pub fn seeds_note(&self) -> String {
        match self.published {
            Some(_) => {
                "published data: run i was simulated with seed i; the paper's split had no seed"
                    .into()
            }
            None => format!(
                "run i uses seed i, i = 0..{}; split seed {}; SkopeRules random_state 12",
                self.runs - 1,
                self.split_seed
            ),
        }
    }
}
