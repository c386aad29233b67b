//! Whether a stage ran: done, not run by design (for want of data), or failed.

use serde::{Deserialize, Serialize};

/// A stage's output, or why it is missing: not run by design, or failed.
///
/// *Not run by design* means the data cannot support the stage (too few calibration points for
/// the PS / CP guarantee, a part with a single class, no border point to explain, ...) or a stage
/// it needs was not run by design; a reproduction with such stages is complete (exit 0), and its
/// summary lists them. *Failed* means an error (a corrupt input read late, an internal error) or
/// a stage it needs failed; a reproduction with a failed stage is incomplete (the CLI exits 1 and
/// does not publish the report). Both reasons are shown in the report as `not run: <reason>`,
/// where a stage that failed itself starts its reason with `failed: `.
///
/// ```
/// use pipeline::results::{Missing, Stage};
/// let s: Stage<u32> = Stage::from_result(Err(Missing::NotRun("calibration set too small".into())));
/// assert!(!s.is_failed());
/// assert_eq!(s.reason(), "calibration set too small");
/// let f: Stage<u32> = Missing::Failed("failed: bad file".into()).into_stage();
/// assert!(f.is_failed() && f.as_done().is_none());
/// ```
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Stage<T> {
    /// It ran and produced this.
    Done(T),
    /// It did not run, by design, for this reason (shown as `not run: <reason>`).
    NotRun(String),
    /// It failed, or a stage it needs failed; the reason as shown after "not run: " (a stage's
    /// own failure reads `failed: <error>`).
    Failed(String),
}

impl<T> Stage<T> {
    /// The output, if it ran.
    ///
    /// ```
    /// use pipeline::results::Stage;
    /// assert_eq!(Stage::Done(7u32).as_done(), Some(&7));
    /// assert_eq!(Stage::<u32>::NotRun("too few points".into()).as_done(), None);
    /// ```
    pub fn as_done(&self) -> Option<&T> {
        match self {
            Stage::Done(t) => Some(t),
            Stage::NotRun(_) | Stage::Failed(_) => None,
        }
    }

    /// The reason it did not run (either kind), or "" when done.
    ///
    /// ```
    /// use pipeline::results::Stage;
    /// assert_eq!(Stage::Done(1u8).reason(), "");
    /// assert_eq!(Stage::<u8>::Failed("failed: bad file".into()).reason(), "failed: bad file");
    /// ```
    pub fn reason(&self) -> &str {
        match self {
            Stage::Done(_) => "",
            Stage::NotRun(r) | Stage::Failed(r) => r,
        }
    }

    /// True when it failed (an error, not a lack of data).
    ///
    /// ```
    /// use pipeline::results::Stage;
    /// assert!(Stage::<u8>::Failed("failed: bad file".into()).is_failed());
    /// // Not run by design is not a failure, and neither is done.
    /// assert!(!Stage::<u8>::NotRun("single class".into()).is_failed());
    /// assert!(!Stage::Done(1u8).is_failed());
    /// ```
    pub fn is_failed(&self) -> bool {
        matches!(self, Stage::Failed(_))
    }

    /// Why it is missing, or `None` when done.
    ///
    /// ```
    /// use pipeline::results::{Missing, Stage};
    /// assert_eq!(Stage::Done(1u8).missing(), None);
    /// let s = Stage::<u8>::NotRun("single class".into());
    /// assert_eq!(s.missing(), Some(Missing::NotRun("single class".into())));
    /// ```
    pub fn missing(&self) -> Option<Missing> {
        match self {
            Stage::Done(_) => None,
            Stage::NotRun(r) => Some(Missing::NotRun(r.clone())),
            Stage::Failed(r) => Some(Missing::Failed(r.clone())),
        }
    }

    /// `Done` from `Ok`, else the kind and reason of the error.
    ///
    /// ```
    /// use pipeline::results::{Missing, Stage};
    /// assert_eq!(Stage::from_result(Ok(3u8)), Stage::Done(3));
    /// let f: Stage<u8> = Stage::from_result(Err(Missing::Failed("failed: io".into())));
    /// assert_eq!(f, Stage::Failed("failed: io".into()));
    /// ```
    pub fn from_result(r: std::result::Result<T, Missing>) -> Stage<T> {
        match r {
            Ok(t) => Stage::Done(t),
            Err(m) => m.into_stage(),
        }
    }
}

/// Why a stage produced nothing: not run by design, or failed (see [`Stage`]).
///
/// ```
/// use pipeline::results::Missing;
/// let m = Missing::Failed("failed: bad file".into());
/// assert_eq!(m.after("no SVM: "), Missing::Failed("no SVM: failed: bad file".into()));
/// assert_eq!(m.reason(), "failed: bad file");
/// ```
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Missing {
    /// Not run by design (the data cannot support it), with the reason as shown.
    NotRun(String),
    /// Failed, with the reason as shown.
    Failed(String),
}

impl Missing {
    /// The reason as shown after "not run: ".
    pub fn reason(&self) -> &str {
        match self {
            Missing::NotRun(r) | Missing::Failed(r) => r,
        }
    }

    /// True for [`Missing::Failed`].
    ///
    /// ```
    /// use pipeline::results::Missing;
    /// assert!(Missing::Failed("failed: io".into()).is_failed());
    /// assert!(!Missing::NotRun("single class".into()).is_failed());
    /// ```
    pub fn is_failed(&self) -> bool {
        matches!(self, Missing::Failed(_))
    }

    /// The same kind for a stage that needed this one: `prefix` followed by this reason.
    pub fn after(&self, prefix: &str) -> Missing {
        match self {
            Missing::NotRun(r) => Missing::NotRun(format!("{prefix}{r}")),
            Missing::Failed(r) => Missing::Failed(format!("{prefix}{r}")),
        }
    }

    /// As a stage result of any type.
    ///
    /// ```
    /// use pipeline::results::{Missing, Stage};
    /// let s: Stage<Vec<u8>> = Missing::NotRun("no border point".into()).into_stage();
    /// assert_eq!(s, Stage::NotRun("no border point".into()));
    /// ```
    pub fn into_stage<T>(self) -> Stage<T> {
        match self {
            Missing::NotRun(r) => Stage::NotRun(r),
            Missing::Failed(r) => Stage::Failed(r),
        }
    }
}

/// A stage that produced nothing, named for the end-of-run summary.
///
/// ```
/// use pipeline::results::{Missing, Unfinished};
/// let u = Unfinished { stage: "compliant rule".into(), why: Missing::NotRun("needs the anchors".into()) };
/// assert_eq!(u.why.reason(), "needs the anchors");
/// assert!(!u.why.is_failed());
/// ```
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Unfinished {
    /// Which stage, e.g. "SVM / PS / CP regions (safe / topological)".
    pub stage: String,
    /// Why, and whether it failed.
    pub why: Missing,
}
