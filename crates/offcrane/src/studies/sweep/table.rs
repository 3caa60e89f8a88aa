//! The sweep's table, `sweep.csv`: one row per case and realisation, with
//! the grid values, the seed, the case's identity and every key of the
//! run's summary (as in `summary.json`) and of its lift attempt
//! ([`crate::studies::lifts::LiftAttempt`]); and the per-case statistics computed from
//! it (`statistics.csv`).
//!
//! The table is the sweep's record: rows are appended one whole line at a
//! time as their cases finish, so an interrupted sweep leaves only complete
//! rows (a torn last line is dropped when the file is read back), and the
//! file is rewritten sorted by case and realisation when the sweep ends.
//! Merged shards and resumed sweeps are read back from it, and the
//! statistics are computed from it, so that one machine, many shards and a
//! resumed sweep give the same files.
//!
//! Each cell is the value's shortest round-trip decimal (`f64`'s
//! `Display`), `true`/`false`, a string, or empty for a missing value
//! (a peak the run does not have, a failed case's results). The wall-clock
//! time of the solver (`solver_wall_s`) is left out: it is the one summary
//! key that differs between two runs of the same case.

use std::collections::BTreeMap;
use std::io::Write;
use std::path::Path;

use serde_json::Value;

use crate::results::{keys, Quantity, Shown};
use crate::studies::lifts::{LiftAttempt, PeakStatistics, PERCENTILES};

/// The columns that come before the grid's keys.
pub const LEAD_COLUMNS: [&str; 3] = ["grid_case", "realisation", "seed"];

/// The columns between the grid's keys and the results.
pub const ID_COLUMNS: [&str; 3] = ["id", "status", "error"];

/// `status` of a case that ran to its end.
pub const OK: &str = "ok";
/// `status` of a case whose run failed (its message is in `error`).
pub const FAILED: &str = "failed";

/// A result column of `sweep.csv`: its name (a summary key, a dotted path
/// for the nested ones as `summary.json` nests them, or an attempt's key;
/// a list's column is its length, `.count`, or the largest of one of its
/// items' fields, `.max`), where its value is in the JSON of a
/// [`LiftAttempt`], its unit (SI; empty for a name, a flag or a count) and
/// what it holds. A summary key's or an attempt key's unit and description
/// are those of its table ([`crate::results::SUMMARY_KEYS`],
/// [`crate::studies::lifts::ATTEMPT_KEYS`]). The sweep's writer, the
/// desktop application's tables (the unit they show, [`shown`]) and
/// `docs/sweeps.md` (a test holds its table equal to this one) read it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ResultColumn {
    /// The column's name in `sweep.csv`.
    pub name: &'static str,
    /// Its value's path in the lift attempt's JSON.
    pub path: &'static str,
    /// Its unit, SI (`N`, `N·m`, `m`, `m/s`, `s`; empty: none).
    pub unit: &'static str,
    /// What it holds.
    pub description: &'static str,
}

impl ResultColumn {
    /// The column as a [`Quantity`] (its name, unit and description).
    pub fn quantity(&self) -> Quantity {
        Quantity { name: self.name, unit: self.unit, description: self.description }
    }

    /// How its values are shown ([`Quantity::shown`]).
    pub fn shown(&self) -> Shown {
        Shown::for_unit(self.unit)
    }
}

/// The column of the summary key `$name`, with the unit and description
/// of [`crate::results::SUMMARY_KEYS`] (a name not there fails the build).
macro_rules! summary_column {
    ($name:literal) => {{
        let q = crate::results::summary_key($name);
        ResultColumn { name: q.name, path: concat!("summary.", $name), unit: q.unit, description: q.description }
    }};
}

/// The column of the lift attempt's key `$name`, with the unit and
/// description of [`crate::studies::lifts::ATTEMPT_KEYS`].
macro_rules! attempt_column {
    ($name:literal) => {{
        let q = crate::studies::lifts::attempt_key($name);
        ResultColumn { name: q.name, path: $name, unit: q.unit, description: q.description }
    }};
}

