//! The simulated world: agents (disc, pose, twist, last command), Waypoints tasks, the controller,
//! HL behaviour, 2WDiff actuation, collision resolution and deadlock bookkeeping, updated in
//! navground's order. Where navground 0.2.2 and 0.7.0 differ, [`Semantics`] decides.

use crate::f32math::{cpp_clamp, norm2, rotate};
use crate::hl::{Hl, Neighbours};
use crate::kinematics::TwoWheels;
use crate::semantics::{Semantics, StillTolerance};

/// Controller move-action state.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Action {
    None,
    Running,
    Success,
}

/// Constant per-agent parameters.
#[derive(Debug, Clone)]
pub struct AgentParams {
    /// m
    pub radius: f32,
    /// s
    pub control_period: f32,
    pub still: StillTolerance,
    pub kinematics: TwoWheels,
    pub hl: Hl,
    /// Bounded state estimation range (m).
    pub range: f32,
    /// The two looping waypoints (m) and their tolerance (m).
    pub waypoints: [[f32; 2]; 2],
    pub tolerance: f32,
}

/// Per-agent state.
#[derive(Debug, Clone)]
pub struct AgentState {
    /// m (world frame)
    pub pos: [f32; 2],
    /// rad, never normalised
    pub theta: f32,
    /// absolute velocity (m/s)
    pub vel: [f32; 2],
    /// rad/s
    pub w: f32,
    /// last command (vx, vy, ω); body frame `(v, 0, ω)` unless `cmd_abs`
    pub cmd: [f32; 3],
    /// the last command is in the absolute frame (0.2.2 only, while braking at a waypoint)
    pub cmd_abs: bool,
    pub wp_index: i32,
    pub action: Action,
    /// behaviour target position; `None` = Stop
    pub target: Option<[f32; 2]>,
    /// world time (s) since which the agent is stuck, -1 if not stuck
    pub stuck_since: f32,
    pub deadline: f32,
}

/// One collision record: navground's 1-based step counter after the update, and the pair `i < j`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct CollisionRecord {
    pub step: u32,
    pub i: u16,
    pub j: u16,
}

/// The world of one run.
#[derive(Debug, Clone)]
pub struct World {
    pub semantics: Semantics,
    pub dt: f32,
    pub params: Vec<AgentParams>,
    pub agents: Vec<AgentState>,
    /// f32 accumulation of `dt`
    pub time: f32,
    /// number of updates done
    pub step: u32,
    /// overlapping pairs of the last update, in detection order
    pub step_collisions: Vec<(u16, u16)>,
    scratch: Scratch,
}

#[derive(Debug, Clone, Default)]
struct Scratch {
    neighbours: Neighbours,
    twists: Vec<[f32; 3]>,
    cmds: Vec<([f32; 3], bool)>,
    order: Vec<usize>,
    corr: Vec<[f32; 2]>,
}

const STUCK_EPS: f32 = 1e-6;

impl World {
    /// A world with the given agents (already placed).
    pub fn new(
        semantics: Semantics,
        dt: f32,
        params: Vec<AgentParams>,
        agents: Vec<AgentState>,
    ) -> Self {
        Self {
            semantics,
            dt,
            params,
            agents,
            time: 0.0,
            step: 0,
            step_collisions: Vec::new(),
            scratch: Scratch::default(),
        }
    }

    fn satisfied(&self, i: usize) -> bool {
        let a = &self.agents[i];
        match a.target {
            None => true,
            Some(t) => norm2(t[0] - a.pos[0], t[1] - a.pos[1]) < self.params[i].tolerance,
        }
    }

    fn time_to_target_is_zero(&self, i: usize) -> bool {
        if self.satisfied(i) {
            return true;
        }
        let a = &self.agents[i];
        let t = a.target.expect("unsatisfied implies a target");
        norm2(t[0] - a.pos[0], t[1] - a.pos[1]) - self.params[i].tolerance <= 0.0
    }

    /// `Behavior::is_stuck`: an unsatisfied target, and twist and actuated twist ~ 0.
    fn is_stuck(&self, i: usize, twist: [f32; 3], act: [f32; 3]) -> bool {
        if self.agents[i].target.is_none() || self.satisfied(i) || self.params[i].hl.speed == 0.0 {
            return false;
        }
        norm2(twist[0], twist[1]) < STUCK_EPS
            && twist[2].abs() < STUCK_EPS
            && norm2(act[0], act[1]) < STUCK_EPS
            && act[2].abs() < STUCK_EPS
    }

