//! Marching squares: the line segments where a gridded function crosses a level.

/// Segments ((x0, y0), (x1, y1)) of the level set `f = level` of `values`, sampled at
/// `xs` × `ys` and stored row by row (`values[j * xs.len() + i]` = `f(xs[i], ys[j])`). Crossings are
/// placed by linear interpolation along cell edges; a saddle cell gives two segments.
///
/// ```
/// use report::plots::contour::level_segments;
/// // f(x, y) = x on a 2 × 2 grid: the level 0.5 is the vertical segment x = 0.5.
/// let segs = level_segments(&[0.0, 1.0], &[0.0, 1.0], &[0.0, 1.0, 0.0, 1.0], 0.5);
/// assert_eq!(segs.len(), 1);
/// let ((x0, _), (x1, _)) = segs[0];
/// assert_eq!((x0, x1), (0.5, 0.5));
/// ```
pub fn level_segments(
    xs: &[f64],
    ys: &[f64],
    values: &[f64],
    level: f64,
) -> Vec<((f64, f64), (f64, f64))> {
    let (nx, ny) = (xs.len(), ys.len());
    let mut out = Vec::new();
    if nx < 2 || ny < 2 || values.len() != nx * ny {
        return out;
    }
    let v = |i: usize, j: usize| values[j * nx + i];
    for j in 0..ny - 1 {
        for i in 0..nx - 1 {
            // Corners counter-clockwise from bottom-left; edges 0: bottom, 1: right, 2: top, 3: left.
            let corners = [
                (xs[i], ys[j], v(i, j)),
                (xs[i + 1], ys[j], v(i + 1, j)),
                (xs[i + 1], ys[j + 1], v(i + 1, j + 1)),
                (xs[i], ys[j + 1], v(i, j + 1)),
            ];
            let mut hits = Vec::with_capacity(4);
            for e in 0..4 {
                let (xa, ya, fa) = corners[e];
                let (xb, yb, fb) = corners[(e + 1) % 4];
                if !(fa.is_finite() && fb.is_finite()) {
                    continue;
                }
                if (fa > level) != (fb > level) {
                    let t = (level - fa) / (fb - fa);
                    hits.push((xa + t * (xb - xa), ya + t * (yb - ya)));
                }
            }
            match hits.len() {
                2 => out.push((hits[0], hits[1])),
                4 => {
                    out.push((hits[0], hits[1]));
                    out.push((hits[2], hits[3]));
                }
                _ => {}
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    // f(x, y) = x on a 3×2 grid; the level 0.5 is the vertical line x = 0.5 (by hand).
    #[test]
    fn vertical_line_for_f_equals_x() {
        let xs = [0.0, 1.0, 2.0];
        let ys = [0.0, 1.0];
        let values = [0.0, 1.0, 2.0, 0.0, 1.0, 2.0];
        let segs = level_segments(&xs, &ys, &values, 0.5);
        assert_eq!(segs.len(), 1);
        let ((x0, y0), (x1, y1)) = segs[0];
        assert_eq!((x0, x1), (0.5, 0.5));
        assert_eq!((y0.min(y1), y0.max(y1)), (0.0, 1.0));
    }

    #[test]
    fn no_crossing_no_segment() {
        let segs = level_segments(&[0.0, 1.0], &[0.0, 1.0], &[1.0, 1.0, 1.0, 1.0], 2.0);
        assert!(segs.is_empty());
    }
}
