//! Sea states through RAOs: a regular wave against the closed-form deck
//! motion in every file convention, long records against the spectrum's
//! variances, and the `[sea]` and `[…raos]` keys of case files.

use std::f64::consts::TAU;
use std::path::{Path, PathBuf};

use nalgebra::{Rotation3, Vector3};
use offcrane::excitation::{
    read_csv, read_wamit4, through_raos, FrameMotion, HeadingConvention, MotionRow, PhaseConvention, RaoTable, Wave,
    WaveMotion,
};
use offcrane::scenario::{load_scenario, parse_scenario, to_toml};

const G: f64 = 9.81;

/// The sample variance of `f` over the preview's rows.
fn variance(rows: &[MotionRow], f: &dyn Fn(&MotionRow) -> f64) -> f64 {
    let v: Vec<f64> = rows.iter().map(f).collect();
    let m = v.iter().sum::<f64>() / v.len() as f64;
    v.iter().map(|x| (x - m) * (x - m)).sum::<f64>() / v.len() as f64
}

fn temp_dir(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("offcrane-sea-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn examples() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples").canonicalize().unwrap()
}

/// The test RAO: (amplitude m/m or deg/m, phase lead deg) of the six
/// coordinates at one period and heading.
const RAO: [(f64, f64); 6] = [(0.3, 40.0), (0.2, -60.0), (0.8, -20.0), (2.0, -100.0), (1.5, 70.0), (0.4, 10.0)];

/// The same RAO at period `period` and heading `heading_deg` (going-to)
/// as a CSV in the given conventions.
fn csv(period: f64, heading_deg: f64, phase: PhaseConvention, heading: HeadingConvention) -> String {
    let h = if heading == HeadingConvention::ComingFrom { heading_deg - 180.0 } else { heading_deg };
    let sign = if phase == PhaseConvention::Lag { -1.0 } else { 1.0 };
    let mut s = String::from("# test table\nheading_deg,period_s");
    for c in ["surge", "sway", "heave"] {
        s += &format!(",{c}_amp_m_m,{c}_phase_deg");
    }
    // Rotations in rad/m, phases of the rotations in rad: the other units.
    for c in ["roll", "pitch", "yaw"] {
        s += &format!(",{c}_amp_rad_m,{c}_phase_rad");
    }
    s += &format!("\n{h},{period}");
    for (k, (a, p)) in RAO.iter().enumerate() {
        if k < 3 {
            s += &format!(",{a},{}", sign * p);
        } else {
            s += &format!(",{},{}", a.to_radians(), sign * p.to_radians());
        }
    }
    s + "\n"
}

/// The same RAO as WAMIT's `.4` lines, ULEN `ulen`.
fn wamit(period: f64, heading_deg: f64, ulen: f64) -> String {
    let mut s = String::new();
    for (k, (a, p)) in RAO.iter().enumerate() {
        let a = if k < 3 { *a } else { a.to_radians() * ulen };
        let (re, im) = (a * p.to_radians().cos(), a * p.to_radians().sin());
        s += &format!(" {period:.6E} {heading_deg:.6E} {} {a:.9E} {p:.6E} {re:.9E} {im:.9E}\n", k + 1);
    }
    s
}

/// The deck point's position at time t for one regular wave (elevation
/// a·cos(ωt + φ) at the origin of {0}, travelling towards β), written out
/// independently of the library: the RAO origin's rest position, the
/// phase there, each coordinate a|H|cos(ωt + Φ + ψ), and the rotation
/// Rz·Ry·Rx about the RAO origin.
fn closed_form(
    wave: Wave,
    beta: f64,
    rest: Vector3<f64>,
    pivot: Vector3<f64>,
    point: Vector3<f64>,
    t: f64,
) -> Vector3<f64> {
    let o = rest + pivot;
    let k = wave.omega * wave.omega / G;
    let phase_at_origin = wave.phase - k * (o.x * beta.cos() + o.y * beta.sin());
    let xi: Vec<f64> = RAO
        .iter()
        .enumerate()
        .map(|(i, (a, p))| {
            let amp = if i < 3 { *a } else { a.to_radians() };
            wave.amplitude * amp * (wave.omega * t + phase_at_origin + p.to_radians()).cos()
        })
        .collect();
    let r = Rotation3::from_axis_angle(&Vector3::z_axis(), xi[5])
        * Rotation3::from_axis_angle(&Vector3::y_axis(), xi[4])
        * Rotation3::from_axis_angle(&Vector3::x_axis(), xi[3]);
    o + Vector3::new(xi[0], xi[1], xi[2]) + r * (point - pivot)
}

