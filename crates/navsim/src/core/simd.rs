//! Which vector width computes HL's sensing and dynamic free distance: 4 lanes (SSE, the
//! baseline x86-64 build, and the portable `wide` path everywhere else; the sensing is then the
//! scalar loop) or 8 lanes (AVX, chosen at run time when the CPU has it). Both paths do the same
//! IEEE single-precision operations per neighbour in the same order (no FMA: every product is
//! rounded before it is added), so they return the same bits; only the number of neighbours per
//! register differs (20 agents' slots: 5 SSE or 3 AVX registers).
//!
//! Why `unsafe` here: `std::arch` AVX intrinsics inside a `#[target_feature(enable = "avx")]`
//! function, called only after `is_x86_feature_detected!("avx")`. The `wide` crate cannot give AVX
//! code from a runtime check (it selects its implementation at compile time). Measured:
//! callgrind instructions per 2000-step collision run and `bench_sim.sh` times are in
//! docs/simulator.md.

use crate::core::collision_computation::{Crowd, Neighbour, Sensor};
use crate::core::f32math::norm2;
use std::cell::Cell;

/// Neighbours per AVX register.
pub const LANES8: usize = 8;

/// A vector width for the dynamic free distance.
///
/// ```
/// use navsim::core::simd::{SimdPath, active, force};
/// // The detected path is the fastest the CPU has; forcing one (e.g. in a parity test) is undone
/// // by forcing `None`.
/// let detected = active();
/// force(Some(SimdPath::Sse));
/// assert_eq!(active(), SimdPath::Sse);
/// force(None);
/// assert_eq!(active(), detected);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SimdPath {
    /// 4 lanes (`wide::f32x4`: SSE on x86-64, its portable fallback elsewhere).
    Sse,
    /// 8 lanes of AVX (x86-64 only, when the CPU has AVX).
    Avx,
}

thread_local! {
    /// The path forced on this thread (None: detection).
    static FORCED: Cell<Option<SimdPath>> = const { Cell::new(None) };
}

/// The path a run on this thread uses: the one forced on this thread, else AVX when the CPU has
/// it, else SSE (a forced AVX on a CPU without it is SSE).
pub fn active() -> SimdPath {
    match FORCED.with(Cell::get) {
        Some(SimdPath::Sse) => SimdPath::Sse,
        _ if avx_available() => SimdPath::Avx,
        _ => SimdPath::Sse,
    }
}

/// Forces a path for the runs on the calling thread (`None`: back to detection); other threads,
/// e.g. a sweep's workers, keep detecting. Results do not depend on the path: this exists so
/// that parity tests run each one.
pub fn force(path: Option<SimdPath>) {
    FORCED.with(|f| f.set(path));
}

/// Whether this CPU can run the AVX path.
///
/// ```
/// // Either answer is valid; the simulation's results are the same.
/// let _ = navsim::core::simd::avx_available();
/// ```
pub fn avx_available() -> bool {
    #[cfg(target_arch = "x86_64")]
    {
        std::is_x86_feature_detected!("avx")
    }
    #[cfg(not(target_arch = "x86_64"))]
    {
        false
    }
}

/// [`LANES8`] neighbour slots in structure-of-arrays form; an empty slot holds the neutral entry,
/// which never constrains (`δ = 0`, `v = 0`, `C = 1`; see
/// [`crate::core::collision_computation`]).
///
/// ```
/// use navsim::core::collision_computation::Neighbour;
/// use navsim::core::simd::Lanes8;
/// let n = Neighbour { dx: 3.0, dy: 4.0, vx: 0.0, vy: 0.0, c: 24.0 };
/// let mut l = Lanes8::EMPTY;
/// l.set(0, &n);
/// assert_eq!((l.dx[0], l.nd[0], l.c[1], l.dx[1]), (3.0, 5.0, 1.0, 0.0));
/// ```
#[derive(Debug, Clone, Copy)]
#[repr(C, align(32))]
pub struct Lanes8 {
    /// `δx` (m).
    pub dx: [f32; LANES8],
    /// `δy` (m).
    pub dy: [f32; LANES8],
    /// Neighbour velocity x (m/s).
    pub vx: [f32; LANES8],
    /// Neighbour velocity y (m/s).
    pub vy: [f32; LANES8],
    /// `|δ|² − m²` (m²).
    pub c: [f32; LANES8],
    /// `|δ|` (m).
    pub nd: [f32; LANES8],
}

