//! The CLI's progress: indicatif bars on a terminal, plain lines in a log (stderr not a terminal:
//! one line per stage start, every 10 % or 30 s, and at the end, so a Slurm log shows progress),
//! nothing with `-q`. `-v` adds each stage's time. Informational lines go through [`info`] so `-q`
//! silences them too; warnings and errors are always printed.

use indicatif::{MultiProgress, ProgressBar, ProgressDrawTarget, ProgressStyle};
use std::io::IsTerminal;
use std::path::Path;
use std::sync::Mutex;
use std::sync::atomic::{AtomicU8, Ordering};
use std::time::{Duration, Instant};

/// How much the CLI says on stderr.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum Verbosity {
    /// `-q`: warnings and errors only.
    Quiet = 0,
    /// Progress (bars or lines) and the result lines.
    Normal = 1,
    /// `-v`: also each stage's start and time.
    Verbose = 2,
}

static LEVEL: AtomicU8 = AtomicU8::new(Verbosity::Normal as u8);

/// Sets the process's verbosity (from `-q` / `-v`).
pub fn set_verbosity(v: Verbosity) {
    LEVEL.store(v as u8, Ordering::Relaxed);
}

/// The process's verbosity.
pub fn verbosity() -> Verbosity {
    match LEVEL.load(Ordering::Relaxed) {
        0 => Verbosity::Quiet,
        1 => Verbosity::Normal,
        _ => Verbosity::Verbose,
    }
}

/// An informational line on stderr (not with `-q`).
pub fn info(message: &str) {
    if verbosity() > Verbosity::Quiet {
        eprintln!("{message}");
    }
}

/// How progress is shown: bars on a terminal, lines in a log, or nothing.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Mode {
    Bars,
    Lines,
    Hidden,
}

fn mode() -> Mode {
    if verbosity() == Verbosity::Quiet {
        Mode::Hidden
    } else if std::io::stderr().is_terminal() {
        Mode::Bars
    } else {
        Mode::Lines
    }
}

/// Progress lines for a log: the stage's start, then a line when the count crosses each 10 %
/// or 30 s after the previous line, and the end with the time taken.
struct LineLog {
    state: Mutex<Option<LineState>>,
}

struct LineState {
    name: String,
    total: u64,
    done: u64,
    started: Instant,
    last: Instant,
    next_pct: u64,
}

fn human(d: Duration) -> String {
    let s = d.as_secs();
    match s {
        0..60 => format!("{:.1} s", d.as_secs_f64()),
        60..3600 => format!("{} min {} s", s / 60, s % 60),
        _ => format!("{} h {} min", s / 3600, s % 3600 / 60),
    }
}

impl LineLog {
    fn new() -> Self {
        LineLog {
            state: Mutex::new(None),
        }
    }

    fn start(&self, name: &str, total: u64) {
        eprintln!("{name}: started ({total} to do)");
        let now = Instant::now();
        *self.state.lock().unwrap_or_else(|e| e.into_inner()) = Some(LineState {
            name: name.to_string(),
            total,
            done: 0,
            started: now,
            last: now,
            next_pct: 10,
        });
    }

    fn set_total(&self, total: u64) {
        if let Some(s) = self
            .state
            .lock()
            .unwrap_or_else(|e| e.into_inner())
            .as_mut()
        {
            s.total = total;
        }
    }

    fn inc(&self, n: u64) {
        let mut guard = self.state.lock().unwrap_or_else(|e| e.into_inner());
        let Some(s) = guard.as_mut() else { return };
        s.done += n;
        let pct = (s.done * 100).checked_div(s.total).unwrap_or(100);
        if pct < s.next_pct && s.last.elapsed() < Duration::from_secs(30) {
            return;
        }
        let elapsed = s.started.elapsed();
        let eta = (s.done > 0 && s.done < s.total)
            .then(|| elapsed.mul_f64((s.total - s.done) as f64 / s.done as f64));
        eprintln!(
            "{}: {}/{} ({pct} %), {} elapsed{}",
            s.name,
            s.done,
            s.total,
            human(elapsed),
            eta.map(|e| format!(", eta {}", human(e)))
                .unwrap_or_default()
        );
        s.last = Instant::now();
        s.next_pct = (pct / 10 + 1) * 10;
    }

    fn finish(&self) {
        if let Some(s) = self.state.lock().unwrap_or_else(|e| e.into_inner()).take() {
            eprintln!(
                "{}: done, {}/{} in {}",
                s.name,
                s.done,
                s.total,
                human(s.started.elapsed())
            );
        }
    }
}

/// One indicatif bar per stage, under one `MultiProgress` (or lines, or nothing: see the
/// module documentation).
pub struct StageBars {
    multi: MultiProgress,
    current: Mutex<Option<(ProgressBar, Instant)>>,
    lines: Option<LineLog>,
}

