//! Heat-map panels: a table of coloured cells over two axes (e.g. an
//! operability table over peak period Tp and significant wave height Hs),
//! with optional text in each cell and a colour bar.
//!
//! Validation ([`prepare`]), cell edges ([`cell_edges`]), the colour scales
//! ([`Prepared::colour`]) and the drawing ([`draw`]) live here; the public
//! types ([`Heatmap`], [`ColourScale`]) are re-exported from the crate root.

use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, VPos};
use plotters::style::RGBColor;

use crate::text::{self, Label, TextMode};
use crate::{
    backend_err, fit_size, plan_axis, text_h, text_w, Axis, PlotError, TickAxis, TickFormat, AXIS, AXIS_LABEL_FONT,
    CAPTION_FONT, GRID, MARGIN, TICK_FONT, TICK_GAP, TICK_MARK,
};

/// A heat-map panel: cells over `x` (columns) and `y` (rows), each
/// coloured by its value on a [`ColourScale`], with a colour bar right of
/// the plot.
///
/// Each cell spans half-way to its neighbours; the outer cells extend by
/// half of their neighbour's step (a lone row or column spans ±10 % of its
/// centre, ±0.5 at 0). Ticks sit at the cell centres when their labels fit
/// with room to spare (each at least its own size from the next), else at
/// round numbers as in line panels.
///
/// ```no_run
/// use offcrane_plot::{write_figure, ColourScale, Figure, Heatmap};
///
/// let tp = vec![6.0, 8.0, 10.0, 12.0];
/// let hs = vec![1.0, 1.5, 2.0, 2.5];
/// // Least margin of the lift's criteria, [iy][ix]; < 0 fails.
/// let margin: Vec<Vec<f64>> =
///     hs.iter().map(|h| tp.iter().map(|t| 0.4 - 0.25 * h + 0.01 * t).collect()).collect();
/// let mut map = Heatmap::new("Operability, lift 1", "Tp [s]", "Hs [m]", tp, hs, margin);
/// map.label = "least margin [-]".into();
/// map.scale = ColourScale::Diverging { pivot: 0.0, limit: None };
/// map.text = Some(
///     map.values
///         .iter()
///         .map(|row| row.iter().map(|&m| format!("{} {:.0}%", if m < 0.0 { "fail" } else { "pass" }, 100.0 * m)).collect())
///         .collect(),
/// );
/// let mut fig = Figure::new("Operability");
/// fig.push_heatmap(map);
/// write_figure(&fig, std::path::Path::new("out/operability")).unwrap();
/// ```
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Heatmap {
    /// Title drawn above the cells (may be empty).
    pub title: String,
    /// Label under the x axis, e.g. `"Tp [s]"`.
    pub x_label: String,
    /// Label left of the y axis, e.g. `"Hs [m]"`.
    pub y_label: String,
    /// Cell centres along x (the columns): finite, strictly increasing, at
    /// least one.
    pub x: Vec<f64>,
    /// Cell centres along y (the rows, bottom to top): finite, strictly
    /// increasing, at least one.
    pub y: Vec<f64>,
    /// The cell values, indexed `[iy][ix]`: one row per `y`, each with one
    /// value per `x`. NaN means no value (the cell is drawn hatched grey
    /// and "no value" is shown under the colour bar); ±∞ is an error. At
    /// least one value must be a number.
    pub values: Vec<Vec<f64>>,
    /// The colour bar's label with its unit, e.g. `"least margin [-]"`.
    pub label: String,
    /// How values map to colours.
    pub scale: ColourScale,
    /// Optional text in each cell, indexed `[iy][ix]` like `values` (same
    /// shape); an empty string leaves its cell blank, `\n` breaks a line.
    /// The text is black or white, whichever reads better on the cell, and
    /// all cells share one font size (at most 13 px, shrunk to fit the
    /// smallest cell; text that does not fit at 8 px is left out).
    pub text: Option<Vec<Vec<String>>>,
}

