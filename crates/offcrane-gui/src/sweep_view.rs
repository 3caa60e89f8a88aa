//! The sweep tab: a front end of `offcrane::studies::sweep` (`docs/sweeps.md`).
//! The grid is a list of axes, each a dotted key of the case file and its
//! values (`sweep::parse_axis`), checked by the library as they are typed
//! (`Sweep::new`: every grid case read by the case reader, on a thread of
//! its own so that a large grid does not hold the window; the tab waits
//! for it a moment, and shows "checking the grid" if it takes longer),
//! with the realisations per case and an output folder. The sweep reads the case
//! file as saved, so a case with unsaved edits is not run until it is
//! saved. Run prepares the folder (`Sweep::prepare`, fresh or resumed),
//! runs the jobs on a worker thread (`Sweep::run`, in parallel on rayon's
//! pool, one row appended per finished run) with progress and Cancel, and
//! ends the sweep (`Sweep::finish`: the sorted table and, with two or more
//! realisations, `statistics.csv`); the tab then shows the table read back
//! (`sweep::table::Table`), the statistics, and a plot of one result
//! column against the first axis.

use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Arc;
use std::time::{Duration, Instant, SystemTime};

use egui::{Color32, RichText, Ui};
use egui_plot::{Legend, Line, Plot, PlotPoints, Points};
use offcrane::scenario::CaseTable;
use offcrane::studies::sweep::table::plot_lines;
use offcrane::studies::sweep::table::{Table, FAILED};
use offcrane::studies::sweep::{
    parse_axis, GridAxis, MergeReport, Sweep, SweepError, SweepRequest, MANIFEST_FILE, STATISTICS_FILE, TABLE_FILE,
    TIMESERIES_DIR,
};
use offcrane::Scenario;

use crate::forms::Editor;
use crate::jobs::{Job, Waker, Worker};
use crate::tab::{Action, Tab, TabContext};
use crate::sea_view::{format_peak, peak_unit};

/// The result columns the table shows beside the grid's and the status.
pub const KEY_COLUMNS: [&str; 4] = ["hook_load_max_N", "dynamic_factor", "hoist_tension_max_N", "sa_stroke_max_m"];

/// The statistics of `statistics.csv` shown for each of [`KEY_COLUMNS`].
pub const SHOWN_STATISTICS: [&str; 4] = ["mean", "p90", "max", "gumbel_location"];

/// The probabilities of `statistics.csv` shown.
pub const PROBABILITIES: [&str; 3] =
    ["re_hit_probability", "slack_after_lift_off_probability", "no_lift_off_probability"];

/// The result columns the plot offers: the peaks whose statistics
/// `statistics.csv` gives, but for the most probable maximum (empty for a
/// run with fewer than two up-crossings).
pub const PLOT_COLUMNS: &[&str] = offcrane::studies::sweep::table::STATISTIC_COLUMNS.split_at(7).0;

/// Most realisations per case the tab takes: the grid is expanded and
/// its runs' identities computed (on a thread of their own) as it is
/// typed, and kept in memory (`offcrane sweep --realisations` takes more).
pub const MAX_REALISATIONS: usize = 10_000;

/// The label of the button that starts the sweep.
pub const RUN_SWEEP: &str = "Run the sweep";

/// The label of the button that adds an axis.
pub const ADD_AXIS: &str = "Add an axis";

/// The label of the resume checkbox.
pub const RESUME: &str = "resume";

/// The label of the keep-time-series checkbox.
pub const KEEP_TIMESERIES: &str = "keep time series";

/// The label of the button that shows a folder's sweep without running it.
pub const OPEN_FOLDER: &str = "Show the folder's sweep";

/// The label of the button that merges shard folders into the output folder.
pub const MERGE: &str = "Merge the shards into the output folder";

/// The colour of warnings.
const ORANGE: Color32 = Color32::from_rgb(180, 120, 0);

/// Most rows of the result table in view at once.
const TABLE_HEIGHT: f32 = 320.0;

/// The colours of the plot's lines, in turn.
const LINE_COLOURS: [Color32; 6] = [
    Color32::from_rgb(0, 140, 200),
    Color32::from_rgb(220, 120, 0),
    Color32::from_rgb(40, 160, 60),
    Color32::from_rgb(200, 50, 50),
    Color32::from_rgb(150, 90, 200),
    Color32::from_rgb(140, 140, 140),
];

/// The plot's height, points.
const PLOT_HEIGHT: f32 = 280.0;

/// The folder a sweep of `case_file` goes to unless another is typed:
/// `<case stem>-sweep/` beside the case file.
pub fn default_folder(case_file: &Path) -> PathBuf {
    let stem = case_file.file_stem().map(|s| s.to_string_lossy().into_owned()).unwrap_or_else(|| "case".into());
    case_file.with_file_name(format!("{stem}-sweep"))
}

/// The dotted keys of `scenario`'s case file, as `offcrane::scenario::
/// to_toml` writes it (crane inline, so its keys are under `crane.`): the
/// keys of every number, string and boolean, in order; arrays are left
/// out (a grid value is one TOML value, and values are separated by
/// commas).
pub fn case_keys(scenario: &Scenario) -> Vec<String> {
    fn walk(t: &toml::Table, at: &str, out: &mut Vec<String>) {
        for (k, v) in t {
            let p = if at.is_empty() { k.clone() } else { format!("{at}.{k}") };
            match v {
                toml::Value::Table(inner) => walk(inner, &p, out),
                toml::Value::Array(_) => {}
                _ => out.push(p),
            }
        }
    }
    let table: toml::Table = toml::from_str(&offcrane::scenario::to_toml(scenario)).unwrap_or_default();
    let mut out = Vec::new();
    walk(&table, "", &mut out);
    out
}

/// The unit a dotted key names by its suffix (`load.mass_kg`: kg), for
/// the plot's axis label; `None` for a key without one.
pub fn key_unit(key: &str) -> Option<&'static str> {
    let last = key.rsplit('.').next().unwrap_or(key);
    [
        ("_N_m", "N·m"),
        ("_m_s", "m/s"),
        ("_rad_s", "rad/s"),
        ("_kg", "kg"),
        ("_deg", "°"),
        ("_N", "N"),
        ("_m", "m"),
        ("_s", "s"),
    ]
    .into_iter()
    .find(|(suffix, _)| last.ends_with(suffix))
    .map(|(_, unit)| unit)
}

