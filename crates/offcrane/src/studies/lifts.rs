//! Lift statistics: one lift attempt per realisation of a case's sea state
//! (seeds `seed`, `seed + 1`, …), run in parallel on one shared crane, and
//! the statistics of their peaks.
//!
//! Each attempt is a whole run of the case with its sea state's seed
//! changed, so that the wave components' frequencies and phases, and so
//! the phase of the sea at which the lift starts, are new. A case whose sea
//! is a wave record has one realisation: its attempts 0, 1, … start at
//! consecutive windows of the record, attempt i at `record_start_s` + i·t_end
//! (their `seed` is i). Besides the
//! run's [`Summary`], an attempt records what a lifting analyst asks of it:
//!
//! - the **re-hits**: landings of the load on the deck after lift-off;
//! - a **slack hoist rope after lift-off**, by the snap-load criterion of
//!   DNV-ST-N001 §16.4 (hoist tension below 10 % of static): the hook load
//!   falls below 10 % of the static hook load m·g while the load is in
//!   the air after lift-off (out of the water: the samples with the body
//!   in water count for the next criterion alone, and for none of the
//!   air's statistics below);
//! - for a load in water (`[load.hydro]`), a **slack hoist rope in the
//!   water**: the hook load falls below 10 % of the load's static weight
//!   fully submerged, M·g − ρ·g·V (DNV-RP-H103 (2011) §4.7.2's slack sling
//!   criterion: the hydrodynamic force must stay below 0.9 of that
//!   weight), while any part of the load is under water;
//! - the hook load's mean, standard deviation and up-crossings of the
//!   static hook load while in the air after lift-off, from which the most
//!   probable maximum of a long record, μ + σ·√(2 ln n) with n the number
//!   of up-crossings (= T/Tz), is set beside the observed maximum.
//!
//! The attempts are collected in seed order, so that the results, and
//! every statistic of them, are the same whatever the number of threads.

use std::ops::ControlFlow;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Arc;

use rayon::prelude::*;
use serde::Serialize;

use crate::description::Scenario;
use crate::model::Crane;
use crate::results::{keys, summary_key, Quantity, Sample, Summary};
use crate::simulate::{CancelToken, SampleSink, Simulation};
use crate::studies::statistics::{moments, most_probable_maximum, quantile, Gumbel};
use crate::Error;

/// Fraction of the static hook load below which the hoist rope counts as
/// slack after lift-off (the snap-load criterion).
pub const SLACK_FRACTION: f64 = 0.1;

/// What one lift attempt gave.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[allow(non_snake_case)] // unit suffixes, as the summary's keys
pub struct LiftAttempt {
    /// The sea state's seed of this attempt.
    pub seed: u64,
    /// The run's summary.
    pub summary: Summary,
    /// Landings on the deck after lift-off.
    pub re_hits: usize,
    /// Least hook load in the air after lift-off, N (`None`: no lift-off).
    pub min_hook_load_after_lift_off_N: Option<f64>,
    /// Whether the hook load fell below [`SLACK_FRACTION`] of the static
    /// hook load in the air after lift-off.
    pub slack_after_lift_off: bool,
    /// Least hook load while the load was (partly) in water, N (`None`:
    /// it did not meet the water).
    pub min_hook_load_in_water_N: Option<f64>,
    /// Whether the hook load fell below [`SLACK_FRACTION`] of the load's
    /// static weight fully submerged while it was in water.
    pub slack_in_water: bool,
    /// Mean hook load in the air after lift-off, N.
    pub hook_load_air_mean_N: Option<f64>,
    /// Standard deviation of the hook load in the air after lift-off, N.
    pub hook_load_air_std_N: Option<f64>,
    /// Up-crossings of the static hook load in the air after lift-off.
    pub hook_load_air_upcrossings: usize,
    /// Most probable maximum of the hook load in the air after lift-off,
    /// μ + σ·√(2 ln n), N (`None` with fewer than two up-crossings).
    pub hook_load_mpm_N: Option<f64>,
}

