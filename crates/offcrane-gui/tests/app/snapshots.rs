//! Snapshot images of the main views, drawn by a real renderer (wgpu; on
//! Linux Mesa's software Vulkan driver, lavapipe) and compared with the
//! images kept in `tests/snapshots/` within a small tolerance.
//!
//! On a machine without a Vulkan driver (`mesa-vulkan-drivers` and
//! `libvulkan1` on Debian), found when the crate is built (`build.rs`),
//! every test here is ignored with the reason, so a test run reports them
//! as ignored, never as passed; with a driver, a renderer that cannot be
//! created fails the test. `gui.rs` needs no renderer at all.
//!
//! After a wanted change of the look, write the new images with
//! `UPDATE_SNAPSHOTS=1 cargo test -p offcrane-gui --test app snapshots::`, look
//! at them, and commit them. A failing comparison leaves
//! `tests/snapshots/NAME.new.png` and `NAME.diff.png` beside the image.
//!
//! A new view is one more `#[test]` calling [`snapshot`] with its name and
//! a `setup` that brings the window to that view.

use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

use egui_kittest::kittest::Queryable;
use egui_kittest::wgpu::WgpuTestRenderer;
use egui_kittest::{Harness, SnapshotOptions};
use offcrane::RunStatus;
use offcrane_gui::OffcraneApp;

/// The window size of the snapshots, logical points (one pixel each): a
/// desktop monitor's window.
const SIZE: [f32; 2] = [1600.0, 1000.0];

/// The size of the `laptop-*` snapshots: a small laptop's screen, the
/// least the window is made for (docs/gui.md).
const LAPTOP: [f32; 2] = [1024.0, 700.0];

/// Per-pixel colour tolerance (kittest's weighted squared YIQ distance):
/// its default, meant to absorb the anti-aliasing differences between
/// drivers.
const THRESHOLD: f32 = 0.6;

/// Pixels that may exceed [`THRESHOLD`]. Measured on these views:
/// lavapipe against itself differs in no pixel; Mesa's GL llvmpipe
/// (`WGPU_BACKEND=gl`) against the lavapipe images in 2 pixels at
/// threshold 0 and none at 0.6; unticking one checkbox fails 25 pixels,
/// ending the curves one sample (2 ms) earlier 836. So 10: a little room
/// for another driver's rounding, less than the smallest real change.
const MAX_FAILED_PIXELS: usize = 10;

/// The case files are opened by this path, relative to the crate (the
/// tests' working directory), so that the path shown in the window does
/// not depend on where the checkout is.
fn example(name: &str) -> PathBuf {
    Path::new("../../examples").join(name)
}

/// A renderer on the first wgpu adapter found (software rasterizers
/// first); panics, saying what to install, when there is none.
///
/// The backends are Vulkan, Metal and DX12 (`WGPU_BACKEND` overrides):
/// not GL, which Mesa's EGL would offer on a machine without the Vulkan
/// driver and which draws a little differently from the lavapipe the
/// images were made with.
fn renderer() -> WgpuTestRenderer {
    let mut setup = egui_kittest::wgpu::default_wgpu_setup();
    if let egui_wgpu::WgpuSetup::CreateNew(new) = &mut setup {
        new.instance_descriptor.backends =
            egui_wgpu::wgpu::Backends::from_env().unwrap_or(egui_wgpu::wgpu::Backends::PRIMARY);
    }
    let instance = pollster::block_on(setup.new_instance());
    let config = egui_wgpu::WgpuConfiguration { wgpu_setup: setup, ..Default::default() };
    let created = pollster::block_on(egui_wgpu::RenderState::create(
        &config,
        &instance,
        None,
        egui_wgpu::RendererOptions::PREDICTABLE,
    ));
    match created {
        Ok(state) => WgpuTestRenderer::from_render_state(state),
        Err(e) => panic!(
            "snapshots: no wgpu adapter ({e}), although the build found a Vulkan driver; install a working one \
             (on Debian/Ubuntu: apt-get install mesa-vulkan-drivers libvulkan1) and `cargo clean -p offcrane-gui`"
        ),
    }
}

