//! The online monitor's native half: fitting on simulated runs (`pipeline::monitor::
//! fit_experiment`), the model (`model.json`: load, save, evaluate with its baselines) and the
//! online monitor that takes one step of positions at a time (`pipeline::monitor::Online`). The
//! package's `toposafe.MonitorModel`, `fit_monitor` and `toposafe.navground.Monitor` hold these.

use crate::{bridge, errors};
use numpy::{PyReadonlyArray2, PyUntypedArrayMethods};
use pipeline::monitor::{self as mon, ExperimentFit, Threshold};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use std::sync::Arc;

/// A fitted monitor (`model.json`).
#[pyclass(module = "toposafe._native", frozen)]
pub struct MonitorModel(pub Arc<mon::MonitorModel>);

fn threshold_value(t: Threshold) -> f64 {
    match t {
        Threshold::Never => f64::NEG_INFINITY,
        Threshold::At(v) => v,
        Threshold::Always => f64::INFINITY,
    }
}

#[pymethods]
impl MonitorModel {
    /// Reads `dir/model.json` (refusing another format, version or feature list).
    #[staticmethod]
    fn load(dir: std::path::PathBuf) -> PyResult<Self> {
        mon::MonitorModel::load(&dir)
            .map(|m| MonitorModel(Arc::new(m)))
            .map_err(errors::pipeline)
    }

    /// Writes `dir/model.json` (an existing result is replaced only with `force`).
    fn save(&self, dir: std::path::PathBuf, force: bool) -> PyResult<()> {
        self.0.save(&dir, force).map_err(errors::pipeline)
    }

    /// `model.json`'s text.
    fn to_json(&self) -> PyResult<String> {
        self.0.to_json().map_err(errors::pipeline)
    }

    /// The model's settings as a dict (label, every_s, window_steps, time_step, max_steps,
    /// epsilon, delta, semantics, features, train_seeds, calib_seeds, baselines).
    fn info<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let m = &self.0;
        let d = PyDict::new(py);
        d.set_item("label", &m.label)?;
        d.set_item("every_s", m.every_s)?;
        d.set_item("window_steps", m.window_steps)?;
        d.set_item("time_step", m.time_step)?;
        d.set_item("max_steps", m.max_steps)?;
        d.set_item("epsilon", m.epsilon)?;
        d.set_item("delta", m.delta)?;
        d.set_item("semantics", &m.semantics)?;
        d.set_item("features", m.features.clone())?;
        d.set_item("train_seeds", m.train_seeds)?;
        d.set_item("calib_seeds", m.calib_seeds)?;
        let mut b = Vec::new();
        if m.baselines.min_distance.is_some() {
            b.push("min_distance");
        }
        if m.baselines.params.is_some() {
            b.push("params");
        }
        d.set_item("baselines", b)?;
        Ok(d)
    }

    /// The alarm threshold at `epsilon` (an alarm when score <= it): -inf = never, +inf =
    /// always (the calibration cannot certify epsilon).
    fn threshold(&self, epsilon: f64) -> PyResult<f64> {
        pipeline::data::check_open_unit("epsilon", epsilon).map_err(errors::pipeline)?;
        Ok(threshold_value(
            self.0.calibration.threshold(epsilon, self.0.delta),
        ))
    }

    /// The score of unscaled checkpoint features (the model's feature order).
    fn score(&self, features: Vec<f64>) -> PyResult<f64> {
        if features.len() != self.0.features.len() {
            return Err(errors::value(format!(
                "{} features; expected {} ({})",
                features.len(),
                self.0.features.len(),
                self.0.features.join(", ")
            )));
        }
        Ok(self.0.score(&features))
    }

    /// Evaluates the monitor and its baselines on `runs` fresh runs (seeds from `run_index`,
    /// default right after the calibration seeds), or on the recorded runs of `dataset` (a
    /// `simulate --record-positions` directory): the evaluations as JSON text.
    #[pyo3(signature = (runs, run_index, dataset, epsilons, threads, callback))]
    #[allow(clippy::too_many_arguments)]
    fn evaluate(
        &self,
        py: Python<'_>,
        runs: u32,
        run_index: Option<u32>,
        dataset: Option<std::path::PathBuf>,
        epsilons: Vec<f64>,
        threads: usize,
        callback: Option<Bound<'_, PyAny>>,
    ) -> PyResult<String> {
        let m = self.0.clone();
        let start = run_index.unwrap_or(m.calib_seeds.1);
        let evals = bridge::run(py, threads, callback.as_ref(), |p| {
            match &dataset {
                Some(dir) => mon::evaluate_dataset(&m, dir, &epsilons, p),
                None => mon::evaluate_experiment(&m, runs, start, &epsilons, p),
            }
            .map_err(errors::pipeline)
        })?;
        serde_json::to_string(&evals).map_err(|e| errors::value(e.to_string()))
    }
}

