//! Response amplitude operator (RAO) tables: a vessel's six motions per
//! metre of wave amplitude, per wave frequency and heading, read from a
//! documented CSV layout or from WAMIT's `.4` output, and interpolated.
//!
//! # Conventions (internal, and of the CSV unless its case file says otherwise)
//!
//! - **Axes**: the vessel's x forward (bow), y to port, z up; surge, sway,
//!   heave along them, roll, pitch, yaw right-handed about them (roll
//!   starboard down, pitch bow down, yaw bow to port).
//! - **Heading** β: the direction the waves travel *towards*, measured
//!   from the vessel's x axis counter-clockwise seen from above: 0° waves
//!   from the stern (following seas), 90° waves from starboard travelling
//!   to port, 180° head seas (WAMIT's and OrcaFlex's convention). A table
//!   whose headings run from β to β' in "coming from" convention is turned
//!   into this one by β ↦ β + 180°.
//! - **Phase**: the response's phase *lead* ψ over the wave elevation at
//!   the RAO origin: the elevation a·cos(ωt + φ) there gives the response
//!   a·|H|·cos(ωt + φ + ψ) (WAMIT's convention). A table in phase *lag*
//!   (OrcaFlex's convention) is turned into this one by ψ ↦ −ψ.
//! - **Units**: translations in m per m of wave amplitude, rotations in rad
//!   per m inside the library; the CSV says deg/m or rad/m in its header.
//!   WAMIT writes rotations non-dimensionalised by its length ULEN
//!   (ξ·ULEN/A), so rad/m = value/ULEN.
//! - **Origin**: the RAOs are the motions of the RAO origin (a point of the
//!   vessel, given in its frame) and the rotations about it; the wave phase
//!   is that at the RAO origin's rest position.
//!
//! # Interpolation
//!
//! Bilinear in frequency ω and heading β, on amplitude and on phase
//! separately (the phase along the shorter arc between the two table
//! values, so that a phase passing ±180° does not sweep the whole circle).
//! A frequency outside the table is refused. Headings wrap around the
//! circle when the table spans it; a table of 0°–180° only is taken as
//! symmetric about the vessel's centre plane: at β > 180° the RAOs of
//! 360° − β, with sway, roll and yaw reversed. Any other heading outside
//! the table is refused.

use std::f64::consts::{PI, TAU};

use super::Rao;
use crate::message::{fixed, number, quote};

/// Why an RAO table cannot be read or used. The messages name the line
/// or column; the scenario reader prefixes the file.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum RaoError {
    /// The CSV or `.4` text is malformed.
    #[error("line {line}: {message}")]
    Syntax {
        /// Line number, from 1.
        line: usize,
        /// What is wrong.
        message: String,
    },
    /// The table's grid is incomplete or inconsistent.
    #[error("{0}")]
    Grid(String),
    /// A frequency or heading at which the table has no values.
    #[error("{0}")]
    OutOfRange(String),
}

/// Phase convention of an RAO file.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum PhaseConvention {
    /// The response leads the wave by the phase (WAMIT).
    #[default]
    Lead,
    /// The response lags the wave by the phase (OrcaFlex).
    Lag,
}

/// Heading convention of an RAO file.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum HeadingConvention {
    /// The direction the waves travel towards: 180° head seas (WAMIT,
    /// OrcaFlex).
    #[default]
    GoingTo,
    /// The direction the waves come from: 0° head seas.
    ComingFrom,
}

/// The names of the six coordinates, as in the CSV header.
pub const COORDINATES: [&str; 6] = ["surge", "sway", "heave", "roll", "pitch", "yaw"];

/// A vessel's motion RAOs on a grid of frequencies and headings.
///
/// The grid is immutable and shared: a clone (every case of a parameter
/// grid holds its vessel's table) costs three reference counts, not a copy.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct RaoTable {
    /// Circular frequencies ω, rad/s, ascending.
    omegas: std::sync::Arc<[f64]>,
    /// Headings β, rad in [0, 2π), ascending (going-to convention).
    headings: std::sync::Arc<[f64]>,
    /// The six RAOs at (frequency i, heading j), at i·headings.len() + j;
    /// rotations in rad/m, phase lead in rad.
    values: std::sync::Arc<[[Rao; 6]]>,
}

/// Coordinates whose sign reverses in the mirror image about the vessel's
/// centre plane (sway, roll, yaw).
const MIRRORED: [bool; 6] = [false, true, false, true, false, true];

/// The angle in [0, 2π).
fn wrap_circle(x: f64) -> f64 {
    let r = x.rem_euclid(TAU);
    if r >= TAU {
        0.0
    } else {
        r
    }
}

/// The angle in (−π, π].
fn wrap_half(x: f64) -> f64 {
    let r = wrap_circle(x + PI) - PI;
    if r <= -PI {
        r + TAU
    } else {
        r
    }
}

/// Linear interpolation of two RAOs at fraction `s` in [0, 1]: amplitude
/// linearly, phase along the shorter arc.
fn lerp(a: Rao, b: Rao, s: f64) -> Rao {
    if s == 0.0 {
        return a;
    }
    if s == 1.0 {
        return b;
    }
    Rao { amplitude: a.amplitude + s * (b.amplitude - a.amplitude), phase: a.phase + s * wrap_half(b.phase - a.phase) }
}

/// Tolerance for matching grid values, relative.
const GRID_TOL: f64 = 1e-9;

