//! Responsiveness of the window (issue 9): one frame of the main view
//! with four finished runs overlaid in the 12 plots, one of them the 12 s
//! flexible LC-2 run; egui's layout of the frame plus the tessellation of
//! its shapes (what eframe does each frame before the GPU), in
//! egui_kittest's harness without a renderer (which also builds the
//! AccessKit tree each frame; the window does that only for a screen
//! reader); one frame of the sea tab of LC-5; and of the design tab's
//! load chart and sizing forms (fields checked each frame). Run with
//! `cargo bench -p offcrane-gui --bench frame`; figures in BENCHMARKS.md.

use std::hint::black_box;
use std::path::Path;

use criterion::{criterion_group, criterion_main, Criterion};
use egui::{Pos2, Rect, Vec2};
use egui_kittest::kittest::{NodeT, Queryable};
use egui_kittest::Harness;
use offcrane::{Scenario, Simulation, Thinned};
use offcrane_gui::runner::{frame_interval, plot_interval, Done, Frames};
use offcrane_gui::OffcraneApp;

/// The window size of `offcrane-gui` (main.rs), points.
const WINDOW: Vec2 = Vec2::new(1400.0, 900.0);

fn example(name: &str) -> Scenario {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples").join(name);
    offcrane::load_scenario(&path).expect(name).scenario
}

/// The app with LC-1, LC-2 with and without the shock absorber, and LC-2
/// on the flexible crane (n₁ = 4, n₃ = 3, n₄ = 7, 12 s; examples/lc2-flexible.toml)
/// finished, each with the samples a worker keeps for the plots.
fn app_with_four_runs() -> OffcraneApp {
    let mut app = OffcraneApp::new();
    app.open(&Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples/lc2.toml")).unwrap();
    let mut lc2_no_sa = example("lc2.toml");
    lc2_no_sa.case.shock_absorber = false;
    let flexible = example("lc2-flexible.toml");
    assert_eq!(flexible.case.run.t_end, 12.0);
    assert_eq!(
        (flexible.case.structure.pedestal, flexible.case.structure.a_frame, flexible.case.structure.boom),
        (4, 3, 7)
    );
    for sc in [example("lc1.toml"), example("lc2.toml"), lc2_no_sa, flexible] {
        let started = std::time::Instant::now();
        let mut sink =
            (Thinned::new(plot_interval(&sc), Vec::new()), Thinned::new(frame_interval(&sc), Frames::default()));
        let out = Simulation::new(&sc).unwrap().run_to_end(&mut sink, &mut |_| {}).unwrap();
        let done = Done {
            summary: Some(out.summary),
            status: out.status,
            error: None,
            samples: sink.0.inner,
            frames: sink.1.inner.0,
        };
        app.runs.push_finished(sc, done, started.elapsed().as_secs_f64());
    }
    app
}

/// The window in a headless harness (no renderer) at the size of
/// `offcrane-gui`'s window.
fn harness(app: OffcraneApp) -> Harness<'static, OffcraneApp> {
    Harness::builder().with_size(WINDOW).build_ui_state(|ui, app: &mut OffcraneApp| app.ui(ui), app)
}

/// One frame: egui's layout (and the harness's AccessKit tree), then the
/// tessellation of its shapes; returns the number of triangle indices.
fn frame(h: &mut Harness<'_, OffcraneApp>) -> usize {
    h.step();
    let out = h.output();
    let prims = h.ctx.tessellate(out.shapes.clone(), out.pixels_per_point);
    prims
        .iter()
        .map(|p| match &p.primitive {
            egui::epaint::Primitive::Mesh(m) => m.indices.len(),
            egui::epaint::Primitive::Callback(_) => 0,
        })
        .sum()
}

/// The title label of the first plot (not its checkbox in the plot list).
fn first_plot_title(h: &Harness<'_, OffcraneApp>) -> Rect {
    let title = offcrane_gui::plots::PLOTS[0].title;
    h.query_all_by_label(title)
        .find(|n| n.accesskit_node().role() == egui::accesskit::Role::Label)
        .expect("the first plot's title")
        .rect()
}

