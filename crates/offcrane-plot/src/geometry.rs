//! The crane's geometry and frames as one figure ([`write_geometry`]): a
//! side elevation in the boom's plane (x–z of {0}) of a
//! [`Drawing`](offcrane::model::Drawing) of the library, drawn at equal
//! scale in x and z. The left view holds the whole crane, the load and the
//! deck under it; the right view enlarges the slewing part, where the
//! drums, the guide sheave, the shock absorber sheave, the boom foot pin
//! and the frames {2} and {4} lie within a few metres of each other. Each
//! part is named by a label in a column beside the crane with a leader
//! line to it; each frame of `docs/model.md` ({0}, {A}, {2}, {4}, {D})
//! is drawn at its origin with its x and z axes as arrows and a ⊗ for its
//! y axis, which points into the page. [`layout`] gives the two views'
//! extents and scales, e.g. to check that a drawing lies within them.

use std::path::{Path, PathBuf};

use image::ImageEncoder as _;
use offcrane::model::{Drawing, Point};
use offcrane::output::Staged;
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, VPos};
use plotters::style::RGBColor;

use crate::text::{self, Label, TextMode};
use crate::{
    backend_err, draw_axis_text, ensure_font, guarded, io_err, plan_axis, text_h, text_w, with_suffix, Axis, PlotError,
    AXIS, AXIS_LABEL_FONT, CAPTION_FONT, GRID, MARGIN, TEXT, TICK_FONT, TICK_GAP, TICK_MARK,
};

/// The files [`write_geometry`] writes for the stem `geometry`.
pub const GEOMETRY_OUTPUTS: [&str; 2] = ["geometry.png", "geometry.svg"];

/// Figure size, px.
const WIDTH: u32 = 1700;
const HEIGHT: u32 = 1000;
/// Band of the title and the line under it, px.
const TITLE_BAND: u32 = 66;
/// Width of the whole crane's view, px; the detail gets the rest.
const WHOLE_WIDTH: u32 = 880;
/// Labels of parts and frames.
const LABEL_FONT: f64 = 15.0;
/// Length of a frame's axis arrow, px.
const ARROW: f64 = 46.0;
/// Air between the data and the label columns or the frame, px.
const PAD: f64 = 34.0;

const STRUCTURE: RGBColor = RGBColor(150, 150, 165);
const A_FRAME: RGBColor = RGBColor(86, 180, 233);
const BOOM: RGBColor = RGBColor(230, 140, 20);
const HOIST: RGBColor = RGBColor(30, 30, 30);
const LUFFING: RGBColor = RGBColor(0, 90, 160);
const SHEAVE: RGBColor = RGBColor(170, 60, 190);
const HOOK: RGBColor = RGBColor(210, 170, 0);
const DECK: RGBColor = RGBColor(0, 158, 115);
const FRAME: RGBColor = RGBColor(20, 20, 20);
const LEADER: RGBColor = RGBColor(140, 140, 140);
const OUTLINE: RGBColor = RGBColor(100, 100, 100);

/// Member widths, px.
const PEDESTAL_W: f64 = 9.0;
const KING_W: f64 = 4.0;
const A_FRAME_W: f64 = 6.0;
const BOOM_W: f64 = 6.0;
const ROPE_W: f64 = 1.6;
const DECK_W: f64 = 3.0;

/// Half the length of the patch of deck drawn under the hook, m.
const DECK_HALF_LENGTH: f64 = 8.0;

/// One view of the figure: the rectangle of the x–z plane of {0} it shows,
/// m, and where it is drawn, px of the whole image. The scale is the same
/// in x and z.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct View {
    /// x range, m.
    pub x: (f64, f64),
    /// z range, m.
    pub z: (f64, f64),
    /// The plot's left, right, top and bottom edges, px of the image.
    pub pixels: (i32, i32, i32, i32),
}

impl View {
    /// Pixels per metre along x and along z (equal but for rounding).
    pub fn scale(&self) -> (f64, f64) {
        let (x0, x1, y0, y1) = self.pixels;
        (f64::from(x1 - x0) / (self.x.1 - self.x.0), f64::from(y1 - y0) / (self.z.1 - self.z.0))
    }

    /// Whether (x, z) lies in the view.
    pub fn contains(&self, x: f64, z: f64) -> bool {
        (self.x.0..=self.x.1).contains(&x) && (self.z.0..=self.z.1).contains(&z)
    }

    /// The image pixel of (x, z), m.
    pub fn pixel(&self, x: f64, z: f64) -> (f64, f64) {
        let (x0, _, y0, _) = self.pixels;
        let s = self.scale().0;
        (f64::from(x0) + (x - self.x.0) * s, f64::from(y0) + (self.z.1 - z) * s)
    }
}

/// The figure's two views ([`layout`]).
#[derive(Debug, Clone, PartialEq)]
pub struct Layout {
    /// The whole crane, its load and the deck under it.
    pub whole: View,
    /// The slewing part enlarged (outlined in the whole view).
    pub detail: View,
    /// The frames drawn, in {0} ([`frames`]).
    pub frames: Vec<FrameMark>,
    /// Image width and height, px.
    pub size: (u32, u32),
}

