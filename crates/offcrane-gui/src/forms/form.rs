//! The editor's widgets: its panel (the library's verdict, the forms or
//! the TOML text), a field drawn elsewhere (the sea tab), the forms' one
//! frame ([`Form`]), and the line that says whether a study reads the
//! case as edited from its file.

use super::*;

/// The colour of warnings.
const ORANGE: Color32 = Color32::from_rgb(180, 120, 0);

impl Editor {
    /// A key that the library's error names and the forms cannot show or
    /// drop: a missing key (e.g. `load.below_tip_m` once `load.start` is
    /// "in_air") gets an Add button that puts in its documented default,
    /// or 0 (or "" for a key without a unit) for the user to edit; a key
    /// present that is optional (it has a documented default, e.g.
    /// `load.slack_m`, which only some starts take) gets a Remove button.
    fn key_fix_ui(&mut self, ui: &mut Ui, docs: &KeyDocs) {
        let Some(field) = self.error.as_ref().and_then(|e| e.field.clone()) else { return };
        let doc = docs.lookup(&field);
        let tip = doc.map(|d| d.tooltip()).unwrap_or_default();
        if self.get(&field).is_none() {
            let value = match doc {
                Some(d) => match d.default.trim().parse::<f64>() {
                    Ok(v) => Value::Float(v),
                    Err(_) if d.unit == "–" => Value::String(String::new()),
                    Err(_) => Value::Float(0.0),
                },
                None => Value::Float(0.0),
            };
            if ui.button(format!("Add {field}")).on_hover_text(tip).clicked() {
                self.apply(Edit::Set(field, value));
            }
        } else if doc.is_some_and(|d| d.default.trim() != "required")
            && ui.button(format!("Remove {field}")).on_hover_text(format!("use its default\n{tip}")).clicked()
        {
            self.apply(Edit::Remove(field));
        }
    }

    /// The message beside the field at `path`: text that is not a number,
    /// or the library's refusal naming that key.
    pub fn message(&self, path: &str) -> Option<String> {
        if let Some(m) = self.bad_numbers.get(path) {
            return Some(m.clone());
        }
        self.error.as_ref().filter(|e| e.field.as_deref() == Some(path)).map(|e| e.message.clone())
    }

    /// One field of the forms outside the scenario panel (the sea tab):
    /// in three cells of a grid, the key's name `label` (with its tooltip),
    /// the text field of the value at `path` (a number, a string or an
    /// array of numbers; its tooltip starts with `path`, as in the
    /// scenario panel), and the message beside it. An edit is applied and
    /// validated at once. Draws nothing if the key is absent.
    pub fn field_ui(&mut self, ui: &mut Ui, docs: &KeyDocs, path: &str, label: &str) {
        let Some(v) = self.get(path).cloned() else { return };
        self.with_form(docs, |form, _| form.leaf(ui, path, label, &v));
    }

    /// Draws with a [`Form`] on the editor's field texts, marks and the
    /// library's error (`draw` gets the edited table too), then applies
    /// and validates the edits the form collected.
    fn with_form(&mut self, docs: &KeyDocs, draw: impl FnOnce(&mut Form<'_>, &Table)) {
        let mut form = Form {
            texts: &mut self.texts,
            bad: &self.bad_numbers,
            error: self.error.as_ref(),
            docs,
            edits: Vec::new(),
        };
        draw(&mut form, &self.table);
        let edits = form.edits;
        for e in edits {
            self.apply(e);
        }
    }

    /// The editor's panel: the library's verdict, then the forms or the
    /// TOML text.
    pub fn ui(&mut self, ui: &mut Ui, docs: &KeyDocs) {
        if let Some(p) = self.problem() {
            ui.label(RichText::new(p).color(Color32::RED));
        } else {
            ui.label(RichText::new("Scenario valid").color(Color32::DARK_GREEN));
        }
        self.key_fix_ui(ui, docs);
        for w in &self.warnings {
            ui.label(RichText::new(format!("warning: {w}")).color(Color32::from_rgb(180, 120, 0)));
        }
        let mut show_toml = self.toml_text.is_some();
        ui.horizontal(|ui| {
            ui.selectable_value(&mut show_toml, false, "Forms");
            ui.selectable_value(&mut show_toml, true, "TOML");
        });
        if show_toml != self.toml_text.is_some() {
            self.toml_text = show_toml.then(|| table_text(&self.table));
            self.toml_error = None;
            self.texts.clear();
            self.bad_numbers.clear();
        }
        ui.separator();
        if let Some(text) = &mut self.toml_text {
            let changed = ui.add(egui::TextEdit::multiline(text).code_editor().desired_width(f32::INFINITY)).changed();
            if changed {
                match toml::from_str::<Table>(text) {
                    Ok(t) => {
                        self.given = t.clone();
                        self.table = t;
                        self.toml_error = None;
                        self.revalidate();
                    }
                    Err(e) => self.toml_error = Some(format!("TOML: {}", e.to_string().replace('\n', " "))),
                }
            }
            return;
        }
        self.with_form(docs, |form, table| form.table(ui, "", table));
    }
}

/// The line that says which case the `study` (`sweep`, `study`) runs: the
/// case as edited, whose folder records it as `case.toml` (its errors in
/// red instead, if it has any); with edits the file does not hold, "Save
/// the case" (as File > Save). Returns whether that was clicked.
pub fn case_file_ui(ui: &mut Ui, editor: &Editor, study: &str) -> bool {
    let mut save = false;
    let record = CaseTable::RECORD_FILE;
    let file = editor.file.display();
    if let Some(p) = editor.study_problem() {
        ui.label(RichText::new(p).color(Color32::RED));
    } else if editor.unsaved() {
        ui.horizontal_wrapped(|ui| {
            ui.label(
                RichText::new(format!(
                    "The {study} runs the case as edited, with edits not saved to {file}; its folder records the case \
                 as {record}."
                ))
                .color(ORANGE),
            );
            if ui.button("Save the case").on_hover_text("as File > Save: write the case file").clicked() {
                save = true;
            }
        });
    } else {
        ui.label(format!("The {study} runs the case as in {file}; its folder records the case as {record}."));
    }
    save
}

/// One frame of the forms.
pub(super) struct Form<'a> {
    texts: &'a mut HashMap<String, String>,
    bad: &'a BTreeMap<String, String>,
    error: Option<&'a FieldError>,
    docs: &'a KeyDocs,
    edits: Vec<Edit>,
}

