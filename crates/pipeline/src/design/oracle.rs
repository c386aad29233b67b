//! What the search asks: whether one run at a parameter point meets the target. The simulator
//! answers it for a config; a test can answer it from a known probability (the trait is the seam).

use super::space::Dimension;
use crate::error::{Error, Result};
use crate::monitor::StreamRegions;
use navsim::config::Param;
use navsim::{ExperimentConfig, Semantics};
use std::path::Path;
use vocab::Outcome;

/// One Bernoulli trial of the target at a parameter point.
///
/// ```
/// use pipeline::design::{Dimension, Oracle};
/// /// Target met when the seed's low bit is set and x < 0.5: P = 1/2 on x < 0.5, else 0.
/// struct Half(Vec<Dimension>);
/// impl Oracle for Half {
///     fn dimensions(&self) -> &[Dimension] { &self.0 }
///     fn target(&self, point: &[f64], seed: u32) -> pipeline::Result<bool> {
///         Ok(point[0] < 0.5 && seed % 2 == 1)
///     }
///     fn describe(&self) -> String { "half".into() }
/// }
/// let o = Half(vec![Dimension { name: "x".into(), unit: "m".into(), from: 0.0, to: 1.0 }]);
/// assert!(o.target(&[0.2], 3).unwrap() && !o.target(&[0.7], 3).unwrap());
/// ```
pub trait Oracle: Sync {
    /// The searched parameters, each with its sampled range.
    fn dimensions(&self) -> &[Dimension];
    /// Whether the run seeded `seed` with the parameters at `point` (in the dimensions' units and
    /// order) meets the target (+1, the good outcome).
    fn target(&self, point: &[f64], seed: u32) -> Result<bool>;
    /// What the target is, for the report (e.g. `compliant: no collision and no deadlock`).
    fn describe(&self) -> String;
    /// Caveats the report must state about this target.
    fn notes(&self) -> Vec<String> {
        Vec::new()
    }
}

/// What a simulated run must do.
#[derive(Debug, Clone)]
pub enum Target {
    /// The run's own outcome: no collision (safe), no deadlock (efficient) or neither (compliant).
    Outcome(Outcome),
    /// The run's entropy statistics (mean, median, std, IQR of the whole series) land inside one
    /// region of a `toposafe regions --features topological` output.
    Region {
        /// The regions.
        regions: StreamRegions,
        /// The method followed (`classic`, `ps` or `cp`).
        method: String,
        /// The region's label (its +1 class).
        label: String,
        /// Where it was read from, for the report.
        dir: String,
    },
    /// The run's runs-table row satisfies a rule over the runs-table columns (e.g.
    /// `median_entropy <= 2.77 and safety_margin > 0.1`).
    Rule {
        /// The rule.
        rule: rules::Rule,
        /// Its text as read.
        text: String,
    },
}

impl Target {
    /// The target of `method`'s region in `dir` (`regions.json` + `model.json`).
    pub fn region(dir: &Path, method: &str) -> Result<Target> {
        let regions = StreamRegions::load(dir)?;
        if !regions.regions().iter().any(|(m, _)| m == method) {
            return Err(Error::BadInput(format!(
                "{}: region `{method}` has no usable threshold (usable: {}); choose another with --region-method",
                dir.join("regions.json").display(),
                regions
                    .regions()
                    .iter()
                    .map(|(m, _)| m.as_str())
                    .collect::<Vec<_>>()
                    .join(", ")
            )));
        }
        let path = dir.join("regions.json");
        let text = crate::inputs::read_text(&path, crate::inputs::InputKind::Binary)?;
        let json: serde_json::Value = serde_json::from_str(&text)
            .map_err(|e| Error::BadInput(format!("{}: not JSON: {e}", path.display())))?;
        let label = json["label"].as_str().unwrap_or("").to_string();
        Ok(Target::Region {
            regions,
            method: method.to_string(),
            label,
            dir: dir.display().to_string(),
        })
    }

    /// The first rule of `path`: a line `a < name <= b and ...` over the runs-table columns, or a
    /// skope-rules line `RULE k: IF ... THEN ...`; blank lines and `#` comments are skipped.
    pub fn rule(path: &Path) -> Result<Target> {
        let text = crate::inputs::read_text(path, crate::inputs::InputKind::Text)?;
        let Some((no, line)) = text
            .lines()
            .enumerate()
            .find(|(_, l)| !l.trim().is_empty() && !l.trim_start().starts_with('#'))
        else {
            return Err(Error::BadInput(format!(
                "{}: no rule; expected a line such as `median_entropy <= 2.77`",
                path.display()
            )));
        };
        let rule = rules::Rule::parse_skope_line(line, &vocab::schema::RUNS_COLUMNS)
            .map_err(|e| Error::BadInput(format!("{}:{}: {e}", path.display(), no + 1)))?;
        if rule.is_empty() {
            return Err(Error::BadInput(format!(
                "{}:{}: the empty rule `true` holds for every run; expected conditions on the runs-table columns",
                path.display(),
                no + 1
            )));
        }
        Ok(Target::Rule {
            rule,
            text: line.trim().to_string(),
        })
    }
}

