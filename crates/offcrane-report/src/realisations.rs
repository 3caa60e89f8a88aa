//! The report of a folder of lift statistics (`offcrane run
//! --realisations N`): N lift attempts, each in one realisation of the
//! case's sea state, their peaks' statistics and Gumbel fits, the
//! probabilities of the events, the standards' factors beside the mean
//! simulated factor, and every attempt.

use std::fmt::Write;
use std::path::Path;

use offcrane::provenance::Provenance;
use offcrane::studies::lifts::{peak, REALISATION_COLUMNS, STATISTICS_KEYS};
use serde_json::Value;

use crate::html::{self, escape, Cell, Table};
use crate::sections::{
    at, inputs, method, one_line, record, reproduce, standards_section, unit_shown, value_cell_in, warnings,
    ResolvedScenario, What,
};
use crate::{document, read_json, Program, ReportError};

/// The statistics' file of the folder.
pub(crate) const STATISTICS: &str = "statistics.json";
/// The table of the attempts.
pub(crate) const ATTEMPTS: &str = "realisations.csv";
/// The figure of the Gumbel fits.
const GUMBEL: &str = "gumbel.svg";

/// The SI unit of a key of statistics.json: a peak's statistic in the
/// peak's unit, a standards' key in its table's, the others in theirs.
pub(crate) fn statistics_unit(key: &str) -> &'static str {
    if let Some(rest) = key.strip_prefix("peaks.") {
        let name = rest.split('.').next().unwrap_or(rest);
        return peak(name).map_or("", |q| q.unit);
    }
    if key.starts_with("standards.") {
        return crate::sections::summary_unit(key);
    }
    STATISTICS_KEYS.iter().find(|q| q.name == key).map_or("", |q| q.unit)
}

/// A cell of statistics.json's value at `key`, in its unit.
fn cell(stats: &Value, key: &str) -> Cell {
    value_cell_in(key, at(stats, key), statistics_unit(key))
}

/// The report of the folder `dir` of lift statistics.
pub(crate) fn report(dir: &Path, prov: &Provenance, program: Program) -> Result<String, ReportError> {
    let stats = read_json(dir, STATISTICS)?;
    let ResolvedScenario { text: scenario_text, table: scenario, ordered } = ResolvedScenario::read(dir, prov)?;
    let what = What::of(&scenario);
    let attempts = at(&stats, "attempts").and_then(Value::as_u64).unwrap_or(0);
    let title = format!("Calculation report: {attempts} lifts of {} on the {}", what.case, what.crane);

    let mut body = String::new();
    let _ = writeln!(
        body,
        "<header><h1>{}</h1><p class=\"muted\">Lift statistics: {attempts} lift attempts, each in one realisation of \
         the case's sea state, simulated by offcrane from the folder <code>{}</code>.</p></header>",
        escape(&title),
        escape(&dir.display().to_string())
    );
    body += &in_short(&stats);
    body += &html::section("record", "1 Record", &record(prov, &what, &scenario_text));
    body += &html::section("inputs", "2 Inputs", &inputs(&ordered));
    let mut m = method(&scenario, None);
    let _ = writeln!(
        m,
        "<p>Each attempt is the case run in one realisation of its sea state: the wave components' frequencies and \
         phases drawn from the seed (the case's seed and the {} after it), or, with a wave record, one window of the \
         record. The statistics are over the attempts that ran; the Gumbel fits (by moments and by maximum \
         likelihood) give the quantiles and the probability of exceeding a capacity (docs/sea.md).</p>",
        attempts.saturating_sub(1)
    );
    body += &html::section("method", "3 Method", &m);
    body += &html::section("results", "4 Results", &results(dir, &stats)?);
    if let Some(standards) = stats.get("standards") {
        body += &html::section("standards", "5 The standards' factors", &standards_section(standards));
    }
    body += &html::section("warnings", "6 Warnings", &warnings(prov, &stats, &scenario_text));
    body += &html::section("reproduce", "7 Reproducing it", &reproduce(dir, prov));
    body += &html::section("attempts", "Appendix: every attempt (realisations.csv)", &attempts_table(dir)?);
    Ok(document(&title, &body, program))
}

/// The first lines: attempts, failures, the events' probabilities and the
/// peak hook load's statistics.
fn in_short(stats: &Value) -> String {
    let mut t = Table::new("In short", &["", "value", "unit"]);
    for key in [
        "attempts",
        "failed",
        "re_hit_probability",
        "slack_after_lift_off_probability",
        "no_lift_off_probability",
        "slack_in_water_probability",
        "capacity_N",
        "capacity_exceeded_probability",
        "capacity_exceeded_probability_gumbel",
    ] {
        let description = STATISTICS_KEYS.iter().find(|q| q.name == key).map_or(key, |q| q.description);
        t.rows.push(vec![Cell::text(description), cell(stats, key), Cell::text(unit_shown(statistics_unit(key)))]);
    }
    for (stat, label) in [("mean", "mean"), ("max", "largest")] {
        let key = format!("peaks.hook_load_max_N.{stat}");
        t.rows.push(vec![
            Cell::text(format!("peak hook load, {label} over the attempts")),
            cell(stats, &key),
            Cell::text(unit_shown(statistics_unit(&key))),
        ]);
    }
    t.html()
}

/// The names of an object's members ordered by the number after their
/// first letter (`p50` before `p90` before `p99.9`).
fn percentile_names(v: Option<&Value>) -> Vec<String> {
    let mut names: Vec<String> = v.and_then(Value::as_object).map(|o| o.keys().cloned().collect()).unwrap_or_default();
    names.sort_by(|a, b| {
        let n = |s: &str| s.get(1..).and_then(|x| x.parse::<f64>().ok()).unwrap_or(f64::MAX);
        n(a).total_cmp(&n(b))
    });
    names
}