/// A frame as drawn: its name (`{0}`, or `{0} = {A}` for frames that
/// coincide), origin and x and z axes (unit vectors), in {0}.
#[derive(Debug, Clone, PartialEq)]
pub struct FrameMark {
    /// The name(s), e.g. `{4}`.
    pub name: String,
    /// Origin, m.
    pub origin: Point,
    /// Unit x axis.
    pub x: Point,
    /// Unit z axis.
    pub z: Point,
}

fn sub(a: &Point, b: &Point) -> Point {
    std::array::from_fn(|i| a[i] - b[i])
}

fn dot(a: &Point, b: &Point) -> f64 {
    (0..3).map(|i| a[i] * b[i]).sum()
}

fn unit(v: Point) -> Option<Point> {
    let n = dot(&v, &v).sqrt();
    (n > 0.0 && n.is_finite()).then(|| v.map(|c| c / n))
}

fn bad(part: &str, reason: impl Into<String>) -> PlotError {
    PlotError::InvalidDrawing { part: part.to_string(), reason: reason.into() }
}

/// Checks that `d` is a drawing of a crane as [`CraneModel::drawing`]
/// makes them: every point finite, each member and rope path with its
/// points.
///
/// [`CraneModel::drawing`]: offcrane::model::CraneModel::drawing
fn check(d: &Drawing) -> Result<(), PlotError> {
    for (which, s) in [("", &d.structure), ("undeformed ", &d.undeformed)] {
        let lines: [(&str, &[Point], usize); 5] = [
            ("pedestal", &s.pedestal, 2),
            ("A-frame", &s.a_frame, 2),
            ("boom", &s.boom, 2),
            ("hoist rope path", &s.hoist_path, 6),
            ("luffing rope path", &s.luffing_path, 3),
        ];
        for (part, pts, need) in lines {
            let part = format!("{which}{part}");
            let exact = part.ends_with("path");
            if pts.len() < need || (exact && pts.len() != need) {
                return Err(bad(
                    &part,
                    format!(
                        "has {} points, {} {need} are needed",
                        pts.len(),
                        if exact { "exactly" } else { "at least" }
                    ),
                ));
            }
            if pts.iter().flatten().any(|c| !c.is_finite()) {
                return Err(bad(&part, "holds a coordinate that is not a finite number"));
            }
        }
        for (part, pts) in [("king", &s.king[..]), ("tip sheave", &[s.tip][..]), ("shock absorber sheave", &[s.sheave])]
        {
            if pts.iter().flatten().any(|c| !c.is_finite()) {
                return Err(bad(&format!("{which}{part}"), "holds a coordinate that is not a finite number"));
            }
        }
        if unit(sub(&s.boom[s.boom.len() - 1], &s.boom[0])).is_none() {
            return Err(bad(&format!("{which}boom"), "has zero length"));
        }
        if unit(sub(&s.pedestal[s.pedestal.len() - 1], &s.pedestal[0])).is_none() {
            return Err(bad(&format!("{which}pedestal"), "has zero height"));
        }
    }
    let others = [("hook", d.hook), ("deck point", d.deck_point), ("deck origin", d.deck_origin)];
    for (part, p) in others.iter().chain([("resting point", d.resting_point)].iter()) {
        if p.iter().any(|c| !c.is_finite()) {
            return Err(bad(part, "holds a coordinate that is not a finite number"));
        }
    }
    if d.deck_axes.iter().any(|a| unit(*a).is_none()) {
        return Err(bad("deck axes", "must be finite vectors of non-zero length"));
    }
    let far = d.points().chain(others.iter().map(|(_, p)| p)).flatten().fold(0.0f64, |m, c| m.max(c.abs()));
    if far > 1e6 {
        return Err(bad("crane", format!("reaches {far:e} m from the origin of {{0}}; at most 1e6 m can be drawn")));
    }
    Ok(())
}

/// The frames of `docs/model.md` in `d`: {0}; {A} at the pedestal foot;
/// {2} at the slew bearing; {4} at the boom foot pin, x along the boom;
/// {D} at the landing spot. {2}, {4} and {A} are taken from the
/// undeformed structure: z of {2} along the pedestal, x of {4} along the
/// boom, x of {2} the boom's direction made square to z of {2} (y of {4}
/// is y of {2}). {A}'s axes are {2}'s, which holds while the slew angle is
/// zero, as it is at t = 0 of every case. Frames with the same origin
/// and axes are one mark named by both, e.g. `{0} = {A}`.
pub fn frames(d: &Drawing) -> Result<Vec<FrameMark>, PlotError> {
    check(d)?;
    let u = &d.undeformed;
    let foot = u.pedestal[0];
    let z2 = unit(sub(&u.pedestal[u.pedestal.len() - 1], &foot)).ok_or_else(|| bad("pedestal", "has zero height"))?;
    let x4 = unit(sub(&u.boom[u.boom.len() - 1], &u.boom[0])).ok_or_else(|| bad("boom", "has zero length"))?;
    let along = dot(&x4, &z2);
    let x2 = unit(std::array::from_fn(|i| x4[i] - along * z2[i]))
        .ok_or_else(|| bad("boom", "stands along the pedestal's axis"))?;
    let z4 = unit(std::array::from_fn(|i| z2[i] - along * x4[i]))
        .ok_or_else(|| bad("boom", "stands along the pedestal's axis"))?;
    let marks = [
        FrameMark { name: "{0}".into(), origin: [0.0; 3], x: [1.0, 0.0, 0.0], z: [0.0, 0.0, 1.0] },
        FrameMark { name: "{A}".into(), origin: foot, x: x2, z: z2 },
        FrameMark { name: "{2}".into(), origin: u.king[0], x: x2, z: z2 },
        FrameMark { name: "{4}".into(), origin: u.boom[0], x: x4, z: z4 },
        FrameMark {
            name: "{D}".into(),
            origin: d.deck_origin,
            x: unit(d.deck_axes[0]).unwrap_or([1.0, 0.0, 0.0]),
            z: unit(d.deck_axes[2]).unwrap_or([0.0, 0.0, 1.0]),
        },
    ];
    let same = |a: &Point, b: &Point, tol: f64| (0..3).all(|i| (a[i] - b[i]).abs() <= tol);
    let mut out: Vec<FrameMark> = Vec::new();
    for m in marks {
        let size = m.origin.iter().fold(1.0f64, |s, c| s.max(c.abs()));
        if let Some(prev) = out
            .iter_mut()
            .find(|p| same(&p.origin, &m.origin, 1e-9 * size) && same(&p.x, &m.x, 1e-9) && same(&p.z, &m.z, 1e-9))
        {
            prev.name = format!("{} = {}", prev.name, m.name);
        } else {
            out.push(m);
        }
    }
    Ok(out)
}

