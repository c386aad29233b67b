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
///
/// See [`FigureData::to_json`] for a hand-made one; [`figure_data`] computes it from an analysis.
///
/// ```
/// use pipeline::reproduce::figure_data::FigureData;
/// use pipeline::results::Stage;
/// let empty = FigureData {
///     pair_plots: vec![],
///     example_runs: Stage::NotRun("no example run".into()),
///     middle_step: Stage::NotRun("no example run".into()),
///     regions: vec![],
///     rates: vec![],
/// };
/// assert_eq!(FigureData::from_json(&empty.to_json().unwrap()).unwrap(), empty);
/// ```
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
    ///
    /// ```
    /// use pipeline::reproduce::figure_data::FigureData;
    /// // Not `figure_data.json`: bad input.
    /// let err = FigureData::from_json(r#"{"format": "x", "figures": {}}"#).unwrap_err();
    /// assert!(err.is_bad_input());
    /// ```
    pub fn from_json(text: &str) -> crate::Result<FigureData> {
        let saved: Saved = serde_json::from_str(text).map_err(crate::Error::bad_input)?;
        crate::results::check_format(&saved.format, "figure data")?;
        Ok(saved.figures)
    }
}

/// A figure of one target.
///
/// ```
/// use pipeline::reproduce::figure_data::TargetFigure;
/// use pipeline::results::{Stage, Target};
/// let f: TargetFigure<u8> = TargetFigure { target: Target::Compliant, data: Stage::NotRun("no SVM".into()) };
/// assert_eq!(serde_json::to_string(&f).unwrap(), r#"{"target":"compliant","data":{"not_run":"no SVM"}}"#);
/// ```
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TargetFigure<T> {
    /// What +1 means.
    #[serde(with = "TargetDef")]
    pub target: Target,
    /// The data, or why there is none.
    pub data: Stage<T>,
}

/// A figure of one simulated config.
///
/// ```
/// use pipeline::reproduce::{figure_data::ConfigFigure, specs::SimSet};
/// use pipeline::results::Stage;
/// let f = ConfigFigure { config: SimSet::Collision, data: Stage::Done(1u8) };
/// assert_eq!(serde_json::to_string(&f).unwrap(), r#"{"config":"collision","data":{"done":1}}"#);
/// ```
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ConfigFigure<T> {
    /// Collision (σ ≤ 0.1 m) or deadlock (σ ≤ 0.5 m).
    pub config: SimSet,
    /// The data, or why there is none.
    pub data: Stage<T>,
}

/// One named column of values, one per run.
///
/// ```
/// use pipeline::reproduce::figure_data::Column;
/// let c = Column { name: "meanEntropy".into(), values: vec![0.5, f64::NAN] };
/// // Values are written exactly, NaN as a string.
/// assert_eq!(serde_json::to_string(&c).unwrap(), r#"{"name":"meanEntropy","values":[0.5,"NaN"]}"#);
/// ```
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Column {
    /// The feature's name, e.g. "meanEntropy".
    pub name: String,
    /// Its values.
    #[serde(with = "crate::exact")]
    pub values: Vec<f64>,
}

/// The pair plot of a target: the four entropy statistics of every run of its dataset.
///
/// ```
/// use pipeline::reproduce::figure_data::{Column, PairPlotData};
/// let column = |name: &str| Column { name: name.into(), values: vec![1.0, 2.0] };
/// let p = PairPlotData {
///     source: "hand-made".into(),
///     columns: ["meanEntropy", "medianEntropy", "stdsEntropy", "iqrsEntropy"].map(column).to_vec(),
///     good: vec![true, false],
/// };
/// // One value per run in every column.
/// assert!(p.columns.iter().all(|c| c.values.len() == p.good.len()));
/// ```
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
///
/// ```
/// use pipeline::reproduce::figure_data::ExampleRun;
/// let r = ExampleRun {
///     seed: 3,
///     kind: "collision".into(),
///     collision_records: 2,
///     deadlocked_agents: 0,
///     safety_margin: 0.05,
///     entropy: vec![1.5, 1.25],
/// };
/// // An f32 margin is written as its own shortest decimal.
/// assert!(serde_json::to_string(&r).unwrap().contains(r#""safety_margin":0.05,"#));
/// ```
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
///
/// See [`FigureData::to_json`] for one in a figure file.
///
/// ```
/// use pipeline::reproduce::figure_data::MiddleStep;
/// // Two robots 3-4-5 apart: one finite bar, dying at their distance 5 m.
/// let m = MiddleStep { seed: 0, points: vec![[0.0, 0.0], [3.0, 4.0]], deaths: vec![5.0], diameter: 5.0, entropy: 0.0 };
/// assert_eq!(m.deaths.len(), m.points.len() - 1);
/// ```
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
///
/// ```
/// use pipeline::reproduce::figure_data::Bounds;
/// // 0.5 < x (no upper bound).
/// let b = Bounds { lower: Some(0.5), upper: None };
/// assert_eq!(serde_json::to_string(&b).unwrap(), r#"{"lower":0.5,"upper":null}"#);
/// ```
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
///
/// ```
/// use pipeline::reproduce::figure_data::{AnchorRect, Bounds};
/// use pipeline::results::Method;
/// let r = AnchorRect {
///     method: Method::Cp,
///     anchors: 2,
///     x: Bounds { lower: Some(1.0), upper: None },
///     y: Bounds { lower: None, upper: Some(2.0) },
///     other_bounds: false,
/// };
/// assert!(serde_json::to_string(&r).unwrap().starts_with(r#"{"method":"cp","anchors":2,"#));
/// ```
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
///
/// ```
/// use pipeline::reproduce::figure_data::AnchorRects;
/// let none = AnchorRects { rects: vec![], other_features: false };
/// assert!(none.rects.is_empty());
/// ```
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct AnchorRects {
    /// One per distinct projection, in the order found (PS anchors first).
    pub rects: Vec<AnchorRect>,
    /// Some anchor bounds stdsEntropy or iqrsEntropy.
    pub other_features: bool,
}

