//! `offcrane run`.

use std::path::PathBuf;

use clap::{Args, ValueEnum};
use offcrane::description::{IntegratorChoice, Scenario};
use offcrane::integrators::IntegrationError;
use offcrane::message::one_line;
use offcrane::output;
use offcrane::scenario::load_scenario;
use offcrane::simulate::{self, CancelToken, NoSamples, RunOutput, RunStatus, Simulation};

use crate::figures;
use crate::interrupt;
use crate::progress::Progress;
use crate::realisations::REALISATION_OUTPUTS;
use crate::Failure;

/// Which integrator.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum IntegratorArg {
    /// Classical Runge–Kutta, fixed step (--step).
    Rk4,
    /// Dormand–Prince 5(4) with error control (--rtol) and event location.
    Adaptive,
    /// Rosenbrock-W ROS34PW2 with error control (--rtol): for the flexible crane.
    Stiff,
}

/// Arguments of `offcrane run`.
#[derive(Debug, Args)]
pub struct RunArgs {
    /// Load case file (TOML), e.g. examples/lc2.toml.
    pub scenario: PathBuf,
    /// Output directory for timeseries.csv, summary.json and the plots.
    #[arg(long, default_value = "out/run")]
    pub out: PathBuf,
    /// Lock the shock absorber (sheave at zero stroke, no coordinate).
    #[arg(long)]
    pub no_shock_absorber: bool,
    /// Integrator (overrides the file's [run] integrator): adaptive for the rigid crane, stiff for the flexible one.
    #[arg(long, value_enum)]
    pub integrator: Option<IntegratorArg>,
    /// RK4 step size, s (default: the file's step_s, or the library's default).
    #[arg(long, value_name = "H", allow_hyphen_values = true, help = step_help())]
    pub step: Option<f64>,
    /// Relative tolerance of the adaptive or stiff integrator (default: the library's).
    #[arg(long, value_name = "R", allow_hyphen_values = true, help = rtol_help())]
    pub rtol: Option<f64>,
    /// End time of the run, s (overrides the file's t_end_s).
    #[arg(long, value_name = "T", allow_hyphen_values = true)]
    pub t_end: Option<f64>,
    /// Do not write plots.
    #[arg(long)]
    pub no_plots: bool,
    /// Keep no time series: write summary.json only (no timeseries.csv, no
    /// plots). The run's memory then does not grow with its length, and
    /// the limit on time series rows does not apply.
    #[arg(long)]
    pub no_timeseries: bool,
    /// Run N lift attempts, one per realisation of the case's sea state
    /// (seeds sea.seed … sea.seed + N − 1; with a wave record, its N
    /// consecutive windows of t_end_s), in parallel; writes
    /// realisations.csv, statistics.json and the Gumbel plot instead of a
    /// time series.
    #[arg(long, value_name = "N", allow_hyphen_values = true)]
    pub realisations: Option<i64>,
    /// With --realisations: the hook load capacity, N, whose exceedance
    /// probability statistics.json gives.
    #[arg(long = "capacity-N", value_name = "N", allow_hyphen_values = true)]
    pub capacity: Option<f64>,
    /// With --realisations: the percentiles of each peak in
    /// statistics.json, comma-separated, each between 0 and 100.
    #[arg(long, value_name = "P,P,…", value_delimiter = ',', allow_hyphen_values = true)]
    pub percentiles: Option<Vec<f64>>,
    /// With --realisations: worker threads (default: all cores).
    #[arg(long, value_name = "N", allow_hyphen_values = true)]
    pub threads: Option<i64>,
    /// No progress bar and no summary on the terminal.
    #[arg(long)]
    pub quiet: bool,
}

/// Help of `--step`, with the default from the library.
fn step_help() -> String {
    format!("RK4 step size, s (default {:e} s, or the file's step_s)", IntegratorChoice::DEFAULT_RK4_STEP)
}

/// Help of `--rtol`, with the defaults from the library.
fn rtol_help() -> String {
    format!(
        "Relative tolerance of the adaptive or stiff integrator (default {:e} adaptive, {:e} stiff)",
        IntegratorChoice::DEFAULT_RTOL,
        IntegratorChoice::DEFAULT_STIFF_RTOL
    )
}

fn positive(flag: &str, v: f64) -> Result<f64, Failure> {
    if v.is_finite() && v > 0.0 {
        Ok(v)
    } else {
        Err(Failure::input(format!("{flag}: must be a positive number, got {}", offcrane::message::number(v))))
    }
}

