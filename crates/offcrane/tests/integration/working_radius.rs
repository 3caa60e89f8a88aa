//! The boom's start angle or working radius as a load-case setting
//! (`[boom]`): the radius against the hand calculation of the tip's
//! position, the luffing rope unstretched at the start angle, the deck
//! placed under the hook, and the statics and modes at two radii.

use std::f64::consts::PI;
use std::path::Path;

use nalgebra::Vector3;
use offcrane::description::{BoomError, BoomStart, HoistDrive, LoadStart, Scenario, SpeedProfile};
use offcrane::integrators::OdeSystem;
use offcrane::model::{Crane, CraneModel};
use offcrane::modes::ModalAnalysis;
use offcrane::scenario::{load_scenario, parse_scenario};

fn examples() -> std::path::PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples")
}

fn example(name: &str) -> Scenario {
    load_scenario(&examples().join(name)).unwrap_or_else(|e| panic!("{e}")).scenario
}

/// LC-2's text with `from` replaced by `to` (asserted present), read as if
/// it were examples/lc2.toml.
fn lc2_with(edits: &[(&str, &str)]) -> Result<offcrane::scenario::Loaded, offcrane::scenario::ScenarioError> {
    let file = examples().join("lc2.toml");
    let mut text = std::fs::read_to_string(&file).unwrap();
    for (from, to) in edits {
        assert!(text.contains(from), "lc2.toml lacks {from:?}");
        text = text.replacen(from, to, 1);
    }
    parse_scenario(&text, &file)
}

#[test]
fn the_radius_is_the_hand_calculation_of_the_tip_position() {
    let c = example("lc2.toml").crane;
    // Reference crane: foot pin (2, 0, 2.5) in {2}, tip (40, 0, 0) in {4}:
    // r = 2 + 40·cos ψ.
    for deg in [10.0f64, 35.0, 60.0, 80.0] {
        let psi = deg.to_radians();
        let hand = 2.0 + 40.0 * psi.cos();
        assert!((c.working_radius(psi) - hand).abs() < 1e-12, "{deg}°");
        let tip = c.tip_in_slewing_frame(psi);
        assert!((tip - Vector3::new(hand, 0.0, 2.5 + 40.0 * psi.sin())).norm() < 1e-12, "{deg}°: {tip}");
    }
    assert!((c.working_radius(PI / 3.0) - 22.0).abs() < 1e-12, "the reference vessel lies under the tip at 60°");
    let psi = c.luffing_angle_for_radius(25.0).unwrap();
    assert!((psi - (23.0f64 / 40.0).acos()).abs() < 1e-14, "{}", psi.to_degrees());
    // Out of reach: the radii of (0°, 90°) are 2 m … 42 m.
    for r in [1.5, 42.5, f64::NAN] {
        match c.luffing_angle_for_radius(r) {
            Err(BoomError::Radius { min, max, .. }) => {
                assert!((min - 2.0).abs() < 1e-12 && (max - 42.0).abs() < 1e-12, "{min} {max}");
            }
            other => panic!("{r} m: {other:?}"),
        }
    }
    assert!(matches!(c.start_angle(BoomStart::Angle(PI / 2.0)), Err(BoomError::Angle(_))));
    assert_eq!(c.start_angle(BoomStart::Reference).unwrap(), c.luffing_rope.reference_angle);

    // A crane whose tip sheave sits off the boom axis (below it and to the
    // side) and whose foot pin is off the slew plane: the closed form of the
    // inverse still gives back every angle of (0°, 90°), and the radius is
    // the hand calculation √(X² + Y²).
    let mut skew = c.clone();
    skew.hoist_rope.tip_sheave = Vector3::new(40.0, 0.4, -1.5);
    skew.boom.foot_pin = Vector3::new(2.0, 0.3, 2.5);
    for deg in [3.0f64, 20.0, 45.0, 70.0, 88.0] {
        let psi = deg.to_radians();
        let (s, co) = psi.sin_cos();
        let x = 2.0 + 40.0 * co + 1.5 * s;
        let r = x.hypot(0.7);
        assert!((skew.working_radius(psi) - r).abs() < 1e-12, "{deg}°");
        let back = skew.luffing_angle_for_radius(r).unwrap();
        assert!((back - psi).abs() < 1e-10, "{deg}°: {}", back.to_degrees());
    }
}

