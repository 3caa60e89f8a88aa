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
