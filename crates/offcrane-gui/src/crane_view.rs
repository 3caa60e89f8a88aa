//! The crane moving: a side elevation (x–z of {0}) and a plan (x–y) drawn
//! from the library's [`Drawing`]s of a run (pedestal, king, A-frame, boom
//! deformed to a chosen scale, the ropes, a slack rope sagging, the shock
//! absorber sheave at its stroke, the hook and load, the deck under it),
//! with play, pause, speed and a time line that is the plots' cursor, with
//! the run's events marked on it. The modes view draws mode shapes with
//! the same [`draw`].

use std::time::Instant;

use egui::{Color32, RichText, Stroke, Ui};
use egui_plot::{
    Axis, FilledArea, HLine, Line, LineStyle, MarkerShape, Plot, PlotBounds, PlotPoint, PlotPoints, PlotUi, Points,
    Polygon, Span, Text,
};
use offcrane::model::{Drawing, Point};
use offcrane::results::Shown;
use offcrane::Summary;

use crate::plots::ShowSteady;
use crate::runs::{Run, Runs};
use crate::water::{self, Water};

/// Which plane a view shows.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Projection {
    /// Side elevation: x and z of {0}.
    Side,
    /// Plan: x and y of {0}.
    Plan,
}

impl Projection {
    fn axes(self) -> (usize, usize) {
        match self {
            Projection::Side => (0, 2),
            Projection::Plan => (0, 1),
        }
    }

    fn title(self) -> &'static str {
        match self {
            Projection::Side => "Side elevation (x–z of {0})",
            Projection::Plan => "Plan (x–y of {0})",
        }
    }

    fn y_label(self) -> &'static str {
        match self {
            Projection::Side => "z (m)",
            Projection::Plan => "y (m)",
        }
    }
}

/// Colours of the parts.
const STRUCTURE: Color32 = Color32::from_rgb(140, 140, 155);
const BOOM: Color32 = Color32::from_rgb(230, 140, 20);
const A_FRAME: Color32 = Color32::from_rgb(40, 110, 200);
const SLACK: Color32 = Color32::from_rgb(220, 30, 30);
const DECK: Color32 = Color32::from_rgb(30, 140, 90);
const SHEAVE: Color32 = Color32::from_rgb(170, 60, 190);
const HOOK: Color32 = Color32::from_rgb(210, 170, 0);
/// The water: its surface, and (lighter) the water under it.
const WATER: Color32 = Color32::from_rgb(30, 110, 200);
/// The splash zone's band.
const SPLASH: Color32 = Color32::from_rgb(0, 170, 190);

/// Points along a rope span from `a` to `b` that is `slack` m longer than
/// the chord: a parabola bulging by d perpendicular to the chord, down (in
/// −z of {0}) as far as the chord allows, sideways (in x) for a vertical
/// span such as the hoist falls; its length L + 8d²/(3L) takes up the
/// slack, d = √(3 L s / 8).
pub fn sagging_span(a: &Point, b: &Point, slack: f64) -> Vec<Point> {
    let c: Point = std::array::from_fn(|i| b[i] - a[i]);
    let chord = c.iter().map(|v| v * v).sum::<f64>().sqrt();
    if slack <= 0.0 || chord <= 0.0 {
        return vec![*a, *b];
    }
    let e: Point = std::array::from_fn(|i| c[i] / chord);
    // The part of a direction perpendicular to the chord.
    let across = |v: Point| -> Point {
        let along = (0..3).map(|i| v[i] * e[i]).sum::<f64>();
        std::array::from_fn(|i| v[i] - along * e[i])
    };
    let norm = |v: &Point| v.iter().map(|x| x * x).sum::<f64>().sqrt();
    let mut n = across([0.0, 0.0, -1.0]);
    if norm(&n) < 0.2 {
        n = across([1.0, 0.0, 0.0]);
    }
    let len = norm(&n);
    let n: Point = std::array::from_fn(|i| n[i] / len);
    let sag = (3.0 * chord * slack / 8.0).sqrt();
    (0..=24)
        .map(|k| {
            let s = f64::from(k) / 24.0;
            std::array::from_fn(|i| a[i] + s * c[i] + 4.0 * sag * s * (1.0 - s) * n[i])
        })
        .collect()
}

fn line(pts: &[Point], proj: Projection) -> PlotPoints<'static> {
    let (i, j) = proj.axes();
    PlotPoints::from(pts.iter().map(|p| [p[i], p[j]]).collect::<Vec<_>>())
}

/// What [`draw`] drew, in {0} (for the tests: what the view shows).
#[derive(Debug, Clone, PartialEq)]
pub struct Drawn {
    /// The hook.
    pub hook: Point,
    /// The hoist rope's polyline from the drum to the hook (sagging where slack).
    pub hoist: Vec<Point>,
    /// The water and the load's body in it, for a case with `[load.hydro]`.
    pub water: Option<DrawnWater>,
}

