//! `offcrane operability`: one lift over wave heights and periods, pass or
//! fail with the margin of each criterion.

use std::path::PathBuf;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::Instant;

use clap::Args;
use offcrane::design::{operability, DesignError, OperabilityCell, Statistic};
use offcrane::output;
use offcrane::simulate::CancelToken;
use offcrane_plot::{ColourScale, Figure, Heatmap};

use crate::loadchart::{positive, run_with_bar, JudgeArgs};
use crate::Failure;

/// The files written into `--out`.
pub const OPERABILITY_OUTPUTS: [&str; 3] = ["operability.csv", "operability.png", "operability.svg"];

/// `offcrane operability`.
#[derive(Debug, Args)]
pub struct OperabilityArgs {
    /// The case file: its crane (with [capacity]), its load and radius, and
    /// its sea state ([sea]), whose Hs and Tp the table varies.
    pub scenario: PathBuf,
    /// Significant wave heights, m (sea.hs_m).
    #[arg(long, value_name = "M,M,…", value_delimiter = ',', required = true, allow_hyphen_values = true)]
    pub hs: Vec<f64>,
    /// Peak periods, s (sea.tp_s).
    #[arg(long, value_name = "S,S,…", value_delimiter = ',', required = true, allow_hyphen_values = true)]
    pub tp: Vec<f64>,
    /// How each cell's lift is judged and run.
    #[command(flatten)]
    pub judge: JudgeArgs,
    /// The folder of operability.csv and operability.png/.svg.
    #[arg(long, value_name = "DIR", default_value = "out/operability")]
    pub out: PathBuf,
}

/// The criteria's names in a table's cells, in the first judged cell's order.
fn criteria(cells: &[Result<OperabilityCell, DesignError>]) -> Vec<&'static str> {
    cells
        .iter()
        .find_map(|c| c.as_ref().ok())
        .map(|c| c.assessment.criteria.iter().map(|k| k.name).collect())
        .unwrap_or_default()
}

/// operability.csv: one row per (Hs, Tp): pass, the governing criterion,
/// and each criterion's value, limit and margin.
pub fn operability_csv(cells: &[Result<OperabilityCell, DesignError>], stat: Statistic) -> String {
    let names = criteria(cells);
    let mut s = String::from("hs_m,tp_s,pass,governing,least_margin,statistic");
    for n in &names {
        s.push_str(&format!(",{n}.value,{n}.limit,{n}.margin"));
    }
    s.push_str(",error\n");
    for c in cells {
        match c {
            Ok(c) => {
                let a = &c.assessment;
                let gov = a.governing();
                s.push_str(&format!(
                    "{},{},{},{},{},{}",
                    c.hs_m,
                    c.tp_s,
                    a.pass(),
                    gov.map(|g| g.name).unwrap_or_default(),
                    gov.map(|g| g.margin.to_string()).unwrap_or_default(),
                    stat.name()
                ));
                for n in &names {
                    match a.criteria.iter().find(|k| k.name == *n) {
                        Some(k) => s.push_str(&format!(",{},{},{}", k.value, k.limit, k.margin)),
                        None => s.push_str(",,,"),
                    }
                }
                let err = a.failure.as_ref().map(|(seed, m)| format!("\"seed {seed}: {}\"", m.replace('"', "'")));
                s.push_str(&format!(",{}\n", err.unwrap_or_default()));
            }
            Err(e) => {
                s.push_str(&format!(",,,,,{}{}", stat.name(), ",".repeat(3 * names.len())));
                s.push_str(&format!(",\"{}\"\n", e.to_string().replace('"', "'")));
            }
        }
    }
    s
}

