//! Plain result types of one reproduction (filled by `toposafe reproduce`, read by
//! `report::reproduction::build`). Every stage result is a [`Stage`]: done, or not run with a reason.
//! Confusion counts are on the test part; positive = +1 = the good outcome unless a type says
//! otherwise (SkopeRules: positive = the model's target class).
//!
//! Every type here is serde-serialisable; [`Results::to_json`] / [`Results::from_json`] write and
//! read `results.json` exactly (numbers bit for bit, NaN as a string, see [`crate::exact`]).

use serde::{Deserialize, Serialize};
mod anchors;
mod compliant;
mod stage;
pub use anchors::AnchorsValidity;
pub use compliant::{
    BoxRule, CalibratedBox, CompliantAnalysis, CompliantRegion, Construction, violation_rate,
};
pub use stage::{Missing, Stage, Unfinished};

/// The prediction target: +1 = safe (no collision), efficient (no deadlock), compliant (neither).
pub use vocab::Outcome as Target;

/// serde for [`Target`] (`vocab::Outcome` has none): its CLI name, e.g. `"safe"`.
#[derive(Serialize, Deserialize)]
#[serde(remote = "vocab::Outcome", rename_all = "snake_case")]
pub(crate) enum TargetDef {
    Safe,
    Efficient,
    Compliant,
}

/// serde for [`Method`] (`safety::Method` serialises only): its `regions.json` id, e.g. `"ps"`.
#[derive(Serialize, Deserialize)]
#[serde(remote = "safety::Method", rename_all = "snake_case")]
pub(crate) enum MethodDef {
    Classic,
    Ps,
    Cp,
}

/// Model inputs.
///
/// ```
/// use pipeline::results::Features;
/// // Serialised in snake case, as in `results.json`.
/// assert_eq!(serde_json::to_string(&Features::Topological).unwrap(), "\"topological\"");
/// assert_eq!(serde_json::from_str::<Features>("\"behaviour\"").unwrap(), Features::Behaviour);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Features {
    /// mean, median, population std and IQR of the per-step persistent entropy.
    Topological,
    /// σ (safety margin), η, τ.
    Behaviour,
}

impl Features {
    /// Readable name.
    ///
    /// ```
    /// use pipeline::results::Features;
    /// assert_eq!(Features::Topological.name(), "topological");
    /// assert_eq!(Features::Behaviour.name(), "behaviour parameters");
    /// ```
    pub fn name(self) -> &'static str {
        match self {
            Features::Topological => "topological",
            Features::Behaviour => "behaviour parameters",
        }
    }
}

/// A region's method: classic SVM, probabilistic scaling (PS) or conformal prediction (CP).
/// `name()` is the id of `regions.json` ("classic", "ps", "cp"); the report prints
/// [`Method::label`] ("classic", "PS", "CP").
pub use safety::Method;

/// TP, FP, TN, FN: the shared confusion counts. The report's rates treat 0/0 as NaN, shown as
/// "n/a" (see `report::Cell::num`).
pub use vocab::Confusion as Counts;

const Z: vocab::ZeroDivision = vocab::ZeroDivision::Nan;

/// ACC, F1, TPR, FPR, FNR, TNR in % (the order of `report::paper::RATE_NAMES`).
///
/// ```
/// use pipeline::results::{rates_pct, Counts};
/// // N = 10: ACC = 7/10, F1 = 2·3/(2·3 + 1 + 2) = 2/3, TPR = 3/5, FPR = 1/5, FNR = 2/5, TNR = 4/5.
/// let r = rates_pct(&Counts { tp: 3, fp: 1, tn: 4, fn_: 2 });
/// let by_hand = [70.0, 200.0 / 3.0, 60.0, 20.0, 40.0, 80.0];
/// for (got, want) in r.iter().zip(by_hand) {
///     assert!((got - want).abs() < 1e-9, "{got} vs {want}");
/// }
/// // 0/0 is NaN (shown as "n/a"), never 0.
/// assert!(rates_pct(&Counts::default()).iter().all(|v| v.is_nan()));
/// ```
pub fn rates_pct(c: &Counts) -> [f64; 6] {
    [
        c.accuracy(Z),
        c.f1(Z),
        c.tpr(Z),
        c.fpr(Z),
        c.fnr(Z),
        c.tnr(Z),
    ]
    .map(|v| 100.0 * v)
}