/// A result column's name with the unit the tab shows it in, e.g.
/// `hook_load_max_N (kN)` (a statistic, `hook_load_max_N.mean`, in its
/// peak's unit); the name alone for a column shown as it is written.
pub fn column_title(column: &str) -> String {
    match shown_peak(column) {
        Some(peak) => match peak_unit(peak).0 {
            "–" => column.to_owned(),
            unit => format!("{column} ({unit})"),
        },
        None => column.to_owned(),
    }
}

/// The peak a column is or is a statistic of, if the tab formats it.
fn shown_peak(column: &str) -> Option<&str> {
    let base = match column.rsplit_once('.') {
        Some((b, s)) if SHOWN_STATISTICS.contains(&s) || ["std_dev", "min", "gumbel_scale"].contains(&s) => b,
        _ => column,
    };
    PLOT_COLUMNS.iter().copied().find(|c| *c == base)
}

/// A cell as the tab shows it: a peak in its unit ([`format_peak`]: kN to
/// 2 decimals, metres and factors to 4), a probability to 3 decimals, an
/// empty cell (a missing value) as "–", anything else as written.
pub fn cell_text(column: &str, cell: &str) -> String {
    if cell.is_empty() {
        return "–".to_owned();
    }
    let number = cell.parse::<f64>();
    match (shown_peak(column), number) {
        (Some(peak), Ok(v)) => format_peak(peak, v),
        (None, Ok(v)) if PROBABILITIES.contains(&column) => format!("{v:.3}"),
        _ => cell.to_owned(),
    }
}

/// One axis as typed: its dotted key and its comma-separated values.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct AxisText {
    /// The dotted key, e.g. `load.mass_kg`.
    pub key: String,
    /// The values, e.g. `12000, 18000`.
    pub values: String,
}

impl AxisText {
    /// The axis as `offcrane sweep --grid` takes it: `KEY=V1,V2,…`.
    pub fn spec(&self) -> String {
        format!("{}={}", self.key.trim(), self.values)
    }
}

/// Why the sweep cannot be made: the library's message, and the axis or
/// field it is about (shown beside it), if any.
#[derive(Debug, Clone, PartialEq)]
pub struct Refusal {
    /// The axis the message names (by its key), if one.
    pub axis: Option<usize>,
    /// Whether it is about the realisations.
    pub realisations: bool,
    /// The library's message.
    pub message: String,
}

impl Refusal {
    /// The refusal of `e` on `axes`: beside the axis whose key it names.
    fn of(e: &SweepError, axes: &[GridAxis]) -> Refusal {
        let find = |key: &str| axes.iter().position(|a| a.key == key);
        let axis = match e {
            SweepError::Spec { spec, .. } => spec.split_once('=').and_then(|(k, _)| find(k.trim())),
            SweepError::Key { key, .. } => find(key),
            SweepError::Case { error, .. } => error
                .field
                .as_deref()
                .and_then(|f| find(f).or_else(|| axes.iter().position(|a| f.starts_with(&format!("{}.", a.key))))),
            _ => None,
        };
        Refusal { axis, realisations: matches!(e, SweepError::Realisations(_)), message: e.to_string() }
    }
}

/// What the check depends on.
#[derive(Debug, Clone, PartialEq)]
struct Inputs {
    file: PathBuf,
    modified: Option<SystemTime>,
    specs: Vec<String>,
    realisations: Option<usize>,
}

/// The library's verdict on the grid as typed.
struct Check {
    inputs: Inputs,
    /// Each axis's own message (`parse_axis`), by axis.
    axis_errors: Vec<Option<String>>,
    /// The sweep, or why there is none.
    sweep: Result<Arc<Sweep>, Refusal>,
    took: Duration,
    /// Whether this is only "being checked", while the library's check
    /// runs on its thread.
    provisional: bool,
}

impl Check {
    /// "Being checked" for `inputs`: each axis's own message, and no sweep
    /// yet.
    fn provisional(inputs: Inputs) -> Check {
        let axis_errors = inputs.specs.iter().map(|s| parse_axis(s).err().map(|e| e.to_string())).collect();
        let message = "checking the grid: every grid case is being read…".to_owned();
        let refusal = Refusal { axis: None, realisations: false, message };
        Check { inputs, axis_errors, sweep: Err(refusal), took: CHECK_WAIT, provisional: true }
    }

    /// The check of `inputs` stopped without a verdict (`error`).
    fn failed(inputs: Inputs, error: String) -> Check {
        let axis_errors = vec![None; inputs.specs.len()];
        let refusal = Refusal { axis: None, realisations: false, message: format!("the grid's check: {error}") };
        Check { inputs, axis_errors, sweep: Err(refusal), took: Duration::ZERO, provisional: false }
    }
}

/// How long the window waits for the grid's check before it shows the
/// grid as being checked and goes on.
const CHECK_WAIT: Duration = Duration::from_millis(300);

/// The library's verdict on the grid `inputs` (`realisations_text`: the
/// realisations as typed, for the message).
fn check(inputs: Inputs, realisations_text: &str) -> Check {
    let started = Instant::now();
    let parsed: Vec<Result<GridAxis, String>> =
        inputs.specs.iter().map(|s| parse_axis(s).map_err(|e| e.to_string())).collect();
    let axis_errors: Vec<Option<String>> = parsed.iter().map(|p| p.as_ref().err().cloned()).collect();
    let sweep = match (parsed.into_iter().collect::<Result<Vec<GridAxis>, String>>(), inputs.realisations) {
        (Err(_), _) => Err(Refusal {
            axis: axis_errors.iter().position(Option::is_some),
            realisations: false,
            message: "an axis is not KEY = V1, V2, …: see its message".into(),
        }),
        (Ok(_), None) => Err(Refusal {
            axis: None,
            realisations: true,
            message: format!("realisations: not a whole number: {realisations_text:?}"),
        }),
        (Ok(_), Some(r)) if r > MAX_REALISATIONS => Err(Refusal {
            axis: None,
            realisations: true,
            message: format!(
                "realisations: at most {MAX_REALISATIONS} per case here (offcrane sweep --realisations takes more), \
                 got {r}"
            ),
        }),
        (Ok(axes), Some(r)) => {
            let copy = axes.clone();
            CaseTable::read(&inputs.file)
                .map_err(SweepError::from)
                .and_then(|case| SweepRequest { axes, realisations: r }.sweep(&case, &|_, _| {}))
                .map(Arc::new)
                .map_err(|e| Refusal::of(&e, &copy))
        }
    };
    Check { inputs, axis_errors, sweep, took: started.elapsed(), provisional: false }
}

