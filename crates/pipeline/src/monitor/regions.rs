//! Safety regions of `toposafe regions` followed online: at each checkpoint, is the point of the
//! running statistics (mean, median, std, IQR of the entropy series so far) inside each region
//! S = {x : rho_bar(x) > rho} (classic, PS, CP)? A region was calibrated on whole runs' statistics,
//! so membership of a prefix's statistics is descriptive: its epsilon guarantee is about finished
//! runs, the monitor's own threshold is what is calibrated for early warning.

use crate::error::{Error, Result};
use safety::{KernelModel, ScoreModel};
use std::path::Path;

/// The features a followed region must have been fitted on, in this order.
pub const REGION_FEATURES: [&str; 4] = [
    "mean_entropy",
    "median_entropy",
    "std_entropy",
    "iqr_entropy",
];

/// The regions of one `toposafe regions` output directory.
#[derive(Debug, Clone, PartialEq)]
pub struct StreamRegions {
    model: KernelModel,
    /// (method, rho) of each usable region, in classic, ps, cp order.
    regions: Vec<(String, f64)>,
    /// Methods left out, with the reason (e.g. no finite threshold).
    pub skipped: Vec<String>,
}

impl StreamRegions {
    /// Reads `dir/model.json` and `dir/regions.json` of `toposafe regions` (topological features,
    /// default compat). Errors name the file and what was expected.
    pub fn load(dir: &Path) -> Result<StreamRegions> {
        let read = |name: &str| -> Result<serde_json::Value> {
            let path = dir.join(name);
            let text = crate::inputs::read_text(&path, crate::inputs::InputKind::Binary)?;
            serde_json::from_str(&text)
                .map_err(|e| Error::BadInput(format!("{}: not JSON: {e}", path.display())))
        };
        let regions = read("regions.json")?;
        let at = |key: &str| format!("{}: {key}", dir.join("regions.json").display());
        if regions["compat"].as_str() != Some("none") {
            return Err(Error::BadInput(format!(
                "{}: {:?}; expected regions fitted in the default mode (not --compat paper, whose labels may be flipped)",
                at("compat"),
                regions["compat"]
            )));
        }
        let features: Vec<&str> = regions["features"]
            .as_array()
            .map(|a| a.iter().filter_map(|v| v.as_str()).collect())
            .unwrap_or_default();
        if features != REGION_FEATURES {
            return Err(Error::BadInput(format!(
                "{}: {features:?}; the monitor follows regions on {REGION_FEATURES:?} (`toposafe regions --features topological`)",
                at("features")
            )));
        }
        let model_path = dir.join("model.json");
        let model: KernelModel = serde_json::from_value(read("model.json")?["model"].clone())
            .map_err(|e| Error::BadInput(format!("{}: model: {e}", model_path.display())))?;
        if model.feature_names != REGION_FEATURES {
            return Err(Error::BadInput(format!(
                "{}: model features {:?}; expected {REGION_FEATURES:?}",
                model_path.display(),
                model.feature_names
            )));
        }
        let mut out = StreamRegions {
            model,
            regions: Vec::new(),
            skipped: Vec::new(),
        };
        for m in ["classic", "ps", "cp"] {
            match regions["test"][m]["rho_eps"].as_f64() {
                Some(rho) => out.regions.push((m.to_string(), rho)),
                None => out.skipped.push(format!(
                    "region {m}: no finite threshold in {} (left out)",
                    at("test")
                )),
            }
        }
        Ok(out)
    }

    /// Whether the running statistics `[mean, median, std, iqr]` are inside each region.
    pub fn inside(&self, stats: &[f64; 4]) -> Vec<(String, bool)> {
        let score = self.model.score(stats);
        self.regions
            .iter()
            .map(|(m, rho)| (m.clone(), score > *rho))
            .collect()
    }

    /// The regions followed, (method, rho).
    pub fn regions(&self) -> &[(String, f64)] {
        &self.regions
    }
}
