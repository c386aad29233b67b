//! The paper's own fitted SVM (spec §6, §14): `<exp>_svm_params.json` (sigma, eta, b, features)
//! plus `<exp>_train_alpha.csv` beside it (training features, the notebook's labels y, alpha).
//! rho_bar(x) = b + eta sum_i alpha_i y_i exp(-|x_i - x|^2 / (2 sigma^2)).

use super::table::RawTable;
use crate::error::{Error, Result};
use std::io::Read;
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

/// The paper's exported SVM as stored: the kernel width, eta, the offset and, per training row, its
/// features, the notebook's label and its dual variable. [`crate::load_paper_model`] turns it into
/// a [`crate::KernelModel`].
#[derive(Debug, Clone, PartialEq)]
pub struct PaperSvm {
    /// RBF width sigma, in feature units: K(x, x') = exp(-|x - x'|^2 / (2 sigma^2)).
    pub sigma: f64,
    /// eta, the multiplier of the kernel sum (the paper's "C").
    pub eta: f64,
    /// Offset b of rho_bar.
    pub b: f64,
    /// Model input names, in order (the paper's column names).
    pub features: Vec<String>,
    /// Training feature vectors x_i, in `features` order.
    pub x: Vec<Vec<f64>>,
    /// The notebook's labels y_i (+1 = good outcome, -1 = bad).
    pub y: Vec<i8>,
    /// Dual variables alpha_i of the OSQP solution.
    pub alpha: Vec<f64>,
}

/// Reads `<exp>_svm_params.json` and the `<exp>_train_alpha.csv` beside it.
pub fn read_paper_svm(params_path: &Path) -> Result<PaperSvm> {
    let text = std::fs::read_to_string(params_path).map_err(|source| Error::Io {
        path: params_path.to_path_buf(),
        source,
    })?;
    parse(params_path, &text, || {
        RawTable::read(&alpha_path(params_path)?)
    })
}

/// [`read_paper_svm`] from readers: `params` holds the JSON, `alpha` the alpha CSV; the names stand
/// for the two files in messages.
pub fn read_paper_svm_from_readers(
    params_name: impl AsRef<Path>,
    mut params: impl Read,
    alpha_name: impl AsRef<Path>,
    alpha: impl Read,
) -> Result<PaperSvm> {
    let params_path = params_name.as_ref();
    let mut text = String::new();
    params
        .read_to_string(&mut text)
        .map_err(|source| Error::Io {
            path: params_path.to_path_buf(),
            source,
        })?;
    parse(params_path, &text, || {
        RawTable::from_reader(alpha_name.as_ref(), alpha)
    })
}

/// Parses the params JSON `text`, then reads the alpha table with `read_alpha`.
fn parse(
    params_path: &Path,
    text: &str,
    read_alpha: impl FnOnce() -> Result<RawTable>,
) -> Result<PaperSvm> {
    let model_err = |path: &Path, message: String| Error::Model {
        path: path.to_path_buf(),
        message,
    };
    let json: serde_json::Value = serde_json::from_str(text)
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
    let table = read_alpha()?;
    let alpha_file = &table.path;
    let mut feature_cols = Vec::new();
    for f in &features {
        let j = table.require_column(f, "model feature listed in the params file")?;
        feature_cols.push(table.float_column(j)?);
    }
    let y = table.float_column(table.require_column("y", "training label")?)?;
    let alpha = table.float_column(table.require_column("alpha", "dual variable")?)?;
    let mut x = Vec::with_capacity(y.len());
    let mut labels = Vec::with_capacity(y.len());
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
        x.push(row);
        labels.push(y[i] as i8);
    }
    Ok(PaperSvm {
        sigma,
        eta,
        b,
        features,
        x,
        y: labels,
        alpha,
    })
}