impl Heatmap {
    /// Creates a heat map on the default scale (diverging about 0, limits
    /// from the data), without a colour-bar label or cell text.
    pub fn new(
        title: impl Into<String>,
        x_label: impl Into<String>,
        y_label: impl Into<String>,
        x: Vec<f64>,
        y: Vec<f64>,
        values: Vec<Vec<f64>>,
    ) -> Self {
        Self {
            title: title.into(),
            x_label: x_label.into(),
            y_label: y_label.into(),
            x,
            y,
            values,
            label: String::new(),
            scale: ColourScale::default(),
            text: None,
        }
    }
}

/// How a [`Heatmap`]'s values map to colours. Values beyond the limits take
/// the colour of the nearer end of the bar.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ColourScale {
    /// Red below `pivot`, a near-white neutral at it, green above it
    /// (ColorBrewer's RdBu red half and PRGn green half, which match in
    /// lightness), over `pivot ± limit`: `limit` if given (finite, > 0),
    /// else the largest |value − pivot| in the data (1 if all values equal
    /// the pivot). For margins, fractions of utilisation and the like,
    /// where < `pivot` fails.
    Diverging {
        /// The value drawn neutral, where red turns to green.
        pivot: f64,
        /// Half the span of the bar; `None` takes it from the data.
        limit: Option<f64>,
    },
    /// Dark violet (low) through blue and green to yellow (high), as
    /// viridis, over `[min, max]`: each given (finite, `min < max`) or
    /// taken from the data (a constant field gets ±10 % around its value,
    /// ±1 at 0).
    Sequential {
        /// The value drawn darkest; `None` takes the data's least value.
        min: Option<f64>,
        /// The value drawn lightest; `None` takes the data's largest value.
        max: Option<f64>,
    },
}

impl Default for ColourScale {
    /// Diverging about 0 with limits from the data.
    fn default() -> Self {
        ColourScale::Diverging { pivot: 0.0, limit: None }
    }
}

/// The colour of a cell without a value (NaN), under its hatching.
pub(crate) const NO_VALUE: RGBColor = RGBColor(200, 200, 200);
/// The hatching over cells without a value.
const HATCH: RGBColor = RGBColor(140, 140, 140);
/// The neutral colour of a diverging scale's pivot.
pub(crate) const NEUTRAL: RGBColor = RGBColor(247, 247, 247);

/// Red half of the diverging scale, from the pivot outwards (RdBu).
const RED: [RGBColor; 6] = [
    NEUTRAL,
    RGBColor(253, 219, 199),
    RGBColor(244, 165, 130),
    RGBColor(214, 96, 77),
    RGBColor(178, 24, 43),
    RGBColor(103, 0, 31),
];
/// Green half of the diverging scale, from the pivot outwards (PRGn).
const GREEN: [RGBColor; 6] = [
    NEUTRAL,
    RGBColor(217, 240, 211),
    RGBColor(166, 219, 160),
    RGBColor(90, 174, 97),
    RGBColor(27, 120, 55),
    RGBColor(0, 68, 27),
];
/// The sequential scale, low to high (viridis at nine points).
const VIRIDIS: [RGBColor; 9] = [
    RGBColor(68, 1, 84),
    RGBColor(71, 44, 122),
    RGBColor(59, 81, 139),
    RGBColor(44, 113, 142),
    RGBColor(33, 144, 141),
    RGBColor(39, 173, 129),
    RGBColor(92, 200, 99),
    RGBColor(170, 220, 50),
    RGBColor(253, 231, 37),
];

/// The colour at `t` in [0, 1] along evenly spaced `stops`, linearly
/// interpolated in sRGB.
fn ramp(stops: &[RGBColor], t: f64) -> RGBColor {
    let t = if t.is_nan() { 0.0 } else { t.clamp(0.0, 1.0) };
    let pos = t * (stops.len() - 1) as f64;
    let i = (pos.floor() as usize).min(stops.len() - 2);
    let f = pos - i as f64;
    let (a, b) = (stops[i], stops[i + 1]);
    let mix = |a: u8, b: u8| (f64::from(a) + (f64::from(b) - f64::from(a)) * f).round() as u8;
    RGBColor(mix(a.0, b.0), mix(a.1, b.1), mix(a.2, b.2))
}

