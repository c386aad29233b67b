//! The paper's published analysis inputs for `reproduce --from-published`: embedded in the binary
//! (the vendored `reference/paper-data`, see `reference/README.md`), or read from a folder in one
//! of two layouts:
//! - toposafe's `paper-data` layout: `DIR/repo_csv/<experiment>/` and `DIR/svm_models/`;
//! - a checkout of the paper's own repository: `DIR/<experiment>/simulationVictor/` or
//!   `DIR/<experiment>/` holding `dataset.csv` and the split files `train.csv`, `test.csv`,
//!   `calib.csv`. Its SVMs are pickles, so the embedded exports of them are used.
//!
//! The embedded archive is made by `build.rs`; it is unpacked into a temporary folder (removed when
//! the [`Published`] value is dropped) so that the same validated file readers serve both sources.

use crate::error::{Context, Error, Result};
use std::path::{Path, PathBuf};

/// The experiment folders `reproduce` analyses.
pub const FOLDERS: [&str; 3] = [
    "ExpTopologicalCollision",
    "ExpBehaviorCollision",
    "ExpTopologicalDeadlock",
];
/// Files every experiment folder must hold.
const REQUIRED: [&str; 4] = ["dataset.csv", "train.csv", "test.csv", "calib.csv"];
/// The exported SVMs (`<experiment>_svm_params.json` + `<experiment>_train_alpha.csv`).
const MODEL_FILES: [&str; 2] = ["_svm_params.json", "_train_alpha.csv"];

static ARCHIVE: &[u8] = include_bytes!(concat!(env!("OUT_DIR"), "/published.zst"));

/// Where the published inputs come from.
///
/// ```
/// use pipeline::published::{Published, Source};
///
/// // A folder without the expected layout is bad input naming the first missing file.
/// let dir = tempfile::tempdir().unwrap();
/// let e = Published::resolve(&Source::Dir(dir.path().to_path_buf())).unwrap_err();
/// assert!(e.is_bad_input());
/// assert!(e.to_string().contains("repo_csv/ExpTopologicalCollision/dataset.csv"), "{e}");
/// assert_ne!(Source::Embedded, Source::Dir(dir.path().to_path_buf()));
/// ```
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Source {
    /// The copy embedded in the binary.
    Embedded,
    /// A folder (paper-data layout or a checkout of the paper's repository).
    Dir(PathBuf),
}

/// Resolved published inputs: one folder per experiment and the exported SVMs.
///
/// ```
/// use pipeline::published::{FOLDERS, Published, Source};
///
/// let p = Published::resolve(&Source::Embedded).unwrap();
/// assert!(p.origin.contains("embedded"));
/// // Every experiment folder holds the runs table and the paper's three split files.
/// for exp in FOLDERS {
///     for file in ["dataset.csv", "train.csv", "test.csv", "calib.csv"] {
///         assert!(p.folder(exp).join(file).is_file(), "{exp}/{file}");
///     }
/// }
/// ```
#[derive(Debug)]
pub struct Published {
    folders: Vec<(&'static str, PathBuf)>,
    models: PathBuf,
    /// Human-readable origin for the report and provenance.
    pub origin: String,
    _unpacked: Option<tempfile::TempDir>,
}

impl Published {
    /// Resolves `source`, checking that every input exists before any work (exit 2 naming the
    /// missing file otherwise).
    ///
    /// ```
    /// use pipeline::published::{Published, Source};
    /// let p = Published::resolve(&Source::Embedded).unwrap();
    /// assert!(p.folder("ExpTopologicalCollision").join("dataset.csv").is_file());
    /// assert!(Published::resolve(&Source::Dir("no/such/folder".into())).unwrap_err().is_bad_input());
    /// ```
    pub fn resolve(source: &Source) -> Result<Published> {
        Published::resolve_inner(source)
    }

    /// The `--from-published [DIR]` flag: absent -> `None`; without DIR -> the embedded copy;
    /// with DIR -> that folder ([`Published::resolve`]).
    ///
    /// ```
    /// use pipeline::published::Published;
    /// assert!(Published::from_flag(None).unwrap().is_none());
    /// assert!(Published::from_flag(Some(&None)).unwrap().is_some());
    /// ```
    pub fn from_flag(flag: Option<&Option<PathBuf>>) -> Result<Option<Published>> {
        flag.map(|d| {
            Published::resolve(&match d {
                Some(dir) => Source::Dir(dir.clone()),
                None => Source::Embedded,
            })
        })
        .transpose()
    }

    fn resolve_inner(source: &Source) -> Result<Published> {
        match source {
            Source::Embedded => {
                let tmp = unpack_embedded()?;
                let root = tmp.path().to_path_buf();
                Ok(Published {
                    folders: FOLDERS
                        .iter()
                        .map(|f| (*f, root.join("repo_csv").join(f)))
                        .collect(),
                    models: root.join("svm_models"),
                    origin:
                        "the paper's published data embedded in toposafe (reference/paper-data)"
                            .into(),
                    _unpacked: Some(tmp),
                })
            }
            Source::Dir(dir) => resolve_dir(dir),
        }
    }

    /// The folder of `experiment` (one of [`FOLDERS`]).
    ///
    /// ```
    /// use pipeline::published::{Published, Source};
    ///
    /// let p = Published::resolve(&Source::Embedded).unwrap();
    /// // The paper's split of 10000 runs: 40 / 10 / 50 %, so test.csv has 1000 rows and a header.
    /// let test = std::fs::read_to_string(p.folder("ExpTopologicalCollision").join("test.csv")).unwrap();
    /// assert_eq!(test.lines().count(), 1001);
    /// ```
    pub fn folder(&self, experiment: &str) -> &Path {
        &self
            .folders
            .iter()
            .find(|(f, _)| *f == experiment)
            .unwrap_or_else(|| panic!("{experiment} is not a published experiment folder"))
            .1
    }

