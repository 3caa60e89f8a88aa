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
    assert_eq!(
        AxisText { key: " load.mass_kg ".into(), values: "1, 2".into(), ..Default::default() }.spec(),
        "load.mass_kg=1, 2"
    );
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

/// The keys menu: every key of LC-5 once, grouped by its table, the top
/// level first and the tables in docs/scenario.md's order; a search finds
/// a key by a word of its meaning ("significant" for sea.hs_m) or of its
/// name, all words having to match.
#[test]
fn the_keys_menu_groups_and_searches() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples/lc5-sea.toml");
    let sc = offcrane::load_scenario(&path).unwrap().scenario;
    let keys = case_keys(&sc);
    let docs = KeyDocs::shipped();
    let groups = key_groups(&keys, &docs, "");
    assert_eq!(groups[0].0, "top level");
    let mut all: Vec<&str> = groups.iter().flat_map(|(_, k)| k.iter().copied()).collect();
    all.sort();
    let mut expected: Vec<&str> = keys.iter().map(String::as_str).collect();
    expected.sort();
    assert_eq!(all, expected, "every key once");
    for (g, members) in &groups {
        assert!(members.iter().all(|k| key_group(k) == *g), "{g}: {members:?}");
    }
    let order: Vec<usize> = groups[1..].iter().filter_map(|(g, _)| docs.table_order(g)).collect();
    assert!(order.windows(2).all(|w| w[0] <= w[1]), "the tables in the reference's order: {groups:?}");
    let find =
        |search: &str| -> Vec<&str> { key_groups(&keys, &docs, search).into_iter().flat_map(|(_, k)| k).collect() };
    assert!(find("significant").contains(&"sea.hs_m"), "{:?}", find("significant"));
    assert!(find("S1_N").contains(&"crane.shock_absorber.s1_N"), "case ignored");
    assert_eq!(find("sea significant wave"), ["sea.hs_m"]);
    assert!(find("no such words here").is_empty());
}
