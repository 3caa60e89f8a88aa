//! The scenario editor: the scenario's self-contained TOML form
//! (`offcrane::scenario::to_toml`, crane inline) held as a TOML table and
//! shown as nested groups of fields. Every edit re-reads the whole text
//! with `parse_scenario` and `Scenario::validate`; the library's message is
//! shown beside the field whose dotted key it names, and the scenario is
//! runnable only while there is none.

use std::collections::{BTreeMap, HashMap};
use std::path::{Path, PathBuf};

use egui::{Color32, RichText, Ui};
use offcrane::scenario::{parse_scenario, to_toml};
use offcrane::Scenario;
use toml::{Table, Value};

use crate::docs::KeyDocs;

/// Why the edited scenario is refused: the library's key and message.
#[derive(Debug, Clone, PartialEq)]
pub struct FieldError {
    /// Dotted key path named by the library, if any.
    pub field: Option<String>,
    /// The rule broken and the value.
    pub message: String,
    /// The whole error line as the library displays it.
    pub display: String,
}

/// One step of a dotted key path.
#[derive(Debug, Clone, PartialEq)]
enum Seg {
    Key(String),
    Index(usize),
}

fn parse_path(path: &str) -> Vec<Seg> {
    let mut segs = Vec::new();
    for part in path.split('.') {
        let mut it = part.split('[');
        if let Some(key) = it.next() {
            segs.push(Seg::Key(key.to_owned()));
        }
        for idx in it {
            if let Ok(i) = idx.trim_end_matches(']').parse() {
                segs.push(Seg::Index(i));
            }
        }
    }
    segs
}

fn child<'a>(v: &'a mut Value, seg: &Seg) -> Option<&'a mut Value> {
    match (v, seg) {
        (Value::Table(t), Seg::Key(k)) => t.get_mut(k),
        (Value::Array(a), Seg::Index(i)) => a.get_mut(*i),
        _ => None,
    }
}

/// An edit made in the form, applied after the frame's widgets.
#[derive(Debug, Clone, PartialEq)]
pub enum Edit {
    /// The text of a number or string field changed.
    Text(String, String),
    /// A value set (boolean, choice).
    Set(String, Value),
    /// A key or array element removed.
    Remove(String),
    /// An element appended to an array.
    Push(String, Value),
}

/// The scenario being edited.
pub struct Editor {
    table: Table,
    /// The case file's path, for messages (and a crane file named by path).
    pub file: PathBuf,
    /// Texts of the number and string fields, by dotted path.
    texts: HashMap<String, String>,
    /// Number fields whose text is not a number.
    bad_numbers: BTreeMap<String, String>,
    scenario: Option<Scenario>,
    error: Option<FieldError>,
    warnings: Vec<String>,
    /// The TOML view's text while it is shown (`None`: the forms).
    toml_text: Option<String>,
    toml_error: Option<String>,
    /// The scenario as its file holds it (when opened or last saved), if
    /// the library accepted it then.
    saved: Option<Scenario>,
}

/// The TOML text of a table.
fn table_text(table: &Table) -> String {
    toml::to_string(table).unwrap_or_default()
}

/// The text a number field starts with.
fn number_text(v: &Value) -> Option<String> {
    match v {
        Value::Integer(i) => Some(i.to_string()),
        Value::Float(f) => Some(f.to_string()),
        _ => None,
    }
}

/// A term of a motion series, for "add term".
fn new_term(key: &str) -> Option<Value> {
    let amplitude = match key {
        "surge" | "sway" | "heave" => "amplitude_m",
        "roll" | "pitch" | "yaw" => "amplitude_deg",
        _ => return None,
    };
    let mut t = Table::new();
    t.insert(amplitude.into(), Value::Float(0.0));
    t.insert("period_s".into(), Value::Float(10.0));
    t.insert("phase_rad".into(), Value::Float(0.0));
    Some(Value::Table(t))
}

