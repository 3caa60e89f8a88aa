//! The time-series plots: the shown runs overlaid, on a shared and linked
//! time axis, with a cursor that reads out every curve at one time. Long
//! series are drawn decimated to the min and max of each pixel column.

use egui::{Color32, Id, Ui};
use egui_plot::{Line, LineStyle, Plot, PlotPoints, PlotResponse, PlotUi, VLine};
use offcrane::{Column, Sample, COLUMNS};

use crate::runs::{run_colour, swatch, Run, Runs};

/// The line style of the `i`-th column of a plot (from 0): solid, dashed,
/// dotted, so that a run's several curves differ by style, not colour.
pub fn column_style(i: usize) -> LineStyle {
    match i % 3 {
        0 => LineStyle::Solid,
        1 => LineStyle::Dashed { length: 10.0 },
        _ => LineStyle::Dotted { spacing: 5.0 },
    }
}

/// A style's name for the key above a plot.
fn style_name(i: usize) -> &'static str {
    ["solid", "dashed", "dotted"][i % 3]
}

/// One curve of a plot: a run's column, in the run's colour and the
/// column's style.
#[derive(Debug, Clone, PartialEq)]
pub struct Curve {
    /// The run's number.
    pub run: usize,
    /// The column's CSV name.
    pub column: &'static str,
    /// The run's colour.
    pub colour: Color32,
    /// The column's style.
    pub style: LineStyle,
}

/// The curves of the plot `spec` for the runs `runs` (numbers), run by run.
pub fn curves(spec: &PlotSpec, runs: &[usize]) -> Vec<Curve> {
    runs.iter()
        .flat_map(|&run| {
            spec.columns.iter().enumerate().map(move |(i, &column)| Curve {
                run,
                column,
                colour: run_colour(run),
                style: column_style(i),
            })
        })
        .collect()
}

/// The least span of a plot's y axis, in its columns' SI unit: a hundred
/// steps of the last decimal the library's key table shows its unit to
/// (`offcrane::results::Shown`): 1 kN for forces, 10 kN·m for moments,
/// 0.01 m for lengths.
pub fn span_floor(spec: &PlotSpec) -> f64 {
    let shown = offcrane::results::Shown::for_unit(spec.unit());
    100.0 * 10f64.powi(-(shown.decimals as i32)) / shown.scale
}

/// The least and largest value of the plot's columns over the runs shown.
fn data_range(spec: &PlotSpec, shown: &[(&Run, String)]) -> Option<(f64, f64)> {
    let cols: Vec<&Column> = spec.columns.iter().filter_map(|c| column(c)).collect();
    let mut range: Option<(f64, f64)> = None;
    for (run, _) in shown {
        for s in &run.samples {
            for c in &cols {
                let v = (c.value)(s);
                if v.is_finite() {
                    range = Some(range.map_or((v, v), |(lo, hi)| (lo.min(v), hi.max(v))));
                }
            }
        }
    }
    range
}

/// The id of the time series plot titled `title` (its view's memory).
pub fn plot_id(title: &str) -> Id {
    Id::unique(("offcrane-time-series", title))
}

/// The help of a plot's "reset view" button, which says how to zoom and pan.
pub const RESET_HELP: &str =
    "zoom: Ctrl + mouse wheel; pan: drag; back to the whole curves: this button or a double click. The mouse \
     wheel alone scrolls the page.";

/// A plot that stays put: the mouse wheel scrolls the page, not the plot
/// (Ctrl + wheel zooms it, a drag pans it), and a "reset view" button
/// drawn here, before it, gives it its automatic bounds back.
pub fn steady<'a>(ui: &mut Ui, plot: Plot<'a>) -> Plot<'a> {
    let reset = ui.small_button("reset view").on_hover_text(RESET_HELP).clicked();
    let plot = plot.allow_scroll(false);
    if reset {
        plot.reset()
    } else {
        plot
    }
}

