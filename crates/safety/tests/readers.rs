//! The reader-based loaders give exactly what the path-based ones give, errors included.

use safety::{
    Dataset, Feature, FeatureSet, LabelMapping, Outcome, Part, Split, SplitOrigin, SplitReaders,
    load_paper_model, load_paper_model_from_readers,
};
use std::fs::File;
use std::path::{Path, PathBuf};

fn exp(name: &str) -> PathBuf {
    testkit::reference(&format!("paper-data/repo_csv/{name}"))
}

fn same_dataset(a: &Dataset, b: &Dataset) {
    assert_eq!(a.path, b.path);
    assert_eq!(a.format, b.format);
    assert_eq!(a.run_ids, b.run_ids);
    for f in Feature::ALL {
        let bits = |d: &Dataset| {
            d.column(f)
                .map(|c| c.iter().map(|v| v.to_bits()).collect::<Vec<_>>())
        };
        assert_eq!(bits(a), bits(b), "{f:?}");
    }
    let rows: Vec<usize> = (0..a.len()).collect();
    for label in Outcome::ALL {
        let y = |d: &Dataset| d.labels(label, LabelMapping::Correct, &rows).ok();
        assert_eq!(y(a), y(b), "{label:?}");
    }
}

#[test]
fn dataset_from_reader_equals_load() {
    let path = exp("ExpTopologicalDeadlock").join("dataset.csv");
    let loaded = Dataset::load(&path).unwrap();
    let read = Dataset::from_reader(&path, File::open(&path).unwrap()).unwrap();
    same_dataset(&loaded, &read);
}

#[test]
fn reader_errors_read_like_path_errors() {
    let dir = testkit::temp_dir("readers-errors");
    let text = "seed,safety_margin,eta,tau,collisions\n0,0.1,0.5,0.5,0\n1,0.2,x,0.5,1\n";
    let path = dir.join("runs.csv");
    std::fs::write(&path, text).unwrap();
    let by_path = Dataset::load(&path).unwrap_err().to_string();
    let by_reader = Dataset::from_reader(&path, text.as_bytes())
        .unwrap_err()
        .to_string();
    assert_eq!(by_path, by_reader);
    assert!(
        by_reader.contains("runs.csv:3: column `eta`"),
        "{by_reader}"
    );
    let named = Dataset::from_reader("memory", "seed\n".as_bytes())
        .unwrap_err()
        .to_string();
    assert_eq!(named, "memory: no data rows");
}

#[test]
fn split_from_readers_equals_from_dir() {
    let dir = exp("ExpTopologicalCollision");
    let ds = Dataset::load(&dir.join("dataset.csv")).unwrap();
    let by_dir = Split::from_dir(&dir, &ds).unwrap();
    let open = |p: Part| File::open(dir.join(p.file_name())).unwrap();
    let by_readers = Split::from_readers(
        SplitReaders {
            dir: dir.clone(),
            train: open(Part::Train),
            test: open(Part::Test),
            calib: open(Part::Calib),
            run_indices: Some(File::open(dir.join(safety::split::RUN_INDEX_FILE)).unwrap()),
        },
        &ds,
    )
    .unwrap();
    for part in Part::ALL {
        assert_eq!(by_dir.rows(part), by_readers.rows(part), "{part:?}");
        for i in [0, by_dir.rows(part).len() - 1] {
            assert_eq!(
                by_dir.file_value(part, i, Feature::MeanEntropy),
                by_readers.file_value(part, i, Feature::MeanEntropy)
            );
            assert_eq!(
                by_dir.file_location(part, i),
                by_readers.file_location(part, i)
            );
        }
    }
    assert_eq!(by_readers.origin, SplitOrigin::Files { dir });
}

#[test]
fn split_reader_mismatch_names_the_part_under_dir() {
    let dir = exp("ExpBehaviorCollision");
    let ds = Dataset::load(&dir.join("dataset.csv")).unwrap();
    let row = "SafetyMargin,Eta,Tau\n0.5,0.5,0.123456\n";
    let err = Split::from_readers(
        SplitReaders {
            dir: PathBuf::from("mem"),
            train: row.as_bytes(),
            test: row.as_bytes(),
            calib: row.as_bytes(),
            run_indices: None,
        },
        &ds,
    )
    .unwrap_err()
    .to_string();
    assert!(
        err.starts_with(&format!(
            "{}:2: no run of",
            Path::new("mem/train.csv").display()
        )),
        "{err}"
    );
}

#[test]
fn paper_model_from_readers_equals_load() {
    let params =
        testkit::reference("paper-data/svm_models/ExpTopologicalCollision_svm_params.json");
    let alpha = params.with_file_name("ExpTopologicalCollision_train_alpha.csv");
    let loaded = load_paper_model(&params).unwrap();
    let read = load_paper_model_from_readers(
        &params,
        File::open(&params).unwrap(),
        &alpha,
        File::open(&alpha).unwrap(),
    )
    .unwrap();
    assert_eq!(loaded, read);
    assert_eq!(
        loaded.feature_names,
        FeatureSet::Topological
            .features()
            .iter()
            .map(|f| f.paper_name().unwrap().to_string())
            .collect::<Vec<_>>()
    );
}