/// The UTF-8 byte-order mark, which some editors write at the start of a
/// file.
pub(crate) const BOM: char = '\u{feff}';

impl RaoTable {
    /// A table from its grid: `omegas` (rad/s, positive, distinct),
    /// `headings` (rad, going-to, distinct modulo 2π) and, for each
    /// frequency i and heading j, the six RAOs at `values[i·headings.len()
    /// + j]` (phase lead, rotations in rad/m). The grid is sorted here.
    pub fn new(omegas: Vec<f64>, headings: Vec<f64>, values: Vec<[Rao; 6]>) -> Result<Self, RaoError> {
        let (nf, nh) = (omegas.len(), headings.len());
        if nf == 0 || nh == 0 {
            return Err(RaoError::Grid("the table has no rows".into()));
        }
        if values.len() != nf * nh {
            return Err(RaoError::Grid(format!("{} values for {nf} frequencies × {nh} headings", values.len())));
        }
        if let Some(w) = omegas.iter().find(|w| !(w.is_finite() && **w > 0.0)) {
            return Err(RaoError::Grid(format!("frequency {} rad/s is not a positive number", number(*w))));
        }
        if let Some(h) = headings.iter().find(|h| !h.is_finite()) {
            return Err(RaoError::Grid(format!("heading {} is not a number", number(*h))));
        }
        for v in &values {
            for (i, r) in v.iter().enumerate() {
                if !(r.amplitude.is_finite() && r.amplitude >= 0.0 && r.phase.is_finite()) {
                    return Err(RaoError::Grid(format!(
                        "{}: amplitude {} and phase {} must be finite, the amplitude not negative",
                        COORDINATES[i],
                        number(r.amplitude),
                        number(r.phase)
                    )));
                }
            }
        }
        let mut fo: Vec<usize> = (0..nf).collect();
        fo.sort_by(|&a, &b| omegas[a].total_cmp(&omegas[b]));
        let wrapped: Vec<f64> = headings.iter().map(|&h| wrap_circle(h)).collect();
        let mut ho: Vec<usize> = (0..nh).collect();
        ho.sort_by(|&a, &b| wrapped[a].total_cmp(&wrapped[b]));
        for w in fo.windows(2) {
            if omegas[w[1]] - omegas[w[0]] <= GRID_TOL * omegas[w[1]] {
                return Err(RaoError::Grid(format!("frequency {} rad/s appears twice", number(omegas[w[0]]))));
            }
        }
        for w in ho.windows(2) {
            if wrapped[w[1]] - wrapped[w[0]] <= GRID_TOL {
                return Err(RaoError::Grid(format!("heading {:.4}° appears twice", wrapped[w[0]].to_degrees())));
            }
        }
        let values: std::sync::Arc<[[Rao; 6]]> =
            fo.iter().flat_map(|&i| ho.iter().map(move |&j| (i, j))).map(|(i, j)| values[i * nh + j]).collect();
        Ok(RaoTable {
            omegas: fo.iter().map(|&i| omegas[i]).collect(),
            headings: ho.iter().map(|&j| wrapped[j]).collect(),
            values,
        })
    }

    /// The table's frequencies, rad/s, ascending.
    pub fn omegas(&self) -> &[f64] {
        &self.omegas
    }

    /// The table's headings, rad in [0, 2π), ascending (going-to).
    pub fn headings(&self) -> &[f64] {
        &self.headings
    }

    /// The six RAOs at the grid point (frequency `i`, heading `j`).
    pub fn value(&self, i: usize, j: usize) -> [Rao; 6] {
        self.values[i * self.headings.len() + j]
    }

    /// The range of frequencies covered, rad/s.
    pub fn omega_range(&self) -> (f64, f64) {
        (self.omegas[0], *self.omegas.last().expect("a table has a frequency"))
    }

    /// Whether the table is taken as symmetric about the vessel's centre
    /// plane: its headings run from 0° to 180° and no further.
    pub fn is_symmetric(&self) -> bool {
        let last = *self.headings.last().expect("a table has a heading");
        self.headings.len() > 1 && self.headings[0].abs() < 1e-6 && (last - PI).abs() < 1e-6
    }

    /// Whether the headings span the circle: the gap from the last heading
    /// round to the first is no wider than the widest gap inside.
    fn wraps(&self) -> bool {
        let h = &self.headings;
        if h.len() < 3 {
            return false;
        }
        let inner = h.windows(2).map(|w| w[1] - w[0]).fold(0.0, f64::max);
        h[0] + TAU - h[h.len() - 1] <= inner * (1.0 + 1e-6)
    }

    /// The heading bracket of `beta` (rad, going-to, any value): the two
    /// heading indices and the fraction between them, and whether the
    /// mirror image is taken.
    fn heading_bracket(&self, beta: f64) -> Result<(usize, usize, f64, bool), RaoError> {
        let h = &self.headings;
        let mut b = wrap_circle(beta);
        let mut mirror = false;
        if self.is_symmetric() && b > PI + 1e-12 {
            b = TAU - b;
            mirror = true;
        }
        let near = |x: f64, y: f64| wrap_half(x - y).abs() <= 1e-9;
        if let Some(j) = h.iter().position(|&x| near(x, b)) {
            return Ok((j, j, 0.0, mirror));
        }
        if let Some(j) = h.windows(2).position(|w| w[0] <= b && b <= w[1]) {
            return Ok((j, j + 1, (b - h[j]) / (h[j + 1] - h[j]), mirror));
        }
        if self.wraps() {
            let (last, first) = (h.len() - 1, h[0] + TAU);
            let bb = if b < h[0] { b + TAU } else { b };
            return Ok((last, 0, (bb - h[last]) / (first - h[last]), mirror));
        }
        Err(RaoError::OutOfRange(format!(
            "heading {:.2}° is outside the RAO table's headings {:.2}°–{:.2}°",
            wrap_circle(beta).to_degrees(),
            h[0].to_degrees(),
            h[h.len() - 1].to_degrees()
        )))
    }