#[test]
fn a_regular_wave_moves_the_deck_as_the_closed_form_in_every_convention() {
    let (period, heading_deg) = (9.0, 150.0_f64);
    let wave = Wave { amplitude: 1.2, omega: TAU / period, phase: 0.3 };
    let beta = heading_deg.to_radians();
    let (rest, pivot, point) =
        (Vector3::new(22.0, 3.0, -20.0), Vector3::new(-5.0, 0.5, 1.0), Vector3::new(3.0, 2.0, 2.0));
    let mut tables: Vec<(String, RaoTable)> = Vec::new();
    for phase in [PhaseConvention::Lead, PhaseConvention::Lag] {
        for heading in [HeadingConvention::GoingTo, HeadingConvention::ComingFrom] {
            let t = read_csv(&csv(period, heading_deg, phase, heading), phase, heading).unwrap();
            tables.push((format!("csv {phase:?} {heading:?}"), t));
        }
    }
    tables.push(("wamit ULEN 1".into(), read_wamit4(&wamit(period, heading_deg, 1.0), 1.0).unwrap()));
    tables.push(("wamit ULEN 40".into(), read_wamit4(&wamit(period, heading_deg, 40.0), 40.0).unwrap()));
    for (name, table) in &tables {
        let o = rest + pivot;
        let components = through_raos(table, &[wave], &[beta], &o, G).unwrap();
        let motion = FrameMotion::Waves(WaveMotion::new(rest, Vector3::zeros(), components).with_pivot(pivot));
        for t in [0.0, 1.3, 4.4, 7.9, 123.4] {
            let (p, v, _) = motion.motion(t).point(&point);
            let expected = closed_form(wave, beta, rest, pivot, point, t);
            // The CSV and .4 texts hold 9–10 significant digits.
            assert!((p - expected).norm() < 1e-8, "{name}, t = {t}: {p} vs {expected}");
            let h = 1e-5;
            let fd = (closed_form(wave, beta, rest, pivot, point, t + h)
                - closed_form(wave, beta, rest, pivot, point, t - h))
                / (2.0 * h);
            assert!((v - fd).norm() < 1e-7, "{name}, t = {t}: velocity {v} vs {fd}");
        }
        // At rest the deck point is where the vessel's frame puts it.
        let still = WaveMotion::new(rest, Vector3::zeros(), []).with_pivot(pivot);
        assert!((still.motion(0.0).point(&point).0 - (rest + point)).norm() < 1e-14);
    }
}

/// A table of heave 1 m/m and pitch k = ω²/g rad/m (a vessel following
/// long waves), with the given heading range, at periods 3 … 30 s.
fn following_table(headings: &[f64]) -> String {
    let mut s = String::from("period_s,heading_deg,heave_amp_m_m,heave_phase_deg,pitch_amp_deg_m,pitch_phase_deg\n");
    for i in 0..=54 {
        let period = 3.0 + 0.5 * i as f64;
        let k = (TAU / period).powi(2) / G;
        for h in headings {
            s += &format!("{period},{h},1,0,{},90\n", k.to_degrees() * (h.to_radians().cos()).abs());
        }
    }
    s
}

const CASE: &str = r#"
name = "sea test"
crane = "CRANE"
[run]
t_end_s = 10.0
[vessel]
rest_position_m = [22.0, 0.0, -20.0]
[vessel.raos]
file = "vessel.csv"
origin_m = [-3.0, 0.0, 0.0]
[sea]
spectrum = "jonswap"
hs_m = 2.5
tp_s = 8.0
gamma = 3.3
heading_deg = 150.0
components = 200
seed = 7
[load]
mass_kg = 18000.0
resting_point_m = [0.0, 0.0, 2.0]
start = "on_deck"
slack_m = 1.0
[hoist]
drive = "kinematic"
hook_speed_m_s = 0.4
ramp_s = 0.5
"#;

/// A case directory with the test table and `case` (its crane the
/// reference crane), returning the case file's path.
fn case_dir(name: &str, case: &str) -> PathBuf {
    let d = temp_dir(name);
    std::fs::write(d.join("vessel.csv"), following_table(&[0.0, 30.0, 60.0, 90.0, 120.0, 150.0, 180.0])).unwrap();
    let crane = examples().join("reference-crane.toml");
    let path = d.join("case.toml");
    std::fs::write(&path, case.replace("CRANE", &crane.display().to_string())).unwrap();
    path
}

#[test]
fn long_records_have_the_spectrums_variances() {
    let path = case_dir("variance", CASE);
    let sc = load_scenario(&path).unwrap().scenario;
    let sea = sc.case.sea.as_ref().unwrap();
    let st = &sea.state;
    let waves = st.waves(G);
    // Hs of the discretisation against the target: the default range
    // (0.5…4 ωp) holds all but 0.5 % of the variance.
    let discrete: f64 = waves.iter().map(|w| w.amplitude * w.amplitude / 2.0).sum();
    assert!((4.0 * discrete.sqrt() / st.hs - 1.0).abs() < 0.01, "Hs {}", 4.0 * discrete.sqrt());
    // Three hours of elevation: the sample variance against Σ a²/2; the
    // cross terms average out as 1/(T·Δω) with Δω ≥ 0.005 rad/s here.
    let preview = sc.case.sea_preview(G, 10_800.0, 0.25).unwrap().unwrap();
    let var = |f: &dyn Fn(&MotionRow) -> f64| variance(&preview.rows, f);
    let eta = var(&|r| r.elevation);
    assert!((eta / discrete - 1.0).abs() < 0.03, "elevation variance {eta} vs {discrete}");
    // Heave: |H| = 1, so its variance is the elevation's; pitch: ∫ (k cos β)² S dω.
    let heave = var(&|r| r.vessel[2]);
    assert!((heave / discrete - 1.0).abs() < 0.03, "heave variance {heave} vs {discrete}");
    let spec = st.spectrum();
    let n = 4000;
    let (lo, hi) = (st.omega_min, st.omega_max);
    let cb = st.heading.cos().abs();
    let integral: f64 = (0..n)
        .map(|i| {
            let w = lo + (hi - lo) * (i as f64 + 0.5) / n as f64;
            let h = w * w / G * cb;
            h * h * spec.density(w) * (hi - lo) / n as f64
        })
        .sum();
    let pitch = var(&|r| r.vessel[4]);
    assert!((pitch / integral - 1.0).abs() < 0.04, "pitch variance {pitch} vs ∫|H|²S dω = {integral}");
}

