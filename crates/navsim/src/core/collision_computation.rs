//! navground's collision computation for HL: the perceived neighbours of one agent and the free
//! distances along a direction before touching one of them.
//!
//! Neighbours are relative to the agent (`δ = p_j - p`, m, world frame) with absolute velocities
//! (m/s); directions are unit vectors `(ex, ey)` in the world frame.

use crate::core::f32math::norm2;
use crate::core::simd::{self, Lanes8, SimdPath};
use crate::semantics::Semantics;
use wide::f32x4;

/// Number of neighbours processed together by the dynamic free distance.
pub const LANES: usize = 4;

/// [`LANES`] neighbours in structure-of-arrays form; unused lanes hold a neighbour that never
/// constrains (`δ = 0`, so `B = 0`, and `C = 1 > 0`).
///
/// ```
/// use navsim::core::collision_computation::{LANES, Neighbour, Neighbours};
///
/// let mut ns = Neighbours::default();
/// for k in 0..5 {
///     let dx = 1.0 + k as f32;
///     ns.push(Neighbour { dx, dy: 0.0, vx: 0.0, vy: 0.0, c: dx * dx - 0.25 });
/// }
/// ns.pack();
/// // 5 neighbours fill ceil(5 / 4) = 2 lanes; the 3 unused slots never constrain (δ = 0, C = 1).
/// assert_eq!((LANES, ns.lanes.len()), (4, 2));
/// assert_eq!(ns.lanes[1].dx.to_array(), [5.0, 0.0, 0.0, 0.0]);
/// assert_eq!(ns.lanes[1].c.to_array(), [24.75, 1.0, 1.0, 1.0]);
/// assert_eq!(ns.lanes[0].nd.to_array(), [1.0, 2.0, 3.0, 4.0]);
/// ```
#[derive(Debug, Clone, Copy)]
pub struct Lanes {
    /// [`Neighbour::dx`] per lane.
    pub dx: f32x4,
    /// [`Neighbour::dy`] per lane.
    pub dy: f32x4,
    /// [`Neighbour::vx`] per lane.
    pub vx: f32x4,
    /// [`Neighbour::vy`] per lane.
    pub vy: f32x4,
    /// [`Neighbour::c`] per lane.
    pub c: f32x4,
    /// `|δ|` per lane (m).
    pub nd: f32x4,
}

/// The perceived neighbours of one agent: a list (static free distance) and lanes (dynamic).
///
/// ```
/// use navsim::core::collision_computation::{Neighbour, Neighbours, static_free_distance};
/// use navsim::Semantics;
///
/// // One still neighbour 2 m ahead on x, inflated radius m = 0.5 m: C = 2² - 0.5² = 3.75 m².
/// let mut ns = Neighbours::default();
/// ns.push(Neighbour { dx: 2.0, dy: 0.0, vx: 0.0, vy: 0.0, c: 3.75 });
/// ns.pack();
/// assert_eq!((ns.list.len(), ns.lanes.len()), (1, 1));
/// // Along +x, contact after 2 - 0.5 = 1.5 m.
/// let sd = static_free_distance(&ns.list, Semantics::V022, 5.0, 1.57, 0.0, 1.0, 0.0);
/// assert_eq!(sd, 1.5);
/// ```
#[derive(Debug, Clone, Default)]
pub struct Neighbours {
    /// In sensing order.
    pub list: Vec<Neighbour>,
    /// `list` in chunks of [`LANES`], as of the last [`Neighbours::pack`].
    pub lanes: Vec<Lanes>,
    /// `list` in chunks of [`crate::core::simd::LANES8`] for the AVX path, as of the last pack;
    /// never filled on a CPU without AVX (private: [`free_distance`] relies on that).
    lanes8: Vec<Lanes8>,
    /// Set by [`Neighbours::begin`]: [`Neighbours::push_sensed`] fills `lanes8` as it goes.
    direct8: bool,
}

impl Neighbours {
    /// Empties the list and the lanes.
    ///
    /// ```
    /// use navsim::core::collision_computation::{Neighbour, Neighbours};
    ///
    /// let mut ns = Neighbours::default();
    /// ns.push(Neighbour { dx: 1.0, dy: 0.0, vx: 0.0, vy: 0.0, c: 0.75 });
    /// ns.pack();
    /// ns.clear();
    /// assert!(ns.list.is_empty() && ns.lanes.is_empty());
    /// ```
    pub fn clear(&mut self) {
        self.list.clear();
        self.lanes.clear();
        self.lanes8.clear();
        self.direct8 = false;
    }

