//! `offcrane sea`: a case's sea state previewed without the crane.

use std::fmt::Write as _;
use std::path::PathBuf;

use clap::Args;
use offcrane::description::Scenario;
use offcrane::excitation::{preview, MotionRow, SeaPreview};
use offcrane::output;
use offcrane::results::Sample;
use offcrane::scenario::load_scenario;
use offcrane_plot::{Figure, Panel, Series};

use crate::figures::short_name;
use crate::Failure;

/// Arguments of `offcrane sea`.
#[derive(Debug, Args)]
pub struct SeaArgs {
    /// Load case file (TOML) with a `[sea]` table.
    pub scenario: PathBuf,
    /// Length of the motion record, s (default: the case's run.t_end_s).
    #[arg(long, value_name = "S", allow_hyphen_values = true)]
    pub duration: Option<f64>,
    /// Interval between the rows of motion.csv, s.
    #[arg(long, value_name = "S", default_value_t = DEFAULT_INTERVAL, allow_hyphen_values = true)]
    pub interval: f64,
    /// Output directory for spectrum.csv, components.csv, motion.csv and
    /// the figure sea.png/.svg.
    #[arg(long, default_value = "out/sea")]
    pub out: PathBuf,
    /// Print nothing.
    #[arg(long)]
    pub quiet: bool,
}

/// Default interval between the rows of motion.csv, s.
pub const DEFAULT_INTERVAL: f64 = 0.05;

/// The files `offcrane sea` writes into `--out`, removed before it starts.
const SEA_OUTPUTS: [&str; 5] = ["spectrum.csv", "components.csv", "motion.csv", "sea.png", "sea.svg"];

/// Most rows of motion.csv.
const MAX_ROWS: f64 = 2e6;

/// The six coordinates' column names of a frame, angles in degrees.
fn coordinate_columns(frame: &str) -> String {
    ["surge_m", "sway_m", "heave_m", "roll_deg", "pitch_deg", "yaw_deg"].map(|c| format!("{frame}_{c}")).join(",")
}