/// Anchors' "covering" = TP/(TP+FN).
///
/// ```
/// use pipeline::results::{covering, Counts};
/// // TP/(TP+FN) = 3/(3+1).
/// assert_eq!(covering(&Counts { tp: 3, fp: 5, tn: 0, fn_: 1 }), 0.75);
/// ```
pub fn covering(c: &Counts) -> f64 {
    c.tpr(Z)
}

/// The union "error" of the paper's Table 3 = FP/(FP+TP).
///
/// ```
/// use pipeline::results::{error_fdr, Counts};
/// // FP/(FP+TP) = 1/(1+3).
/// assert_eq!(error_fdr(&Counts { tp: 3, fp: 1, tn: 9, fn_: 9 }), 0.25);
/// assert!(error_fdr(&Counts::default()).is_nan());
/// ```
pub fn error_fdr(c: &Counts) -> f64 {
    c.fdr(Z)
}

/// Accuracy (TP + TN) / N.
///
/// ```
/// use pipeline::results::{accuracy, Counts};
/// // (TP + TN)/N = (3 + 5)/(3 + 1 + 5 + 1).
/// assert_eq!(accuracy(&Counts { tp: 3, fp: 1, tn: 5, fn_: 1 }), 0.8);
/// ```
pub fn accuracy(c: &Counts) -> f64 {
    c.accuracy(Z)
}

/// One SkopeRules model (one target class).
///
/// ```
/// use pipeline::results::{Counts, SkopeModel};
/// let m = SkopeModel {
///     target_class: "collision".into(),
///     params: "precision_min 0.5".into(),
///     rules: vec!["sigma <= 0.1".into()],
///     counts: Counts { tp: 2, fp: 0, tn: 3, fn_: 1 },
/// };
/// assert_eq!(m.rules.len(), 1);
/// ```
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SkopeModel {
    /// e.g. "collision" (target = the bad class) or "no collision".
    pub target_class: String,
    /// Chosen hyper-parameters, readable ("precision_min 0.5, n_estimators 100, ...").
    pub params: String,
    /// Rules in readable form, best first.
    pub rules: Vec<String>,
    /// Positive = this model's target class.
    pub counts: Counts,
}

/// The two SkopeRules models of one experiment (bad class first, then good class).
///
/// ```
/// use pipeline::results::{Counts, SkopeModel, SkopeResult};
/// let model = |class: &str, n_rules: usize| SkopeModel {
///     target_class: class.into(),
///     params: String::new(),
///     rules: vec!["sigma <= 0.1".into(); n_rules],
///     counts: Counts { tp: 1, fp: 1, tn: 1, fn_: 1 },
/// };
/// let r = SkopeResult { models: vec![model("collision", 2), model("no collision", 1)] };
/// assert_eq!(r.n_rules(), 3);
/// ```
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SkopeResult {
    /// Bad-outcome model, then good-outcome model.
    pub models: Vec<SkopeModel>,
}

impl SkopeResult {
    /// Rules of both models together.
    ///
    /// ```
    /// use pipeline::results::SkopeResult;
    /// assert_eq!(SkopeResult { models: vec![] }.n_rules(), 0);
    /// ```
    pub fn n_rules(&self) -> usize {
        self.models.iter().map(|m| m.rules.len()).sum()
    }
    /// Unweighted mean of the models' rates in % (the paper's Table 1 convention).
    ///
    /// ```
    /// use pipeline::results::{Counts, SkopeModel, SkopeResult};
    /// let model = |tp, fn_| SkopeModel {
    ///     target_class: String::new(),
    ///     params: String::new(),
    ///     rules: vec![],
    ///     counts: Counts { tp, fp: 0, tn: 2, fn_ },
    /// };
    /// // TPR 2/2 = 100 % and 0/2 = 0 %: the unweighted mean is 50 %.
    /// let r = SkopeResult { models: vec![model(2, 0), model(0, 2)] };
    /// assert_eq!(r.mean_rates_pct().unwrap()[2], 50.0);
    /// assert_eq!(SkopeResult { models: vec![] }.mean_rates_pct(), None);
    /// ```
    pub fn mean_rates_pct(&self) -> Option<[f64; 6]> {
        if self.models.is_empty() {
            return None;
        }
        let mut out = [0.0; 6];
        for m in &self.models {
            for (o, v) in out.iter_mut().zip(rates_pct(&m.counts)) {
                *o += v / self.models.len() as f64;
            }
        }
        Some(out)
    }
}

