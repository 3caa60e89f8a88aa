//! Diagnostics: the bound of every numeric key, the rules of `[run]`, the
//! context that turns a broken rule into a [`ScenarioError`] naming its key
//! path, the numbers as messages show them, and the warnings about a valid
//! crane.
//!
//! Every numeric key has a range, in the unit of its file; all of them are
//! here. Each range holds every real offshore crane and sea state with a wide
//! margin. Outside it a value is not physical, and it makes the arithmetic
//! overflow (NaN or inf in the results), the equations so stiff that the run
//! crawls, or the output grow without limit. docs/scenario.md shows each
//! range in the rule column of its key (a test below checks that it does).

use std::f64::consts::PI;
use std::path::Path;

use nalgebra::Vector3;

use super::read::Index;
use super::ScenarioError;
use crate::description::{BoomError, CraneDescription, IntegratorChoice, RunSettings};
use crate::message;

/// The admissible range of one kind of value, in the unit of the file.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct Bound {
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
    pub(super) const fn new(lo: f64, hi: f64, unit: &'static str, words: &'static str) -> Bound {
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

    pub(super) fn contains(&self, v: f64) -> bool {
        let above = if self.lo_open { v > self.lo } else { v >= self.lo };
        let below = if self.hi_open { v < self.hi } else { v <= self.hi };
        above && below
    }

    /// The range as the rule column of docs/scenario.md writes it, e.g.
    /// `1e-3 … 1e10` or `1e-12 … 0.1 (0.1 excluded)`.
    #[cfg(test)]
    pub(super) fn doc(&self) -> String {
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
    pub(super) fn rule(&self) -> String {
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
pub(super) const MASS: Bound = Bound::new(1e-3, 1e10, "kg", "a gram to 10⁷ t");
/// Mass of the load (hook block and rope included). Below 0.1 kg the
/// rope–load oscillation, ω² = falls·EA/(L·m), is so fast that the run
/// crawls (a gram on LC-1 does not finish in a minute).
pub(super) const LOAD_MASS: Bound = Bound::new(0.1, 1e10, "kg", "0.1 kg to 10⁷ t");
/// Mass of the shock absorber sheave with the cylinder's moving parts:
/// lighter than a kilogram, the sheave between the stiff rope and the stiff
/// characteristic makes the equations absurdly stiff (8e-4 kg crawls).
pub(super) const SHEAVE_MASS: Bound = Bound::new(1.0, 1e10, "kg", "a kilogram to 10⁷ t");
/// Central moments of inertia of the king frame: a gram at 3 cm to 10⁷ t at
/// a radius of gyration of 10 m.
pub(super) const INERTIA: Bound = Bound::new(1e-6, 1e12, "kg·m²", "");
/// Drum inertia of the hoist winch (drive train reduced to the drum; the
/// reference has 2 500 kg·m²); below 1 kg·m² the drum on the stiff rope
/// makes the run crawl (1e-3 kg·m² on LC-3 does not finish in a minute).
pub(super) const DRUM_INERTIA: Bound = Bound::new(1.0, 1e12, "kg·m²", "");
/// Positive lengths: heights, the boom length, radii, radii of gyration,
/// the hook's distance below the tip.
pub(super) const LENGTH: Bound = Bound::new(1e-3, 1e4, "m", "a millimetre to 10 km");
/// Added mass coefficients of the load in water (a flat plate's exceed
/// 10 only for bodies thinner than a hundredth of their width).
pub(super) const ADDED_MASS_COEFFICIENT: Bound = Bound::new(0.0, 100.0, "", "");
/// Drag and slamming coefficients of the load in water.
pub(super) const FORCE_COEFFICIENT: Bound = Bound::new(0.0, 50.0, "", "");
/// Density of the water: fresh water's 1000 kg/m³ to brine's.
pub(super) const WATER_DENSITY: Bound = Bound::new(900.0, 1300.0, "kg/m³", "");
/// Mass of a hoist rope's fall per metre (a steel wire rope 10 cm thick
/// has about 40 kg/m).
pub(super) const ROPE_MASS_PER_LENGTH: Bound = Bound::new(0.0, 1e3, "kg/m", "");
/// Nodes of the lumped hoist rope.
pub(super) const ROPE_NODES: (i64, i64) = (0, 100);
/// Delay of a heave compensator's motion measurement.
pub(super) const SENSOR_DELAY: Bound = Bound::new(0.0, 5.0, "s", "");
/// A heave compensator's hook speed limit (0 excluded: it would not move).
pub(super) const COMPENSATION_SPEED: Bound = Bound::new(0.0, 20.0, "m/s", "").open_below();
/// A heave compensator's hook acceleration limit.
pub(super) const COMPENSATION_ACCELERATION: Bound = Bound::new(0.0, 100.0, "m/s²", "").open_below();
/// A heave compensator's power limit (a large offshore AHC winch has a few MW).
pub(super) const COMPENSATION_POWER: Bound = Bound::new(0.0, 1e8, "W", "").open_below();
/// Bandwidth of a heave compensator's payout feedback.
pub(super) const COMPENSATION_BANDWIDTH: Bound = Bound::new(0.0, 20.0, "Hz", "").open_below();
/// Hoist rope slack at t = 0 (0 is a rope just taut).
pub(super) const SLACK: Bound = Bound::new(0.0, 1e4, "m", "");
/// Each coordinate of a point or displacement.
pub(super) const COORDINATE: Bound = Bound::symmetric(1e4, "m", "10 km either way");
/// Section stiffnesses EI and GJ of the members (the reference crane's lie
/// between 4e9 and 9e10 N·m²).
pub(super) const SECTION_STIFFNESS: Bound = Bound::new(1e3, 1e15, "N·m²", "");
/// Axial stiffness EA of one rope fall: a steel wire rope a metre thick
/// has EA ≈ 5e10 N.
pub(super) const ROPE_EA: Bound = Bound::new(1e3, 1e11, "N", "");
/// Damping times τ (b = τ·c) of the structure and the ropes; the reference
/// values are a few ms, and beyond 10 s every mode is overdamped many times.
pub(super) const DAMPING_TIME: Bound = Bound::new(0.0, 10.0, "s", "");
/// Hook-to-tip distance at which the anti-two-block limit trips.
pub(super) const TWO_BLOCK_DISTANCE: Bound = Bound::new(0.1, 100.0, "m", "");
/// Gravitational acceleration.
pub(super) const GRAVITY: Bound = Bound::new(0.01, 100.0, "m/s²", "");
/// Rope falls (a whole number).
pub(super) const FALLS: (u32, u32) = (1, 100);
/// Luffing angle at which the luffing rope's unstretched length is set.
pub(super) const REFERENCE_ANGLE: Bound = Bound::new(0.0, 90.0, "°", "").open_below().open_above();
/// Shock absorber forces S₁ and S₂ (up to the weight of 10⁵ t).
pub(super) const SA_FORCE: Bound = Bound::new(1.0, 1e9, "N", "");
/// Shock absorber strokes Δ₁, Δ₂ and Δmax.
pub(super) const STROKE: Bound = Bound::new(1e-3, 10.0, "m", "");
/// Safety stroke Δsafe.
pub(super) const SAFE_STROKE: Bound = Bound::new(0.0, 10.0, "m", "");
/// Rounding parameter a of (3.27)–(3.29). Near 1 the factor
/// e^{βaΔ} = e^{(2−a)/(a−1)} of (3.29) explodes: it overflows below
/// a ≈ 1.0014, and a = 1.001 already stops the run.
pub(super) const ROUNDING: Bound = Bound::new(1.01, 10.0, "", "");
/// Viscous damping of the shock absorber: 80 times the critical damping of
/// the reference sheave on its stiff slope; more locks the sheave and makes
/// the run crawl (1e9 N·s/m does).
pub(super) const SA_DAMPING: Bound = Bound::new(0.0, 1e7, "N·s/m", "");
/// Stiffness of the bottoming stop (the reference has 1e9 N/m).
pub(super) const STOP_STIFFNESS: Bound = Bound::new(1e3, 1e12, "N/m", "");
/// Stall torque of the hoist motor at the drum.
pub(super) const WINCH_TORQUE: Bound = Bound::new(1.0, 1e8, "N·m", "");
/// Rated and no-load speed of the hoist motor at the drum.
pub(super) const WINCH_SPEED: Bound = Bound::new(1e-3, 1e3, "rad/s", "");
/// Cruise hook speed and luffing rope speed (offshore cranes: up to a few m/s).
pub(super) const ROPE_SPEED: Bound = Bound::symmetric(20.0, "m/s", "");
/// Cruise slew rate (LC-3 slews at 2 °/s); 90 °/s is 15 turns a minute.
pub(super) const SLEW_RATE: Bound = Bound::symmetric(90.0, "°/s", "");
/// Ramp, start and stop times of the drives.
pub(super) const DRIVE_TIME: Bound = Bound::new(0.0, 1e5, "s", "");
/// Drift velocity of the base or the vessel, each component.
pub(super) const DRIFT_VELOCITY: Bound = Bound::symmetric(50.0, "m/s", "");
/// Amplitude of a translation term (the highest waves are about 30 m).
pub(super) const AMPLITUDE: Bound = Bound::symmetric(100.0, "m", "");
/// Amplitude of a rotation term.
pub(super) const ANGULAR_AMPLITUDE: Bound = Bound::symmetric(45.0, "°", "");
/// Period of a series term.
pub(super) const PERIOD: Bound = Bound::new(0.1, 1e4, "s", "");
/// Circular frequency of a series term: the periods of [`PERIOD`].
pub(super) const OMEGA: Bound = Bound::new(2.0 * PI / 1e4, 2.0 * PI / 0.1, "rad/s", "periods of 0.1 s to 1e4 s");
/// Phase of a series term.
pub(super) const PHASE: Bound = Bound::symmetric(1e3, "rad", "");
/// End time of a run: a millisecond to 27.8 h (a 3-hour sea state is 1.08e4 s).
pub(super) const T_END: Bound = Bound::new(1e-3, 1e5, "s", "");
/// Relative tolerance of the adaptive integrators: below 1e-12 (4 500
/// times the machine epsilon) the error estimates are rounding noise.
pub(super) const RTOL: Bound = Bound::new(1e-12, 0.1, "", "").open_above();
/// Absolute tolerance: below 1e-14 it is under the rounding error of the
/// states (2.2e-16 times tens of metres) and the step size collapses.
pub(super) const ATOL: Bound = Bound::new(1e-14, 1.0, "", "");
/// Fixed step of rk4 (also at most `t_end_s`).
pub(super) const RK4_STEP: Bound = Bound::new(1e-7, 1.0, "s", "");
/// Most fixed RK4 steps of a run: 10⁸ steps of four evaluations take about
/// ten minutes on the rigid crane, hours on a flexible one.
pub const MAX_RK4_STEPS: f64 = 1e8;
/// Interval between rows of the time series (also at most `t_end_s`, and
/// within [`MAX_TIME_SERIES_ROWS`]).
pub(super) const OUTPUT_INTERVAL: Bound = Bound::new(1e-6, 1e5, "s", "");

/// Number of points of the SWL table of `[capacity]`: a line needs two;
/// a chart has tens.
pub(super) const SWL_POINTS: (usize, usize) = (2, 1000);
/// Minimum breaking load of one line of the hoist rope: a steel wire rope
/// a metre thick breaks at about 6e8 N; 100 N is a cord.
pub(super) const ROPE_BREAKING_LOAD: Bound = Bound::new(1e2, 1e9, "N", "");
/// Safety factor of the hoist rope against its breaking load: above 1 (at
/// 1 the rope is allowed to break); crane standards ask for about 3 to 5.
pub(super) const SAFETY_FACTOR: Bound = Bound::new(1.0, 100.0, "", "").open_below();
/// Allowed tilting moment of the slew bearing (the reference crane's is
/// about 1e7 N·m; 1e12 N·m is 10⁵ t at 1 km).
pub(super) const TILTING_MOMENT: Bound = Bound::new(1.0, 1e12, "N·m", "");
/// Allowed force of a connection such as the boom foot pin: up to the
/// weight of 10⁶ t.
pub(super) const STRUCTURAL_FORCE: Bound = Bound::new(1.0, 1e10, "N", "");

/// Significant wave height of a sea state: beyond 30 m no sea has been
/// measured.
pub(super) const HS: Bound = Bound::new(1e-3, 30.0, "m", "");
/// Peak and zero-crossing periods of a sea state.
pub(super) const SEA_PERIOD: Bound = Bound::new(1.0, 40.0, "s", "");
/// JONSWAP peak enhancement: the range DNV-RP-C205 gives the spectrum for.
pub(super) const GAMMA: Bound = Bound::new(1.0, 7.0, "", "");
/// Wave heading.
pub(super) const HEADING: Bound = Bound::symmetric(360.0, "°", "");
/// Wave components of a sea state.
pub(super) const COMPONENTS: (i64, i64) = (1, 10_000);
/// Frequencies of a sea state's components.
pub(super) const SEA_OMEGA: Bound = Bound::new(0.01, 20.0, "rad/s", "periods of 0.31 s to 628 s");
/// The exponent s of the cos-2s spreading law: 1 is a very short-crested
/// sea, swell reaches s ≈ 75 (DNV-RP-C205 §3.5.8.7 quotes s of 1 to 100).
pub(super) const SPREADING: Bound = Bound::new(0.5, 100.0, "", "");
/// WAMIT's length scale ULEN.
pub(super) const ULEN: Bound = Bound::new(1e-3, 1e4, "m", "");
/// Steepest sea state, 2π·Hs/(g·Tp²), before a warning (DNV-RP-C205
/// §3.5.5.5: seas beyond 1/15 are breaking).
pub(super) const MAX_STEEPNESS: f64 = 1.0 / 15.0;

/// The most rows a time series may have: ⌈t_end_s / output_interval_s⌉ + 1
/// ≤ 2 000 000. A row is one [`Sample`](crate::results::Sample) (272 bytes),
/// so the series takes at most about 0.54 GB in memory and about 1 GB as
/// CSV, which a data frame still reads whole. The reference cases have
/// 5 001 to 15 001 rows; a 3-hour sea state fits with an output interval of
/// 5.5 ms.
pub const MAX_TIME_SERIES_ROWS: u64 = 2_000_000;

/// A number of a bound, short: `1e-3`, `0.01`, `62.83`, `1e10`.
pub(super) fn short(x: f64) -> String {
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
pub(super) fn shown(v: f64) -> String {
    crate::message::number(v)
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
    check_work(run)?;
    check_time_series(run.t_end, run.output_interval).map(|_| ())
}

/// The bounds of [`check_run`] but the number of rows of the time series:
/// those that bound a run's work whether or not its time series is kept
/// (a run that keeps none, `--no-timeseries`, may have any number of
/// output instants; it still needs an output interval of at least 1e-6 s).
pub fn check_work(run: &RunSettings) -> Result<(), RunBoundError> {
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
    if let Err(m) = OUTPUT_INTERVAL.check(run.output_interval) {
        return fail("run.output_interval_s", m);
    }
    if run.output_interval > run.t_end {
        return fail(
            "run.output_interval_s",
            format!("must not exceed t_end_s = {} s, got {} s", shown(run.t_end), shown(run.output_interval)),
        );
    }
    Ok(())
}

// ---------------------------------------------------------------------------
// Validation helpers
// ---------------------------------------------------------------------------

/// Where the values being checked come from, for the messages: the file,
/// its key index (none for a description checked in code), and the key
/// path prefix of the values (`""` for a file's own keys, `"crane."` for a
/// crane held inline in a case file or checked by
/// [`Scenario::validate`](crate::description::Scenario::validate)).
pub(super) struct Ctx<'a> {
    pub(super) file: &'a Path,
    pub(super) index: Option<&'a Index>,
    pub(super) prefix: &'a str,
}

pub(super) type Res<T> = Result<T, ScenarioError>;

impl Ctx<'_> {
    /// The error of the key `field` (relative to the prefix).
    pub(super) fn err(&self, field: &str, message: impl Into<String>) -> ScenarioError {
        let field = format!("{}{field}", self.prefix);
        ScenarioError {
            file: self.file.to_path_buf(),
            line: self.index.and_then(|ix| ix.line_of_path(&field)),
            field: Some(field),
            message: message.into(),
        }
    }

    /// `v` if it is finite and within `bound`.
    pub(super) fn in_range(&self, key: &str, v: f64, bound: &Bound) -> Res<f64> {
        bound.check(v).map_err(|m| self.err(key, m))
    }

    /// A point or vector, each component within `bound`.
    pub(super) fn vec3_in(&self, key: &str, v: [f64; 3], bound: &Bound) -> Res<Vector3<f64>> {
        for (i, (&c, axis)) in v.iter().zip(["x", "y", "z"]).enumerate() {
            bound.check(c).map_err(|m| self.err(key, format!("component {} ({axis}) {m}", i + 1)))?;
        }
        Ok(Vector3::new(v[0], v[1], v[2]))
    }

    /// Every element of an array within `bound`; the message names the
    /// first one outside by its place (1-based).
    pub(super) fn each_in(&self, key: &str, values: &[f64], bound: &Bound) -> Res<()> {
        for (i, &v) in values.iter().enumerate() {
            bound.check(v).map_err(|m| self.err(key, format!("element {} {m}", i + 1)))?;
        }
        Ok(())
    }

    pub(super) fn falls(&self, key: &str, n: u32) -> Res<u32> {
        let (lo, hi) = FALLS;
        if (lo..=hi).contains(&n) {
            Ok(n)
        } else {
            Err(self.err(key, format!("must be a whole number from {lo} to {hi}, got {n}")))
        }
    }

    /// A key given where it has no meaning.
    pub(super) fn not_allowed<T>(&self, key: &str, given: &Option<T>, why: &str) -> Res<()> {
        if given.is_some() {
            Err(self.err(key, format!("not allowed {why}")))
        } else {
            Ok(())
        }
    }

    pub(super) fn required<T: Copy>(&self, key: &str, given: Option<T>, why: &str) -> Res<T> {
        given.ok_or_else(|| self.err(key, format!("missing required key {why}")))
    }
}

pub(super) fn join(prefix: &str, key: &str) -> String {
    format!("{prefix}.{key}")
}

/// Doubts about a valid crane, one line each: those about its shock
/// absorber only when the case uses it (`shock_absorber`).
pub(super) fn crane_warnings(crane: &CraneDescription, shock_absorber: bool) -> Vec<String> {
    let mut out = Vec::new();
    let sa = &crane.shock_absorber;
    let admissible = sa.max_stroke - sa.safe_stroke;
    let delta2 = sa.characteristic.delta2();
    if shock_absorber && delta2 > admissible {
        out.push(format!(
            "crane \"{}\": shock_absorber.delta2_m = {delta2} m is longer than max_stroke_m − safe_stroke_m = {} m \
             − {} m = {admissible} m; the paper (§2) keeps the working stroke Δ2 below Δmax − Δsafe so that the \
             piston does not reach the bottom in normal operation",
            message::one_line(&message::cut(&crane.name, message::MAX_QUOTED, 40)),
            sa.max_stroke,
            sa.safe_stroke
        ));
    }
    if let Some(cap) = &crane.capacity {
        // A rating where the boom cannot stand is never used.
        let beyond: Vec<f64> =
            cap.swl_radius.iter().copied().filter(|&r| crane.luffing_angle_for_radius(r).is_err()).collect();
        if let (false, Err(BoomError::Radius { min, max, .. })) =
            (beyond.is_empty(), crane.luffing_angle_for_radius(f64::NAN))
        {
            let mut listed: Vec<String> = beyond.iter().take(5).map(|&r| format!("{} m", shown(r))).collect();
            if beyond.len() > 5 {
                listed.push(format!("… ({} in all)", beyond.len()));
            }
            out.push(format!(
                "crane \"{}\": capacity.swl_radius_m: the radii {} of the SWL table lie outside the crane's reach \
                 (working radii from {min:.3} to {max:.3} m, with the luffing angle strictly between 0 and 90°); \
                 their rating is never used",
                message::one_line(&message::cut(&crane.name, message::MAX_QUOTED, 40)),
                listed.join(", ")
            ));
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::description::Formulation;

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
            ("capacity", "swl_radius_m", each(&LENGTH)),
            ("capacity", "swl_radius_m", format!("{} to {} values", SWL_POINTS.0, SWL_POINTS.1)),
            ("capacity", "swl_kg", each(&LOAD_MASS)),
            ("capacity", "hoist_rope_mbl_N", ROPE_BREAKING_LOAD.doc()),
            ("capacity", "hoist_rope_safety_factor", SAFETY_FACTOR.doc()),
            ("capacity", "slew_bearing_tilting_moment_N_m", TILTING_MOMENT.doc()),
            ("capacity", "foot_pin_force_N", STRUCTURAL_FORCE.doc()),
            ("run", "t_end_s", T_END.doc()),
            ("run", "rtol", RTOL.doc()),
            ("run", "atol", ATOL.doc()),
            ("run", "step_s", RK4_STEP.doc()),
            ("run", "output_interval_s", OUTPUT_INTERVAL.doc()),
            ("boom", "angle_deg", REFERENCE_ANGLE.doc()),
            ("boom", "radius_m", LENGTH.doc()),
            ("base", "rest_position_m", vector(&COORDINATE)),
            ("base", "rest_height_m", COORDINATE.doc()),
            ("base", "velocity_m_s", vector(&DRIFT_VELOCITY)),
            ("base", "amplitude_m", AMPLITUDE.doc()),
            ("base", "amplitude_deg", ANGULAR_AMPLITUDE.doc()),
            ("base", "period_s", PERIOD.doc()),
            ("base", "omega_rad_s", OMEGA.doc()),
            ("base", "phase_rad", PHASE.doc()),
            ("sea", "hs_m", HS.doc()),
            ("sea", "tp_s", SEA_PERIOD.doc()),
            ("sea", "tz_s", SEA_PERIOD.doc()),
            ("sea", "gamma", GAMMA.doc()),
            ("sea", "heading_deg", HEADING.doc()),
            ("sea", "components", format!("whole number {} … {}", COMPONENTS.0, COMPONENTS.1)),
            ("sea", "omega_min_rad_s", SEA_OMEGA.doc()),
            ("sea", "omega_max_rad_s", SEA_OMEGA.doc()),
            ("sea", "spreading_s", SPREADING.doc()),
            ("sea", "record_start_s", DRIVE_TIME.doc()),
            ("sea", "record_point_m", vector(&COORDINATE)),
            ("vessel.raos", "ulen_m", ULEN.doc()),
            ("vessel.raos", "origin_m", vector(&COORDINATE)),
            // Under the heading of `[base]` and `[vessel]`, whose first is `[base]`.
            ("base", "deck_area_m", format!("each component {}; x_min < x_max, y_min < y_max", COORDINATE.doc())),
            ("load", "mass_kg", LOAD_MASS.doc()),
            ("load", "resting_point_m", vector(&COORDINATE)),
            ("load", "slack_m", SLACK.doc()),
            ("load", "below_tip_m", LENGTH.doc()),
            ("load", "offset_m", vector(&COORDINATE)),
            ("load.hydro", "length_m", LENGTH.doc()),
            ("load.hydro", "width_m", LENGTH.doc()),
            ("load.hydro", "height_m", LENGTH.doc()),
            ("load.hydro", "diameter_m", LENGTH.doc()),
            ("load.hydro", "displaced_volume_m3", "positive, at most the shape's volume".into()),
            ("load.hydro", "added_mass_coefficient", ADDED_MASS_COEFFICIENT.doc()),
            ("load.hydro", "horizontal_added_mass_coefficient", ADDED_MASS_COEFFICIENT.doc()),
            ("load.hydro", "drag_coefficient", FORCE_COEFFICIENT.doc()),
            ("load.hydro", "horizontal_drag_coefficient", FORCE_COEFFICIENT.doc()),
            ("load.hydro", "slamming_coefficient", FORCE_COEFFICIENT.doc()),
            ("load.hydro", "water_density_kg_m3", WATER_DENSITY.doc()),
            ("load.hydro", "water_level_m", COORDINATE.doc()),
            ("load.hydro", "water_depth_m", LENGTH.doc()),
            ("hoist_rope", "mass_per_length_kg_m", ROPE_MASS_PER_LENGTH.doc()),
            ("hoist", "rope_nodes", format!("whole number {} … {}", ROPE_NODES.0, ROPE_NODES.1)),
            ("hoist.compensation", "start_s", DRIVE_TIME.doc()),
            ("hoist.compensation", "delay_s", SENSOR_DELAY.doc()),
            ("hoist.compensation", "max_speed_m_s", COMPENSATION_SPEED.doc()),
            ("hoist.compensation", "max_acceleration_m_s2", COMPENSATION_ACCELERATION.doc()),
            ("hoist.compensation", "max_power_W", COMPENSATION_POWER.doc()),
            ("hoist.compensation", "bandwidth_Hz", COMPENSATION_BANDWIDTH.doc()),
            ("hoist.compensation", "crest_height_m", COORDINATE.doc()),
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
}