#[test]
fn a_sea_state_case_reads_writes_back_and_runs() {
    let path = case_dir("roundtrip", CASE);
    let loaded = load_scenario(&path).unwrap();
    let sc = loaded.scenario;
    let sea = sc.case.sea.as_ref().unwrap();
    assert_eq!(sea.state.components, 200);
    assert!((sea.state.heading - 150f64.to_radians()).abs() < 1e-15);
    assert!((sea.state.omega_min - 0.5 * TAU / 8.0).abs() < 1e-12);
    // 4 ωp = π is above the table's 2π/3 rad/s: cut to the table.
    assert!((sea.state.omega_max - TAU / 3.0).abs() < 1e-12);
    assert!(sc.validate().is_ok());
    // Written back (crane inline) and read again: the same scenario.
    let text = to_toml(&sc);
    let again = parse_scenario(&text, &path).unwrap().scenario;
    assert_eq!(again, sc);
    // The vessel moves; the base does not.
    let (base, vessel) = sc.case.motions(G).unwrap();
    assert!(base.is_fixed() && !vessel.is_fixed());
    // Same seed, same motion; another seed, another.
    let (_, v2) = sc.case.motions(G).unwrap();
    assert_eq!(vessel.motion(3.0).pose, v2.motion(3.0).pose);
    let mut other = sc.clone();
    other.case.sea.as_mut().unwrap().state.seed = 8;
    let (_, v3) = other.case.motions(G).unwrap();
    assert_ne!(vessel.motion(3.0).pose, v3.motion(3.0).pose);
}

/// The message of the case `CASE` edited by `edit`.
fn refused(name: &str, edit: impl Fn(&str) -> String) -> String {
    let path = case_dir(name, &edit(CASE));
    load_scenario(&path).unwrap_err().to_string()
}

/// An edit of the case text.
type Edit = Box<dyn Fn(&str) -> String>;

#[test]
fn bad_sea_inputs_are_refused_with_their_key() {
    let cases: Vec<(&str, Edit, &str)> = vec![
        (
            "tz-and-tp",
            Box::new(|c| c.replace("tp_s = 8.0", "tp_s = 8.0\ntz_s = 6.0")),
            "sea: give exactly one of tp_s and tz_s, not both",
        ),
        ("no-period", Box::new(|c| c.replace("tp_s = 8.0\n", "")), "sea: give exactly one of tp_s and tz_s; neither"),
        (
            "pm-gamma",
            Box::new(|c| c.replace("\"jonswap\"", "\"pierson-moskowitz\"")),
            "sea.gamma: not allowed with spectrum = \"pierson-moskowitz\"",
        ),
        ("nan-hs", Box::new(|c| c.replace("hs_m = 2.5", "hs_m = nan")), "sea.hs_m: must be a finite number"),
        ("neg-hs", Box::new(|c| c.replace("hs_m = 2.5", "hs_m = -1.0")), "sea.hs_m: must be positive"),
        ("gamma-big", Box::new(|c| c.replace("gamma = 3.3", "gamma = 9.0")), "sea.gamma: must lie between 1 and 7"),
        (
            "components",
            Box::new(|c| c.replace("components = 200", "components = 0")),
            "sea.components: must be a whole number from 1 to 10000, got 0",
        ),
        (
            "seed",
            Box::new(|c| c.replace("seed = 7", "seed = -1")),
            "sea.seed: must be a whole number, at least 0, got -1",
        ),
        (
            "omega-table",
            Box::new(|c| c.replace("seed = 7", "seed = 7\nomega_max_rad_s = 5.0")),
            "sea.omega_max_rad_s: 5.0000 rad/s is outside the frequencies of the RAO table /",
        ),
        (
            "omega-order",
            Box::new(|c| c.replace("seed = 7", "seed = 7\nomega_min_rad_s = 1.0\nomega_max_rad_s = 0.9")),
            "sea.omega_max_rad_s: the frequency range 1.0000 … 0.9000 rad/s is empty",
        ),
        (
            "no-raos",
            Box::new(|c| c.replace("[vessel.raos]\nfile = \"vessel.csv\"\norigin_m = [-3.0, 0.0, 0.0]\n", "")),
            "vessel.raos: missing required key with a [sea] table",
        ),
        (
            "no-sea",
            Box::new(|c| c.split("[sea]").next().unwrap().to_string() + "[load]" + c.split("[load]").nth(1).unwrap()),
            "vessel.raos: not allowed without a [sea] table",
        ),
        (
            "series",
            Box::new(|c| c.replace("[vessel.raos]", "heave = [{ amplitude_m = 0.75, period_s = 6.0 }]\n[vessel.raos]")),
            "vessel.heave: not allowed with [vessel.raos]",
        ),
        (
            "drift",
            Box::new(|c| c.replace("[vessel.raos]", "velocity_m_s = [1.0, 0.0, 0.0]\n[vessel.raos]")),
            "vessel.velocity_m_s: must be zero with [vessel.raos]",
        ),
        (
            "wamit-ulen",
            Box::new(|c| c.replace("file = \"vessel.csv\"", "file = \"vessel.csv\"\nformat = \"wamit\"")),
            "vessel.raos.ulen_m: missing required key with format = \"wamit\"",
        ),
        (
            "csv-ulen",
            Box::new(|c| c.replace("file = \"vessel.csv\"", "file = \"vessel.csv\"\nulen_m = 1.0")),
            "vessel.raos.ulen_m: not allowed with format = \"csv\"",
        ),
        (
            "missing-file",
            Box::new(|c| c.replace("vessel.csv", "nothere.csv")),
            "(the RAO table named by key `vessel.raos.file` in",
        ),
        ("unknown-key", Box::new(|c| c.replace("seed = 7", "seed = 7\nhs = 3")), "sea.hs: unknown field `hs`"),
    ];
    for (name, edit, expected) in cases {
        let e = refused(name, edit);
        assert!(e.contains(expected), "{name}: {e}");
        assert!(!e.contains('\n'), "{name}: {e}");
    }
    // A missing file's message names the file it looked for.
    let e = refused("missing-file-2", |c| c.replace("vessel.csv", "nothere.csv"));
    assert!(e.contains("nothere.csv"), "{e}");
}

