//! The design tab: a front end of `offcrane::studies::design` (`docs/design.md`)
//! for the three studies of many lifts, each run on a worker thread with
//! progress and Cancel, its files written into a folder as the CLI writes
//! them, and its result drawn in the window:
//!
//! - the **load chart** (`offcrane loadchart`): the largest load per
//!   working radius and sea state with the shock absorber working and
//!   locked, beside EN 13852-1's SWL/ψ ([`design::load_chart`]);
//! - the **operability** table (`offcrane operability`): one lift over
//!   Hs × Tp, pass or fail with each criterion's margin, as a heat map
//!   ([`design::operability`]);
//! - **shock absorber sizing** (`offcrane size-absorber`): the search, the
//!   trade-off of peak and stroke against the first parameter, and the SWL
//!   gained ([`sizing::study`]).
//!
//! The studies read the case file as saved (as the sweep tab does), with
//! the fields of the tab as the CLI's flags; the fields are checked by the
//! library's rules as they are typed ([`design::check_values`],
//! [`design::check_judging`], [`sizing::parse_ranges`],
//! [`sizing::check_bounds`]), and Run is disabled with the message until
//! they hold.

use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::Instant;

use egui::{Color32, RichText, Ui};
use egui_plot::{Corner, HLine, Legend, Line, LineStyle, MarkerShape, Plot, PlotPoints, Points};
use offcrane::scenario::CaseTable;
use offcrane::studies::design::sizing::{self, SizingTrial, Study};
use offcrane::studies::design::{
    self, ChartRow, DesignError, FieldNames, Judging, LoadChartRequest, OperabilityCell, OperabilityRequest,
    SizingRequest, Statistic,
};
use offcrane::{CancelToken, Scenario};
use offcrane_plot::design::{
    operability_cell_text, write_load_chart, write_operability, write_sizing, LOADCHART_OUTPUTS, OPERABILITY_OUTPUTS,
    OPERABILITY_SCALE, SIZING_OUTPUTS,
};

use crate::forms::Editor;
use crate::jobs::{Job, Waker, Worker};
use crate::sweep_view::case_file_ui;
use crate::tab::{Action, Tab, TabContext};

/// The label of the button that starts a study.
pub const RUN_STUDY: &str = "Run the study";

/// The colour of warnings.
const ORANGE: Color32 = Color32::from_rgb(180, 120, 0);

/// The colours of the shock absorber working and locked, and of the
/// static SWL.
const WORKING: Color32 = Color32::from_rgb(0, 114, 178);
const LOCKED: Color32 = Color32::from_rgb(213, 94, 0);
const STATIC: Color32 = Color32::from_rgb(200, 200, 200);

/// A plot's height, points.
const PLOT_HEIGHT: f32 = 240.0;

/// The size of an operability cell, points.
const CELL: egui::Vec2 = egui::vec2(112.0, 40.0);

/// The three studies.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StudyKind {
    /// The load chart.
    LoadChart,
    /// The operability table.
    Operability,
    /// Shock absorber sizing.
    Sizing,
}

impl StudyKind {
    /// All three, in the tab's order.
    pub const ALL: [StudyKind; 3] = [StudyKind::LoadChart, StudyKind::Operability, StudyKind::Sizing];

    /// Its name in the tab's selector.
    pub fn title(self) -> &'static str {
        match self {
            StudyKind::LoadChart => "Load chart",
            StudyKind::Operability => "Operability",
            StudyKind::Sizing => "Shock absorber sizing",
        }
    }

    /// The files it writes into its folder.
    pub fn outputs(self) -> &'static [&'static str] {
        match self {
            StudyKind::LoadChart => &LOADCHART_OUTPUTS,
            StudyKind::Operability => &OPERABILITY_OUTPUTS,
            StudyKind::Sizing => &SIZING_OUTPUTS,
        }
    }

    /// The folder it writes to unless another is typed: `<case
    /// stem>-loadchart/`, `-operability/` or `-sizing/` beside the case
    /// file.
    pub fn default_folder(self, case_file: &Path) -> PathBuf {
        let stem = case_file.file_stem().map(|s| s.to_string_lossy().into_owned()).unwrap_or_else(|| "case".into());
        let tail = match self {
            StudyKind::LoadChart => "loadchart",
            StudyKind::Operability => "operability",
            StudyKind::Sizing => "sizing",
        };
        case_file.with_file_name(format!("{stem}-{tail}"))
    }

    /// Its place in [`StudyKind::ALL`] (and in [`DesignView::folders`] and
    /// `outcomes`).
    pub fn index(self) -> usize {
        StudyKind::ALL.iter().position(|k| *k == self).unwrap_or(0)
    }
}

/// The design tab's names of the studies' fields, as its messages give
/// them.
pub const LABELS: FieldNames = FieldNames {
    radii: "radii",
    hs: "wave heights",
    tp: "peak periods",
    realisations: "realisations",
    statistic: "statistic",
    vary: "parameters:",
    sizing_hs: "wave height",
    sizing_tp: "peak period",
    iterations: "iterations",
    points: "trade-off points",
};

/// A study as the fields give it, checked: the library's request.
#[derive(Debug, Clone, PartialEq)]
pub enum Request {
    /// A load chart over radii (m), wave heights (m) and, if given, peak
    /// periods (s).
    LoadChart(LoadChartRequest),
    /// An operability table over wave heights (m) × peak periods (s).
    Operability(OperabilityRequest),
    /// A sizing study.
    Sizing(SizingRequest),
}