/// The RAO files of `[vessel.raos]` and `[base.raos]` in `table`, which
/// the library keeps by their absolute paths, named relative to the folder
/// of the case file `file` when they lie in it (as the case file itself
/// names them; `app::keep_rao_files` turns them absolute again when the
/// case is saved elsewhere).
fn relative_rao_files(table: &mut Table, file: &Path) {
    let Some(folder) = file.parent().map(|p| if p.as_os_str().is_empty() { Path::new(".") } else { p }) else {
        return;
    };
    let Ok(folder) = folder.canonicalize() else { return };
    for frame in ["vessel", "base"] {
        let Some(Value::Table(raos)) = table.get_mut(frame).and_then(|f| f.get_mut("raos")) else { continue };
        let Some(Value::String(path)) = raos.get("file") else { continue };
        let Ok(full) = Path::new(path).canonicalize() else { continue };
        if let Ok(rest) = full.strip_prefix(&folder) {
            raos.insert("file".into(), Value::String(rest.display().to_string()));
        }
    }
}

impl Editor {
    /// An editor on `scenario`, read from (or to be saved as) `file`.
    pub fn new(scenario: &Scenario, file: &Path) -> Self {
        let mut table: Table = toml::from_str(&to_toml(scenario)).expect("to_toml writes valid TOML");
        relative_rao_files(&mut table, file);
        let mut editor = Editor {
            table,
            file: file.to_owned(),
            texts: HashMap::new(),
            bad_numbers: BTreeMap::new(),
            scenario: None,
            error: None,
            warnings: Vec::new(),
            toml_text: None,
            toml_error: None,
            saved: None,
        };
        editor.revalidate();
        editor.saved = editor.scenario.clone();
        editor
    }

    /// Records that the file holds the case as it is now (after a save
    /// to [`Editor::file`]).
    pub fn mark_saved(&mut self) {
        self.saved = self.scenario.clone();
    }

    /// Why the case file is not the case being edited, for a `study`
    /// (`sweep`, `study`) that reads the file: the case has errors, or
    /// edits not saved.
    pub fn file_problem(&self, study: &str) -> Option<String> {
        if let Some(p) = self.problem() {
            return Some(format!("the case has errors: {p}"));
        }
        (self.saved.is_none() || self.saved != self.scenario).then(|| {
            format!(
                "the case has unsaved edits: the {study} reads the case file {}; save the case first",
                self.file.display()
            )
        })
    }

    /// Re-reads the edited text with the library.
    fn revalidate(&mut self) {
        let text = table_text(&self.table);
        self.warnings.clear();
        match parse_scenario(&text, &self.file) {
            Ok(loaded) => match loaded.scenario.validate() {
                Ok(more) => {
                    self.warnings = loaded.warnings;
                    self.warnings.extend(more);
                    self.scenario = Some(loaded.scenario);
                    self.error = None;
                }
                Err(e) => {
                    self.scenario = None;
                    self.error = Some(FieldError {
                        field: Some(e.key.clone()),
                        message: e.message.clone(),
                        display: e.to_string(),
                    });
                }
            },
            Err(e) => {
                self.scenario = None;
                self.error =
                    Some(FieldError { field: e.field.clone(), message: e.message.clone(), display: e.to_string() });
            }
        }
    }

    /// The edited scenario, if the library accepts it.
    pub fn scenario(&self) -> Option<&Scenario> {
        self.scenario.as_ref()
    }

    /// The scenario if it can be run: accepted, and no field holds text
    /// that is not a number.
    pub fn runnable(&self) -> Option<&Scenario> {
        if self.bad_numbers.is_empty() && self.toml_error.is_none() {
            self.scenario.as_ref()
        } else {
            None
        }
    }

    /// The library's error, if it refuses the edited scenario.
    pub fn error(&self) -> Option<&FieldError> {
        self.error.as_ref()
    }

