//! `offcrane loadchart`: the largest load per radius and sea state, with
//! and without the shock absorber, beside the standard's chart.

use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::{Duration, Instant};

use clap::Args;
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use offcrane::design::{load_chart, ChartRow, DesignError, Statistic};
use offcrane::output;
use offcrane::simulate::CancelToken;
use offcrane_plot::{Figure, Marker, Panel, Series};

use crate::Failure;

/// The files written into `--out`.
pub const LOADCHART_OUTPUTS: [&str; 3] = ["loadchart.csv", "loadchart.png", "loadchart.svg"];

/// `offcrane loadchart`.
#[derive(Debug, Args)]
pub struct LoadchartArgs {
    /// The case file: its crane (with [capacity]), load case and sea state
    /// ([sea]); the load's mass is what the chart finds.
    pub scenario: PathBuf,
    /// Working radii, m (boom.radius_m of each chart point).
    #[arg(long, value_name = "M,M,…", value_delimiter = ',', required = true, allow_hyphen_values = true)]
    pub radius: Vec<f64>,
    /// Significant wave heights, m (sea.hs_m).
    #[arg(long, value_name = "M,M,…", value_delimiter = ',', required = true, allow_hyphen_values = true)]
    pub hs: Vec<f64>,
    /// Peak periods, s (sea.tp_s; default: the case's own).
    #[arg(long, value_name = "S,S,…", value_delimiter = ',', allow_hyphen_values = true)]
    pub tp: Option<Vec<f64>>,
    /// How each lift is judged and run.
    #[command(flatten)]
    pub judge: JudgeArgs,
    /// The folder of loadchart.csv and loadchart.png/.svg.
    #[arg(long, value_name = "DIR", default_value = "out/loadchart")]
    pub out: PathBuf,
}

/// The flags of a command that judges lifts over their attempts.
#[derive(Debug, Args)]
pub struct JudgeArgs {
    /// Lift attempts per lift judged (seeds of the sea state from the
    /// case's seed).
    #[arg(long, value_name = "N", default_value_t = 20, allow_hyphen_values = true)]
    pub realisations: i64,
    /// The statistic of the peaks over the attempts: max, pNN (e.g. p90) or
    /// gumbel (the most probable largest peak).
    #[arg(long, value_name = "STAT", default_value = "max")]
    pub statistic: String,
    /// Worker threads (default: all cores).
    #[arg(long, value_name = "N", allow_hyphen_values = true)]
    pub threads: Option<i64>,
    /// No progress bar and no table.
    #[arg(long, short)]
    pub quiet: bool,
}

impl JudgeArgs {
    /// The realisations and statistic checked, and a pool of the threads.
    pub fn checked(&self) -> Result<(usize, Statistic, rayon::ThreadPool), Failure> {
        let (n, stat) = statistic(self.realisations, &self.statistic)?;
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(crate::sweep::threads(self.threads)?)
            .build()
            .map_err(|e| Failure { message: format!("--threads: {e}"), code: 1 })?;
        Ok((n, stat, pool))
    }
}

/// Checks a list of positive values of `flag`.
pub fn positive(flag: &str, v: &[f64]) -> Result<(), Failure> {
    if v.is_empty() {
        return Err(Failure::input(format!("{flag}: give at least one value")));
    }
    if let Some(x) = v.iter().find(|x| !(x.is_finite() && **x > 0.0)) {
        return Err(Failure::input(format!("{flag}: each value must be a positive number, got {x}")));
    }
    Ok(())
}

/// Checks `--realisations` and `--statistic`.
pub fn statistic(realisations: i64, stat: &str) -> Result<(usize, Statistic), Failure> {
    if !(1..=100_000).contains(&realisations) {
        return Err(Failure::input(format!(
            "--realisations: must be a whole number from 1 to 100000, got {realisations}"
        )));
    }
    let s = Statistic::parse(stat).map_err(|e| Failure::input(format!("--statistic: {e}")))?;
    if s == Statistic::Gumbel && realisations < 2 {
        return Err(Failure::input("--statistic gumbel: needs --realisations 2 or more"));
    }
    Ok((realisations as usize, s))
}

