//! Which vector width computes HL's dynamic free distance: 4 lanes (SSE, the baseline x86-64
//! build, and the portable `wide` path everywhere else) or 8 lanes (AVX, chosen at run time when
//! the CPU has it). Both paths do the same IEEE single-precision operations per neighbour in the
//! same order (no FMA: every product is rounded before it is added), so they return the same bits;
//! only the number of neighbours per register differs (19 neighbours: 5 SSE or 3 AVX registers).
//!
//! Why `unsafe` here: `std::arch` AVX intrinsics inside a `#[target_feature(enable = "avx")]`
//! function, called only after `is_x86_feature_detected!("avx")`. The `wide` crate cannot give AVX
//! code from a runtime check (it selects its implementation at compile time). Measured:
//! callgrind instructions per 2000-step collision run and `bench_sim.sh` times are in
//! docs/simulator.md.

use crate::core::collision_computation::Neighbour;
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

/// [`LANES8`] neighbours in structure-of-arrays form; unused slots never constrain (`δ = 0`,
/// `C = 1`), as in [`crate::core::collision_computation::Lanes`].
///
/// ```
/// use navsim::core::collision_computation::Neighbour;
/// use navsim::core::simd::Lanes8;
/// let n = Neighbour { dx: 3.0, dy: 4.0, vx: 0.0, vy: 0.0, c: 24.0 };
/// let l = Lanes8::pack(&[n]);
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
    /// Packs up to [`LANES8`] neighbours.
    pub fn pack(chunk: &[Neighbour]) -> Self {
        let mut l = Lanes8::EMPTY;
        for (k, n) in chunk.iter().take(LANES8).enumerate() {
            l.set(k, n);
        }
        l
    }

    /// No neighbour in any lane: the slots that never constrain (`δ = 0`, `C = 1`), as
    /// [`crate::core::collision_computation::Lanes`] pads.
    pub const EMPTY: Lanes8 = Lanes8 {
        dx: [0.0; LANES8],
        dy: [0.0; LANES8],
        vx: [0.0; LANES8],
        vy: [0.0; LANES8],
        c: [1.0; LANES8],
        nd: [0.0; LANES8],
    };

    /// Writes `n` into lane `k` (< [`LANES8`]) in place (the per-step packing: no temporary
    /// arrays to copy; callgrind in docs/simulator.md).
    #[inline]
    pub fn set(&mut self, k: usize, n: &Neighbour) {
        self.set_with_norm(k, n, norm2(n.dx, n.dy));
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

/// The dynamic free distance on the AVX path (see
/// [`crate::core::collision_computation::dynamic_free_distance`] for the meaning and units); the
/// caller checked [`avx_available`]. Same operations as the 4-lane path, lane by lane.
///
/// # Safety
/// The CPU must support AVX.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx")]
pub unsafe fn dynamic_free_distance_avx(
    ns: &[Lanes8],
    speed: f32,
    horizon: f32,
    cos_barrier: f32,
    ex: f32,
    ey: f32,
) -> f32 {
    use std::arch::x86_64::*;
    let s = speed;
    let (vx, vy) = (s * ex, s * ey);
    let (vx, vy, sv) = (_mm256_set1_ps(vx), _mm256_set1_ps(vy), _mm256_set1_ps(s));
    let cos_b = _mm256_set1_ps(cos_barrier);
    let inf = _mm256_set1_ps(f32::INFINITY);
    let zero = _mm256_setzero_ps();
    let mut acc = inf;
    for l in ns {
        // SAFETY: each array holds 8 f32 (unaligned loads).
        let (ldx, ldy, lvx, lvy, lc, lnd) = unsafe {
            (
                _mm256_loadu_ps(l.dx.as_ptr()),
                _mm256_loadu_ps(l.dy.as_ptr()),
                _mm256_loadu_ps(l.vx.as_ptr()),
                _mm256_loadu_ps(l.vy.as_ptr()),
                _mm256_loadu_ps(l.c.as_ptr()),
                _mm256_loadu_ps(l.nd.as_ptr()),
            )
        };
        let dvx = _mm256_sub_ps(vx, lvx);
        let dvy = _mm256_sub_ps(vy, lvy);
        let b = _mm256_add_ps(_mm256_mul_ps(ldx, dvx), _mm256_mul_ps(ldy, dvy));
        let a = _mm256_add_ps(_mm256_mul_ps(dvx, dvx), _mm256_mul_ps(dvy, dvy));
        let thr = _mm256_mul_ps(_mm256_mul_ps(_mm256_sqrt_ps(a), lnd), cos_b);
        let d = _mm256_sub_ps(_mm256_mul_ps(b, b), _mm256_mul_ps(a, lc));
        let dist = _mm256_div_ps(_mm256_mul_ps(sv, _mm256_sub_ps(b, _mm256_sqrt_ps(d))), a);
        let ahead = _mm256_and_ps(
            _mm256_and_ps(
                _mm256_cmp_ps::<_CMP_GT_OQ>(b, zero),
                _mm256_cmp_ps::<_CMP_GE_OQ>(d, zero),
            ),
            _mm256_cmp_ps::<_CMP_GE_OQ>(dist, zero),
        );
        let outside = _mm256_blendv_ps(inf, dist, ahead);
        let inside = _mm256_blendv_ps(zero, inf, _mm256_cmp_ps::<_CMP_LT_OQ>(b, thr));
        let v = _mm256_blendv_ps(outside, inside, _mm256_cmp_ps::<_CMP_LT_OQ>(lc, zero));
        acc = _mm256_blendv_ps(acc, v, _mm256_cmp_ps::<_CMP_LT_OQ>(v, acc));
    }
    let mut out = [0.0f32; LANES8];
    // SAFETY: `out` holds 8 f32.
    unsafe { _mm256_storeu_ps(out.as_mut_ptr(), acc) };
    let mut free = horizon;
    for v in out {
        if v < free {
            free = v;
        }
    }
    free
}