    /// The frequency bracket of `omega` (rad/s).
    fn frequency_bracket(&self, omega: f64) -> Result<(usize, usize, f64), RaoError> {
        let w = &self.omegas;
        let (lo, hi) = self.omega_range();
        let tol = GRID_TOL * hi;
        if !(omega.is_finite() && omega >= lo - tol && omega <= hi + tol) {
            return Err(RaoError::OutOfRange(format!(
                "frequency {} rad/s (period {} s) is outside the RAO table's {}–{} rad/s (periods {}–{} s)",
                fixed(omega, 4),
                fixed(TAU / omega, 3),
                fixed(lo, 4),
                fixed(hi, 4),
                fixed(TAU / hi, 3),
                fixed(TAU / lo, 3)
            )));
        }
        if w.len() == 1 {
            return Ok((0, 0, 0.0));
        }
        let i = w.partition_point(|&x| x <= omega).clamp(1, w.len() - 1) - 1;
        let s = ((omega - w[i]) / (w[i + 1] - w[i])).clamp(0.0, 1.0);
        Ok((i, i + 1, s))
    }

    /// The six RAOs at frequency `omega` (rad/s) and heading `beta` (rad,
    /// going-to), interpolated: bilinear in frequency and heading, on
    /// amplitude and on phase (the shorter arc); the symmetric or wrapping
    /// headings as [`RaoTable::is_symmetric`] says (docs/sea.md).
    pub fn at(&self, omega: f64, beta: f64) -> Result<[Rao; 6], RaoError> {
        let (i0, i1, s) = self.frequency_bracket(omega)?;
        let (j0, j1, u, mirror) = self.heading_bracket(beta)?;
        let at_heading = |i: usize| -> [Rao; 6] {
            let (a, b) = (self.value(i, j0), self.value(i, j1));
            std::array::from_fn(|k| lerp(a[k], b[k], u))
        };
        let (a, b) = (at_heading(i0), at_heading(i1));
        Ok(std::array::from_fn(|k| {
            let r = lerp(a[k], b[k], s);
            if mirror && MIRRORED[k] {
                Rao { amplitude: r.amplitude, phase: r.phase + PI }
            } else {
                r
            }
        }))
    }

    /// The table as the documented CSV: by ascending period, then heading;
    /// rotations in deg/m, phases in degrees, lead, going-to; values to 8
    /// significant digits; `comment`'s lines first, each prefixed `# `.
    pub fn to_csv(&self, comment: &str) -> String {
        let mut s = String::new();
        for line in comment.lines() {
            s.push_str("# ");
            s.push_str(line);
            s.push('\n');
        }
        s.push_str("period_s,heading_deg");
        for (k, name) in COORDINATES.iter().enumerate() {
            let unit = if k < 3 { "m_m" } else { "deg_m" };
            s.push_str(&format!(",{name}_amp_{unit},{name}_phase_deg"));
        }
        s.push('\n');
        for i in (0..self.omegas.len()).rev() {
            for j in 0..self.headings.len() {
                s.push_str(&format!(
                    "{},{}",
                    round_digits(TAU / self.omegas[i]),
                    round_digits(self.headings[j].to_degrees())
                ));
                for (k, r) in self.value(i, j).iter().enumerate() {
                    let amp = if k < 3 { r.amplitude } else { r.amplitude.to_degrees() };
                    s.push_str(&format!(",{},{}", round_digits(amp), round_digits(wrap_half(r.phase).to_degrees())));
                }
                s.push('\n');
            }
        }
        s
    }
}

/// A value to 8 significant digits, shortest form (what the shipped
/// tables hold).
fn round_digits(x: f64) -> f64 {
    if x == 0.0 || !x.is_finite() {
        return x;
    }
    let e = x.abs().log10().floor() as i32;
    let f = 10f64.powi(7 - e);
    let r = (x * f).round() / f;
    if r == 0.0 {
        0.0
    } else {
        r
    }
}

/// The frequency column of a CSV table.
#[derive(Clone, Copy)]
enum FrequencyColumn {
    Period,
    Omega,
    Hertz,
}