/// The result columns, in the table's order: a summary key's or an
/// attempt key's with its table's unit and description, the others (a
/// list's count or largest item, the element counts) their own.
pub const RESULT_COLUMNS: &[ResultColumn] = &[
    summary_column!("case"),
    summary_column!("crane"),
    summary_column!("shock_absorber"),
    summary_column!("integrator"),
    summary_column!("t_end_s"),
    summary_column!("hoist_tension_max_N"),
    summary_column!("hoist_tension_max_t_s"),
    summary_column!("luffing_tension_max_N"),
    summary_column!("luffing_tension_max_t_s"),
    summary_column!("hook_load_max_N"),
    summary_column!("static_hook_load_N"),
    summary_column!("dynamic_factor"),
    summary_column!("first_taut_t_s"),
    ResultColumn {
        name: "slack_t_s.count",
        path: "summary.slack_t_s.count",
        unit: "",
        description: "times the hoist rope went slack again",
    },
    summary_column!("lift_off_t_s"),
    ResultColumn {
        name: "landings.count",
        path: "summary.landings.count",
        unit: "",
        description: "landings on the deck after lift-off (re-hits)",
    },
    ResultColumn {
        name: "landings.relative_speed_m_s.max",
        path: "summary.landings.relative_speed_m_s.max",
        unit: "m/s",
        description: "largest speed of a landing towards the deck",
    },
    summary_column!("sa_stroke_max_m"),
    summary_column!("sa_stroke_max_t_s"),
    summary_column!("sa_stroke_margin_m"),
    ResultColumn {
        name: "sa_bottoming_t_s.count",
        path: "summary.sa_bottoming_t_s.count",
        unit: "",
        description: "times the shock absorber bottomed out on its stop",
    },
    summary_column!("events_not_listed"),
    summary_column!("two_block.t_s"),
    summary_column!("two_block.distance_m"),
    summary_column!("two_block.action"),
    summary_column!("load_z_end_m"),
    summary_column!("slew_bearing.Fx_N.max"),
    summary_column!("slew_bearing.Fx_N.max_t_s"),
    summary_column!("slew_bearing.Fx_N.min"),
    summary_column!("slew_bearing.Fx_N.min_t_s"),
    summary_column!("slew_bearing.Fy_N.max"),
    summary_column!("slew_bearing.Fy_N.max_t_s"),
    summary_column!("slew_bearing.Fy_N.min"),
    summary_column!("slew_bearing.Fy_N.min_t_s"),
    summary_column!("slew_bearing.Fz_N.max"),
    summary_column!("slew_bearing.Fz_N.max_t_s"),
    summary_column!("slew_bearing.Fz_N.min"),
    summary_column!("slew_bearing.Fz_N.min_t_s"),
    summary_column!("slew_bearing.Mx_N_m.max"),
    summary_column!("slew_bearing.Mx_N_m.max_t_s"),
    summary_column!("slew_bearing.Mx_N_m.min"),
    summary_column!("slew_bearing.Mx_N_m.min_t_s"),
    summary_column!("slew_bearing.My_N_m.max"),
    summary_column!("slew_bearing.My_N_m.max_t_s"),
    summary_column!("slew_bearing.My_N_m.min"),
    summary_column!("slew_bearing.My_N_m.min_t_s"),
    summary_column!("slew_bearing.Mz_N_m.max"),
    summary_column!("slew_bearing.Mz_N_m.max_t_s"),
    summary_column!("slew_bearing.Mz_N_m.min"),
    summary_column!("slew_bearing.Mz_N_m.min_t_s"),
    summary_column!("slew_bearing.radial_force_max_N"),
    summary_column!("slew_bearing.force_max_N"),
    summary_column!("slew_bearing.tilting_moment_max_N_m"),
    summary_column!("foot_pin.Fx_N.max"),
    summary_column!("foot_pin.Fx_N.max_t_s"),
    summary_column!("foot_pin.Fx_N.min"),
    summary_column!("foot_pin.Fx_N.min_t_s"),
    summary_column!("foot_pin.Fy_N.max"),
    summary_column!("foot_pin.Fy_N.max_t_s"),
    summary_column!("foot_pin.Fy_N.min"),
    summary_column!("foot_pin.Fy_N.min_t_s"),
    summary_column!("foot_pin.Fz_N.max"),
    summary_column!("foot_pin.Fz_N.max_t_s"),
    summary_column!("foot_pin.Fz_N.min"),
    summary_column!("foot_pin.Fz_N.min_t_s"),
    summary_column!("foot_pin.Mx_N_m.max"),
    summary_column!("foot_pin.Mx_N_m.max_t_s"),
    summary_column!("foot_pin.Mx_N_m.min"),
    summary_column!("foot_pin.Mx_N_m.min_t_s"),
    summary_column!("foot_pin.My_N_m.max"),
    summary_column!("foot_pin.My_N_m.max_t_s"),
    summary_column!("foot_pin.My_N_m.min"),
    summary_column!("foot_pin.My_N_m.min_t_s"),
    summary_column!("foot_pin.Mz_N_m.max"),
    summary_column!("foot_pin.Mz_N_m.max_t_s"),
    summary_column!("foot_pin.Mz_N_m.min"),
    summary_column!("foot_pin.Mz_N_m.min_t_s"),
    summary_column!("foot_pin.radial_force_max_N"),
    summary_column!("foot_pin.force_max_N"),
    summary_column!("foot_pin.tilting_moment_max_N_m"),
    ResultColumn {
        name: "elements.pedestal",
        path: "summary.elements.0",
        unit: "",
        description: "segments of the pedestal (0: rigid)",
    },
    ResultColumn {
        name: "elements.a_frame",
        path: "summary.elements.1",
        unit: "",
        description: "segments of the A-frame (0: rigid)",
    },
    ResultColumn {
        name: "elements.boom",
        path: "summary.elements.2",
        unit: "",
        description: "segments of the boom (0: rigid)",
    },
    summary_column!("steps"),
    summary_column!("rejected_steps"),
    summary_column!("rhs_evaluations"),
    summary_column!("events"),
    summary_column!("newton_iterations"),
    attempt_column!("re_hits"),
    attempt_column!("min_hook_load_after_lift_off_N"),
    attempt_column!("slack_after_lift_off"),
    attempt_column!("hook_load_air_mean_N"),
    attempt_column!("hook_load_air_std_N"),
    attempt_column!("hook_load_air_upcrossings"),
    attempt_column!("hook_load_mpm_N"),
    attempt_column!("min_hook_load_in_water_N"),
    attempt_column!("slack_in_water"),
];

