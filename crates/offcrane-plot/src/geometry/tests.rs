use std::path::{Path, PathBuf};

use offcrane::model::{CraneModel, Drawing, Point};
use offcrane::scenario::load_scenario;

use super::*;

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("offcrane-plot-geometry-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    dir
}

/// The drawing of a shipped case at its static equilibrium, and ψ there.
fn drawing(case: &str) -> (Drawing, f64) {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples").join(case);
    let sc = load_scenario(&path).unwrap().scenario;
    let mut model = CraneModel::new(&sc).unwrap();
    let y = model.initial_state().unwrap().y;
    let psi = y[model.layout().psi];
    (model.drawing(0.0, &y), psi)
}

fn close(a: &Point, b: &Point, tol: f64, what: &str) {
    assert!((0..3).all(|i| (a[i] - b[i]).abs() <= tol), "{what}: {a:?} vs {b:?}");
}

/// The colour of the image nearest to `colour` within `r` px of `at`, as
/// the largest channel difference.
fn nearest(img: &image::RgbImage, at: (f64, f64), r: i32, colour: RGBColor) -> u8 {
    let (cx, cy) = (at.0.round() as i32, at.1.round() as i32);
    let mut best = u8::MAX;
    for y in cy - r..=cy + r {
        for x in cx - r..=cx + r {
            if x < 0 || y < 0 || x >= img.width() as i32 || y >= img.height() as i32 {
                continue;
            }
            let p = img.get_pixel(x as u32, y as u32).0;
            let d = [p[0].abs_diff(colour.0), p[1].abs_diff(colour.1), p[2].abs_diff(colour.2)];
            best = best.min(d.into_iter().max().unwrap());
        }
    }
    best
}

#[test]
fn the_reference_crane_lies_in_its_views_at_one_scale() {
    let (d, _) = drawing("lc2.toml");
    let lay = layout(&d).unwrap();
    for p in d.points() {
        assert!(lay.whole.contains(p[0], p[2]), "{p:?} outside the whole view {:?}", lay.whole);
    }
    for p in detail_points(&d) {
        assert!(lay.detail.contains(p[0], p[2]), "{p:?} outside the detail {:?}", lay.detail);
    }
    // The detail is the slewing part enlarged, not the whole crane again.
    assert!(!lay.detail.contains(d.structure.tip[0], d.structure.tip[2]));
    for v in [lay.whole, lay.detail] {
        let (sx, sz) = v.scale();
        assert!((sx / sz - 1.0).abs() < 1e-9, "unequal scales {sx} and {sz} px/m in {v:?}");
    }
    assert!(lay.detail.scale().0 > 2.0 * lay.whole.scale().0, "{lay:?}");
}

#[test]
fn frames_are_where_the_description_puts_them() {
    let (d, psi) = drawing("lc2.toml");
    let f = frames(&d).unwrap();
    let names: Vec<&str> = f.iter().map(|f| f.name.as_str()).collect();
    // LC-2's base is at rest at the origin: {A} is {0}.
    assert_eq!(names, ["{0} = {A}", "{2}", "{4}", "{D}"]);
    let tol = 1e-9;
    // The reference crane: slew bearing 14 m up, foot pin (2, 0, 2.5) in {2}.
    close(&f[1].origin, &[0.0, 0.0, 14.0], tol, "{2}");
    close(&f[1].x, &[1.0, 0.0, 0.0], tol, "x of {2}");
    close(&f[2].origin, &[2.0, 0.0, 16.5], tol, "{4}");
    close(&f[2].x, &[psi.cos(), 0.0, psi.sin()], tol, "x of {4}");
    close(&f[2].z, &[-psi.sin(), 0.0, psi.cos()], tol, "z of {4}");
    close(&f[3].origin, &[22.0, 0.0, -20.0], tol, "{D}");
    // A base that has moved away from {0} is a frame of its own.
    let (d3, _) = drawing("lc3.toml");
    let names: Vec<String> = frames(&d3).unwrap().into_iter().map(|f| f.name).collect();
    assert_eq!(names, ["{0}", "{A}", "{2}", "{4}", "{D}"]);
}

