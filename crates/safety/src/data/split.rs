//! Train / test / calibration splits: the paper's 40 % / 10 % / 50 %, drawn from a seed (optionally
//! stratified by label) or read from the paper's split files.

use super::dataset::Dataset;
use super::table::RawTable;
use crate::error::{Error, Result};
use rand::{Rng, SeedableRng};
use rand_pcg::Pcg64Mcg;
use std::collections::HashMap;
use std::io::Read;
use std::path::{Path, PathBuf};
use vocab::{Feature, FeatureSet};

mod files;

/// Fraction of the runs used to train the SVM.
pub const TRAIN_FRACTION: f64 = 0.4;
/// Fraction of the runs held out as the test set.
pub const TEST_FRACTION: f64 = 0.1;
/// Name of the optional file that maps split rows to run indices (columns
/// `split,row_in_split_csv,run_index`).
pub const RUN_INDEX_FILE: &str = "split_run_indices.csv";

/// One of the three parts of a split.
///
/// ```
/// use safety::Part;
/// let names: Vec<&str> = Part::ALL.iter().map(|p| p.name()).collect();
/// assert_eq!(names, ["train", "test", "calib"]);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Part {
    /// Fits the SVM (40 % of the runs).
    Train,
    /// Evaluates the regions (10 %).
    Test,
    /// Calibrates the PS / CP thresholds (50 %).
    Calib,
}

impl Part {
    /// The three parts, in the order of the paper's permutation (train, test, calibration).
    pub const ALL: [Part; 3] = [Part::Train, Part::Test, Part::Calib];

    /// `train`, `test` or `calib` (also the `split` value in `split_run_indices.csv`).
    ///
    /// ```
    /// assert_eq!(safety::Part::Calib.name(), "calib");
    /// ```
    pub fn name(self) -> &'static str {
        match self {
            Part::Train => "train",
            Part::Test => "test",
            Part::Calib => "calib",
        }
    }

    /// The paper's file name of this part (`train.csv`, ...).
    ///
    /// ```
    /// assert_eq!(safety::Part::Train.file_name(), "train.csv");
    /// ```
    pub fn file_name(self) -> String {
        format!("{}.csv", self.name())
    }

    fn index(self) -> usize {
        self as usize
    }
}

/// How a split was made.
///
/// ```
/// use safety::{Split, SplitOrigin};
/// let split = Split::random(100, 7, None).unwrap();
/// assert_eq!(
///     split.origin,
///     SplitOrigin::Random {
///         seed: 7,
///         stratified: false
///     }
/// );
/// ```
#[derive(Debug, Clone, PartialEq)]
pub enum SplitOrigin {
    /// A seeded permutation (PCG64-MCG seeded with `seed`), per class if `stratified`.
    Random {
        /// The PCG64-MCG seed.
        seed: u64,
        /// Whether each class was permuted and split separately.
        stratified: bool,
    },
    /// Read from `train.csv`, `test.csv`, `calib.csv` in `dir`.
    Files {
        /// The folder (for [`Split::from_readers`], the name given for it).
        dir: PathBuf,
    },
}

/// One row of a split file: the feature values it carries and its `output` count.
#[derive(Debug, Clone)]
struct FileRow {
    values: Vec<(Feature, f64)>,
    output: Option<f64>,
}

/// A split file as read: its path, the line of each row and the row contents.
#[derive(Debug, Clone)]
struct SplitFile {
    path: PathBuf,
    lines: Vec<u64>,
    rows: Vec<FileRow>,
}

