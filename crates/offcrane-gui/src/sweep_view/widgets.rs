//! The sweep tab's widgets: the grid's axes, Run with its progress, the
//! result's table and plot.

use super::*;
use crate::plots::ShowSteady;

impl SweepView {
    pub(super) fn grid_ui(&mut self, ui: &mut Ui, editor: &Editor, docs: &KeyDocs) {
        let keys = self.keys_of(editor.scenario());
        let errors = self.axis_errors(editor);
        let refusal = self.sweep(editor).err();
        ui.strong("Axes");
        let mut remove = None;
        for (i, axis) in self.axes.iter_mut().enumerate() {
            let n = i + 1;
            ui.horizontal(|ui| {
                ui.label(format!("axis {n}"));
                ui.add(egui::TextEdit::singleline(&mut axis.key).desired_width(260.0).hint_text("dotted key"))
                    .on_hover_text(format!(
                        "axis {n} key\na key of the case file by its dotted path, as docs/scenario.md names it \
                         (sea.hs_m, load.mass_kg, shock_absorber, crane.shock_absorber.s1_N)"
                    ));
                key_menu(ui, i, &keys, axis, docs);
                ui.label("=");
                ui.add(egui::TextEdit::singleline(&mut axis.values).desired_width(260.0).hint_text("V1, V2, …"))
                    .on_hover_text(format!(
                        "axis {n} values\ncomma-separated TOML values (numbers, true or false, quoted strings) or \
                         bare words"
                    ));
                if ui.button("Remove").on_hover_text(format!("remove axis {n}")).clicked() {
                    remove = Some(i);
                }
            });
            // Its own message, else the library's refusal of the grid if
            // it names this axis's key.
            let message = errors.get(i).cloned().flatten().or_else(|| {
                refusal
                    .as_ref()
                    .filter(|r| r.axis == Some(i) && errors.iter().all(Option::is_none))
                    .map(|r| r.message.clone())
            });
            if let Some(m) = message {
                ui.label(RichText::new(m).color(Color32::RED));
            }
        }
        if let Some(i) = remove {
            self.axes.remove(i);
        }
        if ui.button(ADD_AXIS).on_hover_text("one more key with its values").clicked() {
            self.axes.push(AxisText::default());
        }
        if self.has_sea(editor) {
            ui.horizontal(|ui| {
                ui.label("realisations per case");
                ui.add(egui::TextEdit::singleline(&mut self.realisations_text).desired_width(60.0)).on_hover_text(
                    "realisations per case\neach grid case runs with the seeds of its sea state from sea.seed \
                     upwards (a wave record's consecutive windows)",
                );
                if let Some(r) = refusal.as_ref().filter(|r| r.realisations) {
                    ui.label(RichText::new(&r.message).color(Color32::RED));
                }
            });
        } else {
            ui.label("One run per grid case: the case has no [sea], so realisations would all be the same run.");
        }
        ui.horizontal(|ui| {
            ui.label("output folder");
            ui.add(egui::TextEdit::singleline(&mut self.folder_text).desired_width(480.0)).on_hover_text(
                "output folder\nsweep.csv, sweep.json and (with two or more realisations) statistics.csv go here",
            );
            ui.checkbox(&mut self.resume, RESUME).on_hover_text(
                "continue the sweep in the folder: its complete rows are kept and only the runs without a row run \
                 (the folder's sweep.json must describe the same sweep)",
            );
            if ui
                .checkbox(&mut self.overwrite, OVERWRITE)
                .on_hover_text("replace the sweep in the folder: its sweep.csv, sweep.json, statistics.csv and case.toml are removed when Run starts")
                .changed()
                && self.overwrite
            {
                self.resume = false;
            }
            if self.resume {
                self.overwrite = false;
            }
            ui.checkbox(&mut self.keep_timeseries, KEEP_TIMESERIES).on_hover_text(format!(
                "write each run's time series into the folder's {TIMESERIES_DIR}/ (case-CCCCC-rRRRR.csv), as \
                 offcrane run writes timeseries.csv; without it only the summaries are kept"
            ));
        });
        ui.horizontal(|ui| {
            let has = self.folder().join(MANIFEST_FILE).exists();
            let r = ui.add_enabled(has && self.job.is_none(), egui::Button::new(OPEN_FOLDER));
            let r = if has {
                r.on_hover_text("read the folder's sweep.csv (and statistics.csv) without running anything")
            } else {
                r.on_disabled_hover_text(format!("the output folder holds no {MANIFEST_FILE}"))
            };
            if r.clicked() {
                self.open_folder();
            }
        });
        egui::CollapsingHeader::new("Merge shards").id_salt("sweep-merge").show(ui, |ui| {
            ui.label(
                "Folders of one sweep run in shards (offcrane sweep --shard I/N, e.g. a Slurm job array), one a \
                 line: merged into the output folder as one machine would have written it (offcrane merge).",
            );
            ui.add(egui::TextEdit::multiline(&mut self.shards_text).desired_rows(3).desired_width(480.0))
                .on_hover_text("shard folders\none folder a line");
            let r = ui.add_enabled(self.job.is_none(), egui::Button::new(MERGE));
            if r.on_hover_text("offcrane merge SHARDS… --out the output folder, then show it").clicked() {
                self.merge_shards();
            }
        });
        if let Some(e) = &self.folder_error {
            ui.label(RichText::new(e).color(Color32::RED));
        }
        let took = self.check.as_ref().map_or(Duration::ZERO, |c| c.took);
        match self.sweep(editor) {
            Ok(s) => {
                let plural = |n: usize, one: &str, many: &str| format!("{n} {}", if n == 1 { one } else { many });
                ui.label(
                    RichText::new(format!(
                        "{} × {} = {}",
                        plural(s.cases.len(), "case", "cases"),
                        plural(s.realisations, "realisation", "realisations"),
                        plural(s.jobs.len(), "run", "runs")
                    ))
                    .strong(),
                )
                .on_hover_text(format!("Sweep::new checked every grid case in {:.1} ms", took.as_secs_f64() * 1e3));
                let warnings: usize = s.cases.iter().map(|c| c.warnings.len()).sum();
                if let Some(c) = s.cases.iter().find(|c| !c.warnings.is_empty()) {
                    ui.label(
                        RichText::new(format!(
                            "{warnings} warnings of the reader; grid case {} ({}): {}",
                            c.index,
                            c.label(),
                            c.warnings[0]
                        ))
                        .color(ORANGE),
                    );
                }
            }
            Err(r) if r.axis.is_none() && !r.realisations => {
                ui.label(RichText::new(r.message).color(Color32::RED));
            }
            Err(_) => {}
        }
    }

