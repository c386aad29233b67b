//! Prim's O(n^2) Euclidean minimum spanning tree on squared distances, fused with the diameter.
//!
//! Every unordered pair is visited exactly once (when the first of its two points joins the tree),
//! so the same pass yields the maximum squared distance. Only the n-1 chosen edges and the
//! diameter are square-rooted; `sqrt` is monotone, so these equal the lengths an MST on the
//! distances themselves would pick (the multiset of MST weights is unique). Squared distances are
//! `dx*dx + dy*dy` exactly as [`crate::squared_distance`], so lengths are bit-identical to gudhi's.

/// Scratch buffers of [`prim_lengths_and_diameter`], each of length >= n: the coordinates of the
/// points not yet in the tree (kept compact by swap-removal), their squared distance to the tree,
/// and the largest squared distance seen per slot (an element-wise max, so the loop vectorizes).
pub(crate) struct PrimScratch<'a> {
    pub xs: &'a mut [f64],
    pub ys: &'a mut [f64],
    pub best: &'a mut [f64],
    pub far: &'a mut [f64],
}

/// Writes the n-1 MST edge lengths of `points` (in the order Prim adds them, zero lengths of
/// duplicate points included) into `lengths[..n-1]` and returns the diameter (max pairwise
/// distance; 0 for fewer than 2 points). Never panics, also on NaN coordinates (the results are
/// then meaningless).
pub(crate) fn prim_lengths_and_diameter(
    points: &[[f64; 2]],
    scratch: PrimScratch<'_>,
    lengths: &mut [f64],
) -> f64 {
    #[cfg(target_arch = "x86_64")]
    if std::is_x86_feature_detected!("avx") {
        // SAFETY: the CPU has AVX (checked just above).
        return unsafe { prim_avx(points, scratch, lengths) };
    }
    prim(points, scratch, lengths)
}

/// [`prim`] compiled for AVX: the distance loop runs 4 points at a time instead of SSE2's 2, with
/// the same operations per point (no FMA), so the same bits (callgrind: docs/simulator.md).
///
/// # Safety
/// The CPU must support AVX.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx")]
unsafe fn prim_avx(points: &[[f64; 2]], scratch: PrimScratch<'_>, lengths: &mut [f64]) -> f64 {
    if (2..=SMALL).contains(&points.len()) {
        // SAFETY: AVX is enabled in this function.
        return unsafe { prim_small_avx(points, lengths) };
    }
    prim(points, scratch, lengths)
}

/// Clouds up to this many points take [`prim_small_avx`].
#[cfg(target_arch = "x86_64")]
const SMALL: usize = 32;

/// [`prim`] for 2–[`SMALL`] points on AVX: the buffers are local arrays padded to a multiple of
/// 4 slots, so the distance loop runs whole vectors of 4 (the slots past the remaining points
/// are computed and never read) without the run-time alias checks and scalar tail the compiler
/// puts around the slice version (callgrind: the entropy series of a collision run 14.8 M ->
/// 12.0 M instructions, docs/simulator.md). Per point the same operations (`dx·dx + dy·dy`, no FMA; `max`/`min` as
/// `d2 > far ? d2 : far`, `d2 < best ? d2 : best`, which `vmaxpd`/`vminpd` compute, NaN included)
/// and the same arg-min, so the same bits.
///
/// # Safety
/// The CPU must support AVX.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx")]
unsafe fn prim_small_avx(points: &[[f64; 2]], lengths: &mut [f64]) -> f64 {
    use std::arch::x86_64::*;
    let n = points.len();
    let mut xs = [0.0f64; SMALL];
    let mut ys = [0.0f64; SMALL];
    let mut best = [f64::INFINITY; SMALL];
    let mut far = [0.0f64; SMALL];
    for (k, p) in points[1..].iter().enumerate() {
        xs[k] = p[0];
        ys[k] = p[1];
    }
    let mut m = n - 1;
    let [mut nx, mut ny] = points[0];
    let mut max_d2 = 0.0f64;
    for edge in lengths[..n - 1].iter_mut() {
        let (vx, vy) = (_mm256_set1_pd(nx), _mm256_set1_pd(ny));
        for k in (0..m.div_ceil(4) * 4).step_by(4) {
            // SAFETY: k + 4 <= SMALL (m < SMALL), each array holds SMALL f64.
            unsafe {
                let dx = _mm256_sub_pd(vx, _mm256_loadu_pd(xs.as_ptr().add(k)));
                let dy = _mm256_sub_pd(vy, _mm256_loadu_pd(ys.as_ptr().add(k)));
                let d2 = _mm256_add_pd(_mm256_mul_pd(dx, dx), _mm256_mul_pd(dy, dy));
                let f = _mm256_max_pd(d2, _mm256_loadu_pd(far.as_ptr().add(k)));
                let b = _mm256_min_pd(d2, _mm256_loadu_pd(best.as_ptr().add(k)));
                _mm256_storeu_pd(far.as_mut_ptr().add(k), f);
                _mm256_storeu_pd(best.as_mut_ptr().add(k), b);
            }
        }
        (*edge, [nx, ny]) =
            take_nearest(&mut xs, &mut ys, &mut best, &mut far, &mut m, &mut max_d2);
    }
    max_d2.sqrt()
}

