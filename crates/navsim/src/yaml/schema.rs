//! The experiment schema: the typed form of navground's YAML for the Cross / HL / 2WDiff
//! experiment, with navground's defaults. Units are metres, seconds and radians; a field's
//! YAML key is its name.

use crate::semantics::Semantics;

/// A parameter: a constant, or navground's `{sampler: uniform, from, to, once}`.
///
/// ```
/// use navsim::config::Param;
///
/// let hl = &navsim::ExperimentConfig::paper_collision().scenario.groups[0].behavior;
/// assert_eq!(hl.horizon, Param::Const(5.0));
/// assert_eq!(hl.optimal_speed, Some(Param::Const(0.12)));
/// // `{sampler: uniform, from: 0.0, to: 1.0, once: true}`
/// assert_eq!(hl.tau, Param::Uniform { from: 0.0, to: 1.0, once: true });
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Param {
    /// A plain number.
    Const(f32),
    /// `once: true` draws one value per run shared by every agent; otherwise each agent draws.
    Uniform {
        /// Lower bound (inclusive).
        from: f32,
        /// Upper bound, `>= from`.
        to: f32,
        /// One draw per run and group instead of one per agent.
        once: bool,
    },
}

/// HL behaviour parameters (navground defaults in [`HlConfig::default`]).
///
/// ```
/// use navsim::config::{HlConfig, Param};
/// use navsim::core::f32math::{HALF_PI_F, PI_F};
///
/// let d = HlConfig::default();
/// assert_eq!((d.horizon, d.eta, d.tau), (Param::Const(5.0), Param::Const(0.5), Param::Const(0.125)));
/// assert_eq!((d.aperture, d.barrier_angle), (Param::Const(PI_F), Param::Const(HALF_PI_F)));
/// assert_eq!((d.resolution, d.optimal_speed), (Param::Const(101.0), None));
/// // The paper keeps the defaults except speed, horizon and the three sampled parameters.
/// let paper = navsim::ExperimentConfig::paper_collision().scenario.groups[0].behavior.clone();
/// assert_eq!((paper.aperture, paper.resolution), (d.aperture, d.resolution));
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct HlConfig {
    /// m/s; `None` = the kinematics' max speed.
    pub optimal_speed: Option<Param>,
    /// rad/s; `None` = the kinematics' max angular speed.
    pub optimal_angular_speed: Option<Param>,
    /// m (negative values become 0).
    pub horizon: Param,
    /// m
    pub safety_margin: Param,
    /// s (relaxation time; 0 disables relaxation)
    pub tau: Param,
    /// s (time to collision kept)
    pub eta: Param,
    /// rad (half-width of the searched directions around the heading)
    pub aperture: Param,
    /// number of directions in [-aperture, aperture]
    pub resolution: Param,
    /// rad
    pub barrier_angle: Param,
    /// m
    pub epsilon: Param,
    /// s (time to turn towards the desired direction)
    pub rotation_tau: Param,
}

impl Default for HlConfig {
    fn default() -> Self {
        use crate::core::f32math::{HALF_PI_F, PI_F};
        Self {
            optimal_speed: None,
            optimal_angular_speed: None,
            horizon: Param::Const(5.0),
            safety_margin: Param::Const(0.0),
            tau: Param::Const(0.125),
            eta: Param::Const(0.5),
            aperture: Param::Const(PI_F),
            resolution: Param::Const(101.0),
            barrier_angle: Param::Const(HALF_PI_F),
            epsilon: Param::Const(0.0),
            rotation_tau: Param::Const(0.5),
        }
    }
}

/// 2WDiff kinematics (see [`TwoWheels`](crate::core::kinematics::TwoWheels) for the derived
/// limits).
///
/// ```
/// use navsim::config::KinematicsConfig;
///
/// let paper = &navsim::ExperimentConfig::paper_collision().scenario.groups[0].kinematics;
/// assert_eq!((paper.wheel_axis, paper.max_speed), (0.094, 0.166));
/// // Keys it leaves out keep navground's defaults: no forward or angular limit, no reversing.
/// let d = KinematicsConfig::default();
/// assert_eq!(d.wheel_axis, 1.0);
/// assert_eq!((paper.max_forward_speed, paper.max_backward_speed), (f32::INFINITY, 0.0));
/// assert_eq!(paper.max_angular_speed, d.max_angular_speed);
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct KinematicsConfig {
    /// Distance between the wheels (m, positive).
    pub wheel_axis: f32,
    /// Max speed (m/s).
    pub max_speed: f32,
    /// Max forward speed (m/s).
    pub max_forward_speed: f32,
    /// Max backward speed (m/s, non-negative; 0 = cannot reverse).
    pub max_backward_speed: f32,
    /// Max angular speed (rad/s).
    pub max_angular_speed: f32,
}

impl Default for KinematicsConfig {
    fn default() -> Self {
        Self {
            wheel_axis: 1.0,
            max_speed: f32::INFINITY,
            max_forward_speed: f32::INFINITY,
            max_backward_speed: 0.0,
            max_angular_speed: f32::INFINITY,
        }
    }
}

