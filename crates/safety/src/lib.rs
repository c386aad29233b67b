//! safety: runs tables and split files (toposafe's and the paper's formats), labels, feature sets,
//! splits, the RBF SVM as adjustable classifier, probabilistic scaling, conformal prediction and
//! confusion metrics.
//!
//! Convention everywhere: +1 = the good outcome (safe / efficient / compliant), -1 = the bad one;
//! rho_bar(x) is the classifier score, larger = more confidently +1; a safety region is
//! S(rho) = {x : rho_bar(x) > rho}.

pub mod compat;
pub mod conformal;
pub mod dataset;
pub mod error;
pub mod metrics;
pub mod model;
pub mod paper_model;
pub mod region;
pub mod scaling;
pub mod split;
pub mod split_data;
pub mod svm;
mod table;

pub use conformal::{CpCalibration, QuantileRule, conformal};
pub use dataset::{Dataset, DatasetFormat};
pub use error::{Error, Result};
pub use metrics::Confusion;
pub use model::{KernelModel, ScoreModel};
pub use paper_model::load_paper_model;
pub use region::{Evaluation, Method, Region, RegionConfig, RegionsResult, calibrate_and_evaluate};
pub use scaling::{PsCalibration, PsIndex, probabilistic_scaling};
pub use split::{Part, Split, SplitOrigin};
pub use split_data::{PartData, SplitData};
pub use svm::{SolverOptions, SvmParams, fit_svm};
pub use vocab::feature;
pub use vocab::outcome as label;
pub use vocab::{Feature, FeatureSet};
pub use vocab::{LabelMapping, Outcome};