impl Request {
    /// How each lift is judged.
    pub fn judging(&self) -> Judging {
        match self {
            Request::LoadChart(r) => r.judging,
            Request::Operability(r) => r.judging,
            Request::Sizing(r) => r.judging,
        }
    }
}

/// A checked study: what, judged how, written where.
#[derive(Debug, Clone, PartialEq)]
pub struct Checked {
    /// The study.
    pub request: Request,
    /// Lift attempts per lift judged.
    pub realisations: usize,
    /// The statistic of the peaks over the attempts.
    pub statistic: Statistic,
    /// The folder of its files.
    pub folder: PathBuf,
}

impl Checked {
    /// Roughly how many runs it makes (the library's estimate).
    pub fn runs_estimate(&self) -> usize {
        match &self.request {
            Request::LoadChart(r) => r.runs_estimate(),
            Request::Operability(r) => r.runs_estimate(),
            Request::Sizing(r) => r.runs_estimate(),
        }
    }
}

/// What a finished (or cancelled) study gives.
#[derive(Debug, Clone)]
pub enum Found {
    /// The load chart's rows (a point that could not be judged: its error).
    LoadChart(Vec<Result<ChartRow, DesignError>>),
    /// The operability cells.
    Operability(Vec<Result<OperabilityCell, DesignError>>),
    /// The sizing study.
    Sizing(Box<Study>),
}

/// A finished study.
#[derive(Debug, Clone)]
pub struct Outcome {
    /// The study.
    pub kind: StudyKind,
    /// Its result (`None` if it stopped: see `error`).
    pub found: Option<Found>,
    /// Why it stopped or its files could not be written.
    pub error: Option<String>,
    /// Whether Cancel was pressed (nothing written).
    pub cancelled: bool,
    /// The lift or case in words, as in the figures' titles.
    pub label: String,
    /// The statistic of the peaks.
    pub statistic: Statistic,
    /// Lift attempts per lift judged.
    pub realisations: usize,
    /// The folder written.
    pub dir: PathBuf,
    /// Runs made.
    pub runs: usize,
    /// Wall time, s.
    pub wall_s: f64,
}

impl Outcome {
    /// The outcome of `checked` before it has run: nothing found, no runs.
    pub fn new(kind: StudyKind, checked: &Checked) -> Outcome {
        Outcome {
            kind,
            found: None,
            error: None,
            cancelled: false,
            label: String::new(),
            statistic: checked.statistic,
            realisations: checked.realisations,
            dir: checked.folder.clone(),
            runs: 0,
            wall_s: 0.0,
        }
    }
}

/// A study running on its thread.
pub struct DesignJob {
    /// The study.
    pub kind: StudyKind,
    /// Roughly how many runs it makes ([`Checked::runs_estimate`]).
    pub estimate: usize,
    work: Job<Outcome>,
    lost: Outcome,
}

impl DesignJob {
    /// Prepares the folder (`offcrane::output::prepare_folder`: the
    /// study's files removed) and runs `checked` over the case file
    /// `case_file` (whose case is `scenario`) on a new thread, in parallel
    /// on rayon's pool; the files are written when it ends, unless it was
    /// cancelled. `waker` is woken at the end (the window draws the
    /// progress while the study runs, [`Tab::busy`]).
    pub fn start(checked: Checked, case_file: &Path, scenario: &Scenario, waker: &Waker) -> Result<DesignJob, String> {
        let kind = match checked.request {
            Request::LoadChart(_) => StudyKind::LoadChart,
            Request::Operability(_) => StudyKind::Operability,
            Request::Sizing(_) => StudyKind::Sizing,
        };
        offcrane::output::prepare_folder(&checked.folder, kind.outputs()).map_err(|e| e.to_string())?;
        let estimate = checked.runs_estimate();
        let lost = Outcome::new(kind, &checked);
        let (file, scenario) = (case_file.to_path_buf(), scenario.clone());
        let work = Job::spawn("design", waker, move |w: &Worker<()>| {
            let started = Instant::now();
            let outcome = run(kind, &checked, &file, &scenario, w.cancel_token(), w.counter());
            Outcome { wall_s: started.elapsed().as_secs_f64(), ..outcome }
        })
        .map_err(|e| format!("the study: {e}"))?;
        Ok(DesignJob { kind, estimate, work, lost })
    }

    /// The outcome, once the study has ended.
    pub fn finished(&mut self) -> Option<Outcome> {
        let lost = &self.lost;
        self.work.finished(|e| Outcome { error: Some(e), ..lost.clone() })
    }

    /// Runs finished so far.
    pub fn done(&self) -> usize {
        self.work.done()
    }

    /// Asks the runs to stop (each within one integration step); nothing
    /// is written.
    pub fn cancel(&self) {
        self.work.cancel();
    }

    /// Whether Cancel was pressed.
    pub fn is_cancelled(&self) -> bool {
        self.work.is_cancelled()
    }

    /// Seconds since it started.
    pub fn elapsed_s(&self) -> f64 {
        self.work.elapsed_s()
    }
}