/// A lift attempt's own keys, beside its `summary` (whose keys are
/// [`crate::results::SUMMARY_KEYS`]), in the order of its JSON.
pub const ATTEMPT_KEYS: &[Quantity] = &[
    Quantity {
        name: "seed",
        unit: "",
        description: "the sea state's seed of the attempt (with a wave record: the window's index)",
    },
    Quantity { name: "re_hits", unit: "", description: "landings on the deck after lift-off in the lift attempt" },
    Quantity {
        name: "min_hook_load_after_lift_off_N",
        unit: "N",
        description: "least hook load in the air after lift-off (none: no lift-off)",
    },
    Quantity {
        name: "slack_after_lift_off",
        unit: "",
        description: "whether the hook load fell below the slack fraction of the static hook load in the air after \
                      lift-off",
    },
    Quantity {
        name: "min_hook_load_in_water_N",
        unit: "N",
        description: "least hook load while the load was (partly) in water (none: it did not meet the water)",
    },
    Quantity {
        name: "slack_in_water",
        unit: "",
        description: "whether the hook load fell below the slack fraction of the load's static weight fully \
                      submerged while it was in water",
    },
    Quantity { name: "hook_load_air_mean_N", unit: "N", description: "mean hook load in the air after lift-off" },
    Quantity {
        name: "hook_load_air_std_N",
        unit: "N",
        description: "standard deviation of the hook load in the air after lift-off",
    },
    Quantity {
        name: "hook_load_air_upcrossings",
        unit: "",
        description: "up-crossings of the static hook load in the air after lift-off",
    },
    Quantity {
        name: "hook_load_mpm_N",
        unit: "N",
        description: "most probable maximum of the hook load in the air after lift-off, μ + σ·√(2 ln n)",
    },
];

/// The attempt key `name` of [`ATTEMPT_KEYS`] (panics if there is none;
/// in a constant, the build fails).
pub const fn attempt_key(name: &str) -> &'static Quantity {
    keys::get(ATTEMPT_KEYS, name)
}

/// The peaks whose statistics over the attempts [`LiftStatistics`] gives
/// (`statistics.json`'s `peaks`, by these names), each the summary's or
/// the attempt's key of the same quantity, a nested one named with `_`
/// for `.` (`slew_bearing_tilting_moment_max_N_m`); [`peaks`] gives their
/// values, in this order. The sweep's statistics are of the same peaks
/// by the sweep's names (`sweep::table::STATISTIC_COLUMNS`).
pub const PEAKS: [Quantity; 8] = [
    *summary_key("hook_load_max_N"),
    *summary_key("dynamic_factor"),
    *summary_key("hoist_tension_max_N"),
    *summary_key("luffing_tension_max_N"),
    *summary_key("sa_stroke_max_m"),
    Quantity { name: "slew_bearing_tilting_moment_max_N_m", ..*summary_key("slew_bearing.tilting_moment_max_N_m") },
    Quantity { name: "foot_pin_force_max_N", ..*summary_key("foot_pin.force_max_N") },
    *attempt_key("hook_load_mpm_N"),
];

/// The peak named `name` of [`PEAKS`], if there is one.
pub fn peak(name: &str) -> Option<&'static Quantity> {
    PEAKS.iter().find(|q| q.name == name)
}

/// The samples' part of an attempt: the load in the air after lift-off.
#[derive(Debug, Default)]
struct AirTracker {
    static_load: f64,
    lifted: bool,
    min: Option<f64>,
    n: usize,
    mean: f64,
    m2: f64,
    below: bool,
    upcrossings: usize,
    water_min: Option<f64>,
}

impl SampleSink for AirTracker {
    fn sample(&mut self, s: &Sample) -> ControlFlow<()> {
        if s.load_state != 0 {
            // On the deck: before lift-off, or a re-hit.
            return ControlFlow::Continue(());
        }
        if s.immersion > 0.0 {
            // In water: its own criterion, not the air's statistics.
            self.water_min = Some(self.water_min.map_or(s.hook_load, |m| m.min(s.hook_load)));
            return ControlFlow::Continue(());
        }
        if !self.lifted {
            self.lifted = true;
            self.below = s.hook_load < self.static_load;
        }
        let x = s.hook_load;
        self.min = Some(self.min.map_or(x, |m| m.min(x)));
        // Welford's running mean and variance.
        self.n += 1;
        let d = x - self.mean;
        self.mean += d / self.n as f64;
        self.m2 += d * (x - self.mean);
        let below = x < self.static_load;
        if self.below && !below {
            self.upcrossings += 1;
        }
        self.below = below;
        ControlFlow::Continue(())
    }
}

