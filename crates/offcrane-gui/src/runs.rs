//! The runs kept for comparison: each with its name, settings, progress,
//! samples (thinned) and, once over, its summary and status.

use std::time::Instant;

use egui::{Color32, RichText, Ui};
use offcrane::description::IntegratorChoice;
use offcrane::model::Drawing;
use offcrane::results::summary_key;
use offcrane::{RunStatus, Sample, Scenario, Summary};

use crate::jobs::Waker;
use crate::runner::{Done, RunJob};

/// The colour of run number `id` (from 1), the same in every plot, the
/// crane view and the runs list.
pub fn run_colour(id: usize) -> Color32 {
    crate::colours::nth(id.saturating_sub(1))
}

/// A small square of `colour` (a run's swatch).
pub fn swatch(ui: &mut Ui, colour: Color32) -> egui::Response {
    let (rect, response) = ui.allocate_exact_size(egui::vec2(12.0, 12.0), egui::Sense::hover());
    ui.painter().rect_filled(rect, 2.0, colour);
    response
}

/// One run.
pub struct Run {
    /// Number in the session, from 1.
    pub id: usize,
    /// Case name and number.
    pub name: String,
    /// Shock absorber, structure, integrator.
    pub settings: String,
    /// The scenario run.
    pub scenario: Scenario,
    /// The samples so far (thinned for the plots).
    pub samples: Vec<Sample>,
    /// Drawings of the crane so far (thinned further, for the crane view),
    /// each at the time of one of `samples`.
    pub frames: Vec<Drawing>,
    /// Simulated time reached, s.
    pub t: f64,
    /// End time, s.
    pub t_end: f64,
    started: Instant,
    /// Wall time the run took, s (once over).
    pub wall_s: Option<f64>,
    /// The summary (once over, unless the run could not start).
    pub summary: Option<Summary>,
    /// How it ended (once over).
    pub status: Option<RunStatus>,
    /// The library's error of a failed run.
    pub error: Option<String>,
    /// Whether its curves are drawn.
    pub shown: bool,
    job: Option<RunJob>,
}

/// The settings of a scenario that the quick toggles change, in one line.
pub fn settings_text(s: &Scenario) -> String {
    let c = &s.case;
    let sa = if c.shock_absorber { "SA working" } else { "SA locked" };
    let d = &c.structure;
    let structure = if d.pedestal + d.a_frame + d.boom == 0 {
        "rigid".to_owned()
    } else {
        format!("flexible {}/{}/{}", d.pedestal, d.a_frame, d.boom)
    };
    let integrator = match c.run.integrator {
        IntegratorChoice::Rk4 { step } => format!("rk4 h={step} s"),
        IntegratorChoice::Adaptive { rtol, .. } => format!("adaptive rtol={rtol}"),
        IntegratorChoice::Stiff { rtol, .. } => format!("stiff rtol={rtol}"),
    };
    format!("{sa}, {structure}, {integrator}, t_end={} s", c.run.t_end)
}

impl Run {
    /// Whether it is still going.
    pub fn is_running(&self) -> bool {
        self.status.is_none()
    }

    /// Estimated wall time to the end, s (from the rate so far).
    pub fn eta_s(&self) -> Option<f64> {
        let elapsed = self.started.elapsed().as_secs_f64();
        (self.t > 0.0).then(|| elapsed / self.t * (self.t_end - self.t).max(0.0))
    }

    /// Asks the run to stop.
    pub fn cancel(&self) {
        if let Some(job) = &self.job {
            job.cancel();
        }
    }

    /// Takes the worker's reports, and how the run ended once it has.
    pub fn poll(&mut self) {
        let Some(job) = &mut self.job else { return };
        for p in job.reports() {
            self.t = p.t;
            self.t_end = p.t_end;
            self.samples.extend(p.samples);
            self.frames.extend(p.frames);
        }
        if let Some(done) = job.finished(Done::failed_to_start) {
            self.samples.extend(done.samples);
            self.frames.extend(done.frames);
            if let RunStatus::Cancelled { t_s } | RunStatus::Failed { t_s } = done.status {
                self.t = t_s;
            } else {
                self.t = self.t_end;
            }
            self.summary = done.summary;
            self.status = Some(done.status);
            self.error = done.error;
            self.wall_s = Some(self.started.elapsed().as_secs_f64());
            self.job = None;
        }
    }

