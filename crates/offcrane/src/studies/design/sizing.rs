//! Shock absorber sizing: the precharge S₁, the working stroke Δ₂ and the
//! damping that minimise a statistic of the hoist rope's peak tension over
//! a lift's attempts, with the peak stroke kept within Δmax − Δsafe.
//!
//! Each parameter is searched between the bounds given. S₂ follows S₁ at
//! the crane's own ratio S₂/S₁ (the gas accumulator's pressure ratio over
//! the working stroke), Δ₁ and the rounding a stay. The objective of a
//! parameter set is the statistic of the hoist rope peak, N, times
//! 1 + 10·(excess of the stroke statistic over its limit, as a fraction
//! of the limit): a continuous penalty that grows fast outside, so that
//! the optimum is the lowest peak at which the stroke fits. A parameter
//! set the reader refuses (Δ₂ not above Δ₁, say) or whose runs fail costs
//! +∞. One parameter is searched by Brent's bounded method, more by
//! Nelder–Mead on the bounds mapped to the unit cube (both from `argmin`),
//! every evaluation on the same seeds (common random numbers).

use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Mutex;

use argmin::core::{CostFunction, Executor};
use argmin::solver::brent::BrentOpt;
use argmin::solver::neldermead::NelderMead;
use serde::Serialize;

use super::{DesignError, Statistic};
use crate::description::Scenario;
use crate::simulate::CancelToken;
use crate::studies::sweep::Cranes;

/// A parameter of the shock absorber the search varies.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub enum Parameter {
    /// The precharge S₁, N (`s1_N`); S₂ keeps its ratio to S₁.
    S1,
    /// The end of the working stroke Δ₂, m (`d2_m`).
    Delta2,
    /// The viscous damping, N·s/m (`damping`).
    Damping,
}

impl Parameter {
    /// The three, in the order the command line's help names them.
    pub const ALL: [Parameter; 3] = [Parameter::S1, Parameter::Delta2, Parameter::Damping];

    /// Its place in [`Parameter::ALL`].
    pub fn index(&self) -> usize {
        Parameter::ALL.iter().position(|p| p == self).unwrap_or(0)
    }

    /// Its symbol: S₁, Δ₂, or "damping".
    pub fn symbol(&self) -> &'static str {
        match self {
            Parameter::S1 => "S₁",
            Parameter::Delta2 => "Δ₂",
            Parameter::Damping => "damping",
        }
    }

    /// What it is, in words, with its symbol.
    pub fn describe(&self) -> &'static str {
        match self {
            Parameter::S1 => "precharge S₁ (S₂ keeps its ratio to S₁)",
            Parameter::Delta2 => "end of the working stroke Δ₂",
            Parameter::Damping => "viscous damping",
        }
    }

    /// Its name on the command line.
    pub fn name(&self) -> &'static str {
        match self {
            Parameter::S1 => "s1_N",
            Parameter::Delta2 => "d2_m",
            Parameter::Damping => "damping",
        }
    }

    /// The unit it is shown in and the factor from its own unit: S₁ and
    /// the damping in kN and kN·s/m, Δ₂ in m.
    pub fn shown_in(&self) -> (f64, &'static str) {
        match self {
            Parameter::S1 => (1e-3, "kN"),
            Parameter::Delta2 => (1.0, "m"),
            Parameter::Damping => (1e-3, "kN·s/m"),
        }
    }

    /// Its value in `scenario`'s crane.
    pub fn get(&self, scenario: &Scenario) -> f64 {
        let sa = &scenario.crane.shock_absorber;
        match self {
            Parameter::S1 => sa.characteristic.s1(),
            Parameter::Delta2 => sa.characteristic.delta2(),
            Parameter::Damping => sa.damping,
        }
    }
}

/// One parameter and its bounds.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Range {
    /// The parameter.
    pub parameter: Parameter,
    /// Lower bound.
    pub lo: f64,
    /// Upper bound.
    pub hi: f64,
}

