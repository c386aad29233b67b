//! An order-statistic multiset of f64 values: insert, remove and the k-th smallest in O(log n)
//! expected time, so that the median and quantiles of a growing series or of a sliding window
//! are kept exactly (numpy's linear interpolation on the same order statistics) without
//! re-sorting. The online safety monitor keeps its running and windowed median / IQR with it.
//!
//! A treap in an arena: nodes ordered by (value in IEEE total order, insertion number), heap-
//! ordered by a priority drawn from a fixed xorshift sequence (the structure, and so the run
//! time, is the same on every run; the answers never depend on it).

use vocab::numpy;

const NIL: u32 = u32::MAX;

#[derive(Debug, Clone)]
struct Node {
    key: (u64, u64),
    value: f64,
    priority: u64,
    size: u32,
    left: u32,
    right: u32,
}

/// The multiset. Values must not be NaN (the order would be meaningless); ±inf are allowed.
///
/// ```
/// use topo::order::OrderStats;
/// let mut s = OrderStats::new();
/// for v in [3.0, 1.0, 4.0, 1.0, 5.0] {
///     s.insert(v);
/// }
/// assert_eq!((s.len(), s.kth(0), s.kth(2), s.kth(4)), (5, 1.0, 3.0, 5.0));
/// assert!(s.remove(1.0));
/// // Sorted: 1 3 4 5 -> median (3 + 4) / 2; 25th percentile: index 0.75 -> 1 + 0.75 (3 - 1).
/// assert_eq!((s.median(), s.quantile(0.25)), (3.5, 2.5));
/// ```
#[derive(Debug, Clone)]
pub struct OrderStats {
    nodes: Vec<Node>,
    free: Vec<u32>,
    root: u32,
    seq: u64,
    rng: u64,
}

impl Default for OrderStats {
    fn default() -> Self {
        Self::new()
    }
}

/// The value's position in IEEE total order as an unsigned integer (what `f64::total_cmp`
/// compares).
fn total_key(v: f64) -> u64 {
    let b = v.to_bits();
    if b >> 63 == 1 { !b } else { b | (1 << 63) }
}

impl OrderStats {
    /// An empty multiset.
    pub fn new() -> Self {
        OrderStats {
            nodes: Vec::new(),
            free: Vec::new(),
            root: NIL,
            seq: 0,
            rng: 0x9E37_79B9_7F4A_7C15,
        }
    }

    /// Number of values held.
    pub fn len(&self) -> usize {
        self.size(self.root) as usize
    }

    /// True when no value is held.
    pub fn is_empty(&self) -> bool {
        self.root == NIL
    }

    fn size(&self, n: u32) -> u32 {
        if n == NIL {
            0
        } else {
            self.nodes[n as usize].size
        }
    }

    fn update(&mut self, n: u32) {
        let (l, r) = (self.nodes[n as usize].left, self.nodes[n as usize].right);
        self.nodes[n as usize].size = 1 + self.size(l) + self.size(r);
    }

    /// Splits `t` into (keys < key, keys >= key).
    fn split(&mut self, t: u32, key: (u64, u64)) -> (u32, u32) {
        if t == NIL {
            return (NIL, NIL);
        }
        if self.nodes[t as usize].key < key {
            let (a, b) = self.split(self.nodes[t as usize].right, key);
            self.nodes[t as usize].right = a;
            self.update(t);
            (t, b)
        } else {
            let (a, b) = self.split(self.nodes[t as usize].left, key);
            self.nodes[t as usize].left = b;
            self.update(t);
            (a, t)
        }
    }

    /// Joins `a` and `b`, every key of `a` below every key of `b`.
    fn merge(&mut self, a: u32, b: u32) -> u32 {
        if a == NIL {
            return b;
        }
        if b == NIL {
            return a;
        }
        if self.nodes[a as usize].priority > self.nodes[b as usize].priority {
            let r = self.merge(self.nodes[a as usize].right, b);
            self.nodes[a as usize].right = r;
            self.update(a);
            a
        } else {
            let l = self.merge(a, self.nodes[b as usize].left);
            self.nodes[b as usize].left = l;
            self.update(b);
            b
        }
    }

    fn next_priority(&mut self) -> u64 {
        // xorshift64*: a fixed sequence, so the tree's shape is reproducible.
        self.rng ^= self.rng >> 12;
        self.rng ^= self.rng << 25;
        self.rng ^= self.rng >> 27;
        self.rng.wrapping_mul(0x2545_F491_4F6C_DD1D)
    }

    /// Adds `value` (not NaN).
    pub fn insert(&mut self, value: f64) {
        debug_assert!(!value.is_nan(), "OrderStats holds no NaN");
        let key = (total_key(value), self.seq);
        self.seq += 1;
        let node = Node {
            key,
            value,
            priority: self.next_priority(),
            size: 1,
            left: NIL,
            right: NIL,
        };
        let id = match self.free.pop() {
            Some(id) => {
                self.nodes[id as usize] = node;
                id
            }
            None => {
                self.nodes.push(node);
                (self.nodes.len() - 1) as u32
            }
        };
        let (a, b) = self.split(self.root, key);
        let left = self.merge(a, id);
        self.root = self.merge(left, b);
    }