/// Applies the command-line overrides to a loaded scenario.
pub fn apply_overrides(sc: &mut Scenario, a: &RunArgs) -> Result<(), Failure> {
    apply_overrides_keeping(sc, a, !a.no_timeseries)
}

/// [`apply_overrides`] for a run that keeps its time series if `keep`.
pub fn apply_overrides_keeping(sc: &mut Scenario, a: &RunArgs, keep: bool) -> Result<(), Failure> {
    let case = &mut sc.case;
    if a.no_shock_absorber {
        case.shock_absorber = false;
    }
    if let Some(t) = a.t_end {
        case.run.t_end = positive("--t-end", t)?;
        case.run.output_interval = case.run.output_interval.min(case.run.t_end);
    }
    let current = case.run.integrator;
    let kind = a.integrator.unwrap_or(match current {
        IntegratorChoice::Rk4 { .. } => IntegratorArg::Rk4,
        IntegratorChoice::Adaptive { .. } => IntegratorArg::Adaptive,
        IntegratorChoice::Stiff { .. } => IntegratorArg::Stiff,
    });
    case.run.integrator = match kind {
        IntegratorArg::Rk4 => {
            if a.rtol.is_some() {
                return Err(Failure::input("--rtol: only for --integrator adaptive"));
            }
            let step = match (a.step, current) {
                (Some(h), _) => positive("--step", h)?,
                (None, IntegratorChoice::Rk4 { step }) => step,
                (None, _) => IntegratorChoice::DEFAULT_RK4_STEP,
            };
            IntegratorChoice::Rk4 { step }
        }
        IntegratorArg::Adaptive | IntegratorArg::Stiff => {
            if a.step.is_some() {
                return Err(Failure::input("--step: only for --integrator rk4"));
            }
            let switching = !matches!(
                (kind, current),
                (IntegratorArg::Adaptive, IntegratorChoice::Adaptive { .. })
                    | (IntegratorArg::Stiff, IntegratorChoice::Stiff { .. })
            );
            let default_rtol = if kind == IntegratorArg::Stiff {
                IntegratorChoice::DEFAULT_STIFF_RTOL
            } else {
                IntegratorChoice::DEFAULT_RTOL
            };
            let (rtol0, atol) = match current {
                IntegratorChoice::Adaptive { atol, .. } | IntegratorChoice::Stiff { atol, .. } if switching => {
                    (default_rtol, atol)
                }
                IntegratorChoice::Adaptive { rtol, atol } | IntegratorChoice::Stiff { rtol, atol } => (rtol, atol),
                _ => (default_rtol, IntegratorChoice::DEFAULT_ATOL),
            };
            let rtol = match a.rtol {
                Some(r) if r.is_finite() && r > 0.0 && r < 0.1 => r,
                Some(r) => return Err(Failure::input(format!("--rtol: must lie between 0 and 0.1, got {r}"))),
                None => rtol0,
            };
            if kind == IntegratorArg::Stiff {
                IntegratorChoice::Stiff { rtol, atol }
            } else {
                IntegratorChoice::Adaptive { rtol, atol }
            }
        }
    };
    // The bounds of [run] (docs/scenario.md), after the overrides: a run's
    // length, tolerances and step, and, if its time series is kept, the
    // number of its rows.
    let flag_of = |key: &'static str| match key {
        "run.t_end_s" | "run.output_interval_s" if a.t_end.is_some() => "--t-end",
        "run.rtol" if a.rtol.is_some() => "--rtol",
        "run.step_s" if a.step.is_some() => "--step",
        key => key,
    };
    // A key the file set is named with the file.
    let named = |key: &'static str| match flag_of(key) {
        flag if flag.starts_with("--") => flag.to_string(),
        key => format!("{}: {key}", a.scenario.display()),
    };
    if let Err(e) = offcrane::scenario::check_work(&case.run) {
        return Err(Failure::input(format!("{}: {}", named(e.key), e.message)));
    }
    if keep {
        if let Err(e) = offcrane::scenario::check_time_series(case.run.t_end, case.run.output_interval) {
            return Err(Failure::input(format!(
                "{}: {}; or keep no time series (--no-timeseries)",
                named(e.key),
                e.message
            )));
        }
    }
    Ok(())
}

