//! The data selection every analysis starts from: a runs table, its train / test / calibration
//! split (the paper's split files or a seeded 40/10/50 split), the features and the labels.

use crate::error::{Error, Result};
use safety::{Dataset, FeatureSet, LabelMapping, Outcome, Split, SplitData};
use std::path::{Path, PathBuf};

/// `--name value` must lie in the open interval (0, 1).
///
/// ```
/// use pipeline::data::check_open_unit;
///
/// assert!(check_open_unit("epsilon", 0.1).is_ok());
/// let e = check_open_unit("epsilon", 1.0).unwrap_err();
/// assert!(e.is_bad_input());
/// assert_eq!(e.to_string(), "--epsilon 1: expected 0 < epsilon < 1");
/// assert!(check_open_unit("delta", 0.0).is_err() && check_open_unit("delta", f64::NAN).is_err());
/// ```
pub fn check_open_unit(name: &str, value: f64) -> Result<()> {
    if value > 0.0 && value < 1.0 {
        Ok(())
    } else {
        Err(Error::BadInput(format!(
            "--{name} {value}: expected 0 < {name} < 1"
        )))
    }
}

/// The dataset split the way every analysis takes it: the paper's split files from `split_dir`,
/// else a seeded 40/10/50 split (`seed`, default 0), stratified by `label` if asked. Labels use
/// `mapping` (+1 = the good outcome of `label`).
///
/// ```
/// use vocab::{FeatureSet, LabelMapping, Outcome};
/// let dir = tempfile::tempdir().unwrap();
/// let dataset = dir.path().join("runs.csv");
/// // 20 runs; runs 0..6 collide (-1, the bad outcome), the other 14 are safe (+1).
/// let mut csv = String::from("seed,safety_margin,eta,tau,collisions\n");
/// for i in 0..20 {
///     csv += &format!("{i},{},0.5,0.5,{}\n", i as f64 / 20.0, u8::from(i < 6));
/// }
/// std::fs::write(&dataset, csv).unwrap();
/// // Unstratified seeded split of 20 rows: floor(40 %) = 8, floor(10 %) = 2, the other 10.
/// let (split, data) = pipeline::data::load_split_data(
///     &dataset, None, Some(5), false, Outcome::Safe, FeatureSet::Behavior, LabelMapping::Correct,
/// )
/// .unwrap();
/// assert_eq!((split.train.len(), split.test.len(), split.calib.len()), (8, 2, 10));
/// assert_eq!(data.feature_names, ["safety_margin", "eta", "tau"]);
/// // Stratified: the 6 bad runs split 2 / 0 / 4, the 14 safe ones 5 / 1 / 8.
/// let (_, data) = pipeline::data::load_split_data(
///     &dataset, None, None, true, Outcome::Safe, FeatureSet::Behavior, LabelMapping::Correct,
/// )
/// .unwrap();
/// let sizes = |p: &safety::PartData| (p.len(), p.n_positive());
/// assert_eq!([sizes(&data.train), sizes(&data.test), sizes(&data.calib)], [(7, 5), (1, 1), (12, 8)]);
/// ```
pub fn load_split_data(
    dataset: &Path,
    split_dir: Option<&Path>,
    seed: Option<u64>,
    stratify: bool,
    label: Outcome,
    set: FeatureSet,
    mapping: LabelMapping,
) -> Result<(Split, SplitData)> {
    let dataset = Dataset::load(dataset).map_err(Error::bad_input)?;
    let split = match split_dir {
        Some(dir) => Split::from_dir(dir, &dataset).map_err(Error::bad_input)?,
        None => {
            let all: Vec<usize> = (0..dataset.len()).collect();
            let y = if stratify {
                Some(
                    dataset
                        .labels(label, mapping, &all)
                        .map_err(Error::bad_input)?,
                )
            } else {
                None
            };
            Split::random(dataset.len(), seed.unwrap_or(0), y.as_deref())
                .map_err(Error::bad_input)?
        }
    };
    let data = SplitData::new(&dataset, &split, set, label, mapping).map_err(Error::bad_input)?;
    Ok((split, data))
}

