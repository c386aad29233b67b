//! The subset of numpy's legacy `RandomState` (MT19937) and scikit-learn's sampling helpers that
//! bagging and the tree splitter consume, reproduced draw for draw so that an integer seed gives
//! the same row subsets and tie-breaks as scikit-learn 1.3 (verified against it in tests/skope_cart.rs).

use rand_mt::Mt;

/// `numpy.random.RandomState(seed)` (legacy seeding, `init_genrand`).
///
/// ```
/// use rules::skope::numpy_rng::{MAX_INT, NumpyRandomState};
/// // numpy: RandomState(12).randint(2**31 - 1, size=3) = [662124363, 1916507803, 1031005574].
/// let mut rs = NumpyRandomState::new(12);
/// let seeds: Vec<u32> = (0..3).map(|_| rs.randint(0, MAX_INT)).collect();
/// assert_eq!(seeds, [662124363, 1916507803, 1031005574]);
/// ```
pub struct NumpyRandomState {
    mt: Mt,
}

/// Largest value of a signed 32-bit integer (`np.iinfo(np.int32).max`, sklearn's `MAX_INT`).
pub const MAX_INT: u32 = i32::MAX as u32;

impl NumpyRandomState {
    /// `RandomState(seed)`.
    ///
    /// ```
    /// use rules::skope::numpy_rng::NumpyRandomState;
    /// // MT19937 seeded with 5489 (the reference seed): the first output is 3499211612.
    /// assert_eq!(NumpyRandomState::new(5489).next_u32(), 3499211612);
    /// ```
    pub fn new(seed: u32) -> Self {
        NumpyRandomState { mt: Mt::new(seed) }
    }

    /// The next raw 32-bit MT19937 output.
    ///
    /// ```
    /// use rules::skope::numpy_rng::NumpyRandomState;
    /// let (mut a, mut b) = (NumpyRandomState::new(7), NumpyRandomState::new(7));
    /// let first = a.next_u32();
    /// assert_eq!(first, b.next_u32()); // the same seed, the same stream
    /// assert_ne!(a.next_u32(), first);
    /// ```
    pub fn next_u32(&mut self) -> u32 {
        self.mt.next_u32()
    }

    /// Uniform integer in `[0, max]` by masked rejection (numpy `random_interval`, and
    /// `randint(low, high)` with `max = high - low - 1` for ranges below 2^32).
    ///
    /// ```
    /// use rules::skope::numpy_rng::NumpyRandomState;
    /// let (mut a, mut b) = (NumpyRandomState::new(3), NumpyRandomState::new(3));
    /// // max = 255 is its own mask: every draw is accepted, so the result is the low byte.
    /// assert_eq!(a.interval(255), b.next_u32() & 255);
    /// // max = 0 draws nothing.
    /// assert_eq!(a.interval(0), 0);
    /// assert_eq!(a.next_u32(), b.next_u32());
    /// // Otherwise draws above max are rejected.
    /// assert!((0..100).all(|_| a.interval(5) <= 5));
    /// ```
    pub fn interval(&mut self, max: u32) -> u32 {
        if max == 0 {
            return 0;
        }
        let mut mask = max;
        mask |= mask >> 1;
        mask |= mask >> 2;
        mask |= mask >> 4;
        mask |= mask >> 8;
        mask |= mask >> 16;
        loop {
            let v = self.next_u32() & mask;
            if v <= max {
                return v;
            }
        }
    }

    /// `randint(low, high)` for `high > low` (exclusive upper bound).
    ///
    /// ```
    /// use rules::skope::numpy_rng::NumpyRandomState;
    /// let (mut a, mut b) = (NumpyRandomState::new(3), NumpyRandomState::new(3));
    /// // randint(10, 266) = 10 + interval(255) = 10 + the low byte of one draw.
    /// assert_eq!(a.randint(10, 266), 10 + (b.next_u32() & 255));
    /// assert_eq!(a.randint(4, 5), 4); // one value only
    /// ```
    pub fn randint(&mut self, low: u32, high: u32) -> u32 {
        low + self.interval(high - low - 1)
    }

    /// `permutation(n)`: Fisher–Yates from the end with `random_interval(i)`.
    ///
    /// ```
    /// use rules::skope::numpy_rng::NumpyRandomState;
    /// let (mut a, mut b) = (NumpyRandomState::new(3), NumpyRandomState::new(3));
    /// // n = 2: one step, j = interval(1) = the lowest bit of one draw; j = 0 swaps the two.
    /// let expected = if b.next_u32() & 1 == 0 { [1, 0] } else { [0, 1] };
    /// assert_eq!(a.permutation(2), expected);
    /// let mut p = a.permutation(10);
    /// p.sort_unstable();
    /// assert_eq!(p, (0..10).collect::<Vec<usize>>());
    /// ```
    pub fn permutation(&mut self, n: usize) -> Vec<usize> {
        let mut v: Vec<usize> = (0..n).collect();
        for i in (1..n).rev() {
            let j = self.interval(i as u32) as usize;
            v.swap(i, j);
        }
        v
    }
}

