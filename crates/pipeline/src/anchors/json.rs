//! `anchors.json` of `toposafe rules anchors` (format: docs/rules-anchors.md).

use super::AnchorsRequest;
use crate::border_anchors::{AnchorSettings, BorderAnchors, drop_text, validation_json};
use crate::error::{Error, Result};
use rules::anchors::union::Thresholds;
use rules::{FlatRows, Rule};
use safety::SplitData;
use serde_json::json;

/// A rule's conditions as `[{feature, op, threshold}]`.
pub(super) fn conditions_json(rule: &Rule) -> serde_json::Value {
    rule.conditions()
        .iter()
        .map(|c| json!({"feature": c.name, "op": c.op.symbol(), "threshold": c.threshold}))
        .collect()
}

/// The whole document. Under a validity check (the default) it also has each point's check and
/// fallback, each anchor's fresh precision, training coverage and fate in the union, and the
/// simplification's summary; under `--compat paper` only the paper-mode keys.
#[allow(clippy::too_many_arguments)]
pub(super) fn document(
    args: &AnchorsRequest,
    data: &SplitData,
    found: &BorderAnchors,
    margins: &[f64],
    rho: f64,
    settings: &AnchorSettings,
    seed: u64,
    compliant: serde_json::Value,
) -> Result<serde_json::Value> {
    let paper = args.compat.is_paper();
    let strict = settings.config.strict();
    let decimals = if paper { Some(2) } else { None };
    let points: Vec<serde_json::Value> = found
        .explained
        .iter()
        .map(|(i, e)| {
            let mut p = json!({
                "test_row": i,
                "run": data.test.run_ids[*i],
                "margin": margins[*i],
                "label": e.label,
                "anchor": e.display(),
                "conditions": conditions_json(&e.rule),
                "precision": e.precision,
                "coverage": e.coverage,
                "valid": e.valid,
                "n_samples": e.n_samples,
            });
            if strict {
                p["validation"] = validation_json(e.validation.as_ref());
                p["fallback"] = serde_json::Value::Null;
                if !e.valid {
                    // No valid anchor: the search's best candidate is shown, never used.
                    p["fallback"] =
                        json!({"anchor": p["anchor"].take(), "conditions": p["conditions"].take()});
                }
            }
            p
        })
        .collect();
    let union = &found.union;
    let texts: Vec<String> = union
        .anchors
        .iter()
        .map(|a| a.rule.display_with(decimals))
        .collect();
    let nf = data.feature_names.len();
    let train: Vec<f64> = data.train.x.iter().flatten().copied().collect();
    let rows = FlatRows::new(&train, nf).map_err(Error::bad_input)?;
    let mut distinct = Vec::new();
    for (k, a) in union.anchors.iter().enumerate() {
        let mut d = json!({
            "rule": texts[k],
            "display": a.display,
            "conditions": conditions_json(&a.rule),
            "count": a.count,
            "valid": a.valid,
            "precision": a.precision,
            "coverage": a.coverage,
            "test_rows": a.points,
        });
        if strict {
            let checks: Vec<_> = found
                .explained
                .iter()
                .filter(|(i, _)| a.points.contains(i))
                .filter_map(|(_, e)| e.validation)
                .collect();
            let n = checks.len().max(1) as f64;
            d["fresh_precision"] = json!(checks.iter().map(|v| v.precision).sum::<f64>() / n);
            d["fresh_lower_bound"] = json!(
                checks
                    .iter()
                    .map(|v| v.lower_bound)
                    .fold(f64::INFINITY, f64::min)
            );
            let fired = a.rule.evaluate(&rows).map_err(Error::bad_input)?;
            d["train_rows"] = json!(fired.iter().filter(|&&f| f).count());
            d["in_union"] = json!(union.kept.contains(&k));
            d["dropped"] = match union
                .simplified
                .as_ref()
                .and_then(|s| s.dropped.iter().find(|(i, _)| *i == k))
            {
                Some((_, reason)) => json!(drop_text(reason, &texts)),
                None => serde_json::Value::Null,
            };
        }
        distinct.push(d);
    }
    let union_text = union
        .set
        .rules
        .iter()
        .map(|r| format!("({})", r.display_with(decimals)))
        .collect::<Vec<_>>()
        .join(" or ");
    let mut doc = json!({
        "dataset": args.data.dataset.display().to_string(),
        "label": data.label.name(),
        "positive_class": format!("+1 = {} (no {})", data.label.name(), data.label.bad_outcome()),
        "features": data.feature_names,
        "compat": if paper { "paper" } else { "none" },
        "region": {"method": args.region.name(), "rho_eps": rho, "epsilon": args.epsilon},
        "border": args.border,
        "anchor_config": settings.config,
        "anchor_seed": seed,
        "union_thresholds": match settings.policy.thresholds {
            Thresholds::TwoDecimals => "two_decimals",
            Thresholds::Exact => "exact",
        },
        "explained": found.explained.len(),
        "points": points,
        "anchors": distinct,
        "union": union_text,
        "compliant_rule": compliant,
    });
    if strict {
        doc["union_policy"] = json!(settings.policy);
        doc["valid_points"] = json!(found.valid_points());
        doc["no_valid_anchor"] = json!(union.invalid_points);
        if let Some(s) = &union.simplified {
            doc["simplification"] = json!({
                "distinct_valid_anchors": union.anchors.len(),
                "kept": s.kept.len(),
                "added_train_rows": s.added_rows,
                "covered_train_rows_full": s.covered_full,
                "covered_train_rows_kept": s.covered_kept,
            });
        }
    }
    Ok(doc)
}
