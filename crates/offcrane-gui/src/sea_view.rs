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

/// The number of realisations offered.
pub const DEFAULT_REALISATIONS: usize = 20;

/// The preview's output interval, s (longer for long runs, see
/// [`MAX_PREVIEW_ROWS`]).
pub const PREVIEW_INTERVAL: f64 = 0.05;

/// Most rows of a preview.
pub const MAX_PREVIEW_ROWS: f64 = 2000.0;

/// The header of the standards' section.
pub const STANDARDS_HEADER: &str = "The standards at the sea state's Hs";

/// The note above the standards' figures of a crane on a floating base.
pub const FLOATING_STANDARDS: &str = "the crane base floats ([base.raos]): its boom tip velocity V_C is 2σ of the \
     tip's vertical velocity from the base's RAOs in this sea (offcrane's reading of EN 13852-1, docs/standards.md)";

/// The colour of warnings.
const ORANGE: Color32 = Color32::from_rgb(180, 120, 0);

/// The label of the checkbox that adds and removes `[base.raos]`.
pub const FLOATING_BASE: &str = "Crane stands on a floating installation";

/// The shipped supply vessel's RAO table, in `examples/`.
pub const SHIPPED_RAO_FILE: &str = "supply-vessel-80m.rao.csv";

/// The preview interval for a run of `t_end` s.
pub fn preview_interval(t_end: f64) -> f64 {
    PREVIEW_INTERVAL.max(t_end / MAX_PREVIEW_ROWS)
}

/// The `[sea]` table of LC-5 (`examples/lc5-sea.toml`): JONSWAP Hs 2.5 m,
/// Tp 8 s, γ 3.3, waves 30° off the bow, 200 components, seed 1.
pub fn lc5_sea() -> Table {
    let mut t = Table::new();
    t.insert("spectrum".into(), Value::String("jonswap".into()));
    t.insert("hs_m".into(), Value::Float(2.5));
    t.insert("tp_s".into(), Value::Float(8.0));
    t.insert("gamma".into(), Value::Float(3.3));
    t.insert("heading_deg".into(), Value::Float(150.0));
    t.insert("components".into(), Value::Integer(200));
    t.insert("discretisation".into(), Value::String("equal_energy".into()));
    t.insert("seed".into(), Value::Integer(1));
    t
}

/// The shipped RAO table as a case file in the folder of `case_file` names
/// it: by its name beside the shipped examples, else by its absolute path.
pub fn shipped_rao_file(case_file: &Path) -> String {
    let shipped = crate::examples::examples_dir().join(SHIPPED_RAO_FILE);
    let shipped = shipped.canonicalize().unwrap_or(shipped);
    let dir = match case_file.parent() {
        Some(d) if !d.as_os_str().is_empty() => d.to_owned(),
        _ => PathBuf::from("."),
    };
    if dir.canonicalize().ok().as_deref() == shipped.parent() {
        SHIPPED_RAO_FILE.to_owned()
    } else {
        shipped.display().to_string()
    }
}

/// The `[vessel.raos]` table of LC-5 for a case file at `case_file`: the
/// shipped supply vessel, its RAO origin midships on the waterline, 20 m
/// forward of and 2.5 m below the landing spot.
pub fn lc5_raos(case_file: &Path) -> Table {
    let mut t = Table::new();
    t.insert("file".into(), Value::String(shipped_rao_file(case_file)));
    t.insert("format".into(), Value::String("csv".into()));
    t.insert("phase".into(), Value::String("lead".into()));
    t.insert("heading".into(), Value::String("going_to".into()));
    t.insert("origin_m".into(), Value::Array(vec![Value::Float(20.0), Value::Float(0.0), Value::Float(-2.5)]));
    t
}

/// The edits that give the case a sea state: LC-5's `[sea]` and
/// `[vessel.raos]`, and the vessel's own series and drift velocity
/// removed (the library refuses them beside RAOs).
pub fn add_sea_edits(editor: &Editor) -> Vec<Edit> {
    let mut edits = Vec::new();
    for k in excitation::COORDINATES.iter().map(|k| format!("vessel.{k}")).chain(["vessel.velocity_m_s".to_owned()]) {
        if editor.get(&k).is_some() {
            edits.push(Edit::Remove(k));
        }
    }
    edits.push(Edit::Set("vessel.raos".into(), Value::Table(lc5_raos(&editor.file))));
    edits.push(Edit::Set("sea".into(), Value::Table(lc5_sea())));
    edits
}

/// A number of the edited table (an integer or a float), if present.
fn number_at(editor: &Editor, path: &str) -> Option<f64> {
    match editor.get(path)? {
        Value::Float(f) => Some(*f),
        Value::Integer(i) => Some(*i as f64),
        _ => None,
    }
}

/// The height of the RAO origin of a floating crane base below its
/// frame {A} (the pedestal foot), m, for the case being edited: the base's
/// RAO origin on the same still waterline as the supply vessel's, that is
/// `vessel.rest_position_m` z + `vessel.raos.origin_m` z −
/// `base.rest_position_m` z (22.5 m below in LC-5, whose vessel rests at
/// z = −20 m with its RAO origin 2.5 m below that); a key left out counts
/// as 0.
pub fn floating_base_origin_z(editor: &Editor) -> f64 {
    let z = |path: &str| number_at(editor, path).unwrap_or(0.0);
    z("vessel.rest_position_m[2]") + z("vessel.raos.origin_m[2]") - z("base.rest_position_m[2]")
}

/// The `[base.raos]` table for a crane standing on a floating
/// installation: the shipped supply vessel's RAO table (named as the case
/// file's folder needs, [`shipped_rao_file`]) in the library's CSV
/// conventions, its RAO origin (midships on the waterline) straight below
/// the pedestal foot, on the supply vessel's still waterline
/// ([`floating_base_origin_z`]).
pub fn floating_base_raos(editor: &Editor) -> Table {
    let mut t = lc5_raos(&editor.file);
    let origin = [0.0, 0.0, floating_base_origin_z(editor)];
    t.insert("origin_m".into(), Value::Array(origin.map(Value::Float).to_vec()));
    t
}

/// The edits that stand the crane on a floating installation: the base's
/// own series and a drift velocity other than zero removed (the library
/// refuses them beside RAOs) and [`floating_base_raos`] put in as
/// `[base.raos]`.
pub fn add_base_raos_edits(editor: &Editor) -> Vec<Edit> {
    let mut edits = Vec::new();
    for k in excitation::COORDINATES.iter().map(|k| format!("base.{k}")) {
        if editor.get(&k).is_some() {
            edits.push(Edit::Remove(k));
        }
    }
    let drifts = (0..3).any(|i| number_at(editor, &format!("base.velocity_m_s[{i}]")).is_some_and(|v| v != 0.0));
    if drifts {
        edits.push(Edit::Remove("base.velocity_m_s".into()));
    }
    edits.push(Edit::Set("base.raos".into(), Value::Table(floating_base_raos(editor))));
    edits
}

