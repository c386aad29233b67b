//! The HL ("human-like", Guzzi et al. 2013) behaviour: direction search over dynamic free
//! distances, static free distance speed limit, in navground's f32 operation order.

use crate::f32math::{cpp_min, norm2};
use crate::semantics::Semantics;
use wide::f32x4;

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

/// Number of neighbours processed together by the dynamic free distance.
pub const LANES: usize = 4;

/// [`LANES`] neighbours in structure-of-arrays form; unused lanes hold a neighbour that never
/// constrains (`δ = 0`, so `B = 0`, and `C = 1 > 0`).
#[derive(Debug, Clone, Copy)]
pub struct Lanes {
    pub dx: f32x4,
    pub dy: f32x4,
    pub vx: f32x4,
    pub vy: f32x4,
    pub c: f32x4,
    /// `|δ|`
    pub nd: f32x4,
}

/// The perceived neighbours of one agent: a list (static free distance) and lanes (dynamic).
#[derive(Debug, Clone, Default)]
pub struct Neighbours {
    pub list: Vec<Neighbour>,
    pub lanes: Vec<Lanes>,
}

impl Neighbours {
    pub fn clear(&mut self) {
        self.list.clear();
        self.lanes.clear();
    }

    /// Adds a neighbour to the list; call [`Neighbours::pack`] when the list is complete.
    pub fn push(&mut self, n: Neighbour) {
        self.list.push(n);
    }

    /// Rebuilds the lanes from the list.
    pub fn pack(&mut self) {
        self.lanes.clear();
        for chunk in self.list.chunks(LANES) {
            let mut a = [[0.0f32; LANES]; 6];
            a[4] = [1.0; LANES];
            for (k, n) in chunk.iter().enumerate() {
                a[0][k] = n.dx;
                a[1][k] = n.dy;
                a[2][k] = n.vx;
                a[3][k] = n.vy;
                a[4][k] = n.c;
                a[5][k] = norm2(n.dx, n.dy);
            }
            let [dx, dy, vx, vy, c, nd] = a.map(f32x4::from);
            self.lanes.push(Lanes {
                dx,
                dy,
                vx,
                vy,
                c,
                nd,
            });
        }
    }
}