    /// The status in words.
    pub fn status_text(&self) -> String {
        match (self.status, &self.error) {
            (None, _) => format!("running, t = {:.2} s", self.t),
            (Some(RunStatus::Completed), _) => "completed".into(),
            (Some(RunStatus::Cancelled { t_s }), _) => format!("cancelled at t = {t_s:.3} s"),
            (Some(RunStatus::Failed { t_s }), Some(e)) => format!("failed at t = {t_s:.6} s: {e}"),
            (Some(RunStatus::Failed { t_s }), None) => format!("failed at t = {t_s:.6} s"),
        }
    }
}

/// The runs of the session.
#[derive(Default)]
pub struct Runs {
    /// In the order started.
    pub list: Vec<Run>,
    /// The run whose summary table is shown (an id).
    pub selected: Option<usize>,
    /// Shows "–" for the solver's wall time in the summary table (the
    /// one number of a run that differs from one run to the next), for
    /// reproducible snapshot images.
    pub hide_wall_time: bool,
    next_id: usize,
}

impl Runs {
    /// Starts `scenario` on a worker thread; `waker` is woken when it
    /// reports (a run whose thread cannot start is a failed run).
    pub fn start(&mut self, scenario: Scenario, waker: &Waker) {
        self.next_id += 1;
        let id = self.next_id;
        let mut run = Run {
            id,
            name: format!("#{id} {}", scenario.case.name),
            settings: settings_text(&scenario),
            t: 0.0,
            t_end: scenario.case.run.t_end,
            samples: Vec::new(),
            frames: Vec::new(),
            started: Instant::now(),
            wall_s: None,
            summary: None,
            status: None,
            error: None,
            shown: true,
            job: None,
            scenario,
        };
        match crate::runner::start(run.scenario.clone(), waker) {
            Ok(job) => run.job = Some(job),
            Err(e) => {
                let done = Done::failed_to_start(e);
                (run.status, run.error, run.wall_s) = (Some(done.status), done.error, Some(0.0));
            }
        }
        self.list.push(run);
        self.selected = Some(id);
    }

    /// Adds a run that is over without a worker thread, e.g. one run
    /// elsewhere through the library (benchmarks, tests): `scenario` as
    /// run, and how it ended as the worker reports it ([`Done`]: the
    /// samples thinned to [`crate::runner::plot_interval`], the drawings to
    /// [`crate::runner::frame_interval`], the summary, status and error),
    /// with its wall time in s. It is shown in the plots and selected.
    /// Returns its id.
    pub fn push_finished(&mut self, scenario: Scenario, done: Done, wall_s: f64) -> usize {
        self.next_id += 1;
        let id = self.next_id;
        let t = match done.status {
            RunStatus::Cancelled { t_s } | RunStatus::Failed { t_s } => t_s,
            RunStatus::Completed => scenario.case.run.t_end,
        };
        self.list.push(Run {
            id,
            name: format!("#{id} {}", scenario.case.name),
            settings: settings_text(&scenario),
            t,
            t_end: scenario.case.run.t_end,
            samples: done.samples,
            frames: done.frames,
            started: Instant::now(),
            wall_s: Some(wall_s),
            summary: done.summary,
            status: Some(done.status),
            error: done.error,
            shown: true,
            job: None,
            scenario,
        });
        self.selected = Some(id);
        id
    }

    /// The run going on, if any.
    pub fn running(&self) -> Option<&Run> {
        self.list.iter().find(|r| r.is_running())
    }

    /// Takes every run's reports.
    pub fn poll(&mut self) {
        for r in &mut self.list {
            r.poll();
        }
    }

    /// Each run's label, in the list's order: its number and what differs
    /// between the runs (the parts of [`settings_text`] not common to all,
    /// and the case's name when the runs are of several cases), e.g.
    /// `#2 SA locked`; the number alone when nothing differs.
    pub fn labels(&self) -> Vec<String> {
        let parts: Vec<Vec<String>> = self
            .list
            .iter()
            .map(|r| {
                let mut p = vec![r.scenario.case.name.clone()];
                p.extend(r.settings.split(", ").map(str::to_owned));
                p
            })
            .collect();
        let common = |x: &String| parts.iter().all(|p| p.contains(x));
        self.list
            .iter()
            .zip(&parts)
            .map(|(r, p)| {
                let differs: Vec<&str> = p.iter().filter(|x| !common(x)).map(String::as_str).collect();
                if differs.is_empty() {
                    format!("#{}", r.id)
                } else {
                    format!("#{} {}", r.id, differs.join(", "))
                }
            })
            .collect()
    }

    /// The last run started.
    pub fn last(&self) -> Option<&Run> {
        self.list.last()
    }

