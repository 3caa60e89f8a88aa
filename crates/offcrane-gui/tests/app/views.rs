//! The crane view, the shock absorber characteristic and the modes view
//! (headless, no renderer): what they draw and show against the library.

use crate::common;

use common::{opened, ran, shows};
use egui_kittest::kittest::{NodeT, Queryable};
use offcrane::modes::ModalAnalysis;
use offcrane::RunStatus;

/// Scrubbing the time line moves the crane and the plots' cursor to that
/// time; the hook is drawn where the library's time series has the load
/// then, and a slack hoist rope is drawn slack.
#[test]
fn scrubbing_draws_the_hook_where_the_time_series_has_it() {
    let mut h = ran("lc2.toml", "4");
    let scenario = h.state().runs.last().unwrap().scenario.clone();
    assert_eq!(h.state().runs.last().unwrap().status, Some(RunStatus::Completed));
    let expected = offcrane::simulate::run(&scenario, &mut |_| {}).unwrap().samples;
    for target in [2.5, 0.0, 3.13] {
        h.get_by(|n| n.role() == egui::accesskit::Role::Slider && n.label().as_deref() == Some("time line"))
            .set_value_accesskit(target);
        h.step();
        h.step();
        assert_eq!(h.state().results.plots.cursor_t, Some(target), "the plots' cursor follows the time line");
        let (t, drawn) = h.state().results.crane.drawn.clone().expect("the crane is drawn");
        let hook = drawn.hook;
        // The nearest drawing: drawings every 0.02 s.
        assert!((t - target).abs() <= 0.01 + 1e-9, "drawn at {t} for {target}");
        let sample = expected.iter().find(|s| s.t == t).unwrap_or_else(|| panic!("a sample at {t}"));
        assert_eq!(hook, sample.load, "hook at t = {t}");
        let shown = h.state().runs.last().unwrap().samples.iter().find(|s| s.t == t).copied();
        assert_eq!(shown.map(|s| s.load), Some(sample.load), "the plots have the same sample");
        let text = format!("hook at ({:.2}, {:.2}, {:.2}) m", hook[0], hook[1], hook[2]);
        assert!(shows(&h, &text), "{text} is shown");
        if target == 0.0 {
            // LC-2 starts with 1 m of slack in the hoist rope.
            assert!(shows(&h, "slack by 1.000 m"));
            // Drawn sagging from the tip sheave: longer than the chord by the slack.
            let tip = h.state().runs.last().unwrap().frames[0].structure.tip;
            let from_tip = drawn.hoist.iter().position(|p| *p == tip).expect("the rope runs over the tip sheave");
            let span = &drawn.hoist[from_tip..];
            let d = |a: &[f64; 3], b: &[f64; 3]| (0..3).map(|i| (a[i] - b[i]).powi(2)).sum::<f64>().sqrt();
            let length: f64 = span.windows(2).map(|w| d(&w[0], &w[1])).sum();
            let chord = d(&tip, &hook);
            assert!(((length - chord) - 1.0).abs() < 0.05, "drawn {length} m over a {chord} m chord");
        }
    }
    // The events of the summary are on the time line.
    let summary = h.state().runs.last().unwrap().summary.clone().unwrap();
    let lift_off = summary.lift_off_t_s.expect("LC-2 lifts off within 4 s");
    h.get_by_label(&format!("lift-off {lift_off:.3} s")).click_accesskit();
    h.step();
    assert_eq!(h.state().results.plots.cursor_t, Some(lift_off), "an event's link goes to its time");
}

/// Play advances the time and stops at the end of the run.
#[test]
fn play_runs_to_the_end_and_stops() {
    let mut h = ran("lc2.toml", "0.5");
    h.state_mut().results.crane.speed = 5.0;
    h.get_by_label("Play").click_accesskit();
    h.step();
    assert!(h.state().results.crane.playing);
    let start = std::time::Instant::now();
    while h.state().results.crane.playing {
        assert!(start.elapsed().as_secs() < 30, "play did not end");
        h.step();
        std::thread::sleep(std::time::Duration::from_millis(10));
    }
    let t_end = h.state().runs.last().unwrap().frames.last().unwrap().t;
    assert_eq!(h.state().results.plots.cursor_t, Some(t_end));
}

