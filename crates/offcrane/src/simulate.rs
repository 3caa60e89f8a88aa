//! A run of a scenario that the caller drives: [`Simulation`] builds the
//! model (or takes a shared [`Crane`]), finds the initial equilibrium, and
//! steps the integration one step at a time, building the summary as it
//! goes and passing each output sample to a [`SampleSink`] (keep all, thin,
//! write straight to CSV, or none). It stops early when a sink says so or
//! when its [`CancelToken`] is set, from any thread, and then returns what
//! was computed so far, marked [`RunStatus::Cancelled`]. [`run`] is the
//! loop over it that keeps every sample.

use std::io::Write;
use std::ops::ControlFlow;
use std::path::Path;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;
use std::time::{Duration, Instant};

use crate::description::{IntegratorChoice, LoadCase, Scenario, ShockAbsorber};
use crate::error::Error;
use crate::integrators::{
    Dopri5, Integration, IntegrationError, Method, Observer, OdeSystem, Rk4, Rosenbrock, Settings, Stats, StepOutcome,
    StepView,
};
use crate::model::forces::contact::LoadMode;
use crate::model::{Crane, CraneModel, Drawing, EventLog, InitialState, RunState};
use crate::results::{self, CsvWriter, Sample, Summary, SummaryPeaks};

/// Asks a [`Simulation`] to stop, from any thread: cheap to clone, all
/// clones share one flag. The run stops within one integration step of
/// [`CancelToken::cancel`].
#[derive(Debug, Clone, Default)]
pub struct CancelToken(Arc<AtomicBool>);

impl CancelToken {
    /// A token not yet cancelled.
    pub fn new() -> Self {
        Self::default()
    }

    /// Asks every run holding this token to stop.
    pub fn cancel(&self) {
        self.0.store(true, Ordering::SeqCst);
    }

    /// Whether [`CancelToken::cancel`] was called.
    pub fn is_cancelled(&self) -> bool {
        self.0.load(Ordering::Relaxed)
    }
}

/// Where the output samples of a run go. [`ControlFlow::Break`] stops the
/// run (as a cancel does) after the current step.
pub trait SampleSink {
    /// One sample, in time order.
    fn sample(&mut self, sample: &Sample) -> ControlFlow<()>;

    /// Whether the sample at time `t` (s) would be kept: if not, the run
    /// does not compute it (and [`SampleSink::sample`] is not called for
    /// it). By default every sample is.
    fn wants(&self, _t: f64) -> bool {
        true
    }

    /// One sample, with a way to draw the crane at its instant: `draw`
    /// evaluates the run's model at the sample's state and returns the
    /// [`Drawing`] (a few microseconds; call it only for the samples whose
    /// picture you keep). The simulation calls this one; by default it
    /// passes the sample on to [`SampleSink::sample`] and draws nothing.
    fn sample_with_drawing(&mut self, sample: &Sample, _draw: &mut dyn FnMut() -> Drawing) -> ControlFlow<()> {
        self.sample(sample)
    }
}

/// Keeps every sample.
impl SampleSink for Vec<Sample> {
    fn sample(&mut self, sample: &Sample) -> ControlFlow<()> {
        self.push(*sample);
        ControlFlow::Continue(())
    }
}

/// Keeps no sample: the run's memory does not grow with its length.
#[derive(Debug, Clone, Copy, Default)]
pub struct NoSamples;

impl SampleSink for NoSamples {
    fn sample(&mut self, _: &Sample) -> ControlFlow<()> {
        ControlFlow::Continue(())
    }
    fn wants(&self, _t: f64) -> bool {
        false
    }
}

impl<S: SampleSink + ?Sized> SampleSink for &mut S {
    fn sample(&mut self, sample: &Sample) -> ControlFlow<()> {
        (**self).sample(sample)
    }
    fn wants(&self, t: f64) -> bool {
        (**self).wants(t)
    }
    fn sample_with_drawing(&mut self, sample: &Sample, draw: &mut dyn FnMut() -> Drawing) -> ControlFlow<()> {
        (**self).sample_with_drawing(sample, draw)
    }
}

