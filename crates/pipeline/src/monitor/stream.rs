//! Replaying a run through the monitor, checkpoint by checkpoint, with the same incremental
//! statistics an online monitor keeps ([`topo::stream::SeriesStream`]), and evaluating a model
//! on runs at a sweep of epsilons.

use super::baselines::distance_scored;
use super::data::MonitoredRun;
use super::model::{MonitorModel, Threshold};
use super::scored::{Evaluation, Scored, evaluate_scored};
use safety::ScoreModel;
use topo::stream::SeriesStream;

/// One checkpoint of a run: the step count so far, the time (s), the features
/// ([`super::CHECKPOINT_FEATURES`] order, unscaled) and the model's score (larger = safer).
#[derive(Debug, Clone, PartialEq)]
pub struct Checkpoint {
    /// Steps seen.
    pub steps: usize,
    /// Simulated seconds so far (steps * time step).
    pub time: f64,
    /// The features.
    pub features: Vec<f64>,
    /// The score; None when the model is not given (feature extraction only).
    pub score: Option<f64>,
}

/// The checkpoint clock over a growing series: push one entropy value per step; every
/// `every_s` seconds (at steps round(j every_s / dt), j >= 1) it returns the checkpoint with the
/// running and windowed statistics of the steps so far. The offline replay ([`checkpoints`]) and
/// the online monitor ([`super::Online`]) both use it, so they give the same features.
#[derive(Debug, Clone)]
pub struct CheckpointClock {
    stream: SeriesStream,
    time_step: f64,
    every_s: f64,
    max_steps: usize,
    j: usize,
    next: usize,
}

impl CheckpointClock {
    /// A clock for steps of `time_step` s, checkpoints every `every_s` s, a window of `window`
    /// steps and runs of `max_steps` steps (the time feature's scale).
    pub fn new(time_step: f64, every_s: f64, window: usize, max_steps: usize) -> Self {
        CheckpointClock {
            stream: SeriesStream::new(window),
            time_step,
            every_s,
            max_steps,
            j: 1,
            next: (every_s / time_step).round().max(1.0) as usize,
        }
    }

    /// Adds the next step's entropy; the checkpoint (without score) when one falls on this step.
    pub fn push(&mut self, value: f64) -> Option<Checkpoint> {
        let s = &mut self.stream;
        s.push(value);
        if s.len() != self.next {
            return None;
        }
        // Both are Some: a value was just pushed.
        let (Some(r), Some(w)) = (s.running(), s.windowed()) else {
            return None;
        };
        let features = vec![
            s.len() as f64 / self.max_steps.max(1) as f64,
            r.mean,
            r.median,
            r.std,
            r.iqr,
            w.mean,
            w.median,
            w.std,
            w.iqr,
        ];
        let c = Checkpoint {
            steps: s.len(),
            time: s.len() as f64 * self.time_step,
            features,
            score: None,
        };
        self.j += 1;
        self.next = ((self.j as f64) * self.every_s / self.time_step).round() as usize;
        Some(c)
    }

    /// Steps pushed so far.
    pub fn steps(&self) -> usize {
        self.stream.len()
    }
}

/// The checkpoints of a whole series ([`CheckpointClock`]), each scored by `model` when given.
pub fn checkpoints(
    series: &[f64],
    time_step: f64,
    every_s: f64,
    window: usize,
    max_steps: usize,
    model: Option<&MonitorModel>,
) -> Vec<Checkpoint> {
    let mut clock = CheckpointClock::new(time_step, every_s, window, max_steps);
    series
        .iter()
        .filter_map(|&v| clock.push(v))
        .map(|mut c| {
            c.score = model.map(|m| m.score(&c.features));
            c
        })
        .collect()
}

impl MonitorModel {
    /// The score of unscaled checkpoint features.
    pub fn score(&self, features: &[f64]) -> f64 {
        let z: Vec<f64> = features
            .iter()
            .zip(&self.scale)
            .map(|(&x, &(m, s))| (x - m) / s)
            .collect();
        self.svm.score(&z)
    }
}

/// A run replayed through a model: its checkpoints, its extreme score before its event (None for
/// a good run, or when no checkpoint came before the event) and the time of the first alarm at
/// `threshold`.
#[derive(Debug, Clone, PartialEq)]
pub struct RunReplay {
    /// The checkpoints with their scores.
    pub checkpoints: Vec<Checkpoint>,
    /// The run's event time (s), None for a good run.
    pub event: Option<f64>,
    /// The minimum score over the checkpoints strictly before the event.
    pub extreme_before_event: Option<f64>,
}

/// Replays `run` through `model`.
pub fn replay(model: &MonitorModel, run: &MonitoredRun) -> RunReplay {
    let checkpoints = checkpoints(
        &run.series,
        run.time_step,
        model.every_s,
        model.window_steps,
        model.max_steps,
        Some(model),
    );
    let extreme_before_event = run.event.and_then(|t| {
        checkpoints
            .iter()
            .filter(|c| c.time < t)
            .filter_map(|c| c.score)
            .reduce(f64::min)
    });
    RunReplay {
        checkpoints,
        event: run.event,
        extreme_before_event,
    }
}

impl RunReplay {
    /// Time (s) of the first checkpoint that alarms at `threshold`.
    pub fn first_alarm(&self, threshold: Threshold) -> Option<f64> {
        self.checkpoints
            .iter()
            .find(|c| c.score.is_some_and(|s| threshold.alarms(s)))
            .map(|c| c.time)
    }
}

/// Evaluates `model` and its baselines on `runs` at each epsilon, each with thresholds from its
/// own calibration: the entropy monitor's rows first, then `min_distance`, then `params` (a
/// baseline the model does not hold is left out).
pub fn evaluate(model: &MonitorModel, runs: &[MonitoredRun], epsilons: &[f64]) -> Vec<Evaluation> {
    use rayon::prelude::*;
    let ours: Vec<Scored> = runs
        .par_iter()
        .map(|r| Scored::of_replay(&replay(model, r), r))
        .collect();
    let mut out = evaluate_scored("entropy", &model.calibration, model.delta, &ours, epsilons);
    drop(ours);
    if let Some(b) = &model.baselines.min_distance {
        let scored: Vec<Scored> = runs.par_iter().map(distance_scored).collect();
        out.extend(evaluate_scored(
            "min_distance",
            &b.calibration,
            model.delta,
            &scored,
            epsilons,
        ));
    }
    if let Some(b) = &model.baselines.params {
        let scored: Vec<Scored> = runs.iter().map(|r| b.scored(r)).collect();
        out.extend(evaluate_scored(
            "params",
            &b.calibration,
            model.delta,
            &scored,
            epsilons,
        ));
    }
    out
}
