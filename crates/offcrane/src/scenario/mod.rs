//! Scenario files: TOML text → validated [`Scenario`] (crane + load case).
//!
//! A scenario is two files. The *case file* says what happens (base and
//! vessel motion, drives, load, run settings); its key `crane = "..."` names
//! the *crane file* (geometry, masses, ropes, shock absorber, winch), as a
//! path relative to the case file's folder. `docs/scenario.md` lists every
//! key; `examples/` holds the reference crane and its load cases.
//!
//! Reading goes in two steps. First the text is deserialized into private
//! structs that mirror the TOML exactly and refuse unknown keys; toml's
//! message is kept and its span becomes a line number and a dotted key path.
//! Then every value is checked against its bound (the section "Bounds"
//! below) and converted to the SI description types of
//! [`crate::description`] (angles in the files are in degrees where the key
//! says `_deg`, radians inside). Every failure is one [`ScenarioError`]
//! naming the file, the dotted key, the rule and the offending value.
//! Nothing here panics on any input.

use std::f64::consts::PI;
use std::fmt;
use std::ops::Range;
use std::path::{Path, PathBuf};

use nalgebra::Vector3;
use serde::de::DeserializeOwned;
use serde::Deserialize;
use toml::de::{DeTable, DeValue};

use crate::description::{
    AFrame, Boom, CraneDescription, Discretization, Formulation, Harmonic, HoistDrive, HoistRope, IntegratorChoice,
    KingFrame, Load, LoadCase, LoadStart, LuffingRope, Pedestal, RigidMotion, RunSettings, Scenario, ShockAbsorber,
    SpeedProfile, TwoBlockAction, WinchMotor,
};
use crate::forces::shock_absorber::Characteristic;
use crate::message;

/// A scenario read from its files, with the warnings found on the way.
#[derive(Debug, Clone, PartialEq)]
pub struct Loaded {
    /// The validated crane and load case.
    pub scenario: Scenario,
    /// Findings that are admissible but doubtful (e.g. a shock absorber whose
    /// working stroke Δ₂ reaches into the safety stroke), one line each.
    pub warnings: Vec<String>,
}

/// Why a scenario file was refused.
///
/// Displayed on one line as `<file>: <field>: <message>`, or
/// `<file>: line N: <field>: <message>` when the line is known,
/// `<file>: line N: <message>` when no key applies (a syntax error), or
/// `<file>: <message>` (a file that cannot be read).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub struct ScenarioError {
    /// The file the error is in (the crane file for crane errors, the case
    /// file for case errors).
    pub file: PathBuf,
    /// Dotted TOML key path of the offending value, e.g.
    /// `shock_absorber.delta2_m` or `base.heave[1].period_s`.
    pub field: Option<String>,
    /// 1-based line of the offending key or value, when known.
    pub line: Option<usize>,
    /// What is wrong: the rule broken and the offending value.
    pub message: String,
}

/// Longest displayed [`ScenarioError`], in characters.
const MAX_MESSAGE: usize = 400;
/// Longest displayed file path of a [`ScenarioError`], in characters.
const MAX_PATH: usize = 200;
/// Longest displayed key path of a [`ScenarioError`], in characters.
const MAX_FIELD: usize = 120;

impl fmt::Display for ScenarioError {
    /// One line, whatever the file holds: whitespace is collapsed, a long
    /// path keeps its head and tail, long quoted values and keys are cut to
    /// a prefix and `… (N more characters)` ([`crate::message`]), and the
    /// whole line to 400 characters.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let file = self.file.display().to_string();
        let mut text = message::one_line(&message::cut_middle(&file, MAX_PATH));
        text.push_str(": ");
        if let Some(line) = self.line {
            text.push_str(&format!("line {line}: "));
        }
        if let Some(field) = &self.field {
            text.push_str(&message::one_line(&message::cut(field, MAX_FIELD, 80)));
            text.push_str(": ");
        }
        text.push_str(&message::one_line(&self.message));
        f.write_str(&message::cap(&text, MAX_MESSAGE))
    }
}

/// Reads a case file and the crane file it names, and validates both.
///
/// The case file's `crane` key is a path relative to the case file's folder
/// (or absolute). Errors in the case file name the case file; errors in the
/// crane file, including a crane file that cannot be read, name the crane
/// file.
pub fn load_scenario(case_path: &Path) -> Result<Loaded, ScenarioError> {
    let text = read_text(case_path, "case file")?;
    let (raw, index) = deserialize::<RawCase>(&text, case_path)?;
    let crane_path = case_path.parent().unwrap_or_else(|| Path::new("")).join(&raw.crane);
    let crane_text = read_text(&crane_path, "crane file").map_err(|mut e| {
        e.message = format!("{} (named by key `crane` in {})", e.message, case_path.display());
        e
    })?;
    let crane = parse_crane(&crane_text, &crane_path)?;
    let ctx = Ctx { file: case_path, index: &index };
    convert_case(raw, &ctx, crane)
}

/// What a scenario file holds, by its top-level keys.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FileKind {
    /// A load case: it names its crane file with the top-level key `crane`.
    Case,
    /// A crane description (no `crane` key).
    Crane,
}

/// Whether the file at `path` is a case file or a crane file, from its
/// top-level keys (it is parsed as TOML, not yet validated).
pub fn file_kind(path: &Path) -> Result<FileKind, ScenarioError> {
    let text = read_text(path, "scenario file")?;
    let (table, _) = deserialize::<toml::Table>(&text, path)?;
    Ok(if table.contains_key("crane") { FileKind::Case } else { FileKind::Crane })
}

/// Reads and validates a crane file.
pub fn load_crane(path: &Path) -> Result<CraneDescription, ScenarioError> {
    let text = read_text(path, "crane file")?;
    parse_crane(&text, path)
}

/// Validates the text of a crane file. `file` is used only in messages.
pub fn parse_crane(text: &str, file: &Path) -> Result<CraneDescription, ScenarioError> {
    let (raw, index) = deserialize::<RawCrane>(text, file)?;
    let ctx = Ctx { file, index: &index };
    convert_crane(raw, &ctx)
}

/// Validates the text of a case file against an already validated crane.
/// `file` is used only in messages. The case's `crane` key must be present
/// but is not followed: `crane` is the crane used.
pub fn parse_case(text: &str, file: &Path, crane: CraneDescription) -> Result<Loaded, ScenarioError> {
    let (raw, index) = deserialize::<RawCase>(text, file)?;
    let ctx = Ctx { file, index: &index };
    convert_case(raw, &ctx, crane)
}

// ---------------------------------------------------------------------------
// Reading and deserializing
// ---------------------------------------------------------------------------

/// Largest scenario file read, in bytes: 4 MiB (scenario files are a few
/// kB). A larger file is refused without being read further.
pub const MAX_FILE_BYTES: u64 = 4 * 1024 * 1024;

/// What a file that is not a regular file is, for a message.
fn file_type_name(meta: &std::fs::Metadata) -> &'static str {
    let t = meta.file_type();
    if t.is_dir() {
        return "a folder";
    }
    #[cfg(unix)]
    {
        use std::os::unix::fs::FileTypeExt as _;
        if t.is_fifo() {
            return "a named pipe (FIFO)";
        }
        if t.is_char_device() || t.is_block_device() {
            return "a device";
        }
        if t.is_socket() {
            return "a socket";
        }
    }
    "not a file"
}

/// Reads a scenario file: a regular file (a symbolic link to one is
/// followed) of at most [`MAX_FILE_BYTES`], in UTF-8. A device, pipe,
/// socket or folder is refused before it is opened, so that neither
/// `/dev/zero` nor a FIFO is read from.
fn read_text(path: &Path, what: &str) -> Result<String, ScenarioError> {
    use std::io::Read as _;
    let err = |reason: String| ScenarioError {
        file: path.to_path_buf(),
        field: None,
        line: None,
        message: format!("cannot read {what} {}: {reason}", path.display()),
    };
    let meta = std::fs::metadata(path).map_err(|e| err(e.to_string()))?;
    if !meta.is_file() {
        return Err(err(format!("it is {}, not a regular file", file_type_name(&meta))));
    }
    let too_large = || {
        err(format!(
            "larger than the limit of {} MiB ({MAX_FILE_BYTES} bytes) for a scenario file",
            MAX_FILE_BYTES / (1024 * 1024)
        ))
    };
    if meta.len() > MAX_FILE_BYTES {
        return Err(too_large());
    }
    let file = std::fs::File::open(path).map_err(|e| err(e.to_string()))?;
    let mut bytes = Vec::with_capacity(meta.len() as usize);
    file.take(MAX_FILE_BYTES + 1).read_to_end(&mut bytes).map_err(|e| err(e.to_string()))?;
    if bytes.len() as u64 > MAX_FILE_BYTES {
        return Err(too_large());
    }
    String::from_utf8(bytes)
        .map_err(|e| err(format!("not UTF-8 text (invalid byte at offset {})", e.utf8_error().valid_up_to())))
}

/// One key or array element of a parsed document: its dotted path, the span
/// of its key (none for array elements) and of its value.
struct Node {
    path: String,
    key: Option<Range<usize>>,
    value: Range<usize>,
}

/// Where every key of a document is, for line numbers and key paths.
struct Index {
    text_lines: Vec<usize>,
    nodes: Vec<Node>,
}

impl Index {
    fn build(text: &str, root: &DeTable<'_>) -> Index {
        let mut nodes = Vec::new();
        index_table(root, "", &mut nodes);
        let text_lines = text.bytes().enumerate().filter(|&(_, b)| b == b'\n').map(|(i, _)| i).collect();
        Index { text_lines, nodes }
    }

    /// 1-based line of a byte offset.
    fn line_of(&self, offset: usize) -> usize {
        self.text_lines.partition_point(|&nl| nl < offset) + 1
    }

    /// Line of the value at `path`, or of its closest enclosing key.
    fn line_of_path(&self, path: &str) -> Option<usize> {
        let mut p = path;
        loop {
            if let Some(n) = self.nodes.iter().find(|n| n.path == p) {
                let at = n.key.as_ref().map_or(n.value.start, |k| k.start);
                return Some(self.line_of(at));
            }
            match p.rfind(['.', '[']) {
                Some(i) => p = &p[..i],
                None => return None,
            }
        }
    }

