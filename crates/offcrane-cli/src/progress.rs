//! A progress bar that appears only when a run takes longer than a second.

use std::time::{Duration, Instant};

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};

/// Progress over simulated time, shown on stderr after one second.
pub struct Progress {
    bar: Option<ProgressBar>,
    started: Instant,
    shown: bool,
    t_end: f64,
}

impl Progress {
    /// For a run to `t_end` s, silent if `quiet`.
    pub fn new(label: &str, t_end: f64, quiet: bool) -> Self {
        let bar = (!quiet).then(|| {
            let b = ProgressBar::with_draw_target(Some(1000), ProgressDrawTarget::hidden());
            b.set_style(
                ProgressStyle::with_template("{prefix} [{bar:40}] {msg} ({elapsed})")
                    .unwrap_or_else(|_| ProgressStyle::default_bar())
                    .progress_chars("=> "),
            );
            b.set_prefix(crate::figures::short_name(label));
            b
        });
        Progress { bar, started: Instant::now(), shown: false, t_end }
    }

    /// Reports simulated time `t`, s.
    pub fn update(&mut self, t: f64) {
        let Some(bar) = &self.bar else { return };
        if !self.shown {
            if self.started.elapsed() < Duration::from_secs(1) {
                return;
            }
            bar.set_draw_target(ProgressDrawTarget::stderr());
            self.shown = true;
        }
        bar.set_position((1000.0 * t / self.t_end) as u64);
        bar.set_message(format!("t = {t:.2} s of {:.2} s", self.t_end));
    }

    /// Removes the bar.
    pub fn finish(&self) {
        if let Some(bar) = &self.bar {
            bar.finish_and_clear();
        }
    }
}
