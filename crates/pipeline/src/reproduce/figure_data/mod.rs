//! The data behind every figure of the reproduction report, computed from an
//! [`Analysis`](crate::reproduce::Analysis) as
//! plain values (numbers, flags, names) so that the report only draws: the pair plots' columns,
//! the example runs re-simulated with positions (per-step entropy series, the middle step's cloud
//! with its H0 barcode deaths, diameter and entropy), the safety regions' score grid and
//! boundaries with the anchors' rectangles, and the event flags against σ, η, τ.
//!
//! Each figure is a [`Stage`]: done, not run by design (e.g. no SVM because the calibration set
//! is too small), or failed; the reasons are the texts the report shows.

use super::specs::SimSet;
use crate::results::{Method, MethodDef, Stage, Target, TargetDef};
use serde::{Deserialize, Serialize};

mod compute;
pub use compute::{GRID, figure_data, linspace};

/// The data of every figure of a reproduction, in report order.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FigureData {
    /// The paper's Fig. 6, one per target (safe, efficient, compliant).
    pub pair_plots: Vec<TargetFigure<PairPlotData>>,
    /// The example runs' per-step entropy series.
    pub example_runs: Stage<Vec<ExampleRun>>,
    /// The middle recorded step of the first example run.
    pub middle_step: Stage<MiddleStep>,
    /// The safety regions in the meanEntropy–medianEntropy plane, one per topological experiment.
    pub regions: Vec<TargetFigure<RegionPlaneData>>,
    /// Event rates against the behaviour parameters: the collision, then the deadlock config.
    pub rates: Vec<ConfigFigure<RatesData>>,
}

#[derive(Serialize)]
struct SavedRef<'a> {
    format: &'a str,
    figures: &'a FigureData,
}

#[derive(Deserialize)]
struct Saved {
    format: String,
    figures: FigureData,
}

impl FigureData {
    /// `figure_data.json`: compact JSON with a `format` field
    /// ([`crate::results::JSON_FORMAT`]); numbers exact, NaN as the string "NaN".
    ///
    /// ```
    /// use pipeline::reproduce::figure_data::{FigureData, MiddleStep};
    /// use pipeline::results::Stage;
    /// let data = FigureData {
    ///     pair_plots: vec![],
    ///     example_runs: Stage::NotRun("no example run found in the datasets".into()),
    ///     middle_step: Stage::Done(MiddleStep {
    ///         seed: 0,
    ///         points: vec![[0.0, 0.1], [1.0 / 3.0, 2.0]],
    ///         deaths: vec![1.9],
    ///         diameter: f64::NAN,
    ///         entropy: 0.0,
    ///     }),
    ///     regions: vec![],
    ///     rates: vec![],
    /// };
    /// let text = data.to_json().unwrap();
    /// assert!(text.contains(r#""diameter":"NaN""#));
    /// let back = FigureData::from_json(&text).unwrap();
    /// let m = back.middle_step.as_done().unwrap();
    /// assert!(m.diameter.is_nan());
    /// assert_eq!(m.points[1][0].to_bits(), (1.0f64 / 3.0).to_bits());
    /// ```
    pub fn to_json(&self) -> crate::Result<String> {
        Ok(serde_json::to_string(&SavedRef {
            format: crate::results::JSON_FORMAT,
            figures: self,
        })?)
    }

    /// Reads what [`FigureData::to_json`] wrote (bad input when it is not that).
    pub fn from_json(text: &str) -> crate::Result<FigureData> {
        let saved: Saved = serde_json::from_str(text).map_err(crate::Error::bad_input)?;
        crate::results::check_format(&saved.format, "figure data")?;
        Ok(saved.figures)
    }
}

/// A figure of one target.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TargetFigure<T> {
    /// What +1 means.
    #[serde(with = "TargetDef")]
    pub target: Target,
    /// The data, or why there is none.
    pub data: Stage<T>,
}

/// A figure of one simulated config.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ConfigFigure<T> {
    /// Collision (σ ≤ 0.1 m) or deadlock (σ ≤ 0.5 m).
    pub config: SimSet,
    /// The data, or why there is none.
    pub data: Stage<T>,
}

/// One named column of values, one per run.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Column {
    /// The feature's name, e.g. "meanEntropy".
    pub name: String,
    /// Its values.
    #[serde(with = "crate::exact")]
    pub values: Vec<f64>,
}

/// The pair plot of a target: the four entropy statistics of every run of its dataset.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PairPlotData {
    /// Where the data come from.
    pub source: String,
    /// meanEntropy, medianEntropy, stdsEntropy, iqrsEntropy.
    pub columns: Vec<Column>,
    /// Per run: +1 (the good outcome, correct labels).
    pub good: Vec<bool>,
}