/// The study on its thread: the library's computation, then the files.
fn run(
    kind: StudyKind,
    checked: &Checked,
    file: &Path,
    scenario: &Scenario,
    cancel: &CancelToken,
    counter: &AtomicUsize,
) -> Outcome {
    let (n, stat, dir) = (checked.realisations, checked.statistic, checked.folder.clone());
    let mut out = Outcome::new(kind, checked);
    let case = match CaseTable::read(file) {
        Ok(case) => case,
        Err(e) => {
            out.error = Some(field_error(e.into()));
            return out;
        }
    };
    let found: Result<Found, String> = match &checked.request {
        Request::LoadChart(r) => {
            out.label = scenario.case.name.clone();
            r.run(&case, cancel, counter).map(Found::LoadChart).map_err(field_error)
        }
        Request::Operability(r) => {
            out.label = design::lift_label(scenario);
            r.run(&case, cancel, counter).map(Found::Operability).map_err(field_error)
        }
        Request::Sizing(r) => {
            out.label = file.display().to_string();
            sizing::case_at(&case, r.hs, r.tp).map_err(field_error).and_then(|sc| {
                r.run(&sc, cancel, counter).map(|s| Found::Sizing(Box::new(s))).map_err(|e| e.to_string())
            })
        }
    };
    out.runs = counter.load(Ordering::Relaxed);
    out.cancelled = cancel.is_cancelled();
    match found {
        _ if out.cancelled => {}
        Err(e) => out.error = Some(e),
        Ok(found) => {
            let refusal = match &found {
                Found::LoadChart(rows) => design::refusal(rows),
                Found::Operability(cells) => design::refusal(cells),
                Found::Sizing(_) => None,
            };
            if let Some(e) = refusal {
                out.error = Some(e.to_string());
                return out;
            }
            let written = match &found {
                Found::LoadChart(rows) => write_load_chart(&dir, rows, &out.label, stat, n),
                Found::Operability(cells) => write_operability(&dir, cells, &out.label, stat, n),
                Found::Sizing(study) => write_sizing(&dir, study, &out.label),
            };
            if let Err(e) = written {
                out.error = Some(format!("the files could not be written: {e}"));
            }
            out.found = Some(found);
        }
    }
    out
}

/// The form's fields of the design studies and the case keys they set.
const STUDY_FIELDS: [(&str, &str); 3] =
    [("radii", "boom.radius_m"), ("wave heights", "sea.hs_m"), ("peak periods", "sea.tp_s")];

/// A design study's error, a value the case refuses named by the form's
/// field that gave it ([`STUDY_FIELDS`]): `wave heights 0.0005: …`.
fn field_error(e: offcrane::studies::sweep::SweepError) -> String {
    if let offcrane::studies::sweep::SweepError::Value { key, value, message } = &e {
        if let Some((field, _)) = STUDY_FIELDS.iter().find(|(_, k)| k == key) {
            return match value {
                Some(v) => format!("{field} {v}: {message}"),
                None => format!("{field}: {message}"),
            };
        }
    }
    e.to_string()
}

/// Parses a comma-separated list of numbers typed into `field`, checked by
/// [`design::check_values`] (`zero`: 0 allowed).
pub fn parse_list(field: &str, text: &str, zero: bool) -> Result<Vec<f64>, String> {
    let v = text
        .split(',')
        .map(str::trim)
        .filter(|s| !s.is_empty())
        .map(|s| s.parse::<f64>().map_err(|_| format!("{field}: `{s}` is not a number")))
        .collect::<Result<Vec<f64>, String>>()?;
    design::check_values(field, &v, zero)?;
    Ok(v)
}

/// One number typed into `field`, or `None` if empty (the case's value).
fn parse_optional(field: &str, text: &str) -> Result<Option<f64>, String> {
    let t = text.trim();
    if t.is_empty() {
        return Ok(None);
    }
    match t.parse::<f64>() {
        Ok(v) if v.is_finite() && v > 0.0 => Ok(Some(v)),
        _ => Err(format!("{field}: must be a positive number or empty (the case's), got `{t}`")),
    }
}

/// A whole number typed into `field`, from `lo` to `hi`.
fn parse_whole(field: &str, text: &str, lo: i64, hi: i64) -> Result<i64, String> {
    match text.trim().parse::<i64>() {
        Ok(v) if (lo..=hi).contains(&v) => Ok(v),
        _ => Err(format!("{field}: must be a whole number from {lo} to {hi}, got `{}`", text.trim())),
    }
}

/// What the design tab remembers.
pub struct DesignView {
    /// The study shown.
    pub kind: StudyKind,
    /// Load chart: working radii, m.
    pub radii_text: String,
    /// Load chart: wave heights, m.
    pub chart_hs_text: String,
    /// Load chart: peak periods, s (empty: the case's).
    pub chart_tp_text: String,
    /// Operability: wave heights, m.
    pub operability_hs_text: String,
    /// Operability: peak periods, s.
    pub operability_tp_text: String,
    /// Sizing: the parameters and bounds, as `--vary`.
    pub vary_text: String,
    /// Sizing: the wave height, m (empty: the case's).
    pub sizing_hs_text: String,
    /// Sizing: the peak period, s (empty: the case's).
    pub sizing_tp_text: String,
    /// Sizing: most optimiser iterations.
    pub iterations_text: String,
    /// Sizing: points of the trade-off line.
    pub points_text: String,
    /// Lift attempts per lift judged (1 for a case without a sea).
    pub realisations_text: String,
    /// The statistic: max, pNN or gumbel.
    pub statistic_text: String,
    /// Each study's output folder, as typed.
    pub folders: [String; 3],
    /// The study running.
    pub job: Option<DesignJob>,
    /// Each study's last outcome.
    pub outcomes: [Option<Outcome>; 3],
    /// Why the last Run did not start.
    pub start_error: Option<String>,
    folder_for: Option<PathBuf>,
}

