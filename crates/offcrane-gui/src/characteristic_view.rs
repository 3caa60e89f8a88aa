//! The shock absorber characteristic (the paper's Fig. 6b) of the crane
//! being edited, with the working range of the selected run marked: the
//! force–stroke law of (3.27)–(3.31) from the library, its three straight
//! pieces, Δ₁, Δ₂, the safety stroke and the stop, and the run's
//! (stroke, element force) points over it.

use egui::{Color32, Ui};
use egui_plot::{Legend, Line, Plot, PlotPoints, Points, VLine};
use offcrane::description::ShockAbsorber;
use offcrane::results::Shown;

use crate::plots::ShowSteady;
use crate::runs::Runs;
use crate::tab::{Tab, TabContext};

/// The shock absorber tab (it remembers nothing: it draws the edited
/// crane's characteristic and the selected run's points).
#[derive(Default)]
pub struct ShockAbsorberView;

impl Tab for ShockAbsorberView {
    fn title(&self) -> &'static str {
        "Shock absorber"
    }

    fn ui(&mut self, ui: &mut Ui, cx: &mut TabContext<'_>) {
        let sa = cx.editor().and_then(|e| e.scenario()).map(|s| &s.crane.shock_absorber);
        self::ui(ui, sa, cx.runs);
    }
}

/// How the view shows a force: as the time series shows the sheave's
/// element force (`sa_force_N` of `offcrane::COLUMNS`, in kN).
pub fn force_shown() -> Shown {
    crate::plots::column("sa_force_N").map_or(Shown::for_unit("N"), |c| c.quantity().shown())
}

/// Points of the characteristic force ([`force_shown`], kN) against
/// stroke (m) from 0 to the maximum stroke Δmax, through the library's
/// force law.
pub fn curve(sa: &ShockAbsorber, n: usize) -> Vec<[f64; 2]> {
    let (c, f) = (&sa.characteristic, force_shown());
    (0..=n)
        .map(|i| {
            let u = sa.max_stroke * i as f64 / n as f64;
            [u, f.value(c.force(u))]
        })
        .collect()
}

/// The three straight pieces the characteristic rounds (kN against m):
/// k·u up to Δ₁, S₁ + soft slope·(u − Δ₁) up to Δ₂, S₂ + k·(u − Δ₂).
pub fn pieces(sa: &ShockAbsorber) -> Vec<[f64; 2]> {
    let (c, f) = (&sa.characteristic, force_shown());
    let end = sa.max_stroke.max(c.delta2());
    vec![
        [0.0, 0.0],
        [c.delta1(), f.value(c.s1())],
        [c.delta2(), f.value(c.s2())],
        [end, f.value(c.s2() + c.stiff_slope() * (end - c.delta2()))],
    ]
}

/// The working range of a run: its smallest and largest stroke, m.
pub fn working_range(strokes: impl Iterator<Item = f64>) -> Option<(f64, f64)> {
    strokes.fold(None, |acc, u| match acc {
        None => Some((u, u)),
        Some((lo, hi)) => Some((lo.min(u), hi.max(u))),
    })
}