/// The body of [`prim_lengths_and_diameter`].
#[inline(always)]
fn prim(points: &[[f64; 2]], scratch: PrimScratch<'_>, lengths: &mut [f64]) -> f64 {
    let n = points.len();
    if n < 2 {
        return 0.0;
    }
    let PrimScratch { xs, ys, best, far } = scratch;
    let mut m = n - 1;
    for (k, p) in points[1..].iter().enumerate() {
        xs[k] = p[0];
        ys[k] = p[1];
        best[k] = f64::INFINITY;
        far[k] = 0.0;
    }
    let [mut nx, mut ny] = points[0];
    let mut max_d2 = 0.0f64;
    for edge in lengths[..n - 1].iter_mut() {
        let (xs_m, ys_m) = (&xs[..m], &ys[..m]);
        let (best_m, far_m) = (&mut best[..m], &mut far[..m]);
        for k in 0..m {
            let dx = nx - xs_m[k];
            let dy = ny - ys_m[k];
            let d2 = dx * dx + dy * dy;
            far_m[k] = if d2 > far_m[k] { d2 } else { far_m[k] };
            best_m[k] = if d2 < best_m[k] { d2 } else { best_m[k] };
        }
        (*edge, [nx, ny]) = take_nearest(xs, ys, best, far, &mut m, &mut max_d2);
    }
    max_d2.sqrt()
}

/// The step shared by both Prim loops: the remaining point nearest the tree (the first of equal
/// squared distances) among the first `m` slots joins it: returns its edge length and position,
/// raises `max_d2` to its largest squared distance, and swap-removes it (`m` decreases by one).
#[inline(always)]
fn take_nearest(
    xs: &mut [f64],
    ys: &mut [f64],
    best: &mut [f64],
    far: &mut [f64],
    m: &mut usize,
    max_d2: &mut f64,
) -> (f64, [f64; 2]) {
    let mut arg = 0;
    let mut arg_d2 = f64::INFINITY;
    for (k, &b) in best[..*m].iter().enumerate() {
        if b < arg_d2 {
            arg_d2 = b;
            arg = k;
        }
    }
    let joined = (best[arg].sqrt(), [xs[arg], ys[arg]]);
    if far[arg] > *max_d2 {
        *max_d2 = far[arg];
    }
    *m -= 1;
    xs[arg] = xs[*m];
    ys[arg] = ys[*m];
    best[arg] = best[*m];
    far[arg] = far[*m];
    joined
}

#[cfg(test)]
mod tests {
    use super::*;

    fn run(points: &[[f64; 2]], avx: bool) -> (Vec<u64>, u64) {
        let n = points.len();
        let (mut xs, mut ys, mut best, mut far) =
            (vec![0.0; n], vec![0.0; n], vec![0.0; n], vec![0.0; n]);
        let mut lengths = vec![0.0; n];
        let scratch = PrimScratch {
            xs: &mut xs,
            ys: &mut ys,
            best: &mut best,
            far: &mut far,
        };
        #[cfg(target_arch = "x86_64")]
        let d = if avx {
            // SAFETY: only called when the CPU has AVX.
            unsafe { prim_avx(points, scratch, &mut lengths) }
        } else {
            prim(points, scratch, &mut lengths)
        };
        #[cfg(not(target_arch = "x86_64"))]
        let d = prim(points, scratch, &mut lengths);
        let l = lengths[..n.saturating_sub(1)]
            .iter()
            .map(|v| v.to_bits())
            .collect();
        (l, d.to_bits())
    }

    /// The AVX paths (local arrays up to 32 points, slices from 33) give the baseline's edges in
    /// the same order and its diameter, bit for bit, on clouds of 2–40 points (duplicates,
    /// collinear points and NaN coordinates included).
    #[test]
    fn avx_and_baseline_paths_agree() {
        if !cfg!(target_arch = "x86_64") || !std::is_x86_feature_detected!("avx") {
            eprintln!("no AVX on this CPU: one path only");
            return;
        }
        let mut state = 0x9e37_79b9_7f4a_7c15u64;
        let mut next = || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            (state >> 11) as f64 / (1u64 << 53) as f64 * 4.0 - 2.0
        };
        for trial in 0..3000 {
            let n = 2 + trial % 39;
            let mut pts: Vec<[f64; 2]> = (0..n).map(|_| [next(), next()]).collect();
            if trial % 5 == 0 {
                pts[n - 1] = pts[0]; // a duplicate point: a zero-length edge
            }
            if trial % 7 == 0 {
                for p in pts.iter_mut() {
                    p[1] = 0.5; // collinear
                }
            }
            if trial % 11 == 0 {
                pts[n / 2][trial % 2] = f64::NAN;
            }
            assert_eq!(run(&pts, true), run(&pts, false), "trial {trial}");
        }
    }
}