/// [`steady`] as a method of a plot: `plot.show_steady(ui, …)` draws the
/// "reset view" button, then the plot as `show` does, the wheel left to
/// the page.
pub trait ShowSteady<'a> {
    /// Shows the plot in `ui` as [`steady`] makes it.
    fn show_steady<R>(self, ui: &mut Ui, build: impl FnOnce(&mut PlotUi<'a>) -> R + 'a) -> PlotResponse<R>;
}

impl<'a> ShowSteady<'a> for Plot<'a> {
    fn show_steady<R>(self, ui: &mut Ui, build: impl FnOnce(&mut PlotUi<'a>) -> R + 'a) -> PlotResponse<R> {
        steady(ui, self).show(ui, build)
    }
}

/// The swatches of the runs shown, each in its colour with its label
/// ([`Runs::labels`]): the legend of every plot, outside their data.
pub fn runs_key_ui(ui: &mut Ui, shown: &[(&Run, String)]) {
    ui.horizontal_wrapped(|ui| {
        for (run, label) in shown {
            swatch(ui, run_colour(run.id));
            ui.label(label);
        }
    });
}

/// One plot: a title and its columns (which share a unit, the y axis's).
pub struct PlotSpec {
    /// Title.
    pub title: &'static str,
    /// CSV names of the columns drawn.
    pub columns: &'static [&'static str],
}

/// The plots of the heave compensator's state ([`crate::compensation_view`]).
pub const COMPENSATION_PLOTS: &[PlotSpec] = &[
    PlotSpec {
        title: "Heave compensation: boom tip, hook and deck height in {0}",
        columns: &["tip_z_m", "load_z_m", "deck_z_m"],
    },
    PlotSpec {
        title: "Heave compensation: payout at the hook (+ lowers) and hoist travel (+ up)",
        columns: &["compensation_payout_m", "hoist_travel_m"],
    },
];

/// The plots of the load in water ([`crate::compensation_view`]).
pub const WATER_PLOTS: &[PlotSpec] = &[
    PlotSpec { title: "Load in water: immersion of its body", columns: &["immersion_m"] },
    PlotSpec { title: "Load in water: the water's vertical force on it", columns: &["water_force_N"] },
];

impl PlotSpec {
    /// The unit of the y axis: its columns' (the library's table,
    /// `offcrane::COLUMNS`).
    pub fn unit(&self) -> &'static str {
        column(self.columns[0]).map_or("", |c| c.unit)
    }

    /// How its y axis shows the columns: in the unit the library's table
    /// shows their SI unit in (kN for N, kN·m for N·m).
    pub fn shown(&self) -> offcrane::results::Shown {
        offcrane::results::Shown::for_unit(self.unit())
    }
}

/// The plots, in order.
pub const PLOTS: &[PlotSpec] = &[
    PlotSpec { title: "Rope tension (one line)", columns: &["hoist_tension_N", "luffing_tension_N"] },
    PlotSpec { title: "Hook load", columns: &["hook_load_N"] },
    PlotSpec { title: "Load and deck height in {0}", columns: &["load_z_m", "deck_z_m"] },
    PlotSpec { title: "Height above deck", columns: &["height_above_deck_m"] },
    PlotSpec { title: "Sheave stroke", columns: &["sa_stroke_m"] },
    PlotSpec { title: "Sheave force", columns: &["sa_force_N"] },
    PlotSpec { title: "Drum speed", columns: &["drum_speed_rad_s"] },
    PlotSpec { title: "Motor torque", columns: &["motor_torque_N_m"] },
    PlotSpec { title: "Slew bearing forces", columns: &["slew_Fx_N", "slew_Fy_N", "slew_Fz_N"] },
    PlotSpec { title: "Slew bearing moments", columns: &["slew_Mx_N_m", "slew_My_N_m", "slew_Mz_N_m"] },
    PlotSpec { title: "Boom foot pin forces", columns: &["pin_Fx_N", "pin_Fy_N", "pin_Fz_N"] },
    PlotSpec { title: "Boom foot pin moments", columns: &["pin_Mx_N_m", "pin_My_N_m", "pin_Mz_N_m"] },
];