    /// The list: show, name, settings, status and peaks of each run.
    pub fn ui(&mut self, ui: &mut Ui) {
        if self.list.is_empty() {
            ui.label("No runs yet: Run (in the toolbar) runs the case being edited.");
            return;
        }
        let mut remove = None;
        egui::ScrollArea::horizontal().id_salt("runs").show(ui, |ui| {
            egui::Grid::new("runs-grid").striped(true).num_columns(9).show(ui, |ui| {
                for h in ["show", "run", "settings", "status", "hoist max", "luffing max", "hook load max", "DAF", ""] {
                    ui.strong(h);
                }
                ui.end_row();
                for r in &mut self.list {
                    ui.horizontal(|ui| {
                        ui.checkbox(&mut r.shown, "").on_hover_text("draw this run in the plots");
                        swatch(ui, run_colour(r.id)).on_hover_text("the run's colour in every plot");
                    });
                    if ui
                        .selectable_label(self.selected == Some(r.id), &r.name)
                        .on_hover_text("show its summary")
                        .clicked()
                    {
                        self.selected = Some(r.id);
                    }
                    ui.label(&r.settings);
                    let status = r.status_text();
                    if r.error.is_some() {
                        ui.label(RichText::new(status).color(Color32::RED));
                    } else {
                        ui.label(status);
                    }
                    match &r.summary {
                        Some(s) if !r.is_running() => {
                            for (key, v) in [
                                ("hoist_tension_max_N", s.hoist_tension_max_N),
                                ("luffing_tension_max_N", s.luffing_tension_max_N),
                                ("hook_load_max_N", s.hook_load_max_N),
                            ] {
                                ui.label(summary_key(key).shown().format_with_unit(v));
                            }
                            ui.label(format!("{:.3}", s.dynamic_factor));
                        }
                        _ => {
                            for _ in 0..4 {
                                ui.label("–");
                            }
                        }
                    }
                    if !r.is_running() && ui.small_button("remove").clicked() {
                        remove = Some(r.id);
                    } else if r.is_running() {
                        ui.label("");
                    }
                    ui.end_row();
                }
            });
        });
        if let Some(id) = remove {
            self.list.retain(|r| r.id != id);
            if self.selected == Some(id) {
                self.selected = self.list.last().map(|r| r.id);
            }
        }
    }

    /// The summary table of the selected run: the numbers of its
    /// `summary.json`, key by key.
    pub fn summary_ui(&self, ui: &mut Ui) {
        let Some(run) = self.selected.and_then(|id| self.list.iter().find(|r| r.id == id)) else {
            return;
        };
        let Some(summary) = run.summary.as_ref().filter(|_| !run.is_running()) else {
            ui.label(format!("{}: no summary yet", run.name));
            return;
        };
        ui.label(format!("Summary of {} ({})", run.name, run.status_text()));
        // The selected run first, then the other finished runs drawn.
        let labels = self.labels();
        let mut compared: Vec<(&Run, &String)> = self
            .list
            .iter()
            .zip(&labels)
            .filter(|(r, _)| r.id == run.id || (r.shown && r.summary.is_some() && !r.is_running()))
            .collect();
        compared.sort_by_key(|(r, _)| r.id != run.id);
        let runs: Vec<&Run> = compared.iter().map(|(r, _)| *r).collect();
        let table = peaks_table(&runs);
        egui::Grid::new("peaks-grid").striped(true).num_columns(2 + 2 * runs.len()).show(ui, |ui| {
            ui.strong("peak");
            for (i, (r, label)) in compared.iter().enumerate() {
                ui.horizontal(|ui| {
                    swatch(ui, run_colour(r.id));
                    ui.strong(label.as_str());
                });
                ui.strong("at t");
                if i > 0 {
                    ui.strong(format!("vs #{}", run.id)).on_hover_text("the difference from the selected run, %");
                }
            }
            ui.end_row();
            for row in &table {
                ui.label(row.label).on_hover_text(row.key);
                for (i, cell) in row.cells.iter().enumerate() {
                    ui.label(&cell.value);
                    ui.label(cell.at.as_deref().unwrap_or(""));
                    if i > 0 {
                        ui.label(cell.vs_first.map_or(String::new(), |d| format!("{d:+.1} %")));
                    }
                }
                ui.end_row();
            }
        });
        let rows = summary_rows(summary);
        egui::CollapsingHeader::new(format!("All of summary.json ({} keys)", rows.len()))
            .id_salt("summary-all")
            .default_open(false)
            .show(ui, |ui| {
                egui::Grid::new("summary-grid").striped(true).num_columns(2).show(ui, |ui| {
                    for (k, v) in rows {
                        let v = if self.hide_wall_time && k == "solver_wall_s" { "–".to_owned() } else { v };
                        ui.label(k);
                        ui.label(v);
                        ui.end_row();
                    }
                });
            });
    }
}

