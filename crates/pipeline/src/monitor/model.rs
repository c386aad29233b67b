//! The monitor's model directory format: `model.json`, versioned, holding the scaler, the SVM,
//! the calibration runs' extreme scores (so an evaluation can sweep epsilon without refitting)
//! and the two baselines. Version 1 had no baselines; version 2 reads only version 2.

use crate::error::{Error, Result};
use safety::KernelModel;
use serde::{Deserialize, Serialize};
use std::path::Path;

/// `format` of a monitor model.
pub const MODEL_FORMAT: &str = "toposafe-monitor";
/// `version` this build reads and writes.
pub const MODEL_VERSION: u32 = 2;

/// The features of a checkpoint, in the model's column order (times in s, entropies in nats).
pub const CHECKPOINT_FEATURES: [&str; 9] = [
    "time_fraction",
    "mean_entropy",
    "median_entropy",
    "std_entropy",
    "iqr_entropy",
    "window_mean_entropy",
    "window_median_entropy",
    "window_std_entropy",
    "window_iqr_entropy",
];

/// The calibration runs' extreme scores: for each run with an event, the minimum score over its
/// checkpoints before the event (None: its event came before the first checkpoint, a miss
/// whatever the threshold); runs without event cannot be missed and are only counted.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct Calibration {
    /// Calibration runs with no event.
    pub n_good: usize,
    /// Extreme score of each calibration run with an event.
    pub bad_extremes: Vec<Option<f64>>,
}

/// The alarm threshold for a target miss rate: alarm at a checkpoint when score <= threshold.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Threshold {
    /// No alarm is needed: enough calibration runs have no event.
    Never,
    /// Alarm when the score is <= this value.
    At(f64),
    /// Too few calibration runs for eps (or too many unavoidable misses): alarm at once.
    Always,
}

impl Calibration {
    /// Calibration runs.
    pub fn n(&self) -> usize {
        self.n_good + self.bad_extremes.len()
    }

    /// The threshold for miss rate `epsilon` at confidence 1 - `delta` (probabilistic scaling's
    /// binomial rule on the extreme scores): sort the n calibration runs' extremes from the worst
    /// (unavoidable misses, +inf) to the best (runs without event, -inf) and take the r-th worst,
    /// r = the largest with BinomialCDF(r - 1; n, eps) <= delta; at most r - 1 calibration runs
    /// are missed (extreme strictly above it) and, with probability >= 1 - delta over the
    /// calibration draw, a new run is missed with probability <= eps. When even r = 1 fails (too
    /// few runs) or the r-th worst is an unavoidable miss: alarm always.
    ///
    /// ```
    /// use pipeline::monitor::{Calibration, Threshold};
    /// // 60 good runs and 40 with events: extremes 0.00, -0.01, ..., -0.38 and 2 unavoidable.
    /// let mut bad: Vec<Option<f64>> = (0..38).map(|i| Some(-(i as f64) / 100.0)).collect();
    /// bad.extend([None, None]);
    /// let c = Calibration { n_good: 60, bad_extremes: bad };
    /// // Binomial(100, 0.2): CDF(13) = 0.0469 <= 0.05 < CDF(14) = 0.0804, so r = 14 (hand
    /// // calculation with the binomial pmf).
    /// assert_eq!(safety::scaling::binomial_index(100, 0.2, 0.05).unwrap(), 14);
    /// // Worst first: 2 unavoidable, then 0.00, -0.01, ...: the 14th worst is -0.11.
    /// assert_eq!(c.threshold(0.2, 0.05), Threshold::At(-0.11));
    /// // 100 runs are too few for eps 0.01 at delta 0.05 (0.99^100 = 0.37 > 0.05): alarm always.
    /// assert_eq!(c.threshold(0.01, 0.05), Threshold::Always);
    /// // eps 0.5: r exceeds the 40 runs with events: no alarm is needed.
    /// assert_eq!(c.threshold(0.5, 0.05), Threshold::Never);
    /// ```
    pub fn threshold(&self, epsilon: f64, delta: f64) -> Threshold {
        let Ok(r) = safety::scaling::binomial_index(self.n(), epsilon, delta) else {
            return Threshold::Always;
        };
        let unavoidable = self.bad_extremes.iter().filter(|v| v.is_none()).count();
        if r <= unavoidable {
            return Threshold::Always;
        }
        let mut finite: Vec<f64> = self.bad_extremes.iter().flatten().copied().collect();
        finite.sort_by(|a, b| b.total_cmp(a));
        match finite.get(r - unavoidable - 1) {
            Some(&v) => Threshold::At(v),
            None => Threshold::Never,
        }
    }
}

