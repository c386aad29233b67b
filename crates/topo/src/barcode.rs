//! Persistence barcodes: the bars of one homology dimension.

use crate::entropy::InfiniteBar;

/// One bar: a homology class born at filtration value `birth` and dying at `death`
/// (distances in the input's length unit; `death == f64::INFINITY` for an essential class).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Bar {
    pub birth: f64,
    pub death: f64,
}

impl Bar {
    /// `death - birth` (infinite for an essential class).
    pub fn length(&self) -> f64 {
        self.death - self.birth
    }

    pub fn is_infinite(&self) -> bool {
        self.death == f64::INFINITY
    }
}

/// The barcode of one homology dimension of a Vietoris-Rips filtration, as gudhi's
/// `persistence_intervals_in_dimension` gives it: finite bars sorted by increasing death, then the
/// infinite bars. Zero-length bars are not kept (gudhi's default `min_persistence = 0` drops them).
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