/// The edits that stand the crane on a fixed platform again: `[base.raos]`
/// removed (the base then rests at `base.rest_position_m`).
pub fn remove_base_raos_edits(editor: &Editor) -> Vec<Edit> {
    if editor.get("base.raos").is_some() {
        vec![Edit::Remove("base.raos".into())]
    } else {
        Vec::new()
    }
}

/// The edits that remove the sea state (and the RAOs that need it).
pub fn remove_sea_edits(editor: &Editor) -> Vec<Edit> {
    ["sea", "vessel.raos", "base.raos"]
        .into_iter()
        .filter(|k| editor.get(k).is_some())
        .map(|k| Edit::Remove(k.to_owned()))
        .collect()
}

/// A peak's unit as the tables show it, the factor from the key's unit
/// and the decimals (the library's, `offcrane::studies::sweep::table::shown`:
/// the unit of the result columns' table, else the one the name ends in).
pub fn peak_unit(name: &str) -> (&'static str, f64, usize) {
    let s = shown(name);
    (s.unit, s.scale, s.decimals)
}

/// A peak's value `v` (in its key's unit) as the statistics table shows it.
pub fn format_peak(name: &str, v: f64) -> String {
    shown(name).format(v)
}

/// A probability as shown.
pub fn format_probability(p: f64) -> String {
    format!("{p:.3}")
}

/// A standard's figure as shown: the value to `decimals`, or "–" where the
/// standard does not define it or its formula is not confirmed.
pub fn format_figure(v: Option<f64>, decimals: usize) -> String {
    v.map_or("–".to_owned(), |v| format!("{v:.decimals$}"))
}

/// The reduced Gumbel variate of the i-th (from 1) of n sorted maxima:
/// −ln(−ln(i/(n + 1))) (the library's plotting position and variate).
fn reduced_variate(i: usize, n: usize) -> f64 {
    offcrane::studies::statistics::reduced_variate(offcrane::studies::statistics::plotting_position(i, n))
}

/// The realisations' results.
#[derive(Debug, Clone)]
pub struct Realisations {
    /// The scenario whose sea state was realised.
    pub scenario: Scenario,
    /// Attempts asked for.
    pub requested: usize,
    /// The attempts finished, in seed order.
    pub outcomes: Vec<Outcome>,
    /// Whether the set was cancelled (the outcomes are those finished).
    pub cancelled: bool,
    /// Why no attempt could run (the crane could not be built).
    pub error: Option<String>,
    /// Wall time, s.
    pub wall_s: f64,
}

impl Realisations {
    /// Realisations of `scenario` of which none ran, for `error`.
    pub fn failed(scenario: Scenario, requested: usize, error: String) -> Realisations {
        Realisations { scenario, requested, outcomes: Vec::new(), cancelled: false, error: Some(error), wall_s: 0.0 }
    }

    /// The statistics of the attempts, the hook load against `capacity`
    /// (N) if given.
    pub fn statistics(&self, capacity: Option<f64>) -> LiftStatistics {
        LiftStatistics::of(&self.outcomes, &PERCENTILES, capacity)
    }

    /// The peak hook loads of the attempts that ran, N, ascending.
    pub fn sorted_hook_loads(&self) -> Vec<f64> {
        let mut x: Vec<f64> =
            self.outcomes.iter().filter_map(|o| o.as_ref().ok()).map(|a| a.summary.hook_load_max_N).collect();
        x.sort_by(f64::total_cmp);
        x
    }
}

/// Realisations being run on their thread.
pub struct RealisationsJob {
    /// Attempts asked for.
    pub n: usize,
    scenario: Scenario,
    job: Job<Realisations>,
}

impl RealisationsJob {
    /// Starts `n` attempts of `scenario` on a new thread (the attempts on
    /// rayon's pool); `waker` is woken after each attempt and at the end.
    /// The error says that no thread could be made.
    pub fn start(scenario: Scenario, n: usize, waker: &Waker) -> Result<RealisationsJob, String> {
        let copy = scenario.clone();
        let job = Job::spawn("realisations", waker, move |w: &Worker<()>| {
            let started = Instant::now();
            let (outcomes, error) = match lifts::attempts(&copy, n, w.cancel_token(), &|k| w.count_to(k)) {
                Ok(o) => (o, None),
                Err(e) => (Vec::new(), Some(e.to_string())),
            };
            Realisations {
                cancelled: w.is_cancelled(),
                scenario: copy,
                requested: n,
                outcomes,
                error,
                wall_s: started.elapsed().as_secs_f64(),
            }
        })?;
        Ok(RealisationsJob { n, scenario, job })
    }

    /// The results, once the attempts have ended.
    pub fn finished(&mut self) -> Option<Realisations> {
        let (scenario, n) = (&self.scenario, self.n);
        self.job.finished(|e| Realisations::failed(scenario.clone(), n, e))
    }

    /// Attempts finished so far.
    pub fn done(&self) -> usize {
        self.job.done()
    }

    /// Asks the attempts to stop (each within one integration step).
    pub fn cancel(&self) {
        self.job.cancel();
    }

    /// Whether Cancel was pressed.
    pub fn is_cancelled(&self) -> bool {
        self.job.is_cancelled()
    }
}

/// The standards' figures of one case at its sea state's Hs
/// (`standards::report`), computed on a worker thread.
#[derive(Debug, Clone)]
pub struct CaseStandards {
    /// The scenario they are of.
    pub scenario: Scenario,
    /// The report, or the library's reason why there is none.
    pub report: Result<StandardsReport, String>,
    /// The time the report took on its thread.
    pub took: Duration,
}

impl CaseStandards {
    /// The figures of `scenario` at its sea state's Hs (`standards::report`;
    /// an error without a sea state).
    pub fn compute(scenario: &Scenario) -> CaseStandards {
        let started = Instant::now();
        let report = match &scenario.case.sea {
            Some(sea) => standards::report(scenario, sea.state.hs).map_err(|e| e.to_string()),
            None => Err("the case has no sea state ([sea]), so no significant wave height".to_owned()),
        };
        CaseStandards { scenario: scenario.clone(), report, took: started.elapsed() }
    }
}

/// The standards' figures being computed on their thread.
struct StandardsJob {
    scenario: Scenario,
    job: Job<CaseStandards>,
}

impl StandardsJob {
    /// Computes [`CaseStandards::compute`] of `scenario` on a new thread;
    /// `waker` is woken when it is done.
    fn start(scenario: Scenario, waker: &Waker) -> Result<StandardsJob, String> {
        let copy = scenario.clone();
        let job = Job::spawn("standards", waker, move |_: &Worker<()>| CaseStandards::compute(&copy))
            .map_err(|e| format!("the standards' figures could not be computed: {e}"))?;
        Ok(StandardsJob { scenario, job })
    }
}

/// A computed preview and what it was computed for.
struct PreviewCache {
    case: LoadCase,
    gravity: f64,
    result: Result<Option<SeaPreview>, String>,
    took: Duration,
}