impl Threshold {
    /// True when a checkpoint with `score` raises the alarm.
    pub fn alarms(self, score: f64) -> bool {
        match self {
            Threshold::Never => false,
            Threshold::At(t) => score <= t,
            Threshold::Always => true,
        }
    }
}

/// A fitted monitor (`model.json`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct MonitorModel {
    /// [`MODEL_FORMAT`].
    pub format: String,
    /// [`MODEL_VERSION`].
    pub version: u32,
    /// The label whose bad outcome is the event: safe, efficient or compliant.
    pub label: String,
    /// Seconds between checkpoints.
    pub every_s: f64,
    /// Steps in the sliding window.
    pub window_steps: usize,
    /// Seconds per step of the runs it was fitted on.
    pub time_step: f64,
    /// Steps of a whole run (T_max / time_step).
    pub max_steps: usize,
    /// [`CHECKPOINT_FEATURES`].
    pub features: Vec<String>,
    /// Per-feature mean and standard deviation of the training rows (the SVM sees z-scores).
    pub scale: Vec<(f64, f64)>,
    /// The SVM on the scaled features (score larger = safer).
    pub svm: KernelModel,
    /// The calibration runs' extreme scores.
    pub calibration: Calibration,
    /// The baselines fitted on the same runs (version 2).
    pub baselines: super::baselines::Baselines,
    /// The epsilon the model was fitted for (an evaluation may sweep others).
    pub epsilon: f64,
    /// Confidence parameter of the threshold: the miss guarantee holds with probability
    /// >= 1 - delta over the calibration runs.
    pub delta: f64,
    /// The experiment's YAML (what fresh evaluation runs are drawn from) and its semantics.
    pub experiment_yaml: String,
    /// navground semantics of the runs.
    pub semantics: String,
    /// Seeds of the training and calibration runs.
    pub train_seeds: (u32, u32),
    /// Seeds of the calibration runs.
    pub calib_seeds: (u32, u32),
}

impl MonitorModel {
    /// `model.json`'s text (pretty JSON, a final newline).
    pub fn to_json(&self) -> Result<String> {
        let mut json = serde_json::to_string_pretty(self)
            .map_err(|e| Error::Internal(format!("writing the model: {e}")))?;
        json.push('\n');
        Ok(json)
    }

    /// Writes `dir/model.json` (refused if `dir` holds other files unless `force`, replaced only
    /// once complete: [`crate::outdir::write_result`]).
    pub fn save(&self, dir: &Path, force: bool) -> Result<()> {
        let json = self.to_json()?;
        crate::outdir::write_result(dir, force, &["model.json"], || {
            Ok(vec![("model.json", json.into_bytes())])
        })
    }

    /// Reads `dir/model.json`, refusing another format, version or feature list.
    pub fn load(dir: &Path) -> Result<MonitorModel> {
        let path = dir.join("model.json");
        let text = crate::inputs::read_text(&path, crate::inputs::InputKind::Binary)?;
        let value: serde_json::Value = serde_json::from_str(&text)
            .map_err(|e| Error::BadInput(format!("{}: not JSON: {e}", path.display())))?;
        let format = value.get("format").and_then(|v| v.as_str()).unwrap_or("");
        let version = value.get("version").and_then(|v| v.as_u64()).unwrap_or(0);
        if format != MODEL_FORMAT || version != MODEL_VERSION as u64 {
            return Err(Error::BadInput(format!(
                "{}: format {format:?} version {version}; expected a {MODEL_FORMAT} model of version {MODEL_VERSION} (refit it with this toposafe)",
                path.display()
            )));
        }
        let model: MonitorModel = serde_json::from_value(value)
            .map_err(|e| Error::BadInput(format!("{}: {e}", path.display())))?;
        if model.features != CHECKPOINT_FEATURES {
            return Err(Error::BadInput(format!(
                "{}: features {:?}; expected {:?}",
                path.display(),
                model.features,
                CHECKPOINT_FEATURES
            )));
        }
        Ok(model)
    }
}
