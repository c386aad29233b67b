//! numpy's floating-point conventions, reproduced bit for bit (so the paper's statistics, computed
//! with numpy, come out identical to the last bit): pairwise summation, mean, `np.round`, linear
//! percentiles and quantiles, median. The one copy every crate uses (the topology statistics, the
//! CP quantile under `--compat paper`, lime's quartile discretiser in Anchors).

/// numpy's reduction buffer size: `np.sum` of a contiguous float64 array adds the pairwise sums
/// of consecutive 8192-element chunks, left to right.
const BUFFER_SIZE: usize = 8192;
/// numpy's `PW_BLOCKSIZE`: below this, pairwise summation uses 8 interleaved accumulators.
const PAIRWISE_BLOCK: usize = 128;

/// numpy's pairwise summation (`DOUBLE_pairwise_sum`): a plain loop below 8 elements, 8
/// interleaved accumulators combined as `((r0+r1)+(r2+r3))+((r4+r5)+(r6+r7))` up to 128, else
/// split at `n/2` rounded down to a multiple of 8 and recurse.
///
/// ```
/// use vocab::numpy::pairwise_sum;
/// assert_eq!(pairwise_sum(&[1.0, 2.0, 3.0]), 6.0);
/// // 9 elements: r0..r7 = a[0..8] are combined first, a[8] is added last. In f64 the spacing at
/// // 1e16 is 2, so 1e16 + 1 ties to 1e16: ((1e16+1) + 2) + 4 = 1e16 + 6, then + 1 ties to even
/// // 1e16 + 8, while a left-to-right loop loses every 1 and gives 1e16.
/// let mut a = [1.0; 9];
/// a[0] = 1e16;
/// assert_eq!(pairwise_sum(&a), 1e16 + 8.0);
/// assert_eq!(a.iter().fold(0.0, |s, x| s + x), 1e16);
/// ```
pub fn pairwise_sum(a: &[f64]) -> f64 {
    let n = a.len();
    if n < 8 {
        let mut res = -0.0;
        for &x in a {
            res += x;
        }
        res
    } else if n <= PAIRWISE_BLOCK {
        let mut r = [a[0], a[1], a[2], a[3], a[4], a[5], a[6], a[7]];
        let whole = n - n % 8;
        let mut i = 8;
        while i < whole {
            for (j, acc) in r.iter_mut().enumerate() {
                *acc += a[i + j];
            }
            i += 8;
        }
        let mut res = ((r[0] + r[1]) + (r[2] + r[3])) + ((r[4] + r[5]) + (r[6] + r[7]));
        for &x in &a[whole..] {
            res += x;
        }
        res
    } else {
        let mut n2 = n / 2;
        n2 -= n2 % 8;
        pairwise_sum(&a[..n2]) + pairwise_sum(&a[n2..])
    }
}

/// `np.sum(a)` for a contiguous float64 array: `0.0 + pairwise(chunk 0) + pairwise(chunk 1) + ...`
/// over 8192-element chunks (checked against numpy 2.2.6 up to 10^5 elements).
///
/// ```
/// use vocab::numpy::sum;
/// assert_eq!(sum(&[]), 0.0);
/// assert_eq!(sum(&[0.5, 0.25, 0.25]), 1.0);
/// // Two 8192-chunks and a 1616-element one; integers this small add exactly.
/// assert_eq!(sum(&[1.0; 18_000]), 18_000.0);
/// ```
pub fn sum(a: &[f64]) -> f64 {
    let mut acc = 0.0;
    for chunk in a.chunks(BUFFER_SIZE) {
        acc += pairwise_sum(chunk);
    }
    acc
}

/// `np.mean(a)` = `np.sum(a) / n` (NaN for an empty slice, as numpy).
///
/// ```
/// use vocab::numpy::mean;
/// assert_eq!(mean(&[1.0, 2.0, 3.0, 4.0]), 2.5); // 10 / 4
/// assert!(mean(&[]).is_nan()); // 0/0, as numpy
/// ```
pub fn mean(a: &[f64]) -> f64 {
    sum(a) / a.len() as f64
}

/// numpy's `power_of_ten` used by `np.round`: exact table up to 1e8, then repeated `*10`.
fn power_of_ten(decimals: u32) -> f64 {
    const P10: [f64; 9] = [1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8];
    if decimals < 9 {
        P10[decimals as usize]
    } else {
        let mut ret = 1e9;
        for _ in 9..decimals {
            ret *= 10.0;
        }
        ret
    }
}

/// `(np.mean(a), np.std(a))` (population std, ddof 0): the mean, then the square root of
/// `np.sum((a - mean)**2) / n` (NaN for an empty slice, as numpy).
///
/// ```
/// use vocab::numpy::mean_std;
/// assert_eq!(mean_std(&[1.0, 3.0]), (2.0, 1.0)); // deviations -1, 1: sqrt(2 / 2)
/// ```
pub fn mean_std(a: &[f64]) -> (f64, f64) {
    let m = mean(a);
    let sq: Vec<f64> = a.iter().map(|&x| (x - m) * (x - m)).collect();
    (m, (sum(&sq) / a.len() as f64).sqrt())
}

/// `np.round(x, decimals)` (also what Python's `round(np.float64, k)` does):
/// `rint(x * 10^k) / 10^k`, ties to even on the binary product. Not the correctly rounded decimal
/// rounding of Python floats: e.g. 2.67445 -> numpy 2.6744 vs Python `round(2.67445, 4)`.
///
/// ```
/// use vocab::numpy::round;
/// assert_eq!(round(1.25, 1), 1.2); // 1.25 * 10 = 12.5 exactly, ties to even: 12
/// assert_eq!(round(-2.5, 0), -2.0);
/// // 2.68745 is 2.68745000000000011.. in binary (Python's round gives 2.6875), but
/// // 2.68745 * 1e4 rounds to exactly 26874.5 in f64, and ties to even give 26874.
/// assert_eq!(round(2.68745, 4), 2.6874);
/// ```
pub fn round(x: f64, decimals: u32) -> f64 {
    let f = power_of_ten(decimals);
    (x * f).round_ties_even() / f
}