/// The view: the characteristic of `sa` (the edited crane's, if it is
/// valid) with the selected run's points.
pub fn ui(ui: &mut Ui, sa: Option<&ShockAbsorber>, runs: &Runs) {
    let Some(sa) = sa else {
        ui.label("Open a scenario (without errors) to see its shock absorber characteristic.");
        return;
    };
    let c = &sa.characteristic;
    ui.label(format!(
        "S₁ = {:.1} kN, S₂ = {:.1} kN, Δ₁ = {} m, Δ₂ = {} m, a = {}, Δmax = {} m, Δsafe = {} m, damping {} N·s/m",
        c.s1() / 1e3,
        c.s2() / 1e3,
        c.delta1(),
        c.delta2(),
        c.a(),
        sa.max_stroke,
        sa.safe_stroke,
        sa.damping
    ));
    // The selected run if its shock absorber worked, else the latest run
    // whose did (said so), so that the tab does not need a selection made
    // elsewhere.
    let usable = |r: &&crate::runs::Run| r.scenario.case.shock_absorber && !r.samples.is_empty();
    let selected = runs.selected.and_then(|id| runs.list.iter().find(|r| r.id == id)).filter(usable);
    let run = selected.or_else(|| runs.list.iter().rev().find(usable));
    if run.is_some() && selected.is_none() {
        ui.label("The latest run with the shock absorber working (select another in the runs list to show it).");
    }
    let range = run.and_then(|r| working_range(r.samples.iter().map(|s| s.sa_stroke)));
    match (run, range) {
        (Some(r), Some((lo, hi))) => {
            let margin = sa.max_stroke - sa.safe_stroke - hi;
            ui.label(format!(
                "{}: working range {lo:.4} … {hi:.4} m of stroke, margin to Δmax − Δsafe {margin:.4} m{}",
                r.name,
                if r.scenario.crane.shock_absorber != *sa {
                    " (the run's shock absorber differs from the one edited)"
                } else {
                    ""
                }
            ));
        }
        _ => {
            ui.label("No run with the shock absorber working yet: press Run to mark its working range here.");
        }
    }
    Plot::new("sa-characteristic")
        .height(420.0)
        .x_axis_label("stroke u (m)")
        .y_axis_label(format!("force ({})", force_shown().unit))
        .legend(Legend::default())
        .show_steady(ui, |p| {
            p.line(Line::new("characteristic (3.27)–(3.31)", PlotPoints::from(curve(sa, 600))).width(2.5));
            p.line(
                Line::new("three straight pieces", PlotPoints::from(pieces(sa)))
                    .color(Color32::GRAY)
                    .style(egui_plot::LineStyle::dashed_dense()),
            );
            p.vline(VLine::new("Δ₁", c.delta1()).color(Color32::from_rgb(120, 120, 120)));
            p.vline(VLine::new("Δ₂", c.delta2()).color(Color32::from_rgb(120, 120, 120)));
            p.vline(VLine::new("Δmax − Δsafe", sa.max_stroke - sa.safe_stroke).color(Color32::from_rgb(230, 120, 0)));
            p.vline(VLine::new("Δmax (stop)", sa.max_stroke).color(Color32::RED));
            if let (Some(r), Some((lo, hi))) = (run, range) {
                let f = force_shown();
                let pts: Vec<[f64; 2]> = r.samples.iter().map(|s| [s.sa_stroke, f.value(s.sa_force)]).collect();
                let step = (pts.len() / 4000).max(1);
                let pts: Vec<[f64; 2]> = pts.into_iter().step_by(step).collect();
                p.points(
                    Points::new(format!("{} (stroke, element force)", r.name), pts)
                        .radius(1.5)
                        .color(crate::runs::run_colour(r.id)),
                );
                p.vline(VLine::new(format!("{} working range", r.name), lo).color(Color32::from_rgb(0, 150, 0)));
                p.vline(VLine::new(format!("{} working range", r.name), hi).color(Color32::from_rgb(0, 150, 0)));
            }
        });
}

#[cfg(test)]
mod tests {
    use super::*;

    fn reference() -> ShockAbsorber {
        let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../examples/reference-crane.toml");
        offcrane::scenario::load_crane(std::path::Path::new(path)).unwrap().shock_absorber
    }

    /// The curve is the library's force law at its strokes from 0 to
    /// Δmax, rising (a spring's characteristic), beyond S₂ at the stop; the
    /// pieces pass S₁ at Δ₁ and S₂ at Δ₂.
    #[test]
    fn the_curve_is_the_library_law_and_rounds_the_pieces() {
        let sa = reference();
        let c = &sa.characteristic;
        let pts = curve(&sa, 100);
        assert_eq!(pts.len(), 101);
        assert_eq!(pts[100][0], sa.max_stroke);
        for p in &pts {
            assert_eq!(p[1], c.force(p[0]) / 1e3);
        }
        assert!(pts.windows(2).all(|w| w[1][1] > w[0][1]), "rising");
        assert!(pts[100][1] > c.s2() / 1e3);
        let p = pieces(&sa);
        assert_eq!(p[1], [c.delta1(), c.s1() / 1e3]);
        assert_eq!(p[2], [c.delta2(), c.s2() / 1e3]);
        assert_eq!(working_range([0.2, -0.01, 0.4, 0.3].into_iter()), Some((-0.01, 0.4)));
        assert_eq!(working_range(std::iter::empty()), None);
    }
}