/// Both sinks get every sample; the run stops if either asks.
impl<A: SampleSink, B: SampleSink> SampleSink for (A, B) {
    fn sample(&mut self, sample: &Sample) -> ControlFlow<()> {
        either_breaks(self.0.sample(sample), self.1.sample(sample))
    }
    fn wants(&self, t: f64) -> bool {
        self.0.wants(t) || self.1.wants(t)
    }
    fn sample_with_drawing(&mut self, sample: &Sample, draw: &mut dyn FnMut() -> Drawing) -> ControlFlow<()> {
        either_breaks(self.0.sample_with_drawing(sample, draw), self.1.sample_with_drawing(sample, draw))
    }
}

fn either_breaks(a: ControlFlow<()>, b: ControlFlow<()>) -> ControlFlow<()> {
    if a.is_break() || b.is_break() {
        ControlFlow::Break(())
    } else {
        ControlFlow::Continue(())
    }
}

/// Passes on the first sample, then the first at or after each multiple of
/// `interval` from it (to a rounding of 1e-9·`interval`, so that output
/// times on a grid that the interval divides are kept): a thinned time
/// series, e.g. for a live plot or a long run.
#[derive(Debug, Clone)]
pub struct Thinned<S> {
    interval: f64,
    /// The first sample's time and the next multiple due.
    next: Option<(f64, f64)>,
    /// The sink that gets the thinned samples.
    pub inner: S,
}

impl<S: SampleSink> Thinned<S> {
    /// Thins to `interval` (s) in front of `inner`.
    pub fn new(interval: f64, inner: S) -> Self {
        Thinned { interval, next: None, inner }
    }

    /// Whether a sample at `t` would be passed on.
    fn would_pass(&self, t: f64) -> bool {
        !self.next.is_some_and(|(_, next)| t < next - 1e-9 * self.interval)
    }

    /// Whether a sample at `t` is passed on (and if so, the next time due).
    fn due(&mut self, t: f64) -> bool {
        let slack = 1e-9 * self.interval;
        if !self.would_pass(t) {
            return false;
        }
        let start = self.next.map_or(t, |(start, _)| start);
        // The next multiple of the interval after this sample.
        let k = ((t - start + slack) / self.interval).floor() + 1.0;
        self.next = Some((start, start + k * self.interval));
        true
    }
}

impl<S: SampleSink> SampleSink for Thinned<S> {
    fn wants(&self, t: f64) -> bool {
        self.would_pass(t) && self.inner.wants(t)
    }
    fn sample(&mut self, sample: &Sample) -> ControlFlow<()> {
        if self.due(sample.t) {
            self.inner.sample(sample)
        } else {
            ControlFlow::Continue(())
        }
    }
    fn sample_with_drawing(&mut self, sample: &Sample, draw: &mut dyn FnMut() -> Drawing) -> ControlFlow<()> {
        if self.due(sample.t) {
            self.inner.sample_with_drawing(sample, draw)
        } else {
            ControlFlow::Continue(())
        }
    }
}

/// Writes each sample as a CSV row as it comes ([`CsvWriter`]); a write
/// error stops the run and is kept for [`CsvSink::finish`].
pub struct CsvSink<W: Write> {
    writer: CsvWriter<W>,
    error: Option<std::io::Error>,
}

impl<W: Write> CsvSink<W> {
    /// A CSV on `out`, header written.
    pub fn new(out: W) -> std::io::Result<Self> {
        Ok(CsvSink { writer: CsvWriter::new(out)?, error: None })
    }

    /// Flushes; the first write error, if any.
    pub fn finish(self) -> std::io::Result<W> {
        if let Some(e) = self.error {
            return Err(e);
        }
        self.writer.finish()
    }
}

impl<W: Write> SampleSink for CsvSink<W> {
    fn sample(&mut self, sample: &Sample) -> ControlFlow<()> {
        if self.error.is_some() {
            return ControlFlow::Break(());
        }
        match self.writer.row(sample) {
            Ok(()) => ControlFlow::Continue(()),
            Err(e) => {
                self.error = Some(e);
                ControlFlow::Break(())
            }
        }
    }
}

/// How a run ended.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum RunStatus {
    /// It reached its end time, or an anti-two-block trip or the load's
    /// landing on the seabed ended it.
    Completed,
    /// It was cancelled ([`CancelToken`], or a sink asked to stop) at
    /// `t_s`; the results are those up to then.
    Cancelled {
        /// Time reached, s.
        t_s: f64,
    },
    /// A numerical failure ended it at `t_s`; [`Simulation::step`] returned
    /// the error.
    Failed {
        /// Time of the last good state, s.
        t_s: f64,
    },
}

