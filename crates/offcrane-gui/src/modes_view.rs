//! The natural modes of the edited scenario (what `offcrane modes`
//! computes, through the library's `ModalAnalysis`): the table of
//! frequencies and damping ratios, and the chosen mode's shape animated
//! in the crane's side elevation and plan.

use std::time::Instant;

use egui::Ui;
use egui_plot::Plot;
use offcrane::model::Drawing;
use offcrane::modes::ModalAnalysis;
use offcrane::Scenario;

use crate::crane_view::{draw, key, Projection};
use crate::plots::ShowSteady;
use crate::tab::{Tab, TabContext};

/// How often an animated mode shape swings, Hz (whatever its frequency).
pub const ANIMATION_HZ: f64 = 0.5;

/// The largest displacement of the drawn mode shape, as a fraction of the
/// crane's size.
pub const SHAPE_FRACTION: f64 = 0.08;

/// The modes of one scenario and the mode shown.
struct Computed {
    scenario: Scenario,
    analysis: ModalAnalysis,
    /// Amplitude of each mode's drawing (see [`SHAPE_FRACTION`]), filled
    /// as the modes are shown.
    amplitudes: Vec<Option<f64>>,
}

/// What the modes view remembers.
pub struct ModesView {
    computed: Option<Computed>,
    /// The last failure of the analysis, as the library says it.
    pub error: Option<String>,
    /// The mode shown (from 0).
    pub selected: usize,
    /// Whether the shape swings.
    pub playing: bool,
    started: Instant,
}

impl Default for ModesView {
    fn default() -> Self {
        ModesView { computed: None, error: None, selected: 0, playing: true, started: Instant::now() }
    }
}

impl Tab for ModesView {
    fn title(&self) -> &'static str {
        "Modes"
    }

    fn ui(&mut self, ui: &mut Ui, cx: &mut TabContext<'_>) {
        let scenario = cx.editor().and_then(|e| e.scenario());
        ModesView::ui(self, ui, scenario);
    }
}

impl ModesView {
    /// Computes the modes of `scenario` with the hook where the load just
    /// lifts off (as `offcrane modes` does by default).
    pub fn compute(&mut self, scenario: &Scenario) {
        match ModalAnalysis::at_equilibrium(scenario, None) {
            Ok(analysis) => {
                let n = analysis.modes.len();
                self.computed = Some(Computed { scenario: scenario.clone(), analysis, amplitudes: vec![None; n] });
                self.error = None;
                self.selected = 0;
            }
            Err(e) => {
                self.computed = None;
                self.error = Some(e.to_string());
            }
        }
    }

    /// The frequencies (Hz) and damping ratios computed, by ascending frequency.
    pub fn table(&self) -> Vec<(f64, f64)> {
        self.computed
            .as_ref()
            .map(|c| c.analysis.modes.iter().map(|m| (m.frequency_hz, m.damping_ratio)).collect())
            .unwrap_or_default()
    }

    /// The drawing of mode `mode` displaced by `phase` (−1 … 1) of its
    /// drawn amplitude.
    pub fn drawing(&mut self, mode: usize, phase: f64) -> Option<Drawing> {
        let c = self.computed.as_mut()?;
        if mode >= c.analysis.modes.len() {
            return None;
        }
        let a = match c.amplitudes[mode] {
            Some(a) => a,
            None => {
                let a = c.analysis.amplitude_for(mode, SHAPE_FRACTION);
                c.amplitudes[mode] = Some(a);
                a
            }
        };
        let y = c.analysis.displaced(mode, a * phase);
        Some(c.analysis.model.drawing(0.0, &y))
    }