impl Default for DesignView {
    fn default() -> Self {
        DesignView {
            kind: StudyKind::LoadChart,
            radii_text: "14, 22, 30".into(),
            chart_hs_text: "0.5, 1, 1.5, 2, 2.5, 3".into(),
            chart_tp_text: String::new(),
            operability_hs_text: "1, 2, 3, 4".into(),
            operability_tp_text: "6, 8, 10, 12".into(),
            vary_text: "s1_N=5e4..1.6e5".into(),
            sizing_hs_text: String::new(),
            sizing_tp_text: String::new(),
            iterations_text: "60".into(),
            points_text: "11".into(),
            realisations_text: "20".into(),
            statistic_text: "max".into(),
            folders: Default::default(),
            job: None,
            outcomes: Default::default(),
            start_error: None,
            folder_for: None,
        }
    }
}

impl Tab for DesignView {
    fn title(&self) -> &'static str {
        "Design"
    }

    fn poll(&mut self) {
        DesignView::poll(self);
    }

    fn busy(&self) -> bool {
        self.running()
    }

    fn ui(&mut self, ui: &mut Ui, cx: &mut TabContext<'_>) {
        DesignView::ui(self, ui, cx);
    }
}

impl DesignView {
    /// Takes the study's outcome if it has arrived.
    pub fn poll(&mut self) {
        let Some(job) = &mut self.job else { return };
        if let Some(o) = job.finished() {
            let i = o.kind.index();
            self.outcomes[i] = Some(o);
            self.job = None;
        }
    }

    /// Whether a study is running.
    pub fn running(&self) -> bool {
        self.job.is_some()
    }

    /// The last outcome of `kind`.
    pub fn outcome(&self, kind: StudyKind) -> Option<&Outcome> {
        self.outcomes[kind.index()].as_ref()
    }

    /// The shown study's fields checked against the case `scenario` of
    /// the editor: the study, or the first field's message.
    pub fn checked(&self, scenario: &Scenario) -> Result<Checked, String> {
        let sea = scenario.case.sea.is_some();
        let realisations =
            if sea { parse_whole("realisations", &self.realisations_text, 1, design::MAX_REALISATIONS)? } else { 1 };
        let judging = Judging::parse(realisations, self.statistic_text.trim(), &LABELS)?;
        let (realisations, statistic) = (judging.realisations, judging.statistic);
        let need_sea = |what: &str| {
            if sea {
                Ok(())
            } else {
                Err(format!("the case has no [sea]: {what} varies its sea state; open a case with a [sea] table"))
            }
        };
        let need_capacity = || match scenario.crane.capacity {
            Some(_) => Ok(()),
            None => Err(format!(
                "the crane \"{}\" has no [capacity] (its SWL against radius and limits; docs/scenario.md)",
                scenario.crane.name
            )),
        };
        let request = match self.kind {
            StudyKind::LoadChart => {
                need_sea("a load chart")?;
                need_capacity()?;
                let tp = match self.chart_tp_text.trim() {
                    "" => None,
                    t => Some(parse_list("peak periods", t, false)?),
                };
                let r = LoadChartRequest {
                    radii: parse_list(LABELS.radii, &self.radii_text, false)?,
                    hs: parse_list(LABELS.hs, &self.chart_hs_text, false)?,
                    tp,
                    judging,
                };
                r.validate(&LABELS)?;
                Request::LoadChart(r)
            }
            StudyKind::Operability => {
                need_sea("an operability table")?;
                need_capacity()?;
                let r = OperabilityRequest {
                    hs: parse_list(LABELS.hs, &self.operability_hs_text, false)?,
                    tp: parse_list(LABELS.tp, &self.operability_tp_text, false)?,
                    judging,
                };
                r.validate(&LABELS)?;
                Request::Operability(r)
            }
            StudyKind::Sizing => {
                let ranges = sizing::parse_ranges(&self.vary_text).map_err(|e| format!("{} {e}", LABELS.vary))?;
                let r = SizingRequest { ranges, hs: None, tp: None, judging, max_iterations: 0, trade_off_points: 0 };
                r.validate_for(scenario, &LABELS)?;
                let hs = parse_optional(LABELS.sizing_hs, &self.sizing_hs_text)?;
                let tp = parse_optional(LABELS.sizing_tp, &self.sizing_tp_text)?;
                if !sea && (hs.is_some() || tp.is_some()) {
                    return Err("the case has no [sea]: leave the wave height and period empty".into());
                }
                let (iterations, points) = (SizingRequest::ITERATIONS, SizingRequest::POINTS);
                let r = SizingRequest {
                    hs,
                    tp,
                    max_iterations: parse_whole(
                        LABELS.iterations,
                        &self.iterations_text,
                        *iterations.start(),
                        *iterations.end(),
                    )? as u64,
                    trade_off_points: parse_whole(LABELS.points, &self.points_text, *points.start(), *points.end())?
                        as usize,
                    ..r
                };
                r.validate(&LABELS)?;
                Request::Sizing(r)
            }
        };
        let folder = PathBuf::from(self.folders[self.kind.index()].trim());
        if folder.as_os_str().is_empty() {
            return Err("output folder: give a folder".into());
        }
        Ok(Checked { request, realisations, statistic, folder })
    }