/// The summary keys left out of the table: the solver's wall-clock time
/// (it differs between two runs of one case). The standards' report is a
/// case's, not a run's, and not part of the summary (`offcrane standards`
/// gives it).
pub const LEFT_OUT: [&str; 1] = ["summary.solver_wall_s"];

/// The peaks whose statistics over a case's realisations `statistics.csv`
/// gives: the columns of [`crate::studies::lifts::peaks`].
pub const STATISTIC_COLUMNS: [&str; 8] = [
    "hook_load_max_N",
    "dynamic_factor",
    "hoist_tension_max_N",
    "luffing_tension_max_N",
    "sa_stroke_max_m",
    "slew_bearing.tilting_moment_max_N_m",
    "foot_pin.force_max_N",
    "hook_load_mpm_N",
];

/// The result columns of a grid over `keys`: [`RESULT_COLUMNS`] but for
/// a summary key that is also a grid key (`shock_absorber`), whose value
/// is the grid's column.
pub fn result_columns(keys: &[String]) -> impl Iterator<Item = &'static ResultColumn> + '_ {
    RESULT_COLUMNS.iter().filter(move |c| !keys.iter().any(|k| k == c.name))
}

/// The quantity a key of the results names, from the tables: a result
/// column of [`RESULT_COLUMNS`] or one's statistic (`hook_load_max_N.mean`
/// is its peak's), a lift's peak ([`crate::studies::lifts::PEAKS`], e.g.
/// `slew_bearing_tilting_moment_max_N_m`), an attempt's, a summary's or a
/// standards' report's key; `None` for any other name.
pub fn quantity(name: &str) -> Option<Quantity> {
    let base = name.rsplit_once('.').filter(|(b, _)| result_column(b).is_some()).map_or(name, |(b, _)| b);
    result_column(base)
        .map(ResultColumn::quantity)
        .or_else(|| crate::studies::lifts::peak(name).copied())
        .or_else(|| keys::find(crate::studies::lifts::ATTEMPT_KEYS, name).copied())
        .or_else(|| crate::studies::standards::RunReport::keys().find(|q| q.name == name).copied())
}

/// How the value of the key `name` is shown: by its unit in the tables
/// ([`quantity`]); a name in none as a number without a unit.
pub fn shown(name: &str) -> Shown {
    quantity(name).map_or_else(|| Shown::for_unit(""), |q| q.shown())
}

/// The result column named `name`, if there is one.
pub fn result_column(name: &str) -> Option<&'static ResultColumn> {
    RESULT_COLUMNS.iter().find(|c| c.name == name)
}

/// The header of `sweep.csv` for a grid over `keys`.
pub fn header(keys: &[String]) -> Vec<String> {
    let mut h: Vec<String> = LEAD_COLUMNS.iter().map(|s| s.to_string()).collect();
    h.extend(keys.iter().cloned());
    h.extend(ID_COLUMNS.iter().map(|s| s.to_string()));
    h.extend(result_columns(keys).map(|c| c.name.to_string()));
    h
}

