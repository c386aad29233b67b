//! The monitor on a navground experiment: fit on its simulated runs, evaluate on fresh ones.

use super::data::simulate_monitored;
use super::fit::{FitRequest, fit};
use super::model::MonitorModel;
use super::scored::Evaluation;
use super::stream::evaluate;
use crate::error::{Error, Result};
use crate::progress::Progress;
use crate::runs::{ConfigSource, Overrides, load_experiment};
use vocab::Outcome;

/// Options of `toposafe monitor fit`.
#[derive(Debug, Clone)]
pub struct ExperimentFit {
    /// The experiment (its `steps` set the run length; runs and run_index are ignored).
    pub source: ConfigSource,
    /// Maximal steps per run (overrides the config's).
    pub steps: Option<u32>,
    /// Simulator semantics (None: the config's, else navground-0.2).
    pub semantics: Option<navsim::Semantics>,
    /// The label whose bad outcome is the event.
    pub label: Outcome,
    /// Training runs (seeds 0..train).
    pub train: u32,
    /// Calibration runs (seeds train..train+calib).
    pub calib: u32,
    /// Seconds between checkpoints.
    pub every_s: f64,
    /// Steps of the sliding window.
    pub window_steps: usize,
    /// Target miss rate.
    pub epsilon: f64,
    /// Confidence parameter of the threshold.
    pub delta: f64,
}

/// Simulates the training and calibration runs of `opts` and fits the monitor.
pub fn fit_experiment(opts: &ExperimentFit, progress: &dyn Progress) -> Result<MonitorModel> {
    super::fit::check_options(opts.epsilon, opts.delta, opts.every_s, opts.window_steps)?;
    if opts.train < 2 || opts.calib < 1 {
        return Err(Error::BadInput(format!(
            "--train {} --calib {}: expected at least 2 training runs and 1 calibration run",
            opts.train, opts.calib
        )));
    }
    let over = Overrides {
        runs: Some(1),
        run_index: Some(0),
        steps: opts.steps,
        // The monitor fits only what toposafe simulates as navground would.
        allow_unsupported: false,
    };
    let e = load_experiment(&opts.source, over)?;
    let sem = opts.semantics.or(e.config.semantics).unwrap_or_default();
    let end = opts
        .train
        .checked_add(opts.calib)
        .ok_or_else(|| Error::BadInput("--train + --calib exceeds the 32-bit seed range".into()))?;
    let runs = simulate_monitored(&e.config, sem, 0..end, opts.label, progress)?;
    let (train, calib) = runs.split_at(opts.train as usize);
    fit(&FitRequest {
        train,
        calib,
        label: opts.label,
        every_s: opts.every_s,
        window_steps: opts.window_steps,
        max_steps: e.config.steps as usize,
        epsilon: opts.epsilon,
        delta: opts.delta,
        max_rows: 6000,
        experiment_yaml: e.yaml.clone(),
        semantics: sem.to_string(),
    })
    .map(|mut m| {
        if let Some(s) = opts.steps {
            m.experiment_yaml = format!("# steps overridden to {s}\n{}", m.experiment_yaml);
        }
        m
    })
}

/// Evaluates `model` on `runs` fresh runs of its own experiment (seeds `run_index..`, which should
/// not overlap its training and calibration seeds) at each epsilon.
pub fn evaluate_experiment(
    model: &MonitorModel,
    runs: u32,
    run_index: u32,
    epsilons: &[f64],
    progress: &dyn Progress,
) -> Result<Vec<Evaluation>> {
    for &eps in epsilons {
        crate::data::check_open_unit("epsilon", eps)?;
    }
    let (lo, hi) = (model.train_seeds.0, model.calib_seeds.1);
    let end = run_index.checked_add(runs).ok_or_else(|| {
        Error::BadInput("--run-index + --runs exceeds the 32-bit seed range".into())
    })?;
    if run_index < hi && end > lo {
        return Err(Error::BadInput(format!(
            "--run-index {run_index} --runs {runs} overlaps the model's training and calibration seeds {lo}..{hi}; evaluate on fresh runs (e.g. --run-index {hi})"
        )));
    }
    let (mut cfg, _) = navsim::parse(&model.experiment_yaml)
        .map_err(|e| Error::BadInput(format!("the model's experiment: {e}")))?;
    cfg.steps = model.max_steps as u32;
    let sem: navsim::Semantics = model
        .semantics
        .parse()
        .map_err(|e: String| Error::BadInput(format!("the model's semantics: {e}")))?;
    let label = Outcome::from_name(&model.label)
        .ok_or_else(|| Error::BadInput(format!("the model's label {:?}", model.label)))?;
    let fresh = simulate_monitored(&cfg, sem, run_index..end, label, progress)?;
    Ok(evaluate(model, &fresh, epsilons))
}

