//! Results of a run: the time series, its peaks, the summary, and their
//! writers (CSV and JSON).

use std::io::Write;
use std::path::Path;

use serde::Serialize;

use crate::model::{Landing, TwoBlockTrip};
use crate::output::{self, OutputError};

pub mod keys;
pub mod peaks;
pub use keys::{summary_key, Quantity, SUMMARY_KEYS};
pub use peaks::{ConnectionPeaks, Extremes, Peak, SummaryPeaks};

/// One row of the time series.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Sample {
    /// Time, s.
    pub t: f64,
    /// Tension of one hoist rope line, N.
    pub hoist_tension: f64,
    /// Tension of one luffing rope line, N.
    pub luffing_tension: f64,
    /// Load (hook) position in {0}, m.
    pub load: [f64; 3],
    /// Vertical load velocity in {0}, m/s.
    pub load_vz: f64,
    /// Shock absorber stroke, m (0 when locked).
    pub sa_stroke: f64,
    /// Shock absorber element force, N (0 when locked).
    pub sa_force: f64,
    /// Luffing angle ψ, degrees.
    pub boom_angle_deg: f64,
    /// Magnitude of the hoist rope's force on the hook, N.
    pub hook_load: f64,
    /// Normal force of the deck on the load, N (0 in the air).
    pub deck_support: f64,
    /// Height of the load above its resting plane on the deck, m.
    pub height_above_deck: f64,
    /// Hoist drum speed, rad/s.
    pub drum_speed: f64,
    /// Hoist motor torque at the drum, N·m (0 for a kinematic hoist).
    pub motor_torque: f64,
    /// 0 in the air, 1 resting on the deck, 2 fixed to the deck.
    pub load_state: u8,
    /// Slew bearing: force of the pedestal on the slewing part, N, and its
    /// moment about the bearing centre, N·m, both in {2}: [Fx, Fy, Fz, Mx, My, Mz].
    pub slew_bearing: [f64; 6],
    /// Boom foot pin: force of the slewing part on the boom, N, and its
    /// moment about the pin, N·m, in {2} axes: [Fx, Fy, Fz, Mx, My, Mz].
    pub foot_pin: [f64; 6],
    /// Height (z in {0}) of the deck point under the load (its resting
    /// point while it rests), m: the deck's heave as the load sees it.
    pub deck_z: f64,
}

/// One column of the time series: its name in the CSV header (the
/// quantity with its unit as a suffix), its unit, what it is, and how to
/// read it from a [`Sample`]. [`COLUMNS`] is the one table from which the
/// CSV header, the CSV rows and any array export are made.
#[derive(Debug, Clone, Copy)]
pub struct Column {
    /// Name in the CSV header, e.g. `hoist_tension_N`.
    pub name: &'static str,
    /// Unit ("" for a dimensionless code).
    pub unit: &'static str,
    /// What the column holds.
    pub description: &'static str,
    /// The column's value in a sample.
    pub value: fn(&Sample) -> f64,
}

/// Number of columns of the time series.
pub const COLUMN_COUNT: usize = 29;

