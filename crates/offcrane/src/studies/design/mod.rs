//! Design questions answered by many runs: whether a lift passes the
//! crane's capacity in a sea state ([`assess`]), the largest load that does
//! at a radius and sea state (the load chart, [`chart_point`]), and the
//! pass/fail table of one lift over wave heights and periods
//! (operability, [`assess`] over a grid).
//!
//! A lift is judged over `realisations` lift attempts, the seeds of its sea
//! state from the case's seed upwards (the same seeds at every load, radius
//! and sea state: common random numbers, so that a change of the load
//! changes the verdict and not the waves). Each peak is reduced over the
//! attempts by the chosen [`Statistic`] and compared with its limit from
//! the crane's `[capacity]`:
//!
//! | criterion | value | limit |
//! |---|---|---|
//! | `hook_load` | peak hook load, N | g × static SWL at the working radius |
//! | `hoist_line` | peak tension of one hoist rope line, N | MBL / safety factor |
//! | `slew_bearing` | peak tilting moment of the slew bearing, N·m | its allowed moment |
//! | `foot_pin` | peak force of the boom foot pin, N | its allowed force |
//! | `stroke` | peak shock absorber stroke, m | Δmax − Δsafe |
//! | `re_hit` | fraction of attempts with a landing after lift-off | the statistic's allowance |
//! | `slack_rope` | fraction with a slack hoist rope after lift-off | the statistic's allowance |
//! | `lift_off` | fraction that did not lift off (a load on the deck) | the statistic's allowance |
//! | `slack_in_water` | fraction with a slack hoist rope in the water (a load in water, [`LiftAttempt::slack_in_water`]) | the statistic's allowance |
//!
//! The hook load criterion makes the static SWL the crane's capacity for
//! the dynamic hook load, so that each standard's chart for comparison is
//! SWL / ψ (the dynamic coefficient of EN 13852-1, API 2C and DNV-ST-0378,
//! [`Standard`]). The event criteria allow no
//! attempt with the event for [`Statistic::Max`] and
//! [`Statistic::Gumbel`], and the fraction 1 − p/100 for a percentile p: a
//! lift judged by its 90th percentile may re-hit in one attempt of ten. A
//! failed run fails the lift.

mod request;
pub mod sizing;
pub mod tables;

pub use request::{FieldNames, Judging, LoadChartRequest, OperabilityRequest, SizingRequest};

use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Arc;

use rayon::prelude::*;
use serde::Serialize;

use crate::description::{BoomStart, Scenario};
use crate::simulate::CancelToken;
use crate::studies::lifts::{self, LiftAttempt};
pub use crate::studies::standards::Standard;
use crate::studies::statistics::{quantile, Gumbel};
use crate::studies::sweep::Cranes;

/// How the peaks of a lift's attempts are reduced to one value.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub enum Statistic {
    /// The largest peak over the attempts.
    Max,
    /// The p-th percentile (type 7) of the peaks, 0 < p < 100.
    Percentile(f64),
    /// The mode of the maximum-likelihood Gumbel fit to the peaks: the most
    /// probable largest peak of one lift (needs two or more attempts).
    Gumbel,
}

impl Statistic {
    /// Parses `max`, `pNN` (e.g. `p90`, `p99.5`) or `gumbel`. NN is written
    /// in decimal digits with at most one decimal point between them: `p1e1`,
    /// `p+90`, `p90.` or `pinf` are refused, not read as a number.
    pub fn parse(s: &str) -> Result<Statistic, String> {
        let decimal = |p: &str| {
            let (whole, fraction) = p.split_once('.').unwrap_or((p, "0"));
            let digits = |d: &str| !d.is_empty() && d.bytes().all(|b| b.is_ascii_digit());
            digits(whole) && digits(fraction)
        };
        match s {
            "max" => Ok(Statistic::Max),
            "gumbel" => Ok(Statistic::Gumbel),
            _ => match s.strip_prefix('p').filter(|p| decimal(p)).and_then(|p| p.parse::<f64>().ok()) {
                Some(p) if p > 0.0 && p < 100.0 => Ok(Statistic::Percentile(p)),
                _ => Err(format!("expected max, gumbel or pNN with 0 < NN < 100 (e.g. p90), got `{s}`")),
            },
        }
    }

