//! The edits the sea tab makes to the case: a sea state added (LC-5's, the
//! library's presets) and removed, a floating crane base added and removed,
//! the sea made a recorded elevation and a spectrum again.

use super::*;
use offcrane::scenario::sea_keys::{self, SHIPPED_RAO_FILE};

/// The shipped RAO table as a case file in the folder of `case_file` names
/// it: by its name beside the shipped examples, else by its absolute path.
pub fn shipped_rao_file(case_file: &Path) -> String {
    let shipped = crate::examples::examples_dir().join(SHIPPED_RAO_FILE);
    let shipped = shipped.canonicalize().unwrap_or(shipped);
    let dir = match case_file.parent() {
        Some(d) if !d.as_os_str().is_empty() => d.to_owned(),
        _ => PathBuf::from("."),
    };
    if dir.canonicalize().ok().as_deref() == shipped.parent() {
        SHIPPED_RAO_FILE.to_owned()
    } else {
        shipped.display().to_string()
    }
}

/// The `[vessel.raos]` table of LC-5 for a case file at `case_file`
/// (`sea_keys::lc5_vessel_raos`, its file named as [`shipped_rao_file`]).
pub fn lc5_raos(case_file: &Path) -> Table {
    sea_keys::lc5_vessel_raos(&shipped_rao_file(case_file))
}

/// The edits that give the case a sea state: LC-5's `[sea]` and
/// `[vessel.raos]`, and the vessel's own series and drift velocity
/// removed (the library refuses them beside RAOs).
pub fn add_sea_edits(editor: &Editor) -> Vec<Edit> {
    let mut edits = Vec::new();
    for k in excitation::COORDINATES.iter().map(|k| format!("vessel.{k}")).chain(["vessel.velocity_m_s".to_owned()]) {
        if editor.get(&k).is_some() {
            edits.push(Edit::Remove(k));
        }
    }
    edits.push(Edit::Set("vessel.raos".into(), Value::Table(lc5_raos(&editor.file))));
    edits.push(Edit::Set("sea".into(), Value::Table(sea_keys::lc5_sea())));
    edits
}

/// A number of the edited table (an integer or a float), if present.
pub(super) fn number_at(editor: &Editor, path: &str) -> Option<f64> {
    match editor.get(path)? {
        Value::Float(f) => Some(*f),
        Value::Integer(i) => Some(*i as f64),
        _ => None,
    }
}

/// The height of the RAO origin of a floating crane base below its
/// frame {A} (the pedestal foot), m, for the case being edited: the base's
/// RAO origin on the same still waterline as the supply vessel's, that is
/// `vessel.rest_position_m` z + `vessel.raos.origin_m` z −
/// `base.rest_position_m` z (22.5 m below in LC-5, whose vessel rests at
/// z = −20 m with its RAO origin 2.5 m below that); a key left out counts
/// as 0.
pub fn floating_base_origin_z(editor: &Editor) -> f64 {
    let z = |path: &str| number_at(editor, path).unwrap_or(0.0);
    z("vessel.rest_position_m[2]") + z("vessel.raos.origin_m[2]") - z("base.rest_position_m[2]")
}

/// The `[base.raos]` table for a crane standing on a floating
/// installation: the shipped supply vessel's RAO table (named as the case
/// file's folder needs, [`shipped_rao_file`]) in the library's CSV
/// conventions, its RAO origin (midships on the waterline) straight below
/// the pedestal foot, on the supply vessel's still waterline
/// ([`floating_base_origin_z`]).
pub fn floating_base_raos(editor: &Editor) -> Table {
    let mut t = lc5_raos(&editor.file);
    let origin = [0.0, 0.0, floating_base_origin_z(editor)];
    t.insert("origin_m".into(), Value::Array(origin.map(Value::Float).to_vec()));
    t
}

/// The edits that stand the crane on a floating installation: the base's
/// own series and a drift velocity other than zero removed (the library
/// refuses them beside RAOs) and [`floating_base_raos`] put in as
/// `[base.raos]`.
pub fn add_base_raos_edits(editor: &Editor) -> Vec<Edit> {
    let mut edits = Vec::new();
    for k in excitation::COORDINATES.iter().map(|k| format!("base.{k}")) {
        if editor.get(&k).is_some() {
            edits.push(Edit::Remove(k));
        }
    }
    let drifts = (0..3).any(|i| number_at(editor, &format!("base.velocity_m_s[{i}]")).is_some_and(|v| v != 0.0));
    if drifts {
        edits.push(Edit::Remove("base.velocity_m_s".into()));
    }
    edits.push(Edit::Set("base.raos".into(), Value::Table(floating_base_raos(editor))));
    edits
}

/// The edits that stand the crane on a fixed platform again: `[base.raos]`
/// removed (the base then rests at `base.rest_position_m`).
pub fn remove_base_raos_edits(editor: &Editor) -> Vec<Edit> {
    if editor.get("base.raos").is_some() {
        vec![Edit::Remove("base.raos".into())]
    } else {
        Vec::new()
    }
}

/// The edits that remove the sea state (and the RAOs that need it).
pub fn remove_sea_edits(editor: &Editor) -> Vec<Edit> {
    ["sea", "vessel.raos", "base.raos"]
        .into_iter()
        .filter(|k| editor.get(k).is_some())
        .map(|k| Edit::Remove(k.to_owned()))
        .collect()
}

/// The label of the choice of a recorded wave elevation as the sea.
pub const RECORD_SOURCE: &str = "recorded elevation";

/// The record file a case gets when its sea is first made a record (a CSV
/// of t_s and wave_elevation_m in its folder, e.g. `offcrane sea`'s
/// `motion.csv`).
pub const DEFAULT_RECORD_FILE: &str = "wave-record.csv";

/// The edits that make the sea a recorded elevation (`recorded`) or a
/// spectrum's realisation again: the other source's keys removed, the new
/// one's required keys put in (the spectrum's as LC-5 has them).
pub fn source_edits(editor: &Editor, recorded: bool) -> Vec<Edit> {
    let present = |k: &str| editor.get(&format!("sea.{k}")).is_some();
    let remove = |keys: &[&str]| -> Vec<Edit> {
        keys.iter().filter(|k| present(k)).map(|k| Edit::Remove(format!("sea.{k}"))).collect()
    };
    if recorded {
        let mut edits = remove(&[
            "spectrum",
            "hs_m",
            "tp_s",
            "tz_s",
            "gamma",
            "components",
            "discretisation",
            "seed",
            "spreading_s",
        ]);
        edits.push(Edit::Set("sea.record".into(), Value::String(DEFAULT_RECORD_FILE.into())));
        edits
    } else {
        let mut edits = remove(&["record", "record_start_s", "record_point_m"]);
        for (k, v) in sea_keys::lc5_sea() {
            if k != "heading_deg" && !present(&k) {
                edits.push(Edit::Set(format!("sea.{k}"), v));
            }
        }
        edits
    }
}
