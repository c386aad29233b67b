//! Long calls run on a worker thread with the GIL released, while the calling (main) thread
//! wakes every 100 ms to check for Ctrl-C (`PyErr_CheckSignals`) and to pass the progress to an
//! optional Python callback `callback(stage, done, total, notes)` (the package's tqdm bar). Ctrl-C
//! asks the work to stop through the pipeline's cancel hook; the call then raises
//! `KeyboardInterrupt` once the work has returned, so no thread outlives the call.

use pyo3::prelude::*;
use std::sync::Mutex;
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};
use std::time::Duration;

/// The progress and cancel state the work and the calling thread share.
#[derive(Default)]
pub struct Shared {
    stage: Mutex<String>,
    total: AtomicU64,
    done: AtomicU64,
    notes: Mutex<Vec<String>>,
    cancel: AtomicBool,
    finished: AtomicBool,
}

impl pipeline::Progress for Shared {
    fn start(&self, name: &str, total: u64) {
        if let Ok(mut s) = self.stage.lock() {
            *s = name.to_string();
        }
        self.done.store(0, Ordering::Relaxed);
        self.total.store(total, Ordering::Relaxed);
    }
    fn inc(&self, n: u64) {
        self.done.fetch_add(n, Ordering::Relaxed);
    }
    fn finish(&self, _: &str) {
        self.done
            .store(self.total.load(Ordering::Relaxed), Ordering::Relaxed);
    }
    fn resumed(&self, done: u64, of: u64) {
        self.note(&format!("resuming: {done} of {of} runs already done"));
    }
    fn note(&self, message: &str) {
        if let Ok(mut n) = self.notes.lock() {
            n.push(message.to_string());
        }
    }
    fn cancelled(&self) -> bool {
        self.cancel.load(Ordering::Relaxed)
    }
}

impl Shared {
    fn report(&self, callback: Option<&Bound<'_, PyAny>>) -> PyResult<()> {
        let Some(cb) = callback else { return Ok(()) };
        let stage = self.stage.lock().map(|s| s.clone()).unwrap_or_default();
        let notes: Vec<String> = self
            .notes
            .lock()
            .map(|mut n| std::mem::take(&mut *n))
            .unwrap_or_default();
        cb.call1((
            stage,
            self.done.load(Ordering::Relaxed),
            self.total.load(Ordering::Relaxed),
            notes,
        ))?;
        Ok(())
    }
}

/// Runs `work` on a worker thread with `threads` rayon threads (0 = one per CPU), the GIL
/// released, Ctrl-C and `callback` served from the calling thread. A panic in the work is a
/// `RuntimeError`, never an abort.
pub fn run<T: Send>(
    py: Python<'_>,
    threads: usize,
    callback: Option<&Bound<'_, PyAny>>,
    work: impl FnOnce(&Shared) -> Result<T, PyErr> + Send,
) -> PyResult<T> {
    pipeline::limits::check_threads(threads).map_err(crate::errors::pipeline)?;
    // 0 = one per CPU: rayon's global pool, built once per process, not a pool per call.
    let pool = match threads {
        0 => None,
        n => Some(
            rayon::ThreadPoolBuilder::new()
                .num_threads(n)
                .build()
                .map_err(|e| crate::errors::value(format!("starting the thread pool: {e}")))?,
        ),
    };
    let shared = Shared::default();
    let mut interrupt: Option<PyErr> = None;
    let result = std::thread::scope(|scope| {
        let shared = &shared;
        let handle = scope.spawn(move || {
            let guarded =
                || std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| work(shared)));
            let r = match &pool {
                Some(pool) => pool.install(guarded),
                None => guarded(),
            };
            shared.finished.store(true, Ordering::Release);
            r
        });
        loop {
            let finished = py.detach(|| {
                for _ in 0..10 {
                    if shared.finished.load(Ordering::Acquire) {
                        return true;
                    }
                    std::thread::sleep(Duration::from_millis(10));
                }
                shared.finished.load(Ordering::Acquire)
            });
            if interrupt.is_none() {
                if let Err(e) = py.check_signals() {
                    shared.cancel.store(true, Ordering::Relaxed);
                    interrupt = Some(e);
                } else if let Err(e) = shared.report(callback) {
                    shared.cancel.store(true, Ordering::Relaxed);
                    interrupt = Some(e);
                }
            }
            if finished {
                break;
            }
        }
        py.detach(|| handle.join())
    });
    if let Some(e) = interrupt {
        return Err(e);
    }
    let _ = shared.report(callback);
    match result {
        Ok(Ok(r)) => r,
        Ok(Err(panic)) | Err(panic) => {
            let msg = panic
                .downcast_ref::<&str>()
                .map(|s| s.to_string())
                .or_else(|| panic.downcast_ref::<String>().cloned())
                .unwrap_or_else(|| "unknown panic".into());
            Err(pyo3::exceptions::PyRuntimeError::new_err(format!(
                "internal error (please report): {msg}"
            )))
        }
    }
}
