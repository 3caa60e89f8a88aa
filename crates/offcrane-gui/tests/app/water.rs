//! The load in water and the heave compensator (headless, no renderer):
//! the crane view's water, splash zone and submerged body against the
//! library's time series, the results' compensation and water sections
//! against the summary, and the sea tab's water kinematics at the load.

use std::path::{Path, PathBuf};

use crate::common;

use common::{harness, opened, ran, set_field, shows, step_until};
use egui_kittest::kittest::Queryable;
use egui_kittest::Harness;
use offcrane::model::CraneModel;
use offcrane::RunStatus;
use offcrane_gui::compensation_view::{compensation_text, water_text, COMPENSATION_HEADER, WATER_HEADER};
use offcrane_gui::plots::{COMPENSATION_PLOTS, WATER_PLOTS};
use offcrane_gui::sea_view::{preview_interval, WaterPreview, WATER_HEADER as SEA_WATER_HEADER};
use offcrane_gui::water::{significant_height, Water};
use offcrane_gui::OffcraneApp;

/// The splash-zone benchmark's case: a box lowered through the splash zone.
fn splash_case() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../offcrane/benches/cases/splash-lowering.toml")
}

/// The splash case open, shortened to `t_end` s, run to its end.
fn splash_ran(t_end: &str) -> Harness<'static, OffcraneApp> {
    let mut app = OffcraneApp::new();
    app.open(&splash_case()).unwrap();
    let mut h = harness(app);
    h.step();
    set_field(&mut h, "run.t_end_s", t_end);
    h.get_by_label("Run").click();
    h.step();
    step_until(&mut h, "the run", common::run_finished);
    h
}

/// Moves the crane view's time line to `t`.
fn scrub(h: &mut Harness<'_, OffcraneApp>, t: f64) {
    h.get_by(|n| n.role() == egui::accesskit::Role::Slider && n.label().as_deref() == Some("time line"))
        .set_value_accesskit(t);
    h.step();
    h.step();
}

/// The window's water is the run's: the same components about the same
/// still level as the library's model of the case builds.
#[test]
fn the_water_drawn_is_the_runs() {
    let scenario = offcrane::load_scenario(&splash_case()).unwrap().scenario;
    let water = Water::of(&scenario).expect("the splash case has [load.hydro]");
    let model = CraneModel::new(&scenario).unwrap();
    let (_, kinematics) = model.inputs().water.as_ref().expect("the model's water");
    assert_eq!(&water.kinematics, kinematics);
    assert!(!water.kinematics.is_still());
    let g = scenario.crane.gravity;
    let preview = scenario.case.sea_preview(g, 1.0, 0.5).unwrap().unwrap();
    assert!((water.hs - preview.realised_hs).abs() < 1e-12, "{} vs {}", water.hs, preview.realised_hs);
    assert!((significant_height(preview.waves.iter().map(|w| w.amplitude)) - water.hs).abs() < 1e-12);
    let (lo, hi) = water.splash_zone().unwrap();
    assert_eq!((lo, hi), (water.level() - 0.5 * water.hs, water.level() + 0.5 * water.hs));
    // Hs/2 lies well inside the bound of the sum of the amplitudes.
    assert!(0.5 * water.hs < 0.2 * water.kinematics.amplitude_bound());
    let lc2 = offcrane::load_scenario(&common::example("lc2.toml")).unwrap().scenario;
    assert!(Water::of(&lc2).is_none());
}

