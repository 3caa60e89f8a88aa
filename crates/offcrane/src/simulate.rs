//! A whole run: scenario → model → initial equilibrium → integration →
//! time series and summary.

use std::ops::ControlFlow;
use std::path::Path;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::Instant;

use crate::description::{IntegratorChoice, Scenario};
use crate::error::Error;
use crate::forces::contact::LoadMode;
use crate::integrators::{self, Dopri5, IntegrationError, Observer, OdeSystem, Rk4, Rosenbrock, Settings, Stats};
use crate::model::{CraneModel, EventLog, InitialState};
use crate::results::{self, peak, ConnectionPeaks, Sample, Summary};

/// What a run produces.
#[derive(Debug, Clone)]
pub struct RunOutput {
    /// The time series at the output interval.
    pub samples: Vec<Sample>,
    /// The summary.
    pub summary: Summary,
    /// The model's event log.
    pub log: EventLog,
    /// Integration counts.
    pub stats: Stats,
}

/// Collects samples, checks them, reports progress and watches the cancel
/// flag.
struct Collector<'a> {
    samples: Vec<Sample>,
    progress: &'a mut dyn FnMut(f64),
    cancel: &'a AtomicBool,
    /// The load's weight m·g, N, the scale of the support force check.
    weight: f64,
    /// The first sample that broke an invariant.
    fault: Option<IntegrationError>,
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
    let state = match model.load_mode() {
        LoadMode::Air => 0,
        LoadMode::Resting(_) => 1,
        LoadMode::Fixed(_) => 2,
    };
    let r = model.reactions(t, y);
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
    }
}

impl Observer<CraneModel> for Collector<'_> {
    fn sample(&mut self, sys: &mut CraneModel, t: f64, y: &[f64]) {
        let s = sample(sys, t, y);
        if self.fault.is_none() {
            if let Some(reason) = sample_fault(&s, self.weight) {
                self.fault = Some(IntegrationError::Invariant { t, reason, state: sys.describe_state(y) });
            }
        }
        self.samples.push(s);
    }
    fn progress(&mut self, t: f64) -> ControlFlow<()> {
        (self.progress)(t);
        if self.fault.is_some() || self.cancel.load(Ordering::Relaxed) {
            ControlFlow::Break(())
        } else {
            ControlFlow::Continue(())
        }
    }
}

/// Builds the model of `scenario` and finds its initial state.
pub fn prepare(scenario: &Scenario) -> Result<(CraneModel, InitialState), Error> {
    let mut model = CraneModel::new(scenario)?;
    let init = model.initial_state()?;
    Ok((model, init))
}

/// Runs `scenario`; `progress` is called with the simulated time after
/// every step.
pub fn run(scenario: &Scenario, progress: &mut dyn FnMut(f64)) -> Result<RunOutput, Error> {
    run_cancellable(scenario, progress, &AtomicBool::new(false))
}

/// As [`run`], but the run stops within one step of `cancel` being set
/// (from another thread, or a Ctrl-C handler) with
/// [`IntegrationError::Cancelled`](crate::integrators::IntegrationError::Cancelled).
pub fn run_cancellable(
    scenario: &Scenario,
    progress: &mut dyn FnMut(f64),
    cancel: &AtomicBool,
) -> Result<RunOutput, Error> {
    // The bounds of [run] hold for scenarios built in code too: no run may
    // ask for an unbounded time series.
    crate::scenario::check_run(&scenario.case.run)?;
    let (mut model, init) = prepare(scenario)?;
    let run = &scenario.case.run;
    let mut settings = Settings::new(0.0, run.t_end, run.output_interval);
    if let IntegratorChoice::Rk4 { step } = run.integrator {
        // A fixed step takes 1/h steps per second, and a few more at events.
        settings.max_steps_per_second = settings.max_steps_per_second.max(2.0 / step);
    }
    // Reserve for the expected rows, but never in proportion to an input
    // without a bound (the vector grows as needed beyond).
    let capacity = ((run.t_end / run.output_interval).ceil() as usize).saturating_add(2).min(1 << 16);
    let mut collector = Collector {
        samples: Vec::with_capacity(capacity),
        progress,
        cancel,
        weight: scenario.case.load.mass * scenario.crane.gravity,
        fault: None,
    };
    let started = Instant::now();
    let result = match run.integrator {
        IntegratorChoice::Rk4 { step } => {
            let mut s = Rk4::new(step);
            integrators::integrate(&mut model, &mut s, &init.y, &settings, &mut collector).map(|st| (st, "rk4"))
        }
        IntegratorChoice::Adaptive { rtol, atol } => {
            let mut s = Dopri5::new(rtol, atol);
            integrators::integrate(&mut model, &mut s, &init.y, &settings, &mut collector).map(|st| (st, "dopri5"))
        }
        IntegratorChoice::Stiff { rtol, atol } => {
            let mut s = Rosenbrock::new(rtol, atol);
            integrators::integrate(&mut model, &mut s, &init.y, &settings, &mut collector).map(|st| (st, "ros34pw2"))
        }
    };
    // A broken invariant stops the run (the driver sees a request to stop).
    if let Some(fault) = collector.fault.take() {
        return Err(fault.into());
    }
    let (stats, name) = result?;
    let solver_wall = started.elapsed().as_secs_f64();
    let samples = collector.samples;
    let log = model.log().clone();
    let summary = summarize(scenario, &samples, &log, &stats, name, &init, solver_wall);
    Ok(RunOutput { samples, summary, log, stats })
}

fn summarize(
    scenario: &Scenario,
    samples: &[Sample],
    log: &EventLog,
    stats: &Stats,
    integrator: &str,
    init: &InitialState,
    solver_wall: f64,
) -> Summary {
    let hoist = peak(samples, |s| s.hoist_tension);
    let luffing = peak(samples, |s| s.luffing_tension);
    let hook = peak(samples, |s| s.hook_load);
    let sa_on = scenario.case.shock_absorber;
    let stroke = sa_on.then(|| peak(samples, |s| s.sa_stroke));
    let sa = &scenario.crane.shock_absorber;
    Summary {
        case: scenario.case.name.clone(),
        crane: scenario.crane.name.clone(),
        shock_absorber: sa_on,
        integrator: integrator.to_string(),
        t_end_s: samples.last().map_or(scenario.case.run.t_end, |s| s.t),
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
        sa_stroke_max_m: stroke.map(|p| p.value),
        sa_stroke_max_t_s: stroke.map(|p| p.t),
        sa_stroke_margin_m: stroke.map(|p| sa.margin(p.value)),
        sa_bottoming_t_s: log.bottoming.clone(),
        two_block: log.two_block,
        load_z_end_m: samples.last().map_or(f64::NAN, |s| s.load[2]),
        slew_bearing: ConnectionPeaks::of(samples, |s| s.slew_bearing),
        foot_pin: ConnectionPeaks::of(samples, |s| s.foot_pin),
        elements: [scenario.case.structure.pedestal, scenario.case.structure.a_frame, scenario.case.structure.boom],
        steps: stats.steps,
        rejected_steps: stats.rejected,
        rhs_evaluations: stats.rhs_evaluations,
        events: stats.events,
        newton_iterations: init.newton_iterations,
        solver_wall_s: solver_wall,
    }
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
