//! Vietoris-Rips persistence of 2-D point clouds. H0 only for now; H1 would add a function here
//! returning a [`Barcode`] with `dimension: 1`.

use crate::barcode::{Bar, Barcode};
use crate::mst::{PrimScratch, prim_lengths_and_diameter};

/// H0 barcode of the Vietoris-Rips filtration of `points` (filtration value of an edge = its
/// Euclidean length). The finite bars are `[0, l]` for the n-1 Euclidean MST edge lengths `l`,
/// zero lengths (duplicate points) dropped, sorted by increasing `l`; one infinite bar `[0, inf)`
/// for n >= 1; an empty barcode for no points. Equals gudhi 3.11's `RipsComplex` +
/// `persistence()` + `persistence_intervals_in_dimension(0)`, bit for bit.
pub fn h0_barcode(points: &[[f64; 2]]) -> Barcode {
    let n = points.len();
    let mut xs = vec![0.0f64; n];
    let mut ys = vec![0.0f64; n];
    let mut best = vec![0.0f64; n];
    let mut far = vec![0.0f64; n];
    let mut lengths = vec![0.0f64; n.saturating_sub(1)];
    let scratch = PrimScratch {
        xs: &mut xs,
        ys: &mut ys,
        best: &mut best,
        far: &mut far,
    };
    let diameter = prim_lengths_and_diameter(points, scratch, &mut lengths);
    lengths.retain(|&l| l > 0.0);
    lengths.sort_unstable_by(f64::total_cmp);
    let finite = lengths
        .into_iter()
        .map(|death| Bar { birth: 0.0, death })
        .collect();
    let infinite = if n == 0 {
        Vec::new()
    } else {
        vec![Bar {
            birth: 0.0,
            death: f64::INFINITY,
        }]
    };
    Barcode {
        dimension: 0,
        finite,
        infinite,
        diameter,
    }
}