/// What a run produces.
#[derive(Debug, Clone)]
pub struct RunOutput {
    /// The time series at the output interval, if it was kept ([`run`]
    /// keeps it; a [`Simulation`] gives it to its sink instead).
    pub samples: Vec<Sample>,
    /// The summary.
    pub summary: Summary,
    /// The model's event log.
    pub log: EventLog,
    /// Integration counts.
    pub stats: Stats,
    /// Completed, or cancelled with the time reached.
    pub status: RunStatus,
}

/// Why a sample cannot be a result: a value that is not finite, or a load
/// resting on the deck that the deck pulls down (a missed lift-off: the
/// support force of a resting load is kept positive by the lift-off event).
fn sample_fault(s: &Sample, weight: f64) -> Option<String> {
    if let Some(column) = s.first_non_finite() {
        return Some(format!("{column} is not finite (the equations overflowed)"));
    }
    // Rounding of the rope force and the deck acceleration only.
    let tolerance = 1e-6 * (weight + s.hook_load);
    if s.load_state == 1 && s.deck_support < -tolerance {
        return Some(format!(
            "the load rests on the deck with a negative support force of {:.6e} N (hook load {:.6e} N): \
             a lift-off was missed inside one step, which is too long for the motion (reduce step_s or rtol)",
            s.deck_support, s.hook_load
        ));
    }
    None
}

/// The row of the time series for the model's state at (t, y).
pub fn sample(model: &mut CraneModel, t: f64, y: &[f64]) -> Sample {
    let r = model.reactions(t, y);
    row(model, t, r)
}

/// The row of the time series at (t, y) where f(t, y) = `f` is known (an
/// accepted step's end): the reactions from its q̈, without a second
/// acceleration pass ([`CraneModel::reactions_with`]); the same row as
/// [`sample`].
pub fn sample_with_rates(model: &mut CraneModel, t: f64, y: &[f64], f: &[f64]) -> Sample {
    let n = y.len() / 2;
    let r = model.reactions_with(t, y, &f[n..]);
    row(model, t, r)
}

/// The row from the model's last evaluation (at time `t`) and its reactions.
fn row(model: &CraneModel, t: f64, r: crate::model::Reactions) -> Sample {
    let state = match model.load_mode() {
        LoadMode::Air => 0,
        LoadMode::Resting(_) => 1,
        LoadMode::Fixed(_) => 2,
    };
    let e = *model.last();
    let six = |f: nalgebra::Vector3<f64>, m: nalgebra::Vector3<f64>| [f.x, f.y, f.z, m.x, m.y, m.z];
    Sample {
        t,
        hoist_tension: e.hoist.tension,
        luffing_tension: e.luffing.tension,
        load: [e.load_position.x, e.load_position.y, e.load_position.z],
        load_vz: e.load_velocity.z,
        sa_stroke: e.stroke,
        sa_force: e.shock_absorber_force,
        boom_angle_deg: e.psi.to_degrees(),
        hook_load: e.rope_force_on_load.norm(),
        deck_support: e.support_force.dot(&e.deck_normal),
        height_above_deck: e.height_above_deck,
        drum_speed: e.drum_speed,
        motor_torque: e.motor_torque,
        load_state: state,
        slew_bearing: six(r.slew_force, r.slew_moment),
        foot_pin: six(r.pin_force, r.pin_moment),
        deck_z: e.deck_point.0.z,
        immersion: e.hydro.immersion,
        water_force: model.water_force(),
        tip_z: e.tip.z,
        hoist_travel: e.hoist_travel,
        compensation_payout: e.compensation_payout,
    }
}

/// The integration's observer inside a [`Simulation`]: reads the summary's
/// peaks from each accepted step and event ([`SummaryPeaks`]), makes the
/// samples the sink wants, checks every state it evaluates and passes the
/// samples on.
struct Feed<'a> {
    peaks: &'a mut SummaryPeaks,
    sink: &'a mut dyn SampleSink,
    cancel: &'a CancelToken,
    /// The load's weight m·g, N, the scale of the support force check.
    weight: f64,
    /// The first state that broke an invariant.
    fault: &'a mut Option<IntegrationError>,
    /// A state's storage for the evaluations inside a step.
    scratch: &'a mut Vec<f64>,
    /// The sink asked to stop.
    stop: bool,
}