/// Builds the window (a new [`OffcraneApp`] at [`SIZE`], wall times
/// hidden), lets `setup` bring it to the view, and compares its image
/// with `tests/snapshots/{name}.png`.
fn snapshot(name: &str, setup: impl FnOnce(&mut Harness<'static, OffcraneApp>)) {
    snapshot_at(name, SIZE, setup);
}

/// [`snapshot`] with the window `size` points.
fn snapshot_at(name: &str, size: [f32; 2], setup: impl FnOnce(&mut Harness<'static, OffcraneApp>)) {
    let renderer = renderer();
    let mut app = OffcraneApp::new();
    app.runs.hide_wall_time = true;
    app.design.hide_wall_time = true;
    let mut h = Harness::builder()
        .with_size(size)
        .renderer(renderer)
        .build_ui_state(|ui, app: &mut OffcraneApp| app.ui(ui), app);
    h.step();
    setup(&mut h);
    // No hover effects, tooltips or cursor; a few frames for the layout
    // (grid columns take their widths from the frame before).
    h.remove_cursor();
    for _ in 0..4 {
        h.step();
    }
    let options = SnapshotOptions::new()
        .threshold(THRESHOLD)
        .max_failed_pixels(MAX_FAILED_PIXELS)
        .output_path(Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/snapshots"));
    if let Err(e) = h.try_snapshot_options(name, &options) {
        panic!("{e}");
    }
}

/// Opens `name` from the examples, as File > Open would.
fn open(h: &mut Harness<'_, OffcraneApp>, name: &str) {
    h.state_mut().open(&example(name)).unwrap();
    h.step();
}

/// Presses Run and steps the window until the run is over (at most
/// 300 s of wall time), then checks that it completed.
fn run_to_the_end(h: &mut Harness<'_, OffcraneApp>) {
    h.get_by_label("Run").click();
    h.step();
    assert!(h.state().runs.last().is_some(), "Run started a run");
    let start = Instant::now();
    while h.state().runs.last().is_some_and(|r| r.is_running()) {
        assert!(start.elapsed() < Duration::from_secs(300), "timed out waiting for the run");
        h.step();
        std::thread::sleep(Duration::from_millis(20));
    }
    let run = h.state().runs.last().unwrap();
    assert_eq!(run.status, Some(RunStatus::Completed), "{}", run.status_text());
}

#[test]
#[cfg_attr(
    offcrane_no_vulkan,
    ignore = "no Vulkan driver found when offcrane-gui was built: apt-get install mesa-vulkan-drivers libvulkan1, then cargo clean -p offcrane-gui"
)]
fn lc2_opened() {
    snapshot("lc2-opened", |h| open(h, "lc2.toml"));
}

#[test]
#[cfg_attr(
    offcrane_no_vulkan,
    ignore = "no Vulkan driver found when offcrane-gui was built: apt-get install mesa-vulkan-drivers libvulkan1, then cargo clean -p offcrane-gui"
)]
fn lc2_run_crane() {
    snapshot("lc2-run-crane", lc2_run_at_3s);
}

/// LC-2 opened and run to the end, the crane at 3 s, hanging just after
/// lift-off.
fn lc2_run_at_3s(h: &mut Harness<'static, OffcraneApp>) {
    open(h, "lc2.toml");
    run_to_the_end(h);
    h.state_mut().results.plots.cursor_t = Some(3.0);
}

#[test]
#[cfg_attr(
    offcrane_no_vulkan,
    ignore = "no Vulkan driver found when offcrane-gui was built: apt-get install mesa-vulkan-drivers libvulkan1, then cargo clean -p offcrane-gui"
)]
fn lc2_run_plots() {
    snapshot("lc2-run-plots", |h| {
        open(h, "lc2.toml");
        run_to_the_end(h);
        // The crane view folded away, so that the plots come up.
        h.get_by_label("Crane").click();
    });
}

#[test]
#[cfg_attr(
    offcrane_no_vulkan,
    ignore = "no Vulkan driver found when offcrane-gui was built: apt-get install mesa-vulkan-drivers libvulkan1, then cargo clean -p offcrane-gui"
)]
fn lc2_shock_absorber() {
    snapshot("lc2-shock-absorber", |h| {
        open(h, "lc2.toml");
        run_to_the_end(h);
        h.get_by_label("Shock absorber").click();
    });
}

