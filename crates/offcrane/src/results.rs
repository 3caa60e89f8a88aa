//! Results of a run: the time series, its peaks, the summary, and their
//! writers (CSV and JSON).

use std::io::Write;
use std::path::Path;

use serde::Serialize;

use crate::model::{Landing, TwoBlockTrip};
use crate::output::{self, OutputError};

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
}

/// CSV header of [`Sample`], in column order.
pub const CSV_HEADER: &str = "t_s,hoist_tension_N,luffing_tension_N,load_x_m,load_y_m,load_z_m,sa_stroke_m,\
boom_angle_deg,hook_load_N,load_vz_m_s,sa_force_N,deck_support_N,height_above_deck_m,drum_speed_rad_s,\
motor_torque_N_m,load_state,slew_Fx_N,slew_Fy_N,slew_Fz_N,slew_Mx_N_m,slew_My_N_m,slew_Mz_N_m,\
pin_Fx_N,pin_Fy_N,pin_Fz_N,pin_Mx_N_m,pin_My_N_m,pin_Mz_N_m";

/// Number of columns of the time series.
pub const COLUMNS: usize = 28;

impl Sample {
    /// The row's values in the column order of [`CSV_HEADER`] (the load
    /// state as 0.0, 1.0 or 2.0).
    pub fn values(&self) -> [f64; COLUMNS] {
        let [sx, sy, sz, smx, smy, smz] = self.slew_bearing;
        let [px, py, pz, pmx, pmy, pmz] = self.foot_pin;
        [
            self.t,
            self.hoist_tension,
            self.luffing_tension,
            self.load[0],
            self.load[1],
            self.load[2],
            self.sa_stroke,
            self.boom_angle_deg,
            self.hook_load,
            self.load_vz,
            self.sa_force,
            self.deck_support,
            self.height_above_deck,
            self.drum_speed,
            self.motor_torque,
            f64::from(self.load_state),
            sx,
            sy,
            sz,
            smx,
            smy,
            smz,
            px,
            py,
            pz,
            pmx,
            pmy,
            pmz,
        ]
    }

    /// Name of the first column whose value is NaN or infinite, if any.
    pub fn first_non_finite(&self) -> Option<&'static str> {
        let index = self.values().iter().position(|v| !v.is_finite())?;
        CSV_HEADER.split(',').nth(index)
    }

    /// Writes the row: shortest round-trip decimal of each value (the load
    /// state prints as 0, 1 or 2).
    fn csv_row(&self, out: &mut impl Write) -> std::io::Result<()> {
        for (i, v) in self.values().iter().enumerate() {
            if i > 0 {
                out.write_all(b",")?;
            }
            write!(out, "{v}")?;
        }
        writeln!(out)
    }
}

/// The largest value of a sampled quantity and when it occurred, refined
/// between samples by the parabola through the largest sample and its two
/// neighbours (equally spaced), when that parabola is concave and its
/// vertex lies within half a sample interval.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Peak {
    /// The value.
    pub value: f64,
    /// Its time, s.
    pub t: f64,
}

/// Finds the refined maximum of `value(sample)` over `samples`.
pub fn peak(samples: &[Sample], value: impl Fn(&Sample) -> f64) -> Peak {
    if samples.is_empty() {
        return Peak { value: f64::NAN, t: f64::NAN };
    }
    let mut best = Peak { value: f64::NEG_INFINITY, t: f64::NAN };
    let mut at = 0;
    for (i, s) in samples.iter().enumerate() {
        let v = value(s);
        if v > best.value {
            best = Peak { value: v, t: s.t };
            at = i;
        }
    }
    if at == 0 || at + 1 >= samples.len() {
        return best;
    }
    let (a, b, c) = (value(&samples[at - 1]), best.value, value(&samples[at + 1]));
    let (ta, tc) = (samples[at - 1].t, samples[at + 1].t);
    let dt = 0.5 * (tc - ta);
    // Equal spacing only (the last sample may sit at the end time).
    if ((best.t - ta) - dt).abs() > 1e-9 * dt {
        return best;
    }
    let curvature = a - 2.0 * b + c;
    if curvature >= 0.0 {
        return best;
    }
    let offset = 0.5 * (a - c) / curvature;
    if offset.abs() > 0.5 {
        return best;
    }
    Peak { value: b - 0.125 * (a - c) * (a - c) / curvature, t: best.t + offset * dt }
}

/// Extremes of one time series.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Extremes {
    /// Largest value.
    pub max: f64,
    /// Its time, s.
    pub max_t_s: f64,
    /// Smallest value.
    pub min: f64,
    /// Its time, s.
    pub min_t_s: f64,
}

impl Extremes {
    /// Extremes of `value` over `samples` (refined as [`peak`]).
    pub fn of(samples: &[Sample], value: impl Fn(&Sample) -> f64) -> Self {
        let hi = peak(samples, &value);
        let lo = peak(samples, |s| -value(s));
        Extremes { max: hi.value, max_t_s: hi.t, min: -lo.value, min_t_s: lo.t }
    }
}

