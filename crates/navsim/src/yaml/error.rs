//! What parsing a configuration reports: errors (the run cannot proceed) and warnings.

/// A configuration error: the YAML could not be read, or a key has a wrong value.
///
/// ```
/// use navsim::config::{COLLISION_YAML, ConfigError, parse};
///
/// // Not YAML at all: an unclosed flow sequence.
/// let broken = COLLISION_YAML.replace("steps: 2000", "steps: [2000");
/// assert!(matches!(parse(&broken), Err(ConfigError::Yaml(_))));
/// // Valid YAML, wrong value: the error names the key.
/// let negative = COLLISION_YAML.replace("steps: 2000", "steps: -5");
/// assert!(matches!(parse(&negative), Err(ConfigError::Key { path, .. }) if path == "steps"));
/// ```
#[derive(Debug, thiserror::Error, PartialEq)]
pub enum ConfigError {
    /// Malformed YAML (the message carries line and column).
    #[error("malformed YAML: {0}")]
    Yaml(String),
    /// A key path (e.g. `scenario.groups[0].number`) and what was wrong with it.
    #[error("key `{path}`: {message}")]
    Key {
        /// Dotted key path with list indices; `<root>` for the document itself.
        path: String,
        /// What is wrong, e.g. `unknown key (did you mean `horizon`?)`.
        message: String,
    },
}

/// A key navground knows that toposafe does not use: either it does not change the simulated
/// runs ([`Unused::Inert`]: a recording flag, a name, a colour) or it does and toposafe does not
/// implement it ([`Unused::Unsupported`]: obstacles, walls, initial poses, accelerations,
/// modulations, ...), which callers must refuse unless asked to run anyway.
///
/// ```
/// use navsim::config::{COLLISION_YAML, Unused, parse};
///
/// // `record_twist` is a navground key toposafe does not record: inert.
/// let yaml = format!("record_twist: true\n{COLLISION_YAML}");
/// let (_, warnings) = parse(&yaml)?;
/// assert_eq!(warnings.len(), 1);
/// assert_eq!((warnings[0].path.as_str(), warnings[0].kind), ("record_twist", Unused::Inert));
/// assert_eq!(warnings[0].message, "known to navground, does not change the runs; ignored");
/// // Obstacles change the experiment: unsupported.
/// let yaml = COLLISION_YAML.replace("  type: Cross", "  type: Cross\n  obstacles: []");
/// let (_, warnings) = parse(&yaml)?;
/// assert_eq!((warnings[0].path.as_str(), warnings[0].kind), ("scenario.obstacles", Unused::Unsupported));
/// # Ok::<(), navsim::ConfigError>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct ConfigWarning {
    /// Dotted key path, as in [`ConfigError::Key`].
    pub path: String,
    /// Why the key is not used.
    pub message: String,
    /// Whether ignoring it changes the experiment.
    pub kind: Unused,
}

/// Why a navground key is not used by toposafe.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Unused {
    /// It does not change the simulated runs (recording flags, names, colours, threads).
    Inert,
    /// It changes the experiment navground would simulate, and toposafe does not implement it.
    Unsupported,
}

/// What toposafe simulates, for messages about unsupported keys.
pub const SUPPORTED: &str = "a Cross scenario of groups of 2WDiff agents with the HL behavior and Bounded state estimation, HL parameters constant or sampled uniformly";

/// A [`ConfigError::Key`] at `path`.
pub(super) fn err(path: &str, message: impl Into<String>) -> ConfigError {
    ConfigError::Key {
        path: path.to_string(),
        message: message.into(),
    }
}
