//! The sea state tab: the `[sea]` and `[vessel.raos]` keys of the case
//! being edited in forms (validated by the library like every edit), the
//! preview of the sea state before the run (`LoadCase::sea_preview`: the
//! spectrum with its components, the wave elevation and the deck motion),
//! the design standards' figures at the sea state's Hs from the case alone
//! (`standards::report`, on a worker thread whenever the case changes),
//! and N lift attempts over realisations of it on a worker thread
//! (`lifts::attempts`) with their statistics (`lifts::LiftStatistics`),
//! whose dynamic factor is set beside the standards' figures. A checkbox
//! stands the crane on a floating installation (`[base.raos]`).

use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

use egui::{Color32, Id, RichText, Ui};
use egui_plot::{Legend, Line, LineStyle, Plot, PlotPoints, Points};
use offcrane::description::LoadCase;
use offcrane::excitation::{self, SeaPreview};
use offcrane::studies::lifts::{self, LiftStatistics, Outcome, PERCENTILES};
use offcrane::studies::standards::{self, StandardsReport};
use offcrane::studies::statistics::Gumbel;
use offcrane::studies::sweep::table::shown;
use offcrane::Scenario;
use toml::{Table, Value};

use crate::docs::KeyDocs;
use crate::forms::{Edit, Editor};
use crate::jobs::{Job, Waker, Worker};
use crate::tab::{Tab, TabContext};

mod form;
mod jobs;
mod presets;
#[cfg(test)]
mod tests;
mod water;
mod widgets;

use form::*;
pub use jobs::*;
pub use presets::*;
pub use water::*;
pub use widgets::*;

/// The number of realisations offered.
pub const DEFAULT_REALISATIONS: usize = 20;

/// The preview's output interval, s (longer for long runs, see
/// [`MAX_PREVIEW_ROWS`]).
pub const PREVIEW_INTERVAL: f64 = 0.05;

/// Most rows of a preview.
pub const MAX_PREVIEW_ROWS: f64 = 2000.0;

/// The header of the standards' section.
pub const STANDARDS_HEADER: &str = "The standards at the sea state's Hs";

/// The folded header of the standards' notes (how each figure was
/// computed, which of formula and lower bound governs).
pub const NOTES_HEADER: &str = "How each standard's figures were computed";

/// The note above the standards' figures of a crane on a floating base.
pub const FLOATING_STANDARDS: &str = "the crane base floats ([base.raos]): its boom tip velocity V_C is 2σ of the \
     tip's vertical velocity from the base's RAOs in this sea, for all three standards (offcrane's reading, \
     docs/standards.md)";

/// The least width, points, at which the [sea] form and the RAO tables'
/// stand side by side (below it, one above the other).
const SIDE_BY_SIDE_WIDTH: f32 = 880.0;

/// The colour of warnings.
const ORANGE: Color32 = Color32::from_rgb(180, 120, 0);

/// The label of the checkbox that adds and removes `[base.raos]`.
pub const FLOATING_BASE: &str = "Crane stands on a floating installation";

/// The preview interval for a run of `t_end` s.
pub fn preview_interval(t_end: f64) -> f64 {
    PREVIEW_INTERVAL.max(t_end / MAX_PREVIEW_ROWS)
}

/// A computed preview and what it was computed for.
struct PreviewCache {
    case: LoadCase,
    gravity: f64,
    result: Result<Option<SeaPreview>, String>,
    took: Duration,
}

/// A computed water preview and the scenario it was computed for.
struct WaterCache {
    scenario: Scenario,
    result: Result<Option<WaterPreview>, String>,
    took: Duration,
}

/// What the sea tab remembers.
pub struct SeaView {
    preview: Option<PreviewCache>,
    water: Option<WaterCache>,
    /// The text of the field N.
    pub n_text: String,
    /// The text of the optional capacity field, kN.
    pub capacity_text: String,
    /// The realisations running.
    pub job: Option<RealisationsJob>,
    /// The last realisations' results.
    pub result: Option<Realisations>,
    statistics: Option<(Option<f64>, LiftStatistics)>,
    standards: Option<CaseStandards>,
    standards_job: Option<StandardsJob>,
}