/// The value at a dotted `path` of a JSON value, as a cell: `.count` of a
/// list is its length, `.<field>.max` of a list of objects the largest
/// of that field; a missing or null value is empty.
fn cell_at(v: &Value, path: &str) -> String {
    let mut cur = v;
    let parts: Vec<&str> = path.split('.').collect();
    let mut i = 0;
    while i < parts.len() {
        let p = parts[i];
        match cur {
            Value::Array(items) if p == "count" => return items.len().to_string(),
            Value::Array(items) if i + 2 == parts.len() && parts[i + 1] == "max" => {
                let max = items
                    .iter()
                    .filter_map(|it| it.get(p).and_then(Value::as_f64))
                    .fold(None, |m: Option<f64>, x| Some(m.map_or(x, |m| m.max(x))));
                return max.map(number).unwrap_or_default();
            }
            Value::Array(items) => match p.parse::<usize>().ok().and_then(|k| items.get(k)) {
                Some(x) => cur = x,
                None => return String::new(),
            },
            Value::Object(map) => match map.get(p) {
                Some(x) => cur = x,
                None => return String::new(),
            },
            _ => return String::new(),
        }
        i += 1;
    }
    match cur {
        Value::Null => String::new(),
        Value::Bool(b) => b.to_string(),
        Value::Number(n) => n.as_f64().map(number).unwrap_or_else(|| n.to_string()),
        Value::String(s) => s.clone(),
        other => other.to_string(),
    }
}

/// A number's cell: its shortest round-trip decimal; whole numbers within
/// 2⁵³ as integers; not finite: empty.
fn number(x: f64) -> String {
    if !x.is_finite() {
        String::new()
    } else if x.fract() == 0.0 && x.abs() < 9.007_199_254_740_992e15 {
        format!("{}", x as i64)
    } else {
        format!("{x}")
    }
}

/// The result cells of an attempt in a grid over `keys`, in
/// [`result_columns`]' order.
pub fn result_cells(a: &LiftAttempt, keys: &[String]) -> Vec<String> {
    let v = serde_json::to_value(a).expect("an attempt is plain data");
    result_columns(keys).map(|c| cell_at(&v, c.path)).collect()
}

/// Every leaf of the JSON of an attempt as a dotted path (lists as
/// `<path>.count`), for checking that [`RESULT_COLUMNS`] covers them.
pub fn attempt_paths(a: &LiftAttempt) -> Vec<String> {
    fn walk(v: &Value, at: &str, out: &mut Vec<String>) {
        match v {
            Value::Object(map) => {
                for (k, x) in map {
                    let p = if at.is_empty() { k.clone() } else { format!("{at}.{k}") };
                    walk(x, &p, out);
                }
            }
            Value::Array(_) => out.push(format!("{at}.count")),
            _ => out.push(at.to_string()),
        }
    }
    let mut out = Vec::new();
    walk(&serde_json::to_value(a).expect("an attempt is plain data"), "", &mut out);
    out
}

/// One row of `sweep.csv` as its cells, in [`header`]'s order.
#[derive(Debug, Clone, PartialEq)]
pub struct Row {
    /// The cells.
    pub cells: Vec<String>,
}

impl Row {
    /// The row of realisation `realisation` (seed `seed`, `None` without a
    /// sea) of grid case `case` with the grid's `keys` and the case's
    /// `values` (as TOML text), identity `id`, and its outcome: the
    /// attempt, or the failed run's message (put on one line).
    pub fn new(
        (case, realisation, seed): (usize, usize, Option<u64>),
        keys: &[String],
        values: &[String],
        id: &str,
        outcome: &Result<LiftAttempt, String>,
    ) -> Row {
        let mut cells =
            vec![case.to_string(), realisation.to_string(), seed.map(|s| s.to_string()).unwrap_or_default()];
        cells.extend(values.iter().cloned());
        cells.push(id.to_owned());
        match outcome {
            Ok(a) => {
                cells.push(OK.into());
                cells.push(String::new());
                cells.extend(result_cells(a, keys));
            }
            Err(e) => {
                cells.push(FAILED.into());
                cells.push(e.split_whitespace().collect::<Vec<_>>().join(" "));
                cells.extend(std::iter::repeat_n(String::new(), result_columns(keys).count()));
            }
        }
        Row { cells }
    }

    /// The row as one CSV line, with its newline (cells quoted as needed).
    pub fn line(&self) -> String {
        line(&self.cells)
    }
}

/// Cells as one CSV line with its newline.
fn line(cells: &[String]) -> String {
    let mut w = csv::WriterBuilder::new().has_headers(false).from_writer(Vec::new());
    w.write_record(cells).expect("writing to memory does not fail");
    String::from_utf8(w.into_inner().expect("writing to memory does not fail")).expect("cells are UTF-8")
}

/// A sweep table read back: its header and its complete rows.
#[derive(Debug, Clone, PartialEq)]
pub struct Table {
    /// The header's column names.
    pub header: Vec<String>,
    /// The rows, each as many cells as the header.
    pub rows: Vec<Row>,
}

/// Why a sweep table cannot be read.
#[derive(Debug, thiserror::Error)]
pub enum TableError {
    /// The file cannot be read.
    #[error("{file}: {source}")]
    Io {
        /// The file.
        file: String,
        /// The error.
        source: std::io::Error,
    },
    /// The file is not a sweep table.
    #[error("{file}: line {line}: {message}")]
    Format {
        /// The file.
        file: String,
        /// The line, from 1.
        line: u64,
        /// What is wrong.
        message: String,
    },
}

