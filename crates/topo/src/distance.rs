//! Euclidean distance exactly as the paper's pipeline computes it in f64: gudhi's
//! `Euclidean_distance` and scipy's `distance_matrix` both take `sqrt(dx*dx + dy*dy)` (no `hypot`,
//! no fused multiply-add), so the MST lengths and the diameter are bit-identical to theirs.

/// `dx*dx + dy*dy` in f64, x term first (the order gudhi and scipy accumulate in); in the squared
/// unit of the coordinates.
///
/// ```
/// // dx = 3, dy = 4: 9 + 16 = 25.
/// assert_eq!(topo::squared_distance([1.0, 1.0], [4.0, 5.0]), 25.0);
/// assert_eq!(topo::squared_distance([2.0, -1.0], [2.0, -1.0]), 0.0);
/// ```
#[inline]
pub fn squared_distance(a: [f64; 2], b: [f64; 2]) -> f64 {
    let dx = a[0] - b[0];
    let dy = a[1] - b[1];
    dx * dx + dy * dy
}

/// `sqrt(dx*dx + dy*dy)`, the Euclidean distance of gudhi's Rips complex and scipy's
/// `distance_matrix` (bit-identical to both), in the unit of the coordinates.
///
/// ```
/// // A 3-4-5 triangle's hypotenuse.
/// assert_eq!(topo::euclidean_distance([0.0, 0.0], [3.0, 4.0]), 5.0);
/// // Symmetric: (0,0)-(1,1) both ways is sqrt(2).
/// let d = topo::euclidean_distance([1.0, 1.0], [0.0, 0.0]);
/// assert_eq!(d, topo::euclidean_distance([0.0, 0.0], [1.0, 1.0]));
/// assert_eq!(d, 2f64.sqrt());
/// ```
#[inline]
pub fn euclidean_distance(a: [f64; 2], b: [f64; 2]) -> f64 {
    squared_distance(a, b).sqrt()
}
