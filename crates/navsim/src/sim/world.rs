//! The simulated world: agents, their sensing, the update in navground's order (control of every
//! agent, then actuation), collision resolution and early termination. Where navground 0.2.2 and
//! 0.7.0 differ, [`Semantics`] decides.

use crate::core::collision_computation::{Crowd, Neighbours};
use crate::core::f32math::{norm2, rotate};
use crate::semantics::Semantics;
use crate::sim::agents::{Action, AgentParams, AgentState};

/// The world of one run: agents `0..n` (navground's uid order) with their parameters and state.
///
/// ```
/// let cfg = navsim::ExperimentConfig::paper_collision();
/// let (mut world, _) = navsim::init_world(&cfg, 2, navsim::Semantics::V022);
/// world.update();
/// assert_eq!((world.step, world.agents.len()), (1, 20));
/// assert!((world.time - 0.1).abs() < 1e-6);
/// ```
#[derive(Debug, Clone)]
pub struct World {
    /// Which navground version the update reproduces.
    pub semantics: Semantics,
    /// Time step of one update (s).
    pub dt: f32,
    /// Constant parameters, indexed like `agents`.
    pub params: Vec<AgentParams>,
    /// Agent states.
    pub agents: Vec<AgentState>,
    /// World time (s), the f32 accumulation of `dt`.
    pub time: f32,
    /// Number of updates done.
    pub step: u32,
    /// Overlapping pairs `(i, j)`, `i < j`, of the last update, in detection order.
    pub step_collisions: Vec<(u16, u16)>,
    scratch: Scratch,
}

/// Buffers reused by every update.
#[derive(Debug, Clone, Default)]
struct Scratch {
    neighbours: Neighbours,
    crowd: Crowd,
    twists: Vec<[f32; 3]>,
    cmds: Vec<([f32; 3], bool)>,
    order: Vec<usize>,
    corr: Vec<[f32; 2]>,
}

impl World {
    /// A world at time 0 with the given agents (already placed; `params[k]` belongs to
    /// `agents[k]`) and time step `dt` (s).
    ///
    /// ```
    /// use navsim::core::behaviors::Hl;
    /// use navsim::core::kinematics::TwoWheels;
    /// use navsim::semantics::StillTolerance;
    /// use navsim::sim::agents::{Action, AgentParams, AgentState};
    /// use navsim::yaml::KinematicsConfig;
    /// use navsim::{Semantics, World};
    /// use std::f32::consts::{FRAC_PI_2, PI};
    ///
    /// // A 0.25 m disc looping between (10, 0) and (-10, 0) m at 1 m/s: HL with horizon 5 m,
    /// // no safety margin, no relaxation (τ = 0), η 0.5 s, aperture π, 101 directions.
    /// let kinematics = TwoWheels::new(&KinematicsConfig {
    ///     wheel_axis: 0.5,
    ///     max_speed: 1.0,
    ///     max_forward_speed: 1.0,
    ///     max_backward_speed: 0.0,
    ///     max_angular_speed: 4.0,
    /// });
    /// let hl = Hl::new(1.0, 4.0, 5.0, 0.0, 0.0, 0.5, PI, 101.0, FRAC_PI_2, 0.0, 0.5);
    /// let params = AgentParams {
    ///     radius: 0.25,
    ///     control_period: 0.0,
    ///     still: StillTolerance { speed: 0.01, angular: 0.01 },
    ///     kinematics,
    ///     hl,
    ///     range: 1.0,
    ///     waypoints: [[10.0, 0.0], [-10.0, 0.0]],
    ///     tolerance: 0.25,
    /// };
    /// // At the origin facing +x, at rest, before its first waypoint.
    /// let start = AgentState {
    ///     pos: [0.0, 0.0],
    ///     theta: 0.0,
    ///     vel: [0.0; 2],
    ///     w: 0.0,
    ///     cmd: [0.0; 3],
    ///     cmd_abs: false,
    ///     wp_index: -1,
    ///     action: Action::None,
    ///     target: None,
    ///     stuck_since: -1.0,
    ///     deadline: 0.0,
    /// };
    /// let mut world = World::new(Semantics::V022, 0.1, vec![params], vec![start]);
    /// assert_eq!((world.time, world.step), (0.0, 0));
    /// // Each update moves it 1 m/s * 0.1 s = 0.1 m towards (10, 0).
    /// world.update();
    /// assert_eq!(world.agents[0].pos, [0.1, 0.0]);
    /// for _ in 0..9 {
    ///     world.update();
    /// }
    /// assert!((world.agents[0].pos[0] - 1.0).abs() < 1e-5);
    /// assert_eq!(world.step, 10);
    /// ```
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

