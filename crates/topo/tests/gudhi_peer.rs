//! H0 barcodes and persistent entropy against the real peer: gudhi 3.11 (venv `peers`), driven by
//! `scripts/gudhi_ref.py entropy`, which runs the paper's computation (RipsComplex with
//! max_edge_length = scipy diameter, persistence(), infinite bar capped at the diameter,
//! -np.sum(p * np.log(p)), Python/numpy round to 4 decimals).

mod common;

use common::{Rng, write_clouds};
use topo::{EntropyOptions, InfiniteBar, h0_barcode, persistent_entropy};

fn random_cloud(rng: &mut Rng, n: usize, half: f64) -> Vec<[f64; 2]> {
    (0..n)
        .map(|_| [rng.range(-half, half), rng.range(-half, half)])
        .collect()
}

/// Random and degenerate clouds (seeded): uniform, various sizes (also beyond the 64-point stack
/// buffers), 2 points, collinear, duplicates,
/// clusters, a grid (many equal distances), float32 robot-like positions, scales 1e-3 and 1e3,
/// one point and all-equal points.
fn clouds() -> Clouds {
    let mut rng = Rng::new(20250611);
    let mut out = Vec::new();
    for i in 0..25 {
        out.push((format!("uniform20_{i}"), random_cloud(&mut rng, 20, 2.0)));
    }
    for i in 0..15 {
        let n = 3 + rng.below(70);
        out.push((format!("uniform{n}_{i}"), random_cloud(&mut rng, n, 5.0)));
    }
    for n in [64, 65, 150] {
        out.push((format!("large{n}"), random_cloud(&mut rng, n, 5.0)));
    }
    for i in 0..5 {
        out.push((format!("two_{i}"), random_cloud(&mut rng, 2, 1.0)));
    }
    for i in 0..5 {
        let (a, b) = (rng.range(-1.0, 1.0), rng.range(-1.0, 1.0));
        let pts = (0..12)
            .map(|_| {
                let t = rng.range(-3.0, 3.0);
                [t, a * t + b]
            })
            .collect();
        out.push((format!("collinear_{i}"), pts));
    }
    out.push((
        "collinear_even".into(),
        (0..10).map(|k| [k as f64 * 0.5, 0.0]).collect(),
    ));
    for i in 0..5 {
        let mut pts = random_cloud(&mut rng, 15, 2.0);
        for _ in 0..6 {
            let p = pts[rng.below(pts.len())];
            pts.push(p);
        }
        out.push((format!("duplicates_{i}"), pts));
    }
    for i in 0..5 {
        let mut pts = Vec::new();
        for _ in 0..3 {
            let c = [rng.range(-10.0, 10.0), rng.range(-10.0, 10.0)];
            for _ in 0..7 {
                pts.push([c[0] + rng.range(-0.05, 0.05), c[1] + rng.range(-0.05, 0.05)]);
            }
        }
        out.push((format!("clusters_{i}"), pts));
    }
    out.push((
        "grid".into(),
        (0..20).map(|k| [(k % 5) as f64, (k / 5) as f64]).collect(),
    ));
    for i in 0..5 {
        let pts = (0..20)
            .map(|_| {
                [
                    rng.range(-2.0, 2.0) as f32 as f64,
                    rng.range(-2.0, 2.0) as f32 as f64,
                ]
            })
            .collect();
        out.push((format!("float32_{i}"), pts));
    }
    for (tag, s) in [("milli", 1e-3), ("kilo", 1e3)] {
        for i in 0..5 {
            out.push((format!("{tag}_{i}"), random_cloud(&mut rng, 20, 2.0 * s)));
        }
    }
    out.push(("one".into(), vec![[0.25, -1.5]]));
    out.push(("all_equal".into(), vec![[3.0, 4.0]; 5]));
    out
}

struct PeerRow {
    cloud: String,
    n: usize,
    diameter: f64,
    deaths: Vec<f64>,
    pe_paper: f64,
    pe_npsum: f64,
    pe_drop: f64,
    pe_round4: f64,
}

type Clouds = Vec<(String, Vec<[f64; 2]>)>;

/// The test clouds and gudhi's rows for them, computed once for all tests of this file.
fn clouds_and_peer() -> &'static (Clouds, Vec<PeerRow>) {
    static CELL: std::sync::OnceLock<(Clouds, Vec<PeerRow>)> = std::sync::OnceLock::new();
    CELL.get_or_init(|| {
        let clouds = clouds();
        let rows = peer(&clouds);
        (clouds, rows)
    })
}