/// The columns of the time series, in CSV order.
pub static COLUMNS: [Column; COLUMN_COUNT] = [
    Column { name: "t_s", unit: "s", description: "time", value: |s| s.t },
    Column {
        name: "hoist_tension_N",
        unit: "N",
        description: "tension of one hoist rope line",
        value: |s| s.hoist_tension,
    },
    Column {
        name: "luffing_tension_N",
        unit: "N",
        description: "tension of one luffing rope line",
        value: |s| s.luffing_tension,
    },
    Column { name: "load_x_m", unit: "m", description: "load (hook) x in {0}", value: |s| s.load[0] },
    Column { name: "load_y_m", unit: "m", description: "load (hook) y in {0}", value: |s| s.load[1] },
    Column { name: "load_z_m", unit: "m", description: "load (hook) z in {0}", value: |s| s.load[2] },
    Column {
        name: "sa_stroke_m",
        unit: "m",
        description: "shock absorber stroke (0 when locked)",
        value: |s| s.sa_stroke,
    },
    Column { name: "boom_angle_deg", unit: "deg", description: "luffing angle ψ", value: |s| s.boom_angle_deg },
    Column {
        name: "hook_load_N",
        unit: "N",
        description: "magnitude of the hoist rope's force on the hook",
        value: |s| s.hook_load,
    },
    Column { name: "load_vz_m_s", unit: "m/s", description: "vertical load velocity in {0}", value: |s| s.load_vz },
    Column {
        name: "sa_force_N",
        unit: "N",
        description: "shock absorber element force (0 when locked)",
        value: |s| s.sa_force,
    },
    Column {
        name: "deck_support_N",
        unit: "N",
        description: "normal force of the deck on the load (0 in the air)",
        value: |s| s.deck_support,
    },
    Column {
        name: "height_above_deck_m",
        unit: "m",
        description: "height of the load above its resting plane on the deck",
        value: |s| s.height_above_deck,
    },
    Column { name: "drum_speed_rad_s", unit: "rad/s", description: "hoist drum speed", value: |s| s.drum_speed },
    Column {
        name: "motor_torque_N_m",
        unit: "N·m",
        description: "hoist motor torque at the drum (0 for a kinematic hoist)",
        value: |s| s.motor_torque,
    },
    Column {
        name: "load_state",
        unit: "",
        description: "0 in the air, 1 resting on the deck, 2 fixed to the deck",
        value: |s| f64::from(s.load_state),
    },
    Column {
        name: "slew_Fx_N",
        unit: "N",
        description: "slew bearing force along x of {2} (pedestal on the slewing part)",
        value: |s| s.slew_bearing[0],
    },
    Column {
        name: "slew_Fy_N",
        unit: "N",
        description: "slew bearing force along y of {2} (pedestal on the slewing part)",
        value: |s| s.slew_bearing[1],
    },
    Column {
        name: "slew_Fz_N",
        unit: "N",
        description: "slew bearing force along z of {2} (pedestal on the slewing part)",
        value: |s| s.slew_bearing[2],
    },
    Column {
        name: "slew_Mx_N_m",
        unit: "N·m",
        description: "slew bearing moment about x of {2}",
        value: |s| s.slew_bearing[3],
    },
    Column {
        name: "slew_My_N_m",
        unit: "N·m",
        description: "slew bearing moment about y of {2}",
        value: |s| s.slew_bearing[4],
    },
    Column {
        name: "slew_Mz_N_m",
        unit: "N·m",
        description: "slew bearing moment about z of {2}",
        value: |s| s.slew_bearing[5],
    },
    Column {
        name: "pin_Fx_N",
        unit: "N",
        description: "boom foot pin force along x of {2} (slewing part on the boom)",
        value: |s| s.foot_pin[0],
    },
    Column {
        name: "pin_Fy_N",
        unit: "N",
        description: "boom foot pin force along y of {2} (slewing part on the boom)",
        value: |s| s.foot_pin[1],
    },
    Column {
        name: "pin_Fz_N",
        unit: "N",
        description: "boom foot pin force along z of {2} (slewing part on the boom)",
        value: |s| s.foot_pin[2],
    },
    Column {
        name: "pin_Mx_N_m",
        unit: "N·m",
        description: "boom foot pin moment about x of {2}",
        value: |s| s.foot_pin[3],
    },
    Column {
        name: "pin_My_N_m",
        unit: "N·m",
        description: "boom foot pin moment about y of {2}",
        value: |s| s.foot_pin[4],
    },
    Column {
        name: "pin_Mz_N_m",
        unit: "N·m",
        description: "boom foot pin moment about z of {2}",
        value: |s| s.foot_pin[5],
    },
    Column {
        name: "deck_z_m",
        unit: "m",
        description: "z in {0} of the deck point under the load (its resting point while resting)",
        value: |s| s.deck_z,
    },
];

impl Column {
    /// The column as a [`Quantity`] (its name, unit and description).
    pub fn quantity(&self) -> Quantity {
        Quantity { name: self.name, unit: self.unit, description: self.description }
    }
}

/// The CSV header: the column names of [`COLUMNS`] joined by commas.
pub fn csv_header() -> String {
    COLUMNS.iter().map(|c| c.name).collect::<Vec<_>>().join(",")
}

impl Sample {
    /// The row's values in the order of [`COLUMNS`] (the load state as
    /// 0.0, 1.0 or 2.0).
    pub fn values(&self) -> [f64; COLUMN_COUNT] {
        std::array::from_fn(|i| (COLUMNS[i].value)(self))
    }