    /// Bounded state estimation of agent `i` over the crowd of this step: fills the neighbour
    /// cache (agent `j` in slot `j`).
    fn sense(&mut self, i: usize) {
        let (a, p) = (&self.agents[i], &self.params[i]);
        let sensor = p.hl.sensor(a.pos, p.radius, p.range);
        let sc = &mut self.scratch;
        sc.neighbours.sense(&sc.crowd, i, &sensor);
    }

    /// One `World::update(dt)`: control of every agent on the state at the start of the step,
    /// actuation, collision resolution and recording, time and step increment.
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
    /// # // As in `World::new`, but with HL speed 0 m/s: the agent never moves.
    /// # let kinematics = TwoWheels::new(&KinematicsConfig {
    /// #     wheel_axis: 0.5,
    /// #     max_speed: 1.0,
    /// #     max_forward_speed: 1.0,
    /// #     max_backward_speed: 0.0,
    /// #     max_angular_speed: 4.0,
    /// # });
    /// # let hl = Hl::new(0.0, 4.0, 5.0, 0.0, 0.0, 0.5, PI, 101.0, FRAC_PI_2, 0.0, 0.5);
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
    /// // Two agents that do not move (HL speed 0), discs of 0.25 m with centres 0.3 m apart: they
    /// // overlap by 0.2 m, and each is pushed 0.2 / 2 + 0.001 = 0.101 m away from the other.
    /// let other = AgentState { pos: [0.3, 0.0], ..start.clone() };
    /// let mut world = World::new(Semantics::V022, 0.1, vec![params.clone(), params], vec![start, other]);
    /// world.update();
    /// assert_eq!(world.step_collisions, [(0, 1)]);
    /// assert!((world.agents[0].pos[0] + 0.101).abs() < 1e-6);
    /// assert!((world.agents[1].pos[0] - 0.401).abs() < 1e-6);
    /// assert_eq!((world.step, world.time), (1, 0.1));
    /// ```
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
        let crowd = &mut self.scratch.crowd;
        crowd.clear();
        for (a, p) in self.agents.iter().zip(&self.params) {
            crowd.push(a.pos, a.vel, p.radius);
        }
        crowd.finish();
        self.scratch
            .neighbours
            .set_path(crate::core::simd::active());
        // Sensing reads only positions and velocities, which change in the actuation loop below,
        // so the crowd is taken once and control of agent i can follow its own sensing directly.
        for i in 0..n {
            self.agents[i].deadline -= dt;
            if self.agents[i].deadline > 0.0 {
                continue;
            }
            if sem.stuck_test_before_control() {
                self.agents[i].stuck_bookkeeping(&self.params[i], time, twists[i], cmds[i].0);
            }
            self.sense(i);
            self.agents[i].task_update(&self.params[i], sem, twists[i]);
            self.agents[i].deadline += self.params[i].control_period;
            if self.agents[i].action == Action::Running {
                self.agents[i].tick(&self.params[i], sem, twists[i]);
            }
            if self.agents[i].action == Action::Success {
                self.agents[i].action = Action::None;
            }
            let (c, c_abs) =
                if sem.idle_controller_skips_behavior() && self.agents[i].action == Action::None {
                    ([0.0, 0.0, 0.0], true)
                } else {
                    self.agents[i].compute_cmd(
                        &self.params[i],
                        sem,
                        dt,
                        &self.scratch.neighbours,
                        cmds[i].0,
                        cmds[i].1,
                    )
                };
            self.agents[i].cmd = c;
            self.agents[i].cmd_abs = c_abs;
            if !sem.stuck_test_before_control() {
                self.agents[i].stuck_bookkeeping(&self.params[i], time, twists[i], c);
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
        let mut corr = std::mem::take(&mut self.scratch.corr);
        corr.clear();
        corr.resize(n, [0.0, 0.0]);
        self.step_collisions.clear();
        // Most steps have no overlap: the sort and the ordered loop are then skipped, and every
        // position gets its zero correction as before (callgrind: docs/simulator.md).
        if self.any_overlap() {
            let mut order = std::mem::take(&mut self.scratch.order);
            order.clear();
            order.extend(0..n);
            let agents = &self.agents;
            order.sort_by(|&a, &b| {
                agents[a].pos[1]
                    .partial_cmp(&agents[b].pos[1])
                    .unwrap_or(std::cmp::Ordering::Equal)
            });
            for i in 0..n {
                for &j in order.iter() {
                    if j <= i {
                        continue;
                    }
                    let (d, nn, pen) = self.contact(i, j);
                    if separated(pen) {
                        continue;
                    }
                    let (ux, uy) = push_apart(&mut corr, i, j, d, nn, pen);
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
            self.scratch.order = order;
        }
        for (a, c) in self.agents.iter_mut().zip(corr.iter()) {
            a.pos[0] += c[0];
            a.pos[1] += c[1];
        }
        self.scratch.corr = corr;
    }

    /// The discs of agents `i` and `j`: `d = p_i - p_j`, its norm and the penetration
    /// `|d| - r_i - r_j` (m; see [`separated`]).
    #[inline]
    fn contact(&self, i: usize, j: usize) -> ([f32; 2], f32, f32) {
        let (pi, pj) = (self.agents[i].pos, self.agents[j].pos);
        let d = [pi[0] - pj[0], pi[1] - pj[1]];
        let nn = norm2(d[0], d[1]);
        (d, nn, nn - self.params[i].radius - self.params[j].radius)
    }

    /// Whether some pair `i < j` overlaps ([`World::contact`]). The overlap of a pair depends
    /// only on the positions, which the resolution loop does not change, so visiting the pairs
    /// in index order gives its answer without sorting them.
    fn any_overlap(&self) -> bool {
        let n = self.agents.len();
        (0..n).any(|i| (i + 1..n).any(|j| !separated(self.contact(i, j).2)))
    }

    /// navground's early termination: every agent stuck since more than 1 s (at the time after
    /// the last update's increment). Agents with looping waypoints are never idle.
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
    /// # // As in `World::new`, but with HL aperture 0 rad: the agent never moves.
    /// # let kinematics = TwoWheels::new(&KinematicsConfig {
    /// #     wheel_axis: 0.5,
    /// #     max_speed: 1.0,
    /// #     max_forward_speed: 1.0,
    /// #     max_backward_speed: 0.0,
    /// #     max_angular_speed: 4.0,
    /// # });
    /// # let hl = Hl::new(1.0, 4.0, 5.0, 0.0, 0.0, 0.5, 0.0, 101.0, FRAC_PI_2, 0.0, 0.5);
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
    /// // An agent with aperture 0 searches no direction: it has a target but never moves. Under
    /// // 0.2.2 the stuck test of update 2 (at t = 0.1 s, on update 1's zero twist and command) marks
    /// // it stuck since 0.1 s; "stuck for more than 1 s" then needs t > 1.1 s.
    /// let mut world = World::new(Semantics::V022, 0.1, vec![params], vec![start]);
    /// for _ in 0..10 {
    ///     world.update();
    /// }
    /// assert_eq!(world.agents[0].stuck_since, 0.1);
    /// assert!(!world.all_stuck()); // t = 1.0 s
    /// for _ in 0..5 {
    ///     world.update();
    /// }
    /// assert!(world.all_stuck()); // t = 1.5 s
    /// ```
    pub fn all_stuck(&self) -> bool {
        let lim = self.time - 1.0;
        self.agents
            .iter()
            .all(|a| a.stuck_since >= 0.0 && a.stuck_since < lim)
    }
}

/// Whether two discs of penetration `pen` (m) are apart: `pen > 0`; a NaN penetration counts as
/// an overlap, as in navground's `if (pen > 0) continue;`.
#[inline]
fn separated(pen: f32) -> bool {
    pen > 0.0
}

/// navground's overlap resolution for one pair of discs: `i` and `j` (centres `d = p_i − p_j` apart,
/// distance `nn`, penetration `pen` ≤ 0, m) are each pushed by half the penetration plus 1 mm
/// along the unit vector, accumulated into `corr`; returns that unit vector (from `j` to `i`).
/// The operations, their order and the f64 step are navground's (bit-exact positions).
///
/// ```text
/// k = f32(−f64(pen)/2 + 1e-3);  corr[i] += k·u;  corr[j] −= k·u;  u = d / nn
/// ```
#[inline]
pub(crate) fn push_apart(
    corr: &mut [[f32; 2]],
    i: usize,
    j: usize,
    d: [f32; 2],
    nn: f32,
    pen: f32,
) -> (f32, f32) {
    let ux = d[0] / nn;
    let uy = d[1] / nn;
    let k = (-(pen as f64) * 0.5 + 1e-3) as f32;
    corr[i][0] += k * ux;
    corr[i][1] += k * uy;
    corr[j][0] -= k * ux;
    corr[j][1] -= k * uy;
    (ux, uy)
}
