//! The paper's Figs. 8–10 on the reference crane, for every front end
//! (`offcrane paper`, the desktop application's Export menu): the six
//! runs ([`cases`]), the folder layout ([`prepare`]), the figures
//! ([`run_figure`], [`figures`]) and the peaks table ([`peaks_table`]),
//! written by [`write`]. The runs themselves are the caller's (in parallel
//! with a progress bar in the CLI, on a worker thread in the GUI); they go
//! through the `offcrane` library.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use offcrane::description::Scenario;
use offcrane::output::{self, OutputError};
use offcrane::results::{summary_key, Column, COLUMNS};
use offcrane::scenario::{parse_case, parse_crane};
use offcrane::simulate::{self, RunOutput};

use crate::{write_figure, Figure, Panel, PlotError, Series};

/// The shipped reference crane and load cases (path for messages, text),
/// built into the crate so that the paper's runs need no files.
const CRANE: (&str, &str) = ("examples/reference-crane.toml", include_str!("../../../examples/reference-crane.toml"));
const LC1: (&str, &str) = ("examples/lc1.toml", include_str!("../../../examples/lc1.toml"));
const LC2: (&str, &str) = ("examples/lc2.toml", include_str!("../../../examples/lc2.toml"));
const LC2F: (&str, &str) = ("examples/lc2-flexible.toml", include_str!("../../../examples/lc2-flexible.toml"));

/// The figures, each written as `<stem>.png` and `<stem>.svg` into the
/// output folder.
pub const FIGURES: [&str; 3] = ["fig8-lc1", "fig9-lc2", "fig10-lc2-flexible"];

/// The table of peaks written last into the output folder (its presence
/// marks a complete set).
pub const PEAKS_FILE: &str = "peaks.md";

/// One of the paper's runs.
#[derive(Debug, Clone)]
pub struct PaperCase {
    /// `lc1` or `lc2`.
    pub case: &'static str,
    /// The shipped file it comes from, e.g. `examples/lc2-flexible.toml`
    /// (for messages).
    pub file: &'static str,
    /// Whether the shock absorber works.
    pub shock_absorber: bool,
    /// Whether the crane is flexible (n₁ = 4, n₃ = 3, n₄ = 7).
    pub flexible: bool,
    /// The scenario to run.
    pub scenario: Scenario,
}

/// The shipped scenario `case` (path, text) on the shipped crane.
fn shipped(case: (&str, &str)) -> Result<Scenario, offcrane::Error> {
    let crane = parse_crane(CRANE.1, Path::new(CRANE.0)).map_err(offcrane::Error::from)?;
    Ok(parse_case(case.1, Path::new(case.0), crane).map_err(offcrane::Error::from)?.scenario)
}