impl Feed<'_> {
    /// Keeps the first broken invariant of `s` (the model at (t, y)).
    fn check(&mut self, sys: &CraneModel, s: &Sample, y: &[f64]) {
        if self.fault.is_none() {
            if let Some(reason) = sample_fault(s, self.weight) {
                *self.fault = Some(IntegrationError::Invariant { t: s.t, reason, state: sys.describe_state(y) });
            }
        }
    }
}

impl Observer<CraneModel> for Feed<'_> {
    fn begin(&mut self, sys: &mut CraneModel, t: f64, y: &[f64], f: &[f64]) {
        let s = sample_with_rates(sys, t, y, f);
        self.check(sys, &s, y);
        if s.first_non_finite().is_none() {
            self.peaks.restart(&s);
        }
    }

    fn wants_sample(&mut self, t: f64) -> bool {
        self.sink.wants(t)
    }

    fn sample(&mut self, sys: &mut CraneModel, t: f64, y: &[f64]) {
        let s = sample(sys, t, y);
        self.check(sys, &s, y);
        if self.sink.sample_with_drawing(&s, &mut || sys.drawing(t, y)).is_break() {
            self.stop = true;
        }
    }

    /// The step's end (from the integrator's f there, without a second
    /// acceleration pass) and, inside it, the evaluations the peaks ask for
    /// on the dense output.
    ///
    /// Only a step's end that is not an event's is checked for the
    /// invariants: an event is located to the end of its bracket on the
    /// function's new side, where the old mode's invariant need not hold (a
    /// load resting on the deck just past its lift-off pulls it); the
    /// states inside the step are the dense output's, checked where they
    /// are samples.
    fn step(&mut self, sys: &mut CraneModel, step: &StepView) {
        let end = match step.f1 {
            Some(f) => {
                let s = sample_with_rates(sys, step.t1, step.y1, f);
                self.check(sys, &s, step.y1);
                s
            }
            None => sample(sys, step.t1, step.y1),
        };
        if end.first_non_finite().is_some() {
            return;
        }
        let scratch = &mut *self.scratch;
        let mut eval = |t: f64| {
            step.state_at(t, scratch);
            let s = sample(sys, t, scratch);
            s.first_non_finite().is_none().then_some(s)
        };
        self.peaks.step(&end, step.continued, &mut eval);
    }

    /// The state just after a located event (the system in its new mode)
    /// is a value of the solution (a peak at an event's right-hand limit,
    /// a rope going taut with its damping force, is read there), and the
    /// peaks start afresh from it.
    fn event(
        &mut self,
        sys: &mut CraneModel,
        _index: usize,
        _direction: crate::integrators::Direction,
        t: f64,
        y: &[f64],
    ) {
        // Not checked: within a cascade of events at one instant (a rope
        // going taut with a pull that lifts the load off at once) the
        // state between two reactions may break the old mode's invariant.
        let s = sample(sys, t, y);
        if s.first_non_finite().is_none() {
            self.peaks.restart(&s);
        }
    }

    fn progress(&mut self, _t: f64) -> ControlFlow<()> {
        if self.fault.is_some() || self.stop || self.cancel.is_cancelled() {
            ControlFlow::Break(())
        } else {
            ControlFlow::Continue(())
        }
    }
}

/// What the summary needs to know of the scenario.
#[derive(Debug, Clone)]
struct Labels {
    case: String,
    crane: String,
    shock_absorber: Option<ShockAbsorber>,
    elements: [usize; 3],
    weight: f64,
}

/// Where a [`Simulation`] stands after a call of [`Simulation::step`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Progress {
    /// Simulated time reached, s.
    pub t: f64,
    /// End time of the run, s.
    pub t_end: f64,
    /// `None` while the run goes on; how it ended once it is over.
    pub status: Option<RunStatus>,
}

impl Progress {
    /// Whether the run is over.
    pub fn is_done(&self) -> bool {
        self.status.is_some()
    }
}