    /// The statistic's name as [`Statistic::parse`] reads it.
    pub fn name(&self) -> String {
        match self {
            Statistic::Max => "max".into(),
            Statistic::Percentile(p) => lifts::percentile_name(*p),
            Statistic::Gumbel => "gumbel".into(),
        }
    }

    /// The statistic of `x` (`None` when empty, or a Gumbel fit that
    /// cannot be made).
    pub fn of(&self, x: &[f64]) -> Option<f64> {
        match self {
            Statistic::Max => x.iter().copied().reduce(f64::max),
            Statistic::Percentile(p) => quantile(x, p / 100.0),
            Statistic::Gumbel => Gumbel::fit_max_likelihood(x).map(|g| g.location),
        }
    }

    /// The fraction of attempts an event may happen in.
    pub fn event_allowance(&self) -> f64 {
        match self {
            Statistic::Percentile(p) => 1.0 - p / 100.0,
            _ => 0.0,
        }
    }
}

/// One criterion of a lift: its value against its limit.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Criterion {
    /// Its name (the module's table).
    pub name: &'static str,
    /// The statistic of the peak, or the fraction of attempts with the event.
    pub value: f64,
    /// The limit.
    pub limit: f64,
    /// The margin: 1 − value/limit for a peak (the fraction of the limit
    /// left); for an event, the fraction of its allowance left, or with no
    /// attempt allowed one, 1 without the event and minus the fraction of
    /// attempts with it. Negative: the criterion fails.
    pub margin: f64,
    /// Whether it passes (value ≤ limit, a peak to [`LIMIT_TOLERANCE`]).
    pub pass: bool,
}

/// A lift judged over its attempts.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Assessment {
    /// Attempts run.
    pub attempts: usize,
    /// The first failed run's seed and message, if any run failed.
    pub failure: Option<(u64, String)>,
    /// The criteria, in the module table's order (those the crane has a
    /// limit for, and `stroke` only with the shock absorber working).
    pub criteria: Vec<Criterion>,
}

impl Assessment {
    /// Whether every run ran and every criterion passes.
    pub fn pass(&self) -> bool {
        self.failure.is_none() && self.criteria.iter().all(|c| c.pass)
    }

    /// The criterion with the least margin (the one that governs).
    pub fn governing(&self) -> Option<&Criterion> {
        self.criteria.iter().min_by(|a, b| a.margin.total_cmp(&b.margin))
    }
}

/// Why a lift cannot be judged.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum DesignError {
    /// The crane file has no `[capacity]`.
    #[error("the crane \"{0}\" has no [capacity] (its SWL against radius and limits; docs/scenario.md)")]
    NoCapacity(String),
    /// The case's radius is outside the capacity's table, or the boom start
    /// is out of reach.
    #[error("{0}")]
    Radius(String),
    /// The crane of the case cannot be assembled.
    #[error("{0}")]
    Crane(String),
    /// The statistic needs more attempts.
    #[error("the {0} statistic needs at least two realisations")]
    Attempts(String),
    /// Cancelled.
    #[error("cancelled")]
    Cancelled,
}

/// Checks a list of values given for `field` (a flag or a form's field):
/// at least one, each a finite number above zero, or at or above zero
/// with `zero` (wave heights); the message names the field and the rule.
pub fn check_values(field: &str, values: &[f64], zero: bool) -> Result<(), String> {
    if values.is_empty() {
        return Err(format!("{field}: give at least one value"));
    }
    let bad = |x: &f64| !(x.is_finite() && (*x > 0.0 || (zero && *x == 0.0)));
    match values.iter().find(|x| bad(x)) {
        Some(x) if zero => Err(format!("{field}: each value must be a number ≥ 0, got {x}")),
        Some(x) => Err(format!("{field}: each value must be a positive number, got {x}")),
        None => Ok(()),
    }
}

/// Most lift attempts per lift a study takes.
pub const MAX_REALISATIONS: i64 = 100_000;

