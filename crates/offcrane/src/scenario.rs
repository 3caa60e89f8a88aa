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
//! Then every value is checked and converted to the SI description types of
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

    fn finite(&self, key: &str, v: f64) -> Res<f64> {
        if v.is_finite() {
            Ok(v)
        } else {
            Err(self.err(key, format!("must be a finite number, got {v} (nan and inf are not accepted)")))
        }
    }

    fn positive(&self, key: &str, v: f64) -> Res<f64> {
        let v = self.finite(key, v)?;
        if v > 0.0 {
            Ok(v)
        } else {
            Err(self.err(key, format!("must be positive (> 0), got {v}")))
        }
    }

    fn non_negative(&self, key: &str, v: f64) -> Res<f64> {
        let v = self.finite(key, v)?;
        if v >= 0.0 {
            Ok(v)
        } else {
            Err(self.err(key, format!("must not be negative (≥ 0), got {v}")))
        }
    }

    fn vec3(&self, key: &str, v: [f64; 3]) -> Res<Vector3<f64>> {
        for (i, (c, axis)) in v.iter().zip(["x", "y", "z"]).enumerate() {
            if !c.is_finite() {
                return Err(self.err(
                    key,
                    format!(
                        "component {} ({axis}) must be a finite number, got {c} (nan and inf are not accepted)",
                        i + 1
                    ),
                ));
            }
        }
        Ok(Vector3::new(v[0], v[1], v[2]))
    }

    fn falls(&self, key: &str, n: u32) -> Res<u32> {
        if n >= 1 {
            Ok(n)
        } else {
            Err(self.err(key, format!("must be at least 1, got {n}")))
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
    let gravity = ctx.positive("gravity_m_s2", raw.gravity_m_s2.unwrap_or(DEFAULT_GRAVITY))?;
    let structural_damping_time = ctx.non_negative("structural_damping_time_s", raw.structural_damping_time_s)?;

    let p = &raw.pedestal;
    let pedestal = Pedestal {
        height: ctx.positive("pedestal.height_m", p.height_m)?,
        mass: ctx.positive("pedestal.mass_kg", p.mass_kg)?,
        radius: ctx.positive("pedestal.radius_m", p.radius_m)?,
        bending_stiffness: ctx.positive("pedestal.bending_stiffness_N_m2", p.bending_stiffness)?,
        torsional_stiffness: ctx.positive("pedestal.torsional_stiffness_N_m2", p.torsional_stiffness)?,
    };

    let k = &raw.king;
    let inertia = ctx.vec3("king.inertia_kg_m2", k.inertia_kg_m2)?;
    if let Some(i) = inertia.iter().position(|&v| v <= 0.0) {
        return Err(ctx.err(
            "king.inertia_kg_m2",
            format!("every moment of inertia must be positive (> 0), got {} for component {}", inertia[i], i + 1),
        ));
    }
    let king = KingFrame {
        mass: ctx.positive("king.mass_kg", k.mass_kg)?,
        centre_of_mass: ctx.vec3("king.centre_of_mass_m", k.centre_of_mass_m)?,
        inertia,
    };

    let a = &raw.a_frame;
    let a_frame = AFrame {
        foot: ctx.vec3("a_frame.foot_m", a.foot_m)?,
        height: ctx.positive("a_frame.height_m", a.height_m)?,
        mass: ctx.positive("a_frame.mass_kg", a.mass_kg)?,
        radius_of_gyration: ctx.positive("a_frame.radius_of_gyration_m", a.radius_of_gyration_m)?,
        bending_stiffness: ctx.positive("a_frame.bending_stiffness_N_m2", a.bending_stiffness)?,
    };

    let b = &raw.boom;
    let boom = Boom {
        foot_pin: ctx.vec3("boom.foot_pin_m", b.foot_pin_m)?,
        length: ctx.positive("boom.length_m", b.length_m)?,
        mass: ctx.positive("boom.mass_kg", b.mass_kg)?,
        radius_of_gyration: ctx.positive("boom.radius_of_gyration_m", b.radius_of_gyration_m)?,
        bending_stiffness_luffing: ctx.positive("boom.bending_stiffness_luffing_N_m2", b.bending_stiffness_luffing)?,
        bending_stiffness_slewing: ctx.positive("boom.bending_stiffness_slewing_N_m2", b.bending_stiffness_slewing)?,
        torsional_stiffness: ctx.positive("boom.torsional_stiffness_N_m2", b.torsional_stiffness)?,
    };

    let shock_absorber = convert_shock_absorber(&raw.shock_absorber, ctx)?;

    let h = &raw.hoist_rope;
    let hoist_rope = HoistRope {
        ea: ctx.positive("hoist_rope.ea_N", h.ea)?,
        damping_time: ctx.non_negative("hoist_rope.damping_time_s", h.damping_time_s)?,
        drum: ctx.vec3("hoist_rope.drum_m", h.drum_m)?,
        drum_radius: ctx.positive("hoist_rope.drum_radius_m", h.drum_radius_m)?,
        guide_sheave: ctx.vec3("hoist_rope.guide_sheave_m", h.guide_sheave_m)?,
        tip_sheave: ctx.vec3("hoist_rope.tip_sheave_m", h.tip_sheave_m)?,
        falls: ctx.falls("hoist_rope.falls", h.falls)?,
        two_block_distance: {
            let key = "hoist_rope.two_block_distance_m";
            let d = ctx.finite(key, h.two_block_distance_m.unwrap_or(DEFAULT_TWO_BLOCK_DISTANCE))?;
            if !(0.1..=100.0).contains(&d) {
                return Err(ctx.err(key, format!("must lie between 0.1 and 100 m, got {d} m")));
            }
            d
        },
    };

    let l = &raw.luffing_rope;
    let angle_key = "luffing_rope.reference_angle_deg";
    let angle = ctx.finite(angle_key, l.reference_angle_deg)?;
    if !(angle > 0.0 && angle < 90.0) {
        return Err(ctx.err(angle_key, format!("must lie strictly between 0 and 90 degrees, got {angle}")));
    }
    let luffing_rope = LuffingRope {
        ea: ctx.positive("luffing_rope.ea_N", l.ea)?,
        damping_time: ctx.non_negative("luffing_rope.damping_time_s", l.damping_time_s)?,
        drum: ctx.vec3("luffing_rope.drum_m", l.drum_m)?,
        bridle: ctx.vec3("luffing_rope.bridle_m", l.bridle_m)?,
        falls: ctx.falls("luffing_rope.falls", l.falls)?,
        reference_angle: angle.to_radians(),
    };

    let w = &raw.hoist_winch;
    let rated_speed = ctx.positive("hoist_winch.rated_speed_rad_s", w.rated_speed_rad_s)?;
    let no_load_speed = ctx.positive("hoist_winch.no_load_speed_rad_s", w.no_load_speed_rad_s)?;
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
        drum_inertia: ctx.positive("hoist_winch.drum_inertia_kg_m2", w.drum_inertia_kg_m2)?,
        stall_torque: ctx.positive("hoist_winch.stall_torque_N_m", w.stall_torque)?,
        rated_speed,
        no_load_speed,
    };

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

fn convert_shock_absorber(s: &RawShockAbsorber, ctx: &Ctx<'_>) -> Res<ShockAbsorber> {
    const P: &str = "shock_absorber";
    let sheave_mass = ctx.positive("shock_absorber.sheave_mass_kg", s.sheave_mass_kg)?;
    let rest_position = ctx.vec3("shock_absorber.rest_position_m", s.rest_position_m)?;
    for (key, v) in [("s1_N", s.s1), ("s2_N", s.s2), ("delta1_m", s.delta1_m), ("delta2_m", s.delta2_m), ("a", s.a)] {
        ctx.finite(&join(P, key), v)?;
    }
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
    let damping = ctx.non_negative("shock_absorber.damping_N_s_m", s.damping)?;
    let max_stroke = ctx.positive("shock_absorber.max_stroke_m", s.max_stroke_m)?;
    if max_stroke <= s.delta2_m {
        return Err(ctx.err(
            "shock_absorber.max_stroke_m",
            format!("must be greater than delta2_m = {} m, got {max_stroke} m", s.delta2_m),
        ));
    }
    let stop_stiffness = ctx.positive("shock_absorber.stop_stiffness_N_m", s.stop_stiffness)?;
    let safe_stroke =
        ctx.non_negative("shock_absorber.safe_stroke_m", s.safe_stroke_m.unwrap_or(DEFAULT_SAFE_STROKE))?;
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
    let structure = convert_structure(raw.structure.as_ref(), ctx)?;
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
            profile(ctx, "slew", "rate_deg_s", s.rate_deg_s.to_radians(), s.rate_deg_s, s.ramp_s, s.start_s, s.stop_s)?
        }
        None => SpeedProfile::STILL,
    };
    let luffing = match &raw.luffing {
        Some(l) => profile(
            ctx,
            "luffing",
            "rope_speed_m_s",
            l.rope_speed_m_s,
            l.rope_speed_m_s,
            l.ramp_s,
            l.start_s,
            l.stop_s,
        )?,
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

/// Most segments a member may have (the cost grows with them; 200 is far
/// beyond convergence of the beam tests).
const MAX_ELEMENTS: i64 = 200;

fn convert_structure(r: Option<&RawStructure>, ctx: &Ctx<'_>) -> Res<Discretization> {
    let Some(r) = r else { return Ok(Discretization::RIGID) };
    let count = |key: &str, v: Option<i64>| -> Res<usize> {
        let v = v.unwrap_or(0);
        if !(0..=MAX_ELEMENTS).contains(&v) {
            return Err(ctx.err(key, format!("must be a whole number from 0 (rigid) to {MAX_ELEMENTS}, got {v}")));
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
    let t_end = ctx.positive("run.t_end_s", r.t_end_s)?;
    let kind = r.integrator.unwrap_or(if flexible { IntegratorKind::Stiff } else { IntegratorKind::Adaptive });
    let integrator = match kind {
        IntegratorKind::Adaptive | IntegratorKind::Stiff => {
            ctx.not_allowed("run.step_s", &r.step_s, "with an adaptive integrator (only with \"rk4\")")?;
            let default = if kind == IntegratorKind::Stiff { DEFAULT_STIFF_RTOL } else { DEFAULT_RTOL };
            let rtol = ctx.finite("run.rtol", r.rtol.unwrap_or(default))?;
            if !(rtol > 0.0 && rtol < 0.1) {
                return Err(ctx.err("run.rtol", format!("must lie strictly between 0 and 0.1, got {rtol}")));
            }
            let atol = ctx.positive("run.atol", r.atol.unwrap_or(DEFAULT_ATOL))?;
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
            IntegratorChoice::Rk4 { step: ctx.positive("run.step_s", r.step_s.unwrap_or(DEFAULT_RK4_STEP))? }
        }
    };
    let output_interval =
        ctx.positive("run.output_interval_s", r.output_interval_s.unwrap_or(DEFAULT_OUTPUT_INTERVAL))?;
    if output_interval > t_end {
        return Err(
            ctx.err("run.output_interval_s", format!("must not exceed t_end_s = {t_end} s, got {output_interval} s"))
        );
    }
    let formulation = match r.formulation.unwrap_or(FormulationKind::Recursive) {
        FormulationKind::Recursive => Formulation::Recursive,
        FormulationKind::Trace => Formulation::Trace,
    };
    Ok(RunSettings { t_end, integrator, output_interval, formulation })
}

/// One series term as written in the file, amplitude in file units.
struct TermIn {
    amplitude: f64,
    period: Option<f64>,
    omega: Option<f64>,
    phase: Option<f64>,
}

/// One series term; `amp_key` names the amplitude key, `to_si` converts the
/// amplitude (1 for m, π/180 for degrees).
fn harmonic(ctx: &Ctx<'_>, term: &str, amp_key: &str, to_si: f64, t: TermIn) -> Res<Harmonic> {
    let amplitude = ctx.finite(&join(term, amp_key), t.amplitude)? * to_si;
    let (period, omega, phase) = (t.period, t.omega, t.phase);
    let omega = match (period, omega) {
        (Some(p), None) => 2.0 * PI / ctx.positive(&join(term, "period_s"), p)?,
        (None, Some(w)) => ctx.positive(&join(term, "omega_rad_s"), w)?,
        (Some(_), Some(_)) => {
            return Err(ctx.err(term, "give exactly one of period_s and omega_rad_s, not both"));
        }
        (None, None) => return Err(ctx.err(term, "give exactly one of period_s and omega_rad_s; neither is given")),
    };
    let phase = ctx.finite(&join(term, "phase_rad"), phase.unwrap_or(0.0))?;
    Ok(Harmonic { amplitude, omega, phase })
}

fn convert_motion(m: &RawMotion, prefix: &str, rest_required: bool, ctx: &Ctx<'_>) -> Res<RigidMotion> {
    let rest_key = join(prefix, "rest_position_m");
    let rest_position = match m.rest_position_m {
        Some(p) => ctx.vec3(&rest_key, p)?,
        None if rest_required => {
            return Err(ctx.err(
                &rest_key,
                format!("missing required key (the position of the origin of [{prefix}] in {{0}} at rest, e.g. [22.0, 0.0, -20.0])"),
            ));
        }
        None => Vector3::zeros(),
    };
    let velocity = match m.velocity_m_s {
        Some(v) => ctx.vec3(&join(prefix, "velocity_m_s"), v)?,
        None => Vector3::zeros(),
    };
    let mut series: [Vec<Harmonic>; 6] = Default::default();
    for (slot, (name, terms)) in series.iter_mut().zip([("surge", &m.surge), ("sway", &m.sway), ("heave", &m.heave)]) {
        for (i, t) in terms.iter().enumerate() {
            let term = format!("{prefix}.{name}[{i}]");
            let t = TermIn { amplitude: t.amplitude_m, period: t.period_s, omega: t.omega_rad_s, phase: t.phase_rad };
            slot.push(harmonic(ctx, &term, "amplitude_m", 1.0, t)?);
        }
    }
    for (slot, (name, terms)) in series[3..].iter_mut().zip([("roll", &m.roll), ("pitch", &m.pitch), ("yaw", &m.yaw)]) {
        for (i, t) in terms.iter().enumerate() {
            let term = format!("{prefix}.{name}[{i}]");
            let t = TermIn { amplitude: t.amplitude_deg, period: t.period_s, omega: t.omega_rad_s, phase: t.phase_rad };
            slot.push(harmonic(ctx, &term, "amplitude_deg", PI / 180.0, t)?);
        }
    }
    Ok(RigidMotion { rest_position, velocity, series })
}

fn convert_load(l: &RawLoad, ctx: &Ctx<'_>) -> Res<Load> {
    let mass = ctx.positive("load.mass_kg", l.mass_kg)?;
    let resting_point = ctx.vec3("load.resting_point_m", l.resting_point_m.unwrap_or(DEFAULT_RESTING_POINT))?;
    let start = match l.start {
        StartKind::InAir => {
            let why = "with start = \"in_air\" (only with \"on_deck\" or \"fixed_to_deck\")";
            ctx.not_allowed("load.slack_m", &l.slack_m, why)?;
            let below = ctx.required(
                "load.below_tip_m",
                l.below_tip_m,
                "with start = \"in_air\" (the hook's distance below the tip sheave, m)",
            )?;
            let below_tip = ctx.positive("load.below_tip_m", below)?;
            let offset = ctx.vec3("load.offset_m", l.offset_m.unwrap_or([0.0; 3]))?;
            LoadStart::InAir { below_tip, offset }
        }
        kind @ (StartKind::OnDeck | StartKind::FixedToDeck) => {
            let name = if kind == StartKind::OnDeck { "on_deck" } else { "fixed_to_deck" };
            let why = format!("with start = \"{name}\" (only with \"in_air\")");
            ctx.not_allowed("load.below_tip_m", &l.below_tip_m, &why)?;
            ctx.not_allowed("load.offset_m", &l.offset_m, &why)?;
            let slack = ctx.non_negative("load.slack_m", l.slack_m.unwrap_or(DEFAULT_SLACK))?;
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
            let p = profile(ctx, "hoist", "hook_speed_m_s", speed, speed, h.ramp_s, h.start_s, h.stop_s)?;
            Ok(HoistDrive::Kinematic(p))
        }
    }
}

/// A trapezoidal speed profile. `speed_si` is the speed converted to SI,
/// `speed_file` the value as written (checked for finiteness and quoted).
#[allow(clippy::too_many_arguments)]
fn profile(
    ctx: &Ctx<'_>,
    prefix: &str,
    speed_key: &str,
    speed_si: f64,
    speed_file: f64,
    ramp: Option<f64>,
    start: Option<f64>,
    stop: Option<f64>,
) -> Res<SpeedProfile> {
    ctx.finite(&join(prefix, speed_key), speed_file)?;
    let ramp = ctx.non_negative(&join(prefix, "ramp_s"), ramp.unwrap_or(0.0))?;
    let start = ctx.non_negative(&join(prefix, "start_s"), start.unwrap_or(0.0))?;
    let stop = match stop {
        Some(s) => {
            let key = join(prefix, "stop_s");
            let s = ctx.finite(&key, s)?;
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
    Ok(SpeedProfile { speed: speed_si, ramp, start, stop })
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
    fn missing_field_gets_its_path() {
        let e = parse_crane("name = 'x'\n", Path::new("c.toml")).unwrap_err();
        assert_eq!(e.field.as_deref(), Some("structural_damping_time_s"), "{e}");
        assert!(e.message.contains("missing field"), "{e}");
    }
}
