//! The reproduction's Anchors stage: border anchors of the PS and CP regions, their unions, and the
//! paper's compliant rule.

use super::missing::classify;
use super::{Fitted, Prepared};
use crate::results::{self as res, Counts, Features, Method, Missing, Stage, Target};
use vocab::Compat;

/// Anchors of one region: the report's summary plus the union's rules (for the compliant rule and
/// the region figure): every distinct anchor under the paper, the valid anchors of the simplified
/// union otherwise (an invalid anchor never enters a union or a rule).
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
    /// The anchors of the union (in union order).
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
/// anchor-exp settings under --compat paper, else the beam search with threshold 0.95 on 20 quantiles per feature,
/// checked on fresh samples, see [`crate::border_anchors`]), the distinct +1 anchors and their
/// union (simplified, valid anchors only, in the default mode), evaluated on test against the
/// region's labels and the ground truth; for the PS and CP regions. Not run by design when no border point (or no +1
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
    use crate::border_anchors::{AnchorSettings, RegionBorder, explain_border, region_border};
    use rules::anchors::AnchorExplainer;
    use rules::anchors::union::evaluate;
    let names = p.data.feature_names.clone();
    let nf = names.len();
    let train_flat = flat(&p.data.train.x);
    let explainer = AnchorExplainer::new(names, &train_flat).map_err(classify)?;
    let mut settings = AnchorSettings::new(compat, None, None, None).map_err(classify)?;
    settings.for_features(nf);
    let test_flat = flat(&p.data.test.x);
    let mut out = Vec::new();
    for e in &f.regions.evaluations {
        let method = e.region.method;
        if method == Method::Classic {
            continue;
        }
        // The same classifier and border as `rules anchors`.
        let RegionBorder {
            classifier: clf,
            labels,
            border,
            ..
        } = region_border(
            &f.model,
            e.region.rho,
            compat.is_paper(),
            &p.data.train.x,
            &f.regions.test_scores,
            0.05,
        )
        .map_err(classify)?;
        let found = explain_border(
            &explainer,
            &p.data.test.x,
            &border,
            &clf,
            &settings,
            &train_flat,
            0,
        )
        .map_err(classify)?;
        let union = &found.union;
        let decimals = if compat.is_paper() { Some(2) } else { Some(5) };
        let vs_method = evaluate(&union.set, &test_flat, nf, &labels).map_err(classify)?;
        let vs_truth = evaluate(&union.set, &test_flat, nf, &p.data.test.y).map_err(classify)?;
        let kept: Vec<&rules::anchors::union::DistinctAnchor> =
            union.kept.iter().map(|&k| &union.anchors[k]).collect();
        let rules: Vec<rules::Rule> = kept.iter().map(|d| d.rule.clone()).collect();
        let validity = match &union.simplified {
            None => None,
            Some(s) => {
                let full =
                    rules::RuleSet::new(union.anchors.iter().map(|a| a.rule.clone()).collect());
                let full_truth =
                    evaluate(&full, &test_flat, nf, &p.data.test.y).map_err(classify)?;
                let texts: Vec<String> = union
                    .anchors
                    .iter()
                    .map(|a| a.rule.display_with(decimals))
                    .collect();
                Some(res::AnchorsValidity {
                    grid: settings.config.discretization.to_string(),
                    threshold: settings.config.threshold,
                    validation_samples: settings.config.validation_samples,
                    valid_points: found.valid_points(),
                    no_valid_anchor: union.invalid_points.len(),
                    distinct_valid: union.anchors.len(),
                    dropped: s
                        .dropped
                        .iter()
                        .map(|(k, why)| {
                            (
                                texts[*k].clone(),
                                union.anchors[*k].count,
                                crate::border_anchors::drop_text(why, &texts),
                            )
                        })
                        .collect(),
                    full_union_vs_truth: full_truth.confusion,
                })
            }
        };
        out.push(AnchorsOut {
            result: res::AnchorsResult {
                method,
                border_points: border.len(),
                anchors: kept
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
                validity,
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