/// Checks a study's realisations (1 to [`MAX_REALISATIONS`]) and
/// statistic ([`Statistic::parse`]; the Gumbel fit needs two or more);
/// the messages name `realisations_field` and `statistic_field`.
pub fn check_judging(
    realisations_field: &str,
    realisations: i64,
    statistic_field: &str,
    statistic: &str,
) -> Result<(usize, Statistic), String> {
    if !(1..=MAX_REALISATIONS).contains(&realisations) {
        return Err(format!(
            "{realisations_field}: must be a whole number from 1 to {MAX_REALISATIONS}, got {realisations}"
        ));
    }
    let s = Statistic::parse(statistic).map_err(|e| format!("{statistic_field}: {e}"))?;
    if s == Statistic::Gumbel && realisations < 2 {
        return Err(format!("{statistic_field} gumbel: needs {realisations_field} 2 or more"));
    }
    Ok((realisations as usize, s))
}

/// The lift of `scenario` in words, for a figure's title: its case name,
/// load, radius and shock absorber state, e.g. `LC-5 (18.0 t at 22 m,
/// shock absorber working)`.
pub fn lift_label(scenario: &Scenario) -> String {
    // To the centimetre: a radius from the boom's angle carries rounding
    // (22.000000000000004 m).
    let r = start_radius(scenario)
        .map(|r| format!(" at {} m", crate::message::number((r * 100.0).round() / 100.0)))
        .unwrap_or_default();
    format!(
        "{} ({:.1} t{r}, shock absorber {})",
        scenario.case.name,
        scenario.case.load.mass / 1e3,
        if scenario.case.shock_absorber { "working" } else { "locked" }
    )
}

/// The working radius of `scenario`'s start, m.
/// The radius itself when the case gives one ([`BoomStart::Radius`]).
pub fn start_radius(scenario: &Scenario) -> Result<f64, DesignError> {
    let psi = scenario.crane.start_angle(scenario.case.boom).map_err(|e| DesignError::Radius(e.to_string()))?;
    Ok(match scenario.case.boom {
        BoomStart::Radius(r) => r,
        _ => scenario.crane.working_radius(psi),
    })
}

/// The criteria a lift is judged by, by name in the module table's order,
/// each with what it compares in words (the design tab's and the reports'
/// "governs" column explains its name by it).
pub const CRITERIA: [(&str, &str); 9] = [
    ("hook_load", "the peak hook load against g × the static SWL at the radius"),
    ("hoist_line", "the peak tension of one hoist rope line against its MBL over the safety factor"),
    ("slew_bearing", "the slew bearing's peak tilting moment against its allowed moment"),
    ("foot_pin", "the boom foot pin's peak force against its allowed force"),
    ("stroke", "the shock absorber's peak stroke against Δmax − Δsafe"),
    ("re_hit", "the fraction of attempts with a re-hit against the statistic's allowance"),
    ("slack_rope", "the fraction of attempts with a slack hoist rope after lift-off against the statistic's allowance"),
    (
        "lift_off",
        "the fraction of attempts that did not lift off (a load on the deck) against the statistic's allowance",
    ),
    (
        "slack_in_water",
        "the fraction of attempts with a slack hoist rope in the water (below 10 % of the load's weight fully \
         submerged) against the statistic's allowance",
    ),
];

/// What the criterion `name` compares ([`CRITERIA`]).
pub fn criterion_description(name: &str) -> Option<&'static str> {
    CRITERIA.iter().find(|(n, _)| *n == name).map(|(_, d)| *d)
}

/// The limits a lift of `scenario` is judged against (the module's table,
/// without the event criteria): (name, limit).
pub fn limits(scenario: &Scenario) -> Result<Vec<(&'static str, f64)>, DesignError> {
    let crane = &scenario.crane;
    let cap = crane.capacity.as_ref().ok_or_else(|| DesignError::NoCapacity(crane.name.clone()))?;
    let radius = start_radius(scenario)?;
    let swl = cap.rated_swl(radius).map_err(|e| DesignError::Radius(e.to_string()))?;
    let mut out = vec![("hook_load", swl * crane.gravity)];
    if let Some(t) = cap.allowed_line_tension() {
        out.push(("hoist_line", t));
    }
    if let Some(m) = cap.slew_bearing_tilting_moment {
        out.push(("slew_bearing", m));
    }
    if let Some(f) = cap.foot_pin_force {
        out.push(("foot_pin", f));
    }
    if scenario.case.shock_absorber {
        let sa = &crane.shock_absorber;
        out.push(("stroke", sa.max_stroke - sa.safe_stroke));
    }
    Ok(out)
}

