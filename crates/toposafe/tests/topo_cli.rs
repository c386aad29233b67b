//! `toposafe entropy` and `toposafe features` run as the built binary: outputs against gudhi
//! (`scripts/gudhi_ref.py`, venv `peers`) and the paper's fixtures, and a table of bad inputs
//! (exit code 2, one line naming file/line/column, no output written, no panic).

mod common;
use common::{toposafe, write};
use std::path::{Path, PathBuf};
use std::process::Output;

fn fixture(name: &str) -> PathBuf {
    testkit::reference(&format!("paper-data/fixtures/{name}"))
}

fn stdout(o: &Output) -> String {
    assert!(
        o.status.success(),
        "failed: {}",
        String::from_utf8_lossy(&o.stderr)
    );
    String::from_utf8(o.stdout.clone()).unwrap()
}

// Clouds in a non-contiguous order (cloud `a` appears again after `b`), one point, duplicates;
// reference: gudhi via scripts/gudhi_ref.py (paper's computation; NaN = 0/0 of a zero-length
// barcode, which we define as 0).
#[test]
fn entropy_matches_gudhi_and_keeps_first_appearance_order() {
    let dir = testkit::temp_dir("cli_entropy");
    let csv = "cloud,x,y\na,0,0\na,1.5,0.25\nb,3,3\na,-2,1\na,0.5,-0.75\nb,3,4\nb,3,3\nsolo,7,7\nb,-1,2\n";
    let path = write(&dir, "clouds.csv", csv.as_bytes());
    let p = path.to_str().unwrap();
    let peer = testkit::run_python("peers", "scripts/gudhi_ref.py", &["entropy", p]);
    let peer: Vec<Vec<String>> = peer
        .lines()
        .skip(1)
        .map(|l| l.split(',').map(String::from).collect())
        .collect();
    let out = stdout(&toposafe(&["entropy", "--points", p]));
    let mut lines = out.lines();
    assert_eq!(lines.next(), Some("cloud,n,entropy"));
    let ours: Vec<Vec<String>> = lines
        .map(|l| l.split(',').map(String::from).collect())
        .collect();
    assert_eq!(ours.len(), 3);
    for (o, g) in ours.iter().zip(&peer) {
        assert_eq!(o[0], g[0]);
        assert_eq!(o[1], g[1]);
        let (mine, theirs): (f64, f64) = (o[2].parse().unwrap(), g[4].parse().unwrap());
        if theirs.is_nan() {
            assert_eq!(o[2], "0");
        } else {
            assert!((mine - theirs).abs() <= 1e-12, "{mine} vs {theirs}");
        }
    }
    let rounded = stdout(&toposafe(&["entropy", "--points", p, "--round", "4"]));
    for (line, g) in rounded.lines().skip(1).zip(&peer) {
        let v = line.split(',').nth(2).unwrap();
        if g[7] != "nan" {
            assert_eq!(v.parse::<f64>().unwrap(), g[7].parse::<f64>().unwrap());
        }
    }
    let dropped = stdout(&toposafe(&[
        "entropy",
        "--points",
        p,
        "--infinite-bar",
        "drop",
    ]));
    for (line, g) in dropped.lines().skip(1).zip(&peer) {
        let v: f64 = line.split(',').nth(2).unwrap().parse().unwrap();
        let theirs: f64 = g[6].parse().unwrap();
        if !theirs.is_nan() {
            assert!((v - theirs).abs() <= 1e-12);
        }
    }
}

fn fixture_column(name: &str, col: usize) -> Vec<String> {
    std::fs::read_to_string(fixture(name))
        .unwrap()
        .lines()
        .skip(1)
        .map(|l| l.split(',').nth(col).unwrap().to_string())
        .collect()
}