    pub(super) fn run_ui(&mut self, ui: &mut Ui, editor: &Editor, waker: &Waker) {
        ui.horizontal(|ui| match &self.job {
            Some(job) => {
                let (done, failed) = (job.done(), job.failed());
                let frac = done as f32 / job.to_run.max(1) as f32;
                let eta = job.eta_s().map_or("–".to_owned(), |s| format!("{s:.0} s"));
                let kept = if job.kept > 0 { format!(" ({} kept from the folder)", job.kept) } else { String::new() };
                let text = if job.is_cancelled() {
                    format!("cancelling: {done} / {} runs done{kept}", job.to_run)
                } else {
                    format!("{done} / {} runs done{kept}, {failed} failed, ETA {eta}", job.to_run)
                };
                ui.add(egui::ProgressBar::new(frac).desired_width(420.0).text(text));
                if ui
                    .button("Cancel")
                    .on_hover_text("stop the runs; the folder keeps the rows of those finished")
                    .clicked()
                {
                    job.cancel();
                }
            }
            None => {
                let problem = self.run_problem(Some(editor));
                let r = ui.add_enabled(problem.is_none(), egui::Button::new(RUN_SWEEP));
                let r = match &problem {
                    Some(p) => r.on_disabled_hover_text(format!("disabled: {p}")),
                    None => r.on_hover_text("prepare the folder and run the sweep on a worker thread"),
                };
                if r.clicked() {
                    self.start(Some(editor), waker);
                }
                if let Some(p) = problem.filter(|p| p.contains(TABLE_FILE)) {
                    ui.label(RichText::new(p).color(ORANGE));
                }
            }
        });
        if let Some(e) = &self.start_error {
            ui.label(RichText::new(e).color(Color32::RED));
        }
    }

