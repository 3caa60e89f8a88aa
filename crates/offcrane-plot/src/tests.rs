use super::*;

/// A fresh, unique scratch directory under the system temp dir.
fn scratch(name: &str) -> PathBuf {
    use std::sync::atomic::{AtomicUsize, Ordering};
    static N: AtomicUsize = AtomicUsize::new(0);
    let dir = std::env::temp_dir().join(format!(
        "offcrane-plot-test-{}-{}-{}",
        std::process::id(),
        N.fetch_add(1, Ordering::Relaxed),
        name
    ));
    let _ = std::fs::remove_dir_all(&dir);
    dir
}

fn wave(n: usize, amp: f64, phase: f64) -> Series {
    let x: Vec<f64> = (0..n).map(|i| i as f64 * 0.01).collect();
    let y = x.iter().map(|t| amp * (t + phase).sin()).collect();
    Series::new(format!("amp {amp}"), x, y)
}

fn three_panel_figure(points: usize) -> Figure {
    let mut fig = Figure::new("Lift-off, sea state 4");
    let mut p1 = Panel::new("Hoist rope", "t [s]", "hoist rope tension [kN]");
    p1.series.push(wave(points, 120.0, 0.0));
    p1.series.push(wave(points, 80.0, 1.0));
    let mut p2 = Panel::new("Payload heave", "t [s]", "payload heave [m]");
    p2.series.push(wave(points, 1.5, 0.3));
    p2.series.push(wave(points, 0.7, 2.0));
    let mut p3 = Panel::new("Boom tip", "t [s]", "boom tip velocity [m/s]");
    p3.series.push(wave(points, 0.02, 0.5));
    p3.series.push(wave(points, 0.01, 0.1));
    fig.push_panel(p1).push_panel(p2).push_panel(p3);
    fig
}

/// Width and height from the IHDR chunk, after checking the PNG signature.
fn png_size(bytes: &[u8]) -> (u32, u32) {
    assert!(bytes.len() > 33, "PNG too short");
    assert_eq!(&bytes[..8], b"\x89PNG\r\n\x1a\n", "not a PNG signature");
    assert_eq!(&bytes[12..16], b"IHDR", "first chunk is not IHDR");
    let w = u32::from_be_bytes(bytes[16..20].try_into().unwrap());
    let h = u32::from_be_bytes(bytes[20..24].try_into().unwrap());
    (w, h)
}

