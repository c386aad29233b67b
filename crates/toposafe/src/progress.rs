//! The CLI's progress: indicatif bars for the pipeline's progress-and-cancel hook.

use indicatif::{MultiProgress, ProgressBar, ProgressStyle};
use std::path::Path;
use std::sync::Mutex;

/// One indicatif bar per stage, under one `MultiProgress`.
pub struct StageBars {
    multi: MultiProgress,
    current: Mutex<Option<ProgressBar>>,
}

impl pipeline::Progress for StageBars {
    fn start(&self, name: &str, total: u64) {
        let style = ProgressStyle::with_template(
            "{prefix:>22} [{bar:32}] {pos}/{len} {elapsed_precise} eta {eta}",
        )
        .unwrap_or_else(|_| ProgressStyle::default_bar())
        .progress_chars("=> ");
        let pb = self.multi.add(ProgressBar::new(total));
        pb.set_style(style);
        pb.set_prefix(name.to_string());
        *self.current.lock().unwrap_or_else(|e| e.into_inner()) = Some(pb);
    }
    fn inc(&self, n: u64) {
        if let Some(pb) = self
            .current
            .lock()
            .unwrap_or_else(|e| e.into_inner())
            .as_ref()
        {
            pb.inc(n);
        }
    }
    fn finish(&self, _: &str) {
        if let Some(pb) = self
            .current
            .lock()
            .unwrap_or_else(|e| e.into_inner())
            .take()
        {
            pb.finish();
        }
    }
    fn resumed(&self, done: u64, of: u64) {
        self.multi
            .suspend(|| eprintln!("resuming: {done} of {of} runs already done"));
    }
    fn note(&self, message: &str) {
        self.multi.suspend(|| eprintln!("{message}"));
    }
}

impl StageBars {
    /// Bars drawn on stderr (hidden when it is not a terminal).
    pub fn new() -> Self {
        StageBars {
            multi: MultiProgress::new(),
            current: Mutex::new(None),
        }
    }
}

impl Default for StageBars {
    fn default() -> Self {
        Self::new()
    }
}

/// One bar counting runs (hidden with `--quiet`), for `simulate`.
pub struct RunsBar(ProgressBar);

impl RunsBar {
    /// A bar, hidden when `quiet`.
    pub fn new(quiet: bool) -> Self {
        let bar = if quiet {
            ProgressBar::hidden()
        } else {
            ProgressBar::new(0)
        };
        bar.set_style(
            ProgressStyle::with_template(
                "{elapsed_precise} [{bar:40}] {pos}/{len} runs ({per_sec}, eta {eta})",
            )
            .unwrap_or_else(|_| ProgressStyle::default_bar()),
        );
        RunsBar(bar)
    }

    /// The progress hook of a sweep into `out` (its notes name the directory).
    pub fn for_dir<'a>(&'a self, out: &'a Path) -> SweepProgress<'a> {
        SweepProgress { bar: self, out }
    }
}

/// The bar plus the "resuming" and redone-chunk lines of a sweep.
pub struct SweepProgress<'a> {
    bar: &'a RunsBar,
    out: &'a Path,
}

impl pipeline::Progress for SweepProgress<'_> {
    fn start(&self, _: &str, total: u64) {
        self.bar.0.set_length(total);
    }
    fn inc(&self, n: u64) {
        self.bar.0.inc(n);
    }
    fn finish(&self, _: &str) {
        self.bar.0.finish_and_clear();
    }
    fn note(&self, message: &str) {
        self.bar.0.suspend(|| eprintln!("simulate: {message}"));
    }
    fn resumed(&self, done: u64, of: u64) {
        eprintln!(
            "simulate: resuming {}: {done} of {of} runs already done",
            self.out.display()
        );
    }
}