/// Which data an analysis runs on: a runs table, its split, the label and the features.
///
/// ```
/// use pipeline::data::DataSelection;
/// use vocab::{FeatureSet, LabelMapping, Outcome};
/// let dir = tempfile::tempdir().unwrap();
/// let dataset = dir.path().join("runs.csv");
/// // 20 runs; runs 0..6 collide (-1, the bad outcome), the other 14 are safe (+1).
/// let mut csv = String::from("seed,safety_margin,eta,tau,collisions\n");
/// for i in 0..20 {
///     csv += &format!("{i},{},0.5,0.5,{}\n", i as f64 / 20.0, u8::from(i < 6));
/// }
/// std::fs::write(&dataset, csv).unwrap();
/// let selection = DataSelection {
///     dataset,
///     split_dir: None,
///     seed: None,
///     stratify: false,
///     label: Outcome::Safe,
///     features: FeatureSet::Behavior,
/// };
/// let (_, data) = selection.load(LabelMapping::Correct).unwrap();
/// // +1 = safe = no collision: the runs with safety margin >= 0.3 m.
/// let parts = [&data.train, &data.test, &data.calib];
/// for p in parts {
///     assert!(p.x.iter().zip(&p.y).all(|(x, &y)| (y > 0) == (x[0] >= 0.3)));
/// }
/// ```
#[derive(Clone, Debug)]
pub struct DataSelection {
    /// Runs table: toposafe's runs.csv or the paper's dataset.csv.
    pub dataset: PathBuf,
    /// Folder with the paper's split files, else a seeded 40/10/50 split.
    pub split_dir: Option<PathBuf>,
    /// Seed of the random split (default 0).
    pub seed: Option<u64>,
    /// Stratify the random split by class.
    pub stratify: bool,
    /// Outcome to predict (+1 = good).
    pub label: Outcome,
    /// Model inputs.
    pub features: FeatureSet,
}

impl DataSelection {
    /// Loads the dataset and its split with `mapping` ([`load_split_data`]).
    ///
    /// ```
    /// use pipeline::data::DataSelection;
    /// use vocab::{FeatureSet, LabelMapping, Outcome};
    ///
    /// let dir = tempfile::tempdir().unwrap();
    /// let dataset = dir.path().join("runs.csv");
    /// // 21 runs with 0, 1, 2, 0, 1, 2, ... collision records (7 of each).
    /// let mut csv = String::from("seed,safety_margin,eta,tau,collisions\n");
    /// for i in 0..21 {
    ///     csv += &format!("{i},{},0.5,0.5,{}\n", i as f64 / 21.0, i % 3);
    /// }
    /// std::fs::write(&dataset, csv).unwrap();
    /// let selection = DataSelection {
    ///     dataset,
    ///     split_dir: None,
    ///     seed: Some(1),
    ///     stratify: false,
    ///     label: Outcome::Safe,
    ///     features: FeatureSet::Behavior,
    /// };
    /// let positives = |mapping| {
    ///     let (_, d) = selection.load(mapping).unwrap();
    ///     d.train.n_positive() + d.test.n_positive() + d.calib.n_positive()
    /// };
    /// // Correct: only the 7 runs without a collision are +1; the paper's mapping also counts the 7
    /// // runs with exactly one collision record as safe.
    /// assert_eq!((positives(LabelMapping::Correct), positives(LabelMapping::Paper)), (7, 14));
    /// ```
    pub fn load(&self, mapping: LabelMapping) -> Result<(Split, SplitData)> {
        load_split_data(
            &self.dataset,
            self.split_dir.as_deref(),
            self.seed,
            self.stratify,
            self.label,
            self.features,
            mapping,
        )
    }
}