#[test]
#[cfg_attr(
    offcrane_no_vulkan,
    ignore = "no Vulkan driver found when offcrane-gui was built: apt-get install mesa-vulkan-drivers libvulkan1, then cargo clean -p offcrane-gui"
)]
fn lc2_modes() {
    snapshot("lc2-modes", |h| {
        open(h, "lc2.toml");
        h.get_by_label("Modes").click();
        h.step();
        h.get_by_label("Compute modes").click();
        h.step();
        // The first mode shape at the end of its swing, still.
        h.state_mut().modes.playing = false;
    });
}

/// The sea tab of LC-5, its standards' figures computed (below the
/// window's bottom, but they set the scroll bar's length).
#[test]
#[cfg_attr(
    offcrane_no_vulkan,
    ignore = "no Vulkan driver found when offcrane-gui was built: apt-get install mesa-vulkan-drivers libvulkan1, then cargo clean -p offcrane-gui"
)]
fn lc5_sea() {
    snapshot("lc5-sea", lc5_sea_tab);
}

/// LC-5 open on the sea tab, its standards' figures computed.
fn lc5_sea_tab(h: &mut Harness<'_, OffcraneApp>) {
    open(h, "lc5-sea.toml");
    h.get_by_label("Sea state").click();
    h.step();
    standards_computed(h);
}

/// Steps the window until the sea tab's standards' figures are those of
/// the case as it stands (at most 300 s of wall time).
fn standards_computed(h: &mut Harness<'_, OffcraneApp>) {
    let start = Instant::now();
    loop {
        let app = h.state();
        let case = app.editor.as_ref().and_then(|e| e.scenario());
        if app.sea.standards().is_some_and(|d| Some(&d.scenario) == case) && !app.sea.standards_pending() {
            break;
        }
        assert!(start.elapsed() < Duration::from_secs(300), "timed out waiting for the standards' figures");
        h.step();
        std::thread::sleep(Duration::from_millis(5));
    }
    h.step();
}

#[test]
#[cfg_attr(
    offcrane_no_vulkan,
    ignore = "no Vulkan driver found when offcrane-gui was built: apt-get install mesa-vulkan-drivers libvulkan1, then cargo clean -p offcrane-gui"
)]
fn lc5_sea_floating_base() {
    snapshot("lc5-sea-floating-base", |h| {
        lc5_sea_tab(h);
        h.get_by_label(offcrane_gui::sea_view::FLOATING_BASE).click();
        h.step();
        standards_computed(h);
    });
}

/// The standards' figures of LC-5 from the case alone, before any
/// realisation, the preview folded away.
#[test]
#[cfg_attr(
    offcrane_no_vulkan,
    ignore = "no Vulkan driver found when offcrane-gui was built: apt-get install mesa-vulkan-drivers libvulkan1, then cargo clean -p offcrane-gui"
)]
fn lc5_sea_standards() {
    snapshot("lc5-sea-standards", |h| {
        lc5_sea_tab(h);
        h.get_by_label("Preview of the sea state").click();
        for _ in 0..30 {
            h.step();
        }
    });
}

/// Eight realisations of LC-5 shortened to 8 s, the preview folded away:
/// the standards' figures with the simulated dynamic factor, the
/// statistics, and the distribution plots (observed points as points).
#[test]
#[cfg_attr(
    offcrane_no_vulkan,
    ignore = "no Vulkan driver found when offcrane-gui was built: apt-get install mesa-vulkan-drivers libvulkan1, then cargo clean -p offcrane-gui"
)]
fn lc5_sea_realisations() {
    snapshot("lc5-sea-realisations", |h| {
        open(h, "lc5-sea.toml");
        let editor = h.state_mut().editor.as_mut().unwrap();
        editor.apply(offcrane_gui::forms::Edit::Text("run.t_end_s".into(), "8".into()));
        h.state_mut().sea.n_text = "8".into();
        h.get_by_label("Sea state").click();
        h.step();
        standards_computed(h);
        h.get_by_label("Preview of the sea state").click();
        // The header folds over a few frames; the button then stands still.
        for _ in 0..30 {
            h.step();
        }
        h.get_by_label("Run 8 realisations").scroll_to_me();
        for _ in 0..30 {
            h.step();
        }
        h.get_by_label("Run 8 realisations").click();
        h.step();
        assert!(h.state().sea.running(), "the realisations started");
        let start = Instant::now();
        while h.state().sea.running() {
            assert!(start.elapsed() < Duration::from_secs(300), "timed out waiting for the realisations");
            h.step();
            std::thread::sleep(Duration::from_millis(20));
        }
        h.step();
        let result = h.state().sea.result.as_ref().unwrap();
        assert_eq!(result.outcomes.len(), 8);
        // Down to the end of the tab: the distribution plots.
        for _ in 0..30 {
            h.get_by_label("Probabilities over the attempts").scroll_down();
            h.step();
        }
    });
}

