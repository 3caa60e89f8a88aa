//! The crane file's `[capacity]`: the reference crane's rating as shipped,
//! the SWL table's interpolation against hand values, every rule refused
//! with a message naming the file, the key and the rule, the table written
//! back and read again, a crane inline in a case file, and the shipped
//! structural limits against the model's static loads at the SWL.

use std::path::{Path, PathBuf};

use nalgebra::Vector3;
use offcrane::description::{
    BoomStart, Capacity, CapacityError, CraneDescription, HoistDrive, LoadStart, RopeRating, Scenario, SpeedProfile,
};
use offcrane::model::CraneModel;
use offcrane::scenario::{crane_to_toml, load_crane, load_scenario, parse_crane, parse_scenario, to_toml};

fn examples() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples")
}

fn crane_path() -> PathBuf {
    examples().join("reference-crane.toml")
}

fn crane_text() -> String {
    std::fs::read_to_string(crane_path()).unwrap()
}

fn example(name: &str) -> Scenario {
    load_scenario(&examples().join(name)).unwrap_or_else(|e| panic!("{e}")).scenario
}

fn reference_capacity() -> Capacity {
    load_crane(&crane_path()).unwrap().capacity.expect("the reference crane has a [capacity]")
}

/// `text` with the value at the dotted key path `key` set to `value`
/// (TOML), or removed when `value` is `None`.
fn set(text: &str, key: &str, value: Option<&str>) -> String {
    let mut doc: toml_edit::DocumentMut = text.parse().unwrap();
    let (table, last) = key.rsplit_once('.').unwrap_or(("", key));
    let mut item = doc.as_item_mut();
    for part in table.split('.').filter(|p| !p.is_empty()) {
        item = &mut item[part];
    }
    match value {
        Some(v) => item[last] = toml_edit::Item::Value(v.parse().unwrap()),
        None => {
            item.as_table_like_mut().unwrap().remove(last).unwrap_or_else(|| panic!("{key} absent"));
        }
    }
    doc.to_string()
}

const RADII: [f64; 18] =
    [8.0, 9.0, 10.0, 12.0, 14.0, 16.0, 18.0, 20.0, 22.0, 24.0, 26.0, 28.0, 30.0, 32.0, 34.0, 36.0, 38.0, 40.0];
const SWL_KG: [f64; 18] = [
    73300.0, 73300.0, 66000.0, 55000.0, 47100.0, 41200.0, 36600.0, 33000.0, 30000.0, 27500.0, 25300.0, 23500.0,
    22000.0, 20600.0, 19400.0, 18300.0, 17300.0, 16500.0,
];

#[test]
fn the_reference_crane_holds_its_rating() {
    let c = reference_capacity();
    assert_eq!(c.swl_radius, RADII);
    assert_eq!(c.swl, SWL_KG);
    assert_eq!(c.hoist_rope, Some(RopeRating { minimum_breaking_load: 9.0e5, safety_factor: 5.0 }));
    assert_eq!(c.allowed_line_tension(), Some(1.8e5));
    assert_eq!(c.slew_bearing_tilting_moment, Some(1.2e7));
    assert_eq!(c.foot_pin_force, Some(2.3e6));
    assert_eq!(c.radius_range(), Some((8.0, 40.0)));
    // Moment-limited at SWL·r = 660 t·m, rounded down to 0.1 t, and capped
    // by four falls of the allowed line tension at 8 and 9 m.
    let g = 9.81;
    let rope_cap = 4.0 * c.allowed_line_tension().unwrap() / g;
    for (&r, &w) in RADII.iter().zip(&SWL_KG) {
        let by_moment = 660e3 / r;
        let expected = (by_moment.min(rope_cap) / 100.0).floor() * 100.0;
        assert_eq!(w, expected, "{r} m");
    }
    assert!(660e3 / 8.0 > rope_cap && 660e3 / 10.0 < rope_cap, "the rope caps the table at its short radii only");
    // 18 t at 22 m with EN 13852-1's ψ = 1.662 (LC-2's sea, docs/standards.md)
    // lies within the table, and not with the shock absorber locked (2.022).
    let at_22 = c.swl_at(22.0).unwrap();
    assert!((18_000.0 * 1.662..18_000.0 * 2.022).contains(&at_22), "{at_22}");
    // Every radius is in the crane's reach: the examples load without warnings.
    let crane = load_crane(&crane_path()).unwrap();
    assert_eq!(crane.validate().unwrap(), Vec::<String>::new());
    for r in RADII {
        assert!(crane.luffing_angle_for_radius(r).is_ok(), "{r} m");
    }
}