/// The documented CSV layout (`docs/sea.md`): lines starting with `#` are
/// comments; the first other line is the header; then one row per
/// frequency and heading. Columns, in any order:
///
/// - one of `period_s`, `omega_rad_s`, `frequency_Hz`;
/// - `heading_deg`;
/// - for each of surge, sway, heave: `<name>_amp_m_m` and
///   `<name>_phase_deg` (or `_phase_rad`);
/// - for each of roll, pitch, yaw: `<name>_amp_deg_m` (or `_amp_rad_m`)
///   and `<name>_phase_deg` (or `_phase_rad`).
///
/// A coordinate left out has no response. `phase` and `heading` say the
/// file's conventions. A leading UTF-8 byte-order mark is ignored.
///
/// The grid's completeness is checked from the distinct frequencies and
/// headings before the table is made, in memory and time in proportion to
/// the rows (times log): a file of N rows each with its own period and
/// heading is refused without making its N × N grid.
pub fn read_csv(text: &str, phase: PhaseConvention, heading: HeadingConvention) -> Result<RaoTable, RaoError> {
    let text = text.strip_prefix(BOM).unwrap_or(text);
    let mut lines =
        text.lines().enumerate().map(|(i, l)| (i + 1, l.trim())).filter(|(_, l)| !l.is_empty() && !l.starts_with('#'));
    let (header_line, header) = lines.next().ok_or(RaoError::Grid("the file has no header line".into()))?;
    let names: Vec<&str> = header.split(',').map(str::trim).collect();
    let syntax = |line: usize, message: String| RaoError::Syntax { line, message };
    let mut freq: Option<(usize, FrequencyColumn)> = None;
    let mut head: Option<usize> = None;
    // Per coordinate: (amplitude column, scale to SI), (phase column, scale to rad).
    let mut amp: [Option<(usize, f64)>; 6] = [None; 6];
    let mut pha: [Option<(usize, f64)>; 6] = [None; 6];
    for (c, name) in names.iter().enumerate() {
        let slot = match *name {
            "period_s" => freq.replace((c, FrequencyColumn::Period)).map(|_| "frequency"),
            "omega_rad_s" => freq.replace((c, FrequencyColumn::Omega)).map(|_| "frequency"),
            "frequency_Hz" => freq.replace((c, FrequencyColumn::Hertz)).map(|_| "frequency"),
            "heading_deg" => head.replace(c).map(|_| "heading_deg"),
            _ => {
                let known = COORDINATES.iter().enumerate().find_map(|(k, coord)| {
                    let rest = name.strip_prefix(coord)?.strip_prefix('_')?;
                    let linear = k < 3;
                    match rest {
                        "amp_m_m" if linear => Some((k, true, 1.0)),
                        "amp_deg_m" if !linear => Some((k, true, 1f64.to_radians())),
                        "amp_rad_m" if !linear => Some((k, true, 1.0)),
                        "phase_deg" => Some((k, false, 1f64.to_radians())),
                        "phase_rad" => Some((k, false, 1.0)),
                        _ => None,
                    }
                });
                match known {
                    Some((k, true, scale)) => amp[k].replace((c, scale)).map(|_| COORDINATES[k]),
                    Some((k, false, scale)) => pha[k].replace((c, scale)).map(|_| COORDINATES[k]),
                    None => {
                        return Err(syntax(
                            header_line,
                            format!(
                                "unknown column {} (known: period_s, omega_rad_s or frequency_Hz; heading_deg; \
                                 <surge|sway|heave>_amp_m_m; <roll|pitch|yaw>_amp_deg_m or _amp_rad_m; \
                                 <coordinate>_phase_deg or _phase_rad)",
                                quote(name)
                            ),
                        ))
                    }
                }
            }
        };
        if let Some(what) = slot {
            return Err(syntax(header_line, format!("two columns give the {what}")));
        }
    }
    let (fc, kind) =
        freq.ok_or_else(|| syntax(header_line, "no frequency column (period_s, omega_rad_s or frequency_Hz)".into()))?;
    let hc = head.ok_or_else(|| syntax(header_line, "no heading_deg column".into()))?;
    for k in 0..6 {
        if amp[k].is_some() != pha[k].is_some() {
            return Err(syntax(header_line, format!("{} needs both an amplitude and a phase column", COORDINATES[k])));
        }
    }
    let mut grid = Grid::new();
    for (line, l) in lines {
        let cells: Vec<&str> = l.split(',').map(str::trim).collect();
        if cells.len() != names.len() {
            return Err(syntax(line, format!("{} values for {} columns", cells.len(), names.len())));
        }
        let num = |c: usize| -> Result<f64, RaoError> {
            cells[c]
                .parse::<f64>()
                .ok()
                .filter(|v| v.is_finite())
                .ok_or_else(|| syntax(line, format!("{} in column {} is not a number", quote(cells[c]), names[c])))
        };
        let f = num(fc)?;
        let omega = match kind {
            FrequencyColumn::Period => TAU / f,
            FrequencyColumn::Omega => f,
            FrequencyColumn::Hertz => TAU * f,
        };
        if !(f > 0.0 && omega.is_finite()) {
            return Err(syntax(line, format!("{} = {}: must be positive", names[fc], number(f))));
        }
        let mut beta = num(hc)?.to_radians();
        if heading == HeadingConvention::ComingFrom {
            beta += PI;
        }
        let mut raos = [Rao::ZERO; 6];
        for k in 0..6 {
            if let (Some((ac, asc)), Some((pc, psc))) = (amp[k], pha[k]) {
                let a = num(ac)?;
                if a < 0.0 {
                    return Err(syntax(
                        line,
                        format!("{} = {}: an amplitude cannot be negative", names[ac], number(a)),
                    ));
                }
                let p = num(pc)? * psc;
                raos[k] = Rao { amplitude: a * asc, phase: if phase == PhaseConvention::Lag { -p } else { p } };
            }
        }
        let cell = grid.cell(omega, beta);
        grid.push(line, omega, beta, cell, raos);
    }
    grid.finish()
}

/// Tolerance for matching headings, rad on the circle.
const HEADING_TOL: f64 = 1e-9;