impl Lanes8 {
    /// No neighbour in any slot: the neutral entries.
    pub const EMPTY: Lanes8 = Lanes8 {
        dx: [0.0; LANES8],
        dy: [0.0; LANES8],
        vx: [0.0; LANES8],
        vy: [0.0; LANES8],
        c: [1.0; LANES8],
        nd: [0.0; LANES8],
    };

    /// Writes `n` into slot `k` (< [`LANES8`]) in place.
    #[inline]
    pub fn set(&mut self, k: usize, n: &Neighbour) {
        self.set_with_norm(k, n, norm2(n.dx, n.dy));
    }

    /// The neighbour in slot `k` (< [`LANES8`]) and its `|δ|` (m).
    #[inline]
    pub fn get(&self, k: usize) -> (Neighbour, f32) {
        let n = Neighbour {
            dx: self.dx[k],
            dy: self.dy[k],
            vx: self.vx[k],
            vy: self.vy[k],
            c: self.c[k],
        };
        (n, self.nd[k])
    }

    /// [`Lanes8::set`] with `|δ|` already computed (`nd`, the bits of `norm2(n.dx, n.dy)`).
    #[inline]
    pub fn set_with_norm(&mut self, k: usize, n: &Neighbour, nd: f32) {
        self.dx[k] = n.dx;
        self.dy[k] = n.dy;
        self.vx[k] = n.vx;
        self.vy[k] = n.vy;
        self.c[k] = n.c;
        self.nd[k] = nd;
    }
}

/// One direction's inputs to the dynamic free distance (units as
/// [`crate::core::collision_computation::free_distance`]).
#[derive(Debug, Clone, Copy)]
pub struct Kernel {
    /// Target speed (m/s).
    pub speed: f32,
    /// Horizon (m): the result when nothing constrains.
    pub horizon: f32,
    /// Cosine of the barrier angle.
    pub cos_barrier: f32,
    /// Direction, unit vector x.
    pub ex: f32,
    /// Direction, unit vector y.
    pub ey: f32,
}

