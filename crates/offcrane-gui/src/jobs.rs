//! Work on threads of their own that the window polls, in one shape:
//! every worker thread of the application (a run, realisations, the
//! standards' figures, a sweep and its grid's check, a design study, an
//! export) is a [`Job`]. The work gets a [`Worker`]: the job's
//! `CancelToken`, a counter of the units of work finished, and a channel
//! for reports (a run's samples, an export's fraction) that wakes the
//! window; its one result comes back when it ends. Dropping a job cancels
//! it and waits for its thread, so that no work outlives the window's
//! state.

use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::mpsc::{channel, Receiver, RecvTimeoutError, Sender, TryRecvError};
use std::sync::Arc;
use std::thread::JoinHandle;
use std::time::{Duration, Instant};

use offcrane::CancelToken;

/// Asks the window for a frame from a worker thread (egui's
/// `request_repaint`); the default wakes nothing (before the window's
/// first frame, and in tests that draw frames themselves).
#[derive(Clone, Default)]
pub struct Waker(Option<Arc<dyn Fn() + Send + Sync>>);

impl Waker {
    /// A waker of the window whose context is `ctx`.
    pub fn new(ctx: &egui::Context) -> Waker {
        let ctx = ctx.clone();
        Waker::from_fn(move || ctx.request_repaint())
    }

    /// A waker that calls `wake` (a test counts the wake-ups).
    pub fn from_fn(wake: impl Fn() + Send + Sync + 'static) -> Waker {
        Waker(Some(Arc::new(wake)))
    }

    /// Asks for a frame.
    pub fn wake(&self) {
        if let Some(wake) = &self.0 {
            wake();
        }
    }
}

/// What the work of a job is given: its cancel token, its counter and its
/// channel of reports `R`.
pub struct Worker<R> {
    cancel: CancelToken,
    done: Arc<AtomicUsize>,
    reports: Sender<R>,
    waker: Waker,
}

impl<R> Worker<R> {
    /// The job's cancel token (for the library's functions that take one).
    pub fn cancel_token(&self) -> &CancelToken {
        &self.cancel
    }

    /// Whether the job was asked to stop.
    pub fn is_cancelled(&self) -> bool {
        self.cancel.is_cancelled()
    }

    /// The counter of units of work finished (for the library's functions
    /// that count into one; [`Job::done`] reads it).
    pub fn counter(&self) -> &AtomicUsize {
        &self.done
    }

    /// Adds one to the counter and wakes the window.
    pub fn count_one(&self) {
        self.done.fetch_add(1, Ordering::Relaxed);
        self.waker.wake();
    }

    /// Raises the counter to `n` (never lowers it: work finished in
    /// parallel may report out of order) and wakes the window.
    pub fn count_to(&self, n: usize) {
        self.done.fetch_max(n, Ordering::Relaxed);
        self.waker.wake();
    }

    /// Sends a report to the window and wakes it; false when the window
    /// is gone (the job's state was dropped).
    pub fn report(&self, r: R) -> bool {
        let ok = self.reports.send(r).is_ok();
        self.waker.wake();
        ok
    }

    /// Wakes the window.
    pub fn wake(&self) {
        self.waker.wake();
    }
}

/// A thread computing one `T`, reporting `R` on the way.
pub struct Job<T, R = ()> {
    name: String,
    cancel: CancelToken,
    started: Instant,
    done: Arc<AtomicUsize>,
    reports: Receiver<R>,
    result: Receiver<T>,
    handle: Option<JoinHandle<()>>,
}

