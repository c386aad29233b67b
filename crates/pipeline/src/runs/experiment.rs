//! Experiment configs: the paper's presets, a YAML file or text in navground's schema, and the
//! overrides of the CLI's sweep flags.

use crate::error::{Error, Result};
use navsim::ExperimentConfig;
use std::path::PathBuf;

/// The paper's embedded experiments.
///
/// ```
/// use navsim::config::Param;
/// use pipeline::runs::{ConfigSource, Overrides, Preset, load_experiment};
///
/// let sigma_max = |p| {
///     let e = load_experiment(&ConfigSource::Preset(p), Overrides::default()).unwrap();
///     match e.config.scenario.groups[0].behavior.safety_margin {
///         Param::Uniform { to, .. } => (e.name, e.config.steps, to),
///         other => panic!("{other:?}"),
///     }
/// };
/// assert_eq!(sigma_max(Preset::Collision), ("<preset collision>".into(), 2000, 0.1));
/// assert_eq!(sigma_max(Preset::Deadlock), ("<preset deadlock>".into(), 2000, 0.5));
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Preset {
    /// σ_max 0.1, 2000 steps (the collision experiment).
    Collision,
    /// σ_max 0.5, 2000 steps (the deadlock experiment).
    Deadlock,
}

/// Where an experiment config comes from.
///
/// ```
/// use pipeline::runs::{ConfigSource, Overrides, load_experiment};
///
/// let dir = tempfile::tempdir().unwrap();
/// let path = dir.path().join("exp.yaml");
/// std::fs::write(&path, navsim::config::COLLISION_YAML.replace("steps: 2000", "steps: 300")).unwrap();
/// let e = load_experiment(&ConfigSource::File(path.clone()), Overrides::default()).unwrap();
/// assert_eq!((e.config.steps, e.name), (300, path.display().to_string()));
/// // A config error is bad input prefixed by the file.
/// std::fs::write(&path, navsim::config::COLLISION_YAML.replace("horizon:", "horizom:")).unwrap();
/// let err = load_experiment(&ConfigSource::File(path.clone()), Overrides::default()).unwrap_err();
/// assert!(err.is_bad_input() && err.to_string().starts_with(&format!("{}: key `", path.display())));
/// // Text is named as asked.
/// let text = ConfigSource::Text { yaml: "runs: [".into(), name: "<yaml string>".into() };
/// let err = load_experiment(&text, Overrides::default()).unwrap_err().to_string();
/// assert!(err.starts_with("<yaml string>: "), "{err}");
/// ```
#[derive(Clone, Debug)]
pub enum ConfigSource {
    /// A YAML file in navground's schema.
    File(PathBuf),
    /// One of the paper's embedded configs.
    Preset(Preset),
    /// YAML text in navground's schema, named `name` in messages (e.g. `<yaml string>`).
    Text {
        /// The YAML (JSON is YAML too).
        yaml: String,
        /// What messages call it.
        name: String,
    },
}

/// Overrides of the config's sweep keys (the CLI's `--runs`, `--run-index`, `--steps`).
///
/// ```
/// use pipeline::runs::{ConfigSource, Overrides, Preset, load_experiment};
///
/// let preset = ConfigSource::Preset(Preset::Collision);
/// let over = Overrides { runs: Some(5), run_index: Some(100), steps: Some(50), ..Default::default() };
/// let c = load_experiment(&preset, over).unwrap().config;
/// assert_eq!((c.runs, c.run_index, c.steps), (5, 100, 50));
/// // Seeds are u32: run_index + runs may reach 2^32 but not exceed it.
/// let last = Overrides { runs: Some(1), run_index: Some(u32::MAX), ..Default::default() };
/// assert!(load_experiment(&preset, last).is_ok());
/// let beyond = Overrides { runs: Some(2), ..last };
/// assert_eq!(
///     load_experiment(&preset, beyond).unwrap_err().to_string(),
///     "run_index 4294967295 + runs 2 exceeds the 32-bit seed range"
/// );
/// ```
#[derive(Clone, Copy, Debug, Default)]
pub struct Overrides {
    /// Number of runs.
    pub runs: Option<u32>,
    /// First run index = first seed.
    pub run_index: Option<u32>,
    /// Maximal steps per run.
    pub steps: Option<u32>,
    /// Run a config whose keys toposafe does not implement anyway (they are recorded in
    /// [`Experiment::unsupported`]); refused by default.
    pub allow_unsupported: bool,
}

