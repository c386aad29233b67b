//! `toposafe reproduce`: the paper end to end (simulation or the published datasets, features,
//! SkopeRules, SVM / PS / CP safety regions, Anchors), with a report: `DIR/report.html`
//! (self-contained), `DIR/report.md`, `DIR/tables/*.csv`, `DIR/figures/*.png|svg`,
//! `DIR/provenance.json` (and, for simulated data, `DIR/data/<experiment>/runs.csv`).
//!
//! Output is built in a hidden sibling folder `.<DIR>.partial-<pid>` and renamed to DIR only when
//! complete, so an interrupted run never leaves a complete-looking report. An existing non-empty
//! DIR is refused unless `--force`.
//!
//! Convention: +1 = the good outcome (safe / efficient / compliant).

use crate::exit::{bad_input, bad_input_msg};
use crate::output::write_atomic;
use crate::published::{Published, Source};
use anyhow::{Context, Result};
use indicatif::{MultiProgress, ProgressBar, ProgressStyle};
use navsim::{ExperimentConfig, Semantics};
use rayon::prelude::*;
use report::plots::{self, Boundary, Outcome as PlotOutcome, PairPlot, Rect, RegionPlane, Series};
use report::reproduction::{self, FigureSlot};
use report::results::{
    self as res, Counts, Experiment, Features, Results, SkopeModel, SkopeResult, Stage, Target,
};
use report::{Figure, Provenance, StageTiming};
use rules::skope::{OobMode, SearchParams, SkopeParams, run_experiment};
use safety::{
    Dataset, Feature, FeatureSet, KernelModel, LabelMapping, Outcome, RegionConfig, ScoreModel,
    SolverOptions, Split, SplitData, SvmParams,
};
use serde_json::json;
use std::path::{Path, PathBuf};
use std::time::Instant;

/// Arguments of `toposafe reproduce`.
#[derive(clap::Args, Debug)]
pub struct Args {
    /// Runs per experiment (seeds 0..N-1). Default: the paper's 10,000. With --from-published,
    /// keeps only the published rows of runs 0..N-1 (a quick look; numbers then differ from the
    /// paper's).
    #[arg(long, value_name = "N")]
    pub runs: Option<u32>,
    /// Worker threads (default: all cores). Results do not depend on it.
    #[arg(long, value_name = "K")]
    pub threads: Option<usize>,
    /// Output folder (refused if it exists and is not empty, unless --force).
    #[arg(long, value_name = "DIR", default_value = "reproduce-out")]
    pub out: PathBuf,
    /// Skip simulation: analyse the paper's published datasets and splits. Without DIR: the copy
    /// embedded in toposafe. DIR: a folder in the paper-data layout (repo_csv/<experiment>/ and
    /// svm_models/) or a checkout of the paper's repository (<experiment>/[simulationVictor/]).
    #[arg(long, value_name = "DIR", num_args = 0..=1)]
    pub from_published: Option<Option<PathBuf>>,
    /// Reproduce the paper's numbers: its label mapping, PS index, CP quantile, SkopeRules build,
    /// its exported SVMs (with --from-published) and the 3000-step behaviour baseline.
    #[arg(long, value_enum)]
    pub compat: Option<CompatArg>,
    /// Replace an existing output folder.
    #[arg(long)]
    pub force: bool,
    /// Seed of the 40/10/50 train/test/calibration split of simulated data.
    #[arg(long, default_value_t = 0)]
    pub split_seed: u64,
}

#[derive(Clone, Copy, PartialEq, Eq, Debug, clap::ValueEnum)]
pub enum CompatArg {
    Paper,
}

const EPSILON: f64 = 0.1;
/// Confidence of the (correct) binomial PS index outside `--compat paper`.
const DELTA: f64 = 1e-6;

/// One analysed experiment: which target, which inputs, and where its data come from.
#[derive(Clone, Copy)]
struct Spec {
    target: Target,
    features: Features,
    /// Published folder holding its dataset and split.
    folder: &'static str,
    /// Prefix of the paper's exported SVM in svm_models/, if it has one.
    svm: Option<&'static str>,
    /// Which simulated dataset it uses.
    sim: SimSet,
}

#[derive(Clone, Copy, PartialEq, Eq, Debug)]
enum SimSet {
    Collision,
    Deadlock,
    /// The behaviour baseline's own data (3000 steps under --compat paper).
    Baseline,
}

const SPECS: [Spec; 4] = [
    Spec {
        target: Target::Safe,
        features: Features::Topological,
        folder: "ExpTopologicalCollision",
        svm: Some("ExpTopologicalCollision"),
        sim: SimSet::Collision,
    },
    Spec {
        target: Target::Safe,
        features: Features::Behaviour,
        folder: "ExpBehaviorCollision",
        svm: Some("ExpBehaviorCollision"),
        sim: SimSet::Baseline,
    },
    Spec {
        target: Target::Efficient,
        features: Features::Topological,
        folder: "ExpTopologicalDeadlock",
        svm: Some("ExpTopologicalDeadlock"),
        sim: SimSet::Deadlock,
    },
    Spec {
        target: Target::Compliant,
        features: Features::Topological,
        folder: "ExpTopologicalDeadlock",
        svm: None,
        sim: SimSet::Deadlock,
    },
];

impl Spec {
    fn label(&self) -> Outcome {
        self.target
    }
    fn set(&self) -> FeatureSet {
        match self.features {
            Features::Topological => FeatureSet::Topological,
            Features::Behaviour => FeatureSet::Behavior,
        }
    }
}

/// Stage timings and progress bars.
struct Stages {
    multi: MultiProgress,
    timings: Vec<StageTiming>,
}

impl Stages {
    fn bar(&self, name: &str, len: u64) -> ProgressBar {
        let style = ProgressStyle::with_template(
            "{prefix:>22} [{bar:32}] {pos}/{len} {elapsed_precise} eta {eta}",
        )
        .unwrap_or_else(|_| ProgressStyle::default_bar())
        .progress_chars("=> ");
        let pb = self.multi.add(ProgressBar::new(len));
        pb.set_style(style);
        pb.set_prefix(name.to_string());
        pb
    }

