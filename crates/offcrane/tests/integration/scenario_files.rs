//! The shipped scenario files load with the numbers of docs/reference-crane.md,
//! and bad files are refused with messages that name the file, the key and
//! the rule.

use std::f64::consts::PI;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicUsize, Ordering};

use offcrane::description::{
    Characteristic, CharacteristicParameters, HoistDrive, IntegratorChoice, LoadStart, Scenario, SpeedProfile,
};
use offcrane::scenario::{
    case_to_toml, crane_to_toml, file_kind, load_crane, load_scenario, parse_case, parse_crane, parse_scenario,
    to_toml, FileKind, Loaded, ScenarioError,
};

const EXAMPLES: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../../examples");

fn example(name: &str) -> PathBuf {
    Path::new(EXAMPLES).join(name)
}

fn example_text(name: &str) -> String {
    std::fs::read_to_string(example(name)).unwrap()
}

fn load(name: &str) -> Loaded {
    load_scenario(&example(name)).unwrap_or_else(|e| panic!("{e}"))
}

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-12 * b.abs().max(1.0)
}

/// A fresh folder under the system temp dir.
fn temp_dir() -> PathBuf {
    static COUNT: AtomicUsize = AtomicUsize::new(0);
    let n = COUNT.fetch_add(1, Ordering::SeqCst);
    let dir = std::env::temp_dir().join(format!("offcrane-scenario-test-{}-{n}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// `text` with the one line that starts with `old` (after indentation)
/// replaced by `new` (several lines allowed; empty deletes it).
fn edit(text: &str, old: &str, new: &str) -> String {
    let hits = text.lines().filter(|l| l.trim_start().starts_with(old)).count();
    assert_eq!(hits, 1, "`{old}` must start exactly one line");
    let mut out = String::new();
    for l in text.lines() {
        if l.trim_start().starts_with(old) {
            if !new.is_empty() {
                out.push_str(new);
                out.push('\n');
            }
        } else {
            out.push_str(l);
            out.push('\n');
        }
    }
    out
}

/// Writes a crane file and a case file into a fresh folder; returns the
/// case path and the crane path.
fn write_pair(crane: &str, case: &str) -> (PathBuf, PathBuf) {
    let dir = temp_dir();
    let crane_path = dir.join("reference-crane.toml");
    let case_path = dir.join("case.toml");
    std::fs::write(&crane_path, crane).unwrap();
    std::fs::write(&case_path, case).unwrap();
    (case_path, crane_path)
}

fn crane_error(crane_text: &str) -> (ScenarioError, PathBuf) {
    let (case, crane) = write_pair(crane_text, &example_text("lc1.toml"));
    let e = load_scenario(&case).expect_err("the bad crane file must be refused");
    let _ = std::fs::remove_dir_all(case.parent().unwrap());
    (e, crane)
}

fn case_error(case_text: &str) -> (ScenarioError, PathBuf) {
    let (case, _) = write_pair(&example_text("reference-crane.toml"), case_text);
    let e = load_scenario(&case).expect_err("the bad case file must be refused");
    let _ = std::fs::remove_dir_all(case.parent().unwrap());
    (e, case)
}

/// The error names `file`, `field`, and its message contains every one of
/// `words`; its display is one line containing all three.
fn assert_names(e: &ScenarioError, file: &Path, field: &str, words: &[&str]) {
    let shown = e.to_string();
    assert_eq!(e.file, file, "{shown}");
    assert_eq!(e.field.as_deref(), Some(field), "{shown}");
    assert!(shown.contains(&file.display().to_string()), "{shown}");
    assert!(shown.contains(field), "{shown}");
    for w in words {
        assert!(e.message.contains(w), "`{w}` not in: {shown}");
    }
    assert!(!shown.contains('\n'), "not one line: {shown}");
    println!("{shown}");
}

// ---------------------------------------------------------------------------
// The shipped examples
// ---------------------------------------------------------------------------

#[test]
fn reference_crane_holds_the_numbers_of_reference_crane_md() {
    let c = load_crane(&example("reference-crane.toml")).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(c.gravity, 9.81);
    assert_eq!(c.structural_damping_time, 0.002);
    assert_eq!((c.pedestal.height, c.pedestal.mass, c.pedestal.radius), (14.0, 42_000.0, 1.5));
    assert_eq!((c.pedestal.bending_stiffness, c.pedestal.torsional_stiffness), (8.9e10, 6.9e10));
    assert_eq!(c.king.mass, 60_000.0);
    assert_eq!(c.king.centre_of_mass.as_slice(), &[-2.5, 0.0, 3.0]);
    assert_eq!(c.king.inertia.as_slice(), &[4.0e5, 6.0e5, 6.0e5]);
    assert_eq!(c.a_frame.foot.as_slice(), &[-1.0, 0.0, 0.0]);
    assert_eq!((c.a_frame.height, c.a_frame.mass, c.a_frame.radius_of_gyration), (16.0, 10_000.0, 0.5));
    assert_eq!(c.a_frame.bending_stiffness, 5.0e10);
    assert_eq!(c.boom.foot_pin.as_slice(), &[2.0, 0.0, 2.5]);
    assert_eq!((c.boom.length, c.boom.mass, c.boom.radius_of_gyration), (40.0, 22_000.0, 0.8));
    assert_eq!(
        (c.boom.bending_stiffness_luffing, c.boom.bending_stiffness_slewing, c.boom.torsional_stiffness),
        (3.0e10, 2.0e10, 4.0e9)
    );
    let sa = &c.shock_absorber;
    assert_eq!(sa.sheave_mass, 800.0);
    assert_eq!(sa.rest_position.as_slice(), &[6.0, 0.0, 1.2]);
    let ch = &sa.characteristic;
    assert_eq!((ch.s1(), ch.s2(), ch.delta1(), ch.delta2(), ch.a()), (97_500.0, 136_500.0, 0.02, 0.52, 1.1));
    assert!(close(ch.s2(), 1.4 * ch.s1()));
    assert_eq!((sa.damping, sa.max_stroke, sa.stop_stiffness, sa.safe_stroke), (2.0e4, 0.65, 1.0e9, 0.05));
    let h = &c.hoist_rope;
    assert_eq!((h.ea, h.damping_time, h.drum_radius, h.falls), (6.0e7, 0.005, 0.5, 4));
    assert_eq!(h.drum.as_slice(), &[-3.5, 0.0, 1.5]);
    assert_eq!(h.guide_sheave.as_slice(), &[0.0, 0.0, 1.2]);
    assert_eq!(h.tip_sheave.as_slice(), &[40.0, 0.0, 0.0]);
    let l = &c.luffing_rope;
    assert_eq!((l.ea, l.damping_time, l.falls), (6.0e7, 0.005, 8));
    assert_eq!(l.drum.as_slice(), &[-3.5, 0.0, 3.0]);
    assert_eq!(l.bridle.as_slice(), &[39.0, 0.0, 1.0]);
    assert!(close(l.reference_angle, PI / 3.0));
    let w = &c.hoist_winch;
    assert_eq!((w.drum_inertia, w.stall_torque, w.rated_speed, w.no_load_speed), (2500.0, 33_100.0, 2.9, 3.7));
}

fn assert_common_case(l: &Loaded, t_end: f64) {
    assert!(l.warnings.is_empty(), "{:?}", l.warnings);
    let c = &l.scenario.case;
    assert!(c.shock_absorber);
    assert_eq!(c.run.t_end, t_end);
    assert_eq!(c.run.output_interval, 0.002);
    assert_eq!(c.run.integrator, IntegratorChoice::Adaptive { rtol: 1e-7, atol: 1e-9 });
    assert_eq!(c.vessel.rest_position.as_slice(), &[22.0, 0.0, -20.0]);
    assert_eq!(c.load.mass, 18_000.0);
    assert_eq!(c.load.resting_point.as_slice(), &[0.0, 0.0, 2.0]);
    assert_eq!(c.luffing, SpeedProfile::STILL);
    assert_eq!(l.scenario.crane.boom.mass, 22_000.0);
}

#[test]
fn lc1_and_lc2() {
    let kinematic = HoistDrive::Kinematic(SpeedProfile { speed: 0.4, ramp: 0.5, start: 0.0, stop: None });
    let lc1 = load("lc1.toml");
    assert_common_case(&lc1, 12.0);
    let c = &lc1.scenario.case;
    assert_eq!(c.name, "LC-1");
    assert_eq!(c.hoist, kinematic);
    assert_eq!(c.load.start, LoadStart::OnDeck { slack: 1.0 });
    assert_eq!(c.slew, SpeedProfile::STILL);
    assert!(c.base.series.iter().chain(c.vessel.series.iter()).all(Vec::is_empty));
    assert_eq!(c.base.rest_position.as_slice(), &[0.0; 3]);

    let lc2 = load("lc2.toml");
    assert_common_case(&lc2, 12.0);
    let c = &lc2.scenario.case;
    assert_eq!(c.name, "LC-2");
    assert_eq!(c.hoist, kinematic);
    assert!(c.base.series.iter().all(Vec::is_empty));
    let heave = &c.vessel.series[2];
    assert_eq!(heave.len(), 1);
    assert_eq!(heave[0].amplitude, 0.75);
    assert!(close(heave[0].omega, 2.0 * PI / 6.0));
    assert_eq!(heave[0].phase, 0.0);
    for (i, s) in c.vessel.series.iter().enumerate() {
        assert_eq!(s.is_empty(), i != 2, "series {i}");
    }
}

#[test]
fn lc3() {
    let l = load("lc3.toml");
    assert_common_case(&l, 30.0);
    let c = &l.scenario.case;
    assert_eq!(c.hoist, HoistDrive::Force);
    assert_eq!(c.load.start, LoadStart::OnDeck { slack: 1.0 });
    let [surge, sway, heave, roll, pitch, yaw] = &c.base.series;
    assert!(surge.is_empty() && sway.is_empty() && yaw.is_empty());
    assert_eq!((heave[0].amplitude, heave[0].phase), (0.4, 0.0));
    assert!(close(heave[0].omega, 2.0 * PI / 8.0));
    assert!(close(roll[0].amplitude, 1.5 * PI / 180.0));
    assert!(close(roll[0].omega, 2.0 * PI / 10.0));
    assert_eq!(roll[0].phase, 0.5);
    assert!(close(pitch[0].amplitude, 0.8 * PI / 180.0));
    assert!(close(pitch[0].omega, 2.0 * PI / 7.0));
    let [surge, sway, heave, roll, pitch, yaw] = &c.vessel.series;
    assert!(surge.is_empty() && roll.is_empty() && pitch.is_empty() && yaw.is_empty());
    assert_eq!((heave[0].amplitude, heave[0].phase), (1.0, 1.0));
    assert!(close(heave[0].omega, 2.0 * PI / 7.0));
    assert_eq!(sway[0].amplitude, 0.3);
    assert!(close(sway[0].omega, 2.0 * PI / 9.0));
    // 2 °/s from 15 s to 20 s: 10° in all.
    let s = c.slew;
    assert!(close(s.speed, 2.0 * PI / 180.0));
    assert_eq!((s.ramp, s.start, s.stop), (0.0, 15.0, Some(20.0)));
    assert!(close(s.speed * (s.stop.unwrap() - s.start), 10.0 * PI / 180.0));
}

#[test]
fn lc4() {
    let l = load("lc4.toml");
    assert_common_case(&l, 10.0);
    let c = &l.scenario.case;
    assert_eq!(c.hoist, HoistDrive::Force);
    assert_eq!(c.load.start, LoadStart::FixedToDeck { slack: 1.0 });
    assert_eq!(c.slew, SpeedProfile::STILL);
    assert!(c.base.series.iter().chain(c.vessel.series.iter()).all(Vec::is_empty));
}

#[test]
fn defaults_of_a_minimal_case() {
    let crane = load_crane(&example("reference-crane.toml")).unwrap();
    let text =
        "name = \"min\"\ncrane = \"x.toml\"\n[run]\nt_end_s = 1.0\n[vessel]\nrest_position_m = [22.0, 0.0, -20.0]\n\
                [load]\nmass_kg = 1000.0\nstart = \"in_air\"\nbelow_tip_m = 10.0\n[hoist]\ndrive = \"force\"\n";
    let l = parse_case(text, Path::new("min.toml"), crane).unwrap_or_else(|e| panic!("{e}"));
    let c = &l.scenario.case;
    assert_eq!(c.description, "");
    assert!(c.shock_absorber);
    assert_eq!(c.run.integrator, IntegratorChoice::Adaptive { rtol: 1e-7, atol: 1e-9 });
    assert_eq!(c.run.output_interval, 0.002);
    assert_eq!(c.load.resting_point.as_slice(), &[0.0, 0.0, 2.0]);
    assert_eq!(c.load.start, LoadStart::InAir { below_tip: 10.0, offset: nalgebra::Vector3::zeros() });
    assert_eq!(c.base, Default::default());

    let crane = load_crane(&example("reference-crane.toml")).unwrap();
    let rk4 = edit(text, "t_end_s", "t_end_s = 1.0\nintegrator = \"rk4\"");
    let l = parse_case(&rk4, Path::new("min.toml"), crane).unwrap();
    assert_eq!(l.scenario.case.run.integrator, IntegratorChoice::Rk4 { step: 1e-4 });
}

#[test]
fn defaults_of_the_crane_file() {
    let text = edit(&example_text("reference-crane.toml"), "gravity_m_s2", "");
    let text = edit(&text, "safe_stroke_m", "");
    let c = parse_crane(&text, Path::new("c.toml")).unwrap();
    assert_eq!((c.gravity, c.shock_absorber.safe_stroke), (9.81, 0.05));
}

#[test]
fn working_stroke_into_the_safety_stroke_is_a_warning() {
    let crane = edit(&example_text("reference-crane.toml"), "delta2_m", "delta2_m = 0.62");
    let (case, _) = write_pair(&crane, &example_text("lc1.toml"));
    let l = load_scenario(&case).unwrap_or_else(|e| panic!("{e}"));
    let _ = std::fs::remove_dir_all(case.parent().unwrap());
    assert_eq!(l.warnings.len(), 1);
    assert!(l.warnings[0].contains("shock_absorber.delta2_m"), "{}", l.warnings[0]);
    assert!(l.warnings[0].contains("0.62"), "{}", l.warnings[0]);
}

// ---------------------------------------------------------------------------
// Bad files
// ---------------------------------------------------------------------------

#[test]
fn unknown_key_in_the_crane_file() {
    let text = edit(&example_text("reference-crane.toml"), "mass_kg = 22000.0", "mass_kg = 22000.0\nmas_kg = 1.0");
    let (e, crane) = crane_error(&text);
    assert_names(&e, &crane, "boom.mas_kg", &["unknown field `mas_kg`", "mass_kg"]);
    assert!(e.line.is_some());
}

#[test]
fn unknown_key_in_the_case_file() {
    let text =
        edit(&example_text("lc2.toml"), "heave", "heave = [{ amplitude_m = 0.75, period_s = 6.0, phase_deg = 0.0 }]");
    let (e, case) = case_error(&text);
    assert_names(&e, &case, "vessel.heave[0].phase_deg", &["unknown field `phase_deg`"]);
    let line = text.lines().position(|l| l.contains("phase_deg")).unwrap() + 1;
    assert_eq!(e.line, Some(line));
    assert!(e.to_string().contains(&format!("line {line}")));

    let text = edit(&example_text("lc1.toml"), "shock_absorber", "shock_absorber = true\nshock_absorbr = true");
    let (e, case) = case_error(&text);
    assert_names(&e, &case, "shock_absorbr", &["unknown field"]);
}

#[test]
fn missing_required_field() {
    let text = edit(&example_text("reference-crane.toml"), "delta1_m", "");
    let (e, crane) = crane_error(&text);
    assert_names(&e, &crane, "shock_absorber.delta1_m", &["missing field `delta1_m`"]);

    let text = edit(&example_text("lc1.toml"), "t_end_s", "");
    let (e, case) = case_error(&text);
    assert_names(&e, &case, "run.t_end_s", &["missing field"]);

    let text = edit(&example_text("lc1.toml"), "rest_position_m", "");
    let (e, case) = case_error(&text);
    assert_names(&e, &case, "vessel.rest_position_m", &["missing required key"]);

    let text = edit(&example_text("lc1.toml"), "hook_speed_m_s", "");
    let (e, case) = case_error(&text);
    assert_names(&e, &case, "hoist.hook_speed_m_s", &["missing required key", "kinematic"]);
}

#[test]
fn negative_mass() {
    let text = edit(&example_text("reference-crane.toml"), "mass_kg = 22000.0", "mass_kg = -22000.0");
    let (e, crane) = crane_error(&text);
    assert_names(&e, &crane, "boom.mass_kg", &["positive", "-22000"]);
    let line = text.lines().position(|l| l.contains("-22000")).unwrap() + 1;
    assert_eq!(e.line, Some(line));

    let text = edit(&example_text("lc1.toml"), "mass_kg", "mass_kg = -5");
    let (e, case) = case_error(&text);
    assert_names(&e, &case, "load.mass_kg", &["positive", "-5"]);
}

#[test]
fn delta2_not_above_delta1() {
    let text = edit(&example_text("reference-crane.toml"), "delta2_m", "delta2_m = 0.02");
    let (e, crane) = crane_error(&text);
    assert_names(&e, &crane, "shock_absorber.delta2_m", &["greater than delta1", "0.02"]);
}

#[test]
fn a_not_above_one() {
    let text = edit(&example_text("reference-crane.toml"), "a = 1.1", "a = 1.0");
    let (e, crane) = crane_error(&text);
    assert_names(&e, &crane, "shock_absorber.a", &["greater than 1", "got 1"]);
}

#[test]
fn nan_value() {
    let text = edit(&example_text("reference-crane.toml"), "mass_kg = 22000.0", "mass_kg = nan");
    let (e, crane) = crane_error(&text);
    assert_names(&e, &crane, "boom.mass_kg", &["finite", "NaN"]);

    let text = edit(&example_text("reference-crane.toml"), "s1_N", "s1_N = inf");
    let (e, crane) = crane_error(&text);
    assert_names(&e, &crane, "shock_absorber.s1_N", &["finite", "inf"]);

    let text = edit(&example_text("lc3.toml"), "pitch", "pitch = [{ amplitude_deg = 0.8, period_s = -nan }]");
    let (e, case) = case_error(&text);
    assert_names(&e, &case, "base.pitch[0].period_s", &["finite", "NaN"]);

    let text = edit(&example_text("reference-crane.toml"), "tip_sheave_m", "tip_sheave_m = [40.0, nan, 0.0]");
    let (e, crane) = crane_error(&text);
    assert_names(&e, &crane, "hoist_rope.tip_sheave_m", &["component 2", "finite"]);
}

#[test]
fn missing_case_file() {
    let path = temp_dir().join("no-such-case.toml");
    let e = load_scenario(&path).unwrap_err();
    assert_eq!(e.file, path);
    assert_eq!(e.field, None);
    assert!(e.message.contains(&path.display().to_string()), "{e}");
    assert!(e.message.contains("os error"), "{e}");
    let _ = std::fs::remove_dir_all(path.parent().unwrap());
}

#[test]
fn missing_crane_file() {
    let dir = temp_dir();
    let case = dir.join("case.toml");
    std::fs::write(&case, edit(&example_text("lc1.toml"), "crane =", "crane = \"cranes/missing.toml\"")).unwrap();
    let e = load_scenario(&case).unwrap_err();
    let crane = dir.join("cranes/missing.toml");
    assert_eq!(e.file, crane, "{e}");
    let shown = e.to_string();
    assert!(e.message.contains(&crane.display().to_string()), "{shown}");
    assert!(e.message.contains("os error"), "{shown}");
    assert!(e.message.contains("crane"), "{shown}");
    assert!(e.message.contains(&case.display().to_string()), "{shown}");
    assert!(!shown.contains('\n'));
    assert!(load_crane(&crane).is_err());
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn key_not_belonging_to_the_load_start() {
    let text = edit(&example_text("lc1.toml"), "slack_m", "slack_m = 1.0\nbelow_tip_m = 5.0");
    let (e, case) = case_error(&text);
    assert_names(&e, &case, "load.below_tip_m", &["not allowed", "on_deck"]);

    let text = edit(&example_text("lc1.toml"), "start = \"on_deck\"", "start = \"in_air\"\nbelow_tip_m = 5.0");
    let (e, case) = case_error(&text);
    assert_names(&e, &case, "load.slack_m", &["not allowed", "in_air"]);

    let text = edit(&example_text("lc4.toml"), "slack_m", "slack_m = 1.0\noffset_m = [0.1, 0.0, 0.0]");
    let (e, case) = case_error(&text);
    assert_names(&e, &case, "load.offset_m", &["not allowed", "fixed_to_deck"]);

    let text = edit(&example_text("lc1.toml"), "start = \"on_deck\"", "start = \"in_air\"");
    let text = edit(&text, "slack_m", "");
    let (e, case) = case_error(&text);
    assert_names(&e, &case, "load.below_tip_m", &["missing required key"]);
}

#[test]
fn rtol_given_with_rk4() {
    let text = edit(&example_text("lc1.toml"), "integrator", "integrator = \"rk4\"");
    let (e, case) = case_error(&text);
    assert_names(&e, &case, "run.rtol", &["not allowed", "rk4"]);

    let text = edit(&example_text("lc1.toml"), "rtol", "step_s = 1e-4");
    let (e, case) = case_error(&text);
    assert_names(&e, &case, "run.step_s", &["not allowed", "adaptive"]);
}

#[test]
fn other_rules() {
    let crane = example_text("reference-crane.toml");
    for (old, new, field, words) in [
        ("max_stroke_m", "max_stroke_m = 0.5", "shock_absorber.max_stroke_m", &["greater than delta2_m"][..]),
        ("stop_stiffness_N_m", "stop_stiffness_N_m = 0", "shock_absorber.stop_stiffness_N_m", &["positive"]),
        ("damping_N_s_m", "damping_N_s_m = -1", "shock_absorber.damping_N_s_m", &["negative"]),
        ("s2_N", "s2_N = 90000", "shock_absorber.s2_N", &["greater than S1"]),
        ("reference_angle_deg", "reference_angle_deg = 90", "luffing_rope.reference_angle_deg", &["between 0 and 90"]),
        // Within (0, 90) in degrees but 0 in radians: once blamed on the
        // case's `boom` (issue 20).
        (
            "reference_angle_deg",
            "reference_angle_deg = 5e-324",
            "luffing_rope.reference_angle_deg",
            &["5e-324° is 0 rad as a double"],
        ),
        ("no_load_speed_rad_s", "no_load_speed_rad_s = 2.9", "hoist_winch.no_load_speed_rad_s", &["rated_speed"]),
        ("falls = 4", "falls = 0", "hoist_rope.falls", &["whole number from 1 to 100", "got 0"]),
        ("falls = 8", "falls = -1", "luffing_rope.falls", &["expected u32"]),
        ("gravity_m_s2", "gravity_m_s2 = 0", "gravity_m_s2", &["positive"]),
        ("inertia_kg_m2", "inertia_kg_m2 = [4.0e5, 0.0, 6.0e5]", "king.inertia_kg_m2", &["positive"]),
        (
            "centre_of_mass_m",
            "centre_of_mass_m = [1.0, 2.0]",
            "king.centre_of_mass_m",
            &["must be 3 numbers [x, y, z], got 2 elements"],
        ),
        ("height_m = 16.0", "height_m = \"16\"", "a_frame.height_m", &["invalid type"]),
    ] {
        let (e, path) = crane_error(&edit(&crane, old, new));
        assert_names(&e, &path, field, words);
    }
    let lc3 = example_text("lc3.toml");
    for (old, new, field, words) in [
        ("stop_s", "stop_s = 14.0", "slew.stop_s", &["start_s + ramp_s"][..]),
        ("start_s", "start_s = -1.0", "slew.start_s", &["negative"]),
        ("output_interval_s", "output_interval_s = 31.0", "run.output_interval_s", &["t_end_s"]),
        ("rtol", "rtol = 0.1", "run.rtol", &["between 1e-12 and 0.1", "0.1 excluded"]),
        ("atol", "atol = 0", "run.atol", &["positive"]),
        ("t_end_s", "t_end_s = -30", "run.t_end_s", &["positive"]),
        ("integrator", "integrator = \"euler\"", "run.integrator", &["unknown variant"]),
        ("drive", "drive = \"force\"\nhook_speed_m_s = 0.4", "hoist.hook_speed_m_s", &["not allowed"]),
        ("start = ", "start = \"hanging\"", "load.start", &["unknown variant"]),
        ("pitch", "pitch = [{ amplitude_deg = 0.8 }]", "base.pitch[0]", &["exactly one of period_s and omega_rad_s"]),
        (
            "pitch",
            "pitch = [{ amplitude_deg = 0.8, period_s = 7.0, omega_rad_s = 0.9 }]",
            "base.pitch[0]",
            &["exactly one"],
        ),
        ("pitch", "pitch = [{ amplitude_deg = 0.8, period_s = 0.0 }]", "base.pitch[0].period_s", &["positive"]),
        ("sway", "sway = [{ period_s = 9.0 }]", "vessel.sway[0].amplitude_m", &["missing field"]),
        ("crane =", "", "crane", &["missing field"]),
        ("[slew]", "[boom]\nangle_deg = 5e-324\n\n[slew]", "boom.angle_deg", &["5e-324° is 0 rad as a double"]),
    ] {
        let (e, path) = case_error(&edit(&lc3, old, new));
        assert_names(&e, &path, field, words);
    }
}

#[test]
fn syntax_error_gives_a_line() {
    let text = edit(&example_text("lc1.toml"), "[hoist]", "[hoist");
    let (e, case) = case_error(&text);
    assert_eq!(e.file, case);
    let line = text.lines().position(|l| l == "[hoist").unwrap() + 1;
    assert_eq!(e.line, Some(line), "{e}");
    assert!(e.to_string().contains(&format!("line {line}")), "{e}");
    assert!(!e.to_string().contains('\n'));
}

/// No input makes the reader panic: every prefix of the example files, and
/// every number replaced by odd values.
#[test]
fn never_panics() {
    let crane_text = example_text("reference-crane.toml");
    let crane = load_crane(&example("reference-crane.toml")).unwrap();
    let file = Path::new("fuzz.toml");
    let mut texts: Vec<(bool, String)> = Vec::new();
    for (is_crane, name) in [(true, "reference-crane.toml"), (false, "lc3.toml"), (false, "lc1.toml")] {
        let text = example_text(name);
        for (i, _) in text.char_indices() {
            texts.push((is_crane, text[..i].to_string()));
        }
        let lines: Vec<&str> = text.lines().collect();
        for (i, line) in lines.iter().enumerate() {
            let Some((key, _)) = line.split_once('=') else {
                continue;
            };
            for odd in
                ["nan", "-inf", "0", "-1", "1e400", "\"x\"", "true", "[]", "{}", "[nan, 1]", "18446744073709551615"]
            {
                let mut l = lines.clone();
                let replaced = format!("{key}= {odd}");
                l[i] = &replaced;
                texts.push((is_crane, l.join("\n")));
            }
            let mut l = lines.clone();
            l.remove(i);
            texts.push((is_crane, l.join("\n")));
        }
    }
    texts.push((false, "\u{feff}name = 1\0".into()));
    texts.push((true, "[[boom]]\n[[boom]]\n".into()));
    let mut refused = 0;
    for (is_crane, t) in &texts {
        let r =
            if *is_crane { parse_crane(t, file).map(|_| ()) } else { parse_case(t, file, crane.clone()).map(|_| ()) };
        if let Err(e) = r {
            refused += 1;
            assert!(!e.to_string().contains('\n'), "{e}");
        }
    }
    assert!(refused > texts.len() / 2);
    // The untouched crane text still loads.
    parse_crane(&crane_text, file).unwrap();
}

/// The minimal example of docs/scenario.md loads with the reference crane,
/// and the error lines quoted there are what the reader prints.
#[test]
fn the_docs_are_right() {
    let doc = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../../docs/scenario.md")).unwrap();
    let block = doc.split("```toml\n").nth(1).unwrap().split("```").next().unwrap();
    let dir = temp_dir();
    std::fs::write(dir.join("reference-crane.toml"), example_text("reference-crane.toml")).unwrap();
    std::fs::write(dir.join("swing.toml"), block).unwrap();
    let l = load_scenario(&dir.join("swing.toml")).unwrap_or_else(|e| panic!("{e}"));
    let _ = std::fs::remove_dir_all(&dir);
    assert!(matches!(l.scenario.case.load.start, LoadStart::InAir { below_tip, .. } if below_tip == 10.0));

    let text = edit(&example_text("reference-crane.toml"), "mass_kg = 22000.0", "mass_kg = -22000.0");
    let e = parse_crane(&text, Path::new("examples/reference-crane.toml")).unwrap_err();
    assert!(doc.contains(&e.to_string()), "{e}");
    let crane = load_crane(&example("reference-crane.toml")).unwrap();
    let text =
        edit(&example_text("lc2.toml"), "heave", "heave = [{ amplitude_m = 0.75, period_s = 6.0, phase_deg = 0.0 }]");
    let e = parse_case(&text, Path::new("examples/lc2.toml"), crane.clone()).unwrap_err();
    assert!(doc.contains(&e.to_string()), "{e}");
    // The row limit, quoted as `offcrane run` prints it: the rule's message
    // after the file and the key.
    let text = edit(&example_text("lc3.toml"), "output_interval_s", "output_interval_s = 1e-5");
    let run = parse_case(&text, Path::new("examples/lc3.toml"), crane).unwrap().scenario.case.run;
    let e = offcrane::scenario::check_run(&run).unwrap_err();
    assert!(doc.contains(&format!("examples/lc3.toml: {}", e)), "{e}");
}

#[test]
fn file_kind_reads_the_top_level_keys() {
    assert_eq!(file_kind(&example("lc2.toml")).unwrap(), FileKind::Case);
    assert_eq!(file_kind(&example("lc2-flexible.toml")).unwrap(), FileKind::Case);
    assert_eq!(file_kind(&example("reference-crane.toml")).unwrap(), FileKind::Crane);
    // A crane whose multi-line name has a line starting with "crane" is
    // still a crane file (a line-by-line look would call it a case).
    let crane = edit(
        &example_text("reference-crane.toml"),
        "name =",
        "name = \"\"\"Reference crane,\ncrane of the examples\"\"\"",
    );
    assert!(load_crane_text(&crane).is_ok());
    let (_, crane_path) = write_pair(&crane, "");
    assert_eq!(file_kind(&crane_path).unwrap(), FileKind::Crane);
    // Not TOML at all: the syntax error names the file and the line.
    let dir = temp_dir();
    let bad = dir.join("bad.toml");
    std::fs::write(&bad, "crane = \n").unwrap();
    let e = file_kind(&bad).unwrap_err();
    assert_eq!((e.file.as_path(), e.line), (bad.as_path(), Some(1)));
}

fn load_crane_text(text: &str) -> Result<offcrane::description::CraneDescription, ScenarioError> {
    parse_crane(text, Path::new("crane.toml"))
}

// ---------------------------------------------------------------------------
// Bounds: every number has a physical range (docs/scenario.md, "Bounds")
// ---------------------------------------------------------------------------

/// `text` with the line that starts with `old` inside the table `[table]`
/// replaced by `new`.
fn edit_in(text: &str, table: &str, old: &str, new: &str) -> String {
    let header = format!("[{table}]");
    let mut inside = false;
    let mut hits = 0;
    let mut out = String::new();
    for l in text.lines() {
        let t = l.trim_start();
        if t.starts_with('[') {
            inside = t.starts_with(&header);
        }
        if inside && t.starts_with(old) {
            hits += 1;
            out.push_str(new);
        } else {
            out.push_str(l);
        }
        out.push('\n');
    }
    assert_eq!(hits, 1, "`{old}` must start exactly one line of [{table}]");
    out
}

fn crane_text_refused(text: &str, field: &str, words: &[&str]) {
    let (e, path) = crane_error(text);
    assert_names(&e, &path, field, words);
    assert!(e.line.is_some(), "{e}");
}

/// The reference crane with one line changed is refused, naming `field`
/// and every one of `words`.
fn crane_refused(old: &str, new: &str, field: &str, words: &[&str]) {
    crane_text_refused(&edit(&example_text("reference-crane.toml"), old, new), field, words);
}

/// The case file `case` with one line changed is refused.
fn case_refused(case: &str, old: &str, new: &str, field: &str, words: &[&str]) {
    let (e, path) = case_error(&edit(&example_text(case), old, new));
    assert_names(&e, &path, field, words);
}

/// The crane text loads with lc2.
fn crane_accepted(crane: &str) {
    let (case, _) = write_pair(crane, &example_text("lc2.toml"));
    let r = load_scenario(&case);
    let _ = std::fs::remove_dir_all(case.parent().unwrap());
    r.unwrap_or_else(|e| panic!("{e}"));
}

/// The case text loads with the reference crane.
fn case_accepted(case: &str) -> Loaded {
    let crane = load_crane(&example("reference-crane.toml")).unwrap();
    parse_case(case, Path::new("case.toml"), crane).unwrap_or_else(|e| panic!("{e}"))
}

#[test]
fn shipped_examples_all_load() {
    let mut cases = 0;
    for entry in std::fs::read_dir(EXAMPLES).unwrap() {
        let path = entry.unwrap().path();
        if path.extension().is_none_or(|x| x != "toml") {
            continue;
        }
        match file_kind(&path).unwrap_or_else(|e| panic!("{e}")) {
            FileKind::Case => {
                let l = load_scenario(&path).unwrap_or_else(|e| panic!("{e}"));
                assert!(l.warnings.is_empty(), "{}: {:?}", path.display(), l.warnings);
                cases += 1;
            }
            FileKind::Crane => {
                load_crane(&path).unwrap_or_else(|e| panic!("{e}"));
            }
        }
    }
    assert!(cases >= 5, "{cases} case files");
}

#[test]
fn mass_bounds() {
    let words = ["between 1e-3 and 1e10 kg (a gram to 10⁷ t)", "got 1e308"];
    crane_refused("mass_kg = 22000.0", "mass_kg = 1e308", "boom.mass_kg", &words);
    crane_refused("mass_kg = 60000.0", "mass_kg = 5e-324", "king.mass_kg", &["between 1e-3 and 1e10 kg", "got 5e-324"]);
    crane_refused(
        "sheave_mass_kg",
        "sheave_mass_kg = 8e-4",
        "shock_absorber.sheave_mass_kg",
        &["between 1 and 1e10 kg", "got 0.0008"],
    );
    crane_refused(
        "inertia_kg_m2",
        "inertia_kg_m2 = [4.0e5, 6.0e5, 1e13]",
        "king.inertia_kg_m2",
        &["component 3 (z)", "between 1e-6 and 1e12 kg·m²", "got 1e13"],
    );
    crane_refused(
        "drum_inertia_kg_m2",
        "drum_inertia_kg_m2 = 1e-3",
        "hoist_winch.drum_inertia_kg_m2",
        &["between 1 and 1e12 kg·m²"],
    );
    case_refused("lc2.toml", "mass_kg", "mass_kg = 1e308", "load.mass_kg", &["between 0.1 and 1e10 kg", "got 1e308"]);
    case_refused("lc2.toml", "mass_kg", "mass_kg = 0.01", "load.mass_kg", &["between 0.1 and 1e10 kg", "got 0.01"]);
    // The ends are legal, and so are the 1 kg loads of the tests.
    crane_accepted(&edit(&example_text("reference-crane.toml"), "mass_kg = 22000.0", "mass_kg = 1e10"));
    crane_accepted(&edit(&example_text("reference-crane.toml"), "mass_kg = 60000.0", "mass_kg = 1e-3"));
    crane_accepted(&edit(&example_text("reference-crane.toml"), "sheave_mass_kg", "sheave_mass_kg = 1"));
    assert_eq!(
        case_accepted(&edit(&example_text("lc2.toml"), "mass_kg", "mass_kg = 1.0")).scenario.case.load.mass,
        1.0
    );
}

#[test]
fn length_bounds() {
    crane_refused(
        "drum_radius_m",
        "drum_radius_m = 5e-324",
        "hoist_rope.drum_radius_m",
        &["between 1e-3 and 1e4 m (a millimetre to 10 km)", "got 5e-324"],
    );
    crane_refused("length_m = 40.0", "length_m = 1e5", "boom.length_m", &["between 1e-3 and 1e4 m", "got 100000"]);
    crane_refused(
        "tip_sheave_m",
        "tip_sheave_m = [1e308, 0.0, 0.0]",
        "hoist_rope.tip_sheave_m",
        &["component 1 (x)", "between -1e4 and 1e4 m", "got 1e308"],
    );
    case_refused(
        "lc2.toml",
        "slack_m",
        "slack_m = -0.5",
        "load.slack_m",
        &["must not be negative", "between 0 and 1e4 m"],
    );
    case_refused(
        "lc2.toml",
        "rest_position_m",
        "rest_position_m = [22.0, 0.0, -2e4]",
        "vessel.rest_position_m",
        &["component 3 (z)", "between -1e4 and 1e4 m", "got -20000"],
    );
    case_accepted(&edit(&example_text("lc2.toml"), "slack_m", "slack_m = 0.0"));
}

#[test]
fn stiffness_bounds() {
    let crane = example_text("reference-crane.toml");
    crane_text_refused(
        &edit_in(&crane, "luffing_rope", "ea_N", "ea_N = 1e308"),
        "luffing_rope.ea_N",
        &["between 1e3 and 1e11 N", "got 1e308"],
    );
    crane_text_refused(
        &edit_in(&crane, "pedestal", "bending_stiffness_N_m2", "bending_stiffness_N_m2 = 1e16"),
        "pedestal.bending_stiffness_N_m2",
        &["between 1e3 and 1e15 N·m²", "got 1e16"],
    );
    crane_refused(
        "stop_stiffness_N_m",
        "stop_stiffness_N_m = 1e13",
        "shock_absorber.stop_stiffness_N_m",
        &["between 1e3 and 1e12 N/m"],
    );
    crane_refused("s1_N", "s1_N = 1e10", "shock_absorber.s1_N", &["between 1 and 1e9 N", "got 1e10"]);
    crane_refused("delta1_m", "delta1_m = 1e-4", "shock_absorber.delta1_m", &["between 1e-3 and 10 m"]);
    crane_refused("max_stroke_m", "max_stroke_m = 20", "shock_absorber.max_stroke_m", &["between 1e-3 and 10 m"]);
    // a close to 1 overflows e^((2 − a)/(a − 1)); a ≤ 1 breaks the characteristic's own rule.
    crane_refused("a = 1.1", "a = 1.001", "shock_absorber.a", &["between 1.01 and 10", "got 1.001"]);
    crane_refused("a = 1.1", "a = 11", "shock_absorber.a", &["between 1.01 and 10", "got 11"]);
    crane_refused("a = 1.1", "a = 1.0", "shock_absorber.a", &["greater than 1"]);
    crane_accepted(&edit_in(&crane, "hoist_rope", "ea_N", "ea_N = 1e11"));
}

#[test]
fn damping_bounds() {
    let crane = example_text("reference-crane.toml");
    crane_text_refused(
        &edit_in(&crane, "luffing_rope", "damping_time_s", "damping_time_s = 1e9"),
        "luffing_rope.damping_time_s",
        &["between 0 and 10 s", "got 1e9"],
    );
    crane_refused(
        "damping_N_s_m",
        "damping_N_s_m = 1e9",
        "shock_absorber.damping_N_s_m",
        &["between 0 and 1e7 N·s/m", "got 1e9"],
    );
    crane_refused(
        "structural_damping_time_s",
        "structural_damping_time_s = -0.001",
        "structural_damping_time_s",
        &["must not be negative", "between 0 and 10 s"],
    );
    // 1 s (the tests' heavily damped ropes) and no damping at all are legal.
    crane_accepted(&edit_in(&crane, "hoist_rope", "damping_time_s", "damping_time_s = 1.0"));
    crane_accepted(&edit(&crane, "structural_damping_time_s", "structural_damping_time_s = 1.0"));
    crane_accepted(&edit(&crane, "damping_N_s_m", "damping_N_s_m = 0"));
}

#[test]
fn speed_bounds() {
    case_refused(
        "lc2.toml",
        "hook_speed_m_s",
        "hook_speed_m_s = 1e308",
        "hoist.hook_speed_m_s",
        &["between -20 and 20 m/s", "got 1e308"],
    );
    case_refused(
        "lc3.toml",
        "rate_deg_s",
        "rate_deg_s = 400",
        "slew.rate_deg_s",
        &["between -90 and 90°/s", "got 400"],
    );
    case_refused(
        "lc2.toml",
        "[hoist]",
        "[luffing]\nrope_speed_m_s = -30.0\n[hoist]",
        "luffing.rope_speed_m_s",
        &["between -20 and 20 m/s", "got -30"],
    );
    case_refused("lc3.toml", "stop_s", "stop_s = 1e6", "slew.stop_s", &["between 0 and 1e5 s", "got 1e6"]);
    crane_refused(
        "stall_torque_N_m",
        "stall_torque_N_m = 1e9",
        "hoist_winch.stall_torque_N_m",
        &["between 1 and 1e8 N·m", "got 1e9"],
    );
    crane_refused(
        "no_load_speed_rad_s",
        "no_load_speed_rad_s = 1e4",
        "hoist_winch.no_load_speed_rad_s",
        &["between 1e-3 and 1e3 rad/s"],
    );
    case_accepted(&edit(&example_text("lc2.toml"), "hook_speed_m_s", "hook_speed_m_s = -20"));
    case_accepted(&edit(&example_text("lc3.toml"), "rate_deg_s", "rate_deg_s = 90"));
}

#[test]
fn motion_bounds() {
    let heave = |term: &str| format!("heave = [{{ {term} }}]");
    for (term, field, words) in [
        ("amplitude_m = 1e3, period_s = 6.0", "amplitude_m", &["between -100 and 100 m", "got 1000"][..]),
        ("amplitude_m = 0.75, period_s = 0.01", "period_s", &["between 0.1 and 1e4 s", "got 0.01"]),
        (
            "amplitude_m = 0.75, omega_rad_s = 1e3",
            "omega_rad_s",
            &["between 6.283e-4 and 62.83 rad/s", "periods of 0.1 s"],
        ),
        ("amplitude_m = 0.75, period_s = 6.0, phase_rad = 1e308", "phase_rad", &["between -1e3 and 1e3 rad"]),
    ] {
        case_refused("lc2.toml", "heave", &heave(term), &format!("vessel.heave[0].{field}"), words);
    }
    case_refused(
        "lc3.toml",
        "roll",
        "roll = [{ amplitude_deg = 90.0, period_s = 10.0 }]",
        "base.roll[0].amplitude_deg",
        &["between -45 and 45°", "got 90"],
    );
    case_refused(
        "lc2.toml",
        "rest_position_m",
        "rest_position_m = [22.0, 0.0, -20.0]\nvelocity_m_s = [0.0, 100.0, 0.0]",
        "vessel.velocity_m_s",
        &["component 2 (y)", "between -50 and 50 m/s"],
    );
    case_accepted(&edit(&example_text("lc2.toml"), "heave", &heave("amplitude_m = 30.0, period_s = 1e4")));
    case_accepted(&edit(&example_text("lc3.toml"), "roll", "roll = [{ amplitude_deg = 45.0, omega_rad_s = 62.8 }]"));
}

#[test]
fn run_setting_bounds() {
    let lc2 = example_text("lc2.toml");
    for (old, new, field, words) in [
        ("atol", "atol = 1e-300", "run.atol", &["between 1e-14 and 1", "got 1e-300"][..]),
        ("rtol", "rtol = 1e-13", "run.rtol", &["between 1e-12 and 0.1", "got 1e-13"]),
        ("t_end_s", "t_end_s = 1e6", "run.t_end_s", &["between 1e-3 and 1e5 s", "got 1e6"]),
        (
            "output_interval_s",
            "output_interval_s = 1e-9",
            "run.output_interval_s",
            &["between 1e-6 and 1e5 s", "got 1e-9"],
        ),
        ("output_interval_s", "output_interval_s = 1e-300", "run.output_interval_s", &["got 1e-300"]),
    ] {
        case_refused("lc2.toml", old, new, field, words);
    }
    let rk4 = edit(&edit(&edit(&lc2, "integrator", "integrator = \"rk4\""), "rtol", ""), "atol", "");
    let (e, path) = case_error(&edit(&rk4, "output_interval_s", "output_interval_s = 0.002\nstep_s = 1e-9"));
    assert_names(&e, &path, "run.step_s", &["between 1e-7 and 1 s", "got 1e-9"]);
    let short = edit(&rk4, "t_end_s", "t_end_s = 0.5\nstep_s = 0.75");
    let (e, path) = case_error(&short);
    assert_names(&e, &path, "run.step_s", &["must not exceed t_end_s = 0.5 s", "got 0.75"]);
    // The tolerances of the tests' reference runs, and a 3-hour sea state.
    for (old, new) in [("rtol", "rtol = 1e-11\natol = 1e-13"), ("rtol", "rtol = 1e-12\natol = 1e-14")] {
        case_accepted(&edit(&edit(&lc2, "atol", ""), old, new));
    }
    let sea = edit(&edit(&lc2, "t_end_s", "t_end_s = 10800.0"), "output_interval_s", "output_interval_s = 0.01");
    assert_eq!(case_accepted(&sea).scenario.case.run.t_end, 10_800.0);
    // A default interval longer than the run is the whole run.
    let brief = edit(&edit(&lc2, "t_end_s", "t_end_s = 0.001"), "output_interval_s", "");
    assert_eq!(case_accepted(&brief).scenario.case.run.output_interval, 0.001);
}

#[test]
fn time_series_rows_limit() {
    use offcrane::scenario::{check_run, check_time_series, check_work, MAX_TIME_SERIES_ROWS};
    // The number of rows bounds keeping a time series, not a scenario: the
    // reader and validate() accept a run of any rows (it may be run without
    // its time series); check_run, applied where the series is kept
    // (simulate::run, `offcrane run` without --no-timeseries), refuses it.
    let text = edit(&example_text("lc3.toml"), "output_interval_s", "output_interval_s = 1e-5");
    let sc = case_accepted(&text).scenario;
    assert!(sc.validate().is_ok());
    assert!(check_work(&sc.case.run).is_ok());
    let e = check_run(&sc.case.run).unwrap_err();
    assert_eq!(e.key, "run.output_interval_s");
    for w in [
        "3000001 rows",
        "limit of 2000000",
        "GB in memory",
        "raise output_interval_s to at least 1.51e-5 s",
        "shorten t_end_s to at most 19.9 s",
    ] {
        assert!(e.message.contains(w), "{w}: {e}");
    }
    let long = edit(&edit(&example_text("lc2.toml"), "t_end_s", "t_end_s = 10800.0"), "output_interval_s", "");
    let sc = case_accepted(&long).scenario;
    let e = check_run(&sc.case.run).unwrap_err();
    assert!(e.message.contains("5400001 rows") && e.message.contains("at least 5.41e-3 s"), "{e}");
    // The advice works.
    let fixed = edit(&long, "t_end_s", "t_end_s = 10800.0\noutput_interval_s = 5.41e-3");
    assert!(check_run(&case_accepted(&fixed).scenario.case.run).is_ok());
    // The same rule for a program that changes the settings (the CLI's --t-end).
    assert_eq!(check_time_series(12.0, 0.002), Ok(6001));
    assert_eq!(check_time_series(1e6, 0.002).unwrap_err().key, "run.t_end_s");
    assert_eq!(check_time_series(12.0, 1e-9).unwrap_err().key, "run.output_interval_s");
    assert_eq!(check_time_series(12.0, 13.0).unwrap_err().key, "run.output_interval_s");
    let e = check_time_series(1e5, 0.002).unwrap_err();
    assert_eq!(e.key, "run.output_interval_s");
    assert!(e.to_string().starts_with("run.output_interval_s: ") && e.message.contains("50000001 rows"), "{e}");
    // ⌈t_end / interval⌉ + 1 rows: the limit itself is legal, one more is not.
    assert_eq!(check_time_series(1e5, 1e5 / 1_999_998.5), Ok(MAX_TIME_SERIES_ROWS));
    let e = check_time_series(1e5, 1e5 / 1_999_999.5).unwrap_err();
    assert!(e.message.contains("2000001 rows"), "{e}");
}

/// The values of the robustness issue, each alone in a shipped file, are
/// refused before any run, on one line naming the key and the value.
#[test]
fn the_values_of_the_robustness_issue_are_refused() {
    let crane = example_text("reference-crane.toml");
    let crane_cases = [
        (edit(&crane, "mass_kg = 60000.0", "mass_kg = 1e308"), "king.mass_kg", "1e308"),
        (edit(&crane, "drum_radius_m", "drum_radius_m = 5e-324"), "hoist_rope.drum_radius_m", "5e-324"),
        (edit_in(&crane, "luffing_rope", "ea_N", "ea_N = 1e308"), "luffing_rope.ea_N", "1e308"),
        (
            edit_in(&crane, "luffing_rope", "damping_time_s", "damping_time_s = 1e9"),
            "luffing_rope.damping_time_s",
            "1e9",
        ),
        (edit(&crane, "damping_N_s_m", "damping_N_s_m = 1e9"), "shock_absorber.damping_N_s_m", "1e9"),
        (edit(&crane, "sheave_mass_kg", "sheave_mass_kg = 8e-4"), "shock_absorber.sheave_mass_kg", "0.0008"),
    ];
    for (text, field, got) in crane_cases {
        crane_text_refused(&text, field, &["between", &format!("got {got}")]);
    }
    let lc2 = example_text("lc2.toml");
    let case_cases = [
        (edit(&lc2, "hook_speed_m_s", "hook_speed_m_s = 1e308"), "hoist.hook_speed_m_s", "1e308"),
        (edit(&lc2, "mass_kg", "mass_kg = 1e308"), "load.mass_kg", "1e308"),
        (edit(&lc2, "mass_kg", "mass_kg = 5e-324"), "load.mass_kg", "5e-324"),
        (edit(&lc2, "atol", "atol = 1e-300"), "run.atol", "1e-300"),
        (edit(&lc2, "output_interval_s", "output_interval_s = 1e-9"), "run.output_interval_s", "1e-9"),
        (edit(&lc2, "output_interval_s", "output_interval_s = 1e-300"), "run.output_interval_s", "1e-300"),
        (edit(&lc2, "t_end_s", "t_end_s = 1e6"), "run.t_end_s", "1e6"),
    ];
    for (text, field, got) in case_cases {
        let (e, path) = case_error(&text);
        assert_names(&e, &path, field, &["between", &format!("got {got}")]);
    }
}

#[test]
fn issue_7_a_sheave_that_slides_onto_its_guide_sheave_is_refused() {
    // Found by the fuzzer: the sheave 3 cm from the guide sheave made the
    // rope loop between them vanish, and the run crawled for minutes.
    let text = example_text("reference-crane.toml");
    let rest = edit(&text, "rest_position_m = [6.0, 0.0, 1.2]", "rest_position_m = [0.0328, 0.0, 1.2]");
    let (e, file) = crane_error(&rest);
    assert_names(&e, &file, "shock_absorber.rest_position_m", &["guide sheave", "0.1 m"]);
    // Its stroke range reaches back to 2·Δmax = 1.3 m: 1.45 m is legal.
    let near = edit(&text, "rest_position_m = [6.0, 0.0, 1.2]", "rest_position_m = [1.45, 0.0, 1.2]");
    let (case, _) = write_pair(&near, &example_text("lc1.toml"));
    load_scenario(&case).unwrap_or_else(|e| panic!("{e}"));
    let guide = edit(&text, "guide_sheave_m = [0.0, 0.0, 1.2]", "guide_sheave_m = [40.0, 0.0, 0.05]");
    let (e, file) = crane_error(&guide);
    assert_names(&e, &file, "hoist_rope.tip_sheave_m", &["guide sheave", "at least 0.1 m"]);
}

// ---------------------------------------------------------------------------
// Scenarios as data: written back as TOML, and validated in code
// ---------------------------------------------------------------------------

/// Every shipped case file, loaded.
fn shipped_cases() -> Vec<(PathBuf, Loaded)> {
    let mut out = Vec::new();
    for entry in std::fs::read_dir(EXAMPLES).unwrap() {
        let path = entry.unwrap().path();
        if path.extension().is_some_and(|x| x == "toml") && file_kind(&path).unwrap() == FileKind::Case {
            let l = load_scenario(&path).unwrap_or_else(|e| panic!("{e}"));
            out.push((path, l));
        }
    }
    out.sort_by(|a, b| a.0.cmp(&b.0));
    assert!(out.len() >= 5, "{} case files", out.len());
    out
}

/// Equal, and equal bit for bit (`==` on f64 takes -0 for 0).
fn assert_same(a: &Scenario, b: &Scenario, what: &str) {
    assert_eq!(a, b, "{what}");
    assert_eq!(format!("{a:?}"), format!("{b:?}"), "{what}");
}

#[test]
fn every_example_written_as_toml_reads_back_to_the_same_scenario() {
    for (path, l) in shipped_cases() {
        let what = path.display().to_string();
        let text = to_toml(&l.scenario);
        // Self-contained: read from a folder without the crane file.
        let back = parse_scenario(&text, Path::new("/nonexistent/resolved.toml")).unwrap_or_else(|e| panic!("{e}"));
        assert_same(&back.scenario, &l.scenario, &what);
        assert_eq!(back.warnings, l.warnings, "{what}");
        assert_eq!(to_toml(&back.scenario), text, "{what}: writing is idempotent");
        // Every default is written out.
        for key in ["gravity_m_s2", "safe_stroke_m", "two_block_distance_m", "output_interval_s", "formulation"] {
            assert!(text.contains(key), "{what}: no {key} in\n{text}");
        }
        // The crane and the case as separate files.
        let crane = parse_crane(&crane_to_toml(&l.scenario.crane), Path::new("c.toml")).unwrap();
        assert_eq!(crane, l.scenario.crane, "{what}");
        let case_text = case_to_toml(&l.scenario.case, "reference-crane.toml");
        let (case_path, _) = write_pair(&crane_to_toml(&crane), &case_text);
        let back = load_scenario(&case_path).unwrap_or_else(|e| panic!("{e}"));
        let _ = std::fs::remove_dir_all(case_path.parent().unwrap());
        assert_same(&back.scenario, &l.scenario, &what);
        // serde (JSON here) gives the same description.
        let json = serde_json::to_string(&l.scenario).unwrap();
        let from_json: Scenario = serde_json::from_str(&json).unwrap();
        assert_same(&from_json, &l.scenario, &what);
        // validate() agrees with the reader.
        assert_eq!(l.scenario.validate(), Ok(l.warnings.clone()), "{what}");
    }
}

#[test]
fn the_written_form_keeps_the_files_units() {
    let l = load("lc3.toml");
    let text = to_toml(&l.scenario);
    println!("{text}");
    assert!(text.contains("reference_angle_deg = 60.0"), "{text}");
    assert!(text.contains("rate_deg_s = 2.0"), "{text}");
    assert!(text.contains("amplitude_deg = 1.5"), "{text}");
    assert!(text.contains("period_s = 7.0"), "{text}");
    assert!(text.find("name = \"LC-3\"").unwrap() < text.find("[crane]").unwrap(), "the case first:\n{text}");
    // A value set in code with no exact decimal form is still accepted back.
    let mut sc = l.scenario.clone();
    sc.case.slew.speed = 0.1;
    sc.case.vessel.series[1][0].omega = 0.9;
    let back = parse_scenario(&to_toml(&sc), Path::new("x.toml")).unwrap();
    assert!((back.scenario.case.slew.speed - 0.1).abs() <= 1e-16);
    assert_eq!(back.scenario.case.vessel.series[1][0].omega, 0.9);
}

#[test]
fn an_inline_crane_is_checked_under_its_key_path() {
    let l = load("lc1.toml");
    let text = to_toml(&l.scenario);
    let bad = set_in_toml(&text, "crane.boom.mass_kg", "-22000.0");
    let e = parse_scenario(&bad, Path::new("one.toml")).unwrap_err();
    assert_names(&e, Path::new("one.toml"), "crane.boom.mass_kg", &["positive", "-22000"]);
    let line = bad.lines().position(|l| l.contains("-22000")).unwrap() + 1;
    assert_eq!(e.line, Some(line), "{e}");
    let bad = set_in_toml(&text, "crane.boom.mas_kg", "1.0");
    let e = parse_scenario(&bad, Path::new("one.toml")).unwrap_err();
    assert_names(&e, Path::new("one.toml"), "crane.boom.mas_kg", &["unknown field"]);
    let mut doc: toml_edit::DocumentMut = text.parse().unwrap();
    doc["crane"]["shock_absorber"].as_table_mut().unwrap().remove("delta1_m");
    let e = parse_scenario(&doc.to_string(), Path::new("one.toml")).unwrap_err();
    assert_names(&e, Path::new("one.toml"), "crane.shock_absorber.delta1_m", &["missing field"]);
    let bad = set_in_toml(&example_text("lc1.toml"), "crane", "1");
    let (e, case) = case_error(&bad);
    assert_names(&e, &case, "crane", &["a string (the path of the crane file) or a table"]);
}

/// `text` with the value at the dotted key path `key` (`a.b[0].c`) set to
/// `value` (TOML), tables created as needed.
fn set_in_toml(text: &str, key: &str, value: &str) -> String {
    let mut doc: toml_edit::DocumentMut = text.parse().unwrap();
    let value: toml_edit::Value = value.parse().unwrap();
    let mut item = doc.as_item_mut();
    for part in key.split('.') {
        let (name, index) = match part.split_once('[') {
            Some((n, i)) => (n, Some(i.trim_end_matches(']').parse::<usize>().unwrap())),
            None => (part, None),
        };
        item = &mut item[name];
        if let Some(i) = index {
            item = &mut item[i];
        }
    }
    *item = toml_edit::Item::Value(value);
    doc.to_string()
}

/// A bad value: the case file it is tried with, the key path as
/// [`Scenario::validate`] names it (`crane.` + the crane file's key, or
/// `case.` + the case file's), the value as TOML in the key's unit, and
/// words of the message.
type BadInput = (&'static str, &'static str, &'static str, &'static [&'static str]);

/// The one table of bad inputs that drives both the TOML reader and
/// `Scenario::validate`.
const BAD_INPUTS: &[BadInput] = &[
    ("lc1.toml", "crane.gravity_m_s2", "0.0", &["positive"]),
    ("lc1.toml", "crane.structural_damping_time_s", "-0.001", &["must not be negative", "between 0 and 10 s"]),
    ("lc1.toml", "crane.pedestal.bending_stiffness_N_m2", "1e16", &["between 1e3 and 1e15 N·m²"]),
    ("lc1.toml", "crane.king.mass_kg", "1e308", &["between 1e-3 and 1e10 kg", "got 1e308"]),
    ("lc1.toml", "crane.king.inertia_kg_m2", "[4.0e5, 6.0e5, 1e13]", &["component 3 (z)", "1e-6 and 1e12"]),
    ("lc1.toml", "crane.a_frame.height_m", "1e5", &["between 1e-3 and 1e4 m"]),
    ("lc1.toml", "crane.boom.mass_kg", "-22000.0", &["positive", "-22000"]),
    ("lc1.toml", "crane.boom.foot_pin_m", "[2.0, 2e4, 2.5]", &["component 2 (y)"]),
    ("lc1.toml", "crane.shock_absorber.sheave_mass_kg", "8e-4", &["between 1 and 1e10 kg", "got 0.0008"]),
    ("lc1.toml", "crane.shock_absorber.rest_position_m", "[0.0328, 0.0, 1.2]", &["guide sheave", "0.1 m"]),
    ("lc1.toml", "crane.shock_absorber.s1_N", "1e10", &["between 1 and 1e9 N"]),
    ("lc1.toml", "crane.shock_absorber.s2_N", "90000.0", &["greater than S1"]),
    ("lc1.toml", "crane.shock_absorber.s2_N", "1e9", &["softer than the end ranges"]),
    ("lc1.toml", "crane.shock_absorber.delta1_m", "1e-4", &["between 1e-3 and 10 m"]),
    ("lc1.toml", "crane.shock_absorber.delta2_m", "0.02", &["greater than delta1"]),
    ("lc1.toml", "crane.shock_absorber.a", "1.001", &["between 1.01 and 10", "got 1.001"]),
    ("lc1.toml", "crane.shock_absorber.a", "1.0", &["greater than 1"]),
    ("lc1.toml", "crane.shock_absorber.damping_N_s_m", "1e9", &["between 0 and 1e7 N·s/m"]),
    ("lc1.toml", "crane.shock_absorber.max_stroke_m", "0.5", &["greater than delta2_m"]),
    ("lc1.toml", "crane.shock_absorber.stop_stiffness_N_m", "1e13", &["between 1e3 and 1e12 N/m"]),
    ("lc1.toml", "crane.shock_absorber.safe_stroke_m", "11.0", &["between 0 and 10 m"]),
    ("lc1.toml", "crane.hoist_rope.ea_N", "1e308", &["between 1e3 and 1e11 N"]),
    ("lc1.toml", "crane.hoist_rope.drum_radius_m", "5e-324", &["got 5e-324"]),
    ("lc1.toml", "crane.hoist_rope.tip_sheave_m", "[1e308, 0.0, 0.0]", &["component 1 (x)"]),
    ("lc1.toml", "crane.hoist_rope.tip_sheave_m", "[0.05, 0.0, 1.2]", &["guide sheave", "at least 0.1 m"]),
    ("lc1.toml", "crane.hoist_rope.guide_sheave_m", "[-3.616, 0.0, 4.263]", &["hoist drum", "at least 0.1 m"]),
    ("lc1.toml", "crane.hoist_rope.falls", "0", &["whole number from 1 to 100", "got 0"]),
    ("lc1.toml", "crane.hoist_rope.two_block_distance_m", "0.01", &["between 0.1 and 100 m"]),
    ("lc1.toml", "crane.luffing_rope.damping_time_s", "1e9", &["between 0 and 10 s"]),
    ("lc1.toml", "crane.luffing_rope.drum_m", "[-1.0, 0.0, 16.05]", &["A-frame apex", "at least 0.1 m"]),
    ("lc1.toml", "crane.luffing_rope.falls", "101", &["whole number from 1 to 100"]),
    ("lc1.toml", "crane.luffing_rope.reference_angle_deg", "90.0", &["strictly between 0 and 90°"]),
    ("lc1.toml", "crane.hoist_winch.drum_inertia_kg_m2", "1e-3", &["between 1 and 1e12 kg·m²"]),
    ("lc1.toml", "crane.hoist_winch.stall_torque_N_m", "1e9", &["between 1 and 1e8 N·m"]),
    ("lc1.toml", "crane.hoist_winch.rated_speed_rad_s", "1e4", &["between 1e-3 and 1e3 rad/s"]),
    ("lc1.toml", "crane.hoist_winch.no_load_speed_rad_s", "2.9", &["rated_speed"]),
    ("lc1.toml", "crane.capacity.swl_radius_m", "[8.0, 8.0]", &["must increase strictly", "element 2 (8 m)"]),
    ("lc1.toml", "crane.capacity.swl_kg", "[30000.0, 20000.0]", &["it has 2 values, swl_radius_m has 18"]),
    ("lc1.toml", "crane.capacity.hoist_rope_mbl_N", "50.0", &["between 100 and 1e9 N"]),
    ("lc1.toml", "crane.capacity.hoist_rope_safety_factor", "1.0", &["between 1 and 100 (1 excluded)"]),
    ("lc1.toml", "crane.capacity.slew_bearing_tilting_moment_N_m", "1e13", &["between 1 and 1e12 N·m"]),
    ("lc1.toml", "crane.capacity.foot_pin_force_N", "0.0", &["must be positive"]),
    ("lc2.toml", "case.run.t_end_s", "1e6", &["between 1e-3 and 1e5 s"]),
    ("lc2.toml", "case.run.rtol", "0.1", &["0.1 excluded"]),
    ("lc2.toml", "case.run.atol", "1e-300", &["between 1e-14 and 1"]),
    ("lc2.toml", "case.run.output_interval_s", "1e-9", &["between 1e-6 and 1e5 s"]),
    ("lc2.toml", "case.run.output_interval_s", "13.0", &["must not exceed t_end_s"]),
    ("lc2.toml", "case.structure.boom_elements", "201", &["whole number from 0 (rigid) to 200"]),
    ("lc2.toml", "case.vessel.rest_position_m", "[22.0, 0.0, -2e4]", &["component 3 (z)"]),
    ("lc2.toml", "case.vessel.velocity_m_s", "[0.0, 100.0, 0.0]", &["between -50 and 50 m/s"]),
    ("lc2.toml", "case.vessel.heave[0].amplitude_m", "1e3", &["between -100 and 100 m"]),
    ("lc2.toml", "case.vessel.heave[0].phase_rad", "1e308", &["between -1e3 and 1e3 rad"]),
    ("lc2.toml", "case.load.mass_kg", "0.01", &["between 0.1 and 1e10 kg"]),
    ("lc2.toml", "case.load.resting_point_m", "[0.0, 0.0, 2e4]", &["component 3 (z)"]),
    ("lc2.toml", "case.load.slack_m", "-0.5", &["must not be negative"]),
    ("lc2.toml", "case.hoist.hook_speed_m_s", "1e308", &["between -20 and 20 m/s"]),
    ("lc2.toml", "case.hoist.ramp_s", "1e6", &["between 0 and 1e5 s"]),
    ("lc2.toml", "case.hoist.stop_s", "0.25", &["start_s + ramp_s"]),
    ("lc3.toml", "case.base.roll[0].amplitude_deg", "90.0", &["between -45 and 45°"]),
    ("lc3.toml", "case.slew.rate_deg_s", "400.0", &["between -90 and 90°/s"]),
    ("lc3.toml", "case.slew.stop_s", "1e6", &["between 0 and 1e5 s"]),
    ("lc3.toml", "case.slew.start_s", "-1.0", &["must not be negative"]),
];

/// The file key of a path of [`BAD_INPUTS`]: `(true, key)` for the crane
/// file, `(false, key)` for the case file.
fn file_key(key: &str) -> (bool, &str) {
    match (key.strip_prefix("crane."), key.strip_prefix("case.")) {
        (Some(k), _) => (true, k),
        (_, Some(k)) => (false, k),
        _ => panic!("{key}: neither crane. nor case."),
    }
}

#[test]
fn the_reader_refuses_every_bad_input() {
    for &(case, key, value, words) in BAD_INPUTS {
        let (in_crane, file_key) = file_key(key);
        let (e, path) = if in_crane {
            crane_error(&set_in_toml(&example_text("reference-crane.toml"), file_key, value))
        } else {
            case_error(&set_in_toml(&example_text(case), file_key, value))
        };
        assert_names(&e, &path, file_key, words);
        assert!(e.line.is_some(), "{e}");
        // The same in one file with the crane inline: the full path.
        let one = to_toml(&load(case).scenario);
        let one_key = if in_crane { key } else { file_key };
        let e = parse_scenario(&set_in_toml(&one, one_key, value), Path::new("one.toml")).unwrap_err();
        assert_names(&e, Path::new("one.toml"), one_key, words);
        assert!(e.line.is_some(), "{e}");
    }
}

/// The scenario with the value at `key` (a path of [`BAD_INPUTS`]) set to
/// `value` (TOML, in the key's unit), as code or a form would set it.
fn set_in_scenario(sc: &mut Scenario, key: &str, value: &str) {
    let v: toml_edit::Value = value.parse().unwrap();
    let x = v.as_float().or_else(|| v.as_integer().map(|i| i as f64)).unwrap_or(f64::NAN);
    let p = || {
        let a = v.as_array().unwrap();
        let c: Vec<f64> = a.iter().map(|c| c.as_float().unwrap()).collect();
        nalgebra::Vector3::new(c[0], c[1], c[2])
    };
    let values = || -> Vec<f64> { v.as_array().unwrap().iter().map(|c| c.as_float().unwrap()).collect() };
    let (c, k) = (&mut sc.crane, &mut sc.case);
    let capacity = c.capacity.as_mut();
    let ch = c.shock_absorber.characteristic.parameters();
    let characteristic = Characteristic::from_parameters;
    let kinematic = |k: &mut offcrane::description::LoadCase| match &mut k.hoist {
        HoistDrive::Kinematic(p) => *p,
        HoistDrive::Force => panic!("not kinematic"),
    };
    match key {
        "crane.gravity_m_s2" => c.gravity = x,
        "crane.structural_damping_time_s" => c.structural_damping_time = x,
        "crane.pedestal.bending_stiffness_N_m2" => c.pedestal.bending_stiffness = x,
        "crane.king.mass_kg" => c.king.mass = x,
        "crane.king.inertia_kg_m2" => c.king.inertia = p(),
        "crane.a_frame.height_m" => c.a_frame.height = x,
        "crane.boom.mass_kg" => c.boom.mass = x,
        "crane.boom.foot_pin_m" => c.boom.foot_pin = p(),
        "crane.shock_absorber.sheave_mass_kg" => c.shock_absorber.sheave_mass = x,
        "crane.shock_absorber.rest_position_m" => c.shock_absorber.rest_position = p(),
        "crane.shock_absorber.s1_N" => {
            c.shock_absorber.characteristic = characteristic(CharacteristicParameters { s1: x, ..ch })
        }
        "crane.shock_absorber.s2_N" => {
            c.shock_absorber.characteristic = characteristic(CharacteristicParameters { s2: x, ..ch })
        }
        "crane.shock_absorber.delta1_m" => {
            c.shock_absorber.characteristic = characteristic(CharacteristicParameters { delta1: x, ..ch })
        }
        "crane.shock_absorber.delta2_m" => {
            c.shock_absorber.characteristic = characteristic(CharacteristicParameters { delta2: x, ..ch })
        }
        "crane.shock_absorber.a" => {
            c.shock_absorber.characteristic = characteristic(CharacteristicParameters { a: x, ..ch })
        }
        "crane.shock_absorber.damping_N_s_m" => c.shock_absorber.damping = x,
        "crane.shock_absorber.max_stroke_m" => c.shock_absorber.max_stroke = x,
        "crane.shock_absorber.stop_stiffness_N_m" => c.shock_absorber.stop_stiffness = x,
        "crane.shock_absorber.safe_stroke_m" => c.shock_absorber.safe_stroke = x,
        "crane.hoist_rope.ea_N" => c.hoist_rope.ea = x,
        "crane.hoist_rope.drum_radius_m" => c.hoist_rope.drum_radius = x,
        "crane.hoist_rope.tip_sheave_m" => c.hoist_rope.tip_sheave = p(),
        "crane.hoist_rope.guide_sheave_m" => c.hoist_rope.guide_sheave = p(),
        "crane.hoist_rope.falls" => c.hoist_rope.falls = x as u32,
        "crane.hoist_rope.two_block_distance_m" => c.hoist_rope.two_block_distance = x,
        "crane.luffing_rope.damping_time_s" => c.luffing_rope.damping_time = x,
        "crane.luffing_rope.drum_m" => c.luffing_rope.drum = p(),
        "crane.luffing_rope.falls" => c.luffing_rope.falls = x as u32,
        "crane.luffing_rope.reference_angle_deg" => c.luffing_rope.reference_angle = x.to_radians(),
        "crane.hoist_winch.drum_inertia_kg_m2" => c.hoist_winch.drum_inertia = x,
        "crane.hoist_winch.stall_torque_N_m" => c.hoist_winch.stall_torque = x,
        "crane.hoist_winch.rated_speed_rad_s" => c.hoist_winch.rated_speed = x,
        "crane.hoist_winch.no_load_speed_rad_s" => c.hoist_winch.no_load_speed = x,
        "crane.capacity.swl_radius_m" => capacity.unwrap().swl_radius = values(),
        "crane.capacity.swl_kg" => capacity.unwrap().swl = values(),
        "crane.capacity.hoist_rope_mbl_N" => capacity.unwrap().hoist_rope.as_mut().unwrap().minimum_breaking_load = x,
        "crane.capacity.hoist_rope_safety_factor" => capacity.unwrap().hoist_rope.as_mut().unwrap().safety_factor = x,
        "crane.capacity.slew_bearing_tilting_moment_N_m" => capacity.unwrap().slew_bearing_tilting_moment = Some(x),
        "crane.capacity.foot_pin_force_N" => capacity.unwrap().foot_pin_force = Some(x),
        "case.run.t_end_s" => k.run.t_end = x,
        "case.run.rtol" => match &mut k.run.integrator {
            IntegratorChoice::Adaptive { rtol, .. } | IntegratorChoice::Stiff { rtol, .. } => *rtol = x,
            IntegratorChoice::Rk4 { .. } => panic!("rk4"),
        },
        "case.run.atol" => match &mut k.run.integrator {
            IntegratorChoice::Adaptive { atol, .. } | IntegratorChoice::Stiff { atol, .. } => *atol = x,
            IntegratorChoice::Rk4 { .. } => panic!("rk4"),
        },
        "case.run.output_interval_s" => k.run.output_interval = x,
        "case.structure.boom_elements" => k.structure.boom = x as usize,
        "case.vessel.rest_position_m" => k.vessel.rest_position = p(),
        "case.vessel.velocity_m_s" => k.vessel.velocity = p(),
        "case.vessel.heave[0].amplitude_m" => k.vessel.series[2][0].amplitude = x,
        "case.vessel.heave[0].phase_rad" => k.vessel.series[2][0].phase = x,
        "case.load.mass_kg" => k.load.mass = x,
        "case.load.resting_point_m" => k.load.resting_point = p(),
        "case.load.slack_m" => match &mut k.load.start {
            LoadStart::OnDeck { slack } | LoadStart::FixedToDeck { slack } => *slack = x,
            LoadStart::InAir { .. } => panic!("in air"),
        },
        "case.hoist.hook_speed_m_s" => k.hoist = HoistDrive::Kinematic(SpeedProfile { speed: x, ..kinematic(k) }),
        "case.hoist.ramp_s" => k.hoist = HoistDrive::Kinematic(SpeedProfile { ramp: x, ..kinematic(k) }),
        "case.hoist.stop_s" => k.hoist = HoistDrive::Kinematic(SpeedProfile { stop: Some(x), ..kinematic(k) }),
        "case.base.roll[0].amplitude_deg" => k.base.series[3][0].amplitude = x * (PI / 180.0),
        "case.slew.rate_deg_s" => k.slew.speed = x.to_radians(),
        "case.slew.stop_s" => k.slew.stop = Some(x),
        "case.slew.start_s" => k.slew.start = x,
        other => panic!("no setter for {other}"),
    }
}

#[test]
fn validate_refuses_every_bad_input_naming_the_same_key() {
    for &(case, key, value, words) in BAD_INPUTS {
        let mut sc = load(case).scenario;
        set_in_scenario(&mut sc, key, value);
        let e = sc.validate().expect_err(key);
        assert_eq!(e.key, key, "{e}");
        for w in words {
            assert!(e.message.contains(w), "`{w}` not in: {e}");
        }
        assert!(e.to_string().starts_with(&format!("{key}: ")), "{e}");
        // The same message as the reader's, but for the line.
        let (in_crane, file_key) = file_key(key);
        let (read, _) = if in_crane {
            crane_error(&set_in_toml(&example_text("reference-crane.toml"), file_key, value))
        } else {
            case_error(&set_in_toml(&example_text(case), file_key, value))
        };
        assert_eq!(e.message, read.message, "{key}");
    }
}

/// The `validate` lines quoted in docs/scenario.md are what it gives.
#[test]
fn the_docs_quote_validate() {
    let doc = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../../docs/scenario.md")).unwrap();
    for (case, key, value) in [
        ("lc2.toml", "crane.shock_absorber.s1_N", "1e10"),
        ("lc2.toml", "case.load.mass_kg", "0.01"),
        ("lc2.toml", "case.vessel.heave[0].amplitude_m", "1e3"),
    ] {
        let mut sc = load(case).scenario;
        set_in_scenario(&mut sc, key, value);
        let e = sc.validate().unwrap_err();
        assert!(doc.contains(&format!("\n{e}\n")), "{e}");
    }
}

// ---------------------------------------------------------------------------
// Keys of a fixed number of numbers
// ---------------------------------------------------------------------------

/// Every key that holds a fixed number of numbers (a point or vector), with
/// that number: the crane file's (`crane.` …) and the case file's (`case.`
/// …). [`every_fixed_length_key_is_listed`] holds the list to the reader's
/// declarations and to docs/scenario.md.
const FIXED_LENGTH_KEYS: &[(&str, usize)] = &[
    ("crane.king.centre_of_mass_m", 3),
    ("crane.king.inertia_kg_m2", 3),
    ("crane.a_frame.foot_m", 3),
    ("crane.boom.foot_pin_m", 3),
    ("crane.shock_absorber.rest_position_m", 3),
    ("crane.hoist_rope.drum_m", 3),
    ("crane.hoist_rope.guide_sheave_m", 3),
    ("crane.hoist_rope.tip_sheave_m", 3),
    ("crane.luffing_rope.drum_m", 3),
    ("crane.luffing_rope.bridle_m", 3),
    ("case.base.rest_position_m", 3),
    ("case.vessel.deck_area_m", 4),
    ("case.base.velocity_m_s", 3),
    ("case.base.raos.origin_m", 3),
    ("case.vessel.rest_position_m", 3),
    ("case.vessel.velocity_m_s", 3),
    ("case.vessel.raos.origin_m", 3),
    ("case.sea.record_point_m", 2),
    ("case.load.resting_point_m", 3),
    ("case.load.offset_m", 3),
];

/// The list above is complete: every field the reader declares as an
/// array of N numbers (`[f64; N]`, in src/scenario/raw.rs) is in it with
/// its N, and every key whose rule in docs/scenario.md is "each component"
/// (a vector's) is in it; so that a new point key cannot go untested.
#[test]
fn every_fixed_length_key_is_listed() {
    let raw = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/src/scenario/raw.rs")).unwrap();
    let mut declared = 0;
    for line in raw.lines().map(str::trim) {
        let Some(rest) = line.strip_prefix("pub(super) ") else { continue };
        let Some((name, ty)) = rest.split_once(": ") else { continue };
        if !(ty.ends_with(',') && name.chars().all(|c| c.is_ascii_alphanumeric() || c == '_')) {
            continue;
        }
        let Some(n) = ty.split("[f64; ").nth(1).and_then(|t| t.split(']').next()) else { continue };
        let n: usize = n.parse().unwrap();
        declared += 1;
        assert!(
            FIXED_LENGTH_KEYS.iter().any(|(k, m)| k.ends_with(&format!(".{name}")) && *m == n),
            "raw.rs declares `{name}: {ty}`: add its keys to FIXED_LENGTH_KEYS"
        );
    }
    assert!(declared >= 15, "{declared} fields of [f64; N] found in raw.rs");
    let doc = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../../docs/scenario.md")).unwrap();
    let mut vectors = 0;
    for line in doc.lines().filter(|l| l.starts_with("| `") && l.contains("| each component ")) {
        let key = line.split('`').nth(1).unwrap();
        vectors += 1;
        assert!(FIXED_LENGTH_KEYS.iter().any(|(k, _)| k.ends_with(&format!(".{key}"))), "docs: {line}");
    }
    assert!(vectors >= 15, "{vectors} vector rows in docs/scenario.md");
}

/// lc5-sea.toml (a case with every table a key of the list needs, or none
/// in its way) with the reference crane and its RAO file, in a fresh
/// folder, `edit` applied to the crane or the case text: the case's path
/// and the edited file's.
fn write_lc5(in_crane: bool, edit: impl Fn(&str) -> String) -> (PathBuf, PathBuf) {
    let dir = temp_dir();
    let (mut crane, mut case) = (example_text("reference-crane.toml"), example_text("lc5-sea.toml"));
    if in_crane {
        crane = edit(&crane);
    } else {
        case = edit(&case);
    }
    std::fs::write(dir.join("reference-crane.toml"), crane).unwrap();
    std::fs::write(dir.join("case.toml"), case).unwrap();
    std::fs::copy(example("supply-vessel-80m.rao.csv"), dir.join("supply-vessel-80m.rao.csv")).unwrap();
    let edited = dir.join(if in_crane { "reference-crane.toml" } else { "case.toml" });
    (dir.join("case.toml"), edited)
}

/// A point key with fewer or more elements than it holds is refused naming
/// the key, in the crane or case file and with the crane inline, where
/// the reader once took the first N of a longer array and dropped the
/// rest (`[22.0, 0.0, -20.0, 99.0, "junk", true, nan]` read as the first
/// three); N numbers read as before.
#[test]
fn a_point_key_of_the_wrong_length_is_refused_naming_it() {
    let original = load("lc5-sea.toml").scenario;
    let inline = to_toml(&original);
    for &(key, n) in FIXED_LENGTH_KEYS {
        let (in_crane, file_key) = file_key(key);
        // The key's own values where the example has them, else zeros.
        let text = if in_crane { example_text("reference-crane.toml") } else { example_text("lc5-sea.toml") };
        let doc: toml_edit::DocumentMut = text.parse().unwrap();
        let mut item = doc.as_item();
        for part in file_key.split('.') {
            item = item.get(part).unwrap_or(&toml_edit::Item::None);
        }
        let given: Option<Vec<String>> =
            item.as_array().map(|a| a.iter().map(|v| v.to_string().trim().to_string()).collect());
        let own = given.clone().unwrap_or_else(|| vec!["0.0".to_string(); n]);
        assert_eq!(own.len(), n, "{key}");
        let list = |v: &[String]| format!("[{}]", v.join(", "));
        let junk: Vec<String> = ["99.0", "\"junk\"", "true", "nan"].map(String::from).to_vec();
        let too_few = own[..n - 1].to_vec();
        let one_more = [own.clone(), vec!["0.0".into()]].concat();
        // Padded to three numbers and filled up with junk to seven.
        let pad = vec!["1.0".into(); 3usize.saturating_sub(n)];
        let seven = [own.clone(), pad, junk[..7 - n.max(3)].to_vec()].concat();
        assert_eq!(seven.len(), 7);
        for (value, count) in [(list(&too_few), n - 1), (list(&one_more), n + 1), (list(&seven), 7)] {
            let plural = if count == 1 { "" } else { "s" };
            let words = [format!("must be {n} numbers ["), format!("got {count} element{plural}")];
            let words: Vec<&str> = words.iter().map(String::as_str).collect();
            let (case, edited) = write_lc5(in_crane, |t| set_in_toml(t, file_key, &value));
            let e = load_scenario(&case).expect_err(key);
            let _ = std::fs::remove_dir_all(case.parent().unwrap());
            assert_names(&e, &edited, file_key, &words);
            assert!(e.line.is_some(), "{e}");
            let one_key = if in_crane { key } else { file_key };
            let e = parse_scenario(&set_in_toml(&inline, one_key, &value), Path::new("one.toml")).unwrap_err();
            assert_names(&e, Path::new("one.toml"), one_key, &words);
        }
        // N numbers: the key's own values read as the example does; a key
        // the example lacks set to zeros is its default, or refused by
        // another rule (offset_m on the deck, record_point_m without a
        // record, [base.raos] without its file), never by its length.
        let (case, _) = write_lc5(in_crane, |t| set_in_toml(t, file_key, &list(&own)));
        let read = load_scenario(&case);
        let _ = std::fs::remove_dir_all(case.parent().unwrap());
        match read {
            Ok(mut l) => {
                // The RAO table is read from the fresh folder: its path is
                // the only difference the folder makes.
                if let (Some(sea), Some(own)) = (l.scenario.case.sea.as_mut(), original.case.sea.as_ref()) {
                    sea.vessel.file = own.vessel.file.clone();
                }
                assert_same(&l.scenario, &original, key)
            }
            Err(e) => {
                assert!(given.is_none() && !e.message.contains("numbers ["), "{key}: {e}");
            }
        }
    }
}

/// The numbers written in `text` (`42 000`, `4.875e6`, `0.05`, `−20`),
/// as absolute values: a table may give a sign in words.
fn numbers_in(text: &str) -> Vec<f64> {
    let text = text.replace(['\u{202f}', '\u{2009}', '\u{a0}'], " ");
    let b = text.as_bytes();
    let mut out = Vec::new();
    let mut i = 0;
    while i < b.len() {
        if !b[i].is_ascii_digit() || (i > 0 && (b[i - 1].is_ascii_alphanumeric() || b[i - 1] == b'.')) {
            i += 1;
            continue;
        }
        let mut s = String::new();
        // Digits, groups of three after a space, a fraction, an exponent.
        while i < b.len() && b[i].is_ascii_digit() {
            s.push(b[i] as char);
            i += 1;
        }
        let grouped = s.len() <= 3;
        while grouped
            && i + 3 < b.len()
            && b[i] == b' '
            && b[i + 1..i + 4].iter().all(u8::is_ascii_digit)
            && b.get(i + 4).is_none_or(|c| !c.is_ascii_digit())
        {
            s.push_str(&text[i + 1..i + 4]);
            i += 4;
        }
        if i + 1 < b.len() && b[i] == b'.' && b[i + 1].is_ascii_digit() {
            s.push('.');
            i += 1;
            while i < b.len() && b[i].is_ascii_digit() {
                s.push(b[i] as char);
                i += 1;
            }
        }
        if i + 1 < b.len() && (b[i] == b'e' || b[i] == b'E') {
            let mut j = i + 1;
            if j < b.len() && (b[j] == b'-' || b[j] == b'+') {
                j += 1;
            }
            if j < b.len() && b[j].is_ascii_digit() {
                s.push('e');
                s.push_str(&text[i + 1..j]);
                i = j;
                while i < b.len() && b[i].is_ascii_digit() {
                    s.push(b[i] as char);
                    i += 1;
                }
            }
        }
        if let Ok(x) = s.parse::<f64>() {
            out.push(x);
        }
    }
    out
}

/// Every number in a TOML item, with its dotted path.
fn toml_numbers(item: &toml_edit::Item, path: String, out: &mut Vec<(String, f64)>) {
    fn value(v: &toml_edit::Value, path: String, out: &mut Vec<(String, f64)>) {
        match v {
            toml_edit::Value::Integer(i) => out.push((path, *i.value() as f64)),
            toml_edit::Value::Float(f) => out.push((path, *f.value())),
            toml_edit::Value::Array(a) => {
                for (k, e) in a.iter().enumerate() {
                    value(e, format!("{path}[{k}]"), out);
                }
            }
            toml_edit::Value::InlineTable(t) => {
                for (k, e) in t.iter() {
                    value(e, format!("{path}.{k}"), out);
                }
            }
            _ => {}
        }
    }
    match item {
        toml_edit::Item::Value(v) => value(v, path, out),
        toml_edit::Item::Table(t) => {
            for (k, e) in t.iter() {
                toml_numbers(e, if path.is_empty() { k.to_string() } else { format!("{path}.{k}") }, out);
            }
        }
        toml_edit::Item::ArrayOfTables(a) => {
            for (n, t) in a.iter().enumerate() {
                for (k, e) in t.iter() {
                    toml_numbers(e, format!("{path}[{n}].{k}"), out);
                }
            }
        }
        toml_edit::Item::None => {}
    }
}

/// `docs/reference-crane.md`, the repository's account of the reference
/// crane and its load cases, gives every number the shipped scenario files
/// use (each to 1e-9 relative; signs may be given in words).
#[test]
fn the_reference_crane_page_gives_every_number_of_the_examples() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let page = std::fs::read_to_string(root.join("docs/reference-crane.md")).unwrap();
    let written = numbers_in(&page);
    let mut missing = Vec::new();
    let mut files: Vec<PathBuf> = std::fs::read_dir(root.join("examples"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|x| x == "toml"))
        .collect();
    files.sort();
    assert!(files.len() >= 9, "{files:?}");
    for f in &files {
        let doc: toml_edit::DocumentMut = std::fs::read_to_string(f).unwrap().parse().unwrap();
        let mut found = Vec::new();
        toml_numbers(doc.as_item(), String::new(), &mut found);
        for (key, v) in found {
            if !written.iter().any(|w| (w - v.abs()).abs() <= 1e-9 * v.abs().max(1.0)) {
                missing.push(format!("{}: {key} = {v}", f.file_name().unwrap().to_string_lossy()));
            }
        }
    }
    assert!(missing.is_empty(), "docs/reference-crane.md does not give: {missing:#?}");
}

#[test]
fn numbers_in_text_are_read_as_written() {
    assert_eq!(numbers_in("42 000 kg, 4.875e6 N/m, −20 m, 0.05 m; n4 = 7"), vec![42000.0, 4.875e6, 20.0, 0.05, 7.0]);
    assert_eq!(numbers_in("1 2 3"), vec![1.0, 2.0, 3.0]);
}

#[test]
fn the_descriptions_defaults_are_the_shipped_reference_crane_lc2_and_lc5s_sea() {
    use offcrane::description::{CraneDescription, LoadCase, SeaState};
    let lc2 = load("lc2.toml").scenario;
    assert_eq!(lc2.crane, CraneDescription::default());
    assert_eq!(lc2.case, LoadCase::default());
    assert_eq!(lc2, Scenario::default());
    // LC-5's sea state is the default but for the frequency band, which
    // the reader narrows to the vessel's RAO table.
    let lc5 = load("lc5-sea.toml").scenario;
    let sea = lc5.case.sea.as_ref().expect("LC-5 has a sea");
    let (lo, hi) = sea.vessel.table.omega_range();
    let d = SeaState::default();
    assert_eq!(sea.state.omega_min, d.omega_min.max(lo));
    assert_eq!(sea.state.omega_max, d.omega_max.min(hi));
    assert_eq!(SeaState { omega_min: d.omega_min.max(lo), omega_max: d.omega_max.min(hi), ..d }, sea.state);
}

#[test]
fn the_reader_fills_in_the_defaults_a_file_leaves_out() {
    use offcrane::description::{CraneDescription, LoadCase};
    // The reference crane without its optional keys reads as the default.
    let mut text = example_text("reference-crane.toml");
    for key in ["gravity_m_s2", "safe_stroke_m"] {
        text = edit(&text, key, "");
    }
    assert!(!text.contains("two_block_distance_m"));
    let crane = parse_crane(&text, &example("reference-crane.toml")).unwrap();
    assert_eq!(crane, CraneDescription::default());
    // LC-2 without its optional keys (tolerances, output interval, resting
    // point, slack) reads as the default case.
    let mut case = example_text("lc2.toml");
    for key in ["rtol", "atol", "output_interval_s", "resting_point_m", "slack_m"] {
        case = edit(&case, key, "");
    }
    let sc = parse_scenario(&case, &example("lc2.toml")).unwrap().scenario;
    assert_eq!(sc.case, LoadCase::default());
}

#[test]
fn a_scenario_built_in_code_from_the_defaults_runs_as_its_file_does() {
    let mut from_file = load("lc2.toml").scenario;
    let mut in_code = Scenario::default();
    for sc in [&mut from_file, &mut in_code] {
        sc.case.run.t_end = 3.0;
        sc.case.load.mass = 12_000.0;
    }
    let run = |sc: &Scenario| {
        let mut s = offcrane::simulate::run(sc, &mut |_| {}).unwrap().summary;
        s.solver_wall_s = 0.0;
        s
    };
    assert_eq!(run(&in_code), run(&from_file));
}
