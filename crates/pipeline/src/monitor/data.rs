//! The monitor's data: simulated runs with their per-step entropy series and event times.

use crate::error::Result;
use crate::progress::Progress;
use navsim::{ExperimentConfig, RunOutcome, Semantics};
use vocab::Outcome;

/// One run as the monitor sees it: its entropy series (nats, one value per recorded step), the
/// time step (s), and its event time (s) for the label, None when the run has no event.
#[derive(Debug, Clone, PartialEq)]
pub struct MonitoredRun {
    /// The run's seed.
    pub seed: u32,
    /// Per-step persistent entropy (nats).
    pub series: Vec<f64>,
    /// Seconds per step.
    pub time_step: f64,
    /// When the event happened (s from the start), None for a good run.
    pub event: Option<f64>,
}

/// Event times (s) of a run's outcome for `label`: the first collision record (`step` world
/// updates done, so at `step * time_step`), the deadlock onset (the earliest stuck-since time of
/// the agents the paper counts as deadlocked), or the first of both for compliant.
///
/// ```
/// use navsim::{CollisionRecord, RunOutcome, SampledParams};
/// use vocab::Outcome;
/// let o = RunOutcome {
///     seed: 0,
///     params: SampledParams { safety_margin: 0.1, eta: 0.5, tau: 0.5 },
///     steps: 2000,
///     collisions: vec![CollisionRecord { step: 300, i: 1, j: 4 }, CollisionRecord { step: 301, i: 1, j: 4 }],
///     stuck_since: vec![-1.0, 42.5, 180.0, 12.0],
///     deadlocks: 2,
/// };
/// // Collision: step 300 of 0.1 s = 30 s (300 x 0.1 rounds to exactly 30 in f64). Deadlock: agents stuck before 200 - 5 s are 42.5 and
/// // 12 (180 is counted too: 180 < 195), the earliest 12 s. Compliant: the first, 12 s.
/// assert_eq!(pipeline::monitor::events(&o, Outcome::Safe, 0.1, 2000), Some(30.0));
/// assert_eq!(pipeline::monitor::events(&o, Outcome::Efficient, 0.1, 2000), Some(12.0));
/// assert_eq!(pipeline::monitor::events(&o, Outcome::Compliant, 0.1, 2000), Some(12.0));
/// ```
pub fn events(o: &RunOutcome, label: Outcome, time_step: f64, max_steps: u32) -> Option<f64> {
    let collision = o
        .collisions
        .iter()
        .map(|c| c.step)
        .min()
        .map(|s| s as f64 * time_step);
    let t_max = max_steps as f64 * time_step;
    let deadlock = o
        .stuck_since
        .iter()
        .filter(|&&t| navsim::is_deadlocked(t, t_max))
        .map(|&t| t as f64)
        .reduce(f64::min);
    match label {
        Outcome::Safe => collision,
        Outcome::Efficient => deadlock,
        Outcome::Compliant => match (collision, deadlock) {
            (Some(a), Some(b)) => Some(a.min(b)),
            (a, b) => a.or(b),
        },
    }
}

/// Simulates runs `seeds` of `cfg` (in parallel, in seed order) for the monitor.
///
/// ```
/// let mut cfg = navsim::ExperimentConfig::paper_collision();
/// cfg.steps = 30;
/// let runs = pipeline::monitor::simulate_monitored(&cfg, navsim::Semantics::default(), 0..2,
///     vocab::Outcome::Safe, &pipeline::Silent).unwrap();
/// assert_eq!((runs.len(), runs[1].seed, runs[0].series.len()), (2, 1, 30));
/// ```
pub fn simulate_monitored(
    cfg: &ExperimentConfig,
    sem: Semantics,
    seeds: std::ops::Range<u32>,
    label: Outcome,
    progress: &dyn Progress,
) -> Result<Vec<MonitoredRun>> {
    crate::in_memory::per_seed(seeds, progress, |seed| {
        let (o, series, _) = crate::runs::simulate_series(cfg, seed, sem, false)?;
        Ok(MonitoredRun {
            seed,
            series,
            time_step: cfg.time_step as f64,
            event: events(&o, label, cfg.time_step as f64, cfg.steps),
        })
    })
}
