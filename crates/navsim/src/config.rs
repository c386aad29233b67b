//! Experiment configuration in navground's own YAML schema (the subset the Cross / HL / 2WDiff
//! experiment uses). Keys navground knows but toposafe ignores produce [`ConfigWarning`]s; keys
//! navground does not know are errors naming the key path and the closest valid key.

use crate::semantics::Semantics;
use serde_json::{Map, Value};

/// The paper's collision experiment (`ExpTopologicalCollision/configTopological.yaml`, σ_max 0.1).
pub const COLLISION_YAML: &str = include_str!("../configs/collision.yaml");
/// The paper's deadlock experiment (`ExpTopologicalDeadlock/configTopological.yaml`, σ_max 0.5).
pub const DEADLOCK_YAML: &str = include_str!("../configs/deadlock.yaml");

/// A configuration error: the YAML could not be read, or a key has a wrong value.
#[derive(Debug, thiserror::Error, PartialEq)]
pub enum ConfigError {
    /// Malformed YAML (the message carries line and column).
    #[error("malformed YAML: {0}")]
    Yaml(String),
    /// A key path (e.g. `scenario.groups[0].number`) and what was wrong with it.
    #[error("key `{path}`: {message}")]
    Key { path: String, message: String },
}

/// A key navground knows that toposafe does not use.
#[derive(Debug, Clone, PartialEq)]
pub struct ConfigWarning {
    pub path: String,
    pub message: String,
}

/// A parameter: a constant, or navground's `{sampler: uniform, from, to, once}`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Param {
    Const(f32),
    /// `once: true` draws one value per run shared by every agent; otherwise each agent draws.
    Uniform {
        from: f32,
        to: f32,
        once: bool,
    },
}

/// HL behaviour parameters (navground defaults in [`HlConfig::default`]).
#[derive(Debug, Clone, PartialEq)]
pub struct HlConfig {
    /// m/s; `None` = the kinematics' max speed.
    pub optimal_speed: Option<Param>,
    /// rad/s; `None` = the kinematics' max angular speed.
    pub optimal_angular_speed: Option<Param>,
    /// m
    pub horizon: Param,
    /// m
    pub safety_margin: Param,
    /// s (relaxation time; 0 disables relaxation)
    pub tau: Param,
    /// s (time to collision kept)
    pub eta: Param,
    /// rad
    pub aperture: Param,
    /// number of directions in [-aperture, aperture]
    pub resolution: Param,
    /// rad
    pub barrier_angle: Param,
    /// m
    pub epsilon: Param,
    /// s
    pub rotation_tau: Param,
}

impl Default for HlConfig {
    fn default() -> Self {
        use crate::f32math::{HALF_PI_F, PI_F};
        Self {
            optimal_speed: None,
            optimal_angular_speed: None,
            horizon: Param::Const(5.0),
            safety_margin: Param::Const(0.0),
            tau: Param::Const(0.125),
            eta: Param::Const(0.5),
            aperture: Param::Const(PI_F),
            resolution: Param::Const(101.0),
            barrier_angle: Param::Const(HALF_PI_F),
            epsilon: Param::Const(0.0),
            rotation_tau: Param::Const(0.5),
        }
    }
}

/// 2WDiff kinematics (m, m/s, rad/s).
#[derive(Debug, Clone, PartialEq)]
pub struct KinematicsConfig {
    pub wheel_axis: f32,
    pub max_speed: f32,
    pub max_forward_speed: f32,
    pub max_backward_speed: f32,
    pub max_angular_speed: f32,
}

impl Default for KinematicsConfig {
    fn default() -> Self {
        Self {
            wheel_axis: 1.0,
            max_speed: f32::INFINITY,
            max_forward_speed: f32::INFINITY,
            max_backward_speed: 0.0,
            max_angular_speed: f32::INFINITY,
        }
    }
}

/// One agent group.
#[derive(Debug, Clone, PartialEq)]
pub struct GroupConfig {
    pub number: usize,
    /// m
    pub radius: f32,
    /// s (0 = every step)
    pub control_period: f32,
    /// m/s; `None` = controller default 0.01 (0.2.2 ignores the key, see [`Semantics`])
    pub speed_tolerance: Option<f32>,
    /// rad/s (0.7.0 only)
    pub angular_speed_tolerance: f32,
    pub kinematics: KinematicsConfig,
    pub behavior: HlConfig,
    /// Bounded state estimation range, m.
    pub range: f32,
}