#[test]
fn the_luffing_rope_is_unstretched_at_the_start_angle() {
    let sc = example("lc2.toml");
    let c = &sc.crane;
    let l = &c.luffing_rope;
    let apex = c.a_frame.foot + Vector3::new(0.0, 0.0, c.a_frame.height);
    for start in [BoomStart::Reference, BoomStart::Angle(40f64.to_radians()), BoomStart::Radius(30.0)] {
        let psi = c.start_angle(start).unwrap();
        let (s, co) = psi.sin_cos();
        let b = l.bridle;
        let bridle = c.boom.foot_pin + Vector3::new(b.x * co - b.z * s, b.y, b.x * s + b.z * co);
        let hand = (apex - l.drum).norm() + f64::from(l.falls) * (bridle - apex).norm();
        let mut case = sc.clone();
        case.case.boom = start;
        let crane = Crane::new(&case).unwrap();
        assert_eq!(crane.start_angle(), psi);
        assert!(
            (crane.luffing_unstretched() - hand).abs() < 1e-9,
            "{start:?}: {} vs {hand}",
            crane.luffing_unstretched()
        );
    }
    // A crane built for one start serves no case of another.
    let crane = std::sync::Arc::new(Crane::new(&sc).unwrap());
    let mut other = sc.case.clone();
    other.boom = BoomStart::Radius(30.0);
    let err = CraneModel::for_case(crane, &other).unwrap_err().to_string();
    assert!(err.contains("boom start"), "{err}");
}

#[test]
fn a_radius_puts_the_boom_there_and_the_deck_under_the_hook() {
    let follow = [("rest_position_m = [22.0, 0.0, -20.0]", "rest_height_m = -20.0")];
    let radius = [("[vessel]", "[boom]\nradius_m = 30.0\n\n[vessel]"), follow[0]];
    let loaded = lc2_with(&radius).unwrap();
    assert!(loaded.warnings.is_empty(), "{:?}", loaded.warnings);
    let case = &loaded.scenario.case;
    assert_eq!(case.boom, BoomStart::Radius(30.0));
    // The resting point (0, 0, 2) in {D} lies under the tip at r = 30 m.
    assert!(
        (case.vessel.rest_position - Vector3::new(30.0, 0.0, -20.0)).norm() < 1e-12,
        "{}",
        case.vessel.rest_position
    );
    // Without [boom] the deck that follows the radius is the reference one.
    // (22 m up to the rounding of 40·cos 60°.)
    let mut reference = lc2_with(&follow).unwrap().scenario;
    let lc2 = example("lc2.toml");
    assert!((reference.case.vessel.rest_position - lc2.case.vessel.rest_position).norm() < 1e-12);
    reference.case.vessel.rest_position = lc2.case.vessel.rest_position;
    assert!(reference.case.vessel_under_tip && !lc2.case.vessel_under_tip);
    reference.case.vessel_under_tip = false;
    assert_eq!(reference, lc2);

    // The same start as an angle, with the deck given by hand, is the same run.
    let deg = (28.0f64 / 40.0).acos().to_degrees();
    let angle_text = format!("[boom]\nangle_deg = {deg}\n\n[vessel]");
    let by_angle =
        lc2_with(&[("[vessel]", &angle_text), ("[22.0, 0.0, -20.0]", "[30.0, 0.0, -20.0]")]).unwrap().scenario;
    let mut a = CraneModel::new(&loaded.scenario).unwrap();
    let mut b = CraneModel::new(&by_angle).unwrap();
    let (ya, yb) = (a.initial_state().unwrap().y, b.initial_state().unwrap().y);
    for (i, (p, q)) in ya.iter().zip(&yb).enumerate() {
        assert!((p - q).abs() < 1e-9 * (1.0 + q.abs()), "state {i}: {p} vs {q}");
    }
    // The load rests on the deck under the undeformed tip: the boom, hanging
    // in its stretched luffing rope, has dropped and gone out by r(ψ) − r(ψ₀).
    let e = *a.observe(0.0, &ya);
    let c = &loaded.scenario.crane;
    let psi = ya[a.layout().psi];
    let out = c.working_radius(psi) - 30.0;
    assert!((e.load_position.x - 30.0).abs() < 1e-12 && e.load_position.y.abs() < 1e-12, "{}", e.load_position);
    assert!((e.tip.x - 30.0 - out).abs() < 1e-9 && e.tip.y.abs() < 1e-9, "{} vs {out}", e.tip);
    assert!(out > 0.0 && out < 0.1, "the boom goes out by {out} m");

    // The deck given by hand stays put: a warning says the rope leans.
    let fixed = lc2_with(&[radius[0]]).unwrap();
    assert_eq!(fixed.scenario.case.vessel.rest_position, Vector3::new(22.0, 0.0, -20.0));
    let w = fixed.warnings.join("\n");
    assert!(w.contains("8.00 m across") && w.contains("vessel.rest_height_m"), "{w}");
}

