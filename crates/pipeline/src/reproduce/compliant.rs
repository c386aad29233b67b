//! The reproduction's compliant analysis (default mode): regions for "no collision and no deadlock"
//! with a stated guarantee, a box rule on the entropy statistics, and that box calibrated by PS
//! and CP. Everything is fitted on the deadlock configuration's runs alone (train part), calibrated
//! on their calibration part and measured on their test part; positive = +1 = compliant.
//!
//! Constructions measured (the first is kept): the intersection of a safe and an efficient region,
//! each calibrated at ε/2, so P(not compliant, x in S) <= P(collision, x in S_safe) +
//! P(deadlock, x in S_eff) <= ε (PS: with confidence 1 - 2δ; CP: on average over calibration
//! sets); one SVM on the compliant label with balanced class costs at ε; one with the paper's costs.

use super::Prepared;
use super::missing::classify;
use super::specs::{DELTA, EPSILON, PAPER_COMPLIANT_BOX};
use crate::regions::region_config;
use crate::results::{
    BoxRule, CalibratedBox, CompliantAnalysis, CompliantRegion, CompliantRule, Construction,
    Counts, Method, Missing, Stage,
};
use safety::boxes::{GrownBox, column_std, fit_box};
use safety::{
    Confusion, LabelMapping, Outcome, RegionsResult, SolverOptions, SplitData, SvmParams,
    calibrate_and_evaluate, fit_svm,
};

/// Quantile steps of the box search: cuts at the 2.5 % percentiles of the training columns.
pub const BOX_GRID: usize = 40;

/// The features the box is drawn on: the paper's rule bounds these two (found under either the
/// paper's column names, `meanEntropy`, or toposafe's, `mean_entropy`).
pub const BOX_FEATURES: [vocab::Feature; 2] =
    [vocab::Feature::MeanEntropy, vocab::Feature::MedianEntropy];

/// Runs the compliant analysis on the compliant experiment's data (its dataset must carry both
/// counts). Not run by design when a part lacks a class or the calibration set is too small.
///
/// ```no_run
/// // no_run: fits three SVMs on the published deadlock runs.
/// use pipeline::published::{Published, Source};
/// use pipeline::reproduce::{compliant::compliant_analysis, data::load_published};
/// let published = Published::resolve(&Source::Embedded).unwrap();
/// let prepared = load_published(&published, vocab::Compat::Correct, 10_000, false, &pipeline::Silent).unwrap();
/// let a = compliant_analysis(&prepared[3]);
/// let b = a.box_rule.as_done().unwrap();
/// assert!(b.counts.tp > 0); // non-empty on test
/// ```
pub fn compliant_analysis(p: &Prepared) -> CompliantAnalysis {
    let data = &p.data;
    let fitted = box_rule(data);
    let calibrated = fitted
        .clone()
        .and_then(|(bx, rule)| calibrated(data, bx, &rule.features));
    CompliantAnalysis {
        epsilon: EPSILON,
        delta: DELTA,
        distribution: format!(
            "the runs of {} ({} train, {} calibration, {} test); a region or rule fitted on other runs (e.g. the collision configuration's) has no guarantee here",
            p.source,
            data.train.len(),
            data.calib.len(),
            data.test.len()
        ),
        regions: Stage::from_result(regions(p)),
        box_rule: Stage::from_result(fitted.map(|(_, b)| b)),
        paper_rule: paper_rule(data),
        calibrated: Stage::from_result(calibrated),
    }
}

fn fit(data: &SplitData, params: &SvmParams) -> Result<safety::KernelModel, Missing> {
    data.require_both_classes(safety::Part::Train)
        .map_err(classify)?;
    fit_svm(
        &data.train.x,
        &data.train.y,
        &data.feature_names,
        params,
        &SolverOptions::default(),
    )
    .map_err(classify)
}

fn regions(p: &Prepared) -> Result<Vec<CompliantRegion>, Missing> {
    let data = &p.data;
    let relabel = |label| {
        data.relabel(&p.dataset, label, LabelMapping::Correct)
            .map_err(classify)
    };
    let (safe, efficient) = (relabel(Outcome::Safe)?, relabel(Outcome::Efficient)?);
    let half = region_config(vocab::Compat::Correct, EPSILON / 2.0, DELTA);
    let full = region_config(vocab::Compat::Correct, EPSILON, DELTA);
    let calibrate = |d: &SplitData, params: &SvmParams, config| -> Result<RegionsResult, Missing> {
        let m = fit(d, params)?;
        calibrate_and_evaluate(&m, d, config).map_err(classify)
    };
    let paper = SvmParams::PAPER;
    let (rs, re) = (
        calibrate(&safe, &paper, &half)?,
        calibrate(&efficient, &paper, &half)?,
    );
    let share = data.train.n_positive() as f64 / data.train.len() as f64;
    let balanced = SvmParams::Adjustable {
        sigma: 0.5,
        eta: 0.3,
        tau: share,
    };
    let paper_cost = calibrate(data, &paper, &full)?;
    let balanced_cost = calibrate(data, &balanced, &full)?;
    let mut out = Vec::new();
    for method in [Method::Ps, Method::Cp] {
        let inside: Vec<bool> = rs
            .evaluation(method)
            .in_region
            .iter()
            .zip(&re.evaluation(method).in_region)
            .map(|(a, b)| *a && *b)
            .collect();
        out.push(CompliantRegion {
            construction: Construction::Intersection,
            method,
            counts: Confusion::from_predictions(&data.test.y, &inside),
            kept: true,
        });
        out.push(CompliantRegion {
            construction: Construction::BalancedSvm,
            method,
            counts: balanced_cost.evaluation(method).confusion,
            kept: false,
        });
        out.push(CompliantRegion {
            construction: Construction::PaperCostSvm,
            method,
            counts: paper_cost.evaluation(method).confusion,
            kept: false,
        });
    }
    Ok(out)
}

