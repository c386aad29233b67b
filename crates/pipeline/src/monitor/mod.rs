//! The online safety monitor (beyond the paper): while a run goes on, score the statistics of its
//! entropy series so far at checkpoints and raise an alarm at the first checkpoint whose score
//! falls to a threshold calibrated so that P(the run has an event and no alarm fired before it)
//! <= epsilon over runs drawn like the calibration runs.
//!
//! Events (hindsight labels from the recorded run, [`events`]): a collision at its first
//! collision record; a deadlock (the paper's: an agent stuck since before T_max - 5 s and still
//! stuck at the end) at its onset, the earliest stuck-since time of the deadlocked agents;
//! "compliant" = the first of both. +1 = the good outcome, as everywhere.
//!
//! Model ([`fit`]): one RBF-SVM over (checkpoint time / T_max, running mean / median / std / IQR,
//! windowed mean / median / std / IQR) fitted on the checkpoints of training runs that come
//! before the run's event (after it an alarm is too late), labelled by the run's outcome. Its
//! score is larger = safer. Calibration: for each calibration run, its extreme score m = the
//! minimum over the checkpoints before its event (a run without event cannot be missed: m = -inf;
//! a run whose event precedes every checkpoint: m = +inf, a miss whatever the threshold); the
//! threshold is the r-th largest m with probabilistic scaling's binomial rank r (the largest with
//! BinomialCDF(r - 1; n, eps) <= delta), so that with probability >= 1 - delta over the
//! calibration runs a new run is missed (m > threshold) with probability <= eps. (The split-
//! conformal rank holds only on average over calibration sets: measured on 300 calibration runs,
//! one set gave a 9.7 % miss rate on itself and 14 % on fresh runs at eps 0.1.) With too few
//! calibration runs for eps the threshold is +inf: every run alarms at its first checkpoint.

mod baselines;
mod data;
mod experiment;
mod fit;
mod input;
pub mod model;
mod online;
mod recorded;
mod regions;
mod scored;
mod stream;

pub use baselines::{Baselines, DistanceBaseline, PARAM_FEATURES, ParamsBaseline, distance_scored};
pub use data::{MonitoredRun, events, min_pair_distance, simulate_monitored};
pub use experiment::{
    DatasetFit, ExperimentFit, evaluate_dataset, evaluate_experiment, fit_dataset, fit_experiment,
};
pub use fit::{FitRequest, fit};
pub use input::{MAX_LINE, StepReader};
pub use model::{
    CHECKPOINT_FEATURES, Calibration, MODEL_FORMAT, MODEL_VERSION, MonitorModel, Threshold,
};
pub use online::{Online, OnlineRecord};
pub use recorded::{Recorded, RecordedDir, load_recorded, open_recorded};
pub use regions::{REGION_FEATURES, StreamRegions};
pub use scored::{Evaluation, Scored, evaluate_scored, evaluations_csv};
pub use stream::{Checkpoint, CheckpointClock, RunReplay, checkpoints, evaluate, replay};
