//! A scenario error is one line of a few hundred characters at most, however
//! long the value, key, table name or path it quotes.

use std::path::{Path, PathBuf};

use offcrane::scenario::{parse_case, parse_crane, ScenarioError};

fn example(name: &str) -> String {
    std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples").join(name)).unwrap()
}

fn crane_error(text: &str) -> ScenarioError {
    parse_crane(text, Path::new("crane.toml")).unwrap_err()
}

fn assert_short(e: &ScenarioError, keeps: &[&str]) {
    let shown = e.to_string();
    assert!(shown.chars().count() <= 420, "{} characters: {}", shown.len(), &shown[..500.min(shown.len())]);
    assert!(!shown.contains('\n'), "{shown}");
    assert!(shown.contains("characters)"), "says what was cut: {shown}");
    for k in keeps {
        assert!(shown.contains(k), "expected {k:?} in {shown}");
    }
}

#[test]
fn a_megabyte_string_value_is_cut() {
    let mb = "v".repeat(1 << 20);
    let text = example("reference-crane.toml").replacen("mass_kg = 22000.0", &format!("mass_kg = \"{mb}\""), 1);
    let e = crane_error(&text);
    assert_short(&e, &["crane.toml: line ", "boom.mass_kg: invalid type: string \"vvvv", "expected f64"]);
}

#[test]
fn a_megabyte_key_or_table_name_is_cut() {
    let mb = "k".repeat(1 << 20);
    let key = example("reference-crane.toml").replacen("[boom]", &format!("[boom]\n{mb} = 1"), 1);
    assert_short(&crane_error(&key), &["boom.kkkk", "unknown field `kkkk", "expected one of `foot_pin_m`"]);
    let table = example("reference-crane.toml") + &format!("\n[{mb}]\nx = 1\n");
    assert_short(&crane_error(&table), &["unknown field `kkkk", "`hoist_winch`"]);
    // A key with spaces (quoted in TOML) is held to the line limit too.
    let spaced =
        example("reference-crane.toml").replacen("[boom]", &format!("[boom]\n\"{}\" = 1", "a b ".repeat(1 << 18)), 1);
    assert_short(&crane_error(&spaced), &["boom.a b a b", "unknown field"]);
}

#[test]
fn a_megabyte_path_keeps_its_head_and_tail() {
    let crane = parse_crane(&example("reference-crane.toml"), Path::new("reference-crane.toml")).unwrap();
    let long = PathBuf::from(format!("/tmp/{}/lc1.toml", "d".repeat(1 << 20)));
    let text = example("lc1.toml").replacen("t_end_s = 12.0", "t_end_s = -1.0", 1);
    let e = parse_case(&text, &long, crane).unwrap_err();
    assert_short(&e, &["/tmp/ddd", "ddd/lc1.toml: line ", "run.t_end_s: must be positive (> 0), got -1"]);
}

#[test]
fn a_warning_quoting_a_long_crane_name_is_cut() {
    let name = "n".repeat(1 << 20);
    let text = example("reference-crane.toml").replacen("safe_stroke_m = 0.05", "safe_stroke_m = 0.3", 1).replacen(
        "name = \"",
        &format!("name = \"{name}"),
        1,
    );
    let crane = parse_crane(&text, Path::new("crane.toml")).unwrap();
    let loaded = parse_case(&example("lc1.toml"), Path::new("lc1.toml"), crane).unwrap();
    assert!(!loaded.warnings.is_empty());
    for w in &loaded.warnings {
        assert!(w.len() < 500 && w.contains("more characters"), "{}", &w[..500.min(w.len())]);
    }
}