/// The characteristic view shows the edited crane's parameters and the
/// run's working range: its largest stroke is the samples', at most the
/// summary's (refined between samples) peak.
#[test]
fn characteristic_view_marks_the_working_range() {
    let mut h = ran("lc2.toml", "4");
    h.get_by_label("Shock absorber").click();
    h.step();
    let run = h.state().runs.last().unwrap();
    let sa = &run.scenario.crane.shock_absorber;
    let peak = run.summary.as_ref().unwrap().sa_stroke_max_m.unwrap();
    let max = run.samples.iter().map(|s| s.sa_stroke).fold(f64::NEG_INFINITY, f64::max);
    assert!(max <= peak + 1e-12 && max >= 0.99 * peak, "sample max {max}, summary {peak}");
    let text = format!("S₁ = {:.1} kN", sa.characteristic.s1() / 1e3);
    assert!(shows(&h, &text), "{text}");
    let range = format!("… {max:.4} m of stroke");
    assert!(shows(&h, &range), "{range}");
}

/// The modes view lists the library's modes of the edited scenario and
/// draws the chosen mode's shape.
#[test]
fn modes_view_lists_the_library_modes() {
    let mut h = opened("lc2.toml");
    h.get_by_label("Modes").click();
    h.step();
    h.get_by_label("Compute modes").click();
    h.step();
    h.step();
    let scenario = h.state().editor.as_ref().unwrap().scenario().unwrap().clone();
    let expected = ModalAnalysis::at_equilibrium(&scenario, None).unwrap();
    let table = h.state().modes.table();
    assert_eq!(table.len(), expected.modes.len());
    for (row, m) in table.iter().zip(&expected.modes) {
        assert_eq!(*row, (m.frequency_hz, m.damping_ratio));
    }
    assert!(shows(&h, &format!("{:.4}", expected.modes[0].frequency_hz)));
    // The shape at both ends of its swing differs from the equilibrium.
    let rest = h.state_mut().modes.drawing(0, 0.0).unwrap();
    let plus = h.state_mut().modes.drawing(0, 1.0).unwrap();
    assert_eq!(rest.hook.len(), 3);
    assert_ne!(plus.structure, rest.structure);
}