/// The relative luminance of an sRGB colour (WCAG 2).
fn luminance(c: RGBColor) -> f64 {
    let lin = |v: u8| {
        let v = f64::from(v) / 255.0;
        if v <= 0.04045 {
            v / 12.92
        } else {
            ((v + 0.055) / 1.055).powf(2.4)
        }
    };
    0.2126 * lin(c.0) + 0.7152 * lin(c.1) + 0.0722 * lin(c.2)
}

/// Black or white, whichever contrasts more with `background` (WCAG 2
/// contrast ratio).
pub(crate) fn text_colour(background: RGBColor) -> RGBColor {
    let l = luminance(background);
    if (l + 0.05) / 0.05 >= 1.05 / (l + 0.05) {
        RGBColor(0, 0, 0)
    } else {
        WHITE
    }
}

/// The edges of cells centred on `centres` (finite, strictly increasing):
/// half-way between neighbours, and half a step beyond the outer centres.
/// A lone centre `c` spans `c ± 0.1·|c|` (`±0.5` at 0). Empty for no
/// centres; otherwise one more edge than centres.
pub(crate) fn cell_edges(centres: &[f64]) -> Vec<f64> {
    match centres {
        [] => Vec::new(),
        [c] => {
            let half = if *c == 0.0 { 0.5 } else { 0.1 * c.abs() };
            vec![c - half, c + half]
        }
        _ => {
            let n = centres.len();
            let mut edges = Vec::with_capacity(n + 1);
            edges.push(centres[0] - 0.5 * (centres[1] - centres[0]));
            edges.extend(centres.windows(2).map(|w| w[0] + 0.5 * (w[1] - w[0])));
            edges.push(centres[n - 1] + 0.5 * (centres[n - 1] - centres[n - 2]));
            edges
        }
    }
}

/// A validated heat map, ready to draw.
#[derive(Debug, Clone)]
pub(crate) struct Prepared<'a> {
    pub map: &'a Heatmap,
    pub x_edges: Vec<f64>,
    pub y_edges: Vec<f64>,
    /// The colour bar's range `(lo, hi)`, `lo < hi`.
    pub range: (f64, f64),
    /// Whether any cell has no value.
    pub any_missing: bool,
}

impl Prepared<'_> {
    /// The colour of a value: NaN is [`NO_VALUE`]; numbers follow the scale,
    /// clamped to the bar's range.
    pub fn colour(&self, v: f64) -> RGBColor {
        self.map.scale.colour(v, self.range)
    }
}

impl ColourScale {
    /// The colour of `v` on a bar over `range` (`lo < hi`; for a diverging
    /// scale `hi` is `pivot + limit`): NaN is the no-value grey; numbers
    /// follow the scale, clamped to the range.
    fn colour(&self, v: f64, range: (f64, f64)) -> RGBColor {
        if v.is_nan() {
            return NO_VALUE;
        }
        let (lo, hi) = range;
        match *self {
            ColourScale::Diverging { pivot, .. } => {
                let limit = hi - pivot;
                let t = (v - pivot) / limit;
                if t < 0.0 {
                    ramp(&RED, -t)
                } else {
                    ramp(&GREEN, t)
                }
            }
            ColourScale::Sequential { .. } => ramp(&VIRIDIS, (v - lo) / (hi - lo)),
        }
    }

    /// The colour of `v` (red, green, blue) as a figure with this scale
    /// over `range` draws it, for a front end
    /// that draws the same table itself.
    pub fn rgb(&self, v: f64, range: (f64, f64)) -> [u8; 3] {
        let c = self.colour(v, range);
        [c.0, c.1, c.2]
    }
}

fn invalid(panel: &str, reason: String) -> PlotError {
    PlotError::InvalidHeatmap { panel: panel.to_string(), reason }
}