const ZERO: f32x4 = f32x4::ZERO;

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

    /// Dynamic free distance along direction `(ex, ey)` at the target speed: the minimum over
    /// neighbours of the distance travelled until first contact with the inflated disc, starting
    /// from the horizon; 0 if one neighbour blocks (already overlapping and not moving away).
    /// Element-wise f32 operations per lane (IEEE exact, as navground's scalar loop); the minimum
    /// does not depend on the order.
    #[inline]
    fn dynamic_free_distance(&self, ex: f32, ey: f32, ns: &[Lanes]) -> f32 {
        let s = self.speed;
        let vx = s * ex;
        let vy = s * ey;
        let (vx, vy, sv) = (f32x4::splat(vx), f32x4::splat(vy), f32x4::splat(s));
        let cos_b = f32x4::splat(self.cos_barrier);
        let inf = f32x4::splat(f32::INFINITY);
        let mut acc = inf;
        for l in ns {
            let dvx = vx - l.vx;
            let dvy = vy - l.vy;
            let b = l.dx * dvx + l.dy * dvy;
            let a = dvx * dvx + dvy * dvy;
            let thr = a.sqrt() * l.nd * cos_b;
            let d = b * b - a * l.c;
            let dist = sv * (b - d.sqrt()) / a;
            // outside the inflated disc: a contact ahead, else none (+inf)
            let ahead = b.simd_gt(ZERO) & d.simd_ge(ZERO) & dist.simd_ge(ZERO);
            let outside = ahead.bitselect(dist, inf);
            // inside: blocked (0) unless moving away enough
            let inside = b.simd_lt(thr).bitselect(inf, ZERO);
            let v = l.c.simd_lt(ZERO).bitselect(inside, outside);
            acc = v.simd_lt(acc).bitselect(v, acc);
        }
        let acc = acc.to_array();
        let mut free = self.horizon;
        for v in acc {
            if v < free {
                free = v;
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
        ns: &Neighbours,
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
            for (k, state) in out.iter_mut().enumerate() {
                let off = if k == 0 { ang } else { -ang };
                let inside = sem.normalize(rel + off).abs() < self.aperture;
                if *state == 1 && !inside {
                    *state = 2;
                }
                if *state == 0 && inside {
                    *state = 1;
                }
                if inside {
                    let a = start + off;
                    let (ex, ey) = (a.cos(), a.sin());
                    let f = self.dynamic_free_distance(ex, ey, &ns.lanes);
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
        let sd = self.static_free_distance(sem, a, ex, ey, &ns.list);
        let v = cpp_min(self.speed, sd / self.eta);
        [v * ex, v * ey]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pack_keeps_values() {
        let mut ns = Neighbours::default();
        for k in 0..11 {
            ns.push(Neighbour {
                dx: k as f32,
                dy: 2.0 * k as f32,
                vx: 0.5,
                vy: -0.5,
                c: k as f32 - 3.0,
            });
        }
        ns.pack();
        assert_eq!(ns.lanes.len(), 3);
        let dx = ns.lanes[2].dx.to_array();
        assert_eq!(dx, [8.0, 9.0, 10.0, 0.0]);
        assert_eq!(ns.lanes[2].c.to_array()[3], 1.0);
        assert_eq!(ns.lanes[0].c.to_array()[0], -3.0);
    }

    /// navground.md §6.2 read as a scalar loop.
    fn scalar_dynamic(hl: &Hl, ex: f32, ey: f32, ns: &[Neighbour]) -> f32 {
        let s = hl.speed;
        let (vx, vy) = (s * ex, s * ey);
        let mut free = hl.horizon;
        for n in ns {
            let (dvx, dvy) = (vx - n.vx, vy - n.vy);
            let b = n.dx * dvx + n.dy * dvy;
            if n.c < 0.0 {
                let a = dvx * dvx + dvy * dvy;
                if b < a.sqrt() * norm2(n.dx, n.dy) * hl.cos_barrier {
                    continue;
                }
                return 0.0;
            }
            if b <= 0.0 {
                continue;
            }
            let a = dvx * dvx + dvy * dvy;
            let d = b * b - a * n.c;
            if d < 0.0 {
                continue;
            }
            let dist = s * (b - d.sqrt()) / a;
            if dist >= 0.0 && dist < free {
                free = dist;
            }
        }
        free
    }

    #[test]
    fn lanes_equal_scalar_loop() {
        let hl = Hl::new(
            0.12,
            3.5,
            5.0,
            0.05,
            0.5,
            0.5,
            std::f32::consts::PI,
            101.0,
            std::f32::consts::FRAC_PI_2,
            0.0,
            0.5,
        );
        let mut rng = crate::rng::WorldRng::new(7);
        for trial in 0..2000 {
            let mut ns = Neighbours::default();
            let count = 1 + trial % 19;
            for _ in 0..count {
                let pj = [rng.uniform_f32(-2.0, 2.0), rng.uniform_f32(-2.0, 2.0)];
                let vj = [rng.uniform_f32(-0.15, 0.15), rng.uniform_f32(-0.15, 0.15)];
                ns.push(hl.neighbour([0.0, 0.0], 0.08, pj, 0.08, vj));
            }
            ns.pack();
            let a = rng.uniform_f32(-3.0, 3.0);
            let (ex, ey) = (a.cos(), a.sin());
            let v = hl.dynamic_free_distance(ex, ey, &ns.lanes);
            let r = scalar_dynamic(&hl, ex, ey, &ns.list);
            assert_eq!(
                v.to_bits(),
                r.to_bits(),
                "trial {trial}: lanes {v} scalar {r}"
            );
        }
    }
}
