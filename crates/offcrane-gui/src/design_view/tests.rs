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

/// The sizing fields give the ranges `--vary` would, in the parameters'
/// own units (S₁ typed in kN, the damping in kN·s/m), the trade-off's
/// parameter first; each field's message names it with its unit.
#[test]
fn sizing_fields_are_the_ranges_of_vary() {
    let mut f = SizingFields::default();
    assert_eq!(f.ranges().unwrap(), sizing::parse_ranges("s1_N=5e4..1.6e5").unwrap(), "the default");
    f.searched = [true, true, true];
    f.lo = ["60".into(), "0.35".into(), "0".into()];
    f.hi = ["140".into(), "0.55".into(), "40".into()];
    f.axis = Parameter::Damping;
    let ranges = f.ranges().unwrap();
    assert_eq!(ranges, sizing::parse_ranges("damping=0..4e4,s1_N=6e4..1.4e5,d2_m=0.35..0.55").unwrap());
    assert_eq!(sizing::parse_ranges(&sizing::Range::spec(&ranges)).unwrap(), ranges, "spec reads back");
    f.lo[0] = "x".into();
    assert_eq!(f.ranges().unwrap_err(), "S₁ from (kN): `x` is not a number");
    f.lo[0] = "150".into();
    assert_eq!(f.ranges().unwrap_err(), "S₁ (kN): needs finite bounds LO < HI, LO > 0");
    f.lo[0] = "60".into();
    f.searched[2] = false;
    assert!(f.ranges().unwrap_err().starts_with("trade-off along: damping is not searched"));
    f.searched = [false; 3];
    assert!(f.ranges().unwrap_err().starts_with("parameters: search at least one"));
}

/// The quick load chart is a few hundred attempts by the library's
/// estimate, the full one several thousand; a duration reads in the unit
/// that suits it.
#[test]
fn presets_and_durations() {
    let judged = |p: ChartPreset| {
        let judging = Judging::parse(p.realisations.parse().unwrap(), "max", &LABELS).unwrap();
        let (radii, hs) = (parse_list("radii", p.radii, false).unwrap(), parse_list("hs", p.hs, false).unwrap());
        LoadChartRequest { radii, hs, tp: None, judging }.runs_estimate()
    };
    assert_eq!(judged(ChartPreset::QUICK), 720);
    assert_eq!(judged(ChartPreset::FULL), 5760);
    let d = DesignView::default();
    assert_eq!((d.radii_text.as_str(), d.chart_hs_text.as_str()), (ChartPreset::QUICK.radii, ChartPreset::QUICK.hs));
    assert_eq!(duration_words(0.42), "0.4 s");
    assert_eq!(duration_words(40.0), "40 s");
    assert_eq!(duration_words(210.0), "3.5 min");
    assert_eq!(duration_words(7560.0), "2.1 h");
}
