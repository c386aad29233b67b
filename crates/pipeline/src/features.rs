//! Topological features of a recorded run: its positions file (CSV `step,agent,x,y` or navsim's
//! compact binary) -> the per-step persistent entropy series -> the run's statistics.

use crate::error::{Error, Result};
use crate::inputs::{parse_finite, parse_index, read_csv};
use serde::Serialize;
use std::collections::BTreeMap;
use std::path::Path;
use topo::{EntropyOptions, SeriesStats};

/// Loads a positions file as one point per agent (in agent order) per step (steps 0, 1, ...):
/// CSV `step,agent,x,y`, navsim's compact binary (recognised by its magic header
/// `NAVPOS1\0`, see `navsim::positions`) or a numpy `.npy` array of shape (steps, agents, 2),
/// float32 or float64 (recognised by its magic). Errors are bad input naming the file and line (CSV) or
/// byte offset (binary).
///
/// ```
/// use navsim::positions::{Positions, write_compact};
/// use pipeline::features::load_positions;
///
/// let dir = tempfile::tempdir().unwrap();
/// let csv = dir.path().join("pos.csv");
/// // Rows in any order: each step comes back with its agents in order.
/// std::fs::write(&csv, "step,agent,x,y\n0,1,1,0\n0,0,0,0\n1,0,0,0.5\n1,1,2,0\n").unwrap();
/// let steps = load_positions(&csv).unwrap();
/// assert_eq!(steps, [vec![[0.0, 0.0], [1.0, 0.0]], vec![[0.0, 0.5], [2.0, 0.0]]]);
/// // The same positions in navsim's compact binary read the same (f32 -> f64 is exact).
/// let mut p = Positions::new(2);
/// p.push_step([[0.0, 0.0], [1.0, 0.0]]);
/// p.push_step([[0.0, 0.5], [2.0, 0.0]]);
/// let mut bytes = Vec::new();
/// write_compact(&mut bytes, &p).unwrap();
/// let bin = dir.path().join("pos.bin");
/// std::fs::write(&bin, bytes).unwrap();
/// assert_eq!(load_positions(&bin).unwrap(), steps);
/// // A gap in the steps is bad input.
/// std::fs::write(&csv, "step,agent,x,y\n0,0,0,0\n2,0,1,1\n").unwrap();
/// let e = load_positions(&csv).unwrap_err();
/// assert!(e.is_bad_input() && e.to_string().contains("step 1 is missing"), "{e}");
/// ```
pub fn load_positions(path: &Path) -> Result<Vec<Vec<[f64; 2]>>> {
    let mut head = [0u8; 8];
    let is_compact = std::fs::File::open(path)
        .and_then(|mut f| std::io::Read::read_exact(&mut f, &mut head))
        .is_ok()
        && &head == navsim::positions::MAGIC;
    if is_compact {
        load_positions_compact(path)
    } else if head.starts_with(navsim::positions::NPY_MAGIC) {
        load_positions_npy(path)
    } else {
        load_positions_csv(path)
    }
}

fn load_positions_npy(path: &Path) -> Result<Vec<Vec<[f64; 2]>>> {
    let file = path.display();
    let bytes = crate::inputs::read_input(path, crate::inputs::InputKind::Binary)?;
    let (agents, xy) = navsim::positions::read_npy_f64(&bytes)
        .map_err(|e| Error::BadInput(format!("{file}: .npy positions file: {e}")))?;
    if agents == 0 || xy.is_empty() {
        return Err(Error::BadInput(format!(
            "{file}: .npy positions file holds no positions"
        )));
    }
    if let Some(i) = xy
        .iter()
        .position(|p| !(p[0].is_finite() && p[1].is_finite()))
    {
        return Err(Error::BadInput(format!(
            "{file}: step {}, agent {}: coordinate is not a finite number",
            i / agents,
            i % agents
        )));
    }
    Ok(xy.chunks_exact(agents).map(<[[f64; 2]]>::to_vec).collect())
}