impl Default for SeaView {
    fn default() -> Self {
        SeaView {
            preview: None,
            water: None,
            n_text: DEFAULT_REALISATIONS.to_string(),
            capacity_text: String::new(),
            job: None,
            result: None,
            statistics: None,
            standards: None,
            standards_job: None,
        }
    }
}

impl Tab for SeaView {
    fn title(&self) -> &'static str {
        "Sea state"
    }

    fn poll(&mut self) {
        SeaView::poll(self);
    }

    fn busy(&self) -> bool {
        self.running() || self.standards_pending()
    }

    fn ui(&mut self, ui: &mut Ui, cx: &mut TabContext<'_>) {
        SeaView::ui(self, ui, cx.editor.as_deref_mut(), cx.docs, cx.waker);
    }
}

impl SeaView {
    /// Takes the realisations' results if they have arrived.
    pub fn poll(&mut self) {
        let Some(job) = &mut self.job else { return };
        if let Some(r) = job.finished() {
            self.result = Some(r);
            self.statistics = None;
            self.job = None;
        }
    }

    /// Whether realisations are running.
    pub fn running(&self) -> bool {
        self.job.is_some()
    }

    /// The number N in its field, if it is a whole number >= 1.
    pub fn n(&self) -> Option<usize> {
        self.n_text.trim().parse().ok().filter(|&n| n >= 1)
    }

    /// The capacity in its field, N (`None` if empty; `Err` if not a
    /// positive number).
    pub fn capacity(&self) -> Result<Option<f64>, String> {
        let t = self.capacity_text.trim();
        if t.is_empty() {
            return Ok(None);
        }
        match t.parse::<f64>() {
            Ok(c) if c > 0.0 && c.is_finite() => Ok(Some(c * 1e3)),
            _ => Err(format!("capacity: not a positive number of kN: {t:?}")),
        }
    }

    /// The statistics of the last realisations, at the capacity of its
    /// field (computed again when it changes).
    pub fn statistics(&mut self) -> Option<&LiftStatistics> {
        let r = self.result.as_ref()?;
        let capacity = self.capacity().ok().flatten();
        if self.statistics.as_ref().is_none_or(|(c, _)| *c != capacity) {
            self.statistics = Some((capacity, r.statistics(capacity)));
        }
        self.statistics.as_ref().map(|(_, s)| s)
    }

    /// The preview of `scenario`'s sea state over its run, computed again
    /// when the case changes; the library's error if it cannot be.
    pub fn preview_of(&mut self, scenario: &Scenario) -> &Result<Option<SeaPreview>, String> {
        let gravity = scenario.crane.gravity;
        let stale = self.preview.as_ref().is_none_or(|p| p.case != scenario.case || p.gravity != gravity);
        if stale {
            let started = Instant::now();
            let t_end = scenario.case.run.t_end;
            let result = scenario.case.sea_preview(gravity, t_end, preview_interval(t_end)).map_err(|e| e.to_string());
            self.preview = Some(PreviewCache { case: scenario.case.clone(), gravity, result, took: started.elapsed() });
        }
        &self.preview.as_ref().expect("just computed").result
    }

    /// The preview of the water at `scenario`'s load over its run
    /// ([`WaterPreview::of`]), computed again when the scenario changes;
    /// `Ok(None)` without `[load.hydro]`.
    pub fn water_of(&mut self, scenario: &Scenario) -> &Result<Option<WaterPreview>, String> {
        if self.water.as_ref().is_none_or(|w| w.scenario != *scenario) {
            let started = Instant::now();
            let t_end = scenario.case.run.t_end;
            let result = WaterPreview::of(scenario, t_end, preview_interval(t_end));
            self.water = Some(WaterCache { scenario: scenario.clone(), result, took: started.elapsed() });
        }
        &self.water.as_ref().expect("just computed").result
    }

    /// The last water preview computed, if it succeeded and the load has a
    /// body in water.
    pub fn water_preview(&self) -> Option<&WaterPreview> {
        self.water.as_ref().and_then(|w| w.result.as_ref().ok()).and_then(Option::as_ref)
    }

