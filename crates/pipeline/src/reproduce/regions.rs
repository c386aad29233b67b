//! The reproduction's SVM / PS / CP stage.

use super::missing::{classify, failed};
use super::specs::{DELTA, EPSILON};
use super::{Fitted, Prepared};
use crate::error::Error;
use crate::results::{self as res, Missing};
use safety::{SolverOptions, SvmParams};
use std::path::Path;
use vocab::Compat;

/// The region model of one experiment (the paper's exported SVM under `--compat paper` where it
/// has one, else a libsvm fit with the paper's hyper-parameters) and its calibrated regions. Not
/// run by design when a part has a single class or the calibration set is too small for the
/// guarantee; an exported model that does not load or fit the data is a failure.
///
/// ```
/// use pipeline::published::{Published, Source};
/// use pipeline::reproduce::{data::load_published, regions::fit_regions};
/// use vocab::Compat;
/// let published = Published::resolve(&Source::Embedded).unwrap();
/// let prepared = load_published(&published, Compat::Paper, 300, true, &pipeline::Silent).unwrap();
/// let (fitted, model) = fit_regions(&prepared[0], Compat::Paper, Some(published.models())).unwrap();
/// assert!(model.starts_with("the paper's exported SVM"));
/// assert_eq!(fitted.regions.evaluations.len(), 3); // classic, PS, CP
/// // The correct PS index needs 132 calibration points; runs 0..39 have about 20: not run by design.
/// let few = load_published(&published, Compat::Correct, 40, true, &pipeline::Silent).unwrap();
/// let why = fit_regions(&few[0], Compat::Correct, None).err().unwrap();
/// assert!(!why.is_failed());
/// assert!(why.reason().starts_with("failed: calibration set too small"));
/// ```
pub fn fit_regions(
    p: &Prepared,
    compat: Compat,
    published_models: Option<&Path>,
) -> Result<(Fitted, String), Missing> {
    let exported = match (compat.is_paper(), published_models, p.spec.svm) {
        (true, Some(dir), Some(prefix)) => {
            let path = dir.join(format!("{prefix}_svm_params.json"));
            path.is_file().then_some(path)
        }
        _ => None,
    };
    let (model, desc) = match exported {
        Some(path) => {
            let m = safety::load_paper_model(&path).map_err(|e| failed(Error::bad_input(e)))?;
            if m.feature_names != p.data.feature_names {
                return Err(failed(Error::BadInput(format!(
                    "{}: model features {:?} differ from the data's {:?}",
                    path.display(),
                    m.feature_names,
                    p.data.feature_names
                ))));
            }
            (m, format!("the paper's exported SVM ({})", path.display()))
        }
        None => {
            p.data
                .require_both_classes(safety::Part::Train)
                .map_err(classify)?;
            let m = safety::fit_svm(
                &p.data.train.x,
                &p.data.train.y,
                &p.data.feature_names,
                &SvmParams::PAPER,
                &SolverOptions::default(),
            )
            .map_err(classify)?;
            (
                m,
                "libsvm fit on the train part: C = 0.15 (η 0.3, τ 0.5), γ = 2 (σ 0.5)".to_string(),
            )
        }
    };
    let config = crate::regions::region_config(compat, EPSILON, DELTA);
    let regions = safety::calibrate_and_evaluate(&model, &p.data, &config).map_err(classify)?;
    Ok((Fitted { model, regions }, desc))
}

/// The report's view of a regions result: each method with its threshold and test counts.
///
/// ```
/// use pipeline::published::{Published, Source};
/// use pipeline::reproduce::{data::load_published, regions::{fit_regions, regions_result}};
/// use pipeline::results::Method;
/// use vocab::Compat;
/// let published = Published::resolve(&Source::Embedded).unwrap();
/// let prepared = load_published(&published, Compat::Paper, 300, true, &pipeline::Silent).unwrap();
/// let (fitted, model) = fit_regions(&prepared[0], Compat::Paper, Some(published.models())).unwrap();
/// let r = regions_result(&fitted.regions, &model);
/// assert_eq!(r.method(Method::Classic).unwrap().rho, 0.0);
/// ```
pub fn regions_result(r: &safety::RegionsResult, model: &str) -> res::RegionsResult {
    res::RegionsResult {
        model: model.to_string(),
        regions: r
            .evaluations
            .iter()
            .map(|e| res::RegionResult {
                method: e.region.method,
                rho: e.region.rho,
                counts: e.confusion,
            })
            .collect(),
    }
}