    /// Why Run is disabled, if it is: no case, a study running, the case
    /// not as saved (`Editor::file_problem`), or a field's message.
    pub fn run_problem(&self, editor: Option<&Editor>) -> Option<String> {
        let Some(editor) = editor else { return Some("no scenario open".into()) };
        if self.job.is_some() {
            return Some("a study is running".into());
        }
        if let Some(p) = editor.file_problem("study") {
            return Some(p);
        }
        let Some(scenario) = editor.scenario() else { return Some("the case has errors".into()) };
        self.checked(scenario).err()
    }

    /// Starts the shown study, if Run is enabled.
    pub fn start(&mut self, editor: Option<&Editor>, waker: &Waker) -> bool {
        if self.run_problem(editor).is_some() {
            return false;
        }
        let Some((editor, scenario)) = editor.and_then(|e| e.scenario().map(|s| (e, s))) else { return false };
        let Ok(checked) = self.checked(scenario) else { return false };
        match DesignJob::start(checked, &editor.file, scenario, waker) {
            Ok(job) => {
                self.job = Some(job);
                self.start_error = None;
                true
            }
            Err(e) => {
                self.start_error = Some(e);
                false
            }
        }
    }

    /// The tab; "Save the case" asks the window to save it.
    pub fn ui(&mut self, ui: &mut Ui, cx: &mut TabContext<'_>) {
        let Some(editor) = cx.editor() else {
            ui.label("No scenario open: File > Open…, or File > Examples.");
            return;
        };
        if self.folder_for.as_deref() != Some(editor.file.as_path()) {
            for kind in StudyKind::ALL {
                let f = &mut self.folders[kind.index()];
                let old = self.folder_for.as_deref().map(|p| kind.default_folder(p));
                if f.trim().is_empty() || old.is_some_and(|o| Path::new(f.trim()) == o) {
                    *f = kind.default_folder(&editor.file).display().to_string();
                }
            }
            self.folder_for = Some(editor.file.clone());
        }
        let mut save = false;
        egui::ScrollArea::vertical().id_salt("design-scroll").show(ui, |ui| {
            ui.heading("Design: load charts, operability and shock absorber sizing");
            ui.label(
                "Each lift is judged over its lift attempts (the sea state's seeds from the case's, the same at \
                 every load and sea state) by the statistic of its peaks against the crane's [capacity], with no \
                 re-hit, no slack hoist rope after lift-off and the stroke within Δmax − Δsafe (docs/design.md). \
                 The files are those of offcrane loadchart, operability and size-absorber.",
            );
            ui.add_space(4.0);
            ui.horizontal(|ui| {
                for k in StudyKind::ALL {
                    ui.selectable_value(&mut self.kind, k, k.title());
                }
            });
            ui.add_space(4.0);
            save = case_file_ui(ui, editor, "study");
            ui.add_space(4.0);
            self.fields_ui(ui, editor);
            ui.add_space(4.0);
            self.run_ui(ui, editor, cx.waker);
            ui.separator();
            match self.outcome(self.kind) {
                None => {
                    ui.label(format!("No {} has run in this window.", self.kind.title().to_lowercase()));
                }
                Some(o) => outcome_ui(ui, o),
            }
        });
        if save {
            cx.ask(Action::SaveCase);
        }
    }

    fn fields_ui(&mut self, ui: &mut Ui, editor: &Editor) {
        let sea = editor.scenario().is_some_and(|s| s.case.sea.is_some());
        egui::Grid::new("design-fields").num_columns(2).spacing([8.0, 4.0]).show(ui, |ui| {
            let field = |ui: &mut Ui, label: &str, text: &mut String, hint: &str, help: &str| {
                ui.label(label);
                ui.add(egui::TextEdit::singleline(text).desired_width(360.0).hint_text(hint))
                    .on_hover_text(format!("{label}\n{help}"));
                ui.end_row();
            };
            match self.kind {
                StudyKind::LoadChart => {
                    field(ui, "radii", &mut self.radii_text, "M, M, …", "working radii, m (boom.radius_m; --radius)");
                    field(
                        ui,
                        "wave heights",
                        &mut self.chart_hs_text,
                        "M, M, …",
                        "significant wave heights Hs, m (sea.hs_m; --hs)",
                    );
                    field(
                        ui,
                        "peak periods",
                        &mut self.chart_tp_text,
                        "the case's",
                        "peak periods Tp, s (sea.tp_s; --tp); empty: the case's",
                    );
                }
                StudyKind::Operability => {
                    field(
                        ui,
                        "wave heights",
                        &mut self.operability_hs_text,
                        "M, M, …",
                        "significant wave heights Hs, m (sea.hs_m; --hs)",
                    );
                    field(
                        ui,
                        "peak periods",
                        &mut self.operability_tp_text,
                        "S, S, …",
                        "peak periods Tp, s (sea.tp_s; --tp)",
                    );
                }
                StudyKind::Sizing => {
                    field(
                        ui,
                        "parameters",
                        &mut self.vary_text,
                        "s1_N=LO..HI,d2_m=LO..HI,damping=LO..HI",
                        "the parameters searched and their bounds (--vary): s1_N (precharge S₁, N; S₂ keeps its \
                         ratio), d2_m (end of the working stroke Δ₂, m), damping (N·s/m); the first is the \
                         trade-off's axis",
                    );
                    if sea {
                        field(
                            ui,
                            "wave height",
                            &mut self.sizing_hs_text,
                            "the case's",
                            "Hs, m (--hs); empty: the case's",
                        );
                        field(
                            ui,
                            "peak period",
                            &mut self.sizing_tp_text,
                            "the case's",
                            "Tp, s (--tp); empty: the case's",
                        );
                    }
                    field(
                        ui,
                        "iterations",
                        &mut self.iterations_text,
                        "60",
                        "most optimiser iterations (--max-iterations)",
                    );
                    field(
                        ui,
                        "trade-off points",
                        &mut self.points_text,
                        "11",
                        "points of the trade-off line along the first parameter (--trade-off-points)",
                    );
                }
            }
            if sea {
                field(
                    ui,
                    "realisations",
                    &mut self.realisations_text,
                    "20",
                    "lift attempts per lift judged, seeds from the case's (--realisations)",
                );
            } else {
                ui.label("realisations");
                ui.label("1: the case has no [sea], every attempt would be the same run");
                ui.end_row();
            }
            field(
                ui,
                "statistic",
                &mut self.statistic_text,
                "max | pNN | gumbel",
                "the statistic of the peaks over the attempts (--statistic): max, pNN (e.g. p90; events allowed \
                 in 1 − NN/100 of the attempts) or gumbel (the most probable largest peak)",
            );
            let i = self.kind.index();
            field(
                ui,
                "output folder",
                &mut self.folders[i],
                "folder",
                &format!("the folder of {} (--out)", self.kind.outputs().join(", ")),
            );
        });
    }

