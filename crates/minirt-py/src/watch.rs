//! Work on a thread of its own while the calling thread, without the GIL,
//! waits: it takes the GIL back every [`POLL`] to report progress and to run
//! Python's signal handlers (Ctrl-C), and cancels the work when either
//! raises. `minirt.render` and the encoded renders of `minirt.distributed`
//! run through [`watched`].

use minirt::Progress;
use pyo3::exceptions::PyRuntimeError;
use pyo3::panic::PanicException;
use pyo3::prelude::*;
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};
use std::sync::{Condvar, Mutex};
use std::time::Duration;

/// How long the caller waits without the GIL before it reports progress and
/// checks for Ctrl-C: a KeyboardInterrupt stops a render within about this
/// long plus one row of one tile.
const POLL: Duration = Duration::from_millis(50);

/// Runs `work` on a new thread, `total` being the pixels it renders; while
/// it runs, the caller reports progress to `progress(done, total)` and runs
/// signal handlers. An exception from either cancels the work and is
/// raised once it has stopped; a panic in it is a `PanicException`.
pub fn watched<T: Send>(
    py: Python<'_>,
    total: u64,
    progress: Option<&Bound<'_, PyAny>>,
    work: impl FnOnce(&Shared) -> PyResult<T> + Send,
) -> PyResult<T> {
    let shared = Shared::new(total);
    let outcome = std::thread::scope(|threads| {
        let worker = std::thread::Builder::new()
            .name("minirt-render".into())
            .spawn_scoped(threads, || {
                let _finished = FinishOnDrop(&shared);
                work(&shared)
            })
            .map_err(|error| PyRuntimeError::new_err(format!("cannot start a thread to render: {error}")))?;
        let failure = watch(py, &shared, progress);
        let joined = worker.join();
        failure.map_or(Ok(joined), Err)
    })?;
    match outcome {
        Ok(result) => result,
        Err(panic) => Err(PanicException::new_err(panic_message(&panic))),
    }
}

/// Waits for the render to finish, without the GIL except every [`POLL`]:
/// then runs Python's signal handlers and reports progress. The first
/// exception either raises cancels the render and is returned once the
/// render has stopped.
fn watch(py: Python<'_>, shared: &Shared, progress: Option<&Bound<'_, PyAny>>) -> Option<PyErr> {
    let mut failure: Option<PyErr> = None;
    let mut reported = None;
    loop {
        let finished = py.detach(|| shared.wait_finished(POLL));
        if failure.is_some() {
            if finished {
                return failure;
            }
            continue;
        }
        let outcome = py.check_signals().and_then(|()| match progress {
            Some(callback) => {
                let done = shared.done.load(Ordering::Relaxed);
                let cancelled = shared.cancelled.load(Ordering::Relaxed);
                if reported != Some(done) && !cancelled {
                    reported = Some(done);
                    callback.call1((done, shared.total)).map(drop)
                } else {
                    Ok(())
                }
            }
            None => Ok(()),
        });
        if let Err(error) = outcome {
            shared.cancelled.store(true, Ordering::Relaxed);
            failure = Some(error);
        }
        if finished {
            return failure;
        }
    }
}

/// What the render thread and the waiting caller share: progress, the
/// cancel flag, and whether the render is over.
pub struct Shared {
    /// Pixels finished (the largest count reported so far).
    done: AtomicU64,
    /// Pixels in the picture or region.
    total: u64,
    /// Set by the caller to stop the render.
    cancelled: AtomicBool,
    /// True once the render thread is done (finished, cancelled or panicked).
    finished: Mutex<bool>,
    wake: Condvar,
}

impl Shared {
    fn new(total: u64) -> Shared {
        Shared {
            done: AtomicU64::new(0),
            total,
            cancelled: AtomicBool::new(false),
            finished: Mutex::new(false),
            wake: Condvar::new(),
        }
    }

    /// True when the render is over; waits up to `timeout` for it.
    fn wait_finished(&self, timeout: Duration) -> bool {
        let finished = self.finished.lock().unwrap_or_else(|poisoned| poisoned.into_inner());
        let (finished, _) = self
            .wake
            .wait_timeout_while(finished, timeout, |finished| !*finished)
            .unwrap_or_else(|poisoned| poisoned.into_inner());
        *finished
    }
}

impl Progress for Shared {
    fn advance(&self, done_pixels: u64, _total_pixels: u64) {
        // Tiles finish on several threads: keep the count monotone.
        self.done.fetch_max(done_pixels, Ordering::Relaxed);
    }

    fn is_cancelled(&self) -> bool {
        self.cancelled.load(Ordering::Relaxed)
    }
}

/// Marks the render over when the render thread ends, even by a panic.
struct FinishOnDrop<'a>(&'a Shared);

impl Drop for FinishOnDrop<'_> {
    fn drop(&mut self) {
        *self.0.finished.lock().unwrap_or_else(|poisoned| poisoned.into_inner()) = true;
        self.0.wake.notify_all();
    }
}

/// The text of a panic's payload.
fn panic_message(panic: &Box<dyn std::any::Any + Send>) -> String {
    let detail = panic
        .downcast_ref::<&str>()
        .map(|s| s.to_string())
        .or_else(|| panic.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "unknown panic".to_string());
    format!("minirt panicked while rendering: {detail}")
}