/// The deck under the hook as drawn: a line through the origin of {D}
/// along its x axis, ±8 m about the resting point.
fn deck_line(d: &Drawing) -> [Point; 2] {
    let [ex, ey, _] = d.deck_axes;
    let (o, r) = (d.deck_origin, d.resting_point);
    let at = |dx: f64| -> Point { std::array::from_fn(|i| o[i] + ex[i] * (r[0] + dx) + ey[i] * r[1]) };
    [at(-DECK_HALF_LENGTH), at(DECK_HALF_LENGTH)]
}

/// The points the detail view must show: the slewing part, the drums,
/// the guide and shock absorber sheaves, the feet of the A-frame and the
/// boom.
fn detail_points(d: &Drawing) -> Vec<Point> {
    let s = &d.structure;
    let mut pts: Vec<Point> = s.king.to_vec();
    pts.extend_from_slice(&s.hoist_path[..3]);
    pts.push(s.luffing_path[0]);
    pts.push(s.a_frame[0]);
    pts.push(s.boom[0]);
    pts.push(s.pedestal[s.pedestal.len() - 1]);
    pts
}

/// (x min, x max, z min, z max) of `pts`.
fn bounds<'a>(pts: impl IntoIterator<Item = &'a Point>) -> (f64, f64, f64, f64) {
    pts.into_iter().fold((f64::INFINITY, f64::NEG_INFINITY, f64::INFINITY, f64::NEG_INFINITY), |b, p| {
        (b.0.min(p[0]), b.1.max(p[0]), b.2.min(p[2]), b.3.max(p[2]))
    })
}

/// A label of a part: its text, the point it names (x, z in {0}) and the
/// side of the view its column is on.
#[derive(Debug, Clone)]
struct Callout {
    text: String,
    at: (f64, f64),
    right: bool,
}

fn xz(p: &Point) -> (f64, f64) {
    (p[0], p[2])
}

fn mid(a: &Point, b: &Point, f: f64) -> (f64, f64) {
    (a[0] + f * (b[0] - a[0]), a[2] + f * (b[2] - a[2]))
}

fn falls(f: &[f64]) -> String {
    match f.last() {
        Some(&1.0) => "1 fall".to_string(),
        Some(&n) => format!("{n} falls"),
        None => "falls".to_string(),
    }
}

/// The labels of the whole crane's view.
fn whole_callouts(d: &Drawing) -> Vec<Callout> {
    let s = &d.structure;
    let l = |text: &str, at: (f64, f64)| Callout { text: text.to_string(), at, right: false };
    let r = |text: String, at: (f64, f64)| Callout { text, at, right: true };
    let apex = s.a_frame[s.a_frame.len() - 1];
    let (hp, lp) = (&s.hoist_path, &s.luffing_path);
    let deck = deck_line(d);
    let mut c = vec![
        l("A-frame apex sheave", xz(&apex)),
        l("A-frame (member 3)", mid(&s.a_frame[0], &apex, 0.55)),
        l("pedestal (member 1)", mid(&s.pedestal[0], &s.pedestal[s.pedestal.len() - 1], 0.5)),
        r("tip sheave".into(), xz(&s.tip)),
        r("bridle point".into(), xz(&lp[2])),
        r(format!("luffing rope, {}", falls(&d.luffing.falls)), mid(&lp[1], &lp[2], 0.5)),
        r("boom (member 4)".into(), mid(&s.boom[0], &s.boom[s.boom.len() - 1], 0.4)),
        r(format!("hoist rope, {}", falls(&d.hoist.falls)), mid(&hp[4], &hp[5], 0.5)),
        l("supply vessel's deck", xz(&deck[0])),
    ];
    let apart = (0..3).map(|i| (d.hook[i] - d.deck_point[i]).powi(2)).sum::<f64>().sqrt();
    if apart < 0.3 {
        c.push(r("hook and load on the deck".into(), xz(&d.hook)));
    } else {
        c.push(r("hook and load".into(), xz(&d.hook)));
        c.push(r("deck point under the hook".into(), xz(&d.deck_point)));
    }
    c
}

