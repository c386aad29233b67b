//! safety: runs tables and split files (toposafe's and the paper's formats), labels, feature sets,
//! splits, the RBF SVM as adjustable classifier, probabilistic scaling, conformal prediction and
//! confusion metrics.
//!
//! Convention everywhere: +1 = the good outcome (safe / efficient / compliant), -1 = the bad one;
//! rho_bar(x) is the classifier score, larger = more confidently +1; a safety region is
//! S(rho) = {x : rho_bar(x) > rho}.
//!
//! Layout: [`data`] reads the inputs, [`method`] fits, calibrates and evaluates; `method` uses
//! `data`, never the reverse. The modules below the crate root keep their former paths
//! (`safety::dataset`, `safety::scaling`, ...).
//!
//! The pipeline, each step with an example: [`Dataset::from_reader`] (or [`Dataset::load`]) ->
//! [`Split::random`] (or [`Split::from_readers`] / [`Split::from_dir`] for the paper's files) ->
//! [`SplitData::new`] -> [`fit_svm`] (or [`load_paper_model_from_readers`] /
//! [`load_paper_model`] for the paper's SVM) -> [`calibrate_and_evaluate`], which runs
//! [`probabilistic_scaling`], [`conformal()`] and [`check_exchangeability`]. Feature values are in
//! the units of the runs table (safety margin in m, eta and tau in s, entropies in nats).

#![warn(missing_docs)]

pub mod compat;
pub mod data;
pub mod error;
pub mod method;

pub use data::{dataset, split, split_data};
pub use method::{boxes, conformal, exchangeability, metrics, model, region, scaling, svm};

/// The paper's exported SVMs: reading the files ([`crate::data::paper_model`]) and the kernel
/// model built from them ([`crate::load_paper_model`]).
pub mod paper_model {
    pub use crate::data::paper_model::*;
    pub use crate::method::model::{load_paper_model, load_paper_model_from_readers};
}

pub use conformal::{CpCalibration, QuantileRule};
// `conformal` (the function) comes with the module of the same name above.
pub use dataset::{Dataset, DatasetFormat};
pub use error::{Error, Result};
pub use exchangeability::{
    ClassBalance, EXCHANGEABILITY_LEVEL, ExchangeabilityCheck, ExchangeabilityWarning,
    check_exchangeability,
};
pub use metrics::Confusion;
pub use model::{KernelModel, ScoreModel, load_paper_model, load_paper_model_from_readers};
pub use region::{Evaluation, Method, Region, RegionConfig, RegionsResult, calibrate_and_evaluate};
pub use scaling::{PsCalibration, PsIndex, probabilistic_scaling};
pub use split::{Part, Split, SplitOrigin, SplitReaders};
pub use split_data::{PartData, SplitData};
pub use svm::{SolverOptions, SvmParams, fit_svm};
pub use vocab::feature;
pub use vocab::outcome as label;
pub use vocab::{Feature, FeatureSet};
pub use vocab::{LabelMapping, Outcome};