#[test]
fn three_panel_figure_writes_png_and_svg() {
    let dir = scratch("three");
    let fig = three_panel_figure(6000);
    assert_eq!(fig.height, 40 + 3 * 300);
    let stem = dir.join("nested").join("lift_off");
    let t0 = std::time::Instant::now();
    let (png, svg) = write_figure(&fig, &stem).expect("write_figure");
    eprintln!("3 panels x 2 series x 6000 points: {:?}", t0.elapsed());

    assert_eq!(png, dir.join("nested/lift_off.png"));
    assert_eq!(svg, dir.join("nested/lift_off.svg"));
    let png_bytes = std::fs::read(&png).unwrap();
    assert_eq!(png_size(&png_bytes), (fig.width, fig.height));
    assert!(png_bytes.len() > 10_000);

    let svg_text = std::fs::read_to_string(&svg).unwrap();
    assert!(svg_text.starts_with("<svg"), "not an SVG document");
    assert!(svg_text.contains(&format!("width=\"{}\"", fig.width)));
    assert!(svg_text.contains(&format!("height=\"{}\"", fig.height)));
    for text in [
        "Lift-off, sea state 4",
        "Hoist rope",
        "t [s]",
        "hoist rope tension [kN]",
        "payload heave [m]",
        "boom tip velocity [m/s]",
        "amp 120",
    ] {
        assert!(svg_text.contains(text), "SVG lacks {text:?}");
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn grid_layout_and_constant_series_render() {
    let dir = scratch("grid");
    let mut fig = three_panel_figure(200);
    fig.columns = 2;
    fig.width = 1200;
    fig.height = Figure::default_height(fig.rows());
    assert_eq!(fig.rows(), 2);
    // A constant series (zero y range) and a single point (zero x and y range).
    fig.panels[2].series =
        vec![Series::new("", vec![0.0, 1.0, 2.0], vec![5.0; 3]), Series::new("", vec![1.0], vec![0.0])];
    let (png, svg) = write_figure(&fig, &dir.join("grid")).unwrap();
    assert_eq!(png_size(&std::fs::read(png).unwrap()), (1200, 640));
    let svg_text = std::fs::read_to_string(svg).unwrap();
    assert!(svg_text.contains("series 2"), "unlabelled series get a legend name");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn empty_inputs_give_no_data() {
    let dir = scratch("empty");
    let fig = Figure::new("nothing");
    assert!(matches!(write_figure(&fig, &dir.join("a")), Err(PlotError::NoPanels)));

    let mut fig = three_panel_figure(10);
    fig.panels[1].series.clear();
    match write_figure(&fig, &dir.join("b")) {
        Err(PlotError::NoData { panel }) => assert_eq!(panel, "'Payload heave'"),
        other => panic!("expected NoData, got {other:?}"),
    }

    let mut fig = three_panel_figure(10);
    fig.panels[0].title.clear();
    fig.panels[0].series = vec![Series::new("empty", vec![], vec![])];
    match write_figure(&fig, &dir.join("c")) {
        Err(PlotError::NoData { panel }) => assert_eq!(panel, "#1"),
        other => panic!("expected NoData, got {other:?}"),
    }
    assert!(!dir.exists(), "nothing is written for invalid figures");
}

#[test]
fn non_finite_inputs_give_non_finite() {
    let dir = scratch("nan");
    for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        let mut fig = three_panel_figure(10);
        fig.panels[2].series[1].y[3] = bad;
        match write_figure(&fig, &dir.join("y")) {
            Err(PlotError::NonFinite { panel, series }) => {
                assert_eq!(panel, "'Boom tip'");
                assert_eq!(series, "'amp 0.01'");
            }
            other => panic!("expected NonFinite, got {other:?}"),
        }
    }
    let mut fig = three_panel_figure(10);
    fig.panels[0].series[0].label.clear();
    fig.panels[0].series[0].x[0] = f64::NAN;
    let err = write_figure(&fig, &dir.join("x")).unwrap_err();
    assert!(matches!(&err, PlotError::NonFinite { series, .. } if series == "#1"));
    assert!(err.to_string().contains("non-finite"));
    assert!(!dir.exists());
}

#[test]
fn mismatched_lengths_and_bad_sizes_are_errors() {
    let dir = scratch("mismatch");
    let mut fig = three_panel_figure(10);
    fig.panels[1].series[0].y.pop();
    assert!(matches!(write_figure(&fig, &dir.join("m")), Err(PlotError::LengthMismatch { x_len: 10, y_len: 9, .. })));
    let mut fig = three_panel_figure(10);
    fig.height = 0;
    assert!(matches!(write_figure(&fig, &dir.join("s")), Err(PlotError::InvalidSize { .. })));
    let mut fig = three_panel_figure(10);
    fig.height = 300; // three stacked panels of 87 px
    assert!(matches!(write_figure(&fig, &dir.join("s")), Err(PlotError::InvalidSize { .. })));
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn io_errors_name_the_path() {
    let dir = scratch("io");
    std::fs::create_dir_all(&dir).unwrap();
    let blocker = dir.join("file");
    std::fs::write(&blocker, b"not a directory").unwrap();
    let fig = three_panel_figure(10);
    match write_figure(&fig, &blocker.join("fig")) {
        Err(PlotError::Io { path, message }) => {
            assert_eq!(path, blocker);
            assert!(!message.is_empty());
        }
        other => panic!("expected Io, got {other:?}"),
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn push_panel_keeps_default_height_only() {
    let mut fig = Figure::new("f");
    assert_eq!((fig.columns, fig.width, fig.height), (1, 1000, 340));
    fig.push_panel(Panel::default());
    assert_eq!(fig.height, 340);
    fig.push_panel(Panel::default());
    assert_eq!(fig.height, 640);
    fig.columns = 2;
    fig.height = Figure::default_height(fig.rows());
    fig.push_panel(Panel::default());
    assert_eq!(fig.height, 640);
    fig.height = 500;
    fig.push_panel(Panel::default());
    assert_eq!(fig.height, 500, "hand-set height is kept");
}

#[test]
fn axis_planning() {
    let a = plan_axis(0.0, 60.0, 0.0, 8).unwrap();
    assert_eq!((a.lo, a.hi), (0.0, 60.0));
    assert_eq!(a.ticks, vec![0.0, 10.0, 20.0, 30.0, 40.0, 50.0, 60.0]);
    assert_eq!(a.format, TickFormat::Fixed(0));

    let a = plan_axis(-0.013, 0.021, 0.05, 5).unwrap();
    assert!(a.lo < -0.013 && a.hi > 0.021);
    let labels: Vec<String> = a.ticks.iter().map(|t| a.format.format(*t)).collect();
    assert_eq!(labels, ["-0.01", "0", "0.01", "0.02"]);

    // Constant data gets a non-empty range around it.
    let a = plan_axis(5.0, 5.0, 0.05, 5).unwrap();
    assert!(a.lo < 5.0 && a.hi > 5.0 && !a.ticks.is_empty());
    let a = plan_axis(0.0, 0.0, 0.05, 5).unwrap();
    assert_eq!((a.lo, a.hi), (-1.0, 1.0));

    // Large values switch to scientific notation.
    let a = plan_axis(0.0, 3.0e7, 0.0, 4).unwrap();
    assert_eq!(a.format.format(2.0e7), "2e7");

    assert_eq!(TickFormat::Fixed(2).format(-0.0001), "0.00");
    assert!(plan_axis(-f64::MAX, f64::MAX, 0.05, 5).is_err());
}

#[test]
fn awkward_sizes_and_labels_never_panic() {
    let dir = scratch("awkward");
    let long = "a very long label that cannot possibly fit anywhere [kN·m/s²] ✓ 🚢";
    let mut checked = 0;
    for (w, h) in [(160, 160), (161, 163), (200, 400), (300, 200), (1000, 160), (240, 2000)] {
        for columns in [1, 2, 3] {
            let mut fig = three_panel_figure(50);
            fig.columns = columns;
            fig.width = w;
            fig.height = h;
            fig.title = long.into();
            fig.panels[0].x_label = long.into();
            fig.panels[0].y_label = long.into();
            fig.panels[0].title = long.into();
            fig.panels[1].series[0].label = long.into();
            fig.panels[2].series[0].y = vec![-1.234_567e9; 50];
            match write_figure(&fig, &dir.join(format!("f{w}x{h}c{columns}"))) {
                Ok(_) | Err(PlotError::InvalidSize { .. }) => checked += 1,
                Err(e) => panic!("{w}x{h}, {columns} columns: {e}"),
            }
        }
    }
    assert_eq!(checked, 18);
    let mut fig = three_panel_figure(5);
    fig.width = 100_000;
    assert!(matches!(write_figure(&fig, &dir.join("huge")), Err(PlotError::InvalidSize { .. })));
    let _ = std::fs::remove_dir_all(&dir);
}

#[cfg(unix)]
#[test]
fn symlinks_at_the_image_names_are_replaced_not_followed() {
    let dir = scratch("links");
    let outside = scratch("links-outside");
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::create_dir_all(&outside).unwrap();
    for ext in ["png", "svg"] {
        std::fs::write(outside.join(format!("target.{ext}")), b"precious").unwrap();
        std::os::unix::fs::symlink(outside.join(format!("target.{ext}")), dir.join(format!("fig.{ext}"))).unwrap();
    }
    let (png, svg) = write_figure(&three_panel_figure(50), &dir.join("fig")).unwrap();
    for (path, ext) in [(&png, "png"), (&svg, "svg")] {
        assert_eq!(std::fs::read(outside.join(format!("target.{ext}"))).unwrap(), b"precious");
        let m = std::fs::symlink_metadata(path).unwrap();
        assert!(m.is_file() && !m.file_type().is_symlink(), "{}", path.display());
    }
    assert_eq!(png_size(&std::fs::read(&png).unwrap()), (three_panel_figure(50).width, three_panel_figure(50).height));
    // Only the two images: no temporary file is left.
    assert_eq!(std::fs::read_dir(&dir).unwrap().count(), 2);
    let _ = std::fs::remove_dir_all(&dir);
    let _ = std::fs::remove_dir_all(&outside);
}

/// The pixels of `png` tinted by the palette's first colour, blue (also
/// where anti-aliasing mixes it with the white; the axes, grid and text are
/// grey), as a grid.
fn blue_pixels(png: &Path) -> (Vec<bool>, usize, usize) {
    assert_eq!(PALETTE[0], RGBColor(0, 114, 178));
    let img = image::load_from_memory(&std::fs::read(png).unwrap()).unwrap().to_rgb8();
    let (w, h) = (img.width() as usize, img.height() as usize);
    let hit = img.pixels().map(|p| i32::from(p[2]) - i32::from(p[0]) > 60).collect();
    (hit, w, h)
}

/// The sizes (pixels) of the 8-connected groups of set pixels.
fn blob_sizes(hit: &[bool], w: usize, h: usize) -> Vec<usize> {
    let mut seen = vec![false; hit.len()];
    let mut sizes = Vec::new();
    for start in 0..hit.len() {
        if !hit[start] || seen[start] {
            continue;
        }
        sizes.push(0);
        seen[start] = true;
        let mut stack = vec![start];
        while let Some(i) = stack.pop() {
            *sizes.last_mut().unwrap() += 1;
            let (x, y) = ((i % w) as i64, (i / w) as i64);
            for (dx, dy) in [(-1, -1), (0, -1), (1, -1), (-1, 0), (1, 0), (-1, 1), (0, 1), (1, 1)] {
                let (nx, ny) = (x + dx, y + dy);
                if nx < 0 || ny < 0 || nx >= w as i64 || ny >= h as i64 {
                    continue;
                }
                let j = ny as usize * w + nx as usize;
                if hit[j] && !seen[j] {
                    seen[j] = true;
                    stack.push(j);
                }
            }
        }
    }
    sizes
}

/// The number of 8-connected groups of set pixels and the number of
/// pixels in all.
fn blobs(hit: &[bool], w: usize, h: usize) -> (usize, usize) {
    let sizes = blob_sizes(hit, w, h);
    (sizes.len(), sizes.iter().sum())
}

/// A marker series is one marker per sample and no line: five samples
/// spread over the panel give five separate small blobs of the series'
/// colour (a line through them is one large blob), and in the SVG five
/// circles (one more for the legend's swatch) and no line of that colour.
#[test]
fn markers_are_drawn_without_a_connecting_line() {
    let dir = scratch("markers");
    let (x, y) = (vec![0.0, 1.0, 2.0, 3.0, 4.0], vec![0.0, 4.0, 1.0, 3.0, 2.0]);
    let figure = |style: Style, label: &str| {
        let mut panel = Panel::new("observed", "x", "y");
        panel.series.push(Series { style, ..Series::new(label, x.clone(), y.clone()) });
        let mut fig = Figure::new("markers");
        fig.push_panel(panel);
        fig
    };
    let blue = PALETTE[0];
    let mut sizes = Vec::new();
    for (name, style) in
        [("line", Style::Line), ("circles", Style::Markers(Marker::Circle)), ("crosses", Style::Markers(Marker::Cross))]
    {
        let (png, _) = write_figure(&figure(style, ""), &dir.join(name)).unwrap();
        let (hit, w, h) = blue_pixels(&png);
        let (groups, count) = blobs(&hit, w, h);
        eprintln!("{name}: {groups} blobs, {count} pixels");
        match style {
            Style::Line => assert_eq!(groups, 1, "a line joins the samples"),
            Style::Markers(_) => {
                assert_eq!(groups, 5, "{name}: one marker per sample, nothing between them");
                // Each marker about 7 px across: a few tens of pixels.
                assert!((5 * 15..=5 * 64).contains(&count), "{name}: {count} pixels");
            }
        }
        sizes.push(count);
    }
    assert!(sizes[0] > 10 * sizes[1], "the line is much larger than the markers: {sizes:?}");

    // In a narrow panel too the markers at the ends of the x range lie
    // inside the plot's frame, clear of it.
    let mut fig = figure(Style::Markers(Marker::Circle), "");
    fig.width = 240;
    let (_, svg) = write_figure(&fig, &dir.join("narrow")).unwrap();
    let svg = std::fs::read_to_string(svg).unwrap();
    let attr = |e: &str, name: &str| -> i32 {
        let at = e.find(&format!(" {name}=\"")).unwrap_or_else(|| panic!("{name} in {e}")) + name.len() + 3;
        e[at..].split('"').next().unwrap().parse().unwrap()
    };
    let frame = svg.split("/>").find(|e| e.contains("<rect") && e.contains("fill=\"none\"")).expect("the frame");
    let (x0, x1) = (attr(frame, "x"), attr(frame, "x") + attr(frame, "width"));
    let centres: Vec<i32> = svg.split("/>").filter(|e| e.contains("<circle")).map(|e| attr(e, "cx")).collect();
    assert_eq!(centres.len(), 5);
    let r = MARKER_RADIUS as i32;
    assert!(centres.iter().all(|&cx| cx - r > x0 && cx + r < x1), "frame {x0}..{x1}, markers at {centres:?}");

    // Beside a line series, with a legend: the markers and the legend's
    // swatch are circles; the only blue line is none.
    let mut fig = figure(Style::Markers(Marker::Circle), "sorted maxima");
    fig.panels[0].series.push(Series::new("fit", vec![0.0, 4.0], vec![0.5, 3.5]));
    let (_, svg) = write_figure(&fig, &dir.join("legend")).unwrap();
    let svg = std::fs::read_to_string(svg).unwrap();
    let hex = format!("#{:02X}{:02X}{:02X}", blue.0, blue.1, blue.2);
    let circles = svg.matches("<circle").count();
    assert_eq!(circles, 6, "five markers and the legend's swatch");
    assert!(
        svg.lines().flat_map(|l| l.split("/>")).filter(|e| e.contains("<circle")).all(|e| e.contains(&hex)),
        "the circles are the marker series' colour {hex}"
    );
    assert!(
        !svg.split("/>").any(|e| (e.contains("<polyline") || e.contains("<line")) && e.contains(&hex)),
        "no line in the marker series' colour"
    );
    assert!(svg.contains("sorted maxima") && svg.contains("fit"));
    let _ = std::fs::remove_dir_all(&dir);
}

// ---------------------------------------------------------------------------
// Heat maps
// ---------------------------------------------------------------------------

use heatmap::{cell_edges, prepare, text_colour, NEUTRAL, NO_VALUE};

/// An operability table over Tp (4–14 s) and Hs (0.5–4 m): the least
/// margin of a lift's criteria as a fraction (< 0 fails), worst near a
/// 7 s resonance; seas steeper than 1/15 do not exist (NaN, no value).
fn operability() -> Heatmap {
    let tp: Vec<f64> = (4..=14).map(f64::from).collect();
    let hs: Vec<f64> = (1..=8).map(|i| 0.5 * f64::from(i)).collect();
    let margin: Vec<Vec<f64>> = hs
        .iter()
        .map(|&h| {
            tp.iter()
                .map(|&t| {
                    let steepness = 2.0 * std::f64::consts::PI * h / (9.81 * t * t);
                    let hs_limit = 2.2 + 0.09 * (t - 7.0f64).powi(2);
                    if steepness > 1.0 / 15.0 {
                        f64::NAN
                    } else {
                        1.0 - h / hs_limit
                    }
                })
                .collect()
        })
        .collect();
    let text = margin
        .iter()
        .map(|row| {
            row.iter()
                .map(|&m| match m {
                    m if m.is_nan() => String::new(),
                    m if m < 0.0 => format!("fail \u{2212}{:.0}%", -100.0 * m),
                    m => format!("pass {:.0}%", 100.0 * m),
                })
                .collect()
        })
        .collect();
    let mut map = Heatmap::new("Lift 1: least margin of the criteria", "Tp [s]", "Hs [m]", tp, hs, margin);
    map.label = "least margin [-]".into();
    map.text = Some(text);
    map
}

#[test]
fn diverging_colours_pivot_neutral_red_below_green_above() {
    let mut map = Heatmap::new("", "", "", vec![1.0, 2.0, 3.0], vec![1.0], vec![vec![-0.1, 0.0, 0.3]]);
    let hm = prepare("m", &map).unwrap();
    // Limits from the data, symmetric about the pivot.
    assert_eq!(hm.range, (-0.3, 0.3));
    let pivot = hm.colour(0.0);
    assert_eq!(pivot, NEUTRAL);
    assert!(pivot.0 >= 240 && pivot.1 >= 240 && pivot.2 >= 240, "the pivot is near-white: {pivot:?}");
    let reddish = |c: RGBColor| c.0 > c.1 && c.0 > c.2;
    let greenish = |c: RGBColor| c.1 > c.0 && c.1 > c.2;
    for v in [-0.01, -0.1, -0.2, -0.3, -5.0] {
        assert!(reddish(hm.colour(v)), "{v} -> {:?}", hm.colour(v));
    }
    for v in [0.01, 0.1, 0.2, 0.3, 5.0] {
        assert!(greenish(hm.colour(v)), "{v} -> {:?}", hm.colour(v));
    }
    // Darker further from the pivot; beyond the limits, the end colours.
    let lum = |c: RGBColor| u32::from(c.0) + u32::from(c.1) + u32::from(c.2);
    assert!(lum(hm.colour(-0.05)) > lum(hm.colour(-0.15)) && lum(hm.colour(-0.15)) > lum(hm.colour(-0.3)));
    assert!(lum(hm.colour(0.05)) > lum(hm.colour(0.15)) && lum(hm.colour(0.15)) > lum(hm.colour(0.3)));
    assert_eq!(hm.colour(-0.3), hm.colour(-7.0));
    assert_eq!(hm.colour(0.3), hm.colour(7.0));
    assert_eq!(hm.colour(-0.3), RGBColor(103, 0, 31));
    assert_eq!(hm.colour(0.3), RGBColor(0, 68, 27));
    assert_eq!(hm.colour(f64::NAN), NO_VALUE);
    assert_ne!(NO_VALUE, NEUTRAL);
    // A front end that draws the table itself gets the figure's colours.
    for v in [-7.0, -0.3, -0.1, 0.0, 0.2, 0.3, f64::NAN] {
        let c = hm.colour(v);
        assert_eq!(map.scale.rgb(v, hm.range), [c.0, c.1, c.2], "{v}");
    }

    // A given limit and another pivot.
    map.scale = ColourScale::Diverging { pivot: 1.0, limit: Some(0.5) };
    let hm = prepare("m", &map).unwrap();
    assert_eq!(hm.range, (0.5, 1.5));
    assert_eq!(hm.colour(1.0), NEUTRAL);
    assert!(reddish(hm.colour(0.9)) && greenish(hm.colour(1.1)));
    // All values at the pivot: a unit range, all neutral.
    let flat = Heatmap::new("", "", "", vec![1.0], vec![1.0], vec![vec![0.0]]);
    assert_eq!(prepare("m", &flat).unwrap().range, (-1.0, 1.0));
}

#[test]
fn sequential_colours_and_text_colour() {
    let mut map = Heatmap::new("", "", "", vec![1.0, 2.0], vec![1.0], vec![vec![2.0, 4.0]]);
    map.scale = ColourScale::Sequential { min: None, max: None };
    let hm = prepare("m", &map).unwrap();
    assert_eq!(hm.range, (2.0, 4.0));
    let (lo, mid, hi) = (hm.colour(2.0), hm.colour(3.0), hm.colour(4.0));
    assert_eq!(lo, RGBColor(68, 1, 84), "viridis' dark end");
    assert_eq!(hi, RGBColor(253, 231, 37), "viridis' light end");
    assert!(mid.1 > lo.1 && mid.1 < hi.1);
    assert_eq!(hm.colour(1.0), lo);
    assert_eq!(hm.colour(f64::NAN), NO_VALUE);
    map.scale = ColourScale::Sequential { min: Some(0.0), max: None };
    assert_eq!(prepare("m", &map).unwrap().range, (0.0, 4.0));
    // A constant field gets ±10 %.
    map.values = vec![vec![5.0, 5.0]];
    map.scale = ColourScale::Sequential { min: None, max: None };
    assert_eq!(prepare("m", &map).unwrap().range, (4.5, 5.5));

    // Text: white on the dark ends, black on the neutral, light and grey.
    let black = RGBColor(0, 0, 0);
    assert_eq!(text_colour(RGBColor(103, 0, 31)), WHITE);
    assert_eq!(text_colour(RGBColor(0, 68, 27)), WHITE);
    assert_eq!(text_colour(RGBColor(68, 1, 84)), WHITE);
    assert_eq!(text_colour(NEUTRAL), black);
    assert_eq!(text_colour(NO_VALUE), black);
    assert_eq!(text_colour(RGBColor(253, 231, 37)), black);
    assert_eq!(text_colour(RGBColor(244, 165, 130)), black);
}

#[test]
fn cell_edges_from_centres() {
    assert_eq!(cell_edges(&[1.0, 2.0, 4.0]), vec![0.5, 1.5, 3.0, 5.0]);
    assert_eq!(cell_edges(&[4.0, 5.0]), vec![3.5, 4.5, 5.5]);
    let tp: Vec<f64> = (4..=14).map(f64::from).collect();
    let e = cell_edges(&tp);
    assert_eq!(e.len(), 12);
    assert_eq!((e[0], e[1], e[11]), (3.5, 4.5, 14.5));
    // A lone row or column: ±10 % of its centre, ±0.5 at 0.
    assert_eq!(cell_edges(&[8.0]), vec![7.2, 8.8]);
    assert_eq!(cell_edges(&[-2.0]), vec![-2.2, -1.8]);
    assert_eq!(cell_edges(&[0.0]), vec![-0.5, 0.5]);
    assert!(cell_edges(&[]).is_empty());
}

#[test]
fn heatmap_ticks_at_centres_when_they_fit() {
    let hs = [0.5, 1.0, 1.5, 2.0];
    let a = heatmap::centre_axis(&hs, &cell_edges(&hs), 400, 10, |s| text_w(s, TICK_FONT)).unwrap();
    assert_eq!(a.ticks, hs);
    assert_eq!((a.lo, a.hi), (0.25, 2.25));
    let labels: Vec<String> = a.ticks.iter().map(|t| a.format.format(*t)).collect();
    assert_eq!(labels, ["0.5", "1.0", "1.5", "2.0"]);
    // Too many for the length: round ticks within the cells' range.
    let many: Vec<f64> = (0..60).map(|i| 3.0 + 0.25 * f64::from(i)).collect();
    let a = heatmap::centre_axis(&many, &cell_edges(&many), 300, 4, |s| text_w(s, TICK_FONT)).unwrap();
    assert!(a.ticks.len() <= 4 && a.ticks.len() >= 2, "{:?}", a.ticks);
    assert!(a.ticks.iter().all(|&t| t >= a.lo && t <= a.hi));
    assert_eq!((a.lo, a.hi), (2.875, 17.875));
    // Labels that would fit but crowd each other (rows 23 px apart, labels
    // 14 px tall) also get round ticks.
    let rows: Vec<f64> = (0..80).map(|i| 3.0 + 0.125 * f64::from(i)).collect();
    let a = heatmap::centre_axis(&rows, &cell_edges(&rows), 1840, 51, |_| text_h(TICK_FONT)).unwrap();
    assert!(a.ticks.len() < 30, "{:?}", a.ticks);
    let a = heatmap::centre_axis(&rows[..20], &cell_edges(&rows[..20]), 1840, 51, |_| text_h(TICK_FONT)).unwrap();
    assert_eq!(a.ticks, &rows[..20], "92 px apart: every centre");
}

#[test]
fn hatching_stays_inside_its_cell() {
    let segs = heatmap::hatch_segments((10, 20), (40, 35));
    assert!(!segs.is_empty());
    for [(u0, v0), (u1, v1)] in segs {
        for (u, v) in [(u0, v0), (u1, v1)] {
            assert!((10..=40).contains(&u) && (20..=35).contains(&v), "({u}, {v})");
        }
        assert_eq!(u0 + v0, u1 + v1, "a 45° line");
    }
}

/// The error of writing a figure holding `map` alone, whose message names
/// the heat map; nothing is written.
fn heatmap_error(map: Heatmap) -> String {
    let dir = scratch("hm-invalid");
    let mut fig = Figure::new("invalid");
    fig.push_heatmap(map);
    let err = write_figure(&fig, &dir.join("f")).unwrap_err();
    assert!(!dir.exists(), "nothing is written for an invalid heat map");
    match &err {
        PlotError::InvalidHeatmap { panel, .. } => {
            assert!(panel == "'Lift 1: least margin of the criteria'" || panel == "#1", "{panel}")
        }
        other => panic!("expected InvalidHeatmap, got {other:?}"),
    }
    err.to_string()
}

#[test]
fn invalid_heatmaps_are_errors_naming_the_problem() {
    type Spoil = Box<dyn Fn(&mut Heatmap)>;
    let cases: Vec<(Spoil, &str)> = vec![
        (Box::new(|m| m.values.pop().map(drop).unwrap()), "values has 7 rows but y has 8 centres"),
        (Box::new(|m| m.values[3].push(0.1)), "values row 3 has 12 values but x has 11 centres"),
        (Box::new(|m| m.y.push(5.0)), "values has 8 rows but y has 9 centres"),
        (Box::new(|m| m.x[4] = m.x[3]), "x centres must be strictly increasing, but x[4] = 7 follows x[3] = 7"),
        (Box::new(|m| m.y.reverse()), "y centres must be strictly increasing"),
        (Box::new(|m| m.x[2] = f64::NAN), "x[2] = NaN is not a finite number"),
        (Box::new(|m| m.y.clear()), "y has no cell centres"),
        (Box::new(|m| m.values[0][0] = f64::INFINITY), "value [0][0] is inf (use NaN for a cell without a value)"),
        (Box::new(|m| m.values.iter_mut().flatten().for_each(|v| *v = f64::NAN)), "all values are NaN"),
        (Box::new(|m| m.text.as_mut().unwrap().truncate(2)), "text has 2 rows but y has 8 centres"),
        (Box::new(|m| m.text.as_mut().unwrap()[5].clear()), "text row 5 has 0 entries but x has 11 centres"),
        (
            Box::new(|m| m.scale = ColourScale::Diverging { pivot: 0.0, limit: Some(0.0) }),
            "limit must be a finite number above 0, not 0",
        ),
        (
            Box::new(|m| m.scale = ColourScale::Sequential { min: Some(1.0), max: Some(0.0) }),
            "min (1) must be below its max (0)",
        ),
        (Box::new(|m| m.scale = ColourScale::Sequential { min: None, max: Some(f64::NAN) }), "max NaN is not finite"),
    ];
    for (spoil, expected) in cases {
        let mut map = operability();
        spoil(&mut map);
        let message = heatmap_error(map);
        assert!(message.contains(expected), "{message:?} lacks {expected:?}");
        assert!(message.starts_with("heat map 'Lift 1"), "{message}");
    }
    // Untitled, after a line panel: named by its place in the grid.
    let dir = scratch("hm-untitled");
    let mut fig = three_panel_figure(10);
    let mut map = operability();
    map.title.clear();
    map.values.pop();
    fig.push_heatmap(map);
    match write_figure(&fig, &dir.join("f")) {
        Err(PlotError::InvalidHeatmap { panel, .. }) => assert_eq!(panel, "#4"),
        other => panic!("expected InvalidHeatmap, got {other:?}"),
    }
    assert!(!dir.exists());
}

/// The contents of the SVG's `<text>` elements, trimmed.
fn svg_texts(svg: &str) -> Vec<String> {
    svg.split("<text")
        .skip(1)
        .filter_map(|e| Some(e.split_once('>')?.1.split_once("</text>")?.0.trim().to_string()))
        .collect()
}

/// The number of pixels of exactly `colour` in an RGB image.
fn count_colour(img: &image::RgbImage, colour: RGBColor) -> usize {
    img.pixels().filter(|p| p.0 == [colour.0, colour.1, colour.2]).count()
}

/// The example operability figure: the margin table with its text, and
/// beside it a sequential map without text; written to `$OFFCRANE_PLOT_OUT`
/// (kept, for looking at) if set, else to a scratch folder.
#[test]
fn operability_heatmap_figure_writes_png_and_svg() {
    let keep = std::env::var_os("OFFCRANE_PLOT_OUT").map(PathBuf::from);
    let dir = keep.clone().unwrap_or_else(|| scratch("operability"));
    let map = operability();
    let mut daf = Heatmap::new(
        "Dynamic amplification of the hook load",
        "Tp [s]",
        "Hs [m]",
        map.x.clone(),
        map.y.clone(),
        map.y
            .iter()
            .map(|&h| map.x.iter().map(|&t| 1.0 + 0.12 * h * (-(t - 7.0f64).powi(2) / 8.0).exp()).collect())
            .collect(),
    );
    daf.label = "DAF [-]".into();
    daf.scale = ColourScale::Sequential { min: Some(1.0), max: None };
    let mut fig = Figure::new("Operability, offshore lift of a 20 t module");
    fig.push_heatmap(map.clone()).push_heatmap(daf);
    assert_eq!(fig.rows(), 2);
    assert_eq!(fig.height, 40 + 2 * 300, "push_heatmap keeps the default height");
    fig.height = 40 + 2 * 380;
    let (png, svg) = write_figure(&fig, &dir.join("operability")).unwrap();
    eprintln!("wrote {} and {}", png.display(), svg.display());

    let bytes = std::fs::read(&png).unwrap();
    assert_eq!(png_size(&bytes), (fig.width, fig.height));
    let img = image::load_from_memory(&bytes).unwrap().to_rgb8();
    // Every cell's colour is there, over most of a cell (~50 × 30 px);
    // equal values share a colour, so count per distinct colour.
    let hm = prepare("m", &map).unwrap();
    let mut colours: Vec<(RGBColor, usize)> = Vec::new();
    for &v in map.values.iter().flatten() {
        let c = hm.colour(v);
        match colours.iter_mut().find(|(k, _)| *k == c) {
            Some((_, n)) => *n += 1,
            None => colours.push((c, 1)),
        }
    }
    for (c, cells) in colours {
        let n = count_colour(&img, c);
        assert!(n >= cells * 600, "{c:?}: {n} px for {cells} cells");
    }
    assert!(count_colour(&img, NO_VALUE) > 3 * 600, "hatched cells without a value");
    // White and black cell text both appear inside the plot (deep red and
    // deep green cells carry white text).
    assert!(map.values.iter().flatten().any(|&v| text_colour(hm.colour(v)) == WHITE));

    let text = std::fs::read_to_string(&svg).unwrap();
    assert!(text.starts_with("<svg"));
    for s in [
        "Operability, offshore lift of a 20 t module",
        "Lift 1: least margin of the criteria",
        "Tp [s]",
        "Hs [m]",
        "least margin [-]",
        "DAF [-]",
        "no value",
        "pass 92%",
        "fail \u{2212}82%",
        "fail \u{2212}",
    ] {
        assert!(text.contains(s), "SVG lacks {s:?}");
    }
    // Ticks at the cell centres, on both panels.
    let texts = svg_texts(&text);
    for s in ["4", "14", "0.5", "1.0", "4.0"] {
        assert!(texts.iter().filter(|t| *t == s).count() >= 2, "tick {s:?}");
    }
    // Cell text in both colours.
    assert!(text.contains("fill=\"#FFFFFF\"") && text.contains("fill=\"#000000\""));
    if keep.is_none() {
        let _ = std::fs::remove_dir_all(&dir);
    }
}

#[test]
fn heatmaps_beside_line_panels_and_lone_rows() {
    let keep = std::env::var_os("OFFCRANE_PLOT_OUT").map(PathBuf::from);
    let dir = keep.clone().unwrap_or_else(|| scratch("hm-mixed"));
    let mut fig = three_panel_figure(100);
    fig.columns = 2;
    fig.width = 1200;
    // A single row and a single column.
    fig.push_heatmap(Heatmap::new(
        "one Hs",
        "Tp [s]",
        "Hs [m]",
        vec![6.0, 8.0, 10.0],
        vec![2.5],
        vec![vec![0.2, -0.1, f64::NAN]],
    ));
    let mut one = Heatmap::new("one cell", "Tp [s]", "Hs [m]", vec![8.0], vec![2.5], vec![vec![0.4]]);
    one.text = Some(vec![vec!["pass\n40%".into()]]);
    fig.push_heatmap(one);
    fig.height = Figure::default_height(fig.rows());
    assert_eq!(fig.rows(), 3);
    let (png, svg) = write_figure(&fig, &dir.join("mixed")).unwrap();
    assert_eq!(png_size(&std::fs::read(png).unwrap()), (1200, 940));
    let svg = std::fs::read_to_string(svg).unwrap();
    let texts = svg_texts(&svg);
    for s in ["hoist rope tension [kN]", "one Hs", "one cell", "pass", "40%", "8", "2.5", "no value"] {
        assert!(texts.iter().any(|t| t == s), "SVG lacks {s:?}");
    }

    // A figure of heat maps only is not "no panels"; none at all is.
    let mut fig = Figure::new("only");
    fig.push_heatmap(operability());
    assert!(write_figure(&fig, &dir.join("only")).is_ok());
    assert!(matches!(write_figure(&Figure::new("none"), &dir.join("none")), Err(PlotError::NoPanels)));
    if keep.is_none() {
        let _ = std::fs::remove_dir_all(&dir);
    }
}

#[test]
fn awkward_heatmap_sizes_never_panic() {
    let keep = std::env::var_os("OFFCRANE_PLOT_OUT").map(PathBuf::from);
    let dir = keep.clone().unwrap_or_else(|| scratch("hm-awkward"));
    let long = "a very long label that cannot possibly fit anywhere [kN·m/s²] ✓ 🚢";
    let many: Vec<f64> = (0..80).map(|i| 3.0 + 0.125 * f64::from(i)).collect();
    let mut dense = Heatmap::new(long, long, long, many.clone(), many.clone(), vec![vec![0.5; 80]; 80]);
    dense.values[3][7] = f64::NAN;
    dense.values[40][40] = -1.0;
    dense.label = long.into();
    dense.text = Some(vec![vec!["fail −100%".to_string(); 80]; 80]);
    let (mut ok, mut narrow) = (0, 0);
    for (w, h) in [(160, 160), (170, 400), (200, 400), (300, 200), (1000, 160), (240, 2000), (2000, 2000)] {
        for columns in [1, 2] {
            let mut fig = Figure::new(long);
            fig.push_heatmap(dense.clone()).push_heatmap(operability());
            fig.columns = columns;
            fig.width = w;
            fig.height = h;
            match write_figure(&fig, &dir.join(format!("f{w}x{h}c{columns}"))) {
                Ok(_) => ok += 1,
                Err(PlotError::InvalidSize { width, height, reason }) => {
                    let err_size = (width, height);
                    eprintln!("{w}x{h}, {columns} columns: {reason}");
                    assert!(reason.contains("px"), "{reason}");
                    narrow += usize::from(reason.contains("colour bar"));
                    assert!(
                        !reason.contains("colour bar") || err_size == (w, h),
                        "the figure's size is reported: {err_size:?}"
                    );
                }
                Err(e) => panic!("{w}x{h}, {columns} columns: {e}"),
            }
        }
    }
    assert!(ok >= 5, "most sizes draw: {ok}");
    assert!(narrow >= 1, "a heat map too narrow for its colour bar is an error");
    if keep.is_none() {
        let _ = std::fs::remove_dir_all(&dir);
    }
}

/// A segment meets a box when it crosses it, though both its ends lie
/// outside; it misses a box it passes beside; a point is inside or not.
#[test]
fn segments_through_a_box_are_found() {
    let (lo, hi) = ((0.8, 0.8), (1.0, 1.0));
    assert!(segment_meets_box((0.7, 1.0), (1.0, 0.7), lo, hi), "the diagonal across the corner");
    assert!(segment_meets_box((0.9, 0.0), (0.9, 1.0), lo, hi), "a vertical line through it");
    assert!(!segment_meets_box((0.0, 0.0), (1.0, 0.7), lo, hi), "below the box");
    assert!(!segment_meets_box((0.5, 1.0), (1.0, 0.5), lo, hi), "cutting the corner beside it");
    assert!(segment_meets_box((0.9, 0.9), (0.9, 0.9), lo, hi) && !segment_meets_box((0.1, 0.9), (0.1, 0.9), lo, hi));
}

/// A drawing of few long edges (a crane's luffing rope from the A-frame to
/// the boom tip, the boom, the hoist rope down to the hook) hides under a
/// legend although none of its vertices is in the corner: only the
/// lower-left corner is free.
#[test]
fn a_legend_keeps_off_the_long_edges_of_a_drawing() {
    let mut panel = Panel::new("side view", "x [m]", "z [m]");
    panel.series.push(Series::new("crane", vec![0.0, 22.0, 2.0, 22.0, 22.0], vec![30.0, 50.0, 16.0, 50.0, -18.0]));
    let (x, y) = (plan_axis(0.0, 22.0, 0.01, 5).unwrap(), plan_axis(-18.0, 50.0, 0.05, 5).unwrap());
    let frac = (0.3, 0.3);
    assert!(hidden_points(&panel, &x, &y, (false, true), frac) > 0, "the luffing rope under the upper left");
    assert!(hidden_points(&panel, &x, &y, (true, true), frac) > 0, "the jib and hoist under the upper right");
    assert!(hidden_points(&panel, &x, &y, (true, false), frac) > 0, "the hoist rope runs down the right");
    assert_eq!(hidden_points(&panel, &x, &y, (false, false), frac), 0, "nothing in the lower left");
    let vertices = panel.series.iter().flat_map(|s| s.x.iter().zip(&s.y)).filter(|(px, py)| {
        let (fx, fy) = ((**px - x.lo) / (x.hi - x.lo), (**py - y.lo) / (y.hi - y.lo));
        fx <= 0.3 && fy >= 0.7
    });
    assert_eq!(vertices.count(), 0, "no vertex in the upper-left corner: counting vertices would put it there");
}
