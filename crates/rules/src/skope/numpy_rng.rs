//! The subset of numpy's legacy `RandomState` (MT19937) and scikit-learn's sampling helpers that
//! bagging and the tree splitter consume, reproduced draw for draw so that an integer seed gives
//! the same row subsets and tie-breaks as scikit-learn 1.3 (verified against it in tests/skope_cart.rs).

use rand_mt::Mt;

/// `numpy.random.RandomState(seed)` (legacy seeding, `init_genrand`).
pub struct NumpyRandomState {
    mt: Mt,
}

/// Largest value of a signed 32-bit integer (`np.iinfo(np.int32).max`, sklearn's `MAX_INT`).
pub const MAX_INT: u32 = i32::MAX as u32;

impl NumpyRandomState {
    /// `RandomState(seed)`.
    pub fn new(seed: u32) -> Self {
        NumpyRandomState { mt: Mt::new(seed) }
    }

    /// The next raw 32-bit MT19937 output.
    pub fn next_u32(&mut self) -> u32 {
        self.mt.next_u32()
    }

    /// Uniform integer in `[0, max]` by masked rejection (numpy `random_interval`, and
    /// `randint(low, high)` with `max = high - low - 1` for ranges below 2^32).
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
    pub fn randint(&mut self, low: u32, high: u32) -> u32 {
        low + self.interval(high - low - 1)
    }

    /// `permutation(n)`: Fisher–Yates from the end with `random_interval(i)`.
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
pub struct RandR {
    state: u32,
}

/// `RAND_R_MAX` of scikit-learn's tree utilities.
pub const RAND_R_MAX: u32 = 0x7FFF_FFFF;

impl RandR {
    /// The generator with the given raw state (0 is replaced by 1 on the first draw, as in
    /// scikit-learn).
    pub fn new(state: u32) -> Self {
        RandR { state }
    }

    /// The splitter of a tree with `random_state = seed`: `RandomState(seed).randint(0, RAND_R_MAX)`.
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