    /// Dotted path of the key or value a toml error span points at; "" for
    /// the document root.
    fn path_at(&self, span: &Range<usize>) -> String {
        if span.is_empty() {
            // toml reports fields missing from the root table at 0..0.
            return String::new();
        }
        // A value that is exactly the span: the deepest one (an array-of-
        // tables header is the span of both the array and its element).
        let exact = self.nodes.iter().filter(|n| n.value == *span).max_by_key(|n| n.path.len());
        if let Some(n) = exact {
            return n.path.clone();
        }
        if let Some(n) = self.nodes.iter().find(|n| n.key.as_ref().is_some_and(|k| k.contains(&span.start))) {
            return n.path.clone();
        }
        self.nodes
            .iter()
            .filter(|n| n.value.start <= span.start && span.end <= n.value.end)
            .min_by_key(|n| (n.value.end - n.value.start, usize::MAX - n.path.len()))
            .map(|n| n.path.clone())
            .unwrap_or_default()
    }
}

fn index_table(table: &DeTable<'_>, prefix: &str, nodes: &mut Vec<Node>) {
    for (k, v) in table.iter() {
        let path = if prefix.is_empty() { k.get_ref().to_string() } else { format!("{prefix}.{}", k.get_ref()) };
        nodes.push(Node { path: path.clone(), key: Some(k.span()), value: v.span() });
        index_value(v.get_ref(), &path, nodes);
    }
}

fn index_value(value: &DeValue<'_>, path: &str, nodes: &mut Vec<Node>) {
    match value {
        DeValue::Table(t) => index_table(t, path, nodes),
        DeValue::Array(a) => {
            for (i, e) in a.iter().enumerate() {
                let p = format!("{path}[{i}]");
                nodes.push(Node { path: p.clone(), key: None, value: e.span() });
                index_value(e.get_ref(), &p, nodes);
            }
        }
        _ => {}
    }
}

/// The backquoted name in a toml message such as "missing field `mass_kg`".
fn quoted_after<'m>(message: &'m str, prefix: &str) -> Option<&'m str> {
    let rest = message.strip_prefix(prefix)?.strip_prefix('`')?;
    rest.split('`').next()
}

fn one_line(s: &str) -> String {
    s.split_whitespace().collect::<Vec<_>>().join(" ")
}

fn deserialize<T: DeserializeOwned>(text: &str, file: &Path) -> Result<(T, Index), ScenarioError> {
    let root = DeTable::parse(text).map_err(|e| {
        // A syntax error: no key applies, only a line.
        let line = e.span().map(|span| {
            let before = &text.as_bytes()[..span.start.min(text.len())];
            before.iter().filter(|&&b| b == b'\n').count() + 1
        });
        ScenarioError { file: file.to_path_buf(), field: None, line, message: one_line(e.message()) }
    })?;
    let index = Index::build(text, root.get_ref());
    match toml::from_str::<T>(text) {
        Ok(raw) => Ok((raw, index)),
        Err(e) => {
            let message = one_line(e.message());
            let Some(span) = e.span() else {
                return Err(ScenarioError { file: file.to_path_buf(), field: None, line: None, message });
            };
            let mut field = index.path_at(&span);
            if let Some(missing) = quoted_after(&message, "missing field ") {
                if !field.is_empty() {
                    field.push('.');
                }
                field.push_str(missing);
            }
            let line = if span.start == 0 && span.end == 0 { None } else { Some(index.line_of(span.start)) };
            Err(ScenarioError { file: file.to_path_buf(), field: (!field.is_empty()).then_some(field), line, message })
        }
    }
}

// ---------------------------------------------------------------------------
// Bounds
// ---------------------------------------------------------------------------
//
// Every numeric key has a range, in the unit of its file; all of them are
// here. Each range holds every real offshore crane and sea state with a wide
// margin. Outside it a value is not physical, and it makes the arithmetic
// overflow (NaN or inf in the results), the equations so stiff that the run
// crawls, or the output grow without limit. docs/scenario.md shows each
// range in the rule column of its key (a test below checks that it does).

/// The admissible range of one kind of value, in the unit of the file.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Bound {
    lo: f64,
    hi: f64,
    /// `lo` itself is refused.
    lo_open: bool,
    /// `hi` itself is refused.
    hi_open: bool,
    /// Unit, as messages show it; "" for a pure number.
    unit: &'static str,
    /// The range in words, for messages; "" for none.
    words: &'static str,
}

impl Bound {
    const fn new(lo: f64, hi: f64, unit: &'static str, words: &'static str) -> Bound {
        Bound { lo, hi, lo_open: false, hi_open: false, unit, words }
    }

    /// −hi … hi.
    const fn symmetric(hi: f64, unit: &'static str, words: &'static str) -> Bound {
        Bound::new(-hi, hi, unit, words)
    }

    const fn open_below(self) -> Bound {
        Bound { lo_open: true, ..self }
    }

    const fn open_above(self) -> Bound {
        Bound { hi_open: true, ..self }
    }

    fn contains(&self, v: f64) -> bool {
        let above = if self.lo_open { v > self.lo } else { v >= self.lo };
        let below = if self.hi_open { v < self.hi } else { v <= self.hi };
        above && below
    }

    /// The range as the rule column of docs/scenario.md writes it, e.g.
    /// `1e-3 … 1e10` or `1e-12 … 0.1 (0.1 excluded)`.
    #[cfg(test)]
    fn doc(&self) -> String {
        let (lo, hi) = (short(self.lo), short(self.hi));
        match (self.lo_open, self.hi_open) {
            (false, false) => format!("{lo} … {hi}"),
            (true, false) => format!("{lo} … {hi} ({lo} excluded)"),
            (false, true) => format!("{lo} … {hi} ({hi} excluded)"),
            (true, true) => format!("{lo} … {hi} (both excluded)"),
        }
    }

    /// The range with its unit, for messages: `between 1e-3 and 1e10 kg (a
    /// gram to 10⁷ t)`.
    fn rule(&self) -> String {
        let (lo, hi) = (short(self.lo), short(self.hi));
        let space = if self.unit.is_empty() || self.unit.starts_with('°') { "" } else { " " };
        let strictly = if self.lo_open && self.hi_open { "strictly " } else { "" };
        let mut notes: Vec<String> = Vec::new();
        if !self.words.is_empty() {
            notes.push(self.words.to_string());
        }
        match (self.lo_open, self.hi_open) {
            (true, false) => notes.push(format!("{lo} excluded")),
            (false, true) => notes.push(format!("{hi} excluded")),
            _ => {}
        }
        let notes = if notes.is_empty() { String::new() } else { format!(" ({})", notes.join("; ")) };
        format!("{strictly}between {lo} and {hi}{space}{}{notes}", self.unit)
    }

    /// `v` if it is finite and in range, else the message: the rule and `v`.
    fn check(&self, v: f64) -> Result<f64, String> {
        if !v.is_finite() {
            return Err(format!("must be a finite number, got {v} (nan and inf are not accepted)"));
        }
        if self.contains(v) {
            return Ok(v);
        }
        let rule = self.rule();
        let got = shown(v);
        Err(if self.lo == 0.0 && !self.lo_open && v < 0.0 {
            format!("must not be negative (≥ 0), got {got}; it must lie {rule}")
        } else if self.lo >= 0.0 && v <= 0.0 {
            format!("must be positive (> 0), got {got}; it must lie {rule}")
        } else {
            format!("must lie {rule}, got {got}")
        })
    }
}

