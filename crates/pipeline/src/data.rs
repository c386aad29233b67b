//! The data selection every analysis starts from: a runs table, its train / test / calibration
//! split (the paper's split files or a seeded 40/10/50 split), the features and the labels.

use crate::error::{Error, Result};
use safety::{Dataset, FeatureSet, LabelMapping, Outcome, Split, SplitData};
use std::path::{Path, PathBuf};

/// `--name value` must lie in the open interval (0, 1).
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