#[test]
fn boom_keys_are_checked_and_written_back() {
    for (edits, key, rule) in [
        (vec![("[vessel]", "[boom]\nradius_m = 45.0\n\n[vessel]")], "boom.radius_m", "from 2.000 to 42.000 m"),
        (vec![("[vessel]", "[boom]\nangle_deg = 90.0\n\n[vessel]")], "boom.angle_deg", "between 0 and 90"),
        (vec![("[vessel]", "[boom]\nangle_deg = 50.0\nradius_m = 20.0\n\n[vessel]")], "boom", "not both"),
        (vec![("[vessel]", "[boom]\nradius = 20.0\n\n[vessel]")], "radius", "unknown field"),
        (
            vec![(
                "rest_position_m = [22.0, 0.0, -20.0]",
                "rest_position_m = [22.0, 0.0, -20.0]\nrest_height_m = -20.0",
            )],
            "vessel.rest_height_m",
            "not both",
        ),
        (vec![("rest_position_m = [22.0, 0.0, -20.0]", "")], "vessel.rest_position_m", "rest_height_m"),
    ] {
        let err = lc2_with(&edits).unwrap_err();
        let text = err.to_string();
        assert!(text.contains("lc2.toml") && text.contains(key) && text.contains(rule), "{text}");
    }
    // The base has no deck to place.
    let err = lc2_with(&[("[vessel]", "[base]\nrest_height_m = 1.0\n\n[vessel]")]).unwrap_err().to_string();
    assert!(err.contains("base.rest_height_m") && err.contains("only for [vessel]"), "{err}");

    // A start angle at which the bridle would meet the A-frame apex is the
    // crane's rope rule, blamed on the case's key: with the apex put where
    // the bridle (13.5, 0, 0) of {4} lies at ψ = 70°, i.e. at the foot pin
    // (2, 0, 2.5) + 13.5·(cos 70°, 0, sin 70°) in {2}, the reference angle
    // of 60° keeps them 2.4 m apart and 70° brings them together.
    let mut close = example("lc2.toml");
    let at = 70f64.to_radians();
    close.crane.a_frame.foot = Vector3::new(2.0 + 13.5 * at.cos(), 0.0, 0.0);
    close.crane.a_frame.height = 2.5 + 13.5 * at.sin();
    close.crane.luffing_rope.bridle = Vector3::new(13.5, 0.0, 0.0);
    close.validate().unwrap_or_else(|e| panic!("at 60° the bridle is clear of the apex: {e}"));
    close.case.boom = BoomStart::Angle(at);
    let err = close.validate().unwrap_err().to_string();
    assert!(
        err.contains("case.boom.angle_deg") && err.contains("luffing_rope.bridle_m") && err.contains("70.00°"),
        "{err}"
    );

    // A deck placed under the tip is written back as its height, so that
    // the case read again at another radius moves the deck there (a case
    // saved from the desktop application, a sweep over boom.radius_m of
    // it); JSON keeps the rule too.
    let placed = lc2_with(&[
        ("[vessel]", "[boom]\nradius_m = 30.0\n\n[vessel]"),
        ("rest_position_m = [22.0, 0.0, -20.0]", "rest_height_m = -20.0"),
    ])
    .unwrap()
    .scenario;
    let text = offcrane::scenario::to_toml(&placed);
    let vessel = &text[text.find("[vessel]").unwrap()..];
    let vessel = &vessel[..vessel[1..].find("\n[").map_or(vessel.len(), |i| i + 1)];
    assert!(vessel.contains("rest_height_m = -20") && !vessel.contains("rest_position_m"), "{vessel}");
    let back = parse_scenario(&text, &examples().join("written.toml")).unwrap().scenario;
    assert_eq!(back, placed);
    let json: Scenario = serde_json::from_str(&serde_json::to_string(&placed).unwrap()).unwrap();
    assert_eq!(json, placed);
    let moved = parse_scenario(&text.replace("radius_m = 30.0", "radius_m = 14.0"), &examples().join("w.toml"))
        .unwrap()
        .scenario;
    assert!(
        (moved.case.vessel.rest_position - Vector3::new(14.0, 0.0, -20.0)).norm() < 1e-9,
        "{:?}",
        moved.case.vessel
    );
    // A deck given by position stays one, without the rule in its JSON.
    let lc2 = example("lc2.toml");
    assert!(!serde_json::to_string(&lc2).unwrap().contains("vessel_under_tip"));
    assert!(offcrane::scenario::to_toml(&lc2).contains("rest_position_m = [22.0"));

    // Written back and read again: the same scenario, radius or angle.
    for start in [BoomStart::Radius(30.0), BoomStart::Angle(0.9)] {
        let mut sc = example("lc2.toml");
        sc.case.boom = start;
        let text = offcrane::scenario::to_toml(&sc);
        let back = parse_scenario(&text, &examples().join("written.toml")).unwrap().scenario;
        assert_eq!(back, sc, "{text}");
    }
}

