//! `offcrane run --realisations N`: lift attempts in N realisations of a
//! case's sea state, and their statistics.

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use offcrane::description::Scenario;
use offcrane::output;
use offcrane::simulate::CancelToken;
use offcrane::studies::lifts::{attempts, realisations_csv, GumbelFit, LiftStatistics, PeakStatistics, PERCENTILES};
use offcrane::studies::statistics::{plotting_position, reduced_variate, Gumbel};
use offcrane_plot::{Figure, Marker, Panel, Series};

use crate::figures::short_name;
use crate::run_args::{apply_overrides_keeping, run_folder_files, sea_standards, RunArgs, REALISATION_OUTPUTS};
use crate::Failure;

/// Most attempts in one command.
const MAX_REALISATIONS: i64 = 1_000_000;

/// The Gumbel probability plot of the peak hook loads: the sorted maxima
/// against the reduced variate −ln(−ln(i/(n + 1))), with the two fits'
/// straight lines, and the empirical distribution against the fits'.
fn gumbel_figure(sc: &Scenario, x: &[f64], stats: &PeakStatistics) -> Figure {
    // The peaks in their key's unit (kN).
    let hook = offcrane::studies::lifts::peak("hook_load_max_N").expect("a peak of the statistics").shown();
    let mut sorted: Vec<f64> = x.iter().map(|&v| hook.value(v)).collect();
    sorted.sort_by(f64::total_cmp);
    let n = sorted.len();
    let pos: Vec<f64> = (1..=n).map(|i| plotting_position(i, n)).collect();
    let reduced: Vec<f64> = pos.iter().map(|&p| reduced_variate(p)).collect();
    let mut fig = Figure::new(format!(
        "Peak hook load over {n} realisations of {} ({})",
        short_name(&sc.case.name),
        if sc.case.shock_absorber { "shock absorber working" } else { "shock absorber locked" }
    ));
    fig.columns = 2;
    let mut pp = Panel::new("Gumbel probability plot", hook.label("peak hook load"), "reduced variate -ln(-ln F)");
    // The observed maxima as markers; the fits below as lines.
    pp.series.push(Series::markers("realisations (F = i/(n+1))", sorted.clone(), reduced, Marker::Circle));
    let mut cdf =
        Panel::new("Distribution of the peaks", hook.label("peak hook load"), "probability of non-exceedance F");
    cdf.series.push(Series::new("empirical", sorted.clone(), pos.clone()));
    // The fits of the statistics, not fitted again.
    let fit = |f: &Option<GumbelFit>| f.as_ref().map(|f| Gumbel { location: f.location, scale: f.scale });
    for (label, g) in [
        ("Gumbel, moments", fit(&stats.gumbel_moments)),
        ("Gumbel, max. likelihood", fit(&stats.gumbel_max_likelihood)),
    ] {
        let Some(g) = g else { continue };
        let (lo, hi) = (sorted[0], sorted[n - 1]);
        let xs: Vec<f64> = (0..=50).map(|i| lo + (hi - lo) * i as f64 / 50.0).collect();
        // Back to the fit's unit (N): the inverse of the scale shown.
        let si = |v: f64| v * hook.scale.recip();
        let red: Vec<f64> = xs.iter().map(|&v| (si(v) - g.location) / g.scale).collect();
        pp.series.push(Series::new(label, xs.clone(), red));
        cdf.series.push(Series::new(label, xs.clone(), xs.iter().map(|&v| g.cdf(si(v))).collect()));
    }
    fig.push_panel(pp);
    fig.push_panel(cdf);
    fig.height = Figure::default_height(fig.rows());
    fig
}

/// The command a folder of lift statistics names in its `run.json`.
pub const REALISATIONS_COMMAND: &str = "run --realisations";

