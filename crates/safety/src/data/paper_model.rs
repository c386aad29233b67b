//! The paper's own fitted SVM (spec §6, §14): `<exp>_svm_params.json` (sigma, eta, b, features)
//! plus `<exp>_train_alpha.csv` beside it (training features, the notebook's labels y, alpha).
//! rho_bar(x) = b + eta sum_i alpha_i y_i exp(-|x_i - x|^2 / (2 sigma^2)).

use super::table::RawTable;
use crate::error::{Error, Result, fmt_num};
use std::io::Read;
use std::path::{Path, PathBuf};

const PARAMS_SUFFIX: &str = "_svm_params.json";
const ALPHA_SUFFIX: &str = "_train_alpha.csv";

/// The alpha file that belongs to a params file: `<exp>_svm_params.json` -> `<exp>_train_alpha.csv`.
///
/// ```
/// use safety::paper_model::alpha_path;
/// use std::path::Path;
/// let alpha = alpha_path(Path::new("repo_csv/safe/safe_svm_params.json")).unwrap();
/// assert_eq!(alpha, Path::new("repo_csv/safe/safe_train_alpha.csv"));
/// assert!(alpha_path(Path::new("model.json")).is_err());
/// ```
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
///
/// ```
/// use safety::paper_model::read_paper_svm_from_readers;
/// let params =
///     r#"{"sigma": 0.5, "eta": 0.3, "b": -0.05, "n_train": 2, "features": ["Eta", "Tau"]}"#;
/// let alpha = "Eta,Tau,y,alpha\n0.1,0.5,-1,0.25\n0.9,0.5,1,0.5\n";
/// let svm = read_paper_svm_from_readers(
///     "m_svm_params.json",
///     params.as_bytes(),
///     "m_train_alpha.csv",
///     alpha.as_bytes(),
/// )
/// .unwrap();
/// assert_eq!((svm.sigma, svm.eta, svm.b), (0.5, 0.3, -0.05));
/// assert_eq!(svm.x, [[0.1, 0.5], [0.9, 0.5]]);
/// assert_eq!((svm.y, svm.alpha), (vec![-1, 1], vec![0.25, 0.5]));
/// ```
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

/// Reads `<exp>_svm_params.json` and the `<exp>_train_alpha.csv` beside it. Checks: `sigma`, `eta`,
/// `b`, `features` and `n_train` present; sigma with a finite gamma = 1/(2 sigma^2) > 0 (and equal
/// to `gamma_equiv` if given), eta > 0, `kernel` gaussian if given, features listed once; the alpha
/// file holds exactly the declared features plus `y` and `alpha`, exactly `n_train` data rows
/// ([`Error::CountMismatch`] otherwise), y = ±1, finite values, and a finite |b| + eta sum |alpha_i|
/// (the bound of |rho_bar|).
///
/// ```
/// use safety::paper_model::read_paper_svm;
/// let dir =
///     std::env::temp_dir().join(format!("safety-doc-read-paper-svm-{}", std::process::id()));
/// std::fs::create_dir_all(&dir).unwrap();
/// let params = dir.join("m_svm_params.json");
/// std::fs::write(
///     &params,
///     r#"{"sigma": 1.0, "eta": 0.3, "b": 0.0, "n_train": 1, "features": ["Eta"]}"#,
/// )
/// .unwrap();
/// std::fs::write(dir.join("m_train_alpha.csv"), "Eta,y,alpha\n0.5,1,0.2\n").unwrap();
/// let svm = read_paper_svm(&params).unwrap();
/// assert_eq!(
///     (svm.features, svm.x, svm.y),
///     (vec!["Eta".to_string()], vec![vec![0.5]], vec![1])
/// );
/// std::fs::remove_dir_all(&dir).unwrap();
/// ```
pub fn read_paper_svm(params_path: &Path) -> Result<PaperSvm> {
    let io_err = |source| Error::Io {
        path: params_path.to_path_buf(),
        source,
    };
    let mut text = String::new();
    vocab::bounded::Bounded::binary_default(std::fs::File::open(params_path).map_err(io_err)?)
        .read_to_string(&mut text)
        .map_err(io_err)?;
    parse(params_path, &text, || {
        RawTable::read(&alpha_path(params_path)?)
    })
}