impl Default for GroupConfig {
    fn default() -> Self {
        Self {
            number: 0,
            radius: 0.0,
            control_period: 0.0,
            speed_tolerance: None,
            angular_speed_tolerance: 0.01,
            kinematics: KinematicsConfig::default(),
            behavior: HlConfig::default(),
            range: 1.0,
        }
    }
}

/// The Cross scenario.
#[derive(Debug, Clone, PartialEq)]
pub struct CrossConfig {
    /// m
    pub side: f32,
    /// m (waypoint tolerance)
    pub tolerance: f32,
    /// m
    pub agent_margin: f32,
    /// m
    pub target_margin: f32,
    pub add_safety_to_agent_margin: bool,
    pub groups: Vec<GroupConfig>,
}

impl Default for CrossConfig {
    fn default() -> Self {
        Self {
            side: 2.0,
            tolerance: 0.25,
            agent_margin: 0.1,
            target_margin: 0.5,
            add_safety_to_agent_margin: true,
            groups: Vec::new(),
        }
    }
}

/// A whole experiment.
#[derive(Debug, Clone, PartialEq)]
pub struct ExperimentConfig {
    pub steps: u32,
    /// s
    pub time_step: f32,
    pub runs: u32,
    pub run_index: u32,
    pub record_pose: bool,
    pub record_collisions: bool,
    pub record_deadlocks: bool,
    pub save_directory: Option<String>,
    pub terminate_when_all_idle_or_stuck: bool,
    /// toposafe extension key `semantics: navground-0.2 | navground-0.7`.
    pub semantics: Option<Semantics>,
    pub scenario: CrossConfig,
}

impl ExperimentConfig {
    /// Total number of agents.
    pub fn agents(&self) -> usize {
        self.scenario.groups.iter().map(|g| g.number).sum()
    }

    /// The embedded paper collision config (σ_max 0.1).
    pub fn paper_collision() -> Self {
        parse(COLLISION_YAML).expect("embedded config parses").0
    }

    /// The embedded paper deadlock config (σ_max 0.5).
    pub fn paper_deadlock() -> Self {
        parse(DEADLOCK_YAML).expect("embedded config parses").0
    }
}

/// Parses an experiment; returns the config and the warnings for keys it ignores.
pub fn parse(yaml: &str) -> Result<(ExperimentConfig, Vec<ConfigWarning>), ConfigError> {
    let root: Value = serde_saphyr::from_str(yaml)
        .map_err(|e| ConfigError::Yaml(e.to_string().replace('\n', " ")))?;
    let mut p = Parser {
        warnings: Vec::new(),
    };
    let cfg = p.experiment(&root)?;
    Ok((cfg, p.warnings))
}

struct Parser {
    warnings: Vec<ConfigWarning>,
}

fn err(path: &str, message: impl Into<String>) -> ConfigError {
    ConfigError::Key {
        path: path.to_string(),
        message: message.into(),
    }
}

fn join(path: &str, key: &str) -> String {
    if path.is_empty() {
        key.to_string()
    } else {
        format!("{path}.{key}")
    }
}

fn describe(v: &Value) -> String {
    match v {
        Value::Null => "null".into(),
        Value::Bool(b) => format!("boolean {b}"),
        Value::Number(n) => format!("number {n}"),
        Value::String(s) => format!("string {s:?}"),
        Value::Array(_) => "a list".into(),
        Value::Object(_) => "a mapping".into(),
    }
}

fn levenshtein(a: &str, b: &str) -> usize {
    let b: Vec<char> = b.chars().collect();
    let mut prev: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.chars().enumerate() {
        let mut cur = vec![i + 1];
        for (j, cb) in b.iter().enumerate() {
            let sub = prev[j] + usize::from(ca != *cb);
            cur.push(sub.min(prev[j + 1] + 1).min(cur[j] + 1));
        }
        prev = cur;
    }
    prev[b.len()]
}