/// What [`draw_water`] drew (in the side elevation, x and z of {0}).
#[derive(Debug, Clone, PartialEq)]
pub struct DrawnWater {
    /// The still water level, m.
    pub level: f64,
    /// The splash zone's band, m (z from, to; `None` in still water).
    pub splash_zone: Option<(f64, f64)>,
    /// The wave surface along the view's section (y of the load), (x, z)
    /// in m at the drawing's time (empty in still water).
    pub surface: Vec<[f64; 2]>,
    /// The surface's height above the load, m.
    pub surface_at_load: f64,
    /// The load body's immersion (depth of its bottom below that
    /// surface, clamped to its height), m.
    pub immersion: f64,
    /// The body's outline, (x, z) in m.
    pub body: Vec<[f64; 2]>,
    /// Its submerged part, shaded, (x, z) in m (empty out of the water).
    pub submerged: Vec<[f64; 2]>,
}

/// The area (lower-left and upper-right corners, m) that a view of equal
/// scales whose frame is `aspect` times as wide as high shows of the
/// window `lo`–`hi`: the window widened along one axis to that aspect, and
/// by a tenth, so that the water drawn across it fills the view.
pub fn shown_area(lo: [f64; 2], hi: [f64; 2], aspect: f64) -> ([f64; 2], [f64; 2]) {
    let half_x = 0.5 * (hi[0] - lo[0]).max((hi[1] - lo[1]) * aspect) * 1.1;
    let half_z = half_x / aspect;
    let mid = [0.5 * (lo[0] + hi[0]), 0.5 * (lo[1] + hi[1])];
    ([mid[0] - half_x, mid[1] - half_z], [mid[0] + half_x, mid[1] + half_z])
}

/// The width over the height of the plot's frame (its last frame's, the
/// area inside the axes), or `fallback` before it has one.
fn frame_aspect(plot: &PlotUi, fallback: f32) -> f64 {
    let r = plot.transform().frame();
    f64::from(if r.width() > 1.0 && r.height() > 1.0 { r.width() / r.height() } else { fallback })
}

/// Draws `water` at the drawing `d`'s time into a plot in projection
/// `proj`: in the side elevation the splash zone's band, the water under
/// the wave surface along the section through the load (y of the hook)
/// across the view's `area` (its corners, m; the water shaded down to
/// its bottom), the still level, and the load's body centred on the hook
/// with its part below the surface above the hook shaded; in plan the
/// body's outline. Drawn before [`draw`], so that the crane stands in
/// front of the water.
pub fn draw_water(
    plot: &mut PlotUi,
    d: &Drawing,
    water: &Water,
    proj: Projection,
    area: ([f64; 2], [f64; 2]),
) -> DrawnWater {
    let (i, j) = proj.axes();
    let (immersion, surface_at_load) = water.immersion(d.t, &d.hook);
    let level = water.level();
    let splash_zone = water.splash_zone();
    let side = proj == Projection::Side;
    let body = water::body_outline(&water.hydro.shape, [d.hook[i], d.hook[j]], side);
    let submerged = if side { water::below(&body, surface_at_load) } else { Vec::new() };
    let mut surface = Vec::new();
    if side {
        if let Some((lo, hi)) = splash_zone {
            // No name: the span would write it across the band, cut to
            // its height; the key and the close-up's label give it.
            plot.span(
                Span::new("", lo..=hi)
                    .axis(Axis::Y)
                    .fill(SPLASH.gamma_multiply(0.12))
                    .border(Stroke::new(1.0, SPLASH))
                    .border_style(LineStyle::Dashed { length: 6.0 }),
            );
        }
        let (x0, x1) = (area.0[0], area.1[0]);
        let n = 240;
        let xs: Vec<f64> = (0..=n).map(|k| x0 + (x1 - x0) * f64::from(k) / f64::from(n)).collect();
        let zs: Vec<f64> = if water.kinematics.is_still() {
            vec![level; xs.len()]
        } else {
            xs.iter().map(|&x| water.kinematics.surface(d.t, x, d.hook[1]).0).collect()
        };
        let floor = zs.iter().copied().fold(area.0[1], f64::min);
        plot.add(FilledArea::new("water", &xs, &vec![floor; xs.len()], &zs).fill_color(WATER.gamma_multiply(0.15)));
        let name = if water.kinematics.is_still() { "still water surface" } else { "wave surface along y of the load" };
        let profile: Vec<[f64; 2]> = xs.iter().zip(&zs).map(|(&x, &z)| [x, z]).collect();
        plot.line(Line::new(name, PlotPoints::from(profile.clone())).color(WATER).width(2.0));
        plot.hline(
            HLine::new(format!("still water level z = {level:.2} m"), level)
                .color(WATER)
                .style(LineStyle::Dashed { length: 10.0 })
                .width(1.0),
        );
        if !water.kinematics.is_still() {
            surface = profile;
        }
    }
    if !submerged.is_empty() {
        plot.polygon(
            Polygon::new("submerged part of the load", PlotPoints::from(submerged.clone()))
                .fill_color(WATER.gamma_multiply(0.7))
                .stroke(Stroke::new(1.0, WATER)),
        );
    }
    let wet = if side { immersion > 0.0 } else { false };
    plot.polygon(
        Polygon::new(format!("load body: {}", water::shape_words(&water.hydro.shape)), PlotPoints::from(body.clone()))
            .fill_color(if wet { Color32::TRANSPARENT } else { HOOK.gamma_multiply(0.15) })
            .stroke(Stroke::new(2.0, HOOK)),
    );
    DrawnWater { level, splash_zone, surface, surface_at_load, immersion, body, submerged }
}