/// One agent group.
///
/// ```
/// use navsim::Semantics;
///
/// let g = &navsim::ExperimentConfig::paper_collision().scenario.groups[0];
/// assert_eq!((g.number, g.radius, g.control_period, g.range), (20, 0.08, 0.1, 5.0));
/// // `speed_tolerance: 0.02` is read, but only 0.7.0 applies it.
/// assert_eq!(g.speed_tolerance, Some(0.02));
/// assert_eq!(Semantics::V022.speed_tolerance(g.speed_tolerance), 0.01);
/// assert_eq!(g.angular_speed_tolerance, 0.01); // navground's default
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct GroupConfig {
    /// Number of agents in the group.
    pub number: usize,
    /// m
    pub radius: f32,
    /// s (0 = every step)
    pub control_period: f32,
    /// m/s; `None` = controller default 0.01 (0.2.2 ignores the key, see [`Semantics`])
    pub speed_tolerance: Option<f32>,
    /// rad/s (0.7.0 only)
    pub angular_speed_tolerance: f32,
    /// `kinematics` (type `2WDiff`).
    pub kinematics: KinematicsConfig,
    /// `behavior` (type `HL`).
    pub behavior: HlConfig,
    /// `state_estimation` (type `Bounded`): `range` or its alias `range_of_view`, m.
    pub range: f32,
}

impl Default for GroupConfig {
    fn default() -> Self {
        Self {
            number: 0,
            radius: 0.0,
            control_period: 0.0,
            speed_tolerance: None,
            angular_speed_tolerance: 0.01,
            kinematics: KinematicsConfig::default(),
            behavior: HlConfig::default(),
            range: 1.0,
        }
    }
}

/// The Cross scenario.
///
/// ```
/// use navsim::config::CrossConfig;
///
/// let d = CrossConfig::default();
/// assert_eq!((d.side, d.tolerance, d.agent_margin, d.target_margin), (2.0, 0.25, 0.1, 0.5));
/// // The paper: a 4 m square, waypoints reached within 0.5 m, starts at least 0.1 m inside.
/// let c = navsim::ExperimentConfig::paper_collision().scenario;
/// assert_eq!((c.side, c.tolerance, c.target_margin), (4.0, 0.5, 0.1));
/// assert!(c.add_safety_to_agent_margin);
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct CrossConfig {
    /// m (the waypoints are the midpoints of a square of this side, centred at the origin)
    pub side: f32,
    /// m (waypoint tolerance)
    pub tolerance: f32,
    /// m (clearance kept between agents by the initial spacing)
    pub agent_margin: f32,
    /// m (initial positions stay this far inside the square)
    pub target_margin: f32,
    /// The initial spacing adds each agent's safety margin to `agent_margin`.
    pub add_safety_to_agent_margin: bool,
    /// Agent groups; agents are numbered group after group.
    pub groups: Vec<GroupConfig>,
}

impl Default for CrossConfig {
    fn default() -> Self {
        Self {
            side: 2.0,
            tolerance: 0.25,
            agent_margin: 0.1,
            target_margin: 0.5,
            add_safety_to_agent_margin: true,
            groups: Vec::new(),
        }
    }
}

/// A whole experiment.
///
/// ```
/// let cfg = navsim::ExperimentConfig::paper_collision();
/// assert_eq!((cfg.steps, cfg.time_step, cfg.runs, cfg.run_index), (2000, 0.1, 10_000, 0));
/// // Runs end early once every agent is stuck (the default); no `semantics` key.
/// assert!(cfg.terminate_when_all_idle_or_stuck);
/// assert_eq!(cfg.semantics, None);
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct ExperimentConfig {
    /// Max world updates per run.
    pub steps: u32,
    /// s
    pub time_step: f32,
    /// Number of runs.
    pub runs: u32,
    /// Index (seed) of the first run; run `k` uses `run_index + k`.
    pub run_index: u32,
    /// navground's `record_pose` (read, not acted on by navsim).
    pub record_pose: bool,
    /// navground's `record_collisions` (read, not acted on by navsim).
    pub record_collisions: bool,
    /// navground's `record_deadlocks` (read, not acted on by navsim).
    pub record_deadlocks: bool,
    /// navground's `save_directory` (read, not acted on by navsim).
    pub save_directory: Option<String>,
    /// Stop a run once every agent is stuck (see [`World::all_stuck`](crate::World::all_stuck)).
    pub terminate_when_all_idle_or_stuck: bool,
    /// toposafe extension key `semantics: navground-0.2 | navground-0.7`.
    pub semantics: Option<Semantics>,
    /// `scenario` (type `Cross`).
    pub scenario: CrossConfig,
}

impl ExperimentConfig {
    /// Total number of agents.
    ///
    /// ```
    /// let mut cfg = navsim::ExperimentConfig::paper_collision();
    /// assert_eq!(cfg.agents(), 20);
    /// // A second group of 3: agents 20, 21, 22.
    /// let mut extra = cfg.scenario.groups[0].clone();
    /// extra.number = 3;
    /// cfg.scenario.groups.push(extra);
    /// assert_eq!(cfg.agents(), 23);
    /// ```
    pub fn agents(&self) -> usize {
        self.scenario.groups.iter().map(|g| g.number).sum()
    }
}
