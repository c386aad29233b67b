//! The reproduction's SkopeRules stage.

use super::Prepared;
use super::missing::{classify, failed};
use crate::progress::Progress;
use crate::results::{Counts, Missing, SkopeModel, SkopeResult};
use rules::skope::{SearchParams, SkopeParams, run_experiment};
use safety::LabelMapping;
use vocab::Compat;

/// SkopeRules for one experiment: the paper's search, two models (bad / good outcome). Not run
/// by design when the target class lacks positive or negative rows; any other error is a failure.
///
/// ```
/// use pipeline::published::{Published, Source};
/// use pipeline::reproduce::{data::load_published, skope::skope_experiment};
/// use vocab::Compat;
/// let published = Published::resolve(&Source::Embedded).unwrap();
/// // Runs 0..299 of the published collision experiment (a quick look).
/// let prepared = load_published(&published, Compat::Paper, 300, true, &pipeline::Silent).unwrap();
/// let r = skope_experiment(&prepared[0], Compat::Paper, &pipeline::Silent).unwrap();
/// assert_eq!(r.models[0].target_class, "collision");
/// assert_eq!(r.models[1].target_class, "no collision");
/// ```
pub fn skope_experiment(
    p: &Prepared,
    compat: Compat,
    pb: &dyn Progress,
) -> Result<SkopeResult, Missing> {
    // SkopeRules used correct labels in the paper (count > 0 = bad), whatever the SVM mapping.
    let truth = |part: &safety::PartData| -> Result<Vec<i8>, Missing> {
        p.dataset
            .labels(p.spec.label(), LabelMapping::Correct, &part.rows)
            .map_err(failed)
    };
    let y_train = truth(&p.data.train)?;
    let y_test = truth(&p.data.test)?;
    let params = SearchParams {
        base: SkopeParams {
            oob: crate::skope::oob_mode(compat),
            ..SkopeParams::default()
        },
        ..SearchParams::default()
    };
    let rep = run_experiment(
        &p.data.train.x,
        &y_train,
        &p.data.test.x,
        &y_test,
        &p.data.feature_names,
        &params,
    )
    .map_err(classify)?;
    pb.inc(2);
    let bad = p.spec.target.bad_outcome();
    let model = |m: &rules::skope::ModelReport, name: String| -> SkopeModel {
        let best = &m.search.configs[m.search.best];
        SkopeModel {
            target_class: name,
            params: format!(
                "searched (10 draws, 5-fold, F1, seeds 25 / 12): precision_min {}, n_estimators {}, max_depth_duplication {}; {} scoring",
                best.precision_min,
                best.n_estimators,
                best.max_depth_duplication
                    .map_or("none".to_string(), |d| d.to_string()),
                if compat.is_paper() {
                    "PyPI 1.0.1 mirrored-OOB"
                } else {
                    "true out-of-bag"
                }
            ),
            rules: m
                .search
                .model
                .rules
                .iter()
                .map(|r| {
                    format!(
                        "{}   (precision {:.3}, recall {:.3})",
                        r.rule.display_with(Some(5)),
                        r.precision,
                        r.recall
                    )
                })
                .collect(),
            counts: Counts {
                tp: m.test.tp,
                fp: m.test.fp,
                tn: m.test.tn,
                fn_: m.test.fn_,
            },
        }
    };
    Ok(SkopeResult {
        models: vec![
            model(&rep.bad_outcome, bad.to_string()),
            model(&rep.good_outcome, format!("no {bad}")),
        ],
    })
}