/// Section 4: each peak's statistics, its Gumbel fits, the events'
/// probabilities, the failures and the figure.
fn results(dir: &Path, stats: &Value) -> Result<String, ReportError> {
    let mut s = String::new();
    let peaks: Vec<String> =
        stats.get("peaks").and_then(Value::as_object).map(|o| o.keys().cloned().collect()).unwrap_or_default();
    // In the order of the peaks' table (the JSON object's own is sorted).
    let mut peaks = peaks;
    peaks.sort_by_key(|p| offcrane::studies::lifts::PEAKS.iter().position(|q| q.name == p).unwrap_or(usize::MAX));
    let first = peaks.first().map(|p| format!("peaks.{p}"));
    let percentiles = percentile_names(first.as_deref().and_then(|k| at(stats, &format!("{k}.percentiles"))));
    let mut head: Vec<String> = ["peak", "unit", "count", "mean", "std dev", "min", "max"].map(String::from).to_vec();
    head.extend(percentiles.iter().cloned());
    let mut t = Table { caption: "Each peak over the attempts".into(), head, rows: vec![] };
    for p in &peaks {
        let key = |f: &str| format!("peaks.{p}.{f}");
        let description = peak(p).map_or(p.as_str(), |q| q.description);
        let mut row = vec![Cell::text(description), Cell::text(unit_shown(statistics_unit(&key("mean"))))];
        for f in ["count", "mean", "std_dev", "min", "max"] {
            row.push(cell(stats, &key(f)));
        }
        for q in &percentiles {
            row.push(cell(stats, &key(&format!("percentiles.{q}"))));
        }
        t.rows.push(row);
    }
    s += &t.html();
    let fits = [("gumbel_moments", "by moments"), ("gumbel_max_likelihood", "by maximum likelihood")];
    let quantiles =
        percentile_names(first.as_deref().and_then(|k| at(stats, &format!("{k}.gumbel_max_likelihood.quantiles"))));
    let mut head: Vec<String> = ["peak", "unit", "fit", "location", "scale"].map(String::from).to_vec();
    head.extend(quantiles.iter().cloned());
    let mut g = Table { caption: "Gumbel fits of each peak and their quantiles".into(), head, rows: vec![] };
    for p in &peaks {
        for (fit, label) in fits {
            let key = |f: &str| format!("peaks.{p}.{fit}.{f}");
            if at(stats, &format!("peaks.{p}.{fit}")).is_none_or(Value::is_null) {
                continue;
            }
            let description = peak(p).map_or(p.as_str(), |q| q.description);
            let mut row = vec![
                Cell::text(description),
                Cell::text(unit_shown(statistics_unit(&key("location")))),
                Cell::text(label),
                cell(stats, &key("location")),
                cell(stats, &key("scale")),
            ];
            for q in &quantiles {
                row.push(cell(stats, &key(&format!("quantiles.{q}"))));
            }
            g.rows.push(row);
        }
    }
    if g.rows.is_empty() {
        s += "<p>No Gumbel fit: fewer than two attempts ran.</p>\n";
    } else {
        s += &g.html();
    }
    let failures: Vec<String> = at(stats, "failures")
        .and_then(Value::as_array)
        .map(|a| {
            a.iter()
                .map(|f| {
                    let seed = f.get("seed").map_or_else(|| "?".to_owned(), Value::to_string);
                    let message = f.get("message").and_then(Value::as_str).unwrap_or("?");
                    format!("seed {seed}: {message}")
                })
                .collect()
        })
        .unwrap_or_default();
    if !failures.is_empty() {
        s += "<h3>Failed attempts</h3>\n";
        s += &html::list(&failures);
    }
    match std::fs::read_to_string(dir.join(GUMBEL)) {
        Ok(svg) => {
            // The folder's own figure, inline (its XML declaration left out).
            let svg = svg.find("<svg").map_or(svg.as_str(), |i| &svg[i..]);
            let _ = writeln!(
                s,
                "<figure>{svg}<figcaption>The attempts' peak hook loads on Gumbel paper with both fits (the folder's \
                 gumbel.svg).</figcaption></figure>"
            );
        }
        Err(_) => s += "<p>The folder has no Gumbel figure (fewer than two attempts ran).</p>\n",
    }
    Ok(s)
}

/// The appendix: every attempt's row of realisations.csv, each number
/// with its column and row (`data-key` = `realisations.csv/ROW/COLUMN`)
/// and its exact text in the file, shown in its column's unit, in tables
/// of a few columns each with the seed.
fn attempts_table(dir: &Path) -> Result<String, ReportError> {
    let path = dir.join(ATTEMPTS);
    let fail = |message: String| ReportError::File { path: path.clone(), message };
    let mut reader = csv::Reader::from_path(&path).map_err(|e| fail(one_line(&e)))?;
    let head: Vec<String> = reader.headers().map_err(|e| fail(one_line(&e)))?.iter().map(str::to_owned).collect();
    let mut rows = Vec::new();
    for r in reader.records() {
        rows.push(r.map_err(|e| fail(one_line(&e)))?.iter().map(str::to_owned).collect());
    }
    let unit =
        |name: &str| REALISATION_COLUMNS.iter().find(|c| c.quantity.name == name).map_or("", |c| c.quantity.unit);
    let columns: Vec<usize> = (0..head.len()).collect();
    let mut s = crate::study::tables_of(ATTEMPTS, (&head, &rows), &columns, 1, "Every attempt", &unit);
    if rows.len() > crate::study::MAX_ROWS {
        let _ = writeln!(
            s,
            "<p>The first {} of {} attempts; the rest are in {ATTEMPTS}.</p>",
            crate::study::MAX_ROWS,
            rows.len()
        );
    }
    Ok(s)
}