/// scikit-learn's `sample_without_replacement(n_population, n_samples, method="auto")`.
///
/// ```
/// use rules::skope::numpy_rng::{NumpyRandomState, sample_without_replacement};
/// // scikit-learn 1.3: sample_without_replacement(4, 3, random_state=RandomState(3)) = [3, 1, 0].
/// assert_eq!(
///     sample_without_replacement(&mut NumpyRandomState::new(3), 4, 3),
///     [3, 1, 0]
/// );
/// // All of the population (ratio 1, reservoir method): the identity, no draw.
/// assert_eq!(
///     sample_without_replacement(&mut NumpyRandomState::new(3), 4, 4),
///     [0, 1, 2, 3]
/// );
/// // 5 of 1000 (ratio below 0.01): the tracking method.
/// let mut s = sample_without_replacement(&mut NumpyRandomState::new(9), 1000, 5);
/// s.sort_unstable();
/// s.dedup();
/// assert!(s.len() == 5 && s.iter().all(|&i| i < 1000));
/// ```
pub fn sample_without_replacement(
    rng: &mut NumpyRandomState,
    n_population: usize,
    n_samples: usize,
) -> Vec<usize> {
    let ratio = if n_population == 0 {
        1.0
    } else {
        n_samples as f64 / n_population as f64
    };
    if ratio > 0.01 && ratio < 0.99 {
        let mut p = rng.permutation(n_population);
        p.truncate(n_samples);
        return p;
    }
    if ratio < 0.2 {
        let mut selected = std::collections::HashSet::with_capacity(n_samples);
        let mut out = Vec::with_capacity(n_samples);
        for _ in 0..n_samples {
            let mut j = rng.randint(0, n_population as u32) as usize;
            while selected.contains(&j) {
                j = rng.randint(0, n_population as u32) as usize;
            }
            selected.insert(j);
            out.push(j);
        }
        return out;
    }
    let mut out: Vec<usize> = (0..n_samples).collect();
    for i in n_samples..n_population {
        let j = rng.randint(0, i as u32 + 1) as usize;
        if j < n_samples {
            out[j] = i;
        }
    }
    out
}

/// scikit-learn's tree RNG `our_rand_r` (xorshift on a 32-bit state, result below 2^31).
///
/// ```
/// use rules::skope::numpy_rng::RandR;
/// // State 1: x ^= x << 13 -> 8193; x ^= x >> 17 -> 8193; x ^= x << 5 -> 8193 ^ 262176 = 270369.
/// let mut r = RandR::new(1);
/// assert_eq!(r.rand_int(0, 1_000_000), 270369);
/// ```
pub struct RandR {
    state: u32,
}

/// `RAND_R_MAX` of scikit-learn's tree utilities.
pub const RAND_R_MAX: u32 = 0x7FFF_FFFF;

impl RandR {
    /// The generator with the given raw state (0 is replaced by 1 on the first draw, as in
    /// scikit-learn).
    ///
    /// ```
    /// use rules::skope::numpy_rng::RandR;
    /// // State 0 would stay 0 under xorshift; it is replaced by 1.
    /// assert_eq!(RandR::new(0).rand_int(0, 1_000_000), RandR::new(1).rand_int(0, 1_000_000));
    /// ```
    pub fn new(state: u32) -> Self {
        RandR { state }
    }

    /// The splitter of a tree with `random_state = seed`: `RandomState(seed).randint(0, RAND_R_MAX)`.
    ///
    /// ```
    /// use rules::skope::numpy_rng::RandR;
    /// // numpy: RandomState(12).randint(0, 2**31 - 1) = 662124363, the splitter's state.
    /// let (mut a, mut b) = (RandR::for_tree_seed(12), RandR::new(662124363));
    /// assert_eq!(a.rand_int(0, 1000), b.rand_int(0, 1000));
    /// ```
    pub fn for_tree_seed(seed: u32) -> Self {
        RandR::new(NumpyRandomState::new(seed).randint(0, RAND_R_MAX))
    }

    fn next(&mut self) -> u32 {
        if self.state == 0 {
            self.state = 1;
        }
        self.state ^= self.state << 13;
        self.state ^= self.state >> 17;
        self.state ^= self.state << 5;
        self.state % (RAND_R_MAX + 1)
    }

    /// Uniform integer in `[low, high)` (`rand_int`).
    ///
    /// ```
    /// use rules::skope::numpy_rng::RandR;
    /// // From state 1 the first raw draw is 270369 (see `RandR`): 5 + 270369 % 10 = 14.
    /// assert_eq!(RandR::new(1).rand_int(5, 15), 14);
    /// ```
    pub fn rand_int(&mut self, low: usize, high: usize) -> usize {
        low + (self.next() as usize) % (high - low)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Reference: numpy 1.25.1, `np.random.RandomState(12).randint(np.iinfo(np.int32).max, size=3)`
    /// printed `[662124363 1916507803 1031005574]`.
    #[test]
    fn randint_matches_numpy() {
        let mut r = NumpyRandomState::new(12);
        let v: Vec<u32> = (0..3).map(|_| r.randint(0, MAX_INT)).collect();
        assert_eq!(v, [662124363, 1916507803, 1031005574]);
    }

    /// Reference: scikit-learn 1.3.0 `sample_without_replacement(n, k, random_state=RandomState(3))`
    /// printed `[3 1 0]` for (4, 3) and `[5 4]` for (10, 2); (4, 4) gives the identity.
    #[test]
    fn sampling_matches_sklearn() {
        assert_eq!(
            sample_without_replacement(&mut NumpyRandomState::new(3), 4, 3),
            [3, 1, 0]
        );
        assert_eq!(
            sample_without_replacement(&mut NumpyRandomState::new(3), 10, 2),
            [5, 4]
        );
        assert_eq!(
            sample_without_replacement(&mut NumpyRandomState::new(3), 4, 4),
            [0, 1, 2, 3]
        );
        assert_eq!(
            sample_without_replacement(&mut NumpyRandomState::new(3), 100, 1),
            [24]
        );
        assert_eq!(
            sample_without_replacement(&mut NumpyRandomState::new(3), 1000, 5),
            [874, 664, 249, 643, 952]
        );
    }
}