/// A finished sweep of LC-2 over its load and the shock absorber, its
/// runs shortened to 5 s by a third axis: the grid, the count, the table
/// and the plot of the peak hook load. The folder is named relative to
/// the crate, so that the image does not depend on where the checkout is.
#[test]
#[cfg_attr(
    offcrane_no_vulkan,
    ignore = "no Vulkan driver found when offcrane-gui was built: apt-get install mesa-vulkan-drivers libvulkan1, then cargo clean -p offcrane-gui"
)]
fn lc2_sweep() {
    use offcrane_gui::sweep_view::{AxisText, RUN_SWEEP};
    snapshot("lc2-sweep", |h| {
        open(h, "lc2.toml");
        h.get_by_label("Sweep").click();
        h.step();
        let folder = Path::new("../../target/gui-sweep-snapshot");
        let _ = std::fs::remove_dir_all(folder);
        let sweep = &mut h.state_mut().sweep;
        sweep.axes = [("load.mass_kg", "12000, 18000"), ("shock_absorber", "true, false"), ("run.t_end_s", "5")]
            .map(|(key, values)| AxisText { key: key.into(), values: values.into(), ..Default::default() })
            .to_vec();
        sweep.folder_text = folder.display().to_string();
        h.step();
        h.step();
        h.get_by_label(RUN_SWEEP).click();
        h.step();
        assert!(h.state().sweep.running(), "the sweep started: {:?}", h.state().sweep.start_error);
        let start = Instant::now();
        while h.state().sweep.running() {
            assert!(start.elapsed() < Duration::from_secs(300), "timed out waiting for the sweep");
            h.step();
            std::thread::sleep(Duration::from_millis(20));
        }
        h.step();
        let table = h.state().sweep.table().expect("the table");
        assert_eq!(table.rows.len(), 4);
    });
}

/// Runs the design tab's study `kind` on the case `name` with the fields
/// `set` (a few attempts, so that the image comes in seconds) into a
/// folder named relative to the crate, and waits for its end.
fn design_study(
    h: &mut Harness<'static, OffcraneApp>,
    name: &str,
    kind: offcrane_gui::design_view::StudyKind,
    set: impl FnOnce(&mut offcrane_gui::design_view::DesignView),
) {
    use offcrane_gui::design_view::RUN_STUDY;
    open(h, name);
    h.get_by_label("Design").click();
    h.step();
    h.get_by_label(kind.title()).click();
    h.step();
    let design = &mut h.state_mut().design;
    set(design);
    let folder = Path::new("../../target/gui-design-snapshot").join(kind.title().replace(' ', "-"));
    let _ = std::fs::remove_dir_all(&folder);
    design.folders[kind.index()] = folder.display().to_string();
    h.step();
    h.step();
    h.get_by_label(RUN_STUDY).click();
    h.step();
    assert!(h.state().design.running(), "the study started: {:?}", h.state().design.start_error);
    let start = Instant::now();
    while h.state().design.running() {
        assert!(start.elapsed() < Duration::from_secs(300), "timed out waiting for the study");
        h.step();
        std::thread::sleep(Duration::from_millis(20));
    }
    h.step();
    let o = h.state().design.outcome(kind).expect("an outcome");
    assert!(o.error.is_none() && o.found.is_some(), "{:?}", o.error);
}

/// The load chart of the shipped example at 22 m over three wave heights,
/// four attempts a lift: the plot (working, locked, the standard's
/// markers, the static SWL) and the table.
#[test]
#[cfg_attr(
    offcrane_no_vulkan,
    ignore = "no Vulkan driver found when offcrane-gui was built: apt-get install mesa-vulkan-drivers libvulkan1, then cargo clean -p offcrane-gui"
)]
fn loadchart_design_chart() {
    use offcrane_gui::design_view::StudyKind;
    snapshot("loadchart-design-chart", |h| {
        design_study(h, "loadchart.toml", StudyKind::LoadChart, |d| {
            d.radii_text = "22".into();
            d.chart_hs_text = "1, 2, 3".into();
            d.realisations_text = "4".into();
        });
    });
}