/// The labels of the detail view.
fn detail_callouts(d: &Drawing) -> Vec<Callout> {
    let s = &d.structure;
    let l = |text: &str, p: &Point| Callout { text: text.to_string(), at: xz(p), right: false };
    let r = |text: String, at: (f64, f64)| Callout { text, at, right: true };
    let k = &s.king;
    let centre = ((k[0][0] + k[1][0] + k[2][0]) / 3.0, (k[0][2] + k[1][2] + k[2][2]) / 3.0);
    vec![
        l("hoist rope drum", &s.hoist_path[0]),
        l("luffing rope drum", &s.luffing_path[0]),
        l("A-frame foot", &s.a_frame[0]),
        l("slew bearing", &s.pedestal[s.pedestal.len() - 1]),
        r("guide sheave G".into(), xz(&s.hoist_path[1])),
        r("shock absorber sheave".into(), xz(&s.hoist_path[2])),
        r("boom foot pin".into(), xz(&s.boom[0])),
        r("king (member 2)".into(), centre),
    ]
}

/// Rows for labels that want to sit at `desired` (px, increasing): as
/// close to them as they can be with `row` px from one to the next,
/// within `range` as long as they fit in it.
fn spread(desired: &[f64], row: f64, (top, bottom): (f64, f64)) -> Vec<f64> {
    let mut ys: Vec<f64> = desired.iter().map(|y| y.clamp(top, bottom)).collect();
    for i in 1..ys.len() {
        ys[i] = ys[i].max(ys[i - 1] + row);
    }
    if let Some(last) = ys.last_mut() {
        *last = last.min(bottom.max(top + row * (desired.len() - 1) as f64));
    }
    for i in (0..ys.len().saturating_sub(1)).rev() {
        ys[i] = ys[i].min(ys[i + 1] - row);
    }
    ys
}

/// Width of the widest label of each side, px.
fn columns(c: &[Callout]) -> (f64, f64) {
    let w = |right: bool| {
        c.iter().filter(|c| c.right == right).map(|c| text::width(&c.text, LABEL_FONT)).fold(0.0, f64::max)
    };
    (w(false), w(true))
}

/// The plot rectangle of a cell `(x, y, w, h)` of the image, px: room for
/// a caption above and the ticks and axis labels left and below.
fn plot_rect((cx, cy, cw, ch): Cell) -> (i32, i32, i32, i32) {
    let caption_h = text_h(CAPTION_FONT) + 8;
    let x_area = TICK_MARK + TICK_GAP + text_h(TICK_FONT) + 8 + text_h(AXIS_LABEL_FONT) + 4;
    let y_area = TICK_MARK + TICK_GAP + text_w("-1000", TICK_FONT) + 8 + text_h(AXIS_LABEL_FONT) + 2;
    let x0 = cx + (MARGIN + y_area) as i32;
    let x1 = cx + cw as i32 - 22;
    let y0 = cy + (MARGIN + caption_h) as i32;
    let y1 = cy + ch as i32 - (MARGIN + x_area) as i32;
    (x0, x1, y0, y1)
}

/// The view of the data `b` (x min, x max, z min, z max) in the plot
/// rectangle `rect`, at the largest scale equal in x and z that keeps
/// `left` and `right` px free beside the data for the labels.
fn fit(b: (f64, f64, f64, f64), rect: (i32, i32, i32, i32), (left, right): (f64, f64)) -> View {
    let (x0, x1, y0, y1) = rect;
    let (w, h) = (f64::from(x1 - x0), f64::from(y1 - y0));
    let avail_w = (w - left - right - 2.0 * PAD).max(w / 4.0);
    let avail_h = h - 2.0 * PAD;
    let span_x = (b.1 - b.0).max(1e-3);
    let span_z = (b.3 - b.2).max(1e-3);
    let s = (avail_w / span_x).min(avail_h / span_z);
    let (cx, cz) = (0.5 * (b.0 + b.1), 0.5 * (b.2 + b.3));
    // The data's centre at the middle of the room the labels leave.
    let centre_px = left + PAD + avail_w / 2.0;
    let x_lo = cx - centre_px / s;
    let z_hi = cz + h / 2.0 / s;
    View { x: (x_lo, x_lo + w / s), z: (z_hi - h / s, z_hi), pixels: rect }
}

/// A cell of the image: left, top, width, height, px.
type Cell = (i32, i32, u32, u32);

/// The cells of the whole view and of the detail.
fn cells() -> (Cell, Cell) {
    (
        (0, TITLE_BAND as i32, WHOLE_WIDTH, HEIGHT - TITLE_BAND),
        (WHOLE_WIDTH as i32, TITLE_BAND as i32, WIDTH - WHOLE_WIDTH, HEIGHT - TITLE_BAND),
    )
}