/// Fits a monitor on simulated runs of a config (`kind`/`value`/`name` as `simulate`).
#[pyfunction]
#[pyo3(signature = (kind, value, name, label, train, calib, every_s, window_steps, epsilon, delta, steps, semantics, threads, callback))]
#[allow(clippy::too_many_arguments)]
pub fn fit_monitor(
    py: Python<'_>,
    kind: &str,
    value: &str,
    name: &str,
    label: &str,
    train: u32,
    calib: u32,
    every_s: f64,
    window_steps: usize,
    epsilon: f64,
    delta: f64,
    steps: Option<u32>,
    semantics: Option<&str>,
    threads: usize,
    callback: Option<Bound<'_, PyAny>>,
) -> PyResult<MonitorModel> {
    let opts = ExperimentFit {
        source: crate::simulate::source(kind, value, name)?,
        steps,
        semantics: semantics
            .map(|s| s.parse::<pipeline::Semantics>().map_err(errors::value))
            .transpose()?,
        label: outcome(label)?,
        train,
        calib,
        every_s,
        window_steps,
        epsilon,
        delta,
    };
    let model = bridge::run(py, threads, callback.as_ref(), |p| {
        mon::fit_experiment(&opts, p).map_err(errors::pipeline)
    })?;
    Ok(MonitorModel(Arc::new(model)))
}

/// Fits a monitor on the recorded runs of a `simulate --record-positions` directory: the
/// first `train` (default half) train, the rest calibrate.
#[pyfunction]
#[pyo3(signature = (dir, label, train, every_s, window_steps, epsilon, delta, threads, callback))]
#[allow(clippy::too_many_arguments)]
pub fn fit_monitor_dataset(
    py: Python<'_>,
    dir: std::path::PathBuf,
    label: &str,
    train: Option<u32>,
    every_s: f64,
    window_steps: usize,
    epsilon: f64,
    delta: f64,
    threads: usize,
    callback: Option<Bound<'_, PyAny>>,
) -> PyResult<MonitorModel> {
    let opts = mon::DatasetFit {
        dir,
        label: outcome(label)?,
        train,
        every_s,
        window_steps,
        epsilon,
        delta,
    };
    let model = bridge::run(py, threads, callback.as_ref(), |p| {
        mon::fit_dataset(&opts, p).map_err(errors::pipeline)
    })?;
    Ok(MonitorModel(Arc::new(model)))
}

fn outcome(label: &str) -> PyResult<vocab::Outcome> {
    vocab::Outcome::from_name(label).ok_or_else(|| {
        errors::value(format!(
            "label {label:?}; expected \"safe\", \"efficient\" or \"compliant\""
        ))
    })
}

/// A running monitor for one run: push one step of positions at a time.
#[pyclass(module = "toposafe._native")]
pub struct Online(mon::Online<Arc<mon::MonitorModel>>);

#[pymethods]
impl Online {
    /// `regions`: a `toposafe regions --features topological` output directory to follow.
    #[new]
    #[pyo3(signature = (model, epsilon=None, regions=None))]
    fn new(
        model: &MonitorModel,
        epsilon: Option<f64>,
        regions: Option<std::path::PathBuf>,
    ) -> PyResult<Self> {
        let mut online = mon::Online::new(model.0.clone(), epsilon).map_err(errors::pipeline)?;
        if let Some(dir) = regions {
            let r = mon::StreamRegions::load(&dir).map_err(errors::pipeline)?;
            online = online.with_regions(r);
        }
        Ok(Online(online))
    }

    /// Steps pushed so far.
    #[getter]
    fn steps(&self) -> usize {
        self.0.steps()
    }

    /// The threshold in use (-inf never, +inf always).
    #[getter]
    fn threshold(&self) -> f64 {
        threshold_value(self.0.threshold())
    }

    /// The next step's positions, a C-contiguous float64 array (agents, 2) in m; a dict (step,
    /// time, score, alarm, first_alarm, features, regions: method -> inside) when a checkpoint
    /// falls on it, else None.
    fn push<'py>(
        &mut self,
        py: Python<'py>,
        positions: PyReadonlyArray2<'_, f64>,
    ) -> PyResult<Option<Bound<'py, PyDict>>> {
        if positions.shape()[1] != 2 {
            return Err(errors::value(format!(
                "positions of shape {:?}; expected (agents, 2)",
                positions.shape()
            )));
        }
        let flat = positions
            .as_slice()
            .map_err(|_| errors::value("positions must be a C-contiguous float64 array"))?;
        let points: Vec<[f64; 2]> = flat.chunks_exact(2).map(|p| [p[0], p[1]]).collect();
        let step = self.0.steps();
        let Some(r) = self.0.push_step(&points).map_err(errors::pipeline)? else {
            return Ok(None);
        };
        let d = PyDict::new(py);
        d.set_item("step", step)?;
        d.set_item("time", r.checkpoint.time)?;
        d.set_item("score", r.checkpoint.score)?;
        d.set_item("alarm", r.alarm)?;
        d.set_item("first_alarm", r.first_alarm)?;
        d.set_item("features", r.checkpoint.features.clone())?;
        let regions = PyDict::new(py);
        for (m, inside) in &r.regions {
            regions.set_item(m, inside)?;
        }
        d.set_item("regions", regions)?;
        Ok(Some(d))
    }
}