/// Parses `s1_N=LO..HI,d2_m=LO..HI[,damping=LO..HI]` (any of them, each once).
pub fn parse_ranges(spec: &str) -> Result<Vec<Range>, String> {
    let mut out: Vec<Range> = Vec::new();
    for part in spec.split(',').map(str::trim) {
        let (name, bounds) = part.split_once('=').ok_or_else(|| format!("`{part}`: expected NAME=LO..HI"))?;
        let parameter = match name.trim() {
            "s1_N" => Parameter::S1,
            "d2_m" => Parameter::Delta2,
            "damping" => Parameter::Damping,
            other => return Err(format!("`{other}`: not a parameter (s1_N, d2_m or damping)")),
        };
        let (lo, hi) = bounds.split_once("..").ok_or_else(|| format!("`{part}`: expected NAME=LO..HI"))?;
        let num = |v: &str| v.trim().parse::<f64>().map_err(|_| format!("`{part}`: `{v}` is not a number"));
        let range = Range::new(parameter, num(lo)?, num(hi)?).map_err(|e| format!("`{part}`: {e}"))?;
        if out.iter().any(|r| r.parameter == parameter) {
            return Err(format!("`{name}` is given twice"));
        }
        out.push(range);
    }
    Ok(out)
}

impl Range {
    /// The range `lo`..`hi` of `parameter`, in its own unit (N, m, N·s/m),
    /// checked: finite bounds, `lo` < `hi`, and `lo` > 0 but for the
    /// damping (which may start at 0).
    pub fn new(parameter: Parameter, lo: f64, hi: f64) -> Result<Range, String> {
        if !(lo.is_finite() && hi.is_finite() && lo < hi) || (parameter != Parameter::Damping && lo <= 0.0) {
            return Err(format!(
                "needs finite bounds LO < HI{}",
                if parameter == Parameter::Damping { "" } else { ", LO > 0" }
            ));
        }
        Ok(Range { parameter, lo, hi })
    }

    /// The `--vary` text of `ranges`: `s1_N=50000..160000,d2_m=0.3..0.6`,
    /// which [`parse_ranges`] reads back to the same ranges.
    pub fn spec(ranges: &[Range]) -> String {
        ranges.iter().map(|r| format!("{}={}..{}", r.parameter.name(), r.lo, r.hi)).collect::<Vec<_>>().join(",")
    }
}

/// `scenario` with the shock absorber parameters `x` (one per range, in
/// their units), checked by the reader's rules ([`Scenario::validate`]).
pub fn with_parameters(scenario: &Scenario, ranges: &[Range], x: &[f64]) -> Result<Scenario, String> {
    let mut sc = scenario.clone();
    let sa = &mut sc.crane.shock_absorber;
    let p = sa.characteristic.parameters();
    let (mut s1, mut s2, mut d2) = (p.s1, p.s2, p.delta2);
    for (r, &v) in ranges.iter().zip(x) {
        match r.parameter {
            Parameter::S1 => {
                s2 = v * p.s2 / p.s1;
                s1 = v;
            }
            Parameter::Delta2 => d2 = v,
            Parameter::Damping => sa.damping = v,
        }
    }
    sa.characteristic = crate::model::forces::shock_absorber::Characteristic::new(s1, s2, p.delta1, d2, p.a)
        .map_err(|e| format!("{}: {}", e.field, e.rule))?;
    sc.validate().map_err(|e| e.to_string())?;
    Ok(sc)
}

/// One evaluated parameter set.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[allow(non_snake_case)] // unit suffixes, as the summary's keys
pub struct SizingTrial {
    /// The parameters, in the ranges' order and units.
    pub x: Vec<f64>,
    /// The statistic of the hoist rope peak, N (`None`: refused or failed).
    pub hoist_peak_N: Option<f64>,
    /// The statistic of the stroke peak, m.
    pub stroke_m: Option<f64>,
    /// The stroke's limit Δmax − Δsafe, m.
    pub stroke_limit_m: f64,
    /// The objective, N (+∞ for a refused or failed set).
    pub objective: f64,
    /// Why the set could not be judged.
    pub error: Option<String>,
}

