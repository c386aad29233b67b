//! Vietoris-Rips persistence of 2-D point clouds. H0 only for now; H1 would add a function here
//! returning a [`Barcode`] with `dimension: 1`.

use crate::barcode::{Bar, Barcode};
use crate::mst::{PrimScratch, prim_lengths_and_diameter};
use crate::scale::rescale_for;

/// H0 barcode of the Vietoris-Rips filtration of `points` (filtration value of an edge = its
/// Euclidean length). The finite bars are `[0, l]` for the n-1 Euclidean MST edge lengths `l`,
/// zero lengths (duplicate points) dropped, sorted by increasing `l`; one infinite bar `[0, inf)`
/// for n >= 1; an empty barcode for no points. Equals gudhi 3.11's `RipsComplex` +
/// `persistence()` + `persistence_intervals_in_dimension(0)`, bit for bit. Deaths and the
/// diameter are in the unit of the coordinates. A cloud whose squared distances would overflow or
/// underflow f64 (coordinate differences beyond about 1e154 or nonzero ones below about 1e-154) is
/// computed rescaled by a power of two and its values scaled back (see `docs/topology.md`); a
/// value beyond f64::MAX is then infinite (a diameter of points at -1e308 and 1e308).
///
/// ```
/// use topo::{Bar, h0_barcode};
///
/// // Distances 3, 4 and 5: the MST keeps 3 and 4, the diameter is 5.
/// let bc = h0_barcode(&[[0.0, 0.0], [3.0, 4.0], [3.0, 0.0]]);
/// assert_eq!(bc.dimension, 0);
/// assert_eq!(bc.finite, [Bar { birth: 0.0, death: 3.0 }, Bar { birth: 0.0, death: 4.0 }]);
/// assert_eq!(bc.infinite, [Bar { birth: 0.0, death: f64::INFINITY }]);
/// assert_eq!(bc.diameter, 5.0);
///
/// // A duplicate point adds a zero-length bar, which is not kept; no point, no bar.
/// assert_eq!(h0_barcode(&[[1.0, 1.0], [1.0, 1.0]]).finite, []);
/// assert!(h0_barcode(&[]).is_empty());
/// ```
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
    let rescale = rescale_for(points, scratch.best);
    let diameter = match rescale {
        None => prim_lengths_and_diameter(points, scratch, &mut lengths),
        Some(rescale) => {
            // Computed on the rescaled cloud, reported in the unit of `points`.
            let mut scaled = vec![[0.0f64; 2]; n];
            rescale.apply(points, &mut scaled);
            let diameter = prim_lengths_and_diameter(&scaled, scratch, &mut lengths);
            for l in lengths.iter_mut() {
                *l = rescale.unscale(*l);
            }
            rescale.unscale(diameter)
        }
    };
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