fn peer(clouds: &[(String, Vec<[f64; 2]>)]) -> Vec<PeerRow> {
    let dir = testkit::temp_dir("gudhi_peer");
    let path = dir.join("clouds.csv");
    write_clouds(&path, clouds);
    let out = testkit::run_python(
        "peers",
        "scripts/gudhi_ref.py",
        &["entropy", path.to_str().unwrap()],
    );
    let mut rdr = csv::Reader::from_reader(out.as_bytes());
    rdr.records()
        .map(|r| {
            let r = r.unwrap();
            let f = |i: usize| r[i].parse::<f64>().unwrap();
            PeerRow {
                cloud: r[0].to_string(),
                n: r[1].parse().unwrap(),
                diameter: f(2),
                deaths: r[3]
                    .split(';')
                    .filter(|s| !s.is_empty())
                    .map(|s| s.parse().unwrap())
                    .collect(),
                pe_paper: f(4),
                pe_npsum: f(5),
                pe_drop: f(6),
                pe_round4: f(7),
            }
        })
        .collect()
}

#[test]
fn barcodes_and_entropies_match_gudhi() {
    let (clouds, rows) = clouds_and_peer();
    assert_eq!(rows.len(), clouds.len());
    let cap = EntropyOptions::unrounded();
    let drop = EntropyOptions {
        infinite_bar: InfiniteBar::Drop,
        round: None,
    };
    let mut bit_exact = 0;
    for ((name, pts), row) in clouds.iter().zip(rows) {
        assert_eq!(name, &row.cloud);
        assert_eq!(pts.len(), row.n);
        let bc = h0_barcode(pts);
        // Same finite deaths bit for bit and in gudhi's order, same diameter as scipy.
        let deaths: Vec<f64> = bc.finite.iter().map(|b| b.death).collect();
        assert_eq!(deaths, row.deaths, "{name}: deaths");
        assert!(bc.finite.iter().all(|b| b.birth == 0.0));
        assert_eq!(
            bc.diameter.to_bits(),
            row.diameter.to_bits(),
            "{name}: diameter"
        );
        assert_eq!(bc.infinite.len(), 1, "{name}");

        let ours = persistent_entropy(pts, &cap);
        let ours_drop = persistent_entropy(pts, &drop);
        let ours_paper = persistent_entropy(pts, &EntropyOptions::paper());
        if row.pe_paper.is_nan() {
            // The peer divides 0 by 0 (one point or all points equal): our documented convention is 0.
            assert!(row.deaths.is_empty() && row.diameter == 0.0, "{name}");
            assert_eq!((ours, ours_drop, ours_paper), (0.0, 0.0, 0.0), "{name}");
            continue;
        }
        assert!(
            (ours - row.pe_paper).abs() <= 1e-12,
            "{name}: {ours} vs {}",
            row.pe_paper
        );
        assert!(
            (ours - row.pe_npsum).abs() <= 1e-12,
            "{name}: {ours} vs {}",
            row.pe_npsum
        );
        bit_exact += usize::from(ours.to_bits() == row.pe_npsum.to_bits());
        if row.pe_drop.is_nan() {
            assert_eq!(ours_drop, 0.0, "{name}");
        } else {
            assert!((ours_drop - row.pe_drop).abs() <= 1e-12, "{name}: drop");
        }
        assert_eq!(ours_paper, row.pe_round4, "{name}: paper mode");
    }
    eprintln!(
        "bit-exact with gudhi + np.sum: {bit_exact} of {} clouds",
        rows.iter().filter(|r| !r.pe_paper.is_nan()).count()
    );
}

#[test]
fn bar_counts_match_gudhi_without_duplicates() {
    let (clouds, rows) = clouds_and_peer();
    for ((name, pts), row) in clouds.iter().zip(rows) {
        let distinct = common::distinct_count(pts);
        let bc = h0_barcode(pts);
        // gudhi: one finite bar per merge of distinct points.
        assert_eq!(row.deaths.len(), distinct - 1, "{name}");
        assert_eq!(bc.finite.len(), distinct - 1, "{name}");
        if distinct == pts.len() {
            assert_eq!(bc.len(), pts.len(), "{name}");
        }
    }
}