/// Masses of the members and the king frame.
const MASS: Bound = Bound::new(1e-3, 1e10, "kg", "a gram to 10⁷ t");
/// Mass of the load (hook block and rope included). Below 0.1 kg the
/// rope–load oscillation, ω² = falls·EA/(L·m), is so fast that the run
/// crawls (a gram on LC-1 does not finish in a minute).
const LOAD_MASS: Bound = Bound::new(0.1, 1e10, "kg", "0.1 kg to 10⁷ t");
/// Mass of the shock absorber sheave with the cylinder's moving parts:
/// lighter than a kilogram, the sheave between the stiff rope and the stiff
/// characteristic makes the equations absurdly stiff (8e-4 kg crawls).
const SHEAVE_MASS: Bound = Bound::new(1.0, 1e10, "kg", "a kilogram to 10⁷ t");
/// Central moments of inertia of the king frame: a gram at 3 cm to 10⁷ t at
/// a radius of gyration of 10 m.
const INERTIA: Bound = Bound::new(1e-6, 1e12, "kg·m²", "");
/// Drum inertia of the hoist winch (drive train reduced to the drum; the
/// reference has 2 500 kg·m²); below 1 kg·m² the drum on the stiff rope
/// makes the run crawl (1e-3 kg·m² on LC-3 does not finish in a minute).
const DRUM_INERTIA: Bound = Bound::new(1.0, 1e12, "kg·m²", "");
/// Positive lengths: heights, the boom length, radii, radii of gyration,
/// the hook's distance below the tip.
const LENGTH: Bound = Bound::new(1e-3, 1e4, "m", "a millimetre to 10 km");
/// Hoist rope slack at t = 0 (0 is a rope just taut).
const SLACK: Bound = Bound::new(0.0, 1e4, "m", "");
/// Each coordinate of a point or displacement.
const COORDINATE: Bound = Bound::symmetric(1e4, "m", "10 km either way");
/// Section stiffnesses EI and GJ of the members (the reference crane's lie
/// between 4e9 and 9e10 N·m²).
const SECTION_STIFFNESS: Bound = Bound::new(1e3, 1e15, "N·m²", "");
/// Axial stiffness EA of one rope fall: a steel wire rope a metre thick
/// has EA ≈ 5e10 N.
const ROPE_EA: Bound = Bound::new(1e3, 1e11, "N", "");
/// Damping times τ (b = τ·c) of the structure and the ropes; the reference
/// values are a few ms, and beyond 10 s every mode is overdamped many times.
const DAMPING_TIME: Bound = Bound::new(0.0, 10.0, "s", "");
/// Hook-to-tip distance at which the anti-two-block limit trips.
const TWO_BLOCK_DISTANCE: Bound = Bound::new(0.1, 100.0, "m", "");
/// Gravitational acceleration.
const GRAVITY: Bound = Bound::new(0.01, 100.0, "m/s²", "");
/// Rope falls (a whole number).
const FALLS: (u32, u32) = (1, 100);
/// Luffing angle at which the luffing rope's unstretched length is set.
const REFERENCE_ANGLE: Bound = Bound::new(0.0, 90.0, "°", "").open_below().open_above();
/// Shock absorber forces S₁ and S₂ (up to the weight of 10⁵ t).
const SA_FORCE: Bound = Bound::new(1.0, 1e9, "N", "");
/// Shock absorber strokes Δ₁, Δ₂ and Δmax.
const STROKE: Bound = Bound::new(1e-3, 10.0, "m", "");
/// Safety stroke Δsafe.
const SAFE_STROKE: Bound = Bound::new(0.0, 10.0, "m", "");
/// Rounding parameter a of (3.27)–(3.29). Near 1 the factor
/// e^{βaΔ} = e^{(2−a)/(a−1)} of (3.29) explodes: it overflows below
/// a ≈ 1.0014, and a = 1.001 already stops the run.
const ROUNDING: Bound = Bound::new(1.01, 10.0, "", "");
/// Viscous damping of the shock absorber: 80 times the critical damping of
/// the reference sheave on its stiff slope; more locks the sheave and makes
/// the run crawl (1e9 N·s/m does).
const SA_DAMPING: Bound = Bound::new(0.0, 1e7, "N·s/m", "");
/// Stiffness of the bottoming stop (the reference has 1e9 N/m).
const STOP_STIFFNESS: Bound = Bound::new(1e3, 1e12, "N/m", "");
/// Stall torque of the hoist motor at the drum.
const WINCH_TORQUE: Bound = Bound::new(1.0, 1e8, "N·m", "");
/// Rated and no-load speed of the hoist motor at the drum.
const WINCH_SPEED: Bound = Bound::new(1e-3, 1e3, "rad/s", "");
/// Cruise hook speed and luffing rope speed (offshore cranes: up to a few m/s).
const ROPE_SPEED: Bound = Bound::symmetric(20.0, "m/s", "");
/// Cruise slew rate (LC-3 slews at 2 °/s); 90 °/s is 15 turns a minute.
const SLEW_RATE: Bound = Bound::symmetric(90.0, "°/s", "");
/// Ramp, start and stop times of the drives.
const DRIVE_TIME: Bound = Bound::new(0.0, 1e5, "s", "");
/// Drift velocity of the base or the vessel, each component.
const DRIFT_VELOCITY: Bound = Bound::symmetric(50.0, "m/s", "");
/// Amplitude of a translation term (the highest waves are about 30 m).
const AMPLITUDE: Bound = Bound::symmetric(100.0, "m", "");
/// Amplitude of a rotation term.
const ANGULAR_AMPLITUDE: Bound = Bound::symmetric(45.0, "°", "");
/// Period of a series term.
const PERIOD: Bound = Bound::new(0.1, 1e4, "s", "");
/// Circular frequency of a series term: the periods of [`PERIOD`].
const OMEGA: Bound = Bound::new(2.0 * PI / 1e4, 2.0 * PI / 0.1, "rad/s", "periods of 0.1 s to 1e4 s");
/// Phase of a series term.
const PHASE: Bound = Bound::symmetric(1e3, "rad", "");
/// End time of a run: a millisecond to 27.8 h (a 3-hour sea state is 1.08e4 s).
const T_END: Bound = Bound::new(1e-3, 1e5, "s", "");
/// Relative tolerance of the adaptive integrators: below 1e-12 (4 500
/// times the machine epsilon) the error estimates are rounding noise.
const RTOL: Bound = Bound::new(1e-12, 0.1, "", "").open_above();
/// Absolute tolerance: below 1e-14 it is under the rounding error of the
/// states (2.2e-16 times tens of metres) and the step size collapses.
const ATOL: Bound = Bound::new(1e-14, 1.0, "", "");
/// Fixed step of rk4 (also at most `t_end_s`).
const RK4_STEP: Bound = Bound::new(1e-7, 1.0, "s", "");
/// Most fixed RK4 steps of a run: 10⁸ steps of four evaluations take about
/// ten minutes on the rigid crane, hours on a flexible one.
pub const MAX_RK4_STEPS: f64 = 1e8;
/// Interval between rows of the time series (also at most `t_end_s`, and
/// within [`MAX_TIME_SERIES_ROWS`]).
const OUTPUT_INTERVAL: Bound = Bound::new(1e-6, 1e5, "s", "");

/// The most rows a time series may have: ⌈t_end_s / output_interval_s⌉ + 1
/// ≤ 2 000 000. A row is one [`Sample`](crate::results::Sample) (224 bytes),
/// so the series takes at most about 0.45 GB in memory and about 1 GB as
/// CSV, which a data frame still reads whole. The reference cases have
/// 5 001 to 15 001 rows; a 3-hour sea state fits with an output interval of
/// 5.5 ms.
pub const MAX_TIME_SERIES_ROWS: u64 = 2_000_000;

/// A number of a bound, short: `1e-3`, `0.01`, `62.83`, `1e10`.
fn short(x: f64) -> String {
    let a = x.abs();
    if x == 0.0 {
        return "0".into();
    }
    let trim = |s: String| if s.contains('.') { s.trim_end_matches('0').trim_end_matches('.').to_string() } else { s };
    if (1e-2..1e3).contains(&a) {
        let decimals = (3 - a.log10().floor() as i32).max(0) as usize;
        trim(format!("{x:.decimals$}"))
    } else {
        let s = format!("{x:.3e}");
        let (mantissa, exponent) = s.split_once('e').unwrap_or((&s, "0"));
        format!("{}e{exponent}", trim(mantissa.to_string()))
    }
}

/// An offending value, exact, in exponent form when very large or small:
/// `-22000`, `1e308`, `5e-324`.
fn shown(v: f64) -> String {
    let a = v.abs();
    if a == 0.0 || (1e-4..1e6).contains(&a) {
        format!("{v}")
    } else {
        format!("{v:e}")
    }
}

/// `x` rounded up (`up`) or down to three significant digits.
fn round3(x: f64, up: bool) -> f64 {
    if !(x.is_finite() && x > 0.0) {
        return x;
    }
    let round = |y: f64| if up { y.ceil() } else { y.floor() };
    // Scale by a power of ten that is exact, so that 199 × 0.1 is 19.9.
    let e = x.log10().floor() as i32 - 2;
    if e >= 0 {
        let p = 10f64.powi(e);
        round(x / p) * p
    } else {
        let q = 10f64.powi(-e);
        round(x * q) / q
    }
}

/// Rows of the time series of a run: one at t = 0, one every
/// `output_interval` up to `t_end`, one at `t_end`: ⌈t_end / output_interval⌉ + 1
/// (as a float: it may be astronomically large for inputs not yet checked).
pub fn time_series_rows(t_end: f64, output_interval: f64) -> f64 {
    (t_end / output_interval).ceil() + 1.0
}

/// A run setting outside its bounds.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{key}: {message}")]
pub struct RunBoundError {
    /// The case file key the rule is about: `run.t_end_s`, `run.rtol`,
    /// `run.atol`, `run.step_s` or `run.output_interval_s`.
    pub key: &'static str,
    /// The rule broken and the offending value, one line.
    pub message: String,
}

/// Checks the run length and the output interval against the bounds of
/// `[run]` (docs/scenario.md): `t_end` in 1e-3 … 1e5 s, `output_interval`
/// in 1e-6 s … `t_end`, and at most [`MAX_TIME_SERIES_ROWS`] rows. Returns
/// the number of rows. The reader of case files applies it; a program that
/// changes `t_end` or `output_interval` (the CLI's `--t-end`) should apply
/// it again before the run.
pub fn check_time_series(t_end: f64, output_interval: f64) -> Result<u64, RunBoundError> {
    let fail = |key, message| Err(RunBoundError { key, message });
    let t_end = match T_END.check(t_end) {
        Ok(t) => t,
        Err(m) => return fail("run.t_end_s", m),
    };
    let interval = match OUTPUT_INTERVAL.check(output_interval) {
        Ok(v) => v,
        Err(m) => return fail("run.output_interval_s", m),
    };
    if interval > t_end {
        return fail(
            "run.output_interval_s",
            format!("must not exceed t_end_s = {} s, got {} s", shown(t_end), shown(interval)),
        );
    }
    let rows = time_series_rows(t_end, interval);
    let max = MAX_TIME_SERIES_ROWS as f64;
    if rows > max {
        let gb = max * std::mem::size_of::<crate::results::Sample>() as f64 / 1e9;
        let mut least = round3(t_end / (max - 1.0), true);
        while time_series_rows(t_end, least) > max {
            least = round3(least * (1.0 + 1e-3), true);
        }
        let most = round3(interval * (max - 1.0), false).min(t_end);
        return fail(
            "run.output_interval_s",
            format!(
                "⌈t_end_s / output_interval_s⌉ + 1 = ⌈{} s / {} s⌉ + 1 = {} rows of time series, more than the limit \
                 of {MAX_TIME_SERIES_ROWS} (about {gb:.2} GB in memory); raise output_interval_s to at least {} s or \
                 shorten t_end_s to at most {} s",
                shown(t_end),
                shown(interval),
                rows as u64,
                short(least),
                short(most),
            ),
        );
    }
    Ok(rows as u64)
}

/// Checks every setting of a run against the bounds of `[run]`
/// (docs/scenario.md): the run length, the integrator's tolerances
/// (`rtol` in 1e-12 … 0.1, 0.1 excluded; `atol` in 1e-14 … 1) or its fixed
/// step (1e-7 … 1 s and at most `t_end`), and [`check_time_series`]. The
/// reader of case files applies it; a program that changes the settings of
/// a loaded scenario (the CLI's `--t-end`, `--rtol`, `--step`) should apply
/// it again before the run.
pub fn check_run(run: &RunSettings) -> Result<(), RunBoundError> {
    let fail = |key, message| Err(RunBoundError { key, message });
    if let Err(m) = T_END.check(run.t_end) {
        return fail("run.t_end_s", m);
    }
    match run.integrator {
        IntegratorChoice::Adaptive { rtol, atol } | IntegratorChoice::Stiff { rtol, atol } => {
            if let Err(m) = RTOL.check(rtol) {
                return fail("run.rtol", m);
            }
            if let Err(m) = ATOL.check(atol) {
                return fail("run.atol", m);
            }
        }
        IntegratorChoice::Rk4 { step } => {
            if let Err(m) = RK4_STEP.check(step) {
                return fail("run.step_s", m);
            }
            if step > run.t_end {
                return fail(
                    "run.step_s",
                    format!("must not exceed t_end_s = {} s, got {} s", shown(run.t_end), shown(step)),
                );
            }
            let steps = run.t_end / step;
            if steps > MAX_RK4_STEPS {
                return fail(
                    "run.step_s",
                    format!(
                        "t_end_s / step_s = {} s / {} s = {} fixed steps, more than the limit of {} (hours of \
                         computing): raise step_s to at least {} s, shorten t_end_s, or use integrator = \
                         \"adaptive\"",
                        shown(run.t_end),
                        shown(step),
                        shown(steps.ceil()),
                        shown(MAX_RK4_STEPS),
                        shown(run.t_end / MAX_RK4_STEPS)
                    ),
                );
            }
        }
    }
    check_time_series(run.t_end, run.output_interval).map(|_| ())
}

