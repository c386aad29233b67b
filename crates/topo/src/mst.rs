//! Prim's O(n^2) Euclidean minimum spanning tree on squared distances, fused with the diameter.
//!
//! Every unordered pair is visited exactly once (when the first of its two points joins the tree),
//! so the same pass yields the maximum squared distance. Only the n-1 chosen edges and the
//! diameter are square-rooted; `sqrt` is monotone, so these equal the lengths an MST on the
//! distances themselves would pick (the multiset of MST weights is unique).

use crate::distance::squared_distance;

/// Writes the n-1 MST edge lengths of `points` (in the order Prim adds them, zero lengths of
/// duplicate points included) into `lengths[..n-1]` and returns the diameter (max pairwise
/// distance; 0 for fewer than 2 points). `remaining` and `best` are scratch of length >= n.
/// Never panics, also on NaN coordinates (the results are then meaningless).
pub(crate) fn prim_lengths_and_diameter(
    points: &[[f64; 2]],
    remaining: &mut [usize],
    best: &mut [f64],
    lengths: &mut [f64],
) -> f64 {
    let n = points.len();
    if n < 2 {
        return 0.0;
    }
    let mut m = n - 1;
    for k in 0..m {
        remaining[k] = k + 1;
        best[k] = f64::INFINITY;
    }
    let mut newest = points[0];
    let mut max_d2 = 0.0f64;
    for edge in lengths.iter_mut().take(n - 1) {
        let mut arg = 0;
        let mut arg_d2 = f64::INFINITY;
        for k in 0..m {
            let d2 = squared_distance(newest, points[remaining[k]]);
            if d2 > max_d2 {
                max_d2 = d2;
            }
            if d2 < best[k] {
                best[k] = d2;
            }
            if best[k] < arg_d2 {
                arg_d2 = best[k];
                arg = k;
            }
        }
        *edge = best[arg].sqrt();
        newest = points[remaining[arg]];
        m -= 1;
        remaining[arg] = remaining[m];
        best[arg] = best[m];
    }
    max_d2.sqrt()
}