/// The largest table read back, in bytes: far above the table of
/// [`crate::studies::sweep::MAX_RUNS`] runs (about 0.15 GB), and a bound on what a
/// file put in a sweep's folder can make offcrane read.
pub const MAX_TABLE_BYTES: u64 = 1 << 30;

/// The text of the table at `path`: a regular file (through a link, which
/// is read, never written) of at most [`MAX_TABLE_BYTES`], in UTF-8.
fn read_table_text(path: &Path) -> std::io::Result<String> {
    use std::io::Read as _;
    let meta = std::fs::metadata(path)?;
    if !meta.is_file() {
        return Err(std::io::Error::other("not a regular file"));
    }
    let too_large =
        || std::io::Error::other(format!("larger than the limit of {MAX_TABLE_BYTES} bytes for a sweep table"));
    if meta.len() > MAX_TABLE_BYTES {
        return Err(too_large());
    }
    let mut bytes = Vec::with_capacity(meta.len() as usize);
    std::fs::File::open(path)?.take(MAX_TABLE_BYTES + 1).read_to_end(&mut bytes)?;
    if bytes.len() as u64 > MAX_TABLE_BYTES {
        return Err(too_large());
    }
    String::from_utf8(bytes).map_err(|e| {
        std::io::Error::other(format!("not UTF-8 text (invalid byte at offset {})", e.utf8_error().valid_up_to()))
    })
}

/// The whole records of CSV `text`: up to the last newline that is not
/// inside a quoted cell. What follows is a record cut off by a killed
/// process (a torn row), possibly after a newline inside a quoted cell.
fn whole_records(text: &str) -> &str {
    let mut quoted = false;
    let mut end = 0;
    for (i, b) in text.bytes().enumerate() {
        match b {
            // A doubled quote inside a quoted cell toggles twice.
            b'"' => quoted = !quoted,
            b'\n' if !quoted => end = i + 1,
            _ => {}
        }
    }
    &text[..end]
}

impl Table {
    /// Reads `path`. A last record without its newline (a row torn by a
    /// killed process, possibly inside a quoted cell) is dropped; a row
    /// with a wrong number of cells elsewhere is an error naming its line.
    pub fn read(path: &Path) -> Result<Table, TableError> {
        Table::read_numbered(path).map(|(t, _, _)| t)
    }

    /// [`Table::read`], with the line each row starts on (from 1, the
    /// header being line 1) and whether a torn last row was dropped.
    pub fn read_numbered(path: &Path) -> Result<(Table, Vec<u64>, bool), TableError> {
        let file = path.display().to_string();
        let text = read_table_text(path).map_err(|source| TableError::Io { file: file.clone(), source })?;
        let whole = whole_records(&text);
        let torn = whole.len() < text.len();
        let mut r = csv::ReaderBuilder::new().has_headers(true).flexible(true).from_reader(whole.as_bytes());
        let format = |line: u64, message: String| TableError::Format { file: file.clone(), line, message };
        let header: Vec<String> = match r.headers() {
            Ok(h) => h.iter().map(str::to_owned).collect(),
            Err(e) => return Err(format(1, e.to_string())),
        };
        if header.is_empty() || header.first().map(String::as_str) != Some(LEAD_COLUMNS[0]) {
            return Err(format(1, format!("not a sweep table (its header does not start with {})", LEAD_COLUMNS[0])));
        }
        let mut rows = Vec::new();
        let mut lines = Vec::new();
        for rec in r.records() {
            let rec = rec.map_err(|e| format(e.position().map_or(0, |p| p.line()), e.to_string()))?;
            let line = rec.position().map_or(0, |p| p.line());
            if rec.len() != header.len() {
                return Err(format(line, format!("{} cells, the header has {}", rec.len(), header.len())));
            }
            rows.push(Row { cells: rec.iter().map(str::to_owned).collect() });
            lines.push(line);
        }
        Ok((Table { header, rows }, lines, torn))
    }

    /// The index of column `name`.
    pub fn column(&self, name: &str) -> Option<usize> {
        self.header.iter().position(|h| h == name)
    }

    /// Sorts the rows by grid case, then realisation.
    pub fn sort(&mut self) {
        let key = |r: &Row| {
            (
                r.cells.first().and_then(|c| c.parse::<usize>().ok()).unwrap_or(usize::MAX),
                r.cells.get(1).and_then(|c| c.parse::<usize>().ok()).unwrap_or(usize::MAX),
            )
        };
        self.rows.sort_by_key(key);
    }

    /// The table as CSV text: the header, then the rows.
    pub fn to_csv(&self) -> String {
        let mut s = line(&self.header);
        for r in &self.rows {
            s.push_str(&r.line());
        }
        s
    }