    pub(super) fn result_ui(&mut self, ui: &mut Ui, docs: &KeyDocs) {
        let SweepView { result, plot_column, .. } = self;
        let Some(r) = result.as_ref() else {
            ui.label("No sweep has run in this window.");
            return;
        };
        let dir = r.dir.display();
        if let Some(e) = &r.error {
            ui.label(RichText::new(format!("the sweep stopped: {e}")).color(Color32::RED));
        }
        let rows = r.table.as_ref().map_or(0, |t| t.rows.len());
        if r.cancelled {
            ui.label(
                RichText::new(format!(
                    "Cancelled after {} of {} runs: {dir}/{TABLE_FILE} holds the {rows} complete rows of the sweep's \
                     {}. --resume continues: \"{RESUME}\" is ticked, Run the sweep runs the rest.",
                    r.written, r.to_run, r.jobs
                ))
                .color(ORANGE),
            );
        } else if r.opened {
            let merged = match &r.merged {
                Some(m) => format!(
                    "Merged {} rows ({} taken twice, {} runs of the sweep without a row) into {dir}. ",
                    m.rows,
                    m.duplicates,
                    m.missing()
                ),
                None => String::new(),
            };
            let series = if r.kept_timeseries { format!(", time series in {TIMESERIES_DIR}/") } else { String::new() };
            let missing = r.jobs.saturating_sub(rows);
            let text = format!(
                "{merged}Read from {dir}/{TABLE_FILE}, not run here: {rows} rows of the sweep's {} runs ({} failed){series}",
                r.jobs, r.failed
            );
            ui.label(if missing > 0 {
                RichText::new(format!("{text}; {missing} runs have no row yet (\"{RESUME}\" runs them)")).color(ORANGE)
            } else {
                RichText::new(text)
            });
        } else if r.error.is_none() {
            let kept = if r.kept > 0 { format!(", {} kept from the folder", r.kept) } else { String::new() };
            let stats = if r.statistics.is_some() { format!(" and {STATISTICS_FILE}") } else { String::new() };
            let stats = if r.kept_timeseries { format!("{stats}, time series in {TIMESERIES_DIR}/") } else { stats };
            ui.label(format!(
                "{} runs ({} failed{kept}): {rows} rows in {dir}/{TABLE_FILE}{stats}",
                r.written, r.failed
            ))
            .on_hover_text(format!("{:.1} s of wall time, {} cranes assembled", r.wall_s, r.cranes));
        }
        let (Some(table), keys, realisations) = (&r.table, &r.keys, r.realisations) else { return };
        let mut columns: Vec<String> = vec!["grid_case".into()];
        if realisations > 1 {
            columns.extend(["realisation".into(), "seed".into()]);
        }
        columns.extend(keys.iter().cloned());
        columns.push("status".into());
        columns.extend(KEY_COLUMNS.iter().map(|c| c.to_string()));
        ui.strong(format!("{TABLE_FILE}: {} rows", table.rows.len()));
        table_ui(ui, "sweep-table", table, &columns, true);
        if let Some(stats) = &r.statistics {
            ui.add_space(8.0);
            ui.strong(format!("{STATISTICS_FILE}: over the realisations of each case"));
            let mut columns: Vec<String> = vec!["grid_case".into()];
            columns.extend(keys.iter().cloned());
            columns.extend(["attempts", "failed"].map(String::from));
            columns.extend(PROBABILITIES.map(String::from));
            for c in KEY_COLUMNS {
                columns.extend(SHOWN_STATISTICS.iter().map(|s| format!("{c}.{s}")));
            }
            table_ui(ui, "sweep-statistics", stats, &columns, false);
        }
        if !keys.is_empty() && !table.rows.is_empty() {
            ui.add_space(8.0);
            plot_ui(ui, plot_column, table, keys, realisations, docs);
        }
    }
}

/// The plot of the result column `plot_column` (chosen in its menu)
/// against the first axis, a line per value of the second.
pub(super) fn plot_ui(
    ui: &mut Ui,
    plot_column: &mut String,
    table: &Table,
    keys: &[String],
    realisations: usize,
    docs: &KeyDocs,
) {
    ui.horizontal(|ui| {
        ui.strong("Plot");
        egui::ComboBox::from_id_salt("sweep-plot-column").selected_text(&*plot_column).show_ui(ui, |ui| {
            for &c in PLOT_COLUMNS {
                ui.selectable_value(&mut *plot_column, c.to_owned(), c);
            }
        });
        let by = keys.get(1).map(|k| format!(", a line per {k}")).unwrap_or_default();
        let mean = if realisations > 1 { format!(" (mean of the {realisations} realisations)") } else { String::new() };
        ui.label(format!("against {}{by}{mean}", keys[0]));
    });
    let lines = plot_lines(table, keys, &*plot_column);
    let (unit, factor, _) = peak_unit(&*plot_column);
    let y_label = if unit == "–" { plot_column.clone() } else { format!("{} ({unit})", *plot_column) };
    let x_label = match key_unit(docs, &keys[0]) {
        Some(u) => format!("{} ({u})", keys[0]),
        None => keys[0].clone(),
    };
    let Some(lines) = lines else {
        ui.label("Nothing to plot: no run of the table has this column.");
        return;
    };
    let names = lines.x_names.clone();
    let mut plot = Plot::new("sweep-plot")
        .height(PLOT_HEIGHT)
        .x_axis_label(x_label)
        .y_axis_label(y_label)
        .legend(Legend::default());
    if let Some(names) = names {
        plot = plot.x_axis_formatter(move |mark, _| {
            let i = mark.value.round();
            if (mark.value - i).abs() < 1e-9 && i >= 0.0 {
                names.get(i as usize).cloned().unwrap_or_default()
            } else {
                String::new()
            }
        });
    }
    plot.show_steady(ui, |plot| {
        for (k, (name, pts)) in lines.lines.iter().enumerate() {
            let pts: Vec<[f64; 2]> = pts.iter().map(|[x, y]| [*x, y * factor]).collect();
            // The line and its points in one colour, under one legend entry.
            let colour = crate::colours::nth(k);
            plot.line(Line::new(name.as_str(), PlotPoints::from(pts.clone())).color(colour));
            plot.points(Points::new(name.as_str(), pts).radius(3.0).color(colour));
        }
    });
}