/// A finished (or cancelled) sweep.
#[derive(Debug, Clone)]
pub struct SweepResult {
    /// Its folder.
    pub dir: PathBuf,
    /// The grid's keys.
    pub keys: Vec<String>,
    /// Realisations per case.
    pub realisations: usize,
    /// Grid cases.
    pub cases: usize,
    /// Runs of the whole sweep.
    pub jobs: usize,
    /// Rows the folder held already (a resumed sweep).
    pub kept: usize,
    /// Runs this time.
    pub to_run: usize,
    /// Rows written this time.
    pub written: usize,
    /// Runs this time that failed numerically (their rows say why).
    pub failed: usize,
    /// Whether Cancel was pressed.
    pub cancelled: bool,
    /// The library's error, if the sweep could not write its table.
    pub error: Option<String>,
    /// The table read back: `Sweep::finish`'s.
    pub table: Option<Table>,
    /// `statistics.csv` read back, with two or more realisations.
    pub statistics: Option<Table>,
    /// Wall time, s.
    pub wall_s: f64,
    /// Cranes assembled.
    pub cranes: usize,
    /// Whether the folder was read, not run here (Show the folder's sweep,
    /// or a merge).
    pub opened: bool,
    /// The merge that made the folder, if one did.
    pub merged: Option<MergeReport>,
    /// Whether each run's time series was kept (in `timeseries/`).
    pub kept_timeseries: bool,
}

impl SweepResult {
    /// A sweep in `dir` that stopped without its result, for `error`.
    pub fn lost(dir: &Path, error: String) -> SweepResult {
        SweepResult {
            dir: dir.to_path_buf(),
            keys: Vec::new(),
            realisations: 0,
            cases: 0,
            jobs: 0,
            kept: 0,
            to_run: 0,
            written: 0,
            failed: 0,
            cancelled: false,
            error: Some(error),
            table: None,
            statistics: None,
            wall_s: 0.0,
            cranes: 0,
            opened: false,
            merged: None,
            kept_timeseries: false,
        }
    }

    /// The folder `dir` as written, read without running
    /// (`offcrane::studies::sweep::open`), as a result to show; `merged`: the merge
    /// that wrote it.
    pub fn opened(dir: &Path, merged: Option<MergeReport>) -> Result<SweepResult, String> {
        let f = offcrane::studies::sweep::open(dir).map_err(|e| e.to_string())?;
        let rows = f.table.rows.len();
        Ok(SweepResult {
            dir: dir.to_path_buf(),
            keys: f.keys(),
            realisations: f.manifest.realisations,
            cases: f.manifest.cases,
            jobs: f.manifest.jobs,
            kept: rows,
            to_run: 0,
            written: 0,
            failed: f.failed(),
            cancelled: false,
            error: None,
            statistics: f.statistics.clone(),
            table: Some(f.table),
            wall_s: 0.0,
            cranes: 0,
            opened: true,
            merged,
            kept_timeseries: dir.join(TIMESERIES_DIR).is_dir(),
        })
    }
}

/// A sweep running on its thread.
pub struct SweepJob {
    /// Its folder.
    pub dir: PathBuf,
    /// Runs to do (the sweep's without a row in the folder).
    pub to_run: usize,
    /// Rows the folder held already.
    pub kept: usize,
    failed: usize,
    work: Job<SweepResult, ()>,
}

impl SweepJob {
    /// Prepares `dir` for `sweep` (`Sweep::prepare`: fresh, or with
    /// `resume` the folder's complete rows kept) and runs the jobs left on
    /// a new thread (`Sweep::run` on rayon's pool, each run's time series
    /// kept with `keep_timeseries`, then `Sweep::finish`); `waker` is
    /// woken after each run and at the end. The error is the library's,
    /// if the folder cannot be prepared.
    pub fn start(
        sweep: Arc<Sweep>,
        dir: &Path,
        resume: bool,
        keep_timeseries: bool,
        waker: &Waker,
    ) -> Result<SweepJob, String> {
        let pending: Vec<usize> = sweep
            .prepare(dir, None, resume, keep_timeseries)
            .map_err(|e| e.to_string())?
            .pending
            .iter()
            .map(|j| j.index)
            .collect();
        let to_run = pending.len();
        let kept = sweep.jobs.len() - to_run;
        let folder = dir.to_path_buf();
        let work = Job::spawn("sweep", waker, move |w: &Worker<()>| {
                let started = Instant::now();
                let failures = AtomicUsize::new(0);
                let token = w.cancel_token();
                let jobs: Vec<&offcrane::studies::sweep::SweepRun> = pending.iter().map(|&i| &sweep.jobs[i]).collect();
                let ran = sweep.run(&folder, &jobs, keep_timeseries, token, &|_, f| {
                    if f {
                        failures.fetch_add(1, Ordering::Relaxed);
                        w.report(());
                    }
                    w.count_one();
                });
                let (written, error, table) = match ran {
                    Ok(n) => match sweep.finish(&folder) {
                        Ok(t) => (n, None, Some(t)),
                        Err(e) => (n, Some(e.to_string()), None),
                    },
                    Err(e) => (w.counter().load(Ordering::Relaxed), Some(e.to_string()), Table::read(&folder.join(TABLE_FILE)).ok()),
                };
                let statistics = (table.is_some() && sweep.realisations > 1)
                    .then(|| Table::read(&folder.join(STATISTICS_FILE)).ok())
                    .flatten();
                SweepResult {
                    dir: folder,
                    keys: sweep.keys(),
                    realisations: sweep.realisations,
                    cases: sweep.cases.len(),
                    jobs: sweep.jobs.len(),
                    kept,
                    to_run,
                    written,
                    failed: failures.load(Ordering::Relaxed),
                    cancelled: token.is_cancelled(),
                    error,
                    table,
                    statistics,
                    wall_s: started.elapsed().as_secs_f64(),
                    cranes: sweep.cranes.built(),
                    opened: false,
                    merged: None,
                    kept_timeseries: keep_timeseries,
                }
            })
            .map_err(|e| format!("the sweep: {e}"))?;
        Ok(SweepJob { dir: dir.to_path_buf(), to_run, kept, failed: 0, work })
    }

