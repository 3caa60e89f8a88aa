//! The sweep tab's unit tests.

use super::*;

#[test]
fn cells_columns_units_and_folders() {
    assert_eq!(cell_text("hook_load_max_N", "212345.6"), "212.35");
    assert_eq!(cell_text("hook_load_max_N.mean", "212345.6"), "212.35");
    assert_eq!(cell_text("dynamic_factor", "1.234567"), "1.2346");
    assert_eq!(cell_text("re_hit_probability", "0.25"), "0.250");
    assert_eq!(cell_text("load.mass_kg", "12000"), "12000");
    assert_eq!(cell_text("sa_stroke_max_m", ""), "–");
    assert_eq!(column_title("hook_load_max_N"), "hook_load_max_N (kN)");
    assert_eq!(column_title("sa_stroke_max_m.p90"), "sa_stroke_max_m.p90 (m)");
    assert_eq!(column_title("dynamic_factor"), "dynamic_factor");
    assert_eq!(column_title("status"), "status");
    let docs = KeyDocs::shipped();
    assert_eq!(key_unit(&docs, "load.mass_kg"), Some("kg"));
    assert_eq!(key_unit(&docs, "sea.hs_m"), Some("m"));
    assert_eq!(key_unit(&docs, "crane.boom.length_m"), Some("m"));
    assert_eq!(key_unit(&docs, "shock_absorber"), None);
    assert_eq!(default_folder(Path::new("examples/lc2.toml")), Path::new("examples/lc2-sweep"));
    assert_eq!(AxisText { key: " load.mass_kg ".into(), values: "1, 2".into() }.spec(), "load.mass_kg=1, 2");
}

#[test]
fn the_case_keys_are_its_dotted_leaves() {
    let p = crate::app::examples_dir().join("lc2.toml");
    let s = offcrane::load_scenario(&p).unwrap().scenario;
    let keys = case_keys(&s);
    for k in ["load.mass_kg", "shock_absorber", "run.t_end_s", "crane.shock_absorber.s1_N"] {
        assert!(keys.iter().any(|x| x == k), "{k} in {keys:?}");
    }
    assert!(!keys.iter().any(|k| k == "vessel.rest_position_m"), "arrays are left out");
}