/// The operability heat map of the shipped example's lift over three
/// wave heights and two periods, four attempts a cell.
#[test]
#[cfg_attr(
    offcrane_no_vulkan,
    ignore = "no Vulkan driver found when offcrane-gui was built: apt-get install mesa-vulkan-drivers libvulkan1, then cargo clean -p offcrane-gui"
)]
fn loadchart_design_operability() {
    use offcrane_gui::design_view::StudyKind;
    snapshot("loadchart-design-operability", |h| {
        design_study(h, "loadchart.toml", StudyKind::Operability, |d| {
            d.operability_hs_text = "1, 2, 3".into();
            d.operability_tp_text = "6, 9".into();
            d.realisations_text = "4".into();
        });
    });
}

/// The sizing of LC-1's precharge: the optimum, the SWL gained and the
/// trade-off of peak and stroke against S₁.
#[test]
#[cfg_attr(
    offcrane_no_vulkan,
    ignore = "no Vulkan driver found when offcrane-gui was built: apt-get install mesa-vulkan-drivers libvulkan1, then cargo clean -p offcrane-gui"
)]
fn lc1_design_sizing() {
    use offcrane_gui::design_view::StudyKind;
    snapshot("lc1-design-sizing", |h| {
        design_study(h, "lc1.toml", StudyKind::Sizing, |d| {
            (d.sizing.lo[0], d.sizing.hi[0]) = ("60".into(), "140".into());
            d.points_text = "9".into();
        });
    });
}

/// LC-2 after its run at 1024×700: the scenario panel at its default
/// width, the results' tabs, the crane view and the first plots.
#[test]
#[cfg_attr(
    offcrane_no_vulkan,
    ignore = "no Vulkan driver found when offcrane-gui was built: apt-get install mesa-vulkan-drivers libvulkan1, then cargo clean -p offcrane-gui"
)]
fn laptop_lc2_run() {
    snapshot_at("laptop-lc2-run", LAPTOP, lc2_run_at_3s);
}

/// The sea tab of LC-5 at 1024×700.
#[test]
#[cfg_attr(
    offcrane_no_vulkan,
    ignore = "no Vulkan driver found when offcrane-gui was built: apt-get install mesa-vulkan-drivers libvulkan1, then cargo clean -p offcrane-gui"
)]
fn laptop_lc5_sea() {
    snapshot_at("laptop-lc5-sea", LAPTOP, lc5_sea_tab);
}

/// The design tab's load chart of the shipped example at 1024×700, before
/// a study: the quick chart's fields, Run and its estimate.
#[test]
#[cfg_attr(
    offcrane_no_vulkan,
    ignore = "no Vulkan driver found when offcrane-gui was built: apt-get install mesa-vulkan-drivers libvulkan1, then cargo clean -p offcrane-gui"
)]
fn laptop_design() {
    snapshot_at("laptop-design", LAPTOP, |h| {
        open(h, "loadchart.toml");
        h.get_by_label("Design").click();
        h.step();
        h.state_mut().design.folders[0] = "../../target/gui-design-snapshot/laptop".into();
        h.step();
    });
}

/// The sweep tab of LC-2 at 1024×700 with two axes typed, the keys menu
/// closed.
#[test]
#[cfg_attr(
    offcrane_no_vulkan,
    ignore = "no Vulkan driver found when offcrane-gui was built: apt-get install mesa-vulkan-drivers libvulkan1, then cargo clean -p offcrane-gui"
)]
fn laptop_sweep() {
    use offcrane_gui::sweep_view::AxisText;
    snapshot_at("laptop-sweep", LAPTOP, |h| {
        open(h, "lc2.toml");
        h.get_by_label("Sweep").click();
        h.step();
        let sweep = &mut h.state_mut().sweep;
        sweep.axes = [("load.mass_kg", "12000, 18000"), ("shock_absorber", "true, false")]
            .map(|(key, values)| AxisText { key: key.into(), values: values.into(), ..Default::default() })
            .to_vec();
        sweep.folder_text = "../../target/gui-sweep-snapshot-laptop".into();
        h.step();
    });
}