    fn run_ui(&mut self, ui: &mut Ui, editor: &Editor, waker: &Waker) {
        let case_problem = editor.file_problem("study");
        ui.horizontal(|ui| match &self.job {
            Some(job) => {
                let done = job.done();
                let frac = (done as f32 / job.estimate.max(1) as f32).min(1.0);
                let text = if job.is_cancelled() {
                    format!("cancelling: {done} runs done")
                } else {
                    format!(
                        "{}: {done} runs of about {} done, {:.0} s",
                        job.kind.title(),
                        job.estimate,
                        job.elapsed_s()
                    )
                };
                ui.add(egui::ProgressBar::new(frac).desired_width(420.0).text(text));
                if ui.button("Cancel").on_hover_text("stop the runs; nothing is written").clicked() {
                    job.cancel();
                }
            }
            None => {
                let problem = self.run_problem(Some(editor));
                let r = ui.add_enabled(problem.is_none(), egui::Button::new(RUN_STUDY));
                let r = match &problem {
                    Some(p) => r.on_disabled_hover_text(format!("disabled: {p}")),
                    None => r.on_hover_text("run the study on a worker thread and write its files"),
                };
                if r.clicked() {
                    self.start(Some(editor), waker);
                }
                match (&problem, editor.scenario().and_then(|s| self.checked(s).ok())) {
                    (Some(p), _) if case_problem.is_none() => {
                        ui.label(RichText::new(p).color(Color32::RED));
                    }
                    (None, Some(c)) => {
                        ui.label(format!("about {} lift attempts", c.runs_estimate()));
                    }
                    _ => {}
                }
            }
        });
        if let Some(e) = &self.start_error {
            ui.label(RichText::new(e).color(Color32::RED));
        }
    }
}

/// A study's outcome: what was written, then its result.
fn outcome_ui(ui: &mut Ui, o: &Outcome) {
    if o.cancelled {
        ui.label(
            RichText::new(format!("Cancelled after {} runs: nothing written in {}.", o.runs, o.dir.display()))
                .color(ORANGE),
        );
        return;
    }
    if let Some(e) = &o.error {
        ui.label(RichText::new(e).color(Color32::RED));
    }
    if o.found.is_some() && o.error.is_none() {
        ui.label(format!(
            "{} lift attempts, each lift judged by the {} of {}; wrote {} in {}",
            o.runs,
            o.statistic.name(),
            o.realisations,
            o.kind.outputs().join(", "),
            o.dir.display()
        ))
        .on_hover_text(format!("{:.1} s of wall time", o.wall_s));
    }
    match &o.found {
        Some(Found::LoadChart(rows)) => chart_ui(ui, rows),
        Some(Found::Operability(cells)) => operability_ui(ui, cells),
        Some(Found::Sizing(study)) => sizing_ui(ui, study),
        None => {}
    }
}

/// A mass in tonnes to one decimal, "–" for none.
fn tonnes(kg: Option<f64>) -> String {
    kg.map(|m| format!("{:.1}", m / 1e3)).unwrap_or_else(|| "–".into())
}