/// Draws `d` into a plot in projection `proj`, with the structure's
/// deformation multiplied by `scale`, taut ropes in `ink` (the theme's
/// strong text colour). The hook is drawn where the drawing has it.
pub fn draw(plot: &mut PlotUi, d: &Drawing, scale: f64, proj: Projection, ink: Color32) -> Drawn {
    #[allow(non_snake_case)]
    let ROPE = ink;
    let s = d.structure_scaled(scale);
    let member = |plot: &mut PlotUi, name: &str, pts: &[Point], color: Color32, width: f32| {
        plot.line(Line::new(name.to_owned(), line(pts, proj)).color(color).width(width));
    };
    // The deck under the hook: a 16 m × 8 m patch of the supply vessel's deck.
    let corners = d.deck_corners(8.0, 4.0);
    let deck: Vec<Point> = corners.iter().chain(std::iter::once(&corners[0])).copied().collect();
    let (i, j) = proj.axes();
    if proj == Projection::Plan {
        let poly: Vec<[f64; 2]> = corners.iter().map(|p| [p[i], p[j]]).collect();
        plot.polygon(
            Polygon::new("deck", PlotPoints::from(poly))
                .fill_color(DECK.gamma_multiply(0.25))
                .stroke(Stroke::new(1.5, DECK)),
        );
    } else {
        member(plot, "deck", &deck, DECK, 3.0);
    }
    member(plot, "pedestal", &s.pedestal, STRUCTURE, 6.0);
    let king: Vec<Point> = s.king.iter().chain(std::iter::once(&s.king[0])).copied().collect();
    member(plot, "king", &king, STRUCTURE, 4.0);
    member(plot, "A-frame", &s.a_frame, A_FRAME, 4.0);
    member(plot, "boom", &s.boom, BOOM, 5.0);
    // Luffing rope: drum, apex, bridle (the falls to the bridle as one line).
    let luffing_color = if d.luffing.is_taut() { ROPE } else { SLACK };
    let luffing: Vec<Point> =
        s.luffing_path
            .windows(2)
            .enumerate()
            .flat_map(|(k, w)| {
                if k == s.luffing_path.len() - 2 {
                    sagging_span(&w[0], &w[1], d.luffing.slack)
                } else {
                    w.to_vec()
                }
            })
            .collect();
    member(plot, "luffing rope", &luffing, luffing_color, 1.5);
    // Hoist rope: over the sheaves to the tip, then the falls to the hook,
    // where a slack rope hangs.
    let hp = &s.hoist_path;
    let n = hp.len();
    let mut hoist: Vec<Point> = hp[..n - 1].to_vec();
    hoist.extend(sagging_span(&hp[n - 2], &hp[n - 1], d.hoist.slack).into_iter().skip(1));
    let hoist_name = if d.hoist.is_taut() { "hoist rope" } else { "hoist rope (slack)" };
    member(plot, hoist_name, &hoist, if d.hoist.is_taut() { ROPE } else { SLACK }, 1.5);
    let hoist = hoist.clone();
    let marker = |plot: &mut PlotUi, name: String, p: &Point, shape: MarkerShape, radius: f32, color: Color32| {
        plot.points(Points::new(name, vec![[p[i], p[j]]]).shape(shape).radius(radius).color(color).filled(true));
    };
    marker(
        plot,
        format!("shock absorber sheave (stroke {:.3} m)", d.stroke),
        &s.sheave,
        MarkerShape::Circle,
        5.0,
        SHEAVE,
    );
    marker(plot, "tip sheave".into(), &s.tip, MarkerShape::Circle, 3.5, ROPE);
    marker(plot, "hook and load".into(), &d.hook, MarkerShape::Square, 7.0, HOOK);
    Drawn { hook: d.hook, hoist, water: None }
}

