//! The results tab's sections of the heave compensator's state and of the
//! load in water, for the runs whose case has them: the summary's figures
//! (the compensation's efficiency and the standard deviations it comes
//! from, a deck-following lift's trigger; the water entry and submergence
//! times), and the time series of the boom tip's, the hook's and the
//! deck's heights with the compensator's payout and the hoist's travel,
//! and of the load's immersion and the water's force on it, on the time
//! axis and with the cursor of the other plots.

use egui::Ui;
use offcrane::description::CompensationMode;

use crate::plots::{Plots, COMPENSATION_PLOTS, WATER_PLOTS};
use crate::runs::{run_colour, swatch, Run, Runs};

/// The header of the heave compensator's section.
pub const COMPENSATION_HEADER: &str = "Heave compensation";

/// The header of the load-in-water section.
pub const WATER_HEADER: &str = "Load in water";

/// Whether the run's case has an active heave compensator.
pub fn compensated(run: &Run) -> bool {
    run.scenario.case.heave_compensation.is_some()
}

/// Whether the run's load has a body in water (`[load.hydro]`).
pub fn in_water(run: &Run) -> bool {
    run.scenario.case.load.hydro.is_some()
}

/// A time of the summary in words, or `absent` when it has none.
fn at(t: Option<f64>, absent: &str) -> String {
    t.map_or(absent.to_owned(), |t| format!("{t:.3} s"))
}

/// The compensator's figures of a run in one line: its mode and, once
/// the run is over, the summary's efficiency with the tip's and the
/// hook's residual heave (standard deviations, m; a boom-tip compensator
/// only: the library judges a deck-following one by its lift) and a
/// deck-following lift's trigger time (s).
pub fn compensation_text(run: &Run) -> Option<String> {
    let c = run.scenario.case.heave_compensation.as_ref()?;
    let mode = match c.mode {
        CompensationMode::BoomTip => "boom tip".to_owned(),
        CompensationMode::DeckFollowing { .. } => "deck following".to_owned(),
    };
    let head = format!("{}: {mode} compensation from t = {} s, sensor delay {} s", run.name, c.start, c.delay);
    let Some(s) = run.summary.as_ref().filter(|_| !run.is_running()) else {
        return Some(format!("{head}; its figures when the run ends"));
    };
    let mut parts = vec![head];
    match (&c.mode, s.compensation_efficiency) {
        (_, Some(e)) => parts.push(format!("efficiency {:.1} % (1 − residual σ / tip σ)", 100.0 * e)),
        // The library judges a deck-following compensator by its lift.
        (CompensationMode::DeckFollowing { .. }, None) => {}
        (CompensationMode::BoomTip, None) => parts.push("efficiency – (no time compensated off the deck)".to_owned()),
    }
    if let (Some(tip), Some(res)) = (s.compensation_tip_heave_std_m, s.compensation_residual_heave_std_m) {
        parts.push(format!("boom tip heave σ {tip:.3} m, hook residual heave σ {res:.3} m"));
    }
    if matches!(c.mode, CompensationMode::DeckFollowing { .. }) {
        parts.push(format!("lift triggered at {}", at(s.lift_trigger_t_s, "– (no crest high enough)")));
    }
    Some(parts.join("; "))
}

/// The load-in-water figures of a run in one line: its body and, once the
/// run is over, the summary's water entry and submergence times.
pub fn water_text(run: &Run) -> Option<String> {
    let h = run.scenario.case.load.hydro.as_ref()?;
    let head = format!(
        "{}: load body {}, still water at z = {} m",
        run.name,
        crate::water::shape_words(&h.shape),
        h.water_level
    );
    let Some(s) = run.summary.as_ref().filter(|_| !run.is_running()) else {
        return Some(format!("{head}; its times when the run ends"));
    };
    Some(format!(
        "{head}; water entry at {}, submerged at {}",
        at(s.water_entry_t_s, "– (did not enter)"),
        at(s.submerged_t_s, "– (not submerged)")
    ))
}

/// The two sections, each only when some run has what it shows.
pub fn ui(ui: &mut Ui, runs: &Runs, plots: &mut Plots) {
    for (header, has, text, specs) in [
        (
            COMPENSATION_HEADER,
            compensated as fn(&Run) -> bool,
            compensation_text as fn(&Run) -> Option<String>,
            COMPENSATION_PLOTS,
        ),
        (WATER_HEADER, in_water, water_text, WATER_PLOTS),
    ] {
        if !runs.list.iter().any(has) {
            continue;
        }
        egui::CollapsingHeader::new(header).default_open(true).show(ui, |ui| {
            for run in runs.list.iter().filter(|r| has(r)) {
                if let Some(line) = text(run) {
                    ui.horizontal_wrapped(|ui| {
                        swatch(ui, run_colour(run.id));
                        ui.label(line);
                    });
                }
            }
            plots.some_ui(ui, runs, specs, has);
        });
    }
}
