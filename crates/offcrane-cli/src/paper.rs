//! `offcrane paper`: the paper's Figs. 8 and 9 on the reference crane.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use clap::Args;
use offcrane::description::Scenario;
use offcrane::output;
use offcrane::scenario::{parse_case, parse_crane};
use offcrane::simulate::{self, RunOutput};
use rayon::prelude::*;

use crate::figures::run_figure;
use crate::interrupt;
use crate::run::run_with_progress;
use crate::Failure;

/// Arguments of `offcrane paper`.
#[derive(Debug, Args)]
pub struct PaperArgs {
    /// Output directory for the figures, peaks.md and each run's files.
    #[arg(long, default_value = "out/paper")]
    pub out: PathBuf,
    /// No progress bar and no summary on the terminal.
    #[arg(long)]
    pub quiet: bool,
}

/// The shipped reference crane and load cases, built into the binary so
/// that `paper` runs from any directory.
const CRANE: (&str, &str) = ("examples/reference-crane.toml", include_str!("../../../examples/reference-crane.toml"));
const LC1: (&str, &str) = ("examples/lc1.toml", include_str!("../../../examples/lc1.toml"));
const LC2: (&str, &str) = ("examples/lc2.toml", include_str!("../../../examples/lc2.toml"));
const LC2F: (&str, &str) = ("examples/lc2-flexible.toml", include_str!("../../../examples/lc2-flexible.toml"));

/// The shipped scenario `case` on the shipped crane.
pub fn shipped(case: (&str, &str)) -> Result<Scenario, Failure> {
    let crane = parse_crane(CRANE.1, Path::new(CRANE.0)).map_err(offcrane::Error::from)?;
    Ok(parse_case(case.1, Path::new(case.0), crane).map_err(offcrane::Error::from)?.scenario)
}

struct Variant {
    case: &'static str,
    shock_absorber: bool,
    flexible: bool,
    output: RunOutput,
}

/// The figures of `offcrane paper`, each written as `.png` and `.svg`.
const FIGURES: [&str; 3] = ["fig8-lc1", "fig9-lc2", "fig10-lc2-flexible"];

/// The folder of one run inside `--out`, e.g. `lc2-flexible-no-sa`.
fn run_folder(case: &str, flexible: bool, sa: bool) -> String {
    format!("{case}{}-{}", if flexible { "-flexible" } else { "" }, if sa { "sa" } else { "no-sa" })
}

/// `offcrane paper`.
pub fn execute(a: PaperArgs) -> Result<(), Failure> {
    let cancel = interrupt::token();
    let jobs: Vec<(&'static str, (&str, &str), bool, bool)> = vec![
        ("lc1", LC1, true, false),
        ("lc1", LC1, false, false),
        ("lc2", LC2, true, false),
        ("lc2", LC2, false, false),
        ("lc2", LC2F, true, true),
        ("lc2", LC2F, false, true),
    ];
    // Before the runs: remove every file an earlier `paper` wrote here
    // (peaks.md, the figures, each run's files), so that a failed or
    // interrupted run leaves none of them to be taken for its own. A run's
    // folder that is a symbolic link is refused, not followed.
    let mut top: Vec<String> = FIGURES.iter().flat_map(|f| [format!("{f}.png"), format!("{f}.svg")]).collect();
    top.push("peaks.md".to_string());
    let top: Vec<&str> = top.iter().map(String::as_str).collect();
    output::prepare_folder(&a.out, &top).map_err(Failure::output_folder)?;
    let mut folders = Vec::new();
    for &(case, _, sa, flexible) in &jobs {
        let dir = output::prepare_subfolder(&a.out, &run_folder(case, flexible, sa), &output::RUN_FILES)
            .map_err(Failure::output_folder)?;
        folders.push(dir);
    }
    let variants: Vec<Variant> = jobs
        .par_iter()
        .map(|&(case, file, sa, flexible)| {
            let mut sc = shipped(file)?;
            sc.case.shock_absorber = sa;
            let output =
                run_with_progress(&sc, true, true, cancel).map_err(|e| Failure::of_case(Path::new(file.0), e))?;
            Ok(Variant { case, shock_absorber: sa, flexible, output })
        })
        .collect::<Result<_, Failure>>()?;
    // Every run succeeded: write their files, the figures, and peaks.md
    // last, whose presence marks a complete set.
    for (v, dir) in variants.iter().zip(&folders) {
        simulate::write_outputs(dir, &v.output)?;
    }

    let label = |sa: bool| if sa { "with shock absorber" } else { "without shock absorber" }.to_string();
    for (case, stem, title) in [
        ("lc1", "fig8-lc1", "Fig. 8 - LC-1: hoisting from a stationary deck"),
        ("lc2", "fig9-lc2", "Fig. 9 - LC-2: hoisting from a deck heaving 0.75 m, 6 s"),
    ] {
        let pair: Vec<(String, &RunOutput)> = variants
            .iter()
            .filter(|v| v.case == case && !v.flexible)
            .map(|v| (label(v.shock_absorber), &v.output))
            .collect();
        offcrane_plot::write_figure(&run_figure(title, &pair), &a.out.join(stem))?;
    }
    // Fig. 10: LC-2 with the shock absorber, rigid against flexible crane.
    let pair: Vec<(String, &RunOutput)> = variants
        .iter()
        .filter(|v| v.case == "lc2" && v.shock_absorber)
        .map(|v| {
            let label = if v.flexible { "flexible crane (n1 = 4, n3 = 3, n4 = 7)" } else { "rigid crane" };
            (label.to_string(), &v.output)
        })
        .collect();
    let mut fig10 = run_figure("Fig. 10 - LC-2: rigid and flexible crane, shock absorber working", &pair);
    fig10.panels.truncate(2);
    fig10.height = offcrane_plot::Figure::default_height(fig10.rows());
    offcrane_plot::write_figure(&fig10, &a.out.join("fig10-lc2-flexible"))?;
    let table = peaks_table(&variants);
    output::write_file(&a.out.join("peaks.md"), table.as_bytes()).map_err(offcrane::Error::from)?;
    if !a.quiet {
        print!("{table}");
        println!(
            "\nwritten to {}: fig8-lc1, fig9-lc2, fig10-lc2-flexible (.png/.svg), peaks.md, and each run's timeseries.csv and summary.json",
            a.out.display()
        );
    }
    Ok(())
}