/// What the sea tab remembers.
pub struct SeaView {
    preview: Option<PreviewCache>,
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

/// How a key of the sea forms is edited.
#[derive(Clone, Copy)]
enum FieldKind {
    /// A number, a string or an array of numbers in a text field.
    Text,
    /// One of these strings.
    Choice(&'static [&'static str]),
}

/// A key of the forms: name, how it is edited, whether it has a default
/// (so it may be left out).
struct Key(&'static str, FieldKind, bool);

const SEA_KEYS: &[Key] = &[
    Key("record", FieldKind::Text, false),
    Key("record_start_s", FieldKind::Text, true),
    Key("record_point_m", FieldKind::Text, true),
    Key("spectrum", FieldKind::Choice(&["jonswap", "pierson-moskowitz"]), false),
    Key("hs_m", FieldKind::Text, false),
    Key("tp_s", FieldKind::Text, false),
    Key("tz_s", FieldKind::Text, false),
    Key("gamma", FieldKind::Text, true),
    Key("heading_deg", FieldKind::Text, false),
    Key("components", FieldKind::Text, true),
    Key("omega_min_rad_s", FieldKind::Text, true),
    Key("omega_max_rad_s", FieldKind::Text, true),
    Key("discretisation", FieldKind::Choice(&["equal_energy", "equal_width"]), true),
    Key("seed", FieldKind::Text, true),
];

const RAO_KEYS: &[Key] = &[
    Key("file", FieldKind::Text, false),
    Key("format", FieldKind::Choice(&["csv", "wamit"]), true),
    Key("phase", FieldKind::Choice(&["lead", "lag"]), true),
    Key("heading", FieldKind::Choice(&["going_to", "coming_from"]), true),
    Key("ulen_m", FieldKind::Text, false),
    Key("origin_m", FieldKind::Text, true),
];

fn str_at<'a>(editor: &'a Editor, path: &str) -> Option<&'a str> {
    editor.get(path).and_then(Value::as_str)
}

/// Whether a key of the forms applies to the case as it stands (the
/// record's keys or the spectrum's, γ only with JONSWAP, one of Tp and Tz,
/// the CSV conventions only with CSV, ULEN only with WAMIT).
fn applies(editor: &Editor, table: &str, key: &str) -> bool {
    let wamit = str_at(editor, &format!("{table}.format")) == Some("wamit");
    let recorded = editor.get("sea.record").is_some();
    if table == "sea" {
        match key {
            "record" | "record_start_s" | "record_point_m" => return recorded,
            "heading_deg" | "omega_min_rad_s" | "omega_max_rad_s" => return true,
            _ if recorded => return false,
            _ => {}
        }
    }
    match key {
        "gamma" => str_at(editor, "sea.spectrum") != Some("pierson-moskowitz"),
        "tp_s" => editor.get("sea.tz_s").is_none() || editor.get("sea.tp_s").is_some(),
        "tz_s" => editor.get("sea.tz_s").is_some(),
        "phase" | "heading" if table != "sea" => !wamit,
        "ulen_m" => wamit,
        _ => true,
    }
}

/// The value the library uses for a key left out (from the accepted
/// scenario), to be put into the form by "set".
fn resolved(scenario: Option<&Scenario>, table: &str, key: &str) -> Option<Value> {
    match (table, key) {
        (_, "format") => return Some(Value::String("csv".into())),
        (_, "phase") => return Some(Value::String("lead".into())),
        (_, "heading") => return Some(Value::String("going_to".into())),
        (_, "origin_m") => return Some(Value::Array(vec![Value::Float(0.0); 3])),
        (_, "ulen_m") => return Some(Value::Float(1.0)),
        _ => {}
    }
    let s = &scenario?.case.sea.as_ref()?.state;
    if let Some(r) = &s.record {
        match key {
            "record_start_s" => return Some(Value::Float(r.start)),
            "record_point_m" => return Some(Value::Array(r.point.iter().map(|&v| Value::Float(v)).collect())),
            _ => {}
        }
    }
    Some(match key {
        "tp_s" => Value::Float(s.tp),
        "gamma" => Value::Float(s.gamma),
        "components" => Value::Integer(i64::try_from(s.components).ok()?),
        "omega_min_rad_s" => Value::Float(s.omega_min),
        "omega_max_rad_s" => Value::Float(s.omega_max),
        "discretisation" => Value::String(
            match s.discretisation {
                excitation::Discretisation::EqualEnergy => "equal_energy",
                excitation::Discretisation::EqualWidth => "equal_width",
            }
            .into(),
        ),
        "seed" => Value::Integer(i64::try_from(s.seed).ok()?),
        _ => return None,
    })
}

