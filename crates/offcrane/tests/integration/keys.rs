//! The tables of the result keys (`results::keys`): each lists exactly the
//! keys its serialised results have, each unit is the one the key's name
//! ends in, the tables built from others agree with them, and the docs'
//! table of `summary.json` is the library's.

use std::collections::BTreeSet;
use std::path::Path;
use std::sync::Arc;

use offcrane::model::{Landing, TwoBlockTrip};
use offcrane::results::keys::json_keys;
use offcrane::results::{Quantity, SUMMARY_KEYS};
use offcrane::scenario::load_scenario;
use offcrane::simulate::CancelToken;
use offcrane::studies::lifts::{self, LiftStatistics, ATTEMPT_KEYS, PEAKS, PERCENTILES, REALISATION_COLUMNS};
use offcrane::studies::standards::{self, RunReport, REPORT_KEYS};
use offcrane::studies::sweep::table::{self, RESULT_COLUMNS, STATISTIC_COLUMNS};

/// LC-5 (the shipped case in a sea state), cut to 6 s.
fn lc5() -> offcrane::description::Scenario {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples/lc5-sea.toml");
    let mut sc = load_scenario(&path).unwrap().scenario;
    sc.case.run.t_end = 6.0;
    sc
}

fn names<'a>(q: impl IntoIterator<Item = &'a Quantity>) -> Vec<&'a str> {
    q.into_iter().map(|q| q.name).collect()
}

/// The keys of `json`, as a set, with none twice in `table`.
fn same_keys(json: &str, table: &[&str], what: &str) {
    let value: serde_json::Value = serde_json::from_str(json).unwrap();
    let have: BTreeSet<String> = json_keys(&value).into_iter().collect();
    let listed: BTreeSet<String> = table.iter().map(|s| s.to_string()).collect();
    assert_eq!(listed.len(), table.len(), "{what}: a key listed twice");
    let missing: Vec<_> = have.difference(&listed).collect();
    let extra: Vec<_> = listed.difference(&have).collect();
    assert!(missing.is_empty() && extra.is_empty(), "{what}: not in the table {missing:?}; not in the file {extra:?}");
}

/// `summary.json` of LC-5, with the standards' report beside the summary,
/// holds exactly the keys of `RunReport::keys()`: the run's own summary
/// with the optional parts it lacks filled in (a two-block trip, a
/// landing, events not listed, the water's events, a heave compensator's
/// statistics and a deck-following lift's trigger), so that every key has
/// a value. Without
/// the standards, `summary.json` holds exactly `SUMMARY_KEYS`.
#[test]
fn summary_json_holds_exactly_the_tables_keys() {
    let sc = lc5();
    let mut summary = offcrane::simulate::run(&sc, &mut |_| {}).unwrap().summary;
    summary.two_block =
        Some(TwoBlockTrip { t_s: 5.0, distance_m: 2.0, action: offcrane::description::TwoBlockAction::StopHoist });
    summary.landings.push(Landing { t_s: 5.5, relative_speed_m_s: 0.3 });
    summary.events_not_listed = 1;
    summary.water_entry_t_s = Some(4.0);
    summary.submerged_t_s = Some(4.5);
    summary.seabed_landing = Some(Landing { t_s: 9.0, relative_speed_m_s: 0.5 });
    summary.compensation_tip_heave_std_m = Some(0.7);
    summary.compensation_residual_heave_std_m = Some(0.01);
    summary.compensation_efficiency = Some(0.99);
    summary.lift_trigger_t_s = Some(3.0);
    let report = standards::report(&sc, sc.case.sea.as_ref().unwrap().state.hs).unwrap();
    let json = RunReport { summary: &summary, standards: Some(&report) }.json().unwrap();
    same_keys(&json, &names(RunReport::keys()), "summary.json with the standards");
    let json = offcrane::results::summary_json(&summary).unwrap();
    same_keys(&json, &names(SUMMARY_KEYS), "summary.json");
    // `offcrane standards --json` is the report alone.
    same_keys(&serde_json::to_string(&report).unwrap(), &names(REPORT_KEYS), "the standards' report");
}