/// The inputs of [`Split::from_readers`]: the contents of the three split files and of the optional
/// `split_run_indices.csv`.
///
/// ```
/// use safety::{Dataset, Split, SplitReaders};
/// // Four runs with the same parameters: only split_run_indices.csv can tell them apart.
/// let runs = "seed,safety_margin,eta,tau\n\
///             10,0.1,0.5,0.5\n11,0.1,0.5,0.5\n12,0.1,0.5,0.5\n13,0.1,0.5,0.5\n";
/// let dataset = Dataset::from_reader("runs.csv", runs.as_bytes()).unwrap();
/// let readers = SplitReaders {
///     dir: "mem".into(),
///     train: "output\n0\n1\n".as_bytes(),
///     test: "output\n0\n".as_bytes(),
///     calib: "output\n0\n".as_bytes(),
///     run_indices: Some(
///         "split,row_in_split_csv,run_index\ntrain,0,12\ntrain,1,10\ntest,0,13\ncalib,0,11\n"
///             .as_bytes(),
///     ),
/// };
/// let split = Split::from_readers(readers, &dataset).unwrap();
/// // Dataset rows of runs 12 and 10, in file order; then runs 13 and 11.
/// assert_eq!(
///     (split.train, split.test, split.calib),
///     (vec![2, 0], vec![3], vec![1])
/// );
/// ```
#[derive(Debug)]
pub struct SplitReaders<R> {
    /// The folder the files stand for: messages name `<dir>/train.csv` etc., and the split's
    /// origin is `SplitOrigin::Files { dir }`.
    pub dir: PathBuf,
    /// `train.csv`.
    pub train: R,
    /// `test.csv`.
    pub test: R,
    /// `calib.csv`.
    pub calib: R,
    /// `split_run_indices.csv`, if there is one (else rows are matched by parameter values).
    pub run_indices: Option<R>,
}

/// A split of a dataset's rows into train, test and calibration parts (dataset row numbers).
///
/// ```
/// use safety::Split;
/// let split = Split::random(50, 3, None).unwrap();
/// // 40 / 10 / 50 % of 50 rows: 20, 5, 25; together the parts hold every row once.
/// assert_eq!(
///     (split.train.len(), split.test.len(), split.calib.len()),
///     (20, 5, 25)
/// );
/// let mut all = [split.train, split.test, split.calib].concat();
/// all.sort_unstable();
/// assert_eq!(all, (0..50).collect::<Vec<usize>>());
/// ```
#[derive(Debug, Clone)]
pub struct Split {
    /// Dataset rows of the training part.
    pub train: Vec<usize>,
    /// Dataset rows of the test part.
    pub test: Vec<usize>,
    /// Dataset rows of the calibration part.
    pub calib: Vec<usize>,
    /// How the split was made.
    pub origin: SplitOrigin,
    files: Option<[SplitFile; 3]>,
}

impl Split {
    /// Dataset rows of `part`.
    ///
    /// ```
    /// use safety::{Part, Split};
    /// let split = Split::random(20, 1, None).unwrap();
    /// assert_eq!(split.rows(Part::Test), split.test.as_slice());
    /// assert_eq!(split.rows(Part::Test).len(), 2); // floor(20 * 0.1)
    /// ```
    pub fn rows(&self, part: Part) -> &[usize] {
        match part {
            Part::Train => &self.train,
            Part::Test => &self.test,
            Part::Calib => &self.calib,
        }
    }

    /// The paper's proportions (40 / 10 / 50 %) from a seeded permutation of `n` rows. With
    /// `stratify` (one ±1 label per row) each class is split separately in those proportions. Each
    /// part is returned in increasing row order. Output depends only on `n`, `seed` and labels.
    ///
    /// ```
    /// use safety::Split;
    /// let split = Split::random(1000, 7, None).unwrap();
    /// assert_eq!((split.train.len(), split.test.len(), split.calib.len()), (400, 100, 500));
    /// assert_eq!(split.train, Split::random(1000, 7, None).unwrap().train);
    /// assert!(Split::random(3, 7, None).is_err()); // no test row
    /// ```
    pub fn random(n: usize, seed: u64, stratify: Option<&[i8]>) -> Result<Split> {
        let mut rng = Pcg64Mcg::seed_from_u64(seed);
        let groups: Vec<Vec<usize>> = match stratify {
            None => vec![(0..n).collect()],
            Some(y) => {
                if y.len() != n {
                    return Err(Error::Parameter {
                        name: "stratify labels".into(),
                        value: y.len().to_string(),
                        expected: format!("one label per row ({n})"),
                    });
                }
                [-1i8, 1]
                    .iter()
                    .map(|&c| (0..n).filter(|&i| y[i] == c).collect())
                    .collect()
            }
        };
        let (mut train, mut test, mut calib) = (Vec::new(), Vec::new(), Vec::new());
        for mut group in groups {
            shuffle(&mut group, &mut rng);
            let m = group.len();
            let n_train = (m as f64 * TRAIN_FRACTION).floor() as usize;
            let n_test = (m as f64 * TEST_FRACTION).floor() as usize;
            train.extend_from_slice(&group[..n_train]);
            test.extend_from_slice(&group[n_train..n_train + n_test]);
            calib.extend_from_slice(&group[n_train + n_test..]);
        }
        for (part, rows) in [
            (Part::Train, &train),
            (Part::Test, &test),
            (Part::Calib, &calib),
        ] {
            if rows.is_empty() {
                return Err(Error::EmptyPart {
                    part: part.name().into(),
                    context: format!("{n} rows are too few for a 40/10/50 split"),
                });
            }
        }
        train.sort_unstable();
        test.sort_unstable();
        calib.sort_unstable();
        Ok(Split {
            train,
            test,
            calib,
            origin: SplitOrigin::Random {
                seed,
                stratified: stratify.is_some(),
            },
            files: None,
        })
    }