// ---------------------------------------------------------------------------
// Validation helpers
// ---------------------------------------------------------------------------

struct Ctx<'a> {
    file: &'a Path,
    index: &'a Index,
}

type Res<T> = Result<T, ScenarioError>;

impl Ctx<'_> {
    fn err(&self, field: &str, message: impl Into<String>) -> ScenarioError {
        ScenarioError {
            file: self.file.to_path_buf(),
            field: Some(field.to_string()),
            line: self.index.line_of_path(field),
            message: message.into(),
        }
    }

    /// `v` if it is finite and within `bound`.
    fn in_range(&self, key: &str, v: f64, bound: &Bound) -> Res<f64> {
        bound.check(v).map_err(|m| self.err(key, m))
    }

    /// A point or vector, each component within `bound`.
    fn vec3_in(&self, key: &str, v: [f64; 3], bound: &Bound) -> Res<Vector3<f64>> {
        for (i, (&c, axis)) in v.iter().zip(["x", "y", "z"]).enumerate() {
            bound.check(c).map_err(|m| self.err(key, format!("component {} ({axis}) {m}", i + 1)))?;
        }
        Ok(Vector3::new(v[0], v[1], v[2]))
    }

    fn falls(&self, key: &str, n: u32) -> Res<u32> {
        let (lo, hi) = FALLS;
        if (lo..=hi).contains(&n) {
            Ok(n)
        } else {
            Err(self.err(key, format!("must be a whole number from {lo} to {hi}, got {n}")))
        }
    }

    /// A key given where it has no meaning.
    fn not_allowed<T>(&self, key: &str, given: &Option<T>, why: &str) -> Res<()> {
        if given.is_some() {
            Err(self.err(key, format!("not allowed {why}")))
        } else {
            Ok(())
        }
    }

    fn required<T: Copy>(&self, key: &str, given: Option<T>, why: &str) -> Res<T> {
        given.ok_or_else(|| self.err(key, format!("missing required key {why}")))
    }
}

fn join(prefix: &str, key: &str) -> String {
    format!("{prefix}.{key}")
}