    /// The folder holding the exported SVMs.
    ///
    /// ```
    /// use pipeline::published::{FOLDERS, Published, Source};
    ///
    /// let p = Published::resolve(&Source::Embedded).unwrap();
    /// // One exported SVM per experiment: parameters and training duals.
    /// for exp in FOLDERS {
    ///     assert!(p.models().join(format!("{exp}_svm_params.json")).is_file());
    ///     assert!(p.models().join(format!("{exp}_train_alpha.csv")).is_file());
    /// }
    /// ```
    pub fn models(&self) -> &Path {
        &self.models
    }
}

fn resolve_dir(dir: &Path) -> Result<Published> {
    if !dir.is_dir() {
        return Err(Error::BadInput(format!(
            "--from-published {}: not a folder (expected the paper-data layout repo_csv/<experiment>/ or a checkout of the paper's repository)",
            dir.display()
        )));
    }
    let mut folders = Vec::new();
    let mut layouts = Vec::new();
    for exp in FOLDERS {
        let candidates = [
            ("paper-data", dir.join("repo_csv").join(exp)),
            ("paper repository", dir.join(exp).join("simulationVictor")),
            ("paper repository", dir.join(exp)),
        ];
        let found = candidates
            .iter()
            .find(|(_, c)| REQUIRED.iter().all(|f| c.join(f).is_file()));
        match found {
            Some((layout, path)) => {
                layouts.push(*layout);
                folders.push((exp, path.clone()));
            }
            None => {
                let (_, best) = candidates
                    .iter()
                    .find(|(_, c)| c.is_dir())
                    .unwrap_or(&candidates[0]);
                let missing = REQUIRED
                    .iter()
                    .map(|f| best.join(f))
                    .find(|p| !p.is_file())
                    .expect("some required file is missing");
                return Err(Error::BadInput(format!(
                    "--from-published {}: missing {} (expected repo_csv/<experiment>/ or <experiment>/[simulationVictor/] holding {})",
                    dir.display(),
                    missing.display(),
                    REQUIRED.join(", ")
                )));
            }
        }
    }
    let own_models = dir.join("svm_models");
    let has_models = FOLDERS.iter().all(|e| {
        MODEL_FILES
            .iter()
            .all(|s| own_models.join(format!("{e}{s}")).is_file())
    });
    let (models, unpacked, model_note) = if has_models {
        (own_models, None, String::new())
    } else {
        let tmp = unpack_embedded()?;
        let m = tmp.path().join("svm_models");
        (
            m,
            Some(tmp),
            "; SVM exports: the embedded ones (the folder has no svm_models/)".to_string(),
        )
    };
    layouts.dedup();
    Ok(Published {
        folders,
        models,
        origin: format!(
            "{} ({} layout{model_note})",
            dir.display(),
            layouts.join(" + ")
        ),
        _unpacked: unpacked,
    })
}

/// Unpacks the embedded archive into a fresh temporary folder.
fn unpack_embedded() -> Result<tempfile::TempDir> {
    let tmp = tempfile::Builder::new()
        .prefix("toposafe-published-")
        .tempdir()
        .context("creating a temporary folder for the embedded published data")?;
    for (rel, bytes) in entries()? {
        let path = tmp.path().join(&rel);
        if let Some(parent) = path.parent() {
            std::fs::create_dir_all(parent)
                .with_context(|| format!("creating {}", parent.display()))?;
        }
        std::fs::write(&path, bytes).with_context(|| format!("writing {}", path.display()))?;
    }
    Ok(tmp)
}

/// The embedded files as (relative path, contents), in archive order.
///
/// ```
/// use pipeline::published::{FOLDERS, entries};
///
/// let files = entries().unwrap();
/// // 3 experiments x (dataset, train, test, calib, split_run_indices) + 3 x 2 SVM files.
/// assert_eq!(files.len(), 3 * 5 + 3 * 2);
/// let (name, bytes) = &files[0];
/// assert_eq!(name, &format!("repo_csv/{}/dataset.csv", FOLDERS[0]));
/// assert!(bytes.starts_with(b"SafetyMargin,Eta,Tau,NumberOfCollisions"));
/// ```
pub fn entries() -> Result<Vec<(String, Vec<u8>)>> {
    let raw = zstd::decode_all(ARCHIVE).context("decompressing the embedded published data")?;
    let mut out = Vec::new();
    let mut rest: &[u8] = &raw;
    while !rest.is_empty() {
        let (name, after) = split_line(rest)?;
        let (len, after) = split_line(after)?;
        let len: usize = std::str::from_utf8(len)
            .ok()
            .and_then(|s| s.parse().ok())
            .context("embedded published data: bad length")?;
        if after.len() < len {
            return Err(Error::internal("embedded published data: truncated"));
        }
        out.push((
            String::from_utf8(name.to_vec()).context("embedded published data: bad name")?,
            after[..len].to_vec(),
        ));
        rest = &after[len..];
    }
    Ok(out)
}

fn split_line(bytes: &[u8]) -> Result<(&[u8], &[u8])> {
    let i = bytes
        .iter()
        .position(|&b| b == b'\n')
        .context("embedded published data: missing newline")?;
    Ok((&bytes[..i], &bytes[i + 1..]))
}