/// The mouse wheel over a plot scrolls the page and leaves the plot's
/// view as it was (issue 22: it used to pan the plot off its curves);
/// Ctrl + wheel zooms it, and "reset view" gives its whole curves back.
#[test]
fn the_wheel_over_a_plot_scrolls_the_page_and_leaves_the_plot() {
    use egui::{Event, Modifiers, MouseWheelSource, MouseWheelUnit, TouchPhase};
    let mut h = ran("lc2.toml", "2");
    h.step();
    let id = offcrane_gui::plots::plot_id("Hook load");
    let bounds = |h: &egui_kittest::Harness<'_, offcrane_gui::OffcraneApp>| {
        *egui_plot::PlotMemory::load(&h.ctx, id).expect("the hook load plot is drawn").bounds()
    };
    let title = |h: &egui_kittest::Harness<'_, offcrane_gui::OffcraneApp>| {
        h.query_all_by_label("Hook load")
            .find(|n| n.accesskit_node().role() == egui::accesskit::Role::Label)
            .expect("the plot's title")
            .rect()
    };
    let before = bounds(&h);
    let top = title(&h);
    let wheel = |h: &mut egui_kittest::Harness<'_, offcrane_gui::OffcraneApp>, modifiers: Modifiers| {
        // Into the plot, below its title line.
        let at = title(h).left_bottom() + egui::vec2(200.0, 80.0);
        h.event(Event::PointerMoved(at));
        h.step();
        h.event(Event::MouseWheel {
            unit: MouseWheelUnit::Point,
            delta: egui::vec2(0.0, -60.0),
            phase: TouchPhase::Move,
            source: MouseWheelSource::Wheel,
            modifiers,
        });
        for _ in 0..10 {
            h.step();
        }
    };
    wheel(&mut h, Modifiers::NONE);
    assert_eq!(bounds(&h), before, "the wheel left the plot's view");
    assert!(title(&h).top() < top.top(), "the wheel scrolled the page: {:?} then {:?}", top, title(&h));
    wheel(&mut h, Modifiers::CTRL);
    assert_ne!(bounds(&h), before, "Ctrl + wheel zooms");
    let reset = h
        .query_all_by_label("reset view")
        .map(|n| n.rect())
        .min_by(|a, b| (a.top() - title(&h).top()).abs().total_cmp(&(b.top() - title(&h).top()).abs()))
        .expect("the hook load plot's reset view");
    h.event(Event::PointerMoved(reset.center()));
    h.event(Event::PointerButton {
        pos: reset.center(),
        button: egui::PointerButton::Primary,
        pressed: true,
        modifiers: Modifiers::NONE,
    });
    h.event(Event::PointerButton {
        pos: reset.center(),
        button: egui::PointerButton::Primary,
        pressed: false,
        modifiers: Modifiers::NONE,
    });
    for _ in 0..3 {
        h.step();
    }
    let after = bounds(&h);
    assert!(
        (after.min()[0] - before.min()[0]).abs() < 1e-6 && (after.max()[0] - before.max()[0]).abs() < 1e-6,
        "reset view gives the whole run back: {after:?}, was {before:?}"
    );
}

/// A run has one colour in every plot and a swatch of it in the runs
/// list; a plot's several columns differ by line style; the runs' labels
/// name what differs between them.
#[test]
fn a_run_has_one_colour_in_every_plot() {
    use offcrane_gui::plots::{column_style, curves, PLOTS};
    use offcrane_gui::runs::run_colour;
    let ids = [1, 2, 3];
    for id in ids {
        let colours: std::collections::BTreeSet<[u8; 4]> = PLOTS
            .iter()
            .flat_map(|spec| curves(spec, &ids))
            .filter(|c| c.run == id)
            .map(|c| c.colour.to_array())
            .collect();
        assert_eq!(colours.len(), 1, "run {id} in one colour: {colours:?}");
    }
    assert_ne!(run_colour(1), run_colour(2));
    let tension = &PLOTS[0];
    let styles: Vec<_> = curves(tension, &[1]).iter().map(|c| c.style).collect();
    assert_eq!(styles, vec![column_style(0), column_style(1)], "hoist and luffing tension by style");
    assert_ne!(column_style(0), column_style(1));

    let mut h = ran("lc2.toml", "0.5");
    h.get_by_label("Shock absorber working").click();
    h.step();
    h.get_by_label("Run").click();
    common::step_until(&mut h, "the second run", |app| app.runs.list.len() == 2 && common::run_finished(app));
    h.step();
    let labels = h.state().runs.labels();
    assert_eq!(labels, vec!["#1 SA working".to_owned(), "#2 SA locked".to_owned()]);
    assert!(shows(&h, "#2 SA locked"), "the key of the plots names what differs");
}

