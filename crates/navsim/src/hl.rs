//! The HL ("human-like", Guzzi et al. 2013) behaviour: direction search over dynamic free
//! distances, static free distance speed limit, in navground's f32 operation order.

use crate::f32math::{cpp_min, norm2};
use crate::semantics::Semantics;

/// Per-agent HL constants (derived once per run).
#[derive(Debug, Clone)]
pub struct Hl {
    /// target speed (m/s), `clamp(optimal_speed, ±V)`
    pub speed: f32,
    /// target angular speed (rad/s)
    pub angular_speed: f32,
    /// m
    pub horizon: f32,
    /// m
    pub safety_margin: f32,
    /// s
    pub tau: f32,
    /// s
    pub eta: f32,
    /// rad
    pub aperture: f32,
    /// rad
    pub barrier_angle: f32,
    pub cos_barrier: f32,
    /// m
    pub epsilon: f32,
    /// s
    pub rotation_tau: f32,
    /// Search angles `ang_j` (f32 accumulation of `da`, `ang_j < 1.6`) and `cos`, `sin` of them.
    pub angs: Vec<Angle>,
}

/// One search angle magnitude and a lower bound of every distance-to-virtual-target of the
/// candidates at this or a larger angle (used to stop the search early without changing its
/// result).
#[derive(Debug, Clone, Copy)]
pub struct Angle {
    pub ang: f32,
    pub cos: f32,
    pub sin: f32,
    pub lower_bound: f64,
}

/// A perceived neighbour relative to the agent (HL cache).
#[derive(Debug, Clone, Copy)]
pub struct Neighbour {
    /// `p_j - p` (m)
    pub dx: f32,
    pub dy: f32,
    /// absolute velocity of the neighbour (m/s)
    pub vx: f32,
    pub vy: f32,
    /// `|δ|² - m²` with `m = r + σ + r_j`
    pub c: f32,
}

impl Hl {
    /// Builds the angle table for `aperture` and `resolution` (clamped to [1, 361]).
    #[allow(clippy::too_many_arguments)]
    pub fn new(
        speed: f32,
        angular_speed: f32,
        horizon: f32,
        safety_margin: f32,
        tau: f32,
        eta: f32,
        aperture: f32,
        resolution: f32,
        barrier_angle: f32,
        epsilon: f32,
        rotation_tau: f32,
    ) -> Self {
        let resolution = (resolution as i64).clamp(1, 361) as f32;
        let da = 2.0 * aperture / resolution;
        let mut angs = Vec::new();
        let mut ang = 0.0f32;
        let h = horizon as f64;
        while ang < 1.6 {
            let s = ang.sin();
            // computed distances are >= H|sin(ang)| up to f32 rounding (< 3e-5 in the radicand)
            let hs = h * s as f64;
            let lb = if angs.is_empty() {
                f64::NEG_INFINITY
            } else {
                (hs * hs - 1e-4).max(0.0).sqrt() * (1.0 - 1e-6)
            };
            angs.push(Angle {
                ang,
                cos: ang.cos(),
                sin: s,
                lower_bound: lb,
            });
            if da <= 0.0 {
                break;
            }
            ang += da;
        }
        for k in (0..angs.len().saturating_sub(1)).rev() {
            angs[k].lower_bound = angs[k].lower_bound.min(angs[k + 1].lower_bound);
        }
        Self {
            speed,
            angular_speed,
            horizon,
            safety_margin: safety_margin.max(0.0),
            tau,
            eta,
            aperture,
            barrier_angle,
            cos_barrier: barrier_angle.cos(),
            epsilon,
            rotation_tau,
            angs,
        }
    }

    /// Neighbour cache entry for own position `p`, own radius `r`, neighbour at `pj` with radius
    /// `rj` and velocity `vj`.
    #[inline]
    pub fn neighbour(&self, p: [f32; 2], r: f32, pj: [f32; 2], rj: f32, vj: [f32; 2]) -> Neighbour {
        let mut dx = pj[0] - p[0];
        let mut dy = pj[1] - p[1];
        let m = r + self.safety_margin + rj;
        if self.epsilon > 0.0 {
            let d = norm2(dx, dy);
            if d - m < self.epsilon {
                let k = (m + self.epsilon) / d;
                dx *= k;
                dy *= k;
            }
        }
        Neighbour {
            dx,
            dy,
            vx: vj[0],
            vy: vj[1],
            c: dx * dx + dy * dy - m * m,
        }
    }