    /// Removes one occurrence of `value` (the same bits); false when it is not held.
    pub fn remove(&mut self, value: f64) -> bool {
        let k = total_key(value);
        let (a, rest) = self.split(self.root, (k, 0));
        let (mid, b) = self.split(rest, (k, u64::MAX));
        let found = mid != NIL;
        let mid = if found {
            // Drop the smallest node of `mid` (all hold the same value).
            let (first, others) = self.split_first(mid);
            self.free.push(first);
            others
        } else {
            mid
        };
        let left = self.merge(a, mid);
        self.root = self.merge(left, b);
        found
    }

    /// Splits off the leftmost node of `t`: (that node, the rest).
    fn split_first(&mut self, t: u32) -> (u32, u32) {
        let l = self.nodes[t as usize].left;
        if l == NIL {
            let r = self.nodes[t as usize].right;
            self.nodes[t as usize].right = NIL;
            self.update(t);
            return (t, r);
        }
        let (first, rest) = self.split_first(l);
        self.nodes[t as usize].left = rest;
        self.update(t);
        (first, t)
    }

    /// The `k`-th smallest value (0-based); panics when `k >= len()`.
    pub fn kth(&self, mut k: usize) -> f64 {
        assert!(k < self.len(), "kth({k}) of {} values", self.len());
        let mut t = self.root;
        loop {
            let n = &self.nodes[t as usize];
            let ls = self.size(n.left) as usize;
            if k < ls {
                t = n.left;
            } else if k == ls {
                return n.value;
            } else {
                k -= ls + 1;
                t = n.right;
            }
        }
    }

    /// `np.quantile(values, q)` (linear method) of the values held, non-empty, `q` in [0, 1]:
    /// the same two order statistics and arithmetic as [`vocab::numpy::quantile_sorted`].
    pub fn quantile(&self, q: f64) -> f64 {
        let n = self.len();
        let last = n - 1;
        let virtual_index = last as f64 * q;
        if virtual_index >= last as f64 {
            return self.kth(last);
        }
        let below = virtual_index.floor();
        let prev = below as usize;
        numpy::lerp(self.kth(prev), self.kth(prev + 1), virtual_index - below)
    }

    /// `np.median` of the values held, non-empty.
    pub fn median(&self) -> f64 {
        let n = self.len();
        if n % 2 == 1 {
            self.kth(n / 2)
        } else {
            numpy::median_sorted(&[self.kth(n / 2 - 1), self.kth(n / 2)])
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A deterministic sequence with many ties (values on a 1e-4 grid, as the paper's rounded
    /// entropies) and sign changes.
    fn values(n: usize) -> Vec<f64> {
        let mut x = 12345u64;
        (0..n)
            .map(|_| {
                x = x
                    .wrapping_mul(6364136223846793005)
                    .wrapping_add(1442695040888963407);
                ((x >> 33) % 2001) as f64 * 1e-4 - 0.05
            })
            .collect()
    }

    // The reference is the sorted window and vocab's numpy-exact quantile (itself checked against
    // numpy in vocab's tests): the incremental answer must be the same bits.
    #[test]
    fn sliding_window_quantiles_equal_sorting() {
        let v = values(3000);
        for w in [1usize, 2, 7, 100] {
            let mut s = OrderStats::new();
            for (i, &x) in v.iter().enumerate() {
                s.insert(x);
                if i >= w {
                    assert!(s.remove(v[i - w]));
                }
                let mut sorted: Vec<f64> = v[i.saturating_sub(w - 1)..=i].to_vec();
                sorted.sort_by(f64::total_cmp);
                assert_eq!(s.len(), sorted.len());
                for q in [0.0, 0.1, 0.25, 0.5, 0.75, 0.9, 1.0] {
                    let a = s.quantile(q);
                    let b = numpy::quantile_sorted(&sorted, q);
                    assert_eq!(a.to_bits(), b.to_bits(), "w {w} i {i} q {q}");
                }
                assert_eq!(
                    s.median().to_bits(),
                    numpy::median_sorted(&sorted).to_bits()
                );
            }
        }
    }

    #[test]
    fn remove_of_a_missing_value_changes_nothing() {
        let mut s = OrderStats::new();
        s.insert(1.0);
        s.insert(-0.0);
        assert!(!s.remove(2.0));
        // -0.0 and 0.0 are different bits: only the exact value is removed.
        assert!(!s.remove(0.0));
        assert!(s.remove(-0.0));
        assert_eq!((s.len(), s.kth(0)), (1, 1.0));
        assert!(s.remove(1.0) && s.is_empty());
    }
}
