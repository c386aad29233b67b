//! numpy's default (`method="linear"`) percentile, as lime's `QuartileDiscretizer` computes it.

/// The `p`-th percentile (0..=100) of `sorted` (ascending, non-empty, finite), with numpy 1.25's
/// linear interpolation: virtual index h = (n − 1)·p/100, and numpy's `_lerp`, which for a
/// fractional part t ≥ 0.5 interpolates from the upper neighbour (`b − (b − a)(1 − t)`).
pub fn percentile_sorted(sorted: &[f64], p: f64) -> f64 {
    let n = sorted.len();
    debug_assert!(n > 0);
    let q = p / 100.0;
    let h = (n as f64 - 1.0) * q;
    let lo = h.floor();
    let t = h - lo;
    let i = (lo as usize).min(n - 1);
    let j = (i + 1).min(n - 1);
    let (a, b) = (sorted[i], sorted[j]);
    let diff = b - a;
    if t >= 0.5 {
        b - diff * (1.0 - t)
    } else {
        a + diff * t
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    // Expected values by hand: numpy.percentile([1, 2, 3, 4], [25, 50, 75]) = 1.75, 2.5, 3.25
    // (h = 0.75, 1.5, 2.25).
    #[test]
    fn small_hand_case() {
        let v = [1.0, 2.0, 3.0, 4.0];
        assert_eq!(percentile_sorted(&v, 25.0), 1.75);
        assert_eq!(percentile_sorted(&v, 50.0), 2.5);
        assert_eq!(percentile_sorted(&v, 75.0), 3.25);
        assert_eq!(percentile_sorted(&[7.0], 50.0), 7.0);
    }
}