#[test]
fn the_swl_is_interpolated_linearly_between_the_table_s_points() {
    let c = reference_capacity();
    // At the table's points, its values exactly.
    for (&r, &w) in RADII.iter().zip(&SWL_KG) {
        assert_eq!(c.swl_at(r), Some(w), "{r} m");
    }
    // Between them, by hand: (w_a + w_b)/2 halfway, and so on.
    for (r, hand) in [
        (8.5, 73_300.0),
        (9.5, (73_300.0 + 66_000.0) / 2.0),
        (11.0, 60_500.0),
        (23.0, 28_750.0),
        (22.5, 30_000.0 - 2_500.0 / 4.0),
        (39.0, 16_900.0),
        (39.5, 16_700.0),
    ] {
        let w = c.swl_at(r).unwrap();
        assert!((w - hand).abs() < 1e-9, "{r} m: {w} vs {hand}");
    }
    // Outside the table, no rating.
    for r in [7.999, 0.0, -8.0, 40.001, 1e9, f64::NAN, f64::INFINITY] {
        assert_eq!(c.swl_at(r), None, "{r} m");
    }
    let e = c.rated_swl(45.0).unwrap_err();
    assert_eq!(e, CapacityError::NoRating { radius: 45.0, min: 8.0, max: 40.0 });
    assert_eq!(e.to_string(), "the crane has no rating at a working radius of 45 m: its SWL table covers 8 … 40 m");
    assert_eq!(c.rated_swl(31.0), Ok(21_300.0));

    // A two-point table made in code, and a crane without a rope rating.
    let line = Capacity {
        swl_radius: vec![10.0, 20.0],
        swl: vec![40_000.0, 20_000.0],
        hoist_rope: None,
        slew_bearing_tilting_moment: None,
        foot_pin_force: None,
    };
    assert_eq!(line.swl_at(12.5), Some(35_000.0));
    assert_eq!(line.swl_at(15.0), Some(30_000.0));
    assert_eq!(line.swl_at(20.0), Some(20_000.0));
    assert_eq!(line.allowed_line_tension(), None);
    // A table that breaks the rules (made in code, not validated) gives
    // answers or None, never a panic.
    let broken = Capacity { swl_radius: vec![20.0, 10.0, 10.0], swl: vec![1.0], ..line.clone() };
    let _ = (broken.swl_at(15.0), broken.swl_at(20.0), broken.swl_at(10.0));
    let empty = Capacity { swl_radius: vec![], swl: vec![], ..line };
    assert_eq!((empty.swl_at(10.0), empty.radius_range()), (None, None));
    assert!(empty.rated_swl(10.0).is_err());
}

/// The reference crane with `key` (under `capacity.`) set to `value` (or
/// removed) is refused: the error names the crane file, the key
/// `capacity.<field>`, a line, and every one of `words`; in one case file
/// with the crane inline, the same under `crane.capacity.<field>`.
fn refused(key: &str, value: Option<&str>, field: &str, words: &[&str]) {
    let path = crane_path();
    let text = set(&crane_text(), &format!("capacity.{key}"), value);
    let e = parse_crane(&text, &path).expect_err(key);
    let shown = e.to_string();
    assert_eq!(e.file, path, "{shown}");
    assert_eq!(e.field.as_deref(), Some(format!("capacity.{field}").as_str()), "{shown}");
    assert!(e.line.is_some(), "{shown}");
    assert!(shown.starts_with(&format!("{}: line ", path.display())), "{shown}");
    for w in words {
        assert!(e.message.contains(w), "`{w}` not in: {shown}");
    }
    assert!(!shown.contains('\n'), "{shown}");
    println!("{shown}");

    let one = to_toml(&example("lc1.toml"));
    let one = set(&one, &format!("crane.capacity.{key}"), value);
    let e = parse_scenario(&one, Path::new("one.toml")).expect_err(key);
    assert_eq!(e.file, Path::new("one.toml"), "{e}");
    assert_eq!(e.field.as_deref(), Some(format!("crane.capacity.{field}").as_str()), "{e}");
    assert!(e.line.is_some(), "{e}");
    for w in words {
        assert!(e.message.contains(w), "`{w}` not in: {e}");
    }
}