/// One attempt: the run of `scenario`'s case with the sea state's seed
/// `seed`, on the shared `crane` built for it. With a wave record instead
/// of a spectrum, attempt `seed` starts `seed` run lengths later in the
/// record ([`record_attempts`] tells how many fit).
pub fn attempt(crane: Arc<Crane>, scenario: &Scenario, seed: u64, cancel: &CancelToken) -> Result<LiftAttempt, Error> {
    attempt_into(crane, scenario, seed, cancel, &mut crate::simulate::NoSamples)
}

/// The load case of attempt `seed` of `scenario`: the case with its sea
/// state's seed set to `seed`, or with a wave record, started `seed` run
/// lengths later in the record. A case without a sea is returned as it is.
pub fn realisation_case(scenario: &Scenario, seed: u64) -> crate::description::LoadCase {
    let mut case = scenario.case.clone();
    if let Some(sea) = case.sea.as_mut() {
        match sea.state.record.as_mut() {
            None => sea.state.seed = seed,
            // A record is one realisation: the attempts take its windows in turn.
            Some(r) => r.start += seed as f64 * case.run.t_end,
        }
    }
    case
}

/// [`attempt`], with the run's samples also given to `sink` (e.g. a
/// [`crate::simulate::CsvSink`] that keeps the time series).
pub fn attempt_into(
    crane: Arc<Crane>,
    scenario: &Scenario,
    seed: u64,
    cancel: &CancelToken,
    sink: &mut dyn SampleSink,
) -> Result<LiftAttempt, Error> {
    let case = realisation_case(scenario, seed);
    let sim = Simulation::on_crane(crane, &case)?.with_cancel_token(cancel.clone());
    let static_load = scenario.case.load.mass * scenario.crane.gravity;
    let mut air = AirTracker { static_load, ..Default::default() };
    let out = sim.run_to_end(&mut (&mut air, sink), &mut |_| {})?;
    let summary = out.summary;
    if cancel.is_cancelled() {
        return Err(Error::Integration(crate::integrators::IntegrationError::Cancelled { t: summary.t_end_s }));
    }
    let re_hits = match summary.lift_off_t_s {
        Some(t) => summary.landings.iter().filter(|l| l.t_s > t).count(),
        None => 0,
    };
    let min = air.min;
    // The slack sling criterion's static weight, M·g − ρ·g·V.
    let submerged_weight = scenario
        .case
        .load
        .hydro
        .as_ref()
        .map_or(static_load, |h| static_load - h.density * scenario.crane.gravity * h.volume());
    let std = (air.n > 1).then(|| (air.m2 / (air.n - 1) as f64).sqrt());
    let mean = (air.n > 0).then_some(air.mean);
    let mpm = match (mean, std) {
        (Some(m), Some(s)) if air.upcrossings >= 2 => most_probable_maximum(m, s, air.upcrossings as f64),
        _ => None,
    };
    Ok(LiftAttempt {
        seed,
        re_hits,
        min_hook_load_after_lift_off_N: min,
        slack_after_lift_off: min.is_some_and(|m| m < SLACK_FRACTION * static_load),
        min_hook_load_in_water_N: air.water_min,
        slack_in_water: air.water_min.is_some_and(|m| m < SLACK_FRACTION * submerged_weight),
        hook_load_air_mean_N: mean,
        hook_load_air_std_N: std,
        hook_load_air_upcrossings: air.upcrossings,
        hook_load_mpm_N: mpm,
        summary,
    })
}

/// The outcome of one attempt: its results, or why its run failed (a
/// numerical failure does not stop the others).
pub type Outcome = Result<LiftAttempt, (u64, String)>;

/// How many attempts a case with a wave record can make: the whole runs
/// that fit, one after another, between its `record_start_s` and the
/// record's end (`None` without a record).
pub fn record_attempts(scenario: &Scenario) -> Option<usize> {
    let r = scenario.case.sea.as_ref()?.state.record.as_ref()?;
    let room = r.samples.duration() - r.start;
    Some((room / scenario.case.run.t_end * (1.0 + 1e-12)).floor().max(0.0) as usize)
}

