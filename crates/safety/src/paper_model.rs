//! The paper's own fitted SVM (spec §6, §14): `<exp>_svm_params.json` (sigma, eta, b, features)
//! plus `<exp>_train_alpha.csv` beside it (training features, the notebook's labels y, alpha).
//! rho_bar(x) = b + eta sum_i alpha_i y_i exp(-|x_i - x|^2 / (2 sigma^2)).

use crate::error::{Error, Result};
use crate::model::KernelModel;
use crate::table::RawTable;
use std::path::{Path, PathBuf};

const PARAMS_SUFFIX: &str = "_svm_params.json";
const ALPHA_SUFFIX: &str = "_train_alpha.csv";

/// The alpha file that belongs to a params file: `<exp>_svm_params.json` -> `<exp>_train_alpha.csv`.
pub fn alpha_path(params_path: &Path) -> Result<PathBuf> {
    let name = params_path
        .file_name()
        .and_then(|n| n.to_str())
        .unwrap_or_default();
    let exp = name
        .strip_suffix(PARAMS_SUFFIX)
        .ok_or_else(|| Error::Model {
            path: params_path.to_path_buf(),
            message: format!("expected a file named <exp>{PARAMS_SUFFIX}"),
        })?;
    Ok(params_path.with_file_name(format!("{exp}{ALPHA_SUFFIX}")))
}

/// Loads the paper's exported model. The kernel uses the exported sigma (gamma = 1/(2 sigma^2)).
pub fn load_paper_model(params_path: &Path) -> Result<KernelModel> {
    let model_err = |path: &Path, message: String| Error::Model {
        path: path.to_path_buf(),
        message,
    };
    let text = std::fs::read_to_string(params_path).map_err(|source| Error::Io {
        path: params_path.to_path_buf(),
        source,
    })?;
    let json: serde_json::Value = serde_json::from_str(&text)
        .map_err(|e| model_err(params_path, format!("invalid JSON: {e}")))?;
    let number = |key: &str| -> Result<f64> {
        json.get(key)
            .and_then(|v| v.as_f64())
            .ok_or_else(|| model_err(params_path, format!("key `{key}`: expected a number")))
    };
    let sigma = number("sigma")?;
    let eta = number("eta")?;
    let b = number("b")?;
    if !(sigma > 0.0 && sigma.is_finite()) {
        return Err(model_err(
            params_path,
            format!("key `sigma`: {sigma} is not > 0"),
        ));
    }
    let features: Vec<String> = json
        .get("features")
        .and_then(|v| v.as_array())
        .and_then(|a| a.iter().map(|v| v.as_str().map(String::from)).collect())
        .ok_or_else(|| {
            model_err(
                params_path,
                "key `features`: expected a list of names".into(),
            )
        })?;
    let alpha_file = alpha_path(params_path)?;
    let table = RawTable::read(&alpha_file)?;
    let mut feature_cols = Vec::new();
    for f in &features {
        let j = table.require_column(f, "model feature listed in the params file")?;
        feature_cols.push(table.float_column(j)?);
    }
    let y = table.float_column(table.require_column("y", "training label")?)?;
    let alpha = table.float_column(table.require_column("alpha", "dual variable")?)?;
    let mut support = Vec::with_capacity(y.len());
    let mut coef = Vec::with_capacity(y.len());
    for i in 0..y.len() {
        let line = table.lines[i];
        if !(y[i] == 1.0 || y[i] == -1.0) {
            return Err(Error::BadValue {
                path: alpha_file.clone(),
                line,
                column: "y".into(),
                message: format!("`{}` is not 1 or -1", y[i]),
            });
        }
        let row: Vec<f64> = feature_cols.iter().map(|c| c[i]).collect();
        if let Some(j) = row.iter().position(|v| !v.is_finite()) {
            return Err(Error::BadValue {
                path: alpha_file.clone(),
                line,
                column: features[j].clone(),
                message: "not a finite number".into(),
            });
        }
        if !alpha[i].is_finite() {
            return Err(Error::BadValue {
                path: alpha_file.clone(),
                line,
                column: "alpha".into(),
                message: "not a finite number".into(),
            });
        }
        support.push(row);
        coef.push(alpha[i] * y[i]);
    }
    Ok(KernelModel {
        source: "paper-osqp".into(),
        feature_names: features,
        gamma: 1.0 / (2.0 * sigma * sigma),
        b,
        scale: eta,
        support,
        coef,
    })
}