/// The crane view of the splash case draws the wave surface along the
/// load's section, the splash zone (still level ± Hs/2) and the load's
/// box with its part below the surface shaded: its height is the library's
/// immersion at that time, clear of the water, in the splash zone and
/// submerged; the water's events are on the time line.
#[test]
fn the_crane_view_draws_the_water_and_the_submerged_part() {
    let mut h = splash_ran("12");
    let run = h.state().runs.last().unwrap();
    assert_eq!(run.status, Some(RunStatus::Completed));
    let water = Water::of(&run.scenario).unwrap();
    let summary = run.summary.clone().unwrap();
    let entry = summary.water_entry_t_s.expect("the box enters the water");
    let submerged = summary.submerged_t_s.expect("and is submerged within 12 s");
    assert!(entry < submerged, "{entry} {submerged}");
    let mut seen = [false; 3];
    for target in [1.0, 0.5 * (entry + submerged), 11.9] {
        scrub(&mut h, target);
        let (t, drawn) = h.state().results.crane.drawn.clone().expect("the crane is drawn");
        let w = drawn.water.expect("the water is drawn");
        let run = h.state().runs.last().unwrap();
        let sample = run.samples.iter().find(|s| s.t == t).copied().unwrap_or_else(|| panic!("a sample at {t}"));
        assert_eq!(drawn.hook, sample.load);
        assert!(
            (w.immersion - sample.immersion).abs() < 1e-9,
            "t = {t}: drawn {} vs {}",
            w.immersion,
            sample.immersion
        );
        let shaded = offcrane_gui::water::height_of(&w.submerged);
        assert!((shaded - w.immersion).abs() < 1e-9, "t = {t}: shaded {shaded} of {}", w.immersion);
        assert!((offcrane_gui::water::height_of(&w.body) - 2.5).abs() < 1e-12, "the box is 2.5 m high");
        // The vessels' still waterline (the RAO origin's height), as the case gives no water_level_m.
        assert_eq!(w.level, -22.5);
        assert_eq!(w.level, water.level());
        assert_eq!(w.splash_zone, water.splash_zone());
        // The wave surface across the view, through the wave's crests and
        // troughs, at the drawing's time.
        assert!(w.surface.len() > 100);
        let (lo, hi) =
            w.surface.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), p| (a.min(p[1]), b.max(p[1])));
        assert!(hi - lo > 0.1, "a wave surface, not a flat line: {lo} … {hi}");
        for p in w.surface.iter().step_by(40) {
            assert_eq!(p[1], water.kinematics.surface(t, p[0], sample.load[1]).0);
        }
        let i = if w.immersion <= 0.0 {
            assert!(shows(&h, "load body clear of the water"));
            0
        } else if w.immersion >= 2.5 {
            assert!(shows(&h, "load body submerged"));
            2
        } else {
            assert!(shows(&h, &format!("load body in the splash zone: immersion {:.2} of 2.50 m", w.immersion)));
            1
        };
        seen[i] = true;
    }
    assert_eq!(seen, [true; 3], "clear, in the splash zone and submerged");
    assert!(shows(&h, "splash zone (band): still level ± Hs/2"));
    h.get_by_label(&format!("water entry {entry:.3} s")).click_accesskit();
    h.step();
    assert_eq!(h.state().results.plots.cursor_t, Some(entry), "the water entry's link goes to its time");
    h.get_by_label(&format!("submerged {submerged:.3} s"));
    // The load-in-water section with the summary's times and its plots.
    h.get_by_label(WATER_HEADER);
    let run = h.state().runs.last().unwrap();
    let line = water_text(run).unwrap();
    assert!(line.contains(&format!("water entry at {entry:.3} s, submerged at {submerged:.3} s")), "{line}");
    h.get_by_label(&line);
    for spec in WATER_PLOTS {
        h.get_by_label(spec.title);
    }
    assert!(!shows(&h, COMPENSATION_HEADER), "no compensator in the splash case");
    assert!(!shows(&h, "heave compensator ("), "nor its state in the crane view");
}

/// LC-2's load has no body in water: nothing of the water is drawn.
#[test]
fn a_case_without_water_draws_none() {
    let h = ran("lc2.toml", "0.5");
    let (_, drawn) = h.state().results.crane.drawn.clone().unwrap();
    assert_eq!(drawn.water, None);
    assert!(!shows(&h, "splash zone"));
    assert!(!shows(&h, WATER_HEADER) && !shows(&h, COMPENSATION_HEADER));
    assert!(!shows(&h, "heave compensator ("), "no compensator's state in the crane view");
}