#[test]
fn headings_outside_a_partial_table_are_refused() {
    let d = temp_dir("partial");
    std::fs::write(d.join("vessel.csv"), following_table(&[90.0, 120.0, 180.0])).unwrap();
    let crane = examples().join("reference-crane.toml");
    let path = d.join("case.toml");
    std::fs::write(
        &path,
        CASE.replace("CRANE", &crane.display().to_string()).replace("heading_deg = 150.0", "heading_deg = 45.0"),
    )
    .unwrap();
    let e = load_scenario(&path).unwrap_err().to_string();
    assert!(e.contains("sea.heading_deg: heading 45.00° is outside the RAO table's headings 90.00°–180.00°"), "{e}");
}

#[test]
fn tz_gives_the_peak_period_of_the_rp() {
    let path = case_dir("tz", &CASE.replace("tp_s = 8.0", "tz_s = 6.0"));
    let st = load_scenario(&path).unwrap().scenario.case.sea.unwrap().state;
    // γ = 3.3: Tz/Tp = 0.6673 + 0.05037·3.3 − 0.006230·3.3² + 0.0003341·3.3³.
    let r = 0.6673 + 0.05037 * 3.3 - 0.006230 * 3.3 * 3.3 + 0.0003341 * 3.3f64.powi(3);
    assert!((st.tp - 6.0 / r).abs() < 1e-12, "{} vs {}", st.tp, 6.0 / r);
}

/// Welch's estimate of a one-sided spectrum (m²·s/rad) of `x` sampled every
/// `dt` s, at the circular frequencies `omegas`: Hann-windowed segments of
/// `len` samples overlapping by half, each periodogram
/// 2·dt·|Σ wₙxₙe^{−iωtₙ}|² / (2π·Σ wₙ²), averaged.
fn welch(x: &[f64], dt: f64, len: usize, omegas: &[f64]) -> Vec<f64> {
    let w: Vec<f64> = (0..len).map(|n| 0.5 - 0.5 * (TAU * n as f64 / len as f64).cos()).collect();
    let w2: f64 = w.iter().map(|v| v * v).sum();
    let mut out = vec![0.0; omegas.len()];
    let mut segments = 0;
    let mut start = 0;
    while start + len <= x.len() {
        let seg = &x[start..start + len];
        let mean = seg.iter().sum::<f64>() / len as f64;
        for (o, &om) in out.iter_mut().zip(omegas) {
            let (mut re, mut im) = (0.0, 0.0);
            for (n, (&v, &wn)) in seg.iter().zip(&w).enumerate() {
                let (s, c) = (om * n as f64 * dt).sin_cos();
                re += wn * (v - mean) * c;
                im -= wn * (v - mean) * s;
            }
            *o += 2.0 * dt * (re * re + im * im) / (TAU * w2);
        }
        segments += 1;
        start += len / 2;
    }
    out.iter().map(|v| v / segments as f64).collect()
}

#[test]
fn welchs_estimate_of_the_deck_heave_follows_the_rao_squared_times_the_spectrum() {
    // LC-5's sea on the shipped vessel: three hours of heave.
    let path = examples().join("lc5-sea.toml");
    let sc = load_scenario(&path).unwrap().scenario;
    let sea = sc.case.sea.as_ref().unwrap();
    let dt = 0.25;
    let p = sc.case.sea_preview(G, 10_800.0, dt).unwrap().unwrap();
    let heave: Vec<f64> = p.rows.iter().map(|r| r.vessel[2]).collect();
    // Segments of 1024 samples (256 s): frequency steps of 0.0245 rad/s,
    // 83 segments. Bands wide against the Hann window's main lobe (4 steps,
    // 0.1 rad/s), so that little power leaks across their edges.
    let len = 1024;
    let step = TAU / (len as f64 * dt);
    let bands = [(0.45, 0.65), (0.65, 0.85), (0.85, 1.1), (1.1, 1.5)];
    let st = &sea.state;
    let spec = st.spectrum();
    for (lo, hi) in bands {
        let omegas: Vec<f64> = (0..).map(|i| lo + step * (i as f64 + 0.5)).take_while(|w| *w < hi).collect();
        let estimate: f64 = welch(&heave, dt, len, &omegas).iter().sum::<f64>() * step;
        // The realisation's own power in the band, Σ (a|H|)²/2, and the
        // spectrum's, ∫ |H|²·S dω.
        let band_lo = omegas[0] - 0.5 * step;
        let band_hi = omegas[omegas.len() - 1] + 0.5 * step;
        let h = |w: f64| sea.vessel.table.at(w, st.heading).unwrap()[2].amplitude;
        let discrete: f64 = p
            .waves
            .iter()
            .filter(|w| w.omega >= band_lo && w.omega < band_hi)
            .map(|w| (w.amplitude * h(w.omega)).powi(2) / 2.0)
            .sum();
        let n = 2000;
        let integral: f64 = (0..n)
            .map(|i| {
                let w = band_lo + (band_hi - band_lo) * (i as f64 + 0.5) / n as f64;
                h(w).powi(2) * spec.density(w) * (band_hi - band_lo) / n as f64
            })
            .sum();
        // 83 half-overlapping segments × 8–16 frequencies: a standard error
        // of about 5 %, and leakage of the peak over the band edges a few %
        // more (measured 3–8 %). The realisation's components in a band
        // scatter about the integral by the bins' random frequencies (a
        // few wide equal-energy bins in the tail: measured 8 % in the
        // lowest band).
        assert!((estimate / discrete - 1.0).abs() < 0.12, "[{lo}, {hi}]: Welch {estimate} vs Σ (a|H|)²/2 {discrete}");
        assert!((discrete / integral - 1.0).abs() < 0.12, "[{lo}, {hi}]: Σ {discrete} vs ∫|H|²S {integral}");
    }
}