/// Checks `centres` of axis `name`: some, finite, strictly increasing,
/// with finite cell edges.
fn check_centres(panel: &str, name: &str, centres: &[f64]) -> Result<Vec<f64>, PlotError> {
    if centres.is_empty() {
        return Err(invalid(panel, format!("{name} has no cell centres")));
    }
    if let Some(i) = centres.iter().position(|c| !c.is_finite()) {
        return Err(invalid(panel, format!("{name}[{i}] = {} is not a finite number", centres[i])));
    }
    if let Some(i) = centres.windows(2).position(|w| w[1] <= w[0]) {
        return Err(invalid(
            panel,
            format!(
                "{name} centres must be strictly increasing, but {name}[{}] = {} follows {name}[{i}] = {}",
                i + 1,
                centres[i + 1],
                centres[i]
            ),
        ));
    }
    let edges = cell_edges(centres);
    if edges.iter().any(|e| !e.is_finite()) {
        return Err(invalid(panel, format!("the cells around the {name} centres reach beyond the f64 range")));
    }
    Ok(edges)
}

/// Validates `map` (called `panel` in messages) and works out its cell
/// edges and colour range.
pub(crate) fn prepare<'a>(panel: &str, map: &'a Heatmap) -> Result<Prepared<'a>, PlotError> {
    let x_edges = check_centres(panel, "x", &map.x)?;
    let y_edges = check_centres(panel, "y", &map.y)?;
    let (nx, ny) = (map.x.len(), map.y.len());
    if map.values.len() != ny {
        return Err(invalid(
            panel,
            format!("values has {} rows but y has {ny} centres (values is indexed [iy][ix])", map.values.len()),
        ));
    }
    for (iy, row) in map.values.iter().enumerate() {
        if row.len() != nx {
            return Err(invalid(panel, format!("values row {iy} has {} values but x has {nx} centres", row.len())));
        }
        if let Some(ix) = row.iter().position(|v| v.is_infinite()) {
            return Err(invalid(
                panel,
                format!("value [{iy}][{ix}] is {} (use NaN for a cell without a value)", row[ix]),
            ));
        }
    }
    if let Some(text) = &map.text {
        if text.len() != ny {
            return Err(invalid(panel, format!("text has {} rows but y has {ny} centres", text.len())));
        }
        if let Some((iy, row)) = text.iter().enumerate().find(|(_, row)| row.len() != nx) {
            return Err(invalid(panel, format!("text row {iy} has {} entries but x has {nx} centres", row.len())));
        }
    }
    let finite = || map.values.iter().flatten().copied().filter(|v| !v.is_nan());
    if finite().next().is_none() {
        return Err(invalid(panel, "all values are NaN: there is nothing to colour".to_string()));
    }
    let any_missing = map.values.iter().flatten().any(|v| v.is_nan());
    let (data_lo, data_hi) = finite().fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| (lo.min(v), hi.max(v)));

    let range = match map.scale {
        ColourScale::Diverging { pivot, limit } => {
            if !pivot.is_finite() {
                return Err(invalid(panel, format!("the diverging scale's pivot {pivot} is not finite")));
            }
            let limit = match limit {
                Some(l) if l.is_finite() && l > 0.0 => l,
                Some(l) => {
                    return Err(invalid(
                        panel,
                        format!("the diverging scale's limit must be a finite number above 0, not {l}"),
                    ))
                }
                None => {
                    let l = (data_hi - pivot).abs().max((data_lo - pivot).abs());
                    if l > 0.0 {
                        l
                    } else {
                        1.0
                    }
                }
            };
            (pivot - limit, pivot + limit)
        }
        ColourScale::Sequential { min, max } => {
            for (name, v) in [("min", min), ("max", max)] {
                if let Some(v) = v.filter(|v| !v.is_finite()) {
                    return Err(invalid(panel, format!("the sequential scale's {name} {v} is not finite")));
                }
            }
            let (lo, hi) = (min.unwrap_or(data_lo), max.unwrap_or(data_hi));
            if lo < hi {
                (lo, hi)
            } else if min.is_none() && max.is_none() {
                // A constant field: a small range around its value.
                let half = if lo == 0.0 { 1.0 } else { 0.1 * lo.abs() };
                (lo - half, lo + half)
            } else {
                let whence = |given: Option<f64>| if given.is_some() { "" } else { ", from the data" };
                return Err(invalid(
                    panel,
                    format!(
                        "the sequential scale's min ({lo}{}) must be below its max ({hi}{})",
                        whence(min),
                        whence(max)
                    ),
                ));
            }
        }
    };
    if !(range.1 - range.0).is_finite() || range.1 <= range.0 {
        return Err(invalid(panel, format!("the colour range {:e}..{:e} cannot be drawn", range.0, range.1)));
    }
    Ok(Prepared { map, x_edges, y_edges, range, any_missing })
}