/// A lift attempt's keys beside its summary are `ATTEMPT_KEYS`, the lift
/// statistics' `STATISTICS_KEYS`; each peak of the statistics is the
/// summary's or the attempt's key it is named after (`.` as `_`), with
/// its unit and description, and the sweep's statistics column of the same
/// place; each column of `realisations.csv` named by a key holds its value.
#[test]
fn the_lifts_keys_peaks_and_columns_are_the_tables() {
    let sc = lc5();
    let crane = Arc::new(offcrane::model::Crane::new(&sc).unwrap());
    let a = lifts::attempt(crane, &sc, 3, &CancelToken::new()).unwrap();
    let mut value = serde_json::to_value(&a).unwrap();
    let summary = value.as_object_mut().unwrap().remove("summary").expect("an attempt has its summary");
    same_keys(&value.to_string(), &names(ATTEMPT_KEYS), "a lift attempt");
    let at = |key: &str| -> Option<f64> {
        let dotted = value.get(key).or_else(|| summary.pointer(&format!("/{}", key.replace('.', "/"))));
        dotted.and_then(serde_json::Value::as_f64)
    };
    assert_eq!(PEAKS.len(), STATISTIC_COLUMNS.len());
    for ((peak, (name, v)), column) in PEAKS.iter().zip(lifts::peaks(&a)).zip(STATISTIC_COLUMNS) {
        assert_eq!(peak.name, name);
        assert_eq!(peak.name, column.replace('.', "_"), "the peak and the sweep's statistics column");
        let c = table::result_column(column).expect("a statistics column is a result column");
        assert_eq!((peak.unit, peak.description), (c.unit, c.description), "{}", peak.name);
        assert_eq!(v, at(column), "{}: the value of {column}", peak.name);
    }
    let stats = LiftStatistics::of(&[Ok(a.clone())], &PERCENTILES, Some(2e5));
    // Its top-level keys (`peaks` an object keyed by the peaks' names, in
    // PEAKS' order, each a peak's statistics).
    let value = serde_json::to_value(&stats).unwrap();
    let top: BTreeSet<&str> = value.as_object().unwrap().keys().map(String::as_str).collect();
    assert_eq!(top, names(lifts::STATISTICS_KEYS).into_iter().collect(), "the lift statistics' keys");
    let peaks: Vec<&str> = value["peaks"].as_object().unwrap().keys().map(String::as_str).collect();
    let listed: BTreeSet<&str> =
        names(&PEAKS).into_iter().filter(|n| *n != "sa_stroke_max_m" || a.summary.sa_stroke_max_m.is_some()).collect();
    assert_eq!(peaks.into_iter().collect::<BTreeSet<_>>(), listed, "the statistics' peaks are PEAKS");
    let csv = lifts::realisations_csv(&[Ok(a.clone())]);
    let (header, row) = csv.split_once('\n').unwrap();
    let (header, row): (Vec<&str>, Vec<&str>) = (header.split(',').collect(), row.trim_end().split(',').collect());
    assert_eq!(header.len(), REALISATION_COLUMNS.len() + 2);
    for (i, c) in REALISATION_COLUMNS.iter().enumerate() {
        assert_eq!(header[i + 1], c.quantity.name);
        // A peak by the sweep's (dotted) name of the same place.
        let key =
            PEAKS.iter().position(|p| p.name == c.quantity.name).map_or(c.quantity.name, |k| STATISTIC_COLUMNS[k]);
        if let Some(v) = at(key) {
            assert_eq!(row[i + 1].parse::<f64>().unwrap(), v, "realisations.csv's {}", c.quantity.name);
            assert!(
                table::quantity(key)
                    .is_some_and(|q| (q.unit, q.description) == (c.quantity.unit, c.quantity.description)),
                "{}: the unit and description of {key}",
                c.quantity.name
            );
        }
    }
}