/// The load chart: SWL against Hs per radius (working and locked, the
/// standard's markers, the static SWL), then its table.
fn chart_ui(ui: &mut Ui, rows: &[Result<ChartRow, DesignError>]) {
    let ok: Vec<&ChartRow> = rows.iter().filter_map(|r| r.as_ref().ok()).collect();
    let mut radii: Vec<f64> = ok.iter().map(|r| r.radius_m).collect();
    radii.sort_by(f64::total_cmp);
    radii.dedup_by(|a, b| (*a - *b).abs() < 1e-9);
    for (k, &r) in radii.iter().enumerate() {
        ui.strong(format!("working radius {r} m"));
        let static_t = ok.iter().find(|x| (x.radius_m - r).abs() < 1e-9).map_or(0.0, |x| x.static_swl_kg / 1e3);
        // Room above the static SWL for the legend.
        Plot::new(("design-chart", k))
            .height(PLOT_HEIGHT)
            .x_axis_label("significant wave height Hs (m)")
            .y_axis_label("safe working load (t)")
            .legend(Legend::default().position(Corner::RightTop))
            .include_y(0.0)
            .include_y(1.6 * static_t)
            .show(ui, |plot| {
                for (sa, colour, label, std_label, shape) in [
                    (
                        true,
                        WORKING,
                        "simulated, shock absorber working",
                        "EN 13852-1 SWL/ψ, working",
                        MarkerShape::Circle,
                    ),
                    (false, LOCKED, "simulated, shock absorber locked", "EN 13852-1 SWL/ψ, locked", MarkerShape::Cross),
                ] {
                    let mut pts: Vec<&&ChartRow> =
                        ok.iter().filter(|x| (x.radius_m - r).abs() < 1e-9 && x.shock_absorber == sa).collect();
                    pts.sort_by(|a, b| a.hs_m.total_cmp(&b.hs_m));
                    let line: Vec<[f64; 2]> = pts.iter().map(|x| [x.hs_m, x.point.swl_kg / 1e3]).collect();
                    plot.line(Line::new(label, PlotPoints::from(line.clone())).color(colour));
                    plot.points(Points::new(label, line).radius(2.5).color(colour));
                    let std: Vec<[f64; 2]> =
                        pts.iter().filter_map(|x| x.standard_swl_kg.map(|m| [x.hs_m, m / 1e3])).collect();
                    if !std.is_empty() {
                        plot.points(Points::new(std_label, std).shape(shape).radius(5.0).filled(false).color(colour));
                    }
                }
                plot.hline(
                    HLine::new("static SWL", static_t).color(STATIC).width(2.0).style(LineStyle::dashed_loose()),
                );
            });
    }
    ui.add_space(4.0);
    egui::Grid::new("design-chart-table").striped(true).show(ui, |ui| {
        for h in [
            "radius (m)",
            "Hs (m)",
            "Tp (s)",
            "shock absorber",
            "static SWL (t)",
            "SWL (t)",
            "EN 13852-1 (t)",
            "governs",
        ] {
            ui.strong(h);
        }
        ui.end_row();
        for r in rows {
            match r {
                Ok(r) => {
                    ui.label(format!("{}", r.radius_m));
                    ui.label(format!("{}", r.hs_m));
                    ui.label(format!("{}", r.tp_s));
                    ui.label(if r.shock_absorber { "working" } else { "locked" });
                    ui.label(tonnes(Some(r.static_swl_kg)));
                    ui.label(tonnes(Some(r.point.swl_kg)));
                    ui.label(tonnes(r.standard_swl_kg));
                    match r.governing() {
                        Some((name, margin)) if r.point.fails_at_kg.is_some() => {
                            ui.label(format!("{name} ({:+.2} % just above)", 100.0 * margin))
                        }
                        _ => ui.label("the static SWL"),
                    };
                }
                Err(e) => {
                    ui.label(RichText::new(e.to_string()).color(Color32::RED));
                }
            }
            ui.end_row();
        }
    });
}

/// The operability heat map: Hs upwards, Tp across, each cell coloured by
/// its least margin as the figure colours it, with its verdict, margin and
/// governing criterion, and every criterion on hover.
fn operability_ui(ui: &mut Ui, cells: &[Result<OperabilityCell, DesignError>]) {
    for e in cells.iter().filter_map(|c| c.as_ref().err()) {
        ui.label(RichText::new(e.to_string()).color(Color32::RED));
    }
    let ok: Vec<&OperabilityCell> = cells.iter().filter_map(|c| c.as_ref().ok()).collect();
    let distinct = |v: Vec<f64>| {
        let mut v = v;
        v.sort_by(f64::total_cmp);
        v.dedup_by(|a, b| (*a - *b).abs() < 1e-9);
        v
    };
    let tp = distinct(ok.iter().map(|c| c.tp_s).collect());
    let hs = distinct(ok.iter().map(|c| c.hs_m).collect());
    ui.strong("least margin of the criteria (< 0: fails), the one that governs named");
    egui::Grid::new("design-operability").spacing([2.0, 2.0]).show(ui, |ui| {
        for &h in hs.iter().rev() {
            ui.label(format!("Hs {h} m"));
            for &t in &tp {
                let cell = ok.iter().find(|c| (c.hs_m - h).abs() < 1e-9 && (c.tp_s - t).abs() < 1e-9);
                let Some(c) = cell else {
                    ui.label("");
                    continue;
                };
                let a = &c.assessment;
                let v = if a.failure.is_some() {
                    -1.0
                } else {
                    a.governing().map_or(f64::NAN, |g| g.margin.clamp(-1.0, 1.0))
                };
                let [r, g, b] = OPERABILITY_SCALE.rgb(v, (-1.0, 1.0));
                let text = operability_cell_text(c);
                let mut hover = format!("Hs {h} m, Tp {t} s: {}\n", if a.pass() { "pass" } else { "fail" });
                for k in &a.criteria {
                    hover.push_str(&format!(
                        "{}: {:.4e} of {:.4e}, margin {:+.3}{}\n",
                        k.name,
                        k.value,
                        k.limit,
                        k.margin,
                        if k.pass { "" } else { " (fails)" }
                    ));
                }
                if let Some((seed, m)) = &a.failure {
                    hover.push_str(&format!("seed {seed} failed: {m}"));
                }
                egui::Frame::new().fill(Color32::from_rgb(r, g, b)).show(ui, |ui| {
                    ui.set_min_size(CELL);
                    ui.centered_and_justified(|ui| {
                        ui.label(RichText::new(text).color(Color32::BLACK)).on_hover_text(hover);
                    });
                });
            }
            ui.end_row();
        }
        ui.label("");
        for &t in &tp {
            ui.label(format!("Tp {t} s"));
        }
        ui.end_row();
    });
}