    /// Empties the neighbours for the sensing of one agent whose free distances will run on
    /// `path`: with AVX (on a CPU that has it) [`Neighbours::push_sensed`] then writes each
    /// neighbour into the 8-lane lanes at once, without a packing pass over the list
    /// (callgrind: docs/simulator.md); call [`Neighbours::finish`] when the list is complete.
    ///
    /// ```
    /// use navsim::core::collision_computation::{Neighbour, Neighbours, free_distance};
    /// use navsim::core::f32math::norm2;
    /// use navsim::core::simd::SimdPath;
    /// let n = Neighbour { dx: 2.0, dy: 0.0, vx: 0.0, vy: 0.0, c: 3.75 };
    /// for path in [SimdPath::Sse, SimdPath::Avx] {
    ///     let mut ns = Neighbours::default();
    ///     ns.begin(path);
    ///     ns.push_sensed(n, norm2(n.dx, n.dy));
    ///     ns.finish();
    ///     assert_eq!(free_distance(&ns, 1.0, 5.0, 0.0, 1.0, 0.0), 1.5);
    /// }
    /// ```
    pub fn begin(&mut self, path: SimdPath) {
        self.clear();
        self.direct8 = path == SimdPath::Avx && simd::avx_available();
    }

    /// Adds a neighbour whose `|δ|` the caller has computed as `norm2(n.dx, n.dy)` (the same
    /// bits: the sensing's distance of the same `δ`), to the list and, after
    /// [`Neighbours::begin`] with AVX, to the 8-lane lanes.
    #[inline]
    pub fn push_sensed(&mut self, n: Neighbour, nd: f32) {
        debug_assert_eq!(nd.to_bits(), norm2(n.dx, n.dy).to_bits());
        if self.direct8 {
            let k = self.list.len() % simd::LANES8;
            if k == 0 {
                self.lanes8.push(Lanes8::EMPTY);
            }
            if let Some(l) = self.lanes8.last_mut() {
                l.set_with_norm(k, &n, nd);
            }
        }
        self.list.push(n);
    }

    /// Completes the sensing started by [`Neighbours::begin`]: the 4-lane lanes when the
    /// 8-lane ones were not filled on the way.
    pub fn finish(&mut self) {
        if !self.direct8 {
            self.pack_lanes();
        }
    }

    /// Adds a neighbour to the list; call [`Neighbours::pack`] when the list is complete.
    ///
    /// ```
    /// use navsim::core::collision_computation::{Neighbour, Neighbours};
    ///
    /// let mut ns = Neighbours::default();
    /// ns.push(Neighbour { dx: 1.0, dy: 0.0, vx: 0.0, vy: 0.0, c: 0.75 });
    /// // Listed at once, in the lanes only after `pack`.
    /// assert_eq!((ns.list.len(), ns.lanes.len()), (1, 0));
    /// ns.pack();
    /// assert_eq!(ns.lanes.len(), 1);
    /// ```
    pub fn push(&mut self, n: Neighbour) {
        self.list.push(n);
    }

    /// Rebuilds the lanes from the list.
    ///
    /// ```
    /// use navsim::core::collision_computation::{Neighbour, Neighbours};
    ///
    /// let mut ns = Neighbours::default();
    /// for k in 0..9 {
    ///     ns.push(Neighbour { dx: k as f32, dy: 0.0, vx: 0.0, vy: 0.0, c: 1.0 });
    /// }
    /// ns.pack();
    /// // 9 neighbours: ceil(9 / 4) = 3 lanes, the last one holding neighbour 8 and 3 empty slots.
    /// assert_eq!(ns.lanes.len(), 3);
    /// assert_eq!(ns.lanes[2].dx.to_array(), [8.0, 0.0, 0.0, 0.0]);
    /// // Packing again rebuilds rather than appends.
    /// ns.pack();
    /// assert_eq!(ns.lanes.len(), 3);
    /// ```
    pub fn pack(&mut self) {
        self.pack_lanes8(simd::avx_available());
        self.pack_lanes();
    }