/// The dynamic free distance on the AVX path (see
/// [`crate::core::collision_computation::free_distance`] for the meaning and units); the caller
/// checked [`avx_available`]. Same operations as the 4-lane path, slot by slot.
///
/// `OVERLAP` false (no slot has `C < 0`) skips the blocking test, which then selects nothing.
/// `OVERLAP` true first runs the blocking test on the overlapping neighbours alone
/// (`overlapping`: blocks packed from slot 0 and their valid bits): navground returns `+0` as
/// soon as one blocks, so does this, without the full kernel (in congested runs most candidate
/// directions are blocked: 78 % of a deadlock run's, docs/simulator.md). When none blocks, each
/// overlapping slot's blocking test has already selected `+∞`, which the full kernel then takes
/// for every `C < 0` slot without computing it again.
///
/// # Safety
/// The CPU must support AVX.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx")]
#[inline]
pub unsafe fn dynamic_free_distance_avx<const OVERLAP: bool>(
    ns: &[Lanes8],
    overlapping: (&[Lanes8], &[u8]),
    k: &Kernel,
) -> f32 {
    use std::arch::x86_64::*;
    let s = k.speed;
    let (vx, vy) = (s * k.ex, s * k.ey);
    let (vx, vy, sv) = (_mm256_set1_ps(vx), _mm256_set1_ps(vy), _mm256_set1_ps(s));
    let inf = _mm256_set1_ps(f32::INFINITY);
    let zero = _mm256_setzero_ps();
    if OVERLAP {
        let cos_b = _mm256_set1_ps(k.cos_barrier);
        for (l, &valid) in overlapping.0.iter().zip(overlapping.1) {
            // SAFETY: each array holds 8 f32 (unaligned loads).
            let (ldx, ldy, lvx, lvy, lnd) = unsafe {
                (
                    _mm256_loadu_ps(l.dx.as_ptr()),
                    _mm256_loadu_ps(l.dy.as_ptr()),
                    _mm256_loadu_ps(l.vx.as_ptr()),
                    _mm256_loadu_ps(l.vy.as_ptr()),
                    _mm256_loadu_ps(l.nd.as_ptr()),
                )
            };
            let dvx = _mm256_sub_ps(vx, lvx);
            let dvy = _mm256_sub_ps(vy, lvy);
            let b = _mm256_add_ps(_mm256_mul_ps(ldx, dvx), _mm256_mul_ps(ldy, dvy));
            let a = _mm256_add_ps(_mm256_mul_ps(dvx, dvx), _mm256_mul_ps(dvy, dvy));
            let thr = _mm256_mul_ps(_mm256_mul_ps(_mm256_sqrt_ps(a), lnd), cos_b);
            // a slot blocks unless `b < thr` (NaN blocks, as in navground's `if`)
            let free = _mm256_movemask_ps(_mm256_cmp_ps::<_CMP_LT_OQ>(b, thr)) as u8;
            if valid & !free != 0 {
                return 0.0;
            }
        }
    }
    // one block of 8 slots into `acc`: the same operations for every block count below
    macro_rules! block {
        ($l:expr, $acc:expr) => {{
            let l: &Lanes8 = $l;
            // SAFETY: each array holds 8 f32 (unaligned loads).
            let (ldx, ldy, lvx, lvy, lc) = unsafe {
                (
                    _mm256_loadu_ps(l.dx.as_ptr()),
                    _mm256_loadu_ps(l.dy.as_ptr()),
                    _mm256_loadu_ps(l.vx.as_ptr()),
                    _mm256_loadu_ps(l.vy.as_ptr()),
                    _mm256_loadu_ps(l.c.as_ptr()),
                )
            };
            let dvx = _mm256_sub_ps(vx, lvx);
            let dvy = _mm256_sub_ps(vy, lvy);
            let b = _mm256_add_ps(_mm256_mul_ps(ldx, dvx), _mm256_mul_ps(ldy, dvy));
            let a = _mm256_add_ps(_mm256_mul_ps(dvx, dvx), _mm256_mul_ps(dvy, dvy));
            let d = _mm256_sub_ps(_mm256_mul_ps(b, b), _mm256_mul_ps(a, lc));
            let dist = _mm256_div_ps(_mm256_mul_ps(sv, _mm256_sub_ps(b, _mm256_sqrt_ps(d))), a);
            // navground's `d >= 0` is implied: for d < 0 or NaN, √d and so `dist` are NaN,
            // which fails `dist >= 0`
            let ahead = _mm256_and_ps(
                _mm256_cmp_ps::<_CMP_GT_OQ>(b, zero),
                _mm256_cmp_ps::<_CMP_GE_OQ>(dist, zero),
            );
            let outside = _mm256_blendv_ps(inf, dist, ahead);
            let v = if OVERLAP {
                // an overlapping slot that does not block constrains nothing
                _mm256_blendv_ps(outside, inf, _mm256_cmp_ps::<_CMP_LT_OQ>(lc, zero))
            } else {
                outside
            };
            // `v < acc ? v : acc`, NaN and ±0 included
            _mm256_min_ps(v, $acc)
        }};
    }
    let mut acc = inf;
    // the paper's 20 agents fill 3 blocks: unrolled, no loop (callgrind: docs/simulator.md)
    if let [b0, b1, b2] = ns {
        acc = block!(b0, acc);
        acc = block!(b1, acc);
        acc = block!(b2, acc);
    } else {
        for l in ns {
            acc = block!(l, acc);
        }
    }
    // SAFETY: AVX is enabled in this function.
    unsafe { min_with(acc, k.horizon) }
}