    /// Takes the failures reported, and the result once the sweep has
    /// ended.
    pub fn finished(&mut self) -> Option<SweepResult> {
        self.failed += self.work.reports().len();
        let dir = &self.dir;
        self.work.finished(|e| SweepResult::lost(dir, e))
    }

    /// Runs finished so far.
    pub fn done(&self) -> usize {
        self.work.done()
    }

    /// Runs finished so far that failed numerically (as of the last
    /// [`SweepJob::finished`]).
    pub fn failed(&self) -> usize {
        self.failed
    }

    /// Asks the runs to stop (each within one integration step); the
    /// folder keeps the rows of the runs finished.
    pub fn cancel(&self) {
        self.work.cancel();
    }

    /// Whether Cancel was pressed.
    pub fn is_cancelled(&self) -> bool {
        self.work.is_cancelled()
    }

    /// The estimated time left, s: the mean time per finished run so far
    /// times the runs left (over the threads the runs share).
    pub fn eta_s(&self) -> Option<f64> {
        let done = self.done();
        (done > 0).then(|| self.work.elapsed_s() / done as f64 * (self.to_run - done) as f64)
    }
}

/// The line that says whether the `study` (`sweep`, `study`) reads the
/// case being edited from its file: the case's errors (red), its unsaved
/// edits with "Save the case" (orange), or that it reads the file as
/// saved. Returns whether "Save the case" was clicked.
pub fn case_file_ui(ui: &mut Ui, editor: &Editor, study: &str) -> bool {
    let mut save = false;
    match editor.file_problem(study) {
        Some(p) => {
            ui.horizontal_wrapped(|ui| {
                let red = editor.problem().is_some();
                ui.label(RichText::new(&p).color(if red { Color32::RED } else { ORANGE }));
                if !red && ui.button("Save the case").on_hover_text("as File > Save: write the case file").clicked() {
                    save = true;
                }
            });
        }
        None => {
            let study = if study == "sweep" { "The sweep" } else { "The study" };
            ui.label(format!("{study} reads the case file {} (as saved).", editor.file.display()));
        }
    }
    save
}

/// What the sweep tab remembers.
pub struct SweepView {
    /// The axes as typed.
    pub axes: Vec<AxisText>,
    /// The text of the realisations field.
    pub realisations_text: String,
    /// The output folder as typed.
    pub folder_text: String,
    /// Continue the sweep in the folder.
    pub resume: bool,
    /// Keep each run's time series (`--keep-timeseries`).
    pub keep_timeseries: bool,
    /// The shard folders to merge, one a line.
    pub shards_text: String,
    /// Why the last Show or Merge failed (the library's message).
    pub folder_error: Option<String>,
    /// The sweep running.
    pub job: Option<SweepJob>,
    /// The last sweep's results.
    pub result: Option<SweepResult>,
    /// Why the last Run did not start (the library's message).
    pub start_error: Option<String>,
    /// The result column plotted.
    pub plot_column: String,
    /// The case file whose default folder `folder_text` was given.
    folder_for: Option<PathBuf>,
    check: Option<Check>,
    /// A check still running on its thread (a large grid), with its inputs.
    pending: Option<(Inputs, Job<Check>)>,
    keys: Option<(Scenario, Vec<String>)>,
}

impl Default for SweepView {
    fn default() -> Self {
        SweepView {
            axes: Vec::new(),
            realisations_text: "1".into(),
            folder_text: String::new(),
            resume: false,
            keep_timeseries: false,
            shards_text: String::new(),
            folder_error: None,
            job: None,
            result: None,
            start_error: None,
            plot_column: KEY_COLUMNS[0].into(),
            folder_for: None,
            check: None,
            pending: None,
            keys: None,
        }
    }
}

impl Tab for SweepView {
    fn title(&self) -> &'static str {
        "Sweep"
    }

    fn poll(&mut self) {
        SweepView::poll(self);
    }

    fn busy(&self) -> bool {
        // A check's end is seen at a later frame.
        self.running() || self.checking()
    }

    fn ui(&mut self, ui: &mut Ui, cx: &mut TabContext<'_>) {
        SweepView::ui(self, ui, cx);
    }
}

impl SweepView {
    /// Takes the sweep's results if they have arrived; after Cancel,
    /// "resume" is ticked, so that Run continues the sweep.
    pub fn poll(&mut self) {
        let Some(job) = &mut self.job else { return };
        if let Some(r) = job.finished() {
            if r.cancelled {
                self.resume = true;
            }
            self.result = Some(r);
            self.job = None;
        }
    }

    /// Whether a sweep is running.
    pub fn running(&self) -> bool {
        self.job.is_some()
    }

    /// The table of the last sweep, as read back from its folder.
    pub fn table(&self) -> Option<&Table> {
        self.result.as_ref().and_then(|r| r.table.as_ref())
    }

    /// The statistics of the last sweep (`statistics.csv`), with two or
    /// more realisations.
    pub fn statistics(&self) -> Option<&Table> {
        self.result.as_ref().and_then(|r| r.statistics.as_ref())
    }

    /// The realisations per case in their field, if a whole number.
    pub fn realisations(&self, editor: &Editor) -> Option<usize> {
        if !self.has_sea(editor) {
            return Some(1);
        }
        self.realisations_text.trim().parse().ok()
    }

    fn has_sea(&self, editor: &Editor) -> bool {
        editor.get("sea").is_some()
    }

    /// The output folder.
    pub fn folder(&self) -> PathBuf {
        PathBuf::from(self.folder_text.trim())
    }

    /// The sweep of the grid as typed over the editor's case file, checked
    /// by the library (again when an axis, the realisations or the case
    /// file change); the library's refusal otherwise.
    pub fn sweep(&mut self, editor: &Editor) -> Result<Arc<Sweep>, Refusal> {
        self.checked(editor).sweep.clone()
    }

    /// Each axis's own message, if its text is not an axis.
    pub fn axis_errors(&mut self, editor: &Editor) -> Vec<Option<String>> {
        self.checked(editor).axis_errors.clone()
    }

    /// Whether the grid's check is still running on its thread.
    pub fn checking(&self) -> bool {
        self.pending.is_some()
    }