impl pipeline::Progress for StageBars {
    fn start(&self, name: &str, total: u64) {
        if let Some(l) = &self.lines {
            l.start(name, total);
        }
        let style = ProgressStyle::with_template(
            "{prefix:>22} [{bar:32}] {pos}/{len} {elapsed_precise} eta {eta}",
        )
        .unwrap_or_else(|_| ProgressStyle::default_bar())
        .progress_chars("=> ");
        let pb = self.multi.add(ProgressBar::new(total));
        pb.set_style(style);
        pb.set_prefix(name.to_string());
        *self.current.lock().unwrap_or_else(|e| e.into_inner()) = Some((pb, Instant::now()));
    }
    fn inc(&self, n: u64) {
        if let Some(l) = &self.lines {
            l.inc(n);
        }
        if let Some((pb, _)) = self
            .current
            .lock()
            .unwrap_or_else(|e| e.into_inner())
            .as_ref()
        {
            pb.inc(n);
        }
    }
    fn finish(&self, _: &str) {
        if let Some(l) = &self.lines {
            l.finish();
        }
        if let Some((pb, started)) = self
            .current
            .lock()
            .unwrap_or_else(|e| e.into_inner())
            .take()
        {
            pb.finish();
            if verbosity() == Verbosity::Verbose && self.lines.is_none() {
                let name = pb.prefix();
                self.multi
                    .suspend(|| eprintln!("{name}: done in {}", human(started.elapsed())));
            }
        }
    }
    fn resumed(&self, done: u64, of: u64) {
        self.note(&format!("resuming: {done} of {of} runs already done"));
    }
    fn note(&self, message: &str) {
        // Notes can be warnings (a redone chunk, an ignored key): printed even with -q.
        self.multi.suspend(|| eprintln!("{message}"));
    }
}

impl StageBars {
    /// Bars on a terminal, lines in a log, nothing with `-q`.
    pub fn new() -> Self {
        let mode = mode();
        let multi = match mode {
            Mode::Bars => MultiProgress::new(),
            _ => MultiProgress::with_draw_target(ProgressDrawTarget::hidden()),
        };
        StageBars {
            multi,
            current: Mutex::new(None),
            lines: (mode == Mode::Lines).then(LineLog::new),
        }
    }
}

impl Default for StageBars {
    fn default() -> Self {
        Self::new()
    }
}

/// One bar counting runs, for `simulate` (lines in a log, nothing with `-q`).
pub struct RunsBar {
    bar: ProgressBar,
    lines: Option<LineLog>,
}

impl RunsBar {
    /// A bar (or lines, or nothing: see the module documentation).
    pub fn new() -> Self {
        let mode = mode();
        let bar = match mode {
            Mode::Bars => ProgressBar::new(0),
            _ => ProgressBar::hidden(),
        };
        bar.set_style(
            ProgressStyle::with_template(
                "{elapsed_precise} [{bar:40}] {pos}/{len} runs ({per_sec}, eta {eta})",
            )
            .unwrap_or_else(|_| ProgressStyle::default_bar()),
        );
        RunsBar {
            bar,
            lines: (mode == Mode::Lines).then(LineLog::new),
        }
    }

    /// The progress hook of a sweep into `out` (its notes name the directory).
    pub fn for_dir<'a>(&'a self, out: &'a Path) -> SweepProgress<'a> {
        SweepProgress { bar: self, out }
    }
}

impl Default for RunsBar {
    fn default() -> Self {
        Self::new()
    }
}

/// The bar plus the "resuming" and redone-chunk lines of a sweep.
pub struct SweepProgress<'a> {
    bar: &'a RunsBar,
    out: &'a Path,
}

impl pipeline::Progress for SweepProgress<'_> {
    fn start(&self, _: &str, total: u64) {
        self.bar.bar.set_length(total);
        if let Some(l) = &self.bar.lines {
            l.start("simulate", total);
            l.set_total(total);
        }
    }
    fn inc(&self, n: u64) {
        self.bar.bar.inc(n);
        if let Some(l) = &self.bar.lines {
            l.inc(n);
        }
    }
    fn finish(&self, _: &str) {
        self.bar.bar.finish_and_clear();
        if let Some(l) = &self.bar.lines {
            l.finish();
        }
    }
    fn note(&self, message: &str) {
        self.bar.bar.suspend(|| eprintln!("simulate: {message}"));
    }
    fn resumed(&self, done: u64, of: u64) {
        // Reusing earlier output is always said, even with -q.
        self.bar.bar.suspend(|| {
            eprintln!(
                "simulate: resuming {}: {done} of {of} runs already done",
                self.out.display()
            )
        });
    }
}