impl Parser {
    /// Checks the keys of a mapping: `used` are read by toposafe, `ignored` are navground keys
    /// toposafe does not use (warning), anything else is an error with the closest valid key.
    fn map<'a>(
        &mut self,
        v: &'a Value,
        path: &str,
        used: &[&str],
        ignored: &[&str],
    ) -> Result<&'a Map<String, Value>, ConfigError> {
        let m = v.as_object().ok_or_else(|| {
            err(
                path_or_root(path),
                format!("expected a mapping, got {}", describe(v)),
            )
        })?;
        for key in m.keys() {
            if used.contains(&key.as_str()) {
                continue;
            }
            let kp = join(path, key);
            if ignored.contains(&key.as_str()) {
                self.warnings.push(ConfigWarning {
                    path: kp,
                    message: "known to navground but not used by toposafe; ignored".into(),
                });
                continue;
            }
            let closest = used
                .iter()
                .chain(ignored)
                .min_by_key(|c| levenshtein(key, c))
                .copied()
                .unwrap_or("");
            return Err(err(&kp, format!("unknown key (did you mean `{closest}`?)")));
        }
        Ok(m)
    }

    fn experiment(&mut self, root: &Value) -> Result<ExperimentConfig, ConfigError> {
        const USED: &[&str] = &[
            "steps",
            "time_step",
            "runs",
            "run_index",
            "scenario",
            "record_pose",
            "record_collisions",
            "record_deadlocks",
            "save_directory",
            "terminate_when_all_idle_or_stuck",
            "semantics",
        ];
        const IGNORED: &[&str] = &[
            "record_twist",
            "record_cmd",
            "record_actuated_cmd",
            "record_target",
            "record_safety_violation",
            "record_task_events",
            "record_neighbors",
            "record_efficacy",
            "record_world",
            "record_seeds",
            "record_scenario_properties",
            "record_sensing",
            "record_time",
            "record_all",
            "name",
            "reset_uids",
            "run_mp",
            "number_of_threads",
        ];
        let m = self.map(root, "", USED, IGNORED)?;
        let scenario = m
            .get("scenario")
            .ok_or_else(|| err("scenario", "missing (a Cross scenario is required)"))?;
        let semantics = match m.get("semantics") {
            None => None,
            Some(Value::String(s)) => {
                Some(s.parse::<Semantics>().map_err(|e| err("semantics", e))?)
            }
            Some(v) => {
                return Err(err(
                    "semantics",
                    format!(
                        "expected navground-0.2 or navground-0.7, got {}",
                        describe(v)
                    ),
                ));
            }
        };
        let cfg = ExperimentConfig {
            steps: uint(m, "", "steps", 1000)?,
            time_step: pos_f32(m, "", "time_step", 0.1)?,
            runs: uint(m, "", "runs", 1)?,
            run_index: uint(m, "", "run_index", 0)?,
            record_pose: boolean(m, "", "record_pose", false)?,
            record_collisions: boolean(m, "", "record_collisions", false)?,
            record_deadlocks: boolean(m, "", "record_deadlocks", false)?,
            save_directory: match m.get("save_directory") {
                None | Some(Value::Null) => None,
                Some(Value::String(s)) => Some(s.clone()),
                Some(v) => {
                    return Err(err(
                        "save_directory",
                        format!("expected a path string, got {}", describe(v)),
                    ));
                }
            },
            terminate_when_all_idle_or_stuck: boolean(
                m,
                "",
                "terminate_when_all_idle_or_stuck",
                true,
            )?,
            semantics,
            scenario: self.cross(scenario, "scenario")?,
        };
        Ok(cfg)
    }

    fn cross(&mut self, v: &Value, path: &str) -> Result<CrossConfig, ConfigError> {
        const USED: &[&str] = &[
            "type",
            "side",
            "tolerance",
            "agent_margin",
            "target_margin",
            "add_safety_to_agent_margin",
            "groups",
        ];
        const IGNORED: &[&str] = &[
            "obstacles",
            "walls",
            "bounding_box",
            "property_samplers",
            "inits",
        ];
        let m = self.map(v, path, USED, IGNORED)?;
        match m.get("type") {
            Some(Value::String(t)) if t == "Cross" => {}
            Some(Value::String(t)) => {
                return Err(err(
                    &join(path, "type"),
                    format!("unknown scenario type `{t}` (toposafe supports `Cross`)"),
                ));
            }
            Some(v) => {
                return Err(err(
                    &join(path, "type"),
                    format!("expected a scenario type string, got {}", describe(v)),
                ));
            }
            None => return Err(err(&join(path, "type"), "missing (expected `Cross`)")),
        }
        let d = CrossConfig::default();
        let mut c = CrossConfig {
            side: nonneg_f32(m, path, "side", d.side)?,
            tolerance: nonneg_f32(m, path, "tolerance", d.tolerance)?,
            agent_margin: nonneg_f32(m, path, "agent_margin", d.agent_margin)?,
            target_margin: nonneg_f32(m, path, "target_margin", d.target_margin)?,
            add_safety_to_agent_margin: boolean(m, path, "add_safety_to_agent_margin", true)?,
            groups: Vec::new(),
        };
        let gpath = join(path, "groups");
        let groups = match m.get("groups") {
            Some(Value::Array(a)) => a,
            Some(v) => {
                return Err(err(
                    &gpath,
                    format!("expected a list of agent groups, got {}", describe(v)),
                ));
            }
            None => {
                return Err(err(
                    &gpath,
                    "missing (at least one agent group is required)",
                ));
            }
        };
        for (k, g) in groups.iter().enumerate() {
            c.groups.push(self.group(g, &format!("{gpath}[{k}]"))?);
        }
        if c.groups.iter().map(|g| g.number).sum::<usize>() == 0 {
            return Err(err(
                &gpath,
                "the scenario has zero agents (set `number` >= 1 in a group)",
            ));
        }
        Ok(c)
    }

    fn group(&mut self, v: &Value, path: &str) -> Result<GroupConfig, ConfigError> {
        const USED: &[&str] = &[
            "type",
            "number",
            "radius",
            "control_period",
            "speed_tolerance",
            "angular_speed_tolerance",
            "kinematics",
            "behavior",
            "state_estimation",
        ];
        const IGNORED: &[&str] = &[
            "name",
            "color",
            "id",
            "tags",
            "task",
            "position",
            "orientation",
            "velocity",
            "x",
            "y",
        ];
        let m = self.map(v, path, USED, IGNORED)?;
        if let Some(t) = m.get("type")
            && !t.is_string()
        {
            return Err(err(
                &join(path, "type"),
                format!("expected an agent type label string, got {}", describe(t)),
            ));
        }
        let d = GroupConfig::default();
        let number: u32 = uint(m, path, "number", 0)?;
        let kin = match m.get("kinematics") {
            Some(k) => self.kinematics(k, &join(path, "kinematics"))?,
            None => {
                return Err(err(
                    &join(path, "kinematics"),
                    "missing (expected a 2WDiff kinematics)",
                ));
            }
        };
        let behavior = match m.get("behavior") {
            Some(b) => self.behavior(b, &join(path, "behavior"))?,
            None => {
                return Err(err(
                    &join(path, "behavior"),
                    "missing (expected an HL behavior)",
                ));
            }
        };
        let range = match m.get("state_estimation") {
            Some(s) => self.state_estimation(s, &join(path, "state_estimation"))?,
            None => {
                return Err(err(
                    &join(path, "state_estimation"),
                    "missing (expected a Bounded state estimation)",
                ));
            }
        };
        Ok(GroupConfig {
            number: number as usize,
            radius: nonneg_f32(m, path, "radius", d.radius)?,
            control_period: nonneg_f32(m, path, "control_period", d.control_period)?,
            speed_tolerance: match m.get("speed_tolerance") {
                None => None,
                Some(_) => Some(nonneg_f32(m, path, "speed_tolerance", 0.01)?),
            },
            angular_speed_tolerance: nonneg_f32(
                m,
                path,
                "angular_speed_tolerance",
                d.angular_speed_tolerance,
            )?,
            kinematics: kin,
            behavior,
            range,
        })
    }

    fn kinematics(&mut self, v: &Value, path: &str) -> Result<KinematicsConfig, ConfigError> {
        const USED: &[&str] = &[
            "type",
            "wheel_axis",
            "max_speed",
            "max_forward_speed",
            "max_backward_speed",
            "max_angular_speed",
        ];
        const IGNORED: &[&str] = &[
            "max_acceleration",
            "max_angular_acceleration",
            "moi",
            "mass",
        ];
        let m = self.map(v, path, USED, IGNORED)?;
        type_is(m, path, "2WDiff", "kinematics")?;
        let d = KinematicsConfig::default();
        let k = KinematicsConfig {
            wheel_axis: pos_f32(m, path, "wheel_axis", d.wheel_axis)?,
            max_speed: nonneg_f32(m, path, "max_speed", d.max_speed)?,
            max_forward_speed: nonneg_f32(m, path, "max_forward_speed", d.max_forward_speed)?,
            max_backward_speed: nonneg_f32(m, path, "max_backward_speed", d.max_backward_speed)?,
            max_angular_speed: nonneg_f32(m, path, "max_angular_speed", d.max_angular_speed)?,
        };
        Ok(k)
    }

    fn behavior(&mut self, v: &Value, path: &str) -> Result<HlConfig, ConfigError> {
        const USED: &[&str] = &[
            "type",
            "optimal_speed",
            "optimal_angular_speed",
            "horizon",
            "safety_margin",
            "tau",
            "eta",
            "aperture",
            "resolution",
            "barrier_angle",
            "epsilon",
            "rotation_tau",
        ];
        const IGNORED: &[&str] = &[
            "heading",
            "path_look_ahead",
            "path_tau",
            "social_margin",
            "assume_cmd_is_actuated",
            "modulations",
            "radius",
            "enabled",
        ];
        let m = self.map(v, path, USED, IGNORED)?;
        type_is(m, path, "HL", "behavior")?;
        let d = HlConfig::default();
        let opt = |p: &mut Self, key: &str| -> Result<Option<Param>, ConfigError> {
            match m.get(key) {
                None => Ok(None),
                Some(v) => p.param(v, &join(path, key)).map(Some),
            }
        };
        let get = |p: &mut Self, key: &str, dflt: Param| -> Result<Param, ConfigError> {
            Ok(opt(p, key)?.unwrap_or(dflt))
        };
        Ok(HlConfig {
            optimal_speed: opt(self, "optimal_speed")?,
            optimal_angular_speed: opt(self, "optimal_angular_speed")?,
            horizon: get(self, "horizon", d.horizon)?,
            safety_margin: get(self, "safety_margin", d.safety_margin)?,
            tau: get(self, "tau", d.tau)?,
            eta: get(self, "eta", d.eta)?,
            aperture: get(self, "aperture", d.aperture)?,
            resolution: get(self, "resolution", d.resolution)?,
            barrier_angle: get(self, "barrier_angle", d.barrier_angle)?,
            epsilon: get(self, "epsilon", d.epsilon)?,
            rotation_tau: get(self, "rotation_tau", d.rotation_tau)?,
        })
    }

    fn state_estimation(&mut self, v: &Value, path: &str) -> Result<f32, ConfigError> {
        const USED: &[&str] = &["type", "range", "range_of_view"];
        const IGNORED: &[&str] = &["update_static_obstacles"];
        let m = self.map(v, path, USED, IGNORED)?;
        type_is(m, path, "Bounded", "state_estimation")?;
        if m.contains_key("range") && m.contains_key("range_of_view") {
            return Err(err(
                path,
                "give either `range` or its alias `range_of_view`, not both",
            ));
        }
        let key = if m.contains_key("range_of_view") {
            "range_of_view"
        } else {
            "range"
        };
        nonneg_f32(m, path, key, 1.0)
    }

    fn param(&mut self, v: &Value, path: &str) -> Result<Param, ConfigError> {
        match v {
            Value::Number(_) => Ok(Param::Const(number(v, path)?)),
            Value::Object(_) => {
                let m = self.map(v, path, &["sampler", "from", "to", "once"], &[])?;
                match m.get("sampler") {
                    Some(Value::String(s)) if s == "uniform" => {}
                    Some(Value::String(s)) => {
                        return Err(err(
                            &join(path, "sampler"),
                            format!("sampler `{s}` is not supported by toposafe (only `uniform`)"),
                        ));
                    }
                    Some(v) => {
                        return Err(err(
                            &join(path, "sampler"),
                            format!("expected a sampler name, got {}", describe(v)),
                        ));
                    }
                    None => {
                        return Err(err(&join(path, "sampler"), "missing (expected `uniform`)"));
                    }
                }
                let from = required_number(m, path, "from")?;
                let to = required_number(m, path, "to")?;
                if to < from {
                    return Err(err(path, format!("`to` ({to}) is below `from` ({from})")));
                }
                Ok(Param::Uniform {
                    from,
                    to,
                    once: boolean(m, path, "once", false)?,
                })
            }
            _ => Err(err(
                path,
                format!(
                    "expected a number or a {{sampler: uniform, from, to, once}} mapping, got {}",
                    describe(v)
                ),
            )),
        }
    }
}