/// The state of a [`Simulation`] at one instant ([`Simulation::snapshot`]),
/// to continue it later from there ([`Simulation::restore`]).
#[derive(Debug, Clone)]
pub struct Snapshot {
    run: RunState,
    integration: Option<Integration<Method>>,
    method: Option<Method>,
    init: InitialState,
    peaks: SummaryPeaks,
    status: Option<RunStatus>,
    /// What it may be restored into: the state's dimension, the case's
    /// name and the crane's build.
    dim: usize,
    case: String,
    build: crate::model::CraneBuild,
}

impl Snapshot {
    /// Simulated time of the snapshot, s.
    pub fn t(&self) -> f64 {
        self.integration.as_ref().map_or(0.0, |i| i.t())
    }
}

/// One run of a load case on a crane, stepped by the caller: the crane in
/// its run ([`CraneModel`]), its initial equilibrium, the integration, and
/// the summary as far as it has got.
///
/// ```no_run
/// # use offcrane::simulate::{Simulation, NoSamples};
/// # fn demo(scenario: &offcrane::description::Scenario) -> Result<(), offcrane::Error> {
/// let mut sim = Simulation::new(scenario)?;
/// let cancel = sim.cancel_token(); // hand to another thread to stop the run
/// while !sim.step(&mut NoSamples)?.is_done() {}
/// println!("peak hook load {} N", sim.summary().hook_load_max_N);
/// # Ok(()) }
/// ```
pub struct Simulation {
    model: CraneModel,
    /// Present once started (the first step passes the first sample).
    integration: Option<Integration<Method>>,
    method: Option<Method>,
    settings: Settings,
    init: InitialState,
    peaks: SummaryPeaks,
    labels: Labels,
    fault: Option<IntegrationError>,
    cancel: CancelToken,
    wall: Duration,
    status: Option<RunStatus>,
    /// A state's storage for the peaks' evaluations inside a step.
    scratch: Vec<f64>,
}

impl Simulation {
    /// Builds the crane and the model of `scenario` and finds the initial
    /// equilibrium.
    pub fn new(scenario: &Scenario) -> Result<Self, Error> {
        crate::scenario::check_work(&scenario.case.run)?;
        Self::on_crane(Arc::new(Crane::new(scenario)?), &scenario.case)
    }

    /// A run of `case` on a crane built before (and perhaps shared with
    /// other runs): the case's element counts, shock absorber setting and
    /// hoist kind must be those of the crane.
    pub fn on_crane(crane: Arc<Crane>, case: &LoadCase) -> Result<Self, Error> {
        crate::scenario::check_work(&case.run)?;
        let labels = Labels {
            case: case.name.clone(),
            crane: crane.name().to_string(),
            shock_absorber: case.shock_absorber.then(|| crane.shock_absorber().clone()),
            elements: [case.structure.pedestal, case.structure.a_frame, case.structure.boom],
            weight: case.load.mass * crane.gravity(),
        };
        let mut model = CraneModel::for_case(crane, case)?;
        let dim = model.dim();
        let init = model.initial_state()?;
        let run = &case.run;
        let mut settings = Settings::new(0.0, run.t_end, run.output_interval);
        let method = match run.integrator {
            IntegratorChoice::Rk4 { step } => {
                // A fixed step takes 1/h steps per second, and a few more at events.
                settings.max_steps_per_second = settings.max_steps_per_second.max(2.0 / step);
                Method::Rk4(Rk4::new(step))
            }
            IntegratorChoice::Adaptive { rtol, atol } => Method::Dopri5(Dopri5::new(rtol, atol)),
            IntegratorChoice::Stiff { rtol, atol } => Method::Rosenbrock(Rosenbrock::new(rtol, atol)),
        };
        Ok(Simulation {
            model,
            integration: None,
            method: Some(method),
            settings,
            init,
            peaks: SummaryPeaks::with_heave(heave_window(case)),
            labels,
            fault: None,
            cancel: CancelToken::new(),
            wall: Duration::ZERO,
            status: None,
            scratch: vec![0.0; dim],
        })
    }

