//! Runs on a worker thread: a [`Job`] owns the `Simulation`, steps it,
//! and streams progress and a thinned copy of the samples back as its
//! reports; the window cancels it through the job's `CancelToken`.

use std::time::{Duration, Instant};

use std::ops::ControlFlow;

use offcrane::model::Drawing;
use offcrane::{RunStatus, Sample, SampleSink, Scenario, Simulation, Summary, Thinned};

use crate::jobs::{Job, Waker, Worker};

/// Most samples a run keeps for the plots (thinned beyond).
pub const MAX_PLOT_SAMPLES: f64 = 50_000.0;

/// Most drawings of the crane a run keeps for the crane view (thinned beyond).
pub const MAX_FRAMES: f64 = 5_000.0;

/// The shortest interval between the crane view's drawings, s (50 a second).
pub const FRAME_INTERVAL: f64 = 0.02;

/// How often the worker reports.
const REPORT_EVERY: Duration = Duration::from_millis(50);

/// What a run reports on the way: the simulated time reached, and the
/// samples since the last report.
#[derive(Debug)]
pub struct Progress {
    /// Time reached, s.
    pub t: f64,
    /// End time, s.
    pub t_end: f64,
    /// New samples (thinned).
    pub samples: Vec<Sample>,
    /// New drawings of the crane (thinned further).
    pub frames: Vec<Drawing>,
}

/// How a run ended.
#[derive(Debug, Clone)]
pub struct Done {
    /// The run's summary (of the samples so far, for a run that did not
    /// complete); none if the run could not start.
    pub summary: Option<Summary>,
    /// Completed, cancelled or failed, with the time.
    pub status: RunStatus,
    /// The library's error of a failed run, as the CLI prints it.
    pub error: Option<String>,
    /// The last samples.
    pub samples: Vec<Sample>,
    /// The last drawings.
    pub frames: Vec<Drawing>,
}

/// Keeps the drawing of every sample it gets (behind a [`Thinned`]).
#[derive(Debug, Default)]
pub struct Frames(pub Vec<Drawing>);

impl SampleSink for Frames {
    fn sample(&mut self, _: &Sample) -> ControlFlow<()> {
        ControlFlow::Continue(())
    }
    fn sample_with_drawing(&mut self, _: &Sample, draw: &mut dyn FnMut() -> Drawing) -> ControlFlow<()> {
        self.0.push(draw());
        ControlFlow::Continue(())
    }
}

/// The interval the plots' copy of the samples is thinned to: the output
/// interval, or longer so that a run keeps at most [`MAX_PLOT_SAMPLES`].
pub fn plot_interval(scenario: &Scenario) -> f64 {
    let run = &scenario.case.run;
    run.output_interval.max(run.t_end / MAX_PLOT_SAMPLES)
}

/// The interval of the crane view's drawings: [`FRAME_INTERVAL`], the
/// plots' interval, or longer so that a run keeps at most [`MAX_FRAMES`].
/// Drawings fall on plot samples (both thin the same output times).
pub fn frame_interval(scenario: &Scenario) -> f64 {
    let plots = plot_interval(scenario);
    let wanted = FRAME_INTERVAL.max(scenario.case.run.t_end / MAX_FRAMES);
    // A whole number of plot intervals, so that every drawing has its sample.
    plots * (wanted / plots).round().max(1.0)
}

/// A run on its thread: its reports, then how it ended.
pub type RunJob = Job<Done, Progress>;

impl Done {
    /// A run that failed at t = 0 with `error` (it could not start).
    pub fn failed_to_start(error: String) -> Done {
        Done {
            summary: None,
            status: RunStatus::Failed { t_s: 0.0 },
            error: Some(error),
            samples: Vec::new(),
            frames: Vec::new(),
        }
    }
}

/// Starts `scenario` on a new thread; `waker` is woken at each report.
pub fn start(scenario: Scenario, waker: &Waker) -> Result<RunJob, String> {
    Job::spawn("run", waker, move |w| work(&scenario, w))
}

fn work(scenario: &Scenario, w: &Worker<Progress>) -> Done {
    let mut sim = match Simulation::new(scenario) {
        Ok(sim) => sim.with_cancel_token(w.cancel_token().clone()),
        Err(e) => return Done::failed_to_start(e.to_string()),
    };
    let mut sink =
        (Thinned::new(plot_interval(scenario), Vec::new()), Thinned::new(frame_interval(scenario), Frames::default()));
    let mut last = None::<Instant>;
    let mut error = None;
    loop {
        match sim.step(&mut sink) {
            Ok(p) if p.is_done() => break,
            Ok(p) => {
                if last.is_none_or(|l| l.elapsed() >= REPORT_EVERY) {
                    last = Some(Instant::now());
                    let samples = std::mem::take(&mut sink.0.inner);
                    let frames = std::mem::take(&mut sink.1.inner.0);
                    if !w.report(Progress { t: p.t, t_end: p.t_end, samples, frames }) {
                        // The window is gone.
                        w.cancel_token().cancel();
                    }
                }
            }
            Err(e) => {
                error = Some(e.to_string());
                break;
            }
        }
    }
    let out = sim.finish();
    Done {
        summary: Some(out.summary),
        status: out.status,
        error,
        samples: std::mem::take(&mut sink.0.inner),
        frames: std::mem::take(&mut sink.1.inner.0),
    }
}
