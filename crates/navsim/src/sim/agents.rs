//! Agents: constant parameters, state, and the per-agent steps of a world update (task,
//! controller move action, behaviour command, stuck test).

use crate::core::behaviors::Hl;
use crate::core::collision_computation::Neighbours;
use crate::core::f32math::norm2;
use crate::core::kinematics::TwoWheels;
use crate::semantics::{Semantics, StillTolerance};

/// State of the controller's move action (towards the current waypoint).
///
/// ```
/// # use navsim::core::behaviors::Hl;
/// # use navsim::core::kinematics::TwoWheels;
/// # use navsim::semantics::StillTolerance;
/// # use navsim::sim::agents::{Action, AgentParams, AgentState};
/// # use navsim::yaml::KinematicsConfig;
/// # use navsim::{Semantics, World};
/// # use std::f32::consts::{FRAC_PI_2, PI};
/// #
/// # // A 0.25 m disc looping between (10, 0) and (-10, 0) m at 1 m/s: HL with horizon 5 m,
/// # // no safety margin, no relaxation (τ = 0), η 0.5 s, aperture π, 101 directions.
/// # let kinematics = TwoWheels::new(&KinematicsConfig {
/// #     wheel_axis: 0.5,
/// #     max_speed: 1.0,
/// #     max_forward_speed: 1.0,
/// #     max_backward_speed: 0.0,
/// #     max_angular_speed: 4.0,
/// # });
/// # let hl = Hl::new(1.0, 4.0, 5.0, 0.0, 0.0, 0.5, PI, 101.0, FRAC_PI_2, 0.0, 0.5);
/// # let params = AgentParams {
/// #     radius: 0.25,
/// #     control_period: 0.0,
/// #     still: StillTolerance { speed: 0.01, angular: 0.01 },
/// #     kinematics,
/// #     hl,
/// #     range: 1.0,
/// #     waypoints: [[10.0, 0.0], [-10.0, 0.0]],
/// #     tolerance: 0.25,
/// # };
/// # // At the origin facing +x, at rest, before its first waypoint.
/// # let start = AgentState {
/// #     pos: [0.0, 0.0],
/// #     theta: 0.0,
/// #     vel: [0.0; 2],
/// #     w: 0.0,
/// #     cmd: [0.0; 3],
/// #     cmd_abs: false,
/// #     wp_index: -1,
/// #     action: Action::None,
/// #     target: None,
/// #     stuck_since: -1.0,
/// #     deadline: 0.0,
/// # };
/// let mut world = World::new(Semantics::V022, 0.1, vec![params], vec![start]);
/// assert_eq!(world.agents[0].action, Action::None);
/// // The first update's task assigns the first waypoint, 10 m away: the move action runs.
/// world.update();
/// assert_eq!(world.agents[0].action, Action::Running);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Action {
    /// No action: the task assigns the next waypoint.
    None,
    /// Moving towards the target.
    Running,
    /// The target was reached and the agent is still; cleared to `None` in the same update.
    Success,
}

/// Constant per-agent parameters.
///
/// ```
/// use navsim::{ExperimentConfig, Semantics, init_world};
///
/// // The Cross scenario (side 4 m) gives agent k the k % 4-th of (2, 0), (-2, 0), (0, 2), (0, -2)
/// // and its opposite as waypoints, and the scenario's tolerance (0.5 m in the paper's config).
/// let cfg = ExperimentConfig::paper_collision();
/// let (world, _) = init_world(&cfg, 0, Semantics::V022);
/// let p = &world.params[6];
/// assert_eq!(p.waypoints, [[0.0, 2.0], [0.0, -2.0]]);
/// assert_eq!((p.radius, p.tolerance, p.control_period), (0.08, 0.5, 0.1));
/// assert_eq!(p.range, 5.0); // `range_of_view: 5.0`
/// ```
#[derive(Debug, Clone)]
pub struct AgentParams {
    /// Disc radius (m).
    pub radius: f32,
    /// Time between control updates (s; 0 = every world step).
    pub control_period: f32,
    /// Tolerances of the controller's "still" test (arrival).
    pub still: StillTolerance,
    /// 2WDiff limits.
    pub kinematics: TwoWheels,
    /// The HL behaviour.
    pub hl: Hl,
    /// Bounded state estimation range (m): neighbours whose disc starts within it are sensed.
    pub range: f32,
    /// The two looping waypoints (m, world frame).
    pub waypoints: [[f32; 2]; 2],
    /// Distance to a waypoint under which it is reached (m).
    pub tolerance: f32,
}