    fn checked(&mut self, editor: &Editor) -> &Check {
        let inputs = Inputs {
            file: editor.file.clone(),
            modified: std::fs::metadata(&editor.file).and_then(|m| m.modified()).ok(),
            specs: self.axes.iter().map(AxisText::spec).collect(),
            realisations: self.realisations(editor),
        };
        // The check on its thread: its verdict once it has ended (kept if it
        // is of the inputs as typed now); while it runs, a check of newer
        // inputs waits for its end, so that typing into a large grid runs
        // one check at a time.
        let mut busy = false;
        if let Some((of, job)) = &mut self.pending {
            let of = of.clone();
            match job.finished(|e| Check::failed(of.clone(), e)) {
                Some(c) => {
                    if of == inputs {
                        self.check = Some(c);
                    }
                    self.pending = None;
                }
                None => busy = true,
            }
        }
        let stale = self.check.as_ref().is_none_or(|c| c.inputs != inputs || c.provisional);
        if stale && busy {
            self.check = Some(Check::provisional(inputs));
        } else if stale {
            // Sweep::new reads every grid case and hashes every run: on its
            // own thread, waited for a moment (a small grid is checked by
            // then, as if in line), else shown as being checked.
            let text = self.realisations_text.trim().to_owned();
            let of = inputs.clone();
            match Job::spawn("sweep-check", &Waker::default(), move |_: &Worker<()>| check(of, &text)) {
                Ok(mut job) => match job.wait(CHECK_WAIT, |e| Check::failed(inputs.clone(), e)) {
                    Some(c) => self.check = Some(c),
                    None => {
                        self.check = Some(Check::provisional(inputs.clone()));
                        self.pending = Some((inputs, job));
                    }
                },
                Err(_) => self.check = Some(check(inputs, self.realisations_text.trim())),
            }
        }
        self.check.as_ref().expect("just checked")
    }

    /// Why Run is disabled, if it is.
    pub fn run_problem(&mut self, editor: Option<&Editor>) -> Option<String> {
        let Some(editor) = editor else { return Some("no scenario open".into()) };
        if self.job.is_some() {
            return Some("a sweep is running".into());
        }
        if let Some(p) = editor.file_problem("sweep") {
            return Some(p);
        }
        if let Err(r) = self.sweep(editor) {
            return Some(r.message);
        }
        let folder = self.folder();
        if folder.as_os_str().is_empty() {
            return Some("give an output folder".into());
        }
        if folder.join(TABLE_FILE).exists() && !self.resume {
            return Some(format!(
                "{} exists: tick \"{RESUME}\" to continue that sweep, or give another folder",
                folder.join(TABLE_FILE).display()
            ));
        }
        None
    }

