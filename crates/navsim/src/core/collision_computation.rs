//! navground's collision computation for HL: the perceived neighbours of one agent and the free
//! distances along a direction before touching one of them.
//!
//! Neighbours are relative to the agent (`δ = p_j - p`, m, world frame) with absolute velocities
//! (m/s); directions are unit vectors `(ex, ey)` in the world frame.
//!
//! Layout: the neighbours live in fixed slots of 8 ([`Lanes8`], structure of arrays). The
//! sensing ([`Neighbours::sense`]) gives agent `j` of the [`Crowd`] slot `j`, so it needs no
//! compaction and can run 8 agents at a time; a slot that holds nobody (the agent itself, an
//! agent out of range, the padding after the last agent) holds the neutral entry (`δ = 0`,
//! `v = 0`, `C = 1`), which constrains neither free distance. Both free distances are minima over
//! the neighbours, so the slot order does not change them (see [`free_distance`] for the one
//! place where it could, the sign of a zero, and why that sign is never read).

use crate::core::f32math::norm2;
use crate::core::simd::{self, LANES8, Lanes8, SimdPath};
use crate::semantics::Semantics;
use wide::f32x4;

mod neighbours;
pub use neighbours::Neighbours;

/// A perceived neighbour relative to the agent (HL cache).
///
/// ```
/// use navsim::core::collision_computation::Neighbour;
///
/// // Discs of radius 0.25 m (no safety margin), centres 0.3 m apart: m = 0.5 m, so
/// // C = 0.3² - 0.5² = -0.16 m² < 0, they overlap.
/// let (dx, m) = (0.3f32, 0.5f32);
/// let n = Neighbour { dx, dy: 0.0, vx: 0.0, vy: 0.0, c: dx * dx - m * m };
/// assert!(n.c < 0.0 && (n.c + 0.16).abs() < 1e-6);
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Neighbour {
    /// x of `δ = p_j - p` (m), pushed out to `m + ε` when closer than `ε` beyond contact.
    pub dx: f32,
    /// y of `δ` (m).
    pub dy: f32,
    /// Absolute velocity of the neighbour, x (m/s).
    pub vx: f32,
    /// Absolute velocity of the neighbour, y (m/s).
    pub vy: f32,
    /// `|δ|² - m²` (m²) with `m = r + σ + r_j`: negative when the inflated discs overlap.
    pub c: f32,
}

/// What one agent's Bounded state estimation and HL's neighbour cache need of the agent itself.
///
/// ```
/// use navsim::core::collision_computation::Sensor;
/// // At the origin, range 1 m, own radius 0.25 m + σ 0.125 m, ε 0.
/// let s = Sensor { pos: [0.0, 0.0], range: 1.0, inflated_radius: 0.375, epsilon: 0.0 };
/// // A still neighbour of radius 0.125 m at (1, 0): m = 0.5 m, C = 1 - 0.25 = 0.75 m².
/// let (n, nd) = s.entry(1.0, 0.0, 1.0, 0.125, [0.0, 0.0]);
/// assert_eq!((n.c, nd), (0.75, 1.0));
/// ```
#[derive(Debug, Clone, Copy)]
pub struct Sensor {
    /// The agent's position (m, world frame).
    pub pos: [f32; 2],
    /// Range (m): agent `j` is sensed when `|p_j - p| < range + r_j`.
    pub range: f32,
    /// `r + σ` (m), own radius plus HL's safety margin (`m = r + σ + r_j`, in this order).
    pub inflated_radius: f32,
    /// HL's ε (m): a neighbour closer than `m + ε` is pushed out to `m + ε`.
    pub epsilon: f32,
}

