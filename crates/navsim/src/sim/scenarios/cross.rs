//! The Cross scenario: agents sampled group by group, placed uniformly in `[-p, p]²`
//! (`p = side/2 - target_margin`), spaced apart, with looping waypoint tasks between opposite
//! sides of a square of side `side` and initial orientations towards their first waypoint.

use crate::core::f32math::norm2;
use crate::semantics::Semantics;
use crate::sim::agents::{Action, AgentState};
use crate::sim::rng::WorldRng;
use crate::sim::sampling::{SampledParams, Sampler, make_params};
use crate::sim::world::{World, push_apart};
use crate::yaml::ExperimentConfig;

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
                push_apart(&mut corr, i, j, [dx, dy], nn, pen);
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

/// Builds run `seed`'s initial world (navground `CrossScenario::init_world`; the seed is the
/// run index) and returns it with the parameters its first agent drew.
///
/// All draws come from one `std::mt19937(seed)` in navground's order: every agent's parameters,
/// then every agent's `(x, y)`. Agent `k` loops between the `k % 4`-th of `(s, 0)`, `(-s, 0)`,
/// `(0, s)`, `(0, -s)` (m, world frame, `s = side/2`) and its opposite, and starts facing the
/// first one (θ in rad, counter-clockwise from x).
///
/// ```
/// use navsim::{ExperimentConfig, Semantics, init_world};
///
/// let cfg = ExperimentConfig::paper_collision();
/// let (world, params) = init_world(&cfg, 0, Semantics::V022);
/// assert_eq!(world.agents.len(), cfg.agents());
/// assert_eq!((world.step, world.time), (0, 0.0));
/// assert!((0.0..=0.1).contains(&params.safety_margin));
/// // the same seed gives the same world, bit for bit
/// let (again, _) = init_world(&cfg, 0, Semantics::V022);
/// assert_eq!(world.agents[3].pos, again.agents[3].pos);
/// ```
pub fn init_world(cfg: &ExperimentConfig, seed: u32, sem: Semantics) -> (World, SampledParams) {
    let sc = &cfg.scenario;
    let mut rng = WorldRng::new(seed);
    let mut params = Vec::new();
    {
        let mut s = Sampler::new(&mut rng);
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
