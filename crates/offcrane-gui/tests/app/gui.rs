//! Headless UI tests of the window (egui_kittest, no renderer): the
//! widgets are found through the accessibility tree, clicked and typed
//! into, and the results read from the app state and from the shown text.

use crate::common;

use common::{harness, opened, run_finished, set_field, step_until};
use egui_kittest::kittest::{NodeT, Queryable};
use egui_kittest::Harness;
use offcrane::RunStatus;
use offcrane_gui::runs::summary_rows;
use offcrane_gui::OffcraneApp;

#[test]
fn lc2_run_shows_the_peaks_of_the_library() {
    let mut h = opened("lc2.toml");
    set_field(&mut h, "run.t_end_s", "4");
    let scenario = h.state().editor.as_ref().unwrap().runnable().expect("LC-2 shortened is valid").clone();
    assert_eq!(scenario.case.run.t_end, 4.0);
    assert!(!h.get_by_label("Run").accesskit_node().is_disabled());
    h.get_by_label("Run").click();
    h.step();
    assert!(h.state().runs.last().is_some(), "Run started a run");
    step_until(&mut h, "the LC-2 run", run_finished);

    let expected = offcrane::simulate::run(&scenario, &mut |_| {}).unwrap();
    let run = h.state().runs.last().unwrap();
    assert_eq!(run.status, Some(RunStatus::Completed), "{}", run.status_text());
    assert_eq!(run.scenario, scenario);
    let shown = run.summary.as_ref().unwrap();
    assert_eq!(shown.hoist_tension_max_N, expected.summary.hoist_tension_max_N);
    // Every number of summary.json but the solver's wall time.
    let strip =
        |rows: Vec<(String, String)>| rows.into_iter().filter(|(k, _)| k != "solver_wall_s").collect::<Vec<_>>();
    assert_eq!(strip(summary_rows(shown)), strip(summary_rows(&expected.summary)));
    assert!(run.samples.len() > 100, "the plots got samples");

    // The shown text: the whole summary.json (its numbers, in its
    // expander) and the runs list.
    h.get_by_label_contains("All of summary.json").click();
    h.step();
    h.step();
    let peak = serde_json::to_string(&expected.summary.hoist_tension_max_N).unwrap();
    h.get_by_label("hoist_tension_max_N");
    assert!(h.query_by_label(&peak).is_some(), "summary table shows {peak}");
    let kn = format!("{:.2} kN", expected.summary.hoist_tension_max_N / 1e3);
    assert!(h.query_all_by_label(&kn).next().is_some(), "runs list shows {kn}");
}

#[test]
fn negative_mass_shows_the_library_message_and_disables_run() {
    let mut h = opened("lc2.toml");
    assert!(!h.get_by_label("Run").accesskit_node().is_disabled());
    set_field(&mut h, "load.mass_kg", "-1");
    let error = h.state().editor.as_ref().unwrap().error().cloned().expect("a negative mass is refused");
    assert_eq!(error.field.as_deref(), Some("load.mass_kg"));
    assert!(error.message.contains("-1"), "{}", error.message);
    // The message beside the field, the whole error line above the forms.
    h.get_by_label(&error.message);
    h.get_by_label(&error.display);
    assert!(h.get_by_label("Run").accesskit_node().is_disabled());
    h.get_by_label("Run").click();
    h.step();
    assert!(h.state().runs.list.is_empty(), "a disabled Run starts nothing");

    // Text that is not a number keeps Run disabled too.
    set_field(&mut h, "load.mass_kg", "18 t");
    assert!(h.get_by_label("Run").accesskit_node().is_disabled());
    h.get_by_label("load.mass_kg: not a number: \"18 t\"");

    set_field(&mut h, "load.mass_kg", "18000");
    assert!(h.state().editor.as_ref().unwrap().error().is_none());
    assert!(!h.get_by_label("Run").accesskit_node().is_disabled());
}