    /// Why the scenario cannot be run, in one line.
    pub fn problem(&self) -> Option<String> {
        if let Some((path, msg)) = self.bad_numbers.iter().next() {
            return Some(format!("{path}: {msg}"));
        }
        if let Some(e) = &self.toml_error {
            return Some(e.clone());
        }
        self.error.as_ref().map(|e| e.display.clone())
    }

    /// The library's warnings on the accepted scenario.
    pub fn warnings(&self) -> &[String] {
        &self.warnings
    }

    /// The value at a dotted path.
    pub fn get(&self, path: &str) -> Option<&Value> {
        let segs = parse_path(path);
        let (first, rest) = segs.split_first()?;
        let Seg::Key(k) = first else { return None };
        let mut v = self.table.get(k)?;
        for seg in rest {
            v = match (v, seg) {
                (Value::Table(t), Seg::Key(k)) => t.get(k)?,
                (Value::Array(a), Seg::Index(i)) => a.get(*i)?,
                _ => return None,
            };
        }
        Some(v)
    }

    fn get_mut(&mut self, segs: &[Seg]) -> Option<&mut Value> {
        let (first, rest) = segs.split_first()?;
        let Seg::Key(k) = first else { return None };
        let mut v = self.table.get_mut(k)?;
        for seg in rest {
            v = child(v, seg)?;
        }
        Some(v)
    }

    /// Applies one edit and re-validates. A number field's text that is
    /// not a number keeps the last value and marks the field.
    pub fn apply(&mut self, edit: Edit) {
        match edit {
            Edit::Text(path, text) => {
                let old = self.get(&path).cloned();
                self.texts.insert(path.clone(), text.clone());
                let new = match old {
                    Some(Value::String(_)) => Some(Value::String(text)),
                    Some(Value::Integer(_)) | Some(Value::Float(_)) => {
                        let t = text.trim();
                        match (t.parse::<i64>(), t.parse::<f64>()) {
                            (Ok(i), _) if matches!(old, Some(Value::Integer(_))) => Some(Value::Integer(i)),
                            (_, Ok(f)) => Some(Value::Float(f)),
                            _ => {
                                self.bad_numbers.insert(path.clone(), format!("not a number: {t:?}"));
                                None
                            }
                        }
                    }
                    _ => None,
                };
                if let Some(v) = new {
                    self.bad_numbers.remove(&path);
                    self.set_value(&path, v);
                }
            }
            Edit::Set(path, v) => {
                self.texts.clear();
                self.bad_numbers.clear();
                self.set_value(&path, v);
            }
            Edit::Remove(path) => {
                self.texts.clear();
                self.bad_numbers.clear();
                let mut segs = parse_path(&path);
                if let Some(last) = segs.pop() {
                    let parent = if segs.is_empty() { None } else { self.get_mut(&segs) };
                    match (parent, last) {
                        (None, Seg::Key(k)) if segs.is_empty() => {
                            self.table.remove(&k);
                        }
                        (Some(Value::Table(t)), Seg::Key(k)) => {
                            t.remove(&k);
                        }
                        (Some(Value::Array(a)), Seg::Index(i)) if i < a.len() => {
                            a.remove(i);
                        }
                        _ => {}
                    }
                }
            }
            Edit::Push(path, v) => {
                self.texts.clear();
                self.bad_numbers.clear();
                if let Some(Value::Array(a)) = self.get_mut(&parse_path(&path)) {
                    a.push(v);
                }
            }
        }
        // The TOML view, if shown, follows edits made elsewhere (the quick toggles).
        if self.toml_text.is_some() {
            self.toml_text = Some(table_text(&self.table));
            self.toml_error = None;
        }
        self.revalidate();
    }