/// The colour key of [`draw`] (a legend inside the plots would cover the crane).
pub fn key(ui: &mut Ui) {
    let ink = ui.visuals().strong_text_color();
    ui.horizontal_wrapped(|ui| {
        for (name, color) in [
            ("pedestal and king", STRUCTURE),
            ("A-frame", A_FRAME),
            ("boom", BOOM),
            ("ropes", ink),
            ("slack rope", SLACK),
            ("shock absorber sheave (dot)", SHEAVE),
            ("hook and load (square)", HOOK),
            ("deck", DECK),
        ] {
            ui.label(egui::RichText::new(name).color(color).strong());
        }
    });
}

/// The title of the close-up of the load in water.
pub const CLOSE_UP: &str = "The load and the splash zone (x–z of {0}, following the load)";

/// The close-up's window about the load: the load's body with `margin`
/// m about it and the splash zone (or a metre about still water), m:
/// (x from, x to, z from, z to), before the plot widens it to its aspect.
pub fn close_up_window(d: &Drawing, water: &Water, margin: f64) -> [f64; 4] {
    let body = water::body_outline(&water.hydro.shape, [d.hook[0], d.hook[2]], true);
    let (mut x0, mut x1, mut z0, mut z1) = (f64::INFINITY, f64::NEG_INFINITY, f64::INFINITY, f64::NEG_INFINITY);
    for p in &body {
        (x0, x1, z0, z1) = (x0.min(p[0]), x1.max(p[0]), z0.min(p[1]), z1.max(p[1]));
    }
    let half = (0.5 * water.hs).max(1.0);
    [x0 - margin, x1 + margin, z0.min(water.level() - half) - margin, z1.max(water.level() + half) + margin]
}

/// The part of the polyline `pts` from its last point back while it stays
/// at or below the height `top` (its third coordinate in {0}), cut where
/// it crosses it: the hoist rope's end at the hook inside a close-up.
fn end_below(pts: &[Point], top: f64) -> Vec<Point> {
    let mut out = Vec::new();
    for k in (0..pts.len()).rev() {
        let p = pts[k];
        if p[2] <= top {
            out.push(p);
            continue;
        }
        if let Some(q) = out.last().copied() {
            let s = (top - q[2]) / (p[2] - q[2]);
            out.push(std::array::from_fn(|i| q[i] + s * (p[i] - q[i])));
        }
        break;
    }
    out
}

/// The close-up of the load in water at the drawing `d`'s time: the
/// side elevation about the load ([`close_up_window`], 3 m about it), with
/// the water as [`draw_water`] draws it, the hoist rope's end and the hook.
/// Only what lies inside the window is drawn, so that the view stays on
/// the load.
fn close_up(ui: &mut Ui, d: &Drawing, water: &Water, width: f32, height: f32) -> DrawnWater {
    let [x0, x1, z0, z1] = close_up_window(d, water, 3.0);
    let ink = ui.visuals().strong_text_color();
    let plot = Plot::new("crane-view-close-up")
        .width(width)
        .height(height)
        .data_aspect(1.0)
        .x_axis_label("x (m)")
        .y_axis_label("z (m)")
        .include_x(x0)
        .include_x(x1)
        .include_y(z0)
        .include_y(z1);
    let hoist = &d.structure.hoist_path;
    let rope = if hoist.len() >= 2 {
        let n = hoist.len();
        let mut span = hoist[..n - 1].to_vec();
        span.extend(sagging_span(&hoist[n - 2], &hoist[n - 1], d.hoist.slack).into_iter().skip(1));
        end_below(&span, z1)
    } else {
        Vec::new()
    };
    plot.show_steady(ui, |p| {
        // The bounds set every frame: the close-up follows the load.
        let area = shown_area([x0, z0], [x1, z1], frame_aspect(p, width / height));
        p.set_plot_bounds(PlotBounds::from_min_max(area.0, area.1));
        let drawn = draw_water(p, d, water, Projection::Side, area);
        if let Some((_, hi)) = drawn.splash_zone {
            p.text(
                Text::new(
                    "splash zone label",
                    PlotPoint::new(x0, hi),
                    RichText::new(format!("splash zone ± {:.2} m", 0.5 * water.hs)).color(SPLASH),
                )
                .anchor(egui::Align2::LEFT_BOTTOM),
            );
        }
        let colour = if d.hoist.is_taut() { ink } else { SLACK };
        p.line(Line::new("hoist rope", line(&rope, Projection::Side)).color(colour).width(1.5));
        p.points(
            Points::new("hook and load", vec![[d.hook[0], d.hook[2]]])
                .shape(MarkerShape::Square)
                .radius(4.0)
                .color(HOOK)
                .filled(true),
        );
        drawn
    })
    .inner
}