/// numpy's `_lerp(a, b, t)`: `a + (b-a)*t` for `t < 0.5`, else `b - (b-a)*(1-t)` (how
/// `np.quantile`'s linear method interpolates between two order statistics).
///
/// ```
/// assert_eq!(vocab::numpy::lerp(1.0, 3.0, 0.25), 1.5); // 1 + 2 * 0.25
/// assert_eq!(vocab::numpy::lerp(1.0, 3.0, 0.75), 2.5); // 3 - 2 * 0.25
/// ```
pub fn lerp(a: f64, b: f64, t: f64) -> f64 {
    let diff = b - a;
    if t >= 0.5 {
        b - diff * (1.0 - t)
    } else {
        a + diff * t
    }
}

/// `np.quantile(a, q)` with the default `linear` method, for `sorted` ascending and non-empty:
/// virtual index `(n-1)*q`, then numpy's `_lerp` between its two neighbours. `q` in [0, 1].
///
/// ```
/// assert_eq!(vocab::numpy::quantile_sorted(&[1.0, 2.0, 3.0, 4.0], 0.25), 1.75);
/// ```
pub fn quantile_sorted(sorted: &[f64], q: f64) -> f64 {
    let n = sorted.len();
    let last = n - 1;
    let virtual_index = last as f64 * q;
    if virtual_index >= last as f64 {
        return sorted[last];
    }
    let below = virtual_index.floor();
    let prev = below as usize;
    lerp(sorted[prev], sorted[prev + 1], virtual_index - below)
}

/// `np.percentile(a, percent)` with the default `linear` method: numpy divides `percent` by 100
/// and takes [`quantile_sorted`]. `percent` in [0, 100].
///
/// ```
/// assert_eq!(vocab::numpy::percentile_sorted(&[1.0, 2.0, 3.0, 4.0], 75.0), 3.25);
/// ```
pub fn percentile_sorted(sorted: &[f64], percent: f64) -> f64 {
    quantile_sorted(sorted, percent / 100.0)
}

/// `np.median` of `sorted` ascending, non-empty: the middle value, or `(a + b) / 2` of the two
/// middle values (numpy takes their `mean`).
///
/// ```
/// use vocab::numpy::median_sorted;
/// assert_eq!(median_sorted(&[1.0, 2.0, 3.0, 4.0]), 2.5); // (2 + 3) / 2
/// assert_eq!(median_sorted(&[1.0, 5.0, 9.0]), 5.0);
/// ```
pub fn median_sorted(sorted: &[f64]) -> f64 {
    let n = sorted.len();
    let mid = n / 2;
    if n % 2 == 1 {
        sorted[mid]
    } else {
        (sorted[mid - 1] + sorted[mid]) / 2.0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    // Values printed by numpy 2.2.6 (`np.round(np.float64(x), 4)`) and checked by hand: 2.68745 is
    // 2.6874500000000001165.. in binary, so decimal rounding (Python's `round(2.68745, 4)`) gives
    // 2.6875, but 2.68745 * 1e4 rounds to exactly 26874.5 in f64 and ties to even give 26874.
    #[test]
    fn round_is_numpy_not_python() {
        assert_eq!(round(2.68745, 4), 2.6874);
        assert_eq!(round(2.00015, 4), 2.0002);
        assert_eq!(round(0.5, 0), 0.0);
        assert_eq!(round(1.5, 0), 2.0);
        assert_eq!(round(-2.5, 0), -2.0);
    }

    // Hand-checked: percentiles of [1,2,3,4] -> virtual index 3*q.
    #[test]
    fn percentile_by_hand() {
        let s = [1.0, 2.0, 3.0, 4.0];
        assert_eq!(percentile_sorted(&s, 25.0), 1.75);
        assert_eq!(percentile_sorted(&s, 75.0), 3.25);
        assert_eq!(percentile_sorted(&s, 100.0), 4.0);
        assert_eq!(percentile_sorted(&s, 0.0), 1.0);
        assert_eq!(median_sorted(&s), 2.5);
        assert_eq!(median_sorted(&[3.0]), 3.0);
        assert_eq!(percentile_sorted(&s, 50.0), 2.5);
        assert_eq!(percentile_sorted(&[7.0], 50.0), 7.0);
        // numpy.quantile([1, 2, 3, 4], 0.9) = 3.7 (h = 2.7: 4 - (4 - 3) * 0.3 from the upper side).
        assert_eq!(
            quantile_sorted(&s, 0.9),
            4.0 - 1.0 * (1.0 - (3.0f64 * 0.9 - 2.0))
        );
    }

    // Hand-checked: with 9 elements the 8-accumulator path adds element 8 last, after combining
    // r0..r7; with 1e16 and ones the order is visible (1e16 + 1 == 1e16 in f64).
    #[test]
    fn pairwise_order_by_hand() {
        let mut a = [1.0; 9];
        a[0] = 1e16;
        // r0 = 1e16, r1..r7 = 1: ((1e16+1)+(1+1))+((1+1)+(1+1)) = (1e16+2)+4, then + a[8].
        // 1e16+1 ties to 1e16; (1e16+2)+4 = 1e16+6; +1 ties to even 1e16+8.
        assert_eq!(pairwise_sum(&a), 1e16 + 8.0);
        assert_ne!(pairwise_sum(&a), a.iter().sum::<f64>());
    }
}
