//! The real `offcrane` binary on the shipped examples and on bad input.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_offcrane"))
}

fn examples() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples")
}

fn temp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("offcrane-cli-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn run(args: &[&str]) -> Output {
    bin().args(args).output().expect("runs")
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

fn json(path: &Path) -> serde_json::Value {
    serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap()
}

#[test]
fn run_writes_timeseries_summary_and_plots() {
    let out = temp("run");
    let o = run(&["run", examples().join("lc1.toml").to_str().unwrap(), "--out", out.to_str().unwrap()]);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = String::from_utf8_lossy(&o.stdout);
    assert!(text.contains("hoist rope tension") && text.contains("dynamic factor"), "{text}");
    let csv = std::fs::read_to_string(out.join("timeseries.csv")).unwrap();
    let header: Vec<&str> = csv.lines().next().unwrap().split(',').collect();
    for col in [
        "t_s",
        "hoist_tension_N",
        "luffing_tension_N",
        "load_x_m",
        "load_y_m",
        "load_z_m",
        "sa_stroke_m",
        "boom_angle_deg",
    ] {
        assert!(header.contains(&col), "missing column {col}");
    }
    // 12 s at 2 ms: 6001 rows and the header.
    assert_eq!(csv.lines().count(), 6002);
    assert!(!csv.contains("NaN"));
    let s = json(&out.join("summary.json"));
    for key in [
        "hoist_tension_max_N",
        "hoist_tension_max_t_s",
        "luffing_tension_max_N",
        "luffing_tension_max_t_s",
        "first_taut_t_s",
        "lift_off_t_s",
        "landings",
        "sa_stroke_max_m",
        "sa_stroke_margin_m",
        "load_z_end_m",
        "dynamic_factor",
        "steps",
        "rhs_evaluations",
        "solver_wall_s",
    ] {
        assert!(s.get(key).is_some(), "summary lacks {key}");
    }
    assert!(s["lift_off_t_s"].as_f64().unwrap() > s["first_taut_t_s"].as_f64().unwrap());
    assert!(s["sa_stroke_max_m"].as_f64().is_some());
    for f in ["plots.png", "plots.svg"] {
        assert!(std::fs::metadata(out.join(f)).unwrap().len() > 1000, "{f}");
    }
}

#[test]
fn run_flags_override_the_file() {
    let out = temp("flags");
    let o = run(&[
        "run",
        examples().join("lc2.toml").to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
        "--no-shock-absorber",
        "--integrator",
        "rk4",
        "--step",
        "5e-4",
        "--t-end",
        "3",
        "--no-plots",
        "--quiet",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(o.stdout.is_empty(), "--quiet prints nothing");
    let s = json(&out.join("summary.json"));
    assert!(s["sa_stroke_max_m"].is_null());
    assert_eq!(s["integrator"], "rk4");
    assert_eq!(s["t_end_s"], 3.0);
    // 3 s at 0.5 ms per step (plus the steps cut at events).
    assert!(s["steps"].as_u64().unwrap() >= 6000);
    assert!(!out.join("plots.png").exists());
}

#[test]
fn paper_writes_figures_8_and_9_and_the_peaks_table() {
    let out = temp("paper");
    let o = run(&["paper", "--out", out.to_str().unwrap(), "--quiet"]);
    assert!(o.status.success(), "{}", stderr(&o));
    for f in [
        "fig8-lc1.png",
        "fig8-lc1.svg",
        "fig9-lc2.png",
        "fig9-lc2.svg",
        "fig10-lc2-flexible.png",
        "fig10-lc2-flexible.svg",
        "peaks.md",
    ] {
        assert!(out.join(f).exists(), "{f}");
    }
    let peaks = std::fs::read_to_string(out.join("peaks.md")).unwrap();
    assert!(peaks.contains("| LC-1 | rigid | working |") && peaks.contains("| LC-2 | rigid | locked |"), "{peaks}");
    assert!(peaks.contains("| LC-2 flexible | flexible | working |"), "{peaks}");
    assert!(peaks.contains("Reduction by the shock absorber"));
    for d in ["lc1-sa", "lc1-no-sa", "lc2-sa", "lc2-no-sa", "lc2-flexible-sa", "lc2-flexible-no-sa"] {
        assert!(out.join(d).join("summary.json").exists(), "{d}");
    }
}

#[test]
fn characteristic_from_flags_and_from_a_file() {
    let out = temp("char");
    let csv = out.join("c.csv");
    let o = run(&["characteristic", "--out", csv.to_str().unwrap(), "--quiet"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = std::fs::read_to_string(&csv).unwrap();
    assert_eq!(text.lines().next(), Some("stroke_m,force_N"));
    assert!(out.join("c.png").exists() && out.join("c.svg").exists());
    let o = run(&[
        "characteristic",
        examples().join("reference-crane.toml").to_str().unwrap(),
        "--out",
        csv.to_str().unwrap(),
        "--quiet",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let o = run(&[
        "characteristic",
        examples().join("lc2.toml").to_str().unwrap(),
        "--out",
        csv.to_str().unwrap(),
        "--quiet",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let o = run(&["characteristic", "--d1", "0.6", "--out", csv.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("--d2") && stderr(&o).contains("greater than"), "{}", stderr(&o));
}

/// Writes a copy of the reference crane and of LC-1 with one edit.
fn broken(name: &str, crane_edit: Option<(&str, &str)>, case_edit: Option<(&str, &str)>) -> PathBuf {
    let dir = temp(name);
    let mut crane = std::fs::read_to_string(examples().join("reference-crane.toml")).unwrap();
    let mut case = std::fs::read_to_string(examples().join("lc1.toml")).unwrap();
    if let Some((from, to)) = crane_edit {
        assert!(crane.contains(from), "{from}");
        crane = crane.replacen(from, to, 1);
    }
    if let Some((from, to)) = case_edit {
        assert!(case.contains(from), "{from}");
        case = case.replacen(from, to, 1);
    }
    std::fs::write(dir.join("reference-crane.toml"), crane).unwrap();
    std::fs::write(dir.join("case.toml"), case).unwrap();
    dir.join("case.toml")
}

fn fails_cleanly(case: &Path, expect_file: &str, expect: &[&str]) {
    let o =
        run(&["run", case.to_str().unwrap(), "--out", case.parent().unwrap().join("out").to_str().unwrap(), "--quiet"]);
    let err = stderr(&o);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(!err.contains("panicked"), "{err}");
    assert_eq!(err.trim_end().lines().count(), 1, "one message: {err}");
    assert!(err.starts_with("error: ") && err.contains(expect_file), "{err}");
    for e in expect {
        assert!(err.contains(e), "expected {e:?} in {err}");
    }
}

#[test]
fn bad_scenario_files_give_one_clear_message() {
    let c = "reference-crane.toml";
    let k = "case.toml";
    fails_cleanly(&broken("unknown", Some(("mass_kg = 22000", "masss_kg = 22000")), None), c, &["masss_kg"]);
    fails_cleanly(&broken("unknown-case", None, Some(("t_end_s", "t_ending_s"))), k, &["t_ending_s"]);
    fails_cleanly(&broken("missing", Some(("sheave_mass_kg = 800.0\n", "")), None), c, &["sheave_mass_kg"]);
    fails_cleanly(
        &broken("negative", Some(("mass_kg = 22000", "mass_kg = -22000")), None),
        c,
        &["boom.mass_kg", "positive"],
    );
    fails_cleanly(
        &broken("deltas", Some(("delta2_m = 0.52", "delta2_m = 0.01")), None),
        c,
        &["delta2_m", "greater than"],
    );
    fails_cleanly(&broken("a", Some(("a = 1.1", "a = 1.0")), None), c, &["shock_absorber.a", "greater than 1"]);
    fails_cleanly(&broken("nan", None, Some(("mass_kg = 18000.0", "mass_kg = nan"))), k, &["load.mass_kg", "finite"]);
    let missing = temp("missing-file").join("nowhere.toml");
    fails_cleanly(&missing, "nowhere.toml", &["cannot read"]);
    let no_crane = broken("no-crane", None, Some(("crane = \"reference-crane.toml\"", "crane = \"gone.toml\"")));
    fails_cleanly(&no_crane, "gone.toml", &["cannot read"]);
}

#[test]
fn bad_flags_give_one_clear_message() {
    let lc1 = examples().join("lc1.toml");
    let o = run(&["run", lc1.to_str().unwrap(), "--integrator", "rk4", "--step=-1", "--quiet"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("--step: must be a positive number"), "{}", stderr(&o));
    let o = run(&["run", lc1.to_str().unwrap(), "--t-end", "nan", "--quiet"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("--t-end"), "{}", stderr(&o));
}

#[test]
fn numerical_blow_up_is_reported_not_written() {
    let out = temp("blowup");
    let o = run(&[
        "run",
        examples().join("lc1.toml").to_str().unwrap(),
        "--integrator",
        "rk4",
        "--step",
        "0.1",
        "--out",
        out.to_str().unwrap(),
        "--quiet",
    ]);
    let err = stderr(&o);
    assert_eq!(o.status.code(), Some(1), "{err}");
    // Either the state blows up, or a sample inside an unstable step breaks
    // an invariant first; both stop the run with the time and the state.
    let stopped = err.contains("numerical blow-up at t = ") || err.contains("invalid result at t = ");
    assert!(stopped && err.contains("psi_rad = "), "{err}");
    assert!(!out.join("timeseries.csv").exists(), "no NaN columns written");
}

#[test]
fn help_names_units() {
    let o = run(&["run", "--help"]);
    let text = String::from_utf8_lossy(&o.stdout);
    assert!(text.contains("step size, s") && text.contains("End time of the run, s"), "{text}");
}

#[test]
fn modes_lists_frequencies_and_plots_shapes() {
    let out = temp("modes");
    let o = run(&[
        "modes",
        examples().join("lc2-flexible.toml").to_str().unwrap(),
        "--count",
        "8",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = String::from_utf8_lossy(&o.stdout);
    assert!(text.contains("Linearised about the static equilibrium") && text.contains("hanging"), "{text}");
    let csv = std::fs::read_to_string(out.join("modes.csv")).unwrap();
    let mut lines = csv.lines();
    assert_eq!(lines.next(), Some("mode,frequency_Hz,damping_ratio"));
    let rows: Vec<Vec<f64>> = lines.map(|l| l.split(',').map(|v| v.parse().unwrap()).collect()).collect();
    assert_eq!(rows.len(), 8);
    assert!(rows.windows(2).all(|w| w[0][1] <= w[1][1]), "ascending frequencies");
    // The two lowest: the load swinging on ~69 m of rope, √(g/ℓ)/2π ≈ 0.06 Hz.
    assert!((rows[0][1] - 0.06).abs() < 0.002 && (rows[1][1] - 0.06).abs() < 0.002, "{rows:?}");
    for f in ["mode-shapes.png", "mode-shapes.svg"] {
        assert!(out.join(f).exists(), "{f}");
    }
}

#[test]
fn flexible_run_reports_bearing_and_pin_loads() {
    let out = temp("flexible");
    let o = run(&[
        "run",
        examples().join("lc2-flexible.toml").to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
        "--t-end",
        "4",
        "--quiet",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let csv = std::fs::read_to_string(out.join("timeseries.csv")).unwrap();
    let header = csv.lines().next().unwrap();
    for col in ["slew_Fx_N", "slew_Fz_N", "slew_My_N_m", "pin_Fx_N", "pin_Fz_N", "pin_Mz_N_m"] {
        assert!(header.split(',').any(|c| c == col), "missing {col}");
    }
    let s = json(&out.join("summary.json"));
    assert_eq!(s["integrator"], "ros34pw2");
    assert_eq!(s["elements"], serde_json::json!([4, 3, 7]));
    // The bearing carries at least the weight above it (1.09 MN) once the load hangs.
    assert!(s["slew_bearing"]["Fz_N"]["max"].as_f64().unwrap() > 1.0e6, "{}", s["slew_bearing"]);
    assert!(s["slew_bearing"]["tilting_moment_max_N_m"].as_f64().unwrap() > 0.0);
    assert!(s["foot_pin"]["force_max_N"].as_f64().unwrap() > 0.0);
}
