//! Splits read from the paper's split files (`train.csv`, `test.csv`, `calib.csv` and the optional
//! run-index map), matched back to the dataset's rows.

use super::*;

impl Split {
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