/// One example run re-simulated with positions.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ExampleRun {
    /// Its seed (= run index).
    pub seed: u32,
    /// "collision-free", "collision" or "deadlock".
    pub kind: String,
    /// Collision records of the run.
    pub collision_records: usize,
    /// Agents deadlocked at the end.
    pub deadlocked_agents: u32,
    /// Its sampled safety margin σ, m.
    #[serde(with = "crate::exact")]
    pub safety_margin: f32,
    /// H0 persistent entropy at every recorded step (nats).
    #[serde(with = "crate::exact")]
    pub entropy: Vec<f64>,
}

/// The robots' positions at the middle recorded step of the first example run, with the H0
/// Vietoris–Rips barcode of the cloud.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct MiddleStep {
    /// The run's seed.
    pub seed: u32,
    /// Positions (x, y), m.
    #[serde(with = "crate::exact")]
    pub points: Vec<[f64; 2]>,
    /// Deaths of the finite bars (the Euclidean MST's edge lengths), m.
    #[serde(with = "crate::exact")]
    pub deaths: Vec<f64>,
    /// The cloud's diameter (where the infinite bar is capped), m.
    #[serde(with = "crate::exact")]
    pub diameter: f64,
    /// Its persistent entropy (nats).
    #[serde(with = "crate::exact")]
    pub entropy: f64,
}

/// A bound of an anchor on one feature: lower < x <= upper, either side optional.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Bounds {
    /// Strict lower bound.
    #[serde(with = "crate::exact")]
    pub lower: Option<f64>,
    /// Inclusive upper bound.
    #[serde(with = "crate::exact")]
    pub upper: Option<f64>,
}

/// Anchors with the same projection on the meanEntropy–medianEntropy plane, as one rectangle.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct AnchorRect {
    /// The region whose border points they explain.
    #[serde(with = "MethodDef")]
    pub method: Method,
    /// How many distinct anchors share this projection.
    pub anchors: usize,
    /// Bounds on meanEntropy.
    pub x: Bounds,
    /// Bounds on medianEntropy.
    pub y: Bounds,
    /// Some of them also bound stdsEntropy or iqrsEntropy (not drawn).
    pub other_bounds: bool,
}

/// The PS / CP anchors of a region figure.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct AnchorRects {
    /// One per distinct projection, in the order found (PS anchors first).
    pub rects: Vec<AnchorRect>,
    /// Some anchor bounds stdsEntropy or iqrsEntropy.
    pub other_features: bool,
}

/// A region's boundary: where the SVM score equals its threshold.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Level {
    /// Classic, PS or CP.
    #[serde(with = "MethodDef")]
    pub method: Method,
    /// The threshold ρ.
    #[serde(with = "crate::exact")]
    pub rho: f64,
}

/// A test point in the plane.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct PlanePoint {
    /// meanEntropy.
    #[serde(with = "crate::exact")]
    pub x: f64,
    /// medianEntropy.
    #[serde(with = "crate::exact")]
    pub y: f64,
    /// Labelled +1 (as the SVM saw it).
    pub good: bool,
}

/// A target's safety regions in the meanEntropy–medianEntropy plane.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RegionPlaneData {
    /// Where the data come from.
    pub source: String,
    /// Grid abscissae (meanEntropy), over the test points' range.
    #[serde(with = "crate::exact")]
    pub grid_x: Vec<f64>,
    /// Grid ordinates (medianEntropy).
    #[serde(with = "crate::exact")]
    pub grid_y: Vec<f64>,
    /// SVM score at every grid node, row-major (y outer, x inner).
    #[serde(with = "crate::exact")]
    pub score: Vec<f64>,
    /// stdsEntropy held at its test median on the grid.
    #[serde(with = "crate::exact")]
    pub std_median: f64,
    /// iqrsEntropy held at its test median on the grid.
    #[serde(with = "crate::exact")]
    pub iqr_median: f64,
    /// The test points.
    pub points: Vec<PlanePoint>,
    /// Classic, PS and CP boundaries.
    pub boundaries: Vec<Level>,
    /// The anchors' rectangles, or `None` when Anchors did not run.
    pub anchors: Option<AnchorRects>,
}

/// The event flags of every run of a config, with its behaviour parameters.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RatesData {
    /// σ, the safety margin, m.
    #[serde(with = "crate::exact")]
    pub sigma: Vec<f64>,
    /// η, s.
    #[serde(with = "crate::exact")]
    pub eta: Vec<f64>,
    /// τ, s.
    #[serde(with = "crate::exact")]
    pub tau: Vec<f64>,
    /// The run had at least one contact step.
    pub collided: Vec<bool>,
    /// At least one agent was stuck (when the dataset has deadlock counts).
    pub deadlocked: Option<Vec<bool>>,
}