/// The edits that go with choosing `choice` for `path`: γ dropped for
/// Pierson–Moskowitz; the CSV conventions dropped and ULEN asked for with
/// WAMIT, and the reverse.
fn choice_edits(editor: &Editor, table: &str, key: &str, choice: &str) -> Vec<Edit> {
    let mut edits = vec![Edit::Set(format!("{table}.{key}"), Value::String(choice.to_owned()))];
    let drop = |k: &str, edits: &mut Vec<Edit>| {
        let p = format!("{table}.{k}");
        if editor.get(&p).is_some() {
            edits.push(Edit::Remove(p));
        }
    };
    match (key, choice) {
        ("spectrum", "pierson-moskowitz") => drop("gamma", &mut edits),
        ("format", "wamit") => {
            drop("phase", &mut edits);
            drop("heading", &mut edits);
            edits.push(Edit::Set(format!("{table}.ulen_m"), Value::Float(1.0)));
        }
        ("format", "csv") => drop("ulen_m", &mut edits),
        _ => {}
    }
    edits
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

    /// The standards' figures of `scenario` at its sea state's Hs, computed
    /// on a worker thread whenever the case changes (`waker` is woken when
    /// they are ready, so that the window draws them); `None` while they
    /// are being computed ([`SeaView::standards`] is then the last case's).
    /// One computation runs at a time: edits made meanwhile are computed
    /// after it, the last one only.
    pub fn standards_of(&mut self, scenario: &Scenario, waker: &Waker) -> Option<&CaseStandards> {
        if let Some(job) = &mut self.standards_job {
            let of = &job.scenario;
            let lost = |e: String| CaseStandards { scenario: of.clone(), report: Err(e), took: Duration::ZERO };
            if let Some(done) = job.job.finished(lost) {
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
    pub fn ui(
        &mut self,
        ui: &mut Ui,
        editor: Option<&mut Editor>,
        docs: &KeyDocs,
        waker: &Waker,
    ) {
        let Some(editor) = editor else {
            ui.label("No scenario open: File > Open…, or File > Examples (lc5-sea.toml has a sea state).");
            return;
        };
        egui::ScrollArea::vertical().id_salt("sea-scroll").show(ui, |ui| {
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
        // vessel's, then the floating base's under its checkbox.
        ui.horizontal_top(|ui| {
            ui.vertical(|ui| table_form(ui, editor, docs, "sea", SEA_KEYS));
            ui.add_space(24.0);
            ui.vertical(|ui| {
                table_form(ui, editor, docs, "vessel.raos", RAO_KEYS);
                ui.add_space(8.0);
                floating_base_ui(ui, editor);
                if editor.get("base.raos").is_some() {
                    table_form(ui, editor, docs, "base.raos", RAO_KEYS);
                }
            });
        });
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
                ui.label(format!("realised Hs = {:.4} m", p.realised_hs));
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

    /// The standards' figures of the case (computed on their thread) with
    /// the realisations' simulated dynamic factor beside them.
    fn standards_ui(&mut self, ui: &mut Ui, scenario: Option<&Scenario>, waker: &Waker) {
        ui.label(
            "EN 13852-1's and API 2C's figures at the sea state's Hs, from the case alone (standards::report, \
             docs/standards.md); the simulated dynamic factor beside them is the realisations' below.",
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
            "Each attempt is a whole run of the case with the sea state's seed seed, seed + 1, …: a new sea and a \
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

/// The form of one table of the tab (`sea`, `vessel.raos`, `base.raos`):
/// its name, the period choice or whether the RAO file is found, and a
/// row per key that applies.
fn table_form(ui: &mut Ui, editor: &mut Editor, docs: &KeyDocs, table: &str, keys: &[Key]) {
    ui.strong(format!("[{table}]"));
    let dir = editor.file.parent().unwrap_or(Path::new("")).to_path_buf();
    let found = |ui: &mut Ui, file: &str, what: &str| {
        let path = dir.join(file);
        let tip = format!("file is relative to the case file's folder: {}", path.display());
        if path.is_file() {
            ui.label(format!("the {what} is found")).on_hover_text(tip);
        } else {
            ui.label(RichText::new(format!("no such {what}")).color(Color32::RED)).on_hover_text(tip);
        }
    };
    if table == "sea" {
        source_choice_ui(ui, editor);
        match str_at(editor, "sea.record").map(str::to_owned) {
            Some(file) => found(ui, &file, "record file"),
            None => period_choice_ui(ui, editor),
        }
    } else if let Some(file) = str_at(editor, &format!("{table}.file")) {
        found(ui, file, "RAO file");
    }
    egui::Grid::new(("sea-form", table)).num_columns(4).striped(true).show(ui, |ui| {
        for Key(key, kind, optional) in keys {
            if !applies(editor, table, key) {
                continue;
            }
            key_row(ui, editor, docs, table, key, *kind, *optional);
            ui.end_row();
        }
    });
}

/// The checkbox that stands the crane on a floating installation (adds
/// `[base.raos]`) or on a fixed platform (removes it).
fn floating_base_ui(ui: &mut Ui, editor: &mut Editor) {
    let mut floating = editor.get("base.raos").is_some();
    let r = ui.checkbox(&mut floating, FLOATING_BASE).on_hover_text(
        "ticked: the crane base {A} moves with the waves through its RAOs ([base.raos], at first the shipped 80 m \
         supply vessel's, its RAO origin straight below the pedestal foot on the supply vessel's still waterline; \
         the base's own series and drift are removed); unticked: [base.raos] is removed and the crane stands on a \
         fixed platform",
    );
    if r.changed() {
        let edits = if floating { add_base_raos_edits(editor) } else { remove_base_raos_edits(editor) };
        for e in edits {
            editor.apply(e);
        }
    }
}

/// The choice between giving Tp and Tz.
/// The label of the choice of a recorded wave elevation as the sea.
pub const RECORD_SOURCE: &str = "recorded elevation";

/// The record file a case gets when its sea is first made a record (a CSV
/// of t_s and wave_elevation_m in its folder, e.g. `offcrane sea`'s
/// `motion.csv`).
pub const DEFAULT_RECORD_FILE: &str = "wave-record.csv";

/// The edits that make the sea a recorded elevation (`recorded`) or a
/// spectrum's realisation again: the other source's keys removed, the new
/// one's required keys put in (the spectrum's as LC-5 has them).
pub fn source_edits(editor: &Editor, recorded: bool) -> Vec<Edit> {
    let present = |k: &str| editor.get(&format!("sea.{k}")).is_some();
    let remove = |keys: &[&str]| -> Vec<Edit> {
        keys.iter().filter(|k| present(k)).map(|k| Edit::Remove(format!("sea.{k}"))).collect()
    };
    if recorded {
        let mut edits = remove(&[
            "spectrum",
            "hs_m",
            "tp_s",
            "tz_s",
            "gamma",
            "components",
            "discretisation",
            "seed",
            "spreading_s",
        ]);
        edits.push(Edit::Set("sea.record".into(), Value::String(DEFAULT_RECORD_FILE.into())));
        edits
    } else {
        let mut edits = remove(&["record", "record_start_s", "record_point_m"]);
        for (k, v) in lc5_sea() {
            if k != "heading_deg" && !present(&k) {
                edits.push(Edit::Set(format!("sea.{k}"), v));
            }
        }
        edits
    }
}

/// The choice between a spectrum's realisation and a recorded elevation.
fn source_choice_ui(ui: &mut Ui, editor: &mut Editor) {
    let recorded = editor.get("sea.record").is_some();
    let mut choice = recorded;
    ui.horizontal(|ui| {
        ui.label("sea from");
        ui.radio_value(&mut choice, false, "a spectrum").on_hover_text("a realisation of JONSWAP or Pierson–Moskowitz");
        ui.radio_value(&mut choice, true, RECORD_SOURCE).on_hover_text(
            "a CSV of t_s and wave_elevation_m (e.g. offcrane sea's motion.csv), turned into components by its \
             Fourier transform",
        );
    });
    if choice != recorded {
        for e in source_edits(editor, choice) {
            editor.apply(e);
        }
    }
}

fn period_choice_ui(ui: &mut Ui, editor: &mut Editor) {
    let tz = editor.get("sea.tz_s").is_some();
    let mut choice = tz;
    ui.horizontal(|ui| {
        ui.label("period given as");
        ui.radio_value(&mut choice, false, "peak period Tp");
        ui.radio_value(&mut choice, true, "zero-crossing period Tz");
    });
    if choice == tz {
        return;
    }
    let state = editor.scenario().and_then(|s| s.case.sea.as_ref()).map(|s| s.state.clone());
    let (set, remove, value) = if choice {
        let v = state.map(|s| s.tp * excitation::tz_over_tp(s.gamma));
        ("sea.tz_s", "sea.tp_s", v.or_else(|| editor.get("sea.tp_s").and_then(Value::as_float)))
    } else {
        ("sea.tp_s", "sea.tz_s", state.map(|s| s.tp).or_else(|| editor.get("sea.tz_s").and_then(Value::as_float)))
    };
    editor.apply(Edit::Set(set.into(), Value::Float(value.unwrap_or(8.0))));
    editor.apply(Edit::Remove(remove.into()));
}

/// One row of the sea forms: label, field, message, and "use default" or
/// "set" for a key with a default.
fn key_row(ui: &mut Ui, editor: &mut Editor, docs: &KeyDocs, table: &str, key: &str, kind: FieldKind, optional: bool) {
    let path = format!("{table}.{key}");
    let tip = docs.lookup(&path).map(|d| format!("{path}\n{}", d.tooltip())).unwrap_or_else(|| path.clone());
    let present = editor.get(&path).is_some();
    if !present {
        ui.label(key).on_hover_text(&tip);
        let value = resolved(editor.scenario(), table, key);
        match &value {
            Some(v) => ui.label(format!("default: {v}")),
            None => ui.label("default"),
        };
        match editor.message(&path) {
            Some(m) => ui.label(RichText::new(m).color(Color32::RED)),
            None => ui.label(""),
        };
        let r = ui.add_enabled(value.is_some(), egui::Button::new("set").small());
        let r = r
            .on_hover_text(format!("put the value the library uses into the form: {path}"))
            .on_disabled_hover_text("the library's value is known once the case is accepted");
        if r.clicked() {
            if let Some(v) = value {
                editor.apply(Edit::Set(path, v));
            }
        }
        return;
    }
    match kind {
        FieldKind::Text => editor.field_ui(ui, docs, &path, key),
        FieldKind::Choice(options) => {
            ui.label(key).on_hover_text(&tip);
            let now = str_at(editor, &path).unwrap_or_default().to_owned();
            let mut choice = now.clone();
            egui::ComboBox::from_id_salt(("sea-choice", &path)).selected_text(&choice).show_ui(ui, |ui| {
                for o in options {
                    ui.selectable_value(&mut choice, (*o).to_owned(), *o);
                }
            });
            match editor.message(&path) {
                Some(m) => ui.label(RichText::new(m).color(Color32::RED)),
                None => ui.label(""),
            };
            if choice != now {
                for e in choice_edits(editor, table, key, &choice) {
                    editor.apply(e);
                }
            }
        }
    }
    if optional {
        if ui.small_button("use default").on_hover_text(format!("remove {path}: the library's default")).clicked() {
            editor.apply(Edit::Remove(path));
        }
    } else {
        ui.label("");
    }
}

/// Height of the preview's and the statistics' plots, points.
const PLOT_HEIGHT: f32 = 190.0;

fn preview_plots(ui: &mut Ui, p: &SeaPreview, case: &LoadCase) {
    let recorded = case.sea.as_ref().is_some_and(|s| s.state.record.is_some());
    let spectrum_label = if recorded { "the record's band-averaged periodogram" } else { "spectrum S(ω)" };
    let rest_z = case.vessel.rest_position.z + case.load.resting_point.z;
    // A floating crane base's motion beside the vessel's.
    let floating = case.sea.as_ref().is_some_and(|s| s.base.is_some());
    let series =
        |f: &dyn Fn(&excitation::MotionRow) -> f64| -> Vec<[f64; 2]> { p.rows.iter().map(|r| [r.t, f(r)]).collect() };
    ui.columns(2, |cols| {
        let link = Id::unique("sea-omega");
        Plot::new("sea-spectrum")
            .height(PLOT_HEIGHT)
            .x_axis_label("ω (rad/s)")
            .y_axis_label("S(ω) (m²·s/rad)")
            .link_axis(link, [true, false])
            .legend(Legend::default())
            .include_y(0.0)
            .show(&mut cols[0], |plot| {
                plot.line(
                    Line::new(
                        spectrum_label,
                        PlotPoints::from(p.spectrum.iter().map(|&(w, s)| [w, s]).collect::<Vec<_>>()),
                    )
                    .width(2.0),
                );
            });
        let stems: Vec<[f64; 2]> = p.waves.iter().map(|w| [w.omega, w.amplitude]).collect();
        Plot::new("sea-components")
            .height(PLOT_HEIGHT)
            .x_axis_label("ω (rad/s)")
            .y_axis_label("amplitude a_k (m)")
            .link_axis(link, [true, false])
            .legend(Legend::default())
            .include_y(0.0)
            .show(&mut cols[0], |plot| {
                plot.points(Points::new(format!("{} components", p.waves.len()), stems).stems(0.0).radius(1.5));
            });
        let time = Id::unique("sea-time");
        let timeplot = |name: &'static str, y: &'static str| {
            Plot::new(name)
                .height(PLOT_HEIGHT * 2.0 / 3.0)
                .x_axis_label("t (s)")
                .y_axis_label(y)
                .link_axis(time, [true, false])
                .link_cursor(time, [true, false])
                .legend(Legend::default())
        };
        timeplot("sea-elevation", "elevation (m)").show(&mut cols[1], |plot| {
            plot.line(Line::new("wave elevation at the RAO origin", PlotPoints::from(series(&|r| r.elevation))));
        });
        timeplot("sea-heave", "vertical motion (m)").show(&mut cols[1], |plot| {
            plot.line(Line::new("vessel heave (RAO origin)", PlotPoints::from(series(&|r| r.vessel[2]))));
            plot.line(Line::new(
                "deck point under the hook, z − rest",
                PlotPoints::from(series(&|r| r.deck_point.z - rest_z)),
            ));
            if floating {
                plot.line(Line::new("crane base heave (its RAO origin)", PlotPoints::from(series(&|r| r.base[2]))));
            }
        });
        timeplot("sea-roll-pitch", "angle (°)").show(&mut cols[1], |plot| {
            plot.line(Line::new("vessel roll", PlotPoints::from(series(&|r| r.vessel[3].to_degrees()))));
            plot.line(Line::new("vessel pitch", PlotPoints::from(series(&|r| r.vessel[4].to_degrees()))));
            if floating {
                plot.line(Line::new("crane base roll", PlotPoints::from(series(&|r| r.base[3].to_degrees()))));
                plot.line(Line::new("crane base pitch", PlotPoints::from(series(&|r| r.base[4].to_degrees()))));
            }
        });
    });
}

/// The table of the peaks: per peak, mean, standard deviation, p90, max
/// and the maximum-likelihood Gumbel fit.
fn statistics_table(ui: &mut Ui, stats: &LiftStatistics) {
    egui::Grid::new("sea-statistics").striped(true).num_columns(8).show(ui, |ui| {
        for h in ["peak", "unit", "mean", "std", "p90", "max", "Gumbel ML μ", "Gumbel ML β"] {
            ui.strong(h);
        }
        ui.end_row();
        for (name, p) in &stats.peaks {
            let f = |v: f64| format_peak(name, v);
            ui.label(name);
            ui.label(peak_unit(name).0);
            ui.label(f(p.mean));
            ui.label(f(p.std_dev));
            ui.label(p.percentiles.iter().find(|(k, _)| k == "p90").map_or("–".to_owned(), |(_, v)| f(*v)));
            ui.label(f(p.max));
            let ml = p.gumbel_max_likelihood.as_ref();
            ui.label(ml.map_or("–".to_owned(), |g| f(g.location)));
            ui.label(ml.map_or("–".to_owned(), |g| f(g.scale)));
            ui.end_row();
        }
    });
}

fn probabilities(ui: &mut Ui, stats: &LiftStatistics) {
    egui::Grid::new("sea-probabilities").striped(true).num_columns(2).show(ui, |ui| {
        let mut row = |what: &str, tip: &str, p: f64| {
            ui.label(what).on_hover_text(tip);
            ui.label(format_probability(p));
            ui.end_row();
        };
        row(
            "P(re-hit)",
            "fraction of the attempts whose load landed on the deck again after lift-off",
            stats.re_hit_probability,
        );
        row(
            "P(slack after lift-off)",
            "fraction of the attempts whose hook load fell below 10 % of m·g in the air after lift-off",
            stats.slack_after_lift_off_probability,
        );
        row("P(no lift-off)", "fraction of the attempts that did not lift off", stats.no_lift_off_probability);
        if let (Some(c), Some(p)) = (stats.capacity_N, stats.capacity_exceeded_probability) {
            row(&format!("P(hook load > {:.2} kN), observed", c / 1e3), "fraction of the attempts", p);
        }
        if let (Some(c), Some(p)) = (stats.capacity_N, stats.capacity_exceeded_probability_gumbel) {
            row(
                &format!("P(hook load > {:.2} kN), Gumbel ML", c / 1e3),
                "1 − F(capacity) of the maximum-likelihood fit",
                p,
            );
        }
    });
}

/// The realisations' simulated dynamic factor (peak hook load / m·g).
#[derive(Debug, Clone, Copy, PartialEq)]
struct Simulated {
    mean: f64,
    max: f64,
    attempts: usize,
    /// Whether the realised case had its shock absorber working.
    shock_absorber: bool,
    /// Whether the realisations are of the case as it stands.
    same_case: bool,
}

/// The standards' figures (EN 13852-1, API 2C) beside the simulated
/// dynamic factor, if there are realisations.
fn standards_table(ui: &mut Ui, shown: &CaseStandards, simulated: Option<&Simulated>) {
    let r = match &shown.report {
        Ok(r) => r,
        Err(e) => {
            ui.label(RichText::new(format!("not computed: {e}")).color(Color32::RED));
            return;
        }
    };
    if shown.scenario.case.sea.as_ref().is_some_and(|s| s.base.is_some()) {
        ui.label(FLOATING_STANDARDS);
    }
    ui.label(format!(
        "Hs = {} m; load {:.0} kg, {} falls; the case's hoisting speed V_H = {:.3} m/s ({})",
        r.hs_m, r.load_mass_kg, r.falls, r.hoisting_speed_m_s, r.hoisting_speed_from
    ));
    egui::Grid::new("sea-standards").striped(true).num_columns(3).show(ui, |ui| {
        ui.strong("");
        ui.strong("EN 13852-1");
        ui.strong("API 2C");
        ui.end_row();
        let (en, api) = (&r.en13852_1, &r.api_2c);
        let rows: [(&str, Option<f64>, Option<f64>, usize); 6] = [
            ("deck velocity V_D (m/s)", en.deck_velocity_m_s, api.deck_velocity_m_s, 3),
            ("min hoisting speed (m/s)", en.min_hoisting_speed_m_s, api.min_hoisting_speed_m_s, 3),
            ("relative velocity V_R (m/s)", en.relative_velocity_m_s, api.relative_velocity_m_s, 3),
            ("ψ, shock absorber working", en.dynamic_coefficient, api.dynamic_coefficient, 3),
            (
                "ψ, shock absorber locked",
                en.dynamic_coefficient_no_shock_absorber,
                api.dynamic_coefficient_no_shock_absorber,
                3,
            ),
            ("boom tip velocity V_C (m/s)", en.crane_tip_velocity_m_s, api.crane_tip_velocity_m_s, 3),
        ];
        for (what, a, b, d) in rows {
            ui.label(what);
            ui.label(format_figure(a, d));
            ui.label(format_figure(b, d));
            ui.end_row();
        }
    });
    egui::Grid::new("sea-stiffness").striped(true).num_columns(2).show(ui, |ui| {
        ui.label("hook stiffness K, shock absorber working (kN/m)");
        ui.label(format_figure(Some(r.hook_stiffness_N_m / 1e3), 1));
        ui.end_row();
        ui.label("hook stiffness K, shock absorber locked (kN/m)");
        ui.label(format_figure(Some(r.hook_stiffness_no_shock_absorber_N_m / 1e3), 1));
        ui.end_row();
        let case = |sa: bool| if sa { "working" } else { "locked" };
        match simulated {
            Some(s) => {
                for (what, v) in [("mean", s.mean), ("max", s.max)] {
                    ui.label(format!(
                        "simulated dynamic factor, {what} of {} attempts (shock absorber {})",
                        s.attempts,
                        case(s.shock_absorber)
                    ));
                    ui.label(format_peak("dynamic_factor", v));
                    ui.end_row();
                }
            }
            None => {
                for what in ["mean", "max"] {
                    ui.label(format!(
                        "simulated dynamic factor, {what} (shock absorber {})",
                        case(r.case_shock_absorber)
                    ));
                    ui.label("–").on_hover_text("run the realisations below for the simulated dynamic factor");
                    ui.end_row();
                }
            }
        }
    });
    if simulated.is_some_and(|s| !s.same_case) {
        ui.label(
            RichText::new("the simulated dynamic factor is that of the realisations of the case before its edits")
                .color(ORANGE),
        );
    }
    for n in r.en13852_1.notes.iter().chain(&r.api_2c.notes) {
        ui.label(RichText::new(n).small());
    }
    for w in &r.warnings {
        ui.label(RichText::new(format!("warning: {w}")).color(ORANGE));
    }
}

/// The observed points of the empirical distribution of the ascending
/// `sorted`: (x_i, i/n) for the i-th (from 1) of n, the top of each step.
pub fn empirical_cdf(sorted: &[f64]) -> Vec<[f64; 2]> {
    let n = sorted.len() as f64;
    sorted.iter().enumerate().map(|(i, x)| [*x, (i + 1) as f64 / n]).collect()
}

/// The distribution of the peak hook loads: the empirical CDF with both
/// Gumbel fits, and the Gumbel probability plot with the fits' lines.
fn distribution_plots(ui: &mut Ui, sorted: &[f64], fits: &[(&str, Gumbel)], capacity: Option<f64>) {
    let n = sorted.len();
    if n == 0 {
        return;
    }
    let kn: Vec<f64> = sorted.iter().map(|x| x / 1e3).collect();
    let (lo, hi) = (kn[0], kn[n - 1]);
    let pad = ((hi - lo) * 0.3).max(0.05 * hi.abs()).max(1e-3);
    let colours = [Color32::from_rgb(220, 120, 0), Color32::from_rgb(0, 140, 200)];
    let ink = ui.visuals().strong_text_color();
    ui.columns(2, |cols| {
        // The empirical CDF as a staircase: F = i/n from the i-th peak on.
        let mut stairs = vec![[lo - pad, 0.0]];
        for (i, x) in kn.iter().enumerate() {
            stairs.push([*x, i as f64 / n as f64]);
            stairs.push([*x, (i + 1) as f64 / n as f64]);
        }
        stairs.push([hi + pad, 1.0]);
        Plot::new("sea-cdf")
            .height(PLOT_HEIGHT * 1.4)
            .x_axis_label("peak hook load (kN)")
            .y_axis_label("F (probability not exceeded)")
            .legend(Legend::default())
            .include_y(0.0)
            .include_y(1.0)
            .show(&mut cols[0], |plot| {
                // The staircase and the observations at its steps, under
                // one legend entry.
                let empirical = format!("empirical, {n} attempts");
                plot.line(Line::new(&empirical, PlotPoints::from(stairs)).width(2.0).allow_band(false).color(ink));
                plot.points(Points::new(&empirical, empirical_cdf(&kn)).radius(3.0).color(ink));
                for ((name, g), c) in fits.iter().zip(colours) {
                    let pts: Vec<[f64; 2]> = (0..=200)
                        .map(|i| {
                            let x = lo - pad + (hi - lo + 2.0 * pad) * i as f64 / 200.0;
                            [x, g.cdf(x * 1e3)]
                        })
                        .collect();
                    plot.line(Line::new(*name, PlotPoints::from(pts)).color(c).style(LineStyle::dashed_dense()));
                }
                if let Some(c) = capacity {
                    plot.vline(egui_plot::VLine::new("capacity", c / 1e3).color(Color32::RED));
                }
            });
        let pts: Vec<[f64; 2]> = kn.iter().enumerate().map(|(i, x)| [reduced_variate(i + 1, n), *x]).collect();
        let (r0, r1) = (reduced_variate(1, n) - 0.5, reduced_variate(n, n) + 0.5);
        Plot::new("sea-gumbel")
            .height(PLOT_HEIGHT * 1.4)
            .x_axis_label("reduced variate −ln(−ln(i/(n+1)))")
            .y_axis_label("peak hook load (kN)")
            .legend(Legend::default())
            .show(&mut cols[1], |plot| {
                plot.points(Points::new("sorted peaks", pts).radius(3.0).color(ink));
                for ((name, g), c) in fits.iter().zip(colours) {
                    let line = [r0, r1].map(|r| [r, (g.location + g.scale * r) / 1e3]);
                    plot.line(Line::new(*name, PlotPoints::from(line.to_vec())).color(c));
                }
                if let Some(c) = capacity {
                    plot.hline(egui_plot::HLine::new("capacity", c / 1e3).color(Color32::RED));
                }
            });
    });
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::sync::atomic::{AtomicUsize, Ordering};
    use std::sync::Arc;

    #[test]
    fn formats_and_the_preview_interval() {
        assert_eq!(format_peak("hook_load_max_N", 212_345.6), "212.35");
        assert_eq!(format_peak("sa_stroke_max_m", 0.123_456), "0.1235");
        assert_eq!(format_peak("slew_bearing_tilting_moment_max_N_m", 1.5e6), "1500.0");
        assert_eq!(format_peak("dynamic_factor", 1.234_56), "1.2346");
        assert_eq!(format_figure(None, 3), "–");
        assert_eq!(preview_interval(30.0), PREVIEW_INTERVAL);
        assert_eq!(preview_interval(10_800.0), 5.4);
    }

    fn lc5() -> Editor {
        let p = crate::app::examples_dir().join("lc5-sea.toml");
        Editor::new(&offcrane::load_scenario(&p).unwrap().scenario, &p)
    }

    /// The choices bring the keys they need and drop those the library
    /// refuses with them: γ with Pierson–Moskowitz, the CSV conventions
    /// with WAMIT (whose ULEN is put in); the period switches between Tp
    /// and Tz at the same sea.
    #[test]
    fn choices_keep_the_case_acceptable() {
        let mut e = lc5();
        for edit in choice_edits(&e, "sea", "spectrum", "pierson-moskowitz") {
            e.apply(edit);
        }
        assert!(e.get("sea.gamma").is_none());
        let s = e.scenario().unwrap_or_else(|| panic!("{:?}", e.problem())).case.sea.clone().unwrap();
        assert_eq!(s.state.spectrum, offcrane::description::SpectrumKind::PiersonMoskowitz);
        assert_eq!(s.state.gamma, 1.0);

        let mut e = lc5();
        for edit in choice_edits(&e, "vessel.raos", "format", "wamit") {
            e.apply(edit);
        }
        assert!(e.get("vessel.raos.phase").is_none() && e.get("vessel.raos.heading").is_none());
        assert_eq!(e.get("vessel.raos.ulen_m"), Some(&Value::Float(1.0)));
        // The CSV table is not a WAMIT file: the library says so.
        assert!(e.scenario().is_none());
        assert!(e.problem().unwrap().contains("supply-vessel-80m.rao.csv"), "{:?}", e.problem());
        for edit in choice_edits(&e, "vessel.raos", "format", "csv") {
            e.apply(edit);
        }
        assert!(e.get("vessel.raos.ulen_m").is_none());
        assert!(e.scenario().is_some(), "{:?}", e.problem());

        // Tz of the same sea gives the same Tp back.
        let mut e = lc5();
        let tp = e.scenario().unwrap().case.sea.as_ref().unwrap().state.tp;
        let gamma = e.scenario().unwrap().case.sea.as_ref().unwrap().state.gamma;
        e.apply(Edit::Set("sea.tz_s".into(), Value::Float(tp * excitation::tz_over_tp(gamma))));
        e.apply(Edit::Remove("sea.tp_s".into()));
        let again = e.scenario().unwrap_or_else(|| panic!("{:?}", e.problem())).case.sea.as_ref().unwrap().state.tp;
        assert!((again - tp).abs() < 1e-9 * tp, "{again} for {tp}");
    }

    /// The preview of LC-5 over its 30 s is cheap enough for the window's
    /// thread (measured here; a few ms in the test profile).
    #[test]
    fn the_preview_is_cheap() {
        let e = lc5();
        let s = e.scenario().unwrap();
        let started = Instant::now();
        let p = s.case.sea_preview(s.crane.gravity, 30.0, preview_interval(30.0)).unwrap().unwrap();
        let took = started.elapsed();
        eprintln!("preview of {} rows, {} components: {took:?}", p.rows.len(), p.waves.len());
        assert!(took < Duration::from_millis(250), "{took:?}");
    }

    /// The floating base: `[base.raos]` of the shipped vessel with its RAO
    /// origin on the supply vessel's waterline below the pedestal foot,
    /// accepted by the library; removed again, the base is fixed.
    #[test]
    fn a_floating_base_is_added_and_removed() {
        let mut e = lc5();
        assert_eq!(floating_base_origin_z(&e), -22.5);
        for edit in add_base_raos_edits(&e) {
            e.apply(edit);
        }
        let s = e.scenario().unwrap_or_else(|| panic!("{:?}", e.problem())).clone();
        let sea = s.case.sea.as_ref().unwrap();
        let base = sea.base.as_ref().expect("a floating base");
        assert_eq!(base.table, sea.vessel.table, "the shipped vessel's table");
        assert_eq!([base.origin.x, base.origin.y, base.origin.z], [0.0, 0.0, -22.5]);
        assert_eq!(e.get("base.raos.file"), Some(&Value::String(SHIPPED_RAO_FILE.into())));
        for edit in remove_base_raos_edits(&e) {
            e.apply(edit);
        }
        let s = e.scenario().unwrap_or_else(|| panic!("{:?}", e.problem()));
        assert!(s.case.sea.as_ref().unwrap().base.is_none());
        assert!(e.get("base.raos").is_none());
        assert!(remove_base_raos_edits(&e).is_empty());

        // A base that moved by its own series (LC-3) given a sea state and
        // a floating base: its series go, and the library accepts it.
        let p = crate::app::examples_dir().join("lc3.toml");
        let mut e = Editor::new(&offcrane::load_scenario(&p).unwrap().scenario, &p);
        for edit in add_sea_edits(&e) {
            e.apply(edit);
        }
        // LC-3's base heaves, rolls and pitches by its own series; beside
        // [sea] without [base.raos] the library takes them as they are.
        assert!(e.scenario().is_some(), "{:?}", e.problem());
        for edit in add_base_raos_edits(&e) {
            e.apply(edit);
        }
        let s = e.scenario().unwrap_or_else(|| panic!("{:?}", e.problem()));
        assert!(s.case.base.series.iter().all(Vec::is_empty));
        assert!(s.case.sea.as_ref().unwrap().base.is_some());
        // A drifting base stops; one at rest keeps its (zero) velocity key.
        let mut e = lc5();
        assert!(add_base_raos_edits(&e).iter().all(|x| !matches!(x, Edit::Remove(_))));
        e.apply(Edit::Text("base.velocity_m_s[0]".into(), "0.5".into()));
        assert!(add_base_raos_edits(&e).contains(&Edit::Remove("base.velocity_m_s".into())));
        for edit in add_base_raos_edits(&e) {
            e.apply(edit);
        }
        let s = e.scenario().unwrap_or_else(|| panic!("{:?}", e.problem()));
        assert_eq!(s.case.base.velocity.norm(), 0.0);

        // A case file elsewhere names the shipped table by its absolute path.
        let mut e = lc5();
        e.file = std::env::temp_dir().join("case.toml");
        let t = floating_base_raos(&e);
        let file = t["file"].as_str().unwrap();
        assert!(Path::new(file).is_absolute() && Path::new(file).is_file(), "{file}");
    }

    /// standards::report on LC-5, timed: two modal analyses at the hanging
    /// equilibrium, measured at 18–28 ms on the rigid crane and about
    /// 40 ms on the flexible one (4/3/7 elements) in the test profile (on
    /// a busy 2-core machine); more than a frame of 16 ms, so the window
    /// computes it on a worker thread.
    #[test]
    fn the_standards_report_is_timed() {
        let mut e = lc5();
        let s = e.scenario().unwrap().clone();
        let started = Instant::now();
        let r = standards::report(&s, 2.5).unwrap();
        eprintln!("standards::report of LC-5, rigid: {:?}", started.elapsed());
        assert!(r.hook_stiffness_N_m > 0.0 && r.hook_stiffness_no_shock_absorber_N_m > 0.0);
        for (k, n) in
            ["pedestal_elements", "a_frame_elements", "boom_elements"].iter().zip(crate::app::FLEXIBLE_ELEMENTS)
        {
            e.apply(Edit::Set(format!("structure.{k}"), Value::Integer(n)));
        }
        let s = e.scenario().unwrap_or_else(|| panic!("{:?}", e.problem()));
        let started = Instant::now();
        let r = standards::report(s, 2.5).unwrap();
        eprintln!("standards::report of LC-5, flexible 4/3/7: {:?}", started.elapsed());
        assert!(r.hook_stiffness_N_m > 0.0);
    }

    /// The standards' figures are computed on their thread: the first call
    /// returns at once without them, and later ones give the library's
    /// report; an edit brings new figures, the last case's shown meanwhile.
    #[test]
    fn the_standards_are_computed_off_the_window_thread() {
        let mut e = lc5();
        let s = e.scenario().unwrap().clone();
        let mut view = SeaView::default();
        let woken = Arc::new(AtomicUsize::new(0));
        let wake = |w: &Arc<AtomicUsize>| {
            let w = w.clone();
            Waker::from_fn(move || {
                w.fetch_add(1, Ordering::Relaxed);
            })
        };
        let started = Instant::now();
        assert!(view.standards_of(&s, &wake(&woken)).is_none(), "not computed on the calling thread");
        assert!(started.elapsed() < Duration::from_millis(50), "{:?}", started.elapsed());
        assert!(view.standards_pending());
        let until_ready = |view: &mut SeaView, s: &Scenario, w: &Arc<AtomicUsize>| {
            let t = Instant::now();
            loop {
                if let Some(done) = view.standards_of(s, &wake(w)) {
                    return done.clone();
                }
                assert!(t.elapsed() < Duration::from_secs(120), "timed out");
                std::thread::sleep(Duration::from_millis(5));
            }
        };
        let done = until_ready(&mut view, &s, &woken);
        assert!(woken.load(Ordering::Relaxed) >= 1, "the window is woken");
        assert_eq!(done.report, Ok(standards::report(&s, 2.5).unwrap()));
        assert_eq!(done.scenario, s);
        assert!(!view.standards_pending());

        e.apply(Edit::Text("sea.hs_m".into(), "1.5".into()));
        let edited = e.scenario().unwrap().clone();
        assert!(view.standards_of(&edited, &wake(&woken)).is_none());
        assert_eq!(view.standards().map(|d| &d.scenario), Some(&s), "the last case's meanwhile");
        let again = until_ready(&mut view, &edited, &woken);
        let report = again.report.unwrap();
        assert_eq!(report, standards::report(&edited, 1.5).unwrap());
        assert_eq!(report.hs_m, 1.5);
    }

    #[test]
    fn the_empirical_distribution_has_a_point_atop_each_step() {
        assert_eq!(empirical_cdf(&[1.0, 2.0, 4.0, 5.0]), [[1.0, 0.25], [2.0, 0.5], [4.0, 0.75], [5.0, 1.0]]);
        assert!(empirical_cdf(&[]).is_empty());
    }

    #[test]
    fn the_shipped_rao_file_is_named_as_the_case_folder_needs() {
        let dir = crate::app::examples_dir();
        assert_eq!(shipped_rao_file(&dir.join("lc2.toml")), SHIPPED_RAO_FILE);
        let elsewhere = shipped_rao_file(&std::env::temp_dir().join("case.toml"));
        assert!(Path::new(&elsewhere).is_absolute() && Path::new(&elsewhere).is_file(), "{elsewhere}");
    }
}
