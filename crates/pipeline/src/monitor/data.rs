//! The monitor's data: simulated runs with their per-step entropy series and event times.

use crate::error::Result;
use crate::progress::Progress;
use navsim::{ExperimentConfig, RunOutcome, Semantics};
use vocab::Outcome;

/// One run as the monitor sees it: its entropy series (nats, one value per recorded step), the
/// time step (s), and its event time (s) for the label, None when the run has no event; for the
/// baselines also its per-step minimum pairwise distance and its behaviour parameters.
#[derive(Debug, Clone, PartialEq)]
pub struct MonitoredRun {
    /// The run's seed.
    pub seed: u32,
    /// Per-step persistent entropy (nats); value k is the state after k + 1 updates.
    pub series: Vec<f64>,
    /// Per-step minimum distance (m) between two agents' centres, aligned with `series` (empty
    /// when not recorded: the distance baseline then cannot be fitted or evaluated).
    pub min_distance: Vec<f64>,
    /// The run's sampled behaviour parameters (σ m, η s, τ s).
    pub params: [f64; 3],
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
    crate::in_memory::per_seed("simulate", seeds, progress, |seed| {
        let (o, series, pos) = crate::runs::simulate_series(cfg, seed, sem, true)?;
        let min_distance = pos
            .map(|p| {
                (0..p.steps())
                    .map(|k| min_pair_distance(p.step(k)))
                    .collect()
            })
            .unwrap_or_default();
        let sp = &o.params;
        Ok(MonitoredRun {
            seed,
            series,
            min_distance,
            params: [sp.safety_margin as f64, sp.eta as f64, sp.tau as f64],
            time_step: cfg.time_step as f64,
            event: events(&o, label, cfg.time_step as f64, cfg.steps),
        })
    })
}

/// The minimum distance (m) between two of `points` (f32 positions, computed in f64); +inf for
/// fewer than two points.
///
/// ```
/// // A 3-4-5 triangle and a far point: the closest pair is 3 m apart (hand calculation).
/// let d = pipeline::monitor::min_pair_distance(&[[0.0, 0.0], [3.0, 0.0], [3.0, 4.0], [40.0, 0.0]]);
/// assert_eq!(d, 3.0);
/// assert_eq!(pipeline::monitor::min_pair_distance(&[[1.0, 1.0]]), f64::INFINITY);
/// ```
pub fn min_pair_distance(points: &[[f32; 2]]) -> f64 {
    let mut best = f64::INFINITY;
    for (i, a) in points.iter().enumerate() {
        for b in &points[i + 1..] {
            let dx = a[0] as f64 - b[0] as f64;
            let dy = a[1] as f64 - b[1] as f64;
            best = best.min(dx * dx + dy * dy);
        }
    }
    best.sqrt()
}