    /// Starts the sweep, if Run is enabled; the library's message if the
    /// folder cannot be prepared.
    pub fn start(&mut self, editor: Option<&Editor>, waker: &Waker) -> bool {
        if self.run_problem(editor).is_some() {
            return false;
        }
        let Some(editor) = editor else { return false };
        let Ok(sweep) = self.sweep(editor) else { return false };
        match SweepJob::start(sweep, &self.folder(), self.resume, self.keep_timeseries, waker) {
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

    /// Shows the sweep in the output folder without running it (a sweep
    /// run elsewhere, on a cluster, or cancelled); the library's message
    /// if the folder holds none.
    pub fn open_folder(&mut self) -> bool {
        if self.job.is_some() {
            return false;
        }
        match SweepResult::opened(&self.folder(), None) {
            Ok(r) => {
                self.result = Some(r);
                self.folder_error = None;
                true
            }
            Err(e) => {
                self.folder_error = Some(e);
                false
            }
        }
    }

    /// The shard folders typed, one a line (blank lines skipped).
    pub fn shards(&self) -> Vec<PathBuf> {
        self.shards_text.lines().map(str::trim).filter(|l| !l.is_empty()).map(PathBuf::from).collect()
    }

    /// Merges the shard folders into the output folder
    /// (`offcrane::studies::sweep::merge`, as `offcrane merge`) and shows the
    /// merged sweep; the library's message if they are not one sweep.
    pub fn merge_shards(&mut self) -> bool {
        if self.job.is_some() {
            return false;
        }
        let shards = self.shards();
        if shards.is_empty() {
            self.folder_error = Some("give the shard folders to merge, one a line".into());
            return false;
        }
        let out = self.folder();
        match offcrane::studies::sweep::merge(&shards, &out).map_err(|e| e.to_string()) {
            Ok(report) => match SweepResult::opened(&out, Some(report)) {
                Ok(r) => {
                    self.result = Some(r);
                    self.folder_error = None;
                    true
                }
                Err(e) => {
                    self.folder_error = Some(e);
                    false
                }
            },
            Err(e) => {
                self.folder_error = Some(e);
                false
            }
        }
    }

    /// The offered keys of the edited case (computed again when it changes).
    fn keys_of(&mut self, scenario: Option<&Scenario>) -> Vec<String> {
        let Some(s) = scenario else { return self.keys.as_ref().map(|(_, k)| k.clone()).unwrap_or_default() };
        if self.keys.as_ref().is_none_or(|(of, _)| of != s) {
            self.keys = Some((s.clone(), case_keys(s)));
        }
        self.keys.as_ref().map(|(_, k)| k.clone()).unwrap_or_default()
    }

    /// The tab; "Save the case" asks the window to save it.
    pub fn ui(&mut self, ui: &mut Ui, cx: &mut TabContext<'_>) {
        let Some(editor) = cx.editor() else {
            ui.label("No scenario open: File > Open…, or File > Examples.");
            return;
        };
        if self.folder_for.as_deref() != Some(editor.file.as_path()) {
            let old = self.folder_for.as_deref().map(default_folder);
            if self.folder_text.trim().is_empty() || old.is_some_and(|o| self.folder() == o) {
                self.folder_text = default_folder(&editor.file).display().to_string();
            }
            self.folder_for = Some(editor.file.clone());
        }
        let mut save = false;
        egui::ScrollArea::vertical().id_salt("sweep-scroll").show(ui, |ui| {
            ui.heading("Sweep: a grid of cases");
            ui.label(
                "Every combination of the axes' values (the last axis varying fastest), each grid case the case \
                 file with its values set, read and checked by the library; each case in its realisations. The \
                 runs go in parallel on a worker thread into the folder's sweep.csv, as offcrane sweep writes it \
                 (docs/sweeps.md).",
            );
            ui.add_space(4.0);
            save = case_file_ui(ui, editor, "sweep");
            ui.add_space(4.0);
            self.grid_ui(ui, editor);
            ui.add_space(4.0);
            self.run_ui(ui, editor, cx.waker);
            ui.separator();
            self.result_ui(ui);
        });
        if save {
            cx.ask(Action::SaveCase);
        }
    }

    fn grid_ui(&mut self, ui: &mut Ui, editor: &Editor) {
        let keys = self.keys_of(editor.scenario());
        let errors = self.axis_errors(editor);
        let refusal = self.sweep(editor).err();
        ui.strong("Axes");
        let mut remove = None;
        for (i, axis) in self.axes.iter_mut().enumerate() {
            let n = i + 1;
            ui.horizontal(|ui| {
                ui.label(format!("axis {n}"));
                ui.add(egui::TextEdit::singleline(&mut axis.key).desired_width(260.0).hint_text("dotted key"))
                    .on_hover_text(format!(
                        "axis {n} key\na key of the case file by its dotted path, as docs/scenario.md names it \
                         (sea.hs_m, load.mass_kg, shock_absorber, crane.shock_absorber.s1_N)"
                    ));
                key_menu(ui, i, &keys, &mut axis.key);
                ui.label("=");
                ui.add(egui::TextEdit::singleline(&mut axis.values).desired_width(260.0).hint_text("V1, V2, …"))
                    .on_hover_text(format!(
                        "axis {n} values\ncomma-separated TOML values (numbers, true or false, quoted strings) or \
                         bare words"
                    ));
                if ui.button("Remove").on_hover_text(format!("remove axis {n}")).clicked() {
                    remove = Some(i);
                }
            });
            // Its own message, else the library's refusal of the grid if
            // it names this axis's key.
            let message = errors.get(i).cloned().flatten().or_else(|| {
                refusal
                    .as_ref()
                    .filter(|r| r.axis == Some(i) && errors.iter().all(Option::is_none))
                    .map(|r| r.message.clone())
            });
            if let Some(m) = message {
                ui.label(RichText::new(m).color(Color32::RED));
            }
        }
        if let Some(i) = remove {
            self.axes.remove(i);
        }
        if ui.button(ADD_AXIS).on_hover_text("one more key with its values").clicked() {
            self.axes.push(AxisText::default());
        }
        if self.has_sea(editor) {
            ui.horizontal(|ui| {
                ui.label("realisations per case");
                ui.add(egui::TextEdit::singleline(&mut self.realisations_text).desired_width(60.0)).on_hover_text(
                    "realisations per case\neach grid case runs with the seeds of its sea state from sea.seed \
                     upwards (a wave record's consecutive windows)",
                );
                if let Some(r) = refusal.as_ref().filter(|r| r.realisations) {
                    ui.label(RichText::new(&r.message).color(Color32::RED));
                }
            });
        } else {
            ui.label("One run per grid case: the case has no [sea], so realisations would all be the same run.");
        }
        ui.horizontal(|ui| {
            ui.label("output folder");
            ui.add(egui::TextEdit::singleline(&mut self.folder_text).desired_width(480.0)).on_hover_text(
                "output folder\nsweep.csv, sweep.json and (with two or more realisations) statistics.csv go here",
            );
            ui.checkbox(&mut self.resume, RESUME).on_hover_text(
                "continue the sweep in the folder: its complete rows are kept and only the runs without a row run \
                 (the folder's sweep.json must describe the same sweep)",
            );
            ui.checkbox(&mut self.keep_timeseries, KEEP_TIMESERIES).on_hover_text(format!(
                "write each run's time series into the folder's {TIMESERIES_DIR}/ (case-CCCCC-rRRRR.csv), as \
                 offcrane run writes timeseries.csv; without it only the summaries are kept"
            ));
        });
        ui.horizontal(|ui| {
            let has = self.folder().join(MANIFEST_FILE).exists();
            let r = ui.add_enabled(has && self.job.is_none(), egui::Button::new(OPEN_FOLDER));
            let r = if has {
                r.on_hover_text("read the folder's sweep.csv (and statistics.csv) without running anything")
            } else {
                r.on_disabled_hover_text(format!("the output folder holds no {MANIFEST_FILE}"))
            };
            if r.clicked() {
                self.open_folder();
            }
        });
        egui::CollapsingHeader::new("Merge shards").id_salt("sweep-merge").show(ui, |ui| {
            ui.label(
                "Folders of one sweep run in shards (offcrane sweep --shard I/N, e.g. a Slurm job array), one a \
                 line: merged into the output folder as one machine would have written it (offcrane merge).",
            );
            ui.add(egui::TextEdit::multiline(&mut self.shards_text).desired_rows(3).desired_width(480.0))
                .on_hover_text("shard folders\none folder a line");
            let r = ui.add_enabled(self.job.is_none(), egui::Button::new(MERGE));
            if r.on_hover_text("offcrane merge SHARDS… --out the output folder, then show it").clicked() {
                self.merge_shards();
            }
        });
        if let Some(e) = &self.folder_error {
            ui.label(RichText::new(e).color(Color32::RED));
        }
        let took = self.check.as_ref().map_or(Duration::ZERO, |c| c.took);
        match self.sweep(editor) {
            Ok(s) => {
                let plural = |n: usize, one: &str, many: &str| format!("{n} {}", if n == 1 { one } else { many });
                ui.label(
                    RichText::new(format!(
                        "{} × {} = {}",
                        plural(s.cases.len(), "case", "cases"),
                        plural(s.realisations, "realisation", "realisations"),
                        plural(s.jobs.len(), "run", "runs")
                    ))
                    .strong(),
                )
                .on_hover_text(format!("Sweep::new checked every grid case in {:.1} ms", took.as_secs_f64() * 1e3));
                let warnings: usize = s.cases.iter().map(|c| c.warnings.len()).sum();
                if let Some(c) = s.cases.iter().find(|c| !c.warnings.is_empty()) {
                    ui.label(
                        RichText::new(format!(
                            "{warnings} warnings of the reader; grid case {} ({}): {}",
                            c.index,
                            c.label(),
                            c.warnings[0]
                        ))
                        .color(ORANGE),
                    );
                }
            }
            Err(r) if r.axis.is_none() && !r.realisations => {
                ui.label(RichText::new(r.message).color(Color32::RED));
            }
            Err(_) => {}
        }
    }

    fn run_ui(&mut self, ui: &mut Ui, editor: &Editor, waker: &Waker) {
        ui.horizontal(|ui| match &self.job {
            Some(job) => {
                let (done, failed) = (job.done(), job.failed());
                let frac = done as f32 / job.to_run.max(1) as f32;
                let eta = job.eta_s().map_or("–".to_owned(), |s| format!("{s:.0} s"));
                let kept = if job.kept > 0 { format!(" ({} kept from the folder)", job.kept) } else { String::new() };
                let text = if job.is_cancelled() {
                    format!("cancelling: {done} / {} runs done{kept}", job.to_run)
                } else {
                    format!("{done} / {} runs done{kept}, {failed} failed, ETA {eta}", job.to_run)
                };
                ui.add(egui::ProgressBar::new(frac).desired_width(420.0).text(text));
                if ui
                    .button("Cancel")
                    .on_hover_text("stop the runs; the folder keeps the rows of those finished")
                    .clicked()
                {
                    job.cancel();
                }
            }
            None => {
                let problem = self.run_problem(Some(editor));
                let r = ui.add_enabled(problem.is_none(), egui::Button::new(RUN_SWEEP));
                let r = match &problem {
                    Some(p) => r.on_disabled_hover_text(format!("disabled: {p}")),
                    None => r.on_hover_text("prepare the folder and run the sweep on a worker thread"),
                };
                if r.clicked() {
                    self.start(Some(editor), waker);
                }
                if let Some(p) = problem.filter(|p| p.contains(TABLE_FILE)) {
                    ui.label(RichText::new(p).color(ORANGE));
                }
            }
        });
        if let Some(e) = &self.start_error {
            ui.label(RichText::new(e).color(Color32::RED));
        }
    }

    fn result_ui(&mut self, ui: &mut Ui) {
        let SweepView { result, plot_column, .. } = self;
        let Some(r) = result.as_ref() else {
            ui.label("No sweep has run in this window.");
            return;
        };
        let dir = r.dir.display();
        if let Some(e) = &r.error {
            ui.label(RichText::new(format!("the sweep stopped: {e}")).color(Color32::RED));
        }
        let rows = r.table.as_ref().map_or(0, |t| t.rows.len());
        if r.cancelled {
            ui.label(
                RichText::new(format!(
                    "Cancelled after {} of {} runs: {dir}/{TABLE_FILE} holds the {rows} complete rows of the sweep's \
                     {}. --resume continues: \"{RESUME}\" is ticked, Run the sweep runs the rest.",
                    r.written, r.to_run, r.jobs
                ))
                .color(ORANGE),
            );
        } else if r.opened {
            let merged = match &r.merged {
                Some(m) => format!(
                    "Merged {} rows ({} taken twice, {} runs of the sweep without a row) into {dir}. ",
                    m.rows,
                    m.duplicates,
                    m.missing()
                ),
                None => String::new(),
            };
            let series = if r.kept_timeseries { format!(", time series in {TIMESERIES_DIR}/") } else { String::new() };
            let missing = r.jobs.saturating_sub(rows);
            let text = format!(
                "{merged}Read from {dir}/{TABLE_FILE}, not run here: {rows} rows of the sweep's {} runs ({} failed){series}",
                r.jobs, r.failed
            );
            ui.label(if missing > 0 {
                RichText::new(format!("{text}; {missing} runs have no row yet (\"{RESUME}\" runs them)")).color(ORANGE)
            } else {
                RichText::new(text)
            });
        } else if r.error.is_none() {
            let kept = if r.kept > 0 { format!(", {} kept from the folder", r.kept) } else { String::new() };
            let stats = if r.statistics.is_some() { format!(" and {STATISTICS_FILE}") } else { String::new() };
            let stats = if r.kept_timeseries { format!("{stats}, time series in {TIMESERIES_DIR}/") } else { stats };
            ui.label(format!(
                "{} runs ({} failed{kept}): {rows} rows in {dir}/{TABLE_FILE}{stats}",
                r.written, r.failed
            ))
            .on_hover_text(format!("{:.1} s of wall time, {} cranes assembled", r.wall_s, r.cranes));
        }
        let (Some(table), keys, realisations) = (&r.table, &r.keys, r.realisations) else { return };
        let mut columns: Vec<String> = vec!["grid_case".into()];
        if realisations > 1 {
            columns.extend(["realisation".into(), "seed".into()]);
        }
        columns.extend(keys.iter().cloned());
        columns.push("status".into());
        columns.extend(KEY_COLUMNS.iter().map(|c| c.to_string()));
        ui.strong(format!("{TABLE_FILE}: {} rows", table.rows.len()));
        table_ui(ui, "sweep-table", table, &columns, true);
        if let Some(stats) = &r.statistics {
            ui.add_space(8.0);
            ui.strong(format!("{STATISTICS_FILE}: over the realisations of each case"));
            let mut columns: Vec<String> = vec!["grid_case".into()];
            columns.extend(keys.iter().cloned());
            columns.extend(["attempts", "failed"].map(String::from));
            columns.extend(PROBABILITIES.map(String::from));
            for c in KEY_COLUMNS {
                columns.extend(SHOWN_STATISTICS.iter().map(|s| format!("{c}.{s}")));
            }
            table_ui(ui, "sweep-statistics", stats, &columns, false);
        }
        if !keys.is_empty() && !table.rows.is_empty() {
            ui.add_space(8.0);
            plot_ui(ui, plot_column, table, keys, realisations);
        }
    }
}

/// The plot of the result column `plot_column` (chosen in its menu)
/// against the first axis, a line per value of the second.
fn plot_ui(ui: &mut Ui, plot_column: &mut String, table: &Table, keys: &[String], realisations: usize) {
    ui.horizontal(|ui| {
        ui.strong("Plot");
        egui::ComboBox::from_id_salt("sweep-plot-column").selected_text(&*plot_column).show_ui(ui, |ui| {
            for &c in PLOT_COLUMNS {
                ui.selectable_value(&mut *plot_column, c.to_owned(), c);
            }
        });
        let by = keys.get(1).map(|k| format!(", a line per {k}")).unwrap_or_default();
        let mean = if realisations > 1 { format!(" (mean of the {realisations} realisations)") } else { String::new() };
        ui.label(format!("against {}{by}{mean}", keys[0]));
    });
    let lines = plot_lines(table, keys, &*plot_column);
    let (unit, factor, _) = peak_unit(&*plot_column);
    let y_label = if unit == "–" { plot_column.clone() } else { format!("{} ({unit})", *plot_column) };
    let x_label = match key_unit(&keys[0]) {
        Some(u) => format!("{} ({u})", keys[0]),
        None => keys[0].clone(),
    };
    let Some(lines) = lines else {
        ui.label("Nothing to plot: no run of the table has this column.");
        return;
    };
    let names = lines.x_names.clone();
    let mut plot = Plot::new("sweep-plot")
        .height(PLOT_HEIGHT)
        .x_axis_label(x_label)
        .y_axis_label(y_label)
        .legend(Legend::default());
    if let Some(names) = names {
        plot = plot.x_axis_formatter(move |mark, _| {
            let i = mark.value.round();
            if (mark.value - i).abs() < 1e-9 && i >= 0.0 {
                names.get(i as usize).cloned().unwrap_or_default()
            } else {
                String::new()
            }
        });
    }
    plot.show(ui, |plot| {
        for (k, (name, pts)) in lines.lines.iter().enumerate() {
            let pts: Vec<[f64; 2]> = pts.iter().map(|[x, y]| [*x, y * factor]).collect();
            // The line and its points in one colour, under one legend entry.
            let colour = LINE_COLOURS[k % LINE_COLOURS.len()];
            plot.line(Line::new(name.as_str(), PlotPoints::from(pts.clone())).color(colour));
            plot.points(Points::new(name.as_str(), pts).radius(3.0).color(colour));
        }
    });
}

/// The menu of the case's keys beside an axis's key field: those that
/// contain the text typed (all, if none does).
fn key_menu(ui: &mut Ui, i: usize, keys: &[String], key: &mut String) {
    let typed = key.trim().to_owned();
    let matching: Vec<&String> = keys.iter().filter(|k| typed.is_empty() || k.contains(&typed)).collect();
    let shown: Vec<&String> = if matching.is_empty() { keys.iter().collect() } else { matching };
    egui::ComboBox::from_id_salt(("sweep-key", i)).selected_text("keys").width(60.0).show_ui(ui, |ui| {
        egui::ScrollArea::vertical().max_height(320.0).show(ui, |ui| {
            for k in shown {
                if ui.selectable_label(*key == *k, k.as_str()).clicked() {
                    *key = k.clone();
                }
            }
        });
    });
}

/// A table's `columns` (those it has) in a grid that scrolls both ways,
/// only the rows in view drawn; the header stays at the top. A failed
/// run's status is red, its message on hover; every cell's text as
/// written is on hover.
fn table_ui(ui: &mut Ui, id: &str, table: &Table, columns: &[String], status: bool) {
    let cols: Vec<(usize, &String)> = columns.iter().filter_map(|c| table.column(c).map(|i| (i, c))).collect();
    let error_col = table.column("error");
    let status_col = table.column("status");
    let row_height = ui.spacing().interact_size.y;
    let n = table.rows.len();
    egui::ScrollArea::both().id_salt(id).max_height(TABLE_HEIGHT).auto_shrink([false, true]).show_rows(
        ui,
        row_height,
        n + 1,
        |ui, range| {
            egui::Grid::new((id, "grid")).striped(true).min_row_height(row_height).show(ui, |ui| {
                for (_, name) in &cols {
                    ui.strong(column_title(name));
                }
                ui.end_row();
                let first = range.start.min(n);
                for r in &table.rows[first..range.end.saturating_sub(1).clamp(first, n)] {
                    for (i, name) in &cols {
                        let cell = &r.cells[*i];
                        let text = cell_text(name, cell);
                        let failed = status && Some(*i) == status_col && cell == FAILED;
                        if failed {
                            let why = error_col.map(|e| r.cells[e].clone()).unwrap_or_default();
                            ui.label(RichText::new(text).color(Color32::RED)).on_hover_text(why);
                        } else if text != *cell {
                            ui.label(text).on_hover_text(cell.as_str());
                        } else {
                            ui.label(text);
                        }
                    }
                    ui.end_row();
                }
            });
        },
    );
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cells_columns_units_and_folders() {
        assert_eq!(cell_text("hook_load_max_N", "212345.6"), "212.35");
        assert_eq!(cell_text("hook_load_max_N.mean", "212345.6"), "212.35");
        assert_eq!(cell_text("dynamic_factor", "1.234567"), "1.2346");
        assert_eq!(cell_text("re_hit_probability", "0.25"), "0.250");
        assert_eq!(cell_text("load.mass_kg", "12000"), "12000");
        assert_eq!(cell_text("sa_stroke_max_m", ""), "–");
        assert_eq!(column_title("hook_load_max_N"), "hook_load_max_N (kN)");
        assert_eq!(column_title("sa_stroke_max_m.p90"), "sa_stroke_max_m.p90 (m)");
        assert_eq!(column_title("dynamic_factor"), "dynamic_factor");
        assert_eq!(column_title("status"), "status");
        assert_eq!(key_unit("load.mass_kg"), Some("kg"));
        assert_eq!(key_unit("sea.hs_m"), Some("m"));
        assert_eq!(key_unit("hoist.hook_speed_m_s"), Some("m/s"));
        assert_eq!(key_unit("shock_absorber"), None);
        assert_eq!(default_folder(Path::new("examples/lc2.toml")), Path::new("examples/lc2-sweep"));
        assert_eq!(AxisText { key: " load.mass_kg ".into(), values: "1, 2".into() }.spec(), "load.mass_kg=1, 2");
    }

    #[test]
    fn the_case_keys_are_its_dotted_leaves() {
        let p = crate::app::examples_dir().join("lc2.toml");
        let s = offcrane::load_scenario(&p).unwrap().scenario;
        let keys = case_keys(&s);
        for k in ["load.mass_kg", "shock_absorber", "run.t_end_s", "crane.shock_absorber.s1_N"] {
            assert!(keys.iter().any(|x| x == k), "{k} in {keys:?}");
        }
        assert!(!keys.iter().any(|k| k == "vessel.rest_position_m"), "arrays are left out");
    }
}