#[test]
fn a_floating_base_sees_the_same_waves_at_its_own_place() {
    // Both vessels follow the waves' heave (|H| = 1 at every frequency):
    // each heaves as the elevation at its own RAO origin.
    let case = CASE.replace(
        "[vessel]",
        "[base]\nrest_position_m = [0.0, 0.0, 0.0]\n[base.raos]\nfile = \"vessel.csv\"\norigin_m = [5.0, 8.0, -3.0]\n\n[vessel]",
    );
    let path = case_dir("floating", &case);
    let sc = load_scenario(&path).unwrap().scenario;
    let sea = sc.case.sea.as_ref().unwrap();
    assert!(sea.base.is_some());
    let p = sc.case.sea_preview(G, 60.0, 0.5).unwrap().unwrap();
    let beta = sea.state.heading;
    let elevation = |x: f64, y: f64, t: f64| -> f64 {
        p.waves
            .iter()
            .map(|w| {
                w.amplitude * (w.omega * t - w.omega * w.omega / G * (x * beta.cos() + y * beta.sin()) + w.phase).cos()
            })
            .sum()
    };
    let amplitude: f64 = p.waves.iter().map(|w| w.amplitude).sum();
    for r in &p.rows {
        // The base's RAO origin rests at (5, 8), the vessel's at (22 − 3, 0).
        assert!((r.base[2] - elevation(5.0, 8.0, r.t)).abs() < 1e-12 * amplitude, "t {}", r.t);
        assert!((r.vessel[2] - elevation(19.0, 0.0, r.t)).abs() < 1e-12 * amplitude, "t {}", r.t);
        assert!((r.elevation - elevation(19.0, 0.0, r.t)).abs() < 1e-12 * amplitude, "t {}", r.t);
    }
    // The crane on its floating base lifts the load.
    let mut short = sc.clone();
    short.case.run.t_end = 3.0;
    let out = offcrane::simulate::run(&short, &mut |_| {}).unwrap();
    assert!(out.summary.hook_load_max_N > 0.0);
}

#[test]
fn spread_waves_pitch_a_vessel_by_their_own_directions() {
    let path = case_dir("spread", &CASE.replace("seed = 7", "seed = 7\nspreading_s = 2.0"));
    let sc = load_scenario(&path).unwrap().scenario;
    let st = &sc.case.sea.as_ref().unwrap().state;
    assert_eq!(st.spreading, Some(2.0));
    let directions = st.directions();
    let p = sc.case.sea_preview(G, 10_800.0, 0.25).unwrap().unwrap();
    let var = |f: &dyn Fn(&MotionRow) -> f64| variance(&p.rows, f);
    // Each component pitches the vessel by the table's RAO at its own
    // direction (k·|cos β| at the table's headings, linear between them).
    let table = &sc.case.sea.as_ref().unwrap().vessel.table;
    let expected: f64 = p
        .waves
        .iter()
        .zip(&directions)
        .map(|(w, &b)| (w.amplitude * table.at(w.omega, b).unwrap()[4].amplitude).powi(2) / 2.0)
        .sum();
    let pitch = var(&|r| r.vessel[4]);
    assert!((pitch / expected - 1.0).abs() < 0.03, "pitch variance {pitch} vs {expected}");
    // Spreading leaves the elevation's variance and takes pitch away from
    // waves 30° off the bow (E cos² over the spread is below cos² 30°).
    let elevation = var(&|r| r.elevation);
    let total: f64 = p.waves.iter().map(|w| w.amplitude * w.amplitude / 2.0).sum();
    assert!((elevation / total - 1.0).abs() < 0.03, "{elevation} vs {total}");
    let long_crested = load_scenario(&case_dir("unspread", CASE)).unwrap().scenario;
    let q = long_crested.case.sea_preview(G, 10_800.0, 0.25).unwrap().unwrap();
    let unspread = variance(&q.rows, &|r| r.vessel[4]);
    assert!(pitch < 0.9 * unspread, "{pitch} vs {unspread}");
    // Written back and read again.
    let again = parse_scenario(&to_toml(&sc), &path).unwrap().scenario;
    assert_eq!(again, sc);
}

#[test]
fn spreading_needs_a_table_of_every_heading() {
    let d = temp_dir("spread-partial");
    std::fs::write(d.join("vessel.csv"), following_table(&[90.0, 120.0, 150.0, 180.0])).unwrap();
    let crane = examples().join("reference-crane.toml");
    let path = d.join("case.toml");
    let case = CASE.replace("CRANE", &crane.display().to_string()).replace("seed = 7", "seed = 7\nspreading_s = 4.0");
    std::fs::write(&path, case).unwrap();
    let e = load_scenario(&path).unwrap_err().to_string();
    assert!(e.contains("sea.spreading_s: spread waves come from every direction"), "{e}");
    let e = refused("spread-bound", |c| c.replace("seed = 7", "seed = 7\nspreading_s = 0.1"));
    assert!(e.contains("sea.spreading_s: must lie between 0.5 and 100"), "{e}");
}

/// Three regular waves that repeat within 120 s, as (amplitude m, period s,
/// phase rad at the record's first sample).
const RECORDED: [(f64, f64, f64); 3] = [(0.8, 10.0, 0.4), (0.5, 6.0, -1.0), (0.3, 20.0, 2.0)];

/// A frequency range whose ends lie between the record's components.
const RANGE: &str = "omega_min_rad_s = 0.25\nomega_max_rad_s = 2.0\n";

