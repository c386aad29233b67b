//! The pipeline's typed errors. Every error is one of three kinds, which front ends map to their
//! own conventions (the CLI: bad input = exit 2, internal = exit 1; Python: `ValueError` /
//! `RuntimeError`; a cancelled run: `KeyboardInterrupt`). The message is one line: the context
//! chain joined by `: `, naming the file, line, column or key where the input is wrong.

use std::fmt::Display;

/// Result of a pipeline function.
pub type Result<T, E = Error> = std::result::Result<T, E>;

/// A pipeline error.
///
/// ```
/// use pipeline::error::{Context, Error};
/// let e: pipeline::Result<()> = Err(Error::BadInput("--runs 0: expected at least 1".into()));
/// let e = e.context("simulate").unwrap_err();
/// assert!(e.is_bad_input());
/// assert_eq!(e.to_string(), "simulate: --runs 0: expected at least 1");
/// ```
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// The user's input is wrong (a file, a value, an option); the message says where and what was
    /// expected.
    #[error("{0}")]
    BadInput(String),
    /// Anything else: an environment failure (I/O, memory) or a bug, with its context chain.
    #[error("{0}")]
    Internal(String),
    /// The progress hook asked to stop; nothing half-written was published.
    #[error("cancelled")]
    Cancelled,
}

impl Error {
    /// A bad-input error from any displayable error, flattening its source chain into one line.
    ///
    /// ```
    /// use pipeline::Error;
    ///
    /// // A parse error of the user's value.
    /// let e = Error::bad_input("0,5".parse::<f64>().unwrap_err());
    /// assert!(e.is_bad_input());
    /// assert_eq!(e.to_string(), "invalid float literal");
    /// ```
    pub fn bad_input<E: Into<Flat>>(err: E) -> Error {
        Error::BadInput(err.into().0)
    }

    /// An internal error from a message.
    ///
    /// ```
    /// use pipeline::Error;
    ///
    /// let e = Error::internal("cache corrupted");
    /// assert!(!e.is_bad_input() && matches!(e, Error::Internal(_)));
    /// assert_eq!(e.to_string(), "cache corrupted");
    /// ```
    pub fn internal(msg: impl Into<String>) -> Error {
        Error::Internal(msg.into())
    }

    /// True for [`Error::BadInput`].
    ///
    /// ```
    /// use pipeline::Error;
    ///
    /// assert!(Error::BadInput("--runs 0".into()).is_bad_input());
    /// assert!(!Error::internal("disk full").is_bad_input());
    /// assert!(!Error::Cancelled.is_bad_input());
    /// ```
    pub fn is_bad_input(&self) -> bool {
        matches!(self, Error::BadInput(_))
    }

    fn with_prefix(self, ctx: impl Display) -> Error {
        match self {
            Error::BadInput(m) => Error::BadInput(join(&ctx.to_string(), &m)),
            Error::Internal(m) => Error::Internal(join(&ctx.to_string(), &m)),
            Error::Cancelled => Error::Cancelled,
        }
    }
}

/// `ctx: msg`, without repeating `msg` when the context already contains it.
fn join(ctx: &str, msg: &str) -> String {
    if ctx.contains(msg) {
        ctx.to_string()
    } else {
        format!("{ctx}: {msg}")
    }
}

/// An error flattened to one line: its display and those of its sources, joined by `: `, each
/// part dropped when an earlier one already contains it.
///
/// ```
/// use pipeline::error::Flat;
///
/// #[derive(Debug, thiserror::Error)]
/// #[error("reading runs.csv")]
/// struct Reading(#[source] std::num::ParseIntError);
///
/// #[derive(Debug, thiserror::Error)]
/// #[error("bad seed: {0}")]
/// struct BadSeed(#[source] std::num::ParseIntError);
///
/// let cause = || "x1".parse::<u32>().unwrap_err();
/// // The source's message is appended...
/// assert_eq!(Flat::from(Reading(cause())).0, "reading runs.csv: invalid digit found in string");
/// // ...unless the error's own message already contains it.
/// assert_eq!(Flat::from(BadSeed(cause())).0, "bad seed: invalid digit found in string");
/// ```
pub struct Flat(pub String);

impl<E: std::error::Error> From<E> for Flat {
    fn from(e: E) -> Flat {
        let mut parts: Vec<String> = Vec::new();
        let mut cur: Option<&dyn std::error::Error> = Some(&e);
        while let Some(err) = cur {
            let s = err.to_string().replace('\n', " ");
            if !parts.iter().any(|p| p.contains(&s)) {
                parts.push(s);
            }
            cur = err.source();
        }
        Flat(parts.join(": "))
    }
}

macro_rules! internal_from {
    ($($t:ty),* $(,)?) => {$(
        impl From<$t> for Error {
            fn from(e: $t) -> Error {
                Error::Internal(Flat::from(e).0)
            }
        }
    )*};
}
internal_from!(
    std::io::Error,
    serde_json::Error,
    csv::Error,
    parquet::errors::ParquetError,
    arrow_schema::ArrowError,
    std::num::ParseIntError,
    std::num::ParseFloatError,
    std::string::FromUtf8Error,
    safety::Error,
    rules::RuleError,
    rules::skope::SkopeError,
    rules::anchors::AnchorError,
    navsim::ConfigError,
);

/// anyhow-style context on any result whose error converts into [`Error`]; the kind is kept.
///
/// ```
/// use pipeline::error::{Context, Error};
///
/// // On an Option: None becomes an internal error.
/// let none: Option<u32> = None;
/// assert_eq!(none.context("no seed column").unwrap_err().to_string(), "no seed column");
/// // The kind is kept, contexts stack outermost first, and `with_context` builds its text only on
/// // error.
/// let r: Result<(), Error> = Err(Error::BadInput("line 3: expected 4 fields".into()));
/// let e = r.with_context(|| format!("{}", "runs.csv")).context("regions").unwrap_err();
/// assert!(e.is_bad_input());
/// assert_eq!(e.to_string(), "regions: runs.csv: line 3: expected 4 fields");
/// ```
pub trait Context<T> {
    /// Prefixes the error with `ctx`.
    fn context(self, ctx: impl Display) -> Result<T>;
    /// Prefixes the error with the context `f` builds (only on error).
    fn with_context<C: Display, F: FnOnce() -> C>(self, f: F) -> Result<T>;
}

impl<T, E: Into<Error>> Context<T> for std::result::Result<T, E> {
    fn context(self, ctx: impl Display) -> Result<T> {
        self.map_err(|e| e.into().with_prefix(ctx))
    }
    fn with_context<C: Display, F: FnOnce() -> C>(self, f: F) -> Result<T> {
        self.map_err(|e| e.into().with_prefix(f()))
    }
}

impl<T> Context<T> for Option<T> {
    fn context(self, ctx: impl Display) -> Result<T> {
        self.ok_or_else(|| Error::Internal(ctx.to_string()))
    }
    fn with_context<C: Display, F: FnOnce() -> C>(self, f: F) -> Result<T> {
        self.ok_or_else(|| Error::Internal(f().to_string()))
    }
}

/// Returns early with an internal error built like `format!`.
#[macro_export]
macro_rules! bail {
    ($($arg:tt)*) => {
        return Err($crate::error::Error::Internal(format!($($arg)*)))
    };
}