/// `n` attempts of `scenario` with the seeds `scenario`'s seed, +1, …,
/// +n − 1, in parallel on rayon's current pool, on one crane built once.
/// With a wave record they are its consecutive windows ([`attempt`]), and
/// more than [`record_attempts`] is an error.
/// `done` is called after each attempt (from the worker threads) with the
/// number finished so far. Returned in seed order. The error is that of
/// building the crane; a cancelled set returns the attempts finished.
pub fn attempts(
    scenario: &Scenario,
    n: usize,
    cancel: &CancelToken,
    done: &(dyn Fn(usize) + Sync),
) -> Result<Vec<Outcome>, Error> {
    attempts_on(Arc::new(Crane::new(scenario)?), scenario, n, cancel, done)
}

/// [`attempts`] on `crane`, a crane assembled for `scenario` and shared
/// with other sets of attempts (a sweep's or a load chart's,
/// `sweep::Cranes`). The error is a record too short for `n` attempts.
pub fn attempts_on(
    crane: Arc<Crane>,
    scenario: &Scenario,
    n: usize,
    cancel: &CancelToken,
    done: &(dyn Fn(usize) + Sync),
) -> Result<Vec<Outcome>, Error> {
    check_record(scenario, n)?;
    let first = scenario.case.sea.as_ref().map_or(0, |s| if s.state.record.is_some() { 0 } else { s.state.seed });
    let count = AtomicUsize::new(0);
    let outcomes: Vec<Option<Outcome>> = (0..n as u64)
        .into_par_iter()
        .map(|i| {
            if cancel.is_cancelled() {
                return None;
            }
            let seed = first.wrapping_add(i);
            let r = attempt(crane.clone(), scenario, seed, cancel);
            if cancel.is_cancelled() {
                return None;
            }
            done(count.fetch_add(1, Ordering::Relaxed) + 1);
            Some(r.map_err(|e| (seed, e.to_string())))
        })
        .collect();
    Ok(outcomes.into_iter().flatten().collect())
}

/// Refuses `n` attempts of a wave record that holds fewer windows.
fn check_record(scenario: &Scenario, n: usize) -> Result<(), Error> {
    if let Some(fit) = record_attempts(scenario) {
        if n > fit {
            let r = scenario.case.sea.as_ref().and_then(|s| s.state.record.as_ref()).expect("a record");
            return Err(Error::Attempts(format!(
                "the wave record {} holds {fit} runs of {} s after record_start_s = {} s in its {} s; {n} were asked \
                 for (a record is one realisation: its attempts take its windows in turn)",
                r.file,
                scenario.case.run.t_end,
                r.start,
                r.samples.duration()
            )));
        }
    }
    Ok(())
}

/// Statistics of one peak across the attempts.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PeakStatistics {
    /// Attempts with a value.
    pub count: usize,
    /// Mean.
    pub mean: f64,
    /// Sample standard deviation.
    pub std_dev: f64,
    /// Smallest value.
    pub min: f64,
    /// Largest value.
    pub max: f64,
    /// Percentiles (type 7), by the percent as written, e.g. "p90"
    /// (in `statistics.json` an object keyed by that name).
    #[serde(serialize_with = "keyed")]
    pub percentiles: Vec<(String, f64)>,
    /// Gumbel fit by the method of moments.
    pub gumbel_moments: Option<GumbelFit>,
    /// Gumbel fit by maximum likelihood.
    pub gumbel_max_likelihood: Option<GumbelFit>,
}

/// A Gumbel law fitted to the peaks, with its mean and chosen quantiles.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct GumbelFit {
    /// Location μ (the mode).
    pub location: f64,
    /// Scale β.
    pub scale: f64,
    /// The law's quantiles at the percentiles of [`PeakStatistics`], by
    /// their names (an object keyed by name in `statistics.json`).
    #[serde(serialize_with = "keyed")]
    pub quantiles: Vec<(String, f64)>,
}

/// Writes name–value pairs as one object keyed by the names, in their
/// order: `{"p50": 1.0, "p90": 2.0}`, what a reader of `statistics.json`
/// looks a value up by (until 0.2.0 they were `[name, value]` pairs).
fn keyed<S: serde::Serializer, V: Serialize>(pairs: &[(String, V)], s: S) -> Result<S::Ok, S::Error> {
    s.collect_map(pairs.iter().map(|(k, v)| (k, v)))
}

/// Writes the failed attempts as `{"seed": …, "message": …}` objects.
fn seeded<S: serde::Serializer>(failures: &[(u64, String)], s: S) -> Result<S::Ok, S::Error> {
    #[derive(Serialize)]
    struct Failure<'a> {
        seed: u64,
        message: &'a str,
    }
    s.collect_seq(failures.iter().map(|(seed, message)| Failure { seed: *seed, message }))
}