/// Options of `toposafe monitor fit --dataset DIR`: recorded runs instead of simulated ones.
#[derive(Debug, Clone)]
pub struct DatasetFit {
    /// A `simulate --record-positions` run directory.
    pub dir: std::path::PathBuf,
    /// The label whose bad outcome is the event.
    pub label: Outcome,
    /// The first `train` runs (in seed order) train, the rest calibrate (None: half, rounded
    /// down).
    pub train: Option<u32>,
    /// Seconds between checkpoints.
    pub every_s: f64,
    /// Steps of the sliding window.
    pub window_steps: usize,
    /// Target miss rate.
    pub epsilon: f64,
    /// Confidence parameter of the threshold.
    pub delta: f64,
}

/// Fits the monitor on recorded runs: the same model as [`fit_experiment`] on the same
/// experiment and seeds, without simulating.
pub fn fit_dataset(opts: &DatasetFit, progress: &dyn Progress) -> Result<MonitorModel> {
    super::fit::check_options(opts.epsilon, opts.delta, opts.every_s, opts.window_steps)?;
    let rec = super::recorded::load_recorded(&opts.dir, opts.label, progress)?;
    let n = rec.runs.len();
    let train = opts.train.map_or(n / 2, |t| t as usize);
    if train < 2 || n < train + 1 {
        return Err(Error::BadInput(format!(
            "{}: {n} recorded runs, --train {train}: expected at least 2 training runs and 1 calibration run after them",
            opts.dir.display()
        )));
    }
    let (train, calib) = rec.runs.split_at(train);
    let (yaml_cfg, _) = navsim::parse(&rec.experiment_yaml)
        .map_err(|e| Error::BadInput(format!("{}: config.yaml: {e}", opts.dir.display())))?;
    let mut yaml = rec.experiment_yaml.clone();
    if yaml_cfg.steps != rec.config.steps {
        yaml = format!("# steps overridden to {}\n{yaml}", rec.config.steps);
    }
    fit(&FitRequest {
        train,
        calib,
        label: opts.label,
        every_s: opts.every_s,
        window_steps: opts.window_steps,
        max_steps: rec.config.steps as usize,
        epsilon: opts.epsilon,
        delta: opts.delta,
        max_rows: 6000,
        experiment_yaml: yaml,
        semantics: rec.semantics.to_string(),
    })
}

/// Evaluates `model` on the recorded runs of `dir` (all of them). Refused: runs of another
/// time step or length than the model's, and, when they are of the model's own experiment,
/// seeds it was trained or calibrated on.
pub fn evaluate_dataset(
    model: &MonitorModel,
    dir: &std::path::Path,
    epsilons: &[f64],
    progress: &dyn Progress,
) -> Result<Vec<Evaluation>> {
    for &eps in epsilons {
        crate::data::check_open_unit("epsilon", eps)?;
    }
    let label = Outcome::from_name(&model.label)
        .ok_or_else(|| Error::BadInput(format!("the model's label {:?}", model.label)))?;
    let rec = super::recorded::open_recorded(dir)?;
    if rec.config.time_step as f64 != model.time_step
        || rec.config.steps as usize != model.max_steps
    {
        return Err(Error::BadInput(format!(
            "{}: runs of {} steps of {} s; the model is for {} steps of {} s",
            dir.display(),
            rec.config.steps,
            rec.config.time_step,
            model.max_steps,
            model.time_step
        )));
    }
    let same_experiment = navsim::parse(&model.experiment_yaml)
        .map(|(mut c, _)| {
            c.steps = model.max_steps as u32;
            c == rec.config && model.semantics == rec.semantics.to_string()
        })
        .unwrap_or(false);
    let (lo, hi) = (model.train_seeds.0, model.calib_seeds.1);
    if let Some(seed) = rec
        .seeds
        .iter()
        .find(|&&s| same_experiment && (lo..hi).contains(&s))
    {
        return Err(Error::BadInput(format!(
            "{}: run {seed} is one of the model's training and calibration seeds {lo}..{hi}; evaluate on other runs",
            dir.display(),
        )));
    }
    let rec = rec.load(label, progress)?;
    Ok(evaluate(model, &rec.runs, epsilons))
}
