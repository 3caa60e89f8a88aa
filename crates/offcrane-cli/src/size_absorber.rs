//! `offcrane size-absorber`: the shock absorber parameters that minimise
//! the hoist rope's peak with the stroke within its margin.

use std::path::PathBuf;
use std::sync::atomic::AtomicUsize;
use std::time::Instant;

use clap::Args;
use offcrane::design::sizing::{
    parse_ranges, size_absorber, trade_off, with_parameters, Evaluation, Parameter, Sizing,
};
use offcrane::design::{chart_point, Statistic};
use offcrane::output;
use offcrane::simulate::CancelToken;
use offcrane::sweep::{expand, Axis, Cranes};
use offcrane_plot::{Figure, Marker, Panel, Series};

use crate::loadchart::statistic;
use crate::Failure;

/// The files written into `--out`.
pub const SIZING_OUTPUTS: [&str; 5] =
    ["sizing.json", "evaluations.csv", "trade-off.csv", "trade-off.png", "trade-off.svg"];

/// `offcrane size-absorber`.
#[derive(Debug, Args)]
pub struct SizeAbsorberArgs {
    /// The case file: its crane and lift (shock absorber working).
    pub scenario: PathBuf,
    /// The parameters to search and their bounds:
    /// s1_N=LO..HI (precharge S₁, N; S₂ keeps its ratio to S₁),
    /// d2_m=LO..HI (end of the working stroke Δ₂, m),
    /// damping=LO..HI (N·s/m), comma-separated.
    #[arg(long, value_name = "NAME=LO..HI,…", required = true)]
    pub vary: String,
    /// The significant wave height, m (sea.hs_m; default: the case's).
    #[arg(long, value_name = "M", allow_hyphen_values = true)]
    pub hs: Option<f64>,
    /// The peak period, s (sea.tp_s; default: the case's).
    #[arg(long, value_name = "S", allow_hyphen_values = true)]
    pub tp: Option<f64>,
    /// Lift attempts per parameter set (1 for a case without a sea).
    #[arg(long, value_name = "N", allow_hyphen_values = true)]
    pub realisations: Option<i64>,
    /// The statistic of the peaks over the attempts: max, pNN or gumbel.
    #[arg(long, value_name = "STAT", default_value = "max")]
    pub statistic: String,
    /// Most optimiser iterations.
    #[arg(long, value_name = "N", default_value_t = 60, allow_hyphen_values = true)]
    pub max_iterations: i64,
    /// Points of the trade-off plot along the first parameter.
    #[arg(long, value_name = "N", default_value_t = 11, allow_hyphen_values = true)]
    pub trade_off_points: i64,
    /// Worker threads (default: all cores).
    #[arg(long, value_name = "N", allow_hyphen_values = true)]
    pub threads: Option<i64>,
    /// The folder of sizing.json, evaluations.csv and the trade-off plot.
    #[arg(long, value_name = "DIR", default_value = "out/size-absorber")]
    pub out: PathBuf,
    /// No report.
    #[arg(long, short)]
    pub quiet: bool,
}

fn unit_scale(p: Parameter) -> (f64, &'static str) {
    match p {
        Parameter::S1 => (1e-3, "kN"),
        Parameter::Delta2 => (1.0, "m"),
        Parameter::Damping => (1e-3, "kN·s/m"),
    }
}

fn evaluations_csv(s: &Sizing) -> String {
    let mut out: String = s.ranges.iter().map(|r| format!("{},", r.parameter.name())).collect();
    out.push_str("hoist_peak_N,stroke_m,stroke_limit_m,objective_N,error\n");
    for e in &s.evaluations {
        out.push_str(&row(e));
    }
    out
}

fn row(e: &Evaluation) -> String {
    let c = |v: Option<f64>| v.map(|v| v.to_string()).unwrap_or_default();
    let mut out: String = e.x.iter().map(|v| format!("{v},")).collect();
    out.push_str(&format!(
        "{},{},{},{},{}\n",
        c(e.hoist_peak_N),
        c(e.stroke_m),
        e.stroke_limit_m,
        c(Some(e.objective).filter(|v| v.is_finite())),
        e.error.as_ref().map(|m| format!("\"{}\"", m.replace('"', "'"))).unwrap_or_default()
    ));
    out
}

