/// Errors of the report crate.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// plotters failed to draw a figure (the message names the figure).
    #[error("drawing figure {figure}: {message}")]
    Plot { figure: String, message: String },
    /// The PNG encoder failed.
    #[error("encoding figure {figure} as PNG: {message}")]
    Png { figure: String, message: String },
    /// Input data for a figure or table is inconsistent (lengths differ, empty, not finite...).
    #[error("{what}: {message}")]
    Data { what: String, message: String },
    /// Writing a CSV table failed.
    #[error("writing table {table} as CSV: {message}")]
    Csv { table: String, message: String },
    /// Serialising provenance.json failed.
    #[error("serialising provenance: {0}")]
    Json(#[from] serde_json::Error),
    /// Two tables or figures share an id (their file names would collide).
    #[error("duplicate {kind} id `{id}` (file names must be unique)")]
    DuplicateId { kind: &'static str, id: String },
}

impl Error {
    pub(crate) fn data(what: impl Into<String>, message: impl Into<String>) -> Self {
        Error::Data {
            what: what.into(),
            message: message.into(),
        }
    }
}