    /// Sets the value at `path`, creating the key (and tables on the way)
    /// if missing.
    fn set_value(&mut self, path: &str, v: Value) {
        fn set_in(t: &mut Table, segs: &[Seg], v: Value) {
            match segs {
                [Seg::Key(k)] => {
                    t.insert(k.clone(), v);
                }
                [Seg::Key(k), Seg::Index(i), rest @ ..] => {
                    if let Some(Value::Array(a)) = t.get_mut(k) {
                        if rest.is_empty() {
                            if *i < a.len() {
                                a[*i] = v;
                            }
                        } else if let Some(Value::Table(e)) = a.get_mut(*i) {
                            set_in(e, rest, v);
                        }
                    }
                }
                [Seg::Key(k), rest @ ..] if !rest.is_empty() => {
                    let e = t.entry(k.clone()).or_insert_with(|| Value::Table(Table::new()));
                    if let Value::Table(e) = e {
                        set_in(e, rest, v);
                    }
                }
                _ => {}
            }
        }
        set_in(&mut self.table, &parse_path(path), v);
    }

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

/// One frame of the forms.
struct Form<'a> {
    texts: &'a mut HashMap<String, String>,
    bad: &'a BTreeMap<String, String>,
    error: Option<&'a FieldError>,
    docs: &'a KeyDocs,
    edits: Vec<Edit>,
}

fn join(prefix: &str, key: &str) -> String {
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
fn is_terms(key: &str, v: &Value) -> bool {
    match v {
        Value::Array(a) if a.is_empty() => new_term(key).is_some(),
        Value::Array(a) => a.iter().all(Value::is_table),
        _ => false,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn lc2() -> Editor {
        let p = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples/lc2.toml");
        Editor::new(&offcrane::load_scenario(&p).unwrap().scenario, &p)
    }

    #[test]
    fn edits_inside_a_series_are_named_by_their_dotted_key() {
        let mut e = lc2();
        assert!(e.runnable().is_some(), "{:?}", e.problem());
        e.apply(Edit::Text("vessel.heave[0].period_s".into(), "-1".into()));
        assert_eq!(e.get("vessel.heave[0].period_s"), Some(&Value::Float(-1.0)));
        assert_eq!(e.error().unwrap().field.as_deref(), Some("vessel.heave[0].period_s"));
        assert!(e.runnable().is_none());
        e.apply(Edit::Text("vessel.heave[0].period_s".into(), "6".into()));
        assert!(e.runnable().is_some(), "{:?}", e.problem());

        e.apply(Edit::Push("vessel.heave".into(), new_term("heave").unwrap()));
        assert_eq!(e.get("vessel.heave[1].period_s"), Some(&Value::Float(10.0)));
        assert!(e.runnable().is_some(), "{:?}", e.problem());
        e.apply(Edit::Remove("vessel.heave[1]".into()));
        assert!(e.get("vessel.heave[1]").is_none());
        assert!(e.get("vessel.heave[0]").is_some());
    }

    #[test]
    fn text_that_is_not_a_number_keeps_the_value_and_blocks_the_run() {
        let mut e = lc2();
        e.apply(Edit::Text("load.mass_kg".into(), "18 t".into()));
        assert_eq!(e.get("load.mass_kg"), Some(&Value::Float(18000.0)));
        assert!(e.scenario().is_some());
        assert!(e.runnable().is_none());
        assert_eq!(e.problem().unwrap(), "load.mass_kg: not a number: \"18 t\"");
        e.apply(Edit::Text("load.mass_kg".into(), " 2e4 ".into()));
        assert_eq!(e.scenario().unwrap().case.load.mass, 20000.0);
        assert!(e.runnable().is_some());
        // An element count stays an integer.
        e.apply(Edit::Set("structure.boom_elements".into(), Value::Integer(2)));
        e.apply(Edit::Text("structure.boom_elements".into(), "5".into()));
        assert_eq!(e.get("structure.boom_elements"), Some(&Value::Integer(5)));
        assert_eq!(e.scenario().unwrap().case.structure.boom, 5);
    }
}
