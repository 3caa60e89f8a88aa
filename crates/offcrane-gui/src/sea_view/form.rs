//! The sea tab's forms: the keys of `[sea]`, `[vessel.raos]` and
//! `[base.raos]` with the library's rules of which apply and what a key
//! left out is (`offcrane::scenario::sea_keys`), and the choices that
//! edit several keys at once.

use super::*;
use offcrane::scenario::sea_keys;

/// How a key of the sea forms is edited.
#[derive(Clone, Copy)]
pub(super) enum FieldKind {
    /// A number, a string or an array of numbers in a text field.
    Text,
    /// One of these strings.
    Choice(&'static [&'static str]),
}

/// A key of the forms: name, how it is edited, whether it has a default
/// (so it may be left out).
pub(super) struct Key(&'static str, FieldKind, bool);

pub(super) const SEA_KEYS: &[Key] = &[
    Key("record", FieldKind::Text, false),
    Key("record_start_s", FieldKind::Text, true),
    Key("record_point_m", FieldKind::Text, true),
    Key("spectrum", FieldKind::Choice(&["jonswap", "pierson-moskowitz"]), false),
    Key("hs_m", FieldKind::Text, false),
    Key("tp_s", FieldKind::Text, false),
    Key("tz_s", FieldKind::Text, false),
    Key("gamma", FieldKind::Text, true),
    Key("heading_deg", FieldKind::Text, false),
    Key("components", FieldKind::Text, true),
    Key("omega_min_rad_s", FieldKind::Text, true),
    Key("omega_max_rad_s", FieldKind::Text, true),
    Key("discretisation", FieldKind::Choice(&["equal_energy", "equal_width"]), true),
    Key("seed", FieldKind::Text, true),
];

pub(super) const RAO_KEYS: &[Key] = &[
    Key("file", FieldKind::Text, false),
    Key("format", FieldKind::Choice(&["csv", "wamit"]), true),
    Key("phase", FieldKind::Choice(&["lead", "lag"]), true),
    Key("heading", FieldKind::Choice(&["going_to", "coming_from"]), true),
    Key("ulen_m", FieldKind::Text, false),
    Key("origin_m", FieldKind::Text, true),
];

pub(super) fn str_at<'a>(editor: &'a Editor, path: &str) -> Option<&'a str> {
    editor.get(path).and_then(Value::as_str)
}

/// Whether a key of the forms applies to the case as it stands (the
/// library's rule, `sea_keys::applies`).
pub(super) fn applies(editor: &Editor, table: &str, key: &str) -> bool {
    sea_keys::applies(editor.table(), table, key)
}

/// The value the library uses for a key left out (`sea_keys::default_of`,
/// from the accepted scenario), to be put into the form by "set".
pub(super) fn resolved(scenario: Option<&Scenario>, table: &str, key: &str) -> Option<Value> {
    sea_keys::default_of(scenario, table, key)
}

/// The edits that go with choosing `choice` for `path`: γ dropped for
/// Pierson–Moskowitz; the CSV conventions dropped and ULEN asked for with
/// WAMIT, and the reverse.
pub(super) fn choice_edits(editor: &Editor, table: &str, key: &str, choice: &str) -> Vec<Edit> {
    let mut edits = vec![Edit::Set(format!("{table}.{key}"), Value::String(choice.to_owned()))];
    let drop = |k: &str, edits: &mut Vec<Edit>| {
        let p = format!("{table}.{k}");
        if editor.get(&p).is_some() {
            edits.push(Edit::Remove(p));
        }
    };
    match (key, choice) {
        ("spectrum", "pierson-moskowitz") => drop("gamma", &mut edits),
        ("format", "wamit") => {
            drop("phase", &mut edits);
            drop("heading", &mut edits);
            edits.push(Edit::Set(format!("{table}.ulen_m"), Value::Float(1.0)));
        }
        ("format", "csv") => drop("ulen_m", &mut edits),
        _ => {}
    }
    edits
}

/// The form of one table of the tab (`sea`, `vessel.raos`, `base.raos`):
/// its name, the period choice or whether the RAO file is found, and a
/// row per key that applies.
pub(super) fn table_form(ui: &mut Ui, editor: &mut Editor, docs: &KeyDocs, table: &str, keys: &[Key]) {
    ui.strong(format!("[{table}]"));
    let dir = editor.file.parent().unwrap_or(Path::new("")).to_path_buf();
    let found = |ui: &mut Ui, file: &str, what: &str| {
        let path = dir.join(file);
        let tip = format!("file is relative to the case file's folder: {}", path.display());
        if path.is_file() {
            ui.label(format!("the {what} is found")).on_hover_text(tip);
        } else {
            ui.label(RichText::new(format!("no such {what}")).color(Color32::RED)).on_hover_text(tip);
        }
    };
    if table == "sea" {
        source_choice_ui(ui, editor);
        match str_at(editor, "sea.record").map(str::to_owned) {
            Some(file) => found(ui, &file, "record file"),
            None => period_choice_ui(ui, editor),
        }
    } else if let Some(file) = str_at(editor, &format!("{table}.file")) {
        found(ui, file, "RAO file");
    }
    egui::Grid::new(("sea-form", table)).num_columns(4).striped(true).show(ui, |ui| {
        for Key(key, kind, optional) in keys {
            if !applies(editor, table, key) {
                continue;
            }
            key_row(ui, editor, docs, table, key, *kind, *optional);
            ui.end_row();
        }
    });
}