    /// Name of the first column whose value is NaN or infinite, if any.
    pub fn first_non_finite(&self) -> Option<&'static str> {
        COLUMNS.iter().find(|c| !(c.value)(self).is_finite()).map(|c| c.name)
    }
}

/// Appends `v` to `out` as Rust's `{}` formatting writes it: the shortest
/// decimal that reads back as the same `f64`, in positional notation
/// without an exponent ("1", "0.00001234", "-0", "NaN", "inf"). The digits
/// come from [`zmij`] (Schubfach, the shortest round-trip digits, as `{}`
/// yields them), several times faster than `{}` through `std::fmt`; only
/// their layout is done here. Where two shortest decimals are equally near
/// the value (a 17-digit tie, seen only above 7e8 in magnitude), zmij
/// rounds to even where `std` rounds up: both read back to the same `f64`.
pub fn push_decimal(out: &mut Vec<u8>, v: f64, buffer: &mut zmij::Buffer) {
    if !v.is_finite() {
        out.extend_from_slice(if v.is_nan() {
            b"NaN"
        } else if v > 0.0 {
            b"inf"
        } else {
            b"-inf"
        });
        return;
    }
    let text = buffer.format_finite(v).as_bytes();
    // Positional already ("12.5", "0.001", "3.0"): as `{}` but for the ".0"
    // of an integer.
    if !text.contains(&b'e') {
        out.extend_from_slice(text.strip_suffix(b".0").unwrap_or(text));
        return;
    }
    let (negative, text) = match text.split_first() {
        Some((b'-', rest)) => (true, rest),
        _ => (false, text),
    };
    // text = I[.F][e[-]X]: value = I.F × 10^X.
    let (mantissa, exponent) = match text.iter().position(|&c| c == b'e' || c == b'E') {
        Some(i) => {
            let (m, e) = (&text[..i], &text[i + 1..]);
            let (sign, digits) = match e.split_first() {
                Some((b'-', d)) => (-1i32, d),
                Some((b'+', d)) => (1, d),
                _ => (1, e),
            };
            (m, sign * digits.iter().fold(0i32, |acc, &d| acc * 10 + i32::from(d - b'0')))
        }
        None => (text, 0),
    };
    let dot = mantissa.iter().position(|&c| c == b'.').unwrap_or(mantissa.len());
    // The digits without the dot; the decimal point sits after `point` of them.
    let mut digits = [0u8; 40];
    let mut len = 0;
    for &c in mantissa.iter().filter(|&&c| c != b'.') {
        digits[len] = c;
        len += 1;
    }
    let mut point = dot as i32 + exponent;
    let leading = digits[..len].iter().take_while(|&&c| c == b'0').count();
    let digits_all = digits;
    let mut d = &digits_all[leading..len];
    point -= leading as i32;
    while let Some((&b'0', rest)) = d.split_last() {
        d = rest;
    }
    if negative {
        out.push(b'-');
    }
    if d.is_empty() {
        out.push(b'0');
    } else if point <= 0 {
        out.extend_from_slice(b"0.");
        out.extend(std::iter::repeat_n(b'0', (-point) as usize));
        out.extend_from_slice(d);
    } else if point as usize >= d.len() {
        out.extend_from_slice(d);
        out.extend(std::iter::repeat_n(b'0', point as usize - d.len()));
    } else {
        let (int, frac) = d.split_at(point as usize);
        out.extend_from_slice(int);
        out.push(b'.');
        out.extend_from_slice(frac);
    }
}

/// Writes the time series as CSV: the header of [`COLUMNS`] at creation,
/// then one row per [`CsvWriter::row`], each value as [`push_decimal`]
/// writes it, buffered.
pub struct CsvWriter<W: Write> {
    out: std::io::BufWriter<W>,
    line: Vec<u8>,
    buffer: zmij::Buffer,
}

impl<W: Write> CsvWriter<W> {
    /// Starts a CSV on `out` with the header line.
    pub fn new(out: W) -> std::io::Result<Self> {
        let mut out = std::io::BufWriter::with_capacity(1 << 16, out);
        out.write_all(csv_header().as_bytes())?;
        out.write_all(b"\n")?;
        Ok(CsvWriter { out, line: Vec::with_capacity(64 * COLUMN_COUNT), buffer: zmij::Buffer::new() })
    }