/// One safety region evaluated on the test part.
///
/// ```
/// use pipeline::results::{Counts, Method, RegionResult};
/// let r = RegionResult { method: Method::Ps, rho: 0.25, counts: Counts::default() };
/// // The method is written by its `regions.json` id.
/// let text = serde_json::to_string(&r).unwrap();
/// assert!(text.starts_with(r#"{"method":"ps","rho":0.25,"#), "{text}");
/// ```
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RegionResult {
    /// Classic, PS or CP.
    #[serde(with = "MethodDef")]
    pub method: Method,
    /// Its threshold ρ (S = {x : ρ̄(x) > ρ}).
    #[serde(with = "crate::exact")]
    pub rho: f64,
    /// On the test part, positive = +1.
    pub counts: Counts,
}

/// The classic / PS / CP regions of one experiment.
///
/// ```
/// use pipeline::results::{Counts, Method, RegionResult, RegionsResult};
/// let region = |method| RegionResult { method, rho: 0.0, counts: Counts::default() };
/// let r = RegionsResult { model: "libsvm fit".into(), regions: vec![region(Method::Classic), region(Method::Cp)] };
/// assert!(r.method(Method::Cp).is_some());
/// assert!(r.method(Method::Ps).is_none());
/// ```
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RegionsResult {
    /// Where the SVM came from ("the paper's exported SVM", "libsvm fit, C = 0.15, γ = 2").
    pub model: String,
    /// classic, PS, CP.
    pub regions: Vec<RegionResult>,
}

impl RegionsResult {
    /// The region of `method`.
    pub fn method(&self, method: Method) -> Option<&RegionResult> {
        self.regions.iter().find(|r| r.method == method)
    }
}

/// Anchors of the border points of one region, their union and its metrics (positive = +1).
///
/// ```
/// use pipeline::results::{AnchorsResult, Counts, Method};
/// let a = AnchorsResult {
///     method: Method::Cp,
///     border_points: 3,
///     anchors: vec![("sigma > 0.2".into(), 2), ("eta > 1".into(), 1)],
///     union: "sigma > 0.2 OR eta > 1".into(),
///     vs_method: Counts::default(),
///     vs_truth: Counts::default(),
///     validity: None, // the paper's union: no validity check, no simplification
/// };
/// // Under the paper every border point gives one anchor.
/// assert_eq!(a.anchors.iter().map(|(_, n)| n).sum::<usize>(), a.border_points);
/// ```
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct AnchorsResult {
    /// The region explained: PS or CP.
    #[serde(with = "MethodDef")]
    pub method: Method,
    /// Test points explained (inside the region, within the border band).
    pub border_points: usize,
    /// Distinct anchors with output +1 (readable), with how many border points gave each.
    pub anchors: Vec<(String, usize)>,
    /// The union as evaluated (readable).
    pub union: String,
    /// Against the region's own labels.
    pub vs_method: Counts,
    /// Against the ground truth labels.
    pub vs_truth: Counts,
    /// The validity check and the simplification (default mode; None under the paper, and then
    /// absent from `results.json`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub validity: Option<AnchorsValidity>,
}

/// Everything computed for one (target, features) pair.
///
/// ```
/// use pipeline::results::{Experiment, Features, Stage, Target};
/// let e = Experiment {
///     target: Target::Safe,
///     features: Features::Topological,
///     data: "hand-made".into(),
///     skope: Stage::NotRun("single class".into()),
///     regions: Stage::NotRun("single class".into()),
///     anchors: Stage::NotRun("no regions: single class".into()),
/// };
/// // The target is written by its CLI name.
/// assert!(serde_json::to_string(&e).unwrap().starts_with(r#"{"target":"safe","features":"topological","#));
/// ```
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Experiment {
    /// What +1 means.
    #[serde(with = "TargetDef")]
    pub target: Target,
    /// The inputs.
    pub features: Features,
    /// Where the data came from ("published ExpTopologicalCollision, its split", ...).
    pub data: String,
    /// SkopeRules.
    pub skope: Stage<SkopeResult>,
    /// SVM / PS / CP.
    pub regions: Stage<RegionsResult>,
    /// One per method (PS, CP).
    pub anchors: Stage<Vec<AnchorsResult>>,
}