/// The checkbox that stands the crane on a floating installation (adds
/// `[base.raos]`) or on a fixed platform (removes it).
pub(super) fn floating_base_ui(ui: &mut Ui, editor: &mut Editor) {
    let mut floating = editor.get("base.raos").is_some();
    let r = ui.checkbox(&mut floating, FLOATING_BASE).on_hover_text(
        "ticked: the crane base {A} moves with the waves through its RAOs ([base.raos], at first the shipped 80 m \
         supply vessel's, its RAO origin straight below the pedestal foot on the supply vessel's still waterline; \
         the base's own series and drift are removed); unticked: [base.raos] is removed and the crane stands on a \
         fixed platform",
    );
    if r.changed() {
        let edits = if floating { add_base_raos_edits(editor) } else { remove_base_raos_edits(editor) };
        for e in edits {
            editor.apply(e);
        }
    }
}

/// The choice between a spectrum's realisation and a recorded elevation.
pub(super) fn source_choice_ui(ui: &mut Ui, editor: &mut Editor) {
    let recorded = editor.get("sea.record").is_some();
    let mut choice = recorded;
    ui.horizontal(|ui| {
        ui.label("sea from");
        ui.radio_value(&mut choice, false, "a spectrum").on_hover_text("a realisation of JONSWAP or Pierson–Moskowitz");
        ui.radio_value(&mut choice, true, RECORD_SOURCE).on_hover_text(
            "a CSV of t_s and wave_elevation_m (e.g. offcrane sea's motion.csv), turned into components by its \
             Fourier transform",
        );
    });
    if choice != recorded {
        for e in source_edits(editor, choice) {
            editor.apply(e);
        }
    }
}

/// The choice between giving Tp and Tz.
pub(super) fn period_choice_ui(ui: &mut Ui, editor: &mut Editor) {
    let tz = editor.get("sea.tz_s").is_some();
    let mut choice = tz;
    ui.horizontal(|ui| {
        ui.label("period given as");
        ui.radio_value(&mut choice, false, "peak period Tp");
        ui.radio_value(&mut choice, true, "zero-crossing period Tz");
    });
    if choice == tz {
        return;
    }
    let state = editor.scenario().and_then(|s| s.case.sea.as_ref()).map(|s| s.state.clone());
    let (set, remove, value) = if choice {
        let v = state.map(|s| s.tp * excitation::tz_over_tp(s.gamma));
        ("sea.tz_s", "sea.tp_s", v.or_else(|| editor.get("sea.tp_s").and_then(Value::as_float)))
    } else {
        ("sea.tp_s", "sea.tz_s", state.map(|s| s.tp).or_else(|| editor.get("sea.tz_s").and_then(Value::as_float)))
    };
    editor.apply(Edit::Set(set.into(), Value::Float(value.unwrap_or(8.0))));
    editor.apply(Edit::Remove(remove.into()));
}

/// One row of the sea forms: label, field, message, and "use default" or
/// "set" for a key with a default.
pub(super) fn key_row(
    ui: &mut Ui,
    editor: &mut Editor,
    docs: &KeyDocs,
    table: &str,
    key: &str,
    kind: FieldKind,
    optional: bool,
) {
    let path = format!("{table}.{key}");
    let tip = docs.lookup(&path).map(|d| format!("{path}\n{}", d.tooltip())).unwrap_or_else(|| path.clone());
    let present = editor.get(&path).is_some();
    if !present {
        ui.label(key).on_hover_text(&tip);
        let value = resolved(editor.scenario(), table, key);
        match &value {
            // A float to 6 significant figures (the band's default is
            // ωp·factor: 0.39269908169872414), its full value on hover.
            Some(Value::Float(f)) => {
                let shown = offcrane::results::Shown::for_unit("").format_significant(*f, 6);
                let shown = if shown.contains('.') {
                    shown.trim_end_matches('0').trim_end_matches('.').to_owned()
                } else {
                    shown
                };
                ui.label(format!("default: {shown}")).on_hover_text(format!("default: {f}"))
            }
            Some(v) => ui.label(format!("default: {v}")),
            None => ui.label("default"),
        };
        match editor.message(&path) {
            Some(m) => ui.label(RichText::new(m).color(Color32::RED)),
            None => ui.label(""),
        };
        let r = ui.add_enabled(value.is_some(), egui::Button::new("set").small());
        let r = r
            .on_hover_text(format!("put the value the library uses into the form: {path}"))
            .on_disabled_hover_text("the library's value is known once the case is accepted");
        if r.clicked() {
            if let Some(v) = value {
                editor.apply(Edit::Set(path, v));
            }
        }
        return;
    }
    match kind {
        FieldKind::Text => editor.field_ui(ui, docs, &path, key),
        FieldKind::Choice(options) => {
            ui.label(key).on_hover_text(&tip);
            let now = str_at(editor, &path).unwrap_or_default().to_owned();
            let mut choice = now.clone();
            egui::ComboBox::from_id_salt(("sea-choice", &path)).selected_text(&choice).show_ui(ui, |ui| {
                for o in options {
                    ui.selectable_value(&mut choice, (*o).to_owned(), *o);
                }
            });
            match editor.message(&path) {
                Some(m) => ui.label(RichText::new(m).color(Color32::RED)),
                None => ui.label(""),
            };
            if choice != now {
                for e in choice_edits(editor, table, key, &choice) {
                    editor.apply(e);
                }
            }
        }
    }
    if optional {
        if ui.small_button("use default").on_hover_text(format!("remove {path}: the library's default")).clicked() {
            editor.apply(Edit::Remove(path));
        }
    } else {
        ui.label("");
    }
}
