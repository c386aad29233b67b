//! Persistence barcodes: the bars of one homology dimension, and what to do with the bars that
//! never die.
//!
//! Filtration values (births, deaths, the diameter) are in the point cloud's length unit (metres
//! for robot positions).

/// What to do with an infinite bar (an essential class, `death == f64::INFINITY`) when bar
/// lengths are needed: a persistent entropy over an infinite length is undefined.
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
    pub fn length(&self) -> f64 {
        self.death - self.birth
    }

    /// Whether the class never dies (`death == f64::INFINITY`; a NaN death is not infinite).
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
    pub fn bars(&self) -> impl Iterator<Item = Bar> + '_ {
        self.finite.iter().chain(self.infinite.iter()).copied()
    }

    /// Number of bars, finite and infinite.
    pub fn len(&self) -> usize {
        self.finite.len() + self.infinite.len()
    }

    /// Whether there is no bar at all (only for an empty point cloud in H0).
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Bar lengths in gudhi's order, infinite bars capped at the diameter (their length is then
    /// `diameter - birth`) or dropped. May contain zeros only from capping a zero diameter.
    pub fn lengths(&self, infinite: InfiniteBar) -> Vec<f64> {
        let mut out: Vec<f64> = self.finite.iter().map(Bar::length).collect();
        if infinite == InfiniteBar::Cap {
            out.extend(self.infinite.iter().map(|b| self.diameter - b.birth));
        }
        out
    }
}