    /// Writes one row.
    pub fn row(&mut self, s: &Sample) -> std::io::Result<()> {
        self.line.clear();
        for (i, c) in COLUMNS.iter().enumerate() {
            if i > 0 {
                self.line.push(b',');
            }
            push_decimal(&mut self.line, (c.value)(s), &mut self.buffer);
        }
        self.line.push(b'\n');
        self.out.write_all(&self.line)
    }

    /// Flushes and returns the underlying writer.
    pub fn finish(self) -> std::io::Result<W> {
        self.out.into_inner().map_err(|e| e.into_error())
    }
}

/// The summary of a run: `summary.json` holds it, with the standards'
/// factors beside it for a case in a sea state
/// ([`crate::studies::standards::RunReport`]). Its keys, with their units
/// and descriptions, are [`SUMMARY_KEYS`] (a new field needs its entry
/// there: a test compares the two).
#[derive(Debug, Clone, PartialEq, Serialize)]
#[allow(non_snake_case)] // units in field names: N for newton
pub struct Summary {
    /// Load case name.
    pub case: String,
    /// Crane name.
    pub crane: String,
    /// Whether the shock absorber worked.
    pub shock_absorber: bool,
    /// Integrator used ("rk4" or "dopri5").
    pub integrator: String,
    /// End time reached, s: the case's end time, or the time of an
    /// anti-two-block trip that ended the run.
    pub t_end_s: f64,
    /// Peak tension of one hoist rope line, N.
    pub hoist_tension_max_N: f64,
    /// Its time, s.
    pub hoist_tension_max_t_s: f64,
    /// Peak tension of one luffing rope line, N.
    pub luffing_tension_max_N: f64,
    /// Its time, s.
    pub luffing_tension_max_t_s: f64,
    /// Peak hook load (force of the falls on the hook), N.
    pub hook_load_max_N: f64,
    /// Static hook load m·g, N.
    pub static_hook_load_N: f64,
    /// Peak hook load over the static hook load.
    pub dynamic_factor: f64,
    /// First time the hoist rope went taut, s.
    pub first_taut_t_s: Option<f64>,
    /// Times the hoist rope went slack again, s.
    pub slack_t_s: Vec<f64>,
    /// First lift-off from the deck, s (null if none).
    pub lift_off_t_s: Option<f64>,
    /// Landings on the deck after lift-off (re-hits).
    pub landings: Vec<Landing>,
    /// Peak shock absorber stroke, m (null without shock absorber).
    pub sa_stroke_max_m: Option<f64>,
    /// Its time, s.
    pub sa_stroke_max_t_s: Option<f64>,
    /// Margin of the peak stroke to Δmax − Δsafe, m (negative: the safety
    /// stroke was used; null without shock absorber).
    pub sa_stroke_margin_m: Option<f64>,
    /// Times the shock absorber bottomed out on its stop, s.
    pub sa_bottoming_t_s: Vec<f64>,
    /// Events beyond the first 10 000 of their kind (slack, lift-off,
    /// landing, bottoming), counted but not listed above; absent when 0.
    #[serde(skip_serializing_if = "is_zero")]
    pub events_not_listed: usize,
    /// The anti-two-block trip (the hook came within
    /// `hoist_rope.two_block_distance_m` of the tip sheave), if any.
    pub two_block: Option<TwoBlockTrip>,
    /// Load z in {0} at the end, m.
    pub load_z_end_m: f64,
    /// Slew bearing loads (pedestal on the slewing part, in {2}).
    pub slew_bearing: ConnectionPeaks,
    /// Boom foot pin loads (slewing part on the boom, in {2} axes).
    pub foot_pin: ConnectionPeaks,
    /// Segments of the pedestal, A-frame and boom (0: rigid).
    pub elements: [usize; 3],
    /// Accepted integration steps.
    pub steps: usize,
    /// Rejected steps (adaptive).
    pub rejected_steps: usize,
    /// Right-hand-side evaluations.
    pub rhs_evaluations: usize,
    /// Events located.
    pub events: usize,
    /// Newton iterations of the initial equilibrium.
    pub newton_iterations: usize,
    /// Wall-clock time of the integration alone, s.
    pub solver_wall_s: f64,
}

