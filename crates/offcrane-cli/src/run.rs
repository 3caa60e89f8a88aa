//! `offcrane run`.

use offcrane::description::Scenario;
use offcrane::integrators::IntegrationError;
use offcrane::message::one_line;
use offcrane::output;
use offcrane::scenario::load_scenario;
use offcrane::simulate::{self, CancelToken, NoSamples, RunOutput, RunStatus, Simulation};

use crate::figures;
use crate::interrupt;
use crate::progress::Progress;
use crate::run_args::{apply_overrides, run_folder_files, RunArgs};
use crate::Failure;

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

/// `offcrane run`.
pub fn execute(a: RunArgs) -> Result<(), Failure> {
    let cancel = interrupt::token();
    let loaded = load_scenario(&a.scenario).map_err(offcrane::Error::from)?;
    let mut sc = loaded.scenario;
    let mut warnings: Vec<String> = loaded.warnings.iter().map(|w| one_line(w)).collect();
    if !a.quiet {
        for w in &warnings {
            eprintln!("warning: {w}");
        }
    }
    if a.realisations.is_some() || a.capacity.is_some() || a.threads.is_some() || a.percentiles.is_some() {
        return crate::realisations::execute(sc, &a, cancel, warnings);
    }
    apply_overrides(&mut sc, &a)?;
    let keep = !a.no_timeseries;
    // Before the run, so that a failed or interrupted run leaves none of
    // the earlier run's files to be taken for its own.
    output::prepare_folder(&a.out, &run_folder_files()).map_err(Failure::output_folder)?;
    let out = run_with_progress(&sc, a.quiet, keep, cancel).map_err(|e| Failure::of_case(&a.scenario, e))?;
    // A case in a sea state: the standards' factors beside the simulation.
    let standards = offcrane::studies::standards::of_run(&sc, &out.summary)
        .and_then(|found| crate::run_args::standards_warned(found, a.quiet, &mut warnings));
    // Plots first, summary.json last: its presence marks a complete set.
    if keep && !a.no_plots {
        let fig = figures::run_figure(&sc.case.name, &[(variant_label(&sc), &out)]);
        offcrane_plot::write_figure(&fig, &a.out.join("plots"))?;
        // A case in a sea state: the sea-state figure with the lift.
        if sc.case.sea.is_some() {
            let interval = offcrane::excitation::preview::DEFAULT_INTERVAL.min(sc.case.run.t_end);
            let p = sc
                .case
                .sea_preview(sc.crane.gravity, sc.case.run.t_end, interval)
                .map_err(|e| Failure { message: format!("{}: sea state: {e}", a.scenario.display()), code: 1 })?
                .expect("the case has a sea state");
            let fig = crate::sea::figure(&sc, &p, Some((&out.samples, out.summary.lift_off_t_s)));
            offcrane_plot::write_figure(&fig, &a.out.join("sea"))?;
        }
    }
    // The time series, then summary.json: its presence marks a complete set.
    let [csv, json] = offcrane::output::RUN_FILES;
    if keep {
        offcrane::results::write_csv(&a.out.join(csv), &out.samples).map_err(offcrane::Error::from)?;
    }
    // What made the folder (run.json) and the scenario resolved
    // (scenario.toml), for its calculation report.
    offcrane_report::record(&a.out, "run", std::env::args().collect(), crate::report::program(), &sc, warnings)
        .map_err(offcrane::Error::from)?;
    let report = offcrane::studies::standards::RunReport { summary: &out.summary, standards: standards.as_ref() };
    report.write(&a.out.join(json)).map_err(offcrane::Error::from)?;
    if a.report {
        crate::report::write(&a.out, &a.out.join(crate::report::FILE))?;
    }
    if !a.quiet {
        print_summary(&a.out, &out, &sc.case);
    }
    Ok(())
}

/// "with shock absorber" or "without shock absorber".
pub fn variant_label(sc: &Scenario) -> String {
    if sc.case.shock_absorber { "with shock absorber" } else { "without shock absorber" }.to_string()
}

