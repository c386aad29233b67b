//! The reproduction's Anchors stage: border anchors of the PS and CP regions, their unions, and the
//! paper's compliant rule.

use super::missing::classify;
use super::{Fitted, Prepared};
use crate::results::{self as res, Counts, Features, Method, Missing, Stage, Target};
use vocab::Compat;

/// Anchors of one region: the report's summary plus the distinct rules (for the compliant rule and
/// the region figure).
///
/// Built by [`anchors_experiment`], one per explained region (PS, CP); see its example.
///
/// ```no_run
/// // no_run: reads the whole published data and explains its border points.
/// use pipeline::published::{Published, Source};
/// use pipeline::reproduce::{anchors::anchors_experiment, data::load_published, regions::fit_regions};
/// use vocab::Compat;
/// let published = Published::resolve(&Source::Embedded).unwrap();
/// let prepared = load_published(&published, Compat::Paper, 10_000, false, &pipeline::Silent).unwrap();
/// let (fitted, _) = fit_regions(&prepared[0], Compat::Paper, Some(published.models())).unwrap();
/// for out in anchors_experiment(&prepared[0], &fitted, Compat::Paper).unwrap() {
///     println!("{}: {} distinct anchors", out.result.method.label(), out.rules.len());
/// }
/// ```
pub struct AnchorsOut {
    /// The report's summary.
    pub result: res::AnchorsResult,
    /// The distinct anchors.
    pub rules: Vec<rules::Rule>,
}

/// Flattens rows into one row-major buffer.
///
/// ```
/// use pipeline::reproduce::anchors::flat;
/// assert_eq!(flat(&[vec![1.0, 2.0], vec![3.0, 4.0]]), [1.0, 2.0, 3.0, 4.0]);
/// assert!(flat(&[]).is_empty());
/// ```
pub fn flat(rows: &[Vec<f64>]) -> Vec<f64> {
    rows.iter().flatten().copied().collect()
}

fn counts_of(c: &rules::Confusion) -> Counts {
    *c
}

/// Border points (inside the region, margin < 0.05 in score units), their anchors (the paper's
/// anchor-exp settings under --compat paper, else the intended beam search with threshold 0.95),
/// the distinct +1 anchors and their union, evaluated on test against the region's labels and the
/// ground truth; for the PS and CP regions. Not run by design when no border point (or no +1
/// anchor) is found or there is no training row; any other error is a failure.
///
/// ```
/// use pipeline::published::{Published, Source};
/// use pipeline::reproduce::{anchors::anchors_experiment, data::load_published, regions::fit_regions};
/// use pipeline::results::Method;
/// use vocab::Compat;
/// let published = Published::resolve(&Source::Embedded).unwrap();
/// let prepared = load_published(&published, Compat::Paper, 10_000, false, &pipeline::Silent).unwrap();
/// let (fitted, _) = fit_regions(&prepared[0], Compat::Paper, Some(published.models())).unwrap();
/// let out = anchors_experiment(&prepared[0], &fitted, Compat::Paper).unwrap();
/// assert_eq!(out[0].result.method, Method::Ps);
/// assert_eq!(out[0].result.border_points, 22); // the paper's collision PS border points
/// ```
pub fn anchors_experiment(
    p: &Prepared,
    f: &Fitted,
    compat: Compat,
) -> Result<Vec<AnchorsOut>, Missing> {
    use rules::anchors::border::border_points;
    use rules::anchors::union::{Thresholds, distinct_anchors, evaluate, union_of};
    use rules::anchors::{AnchorConfig, AnchorExplainer};
    let names = p.data.feature_names.clone();
    let nf = names.len();
    let explainer = AnchorExplainer::new(names, &flat(&p.data.train.x)).map_err(classify)?;
    let config = if compat.is_paper() {
        AnchorConfig::paper()
    } else {
        AnchorConfig::default()
    };
    let thresholds = if compat.is_paper() {
        Thresholds::TwoDecimals
    } else {
        Thresholds::Exact
    };
    let test_flat = flat(&p.data.test.x);
    let mut out = Vec::new();
    for e in &f.regions.evaluations {
        let method = e.region.method;
        if method == Method::Classic {
            continue;
        }
        let rho = e.region.rho;
        let margins: Vec<f64> = f.regions.test_scores.iter().map(|s| s - rho).collect();
        // The same classifier as `rules anchors` (exact, with the fast path; a tie is 0 under
        // the paper, -1 otherwise: the region is open).
        let clf = crate::region_classifier::RegionClassifier::new(
            &f.model,
            rho,
            compat.is_paper(),
            &p.data.train.x,
        );
        let labels: Vec<i8> = f
            .regions
            .test_scores
            .iter()
            .map(|&s| clf.label_of_score(s))
            .collect();
        let border = border_points(&margins, &labels, 0.05).map_err(classify)?;
        let points: Vec<f64> = border
            .iter()
            .flat_map(|&i| p.data.test.x[i].iter().copied())
            .collect();
        let exps = explainer
            .explain_many(&points, &clf, &config, 0)
            .map_err(classify)?;
        let explained: Vec<_> = border.iter().copied().zip(exps).collect();
        let distinct = distinct_anchors(&explained, thresholds);
        let union = union_of(&distinct);
        let decimals = if compat.is_paper() { Some(2) } else { Some(5) };
        let vs_method = evaluate(&union, &test_flat, nf, &labels).map_err(classify)?;
        let vs_truth = evaluate(&union, &test_flat, nf, &p.data.test.y).map_err(classify)?;
        let rules: Vec<rules::Rule> = distinct.iter().map(|d| d.rule.clone()).collect();
        out.push(AnchorsOut {
            result: res::AnchorsResult {
                method,
                border_points: border.len(),
                anchors: distinct
                    .iter()
                    .map(|d| (d.rule.display_with(decimals), d.count))
                    .collect(),
                union: if rules.is_empty() {
                    "(no anchor: the union never fires)".to_string()
                } else {
                    rules
                        .iter()
                        .map(|r| format!("({})", r.display_with(decimals)))
                        .collect::<Vec<_>>()
                        .join(" OR ")
                },
                vs_method: counts_of(&vs_method.confusion),
                vs_truth: counts_of(&vs_truth.confusion),
            },
            rules,
        });
    }
    Ok(out)
}