/// [`read_paper_svm`] from readers: `params` holds the JSON, `alpha` the alpha CSV; the names stand
/// for the two files in messages.
///
/// ```
/// use safety::paper_model::read_paper_svm_from_readers;
/// let alpha = "Eta,y,alpha\n0.5,1,0.2\n";
/// let read = |params: &str| {
///     read_paper_svm_from_readers(
///         "m_svm_params.json",
///         params.as_bytes(),
///         "m_alpha.csv",
///         alpha.as_bytes(),
///     )
/// };
/// let ok = r#"{"sigma": 1.0, "eta": 0.3, "b": 0.0, "n_train": 1, "features": ["Eta"]}"#;
/// assert_eq!(read(ok).unwrap().alpha, [0.2]);
/// // gamma_equiv must be 1/(2 sigma^2) = 0.5.
/// let bad = r#"{"sigma": 1.0, "gamma_equiv": 2.0, "eta": 0.3, "b": 0.0, "n_train": 1,
///               "features": ["Eta"]}"#;
/// assert_eq!(
///     read(bad).unwrap_err().to_string(),
///     "m_svm_params.json: key `gamma_equiv`: 2.0 but 1/(2 sigma^2) = 0.5"
/// );
/// ```
pub fn read_paper_svm_from_readers(
    params_name: impl AsRef<Path>,
    mut params: impl Read,
    alpha_name: impl AsRef<Path>,
    alpha: impl Read,
) -> Result<PaperSvm> {
    let params_path = params_name.as_ref();
    let mut text = String::new();
    vocab::bounded::Bounded::binary_default(&mut params)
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
    let gamma = 1.0 / (2.0 * sigma * sigma);
    if !(gamma > 0.0 && gamma.is_finite()) {
        return Err(model_err(
            params_path,
            format!(
                "key `sigma`: {} gives gamma = 1/(2 sigma^2) = {}; expected a sigma with a \
                 finite gamma > 0 (about 5.3e-155 < sigma < 9.5e153)",
                fmt_num(sigma),
                fmt_num(gamma)
            ),
        ));
    }
    if let Some(declared) = json.get("gamma_equiv") {
        let close = declared
            .as_f64()
            .is_some_and(|g| (g - gamma).abs() <= 1e-12 * gamma);
        if !close {
            return Err(model_err(
                params_path,
                format!("key `gamma_equiv`: {declared} but 1/(2 sigma^2) = {gamma}"),
            ));
        }
    }
    if let Some(kernel) = json
        .get("kernel")
        .filter(|k| k.as_str() != Some("gaussian"))
    {
        return Err(model_err(
            params_path,
            format!("key `kernel`: {kernel}; only the gaussian (RBF) kernel is supported"),
        ));
    }
    if !(eta > 0.0 && eta.is_finite()) {
        return Err(model_err(
            params_path,
            format!(
                "key `eta`: {} is not > 0 (eta multiplies the kernel sum)",
                fmt_num(eta)
            ),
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
    for (i, f) in features.iter().enumerate() {
        if features[..i].contains(f) {
            return Err(model_err(
                params_path,
                format!("key `features`: `{f}` is listed twice"),
            ));
        }
    }
    let n_train = json
        .get("n_train")
        .and_then(|v| v.as_u64())
        .ok_or_else(|| {
            model_err(
                params_path,
                "key `n_train`: expected the number of training rows (a non-negative integer)"
                    .into(),
            )
        })?;
    let table = read_alpha()?;
    let alpha_file = &table.path;
    if let Some(extra) = table
        .header
        .iter()
        .find(|h| !features.contains(h) && *h != "y" && *h != "alpha")
    {
        return Err(model_err(
            alpha_file,
            format!(
                "column `{extra}` is neither `y`, `alpha` nor one of the features {features:?} \
                 that {} declares",
                params_path.display()
            ),
        ));
    }
    if table.rows.len() as u64 != n_train {
        return Err(Error::CountMismatch {
            path: alpha_file.clone(),
            what: "data rows".into(),
            found: table.rows.len(),
            declared_in: params_path.to_path_buf(),
            key: "n_train".into(),
            declared: usize::try_from(n_train).unwrap_or(usize::MAX),
        });
    }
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
    let bound = b.abs() + eta * alpha.iter().map(|a| a.abs()).sum::<f64>();
    if !bound.is_finite() {
        return Err(model_err(
            alpha_file,
            format!(
                "column `alpha`: |b| + eta sum |alpha_i| = {bound}, so rho_bar can overflow; \
                 expected a finite sum"
            ),
        ));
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