/// The compliant rule from the safe and efficient anchors, evaluated on the compliant test part.
///
/// ```
/// use pipeline::results::{CompliantRule, Counts, Method};
/// let r = CompliantRule {
///     method: Method::Ps,
///     rule: "(sigma > 0.2) AND (eta > 1)".into(),
///     vs_truth: Counts { tp: 4, fp: 1, tn: 5, fn_: 0 },
/// };
/// assert_eq!(pipeline::results::covering(&r.vs_truth), 1.0); // 4/(4+0)
/// ```
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CompliantRule {
    /// Whose anchors it combines: PS or CP.
    #[serde(with = "MethodDef")]
    pub method: Method,
    /// The rule, readable.
    pub rule: String,
    /// Against the compliant ground truth (positive = compliant).
    pub vs_truth: Counts,
}

/// All results of a reproduction.
///
/// See [`Results::to_json`] and [`Results::unfinished`] for examples.
///
/// ```
/// use pipeline::results::{Features, Results, Stage, Target};
/// let r = Results {
///     source: "simulated".into(),
///     compat_paper: false,
///     experiments: vec![],
///     compliant_rules: Stage::NotRun("needs the anchors".into()),
///     compliant: Stage::NotRun("not analysed".into()),
///     gaps: vec![],
/// };
/// assert!(r.experiment(Target::Safe, Features::Topological).is_none());
/// ```
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Results {
    /// "published data" or "simulated".
    pub source: String,
    /// `--compat paper`?
    pub compat_paper: bool,
    /// One per (target, features) pair.
    pub experiments: Vec<Experiment>,
    /// The compliant rules (PS, CP), or why not.
    pub compliant_rules: Stage<Vec<CompliantRule>>,
    /// The compliant regions, box rule and calibrated box (default mode), or why not.
    pub compliant: Stage<CompliantAnalysis>,
    /// Free-text explanations of known gaps (navground version, labels, split...).
    pub gaps: Vec<String>,
}

/// What `results.json` and `figure_data.json` say about their numbers (their `format` field).
pub const JSON_FORMAT: &str = "toposafe reproduce 1: numbers are exact (the shortest decimal that reads back as the same binary64 value); \
a number that is not finite is the string \"NaN\", \"inf\" or \"-inf\" (JSON has none), so no NaN appears unless written so; \
+1 = the good outcome (safe / efficient / compliant); a stage is {\"done\": ...}, {\"not_run\": reason} (by design: the data cannot support it) or {\"failed\": reason}";

#[derive(Serialize)]
struct SavedRef<'a> {
    format: &'a str,
    results: &'a Results,
}

#[derive(Deserialize)]
struct Saved {
    format: String,
    results: Results,
}

/// Checks the `format` field of a saved file.
pub(crate) fn check_format(format: &str, what: &str) -> crate::Result<()> {
    if format != JSON_FORMAT {
        return Err(crate::Error::BadInput(format!(
            "{what}: format `{format}` is not this toposafe's (`{}`)",
            JSON_FORMAT.split(':').next().unwrap_or(JSON_FORMAT)
        )));
    }
    Ok(())
}

impl Results {
    /// `results.json`: pretty JSON with a `format` field ([`JSON_FORMAT`]); numbers exact.
    ///
    /// ```
    /// use pipeline::results::{Results, Stage};
    /// let r = Results {
    ///     source: "test".into(),
    ///     compat_paper: true,
    ///     experiments: vec![],
    ///     compliant_rules: Stage::NotRun("no anchors".into()),
    ///     compliant: Stage::NotRun("not analysed".into()),
    ///     gaps: vec!["a gap".into()],
    /// };
    /// let text = r.to_json().unwrap();
    /// assert!(text.contains("\"not_run\": \"no anchors\""));
    /// assert_eq!(Results::from_json(&text).unwrap(), r);
    /// ```
    pub fn to_json(&self) -> crate::Result<String> {
        Ok(serde_json::to_string_pretty(&SavedRef {
            format: JSON_FORMAT,
            results: self,
        })?)
    }