/// Every key of every table is named by its unit (its name ends in the
/// unit's suffix, or in none for a key without a unit); the rule itself
/// refuses a wrong unit and a unit-less key named as if it had one.
#[test]
fn every_key_is_named_by_its_unit() {
    let q = |name, unit| Quantity { name, unit, description: "" };
    assert!(q("hook_stiffness_N_m", "N/m").named_by_unit() && q("motor_torque_N_m", "N·m").named_by_unit());
    assert!(q("slew_bearing.Fx_N.max", "N").named_by_unit() && q("landings.count", "").named_by_unit());
    assert!(
        q("foot_pin.Mx_N_m.min_t_s", "s").named_by_unit() && q("landings[].relative_speed_m_s", "m/s").named_by_unit()
    );
    for bad in [q("hook_load_max_N", "m"), q("hook_load_max_N", ""), q("dynamic_factor", "N"), q("x_m_s", "s")] {
        assert!(!bad.named_by_unit(), "{bad:?}");
    }
    let columns: Vec<Quantity> = offcrane::COLUMNS.iter().map(|c| c.quantity()).collect();
    let results: Vec<Quantity> = RESULT_COLUMNS.iter().map(|c| c.quantity()).collect();
    let realisations: Vec<Quantity> = REALISATION_COLUMNS.iter().map(|c| c.quantity).collect();
    for (what, t) in [
        ("results::COLUMNS", &columns[..]),
        ("results::SUMMARY_KEYS", SUMMARY_KEYS),
        ("standards::REPORT_KEYS", REPORT_KEYS),
        ("lifts::ATTEMPT_KEYS", ATTEMPT_KEYS),
        ("lifts::PEAKS", &PEAKS[..]),
        ("lifts::STATISTICS_KEYS", lifts::STATISTICS_KEYS),
        ("lifts::REALISATION_COLUMNS", &realisations[..]),
        ("sweep::table::RESULT_COLUMNS", &results[..]),
    ] {
        for k in t {
            assert!(k.named_by_unit(), "{what}: {} has the unit {:?}, its name says otherwise", k.name, k.unit);
            assert!(!k.description.is_empty(), "{what}: {} has no description", k.name);
        }
    }
}

/// `docs/api.md` lists every key of `summary.json` with the unit and the
/// description of the library's table (`RunReport::keys()`), in order.
#[test]
fn the_docs_table_of_the_summary_keys_is_the_librarys() {
    let doc = std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("../../docs/api.md")).unwrap();
    let head = "| key | unit | what it holds |\n|---|---|---|\n";
    let start = doc.find(head).expect("docs/api.md has the table of the summary's keys") + head.len();
    let rows: String = doc[start..].lines().take_while(|l| l.starts_with('|')).map(|l| format!("{l}\n")).collect();
    let expected: String = RunReport::keys().map(Quantity::markdown_row).collect();
    assert!(rows == expected, "docs/api.md's table of the summary's keys should read:\n{head}{expected}");
}

/// `docs/sweeps.md`'s account of `statistics.csv` names the peaks of
/// `STATISTIC_COLUMNS` and the percentiles of `PERCENTILES`, in order, and
/// the columns it names are those of a real statistics table's header.
#[test]
fn the_docs_account_of_statistics_csv_is_the_librarys() {
    let md = std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("../../docs/sweeps.md")).unwrap();
    let section = &md[md.find("### `statistics.csv`").expect("the section")..];
    let section = &section[..section.find("\n## ").unwrap_or(section.len())];
    let ticked = |text: &str| -> Vec<String> { text.split('`').skip(1).step_by(2).map(str::to_owned).collect() };
    let peaks = &section[section.find("for each").unwrap()..section.find("its `.count`").unwrap()];
    assert_eq!(ticked(peaks), STATISTIC_COLUMNS.map(String::from), "the peaks, in the table's order");
    let percentiles = &section[section.find("the percentiles").unwrap()..section.find("(type 7)").unwrap()];
    let expected: Vec<String> = PERCENTILES.iter().map(|&p| format!(".{}", lifts::percentile_name(p))).collect();
    assert_eq!(ticked(percentiles), expected);
    let stats = &section[section.find("its `.count`").unwrap()..];
    let stats = ticked(&stats[..stats.find("as\n`offcrane run").unwrap_or(stats.len())]);
    // The header of the statistics the library writes (it does not depend
    // on the rows).
    let empty = table::Table { header: vec!["grid_case".into(), "realisation".into(), "seed".into()], rows: vec![] };
    let statistics = empty.statistics(&[]);
    let header = statistics.lines().next().unwrap();
    assert!(!stats.is_empty());
    for c in STATISTIC_COLUMNS {
        for s in &stats {
            assert!(
                header.split(',').any(|h| h == format!("{c}{s}")),
                "{c}{s} is not a column of the statistics.csv the library writes"
            );
        }
    }
    for c in ["grid_case", "attempts", "failed", "re_hit_probability", "slack_after_lift_off_probability"] {
        assert!(section.contains(&format!("`{c}`")), "{c}");
    }
}