/// A key of `x` whose unsigned order is the numeric order of `x` (−0 taken
/// as +0).
fn ordered(x: f64) -> u64 {
    let b = (x + 0.0).to_bits();
    if b >> 63 == 0 {
        b | 1 << 63
    } else {
        !b
    }
}

/// The distinct values of one axis of a table's grid, its frequencies or
/// its headings, in the order of their first appearance: a value read is
/// the first listed value it matches (ω within [`GRID_TOL`] of it,
/// relative; β within [`HEADING_TOL`] on the circle), or a new one. The
/// listed values are indexed in order (of β in [0, 2π) on the circle), so
/// that a value is matched in O(log n) time: those within the tolerance
/// are at most a few, as two listed values never match each other.
struct Axis {
    /// Whether the values are angles, matched on the circle.
    circle: bool,
    /// The distinct values, in the order of their first appearance (ω in
    /// rad/s, or β in rad as read).
    values: Vec<f64>,
    /// ([`ordered`] key of each value, or of its angle in [0, 2π); its
    /// index in `values`).
    sorted: std::collections::BTreeSet<(u64, usize)>,
}

impl Axis {
    fn new(circle: bool) -> Self {
        Axis { circle, values: Vec::new(), sorted: std::collections::BTreeSet::new() }
    }

    /// Whether the value `x` read matches the listed value `y`.
    fn matches(&self, x: f64, y: f64) -> bool {
        if self.circle {
            wrap_half(x - y).abs() <= HEADING_TOL
        } else {
            (x - y).abs() <= GRID_TOL * x.abs()
        }
    }

    /// The index of the value `x` (finite): the first listed value it
    /// matches, or a new one listed last.
    fn index(&mut self, x: f64) -> usize {
        // Every value `x` matches lies within `reach` of its key (twice the
        // tolerance: a margin for the rounding of the keys).
        let (key, reach) =
            if self.circle { (wrap_circle(x), 2.0 * HEADING_TOL) } else { (x, 2.0 * GRID_TOL * x.abs()) };
        let mut spans = vec![(key - reach, key + reach)];
        if self.circle && key - reach < 0.0 {
            spans.push((key - reach + TAU, TAU));
        }
        if self.circle && key + reach >= TAU {
            spans.push((0.0, key + reach - TAU));
        }
        let found = spans
            .iter()
            .flat_map(|&(lo, hi)| self.sorted.range((ordered(lo), 0)..=(ordered(hi), usize::MAX)))
            .map(|&(_, i)| i)
            .filter(|&i| self.matches(x, self.values[i]))
            .min();
        found.unwrap_or_else(|| {
            let i = self.values.len();
            self.values.push(x);
            self.sorted.insert((ordered(key), i));
            i
        })
    }
}

/// One row of a table as read: its line, frequency ω (rad/s) and heading β
/// (rad, going-to), its cell (the indices of ω and β in the grid's
/// [`Axis`]es) and its six RAOs.
struct GridRow {
    line: usize,
    omega: f64,
    beta: f64,
    cell: (usize, usize),
    raos: [Rao; 6],
}

/// A table's rows as they are read, each placed on the grid of the
/// distinct frequencies and headings read so far. Memory and time are in
/// proportion to the rows (times log): the full grid is allocated only
/// once it is known to be complete.
struct Grid {
    omegas: Axis,
    headings: Axis,
    rows: Vec<GridRow>,
}

impl Grid {
    fn new() -> Self {
        Grid { omegas: Axis::new(false), headings: Axis::new(true), rows: Vec::new() }
    }

    /// The cell of frequency `omega` (rad/s) and heading `beta` (rad),
    /// both finite.
    fn cell(&mut self, omega: f64, beta: f64) -> (usize, usize) {
        (self.omegas.index(omega), self.headings.index(beta))
    }

    /// Adds the row of `line` at `omega` and `beta` in its `cell`.
    fn push(&mut self, line: usize, omega: f64, beta: f64, cell: (usize, usize), raos: [Rao; 6]) {
        self.rows.push(GridRow { line, omega, beta, cell, raos });
    }

    /// The table, if the rows form a complete grid: every frequency at
    /// every heading, once. Else the first row (in the file) of a cell
    /// given twice, or the first cell missing (by frequency, then heading,
    /// each in the order of first appearance).
    fn finish(self) -> Result<RaoTable, RaoError> {
        let Grid { omegas, headings, rows } = self;
        if rows.is_empty() {
            return Err(RaoError::Grid("the table has no rows".into()));
        }
        let mut seen = std::collections::HashSet::with_capacity(rows.len());
        if let Some(r) = rows.iter().find(|r| !seen.insert(r.cell)) {
            return Err(RaoError::Syntax {
                line: r.line,
                message: format!(
                    "period {} s and heading {:.2}° appear twice",
                    fixed(TAU / r.omega, 4),
                    wrap_circle(r.beta).to_degrees()
                ),
            });
        }
        drop(seen);
        let (nf, nh) = (omegas.values.len(), headings.values.len());
        // With no cell twice, the grid is complete when it has as many rows
        // as cells.
        if nf.checked_mul(nh) != Some(rows.len()) {
            let mut per_frequency = vec![0usize; nf];
            for r in &rows {
                per_frequency[r.cell.0] += 1;
            }
            let i = per_frequency.iter().position(|&n| n < nh).expect("a frequency lacks a heading");
            let mut has = vec![false; nh];
            for r in rows.iter().filter(|r| r.cell.0 == i) {
                has[r.cell.1] = true;
            }
            let j = has.iter().position(|h| !h).expect("a heading is missing");
            return Err(RaoError::Grid(format!(
                "the table has no row for period {} s at heading {:.2}° (every period needs every heading)",
                fixed(TAU / omegas.values[i], 4),
                wrap_circle(headings.values[j]).to_degrees()
            )));
        }
        let mut values = vec![[Rao::ZERO; 6]; rows.len()];
        for r in rows {
            values[r.cell.0 * nh + r.cell.1] = r.raos;
        }
        RaoTable::new(omegas.values, headings.values, values)
    }
}

