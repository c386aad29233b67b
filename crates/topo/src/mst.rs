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
        let mut arg = 0;
        let mut arg_d2 = f64::INFINITY;
        for (k, &b) in best_m.iter().enumerate() {
            if b < arg_d2 {
                arg_d2 = b;
                arg = k;
            }
        }
        *edge = best_m[arg].sqrt();
        nx = xs_m[arg];
        ny = ys_m[arg];
        if far_m[arg] > max_d2 {
            max_d2 = far_m[arg];
        }
        m -= 1;
        xs[arg] = xs[m];
        ys[arg] = ys[m];
        best[arg] = best[m];
        far[arg] = far[m];
    }
    max_d2.sqrt()
}