/// Per-agent state.
///
/// ```
/// # use navsim::core::behaviors::Hl;
/// # use navsim::core::kinematics::TwoWheels;
/// # use navsim::semantics::StillTolerance;
/// # use navsim::sim::agents::{Action, AgentParams, AgentState};
/// # use navsim::yaml::KinematicsConfig;
/// # use navsim::{Semantics, World};
/// # use std::f32::consts::{FRAC_PI_2, PI};
/// #
/// # // A 0.25 m disc looping between (10, 0) and (-10, 0) m at 1 m/s: HL with horizon 5 m,
/// # // no safety margin, no relaxation (τ = 0), η 0.5 s, aperture π, 101 directions.
/// # let kinematics = TwoWheels::new(&KinematicsConfig {
/// #     wheel_axis: 0.5,
/// #     max_speed: 1.0,
/// #     max_forward_speed: 1.0,
/// #     max_backward_speed: 0.0,
/// #     max_angular_speed: 4.0,
/// # });
/// # let hl = Hl::new(1.0, 4.0, 5.0, 0.0, 0.0, 0.5, PI, 101.0, FRAC_PI_2, 0.0, 0.5);
/// # let params = AgentParams {
/// #     radius: 0.25,
/// #     control_period: 0.0,
/// #     still: StillTolerance { speed: 0.01, angular: 0.01 },
/// #     kinematics,
/// #     hl,
/// #     range: 1.0,
/// #     waypoints: [[10.0, 0.0], [-10.0, 0.0]],
/// #     tolerance: 0.25,
/// # };
/// # // At the origin facing +x, at rest, before its first waypoint.
/// # let start = AgentState {
/// #     pos: [0.0, 0.0],
/// #     theta: 0.0,
/// #     vel: [0.0; 2],
/// #     w: 0.0,
/// #     cmd: [0.0; 3],
/// #     cmd_abs: false,
/// #     wp_index: -1,
/// #     action: Action::None,
/// #     target: None,
/// #     stuck_since: -1.0,
/// #     deadline: 0.0,
/// # };
/// let mut world = World::new(Semantics::V022, 0.1, vec![params], vec![start]);
/// world.update();
/// let a = &world.agents[0];
/// // Heading to waypoint 0 at 1 m/s: 0.1 s later it is 0.1 m along x (explicit Euler, 0.2.2).
/// assert_eq!((a.wp_index, a.target), (0, Some([10.0, 0.0])));
/// assert_eq!((a.pos, a.vel, a.theta), ([0.1, 0.0], [1.0, 0.0], 0.0));
/// assert_eq!((a.cmd, a.cmd_abs), ([1.0, 0.0, 0.0], false));
/// assert_eq!(a.stuck_since, -1.0);
/// ```
#[derive(Debug, Clone)]
pub struct AgentState {
    /// Position (m, world frame).
    pub pos: [f32; 2],
    /// Orientation (rad, counter-clockwise from the world x axis, never normalised).
    pub theta: f32,
    /// Velocity (m/s, world frame).
    pub vel: [f32; 2],
    /// Angular speed (rad/s, counter-clockwise positive).
    pub w: f32,
    /// Last command `(vx, vy, ω)` (m/s, rad/s): body frame `(v, 0, ω)` unless `cmd_abs`.
    pub cmd: [f32; 3],
    /// The last command is in the world frame (0.2.2 only, while braking at a waypoint).
    pub cmd_abs: bool,
    /// Index of the current waypoint in [`AgentParams::waypoints`] (-1 before the first).
    pub wp_index: i32,
    /// The controller's move action.
    pub action: Action,
    /// Behaviour target position (m, world frame); `None` = Stop.
    pub target: Option<[f32; 2]>,
    /// World time (s) since which the agent is stuck, -1 if not stuck.
    pub stuck_since: f32,
    /// Time left until the next control update (s); the agent is controlled when it drops to
    /// 0 or below.
    pub deadline: f32,
}