    /// Dynamic free distance along direction `(ex, ey)` at the target speed, starting from the
    /// horizon; 0 as soon as one neighbour blocks.
    #[inline]
    fn dynamic_free_distance(&self, ex: f32, ey: f32, ns: &[Neighbour]) -> f32 {
        let s = self.speed;
        let vx = s * ex;
        let vy = s * ey;
        let mut free = self.horizon;
        for n in ns {
            let dvx = vx - n.vx;
            let dvy = vy - n.vy;
            let b = n.dx * dvx + n.dy * dvy;
            if n.c < 0.0 {
                let a = dvx * dvx + dvy * dvy;
                let thr = a.sqrt() * norm2(n.dx, n.dy) * self.cos_barrier;
                if b < thr {
                    continue;
                }
                return 0.0;
            }
            if !(b > 0.0) {
                continue;
            }
            let a = dvx * dvx + dvy * dvy;
            let d = b * b - a * n.c;
            if !(d >= 0.0) {
                continue;
            }
            let dist = s * (b - d.sqrt()) / a;
            if !(dist >= 0.0) {
                continue;
            }
            if dist < free {
                free = dist;
            }
        }
        free
    }

    /// Static free distance along absolute direction `a` (unit `(ex, ey)`).
    #[inline]
    fn static_free_distance(
        &self,
        sem: Semantics,
        a: f32,
        ex: f32,
        ey: f32,
        ns: &[Neighbour],
    ) -> f32 {
        let mut sd = self.horizon;
        for n in ns {
            if n.c < 0.0 {
                let gamma = n.dy.atan2(n.dx);
                if sem.normalize(a - gamma).abs() < self.barrier_angle {
                    return 0.0;
                }
                continue;
            }
            let b = n.dx * ex + n.dy * ey;
            if b < 0.0 {
                continue;
            }
            let d = b * b - n.c;
            if d < 0.0 {
                continue;
            }
            let ds = b - d.sqrt();
            if ds < 0.0 {
                continue;
            }
            if ds < sd {
                sd = ds;
            }
            if sd == 0.0 {
                break;
            }
        }
        sd
    }

    /// Desired absolute velocity towards `target` from pose `(p, theta)` (navground's
    /// `desired_velocity_towards_point`). Candidates are visited in navground's order (offset 0,
    /// then +da, -da, +2da, ...); ties keep the earlier one.
    pub fn desired_velocity(
        &self,
        sem: Semantics,
        p: [f32; 2],
        theta: f32,
        target: [f32; 2],
        ns: &[Neighbour],
    ) -> [f32; 2] {
        let h = self.horizon;
        let start = (target[1] - p[1]).atan2(target[0] - p[0]);
        let rel = start - theta;
        let mut best_dist = h;
        let mut best: Option<(f32, f32, f32)> = None; // (a, cos a, sin a)
        let mut out = [0u8; 2];
        for t in &self.angs {
            if out[0] == 2 && out[1] == 2 {
                break;
            }
            if t.lower_bound > best_dist as f64 {
                break;
            }
            let ang = t.ang;
            for k in 0..2 {
                let off = if k == 0 { ang } else { -ang };
                let inside = sem.normalize(rel + off).abs() < self.aperture;
                if out[k] == 1 && !inside {
                    out[k] = 2;
                }
                if out[k] == 0 && inside {
                    out[k] = 1;
                }
                if inside {
                    let a = start + off;
                    let (ex, ey) = (a.cos(), a.sin());
                    let f = self.dynamic_free_distance(ex, ey, ns);
                    let d = if t.cos * h < f {
                        (t.sin * h).abs()
                    } else {
                        (h * h + f * f - 2.0 * f * h * t.cos).sqrt()
                    };
                    if d < best_dist {
                        best_dist = d;
                        best = Some((a, ex, ey));
                    }
                }
                if ang == 0.0 {
                    break;
                }
            }
        }
        let Some((a, ex, ey)) = best else {
            return [0.0, 0.0];
        };
        let sd = self.static_free_distance(sem, a, ex, ey, ns);
        let v = cpp_min(self.speed, sd / self.eta);
        [v * ex, v * ey]
    }
}
