//! The design tab's unit tests.

use super::*;

#[test]
fn lists_and_folders() {
    assert_eq!(parse_list("radii", "14, 22 ,30", false).unwrap(), [14.0, 22.0, 30.0]);
    assert_eq!(parse_list("wave heights", "0, 1", true).unwrap(), [0.0, 1.0]);
    assert!(parse_list("radii", "0, 1", false).unwrap_err().starts_with("radii: each value must be a positive"));
    assert_eq!(parse_list("radii", "14, x", false).unwrap_err(), "radii: `x` is not a number");
    assert_eq!(parse_list("radii", " ", false).unwrap_err(), "radii: give at least one value");
    assert_eq!(parse_optional("wave height", "").unwrap(), None);
    assert!(parse_optional("wave height", "-1").is_err());
    assert_eq!(
        StudyKind::LoadChart.default_folder(Path::new("examples/loadchart.toml")),
        Path::new("examples/loadchart-loadchart")
    );
    assert_eq!(StudyKind::Sizing.default_folder(Path::new("a/lc1.toml")), Path::new("a/lc1-sizing"));
}
