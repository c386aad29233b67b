//! A split turned into model inputs: feature matrices and ±1 labels per part.

use super::dataset::Dataset;
use super::split::{Part, Split};
use crate::error::{Error, Result};
use vocab::{Feature, FeatureSet, LabelMapping, Outcome};

/// The rows of one part as model inputs.
///
/// ```
/// use safety::PartData;
/// let part = PartData {
///     rows: vec![4, 7, 9],
///     run_ids: vec![4, 7, 9],
///     x: vec![vec![0.1], vec![0.2], vec![0.3]],
///     y: vec![1, -1, 1],
/// };
/// assert_eq!((part.len(), part.n_positive()), (3, 2));
/// ```
#[derive(Debug, Clone)]
pub struct PartData {
    /// Dataset row of each sample.
    pub rows: Vec<usize>,
    /// Run index (= navground seed) of each sample.
    pub run_ids: Vec<u64>,
    /// Feature vectors, in [`SplitData::features`] order.
    pub x: Vec<Vec<f64>>,
    /// Labels: +1 = good outcome (safe / efficient / compliant), -1 = bad.
    pub y: Vec<i8>,
}

impl PartData {
    /// Number of samples.
    ///
    /// ```
    /// let part = safety::PartData {
    ///     rows: vec![0, 1],
    ///     run_ids: vec![0, 1],
    ///     x: vec![vec![0.1], vec![0.2]],
    ///     y: vec![1, -1],
    /// };
    /// assert_eq!(part.len(), 2);
    /// ```
    pub fn len(&self) -> usize {
        self.y.len()
    }

    /// True when the part has no samples.
    ///
    /// ```
    /// let part = safety::PartData {
    ///     rows: vec![],
    ///     run_ids: vec![],
    ///     x: vec![],
    ///     y: vec![],
    /// };
    /// assert!(part.is_empty());
    /// ```
    pub fn is_empty(&self) -> bool {
        self.y.is_empty()
    }

    /// Number of +1 (good outcome) samples.
    ///
    /// ```
    /// let part = safety::PartData {
    ///     rows: vec![0, 1, 2],
    ///     run_ids: vec![0, 1, 2],
    ///     x: vec![vec![0.0]; 3],
    ///     y: vec![-1, 1, -1],
    /// };
    /// assert_eq!(part.n_positive(), 1); // one +1 (good outcome)
    /// ```
    pub fn n_positive(&self) -> usize {
        self.y.iter().filter(|&&v| v > 0).count()
    }
}

/// Train / test / calibration data for one label and feature set.
///
/// ```
/// use safety::{Dataset, FeatureSet, LabelMapping, Outcome, Split, SplitData};
/// // 20 runs; runs 0..6 collide (-1), the other 14 are safe (+1).
/// let mut runs = String::from("seed,safety_margin,eta,tau,collisions\n");
/// for i in 0..20 {
///     runs += &format!("{i},{},0.5,0.5,{}\n", i as f64 / 20.0, u8::from(i < 6));
/// }
/// let dataset = Dataset::from_reader("runs.csv", runs.as_bytes()).unwrap();
/// let split = Split::random(dataset.len(), 5, None).unwrap();
/// let data = SplitData::new(
///     &dataset,
///     &split,
///     FeatureSet::Behavior,
///     Outcome::Safe,
///     LabelMapping::Correct,
/// )
/// .unwrap();
/// let parts = [&data.train, &data.test, &data.calib];
/// assert_eq!(parts.iter().map(|p| p.len()).sum::<usize>(), 20);
/// assert_eq!(parts.iter().map(|p| p.n_positive()).sum::<usize>(), 14);
/// ```
#[derive(Debug, Clone)]
pub struct SplitData {
    /// Model inputs, in order.
    pub features: Vec<Feature>,
    /// Their column names as in the dataset file (paper names for the paper's CSVs).
    pub feature_names: Vec<String>,
    /// What +1 means.
    pub label: Outcome,
    /// The part that fits the SVM.
    pub train: PartData,
    /// The part that evaluates the regions.
    pub test: PartData,
    /// The part that calibrates the PS / CP thresholds.
    pub calib: PartData,
}