impl SizingTrial {
    /// The set in words, its parameters in the units they are shown in
    /// ([`Parameter::shown_in`]), e.g. `s1_N = 77.0626 kN: hoist rope peak
    /// 47.47 kN, stroke 0.374 m (limit 0.600 m)`; `ranges` are the
    /// search's.
    pub fn describe(&self, ranges: &[Range]) -> String {
        let params: Vec<String> = ranges
            .iter()
            .zip(&self.x)
            .map(|(r, v)| {
                let (f, u) = r.parameter.shown_in();
                format!("{} = {:.4} {u}", r.parameter.name(), v * f)
            })
            .collect();
        let hoist = crate::results::summary_key("hoist_tension_max_N").shown();
        format!(
            "{}: hoist rope peak {} {}, stroke {} m (limit {:.3} m)",
            params.join(", "),
            self.hoist_peak_N.map(|h| hoist.format(h)).unwrap_or_else(|| "–".into()),
            hoist.unit,
            self.stroke_m.map(|v| format!("{v:.3}")).unwrap_or_else(|| "–".into()),
            self.stroke_limit_m
        )
    }
}

/// The search's problem: the objective of a parameter set, every
/// evaluation kept.
struct Problem<'a> {
    scenario: &'a Scenario,
    ranges: &'a [Range],
    realisations: usize,
    statistic: Statistic,
    cranes: &'a Cranes,
    cancel: &'a CancelToken,
    counter: &'a AtomicUsize,
    log: Mutex<Vec<SizingTrial>>,
    /// Whether the search's coordinates are the unit cube (Nelder–Mead).
    unit: bool,
}

impl Problem<'_> {
    fn evaluate(&self, x: &[f64]) -> SizingTrial {
        if let Some(e) = self.log.lock().unwrap_or_else(|p| p.into_inner()).iter().find(|e| e.x == x) {
            return e.clone();
        }
        let e = evaluate(self.scenario, self.ranges, x, self.realisations, self.statistic, self.cranes, self.cancel);
        self.counter.fetch_add(self.realisations, Ordering::Relaxed);
        self.log.lock().unwrap_or_else(|p| p.into_inner()).push(e.clone());
        e
    }

    fn to_x(&self, u: &[f64]) -> Option<Vec<f64>> {
        if !self.unit {
            return Some(u.to_vec());
        }
        if u.iter().any(|v| !(0.0..=1.0).contains(v)) {
            return None;
        }
        Some(self.ranges.iter().zip(u).map(|(r, v)| r.lo + v * (r.hi - r.lo)).collect())
    }
}

/// The objective of parameters `x` (module documentation).
pub fn evaluate(
    scenario: &Scenario,
    ranges: &[Range],
    x: &[f64],
    realisations: usize,
    statistic: Statistic,
    cranes: &Cranes,
    cancel: &CancelToken,
) -> SizingTrial {
    let sa = &scenario.crane.shock_absorber;
    let limit = sa.max_stroke - sa.safe_stroke;
    let failed = |error: String| SizingTrial {
        x: x.to_vec(),
        hoist_peak_N: None,
        stroke_m: None,
        stroke_limit_m: limit,
        objective: f64::INFINITY,
        error: Some(error),
    };
    let sc = match with_parameters(scenario, ranges, x) {
        Ok(sc) => sc,
        Err(e) => return failed(e),
    };
    let outcomes = match super::attempts(&sc, realisations, cranes, cancel) {
        Ok(o) => o,
        Err(e) => return failed(e.to_string()),
    };
    if let Some((seed, m)) = outcomes.iter().find_map(|o| o.as_ref().err()) {
        return failed(format!("seed {seed}: {m}"));
    }
    let ok: Vec<_> = outcomes.iter().filter_map(|o| o.as_ref().ok()).collect();
    let hoist: Vec<f64> = ok.iter().map(|a| a.summary.hoist_tension_max_N).collect();
    let stroke: Vec<f64> = ok.iter().filter_map(|a| a.summary.sa_stroke_max_m).collect();
    let (Some(h), Some(s)) = (statistic.of(&hoist), statistic.of(&stroke)) else {
        return failed("no peaks".into());
    };
    let excess = (s / limit - 1.0).max(0.0);
    SizingTrial {
        x: x.to_vec(),
        hoist_peak_N: Some(h),
        stroke_m: Some(s),
        stroke_limit_m: limit,
        objective: h * (1.0 + 10.0 * excess),
        error: None,
    }
}

