//! `offcrane modes`: natural frequencies and mode shapes at the static
//! equilibrium with the load hanging.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use clap::Args;
use nalgebra::Vector3;
use offcrane::modes::ModalAnalysis;
use offcrane::output;
use offcrane::scenario::load_scenario;
use offcrane_plot::{Figure, Panel, Series};

use crate::figures::short_name;
use crate::Failure;

/// Arguments of `offcrane modes`.
#[derive(Debug, Args)]
pub struct ModesArgs {
    /// Load case file (TOML): its crane, structure and shock absorber setting.
    pub scenario: PathBuf,
    /// Number of modes to list and plot (the plot shows at most 6).
    #[arg(long, default_value_t = 10, value_name = "N", allow_hyphen_values = true)]
    pub count: usize,
    /// Hook distance below the boom tip, m (default: hanging at the deck's
    /// resting height, i.e. just lifted off).
    #[arg(long, value_name = "M", allow_hyphen_values = true)]
    pub below_tip: Option<f64>,
    /// Output directory for modes.csv and the mode shape plots.
    #[arg(long, default_value = "out/modes")]
    pub out: PathBuf,
    /// Print nothing.
    #[arg(long)]
    pub quiet: bool,
}

/// The files `offcrane modes` writes into `--out`, removed before it starts.
const MODES_OUTPUTS: [&str; 3] = ["modes.csv", "mode-shapes.png", "mode-shapes.svg"];

/// A failure of the model or of the eigenvalue problem for the case file
/// `case`, named by it.
fn model_error(case: &Path) -> impl Fn(&dyn std::fmt::Display) -> Failure + '_ {
    move |e| Failure { message: format!("{}: {e}", case.display()), code: 1 }
}

/// `offcrane modes`.
pub fn execute(a: ModesArgs) -> Result<(), Failure> {
    let sc = load_scenario(&a.scenario).map_err(offcrane::Error::from)?.scenario;
    if a.count == 0 {
        return Err(Failure::input("--count: must be at least 1"));
    }
    if let Some(b) = a.below_tip.filter(|b| !(b.is_finite() && *b > 0.0)) {
        return Err(Failure::input(format!("--below-tip: must be a positive number of metres, got {b}")));
    }
    // Before the computation, so that a failure leaves no earlier results.
    output::prepare_folder(&a.out, &MODES_OUTPUTS).map_err(Failure::output_folder)?;
    let model_error = model_error(&a.scenario);
    let mut analysis = ModalAnalysis::at_equilibrium(&sc, a.below_tip).map_err(|e| model_error(&e))?;
    let below = analysis.below_tip;
    let modes = analysis.modes.clone();
    let count = a.count.min(modes.len());
    let nd = sc.case.structure;
    let state = format!(
        "static equilibrium at t = 0 with the load ({:.0} kg) hanging {below:.2} m below the boom tip, \
         base and vessel at rest, shock absorber {}, segments: pedestal {}, A-frame {}, boom {} ({} coordinates)",
        sc.case.load.mass,
        if sc.case.shock_absorber { "working" } else { "locked" },
        nd.pedestal,
        nd.a_frame,
        nd.boom,
        analysis.coordinates.len()
    );
    let mut csv = String::from("mode,frequency_Hz,damping_ratio\n");
    for (i, m) in modes.iter().take(count).enumerate() {
        let _ = writeln!(csv, "{},{},{}", i + 1, m.frequency_hz, m.damping_ratio);
    }
    let path = a.out.join(MODES_OUTPUTS[0]);

    // Mode shapes: the crane's outline, undeformed and displaced, seen from
    // the side (x–z) and from above (x–y).
    let y = analysis.y.clone();
    let base_pts = analysis.model.skeleton(0.0, &y);
    let size = base_pts.iter().map(|p| p.norm()).fold(0.0, f64::max);
    let shown = count.min(6);
    let mut fig = Figure::new(format!("Mode shapes of {} ({})", short_name(&sc.crane.name), short_name(&sc.case.name)));
    fig.columns = 2;
    for (i, m) in modes.iter().take(shown).enumerate() {
        // Scaled so that the largest displacement is 8 % of the crane's size.
        let scale = analysis.amplitude_for(i, 0.08);
        let displaced = analysis.displaced(i, scale);
        let pts = analysis.model.skeleton(0.0, &displaced);
        for (view, (ix, iy), ylabel) in [("side", (0, 2), "z [m]"), ("top", (0, 1), "y [m]")] {
            let series = |label: &str, p: &[Vector3<f64>]| {
                Series::new(label, p.iter().map(|v| v[ix]).collect(), p.iter().map(|v| v[iy]).collect())
            };
            fig.push_panel(Panel {
                title: format!("mode {}: {:.3} Hz, zeta = {:.3} ({view} view)", i + 1, m.frequency_hz, m.damping_ratio),
                x_label: "x [m]".into(),
                y_label: ylabel.into(),
                series: vec![series("at rest", &base_pts), series("mode shape (scaled)", &pts)],
                // Keep the top view's scale when the mode moves in the luffing plane only.
                include: if iy == 1 { vec![(0.0, -0.25 * size), (0.0, 0.25 * size)] } else { vec![] },
            });
        }
    }
    fig.height = Figure::default_height(fig.rows());
    offcrane_plot::write_figure(&fig, &a.out.join("mode-shapes"))?;
    // The table last.
    output::write_file(&path, csv.as_bytes()).map_err(offcrane::Error::from)?;
    if !a.quiet {
        println!("Linearised about the {state}.");
        println!("{:>5}  {:>12}  {:>13}", "mode", "frequency Hz", "damping ratio");
        for (i, m) in modes.iter().take(count).enumerate() {
            println!("{:>5}  {:>12.4}  {:>13.4}", i + 1, m.frequency_hz, m.damping_ratio);
        }
        println!("written {}, mode-shapes.png/.svg in {}", path.display(), a.out.display());
    }
    Ok(())
}