/// The views of `d` in the figure: the whole crane (left) and the slewing
/// part enlarged (right), each at one scale in x and z, with room for
/// the labels; and the frames drawn. An error names the part of `d` that
/// cannot be drawn (too few points, a coordinate that is not finite).
pub fn layout(d: &Drawing) -> Result<Layout, PlotError> {
    let frames = frames(d)?;
    let (whole_cell, detail_cell) = cells();
    let deck = deck_line(d);
    let origin = [0.0; 3];
    let whole_b = bounds(d.points().chain(&deck).chain([&origin, &d.deck_origin]));
    let whole = fit(whole_b, plot_rect(whole_cell), columns(&whole_callouts(d)));
    let pts = detail_points(d);
    let b = bounds(&pts);
    let m = 0.12 * (b.1 - b.0).max(b.3 - b.2) + 0.5;
    let detail = fit((b.0 - m, b.1 + m, b.2 - m, b.3 + m), plot_rect(detail_cell), columns(&detail_callouts(d)));
    Ok(Layout { whole, detail, frames, size: (WIDTH, HEIGHT) })
}

// ---------------------------------------------------------------------------
// Drawing
// ---------------------------------------------------------------------------

/// The segment a–b cut to the rectangle `r` (Liang–Barsky), px.
fn clip(a: (f64, f64), b: (f64, f64), r: (f64, f64, f64, f64)) -> Option<((f64, f64), (f64, f64))> {
    let (dx, dy) = (b.0 - a.0, b.1 - a.1);
    let (mut t0, mut t1) = (0.0f64, 1.0f64);
    for (p, q) in [(-dx, a.0 - r.0), (dx, r.1 - a.0), (-dy, a.1 - r.2), (dy, r.3 - a.1)] {
        if p == 0.0 {
            if q < 0.0 {
                return None;
            }
        } else {
            let t = q / p;
            if p < 0.0 {
                t0 = t0.max(t);
            } else {
                t1 = t1.min(t);
            }
        }
    }
    (t0 <= t1).then_some(((a.0 + t0 * dx, a.1 + t0 * dy), (a.0 + t1 * dx, a.1 + t1 * dy)))
}

fn px(p: (f64, f64)) -> (i32, i32) {
    (p.0.round() as i32, p.1.round() as i32)
}

/// Where a view draws, with its clip rectangle.
struct Canvas<'a, DB: DrawingBackend> {
    root: &'a DrawingArea<DB, Shift>,
    view: View,
    /// The view's cell of the image: left, top, width, height, px.
    cell: Cell,
    mode: TextMode,
}