/// The many-parameter problem for Nelder–Mead, on the unit cube.
struct Cube<'a>(&'a Problem<'a>);

impl CostFunction for Cube<'_> {
    type Param = Vec<f64>;
    type Output = f64;
    fn cost(&self, u: &Vec<f64>) -> Result<f64, argmin::core::Error> {
        Ok(match self.0.to_x(u) {
            Some(x) => self.0.evaluate(&x).objective.min(f64::MAX),
            None => f64::MAX,
        })
    }
}

/// The one-parameter problem for Brent's method.
struct Line<'a>(&'a Problem<'a>);

impl CostFunction for Line<'_> {
    type Param = f64;
    type Output = f64;
    fn cost(&self, x: &f64) -> Result<f64, argmin::core::Error> {
        Ok(self.0.evaluate(&[*x]).objective.min(f64::MAX))
    }
}

/// What the search found.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Sizing {
    /// The ranges searched.
    pub ranges: Vec<Range>,
    /// The scenario's own absorber.
    pub original: SizingTrial,
    /// The best parameter set found.
    pub optimum: SizingTrial,
    /// Every evaluation, in order.
    pub evaluations: Vec<SizingTrial>,
    /// The optimiser used.
    pub method: String,
}

/// Searches `ranges` of `scenario`'s shock absorber for the least
/// objective (module documentation), with at most `max_evaluations`
/// optimiser iterations (each parameter set judged is `realisations`
/// runs, counted in `counter`).
pub fn size_absorber(
    scenario: &Scenario,
    ranges: &[Range],
    realisations: usize,
    statistic: Statistic,
    max_evaluations: u64,
    cancel: &CancelToken,
    counter: &AtomicUsize,
) -> Result<Sizing, DesignError> {
    if !scenario.case.shock_absorber {
        return Err(DesignError::Crane(
            "the case locks the shock absorber (shock_absorber = false): nothing to size".into(),
        ));
    }
    let cranes = Cranes::default();
    let problem = Problem {
        scenario,
        ranges,
        realisations,
        statistic,
        cranes: &cranes,
        cancel,
        counter,
        log: Mutex::new(Vec::new()),
        unit: ranges.len() > 1,
    };
    let own: Vec<f64> = ranges.iter().map(|r| r.parameter.get(scenario)).collect();
    let original = problem.evaluate(&own);
    let method;
    if ranges.len() == 1 {
        let r = ranges[0];
        method = "Brent's bounded method (argmin BrentOpt)".to_string();
        // Brent stops on a bracket of 1e-3 of the range.
        let solver = BrentOpt::new(r.lo, r.hi)
            .set_tolerance(1e-3 * (r.hi - r.lo) / r.hi.abs().max(1e-300), 1e-3 * (r.hi - r.lo));
        Executor::new(Line(&problem), solver)
            .configure(|s| s.max_iters(max_evaluations))
            .run()
            .map_err(|e| DesignError::Crane(format!("the optimiser: {e}")))?;
    } else {
        method = "Nelder–Mead on the unit cube of the ranges (argmin NelderMead)".to_string();
        // The start: the scenario's own absorber (clamped into the ranges)
        // and a quarter of each range away from it.
        let start: Vec<f64> =
            ranges.iter().zip(&own).map(|(r, v)| ((v - r.lo) / (r.hi - r.lo)).clamp(0.0, 1.0)).collect();
        let mut simplex = vec![start.clone()];
        for i in 0..ranges.len() {
            let mut v = start.clone();
            v[i] = if v[i] + 0.25 <= 1.0 { v[i] + 0.25 } else { v[i] - 0.25 };
            simplex.push(v);
        }
        let f0 = original.objective;
        let tol = if f0.is_finite() { 1e-4 * f0 } else { 1.0 };
        let solver = NelderMead::new(simplex)
            .with_sd_tolerance(tol)
            .map_err(|e| DesignError::Crane(format!("the optimiser: {e}")))?;
        let budget = max_evaluations;
        Executor::new(Cube(&problem), solver)
            .configure(|s| s.max_iters(budget))
            .run()
            .map_err(|e| DesignError::Crane(format!("the optimiser: {e}")))?;
    }
    if cancel.is_cancelled() {
        return Err(DesignError::Cancelled);
    }
    let evaluations = problem.log.into_inner().unwrap_or_else(|p| p.into_inner());
    let optimum = evaluations
        .iter()
        .filter(|e| e.objective.is_finite())
        .min_by(|a, b| a.objective.total_cmp(&b.objective))
        .cloned()
        .unwrap_or_else(|| original.clone());
    Ok(Sizing { ranges: ranges.to_vec(), original, optimum, evaluations, method })
}