/// The simulator as an oracle: the config with the searched parameters set to the point.
#[derive(Debug, Clone)]
pub struct SimulatorOracle {
    config: ExperimentConfig,
    semantics: Semantics,
    target: Target,
    dims: Vec<Dimension>,
}

/// The HL parameters the search may vary, with their units.
const SEARCHABLE: [(&str, &str); 3] = [("safety_margin", "m"), ("eta", "s"), ("tau", "s")];

fn param_mut<'a>(b: &'a mut navsim::config::HlConfig, name: &str) -> &'a mut Param {
    match name {
        "safety_margin" => &mut b.safety_margin,
        "eta" => &mut b.eta,
        _ => &mut b.tau,
    }
}

impl SimulatorOracle {
    /// The oracle of `config` for `target`: its searched dimensions are the HL parameters the
    /// config samples (`{sampler: uniform, from, to, once: true}` with `to > from`) in its one
    /// sampling group. Bad input: a config sampling none of σ, η, τ, one sampling per agent
    /// (`once: false`: a run then has no single parameter point), several sampling groups, or a
    /// target the config cannot produce (no deadlock within runs of at most 5 s, no collision
    /// with one agent).
    ///
    /// ```
    /// use pipeline::design::{Oracle, SimulatorOracle, Target};
    /// let mut cfg = navsim::ExperimentConfig::paper_deadlock();
    /// cfg.steps = 100;
    /// let o = SimulatorOracle::new(cfg.clone(), navsim::Semantics::default(), Target::Outcome(vocab::Outcome::Safe)).unwrap();
    /// let names: Vec<&str> = o.dimensions().iter().map(|d| d.name.as_str()).collect();
    /// assert_eq!(names, ["safety_margin", "eta", "tau"]);
    /// assert_eq!(o.dimensions()[0].to, 0.5);
    /// // 100 steps of 0.1 s = 10 s: deadlocks can be told (stuck before T_max - 5 s) ...
    /// assert!(SimulatorOracle::new(cfg.clone(), navsim::Semantics::default(), Target::Outcome(vocab::Outcome::Efficient)).is_ok());
    /// // ... not in 5 s.
    /// cfg.steps = 50;
    /// let e = SimulatorOracle::new(cfg, navsim::Semantics::default(), Target::Outcome(vocab::Outcome::Efficient)).unwrap_err();
    /// assert!(e.to_string().contains("cannot show a deadlock"), "{e}");
    /// ```
    pub fn new(config: ExperimentConfig, semantics: Semantics, target: Target) -> Result<Self> {
        let groups = &config.scenario.groups;
        let mut dims = Vec::new();
        for (g, group) in groups.iter().enumerate() {
            for (name, unit) in SEARCHABLE {
                let mut b = group.behavior.clone();
                match *param_mut(&mut b, name) {
                    Param::Uniform { once: false, .. } => {
                        return Err(Error::BadInput(format!(
                            "key `scenario.groups[{g}].behavior.{name}`: sampled per agent (once: false); design needs `once: true`, so that a run has one parameter point"
                        )));
                    }
                    Param::Uniform { from, to, .. } if to > from => {
                        if g > 0 {
                            return Err(Error::BadInput(format!(
                                "key `scenario.groups[{g}].behavior.{name}`: sampled in a second group; design searches the sampled parameters of one group"
                            )));
                        }
                        dims.push(Dimension {
                            name: name.into(),
                            unit: unit.into(),
                            from: from as f64,
                            to: to as f64,
                        });
                    }
                    _ => {}
                }
            }
        }
        if dims.is_empty() {
            return Err(Error::BadInput(
                "the config samples none of safety_margin, eta, tau (`{sampler: uniform, from, to, once: true}` with to > from); design searches sampled parameters".into(),
            ));
        }
        if let Target::Outcome(label) = target {
            let t_max = config.steps as f64 * config.time_step as f64;
            // An agent is stuck at the earliest after the first step, so a deadlock needs
            // T_max - 5 s beyond one time step.
            if label != Outcome::Safe
                && t_max - navsim::DEADLOCK_WINDOW_S <= config.time_step as f64
            {
                return Err(Error::BadInput(format!(
                    "target {}: runs of {} steps x {} s cannot show a deadlock (an agent stuck since before T_max - {} s); expected longer runs (--steps)",
                    label.name(),
                    config.steps,
                    config.time_step,
                    navsim::DEADLOCK_WINDOW_S
                )));
            }
            if label != Outcome::Efficient && config.agents() < 2 {
                return Err(Error::BadInput(format!(
                    "target {}: a config of {} agent cannot collide; expected at least 2 agents",
                    label.name(),
                    config.agents()
                )));
            }
        }
        Ok(SimulatorOracle {
            config,
            semantics,
            target,
            dims,
        })
    }