/// The paper's compliant rule per method: the lower bounds of the safe (collision) anchors and the
/// upper bounds of the efficient (deadlock) anchors, ANDed; evaluated on the compliant test part.
/// Not run (of the same kind) when the anchors it combines are missing; failed when evaluating it
/// errs.
///
/// ```
/// use pipeline::published::{Published, Source};
/// use pipeline::reproduce::anchors::{anchors_experiment, compliant_rules};
/// use pipeline::reproduce::{data::load_published, regions::fit_regions};
/// use pipeline::results::{Method, Missing, Stage};
/// use vocab::Compat;
/// let published = Published::resolve(&Source::Embedded).unwrap();
/// let prepared = load_published(&published, Compat::Paper, 10_000, false, &pipeline::Silent).unwrap();
/// let anchors: Vec<_> = prepared
///     .iter()
///     .map(|p| {
///         let (f, _) = fit_regions(p, Compat::Paper, Some(published.models()))?;
///         anchors_experiment(p, &f, Compat::Paper)
///     })
///     .collect();
/// let Stage::Done(rules) = compliant_rules(&prepared, &anchors) else { panic!() };
/// assert_eq!(rules[0].method, Method::Ps);
/// // Without the anchors it needs, it is not run, of their kind.
/// let none: Vec<Result<_, Missing>> = prepared.iter().map(|_| Err(Missing::NotRun("x".into()))).collect();
/// assert_eq!(compliant_rules(&prepared, &none), Stage::NotRun("anchors missing: x".into()));
/// ```
pub fn compliant_rules(
    prepared: &[Prepared],
    anchors: &[Result<Vec<AnchorsOut>, Missing>],
) -> Stage<Vec<res::CompliantRule>> {
    let find = |t: Target| {
        prepared
            .iter()
            .position(|p| p.spec.target == t && p.spec.features == Features::Topological)
    };
    let (Some(is), Some(ie), Some(ic)) = (
        find(Target::Safe),
        find(Target::Efficient),
        find(Target::Compliant),
    ) else {
        return Stage::NotRun(
            "needs the safe, efficient and compliant topological experiments".into(),
        );
    };
    let (safe, eff) = match (&anchors[is], &anchors[ie]) {
        (Ok(a), Ok(b)) => (a, b),
        (Err(e), _) | (_, Err(e)) => return e.after("anchors missing: ").into_stage(),
    };
    let comp = &prepared[ic].data.test;
    let nf = prepared[ic].data.feature_names.len();
    let test_flat = flat(&comp.x);
    let mut out = Vec::new();
    for method in [Method::Ps, Method::Cp] {
        let (Some(a), Some(b)) = (
            safe.iter().find(|a| a.result.method == method),
            eff.iter().find(|a| a.result.method == method),
        ) else {
            continue;
        };
        let rule = rules::anchors::union::compliant_rule(&a.rules, &b.rules);
        let set = rules::RuleSet::new(vec![rule.clone()]);
        match rules::anchors::union::evaluate(&set, &test_flat, nf, &comp.y) {
            Ok(m) => out.push(res::CompliantRule {
                method,
                rule: rule.display_interval(Some(2)),
                vs_truth: counts_of(&m.confusion),
            }),
            Err(e) => return Stage::Failed(format!("evaluating the compliant rule: {e}")),
        }
    }
    Stage::Done(out)
}