impl SplitData {
    /// Builds the matrices and labels. Features come from the split files when they carry the
    /// column (the values the paper's models saw; they agree with the dataset, checked on reading),
    /// else from the dataset. Labels come from the dataset's count column for `label`, or from the
    /// split files' `output` when the dataset has no such column. Non-finite features are errors.
    ///
    /// ```
    /// use safety::{Dataset, FeatureSet, LabelMapping, Outcome, Split, SplitData};
    /// let mut runs = String::from("seed,safety_margin,eta,tau,collisions\n");
    /// for i in 0..20 {
    ///     runs += &format!("{i},{},0.5,0.5,{}\n", i as f64 / 20.0, u8::from(i < 6));
    /// }
    /// let dataset = Dataset::from_reader("runs.csv", runs.as_bytes()).unwrap();
    /// let split = Split::random(dataset.len(), 1, None).unwrap();
    /// let data =
    ///     SplitData::new(&dataset, &split, FeatureSet::Behavior, Outcome::Safe, LabelMapping::Correct)
    ///         .unwrap();
    /// assert_eq!(data.feature_names, ["safety_margin", "eta", "tau"]);
    /// assert_eq!((data.train.len(), data.test.len(), data.calib.len()), (8, 2, 10));
    /// // +1 = safe = no collision: runs 6.. (safety margin >= 0.3 m).
    /// assert!(data.calib.x.iter().zip(&data.calib.y).all(|(x, &y)| (y > 0) == (x[0] >= 0.3)));
    /// ```
    pub fn new(
        dataset: &Dataset,
        split: &Split,
        set: FeatureSet,
        label: Outcome,
        mapping: LabelMapping,
    ) -> Result<SplitData> {
        let feature_names = dataset.feature_names(set)?;
        let use_output = !dataset.has_counts_for(label);
        if use_output && !split.has_file_output() {
            return Err(dataset.missing_count(label));
        }
        let part = |part: Part| -> Result<PartData> {
            let rows = split.rows(part).to_vec();
            let mut x = dataset.feature_matrix(set, &rows)?;
            for (i, xi) in x.iter_mut().enumerate() {
                for (j, &f) in set.features().iter().enumerate() {
                    if let Some(v) = split.file_value(part, i, f) {
                        if !v.is_finite() {
                            let (path, line) = split.file_location(part, i).expect("file split");
                            return Err(Error::BadValue {
                                path: path.to_path_buf(),
                                line,
                                column: feature_names[j].clone(),
                                message: format!("feature value `{v}` is not a finite number"),
                            });
                        }
                        xi[j] = v;
                    }
                }
            }
            let y = if use_output {
                let mapping = if label == Outcome::Compliant {
                    LabelMapping::Correct
                } else {
                    mapping
                };
                (0..rows.len())
                    .map(|i| mapping.label_from_count(split.file_output(part, i).unwrap_or(0.0)))
                    .collect()
            } else {
                dataset.labels(label, mapping, &rows)?
            };
            Ok(PartData {
                run_ids: rows.iter().map(|&r| dataset.run_ids[r]).collect(),
                rows,
                x,
                y,
            })
        };
        let (train, test, calib) = (part(Part::Train)?, part(Part::Test)?, part(Part::Calib)?);
        Ok(SplitData {
            features: set.features().to_vec(),
            feature_names,
            label,
            train,
            test,
            calib,
        })
    }

    /// Shorthand for the paper's experiment folders (`repo_csv/<exp>/`): loads `dir/dataset.csv`
    /// and the split files in `dir`, then [`SplitData::new`].
    ///
    /// ```
    /// use safety::{FeatureSet, LabelMapping, Outcome, SplitData};
    /// let dir =
    ///     std::env::temp_dir().join(format!("safety-doc-from-paper-dir-{}", std::process::id()));
    /// std::fs::create_dir_all(&dir).unwrap();
    /// // The paper's layout: dataset.csv (row i = run i) and the three split files.
    /// std::fs::write(
    ///     dir.join("dataset.csv"),
    ///     "SafetyMargin,Eta,Tau,NumberOfCollisions\n\
    ///      0.1,0.5,0.5,2\n0.2,0.5,0.5,1\n0.3,0.5,0.5,0\n0.4,0.5,0.5,0\n",
    /// )
    /// .unwrap();
    /// for (file, rows) in [
    ///     ("train.csv", "0.1,0.5,0.5\n0.3,0.5,0.5\n"),
    ///     ("test.csv", "0.4,0.5,0.5\n"),
    ///     ("calib.csv", "0.2,0.5,0.5\n"),
    /// ] {
    ///     std::fs::write(dir.join(file), format!("SafetyMargin,Eta,Tau\n{rows}")).unwrap();
    /// }
    /// let load = |mapping| {
    ///     SplitData::from_paper_dir(&dir, FeatureSet::Behavior, Outcome::Safe, mapping).unwrap()
    /// };
    /// // Train holds runs 0 (2 collisions) and 2 (none); calib holds run 1 (exactly 1 collision).
    /// assert_eq!(load(LabelMapping::Correct).train.y, [-1, 1]);
    /// assert_eq!(load(LabelMapping::Correct).calib.y, [-1]);
    /// assert_eq!(load(LabelMapping::Paper).calib.y, [1]); // the paper's count-1 bug
    /// std::fs::remove_dir_all(&dir).unwrap();
    /// ```
    pub fn from_paper_dir(
        dir: &std::path::Path,
        set: FeatureSet,
        label: Outcome,
        mapping: LabelMapping,
    ) -> Result<SplitData> {
        let dataset = Dataset::load(&dir.join("dataset.csv"))?;
        let split = Split::from_dir(dir, &dataset)?;
        SplitData::new(&dataset, &split, set, label, mapping)
    }

