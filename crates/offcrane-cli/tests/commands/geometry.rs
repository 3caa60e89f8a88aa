//! `offcrane geometry` as a user runs it: the figure of a shipped case,
//! and bad input refused in one line naming the file.

use std::path::PathBuf;

use crate::common::{examples, one_error_line, run, s};

/// A fresh temporary folder of this module's tests.
fn temp(name: &str) -> PathBuf {
    crate::common::temp("geometry-", name)
}

#[test]
fn the_geometry_of_lc2_is_written_as_png_and_svg() {
    let out = temp("lc2").join("figure");
    let o = run(&["geometry", s(&examples().join("lc2.toml")), "--out", s(&out)]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let text = String::from_utf8_lossy(&o.stdout);
    // The reference crane at its equilibrium: the boom a little below the
    // luffing rope's 60°, the hook resting 2 m above the deck at (22, 0, -20).
    assert!(text.contains("luffing angle 59.9"), "{text}");
    assert!(text.contains("hook at (22.00, 0.00, -18.00) m in {0}"), "{text}");
    assert!(text.contains("hoist rope slack by 1.000 m"), "{text}");
    let png = std::fs::read(out.join("geometry.png")).unwrap();
    assert_eq!(&png[..8], b"\x89PNG\r\n\x1a\n");
    assert!(png.len() > 20_000, "a PNG of {} bytes", png.len());
    let svg = std::fs::read_to_string(out.join("geometry.svg")).unwrap();
    assert!(svg.starts_with("<svg") && svg.contains("x in {0}, m") && svg.contains("{4}"), "{}", &svg[..200]);
    assert!(text.contains(&format!("written {}", out.join("geometry.png").display())), "{text}");
    // --quiet prints nothing.
    let o = run(&["geometry", s(&examples().join("lc2.toml")), "--out", s(&out), "--quiet"]);
    assert!(o.status.success() && o.stdout.is_empty(), "{}", String::from_utf8_lossy(&o.stdout));
}

#[test]
fn a_missing_case_file_is_one_line_naming_it_and_exit_status_2() {
    let dir = temp("missing");
    let case = dir.join("no-such-case.toml");
    let out = dir.join("figure");
    let o = run(&["geometry", s(&case), "--out", s(&out)]);
    assert_eq!(o.status.code(), Some(2));
    let err = one_error_line(&o);
    assert!(err.contains(s(&case)) && err.contains("No such file"), "{err}");
    assert!(!out.exists(), "nothing written for a file that is not there");
}

#[test]
fn a_crane_file_or_an_unusable_out_is_refused_in_one_line() {
    let dir = temp("refused");
    let crane = examples().join("reference-crane.toml");
    let o = run(&["geometry", s(&crane), "--out", s(&dir.join("figure"))]);
    assert_eq!(o.status.code(), Some(2));
    let err = one_error_line(&o);
    assert!(err.contains(s(&crane)) && err.contains("is a crane file"), "{err}");
    // --out naming a file, not a folder.
    let file = dir.join("a-file");
    std::fs::write(&file, "x").unwrap();
    let o = run(&["geometry", s(&examples().join("lc2.toml")), "--out", s(&file)]);
    assert_eq!(o.status.code(), Some(2));
    let err = one_error_line(&o);
    assert!(err.contains(s(&file)), "{err}");
    // A case that breaks a rule: the reader's line, naming file and key.
    let case = dir.join("bad.toml");
    let text = std::fs::read_to_string(examples().join("lc2.toml")).unwrap();
    let text = text
        .replace("\"reference-crane.toml\"", &format!("{:?}", crane))
        .replace("mass_kg = 18000.0", "mass_kg = -1.0");
    std::fs::write(&case, text).unwrap();
    let o = run(&["geometry", s(&case), "--out", s(&dir.join("figure"))]);
    assert_eq!(o.status.code(), Some(2));
    let err = one_error_line(&o);
    assert!(err.contains(s(&case)) && err.contains("load.mass_kg"), "{err}");
}
