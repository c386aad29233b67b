/// Errors of the report crate.
///
/// ```
/// // A figure with no points is a data error, named after the figure.
/// let err = report::plots::cloud_barcode("fig3", "Step 1000", "", &[], &[], 1.0, 0.0).unwrap_err();
/// assert!(matches!(err, report::Error::Data { .. }));
/// assert_eq!(err.to_string(), "barcode plot fig3: needs points and a positive finite cap");
/// ```
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// plotters failed to draw a figure (the message names the figure).
    #[error("drawing figure {figure}: {message}")]
    Plot {
        /// Id of the figure.
        figure: String,
        /// plotters' message.
        message: String,
    },
    /// The PNG encoder failed.
    #[error("encoding figure {figure} as PNG: {message}")]
    Png {
        /// Id of the figure.
        figure: String,
        /// The encoder's message.
        message: String,
    },
    /// Input data for a figure or table is inconsistent (lengths differ, empty, not finite...).
    #[error("{what}: {message}")]
    Data {
        /// The figure or table concerned (e.g. "pair plot fig6").
        what: String,
        /// What is wrong with its input.
        message: String,
    },
    /// Writing a CSV table failed.
    #[error("writing table {table} as CSV: {message}")]
    Csv {
        /// Id of the table.
        table: String,
        /// The CSV writer's message.
        message: String,
    },
    /// Writing a table as Parquet failed.
    #[error("writing table {table} as Parquet: {message}")]
    Parquet {
        /// Id of the table.
        table: String,
        /// The Parquet writer's message.
        message: String,
    },
    /// Serialising provenance.json failed.
    #[error("serialising provenance: {0}")]
    Json(#[from] serde_json::Error),
    /// A pipeline step of a reproduction failed (bad options, the analysis, the staging folder).
    #[error(transparent)]
    Pipeline(pipeline::Error),
    /// Writing a report file failed (the pipeline's crash-safe writer).
    #[error("writing the report: {0}")]
    Write(#[from] pipeline::Error),
    /// A saved file of a reproduction (results, figure data, provenance) cannot be read.
    #[error("{}: {message}", path.display())]
    Saved {
        /// The file.
        path: std::path::PathBuf,
        /// What is wrong.
        message: String,
    },
    /// Two tables or figures share an id (their file names would collide).
    #[error("duplicate {kind} id `{id}` (file names must be unique)")]
    DuplicateId {
        /// `"table"` or `"figure"`.
        kind: &'static str,
        /// The repeated id.
        id: String,
    },
}

impl Error {
    /// True when the error is the user's input (a pipeline bad-input error): exit 2 in the CLI,
    /// `ValueError` in the Python package.
    ///
    /// ```
    /// let e = report::Error::Pipeline(pipeline::Error::BadInput("--runs 0".into()));
    /// assert!(e.is_bad_input());
    /// assert!(!report::Error::Pipeline(pipeline::Error::Cancelled).is_bad_input());
    /// ```
    pub fn is_bad_input(&self) -> bool {
        matches!(self, Error::Pipeline(p) | Error::Write(p) if p.is_bad_input())
    }

    pub(crate) fn data(what: impl Into<String>, message: impl Into<String>) -> Self {
        Error::Data {
            what: what.into(),
            message: message.into(),
        }
    }
}