/// A record of `RECORDED` sampled every 0.25 s for 120 s, plus a still
/// water level 0.05 m off zero (removed as the record's mean), as the CSV
/// `offcrane sea` writes (extra columns ignored).
fn record_csv() -> String {
    let mut s = String::from("t_s,wave_elevation_m,vessel_heave_m\n");
    for n in 0..480 {
        let t = 0.25 * n as f64;
        let eta: f64 = RECORDED.iter().map(|(a, p, f)| a * (TAU / p * t + f).cos()).sum();
        s += &format!("{:.2},{},0\n", 100.0 + t, eta + 0.05);
    }
    s
}

/// The test case with its sea from `record.csv`, with the extra `[sea]`
/// keys `extra`.
fn record_case(name: &str, extra: &str) -> PathBuf {
    let sea = "[sea]\nspectrum = \"jonswap\"\nhs_m = 2.5\ntp_s = 8.0\ngamma = 3.3\nheading_deg = 150.0\ncomponents = 200\nseed = 7\n";
    assert!(CASE.contains(sea));
    let case = CASE.replace(sea, &format!("[sea]\nrecord = \"record.csv\"\nheading_deg = 150.0\n{extra}"));
    let path = case_dir(name, &case);
    std::fs::write(path.with_file_name("record.csv"), record_csv()).unwrap();
    path
}

#[test]
fn a_recorded_sea_moves_the_vessel_as_its_waves_in_closed_form() {
    // At the record point the record's three waves are the elevation; the
    // vessel's RAO origin rests at (19, 0), and the waves travel towards
    // 150°, so there each phase lags by k·(d·(o − P)).
    let beta = 150f64.to_radians();
    let start = 7.5;
    for (name, point, extra) in [
        ("record-at-vessel", [19.0, 0.0], format!("record_start_s = {start}\n{RANGE}")),
        ("record-elsewhere", [-4.0, 6.0], format!("record_start_s = {start}\nrecord_point_m = [-4.0, 6.0]\n{RANGE}")),
    ] {
        let path = record_case(name, &extra);
        let loaded = load_scenario(&path).unwrap();
        let sc = loaded.scenario;
        let st = &sc.case.sea.as_ref().unwrap().state;
        let r = st.record.as_ref().unwrap();
        assert_eq!(r.point, point);
        assert_eq!((r.samples.len(), r.samples.t0), (480, 100.0));
        // Hs = 4σ of the three waves; Tp at the largest.
        let var: f64 = RECORDED.iter().map(|(a, _, _)| a * a / 2.0).sum();
        assert!((st.hs - 4.0 * var.sqrt()).abs() < 1e-9, "Hs {}", st.hs);
        assert!((st.tp - 10.0).abs() < 1e-9, "Tp {}", st.tp);
        // The components of 2π/120 s spacing inside 0.25 … 2 rad/s: k = 5 … 38.
        assert_eq!(st.components, 34, "components {}", st.components);
        assert_eq!(st.waves(G).len(), st.components);
        let along = (19.0 - point[0]) * beta.cos() + (0.0 - point[1]) * beta.sin();
        let closed = |t: f64, f: &dyn Fn(f64, f64) -> f64| -> f64 {
            RECORDED
                .iter()
                .map(|(a, p, phi)| {
                    let w = TAU / p;
                    f(w, a * 1.0) * (w * (t + start) + phi - w * w / G * along).cos()
                })
                .sum()
        };
        let p = sc.case.sea_preview(G, 30.0, 0.1).unwrap().unwrap();
        let total: f64 = RECORDED.iter().map(|(a, _, _)| a).sum();
        // The interpolation between nodes errs by ≤ 2.5e-10 of the amplitudes.
        for row in &p.rows {
            let eta = closed(row.t, &|_, a| a);
            assert!(
                (row.elevation - eta).abs() < 1e-9 * total,
                "{name}: t {} elevation {} vs {eta}",
                row.t,
                row.elevation
            );
            assert!((row.vessel[2] - eta).abs() < 1e-9 * total, "{name}: t {} heave {} vs {eta}", row.t, row.vessel[2]);
            // Pitch: k|cos β| rad/m, leading by 90°: −a·k|cos β|·sin θ.
            let pitch: f64 = RECORDED
                .iter()
                .map(|(a, per, phi)| {
                    let w = TAU / per;
                    let k = w * w / G;
                    -a * k * beta.cos().abs() * (w * (row.t + start) + phi - k * along).sin()
                })
                .sum();
            assert!(
                (row.vessel[4] - pitch).abs() < 1e-6 * total,
                "{name}: t {} pitch {} vs {pitch}",
                row.t,
                row.vessel[4]
            );
        }
        // Written back and read again: the same scenario, the record's
        // file named absolutely.
        assert!(Path::new(&r.file).is_absolute());
        assert!(sc.validate().is_ok());
        let again = parse_scenario(&to_toml(&sc), &path).unwrap().scenario;
        assert_eq!(again, sc);
    }
}