fn print_summary(dir: &std::path::Path, out: &RunOutput, case: &offcrane::description::LoadCase) {
    let s = &out.summary;
    let sea = case.sea.as_ref().map(|s| &s.state);
    let deck_following = case
        .heave_compensation
        .is_some_and(|c| matches!(c.mode, offcrane::description::CompensationMode::DeckFollowing { .. }));
    let opt = |v: Option<f64>, unit: &str| v.map_or("none".to_string(), |x| format!("{x:.3} {unit}"));
    println!(
        "{} on {} ({}, {})",
        figures::short_name(&s.case),
        figures::short_name(&s.crane),
        if s.shock_absorber { "shock absorber working" } else { "shock absorber locked" },
        offcrane::integrators::described(&s.integrator)
    );
    if let Some(st) = sea {
        println!("  sea state                      {}", crate::sea::sea_title(st));
    }
    // Forces and moments in their summary keys' units (kN, kN·m).
    let shown = |key: &str| offcrane::results::summary_key(key).shown();
    let (hoist, luffing, hook, static_load) = (
        shown("hoist_tension_max_N"),
        shown("luffing_tension_max_N"),
        shown("hook_load_max_N"),
        shown("static_hook_load_N"),
    );
    println!(
        "  hoist rope tension, one line   max {:>10.1} {} at t = {:.3} s",
        hoist.value(s.hoist_tension_max_N),
        hoist.unit,
        s.hoist_tension_max_t_s
    );
    println!(
        "  luffing rope tension, one line max {:>10.1} {} at t = {:.3} s",
        luffing.value(s.luffing_tension_max_N),
        luffing.unit,
        s.luffing_tension_max_t_s
    );
    println!(
        "  hook load                      max {:>10.1} {} (static {:.1} {}, dynamic factor {:.3})",
        hook.value(s.hook_load_max_N),
        hook.unit,
        static_load.value(s.static_hook_load_N),
        static_load.unit,
        s.dynamic_factor
    );
    match s.lift_trigger_t_s {
        Some(t) => println!("  deck-following lift trigger    {t:.3} s (a crest of the deck's measured heave)"),
        None if deck_following => {
            println!(
                "  deck-following lift trigger    none: no crest high enough before the end, the hoist never started"
            )
        }
        None => {}
    }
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
    if let Some(t) = s.water_entry_t_s {
        println!("  water entry                    {t:.3} s, fully submerged {}", opt(s.submerged_t_s, "s"));
    }
    if let Some(l) = s.seabed_landing {
        println!(
            "  SEABED                         reached at t = {:.3} s at {:.3} m/s downward: the run ends there",
            l.t_s, l.relative_speed_m_s
        );
    }
    if let (Some(e), Some(tip), Some(hook)) =
        (s.compensation_efficiency, s.compensation_tip_heave_std_m, s.compensation_residual_heave_std_m)
    {
        println!(
            "  heave compensation             efficiency {e:.3} (tip heave σ {tip:.3} m, hook residual heave σ {hook:.4} m)"
        );
    }
    println!("  load z at end                  {:.3} m", s.load_z_end_m);
    let (axial, radial, tilting, pin) = (
        shown("slew_bearing.Fz_N.max"),
        shown("slew_bearing.radial_force_max_N"),
        shown("slew_bearing.tilting_moment_max_N_m"),
        shown("foot_pin.force_max_N"),
    );
    println!(
        "  slew bearing                   axial max {:.1} {}, radial max {:.1} {}, tilting moment max {:.0} {}",
        axial.value(s.slew_bearing.Fz_N.max),
        axial.unit,
        radial.value(s.slew_bearing.radial_force_max_N),
        radial.unit,
        tilting.value(s.slew_bearing.tilting_moment_max_N_m),
        tilting.unit
    );
    println!("  boom foot pin                  force max {:.1} {}", pin.value(s.foot_pin.force_max_N), pin.unit);
    println!(
        "  solver                         {} steps ({} rejected), {} rhs evaluations, {} events, {:.3} s",
        s.steps, s.rejected_steps, s.rhs_evaluations, s.events, s.solver_wall_s
    );
    println!("  written to                     {}", dir.display());
}