/// The smallest of `horizon` and the 8 lanes of `acc` (none NaN), by halving: `x < y ? x : y`
/// at each level. Equal values have equal bits, except `+0` and `−0`, where which one is kept
/// may differ from a scan in lane order (callers: see
/// [`crate::core::collision_computation::free_distance`]).
///
/// # Safety
/// The CPU must support AVX.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx")]
#[inline]
unsafe fn min_with(acc: std::arch::x86_64::__m256, horizon: f32) -> f32 {
    use std::arch::x86_64::*;
    let m4 = _mm_min_ps(_mm256_castps256_ps128(acc), _mm256_extractf128_ps::<1>(acc));
    let m2 = _mm_min_ps(m4, _mm_movehl_ps(m4, m4));
    let m1 = _mm_min_ss(m2, _mm_shuffle_ps::<0b01>(m2, m2));
    let v = _mm_cvtss_f32(m1);
    if v < horizon { v } else { horizon }
}

/// The static free distance's vector part on the AVX path, for a neighbour set with no
/// overlapping neighbour (`C ≥ 0` or NaN in every slot): the smallest `ds = B − √(B² − C)`,
/// `B = δ·e`, over the slots that pass navground's tests (`B < 0`, `B² − C < 0` and `ds < 0`
/// each skip), and `horizon`. Equal to navground's loop whenever the result is not 0 (a
/// minimum of non-zero values has one bit pattern); the caller runs the loop when it is.
///
/// # Safety
/// The CPU must support AVX.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx")]
#[inline]
pub unsafe fn static_free_distance_avx(ns: &[Lanes8], horizon: f32, ex: f32, ey: f32) -> f32 {
    use std::arch::x86_64::*;
    let (vex, vey) = (_mm256_set1_ps(ex), _mm256_set1_ps(ey));
    let zero = _mm256_setzero_ps();
    let mut acc = _mm256_set1_ps(f32::INFINITY);
    for l in ns {
        // SAFETY: each array holds 8 f32.
        let (dx, dy, c) = unsafe {
            (
                _mm256_loadu_ps(l.dx.as_ptr()),
                _mm256_loadu_ps(l.dy.as_ptr()),
                _mm256_loadu_ps(l.c.as_ptr()),
            )
        };
        let b = _mm256_add_ps(_mm256_mul_ps(dx, vex), _mm256_mul_ps(dy, vey));
        let d = _mm256_sub_ps(_mm256_mul_ps(b, b), c);
        let ds = _mm256_sub_ps(b, _mm256_sqrt_ps(d));
        let pass = _mm256_and_ps(
            _mm256_and_ps(
                _mm256_cmp_ps::<_CMP_NLT_UQ>(b, zero),
                _mm256_cmp_ps::<_CMP_NLT_UQ>(d, zero),
            ),
            _mm256_and_ps(
                _mm256_cmp_ps::<_CMP_NLT_UQ>(ds, zero),
                _mm256_cmp_ps::<_CMP_LT_OQ>(ds, acc),
            ),
        );
        acc = _mm256_blendv_ps(acc, ds, pass);
    }
    // SAFETY: AVX is enabled in this function.
    unsafe { min_with(acc, horizon) }
}