    fn stuck_bookkeeping(&mut self, i: usize, time: f32, twist: [f32; 3], act: [f32; 3]) {
        if self.is_stuck(i, twist, act) && time > 0.0 {
            if self.agents[i].stuck_since < 0.0 {
                self.agents[i].stuck_since = time;
            }
        } else {
            self.agents[i].stuck_since = -1.0;
        }
    }

    fn tick(&mut self, i: usize, twist: [f32; 3]) {
        if self.agents[i].action == Action::Running
            && self.time_to_target_is_zero(i)
            && self
                .semantics
                .is_still(&self.params[i].still, twist, self.agents[i].cmd)
        {
            self.agents[i].action = Action::Success;
            if self.semantics.stop_target_on_arrival() {
                self.agents[i].target = None;
            }
        }
    }

    fn task_update(&mut self, i: usize, twist: [f32; 3]) {
        let a = &self.agents[i];
        if a.action == Action::Running {
            return;
        }
        if self.semantics == Semantics::V070 || a.action == Action::None {
            let a = &mut self.agents[i];
            a.wp_index = if a.wp_index < 0 {
                0
            } else {
                (a.wp_index + 1) % 2
            };
            a.target = Some(self.params[i].waypoints[a.wp_index as usize]);
            a.action = Action::Running;
            self.tick(i, twist);
        }
    }

    fn sense(&mut self, i: usize) {
        let p = self.agents[i].pos;
        let r = self.params[i].radius;
        let range = self.params[i].range;
        let hl = &self.params[i].hl;
        self.scratch.neighbours.clear();
        for (j, b) in self.agents.iter().enumerate() {
            if j == i {
                continue;
            }
            let rj = self.params[j].radius;
            if norm2(b.pos[0] - p[0], b.pos[1] - p[1]) < range + rj {
                self.scratch
                    .neighbours
                    .push(hl.neighbour(p, r, b.pos, rj, b.vel));
            }
        }
        self.scratch.neighbours.pack();
    }

    /// Behavior::compute_cmd for HL; returns (command, absolute frame?).
    fn compute_cmd(&self, i: usize, act: [f32; 3], act_abs: bool) -> ([f32; 3], bool) {
        let sem = self.semantics;
        let pa = &self.params[i];
        let a = &self.agents[i];
        let hl = &pa.hl;
        let kin = &pa.kinematics;
        let th = a.theta;
        let (cv, cw, c_abs) = match a.target {
            Some(t) if !self.satisfied(i) => {
                let dv = hl.desired_velocity(sem, a.pos, th, t, &self.scratch.neighbours);
                let dangle = if norm2(dv[0], dv[1]) == 0.0 {
                    0.0
                } else {
                    dv[1].atan2(dv[0]) - th
                };
                let om = cpp_clamp(
                    sem.normalize(dangle) / hl.rotation_tau,
                    -hl.angular_speed,
                    hl.angular_speed,
                );
                let (vx, _) = rotate(dv[0], dv[1], -th);
                let (v, w) = kin.feasible(vx, om);
                (v, w, false)
            }
            _ => (0.0, 0.0, sem.satisfied_cmd_is_absolute()),
        };
        if hl.tau > 0.0 {
            let (l1, r1) = kin.wheels(cv, cw);
            let a0 = if act_abs {
                rotate(act[0], act[1], -th).0
            } else {
                act[0]
            };
            let (l0, r0) = kin.wheels(a0, act[2]);
            let k = (-(pa.control_period.max(self.dt) / hl.tau)).exp();
            let l = k * (l0 - l1) + l1;
            let r = k * (r0 - r1) + r1;
            let v = (l + r) / 2.0;
            let w = (r - l) / kin.wheel_axis;
            if c_abs {
                let (vx, vy) = rotate(v, 0.0, th);
                return ([vx, vy, w], true);
            }
            return ([v, 0.0, w], false);
        }
        ([cv, 0.0, cw], c_abs)
    }