impl<T: Send + 'static, R: Send + 'static> Job<T, R> {
    /// Starts `work` on a thread named `offcrane-{name}`; `waker` is woken
    /// at each report and when the result is ready. The error says that
    /// no thread could be made.
    pub fn spawn(
        name: &str,
        waker: &Waker,
        work: impl FnOnce(&Worker<R>) -> T + Send + 'static,
    ) -> Result<Job<T, R>, String> {
        let (result_tx, result) = channel();
        let (report_tx, reports) = channel();
        let cancel = CancelToken::new();
        let done = Arc::new(AtomicUsize::new(0));
        let worker = Worker { cancel: cancel.clone(), done: done.clone(), reports: report_tx, waker: waker.clone() };
        let handle = std::thread::Builder::new()
            .name(format!("offcrane-{name}"))
            .spawn(move || {
                let _ = result_tx.send(work(&worker));
                worker.wake();
            })
            .map_err(|e| format!("{name} could not start: no thread ({e})"))?;
        Ok(Job { name: name.to_owned(), cancel, started: Instant::now(), done, reports, result, handle: Some(handle) })
    }
}

impl<T, R> Job<T, R> {
    /// The reports that have arrived since the last call.
    pub fn reports(&self) -> Vec<R> {
        self.reports.try_iter().collect()
    }

    /// The result once the work has ended (taken once; the thread is then
    /// joined); a work that ended without one (it panicked) gives
    /// `lost(message)`'s.
    pub fn finished(&mut self, lost: impl FnOnce(String) -> T) -> Option<T> {
        // The thread is joined once its result is taken.
        self.handle.as_ref()?;
        let r = match self.result.try_recv() {
            Ok(r) => r,
            Err(TryRecvError::Empty) => return None,
            Err(TryRecvError::Disconnected) => lost(format!("{} stopped without a result", self.name)),
        };
        if let Some(h) = self.handle.take() {
            let _ = h.join();
        }
        Some(r)
    }

    /// Waits up to `timeout` for the result (as [`Job::finished`]), for
    /// work that is usually done by then.
    pub fn wait(&mut self, timeout: Duration, lost: impl FnOnce(String) -> T) -> Option<T> {
        self.handle.as_ref()?;
        let r = match self.result.recv_timeout(timeout) {
            Ok(r) => r,
            Err(RecvTimeoutError::Timeout) => return None,
            Err(RecvTimeoutError::Disconnected) => lost(format!("{} stopped without a result", self.name)),
        };
        if let Some(h) = self.handle.take() {
            let _ = h.join();
        }
        Some(r)
    }

    /// The units of work finished so far (the work's counter).
    pub fn done(&self) -> usize {
        self.done.load(Ordering::Relaxed)
    }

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

impl<T, R> Drop for Job<T, R> {
    fn drop(&mut self) {
        self.cancel.cancel();
        if let Some(h) = self.handle.take() {
            let _ = h.join();
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_job_reports_counts_and_ends_with_its_result() {
        let mut job = Job::spawn("test", &Waker::default(), |w: &Worker<u32>| {
            for i in 0..3 {
                w.report(i);
                w.count_one();
            }
            w.count_to(2);
            7
        })
        .unwrap();
        let result = loop {
            if let Some(r) = job.wait(Duration::from_secs(10), |_| 0) {
                break r;
            }
        };
        assert_eq!(result, 7);
        assert_eq!(job.reports(), vec![0, 1, 2]);
        assert_eq!(job.done(), 3, "count_to never lowers the counter");
        assert!(job.finished(|_| 0).is_none(), "the result is taken once");
    }

    #[test]
    fn a_job_that_panics_gives_the_lost_result_and_dropping_cancels() {
        let mut job = Job::spawn("panicking", &Waker::default(), |_: &Worker<()>| -> Result<u32, String> {
            panic!("on purpose")
        })
        .unwrap();
        let result = loop {
            if let Some(r) = job.wait(Duration::from_secs(10), Err) {
                break r;
            }
        };
        assert_eq!(result, Err("panicking stopped without a result".to_owned()));
        let (tx, rx) = channel();
        let job = Job::spawn("cancelled", &Waker::default(), move |w: &Worker<()>| {
            while !w.is_cancelled() {
                std::thread::sleep(Duration::from_millis(1));
            }
            let _ = tx.send(true);
        })
        .unwrap();
        drop(job);
        assert_eq!(rx.try_recv(), Ok(true), "the drop waited for the work to see the cancel");
    }
}