/// The trade-off along the first range: `points` evenly spaced values of
/// it, the other parameters at `at`, each evaluated (for the plot of peak
/// and stroke against S₁); `counter` counts the runs.
#[allow(clippy::too_many_arguments)]
pub fn trade_off(
    scenario: &Scenario,
    ranges: &[Range],
    at: &[f64],
    points: usize,
    realisations: usize,
    statistic: Statistic,
    cancel: &CancelToken,
    counter: &AtomicUsize,
) -> Vec<SizingTrial> {
    use rayon::prelude::*;
    let cranes = Cranes::default();
    let r = ranges[0];
    (0..points)
        .into_par_iter()
        .map(|i| {
            let mut x = at.to_vec();
            x[0] = r.lo + (r.hi - r.lo) * i as f64 / (points.max(2) - 1) as f64;
            let e = evaluate(scenario, ranges, &x, realisations, statistic, &cranes, cancel);
            counter.fetch_add(realisations, Ordering::Relaxed);
            e
        })
        .collect()
}

/// The case `case` (a case file's table in memory) at the wave height `hs` (m) and peak
/// period `tp` (s) where given (`sea.hs_m`, `sea.tp_s` set as a sweep's
/// grid would, so that the case reader checks them; a value it refuses is
/// named by its key, [`crate::studies::sweep::SweepError::Value`]).
pub fn case_at(
    case: &crate::scenario::CaseTable,
    hs: Option<f64>,
    tp: Option<f64>,
) -> Result<Scenario, crate::studies::sweep::SweepError> {
    let mut axes = Vec::new();
    for (key, v) in [("sea.hs_m", hs), ("sea.tp_s", tp)] {
        if let Some(v) = v {
            axes.push(crate::studies::sweep::GridAxis { key: key.into(), values: vec![toml::Value::Float(v)] });
        }
    }
    let mut cases = crate::studies::sweep::expand_study(case, &axes, &[])?;
    Ok(cases.remove(0).scenario)
}