/// The results of LC-7 show the deck-following compensator's state: the
/// heights and payout plots and the summary's efficiency and the lift's
/// trigger, also on the time line.
#[test]
fn the_results_show_the_compensation_of_lc7() {
    let h = ran("lc7-deck-following.toml", "12");
    let run = h.state().runs.last().unwrap();
    assert_eq!(run.status, Some(RunStatus::Completed));
    h.get_by_label(COMPENSATION_HEADER);
    for spec in COMPENSATION_PLOTS {
        h.get_by_label(spec.title);
    }
    let summary = run.summary.as_ref().unwrap();
    let trigger = summary.lift_trigger_t_s.expect("LC-7 lifts within 12 s");
    let line = compensation_text(run).unwrap();
    assert!(line.contains("deck following compensation"), "{line}");
    assert!(line.contains(&format!("lift triggered at {trigger:.3} s")), "{line}");
    // The library gives no efficiency for a deck-following compensator
    // (it is judged by its lift), and the line claims none.
    assert_eq!(summary.compensation_efficiency, None);
    assert!(!line.contains("efficiency"), "{line}");
    h.get_by_label(&line);
    h.get_by_label(&format!("lift triggered {trigger:.3} s"));
    // The payout is drawn: the run's payout moves.
    let moves = run.samples.iter().any(|s| s.compensation_payout.abs() > 1e-3);
    assert!(moves, "the compensator pays out");
    assert!(!shows(&h, WATER_HEADER), "LC-7's load has no body in water");
    // The crane view gives the compensator's state at its time: the
    // run's payout, hoist travel and tip height there.
    let mut h = h;
    for target in [1.0, 6.0] {
        scrub(&mut h, target);
        let (t, _) = h.state().results.crane.drawn.clone().expect("the crane is drawn");
        let run = h.state().runs.last().unwrap();
        let s = run.samples.iter().find(|s| s.t == t).copied().unwrap_or_else(|| panic!("a sample at {t}"));
        let line = offcrane_gui::crane_view::compensation_state(run, t).unwrap();
        assert!(
            line.contains(&format!(
                "payout {:.3} m at the hook (+ lowers), hoist travel {:.3} m (+ up), boom tip z = {:.3} m",
                s.compensation_payout, s.hoist_travel, s.tip_z
            )),
            "{line}"
        );
        h.get_by_label(&line);
    }
}

/// The sea tab previews the water at the splash case's load: its rows are
/// the library's water at the still level under the hook's start, and the
/// section is not there for LC-5, whose load has no body in water.
#[test]
fn the_sea_tab_previews_the_water_at_the_load() {
    let mut app = OffcraneApp::new();
    app.open(&splash_case()).unwrap();
    let mut h = harness(app);
    h.step();
    h.get_by_label("Sea state").click();
    h.step();
    h.step();
    h.get_by_label(SEA_WATER_HEADER);
    let scenario = h.state().editor.as_ref().unwrap().runnable().unwrap().clone();
    let p = h.state().sea.water_preview().cloned().expect("a water preview");
    let t_end = scenario.case.run.t_end;
    assert_eq!(p, WaterPreview::of(&scenario, t_end, preview_interval(t_end)).unwrap().unwrap());
    assert_eq!(p.rows.len(), 401, "20 s every 0.05 s");
    let hook = offcrane::simulate::Simulation::new(&scenario).unwrap().drawing().hook;
    // The library's own water of the case: the run's model's.
    let model = CraneModel::new(&scenario).unwrap();
    let (_, kinematics) = model.inputs().water.as_ref().expect("the model's water");
    let level = scenario.case.load.hydro.as_ref().unwrap().water_level;
    assert_eq!(p.point, [hook[0], hook[1], level]);
    assert!(p.point[0] > 1.0, "the hook's x at t = 0, not the origin: {:?}", p.point);
    for r in p.rows.iter().step_by(37) {
        let at = kinematics.at(r.t, &nalgebra_point(p.point));
        assert_eq!(r.elevation, at.surface - level);
        assert_eq!(r.velocity, at.velocity.z);
        assert_eq!(r.acceleration, at.acceleration.z);
    }
    assert!(p.max_abs(|r| r.velocity) > 0.1 && p.max_abs(|r| r.acceleration) > 0.05, "the water moves");
    assert!(shows(&h, &format!("At (x, y) = ({:.2}, {:.2}) m", p.point[0], p.point[1])));

    let mut h = opened("lc5-sea.toml");
    h.get_by_label("Sea state").click();
    h.step();
    h.step();
    assert!(!shows(&h, SEA_WATER_HEADER));
    assert!(h.state().sea.water_preview().is_none());
}

/// A point of {0} as the library's water takes it.
fn nalgebra_point(p: [f64; 3]) -> nalgebra::Vector3<f64> {
    nalgebra::Vector3::new(p[0], p[1], p[2])
}
