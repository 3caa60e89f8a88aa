//! The sea tab's unit tests.

use super::*;
use offcrane::scenario::sea_keys::SHIPPED_RAO_FILE;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Arc;

#[test]
fn formats_and_the_preview_interval() {
    assert_eq!(format_peak("hook_load_max_N", 212_345.6), "212.35");
    assert_eq!(format_peak("sa_stroke_max_m", 0.123_456), "0.1235");
    assert_eq!(format_peak("slew_bearing_tilting_moment_max_N_m", 1.5e6), "1500.0");
    assert_eq!(format_peak("dynamic_factor", 1.234_56), "1.2346");
    assert_eq!(format_figure(None, 3), "–");
    assert_eq!(preview_interval(30.0), PREVIEW_INTERVAL);
    assert_eq!(preview_interval(10_800.0), 5.4);
}

fn lc5() -> Editor {
    let p = crate::app::examples_dir().join("lc5-sea.toml");
    Editor::new(&offcrane::load_scenario(&p).unwrap().scenario, &p)
}

/// The choices bring the keys they need and drop those the library
/// refuses with them: γ with Pierson–Moskowitz, the CSV conventions
/// with WAMIT (whose ULEN is put in); the period switches between Tp
/// and Tz at the same sea.
#[test]
fn choices_keep_the_case_acceptable() {
    let mut e = lc5();
    for edit in choice_edits(&e, "sea", "spectrum", "pierson-moskowitz") {
        e.apply(edit);
    }
    assert!(e.get("sea.gamma").is_none());
    let s = e.scenario().unwrap_or_else(|| panic!("{:?}", e.problem())).case.sea.clone().unwrap();
    assert_eq!(s.state.spectrum, offcrane::description::SpectrumKind::PiersonMoskowitz);
    assert_eq!(s.state.gamma, 1.0);

    let mut e = lc5();
    for edit in choice_edits(&e, "vessel.raos", "format", "wamit") {
        e.apply(edit);
    }
    assert!(e.get("vessel.raos.phase").is_none() && e.get("vessel.raos.heading").is_none());
    assert_eq!(e.get("vessel.raos.ulen_m"), Some(&Value::Float(1.0)));
    // The CSV table is not a WAMIT file: the library says so.
    assert!(e.scenario().is_none());
    assert!(e.problem().unwrap().contains("supply-vessel-80m.rao.csv"), "{:?}", e.problem());
    for edit in choice_edits(&e, "vessel.raos", "format", "csv") {
        e.apply(edit);
    }
    assert!(e.get("vessel.raos.ulen_m").is_none());
    assert!(e.scenario().is_some(), "{:?}", e.problem());

    // Tz of the same sea gives the same Tp back.
    let mut e = lc5();
    let tp = e.scenario().unwrap().case.sea.as_ref().unwrap().state.tp;
    let gamma = e.scenario().unwrap().case.sea.as_ref().unwrap().state.gamma;
    e.apply(Edit::Set("sea.tz_s".into(), Value::Float(tp * excitation::tz_over_tp(gamma))));
    e.apply(Edit::Remove("sea.tp_s".into()));
    let again = e.scenario().unwrap_or_else(|| panic!("{:?}", e.problem())).case.sea.as_ref().unwrap().state.tp;
    assert!((again - tp).abs() < 1e-9 * tp, "{again} for {tp}");
}

/// The preview of LC-5 over its 30 s is cheap enough for the window's
/// thread (measured here; a few ms in the test profile).
#[test]
fn the_preview_is_cheap() {
    let e = lc5();
    let s = e.scenario().unwrap();
    let started = Instant::now();
    let p = s.case.sea_preview(s.crane.gravity, 30.0, preview_interval(30.0)).unwrap().unwrap();
    let took = started.elapsed();
    eprintln!("preview of {} rows, {} components: {took:?}", p.rows.len(), p.waves.len());
    assert!(took < Duration::from_millis(250), "{took:?}");
}

/// The floating base: `[base.raos]` of the shipped vessel with its RAO
/// origin on the supply vessel's waterline below the pedestal foot,
/// accepted by the library; removed again, the base is fixed.
#[test]
fn a_floating_base_is_added_and_removed() {
    let mut e = lc5();
    assert_eq!(floating_base_origin_z(&e), -22.5);
    for edit in add_base_raos_edits(&e) {
        e.apply(edit);
    }
    let s = e.scenario().unwrap_or_else(|| panic!("{:?}", e.problem())).clone();
    let sea = s.case.sea.as_ref().unwrap();
    let base = sea.base.as_ref().expect("a floating base");
    assert_eq!(base.table, sea.vessel.table, "the shipped vessel's table");
    assert_eq!([base.origin.x, base.origin.y, base.origin.z], [0.0, 0.0, -22.5]);
    assert_eq!(e.get("base.raos.file"), Some(&Value::String(SHIPPED_RAO_FILE.into())));
    for edit in remove_base_raos_edits(&e) {
        e.apply(edit);
    }
    let s = e.scenario().unwrap_or_else(|| panic!("{:?}", e.problem()));
    assert!(s.case.sea.as_ref().unwrap().base.is_none());
    assert!(e.get("base.raos").is_none());
    assert!(remove_base_raos_edits(&e).is_empty());

    // A base that moved by its own series (LC-3) given a sea state and
    // a floating base: its series go, and the library accepts it.
    let p = crate::app::examples_dir().join("lc3.toml");
    let mut e = Editor::new(&offcrane::load_scenario(&p).unwrap().scenario, &p);
    for edit in add_sea_edits(&e) {
        e.apply(edit);
    }
    // LC-3's base heaves, rolls and pitches by its own series; beside
    // [sea] without [base.raos] the library takes them as they are.
    assert!(e.scenario().is_some(), "{:?}", e.problem());
    for edit in add_base_raos_edits(&e) {
        e.apply(edit);
    }
    let s = e.scenario().unwrap_or_else(|| panic!("{:?}", e.problem()));
    assert!(s.case.base.series.iter().all(Vec::is_empty));
    assert!(s.case.sea.as_ref().unwrap().base.is_some());
    // A drifting base stops; one at rest keeps its (zero) velocity key.
    let mut e = lc5();
    assert!(add_base_raos_edits(&e).iter().all(|x| !matches!(x, Edit::Remove(_))));
    e.apply(Edit::Text("base.velocity_m_s[0]".into(), "0.5".into()));
    assert!(add_base_raos_edits(&e).contains(&Edit::Remove("base.velocity_m_s".into())));
    for edit in add_base_raos_edits(&e) {
        e.apply(edit);
    }
    let s = e.scenario().unwrap_or_else(|| panic!("{:?}", e.problem()));
    assert_eq!(s.case.base.velocity.norm(), 0.0);

    // A case file elsewhere names the shipped table by its absolute path.
    let mut e = lc5();
    e.file = std::env::temp_dir().join("case.toml");
    let t = floating_base_raos(&e);
    let file = t["file"].as_str().unwrap();
    assert!(Path::new(file).is_absolute() && Path::new(file).is_file(), "{file}");
}

