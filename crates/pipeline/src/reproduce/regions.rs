//! The reproduction's SVM / PS / CP stage.

use super::specs::{DELTA, EPSILON};
use super::{Fitted, Prepared};
use crate::error::{Error, Result};
use crate::results as res;
use safety::{SolverOptions, SvmParams};
use std::path::Path;
use vocab::Compat;

/// The region model of one experiment (the paper's exported SVM under `--compat paper` where it
/// has one, else a libsvm fit with the paper's hyper-parameters) and its calibrated regions.
pub fn fit_regions(
    p: &Prepared,
    compat: Compat,
    published_models: Option<&Path>,
) -> Result<(Fitted, String)> {
    let exported = match (compat.is_paper(), published_models, p.spec.svm) {
        (true, Some(dir), Some(prefix)) => {
            let path = dir.join(format!("{prefix}_svm_params.json"));
            path.is_file().then_some(path)
        }
        _ => None,
    };
    let (model, desc) = match exported {
        Some(path) => {
            let m = safety::load_paper_model(&path).map_err(Error::bad_input)?;
            if m.feature_names != p.data.feature_names {
                return Err(Error::BadInput(format!(
                    "{}: model features {:?} differ from the data's {:?}",
                    path.display(),
                    m.feature_names,
                    p.data.feature_names
                )));
            }
            (m, format!("the paper's exported SVM ({})", path.display()))
        }
        None => {
            p.data.require_both_classes(safety::Part::Train)?;
            let m = safety::fit_svm(
                &p.data.train.x,
                &p.data.train.y,
                &p.data.feature_names,
                &SvmParams::PAPER,
                &SolverOptions::default(),
            )?;
            (
                m,
                "libsvm fit on the train part: C = 0.15 (η 0.3, τ 0.5), γ = 2 (σ 0.5)".to_string(),
            )
        }
    };
    let config = crate::regions::region_config(compat, EPSILON, DELTA);
    let regions = safety::calibrate_and_evaluate(&model, &p.data, &config)?;
    Ok((Fitted { model, regions }, desc))
}

/// The report's view of a regions result.
pub fn regions_result(r: &safety::RegionsResult, model: &str) -> res::RegionsResult {
    res::RegionsResult {
        model: model.to_string(),
        regions: r
            .evaluations
            .iter()
            .map(|e| res::RegionResult {
                method: match e.region.method {
                    safety::Method::Classic => "classic",
                    safety::Method::Ps => "PS",
                    safety::Method::Cp => "CP",
                }
                .to_string(),
                rho: e.region.rho,
                counts: e.confusion,
            })
            .collect(),
    }
}