/// `offcrane run SCENARIO --realisations N`.
pub fn execute(mut sc: Scenario, a: &RunArgs, cancel: &CancelToken, mut warnings: Vec<String>) -> Result<(), Failure> {
    let Some(n) = a.realisations else {
        let flag = if a.capacity.is_some() {
            "--capacity-N"
        } else if a.threads.is_some() {
            "--threads"
        } else {
            "--percentiles"
        };
        return Err(Failure::input(format!("{flag}: only with --realisations N")));
    };
    if !(1..=MAX_REALISATIONS).contains(&n) {
        return Err(Failure::input(format!(
            "--realisations: must be a whole number from 1 to {MAX_REALISATIONS}, got {n}"
        )));
    }
    if sc.case.sea.is_none() {
        return Err(Failure::input(format!(
            "{}: --realisations needs a [sea] table in the case (each realisation is one seed of its sea state)",
            a.scenario.display()
        )));
    }
    if let Some(c) = a.capacity.filter(|c| !(c.is_finite() && *c > 0.0)) {
        return Err(Failure::input(format!("--capacity-N: must be a positive number of newtons, got {c}")));
    }
    let percentiles = a.percentiles.clone().unwrap_or_else(|| PERCENTILES.to_vec());
    if let Some(p) = percentiles.iter().find(|p| !(p.is_finite() && **p > 0.0 && **p < 100.0)) {
        return Err(Failure::input(format!("--percentiles: each must lie strictly between 0 and 100, got {p}")));
    }
    let threads = match a.threads {
        Some(t) if !(1..=1024).contains(&t) => {
            return Err(Failure::input(format!("--threads: must be a whole number from 1 to 1024, got {t}")))
        }
        Some(t) => t as usize,
        None => 0,
    };
    // Realisations keep no time series: --no-timeseries changes nothing.
    apply_overrides_keeping(&mut sc, a, false)?;
    output::prepare_folder(&a.out, &run_folder_files()).map_err(Failure::output_folder)?;
    let n = n as usize;
    let bar = (!a.quiet).then(|| {
        let b = ProgressBar::with_draw_target(Some(n as u64), ProgressDrawTarget::stderr());
        b.set_style(
            ProgressStyle::with_template("{prefix} [{bar:40}] {pos}/{len} realisations ({elapsed}, ETA {eta})")
                .unwrap_or_else(|_| ProgressStyle::default_bar())
                .progress_chars("=> "),
        );
        b.set_prefix(short_name(&sc.case.name));
        b
    });
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .map_err(|e| Failure { message: format!("--threads: {e}"), code: 1 })?;
    let outcomes = pool
        .install(|| {
            attempts(&sc, n, cancel, &|done| {
                if let Some(b) = &bar {
                    b.set_position(done as u64);
                }
            })
        })
        .map_err(|e| Failure::of_case(&a.scenario, e))?;
    if let Some(b) = &bar {
        b.finish_and_clear();
    }
    if cancel.is_cancelled() {
        return Err(Failure {
            message: format!(
                "{}: interrupted after {} of {n} realisations; no result files written",
                a.scenario.display(),
                outcomes.len()
            ),
            code: 130,
        });
    }
    let stats = LiftStatistics::of(&outcomes, &percentiles, a.capacity);
    let hook: Vec<f64> = outcomes.iter().filter_map(|o| o.as_ref().ok()).map(|x| x.summary.hook_load_max_N).collect();
    let hook_stats = stats.peaks.iter().find(|p| p.0 == "hook_load_max_N").map(|p| &p.1);
    if let (true, Some(hs)) = (hook.len() >= 2, hook_stats) {
        offcrane_plot::write_figure(&gumbel_figure(&sc, &hook, hs), &a.out.join("gumbel"))?;
    }
    output::write_file(&a.out.join(REALISATION_OUTPUTS[0]), realisations_csv(&outcomes).as_bytes())
        .map_err(offcrane::Error::from)?;
    // The statistics, then the standards' factors at the sea state's Hs
    // with the mean simulated dynamic factor beside them.
    let failed = |e: serde_json::Error| Failure { message: format!("statistics.json: {e}"), code: 1 };
    let standards = sea_standards(&sc, a.quiet, &mut warnings).map(|mut rep| {
        rep.simulated_dynamic_factor = stats.peaks.iter().find(|p| p.0 == "dynamic_factor").map(|p| p.1.mean);
        rep
    });
    // Written straight from the structs, so that the keys keep the order
    // of `STATISTICS_KEYS` (a `serde_json::Value` would sort them).
    #[derive(serde::Serialize)]
    struct StatisticsFile<'a> {
        #[serde(flatten)]
        statistics: &'a LiftStatistics,
        #[serde(skip_serializing_if = "Option::is_none")]
        standards: Option<offcrane::studies::standards::StandardsReport>,
    }
    let json = serde_json::to_string_pretty(&StatisticsFile { statistics: &stats, standards }).map_err(failed)?;
    // What made the folder and the scenario resolved, then the statistics:
    // their presence marks a complete set.
    let (arguments, program) = (std::env::args().collect(), crate::report::program());
    offcrane_report::record(&a.out, REALISATIONS_COMMAND, arguments, program, &sc, warnings)
        .map_err(offcrane::Error::from)?;
    output::write_file(&a.out.join(REALISATION_OUTPUTS[1]), (json + "\n").as_bytes()).map_err(offcrane::Error::from)?;
    if a.report {
        crate::report::write(&a.out, &a.out.join(crate::report::FILE))?;
    }
    if !a.quiet {
        print_statistics(&sc, &stats, &a.out);
    }
    Ok(())
}

