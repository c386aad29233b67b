//! The YAML walker: checks every mapping's keys against navground's schema (unknown keys are
//! errors with the closest valid key, known but unused keys are warnings) and builds the
//! [`ExperimentConfig`].

use super::error::{ConfigError, ConfigWarning, Unused, err};
use super::scalars::Quantity::{AngularSpeed, Duration, Length, Speed, Tolerance};
use super::scalars::{
    boolean, describe, join, nonneg_f32, number, path_or_root, pos_f32, required, required_number,
    show, show32, type_is, uint,
};
use super::schema::{
    CrossConfig, ExperimentConfig, GroupConfig, HlConfig, KinematicsConfig, Param,
};
use crate::semantics::Semantics;
use serde_json::{Map, Value};

/// Parses an experiment; returns the config and the warnings for keys it ignores. Missing keys
/// take navground's defaults; `scenario` (a `Cross` with at least one agent), and each group's
/// `kinematics`, `behavior` and `state_estimation` are required.
///
/// ```
/// let yaml = navsim::config::COLLISION_YAML.replace("steps: 2000", "steps: 100\nrecord_twist: true");
/// let (cfg, warnings) = navsim::parse(&yaml)?;
/// assert_eq!((cfg.steps, cfg.agents()), (100, 20));
/// assert_eq!(warnings[0].path, "record_twist");
///
/// let typo = navsim::config::COLLISION_YAML.replace("horizon:", "horizom:");
/// assert_eq!(
///     navsim::parse(&typo).unwrap_err().to_string(),
///     "key `scenario.groups[0].behavior.horizom`: unknown key (did you mean `horizon`?)"
/// );
/// # Ok::<(), navsim::ConfigError>(())
/// ```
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