impl Sensor {
    /// HL's cache entry for a sensed neighbour at `δ = (dx, dy)` (m), `d = norm2(δ)`, radius
    /// `rj` (m), absolute velocity `vj` (m/s), with the entry's `|δ|` (m): `d` unless ε pushed
    /// the neighbour out. The scalar reference of the AVX sensing (same operations, same order).
    ///
    /// ```
    /// use navsim::core::collision_computation::Sensor;
    /// use navsim::core::f32math::norm2;
    /// // m = 0.375 + 0.125 = 0.5 m, ε = 0.25 m: a neighbour just touching (d = m) is pushed out
    /// // to m + ε = 0.75 m: C = 0.5625 - 0.25 = 0.3125 m².
    /// let s = Sensor { pos: [0.0, 0.0], range: 5.0, inflated_radius: 0.375, epsilon: 0.25 };
    /// let (n, nd) = s.entry(0.5, 0.0, 0.5, 0.125, [0.0, 0.0]);
    /// assert_eq!((n.dx, n.c, nd), (0.75, 0.3125, norm2(0.75, 0.0)));
    /// ```
    #[inline]
    pub fn entry(&self, dx: f32, dy: f32, d: f32, rj: f32, vj: [f32; 2]) -> (Neighbour, f32) {
        let (mut dx, mut dy, mut nd) = (dx, dy, d);
        let m = self.inflated_radius + rj;
        if self.epsilon > 0.0 && d - m < self.epsilon {
            let k = (m + self.epsilon) / d;
            dx *= k;
            dy *= k;
            nd = norm2(dx, dy);
        }
        let n = Neighbour {
            dx,
            dy,
            vx: vj[0],
            vy: vj[1],
            c: dx * dx + dy * dy - m * m,
        };
        (n, nd)
    }
}

/// The agents a sensor can see, in structure-of-arrays form (positions m and velocities m/s in
/// the world frame, radii m), padded to a multiple of [`LANES8`] with radius −∞ (never in range).
///
/// ```
/// use navsim::core::collision_computation::Crowd;
/// let mut crowd = Crowd::default();
/// crowd.push([1.0, 2.0], [0.0, 0.5], 0.08);
/// crowd.finish();
/// assert_eq!((crowd.len(), crowd.px.len()), (1, 8));
/// assert_eq!(crowd.r[1], f32::NEG_INFINITY);
/// ```
#[derive(Debug, Clone, Default)]
pub struct Crowd {
    /// x of each agent (m).
    pub px: Vec<f32>,
    /// y (m).
    pub py: Vec<f32>,
    /// Velocity x (m/s).
    pub vx: Vec<f32>,
    /// Velocity y (m/s).
    pub vy: Vec<f32>,
    /// Radius (m; −∞ in the padding).
    pub r: Vec<f32>,
    len: usize,
}

impl Crowd {
    /// Empties the crowd (keeping its storage, which the next pushes overwrite).
    pub fn clear(&mut self) {
        self.len = 0;
    }

    /// Appends an agent (call [`Crowd::finish`] after the last).
    pub fn push(&mut self, pos: [f32; 2], vel: [f32; 2], radius: f32) {
        let k = self.len;
        if self.px.len() <= k {
            for v in [
                &mut self.px,
                &mut self.py,
                &mut self.vx,
                &mut self.vy,
                &mut self.r,
            ] {
                v.resize(k + 1, 0.0);
            }
        }
        self.px[k] = pos[0];
        self.py[k] = pos[1];
        self.vx[k] = vel[0];
        self.vy[k] = vel[1];
        self.r[k] = radius;
        self.len += 1;
    }

    /// Pads to a multiple of [`LANES8`] agents: the slots from [`Crowd::len`] on hold position
    /// and velocity 0 and radius −∞.
    pub fn finish(&mut self) {
        let padded = self.len.div_ceil(LANES8) * LANES8;
        for v in [&mut self.px, &mut self.py, &mut self.vx, &mut self.vy] {
            v.truncate(self.len);
            v.resize(padded, 0.0);
        }
        self.r.truncate(self.len);
        self.r.resize(padded, f32::NEG_INFINITY);
    }

    /// Number of agents.
    pub fn len(&self) -> usize {
        self.len
    }

    /// Whether there is no agent.
    pub fn is_empty(&self) -> bool {
        self.len == 0
    }
}