/// Peaks of the loads at a connection: each component's extremes and the
/// resultants designers size for.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[allow(non_snake_case)]
pub struct ConnectionPeaks {
    /// Force along x of {2}, N.
    pub Fx_N: Extremes,
    /// Force along y of {2}, N.
    pub Fy_N: Extremes,
    /// Force along z of {2}, N.
    pub Fz_N: Extremes,
    /// Moment about x of {2}, N·m.
    pub Mx_N_m: Extremes,
    /// Moment about y of {2}, N·m.
    pub My_N_m: Extremes,
    /// Moment about z of {2}, N·m.
    pub Mz_N_m: Extremes,
    /// Largest √(Fx² + Fy²): radial force of a bearing, N.
    pub radial_force_max_N: f64,
    /// Largest |F|, N.
    pub force_max_N: f64,
    /// Largest √(Mx² + My²): overturning moment of a bearing, N·m.
    pub tilting_moment_max_N_m: f64,
}

impl ConnectionPeaks {
    /// From the six components picked by `of`.
    pub fn of(samples: &[Sample], of: impl Fn(&Sample) -> [f64; 6]) -> Self {
        let c = |i: usize| Extremes::of(samples, |s| of(s)[i]);
        let max = |f: &dyn Fn(&[f64; 6]) -> f64| peak(samples, |s| f(&of(s))).value;
        ConnectionPeaks {
            Fx_N: c(0),
            Fy_N: c(1),
            Fz_N: c(2),
            Mx_N_m: c(3),
            My_N_m: c(4),
            Mz_N_m: c(5),
            radial_force_max_N: max(&|r| r[0].hypot(r[1])),
            force_max_N: max(&|r| (r[0] * r[0] + r[1] * r[1] + r[2] * r[2]).sqrt()),
            tilting_moment_max_N_m: max(&|r| r[3].hypot(r[4])),
        }
    }
}

/// The summary of a run, as written to `summary.json`.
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

/// Writes the time series as CSV with [`CSV_HEADER`] to `out`.
pub fn csv_to(out: &mut dyn Write, samples: &[Sample]) -> std::io::Result<()> {
    let mut out = std::io::BufWriter::new(out);
    writeln!(out, "{CSV_HEADER}")?;
    for s in samples {
        s.csv_row(&mut out)?;
    }
    out.flush()
}

/// The summary as pretty JSON, with a final newline.
pub fn summary_json(summary: &Summary) -> std::io::Result<String> {
    let text = serde_json::to_string_pretty(summary).map_err(std::io::Error::other)?;
    Ok(text + "\n")
}

/// Writes the time series as CSV with [`CSV_HEADER`] to `path`, whole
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
    use super::*;

    #[test]
    fn one_value_per_column_in_header_order() {
        assert_eq!(CSV_HEADER.split(',').count(), COLUMNS);
        let s = Sample {
            load_state: 1,
            deck_support: f64::NAN,
            foot_pin: [0.0, 0.0, 0.0, 0.0, 0.0, 7.5],
            ..Default::default()
        };
        assert_eq!(s.first_non_finite(), Some("deck_support_N"));
        let mut row = Vec::new();
        Sample { load_state: 1, foot_pin: [0.0, 0.0, 0.0, 0.0, 0.0, 7.5], ..Default::default() }
            .csv_row(&mut row)
            .unwrap();
        let row = String::from_utf8(row).unwrap();
        let cells: Vec<&str> = row.trim_end().split(',').collect();
        assert_eq!(cells.len(), COLUMNS);
        assert_eq!(cells[15], "1");
        assert_eq!(cells[27], "7.5");
    }

    #[test]
    fn parabolic_refinement_finds_a_cosine_peak_between_samples() {
        let dt = 0.01;
        let samples: Vec<Sample> = (0..200)
            .map(|i| {
                let t = i as f64 * dt;
                Sample { t, hoist_tension: 5.0 * (3.0 * (t - 0.7237)).cos(), ..Default::default() }
            })
            .collect();
        let p = peak(&samples, |s| s.hoist_tension);
        // Error of the parabola ~ A (ωΔ)⁴/... : far below the raw sampling error A(ωΔ)²/8.
        assert!((p.value - 5.0).abs() < 5.0 * 1e-6, "{}", p.value);
        assert!((p.t - 0.7237).abs() < 1e-4, "{}", p.t);
    }

    #[test]
    fn a_peak_at_the_edge_is_not_extrapolated() {
        let samples: Vec<Sample> =
            (0..10).map(|i| Sample { t: i as f64, hoist_tension: i as f64, ..Default::default() }).collect();
        assert_eq!(peak(&samples, |s| s.hoist_tension), Peak { value: 9.0, t: 9.0 });
    }
}