fn peaks_table(variants: &[Variant]) -> String {
    let mut s = String::new();
    let _ = writeln!(s, "# Peaks of the paper's load cases on the reference crane\n");
    let _ = writeln!(s, "Generated by `offcrane paper`. Tensions are of one rope line; the dynamic factor is the peak hook load over m·g.\n");
    let _ = writeln!(
        s,
        "| case | crane | shock absorber | hoist max [kN] | at [s] | luffing max [kN] | at [s] | dynamic factor | stroke max [m] | stroke margin [m] | lift-off [s] | slew bearing tilting moment max [kN·m] |"
    );
    let _ = writeln!(s, "|---|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|");
    for v in variants {
        let m = &v.output.summary;
        let _ = writeln!(
            s,
            "| {} | {} | {} | {:.1} | {:.3} | {:.1} | {:.3} | {:.3} | {} | {} | {} | {:.0} |",
            m.case,
            if v.flexible { "flexible" } else { "rigid" },
            if v.shock_absorber { "working" } else { "locked" },
            m.hoist_tension_max_N / 1e3,
            m.hoist_tension_max_t_s,
            m.luffing_tension_max_N / 1e3,
            m.luffing_tension_max_t_s,
            m.dynamic_factor,
            m.sa_stroke_max_m.map_or("–".into(), |x| format!("{x:.3}")),
            m.sa_stroke_margin_m.map_or("–".into(), |x| format!("{x:.3}")),
            m.lift_off_t_s.map_or("none".into(), |x| format!("{x:.3}")),
            m.slew_bearing.tilting_moment_max_N_m / 1e3,
        );
    }
    let _ = writeln!(s, "\n## Reduction by the shock absorber\n");
    let _ = writeln!(s, "| case | crane | hoist peak | luffing peak | dynamic factor |");
    let _ = writeln!(s, "|---|---|---:|---:|---:|");
    for (case, flexible) in [("lc1", false), ("lc2", false), ("lc2", true)] {
        let get = |sa: bool| {
            variants
                .iter()
                .find(|v| v.case == case && v.shock_absorber == sa && v.flexible == flexible)
                .map(|v| &v.output.summary)
        };
        if let (Some(w), Some(wo)) = (get(true), get(false)) {
            let red = |a: f64, b: f64| format!("{:.1} %", 100.0 * (1.0 - a / b));
            let _ = writeln!(
                s,
                "| {} | {} | {} | {} | {} |",
                w.case,
                if flexible { "flexible" } else { "rigid" },
                red(w.hoist_tension_max_N, wo.hoist_tension_max_N),
                red(w.luffing_tension_max_N, wo.luffing_tension_max_N),
                red(w.dynamic_factor, wo.dynamic_factor)
            );
        }
    }
    s
}