impl Parser {
    /// Checks the keys of a mapping: `used` are read by toposafe, `ignored` are navground keys
    /// toposafe does not use (a warning: [`Unused::Unsupported`] unless the key is in `inert`),
    /// anything else is an error with the closest valid key.
    fn map<'a>(
        &mut self,
        v: &'a Value,
        path: &str,
        used: &[&str],
        ignored: &[&str],
    ) -> Result<&'a Map<String, Value>, ConfigError> {
        self.map_inert(v, path, used, ignored, &[])
    }

    /// [`Parser::map`] where the keys of `inert` (all also in `ignored`) do not change the runs.
    fn map_inert<'a>(
        &mut self,
        v: &'a Value,
        path: &str,
        used: &[&str],
        ignored: &[&str],
        inert: &[&str],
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
                let kind = if inert.contains(&key.as_str()) {
                    Unused::Inert
                } else {
                    Unused::Unsupported
                };
                self.warnings.push(ConfigWarning {
                    path: kp,
                    message: match kind {
                        Unused::Inert => "known to navground, does not change the runs; ignored",
                        Unused::Unsupported => {
                            "changes the experiment navground would simulate; not implemented by toposafe"
                        }
                    }
                    .into(),
                    kind,
                });
                continue;
            }
            let closest = used
                .iter()
                .chain(ignored)
                .min_by_key(|c| strsim::levenshtein(key, c))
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
        // Recording flags, names and threading: none changes a run.
        let m = self.map_inert(root, "", USED, IGNORED, IGNORED)?;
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
            time_step: pos_f32(m, "", "time_step", 0.1, Duration)?,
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
        type_is(m, path, "Cross", "scenario")?;
        let d = CrossConfig::default();
        let mut c = CrossConfig {
            side: pos_f32(m, path, "side", d.side, Length)?,
            tolerance: nonneg_f32(m, path, "tolerance", d.tolerance, Length)?,
            agent_margin: nonneg_f32(m, path, "agent_margin", d.agent_margin, Length)?,
            target_margin: nonneg_f32(m, path, "target_margin", d.target_margin, Length)?,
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
        let agents = c.groups.iter().map(|g| g.number).sum::<usize>();
        if agents == 0 {
            return Err(err(
                &gpath,
                "the scenario has zero agents (set `number` >= 1 in a group)",
            ));
        }
        start_square(m, path, &c, agents)?;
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
        const INERT: &[&str] = &["name", "color", "id", "tags"];
        let m = self.map_inert(v, path, USED, IGNORED, INERT)?;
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
        let (k, kp) = required(m, path, "kinematics", "a 2WDiff kinematics")?;
        let kin = self.kinematics(k, &kp)?;
        let (b, bp) = required(m, path, "behavior", "an HL behavior")?;
        let behavior = self.behavior(b, &bp)?;
        let (s, sp) = required(m, path, "state_estimation", "a Bounded state estimation")?;
        let range = self.state_estimation(s, &sp)?;
        Ok(GroupConfig {
            number: number as usize,
            radius: nonneg_f32(m, path, "radius", d.radius, Length)?,
            control_period: nonneg_f32(m, path, "control_period", d.control_period, Duration)?,
            speed_tolerance: match m.get("speed_tolerance") {
                None => None,
                Some(_) => Some(nonneg_f32(m, path, "speed_tolerance", 0.01, Tolerance)?),
            },
            angular_speed_tolerance: nonneg_f32(
                m,
                path,
                "angular_speed_tolerance",
                d.angular_speed_tolerance,
                Tolerance,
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
            wheel_axis: pos_f32(m, path, "wheel_axis", d.wheel_axis, Length)?,
            max_speed: nonneg_f32(m, path, "max_speed", d.max_speed, Speed)?,
            max_forward_speed: nonneg_f32(
                m,
                path,
                "max_forward_speed",
                d.max_forward_speed,
                Speed,
            )?,
            max_backward_speed: nonneg_f32(
                m,
                path,
                "max_backward_speed",
                d.max_backward_speed,
                Speed,
            )?,
            max_angular_speed: nonneg_f32(
                m,
                path,
                "max_angular_speed",
                d.max_angular_speed,
                AngularSpeed,
            )?,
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
        let resolution = get(self, "resolution", d.resolution)?;
        if let Param::Const(r) = resolution
            && (r.fract() != 0.0 || r.abs() > i32::MAX as f32)
        {
            return Err(err(
                &join(path, "resolution"),
                format!(
                    "{r} is not an integer: navground reads `resolution` as an int (navground 0.2.2 and 0.7.0 fail to build the world with a non-integer value); expected a whole number, clamped to 1..=361"
                ),
            ));
        }
        Ok(HlConfig {
            optimal_speed: opt(self, "optimal_speed")?,
            optimal_angular_speed: opt(self, "optimal_angular_speed")?,
            horizon: get(self, "horizon", d.horizon)?,
            safety_margin: get(self, "safety_margin", d.safety_margin)?,
            tau: get(self, "tau", d.tau)?,
            eta: get(self, "eta", d.eta)?,
            aperture: get(self, "aperture", d.aperture)?,
            resolution,
            barrier_angle: get(self, "barrier_angle", d.barrier_angle)?,
            epsilon: get(self, "epsilon", d.epsilon)?,
            rotation_tau: get(self, "rotation_tau", d.rotation_tau)?,
        })
    }

    fn state_estimation(&mut self, v: &Value, path: &str) -> Result<f32, ConfigError> {
        const USED: &[&str] = &["type", "range", "range_of_view"];
        const IGNORED: &[&str] = &["update_static_obstacles"];
        // Only matters with obstacles, which are refused themselves.
        let m = self.map_inert(v, path, USED, IGNORED, IGNORED)?;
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
        nonneg_f32(m, path, key, 1.0, Length)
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
                if (to - from).is_infinite() {
                    let spread =
                        m["to"].as_f64().unwrap_or(0.0) - m["from"].as_f64().unwrap_or(0.0);
                    return Err(err(
                        path,
                        format!(
                            "to - from = {} is out of range: expected at most 3.4e38 (navground draws r·(to - from) + from in 32-bit floats)",
                            show(spread)
                        ),
                    ));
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

/// The smallest half-width `p = side/2 - target_margin` of the square the Cross agents start in:
/// 2^-63, so that `p²` is a normal f32 (the messages write it as 1.1e-19, and `side >= 2p` as
/// 2.2e-19).
pub(super) const MIN_HALF_WIDTH: f32 = 1.0842022e-19;

/// The Cross start square must hold two or more agents apart: they are drawn in `[-p, p]²` with
/// `p = max(side/2 - target_margin, 0)` (`scenarios/cross.rs`, as navground). At `p = 0` they all
/// start at the centre, and so small a `p` that squared distances underflow puts them on one point
/// as far as f32 can tell; either way the initial spacing divides 0 by 0 (NaN positions, as
/// navground 0.2.2 and 0.7.0 give). One agent has no partner, so any margin works for it.
fn start_square(
    m: &Map<String, Value>,
    path: &str,
    c: &CrossConfig,
    agents: usize,
) -> Result<(), ConfigError> {
    if agents < 2 {
        return Ok(());
    }
    const WHY: &str = "the agents start in [-p, p]² with p = side/2 - target_margin, and at p = 0 (or so small that squared distances underflow to 0 in 32-bit floats) they start on one point, where the initial spacing divides 0 by 0";
    let written = |key: &str, dflt: f32| match m.get(key).and_then(Value::as_f64) {
        Some(x) => show(x),
        None => format!("{} (the default)", show32(dflt)),
    };
    let half = 0.5 * c.side;
    if half < MIN_HALF_WIDTH {
        return Err(err(
            &join(path, "side"),
            format!(
                "{} is out of range: with {agents} agents expected a finite length >= 2.2e-19 (at most 3.4e38): {WHY}",
                written("side", c.side),
            ),
        ));
    }
    // `side` and `target_margin` are finite and >= 0 here, so the difference is never NaN.
    if half - c.target_margin < MIN_HALF_WIDTH {
        return Err(err(
            &join(path, "target_margin"),
            format!(
                "{} is out of range: with {agents} agents expected a length < side/2 = {} (by at least 1.1e-19): {WHY}",
                written("target_margin", c.target_margin),
                show32(half),
            ),
        ));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::yaml::COLLISION_YAML;

    fn key_error(yaml: &str) -> ConfigError {
        parse(yaml).expect_err("the config has an unknown key")
    }

    #[test]
    fn unknown_key_names_the_closest_valid_key() {
        let e = key_error(&COLLISION_YAML.replace("horizon: 5.0", "horizom: 5.0"));
        assert_eq!(
            e.to_string(),
            "key `scenario.groups[0].behavior.horizom`: unknown key (did you mean `horizon`?)"
        );
        let e = key_error(&COLLISION_YAML.replace("time_step: 0.1", "timestep: 0.1"));
        assert_eq!(
            e.to_string(),
            "key `timestep`: unknown key (did you mean `time_step`?)"
        );
    }

    /// Among equally close keys the first of the used keys, then of the ignored ones, wins.
    #[test]
    fn ties_go_to_the_first_listed_key() {
        let e = key_error(&COLLISION_YAML.replace("steps: 2000", "steps: 2000\nx: 1"));
        assert_eq!(e.to_string(), "key `x`: unknown key (did you mean `runs`?)");
    }
}
