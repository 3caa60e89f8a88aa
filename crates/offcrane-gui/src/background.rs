//! Work on a thread of its own that the window polls: a study, a sweep.
//! The thread gets the job's `CancelToken`; its one result comes back over
//! a channel; dropping the job cancels it and waits for the thread, so
//! that no work outlives the window's state.

use std::sync::mpsc::{channel, Receiver};
use std::thread::JoinHandle;
use std::time::Instant;

use offcrane::CancelToken;

/// A thread computing one `T`.
pub struct Background<T> {
    cancel: CancelToken,
    started: Instant,
    rx: Receiver<T>,
    handle: Option<JoinHandle<()>>,
}

impl<T: Send + 'static> Background<T> {
    /// Starts `work` on a thread named `name`, with the job's cancel
    /// token; `wake` is called when its result is ready. The error says
    /// that no thread could be made.
    pub fn spawn(
        name: &str,
        work: impl FnOnce(&CancelToken) -> T + Send + 'static,
        wake: impl Fn() + Send + 'static,
    ) -> Result<Background<T>, String> {
        let (tx, rx) = channel();
        let cancel = CancelToken::new();
        let token = cancel.clone();
        let handle = std::thread::Builder::new()
            .name(name.into())
            .spawn(move || {
                let _ = tx.send(work(&token));
                wake();
            })
            .map_err(|e| format!("{name} could not start: no thread ({e})"))?;
        Ok(Background { cancel, started: Instant::now(), rx, handle: Some(handle) })
    }

    /// The result, once the work has ended (taken once).
    pub fn try_take(&self) -> Option<T> {
        self.rx.try_recv().ok()
    }
}

impl<T> Background<T> {
    /// Asks the work to stop (through its cancel token).
    pub fn cancel(&self) {
        self.cancel.cancel();
    }

    /// Whether the work was asked to stop.
    pub fn is_cancelled(&self) -> bool {
        self.cancel.is_cancelled()
    }

    /// Seconds since it started.
    pub fn elapsed_s(&self) -> f64 {
        self.started.elapsed().as_secs_f64()
    }
}

impl<T> Drop for Background<T> {
    fn drop(&mut self) {
        self.cancel.cancel();
        if let Some(h) = self.handle.take() {
            let _ = h.join();
        }
    }
}