#[test]
fn each_rule_is_refused_naming_the_file_the_key_and_the_rule() {
    // The radii: strictly increasing, two at least, each a length.
    refused(
        "swl_radius_m",
        Some(
            "[8.0, 9.0, 9.0, 12.0, 14.0, 16.0, 18.0, 20.0, 22.0, 24.0, 26.0, 28.0, 30.0, 32.0, 34.0, 36.0, 38.0, 40.0]",
        ),
        "swl_radius_m",
        &["must increase strictly", "element 3 (9 m) is not greater than element 2 (9 m)"],
    );
    refused(
        "swl_radius_m",
        Some("[8.0, 9.0, 10.0, 12.0, 14.0, 16.0, 18.0, 20.0, 22.0, 24.0, 26.0, 28.0, 30.0, 32.0, 34.0, 40.0, 38.0, 36.0]"),
        "swl_radius_m",
        &["must increase strictly", "element 17 (38 m) is not greater than element 16 (40 m)"],
    );
    refused("swl_radius_m", Some("[22.0]"), "swl_radius_m", &["must hold 2 to 1000 working radii", "got 1"]);
    refused("swl_radius_m", Some("[]"), "swl_radius_m", &["got 0"]);
    refused(
        "swl_radius_m",
        Some("[-8.0, 9.0, 10.0, 12.0, 14.0, 16.0, 18.0, 20.0, 22.0, 24.0, 26.0, 28.0, 30.0, 32.0, 34.0, 36.0, 38.0, 40.0]"),
        "swl_radius_m",
        &["element 1 must be positive (> 0), got -8", "between 1e-3 and 1e4 m"],
    );
    // The loads: one per radius, each positive and within the load's bound.
    refused(
        "swl_kg",
        Some("[73300.0, 73300.0, 66000.0]"),
        "swl_kg",
        &["one safe working load per radius", "it has 3 values, swl_radius_m has 18"],
    );
    refused(
        "swl_kg",
        Some(
            "[73300.0, 73300.0, 66000.0, -55000.0, 47100.0, 41200.0, 36600.0, 33000.0, 30000.0, 27500.0, 25300.0, \
             23500.0, 22000.0, 20600.0, 19400.0, 18300.0, 17300.0, 16500.0]",
        ),
        "swl_kg",
        &["element 4 must be positive (> 0), got -55000", "between 0.1 and 1e10 kg"],
    );
    refused(
        "swl_kg",
        Some(
            "[73300.0, 73300.0, 66000.0, 55000.0, 47100.0, 41200.0, 36600.0, 33000.0, 30000.0, 27500.0, 25300.0, \
             23500.0, 22000.0, 20600.0, 19400.0, 18300.0, 17300.0, 0.0]",
        ),
        "swl_kg",
        &["element 18 must be positive (> 0), got 0"],
    );
    refused("swl_kg", None, "swl_kg", &["missing field `swl_kg`"]);
    refused("swl_radius_m", None, "swl_radius_m", &["missing field `swl_radius_m`"]);
    // The rope: a safety factor above 1, a breaking load in its bound, both or neither.
    refused(
        "hoist_rope_safety_factor",
        Some("1.0"),
        "hoist_rope_safety_factor",
        &["between 1 and 100 (1 excluded), got 1"],
    );
    refused("hoist_rope_safety_factor", Some("0.5"), "hoist_rope_safety_factor", &["got 0.5"]);
    refused("hoist_rope_safety_factor", Some("-5.0"), "hoist_rope_safety_factor", &["must be positive (> 0), got -5"]);
    refused("hoist_rope_mbl_N", Some("1e10"), "hoist_rope_mbl_N", &["between 100 and 1e9 N", "got 1e10"]);
    refused(
        "hoist_rope_safety_factor",
        None,
        "hoist_rope_safety_factor",
        &["missing required key with hoist_rope_mbl_N", "hoist_rope_mbl_N / hoist_rope_safety_factor"],
    );
    refused("hoist_rope_mbl_N", None, "hoist_rope_mbl_N", &["missing required key with hoist_rope_safety_factor"]);
    // The structural limits.
    refused(
        "slew_bearing_tilting_moment_N_m",
        Some("-1.2e7"),
        "slew_bearing_tilting_moment_N_m",
        &["must be positive (> 0)", "between 1 and 1e12 N·m"],
    );
    refused("foot_pin_force_N", Some("1e11"), "foot_pin_force_N", &["between 1 and 1e10 N", "got 1e11"]);
    refused("foot_pin_force_N", Some("nan"), "foot_pin_force_N", &["finite"]);
    // A misspelt or unknown key, and a value of the wrong type.
    refused("swl_t", Some("[30.0, 20.0]"), "swl_t", &["unknown field `swl_t`", "expected one of `swl_radius_m`"]);
    refused("swl_kg", Some("30000.0"), "swl_kg", &["invalid type"]);
}