    /// Runs `f` as stage `name`, records its wall time and status.
    fn run<T>(
        &mut self,
        name: &str,
        len: u64,
        f: impl FnOnce(&ProgressBar) -> Result<T>,
    ) -> Result<T> {
        let pb = self.bar(name, len);
        let t0 = Instant::now();
        let out = f(&pb);
        pb.finish();
        self.timings.push(StageTiming {
            stage: name.to_string(),
            seconds: t0.elapsed().as_secs_f64(),
            status: match &out {
                Ok(_) => "ok".to_string(),
                Err(e) => format!("failed: {e:#}"),
            },
        });
        out
    }
}

/// The data of one experiment, ready for the models.
struct Prepared {
    spec: Spec,
    dataset: std::sync::Arc<Dataset>,
    data: SplitData,
    source: String,
}

/// A fitted region model and its calibration.
struct Fitted {
    model: KernelModel,
    regions: safety::RegionsResult,
}

pub fn run(args: Args) -> Result<()> {
    let t_start = Instant::now();
    let started_unix = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map(|d| d.as_secs())
        .unwrap_or(0);
    let compat = args.compat == Some(CompatArg::Paper);
    let runs = args.runs.unwrap_or(10_000);
    if runs < 20 {
        return Err(bad_input_msg(format!(
            "--runs {runs}: expected at least 20 (a 40/10/50 split needs both classes in every part)"
        )));
    }
    if args.threads == Some(0) {
        return Err(bad_input_msg("--threads 0: expected at least 1"));
    }
    let threads = args.threads.unwrap_or_else(|| {
        std::thread::available_parallelism()
            .map(|n| n.get())
            .unwrap_or(1)
    });
    let published = args
        .from_published
        .as_ref()
        .map(|d| {
            Published::resolve(&match d {
                Some(dir) => Source::Dir(dir.clone()),
                None => Source::Embedded,
            })
        })
        .transpose()?;
    check_out(&args.out, args.force)?;
    let staging = staging_dir(&args.out)?;
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .context("starting the thread pool")?;
    let result = pool.install(|| {
        build(
            &args,
            published.as_ref(),
            compat,
            runs,
            threads,
            &staging,
            t_start,
            started_unix,
        )
    });
    match result {
        Ok(timings) => {
            publish(&staging, &args.out)?;
            eprintln!("stage timings (wall, s):");
            for t in &timings {
                eprintln!("  {:<34} {:>8.2}  {}", t.stage, t.seconds, t.status);
            }
            eprintln!(
                "  {:<34} {:>8.2}\nreport: {}",
                "total",
                t_start.elapsed().as_secs_f64(),
                args.out.join("report.html").display()
            );
            Ok(())
        }
        Err(e) => {
            let _ = std::fs::remove_dir_all(&staging);
            Err(e)
        }
    }
}

/// Refuses a non-empty output folder unless `force`.
fn check_out(out: &Path, force: bool) -> Result<()> {
    if out.is_file() {
        return Err(bad_input_msg(format!(
            "--out {}: is a file, expected a folder",
            out.display()
        )));
    }
    let non_empty = std::fs::read_dir(out)
        .map(|mut d| d.next().is_some())
        .unwrap_or(false);
    if non_empty && !force {
        let what = if out.join("report.html").exists() || out.join("provenance.json").exists() {
            "holds another run's results"
        } else {
            "exists and is not empty"
        };
        return Err(bad_input_msg(format!(
            "--out {}: {what}; choose another folder or pass --force to replace it",
            out.display()
        )));
    }
    Ok(())
}