/// `realisations` attempts of `scenario` (seeds from its sea's seed, or a
/// record's windows: more than the record holds is an error) on its crane
/// from `cranes`, in parallel on rayon's current pool, in seed order
/// ([`lifts::attempts_on`]).
pub fn attempts(
    scenario: &Scenario,
    realisations: usize,
    cranes: &Cranes,
    cancel: &CancelToken,
) -> Result<Vec<lifts::Outcome>, DesignError> {
    let crane: Arc<_> = cranes.get(scenario).map_err(DesignError::Crane)?;
    let out = lifts::attempts_on(crane, scenario, realisations, cancel, &|_| {})
        .map_err(|e| DesignError::Crane(e.to_string()))?;
    if cancel.is_cancelled() {
        return Err(DesignError::Cancelled);
    }
    Ok(out)
}

/// Judges a lift of `scenario` over `realisations` attempts by `statistic`
/// against the crane's capacity (the module's table).
pub fn assess(
    scenario: &Scenario,
    realisations: usize,
    statistic: Statistic,
    cranes: &Cranes,
    cancel: &CancelToken,
) -> Result<Assessment, DesignError> {
    if statistic == Statistic::Gumbel && realisations < 2 {
        return Err(DesignError::Attempts(statistic.name()));
    }
    let limits = limits(scenario)?;
    let outcomes = attempts(scenario, realisations, cranes, cancel)?;
    let on_deck = !matches!(scenario.case.load.start, crate::description::LoadStart::InAir { .. });
    Ok(judge(&outcomes, &limits, statistic, on_deck, scenario.case.load.hydro.is_some()))
}