#[test]
fn flexible_run_cancelled_part_way_stops() {
    let mut h = opened("lc2-flexible.toml");
    // Long enough that the run cannot end between the frame that sees it
    // running and the one that takes the click on Cancel (the 12 s case
    // did, once, on a fast moment of the machine).
    set_field(&mut h, "run.t_end_s", "300");
    h.get_by_label("Run").click();
    step_until(&mut h, "the first progress", |app| app.runs.last().is_some_and(|r| r.t > 0.0 || !r.is_running()));
    assert!(h.state().runs.last().unwrap().is_running(), "the flexible run was over before it could be cancelled");
    h.get_by_label("Cancel").click();
    step_until(&mut h, "the cancel", run_finished);
    let run = h.state().runs.last().unwrap();
    match run.status {
        Some(RunStatus::Cancelled { t_s }) => assert!(t_s > 0.0 && t_s < 300.0, "cancelled at {t_s}"),
        other => panic!("not cancelled: {other:?}"),
    }
    let shown = format!("{}: {}", run.name, run.status_text());
    assert!(shown.contains("cancelled at t = "));
    h.get_by_label(&shown);
    // Run is offered again.
    assert!(!h.get_by_label("Run").accesskit_node().is_disabled());
}

#[test]
fn save_as_then_reopen_gives_the_same_scenario() {
    let mut h = opened("lc2.toml");
    set_field(&mut h, "load.mass_kg", "20000");
    set_field(&mut h, "vessel.heave[0].amplitude_m", "1.25");
    let edited = h.state().editor.as_ref().unwrap().runnable().unwrap().clone();
    assert_eq!(edited.case.load.mass, 20000.0);

    let dir = std::env::temp_dir().join(format!("offcrane-gui-test-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("edited.toml");
    common::via_file_dialog(&mut h, "File", "Save as…", &path, "Save file");
    assert!(path.is_file(), "saved: {:?}", h.state().message);
    assert_eq!(h.state().editor.as_ref().unwrap().file, path);

    let reread = offcrane::load_scenario(&path).unwrap().scenario;
    assert_eq!(reread, edited);
    offcrane::scenario::check_run(&reread.case.run).unwrap();
    let mut again = OffcraneApp::new();
    again.open(&path).unwrap();
    assert_eq!(again.editor.as_ref().unwrap().scenario(), Some(&edited));
    std::fs::remove_dir_all(&dir).unwrap();
}

/// File > Open crane file… puts a crane file's crane into the case being
/// edited: the scenario is the case's with that crane, and a crane file
/// that breaks a rule is refused with the library's message, the case
/// unchanged.
#[test]
fn a_crane_file_opens_into_the_case() {
    let mut h = opened("lc2.toml");
    let before = h.state().editor.as_ref().unwrap().scenario().unwrap().clone();
    let dir = std::env::temp_dir().join(format!("offcrane-gui-crane-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let text = std::fs::read_to_string(common::example("reference-crane.toml")).unwrap();
    let heavier = text.replacen("mass_kg = 22000.0", "mass_kg = 25000.0", 1);
    assert_ne!(heavier, text, "the reference crane has a member of 22 t");
    let path = dir.join("heavier-crane.toml");
    std::fs::write(&path, &heavier).unwrap();
    common::via_file_dialog(&mut h, "File", "Open crane file…", &path, "Open file");
    let after = h.state().editor.as_ref().unwrap().scenario().expect("valid").clone();
    let crane = offcrane::scenario::load_crane(&path).unwrap();
    assert_eq!(after.crane, crane);
    assert_ne!(after.crane, before.crane);
    assert_eq!(after.case, before.case);

    let broken = dir.join("broken-crane.toml");
    std::fs::write(&broken, text.replacen("mass_kg = 22000.0", "mass_kg = -1.0", 1)).unwrap();
    let e = h.state_mut().open_crane(&broken).unwrap_err();
    assert!(e.contains("broken-crane.toml") && e.contains("mass_kg"), "{e}");
    assert_eq!(h.state().editor.as_ref().unwrap().scenario(), Some(&after));
    std::fs::remove_dir_all(&dir).unwrap();
}

/// Switching the load's start to "in_air" in the forms: the library asks
/// for `load.below_tip_m`, which the forms add, and refuses `slack_m`,
/// which they remove; the scenario is then the library's.
#[test]
fn keys_a_choice_needs_are_added_and_those_it_refuses_removed() {
    let mut h = opened("lc2.toml");
    set_field(&mut h, "load.start", "in_air");
    let error = h.state().editor.as_ref().unwrap().error().cloned().expect("in_air takes no slack_m");
    assert_eq!(error.field.as_deref(), Some("load.slack_m"), "{}", error.display);
    h.get_by_label("Remove load.slack_m").click();
    h.step();
    h.step();
    let error = h.state().editor.as_ref().unwrap().error().cloned().expect("in_air needs below_tip_m");
    assert_eq!(error.field.as_deref(), Some("load.below_tip_m"), "{}", error.display);
    h.get_by_label("Add load.below_tip_m").click();
    h.step();
    h.step();
    set_field(&mut h, "load.below_tip_m", "10");
    let editor = h.state().editor.as_ref().unwrap();
    let scenario = editor.scenario().unwrap_or_else(|| panic!("{:?}", editor.error()));
    assert!(matches!(
        scenario.case.load.start,
        offcrane::description::LoadStart::InAir { below_tip, .. } if below_tip == 10.0
    ));
}

#[test]
fn quick_toggles_edit_the_scenario() {
    let mut h = opened("lc2.toml");
    let scenario = |h: &Harness<'_, OffcraneApp>| h.state().editor.as_ref().unwrap().runnable().cloned().unwrap();
    assert!(scenario(&h).case.shock_absorber);
    h.get_by_label("Shock absorber working").click();
    h.step();
    assert!(!scenario(&h).case.shock_absorber);
    h.get_by_label("flexible 4/3/7").click();
    h.step();
    let s = scenario(&h).case.structure;
    assert_eq!((s.pedestal, s.a_frame, s.boom), (4, 3, 7));
    h.get_by_label("rigid").click();
    h.step();
    assert_eq!(scenario(&h).case.structure.boom, 0);
    let editor = h.state_mut().editor.as_mut().unwrap();
    for e in offcrane_gui::app::integrator_edits(editor, "rk4") {
        editor.apply(e);
    }
    h.step();
    assert!(matches!(scenario(&h).case.run.integrator, offcrane::description::IntegratorChoice::Rk4 { .. }));
}

#[test]
fn a_failed_run_shows_the_library_error_in_the_window() {
    let mut h = opened("lc2.toml");
    {
        let editor = h.state_mut().editor.as_mut().unwrap();
        for e in offcrane_gui::app::integrator_edits(editor, "rk4") {
            editor.apply(e);
        }
    }
    h.step();
    // A step far too long for the rope stiffness: the integration blows up.
    h.state_mut()
        .editor
        .as_mut()
        .unwrap()
        .apply(offcrane_gui::forms::Edit::Set("run.step_s".into(), toml::Value::Float(0.5)));
    h.state_mut()
        .editor
        .as_mut()
        .unwrap()
        .apply(offcrane_gui::forms::Edit::Set("run.output_interval_s".into(), toml::Value::Float(0.5)));
    h.step();
    assert!(
        h.state().editor.as_ref().unwrap().runnable().is_some(),
        "{:?}",
        h.state().editor.as_ref().unwrap().problem()
    );
    h.get_by_label("Run").click();
    step_until(&mut h, "the failing run", run_finished);
    let run = h.state().runs.last().unwrap();
    let Some(RunStatus::Failed { .. }) = run.status else { panic!("not failed: {}", run.status_text()) };
    let error = run.error.clone().unwrap();
    let expected = offcrane::simulate::run(&run.scenario, &mut |_| {}).unwrap_err().to_string();
    assert_eq!(error, expected, "the CLI's message");
    let shown = format!("{}: {}", run.name, run.status_text());
    assert!(shown.contains(&error));
    h.get_by_label(&shown);
}

#[test]
fn examples_menu_lists_the_load_cases() {
    let names: Vec<String> =
        offcrane_gui::app::examples().iter().map(|p| p.file_name().unwrap().to_string_lossy().into_owned()).collect();
    for n in ["lc1.toml", "lc2.toml", "lc2-flexible.toml", "lc4.toml"] {
        assert!(names.contains(&n.to_owned()), "{names:?}");
    }
    assert!(!names.contains(&"reference-crane.toml".to_owned()), "a crane file is not a load case");
    let mut h = harness(OffcraneApp::new());
    h.step();
    assert!(h.get_by_label("Run").accesskit_node().is_disabled(), "nothing to run yet");
    h.get_by_label("File").click();
    h.run();
    h.get_by_label("Examples").hover();
    h.run();
    // Each example by its case's name and description, not its file name.
    let label = offcrane_gui::examples::example_label(&offcrane_gui::app::examples_dir().join("lc1.toml"));
    assert!(label.starts_with("LC-1: "), "{label}");
    h.get_by_label(&label).click();
    h.run();
    let editor = h.state().editor.as_ref().expect("lc1 opened from the menu");
    assert_eq!(editor.scenario().unwrap().case.name, "LC-1");
}

/// At 1024×700 (a small laptop) every tab and the button that runs it
/// are reachable inside the window, and a long message does not widen the
/// scenario panel (issue 22, item 3).
#[test]
fn a_laptop_window_reaches_every_tab_and_its_run_button() {
    let mut app = OffcraneApp::new();
    app.open(&common::example("lc5-sea.toml")).unwrap();
    let (w, hgt) = (1024.0, 700.0);
    let mut h = egui_kittest::Harness::builder()
        .with_size([w, hgt])
        .build_ui_state(|ui, app: &mut OffcraneApp| app.ui(ui), app);
    h.step();
    let inside = |r: egui::Rect| r.left() >= 0.0 && r.top() >= 0.0 && r.right() <= w && r.bottom() <= hgt;
    let tabs = [
        ("Runs, crane and plots", None),
        ("Shock absorber", None),
        ("Modes", Some("Compute modes")),
        ("Sea state", Some("Run 20 realisations")),
        ("Sweep", Some(offcrane_gui::sweep_view::RUN_SWEEP)),
        ("Design", Some(offcrane_gui::design_view::RUN_STUDY)),
    ];
    for (tab, run) in tabs {
        let r = h.get_by_label(tab).rect();
        assert!(inside(r), "the {tab} tab is inside the window: {r:?}");
        h.get_by_label(tab).click();
        h.step();
        h.step();
        if let Some(button) = run {
            // Scrolled to (the scroll animates over a few frames).
            for _ in 0..20 {
                if inside(h.get_by_label(button).rect()) {
                    break;
                }
                h.get_by_label(button).scroll_to_me();
                h.step();
                h.step();
            }
            let r = h.get_by_label(button).rect();
            assert!(inside(r), "{button} on the {tab} tab is reachable inside the window: {r:?}");
        }
    }
    // A long message beside a field does not widen the scenario panel.
    let panel = |h: &egui_kittest::Harness<'_, OffcraneApp>| h.get_by_label("Scenario").rect().right();
    let before = panel(&h);
    set_field(&mut h, "load.mass_kg", "-1");
    h.step();
    let after = panel(&h);
    assert!(after <= before + 1.0, "the panel stays {before} px wide, not {after}");
}

/// Files handled safely (issue 22, item 5): an edit marks the case as
/// edited in the title and the file line; opening another case from the
/// menus asks before discarding the edits (Cancel keeps them, Discard
/// opens the other); Save on a shipped example asks for a name of one's
/// own in the work folder and leaves the example as shipped.
#[test]
fn edits_are_marked_discarding_them_asks_and_an_example_is_a_template() {
    use offcrane_gui::app::{Pending, DISCARD};
    use offcrane_gui::filedialog::Purpose;
    let mut h = opened("lc2.toml");
    assert_eq!(h.state().window_title(), "offcrane — lc2.toml");
    set_field(&mut h, "run.t_end_s", "5");
    assert_eq!(h.state().window_title(), "offcrane — lc2.toml (edited)");
    h.step();
    h.step();
    assert!(common::shows(&h, "(edited)"), "the file line says so");

    let lc1 = common::example("lc1.toml");
    h.state_mut().open_asking(&lc1);
    h.step();
    h.step();
    assert_eq!(h.state().pending, Some(Pending::Open(lc1.clone())), "it asks first");
    assert!(common::shows(&h, "Discard them and open"), "the question is asked");
    h.get_by_label("Cancel").click();
    h.step();
    h.step();
    assert_eq!(h.state().pending, None);
    assert_eq!(h.state().editor.as_ref().unwrap().scenario().unwrap().case.run.t_end, 5.0, "the edits kept");
    h.state_mut().open_asking(&lc1);
    h.step();
    h.step();
    h.get_by_label(DISCARD).click();
    h.step();
    h.step();
    assert_eq!(h.state().editor.as_ref().unwrap().scenario().unwrap().case.name, "LC-1", "discarded and opened");

    // A shipped example opened from its own folder is a template.
    let mut app = OffcraneApp::new();
    let shipped = offcrane_gui::app::examples_dir().join("lc2.toml");
    let before = std::fs::read(&shipped).unwrap();
    app.open(&shipped).unwrap();
    app.save();
    assert_eq!(app.dialog_purpose(), Some(Purpose::SaveCase), "Save asks for a new name");
    assert_eq!(std::fs::read(&shipped).unwrap(), before, "the example is left as shipped");
}
