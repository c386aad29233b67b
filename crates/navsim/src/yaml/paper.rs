//! The paper's two experiments, embedded in the binary.

use super::parser::parse;
use super::schema::ExperimentConfig;

/// The paper's collision experiment (`ExpTopologicalCollision/configTopological.yaml`, σ_max 0.1).
pub const COLLISION_YAML: &str = include_str!("../../configs/collision.yaml");
/// The paper's deadlock experiment (`ExpTopologicalDeadlock/configTopological.yaml`, σ_max 0.5).
pub const DEADLOCK_YAML: &str = include_str!("../../configs/deadlock.yaml");

impl ExperimentConfig {
    /// The embedded paper collision config (σ_max 0.1): 20 agents, 2000 steps of 0.1 s.
    ///
    /// ```
    /// let cfg = navsim::ExperimentConfig::paper_collision();
    /// assert_eq!((cfg.agents(), cfg.steps, cfg.time_step), (20, 2000, 0.1));
    /// ```
    pub fn paper_collision() -> Self {
        parse(COLLISION_YAML).expect("embedded config parses").0
    }

    /// The embedded paper deadlock config (σ_max 0.5).
    ///
    /// ```
    /// use navsim::config::Param;
    ///
    /// // Same as the collision experiment but σ up to 0.5 m, and deadlocks recorded.
    /// let cfg = navsim::ExperimentConfig::paper_deadlock();
    /// assert_eq!((cfg.agents(), cfg.steps, cfg.record_deadlocks), (20, 2000, true));
    /// let sigma = cfg.scenario.groups[0].behavior.safety_margin;
    /// assert_eq!(sigma, Param::Uniform { from: 0.0, to: 0.5, once: true });
    /// ```
    pub fn paper_deadlock() -> Self {
        parse(DEADLOCK_YAML).expect("embedded config parses").0
    }
}