    /// The same rows and features with the labels of another outcome, read from the dataset's
    /// counts (e.g. the safe and the efficient labels of the runs a compliant split holds). Errors
    /// when the dataset has no count for `label`.
    ///
    /// ```
    /// use safety::{Dataset, FeatureSet, LabelMapping, Outcome, Split, SplitData};
    /// let mut runs = String::from("seed,safety_margin,eta,tau,collisions,deadlocks\n");
    /// for i in 0..20 {
    ///     runs += &format!("{i},{},0.5,0.5,{},{}\n", i as f64 / 20.0, u8::from(i < 6), u8::from(i % 2 == 0));
    /// }
    /// let dataset = Dataset::from_reader("runs.csv", runs.as_bytes()).unwrap();
    /// let split = Split::random(dataset.len(), 5, None).unwrap();
    /// let compliant = SplitData::new(&dataset, &split, FeatureSet::Behavior, Outcome::Compliant, LabelMapping::Correct).unwrap();
    /// let safe = compliant.relabel(&dataset, Outcome::Safe, LabelMapping::Correct).unwrap();
    /// assert_eq!(safe.test.rows, compliant.test.rows);
    /// // compliant = safe and efficient: a compliant run is safe.
    /// assert!(compliant.train.y.iter().zip(&safe.train.y).all(|(c, s)| *c < 0 || *s > 0));
    /// ```
    pub fn relabel(
        &self,
        dataset: &Dataset,
        label: Outcome,
        mapping: LabelMapping,
    ) -> Result<SplitData> {
        let part = |p: &PartData| -> Result<PartData> {
            Ok(PartData {
                y: dataset.labels(label, mapping, &p.rows)?,
                ..p.clone()
            })
        };
        Ok(SplitData {
            label,
            train: part(&self.train)?,
            test: part(&self.test)?,
            calib: part(&self.calib)?,
            ..self.clone()
        })
    }

    /// The data of `part`.
    ///
    /// ```
    /// # use safety::{Dataset, FeatureSet, LabelMapping, Outcome, Split, SplitData};
    /// # let mut runs = String::from("seed,safety_margin,eta,tau,collisions\n");
    /// # for i in 0..20 {
    /// #     runs += &format!("{i},{},0.5,0.5,{}\n", i as f64 / 20.0, u8::from(i < 6));
    /// # }
    /// # let dataset = Dataset::from_reader("runs.csv", runs.as_bytes()).unwrap();
    /// use safety::Part;
    /// let split = Split::random(dataset.len(), 5, None).unwrap();
    /// let data = SplitData::new(
    ///     &dataset,
    ///     &split,
    ///     FeatureSet::Behavior,
    ///     Outcome::Safe,
    ///     LabelMapping::Correct,
    /// )
    /// .unwrap();
    /// assert_eq!(data.part(Part::Calib).rows, split.calib);
    /// assert_eq!(data.part(Part::Test).len(), 2); // floor(20 * 0.1)
    /// ```
    pub fn part(&self, part: Part) -> &PartData {
        match part {
            Part::Train => &self.train,
            Part::Test => &self.test,
            Part::Calib => &self.calib,
        }
    }

    /// Errors unless `part` has both classes.
    ///
    /// ```
    /// use safety::{
    ///     Dataset, FeatureSet, LabelMapping, Outcome, Part, Split, SplitData, SplitReaders,
    /// };
    /// let runs = "seed,safety_margin,eta,tau,collisions\n\
    ///             0,0.1,0.5,0.5,1\n1,0.2,0.5,0.5,0\n2,0.3,0.5,0.5,0\n3,0.4,0.5,0.5,0\n";
    /// let dataset = Dataset::from_reader("runs.csv", runs.as_bytes()).unwrap();
    /// let readers = SplitReaders {
    ///     dir: "mem".into(),
    ///     train: "SafetyMargin,Eta,Tau\n0.1,0.5,0.5\n0.3,0.5,0.5\n".as_bytes(),
    ///     test: "SafetyMargin,Eta,Tau\n0.4,0.5,0.5\n".as_bytes(),
    ///     calib: "SafetyMargin,Eta,Tau\n0.2,0.5,0.5\n".as_bytes(),
    ///     run_indices: None,
    /// };
    /// let split = Split::from_readers(readers, &dataset).unwrap();
    /// let data = SplitData::new(
    ///     &dataset,
    ///     &split,
    ///     FeatureSet::Behavior,
    ///     Outcome::Safe,
    ///     LabelMapping::Correct,
    /// )
    /// .unwrap();
    /// // Train: run 0 collided (-1), run 2 did not (+1). Test: run 3 only, safe.
    /// assert!(data.require_both_classes(Part::Train).is_ok());
    /// assert_eq!(
    ///     data.require_both_classes(Part::Test)
    ///         .unwrap_err()
    ///         .to_string(),
    ///     "split part `test` has a single class (safe: all +1 (no collision)); need both classes"
    /// );
    /// ```
    pub fn require_both_classes(&self, part: Part) -> Result<()> {
        let d = self.part(part);
        let pos = d.n_positive();
        if pos == 0 || pos == d.len() {
            return Err(Error::SingleClass {
                part: part.name().into(),
                label: self.label.name().into(),
                class: if pos == 0 {
                    format!("-1 ({})", self.label.bad_outcome())
                } else {
                    format!("+1 (no {})", self.label.bad_outcome())
                },
            });
        }
        Ok(())
    }
}