    /// Rebuilds only the lanes `path` uses (the simulation's per-step packing): the 8-lane ones
    /// for AVX (on a CPU that has it), else the 4-lane ones. [`free_distance`] then runs that path.
    ///
    /// ```
    /// use navsim::core::collision_computation::{Neighbour, Neighbours, free_distance};
    /// use navsim::core::simd::SimdPath;
    /// let mut ns = Neighbours::default();
    /// ns.push(Neighbour { dx: 2.0, dy: 0.0, vx: 0.0, vy: 0.0, c: 3.75 });
    /// for path in [SimdPath::Sse, SimdPath::Avx] {
    ///     ns.pack_for(path);
    ///     assert_eq!(free_distance(&ns, 1.0, 5.0, 0.0, 1.0, 0.0), 1.5);
    /// }
    /// ```
    pub fn pack_for(&mut self, path: SimdPath) {
        if path == SimdPath::Avx && simd::avx_available() {
            self.lanes.clear();
            self.pack_lanes8(true);
        } else {
            self.lanes8.clear();
            self.pack_lanes();
        }
    }

    fn pack_lanes8(&mut self, build: bool) {
        self.lanes8.clear();
        if build {
            self.lanes8
                .extend(self.list.chunks(simd::LANES8).map(Lanes8::pack));
        }
    }

