//! Agents: constant parameters, state, and the per-agent steps of a world update (task,
//! controller move action, behaviour command, stuck test).

use crate::core::behaviors::Hl;
use crate::core::collision_computation::Neighbours;
use crate::core::f32math::norm2;
use crate::core::kinematics::TwoWheels;
use crate::semantics::{Semantics, StillTolerance};

/// State of the controller's move action (towards the current waypoint).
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