#[test]
fn the_optional_limits_may_be_left_out() {
    let mut text = crane_text();
    for key in ["hoist_rope_mbl_N", "hoist_rope_safety_factor", "slew_bearing_tilting_moment_N_m", "foot_pin_force_N"] {
        text = set(&text, &format!("capacity.{key}"), None);
    }
    let c = parse_crane(&text, &crane_path()).unwrap().capacity.unwrap();
    assert_eq!((c.hoist_rope, c.slew_bearing_tilting_moment, c.foot_pin_force), (None, None, None));
    assert_eq!(c.allowed_line_tension(), None);
    assert_eq!(c.swl, SWL_KG);
    // Integers are numbers too.
    let text = set(&text, "capacity.swl_radius_m", Some("[10, 20.5]"));
    let text = set(&text, "capacity.swl_kg", Some("[40000, 20000]"));
    let c = parse_crane(&text, &crane_path()).unwrap().capacity.unwrap();
    assert_eq!((c.swl_radius, c.swl), (vec![10.0, 20.5], vec![40_000.0, 20_000.0]));
    // Without the table the crane has no rating.
    let mut doc: toml_edit::DocumentMut = crane_text().parse().unwrap();
    doc.remove("capacity").unwrap();
    assert_eq!(parse_crane(&doc.to_string(), &crane_path()).unwrap().capacity, None);
}

#[test]
fn the_rating_is_written_back_and_reads_the_same() {
    let sc = example("lc2.toml");
    let text = to_toml(&sc);
    assert!(text.contains("[crane.capacity]"), "{text}");
    let back = parse_scenario(&text, &examples().join("written.toml")).unwrap().scenario;
    assert_eq!(back, sc);
    assert_eq!(to_toml(&back), text, "writing is idempotent");
    let crane_text = crane_to_toml(&sc.crane);
    assert_eq!(parse_crane(&crane_text, Path::new("c.toml")).unwrap(), sc.crane);

    // Partial ratings and values that are not short decimals, bit for bit.
    let mut crane = sc.crane.clone();
    let third = 1.0 / 3.0;
    crane.capacity = Some(Capacity {
        swl_radius: vec![5.0 + third, 12.345678901234567, 30.1],
        swl: vec![1e5 * third, 12_345.678, 0.1],
        hoist_rope: Some(RopeRating { minimum_breaking_load: 123_456.789, safety_factor: 1.0 + f64::EPSILON }),
        slew_bearing_tilting_moment: None,
        foot_pin_force: Some(2.0 / 3.0 * 1e6),
    });
    let back = parse_crane(&crane_to_toml(&crane), Path::new("c.toml")).unwrap();
    assert_eq!(back, crane);
    assert_eq!(crane.validate().unwrap(), Vec::<String>::new());
    // No rating: no table written.
    crane.capacity = None;
    let text = crane_to_toml(&crane);
    assert!(!text.contains("capacity"), "{text}");
    assert_eq!(parse_crane(&text, Path::new("c.toml")).unwrap(), crane);

    // JSON of a crane from before [capacity] existed reads as no rating.
    let mut json: serde_json::Value = serde_json::to_value(&sc.crane).unwrap();
    json.as_object_mut().unwrap().remove("capacity");
    let old: CraneDescription = serde_json::from_value(json).unwrap();
    assert_eq!(old.capacity, None);
    let json = serde_json::to_string(&sc.crane).unwrap();
    assert_eq!(serde_json::from_str::<CraneDescription>(&json).unwrap(), sc.crane);
}