/// `offcrane sea`.
pub fn execute(a: SeaArgs) -> Result<(), Failure> {
    let sc = load_scenario(&a.scenario).map_err(offcrane::Error::from)?.scenario;
    let Some(sea) = &sc.case.sea else {
        return Err(Failure::input(format!(
            "{}: the case has no [sea] table; `offcrane sea` previews a sea state (docs/sea.md)",
            a.scenario.display()
        )));
    };
    let duration = a.duration.unwrap_or(sc.case.run.t_end);
    if !(duration.is_finite() && duration > 0.0) {
        return Err(Failure::input(format!("--duration: must be a positive number of seconds, got {duration}")));
    }
    if !(a.interval.is_finite() && a.interval > 0.0) {
        return Err(Failure::input(format!("--interval: must be a positive number of seconds, got {}", a.interval)));
    }
    if duration / a.interval > MAX_ROWS {
        return Err(Failure::input(format!(
            "--duration {duration} s at --interval {} s makes {:.3e} rows; at most {MAX_ROWS:.0e}",
            a.interval,
            duration / a.interval
        )));
    }
    output::prepare_folder(&a.out, &SEA_OUTPUTS).map_err(Failure::output_folder)?;
    let p = preview(&sc.case, sc.crane.gravity, duration, a.interval)
        .map_err(|e| Failure { message: format!("{}: sea state: {e}", a.scenario.display()), code: 1 })?
        .expect("the case has a sea state");

    let mut spectrum = String::from("omega_rad_s,density_m2_s_rad\n");
    for (w, s) in &p.spectrum {
        let _ = writeln!(spectrum, "{w},{s}");
    }
    let mut components = String::from("omega_rad_s,amplitude_m,phase_rad\n");
    for w in &p.waves {
        let _ = writeln!(components, "{},{},{}", w.omega, w.amplitude, w.phase);
    }
    let mut motion = format!(
        "t_s,wave_elevation_m,{},{},deck_x_m,deck_y_m,deck_z_m\n",
        coordinate_columns("vessel"),
        coordinate_columns("base")
    );
    for r in &p.rows {
        let _ = write!(motion, "{},{}", r.t, r.elevation);
        for c in [&r.vessel, &r.base] {
            for (i, v) in c.iter().enumerate() {
                let _ = write!(motion, ",{}", if i < 3 { *v } else { v.to_degrees() });
            }
        }
        let _ = writeln!(motion, ",{},{},{}", r.deck_point.x, r.deck_point.y, r.deck_point.z);
    }

    let fig = figure(&sc, &p, None);
    offcrane_plot::write_figure(&fig, &a.out.join("sea"))?;
    for (name, text) in [(SEA_OUTPUTS[0], &spectrum), (SEA_OUTPUTS[1], &components), (SEA_OUTPUTS[2], &motion)] {
        output::write_file(&a.out.join(name), text.as_bytes()).map_err(offcrane::Error::from)?;
    }
    if !a.quiet {
        let st = &sea.state;
        let sd = |f: &dyn Fn(&MotionRow) -> f64| {
            let v: Vec<f64> = p.rows.iter().map(f).collect();
            offcrane::statistics::moments(&v).map_or(f64::NAN, |m| m.std_dev)
        };
        let target = if st.record.is_some() { "the record's" } else { "target" };
        println!(
            "{} components over {:.3} … {:.3} rad/s: realised Hs = {:.3} m ({target} {:.3} m)",
            st.components, st.omega_min, st.omega_max, p.realised_hs, st.hs
        );
        println!(
            "over {duration} s: wave elevation std {:.3} m; vessel heave std {:.3} m, roll std {:.3} deg, pitch std {:.3} deg; deck point z std {:.3} m",
            sd(&|r| r.elevation),
            sd(&|r| r.vessel[2]),
            sd(&|r| r.vessel[3].to_degrees()),
            sd(&|r| r.vessel[4].to_degrees()),
            sd(&|r| r.deck_point.z)
        );
        println!("written spectrum.csv, components.csv, motion.csv, sea.png/.svg in {}", a.out.display());
    }
    Ok(())
}

/// The figure's title of a sea state: the spectrum's settings, or the
/// record's file and the figures derived from it.
fn sea_title(st: &offcrane::description::SeaState) -> String {
    match &st.record {
        None => format!(
            "{} Hs = {} m, Tp = {:.2} s, gamma = {:.2}, heading {:.0} deg, {} components, seed {}",
            match st.spectrum {
                offcrane::description::SpectrumKind::Jonswap => "JONSWAP",
                offcrane::description::SpectrumKind::PiersonMoskowitz => "Pierson-Moskowitz",
            },
            st.hs,
            st.tp,
            st.gamma,
            st.heading.to_degrees(),
            st.components,
            st.seed
        ),
        Some(r) => format!(
            "record {} from {} s, Hs = {:.2} m, Tp = {:.2} s, heading {:.0} deg, {} components",
            std::path::Path::new(&r.file).file_name().map_or(r.file.clone(), |f| f.to_string_lossy().into_owned()),
            r.start,
            st.hs,
            st.tp,
            st.heading.to_degrees(),
            st.components
        ),
    }
}