/// Checks that every bound of `ranges` makes a valid shock absorber of
/// `scenario` (each bound with the other parameters at the scenario's
/// values), before a search: the message names the parameter and the
/// bound, e.g. `d2_m=0.001: …`.
pub fn check_bounds(scenario: &Scenario, ranges: &[Range]) -> Result<(), String> {
    if !scenario.case.shock_absorber {
        return Err("the case locks the shock absorber (shock_absorber = false): nothing to size".into());
    }
    let own: Vec<f64> = ranges.iter().map(|r| r.parameter.get(scenario)).collect();
    for (i, r) in ranges.iter().enumerate() {
        for v in [r.lo, r.hi] {
            let mut x = own.clone();
            x[i] = v;
            with_parameters(scenario, ranges, &x).map_err(|e| format!("{}={v}: {e}", r.parameter.name()))?;
        }
    }
    Ok(())
}

/// A sizing study: the search ([`size_absorber`]), the trade-off line
/// through its optimum ([`trade_off`]) and the load chart's point at the
/// case's radius and sea with the scenario's absorber and with the
/// optimum (the SWL gained).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Study {
    /// The search.
    pub sizing: Sizing,
    /// The trade-off along the first parameter, the others at the optimum.
    pub trade_off: Vec<SizingTrial>,
    /// Lift attempts per parameter set.
    pub realisations: usize,
    /// The statistic of the peaks.
    pub statistic: Statistic,
    /// The SWL at the case's radius and sea with the scenario's absorber,
    /// kg (`None` without a `[capacity]`).
    pub swl_original_kg: Option<f64>,
    /// The SWL with the optimum, kg.
    pub swl_optimum_kg: Option<f64>,
}

impl Study {
    /// The SWL the optimum gains over the scenario's absorber, kg.
    pub fn swl_gained_kg(&self) -> Option<f64> {
        self.swl_original_kg.zip(self.swl_optimum_kg).map(|(a, b)| b - a)
    }

    /// `sizing.json`: the study of the case file `scenario` (as named).
    pub fn json(&self, scenario: &str) -> serde_json::Value {
        let s = &self.sizing;
        serde_json::json!({
            "scenario": scenario,
            "statistic": self.statistic.name(),
            "realisations": self.realisations,
            "method": s.method,
            "ranges": s.ranges,
            "original": s.original,
            "optimum": s.optimum,
            "evaluations": s.evaluations.len(),
            "swl_original_kg": self.swl_original_kg,
            "swl_optimum_kg": self.swl_optimum_kg,
            "swl_gained_kg": self.swl_gained_kg(),
        })
    }
}

/// The sizing study of `scenario` over `ranges` ([`Study`]): at most
/// `max_evaluations` optimiser iterations, a trade-off line of `points`
/// values, `realisations` attempts per parameter set judged by
/// `statistic`, runs counted in `counter`, on rayon's current pool.
#[allow(clippy::too_many_arguments)]
pub fn study(
    scenario: &Scenario,
    ranges: &[Range],
    realisations: usize,
    statistic: Statistic,
    max_evaluations: u64,
    points: usize,
    cancel: &CancelToken,
    counter: &AtomicUsize,
) -> Result<Study, DesignError> {
    let sizing = size_absorber(scenario, ranges, realisations, statistic, max_evaluations, cancel, counter)?;
    let line = trade_off(scenario, ranges, &sizing.optimum.x, points, realisations, statistic, cancel, counter);
    let swl = |x: &[f64]| -> Option<f64> {
        let s = with_parameters(scenario, ranges, x).ok()?;
        super::chart_point(&s, realisations, statistic, &Cranes::default(), cancel, counter).ok().map(|p| p.swl_kg)
    };
    let (swl_original_kg, swl_optimum_kg) = if scenario.crane.capacity.is_some() {
        (swl(&sizing.original.x), swl(&sizing.optimum.x))
    } else {
        (None, None)
    };
    if cancel.is_cancelled() {
        return Err(DesignError::Cancelled);
    }
    Ok(Study { sizing, trade_off: line, realisations, statistic, swl_original_kg, swl_optimum_kg })
}