/// [`crate::core::collision_computation::Neighbours::sense`] on the AVX path, 8 agents at a
/// time: fills `blocks` (one per 8 agents of `crowd`) and their `valid` bits, returns whether a
/// neighbour overlaps. Per slot the operations of [`Sensor::entry`] and the range test, in the
/// same order; slots that hold nobody get the neutral entry (every field masked to `+0`, `C = 1`).
///
/// # Safety
/// The CPU must support AVX.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx")]
pub unsafe fn sense_avx(
    crowd: &Crowd,
    me: usize,
    sensor: &Sensor,
    blocks: &mut [Lanes8],
    valid: &mut [u8],
) -> bool {
    use std::arch::x86_64::*;
    let (p0, p1) = (_mm256_set1_ps(sensor.pos[0]), _mm256_set1_ps(sensor.pos[1]));
    let range = _mm256_set1_ps(sensor.range);
    let m0 = _mm256_set1_ps(sensor.inflated_radius);
    let eps = _mm256_set1_ps(sensor.epsilon);
    let one = _mm256_set1_ps(1.0);
    let lane = _mm256_setr_ps(0.0, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0);
    // agent indices are exact in f32 up to 2^24
    let me_f = _mm256_set1_ps(me as f32);
    let mut overlap = false;
    for (b, (out, bits)) in blocks.iter_mut().zip(valid.iter_mut()).enumerate() {
        let o = b * LANES8;
        // SAFETY: the crowd is padded to a multiple of 8 (`Crowd::finish`) and `blocks` has
        // one entry per 8 of its slots.
        let (px, py, vx, vy, r) = unsafe {
            (
                _mm256_loadu_ps(crowd.px.as_ptr().add(o)),
                _mm256_loadu_ps(crowd.py.as_ptr().add(o)),
                _mm256_loadu_ps(crowd.vx.as_ptr().add(o)),
                _mm256_loadu_ps(crowd.vy.as_ptr().add(o)),
                _mm256_loadu_ps(crowd.r.as_ptr().add(o)),
            )
        };
        let mut dx = _mm256_sub_ps(px, p0);
        let mut dy = _mm256_sub_ps(py, p1);
        let d = _mm256_sqrt_ps(_mm256_add_ps(_mm256_mul_ps(dx, dx), _mm256_mul_ps(dy, dy)));
        let idx = _mm256_add_ps(lane, _mm256_set1_ps(o as f32));
        let ok = _mm256_and_ps(
            _mm256_cmp_ps::<_CMP_LT_OQ>(d, _mm256_add_ps(range, r)),
            _mm256_cmp_ps::<_CMP_NEQ_OQ>(idx, me_f),
        );
        let m = _mm256_add_ps(m0, r);
        let mut nd = d;
        if sensor.epsilon > 0.0 {
            let push = _mm256_cmp_ps::<_CMP_LT_OQ>(_mm256_sub_ps(d, m), eps);
            let k = _mm256_div_ps(_mm256_add_ps(m, eps), d);
            let (kx, ky) = (_mm256_mul_ps(dx, k), _mm256_mul_ps(dy, k));
            let knd = _mm256_sqrt_ps(_mm256_add_ps(_mm256_mul_ps(kx, kx), _mm256_mul_ps(ky, ky)));
            dx = _mm256_blendv_ps(dx, kx, push);
            dy = _mm256_blendv_ps(dy, ky, push);
            nd = _mm256_blendv_ps(d, knd, push);
        }
        let c = _mm256_sub_ps(
            _mm256_add_ps(_mm256_mul_ps(dx, dx), _mm256_mul_ps(dy, dy)),
            _mm256_mul_ps(m, m),
        );
        let c = _mm256_blendv_ps(one, c, ok);
        // SAFETY: each array holds 8 f32.
        unsafe {
            _mm256_storeu_ps(out.dx.as_mut_ptr(), _mm256_and_ps(dx, ok));
            _mm256_storeu_ps(out.dy.as_mut_ptr(), _mm256_and_ps(dy, ok));
            _mm256_storeu_ps(out.vx.as_mut_ptr(), _mm256_and_ps(vx, ok));
            _mm256_storeu_ps(out.vy.as_mut_ptr(), _mm256_and_ps(vy, ok));
            _mm256_storeu_ps(out.c.as_mut_ptr(), c);
            _mm256_storeu_ps(out.nd.as_mut_ptr(), _mm256_and_ps(nd, ok));
        }
        *bits = _mm256_movemask_ps(ok) as u8;
        overlap |= _mm256_movemask_ps(_mm256_cmp_ps::<_CMP_LT_OQ>(c, _mm256_setzero_ps())) != 0;
    }
    overlap
}
