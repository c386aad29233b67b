//! The monitor online: positions in, one step at a time, checkpoints and alarms out. The per-step
//! entropy is the simulator's own computation (the paper's options on the positions as f64), the
//! statistics the [`CheckpointClock`] the offline replay uses, so a run streamed here gives the
//! same scores as [`super::replay`] of the same run.

use super::model::{MonitorModel, Threshold};
use super::regions::StreamRegions;
use super::stream::{Checkpoint, CheckpointClock};
use crate::error::{Error, Result};
use std::borrow::Borrow;

/// What one streamed step produced: a checkpoint (with its score and whether it alarms), and
/// whether this is the first alarm of the run.
#[derive(Debug, Clone, PartialEq)]
pub struct OnlineRecord {
    /// The checkpoint, scored.
    pub checkpoint: Checkpoint,
    /// The checkpoint's score is at or below the threshold.
    pub alarm: bool,
    /// It is the run's first alarm (the state changed).
    pub first_alarm: bool,
    /// Inside (true) or outside each followed region ([`Online::with_regions`]), by method.
    pub regions: Vec<(String, bool)>,
    /// The regions whose membership changed since the previous checkpoint (none at the first).
    pub region_changes: Vec<(String, bool)>,
}

/// A running monitor for one run.
///
/// ```
/// use pipeline::monitor::{FitRequest, Online, fit, simulate_monitored};
/// let mut cfg = navsim::ExperimentConfig::paper_collision();
/// cfg.steps = 400;
/// let sem = navsim::Semantics::default();
/// let runs = simulate_monitored(&cfg, sem, 0..80, vocab::Outcome::Safe, &pipeline::Silent).unwrap();
/// let model = fit(&FitRequest {
///     train: &runs[..50], calib: &runs[50..], label: vocab::Outcome::Safe, every_s: 5.0,
///     window_steps: 30, max_steps: 400, epsilon: 0.3, delta: 0.1, max_rows: 2000,
///     experiment_yaml: String::new(), semantics: sem.to_string(),
/// }).unwrap();
/// // Stream run 90 step by step: a checkpoint every 50 steps of 0.1 s.
/// let (_, _, pos) = pipeline::runs::simulate_series(&cfg, 90, sem, true).unwrap();
/// let pos = pos.unwrap();
/// let mut online = Online::new(&model, None).unwrap();
/// let mut records = Vec::new();
/// for k in 0..pos.steps() {
///     let step: Vec<[f64; 2]> = pos.step(k).iter().map(|p| [p[0] as f64, p[1] as f64]).collect();
///     records.extend(online.push_step(&step).unwrap());
/// }
/// assert_eq!(records.len(), 8);
/// assert_eq!(records[0].checkpoint.steps, 50);
/// ```
///
/// `M` is how the monitor holds its model: `&MonitorModel` (a borrow, as above) or an owned
/// handle such as `Arc<MonitorModel>` (the Python package's).
#[derive(Debug, Clone)]
pub struct Online<M: Borrow<MonitorModel>> {
    model: M,
    threshold: Threshold,
    clock: CheckpointClock,
    entropy: topo::EntropyWorkspace,
    agents: Option<usize>,
    alarmed: bool,
    regions: Option<StreamRegions>,
    last_inside: Option<Vec<(String, bool)>>,
}

impl<M: Borrow<MonitorModel>> Online<M> {
    /// A monitor of `model` with its threshold for `epsilon` (the model's own when None).
    pub fn new(model: M, epsilon: Option<f64>) -> Result<Self> {
        let m = model.borrow();
        let eps = epsilon.unwrap_or(m.epsilon);
        crate::data::check_open_unit("epsilon", eps)?;
        let threshold = m.calibration.threshold(eps, m.delta);
        let clock = CheckpointClock::new(m.time_step, m.every_s, m.window_steps, m.max_steps);
        Ok(Online {
            model,
            threshold,
            clock,
            entropy: topo::EntropyWorkspace::new(),
            agents: None,
            alarmed: false,
            regions: None,
            last_inside: None,
        })
    }

    /// Also follows the safety regions of a `toposafe regions` output: each record says whether
    /// the running statistics are inside each region, and which ones changed.
    pub fn with_regions(mut self, regions: StreamRegions) -> Self {
        self.regions = Some(regions);
        self
    }

    /// The alarm threshold in use; [`Threshold::Always`] means the model's calibration could not
    /// certify the epsilon (every checkpoint alarms, no miss guarantee).
    pub fn threshold(&self) -> Threshold {
        self.threshold
    }

    /// Steps seen so far (the next step's expected number).
    pub fn steps(&self) -> usize {
        self.clock.steps()
    }

    /// The next step's agent positions (m); the record when a checkpoint falls on it. Errors: a
    /// step with a different number of agents than the first, or a non-finite coordinate.
    pub fn push_step(&mut self, points: &[[f64; 2]]) -> Result<Option<OnlineRecord>> {
        let step = self.steps();
        match self.agents {
            None if points.is_empty() => {
                return Err(Error::BadInput(format!("step {step}: no agent")));
            }
            None => self.agents = Some(points.len()),
            Some(n) if n != points.len() => {
                return Err(Error::BadInput(format!(
                    "step {step}: {} agents; expected {n} as in step 0",
                    points.len()
                )));
            }
            Some(_) => {}
        }
        if let Some((i, _)) = points
            .iter()
            .enumerate()
            .find(|(_, p)| !(p[0].is_finite() && p[1].is_finite()))
        {
            return Err(Error::BadInput(format!(
                "step {step}: agent {i}: position not finite; expected finite x, y in m"
            )));
        }
        let pe = self
            .entropy
            .persistent_entropy(points, &topo::EntropyOptions::paper());
        let Some(mut c) = self.clock.push(pe) else {
            return Ok(None);
        };
        let score = self.model.borrow().score(&c.features);
        c.score = Some(score);
        let alarm = self.threshold.alarms(score);
        let first_alarm = alarm && !self.alarmed;
        self.alarmed |= alarm;
        let regions = match &self.regions {
            Some(r) => r.inside(&[c.features[1], c.features[2], c.features[3], c.features[4]]),
            None => Vec::new(),
        };
        let region_changes = match &self.last_inside {
            Some(last) => regions
                .iter()
                .zip(last)
                .filter(|(now, before)| now.1 != before.1)
                .map(|(now, _)| now.clone())
                .collect(),
            None => Vec::new(),
        };
        self.last_inside = Some(regions.clone());
        Ok(Some(OnlineRecord {
            checkpoint: c,
            alarm,
            first_alarm,
            regions,
            region_changes,
        }))
    }
}
