//! What parsing a configuration reports: errors (the run cannot proceed) and warnings.

/// A configuration error: the YAML could not be read, or a key has a wrong value.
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