/// Runs a scenario with a progress bar, keeping its time series unless
/// `keep` is false; it stops within one step once `cancel` is set (by
/// Ctrl-C), and a run that completes after `cancel` was set counts as
/// interrupted too.
pub fn run_with_progress(
    sc: &Scenario,
    quiet: bool,
    keep: bool,
    cancel: &CancelToken,
) -> Result<RunOutput, offcrane::Error> {
    let mut progress = Progress::new(&sc.case.name, sc.case.run.t_end, quiet);
    let out = if keep {
        simulate::run_cancellable(sc, &mut |t| progress.update(t), cancel)
    } else {
        Simulation::new(sc)
            .map(|s| s.with_cancel_token(cancel.clone()))
            .and_then(|s| s.run_to_end(&mut NoSamples, &mut |t| progress.update(t)))
    };
    progress.finish();
    let out = out?;
    if let RunStatus::Cancelled { t_s } = out.status {
        return Err(IntegrationError::Cancelled { t: t_s }.into());
    }
    if cancel.is_cancelled() {
        return Err(IntegrationError::Cancelled { t: sc.case.run.t_end }.into());
    }
    Ok(out)
}

/// The files `offcrane run` writes into `--out`.
pub const RUN_OUTPUTS: [&str; 6] = ["timeseries.csv", "summary.json", "plots.png", "plots.svg", "sea.png", "sea.svg"];

/// The files of `offcrane run` with and without `--realisations`
/// ([`RUN_OUTPUTS`] and [`REALISATION_OUTPUTS`]): either removes all of
/// them from `--out` before it starts, so that `--no-plots` leaves no
/// earlier plots, a failed or interrupted run no earlier results, and a
/// run's `summary.json` never stands beside another run's
/// `statistics.json`.
pub fn run_folder_files() -> Vec<&'static str> {
    RUN_OUTPUTS.iter().chain(&REALISATION_OUTPUTS).copied().collect()
}

/// `offcrane run`.
pub fn execute(a: RunArgs) -> Result<(), Failure> {
    let cancel = interrupt::token();
    let loaded = load_scenario(&a.scenario).map_err(offcrane::Error::from)?;
    let mut sc = loaded.scenario;
    if !a.quiet {
        for w in &loaded.warnings {
            eprintln!("warning: {}", one_line(w));
        }
    }
    if a.realisations.is_some() || a.capacity.is_some() || a.threads.is_some() || a.percentiles.is_some() {
        return crate::realisations::execute(sc, &a, cancel);
    }
    apply_overrides(&mut sc, &a)?;
    let keep = !a.no_timeseries;
    // Before the run, so that a failed or interrupted run leaves none of
    // the earlier run's files to be taken for its own.
    output::prepare_folder(&a.out, &run_folder_files()).map_err(Failure::output_folder)?;
    let mut out = run_with_progress(&sc, a.quiet, keep, cancel).map_err(|e| Failure::of_case(&a.scenario, e))?;
    // A case in a sea state: the standards' factors beside the simulation.
    if let Some(rep) = sea_standards(&sc, a.quiet) {
        let f = offcrane::standards::simulated_dynamic_factor(&out.summary, sc.case.load.mass, sc.crane.gravity);
        out.summary.standards = Some(offcrane::standards::StandardsReport { simulated_dynamic_factor: Some(f), ..rep });
    }
    // Plots first, summary.json last: its presence marks a complete set.
    if keep && !a.no_plots {
        let fig = figures::run_figure(&sc.case.name, &[(variant_label(&sc), &out)]);
        offcrane_plot::write_figure(&fig, &a.out.join("plots"))?;
        // A case in a sea state: the sea-state figure with the lift.
        if sc.case.sea.is_some() {
            let interval = crate::sea::DEFAULT_INTERVAL.min(sc.case.run.t_end);
            let p = offcrane::excitation::preview(&sc.case, sc.crane.gravity, sc.case.run.t_end, interval)
                .map_err(|e| Failure { message: format!("{}: sea state: {e}", a.scenario.display()), code: 1 })?
                .expect("the case has a sea state");
            let fig = crate::sea::figure(&sc, &p, Some((&out.samples, out.summary.lift_off_t_s)));
            offcrane_plot::write_figure(&fig, &a.out.join("sea"))?;
        }
    }
    if keep {
        simulate::write_outputs(&a.out, &out)?;
    } else {
        let [_, json] = offcrane::output::RUN_FILES;
        offcrane::results::write_summary(&a.out.join(json), &out.summary).map_err(offcrane::Error::from)?;
    }
    if !a.quiet {
        print_summary(&a.out, &out);
    }
    Ok(())
}