/// The colour key of [`draw_water`], with the splash zone's definition.
pub fn water_key(ui: &mut Ui, water: &Water) {
    ui.horizontal_wrapped(|ui| {
        ui.label(egui::RichText::new("water surface (solid) and still level (dashed)").color(WATER).strong());
        match water.splash_zone() {
            Some(_) => ui.label(
                egui::RichText::new(format!(
                    "splash zone (band): still level ± Hs/2 = {:.2} ± {:.2} m, Hs = 4σ of the waves",
                    water.level(),
                    0.5 * water.hs
                ))
                .color(SPLASH)
                .strong(),
            ),
            None => ui.label(egui::RichText::new("still water: no splash zone").color(SPLASH).strong()),
        };
        ui.label(
            egui::RichText::new(format!("load body: {} (outline)", water::shape_words(&water.hydro.shape)))
                .color(HOOK)
                .strong(),
        );
        ui.label(egui::RichText::new("its submerged part (shaded)").color(WATER).strong());
    });
}

/// The heave compensator's state in the run's time series at the time
/// `t` (s; the sample nearest to it) in words: its mode, whether it has
/// started, its payout at the hook (m, positive lowers it), the hoist
/// drive's travel (m, up positive) and the boom tip's height (m, z in
/// {0}); `None` without a compensator or samples.
pub fn compensation_state(run: &Run, t: f64) -> Option<String> {
    let c = run.scenario.case.heave_compensation.as_ref()?;
    let s = crate::plots::nearest_in_time(&run.samples, t, |s| s.t)?;
    let mode = match c.mode {
        offcrane::description::CompensationMode::BoomTip => "boom tip",
        offcrane::description::CompensationMode::DeckFollowing { .. } => "deck following",
    };
    let on = if s.t >= c.start { "on".to_owned() } else { format!("off until t = {} s", c.start) };
    Some(format!(
        "heave compensator ({mode}) {on} at t = {:.3} s: payout {:.3} m at the hook (+ lowers), hoist travel {:.3} m \
         (+ up), boom tip z = {:.3} m",
        s.t, s.compensation_payout, s.hoist_travel, s.tip_z
    ))
}

/// A view's lower-left and upper-right corners, m.
type Extent = ([f64; 2], [f64; 2]);

/// The side and plan extents of a run's drawings, with the run's id and
/// number of drawings they were found from.
type Extents = ((usize, usize), [Option<Extent>; 2]);

/// The extent of every drawing of a run in a projection, with a margin:
/// the view keeps it, so that the crane does not jump as it moves.
/// With water, the load's body about the hook and, in the side
/// elevation, the splash zone (or a metre about still water) too.
fn extent(frames: &[Drawing], proj: Projection, water: Option<&Water>) -> Option<Extent> {
    let (i, j) = proj.axes();
    let mut lo = [f64::INFINITY; 2];
    let mut hi = [f64::NEG_INFINITY; 2];
    let mut take = |p: [f64; 2]| {
        for (k, c) in p.into_iter().enumerate() {
            lo[k] = lo[k].min(c);
            hi[k] = hi[k].max(c);
        }
    };
    for d in frames {
        let corners = d.deck_corners(8.0, 4.0);
        for p in d.points().chain(&corners) {
            take([p[i], p[j]]);
        }
        if let Some(w) = water {
            let body = water::body_outline(&w.hydro.shape, [d.hook[i], d.hook[j]], proj == Projection::Side);
            body.into_iter().for_each(&mut take);
            if proj == Projection::Side {
                let half = (0.5 * w.hs).max(1.0);
                take([d.hook[i], w.level() - half]);
                take([d.hook[i], w.level() + half]);
            }
        }
    }
    lo[0].is_finite().then(|| ([lo[0] - 2.0, lo[1] - 2.0], [hi[0] + 2.0, hi[1] + 2.0]))
}

/// The drawing nearest to time `t` (drawings in time order).
pub fn nearest_frame(frames: &[Drawing], t: f64) -> Option<&Drawing> {
    crate::plots::nearest_in_time(frames, t, |d| d.t)
}

/// One event of a run on the time line.
#[derive(Debug, Clone, PartialEq)]
pub struct Event {
    /// Time, s.
    pub t: f64,
    /// What happened.
    pub what: &'static str,
}

