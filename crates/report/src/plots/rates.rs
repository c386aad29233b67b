//! Event rates (collision, deadlock) against the behaviour parameters σ, η, τ, in equal-width bins.

use super::style::{PALETTE, text, tick_decimals};
use crate::error::Error;
use crate::figure::{Figure, OrMsg, Plot, render};
use plotters::coord::Shift;
use plotters::prelude::*;

/// One outcome per run, e.g. ("collision", runs with ≥ 1 collision).
///
/// ```
/// use report::plots::Outcome;
///
/// let o = Outcome { name: "collision", happened: &[true, false, false] };
/// assert_eq!(o.happened.iter().filter(|h| **h).count(), 1);
/// ```
pub struct Outcome<'a> {
    /// Legend name.
    pub name: &'a str,
    /// Per run, whether the outcome happened (same order as the parameter columns).
    pub happened: &'a [bool],
}

struct Binned {
    name: String,
    lo: f64,
    hi: f64,
    /// Per outcome, per bin: (bin centre, rate, runs in bin).
    rates: Vec<Vec<(f64, f64, usize)>>,
}

struct RatesPlot<'a> {
    title: &'a str,
    outcomes: Vec<String>,
    panels: Vec<Binned>,
}

/// Fraction of runs in each of `bins` equal-width bins of each parameter in which each outcome
/// happened. Bins with no run are skipped.
///
/// ```
/// use report::plots::{Outcome, rates_vs_params};
///
/// let sigma = [0.0, 0.1, 0.2, 0.3];
/// let tau = [1.0, 2.0, 3.0, 4.0];
/// let outcomes = [Outcome { name: "collision", happened: &[false, false, true, true] }];
/// let params = [("σ", &sigma[..]), ("τ (s)", &tau[..])];
/// let fig = rates_vs_params("rates", "Rates", "Two bins.", &params, &outcomes, 2).unwrap();
/// // 420 px per parameter panel plus 40.
/// assert_eq!((fig.width, fig.height), (2 * 420 + 40, 480));
/// assert!(fig.png.starts_with(b"\x89PNG") && fig.svg.contains("<svg"));
/// // Zero bins is an error.
/// assert!(rates_vs_params("rates", "Rates", "", &params, &outcomes, 0).is_err());
/// ```
pub fn rates_vs_params(
    id: &str,
    title: &str,
    caption: &str,
    params: &[(&str, &[f64])],
    outcomes: &[Outcome],
    bins: usize,
) -> Result<Figure, Error> {
    let what = format!("rates plot {id}");
    let n = outcomes.first().map(|o| o.happened.len()).unwrap_or(0);
    if params.is_empty() || outcomes.is_empty() || n == 0 || bins == 0 {
        return Err(Error::data(
            what,
            "needs parameters, outcomes, runs and bins",
        ));
    }
    if params.iter().any(|(_, v)| v.len() != n) || outcomes.iter().any(|o| o.happened.len() != n) {
        return Err(Error::data(
            what,
            "parameter and outcome columns differ in length",
        ));
    }
    let mut panels = Vec::new();
    for (name, values) in params {
        let (lo, hi) = finite_range(values).ok_or_else(|| {
            Error::data(
                what.clone(),
                format!("parameter {name} has no finite value"),
            )
        })?;
        let rates = outcomes
            .iter()
            .map(|o| {
                binned_rates(values, o.happened, bins)
                    .into_iter()
                    .map(|b| (b.centre, b.rate, b.runs))
                    .collect()
            })
            .collect();
        panels.push(Binned {
            name: name.to_string(),
            lo,
            hi: if hi > lo { hi } else { lo + 1.0 },
            rates,
        });
    }
    let plot = RatesPlot {
        title,
        outcomes: outcomes.iter().map(|o| o.name.to_string()).collect(),
        panels,
    };
    let w = 420 * params.len() as u32 + 40;
    render(id, title, caption, (w, 480), &plot)
}

fn finite_range(values: &[f64]) -> Option<(f64, f64)> {
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for v in values.iter().filter(|v| v.is_finite()) {
        lo = lo.min(*v);
        hi = hi.max(*v);
    }
    (lo <= hi).then_some((lo, hi))
}

/// One bin of [`binned_rates`].
///
/// ```
/// use report::plots::{BinRate, binned_rates};
///
/// // One bin holding all three runs, one of which had the outcome.
/// let bins = binned_rates(&[1.0, 2.0, 3.0], &[true, false, false], 1);
/// assert_eq!(bins, vec![BinRate { centre: 2.0, rate: 1.0 / 3.0, runs: 3 }]);
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct BinRate {
    /// Bin centre, in the parameter's unit.
    pub centre: f64,
    /// Fraction of the bin's runs in which the outcome happened.
    pub rate: f64,
    /// Runs in the bin.
    pub runs: usize,
}