/// How a front end shows the value of a result key (a summary key, a
/// column of a sweep's or a lift's table, a peak of its statistics): the
/// unit shown, the factor from the key's own SI unit to it and the
/// decimals. Made from the key's unit in its table ([`Quantity::shown`]),
/// never from its name: N·m is shown in kN·m to 1 decimal, N in kN to 2,
/// m in m to 4, a key without a unit (a factor, a count) to 4. The one
/// rule for every table, view and figure.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Shown {
    /// The unit shown, e.g. `kN`; `–` for none.
    pub unit: &'static str,
    /// The factor from the key's unit to the unit shown.
    pub scale: f64,
    /// Decimals shown.
    pub decimals: usize,
}

impl Shown {
    /// How a value in the SI unit `unit` is shown: N·m in kN·m, N in kN,
    /// N/m in kN/m; m, m/s, s, kg, Hz, deg and rad/s as they are; anything
    /// else (empty: no unit) as a number without a unit.
    pub fn for_unit(unit: &str) -> Shown {
        let (unit, scale, decimals) = match unit {
            "N·m" => ("kN·m", 1e-3, 1),
            "N" => ("kN", 1e-3, 2),
            "N/m" => ("kN/m", 1e-3, 1),
            "m" => ("m", 1.0, 4),
            "m/s" => ("m/s", 1.0, 4),
            "s" => ("s", 1.0, 4),
            "kg" => ("kg", 1.0, 1),
            "Hz" => ("Hz", 1.0, 4),
            "deg" => ("deg", 1.0, 4),
            "rad/s" => ("rad/s", 1.0, 4),
            _ => ("–", 1.0, 4),
        };
        Shown { unit, scale, decimals }
    }

    /// `v` (in the key's SI unit) in the unit shown: `v` divided by the
    /// inverse of [`Shown::scale`] (1000 for kN, exactly), so that the
    /// value is the correctly rounded quotient, as a division by 1e3 gives.
    /// Figures and printed tables scale by it.
    pub fn value(&self, v: f64) -> f64 {
        if self.scale == 1.0 {
            v
        } else {
            v / self.scale.recip()
        }
    }

    /// `v` (in the key's unit) as shown ([`Shown::value`]), without the
    /// unit, to [`Shown::decimals`].
    pub fn format(&self, v: f64) -> String {
        format!("{:.*}", self.decimals, self.value(v))
    }

    /// `v` (in the key's unit) as shown ([`Shown::value`]) to `figures`
    /// significant figures (no exponent: `223.8`, `0.2021`, `7164`), without
    /// the unit.
    pub fn format_significant(&self, v: f64, figures: i32) -> String {
        let x = self.value(v);
        let digits =
            if x == 0.0 || !x.is_finite() { 0 } else { (figures - 1 - x.abs().log10().floor() as i32).clamp(0, 9) };
        format!("{x:.*}", digits as usize)
    }

    /// `v` (in the key's unit) to `figures` significant figures
    /// ([`Shown::format_significant`]) with the unit shown: `223.8 kN`,
    /// `1.335` for a quantity without a unit.
    pub fn format_significant_with_unit(&self, v: f64, figures: i32) -> String {
        let text = self.format_significant(v, figures);
        match self.unit {
            "–" | "" => text,
            unit => format!("{text} {unit}"),
        }
    }

    /// `v` (in the key's unit) as shown with its unit, e.g. `187.73 kN`
    /// (the number alone for a quantity without a unit).
    pub fn format_with_unit(&self, v: f64) -> String {
        match self.unit {
            "–" | "" => self.format(v),
            unit => format!("{} {unit}", self.format(v)),
        }
    }

    /// A figure's or a table's label for a quantity: `text [unit shown]`,
    /// or `text` alone for a quantity without a unit.
    pub fn label(&self, text: &str) -> String {
        if self.unit == "–" {
            text.to_owned()
        } else {
            format!("{text} [{}]", self.unit)
        }
    }
}

fn is_zero(n: &usize) -> bool {
    *n == 0
}

/// Writes the time series as CSV ([`CsvWriter`]) to `out`.
pub fn csv_to(out: &mut dyn Write, samples: &[Sample]) -> std::io::Result<()> {
    let mut w = CsvWriter::new(out)?;
    for s in samples {
        w.row(s)?;
    }
    w.finish()?.flush()
}

