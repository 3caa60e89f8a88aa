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