    /// The per-case statistics over the realisations (`statistics.csv`):
    /// one row per grid case, its grid values, the attempts run and failed,
    /// the fractions with a re-hit, a slack hoist rope after lift-off, no
    /// lift-off and a slack hoist rope in the water, and for each of [`STATISTIC_COLUMNS`] the count, mean,
    /// standard deviation, least and largest value, the percentiles of
    /// [`PERCENTILES`] and the maximum-likelihood Gumbel fit's location
    /// (its mode: the most probable largest peak) and scale.
    pub fn statistics(&self, keys: &[String]) -> String {
        let col = |name: &str| self.column(name);
        let (status, case) = (col("status"), col("grid_case"));
        let mut header: Vec<String> = vec!["grid_case".into()];
        header.extend(keys.iter().cloned());
        header.extend(
            [
                "attempts",
                "failed",
                "re_hit_probability",
                "slack_after_lift_off_probability",
                "no_lift_off_probability",
                "slack_in_water_probability",
            ]
            .map(String::from),
        );
        for c in STATISTIC_COLUMNS {
            for s in ["count", "mean", "std_dev", "min", "max"] {
                header.push(format!("{c}.{s}"));
            }
            for p in PERCENTILES {
                header.push(format!("{c}.{}", crate::studies::lifts::percentile_name(p)));
            }
            header.push(format!("{c}.gumbel_location"));
            header.push(format!("{c}.gumbel_scale"));
        }
        let mut out = line(&header);
        let (Some(status), Some(case)) = (status, case) else { return out };
        let mut by_case: BTreeMap<usize, Vec<&Row>> = BTreeMap::new();
        for r in &self.rows {
            if let Ok(c) = r.cells[case].parse::<usize>() {
                by_case.entry(c).or_default().push(r);
            }
        }
        let key_cols: Vec<Option<usize>> = keys.iter().map(|k| col(k)).collect();
        for (c, rows) in by_case {
            let ok: Vec<&&Row> = rows.iter().filter(|r| r.cells[status] == OK).collect();
            let mut cells = vec![c.to_string()];
            cells.extend(key_cols.iter().map(|k| k.map(|k| rows[0].cells[k].clone()).unwrap_or_default()));
            cells.push(rows.len().to_string());
            cells.push((rows.len() - ok.len()).to_string());
            let frac = |name: &str, test: &dyn Fn(&str) -> bool| {
                let Some(k) = col(name) else { return String::new() };
                if ok.is_empty() {
                    return String::new();
                }
                number(ok.iter().filter(|r| test(&r.cells[k])).count() as f64 / ok.len() as f64)
            };
            cells.push(frac("re_hits", &|v| v.parse::<u64>().is_ok_and(|n| n > 0)));
            cells.push(frac("slack_after_lift_off", &|v| v == "true"));
            cells.push(frac("lift_off_t_s", &|v| v.is_empty()));
            cells.push(frac("slack_in_water", &|v| v == "true"));
            for name in STATISTIC_COLUMNS {
                let x: Vec<f64> = match col(name) {
                    Some(k) => ok.iter().filter_map(|r| r.cells[k].parse::<f64>().ok()).collect(),
                    None => Vec::new(),
                };
                let n_cells = 5 + PERCENTILES.len() + 2;
                match PeakStatistics::of(&x, &PERCENTILES) {
                    Some(s) => {
                        cells.push(s.count.to_string());
                        for v in [s.mean, s.std_dev, s.min, s.max] {
                            cells.push(number(v));
                        }
                        cells.extend(s.percentiles.iter().map(|(_, v)| number(*v)));
                        match &s.gumbel_max_likelihood {
                            Some(g) => {
                                cells.push(number(g.location));
                                cells.push(number(g.scale));
                            }
                            None => cells.extend([String::new(), String::new()]),
                        }
                    }
                    None => {
                        cells.push("0".into());
                        cells.extend(std::iter::repeat_n(String::new(), n_cells - 1));
                    }
                }
            }
            out.push_str(&line(&cells));
        }
        out
    }
}

/// Appends rows to a sweep table one whole line at a time (one write and
/// flush per row), creating it with its header if it does not exist.
#[derive(Debug)]
pub struct Appender {
    file: std::fs::File,
}