fn print_statistics(sc: &Scenario, s: &LiftStatistics, dir: &std::path::Path) {
    println!(
        "{}: {} realisations ({} failed), shock absorber {}",
        short_name(&sc.case.name),
        s.attempts,
        s.failed,
        if sc.case.shock_absorber { "working" } else { "locked" }
    );
    // Each peak in the unit the library's peak table shows it in (kN,
    // kN·m, m), to 4 significant figures, its columns aligned.
    let figure = |shown: &offcrane::results::Shown, v: f64| shown.format_significant(v, 4);
    for (name, p) in &s.peaks {
        let shown = offcrane::studies::lifts::peak(name).map_or(offcrane::results::Shown::for_unit(""), |q| q.shown());
        let unit = if shown.unit == "–" { String::new() } else { format!(" ({})", shown.unit) };
        let label = format!("{name}{unit}");
        let q: String = p.percentiles.iter().map(|(k, v)| format!("  {k} {:>9}", figure(&shown, *v))).collect();
        println!(
            "  {label:<44} mean {:>9}  std {:>9}{q}  max {:>9}",
            figure(&shown, p.mean),
            figure(&shown, p.std_dev),
            figure(&shown, p.max)
        );
    }
    println!("  {:<44} {:.3}", "probability of a re-hit", s.re_hit_probability);
    println!("  {:<44} {:.3}", "probability of a slack rope after lift-off", s.slack_after_lift_off_probability);
    if sc.case.load.hydro.is_some() {
        println!("  {:<44} {:.3}", "probability of a slack rope in the water", s.slack_in_water_probability);
    }
    if let (Some(c), Some(p)) = (s.capacity_N, s.capacity_exceeded_probability) {
        let capacity = offcrane::results::keys::get(offcrane::studies::lifts::STATISTICS_KEYS, "capacity_N").shown();
        println!(
            "  {:<44} observed {p:.3}, Gumbel {:.3}",
            format!("P(hook load > {:.1} {})", capacity.value(c), capacity.unit),
            s.capacity_exceeded_probability_gumbel.unwrap_or(f64::NAN)
        );
    }
    println!("  written realisations.csv, statistics.json, gumbel.png/.svg in {}", dir.display());
}

#[cfg(test)]
mod tests {
    use super::*;
    use offcrane_plot::Style;

    /// The Gumbel probability plot draws the observed maxima as markers at
    /// (sorted peak, reduced variate), and the two fits as lines.
    #[test]
    fn the_probability_plot_marks_the_maxima_and_draws_the_fits() {
        let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples/lc5-sea.toml");
        let sc = offcrane::load_scenario(&path).unwrap().scenario;
        let peaks = [231e3, 212e3, 250e3, 219e3, 240e3];
        let stats = PeakStatistics::of(&peaks, &PERCENTILES).unwrap();
        let fig = gumbel_figure(&sc, &peaks, &stats);
        let pp = &fig.panels[0];
        let observed = &pp.series[0];
        assert_eq!(observed.style, Style::Markers(Marker::Circle));
        assert_eq!(observed.x, [212.0, 219.0, 231.0, 240.0, 250.0]);
        let reduced: Vec<f64> = (1..=5).map(|i| -(-(i as f64 / 6.0).ln()).ln()).collect();
        assert_eq!(observed.y, reduced);
        let fits: Vec<&Series> = pp.series[1..].iter().collect();
        assert_eq!(fits.len(), 2, "both fits");
        assert!(fits.iter().all(|s| s.style == Style::Line && s.x.len() > 2));
        // The fits are the statistics' own: y = (x − μ)/β.
        let ml = stats.gumbel_max_likelihood.as_ref().unwrap();
        let (x, y) = (fits[1].x[7], fits[1].y[7]);
        assert!((y - (x * 1e3 - ml.location) / ml.scale).abs() < 1e-9, "{x} {y}");
        // The distribution panel's lines are unchanged.
        assert!(fig.panels[1].series.iter().all(|s| s.style == Style::Line));
        let dir = std::env::temp_dir().join(format!("offcrane-gumbel-{}", std::process::id()));
        offcrane_plot::write_figure(&fig, &dir.join("gumbel")).unwrap();
        let _ = std::fs::remove_dir_all(&dir);
    }
}