/// Width of the colour bar, px.
const BAR_W: u32 = 16;
/// Gap between the plot frame and the colour bar, px.
const BAR_GAP: u32 = 14;
/// Height of the "no value" swatch under the bar, and the gap above it, px.
const SWATCH_H: u32 = 14;
const SWATCH_GAP: u32 = 10;
/// Largest font size of the cell text.
const CELL_FONT: f64 = 13.0;
/// Smallest font size of the cell text; smaller is left out.
const CELL_FONT_MIN: f64 = 8.0;
/// Spacing of the hatching over cells without a value, px.
const HATCH_STEP: i32 = 7;
/// The least cell size, px, at which white lines separate the cells.
const SEPARATE: i32 = 8;
const NO_VALUE_TEXT: &str = "no value";

/// An axis with its ticks at the cell `centres` if their labels (printed
/// with the fewest decimals that show every centre exactly, at most six)
/// are at least their own size apart, else round-numbered ticks as in line
/// panels;
/// its range is the cells' outer edges. `label_extent` gives a label's
/// size along the axis, `len_px` the axis length.
pub(crate) fn centre_axis(
    centres: &[f64],
    edges: &[f64],
    len_px: u32,
    max_ticks: usize,
    label_extent: impl Fn(&str) -> u32,
) -> Result<Axis, PlotError> {
    let (lo, hi) = (edges[0], edges[edges.len() - 1]);
    let decimals = (0..=6usize).find(|&d| {
        let scale = 10f64.powi(d as i32);
        centres.iter().all(|&c| ((c * scale).round() / scale - c).abs() <= 1e-9 * c.abs().max(1.0))
    });
    let small = centres.iter().all(|c| c.abs() < 1e6);
    if let (Some(d), true) = (decimals, small) {
        let format = TickFormat::Fixed(d);
        let px_per_unit = f64::from(len_px) / (hi - lo);
        let extents: Vec<u32> = centres.iter().map(|&c| label_extent(&format.format(c))).collect();
        // Labels at least their own size apart (and 10 px).
        let fits = centres.windows(2).zip(extents.windows(2)).all(|(c, e)| {
            let gap_px = (c[1] - c[0]) * px_per_unit;
            let size = f64::from(e[0].max(e[1]));
            gap_px >= size + size.max(10.0)
        });
        if fits {
            return Ok(Axis { lo, hi, ticks: centres.to_vec(), format });
        }
    }
    let mut axis = plan_axis(lo, hi, 0.0, max_ticks)?;
    axis.ticks.retain(|&t| t >= lo - 1e-9 * (hi - lo) && t <= hi + 1e-9 * (hi - lo));
    axis.lo = lo;
    axis.hi = hi;
    Ok(axis)
}

/// The lines `u + v = k` (k a multiple of [`HATCH_STEP`]) across the pixel
/// rectangle `[u0, u1] × [v0, v1]`, as segments.
pub(crate) fn hatch_segments((u0, v0): (i32, i32), (u1, v1): (i32, i32)) -> Vec<[(i32, i32); 2]> {
    let (k0, k1) = (u0 + v0, u1 + v1);
    let first = k0.div_euclid(HATCH_STEP) * HATCH_STEP;
    (0..)
        .map(|i| first + i * HATCH_STEP)
        .take_while(|&k| k <= k1)
        .filter_map(|k| {
            let a = u0.max(k - v1);
            let b = u1.min(k - v0);
            (a < b).then_some([(a, k - a), (b, k - b)])
        })
        .collect()
}