/// The paper's six runs, in the order of the peaks table: LC-1, LC-2 and
/// LC-2 on the flexible crane, each with the shock absorber working and
/// locked.
pub fn cases() -> Result<Vec<PaperCase>, offcrane::Error> {
    let jobs: [(&'static str, (&'static str, &'static str), bool, bool); 6] = [
        ("lc1", LC1, true, false),
        ("lc1", LC1, false, false),
        ("lc2", LC2, true, false),
        ("lc2", LC2, false, false),
        ("lc2", LC2F, true, true),
        ("lc2", LC2F, false, true),
    ];
    jobs.into_iter()
        .map(|(case, file, shock_absorber, flexible)| {
            let mut scenario = shipped(file)?;
            scenario.case.shock_absorber = shock_absorber;
            Ok(PaperCase { case, file: file.0, shock_absorber, flexible, scenario })
        })
        .collect()
}

/// The folder of one run inside the output folder, e.g. `lc2-flexible-no-sa`.
pub fn run_folder(case: &str, flexible: bool, sa: bool) -> String {
    format!("{case}{}-{}", if flexible { "-flexible" } else { "" }, if sa { "sa" } else { "no-sa" })
}

/// Prepares `out` before the runs: removes every file an earlier paper job
/// wrote there (the peaks table, the figures, each run's files), so that a
/// failed or interrupted job leaves none of them to be taken for its own;
/// a run's folder that is a symbolic link is refused, not followed.
/// Returns the runs' folders, in the order of `cases`.
pub fn prepare(out: &Path, cases: &[PaperCase]) -> Result<Vec<PathBuf>, OutputError> {
    let mut top: Vec<String> = FIGURES.iter().flat_map(|f| [format!("{f}.png"), format!("{f}.svg")]).collect();
    top.push(PEAKS_FILE.to_string());
    let top: Vec<&str> = top.iter().map(String::as_str).collect();
    output::prepare_folder(out, &top)?;
    cases
        .iter()
        .map(|c| output::prepare_subfolder(out, &run_folder(c.case, c.flexible, c.shock_absorber), &output::RUN_FILES))
        .collect()
}

/// Why the paper's files could not be written.
#[derive(Debug, thiserror::Error)]
pub enum PaperError {
    /// A run's files or the peaks table.
    #[error(transparent)]
    Library(#[from] offcrane::Error),
    /// A figure.
    #[error("plot: {0}")]
    Plot(#[from] PlotError),
}

/// Writes the results of the runs (`outputs[i]` of `cases[i]`, all
/// completed) into `out`, whose run folders `folders` come from
/// [`prepare`]: each run's `timeseries.csv` and `summary.json`, the
/// figures ([`figures`]) as PNG and SVG, and the peaks table
/// ([`peaks_table`]) last. Returns the table.
pub fn write(
    out: &Path,
    folders: &[PathBuf],
    cases: &[PaperCase],
    outputs: &[RunOutput],
) -> Result<String, PaperError> {
    for (o, dir) in outputs.iter().zip(folders) {
        simulate::write_outputs(dir, o)?;
    }
    for (stem, fig) in figures(cases, outputs) {
        write_figure(&fig, &out.join(stem))?;
    }
    let table = peaks_table(cases, outputs);
    output::write_file(&out.join(PEAKS_FILE), table.as_bytes()).map_err(offcrane::Error::from)?;
    Ok(table)
}

/// A case or crane name for the terminal or a figure title: on one line,
/// cut after 80 characters.
pub fn short_name(name: &str) -> String {
    offcrane::message::one_line(&offcrane::message::cut(name, 80, 60))
}

fn series(label: &str, out: &RunOutput, f: impl Fn(&offcrane::results::Sample) -> f64) -> Series {
    Series::new(label, out.samples.iter().map(|s| s.t).collect(), out.samples.iter().map(f).collect())
}

/// Three panels as in the paper's Figs. 8 and 9: (a) hoist rope tension,
/// kN, (b) luffing rope tension, kN, (c) load z, m, against t, s; one
/// series per variant (label, run).
pub fn run_figure(title: &str, variants: &[(String, &RunOutput)]) -> Figure {
    let panel = |name: &str, y_label: &str, f: &dyn Fn(&offcrane::results::Sample) -> f64| Panel {
        title: name.to_string(),
        x_label: "t [s]".to_string(),
        y_label: y_label.to_string(),
        series: variants.iter().map(|(l, o)| series(l, o, f)).collect(),
        include: vec![],
    };
    // Each panel's column of the time series, shown in its table's unit.
    let column = |name: &str| -> &Column { COLUMNS.iter().find(|c| c.name == name).expect("a time series column") };
    let (hoist, luffing, z) = (column("hoist_tension_N"), column("luffing_tension_N"), column("load_z_m"));
    let (hs, ls, zs) = (hoist.quantity().shown(), luffing.quantity().shown(), z.quantity().shown());
    let mut fig = Figure::new(short_name(title));
    fig.panels = vec![
        panel("(a) hoist rope force, one line", &hs.label("tension"), &|s| hs.value((hoist.value)(s))),
        panel("(b) luffing rope force, one line", &ls.label("tension"), &|s| ls.value((luffing.value)(s))),
        panel("(c) z coordinate of the load", &zs.label("z"), &|s| zs.value((z.value)(s))),
    ];
    fig.height = Figure::default_height(fig.rows());
    fig
}

/// The paper's figures of the runs (`outputs[i]` of `cases[i]`), with the
/// stems of [`FIGURES`]: Fig. 8 (LC-1) and Fig. 9 (LC-2), each with and
/// without the shock absorber, and Fig. 10 (LC-2 with the shock absorber,
/// rigid against flexible crane; its panels (a) and (b)).
pub fn figures(cases: &[PaperCase], outputs: &[RunOutput]) -> Vec<(&'static str, Figure)> {
    let runs: Vec<(&PaperCase, &RunOutput)> = cases.iter().zip(outputs).collect();
    let label = |sa: bool| if sa { "with shock absorber" } else { "without shock absorber" }.to_string();
    let mut out = Vec::new();
    for (case, stem, title) in [
        ("lc1", FIGURES[0], "Fig. 8 - LC-1: hoisting from a stationary deck"),
        ("lc2", FIGURES[1], "Fig. 9 - LC-2: hoisting from a deck heaving 0.75 m, 6 s"),
    ] {
        let pair: Vec<(String, &RunOutput)> = runs
            .iter()
            .filter(|(c, _)| c.case == case && !c.flexible)
            .map(|(c, o)| (label(c.shock_absorber), *o))
            .collect();
        out.push((stem, run_figure(title, &pair)));
    }
    let pair: Vec<(String, &RunOutput)> = runs
        .iter()
        .filter(|(c, _)| c.case == "lc2" && c.shock_absorber)
        .map(|(c, o)| {
            let label = if c.flexible { "flexible crane (n1 = 4, n3 = 3, n4 = 7)" } else { "rigid crane" };
            (label.to_string(), *o)
        })
        .collect();
    let mut fig10 = run_figure("Fig. 10 - LC-2: rigid and flexible crane, shock absorber working", &pair);
    fig10.panels.truncate(2);
    fig10.height = Figure::default_height(fig10.rows());
    out.push((FIGURES[2], fig10));
    out
}

/// The peaks table (Markdown) of the runs (`outputs[i]` of `cases[i]`):
/// rope tensions in kN, times in s, stroke in m, tilting moment in kN·m,
/// and the reduction of the peaks by the shock absorber in %.
pub fn peaks_table(cases: &[PaperCase], outputs: &[RunOutput]) -> String {
    let runs: Vec<(&PaperCase, &RunOutput)> = cases.iter().zip(outputs).collect();
    let mut s = String::new();
    let _ = writeln!(s, "# Peaks of the paper's load cases on the reference crane\n");
    let _ = writeln!(s, "Generated by `offcrane paper`. Tensions are of one rope line; the dynamic factor is the peak hook load over m·g.\n");
    // Each column in its summary key's unit (kN, s, m, kN·m).
    let shown = |key: &str| summary_key(key).shown();
    let (hoist, luffing, tilting) =
        (shown("hoist_tension_max_N"), shown("luffing_tension_max_N"), shown("slew_bearing.tilting_moment_max_N_m"));
    let head = [
        "case".to_owned(),
        "crane".into(),
        "shock absorber".into(),
        hoist.label("hoist max"),
        shown("hoist_tension_max_t_s").label("at"),
        luffing.label("luffing max"),
        shown("luffing_tension_max_t_s").label("at"),
        shown("dynamic_factor").label("dynamic factor"),
        shown("sa_stroke_max_m").label("stroke max"),
        shown("sa_stroke_margin_m").label("stroke margin"),
        shown("lift_off_t_s").label("lift-off"),
        tilting.label("slew bearing tilting moment max"),
    ];
    let _ = writeln!(s, "| {} |", head.join(" | "));
    let _ = writeln!(s, "|---|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|");
    for (c, o) in &runs {
        let m = &o.summary;
        let _ = writeln!(
            s,
            "| {} | {} | {} | {:.1} | {:.3} | {:.1} | {:.3} | {:.3} | {} | {} | {} | {:.0} |",
            m.case,
            if c.flexible { "flexible" } else { "rigid" },
            if c.shock_absorber { "working" } else { "locked" },
            hoist.value(m.hoist_tension_max_N),
            m.hoist_tension_max_t_s,
            luffing.value(m.luffing_tension_max_N),
            m.luffing_tension_max_t_s,
            m.dynamic_factor,
            m.sa_stroke_max_m.map_or("–".into(), |x| format!("{x:.3}")),
            m.sa_stroke_margin_m.map_or("–".into(), |x| format!("{x:.3}")),
            m.lift_off_t_s.map_or("none".into(), |x| format!("{x:.3}")),
            tilting.value(m.slew_bearing.tilting_moment_max_N_m),
        );
    }
    let _ = writeln!(s, "\n## Reduction by the shock absorber\n");
    let _ = writeln!(s, "| case | crane | hoist peak | luffing peak | dynamic factor |");
    let _ = writeln!(s, "|---|---|---:|---:|---:|");
    for (case, flexible) in [("lc1", false), ("lc2", false), ("lc2", true)] {
        let get = |sa: bool| {
            runs.iter()
                .find(|(c, _)| c.case == case && c.shock_absorber == sa && c.flexible == flexible)
                .map(|(_, o)| &o.summary)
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