/// Dynamic free distance (m) along direction `(ex, ey)` at the target `speed` (m/s): the
/// minimum over neighbours of the distance travelled until first contact with the inflated disc,
/// starting from `horizon` (m); 0 if one neighbour blocks (already overlapping, and the relative
/// velocity within the barrier angle of `δ`, given by its cosine `cos_barrier`).
///
/// Element-wise f32 operations per slot (IEEE exact, navground's scalar loop per neighbour) on
/// the neighbours' path: 4 slots at a time ([`wide::f32x4`]) or 8 (AVX). The minimum does not
/// depend on the slot order, except which of `+0` and `−0` a tie keeps; HL reads the result only
/// through `f²` and `2 f h cos` subtracted from a positive sum, where the sign cannot show. When
/// no neighbour overlaps the blocking test is skipped (it could only give the overlap case).
///
/// ```
/// use navsim::core::collision_computation::{Neighbour, Neighbours, free_distance};
///
/// // A neighbour 2 m ahead on x, m = 0.5 m (C = 3.75 m²); we move at 1 m/s, horizon 5 m,
/// // barrier angle π/2 (cosine 0).
/// let still = Neighbour { dx: 2.0, dy: 0.0, vx: 0.0, vy: 0.0, c: 3.75 };
/// let with = |n: Neighbour| {
///     let mut ns = Neighbours::default();
///     ns.push(n);
///     ns
/// };
/// // Still neighbour: contact after 2 - 0.5 = 1.5 m; sideways there is no contact (horizon).
/// assert_eq!(free_distance(&with(still), 1.0, 5.0, 0.0, 1.0, 0.0), 1.5);
/// assert_eq!(free_distance(&with(still), 1.0, 5.0, 0.0, 0.0, 1.0), 5.0);
/// // Coming at us at 1 m/s: the 1.5 m gap closes at 2 m/s, after 0.75 s, i.e. 0.75 m travelled.
/// assert_eq!(free_distance(&with(Neighbour { vx: -1.0, ..still }), 1.0, 5.0, 0.0, 1.0, 0.0), 0.75);
/// // Overlapping (0.25 m away, C = 0.0625 - 0.25 < 0): moving into it is blocked, away is free.
/// let touching = with(Neighbour { dx: 0.25, c: -0.1875, ..still });
/// assert_eq!(free_distance(&touching, 1.0, 5.0, 0.0, 1.0, 0.0), 0.0);
/// assert_eq!(free_distance(&touching, 1.0, 5.0, 0.0, -1.0, 0.0), 5.0);
/// ```
#[inline(always)]
pub fn free_distance(
    ns: &Neighbours,
    speed: f32,
    horizon: f32,
    cos_barrier: f32,
    ex: f32,
    ey: f32,
) -> f32 {
    let k = simd::Kernel {
        speed,
        horizon,
        cos_barrier,
        ex,
        ey,
    };
    #[cfg(target_arch = "x86_64")]
    if ns.path == SimdPath::Avx {
        // SAFETY: `path` is Avx only when the CPU has AVX (`Neighbours::set_path`).
        return unsafe {
            if ns.overlap {
                let over = (&ns.overlapping[..], &ns.overlapping_valid[..]);
                simd::dynamic_free_distance_avx::<true>(&ns.blocks, over, &k)
            } else {
                simd::dynamic_free_distance_avx::<false>(&ns.blocks, (&[], &[]), &k)
            }
        };
    }
    if ns.overlap {
        dynamic_free_distance_x4::<true>(&ns.blocks, ns.slots, &k)
    } else {
        dynamic_free_distance_x4::<false>(&ns.blocks, ns.slots, &k)
    }
}

const ZERO: f32x4 = f32x4::ZERO;

/// The 4-slot path of [`free_distance`] (SSE on x86-64, `wide`'s portable code elsewhere) over
/// the first `slots` slots; `OVERLAP` false skips the blocking test.
fn dynamic_free_distance_x4<const OVERLAP: bool>(
    blocks: &[Lanes8],
    slots: usize,
    k: &simd::Kernel,
) -> f32 {
    let s = k.speed;
    let (vx, vy) = (f32x4::splat(s * k.ex), f32x4::splat(s * k.ey));
    let sv = f32x4::splat(s);
    let cos_b = f32x4::splat(k.cos_barrier);
    let inf = f32x4::splat(f32::INFINITY);
    let mut acc = inf;
    let quad = |a: &[f32; LANES8], h: usize| f32x4::from([a[h], a[h + 1], a[h + 2], a[h + 3]]);
    for (b, l) in blocks.iter().enumerate() {
        for h in [0, 4] {
            if b * LANES8 + h >= slots {
                break;
            }
            let (dx, dy, c) = (quad(&l.dx, h), quad(&l.dy, h), quad(&l.c, h));
            let dvx = vx - quad(&l.vx, h);
            let dvy = vy - quad(&l.vy, h);
            let bb = dx * dvx + dy * dvy;
            let a = dvx * dvx + dvy * dvy;
            let d = bb * bb - a * c;
            let dist = sv * (bb - d.sqrt()) / a;
            // outside the inflated disc: a contact ahead, else none (+inf); `d >= 0` is implied
            // by `dist >= 0` (√d and `dist` are NaN otherwise)
            let ahead = bb.simd_gt(ZERO) & dist.simd_ge(ZERO);
            let outside = ahead.bitselect(dist, inf);
            let v = if OVERLAP {
                // inside: blocked (0) unless moving away enough
                let thr = a.sqrt() * quad(&l.nd, h) * cos_b;
                let inside = bb.simd_lt(thr).bitselect(inf, ZERO);
                c.simd_lt(ZERO).bitselect(inside, outside)
            } else {
                outside
            };
            acc = v.simd_lt(acc).bitselect(v, acc);
        }
    }
    let mut free = k.horizon;
    for v in acc.to_array() {
        if v < free {
            free = v;
        }
    }
    free
}