/// A bar over `total` runs, shown on stderr unless `quiet`, fed from
/// `counter` by a thread until the work ends.
pub fn run_with_bar<T: Send>(total: usize, quiet: bool, counter: &AtomicUsize, work: impl FnOnce() -> T + Send) -> T {
    let bar = (!quiet).then(|| {
        let b = ProgressBar::with_draw_target(Some(total as u64), ProgressDrawTarget::stderr());
        b.set_style(
            ProgressStyle::with_template("[{bar:40}] {pos}/~{len} runs ({elapsed}, ETA {eta})")
                .unwrap_or_else(|_| ProgressStyle::default_bar())
                .progress_chars("=> "),
        );
        b
    });
    let done = std::sync::atomic::AtomicBool::new(false);
    std::thread::scope(|s| {
        if let Some(b) = &bar {
            s.spawn(|| {
                while !done.load(Ordering::Relaxed) {
                    let n = counter.load(Ordering::Relaxed) as u64;
                    b.set_length(b.length().unwrap_or(0).max(n));
                    b.set_position(n);
                    std::thread::sleep(Duration::from_millis(100));
                }
            });
        }
        let out = work();
        done.store(true, Ordering::Relaxed);
        if let Some(b) = &bar {
            b.finish_and_clear();
        }
        out
    })
}

fn cell(x: Option<f64>) -> String {
    x.filter(|v| v.is_finite()).map(|v| format!("{v}")).unwrap_or_default()
}

/// loadchart.csv: one row per radius, Hs, Tp and shock absorber state.
pub fn chart_csv(rows: &[Result<ChartRow, DesignError>], statistic: Statistic) -> String {
    let mut s = String::from(
        "radius_m,hs_m,tp_s,shock_absorber,static_swl_kg,swl_kg,fails_at_kg,governing,governing_margin,\
         en13852_swl_kg,statistic,evaluations,error\n",
    );
    for r in rows {
        match r {
            Ok(r) => {
                let gov = r.point.above.as_ref().or(r.point.at_swl.as_ref()).and_then(|a| {
                    // The criterion that stops the load from rising: the one
                    // that fails just above, or the least margin at the top.
                    let failing = a.criteria.iter().filter(|c| !c.pass).min_by(|x, y| x.margin.total_cmp(&y.margin));
                    failing.or_else(|| a.governing()).map(|c| (c.name, c.margin))
                });
                let failure = r
                    .point
                    .above
                    .as_ref()
                    .and_then(|a| a.failure.as_ref())
                    .map(|(seed, m)| format!("seed {seed}: {m}"));
                s.push_str(&format!(
                    "{},{},{},{},{},{},{},{},{},{},{},{},{}\n",
                    r.radius_m,
                    r.hs_m,
                    cell(Some(r.tp_s)),
                    r.shock_absorber,
                    r.static_swl_kg,
                    r.point.swl_kg,
                    cell(r.point.fails_at_kg),
                    gov.map(|g| g.0).unwrap_or_default(),
                    cell(gov.map(|g| g.1)),
                    cell(r.standard_swl_kg),
                    statistic.name(),
                    r.point.evaluations,
                    failure.map(|f| format!("\"{}\"", f.replace('"', "'"))).unwrap_or_default(),
                ));
            }
            Err(e) => s.push_str(&format!(",,,,,,,,,,{},,\"{}\"\n", statistic.name(), e.to_string().replace('"', "'"))),
        }
    }
    s
}

/// SWL against Hs per radius: the simulated chart with the shock absorber
/// working and locked (lines), EN 13852-1's static SWL/ψ for both (markers)
/// and the static SWL.
pub fn chart_figure(rows: &[ChartRow], case: &str, statistic: Statistic, realisations: usize) -> Figure {
    let mut radii: Vec<f64> = rows.iter().map(|r| r.radius_m).collect();
    radii.sort_by(f64::total_cmp);
    radii.dedup_by(|a, b| (*a - *b).abs() < 1e-9);
    let mut fig = Figure::new(format!(
        "{case}: the largest load with the {} of {realisations} lift attempts within capacity",
        statistic.name()
    ));
    // One radius a row, its legend beside it.
    fig.columns = 1;
    for &r in &radii {
        let mut p =
            Panel::new(format!("working radius {r} m"), "significant wave height Hs [m]", "safe working load [t]");
        for (sa, label, std_label) in [
            (true, "simulated, shock absorber working", "EN 13852-1 SWL/ψ, working"),
            (false, "simulated, shock absorber locked", "EN 13852-1 SWL/ψ, locked"),
        ] {
            let mut pts: Vec<&ChartRow> =
                rows.iter().filter(|x| (x.radius_m - r).abs() < 1e-9 && x.shock_absorber == sa).collect();
            pts.sort_by(|a, b| a.hs_m.total_cmp(&b.hs_m));
            let hs: Vec<f64> = pts.iter().map(|x| x.hs_m).collect();
            p.series.push(Series::new(label, hs.clone(), pts.iter().map(|x| x.point.swl_kg / 1e3).collect()));
            let std: Vec<(f64, f64)> =
                pts.iter().filter_map(|x| x.standard_swl_kg.map(|m| (x.hs_m, m / 1e3))).collect();
            if !std.is_empty() {
                p.series.push(Series::markers(
                    std_label,
                    std.iter().map(|v| v.0).collect(),
                    std.iter().map(|v| v.1).collect(),
                    if sa { Marker::Circle } else { Marker::Cross },
                ));
            }
            if sa {
                if let (Some(first), Some(last)) = (hs.first(), hs.last()) {
                    let swl = pts[0].static_swl_kg / 1e3;
                    p.series.push(Series::new("static SWL", vec![*first, *last], vec![swl, swl]));
                }
            }
        }
        fig.push_panel(p);
    }
    fig.height = Figure::default_height(fig.rows());
    fig
}