/// A loaded experiment: the parsed config (overrides applied), its YAML text, and the warnings
/// for keys navground knows but toposafe ignores (`key path`, message).
///
/// ```
/// use pipeline::runs::{ConfigSource, Overrides, load_experiment};
///
/// let dir = tempfile::tempdir().unwrap();
/// let path = dir.path().join("exp.yaml");
/// let yaml = format!("record_twist: true\n{}", navsim::config::COLLISION_YAML);
/// std::fs::write(&path, &yaml).unwrap();
/// let e = load_experiment(&ConfigSource::File(path.clone()), Overrides { runs: Some(2), ..Default::default() }).unwrap();
/// // The text is kept as read (overrides apply to `config` only).
/// assert_eq!((e.yaml, e.config.runs), (yaml, 2));
/// assert_eq!(
///     e.warnings,
///     [("record_twist".to_string(), "known to navground, does not change the runs; ignored".to_string())]
/// );
/// // A key that changes the experiment (initial positions) is refused, naming it...
/// let inits = navsim::config::COLLISION_YAML.replace("      number: 20", "      number: 20\n      position: [0, 0]");
/// std::fs::write(&path, &inits).unwrap();
/// let err = load_experiment(&ConfigSource::File(path.clone()), Overrides::default()).unwrap_err();
/// assert!(err.to_string().contains("key `scenario.groups[0].position`"), "{err}");
/// // ... unless asked to run anyway: then it is recorded.
/// let anyway = Overrides { allow_unsupported: true, ..Default::default() };
/// let e = load_experiment(&ConfigSource::File(path), anyway).unwrap();
/// assert_eq!(e.unsupported, ["scenario.groups[0].position"]);
/// ```
#[derive(Clone, Debug)]
pub struct Experiment {
    /// The parsed config.
    pub config: ExperimentConfig,
    /// The YAML text it was parsed from.
    pub yaml: String,
    /// Ignored keys: (key path, message).
    pub warnings: Vec<(String, String)>,
    /// Key paths that change the experiment but were ignored (`allow_unsupported`).
    pub unsupported: Vec<String>,
    /// Name for messages: the file path or `<preset collision>`.
    pub name: String,
}

/// Loads and validates an experiment config.
///
/// ```
/// use pipeline::runs::{ConfigSource, Overrides, Preset, load_experiment};
/// let e = load_experiment(&ConfigSource::Preset(Preset::Deadlock), Overrides { runs: Some(3), ..Default::default() }).unwrap();
/// assert_eq!(e.config.runs, 3);
/// ```
pub fn load_experiment(source: &ConfigSource, over: Overrides) -> Result<Experiment> {
    let (text, name) = match source {
        ConfigSource::File(path) => {
            let text = crate::inputs::read_text(path, crate::inputs::InputKind::Text)?;
            (text, path.display().to_string())
        }
        ConfigSource::Preset(Preset::Deadlock) => (
            navsim::config::DEADLOCK_YAML.to_string(),
            "<preset deadlock>".into(),
        ),
        ConfigSource::Preset(Preset::Collision) => (
            navsim::config::COLLISION_YAML.to_string(),
            "<preset collision>".into(),
        ),
        ConfigSource::Text { yaml, name } => (yaml.clone(), name.clone()),
    };
    let (mut cfg, warnings) =
        navsim::parse(&text).map_err(|e| Error::BadInput(format!("{name}: {e}")))?;
    let unsupported: Vec<String> = warnings
        .iter()
        .filter(|w| w.kind == navsim::config::Unused::Unsupported)
        .map(|w| w.path.clone())
        .collect();
    if let (Some(first), false) = (unsupported.first(), over.allow_unsupported) {
        let more = match unsupported.len() {
            1 => String::new(),
            n => format!(" (and {} more: {})", n - 1, unsupported[1..].join(", ")),
        };
        return Err(Error::BadInput(format!(
            "{name}: key `{first}`{more}: changes the experiment navground would simulate, and toposafe does not implement it (it simulates {}); remove it, or pass --allow-unsupported to run without it (the ignored keys are recorded)",
            navsim::config::SUPPORTED
        )));
    }
    if let Some(r) = over.runs {
        cfg.runs = r;
    }
    if let Some(r) = over.run_index {
        cfg.run_index = r;
    }
    if let Some(s) = over.steps {
        cfg.steps = s;
    }
    if (cfg.run_index as u64) + (cfg.runs as u64) > (u32::MAX as u64) + 1 {
        return Err(Error::BadInput(format!(
            "run_index {} + runs {} exceeds the 32-bit seed range",
            cfg.run_index, cfg.runs
        )));
    }
    Ok(Experiment {
        config: cfg,
        yaml: text,
        warnings: warnings
            .into_iter()
            .map(|w| (w.path.to_string(), w.message.to_string()))
            .collect(),
        unsupported,
        name,
    })
}