/// The column of a CSV name.
pub fn column(name: &str) -> Option<&'static Column> {
    COLUMNS.iter().find(|c| c.name == name)
}

/// The points to draw of a series sorted by time, for `x_min ..= x_max`
/// shown over `buckets` pixel columns: every point when there are few,
/// else the first, min, max and last point of each column (in time order),
/// plus the neighbours just outside the range and the series' ends (so
/// that the automatic bounds still see the whole run).
pub fn decimate(points: &[[f64; 2]], x_min: f64, x_max: f64, buckets: usize) -> Vec<[f64; 2]> {
    let n = points.len();
    if n <= 2 || x_max.partial_cmp(&x_min) != Some(std::cmp::Ordering::Greater) || buckets == 0 {
        return points.to_vec();
    }
    let lo = points.partition_point(|p| p[0] < x_min).saturating_sub(1);
    let hi = (points.partition_point(|p| p[0] <= x_max) + 1).min(n);
    let mut out = Vec::new();
    if lo > 0 {
        out.push(points[0]);
    }
    let visible = &points[lo..hi];
    if visible.len() <= 4 * buckets {
        out.extend_from_slice(visible);
    } else {
        let width = (x_max - x_min) / buckets as f64;
        let bucket = |x: f64| ((x - x_min) / width).floor() as i64;
        let mut i = 0;
        while i < visible.len() {
            let b = bucket(visible[i][0]);
            let mut j = i;
            let (mut imin, mut imax) = (i, i);
            while j < visible.len() && bucket(visible[j][0]) == b {
                if visible[j][1] < visible[imin][1] {
                    imin = j;
                }
                if visible[j][1] > visible[imax][1] {
                    imax = j;
                }
                j += 1;
            }
            let mut idx = vec![i, imin, imax, j - 1];
            idx.sort_unstable();
            idx.dedup();
            out.extend(idx.into_iter().map(|k| visible[k]));
            i = j;
        }
    }
    if hi < n {
        out.push(points[n - 1]);
    }
    out
}

/// The sample nearest to time `t` (samples sorted by time).
pub fn nearest(samples: &[Sample], t: f64) -> Option<&Sample> {
    nearest_in_time(samples, t, |s| s.t)
}

/// The item nearest to time `t` of items sorted by their `time` (s); the
/// earlier of two equally near.
pub fn nearest_in_time<T>(items: &[T], t: f64, time: impl Fn(&T) -> f64) -> Option<&T> {
    let i = items.partition_point(|x| time(x) < t);
    let after = items.get(i);
    let before = i.checked_sub(1).and_then(|j| items.get(j));
    match (before, after) {
        (Some(b), Some(a)) => Some(if (t - time(b)) <= (time(a) - t) { b } else { a }),
        (b, a) => b.or(a),
    }
}

/// What the plots remember between frames.
#[derive(Default)]
pub struct Plots {
    /// Time under the cursor, s.
    pub cursor_t: Option<f64>,
    hidden: Vec<&'static str>,
    /// Height of a plot as last drawn (axes included), points.
    plot_height: Option<f32>,
}