/// Fills the pixel rectangle as a cell without a value: grey, hatched.
fn draw_no_value<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    (u0, v0): (i32, i32),
    (u1, v1): (i32, i32),
) -> Result<(), PlotError> {
    area.draw(&Rectangle::new([(u0, v0), (u1, v1)], NO_VALUE.filled())).map_err(backend_err)?;
    for seg in hatch_segments((u0, v0), (u1 - 1, v1 - 1)) {
        area.draw(&PathElement::new(seg.to_vec(), HATCH.stroke_width(1))).map_err(backend_err)?;
    }
    Ok(())
}

/// Draws a heat-map panel into `cell` of a figure of `fig_size` px.
pub(crate) fn draw<DB: DrawingBackend>(
    cell: &DrawingArea<DB, Shift>,
    hm: &Prepared,
    panel_name: &str,
    fig_size: (u32, u32),
    mode: TextMode,
) -> Result<(), PlotError> {
    let map = hm.map;
    let (cw, ch) = cell.dim_in_pixel();
    let caption_h = if map.title.is_empty() { 0 } else { text_h(CAPTION_FONT) + 8 };
    let tick_h = text_h(TICK_FONT);
    let desc_h = text_h(AXIS_LABEL_FONT);
    let x_area = TICK_MARK + TICK_GAP + tick_h + 8 + desc_h + 4;
    let plot_h = ch.saturating_sub(2 * MARGIN + caption_h + x_area).max(40);

    let y_axis = centre_axis(&map.y, &hm.y_edges, plot_h, (plot_h / 36) as usize, |_| tick_h)?;
    let y_tick_w = y_axis.ticks.iter().map(|t| text_w(&y_axis.format.format(*t), TICK_FONT)).max().unwrap_or(0);
    let y_area = TICK_MARK + TICK_GAP + y_tick_w + 8 + desc_h + 2;

    // The colour bar: the plot's height, less the "no value" swatch.
    let bar_h = if hm.any_missing { plot_h.saturating_sub(SWATCH_H + SWATCH_GAP) } else { plot_h }.max(20);
    let bar_axis = plan_axis(hm.range.0, hm.range.1, 0.0, (bar_h / 36) as usize)?;
    let bar_tick_w = bar_axis.ticks.iter().map(|t| text_w(&bar_axis.format.format(*t), TICK_FONT)).max().unwrap_or(0);
    let label_w = if map.label.is_empty() { 0 } else { 8 + desc_h };
    let mut margin_right = BAR_GAP + BAR_W + TICK_MARK + TICK_GAP + bar_tick_w + label_w + MARGIN;
    if hm.any_missing {
        margin_right = margin_right.max(BAR_GAP + BAR_W + 5 + text_w(NO_VALUE_TEXT, TICK_FONT) + MARGIN);
    }
    let min_plot_w = 40;
    if cw < MARGIN + y_area + margin_right + min_plot_w {
        return Err(PlotError::InvalidSize {
            width: fig_size.0,
            height: fig_size.1,
            reason: format!(
                "heat map {panel_name} gets {cw} px across, but its axis, cells and colour bar need at least {} px",
                MARGIN + y_area + margin_right + min_plot_w
            ),
        });
    }
    let plot_w = cw - MARGIN - y_area - margin_right;
    let x_axis = centre_axis(&map.x, &hm.x_edges, plot_w, (plot_w / 80) as usize, |s| text_w(s, TICK_FONT))?;

    let mut chart = ChartBuilder::on(cell)
        .margin_top(MARGIN + caption_h)
        .margin_bottom(MARGIN)
        .margin_left(MARGIN)
        .margin_right(margin_right)
        .x_label_area_size(x_area)
        .y_label_area_size(y_area)
        .build_cartesian_2d(TickAxis::new(&x_axis), TickAxis::new(&y_axis))
        .map_err(backend_err)?;
    chart
        .configure_mesh()
        .label_style(crate::font(TICK_FONT).color(&TRANSPARENT))
        .axis_style(AXIS.stroke_width(1))
        .bold_line_style(GRID.stroke_width(1))
        .light_line_style(TRANSPARENT)
        .set_all_tick_mark_size(TICK_MARK)
        .draw()
        .map_err(backend_err)?;

    let (bx, by) = cell.get_base_pixel();
    let to_cell = |x: f64, y: f64| {
        let (u, v) = chart.backend_coord(&(x, y));
        (u - bx, v - by)
    };
    let (px, py) = chart.plotting_area().get_pixel_range();
    let frame = (px.start - bx, px.end - bx, py.start - by, py.end - by);

    // Cells, in cell pixels: from the left/top edge to the right/bottom one.
    let rect = |ix: usize, iy: usize| {
        let (u0, v1) = to_cell(hm.x_edges[ix], hm.y_edges[iy]);
        let (u1, v0) = to_cell(hm.x_edges[ix + 1], hm.y_edges[iy + 1]);
        ((u0, v0), (u1, v1))
    };
    for (iy, row) in map.values.iter().enumerate() {
        for (ix, &v) in row.iter().enumerate() {
            let (a, b) = rect(ix, iy);
            if v.is_nan() {
                draw_no_value(cell, a, b)?;
            } else {
                cell.draw(&Rectangle::new([a, b], hm.colour(v).filled())).map_err(backend_err)?;
            }
        }
    }
    // Thin white lines between the cells, along each axis whose cells are
    // all at least SEPARATE px across (else they would hide the cells).
    let (u_first, v_last) = to_cell(hm.x_edges[0], hm.y_edges[0]);
    let (u_last, v_first) = to_cell(hm.x_edges[hm.x_edges.len() - 1], hm.y_edges[hm.y_edges.len() - 1]);
    let us: Vec<i32> = hm.x_edges.iter().map(|&e| to_cell(e, hm.y_edges[0]).0).collect();
    let vs: Vec<i32> = hm.y_edges.iter().map(|&e| to_cell(hm.x_edges[0], e).1).collect();
    let wide = |p: &[i32]| p.windows(2).all(|w| (w[1] - w[0]).abs() >= SEPARATE);
    if wide(&us) {
        for &u in &us[1..us.len() - 1] {
            cell.draw(&PathElement::new(vec![(u, v_first), (u, v_last)], WHITE.stroke_width(1)))
                .map_err(backend_err)?;
        }
    }
    if wide(&vs) {
        for &v in &vs[1..vs.len() - 1] {
            cell.draw(&PathElement::new(vec![(u_first, v), (u_last, v)], WHITE.stroke_width(1)))
                .map_err(backend_err)?;
        }
    }
    chart
        .plotting_area()
        .draw(&Rectangle::new([(x_axis.lo, y_axis.lo), (x_axis.hi, y_axis.hi)], AXIS.stroke_width(1)))
        .map_err(backend_err)?;

    if let Some(text) = &map.text {
        draw_cell_text(cell, hm, text, &rect, mode)?;
    }

    crate::draw_axis_text(cell, (&map.title, &map.x_label, &map.y_label), (&x_axis, &y_axis), frame, &to_cell, mode)?;
    draw_bar(cell, hm, &bar_axis, frame, bar_h, bar_tick_w, mode)
}