/// The percentiles reported by default.
pub const PERCENTILES: [f64; 4] = [50.0, 90.0, 95.0, 99.0];

/// The name of percentile `p` in the statistics: `p90`, `p99.9`.
pub fn percentile_name(p: f64) -> String {
    format!("p{p}")
}

impl PeakStatistics {
    /// The statistics of `x` (`None` when empty) at the percentiles `at`.
    pub fn of(x: &[f64], at: &[f64]) -> Option<PeakStatistics> {
        let m = moments(x)?;
        let q = |p: f64| quantile(x, p / 100.0).unwrap_or(f64::NAN);
        let fit = |g: Option<Gumbel>| {
            g.map(|g| GumbelFit {
                location: g.location,
                scale: g.scale,
                quantiles: at.iter().map(|&p| (percentile_name(p), g.quantile(p / 100.0))).collect(),
            })
        };
        Some(PeakStatistics {
            count: x.len(),
            mean: m.mean,
            std_dev: m.std_dev,
            min: m.min,
            max: m.max,
            percentiles: at.iter().map(|&p| (percentile_name(p), q(p))).collect(),
            gumbel_moments: fit(Gumbel::fit_moments(x)),
            gumbel_max_likelihood: fit(Gumbel::fit_max_likelihood(x)),
        })
    }
}

/// The values of the [`PEAKS`] of an attempt, in their order, by their
/// names (`None`: the attempt has no value, e.g. no stroke when locked).
pub fn peaks(a: &LiftAttempt) -> Vec<(&'static str, Option<f64>)> {
    let s = &a.summary;
    let values = [
        Some(s.hook_load_max_N),
        Some(s.dynamic_factor),
        Some(s.hoist_tension_max_N),
        Some(s.luffing_tension_max_N),
        s.sa_stroke_max_m,
        Some(s.slew_bearing.tilting_moment_max_N_m),
        Some(s.foot_pin.force_max_N),
        a.hook_load_mpm_N,
    ];
    PEAKS.iter().zip(values).map(|(q, v)| (q.name, v)).collect()
}

/// The statistics of a set of attempts.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[allow(non_snake_case)] // unit suffixes, as the summary's keys
pub struct LiftStatistics {
    /// Attempts run.
    pub attempts: usize,
    /// Attempts whose run failed.
    pub failed: usize,
    /// The seeds of the failed attempts with their messages (in
    /// `statistics.json` a list of `{"seed", "message"}` objects).
    #[serde(serialize_with = "seeded")]
    pub failures: Vec<(u64, String)>,
    /// The statistics of each peak, by its summary key (in
    /// `statistics.json` an object keyed by that name, in [`PEAKS`]' order).
    #[serde(serialize_with = "keyed")]
    pub peaks: Vec<(String, PeakStatistics)>,
    /// Fraction of attempts with a re-hit.
    pub re_hit_probability: f64,
    /// Fraction of attempts whose hoist rope went slack after lift-off.
    pub slack_after_lift_off_probability: f64,
    /// Fraction of attempts that did not lift off.
    pub no_lift_off_probability: f64,
    /// Fraction of attempts whose hoist rope went slack in the water
    /// ([`LiftAttempt::slack_in_water`]).
    pub slack_in_water_probability: f64,
    /// The capacity against which the hook load peaks are compared, N.
    pub capacity_N: Option<f64>,
    /// Fraction of attempts whose peak hook load exceeds the capacity.
    pub capacity_exceeded_probability: Option<f64>,
    /// The same by the maximum-likelihood Gumbel fit: 1 − F(capacity).
    pub capacity_exceeded_probability_gumbel: Option<f64>,
}

