//! What the GUI tests share: the shipped examples, a window on a scenario,
//! stepping until a condition holds, typing into a form field.
#![allow(dead_code)]

use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

use egui_kittest::kittest::Queryable;
use egui_kittest::Harness;
use offcrane_gui::OffcraneApp;

/// A shipped example's path.
pub fn example(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples").join(name)
}

/// A headless window (no renderer) on `app`.
pub fn harness(app: OffcraneApp) -> Harness<'static, OffcraneApp> {
    Harness::builder().with_size([1800.0, 1600.0]).build_ui_state(|ui, app: &mut OffcraneApp| app.ui(ui), app)
}

/// A window with the shipped example `name` open.
pub fn opened(name: &str) -> Harness<'static, OffcraneApp> {
    let mut app = OffcraneApp::new();
    app.open(&example(name)).unwrap();
    let mut h = harness(app);
    h.step();
    h
}

/// Steps the window until `done` holds (at most 300 s of wall time).
pub fn step_until(h: &mut Harness<'_, OffcraneApp>, what: &str, done: impl Fn(&OffcraneApp) -> bool) {
    let start = Instant::now();
    while !done(h.state()) {
        assert!(start.elapsed() < Duration::from_secs(300), "timed out waiting for {what}");
        h.step();
        std::thread::sleep(Duration::from_millis(5));
    }
    h.step();
}

/// Types `text` into the form field of the dotted key `path` (replacing
/// its text).
pub fn set_field(h: &mut Harness<'_, OffcraneApp>, path: &str, text: &str) {
    let path = path.to_owned();
    h.get_by(move |n| {
        n.role() == egui::accesskit::Role::TextInput && n.label().is_some_and(|l| l.lines().next() == Some(&path))
    })
    .set_text_value_accesskit(text);
    h.step();
    h.step();
}

/// Whether the last run is over.
pub fn run_finished(app: &OffcraneApp) -> bool {
    app.runs.last().is_some_and(|r| !r.is_running())
}

/// Opens `name`, shortens it to `t_end` s, presses Run and waits for the end.
pub fn ran(name: &str, t_end: &str) -> Harness<'static, OffcraneApp> {
    let mut h = opened(name);
    set_field(&mut h, "run.t_end_s", t_end);
    h.get_by_label("Run").click();
    h.step();
    step_until(&mut h, "the run", run_finished);
    h
}

/// Whether some widget's label or text contains `part`.
pub fn shows(h: &Harness<'_, OffcraneApp>, part: &str) -> bool {
    h.query_all_by(|n| n.label().is_some_and(|l| l.contains(part)) || n.value().is_some_and(|v| v.contains(part)))
        .next()
        .is_some()
}

/// `menu` > `item` (e.g. File > Save as…), then `path` typed into the file
/// dialog and its `button` pressed.
pub fn via_file_dialog(h: &mut Harness<'_, OffcraneApp>, menu: &str, item: &str, path: &Path, button: &str) {
    h.get_by_label(menu).click();
    h.step();
    h.step();
    h.get_by_label(item).click();
    h.step();
    h.step();
    h.get_by(|n| n.role() == egui::accesskit::Role::TextInput && n.label().as_deref() == Some("file path"))
        .set_text_value_accesskit(&path.display().to_string());
    h.step();
    h.get_by_label(button).click();
    h.step();
    h.step();
}