fn path_or_root(path: &str) -> &str {
    if path.is_empty() { "<root>" } else { path }
}

fn type_is(
    m: &Map<String, Value>,
    path: &str,
    expected: &str,
    what: &str,
) -> Result<(), ConfigError> {
    let kp = join(path, "type");
    match m.get("type") {
        Some(Value::String(t)) if t == expected => Ok(()),
        Some(Value::String(t)) => Err(err(
            &kp,
            format!("unknown {what} type `{t}` (toposafe supports `{expected}`)"),
        )),
        Some(v) => Err(err(
            &kp,
            format!("expected a {what} type string, got {}", describe(v)),
        )),
        None => Err(err(&kp, format!("missing (expected `{expected}`)"))),
    }
}

fn number(v: &Value, path: &str) -> Result<f32, ConfigError> {
    match v.as_f64() {
        Some(x) if x.is_finite() => Ok(x as f32),
        _ => Err(err(path, format!("expected a number, got {}", describe(v)))),
    }
}

fn required_number(m: &Map<String, Value>, path: &str, key: &str) -> Result<f32, ConfigError> {
    let kp = join(path, key);
    m.get(key)
        .ok_or_else(|| err(&kp, "missing (expected a number)"))
        .and_then(|v| number(v, &kp))
}

fn nonneg_f32(
    m: &Map<String, Value>,
    path: &str,
    key: &str,
    dflt: f32,
) -> Result<f32, ConfigError> {
    let kp = join(path, key);
    match m.get(key) {
        None => Ok(dflt),
        Some(v) => {
            let x = number(v, &kp)?;
            if x < 0.0 {
                return Err(err(&kp, format!("expected a non-negative number, got {x}")));
            }
            Ok(x)
        }
    }
}