    /// Starts from the state `y` = [q, q̇] at t = 0 instead of the static
    /// equilibrium (before the first step only; `y` must have the model's
    /// dimension and be finite).
    pub fn set_initial_state(&mut self, y: &[f64]) -> Result<(), Error> {
        let fail = |m: String| Err(Error::Model(crate::model::ModelError::Initial(m)));
        if self.integration.is_some() {
            return fail("the run has started".into());
        }
        if y.len() != self.model.dim() {
            return fail(format!("{} state components given, the model has {}", y.len(), self.model.dim()));
        }
        if let Some(i) = y.iter().position(|v| !v.is_finite()) {
            return fail(format!("state component {i} is not finite"));
        }
        self.init.y = y.to_vec();
        Ok(())
    }

    /// Uses `token` to cancel this run (e.g. one token for many runs).
    pub fn with_cancel_token(mut self, token: CancelToken) -> Self {
        self.cancel = token;
        self
    }

    /// The token that cancels this run, to hand to another thread.
    pub fn cancel_token(&self) -> CancelToken {
        self.cancel.clone()
    }

    /// The initial state and how it was found.
    pub fn initial_state(&self) -> &InitialState {
        &self.init
    }

    /// The crane in this run (its event log, last evaluation, …).
    pub fn model(&self) -> &CraneModel {
        &self.model
    }

    /// The crane drawn at the state reached ([`CraneModel::drawing`]),
    /// from a copy of the model, so that the run is untouched.
    pub fn drawing(&self) -> crate::model::Drawing {
        self.model.clone().drawing(self.t(), self.state())
    }

    /// Simulated time reached, s.
    pub fn t(&self) -> f64 {
        self.integration.as_ref().map_or(self.settings.t0, |i| i.t())
    }

    /// End time of the run, s.
    pub fn t_end(&self) -> f64 {
        self.settings.t_end
    }

    /// The state y = [q, q̇] at [`Simulation::t`].
    pub fn state(&self) -> &[f64] {
        self.integration.as_ref().map_or(&self.init.y, |i| i.state())
    }

    /// The state of the run, as one value: the model's discrete state
    /// ([`RunState`]: the load's mode, braking, the drum held, the event log
    /// so far), the integration's (the continuous state y = [q, q̇], the
    /// step size, the event functions' signs, the method's own state and
    /// the counts) and the summary's peaks so far. [`Simulation::restore`]
    /// puts it back, and the run goes on from there bit for bit as it went
    /// on from here.
    pub fn snapshot(&self) -> Snapshot {
        Snapshot {
            run: self.model.run_state().clone(),
            integration: self.integration.clone(),
            method: self.method.clone(),
            init: self.init.clone(),
            peaks: self.peaks,
            status: self.status,
            dim: self.model.dim(),
            case: self.labels.case.clone(),
            build: self.model.crane().build(),
        }
    }

    /// Puts the run back to `snapshot`, taken from this run or from another
    /// run of the same case on a crane of the same build (e.g. a fresh
    /// [`Simulation::on_crane`] of it): the next step continues from the
    /// snapshot's state as the run it was taken from did. A snapshot of
    /// another case or crane build is refused. The wall-clock time and the
    /// cancel token are this run's.
    pub fn restore(&mut self, snapshot: &Snapshot) -> Result<(), Error> {
        let build = self.model.crane().build();
        if snapshot.case != self.labels.case || snapshot.build != build || snapshot.dim != self.model.dim() {
            return Err(Error::Model(crate::model::ModelError::Mismatch(format!(
                "a snapshot of case \"{}\" ({} state components) cannot restore a run of case \"{}\" \
                 ({} state components){}",
                snapshot.case,
                snapshot.dim,
                self.labels.case,
                self.model.dim(),
                if snapshot.build != build { " on a crane of another build" } else { "" }
            ))));
        }
        self.model.set_run_state(snapshot.run.clone());
        self.integration = snapshot.integration.clone();
        self.method = snapshot.method.clone();
        self.init = snapshot.init.clone();
        self.peaks = snapshot.peaks;
        self.status = snapshot.status;
        self.fault = None;
        Ok(())
    }

    /// Where the run stands.
    pub fn progress(&self) -> Progress {
        Progress { t: self.t(), t_end: self.settings.t_end, status: self.status }
    }

