//! What the command-line tests share: the binary, the examples' folder, a
//! fresh temporary folder, and the checks of a run's output.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// The `offcrane` binary cargo built for the tests.
pub fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_offcrane"))
}

/// The repository's `examples/`.
pub fn examples() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples")
}

/// A fresh, empty temporary folder of test group `group` (a module's
/// name, so that the modules' folders never meet) named `name`.
pub fn temp(group: &str, name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("offcrane-cli-{group}{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// `offcrane ARGS…` run to its end.
pub fn run(args: &[&str]) -> Output {
    bin().args(args).output().expect("runs")
}

/// A path as an argument.
pub fn s(p: &Path) -> &str {
    p.to_str().unwrap()
}

/// The one line of an error on stderr, checked to be one line that is not
/// a panic.
pub fn one_error_line(o: &Output) -> String {
    let err = String::from_utf8_lossy(&o.stderr).into_owned();
    assert!(!err.contains("panicked"), "{err}");
    assert_eq!(err.trim_end().lines().count(), 1, "one line: {err}");
    assert!(err.starts_with("error: "), "{err}");
    err
}