/// The heat map over Tp (x) and Hs (y): each cell coloured by its least
/// margin (red: fails, green: passes) and labelled with the verdict, the
/// margin and the criterion that governs.
pub fn operability_figure(cells: &[OperabilityCell], case: &str, stat: Statistic, n: usize) -> Result<Figure, Failure> {
    let mut tp: Vec<f64> = cells.iter().map(|c| c.tp_s).collect();
    let mut hs: Vec<f64> = cells.iter().map(|c| c.hs_m).collect();
    for v in [&mut tp, &mut hs] {
        v.sort_by(f64::total_cmp);
        v.dedup();
    }
    let mut values = vec![vec![f64::NAN; tp.len()]; hs.len()];
    let mut text = vec![vec![String::new(); tp.len()]; hs.len()];
    for c in cells {
        let (Some(ix), Some(iy)) = (tp.iter().position(|&t| t == c.tp_s), hs.iter().position(|&h| h == c.hs_m)) else {
            continue;
        };
        let a = &c.assessment;
        if let Some(g) = a.governing() {
            values[iy][ix] = g.margin.clamp(-1.0, 1.0);
            let verdict = if a.pass() { "pass" } else { "fail" };
            text[iy][ix] = format!("{verdict} {:+.0}%\n{}", 100.0 * g.margin, g.name);
        } else if let Some((seed, _)) = &a.failure {
            text[iy][ix] = format!("run failed\nseed {seed}");
        }
    }
    let mut fig = Figure::new(format!("Operability of {case}: {} of {n} lift attempts within capacity", stat.name()));
    let mut map = Heatmap::new(
        "least margin of the criteria (the one that governs named)",
        "peak period Tp [s]",
        "significant wave height Hs [m]",
        tp,
        hs,
        values,
    );
    map.label = "least margin [-] (< 0: fails)".into();
    map.scale = ColourScale::Diverging { pivot: 0.0, limit: Some(1.0) };
    map.text = Some(text);
    fig.push_heatmap(map);
    // Room for two lines of text in each cell.
    fig.height = fig.height.max(120 + 60 * fig_rows(cells));
    Ok(fig)
}

/// The number of wave heights in `cells`.
fn fig_rows(cells: &[OperabilityCell]) -> u32 {
    let mut hs: Vec<f64> = cells.iter().map(|c| c.hs_m).collect();
    hs.sort_by(f64::total_cmp);
    hs.dedup();
    hs.len() as u32
}

/// `offcrane operability SCENARIO --hs … --tp …`.
pub fn execute(a: OperabilityArgs, cancel: &CancelToken) -> Result<(), Failure> {
    if a.hs.is_empty() || a.hs.iter().any(|h| !(h.is_finite() && *h >= 0.0)) {
        return Err(Failure::input("--hs: each value must be a number ≥ 0 (m)"));
    }
    positive("--tp", &a.tp)?;
    let (n, stat, pool) = a.judge.checked()?;
    output::prepare_folder(&a.out, &OPERABILITY_OUTPUTS).map_err(Failure::output_folder)?;
    let counter = AtomicUsize::new(0);
    let started = Instant::now();
    let cells = run_with_bar(a.hs.len() * a.tp.len() * n, a.judge.quiet, &counter, || {
        pool.install(|| operability(&a.scenario, &a.hs, &a.tp, n, stat, cancel, &counter))
    })
    .map_err(|e| Failure::input(e.to_string()))?;
    if cancel.is_cancelled() {
        return Err(Failure {
            message: format!("{}: interrupted; no result files written", a.scenario.display()),
            code: 130,
        });
    }
    if let Some(Err(e @ (DesignError::NoCapacity(_) | DesignError::Radius(_)))) = cells.iter().find(|c| c.is_err()) {
        return Err(Failure::input(format!("{}: {e}", a.scenario.display())));
    }
    let ok: Vec<OperabilityCell> = cells.iter().filter_map(|c| c.as_ref().ok().cloned()).collect();
    // The lift named by its case, load and radius.
    let name = match offcrane::load_scenario(&a.scenario) {
        Ok(l) => {
            let sc = &l.scenario;
            let r = offcrane::design::start_radius(sc).map(|r| format!(" at {r} m")).unwrap_or_default();
            format!(
                "{} ({:.1} t{r}, shock absorber {})",
                sc.case.name,
                sc.case.load.mass / 1e3,
                if sc.case.shock_absorber { "working" } else { "locked" }
            )
        }
        Err(_) => a.scenario.display().to_string(),
    };
    offcrane_plot::write_figure(&operability_figure(&ok, &name, stat, n)?, &a.out.join("operability"))?;
    output::write_file(&a.out.join(OPERABILITY_OUTPUTS[0]), operability_csv(&cells, stat).as_bytes())
        .map_err(offcrane::Error::from)?;
    if !a.judge.quiet {
        println!("{:>6} {:>6}  {:<5} {:<13} margin", "Hs", "Tp", "lift", "governs");
        for c in &ok {
            let g = c.assessment.governing();
            println!(
                "{:>6} {:>6}  {:<5} {:<13} {:+.3}",
                c.hs_m,
                c.tp_s,
                if c.assessment.pass() { "pass" } else { "FAIL" },
                g.map(|g| g.name).unwrap_or(""),
                g.map(|g| g.margin).unwrap_or(f64::NAN)
            );
        }
        println!(
            "{} lift attempts in {:.1} s; wrote {} in {}",
            counter.load(Ordering::Relaxed),
            started.elapsed().as_secs_f64(),
            OPERABILITY_OUTPUTS.join(", "),
            a.out.display()
        );
    }
    Ok(())
}