/// The peaks the results table shows first, each with the summary key of
/// its time, if it has one, and its label.
pub const PEAK_ROWS: [(&str, Option<&str>, &str); 10] = [
    ("hook_load_max_N", None, "hook load"),
    ("dynamic_factor", None, "dynamic factor"),
    ("hoist_tension_max_N", Some("hoist_tension_max_t_s"), "hoist rope, one line"),
    ("luffing_tension_max_N", Some("luffing_tension_max_t_s"), "luffing rope, one line"),
    ("sa_stroke_max_m", Some("sa_stroke_max_t_s"), "shock absorber stroke"),
    ("sa_stroke_margin_m", None, "stroke margin to Δmax − Δsafe"),
    ("slew_bearing.tilting_moment_max_N_m", None, "slew bearing tilting moment"),
    ("slew_bearing.force_max_N", None, "slew bearing force"),
    ("foot_pin.force_max_N", None, "boom foot pin force"),
    ("lift_off_t_s", None, "lift-off"),
];

/// One row of the results table: a peak of each run compared.
#[derive(Debug, Clone, PartialEq)]
pub struct PeakRow {
    /// The summary key.
    pub key: &'static str,
    /// Its label.
    pub label: &'static str,
    /// Each run's cell, in the order given.
    pub cells: Vec<PeakCell>,
}

/// A run's peak as the results table shows it.
#[derive(Debug, Clone, PartialEq)]
pub struct PeakCell {
    /// The value in the unit the summary's key table shows it in
    /// (`256.2 kN`), "–" where the run has none.
    pub value: String,
    /// The summary's value, in its SI unit.
    pub si: Option<f64>,
    /// Its time, `3.105 s`, if the summary has one.
    pub at: Option<String>,
    /// Its difference from the first run's, %.
    pub vs_first: Option<f64>,
}

/// The results table of `runs` (the first the one the others are
/// compared with): [`PEAK_ROWS`] from their summaries, in the units of the
/// library's key table (`offcrane::results::summary_key`), 4 significant
/// figures.
pub fn peaks_table(runs: &[&Run]) -> Vec<PeakRow> {
    let values: Vec<std::collections::HashMap<String, String>> =
        runs.iter().map(|r| r.summary.as_ref().map(summary_rows).unwrap_or_default().into_iter().collect()).collect();
    let number = |m: &std::collections::HashMap<String, String>, k: &str| m.get(k).and_then(|v| v.parse::<f64>().ok());
    PEAK_ROWS
        .iter()
        .map(|&(key, time, label)| {
            let shown = summary_key(key).shown();
            let first = values.first().and_then(|m| number(m, key));
            let cells = values
                .iter()
                .map(|m| {
                    let si = number(m, key);
                    PeakCell {
                        value: si.map_or("–".to_owned(), |v| shown.format_significant_with_unit(v, 4)),
                        si,
                        at: time.and_then(|t| number(m, t)).map(|t| format!("{t:.3} s")),
                        vs_first: match (si, first) {
                            (Some(v), Some(f)) if f != 0.0 => Some((v - f) / f.abs() * 100.0),
                            _ => None,
                        },
                    }
                })
                .collect();
            PeakRow { key, label, cells }
        })
        .collect()
}

/// The key paths and values of a summary as `summary.json` writes them.
pub fn summary_rows(summary: &Summary) -> Vec<(String, String)> {
    fn flatten(prefix: &str, v: &serde_json::Value, out: &mut Vec<(String, String)>) {
        match v {
            serde_json::Value::Object(m) => {
                for (k, v) in m {
                    let p = if prefix.is_empty() { k.clone() } else { format!("{prefix}.{k}") };
                    flatten(&p, v, out);
                }
            }
            serde_json::Value::String(s) => out.push((prefix.to_owned(), s.clone())),
            other => out.push((prefix.to_owned(), other.to_string())),
        }
    }
    let mut out = Vec::new();
    if let Ok(text) = offcrane::results::summary_json(summary) {
        if let Ok(v) = serde_json::from_str::<serde_json::Value>(&text) {
            flatten("", &v, &mut out);
        }
    }
    out
}