impl<DB: DrawingBackend> Canvas<'_, DB> {
    fn clip_rect(&self) -> (f64, f64, f64, f64) {
        let (x0, x1, y0, y1) = self.view.pixels;
        (f64::from(x0), f64::from(x1), f64::from(y0), f64::from(y1))
    }

    fn to_px(&self, p: &Point) -> (f64, f64) {
        self.view.pixel(p[0], p[2])
    }

    /// A polyline of `width` px through `pts` (in {0}), clipped to the
    /// view: a filled quadrilateral per segment and a disc at each joint
    /// (plotters 0.3.7 drops wide vertical lines).
    fn line(&self, pts: &[Point], width: f64, colour: RGBColor) -> Result<(), PlotError> {
        let r = self.clip_rect();
        let inside = |p: (f64, f64)| p.0 >= r.0 && p.0 <= r.1 && p.1 >= r.2 && p.1 <= r.3;
        for w in pts.windows(2) {
            let Some((a, b)) = clip(self.to_px(&w[0]), self.to_px(&w[1]), r) else { continue };
            self.segment(a, b, width, colour)?;
            for p in [a, b] {
                if width > 2.0 && inside(p) {
                    let c = Circle::new(px(p), (width / 2.0).round() as u32, colour.filled());
                    self.root.draw(&c).map_err(backend_err)?;
                }
            }
        }
        Ok(())
    }

    /// One straight piece of `width` px between two pixels.
    fn segment(&self, a: (f64, f64), b: (f64, f64), width: f64, colour: RGBColor) -> Result<(), PlotError> {
        let (dx, dy) = (b.0 - a.0, b.1 - a.1);
        let len = (dx * dx + dy * dy).sqrt();
        if len < 0.5 {
            return Ok(());
        }
        if width <= 1.0 {
            let path = PathElement::new(vec![px(a), px(b)], colour.stroke_width(1));
            return self.root.draw(&path).map_err(backend_err);
        }
        let (nx, ny) = (-dy / len * width / 2.0, dx / len * width / 2.0);
        let quad = vec![
            px((a.0 + nx, a.1 + ny)),
            px((b.0 + nx, b.1 + ny)),
            px((b.0 - nx, b.1 - ny)),
            px((a.0 - nx, a.1 - ny)),
        ];
        self.root.draw(&Polygon::new(quad, colour.filled())).map_err(backend_err)
    }

    fn dot(&self, p: &Point, radius: u32, colour: RGBColor) -> Result<(), PlotError> {
        let q = self.to_px(p);
        if !self.view.contains(p[0], p[2]) {
            return Ok(());
        }
        self.root.draw(&Circle::new(px(q), radius, colour.filled())).map_err(backend_err)?;
        self.root.draw(&Circle::new(px(q), radius, RGBColor(40, 40, 40).stroke_width(1))).map_err(backend_err)
    }

    fn square(&self, p: &Point, half: i32, colour: RGBColor) -> Result<(), PlotError> {
        if !self.view.contains(p[0], p[2]) {
            return Ok(());
        }
        let (x, y) = px(self.to_px(p));
        let corners = [(x - half, y - half), (x + half, y + half)];
        self.root.draw(&Rectangle::new(corners, colour.filled())).map_err(backend_err)?;
        self.root.draw(&Rectangle::new(corners, RGBColor(60, 60, 60).stroke_width(1))).map_err(backend_err)
    }

    fn text(&self, s: &str, at: (f64, f64), h: HPos, v: VPos, colour: RGBColor) -> Result<(), PlotError> {
        // On a light ground, readable over the lines it lies on.
        let (w, ht) = (text::width(s, LABEL_FONT), text::height(LABEL_FONT));
        let left = match h {
            HPos::Left => at.0,
            HPos::Center => at.0 - w / 2.0,
            HPos::Right => at.0 - w,
        };
        let top = match v {
            VPos::Top => at.1,
            VPos::Center => at.1 - ht / 2.0,
            VPos::Bottom => at.1 - ht,
        };
        let ground = [px((left - 2.0, top - 1.0)), px((left + w + 2.0, top + ht + 1.0))];
        self.root.draw(&Rectangle::new(ground, WHITE.mix(0.8).filled())).map_err(backend_err)?;
        let mut l = Label::new(s, LABEL_FONT, h, v);
        l.color = colour;
        text::draw(self.root, &l, px(at), self.mode)
    }

    /// The ⊗ of a y axis pointing into the page, centred on `c` px.
    fn y_into_page(&self, c: (f64, f64)) -> Result<(), PlotError> {
        let (x, y) = px(c);
        self.root.draw(&Circle::new((x, y), 6, WHITE.filled())).map_err(backend_err)?;
        self.root.draw(&Circle::new((x, y), 6, FRAME.stroke_width(1))).map_err(backend_err)?;
        for (a, b) in [((x - 4, y - 4), (x + 4, y + 4)), ((x - 4, y + 4), (x + 4, y - 4))] {
            self.root.draw(&PathElement::new(vec![a, b], FRAME.stroke_width(1))).map_err(backend_err)?;
        }
        Ok(())
    }

    /// An arrow from `a` to `b` px, two px wide with a filled head.
    fn arrow(&self, a: (f64, f64), b: (f64, f64)) -> Result<(), PlotError> {
        let (dx, dy) = (b.0 - a.0, b.1 - a.1);
        let len = (dx * dx + dy * dy).sqrt();
        let (ux, uy) = (dx / len, dy / len);
        let base = (b.0 - 10.0 * ux, b.1 - 10.0 * uy);
        self.segment(a, base, 2.0, FRAME)?;
        let head = vec![px(b), px((base.0 - 4.5 * uy, base.1 + 4.5 * ux)), px((base.0 + 4.5 * uy, base.1 - 4.5 * ux))];
        self.root.draw(&Polygon::new(head, FRAME.filled())).map_err(backend_err)
    }

    /// A frame: its x and z axes as arrows with their letters, a ⊗ for
    /// its y axis at the origin, and its name beside the origin, away
    /// from the arrows. Nothing when the origin is outside the view.
    fn frame(&self, f: &FrameMark) -> Result<(), PlotError> {
        if !self.view.contains(f.origin[0], f.origin[2]) {
            return Ok(());
        }
        let o = self.to_px(&f.origin);
        let mut away = (0.0, 0.0);
        for (axis, letter) in [(&f.x, "x"), (&f.z, "z")] {
            // The axis in the page: (x, −z) in pixels.
            let (ax, ay) = (axis[0], -axis[2]);
            let n = (ax * ax + ay * ay).sqrt();
            if n < 0.3 {
                continue;
            }
            let (ux, uy) = (ax / n, ay / n);
            away = (away.0 - ux, away.1 - uy);
            self.arrow(o, (o.0 + ARROW * ux, o.1 + ARROW * uy))?;
            let at = (o.0 + (ARROW + 9.0) * ux, o.1 + (ARROW + 9.0) * uy);
            self.text(letter, at, HPos::Center, VPos::Center, FRAME)?;
        }
        self.y_into_page(o)?;
        let n = (away.0 * away.0 + away.1 * away.1).sqrt().max(1e-9);
        let (ux, uy) = (away.0 / n, away.1 / n);
        let at = (o.0 + 12.0 * ux, o.1 + 12.0 * uy);
        let h = if ux < -0.3 {
            HPos::Right
        } else if ux > 0.3 {
            HPos::Left
        } else {
            HPos::Center
        };
        let v = if uy > 0.3 {
            VPos::Top
        } else if uy < -0.3 {
            VPos::Bottom
        } else {
            VPos::Center
        };
        self.text(&f.name, at, h, v, FRAME)
    }

    /// The labels in their columns, spread so that no two overlap, each
    /// with a leader to its point.
    fn callouts(&self, c: &[Callout]) -> Result<(), PlotError> {
        let (x0, x1, y0, y1) = self.clip_rect();
        let row = text::height(LABEL_FONT) + 5.0;
        let (left_w, right_w) = columns(c);
        for right in [false, true] {
            let mut side: Vec<(&Callout, f64)> = c
                .iter()
                .filter(|k| k.right == right && self.view.contains(k.at.0, k.at.1))
                .map(|k| (k, self.view.pixel(k.at.0, k.at.1).1))
                .collect();
            side.sort_by(|a, b| a.1.total_cmp(&b.1));
            let desired: Vec<f64> = side.iter().map(|s| s.1).collect();
            let ys = spread(&desired, row, (y0 + row, y1 - row));
            for ((k, _), y) in side.iter().zip(ys) {
                let w = text::width(&k.text, LABEL_FONT);
                let (tx, end, column) = if right {
                    (x1 - 6.0, x1 - 10.0 - w, x1 - 10.0 - right_w)
                } else {
                    (x0 + 6.0, x0 + 10.0 + w, x0 + 10.0 + left_w)
                };
                let h = if right { HPos::Right } else { HPos::Left };
                self.text(&k.text, (tx, y), h, VPos::Center, TEXT)?;
                let at = self.view.pixel(k.at.0, k.at.1);
                let bend = (column + if right { -6.0 } else { 6.0 }, y);
                self.segment((end, y), bend, 1.0, LEADER)?;
                self.segment(bend, at, 1.0, LEADER)?;
                self.root.draw(&Circle::new(px(at), 2, LEADER.filled())).map_err(backend_err)?;
            }
        }
        Ok(())
    }

    /// The grid, the frame, the ticks and their labels, the caption and the
    /// axis labels.
    fn axes(&self, caption: &str, grid: bool) -> Result<(Axis, Axis), PlotError> {
        let v = self.view;
        let (x0, x1, y0, y1) = v.pixels;
        let x_axis = plan_axis(v.x.0, v.x.1, 0.0, ((x1 - x0) / 70).max(2) as usize)?;
        let z_axis = plan_axis(v.z.0, v.z.1, 0.0, ((y1 - y0) / 45).max(2) as usize)?;
        if grid {
            for &t in &x_axis.ticks {
                let (u, _) = px(v.pixel(t, v.z.0));
                self.root.draw(&PathElement::new(vec![(u, y0), (u, y1)], GRID.stroke_width(1))).map_err(backend_err)?;
            }
            for &t in &z_axis.ticks {
                let (_, w) = px(v.pixel(v.x.0, t));
                self.root.draw(&PathElement::new(vec![(x0, w), (x1, w)], GRID.stroke_width(1))).map_err(backend_err)?;
            }
        }
        let tick = TICK_MARK as i32;
        for &t in &x_axis.ticks {
            let (u, _) = px(v.pixel(t, v.z.0));
            self.root
                .draw(&PathElement::new(vec![(u, y1), (u, y1 + tick)], AXIS.stroke_width(1)))
                .map_err(backend_err)?;
        }
        for &t in &z_axis.ticks {
            let (_, w) = px(v.pixel(v.x.0, t));
            self.root
                .draw(&PathElement::new(vec![(x0 - tick, w), (x0, w)], AXIS.stroke_width(1)))
                .map_err(backend_err)?;
        }
        // The caption and the axis labels are placed in the view's cell.
        let (cx, cy, cw, ch) = self.cell;
        let cell = self.root.clone().shrink((cx, cy), (cw, ch));
        let to_cell = |x: f64, z: f64| {
            let (u, w) = px(v.pixel(x, z));
            (u - cx, w - cy)
        };
        draw_axis_text(
            &cell,
            (caption, "x in {0}, m", "z in {0}, m"),
            (&x_axis, &z_axis),
            (x0 - cx, x1 - cx, y0 - cy, y1 - cy),
            &to_cell,
            self.mode,
        )?;
        Ok((x_axis, z_axis))
    }

    fn border(&self) -> Result<(), PlotError> {
        let (x0, x1, y0, y1) = self.view.pixels;
        self.root.draw(&Rectangle::new([(x0, y0), (x1, y1)], AXIS.stroke_width(1))).map_err(backend_err)
    }

    /// The crane, its ropes, sheaves, hook, load and deck.
    fn crane(&self, d: &Drawing) -> Result<(), PlotError> {
        let s = &d.structure;
        self.line(&deck_line(d), DECK_W, DECK)?;
        self.line(&s.pedestal, PEDESTAL_W, STRUCTURE)?;
        let king = [s.king[0], s.king[1], s.king[2], s.king[0]];
        self.line(&king, KING_W, STRUCTURE)?;
        self.line(&s.a_frame, A_FRAME_W, A_FRAME)?;
        self.line(&s.boom, BOOM_W, BOOM)?;
        self.line(&s.luffing_path, ROPE_W, LUFFING)?;
        self.line(&s.hoist_path, ROPE_W, HOIST)?;
        for p in [&s.luffing_path[0], &s.hoist_path[0]] {
            self.dot(p, 5, RGBColor(90, 90, 90))?;
        }
        self.dot(&s.a_frame[s.a_frame.len() - 1], 4, LUFFING)?;
        self.dot(&s.hoist_path[1], 4, SHEAVE)?;
        self.dot(&s.sheave, 5, SHEAVE)?;
        self.dot(&s.tip, 4, HOIST)?;
        self.dot(&d.deck_point, 3, DECK)?;
        self.square(&d.hook, 6, HOOK)
    }
}