/// Splits [min, max] of the finite `values` into `bins` equal-width bins (the maximum falls in the
/// last bin) and returns, for each non-empty bin, the fraction of its runs with `happened`.
///
/// ```
/// use report::plots::binned_rates;
///
/// // Values 0..=9 in 2 bins of width 4.5; the outcome happened in runs 0, 1 and 9.
/// let values: Vec<f64> = (0..10).map(f64::from).collect();
/// let happened: Vec<bool> = (0..10).map(|i| i <= 1 || i == 9).collect();
/// let bins = binned_rates(&values, &happened, 2);
/// assert_eq!((bins[0].centre, bins[0].rate, bins[0].runs), (2.25, 0.4, 5));
/// assert_eq!((bins[1].centre, bins[1].rate, bins[1].runs), (6.75, 0.2, 5));
/// ```
pub fn binned_rates(values: &[f64], happened: &[bool], bins: usize) -> Vec<BinRate> {
    let Some((lo, hi)) = finite_range(values) else {
        return Vec::new();
    };
    if bins == 0 {
        return Vec::new();
    }
    let width = if hi > lo {
        (hi - lo) / bins as f64
    } else {
        1.0
    };
    let mut count = vec![0usize; bins];
    let mut hit = vec![0usize; bins];
    for (v, h) in values.iter().zip(happened) {
        if v.is_finite() {
            let b = (((v - lo) / width) as usize).min(bins - 1);
            count[b] += 1;
            hit[b] += usize::from(*h);
        }
    }
    (0..bins)
        .filter(|&b| count[b] > 0)
        .map(|b| BinRate {
            centre: lo + (b as f64 + 0.5) * width,
            rate: hit[b] as f64 / count[b] as f64,
            runs: count[b],
        })
        .collect()
}

impl Plot for RatesPlot<'_> {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<(), String> {
        let (top, body) = root.split_vertically(44);
        top.draw(&Text::new(self.title.to_string(), (20, 10), text(21.0)))
            .msg()?;
        let areas = body.split_evenly((1, self.panels.len()));
        for (p, area) in self.panels.iter().zip(areas.iter()) {
            let dec = tick_decimals(p.hi - p.lo);
            let mut chart = ChartBuilder::on(area)
                .margin(12)
                .x_label_area_size(48)
                .y_label_area_size(58)
                .build_cartesian_2d(p.lo..p.hi, 0.0..1.0)
                .msg()?;
            chart
                .configure_mesh()
                .light_line_style(RGBColor(242, 242, 242))
                .x_labels(6)
                .label_style(text(14.0))
                .axis_desc_style(text(15.0))
                .x_desc(p.name.as_str())
                .y_desc("fraction of runs")
                .x_label_formatter(&|v| format!("{v:.dec$}"))
                .y_label_formatter(&|v| format!("{v:.1}"))
                .draw()
                .msg()?;
            for (k, (name, rates)) in self.outcomes.iter().zip(&p.rates).enumerate() {
                let color = PALETTE[k % PALETTE.len()];
                chart
                    .draw_series(LineSeries::new(
                        rates.iter().map(|(x, r, _)| (*x, *r)),
                        color.stroke_width(2),
                    ))
                    .msg()?
                    .label(name.clone())
                    .legend(move |(x, y)| {
                        PathElement::new(vec![(x, y), (x + 20, y)], color.stroke_width(3))
                    });
                chart
                    .draw_series(
                        rates
                            .iter()
                            .map(|(x, r, _)| Circle::new((*x, *r), 4, color.filled())),
                    )
                    .msg()?;
            }
            chart
                .configure_series_labels()
                .background_style(WHITE.mix(0.85))
                .border_style(BLACK)
                .label_font(text(13.0))
                .position(SeriesLabelPosition::UpperRight)
                .draw()
                .msg()?;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    // By hand: values 0..=9 in 2 bins of width 4.5 → [0, 4.5) holds 0-4, [4.5, 9] holds 5-9;
    // happened on 0, 1 and 9 → rates 2/5 and 1/5, centres 2.25 and 6.75.
    #[test]
    fn two_bins_by_hand() {
        let values: Vec<f64> = (0..10).map(f64::from).collect();
        let happened: Vec<bool> = (0..10).map(|i| i == 0 || i == 1 || i == 9).collect();
        let b = binned_rates(&values, &happened, 2);
        assert_eq!(
            b,
            vec![
                BinRate {
                    centre: 2.25,
                    rate: 0.4,
                    runs: 5
                },
                BinRate {
                    centre: 6.75,
                    rate: 0.2,
                    runs: 5
                },
            ]
        );
    }
}
