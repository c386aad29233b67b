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

/// A key navground knows that toposafe does not use.
///
/// ```
/// use navsim::config::{COLLISION_YAML, parse};
///
/// // `record_twist` is a navground key toposafe does not record.
/// let yaml = format!("record_twist: true\n{COLLISION_YAML}");
/// let (_, warnings) = parse(&yaml)?;
/// assert_eq!(warnings.len(), 1);
/// assert_eq!(warnings[0].path, "record_twist");
/// assert_eq!(warnings[0].message, "known to navground but not used by toposafe; ignored");
/// # Ok::<(), navsim::ConfigError>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct ConfigWarning {
    /// Dotted key path, as in [`ConfigError::Key`].
    pub path: String,
    /// Why the key has no effect.
    pub message: String,
}

/// A [`ConfigError::Key`] at `path`.
pub(super) fn err(path: &str, message: impl Into<String>) -> ConfigError {
    ConfigError::Key {
        path: path.to_string(),
        message: message.into(),
    }
}