    /// One integration step (accepted or rejected), its samples passed to
    /// `sink`. Once the run is over it returns at once with the status.
    /// A numerical failure (a blow-up, steps too small or too many, a
    /// broken invariant of the results) is an error; a cancel is not: the
    /// run is then over with [`RunStatus::Cancelled`].
    pub fn step(&mut self, sink: &mut dyn SampleSink) -> Result<Progress, Error> {
        if self.status.is_some() {
            return Ok(self.progress());
        }
        let started = Instant::now();
        let mut feed = Feed {
            peaks: &mut self.peaks,
            sink,
            cancel: &self.cancel,
            weight: self.labels.weight,
            fault: &mut self.fault,
            scratch: &mut self.scratch,
            stop: false,
        };
        let outcome = match &mut self.integration {
            None => {
                let method = self.method.take().expect("a simulation not started has its method");
                Integration::start(&mut self.model, method, &self.init.y, self.settings, &mut feed).map(|i| {
                    let finished = i.is_finished();
                    self.integration = Some(i);
                    if finished {
                        StepOutcome::Finished
                    } else {
                        StepOutcome::Accepted
                    }
                })
            }
            Some(i) => i.step(&mut self.model, &mut feed),
        };
        self.wall += started.elapsed();
        // A broken invariant stops the run (the driver sees a request to stop).
        if let Some(fault) = self.fault.take() {
            self.status = Some(RunStatus::Failed { t_s: self.t() });
            return Err(fault.into());
        }
        match outcome {
            Ok(StepOutcome::Finished) => self.status = Some(RunStatus::Completed),
            Ok(_) => {}
            Err(IntegrationError::Cancelled { t }) => self.status = Some(RunStatus::Cancelled { t_s: t }),
            Err(e) => {
                self.status = Some(RunStatus::Failed { t_s: self.t() });
                return Err(e.into());
            }
        }
        Ok(self.progress())
    }

    /// Steps until the simulated time reaches `t` (s) (the last step may
    /// pass it) or the run is over.
    pub fn advance_to(&mut self, t: f64, sink: &mut dyn SampleSink) -> Result<Progress, Error> {
        loop {
            let p = self.step(sink)?;
            if p.is_done() || p.t >= t {
                return Ok(p);
            }
        }
    }

    /// Steps to the end; `progress` is called with the simulated time after
    /// every step.
    pub fn run_to_end(mut self, sink: &mut dyn SampleSink, progress: &mut dyn FnMut(f64)) -> Result<RunOutput, Error> {
        while !self.step(sink)?.is_done() {
            progress(self.t());
        }
        Ok(self.finish())
    }

    /// The summary of the run so far (of the whole run once it is over).
    pub fn summary(&self) -> Summary {
        let p = &self.peaks;
        let (hoist, luffing, hook) = (p.hoist_tension(), p.luffing_tension(), p.hook_load());
        let stroke = self.labels.shock_absorber.as_ref().map(|sa| (p.sa_stroke(), sa));
        let log = self.model.log();
        let stats = self.stats();
        let integrator = match (&self.integration, &self.method) {
            (Some(i), _) => crate::integrators::Stepper::name(i.stepper()),
            (None, Some(m)) => crate::integrators::Stepper::name(m),
            (None, None) => "",
        };
        let init = &self.init;
        let heave = p.heave.deviations();
        Summary {
            case: self.labels.case.clone(),
            crane: self.labels.crane.clone(),
            shock_absorber: stroke.is_some(),
            integrator: integrator.to_string(),
            t_end_s: p.last.map_or(self.settings.t_end, |s| s.t),
            hoist_tension_max_N: hoist.value,
            hoist_tension_max_t_s: hoist.t,
            luffing_tension_max_N: luffing.value,
            luffing_tension_max_t_s: luffing.t,
            hook_load_max_N: hook.value,
            static_hook_load_N: init.static_hook_load,
            dynamic_factor: hook.value / init.static_hook_load,
            first_taut_t_s: log.first_taut,
            slack_t_s: log.slack.clone(),
            lift_off_t_s: log.lift_offs.first().copied(),
            landings: log.landings.clone(),
            sa_stroke_max_m: stroke.map(|(s, _)| s.value),
            sa_stroke_max_t_s: stroke.map(|(s, _)| s.t),
            sa_stroke_margin_m: stroke.map(|(s, sa)| sa.margin(s.value)),
            sa_bottoming_t_s: log.bottoming.clone(),
            events_not_listed: log.unlisted,
            two_block: log.two_block,
            water_entry_t_s: log.water_entries.first().copied(),
            submerged_t_s: log.submersions.first().copied(),
            seabed_landing: log.seabed_landing,
            compensation_tip_heave_std_m: heave.map(|h| h.0),
            compensation_residual_heave_std_m: heave.map(|h| h.1),
            compensation_efficiency: heave.map(|(tip, hook)| 1.0 - hook / tip),
            lift_trigger_t_s: self.model.inputs().compensation.as_ref().and_then(|c| c.lift()),
            load_z_end_m: p.last.map_or(f64::NAN, |s| s.load[2]),
            slew_bearing: p.slew_bearing(),
            foot_pin: p.foot_pin(),
            elements: self.labels.elements,
            steps: stats.steps,
            rejected_steps: stats.rejected,
            rhs_evaluations: stats.rhs_evaluations,
            events: stats.events,
            newton_iterations: init.newton_iterations,
            solver_wall_s: self.wall.as_secs_f64(),
        }
    }