/// `offcrane loadchart SCENARIO --radius … --hs … [--tp …]`.
pub fn execute(a: LoadchartArgs, cancel: &CancelToken) -> Result<(), Failure> {
    positive("--radius", &a.radius)?;
    let hs_ok = a.hs.iter().all(|h| h.is_finite() && *h >= 0.0) && !a.hs.is_empty();
    if !hs_ok {
        return Err(Failure::input("--hs: each value must be a number ≥ 0 (m)"));
    }
    if let Some(tp) = &a.tp {
        positive("--tp", tp)?;
    }
    let (n, stat, pool) = a.judge.checked()?;
    output::prepare_folder(&a.out, &LOADCHART_OUTPUTS).map_err(Failure::output_folder)?;
    let counter = AtomicUsize::new(0);
    let points = a.radius.len() * a.hs.len() * a.tp.as_ref().map_or(1, Vec::len) * 2;
    let started = Instant::now();
    // About eight bisection steps a point (0.5 % of a few tens of tonnes).
    let rows = run_with_bar(points * n * 8, a.judge.quiet, &counter, || {
        pool.install(|| load_chart(&a.scenario, &a.radius, &a.hs, a.tp.as_deref(), n, stat, cancel, &counter))
    })
    .map_err(|e| Failure::input(e.to_string()))?;
    if cancel.is_cancelled() {
        return Err(Failure {
            message: format!("{}: interrupted; no result files written", a.scenario.display()),
            code: 130,
        });
    }
    // A chart needs a capacity: the same refusal for every point.
    if let Some(Err(e @ (DesignError::NoCapacity(_) | DesignError::Radius(_)))) = rows.iter().find(|r| r.is_err()) {
        return Err(Failure::input(format!("{}: {e}", a.scenario.display())));
    }
    write(&a.out, &rows, stat, n, &a.scenario)?;
    if !a.judge.quiet {
        print_chart(&rows);
        println!(
            "{} lift attempts in {:.1} s; wrote {} in {}",
            counter.load(Ordering::Relaxed),
            started.elapsed().as_secs_f64(),
            LOADCHART_OUTPUTS.join(", "),
            a.out.display()
        );
    }
    Ok(())
}

fn write(
    out: &Path,
    rows: &[Result<ChartRow, DesignError>],
    stat: Statistic,
    n: usize,
    file: &Path,
) -> Result<(), Failure> {
    let ok: Vec<ChartRow> = rows.iter().filter_map(|r| r.as_ref().ok().cloned()).collect();
    let name =
        offcrane::load_scenario(file).map(|l| l.scenario.case.name).unwrap_or_else(|_| file.display().to_string());
    offcrane_plot::write_figure(&chart_figure(&ok, &name, stat, n), &out.join("loadchart"))?;
    output::write_file(&out.join(LOADCHART_OUTPUTS[0]), chart_csv(rows, stat).as_bytes())
        .map_err(offcrane::Error::from)?;
    Ok(())
}

fn print_chart(rows: &[Result<ChartRow, DesignError>]) {
    println!(
        "{:>8} {:>6} {:>6} {:>8} {:>10} {:>10} {:>10}  governs",
        "radius", "Hs", "Tp", "absorber", "static t", "SWL t", "EN t"
    );
    for r in rows {
        match r {
            Ok(r) => {
                let gov = r.point.above.as_ref().and_then(|a| a.criteria.iter().find(|c| !c.pass)).map(|c| c.name);
                println!(
                    "{:>8} {:>6} {:>6} {:>8} {:>10.1} {:>10.1} {:>10}  {}",
                    r.radius_m,
                    r.hs_m,
                    r.tp_s,
                    if r.shock_absorber { "working" } else { "locked" },
                    r.static_swl_kg / 1e3,
                    r.point.swl_kg / 1e3,
                    r.standard_swl_kg.map(|m| format!("{:.1}", m / 1e3)).unwrap_or_else(|| "–".into()),
                    gov.unwrap_or("static SWL")
                );
            }
            Err(e) => println!("  error: {e}"),
        }
    }
}
