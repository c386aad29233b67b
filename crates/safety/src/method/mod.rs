//! The method: the adjustable classifier rho_bar ([`model`], fitted by [`svm`]), its calibration by
//! probabilistic scaling ([`scaling`]) or conformal prediction ([`mod@conformal`]), and the regions'
//! evaluation ([`region`], [`metrics`]), with a check of the exchangeability
//! assumption behind PS and CP ([`exchangeability`]). Uses [`crate::data`] for its inputs, never the reverse.

pub mod boxes;
pub mod conformal;
pub mod exchangeability;
pub mod metrics;
pub mod model;
pub mod region;
pub mod scaling;
pub mod svm;

pub use conformal::{CpCalibration, QuantileRule, conformal};
pub use exchangeability::{
    ClassBalance, EXCHANGEABILITY_LEVEL, ExchangeabilityCheck, ExchangeabilityWarning,
    check_exchangeability,
};
pub use metrics::Confusion;
pub use model::{KernelModel, ScoreModel, load_paper_model, load_paper_model_from_readers};
pub use region::{Evaluation, Method, Region, RegionConfig, RegionsResult, calibrate_and_evaluate};
pub use scaling::{PsCalibration, PsIndex, probabilistic_scaling};
pub use svm::{SolverOptions, SvmParams, fit_svm};