#[test]
fn validate_holds_a_rating_made_in_code_to_the_file_s_rules() {
    let sc = example("lc1.toml");
    let rating = |f: &dyn Fn(&mut Capacity)| {
        let mut s = sc.clone();
        f(s.crane.capacity.as_mut().unwrap());
        s.validate()
    };
    for (edit, key, words) in [
        (
            Box::new(|c: &mut Capacity| c.swl_radius.swap(3, 4)) as Box<dyn Fn(&mut Capacity)>,
            "crane.capacity.swl_radius_m",
            "element 5 (12 m) is not greater than element 4 (14 m)",
        ),
        (
            Box::new(|c: &mut Capacity| {
                c.swl.pop();
            }),
            "crane.capacity.swl_kg",
            "it has 17 values, swl_radius_m has 18",
        ),
        (Box::new(|c: &mut Capacity| c.swl[0] = -1.0), "crane.capacity.swl_kg", "element 1 must be positive"),
        (
            Box::new(|c: &mut Capacity| c.hoist_rope.as_mut().unwrap().safety_factor = 1.0),
            "crane.capacity.hoist_rope_safety_factor",
            "(1 excluded), got 1",
        ),
        (
            Box::new(|c: &mut Capacity| c.foot_pin_force = Some(f64::INFINITY)),
            "crane.capacity.foot_pin_force_N",
            "finite",
        ),
    ] {
        let e = rating(&*edit).expect_err(key);
        assert_eq!(e.key, key, "{e}");
        assert!(e.message.contains(words), "`{words}` not in: {e}");
        let mut crane = sc.crane.clone();
        edit(crane.capacity.as_mut().unwrap());
        assert_eq!(crane.validate().unwrap_err(), e, "CraneDescription::validate says the same");
    }
    // A radius beyond the crane's reach (2 … 42 m) is accepted with a
    // warning, with the shock absorber working or locked.
    let mut far = sc.clone();
    let c = far.crane.capacity.as_mut().unwrap();
    c.swl_radius.extend([42.0, 45.0]);
    c.swl.extend([15_000.0, 14_000.0]);
    for sa in [true, false] {
        far.case.shock_absorber = sa;
        let w = far.validate().unwrap().join("\n");
        assert!(
            w.contains("capacity.swl_radius_m")
                && w.contains("42 m, 45 m")
                && w.contains("2.000 to 42.000 m")
                && w.contains("never used"),
            "{w}"
        );
    }
    assert!(!far.crane.validate().unwrap().is_empty());
}

#[test]
fn a_case_file_with_the_crane_inline_under_crane_capacity_works() {
    // examples/lc1.toml with the crane file's text under [crane]: every
    // table header `[x]` becomes `[crane.x]`, the top-level keys go under
    // [crane], and `crane = "…"` goes.
    let case = std::fs::read_to_string(examples().join("lc1.toml")).unwrap();
    let case: String = case.lines().filter(|l| !l.starts_with("crane =")).map(|l| format!("{l}\n")).collect();
    let mut inline = String::from("\n[crane]\n");
    for l in crane_text().lines() {
        match l.strip_prefix('[') {
            Some(rest) => inline.push_str(&format!("[crane.{rest}\n")),
            None => inline.push_str(&format!("{l}\n")),
        }
    }
    assert!(inline.contains("[crane.capacity]"));
    let text = format!("{case}{inline}");
    let file = examples().join("inline.toml");
    let loaded = parse_scenario(&text, &file).unwrap_or_else(|e| panic!("{e}"));
    assert!(loaded.warnings.is_empty(), "{:?}", loaded.warnings);
    assert_eq!(loaded.scenario, example("lc1.toml"));
    assert_eq!(loaded.scenario.crane.capacity.as_ref().unwrap().swl_at(22.0), Some(30_000.0));
    // An error inside it names the case file and the key under crane.
    let bad = text.replacen("hoist_rope_safety_factor = 5.0", "hoist_rope_safety_factor = 1.0", 1);
    let e = parse_scenario(&bad, &file).unwrap_err();
    assert_eq!(e.field.as_deref(), Some("crane.capacity.hoist_rope_safety_factor"), "{e}");
    let line = bad.lines().position(|l| l.starts_with("hoist_rope_safety_factor")).unwrap() + 1;
    assert_eq!(e.line, Some(line), "{e}");
    assert!(e
        .to_string()
        .starts_with(&format!("{}: line {line}: crane.capacity.hoist_rope_safety_factor: ", file.display())));
}

