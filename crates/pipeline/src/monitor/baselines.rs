//! The two monitors the entropy monitor is measured against, on the same runs and with the same
//! threshold rule ([`Calibration::threshold`], so every monitor carries the same miss guarantee
//! and they differ in false alarms and lead time):
//!
//! - **min_distance**, the classic safety-distance rule: alarm at the first step whose minimum
//!   distance between two agents' centres (m) is at or below a threshold. It has nothing to fit,
//!   so its threshold is tuned on all the model's non-evaluation runs (training and calibration).
//! - **params**, the a-priori behaviour-parameter region: an RBF-SVM on the z-scored sampled
//!   (σ, η, τ) of the training runs, labelled by their outcome, scores each run before it starts
//!   (time 0); the threshold is calibrated on the calibration runs. An alarm is a run judged
//!   unsafe from its parameters alone, so its lead time is the event's time.

use super::data::MonitoredRun;
use super::fit::{fit_scaled_svm, z_score};
use super::model::Calibration;
use super::scored::{Scored, run_hours};
use crate::error::Result;
use safety::{KernelModel, ScoreModel};
use serde::{Deserialize, Serialize};

/// The behaviour parameters the params baseline reads, in its column order.
pub const PARAM_FEATURES: [&str; 3] = ["safety_margin", "eta", "tau"];

/// The distance rule's calibration (scores are distances in m: larger = safer).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct DistanceBaseline {
    /// Extremes = each run's minimum distance before its event.
    pub calibration: Calibration,
}

/// The behaviour-parameter region.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ParamsBaseline {
    /// Per-parameter (mean, sd) of the training runs.
    pub scale: Vec<(f64, f64)>,
    /// The SVM on the z-scored [`PARAM_FEATURES`] (larger = safer).
    pub svm: KernelModel,
    /// Extremes = the calibration runs' scores.
    pub calibration: Calibration,
}

/// Both baselines of a model (None where it could not be fitted: distance series not recorded,
/// or training runs of a single outcome).
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct Baselines {
    /// The minimum-distance rule.
    pub min_distance: Option<DistanceBaseline>,
    /// The behaviour-parameter region.
    pub params: Option<ParamsBaseline>,
}

impl Baselines {
    /// Fits both on the model's training and calibration runs.
    pub fn fit(train: &[MonitoredRun], calib: &[MonitoredRun]) -> Result<Baselines> {
        let all = || train.iter().chain(calib);
        let min_distance = all()
            .all(|r| r.min_distance.len() == r.series.len())
            .then(|| DistanceBaseline {
                calibration: Calibration::of(&all().map(distance_scored).collect::<Vec<_>>()),
            });
        let y: Vec<i8> = train
            .iter()
            .map(|r| if r.event.is_none() { 1 } else { -1 })
            .collect();
        let params = if y.contains(&1) && y.contains(&-1) {
            let x: Vec<Vec<f64>> = train.iter().map(|r| r.params.to_vec()).collect();
            let names: Vec<String> = PARAM_FEATURES.iter().map(|s| s.to_string()).collect();
            let (scale, svm) = fit_scaled_svm(&x, &y, &names)?;
            let mut b = ParamsBaseline {
                scale,
                svm,
                calibration: Calibration::default(),
            };
            b.calibration = Calibration::of(&calib.iter().map(|r| b.scored(r)).collect::<Vec<_>>());
            Some(b)
        } else {
            None
        };
        Ok(Baselines {
            min_distance,
            params,
        })
    }
}

/// A run's minimum distance per step as scores: value k at time (k + 1) x time step.
///
/// ```
/// let run = pipeline::monitor::MonitoredRun {
///     seed: 0, series: vec![1.0, 1.1], min_distance: vec![0.9, 0.4], params: [0.1, 0.5, 0.5],
///     time_step: 0.1, event: Some(0.2),
/// };
/// let s = pipeline::monitor::distance_scored(&run);
/// assert_eq!(s.scores, vec![(0.1, 0.9), (0.2, 0.4)]);
/// // Only the first step comes strictly before the event at 0.2 s.
/// assert_eq!(s.extreme_before_event(), Some(0.9));
/// ```
pub fn distance_scored(run: &MonitoredRun) -> Scored {
    Scored {
        scores: run
            .min_distance
            .iter()
            .enumerate()
            .map(|(k, &d)| ((k + 1) as f64 * run.time_step, d))
            .collect(),
        event: run.event,
        hours: run_hours(run),
    }
}

impl ParamsBaseline {
    /// The run's score at time 0.
    pub fn scored(&self, run: &MonitoredRun) -> Scored {
        Scored {
            scores: vec![(0.0, self.svm.score(&z_score(&run.params, &self.scale)))],
            event: run.event,
            hours: run_hours(run),
        }
    }
}