fn load_positions_compact(path: &Path) -> Result<Vec<Vec<[f64; 2]>>> {
    let file = path.display();
    let bytes = crate::inputs::read_input(path, crate::inputs::InputKind::Binary)?;
    let positions = navsim::positions::read_compact(&mut bytes.as_slice())
        .map_err(|e| Error::BadInput(format!("{file}: compact positions file: {e}")))?;
    if positions.agents == 0 || positions.steps() == 0 {
        return Err(Error::BadInput(format!(
            "{file}: compact positions file holds no positions"
        )));
    }
    let header = navsim::positions::MAGIC.len() + 8;
    for (i, xy) in positions.xy.iter().enumerate() {
        if !(xy[0].is_finite() && xy[1].is_finite()) {
            let (step, agent) = (i / positions.agents, i % positions.agents);
            return Err(Error::BadInput(format!(
                "{file}: byte {}: step {step}, agent {agent}: coordinate is not a finite number",
                header + i * 8
            )));
        }
    }
    Ok((0..positions.steps())
        .map(|k| {
            positions
                .step(k)
                .iter()
                .map(|p| [f64::from(p[0]), f64::from(p[1])])
                .collect()
        })
        .collect())
}

fn load_positions_csv(path: &Path) -> Result<Vec<Vec<[f64; 2]>>> {
    let file = path.display();
    let rows = read_csv(path, &["step", "agent", "x", "y"])?;
    // step -> (agent, point, line)
    let mut by_step: BTreeMap<u64, Vec<(u64, [f64; 2], u64)>> = BTreeMap::new();
    for row in &rows {
        let step = parse_index(path, row, 0, "step")?;
        let agent = parse_index(path, row, 1, "agent")?;
        let p = [
            parse_finite(path, row, 2, "x")?,
            parse_finite(path, row, 3, "y")?,
        ];
        by_step.entry(step).or_default().push((agent, p, row.line));
    }
    let n_agents = by_step.values().map(Vec::len).max().unwrap_or(0) as u64;
    let mut steps = Vec::with_capacity(by_step.len());
    for (k, (step, mut agents)) in by_step.into_iter().enumerate() {
        let expected = k as u64;
        if step != expected {
            return Err(Error::BadInput(format!(
                "{file}: step {expected} is missing (steps must run 0, 1, 2, ...; next found is {step})"
            )));
        }
        agents.sort_by_key(|a| (a.0, a.2));
        for w in agents.windows(2) {
            if w[0].0 == w[1].0 {
                return Err(Error::BadInput(format!(
                    "{file}: line {}: duplicate row for step {step}, agent {} (first at line {})",
                    w[1].2, w[0].0, w[0].2
                )));
            }
        }
        if let Some(missing) = (0..n_agents)
            .zip(&agents)
            .find(|(i, a)| *i != a.0)
            .map(|(i, _)| i)
        {
            return Err(Error::BadInput(format!(
                "{file}: step {step} has no row for agent {missing} (every step needs agents 0..{})",
                n_agents - 1
            )));
        }
        if (agents.len() as u64) < n_agents {
            return Err(Error::BadInput(format!(
                "{file}: step {step} has no row for agent {} (every step needs agents 0..{})",
                agents.len(),
                n_agents - 1
            )));
        }
        steps.push(agents.into_iter().map(|a| a.1).collect());
    }
    Ok(steps)
}

/// `summary.json`: the statistics of the per-step entropy series (keys in this order; NaN, e.g.
/// the kurtosis of a constant series, is written as null).
///
/// ```
/// use pipeline::features::Summary;
///
/// // A constant series of 0.5 nats: std 0, kurtosis undefined (null in summary.json).
/// let summary = Summary::from(topo::series_stats(&[0.5, 0.5, 0.5]));
/// let json = serde_json::to_value(&summary).unwrap();
/// assert_eq!((json["steps"].as_u64(), json["mean_entropy"].as_f64()), (Some(3), Some(0.5)));
/// assert_eq!(json["std_entropy"].as_f64(), Some(0.0));
/// assert!(json["kurtosis_entropy"].is_null());
/// ```
#[derive(Serialize)]
pub struct Summary {
    /// Steps in the series.
    pub steps: usize,
    /// Mean of the per-step entropy (nats).
    pub mean_entropy: f64,
    /// Median (numpy's linear interpolation).
    pub median_entropy: f64,
    /// Population standard deviation (ddof 0).
    pub std_entropy: f64,
    /// Interquartile range, 75th minus 25th percentile.
    pub iqr_entropy: f64,
    /// Maximum minus minimum.
    pub range_entropy: f64,
    /// 10th percentile.
    pub p10_entropy: f64,
    /// 25th percentile.
    pub p25_entropy: f64,
    /// 75th percentile.
    pub p75_entropy: f64,
    /// 90th percentile.
    pub p90_entropy: f64,
    /// Excess (Fisher) kurtosis; NaN (null) for a constant series.
    pub kurtosis_entropy: f64,
    /// Skewness; NaN (null) for a constant series.
    pub skewness_entropy: f64,
    /// Lag-1 autocorrelation; NaN (null) for a constant series.
    pub acf1_entropy: f64,
}