    /// The standards' figures of `scenario` at its sea state's Hs, computed
    /// on a worker thread whenever the case changes (`waker` is woken when
    /// they are ready, so that the window draws them); `None` while they
    /// are being computed ([`SeaView::standards`] is then the last case's).
    /// One computation runs at a time: edits made meanwhile are computed
    /// after it, the last one only.
    pub fn standards_of(&mut self, scenario: &Scenario, waker: &Waker) -> Option<&CaseStandards> {
        if let Some(job) = &mut self.standards_job {
            if let Some(done) = job.finished() {
                self.standards = Some(done);
                self.standards_job = None;
            }
        }
        let current = self.standards.as_ref().is_some_and(|s| s.scenario == *scenario);
        if !current && self.standards_job.is_none() {
            match StandardsJob::start(scenario.clone(), waker) {
                Ok(job) => self.standards_job = Some(job),
                Err(e) => {
                    self.standards =
                        Some(CaseStandards { scenario: scenario.clone(), report: Err(e), took: Duration::ZERO })
                }
            }
        }
        self.standards.as_ref().filter(|s| s.scenario == *scenario)
    }

    /// The last standards' figures computed (of the case as it was then).
    pub fn standards(&self) -> Option<&CaseStandards> {
        self.standards.as_ref()
    }

    /// Whether standards' figures are being computed.
    pub fn standards_pending(&self) -> bool {
        self.standards_job.is_some()
    }

    /// The last preview computed, if it succeeded.
    pub fn preview(&self) -> Option<&SeaPreview> {
        self.preview.as_ref().and_then(|p| p.result.as_ref().ok()).and_then(Option::as_ref)
    }

    /// Starts N realisations of the edited scenario, if it is runnable,
    /// has a sea state, N is valid and none are running.
    pub fn start(&mut self, editor: Option<&Editor>, waker: &Waker) -> bool {
        let (Some(scenario), Some(n)) = (editor.and_then(Editor::runnable), self.n()) else { return false };
        if self.job.is_some() || scenario.case.sea.is_none() {
            return false;
        }
        match RealisationsJob::start(scenario.clone(), n, waker) {
            Ok(job) => {
                self.job = Some(job);
                true
            }
            Err(e) => {
                self.result = Some(Realisations::failed(scenario.clone(), n, e));
                false
            }
        }
    }

    /// The tab.
    pub fn ui(&mut self, ui: &mut Ui, editor: Option<&mut Editor>, docs: &KeyDocs, waker: &Waker) {
        let Some(editor) = editor else {
            ui.label("No scenario open: File > Open…, or File > Examples (lc5-sea.toml has a sea state).");
            return;
        };
        egui::ScrollArea::both().id_salt("sea-scroll").show(ui, |ui| {
            if editor.get("sea").is_none() {
                ui.label(
                    "This case has no sea state: its vessel moves by the sines of [vessel]. A sea state \
                     ([sea], docs/sea.md) moves it through its RAOs ([vessel.raos]) instead.",
                );
                let r = ui.button("Add a sea state").on_hover_text(
                    "LC-5's: JONSWAP Hs 2.5 m, Tp 8 s, γ 3.3, waves 30° off the bow, 200 components, seed 1, \
                     on the shipped 80 m supply vessel's RAOs (the vessel's own series are removed)",
                );
                if r.clicked() {
                    for e in add_sea_edits(editor) {
                        editor.apply(e);
                    }
                }
                return;
            }
            self.forms_ui(ui, editor, docs);
            ui.separator();
            egui::CollapsingHeader::new(RichText::new("Preview of the sea state").strong())
                .id_salt("sea-preview")
                .default_open(true)
                .show(ui, |ui| self.preview_ui(ui, editor.scenario()));
            ui.separator();
            if let Some(scenario) = editor.scenario().filter(|s| s.case.load.hydro.is_some()) {
                egui::CollapsingHeader::new(RichText::new(WATER_HEADER).strong())
                    .id_salt("sea-water")
                    .default_open(true)
                    .show(ui, |ui| self.water_ui(ui, scenario));
                ui.separator();
            }
            egui::CollapsingHeader::new(RichText::new(STANDARDS_HEADER).strong())
                .id_salt("sea-standards")
                .default_open(true)
                .show(ui, |ui| self.standards_ui(ui, editor.scenario(), waker));
            ui.separator();
            egui::CollapsingHeader::new(RichText::new("Realisations: lift attempts").strong())
                .id_salt("sea-realisations")
                .default_open(true)
                .show(ui, |ui| self.realisations_ui(ui, editor, waker));
        });
    }

