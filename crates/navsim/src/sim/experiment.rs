//! One experimental run: init, `steps` world updates with recording, early termination, and the
//! paper's outcome counts.

use crate::semantics::Semantics;
use crate::sim::sampling::SampledParams;
use crate::sim::scenarios::init_world;
use crate::sim::world::World;
use crate::yaml::ExperimentConfig;

/// One collision record: navground's 1-based step counter after the update, and the pair `i < j`.
///
/// ```
/// use navsim::CollisionRecord;
///
/// // Records order by step, then by pair.
/// let mut records = vec![
///     CollisionRecord { step: 2, i: 0, j: 3 },
///     CollisionRecord { step: 1, i: 4, j: 5 },
///     CollisionRecord { step: 2, i: 0, j: 1 },
/// ];
/// records.sort();
/// let keys: Vec<_> = records.iter().map(|c| (c.step, c.i, c.j)).collect();
/// assert_eq!(keys, [(1, 4, 5), (2, 0, 1), (2, 0, 3)]);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct CollisionRecord {
    /// Number of world updates done when the pair overlapped (1 = the first update).
    pub step: u32,
    /// The lower agent index.
    pub i: u16,
    /// The higher agent index.
    pub j: u16,
}

/// What a run produced.
///
/// ```
/// use navsim::{ExperimentConfig, Semantics, init_world, run};
///
/// let mut cfg = ExperimentConfig::paper_deadlock();
/// cfg.steps = 20;
/// let out = run(&cfg, 7, Semantics::V022);
/// assert_eq!((out.seed, out.stuck_since.len()), (7, 20));
/// assert!(out.steps <= 20);
/// // The sampled parameters are the ones the world was built with.
/// assert_eq!(out.params, init_world(&cfg, 7, Semantics::V022).1);
/// // T_max = 20 * 0.1 s = 2 s: no agent can be stuck since a time in (0, T_max - 5 s).
/// assert_eq!(out.deadlocks, 0);
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct RunOutcome {
    /// The run index, which seeds the world.
    pub seed: u32,
    /// The parameters the first agent drew.
    pub params: SampledParams,
    /// Recorded steps (world updates done; < max steps after early termination).
    pub steps: u32,
    /// One record per overlapping pair per step (navground's `run.collisions`).
    pub collisions: Vec<CollisionRecord>,
    /// Final stuck-since time per agent (s; -1 = not stuck), navground's `run.deadlocks`.
    pub stuck_since: Vec<f32>,
    /// The paper's deadlock count: agents with `0 < stuck_since < T_max - 5 s`,
    /// `T_max = max steps * time_step` (even after early termination).
    pub deadlocks: u32,
}

/// Runs seed `seed` with at most `cfg.steps` updates. `observe(recorded_step, &world)` is called
/// after every update (recorded step 0 = the state after the first update, as navground records).
/// The run stops early when `cfg.terminate_when_all_idle_or_stuck` and [`World::all_stuck`].
///
/// ```
/// use navsim::{ExperimentConfig, Semantics, positions::Positions, run_with};
///
/// let mut cfg = ExperimentConfig::paper_deadlock();
/// cfg.steps = 30;
/// let mut positions = Positions::new(cfg.agents());
/// let outcome = run_with(&cfg, 1, Semantics::V070, |_, w| {
///     positions.push_step(w.agents.iter().map(|a| a.pos));
/// });
/// assert_eq!(positions.steps(), outcome.steps as usize);
/// ```
pub fn run_with<F: FnMut(u32, &World)>(
    cfg: &ExperimentConfig,
    seed: u32,
    sem: Semantics,
    mut observe: F,
) -> RunOutcome {
    let (mut world, params) = init_world(cfg, seed, sem);
    let mut collisions = Vec::new();
    let mut steps = 0;
    for k in 0..cfg.steps {
        world.update();
        steps = k + 1;
        for &(i, j) in &world.step_collisions {
            collisions.push(CollisionRecord {
                step: world.step,
                i,
                j,
            });
        }
        observe(k, &world);
        if cfg.terminate_when_all_idle_or_stuck && world.all_stuck() {
            break;
        }
    }
    let stuck_since: Vec<f32> = world.agents.iter().map(|a| a.stuck_since).collect();
    let t_max = cfg.steps as f64 * cfg.time_step as f64;
    let deadlocks = stuck_since
        .iter()
        .filter(|&&t| is_deadlocked(t, t_max))
        .count() as u32;
    RunOutcome {
        seed,
        params,
        steps,
        collisions,
        stuck_since,
        deadlocks,
    }
}

/// How long (s) before the end of a run an agent must have been stuck since to count as
/// deadlocked (the paper's `T_max - 5 s`).
pub const DEADLOCK_WINDOW_S: f64 = 5.0;

/// The paper's deadlock rule: an agent stuck since `stuck_since` s (navground's -1 = not stuck)
/// is deadlocked in a run of `t_max` s (max steps x time step, even after early termination) when
/// 0 < stuck_since < t_max - 5 s.
///
/// ```
/// use navsim::is_deadlocked;
/// assert!(is_deadlocked(12.0, 200.0));
/// assert!(!is_deadlocked(-1.0, 200.0)); // never stuck
/// assert!(!is_deadlocked(196.0, 200.0)); // stuck for less than the last 5 s
/// ```
pub fn is_deadlocked(stuck_since: f32, t_max: f64) -> bool {
    stuck_since > 0.0 && (stuck_since as f64) < t_max - DEADLOCK_WINDOW_S
}

/// [`run_with`] without an observer.
///
/// ```
/// let mut cfg = navsim::ExperimentConfig::paper_collision();
/// cfg.steps = 50;
/// let outcome = navsim::run(&cfg, 2, navsim::Semantics::V022);
/// assert_eq!(outcome, navsim::run(&cfg, 2, navsim::Semantics::V022));
/// assert_eq!(outcome.stuck_since.len(), 20);
/// assert!(outcome.collisions.iter().all(|c| c.i < c.j && c.step >= 1));
/// ```
pub fn run(cfg: &ExperimentConfig, seed: u32, sem: Semantics) -> RunOutcome {
    run_with(cfg, seed, sem, |_, _| {})
}