pub(super) fn join(prefix: &str, key: &str) -> String {
    if prefix.is_empty() {
        key.to_owned()
    } else {
        format!("{prefix}.{key}")
    }
}

impl Form<'_> {
    /// The message beside the field at `path`, if any.
    fn message(&self, path: &str) -> Option<String> {
        if let Some(m) = self.bad.get(path) {
            return Some(m.clone());
        }
        self.error.filter(|e| e.field.as_deref() == Some(path)).map(|e| e.message.clone())
    }

    fn order(&self, path: &str, v: &Value) -> usize {
        match v {
            Value::Table(_) => self.docs.table_order(path).unwrap_or(usize::MAX),
            _ => self.docs.lookup(path).map_or(usize::MAX, |d| d.order),
        }
    }

    fn table(&mut self, ui: &mut Ui, prefix: &str, table: &Table) {
        let mut keys: Vec<(&String, &Value)> = table.iter().collect();
        keys.sort_by_key(|(k, v)| self.order(&join(prefix, k), v));
        let leaves: Vec<_> = keys.iter().filter(|(k, v)| !v.is_table() && !is_terms(k, v)).collect();
        if !leaves.is_empty() {
            egui::Grid::new(("form", prefix)).num_columns(3).striped(true).show(ui, |ui| {
                for (k, v) in leaves {
                    let path = join(prefix, k);
                    self.leaf(ui, &path, k, v);
                    ui.end_row();
                }
            });
        }
        for (k, v) in keys.iter().filter(|(k, v)| is_terms(k, v)) {
            let path = join(prefix, k);
            self.terms(ui, &path, k, v);
        }
        for (k, v) in keys.iter().filter(|(_, v)| v.is_table()) {
            let path = join(prefix, k);
            let title = format!("[{path}]");
            let t = v.as_table().expect("filtered");
            // The sea state's tables have their own forms in the sea tab.
            let open = !SEA_TABLES.contains(&path.as_str());
            egui::CollapsingHeader::new(title).id_salt(&path).default_open(open).show(ui, |ui| {
                self.table(ui, &path, t);
            });
        }
    }

    /// A series of terms (`vessel.heave`): an array of tables, or an empty
    /// array of a key that takes terms.
    fn terms(&mut self, ui: &mut Ui, path: &str, key: &str, v: &Value) {
        let items = v.as_array().expect("terms are arrays");
        let header = format!("{key} ({} terms)", items.len());
        let resp = egui::CollapsingHeader::new(header).id_salt(path).default_open(true).show(ui, |ui| {
            for (i, item) in items.iter().enumerate() {
                let ipath = format!("{path}[{i}]");
                ui.horizontal(|ui| {
                    ui.label(format!("{key}[{i}]"));
                    if ui.small_button("remove").on_hover_text("remove this term").clicked() {
                        self.edits.push(Edit::Remove(ipath.clone()));
                    }
                });
                if let Some(t) = item.as_table() {
                    ui.indent(&ipath, |ui| self.table(ui, &ipath, t));
                }
            }
            if let Some(term) = new_term(key) {
                if ui.small_button("add term").clicked() {
                    self.edits.push(Edit::Push(path.to_owned(), term));
                }
            }
        });
        if let Some(doc) = self.docs.lookup(path) {
            resp.header_response.on_hover_text(doc.tooltip());
        }
        if let Some(m) = self.message(path) {
            ui.label(RichText::new(m).color(Color32::RED));
        }
    }

    fn leaf(&mut self, ui: &mut Ui, path: &str, key: &str, v: &Value) {
        let label = ui.label(key);
        let tip = self.docs.lookup(path).map(|d| d.tooltip());
        if let Some(tip) = &tip {
            label.clone().on_hover_text(tip.as_str());
        }
        // A long array (a load chart's table) wraps three fields to a row,
        // so that it does not widen the panel.
        if let Value::Array(a) = v.clone() {
            if a.len() > 3 {
                ui.scope(|ui| {
                    ui.set_max_width(3.0 * 78.0);
                    ui.horizontal_wrapped(|ui| {
                        for (i, e) in a.iter().enumerate() {
                            let ipath = format!("{path}[{i}]");
                            self.text_field(ui, &ipath, e, 70.0, tip.as_deref());
                        }
                    });
                });
                self.leaf_messages(ui, path, v);
                return;
            }
        }
        ui.horizontal(|ui| match v {
            Value::Boolean(b) => {
                let mut b = *b;
                let r = ui.checkbox(&mut b, "").labelled_by(label.id);
                if r.changed() {
                    self.edits.push(Edit::Set(path.to_owned(), Value::Boolean(b)));
                }
            }
            Value::Array(a) => {
                for (i, e) in a.iter().enumerate() {
                    let ipath = format!("{path}[{i}]");
                    self.text_field(ui, &ipath, e, 70.0, tip.as_deref());
                }
            }
            Value::Integer(_) | Value::Float(_) | Value::String(_) => {
                let width = if v.is_str() { 200.0 } else { 110.0 };
                self.text_field(ui, path, v, width, tip.as_deref());
            }
            other => {
                ui.label(other.to_string());
            }
        });
        self.leaf_messages(ui, path, v);
    }

    /// The messages of a leaf's key and of an array's elements, in the
    /// grid's last column.
    fn leaf_messages(&mut self, ui: &mut Ui, path: &str, v: &Value) {
        let mut msgs: Vec<String> = self.message(path).into_iter().collect();
        if let Value::Array(a) = v {
            msgs.extend((0..a.len()).filter_map(|i| self.message(&format!("{path}[{i}]"))));
        }
        if msgs.is_empty() {
            ui.label("");
        } else {
            ui.label(RichText::new(msgs.join("; ")).color(Color32::RED));
        }
    }

    /// A text field for a number or string; its placeholder and the first
    /// line of its tooltip are the dotted key path.
    fn text_field(&mut self, ui: &mut Ui, path: &str, v: &Value, width: f32, tip: Option<&str>) {
        let text = self.texts.entry(path.to_owned()).or_insert_with(|| match v {
            Value::String(s) => s.clone(),
            other => number_text(other).unwrap_or_else(|| other.to_string()),
        });
        let bad = self.bad.contains_key(path) || self.error.is_some_and(|e| e.field.as_deref() == Some(path));
        // At least `width` wide: in a grid cell the available width is the
        // column's width of the last frame, which would otherwise never grow.
        let mut edit =
            egui::TextEdit::singleline(text).hint_text(path).desired_width(width).min_size(egui::vec2(width, 0.0));
        if bad {
            edit = edit.text_color(Color32::RED);
        }
        // The tooltip starts with the dotted key (it also names the field
        // for accessibility, and so for the tests).
        let tip = match tip {
            Some(tip) => format!("{path}\n{tip}"),
            None => path.to_owned(),
        };
        let r = ui.add(edit).on_hover_text(tip);
        if r.changed() {
            self.edits.push(Edit::Text(path.to_owned(), text.clone()));
        }
    }
}

/// The tables of the sea state, shown closed in the scenario panel (the
/// sea tab edits them).
pub const SEA_TABLES: [&str; 3] = ["sea", "vessel.raos", "base.raos"];

/// Whether a value is a series of terms (shown as a group, not a field).
pub(super) fn is_terms(key: &str, v: &Value) -> bool {
    match v {
        Value::Array(a) if a.is_empty() => new_term(key).is_some(),
        Value::Array(a) => a.iter().all(Value::is_table),
        _ => false,
    }
}