    fn forms_ui(&mut self, ui: &mut Ui, editor: &mut Editor, docs: &KeyDocs) {
        ui.horizontal(|ui| {
            ui.heading("The case's sea state");
            if ui
                .button("Remove the sea state")
                .on_hover_text("remove [sea], [vessel.raos] and [base.raos]: the vessel and the crane base then rest")
                .clicked()
            {
                for e in remove_sea_edits(editor) {
                    editor.apply(e);
                }
            }
        });
        match editor.problem() {
            Some(p) => ui.label(RichText::new(p).color(Color32::RED)),
            None => ui.label(RichText::new("Scenario valid").color(Color32::DARK_GREEN)),
        };
        for w in editor.warnings().iter().filter(|w| w.contains("sea") || w.contains("RAO")) {
            ui.label(RichText::new(format!("warning: {w}")).color(ORANGE));
        }
        // [sea] on the left; the RAO tables on the right, the supply
        // vessel's, then the floating base's under its checkbox; on a
        // narrow window (a laptop's, the scenario panel open) one above
        // the other.
        let raos = |ui: &mut Ui, editor: &mut Editor| {
            table_form(ui, editor, docs, "vessel.raos", RAO_KEYS);
            ui.add_space(8.0);
            floating_base_ui(ui, editor);
            if editor.get("base.raos").is_some() {
                table_form(ui, editor, docs, "base.raos", RAO_KEYS);
            }
        };
        if ui.available_width() >= SIDE_BY_SIDE_WIDTH {
            ui.horizontal_top(|ui| {
                ui.vertical(|ui| table_form(ui, editor, docs, "sea", SEA_KEYS));
                ui.add_space(24.0);
                ui.vertical(|ui| raos(ui, editor));
            });
        } else {
            table_form(ui, editor, docs, "sea", SEA_KEYS);
            ui.add_space(8.0);
            raos(ui, editor);
        }
    }

    fn preview_ui(&mut self, ui: &mut Ui, scenario: Option<&Scenario>) {
        let Some(scenario) = scenario else {
            ui.label("The preview needs a case the library accepts (see the message above).");
            if self.preview().is_some() {
                ui.label("Shown: the last accepted sea state's preview.");
            } else {
                return;
            }
            let preview = self.preview.as_ref().expect("shown");
            if let Ok(Some(p)) = &preview.result {
                preview_plots(ui, p, &preview.case);
            }
            return;
        };
        let result = self.preview_of(scenario).clone();
        let took = self.preview.as_ref().map_or(Duration::ZERO, |p| p.took);
        match result {
            Err(e) => {
                ui.label(RichText::new(format!("the preview failed: {e}")).color(Color32::RED));
            }
            Ok(None) => {
                ui.label("The case has no sea state.");
            }
            Ok(Some(p)) => {
                let state = &scenario.case.sea.as_ref().expect("a preview has a sea").state;
                let t_end = scenario.case.run.t_end;
                ui.label(format!("realised Hs = {:.4} m; {}", p.realised_hs, state.heading_words()));
                let source = match &state.record {
                    None => format!("spectrum Hs = {} m, Tp = {:.3} s, γ = {:.3}", state.hs, state.tp, state.gamma),
                    Some(r) => format!(
                        "record of {} s from {} s: Hs = 4σ = {:.3} m, Tp ≈ {:.3} s",
                        r.samples.duration(),
                        r.start,
                        state.hs,
                        state.tp
                    ),
                };
                ui.label(format!(
                    "{source}, {} components in {:.3} … {:.3} rad/s; the run's {t_end} s every {} s ({} rows)",
                    p.waves.len(),
                    state.omega_min,
                    state.omega_max,
                    preview_interval(t_end),
                    p.rows.len(),
                ))
                .on_hover_text(format!(
                    "LoadCase::sea_preview, computed on the window's thread in {:.1} ms",
                    took.as_secs_f64() * 1e3
                ));
                preview_plots(ui, &p, &scenario.case);
            }
        }
    }