/// standards::report on LC-5, timed: two modal analyses at the hanging
/// equilibrium, measured at 18–28 ms on the rigid crane and about
/// 40 ms on the flexible one (4/3/7 elements) in the test profile (on
/// a busy 2-core machine); more than a frame of 16 ms, so the window
/// computes it on a worker thread.
#[test]
fn the_standards_report_is_timed() {
    let mut e = lc5();
    let s = e.scenario().unwrap().clone();
    let started = Instant::now();
    let r = standards::report(&s, 2.5).unwrap();
    eprintln!("standards::report of LC-5, rigid: {:?}", started.elapsed());
    assert!(r.hook_stiffness_N_m > 0.0 && r.hook_stiffness_no_shock_absorber_N_m > 0.0);
    for (k, n) in ["pedestal_elements", "a_frame_elements", "boom_elements"].iter().zip(crate::app::FLEXIBLE_ELEMENTS) {
        e.apply(Edit::Set(format!("structure.{k}"), Value::Integer(n)));
    }
    let s = e.scenario().unwrap_or_else(|| panic!("{:?}", e.problem()));
    let started = Instant::now();
    let r = standards::report(s, 2.5).unwrap();
    eprintln!("standards::report of LC-5, flexible 4/3/7: {:?}", started.elapsed());
    assert!(r.hook_stiffness_N_m > 0.0);
}

/// The standards' figures are computed on their thread: the first call
/// returns at once without them, and later ones give the library's
/// report; an edit brings new figures, the last case's shown meanwhile.
#[test]
fn the_standards_are_computed_off_the_window_thread() {
    let mut e = lc5();
    let s = e.scenario().unwrap().clone();
    let mut view = SeaView::default();
    let woken = Arc::new(AtomicUsize::new(0));
    let wake = |w: &Arc<AtomicUsize>| {
        let w = w.clone();
        Waker::from_fn(move || {
            w.fetch_add(1, Ordering::Relaxed);
        })
    };
    let started = Instant::now();
    assert!(view.standards_of(&s, &wake(&woken)).is_none(), "not computed on the calling thread");
    assert!(started.elapsed() < Duration::from_millis(50), "{:?}", started.elapsed());
    assert!(view.standards_pending());
    let until_ready = |view: &mut SeaView, s: &Scenario, w: &Arc<AtomicUsize>| {
        let t = Instant::now();
        loop {
            if let Some(done) = view.standards_of(s, &wake(w)) {
                return done.clone();
            }
            assert!(t.elapsed() < Duration::from_secs(120), "timed out");
            std::thread::sleep(Duration::from_millis(5));
        }
    };
    let done = until_ready(&mut view, &s, &woken);
    assert!(woken.load(Ordering::Relaxed) >= 1, "the window is woken");
    assert_eq!(done.report, Ok(standards::report(&s, 2.5).unwrap()));
    assert_eq!(done.scenario, s);
    assert!(!view.standards_pending());

    e.apply(Edit::Text("sea.hs_m".into(), "1.5".into()));
    let edited = e.scenario().unwrap().clone();
    assert!(view.standards_of(&edited, &wake(&woken)).is_none());
    assert_eq!(view.standards().map(|d| &d.scenario), Some(&s), "the last case's meanwhile");
    let again = until_ready(&mut view, &edited, &woken);
    let report = again.report.unwrap();
    assert_eq!(report, standards::report(&edited, 1.5).unwrap());
    assert_eq!(report.hs_m, 1.5);
}

#[test]
fn the_empirical_distribution_has_a_point_atop_each_step() {
    assert_eq!(empirical_cdf(&[1.0, 2.0, 4.0, 5.0]), [[1.0, 0.25], [2.0, 0.5], [4.0, 0.75], [5.0, 1.0]]);
    assert!(empirical_cdf(&[]).is_empty());
}

#[test]
fn the_shipped_rao_file_is_named_as_the_case_folder_needs() {
    let dir = crate::app::examples_dir();
    assert_eq!(shipped_rao_file(&dir.join("lc2.toml")), SHIPPED_RAO_FILE);
    let elsewhere = shipped_rao_file(&std::env::temp_dir().join("case.toml"));
    assert!(Path::new(&elsewhere).is_absolute() && Path::new(&elsewhere).is_file(), "{elsewhere}");
}