// ---------------------------------------------------------------------------
// Crane file
// ---------------------------------------------------------------------------

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawCrane {
    name: String,
    gravity_m_s2: Option<f64>,
    structural_damping_time_s: f64,
    pedestal: RawPedestal,
    king: RawKing,
    a_frame: RawAFrame,
    boom: RawBoom,
    shock_absorber: RawShockAbsorber,
    hoist_rope: RawHoistRope,
    luffing_rope: RawLuffingRope,
    hoist_winch: RawWinch,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawPedestal {
    height_m: f64,
    mass_kg: f64,
    radius_m: f64,
    #[serde(rename = "bending_stiffness_N_m2")]
    bending_stiffness: f64,
    #[serde(rename = "torsional_stiffness_N_m2")]
    torsional_stiffness: f64,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawKing {
    mass_kg: f64,
    centre_of_mass_m: [f64; 3],
    inertia_kg_m2: [f64; 3],
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawAFrame {
    foot_m: [f64; 3],
    height_m: f64,
    mass_kg: f64,
    radius_of_gyration_m: f64,
    #[serde(rename = "bending_stiffness_N_m2")]
    bending_stiffness: f64,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawBoom {
    foot_pin_m: [f64; 3],
    length_m: f64,
    mass_kg: f64,
    radius_of_gyration_m: f64,
    #[serde(rename = "bending_stiffness_luffing_N_m2")]
    bending_stiffness_luffing: f64,
    #[serde(rename = "bending_stiffness_slewing_N_m2")]
    bending_stiffness_slewing: f64,
    #[serde(rename = "torsional_stiffness_N_m2")]
    torsional_stiffness: f64,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawShockAbsorber {
    sheave_mass_kg: f64,
    rest_position_m: [f64; 3],
    #[serde(rename = "s1_N")]
    s1: f64,
    #[serde(rename = "s2_N")]
    s2: f64,
    delta1_m: f64,
    delta2_m: f64,
    a: f64,
    #[serde(rename = "damping_N_s_m")]
    damping: f64,
    max_stroke_m: f64,
    #[serde(rename = "stop_stiffness_N_m")]
    stop_stiffness: f64,
    safe_stroke_m: Option<f64>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawHoistRope {
    #[serde(rename = "ea_N")]
    ea: f64,
    damping_time_s: f64,
    drum_m: [f64; 3],
    drum_radius_m: f64,
    guide_sheave_m: [f64; 3],
    tip_sheave_m: [f64; 3],
    falls: u32,
    two_block_distance_m: Option<f64>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawLuffingRope {
    #[serde(rename = "ea_N")]
    ea: f64,
    damping_time_s: f64,
    drum_m: [f64; 3],
    bridle_m: [f64; 3],
    falls: u32,
    reference_angle_deg: f64,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawWinch {
    drum_inertia_kg_m2: f64,
    #[serde(rename = "stall_torque_N_m")]
    stall_torque: f64,
    rated_speed_rad_s: f64,
    no_load_speed_rad_s: f64,
}

const DEFAULT_GRAVITY: f64 = 9.81;
/// The anti-two-block switch trips with the hook 2 m below the tip sheave.
const DEFAULT_TWO_BLOCK_DISTANCE: f64 = 2.0;
const DEFAULT_SAFE_STROKE: f64 = 0.05;

fn convert_crane(raw: RawCrane, ctx: &Ctx<'_>) -> Res<CraneDescription> {
    let gravity = ctx.in_range("gravity_m_s2", raw.gravity_m_s2.unwrap_or(DEFAULT_GRAVITY), &GRAVITY)?;
    let structural_damping_time =
        ctx.in_range("structural_damping_time_s", raw.structural_damping_time_s, &DAMPING_TIME)?;

    let p = &raw.pedestal;
    let pedestal = Pedestal {
        height: ctx.in_range("pedestal.height_m", p.height_m, &LENGTH)?,
        mass: ctx.in_range("pedestal.mass_kg", p.mass_kg, &MASS)?,
        radius: ctx.in_range("pedestal.radius_m", p.radius_m, &LENGTH)?,
        bending_stiffness: ctx.in_range("pedestal.bending_stiffness_N_m2", p.bending_stiffness, &SECTION_STIFFNESS)?,
        torsional_stiffness: ctx.in_range(
            "pedestal.torsional_stiffness_N_m2",
            p.torsional_stiffness,
            &SECTION_STIFFNESS,
        )?,
    };

    let k = &raw.king;
    let king = KingFrame {
        mass: ctx.in_range("king.mass_kg", k.mass_kg, &MASS)?,
        centre_of_mass: ctx.vec3_in("king.centre_of_mass_m", k.centre_of_mass_m, &COORDINATE)?,
        inertia: ctx.vec3_in("king.inertia_kg_m2", k.inertia_kg_m2, &INERTIA)?,
    };

    let a = &raw.a_frame;
    let a_frame = AFrame {
        foot: ctx.vec3_in("a_frame.foot_m", a.foot_m, &COORDINATE)?,
        height: ctx.in_range("a_frame.height_m", a.height_m, &LENGTH)?,
        mass: ctx.in_range("a_frame.mass_kg", a.mass_kg, &MASS)?,
        radius_of_gyration: ctx.in_range("a_frame.radius_of_gyration_m", a.radius_of_gyration_m, &LENGTH)?,
        bending_stiffness: ctx.in_range("a_frame.bending_stiffness_N_m2", a.bending_stiffness, &SECTION_STIFFNESS)?,
    };

    let b = &raw.boom;
    let boom = Boom {
        foot_pin: ctx.vec3_in("boom.foot_pin_m", b.foot_pin_m, &COORDINATE)?,
        length: ctx.in_range("boom.length_m", b.length_m, &LENGTH)?,
        mass: ctx.in_range("boom.mass_kg", b.mass_kg, &MASS)?,
        radius_of_gyration: ctx.in_range("boom.radius_of_gyration_m", b.radius_of_gyration_m, &LENGTH)?,
        bending_stiffness_luffing: ctx.in_range(
            "boom.bending_stiffness_luffing_N_m2",
            b.bending_stiffness_luffing,
            &SECTION_STIFFNESS,
        )?,
        bending_stiffness_slewing: ctx.in_range(
            "boom.bending_stiffness_slewing_N_m2",
            b.bending_stiffness_slewing,
            &SECTION_STIFFNESS,
        )?,
        torsional_stiffness: ctx.in_range(
            "boom.torsional_stiffness_N_m2",
            b.torsional_stiffness,
            &SECTION_STIFFNESS,
        )?,
    };

    let shock_absorber = convert_shock_absorber(&raw.shock_absorber, ctx)?;

    let h = &raw.hoist_rope;
    let hoist_rope = HoistRope {
        ea: ctx.in_range("hoist_rope.ea_N", h.ea, &ROPE_EA)?,
        damping_time: ctx.in_range("hoist_rope.damping_time_s", h.damping_time_s, &DAMPING_TIME)?,
        drum: ctx.vec3_in("hoist_rope.drum_m", h.drum_m, &COORDINATE)?,
        drum_radius: ctx.in_range("hoist_rope.drum_radius_m", h.drum_radius_m, &LENGTH)?,
        guide_sheave: ctx.vec3_in("hoist_rope.guide_sheave_m", h.guide_sheave_m, &COORDINATE)?,
        tip_sheave: ctx.vec3_in("hoist_rope.tip_sheave_m", h.tip_sheave_m, &COORDINATE)?,
        falls: ctx.falls("hoist_rope.falls", h.falls)?,
        two_block_distance: ctx.in_range(
            "hoist_rope.two_block_distance_m",
            h.two_block_distance_m.unwrap_or(DEFAULT_TWO_BLOCK_DISTANCE),
            &TWO_BLOCK_DISTANCE,
        )?,
    };

    let l = &raw.luffing_rope;
    let angle = ctx.in_range("luffing_rope.reference_angle_deg", l.reference_angle_deg, &REFERENCE_ANGLE)?;
    let luffing_rope = LuffingRope {
        ea: ctx.in_range("luffing_rope.ea_N", l.ea, &ROPE_EA)?,
        damping_time: ctx.in_range("luffing_rope.damping_time_s", l.damping_time_s, &DAMPING_TIME)?,
        drum: ctx.vec3_in("luffing_rope.drum_m", l.drum_m, &COORDINATE)?,
        bridle: ctx.vec3_in("luffing_rope.bridle_m", l.bridle_m, &COORDINATE)?,
        falls: ctx.falls("luffing_rope.falls", l.falls)?,
        reference_angle: angle.to_radians(),
    };

    let w = &raw.hoist_winch;
    let rated_speed = ctx.in_range("hoist_winch.rated_speed_rad_s", w.rated_speed_rad_s, &WINCH_SPEED)?;
    let no_load_speed = ctx.in_range("hoist_winch.no_load_speed_rad_s", w.no_load_speed_rad_s, &WINCH_SPEED)?;
    if no_load_speed <= rated_speed {
        return Err(ctx.err(
            "hoist_winch.no_load_speed_rad_s",
            format!(
                "must be greater than rated_speed_rad_s = {rated_speed} (the torque falls from the rated to the \
                 no-load speed), got {no_load_speed}"
            ),
        ));
    }
    let hoist_winch = WinchMotor {
        drum_inertia: ctx.in_range("hoist_winch.drum_inertia_kg_m2", w.drum_inertia_kg_m2, &DRUM_INERTIA)?,
        stall_torque: ctx.in_range("hoist_winch.stall_torque_N_m", w.stall_torque, &WINCH_TORQUE)?,
        rated_speed,
        no_load_speed,
    };

    check_reeving(&boom, &a_frame, &shock_absorber, &hoist_rope, &luffing_rope, ctx)?;

    Ok(CraneDescription {
        name: raw.name,
        gravity,
        pedestal,
        king,
        a_frame,
        boom,
        structural_damping_time,
        shock_absorber,
        hoist_rope,
        luffing_rope,
        hoist_winch,
    })
}

/// Least distance between consecutive points of a rope's path, m. A rope
/// segment of (nearly) zero length has no direction: its force turns over as
/// the points pass each other, and the equations become singular or crawl.
const MIN_SEGMENT: f64 = 0.1;

/// The ropes' paths in the undeformed crane at the luffing rope's reference
/// angle, and the shock absorber sheave over every stroke the model admits
/// (−Δmax … 2Δmax), keep their points at least [`MIN_SEGMENT`] apart.
fn check_reeving(
    boom: &Boom,
    a_frame: &AFrame,
    sa: &ShockAbsorber,
    hoist: &HoistRope,
    luffing: &LuffingRope,
    ctx: &Ctx<'_>,
) -> Res<()> {
    let (s, c) = luffing.reference_angle.sin_cos();
    // A point of {4} in {2}: the boom turned by Ry(−ψ) about its foot pin.
    let in_2 = |p: &Vector3<f64>| boom.foot_pin + Vector3::new(p.x * c - p.z * s, p.y, p.x * s + p.z * c);
    let apex = a_frame.foot + Vector3::new(0.0, 0.0, a_frame.height);
    let pairs = [
        ("hoist_rope.guide_sheave_m", "the hoist drum (hoist_rope.drum_m)", hoist.drum, in_2(&hoist.guide_sheave)),
        (
            "hoist_rope.tip_sheave_m",
            "the guide sheave (hoist_rope.guide_sheave_m)",
            hoist.guide_sheave,
            hoist.tip_sheave,
        ),
        ("luffing_rope.drum_m", "the A-frame apex", luffing.drum, apex),
        ("luffing_rope.bridle_m", "the A-frame apex", apex, in_2(&luffing.bridle)),
    ];
    for (key, other, a, b) in pairs {
        let d = (a - b).norm();
        if d.is_nan() || d < MIN_SEGMENT {
            return Err(ctx.err(
                key,
                format!(
                    "lies {d:.3} m from {other} (at the reference angle, structure undeformed); the rope between \
                     them must be at least {MIN_SEGMENT} m long"
                ),
            ));
        }
    }
    // The sheave slides along −x of {4}: p(u) = rest − u·x̂, u in −Δmax … 2Δmax.
    let g = hoist.guide_sheave;
    let from = sa.rest_position + Vector3::new(sa.max_stroke, 0.0, 0.0);
    let to = sa.rest_position - Vector3::new(2.0 * sa.max_stroke, 0.0, 0.0);
    let along = to - from;
    let f = ((g - from).dot(&along) / along.norm_squared()).clamp(0.0, 1.0);
    let d = (from + f * along - g).norm();
    if d.is_nan() || d < MIN_SEGMENT {
        return Err(ctx.err(
            "shock_absorber.rest_position_m",
            format!(
                "puts the sheave within {d:.3} m of the guide sheave hoist_rope.guide_sheave_m somewhere in its \
                 stroke range −max_stroke_m … 2·max_stroke_m; the rope loop between them must stay at least \
                 {MIN_SEGMENT} m long"
            ),
        ));
    }
    Ok(())
}

fn convert_shock_absorber(s: &RawShockAbsorber, ctx: &Ctx<'_>) -> Res<ShockAbsorber> {
    const P: &str = "shock_absorber";
    let sheave_mass = ctx.in_range("shock_absorber.sheave_mass_kg", s.sheave_mass_kg, &SHEAVE_MASS)?;
    let rest_position = ctx.vec3_in("shock_absorber.rest_position_m", s.rest_position_m, &COORDINATE)?;
    for (key, v, bound) in [
        ("s1_N", s.s1, &SA_FORCE),
        ("s2_N", s.s2, &SA_FORCE),
        ("delta1_m", s.delta1_m, &STROKE),
        ("delta2_m", s.delta2_m, &STROKE),
    ] {
        ctx.in_range(&join(P, key), v, bound)?;
    }
    // The order of S1, S2, Δ1, Δ2, a > 1 and a soft working range: the
    // characteristic's own rules; then the bound of a.
    let characteristic = Characteristic::new(s.s1, s.s2, s.delta1_m, s.delta2_m, s.a).map_err(|e| {
        let key = match e.field {
            "s1" => "s1_N",
            "s2" => "s2_N",
            "delta1" => "delta1_m",
            "delta2" => "delta2_m",
            "a" => "a",
            other => other,
        };
        ctx.err(&join(P, key), e.rule)
    })?;
    ctx.in_range("shock_absorber.a", s.a, &ROUNDING)?;
    let damping = ctx.in_range("shock_absorber.damping_N_s_m", s.damping, &SA_DAMPING)?;
    let max_stroke = ctx.in_range("shock_absorber.max_stroke_m", s.max_stroke_m, &STROKE)?;
    if max_stroke <= s.delta2_m {
        return Err(ctx.err(
            "shock_absorber.max_stroke_m",
            format!("must be greater than delta2_m = {} m, got {max_stroke} m", s.delta2_m),
        ));
    }
    let stop_stiffness = ctx.in_range("shock_absorber.stop_stiffness_N_m", s.stop_stiffness, &STOP_STIFFNESS)?;
    let safe_stroke =
        ctx.in_range("shock_absorber.safe_stroke_m", s.safe_stroke_m.unwrap_or(DEFAULT_SAFE_STROKE), &SAFE_STROKE)?;
    Ok(ShockAbsorber { sheave_mass, rest_position, characteristic, damping, max_stroke, stop_stiffness, safe_stroke })
}

/// Doubts about a valid crane, one line each.
fn crane_warnings(crane: &CraneDescription) -> Vec<String> {
    let mut out = Vec::new();
    let sa = &crane.shock_absorber;
    let admissible = sa.max_stroke - sa.safe_stroke;
    let delta2 = sa.characteristic.delta2();
    if delta2 > admissible {
        out.push(format!(
            "crane \"{}\": shock_absorber.delta2_m = {delta2} m is longer than max_stroke_m − safe_stroke_m = {} m \
             − {} m = {admissible} m; the paper (§2) keeps the working stroke Δ2 below Δmax − Δsafe so that the \
             piston does not reach the bottom in normal operation",
            message::one_line(&message::cut(&crane.name, message::MAX_QUOTED, 40)),
            sa.max_stroke,
            sa.safe_stroke
        ));
    }
    out
}

// ---------------------------------------------------------------------------
// Case file
// ---------------------------------------------------------------------------

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawCase {
    name: String,
    description: Option<String>,
    crane: String,
    shock_absorber: Option<bool>,
    run: RawRun,
    base: Option<RawMotion>,
    vessel: RawMotion,
    load: RawLoad,
    hoist: RawHoist,
    slew: Option<RawSlew>,
    luffing: Option<RawLuffing>,
    structure: Option<RawStructure>,
}

#[derive(Deserialize, Default)]
#[serde(deny_unknown_fields)]
struct RawStructure {
    pedestal_elements: Option<i64>,
    a_frame_elements: Option<i64>,
    boom_elements: Option<i64>,
}

#[derive(Deserialize, Clone, Copy, PartialEq)]
#[serde(rename_all = "lowercase")]
enum FormulationKind {
    Recursive,
    Trace,
}

#[derive(Deserialize, Clone, Copy, PartialEq)]
#[serde(rename_all = "lowercase")]
enum IntegratorKind {
    Adaptive,
    Stiff,
    Rk4,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawRun {
    t_end_s: f64,
    integrator: Option<IntegratorKind>,
    rtol: Option<f64>,
    atol: Option<f64>,
    step_s: Option<f64>,
    output_interval_s: Option<f64>,
    formulation: Option<FormulationKind>,
}

#[derive(Deserialize, Default)]
#[serde(deny_unknown_fields)]
struct RawMotion {
    rest_position_m: Option<[f64; 3]>,
    velocity_m_s: Option<[f64; 3]>,
    #[serde(default)]
    surge: Vec<RawLinearTerm>,
    #[serde(default)]
    sway: Vec<RawLinearTerm>,
    #[serde(default)]
    heave: Vec<RawLinearTerm>,
    #[serde(default)]
    roll: Vec<RawAngularTerm>,
    #[serde(default)]
    pitch: Vec<RawAngularTerm>,
    #[serde(default)]
    yaw: Vec<RawAngularTerm>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawLinearTerm {
    amplitude_m: f64,
    period_s: Option<f64>,
    omega_rad_s: Option<f64>,
    phase_rad: Option<f64>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawAngularTerm {
    amplitude_deg: f64,
    period_s: Option<f64>,
    omega_rad_s: Option<f64>,
    phase_rad: Option<f64>,
}

#[derive(Deserialize, Clone, Copy, PartialEq)]
#[serde(rename_all = "snake_case")]
enum StartKind {
    OnDeck,
    FixedToDeck,
    InAir,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawLoad {
    mass_kg: f64,
    resting_point_m: Option<[f64; 3]>,
    start: StartKind,
    slack_m: Option<f64>,
    below_tip_m: Option<f64>,
    offset_m: Option<[f64; 3]>,
}

#[derive(Deserialize, Clone, Copy, PartialEq)]
#[serde(rename_all = "lowercase")]
enum DriveKind {
    Kinematic,
    Force,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawHoist {
    drive: DriveKind,
    hook_speed_m_s: Option<f64>,
    ramp_s: Option<f64>,
    start_s: Option<f64>,
    stop_s: Option<f64>,
    two_block: Option<TwoBlockKind>,
}

#[derive(Deserialize, Clone, Copy, PartialEq)]
#[serde(rename_all = "snake_case")]
enum TwoBlockKind {
    StopHoist,
    EndRun,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawSlew {
    rate_deg_s: f64,
    ramp_s: Option<f64>,
    start_s: Option<f64>,
    stop_s: Option<f64>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawLuffing {
    rope_speed_m_s: f64,
    ramp_s: Option<f64>,
    start_s: Option<f64>,
    stop_s: Option<f64>,
}

const DEFAULT_RTOL: f64 = 1e-7;
/// The stiff integrator's default: peaks within 0.01 % on the flexible LC-2.
const DEFAULT_STIFF_RTOL: f64 = 1e-4;
const DEFAULT_ATOL: f64 = 1e-9;
const DEFAULT_RK4_STEP: f64 = 1e-4;
const DEFAULT_OUTPUT_INTERVAL: f64 = 0.002;
const DEFAULT_RESTING_POINT: [f64; 3] = [0.0, 0.0, 2.0];
const DEFAULT_SLACK: f64 = 1.0;

fn convert_case(raw: RawCase, ctx: &Ctx<'_>, crane: CraneDescription) -> Res<Loaded> {
    let trace = raw.run.formulation == Some(FormulationKind::Trace);
    let structure = convert_structure(raw.structure.as_ref(), ctx, trace)?;
    let run = convert_run(&raw.run, ctx, !structure.is_rigid())?;
    let base = match &raw.base {
        Some(m) => convert_motion(m, "base", false, ctx)?,
        None => RigidMotion::default(),
    };
    let vessel = convert_motion(&raw.vessel, "vessel", true, ctx)?;
    let load = convert_load(&raw.load, ctx)?;
    let hoist = convert_hoist(&raw.hoist, ctx)?;
    let two_block = match raw.hoist.two_block.unwrap_or(TwoBlockKind::StopHoist) {
        TwoBlockKind::StopHoist => TwoBlockAction::StopHoist,
        TwoBlockKind::EndRun => TwoBlockAction::EndRun,
    };
    let slew = match &raw.slew {
        Some(s) => {
            let speed =
                Speed { key: "rate_deg_s", si: s.rate_deg_s.to_radians(), file: s.rate_deg_s, bound: &SLEW_RATE };
            profile(ctx, "slew", speed, s.ramp_s, s.start_s, s.stop_s)?
        }
        None => SpeedProfile::STILL,
    };
    let luffing = match &raw.luffing {
        Some(l) => {
            let speed =
                Speed { key: "rope_speed_m_s", si: l.rope_speed_m_s, file: l.rope_speed_m_s, bound: &ROPE_SPEED };
            profile(ctx, "luffing", speed, l.ramp_s, l.start_s, l.stop_s)?
        }
        None => SpeedProfile::STILL,
    };
    let shock_absorber = raw.shock_absorber.unwrap_or(true);
    let warnings = if shock_absorber { crane_warnings(&crane) } else { Vec::new() };
    let case = LoadCase {
        name: raw.name,
        description: raw.description.unwrap_or_default(),
        base,
        vessel,
        load,
        hoist,
        two_block,
        slew,
        luffing,
        shock_absorber,
        structure,
        run,
    };
    Ok(Loaded { scenario: Scenario { crane, case }, warnings })
}

/// Most segments a member may have with the recursive formulation. The
/// beam tests converge far below it; the stiff integrator's dense W-solve
/// grows as n³ with the 3·n coordinates a member brings, and 50 segments in
/// every member (355 coordinates) run LC-2 in about 6 s (BENCHMARKS.md).
pub const MAX_ELEMENTS: i64 = 50;
/// Most segments a member may have with the trace formulation, whose cost
/// grows much faster: 20 in every member run LC-2 in about 14 s.
pub const MAX_ELEMENTS_TRACE: i64 = 20;

fn convert_structure(r: Option<&RawStructure>, ctx: &Ctx<'_>, trace: bool) -> Res<Discretization> {
    let Some(r) = r else { return Ok(Discretization::RIGID) };
    let (max, why) = if trace { (MAX_ELEMENTS_TRACE, " with formulation = \"trace\"") } else { (MAX_ELEMENTS, "") };
    let count = |key: &str, v: Option<i64>| -> Res<usize> {
        let v = v.unwrap_or(0);
        if !(0..=max).contains(&v) {
            return Err(ctx.err(key, format!("must be a whole number from 0 (rigid) to {max}{why}, got {v}")));
        }
        Ok(v as usize)
    };
    Ok(Discretization {
        pedestal: count("structure.pedestal_elements", r.pedestal_elements)?,
        a_frame: count("structure.a_frame_elements", r.a_frame_elements)?,
        boom: count("structure.boom_elements", r.boom_elements)?,
    })
}

/// `flexible`: some member has elements, so the equations are stiff and the
/// stiff integrator is the default.
fn convert_run(r: &RawRun, ctx: &Ctx<'_>, flexible: bool) -> Res<RunSettings> {
    let kind = r.integrator.unwrap_or(if flexible { IntegratorKind::Stiff } else { IntegratorKind::Adaptive });
    let integrator = match kind {
        IntegratorKind::Adaptive | IntegratorKind::Stiff => {
            ctx.not_allowed("run.step_s", &r.step_s, "with an adaptive integrator (only with \"rk4\")")?;
            let default = if kind == IntegratorKind::Stiff { DEFAULT_STIFF_RTOL } else { DEFAULT_RTOL };
            let (rtol, atol) = (r.rtol.unwrap_or(default), r.atol.unwrap_or(DEFAULT_ATOL));
            if kind == IntegratorKind::Stiff {
                IntegratorChoice::Stiff { rtol, atol }
            } else {
                IntegratorChoice::Adaptive { rtol, atol }
            }
        }
        IntegratorKind::Rk4 => {
            let why = "with integrator = \"rk4\" (only with \"adaptive\" or \"stiff\"; the rk4 step is step_s)";
            ctx.not_allowed("run.rtol", &r.rtol, why)?;
            ctx.not_allowed("run.atol", &r.atol, why)?;
            IntegratorChoice::Rk4 { step: r.step_s.unwrap_or(DEFAULT_RK4_STEP) }
        }
    };
    // The default interval, for a run shorter than it, is the whole run.
    let output_interval = match r.output_interval_s {
        Some(v) => v,
        None if r.t_end_s.is_finite() && r.t_end_s > 0.0 => DEFAULT_OUTPUT_INTERVAL.min(r.t_end_s),
        None => DEFAULT_OUTPUT_INTERVAL,
    };
    let formulation = match r.formulation.unwrap_or(FormulationKind::Recursive) {
        FormulationKind::Recursive => Formulation::Recursive,
        FormulationKind::Trace => Formulation::Trace,
    };
    let run = RunSettings { t_end: r.t_end_s, integrator, output_interval, formulation };
    check_run(&run).map_err(|e| {
        // With the default interval, a series too long is the run length's
        // doing: name the key the file gives.
        let key = if e.key == "run.output_interval_s" && r.output_interval_s.is_none() { "run.t_end_s" } else { e.key };
        ctx.err(key, e.message)
    })?;
    Ok(run)
}

/// One series term as written in the file, amplitude in file units.
struct TermIn {
    amplitude: f64,
    period: Option<f64>,
    omega: Option<f64>,
    phase: Option<f64>,
}

/// One series term; `amp_key` names the amplitude key, `amp_bound` bounds
/// it in the file's unit, `to_si` converts it (1 for m, π/180 for degrees).
fn harmonic(ctx: &Ctx<'_>, term: &str, amp_key: &str, amp_bound: &Bound, to_si: f64, t: TermIn) -> Res<Harmonic> {
    let amplitude = ctx.in_range(&join(term, amp_key), t.amplitude, amp_bound)? * to_si;
    let (period, omega, phase) = (t.period, t.omega, t.phase);
    let omega = match (period, omega) {
        (Some(p), None) => 2.0 * PI / ctx.in_range(&join(term, "period_s"), p, &PERIOD)?,
        (None, Some(w)) => ctx.in_range(&join(term, "omega_rad_s"), w, &OMEGA)?,
        (Some(_), Some(_)) => {
            return Err(ctx.err(term, "give exactly one of period_s and omega_rad_s, not both"));
        }
        (None, None) => return Err(ctx.err(term, "give exactly one of period_s and omega_rad_s; neither is given")),
    };
    let phase = ctx.in_range(&join(term, "phase_rad"), phase.unwrap_or(0.0), &PHASE)?;
    Ok(Harmonic { amplitude, omega, phase })
}

fn convert_motion(m: &RawMotion, prefix: &str, rest_required: bool, ctx: &Ctx<'_>) -> Res<RigidMotion> {
    let rest_key = join(prefix, "rest_position_m");
    let rest_position = match m.rest_position_m {
        Some(p) => ctx.vec3_in(&rest_key, p, &COORDINATE)?,
        None if rest_required => {
            return Err(ctx.err(
                &rest_key,
                format!("missing required key (the position of the origin of [{prefix}] in {{0}} at rest, e.g. [22.0, 0.0, -20.0])"),
            ));
        }
        None => Vector3::zeros(),
    };
    let velocity = match m.velocity_m_s {
        Some(v) => ctx.vec3_in(&join(prefix, "velocity_m_s"), v, &DRIFT_VELOCITY)?,
        None => Vector3::zeros(),
    };
    let mut series: [Vec<Harmonic>; 6] = Default::default();
    for (slot, (name, terms)) in series.iter_mut().zip([("surge", &m.surge), ("sway", &m.sway), ("heave", &m.heave)]) {
        for (i, t) in terms.iter().enumerate() {
            let term = format!("{prefix}.{name}[{i}]");
            let t = TermIn { amplitude: t.amplitude_m, period: t.period_s, omega: t.omega_rad_s, phase: t.phase_rad };
            slot.push(harmonic(ctx, &term, "amplitude_m", &AMPLITUDE, 1.0, t)?);
        }
    }
    for (slot, (name, terms)) in series[3..].iter_mut().zip([("roll", &m.roll), ("pitch", &m.pitch), ("yaw", &m.yaw)]) {
        for (i, t) in terms.iter().enumerate() {
            let term = format!("{prefix}.{name}[{i}]");
            let t = TermIn { amplitude: t.amplitude_deg, period: t.period_s, omega: t.omega_rad_s, phase: t.phase_rad };
            slot.push(harmonic(ctx, &term, "amplitude_deg", &ANGULAR_AMPLITUDE, PI / 180.0, t)?);
        }
    }
    Ok(RigidMotion { rest_position, velocity, series })
}

fn convert_load(l: &RawLoad, ctx: &Ctx<'_>) -> Res<Load> {
    let mass = ctx.in_range("load.mass_kg", l.mass_kg, &LOAD_MASS)?;
    let resting_point =
        ctx.vec3_in("load.resting_point_m", l.resting_point_m.unwrap_or(DEFAULT_RESTING_POINT), &COORDINATE)?;
    let start = match l.start {
        StartKind::InAir => {
            let why = "with start = \"in_air\" (only with \"on_deck\" or \"fixed_to_deck\")";
            ctx.not_allowed("load.slack_m", &l.slack_m, why)?;
            let below = ctx.required(
                "load.below_tip_m",
                l.below_tip_m,
                "with start = \"in_air\" (the hook's distance below the tip sheave, m)",
            )?;
            let below_tip = ctx.in_range("load.below_tip_m", below, &LENGTH)?;
            let offset = ctx.vec3_in("load.offset_m", l.offset_m.unwrap_or([0.0; 3]), &COORDINATE)?;
            LoadStart::InAir { below_tip, offset }
        }
        kind @ (StartKind::OnDeck | StartKind::FixedToDeck) => {
            let name = if kind == StartKind::OnDeck { "on_deck" } else { "fixed_to_deck" };
            let why = format!("with start = \"{name}\" (only with \"in_air\")");
            ctx.not_allowed("load.below_tip_m", &l.below_tip_m, &why)?;
            ctx.not_allowed("load.offset_m", &l.offset_m, &why)?;
            let slack = ctx.in_range("load.slack_m", l.slack_m.unwrap_or(DEFAULT_SLACK), &SLACK)?;
            if kind == StartKind::OnDeck {
                LoadStart::OnDeck { slack }
            } else {
                LoadStart::FixedToDeck { slack }
            }
        }
    };
    Ok(Load { mass, resting_point, start })
}

fn convert_hoist(h: &RawHoist, ctx: &Ctx<'_>) -> Res<HoistDrive> {
    match h.drive {
        DriveKind::Force => {
            let why = "with drive = \"force\" (only with \"kinematic\"; the force-driven hoist follows [hoist_winch] of the crane file)";
            ctx.not_allowed("hoist.hook_speed_m_s", &h.hook_speed_m_s, why)?;
            ctx.not_allowed("hoist.ramp_s", &h.ramp_s, why)?;
            ctx.not_allowed("hoist.start_s", &h.start_s, why)?;
            ctx.not_allowed("hoist.stop_s", &h.stop_s, why)?;
            Ok(HoistDrive::Force)
        }
        DriveKind::Kinematic => {
            let speed = ctx.required(
                "hoist.hook_speed_m_s",
                h.hook_speed_m_s,
                "with drive = \"kinematic\" (the hook speed, m/s)",
            )?;
            let speed = Speed { key: "hook_speed_m_s", si: speed, file: speed, bound: &ROPE_SPEED };
            let p = profile(ctx, "hoist", speed, h.ramp_s, h.start_s, h.stop_s)?;
            Ok(HoistDrive::Kinematic(p))
        }
    }
}

/// The cruise speed of a drive: its key, its value converted to SI, the
/// value as written (checked against `bound`, in the file's unit).
struct Speed<'b> {
    key: &'static str,
    si: f64,
    file: f64,
    bound: &'b Bound,
}

/// A trapezoidal speed profile.
fn profile(
    ctx: &Ctx<'_>,
    prefix: &str,
    speed: Speed<'_>,
    ramp: Option<f64>,
    start: Option<f64>,
    stop: Option<f64>,
) -> Res<SpeedProfile> {
    ctx.in_range(&join(prefix, speed.key), speed.file, speed.bound)?;
    let ramp = ctx.in_range(&join(prefix, "ramp_s"), ramp.unwrap_or(0.0), &DRIVE_TIME)?;
    let start = ctx.in_range(&join(prefix, "start_s"), start.unwrap_or(0.0), &DRIVE_TIME)?;
    let stop = match stop {
        Some(s) => {
            let key = join(prefix, "stop_s");
            let s = ctx.in_range(&key, s, &DRIVE_TIME)?;
            if s < start + ramp {
                return Err(ctx.err(
                    &key,
                    format!(
                        "must be at least start_s + ramp_s = {start} s + {ramp} s = {} s (the drive must reach its \
                         speed before it slows down), got {s} s",
                        start + ramp
                    ),
                ));
            }
            Some(s)
        }
        None => None,
    };
    Ok(SpeedProfile { speed: speed.si, ramp, start, stop })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn display_forms() {
        let mut e = ScenarioError {
            file: PathBuf::from("a/b.toml"),
            field: Some("boom.mass_kg".into()),
            line: Some(7),
            message: "must be positive (> 0), got -1".into(),
        };
        assert_eq!(e.to_string(), "a/b.toml: line 7: boom.mass_kg: must be positive (> 0), got -1");
        e.line = None;
        assert_eq!(e.to_string(), "a/b.toml: boom.mass_kg: must be positive (> 0), got -1");
        e.field = None;
        e.line = Some(3);
        assert_eq!(e.to_string(), "a/b.toml: line 3: must be positive (> 0), got -1");
        e.line = None;
        assert_eq!(e.to_string(), "a/b.toml: must be positive (> 0), got -1");
    }

    fn index(text: &str) -> Index {
        Index::build(text, DeTable::parse(text).unwrap().get_ref())
    }

    #[test]
    fn key_paths_and_lines_from_spans() {
        let text = "a = 1\n[t]\nb = [1, 2]\nheave = [{x = 1}, {y = 2}]\n[[u.v]]\nw = 3\n[[u.v]]\nw = 4\n";
        let ix = index(text);
        assert_eq!(ix.line_of_path("a"), Some(1));
        assert_eq!(ix.line_of_path("t.b"), Some(3));
        assert_eq!(ix.line_of_path("t.heave[1].y"), Some(4));
        assert_eq!(ix.line_of_path("u.v[1].w"), Some(8));
        assert_eq!(ix.line_of_path("t.missing"), Some(2));
        assert_eq!(ix.line_of_path("nowhere"), None);
        let at = |s: &str| {
            let i = text.find(s).unwrap();
            ix.path_at(&(i..i + s.len()))
        };
        assert_eq!(at("y"), "t.heave[1].y");
        assert_eq!(at("{y = 2}"), "t.heave[1]");
        assert_eq!(at("[t]"), "t");
        assert_eq!(at("[1, 2]"), "t.b");
        assert_eq!(ix.path_at(&(0..0)), "");
    }

    #[test]
    fn syntax_error_has_a_line() {
        let e = parse_crane("name = 'x'\n[boom\n", Path::new("c.toml")).unwrap_err();
        assert_eq!(e.line, Some(2), "{e}");
        assert!(!e.to_string().contains('\n'));
    }

    #[test]
    fn numbers_in_messages() {
        for (x, text) in [
            (1e-3, "1e-3"),
            (1e10, "1e10"),
            (0.01, "0.01"),
            (100.0, "100"),
            (1e3, "1e3"),
            (-1e4, "-1e4"),
            (2.0 * PI / 0.1, "62.83"),
            (2.0 * PI / 1e4, "6.283e-4"),
            (1.01, "1.01"),
            (0.0, "0"),
            (1e-12, "1e-12"),
        ] {
            assert_eq!(short(x), text);
        }
        for (v, text) in [(-22000.0, "-22000"), (1e308, "1e308"), (5e-324, "5e-324"), (8e-4, "0.0008"), (1e6, "1e6")] {
            assert_eq!(shown(v), text);
        }
        assert_eq!(round3(1.50000075e-5, true), 1.51e-5);
        assert_eq!(round3(19.99999, false), 19.9);
    }

    #[test]
    fn bound_messages() {
        assert_eq!(MASS.check(1e-3), Ok(1e-3));
        assert_eq!(MASS.check(1e10), Ok(1e10));
        assert_eq!(MASS.check(1e308).unwrap_err(), "must lie between 1e-3 and 1e10 kg (a gram to 10⁷ t), got 1e308");
        assert_eq!(
            MASS.check(-22000.0).unwrap_err(),
            "must be positive (> 0), got -22000; it must lie between 1e-3 and 1e10 kg (a gram to 10⁷ t)"
        );
        assert_eq!(
            DAMPING_TIME.check(-1.0).unwrap_err(),
            "must not be negative (≥ 0), got -1; it must lie between 0 and 10 s"
        );
        assert_eq!(DAMPING_TIME.check(0.0), Ok(0.0));
        assert_eq!(REFERENCE_ANGLE.check(90.0).unwrap_err(), "must lie strictly between 0 and 90°, got 90");
        assert_eq!(
            REFERENCE_ANGLE.check(0.0).unwrap_err(),
            "must be positive (> 0), got 0; it must lie strictly between 0 and 90°"
        );
        assert_eq!(RTOL.check(0.1).unwrap_err(), "must lie between 1e-12 and 0.1 (0.1 excluded), got 0.1");
        assert_eq!(RTOL.check(1e-12), Ok(1e-12));
        assert_eq!(
            COORDINATE.check(-2e4).unwrap_err(),
            "must lie between -1e4 and 1e4 m (10 km either way), got -20000"
        );
        assert!(MASS.check(f64::NAN).unwrap_err().contains("finite"));
        assert!(MASS.check(f64::INFINITY).unwrap_err().contains("got inf"));
    }

    #[test]
    fn run_settings_checked_as_the_reader_does() {
        let run = |integrator, t_end, output_interval| RunSettings {
            t_end,
            integrator,
            output_interval,
            formulation: Formulation::Recursive,
        };
        let adaptive = |rtol, atol| IntegratorChoice::Adaptive { rtol, atol };
        assert_eq!(check_run(&run(adaptive(1e-7, 1e-9), 12.0, 0.002)), Ok(()));
        assert_eq!(check_run(&run(adaptive(1e-13, 1e-9), 12.0, 0.002)).unwrap_err().key, "run.rtol");
        let stiff = IntegratorChoice::Stiff { rtol: 1e-4, atol: 1e-300 };
        assert_eq!(check_run(&run(stiff, 12.0, 0.002)).unwrap_err().key, "run.atol");
        let rk4 = |step| IntegratorChoice::Rk4 { step };
        assert_eq!(check_run(&run(rk4(1e-4), 12.0, 0.002)), Ok(()));
        assert_eq!(check_run(&run(rk4(1e-8), 12.0, 0.002)).unwrap_err().key, "run.step_s");
        assert_eq!(check_run(&run(rk4(0.5), 0.25, 0.002)).unwrap_err().key, "run.step_s");
        assert_eq!(check_run(&run(rk4(1e-4), 1e6, 0.002)).unwrap_err().key, "run.t_end_s");
        // 1e-7 s steps are legal, but not 2e8 of them (hours of computing).
        assert_eq!(check_run(&run(rk4(1e-7), 10.0, 0.002)), Ok(()));
        let e = check_run(&run(rk4(1e-7), 20.0, 0.002)).unwrap_err();
        assert_eq!(e.key, "run.step_s");
        assert!(e.message.contains("at least 2e-7 s"), "{e}");
        let e = check_run(&run(rk4(1e-4), 1e4, 1e-6)).unwrap_err();
        assert_eq!(e.key, "run.output_interval_s");
        assert!(e.message.contains("10000000001 rows") && e.message.contains("at least 5.01e-3 s"), "{e}");
        // Every suggested interval and run length fits.
        for (t_end, interval) in [(30.0, 1e-5), (1e5, 1e-6), (10_800.0, 0.002), (12.0, 5e-6), (1e5, 0.05)] {
            let e = check_time_series(t_end, interval).unwrap_err();
            let after = |what: &str| -> f64 {
                let rest = e.message.split(what).nth(1).unwrap();
                rest.split(' ').next().unwrap().parse().unwrap()
            };
            assert!(check_time_series(t_end, after("at least ")).is_ok(), "{e}");
            assert!(check_time_series(after("at most "), interval).is_ok(), "{e}");
        }
    }

    /// docs/scenario.md shows the range of every numeric key in its rule
    /// column, and no numeric key lacks one.
    #[test]
    fn the_docs_show_every_bound() {
        let doc = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../../docs/scenario.md")).unwrap();
        let vector = |b: &Bound| format!("each component {}", b.doc());
        let each = |b: &Bound| format!("each {}", b.doc());
        let falls = format!("whole number {} … {}", FALLS.0, FALLS.1);
        let drive = |s: &'static str, speed: &'static str, b: &Bound| {
            vec![
                (s, speed, b.doc()),
                (s, "ramp_s", DRIVE_TIME.doc()),
                (s, "start_s", DRIVE_TIME.doc()),
                (s, "stop_s", DRIVE_TIME.doc()),
            ]
        };
        let mut expected: Vec<(&str, &str, String)> = vec![
            ("", "gravity_m_s2", GRAVITY.doc()),
            ("", "structural_damping_time_s", DAMPING_TIME.doc()),
            ("pedestal", "height_m", LENGTH.doc()),
            ("pedestal", "mass_kg", MASS.doc()),
            ("pedestal", "radius_m", LENGTH.doc()),
            ("pedestal", "bending_stiffness_N_m2", SECTION_STIFFNESS.doc()),
            ("pedestal", "torsional_stiffness_N_m2", SECTION_STIFFNESS.doc()),
            ("king", "mass_kg", MASS.doc()),
            ("king", "centre_of_mass_m", vector(&COORDINATE)),
            ("king", "inertia_kg_m2", each(&INERTIA)),
            ("a_frame", "foot_m", vector(&COORDINATE)),
            ("a_frame", "height_m", LENGTH.doc()),
            ("a_frame", "mass_kg", MASS.doc()),
            ("a_frame", "radius_of_gyration_m", LENGTH.doc()),
            ("a_frame", "bending_stiffness_N_m2", SECTION_STIFFNESS.doc()),
            ("boom", "foot_pin_m", vector(&COORDINATE)),
            ("boom", "length_m", LENGTH.doc()),
            ("boom", "mass_kg", MASS.doc()),
            ("boom", "radius_of_gyration_m", LENGTH.doc()),
            ("boom", "bending_stiffness_luffing_N_m2", SECTION_STIFFNESS.doc()),
            ("boom", "bending_stiffness_slewing_N_m2", SECTION_STIFFNESS.doc()),
            ("boom", "torsional_stiffness_N_m2", SECTION_STIFFNESS.doc()),
            ("shock_absorber", "sheave_mass_kg", SHEAVE_MASS.doc()),
            ("shock_absorber", "rest_position_m", vector(&COORDINATE)),
            ("shock_absorber", "s1_N", SA_FORCE.doc()),
            ("shock_absorber", "s2_N", SA_FORCE.doc()),
            ("shock_absorber", "delta1_m", STROKE.doc()),
            ("shock_absorber", "delta2_m", STROKE.doc()),
            ("shock_absorber", "a", ROUNDING.doc()),
            ("shock_absorber", "damping_N_s_m", SA_DAMPING.doc()),
            ("shock_absorber", "max_stroke_m", STROKE.doc()),
            ("shock_absorber", "stop_stiffness_N_m", STOP_STIFFNESS.doc()),
            ("shock_absorber", "safe_stroke_m", SAFE_STROKE.doc()),
            ("hoist_rope", "ea_N", ROPE_EA.doc()),
            ("hoist_rope", "damping_time_s", DAMPING_TIME.doc()),
            ("hoist_rope", "drum_m", vector(&COORDINATE)),
            ("hoist_rope", "drum_radius_m", LENGTH.doc()),
            ("hoist_rope", "guide_sheave_m", vector(&COORDINATE)),
            ("hoist_rope", "tip_sheave_m", vector(&COORDINATE)),
            ("hoist_rope", "falls", falls.clone()),
            ("hoist_rope", "two_block_distance_m", TWO_BLOCK_DISTANCE.doc()),
            ("luffing_rope", "ea_N", ROPE_EA.doc()),
            ("luffing_rope", "damping_time_s", DAMPING_TIME.doc()),
            ("luffing_rope", "drum_m", vector(&COORDINATE)),
            ("luffing_rope", "bridle_m", vector(&COORDINATE)),
            ("luffing_rope", "falls", falls),
            ("luffing_rope", "reference_angle_deg", REFERENCE_ANGLE.doc()),
            ("hoist_winch", "drum_inertia_kg_m2", DRUM_INERTIA.doc()),
            ("hoist_winch", "stall_torque_N_m", WINCH_TORQUE.doc()),
            ("hoist_winch", "rated_speed_rad_s", WINCH_SPEED.doc()),
            ("hoist_winch", "no_load_speed_rad_s", WINCH_SPEED.doc()),
            ("run", "t_end_s", T_END.doc()),
            ("run", "rtol", RTOL.doc()),
            ("run", "atol", ATOL.doc()),
            ("run", "step_s", RK4_STEP.doc()),
            ("run", "output_interval_s", OUTPUT_INTERVAL.doc()),
            ("base", "rest_position_m", vector(&COORDINATE)),
            ("base", "velocity_m_s", vector(&DRIFT_VELOCITY)),
            ("base", "amplitude_m", AMPLITUDE.doc()),
            ("base", "amplitude_deg", ANGULAR_AMPLITUDE.doc()),
            ("base", "period_s", PERIOD.doc()),
            ("base", "omega_rad_s", OMEGA.doc()),
            ("base", "phase_rad", PHASE.doc()),
            ("load", "mass_kg", LOAD_MASS.doc()),
            ("load", "resting_point_m", vector(&COORDINATE)),
            ("load", "slack_m", SLACK.doc()),
            ("load", "below_tip_m", LENGTH.doc()),
            ("load", "offset_m", vector(&COORDINATE)),
        ];
        expected.extend(drive("hoist", "hook_speed_m_s", &ROPE_SPEED));
        expected.extend(drive("slew", "rate_deg_s", &SLEW_RATE));
        expected.extend(drive("luffing", "rope_speed_m_s", &ROPE_SPEED));

        // (file part, table, key) → (unit, rule) of every key row.
        let mut rows: Vec<(String, String, String, String, String)> = Vec::new();
        let (mut part, mut table) = (String::new(), String::new());
        let first_code = |s: &str| s.split('`').nth(1).unwrap_or("").trim_matches(['[', ']']).to_string();
        for line in doc.lines() {
            if let Some(h) = line.strip_prefix("## ") {
                part = h.to_string();
                table.clear();
            } else if let Some(h) = line.strip_prefix("### ") {
                table = first_code(h);
            } else if line.starts_with("| `") && (part == "Crane file" || part == "Case file") {
                let cells: Vec<&str> = line.split(" | ").collect();
                rows.push((part.clone(), table.clone(), first_code(cells[0]), cells[1].into(), cells[3].into()));
            }
        }
        for (table, key, range) in &expected {
            let found: Vec<_> = rows.iter().filter(|r| r.1 == *table && r.2 == *key).collect();
            assert_eq!(found.len(), 1, "[{table}] {key}: {} rows in the docs", found.len());
            assert!(found[0].4.contains(range.as_str()), "[{table}] {key}: rule `{}` lacks `{range}`", found[0].4);
        }
        for r in &rows {
            let numeric = r.3 != "–";
            let listed = expected.iter().any(|(t, k, _)| *t == r.1 && *k == r.2);
            assert!(!numeric || listed, "[{}] {}: a numeric key without a bound in this test", r.1, r.2);
        }
    }

    #[test]
    fn missing_field_gets_its_path() {
        let e = parse_crane("name = 'x'\n", Path::new("c.toml")).unwrap_err();
        assert_eq!(e.field.as_deref(), Some("structural_damping_time_s"), "{e}");
        assert!(e.message.contains("missing field"), "{e}");
    }
}