    /// The view. Opened on a case with no modes computed yet, it computes
    /// them at once (a few hundredths of a second for the rigid crane);
    /// "Compute modes" computes them again after an edit.
    pub fn ui(&mut self, ui: &mut Ui, scenario: Option<&Scenario>) {
        if let (None, None, Some(s)) = (&self.computed, &self.error, scenario) {
            self.compute(s);
        }
        ui.horizontal_wrapped(|ui| {
            let r = ui.add_enabled(scenario.is_some(), egui::Button::new("Compute modes"));
            let r = r.on_hover_text(
                "linearise about the static equilibrium with the load hanging where it just lifts off, \
                 base and vessel at rest (as offcrane modes)",
            );
            if r.clicked() {
                if let Some(s) = scenario {
                    self.compute(s);
                }
            }
            if let (Some(c), Some(s)) = (&self.computed, scenario) {
                if c.scenario != *s {
                    ui.label("the scenario has changed since: compute again");
                }
            }
            if scenario.is_none() {
                ui.label("open a scenario without errors first");
            }
        });
        if let Some(e) = &self.error {
            ui.colored_label(egui::Color32::RED, e);
        }
        let Some(c) = &self.computed else { return };
        let nd = c.scenario.case.structure;
        ui.label(format!(
            "{}: load {:.0} kg hanging {:.2} m below the boom tip, shock absorber {}, elements {}/{}/{} \
             ({} coordinates)",
            c.scenario.case.name,
            c.scenario.case.load.mass,
            c.analysis.below_tip,
            if c.scenario.case.shock_absorber { "working" } else { "locked" },
            nd.pedestal,
            nd.a_frame,
            nd.boom,
            c.analysis.coordinates.len()
        ));
        let rows = self.table();
        key(ui);
        ui.horizontal_top(|ui| {
            ui.vertical(|ui| {
                egui::ScrollArea::vertical().id_salt("modes-table").max_height(380.0).show(ui, |ui| {
                    egui::Grid::new("modes-grid").striped(true).num_columns(3).show(ui, |ui| {
                        ui.strong("mode");
                        ui.strong("frequency (Hz)");
                        ui.strong("damping ratio");
                        ui.end_row();
                        for (i, (f, z)) in rows.iter().enumerate() {
                            if ui.selectable_label(self.selected == i, format!("{}", i + 1)).clicked() {
                                self.selected = i;
                            }
                            ui.label(format!("{f:.4}"));
                            ui.label(format!("{z:.4}"));
                            ui.end_row();
                        }
                    });
                });
                ui.checkbox(&mut self.playing, format!("animate (at {ANIMATION_HZ} Hz)"));
            });
            let phase = if self.playing {
                ui.ctx().request_repaint();
                (std::f64::consts::TAU * ANIMATION_HZ * self.started.elapsed().as_secs_f64()).sin()
            } else {
                1.0
            };
            let selected = self.selected;
            let (Some(d), Some(plus), Some(minus)) =
                (self.drawing(selected, phase), self.drawing(selected, 1.0), self.drawing(selected, -1.0))
            else {
                return;
            };
            let width = ((ui.available_width() - 12.0) / 2.0).max(150.0);
            for proj in [Projection::Side, Projection::Plan] {
                ui.vertical(|ui| {
                    ui.strong(format!(
                        "mode {}: {}",
                        selected + 1,
                        match proj {
                            Projection::Side => "side elevation",
                            Projection::Plan => "plan",
                        }
                    ));
                    let mut plot = Plot::new(("mode-view", selected, proj == Projection::Side))
                        .width(width)
                        .height(380.0)
                        .data_aspect(1.0)
                        .x_axis_label("x (m)")
                        .y_axis_label(if proj == Projection::Side { "z (m)" } else { "y (m)" });
                    let (i, j) = if proj == Projection::Side { (0, 2) } else { (0, 1) };
                    for p in plus.points().chain(minus.points()) {
                        plot = plot
                            .include_x(p[i] - 2.0)
                            .include_x(p[i] + 2.0)
                            .include_y(p[j] - 2.0)
                            .include_y(p[j] + 2.0);
                    }
                    let ink = ui.visuals().strong_text_color();
                    plot.show_steady(ui, |p| {
                        draw(p, &d, 1.0, proj, ink);
                    });
                });
            }
        });
    }
}
