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

    /// Reads the paper's split files `train.csv`, `test.csv`, `calib.csv` from `dir` and matches
    /// each row to a dataset row: through `split_run_indices.csv` when present, else by the
    /// (SafetyMargin, Eta, Tau) values, which are unique per run. Every value a split row shares
    /// with the dataset must agree (relative tolerance 1e-9); a run may appear only once.
    ///
    /// ```
    /// use safety::{Dataset, Split, SplitOrigin};
    /// let dir =
    ///     std::env::temp_dir().join(format!("safety-doc-split-from-dir-{}", std::process::id()));
    /// std::fs::create_dir_all(&dir).unwrap();
    /// let runs = "seed,safety_margin,eta,tau\n\
    ///             0,0.1,0.5,0.5\n1,0.2,0.5,0.5\n2,0.3,0.5,0.5\n3,0.4,0.5,0.5\n";
    /// let dataset = Dataset::from_reader("runs.csv", runs.as_bytes()).unwrap();
    /// for (file, margins) in [
    ///     ("train.csv", "0.1,0.5,0.5\n0.3,0.5,0.5\n"),
    ///     ("test.csv", "0.4,0.5,0.5\n"),
    ///     ("calib.csv", "0.2,0.5,0.5\n"),
    /// ] {
    ///     std::fs::write(dir.join(file), format!("SafetyMargin,Eta,Tau\n{margins}")).unwrap();
    /// }
    /// // No split_run_indices.csv: rows are matched by (SafetyMargin, Eta, Tau).
    /// let split = Split::from_dir(&dir, &dataset).unwrap();
    /// assert_eq!(
    ///     (split.train, split.test, split.calib),
    ///     (vec![0, 2], vec![3], vec![1])
    /// );
    /// assert_eq!(split.origin, SplitOrigin::Files { dir: dir.clone() });
    /// std::fs::remove_dir_all(&dir).unwrap();
    /// ```
    pub fn from_dir(dir: &Path, dataset: &Dataset) -> Result<Split> {
        let map_path = dir.join(RUN_INDEX_FILE);
        let run_map = if map_path.exists() {
            Some(RawTable::read(&map_path)?)
        } else {
            None
        };
        Split::from_tables(dir, dataset, run_map, |_, path| RawTable::read(path))
    }

    /// [`Split::from_dir`] from readers: the same matching and checks, with `readers.dir` standing
    /// for the folder in messages (`<dir>/train.csv:3: ...`) and in [`SplitOrigin::Files`].
    ///
    /// ```
    /// use safety::{Dataset, Split, SplitReaders};
    /// let runs = "seed,safety_margin,eta,tau,collisions\n\
    ///             0,0.1,0.5,0.5,1\n1,0.2,0.5,0.5,0\n2,0.3,0.5,0.5,0\n3,0.4,0.5,0.5,0\n";
    /// let dataset = Dataset::from_reader("runs.csv", runs.as_bytes()).unwrap();
    /// let split = Split::from_readers(
    ///     SplitReaders {
    ///         dir: "mem".into(),
    ///         train: "SafetyMargin,Eta,Tau\n0.1,0.5,0.5\n0.3,0.5,0.5\n".as_bytes(),
    ///         test: "SafetyMargin,Eta,Tau\n0.4,0.5,0.5\n".as_bytes(),
    ///         calib: "SafetyMargin,Eta,Tau\n0.2,0.5,0.5\n".as_bytes(),
    ///         run_indices: None, // rows are matched by (SafetyMargin, Eta, Tau)
    ///     },
    ///     &dataset,
    /// )
    /// .unwrap();
    /// assert_eq!((split.train, split.test, split.calib), (vec![0, 2], vec![3], vec![1]));
    /// ```
    pub fn from_readers<R: Read>(readers: SplitReaders<R>, dataset: &Dataset) -> Result<Split> {
        let SplitReaders {
            dir,
            train,
            test,
            calib,
            run_indices,
        } = readers;
        let run_map = run_indices
            .map(|r| RawTable::from_reader(&dir.join(RUN_INDEX_FILE), r))
            .transpose()?;
        let mut parts = [Some(train), Some(test), Some(calib)];
        Split::from_tables(&dir, dataset, run_map, |part, path| {
            let reader = parts[part.index()].take().expect("each part is read once");
            RawTable::from_reader(path, reader)
        })
    }

    /// Matches the split files to `dataset`; `read_part(part, name)` reads the file of each part,
    /// once, in [`Part::ALL`] order.
    fn from_tables(
        dir: &Path,
        dataset: &Dataset,
        run_map: Option<RawTable>,
        mut read_part: impl FnMut(Part, &Path) -> Result<RawTable>,
    ) -> Result<Split> {
        let run_map = run_map.as_ref().map(parse_run_map).transpose()?;
        let matcher = ParamMatcher::new(dataset);
        let mut rows_by_part: [Vec<usize>; 3] = Default::default();
        let mut files: Vec<SplitFile> = Vec::new();
        let mut used: HashMap<usize, (PathBuf, u64)> = HashMap::new();
        for part in Part::ALL {
            let path = dir.join(part.file_name());
            let table = read_part(part, &path)?;
            let mut cols: Vec<(Feature, usize, Vec<f64>)> = Vec::new();
            for (j, name) in table.header.iter().enumerate() {
                if let Some(f) = Feature::from_column(name) {
                    cols.push((f, j, table.float_column(j)?));
                }
            }
            let output = match table.column_index("output") {
                Some(j) => Some(table.count_column(j)?),
                None => None,
            };
            let mut rows = Vec::with_capacity(table.rows.len());
            let mut file_rows = Vec::with_capacity(table.rows.len());
            for (i, &line) in table.lines.iter().enumerate() {
                let values: Vec<(Feature, f64)> = cols.iter().map(|(f, _, v)| (*f, v[i])).collect();
                let row = match &run_map {
                    Some(map) => {
                        let run = *map.get(&(part.name().to_string(), i)).ok_or_else(|| {
                            Error::SplitMismatch {
                                path: path.clone(),
                                line,
                                message: format!(
                                    "no entry ({}, {i}) in {}",
                                    part.name(),
                                    dir.join(RUN_INDEX_FILE).display()
                                ),
                            }
                        })?;
                        dataset
                            .row_of_run(run)
                            .ok_or_else(|| Error::SplitMismatch {
                                path: path.clone(),
                                line,
                                message: format!(
                                    "run {run} (from {RUN_INDEX_FILE}) is not in {}",
                                    dataset.path.display()
                                ),
                            })?
                    }
                    None => matcher
                        .find(&values)
                        .map_err(|message| Error::SplitMismatch {
                            path: path.clone(),
                            line,
                            message,
                        })?,
                };
                for (&(f, v), &(_, j, _)) in values.iter().zip(&cols) {
                    if let Some(col) = dataset.column(f) {
                        let d = col[row];
                        if !(close(v, d) || v.is_nan() && d.is_nan()) {
                            return Err(Error::SplitMismatch {
                                path: path.clone(),
                                line,
                                message: format!(
                                    "column `{}` = {v} but {}:{} has {d}",
                                    table.header[j],
                                    dataset.path.display(),
                                    dataset.line(row)
                                ),
                            });
                        }
                    }
                }
                if let Some((p, l)) = used.insert(row, (path.clone(), line)) {
                    return Err(Error::SplitMismatch {
                        path: path.clone(),
                        line,
                        message: format!(
                            "run {} is also in {}:{l}",
                            dataset.run_ids[row],
                            p.display()
                        ),
                    });
                }
                rows.push(row);
                file_rows.push(FileRow {
                    values,
                    output: output.as_ref().map(|o| o[i]),
                });
            }
            rows_by_part[part.index()] = rows;
            files.push(SplitFile {
                path,
                lines: table.lines.clone(),
                rows: file_rows,
            });
        }
        let [train, test, calib] = rows_by_part;
        let files: [SplitFile; 3] = files.try_into().expect("three parts were read");
        Ok(Split {
            train,
            test,
            calib,
            origin: SplitOrigin::Files {
                dir: dir.to_path_buf(),
            },
            files: Some(files),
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

fn parse_run_map(table: &RawTable) -> Result<HashMap<(String, usize), u64>> {
    let path = table.path.as_path();
    let cols = [
        table.require_column("split", "split name")?,
        table.require_column("row_in_split_csv", "row of the split file")?,
        table.require_column("run_index", "run index")?,
    ];
    let mut map = HashMap::new();
    for (row, &line) in table.rows.iter().zip(&table.lines) {
        let parse = |j: usize| -> Result<u64> {
            row[cols[j]].parse::<u64>().map_err(|_| Error::BadValue {
                path: path.to_path_buf(),
                line,
                column: table.header[cols[j]].clone(),
                message: format!("`{}` is not a non-negative integer", row[cols[j]]),
            })
        };
        map.insert((row[cols[0]].clone(), parse(1)? as usize), parse(2)?);
    }
    Ok(map)
}

/// Finds the dataset row whose (safety margin, eta, tau) equal a split row's.
struct ParamMatcher<'a> {
    dataset: &'a Dataset,
    by_eta: Vec<(f64, usize)>,
}

impl<'a> ParamMatcher<'a> {
    fn new(dataset: &'a Dataset) -> Self {
        let eta = dataset.column(Feature::Eta).unwrap_or(&[]);
        let mut by_eta: Vec<(f64, usize)> = eta
            .iter()
            .enumerate()
            .filter(|(_, v)| v.is_finite())
            .map(|(i, &v)| (v, i))
            .collect();
        by_eta.sort_by(|a, b| a.0.total_cmp(&b.0));
        ParamMatcher { dataset, by_eta }
    }

    fn find(&self, values: &[(Feature, f64)]) -> std::result::Result<usize, String> {
        let get = |f: Feature| values.iter().find(|(g, _)| *g == f).map(|(_, v)| *v);
        let params = FeatureSet::Behavior.features();
        let wanted: Vec<f64> = params
            .iter()
            .map(|&f| get(f))
            .collect::<Option<_>>()
            .ok_or_else(|| {
                format!(
                    "cannot match the row to the dataset: no {RUN_INDEX_FILE} and the split file lacks \
                     one of SafetyMargin, Eta, Tau"
                )
            })?;
        let eta = wanted[1];
        let start = self.by_eta.partition_point(|(v, _)| *v < eta - 1e-9);
        let mut found = None;
        for &(v, row) in &self.by_eta[start..] {
            if v > eta + 1e-9 {
                break;
            }
            let all = params
                .iter()
                .zip(&wanted)
                .all(|(&f, &w)| self.dataset.column(f).is_some_and(|c| close(c[row], w)));
            if all {
                if found.is_some() {
                    return Err(format!(
                        "(SafetyMargin, Eta, Tau) = ({}, {}, {}) matches more than one run of {}; \
                         add {RUN_INDEX_FILE}",
                        wanted[0],
                        wanted[1],
                        wanted[2],
                        self.dataset.path.display()
                    ));
                }
                found = Some(row);
            }
        }
        found.ok_or_else(|| {
            format!(
                "no run of {} has (SafetyMargin, Eta, Tau) = ({}, {}, {})",
                self.dataset.path.display(),
                wanted[0],
                wanted[1],
                wanted[2]
            )
        })
    }
}