/// The summary as pretty JSON, with a final newline.
pub fn summary_json(summary: &Summary) -> std::io::Result<String> {
    let text = serde_json::to_string_pretty(summary).map_err(std::io::Error::other)?;
    Ok(text + "\n")
}

/// Writes the time series as CSV ([`CsvWriter`]) to `path`, whole
/// ([`crate::output`]: a temporary file, then a rename).
pub fn write_csv(path: &Path, samples: &[Sample]) -> Result<(), OutputError> {
    output::write_with(path, |w| csv_to(w, samples))
}

/// Writes the summary as pretty JSON to `path`, whole.
pub fn write_summary(path: &Path, summary: &Summary) -> Result<(), OutputError> {
    output::write_with(path, |w| w.write_all(summary_json(summary)?.as_bytes()))
}

#[cfg(test)]
mod tests {

    #[test]
    fn a_unit_is_shown_scaled_to_its_decimals() {
        assert_eq!(Shown::for_unit("N").format_significant(223_845.0, 4), "223.8");
        assert_eq!(Shown::for_unit("m").format_significant(0.202_149, 4), "0.2021");
        assert_eq!(Shown::for_unit("N·m").format_significant(7.164_2e6, 4), "7164");
        assert_eq!(Shown::for_unit("").format_significant(0.081_408, 4), "0.08141");
        assert_eq!(Shown::for_unit("N").format_significant(0.0, 4), "0");
        assert_eq!(Shown::for_unit("N").format(212_345.6), "212.35");
        assert_eq!(Shown::for_unit("m").format(0.123_456), "0.1235");
        assert_eq!(Shown::for_unit("N·m").format(1.5e6), "1500.0");
        assert_eq!(Shown::for_unit("N·m").unit, "kN·m");
        assert_eq!(Shown::for_unit("N/m").unit, "kN/m");
        assert_eq!(Shown::for_unit("").format(1.234_56), "1.2346");
        assert_eq!(Shown::for_unit("").unit, "–");
        assert_eq!(Shown::for_unit("").label("dynamic factor"), "dynamic factor");
        assert_eq!(Shown::for_unit("N").label("tension"), "tension [kN]");
        // The value shown is the quotient by 1000, correctly rounded: where
        // a product by the inexact 1e-3 is one unit in the last place off.
        let kn = Shown::for_unit("N");
        assert_eq!(kn.scale.recip(), 1000.0);
        let mut x: u64 = 0x2545_F491_4F6C_DD1D;
        let mut differ = 0;
        for _ in 0..10_000 {
            x ^= x << 13;
            x ^= x >> 7;
            x ^= x << 17;
            let v = (x >> 11) as f64 / (1u64 << 53) as f64 * 1e7;
            assert_eq!(kn.value(v), v / 1e3);
            differ += usize::from(v * 1e-3 != v / 1e3);
        }
        assert!(differ > 0, "a product by 1e-3 would not tell the two apart");
        assert_eq!(Shown::for_unit("m").value(0.1 + 0.2), 0.1 + 0.2);
    }

    use super::*;

    /// The header of the CSV as it was written before the column table,
    /// with `deck_z_m` appended since: the table must reproduce it byte for
    /// byte (new columns go at the end, so earlier columns keep their place).
    const HEADER_BEFORE: &str = "t_s,hoist_tension_N,luffing_tension_N,load_x_m,load_y_m,load_z_m,sa_stroke_m,\
boom_angle_deg,hook_load_N,load_vz_m_s,sa_force_N,deck_support_N,height_above_deck_m,drum_speed_rad_s,\
motor_torque_N_m,load_state,slew_Fx_N,slew_Fy_N,slew_Fz_N,slew_Mx_N_m,slew_My_N_m,slew_Mz_N_m,\
pin_Fx_N,pin_Fy_N,pin_Fz_N,pin_Mx_N_m,pin_My_N_m,pin_Mz_N_m,deck_z_m";

