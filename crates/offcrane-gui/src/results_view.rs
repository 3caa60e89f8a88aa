//! The results tab: the runs list, the crane moving (its time is the
//! plots' cursor), the heave compensator's state and the load in water
//! (for the runs that have them), the summary table and the time series
//! plots.

use egui::Ui;

use crate::crane_view::CraneView;
use crate::plots::Plots;
use crate::runs::Runs;
use crate::tab::{Tab, TabContext};

/// Width of the results tab from which the summary table stands beside
/// the plots rather than above them, points.
pub const SIDE_BY_SIDE_WIDTH: f32 = 1000.0;

/// What the results tab remembers.
#[derive(Default)]
pub struct ResultsView {
    /// The plots' state.
    pub plots: Plots,
    /// The crane view's state (its time is the plots' cursor).
    pub crane: CraneView,
}

impl Tab for ResultsView {
    fn title(&self) -> &'static str {
        "Runs, crane and plots"
    }

    fn ui(&mut self, ui: &mut Ui, cx: &mut TabContext<'_>) {
        let runs = &mut *cx.runs;
        egui::ScrollArea::both().id_salt("results-scroll").show(ui, |ui| {
            ui.heading("Runs");
            runs.ui(ui);
            egui::CollapsingHeader::new("Crane")
                .default_open(true)
                .show(ui, |ui| self.crane.ui(ui, runs, &mut self.plots.cursor_t));
            crate::compensation_view::ui(ui, runs, &mut self.plots);
            let summary = |ui: &mut Ui, runs: &Runs| {
                egui::CollapsingHeader::new("Summary").default_open(true).show(ui, |ui| runs.summary_ui(ui));
            };
            // The summary table beside the plots when there is room, so
            // that its long list does not push them out of the window;
            // below them otherwise.
            if ui.available_width() >= SIDE_BY_SIDE_WIDTH {
                ui.horizontal_top(|ui| {
                    ui.vertical(|ui| summary(ui, runs));
                    ui.vertical(|ui| {
                        egui::CollapsingHeader::new("Time series")
                            .default_open(true)
                            .show(ui, |ui| self.plots.ui(ui, runs));
                    });
                });
            } else {
                egui::CollapsingHeader::new("Time series").default_open(true).show(ui, |ui| self.plots.ui(ui, runs));
                summary(ui, runs);
            }
        });
    }
}