/// The standards' report at the sea state's Hs for a case with a `[sea]`
/// table (`None` without one); a case the standards do not cover (a crane
/// base moved by its own series) gets a warning instead, unless `quiet`.
pub fn sea_standards(sc: &Scenario, quiet: bool) -> Option<offcrane::standards::StandardsReport> {
    let sea = sc.case.sea.as_ref()?;
    match offcrane::standards::report(sc, sea.state.hs) {
        Ok(rep) => {
            if !quiet {
                for w in &rep.warnings {
                    eprintln!("warning: {}", one_line(w));
                }
            }
            Some(rep)
        }
        Err(e) => {
            if !quiet {
                eprintln!("warning: no standards' factors in the summary: {}", one_line(&e.to_string()));
            }
            None
        }
    }
}

/// "with shock absorber" or "without shock absorber".
pub fn variant_label(sc: &Scenario) -> String {
    if sc.case.shock_absorber { "with shock absorber" } else { "without shock absorber" }.to_string()
}

fn print_summary(dir: &std::path::Path, out: &RunOutput) {
    let s = &out.summary;
    let opt = |v: Option<f64>, unit: &str| v.map_or("none".to_string(), |x| format!("{x:.3} {unit}"));
    println!(
        "{} on {} ({}, {})",
        figures::short_name(&s.case),
        figures::short_name(&s.crane),
        if s.shock_absorber { "shock absorber working" } else { "shock absorber locked" },
        s.integrator
    );
    println!(
        "  hoist rope tension, one line   max {:>10.1} kN at t = {:.3} s",
        s.hoist_tension_max_N / 1e3,
        s.hoist_tension_max_t_s
    );
    println!(
        "  luffing rope tension, one line max {:>10.1} kN at t = {:.3} s",
        s.luffing_tension_max_N / 1e3,
        s.luffing_tension_max_t_s
    );
    println!(
        "  hook load                      max {:>10.1} kN (static {:.1} kN, dynamic factor {:.3})",
        s.hook_load_max_N / 1e3,
        s.static_hook_load_N / 1e3,
        s.dynamic_factor
    );
    println!("  hoist rope first taut          {}", opt(s.first_taut_t_s, "s"));
    println!("  lift-off                       {}", opt(s.lift_off_t_s, "s"));
    if !s.landings.is_empty() {
        let l: Vec<String> =
            s.landings.iter().map(|l| format!("{:.3} s at {:.3} m/s", l.t_s, l.relative_speed_m_s)).collect();
        println!("  landings (re-hits)             {}", l.join(", "));
    }
    if let (Some(m), Some(margin)) = (s.sa_stroke_max_m, s.sa_stroke_margin_m) {
        println!(
            "  shock absorber stroke          max {m:.3} m, margin to Δmax − Δsafe {margin:.3} m{}",
            if s.sa_bottoming_t_s.is_empty() { "" } else { " — BOTTOMED OUT" }
        );
    }
    if let Some(tb) = &s.two_block {
        let what = match tb.action {
            offcrane::description::TwoBlockAction::EndRun => "run ended",
            offcrane::description::TwoBlockAction::StopHoist => "hoist stopped",
        };
        println!(
            "  ANTI-TWO-BLOCK                 tripped at t = {:.3} s, hook {:.3} m from the tip sheave: {what}",
            tb.t_s, tb.distance_m
        );
    }
    println!("  load z at end                  {:.3} m", s.load_z_end_m);
    println!(
        "  slew bearing                   axial max {:.1} kN, radial max {:.1} kN, tilting moment max {:.0} kN·m",
        s.slew_bearing.Fz_N.max / 1e3,
        s.slew_bearing.radial_force_max_N / 1e3,
        s.slew_bearing.tilting_moment_max_N_m / 1e3
    );
    println!("  boom foot pin                  force max {:.1} kN", s.foot_pin.force_max_N / 1e3);
    println!(
        "  solver                         {} steps ({} rejected), {} rhs evaluations, {} events, {:.3} s",
        s.steps, s.rejected_steps, s.rhs_evaluations, s.events, s.solver_wall_s
    );
    println!("  written to                     {}", dir.display());
}
