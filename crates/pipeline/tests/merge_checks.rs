//! `merge_dirs` on real shard directories: the streamed merge equals the unsharded run byte for
//! byte (runs.csv and runs.parquet), and each broken set of shards is refused as bad input,
//! naming the problem, with nothing written.

use pipeline::runs::*;
use pipeline::sweep::{Manifest, ShardSpec, merge_dirs, sha256_hex};
use std::path::{Path, PathBuf};

fn sweep(experiment: &Experiment, shard: ShardSpec, out: &Path) {
    let req = SweepRequest {
        experiment,
        semantics: navsim::Semantics::default(),
        shard,
        out,
        force: false,
        positions: None,
    };
    run_sweep(&req, &pipeline::Silent).unwrap();
}

fn copy_dir(from: &Path, to: &Path) {
    std::fs::create_dir_all(to).unwrap();
    for e in std::fs::read_dir(from).unwrap() {
        let e = e.unwrap();
        std::fs::copy(e.path(), to.join(e.file_name())).unwrap();
    }
}

#[test]
fn merge_streams_to_the_unsharded_tables_and_refuses_broken_shards() {
    let tmp = tempfile::tempdir().unwrap();
    let over = Overrides {
        runs: Some(7),
        steps: Some(10),
        ..Default::default()
    };
    let experiment = load_experiment(&ConfigSource::Preset(Preset::Collision), over).unwrap();
    let whole = tmp.path().join("whole");
    sweep(&experiment, ShardSpec::WHOLE, &whole);
    let shards: Vec<PathBuf> = (1..=3)
        .map(|i| {
            let d = tmp.path().join(format!("s{i}"));
            sweep(&experiment, ShardSpec { index: i, count: 3 }, &d);
            d
        })
        .collect();
    let merged = tmp.path().join("merged");
    merge_dirs(
        &[shards[2].clone(), shards[0].clone(), shards[1].clone()],
        &merged,
        false,
    )
    .unwrap();
    for f in ["runs.csv", "runs.parquet"] {
        assert_eq!(
            std::fs::read(merged.join(f)).unwrap(),
            std::fs::read(whole.join(f)).unwrap(),
            "{f}"
        );
    }

    let refused = |inputs: &[PathBuf], want: &str| {
        let out = tmp.path().join("refused");
        let e = merge_dirs(inputs, &out, false).unwrap_err();
        assert!(e.is_bad_input() && e.to_string().contains(want), "{e}");
        assert!(!out.exists(), "{want}: nothing is written");
    };
    // A shard given twice overlaps; one left out leaves a gap.
    refused(
        &[
            shards[0].clone(),
            shards[1].clone(),
            shards[1].clone(),
            shards[2].clone(),
        ],
        "overlap another shard",
    );
    refused(&[shards[0].clone(), shards[2].clone()], "are missing");
    // A shard whose runs.csv was edited after it was finished.
    let edited = tmp.path().join("edited");
    copy_dir(&shards[1], &edited);
    let csv = std::fs::read_to_string(edited.join("runs.csv")).unwrap();
    std::fs::write(edited.join("runs.csv"), csv.replacen(",10,", ",11,", 1)).unwrap();
    refused(
        &[shards[0].clone(), edited.clone(), shards[2].clone()],
        "checksum does not match its manifest",
    );
    // Columns that differ, with a manifest made to match (the checksum alone does not catch it).
    let renamed = tmp.path().join("renamed");
    copy_dir(&shards[1], &renamed);
    let text = csv.replacen("mean_entropy", "mean_entropy2", 1);
    std::fs::write(renamed.join("runs.csv"), &text).unwrap();
    let mut m = Manifest::load(&renamed).unwrap().unwrap();
    m.runs_csv_sha256 = Some(sha256_hex(text.as_bytes()));
    m.save(&renamed).unwrap();
    refused(
        &[shards[0].clone(), renamed, shards[2].clone()],
        "columns differ from the other shards",
    );
}