/// The rigid crane at rest with the load hanging 25 m below the tip.
fn hanging(radius: f64) -> (Scenario, CraneModel, Vec<f64>) {
    let mut sc = example("lc1.toml");
    sc.case.boom = BoomStart::Radius(radius);
    sc.case.load.start = LoadStart::InAir { below_tip: 25.0, offset: Vector3::zeros() };
    sc.case.hoist = HoistDrive::Kinematic(SpeedProfile::STILL);
    let mut model = CraneModel::new(&sc).unwrap();
    let y = model.initial_state().unwrap().y;
    (sc, model, y)
}

#[test]
fn statics_at_two_radii_balance_the_weights_about_the_slew_bearing() {
    let mut moments = Vec::new();
    for radius in [14.0, 34.0] {
        let (sc, mut model, y) = hanging(radius);
        let c = &sc.crane;
        let g = c.gravity;
        let lay = model.layout();
        let psi0 = c.luffing_angle_for_radius(radius).unwrap();
        // The boom hangs in the stretched luffing rope, a little below ψ₀.
        let psi = y[lay.psi];
        assert!(psi < psi0 && psi0 - psi < 1e-2, "{radius} m: ψ = {}°, ψ₀ = {}°", psi.to_degrees(), psi0.to_degrees());
        let e = *model.observe(0.0, &y);
        assert!((e.tip.xy().norm() - c.working_radius(psi)).abs() < 1e-9, "the tip is where ψ puts it");
        assert!((e.tip.xy() - e.load_position.xy()).norm() < 1e-6, "{radius} m: the load hangs under the tip");
        // Moment about the bearing: Σ r × (m g ẑ) over the parts above it.
        let x4 = Vector3::new(psi.cos(), 0.0, psi.sin());
        let z4 = Vector3::new(-psi.sin(), 0.0, psi.cos());
        let pin = c.boom.foot_pin;
        let stroke = lay.stroke.map_or(0.0, |u| y[u]);
        let sa = c.shock_absorber.rest_position;
        let bearing = Vector3::new(0.0, 0.0, c.pedestal.height);
        let parts = [
            (c.king.mass, c.king.centre_of_mass),
            (c.a_frame.mass, c.a_frame.foot + Vector3::new(0.0, 0.0, 0.5 * c.a_frame.height)),
            (c.boom.mass, pin + x4 * (0.5 * c.boom.length)),
            (c.shock_absorber.sheave_mass, pin + x4 * (sa.x - stroke) + z4 * sa.z),
            (sc.case.load.mass, e.load_position - bearing),
        ];
        let moment: Vector3<f64> = parts.iter().map(|(m, at)| at.cross(&Vector3::new(0.0, 0.0, m * g))).sum();
        let r = model.reactions(0.0, &y);
        assert!((r.slew_moment - moment).norm() < 1e-6 * moment.norm(), "{radius} m: {} vs {moment}", r.slew_moment);
        moments.push(moment.y);
    }
    // 20 m more radius moves the load and half the boom's length by about
    // that much, to within the boom's drop over the angles.
    assert!(moments[1].abs() > moments[0].abs() + 9.81 * 18_000.0 * 19.0, "{moments:?}");
}

#[test]
fn modes_at_two_radii_have_the_sideways_pendulum_of_the_hanging_load() {
    for radius in [14.0, 34.0] {
        let mut sc = example("lc1.toml");
        sc.case.boom = BoomStart::Radius(radius);
        let modal = ModalAnalysis::at_equilibrium(&sc, Some(25.0)).unwrap();
        let mut model = modal.model.clone();
        let e = *model.observe(0.0, &modal.y);
        assert!((e.tip.xy().norm() - radius).abs() < 0.2, "{radius} m: the tip at {} m", e.tip.xy().norm());
        let length = (e.tip - e.load_position).norm();
        let expected = (sc.crane.gravity / length).sqrt() / (2.0 * PI);
        let names = modal.model.state_names();
        let ly = modal.coordinates.iter().position(|&i| names[i] == "load_y_m").unwrap();
        let sideways = modal.modes.iter().max_by(|a, b| a.shape[ly].abs().total_cmp(&b.shape[ly].abs())).unwrap();
        assert!(
            (sideways.frequency_hz - expected).abs() < 1e-5 * expected,
            "{radius} m: {} vs {expected}",
            sideways.frequency_hz
        );
    }
}