#[test]
fn a_record_of_a_spectral_sea_gives_back_its_motion() {
    // `offcrane sea`'s elevation at the vessel's RAO origin, read back as a
    // record: the transform reproduces the samples, so the vessel heaves
    // (|H| = 1) as it did in the spectral sea, up to the components the
    // record's transform puts outside the table's 3 … 30 s (its leakage:
    // the record does not repeat after its length).
    let spectral = load_scenario(&case_dir("record-source", CASE)).unwrap().scenario;
    let p = spectral.case.sea_preview(G, 1200.0, 0.2).unwrap().unwrap();
    let path = record_case("record-of-spectral", "");
    let mut csv = String::from("t_s,wave_elevation_m\n");
    for r in &p.rows {
        csv += &format!("{},{}\n", r.t, r.elevation);
    }
    std::fs::write(path.with_file_name("record.csv"), csv).unwrap();
    let sc = load_scenario(&path).unwrap().scenario;
    let q = sc.case.sea_preview(G, 1199.8, 0.2).unwrap().unwrap();
    let sigma = variance(&p.rows, &|r| r.vessel[2]).sqrt();
    let diff: Vec<f64> = p.rows.iter().zip(&q.rows).map(|(a, b)| a.vessel[2] - b.vessel[2]).collect();
    let rms = (diff.iter().map(|d| d * d).sum::<f64>() / diff.len() as f64).sqrt();
    assert!(rms < 0.03 * sigma, "rms difference {rms} m against σ {sigma} m");
    // The record's Hs is its own sample's 4σ (over 20 minutes it differs
    // from the realisation's ensemble Hs by the sampling error).
    let hs = sc.case.sea.as_ref().unwrap().state.hs;
    let sample = 4.0 * variance(&p.rows, &|r| r.elevation).sqrt();
    assert!((hs / sample - 1.0).abs() < 1e-9, "record Hs {hs} vs the sample's {sample}");
}

#[test]
fn bad_records_are_refused_with_their_key_and_file() {
    let cases: Vec<(&str, &str, Option<&str>, &str)> = vec![
        ("rec-hs", "hs_m = 2.0\n", None, "sea.hs_m: not allowed with record"),
        ("rec-seed", "seed = 3\n", None, "sea.seed: not allowed with record"),
        ("rec-spread", "spreading_s = 4.0\n", None, "sea.spreading_s: not allowed with record"),
        ("rec-start", "record_start_s = 130.0\n", None, "sea.record_start_s: must be within the record's 120 s"),
        ("rec-point", "record_point_m = [1.0, 2e5]\n", None, "sea.record_point_m[1]"),
        ("rec-column", "", Some("t_s,elevation_m\n0,0\n"), "line 1: no column `wave_elevation_m`"),
        ("rec-short", "", Some("t_s,wave_elevation_m\n0,0\n1,0.2\n"), "the record has 2 samples; at least 16"),
        ("rec-flat", "", Some(FLAT), "sea.record: the record"),
        ("rec-grid", "", Some(UNEVEN), "line 5: t_s = 3.5 s is off the record's uniform grid"),
        ("rec-nan", "", Some(NAN), "line 3: wave_elevation_m must be finite"),
    ];
    for (name, extra, file, expected) in cases {
        let path = record_case(name, extra);
        if let Some(text) = file {
            std::fs::write(path.with_file_name("record.csv"), text).unwrap();
        }
        let err = load_scenario(&path).unwrap_err().to_string();
        assert!(err.contains(expected), "{name}: {err}");
        if file.is_some() {
            assert!(err.contains("record.csv") && err.contains("sea.record"), "{name} names the file and key: {err}");
        }
    }
    // Sampled every 20 s (Nyquist 0.157 rad/s): no component in the table's
    // 0.209 … 2.09 rad/s, and the message says where the range comes from.
    let path = record_case("rec-coarse", "");
    std::fs::write(path.with_file_name("record.csv"), COARSE.as_str()).unwrap();
    let err = load_scenario(&path).unwrap_err().to_string();
    assert!(err.contains("sea.omega_min_rad_s") && err.contains("up to its Nyquist frequency 0.1571 rad/s"), "{err}");
    // A missing record names the file and the key.
    let path = record_case("rec-missing", "");
    std::fs::remove_file(path.with_file_name("record.csv")).unwrap();
    let err = load_scenario(&path).unwrap_err().to_string();
    assert!(err.contains("cannot read wave record") && err.contains("`sea.record`"), "{err}");
    // Without a record its keys are refused, and a spectrum needs its Hs.
    let err = refused("rec-start-alone", |c| c.replace("seed = 7\n", "seed = 7\nrecord_start_s = 3.0\n"));
    assert!(err.contains("sea.record_start_s: not allowed without record"), "{err}");
    let err = refused("no-hs", |c| c.replace("hs_m = 2.5\n", ""));
    assert!(err.contains("sea.hs_m") && err.contains("significant wave height"), "{err}");
}

static COARSE: std::sync::LazyLock<String> = std::sync::LazyLock::new(|| {
    let rows: String = (0..32).map(|n| format!("{},{}\n", 20 * n, (0.3 * n as f64).sin())).collect();
    format!("t_s,wave_elevation_m\n{rows}")
});
const FLAT: &str =
    "t_s,wave_elevation_m\n0,1\n1,1\n2,1\n3,1\n4,1\n5,1\n6,1\n7,1\n8,1\n9,1\n10,1\n11,1\n12,1\n13,1\n14,1\n15,1\n";
const UNEVEN: &str =
    "t_s,wave_elevation_m\n0,1\n1,1\n2,1\n3.5,1\n4,1\n5,1\n6,1\n7,1\n8,1\n9,1\n10,1\n11,1\n12,1\n13,1\n14,1\n15,1\n";
const NAN: &str =
    "t_s,wave_elevation_m\n0,1\n1,NaN\n2,1\n3,1\n4,1\n5,1\n6,1\n7,1\n8,1\n9,1\n10,1\n11,1\n12,1\n13,1\n14,1\n15,1\n";

