//! Which behaviour parameters a navground experiment samples (from its YAML, whose samplers say
//! so) and the values one run drew (from the run's recorded initial world).
//!
//! The runs table gets one column per behaviour property sampled in the first group: toposafe's
//! HL columns first in their order (`safety_margin`, `eta`, `tau`), then any other sampled
//! property by name. ORCA, say, samples no `eta`: its table has no `eta` column. The
//! value is the first agent's (with `once: true`, as in the paper, every agent of the run shares
//! it). Any other sampled key (another group's, or a non-behaviour key such as `radius`) is
//! listed as not in the table.

use crate::error::{Error, Result};
use serde::Deserialize;
use serde_json::Value;
use std::collections::HashMap;

/// The experiment facts the import reports.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct ExperimentInfo {
    /// Scenario type (`Cross`, `Corridor`, ...).
    pub scenario: Option<String>,
    /// Behaviour type of the first group (`HL`, `ORCA`, ...).
    pub behavior: Option<String>,
    /// Sampled behaviour properties of the first group, in table order.
    pub parameters: Vec<String>,
    /// Other sampled keys, as paths (`scenario.groups[1].behavior.tau`), by name: not in the table.
    pub not_in_table: Vec<String>,
}

#[derive(Deserialize)]
struct ExperimentDoc {
    scenario: Option<ScenarioDoc>,
}

#[derive(Deserialize)]
struct ScenarioDoc {
    #[serde(rename = "type")]
    kind: Option<String>,
    #[serde(default)]
    groups: Vec<serde_json::Map<String, Value>>,
}

fn is_sampler(v: &Value) -> bool {
    v.as_object().is_some_and(|m| m.contains_key("sampler"))
}

/// Sampled keys under `v` (a sampler, or a mapping holding some), as paths from `path`.
fn sampled_paths(path: &str, v: &Value, out: &mut Vec<String>) {
    if is_sampler(v) {
        out.push(path.to_string());
    } else if let Some(m) = v.as_object() {
        for (k, v) in m {
            sampled_paths(&format!("{path}.{k}"), v, out);
        }
    }
}

/// What the experiment YAML (navground's dump, root attribute `experiment`) samples. `source`
/// names the file in errors.
///
/// ```
/// use pipeline::import::experiment_info;
/// let yaml = "scenario:\n  type: Cross\n  groups:\n    - behavior:\n        type: HL\n        tau: {sampler: uniform, from: 0, to: 1}\n        eta: {sampler: uniform, from: 0, to: 1}\n        horizon: 5\n      radius: {sampler: uniform, from: 0.1, to: 0.2}\n";
/// let info = experiment_info(yaml, "data.h5").unwrap();
/// assert_eq!(info.behavior.as_deref(), Some("HL"));
/// // HL's columns in toposafe's order, whatever the YAML's.
/// assert_eq!(info.parameters, ["eta", "tau"]);
/// assert_eq!(info.not_in_table, ["scenario.groups[0].radius"]);
/// ```
pub fn experiment_info(yaml: &str, source: &str) -> Result<ExperimentInfo> {
    let doc: ExperimentDoc =
        serde_saphyr::from_str_with_options(yaml, yaml_options()).map_err(|e| {
            Error::BadInput(format!(
                "{source}: the recorded experiment YAML does not parse ({})",
                first_line(&e.to_string())
            ))
        })?;
    let Some(scenario) = doc.scenario else {
        return Ok(ExperimentInfo::default());
    };
    let mut info = ExperimentInfo {
        scenario: scenario.kind,
        ..ExperimentInfo::default()
    };
    let mut behaviour_sampled = Vec::new();
    for (g, group) in scenario.groups.iter().enumerate() {
        for (key, v) in group {
            let path = format!("scenario.groups[{g}].{key}");
            match (g, key.as_str(), v.as_object()) {
                (0, "behavior", Some(b)) => {
                    info.behavior = b.get("type").and_then(Value::as_str).map(str::to_string);
                    for (k, v) in b {
                        if is_sampler(v) {
                            behaviour_sampled.push(k.clone());
                        } else {
                            sampled_paths(&format!("{path}.{k}"), v, &mut info.not_in_table);
                        }
                    }
                }
                _ => sampled_paths(&path, v, &mut info.not_in_table),
            }
        }
    }
    for hl in vocab::schema::HL_PARAMETERS {
        if behaviour_sampled.iter().any(|k| k == hl) {
            info.parameters.push(hl.to_string());
        }
    }
    for k in behaviour_sampled {
        if !info.parameters.contains(&k) {
            info.parameters.push(k);
        }
    }
    Ok(info)
}

#[derive(Deserialize)]
struct WorldDoc {
    #[serde(default)]
    agents: Vec<AgentDoc>,
}

#[derive(Deserialize)]
struct AgentDoc {
    #[serde(default)]
    behavior: HashMap<String, Value>,
}

/// The values of `parameters` that the first agent of a recorded world (YAML) drew, as f32 (the
/// type navground stores them in; the YAML's 9 significant digits give the f32 back exactly).
///
/// ```
/// use pipeline::import::world_parameters;
/// let world = "agents:\n  - behavior:\n      type: HL\n      eta: 0.548813522\n      tau: 0.592844605\n";
/// let v = world_parameters(world, &["eta".into(), "tau".into()], "data.h5: group run_0").unwrap();
/// assert_eq!(v, [0.548813522f32, 0.592844605f32]);
/// let e = world_parameters(world, &["safety_margin".into()], "data.h5: group run_0").unwrap_err();
/// assert!(e.to_string().contains("safety_margin"), "{e}");
/// ```
pub fn world_parameters(yaml: &str, parameters: &[String], source: &str) -> Result<Vec<f32>> {
    let doc: WorldDoc = serde_saphyr::from_str_with_options(yaml, yaml_options()).map_err(|e| {
        Error::BadInput(format!(
            "{source}: the recorded world YAML does not parse ({})",
            first_line(&e.to_string())
        ))
    })?;
    let Some(agent) = doc.agents.first() else {
        return Err(Error::BadInput(format!(
            "{source}: the recorded world has no agents"
        )));
    };
    parameters
        .iter()
        .map(|p| {
            agent
                .behavior
                .get(p)
                .and_then(Value::as_f64)
                .filter(|v| v.is_finite())
                .map(|v| v as f32)
                .ok_or_else(|| {
                    Error::BadInput(format!(
                        "{source}: the recorded world's first agent has no numeric behavior.{p}"
                    ))
                })
        })
        .collect()
}

/// navground writes unbounded values as `.inf` (e.g. `max_angular_speed`): kept (as null), not
/// refused.
fn yaml_options() -> serde_saphyr::Options {
    serde_saphyr::options! { non_finite_float_policy: serde_saphyr::NonFiniteFloatPolicy::PassThrough }
}

fn first_line(s: &str) -> &str {
    s.lines().next().unwrap_or(s)
}