    /// One `World::update(dt)`: control of every agent on the state at the start of the step,
    /// actuation, collision resolution and recording, time and step increment.
    pub fn update(&mut self) {
        let sem = self.semantics;
        let n = self.agents.len();
        let time = self.time;
        let dt = self.dt;
        let mut twists = std::mem::take(&mut self.scratch.twists);
        let mut cmds = std::mem::take(&mut self.scratch.cmds);
        twists.clear();
        cmds.clear();
        twists.extend(self.agents.iter().map(|a| [a.vel[0], a.vel[1], a.w]));
        cmds.extend(self.agents.iter().map(|a| (a.cmd, a.cmd_abs)));
        // Sensing reads only positions and velocities, which change in the actuation loop below,
        // so control of agent i can follow its own sensing directly.
        for i in 0..n {
            self.agents[i].deadline -= dt;
            if self.agents[i].deadline > 0.0 {
                continue;
            }
            if sem.stuck_test_before_control() {
                self.stuck_bookkeeping(i, time, twists[i], cmds[i].0);
            }
            self.sense(i);
            self.task_update(i, twists[i]);
            self.agents[i].deadline += self.params[i].control_period;
            if self.agents[i].action == Action::Running {
                self.tick(i, twists[i]);
            }
            if self.agents[i].action == Action::Success {
                self.agents[i].action = Action::None;
            }
            let (c, c_abs) =
                if sem.idle_controller_skips_behavior() && self.agents[i].action == Action::None {
                    ([0.0, 0.0, 0.0], true)
                } else {
                    self.compute_cmd(i, cmds[i].0, cmds[i].1)
                };
            self.agents[i].cmd = c;
            self.agents[i].cmd_abs = c_abs;
            if !sem.stuck_test_before_control() {
                self.stuck_bookkeeping(i, time, twists[i], c);
            }
        }
        for i in 0..n {
            let a = &mut self.agents[i];
            let kin = &self.params[i].kinematics;
            let th = a.theta;
            let vr = if a.cmd_abs {
                rotate(a.cmd[0], a.cmd[1], -th).0
            } else {
                a.cmd[0]
            };
            let (v, w) = kin.feasible(vr, a.cmd[2]);
            let (vx, vy) = rotate(v, 0.0, th);
            a.vel = [vx, vy];
            a.w = w;
            let (p, t) = sem.integrate(a.pos, th, vx, vy, w, dt);
            a.pos = p;
            a.theta = t;
        }
        self.resolve_collisions();
        self.time += dt;
        self.step += 1;
        self.scratch.twists = twists;
        self.scratch.cmds = cmds;
    }

    /// Pairs (i < j) visited as navground's single-leaf STR-tree returns them: for each agent in
    /// uid order, partners in ascending y (stable). Pushes overlapping discs apart
    /// (`-pen/2 + 1e-3` each, accumulated, applied at the end) and removes approaching velocity
    /// components immediately.
    fn resolve_collisions(&mut self) {
        let n = self.agents.len();
        let order = &mut self.scratch.order;
        order.clear();
        order.extend(0..n);
        let agents = &self.agents;
        order.sort_by(|&a, &b| {
            agents[a].pos[1]
                .partial_cmp(&agents[b].pos[1])
                .unwrap_or(std::cmp::Ordering::Equal)
        });
        let corr = &mut self.scratch.corr;
        corr.clear();
        corr.resize(n, [0.0, 0.0]);
        self.step_collisions.clear();
        for i in 0..n {
            for &j in order.iter() {
                if j <= i {
                    continue;
                }
                let (pi, pj) = (self.agents[i].pos, self.agents[j].pos);
                let dx = pi[0] - pj[0];
                let dy = pi[1] - pj[1];
                let nn = norm2(dx, dy);
                let pen = nn - self.params[i].radius - self.params[j].radius;
                if pen > 0.0 {
                    continue;
                }
                let ux = dx / nn;
                let uy = dy / nn;
                let k = (-(pen as f64) * 0.5 + 1e-3) as f32;
                corr[i][0] += k * ux;
                corr[i][1] += k * uy;
                corr[j][0] -= k * ux;
                corr[j][1] -= k * uy;
                let vi = self.agents[i].vel;
                let d = vi[0] * -ux + vi[1] * -uy;
                if d > 0.0 {
                    self.agents[i].vel = [vi[0] + d * ux, vi[1] + d * uy];
                }
                let vj = self.agents[j].vel;
                let d = vj[0] * ux + vj[1] * uy;
                if d > 0.0 {
                    self.agents[j].vel = [vj[0] - d * ux, vj[1] - d * uy];
                }
                self.step_collisions.push((i as u16, j as u16));
            }
        }
        for (a, c) in self.agents.iter_mut().zip(corr.iter()) {
            a.pos[0] += c[0];
            a.pos[1] += c[1];
        }
    }

    /// navground's early termination: every agent stuck since more than 1 s (time after the
    /// increment). Agents with looping waypoints are never idle.
    pub fn all_stuck(&self) -> bool {
        let lim = self.time - 1.0;
        self.agents
            .iter()
            .all(|a| a.stuck_since >= 0.0 && a.stuck_since < lim)
    }
}
