//! The perceived neighbours of one agent in fixed slots of [`LANES8`] (the parent module's docs):
//! sensing, the packed set of overlapping neighbours, iteration.

use super::{Crowd, Neighbour, Sensor};
use crate::core::f32math::norm2;
use crate::core::simd::{self, LANES8, Lanes8, SimdPath};

/// The perceived neighbours of one agent, in slots of [`LANES8`] (the layout:
/// [`crate::core::collision_computation`]'s docs), and the vector path ([`SimdPath`]) its free
/// distances run on.
///
/// ```
/// use navsim::core::collision_computation::{Neighbour, Neighbours, static_free_distance};
/// use navsim::Semantics;
///
/// // One still neighbour 2 m ahead on x, inflated radius m = 0.5 m: C = 2² - 0.5² = 3.75 m².
/// let mut ns = Neighbours::default();
/// ns.push(Neighbour { dx: 2.0, dy: 0.0, vx: 0.0, vy: 0.0, c: 3.75 });
/// assert_eq!(ns.len(), 1);
/// // Along +x, contact after 2 - 0.5 = 1.5 m.
/// let sd = static_free_distance(&ns, Semantics::V022, 5.0, 1.57, 0.0, 1.0, 0.0);
/// assert_eq!(sd, 1.5);
/// ```
#[derive(Debug, Clone)]
pub struct Neighbours {
    pub(super) blocks: Vec<Lanes8>,
    /// Per block, bit k set when slot k holds a neighbour.
    pub(super) valid: Vec<u8>,
    /// Slots in use (the last neighbour's slot + 1, or the crowd's size after sensing).
    pub(super) slots: usize,
    /// Some neighbour overlaps (`C < 0`).
    pub(super) overlap: bool,
    /// The overlapping neighbours again, packed from slot 0 in slot order (the AVX dynamic free
    /// distance tests them first: one that blocks makes the result 0 without the full kernel).
    pub(super) overlapping: Vec<Lanes8>,
    /// Per block of `overlapping`, bit k set when slot k holds a neighbour.
    pub(super) overlapping_valid: Vec<u8>,
    /// Number of overlapping neighbours.
    pub(super) n_overlapping: usize,
    /// AVX only on a CPU that has it (the AVX kernels rely on that).
    pub(super) path: SimdPath,
}

impl Default for Neighbours {
    /// No neighbour, on the detected path ([`simd::active`]).
    fn default() -> Self {
        Self::new(simd::active())
    }
}

impl Neighbours {
    /// No neighbour; free distances on `path` (AVX falls back to SSE on a CPU without it).
    ///
    /// ```
    /// use navsim::core::collision_computation::{Neighbour, Neighbours, free_distance};
    /// use navsim::core::simd::SimdPath;
    /// for path in [SimdPath::Sse, SimdPath::Avx] {
    ///     let mut ns = Neighbours::new(path);
    ///     ns.push(Neighbour { dx: 2.0, dy: 0.0, vx: 0.0, vy: 0.0, c: 3.75 });
    ///     assert_eq!(free_distance(&ns, 1.0, 5.0, 0.0, 1.0, 0.0), 1.5);
    /// }
    /// ```
    pub fn new(path: SimdPath) -> Self {
        let mut ns = Self {
            blocks: Vec::new(),
            valid: Vec::new(),
            slots: 0,
            overlap: false,
            overlapping: Vec::new(),
            overlapping_valid: Vec::new(),
            n_overlapping: 0,
            path: SimdPath::Sse,
        };
        ns.set_path(path);
        ns
    }

    /// Chooses the path of the next free distances (AVX only if the CPU has it).
    pub fn set_path(&mut self, path: SimdPath) {
        self.path = if path == SimdPath::Avx && simd::avx_available() {
            SimdPath::Avx
        } else {
            SimdPath::Sse
        };
    }

    /// The path the free distances run on.
    pub fn path(&self) -> SimdPath {
        self.path
    }

    /// Adds a neighbour in the next slot.
    ///
    /// ```
    /// use navsim::core::collision_computation::{Neighbour, Neighbours};
    /// let mut ns = Neighbours::default();
    /// for k in 0..9 {
    ///     ns.push(Neighbour { dx: k as f32, dy: 0.0, vx: 0.0, vy: 0.0, c: 1.0 });
    /// }
    /// let dx: Vec<f32> = ns.iter().map(|(n, _)| n.dx).collect();
    /// assert_eq!(dx, [0.0, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0]);
    /// ```
    pub fn push(&mut self, n: Neighbour) {
        let k = self.slots % LANES8;
        if k == 0 {
            self.blocks.push(Lanes8::EMPTY);
            self.valid.push(0);
        }
        let b = self.blocks.len() - 1;
        self.blocks[b].set(k, &n);
        self.valid[b] |= 1 << k;
        if n.c < 0.0 {
            self.overlap = true;
            self.push_overlapping(&n, norm2(n.dx, n.dy));
        }
        self.slots += 1;
    }

    /// Appends an overlapping neighbour (with its `|δ|`, m) to the packed set.
    fn push_overlapping(&mut self, n: &Neighbour, nd: f32) {
        let k = self.n_overlapping % LANES8;
        if k == 0 {
            self.overlapping.push(Lanes8::EMPTY);
            self.overlapping_valid.push(0);
        }
        let b = self.overlapping.len() - 1;
        self.overlapping[b].set_with_norm(k, n, nd);
        self.overlapping_valid[b] |= 1 << k;
        self.n_overlapping += 1;
    }