fn pos_f32(m: &Map<String, Value>, path: &str, key: &str, dflt: f32) -> Result<f32, ConfigError> {
    let x = nonneg_f32(m, path, key, dflt)?;
    if x <= 0.0 {
        return Err(err(
            &join(path, key),
            format!("expected a positive number, got {x}"),
        ));
    }
    Ok(x)
}

fn uint(m: &Map<String, Value>, path: &str, key: &str, dflt: u32) -> Result<u32, ConfigError> {
    let kp = join(path, key);
    match m.get(key) {
        None => Ok(dflt),
        Some(v) => match v.as_i64() {
            Some(x) if x < 0 => Err(err(
                &kp,
                format!("expected a non-negative integer, got {x}"),
            )),
            Some(x) if x > u32::MAX as i64 => Err(err(&kp, format!("integer {x} is too large"))),
            Some(x) => Ok(x as u32),
            None => Err(err(
                &kp,
                format!("expected a non-negative integer, got {}", describe(v)),
            )),
        },
    }
}

fn boolean(m: &Map<String, Value>, path: &str, key: &str, dflt: bool) -> Result<bool, ConfigError> {
    match m.get(key) {
        None => Ok(dflt),
        Some(Value::Bool(b)) => Ok(*b),
        Some(v) => Err(err(
            &join(path, key),
            format!("expected true or false, got {}", describe(v)),
        )),
    }
}