/// A region's boundary: where the SVM score equals its threshold.
///
/// ```
/// use pipeline::reproduce::figure_data::Level;
/// use pipeline::results::Method;
/// let l = Level { method: Method::Ps, rho: -0.25 };
/// assert_eq!(serde_json::to_string(&l).unwrap(), r#"{"method":"ps","rho":-0.25}"#);
/// ```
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
///
/// ```
/// use pipeline::reproduce::figure_data::PlanePoint;
/// let p = PlanePoint { x: 1.5, y: 1.25, good: true };
/// assert_eq!(serde_json::to_string(&p).unwrap(), r#"{"x":1.5,"y":1.25,"good":true}"#);
/// ```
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
///
/// ```
/// use pipeline::reproduce::figure_data::{Level, RegionPlaneData};
/// use pipeline::results::Method;
/// // A 3 × 2 grid: 2 rows (y) of 3 scores (x).
/// let r = RegionPlaneData {
///     source: "hand-made".into(),
///     grid_x: vec![0.0, 0.5, 1.0],
///     grid_y: vec![0.0, 1.0],
///     score: vec![-1.0, 0.0, 1.0, -0.5, 0.5, 1.5],
///     std_median: 0.1,
///     iqr_median: 0.2,
///     points: vec![],
///     boundaries: vec![Level { method: Method::Classic, rho: 0.0 }],
///     anchors: None,
///     boxes: vec![],
/// };
/// assert_eq!(r.score.len(), r.grid_x.len() * r.grid_y.len());
/// // Row-major, y outer: the score at (x = 0.5, y = 1.0) is row 1, column 1.
/// assert_eq!(r.score[r.grid_x.len() + 1], 0.5);
/// ```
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
    /// Box rules drawn in the plane (the compliant box and its calibrated versions, default
    /// mode); absent from the JSON when there is none.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub boxes: Vec<PlaneBox>,
}

/// A box rule in the meanEntropy-medianEntropy plane (an infinite bound is an open side).
///
/// ```
/// use pipeline::reproduce::figure_data::PlaneBox;
/// let b = PlaneBox { label: "box".into(), lo: [2.6, f64::NEG_INFINITY], hi: [2.75, 2.74] };
/// let text = serde_json::to_string(&b).unwrap();
/// assert_eq!(text, r#"{"label":"box","lo":[2.6,"-inf"],"hi":[2.75,2.74]}"#);
/// ```
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PlaneBox {
    /// Legend text.
    pub label: String,
    /// Lower bounds (meanEntropy, medianEntropy).
    #[serde(with = "crate::exact")]
    pub lo: [f64; 2],
    /// Upper bounds (meanEntropy, medianEntropy).
    #[serde(with = "crate::exact")]
    pub hi: [f64; 2],
}

/// The event flags of every run of a config, with its behaviour parameters.
///
/// ```
/// use pipeline::reproduce::figure_data::RatesData;
/// let r = RatesData {
///     sigma: vec![0.05, 0.1],
///     eta: vec![0.5, 0.5],
///     tau: vec![0.5, 0.5],
///     collided: vec![true, false],
///     deadlocked: None,
/// };
/// // Half of these runs collided.
/// let rate = r.collided.iter().filter(|&&c| c).count() as f64 / r.collided.len() as f64;
/// assert_eq!(rate, 0.5);
/// ```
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