/// The menu of the case's keys beside an axis's key field: a search box
/// (the words looked for in the keys and their meanings) over the keys
/// grouped by table ([`key_groups`]), each with its unit, its meaning on
/// hover; a click sets the axis's key.
pub(super) fn key_menu(ui: &mut Ui, i: usize, keys: &[String], axis: &mut AxisText, docs: &KeyDocs) {
    egui::ComboBox::from_id_salt(("sweep-key", i))
        .selected_text("keys")
        .width(60.0)
        .close_behavior(egui::PopupCloseBehavior::CloseOnClickOutside)
        .show_ui(ui, |ui| {
            ui.set_min_width(380.0);
            ui.add(egui::TextEdit::singleline(&mut axis.search).hint_text("search keys").desired_width(360.0))
                .on_hover_text(format!(
                    "axis {} search\nwords looked for in the keys and in their meanings in docs/scenario.md \
                     (e.g. precharge, wave, mass)",
                    i + 1
                ));
            let groups = key_groups(keys, docs, &axis.search);
            if groups.is_empty() {
                ui.weak("no key matches");
            }
            let searching = !axis.search.trim().is_empty();
            let mut chosen = None;
            egui::ScrollArea::vertical().max_height(360.0).show(ui, |ui| {
                for (group, members) in &groups {
                    let header = egui::CollapsingHeader::new(format!("{group} ({})", members.len()))
                        .id_salt(("sweep-key-group", i, *group))
                        .open(searching.then_some(true));
                    header.show(ui, |ui| {
                        for k in members {
                            let doc = docs.lookup(k);
                            let name = k.rsplit('.').next().unwrap_or(k);
                            let text = match key_unit(docs, k) {
                                Some(u) => format!("{name} ({u})"),
                                None => name.to_owned(),
                            };
                            let r = ui.selectable_label(axis.key.trim() == *k, text);
                            let r = match doc {
                                Some(d) => r.on_hover_text(format!("{k}\n{}", d.tooltip())),
                                None => r.on_hover_text(*k),
                            };
                            if r.clicked() {
                                chosen = Some(k.to_string());
                            }
                        }
                    });
                }
            });
            if let Some(k) = chosen {
                axis.key = k;
                axis.search.clear();
                ui.close();
            }
        });
}

/// A table's `columns` (those it has) in a grid that scrolls both ways,
/// only the rows in view drawn; the header stays at the top. A failed
/// run's status is red, its message on hover; every cell's text as
/// written is on hover.
pub(super) fn table_ui(ui: &mut Ui, id: &str, table: &Table, columns: &[String], status: bool) {
    let cols: Vec<(usize, &String)> = columns.iter().filter_map(|c| table.column(c).map(|i| (i, c))).collect();
    let error_col = table.column("error");
    let status_col = table.column("status");
    let row_height = ui.spacing().interact_size.y;
    let n = table.rows.len();
    egui::ScrollArea::both().id_salt(id).max_height(TABLE_HEIGHT).auto_shrink([false, true]).show_rows(
        ui,
        row_height,
        n + 1,
        |ui, range| {
            egui::Grid::new((id, "grid")).striped(true).min_row_height(row_height).show(ui, |ui| {
                for (_, name) in &cols {
                    ui.strong(column_title(name));
                }
                ui.end_row();
                let first = range.start.min(n);
                for r in &table.rows[first..range.end.saturating_sub(1).clamp(first, n)] {
                    for (i, name) in &cols {
                        let cell = &r.cells[*i];
                        let text = cell_text(name, cell);
                        let failed = status && Some(*i) == status_col && cell == FAILED;
                        if failed {
                            let why = error_col.map(|e| r.cells[e].clone()).unwrap_or_default();
                            ui.label(RichText::new(text).color(Color32::RED)).on_hover_text(why);
                        } else if text != *cell {
                            ui.label(text).on_hover_text(cell.as_str());
                        } else {
                            ui.label(text);
                        }
                    }
                    ui.end_row();
                }
            });
        },
    );
}
