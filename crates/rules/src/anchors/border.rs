//! The paper's choice of points to explain: inside the region, close to its border.

use super::error::AnchorError;

/// Indices of the points labelled +1 by the region whose margin lies strictly between 0 and `d`.
///
/// `margins[i]` = score(x_i) − ρ_ε in the region's score units (> 0 inside the region; the paper's
/// `decision_function` is its negative), `labels[i]` the region's label (+1 = inside). This is the
/// paper's selection `(dec < 0) & (|dec| < d) & (y_region == +1)`. Errors when none qualifies.
///
/// ```
/// use rules::anchors::AnchorError;
/// use rules::anchors::border::border_points;
/// // Margins (score - rho_eps) and region labels: point 1 is too far inside, point 2 outside,
/// // point 3's label is -1; points 0 and 4 lie within 0.05 inside the border.
/// let margins = [0.01, 0.06, -0.01, 0.04, 0.049];
/// let labels = [1, 1, -1, -1, 1];
/// assert_eq!(border_points(&margins, &labels, 0.05).unwrap(), [0, 4]);
/// assert!(matches!(
///     border_points(&margins, &labels, 0.001),
///     Err(AnchorError::NoBorderPoints { n_positive: 3, n: 5, .. })
/// ));
/// ```
pub fn border_points(margins: &[f64], labels: &[i8], d: f64) -> Result<Vec<usize>, AnchorError> {
    if labels.len() != margins.len() {
        return Err(AnchorError::LabelCount {
            what: "region labels",
            got: labels.len(),
            expected: margins.len(),
        });
    }
    if !(d > 0.0 && d.is_finite()) {
        return Err(AnchorError::BadConfig {
            name: "border",
            value: d,
            expected: "a positive finite margin",
        });
    }
    let picked: Vec<usize> = (0..margins.len())
        .filter(|&i| labels[i] == 1 && margins[i] > 0.0 && margins[i] < d)
        .collect();
    if picked.is_empty() {
        return Err(AnchorError::NoBorderPoints {
            d,
            n_positive: labels.iter().filter(|&&l| l == 1).count(),
            n: labels.len(),
        });
    }
    Ok(picked)
}

#[cfg(test)]
mod tests {
    use super::*;

    // Hand case: margins 0.01 (+1), 0.06 (+1, too far), −0.01 (outside), 0.04 (label −1: the
    // stored label disagrees, skipped as in the paper), 0.049 (+1).
    #[test]
    fn selects_the_band_inside() {
        let m = [0.01, 0.06, -0.01, 0.04, 0.049];
        let l = [1, 1, -1, -1, 1];
        assert_eq!(border_points(&m, &l, 0.05).unwrap(), vec![0, 4]);
        assert!(matches!(
            border_points(&m, &l, 0.001),
            Err(AnchorError::NoBorderPoints {
                n_positive: 3,
                n: 5,
                ..
            })
        ));
    }
}