    /// The water at the load ([`WaterPreview`]) of a case with `[load.hydro]`.
    fn water_ui(&mut self, ui: &mut Ui, scenario: &Scenario) {
        let result = self.water_of(scenario).clone();
        let took = self.water.as_ref().map_or(Duration::ZERO, |w| w.took);
        match result {
            Err(e) => {
                ui.label(
                    RichText::new(format!("the water at the load could not be previewed: {e}")).color(Color32::RED),
                );
            }
            Ok(None) => {}
            Ok(Some(p)) => {
                ui.label(format!(
                    "The water the load meets ([load.hydro], docs/water.md): the sea state's components, Hs = 4σ = \
                     {:.2} m; the splash zone drawn in the crane view is still level ± Hs/2.",
                    p.hs
                ))
                .on_hover_text(format!(
                    "the initial equilibrium and {} rows, computed on the window's thread in {:.1} ms",
                    p.rows.len(),
                    took.as_secs_f64() * 1e3
                ));
                water_plots(ui, &p);
            }
        }
    }

    /// The standards' figures of the case (computed on their thread) with
    /// the realisations' simulated dynamic factor beside them.
    fn standards_ui(&mut self, ui: &mut Ui, scenario: Option<&Scenario>, waker: &Waker) {
        ui.label(
            "EN 13852-1's, API 2C's and DNV-ST-0378's figures at the sea state's Hs, from the case alone \
             (standards::report, docs/standards.md; ψ raised to its lower bound where a standard has one); the \
             simulated dynamic factor beside them is the realisations' below.",
        );
        let simulated = self.simulated_dynamic_factor(scenario);
        // One status line, as high whatever it says, so that the table and
        // what follows do not jump while the figures of an edit are
        // computed.
        let ready = scenario.map(|sc| self.standards_of(sc, waker).is_some());
        if ready.is_none() && self.standards.is_none() {
            ui.label("The standards' figures need a case the library accepts (see the message above).");
            return;
        }
        let (spinning, status, colour) = match ready {
            None => (
                false,
                "The standards' figures need a case the library accepts (see the message above); shown: those of \
                 the last accepted case.",
                ui.visuals().text_color(),
            ),
            Some(true) => (false, "The figures of the case as it stands.", ui.visuals().weak_text_color()),
            Some(false) if self.standards.is_some() => (
                true,
                "computing the figures of the edited case on a worker thread …; shown meanwhile: those of the case \
                 before its last edit",
                ORANGE,
            ),
            Some(false) => (
                true,
                "computing the standards' figures (the hook stiffness at the hanging equilibrium, shock absorber \
                 working and locked) on a worker thread …",
                ui.visuals().text_color(),
            ),
        };
        let took = self.standards.as_ref().map_or(Duration::ZERO, |s| s.took);
        ui.horizontal(|ui| {
            if spinning {
                ui.spinner();
            }
            ui.label(RichText::new(status).color(colour)).on_hover_text(format!(
                "standards::report: the figures shown took {:.0} ms on their worker thread",
                took.as_secs_f64() * 1e3
            ));
        });
        if let Some(shown) = &self.standards {
            standards_table(ui, shown, simulated.as_ref());
        }
    }

    /// The realisations' simulated dynamic factor, if there are
    /// realisations, and whether they are of `scenario` as it stands.
    fn simulated_dynamic_factor(&mut self, scenario: Option<&Scenario>) -> Option<Simulated> {
        let r = self.result.as_ref()?;
        let (same_case, shock_absorber) = (Some(&r.scenario) == scenario, r.scenario.case.shock_absorber);
        let stats = self.statistics()?;
        let df = &stats.peaks.iter().find(|(k, _)| k == "dynamic_factor")?.1;
        Some(Simulated { mean: df.mean, max: df.max, attempts: df.count, shock_absorber, same_case })
    }

