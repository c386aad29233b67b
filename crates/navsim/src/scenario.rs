//! The Cross scenario: parameter sampling in navground's draw order, uniform placement in
//! `[-p, p]²`, `space_agents_apart`, looping waypoint tasks and initial orientations.

use crate::config::{ExperimentConfig, GroupConfig, Param};
use crate::f32math::norm2;
use crate::hl::Hl;
use crate::kinematics::TwoWheels;
use crate::rng::WorldRng;
use crate::semantics::{Semantics, StillTolerance};
use crate::world::{Action, AgentParams, AgentState, World};

/// The parameters a run drew for its first agent (the paper samples them `once`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SampledParams {
    pub safety_margin: f32,
    pub eta: f32,
    pub tau: f32,
}

/// Samples `Param`s; `once` values are drawn on first use and reused.
struct Sampler<'a> {
    rng: &'a mut WorldRng,
    once: std::collections::HashMap<(usize, &'static str), f32>,
}

impl Sampler<'_> {
    fn get(&mut self, group: usize, name: &'static str, p: Param) -> f32 {
        match p {
            Param::Const(x) => x,
            Param::Uniform { from, to, once } => {
                if once && let Some(v) = self.once.get(&(group, name)) {
                    return *v;
                }
                let v = self.rng.uniform_f32(from, to);
                if once {
                    self.once.insert((group, name), v);
                }
                v
            }
        }
    }
}

fn make_params(s: &mut Sampler, gi: usize, g: &GroupConfig, sem: Semantics) -> AgentParams {
    let kin = TwoWheels::new(&g.kinematics);
    let b = &g.behavior;
    // HL-specific properties in alphabetical order, then the generic behaviour fields in
    // navground's fixed order (optimal_speed, optimal_angular_speed, horizon, ..., rotation_tau,
    // safety_margin).
    let aperture = s.get(gi, "aperture", b.aperture);
    let barrier_angle = s.get(gi, "barrier_angle", b.barrier_angle);
    let epsilon = s.get(gi, "epsilon", b.epsilon);
    let eta = s.get(gi, "eta", b.eta);
    let resolution = s.get(gi, "resolution", b.resolution);
    let tau = s.get(gi, "tau", b.tau);
    let optimal_speed = b
        .optimal_speed
        .map(|p| s.get(gi, "optimal_speed", p))
        .unwrap_or(kin.max_speed);
    let optimal_angular = b
        .optimal_angular_speed
        .map(|p| s.get(gi, "optimal_angular_speed", p))
        .unwrap_or(kin.max_angular);
    let horizon = s.get(gi, "horizon", b.horizon).max(0.0);
    let rotation_tau = s.get(gi, "rotation_tau", b.rotation_tau);
    let safety_margin = s.get(gi, "safety_margin", b.safety_margin);
    let speed = optimal_speed.clamp(-kin.max_speed, kin.max_speed);
    let angular = optimal_angular.clamp(-kin.max_angular, kin.max_angular);
    AgentParams {
        radius: g.radius,
        control_period: g.control_period,
        still: StillTolerance {
            speed: sem.speed_tolerance(g.speed_tolerance),
            angular: g.angular_speed_tolerance,
        },
        kinematics: kin,
        hl: Hl::new(
            speed,
            angular,
            horizon,
            safety_margin,
            tau,
            eta,
            aperture,
            resolution,
            barrier_angle,
            epsilon,
            rotation_tau,
        ),
        range: g.range,
        waypoints: [[0.0; 2]; 2],
        tolerance: 0.0,
    }
}

/// Agent order of navground's single-leaf STR-tree: ascending y, stable.
fn tree_order(pos: &[[f32; 2]]) -> Vec<usize> {
    let mut o: Vec<usize> = (0..pos.len()).collect();
    o.sort_by(|&a, &b| {
        pos[a][1]
            .partial_cmp(&pos[b][1])
            .unwrap_or(std::cmp::Ordering::Equal)
    });
    o
}

/// `space_agents_apart(agent_margin, with_safety_margin, 10)`.
fn space_apart(pos: &mut [[f32; 2]], radius: &[f32], margin: &[f32]) {
    let n = pos.len();
    for _ in 0..10 {
        let mut corr = vec![[0.0f32; 2]; n];
        let mut hit = false;
        let order = tree_order(pos);
        for i in 0..n {
            for &j in &order {
                if j <= i {
                    continue;
                }
                let dx = pos[i][0] - pos[j][0];
                let dy = pos[i][1] - pos[j][1];
                let nn = norm2(dx, dy);
                let pen = nn - radius[i] - radius[j] - margin[i];
                if pen > 0.0 {
                    continue;
                }
                hit = true;
                let ux = dx / nn;
                let uy = dy / nn;
                let k = (-(pen as f64) * 0.5 + 1e-3) as f32;
                corr[i][0] += k * ux;
                corr[i][1] += k * uy;
                corr[j][0] -= k * ux;
                corr[j][1] -= k * uy;
            }
        }
        for (p, c) in pos.iter_mut().zip(&corr) {
            p[0] += c[0];
            p[1] += c[1];
        }
        if !hit {
            break;
        }
    }
}

/// Builds run `seed`'s initial world (navground `CrossScenario::init_world`).
pub fn init_world(cfg: &ExperimentConfig, seed: u32, sem: Semantics) -> (World, SampledParams) {
    let sc = &cfg.scenario;
    let mut rng = WorldRng::new(seed);
    let mut params = Vec::new();
    {
        let mut s = Sampler {
            rng: &mut rng,
            once: Default::default(),
        };
        for (gi, g) in sc.groups.iter().enumerate() {
            for _ in 0..g.number {
                params.push(make_params(&mut s, gi, g, sem));
            }
        }
    }
    let n = params.len();
    let p = (0.5 * sc.side - sc.target_margin).max(0.0);
    let mut pos = Vec::with_capacity(n);
    for _ in 0..n {
        let x = rng.uniform_f32(-p, p);
        let y = rng.uniform_f32(-p, p);
        pos.push([x, y]);
    }
    let radius: Vec<f32> = params.iter().map(|a| a.radius).collect();
    let margin: Vec<f32> = params
        .iter()
        .map(|a| {
            if sc.add_safety_to_agent_margin {
                sc.agent_margin + a.hl.safety_margin
            } else {
                sc.agent_margin
            }
        })
        .collect();
    space_apart(&mut pos, &radius, &margin);
    let t = 0.5 * sc.side;
    let targets = [[t, 0.0], [-t, 0.0], [0.0, t], [0.0, -t]];
    let mut agents = Vec::with_capacity(n);
    for (k, (a, q)) in params.iter_mut().zip(&pos).enumerate() {
        let tg = targets[k % 4];
        a.waypoints = [tg, [-tg[0], -tg[1]]];
        a.tolerance = sc.tolerance;
        agents.push(AgentState {
            pos: *q,
            theta: (tg[1] - q[1]).atan2(tg[0] - q[0]),
            vel: [0.0, 0.0],
            w: 0.0,
            cmd: [0.0; 3],
            cmd_abs: false,
            wp_index: -1,
            action: Action::None,
            target: None,
            stuck_since: -1.0,
            deadline: 0.0,
        });
    }
    let sampled = params
        .first()
        .map(|a| SampledParams {
            safety_margin: a.hl.safety_margin,
            eta: a.hl.eta,
            tau: a.hl.tau,
        })
        .unwrap_or(SampledParams {
            safety_margin: 0.0,
            eta: 0.0,
            tau: 0.0,
        });
    (World::new(sem, cfg.time_step, params, agents), sampled)
}