/// The assessment of `outcomes` against `limits` by `statistic`.
/// `on_deck`: the load starts on the deck, so that a lift without lift-off
/// fails; `in_water`: the load has a body in water (`[load.hydro]`), so
/// that a slack rope in the water fails it too.
pub fn judge(
    outcomes: &[lifts::Outcome],
    limits: &[(&'static str, f64)],
    statistic: Statistic,
    on_deck: bool,
    in_water: bool,
) -> Assessment {
    let ok: Vec<&LiftAttempt> = outcomes.iter().filter_map(|o| o.as_ref().ok()).collect();
    let failure = outcomes.iter().find_map(|o| o.as_ref().err().cloned());
    let mut criteria = Vec::new();
    for &(name, limit) in limits {
        let peak = |a: &LiftAttempt| -> Option<f64> {
            let s = &a.summary;
            match name {
                "hook_load" => Some(s.hook_load_max_N),
                "hoist_line" => Some(s.hoist_tension_max_N),
                "slew_bearing" => Some(s.slew_bearing.tilting_moment_max_N_m),
                "foot_pin" => Some(s.foot_pin.force_max_N),
                "stroke" => s.sa_stroke_max_m,
                _ => None,
            }
        };
        let x: Vec<f64> = ok.iter().filter_map(|a| peak(a)).collect();
        let value = statistic.of(&x).unwrap_or(f64::INFINITY);
        let margin = 1.0 - value / limit;
        criteria.push(Criterion { name, value, limit, margin, pass: margin >= -LIMIT_TOLERANCE });
    }
    let allowance = statistic.event_allowance();
    let frac = |f: &dyn Fn(&LiftAttempt) -> bool| {
        if ok.is_empty() {
            1.0
        } else {
            ok.iter().filter(|a| f(a)).count() as f64 / ok.len() as f64
        }
    };
    let mut events: Vec<(&'static str, f64)> =
        vec![("re_hit", frac(&|a| a.re_hits > 0)), ("slack_rope", frac(&|a| a.slack_after_lift_off))];
    if on_deck {
        events.push(("lift_off", frac(&|a| a.summary.lift_off_t_s.is_none())));
    }
    if in_water {
        events.push(("slack_in_water", frac(&|a| a.slack_in_water)));
    }
    for (name, value) in events {
        // A fraction of attempts against its allowance: the margin is the
        // fraction of the allowance left, or with none allowed, 1 without
        // the event and minus its fraction with it.
        let margin = if allowance > 0.0 {
            1.0 - value / allowance
        } else if value == 0.0 {
            1.0
        } else {
            -value
        };
        criteria.push(Criterion { name, value, limit: allowance, margin, pass: value <= allowance });
    }
    Assessment { attempts: outcomes.len(), failure, criteria }
}

/// How far a peak may pass its limit and still pass, as a fraction of the
/// limit: the precision of the static equilibrium (a load hanging still at
/// its static SWL gives a hook load of m·g to about 1e-8 of it).
pub const LIMIT_TOLERANCE: f64 = 1e-6;

/// The bisection's stopping width: 0.1 t or 0.5 % of the load, whichever
/// is larger, kg.
pub fn mass_tolerance(mass: f64) -> f64 {
    (0.005 * mass).max(100.0)
}

/// One point of a load chart: the largest load that passes.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ChartPoint {
    /// The largest mass found to pass, kg (0 if none does down to the
    /// bisection's tolerance).
    pub swl_kg: f64,
    /// The least mass found to fail, kg (`None` if the static SWL passes:
    /// the chart is the static SWL there).
    pub fails_at_kg: Option<f64>,
    /// The assessment at `swl_kg` (`None` if no mass passed).
    pub at_swl: Option<Assessment>,
    /// The assessment at `fails_at_kg`.
    pub above: Option<Assessment>,
    /// Lifts judged (bisection steps).
    pub evaluations: usize,
}

/// The load chart's point of `scenario` (its radius, sea state and shock
/// absorber setting): the largest load mass whose lift passes, by
/// bisection on the mass between 0 and the static SWL at the radius, to
/// [`mass_tolerance`]. The static SWL itself is tried first: a lift that
/// passes there is rated at the static SWL. `counter` counts the runs.
pub fn chart_point(
    scenario: &Scenario,
    realisations: usize,
    statistic: Statistic,
    cranes: &Cranes,
    cancel: &CancelToken,
    counter: &AtomicUsize,
) -> Result<ChartPoint, DesignError> {
    let swl = {
        let cap =
            scenario.crane.capacity.as_ref().ok_or_else(|| DesignError::NoCapacity(scenario.crane.name.clone()))?;
        cap.rated_swl(start_radius(scenario)?).map_err(|e| DesignError::Radius(e.to_string()))?
    };
    let mut evaluations = 0;
    let mut judge_at = |mass: f64| -> Result<Assessment, DesignError> {
        let mut sc = scenario.clone();
        sc.case.load.mass = mass;
        evaluations += 1;
        let a = assess(&sc, realisations, statistic, cranes, cancel);
        counter.fetch_add(realisations, Ordering::Relaxed);
        a
    };
    let top = judge_at(swl)?;
    if top.pass() {
        return Ok(ChartPoint { swl_kg: swl, fails_at_kg: None, at_swl: Some(top), above: None, evaluations });
    }
    let (mut lo, mut hi) = (0.0, swl);
    let (mut at_lo, mut at_hi) = (None, top);
    while hi - lo > mass_tolerance(hi) {
        let mid = 0.5 * (lo + hi);
        let a = judge_at(mid)?;
        if a.pass() {
            lo = mid;
            at_lo = Some(a);
        } else {
            hi = mid;
            at_hi = a;
        }
    }
    Ok(ChartPoint { swl_kg: lo, fails_at_kg: Some(hi), at_swl: at_lo, above: Some(at_hi), evaluations })
}

/// One row of a load chart.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ChartRow {
    /// Working radius, m.
    pub radius_m: f64,
    /// Significant wave height, m.
    pub hs_m: f64,
    /// Peak period, s.
    pub tp_s: f64,
    /// Whether the shock absorber works.
    pub shock_absorber: bool,
    /// The static SWL at the radius, kg.
    pub static_swl_kg: f64,
    /// The simulated chart's point.
    pub point: ChartPoint,
    /// Each standard's chart, kg, in [`Standard::ALL`]'s order (index by
    /// [`Standard::index`], or read with [`ChartRow::standard_swl_of`]):
    /// the largest mass m found with m·ψ(m) ≤ static SWL, ψ the
    /// standard's dynamic coefficient for this shock absorber state at Hs
    /// from the model's hook stiffness, its lower bound applied
    /// ([`standard_swl`]); `None` where the standards cannot be applied to
    /// the case (a base moved by its own series) or the standard does not
    /// define ψ for it.
    pub standard_swl_kg: [Option<f64>; 3],
}

impl ChartRow {
    /// The chart of the standard `standard`, kg ([`ChartRow::standard_swl_kg`]).
    pub fn standard_swl_of(&self, standard: Standard) -> Option<f64> {
        self.standard_swl_kg[standard.index()]
    }
}

/// The dynamic coefficient ψ (–) of the standard `standard` for `scenario`
/// with its load of `mass` kg at Hs `hs` (m), for its shock absorber
/// setting, the standard's lower bound applied where it has one (`None`
/// if the standards cannot be applied to the case or the standard does
/// not define ψ for it).
pub fn standard_psi(scenario: &Scenario, hs: f64, mass: f64, standard: Standard) -> Option<f64> {
    let mut sc = scenario.clone();
    sc.case.load.mass = mass;
    let r = crate::studies::standards::report(&sc, hs).ok()?;
    let f = standard.factors(&r);
    if scenario.case.shock_absorber {
        f.dynamic_coefficient
    } else {
        f.dynamic_coefficient_no_shock_absorber
    }
}

/// The standard's chart point, kg: the largest mass m ≤ `swl` (kg) found
/// with m·ψ(m) ≤ `swl`, ψ the dynamic coefficient of `standard` for
/// `scenario` at Hs `hs` (m) with its shock absorber setting
/// ([`standard_psi`]), by bisection on m to [`mass_tolerance`] as the
/// simulated chart (`None` where ψ is). ψ depends on m through √(K/m),
/// through the hook stiffness K, which the shock absorber's nonlinear
/// characteristic makes depend on the load, and through the lower bounds
/// that fall with the load's weight, so m·ψ(m) need not rise
/// monotonically with m: the bisection finds a crossing, as the simulated
/// chart's does.
pub fn standard_swl(scenario: &Scenario, hs: f64, swl: f64, standard: Standard) -> Option<f64> {
    let over = |m: f64| standard_psi(scenario, hs, m, standard).map(|psi| m * psi > swl);
    if !over(swl)? {
        return Some(swl);
    }
    let (mut lo, mut hi) = (0.0, swl);
    while hi - lo > mass_tolerance(hi) {
        let mid = 0.5 * (lo + hi);
        if over(mid)? {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    Some(lo)
}

/// Why a load chart or an operability table of `results` (one per point
/// or cell) cannot be made at all: the first point's error, if it is one
/// that every point shares (the case has no `[capacity]`, or its radius is
/// out of the crane's reach: [`DesignError::NoCapacity`],
/// [`DesignError::Radius`]). Other errors belong to their point and are
/// kept in the table. The CLI and the GUI refuse the study with it.
pub fn refusal<T>(results: &[Result<T, DesignError>]) -> Option<&DesignError> {
    match results.iter().find_map(|r| r.as_ref().err()) {
        Some(e @ (DesignError::NoCapacity(_) | DesignError::Radius(_))) => Some(e),
        _ => None,
    }
}

/// The load chart of the case `case` (a case file's table in memory) over working radii
/// `radii` (m), wave heights `hs` (m) and, if given, peak periods `tp`
/// (s), with the shock absorber working and locked: for each combination
/// the largest load that passes ([`chart_point`]) and each standard's
/// ([`standard_swl`]). The combinations are grid cases of the file
/// ([`crate::studies::sweep::expand_study`] over `boom.radius_m`, `sea.hs_m`,
/// `sea.tp_s` and `shock_absorber`: a value the case refuses is named by
/// its key, [`crate::studies::sweep::SweepError::Value`]), so a vessel placed by
/// `rest_height_m` follows the radius; they run in parallel, each bisection's attempts too.
/// `counter` counts the runs done.
#[allow(clippy::too_many_arguments)]
pub fn load_chart(
    case: &crate::scenario::CaseTable,
    radii: &[f64],
    hs: &[f64],
    tp: Option<&[f64]>,
    realisations: usize,
    statistic: Statistic,
    cancel: &CancelToken,
    counter: &AtomicUsize,
) -> Result<Vec<Result<ChartRow, DesignError>>, crate::studies::sweep::SweepError> {
    let axis = |key: &str, v: &[f64]| crate::studies::sweep::GridAxis {
        key: key.into(),
        values: v.iter().map(|&x| toml::Value::Float(x)).collect(),
    };
    let mut axes = vec![axis("boom.radius_m", radii), axis("sea.hs_m", hs)];
    if let Some(tp) = tp {
        axes.push(axis("sea.tp_s", tp));
    }
    let absorber = crate::studies::sweep::GridAxis {
        key: "shock_absorber".into(),
        values: vec![toml::Value::Boolean(true), toml::Value::Boolean(false)],
    };
    let cases = crate::studies::sweep::expand_study(case, &axes, &[absorber])?;
    let cranes = Cranes::default();
    Ok(cases
        .par_iter()
        .map(|c| {
            let sc = &c.scenario;
            let sea = sc.case.sea.as_ref().map(|s| &s.state);
            let point = chart_point(sc, realisations, statistic, &cranes, cancel, counter)?;
            let radius = start_radius(sc)?;
            let static_swl = sc.crane.capacity.as_ref().and_then(|cap| cap.swl_at(radius)).unwrap_or(f64::NAN);
            let hs = sea.map_or(0.0, |s| s.hs);
            Ok(ChartRow {
                radius_m: radius,
                hs_m: hs,
                tp_s: sea.map_or(f64::NAN, |s| s.tp),
                shock_absorber: sc.case.shock_absorber,
                static_swl_kg: static_swl,
                point,
                standard_swl_kg: Standard::ALL.map(|st| standard_swl(sc, hs, static_swl, st)),
            })
        })
        .collect())
}

/// One cell of an operability table.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct OperabilityCell {
    /// Significant wave height, m.
    pub hs_m: f64,
    /// Peak period, s.
    pub tp_s: f64,
    /// The lift judged there.
    pub assessment: Assessment,
}

/// The operability table of the case file's lift (its load and radius)
/// over wave heights `hs` (m) × peak periods `tp` (s): each cell's lift
/// judged over `realisations` attempts ([`assess`]), in parallel.
pub fn operability(
    case: &crate::scenario::CaseTable,
    hs: &[f64],
    tp: &[f64],
    realisations: usize,
    statistic: Statistic,
    cancel: &CancelToken,
    counter: &AtomicUsize,
) -> Result<Vec<Result<OperabilityCell, DesignError>>, crate::studies::sweep::SweepError> {
    let axis = |key: &str, v: &[f64]| crate::studies::sweep::GridAxis {
        key: key.into(),
        values: v.iter().map(|&x| toml::Value::Float(x)).collect(),
    };
    let cases = crate::studies::sweep::expand_study(case, &[axis("sea.hs_m", hs), axis("sea.tp_s", tp)], &[])?;
    let cranes = Cranes::default();
    Ok(cases
        .par_iter()
        .map(|c| {
            let sea = c.scenario.case.sea.as_ref().map(|s| &s.state);
            let a = assess(&c.scenario, realisations, statistic, &cranes, cancel);
            counter.fetch_add(realisations, Ordering::Relaxed);
            Ok(OperabilityCell {
                hs_m: sea.map_or(0.0, |s| s.hs),
                tp_s: sea.map_or(f64::NAN, |s| s.tp),
                assessment: a?,
            })
        })
        .collect())
}
