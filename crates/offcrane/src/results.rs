//! Results of a run: the time series, its peaks, the summary, and their
//! writers (CSV and JSON).

use std::io::Write;
use std::path::Path;

use serde::Serialize;

use crate::model::{Landing, TwoBlockTrip};
use crate::output::{self, OutputError};

mod decimal;
pub mod keys;
pub mod peaks;
pub use keys::{summary_key, Quantity, SUMMARY_KEYS};
pub use peaks::{ConnectionPeaks, Extremes, HeaveStatistics, Peak, SummaryPeaks};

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
    /// Immersion of the load's body: the depth of its bottom below the
    /// water surface, clamped to its height, m (0 out of the water or
    /// without `[load.hydro]`).
    pub immersion: f64,
    /// The water's vertical force on the load, N: buoyancy, the water's
    /// inertia, drag and the entry force, with the reaction of its added
    /// mass, −A₃₃·p̈_z (0 out of the water).
    pub water_force: f64,
    /// Height (z in {0}) of the boom tip sheave, m.
    pub tip_z: f64,
    /// The hook's travel that the hoist drive commands, up positive, m:
    /// the kinematic hoist's speed profile, or the force-driven drum's rope
    /// reeled in over the falls (the heave compensator's payout apart).
    pub hoist_travel: f64,
    /// The active heave compensator's payout at the hook, m (positive
    /// lowers the hook; 0 without one).
    pub compensation_payout: f64,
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
pub const COLUMN_COUNT: usize = 34;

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
    Column {
        name: "immersion_m",
        unit: "m",
        description: "depth of the load's bottom below the water surface, up to its height (0: out of the water)",
        value: |s| s.immersion,
    },
    Column {
        name: "water_force_N",
        unit: "N",
        description: "the water's vertical force on the load: buoyancy, inertia, drag and entry, its added mass's \
                      reaction included",
        value: |s| s.water_force,
    },
    Column { name: "tip_z_m", unit: "m", description: "height of the boom tip sheave", value: |s| s.tip_z },
    Column {
        name: "hoist_travel_m",
        unit: "m",
        description: "the hook's travel commanded by the hoist drive, up positive (the compensator's payout apart)",
        value: |s| s.hoist_travel,
    },
    Column {
        name: "compensation_payout_m",
        unit: "m",
        description: "the active heave compensator's payout at the hook, positive lowers it",
        value: |s| s.compensation_payout,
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
/// are [`zmij`]'s (Schubfach, the shortest round-trip digits, as `{}`
/// yields them), laid out in a fixed cell (`results/decimal.rs`), several
/// times faster than `{}` through `std::fmt`. Where two shortest decimals are equally near the
/// value (a 17-digit tie: among random values seen only above 7e8 in
/// magnitude, and at some exact binary fractions such as 2^-25), zmij
/// rounds to even where `std` rounds up: both read back to the same `f64`.
pub fn push_decimal(out: &mut Vec<u8>, v: f64) {
    let mut cell = [0u8; decimal::CELL];
    let len = decimal::write(&mut cell, v);
    out.extend_from_slice(&cell[..len]);
}

/// The values of a row in the order of [`COLUMNS`], read from the fields
/// directly (no call through the table's function pointers): the test
/// `the_row_reads_the_columns_of_the_table` holds it to [`COLUMNS`].
#[inline]
fn row_values(s: &Sample) -> [f64; COLUMN_COUNT] {
    let [x, y, z] = s.load;
    let [sfx, sfy, sfz, smx, smy, smz] = s.slew_bearing;
    let [pfx, pfy, pfz, pmx, pmy, pmz] = s.foot_pin;
    [
        s.t,
        s.hoist_tension,
        s.luffing_tension,
        x,
        y,
        z,
        s.sa_stroke,
        s.boom_angle_deg,
        s.hook_load,
        s.load_vz,
        s.sa_force,
        s.deck_support,
        s.height_above_deck,
        s.drum_speed,
        s.motor_torque,
        f64::from(s.load_state),
        sfx,
        sfy,
        sfz,
        smx,
        smy,
        smz,
        pfx,
        pfy,
        pfz,
        pmx,
        pmy,
        pmz,
        s.deck_z,
        s.immersion,
        s.water_force,
        s.tip_z,
        s.hoist_travel,
        s.compensation_payout,
    ]
}

/// Bytes of the line buffer: room for a cell of [`decimal::CELL`] bytes
/// and its separator at every column, whatever the values.
const LINE_CAPACITY: usize = COLUMN_COUNT * (decimal::CELL + 1);

/// Writes the time series as CSV: the header of [`COLUMNS`] at creation,
/// then one row per [`CsvWriter::row`], each value as [`push_decimal`]
/// writes it, buffered. A row is laid out in a line buffer allocated once
/// (each value written in place), then copied to the output's buffer.
pub struct CsvWriter<W: Write> {
    out: std::io::BufWriter<W>,
    line: Box<[u8; LINE_CAPACITY]>,
}

impl<W: Write> CsvWriter<W> {
    /// Starts a CSV on `out` with the header line.
    pub fn new(out: W) -> std::io::Result<Self> {
        let mut out = std::io::BufWriter::with_capacity(1 << 16, out);
        out.write_all(csv_header().as_bytes())?;
        out.write_all(b"\n")?;
        Ok(CsvWriter { out, line: Box::new([0; LINE_CAPACITY]) })
    }

    /// Writes one row.
    pub fn row(&mut self, s: &Sample) -> std::io::Result<()> {
        let line = &mut self.line[..];
        let mut at = 0;
        for v in row_values(s) {
            // There is a cell's room for every column ([`LINE_CAPACITY`]),
            // and a value and its separator fill less than a cell.
            let Some(cell) = line.get_mut(at..).and_then(|rest| rest.first_chunk_mut::<{ decimal::CELL }>()) else {
                break;
            };
            let len = decimal::write(cell, v);
            if let Some(separator) = cell.get_mut(len) {
                *separator = b',';
            }
            at += len + 1;
        }
        // The last separator ends the line.
        let Some(text) = line.get_mut(..at) else {
            return Ok(());
        };
        if let Some(last) = text.last_mut() {
            *last = b'\n';
        }
        self.out.write_all(text)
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
    /// First time the load's bottom entered the water, s (a load with a
    /// body in water, `[load.hydro]`; absent otherwise, or if it did not).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub water_entry_t_s: Option<f64>,
    /// First time the load was fully submerged, s (absent if it was not).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub submerged_t_s: Option<f64>,
    /// The load's landing on the seabed (`load.hydro.water_depth_m`),
    /// which ended the run: its time, s, and downward speed, m/s (absent:
    /// no seabed, or the load did not reach it).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub seabed_landing: Option<Landing>,
    /// Standard deviation of the boom tip's heave while the active heave
    /// compensator (of the boom tip) works and the load is off the deck,
    /// m (absent without one).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub compensation_tip_heave_std_m: Option<f64>,
    /// Standard deviation of the hook's residual heave over the same time,
    /// its height less the hoist drive's travel, m.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub compensation_residual_heave_std_m: Option<f64>,
    /// The compensation's efficiency, 1 − residual/tip of the two standard
    /// deviations (1: the hook does not heave; 0: it heaves as the tip).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub compensation_efficiency: Option<f64>,
    /// A deck-following lift's trigger time, s (absent without
    /// deck-following, or with no crest high enough before the end).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub lift_trigger_t_s: Option<f64>,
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
    /// with `deck_z_m`, `immersion_m`, `water_force_N`, `tip_z_m`,
    /// `hoist_travel_m` and `compensation_payout_m` appended since: the
    /// table must reproduce it byte for byte (new columns go at the end, so
    /// earlier columns keep their place).
    const HEADER_BEFORE: &str = "t_s,hoist_tension_N,luffing_tension_N,load_x_m,load_y_m,load_z_m,sa_stroke_m,\
boom_angle_deg,hook_load_N,load_vz_m_s,sa_force_N,deck_support_N,height_above_deck_m,drum_speed_rad_s,\
motor_torque_N_m,load_state,slew_Fx_N,slew_Fy_N,slew_Fz_N,slew_Mx_N_m,slew_My_N_m,slew_Mz_N_m,\
pin_Fx_N,pin_Fy_N,pin_Fz_N,pin_Mx_N_m,pin_My_N_m,pin_Mz_N_m,deck_z_m,immersion_m,water_force_N,tip_z_m,hoist_travel_m,compensation_payout_m";

    /// docs/scenario.md and `MAX_TIME_SERIES_ROWS` give a row's memory.
    #[test]
    fn a_row_takes_the_bytes_the_docs_say() {
        assert_eq!(std::mem::size_of::<Sample>(), 272);
    }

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
            immersion: 30.0,
            water_force: 31.0,
            tip_z: 32.0,
            hoist_travel: 33.0,
            compensation_payout: 34.0,
        };
        let v = probe.values();
        for (i, x) in v.iter().enumerate() {
            let expected = if i == 15 { 2.0 } else { (i + 1) as f64 };
            assert_eq!(*x, expected, "column {} ({})", i, COLUMNS[i].name);
        }
    }

    fn text(v: f64) -> String {
        let mut out = Vec::new();
        push_decimal(&mut out, v);
        String::from_utf8(out).unwrap()
    }

    /// xorshift64*, for reproducible pseudo-random values.
    pub(super) fn xorshift(mut x: u64) -> impl FnMut() -> u64 {
        move || {
            x ^= x >> 12;
            x ^= x << 25;
            x ^= x >> 27;
            x.wrapping_mul(0x2545_F491_4F6C_DD1D)
        }
    }

    /// Values a formatter gets wrong first: zeros, special values, the
    /// extremes, every power of two (zmij's irregular case) and of ten,
    /// integers, subnormals, and the neighbours (one unit in the last
    /// place either side) of the powers of ten from 1e-7 to 1e18, where
    /// the layout changes (1e-5 and 1e16 for zmij's exponent).
    fn edge_values() -> Vec<f64> {
        let mut values = vec![
            0.0,
            -0.0,
            1.0,
            -1.0,
            0.1,
            0.5,
            2.0,
            10.0,
            1e15,
            1e16,
            1e17,
            1e22,
            1e23,
            1e-5,
            1e-6,
            1e-7,
            f64::NAN,
            -f64::NAN,
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::MAX,
            f64::MIN,
            f64::MIN_POSITIVE,
            -f64::MIN_POSITIVE,
            f64::EPSILON,
            5e-324,
            -5e-324,
            f64::from_bits(0x000f_ffff_ffff_ffff),
            123_456_789_012_345_680.0,
            9_007_199_254_740_993.0,
            0.3,
            2.5,
            1.5e-5,
            f64::from_bits(1e16f64.to_bits() - 1),
        ];
        for e in -1074..=1023 {
            let p = 2f64.powi(e);
            values.extend([
                p,
                -p,
                p * 3.0,
                f64::from_bits(p.to_bits().wrapping_add(1)),
                f64::from_bits(p.to_bits().wrapping_sub(1)),
            ]);
        }
        for e in -324..=308 {
            let p = format!("1e{e}").parse::<f64>().unwrap();
            values.extend([p, -p, -1.234_567_890_123_456_7 * p, 9.999_999_999_999_998 * p, 5.0 * p, 0.5 * p]);
            for k in 1..=3 {
                values.push(f64::from_bits(p.to_bits().wrapping_add(k)));
                values.push(f64::from_bits(p.to_bits().wrapping_sub(k)));
            }
        }
        for i in 0..=100_000i64 {
            values.extend([i as f64, -(i as f64), i as f64 * 0.001, i as f64 * 1e-6, i as f64 * 1e11]);
        }
        for bits in 1..=2_000u64 {
            values.push(f64::from_bits(bits));
            values.push(f64::from_bits(0x0010_0000_0000_0000 - bits));
        }
        values
    }

    /// The formatter writes what `{}` writes: the same text for the edge
    /// values and a million pseudo-random values below 1e8 in magnitude
    /// (every quantity a crane produces); for any bit pattern, the same
    /// number of digits, reading back to the same `f64`. Where two 17-digit
    /// decimals are equally near, zmij's digits round the tie to even and
    /// `std` up: there the last digit is one lower (counted, and both read
    /// back). Among random values that is seen only above 7e8 in
    /// magnitude; it also happens at exact binary fractions of 18
    /// significant digits such as 2^-25 = 2.98023223876953125e-8.
    #[test]
    fn decimals_are_those_of_display() {
        let digits = |s: &str| s.trim_start_matches('-').replace('.', "").trim_matches('0').len();
        let mut ties = 0;
        let mut check = |v: f64| {
            let (fast, std) = (text(v), format!("{v}"));
            if fast == std {
                return;
            }
            assert!(v.is_finite(), "{fast} vs {std}");
            assert_eq!(fast.parse::<f64>().unwrap(), v, "{fast} does not read back");
            assert_eq!(digits(&fast), digits(&std), "{fast} vs {std}");
            // The same text but for a last digit one lower (rounded to even).
            let (f, s) = (fast.as_bytes(), std.as_bytes());
            assert!(f.len() == s.len() && f[..f.len() - 1] == s[..s.len() - 1], "{fast} vs {std}");
            assert_eq!(f[f.len() - 1] + 1, s[s.len() - 1], "{fast} vs {std}");
            ties += 1;
        };
        for v in edge_values() {
            check(v);
        }
        let mut next = xorshift(0x2545_F491_4F6C_DD1D);
        let mut unit = || (next() >> 11) as f64 / (1u64 << 53) as f64;
        for _ in 0..1_000_000 {
            let (u, w) = (unit(), unit());
            let v = (u - 0.5) * 2.0 * 10f64.powf(-12.0 + 20.0 * w);
            assert_eq!(text(v), format!("{v}"), "bits {:#x}", v.to_bits());
        }
        let mut next = xorshift(0x1234_5678_9ABC_DEF1);
        for _ in 0..1_000_000 {
            check(f64::from_bits(next()));
        }
        // Ties are rare: 263 among the 1.5 million values here (powers of
        // two and their multiples, mostly).
        assert!(ties < 1_000, "{ties} values differ from std");
    }

    /// The row's direct field list is the table's: the same value in every
    /// column for a sample whose fields all differ.
    #[test]
    fn the_row_reads_the_columns_of_the_table() {
        let mut next = xorshift(7);
        let mut value = || (next() >> 11) as f64;
        let s = Sample {
            t: value(),
            hoist_tension: value(),
            luffing_tension: value(),
            load: [value(), value(), value()],
            sa_stroke: value(),
            boom_angle_deg: value(),
            hook_load: value(),
            load_vz: value(),
            sa_force: value(),
            deck_support: value(),
            height_above_deck: value(),
            drum_speed: value(),
            motor_torque: value(),
            load_state: 2,
            slew_bearing: [value(), value(), value(), value(), value(), value()],
            foot_pin: [value(), value(), value(), value(), value(), value()],
            deck_z: value(),
            immersion: value(),
            water_force: value(),
            tip_z: value(),
            hoist_travel: value(),
            compensation_payout: value(),
        };
        let direct = row_values(&s);
        for (i, c) in COLUMNS.iter().enumerate() {
            assert_eq!(direct[i].to_bits(), (c.value)(&s).to_bits(), "column {i} ({})", c.name);
        }
        // A row of the writer is the values of push_decimal joined by commas.
        let mut out = Vec::new();
        let mut w = CsvWriter::new(&mut out).unwrap();
        w.row(&s).unwrap();
        w.row(&Sample { t: f64::NAN, deck_z: -5e-324, foot_pin: [f64::MAX; 6], ..s }).unwrap();
        w.finish().unwrap();
        let text = String::from_utf8(out).unwrap();
        let rows: Vec<&str> = text.lines().skip(1).collect();
        let joined = |s: &Sample| s.values().iter().map(|&v| super::tests::text(v)).collect::<Vec<_>>().join(",");
        assert_eq!(rows, [joined(&s), joined(&Sample { t: f64::NAN, deck_z: -5e-324, foot_pin: [f64::MAX; 6], ..s })]);
        assert!(text.ends_with('\n'));
    }
}
