//! The CLI's progress: indicatif bars for the pipeline's progress-and-cancel hook.

use indicatif::{MultiProgress, ProgressBar, ProgressStyle};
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