/// The events of a run's summary, in time order: the hoist rope going
/// taut and slack, lift-off, landings, bottoming of the shock absorber,
/// an anti-two-block trip, the load's body entering the water and being
/// submerged, a deck-following lift's trigger.
pub fn events(s: &Summary) -> Vec<Event> {
    let mut out = Vec::new();
    out.extend(s.first_taut_t_s.map(|t| Event { t, what: "hoist rope taut" }));
    out.extend(s.lift_off_t_s.map(|t| Event { t, what: "lift-off" }));
    out.extend(s.slack_t_s.iter().map(|&t| Event { t, what: "hoist rope slack" }));
    out.extend(s.landings.iter().map(|l| Event { t: l.t_s, what: "landing" }));
    out.extend(s.sa_bottoming_t_s.iter().map(|&t| Event { t, what: "shock absorber bottoms out" }));
    out.extend(s.two_block.as_ref().map(|tb| Event { t: tb.t_s, what: "anti-two-block trip" }));
    out.extend(s.water_entry_t_s.map(|t| Event { t, what: "water entry" }));
    out.extend(s.submerged_t_s.map(|t| Event { t, what: "submerged" }));
    out.extend(s.lift_trigger_t_s.map(|t| Event { t, what: "lift triggered" }));
    out.sort_by(|a, b| a.t.total_cmp(&b.t));
    out
}

fn event_color(what: &str) -> Color32 {
    match what {
        "lift-off" => Color32::from_rgb(0, 150, 0),
        "landing" => Color32::from_rgb(220, 30, 30),
        "hoist rope slack" => Color32::from_rgb(230, 120, 0),
        "hoist rope taut" => Color32::from_rgb(40, 110, 200),
        "water entry" | "submerged" => WATER,
        "lift triggered" => Color32::from_rgb(0, 120, 120),
        _ => Color32::from_rgb(150, 40, 160),
    }
}

/// What the crane view remembers between frames.
pub struct CraneView {
    /// Whether the animation plays.
    pub playing: bool,
    /// Simulated seconds per second of wall time.
    pub speed: f64,
    /// Deformation scale factor of the flexible members.
    pub deformation_scale: f64,
    /// What the last frame drew (the side elevation's), and the time of
    /// the drawing it came from, s.
    pub drawn: Option<(f64, Drawn)>,
    last_tick: Option<Instant>,
    /// The views' extents and the run (id, number of drawings) they are of.
    extents: Option<Extents>,
    /// The water of the run (id) shown, if its load has a body in water.
    water: Option<(usize, Option<Water>)>,
    /// What the last frame's close-up of the load in water drew.
    pub close_up: Option<DrawnWater>,
    /// The side elevation's and the plan's plot frames' width over
    /// height in the last frame (`None` before one is drawn): the area the
    /// water is drawn across with the view's aspect.
    frame_aspects: [Option<f64>; 2],
}

impl Default for CraneView {
    fn default() -> Self {
        CraneView {
            playing: false,
            speed: 1.0,
            deformation_scale: 1.0,
            drawn: None,
            last_tick: None,
            extents: None,
            water: None,
            close_up: None,
            frame_aspects: [None; 2],
        }
    }
}