fn staging_dir(out: &Path) -> Result<PathBuf> {
    let name = out
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_else(|| "reproduce-out".into());
    let parent = out
        .parent()
        .filter(|p| !p.as_os_str().is_empty())
        .unwrap_or(Path::new("."));
    let dir = parent.join(format!(".{name}.partial-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).with_context(|| format!("creating {}", dir.display()))?;
    Ok(dir)
}

/// Moves the finished staging folder to `out` (replacing an old one, which --force allowed).
fn publish(staging: &Path, out: &Path) -> Result<()> {
    if out.exists() {
        let old = staging.with_extension("old");
        std::fs::rename(out, &old).with_context(|| format!("moving away {}", out.display()))?;
        std::fs::rename(staging, out).with_context(|| format!("renaming to {}", out.display()))?;
        let _ = std::fs::remove_dir_all(&old);
    } else {
        std::fs::rename(staging, out).with_context(|| format!("renaming to {}", out.display()))?;
    }
    Ok(())
}

#[allow(clippy::too_many_arguments)]
fn build(
    args: &Args,
    published: Option<&Published>,
    compat: bool,
    runs: u32,
    threads: usize,
    staging: &Path,
    t_start: Instant,
    started_unix: u64,
) -> Result<Vec<StageTiming>> {
    let mut st = Stages {
        multi: MultiProgress::new(),
        timings: Vec::new(),
    };
    let mut gaps: Vec<String> = Vec::new();

    // 1. Data: published CSVs, or simulation + features.
    let (prepared, source) = match published {
        Some(data) => {
            let p = st.run("load published data", SPECS.len() as u64, |pb| {
                load_published(data, compat, runs, args.runs.is_some(), pb)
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
            let sets = simulate_all(&mut st, compat, runs, staging)?;
            let p = st.run("datasets and splits", SPECS.len() as u64, |pb| {
                prepare_simulated(&sets, compat, args.split_seed, pb)
            })?;
            (
                p,
                format!(
                    "simulated here ({runs} runs per experiment, seeds 0..{}, {} semantics, split seed {})",
                    runs - 1,
                    Semantics::default().name(),
                    args.split_seed
                ),
            )
        }
    };

    // 2. SkopeRules (two models per experiment).
    let skope: Vec<Stage<SkopeResult>> = st.run("SkopeRules", prepared.len() as u64 * 2, |pb| {
        Ok(prepared
            .par_iter()
            .map(|p| match skope_experiment(p, compat, pb) {
                Ok(r) => Stage::Done(r),
                Err(e) => Stage::NotRun(format!("failed: {e:#}")),
            })
            .collect())
    })?;

    // 3. SVM, PS and CP regions.
    let published_models = published.map(|d| d.models().to_path_buf());
    let fitted: Vec<std::result::Result<(Fitted, String), String>> =
        st.run("SVM / PS / CP regions", prepared.len() as u64, |pb| {
            Ok(prepared
                .par_iter()
                .map(|p| {
                    let r = fit_regions(p, compat, published_models.as_deref())
                        .map_err(|e| format!("failed: {e:#}"));
                    pb.inc(1);
                    r
                })
                .collect())
        })?;

    // 4. Anchors of the border points of each PS / CP region, their unions, the compliant rule.
    let anchors: Vec<std::result::Result<Vec<AnchorsOut>, String>> =
        st.run("Anchors", prepared.len() as u64, |pb| {
            Ok(prepared
                .iter()
                .zip(&fitted)
                .map(|(p, fit)| {
                    let r = match fit {
                        Ok((f, _)) => {
                            anchors_experiment(p, f, compat).map_err(|e| format!("failed: {e:#}"))
                        }
                        Err(e) => Err(format!("no SVM: {e}")),
                    };
                    pb.inc(1);
                    r
                })
                .collect())
        })?;
    let compliant_rules = compliant_rules(&prepared, &anchors);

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
                Ok((f, model_desc)) => Stage::Done(regions_result(&f.regions, model_desc)),
                Err(e) => Stage::NotRun(e.clone()),
            },
            anchors: match anch {
                Ok(list) => Stage::Done(list.iter().map(|a| a.result.clone()).collect()),
                Err(e) => Stage::NotRun(e.clone()),
            },
        })
        .collect();

    // 5. Figures.
    let figures = st.run("figures", 9, |pb| {
        Ok(figures(&prepared, &fitted, &anchors, pb))
    })?;

    gaps.extend(gap_notes(args.from_published.is_some(), compat));
    let results = Results {
        source: source.clone(),
        compat_paper: compat,
        experiments,
        compliant_rules,
        gaps,
    };

    // 6. The report (written last; report.html is the last file).
    let mut timings = st.timings.clone();
    timings.push(StageTiming {
        stage: "report".into(),
        seconds: 0.0,
        status: "ok".into(),
    });
    let provenance = Provenance {
        tool: "toposafe".into(),
        version: env!("CARGO_PKG_VERSION").into(),
        git_commit: git_commit(),
        command: std::env::args().collect::<Vec<_>>().join(" "),
        config: json!({
            "runs": runs,
            "from_published": published.map(|p| p.origin.clone()),
            "compat": if compat { "paper" } else { "none" },
            "epsilon": EPSILON,
            "delta_ps": if compat { serde_json::Value::Null } else { json!(DELTA) },
            "svm": "Gaussian kernel, sigma 0.5 (gamma 2), eta 0.3, tau 0.5 (= C 0.15 both classes)",
            "split_seed": if args.from_published.is_some() { serde_json::Value::Null } else { json!(args.split_seed) },
            "semantics": Semantics::default().name(),
            "collision_config": "embedded paper config, sigma_max 0.1, 2000 steps",
            "deadlock_config": "embedded paper config, sigma_max 0.5, 2000 steps",
            "baseline_steps": if compat { 3000 } else { 2000 },
        }),
        seeds: match &args.from_published {
            Some(_) => {
                "published data: run i was simulated with seed i; the paper's split had no seed"
                    .into()
            }
            None => format!(
                "run i uses seed i, i = 0..{}; split seed {}; SkopeRules random_state 12",
                runs - 1,
                args.split_seed
            ),
        },
        threads,
        started_unix,
        stages: timings.clone(),
        wall_time_s: t_start.elapsed().as_secs_f64(),
    };
    let t_report = Instant::now();
    let report = reproduction::build(
        "toposafe reproduce: Toscano-Duran et al. (XAI 2025), paper vs this run",
        &results,
        figures,
        provenance,
    );
    for f in report.files().context("rendering the report")? {
        write_atomic(&staging.join(&f.path), &f.bytes)?;
    }
    if let Some(last) = timings.last_mut() {
        last.seconds = t_report.elapsed().as_secs_f64();
    }
    Ok(timings)
}

fn git_commit() -> String {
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

// ---------------------------------------------------------------------------------------------
// Data

fn load_published(
    data: &Published,
    compat: bool,
    runs: u32,
    subset: bool,
    pb: &ProgressBar,
) -> Result<Vec<Prepared>> {
    let mut cache: Vec<(&str, std::sync::Arc<Dataset>, Split)> = Vec::new();
    let mut out = Vec::new();
    for spec in SPECS {
        let folder = data.folder(spec.folder).to_path_buf();
        if !cache.iter().any(|(f, _, _)| *f == spec.folder) {
            let ds = Dataset::load(&folder.join("dataset.csv")).map_err(bad_input)?;
            let split = Split::from_dir(&folder, &ds).map_err(bad_input)?;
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
            svm_mapping(spec, compat),
        )
        .map_err(bad_input)?;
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

/// Label mapping of the SVM / PS / CP stage: the paper's count-1 bug under --compat paper
/// (spec §4.3), except for the compliant label, which the paper mapped correctly.
fn svm_mapping(spec: Spec, compat: bool) -> LabelMapping {
    if compat && spec.target != Target::Compliant {
        LabelMapping::Paper
    } else {
        LabelMapping::Correct
    }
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
struct SimSets {
    collision: std::sync::Arc<Dataset>,
    deadlock: std::sync::Arc<Dataset>,
    baseline: std::sync::Arc<Dataset>,
    baseline_steps: u32,
}

fn simulate_all(st: &mut Stages, compat: bool, runs: u32, staging: &Path) -> Result<SimSets> {
    let sem = Semantics::default();
    let sim =
        |name: &str, cfg: ExperimentConfig, st: &mut Stages| -> Result<std::sync::Arc<Dataset>> {
            let path = staging.join("data").join(name).join("runs.csv");
            st.run(&format!("simulate {name}"), u64::from(runs), |pb| {
                let rows: Vec<String> = (0..runs)
                    .into_par_iter()
                    .map(|seed| {
                        let (row, _) = pipeline::runs::simulate_one(&cfg, seed, sem, false);
                        pb.inc(1);
                        row.csv_line()
                    })
                    .collect();
                let mut text = String::with_capacity(rows.len() * 200 + 400);
                text.push_str(pipeline::runs::RUNS_HEADER);
                text.push('\n');
                for r in rows {
                    text.push_str(&r);
                    text.push('\n');
                }
                write_atomic(&path, text.as_bytes())?;
                Ok(std::sync::Arc::new(
                    Dataset::load(&path).context("reading back the runs table")?,
                ))
            })
        };
    let collision = sim("collision", ExperimentConfig::paper_collision(), st)?;
    let deadlock = sim("deadlock", ExperimentConfig::paper_deadlock(), st)?;
    let (baseline, baseline_steps) = if compat {
        let mut cfg = ExperimentConfig::paper_collision();
        cfg.steps = 3000;
        (sim("baseline-3000-steps", cfg, st)?, 3000)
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

fn prepare_simulated(
    sets: &SimSets,
    compat: bool,
    seed: u64,
    pb: &ProgressBar,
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
            svm_mapping(spec, compat),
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

// ---------------------------------------------------------------------------------------------
// SkopeRules

fn skope_experiment(p: &Prepared, compat: bool, pb: &ProgressBar) -> Result<SkopeResult> {
    // SkopeRules used correct labels in the paper (count > 0 = bad), whatever the SVM mapping.
    let truth = |part: &safety::PartData| -> Result<Vec<i8>> {
        Ok(p.dataset
            .labels(p.spec.label(), LabelMapping::Correct, &part.rows)?)
    };
    let y_train = truth(&p.data.train)?;
    let y_test = truth(&p.data.test)?;
    let params = SearchParams {
        base: SkopeParams {
            oob: if compat {
                OobMode::PaperMirror
            } else {
                OobMode::OutOfBag
            },
            ..SkopeParams::default()
        },
        ..SearchParams::default()
    };
    let rep = run_experiment(
        &p.data.train.x,
        &y_train,
        &p.data.test.x,
        &y_test,
        &p.data.feature_names,
        &params,
    )?;
    pb.inc(2);
    let bad = p.spec.target.bad_outcome();
    let model = |m: &rules::skope::ModelReport, name: String| -> SkopeModel {
        let best = &m.search.configs[m.search.best];
        SkopeModel {
            target_class: name,
            params: format!(
                "searched (10 draws, 5-fold, F1, seeds 25 / 12): precision_min {}, n_estimators {}, max_depth_duplication {}; {} scoring",
                best.precision_min,
                best.n_estimators,
                best.max_depth_duplication
                    .map_or("none".to_string(), |d| d.to_string()),
                if compat {
                    "PyPI 1.0.1 mirrored-OOB"
                } else {
                    "true out-of-bag"
                }
            ),
            rules: m
                .search
                .model
                .rules
                .iter()
                .map(|r| {
                    format!(
                        "{}   (precision {:.3}, recall {:.3})",
                        r.rule.display_with(Some(5)),
                        r.precision,
                        r.recall
                    )
                })
                .collect(),
            counts: Counts {
                tp: m.test.tp,
                fp: m.test.fp,
                tn: m.test.tn,
                fn_: m.test.fn_,
            },
        }
    };
    Ok(SkopeResult {
        models: vec![
            model(&rep.bad_outcome, bad.to_string()),
            model(&rep.good_outcome, format!("no {bad}")),
        ],
    })
}

// ---------------------------------------------------------------------------------------------
// Regions

fn fit_regions(
    p: &Prepared,
    compat: bool,
    published_models: Option<&Path>,
) -> Result<(Fitted, String)> {
    let exported = match (compat, published_models, p.spec.svm) {
        (true, Some(dir), Some(prefix)) => {
            let path = dir.join(format!("{prefix}_svm_params.json"));
            path.is_file().then_some(path)
        }
        _ => None,
    };
    let (model, desc) = match exported {
        Some(path) => {
            let m = safety::load_paper_model(&path).map_err(bad_input)?;
            if m.feature_names != p.data.feature_names {
                return Err(bad_input_msg(format!(
                    "{}: model features {:?} differ from the data's {:?}",
                    path.display(),
                    m.feature_names,
                    p.data.feature_names
                )));
            }
            (m, format!("the paper's exported SVM ({})", path.display()))
        }
        None => {
            p.data.require_both_classes(safety::Part::Train)?;
            let m = safety::fit_svm(
                &p.data.train.x,
                &p.data.train.y,
                &p.data.feature_names,
                &SvmParams::PAPER,
                &SolverOptions::default(),
            )?;
            (
                m,
                "libsvm fit on the train part: C = 0.15 (η 0.3, τ 0.5), γ = 2 (σ 0.5)".to_string(),
            )
        }
    };
    let config = if compat {
        RegionConfig::paper(EPSILON)
    } else {
        RegionConfig::correct(EPSILON, DELTA)
    };
    let regions = safety::calibrate_and_evaluate(&model, &p.data, &config)?;
    Ok((Fitted { model, regions }, desc))
}

fn regions_result(r: &safety::RegionsResult, model: &str) -> res::RegionsResult {
    res::RegionsResult {
        model: model.to_string(),
        regions: r
            .evaluations
            .iter()
            .map(|e| res::RegionResult {
                method: match e.region.method {
                    safety::Method::Classic => "classic",
                    safety::Method::Ps => "PS",
                    safety::Method::Cp => "CP",
                }
                .to_string(),
                rho: e.region.rho,
                counts: Counts {
                    tp: e.confusion.tp as u64,
                    fp: e.confusion.fp as u64,
                    tn: e.confusion.tn as u64,
                    fn_: e.confusion.fn_ as u64,
                },
            })
            .collect(),
    }
}

// ---------------------------------------------------------------------------------------------
// Anchors

/// Anchors of one region: the report's summary plus the distinct rules (for the compliant rule and
/// the region figure).
struct AnchorsOut {
    result: res::AnchorsResult,
    rules: Vec<rules::Rule>,
}

fn flat(rows: &[Vec<f64>]) -> Vec<f64> {
    rows.iter().flatten().copied().collect()
}

fn sign(m: f64) -> i8 {
    if m > 0.0 {
        1
    } else if m < 0.0 {
        -1
    } else {
        0
    }
}

fn counts_of(c: &rules::Confusion) -> Counts {
    Counts {
        tp: c.tp,
        fp: c.fp,
        tn: c.tn,
        fn_: c.fn_,
    }
}

/// Border points (inside the region, margin < 0.05 in score units), their anchors (the paper's
/// anchor-exp settings under --compat paper, else the intended beam search with threshold 0.95),
/// the distinct +1 anchors and their union, evaluated on test against the region's labels and the
/// ground truth; for the PS and CP regions.
fn anchors_experiment(p: &Prepared, f: &Fitted, compat: bool) -> Result<Vec<AnchorsOut>> {
    use rules::anchors::border::border_points;
    use rules::anchors::union::{Thresholds, distinct_anchors, evaluate, union_of};
    use rules::anchors::{AnchorConfig, AnchorExplainer};
    let names = p.data.feature_names.clone();
    let nf = names.len();
    let explainer = AnchorExplainer::new(names, &flat(&p.data.train.x))?;
    let config = if compat {
        AnchorConfig::paper()
    } else {
        AnchorConfig::default()
    };
    let thresholds = if compat {
        Thresholds::TwoDecimals
    } else {
        Thresholds::Exact
    };
    let test_flat = flat(&p.data.test.x);
    let mut out = Vec::new();
    for e in &f.regions.evaluations {
        let method = match e.region.method {
            safety::Method::Classic => continue,
            safety::Method::Ps => "PS",
            safety::Method::Cp => "CP",
        };
        let rho = e.region.rho;
        let margins: Vec<f64> = f.regions.test_scores.iter().map(|s| s - rho).collect();
        let labels: Vec<i8> = margins.iter().map(|&m| sign(m)).collect();
        let border = border_points(&margins, &labels, 0.05)?;
        let points: Vec<f64> = border
            .iter()
            .flat_map(|&i| p.data.test.x[i].iter().copied())
            .collect();
        let model = &f.model;
        let clf = move |x: &[f64]| -> i8 { sign(model.score(x) - rho) };
        let exps = explainer.explain_many(&points, &clf, &config, 0)?;
        let explained: Vec<_> = border.iter().copied().zip(exps).collect();
        let distinct = distinct_anchors(&explained, thresholds);
        let union = union_of(&distinct);
        let decimals = if compat { Some(2) } else { Some(5) };
        let vs_method = evaluate(&union, &test_flat, nf, &labels)?;
        let vs_truth = evaluate(&union, &test_flat, nf, &p.data.test.y)?;
        let rules: Vec<rules::Rule> = distinct.iter().map(|d| d.rule.clone()).collect();
        out.push(AnchorsOut {
            result: res::AnchorsResult {
                method: method.to_string(),
                border_points: border.len(),
                anchors: distinct
                    .iter()
                    .map(|d| (d.rule.display_with(decimals), d.count))
                    .collect(),
                union: if rules.is_empty() {
                    "(no anchor: the union never fires)".to_string()
                } else {
                    rules
                        .iter()
                        .map(|r| format!("({})", r.display_with(decimals)))
                        .collect::<Vec<_>>()
                        .join(" OR ")
                },
                vs_method: counts_of(&vs_method.confusion),
                vs_truth: counts_of(&vs_truth.confusion),
            },
            rules,
        });
    }
    Ok(out)
}

/// The paper's compliant rule per method: the lower bounds of the safe (collision) anchors and the
/// upper bounds of the efficient (deadlock) anchors, ANDed; evaluated on the compliant test part.
fn compliant_rules(
    prepared: &[Prepared],
    anchors: &[std::result::Result<Vec<AnchorsOut>, String>],
) -> Stage<Vec<res::CompliantRule>> {
    let find = |t: Target| {
        prepared
            .iter()
            .position(|p| p.spec.target == t && p.spec.features == Features::Topological)
    };
    let (Some(is), Some(ie), Some(ic)) = (
        find(Target::Safe),
        find(Target::Efficient),
        find(Target::Compliant),
    ) else {
        return Stage::NotRun(
            "needs the safe, efficient and compliant topological experiments".into(),
        );
    };
    let (safe, eff) = match (&anchors[is], &anchors[ie]) {
        (Ok(a), Ok(b)) => (a, b),
        (Err(e), _) | (_, Err(e)) => return Stage::NotRun(format!("anchors missing: {e}")),
    };
    let comp = &prepared[ic].data.test;
    let nf = prepared[ic].data.feature_names.len();
    let test_flat = flat(&comp.x);
    let mut out = Vec::new();
    for method in ["PS", "CP"] {
        let (Some(a), Some(b)) = (
            safe.iter().find(|a| a.result.method == method),
            eff.iter().find(|a| a.result.method == method),
        ) else {
            continue;
        };
        let rule = rules::anchors::union::compliant_rule(&a.rules, &b.rules);
        let set = rules::RuleSet::new(vec![rule.clone()]);
        match rules::anchors::union::evaluate(&set, &test_flat, nf, &comp.y) {
            Ok(m) => out.push(res::CompliantRule {
                method: method.to_string(),
                rule: rule.display_interval(Some(2)),
                vs_truth: counts_of(&m.confusion),
            }),
            Err(e) => return Stage::NotRun(format!("evaluating the compliant rule: {e}")),
        }
    }
    Stage::Done(out)
}

// ---------------------------------------------------------------------------------------------
// Figures

const ENTROPY_NAMES: [&str; 4] = ["meanEntropy", "medianEntropy", "stdsEntropy", "iqrsEntropy"];
const ENTROPY_FEATURES: [Feature; 4] = [
    Feature::MeanEntropy,
    Feature::MedianEntropy,
    Feature::StdEntropy,
    Feature::IqrEntropy,
];

fn slot(title: &str, f: std::result::Result<Figure, String>) -> FigureSlot {
    FigureSlot {
        title: title.to_string(),
        figure: match f {
            Ok(f) => Stage::Done(f),
            Err(e) => Stage::NotRun(e),
        },
    }
}

fn figures(
    prepared: &[Prepared],
    fitted: &[std::result::Result<(Fitted, String), String>],
    anchors: &[std::result::Result<Vec<AnchorsOut>, String>],
    pb: &ProgressBar,
) -> Vec<FigureSlot> {
    let mut out = Vec::new();
    // Pair plots (the paper's Fig. 6), one per target, on the whole dataset.
    for target in [Target::Safe, Target::Efficient, Target::Compliant] {
        let title = format!("Entropy statistics by class, target {}", target.name());
        let f = prepared
            .iter()
            .find(|p| p.spec.target == target && p.spec.features == Features::Topological)
            .ok_or_else(|| "no topological experiment for this target".to_string())
            .and_then(|p| pair_plot_of(p, &title));
        out.push(slot(&title, f));
        pb.inc(1);
    }
    // Example runs: per-step entropy series and one step's barcode.
    let (series, cloud) = example_runs(prepared);
    out.push(slot("Persistent entropy of example runs", series));
    pb.inc(1);
    out.push(slot(
        "Point cloud, barcode and persistence diagram of one step",
        cloud,
    ));
    pb.inc(1);
    // Safety regions in the meanEntropy-medianEntropy plane.
    for ((p, fit), anch) in prepared.iter().zip(fitted).zip(anchors) {
        if p.spec.features != Features::Topological {
            continue;
        }
        let title = format!("Safety regions, target {}", p.spec.target.name());
        let f = match fit {
            Ok((f, _)) => region_figure(p, f, anch.as_ref().ok(), &title),
            Err(e) => Err(format!("no SVM: {e}")),
        };
        out.push(slot(&title, f));
    }
    pb.inc(1);
    // Event rates against the behaviour parameters.
    for (which, title) in [
        (
            SimSet::Collision,
            "Event rates against σ, η, τ: collision config (σ ≤ 0.1 m)",
        ),
        (
            SimSet::Deadlock,
            "Event rates against σ, η, τ: deadlock config (σ ≤ 0.5 m)",
        ),
    ] {
        let f = prepared
            .iter()
            .find(|p| p.spec.sim == which)
            .ok_or_else(|| "no dataset".to_string())
            .and_then(|p| rates_figure(&p.dataset, which, title));
        out.push(slot(title, f));
    }
    pb.inc(1);
    out
}

fn pair_plot_of(p: &Prepared, title: &str) -> std::result::Result<Figure, String> {
    let ds = &p.dataset;
    let rows: Vec<usize> = (0..ds.len()).collect();
    let y = ds
        .labels(p.spec.label(), LabelMapping::Correct, &rows)
        .map_err(|e| e.to_string())?;
    let good: Vec<bool> = y.iter().map(|&v| v > 0).collect();
    let mut cols: Vec<(&str, &[f64])> = Vec::new();
    for (name, f) in ENTROPY_NAMES.iter().zip(ENTROPY_FEATURES) {
        cols.push((
            name,
            ds.column(f)
                .ok_or_else(|| format!("dataset has no {name}"))?,
        ));
    }
    let bad = p.spec.target.bad_outcome();
    let id = format!("pairplot_{}", p.spec.target.name());
    plots::pair_plot(
        &id,
        title,
        &format!(
            "Pairwise scatter plots of the four entropy statistics over all {} runs of the dataset \
             ({}), green = +1 (no {bad}), red = −1 ({bad}); the scatter panels show at most 1500 \
             runs per class (every k-th), the diagonal shows per-class Gaussian KDEs (Scott's \
             factor, as scipy) of all runs. Compare the paper's Fig. 6.",
            ds.len(),
            p.source
        ),
        &PairPlot {
            features: cols,
            good: &good,
            good_label: &format!("no {bad}"),
            bad_label: bad,
            max_points_per_class: 1500,
        },
    )
    .map_err(|e| e.to_string())
}

/// Re-simulates three example runs (first collision-free and first collision run of the collision
/// dataset, first deadlock run of the deadlock dataset) with positions, for the per-step figures.
fn example_runs(
    prepared: &[Prepared],
) -> (
    std::result::Result<Figure, String>,
    std::result::Result<Figure, String>,
) {
    let find = |sim: SimSet, label: Outcome, good: bool| -> Option<u32> {
        let p = prepared.iter().find(|p| {
            p.spec.sim == sim
                || (sim == SimSet::Collision && p.spec.folder == "ExpTopologicalCollision")
        })?;
        let ds = &p.dataset;
        let rows: Vec<usize> = (0..ds.len()).collect();
        let y = ds.labels(label, LabelMapping::Correct, &rows).ok()?;
        let i = y.iter().position(|&v| (v > 0) == good)?;
        u32::try_from(ds.run_ids[i]).ok()
    };
    let picks = [
        (
            SimSet::Collision,
            Outcome::Safe,
            true,
            "collision-free",
            ExperimentConfig::paper_collision(),
        ),
        (
            SimSet::Collision,
            Outcome::Safe,
            false,
            "collision",
            ExperimentConfig::paper_collision(),
        ),
        (
            SimSet::Deadlock,
            Outcome::Efficient,
            false,
            "deadlock",
            ExperimentConfig::paper_deadlock(),
        ),
    ];
    let sem = Semantics::default();
    let opts = topo::EntropyOptions::paper();
    let mut series = Vec::new();
    let mut cloud: Option<(Vec<[f64; 2]>, u32)> = None;
    for (sim, label, good, what, cfg) in picks {
        let Some(seed) = find(sim, label, good) else {
            continue;
        };
        let mut values = Vec::new();
        let mut points = Vec::new();
        let mut ws = topo::EntropyWorkspace::new();
        let outcome = navsim::run_with(&cfg, seed, sem, |_, w| {
            let pts: Vec<[f64; 2]> = w
                .agents
                .iter()
                .map(|a| [a.pos[0] as f64, a.pos[1] as f64])
                .collect();
            values.push(ws.persistent_entropy(&pts, &opts));
            points.push(pts);
        });
        if cloud.is_none() && !points.is_empty() {
            let k = (points.len() / 2) as u32;
            cloud = Some((points[k as usize].clone(), seed));
        }
        series.push(Series {
            label: format!(
                "run {seed} ({what}: {} collision records, {} deadlocked agents, σ = {:.3} m)",
                outcome.collisions.len(),
                outcome.deadlocks,
                outcome.params.safety_margin
            ),
            values,
        });
    }
    let series_fig = if series.is_empty() {
        Err("no example run found in the datasets".to_string())
    } else {
        plots::entropy_series(
            "entropy_series",
            "Persistent entropy per step of example runs",
            "H0 Vietoris-Rips persistent entropy (infinite bar capped at the diameter, rounded to 4 decimals) at every recorded step, of example runs re-simulated here with positions (navsim, navground 0.2.2 semantics, the same seeds as the datasets). A deadlocked run may end early (navground stops when every agent is stuck).",
            "persistent entropy (nats)",
            &series,
        )
        .map_err(|e| e.to_string())
    };
    let cloud_fig = match cloud {
        None => Err("no example run found in the datasets".to_string()),
        Some((pts, seed)) => {
            let bc = topo::h0_barcode(&pts);
            let deaths: Vec<f64> = bc.finite.iter().map(|b| b.death).collect();
            let pe = topo::persistent_entropy(&pts, &opts);
            plots::cloud_barcode(
                "cloud_barcode",
                &format!("Run {seed}, middle step"),
                "The 20 robots' positions at the middle recorded step of the collision-free example run, the H0 barcode of their Vietoris-Rips filtration (finite bars = Euclidean MST edge lengths; the infinite bar capped at the cloud's diameter, as the paper does) and the persistence diagram. Compare the paper's Fig. 3.",
                &pts,
                &deaths,
                bc.diameter,
                pe,
            )
            .map_err(|e| e.to_string())
        }
    };
    (series_fig, cloud_fig)
}

fn median(v: &[f64]) -> f64 {
    let mut s: Vec<f64> = v.iter().copied().filter(|x| x.is_finite()).collect();
    s.sort_by(f64::total_cmp);
    let n = s.len();
    match n {
        0 => f64::NAN,
        _ if n % 2 == 1 => s[n / 2],
        _ => 0.5 * (s[n / 2 - 1] + s[n / 2]),
    }
}

fn region_figure(
    p: &Prepared,
    f: &Fitted,
    anchors: Option<&Vec<AnchorsOut>>,
    title: &str,
) -> std::result::Result<Figure, String> {
    let test = &p.data.test;
    if test.x.is_empty() || test.x[0].len() != 4 {
        return Err("expects the four entropy statistics".into());
    }
    let col = |j: usize| -> Vec<f64> { test.x.iter().map(|r| r[j]).collect() };
    let (xs, ys) = (col(0), col(1));
    let (m2, m3) = (median(&col(2)), median(&col(3)));
    let range = |v: &[f64]| {
        let lo = v.iter().copied().fold(f64::INFINITY, f64::min);
        let hi = v.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        (lo, hi)
    };
    let ((x0, x1), (y0, y1)) = (range(&xs), range(&ys));
    const N: usize = 90;
    let gx = plots::kde::linspace(x0, x1, N);
    let gy = plots::kde::linspace(y0, y1, N);
    let grid: Vec<Vec<f64>> = gy
        .iter()
        .flat_map(|&y| gx.iter().map(move |&x| vec![x, y, m2, m3]))
        .collect();
    let score = f.model.scores(&grid);
    let points: Vec<(f64, f64, bool)> = test
        .x
        .iter()
        .zip(&test.y)
        .map(|(r, &y)| (r[0], r[1], y > 0))
        .collect();
    let boundaries = f
        .regions
        .evaluations
        .iter()
        .map(|e| Boundary {
            label: match e.region.method {
                safety::Method::Classic => "classic SVM boundary".to_string(),
                safety::Method::Ps => "PS boundary".to_string(),
                safety::Method::Cp => "CP boundary".to_string(),
            },
            level: e.region.rho,
        })
        .collect();
    // Anchors projected on the plane; anchors with the same projection (differing only in their
    // stdsEntropy / iqrsEntropy bounds) share one rectangle.
    type Bounds = (Option<f64>, Option<f64>);
    let mut groups: Vec<(String, Bounds, Bounds, usize, bool)> = Vec::new();
    let mut other_features = false;
    for a in anchors.into_iter().flatten() {
        for r in &a.rules {
            let iv = r.intervals();
            let extra = iv.iter().any(|i| i.feature > 1);
            other_features |= extra;
            let get = |j: usize| {
                iv.iter()
                    .find(|i| i.feature == j)
                    .map_or((None, None), |i| (i.lower, i.upper))
            };
            let (x, y) = (get(0), get(1));
            match groups
                .iter_mut()
                .find(|g| g.0 == a.result.method && g.1 == x && g.2 == y)
            {
                Some(g) => {
                    g.3 += 1;
                    g.4 |= extra;
                }
                None => groups.push((a.result.method.clone(), x, y, 1, extra)),
            }
        }
    }
    let bound_text = |name: &str, (lo, hi): Bounds| match (lo, hi) {
        (Some(l), Some(u)) => Some(format!("{l:.2} < {name} <= {u:.2}")),
        (Some(l), None) => Some(format!("{name} > {l:.2}")),
        (None, Some(u)) => Some(format!("{name} <= {u:.2}")),
        (None, None) => None,
    };
    const MAX_RECTS: usize = 8;
    let shown_groups = groups.len().min(MAX_RECTS);
    let rects: Vec<Rect> = groups
        .iter()
        .take(MAX_RECTS)
        .map(|(method, x, y, n, extra)| {
            let proj: Vec<String> = [
                bound_text("meanEntropy", *x),
                bound_text("medianEntropy", *y),
            ]
            .into_iter()
            .flatten()
            .collect();
            let proj = if proj.is_empty() {
                "no bound in this plane".to_string()
            } else {
                proj.join(" and ")
            };
            Rect {
                label: format!(
                    "{method}: {n} anchor{}: {proj}{}",
                    if *n == 1 { "" } else { "s" },
                    if *extra { " (+ std/IQR bounds)" } else { "" }
                ),
                x: *x,
                y: *y,
            }
        })
        .collect();
    if groups.len() > shown_groups {
        other_features = true;
    }
    let anchor_note = match anchors {
        None => "Anchors: not run.".to_string(),
        Some(_) if rects.is_empty() => "No border anchor with output +1.".to_string(),
        Some(_) if other_features => format!("Rectangles: the anchors' bounds on meanEntropy and medianEntropy, anchors with the same bounds in this plane merged (their bounds on the other two features are not drawn){}.", if groups.len() > shown_groups { format!("; the first {shown_groups} of {} rectangles are drawn", groups.len()) } else { String::new() }),
        Some(_) => "Rectangles: the anchors of the border points (each the region of the plane its rule covers).".to_string(),
    };
    plots::region_plane(
        &format!("regions_{}", p.spec.target.name()),
        title,
        &format!(
            "Test points ({}) in the meanEntropy-medianEntropy plane, green = +1, red = −1 (labels as \
             the SVM saw them). Lines: where the SVM score ρ̄ equals each method's ρ_ε (the region is \
             the side with larger score), evaluated on a {N}×{N} grid with stdsEntropy = {m2:.4} and \
             iqrsEntropy = {m3:.4} fixed at their test medians, so a point's colour and side can \
             disagree when its other two features are far from those medians. {anchor_note}",
            p.source
        ),
        &RegionPlane {
            x_name: "meanEntropy",
            y_name: "medianEntropy",
            grid_x: &gx,
            grid_y: &gy,
            score: &score,
            boundaries,
            points: &points,
            rects,
            max_points: 1000,
        },
    )
    .map_err(|e| e.to_string())
}

fn rates_figure(ds: &Dataset, which: SimSet, title: &str) -> std::result::Result<Figure, String> {
    let col = |f: Feature| ds.column(f).ok_or_else(|| format!("dataset has no {f:?}"));
    let (sigma, eta, tau) = (
        col(Feature::SafetyMargin)?,
        col(Feature::Eta)?,
        col(Feature::Tau)?,
    );
    let rows: Vec<usize> = (0..ds.len()).collect();
    let flags = |label: Outcome| -> std::result::Result<Vec<bool>, String> {
        Ok(ds
            .labels(label, LabelMapping::Correct, &rows)
            .map_err(|e| e.to_string())?
            .iter()
            .map(|&v| v < 0)
            .collect())
    };
    let collided = flags(Outcome::Safe)?;
    let deadlocked = if ds.has_counts_for(Outcome::Efficient) {
        Some(flags(Outcome::Efficient)?)
    } else {
        None
    };
    let mut outcomes = vec![PlotOutcome {
        name: "collision (≥ 1 contact step)",
        happened: &collided,
    }];
    if let Some(d) = &deadlocked {
        outcomes.push(PlotOutcome {
            name: "deadlock (≥ 1 agent stuck)",
            happened: d,
        });
    }
    let id = match which {
        SimSet::Deadlock => "rates_deadlock_config",
        _ => "rates_collision_config",
    };
    plots::rates_vs_params(
        id,
        title,
        &format!(
            "Fraction of the {} runs with each event, in 10 equal-width bins of each parameter \
             (σ = safety margin in m, η and τ in s).",
            ds.len()
        ),
        &[
            ("σ, safety margin (m)", sigma),
            ("η (s)", eta),
            ("τ (s)", tau),
        ],
        &outcomes,
        10,
    )
    .map_err(|e| e.to_string())
}

// ---------------------------------------------------------------------------------------------
// Notes

fn gap_notes(published: bool, compat: bool) -> Vec<String> {
    let mut g = vec![
        "Anchors: the explainer is seeded (seed 0, one stream per explained point), the paper's anchor-exp run was not; a border point whose anchor search is close to the threshold can therefore get a different anchor than in the paper's run. Only the border points are explained (the paper explained all 1000 test points, which does not change the border points' anchors).".to_string(),
        "The paper's unions differ from its own anchors in places (spec §13): the collision-PS \"method labels\" are CP labels, the deadlock-CP conjunction was coded as an OR, the behaviour union keeps 3 of the 5 anchors. This run evaluates the anchors it found, as found, so those cells differ by construction.".to_string(),
        "Table 1's behaviour FPR/TNR use TNR 0.7532 in the paper's LaTeX, where its notebook counts give 0.7573 (spec §15): a slip in the paper, so a 0.2-point gap there is expected.".to_string(),
    ];
    if published {
        g.push(if compat {
            "--from-published --compat paper: the SVM / PS / CP rows use the paper's exported SVMs (α, b from its pickles) and its label mapping (a count of exactly 1 stays +1), PS index and numpy CP quantile, so their confusion counts must equal the notebook outputs; the compliant SVM is ours (the paper exported none).".to_string()
        } else {
            "--from-published without --compat paper: correct labels (count > 0 = −1), a libsvm refit of the SVM and the correct PS / CP rules, so the numbers differ from the paper's by design.".to_string()
        });
    } else {
        g.push("Simulated data: runs use navground 0.2.2 semantics (bit-exact with the paper's datasets, run i = seed i), but the train/test/calibration split is a seeded random permutation while the paper's was unseeded, so test sets differ; the SVM is refitted with libsvm (the paper's OSQP solution and its random offset cannot be refitted exactly).".to_string());
        g.push(if compat {
            "--compat paper: the behaviour-parameter baseline uses 3000-step runs, as the paper's data did (spec §13 item 2), and the SVM uses the paper's label mapping (count 1 = safe).".to_string()
        } else {
            "Default: the behaviour baseline uses the same 2000-step runs and split as the topological experiment (a fair comparison; the paper's baseline had 3000-step runs), and labels are correct (count > 0 = −1), so the paper's count-1 rows are labelled differently.".to_string()
        });
    }
    g
}