/// Draws each cell's text, centred in its cell, in black or white.
fn draw_cell_text<DB: DrawingBackend>(
    cell: &DrawingArea<DB, Shift>,
    hm: &Prepared,
    text: &[Vec<String>],
    rect: &dyn Fn(usize, usize) -> ((i32, i32), (i32, i32)),
    mode: TextMode,
) -> Result<(), PlotError> {
    // One size for all: the largest up to CELL_FONT at which every cell's
    // text fits its cell (2 px of air around it).
    let fit = |ix: usize, iy: usize, s: &str| -> f64 {
        let ((u0, v0), (u1, v1)) = rect(ix, iy);
        let (w, h) = (f64::from((u1 - u0 - 4).max(0)), f64::from((v1 - v0 - 2).max(0)));
        let lines: Vec<&str> = s.lines().collect();
        let widest = lines.iter().map(|l| text::width(l, CELL_FONT)).fold(0.0, f64::max);
        let by_w = if widest > 0.0 { CELL_FONT * w / widest } else { CELL_FONT };
        let by_h = h / (lines.len().max(1) as f64 * text::height(1.0));
        by_w.min(by_h).min(CELL_FONT)
    };
    let cells = || {
        text.iter()
            .enumerate()
            .flat_map(|(iy, row)| row.iter().enumerate().map(move |(ix, s)| (ix, iy, s.as_str())))
            .filter(|(_, _, s)| !s.trim().is_empty())
    };
    let size = cells().map(|(ix, iy, s)| fit(ix, iy, s)).fold(CELL_FONT, f64::min).max(CELL_FONT_MIN).floor();
    let line_h = text::height(size).ceil() as i32 + 1;
    for (ix, iy, s) in cells() {
        if fit(ix, iy, s) < size {
            continue; // does not fit even at the smallest size
        }
        let ((u0, v0), (u1, v1)) = rect(ix, iy);
        let colour = text_colour(hm.colour(hm.map.values[iy][ix]));
        let lines: Vec<&str> = s.lines().collect();
        let top = (v0 + v1) / 2 - line_h * lines.len() as i32 / 2;
        for (i, line) in lines.iter().enumerate() {
            let mut l = Label::new(line, size, HPos::Center, VPos::Center);
            l.color = colour;
            text::draw(cell, &l, ((u0 + u1) / 2, top + line_h * i as i32 + line_h / 2), mode)?;
        }
    }
    Ok(())
}