    /// The value of `f` in row `i` of `part`'s split file, if the split was read from files that
    /// have that column.
    ///
    /// ```
    /// # use safety::{Dataset, Feature, Part, Split, SplitReaders};
    /// # let runs = "seed,safety_margin,eta,tau\n\
    /// #             0,0.1,0.5,0.5\n1,0.2,0.5,0.5\n2,0.3,0.5,0.5\n3,0.4,0.5,0.5\n";
    /// # let dataset = Dataset::from_reader("runs.csv", runs.as_bytes()).unwrap();
    /// let readers = SplitReaders {
    ///     dir: "mem".into(),
    ///     train: "SafetyMargin,Eta,Tau\n0.1,0.5,0.5\n0.3,0.5,0.5\n".as_bytes(),
    ///     test: "SafetyMargin,Eta,Tau\n0.4,0.5,0.5\n".as_bytes(),
    ///     calib: "SafetyMargin,Eta,Tau\n0.2,0.5,0.5\n".as_bytes(),
    ///     run_indices: None,
    /// };
    /// let split = Split::from_readers(readers, &dataset).unwrap();
    /// assert_eq!(
    ///     split.file_value(Part::Train, 1, Feature::SafetyMargin),
    ///     Some(0.3)
    /// );
    /// assert_eq!(split.file_value(Part::Train, 1, Feature::MeanEntropy), None); // no such column
    /// assert_eq!(
    ///     Split::random(20, 1, None)
    ///         .unwrap()
    ///         .file_value(Part::Train, 0, Feature::Eta),
    ///     None
    /// );
    /// ```
    pub fn file_value(&self, part: Part, i: usize, f: Feature) -> Option<f64> {
        self.files.as_ref()?[part.index()].rows[i]
            .values
            .iter()
            .find(|(g, _)| *g == f)
            .map(|(_, v)| *v)
    }

    /// The `output` count of row `i` of `part`'s split file, if any.
    ///
    /// ```
    /// # use safety::{Dataset, Part, Split, SplitReaders};
    /// # let runs = "seed,safety_margin,eta,tau\n\
    /// #             0,0.1,0.5,0.5\n1,0.2,0.5,0.5\n2,0.3,0.5,0.5\n3,0.4,0.5,0.5\n";
    /// # let dataset = Dataset::from_reader("runs.csv", runs.as_bytes()).unwrap();
    /// let readers = SplitReaders {
    ///     dir: "mem".into(),
    ///     train: "SafetyMargin,Eta,Tau,output\n0.1,0.5,0.5,2\n0.3,0.5,0.5,0\n".as_bytes(),
    ///     test: "SafetyMargin,Eta,Tau,output\n0.4,0.5,0.5,0\n".as_bytes(),
    ///     calib: "SafetyMargin,Eta,Tau\n0.2,0.5,0.5\n".as_bytes(),
    ///     run_indices: None,
    /// };
    /// let split = Split::from_readers(readers, &dataset).unwrap();
    /// assert_eq!(split.file_output(Part::Train, 0), Some(2.0));
    /// assert_eq!(split.file_output(Part::Calib, 0), None); // calib.csv has no `output`
    /// ```
    pub fn file_output(&self, part: Part, i: usize) -> Option<f64> {
        self.files.as_ref()?[part.index()].rows[i].output
    }

