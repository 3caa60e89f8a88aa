//! The sea tab's worker threads ([`crate::jobs::Job`]): lift attempts over
//! realisations of the sea state, and the standards' figures of the case.

use super::*;

/// The realisations' results.
#[derive(Debug, Clone)]
pub struct Realisations {
    /// The scenario whose sea state was realised.
    pub scenario: Scenario,
    /// Attempts asked for.
    pub requested: usize,
    /// The attempts finished, in seed order.
    pub outcomes: Vec<Outcome>,
    /// Whether the set was cancelled (the outcomes are those finished).
    pub cancelled: bool,
    /// Why no attempt could run (the crane could not be built).
    pub error: Option<String>,
    /// Wall time, s.
    pub wall_s: f64,
}

impl Realisations {
    /// Realisations of `scenario` of which none ran, for `error`.
    pub fn failed(scenario: Scenario, requested: usize, error: String) -> Realisations {
        Realisations { scenario, requested, outcomes: Vec::new(), cancelled: false, error: Some(error), wall_s: 0.0 }
    }

    /// The statistics of the attempts, the hook load against `capacity`
    /// (N) if given.
    pub fn statistics(&self, capacity: Option<f64>) -> LiftStatistics {
        LiftStatistics::of(&self.outcomes, &PERCENTILES, capacity)
    }

    /// The peak hook loads of the attempts that ran, N, ascending.
    pub fn sorted_hook_loads(&self) -> Vec<f64> {
        let mut x: Vec<f64> =
            self.outcomes.iter().filter_map(|o| o.as_ref().ok()).map(|a| a.summary.hook_load_max_N).collect();
        x.sort_by(f64::total_cmp);
        x
    }
}

/// Realisations being run on their thread.
pub struct RealisationsJob {
    /// Attempts asked for.
    pub n: usize,
    scenario: Scenario,
    job: Job<Realisations>,
}

impl RealisationsJob {
    /// Starts `n` attempts of `scenario` on a new thread (the attempts on
    /// rayon's pool); `waker` is woken after each attempt and at the end.
    /// The error says that no thread could be made.
    pub fn start(scenario: Scenario, n: usize, waker: &Waker) -> Result<RealisationsJob, String> {
        let copy = scenario.clone();
        let job = Job::spawn("realisations", waker, move |w: &Worker<()>| {
            let started = Instant::now();
            let (outcomes, error) = match lifts::attempts(&copy, n, w.cancel_token(), &|k| w.count_to(k)) {
                Ok(o) => (o, None),
                Err(e) => (Vec::new(), Some(e.to_string())),
            };
            Realisations {
                cancelled: w.is_cancelled(),
                scenario: copy,
                requested: n,
                outcomes,
                error,
                wall_s: started.elapsed().as_secs_f64(),
            }
        })?;
        Ok(RealisationsJob { n, scenario, job })
    }

    /// The results, once the attempts have ended.
    pub fn finished(&mut self) -> Option<Realisations> {
        let (scenario, n) = (&self.scenario, self.n);
        self.job.finished(|e| Realisations::failed(scenario.clone(), n, e))
    }

    /// Attempts finished so far.
    pub fn done(&self) -> usize {
        self.job.done()
    }

    /// Asks the attempts to stop (each within one integration step).
    pub fn cancel(&self) {
        self.job.cancel();
    }

    /// Whether Cancel was pressed.
    pub fn is_cancelled(&self) -> bool {
        self.job.is_cancelled()
    }
}

/// The standards' figures of one case at its sea state's Hs
/// (`standards::report`), computed on a worker thread.
#[derive(Debug, Clone)]
pub struct CaseStandards {
    /// The scenario they are of.
    pub scenario: Scenario,
    /// The report, or the library's reason why there is none.
    pub report: Result<StandardsReport, String>,
    /// The time the report took on its thread.
    pub took: Duration,
}

impl CaseStandards {
    /// The figures of `scenario` at its sea state's Hs (`standards::report`;
    /// an error without a sea state).
    pub fn compute(scenario: &Scenario) -> CaseStandards {
        let started = Instant::now();
        let report = match &scenario.case.sea {
            Some(sea) => standards::report(scenario, sea.state.hs).map_err(|e| e.to_string()),
            None => Err("the case has no sea state ([sea]), so no significant wave height".to_owned()),
        };
        CaseStandards { scenario: scenario.clone(), report, took: started.elapsed() }
    }
}

/// The standards' figures being computed on their thread.
pub(super) struct StandardsJob {
    scenario: Scenario,
    job: Job<CaseStandards>,
}

impl StandardsJob {
    /// Computes [`CaseStandards::compute`] of `scenario` on a new thread;
    /// `waker` is woken when it is done.
    pub(super) fn start(scenario: Scenario, waker: &Waker) -> Result<StandardsJob, String> {
        let copy = scenario.clone();
        let job = Job::spawn("standards", waker, move |_: &Worker<()>| CaseStandards::compute(&copy))
            .map_err(|e| format!("the standards' figures could not be computed: {e}"))?;
        Ok(StandardsJob { scenario, job })
    }

    /// The figures, once computed.
    pub(super) fn finished(&mut self) -> Option<CaseStandards> {
        let of = &self.scenario;
        self.job.finished(|e| CaseStandards { scenario: of.clone(), report: Err(e), took: Duration::ZERO })
    }
}