/// Peak and stroke against the first parameter, the optimum and the
/// scenario's own absorber marked.
fn trade_off_figure(s: &Sizing, line: &[Evaluation], stat: Statistic) -> Figure {
    let p0 = s.ranges[0].parameter;
    let (scale, unit) = unit_scale(p0);
    let xlabel = format!("{} [{unit}]", p0.name());
    let mut fig = Figure::new(format!(
        "Shock absorber trade-off along {} ({} of the attempts; others at the optimum)",
        p0.name(),
        stat.name()
    ));
    fig.columns = 2;
    let ok: Vec<&Evaluation> = line.iter().filter(|e| e.hoist_peak_N.is_some()).collect();
    let xs: Vec<f64> = ok.iter().map(|e| e.x[0] * scale).collect();
    let mut peak = Panel::new("Hoist rope peak tension", xlabel.clone(), "hoist rope peak [kN]");
    peak.series.push(Series::new(
        "scan",
        xs.clone(),
        ok.iter().map(|e| e.hoist_peak_N.unwrap_or(f64::NAN) / 1e3).collect(),
    ));
    let mut stroke = Panel::new("Shock absorber peak stroke", xlabel, "peak stroke [m]");
    stroke.series.push(Series::new("scan", xs.clone(), ok.iter().map(|e| e.stroke_m.unwrap_or(f64::NAN)).collect()));
    if let (Some(a), Some(b)) = (xs.first(), xs.last()) {
        let limit = s.optimum.stroke_limit_m;
        stroke.series.push(Series::new("limit Δmax − Δsafe", vec![*a, *b], vec![limit, limit]));
    }
    for (label, e, m) in [("optimum", &s.optimum, Marker::Circle), ("scenario's absorber", &s.original, Marker::Cross)]
    {
        if let (Some(h), Some(st)) = (e.hoist_peak_N, e.stroke_m) {
            peak.series.push(Series::markers(label, vec![e.x[0] * scale], vec![h / 1e3], m));
            stroke.series.push(Series::markers(label, vec![e.x[0] * scale], vec![st], m));
        }
    }
    fig.push_panel(peak);
    fig.push_panel(stroke);
    fig.height = Figure::default_height(fig.rows());
    fig
}