impl CraneView {
    /// The crane of the selected run (or the last one) at time `*t`, which
    /// is the plots' cursor: the time line and the animation move it.
    pub fn ui(&mut self, ui: &mut Ui, runs: &Runs, t: &mut Option<f64>) {
        let run = runs.selected.and_then(|id| runs.list.iter().find(|r| r.id == id)).or(runs.list.last());
        let Some(run) = run.filter(|r| !r.frames.is_empty()) else {
            self.drawn = None;
            ui.label("No run to show yet: press Run; the crane is drawn as the run goes.");
            return;
        };
        let t_last = run.frames.last().map_or(0.0, |d| d.t);
        self.controls(ui, run, t, t_last);
        let now = t.unwrap_or(t_last).clamp(0.0, t_last);
        let Some(d) = nearest_frame(&run.frames, now) else { return };
        ui.label(format!(
            "{} at t = {:.3} s: hoist rope {}, shock absorber stroke {:.3} m, hook at ({:.2}, {:.2}, {:.2}) m, \
             {:.2} m above the deck point",
            run.name,
            d.t,
            if d.hoist.is_taut() {
                let t = crate::plots::column("hoist_tension_N").map_or(Shown::for_unit("N"), |c| c.quantity().shown());
                format!("{:.1} {} per line", t.value(d.hoist.tension), t.unit)
            } else {
                format!("slack by {:.3} m", d.hoist.slack)
            },
            d.stroke,
            d.hook[0],
            d.hook[1],
            d.hook[2],
            d.hook[2] - d.deck_point[2],
        ));
        if self.water.as_ref().is_none_or(|(id, _)| *id != run.id) {
            self.water = Some((run.id, Water::of(&run.scenario)));
            self.extents = None;
        }
        let water = self.water.as_ref().and_then(|(_, w)| w.as_ref());
        if let Some(w) = water {
            let (immersion, surface) = w.immersion(d.t, &d.hook);
            let h = w.body_height();
            ui.label(if immersion <= 0.0 {
                format!(
                    "load body clear of the water: its bottom {:.2} m above the surface (z = {surface:.2} m above the \
                     load)",
                    d.hook[2] - 0.5 * h - surface
                )
            } else if immersion >= h {
                format!(
                    "load body submerged: its top {:.2} m below the surface (z = {surface:.2} m)",
                    surface - d.hook[2] - 0.5 * h
                )
            } else {
                format!(
                    "load body in the splash zone: immersion {immersion:.2} of {h:.2} m ({:.0} %), surface z = \
                     {surface:.2} m above the load",
                    100.0 * immersion / h
                )
            });
        }
        if let Some(line) = compensation_state(run, d.t) {
            ui.label(line);
        }
        key(ui);
        if let Some(w) = water {
            water_key(ui, w);
        }
        // The extents of every drawing of the run, again only when it has new ones.
        let of = (run.id, run.frames.len());
        let extents = match self.extents {
            Some((at, e)) if at == of => e,
            _ => {
                let e = [extent(&run.frames, Projection::Side, water), extent(&run.frames, Projection::Plan, water)];
                self.extents = Some((of, e));
                e
            }
        };
        // With water, a close-up of the load in the splash zone between
        // the side elevation and the plan.
        let views = if water.is_some() { 3.0 } else { 2.0 };
        let width = ((ui.available_width() - 6.0 * views) / views).max(150.0);
        const HEIGHT: f32 = 340.0;
        let mut hook = None;
        ui.horizontal(|ui| {
            for (k, (proj, extent)) in [Projection::Side, Projection::Plan].into_iter().zip(extents).enumerate() {
                if k == 1 {
                    if let Some(w) = water {
                        ui.vertical(|ui| {
                            ui.strong(CLOSE_UP);
                            self.close_up = Some(close_up(ui, d, w, width, HEIGHT));
                        });
                    }
                }
                ui.vertical(|ui| {
                    ui.strong(proj.title());
                    let mut plot = Plot::new(("crane-view", proj.title()))
                        .width(width)
                        .height(HEIGHT)
                        .data_aspect(1.0)
                        .x_axis_label("x (m)")
                        .y_axis_label(proj.y_label());
                    // With water, the view is the extent widened to the
                    // plot frame's aspect (equal scales, its last frame's),
                    // with no margin, and the water is drawn across it all.
                    let (i, j) = proj.axes();
                    let h = [d.hook[i], d.hook[j]];
                    let window = extent.unwrap_or(([h[0] - 20.0, h[1] - 20.0], [h[0] + 20.0, h[1] + 20.0]));
                    let aspect = self.frame_aspects[k].unwrap_or(f64::from(width / HEIGHT));
                    let area = shown_area(window.0, window.1, aspect);
                    let (lo, hi) = if water.is_some() { area } else { window };
                    if extent.is_some() || water.is_some() {
                        plot = plot.include_x(lo[0]).include_x(hi[0]).include_y(lo[1]).include_y(hi[1]);
                    }
                    if water.is_some() {
                        plot = plot.set_margin_fraction(egui::Vec2::ZERO);
                    }
                    let ink = ui.visuals().strong_text_color();
                    let scale = self.deformation_scale;
                    let mut seen_aspect = None;
                    plot.show_steady(ui, |p| {
                        seen_aspect = Some(frame_aspect(p, width / HEIGHT));
                        let wet = water.map(|w| draw_water(p, d, w, proj, area));
                        let mut drawn = draw(p, d, scale, proj, ink);
                        if proj == Projection::Side {
                            drawn.water = wet;
                            hook = Some(drawn);
                        }
                    });
                    self.frame_aspects[k] = seen_aspect;
                });
            }
        });
        self.drawn = hook.map(|h| (d.t, h));
        if water.is_none() {
            self.close_up = None;
        }
    }

