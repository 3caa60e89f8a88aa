//! The editor's unit tests.

use super::*;

fn lc2() -> Editor {
    let p = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples/lc2.toml");
    Editor::new(&offcrane::load_scenario(&p).unwrap().scenario, &p)
}

#[test]
fn edits_inside_a_series_are_named_by_their_dotted_key() {
    let mut e = lc2();
    assert!(e.runnable().is_some(), "{:?}", e.problem());
    e.apply(Edit::Text("vessel.heave[0].period_s".into(), "-1".into()));
    assert_eq!(e.get("vessel.heave[0].period_s"), Some(&Value::Float(-1.0)));
    assert_eq!(e.error().unwrap().field.as_deref(), Some("vessel.heave[0].period_s"));
    assert!(e.runnable().is_none());
    e.apply(Edit::Text("vessel.heave[0].period_s".into(), "6".into()));
    assert!(e.runnable().is_some(), "{:?}", e.problem());

    e.apply(Edit::Push("vessel.heave".into(), new_term("heave").unwrap()));
    assert_eq!(e.get("vessel.heave[1].period_s"), Some(&Value::Float(10.0)));
    assert!(e.runnable().is_some(), "{:?}", e.problem());
    e.apply(Edit::Remove("vessel.heave[1]".into()));
    assert!(e.get("vessel.heave[1]").is_none());
    assert!(e.get("vessel.heave[0]").is_some());
}

#[test]
fn text_that_is_not_a_number_keeps_the_value_and_blocks_the_run() {
    let mut e = lc2();
    e.apply(Edit::Text("load.mass_kg".into(), "18 t".into()));
    assert_eq!(e.get("load.mass_kg"), Some(&Value::Float(18000.0)));
    assert!(e.scenario().is_some());
    assert!(e.runnable().is_none());
    assert_eq!(e.problem().unwrap(), "load.mass_kg: not a number: \"18 t\"");
    e.apply(Edit::Text("load.mass_kg".into(), " 2e4 ".into()));
    assert_eq!(e.scenario().unwrap().case.load.mass, 20000.0);
    assert!(e.runnable().is_some());
    // An element count stays an integer.
    e.apply(Edit::Set("structure.boom_elements".into(), Value::Integer(2)));
    e.apply(Edit::Text("structure.boom_elements".into(), "5".into()));
    assert_eq!(e.get("structure.boom_elements"), Some(&Value::Integer(5)));
    assert_eq!(e.scenario().unwrap().case.structure.boom, 5);
}

/// The case a study runs is the file's keys as given, with the edits
/// made since: for every shipped case it reads to the editor's scenario;
/// an edit (a number, a series' term, a key removed, a table set) goes
/// into it and nothing the file leaves out is pinned; a derived default
/// (LC-5's band of frequencies from Tp) is left to the reader, so that a
/// study setting Tp moves the band as the file would.
#[test]
fn the_studies_case_is_the_files_keys_with_the_edits() {
    let examples = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples");
    for name in
        ["lc1.toml", "lc2.toml", "lc2-flexible.toml", "lc2-hanging.toml", "lc3.toml", "lc4.toml", "lc5-sea.toml"]
    {
        let p = examples.join(name);
        let e = Editor::new(&offcrane::load_scenario(&p).unwrap().scenario, &p);
        let case = e.case_table();
        assert!(case.table.get("crane").is_some_and(Value::is_table), "{name}: the crane inline");
        let read = case.scenario().unwrap_or_else(|err| panic!("{name}: {err}")).scenario;
        assert!(Some(&read) == e.scenario(), "{name}: the study's case reads to the editor's scenario");
    }

    let mut e = lc2();
    let file = CaseTable::read(&e.file).unwrap().table;
    e.apply(Edit::Text("run.t_end_s".into(), "5".into()));
    e.apply(Edit::Text("vessel.heave[0].amplitude_m".into(), "0.5".into()));
    e.apply(Edit::Set("shock_absorber".into(), Value::Boolean(false)));
    let case = e.case_table();
    assert_eq!(case.table["run"]["t_end_s"], Value::Float(5.0));
    assert_eq!(case.table["vessel"]["heave"][0]["amplitude_m"], Value::Float(0.5));
    assert_eq!(case.table["shock_absorber"], Value::Boolean(false));
    let pinned: Vec<&String> = e.table().keys().filter(|k| !file.contains_key(*k)).collect();
    let run_keys = |t: &Table| t["run"].as_table().unwrap().keys().cloned().collect::<Vec<_>>();
    assert!(
        run_keys(&case.table).len() < run_keys(e.table()).len(),
        "the forms write every [run] key out ({:?}); the study's case only the file's and the edit's",
        pinned
    );
    assert!(Some(&case.scenario().unwrap().scenario) == e.scenario(), "the edits read alike");
    e.apply(Edit::Remove("vessel.heave".into()));
    assert!(e.case_table().table["vessel"].get("heave").is_none(), "a key removed goes");

    let p = examples.join("lc5-sea.toml");
    let mut e = Editor::new(&offcrane::load_scenario(&p).unwrap().scenario, &p);
    assert!(e.table()["sea"].get("omega_min_rad_s").is_none(), "LC-5's band is derived from its Tp");
    e.apply(Edit::Text("sea.tp_s".into(), "10".into()));
    let mut set = e.case_table();
    set.table["sea"].as_table_mut().unwrap().insert("tp_s".into(), Value::Float(12.0));
    let band = |c: &CaseTable| {
        let sea = c.scenario().unwrap().scenario.case.sea.unwrap().state;
        (sea.tp, sea.omega_min)
    };
    let (tp, omega_min) = band(&set);
    assert_eq!(tp, 12.0);
    assert!((omega_min - 0.5 * std::f64::consts::TAU / 12.0).abs() < 1e-12, "the band follows Tp: {omega_min}");
}