impl Plots {
    /// The plots shown (not switched off), in order.
    pub fn shown_specs(&self) -> Vec<&'static PlotSpec> {
        PLOTS.iter().filter(|s| !self.hidden.contains(&s.title)).collect()
    }

    /// The plots of the shown runs.
    pub fn ui(&mut self, ui: &mut Ui, runs: &Runs) {
        ui.horizontal_wrapped(|ui| {
            ui.label("Plots:");
            for spec in PLOTS {
                let mut on = !self.hidden.contains(&spec.title);
                if ui.checkbox(&mut on, spec.title).changed() {
                    if on {
                        self.hidden.retain(|t| *t != spec.title);
                    } else {
                        self.hidden.push(spec.title);
                    }
                }
            }
        });
        let labels = runs.labels();
        let shown: Vec<(&Run, String)> =
            runs.list.iter().zip(labels).filter(|(r, _)| r.shown && !r.samples.is_empty()).collect();
        if shown.is_empty() {
            ui.label("No run to plot yet: press Run; the curves are drawn as the run goes.");
            return;
        }
        match self.cursor_t {
            Some(t) => ui.label(format!("cursor: t = {t:.4} s (values of the nearest sample of each run)")),
            None => ui.label(
                "Move the mouse over a plot to read the values; Ctrl + wheel zooms, a drag pans, \"reset view\" \
                 gives the whole curves back; the wheel alone scrolls the page.",
            ),
        };
        runs_key_ui(ui, &shown);
        let mut hovered_t = None;
        for spec in self.shown_specs() {
            self.plot_ui(ui, spec, &shown, &mut hovered_t);
        }
        if hovered_t.is_some() {
            self.cursor_t = hovered_t;
        }
    }

    /// The plots `specs` of the shown runs that `only` keeps (e.g. those
    /// with a heave compensator), on the time axis and with the cursor of
    /// the other plots; nothing is drawn if no shown run is kept.
    pub fn some_ui(&mut self, ui: &mut Ui, runs: &Runs, specs: &[PlotSpec], only: impl Fn(&Run) -> bool) {
        let labels = runs.labels();
        let shown: Vec<(&Run, String)> =
            runs.list.iter().zip(labels).filter(|(r, _)| r.shown && !r.samples.is_empty() && only(r)).collect();
        if shown.is_empty() {
            return;
        }
        runs_key_ui(ui, &shown);
        let mut hovered_t = None;
        for spec in specs {
            self.plot_ui(ui, spec, &shown, &mut hovered_t);
        }
        if hovered_t.is_some() {
            self.cursor_t = hovered_t;
        }
    }

    /// One plot of the runs `shown`, its read-outs under it; the time
    /// under the pointer into `hovered_t` while it is over the plot.
    fn plot_ui(&mut self, ui: &mut Ui, spec: &PlotSpec, shown: &[(&Run, String)], hovered_t: &mut Option<f64>) {
        let ids: Vec<usize> = shown.iter().map(|(r, _)| r.id).collect();
        let link = Id::unique("offcrane-time");
        {
            let mut reset = false;
            ui.horizontal_wrapped(|ui| {
                ui.strong(spec.title);
                reset = ui.small_button("reset view").on_hover_text(RESET_HELP).clicked();
                if spec.columns.len() > 1 {
                    let key: Vec<String> =
                        spec.columns.iter().enumerate().map(|(i, c)| format!("{c} {}", style_name(i))).collect();
                    ui.weak(key.join(", "));
                }
            });
            let cursor_t = self.cursor_t;
            let width_px = ui.available_width().max(100.0) as usize;
            // A plot scrolled out of view takes its space but draws nothing:
            // its curves would be built, decimated and clipped away.
            if let Some(h) = self.plot_height {
                let rect = egui::Rect::from_min_size(ui.cursor().min, egui::vec2(ui.available_width(), h));
                if !ui.is_rect_visible(rect) {
                    ui.allocate_space(rect.size());
                    self.readouts_ui(ui, spec, shown);
                    return;
                }
            }
            let plot = Plot::new(spec.title)
                .id(plot_id(spec.title))
                .height(180.0)
                .x_axis_label("t (s)")
                .y_axis_label(format!("({})", spec.shown().unit))
                .link_axis(link, [true, false])
                .link_cursor(link, [true, false])
                .allow_scroll(false);
            let plot = if reset { plot.reset() } else { plot };
            // A floor on the span of the y axis, so that numerical noise
            // (a foot pin moment of 1e-9 N·m) is not magnified to fill it.
            let plot = match data_range(spec, shown) {
                Some((lo, hi)) => {
                    let floor = span_floor(spec);
                    let mid = 0.5 * (lo + hi);
                    if hi - lo < floor {
                        let shown = spec.shown();
                        plot.include_y(shown.value(mid - 0.5 * floor)).include_y(shown.value(mid + 0.5 * floor))
                    } else {
                        plot
                    }
                }
                None => plot,
            };
            let resp = plot.show(ui, |plot_ui| {
                let b = plot_ui.plot_bounds();
                for (curve, (run, label)) in
                    curves(spec, &ids).iter().zip(shown.iter().flat_map(|s| spec.columns.iter().map(move |_| s)))
                {
                    let Some(col) = column(curve.column) else { continue };
                    let shown = spec.shown();
                    let pts: Vec<[f64; 2]> = run.samples.iter().map(|s| [s.t, shown.value((col.value)(s))]).collect();
                    let pts = decimate(&pts, b.min()[0], b.max()[0], width_px);
                    plot_ui.line(
                        Line::new(format!("{label} {}", col.name), PlotPoints::from(pts))
                            .color(curve.colour)
                            .style(curve.style),
                    );
                }
                if let Some(t) = cursor_t {
                    plot_ui.vline(VLine::new("cursor", t));
                }
                if plot_ui.response().hovered() {
                    plot_ui.pointer_coordinate().map(|p| p.x)
                } else {
                    None
                }
            });
            self.plot_height = Some(resp.response.rect.height());
            if let Some(t) = resp.inner {
                *hovered_t = Some(t);
            }
            self.readouts_ui(ui, spec, shown);
        }
    }

    /// The values of the plot's curves at the cursor's time.
    fn readouts_ui(&self, ui: &mut Ui, spec: &PlotSpec, shown: &[(&Run, String)]) {
        let Some(t) = self.cursor_t else { return };
        ui.horizontal_wrapped(|ui| {
            for (run, label) in shown {
                let Some(s) = nearest(&run.samples, t) else { continue };
                // One swatch and one label per run: the values of its
                // columns in their engineering unit.
                let values: Vec<String> = spec
                    .columns
                    .iter()
                    .filter_map(|name| column(name))
                    .map(|col| format!("{} = {}", col.name, col.quantity().shown().format_with_unit((col.value)(s))))
                    .collect();
                swatch(ui, run_colour(run.id));
                ui.label(format!("{label}: {}", values.join(", ")));
            }
        });
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn decimation_keeps_extremes_and_ends_and_bounds_the_count() {
        let pts: Vec<[f64; 2]> = (0..100_000)
            .map(|i| {
                let t = i as f64 * 1e-3;
                [t, (t * 7.0).sin() + if i == 54_321 { 5.0 } else { 0.0 }]
            })
            .collect();
        let d = decimate(&pts, 0.0, 100.0, 500);
        assert!(d.len() <= 4 * 500 + 4, "{}", d.len());
        assert!(d.contains(&pts[54_321]), "the spike survives");
        assert_eq!(d.first(), pts.first());
        assert_eq!(d.last(), pts.last());
        assert!(d.windows(2).all(|w| w[0][0] <= w[1][0]), "time order");
        // Zoomed in: the range is drawn in full, with one neighbour each side and the ends.
        let z = decimate(&pts, 10.0, 10.1, 500);
        assert_eq!(z.first(), pts.first());
        assert_eq!(z.last(), pts.last());
        assert!(z.len() >= 101 && z.len() < 110, "{}", z.len());
        // Few points: all of them.
        assert_eq!(decimate(&pts[..10], 0.0, 1.0, 500), pts[..10].to_vec());
    }

    #[test]
    fn every_plotted_column_exists() {
        for spec in PLOTS.iter().chain(COMPENSATION_PLOTS).chain(WATER_PLOTS) {
            for name in spec.columns {
                let col = column(name).unwrap_or_else(|| panic!("{name} is not a column"));
                assert_eq!(col.unit, spec.unit(), "{name}: the columns of a plot share its unit");
            }
        }
    }
}