/// The title band: the title and, under it, what the views show.
fn title_band<DB: DrawingBackend>(root: &DrawingArea<DB, Shift>, title: &str, mode: TextMode) -> Result<(), PlotError> {
    let size = crate::fit_size(title, 22.0, WIDTH - 16);
    text::draw(root, &Label::new(title, size, HPos::Center, VPos::Center), (WIDTH as i32 / 2, 20), mode)?;
    let note = "side elevation in the boom's plane (x–z of {0}), one scale in x and z; arrows: a frame's x and z axes;";
    let note2 = "its y axis points into the page";
    let w = text::width(note, LABEL_FONT) + text::width(note2, LABEL_FONT) + 30.0;
    let x = (f64::from(WIDTH) - w) / 2.0;
    let y = 47;
    text::draw(root, &Label::new(note, LABEL_FONT, HPos::Left, VPos::Center), (x as i32, y), mode)?;
    let c = (x + text::width(note, LABEL_FONT) + 14.0).round() as i32;
    root.draw(&Circle::new((c, y), 6, FRAME.stroke_width(1))).map_err(backend_err)?;
    for (a, b) in [((c - 4, y - 4), (c + 4, y + 4)), ((c - 4, y + 4), (c + 4, y - 4))] {
        root.draw(&PathElement::new(vec![a, b], FRAME.stroke_width(1))).map_err(backend_err)?;
    }
    text::draw(root, &Label::new(note2, LABEL_FONT, HPos::Left, VPos::Center), (c + 10, y), mode)
}

