//! Persistence barcodes: the bars of one homology dimension, and what to do with the bars that
//! never die.
//!
//! Filtration values (births, deaths, the diameter) are in the point cloud's length unit (metres
//! for robot positions).

/// What to do with an infinite bar (an essential class, `death == f64::INFINITY`) when bar
/// lengths are needed: a persistent entropy over an infinite length is undefined.
///
/// ```
/// use topo::{EntropyOptions, InfiniteBar, persistent_entropy};
///
/// assert_eq!(InfiniteBar::default(), InfiniteBar::Cap);
/// // Two points 5 m apart: one finite bar of 5 m and the infinite bar, capped at the 5 m
/// // diameter. Capped: lengths [5, 5], PE = ln 2 nats; dropped: [5] alone, PE = 0.
/// let points = [[0.0, 0.0], [3.0, 4.0]];
/// let cap = EntropyOptions { infinite_bar: InfiniteBar::Cap, round: None };
/// let drop = EntropyOptions { infinite_bar: InfiniteBar::Drop, round: None };
/// assert!((persistent_entropy(&points, &cap) - 2f64.ln()).abs() < 1e-15);
/// assert_eq!(persistent_entropy(&points, &drop), 0.0);
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum InfiniteBar {
    /// Cap its death at the cloud's diameter, so its length is `diameter - birth` (the paper's
    /// choice, the default).
    #[default]
    Cap,
    /// Leave it out.
    Drop,
}

/// One bar: a homology class born at filtration value `birth` and dying at `death`.
///
/// ```
/// use topo::Bar;
///
/// let bar = Bar { birth: 0.0, death: 2.5 };
/// assert_eq!(bar.length(), 2.5);
/// assert!(!bar.is_infinite());
/// assert!(Bar { birth: 0.0, death: f64::INFINITY }.is_infinite());
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Bar {
    /// Filtration value at which the class appears (0 for every H0 class of a Rips filtration).
    pub birth: f64,
    /// Filtration value at which the class merges into an older one; `f64::INFINITY` for an
    /// essential class.
    pub death: f64,
}

impl Bar {
    /// `death - birth` (infinite for an essential class).
    ///
    /// ```
    /// use topo::Bar;
    ///
    /// assert_eq!(Bar { birth: 0.5, death: 2.0 }.length(), 1.5);
    /// assert_eq!(Bar { birth: 0.0, death: f64::INFINITY }.length(), f64::INFINITY);
    /// ```
    pub fn length(&self) -> f64 {
        self.death - self.birth
    }

    /// Whether the class never dies (`death == f64::INFINITY`; a NaN death is not infinite).
    ///
    /// ```
    /// use topo::Bar;
    ///
    /// assert!(Bar { birth: 0.0, death: f64::INFINITY }.is_infinite());
    /// assert!(!Bar { birth: 0.0, death: f64::NAN }.is_infinite());
    /// assert!(!Bar { birth: 0.0, death: 1e308 }.is_infinite());
    /// ```
    pub fn is_infinite(&self) -> bool {
        self.death == f64::INFINITY
    }
}

/// The barcode of one homology dimension of a Vietoris-Rips filtration, as gudhi's
/// `persistence_intervals_in_dimension` gives it: finite bars sorted by increasing death, then the
/// infinite bars. Zero-length bars are not kept (gudhi's default `min_persistence = 0` drops them).
///
/// ```
/// use topo::{InfiniteBar, h0_barcode};
///
/// // A 3-4-5 right triangle: MST edges 3 and 4, diameter 5.
/// let bc = h0_barcode(&[[0.0, 0.0], [3.0, 0.0], [3.0, 4.0]]);
/// assert_eq!(bc.len(), 3);
/// assert_eq!(bc.lengths(InfiniteBar::Cap), [3.0, 4.0, 5.0]);
/// assert_eq!(bc.lengths(InfiniteBar::Drop), [3.0, 4.0]);
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct Barcode {
    /// Homology dimension (0 = connected components).
    pub dimension: usize,
    /// Bars with finite death, by increasing death (ties in any order: they have equal lengths).
    pub finite: Vec<Bar>,
    /// Bars that never die (`death == f64::INFINITY`).
    pub infinite: Vec<Bar>,
    /// Diameter of the point cloud (max pairwise distance, 0 for fewer than 2 points): the paper's
    /// cap for infinite bars and the end of the filtration.
    pub diameter: f64,
}

impl Barcode {
    /// All bars, finite ones first (gudhi's order).
    ///
    /// ```
    /// use topo::h0_barcode;
    ///
    /// // A 3-4-5 right triangle: bars [0, 3], [0, 4], then the infinite [0, inf).
    /// let bc = h0_barcode(&[[0.0, 0.0], [3.0, 0.0], [3.0, 4.0]]);
    /// let deaths: Vec<f64> = bc.bars().map(|b| b.death).collect();
    /// assert_eq!(deaths, [3.0, 4.0, f64::INFINITY]);
    /// assert!(bc.bars().all(|b| b.birth == 0.0));
    /// ```
    pub fn bars(&self) -> impl Iterator<Item = Bar> + '_ {
        self.finite.iter().chain(self.infinite.iter()).copied()
    }

    /// Number of bars, finite and infinite.
    ///
    /// ```
    /// use topo::h0_barcode;
    ///
    /// // n distinct points: n - 1 finite H0 bars and one infinite bar.
    /// let line: Vec<[f64; 2]> = (0..5).map(|i| [i as f64, 0.0]).collect();
    /// assert_eq!(h0_barcode(&line).len(), 5);
    /// // A duplicate point merges at filtration value 0: its zero-length bar is not kept.
    /// assert_eq!(h0_barcode(&[[0.0, 0.0], [0.0, 0.0], [1.0, 0.0]]).len(), 2);
    /// ```
    pub fn len(&self) -> usize {
        self.finite.len() + self.infinite.len()
    }

    /// Whether there is no bar at all (only for an empty point cloud in H0).
    ///
    /// ```
    /// use topo::h0_barcode;
    ///
    /// assert!(h0_barcode(&[]).is_empty());
    /// // One point still has its infinite bar.
    /// assert!(!h0_barcode(&[[2.0, 3.0]]).is_empty());
    /// ```
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Bar lengths in gudhi's order, infinite bars capped at the diameter (their length is then
    /// `diameter - birth`) or dropped. May contain zeros only from capping a zero diameter.
    ///
    /// ```
    /// use topo::{InfiniteBar, h0_barcode};
    ///
    /// // Unit square: three MST edges of 1 m, diameter sqrt(2) m caps the infinite bar.
    /// let bc = h0_barcode(&[[0.0, 0.0], [1.0, 0.0], [0.0, 1.0], [1.0, 1.0]]);
    /// assert_eq!(bc.lengths(InfiniteBar::Cap), [1.0, 1.0, 1.0, 2f64.sqrt()]);
    /// assert_eq!(bc.lengths(InfiniteBar::Drop), [1.0, 1.0, 1.0]);
    /// // One point: diameter 0, so the capped infinite bar has length 0.
    /// assert_eq!(h0_barcode(&[[5.0, 5.0]]).lengths(InfiniteBar::Cap), [0.0]);
    /// ```
    pub fn lengths(&self, infinite: InfiniteBar) -> Vec<f64> {
        let mut out: Vec<f64> = self.finite.iter().map(Bar::length).collect();
        if infinite == InfiniteBar::Cap {
            out.extend(self.infinite.iter().map(|b| self.diameter - b.birth));
        }
        out
    }
}