/// The sea-state figure of `sc` from its preview `p`: the spectrum, the
/// component amplitudes, the wave elevation, the vessel's heave with the
/// deck point's vertical motion, its roll and pitch, a floating base's
/// motion, and with `lift` (a run's samples and lift-off time) the load's
/// height beside the deck point's with the lift-off marked.
pub fn figure(sc: &Scenario, p: &SeaPreview, lift: Option<(&[Sample], Option<f64>)>) -> Figure {
    let sea = sc.case.sea.as_ref().expect("a case with a sea state");
    let st = &sea.state;
    let t: Vec<f64> = p.rows.iter().map(|r| r.t).collect();
    let col = |f: &dyn Fn(&MotionRow) -> f64| p.rows.iter().map(f).collect::<Vec<f64>>();
    let mut fig = Figure::new(format!("Sea state of {}: {}", short_name(&sc.case.name), sea_title(st)));
    fig.columns = 2;
    let (title, label) = match st.record {
        None => ("Wave spectrum", "S(omega)"),
        Some(_) => ("The record's band-averaged periodogram", "periodogram"),
    };
    let mut spec = Panel::new(title, "omega [rad/s]", "S [m^2 s/rad]");
    spec.series.push(Series::new(
        label,
        p.spectrum.iter().map(|x| x.0).collect(),
        p.spectrum.iter().map(|x| x.1).collect(),
    ));
    fig.push_panel(spec);
    // The components as stems from zero.
    let mut amps =
        Panel::new(format!("Components: realised Hs = {:.3} m", p.realised_hs), "omega [rad/s]", "amplitude a_k [m]");
    let (mut sx, mut sy) = (Vec::new(), Vec::new());
    for w in &p.waves {
        sx.extend([w.omega, w.omega, w.omega]);
        sy.extend([0.0, w.amplitude, 0.0]);
    }
    amps.series.push(Series::new("a_k", sx, sy));
    fig.push_panel(amps);
    let mut eta = Panel::new("Wave elevation at the vessel's RAO origin", "t [s]", "elevation [m]");
    eta.series.push(Series::new("wave elevation", t.clone(), col(&|r| r.elevation)));
    fig.push_panel(eta);
    let mut heave = Panel::new("Vessel heave and the deck point under the hook", "t [s]", "vertical motion [m]");
    heave.series.push(Series::new("vessel heave", t.clone(), col(&|r| r.vessel[2])));
    let rest_z = sc.case.vessel.rest_position.z + sc.case.load.resting_point.z;
    heave.series.push(Series::new("deck point z - rest", t.clone(), col(&|r| r.deck_point.z - rest_z)));
    fig.push_panel(heave);
    let mut rot = Panel::new("Vessel roll and pitch", "t [s]", "angle [deg]");
    rot.series.push(Series::new("roll", t.clone(), col(&|r| r.vessel[3].to_degrees())));
    rot.series.push(Series::new("pitch", t.clone(), col(&|r| r.vessel[4].to_degrees())));
    fig.push_panel(rot);
    if sea.base.is_some() {
        let mut base = Panel::new("Crane base heave, roll and pitch", "t [s]", "heave [m], angles [deg]");
        base.series.push(Series::new("heave [m]", t.clone(), col(&|r| r.base[2])));
        base.series.push(Series::new("roll [deg]", t.clone(), col(&|r| r.base[3].to_degrees())));
        base.series.push(Series::new("pitch [deg]", t.clone(), col(&|r| r.base[4].to_degrees())));
        fig.push_panel(base);
    }
    if let Some((samples, lift_off)) = lift {
        let t: Vec<f64> = samples.iter().map(|s| s.t).collect();
        let mut l = Panel::new("The lift: load and deck point under the hook", "t [s]", "z [m]");
        l.series.push(Series::new("load z", t.clone(), samples.iter().map(|s| s.load[2]).collect()));
        l.series.push(Series::new("deck point z", t, samples.iter().map(|s| s.deck_z).collect()));
        if let Some(t0) = lift_off {
            let (lo, hi) = samples
                .iter()
                .flat_map(|s| [s.load[2], s.deck_z])
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), z| (a.min(z), b.max(z)));
            l.series.push(Series::new(format!("lift-off at {t0:.2} s"), vec![t0, t0], vec![lo, hi]));
        }
        fig.push_panel(l);
    }
    fig.height = Figure::default_height(fig.rows());
    fig
}
