//! Parameter sampling in navground's draw order: constants and `uniform` samplers (per agent
//! or `once` per run), and navground's agent sampler building every agent's parameters.

use crate::core::behaviors::Hl;
use crate::core::kinematics::TwoWheels;
use crate::semantics::{Semantics, StillTolerance};
use crate::sim::agents::AgentParams;
use crate::sim::rng::WorldRng;
use crate::yaml::{GroupConfig, Param};

/// The parameters a run drew for its first agent (the paper samples them `once`).
///
/// ```
/// use navsim::{ExperimentConfig, Semantics, init_world};
///
/// // The paper's collision config draws τ, η in [0, 1] s and σ in [0, 0.1] m `once` per run:
/// // every agent shares the first agent's values.
/// let cfg = ExperimentConfig::paper_collision();
/// let (world, sp) = init_world(&cfg, 3, Semantics::V022);
/// assert!((0.0..=0.1).contains(&sp.safety_margin));
/// assert!((0.0..=1.0).contains(&sp.eta) && (0.0..=1.0).contains(&sp.tau));
/// assert!(world.params.iter().all(|p| (p.hl.safety_margin, p.hl.eta, p.hl.tau) == (sp.safety_margin, sp.eta, sp.tau)));
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SampledParams {
    /// HL safety margin σ (m).
    pub safety_margin: f32,
    /// HL time to collision η (s).
    pub eta: f32,
    /// HL relaxation time τ (s).
    pub tau: f32,
}

/// Samples `Param`s; `once` values are drawn on first use and reused.
pub(crate) struct Sampler<'a> {
    rng: &'a mut WorldRng,
    once: std::collections::HashMap<(usize, &'static str), f32>,
}

impl<'a> Sampler<'a> {
    /// A sampler drawing from `rng`, with no `once` value drawn yet.
    pub(crate) fn new(rng: &'a mut WorldRng) -> Self {
        Self {
            rng,
            once: Default::default(),
        }
    }

    /// The value of parameter `name` of group `group`: one draw per call, or per run if `once`.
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

/// navground's agent sampler: the parameters of one agent of group `gi`, drawn in navground's
/// order.
pub(crate) fn make_params(
    s: &mut Sampler,
    gi: usize,
    g: &GroupConfig,
    sem: Semantics,
) -> AgentParams {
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