fn draw<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    d: &Drawing,
    lay: &Layout,
    title: &str,
    mode: TextMode,
) -> Result<(), PlotError> {
    root.fill(&WHITE).map_err(backend_err)?;
    title_band(root, title, mode)?;
    let (whole_cell, detail_cell) = cells();
    let whole = Canvas { root, view: lay.whole, cell: whole_cell, mode };
    whole.axes("the whole crane, its load and the deck", true)?;
    // The detail's rectangle, labelled in the left column.
    let dv = lay.detail;
    let (a, b) = (whole.view.pixel(dv.x.0, dv.z.1), whole.view.pixel(dv.x.1, dv.z.0));
    whole.crane(d)?;
    // Dashed, so that it is not taken for a leader.
    let corners = [a, (b.0, a.1), b, (a.0, b.1), a];
    for w in corners.windows(2) {
        let (dx, dy) = (w[1].0 - w[0].0, w[1].1 - w[0].1);
        let len = (dx * dx + dy * dy).sqrt();
        let mut t = 0.0;
        while t < len {
            let e = (t + 6.0).min(len);
            let at = |u: f64| (w[0].0 + dx * u / len, w[0].1 + dy * u / len);
            whole.segment(at(t), at(e), 1.0, OUTLINE)?;
            t += 10.0;
        }
    }
    whole.text("detail", (a.0 + 4.0, a.1 + 3.0), HPos::Left, VPos::Top, OUTLINE)?;
    for f in lay.frames.iter().filter(|f| !f.name.contains("{2}") && !f.name.contains("{4}")) {
        whole.frame(f)?;
    }
    whole.callouts(&whole_callouts(d))?;
    whole.border()?;

    let detail = Canvas { root, view: lay.detail, cell: detail_cell, mode };
    detail.axes("detail (the dashed rectangle on the left): the slewing part, frames {2} and {4}", true)?;
    detail.crane(d)?;
    for f in lay.frames.iter().filter(|f| f.name.contains("{2}") || f.name.contains("{4}")) {
        detail.frame(f)?;
    }
    detail.callouts(&detail_callouts(d))?;
    detail.border()
}

/// Writes `<stem>.png` and `<stem>.svg`: the side elevation of `d` under
/// `title` ([the module](self)). Both are drawn in memory and written
/// whole through a temporary file and a rename ([`offcrane::output`]).
/// A drawing that cannot be drawn gives [`PlotError::InvalidDrawing`]
/// naming its part, before anything is written.
pub fn write_geometry(d: &Drawing, title: &str, stem: &Path) -> Result<(PathBuf, PathBuf), PlotError> {
    let lay = layout(d)?;
    ensure_font()?;
    let png = with_suffix(stem, ".png");
    let svg = with_suffix(stem, ".svg");
    if let Some(dir) = stem.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir).map_err(|e| io_err(dir, e))?;
    }
    let size = lay.size;
    let mut svg_text = String::new();
    guarded(|| {
        let root = SVGBackend::with_string(&mut svg_text, size).into_drawing_area();
        draw(&root, d, &lay, title, TextMode::Native)?;
        root.present().map_err(backend_err)
    })?;
    let mut pixels = vec![0u8; size.0 as usize * size.1 as usize * 3];
    guarded(|| {
        let root = BitMapBackend::with_buffer(&mut pixels, size).into_drawing_area();
        let mode = if text::per_glyph_available() { TextMode::PerGlyph } else { TextMode::Native };
        draw(&root, d, &lay, title, mode)?;
        root.present().map_err(backend_err)
    })?;
    let mut png_bytes = Vec::new();
    image::codecs::png::PngEncoder::new(&mut png_bytes)
        .write_image(&pixels, size.0, size.1, image::ColorType::Rgb8)
        .map_err(|e| PlotError::Backend(format!("PNG encoding failed: {e}")))?;
    drop(pixels);
    let staged_svg = Staged::bytes(&svg, svg_text.as_bytes())?;
    let staged_png = Staged::bytes(&png, &png_bytes)?;
    staged_svg.commit()?;
    staged_png.commit()?;
    Ok((png, svg))
}

#[cfg(test)]
mod tests;