/// WAMIT's motion RAO output (the `.4` file): one line per period, heading
/// and mode, `PER BETA I MOD(ξ) PHA(ξ) Re(ξ) Im(ξ)`, with PER the period in
/// s (the default `IPEROUT = 1`; PER ≤ 0, WAMIT's zero and infinite
/// periods, are skipped), BETA the heading in degrees (going-to), I the
/// mode 1–6 (higher, generalised modes are skipped), and ξ
/// non-dimensionalised as ξ/A for translations and ξ·ULEN/A for rotations;
/// phases lead. `ulen` is the file's ULEN in m. The response is taken from
/// Re and Im. A mode missing from the file has no response. A leading
/// UTF-8 byte-order mark is ignored; the grid is checked as
/// [`read_csv`] checks it.
pub fn read_wamit4(text: &str, ulen: f64) -> Result<RaoTable, RaoError> {
    let text = text.strip_prefix(BOM).unwrap_or(text);
    if !(ulen.is_finite() && ulen > 0.0) {
        return Err(RaoError::Grid(format!("ULEN = {}: must be a positive length in m", number(ulen))));
    }
    let mut grid = Grid::new();
    // The row of each cell.
    let mut row_of: std::collections::HashMap<(usize, usize), usize> = std::collections::HashMap::new();
    for (i, l) in text.lines().enumerate() {
        let line = i + 1;
        let f: Vec<&str> = l.split_whitespace().collect();
        if f.is_empty() {
            continue;
        }
        if f.len() != 7 {
            return Err(RaoError::Syntax {
                line,
                message: format!("{} fields; a .4 line has 7: PER BETA I MOD PHA RE IM", f.len()),
            });
        }
        let num = |k: usize| -> Result<f64, RaoError> {
            f[k].replace(['D', 'd'], "E").parse::<f64>().ok().filter(|v| v.is_finite()).ok_or_else(|| {
                RaoError::Syntax { line, message: format!("field {} {} is not a number", k + 1, quote(f[k])) }
            })
        };
        let per = num(0)?;
        let beta = num(1)?.to_radians();
        let mode = num(2)?;
        if mode.fract() != 0.0 || mode < 1.0 {
            return Err(RaoError::Syntax { line, message: format!("mode {} is not a mode number", quote(f[2])) });
        }
        let (re, im) = (num(5)?, num(6)?);
        if per <= 0.0 || mode > 6.0 {
            continue;
        }
        let k = mode as usize - 1;
        let scale = if k < 3 { 1.0 } else { 1.0 / ulen };
        let omega = TAU / per;
        if !omega.is_finite() {
            return Err(RaoError::Syntax {
                line,
                message: format!("PER = {per:e} s is too short: its frequency 2π/PER is not a finite number"),
            });
        }
        let rao = Rao { amplitude: re.hypot(im) * scale, phase: im.atan2(re) };
        let cell = grid.cell(omega, beta);
        match row_of.entry(cell) {
            std::collections::hash_map::Entry::Occupied(e) => grid.rows[*e.get()].raos[k] = rao,
            std::collections::hash_map::Entry::Vacant(e) => {
                e.insert(grid.rows.len());
                let mut r = [Rao::ZERO; 6];
                r[k] = rao;
                grid.push(line, omega, beta, cell, r);
            }
        }
    }
    grid.finish()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn rao(a: f64, p_deg: f64) -> Rao {
        Rao { amplitude: a, phase: p_deg.to_radians() }
    }

    /// A 2 × 3 table with distinct values in every slot.
    fn small() -> RaoTable {
        let omegas = vec![0.5, 1.0];
        let headings = vec![0.0, 90f64.to_radians(), PI];
        let values = (0..6)
            .map(|n| std::array::from_fn(|k| rao(0.1 * (n + 1) as f64 + 0.01 * k as f64, 10.0 * n as f64 + k as f64)))
            .collect();
        RaoTable::new(omegas, headings, values).unwrap()
    }

    #[test]
    fn grid_points_are_returned_exactly() {
        let t = small();
        for (i, &w) in t.omegas().iter().enumerate() {
            for (j, &b) in t.headings().iter().enumerate() {
                assert_eq!(t.at(w, b).unwrap(), t.value(i, j));
            }
        }
    }

    #[test]
    fn interpolation_is_bilinear_in_amplitude_and_phase() {
        let t = small();
        let r = t.at(0.75, 45f64.to_radians()).unwrap();
        for k in 0..6 {
            let corners = [t.value(0, 0)[k], t.value(0, 1)[k], t.value(1, 0)[k], t.value(1, 1)[k]];
            let amp = corners.iter().map(|c| c.amplitude).sum::<f64>() / 4.0;
            let ph = corners.iter().map(|c| c.phase).sum::<f64>() / 4.0;
            assert!((r[k].amplitude - amp).abs() < 1e-14 && (r[k].phase - ph).abs() < 1e-14);
        }
    }

    #[test]
    fn phase_interpolates_along_the_shorter_arc() {
        let t = RaoTable::new(vec![1.0, 2.0], vec![0.0], vec![[rao(1.0, 170.0); 6], [rao(1.0, -170.0); 6]]).unwrap();
        let r = t.at(1.5, 0.0).unwrap()[0];
        assert!((wrap_half(r.phase).abs() - PI).abs() < 1e-12, "{}", r.phase.to_degrees());
    }

    #[test]
    fn symmetric_tables_mirror_sway_roll_and_yaw() {
        let t = small();
        assert!(t.is_symmetric());
        let a = t.at(0.7, 60f64.to_radians()).unwrap();
        let b = t.at(0.7, 300f64.to_radians()).unwrap();
        let c = t.at(0.7, -60f64.to_radians()).unwrap();
        assert_eq!(b, c);
        for k in 0..6 {
            assert!((a[k].amplitude - b[k].amplitude).abs() < 1e-15);
            let shift = if MIRRORED[k] { PI } else { 0.0 };
            assert!(wrap_half(b[k].phase - a[k].phase - shift).abs() < 1e-12, "{k}");
        }
    }

    #[test]
    fn full_circle_tables_wrap() {
        let hs: Vec<f64> = (0..8).map(|j| (45.0 * j as f64).to_radians()).collect();
        let values = (0..8).map(|j| [rao(j as f64, 0.0); 6]).collect();
        let t = RaoTable::new(vec![1.0], hs, values).unwrap();
        assert!(!t.is_symmetric());
        // Halfway between 315° (7) and 360° = 0° (0).
        assert!((t.at(1.0, 337.5f64.to_radians()).unwrap()[0].amplitude - 3.5).abs() < 1e-12);
        assert!((t.at(1.0, -22.5f64.to_radians()).unwrap()[0].amplitude - 3.5).abs() < 1e-12);
    }

    #[test]
    fn out_of_range_is_refused() {
        let t = small();
        assert!(matches!(t.at(0.4, 0.0), Err(RaoError::OutOfRange(_))));
        assert!(matches!(t.at(1.1, 0.0), Err(RaoError::OutOfRange(_))));
        assert!(matches!(t.at(f64::NAN, 0.0), Err(RaoError::OutOfRange(_))));
        let partial = RaoTable::new(vec![1.0], vec![PI / 2.0, PI], vec![[Rao::UNIT; 6]; 2]).unwrap();
        let e = partial.at(1.0, 0.3).unwrap_err().to_string();
        assert!(e.contains("outside the RAO table's headings 90.00°–180.00°"), "{e}");
    }

    #[test]
    fn csv_round_trips_and_reads_every_convention() {
        let t = small();
        let csv = t.to_csv("a test table\nsecond line");
        let back = read_csv(&csv, PhaseConvention::Lead, HeadingConvention::GoingTo).unwrap();
        for i in 0..2 {
            for j in 0..3 {
                for k in 0..6 {
                    let (a, b) = (t.value(i, j)[k], back.value(i, j)[k]);
                    assert!((a.amplitude - b.amplitude).abs() < 1e-7 * a.amplitude.max(1e-3));
                    assert!(wrap_half(a.phase - b.phase).abs() < 1e-7);
                }
            }
        }
        // Lag and coming-from: the same table with phases negated and headings turned.
        let lag = read_csv(&csv, PhaseConvention::Lag, HeadingConvention::ComingFrom).unwrap();
        let a = t.at(0.6, 30f64.to_radians()).unwrap();
        let b = lag.at(0.6, 210f64.to_radians()).unwrap();
        for k in 0..6 {
            assert!((a[k].amplitude - b[k].amplitude).abs() < 1e-7);
            assert!(wrap_half(a[k].phase + b[k].phase).abs() < 1e-7);
        }
    }

    #[test]
    fn csv_errors_name_the_line_and_column() {
        let lead = (PhaseConvention::Lead, HeadingConvention::GoingTo);
        let e = read_csv("period_s,heading_deg,heave_amp_m_m\n", lead.0, lead.1).unwrap_err().to_string();
        assert!(e.contains("heave needs both"), "{e}");
        let e =
            read_csv("period_s,heading_deg,heave_amp_deg_m,heave_phase_deg\n", lead.0, lead.1).unwrap_err().to_string();
        assert!(e.contains("line 1: unknown column `heave_amp_deg_m`"), "{e}");
        let e = read_csv("# c\nperiod_s,heading_deg,heave_amp_m_m,heave_phase_deg\n8,0,x,0\n", lead.0, lead.1)
            .unwrap_err()
            .to_string();
        assert!(e.contains("line 3: `x` in column heave_amp_m_m is not a number"), "{e}");
        let e = read_csv(
            "period_s,heading_deg,heave_amp_m_m,heave_phase_deg\n8,0,1,0\n8,90,1,0\n9,0,1,0\n",
            lead.0,
            lead.1,
        )
        .unwrap_err()
        .to_string();
        assert!(e.contains("no row for period 9.0000 s at heading 90.00°"), "{e}");
        let e = read_csv("period_s,heading_deg,heave_amp_m_m,heave_phase_deg\n8,0,-1,0\n", lead.0, lead.1)
            .unwrap_err()
            .to_string();
        assert!(e.contains("line 2: heave_amp_m_m = -1: an amplitude cannot be negative"), "{e}");
    }

    #[test]
    fn a_byte_order_mark_is_ignored() {
        let csv = small().to_csv("a comment");
        let lead = (PhaseConvention::Lead, HeadingConvention::GoingTo);
        let with = read_csv(&format!("{BOM}{csv}"), lead.0, lead.1).unwrap();
        assert_eq!(with, read_csv(&csv, lead.0, lead.1).unwrap());
        // The header as the first line, without a comment before it.
        let bare = csv.lines().skip(1).collect::<Vec<_>>().join("\n");
        assert_eq!(read_csv(&format!("{BOM}{bare}"), lead.0, lead.1).unwrap(), with);
        let wamit = "8.0 180.0 3 1 0 1 0\n";
        assert_eq!(read_wamit4(&format!("{BOM}{wamit}"), 1.0).unwrap(), read_wamit4(wamit, 1.0).unwrap());
    }

    #[test]
    fn values_within_the_tolerance_are_one_grid_value_the_first_read_kept() {
        // 8 s and 8·(1 + 5e-10) s are one period; 0° and 360° − 1e-8° one
        // heading (1.7e-10 rad apart on the circle), 90° and 90° + 1e-8°
        // another; the values first read are the grid's.
        let lead = (PhaseConvention::Lead, HeadingConvention::GoingTo);
        let text = "period_s,heading_deg,heave_amp_m_m,heave_phase_deg\n\
                    8,359.99999999,1,0\n8.000000004,90,2,0\n9,0.0,3,0\n9,90.00000001,4,0\n";
        let t = read_csv(text, lead.0, lead.1).unwrap();
        assert_eq!(t.omegas(), [TAU / 9.0, TAU / 8.0]);
        // Sorted: 90° before 359.99999999°.
        assert_eq!(t.headings(), [90f64.to_radians(), 359.99999999f64.to_radians()]);
        assert_eq!(t.value(1, 0)[2].amplitude, 2.0);
        assert_eq!(t.value(0, 1)[2].amplitude, 3.0);
        // A period given twice at a heading: the second row is named.
        let twice = "period_s,heading_deg,heave_amp_m_m,heave_phase_deg\n8,0,1,0\n8,90,1,0\n8.000000001,360,1,0\n";
        let e = read_csv(twice, lead.0, lead.1).unwrap_err().to_string();
        assert_eq!(e, "line 4: period 8.0000 s and heading 0.00° appear twice");
        // Modes of one row of a .4 file on lines of slightly different
        // periods and headings are one row.
        let t = read_wamit4("8.0 180.0 3 1 0 1 0\n8.000000004 -180.0 4 1 0 1 0\n", 1.0).unwrap();
        assert_eq!((t.omegas().len(), t.headings().len()), (1, 1));
        assert_eq!((t.value(0, 0)[2].amplitude, t.value(0, 0)[3].amplitude), (1.0, 1.0));
    }

    #[test]
    fn a_period_too_short_for_a_finite_frequency_is_refused_by_its_line() {
        let e = read_wamit4("8.0 180.0 3 1 0 1 0\n5e-324 180.0 3 1 0 1 0\n", 1.0).unwrap_err().to_string();
        assert!(e.starts_with("line 2: PER = 5e-324 s is too short"), "{e}");
    }

    #[test]
    fn a_cell_with_backquotes_is_quoted_so_that_the_message_stays_whole() {
        let lead = (PhaseConvention::Lead, HeadingConvention::GoingTo);
        let v = format!("1`{}", "9".repeat(300));
        let text = format!("period_s,heading_deg,heave_amp_m_m,heave_phase_deg\n8,0,{v},0\n");
        let e = crate::message::one_line(&read_csv(&text, lead.0, lead.1).unwrap_err().to_string());
        assert_eq!(
            e,
            format!("line 2: \"1`{}…\" (262 more characters) in column heave_amp_m_m is not a number", "9".repeat(38))
        );
    }

    #[test]
    fn wamit_rotations_are_divided_by_ulen() {
        // Heave 0.9∠−30°, pitch ξ·L/A = 1.5 with L = 50 → 0.03 rad/m at 90°.
        let (c30, s30) = ((-30f64).to_radians().cos(), (-30f64).to_radians().sin());
        let text = format!(
            "  8.0  180.0  3  0.9  -30.0  {}  {}\n  8.0  180.0  5  1.5  90.0  0.0  1.5\n -1.0 180.0 3 1 0 1 0\n 8.0 180.0 7 1 0 1 0\n",
            0.9 * c30,
            0.9 * s30
        );
        let t = read_wamit4(&text, 50.0).unwrap();
        let r = t.at(TAU / 8.0, PI).unwrap();
        assert!((r[2].amplitude - 0.9).abs() < 1e-12 && (r[2].phase + 30f64.to_radians()).abs() < 1e-12);
        assert!((r[4].amplitude - 0.03).abs() < 1e-12 && (r[4].phase - FRAC_PI_2).abs() < 1e-12);
        assert_eq!(r[0], Rao::ZERO);
        let e = read_wamit4("8.0 180 3 1 0 1\n", 1.0).unwrap_err().to_string();
        assert!(e.contains("line 1: 6 fields"), "{e}");
    }

    use std::f64::consts::FRAC_PI_2;
}