    /// Play, pause, speed, deformation scale and the time line with the
    /// run's events.
    fn controls(&mut self, ui: &mut Ui, run: &Run, t: &mut Option<f64>, t_last: f64) {
        let mut now = t.unwrap_or(t_last).clamp(0.0, t_last);
        if self.playing {
            let tick = Instant::now();
            if let Some(last) = self.last_tick {
                now += self.speed * tick.duration_since(last).as_secs_f64();
            }
            self.last_tick = Some(tick);
            if now >= t_last {
                now = t_last;
                self.playing = false;
                self.last_tick = None;
            }
            *t = Some(now);
            ui.ctx().request_repaint();
        }
        ui.horizontal_wrapped(|ui| {
            let label = if self.playing { "Pause" } else { "Play" };
            if ui.button(label).clicked() {
                self.playing = !self.playing;
                self.last_tick = None;
                if self.playing && now >= t_last {
                    now = 0.0;
                    *t = Some(now);
                }
            }
            egui::ComboBox::from_label("speed").selected_text(format!("{}×", self.speed)).show_ui(ui, |ui| {
                for s in [0.1, 0.25, 0.5, 1.0, 2.0, 5.0] {
                    ui.selectable_value(&mut self.speed, s, format!("{s}×"));
                }
            });
            ui.separator();
            ui.label("deformation scale");
            ui.add(egui::Slider::new(&mut self.deformation_scale, 1.0..=1000.0).logarithmic(true))
                .on_hover_text("the flexible members' elastic deformation multiplied by this (1: true scale)");
            ui.separator();
            let mut edit = now;
            let r = ui.add(
                egui::DragValue::new(&mut edit)
                    .range(0.0..=t_last)
                    .speed(0.01)
                    .max_decimals(4)
                    .prefix("t = ")
                    .suffix(" s"),
            );
            if r.changed() {
                *t = Some(edit);
                now = edit;
            }
        });
        // The time line: a slider over the run with its events marked under it.
        let mut scrub = now;
        let width = ui.available_width().max(200.0);
        ui.spacing_mut().slider_width = width - 80.0;
        let r = ui.add(egui::Slider::new(&mut scrub, 0.0..=t_last).show_value(false).text("time line"));
        if r.changed() {
            *t = Some(scrub);
            self.playing = false;
        }
        let events = run.summary.as_ref().filter(|_| !run.is_running()).map(events).unwrap_or_default();
        let rail = r.rect.with_max_x(r.rect.left() + ui.spacing().slider_width);
        let (marks, _) = ui.allocate_exact_size(egui::vec2(width, 14.0), egui::Sense::hover());
        let painter = ui.painter_at(marks);
        let x_of = |t: f64| rail.left() + (t / t_last.max(1e-12)) as f32 * rail.width();
        for e in &events {
            let x = x_of(e.t);
            painter.line_segment(
                [egui::pos2(x, marks.top()), egui::pos2(x, marks.bottom())],
                Stroke::new(2.0, event_color(e.what)),
            );
        }
        let cursor_x = x_of(now);
        painter.line_segment(
            [egui::pos2(cursor_x, marks.top()), egui::pos2(cursor_x, marks.bottom())],
            Stroke::new(1.0, ui.visuals().text_color()),
        );
        if run.is_running() {
            ui.label("events: listed when the run ends (they come from its summary)");
        } else if events.is_empty() {
            ui.label("events: none");
        } else {
            ui.horizontal_wrapped(|ui| {
                ui.label("events:");
                for e in events.iter().take(40) {
                    let text = egui::RichText::new(format!("{} {:.3} s", e.what, e.t)).color(event_color(e.what));
                    if ui.link(text).on_hover_text("go to this time").clicked() {
                        *t = Some(e.t.min(t_last));
                        self.playing = false;
                    }
                }
                if events.len() > 40 {
                    ui.label(format!("… and {} more", events.len() - 40));
                }
            });
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The area a view shows has the view's aspect, holds the window and
    /// is centred on it.
    #[test]
    fn the_shown_area_holds_the_window_at_the_views_aspect() {
        for (lo, hi, want) in [([0.0, -30.0], [40.0, 60.0], 1.2), ([10.0, -5.0], [12.0, -1.0], 3.0)] {
            let (a, b) = shown_area(lo, hi, want);
            let aspect = (b[0] - a[0]) / (b[1] - a[1]);
            assert!((aspect - want).abs() < 1e-9, "{aspect}");
            assert!(a[0] < lo[0] && a[1] < lo[1] && b[0] > hi[0] && b[1] > hi[1], "{a:?} {b:?}");
            assert!((a[0] + b[0] - lo[0] - hi[0]).abs() < 1e-9 && (a[1] + b[1] - lo[1] - hi[1]).abs() < 1e-9);
        }
    }

    /// The sagging span, inclined or vertical, is as long as the chord
    /// plus the slack, to the parabola's small-sag approximation (a
    /// relative error ~ (d/L)², 2 % at d/L = 0.08) and the 24 chords that
    /// draw it; it ends at the span's ends.
    #[test]
    fn a_slack_span_takes_up_its_slack() {
        let spans: [(Point, Point); 2] = [([0.0, 0.0, 30.0], [20.0, 0.0, 10.0]), ([25.0, 0.0, 30.0], [25.0, 0.0, 2.0])];
        for (a, b) in spans {
            let chord = (0..3).map(|i| (b[i] - a[i]).powi(2)).sum::<f64>().sqrt();
            for slack in [0.01, 0.1, 0.5] {
                let pts = sagging_span(&a, &b, slack);
                assert_eq!(pts.first(), Some(&a));
                assert_eq!(pts.last(), Some(&b));
                let length: f64 =
                    pts.windows(2).map(|w| (0..3).map(|i| (w[1][i] - w[0][i]).powi(2)).sum::<f64>().sqrt()).sum();
                let excess = length - chord;
                assert!((excess - slack).abs() < 0.05 * slack, "slack {slack}: excess {excess}");
            }
            assert_eq!(sagging_span(&a, &b, 0.0), vec![a, b]);
        }
    }
}