impl From<SeriesStats> for Summary {
    fn from(s: SeriesStats) -> Self {
        Summary {
            steps: s.steps,
            mean_entropy: s.mean,
            median_entropy: s.median,
            std_entropy: s.std,
            iqr_entropy: s.iqr,
            range_entropy: s.range,
            p10_entropy: s.p10,
            p25_entropy: s.p25,
            p75_entropy: s.p75,
            p90_entropy: s.p90,
            kurtosis_entropy: s.kurtosis,
            skewness_entropy: s.skewness,
            acf1_entropy: s.acf1,
        }
    }
}

/// The per-step persistent entropy (nats) of each step's point cloud.
///
/// ```
/// let steps = vec![vec![[0.0, 0.0], [1.0, 0.0], [3.0, 0.0]]; 2];
/// let s = pipeline::features::entropy_series(&steps, &topo::EntropyOptions::paper());
/// assert_eq!(s.len(), 2);
/// ```
pub fn entropy_series(steps: &[Vec<[f64; 2]>], opts: &EntropyOptions) -> Vec<f64> {
    let mut ws = topo::EntropyWorkspace::new();
    steps
        .iter()
        .map(|pts| ws.persistent_entropy(pts, opts))
        .collect()
}

/// `toposafe features` on a positions file: its per-step entropy series with `opts` and its
/// statistics, rendered as `summary.json` (pretty JSON of [`Summary`], newline-terminated) and
/// `entropy.csv` (`step,entropy`, shortest round-trip numbers).
///
/// ```
/// let dir = tempfile::tempdir().unwrap();
/// let path = dir.path().join("pos.csv");
/// // Two agents 1 m apart at step 0 and 2 m apart at step 1: two equal bars each step, entropy
/// // ln 2 = 0.6931 (4 decimals) both times (hand calculation).
/// std::fs::write(&path, "step,agent,x,y\n0,0,0,0\n0,1,1,0\n1,0,0,0\n1,1,2,0\n").unwrap();
/// let (summary, csv) = pipeline::features::render_features(&path, &topo::EntropyOptions::paper()).unwrap();
/// assert_eq!(csv, "step,entropy\n0,0.6931\n1,0.6931\n");
/// assert!(summary.contains("\"steps\": 2"));
/// ```
pub fn render_features(path: &Path, opts: &EntropyOptions) -> Result<(String, String)> {
    use std::fmt::Write as _;
    let positions = load_positions(path)?;
    let series = entropy_series(&positions, opts);
    let mut summary = serde_json::to_string_pretty(&Summary::from(topo::series_stats(&series)))
        .map_err(|e| Error::Internal(e.to_string()))?;
    summary.push('\n');
    let mut csv = String::from("step,entropy\n");
    for (k, pe) in series.iter().enumerate() {
        let _ = writeln!(csv, "{k},{pe}");
    }
    Ok((summary, csv))
}

/// The `cloud,n,entropy` table of named point clouds (in their order): each cloud's persistent
/// entropy (nats) with `opts`, written in shortest round-trip form.
///
/// ```
/// let clouds = vec![("a".to_string(), vec![[0.0, 0.0], [1.0, 0.0]])];
/// let csv = pipeline::features::entropy_table(&clouds, &topo::EntropyOptions::paper()).unwrap();
/// // Two points: bars of length 1 (finite) and 1 (the infinite bar capped at the diameter), so
/// // ln 2 = 0.693147..., rounded to 4 decimals (hand calculation).
/// assert_eq!(String::from_utf8(csv).unwrap(), "cloud,n,entropy\na,2,0.6931\n");
/// ```
pub fn entropy_table(clouds: &[(String, Vec<[f64; 2]>)], opts: &EntropyOptions) -> Result<Vec<u8>> {
    let mut ws = topo::EntropyWorkspace::new();
    let mut out = csv::Writer::from_writer(Vec::new());
    out.write_record(["cloud", "n", "entropy"])?;
    for (id, pts) in clouds {
        let pe = ws.persistent_entropy(pts, opts);
        out.write_record([id.as_str(), &pts.len().to_string(), &pe.to_string()])?;
    }
    out.into_inner().map_err(|e| Error::Internal(e.to_string()))
}