/// The keys of [`LiftStatistics`] as `statistics.json` of `offcrane run
/// --realisations` holds them (which adds the standards' report under
/// `standards`, `crate::studies::standards::REPORT_KEYS`), in its order.
pub const STATISTICS_KEYS: &[Quantity] = &[
    Quantity { name: "attempts", unit: "", description: "attempts run" },
    Quantity { name: "failed", unit: "", description: "attempts whose run failed" },
    Quantity { name: "failures", unit: "", description: "the seeds of the failed attempts with their messages" },
    Quantity {
        name: "peaks",
        unit: "",
        description: "each of the peaks' statistics (count, mean, std_dev, min, max, percentiles, Gumbel fits), in \
                      the peak's unit",
    },
    Quantity { name: "re_hit_probability", unit: "", description: "fraction of attempts with a re-hit" },
    Quantity {
        name: "slack_after_lift_off_probability",
        unit: "",
        description: "fraction of attempts whose hoist rope went slack after lift-off",
    },
    Quantity { name: "no_lift_off_probability", unit: "", description: "fraction of attempts that did not lift off" },
    Quantity {
        name: "slack_in_water_probability",
        unit: "",
        description: "fraction of attempts whose hook load fell below the slack fraction of the load's static weight \
                      fully submerged while it was in water",
    },
    Quantity {
        name: "capacity_N",
        unit: "N",
        description: "the capacity against which the hook load peaks are compared (none: not given)",
    },
    Quantity {
        name: "capacity_exceeded_probability",
        unit: "",
        description: "fraction of attempts whose peak hook load exceeds the capacity",
    },
    Quantity {
        name: "capacity_exceeded_probability_gumbel",
        unit: "",
        description: "the same by the maximum-likelihood Gumbel fit: 1 − F(capacity)",
    },
];

/// A column of `realisations.csv` (`offcrane run --realisations`): its
/// key, unit and description, and its cell of an attempt (a number's
/// shortest round-trip decimal, empty for none; a flag as 1 or 0).
#[derive(Debug, Clone, Copy)]
pub struct RealisationColumn {
    /// The column's key, unit and description.
    pub quantity: Quantity,
    /// Its cell of an attempt.
    pub value: fn(&LiftAttempt) -> String,
}

/// A number's cell of `realisations.csv`, empty for none.
fn cell(v: Option<f64>) -> String {
    v.map_or(String::new(), |x| x.to_string())
}

/// The columns of `realisations.csv` after its `seed`, in its order (an
/// `error` column follows them).
pub const REALISATION_COLUMNS: [RealisationColumn; 22] = [
    RealisationColumn {
        quantity: *summary_key("hoist_tension_max_N"),
        value: |a| cell(Some(a.summary.hoist_tension_max_N)),
    },
    RealisationColumn {
        quantity: *summary_key("hoist_tension_max_t_s"),
        value: |a| cell(Some(a.summary.hoist_tension_max_t_s)),
    },
    RealisationColumn {
        quantity: *summary_key("luffing_tension_max_N"),
        value: |a| cell(Some(a.summary.luffing_tension_max_N)),
    },
    RealisationColumn {
        quantity: *summary_key("luffing_tension_max_t_s"),
        value: |a| cell(Some(a.summary.luffing_tension_max_t_s)),
    },
    RealisationColumn { quantity: *summary_key("hook_load_max_N"), value: |a| cell(Some(a.summary.hook_load_max_N)) },
    RealisationColumn { quantity: *summary_key("dynamic_factor"), value: |a| cell(Some(a.summary.dynamic_factor)) },
    RealisationColumn { quantity: *summary_key("first_taut_t_s"), value: |a| cell(a.summary.first_taut_t_s) },
    RealisationColumn { quantity: *summary_key("lift_off_t_s"), value: |a| cell(a.summary.lift_off_t_s) },
    RealisationColumn { quantity: *attempt_key("re_hits"), value: |a| a.re_hits.to_string() },
    RealisationColumn {
        quantity: *attempt_key("slack_after_lift_off"),
        value: |a| u8::from(a.slack_after_lift_off).to_string(),
    },
    RealisationColumn {
        quantity: *attempt_key("min_hook_load_after_lift_off_N"),
        value: |a| cell(a.min_hook_load_after_lift_off_N),
    },
    RealisationColumn { quantity: *summary_key("sa_stroke_max_m"), value: |a| cell(a.summary.sa_stroke_max_m) },
    RealisationColumn { quantity: *summary_key("sa_stroke_max_t_s"), value: |a| cell(a.summary.sa_stroke_max_t_s) },
    RealisationColumn {
        quantity: Quantity {
            name: "sa_bottomings",
            unit: "",
            description: "times the shock absorber bottomed out on its stop",
        },
        value: |a| a.summary.sa_bottoming_t_s.len().to_string(),
    },
    RealisationColumn { quantity: PEAKS[5], value: |a| cell(Some(a.summary.slew_bearing.tilting_moment_max_N_m)) },
    RealisationColumn { quantity: PEAKS[6], value: |a| cell(Some(a.summary.foot_pin.force_max_N)) },
    RealisationColumn { quantity: *attempt_key("hook_load_air_mean_N"), value: |a| cell(a.hook_load_air_mean_N) },
    RealisationColumn { quantity: *attempt_key("hook_load_air_std_N"), value: |a| cell(a.hook_load_air_std_N) },
    RealisationColumn {
        quantity: *attempt_key("hook_load_air_upcrossings"),
        value: |a| a.hook_load_air_upcrossings.to_string(),
    },
    RealisationColumn { quantity: *attempt_key("hook_load_mpm_N"), value: |a| cell(a.hook_load_mpm_N) },
    RealisationColumn {
        quantity: *attempt_key("min_hook_load_in_water_N"),
        value: |a| cell(a.min_hook_load_in_water_N),
    },
    RealisationColumn { quantity: *attempt_key("slack_in_water"), value: |a| u8::from(a.slack_in_water).to_string() },
];