/// The results table shows the peaks first, in engineering units: its
/// numbers are the summary's (to 4 significant figures, in the key
/// table's unit), with their times; two runs are compared in %; the full
/// summary stays one click away.
#[test]
fn the_results_table_is_the_summarys_in_engineering_units() {
    use offcrane_gui::runs::{peaks_table, PEAK_ROWS};
    let mut h = ran("lc2.toml", "4");
    let run = h.state().runs.last().unwrap();
    let s = run.summary.clone().unwrap();
    let table = peaks_table(&[run]);
    assert_eq!(table.len(), PEAK_ROWS.len());
    let cell = |key: &str| &table.iter().find(|r| r.key == key).unwrap().cells[0];
    assert_eq!(cell("hook_load_max_N").si, Some(s.hook_load_max_N));
    assert_eq!(cell("hoist_tension_max_N").si, Some(s.hoist_tension_max_N));
    assert_eq!(cell("dynamic_factor").si, Some(s.dynamic_factor));
    let kn = s.hook_load_max_N / 1e3;
    let expected = format!("{kn:.*} kN", (3 - kn.log10().floor() as i32).max(0) as usize);
    assert_eq!(cell("hook_load_max_N").value, expected, "4 significant figures in kN");
    assert_eq!(cell("hoist_tension_max_N").at, Some(format!("{:.3} s", s.hoist_tension_max_t_s)));
    assert!(shows(&h, &expected), "{expected} shown");
    assert!(shows(&h, "All of summary.json"), "the full summary in an expander");

    h.get_by_label("Shock absorber working").click();
    h.step();
    h.get_by_label("Run").click();
    common::step_until(&mut h, "the second run", |app| app.runs.list.len() == 2 && common::run_finished(app));
    h.step();
    let runs: Vec<_> = h.state().runs.list.iter().collect();
    let table = peaks_table(&[runs[0], runs[1]]);
    let hook = &table[0].cells;
    let (a, b) = (hook[0].si.unwrap(), hook[1].si.unwrap());
    assert!((hook[1].vs_first.unwrap() - (b - a) / a * 100.0).abs() < 1e-9, "the difference in %");
    assert!(b > a, "the locked shock absorber's hook load is higher: {a} then {b}");
}

/// A plot never magnifies numerical noise: LC-2's boom foot pin moments
/// (the pin carries none, so they are rounding noise) are drawn on an axis
/// of at least the floor the key table's decimals give (10 kN·m), and the
/// floors are a hundred steps of the shown decimal.
#[test]
fn a_plot_of_noise_keeps_a_span_of_its_quantitys_scale() {
    use offcrane_gui::plots::{plot_id, span_floor, PLOTS};
    let floor = |title: &str| span_floor(PLOTS.iter().find(|p| p.title == title).unwrap());
    assert_eq!(floor("Boom foot pin moments"), 1e4, "10 kN·m");
    assert_eq!(floor("Hook load"), 1e3, "1 kN");
    assert!((floor("Sheave stroke") - 0.01).abs() < 1e-15, "1 cm");
    let mut h = ran("lc2.toml", "2");
    let pins = h
        .state()
        .runs
        .last()
        .unwrap()
        .samples
        .iter()
        .flat_map(|s| s.foot_pin[3..].to_vec())
        .fold(0.0, |m: f64, v| m.max(v.abs()));
    assert!(pins < 1.0, "LC-2's pin moments are noise: {pins} N·m");
    // Scrolled into view, so that it is drawn.
    h.query_all_by_label("Boom foot pin moments")
        .find(|n| n.accesskit_node().role() == egui::accesskit::Role::Label)
        .expect("the plot's title")
        .scroll_to_me();
    for _ in 0..3 {
        h.step();
    }
    let b = *egui_plot::PlotMemory::load(&h.ctx, plot_id("Boom foot pin moments")).expect("drawn").bounds();
    assert!(b.height() >= 10.0, "the y span {} kN·m is at least the floor of 10 kN·m", b.height());
}

/// The shock absorber tab needs no selection made elsewhere: with none it
/// marks the latest run whose shock absorber worked, and says so.
#[test]
fn the_shock_absorber_tab_marks_the_latest_run_without_a_selection() {
    let mut h = ran("lc2.toml", "3");
    h.state_mut().runs.selected = None;
    h.get_by_label("Shock absorber").click();
    h.step();
    h.step();
    assert!(shows(&h, "The latest run with the shock absorber working"));
    assert!(shows(&h, "working range"), "its working range is marked");
}