    /// The config of one run at `point`: the searched parameters set to constants (f32, as
    /// navground holds them).
    pub fn config_at(&self, point: &[f64]) -> ExperimentConfig {
        let mut cfg = self.config.clone();
        for (d, v) in self.dims.iter().zip(point) {
            *param_mut(&mut cfg.scenario.groups[0].behavior, &d.name) = Param::Const(*v as f32);
        }
        cfg
    }
}

impl Oracle for SimulatorOracle {
    fn dimensions(&self) -> &[Dimension] {
        &self.dims
    }

    fn target(&self, point: &[f64], seed: u32) -> Result<bool> {
        let cfg = self.config_at(point);
        let (row, _) = crate::runs::simulate_one(&cfg, seed, self.semantics, false)?;
        let o = &row.outcome;
        let safe = o.collisions.is_empty();
        let efficient = o.deadlocks == 0;
        Ok(match &self.target {
            Target::Outcome(Outcome::Safe) => safe,
            Target::Outcome(Outcome::Efficient) => efficient,
            Target::Outcome(Outcome::Compliant) => safe && efficient,
            Target::Region {
                regions, method, ..
            } => {
                let s = &row.stats;
                let inside = regions.inside(&[s.mean, s.median, s.std, s.iqr]);
                inside.iter().any(|(m, i)| m == method && *i)
            }
            Target::Rule { rule, .. } => {
                let mut values = vec![
                    o.seed as f64,
                    o.params.safety_margin as f64,
                    o.params.eta as f64,
                    o.params.tau as f64,
                    o.steps as f64,
                    o.collisions.len() as f64,
                    o.deadlocks as f64,
                ];
                values.extend(row.stats.values());
                rule.fires(&values)
            }
        })
    }

    fn describe(&self) -> String {
        match &self.target {
            Target::Outcome(l) => format!("{}: no {}", l.name(), l.bad_outcome()),
            Target::Region {
                method, label, dir, ..
            } => format!(
                "the run's entropy statistics inside the {method} region of {dir} (fitted for label {label})"
            ),
            Target::Rule { text, .. } => format!("the run satisfies the rule `{text}`"),
        }
    }

    fn notes(&self) -> Vec<String> {
        match &self.target {
            Target::Outcome(_) => Vec::new(),
            _ => vec!["The region's (or rule's) own guarantee was calibrated on runs whose parameters were drawn from the whole sampled box; it does not carry over to the parameters restricted to this box. The verified bound below, on the rate of runs landing inside it, is what holds.".to_string()],
        }
    }
}

impl Target {
    /// The target of a request: `label` itself, or, with a region (`dir`, method) or a rule
    /// file, "inside it". A region fitted for another label is bad input (its +1 class is not
    /// the target).
    ///
    /// ```
    /// use pipeline::design::Target;
    /// let t = Target::of_request(vocab::Outcome::Compliant, None, None).unwrap();
    /// assert!(matches!(t, Target::Outcome(vocab::Outcome::Compliant)));
    /// ```
    pub fn of_request(
        label: Outcome,
        region: Option<(&Path, &str)>,
        rule: Option<&Path>,
    ) -> Result<Target> {
        match (region, rule) {
            (Some(_), Some(_)) => Err(Error::BadInput(
                "--region-from and --rule-from: expected at most one".into(),
            )),
            (Some((dir, method)), None) => {
                let t = Target::region(dir, method)?;
                if let Target::Region { label: l, .. } = &t
                    && l != label.name()
                {
                    return Err(Error::BadInput(format!(
                        "{}: label `{l}`; the target is `{}` (fit the region with --label {})",
                        dir.join("regions.json").display(),
                        label.name(),
                        label.name()
                    )));
                }
                Ok(t)
            }
            (None, Some(path)) => Target::rule(path),
            (None, None) => Ok(Target::Outcome(label)),
        }
    }
}