fn box_features(data: &SplitData) -> Result<[usize; 2], Missing> {
    let find = |f: vocab::Feature| {
        data.feature_names
            .iter()
            .position(|n| vocab::Feature::from_column(n) == Some(f))
            .ok_or_else(|| {
                Missing::NotRun(format!(
                    "the box rule bounds {} and {}; these data have {}",
                    BOX_FEATURES[0].toposafe_name(),
                    BOX_FEATURES[1].toposafe_name(),
                    data.feature_names.join(", ")
                ))
            })
    };
    Ok([find(BOX_FEATURES[0])?, find(BOX_FEATURES[1])?])
}

/// The data's own names of the box features (at `idx`).
fn box_names(data: &SplitData, idx: [usize; 2]) -> Vec<String> {
    idx.iter().map(|&j| data.feature_names[j].clone()).collect()
}

fn counts_in(x: &[Vec<f64>], y: &[i8], inside: impl Fn(&[f64]) -> bool) -> Counts {
    let flags: Vec<bool> = x.iter().map(|r| inside(r)).collect();
    Confusion::from_predictions(y, &flags)
}

fn box_rule(data: &SplitData) -> Result<(safety::boxes::FeatureBox, BoxRule), Missing> {
    let [a, b] = box_features(data)?;
    let fit = fit_box(&data.train.x, &data.train.y, &[(a, b)], EPSILON, BOX_GRID)
        .map_err(classify)?
        .ok_or_else(|| {
            Missing::NotRun(format!(
                "no box on {} and {} holds a compliant training run with at most ε = {EPSILON} of the {} training runs bad inside",
                data.feature_names[a],
                data.feature_names[b],
                data.train.len()
            ))
        })?;
    let bx = fit.boxed;
    let rule = BoxRule {
        features: box_names(data, [a, b]),
        lo: bx.lo.clone(),
        hi: bx.hi.clone(),
        closed: false,
        counts: counts_in(&data.test.x, &data.test.y, |r| bx.contains(r)),
    };
    Ok((bx, rule))
}

fn paper_rule(data: &SplitData) -> Option<BoxRule> {
    let [a, b] = box_features(data).ok()?;
    let (lo, hi) = PAPER_COMPLIANT_BOX;
    let inside = |r: &[f64]| (lo[0]..=hi[0]).contains(&r[a]) && (lo[1]..=hi[1]).contains(&r[b]);
    Some(BoxRule {
        features: box_names(data, [a, b]),
        lo: lo.to_vec(),
        hi: hi.to_vec(),
        closed: true,
        counts: counts_in(&data.test.x, &data.test.y, inside),
    })
}

/// The PS / CP calibrated versions of the fitted box `bx` (on the features `names`).
fn calibrated(
    data: &SplitData,
    bx: safety::boxes::FeatureBox,
    names: &[String],
) -> Result<Vec<CalibratedBox>, Missing> {
    let unit: Vec<f64> = bx
        .features
        .iter()
        .map(|&j| column_std(&data.train.x, j))
        .collect();
    let family = GrownBox::new(bx, unit.clone()).map_err(classify)?;
    let config = region_config(vocab::Compat::Correct, EPSILON, DELTA);
    let r = calibrate_and_evaluate(&family, data, &config).map_err(classify)?;
    let n = data.test.len() as f64;
    let bound = EPSILON + 2.33 * (EPSILON * (1.0 - EPSILON) / n).sqrt();
    Ok([Method::Ps, Method::Cp]
        .into_iter()
        .map(|method| {
            let e = r.evaluation(method);
            let b = family.bounds_at(e.region.rho);
            CalibratedBox {
                method,
                t: -e.region.rho,
                unit: unit.clone(),
                rule: BoxRule {
                    features: names.to_vec(),
                    lo: b.lo,
                    hi: b.hi,
                    closed: false,
                    counts: e.confusion,
                },
                bound,
            }
        })
        .collect())
}

/// The report's compliant rules in default mode: the calibrated boxes (PS, CP), with their test
/// counts, or why not.
///
/// ```
/// use pipeline::results::{CompliantAnalysis, Stage};
/// use pipeline::reproduce::compliant::rules_of;
/// let a = CompliantAnalysis {
///     epsilon: 0.1,
///     delta: 1e-6,
///     distribution: String::new(),
///     regions: Stage::NotRun("x".into()),
///     box_rule: Stage::NotRun("x".into()),
///     paper_rule: None,
///     calibrated: Stage::NotRun("no box".into()),
/// };
/// assert_eq!(rules_of(&a), Stage::NotRun("no box".into()));
/// ```
pub fn rules_of(a: &CompliantAnalysis) -> Stage<Vec<CompliantRule>> {
    match &a.calibrated {
        Stage::Done(list) => Stage::Done(
            list.iter()
                .map(|c| CompliantRule {
                    method: c.method,
                    rule: c.rule.display(),
                    vs_truth: c.rule.counts,
                })
                .collect(),
        ),
        Stage::NotRun(r) => Stage::NotRun(r.clone()),
        Stage::Failed(r) => Stage::Failed(r.clone()),
    }
}