    /// Empties the packed set of overlapping neighbours.
    fn clear_overlapping(&mut self) {
        self.overlapping.clear();
        self.overlapping_valid.clear();
        self.n_overlapping = 0;
    }

    /// Bounded state estimation by the agent `me` of `crowd`: agent `j ≠ me` with
    /// `|p_j − p| < range + r_j` becomes the neighbour in slot `j` ([`Sensor::entry`]); every
    /// other slot is neutral. On the AVX path 8 agents at a time, the same bits.
    ///
    /// ```
    /// use navsim::core::collision_computation::{Crowd, Neighbours, Sensor};
    /// use navsim::core::simd::SimdPath;
    /// let mut crowd = Crowd::default();
    /// for x in [0.0, 1.0, 3.0] {
    ///     crowd.push([x, 0.0], [0.0, 0.0], 0.25);
    /// }
    /// crowd.finish();
    /// let me = Sensor { pos: [0.0, 0.0], range: 2.0, inflated_radius: 0.25, epsilon: 0.0 };
    /// for path in [SimdPath::Sse, SimdPath::Avx] {
    ///     let mut ns = Neighbours::new(path);
    ///     ns.sense(&crowd, 0, &me);
    ///     // Agent 2 is 3 m away, beyond 2 + 0.25 m: only agent 1 (C = 1 - 0.5² = 0.75 m²).
    ///     let seen: Vec<_> = ns.iter().map(|(n, nd)| (n.dx, n.c, nd)).collect();
    ///     assert_eq!(seen, [(1.0, 0.75, 1.0)]);
    /// }
    /// ```
    pub fn sense(&mut self, crowd: &Crowd, me: usize, sensor: &Sensor) {
        let nb = crowd.px.len() / LANES8;
        self.slots = crowd.len();
        self.clear_overlapping();
        #[cfg(target_arch = "x86_64")]
        if self.path == SimdPath::Avx {
            // Every field of every block is written: no reset (callgrind: the reset's copies
            // cost 3.5 M instructions per collision run).
            self.blocks.resize(nb, Lanes8::EMPTY);
            self.valid.resize(nb, 0);
            // SAFETY: `path` is Avx only when the CPU has AVX (`set_path`).
            self.overlap = unsafe {
                simd::sense_avx(
                    crowd,
                    me,
                    sensor,
                    &mut self.blocks[..nb],
                    &mut self.valid[..nb],
                )
            };
            if self.overlap {
                for b in 0..nb {
                    for k in 0..LANES8 {
                        if self.blocks[b].c[k] < 0.0 {
                            let (n, nd) = self.slot(b * LANES8 + k);
                            self.push_overlapping(&n, nd);
                        }
                    }
                }
            }
            return;
        }
        self.blocks.clear();
        self.blocks.resize(nb, Lanes8::EMPTY);
        self.valid.clear();
        self.valid.resize(nb, 0);
        self.overlap = false;
        for j in 0..crowd.len() {
            if j == me {
                continue;
            }
            let (dx, dy) = (crowd.px[j] - sensor.pos[0], crowd.py[j] - sensor.pos[1]);
            let d = norm2(dx, dy);
            if d < sensor.range + crowd.r[j] {
                let (n, nd) = sensor.entry(dx, dy, d, crowd.r[j], [crowd.vx[j], crowd.vy[j]]);
                self.blocks[j / LANES8].set_with_norm(j % LANES8, &n, nd);
                self.valid[j / LANES8] |= 1 << (j % LANES8);
                if n.c < 0.0 {
                    self.overlap = true;
                    self.push_overlapping(&n, nd);
                }
            }
        }
    }

    /// The neighbours in slot order, each with its `|δ|` (m).
    pub fn iter(&self) -> impl Iterator<Item = (Neighbour, f32)> + '_ {
        (0..self.slots)
            .filter(|&s| self.valid[s / LANES8] & (1 << (s % LANES8)) != 0)
            .map(|s| self.slot(s))
    }

    /// Whether some neighbour overlaps (`C < 0`).
    pub fn has_overlap(&self) -> bool {
        self.overlap
    }

    /// The overlapping neighbours (`C < 0`) in slot order, each with its `|δ|` (m).
    ///
    /// ```
    /// use navsim::core::collision_computation::{Neighbour, Neighbours};
    /// let mut ns = Neighbours::default();
    /// ns.push(Neighbour { dx: 2.0, dy: 0.0, vx: 0.0, vy: 0.0, c: 3.75 });
    /// ns.push(Neighbour { dx: 0.0, dy: 0.3, vx: 0.0, vy: 0.0, c: -0.16 });
    /// let over: Vec<f32> = ns.overlapping().map(|(n, nd)| n.dy * nd).collect();
    /// assert_eq!(over, [0.3 * 0.3]);
    /// ```
    pub fn overlapping(&self) -> impl Iterator<Item = (Neighbour, f32)> + '_ {
        (0..self.n_overlapping).map(|s| self.overlapping[s / LANES8].get(s % LANES8))
    }

    /// Number of neighbours.
    pub fn len(&self) -> usize {
        self.valid.iter().map(|v| v.count_ones() as usize).sum()
    }

    /// Whether there is no neighbour.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    #[inline]
    pub(super) fn slot(&self, s: usize) -> (Neighbour, f32) {
        self.blocks[s / LANES8].get(s % LANES8)
    }
}