fn bench(c: &mut Criterion) {
    let app = app_with_four_runs();
    let samples: Vec<usize> = app.runs.list.iter().map(|r| r.samples.len()).collect();
    eprintln!("samples per run: {samples:?}");
    let mut h = harness(app);
    for _ in 0..5 {
        frame(&mut h);
    }
    let mut g = c.benchmark_group("frame");
    // As opened: the runs list and the summary table in view, the plots
    // below them (laid out, clipped).
    g.bench_function("four-runs/as-opened", |b| b.iter(|| black_box(frame(&mut h))));
    // Scrolled down to the plots.
    h.query_all_by_label(offcrane_gui::plots::PLOTS[0].title)
        .find(|n| n.accesskit_node().role() == egui::accesskit::Role::Label)
        .expect("the first plot's title")
        .scroll_to_me();
    for _ in 0..5 {
        frame(&mut h);
    }
    let title = first_plot_title(&h);
    assert!(title.top() >= 0.0 && title.bottom() < WINDOW.y, "the first plot is in view: {title:?}");
    eprintln!("first plot's title at {title:?}; {} triangle indices", frame(&mut h));
    g.bench_function("four-runs/plots-in-view", |b| b.iter(|| black_box(frame(&mut h))));
    // The pointer over the first plot, moving: the cursor line and the
    // read-outs of every curve at its time.
    let mut x = 0.0f32;
    let mut hovered = false;
    g.bench_function("four-runs/hover", |b| {
        b.iter(|| {
            hovered = true;
            x = (x + 7.0) % 600.0;
            h.hover_at(Pos2::new(title.left() + 100.0 + x, title.bottom() + 90.0));
            black_box(frame(&mut h))
        })
    });
    // (Unless a filter left the hover out.)
    assert!(!hovered || h.state().results.plots.cursor_t.is_some(), "the pointer was over the plot");
    // The sea tab of LC-5: its forms, the preview's plots (the run's 30 s
    // every 0.05 s, 200 components) and the standards' figures, once the
    // worker has computed them.
    let mut app = OffcraneApp::new();
    app.open(&Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples/lc5-sea.toml")).unwrap();
    let mut h = harness(app);
    h.step();
    h.get_by_label("Sea state").click();
    let start = std::time::Instant::now();
    while h.state().sea.standards().is_none() || h.state().sea.standards_pending() {
        assert!(start.elapsed().as_secs() < 300, "the standards' figures did not arrive");
        frame(&mut h);
        std::thread::sleep(std::time::Duration::from_millis(5));
    }
    for _ in 0..5 {
        frame(&mut h);
    }
    assert!(h.state().sea.preview().is_some(), "the preview is shown");
    g.bench_function("sea-tab/lc5", |b| b.iter(|| black_box(frame(&mut h))));
    // The design tab of examples/loadchart.toml before a run: its fields
    // checked by the library each frame; sizing checks every bound of two
    // parameters by Scenario::validate.
    let mut app = OffcraneApp::new();
    app.open(&Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples/loadchart.toml")).unwrap();
    let mut h = harness(app);
    h.step();
    h.get_by_label("Design").click();
    for _ in 0..5 {
        frame(&mut h);
    }
    g.bench_function("design-tab/load-chart", |b| b.iter(|| black_box(frame(&mut h))));
    h.get_by_label(offcrane_gui::design_view::StudyKind::Sizing.title()).click();
    {
        let sizing = &mut h.state_mut().design.sizing;
        sizing.searched[1] = true;
        sizing.lo[1] = "0.4".into();
    }
    for _ in 0..5 {
        frame(&mut h);
    }
    let app = h.state();
    assert_eq!(app.design.run_problem(app.editor.as_ref()), None, "the sizing study can run");
    g.bench_function("design-tab/sizing", |b| b.iter(|| black_box(frame(&mut h))));
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
