//! Fitting a monitor: the SVM on the training runs' checkpoints before their events, then the
//! calibration runs' extreme scores.

use super::data::MonitoredRun;
use super::model::{CHECKPOINT_FEATURES, Calibration, MODEL_FORMAT, MODEL_VERSION, MonitorModel};
use super::stream::{checkpoints, replay};
use crate::error::{Error, Result};

/// What to fit.
#[derive(Debug, Clone)]
pub struct FitRequest<'a> {
    /// Runs the SVM learns from.
    pub train: &'a [MonitoredRun],
    /// Runs the threshold is calibrated on (disjoint from `train`).
    pub calib: &'a [MonitoredRun],
    /// safe, efficient or compliant.
    pub label: vocab::Outcome,
    /// Seconds between checkpoints (> 0).
    pub every_s: f64,
    /// Steps in the sliding window (>= 1).
    pub window_steps: usize,
    /// Steps of a whole run.
    pub max_steps: usize,
    /// The miss rate the model is fitted for (0 < eps < 1).
    pub epsilon: f64,
    /// Confidence parameter of the threshold (0 < delta < 1).
    pub delta: f64,
    /// At most this many training checkpoints (evenly strided, deterministic) go to the SVM.
    pub max_rows: usize,
    /// The experiment's YAML and semantics, recorded in the model.
    pub experiment_yaml: String,
    /// navground semantics name.
    pub semantics: String,
}

/// Fits and calibrates a monitor. The SVM: RBF on z-scored features, gamma = 1 / (number of
/// features) (scikit-learn's "scale" on standardised data), C = 1, the bad class weighted by
/// good / bad training rows (balanced).
pub fn fit(req: &FitRequest) -> Result<MonitorModel> {
    check_options(req.epsilon, req.delta, req.every_s, req.window_steps)?;
    let Some(dt) = req.train.first().map(|r| r.time_step) else {
        return Err(Error::BadInput("no training run".into()));
    };
    let mut x = Vec::new();
    let mut y = Vec::new();
    for run in req.train {
        let good = run.event.is_none();
        for c in checkpoints(
            &run.series,
            dt,
            req.every_s,
            req.window_steps,
            req.max_steps,
            None,
        ) {
            if run.event.is_some_and(|t| c.time >= t) {
                break;
            }
            x.push(c.features);
            y.push(if good { 1i8 } else { -1 });
        }
    }
    if x.len() > req.max_rows {
        let stride = x.len().div_ceil(req.max_rows);
        x = x.into_iter().step_by(stride).collect();
        y = y.into_iter().step_by(stride).collect();
    }
    let (n_pos, n_neg) = (
        y.iter().filter(|&&v| v > 0).count(),
        y.iter().filter(|&&v| v < 0).count(),
    );
    if n_pos == 0 || n_neg == 0 {
        return Err(Error::BadInput(format!(
            "the training runs give {n_pos} checkpoints of good runs and {n_neg} of runs before their {} event; expected both (more runs, or a config where events happen)",
            req.label.name()
        )));
    }
    let nf = CHECKPOINT_FEATURES.len();
    let scale: Vec<(f64, f64)> = (0..nf)
        .map(|j| {
            let col: Vec<f64> = x.iter().map(|r| r[j]).collect();
            let (mean, sd) = vocab::numpy::mean_std(&col);
            (mean, if sd > 0.0 { sd } else { 1.0 })
        })
        .collect();
    let z: Vec<Vec<f64>> = x
        .iter()
        .map(|r| {
            r.iter()
                .zip(&scale)
                .map(|(&v, &(m, s))| (v - m) / s)
                .collect()
        })
        .collect();
    let params = safety::SvmParams::Plain {
        c: 1.0,
        gamma: 1.0 / nf as f64,
        weight_pos: 1.0,
        weight_neg: n_pos as f64 / n_neg as f64,
    };
    let names: Vec<String> = CHECKPOINT_FEATURES.iter().map(|s| s.to_string()).collect();
    let svm = safety::fit_svm(&z, &y, &names, &params, &safety::SolverOptions::default())
        .map_err(Error::bad_input)?;
    let mut model = MonitorModel {
        format: MODEL_FORMAT.into(),
        version: MODEL_VERSION,
        label: req.label.name().to_string(),
        every_s: req.every_s,
        window_steps: req.window_steps,
        time_step: dt,
        max_steps: req.max_steps,
        features: names,
        scale,
        svm,
        calibration: Calibration {
            n_good: 0,
            bad_extremes: Vec::new(),
        },
        epsilon: req.epsilon,
        delta: req.delta,
        experiment_yaml: req.experiment_yaml.clone(),
        semantics: req.semantics.clone(),
        train_seeds: seed_range(req.train),
        calib_seeds: seed_range(req.calib),
    };
    use rayon::prelude::*;
    let replays: Vec<_> = req.calib.par_iter().map(|r| replay(&model, r)).collect();
    for r in replays {
        match r.event {
            None => model.calibration.n_good += 1,
            Some(_) => model.calibration.bad_extremes.push(r.extreme_before_event),
        }
    }
    Ok(model)
}

/// The options' ranges: 0 < epsilon, delta < 1, every > 0 s, window >= 1 step.
pub fn check_options(epsilon: f64, delta: f64, every_s: f64, window_steps: usize) -> Result<()> {
    crate::data::check_open_unit("epsilon", epsilon)?;
    crate::data::check_open_unit("delta", delta)?;
    if !(every_s.is_finite() && every_s > 0.0) {
        return Err(Error::BadInput(format!(
            "--every {every_s}: expected a positive number of seconds"
        )));
    }
    if window_steps == 0 {
        return Err(Error::BadInput("--window must be at least 1 step".into()));
    }
    Ok(())
}

fn seed_range(runs: &[MonitoredRun]) -> (u32, u32) {
    let lo = runs.iter().map(|r| r.seed).min().unwrap_or(0);
    let hi = runs.iter().map(|r| r.seed + 1).max().unwrap_or(0);
    (lo, hi)
}
