//! The sea tab's preview of the water at the load, for a case with
//! `[load.hydro]`: over the run's duration, the surface elevation above
//! still water, and the vertical velocity and acceleration of the water
//! particles at the still water level under the load's start position
//! (the hook at the run's initial equilibrium), from the same wave
//! components the run's load meets ([`crate::water::Water`]).

use super::*;
use crate::colours::nth;
use crate::plots::ShowSteady;
use crate::water::Water;
use egui_plot::HLine;
use offcrane::simulate::Simulation;

/// The header of the water kinematics' section.
pub const WATER_HEADER: &str = "Water kinematics at the load";

/// One instant of the water at the preview's point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WaterRow {
    /// Time, s.
    pub t: f64,
    /// Surface elevation above still water η, m.
    pub elevation: f64,
    /// Vertical particle velocity w, m/s.
    pub velocity: f64,
    /// Vertical particle acceleration ∂w/∂t, m/s².
    pub acceleration: f64,
}

/// The water at the load over the run.
#[derive(Debug, Clone, PartialEq)]
pub struct WaterPreview {
    /// The point, m ({0}): the hook's (x, y) at t = 0, the still water level.
    pub point: [f64; 3],
    /// The components' significant wave height 4σ, m (0: still water).
    pub hs: f64,
    /// Every [`preview_interval`] s over the run.
    pub rows: Vec<WaterRow>,
}

impl WaterPreview {
    /// The preview of `scenario` over `t_end` s every `dt` s: `None`
    /// without `[load.hydro]`; the library's error if the run's initial
    /// equilibrium (which places the load) cannot be found.
    pub fn of(scenario: &Scenario, t_end: f64, dt: f64) -> Result<Option<WaterPreview>, String> {
        let Some(water) = Water::of(scenario) else { return Ok(None) };
        let hook = Simulation::new(scenario).map_err(|e| e.to_string())?.drawing().hook;
        let point = [hook[0], hook[1], water.level()];
        let n = (t_end / dt).round().max(1.0) as usize;
        let rows = (0..=n)
            .map(|k| {
                let t = (k as f64 * dt).min(t_end);
                let at = water.kinematics.at_height(t, point[0], point[1], |_| Some(point[2]));
                WaterRow {
                    t,
                    elevation: at.surface - water.level(),
                    velocity: at.velocity.z,
                    acceleration: at.acceleration.z,
                }
            })
            .collect();
        Ok(Some(WaterPreview { point, hs: water.hs, rows }))
    }

    /// The largest |value| of a column over the rows.
    pub fn max_abs(&self, f: impl Fn(&WaterRow) -> f64) -> f64 {
        self.rows.iter().map(|r| f(r).abs()).fold(0.0, f64::max)
    }
}

/// The preview's plots: elevation (with the splash zone's edges, ± Hs/2),
/// vertical velocity and acceleration, on one linked time axis.
pub(super) fn water_plots(ui: &mut Ui, p: &WaterPreview) {
    ui.label(format!(
        "At (x, y) = ({:.2}, {:.2}) m, the load's horizontal position at t = 0 (its initial equilibrium), at the \
         still water level z = {:.2} m; linear (Airy) waves, Wheeler-stretched: under a trough the water's motion \
         at the surface. Largest |η| {:.2} m, |w| {:.2} m/s, |dw/dt| {:.2} m/s² over the run.",
        p.point[0],
        p.point[1],
        p.point[2],
        p.max_abs(|r| r.elevation),
        p.max_abs(|r| r.velocity),
        p.max_abs(|r| r.acceleration),
    ));
    let link = Id::unique("sea-water-time");
    let series = |f: fn(&WaterRow) -> f64| PlotPoints::from(p.rows.iter().map(|r| [r.t, f(r)]).collect::<Vec<_>>());
    let plot = |name: &'static str, y: &'static str| {
        Plot::new(name)
            .height(PLOT_HEIGHT * 2.0 / 3.0)
            .x_axis_label("t (s)")
            .y_axis_label(y)
            .link_axis(link, [true, false])
            .link_cursor(link, [true, false])
            .legend(Legend::default())
    };
    ui.columns(3, |cols| {
        plot("sea-water-elevation", "η (m)").show_steady(&mut cols[0], |plot| {
            plot.line(Line::new("surface elevation η above still water", series(|r| r.elevation)).color(nth(0)));
            if p.hs > 0.0 {
                let half = 0.5 * p.hs;
                for (name, z) in [("splash zone ± Hs/2", half), ("splash zone ± Hs/2", -half)] {
                    plot.hline(HLine::new(name, z).color(nth(4)).style(LineStyle::Dashed { length: 6.0 }));
                }
            }
        });
        plot("sea-water-velocity", "w (m/s)").show_steady(&mut cols[1], |plot| {
            plot.line(Line::new("vertical particle velocity w", series(|r| r.velocity)).color(nth(1)));
        });
        plot("sea-water-acceleration", "dw/dt (m/s²)").show_steady(&mut cols[2], |plot| {
            plot.line(Line::new("vertical particle acceleration dw/dt", series(|r| r.acceleration)).color(nth(2)));
        });
    });
}