/// The sizing study: the scenario's absorber and the optimum, the SWL
/// gained, and the trade-off of peak and stroke against the first
/// parameter.
fn sizing_ui(ui: &mut Ui, study: &Study) {
    let s = &study.sizing;
    let show = |e: &SizingTrial| e.describe(&s.ranges);
    egui::Grid::new("design-sizing").num_columns(2).show(ui, |ui| {
        ui.strong("scenario's absorber");
        ui.label(show(&s.original));
        ui.end_row();
        ui.strong("optimum");
        ui.label(show(&s.optimum));
        ui.end_row();
        ui.strong("SWL at the case's radius and sea");
        ui.label(match (study.swl_original_kg, study.swl_optimum_kg, study.swl_gained_kg()) {
            (Some(a), Some(b), Some(d)) => {
                format!("{} t to {} t ({:+.1} t)", tonnes(Some(a)), tonnes(Some(b)), d / 1e3)
            }
            _ => "– (the crane has no [capacity])".into(),
        });
        ui.end_row();
        ui.strong("search");
        ui.label(format!("{} parameter sets, {}", s.evaluations.len(), s.method));
        ui.end_row();
    });
    let p0 = s.ranges[0].parameter;
    let (f, unit) = p0.shown_in();
    let x_label = format!("{} ({unit})", p0.name());
    let ok: Vec<&SizingTrial> = study.trade_off.iter().filter(|e| e.hoist_peak_N.is_some()).collect();
    let marks =
        [("optimum", &s.optimum, MarkerShape::Circle), ("scenario's absorber", &s.original, MarkerShape::Cross)];
    ui.columns(2, |cols| {
        Plot::new("design-trade-off-peak")
            .height(PLOT_HEIGHT)
            .x_axis_label(x_label.clone())
            .y_axis_label("hoist rope peak (kN)")
            .legend(Legend::default().position(Corner::RightBottom))
            .show(&mut cols[0], |plot| {
                let pts: Vec<[f64; 2]> =
                    ok.iter().map(|e| [e.x[0] * f, e.hoist_peak_N.unwrap_or(f64::NAN) / 1e3]).collect();
                plot.line(Line::new("scan", PlotPoints::from(pts)).color(WORKING));
                for (label, e, shape) in marks {
                    if let Some(h) = e.hoist_peak_N {
                        plot.points(
                            Points::new(label, vec![[e.x[0] * f, h / 1e3]]).shape(shape).radius(5.0).color(LOCKED),
                        );
                    }
                }
            });
        Plot::new("design-trade-off-stroke")
            .height(PLOT_HEIGHT)
            .x_axis_label(x_label)
            .y_axis_label("peak stroke (m)")
            .legend(Legend::default().position(Corner::RightTop))
            .include_y(0.0)
            .include_y(1.6 * s.optimum.stroke_limit_m)
            .show(&mut cols[1], |plot| {
                let pts: Vec<[f64; 2]> = ok.iter().filter_map(|e| e.stroke_m.map(|v| [e.x[0] * f, v])).collect();
                plot.line(Line::new("scan", PlotPoints::from(pts)).color(WORKING));
                plot.hline(
                    HLine::new("limit Δmax − Δsafe", s.optimum.stroke_limit_m)
                        .color(STATIC)
                        .width(2.0)
                        .style(LineStyle::dashed_loose()),
                );
                for (label, e, shape) in marks {
                    if let Some(v) = e.stroke_m {
                        plot.points(Points::new(label, vec![[e.x[0] * f, v]]).shape(shape).radius(5.0).color(LOCKED));
                    }
                }
            });
    });
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lists_and_folders() {
        assert_eq!(parse_list("radii", "14, 22 ,30", false).unwrap(), [14.0, 22.0, 30.0]);
        assert_eq!(parse_list("wave heights", "0, 1", true).unwrap(), [0.0, 1.0]);
        assert!(parse_list("radii", "0, 1", false).unwrap_err().starts_with("radii: each value must be a positive"));
        assert_eq!(parse_list("radii", "14, x", false).unwrap_err(), "radii: `x` is not a number");
        assert_eq!(parse_list("radii", " ", false).unwrap_err(), "radii: give at least one value");
        assert_eq!(parse_optional("wave height", "").unwrap(), None);
        assert!(parse_optional("wave height", "-1").is_err());
        assert_eq!(
            StudyKind::LoadChart.default_folder(Path::new("examples/loadchart.toml")),
            Path::new("examples/loadchart-loadchart")
        );
        assert_eq!(StudyKind::Sizing.default_folder(Path::new("a/lc1.toml")), Path::new("a/lc1-sizing"));
    }
}