#[test]
fn the_figure_is_written_with_the_crane_where_the_layout_says() {
    let (d, _) = drawing("lc2.toml");
    let dir = scratch("written");
    let (png, svg) = write_geometry(&d, "LC-2: geometry", &dir.join("geometry")).unwrap();
    assert_eq!(png, dir.join(GEOMETRY_OUTPUTS[0]));
    assert_eq!(svg, dir.join(GEOMETRY_OUTPUTS[1]));
    let bytes = std::fs::read(&png).unwrap();
    let img = image::load_from_memory(&bytes).unwrap().to_rgb8();
    assert_eq!((img.width(), img.height()), (WIDTH, HEIGHT));
    let lay = layout(&d).unwrap();
    let s = &d.structure;
    // The boom's middle in the whole view, the shock absorber sheave and the
    // A-frame's foot in the detail, drawn in their colours.
    let boom_mid = mid(&s.boom[0], s.boom.last().unwrap(), 0.5);
    assert!(nearest(&img, lay.whole.pixel(boom_mid.0, boom_mid.1), 1, BOOM) < 10, "no boom at its middle");
    assert!(nearest(&img, lay.detail.pixel(s.sheave[0], s.sheave[2]), 4, SHEAVE) < 10, "no sheave");
    let af = mid(&s.a_frame[0], &s.a_frame[1], 0.3);
    assert!(nearest(&img, lay.detail.pixel(af.0, af.1), 1, A_FRAME) < 10, "no A-frame");
    // Nothing of the crane outside the whole view's frame: the image's
    // margins right of it stay white.
    let (_, x1, y0, y1) = lay.whole.pixels;
    for y in (y0..y1).step_by(7) {
        for x in (x1 + 2)..(x1 + 8) {
            assert_eq!(img.get_pixel(x as u32, y as u32).0, [255, 255, 255], "ink at ({x}, {y})");
        }
    }
    let text = std::fs::read_to_string(&svg).unwrap();
    for label in ["x in {0}, m", "z in {0}, m", "{0} = {A}", "{2}", "{4}", "{D}", "tip sheave", "guide sheave G"] {
        assert!(text.contains(label), "the SVG lacks {label:?}");
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn labels_are_spread_to_rows_that_do_not_overlap() {
    let row = 17.0;
    // Five labels wanting the same spot near the bottom, two far above.
    let ys = spread(&[100.0, 101.0, 590.0, 590.0, 591.0, 592.0, 595.0], row, (20.0, 600.0));
    for w in ys.windows(2) {
        assert!(w[1] - w[0] >= row - 1e-9, "{ys:?}");
    }
    assert!(ys.iter().all(|y| (20.0..=600.0).contains(y)), "{ys:?}");
    assert!((ys[0] - 100.0).abs() < 1e-9, "a label with room stays put: {ys:?}");
    // More labels than rows: still a row apart, from the top down.
    let ys = spread(&[50.0; 10], row, (20.0, 60.0));
    assert!((ys[0] - 20.0).abs() < 1e-9 && ys.windows(2).all(|w| w[1] - w[0] >= row - 1e-9), "{ys:?}");
}

#[test]
fn a_drawing_that_cannot_be_drawn_is_refused_naming_its_part() {
    let dir = scratch("refused");
    let stem = dir.join("geometry");
    let e = write_geometry(&Drawing::default(), "empty", &stem).unwrap_err();
    assert_eq!(e.to_string(), "drawing of the crane: pedestal has 0 points, at least 2 are needed");
    let (good, _) = drawing("lc2.toml");
    let mut d = good.clone();
    d.structure.boom[1][2] = f64::NAN;
    let e = write_geometry(&d, "nan", &stem).unwrap_err();
    assert_eq!(e.to_string(), "drawing of the crane: boom holds a coordinate that is not a finite number");
    let mut d = good.clone();
    d.structure.hoist_path.pop();
    assert!(write_geometry(&d, "short", &stem).unwrap_err().to_string().contains("hoist rope path has 5 points"));
    let mut d = good.clone();
    d.hook = [1e300, 0.0, 0.0];
    assert!(write_geometry(&d, "far", &stem).unwrap_err().to_string().contains("at most 1e6 m"));
    let mut d = good;
    d.deck_axes[0] = [0.0; 3];
    assert!(write_geometry(&d, "axes", &stem).unwrap_err().to_string().contains("deck axes"));
    assert!(!dir.exists(), "a refused drawing writes nothing");
}