    /// Integration counts so far.
    pub fn stats(&self) -> Stats {
        self.integration.as_ref().map(|i| i.stats()).unwrap_or_default()
    }

    /// The results: the summary, the event log, the counts and the status
    /// (no samples: they went to the sinks). A run not stepped to its end
    /// counts as cancelled where it stands.
    pub fn finish(self) -> RunOutput {
        RunOutput {
            samples: Vec::new(),
            summary: self.summary(),
            log: self.model.log().clone(),
            stats: self.stats(),
            status: self.status.unwrap_or(RunStatus::Cancelled { t_s: self.t() }),
        }
    }
}

/// The window of the heave compensator's statistics: a compensator of the
/// boom tip's heave, from its switch-on (a deck-following one is judged by
/// its lift, not by the hook's residual heave).
fn heave_window(case: &LoadCase) -> crate::results::HeaveStatistics {
    match &case.heave_compensation {
        Some(c) if c.mode == crate::description::CompensationMode::BoomTip => {
            crate::results::HeaveStatistics::from(c.start)
        }
        _ => crate::results::HeaveStatistics::default(),
    }
}

/// Runs `scenario` to its end keeping every sample; `progress` is called
/// with the simulated time after every step.
pub fn run(scenario: &Scenario, progress: &mut dyn FnMut(f64)) -> Result<RunOutput, Error> {
    run_cancellable(scenario, progress, &CancelToken::new())
}

/// As [`run`], but the run stops within one step of `cancel` being set
/// (from another thread, or a Ctrl-C handler) and returns the results so
/// far with [`RunStatus::Cancelled`].
pub fn run_cancellable(
    scenario: &Scenario,
    progress: &mut dyn FnMut(f64),
    cancel: &CancelToken,
) -> Result<RunOutput, Error> {
    // The bounds of [run] hold for scenarios built in code too: no run may
    // ask for an unbounded time series.
    crate::scenario::check_run(&scenario.case.run)?;
    let sim = Simulation::new(scenario)?.with_cancel_token(cancel.clone());
    // Reserve for the expected rows, but never in proportion to an input
    // without a bound (the vector grows as needed beyond).
    let run = &scenario.case.run;
    let capacity = ((run.t_end / run.output_interval).ceil() as usize).saturating_add(2).min(1 << 16);
    let mut samples = Vec::with_capacity(capacity);
    let mut out = sim.run_to_end(&mut samples, progress)?;
    out.samples = samples;
    Ok(out)
}

/// Writes `timeseries.csv` and then `summary.json` ([`RUN_FILES`](crate::output::RUN_FILES))
/// into `dir` (created if missing), each whole through a temporary file and
/// a rename ([`crate::output`]). `summary.json` is written last: its
/// presence marks a complete set. Earlier results are not removed here;
/// call [`prepare_folder`](crate::output::prepare_folder) before the run for that.
pub fn write_outputs(dir: &Path, output: &RunOutput) -> Result<(), Error> {
    std::fs::create_dir_all(dir).map_err(|e| crate::output::OutputError {
        path: dir.to_path_buf(),
        reason: format!("cannot create folder: {e}"),
    })?;
    let [csv, json] = crate::output::RUN_FILES;
    results::write_csv(&dir.join(csv), &output.samples)?;
    results::write_summary(&dir.join(json), &output.summary)?;
    Ok(())
}