/// `offcrane size-absorber SCENARIO --vary …`.
pub fn execute(a: SizeAbsorberArgs, cancel: &CancelToken) -> Result<(), Failure> {
    let ranges = parse_ranges(&a.vary).map_err(|e| Failure::input(format!("--vary: {e}")))?;
    if !(1..=1000).contains(&a.max_iterations) {
        return Err(Failure::input(format!(
            "--max-iterations: must be a whole number from 1 to 1000, got {}",
            a.max_iterations
        )));
    }
    if !(2..=201).contains(&a.trade_off_points) {
        return Err(Failure::input(format!(
            "--trade-off-points: must be a whole number from 2 to 201, got {}",
            a.trade_off_points
        )));
    }
    for (flag, v) in [("--hs", a.hs), ("--tp", a.tp)] {
        if let Some(v) = v.filter(|v| !(v.is_finite() && *v >= 0.0)) {
            return Err(Failure::input(format!("{flag}: must be a number ≥ 0, got {v}")));
        }
    }
    let mut axes = Vec::new();
    for (key, v) in [("sea.hs_m", a.hs), ("sea.tp_s", a.tp)] {
        if let Some(v) = v {
            axes.push(Axis { key: key.into(), values: vec![toml::Value::Float(v)] });
        }
    }
    let case = expand(&a.scenario, &axes).map_err(|e| Failure::input(e.to_string()))?.remove(0);
    let sc = case.scenario;
    let default_n = if sc.case.sea.is_some() { 20 } else { 1 };
    let (n, stat) = statistic(a.realisations.unwrap_or(default_n), &a.statistic)?;
    if sc.case.sea.is_none() && n > 1 {
        return Err(Failure::input("--realisations: the case has no [sea]: its realisations would all be one run"));
    }
    // Every bound must make a valid absorber: refused before the search.
    let own: Vec<f64> = ranges.iter().map(|r| r.parameter.get(&sc)).collect();
    for (i, r) in ranges.iter().enumerate() {
        for v in [r.lo, r.hi] {
            let mut x = own.clone();
            x[i] = v;
            with_parameters(&sc, &ranges, &x)
                .map_err(|e| Failure::input(format!("--vary {}={v}: {e}", r.parameter.name())))?;
        }
    }
    let threads = crate::sweep::threads(a.threads)?;
    output::prepare_folder(&a.out, &SIZING_OUTPUTS).map_err(Failure::output_folder)?;
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .map_err(|e| Failure { message: format!("--threads: {e}"), code: 1 })?;
    let started = Instant::now();
    let sizing = pool
        .install(|| size_absorber(&sc, &ranges, n, stat, a.max_iterations as u64, cancel))
        .map_err(|e| Failure { message: format!("{}: {e}", a.scenario.display()), code: 1 })?;
    let line =
        pool.install(|| trade_off(&sc, &ranges, &sizing.optimum.x, a.trade_off_points as usize, n, stat, cancel));
    // The SWL at the case's radius and sea with each absorber, if the crane
    // has a capacity.
    let swl = |x: &[f64]| -> Option<f64> {
        let s = with_parameters(&sc, &ranges, x).ok()?;
        let cranes = Cranes::default();
        pool.install(|| chart_point(&s, n, stat, &cranes, cancel, &AtomicUsize::new(0))).ok().map(|p| p.swl_kg)
    };
    let (swl_own, swl_opt) =
        if sc.crane.capacity.is_some() { (swl(&sizing.original.x), swl(&sizing.optimum.x)) } else { (None, None) };
    if cancel.is_cancelled() {
        return Err(Failure {
            message: format!("{}: interrupted; no result files written", a.scenario.display()),
            code: 130,
        });
    }
    offcrane_plot::write_figure(&trade_off_figure(&sizing, &line, stat), &a.out.join("trade-off"))?;
    let mut tl: String = sizing.ranges.iter().map(|r| format!("{},", r.parameter.name())).collect();
    tl.push_str("hoist_peak_N,stroke_m,stroke_limit_m,objective_N,error\n");
    for e in &line {
        tl.push_str(&row(e));
    }
    output::write_file(&a.out.join(SIZING_OUTPUTS[2]), tl.as_bytes()).map_err(offcrane::Error::from)?;
    output::write_file(&a.out.join(SIZING_OUTPUTS[1]), evaluations_csv(&sizing).as_bytes())
        .map_err(offcrane::Error::from)?;
    let json = serde_json::json!({
        "scenario": a.scenario.display().to_string(),
        "statistic": stat.name(),
        "realisations": n,
        "method": sizing.method,
        "ranges": sizing.ranges,
        "original": sizing.original,
        "optimum": sizing.optimum,
        "evaluations": sizing.evaluations.len(),
        "swl_original_kg": swl_own,
        "swl_optimum_kg": swl_opt,
        "swl_gained_kg": swl_own.zip(swl_opt).map(|(a, b)| b - a),
    });
    let text = serde_json::to_string_pretty(&json).map_err(|e| Failure { message: e.to_string(), code: 1 })?;
    output::write_file(&a.out.join(SIZING_OUTPUTS[0]), (text + "\n").as_bytes()).map_err(offcrane::Error::from)?;
    if !a.quiet {
        let show = |label: &str, e: &Evaluation| {
            let params: Vec<String> = sizing
                .ranges
                .iter()
                .zip(&e.x)
                .map(|(r, v)| {
                    let (s, u) = unit_scale(r.parameter);
                    format!("{} = {:.4} {u}", r.parameter.name(), v * s)
                })
                .collect();
            println!(
                "{label:<22} {}: hoist rope peak {} kN, stroke {} m (limit {} m)",
                params.join(", "),
                e.hoist_peak_N.map(|h| format!("{:.2}", h / 1e3)).unwrap_or_else(|| "–".into()),
                e.stroke_m.map(|s| format!("{s:.3}")).unwrap_or_else(|| "–".into()),
                e.stroke_limit_m
            );
        };
        show("scenario's absorber", &sizing.original);
        show("optimum", &sizing.optimum);
        if let (Some(o), Some(p)) = (swl_own, swl_opt) {
            println!("SWL at the case's radius and sea: {:.1} t → {:.1} t ({:+.1} t)", o / 1e3, p / 1e3, (p - o) / 1e3);
        }
        println!(
            "{} parameter sets ({}) of {n} attempts each in {:.1} s; wrote {} in {}",
            sizing.evaluations.len(),
            sizing.method,
            started.elapsed().as_secs_f64(),
            SIZING_OUTPUTS.join(", "),
            a.out.display()
        );
    }
    Ok(())
}