    #[test]
    fn one_value_per_column_in_header_order() {
        assert_eq!(csv_header(), HEADER_BEFORE);
        let s = Sample {
            load_state: 1,
            deck_support: f64::NAN,
            foot_pin: [0.0, 0.0, 0.0, 0.0, 0.0, 7.5],
            ..Default::default()
        };
        assert_eq!(s.first_non_finite(), Some("deck_support_N"));
        let mut out = Vec::new();
        csv_to(&mut out, &[Sample { load_state: 1, foot_pin: [0.0, 0.0, 0.0, 0.0, 0.0, 7.5], ..Default::default() }])
            .unwrap();
        let text = String::from_utf8(out).unwrap();
        let row = text.lines().nth(1).unwrap();
        let cells: Vec<&str> = row.split(',').collect();
        assert_eq!(cells.len(), COLUMN_COUNT);
        assert_eq!(cells[15], "1");
        assert_eq!(cells[27], "7.5");
        // Each column reads its own field.
        let probe = Sample {
            t: 1.0,
            hoist_tension: 2.0,
            luffing_tension: 3.0,
            load: [4.0, 5.0, 6.0],
            sa_stroke: 7.0,
            boom_angle_deg: 8.0,
            hook_load: 9.0,
            load_vz: 10.0,
            sa_force: 11.0,
            deck_support: 12.0,
            height_above_deck: 13.0,
            drum_speed: 14.0,
            motor_torque: 15.0,
            load_state: 2,
            slew_bearing: [17.0, 18.0, 19.0, 20.0, 21.0, 22.0],
            foot_pin: [23.0, 24.0, 25.0, 26.0, 27.0, 28.0],
            deck_z: 29.0,
        };
        let v = probe.values();
        for (i, x) in v.iter().enumerate() {
            let expected = if i == 15 { 2.0 } else { (i + 1) as f64 };
            assert_eq!(*x, expected, "column {} ({})", i, COLUMNS[i].name);
        }
    }

    /// The fast formatter writes what `{}` writes: the same text for
    /// special values, integers, powers of ten at both ends of the range,
    /// subnormals and a million pseudo-random values below 1e8 in
    /// magnitude (every quantity a crane produces); for any bit pattern,
    /// the same number of digits, reading back to the same `f64`. (Where two
    /// 17-digit decimals are equally near, seen only above 7e8 in
    /// magnitude, zmij rounds the tie to even and `std` up.)
    #[test]
    fn decimals_are_those_of_display() {
        let mut buffer = zmij::Buffer::new();
        let mut text = |v: f64| {
            let mut out = Vec::new();
            push_decimal(&mut out, v, &mut buffer);
            String::from_utf8(out).unwrap()
        };
        let mut same = |v: f64| assert_eq!(text(v), format!("{v}"), "bits {:#x}", v.to_bits());
        for v in [0.0, -0.0, 1.0, -1.0, 0.1, 0.5, 2.0, 10.0, 1e15, 1e16, 1e17, 1e22, 1e23, 1e-5, 1e-6, 1e-7] {
            same(v);
        }
        for v in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY, f64::MAX, f64::MIN, f64::MIN_POSITIVE, 5e-324] {
            same(v);
        }
        for e in -320..=308 {
            same(10f64.powi(e));
            same(-1.2345678901234567 * 10f64.powi(e));
        }
        // xorshift64*: values of the size a crane produces (1e-12 … 1e8),
        // and bit patterns over the whole range.
        let mut x: u64 = 0x9E37_79B9_7F4A_7C15;
        let mut next = || {
            x ^= x >> 12;
            x ^= x << 25;
            x ^= x >> 27;
            x.wrapping_mul(0x2545_F491_4F6C_DD1D)
        };
        let mut unit = || (next() >> 11) as f64 / (1u64 << 53) as f64;
        for _ in 0..1_000_000 {
            let (u, w) = (unit(), unit());
            same((u - 0.5) * 2.0 * 10f64.powf(-12.0 + 20.0 * w));
        }
        let digits = |s: &str| s.trim_start_matches('-').replace('.', "").trim_matches('0').len();
        for _ in 0..500_000 {
            let v = f64::from_bits(next());
            let (fast, std) = (text(v), format!("{v}"));
            if v.is_finite() {
                assert_eq!(fast.parse::<f64>().unwrap(), v, "{fast} does not read back");
                assert_eq!(digits(&fast), digits(&std), "{fast} vs {std}");
            } else {
                assert_eq!(fast, std);
            }
        }
    }
}