/// The rigid crane at rest with `mass` hanging 25 m below the tip, the
/// boom started at `radius`: the static line tension, the slew bearing's
/// tilting moment and the foot pin's force.
fn statics_at(radius: f64, mass: f64) -> (f64, f64, f64) {
    let mut sc = example("lc1.toml");
    sc.case.boom = BoomStart::Radius(radius);
    sc.case.load.mass = mass;
    sc.case.load.start = LoadStart::InAir { below_tip: 25.0, offset: Vector3::zeros() };
    sc.case.hoist = HoistDrive::Kinematic(SpeedProfile::STILL);
    let mut model = CraneModel::new(&sc).unwrap();
    let y = model.initial_state().unwrap().y;
    let line = model.observe(0.0, &y).hoist.tension;
    let r = model.reactions(0.0, &y);
    (line, r.slew_moment.x.hypot(r.slew_moment.y), r.pin_force.norm())
}

/// docs/scenario.md: the bearing and pin limits are 1.25 times the largest
/// static load of the model at the SWL over the table, rounded up to two
/// significant digits; the static line pull at the SWL stays within the
/// allowed line tension, which the table reaches at 8 and 9 m.
#[test]
fn the_shipped_limits_are_the_static_loads_at_the_swl_with_the_stated_margin() {
    let c = reference_capacity();
    let allowed = c.allowed_line_tension().unwrap();
    let (mut tilt_max, mut pin_max) = (0.0f64, 0.0f64);
    for (&r, &w) in c.swl_radius.iter().zip(&c.swl) {
        let (line, tilt, pin) = statics_at(r, w);
        // The static line pull is the weight over the four falls.
        assert!((line - w * 9.81 / 4.0).abs() < 1e-6 * line, "{r} m: {line}");
        assert!(line <= allowed, "{r} m: {line} N");
        if r <= 9.0 {
            assert!(line > 0.998 * allowed, "{r} m: the rope caps the table there, {line} N");
        }
        tilt_max = tilt_max.max(tilt);
        pin_max = pin_max.max(pin);
    }
    let margin = 1.25;
    for (limit, max, what) in [
        (c.slew_bearing_tilting_moment.unwrap(), tilt_max, "tilting moment"),
        (c.foot_pin_force.unwrap(), pin_max, "foot pin force"),
    ] {
        let ratio = limit / (margin * max);
        assert!((1.0..1.05).contains(&ratio), "{what}: limit {limit:e}, 1.25 × {max:e}, ratio {ratio}");
    }
    // The values docs/scenario.md quotes.
    assert!((tilt_max - 9.51e6).abs() < 0.005e6, "{tilt_max:e}");
    assert!((pin_max - 1.79e6).abs() < 0.005e6, "{pin_max:e}");
    assert_eq!(statics_at(40.0, 16_500.0).1, tilt_max, "largest at 40 m");
    assert_eq!(statics_at(9.0, 73_300.0).2, pin_max, "largest at 9 m");
}

/// The percentages docs/scenario.md quotes for LC-2 beside the rating.
#[test]
fn lc2_beside_the_reference_rating() {
    let c = reference_capacity();
    let percent = |peak: f64, limit: f64| (100.0 * peak / limit).round();
    for (sa, line, tilt, pin) in [(true, 36.0, 82.0, 55.0), (false, 39.0, 99.0, 62.0)] {
        let mut sc = example("lc2.toml");
        sc.case.shock_absorber = sa;
        let s = offcrane::simulate::run(&sc, &mut |_| {}).unwrap_or_else(|e| panic!("{e}")).summary;
        let got = (
            percent(s.hoist_tension_max_N, c.allowed_line_tension().unwrap()),
            percent(s.slew_bearing.tilting_moment_max_N_m, c.slew_bearing_tilting_moment.unwrap()),
            percent(s.foot_pin.force_max_N, c.foot_pin_force.unwrap()),
        );
        assert_eq!(got, (line, tilt, pin), "shock absorber {sa}: {s:?}");
    }
}