/// Static free distance (m) along absolute direction `a` (rad, world frame; unit vector
/// `(ex, ey)`), treating the neighbours as still: the distance to the first contact, at most
/// `horizon` (m), or 0 if an overlapping neighbour lies within `barrier_angle` (rad) of `a`.
/// navground's loop over the neighbours in slot order; the neutral slots never pass its tests
/// (`B = 0`, so `B² − C = −1 < 0`). On the AVX path, when no neighbour overlaps, 8 slots at a
/// time ([`simd::static_free_distance_avx`]), with the loop only for a result of 0, where the
/// order decides the sign of the zero.
///
/// ```
/// use navsim::Semantics;
/// use navsim::core::collision_computation::{Neighbour, Neighbours, static_free_distance};
/// use navsim::core::f32math::{HALF_PI_F, PI_F};
///
/// let sem = Semantics::V022;
/// let with = |n: Neighbour| {
///     let mut ns = Neighbours::default();
///     ns.push(n);
///     ns
/// };
/// // A neighbour 2 m ahead on x, m = 0.5 m (C = 3.75 m²): contact after 1.5 m along +x, none
/// // along +y or -x (then the horizon, 5 m).
/// let ahead = Neighbour { dx: 2.0, dy: 0.0, vx: 0.0, vy: 0.0, c: 3.75 };
/// assert_eq!(static_free_distance(&with(ahead), sem, 5.0, HALF_PI_F, 0.0, 1.0, 0.0), 1.5);
/// assert_eq!(static_free_distance(&with(ahead), sem, 5.0, HALF_PI_F, HALF_PI_F, 0.0, 1.0), 5.0);
/// assert_eq!(static_free_distance(&with(ahead), sem, 5.0, HALF_PI_F, PI_F, -1.0, 0.0), 5.0);
/// // Overlapping at bearing 0: blocked within π/2 of it, free straight away from it.
/// let touching = with(Neighbour { dx: 0.25, c: -0.1875, ..ahead });
/// assert_eq!(static_free_distance(&touching, sem, 5.0, HALF_PI_F, 0.5, 0.5f32.cos(), 0.5f32.sin()), 0.0);
/// assert_eq!(static_free_distance(&touching, sem, 5.0, HALF_PI_F, PI_F, -1.0, 0.0), 5.0);
/// ```
#[inline]
pub fn static_free_distance(
    ns: &Neighbours,
    sem: Semantics,
    horizon: f32,
    barrier_angle: f32,
    a: f32,
    ex: f32,
    ey: f32,
) -> f32 {
    #[cfg(target_arch = "x86_64")]
    if ns.path == SimdPath::Avx && !ns.overlap {
        // SAFETY: `path` is Avx only when the CPU has AVX (`Neighbours::set_path`).
        let sd = unsafe { simd::static_free_distance_avx(&ns.blocks, horizon, ex, ey) };
        if sd != 0.0 {
            return sd;
        }
    }
    let mut sd = horizon;
    for s in 0..ns.slots {
        let (n, _) = ns.slot(s);
        if n.c < 0.0 {
            let gamma = crate::core::atan2f::atan2(n.dy, n.dx);
            if sem.normalize(a - gamma).abs() < barrier_angle {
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

#[cfg(test)]
pub(crate) mod tests;
