//! The shipped example files (`examples/` of the repository): the folder
//! and its load cases, for the window's "open example" list and the views'
//! defaults (the shipped RAO table).

use std::path::PathBuf;

/// The folder of the shipped examples.
pub fn examples_dir() -> PathBuf {
    PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/../../examples"))
}

/// The shipped load cases (`examples/*.toml` that are case files), by name.
pub fn examples() -> Vec<PathBuf> {
    let mut out: Vec<PathBuf> = std::fs::read_dir(examples_dir())
        .map(|d| d.filter_map(|e| e.ok().map(|e| e.path())).collect())
        .unwrap_or_default();
    out.retain(|p| {
        p.extension().is_some_and(|e| e == "toml")
            && matches!(offcrane::scenario::file_kind(p), Ok(offcrane::scenario::FileKind::Case))
    });
    out.sort();
    out
}

/// The label of a shipped example in the Examples menu: its case's name
/// and description as the file gives them (`LC-2: Fixed base, …`), else
/// its file name.
pub fn example_label(path: &std::path::Path) -> String {
    let file = path.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default();
    match offcrane::load_scenario(path) {
        Ok(loaded) => {
            let case = &loaded.scenario.case;
            if case.description.is_empty() {
                case.name.clone()
            } else {
                format!("{}: {}", case.name, case.description)
            }
        }
        Err(_) => file,
    }
}