/// Draws the colour bar right of the plot `frame` (cell pixels), `bar_h`
/// px tall from the plot's top, with its ticks, label and the "no value"
/// swatch.
fn draw_bar<DB: DrawingBackend>(
    cell: &DrawingArea<DB, Shift>,
    hm: &Prepared,
    axis: &Axis,
    (_, px1, py0, py1): (i32, i32, i32, i32),
    bar_h: u32,
    tick_w: u32,
    mode: TextMode,
) -> Result<(), PlotError> {
    let (x0, x1) = (px1 + BAR_GAP as i32, px1 + (BAR_GAP + BAR_W) as i32);
    let (y0, y1) = (py0, py0 + bar_h as i32);
    let (lo, hi) = hm.range;
    let to_v = |value: f64| y1 - ((value - lo) / (hi - lo) * f64::from(bar_h)).round() as i32;
    for v in y0..y1 {
        let value = hi - (f64::from(v - y0) + 0.5) / f64::from(bar_h) * (hi - lo);
        cell.draw(&Rectangle::new([(x0, v), (x1, v + 1)], hm.colour(value).filled())).map_err(backend_err)?;
    }
    cell.draw(&Rectangle::new([(x0, y0), (x1, y1)], AXIS.stroke_width(1))).map_err(backend_err)?;
    let label_x = x1 + (TICK_MARK + TICK_GAP) as i32;
    for &t in &axis.ticks {
        let v = to_v(t).clamp(y0, y1);
        cell.draw(&PathElement::new(vec![(x1, v), (x1 + TICK_MARK as i32, v)], AXIS.stroke_width(1)))
            .map_err(backend_err)?;
        let s = axis.format.format(t);
        let l = Label::new(&s, TICK_FONT, HPos::Left, VPos::Center);
        text::draw(cell, &l, (label_x, v), mode)?;
    }
    let label = &hm.map.label;
    if !label.is_empty() {
        let size = fit_size(label, AXIS_LABEL_FONT, bar_h.max(1));
        let l = Label::new(label, size, HPos::Center, VPos::Top).vertical();
        text::draw(cell, &l, (label_x + tick_w as i32 + 8, (y0 + y1) / 2), mode)?;
    }
    if hm.any_missing {
        let (s0, s1) = (py1 - SWATCH_H as i32, py1);
        draw_no_value(cell, (x0, s0), (x1, s1))?;
        cell.draw(&Rectangle::new([(x0, s0), (x1, s1)], AXIS.stroke_width(1))).map_err(backend_err)?;
        let l = Label::new(NO_VALUE_TEXT, TICK_FONT, HPos::Left, VPos::Center);
        text::draw(cell, &l, (x1 + 5, (s0 + s1) / 2), mode)?;
    }
    Ok(())
}