// The paper's fixture (navground 0.2.2 run, matches dataset.csv): per-step 4-decimal entropies
// and the four statistics of summary.json, bit for bit.
#[test]
fn features_reproduce_paper_fixture() {
    let dir = testkit::temp_dir("cli_features");
    let pos = fixture("deadlock_run0_positions.csv");
    let out = dir.join("out");
    stdout(&toposafe(&[
        "features",
        "--positions",
        pos.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ]));
    let series = std::fs::read_to_string(out.join("entropy.csv")).unwrap();
    let mut lines = series.lines();
    assert_eq!(lines.next(), Some("step,entropy"));
    let want = fixture_column("deadlock_run0_entropy_per_step.csv", 4);
    let got: Vec<&str> = lines.collect();
    assert_eq!(got.len(), want.len());
    for (k, (g, w)) in got.iter().zip(&want).enumerate() {
        let (step, v) = g.split_once(',').unwrap();
        assert_eq!(step, k.to_string());
        assert_eq!(
            v.parse::<f64>().unwrap(),
            w.parse::<f64>().unwrap(),
            "step {k}"
        );
    }
    let summary = std::fs::read_to_string(out.join("summary.json")).unwrap();
    let reference = std::fs::read_to_string(fixture("deadlock_run0_summary.json")).unwrap();
    // Exact decimal text of the numbers (both sides print shortest round-trip floats).
    let num = |text: &str, key: &str| -> String {
        let start = text.find(&format!("\"{key}\":")).expect(key) + key.len() + 3;
        let rest = &text[start..];
        rest[..rest.find([',', '}', '\n']).unwrap()]
            .trim()
            .to_string()
    };
    assert_eq!(num(&summary, "steps"), "1204");
    for (ours, paper) in [
        ("mean_entropy", "meanEntropy"),
        ("median_entropy", "medianEntropy"),
        ("std_entropy", "stdsEntropy"),
        ("iqr_entropy", "iqrsEntropy"),
    ] {
        assert_eq!(num(&summary, ours), num(&reference, paper), "{ours}");
    }
    let json: serde_json::Value = serde_json::from_str(&summary).unwrap();
    for key in [
        "range_entropy",
        "p10_entropy",
        "p25_entropy",
        "p75_entropy",
        "p90_entropy",
        "kurtosis_entropy",
        "skewness_entropy",
        "acf1_entropy",
    ] {
        assert!(json[key].is_number(), "{key}");
    }
    // Without --out the same summary goes to stdout.
    let printed = stdout(&toposafe(&[
        "features",
        "--positions",
        pos.to_str().unwrap(),
    ]));
    assert_eq!(printed, summary);
}