impl Appender {
    /// Opens `path` for appending; writes `header` first if the file is new
    /// or empty. A symbolic link at `path` is refused, never followed (on
    /// Unix, by `O_NOFOLLOW`), so that rows go only into the sweep's own
    /// folder.
    pub fn open(path: &Path, header: &[String]) -> std::io::Result<Appender> {
        let mut options = std::fs::OpenOptions::new();
        options.create(true).append(true);
        #[cfg(unix)]
        {
            use std::os::unix::fs::OpenOptionsExt as _;
            options.custom_flags(libc::O_NOFOLLOW);
        }
        #[cfg(not(unix))]
        if std::fs::symlink_metadata(path).is_ok_and(|m| m.file_type().is_symlink()) {
            return Err(std::io::Error::other("is a symbolic link: a sweep writes its table only in its own folder"));
        }
        let mut file = options.open(path).map_err(|e| {
            if std::fs::symlink_metadata(path).is_ok_and(|m| m.file_type().is_symlink()) {
                std::io::Error::other("is a symbolic link: a sweep writes its table only in its own folder")
            } else {
                e
            }
        })?;
        if !file.metadata()?.is_file() {
            return Err(std::io::Error::other("is not a regular file"));
        }
        if file.metadata()?.len() == 0 {
            file.write_all(line(header).as_bytes())?;
            file.flush()?;
        }
        Ok(Appender { file })
    }

    /// Appends `row` and flushes it.
    pub fn push(&mut self, row: &Row) -> std::io::Result<()> {
        self.file.write_all(row.line().as_bytes())?;
        self.file.flush()
    }
}

/// The lines of a plot of a sweep table's `column` against its first grid
/// key `keys[0]`: one per value of the second key (in the grid's order),
/// each point the mean over a grid case's runs that have the value (its
/// realisations); `x_names` are the first axis's values
/// when they are not all numbers (the points then stand at 0, 1, …).
/// `None` when no run has a value.
pub struct PlotLines {
    /// Each line's name and points (x, y in the column's unit).
    pub lines: Vec<(String, Vec<[f64; 2]>)>,
    /// The first axis's values, if they are placed by index.
    pub x_names: Option<Vec<String>>,
}

/// See [`PlotLines`].
pub fn plot_lines(table: &Table, keys: &[String], column: &str) -> Option<PlotLines> {
    let col = |name: &str| table.column(name);
    let (x_col, y_col, case_col) = (col(keys.first()?)?, col(column)?, col("grid_case")?);
    let line_col = keys.get(1).and_then(|k| col(k));
    let mut xs: Vec<String> = Vec::new();
    for r in &table.rows {
        if !xs.contains(&r.cells[x_col]) {
            xs.push(r.cells[x_col].clone());
        }
    }
    let numeric = xs.iter().all(|x| x.parse::<f64>().is_ok());
    let x_of = |cell: &str| {
        if numeric {
            cell.parse::<f64>().ok()
        } else {
            xs.iter().position(|x| x == cell).map(|i| i as f64)
        }
    };
    // Each case's mean over its runs with a value.
    let mut cases: Vec<(String, String, f64, usize)> = Vec::new();
    let mut index: std::collections::HashMap<String, usize> = std::collections::HashMap::new();
    for r in &table.rows {
        let Ok(y) = r.cells[y_col].parse::<f64>() else { continue };
        let at = *index.entry(r.cells[case_col].clone()).or_insert_with(|| {
            let line = line_col.map(|c| r.cells[c].clone()).unwrap_or_default();
            cases.push((line, r.cells[x_col].clone(), 0.0, 0));
            cases.len() - 1
        });
        cases[at].2 += y;
        cases[at].3 += 1;
    }
    if cases.is_empty() {
        return None;
    }
    let mut lines: Vec<(String, Vec<[f64; 2]>)> = Vec::new();
    for (line, x, sum, n) in cases {
        let Some(x) = x_of(&x) else { continue };
        let name = match keys.get(1) {
            Some(k) => format!("{k} = {line}"),
            None => column.to_owned(),
        };
        match lines.iter_mut().find(|(l, _)| *l == name) {
            Some((_, pts)) => pts.push([x, sum / n as f64]),
            None => lines.push((name, vec![[x, sum / n as f64]])),
        }
    }
    for (_, pts) in &mut lines {
        pts.sort_by(|a, b| a[0].total_cmp(&b[0]));
    }
    Some(PlotLines { lines, x_names: (!numeric).then_some(xs) })
}

#[cfg(test)]
mod tests {

    #[test]
    fn a_column_is_shown_in_its_tables_unit() {
        assert_eq!(shown("hook_load_max_N").format(212_345.6), "212.35");
        assert_eq!(shown("hook_load_max_N.mean").unit, "kN");
        assert_eq!(shown("slew_bearing.tilting_moment_max_N_m").unit, "kN·m");
        assert_eq!(shown("landings.relative_speed_m_s.max").unit, "m/s");
        assert_eq!(shown("t_end_s").unit, "s");
        assert_eq!(shown("dynamic_factor").unit, "–");
        // A lift's peak, a summary key not in the sweep, a standards' key.
        assert_eq!(shown("slew_bearing_tilting_moment_max_N_m").unit, "kN·m");
        assert_eq!(shown("solver_wall_s").unit, "s");
        assert_eq!(shown("standards.hook_stiffness_N_m").unit, "kN/m");
        // Not a key: no unit read off the name.
        assert_eq!(shown("made_up_N").unit, "–");
        assert_eq!(result_column("hook_load_max_N").map(|c| c.unit), Some("N"));
        assert!(result_column("solver_wall_s").is_none());
    }