    fn realisations_ui(&mut self, ui: &mut Ui, editor: &Editor, waker: &Waker) {
        ui.label(
            "Each attempt is a whole run of the case with the sea state's seeds from its `seed` on (seed, seed + 1, …): a new sea and a \
             new phase at which the lift starts (docs/sea.md, lift statistics). They run in parallel on a worker \
             thread.",
        );
        ui.horizontal(|ui| {
            ui.label("N");
            ui.add(egui::TextEdit::singleline(&mut self.n_text).desired_width(60.0))
                .on_hover_text("realisations N\nthe number of lift attempts, each with its own seed");
            match &self.job {
                Some(job) => {
                    let done = job.done();
                    let frac = done as f32 / job.n.max(1) as f32;
                    let text = if job.is_cancelled() {
                        format!("cancelling: {done} / {} attempts done", job.n)
                    } else {
                        format!("{done} / {} attempts done", job.n)
                    };
                    ui.add(egui::ProgressBar::new(frac).desired_width(300.0).text(text));
                    if ui.button("Cancel").on_hover_text("stop the attempts; keep those finished").clicked() {
                        job.cancel();
                    }
                }
                None => {
                    let label = self.n().map_or("Run N realisations".to_owned(), |n| format!("Run {n} realisations"));
                    let problem = if self.n().is_none() {
                        Some(format!("N must be a whole number >= 1, not {:?}", self.n_text.trim()))
                    } else {
                        editor.problem()
                    };
                    let r = ui.add_enabled(problem.is_none(), egui::Button::new(label));
                    let r = match &problem {
                        Some(p) => r.on_disabled_hover_text(format!("disabled: {p}")),
                        None => r.on_hover_text("run the attempts on a worker thread"),
                    };
                    if r.clicked() {
                        self.start(Some(editor), waker);
                    }
                    if let Some(p) = problem.filter(|_| self.n().is_none()) {
                        ui.label(RichText::new(p).color(Color32::RED));
                    }
                }
            }
        });
        ui.horizontal(|ui| {
            ui.label("capacity (kN)");
            ui.add(egui::TextEdit::singleline(&mut self.capacity_text).desired_width(80.0).hint_text("none"))
                .on_hover_text("capacity (kN)\noptional: the hook load against which the peaks are compared");
            if let Err(e) = self.capacity() {
                ui.label(RichText::new(e).color(Color32::RED));
            }
        });
        let Some(r) = &self.result else { return };
        if let Some(e) = &r.error {
            ui.label(RichText::new(format!("the attempts could not start: {e}")).color(Color32::RED));
        }
        let sea = r.scenario.case.sea.as_ref().map(|s| s.state.clone());
        let first = sea.as_ref().map_or(0, |s| s.seed);
        let ran = r.outcomes.len();
        ui.label(format!(
            "{}: {ran} of {} attempts{} (seeds from {first}), Hs {} m{}",
            r.scenario.case.name,
            r.requested,
            if r.cancelled { ", cancelled" } else { "" },
            sea.as_ref().map_or(f64::NAN, |s| s.hs),
            if editor.scenario() == Some(&r.scenario) { "" } else { "; the case has been edited since" }
        ))
        .on_hover_text(format!("{:.1} s of wall time", r.wall_s));
        let sorted = r.sorted_hook_loads();
        let Some(stats) = self.statistics().cloned() else { return };
        if stats.failed > 0 {
            ui.label(RichText::new(format!("{} attempts failed:", stats.failed)).color(Color32::RED));
            for (seed, msg) in &stats.failures {
                ui.label(RichText::new(format!("seed {seed}: {msg}")).color(Color32::RED));
            }
        }
        if stats.peaks.is_empty() {
            ui.label("No attempt finished.");
            return;
        }
        ui.strong("Peaks over the attempts");
        statistics_table(ui, &stats);
        ui.add_space(8.0);
        ui.strong("Probabilities over the attempts");
        probabilities(ui, &stats);
        ui.add_space(8.0);
        let hook = stats.peaks.iter().find(|(k, _)| k == "hook_load_max_N").map(|(_, p)| p);
        let fits: Vec<(&str, Gumbel)> = hook
            .map(|p| {
                [("Gumbel, moments", &p.gumbel_moments), ("Gumbel, max. likelihood", &p.gumbel_max_likelihood)]
                    .into_iter()
                    .filter_map(|(n, f)| f.as_ref().map(|f| (n, Gumbel { location: f.location, scale: f.scale })))
                    .collect()
            })
            .unwrap_or_default();
        distribution_plots(ui, &sorted, &fits, stats.capacity_N);
    }
}
