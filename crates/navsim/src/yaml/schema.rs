//! The experiment schema: the typed form of navground's YAML for the Cross / HL / 2WDiff
//! experiment, with navground's defaults.

use crate::semantics::Semantics;

/// A parameter: a constant, or navground's `{sampler: uniform, from, to, once}`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Param {
    Const(f32),
    /// `once: true` draws one value per run shared by every agent; otherwise each agent draws.
    Uniform {
        from: f32,
        to: f32,
        once: bool,
    },
}

/// HL behaviour parameters (navground defaults in [`HlConfig::default`]).
#[derive(Debug, Clone, PartialEq)]
pub struct HlConfig {
    /// m/s; `None` = the kinematics' max speed.
    pub optimal_speed: Option<Param>,
    /// rad/s; `None` = the kinematics' max angular speed.
    pub optimal_angular_speed: Option<Param>,
    /// m
    pub horizon: Param,
    /// m
    pub safety_margin: Param,
    /// s (relaxation time; 0 disables relaxation)
    pub tau: Param,
    /// s (time to collision kept)
    pub eta: Param,
    /// rad
    pub aperture: Param,
    /// number of directions in [-aperture, aperture]
    pub resolution: Param,
    /// rad
    pub barrier_angle: Param,
    /// m
    pub epsilon: Param,
    /// s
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

/// 2WDiff kinematics (m, m/s, rad/s).
#[derive(Debug, Clone, PartialEq)]
pub struct KinematicsConfig {
    pub wheel_axis: f32,
    pub max_speed: f32,
    pub max_forward_speed: f32,
    pub max_backward_speed: f32,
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
#[derive(Debug, Clone, PartialEq)]
pub struct GroupConfig {
    pub number: usize,
    /// m
    pub radius: f32,
    /// s (0 = every step)
    pub control_period: f32,
    /// m/s; `None` = controller default 0.01 (0.2.2 ignores the key, see [`Semantics`])
    pub speed_tolerance: Option<f32>,
    /// rad/s (0.7.0 only)
    pub angular_speed_tolerance: f32,
    pub kinematics: KinematicsConfig,
    pub behavior: HlConfig,
    /// Bounded state estimation range, m.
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
#[derive(Debug, Clone, PartialEq)]
pub struct CrossConfig {
    /// m
    pub side: f32,
    /// m (waypoint tolerance)
    pub tolerance: f32,
    /// m
    pub agent_margin: f32,
    /// m
    pub target_margin: f32,
    pub add_safety_to_agent_margin: bool,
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
#[derive(Debug, Clone, PartialEq)]
pub struct ExperimentConfig {
    pub steps: u32,
    /// s
    pub time_step: f32,
    pub runs: u32,
    pub run_index: u32,
    pub record_pose: bool,
    pub record_collisions: bool,
    pub record_deadlocks: bool,
    pub save_directory: Option<String>,
    pub terminate_when_all_idle_or_stuck: bool,
    /// toposafe extension key `semantics: navground-0.2 | navground-0.7`.
    pub semantics: Option<Semantics>,
    pub scenario: CrossConfig,
}

impl ExperimentConfig {
    /// Total number of agents.
    pub fn agents(&self) -> usize {
        self.scenario.groups.iter().map(|g| g.number).sum()
    }
}