    fn pack_lanes(&mut self) {
        self.lanes.clear();
        for chunk in self.list.chunks(LANES) {
            let [dx, dy, vx, vy, c, nd] = soa::<LANES>(chunk).map(f32x4::from);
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

/// Up to `N` neighbours as the six lane arrays `[dx, dy, vx, vy, c, |δ|]` shared by every vector
/// width; unused slots never constrain (`δ = 0`, `C = 1`).
pub(crate) fn soa<const N: usize>(chunk: &[Neighbour]) -> [[f32; N]; 6] {
    let mut a = [[0.0f32; N]; 6];
    a[4] = [1.0; N];
    for (k, n) in chunk.iter().enumerate() {
        a[0][k] = n.dx;
        a[1][k] = n.dy;
        a[2][k] = n.vx;
        a[3][k] = n.vy;
        a[4][k] = n.c;
        a[5][k] = norm2(n.dx, n.dy);
    }
    a
}

const ZERO: f32x4 = f32x4::ZERO;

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
#[derive(Debug, Clone, Copy)]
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

/// Dynamic free distance (m) along direction `(ex, ey)` at the target `speed` (m/s): the
/// minimum over neighbours of the distance travelled until first contact with the inflated disc,
/// starting from `horizon` (m); 0 if one neighbour blocks (already overlapping, and the relative
/// velocity within the barrier angle of `δ`, given by its cosine `cos_barrier`).
/// Element-wise f32 operations per lane (IEEE exact, as navground's scalar loop); the minimum
/// does not depend on the order.
///
/// ```
/// use navsim::core::collision_computation::{Neighbour, Neighbours, dynamic_free_distance};
///
/// // A neighbour 2 m ahead on x, m = 0.5 m (C = 3.75 m²); we move at 1 m/s, horizon 5 m,
/// // barrier angle π/2 (cosine 0).
/// let still = Neighbour { dx: 2.0, dy: 0.0, vx: 0.0, vy: 0.0, c: 3.75 };
/// let mut ns = Neighbours::default();
/// ns.push(still);
/// ns.pack();
/// // Still neighbour: contact after 2 - 0.5 = 1.5 m; sideways there is no contact (horizon).
/// assert_eq!(dynamic_free_distance(&ns.lanes, 1.0, 5.0, 0.0, 1.0, 0.0), 1.5);
/// assert_eq!(dynamic_free_distance(&ns.lanes, 1.0, 5.0, 0.0, 0.0, 1.0), 5.0);
/// // Coming at us at 1 m/s: the 1.5 m gap closes at 2 m/s, after 0.75 s, i.e. 0.75 m travelled.
/// ns.clear();
/// ns.push(Neighbour { vx: -1.0, ..still });
/// ns.pack();
/// assert_eq!(dynamic_free_distance(&ns.lanes, 1.0, 5.0, 0.0, 1.0, 0.0), 0.75);
/// // Overlapping (0.25 m away, C = 0.0625 - 0.25 < 0): moving into it is blocked, away is free.
/// ns.clear();
/// ns.push(Neighbour { dx: 0.25, c: -0.1875, ..still });
/// ns.pack();
/// assert_eq!(dynamic_free_distance(&ns.lanes, 1.0, 5.0, 0.0, 1.0, 0.0), 0.0);
/// assert_eq!(dynamic_free_distance(&ns.lanes, 1.0, 5.0, 0.0, -1.0, 0.0), 5.0);
/// ```
#[inline]
pub fn dynamic_free_distance(
    ns: &[Lanes],
    speed: f32,
    horizon: f32,
    cos_barrier: f32,
    ex: f32,
    ey: f32,
) -> f32 {
    let s = speed;
    let vx = s * ex;
    let vy = s * ey;
    let (vx, vy, sv) = (f32x4::splat(vx), f32x4::splat(vy), f32x4::splat(s));
    let cos_b = f32x4::splat(cos_barrier);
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
    let mut free = horizon;
    for v in acc {
        if v < free {
            free = v;
        }
    }
    free
}

/// [`dynamic_free_distance`] of `ns` on the path its last pack prepared: AVX when the 8-lane
/// lanes were built (only ever on a CPU with AVX), else the 4-lane lanes. The same bits either way.
///
/// ```
/// use navsim::core::collision_computation::{Neighbour, Neighbours, free_distance};
/// let mut ns = Neighbours::default();
/// ns.push(Neighbour { dx: 2.0, dy: 0.0, vx: 0.0, vy: 0.0, c: 3.75 });
/// ns.pack();
/// assert_eq!(free_distance(&ns, 1.0, 5.0, 0.0, 1.0, 0.0), 1.5);
/// ```
#[inline]
pub fn free_distance(
    ns: &Neighbours,
    speed: f32,
    horizon: f32,
    cos_barrier: f32,
    ex: f32,
    ey: f32,
) -> f32 {
    #[cfg(target_arch = "x86_64")]
    if !ns.lanes8.is_empty() {
        // SAFETY: `lanes8` is private and filled only when `simd::avx_available()` (see
        // `pack_lanes8`'s callers), so the CPU has AVX.
        return unsafe {
            simd::dynamic_free_distance_avx(&ns.lanes8, speed, horizon, cos_barrier, ex, ey)
        };
    }
    dynamic_free_distance(&ns.lanes, speed, horizon, cos_barrier, ex, ey)
}

/// Static free distance (m) along absolute direction `a` (rad, world frame; unit vector
/// `(ex, ey)`), treating the neighbours as still: the distance to the first contact, at most
/// `horizon` (m), or 0 if an overlapping neighbour lies within `barrier_angle` (rad) of `a`.
///
/// ```
/// use navsim::Semantics;
/// use navsim::core::collision_computation::{Neighbour, static_free_distance};
/// use navsim::core::f32math::{HALF_PI_F, PI_F};
///
/// let sem = Semantics::V022;
/// // A neighbour 2 m ahead on x, m = 0.5 m (C = 3.75 m²): contact after 1.5 m along +x, none
/// // along +y or -x (then the horizon, 5 m).
/// let ahead = [Neighbour { dx: 2.0, dy: 0.0, vx: 0.0, vy: 0.0, c: 3.75 }];
/// assert_eq!(static_free_distance(&ahead, sem, 5.0, HALF_PI_F, 0.0, 1.0, 0.0), 1.5);
/// assert_eq!(static_free_distance(&ahead, sem, 5.0, HALF_PI_F, HALF_PI_F, 0.0, 1.0), 5.0);
/// assert_eq!(static_free_distance(&ahead, sem, 5.0, HALF_PI_F, PI_F, -1.0, 0.0), 5.0);
/// // Overlapping at bearing 0: blocked within π/2 of it, free straight away from it.
/// let touching = [Neighbour { dx: 0.25, c: -0.1875, ..ahead[0] }];
/// assert_eq!(static_free_distance(&touching, sem, 5.0, HALF_PI_F, 0.5, 0.5f32.cos(), 0.5f32.sin()), 0.0);
/// assert_eq!(static_free_distance(&touching, sem, 5.0, HALF_PI_F, PI_F, -1.0, 0.0), 5.0);
/// ```
#[inline]
pub fn static_free_distance(
    ns: &[Neighbour],
    sem: Semantics,
    horizon: f32,
    barrier_angle: f32,
    a: f32,
    ex: f32,
    ey: f32,
) -> f32 {
    let mut sd = horizon;
    for n in ns {
        if n.c < 0.0 {
            let gamma = n.dy.atan2(n.dx);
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
}