#[test]
fn lift_attempts_in_a_record_take_its_windows_in_turn() {
    let path = record_case("record-attempts", "record_start_s = 7.5\n");
    let mut sc = load_scenario(&path).unwrap().scenario;
    sc.case.run.t_end = 4.0;
    // 120 s − 7.5 s holds 28 runs of 4 s.
    assert_eq!(offcrane::studies::lifts::record_attempts(&sc), Some(28));
    let cancel = offcrane::simulate::CancelToken::new();
    let err = offcrane::studies::lifts::attempts(&sc, 29, &cancel, &|_| {}).unwrap_err().to_string();
    assert!(err.contains("holds 28 runs of 4 s") && err.contains("29 were asked"), "{err}");
    // The design studies' attempts share a crane and refuse alike.
    let cranes = offcrane::studies::sweep::Cranes::default();
    let err = offcrane::studies::design::attempts(&sc, 29, &cranes, &cancel).unwrap_err().to_string();
    assert!(err.contains("holds 28 runs of 4 s"), "{err}");
    let outcomes = offcrane::studies::lifts::attempts(&sc, 2, &cancel, &|_| {}).unwrap();
    let second = outcomes[1].as_ref().unwrap();
    assert_eq!(second.seed, 1);
    // The second attempt is the run that starts one run length later.
    let mut later = sc.clone();
    later.case.sea.as_mut().unwrap().state.record.as_mut().unwrap().start = 11.5;
    let out = offcrane::simulate::run(&later, &mut |_| {}).unwrap();
    assert_eq!(second.summary.hook_load_max_N, out.summary.hook_load_max_N);
    assert_ne!(outcomes[0].as_ref().unwrap().summary.hook_load_max_N, out.summary.hook_load_max_N);
}

/// A case written back (`to_toml`: `offcrane check --resolved`, the
/// desktop application's forms and Save) leaves a default frequency band
/// out, so that given another Tp it finds the band about the new peak, as
/// the original file does; a band the file gives is written back and kept.
#[test]
fn a_written_back_case_given_another_tp_finds_its_band_again() {
    let file = examples().join("lc5-sea.toml");
    let text = std::fs::read_to_string(&file).unwrap();
    let lc5 = load_scenario(&file).unwrap().scenario;
    let written = to_toml(&lc5);
    assert!(!written.contains("omega_min_rad_s") && !written.contains("omega_max_rad_s"), "{written}");
    assert_eq!(parse_scenario(&written, &file).unwrap().scenario, lc5, "read back bit for bit");
    let tp12 = |t: &str| {
        assert_eq!(t.matches("tp_s = 8.0").count(), 1);
        parse_scenario(&t.replace("tp_s = 8.0", "tp_s = 12.0"), &file).unwrap().scenario.case.sea.unwrap().state
    };
    let (edited, original) = (tp12(&written), tp12(&text));
    assert_eq!((edited.omega_min, edited.omega_max), (original.omega_min, original.omega_max));
    // The band about the new peak: 0.5·ωp … 4·ωp of Tp = 12 s, which the
    // shipped RAO table covers.
    let wp = TAU / 12.0;
    assert_eq!((edited.omega_min, edited.omega_max), (0.5 * wp, 4.0 * wp));
    assert_eq!(edited.omega_given, [false, false]);
    // A band given in the file is the file's, written back and kept.
    let given = text.replace("seed = 1", "seed = 1\nomega_min_rad_s = 0.3\nomega_max_rad_s = 2.5");
    let sc = parse_scenario(&given, &file).unwrap().scenario;
    let back = to_toml(&sc);
    assert!(back.contains("omega_min_rad_s = 0.3") && back.contains("omega_max_rad_s = 2.5"), "{back}");
    let kept = tp12(&back);
    assert_eq!((kept.omega_min, kept.omega_max, kept.omega_given), (0.3, 2.5, [true, true]));
}

/// The waves' direction in words follows docs/sea.md's convention (the
/// heading the waves go to, from the bow, counter-clockwise seen from
/// above, y to port): 0° following seas, 90° from starboard, 180° head
/// seas, LC-5's 150° "from 30° off the starboard bow" as its file says;
/// and every word agrees with the direction the waves come from,
/// (−cos β, −sin β) in the vessel's axes (forward +x, port +y).
#[test]
fn the_heading_in_words_is_where_the_waves_come_from() {
    let mut st = load_scenario(&Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples/lc5-sea.toml"))
        .unwrap()
        .scenario
        .case
        .sea
        .unwrap()
        .state;
    let mut words = |deg: f64| {
        st.heading = deg.to_radians();
        st.heading_words()
    };
    assert_eq!(words(150.0), "waves going to 150° (from 30° off the starboard bow)");
    for (deg, expected) in [
        (0.0, "waves going to 0° (following seas)"),
        (90.0, "waves going to 90° (beam seas from starboard)"),
        (180.0, "waves going to 180° (head seas)"),
        (270.0, "waves going to 270° (beam seas from port)"),
        (210.0, "waves going to 210° (from 30° off the port bow)"),
        (45.0, "waves going to 45° (from 45° off the starboard quarter)"),
        (-22.5, "waves going to 337.5° (from 22.5° off the port quarter)"),
    ] {
        assert_eq!(words(deg), expected, "{deg}°");
    }
    for k in 0..72 {
        let deg = 2.5 + 5.0 * k as f64;
        let text = words(deg);
        let (fx, fy) = (-deg.to_radians().cos(), -deg.to_radians().sin());
        if fx.abs() > 1e-9 && fy.abs() > 1e-9 {
            assert_eq!(text.contains("bow"), fx > 0.0, "{deg}°: {text}");
            assert_eq!(text.contains("quarter"), fx < 0.0, "{deg}°: {text}");
            assert_eq!(text.contains("port"), fy > 0.0, "{deg}°: {text}");
            // The angle off the bow or the stern, from the direction.
            let off = fy.abs().atan2(fx.abs()).to_degrees();
            let named: f64 = text.split("from ").nth(1).unwrap().split('°').next().unwrap().parse().unwrap_or(f64::NAN);
            assert!((named - off).abs() < 0.05, "{deg}°: {text}, {off}° off");
        }
    }
}
