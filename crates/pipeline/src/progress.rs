//! The progress-and-cancel hook. Long work (simulation sweeps, the stages of `reproduce`) reports
//! through it and polls it for cancellation; front ends implement it: the CLI with bars on a
//! terminal and plain lines in a log, the Python package with tqdm and Ctrl-C. The library never
//! prints.

/// Receives progress and answers whether to stop. Implementations must be cheap and thread-safe:
/// `inc` is called from worker threads.
///
/// ```
/// use pipeline::progress::{Progress, Silent};
/// let p = Silent;
/// p.start("simulate collision", 10);
/// p.inc(10);
/// p.finish("ok");
/// assert!(!p.cancelled());
/// ```
pub trait Progress: Sync {
    /// A unit of work with `total` steps starts (a stage, a sweep).
    fn start(&self, name: &str, total: u64);
    /// `n` more steps are done.
    fn inc(&self, n: u64);
    /// The current unit ended with `status` (`ok`, or why it did not run).
    fn finish(&self, status: &str);
    /// A resumable unit found `done` of its `of` steps already done (a resumed sweep).
    fn resumed(&self, done: u64, of: u64) {
        let _ = (done, of);
    }
    /// A message the user should see (e.g. a chunk of a resumed sweep that is redone).
    fn note(&self, message: &str) {
        let _ = message;
    }
    /// True when the user asked to stop; work checks it between steps and returns
    /// [`crate::Error::Cancelled`].
    fn cancelled(&self) -> bool {
        false
    }
}

/// A hook that shows nothing and never cancels.
///
/// ```
/// use pipeline::progress::{Progress, Silent, check};
///
/// // Silent never cancels, so `check` always lets the work go on.
/// assert!(!Silent.cancelled());
/// assert!(check(&Silent).is_ok());
/// ```
#[derive(Debug, Default, Clone, Copy)]
pub struct Silent;

impl Progress for Silent {
    fn start(&self, _: &str, _: u64) {}
    fn inc(&self, _: u64) {}
    fn finish(&self, _: &str) {}
}

/// Errors with [`crate::Error::Cancelled`] when `p` asks to stop.
///
/// ```
/// use pipeline::progress::{Progress, check};
/// use std::sync::atomic::{AtomicBool, Ordering};
///
/// // A hook the user can stop (e.g. from a Ctrl-C handler).
/// struct Stoppable(AtomicBool);
/// impl Progress for Stoppable {
///     fn start(&self, _: &str, _: u64) {}
///     fn inc(&self, _: u64) {}
///     fn finish(&self, _: &str) {}
///     fn cancelled(&self) -> bool {
///         self.0.load(Ordering::Relaxed)
///     }
/// }
/// let p = Stoppable(AtomicBool::new(false));
/// assert!(check(&p).is_ok());
/// p.0.store(true, Ordering::Relaxed);
/// assert!(matches!(check(&p), Err(pipeline::Error::Cancelled)));
/// ```
pub fn check(p: &dyn Progress) -> crate::Result<()> {
    if p.cancelled() {
        Err(crate::Error::Cancelled)
    } else {
        Ok(())
    }
}