const STUCK_EPS: f32 = 1e-6;

impl AgentState {
    /// The target is reached (or there is none).
    fn satisfied(&self, p: &AgentParams) -> bool {
        match self.target {
            None => true,
            Some(t) => norm2(t[0] - self.pos[0], t[1] - self.pos[1]) < p.tolerance,
        }
    }

    /// `Behavior::estimate_time_until_target_satisfied() == 0`.
    fn time_to_target_is_zero(&self, p: &AgentParams) -> bool {
        if self.satisfied(p) {
            return true;
        }
        let t = self.target.expect("unsatisfied implies a target");
        norm2(t[0] - self.pos[0], t[1] - self.pos[1]) - p.tolerance <= 0.0
    }

    /// `Behavior::is_stuck`: an unsatisfied target, and twist and actuated twist ~ 0.
    fn is_stuck(&self, p: &AgentParams, twist: [f32; 3], act: [f32; 3]) -> bool {
        if self.target.is_none() || self.satisfied(p) || p.hl.speed == 0.0 {
            return false;
        }
        norm2(twist[0], twist[1]) < STUCK_EPS
            && twist[2].abs() < STUCK_EPS
            && norm2(act[0], act[1]) < STUCK_EPS
            && act[2].abs() < STUCK_EPS
    }

    /// Updates [`AgentState::stuck_since`] at world time `time` (s) from the twist and the
    /// actuated command `act`.
    pub(crate) fn stuck_bookkeeping(
        &mut self,
        p: &AgentParams,
        time: f32,
        twist: [f32; 3],
        act: [f32; 3],
    ) {
        if self.is_stuck(p, twist, act) && time > 0.0 {
            if self.stuck_since < 0.0 {
                self.stuck_since = time;
            }
        } else {
            self.stuck_since = -1.0;
        }
    }

    /// The move action's update: success once the target is reached and the agent is still.
    pub(crate) fn tick(&mut self, p: &AgentParams, sem: Semantics, twist: [f32; 3]) {
        if self.action == Action::Running
            && self.time_to_target_is_zero(p)
            && sem.is_still(&p.still, twist, self.cmd)
        {
            self.action = Action::Success;
            if sem.stop_target_on_arrival() {
                self.target = None;
            }
        }
    }

    /// The looping Waypoints task: without a running action, start moving to the next
    /// waypoint.
    pub(crate) fn task_update(&mut self, p: &AgentParams, sem: Semantics, twist: [f32; 3]) {
        if self.action == Action::Running {
            return;
        }
        if sem == Semantics::V070 || self.action == Action::None {
            self.wp_index = if self.wp_index < 0 {
                0
            } else {
                (self.wp_index + 1) % 2
            };
            self.target = Some(p.waypoints[self.wp_index as usize]);
            self.action = Action::Running;
            self.tick(p, sem, twist);
        }
    }

    /// The behaviour's command and whether it is in the world frame, given the world time step
    /// `dt` (s) and the previous actuated command `act` (world frame if `act_abs`); see
    /// [`Hl::compute_cmd`].
    pub(crate) fn compute_cmd(
        &self,
        p: &AgentParams,
        sem: Semantics,
        dt: f32,
        ns: &Neighbours,
        act: [f32; 3],
        act_abs: bool,
    ) -> ([f32; 3], bool) {
        let target = self.target.filter(|_| !self.satisfied(p));
        p.hl.compute_cmd(
            sem,
            &p.kinematics,
            p.control_period,
            dt,
            self.pos,
            self.theta,
            target,
            ns,
            act,
            act_abs,
        )
    }
}