    /// The split file of `part` and the line of its row `i`, if the split was read from files.
    ///
    /// ```
    /// # use safety::{Dataset, Part, Split, SplitReaders};
    /// # use std::path::Path;
    /// # let runs = "seed,safety_margin,eta,tau\n\
    /// #             0,0.1,0.5,0.5\n1,0.2,0.5,0.5\n2,0.3,0.5,0.5\n3,0.4,0.5,0.5\n";
    /// # let dataset = Dataset::from_reader("runs.csv", runs.as_bytes()).unwrap();
    /// let readers = SplitReaders {
    ///     dir: "mem".into(),
    ///     train: "SafetyMargin,Eta,Tau\n0.1,0.5,0.5\n0.3,0.5,0.5\n".as_bytes(),
    ///     test: "SafetyMargin,Eta,Tau\n0.4,0.5,0.5\n".as_bytes(),
    ///     calib: "SafetyMargin,Eta,Tau\n0.2,0.5,0.5\n".as_bytes(),
    ///     run_indices: None,
    /// };
    /// let split = Split::from_readers(readers, &dataset).unwrap();
    /// // Row 1 of train.csv is on line 3 (the header is line 1).
    /// assert_eq!(
    ///     split.file_location(Part::Train, 1),
    ///     Some((Path::new("mem/train.csv"), 3))
    /// );
    /// ```
    pub fn file_location(&self, part: Part, i: usize) -> Option<(&Path, u64)> {
        let file = &self.files.as_ref()?[part.index()];
        Some((file.path.as_path(), file.lines[i]))
    }

    /// True when every split file has an `output` column.
    ///
    /// ```
    /// # use safety::{Dataset, Split, SplitReaders};
    /// # let runs = "seed,safety_margin,eta,tau\n\
    /// #             0,0.1,0.5,0.5\n1,0.2,0.5,0.5\n2,0.3,0.5,0.5\n3,0.4,0.5,0.5\n";
    /// # let dataset = Dataset::from_reader("runs.csv", runs.as_bytes()).unwrap();
    /// let readers = SplitReaders {
    ///     dir: "mem".into(),
    ///     train: "SafetyMargin,Eta,Tau,output\n0.1,0.5,0.5,2\n0.3,0.5,0.5,0\n".as_bytes(),
    ///     test: "SafetyMargin,Eta,Tau,output\n0.4,0.5,0.5,0\n".as_bytes(),
    ///     calib: "SafetyMargin,Eta,Tau,output\n0.2,0.5,0.5,1\n".as_bytes(),
    ///     run_indices: None,
    /// };
    /// assert!(
    ///     Split::from_readers(readers, &dataset)
    ///         .unwrap()
    ///         .has_file_output()
    /// );
    /// assert!(!Split::random(20, 1, None).unwrap().has_file_output()); // not read from files
    /// ```
    pub fn has_file_output(&self) -> bool {
        self.files.as_ref().is_some_and(|f| {
            f.iter()
                .all(|file| file.rows.iter().all(|r| r.output.is_some()))
        })
    }
}

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-9 * a.abs().max(b.abs()).max(1.0)
}

/// Fisher-Yates shuffle with an unbiased bounded draw (Lemire's multiply-and-reject), so the
/// permutation depends only on the PCG stream, not on `rand`'s distribution code.
fn shuffle(v: &mut [usize], rng: &mut Pcg64Mcg) {
    for i in (1..v.len()).rev() {
        let j = below(rng, i as u64 + 1) as usize;
        v.swap(i, j);
    }
}

fn below(rng: &mut Pcg64Mcg, n: u64) -> u64 {
    let threshold = n.wrapping_neg() % n;
    loop {
        let m = (rng.next_u64() as u128) * (n as u128);
        if (m as u64) >= threshold {
            return (m >> 64) as u64;
        }
    }
}
