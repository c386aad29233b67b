//! Fitting a monitor: the SVM on the training runs' checkpoints before their events, then the
//! calibration runs' extreme scores.

use super::baselines::Baselines;
use super::data::MonitoredRun;
use super::model::{CHECKPOINT_FEATURES, Calibration, MODEL_FORMAT, MODEL_VERSION, MonitorModel};
use super::scored::Scored;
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

/// Fits and calibrates a monitor (an RBF-SVM on the z-scored training checkpoints before each
/// run's event, the threshold's extremes from the calibration runs) and its two baselines
/// ([`Baselines::fit`]).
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
    let names: Vec<String> = CHECKPOINT_FEATURES.iter().map(|s| s.to_string()).collect();
    let (scale, svm) = fit_scaled_svm(&x, &y, &names)?;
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
        calibration: Calibration::default(),
        baselines: Baselines::default(),
        epsilon: req.epsilon,
        delta: req.delta,
        experiment_yaml: req.experiment_yaml.clone(),
        semantics: req.semantics.clone(),
        train_seeds: seed_range(req.train),
        calib_seeds: seed_range(req.calib),
    };
    use rayon::prelude::*;
    let scored: Vec<Scored> = req
        .calib
        .par_iter()
        .map(|r| Scored::of_replay(&replay(&model, r), r))
        .collect();
    model.calibration = Calibration::of(&scored);
    model.baselines = Baselines::fit(req.train, req.calib)?;
    Ok(model)
}

/// An RBF-SVM on z-scored rows: the per-column (mean, sd) of `x` (sd 1 for a constant column)
/// and the model, gamma = 1 / columns (scikit-learn's "scale" on standardised data), C = 1, the
/// bad class (-1) weighted by good / bad rows (balanced). `y` holds +1 (good) and -1 (bad), both
/// present.
pub(super) fn fit_scaled_svm(
    x: &[Vec<f64>],
    y: &[i8],
    names: &[String],
) -> Result<(Vec<(f64, f64)>, safety::KernelModel)> {
    let nf = names.len();
    let (n_pos, n_neg) = (
        y.iter().filter(|&&v| v > 0).count(),
        y.iter().filter(|&&v| v < 0).count(),
    );
    let scale: Vec<(f64, f64)> = (0..nf)
        .map(|j| {
            let col: Vec<f64> = x.iter().map(|r| r[j]).collect();
            let (mean, sd) = vocab::numpy::mean_std(&col);
            (mean, if sd > 0.0 { sd } else { 1.0 })
        })
        .collect();
    let z: Vec<Vec<f64>> = x.iter().map(|r| z_score(r, &scale)).collect();
    let params = safety::SvmParams::Plain {
        c: 1.0,
        gamma: 1.0 / nf as f64,
        weight_pos: 1.0,
        weight_neg: n_pos as f64 / n_neg.max(1) as f64,
    };
    let svm = safety::fit_svm(&z, y, names, &params, &safety::SolverOptions::default())
        .map_err(Error::bad_input)?;
    Ok((scale, svm))
}

/// `(x - mean) / sd` per column.
pub(super) fn z_score(x: &[f64], scale: &[(f64, f64)]) -> Vec<f64> {
    x.iter()
        .zip(scale)
        .map(|(&v, &(m, s))| (v - m) / s)
        .collect()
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
