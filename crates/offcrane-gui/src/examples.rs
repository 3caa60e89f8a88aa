//! The shipped example files (`examples/` of the repository): the folder
//! and its load cases, for the window's "open example" list and the views'
//! defaults (the shipped RAO table).

use std::path::{Path, PathBuf};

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

/// Whether `path` is one of the shipped examples (a file of
/// [`examples_dir`]): opened as a template, saved under a new name, its
/// results written to the [`work_dir`], not into the source tree.
///
/// The window asks every frame (the file line says "a shipped example"):
/// the examples' folder is resolved once, and the answer for the last
/// path asked is kept, so that a frame makes no file system call.
pub fn is_shipped(path: &Path) -> bool {
    static SHIPPED: std::sync::OnceLock<Option<PathBuf>> = std::sync::OnceLock::new();
    thread_local! {
        static LAST: std::cell::RefCell<Option<(PathBuf, bool)>> = const { std::cell::RefCell::new(None) };
    }
    if let Some(known) = LAST.with_borrow(|l| l.as_ref().filter(|(p, _)| p == path).map(|(_, s)| *s)) {
        return known;
    }
    let shipped = SHIPPED.get_or_init(|| examples_dir().canonicalize().ok());
    let folder = path.parent().and_then(|d| d.canonicalize().ok());
    let answer = shipped.is_some() && folder == *shipped;
    LAST.with_borrow_mut(|l| *l = Some((path.to_owned(), answer)));
    answer
}

/// The folder the results of a shipped example go to unless another is
/// typed: `$OFFCRANE_WORK` if set, else `offcrane/` in the home folder
/// (`$HOME`, `%USERPROFILE%`), else `offcrane-work/` in the current folder.
/// Shown in the tabs' output folder fields, and changeable there.
pub fn work_dir() -> PathBuf {
    if let Some(w) = std::env::var_os("OFFCRANE_WORK").filter(|w| !w.is_empty()) {
        return PathBuf::from(w);
    }
    match std::env::var_os("HOME").or_else(|| std::env::var_os("USERPROFILE")) {
        Some(home) if !home.is_empty() => PathBuf::from(home).join("offcrane"),
        _ => PathBuf::from("offcrane-work"),
    }
}

/// The folder beside which the results of the case file `case_file` go
/// by default: its own folder, or the [`work_dir`] for a shipped example.
pub fn results_folder(case_file: &Path) -> PathBuf {
    if is_shipped(case_file) {
        work_dir()
    } else {
        case_file.parent().map(Path::to_path_buf).unwrap_or_default()
    }
}

/// `path` for display: `a/b/../c` as `a/c`, `./x` as `x` (no file system
/// access; a path that climbs above its start keeps its `..`).
pub fn display_path(path: &Path) -> String {
    use std::path::Component;
    let mut out: Vec<Component<'_>> = Vec::new();
    for c in path.components() {
        match c {
            Component::CurDir => {}
            Component::ParentDir if matches!(out.last(), Some(Component::Normal(_))) => {
                out.pop();
            }
            c => out.push(c),
        }
    }
    out.iter().collect::<PathBuf>().display().to_string()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shipped_examples_results_and_paths() {
        assert_eq!(display_path(Path::new("crates/offcrane-gui/../../examples/lc5-sea.toml")), "examples/lc5-sea.toml");
        assert_eq!(display_path(Path::new("./a/./b.toml")), "a/b.toml");
        assert_eq!(display_path(Path::new("../x/../y.toml")), "../y.toml");
        let lc2 = examples_dir().join("lc2.toml");
        assert!(is_shipped(&lc2));
        assert_eq!(results_folder(&lc2), work_dir(), "a shipped example's results go to the work folder");
        let mine = std::env::temp_dir().join("mine.toml");
        assert!(!is_shipped(&mine));
        assert_eq!(results_folder(&mine), std::env::temp_dir(), "a case of one's own: beside it");
    }
}
