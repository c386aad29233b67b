//! Euclidean distance exactly as the paper's pipeline computes it in f64: gudhi's
//! `Euclidean_distance` and scipy's `distance_matrix` both take `sqrt(dx*dx + dy*dy)` (no `hypot`,
//! no fused multiply-add), so the MST lengths and the diameter are bit-identical to theirs.

/// `dx*dx + dy*dy` in f64, x term first (the order gudhi and scipy accumulate in).
#[inline]
pub fn squared_distance(a: [f64; 2], b: [f64; 2]) -> f64 {
    let dx = a[0] - b[0];
    let dy = a[1] - b[1];
    dx * dx + dy * dy
}

/// `sqrt(dx*dx + dy*dy)`, the Euclidean distance of gudhi's Rips complex and scipy's
/// `distance_matrix` (bit-identical to both).
#[inline]
pub fn euclidean_distance(a: [f64; 2], b: [f64; 2]) -> f64 {
    squared_distance(a, b).sqrt()
}