    #[test]
    fn the_plot_has_a_line_per_value_of_the_second_axis() {
        let t = Table {
            header: ["grid_case", "realisation", "a", "b", "y"].map(String::from).to_vec(),
            rows: [
                ["0", "0", "1", "true", "10"],
                ["0", "1", "1", "true", "20"],
                ["1", "0", "1", "false", "5"],
                ["2", "0", "2", "true", "30"],
                ["3", "0", "2", "false", ""],
            ]
            .iter()
            .map(|r| Row { cells: r.map(String::from).to_vec() })
            .collect(),
        };
        let keys = ["a", "b"].map(String::from);
        let p = plot_lines(&t, &keys, "y").unwrap();
        assert!(p.x_names.is_none());
        assert_eq!(
            p.lines,
            [("b = true".to_owned(), vec![[1.0, 15.0], [2.0, 30.0]]), ("b = false".into(), vec![[1.0, 5.0]])]
        );
        let p = plot_lines(&t, &["b".into()], "y").unwrap();
        assert_eq!(p.x_names, Some(vec!["true".into(), "false".into()]));
        assert_eq!(p.lines, [("y".to_owned(), vec![[0.0, 15.0], [0.0, 30.0], [1.0, 5.0]])]);
        assert!(plot_lines(&t, &keys, "z").is_none());
    }

    use super::*;

    #[test]
    fn cells_of_paths_counts_and_maxima() {
        let v: Value = serde_json::json!({
            "a": 1.5, "b": null, "c": [1, 2, 3], "d": [{"s": 1.0}, {"s": 4.5}], "e": {"f": true}, "g": [7.0, 8.0],
            "h": 3.0, "i": "x, \"y\""
        });
        assert_eq!(cell_at(&v, "a"), "1.5");
        assert_eq!(cell_at(&v, "b"), "");
        assert_eq!(cell_at(&v, "missing"), "");
        assert_eq!(cell_at(&v, "c.count"), "3");
        assert_eq!(cell_at(&v, "d.s.max"), "4.5");
        assert_eq!(cell_at(&v, "e.f"), "true");
        assert_eq!(cell_at(&v, "g.1"), "8");
        assert_eq!(cell_at(&v, "h"), "3");
        let row = Row { cells: vec!["0".into(), cell_at(&v, "i")] };
        assert_eq!(row.line(), "0,\"x, \"\"y\"\"\"\n");
        assert_eq!(number(f64::NAN), "");
        assert_eq!(number(0.1 + 0.2), "0.30000000000000004");
        assert_eq!(number(-2.0), "-2");
    }

    #[test]
    fn a_torn_last_line_is_dropped_and_a_short_row_is_refused() {
        let dir = std::env::temp_dir().join(format!("offcrane-table-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("sweep.csv");
        std::fs::write(&path, "grid_case,realisation,x\n0,0,\"a,b\"\n1,0,c\n2,0,\"d").unwrap();
        let t = Table::read(&path).unwrap();
        assert_eq!(t.rows.len(), 2);
        assert_eq!(t.rows[0].cells[2], "a,b");
        std::fs::write(&path, "grid_case,realisation,x\n0,0\n1,0,c\n").unwrap();
        let e = Table::read(&path).unwrap_err().to_string();
        assert!(e.contains("line 2") && e.contains("2 cells"), "{e}");
        std::fs::write(&path, "a,b\n").unwrap();
        assert!(Table::read(&path).unwrap_err().to_string().contains("not a sweep table"));
        // Torn after a newline inside a quoted cell: the whole rows stay.
        std::fs::write(&path, "grid_case,realisation,x\n0,0,\"a\nb\"\n1,0,\"c \"\"d\"\"\ne").unwrap();
        let (t, lines, torn) = Table::read_numbered(&path).unwrap();
        assert!(torn);
        assert_eq!(t.rows.len(), 1);
        assert_eq!(t.rows[0].cells[2], "a\nb");
        assert_eq!(lines, [2]);
        std::fs::write(&path, "grid_case,realisation,x\n0,0,\"a\nb\"\n1,0,\"\"\"\"\n").unwrap();
        let (t, lines, torn) = Table::read_numbered(&path).unwrap();
        assert!(!torn);
        assert_eq!(t.rows[1].cells[2], "\"");
        assert_eq!(lines, [2, 4]);
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
