//! Parameter grids over case files: the expansion, the keys and values
//! the reader refuses before anything runs, and grid cases equal to the
//! files a user would edit by hand.

use std::path::{Path, PathBuf};

use offcrane::scenario::load_scenario;
use offcrane::sweep::{expand, parse_axis, SweepError};

fn example(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples").join(name)
}

fn axes(specs: &[&str]) -> Vec<offcrane::sweep::Axis> {
    specs.iter().map(|s| parse_axis(s).unwrap()).collect()
}

#[test]
fn specs_parse_into_keys_and_toml_values() {
    let a = parse_axis("sea.hs_m=1, 1.5,2").unwrap();
    assert_eq!(a.key, "sea.hs_m");
    assert_eq!(a.values, vec![toml::Value::Integer(1), toml::Value::Float(1.5), toml::Value::Integer(2)]);
    let b = parse_axis("shock_absorber=true,false").unwrap();
    assert_eq!(b.values, vec![toml::Value::Boolean(true), toml::Value::Boolean(false)]);
    let c = parse_axis("sea.spectrum=jonswap,\"pierson-moskowitz\"").unwrap();
    assert_eq!(c.values, vec![toml::Value::String("jonswap".into()), toml::Value::String("pierson-moskowitz".into())]);
    for bad in ["sea.hs_m", "=1,2", "sea..hs_m=1", "sea.hs_m=1,,2", "sea.hs_m=1 2"] {
        let e = parse_axis(bad).unwrap_err();
        assert!(matches!(e, SweepError::Spec { .. }) && e.to_string().starts_with(&format!("--grid {bad}:")), "{e}");
    }
}

#[test]
fn the_grid_is_the_cartesian_product_last_axis_fastest() {
    let lc5 = example("lc5-sea.toml");
    let cases = expand(&lc5, &axes(&["sea.hs_m=1.5,2.5", "load.mass_kg=10000,18000,25000"])).unwrap();
    assert_eq!(cases.len(), 6);
    let got: Vec<(f64, f64)> =
        cases.iter().map(|c| (c.scenario.case.sea.as_ref().unwrap().state.hs, c.scenario.case.load.mass)).collect();
    assert_eq!(got, vec![(1.5, 1e4), (1.5, 1.8e4), (1.5, 2.5e4), (2.5, 1e4), (2.5, 1.8e4), (2.5, 2.5e4)]);
    assert!(cases.iter().enumerate().all(|(i, c)| c.index == i));
    assert_eq!(cases[4].label(), "sea.hs_m = 2.5, load.mass_kg = 18000");
    // The case the file itself gives (Hs 2.5 m, 18 t) is the file's scenario.
    assert_eq!(cases[4].scenario, load_scenario(&lc5).unwrap().scenario);
    // No axes: the file's one case.
    let one = expand(&lc5, &[]).unwrap();
    assert_eq!(one.len(), 1);
    assert_eq!(one[0].scenario, cases[4].scenario);
}

#[test]
fn crane_keys_edit_the_crane_file_and_match_a_hand_edited_copy() {
    let lc2 = example("lc2.toml");
    let cases = expand(&lc2, &axes(&["crane.shock_absorber.s1_N=90000,110000", "shock_absorber=true,false"])).unwrap();
    assert_eq!(cases.len(), 4);
    assert_ne!(cases[0].scenario.crane, cases[2].scenario.crane);
    assert!(!cases[3].scenario.case.shock_absorber);
    // By hand: a copy of the crane file with the value edited.
    let dir = std::env::temp_dir().join(format!("offcrane-sweep-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let crane = std::fs::read_to_string(example("reference-crane.toml")).unwrap();
    let mut doc: toml_edit::DocumentMut = crane.parse().unwrap();
    doc["shock_absorber"]["s1_N"] = toml_edit::value(110_000.0);
    std::fs::write(dir.join("reference-crane.toml"), doc.to_string()).unwrap();
    std::fs::copy(&lc2, dir.join("lc2.toml")).unwrap();
    let by_hand = load_scenario(&dir.join("lc2.toml")).unwrap().scenario;
    assert_eq!(cases[2].scenario, by_hand);
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn bad_keys_and_values_stop_the_grid_with_the_readers_message() {
    let lc2 = example("lc2.toml");
    let err = |specs: &[&str]| expand(&lc2, &axes(specs)).unwrap_err().to_string();
    // An unknown key: the reader names it.
    let e = err(&["load.mass_kq=1000,2000"]);
    assert!(e.contains("grid case load.mass_kq = 1000") && e.contains("mass_kq"), "{e}");
    // A bad value in the second case: the case and the key.
    let e = err(&["load.mass_kg=1000,-5"]);
    assert!(!e.contains("line "), "no line of the generated text: {e}");
    assert!(e.contains("grid case load.mass_kg = -5") && e.contains("load.mass_kg") && e.contains("-5"), "{e}");
    // A key under a value that is not a table.
    let e = err(&["name.x=1"]);
    assert!(e.contains("grid key `name.x`: `name` is string, not a table"), "{e}");
    // The same key twice.
    let e = err(&["load.mass_kg=1000", "load.mass_kg=2000"]);
    assert!(e.contains("is given twice"), "{e}");
    // A missing case file names it.
    let e = expand(Path::new("no/such/case.toml"), &[]).unwrap_err().to_string();
    assert!(e.contains("no/such/case.toml") && e.contains("cannot read case file"), "{e}");
}