    /// Reads what [`Results::to_json`] wrote (bad input when it is not that).
    ///
    /// ```
    /// use pipeline::results::Results;
    /// // Anything but what `to_json` wrote is bad input, e.g. a missing or different `format`.
    /// assert!(Results::from_json("{}").is_err());
    /// let other = r#"{"format": "something else", "results": {"source": "", "compat_paper": false,
    ///     "experiments": [], "compliant_rules": {"not_run": "x"}, "gaps": []}}"#;
    /// assert!(Results::from_json(other).is_err());
    /// ```
    pub fn from_json(text: &str) -> crate::Result<Results> {
        let saved: Saved = serde_json::from_str(text).map_err(crate::Error::bad_input)?;
        check_format(&saved.format, "results")?;
        Ok(saved.results)
    }

    /// Every stage that produced nothing, in report order: per experiment SkopeRules, regions and
    /// Anchors, then the compliant rule.
    ///
    /// ```
    /// use pipeline::results::{Results, Stage};
    /// let r = Results {
    ///     source: "test".into(),
    ///     compat_paper: false,
    ///     experiments: vec![],
    ///     compliant_rules: Stage::NotRun("needs the anchors".into()),
    ///     compliant: Stage::NotRun("not analysed".into()),
    ///     gaps: vec![],
    /// };
    /// let u = r.unfinished();
    /// assert_eq!(u.len(), 1);
    /// assert_eq!(u[0].stage, "compliant rule");
    /// assert!(!u[0].why.is_failed());
    /// ```
    pub fn unfinished(&self) -> Vec<Unfinished> {
        let mut out = Vec::new();
        let mut push = |stage: String, why: Option<Missing>| {
            if let Some(why) = why {
                out.push(Unfinished { stage, why });
            }
        };
        for e in &self.experiments {
            let what = format!("({} / {})", e.target.name(), e.features.name());
            push(format!("SkopeRules {what}"), e.skope.missing());
            push(format!("SVM / PS / CP regions {what}"), e.regions.missing());
            push(format!("Anchors {what}"), e.anchors.missing());
        }
        push("compliant rule".into(), self.compliant_rules.missing());
        // Not run by design under --compat paper: only its failure is unfinished work.
        push(
            "compliant analysis".into(),
            self.compliant.missing().filter(|m| m.is_failed()),
        );
        out
    }

    /// The experiment of (target, features).
    ///
    /// ```
    /// use pipeline::results::{Experiment, Features, Results, Stage, Target};
    /// let e = |target| Experiment {
    ///     target,
    ///     features: Features::Behaviour,
    ///     data: String::new(),
    ///     skope: Stage::NotRun("x".into()),
    ///     regions: Stage::NotRun("x".into()),
    ///     anchors: Stage::NotRun("x".into()),
    /// };
    /// let r = Results {
    ///     source: String::new(),
    ///     compat_paper: false,
    ///     experiments: vec![e(Target::Safe), e(Target::Efficient)],
    ///     compliant_rules: Stage::NotRun("x".into()),
    ///     compliant: Stage::NotRun("not analysed".into()),
    ///     gaps: vec![],
    /// };
    /// assert_eq!(r.experiment(Target::Efficient, Features::Behaviour).unwrap().target, Target::Efficient);
    /// assert!(r.experiment(Target::Efficient, Features::Topological).is_none());
    /// ```
    pub fn experiment(&self, target: Target, features: Features) -> Option<&Experiment> {
        self.experiments
            .iter()
            .find(|e| e.target == target && e.features == features)
    }
}

#[cfg(test)]
mod tests;

/// Wall time and status of one pipeline stage.
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
pub struct StageTiming {
    /// The stage's name.
    pub stage: String,
    /// Wall time in seconds (0 for a stage that did not run).
    #[serde(with = "crate::exact")]
    pub seconds: f64,
    /// `ok`, or `not run: <reason>`, or `failed: <reason>`.
    pub status: String,
}