/// Bad inputs: (command, file name, file bytes, substrings the one-line error must contain).
#[test]
fn bad_inputs_exit_2_with_one_line_error() {
    let dir = testkit::temp_dir("cli_bad");
    let cases: &[(&str, &str, &[u8], &[&str])] = &[
        ("entropy", "empty.csv", b"", &["empty.csv", "empty file"]),
        (
            "entropy",
            "header_only.csv",
            b"cloud,x,y\n",
            &["no data rows"],
        ),
        (
            "entropy",
            "missing_col.csv",
            b"cloud,x\na,1\n",
            &["line 1", "expected header `cloud,x,y`"],
        ),
        (
            "entropy",
            "extra_header.csv",
            b"cloud,x,y,z\na,1,2,3\n",
            &["line 1", "header"],
        ),
        (
            "entropy",
            "short_row.csv",
            b"cloud,x,y\na,1,2\nb,3\n",
            &["line 3", "expected 3 fields", "found 2"],
        ),
        (
            "entropy",
            "long_row.csv",
            b"cloud,x,y\na,1,2,9\n",
            &["line 2", "found 4"],
        ),
        (
            "entropy",
            "text.csv",
            b"cloud,x,y\na,1,2\na,one,2\n",
            &["line 3, column 2 (x)", "`one`"],
        ),
        (
            "entropy",
            "nan.csv",
            b"cloud,x,y\na,1,NaN\n",
            &["line 2, column 3 (y)", "finite"],
        ),
        (
            "entropy",
            "inf.csv",
            b"cloud,x,y\na,inf,1\n",
            &["line 2, column 2 (x)", "`inf`"],
        ),
        (
            "entropy",
            "empty_id.csv",
            b"cloud,x,y\n,1,1\n",
            &["line 2, column 1 (cloud)"],
        ),
        (
            "entropy",
            "latin1.csv",
            b"cloud,x,y\ncaf\xe9,1,2\n",
            &["line 2, column 1", "UTF-8"],
        ),
        (
            "features",
            "f_empty.csv",
            b"",
            &["f_empty.csv", "empty file"],
        ),
        (
            "features",
            "f_header.csv",
            b"step,agent,x\n0,0,1\n",
            &["line 1", "step,agent,x,y"],
        ),
        (
            "features",
            "f_extra.csv",
            b"step,agent,x,y\n0,0,1,2,3\n",
            &["line 2", "found 5"],
        ),
        (
            "features",
            "f_text.csv",
            b"step,agent,x,y\n0,0,1,2\n0,1,a,2\n",
            &["line 3, column 3 (x)"],
        ),
        (
            "features",
            "f_inf.csv",
            b"step,agent,x,y\n0,0,1,-inf\n",
            &["line 2, column 4 (y)"],
        ),
        (
            "features",
            "f_step.csv",
            b"step,agent,x,y\n-1,0,1,2\n",
            &["line 2, column 1 (step)", "integer"],
        ),
        (
            "features",
            "f_agent.csv",
            b"step,agent,x,y\n0,x,1,2\n",
            &["line 2, column 2 (agent)"],
        ),
        (
            "features",
            "f_missing_agent.csv",
            b"step,agent,x,y\n0,0,1,2\n0,1,2,2\n0,2,3,3\n1,0,1,2\n1,2,3,3\n",
            &["step 1 has no row for agent 1"],
        ),
        (
            "features",
            "f_missing_last.csv",
            b"step,agent,x,y\n0,0,1,2\n0,1,2,2\n1,0,1,2\n",
            &["step 1 has no row for agent 1"],
        ),
        (
            "features",
            "f_dup.csv",
            b"step,agent,x,y\n0,0,1,2\n0,1,2,2\n0,1,3,3\n",
            &["line 4", "duplicate row for step 0, agent 1", "line 3"],
        ),
        (
            "features",
            "f_gap.csv",
            b"step,agent,x,y\n0,0,1,2\n2,0,1,2\n",
            &["step 1 is missing"],
        ),
        (
            "features",
            "f_utf8.csv",
            b"step,agent,x,y\n0,0,1,\xff\n",
            &["line 2, column 4", "UTF-8"],
        ),
    ];
    for (cmd, name, bytes, needles) in cases {
        let path = write(&dir, name, bytes);
        let out_dir = dir.join(format!("out-{name}"));
        let flag = if *cmd == "entropy" {
            "--points"
        } else {
            "--positions"
        };
        let mut args = vec![*cmd, flag, path.to_str().unwrap()];
        if *cmd == "features" {
            args.extend(["--out", out_dir.to_str().unwrap()]);
        }
        let o = toposafe(&args);
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{name}: {err}");
        assert_eq!(err.lines().count(), 1, "{name}: {err}");
        assert!(err.starts_with("error: "), "{name}: {err}");
        assert!(!err.contains("internal error"), "{name}: {err}");
        for n in *needles {
            assert!(err.contains(n), "{name}: `{err}` lacks `{n}`");
        }
        assert!(o.stdout.is_empty(), "{name}: wrote to stdout");
        assert!(!out_dir.exists(), "{name}: wrote output");
    }
    let o = toposafe(&[
        "entropy",
        "--points",
        dir.join("nope.csv").to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("nope.csv"));
}

// A cloud id repeated non-contiguously is one cloud (hand check: {(0,0),(3,4)} -> ln 2 capped).
#[test]
fn noncontiguous_cloud_is_one_cloud() {
    let dir = testkit::temp_dir("cli_noncontig");
    let path = write(&dir, "c.csv", b"cloud,x,y\nk,0,0\nz,1,1\nk,3,4\n");
    let out = stdout(&toposafe(&["entropy", "--points", path.to_str().unwrap()]));
    assert_eq!(out, format!("cloud,n,entropy\nk,2,{}\nz,1,0\n", 2f64.ln()));
}

// Fixture's unrounded per-step column (gudhi + numpy sums, see docs/topology.md): `--no-round`
// reproduces it bit for bit; `--round 2` gives numpy's 2-decimal rounding of the same values.
#[test]
fn features_no_round_and_round_k() {
    let dir = testkit::temp_dir("cli_features_round");
    let pos = fixture("collision_run2_positions.csv");
    let want = fixture_column("collision_run2_entropy_per_step.csv", 3);
    let (raw, two) = (dir.join("raw"), dir.join("two"));
    let p = pos.to_str().unwrap();
    stdout(&toposafe(&[
        "features",
        "--positions",
        p,
        "--no-round",
        "--out",
        raw.to_str().unwrap(),
    ]));
    stdout(&toposafe(&[
        "features",
        "--positions",
        p,
        "--round",
        "2",
        "--out",
        two.to_str().unwrap(),
    ]));
    let read = |d: &Path| -> Vec<f64> {
        std::fs::read_to_string(d.join("entropy.csv"))
            .unwrap()
            .lines()
            .skip(1)
            .map(|l| l.split_once(',').unwrap().1.parse().unwrap())
            .collect()
    };
    let (raw, two) = (read(&raw), read(&two));
    assert_eq!(raw.len(), want.len());
    for (k, (r, w)) in raw.iter().zip(&want).enumerate() {
        let w: f64 = w.parse().unwrap();
        assert_eq!(r.to_bits(), w.to_bits(), "step {k}");
        // numpy: rint(x * 100) / 100
        assert_eq!(two[k], (w * 100.0).round_ties_even() / 100.0, "step {k}");
    }
    let o = toposafe(&["features", "--positions", p, "--round", "3", "--no-round"]);
    assert_eq!(
        o.status.code(),
        Some(2),
        "conflicting flags are a usage error"
    );
}

// A UTF-8 BOM, spaces around fields and CRLF line ends are accepted.
#[test]
fn bom_spaces_and_crlf_are_accepted() {
    let dir = testkit::temp_dir("cli_bom");
    let path = write(
        &dir,
        "c.csv",
        b"\xef\xbb\xbfcloud, x, y\r\nk, 0, 0\r\nk,3 ,4\r\n",
    );
    let out = stdout(&toposafe(&["entropy", "--points", path.to_str().unwrap()]));
    assert_eq!(out, format!("cloud,n,entropy\nk,2,{}\n", 2f64.ln()));
}

// Hand-checked: the same 3 points (0,0), (3,4), (0,4) at every step: MST lengths 3, 4, diameter 5,
// PE = -(1/4 ln 1/4 + 1/3 ln 1/3 + 5/12 ln 5/12) = 1.07756 -> 1.0776; a constant series has std
// and IQR 0 and undefined kurtosis, skewness and acf1 (null in JSON; scipy/statsmodels give NaN).
#[test]
fn constant_series_gives_null_moments() {
    let dir = testkit::temp_dir("cli_constant");
    let mut csv = String::from("step,agent,x,y\n");
    for s in 0..5 {
        csv += &format!("{s},0,0,0\n{s},1,3,4\n{s},2,0,4\n");
    }
    let path = write(&dir, "p.csv", csv.as_bytes());
    let out = stdout(&toposafe(&[
        "features",
        "--positions",
        path.to_str().unwrap(),
    ]));
    let j: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(j["steps"], 5);
    assert_eq!(j["mean_entropy"], 1.0776);
    assert_eq!(j["std_entropy"], 0.0);
    assert_eq!(j["iqr_entropy"], 0.0);
    for k in ["kurtosis_entropy", "skewness_entropy", "acf1_entropy"] {
        assert!(j[k].is_null(), "{k}: {}", j[k]);
    }
}