/// `realisations.csv`: a header `seed`, [`REALISATION_COLUMNS`], `error`,
/// then one row per outcome, in their order; a failed attempt has its
/// message in `error` (double quotes as single) and the other cells empty.
pub fn realisations_csv(outcomes: &[Outcome]) -> String {
    use std::fmt::Write as _;
    let mut s = String::from("seed");
    for c in &REALISATION_COLUMNS {
        s.push(',');
        s.push_str(c.quantity.name);
    }
    s.push_str(",error\n");
    for o in outcomes {
        match o {
            Ok(a) => {
                let _ = write!(s, "{}", a.seed);
                for c in &REALISATION_COLUMNS {
                    s.push(',');
                    s.push_str(&(c.value)(a));
                }
                s.push_str(",\n");
            }
            Err((seed, e)) => {
                let _ = write!(s, "{seed}");
                s.push_str(&",".repeat(REALISATION_COLUMNS.len()));
                let _ = writeln!(s, ",\"{}\"", e.replace('"', "'"));
            }
        }
    }
    s
}

impl LiftStatistics {
    /// The statistics of `outcomes` at the percentiles `at`, with the
    /// hook load's exceedance of `capacity` (N) if given. Fractions are of
    /// the attempts that ran.
    pub fn of(outcomes: &[Outcome], at: &[f64], capacity: Option<f64>) -> LiftStatistics {
        let ok: Vec<&LiftAttempt> = outcomes.iter().filter_map(|o| o.as_ref().ok()).collect();
        let failures: Vec<(u64, String)> = outcomes.iter().filter_map(|o| o.as_ref().err().cloned()).collect();
        let frac = |f: &dyn Fn(&LiftAttempt) -> bool| {
            if ok.is_empty() {
                f64::NAN
            } else {
                ok.iter().filter(|a| f(a)).count() as f64 / ok.len() as f64
            }
        };
        let names: Vec<&'static str> =
            ok.first().map(|a| peaks(a).into_iter().map(|p| p.0).collect()).unwrap_or_default();
        let peaks_stats = names
            .iter()
            .enumerate()
            .filter_map(|(k, name)| {
                let x: Vec<f64> = ok.iter().filter_map(|a| peaks(a)[k].1).collect();
                PeakStatistics::of(&x, at).map(|s| (name.to_string(), s))
            })
            .collect::<Vec<_>>();
        let hook: Vec<f64> = ok.iter().map(|a| a.summary.hook_load_max_N).collect();
        let gumbel = Gumbel::fit_max_likelihood(&hook);
        LiftStatistics {
            attempts: outcomes.len(),
            failed: failures.len(),
            failures,
            peaks: peaks_stats,
            re_hit_probability: frac(&|a| a.re_hits > 0),
            slack_after_lift_off_probability: frac(&|a| a.slack_after_lift_off),
            no_lift_off_probability: frac(&|a| a.summary.lift_off_t_s.is_none()),
            slack_in_water_probability: frac(&|a| a.slack_in_water),
            capacity_N: capacity,
            capacity_exceeded_probability: capacity.map(|c| frac(&|a| a.summary.hook_load_max_N > c)),
            capacity_exceeded_probability_gumbel: capacity.and_then(|c| gumbel.map(|g| 1.0 - g.cdf(c))),
        }
    }
}
